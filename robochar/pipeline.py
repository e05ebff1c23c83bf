"""The pipeline's stages as data: what each stage is, where its code lives, and what flows in and out of it.

:data:`PIPELINE_STAGES` declares, in the order a turn runs them, the stages of ``Character.step`` (perceive, retrieve,
appraise, feel, ground, rank, choose, move), of the run loop around it (the arm, Ella's reaction, the memory's
episode) and the day's reflection. A flow is named by where it is recorded: a :class:`robochar.trace.StepTrace`
field, a key of a run's ``trace.jsonl`` row (``arm``, ``human``), or a kind of stored memory (``episodic``,
``semantic``); :data:`EXTERNAL_INPUTS` are what comes from outside. The paper's Fig. 1 (``figures/fig1_overview``,
:func:`robochar.experiments.results.fig_overview.overview_figure`) is drawn from this list, and ``tests/test_pipeline.py``
checks it against the code: every module and entry point exists, every output is recorded where it says, and every
field of the step trace is a declared output (or bookkeeping), so a change to the pipeline changes the figure.
"""

from __future__ import annotations

from dataclasses import dataclass

#: The paper's colours (Fig. 1 caption): human influences red, mentality processing purple, robot influences blue.
GROUPS = {
    "human": "Human influences",
    "mentality": "Mentality processing",
    "robot": "Robot influences",
}
#: Inputs from outside the pipeline -> what they are.
EXTERNAL_INPUTS = {
    "ella": "the person: her words, facial and gesture cues, the scene",
    "profile": "a personality: a Table I file, or made by the LLM from Big Five levels, a description or at random",
}
#: StepTrace fields that record how a turn went rather than a stage's result (no stage declares them).
BOOKKEEPING_FIELDS = ("step", "switches", "seed", "provenance", "structure_only", "llm_calls", "timing", "notes",
                      "lead")


@dataclass(frozen=True)
class Stage:
    """One stage of the pipeline.

    Attributes:
        key: Short unique name.
        title: What the figure calls it.
        group: A key of :data:`GROUPS`.
        module: The module holding its code (importable).
        entry: The function or ``Class.method`` in ``module`` that does it.
        inputs: Flows it reads (outputs of other stages, or :data:`EXTERNAL_INPUTS`).
        outputs: Flows it writes (a StepTrace field, a run trace row key, or a memory kind).
        llm: Whether it calls the LLM.
        when: ``"turn"`` (every turn) or ``"day"`` (once per simulated day).
    """

    key: str
    title: str
    group: str
    module: str
    entry: str
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    llm: bool = False
    when: str = "turn"


PIPELINE_STAGES: tuple[Stage, ...] = (
    Stage("percept", "Screen the percept", "human", "robochar.percept", "screen_percept",
          ("ella",), ("percept", "flags")),
    Stage("personality", "Personality (Big Five)", "robot", "robochar.personality", "load_personality",
          ("profile",), ("robot",)),
    Stage("perception", "Perceive her emotion", "human", "robochar.perception", "Perception.perceive",
          ("percept",), ("perception",)),
    Stage("mood", "Mood decays to baseline", "mentality", "robochar.emotion", "decay_mood",
          ("robot", "mood_after"), ("mood_before",)),
    Stage("retrieval", "Retrieve memories", "mentality", "robochar.memory.recall", "retrieve",
          ("percept", "perception", "episodic", "semantic"), ("retrieved",)),
    Stage("appraisal", "Appraise the event", "mentality", "robochar.appraisal", "build_appraisal",
          ("percept", "perception", "retrieved", "robot", "mood_before"), ("appraisal",), llm=True),
    Stage("grounding", "Ground request and memories", "mentality", "robochar.actions.grounding", "ground",
          ("percept", "perception", "retrieved"), ("grounding",)),
    Stage("emotion", "Emotion and mood", "mentality", "robochar.emotion", "appraise_emotion",
          ("appraisal", "robot", "mood_before"), ("emotion", "mood_after")),
    Stage("ranking", "Rank the actions", "mentality", "robochar.actions", "rank_actions",
          ("appraisal", "emotion", "robot", "grounding"), ("action_candidates",)),
    Stage("choice", "Choose action, speech, thought", "mentality", "robochar.prompts.action", "action_messages",
          ("action_candidates", "appraisal", "emotion", "retrieved", "robot", "percept"),
          ("action", "speech", "thought"), llm=True),
    Stage("voice", "Compose the speech", "robot", "robochar.expression.select", "speak",
          ("perception", "appraisal", "retrieved", "grounding", "action", "robot"), ("speech_plan",)),
    Stage("motion", "Motion style", "robot", "robochar.actions", "motion_params",
          ("robot", "emotion", "mood_after"), ("motion",)),
    Stage("arm", "Kitchen arm acts", "robot", "robochar.sim.arm", "KitchenArm.execute",
          ("action", "motion"), ("arm",)),
    Stage("reaction", "Ella reacts", "human", "robochar.experiments.world.human", "SimulatedHuman.react",
          ("speech", "action", "arm"), ("human",)),
    Stage("episode", "Store the episode", "human", "robochar.memory.store", "MemoryStore.add_episode",
          ("percept", "appraisal", "emotion", "action", "speech", "human"), ("episode_id", "episodic")),
    Stage("reflection", "Daily reflection", "human", "robochar.memory.reflection", "reflect",
          ("episodic",), ("semantic",), llm=True, when="day"),
)


def stage(key: str) -> Stage:
    """The declared stage named ``key``.

    Raises:
        KeyError: No such stage (the message lists the keys).
    """
    for s in PIPELINE_STAGES:
        if s.key == key:
            return s
    raise KeyError(f"no pipeline stage {key!r}; stages: {', '.join(s.key for s in PIPELINE_STAGES)}")


def producers() -> dict[str, str]:
    """Flow -> the key of the stage that writes it (each flow has one writer)."""
    out: dict[str, str] = {}
    for s in PIPELINE_STAGES:
        for flow in s.outputs:
            if flow in out:
                raise ValueError(f"flow {flow!r} is written by both {out[flow]!r} and {s.key!r}")
            out[flow] = s.key
    return out


def edges() -> list[tuple[str, str, tuple[str, ...], bool]]:
    """``(from stage, to stage, flows, feedback)`` for every pair of stages a flow links, in declared order.

    ``feedback`` is true when the writer comes later in :data:`PIPELINE_STAGES` than the reader: the flow reaches
    the reader on a later turn (the mood carried on, the stored episode) or a later day (the reflection's facts).
    """
    index = {s.key: i for i, s in enumerate(PIPELINE_STAGES)}
    made = producers()
    pairs: dict[tuple[str, str], list[str]] = {}
    for s in PIPELINE_STAGES:
        for flow in s.inputs:
            if flow in made:
                pairs.setdefault((made[flow], s.key), []).append(flow)
    return [(a, b, tuple(flows), index[a] > index[b]) for (a, b), flows in pairs.items()]
