"""What the lab notebook shows of one turn, computed from the trace (no widgets here), and the PAD mood plot.

:func:`provenance` says for the speech, the thought and the intended meaning whether the LLM wrote them
(``"llm"``), the LLM copied them from the pipeline's readings in its prompt (``"copied"``), the pipeline composed them
from structure (``"composed"``) or they are a fallback (``"fallback"``). It reads the trace's ``provenance`` field
when the pipeline records one, and otherwise infers it from the trace's notes. :func:`action_provenance` says where
the action came from (``robochar.trace.ACTION_PROVENANCES``; ``"none"`` for a recording made before it was traced).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

#: Provenance values of the texts.
PROVENANCES = ("llm", "copied", "composed", "fallback")
#: Provenance values of the action (``robochar.trace.ACTION_PROVENANCES``).
ACTION_PROVENANCES = ("llm", "first_offer", "repaired", "fallback", "none")
TEXTS = ("speech", "thought", "intended_meaning")
#: How the turn view says who led the turn (``CharacterConfig.lead``).
LEAD_LINES = {"llm": "llm (every allowed action offered, grounding as advice; the LLM wrote the speech)",
              "structure": "structure (grounding's offers; the speech generator wrote the speech)"}
#: Note prefixes of the pipeline that mark a text as not written by the LLM (the notes of a turn of robochar.character).
_COMPOSED_NOTES = {"speech": "speech composed from structure", "thought": "thought composed from structure",
                   "intended_meaning": "intended meaning read from perception"}
_FALLBACK_NOTES = {"speech": "action LLM reply invalid", "thought": "action LLM reply invalid",
                   "intended_meaning": "appraisal LLM reply invalid"}


def provenance(step: dict) -> dict[str, str]:
    """Who wrote the speech, thought and intended meaning of a trace step (``StepTrace.to_dict()``).

    Returns:
        ``{"speech": p, "thought": p, "intended_meaning": p}`` with ``p`` in :data:`PROVENANCES`.
    """
    given = step.get("provenance")
    if isinstance(given, dict) and all(given.get(k) in PROVENANCES for k in TEXTS):
        return {k: given[k] for k in TEXTS}
    notes = [str(n) for n in step.get("notes", [])]
    calls = step.get("llm_calls", [])
    failed = {c.get("stage") for c in calls if not c.get("ok", True)} - {c.get("stage") for c in calls
                                                                         if c.get("ok", True)}
    out = {}
    for key in TEXTS:
        if any(n.startswith(_COMPOSED_NOTES[key]) for n in notes):
            out[key] = "composed"
        elif any(n.startswith(_FALLBACK_NOTES[key]) for n in notes) or \
                (("appraisal" if key == "intended_meaning" else "action") in failed):
            out[key] = "fallback"
        else:
            out[key] = "llm"
    if step.get("appraisal", {}).get("source") == "fallback":
        out["intended_meaning"] = "fallback"
    return out


def action_provenance(step: dict) -> str:
    """Where a trace step's action came from: one of :data:`ACTION_PROVENANCES` (``"none"`` when not traced)."""
    value = (step.get("provenance") or {}).get("action", "none")
    return value if value in ACTION_PROVENANCES else "none"


@dataclass
class TurnView:
    """One turn as the lab shows it (plain data: strings, numbers, lists and dicts).

    Attributes:
        index: Turn number, 0-based.
        time: Simulated time, e.g. "Day 1 18:00".
        said: ``[cues] "utterance"`` as perceived.
        perception: Emotion, valence, sarcasm and why (empty with ``no_emotion``).
        appraisal: The appraisal's fields.
        emotion: The robot's emotion: name, intensity, why (empty with ``no_emotion``).
        mood: The mood after the turn {"pleasure", "arousal", "dominance", "label"} (empty with ``no_emotion``).
        memories: Retrieved memories: id, kind, score and its components, text.
        action: {"name", "args", "fallback_reason"}.
        thought, speech: The texts.
        provenance: See :func:`provenance`.
        action_provenance: See :func:`action_provenance`.
        arm: {"success", "reason", "duration_s"} of the arm's execution (None without the arm).
        flags, notes: The trace's input flags and notes.
        lead: Who led the turn (the trace's ``lead``: ``llm`` or ``structure``; ``""`` for a trace made before the
            lead was traced).
    """

    index: int
    time: str
    said: str
    perception: dict
    appraisal: dict
    emotion: dict
    mood: dict
    memories: list[dict]
    action: dict
    thought: str
    speech: str
    provenance: dict
    action_provenance: str = "none"
    arm: dict | None = None
    flags: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    lead: str = ""

    def lines(self) -> list[tuple[str, str]]:
        """(heading, text) pairs in the order the notebook shows them."""
        p, a, e = self.perception, self.appraisal, self.emotion
        out = [("person", f"{self.time} · {self.said}")]
        if p:
            why = ", ".join(p["cue_terms"]) or "no cue terms"
            out.append(("perception", f"{p['emotion']} (p={p['probability']:.2f}), valence {p['valence']:+.2f} "
                                      f"(words {p['words_valence']:+.2f}, cues {_num(p['cue_valence'])}), sarcasm "
                                      f"{'yes' if p['sarcasm'] else 'no'} (score {p['sarcasm_score']:.2f}; cues: {why})"))
        out.append(("appraisal", f"meaning: {self.meaning()} [{self.provenance['intended_meaning']}]; "
                                 + self.appraisal_terms()))
        if e:
            out.append(("emotion", e["describe"]))
        if self.mood:
            m = self.mood
            out.append(("mood", f"{m['label']} (P {m['pleasure']:+.2f}, A {m['arousal']:+.2f}, D {m['dominance']:+.2f})"))
        mems = "; ".join(f"[{r['id']}] {r['score']:.2f} {r['text'][:60]}" for r in self.memories) or "(none)"
        out.append(("memories", mems))
        if self.lead:
            out.append(("lead", LEAD_LINES.get(self.lead, self.lead)))
        args = ", ".join(f"{k}={v}" for k, v in self.action["args"].items())
        arm = "" if self.arm is None else f" · arm {'ok' if self.arm['success'] else 'failed: ' + str(self.arm['reason'])}"
        out.append(("action", f"{self.action['name']}({args}) [{self.action_provenance}]{arm}"))
        out.append(("thought", f"{self.thought} [{self.provenance['thought']}]"))
        out.append(("speech", f"{self.speech} [{self.provenance['speech']}]"))
        return out

    def meaning(self) -> str:
        """What the robot took the person to mean (the literal meaning in the no_emotion ablation)."""
        return self.appraisal.get("intended_meaning") or self.appraisal.get("literal_meaning") or ""

    def appraisal_terms(self) -> str:
        """The appraisal's numbers that drive the emotion, e.g. "human_emotion sad, goal_congruence -0.40, ..."."""
        a = self.appraisal
        keys = ("human_emotion", "human_valence", "sarcasm", "goal_congruence", "relevance_human", "urgency",
                "agency", "coping_potential")
        fmt = lambda v: f"{v:+.2f}" if isinstance(v, float) else str(v)  # noqa: E731
        return ", ".join(f"{k} {fmt(a[k])}" for k in keys if a.get(k) not in (None, ""))

    def text(self) -> str:
        """The turn as plain text, one ``heading: text`` line per part."""
        return "\n".join(f"{h:>10}: {t}" for h, t in self.lines())


def _num(x: float | None) -> str:
    return "-" if x is None else f"{x:+.2f}"


def turn_view(index: int, step: dict, arm: dict | None = None) -> TurnView:
    """A :class:`TurnView` from a trace step (``StepTrace.to_dict()``)."""
    from robochar.util.clock import SimTime
    from robochar.emotion import PAD, EmotionState

    per = step.get("perception")
    perception = {}
    if per:
        perception = {"emotion": per["emotion"], "probability": float(per["emotion_probs"].get(per["emotion"], 0.0)),
                      "valence": per["valence"], "words_valence": per["words_valence"],
                      "cue_valence": per["cue_valence"], "sarcasm": per["sarcasm"],
                      "sarcasm_score": per["sarcasm_score"], "cue_terms": list(per.get("cue_terms", []))}
    emo = step.get("emotion")
    emotion = {} if not emo else {"name": emo["name"], "intensity": emo["intensity"],
                                  "describe": EmotionState.from_dict(emo).describe()}
    mood_d = step.get("mood_after")
    mood = {} if not mood_d else {**mood_d, "label": PAD.from_dict(mood_d).label()}
    percept = step["percept"]
    cue = f"[{percept['cues']}] " if percept.get("cues") else ""
    action = step["action"]
    return TurnView(
        index=index, time=str(SimTime.from_dict(percept["time"])), said=f'{cue}"{percept["utterance"]}"',
        perception=perception, appraisal=dict(step["appraisal"]), emotion=emotion, mood=mood,
        memories=[{k: r[k] for k in ("id", "kind", "score", "recency", "importance", "relevance", "text")}
                  for r in step.get("retrieved", [])],
        action={"name": action["name"], "args": dict(action.get("args", {})),
                "fallback_reason": action.get("fallback_reason")},
        thought=step.get("thought", ""), speech=step.get("speech", ""), provenance=provenance(step),
        action_provenance=action_provenance(step), arm=arm,
        flags=list(step.get("flags", [])), notes=list(step.get("notes", [])), lead=str(step.get("lead") or ""))


def mood_figure(history: list[tuple[str, Any]], ax=None):
    """Plot the PAD mood history (baseline, then after each turn) on ``ax`` (default: a new small figure).

    Args:
        history: (label, :class:`robochar.emotion.PAD`) pairs, as kept by ``LabSession.mood_history``.
        ax: A matplotlib axes to draw on.

    Returns:
        The matplotlib figure (the pyplot backend is whatever the caller uses; nothing is switched here).
    """
    import matplotlib.pyplot as plt

    if ax is None:
        fig, ax = plt.subplots(figsize=(4.2, 2.4))
    fig = ax.figure
    ax.clear()
    xs = list(range(len(history)))
    for axis, colour in (("pleasure", "#1b9e77"), ("arousal", "#d95f02"), ("dominance", "#7570b3")):
        ax.plot(xs, [getattr(m, axis) for _, m in history], marker="o", ms=3, color=colour, label=axis)
    ax.axhline(0.0, color="0.7", lw=0.6)
    ax.set_ylim(-1.05, 1.05)
    ax.set_xticks(xs, [label.replace("turn ", "") if label != "baseline" else "base" for label, _ in history],
                  fontsize=7)
    ax.set_xlabel("turn", fontsize=8)
    ax.set_ylabel("mood (PAD)", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.legend(fontsize=7, loc="lower left", ncol=3, frameon=False)
    fig.tight_layout()
    return fig
