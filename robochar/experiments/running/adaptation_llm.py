"""LLMs of the adaptation experiment: the run's backend, or the ``structure`` backend that uses no model.

With ``structure`` every structured reply is the first valid value of its schema, so the pipeline's structure
(ranking, grounding in memories, vetoes) decides what the robot does; the tests and smoke runs use it.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from robochar.experiments.running import runfolder as rf
from robochar.experiments.running.run import resolve_path


__all__ = ["StructureChatModel", "make_llm"]


class StructureChatModel:
    """No model: every structured reply is the first valid value of its schema (first enum value and union option,
    numbers at the middle of their range, empty optional text). The pipeline's structure decides; the robot's
    speech and thought are then composed from structure (the guard refuses filler text)."""

    @staticmethod
    def make() -> Any:
        from langchain_core.language_models.chat_models import BaseChatModel
        from langchain_core.messages import AIMessage
        from langchain_core.runnables import RunnableLambda

        from robochar.llm.schema_example import schema_example

        class _Structure(BaseChatModel):
            @property
            def _llm_type(self) -> str:
                return "structure"

            def _generate(self, messages, stop=None, run_manager=None, **kwargs):
                raise NotImplementedError("the structure backend answers structured requests only")

            def with_structured_output(self, schema, *, method="json_schema", include_raw=False, **kwargs):
                reply = json.dumps(schema_example(schema, schema))
                return RunnableLambda(lambda _m: {"raw": AIMessage(content=reply, usage_metadata={
                    "input_tokens": 0, "output_tokens": 0, "total_tokens": 0})})

        return _Structure()


def make_llm(cfg: Any, run_dir: Path, chat: Any = None) -> Any:  # cfg: adaptation.AdaptationConfig (a layer above)
    from robochar.llm import CallLog, StructuredLLM, make_chat_model

    if chat is None and cfg.backend == "structure":
        chat = StructureChatModel.make()
    if chat is None:
        if cfg.backend == "replay":
            log = resolve_path(cfg.replay_log) if cfg.replay_log else None
            if log is None or not log.is_file():
                raise FileNotFoundError(f"replay log {log} not found; pass --replay-log <run>/llm_calls.jsonl")
            chat = make_chat_model("replay", log_path=log)
        elif cfg.backend == "scripted":
            raise ValueError("backend 'scripted' needs a chat model (tests pass chat=)")
        else:
            chat = make_chat_model(cfg.backend, seed=cfg.seed, model=cfg.model, base_url=cfg.base_url,
                                   temperature=cfg.temperature, n_threads=cfg.n_threads)
    return StructuredLLM(chat, call_log=CallLog(run_dir / rf.CALLS_FILE), max_repairs=cfg.max_repairs)
