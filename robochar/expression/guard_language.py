"""Which language a reply is in, and whether the person spoke or asked for it.

Two identifiers. fastText's ``lid.176`` (:mod:`robochar.expression.guard_langid`) names a reply's or a sentence's
language when it is sure (``model_reply_p``) and gives every language it finds in the person's words at
``model_person_p`` or more. Where it is not sure, a small identifier of the guard's own decides: common function
words of 20 Latin-script languages, letters only some of them use, and the writing system of the others.

:func:`identify` returns a language code or None when the text gives too little evidence (a name, "Morning!").
:func:`other_language` says whether a reply is in a language the person neither spoke nor asked for.
"""

from __future__ import annotations

import re
import unicodedata
from functools import lru_cache
from typing import Annotated

from pydantic import Field

from robochar.util.configs import config_dataclass
from robochar.expression import guard_langid
from robochar.expression.guard_words import raw_tokens, sentences, tokens

#: Function words (and the commonest courtesies) per language, one string of space-separated words each. Words that
#: are also common English words ("die", "was", "pour", "son", "come", "ale") are left out on purpose.
FUNCTION_WORDS = (
    "en: the and or but if of to in on at by for with from into about is are was were be been am do does did "
    "have has had will would can could should not no yes it its this that these those there here what which who "
    "when where why how i you he she we they me him her us them my your his our their i'm you're it's that's "
    "don't can't won't isn't let's i'll you'll we'll i've just very too also so now then than some any all more "
    "much really still even only again please thanks thank sorry okay well good right like get got go make sure "
    "time day today tonight tomorrow morning night evening hello hi hey bye welcome yeah here's what's there's "
    "see know think want need come look take give tell feel love off out up down back over ah wow nice great "
    "lovely ready done let me we're they're she's he's isn't wasn't didn't doesn't got gotta gonna um uh er erm "
    "hmm mm ah ha ooh aw huh",
    "es: el la los las un una unos unas y pero que del al en con por para sin sobre es son está están estás estoy "
    "soy eres fue ser estar hay muy más menos ya también como cuando donde dónde qué quién cómo porque sí lo le "
    "les se nos te mi tu su sus mis tus nuestro este esta esto ese esa eso aquí allí ahora hoy mañana noche día "
    "bien mal gracias hola adiós buenos buenas buen favor claro vale vamos tengo tienes tiene hace nada todo todos "
    "siempre nunca puedes puedo quieres quiero voy vas va pasa",
    "fr: le la les un une des et ou mais que qui de du au aux dans avec par sur sans est sont suis êtes sommes "
    "était été être avoir ai avons avez ont ne pas très bien aussi déjà encore toujours jamais ce cette ces ça "
    "cela ici là maintenant aujourd'hui demain soir nuit jour merci bonjour bonsoir salut oui je tu il elle nous "
    "vous ils elles te se mon ton ma ta sa mes tes ses notre votre leur moi toi lui vais vas va fait faire peux "
    "veux c'est j'ai qu'il quoi comment pourquoi quand où bientôt tout tous rien bonne sûr",
    "de: der das den dem des ein eine einen einem einer und oder aber dass wenn weil ist sind bist waren haben "
    "bin habe hast nicht kein keine sehr auch noch schon immer nie jetzt heute morgen abend nacht danke bitte hallo "
    "tschüss guten gute ja nein ich du sie wir ihr mich dich mir dir uns euch mein dein unser zu mit von bei "
    "nach aus für über unter auf wie wer wo warum wann hier dort alles nichts etwas doch schön",
    "it: il gli un uno una ed ma che di del della dei delle da dal con per su tra fra è sono sei siamo essere "
    "avere ho hai abbiamo non molto più anche già ancora sempre mai questo questa quello quella qui qua ora oggi "
    "domani sera notte giorno grazie ciao buongiorno buonasera sì io tu lui lei noi voi loro mi ti ci vi mio tuo "
    "suo nostro cosa quando dove perché bene tutto niente bella bello nuovo",
    "pt: os um uma uns umas ou mas que de do da dos das na nas em com por para pelo pela sem é são está estão "
    "estou sou foi ser estar tem tenho muito mais também já ainda sempre nunca não sim este esta isso isto aqui "
    "agora hoje amanhã noite dia obrigado obrigada olá tchau bom boa bem eu ele ela nós vocês você meu minha seu "
    "sua nosso quando onde porque tudo nada fico feliz",
    "nl: de het een en maar dat dit deze op aan voor naar bij uit om onder zijn ben bent waren hebben heb hebt "
    "heeft niet geen erg ook nog altijd nooit nu vandaag morgen avond nacht dag dank bedankt alsjeblieft hallo "
    "doei goed ja nee ik jij je hij zij ze wij jullie mij mijn jouw ons wat wie waar waarom wanneer hier daar "
    "alles niets natuurlijk wil wilt graag lekker",
    "pl: w z na nie jest są się że co jak czy już tak jeszcze bardzo ja ty ona wy oni mnie mi ci jej mu nas "
    "tego mój moja twój twoja nasz od dla przez przy bez dzisiaj dziś jutro wieczorem dobry dobranoc dzień "
    "dziękuję proszę cześć też tylko wszystko nic gdzie kiedy dlaczego będzie był była było mam masz możesz "
    "powiedz coś",
    "sv: och att det som en ett är var har jag du han vi ni de dem mig dig sig vår inte ingen mycket också redan "
    "alltid aldrig nu idag imorgon kväll natt dag tack hej hejdå bra ja nej med för på av från om över vad vem "
    "varför när hur här där allt inget lugnt kan ska vill",
    "da: og at det som en et er var har jeg du han hun vi de dem mig dig sig ikke ingen meget også allerede "
    "altid aldrig nu aften nat dag tak hej farvel godt ja nej med på af fra om hvad hvem hvor hvorfor hvornår "
    "hvordan her der alt intet kan skal vil",
    "no: og å det som en et er var har jeg du han hun vi dere de dem meg deg seg ikke ingen veldig også allerede "
    "alltid aldri nå kveld natt takk hei godt ja nei med på av fra om hva hvem hvor hvorfor når hvordan her der "
    "alt ingenting kan skal vil",
    "tr: ve bir bu şu da de ne için çok mi mı mu mü ben sen biz siz onlar benim senin bizim ile gibi ama değil "
    "var yok evet hayır teşekkürler teşekkür ederim merhaba günaydın iyi akşamlar geceler hoş geldin geldiniz "
    "hazır şimdi bugün yarın akşam gece şey hiç nasıl neden nerede zaman lütfen tamam",
    "cs: je jsem jsi jsme jsou se že co jak ale ano ne už ještě velmi taky také já ty ona vy oni mě mi tě ti můj "
    "moje tvůj náš pro od bez dnes zítra večer noc den děkuji prosím ahoj dobrý dobrou dobře všechno nic kde kdy "
    "proč bude byl byla mám máš můžeš",
    "fi: ja ei että se hän minä sinä te minun sinun meidän mutta tai kun jos niin myös jo vielä aina koskaan nyt "
    "tänään huomenna ilta yö päivä kiitos hei moi näkemiin hyvä hyvää kyllä joo mitä kuka missä miksi milloin "
    "miten täällä siellä kaikki mitään olen olet oli olla",
    "id: dan yang di ke dari untuk dengan ini itu ada tidak bukan saya aku kamu anda dia kami kita mereka sudah "
    "belum akan sangat juga lagi selalu sekarang hari besok malam terima kasih halo selamat pagi siang baik apa "
    "siapa kenapa bagaimana semua",
    "ro: și în la cu de pe pentru este sunt nu da eu tu el ea noi voi ei mea meu tău ce care când unde cum foarte "
    "mulțumesc bună ziua seara noapte mâine azi acum aici tot nimic",
    "vi: và của là không có được cho này những một các người trong với để đã rất bạn tôi em anh chị mình cảm ơn "
    "xin chào nhé rồi đi ăn uống ngủ đây đó gì sao nào",
    "tl: ang ng mga sa na ay si ko mo ka siya kami tayo sila ito iyan hindi oo po salamat kumain ba ikaw ako natin "
    "lang rin naman kasi",
    "sw: wa kwa ni za katika hii huo sana mimi wewe yeye sisi ninyi wao asante habari nzuri karibu ndiyo hapana "
    "leo kesho",
    "hu: az és hogy nem egy meg már csak még ez én te ő mi ti ők köszönöm szia jó reggelt estét éjszakát "
    "igen nagyon",
)

#: Letters only some Latin-script languages use: ``code: letters``.
LETTER_HINTS = ("es: ñ¿¡", "de: ßü", "pl: ąęłńśźżć", "tr: ğış", "pt: ãõ", "fr: çœêèûùîôâë", "sv: åäö", "da: æøå",
                "no: æøå", "cs: řěůčšžý", "ro: șțăâî", "it: àèìòù",
                "vi: đơưạảấầẩẫậắằẳẵặẹẻẽếềểễệỉịọỏốồổỗộớờởỡợụủứừửữựỳỵỷỹ", "hu: őű")

#: Writing systems of other languages: ``code: script`` (script as in the Unicode character names).
SCRIPTS = ("ja: HIRAGANA", "ja: KATAKANA", "ko: HANGUL", "zh: CJK", "ru: CYRILLIC", "el: GREEK", "ar: ARABIC",
           "he: HEBREW", "hi: DEVANAGARI", "th: THAI", "bn: BENGALI", "ta: TAMIL", "ka: GEORGIAN", "hy: ARMENIAN")

#: Names of languages a person may ask for, in English and in the language itself: ``code: names``.
LANGUAGE_NAMES = (
    "en: english", "es: spanish español espanol castellano", "fr: french français francais",
    "de: german deutsch", "it: italian italiano", "pt: portuguese português portugues brazilian",
    "nl: dutch nederlands flemish", "pl: polish polski", "sv: swedish svenska", "da: danish dansk",
    "no: norwegian norsk", "tr: turkish türkçe", "cs: czech čeština", "fi: finnish suomi", "id: indonesian malay",
    "ro: romanian română", "vi: vietnamese", "tl: tagalog filipino",
    "sw: swahili kiswahili", "hu: hungarian magyar", "ru: russian ukrainian русский", "el: greek", "ar: arabic",
    "he: hebrew",
    "hi: hindi", "zh: chinese mandarin cantonese 中文", "ja: japanese 日本語", "ko: korean", "th: thai",
    # the commonest languages' names in other languages ("Antworte auf Englisch", "en anglais", "po angielsku")
    "en: englisch anglais inglés ingles inglese inglês engels angielski angielsku английский английски "
    "англійська 英語 英语 영어 ingilizce englanti engelsk engelska",
    "es: spanisch espagnol spagnolo espanhol spaans hiszpański испанский スペイン語 西班牙语",
    "fr: französisch französich francés frances francese francês frans francuski французский フランス語 法语",
    "de: allemand alemán aleman tedesco alemão duits niemiecki немецкий ドイツ語 德语",
    "it: italienisch italien italiano italiaans włoski итальянский イタリア語",
    "bn: bengali", "ta: tamil", "ka: georgian", "hy: armenian")


@config_dataclass
class LanguageConfig:
    """The language identifier and when a reply's language is a fault.

    Attributes:
        function_words: ``code: words`` per Latin-script language (:data:`FUNCTION_WORDS`).
        letter_hints: ``code: letters`` that only some languages use (:data:`LETTER_HINTS`); a lower-case word
            holding one adds ``hint_weight`` to those languages.
        scripts: ``code: SCRIPT`` (:data:`SCRIPTS`): letters of that Unicode script point to the language.
        names: ``code: names`` (:data:`LANGUAGE_NAMES`): naming a language in the utterance asks for it.
        hint_weight: Score of a word holding a hint letter.
        min_score: A language needs at least this score to be identified at all.
        strong_score: A score at which a language is identified whatever share of the words it covers ...
        min_share: ... else its hits must cover at least this share of the words.
        script_share: Share of a text's letters in one non-Latin script that identifies the text by its script.
        default_language: The person's language when their words and the cues give none.
        min_person_words: An utterance of fewer words (names left out) does not rule out ``default_language``
            for the reply ("Bella?" read as Italian, answered in English).
        sentence_min_words: A sentence of at least this many words is also identified on its own (a reply that
            switches language in its second sentence).
        quote_marks: Regular expression of quoted spans, left out when identifying (a phrase the person asked for).
        use_model: Whether fastText's identifier is asked at all (False: the function words and scripts only).
        model_reply_p: fastText's likeliest language of a reply or a sentence at this probability or more is its
            language (below it, the function words decide).
        model_person_p: Every language fastText gives the person's words (or one of their sentences) at this
            probability or more is one of theirs.
        model_min_words: A text of fewer words (names left out) is not given to fastText ("Hey Juno.").
        model_part_words: A sentence or clause of the person's words with fewer words than this ("Wish me luck", to
            fastText French at 0.25) adds a language only at ``model_part_p`` or more.
        model_part_p: See ``model_part_words``.
        same_language: Space-separated codes read as one language (close standards fastText tells apart).
        model_refines: ``code: codes``: a text the function words or the script read as ``code`` is one of
            ``codes`` when fastText is sure of it (one script, several languages: Ukrainian written in Cyrillic).
    """

    function_words: tuple[str, ...] = FUNCTION_WORDS
    letter_hints: tuple[str, ...] = LETTER_HINTS
    scripts: tuple[str, ...] = SCRIPTS
    names: tuple[str, ...] = LANGUAGE_NAMES
    hint_weight: Annotated[float, Field(ge=0.0)] = 0.5
    min_score: Annotated[float, Field(gt=0.0)] = 1.0
    strong_score: Annotated[float, Field(gt=0.0)] = 2.0
    min_share: Annotated[float, Field(ge=0.0, le=1.0)] = 0.5
    script_share: Annotated[float, Field(gt=0.0, le=1.0)] = 0.5
    default_language: str = "en"
    sentence_min_words: Annotated[int, Field(ge=1)] = 3
    min_person_words: Annotated[int, Field(ge=1)] = 2
    quote_marks: str = r"(?<!\w)['\"\u2018\u201c][^'\"\u2019\u201d]{1,60}['\"\u2019\u201d](?!\w)"
    use_model: bool = True
    model_reply_p: Annotated[float, Field(gt=0.0, le=1.0)] = 0.8
    model_person_p: Annotated[float, Field(gt=0.0, le=1.0)] = 0.2
    model_min_words: Annotated[int, Field(ge=1)] = 2
    model_part_words: Annotated[int, Field(ge=1)] = 4
    model_part_p: Annotated[float, Field(gt=0.0, le=1.0)] = 0.5
    same_language: tuple[str, ...] = ("hr sr bs sh", "id ms", "no nb nn", "zh yue wuu")
    model_refines: tuple[str, ...] = ("ru: uk be bg mk sr kk ky tg mn", "ar: fa ur ps ckb", "hi: mr ne")

    def __post_init__(self) -> None:
        for name in ("function_words", "letter_hints", "scripts", "names"):
            for entry in getattr(self, name):
                if ":" not in entry or not entry.split(":", 1)[0].strip():
                    raise ValueError(f"LanguageConfig.{name} must hold 'code: ...' entries (got {entry!r})")
        try:
            re.compile(self.quote_marks)
        except re.error as err:
            raise ValueError(f"LanguageConfig.quote_marks must be a regular expression ({err})") from None


def _entries(entries: tuple[str, ...]) -> list[tuple[str, str]]:
    return [(code.strip(), rest.strip()) for code, rest in (e.split(":", 1) for e in entries)]


@lru_cache(maxsize=8)
def _tables(config: LanguageConfig) -> tuple[dict, dict, dict, dict]:
    words = {}
    for code, text in _entries(config.function_words):
        words.setdefault(code, set()).update(text.split())
    hints = {code: set(letters) for code, letters in _entries(config.letter_hints)}
    scripts = {script: code for code, script in _entries(config.scripts)}
    names = {}
    for code, text in _entries(config.names):
        for name in text.split():
            names[name] = code
    return words, hints, scripts, names


def _script_language(text: str, config: LanguageConfig) -> str | None:
    """The language of a text written mostly in one non-Latin script (kana before Han: Japanese mixes both)."""
    _, _, scripts, _ = _tables(config)
    counts, letters = {}, 0
    for ch in text:
        if not ch.isalpha():
            continue
        letters += 1
        name = unicodedata.name(ch, "")
        for script, code in scripts.items():
            if name.startswith(script):
                counts[code] = counts.get(code, 0) + 1
                break
    if not letters or sum(counts.values()) < config.script_share * letters:
        return None
    if "ja" in counts:
        return "ja"
    return max(counts, key=counts.get)


def scores(text: str, config: LanguageConfig = LanguageConfig()) -> dict[str, float]:
    """Score per Latin-script language: its function words in ``text`` plus ``hint_weight`` per lower-case word
    holding one of its hint letters."""
    words, hints, _, _ = _tables(config)
    toks = tokens(text)
    lower = [set(t) for t in raw_tokens(text) if t[:1].islower()]  # capitalised words may be names ("Sofía")
    out = {}
    for code, vocab in words.items():
        s = float(sum(t in vocab for t in toks))
        if code in hints:
            s += config.hint_weight * sum(bool(hints[code] & letters) for letters in lower)
        if s:
            out[code] = s
    return out


def _unnamed(text: str) -> list[str]:
    """The tokens of ``text`` without capitalised words inside a sentence (names: "Guten Appetit, Tom!")."""
    out = []
    for sentence in sentences(text):
        raw = raw_tokens(sentence)
        out += [t.lower() for i, t in enumerate(raw) if i == 0 or not t[:1].isupper()]
    return out


def identify(text: str, config: LanguageConfig = LanguageConfig()) -> str | None:
    """The language of ``text`` (a code of ``config``), or None when the evidence is too thin.

    A text mostly in one non-Latin script is that script's language. Otherwise the best-scoring language
    (:func:`scores`) is returned when it scores at least ``min_score``, strictly more than every other language,
    and at least ``strong_score`` or hits covering ``min_share`` of the words.
    """
    by_script = _script_language(text or "", config)
    if by_script:
        return by_script
    s = scores(text, config)
    if not s:
        return None
    ranked = sorted(s.items(), key=lambda kv: -kv[1])
    best, top = ranked[0]
    if top < config.min_score or (len(ranked) > 1 and ranked[1][1] >= top):
        return None
    n = max(1, len(_unnamed(text)))
    if top >= config.strong_score or top / n >= config.min_share:
        return best
    return None


def requested_languages(utterance: str, config: LanguageConfig = LanguageConfig()) -> set[str]:
    """Languages the person names in their words ("Can you speak Dutch with me?", "in Spanish")."""
    _, _, _, names = _tables(config)
    return {names[t] for t in tokens(utterance) if t in names}


def person_language(utterance: str, cues: str = "", config: LanguageConfig = LanguageConfig()) -> str:
    """The person's language by the function words and scripts: of their words, else of the cues, else
    ``config.default_language``."""
    return identify(utterance, config) or identify(cues, config) or config.default_language


def _one_language(code: str, config: LanguageConfig) -> str:
    """``code`` as the first code of its ``same_language`` group (``sr`` -> ``hr``)."""
    for group in config.same_language:
        codes = group.split()
        if code in codes:
            return codes[0]
    return code


def person_languages(utterance: str, cues: str = "", config: LanguageConfig = LanguageConfig()) -> set[str]:
    """Every language of the person: :func:`person_language`, the ones they ask for, and fastText's at
    ``model_person_p`` on their words and on each of their sentences; the default too when their words are too few
    to rule it out ("Bella?")."""
    allowed = {person_language(utterance, cues, config)} | requested_languages(utterance, config)
    if len(_unnamed(utterance)) < config.min_person_words:
        allowed.add(config.default_language)
    if config.use_model and len(_unnamed(utterance)) >= config.model_min_words:
        clauses = [c for s in sentences(utterance) for c in re.split(r"[,;:]", s)]
        allowed |= {code for code, p in guard_langid.languages(utterance) if p >= config.model_person_p}
        for part in sentences(utterance) + [c for c in clauses if len(tokens(c)) >= 2]:  # short parts mislead it
            floor = config.model_person_p if len(tokens(part)) >= config.model_part_words else config.model_part_p
            allowed |= {code for code, p in guard_langid.languages(part) if p >= floor}
    return {_one_language(code, config) for code in allowed}


def reply_languages(text: str, config: LanguageConfig = LanguageConfig()) -> set[str]:
    """What a reply or a sentence may be in: :func:`identify`'s language, refined by fastText within one script
    (``model_refines``: Ukrainian, not Russian), and fastText's when it is sure (``model_reply_p``). Each identifier
    errs where the other does not (to fastText "Too much, huh?" is Spanish; to the function words "¿Te preparo
    algo de merendar?" is French), so a reply is in another language only when neither names one of the person's.
    """
    own = identify(text, config)
    out = {own} if own else set()
    if not config.use_model or len(_unnamed(text)) < config.model_min_words:
        return out
    best = guard_langid.languages(text, k=1)
    if not best or best[0][1] < config.model_reply_p:
        return out
    code = best[0][0]
    refines = {c.strip(): set(rest.split()) for c, rest in (e.split(":", 1) for e in config.model_refines)}
    if own in refines and code in refines[own]:
        return {code}
    return out | {code}


def other_language(text: str, utterance: str = "", cues: str = "",
                   config: LanguageConfig = LanguageConfig()) -> str | None:
    """Why ``text`` is in a language the person neither spoke nor asked for, or None.

    Quoted spans are left out (a phrase the person asked for: "It's 'buenas noches'."); the whole text and every
    sentence of at least ``sentence_min_words`` words are identified (:func:`reply_language`) and held against
    :func:`person_languages`: a fault when some identifier names a language and none names one of the person's.
    """
    allowed = person_languages(utterance, cues, config)
    spoken = re.sub(config.quote_marks, " ", text or "")
    if not tokens(spoken):
        spoken = text or ""
    parts = [spoken] + [s for s in sentences(spoken) if len(tokens(s)) >= config.sentence_min_words]
    for part in parts:
        langs = {_one_language(code, config) for code in reply_languages(part, config)}
        if langs and not langs & allowed:
            return (f"in {'/'.join(sorted(langs))!r} ({part.strip()[:40]!r}), not the person's or a requested "
                    f"language ({', '.join(sorted(allowed))})")
    return None
