"""What the robot understood of a turn, in the plain form the speech generator plans from.

The character (:mod:`robochar.character`) hands the generator its structured readings: perception's dialogue act,
emotion, valence, sarcasm flag and bodily states; the chosen action; grounding's request, vetoes and memory
proposals; and the memories retrieved this turn (plus the facts memory holds about the people the words name).
:func:`understand` turns them into a :class:`Reading`: who and what the words are about, linked to memory, and the
understood meaning where it differs from the words. Every rule here is general (English function words, a list
of nouns that name events, the shape of a fact sentence); no story's words are in it.

* **Names** the person says (capitalised words other than the speaker's own name and sentence-initial function
  words) are linked to the memory that says who they are ("Mike" -> "Mike teaches Ella's fluids course.").
* **The event the words are about**: a noun phrase headed by an event noun (:data:`EVENT_NOUNS`: exam, interview,
  appointment, match, ...) in the words themselves, else in the linked fact, else, when the words point back
  ("it", "that", "so well", nothing named), in the latest memory of the person that names one. A robot without
  memory knows no event it was not told of.
* **A remembered worry**: a memory of the person with a negative valence about that event (or, when the words
  name no event, the latest such memory): good news then means the worry is over.
* Memory texts are said *to* the person: :func:`to_second_person` turns "Ella's fluids course" into "your fluids
  course" and "she forgot her ID" into "you forgot your ID".
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

#: Nouns that name an event a person goes to, goes through or waits on (general English; not any story's).
EVENT_NOUNS = frozenset("""
exam exams final finals test tests quiz midterm midterms interview interviews appointment appointments checkup
check-up surgery operation scan results result match game race tournament competition recital concert
performance audition rehearsal presentation meeting meetings deadline shift shifts lesson lessons class classes
lecture course seminar trip flight visit visits date wedding funeral party birthday anniversary ceremony
graduation hearing trial review assessment evaluation application project thesis essay assignment homework
tryout tryouts session sessions treatment therapy physio physiotherapy chemo dialysis recovery move
exhibition show contest fair
""".split())
_WORD = re.compile(r"[A-Za-z][A-Za-z'\u2019-]*")
_DET = ("the", "my", "her", "his", "their", "our", "your", "a", "an", "this", "that", "next", "today's",
        "tomorrow's", "tonight's", "big")
_FUNCTION = frozenset("""
i you he she it we they me him her us them my your his its our their a an the this that these those and or but
so if then when what who why how where which oh ok okay well yes no not hey hi hello please thanks thank sorry
just guess really wow look listen yeah hmm um uh ah
""".split())
_STOP_NP = frozenset("""of to for with and or but in on at by from about is are was were be been before after during
until till since past through into than like as""".split())
#: What makes the words after it a comparison, not an event the person has ("feels like failing an exam"); "like"
#: as a verb ("I'd like to move my interview") is none.
_SIMILE = re.compile(r"\b(?:feels?|felt|feeling|looks?|looked|looking|seems?|seemed|sounds?|sounded|just|exactly|"
                     r"much)\s+like\b|\bas\s+(?:if|though)\b")
_THIRD_TO_SECOND = {"she": "you", "he": "you", "they": "you", "herself": "yourself", "himself": "yourself",
                    "themselves": "yourself", "hers": "yours", "his": "your", "their": "your", "theirs": "yours",
                    "him": "you", "them": "you"}
_BE = {"is": "are", "was": "were", "has": "have", "does": "do", "doesn't": "don't", "isn't": "aren't",
       "wasn't": "weren't", "hasn't": "haven't"}
_ADVERBS = frozenset("always usually often never still also sometimes really just only already".split())
#: A request for someone else: "make him ...", "get her ...", "for them", "for Kofi" (a capitalised name).
_FOR_OTHER = re.compile(r"\b(make|get|give|bring|pour|brew|fix|serve|hand|fetch) (him|her|them)\b|"
                        r"\bfor (him|her|them|[A-Z][a-z]+)\b")
#: Someone named is here now ("Kofi's here", "Sam just arrived"; not "here in ten minutes").
_ARRIVES = (r"\b{name}(?:'s|\s+is|\s+has)?\s+(?:just\s+)?(?:here|home|back|arrived|at\s+the\s+door|outside)\b(?!\s+in\b)|"
            r"\b{name}\s+just\s+(?:arrived|got\s+here)")
POINTING = re.compile(r"^\W*(it|that|this)\b|\b(it|that|this) (went|was|is|turned|worked|got)\b|"
                       r"\b(so|really|totally) (well|great|fine|fun)\b", re.IGNORECASE)


def points_back(utterance: str | None) -> bool:
    """The words point back to something unnamed ("it", "that", "so well"), or there are no words at all."""
    return bool(POINTING.search(utterance or "")) or not (utterance or "").strip()


@dataclass(frozen=True)
class Memory:
    """A memory as the generator sees it.

    Attributes:
        id, text, kind: The record (``episodic`` or ``semantic``).
        subject, relation, object: The structured fact, where memory holds one ("" otherwise).
        people, objects: Who and what it names.
        valence: The person's valence in it (episodes: as perceived then; facts: as stored).
        day, hours: When (absolute simulated hours, for recency).
        speaker: Who spoke in an episode ("" for a fact).
        said: The person's words in an episode ("" for a fact).
        source: ``seed``, ``turn``, ``reflection``, ...
    """

    id: str
    text: str
    kind: str = "semantic"
    subject: str = ""
    relation: str = ""
    object: str = ""
    people: tuple = ()
    objects: tuple = ()
    valence: float = 0.0
    day: int = 0
    hours: float = 0.0
    speaker: str = ""
    said: str = ""
    source: str = ""


@dataclass
class Reading:
    """What the robot understood (the generator's whole input besides the style).

    Attributes:
        speaker: The person.
        utterance: Their words.
        act: Perception's dialogue act (greeting, farewell, thanks, request, question, statement).
        emotion: Their perceived emotion (None without emotion).
        valence: Their perceived valence (None without emotion: plain acts that name no feeling).
        emotion_valence: The perceived emotion category's own valence (its centre on the circumplex), or None.
        emotion_arousal: The same category's arousal, or None.
        sarcasm: The words say the opposite of what is meant.
        states: Bodily states perceived (tired, hungry, ...).
        action, args: The chosen action and its arguments.
        action_intents: What the action does for the person (the action space's intents).
        grounding: Grounding's record (request, vetoes, proposals) as a dict, or None.
        recalled: How many memories were retrieved (0: the robot knows nothing of the context; None: no memory).
        named: [(name, fact in the second person or "")] for the people the words name.
        topic: The event the words are about ("the fluids final"), or "".
        worry: A memory of a worry about that event (its id), or "".
        liked: Objects memory says the person likes or is comforted by.
        when: A remembered time phrase for a reminder ("last semester"), or "".
        robot_emotion: The robot's emotion family (None without emotion).
        hour: The simulated hour of the day (None: unknown).
        for_other: The request is for someone else ("make him a cocoa", "a tea for Kofi").
        guests: People the words say are arriving or here ("Kofi's here!"): greeted, not explained.
        descriptions: Object name -> its description (the action space's), for naming it in speech.
    """

    speaker: str
    utterance: str = ""
    act: str = "statement"
    emotion: str | None = None
    valence: float | None = None
    emotion_valence: float | None = None
    emotion_arousal: float | None = None
    sarcasm: bool = False
    states: list = field(default_factory=list)
    action: str = "speak_only"
    args: dict = field(default_factory=dict)
    action_intents: tuple = ()
    grounding: dict | None = None
    recalled: int | None = None
    named: list = field(default_factory=list)
    topic: str = ""
    worry: str = ""
    liked: list = field(default_factory=list)
    when: str = ""
    robot_emotion: str | None = None
    hour: float | None = None
    for_other: bool = False
    guests: list = field(default_factory=list)
    descriptions: dict = field(default_factory=dict)

    @property
    def plain(self) -> bool:
        """No emotion perceived (the emotionless robot): acts name no feeling."""
        return self.valence is None

    @property
    def mood(self) -> str:
        """``bad``, ``good`` or ``neutral`` (``plain`` without a valence), from what was perceived, read together:

        - sarcasm with a valence not clearly good is bad (the words say the opposite);
        - a named emotion whose category is clearly good or bad (``emotion_valence`` beyond +/-0.3: "disappointed",
          "frustrated", "relieved") gives its mood, unless the valence clearly says the opposite (beyond 0.3);
        - "neutral" named gives neutral unless the valence is clearly good or bad (beyond +/-0.3: "I hate the
          sevens!" with tears is no neutral moment, whatever the label);
        - else the valence (beyond +/-0.15).
        """
        if self.valence is None:
            return "plain"
        v, cv = self.valence, self.emotion_valence
        if self.sarcasm and v <= 0.15:
            return "bad"
        if (self.emotion or "").lower() == "neutral":
            return "bad" if v < -0.3 else "good" if v > 0.3 else "neutral"
        if cv is not None and abs(cv) > 0.3 and not (cv * v < 0 and abs(v) > 0.3):
            return "bad" if cv < 0 else "good"
        return "bad" if v < -0.15 else "good" if v > 0.15 else "neutral"

    def to_dict(self) -> dict:
        return {"act": self.act, "mood": self.mood, "named": [list(n) for n in self.named], "topic": self.topic,
                "worry": self.worry, "liked": list(self.liked), "when": self.when, "recalled": self.recalled}


def to_second_person(text: str, person: str) -> str:
    """A memory sentence about ``person`` said to them: their name and the third-person pronouns that stand for
    them become "you" / "your", with the verb right after agreeing ("Ella is" -> "you are", "she likes" -> "you
    like"). Other people's names are kept."""
    if not text:
        return ""
    name = re.escape(person.strip()) if person and person.strip() else None
    out = text.strip()
    if name:
        out = re.sub(rf"\b{name}['\u2019]s\b", "your", out)
        out = re.sub(rf"\b{name}\b", "you", out)
    tokens = re.split(r"(\W+)", out)
    result: list[str] = []
    just_you = False
    for i, tok in enumerate(tokens):
        low = tok.lower()
        if not tok or not tok[0].isalpha():
            result.append(tok)
            continue
        new = tok
        if low == "her":  # possessive before a word, else object
            nxt = next((t for t in tokens[i + 1:] if t.strip()), "")
            new = "your" if nxt[:1].isalpha() and nxt.lower() not in _STOP_NP else "you"
        elif low in _THIRD_TO_SECOND:
            new = _THIRD_TO_SECOND[low]
        elif just_you and low in _BE:
            new = _BE[low]
        elif just_you and low not in _ADVERBS and low.endswith("s") and len(low) > 3 and not low.endswith("ss"):
            new = low[:-3] + "y" if low.endswith("ies") else low[:-2] if re.search(r"(ch|sh|x|o)es$", low) \
                else low[:-1]
        if tok[0].isupper() and new[:1].islower():
            new = new[:1].upper() + new[1:]
        result.append(new)
        just_you = new.lower() == "you" or (just_you and low in _ADVERBS)
    return "".join(result)


def names_in(utterance: str, speaker: str, known: set[str] = frozenset()) -> list[str]:
    """People the words name: capitalised words that are not function words, not the speaker, not the first word
    of a sentence unless memory knows the name."""
    out = []
    for m in re.finditer(r"(^|[.!?]\s+|\s)([A-Z][a-z]+)\b", utterance or ""):
        word = m.group(2)
        first = m.group(1).strip() != "" or m.start() == 0
        if word.lower() in _FUNCTION or word == speaker or word in out:
            continue
        if first and word not in known:
            continue
        out.append(word)
    return out


def event_phrase(text: str) -> str:
    """The first noun phrase headed by an event noun in ``text`` ("the fluids final", "her driving test"), with at
    most two words before the noun and none across a preposition ("an hour before physio" is "physio"), or "";
    a noun in a comparison ("feels like he is failing an exam") names no event."""
    words = _WORD.findall(text or "")
    for i, w in enumerate(words):
        if w.lower() not in EVENT_NOUNS:
            continue
        if _SIMILE.search(" ".join(words[max(0, i - 6):i]).lower()):
            continue  # "he feels like he is failing an exam": a comparison, not an event of his
        while i + 1 < len(words) and words[i + 1].lower() in EVENT_NOUNS:  # "the test results"
            i += 1
        start = i
        while start > 0 and i - start < 2 and words[start - 1].lower() not in _STOP_NP \
                and words[start - 1].lower() not in _FUNCTION and words[start - 1].lower() not in _DET:
            start -= 1
        det = words[start - 1].lower() if start > 0 and words[start - 1].lower() in _DET else ""
        if start == i and not det:
            continue  # a bare "test" or "class": too vague to name
        phrase = " ".join(words[start:i + 1]).lower()
        return f"{det or 'the'} {phrase}".replace("a final", "the final")
    return ""


def _your(phrase: str) -> str:
    """The person's event said to them: "my / her exam" -> "your exam", "that / an exam" -> "the exam"."""
    return re.sub(r"^(that|this|an?)\b", "the", re.sub(r"^(my|her|his|their)\b", "your", phrase))


def understand(base: Reading, memories: list[Memory], name_facts: dict[str, list[Memory]] | None = None) -> Reading:
    """Fill ``base``'s memory-derived fields (named, topic, worry, liked, when) from the memories.

    Args:
        base: The reading with the perceived fields set.
        memories: This turn's retrieved memories, best first (empty without memory).
        name_facts: name -> facts memory holds about that person (whether or not retrieved).
    """
    speaker = base.speaker
    name_facts = name_facts or {}
    known = set(name_facts) | {p for m in memories for p in m.people}
    named, guests = [], []
    for name in names_in(base.utterance, speaker, known):
        if re.search(_ARRIVES.format(name=re.escape(name)), base.utterance or "", re.IGNORECASE):
            guests.append(name)  # someone arriving is greeted; who they are is known to the person
            continue
        facts = list(name_facts.get(name, [])) + [m for m in memories if m.kind == "semantic" and name in m.text]
        fact = next((f for f in facts if f.subject == name or f.text.startswith(name)), facts[0] if facts else None)
        said = _first_sentence(to_second_person(fact.text, speaker)) if fact else ""
        # a link is said when the fact ties the person to something the words may be about (an event, a course):
        # telling someone who their own family is says nothing they do not know
        named.append((name, said if said and event_phrase(said) else ""))
    base.named, base.guests = named, guests
    asked = bool((base.grounding or {}).get("request"))
    base.for_other = asked and bool(_FOR_OTHER.search(base.utterance or ""))
    topic = _your(event_phrase(base.utterance))
    if not topic:
        for _, fact in named:
            topic = event_phrase(fact)
            if topic:
                break
    episodes = sorted((m for m in memories if m.kind == "episodic" and m.speaker == speaker and m.source == "turn"),
                      key=lambda m: -m.hours)
    if not topic and memories and (points_back(base.utterance) or base.act in ("farewell", "greeting")):
        pool = episodes + [m for m in memories if m not in episodes]
        for m in pool:
            topic = _your(event_phrase(_words_of(m, speaker)))
            if topic:
                break
    # a remembered worry: a memory of the person with a negative valence; good news then means it is over. The
    # event it names is the topic when the words' own topic shares a content word with it (the teacher's course
    # and the course's final) or when the words name none.
    worries = [m for m in memories if m.valence <= -0.2 and m.speaker in ("", speaker)]
    worry_events = [(m, _your(event_phrase(_words_of(m, speaker)))) for m in sorted(worries, key=lambda m: -m.hours)]
    base.worry = ""
    for m, event in worry_events:
        if event and (not topic or _shares_word(event, topic)):
            topic, base.worry = event, m.id
            break
    if not base.worry and worries and not topic:
        base.worry = worries[0].id
    base.topic = topic
    base.liked = list(dict.fromkeys(m.object for m in memories if m.relation in ("likes", "comforted_by")
                                    and m.object and _about_speaker(m, speaker)))
    base.when = next((w for m in memories for w in [_when(m.text)] if w), "")
    return base


def _about_speaker(m: Memory, speaker: str) -> bool:
    """A fact about the speaker: its subject is them, or it has none and names only them."""
    if m.subject:
        return m.subject.strip().lower() == speaker.strip().lower()
    others = [p for p in m.people if p.strip().lower() != speaker.strip().lower()]
    return speaker in m.text and not others


def _words_of(m: Memory, speaker: str) -> str:
    """What a memory says of the person, to read an event from: an own turn's episode by what the person said in it
    (never the robot's own words stored with it); a seed or a fact by its text, said to the person."""
    if m.kind == "episodic" and m.source == "turn":
        return m.said or ""
    return to_second_person(m.text, speaker)


def _shares_word(a: str, b: str) -> bool:
    """Two phrases share a content word (not a determiner or function word)."""
    wa = {w.lower() for w in _WORD.findall(a)} - _FUNCTION - set(_DET)
    return bool(wa & ({w.lower() for w in _WORD.findall(b)} - _FUNCTION - set(_DET)))


def _first_sentence(text: str) -> str:
    return re.split(r"(?<=[.!?;])\s+", text.strip())[0].rstrip(".;")


def _when(text: str) -> str:
    m = re.search(r"\b((?:last|this|that) (?:semester|term|week|month|year|time|night|morning|evening|winter|"
                  r"summer|spring|autumn|fall)|yesterday)\b", text or "", re.IGNORECASE)
    return m.group(1).lower() if m else ""
