"""The action half of a turn: the actions offered (ranked, grounding's offer first), the LLM's action reply made a
valid choice with its provenance, and what the robot understood, for the speech generator.

:class:`robochar.character.Character` calls these with its own state (action space, config, lead, RNG, memory); they
keep none.
"""

from __future__ import annotations

from dataclasses import replace

from robochar.actions import FALLBACK_ACTION, ActionChoice, ActionValidationError, intent_desires, rank_actions
from robochar.actions.grounding import Grounding, ground
from robochar.actions.offers import combine, follow
from robochar.expression.understanding import Reading
from robochar.expression.voice import reading_for
from robochar.llm import LLMOutputError
from robochar.perception import category_arousals, category_valences
from robochar.perception.situation import act_of
from robochar.prompts.action import salvage_action_reply

__all__ = ["FACT_RELATIONS", "choose_action", "rank_offers", "turn_reading"]

#: Relations of the facts memory is asked for about a person the words name (who they are to the speaker).
FACT_RELATIONS = ("teacher", "friend", "family", "classmate", "colleague", "person", "fact", "event", "concern",
                  "likes", "dislikes", "comforted_by", "routine")


def rank_offers(space, config, lead: str, traits: dict[str, float], rng, grounder, memory, scene: list[str],
                appraisal, emotion, percept=None, hits=(), features=None) -> tuple[list[list], Grounding | None]:
    """The offered actions, best first, and what grounding read (None with grounding off, ``grounder`` None).

    With grounding the ranker scores every available action (the same jitter draws), then the request's or a
    retrieved memory's proposal goes first (:func:`robochar.actions.offers.combine`).

    Args:
        space: The :class:`robochar.actions.ActionSpace`; config: the ``CharacterConfig``; lead: the lead that
            runs; traits: the trait levels in [0, 1]; rng: the character's RNG (the ranking jitter); grounder: a
            :class:`robochar.actions.grounding.Grounder` or None; memory: the store or None.
        scene, appraisal, emotion, percept, hits, features: The turn's scene objects, appraisal, emotion, percept,
            retrieved memories and perception features.
    """
    cfg = config
    desires = intent_desires(appraisal, emotion, traits, cfg.ranking)
    act = None
    if percept is not None:
        act = features.act if features is not None else act_of(percept.utterance)
        if act in ("greeting", "farewell"):  # a hello or a goodbye calls for a greeting gesture first
            desires["greet"] = max(desires.get("greet", 0.0), cfg.ranking.greeting_desire)
    if grounder is None or percept is None:
        return rank_actions(space, scene, desires, rng, cfg.ranking), None
    every = rank_actions(space, scene, desires, rng,
                         replace(cfg.ranking, candidates=len(space.actions)))
    # states shown by a term of the words or cues (not only by the prototype back-off, "~...") shape the offer
    evidence = (features.situation or {}).get("evidence") or {} if features is not None else {}
    states = [st for st in (features.states if features is not None else [])
              if any(not e.startswith("~") for e in evidence.get(st, []))]
    needs = list((features.situation or {}).get("needs") or []) if features is not None else []
    known = (memory.known_about(percept.speaker)
             if memory is not None and cfg.known_preferences and percept.speaker else [])
    g = ground(grounder, percept.utterance, hits, scene, percept.time.hour, {n: s for n, s in every},
               states=states, needs=needs, act=act, speaker=percept.speaker, known=known, desires=desires)
    if lead != "llm":
        # gestures of one moment only (GroundingConfig.situational: the playful door block as someone leaves,
        # moving things about when asked): not offered in another
        only = {a: set(acts) for a, acts in cfg.grounding_config.situational}
        asked = g.request.get("action") if g.request else None
        every = [s for s in every if s[0] not in only or act in only[s[0]] or s[0] == asked]
    if act == "farewell" and g.request is None and lead != "llm":
        # the person is leaving: nothing is served; what memory says they need to take is handed over, or the
        # robot only speaks or sees them off (GroundingConfig.leaving_intents). An LLM that leads is offered
        # everything, with grounding's reading as advice.
        keep = set(cfg.grounding_config.leaving_intents)
        if g.first is not None and not g.first.get("agreed"):
            g.notes.append(f"leaving: {g.first['action']} not offered (nothing is served to someone leaving)")
            g.first = None
        every = [s for s in every if s[0] == FALLBACK_ACTION or (g.first or {}).get("action") == s[0]
                 or set(space.actions[s[0]].intents) & keep]
    if lead == "llm":  # every action the scene allows; grounding's first offer on top, as advice
        gcfg = replace(cfg.grounding_config, request_offer="first", agreed_offer="first")
        return combine(every, g, len(every), FALLBACK_ACTION, gcfg), g
    return combine(every, g, cfg.ranking.candidates, FALLBACK_ACTION, cfg.grounding_config), g


def choose_action(llm, space, names: list[str], scene: list[str], schema, messages, asked: bool, lead: str,
                  notes: list[str], grounding: Grounding | None = None,
                  ask_llm: bool = True) -> tuple[ActionChoice, str, str, str, bool]:
    """LLM call 2 and its validation: (choice, action provenance, thought, speech, whether the reply failed).

    A reply still invalid after the LLM layer's repairs is salvaged from its raw text; an invalid action is repaired
    or falls back to :data:`robochar.actions.FALLBACK_ACTION`; grounding's arguments are then followed
    (:func:`robochar.actions.offers.follow`). ``asked``: the reply holds the robot's speech; ``names``: the offered
    actions, the ranker's first offer first; ``notes``: the turn's notes, added to. ``ask_llm`` False (one action
    offered, ``CharacterConfig.calls = "needed"``): the LLM is not called; the choice is the first offer with
    grounding's arguments (validated, else repaired, as a reply's), provenance ``first_offer``, and no thought or
    speech (the structure composes them); a note says so.
    """
    failed = False
    if not ask_llm:
        first = grounding.first if grounding is not None else None
        name, thought, speech = names[0], "", ""
        args = dict(first["args"]) if first is not None and first["action"] == name else {}
        notes.append(f"action LLM call skipped (calls=needed): {name} is the only action offered, the structure "
                     f"chose it")
    else:
        try:
            reply = llm.call(stage="action", schema=schema, messages=messages)
            action = reply.action.model_dump()
            name, args = action.pop("name"), action
            thought, speech = reply.thought.strip(), (reply.speech.strip() if asked else "")
        except LLMOutputError as err:
            failed = True
            name, args, thought, speech = salvage_action_reply(err.raw_text)
            notes.append(f"action LLM reply invalid after repairs ({'; '.join(err.errors)}); salvaging raw text")
    # Where the action came from (trace.ACTION_PROVENANCES). The reply schema holds a valid reply to the offered
    # actions and their allowed values, so a repair only ever follows a salvaged reply.
    try:
        choice = space.validate(name, args, scene)
        action_prov = "fallback" if failed else "first_offer" if choice.name == names[0] else "llm"
    except ActionValidationError as err:
        choice = space.repair(name, args, scene)
        if choice is not None:
            action_prov = "repaired"
            notes.append(f"action repaired: {'; '.join(choice.notes)}")
        else:
            action_prov = "fallback"
            reason = f"invalid action {name!r} with {args!r}: {err}"
            choice = ActionChoice(FALLBACK_ACTION, {}, fallback_reason=reason)
            notes.append(f"fell back to {FALLBACK_ACTION}: {reason}")
    if grounding is not None:
        before = len(grounding.notes)
        choice = follow(choice, grounding, space, scene, keep_args=lead == "llm")
        notes.extend(f"grounding: {n}" for n in grounding.notes[before:])
    return choice, action_prov, thought, speech, failed


def turn_reading(percept, appraisal, emotion, choice, grounding, features, hits, space, memory, lead: str,
                 feel: bool) -> Reading:
    """What the robot understood this turn, for the speech generator (:mod:`robochar.expression.voice`):
    perception's act and states, the appraisal's emotion, valence and sarcasm (``feel``: emotion on), the chosen
    action, grounding, this turn's memories (``hits``) and what ``memory`` holds about the people the words name."""
    # the structure leads with perception's own reading of the emotion; an LLM that leads, with its appraisal
    named = appraisal.human_emotion if lead == "llm" or features is None else features.emotion
    facts = None
    if memory is not None:
        def facts(name):
            return memory.known_about(name, FACT_RELATIONS)
    return reading_for(
        percept.speaker, percept.utterance,
        act=features.act if features is not None else act_of(percept.utterance),
        emotion=named if feel else None, valence=appraisal.human_valence if feel else None,
        emotion_valence=category_valences().get(named or "") if feel else None,
        emotion_arousal=category_arousals().get(named or "") if feel else None,
        sarcasm=bool(appraisal.sarcasm) if feel else False,
        states=(grounding.states if grounding is not None else []) if feel else [],
        action=choice.name, args=choice.args, intents=space.actions[choice.name].intents,
        grounding=None if grounding is None else grounding.to_dict(), hits=hits, facts_about=facts,
        robot_emotion=emotion.name if emotion else None, hour=percept.time.hour,
        descriptions={o: m.get("description", "") for o, m in space.objects.items()
                      if o in percept.scene_objects})
