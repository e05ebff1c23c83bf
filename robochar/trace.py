"""StepTrace: everything one turn of the character pipeline perceived, decided and said, serialisable to JSON.

A run folder's ``trace.jsonl`` holds one :meth:`StepTrace.to_dict` per line; figures are made from those lines.
"""

from __future__ import annotations

import copy
from dataclasses import asdict, dataclass, field

from robochar.actions import ActionChoice
from robochar.appraisal import Appraisal
from robochar.emotion import PAD, EmotionState
from robochar.actions.motion import MotionParams
from robochar.percept import Percept
from robochar.perception import PerceptionFeatures

#: Values of :attr:`StepTrace.provenance` for a text: the LLM's text passed by the guard; the LLM's text passed the
#: guard but copies the pipeline's composed readings from its prompt (kept as written,
#: :func:`robochar.expression.is_copy`); composed from structure because the LLM's text was unusable; an LLM error
#: path (fallback appraisal, invalid action reply); no such field this turn.
PROVENANCES = ("llm", "copied", "composed", "fallback", "none")
#: The text fields that carry a provenance (and a structure-only version).
TEXT_FIELDS = ("speech", "thought", "intended_meaning")
#: Values of ``StepTrace.provenance["action"]``: the LLM's valid reply named an offered action other than the ranker's
#: first offer; it named the ranker's first offer (indistinguishable from the ranker choosing), or the structure chose
#: the only action offered without asking (``CharacterConfig.calls = "needed"``; a note says so); its action was
#: invalid and ``ActionSpace.repair`` fixed it; the reply stayed invalid after the LLM layer's repairs and its action
#: was salvaged from the raw text as it was, or nothing could be repaired (``speak_only``); no such key (recordings
#: made before the action's provenance).
ACTION_PROVENANCES = ("llm", "first_offer", "repaired", "fallback", "none")
#: The key of :attr:`StepTrace.provenance` that says where the action came from.
ACTION_FIELD = "action"


def default_provenance() -> dict:
    """Provenance before anything is known: ``"none"`` for every text field and the action."""
    return {k: "none" for k in (*TEXT_FIELDS, ACTION_FIELD)}

#: Keys of :attr:`StepTrace.llm_calls` entries.
CALL_FIELDS = ("stage", "attempt", "ok", "prompt_tokens", "completion_tokens", "latency_s", "request_hash", "error")


@dataclass
class RetrievedMemory:
    """A retrieved memory as the trace keeps it (text and the retrieval score with its components)."""

    id: str
    text: str
    kind: str
    score: float
    recency: float = 0.0
    importance: float = 0.0
    relevance: float = 0.0

    @classmethod
    def from_retrieved(cls, r) -> "RetrievedMemory":
        """From a :class:`robochar.memory.Retrieved`."""
        return cls(r.id, r.text, r.kind, float(r.score), float(r.recency), float(r.importance), float(r.relevance))


@dataclass
class StepTrace:
    """One turn.

    Attributes:
        step: Turn index of this character (0-based).
        robot: Profile name.
        switches: The ablation switches {"memory", "emotion", "personality"}.
        seed: The character's seed.
        percept: What was perceived (utterance already truncated if it was too long).
        flags: Input flags (empty / truncated utterance, unknown objects, suspected injection, ...).
        perception: Perception features (None with emotion=False).
        retrieved: Retrieved memories with scores (empty with memory=False).
        appraisal: The appraisal.
        emotion: The robot's emotion and why (None with emotion=False).
        mood_before: Mood at the start of the turn, after decay (None with emotion=False).
        mood_after: Mood after the emotion's push (None with emotion=False).
        action_candidates: Actions offered to the LLM with their ranking scores, best first.
        action: The validated action for the arm.
        motion: How to move.
        thought: The first-person thought process (cut at a word boundary, never mid-word).
        speech: What the robot says.
        provenance: ``{"speech", "thought", "intended_meaning"}`` -> one of :data:`PROVENANCES`, and ``"action"`` ->
            one of :data:`ACTION_PROVENANCES` (recordings made before the action's provenance lack that key).
        structure_only: ``{"speech", "thought", "intended_meaning"}``: what the pipeline composes from structure
            this turn whether or not it was used (the "structure only" reference robot: same action and
            arguments, every LLM text discarded).
        episode_id: The memory episode of this turn (None with memory=False).
        llm_calls: Per-request stats of this turn's LLM calls (see :data:`CALL_FIELDS`).
        timing: {"total_s", "llm_s", "pipeline_s"} wall-clock seconds.
        notes: Fallbacks, repairs and other decisions, in order.
        grounding: What :mod:`robochar.actions.grounding` read this turn (:meth:`robochar.actions.grounding.Grounding.to_dict`:
            the request, the memories' proposals and vetoes with their memory ids, the first offer, and whether the
            choice followed the request / the memory); None with grounding off (and in recordings made before it,
            which lack the key; to_dict leaves the key out then).
        lead: Which part led the turn: ``llm`` (the LLM's action and speech stand unless a hard rule or fault) or
            ``structure`` (grounding's offers and the speech generator); None in recordings made before the switch.
        speech_plan: The speech generator's record (:meth:`robochar.expression.select.Spoken.to_dict` plus what the
            robot understood and its style): the acts planned and said, every candidate with its score, the chosen
            one and what selected it; None in recordings made before the generator.
    """

    step: int
    robot: str
    switches: dict
    seed: int
    percept: Percept
    flags: list[str]
    perception: PerceptionFeatures | None
    retrieved: list[RetrievedMemory]
    appraisal: Appraisal
    emotion: EmotionState | None
    mood_before: PAD | None
    mood_after: PAD | None
    action_candidates: list[list]
    action: ActionChoice
    motion: MotionParams
    thought: str
    speech: str
    provenance: dict = field(default_factory=default_provenance)
    structure_only: dict = field(default_factory=lambda: {k: "" for k in TEXT_FIELDS})
    episode_id: str | None = None
    llm_calls: list[dict] = field(default_factory=list)
    timing: dict = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    grounding: dict | None = None
    lead: str | None = None
    speech_plan: dict | None = None

    @property
    def llm_time_s(self) -> float:
        """Seconds spent in LLM requests this turn."""
        return float(sum(c.get("latency_s", 0.0) for c in self.llm_calls))

    def to_dict(self, include_timing: bool = True) -> dict:
        """JSON-ready dict. ``include_timing=False`` drops wall-clock numbers (for determinism checks)."""
        opt = lambda x: None if x is None else x.to_dict()  # noqa: E731
        d = {
            "step": self.step, "robot": self.robot, "switches": dict(self.switches), "seed": self.seed,
            "percept": self.percept.to_dict(), "flags": list(self.flags), "perception": opt(self.perception),
            "retrieved": [asdict(r) for r in self.retrieved], "appraisal": self.appraisal.to_dict(),
            "emotion": opt(self.emotion), "mood_before": opt(self.mood_before), "mood_after": opt(self.mood_after),
            "action_candidates": [list(c) for c in self.action_candidates], "action": self.action.to_dict(),
            "motion": self.motion.to_dict(), "thought": self.thought, "speech": self.speech,
            "provenance": dict(self.provenance), "structure_only": dict(self.structure_only),
            "episode_id": self.episode_id, "llm_calls": [dict(c) for c in self.llm_calls],
            "timing": dict(self.timing), "notes": list(self.notes),
        }
        if self.grounding is not None:
            d["grounding"] = copy.deepcopy(self.grounding)
        if self.lead is not None:
            d["lead"] = self.lead
        if self.speech_plan is not None:
            d["speech_plan"] = copy.deepcopy(self.speech_plan)
        if not include_timing:
            d["timing"] = {}
            d["llm_calls"] = [{k: v for k, v in c.items() if k != "latency_s"} for c in d["llm_calls"]]
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "StepTrace":
        """Inverse of :meth:`to_dict`."""
        opt = lambda klass, x: None if x is None else klass.from_dict(x)  # noqa: E731
        return cls(
            step=int(d["step"]), robot=d["robot"], switches=dict(d["switches"]), seed=int(d["seed"]),
            percept=Percept.from_dict(d["percept"]), flags=list(d["flags"]),
            perception=opt(PerceptionFeatures, d["perception"]),
            retrieved=[RetrievedMemory(**r) for r in d["retrieved"]], appraisal=Appraisal.from_dict(d["appraisal"]),
            emotion=opt(EmotionState, d["emotion"]), mood_before=opt(PAD, d["mood_before"]),
            mood_after=opt(PAD, d["mood_after"]), action_candidates=[list(c) for c in d["action_candidates"]],
            action=ActionChoice.from_dict(d["action"]), motion=MotionParams(**d["motion"]), thought=d["thought"],
            speech=d["speech"], provenance=dict(d.get("provenance") or default_provenance()),
            structure_only=dict(d.get("structure_only") or {k: "" for k in TEXT_FIELDS}),
            episode_id=d.get("episode_id"), llm_calls=list(d.get("llm_calls", [])),
            timing=dict(d.get("timing", {})), notes=list(d.get("notes", [])), grounding=d.get("grounding"),
            lead=d.get("lead"), speech_plan=d.get("speech_plan"),
        )
