"""The local chat model against LangChain's standard chat-model unit tests, plus its reply-budget wiring."""

from __future__ import annotations

import pytest
from langchain_tests.unit_tests import ChatModelUnitTests

from robochar.llm.local import ChatLlamaCppLocal, embedded_model_path, loaded_models


class TestChatLlamaCppLocalStandard(ChatModelUnitTests):
    """LangChain's standard unit tests (construction, standard params, structured output, init time)."""

    @property
    def chat_model_class(self) -> type[ChatLlamaCppLocal]:
        return ChatLlamaCppLocal

    @property
    def chat_model_params(self) -> dict:
        return {"seed": 0}

    @property
    def supports_json_mode(self) -> bool:
        return True


def test_embedded_model_file_is_found():
    path = embedded_model_path()
    assert path.name == "SmolLM2-135M-Instruct.Q4_1.gguf" and path.stat().st_size > 50_000_000


def test_reply_budget_comes_from_the_schema_and_construction_does_not_load():
    before = loaded_models()
    chat = ChatLlamaCppLocal()
    small = {"type": "object", "properties": {"a": {"type": "string", "maxLength": 10}}, "required": ["a"]}
    large = {"type": "object", "properties": {"a": {"type": "string", "maxLength": 500}}, "required": ["a"]}
    budget_small = chat._completion_kwargs(None, {"response_format": {"type": "json_object", "schema": small}})
    budget_large = chat._completion_kwargs(None, {"response_format": {"type": "json_object", "schema": large}})
    assert 10 < budget_small["max_tokens"] < 60 < 500 < budget_large["max_tokens"]
    assert budget_small["seed"] == 0 and budget_small["response_format"]["schema"] == small
    # an explicit max_tokens wins; free text without a schema runs to the end of the context (-1)
    assert chat._completion_kwargs(None, {"max_tokens": 7})["max_tokens"] == 7
    assert chat._completion_kwargs(None, {})["max_tokens"] == -1
    assert loaded_models() == before


def test_unsupported_message_type_is_a_clear_error():
    from langchain_core.messages import FunctionMessage

    from robochar.llm.local import _to_llama_messages

    with pytest.raises(ValueError, match="function"):
        _to_llama_messages([FunctionMessage(content="x", name="f")])


@pytest.mark.embedded
def test_with_structured_output_on_the_embedded_model():
    from typing import Literal

    from pydantic import BaseModel

    class Answer(BaseModel):
        mood: Literal["happy", "sad", "angry"]

    chat = ChatLlamaCppLocal(temperature=0.0)
    result = chat.with_structured_output(Answer, include_raw=True).invoke("Ella failed her exam. How does she feel?")
    assert result["parsing_error"] is None and isinstance(result["parsed"], Answer)
    assert result["raw"].response_metadata["finish_reason"] == "stop"
    assert result["raw"].usage_metadata["output_tokens"] > 0


from langchain_tests.integration_tests import ChatModelIntegrationTests  # noqa: E402


class TestChatLlamaCppLocalIntegration(ChatModelIntegrationTests):
    """LangChain's standard integration tests, offline on the embedded SmolLM2-135M (real decoding, no server).

    Features the local model does not have are declared absent, so their tests skip with LangChain's own reason:
    tool calling (llama.cpp's tool-call chat formats are not wired into this chat model), image/audio/PDF/video
    inputs (a text-only model), Anthropic-style content blocks.
    """

    pytestmark = [pytest.mark.embedded, pytest.mark.slow]

    @property
    def chat_model_class(self) -> type[ChatLlamaCppLocal]:
        return ChatLlamaCppLocal

    @property
    def chat_model_params(self) -> dict:
        # greedy decoding; a 2048-token context bounds every free-text reply
        return {"seed": 0, "temperature": 0.0, "n_ctx": 2048}

    @property
    def has_tool_calling(self) -> bool:
        return False

    @property
    def has_tool_choice(self) -> bool:
        return False

    @property
    def has_structured_output(self) -> bool:
        return True

    @property
    def supports_json_mode(self) -> bool:
        return True

    @property
    def returns_usage_metadata(self) -> bool:
        return True

    @property
    def supports_image_inputs(self) -> bool:
        return False

    @property
    def supports_anthropic_inputs(self) -> bool:
        return False
