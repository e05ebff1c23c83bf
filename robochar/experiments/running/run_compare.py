"""Comparing two run records (traces, metrics, reflections): :func:`canonical` (without wall-clock values, floats
rounded) for an exact comparison on one machine, and :func:`run_differences` (where they differ, floats within a
tolerance) for a run recorded on another machine.
"""

from __future__ import annotations

import math
from typing import Any

#: Keys whose values are wall-clock measurements; :func:`canonical` drops them to compare runs.
WALL_CLOCK_KEYS = frozenset({"turn_seconds", "latency_s", "seconds", "llm_seconds", "elapsed_s", "wall_seconds",
                             "finished_at", "started_at", "timing", "llm_seconds_per_turn", "seconds_per_turn"})


def canonical(data: Any) -> Any:
    """``data`` without wall-clock values (keys in :data:`WALL_CLOCK_KEYS` or ending in ``seconds``/``_s``), to
    compare two runs exactly.

    Floats are rounded to :data:`CANONICAL_DECIMALS` places: retrieval scores are sums whose order can follow the
    process's string-hash seed, so two identical runs may differ in the 17th digit (never in what is retrieved or
    said; a different prompt would be a replay miss)."""
    if isinstance(data, dict):
        return {k: canonical(v) for k, v in data.items()
                if k not in WALL_CLOCK_KEYS and not k.endswith(("seconds", "_s"))}
    if isinstance(data, list):
        return [canonical(v) for v in data]
    if isinstance(data, float):
        return round(data, CANONICAL_DECIMALS)
    return data


#: Decimal places at which two runs' floats must agree (see :func:`canonical`).
CANONICAL_DECIMALS = 9

#: Relative and absolute tolerance at which :func:`run_differences` takes two floats as equal: the embedder's int8
#: kernels are chosen by onnxruntime from the CPU's instruction set, so the same text embeds to vectors that differ
#: in the 7th digit between two CPUs (seen between an Intel machine with AVX-512 VNNI and an AMD one with AVX2 only:
#: retrieval scores and the judge's margins moved by 1e-7 to 4e-7, while every LLM reply, retrieved memory, action
#: and verdict was the same).
CROSS_MACHINE_TOLERANCE = (1e-5, 1e-6)

#: A float the pipeline stores rounded (e.g. a grounding score at 4 decimals) flips by one unit of its last place
#: when its unrounded value moves by 1e-7 across a rounding boundary on another CPU (seen: 3.5312 != 3.5311).
#: :func:`run_differences` takes such a pair as equal when the finer of the two has at least this many decimals.
ROUNDED_FLIP_MIN_DECIMALS = 4


def run_differences(ours: Any, theirs: Any, tolerance: tuple[float, float] = CROSS_MACHINE_TOLERANCE,
                    limit: int = 10, path: str = "") -> list[str]:
    """Where two run records (traces, metrics, reflections) differ, after :func:`canonical`.

    Everything must be equal except floats, which may differ by the relative / absolute ``tolerance``
    (``(0, 0)``: exactly), or, with a non-zero tolerance, by one unit of the last decimal place of a value
    stored rounded at :data:`ROUNDED_FLIP_MIN_DECIMALS` or more decimals. Use it to compare a run with one
    recorded on another machine; on one machine the same seed gives the same record exactly
    (``canonical(a) == canonical(b)``).

    Args:
        ours: A run record (JSON-like: dicts, lists, strings, numbers).
        theirs: The record to compare with.
        tolerance: (relative, absolute) tolerance for floats.
        limit: Stop after this many differences.
        path: Prefix of the reported paths.

    Returns:
        Up to ``limit`` lines ``"<path>: <ours> != <theirs>"``; empty when the records agree.
    """
    if (len(tolerance) != 2 or any(isinstance(t, bool) or not isinstance(t, (int, float)) or t < 0
                                   for t in tolerance)):
        raise ValueError(f"run_differences: 'tolerance' must be (relative, absolute), both >= 0, got {tolerance!r}")
    out: list[str] = []
    _differences(canonical(ours), canonical(theirs), tolerance, limit, path or "$", out)
    return out


def _differences(a: Any, b: Any, tolerance: tuple[float, float], limit: int, path: str, out: list[str]) -> None:
    if len(out) >= limit:
        return
    if isinstance(a, bool) or isinstance(b, bool) or not (isinstance(a, (int, float)) and isinstance(b, (int, float))):
        if type(a) is not type(b):
            out.append(f"{path}: {a!r:.80} != {b!r:.80}")
        elif isinstance(a, dict):
            for key in sorted(set(a) | set(b), key=str):
                if key not in a or key not in b:
                    out.append(f"{path}.{key}: only in {'theirs' if key in b else 'ours'}")
                else:
                    _differences(a[key], b[key], tolerance, limit, f"{path}.{key}", out)
        elif isinstance(a, (list, tuple)):
            if len(a) != len(b):
                out.append(f"{path}: {len(a)} items != {len(b)}")
            for i, (x, y) in enumerate(zip(a, b)):
                _differences(x, y, tolerance, limit, f"{path}[{i}]", out)
        elif a != b:
            out.append(f"{path}: {a!r:.80} != {b!r:.80}")
        return
    if isinstance(a, int) and isinstance(b, int):
        if a != b:
            out.append(f"{path}: {a} != {b}")
    elif not (math.isclose(a, b, rel_tol=tolerance[0], abs_tol=tolerance[1])
              or (any(tolerance) and _rounding_flip(a, b))):
        out.append(f"{path}: {a!r} != {b!r}")


def _decimals(x: float) -> int:
    text = repr(float(x))
    return len(text.split(".")[1]) if "." in text and "e" not in text else 0


def _rounding_flip(a: float, b: float) -> bool:
    """Two rounded floats one unit of the last place apart (``3.5312`` / ``3.5311``), at 4 decimals or finer."""
    places = max(_decimals(a), _decimals(b))
    return places >= ROUNDED_FLIP_MIN_DECIMALS and abs(a - b) <= 10.0 ** -places * (1 + 1e-9)
