"""Grounding the offered actions in what the robot is asked, perceives and remembers.

Two inputs move an action (with its arguments) to the head of the list the ranker offers the LLM:

1. **A request** in the person's words ("Could you make me a cocoa?", "Pour me a lemonade", "I'd like a tea"):
   read by :func:`read_request` from request markers (an imperative verb first, "can you ...", "could you ...",
   "please ...", "I'd like ...", "I want ...") and matched to the scene's objects (their names and descriptions,
   then the offline embedder for a semantic match) and to the actions (their names and descriptions). A sentence
   without a marker ("That went so well.") yields no request.
2. **Memories retrieved this turn** (:func:`read_memories`): an object a memory names that is in the scene is
   proposed (the student ID she forgot before, a liked drink, what comforted the person); what the person dislikes
   or may not have (a negated mention, "no caffeine after 6 pm" when it is after 6 pm) is vetoed. A vetoed request is
   answered with another value of the same kind (a liked one first) and the reason is recorded.

:class:`robochar.actions.grounder.Grounder` reads them (its markers, thresholds and weights:
:class:`robochar.actions.grounding_config.GroundingConfig`); :func:`ground` picks the first offer from what it read;
:mod:`robochar.actions.offers` combines them with the ranker's scores; the LLM still chooses.
No story-specific word lists: everything is matched against the action space and the story's objects.
"""

from __future__ import annotations

import re
from dataclasses import asdict, dataclass, field

from robochar.actions.grounder import NOT_OFFERED, STOP, WORD, Grounder, words
from robochar.actions.grounding_config import AGREED_OFFERS, REQUEST_OFFERS, GroundingConfig


@dataclass
class Grounding:
    """What grounding read this turn (serialised as ``StepTrace.grounding``).

    Attributes:
        request: The request read ({text, action, args, score}) or None; a vetoed one has ``vetoed_by``, ``reason``
            and ``alternative`` (the action and args offered instead, or None).
        proposals: Memory proposals [{action, args, memory_id, text, score}], best first.
        perceived: Proposals from what perception read of the person's state [{action, args, state, needs, score}]
            (a tired person: a tea; a hungry one: food), best first.
        states: The person's states perception read this turn (tired, hungry, ...).
        recalled: How many memories were retrieved this turn (0: the robot knows nothing of the context).
        vetoes: [{object, memory_id, reason}].
        first: The action offered first because of grounding ({action, args, source, why}) or None.
        followed_request, followed_memory, followed_perception: Whether the chosen action (with its args) is the
            request's / the best memory proposal's / the best perceived-state proposal's (None when there was none).
        notes: Decisions taken after the LLM's reply (proposed arguments used).
    """

    request: dict | None = None
    proposals: list[dict] = field(default_factory=list)
    perceived: list[dict] = field(default_factory=list)
    states: list[str] = field(default_factory=list)
    recalled: int | None = None
    vetoes: list[dict] = field(default_factory=list)
    first: dict | None = None
    followed_request: bool | None = None
    followed_memory: bool | None = None
    followed_perception: bool | None = None
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "Grounding":
        return cls(**{k: v for k, v in d.items() if k in cls.__dataclass_fields__})


def _takes_along(grounder: Grounder, proposal: dict) -> bool:
    """A proposal hands over an item (kind ``item``: what a person takes along), not food, a drink or a tool."""
    kinds = {grounder.space.objects.get(v, {}).get("kind") for v in proposal["args"].values() if isinstance(v, str)}
    return proposal["action"] == "hand_over" and kinds == {"item"}


def ground(grounder: Grounder, utterance: str, hits, scene: list[str], hour: float | None,
           scores: dict, states: list[str] = (), needs: list[str] = (), act: str | None = None,
           speaker: str | None = None, known=(), desires: dict | None = None) -> Grounding:
    """Read the request, the memories and the perceived states of one turn (``scores``: the ranker's score of every
    available action; ``states`` and ``needs``: perception's situation reading). The first offer is the request's
    (or its alternative), else the best memory proposal (one that also meets a perceived need first), else the best
    proposal for the perceived state. A memory proposal is ``agreed`` (offered alone, ``GroundingConfig.agreed_offer``)
    when it is also what the perceived state needs, or an item to take along when the words take leave (``act``:
    perception's dialogue act, ``farewell``), or when it serves the intent the moment calls for most (``desires``: the
    ranker's intent desires; its strongest intent among the proposal's action's intents). ``known``: what memory knows of the speaker's likes and dislikes
    whether or not this turn retrieved it (``MemoryStore.known_about``); it proposes and vetoes after the retrieved
    memories and does not count as recalled."""
    g = Grounding()
    hits = list(hits)
    g.recalled = len(hits)
    hits += [k for k in known if k.id not in {h.id for h in hits}]
    g.request = grounder.read_request(utterance, scene)
    g.proposals, g.vetoes = grounder.read_memories(hits, scene, hour, scores, speaker)
    if act != "farewell":
        # what a person takes along (an item: an ID card, keys, a letter) is handed over as they leave, not when
        # they come home or sit down
        g.proposals = [p for p in g.proposals if not _takes_along(grounder, p)]
    elif not any(p.get("agreed") for p in g.proposals):
        # leaving: what they need to take goes first
        g.proposals.sort(key=lambda p: not _takes_along(grounder, p))
    usual = re.search(grounder.config.usual_pattern, (utterance or "").lower()) if g.request is None else None
    routine = [p for p in g.proposals if usual and re.search(grounder.config.routine_pattern,
                                                              p.get("text", "").lower())]
    if routine:  # "The usual, please.": what memory says they have as a routine
        p = routine[0]
        g.request = {"text": usual.group(0), "action": p["action"], "args": dict(p["args"]), "score": 1.0,
                     "objects": [v for v in p["args"].values() if isinstance(v, str)], "specific": True,
                     "memory_id": p["memory_id"]}
    vetoed = {v["object"]: v for v in g.vetoes}
    g.states = list(states)
    if states:
        g.perceived = grounder.read_states(list(states), list(needs), scene, set(vetoed))
        meets = {(p["action"], tuple(sorted(p["args"].items()))) for p in g.perceived}
        g.proposals.sort(key=lambda p: (p["action"], tuple(sorted(p["args"].items()))) not in meets)
    if g.request is not None and not g.request["specific"]:  # "a drink": the one the robot remembers they like
        for arg, value in g.request["args"].items():
            kind = grounder.space.objects.get(value, {}).get("kind") if isinstance(value, str) else None
            liked = [p for p in g.proposals if p["args"].get(arg) not in (None, value)
                     and grounder.space.objects.get(p["args"][arg], {}).get("kind") == kind
                     and grounder.arg_for(g.request["action"], p["args"][arg], scene) == arg]
            if kind and liked:
                g.request["args"][arg] = liked[0]["args"][arg]
                g.request["memory_id"] = liked[0]["memory_id"]
    if g.request is not None:
        # only what is offered can speak against a request: a remembered dislike of the glass or the cup it is
        # served in (a container, fixture, region or tool) does not refuse the drink that was asked for; a rule
        # (health, safety: "he must not lift the kettle") refuses whatever it names
        against = [vetoed[v] for v in g.request["args"].values() if v in vetoed and isinstance(v, str)
                   and (grounder.space.objects.get(v, {}).get("kind") not in NOT_OFFERED or vetoed[v].get("hard"))]
        if against:
            liked = [o for p in g.proposals for o in p["args"].values()]
            named = grounder.memory_named(against[0].get("text", ""), scene)
            alt = grounder.alternative(g.request, set(vetoed), named + liked, scene)
            g.request.update(vetoed_by=against[0]["memory_id"], reason=against[0]["reason"], alternative=alt)
            if alt is not None:
                g.first = {**alt, "source": "request", "why": f"asked for {g.request['text']!r}, but you remember: "
                           f"{against[0]['reason']}"}
        else:
            g.first = {"action": g.request["action"], "args": dict(g.request["args"]), "source": "request",
                       "why": f"asked: {g.request['text']!r}"}
    if g.first is None and g.proposals and g.perceived and act != "farewell":
        # what the person needs now comes before what they once liked: with no memory proposal that meets the
        # perceived need, the need's proposal goes first, given with the liked object of its kind if one is remembered
        met = {(q["action"], tuple(sorted(q["args"].items()))) for q in g.perceived}
        if not any((p["action"], tuple(sorted(p["args"].items()))) in met for p in g.proposals):
            need = g.perceived[0]
            kinds = {grounder.space.objects.get(v, {}).get("kind") for v in need["args"].values()} - {None}
            same = [p for p in g.proposals if p["action"] == need["action"] and any(
                grounder.space.objects.get(v, {}).get("kind") in kinds for v in p["args"].values())]
            if same:
                p = same[0]
                g.first = {"action": p["action"], "args": dict(p["args"]), "source": "memory",
                           "memory_id": p["memory_id"], "agreed": True,
                           "why": f"you remember: {p['text']}; and {' and '.join(g.states)} now"}
            else:
                g.first = {"action": need["action"], "args": dict(need["args"]), "source": "perception",
                           "why": f"{' and '.join(need['states'])}: {', '.join(need['needs'])} helps"}
    top = max(desires, key=lambda i: (desires[i], i)) if desires else None
    serves = [p for p in g.proposals if top and top in grounder.space.actions[p["action"]].intents]
    if g.first is None and g.proposals:
        # what memory proposes that also serves what the moment calls for most (the ranker's strongest intent:
        # comfort when she is down, celebrate when she is up) goes first, agreed; else the best-scored proposal
        p = serves[0] if serves and act != "farewell" else g.proposals[0]
        g.first = {"action": p["action"], "args": dict(p["args"]), "source": "memory", "memory_id": p["memory_id"],
                   "why": f"you remember: {p['text']}"}
        if (p["action"], tuple(sorted(p["args"].items()))) in {(q["action"], tuple(sorted(q["args"].items())))
                                                               for q in g.perceived}:
            g.first.update(agreed=True, why=f"you remember: {p['text']}; and {' and '.join(g.states)} now")
        elif p in serves and act != "farewell":
            g.first.update(agreed=True, why=f"you remember: {p['text']}; and {top} is what this moment calls for")
        elif act == "farewell" and any(grounder.space.objects.get(v, {}).get("kind") in ("item", "tool")
                                       for v in p["args"].values()):
            # taking leave is the moment to hand over what the person needs to take along
            g.first.update(agreed=True, why=f"you remember: {p['text']}; and leaving now")
    if g.first is None and g.perceived:
        p = g.perceived[0]
        g.first = {"action": p["action"], "args": dict(p["args"]), "source": "perception",
                   "why": f"{' and '.join(p['states'])}: {', '.join(p['needs'])} helps"}
    return g
