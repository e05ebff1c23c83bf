"""CharacterConfig: the switches and settings of a robot's turn (:class:`robochar.character.Character`).

The ablation switches (memory, emotion, personality), the bounds of the prompts and replies, the layout of the two
LLM calls, grounding, the lead and each stage's own config.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from robochar.actions import MotionConfig, RankConfig
from robochar.actions.grounding import GroundingConfig
from robochar.appraisal import AppraisalConfig
from robochar.emotion import EmotionConfig
from robochar.expression import TextGuardConfig
from robochar.expression.select import SelectConfig
from robochar.expression.style import StyleConfig
from robochar.lead import check_calls, check_lead
from robochar.perception import PerceptionConfig
from robochar.prompts.action import check_action_prompt

__all__ = ["CharacterConfig"]


@dataclass(frozen=True)
class CharacterConfig:
    """Switches and settings of the pipeline.

    Attributes:
        memory: Retrieve and store memories (False: the store is never touched).
        emotion: Perceive cues and feel (False: no perception features, no cues in prompts, no emotion, no mood).
        personality: Use the given profile (False: the neutral profile).
        retrieve_k: Memories retrieved per turn.
        max_memory_chars: Characters of memory text per memory in prompts.
        max_thought_chars, max_speech_chars: Bounds of the action reply's strings.
        max_llm_calls: The per-turn budget in the normal path (repairs are counted and noted if they exceed it).
        action_prompt: Layout of the turn's two calls (:data:`robochar.prompts.action.ACTION_PROMPTS`): ``"shared"``
            (one system prompt and one context for both calls, each call's own request last: a prefix-caching
            backend evaluates the system prompt once and the context once per turn; :mod:`robochar.prompts.turn`),
            ``"separate"`` (each call its own system prompt, the event and memories repeated; the layout before
            ``"shared"``) or ``"continuation"`` (the separate appraisal, then its conversation continued).
        grounding: Ground the offered actions in the person's request and this turn's memories
            (:mod:`robochar.actions.grounding`): a request ("Could you make me a cocoa?") or a memory's proposal
            (hand_over(object=student_id)) is offered first with its arguments, a disliked object is vetoed, and the
            trace records it (``StepTrace.grounding``). False: the ranker's intents alone, as before grounding.
        grounding_config: Markers, thresholds and weights of grounding.
        known_preferences: Grounding also reads what memory knows of the speaker's likes and dislikes whether or not
            the turn retrieved it (``MemoryStore.known_about``): a dislike vetoes on every turn, a liked drink is
            the one a vague request gets. False: only the retrieved memories (before this switch).
        lead: Who leads the turn (:data:`LEADS`): ``llm`` (every action the scene allows is offered, grounding's
            proposals and vetoes are advice in the prompt, the LLM's action and speech stand unless they break a
            hard rule or the guard finds a hard fault), ``structure`` (grounding's offers, the speech generator
            writes the speech and the LLM is not asked for any) or ``auto`` (the environment variable
            ``ROBOCHAR_LEAD`` if set, else ``llm`` for server backends, ``openai`` and ``ollama``, and
            ``structure`` for the embedded, scripted and replay backends). The trace records which ran.
        calls: Which LLM calls a turn makes (:data:`robochar.lead.CALLS`): ``all`` (every call, as before this
            switch) or ``needed``, which with lead ``structure`` skips the calls whose answer the structure already
            fixes: the appraisal (perception's reading, :func:`robochar.appraisal.structure_appraisal`, provenance
            of the meaning ``fallback``) and, when exactly one action is offered, the action call (that action with
            grounding's arguments, provenance ``first_offer``; the composed thought). The trace's notes name each
            skipped call and why. With lead ``llm`` a capable model is asked everything whatever this says.
        style: Weights of the speech style as a function of the trait levels (:mod:`robochar.expression.style`).
        speech: Overgeneration and selection bounds of the speech generator (:mod:`robochar.expression.select`).
        text_guard: The guard of LLM-written text (:class:`robochar.expression.TextGuardConfig`; its ``lead`` is set
            from the lead that ran: on ``llm`` only hard faults reject the model's speech and thought).
    """

    memory: bool = True
    emotion: bool = True
    personality: bool = True
    retrieve_k: int = 5
    max_memory_chars: int = 220
    max_thought_chars: int = 240
    max_speech_chars: int = 240
    max_llm_calls: int = 2
    action_prompt: str = "shared"
    perception: PerceptionConfig = field(default_factory=PerceptionConfig)
    appraisal: AppraisalConfig = field(default_factory=AppraisalConfig)
    affect: EmotionConfig = field(default_factory=EmotionConfig)
    motion: MotionConfig = field(default_factory=MotionConfig)
    ranking: RankConfig = field(default_factory=RankConfig)
    grounding: bool = True
    grounding_config: GroundingConfig = field(default_factory=GroundingConfig)
    known_preferences: bool = True
    lead: str = "auto"
    calls: str = "all"
    style: StyleConfig = field(default_factory=StyleConfig)
    speech: SelectConfig = field(default_factory=SelectConfig)
    text_guard: TextGuardConfig = field(default_factory=TextGuardConfig)

    def __post_init__(self) -> None:
        check_action_prompt(self.action_prompt)
        check_lead(self.lead)
        check_calls(self.calls)

    def switches(self) -> dict:
        return {"memory": self.memory, "emotion": self.emotion, "personality": self.personality}
