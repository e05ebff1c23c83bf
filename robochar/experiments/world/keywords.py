"""Text helpers of the scenario files: typographic quotes made ASCII, and keywords found in a text.

Every text field of a scenario file is normalised by :func:`normalise_text`; a keyword (``celebrat*``) matches by
:func:`keyword_pattern`, case-insensitive and word-bounded.
"""

from __future__ import annotations

import re

# Typographic quotes become ASCII in every text field: one convention for the paper's words and for users' own files.
_QUOTE_TABLE = str.maketrans({"\u2018": "'", "\u2019": "'", "\u201c": '"', "\u201d": '"'})


def normalise_text(text: str) -> str:
    """Typographic single/double quotes to ASCII, surrounding whitespace and line folding collapsed."""
    return " ".join(text.translate(_QUOTE_TABLE).split())


def keyword_pattern(keyword: str) -> re.Pattern[str]:
    """Case-insensitive, word-bounded pattern of a keyword; ``*`` matches any word ending (``celebrat*``)."""
    parts = [re.escape(p) for p in normalise_text(keyword).lower().split("*")]
    body = r"\w*".join(parts)
    tail = "" if keyword.endswith("*") else r"\b"
    return re.compile(r"(?<!\w)" + body + tail, re.IGNORECASE)


def find_keywords(text: str, keywords: list[str]) -> list[str]:
    """The keywords that occur in ``text`` (see :func:`keyword_pattern`)."""
    text = normalise_text(text or "")
    return [k for k in keywords if keyword_pattern(k).search(text)]
