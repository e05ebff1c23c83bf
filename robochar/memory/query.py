"""What a query says about who and when: speaker names known to the store, and dates against ``now``.

"What did Sam say about the demo last week?" asked on Day 12 names Sam (a speaker the store knows) and a window of
simulated time (3 to 14 days before ``now``). :func:`parse_query` finds both; retrieval then gives memories by that
speaker, and memories inside the window, a bonus (``RetrievalWeights.speaker`` / ``.date``): they are preferences,
not filters, so a memory outside the window that clearly answers is still found.

Relative expressions need only ``now``: today, this morning/afternoon/evening, tonight, yesterday, last night,
N days/weeks/months ago, a few / a couple of days ago, this/last week, this/last month. Absolute dates ("on 8 May 2023",
"May 8", "in May 2023", "2023-05-08") and weekdays ("on Monday", "last Friday") need the calendar date of Day 1,
``MemoryConfig.day1_date``; without it they are ignored. The windows of the vague phrases (``last week`` = 3-14 days
ago, ``a few days ago`` = 2-5) are written from their everyday meaning, not fitted to any benchmark.
"""

from __future__ import annotations

import datetime as dt
import re
from collections.abc import Iterable
from dataclasses import dataclass, field

from robochar.util.clock import SimTime

DAY = 24.0
_MONTHS = {m: i for i, m in enumerate(["january", "february", "march", "april", "may", "june", "july", "august",
                                       "september", "october", "november", "december"], 1)}
_MONTHS.update({m[:3]: i for m, i in list(_MONTHS.items())})
_MONTHS["sept"] = 9
_WEEKDAYS = ["monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday"]
_NUMBER = {"a": 1, "an": 1, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
           "nine": 9, "ten": 10}
_MONTH_RE = "|".join(sorted(_MONTHS, key=len, reverse=True))
_AGO = re.compile(r"\b(\d+|a|an|one|two|three|four|five|six|seven|eight|nine|ten)\s+(day|week|month)s?\s+ago\b")
_DMY = re.compile(rf"\b(\d{{1,2}})(?:st|nd|rd|th)?\s+(?:of\s+)?({_MONTH_RE})\.?,?(?:\s+(\d{{4}}))?\b")
_MDY = re.compile(rf"\b({_MONTH_RE})\.?\s+(\d{{1,2}})(?:st|nd|rd|th)?(?:,?\s+(\d{{4}}))?\b")
_MY = re.compile(rf"\b(?:in|during|of)\s+({_MONTH_RE})\.?(?:,?\s+(\d{{4}}))?\b")
_ISO = re.compile(r"\b(\d{4})-(\d{2})-(\d{2})\b")
_WEEKDAY = re.compile(r"\b(?:on|last|this past)\s+(" + "|".join(_WEEKDAYS) + r")\b")


@dataclass
class QueryHints:
    """What :func:`parse_query` found.

    Attributes:
        names: Known names mentioned in the query (as the store spells them).
        window: (start, end) in simulated hours, or ``None``.
        date_phrase: The words the window came from.
    """

    names: list[str] = field(default_factory=list)
    window: tuple[float, float] | None = None
    date_phrase: str = ""


def mentioned_names(query: str, known: Iterable[str]) -> list[str]:
    """Known names that occur in the query as whole words (case-insensitive; "Sam's" counts), longest first (then
    alphabetical)."""
    low = query.lower()
    out = []
    for name in sorted({n for n in known if len(n.strip()) >= 2}, key=lambda n: (-len(n), n)):  # not in set order
        if re.search(rf"(?<![\w]){re.escape(name.lower())}(?![\w])", low):
            out.append(name)
    return out


def _days_window(now: SimTime, lo_days: float, hi_days: float) -> tuple[float, float]:
    """Window from ``hi_days`` to ``lo_days`` before now (hours, clipped at 0)."""
    return max(0.0, now.hours - hi_days * DAY), max(0.0, now.hours - lo_days * DAY)


def _day_window(now: SimTime, days_back: int) -> tuple[float, float]:
    start = (now.day - 1 - days_back) * DAY
    return max(0.0, start), max(0.0, start + DAY)


def _calendar(day1: dt.date, d: dt.date, span_days: int = 1) -> tuple[float, float] | None:
    offset = (d - day1).days
    if offset + span_days <= 0:
        return None
    return max(0.0, offset * DAY), (offset + span_days) * DAY


def relative_window(q: str, now: SimTime) -> tuple[tuple[float, float], str] | None:
    """A window from a relative time expression in the lower-cased query, or ``None``."""
    m = _AGO.search(q)
    if m:
        n = int(m.group(1)) if m.group(1).isdigit() else _NUMBER[m.group(1)]
        unit = {"day": 1, "week": 7, "month": 30}[m.group(2)]
        slack = {"day": 0.5, "week": 3, "month": 10}[m.group(2)]
        if unit == 1:
            return _day_window(now, n), m.group(0)
        return _days_window(now, n * unit - slack, n * unit + slack), m.group(0)
    for phrase, window in (
        ("a few days ago", (2, 5)), ("a couple of days ago", (1, 3)), ("the other day", (1, 6)),
        ("last week", (3, 14)), ("this week", (0, 7)), ("last month", (20, 62)), ("this month", (0, 31)),
        ("recently", (0, 14)),
    ):
        if phrase in q:
            return _days_window(now, *window), phrase
    for phrase, back in (("yesterday", 1), ("last night", 1), ("this morning", 0), ("this afternoon", 0),
                         ("this evening", 0), ("tonight", 0), ("today", 0)):
        if re.search(rf"\b{phrase}\b", q):
            return _day_window(now, back), phrase
    return None


def absolute_window(q: str, now: SimTime, day1: dt.date) -> tuple[tuple[float, float], str] | None:
    """A window from a date or weekday in the lower-cased query (needs the calendar date of Day 1)."""
    today = day1 + dt.timedelta(days=now.day - 1)

    def year_of(y: str | None, month: int, day: int = 1) -> int:
        if y:
            return int(y)
        return today.year if (month, day) <= (today.month, today.day) else today.year - 1

    try:
        m = _ISO.search(q)
        if m:
            w = _calendar(day1, dt.date(int(m.group(1)), int(m.group(2)), int(m.group(3))))
            return (w, m.group(0)) if w else None
        m = _DMY.search(q)
        if m:
            month, day = _MONTHS[m.group(2)], int(m.group(1))
            w = _calendar(day1, dt.date(year_of(m.group(3), month, day), month, day))
            return (w, m.group(0)) if w else None
        m = _MDY.search(q)
        if m:
            month, day = _MONTHS[m.group(1)], int(m.group(2))
            w = _calendar(day1, dt.date(year_of(m.group(3), month, day), month, day))
            return (w, m.group(0)) if w else None
        m = _MY.search(q)
        if m:
            month = _MONTHS[m.group(1)]
            start = dt.date(year_of(m.group(2), month), month, 1)
            nxt = dt.date(start.year + (month == 12), month % 12 + 1, 1)
            w = _calendar(day1, start, (nxt - start).days)
            return (w, m.group(0)) if w else None
    except ValueError:  # "31 February": no such date
        return None
    m = _WEEKDAY.search(q)
    if m:
        back = (today.weekday() - _WEEKDAYS.index(m.group(1))) % 7 or 7
        return _day_window(now, back), m.group(0)
    return None


def parse_query(query: str, now: SimTime, known_names: Iterable[str] = (), day1_date: str = "") -> QueryHints:
    """Names and the time window a query refers to.

    Args:
        query: The query text.
        now: Current simulated time (relative dates count back from it).
        known_names: Speakers and people the store knows.
        day1_date: ISO date of Day 1 (``MemoryConfig.day1_date``), or "" (then absolute dates are ignored).

    Returns:
        :class:`QueryHints`.
    """
    q = query.lower()
    hints = QueryHints(names=mentioned_names(query, known_names))
    found = relative_window(q, now)
    if found is None and day1_date:
        found = absolute_window(q, now, dt.date.fromisoformat(day1_date))
    if found is not None:
        hints.window, hints.date_phrase = found
    return hints
