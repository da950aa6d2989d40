"""No numpy RuntimeWarning reaches the student: a number the program makes that numpy cannot compute with
(an overflow to infinity, a NaN from inf - inf or 0 * inf in a matrix product) stops the import with one
line naming the program's line, instead of numpy's ``RuntimeWarning: invalid value encountered in matmul``
printed to the console."""

from __future__ import annotations

import contextlib
import warnings

from .errors import CImportError


@contextlib.contextmanager
def numeric_guard(shown: str):
    """numpy's floating-point warnings raised as errors inside, and turned into ``FILE:LINE: what``.  Yields a
    dict where the caller puts ``"line"``: a function giving the program's current line."""
    at: dict = {}
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        try:
            yield at
        except RuntimeWarning as e:
            line = at.get("line", lambda: 0)
            what = str(e).replace("encountered in", "in")
            raise CImportError(shown, line() or 0, f"the program's numbers are too large or not numbers for the "
                                              f"tutor's matrices (numpy: {what}); check the transforms and "
                                              "the light and camera vectors") from None
