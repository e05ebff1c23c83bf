"""Former home of the sentence planner (replaced by the speech generator, :mod:`robochar.expression.voice`).

Importing this module warns; its text helpers now live in :mod:`robochar.expression.words`. It will be removed in
the next release.
"""

from __future__ import annotations

import warnings

from robochar.expression.words import clean_clause, first_clause, words_of

__all__ = ["clean_clause", "first_clause", "words_of"]

warnings.warn("robochar.expression.plan is deprecated: the sentence planner was replaced by the speech generator "
              "(robochar.expression.voice); its text helpers are in robochar.expression.words",
              DeprecationWarning, stacklevel=2)
