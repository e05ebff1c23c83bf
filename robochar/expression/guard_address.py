"""Hard faults of address in a reply: narration instead of speech (``narration``) and speaking as the person instead
of to them (``as_person``). Used by :func:`robochar.expression.guard.hard_fault`."""

from __future__ import annotations

import re
from functools import lru_cache
from typing import Annotated

from pydantic import Field

from robochar.util.configs import config_dataclass
from robochar.expression.guard_words import WordsConfig, concepts, names, sentences, stem, tokens

_ACTION_VERBS = """
hand pour slide nod smile wave tilt look turn walk drop sigh take offer raise rotate reach pick place put move hug
grin laugh celebrate recognize recognise watch come go sit stand lean extend hold lift point gesture beep whir bow
shrug wink clap stir chop wipe open close set serve bring fetch glance gaze pause shake spin twirl dance hum chuckle
giggle frown blink lower push pull grab give arrange notice approach enter leave return rush hurry cross slump
bounce jump pat rub cry kneel stretch yawn beam roll whisk flip scoop fill tap knock peer straighten swivel
"""
_IRREGULAR_PASTS = "took gave came went held sat stood brought put set spun threw drew caught knelt fell ran lit"
_ROBOT_VERBS = """
make put bring get brew pour heat warm cook bake fetch pass hand set serve leave keep save stay wait help call ring
check remind turn switch clean wash wipe rinse chop stir whip fill grab find look take hold open close move mix
boil toast fry count read sing tell say ask answer promise bet guess think know hope wish wonder believe love like
miss smell notice spot see hear understand mean agree start prepare run pack cut slice lay order play watch be sit
stand listen come bring give show fix sort clear
"""
_ROBOT_WORDS = ("proud sorry glad happy here sure ready done afraid impressed listening coming honoured honored "
                "delighted thrilled excited curious right okay fine")
_PERSON_ONLY = """
knee knees back head legs leg feet foot stomach tummy throat ankle neck shoulder shoulders tooth teeth eyes period
mum mother mom dad father husband wife son daughter kids children boyfriend girlfriend partner sister brother
grandma grandmother grandpa grandfather granny nan family parents boss job shift exam exams test homework class
teacher school flight bus train car keys phone pills tablets medicine insulin inhaler appointment doctor interview
final finals essay thesis dissertation deadline presentation audition results wallet commute
"""
_PERSON_STATES = ("starving hungry exhausted knackered shattered sleepy tired sick ill hungover drunk pregnant "
                  "jetlagged sunburnt injured sore")
_PERSON_NEWS = "passed failed graduated aced flunked"
_FEELINGS = ("nervous scared worried anxious afraid happy sad excited proud sorry glad upset angry cross thrilled "
             "delighted relieved heartbroken gutted devastated lonely jealous curious bit little")
_AUX = ("am 'm will 'll shall 've 'd would do did don't didn't can can't won't could couldn't should must may might "
        "be being been was wasn't just so really also still not never already totally actually finally truly "
        "always now then even gonna going to absolutely definitely")


def _words(text: str) -> tuple[str, ...]:
    return tuple(text.split())


@config_dataclass
class AddressConfig:
    """When a reply narrates instead of speaking, or speaks as the person instead of to them.

    Attributes:
        robot_nouns: Words for the robot; as a subject of a verb they are narration ("The robot hands ..."), as a
            vocative they talk to the robot ("Thanks, robot").
        action_verbs: Physical verbs (base forms) of narration and stage directions ("slides", "nods", "smiled").
        irregular_pasts: Past forms of action verbs that no suffix rule makes.
        min_direction_words: A span in asterisks of at least this many words is a stage direction ("*waves the
            spatula*"); a single word counts only when it is an action verb ("*nods*"), not emphasis ("*so*").
        manner_suffix: Ending of adverbs of manner: a bracketed span of only such words opening a reply is a
            stage direction ("(softly) It's okay."); skipped before the verb of other brackets.
        reading_verbs: Verbs that, after the person's own name in a sentence said to nobody, describe them instead
            of speaking to them ("Ella seems stressed.").
        not_verbs: Words after the robot as a subject that are no narration ("the robot is", "the robot says",
            "the robot thinks": said of itself, not a scene).
        third_subjects: Pronouns that, at the start of a clause before an action verb, narrate ("He slides ...").
        direction_spans: Regular expressions (text as written) of a span in asterisks (one group; bold ``**`` is
            not one).
        bracket_spans: Regular expression of a span in parentheses or brackets (one group).
        robot_subject: Regular expression (lower-cased text; ``{nouns}``: ``robot_nouns``) of the robot as the
            subject of a verb (its group: the verb, unless one of ``not_verbs``).
        robot_vocative: Regular expression (``{nouns}``: ``robot_nouns``) of the robot called by name.
        robot_request: Regular expression (``{service}``: ``service_verbs``) of asking the robot's service for
            oneself ("can you make me ...").
        vocative: Regular expression of a name called at the start or end of a sentence ("Tom, ...", "..., Tom."):
            such a sentence, a question or one with "you" is said to someone, not narrated.
        clause_starts: Regular expression of what may begin a clause before its subject (sentence start, "and").
        robot_verbs: Verbs (base forms) the robot does in the first person without taking the person's place
            ("I'll put the kettle on", "I know", "I won't ask").
        news_forms: Forms of robot verbs that tell the person's news instead ("I got the job"): not the robot's.
        robot_words: Words after "I'm" that are the robot's own state ("I'm so proud of you", "I'm here").
        person_only: What only a person has ("my knee", "my shift", "my mum"): "my" before one is as the person.
        possessive_gap: Words allowed between "my" and such a noun ("my poor old knee"); in a clause with "I"
            and a verb that is not the robot's, such a noun anywhere is as the person ("I'm late, the bus broke down").
        ambiguous_nouns: Words of ``person_only`` that are also the robot's ("I'll be back", "I'll phone the
            doctor"): only "my" before them is as the person.
        person_states: Bodily states only a person is in: "I'm starving", "I'm late" are as the person.
        person_news: The person's news told in the first person ("I passed!", "I passed my test") ...
        news_followers: ... when the clause ends there or goes on with one of these words.
        feelings: Feelings the robot may share ("I'm a bit nervous myself"): not counted as the person's content.
        auxiliaries: Auxiliaries, negations and adverbs skipped between "I" and the verb.
        first_person: First-person subject tokens.
        addressed: Tokens that show a sentence is said to someone ("you", "your"): not checked for as_person.
        request_patterns: Regular expressions (lower-cased reply) of the person's side of a request, with a
            ``what`` group: thanking for it ("Thanks for the tea"), asking for it ("Could I have a biscuit?",
            "I'd love a cup of tea"); as the person when ``what`` shares a concept with their words or cues and the
            person is not named (thanking them back: "Thanks for the help, Liam").
        service_verbs: Verbs of the robot's service; "can you <verb> me ..." is the person's request.
        min_shared: A first-person clause sharing at least this many concepts with the person's words and cues
            speaks as the person.
        line_echo: A reply repeating at least this share of a person's utterance (of at least ``line_min_words``
            words) as one run, the run making at least ``line_reply_share`` of the reply, says the person's line
            (a few of their words quoted inside a longer reply are not).
        line_reply_share: See ``line_echo``.
        line_min_words: Shortest utterance checked for ``line_echo``.
    """

    robot_nouns: tuple[str, ...] = ("robot", "assistant", "bot", "robo", "machine", "arm", "ai", "android",
                                    "companion", "helper", "kitchen robot", "kitchen assistant", "robot arm")
    action_verbs: tuple[str, ...] = _words(_ACTION_VERBS)
    irregular_pasts: tuple[str, ...] = _words(_IRREGULAR_PASTS)
    min_direction_words: Annotated[int, Field(ge=1)] = 2
    manner_suffix: str = "ly"
    third_subjects: tuple[str, ...] = ("he", "she")
    reading_verbs: tuple[str, ...] = ("seems", "appears", "sounds", "feels", "looks", "is", "was")
    not_verbs: tuple[str, ...] = ("is", "was", "has", "does", "its", "this", "less", "always", "needs", "wants",
                                  "says", "thinks", "knows", "likes", "loves", "hopes", "agrees", "thanks")
    direction_spans: tuple[str, ...] = (r"(?<!\*)\*(?!\*)([^*\n]{1,160})(?<!\*)\*(?!\*)",)
    bracket_spans: str = r"[(\[]([^()\[\]\n]{1,160})[)\]]"
    robot_subject: str = (r"(?:\b(?:the|this|a)\s+|(?:^|[.!?]\s+)[*(]?)(?:{nouns})\s+(?:\w+ly\s+)?"
                          r"((?:is|was)\s+\w+ing|\w+(?:s|ed))\b")
    robot_vocative: str = (r"(?:^|[,.!?;:]\s*|\b(?:thanks|thank you|cheers|sorry|hey|oh|love you)[,!]?\s+)(?:my\s+)?"
                           r"(?:dear\s+|little\s+|good\s+)?(?:{nouns})\s*(?:[,!?.]|$)")
    robot_request: str = r"\b(?:can|could|would|will)\s+you\s+(?:please\s+)?(?:{service})\s+(?:me|us)\b"
    vocative: str = r"^[A-Z][\w'-]+,|,\s*[A-Z][\w'-]+\s*[.!?]*$"
    clause_starts: str = r"(?:^|[.!?;]\s+|,\s+(?:and|then|while|as)\s+|\s(?:and|then|while|as)\s+)"
    robot_verbs: tuple[str, ...] = _words(_ROBOT_VERBS)
    news_forms: tuple[str, ...] = ("got", "gotten")
    robot_words: tuple[str, ...] = _words(_ROBOT_WORDS)
    person_only: tuple[str, ...] = _words(_PERSON_ONLY)
    possessive_gap: Annotated[int, Field(ge=0)] = 2
    ambiguous_nouns: tuple[str, ...] = ("back", "head", "test", "train", "class", "final", "date", "results",
                                        "phone", "keys", "car", "period", "doctor", "school", "family")
    person_states: tuple[str, ...] = _words(_PERSON_STATES)
    person_news: tuple[str, ...] = _words(_PERSON_NEWS)
    news_followers: tuple[str, ...] = ("my", "the", "first", "again", "everything", "all", "with", "today")
    feelings: tuple[str, ...] = _words(_FEELINGS)
    auxiliaries: tuple[str, ...] = _words(_AUX)
    first_person: tuple[str, ...] = ("i", "i'm", "i've", "i'll", "i'd", "my")
    addressed: tuple[str, ...] = ("you", "your", "yours", "yourself", "you're", "you've", "you'll", "you'd", "ya")
    request_patterns: tuple[str, ...] = (
        r"\b(?:thanks|thank\s+you|cheers)(?:\s+so\s+much)?\s+for\s+(?P<what>(?:the|my|this|that|your)\s+[\w' -]{2,30})",
        r"\b(?:can|could|may)\s+i\s+(?:please\s+)?(?:have|eat|get)\s+(?P<what>[\w' -]{2,30})",
        r"\bi(?:'d|\s+would)\s+(?:love|like)\s+(?P<what>(?:a|an|some|the|another)\s+[\w' -]{2,30})",
        r"\bi\s+(?:want|fancy|need|could\s+use)\s+(?P<what>(?:a|an|some|another)\s+[\w' -]{2,30})")
    service_verbs: tuple[str, ...] = ("make", "get", "bring", "pour", "heat", "fetch", "cook", "brew", "fix", "pass",
                                      "hand", "warm", "grab", "serve", "bake", "toast", "fry", "boil")
    min_shared: Annotated[int, Field(ge=1)] = 1
    line_echo: Annotated[float, Field(gt=0.0, le=1.0)] = 0.8
    line_min_words: Annotated[int, Field(ge=2)] = 3
    line_reply_share: Annotated[float, Field(gt=0.0, le=1.0)] = 0.6

    def __post_init__(self) -> None:
        for name in ("clause_starts", "vocative", "bracket_spans", "robot_subject", "robot_vocative", "robot_request"):
            try:
                re.compile(_filled(getattr(self, name), self))
            except re.error as err:
                raise ValueError(f"AddressConfig.{name} must be a regular expression ({err})") from None
        for pattern in self.direction_spans:
            try:
                re.compile(pattern)
            except re.error as err:
                raise ValueError(f"AddressConfig.direction_spans must hold regular expressions ({err})") from None
        for pattern in self.request_patterns:
            try:
                rx = re.compile(pattern)
            except re.error as err:
                raise ValueError(f"AddressConfig.request_patterns must hold regular expressions ({err})") from None
            if "what" not in rx.groupindex:
                raise ValueError(f"AddressConfig.request_patterns must each have a 'what' group ({pattern!r})")


def _filled(pattern: str, config: AddressConfig) -> str:
    """``pattern`` with ``{nouns}`` (the robot nouns) and ``{service}`` (the service verbs) filled in."""
    nouns = "|".join(re.escape(n) for n in sorted(config.robot_nouns, key=len, reverse=True))
    return pattern.replace("{nouns}", nouns).replace("{service}", "|".join(map(re.escape, config.service_verbs)))


def _forms(verb: str) -> set[str]:
    """Third-person and past forms of a verb ("slide" -> slides, slid(e)d; "carry" -> carries, carried)."""
    out = {verb + "s", verb + "es", verb + "ed", verb + "d"}
    if verb.endswith("y"):
        out |= {verb[:-1] + "ies", verb[:-1] + "ied"}
    if len(verb) > 2 and verb[-1] not in "aeiouwy" and verb[-2] in "aeiou" and verb[-3] not in "aeiou":
        out.add(verb + verb[-1] + "ed")
    return out


@lru_cache(maxsize=8)
def _verb_forms(config: AddressConfig) -> frozenset:
    forms = set(config.irregular_pasts)
    for v in config.action_verbs:
        forms |= _forms(v)
    return frozenset(forms)


def narration(text: str, speaker: str = "", utterance: str = "", cues: str = "",
              config: AddressConfig = AddressConfig()) -> str | None:
    """Why ``text`` narrates the scene or the robot instead of speaking, or None.

    Stage directions in asterisks, parentheses or brackets ("*pours tea*", "(Slides a bowl over.)"); the robot as
    the subject of a verb ("The robot hands Maria a cup"); a clause starting with "he", "she" or a name of the
    scene before an action verb ("He slides the plate over", "Ben comes home excited").
    """
    forms = _verb_forms(config)
    for span in (m for p in config.direction_spans for m in re.findall(p, text or "")):
        words = tokens(span)
        if len(words) >= config.min_direction_words or (words and (words[0] in forms
                                                                   or words[0] in config.action_verbs)):
            return f"has a stage direction (*{span.strip()[:40]}*)"
    for m in re.finditer(config.bracket_spans, text or ""):
        span, all_words = m.group(1), tokens(m.group(1))
        words = [w for w in all_words if not w.endswith(config.manner_suffix)]
        if words and (words[0] in forms or words[0] in config.robot_nouns or words[0] in config.third_subjects):
            return f"has a stage direction ({span.strip()[:40]!r})"
        if all_words and not words and not (text or "")[:m.start()].strip():
            return f"opens with a stage direction of manner ({span.strip()[:40]!r})"
    low = " ".join((text or "").lower().replace("\u2019", "'").split())
    robot = re.search(_filled(config.robot_subject, config), low)
    if robot and robot.group(1) not in config.not_verbs:
        return f"narrates the robot ({robot.group(0)!r})"
    subjects = set(config.third_subjects) | names(speaker, utterance, cues)
    subject_rx = "|".join(re.escape(s) for s in sorted(subjects, key=len, reverse=True) if s)
    for sentence in sentences(text):
        if _said_to_someone(sentence, config):
            continue
        low = " ".join(sentence.lower().replace("\u2019", "'").split())
        for m in re.finditer(rf"{config.clause_starts}({subject_rx})\s+(?:\w+ly\s+)?(\w+)\b", low):
            person = m.group(1) in names(speaker)
            if m.group(2) in forms or (person and m.group(2) in config.reading_verbs):
                return f"narrates the scene ({m.group(0).strip(' .!?,;')!r})"
    return None


def _said_to_someone(sentence: str, config: AddressConfig) -> bool:
    """Whether a sentence is plainly said to someone: a question, "you", or a name called ("..., Tom.")."""
    s = sentence.strip()
    return (s.endswith("?") or bool(set(tokens(s)) & set(config.addressed))
            or bool(re.search(config.vocative, s)))


def as_person(text: str, speaker: str = "", utterance: str = "", cues: str = "",
              config: AddressConfig = AddressConfig(), words: WordsConfig = WordsConfig()) -> str | None:
    """Why ``text`` speaks as the person instead of to them, or None.

    Talking to the robot ("Thanks, robot, ..."); the person's request ("Can you make me a coffee?"); saying most
    of the person's line; or, in a sentence said to nobody ("you", the person's name absent), a first-person clause
    about what is the person's: "my" before what only a person has ("my knee", "my shift"), or "I" with a verb that
    is not the robot's own (not "I'll put ...", "I know") and words of the person's utterance or cues ("I'm so tired,
    I had such a long shift" after "That shift was twelve hours").
    """
    low = " ".join((text or "").lower().replace("\u2019", "'").split())
    vocative = re.search(_filled(config.robot_vocative, config), low)
    if vocative:
        return f"talks to the robot ({vocative.group(0).strip(' ,.!?')!r})"
    request = re.search(_filled(config.robot_request, config), low)
    if request:
        return f"makes the person's request ({request.group(0)!r})"
    people = names(speaker)
    person = concepts(f"{utterance}\n{cues}", words, frozenset(people))
    for rx in config.request_patterns:
        for m in re.finditer(rx, low):
            shared = concepts(m.group("what"), words, frozenset(people)) & person
            if shared and not set(tokens(text)) & people:
                return f"makes the person's request or thanks ({m.group(0)!r}, {sorted(shared)[0]!r})"
    said, reply = tokens(utterance), tokens(text)
    to_them = set(reply) & (set(config.addressed) | names(speaker))
    if len(said) >= config.line_min_words and not to_them:
        run = max((k for i in range(len(reply)) for j in range(len(said))
                   for k in [_run(reply, i, said, j)]), default=0)
        if run >= config.line_echo * len(said) and run >= config.line_reply_share * len(reply):
            return f"says the person's line ({' '.join(said[:8])!r})"
    robot_verbs = {stem(v, words) for v in config.robot_verbs}
    skip = set(config.auxiliaries) | set(config.robot_words)
    for sentence in sentences(text):
        toks = tokens(sentence)
        if set(toks) & set(config.addressed) or set(toks) & people:
            continue
        for k, t in enumerate(toks):
            if t not in config.first_person:
                continue
            if t == "my":
                owned = [w for w in toks[k + 1:k + 2 + config.possessive_gap] if w in config.person_only]
                if owned:
                    return f"speaks as the person ('my {owned[0]}')"
                continue
            rest = toks[k + 1:]
            head = next((w for w in rest if w not in config.auxiliaries), "")
            after = rest[rest.index(head) + 1:] if head in rest else []
            news = head in config.person_news and (not after or after[0] in config.news_followers)
            if head in config.person_states or news:
                return f"speaks as the person ({' '.join(toks[k:k + 4])!r})"
            if head in config.robot_words or (stem(head, words) in robot_verbs and head not in config.news_forms):
                continue
            end = next((i for i, w in enumerate(rest) if w in config.first_person), len(rest))
            owned = [w for w in rest[:end] if w in config.person_only and w not in config.ambiguous_nouns]
            if owned:
                return f"speaks as the person ({' '.join(toks[k:k + 6])!r}, {owned[0]!r})"
            clause = [w for w in [head] + rest[:end] if w not in skip and w not in config.feelings]
            shared = concepts(" ".join(clause), words, frozenset(people)) & person
            if len(shared) >= config.min_shared:
                return f"speaks as the person ({' '.join(toks[k:k + 6])!r} repeats {sorted(shared)[:3]})"
    return None


def _run(a: list[str], i: int, b: list[str], j: int) -> int:
    k = 0
    while i + k < len(a) and j + k < len(b) and a[i + k] == b[j + k]:
        k += 1
    return k
