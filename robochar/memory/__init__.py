"""The robot's memory: episodic records of each turn, semantic memories from daily reflection, scored retrieval.

Example:
    >>> from robochar.util.clock import SimTime
    >>> from robochar.memory import MemoryStore, MemoryConfig
    >>> store = MemoryStore("runs/x/memory", robot="caleb", config=MemoryConfig())        # doctest: +SKIP
    >>> eid = store.add_episode(time=SimTime(1, 18.5), speaker="Ella", utterance="...", importance=7)  # doctest: +SKIP
    >>> hits = store.retrieve("the fluids final", now=SimTime(2, 8.0), k=5)             # doctest: +SKIP

See docs/memory.md for the design, the scoring formula and the defaults, and :mod:`robochar.memory.store` for the
layers (records, collection, operations, the ``MemoryStore`` facade).
"""

from robochar.memory.config import MemoryConfig, RetrievalWeights
from robochar.memory.records import RELATIONS, MemoryWriteError, validate_metadata
from robochar.memory.retrieval import Retrieved
from robochar.memory.store import MemoryStore

__all__ = ["MemoryConfig", "MemoryStore", "MemoryWriteError", "RELATIONS", "RetrievalWeights", "Retrieved",
           "validate_metadata"]
