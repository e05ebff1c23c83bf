"""The same MemoryStore code against a chroma server (``HttpClient``): a real ``chroma run`` on a temp folder, ended by
its PID when the test is done."""

from __future__ import annotations

import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from robochar.util.clock import SimTime
from robochar.memory import MemoryStore


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.slow
def test_store_on_a_chroma_server(tmp_path):
    chroma = Path(sys.executable).with_name("chroma")
    if not chroma.exists() and shutil.which("chroma") is None:
        pytest.skip("the chroma CLI (chromadb package) is not on PATH")
    port = _free_port()
    server = subprocess.Popen([str(chroma if chroma.exists() else "chroma"), "run", "--path", str(tmp_path / "srv"),
                               "--host", "127.0.0.1", "--port", str(port)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        url = f"http://127.0.0.1:{port}"
        deadline = time.time() + 60
        store = None
        while store is None:
            try:
                store = MemoryStore(None, robot="caleb", url=url)
            except Exception:
                if time.time() > deadline or server.poll() is not None:
                    raise
                time.sleep(0.5)
        eid = store.add_episode(time=SimTime(1, 18.5), speaker="Ella", importance=7,
                                utterance="It's just too much to review for the fluids final.")
        store.add_fact("Ella likes jasmine tea.", now=SimTime(1, 20.0), subject="Ella", relation="likes",
                       obj="jasmine_tea", polarity=1)
        hits = store.retrieve("the fluids exam", SimTime(2, 8.0), k=2)
        assert hits[0].id == eid
        store.flush()
        assert store.get([eid])[0]["metadata"]["strength"] == pytest.approx(store.config.initial_strength(7) + 1)
        # a second client (another run pointing at the same server) sees the same records
        assert MemoryStore(None, robot="caleb", url=url).count() == 2
        with pytest.raises(ValueError, match="importance"):
            store.add_episode(time=SimTime(1, 19.0), speaker="Ella", utterance="x", importance=42)
        assert store.count() == 2
    finally:
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait(timeout=20)
