"""Nothing lost: records survive a process restart, and a writer killed mid-batch keeps every acknowledged write."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

from robochar.util.clock import SimTime
from robochar.memory import MemoryStore

WRITER = textwrap.dedent(
    """
    import sys
    from robochar.util.clock import SimTime
    from robochar.memory import MemoryStore
    store = MemoryStore(sys.argv[1], robot="caleb")
    print("ready", flush=True)
    for n in range(int(sys.argv[2])):
        eid = store.add_episode(time=SimTime.from_hours(10.0 + n), speaker="Ella", utterance=f"turn number {n}",
                                importance=1 + n % 10)
        print(eid, flush=True)   # acknowledged: add_episode returned after the write was read back
    """
)

READER = textwrap.dedent(
    """
    import json, sys
    from robochar.util.clock import SimTime
    from robochar.memory import MemoryStore
    store = MemoryStore(sys.argv[1], robot="caleb")
    ids = [r["id"] for r in store.records("episodic")] + [r["id"] for r in store.records("semantic")]
    hits = store.retrieve("turn number 3", SimTime(3, 0.0), k=1, refresh=False)
    print(json.dumps({"count": store.count(), "ids": sorted(ids), "top": hits[0].id if hits else None}))
    """
)


def _read_in_new_process(path) -> dict:
    out = subprocess.run([sys.executable, "-c", READER, str(path)], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_records_survive_reopen_in_a_new_process(tmp_path):
    path = tmp_path / "mem"
    store = MemoryStore(path, robot="caleb")
    ids = [store.add_episode(time=SimTime.from_hours(5.0 + n), speaker="Ella", utterance=f"turn number {n}",
                             importance=5) for n in range(12)]
    fact = store.add_fact("Ella likes jasmine tea.", now=SimTime(1, 20.0), subject="Ella", relation="likes",
                          obj="jasmine_tea", polarity=1)
    del store
    seen = _read_in_new_process(path)
    assert seen["count"] == 13
    assert seen["ids"] == sorted(ids + [fact])
    assert seen["top"] == ids[3]
    # and a new MemoryStore in this process sees the same
    again = MemoryStore(path, robot="caleb")
    assert again.count() == 13 and again.count("semantic") == 1


def test_killed_writer_keeps_acknowledged_writes(tmp_path):
    path = tmp_path / "mem"
    proc = subprocess.Popen([sys.executable, "-c", WRITER, str(path), "500"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    acked = []
    try:
        assert proc.stdout.readline().strip() == "ready"
        while len(acked) < 10:
            line = proc.stdout.readline().strip()
            assert line, proc.stderr.read()
            acked.append(line)
    finally:
        proc.kill()  # SIGKILL mid-batch: no cleanup, no flush
        proc.wait(timeout=30)
    assert proc.returncode != 0  # it was killed, it did not finish its 500 writes
    seen = _read_in_new_process(path)
    assert set(acked) <= set(seen["ids"])
    assert len(acked) <= seen["count"] <= len(acked) + 1  # at most the one write in flight on top
