"""Honest text provenance with a scripted LLM: an LLM text that copies the pipeline's readings from its prompt is
``copied`` (kept as written), and the robot without emotion never sees a meaning the pipeline composed for it, while
the prompts of the robots with emotion stay byte-identical."""

import json
import string

import pytest

from robochar.character import Character, CharacterConfig
from robochar.util.clock import SimTime
from robochar.expression import compose_meaning
from robochar.prompts import read, render
from test_character import UntouchablePerception, appraisal_reply, percept, scripted

#: These tests exercise the LLM-written path with a scripted model (tests/test_lead.py and tests/test_voice.py test
#: the structure lead).
pytestmark = pytest.mark.usefixtures("llm_leads")

COPY = "The words are sarcastic, and I'm not sure how to explain it."   # recorded: the prompt held the 2nd sentence
ECHOED_MEANING = "what the person really means, using the tone"          # an instruction: the meaning is composed
THOUGHT = "I detect frustration in her flat tone."


def reply(speech="For emergency mood repairs.", thought=THOUGHT, name="speak_only") -> str:
    return json.dumps({"thought": thought, "action": {"name": name}, "speech": speech})


def action_prompt(llm, turn: int = 0) -> str:
    """The text of the action call of the ``turn``-th turn."""
    call = [c for c in llm.calls if c.stage == "action" and c.attempt == 0][turn]
    return "\n".join(text for _, text in call.messages)


@pytest.mark.parametrize("layout", ["shared", "separate", "continuation"])
def test_a_speech_that_copies_the_appraisal_summary_is_copied(bella, perception, layout):
    llm = scripted(appraisal_reply(), reply(COPY))
    ch = Character(bella, llm, config=CharacterConfig(memory=False, action_prompt=layout), perception=perception)
    t = ch.step(percept())
    assert "The words are sarcastic." in action_prompt(llm)          # the appraisal summary the LLM was shown
    assert t.speech == COPY and t.provenance["speech"] == "copied"   # kept as spoken, not credited as its own
    assert t.provenance["thought"] == "llm" and t.provenance["intended_meaning"] == "llm"
    assert "speech copies the pipeline's composed text (fraction 0.50)" in t.notes
    assert json.loads(json.dumps(t.to_dict()))["provenance"]["speech"] == "copied"


def test_own_words_on_the_same_topic_and_the_llms_own_meaning_are_not_copies(bella, perception):
    # the LLM's intended meaning ("The exam went badly.") is its own text: repeating it is not a copy of the pipeline
    llm = scripted(appraisal_reply(), reply("Sorry the exam went badly, Ella. Tea?",
                                            thought="The exam went badly, so she is disappointed. I stay close."))
    t = Character(bella, llm, config=CharacterConfig(memory=False), perception=perception).step(percept())
    assert [t.provenance[k] for k in ("speech", "thought", "intended_meaning")] == ["llm"] * 3
    assert not any("copies" in n for n in t.notes)


def test_a_thought_that_copies_the_composed_meaning_is_copied(bella, perception):
    # the LLM's meaning is unusable, so the pipeline composes one and shows it: a thought repeating it is a copy
    llm = scripted(appraisal_reply(intended_meaning=ECHOED_MEANING),
                   reply(thought="Ella is disappointed today. It means the opposite of what she says."))
    t = Character(bella, llm, config=CharacterConfig(memory=False), perception=perception).step(percept())
    assert t.provenance["intended_meaning"] == "composed" and t.appraisal.intended_meaning.startswith("sarcasm:")
    assert t.provenance["thought"] == "copied" and t.provenance["speech"] == "llm"


def test_an_intended_meaning_that_copies_perceptions_summary_is_copied(bella, perception):
    meaning = "Ella's words mean the opposite, sarcasm is likely."
    llm = scripted(appraisal_reply(intended_meaning=meaning), reply())
    t = Character(bella, llm, config=CharacterConfig(memory=False), perception=perception).step(percept())
    assert "SARCASM likely: the words mean the opposite" in llm.calls[0].messages[1][1]
    assert t.appraisal.intended_meaning == meaning and t.provenance["intended_meaning"] == "copied"
    assert any(n.startswith("intended_meaning copies the pipeline's composed text") for n in t.notes)
    # a copied meaning is still the LLM's text: it is shown in the action prompt as written
    assert f"Meaning: {meaning}" in action_prompt(llm)


def test_words_from_a_memory_are_not_copies(bella, perception, tmp_path):
    from robochar.memory import MemoryStore

    store = MemoryStore(tmp_path / "mem", robot="bella")
    store.add_episode(time=SimTime(1, 9.0), speaker="Ella", utterance="My sister said the words are sarcastic.",
                      importance=8)
    llm = scripted(appraisal_reply(), reply(COPY))
    t = Character(bella, llm, memory=store, perception=perception).step(percept())
    assert any("the words are sarcastic" in r.text for r in t.retrieved)
    assert t.provenance["speech"] == "llm"


# ---- the robot without emotion sees only words and its own LLM appraisal
def no_emotion(bella, *appraisals, memory=None, layout="shared"):
    """A robot without emotion and its scripted LLM: one turn per appraisal reply."""
    llm = scripted(*[r for a in appraisals for r in (a, reply("I'm right here, Ella."))], max_repairs=0)
    ch = Character(bella, llm, memory=memory, config=CharacterConfig(memory=memory is not None, emotion=False,
                   action_prompt=layout), perception=UntouchablePerception())
    return ch, llm


@pytest.mark.parametrize("layout", ["shared", "separate", "continuation"])
def test_the_no_emotion_robot_is_never_shown_a_composed_meaning(bella, layout):
    composed = compose_meaning("Ella", "That went so well.", None, False)
    assert composed == "Ella means what the words say: 'That went so well'"
    ch, llm = no_emotion(bella, appraisal_reply(literal=True, intended_meaning=ECHOED_MEANING), layout=layout)
    t = ch.step(percept())
    assert t.appraisal.intended_meaning == composed and t.provenance["intended_meaning"] == "composed"
    assert t.structure_only["intended_meaning"] == composed      # the trace keeps it, with its provenance
    prompt = action_prompt(llm)
    assert composed not in prompt and "means what the words say" not in prompt and "Meaning:" not in prompt
    # the LLM's own appraisal fields are still shown
    assert "Your appraisal: Their emotion: not perceived. Goal congruence +0.50" in prompt


def test_the_no_emotion_robot_without_an_llm_appraisal_gets_no_appraisal_line(bella):
    ch, llm = no_emotion(bella, '{"nonsense": 1}')
    t = ch.step(percept())
    assert t.appraisal.source == "fallback" and t.provenance["intended_meaning"] == "fallback"
    prompt = action_prompt(llm)
    assert "Your appraisal" not in prompt and t.appraisal.intended_meaning not in prompt.split("What happened:")[0]
    assert "means what the words say" not in prompt and "Now act." in prompt


def test_the_no_emotion_robot_does_not_remember_a_composed_meaning(bella, tmp_path):
    from robochar.memory import MemoryStore

    store = MemoryStore(tmp_path / "mem", robot="bella")
    ch, llm = no_emotion(bella, appraisal_reply(literal=True, intended_meaning=ECHOED_MEANING),
                         appraisal_reply(literal=True), memory=store)
    first = ch.step(percept())
    second = ch.step(percept(t=SimTime(2, 18.0)))
    assert first.provenance["intended_meaning"] == "composed" and second.provenance["intended_meaning"] == "llm"
    assert first.episode_id in [r.id for r in second.retrieved]
    assert "means what the words say" not in json.dumps(store.get([first.episode_id]))
    for call in llm.calls:
        assert "means what the words say" not in " ".join(t for _, t in call.messages), call.stage
    # while the LLM's own meaning is shown as before
    assert "Your appraisal: Meaning: The exam went badly." in action_prompt(llm, turn=1)


# ---- the robots with emotion: their prompts are byte-identical to the layout before the change
def _old(name: str) -> string.Template:
    """The template as it was: the appraisal line written into it."""
    return string.Template(read(name).replace("${appraisal_line}", "Your appraisal: $appraisal\n"))


def test_the_appraisal_line_renders_as_before_in_every_template():
    fields = dict(appraisal="Meaning: sarcasm. Their emotion: stressed (valence -0.60).", affect="Your emotion: x\n",
                  note="(Note: n)\n", actions="- speak_only", percept="Ella: hi", feel=" f,", memories="(nothing)",
                  speaker="Ella", speech_field=render("speech_field", speaker="Ella"))
    for name in ("turn_action", "action", "action_continue"):
        line = render("action_appraisal", appraisal=fields["appraisal"])
        assert render(name, appraisal_line=line, **fields) == _old(name).substitute(fields), name
    assert render("action_appraisal", appraisal="x") == "Your appraisal: x\n"


@pytest.mark.parametrize("meaning", [None, ECHOED_MEANING])
def test_the_robot_with_emotion_is_shown_the_whole_summary_as_before(bella, perception, meaning):
    kw = {} if meaning is None else {"intended_meaning": meaning}
    llm = scripted(appraisal_reply(**kw), reply())
    t = Character(bella, llm, config=CharacterConfig(memory=False), perception=perception).step(percept())
    _, human = next(c for c in llm.calls if c.stage == "action").messages[1]
    affect = render("action_affect", emotion=t.emotion.describe(), mood=_mood(t.mood_after))
    assert f"\nYour appraisal: {t.appraisal.summary()}\n{affect}\nNow act.\n" in human
    assert t.appraisal.summary().startswith(f"Meaning: {t.appraisal.intended_meaning} The words are sarcastic.")


def _mood(mood):
    from robochar.prompts.parts import mood_text

    return mood_text(mood)
