"""Shared test set-up: offline, headless, and no telemetry, set before any test module imports mujoco or chromadb."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("ANONYMIZED_TELEMETRY", "False")
# llama.cpp's OpenMP threads spin by default, which starves the other core; must be set before llama_cpp is imported.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
# Under pytest-xdist the workers share the cores: each worker's llama.cpp gets its share of them (replies do not
# depend on the thread count; two one-thread processes decode more than one two-thread process here).
_WORKERS = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1") or 1)
if _WORKERS > 1:
    os.environ.setdefault("ROBOCHAR_LLM_THREADS", str(max(1, (os.cpu_count() or 1) // _WORKERS)))

import pytest

#: pytest-timeout limit (seconds) for tests marked embedded, notebook or slow; the rest get pyproject's --timeout.
SLOW_TEST_TIMEOUT_S = 1800
_SLOW_MARKERS = ("embedded", "notebook", "slow")


#: LangChain standard integration tests that fail on the local model (measured; open, see docs/llm.md): JSON mode
#: without a schema, which the 135M model fills with nested junk. (The async variants pass since pytest runs with
#: asyncio_mode = "auto", as LangChain's own suites do; pydantic-v1 schemas are parsed into their model.)
LOCAL_INTEGRATION_XFAIL = {"test_json_mode"}


def pytest_collection_modifyitems(config, items):
    """Give the embedded-model, notebook and slow tests the generous limit (unless a test sets its own), and put the
    files that hold such tests first, so that pytest-xdist workers start the long files early and finish together
    (a stable sort: tests keep their order within a file)."""
    heavy_files = {item.path for item in items if any(item.get_closest_marker(m) for m in _SLOW_MARKERS)}
    items.sort(key=lambda item: item.path not in heavy_files)
    for item in items:
        if "TestChatLlamaCppLocalIntegration" in item.nodeid and item.originalname in LOCAL_INTEGRATION_XFAIL:
            item.add_marker(pytest.mark.xfail(reason="fails on the local model; listed in tests/conftest.py",
                                              strict=False))
        if item.get_closest_marker("timeout") is None and any(item.get_closest_marker(m) for m in _SLOW_MARKERS):
            item.add_marker(pytest.mark.timeout(SLOW_TEST_TIMEOUT_S))


@pytest.fixture
def llm_leads(monkeypatch):
    """The LLM leads the turn (``ROBOCHAR_LEAD=llm``): for tests of the LLM-written path with a scripted model, whose
    ``auto`` lead is otherwise ``structure`` (robochar.character.resolve_lead)."""
    monkeypatch.setenv("ROBOCHAR_LEAD", "llm")


@pytest.fixture(scope="module")
def perception():
    """The project's perception with its default settings, made once per test module."""
    from robochar.perception import Perception

    return Perception()


@pytest.fixture(scope="module")
def bella():
    """Bella's Table I profile."""
    from robochar.personality import load_personality

    return load_personality("Bella")
