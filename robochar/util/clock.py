"""Simulated clock shared by memory, mood and scenarios.

Time is measured in simulated hours since the start of Day 1 (00:00). Nothing in robochar reads the wall clock to
decide behaviour: the clock is always injected by the caller (a scenario, a test, a notebook).
"""

from __future__ import annotations

from dataclasses import dataclass

HOURS_PER_DAY = 24.0


@dataclass(frozen=True, order=True)
class SimTime:
    """A point on the simulated clock.

    Args:
        day: Day number, starting at 1.
        hour: Hour of that day in [0, 24), fractional hours allowed (18.5 is 18:30).
    """

    day: int
    hour: float = 0.0

    def __post_init__(self) -> None:
        if not isinstance(self.day, int) or self.day < 1:
            raise ValueError(f"SimTime.day must be an integer >= 1, got {self.day!r}")
        if not 0.0 <= float(self.hour) < HOURS_PER_DAY:
            raise ValueError(f"SimTime.hour must be in [0, 24), got {self.hour!r}")

    @property
    def hours(self) -> float:
        """Absolute simulated hours since Day 1, 00:00."""
        return (self.day - 1) * HOURS_PER_DAY + float(self.hour)

    @classmethod
    def from_hours(cls, hours: float) -> "SimTime":
        """Inverse of :attr:`hours`."""
        if hours < 0:
            raise ValueError(f"hours must be >= 0, got {hours!r}")
        day = int(hours // HOURS_PER_DAY) + 1
        return cls(day=day, hour=hours - (day - 1) * HOURS_PER_DAY)

    def plus(self, hours: float) -> "SimTime":
        """The time `hours` simulated hours later."""
        return SimTime.from_hours(self.hours + hours)

    def __str__(self) -> str:
        """``Day 2 18:30``, to the nearest minute; a time that rounds up to the next hour or day is shown there
        (hour 9.9999 is ``09:60`` no longer but ``10:00``, hour 23.9999 of Day 2 is ``Day 3 00:00``)."""
        day, h = self.day, int(self.hour)
        m = int(round((self.hour - h) * 60))
        if m == 60:
            h, m = h + 1, 0
        if h == HOURS_PER_DAY:
            day, h = day + 1, 0
        return f"Day {day} {h:02d}:{m:02d}"

    def to_dict(self) -> dict:
        return {"day": self.day, "hour": float(self.hour)}

    @classmethod
    def from_dict(cls, d: dict) -> "SimTime":
        return cls(day=int(d["day"]), hour=float(d.get("hour", 0.0)))
