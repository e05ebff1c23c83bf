"""How an action is performed: the motion parameters that personality and mood pass to the arm."""

from __future__ import annotations

from dataclasses import asdict
from typing import Annotated

from pydantic import Field

from robochar.util.configs import config_dataclass


@config_dataclass
class MotionParams:
    """Style of one arm motion, all unitless.

    Args:
        speed: Multiplier on the skill's nominal speed, in [0.25, 2.0] (1.0 = nominal).
        amplitude: Multiplier on expressive motion size (wave/dance/twirl/tap), in [0.25, 2.0].
        hesitation: Pause before moving and between phases, in seconds of simulated time, in [0, 2].
    """

    speed: Annotated[float, Field(ge=0.25, le=2.0)] = 1.0
    amplitude: Annotated[float, Field(ge=0.25, le=2.0)] = 1.0
    hesitation: Annotated[float, Field(ge=0.0, le=2.0)] = 0.0

    def to_dict(self) -> dict:
        return asdict(self)
