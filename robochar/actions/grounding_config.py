"""The grounding stage's markers, thresholds and weights (:class:`GroundingConfig`), and the ways a request and
an agreed proposal may be offered (:data:`REQUEST_OFFERS`, :data:`AGREED_OFFERS`).
"""

from __future__ import annotations

import re
from typing import Literal

from robochar.util.configs import config_dataclass

REQUEST_OFFERS = ("only", "or_decline", "first")
AGREED_OFFERS = ("only", "first")


@config_dataclass
class GroundingConfig:
    """Markers, thresholds and weights of the grounding stage.

    Attributes:
        request_verbs: Verbs that make an imperative or a "can you ..." a request for an action.
        openers: Polite request openers ("can you", ...); followed by a verb.
        wishes: First-person wishes ("i'd like", ...); followed by what is wished for.
        fillers: Words skipped at the start of a clause ("hey", "ok", ...).
        negations: Words that, shortly before an object in a memory, make it a veto.
        negation_window: Words after a negation within which an object or a rule term is vetoed.
        preference_words: The negations that state a taste, not a rule ("hates", "dislikes"): their vetoes are
            advice to an LLM that leads, never a hard rule (a negated rule, "no caffeine after 6 pm", is one).
        rule_verbs: Verbs of taking something that a rule's term skips ("must not have caffeine": the term is
            "caffeine", not "have").
        kind_actions: Object kind -> actions that give the person such an object, preferred first (a drink poured
            from a vessel other than itself is brewed, ``brewed_action``; one that is its own vessel is poured).
        kind_words: Object kind -> words that ask for any object of that kind ("something to eat": food).
        brewed_action, poured_action: The actions of drinks with and without a separate vessel.
        semantic_object_min: Least cosine of a request's words to an object's name and description.
        semantic_object_margin: Least lead of the best object's cosine over the next one's.
        semantic_rule_min: Least cosine of a rule's term ("caffeine") to an object's description for a veto.
        liked_relations: Semantic relations whose object is proposed.
        reacted_min: Least reaction valence for an own turn's objects to be proposed again.
        request_margin, memory_margin: Score added above the ranker's best for a request's and a memory's offer.
        rank_weight: Weight of the ranker's score of a proposal's action; a proposal scores the memory's retrieval
            score (relevance, importance, recency: what the memory system says matters now) plus this times that.
        own_turn_weight: Factor on the score of a proposal from one of the robot's own turns (what helped then is a
            weaker cue than what it knows about the person, and would otherwise repeat itself).
        request_offer: How an explicit request is offered: ``only`` (the requested action alone, or its alternative
            when a memory speaks against it: the structure honours it; the LLM still writes the words and may decline
            in them), ``or_decline`` (that and ``speak_only``, so the LLM may decline by not acting: measured on the
            embedded model, it took that way out in 3 of 4 requests of a check story), or ``first`` (offered first
            among the ranker's offers: for a capable LLM).
        agreed_offer: When a memory's proposal is also what the perceived state needs (the tea she likes, and she
            looks tired): ``only`` (offered alone, as a request is) or ``first`` (first among the ranker's offers).
        allergy_pattern: Regular expression (lower-cased memory sentence) of an allergy ("allergic to nuts", "a
            peanut allergy"; group ``what``): every scene object whose name or description holds what it names is
            vetoed, as a rule (hard).
        usual_pattern: Regular expression (lower-cased words) of asking for "the usual" ("my usual", "same as
            always", "same again"): with no request read otherwise, what a memory proposal whose text tells a routine
            (``routine_pattern``: "every morning", "always", "her usual") offers is the request.
        routine_pattern: See ``usual_pattern``.
        leaving_intents: When the words take leave and ask for nothing, the actions offered are those with one of
            these intents (a goodbye, an acknowledgement), plus the hand-over of what memory says the person needs to
            take: nothing is served to someone walking out of the door.
        situational: (action, dialogue acts) pairs: an action offered only on those acts of the words, unless asked
            for (the playful door block as someone leaves; moving things about when asked), on lead ``structure``.
    """

    request_verbs: tuple[str, ...] = ("make", "bring", "give", "pour", "open", "get", "hand", "fetch", "dance",
                                      "brew", "serve", "pass", "slide", "show", "hold", "wave", "stir", "grab")
    openers: tuple[str, ...] = ("can you", "could you", "would you", "will you", "can u")
    wishes: tuple[str, ...] = ("i'd like", "i would like", "i want", "i'd love", "i would love", "i need",
                               "could i have", "can i have", "may i have", "could i get", "can i get")
    fillers: tuple[str, ...] = ("hey", "hi", "ok", "okay", "so", "oh", "well", "and", "now", "robot", "um")
    negations: tuple[str, ...] = ("not", "no", "never", "don't", "doesn't", "won't", "can't", "dislike", "dislikes",
                                  "hate", "hates", "allergic", "avoid", "avoids", "without", "anymore")
    negation_window: int = 4
    preference_words: tuple[str, ...] = ("dislike", "dislikes", "hate", "hates")
    rule_verbs: tuple[str, ...] = ("have", "take", "drink", "drinks", "eat", "eats", "touch", "get", "use", "any")
    kind_actions: tuple[tuple[str, tuple[str, ...]], ...] = (
        ("food", ("serve_dish", "slide_plate", "hand_over")), ("item", ("hand_over", "fetch")),
        ("container", ("hand_over", "fetch")), ("tool", ("hand_over", "hold_up")))
    kind_words: tuple[tuple[str, tuple[str, ...]], ...] = (
        ("food", ("eat", "meal", "snack", "bite", "breakfast", "lunch", "dinner", "supper")),
        ("drink", ("beverage", "thirsty")))
    brewed_action: str = "brew_drink"
    poured_action: str = "pour"
    semantic_object_min: float = 0.45
    semantic_object_margin: float = 0.08
    semantic_rule_min: float = 0.5
    liked_relations: tuple[str, ...] = ("likes", "comforted_by", "routine")
    reacted_min: float = 0.3
    request_margin: float = 2.0
    memory_margin: float = 1.0
    rank_weight: float = 1.0
    own_turn_weight: float = 0.5
    request_offer: Literal["only", "or_decline", "first"] = "only"  # REQUEST_OFFERS
    agreed_offer: Literal["only", "first"] = "only"  # AGREED_OFFERS
    leaving_intents: tuple[str, ...] = ("greet", "acknowledge")
    allergy_pattern: str = (r"\ballerg(?:ic|y|ies)\s+(?:to\s+)?(?P<what>[a-z]+(?:\s+(?:and|or)\s+[a-z]+)?)|"
                            r"\b(?P<what2>[a-z]+)\s+allerg(?:y|ies)\b")
    usual_pattern: str = (r"\b(?:the|my|our)\s+usual\b|\bthe\s+regular\b|\bsame\s+as\s+(?:always|usual|ever)\b|"
                          r"\b(?:the\s+)?same\s+again\b")
    routine_pattern: str = (r"\busual\b|\bevery\s+(?:single\s+)?(?:morning|day|evening|night|afternoon|time)\b|"
                            r"\balways\b|\bregular(?:ly)?\b|\bhabit\b|\broutine\b|\bnever\s+without\b")
    situational: tuple[tuple[str, tuple[str, ...]], ...] = (("block_door", ("farewell",)),
                                                            ("pick_and_place", ("request",)))

    def __post_init__(self) -> None:
        for name, groups in (("allergy_pattern", ("what", "what2")), ("usual_pattern", ()), ("routine_pattern", ())):
            try:
                rx = re.compile(getattr(self, name))
            except re.error as err:
                raise ValueError(f"GroundingConfig.{name} must be a regular expression ({err})") from None
            if groups and not set(groups) & set(rx.groupindex):
                raise ValueError(f"GroundingConfig.{name} must have a group named one of {list(groups)}")
