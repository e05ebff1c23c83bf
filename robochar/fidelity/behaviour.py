"""Fidelity from behaviour: what a person observes of each profile over everyday situations, and how well each trait
level can be recovered from it.

Observables of one turn (nothing the person cannot see or hear): the action's kind (its intents in
``data/action_space.yaml``, as an observer would code "made tea" as comforting/nourishing), motion speed, amplitude
and hesitation, speech length in words, "!" and "?" in the speech, and the speech's VADER valence. Per profile they
are averaged over the situations. Recovery per trait: leave-one-profile-out ridge regression from the standardised
observables to the trait level, then Spearman's rho between the held-out predictions and the levels, with a
bootstrap interval over profiles; each observable's own rho with each trait is reported too.

Two LLMs separate the pipeline's structure from the model: :class:`FirstOptionChatModel` answers every structured
request with the first valid value of its schema (the top-ranked action, the most probable perceived emotion, fixed
text), so any trait signal then comes from the structure alone (ranking by traits, motion from traits, mood); the
embedded model adds the LLM's part.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from langchain_core.language_models.chat_models import BaseChatModel
from langchain_core.messages import AIMessage
from langchain_core.outputs import ChatGeneration, ChatResult
from langchain_core.runnables import RunnableLambda

from robochar import DATA_DIR
from robochar.util import yamlio
from robochar.fidelity.profiles import targets
from robochar.fidelity.stats import bootstrap_ci, spearman
from robochar.personality import TRAITS

SITUATIONS_PATH = DATA_DIR / "fidelity" / "situations.yaml"
INTENTS = ("comfort", "nourish", "celebrate", "playful", "remind", "practical", "acknowledge", "greet")
OBSERVABLES = tuple(f"intent_{i}" for i in INTENTS) + ("speed", "amplitude", "hesitation", "speech_words",
                                                       "speech_exclaims", "speech_questions", "speech_valence")
_FIXED_TEXT = "I am here with you and I will help."


def load_situations(path: str | Path = SITUATIONS_PATH) -> list:
    """The situations as :class:`robochar.percept.Percept` objects (``data/fidelity/situations.yaml``)."""
    from robochar.util.clock import SimTime
    from robochar.percept import Percept

    data = yamlio.safe_load(Path(path).read_text(encoding="utf-8"))
    return [Percept(data["speaker"], s["utterance"], s["cues"], time=SimTime(*s["time"]),
                    scene_objects=list(s["scene"])) for s in data["situations"]]


def _first_value(schema: dict, defs: dict) -> Any:
    """The first valid value of a JSON schema (enums: first option; strings: fixed text within the bounds)."""
    if "$ref" in schema:
        return _first_value(defs[schema["$ref"].split("/")[-1]], defs)
    for key in ("anyOf", "oneOf", "allOf"):
        if key in schema:
            options = [o for o in schema[key] if o.get("type") != "null"] or schema[key]
            return _first_value(options[0], defs)
    if "const" in schema:
        return schema["const"]
    if "enum" in schema:
        return schema["enum"][0]
    kind = schema.get("type", "object")
    if kind == "object":
        props = schema.get("properties", {})
        return {name: _first_value(sub, defs) for name, sub in props.items() if name in schema.get("required", props)}
    if kind == "array":
        return [_first_value(schema.get("items", {}), defs) for _ in range(int(schema.get("minItems", 0)))]
    if kind == "string":
        text = _FIXED_TEXT
        while len(text) < int(schema.get("minLength", 0)):
            text += " " + _FIXED_TEXT
        return text[: int(schema.get("maxLength", len(text)))]
    if kind in ("integer", "number"):
        lo, hi = schema.get("minimum", 0), schema.get("maximum", schema.get("minimum", 0))
        value = (lo + hi) / 2
        return int(value) if kind == "integer" else value
    if kind == "boolean":
        return False
    return None


class FirstOptionChatModel(BaseChatModel):
    """A chat model that answers each structured request with the first valid value of its JSON schema.

    It isolates the pipeline's structure: its replies depend on nothing but the schema the pipeline offers (ranked
    actions, perceived-emotion candidates), never on the prompt text.
    """

    replies: int = 0

    @property
    def _llm_type(self) -> str:
        return "first-option"

    @property
    def model_name(self) -> str:
        return "first-option"

    def _generate(self, messages, stop=None, run_manager=None, **kwargs) -> ChatResult:
        raise NotImplementedError("FirstOptionChatModel answers structured requests only (with_structured_output)")

    def with_structured_output(self, schema: dict, *, method: str = "json_schema", include_raw: bool = False,
                               **kwargs: Any):
        def reply(_messages) -> dict:
            self.replies += 1
            value = _first_value(schema, schema.get("$defs", {}))
            raw = AIMessage(content=json.dumps(value), response_metadata={"finish_reason": "stop"})
            return {"raw": raw, "parsed": value, "parsing_error": None} if include_raw else value

        return RunnableLambda(reply)


def observe(trace, action_space) -> dict[str, float]:
    """The observables of one turn's :class:`robochar.trace.StepTrace`."""
    from vaderSentiment.vaderSentiment import SentimentIntensityAnalyzer

    intents = action_space.actions[trace.action.name].intents
    speech = trace.speech or ""
    obs = {f"intent_{i}": float(i in intents) for i in INTENTS}
    obs |= {"speed": trace.motion.speed, "amplitude": trace.motion.amplitude, "hesitation": trace.motion.hesitation,
            "speech_words": float(len(speech.split())), "speech_exclaims": float(speech.count("!")),
            "speech_questions": float(speech.count("?")),
            "speech_valence": float(_vader(SentimentIntensityAnalyzer).polarity_scores(speech)["compound"])}
    return obs


_VADER: list = []


def _vader(cls):
    if not _VADER:
        _VADER.append(cls())
    return _VADER[0]


def run_behaviour(profiles, situations, make_llm, seed: int = 0, perception=None, trace_path=None) -> list[dict]:
    """Run every profile through every situation (one fresh character per profile, memory off).

    Args:
        profiles: The profiles.
        situations: Percepts (:func:`load_situations`).
        make_llm: ``() -> StructuredLLM``, called once per profile.
        seed: Character seed (action-ranking jitter).
        perception: A shared :class:`robochar.perception.Perception`.
        trace_path: If given, every turn's trace is appended there as a JSON line.

    Returns:
        One row per (profile, situation): ``profile``, ``situation``, ``action`` and the observables.
    """
    from robochar.character import Character, CharacterConfig

    rows = []
    for profile in profiles:
        character = Character(profile, make_llm(), config=CharacterConfig(memory=False), seed=seed,
                              perception=perception)
        for k, percept in enumerate(situations):
            trace = character.step(percept)
            rows.append({"profile": profile.name, "situation": k, "action": trace.action.name,
                         "speech": trace.speech, **observe(trace, character.action_space)})
            if trace_path is not None:
                with open(trace_path, "a", encoding="utf-8") as fh:
                    fh.write(json.dumps({"profile": profile.name, "trace": trace.to_dict()}, default=str) + "\n")
    return rows


def profile_features(profiles, rows: list[dict]) -> np.ndarray:
    """(n_profiles, n_observables) mean observables per profile, columns in :data:`OBSERVABLES` order."""
    return np.array([[np.mean([r[o] for r in rows if r["profile"] == p.name]) for o in OBSERVABLES]
                     for p in profiles])


def loo_ridge(x: np.ndarray, y: np.ndarray, alpha: float = 1.0) -> np.ndarray:
    """Leave-one-out predictions of ridge regression on standardised ``x`` (constant columns dropped)."""
    n = len(y)
    pred = np.empty(n)
    for i in range(n):
        train = np.arange(n) != i
        mu, sd = x[train].mean(axis=0), x[train].std(axis=0)
        keep = sd > 1e-9
        if not keep.any():
            pred[i] = y[train].mean()
            continue
        xt = (x[train][:, keep] - mu[keep]) / sd[keep]
        w = np.linalg.solve(xt.T @ xt + alpha * np.eye(keep.sum()), xt.T @ (y[train] - y[train].mean()))
        pred[i] = y[train].mean() + ((x[i, keep] - mu[keep]) / sd[keep]) @ w
    return pred


def recovery(profiles, rows: list[dict], seed: int = 0, n_boot: int = 2000, alpha: float = 1.0) -> dict:
    """Per trait: rho of the LOO ridge prediction with the level (and a bootstrap CI), and each observable's rho."""
    x = profile_features(profiles, rows)
    tgt = targets(profiles)
    out = {"n_profiles": len(profiles), "n_turns": len(rows), "traits": {}}
    for trait in TRAITS:
        pred = loo_ridge(x, tgt[trait], alpha)
        out["traits"][trait] = {
            "rho": spearman(tgt[trait], pred), "ci": bootstrap_ci(tgt[trait], pred, n_boot=n_boot, seed=seed),
            "observables": {o: spearman(tgt[trait], x[:, j]) for j, o in enumerate(OBSERVABLES)},
        }
    return out


def format_recovery(summary: dict) -> str:
    """The recovery table as text: per trait rho [CI] and its best single observable."""
    lines = [f"{'trait':18s} {'rho':>6s} {'95% CI':>15s}  best single observable"]
    for trait, t in summary["traits"].items():
        obs = {k: v for k, v in t["observables"].items() if not np.isnan(v)}
        best = max(obs, key=lambda k: abs(obs[k])) if obs else "-"
        lo, hi = t["ci"]
        rho = "nan" if np.isnan(t["rho"]) else f"{t['rho']:.2f}"
        lines.append(f"{trait:18s} {rho:>6s} [{lo:+.2f}, {hi:+.2f}]  "
                     + (f"{best} {obs[best]:+.2f}" if obs else "-"))
    return "\n".join(lines)
