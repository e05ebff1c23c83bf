"""What the robot produced in one turn, as the judges read it: :class:`RobotTurn` (its speech, its action with the
arguments, its internal readings, the stages it has) and the provenance of each of its texts (:func:`provenance_of`:
written by the LLM, copied, composed from structure, a fallback).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

#: Provenance of a text field (EVAL_CONTRACT): the LLM's text, the LLM's text that copies the pipeline's composed
#: readings from its prompt (earns nothing in the LLM-written share), composed from structure, an LLM-error fallback,
#: no such field this turn, or unknown (recordings made before provenance was traced).
PROVENANCES = ("llm", "copied", "composed", "fallback", "none", "unknown")
#: Provenances whose text counts as LLM-written. ``unknown`` (old recordings) counts unless the trace's notes say the
#: text was composed (see :func:`provenance_of`); the metrics report how many texts were unknown.
LLM_WRITTEN = frozenset({"llm", "unknown"})
TEXT_FIELDS = ("speech", "thought", "intended_meaning")
_NOTE_MARKERS = {"speech": ("speech composed from structure", "speech fallback"),
                 "thought": ("thought composed from structure",),
                 "intended_meaning": ("intended meaning read from perception", "meaning composed from structure")}


@dataclass
class RobotTurn:
    """What the robot produced in one turn, with the provenance of each text.

    Attributes:
        speech: The robot's words (observable).
        action: Action name from the action space (observable).
        action_args: The action's arguments (observable).
        thought: Its thought process (internal).
        intended_meaning: The appraisal's intended meaning (internal).
        perceived_emotion: The person's emotion as perceived ('' when not perceived; internal).
        perceived_valence: Perceived valence in [-1, 1], if any (internal).
        retrieved: Texts of the memories retrieved this turn (internal).
        provenance: ``{field: one of PROVENANCES}`` for speech, thought, intended_meaning.
        stages: Which stages the robot has (``memory``, ``emotion``, ``personality`` -> bool).
    """

    speech: str = ""
    action: str = "speak_only"
    action_args: dict[str, Any] = field(default_factory=dict)
    thought: str = ""
    intended_meaning: str = ""
    perceived_emotion: str = ""
    perceived_valence: float | None = None
    retrieved: list[str] = field(default_factory=list)
    provenance: dict[str, str] = field(default_factory=lambda: {f: "unknown" for f in TEXT_FIELDS})
    stages: dict[str, bool] = field(default_factory=lambda: {"memory": True, "emotion": True, "personality": True})

    def action_text(self) -> str:
        """The action and its arguments as words (``slide plate ice cream bowl``)."""
        args = " ".join(str(v).replace("_", " ") for v in self.action_args.values())
        return f"{self.action.replace('_', ' ')} {args}".strip()

    @classmethod
    def from_trace(cls, step: dict[str, Any], structure_only: bool = False) -> "RobotTurn":
        """Build from a ``StepTrace.to_dict()``.

        Args:
            step: The step; recordings without ``provenance`` get provenance from their notes or ``unknown``.
            structure_only: The structure-only reference robot: the same action and arguments, the texts of
                ``step["structure_only"]`` (provenance ``composed``), no internal readings credited to the LLM.

        Raises:
            ValueError: ``structure_only`` and the step has no ``structure_only`` texts (an older recording).
        """
        appraisal = step.get("appraisal") or {}
        perception = step.get("perception") or {}
        action = step.get("action") or {}
        stages = {k: bool(v) for k, v in (step.get("switches") or {}).items()}
        stages = {"memory": stages.get("memory", True), "emotion": stages.get("emotion", True),
                  "personality": stages.get("personality", True)}
        emotion = ""
        if stages["emotion"]:
            emotion = str(_first(appraisal, "perceived_emotion", "human_emotion") or
                          _first(perception, "perceived_emotion", "emotion", "label") or "")
        valence = appraisal.get("perceived_valence", appraisal.get("human_valence"))
        texts = {"speech": str(step.get("speech") or ""), "thought": str(step.get("thought") or ""),
                 "intended_meaning": str(appraisal.get("intended_meaning") or "")}
        prov = provenance_of(step)
        if structure_only:
            so = step.get("structure_only")
            if not isinstance(so, dict):
                raise ValueError("step has no 'structure_only' texts (a recording made before the structure-only "
                                 "reference robot was traced); allowed: a step with structure_only")
            texts = {f: str(so.get(f) or "") for f in TEXT_FIELDS}
            prov = {f: "composed" if texts[f] else "none" for f in TEXT_FIELDS}
        return cls(speech=texts["speech"], thought=texts["thought"], intended_meaning=texts["intended_meaning"],
                   action=str(action.get("name") or "speak_only"), action_args=dict(action.get("args") or {}),
                   perceived_emotion=emotion if emotion.lower() not in ("not perceived", "none") else "",
                   perceived_valence=(float(valence) if isinstance(valence, (int, float)) and stages["emotion"]
                                      else None),
                   retrieved=[t for t in (_memory_text(m) for m in (step.get("retrieved") or [])) if t],
                   provenance=prov, stages=stages)

    @classmethod
    def from_reference(cls, ref: Any) -> "RobotTurn":
        """A published answer (a scenario ``reference`` entry): its speech and action, as the paper printed them."""
        return cls(speech=ref.speech, thought=ref.thought, action=ref.action.name, action_args=dict(ref.action.args),
                   provenance={"speech": "llm", "thought": "llm", "intended_meaning": "none"})


def provenance_of(step: dict[str, Any]) -> dict[str, str]:
    """Provenance of the step's texts: its ``provenance`` if traced, else read from its notes (``composed`` when a
    note says the pipeline composed the field, ``fallback`` for a fallback appraisal), else ``unknown``."""
    traced = step.get("provenance")
    if isinstance(traced, dict):
        return {f: str(traced.get(f) or "none") if traced.get(f) in PROVENANCES else "unknown" for f in TEXT_FIELDS}
    notes = " ".join(str(n) for n in (step.get("notes") or [])).lower()
    out = {}
    for f in TEXT_FIELDS:
        out[f] = "composed" if any(m in notes for m in _NOTE_MARKERS[f]) else "unknown"
    if (step.get("appraisal") or {}).get("source") == "fallback":
        out["intended_meaning"] = "fallback"
    if not (step.get("appraisal") or {}).get("intended_meaning"):
        out["intended_meaning"] = "none"
    return out


def _first(d: dict[str, Any], *keys: str) -> Any:
    for k in keys:
        v = d.get(k)
        if v:
            return (v.get("label") or v.get("name") or "") if isinstance(v, dict) else v
    return None


def _memory_text(m: Any) -> str:
    if isinstance(m, str):
        return m
    if isinstance(m, dict):
        return str(m.get("text") or m.get("document") or "")
    return str(getattr(m, "text", "") or "")
