"""The ``as_person`` hard fault: the reply speaks as the person instead of to them. Used by
:func:`robochar.expression.guard.hard_fault` (narration, the other fault of address, is
:mod:`robochar.expression.guard_narration`).

The robot's own first person is speech ("I'll put the kettle on", "I'm so proud of you", "I dropped a spoon"); the
person's is not: their body and states ("my knee", "I'm starving"), their life and belongings ("my boss", "I forgot
my student ID"), their news ("I passed!", "I got fired"), their plans and lines (their words said back as one's
own), their side of a request ("Can you make me a coffee?", "Thanks for the tea"), and talk to the robot ("Thanks,
robot").
"""

from __future__ import annotations

import re
from typing import Annotated

from pydantic import Field

from robochar.util.configs import config_dataclass
from robochar.expression.guard_echo import (bare_word, request_echoed, robot_called, without_quotes_and_idioms,
                                           word_run)
from robochar.expression.guard_echo import own_words_echoed as _echoed
from robochar.expression.guard_narration import ROBOT_NOUNS
from robochar.expression.guard_words import WordsConfig, concepts, names, sentences, stem, tokens

_ROBOT_VERBS = """
make put bring get brew pour heat warm cook bake fetch pass hand set serve leave keep save stay wait help call ring
check remind turn switch clean wash wipe rinse chop stir whip fill grab find look take hold open close move mix
boil toast fry count read sing tell say ask answer promise bet guess think know hope wish wonder believe love like
miss smell notice spot see hear understand mean agree start prepare run pack cut slice lay order play watch be sit
stand listen come bring give show fix sort clear work
"""
_ROBOT_WORDS = ("proud sorry glad happy here sure ready done afraid impressed listening coming honoured honored "
                "delighted thrilled excited curious right okay fine")
_PERSON_ONLY = """
knee knees back head legs leg feet foot stomach tummy throat ankle neck shoulder shoulders tooth teeth eyes period
mum mother mom dad father husband wife son daughter kids children boyfriend girlfriend partner sister brother
grandma grandmother grandpa grandfather granny nan family parents boss job shift exam exams test homework class
teacher school flight bus train car keys phone pills tablets medicine insulin inhaler appointment doctor interview
final finals essay thesis dissertation deadline presentation audition results wallet commute id passport purse
handbag schoolbag backpack rucksack coat jacket scarf gloves umbrella glasses ticket badge lanyard laptop charger
notebook uniform trainers lunchbox traffic work payslip colleague colleagues coworker manager landlord rent salary
lecturer professor tutor coach headache migraine cramps hangover licence license tongue lip lips toe toes nose ear
ears chest hip hips skin face hair belly cheeks chin forehead
"""
_PERSON_STATES = ("starving hungry exhausted knackered shattered sleepy tired sick ill hungover drunk pregnant "
                  "jetlagged sunburnt injured sore soaked drenched freezing stuffed dizzy nauseous poorly "
                  "bloated full")
_PERSON_NEWS = ("passed failed graduated aced flunked dumped fired sacked promoted engaged hired married divorced "
                "scored into")
_FEELINGS = ("nervous scared worried anxious afraid happy sad excited proud sorry glad upset angry cross thrilled "
             "delighted relieved heartbroken gutted devastated lonely jealous curious bit little")
_AUX = ("am 'm will 'll shall 've 'd would do did don't didn't can can't won't could couldn't should must may might "
        "be being been was wasn't just so really also still not never already totally actually finally truly "
        "always now then even gonna going to absolutely definitely rather better ever probably honestly barely hardly "
        "almost nearly simply only")


def _words(text: str) -> tuple[str, ...]:
    return tuple(text.split())


@config_dataclass
class AddressConfig:
    """When a reply speaks as the person instead of to them.

    Attributes:
        robot_nouns: Words for the robot; as a vocative they talk to the robot ("Thanks, robot").
        robot_vocative: Regular expression (``{nouns}``: ``robot_nouns``) of the robot called by name.
        robot_request: Regular expression (``{service}``: ``service_verbs``) of asking the robot's service for
            oneself ("can you make me ...").
        robot_verbs: Verbs (base forms) the robot does in the first person without taking the person's place
            ("I'll put the kettle on", "I know", "I won't ask").
        news_forms: Forms of robot verbs that tell the person's news instead ("I got the job"): not the robot's.
        robot_words: Words after "I'm" that are the robot's own state ("I'm so proud of you", "I'm here").
        person_only: What only a person has ("my knee", "my shift", "my mum"): "my" before one is as the person.
        possessive_gap: Words allowed between "my" and such a noun ("my poor old knee"); in a clause with "I"
            and a verb that is not the robot's, such a noun anywhere is as the person ("I'm late, the bus broke down").
        role_nouns: Nouns of ``person_only`` that are the robot's too after a copula ("That's my job", "Cooking
            isn't my work") ...
        copulas: ... one of these before "my".
        other_owners: Possessives before such a noun that make it someone else's ("I spy a girl who finished her
            homework").
        ambiguous_nouns: Words of ``person_only`` that are also the robot's ("I'll be back", "I'll phone the
            doctor"): only "my" before them is as the person.
        person_states: Bodily states only a person is in: "I'm starving", "I'm so full" are as the person (not
            when "of" follows: "I'm full of ideas").
        person_verbs: What only a person does in the first person, as the clause's verb: eating ("I couldn't eat
            another bite"), unless one of ``inability`` comes before it or "if" before "I" ("I can't eat, but ...").
        inability: See ``person_verbs``.
        person_news: The person's news told in the first person ("I passed!", "I passed my test") ...
        news_followers: ... when the clause ends there or goes on with one of these words (after one of
            ``news_determiners`` only when what follows is one of ``person_only`` or ``news_objects``: "I passed
            the exam", "I scored two goals", not "I passed the salt"); after one of
            ``news_forms`` the news counts whatever follows ("I got fired today").
        news_determiners: See ``news_followers``.
        news_objects: See ``news_followers``: what a person passes, scores or fails besides ``person_only``.
        feelings: Feelings the robot may share ("I'm a bit nervous myself"): not counted as the person's content;
            after one, a noun of ``person_only`` is not as the person ("I'm so relieved the exam went well"), nor
            are the words of a new clause (from one of ``clause_openers``).
        catenatives: Verbs before "to" and another verb ("I'll want to hear ..."): the verb after "to" is the one
            judged.
        clause_openers: See ``feelings``.
        auxiliaries: Auxiliaries, negations and adverbs skipped between "I" and the verb.
        first_person: First-person subject tokens.
        addressed: Tokens that show a clause is said to someone ("you", "your"): not checked for the first person,
            nor a request for what holds one ("I'd love a photo of your cake").
        request_patterns: Regular expressions (lower-cased reply) of the person's side of a request, with a
            ``what`` group: thanking for it ("Thanks for the tea", "Thanks for making me pancakes"), asking for it
            ("Could I have a biscuit?", not "Can I get you ...", "I'll have the chicken, please"),
            "I'd love a cup of tea"); as the person when ``what`` shares a concept with their words or cues and the
            person is not named (thanking them back: "Thanks for the help, Liam").
        giving_patterns: Regular expressions (lower-cased utterance) of the person giving the robot something ("I
            made you a drawing", "a present for you"): the robot's thanks are then its own, not the person's.
        clause_split: Regular expression splitting a sentence into clauses: a clause with "you" is said to the
            person ("I'm off to work, see you tonight" still speaks as the person in its first clause).
        service_verbs: Verbs of the robot's service; "can you <verb> me ..." is the person's request.
        min_shared: A first-person clause sharing at least this many concepts with the person's own statements (the
            utterance's sentences that are neither questions nor said to the robot) speaks as the person.
        line_echo: A reply repeating at least this share of a person's utterance (of at least ``line_min_words``
            words) as one run, the run making at least ``line_reply_share`` of the reply, says the person's line
            (a few of their words quoted inside a longer reply are not).
        line_reply_share: See ``line_echo``.
        line_min_words: Shortest utterance checked for ``line_echo``.
        echo_words: A statement of the reply (not a question, not quoted) that repeats this many of the person's
            words in a row, among them one of ``echo_first_person`` ("My in-laws are coming at six", "Please tell me you
            made coffee"), says the person's own words as the robot's; in a script written without spaces,
            ``echo_chars`` letters in a row of one of their sentences do.
        echo_first_person: The person's words for themselves.
        short_echo_words: A statement repeating at least this many of the person's words in a row, with "my",
            "mine", "myself" or "our", and at least ``short_echo_share`` of a short utterance, says it as its own ("You
            remembered my allergy, thank you!" to "You remembered my allergy!") ...
        short_echo_share: ... see ``short_echo_words``.
        idioms: Regular expressions (lower-cased reply) of fixed phrases with "my" that are the robot's own ("my
            lips are sealed", "my pleasure"): left out before the first-person checks.
        trailing_off: Regular expression of an utterance trailing off (an ellipsis or a dash at its end) ...
        continuation: ... and of a reply that goes on with it (opening with an ellipsis, or a lower-case "and",
            "but", "so", "then" or "because"): the reply finishes the person's sentence as them.
        request_echo: Regular expression (lower-cased text) of a request to someone ("could you ...", "can you
            please ..."; group ``what``): a reply asking what the person asked of the robot, sharing at least
            ``request_share`` of its concepts (and two), makes the person's request.
        request_share: See ``request_echo``.
        robot_name_patterns: Regular expressions (cues as written) naming the robot (group ``name``: "the robot,
            whose name is Juno", "a robot called Pip"): that name called in the reply talks to the robot, as do
            ``robot_names``.
        robot_names: The robot's own names (set by the pipeline: the character's name); never the speaker's.
    """

    robot_nouns: tuple[str, ...] = ROBOT_NOUNS
    robot_vocative: str = (r"(?:^|[,.!?;:]\s*|\b(?:thanks|thank you|cheers|sorry|hey|oh|love you)[,!]?\s+)(?:my\s+)?"
                           r"(?:dear\s+|little\s+|good\s+)?(?:{nouns})\s*(?:[,!?.]|$)")
    robot_request: str = r"\b(?:can|could|would|will)\s+you\s+(?:please\s+)?(?:{service})\s+(?:me|us)\b"
    robot_verbs: tuple[str, ...] = _words(_ROBOT_VERBS)
    news_forms: tuple[str, ...] = ("got", "gotten")
    robot_words: tuple[str, ...] = _words(_ROBOT_WORDS)
    person_only: tuple[str, ...] = _words(_PERSON_ONLY)
    possessive_gap: Annotated[int, Field(ge=0)] = 2
    other_owners: tuple[str, ...] = ("her", "his", "their", "your", "its", "our")
    role_nouns: tuple[str, ...] = ("job", "work")
    copulas: tuple[str, ...] = ("is", "isn't", "was", "wasn't", "that's", "it's", "what's", "'s")
    ambiguous_nouns: tuple[str, ...] = ("back", "head", "test", "train", "class", "final", "date", "results",
                                        "phone", "keys", "car", "period", "doctor", "school", "family")
    person_states: tuple[str, ...] = _words(_PERSON_STATES)
    person_verbs: tuple[str, ...] = ("eat", "ate", "eaten", "swallow", "chew", "gulp")
    inability: tuple[str, ...] = ("can't", "cannot", "don't", "never", "wish")
    person_news: tuple[str, ...] = _words(_PERSON_NEWS)
    news_followers: tuple[str, ...] = ("my", "the", "first", "again", "everything", "all", "with", "today", "a", "an",
                                       "two", "three", "four", "five")
    news_determiners: tuple[str, ...] = ("the", "a", "an", "two", "three", "four", "five")
    news_objects: tuple[str, ...] = ("goal", "goals", "match", "race", "game", "degree", "course", "module", "audition",
                                     "interview", "driving", "theory", "assessment", "trial", "tryout", "tryouts")
    feelings: tuple[str, ...] = _words(_FEELINGS)
    catenatives: tuple[str, ...] = ("want", "need", "love", "like", "hope", "wish", "plan", "try", "mean", "wait",
                                    "remember", "forget")
    clause_openers: tuple[str, ...] = ("the", "that", "when", "if", "because", "how", "this", "it")
    auxiliaries: tuple[str, ...] = _words(_AUX)
    first_person: tuple[str, ...] = ("i", "i'm", "i've", "i'll", "i'd", "my")
    addressed: tuple[str, ...] = ("you", "your", "yours", "yourself", "you're", "you've", "you'll", "you'd", "ya")
    request_patterns: tuple[str, ...] = (
        r"\b(?:thanks|thank\s+you|cheers)(?:\s+so\s+much)?\s+for\s+(?P<what>(?:the|my|this|that|your)\s+[\w' -]{2,30})",
        r"\b(?:thanks|thank\s+you|cheers)(?:\s+so\s+much)?\s+for\s+(?P<what>(?:making|cooking|baking|bringing|"
        r"getting|pouring|fetching|fixing|doing|warming|heating)\s+(?:me\s+|us\s+)?[\w' -]{2,30})",
        r"\b(?:can|could|may)\s+i\s+(?:please\s+)?(?:have|eat|get)\s+(?P<what>(?!you\b|your\b)[\w' -]{2,30})",
        r"\bi(?:'d|\s+would)\s+(?:love|like)\s+(?P<what>(?:a|an|some|the|another)\s+[\w' -]{2,30})",
        r"\bi\s+(?:want|fancy|need|could\s+use)\s+(?P<what>(?:a|an|some|another)\s+[\w' -]{2,30})",
        r"\bi(?:'ll|\s+will)\s+(?:have|take|go\s+for)\s+(?P<what>(?:the|a|an|some)\s+[\w' -]{2,30}?),?\s+"
        r"(?:please|thanks|thank\s+you)\b")
    giving_patterns: tuple[str, ...] = (
        r"\bfor\s+you\b", r"\bi\s+(?:made|drew|got|bought|brought|baked|wrote|painted|picked|found)\s+you\b",
        r"\bhere(?:'s|\s+is|\s+are)\s+(?:a|an|some|your)\b", r"\b(?:present|gift|surprise)\b")
    clause_split: str = r",\s+|;\s+|\s+-\s+|\s+(?:but|and)\s+"
    service_verbs: tuple[str, ...] = ("make", "get", "bring", "pour", "heat", "fetch", "cook", "brew", "fix", "pass",
                                      "hand", "warm", "grab", "serve", "bake", "toast", "fry", "boil")
    min_shared: Annotated[int, Field(ge=1)] = 1
    line_echo: Annotated[float, Field(gt=0.0, le=1.0)] = 0.8
    line_min_words: Annotated[int, Field(ge=2)] = 3
    line_reply_share: Annotated[float, Field(gt=0.0, le=1.0)] = 0.6
    echo_words: Annotated[int, Field(ge=3)] = 5
    echo_chars: Annotated[int, Field(ge=3)] = 6
    echo_first_person: tuple[str, ...] = ("i", "i'm", "i've", "i'd", "i'll", "me", "my", "mine", "myself", "we",
                                          "we're", "our", "us")
    short_echo_words: Annotated[int, Field(ge=2)] = 3
    short_echo_share: Annotated[float, Field(gt=0.0, le=1.0)] = 0.75
    idioms: tuple[str, ...] = (r"\bmy\s+lips\s+are\s+sealed\b", r"\bmy\s+pleasure\b", r"\bmy\s+bad\b",
                               r"\b(?:oh\s+)?my\s+(?:goodness|gosh|god|word|days)\b", r"\bmy\s+hands\s+are\s+tied\b",
                               r"\b(?:on|off)\s+the\s+top\s+of\s+my\s+head\b", r"\bmy\s+two\s+cents\b",
                               r"\bcross\s+my\s+heart\b", r"\bmy\s+heart\s+(?:goes\s+out|breaks)\b")
    trailing_off: str = r"(?:\.\.\.|\u2026|\s[-\u2013\u2014])\s*$"
    continuation: str = r"^\s*(?:\.\.\.|\u2026)|^\s*(?:and|but|so|then|because)\b"
    request_echo: str = (r"\b(?:could|can|would|will)\s+you\s+(?:please\s+|just\s+|maybe\s+)?(?P<what>[^.!?]{3,80})")
    request_share: Annotated[float, Field(gt=0.0, le=1.0)] = 0.6
    robot_name_patterns: tuple[str, ...] = (
        r"\b(?:robot|assistant|arm|machine)(?:'s\s+name\s+is|,?\s+(?:whose\s+name\s+is|named|called|known\s+as))\s+"
        r"(?P<name>[A-Z][\w'-]+)",)
    robot_names: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        for name in ("robot_vocative", "robot_request", "clause_split", "trailing_off", "continuation",
                     "request_echo"):
            _compiled(f"AddressConfig.{name} must be a regular expression", _filled(getattr(self, name), self))
        for name, group in (("idioms", None), ("robot_name_patterns", "name"), ("giving_patterns", None),
                            ("request_patterns", "what")):
            for pattern in getattr(self, name):
                rx = _compiled(f"AddressConfig.{name} must hold regular expressions", pattern)
                if group and group not in rx.groupindex:
                    raise ValueError(f"AddressConfig.{name} must each have a {group!r} group ({pattern!r})")


def _compiled(message: str, pattern: str) -> re.Pattern:
    """``pattern`` compiled, or a ValueError with ``message`` and the compiler's reason."""
    try:
        return re.compile(pattern)
    except re.error as err:
        raise ValueError(f"{message} ({err})") from None

def _filled(pattern: str, config: AddressConfig) -> str:
    """``pattern`` with ``{nouns}`` (the robot nouns) and ``{service}`` (the service verbs) filled in."""
    nouns = "|".join(re.escape(n) for n in sorted(config.robot_nouns, key=len, reverse=True))
    return pattern.replace("{nouns}", nouns).replace("{service}", "|".join(map(re.escape, config.service_verbs)))


def as_person(text: str, speaker: str = "", utterance: str = "", cues: str = "",
              config: AddressConfig = AddressConfig(), words: WordsConfig = WordsConfig()) -> str | None:
    """Why ``text`` speaks as the person instead of to them, or None.

    Talking to the robot ("Thanks, robot, ..."); the person's request or thanks for what they asked for ("Can you
    make me a coffee?", "Thanks for the pancakes", not the robot's thanks for a gift); saying most of the person's
    line; or, in a sentence not naming the person, outside its clauses said to them ("you"), a first-person clause
    about what is the person's: "my" before what only a person has ("my knee", "my shift", "my student ID"; not
    "that's my job"), their states and news ("I'm starving", "I got fired"), or "I" with a verb that is not the
    robot's own (not "I'll put ...", "I know", "I dropped a spoon") and either such a noun not someone else's ("I'm
    late, the bus broke down") or words of the person's own statements, not of their questions to the robot ("I'm
    so tired, I had such a long shift" after "I'm exhausted. That shift was twelve hours").
    """
    low = " ".join((text or "").lower().replace("\u2019", "'").split())
    vocative = re.search(_filled(config.robot_vocative, config), low)
    if vocative:
        return f"talks to the robot ({vocative.group(0).strip(' ,.!?')!r})"
    called = robot_called(text, speaker, cues, config)
    if called:
        return f"talks to the robot by its name ({called!r})"
    said_low = " ".join((utterance or "").lower().replace("\u2019", "'").split())
    if re.search(config.trailing_off, said_low) and re.search(config.continuation, low):
        return f"finishes the person's sentence ({low[:30]!r})"
    echoed_request = request_echoed(low, said_low, speaker, config, words)
    if echoed_request:
        return f"makes the person's request ({echoed_request!r})"
    text = without_quotes_and_idioms(text, config)
    low = " ".join(text.lower().replace("\u2019", "'").split())
    request = re.search(_filled(config.robot_request, config), low)
    if request:
        return f"makes the person's request ({request.group(0)!r})"
    people = names(speaker)
    person = concepts(f"{utterance}\n{cues}", words, frozenset(people))
    own = [s for s in sentences(utterance) if not s.strip().endswith("?") and not set(tokens(s)) & set(config.addressed)
           and not re.match(r"\W*(?:don't|do\s+not|please|never)\b", s.lower())]  # an imperative is said to the robot
    theirs = concepts(" ".join(own), words, frozenset(names(speaker, utterance, cues)))
    gave = any(re.search(p, " ".join((utterance or "").lower().split())) for p in config.giving_patterns)
    for rx in config.request_patterns:
        for m in re.finditer(rx, low):
            if gave or set(tokens(m.group("what"))) & set(config.addressed):
                continue
            shared = concepts(m.group("what"), words, frozenset(people)) & person
            if shared and not set(tokens(text)) & people:
                return f"makes the person's request or thanks ({m.group(0)!r}, {sorted(shared)[0]!r})"
    said, reply = tokens(utterance), tokens(text)
    to_them = set(reply) & (set(config.addressed) | names(speaker))
    if len(said) >= config.line_min_words and not to_them:
        run = max((k for i in range(len(reply)) for j in range(len(said))
                   for k in [word_run(reply, i, said, j)]), default=0)
        if run >= config.line_echo * len(said) and run >= config.line_reply_share * len(reply):
            return f"says the person's line ({' '.join(said[:8])!r})"
    echoed = own_words_echoed(text, utterance, config)
    if echoed:
        return f"says the person's own words as its own ({echoed!r})"
    robot_verbs = {stem(v, words) for v in config.robot_verbs}
    skip = set(config.auxiliaries) | set(config.robot_words)
    for sentence in sentences(text):
        if set(tokens(sentence)) & people:
            continue
        parts = [tokens(c) for c in re.split(config.clause_split, sentence)
                 if not set(tokens(c)) & set(config.addressed)]
        toks = [t for part in parts for t in part]
        ends = [sum(map(len, parts[:i + 1])) for i in range(len(parts))]
        for k, t in enumerate(toks):
            if t not in config.first_person:
                continue
            if t == "my":
                owned = [w for w in (bare_word(w) for w in toks[k + 1:k + 2 + config.possessive_gap]) if w in config.person_only
                         and not (w in config.role_nouns and k and toks[k - 1] in config.copulas)]
                if owned:
                    return f"speaks as the person ('my {owned[0]}')"
                continue
            rest = toks[k + 1:]
            head = next((w for w in rest if w not in config.auxiliaries), "")
            if head in config.catenatives and head in rest:  # "I'll want to hear ...": the verb after "to"
                after = rest[rest.index(head) + 1:]
                head = after[1] if len(after) > 1 and after[0] == "to" else head
            after = rest[rest.index(head) + 1:] if head in rest else []
            obj = next((w for w in after[1:4] if w not in config.news_followers), "")
            news = head in config.person_news and (not after or after[0] in config.news_followers) and (
                not after or after[0] not in config.news_determiners or obj in config.person_only + config.news_objects)
            news = news or (head in config.news_forms and bool(after) and after[0] in config.person_news)
            state = head in config.person_states and not (after and after[0] == "of")  # not "tired of"
            between = rest[:rest.index(head)] if head in rest else []
            unable = bool(set(between) & set(config.inability)) or (k and toks[k - 1] == "if")  # "if I could eat"
            eats = stem(head, words) in {stem(v, words) for v in config.person_verbs} and not unable
            if state or news or eats:
                return f"speaks as the person ({' '.join(toks[k:k + 4])!r})"
            if head in config.robot_words or (stem(head, words) in robot_verbs and head not in config.news_forms):
                continue
            if head in ("have", "got", "had") and set(between) & set(config.inability):  # "I don't have lips"
                continue
            feeling = head in config.feelings
            end = next((i for i, w in enumerate(rest) if w in config.first_person), len(rest))
            owned = [w for i, w in enumerate(rest[:end]) if w in config.person_only and w not in config.ambiguous_nouns
                     and not (i and rest[i - 1] in config.other_owners) and not feeling]
            if owned:
                return f"speaks as the person ({' '.join(toks[k:k + 6])!r}, {owned[0]!r})"
            stop = next(e for e in ends if e > k) - k - 1  # the end of this clause
            clause = [head] + rest[:min(end, stop)]
            if feeling:  # the robot's feeling about something: what a new clause says is not its own
                clause = clause[:next((i for i, w in enumerate(clause) if w in config.clause_openers), len(clause))]
            clause = [w for w in clause if w not in skip and w not in config.feelings]
            shared = concepts(" ".join(clause), words, frozenset(people)) & theirs
            if len(shared) >= config.min_shared:
                return f"speaks as the person ({' '.join(toks[k:k + 6])!r} repeats {sorted(shared)[:3]})"
    return None


def own_words_echoed(text: str, utterance: str, config: AddressConfig = AddressConfig()) -> str | None:
    """The run of the person's words that a statement of ``text`` repeats as its own, or None
    (:func:`robochar.expression.guard_echo.own_words_echoed`)."""
    return _echoed(text, utterance, config)

