"""How an action is performed: the motion parameters that personality and mood pass to the arm, and the
coefficients that turn traits, mood and emotion into them (:func:`motion_params`)."""

from __future__ import annotations

from dataclasses import asdict, dataclass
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


@dataclass(frozen=True)
class MotionConfig:
    """Coefficients from centred traits (T_c in [-1, 1]) and mood (PAD in [-1, 1]) to motion parameters.

    speed = 1 + speed_extraversion*E_c + speed_arousal*A + speed_conscientiousness*C_c
    amplitude = 1 + amp_extraversion*E_c + amp_arousal*A + amp_pleasure*P + amp_intensity*intensity (positive emotion)
    hesitation = hes_neuroticism*max(0, N_c) + hes_low_dominance*max(0, -D) + hes_negative*intensity (negative emotion)
    Each is clipped to MotionParams' range.
    """

    speed_extraversion: float = 0.3
    speed_arousal: float = 0.25
    speed_conscientiousness: float = 0.1
    amp_extraversion: float = 0.35
    amp_arousal: float = 0.25
    amp_pleasure: float = 0.15
    amp_intensity: float = 0.3
    hes_neuroticism: float = 0.6
    hes_low_dominance: float = 0.5
    hes_negative: float = 0.3


def motion_params(traits: dict[str, float], mood=None, emotion=None,
                  config: MotionConfig = MotionConfig()) -> MotionParams:
    """How to move: speed, amplitude, hesitation from traits in [0, 1], a PAD mood (None: neutral) and an
    :class:`robochar.emotion.EmotionState` (None: no affect)."""
    from robochar.emotion import NEGATIVE, centred

    c = {k: centred(v) for k, v in traits.items()}
    p, a, d = (mood.pleasure, mood.arousal, mood.dominance) if mood is not None else (0.0, 0.0, 0.0)
    intensity = emotion.intensity if emotion is not None else 0.0
    negative = emotion is not None and emotion.name in NEGATIVE
    speed = 1 + config.speed_extraversion * c["extraversion"] + config.speed_arousal * a \
        + config.speed_conscientiousness * c["conscientiousness"]
    amplitude = 1 + config.amp_extraversion * c["extraversion"] + config.amp_arousal * a + config.amp_pleasure * p \
        + (0.0 if negative else config.amp_intensity * intensity)
    hesitation = config.hes_neuroticism * max(0.0, c["neuroticism"]) + config.hes_low_dominance * max(0.0, -d) \
        + (config.hes_negative * intensity if negative else 0.0)
    clip = lambda x, lo, hi: round(min(hi, max(lo, x)), 4)  # noqa: E731
    return MotionParams(speed=clip(speed, 0.25, 2.0), amplitude=clip(amplitude, 0.25, 2.0),
                        hesitation=clip(hesitation, 0.0, 2.0))
