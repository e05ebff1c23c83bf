"""How an action is performed: the motion parameters that personality and mood pass to the arm."""

from __future__ import annotations

from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class MotionParams:
    """Style of one arm motion, all unitless.

    Args:
        speed: Multiplier on the skill's nominal speed, in [0.25, 2.0] (1.0 = nominal).
        amplitude: Multiplier on expressive motion size (wave/dance/twirl/tap), in [0.25, 2.0].
        hesitation: Pause before moving and between phases, in seconds of simulated time, in [0, 2].
    """

    speed: float = 1.0
    amplitude: float = 1.0
    hesitation: float = 0.0

    def __post_init__(self) -> None:
        for name, lo, hi in (("speed", 0.25, 2.0), ("amplitude", 0.25, 2.0), ("hesitation", 0.0, 2.0)):
            v = getattr(self, name)
            if not (lo <= float(v) <= hi):
                raise ValueError(f"MotionParams.{name} must be in [{lo}, {hi}], got {v!r}")

    def to_dict(self) -> dict:
        return asdict(self)
