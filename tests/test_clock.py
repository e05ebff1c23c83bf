"""SimTime: the simulated clock's arithmetic and how it prints."""

from __future__ import annotations

import pytest

from robochar.util.clock import SimTime


@pytest.mark.parametrize(("day", "hour", "text"), [
    (1, 0.0, "Day 1 00:00"),
    (2, 18.5, "Day 2 18:30"),
    (2, 9.25, "Day 2 09:15"),
    (3, 9.9999, "Day 3 10:00"),       # printed as 09:60 before: the rounded minutes carry into the hour
    (3, 9.991, "Day 3 09:59"),
    (3, 23.9999, "Day 4 00:00"),      # ... and the hour into the day
    (3, 23.99, "Day 3 23:59"),
])
def test_str_rounds_to_the_nearest_minute_and_carries(day, hour, text):
    assert str(SimTime(day, hour)) == text


def test_no_time_prints_sixty_minutes_or_hour_24():
    for minute_tenths in range(24 * 600):
        text = str(SimTime(1, minute_tenths / 600 + 0.00001))
        hh, mm = text.split()[-1].split(":")
        assert 0 <= int(hh) < 24 and 0 <= int(mm) < 60, text


def test_hours_round_trip_and_plus():
    t = SimTime(2, 18.5)
    assert t.hours == 42.5
    assert SimTime.from_hours(t.hours) == t
    assert t.plus(6) == SimTime(3, 0.5)
    assert SimTime.from_dict(t.to_dict()) == t


@pytest.mark.parametrize(("day", "hour"), [(0, 1.0), (1, 24.0), (1, -0.5)])
def test_out_of_range_is_refused_naming_the_field(day, hour):
    with pytest.raises(ValueError, match=r"SimTime\.(day|hour)"):
        SimTime(day, hour)
