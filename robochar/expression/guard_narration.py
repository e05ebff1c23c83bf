"""The ``narration`` hard fault: the reply narrates the scene or the robot instead of speaking.

Used by :func:`robochar.expression.guard.hard_fault`. Narration is a text nobody would say aloud to the person:

- stage directions: a span in asterisks or underscores ("*pours tea*", "_nods_"), in brackets ("(Slides a bowl
  over.)", "[laughs]"), or a sentence opening with a gesture in the third person and no subject ("Nods. Good luck!");
- the robot as the actor: "the robot" or another word for it as a subject ("The robot hands Maria a cup", "The
  robot's arm swivels"), or a robot body part narrated ("its gripper taps the counter", "his servos whir");
- the scene in the third person, in a sentence said to nobody (no question, no "you", no name called): he, she or
  the person's name before an action verb ("He slides the plate over", "Maria sits down"); any other name before a
  gesture ("Caleb spins his arm", "Grandad sighs", "Bella rolls her eyes and hands ..."), the robot's own name
  included, unless the sentence tells a habit ("Grandma smiles whenever ...") or holds the robot's first person;
  two clauses of scene prose ("Rain taps on the window as the kettle begins to hum"); a scene transition before an
  action ("Later that evening, Mia tiptoes ..."). These scene rules are off when the person asked for a story.

The robot's own name is not known to the guard: a capitalised word before a gesture in the present or past ("Caleb
nods", "Rain taps") is read as an actor, while speech says such things with "is ...ing", to someone, or as a habit.
"""

from __future__ import annotations

import re
from functools import lru_cache
from typing import Annotated

from pydantic import Field

from robochar.util.configs import config_dataclass
from robochar.expression.guard_words import names, raw_tokens, sentences, tokens

#: Words for the robot (shared with :class:`robochar.expression.guard_address.AddressConfig`).
ROBOT_NOUNS = ("robot", "assistant", "bot", "robo", "machine", "arm", "ai", "android", "companion", "helper",
               "kitchen robot", "kitchen assistant", "robot arm")
_ACTION_VERBS = """
hand pour slide nod smile wave tilt look turn walk drop sigh take offer raise rotate reach pick place put move hug
grin laugh celebrate recognize recognise watch come go sit stand lean extend hold lift point gesture beep whir bow
shrug wink clap stir chop wipe open close set serve bring fetch glance gaze pause shake spin twirl dance hum chuckle
giggle frown blink lower push pull grab give arrange notice approach enter leave return rush hurry cross slump
bounce jump pat rub cry kneel stretch yawn beam roll whisk flip scoop fill tap knock peer straighten swivel
check find search
"""
_GESTURE_VERBS = """
nod smile wave tilt sigh grin laugh shrug wink clap bow beam frown blink giggle chuckle hum spin twirl dance point
gesture hug pat rub roll lean kneel stretch yawn slump bounce jump beep whir buzz swivel rotate reach slide pour hand
wipe stir chop whisk flip scoop tap knock peer glance gaze stare straighten sit stand walk sip gulp munch extend
lift lower raise wiggle flex whirr chirp click blush shuffle pace pause watch tiptoe creep sneak wander stroll
place carry push toss
"""
_SCENE_VERBS = """
begin start hum buzz tick tap patter drip hiss whistle creak rattle clatter glow flicker shine settle drift fall
fill swirl sizzle bubble crackle rumble echo steam fade linger float hang rise sink spread curl billow waft puff
"""
_IRREGULAR_PASTS = "took gave came went held sat stood brought put set spun threw drew caught knelt fell ran lit"
_ROBOT_BODY = ("gripper grippers claw claws servo servos joint joints sensor sensors motor motors led leds lens "
               "actuator actuators")
_ITS_BODY = "arm arms wrist elbow head hand hands fingers display screen camera lights"


def _words(text: str) -> tuple[str, ...]:
    return tuple(text.split())


@config_dataclass
class NarrationConfig:
    """When a reply narrates instead of speaking.

    Attributes:
        robot_nouns: Words for the robot; as a subject of a verb they are narration ("The robot hands ...").
        action_verbs: Physical verbs (base forms) of narration about he, she or the person ("slides", "sits").
        gesture_verbs: Gestures and body movements (base forms): narration after any actor, a name the guard does
            not know (the robot's own), "it" or "they" included ("Caleb spins", "It tilts its head").
        scene_verbs: Verbs of scene prose (base forms) after a noun ("the kettle begins", "rain taps").
        irregular_pasts: Past forms of these verbs that no suffix rule makes.
        robot_body: Parts only a robot has: "its", "his" or "her" before one, or "the robot's", as a subject
            narrates the robot ("his servos whir", "the robot's gripper opens") ...
        its_body: ... and parts a person has too, narrated only after "its" ("its arm swivels").
        min_direction_words: A span in asterisks of at least this many words is a stage direction ("*waves the
            spatula*"); a single word counts only when it is an action verb or a form of one ("*nods*",
            "*smiling*"), not emphasis ("*so*"). A bracketed span is one when it opens with a form of an action
            verb ("(laughs)", "(smiling)") or with a name and one ("(Ella laughs)").
        manner_suffix: Ending of adverbs of manner: a bracketed span of only such words opening a reply is a
            stage direction ("(softly) It's okay."); skipped before the verb of other brackets.
        reading_verbs: Verbs that, after the person's own name in a sentence said to nobody, describe them instead
            of speaking to them ("Ella seems stressed.").
        not_verbs: Words after the robot as a subject that are no narration ("the robot is", "the robot says",
            "the robot thinks": said of itself, not a scene).
        third_subjects: Pronouns that, at the start of a clause before an action verb, narrate ("He slides ...").
        habit_words: Words of a habit: a sentence holding one tells what someone does ("Grandma smiles whenever
            she sees the garden"), for the rules on other names and scene prose.
        non_actors: Capitalised words opening a clause that are not an actor ("This", "Nothing").
        not_subjects: Pronouns, auxiliaries and function words that are no subject of scene prose ("to", "will").
        clause_words: Words after which a clause (and its subject) begins ("and", "while", "outside").
        direction_spans: Regular expressions (text as written) of a span in asterisks or underscores (one group;
            bold ``**`` is not one).
        bracket_spans: Regular expression of a span in parentheses or brackets (one group).
        robot_subject: Regular expression (lower-cased text; ``{nouns}``: ``robot_nouns``, ``{body}``:
            ``robot_body``) of the robot as the subject of a verb (its group: the verb, unless one of ``not_verbs``).
        body_subject: Regular expression (``{body}``: ``robot_body``, ``{its}``: ``its_body``) of a robot body part
            with a possessive, as a subject (its group: the verb, unless one of ``not_verbs``).
        vocative: Regular expression of a name called at the start or end of a sentence ("Tom, ...", "..., Tom."):
            such a sentence, a question or one with "you" is said to someone, not narrated ...
        non_vocatives: ... unless the word is one of these adverbs ("Outside, thunder rumbles").
        clause_starts: Regular expression of what may begin a clause before its subject (sentence start, "and").
        addressed: Tokens that show a sentence is said to someone ("you", "your").
        first_person: Tokens of the robot's own first person ("I", "we", "let's"): a sentence with one is speech,
            for the rules on unknown names, "it", "they", scene prose and transitions.
        direction_followers: After a gesture opening a sentence with no subject ("Nods.", "Smiles warmly and ...",
            "Waves the spatula"), the words that make it a stage direction (end of sentence, "and", an adverb of
            manner, or one of these), so that "Hands off!" or "Smiles all round" are not.
        transitions: Regular expression (lower-cased sentence) of a scene transition opening a sentence ("Later
            that evening,", "Meanwhile,", "Moments later,"), narration when the sentence has an action verb, a
            gesture or a scene verb ("Meanwhile, Tom stares ...", not "Meanwhile, the pasta needs ...").
        min_scene_clauses: A reply with at least this many clauses of scene prose (a noun or a name before a scene
            verb or a gesture) in sentences said to nobody narrates.
        story_requests: Regular expressions (lower-cased utterance) of the person asking for a story or a
            description: the scene rules are then off (stage directions and the robot as a subject still count).
    """

    robot_nouns: tuple[str, ...] = ROBOT_NOUNS
    action_verbs: tuple[str, ...] = _words(_ACTION_VERBS)
    gesture_verbs: tuple[str, ...] = _words(_GESTURE_VERBS)
    scene_verbs: tuple[str, ...] = _words(_SCENE_VERBS)
    irregular_pasts: tuple[str, ...] = _words(_IRREGULAR_PASTS)
    robot_body: tuple[str, ...] = _words(_ROBOT_BODY)
    its_body: tuple[str, ...] = _words(_ITS_BODY)
    min_direction_words: Annotated[int, Field(ge=1)] = 2
    manner_suffix: str = "ly"
    reading_verbs: tuple[str, ...] = ("seems", "appears", "sounds", "feels", "looks", "is", "was")
    not_verbs: tuple[str, ...] = ("is", "was", "has", "does", "its", "this", "less", "always", "needs", "wants",
                                  "says", "thinks", "knows", "likes", "loves", "hopes", "agrees", "thanks")
    third_subjects: tuple[str, ...] = ("he", "she")
    habit_words: tuple[str, ...] = ("every", "whenever", "always", "usually", "often", "never", "sometimes", "when",
                                    "each")
    non_actors: tuple[str, ...] = ("this", "that", "these", "those", "there", "here", "what", "which", "nothing",
                                   "everything", "something", "anything", "everyone", "nobody", "somebody", "i")
    not_subjects: tuple[str, ...] = ("it", "they", "he", "she", "to", "will", "would", "can", "could", "should",
                                     "may", "might", "must", "do", "does", "did", "not", "never", "also", "just",
                                     "the", "a", "an", "and", "or", "but", "so", "then", "if", "who", "that")
    clause_words: tuple[str, ...] = ("and", "then", "while", "as", "when", "outside", "inside", "meanwhile")
    direction_spans: tuple[str, ...] = (r"(?<!\*)\*(?!\*)([^*\n]{1,160})(?<!\*)\*(?!\*)",
                                        r"(?<![\w_])_(?!_)([^_\n]{1,160})(?<!_)_(?![\w_])")
    bracket_spans: str = r"[(\[\uff08\u3010]([^()\[\]\uff08\uff09\u3010\u3011\n]{1,160})[)\]\uff09\u3011]"
    robot_subject: str = (r"(?:\b(?:the|this|a)\s+(?:\w+[\s-])?|(?:^|[.!?]\s+)[*(]?(?:\w+-)?)(?:{nouns})"
                          r"(?:'s\s+(?:{body}|{its}))?(?:,[^,.!?]{1,40},)?\s+(?:\w+ly\s+)?((?:is|was)\s+(?:\w+ly\s+|now\s+)?\w+ing|"
                          r"\w+(?:s|ed))\b")
    body_subject: str = (r"(?:^|[.!?;,]\s+|\b(?:and|then|while|as)\s+)(?:(?:its|his|her)\s+(?:\w+\s+)?(?:{body})|"
                         r"its\s+(?:\w+\s+)?(?:{its}))\s+(?:\w+ly\s+)?(\w+(?:s|ed))\b")
    vocative: str = r"^[A-Z][\w'-]+,|,\s*[A-Z][\w'-]+\s*[.!?]*$"
    non_vocatives: tuple[str, ...] = ("outside", "inside", "later", "meanwhile", "suddenly", "then", "now", "today",
                                      "tonight", "tomorrow", "yesterday", "afterwards", "soon", "upstairs",
                                      "downstairs", "nearby", "again", "finally", "slowly", "quietly", "gently")
    clause_starts: str = r"(?:^|[.!?;]\s+|,\s+(?:and|then|while|as)\s+|\s(?:and|then|while|as)\s+)"
    addressed: tuple[str, ...] = ("you", "your", "yours", "yourself", "you're", "you've", "you'll", "you'd", "ya")
    first_person: tuple[str, ...] = ("i", "i'm", "i'll", "i've", "i'd", "me", "my", "we", "we're", "we'll", "us",
                                     "our", "let's")
    direction_followers: tuple[str, ...] = ("the", "a", "an", "her", "his", "him", "them", "its", "their", "at",
                                            "toward", "towards", "over", "into", "across", "around", "and", "while",
                                            "as")
    transitions: str = (r"^\W*(?:later(?:\s+that\s+\w+)?|meanwhile|moments?\s+later|(?:a\s+)?(?:few\s+)?(?:\w+\s+)?"
                        r"(?:seconds?|minutes?|hours?)\s+later|the\s+next\s+(?:morning|day|evening)|that\s+(?:evening|"
                        r"night|morning|afternoon)|suddenly|soon\s+after|afterwards?),\s")
    min_scene_clauses: Annotated[int, Field(ge=1)] = 2
    story_requests: tuple[str, ...] = (r"\bstor(?:y|ies)\b", r"\btale\b", r"\bnarrat", r"\bdescribe\b",
                                       r"\bonce upon\b", r"\bpretend\s+(?:we|it's|we're)\b", r"\bimagine\b")

    def __post_init__(self) -> None:
        singles = ("bracket_spans", "robot_subject", "body_subject", "vocative", "clause_starts", "transitions")
        for name in singles + ("direction_spans", "story_requests"):
            for pattern in (getattr(self, name),) if name in singles else getattr(self, name):
                try:
                    re.compile(_filled(pattern, self))
                except re.error as err:
                    raise ValueError(f"NarrationConfig.{name} must hold regular expressions ({err})") from None


def _filled(pattern: str, config: NarrationConfig) -> str:
    """``pattern`` with ``{nouns}`` (the robot nouns), ``{body}`` and ``{its}`` (its body parts) filled in."""
    def alt(words):
        return "|".join(re.escape(w) for w in sorted(words, key=len, reverse=True))
    return (pattern.replace("{nouns}", alt(config.robot_nouns)).replace("{body}", alt(config.robot_body))
            .replace("{its}", alt(config.its_body)))


def _forms(verb: str) -> set[str]:
    """Third-person and past forms of a verb ("slide" -> slides, slid(e)d; "carry" -> carries, carried)."""
    out = {verb + "s", verb + "es", verb + "ed", verb + "d"}
    if verb.endswith("y"):
        out |= {verb[:-1] + "ies", verb[:-1] + "ied"}
    if len(verb) > 2 and verb[-1] not in "aeiouwy" and verb[-2] in "aeiou" and verb[-3] not in "aeiou":
        out.add(verb + verb[-1] + "ed")
    return out


def _ing(verb: str) -> str:
    """The -ing form of a verb ("smile" -> smiling, "nod" -> nodding, "beam" -> beaming)."""
    if verb.endswith("e") and not verb.endswith("ee"):
        return verb[:-1] + "ing"
    if len(verb) > 2 and verb[-1] not in "aeiouwyx" and verb[-2] in "aeiou" and verb[-3] not in "aeiou":
        return verb + verb[-1] + "ing"
    return verb + "ing"


@lru_cache(maxsize=8)
def _ing_forms(config: NarrationConfig) -> frozenset:
    return frozenset(_ing(v) for v in config.action_verbs + config.gesture_verbs)


@lru_cache(maxsize=8)
def _verb_forms(config: NarrationConfig) -> tuple[frozenset, frozenset, frozenset]:
    """The third-person and past forms of the action, gesture and scene verbs."""
    out = []
    for verbs in (config.action_verbs, config.gesture_verbs, config.scene_verbs):
        forms = set(config.irregular_pasts) if verbs is config.action_verbs else set()
        for v in verbs:
            forms |= _forms(v)
        out.append(frozenset(forms))
    return out[0], out[1], out[2]


def _said_to_someone(sentence: str, config: NarrationConfig) -> bool:
    """Whether a sentence is plainly said to someone: a question, "you", or a name called ("..., Tom.")."""
    s = re.sub(r"[\"\u201c][^\"\u201d]*[\"\u201d]", " ", sentence).strip()  # quoted speech inside narration
    s = re.sub(r"(?<!\w)['\u2018][^'\u2019]*(?:['\u2019](?!\w)|$)", " ", s).strip()  # ... in single quotes
    called = re.search(config.vocative, s)
    called = called and tokens(called.group(0))[0] not in config.non_vocatives
    return s.endswith("?") or bool(set(tokens(s)) & set(config.addressed)) or bool(called)


def _directions(text: str, config: NarrationConfig) -> str | None:
    """A stage direction: in asterisks, underscores or brackets, or a subjectless gesture opening a sentence."""
    actions, gestures, _ = _verb_forms(config)
    verbs = actions | gestures | _ing_forms(config) | set(config.action_verbs)
    for span in (m for p in config.direction_spans for m in re.findall(p, text)):
        words = tokens(span)
        if len(words) >= config.min_direction_words or (words and words[0] in verbs):
            return f"has a stage direction (*{span.strip()[:40]}*)"
    for m in re.finditer(config.bracket_spans, text):
        span, all_words, raw = m.group(1), tokens(m.group(1)), raw_tokens(m.group(1))
        words = [w for w in all_words if not w.endswith(config.manner_suffix)]
        named = len(raw) > 1 and raw[0][:1].isupper() and raw[1].lower() in actions | gestures  # "(Ella laughs)"
        mine = len(words) > 1 and words[0] in ("i", "we") and words[1] in verbs  # "(I place a bowl in front of ...)"
        if named or mine or (words and (words[0] in verbs - set(config.action_verbs) or words[0] in config.robot_nouns
                                        or words[0] in config.third_subjects)):
            return f"has a stage direction ({span.strip()[:40]!r})"
        unspaced = re.search(r"[\u3040-\u30ff\u3400-\u4dbf\u4e00-\u9fff\uac00-\ud7af]", span)
        if unspaced and not text[:m.start()].strip() and text[m.end():].strip():  # "（ヒロにお茶を差し出す）おかえり。"
            return f"opens with a stage direction ({span.strip()[:40]!r})"
        if all_words and not words and not text[:m.start()].strip():
            return f"opens with a stage direction of manner ({span.strip()[:40]!r})"
    for sentence in sentences(text):
        raw = raw_tokens(sentence)
        if not raw or sentence.strip().endswith(("!", "?")) or not raw[0][:1].isupper():
            continue
        first, rest = raw[0].lower(), [t.lower() for t in raw[1:]]
        ends = not rest or rest[0] in config.direction_followers or rest[0].endswith(config.manner_suffix)
        if first in gestures and first.endswith("s") and ends and not sentence.lstrip().startswith("I "):
            return f"has a stage direction ({sentence.strip()[:40]!r})"
    return None


def narration(text: str, speaker: str = "", utterance: str = "", cues: str = "",
              config: NarrationConfig = NarrationConfig()) -> str | None:
    """Why ``text`` narrates the scene or the robot instead of speaking, or None (see the module's rules).

    Args:
        text: The reply.
        speaker: The person's name (narrated before an action verb: "Maria sits down").
        utterance: The person's words (a story asked for turns the scene rules off).
        cues: What can be seen or heard (not used: any name before a gesture counts, known or not).
        config: Patterns and word lists.
    """
    text = (text or "").replace("\u2019", "'")
    found = _directions(text, config)
    if found:
        return found
    low = " ".join(text.lower().split())
    robot = re.search(_filled(config.robot_subject, config), low)
    if robot and robot.group(1) not in config.not_verbs:
        return f"narrates the robot ({robot.group(0).strip(' .!?')!r})"
    actions, gestures, scenes = _verb_forms(config)
    person = names(speaker)
    story = any(re.search(p, " ".join((utterance or "").lower().split())) for p in config.story_requests)
    strong = "|".join(re.escape(s) for s in sorted(set(config.third_subjects) | person, key=len, reverse=True) if s)
    clauses = []
    for sentence in sentences(text):
        low = " ".join(sentence.lower().split())
        toks = set(tokens(sentence))
        verbs = toks & (actions | gestures | scenes)
        if (verbs and not story and not toks & (set(config.first_person) | set(config.addressed))
                and re.search(config.transitions, low)):
            return f"narrates a scene transition ({low[:40]!r})"
        if _said_to_someone(sentence, config):
            continue
        body = re.search(_filled(config.body_subject, config), low)
        if body and body.group(1) not in config.not_verbs:
            return f"narrates the robot ({body.group(0).strip(' .!?,;')!r})"
        for m in re.finditer(rf"{config.clause_starts}({strong})\s+(?:\w+ly\s+)?(\w+)\b", low):
            if m.group(2) in actions or (m.group(1) in person and m.group(2) in config.reading_verbs):
                return f"narrates the scene ({m.group(0).strip(' .!?,;')!r})"
        bare = {t[:-2] if t.endswith("'s") else t for t in toks}  # "Ada's knees"
        named = bare & person and not toks & (set(config.first_person) | set(config.habit_words))
        acting = [t for t in tokens(sentence) if t in actions and t.endswith("s") and t not in config.not_verbs]
        if named and len(acting) >= 2:  # "It checks the cupboard, finds half a loaf and holds it up for Asha"
            return f"narrates the scene ({', '.join(acting[:3])} ... of {sorted(bare & person)[0].title()})"
        speech = toks & (set(config.first_person) | set(config.habit_words)) or sentence.strip().endswith("!")
        if story or speech:
            continue
        found = _actors(sentence, config, gestures, scenes)
        for kind, clause in found:
            if kind == "actor":
                return f"narrates the scene ({clause!r})"
        clauses += [clause for _, clause in found]
    if len(clauses) >= config.min_scene_clauses:
        return f"is scene prose ({'; '.join(clauses[:2])!r})"
    return None


def _actors(sentence: str, config: NarrationConfig, gestures: frozenset, scenes: frozenset) -> list[tuple[str, str]]:
    """The narrating clauses of a sentence said to nobody, as (kind, clause): ``actor`` (a name or another
    capitalised word opening a clause before a gesture, or before any verb and then "and" a gesture: narration on
    its own) or ``scene`` (any other word that is not a pronoun or an auxiliary before a scene verb or a gesture:
    "thunder rumbles", "the kettle begins")."""
    found = list(re.finditer(r"[^\W\d_]+(?:'[^\W\d_]+)*|\d+", sentence))
    raw = [m.group(0) for m in found]
    low = [t.lower() for t in raw]
    skip = set(config.non_actors) | set(config.first_person) | set(config.addressed) | set(config.not_subjects)
    out = []
    for i, word in enumerate(low[:-1]):
        j = i + 1 + (low[i + 1].endswith(config.manner_suffix) and i + 2 < len(low))
        verb = low[j]
        comma = sentence[:found[i].start()].rstrip().endswith((",", ";", ":"))
        starts = i == 0 or comma or low[i - 1] in config.clause_words
        capital = raw[i][:1].isupper() and word not in skip
        later = any(a == "and" and b in gestures for a, b in zip(low[j + 1:], low[j + 2:]))
        if starts and capital and (verb in gestures or (verb.endswith("s") and later)):
            out.append(("actor", f"{raw[i]} {verb}"))
        elif (verb in gestures or verb in scenes) and word not in skip:
            out.append(("scene", f"{raw[i]} {verb}"))
    return out
