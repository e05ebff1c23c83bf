"""One LoCoMo conversation through the public API (``benchmarks/locomo.py``), on a real chromadb: the default store
must reach the recall floors set from the first honest run, and not fall below the fused baseline of the same run.

The data is the development copy of LoCoMo (``shared/data/locomo`` beside the checkout or one of its parent folders, or
``ROBOCHAR_LOCOMO``);
the test is skipped where it is absent."""

from __future__ import annotations

import importlib.util
import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
_FOUND = [p / "shared" / "data" / "locomo" for p in ROOT.parents if (p / "shared" / "data" / "locomo").is_dir()]
DATA = Path(os.environ.get("ROBOCHAR_LOCOMO") or (_FOUND[0] if _FOUND else ROOT.parent / "shared" / "data" / "locomo"))
CONVERSATION = "conv-30.json"  # the shortest of the five (369 turns, 81 questions of categories 1-4)
# floors from the first honest run of this test's conversation (see docs/memory.md), a few points below it
FLOORS = {"turn_r10": 0.60, "session_r10": 0.83}  # first run (2026-12-16): 0.64, 0.87 (n=81)


def _bench():
    spec = importlib.util.spec_from_file_location("locomo_bench", ROOT / "benchmarks" / "locomo.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.slow
def test_one_locomo_conversation_reaches_the_floors(tmp_path):
    if not (DATA / CONVERSATION).exists():
        pytest.skip(f"LoCoMo development data not found at {DATA}")
    bench = _bench()
    conv = bench.load_conversation(DATA / CONVERSATION)
    assert len(conv["turns"]) == 369 and conv["day1"] == "2023-01-20"
    result = bench.run_conversation(conv, tmp_path, configs=["store before issue 10"])
    summary = bench.report([result], seed=0)
    m = summary["methods"]
    default, fused = m["store default"], m["cosine + BM25 (RRF)"]
    assert default["turn_r10"] >= FLOORS["turn_r10"] and default["session_r10"] >= FLOORS["session_r10"], default
    assert default["turn_r10"] >= fused["turn_r10"] - 0.02
    assert m["store before issue 10"]["turn_r10"] < default["turn_r10"]  # MemoryBank hiding loses what faded
    assert summary["archived_after_ingest"] > 0
