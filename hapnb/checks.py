"""Argument checks shared by every public entry point.

Each check names the argument, shows the value it got and says what it expected. A value
of the wrong kind (a string where a number belongs, a seed where a generator belongs) is a
``TypeError``; a value of the right kind outside its domain (a budget of 0, a threshold of
1.5, shapes that disagree) is a ``ValueError``. Any integer counts as an integer, numpy's
included (``np.int64(1000)``); ``True`` and ``False`` do not. A number of the right value
but the wrong kind (``2.0`` for a count) is refused as a ``ValueError``: it is usually a
computed value that was meant to be rounded. The checks import nothing of the package, so
every layer (I/O, simulator, core, studies) uses them.
"""

from __future__ import annotations

import numbers
import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

__all__ = [
    "check_callable",
    "check_choice",
    "check_count",
    "check_distribution",
    "check_index",
    "check_int",
    "check_likelihood",
    "check_matching",
    "check_number",
    "check_output_path",
    "check_rng",
    "check_table",
    "show",
]

#: Tolerance on a probability row's sum (rows built from counts sum to 1 within ~1e-15).
SUM_TOLERANCE = 1e-6


def show(value: object) -> str:
    """A value as the user wrote it: numpy scalars as plain numbers, strings quoted."""
    if isinstance(value, np.ndarray):
        return f"an array of shape {value.shape}"
    return repr(value.item() if isinstance(value, np.generic) else value)


def _bounds(low: float | None, high: float | None, low_open: bool, high_open: bool) -> str:
    parts = []
    if low is not None:
        parts.append(f"{'>' if low_open else '>='} {low:g}")
    if high is not None:
        parts.append(f"{'<' if high_open else '<='} {high:g}")
    return " and ".join(parts)


def check_int(name: str, value: object, *, low: int | None = None, high: int | None = None) -> int:
    """``value`` as an ``int``, if it is an integer (numpy's too) within ``[low, high]``.

    Raises
    ------
    TypeError
        If ``value`` is not a number (or is a bool).
    ValueError
        If it is a number but not an integer, or lies outside ``[low, high]``.
    """
    domain = _bounds(low, high, low_open=False, high_open=False)
    expected = f"an integer {domain}".rstrip()
    if isinstance(value, bool | np.bool_) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be {expected}; got {show(value)} ({type(value).__name__})")
    if not isinstance(value, numbers.Integral):
        raise ValueError(f"{name} must be {expected}; got {show(value)}")
    out = int(value)
    if (low is not None and out < low) or (high is not None and out > high):
        raise ValueError(f"{name} must be {expected}; got {out}")
    return out


def check_count(name: str, value: object) -> int:
    """An integer >= 1 (a number of trials, attempts, grasps, samples)."""
    return check_int(name, value, low=1)


#: Integer types an index usually comes as (exactly these, not bool): checked without the
#: abstract-number tests of :func:`check_index`.
_PLAIN_INTEGERS = (int, np.int64, np.int32)


def check_index(name: str, value: object, n: int, what: str = "") -> int:
    """An integer index in ``0 .. n - 1`` (of ``what``, e.g. "the table's rows")."""
    if type(value) in _PLAIN_INTEGERS and 0 <= value < n:  # the loops' case, checked first
        return int(value)
    of = f" ({what})" if what else ""
    if isinstance(value, bool | np.bool_) or not isinstance(value, numbers.Real):
        raise TypeError(
            f"{name} must be an index in 0..{n - 1}{of}; got {show(value)} ({type(value).__name__})"
        )
    if not isinstance(value, numbers.Integral) or not 0 <= value < n:
        raise ValueError(f"{name} must be an index in 0..{n - 1}{of}; got {show(value)}")
    return int(value)


def check_number(
    name: str,
    value: object,
    *,
    low: float | None = None,
    high: float | None = None,
    low_open: bool = False,
    high_open: bool = False,
) -> float:
    """``value`` as a finite ``float`` within its bounds (open or closed at each end).

    Raises
    ------
    TypeError
        If ``value`` is not a real number (a string, None, a bool).
    ValueError
        If it is NaN, infinite, or outside its bounds.
    """
    domain = _bounds(low, high, low_open, high_open)
    expected = f"a finite number {domain}".rstrip()
    if isinstance(value, bool | np.bool_) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be {expected}; got {show(value)} ({type(value).__name__})")
    out = float(value)
    bad = not np.isfinite(out)
    if low is not None:
        bad |= out <= low if low_open else out < low
    if high is not None:
        bad |= out >= high if high_open else out > high
    if bad:
        raise ValueError(f"{name} must be {expected}; got {show(value)}")
    return out


def check_choice(name: str, value: object, choices: tuple[Any, ...]) -> Any:
    """``value`` if it is one of ``choices``."""
    try:
        known = value in choices
    except TypeError:  # unhashable or incomparable
        known = False
    if not known:
        raise ValueError(f"{name} must be one of {list(choices)}; got {show(value)}")
    return value


def check_rng(rng: object, name: str = "rng") -> np.random.Generator:
    """A ``numpy.random.Generator`` (a seed or the legacy ``RandomState`` is refused)."""
    if not isinstance(rng, np.random.Generator):
        raise TypeError(
            f"{name} must be a numpy.random.Generator (np.random.default_rng(seed)); "
            f"got {show(rng)} ({type(rng).__name__})"
        )
    return rng


def check_callable(name: str, value: object, what: str) -> Any:
    """A callable (``what`` says its signature, e.g. "(truth, action) -> observation")."""
    if not callable(value):
        raise TypeError(f"{name} must be callable {what}; got {show(value)}")
    return value


def check_table(name: str, value: object, *, ndim: int, numeric: bool = True) -> np.ndarray:
    """A non-empty array of ``ndim`` dimensions (of finite numbers, if ``numeric``)."""
    try:
        arr = np.asarray(value, dtype=float) if numeric else np.asarray(value)
    except (TypeError, ValueError):
        raise TypeError(
            f"{name} must be a {ndim}-D array of numbers; got {type(value).__name__}"
        ) from None
    if arr.ndim != ndim or arr.size == 0:
        raise ValueError(f"{name} must be a non-empty {ndim}-D array; got shape {arr.shape}")
    if numeric and not np.isfinite(arr).all():
        where = tuple(int(i) for i in np.argwhere(~np.isfinite(arr))[0])
        raise ValueError(f"{name} has a non-finite value {show(arr[where])} at index {where}")
    return arr


def check_likelihood(value: object, name: str = "likelihood") -> np.ndarray:
    """P(observation | hypothesis, action) of shape (n_actions, n_hypotheses, n_observations).

    Every entry lies in [0, 1] and every (action, hypothesis) row sums to 1 (within
    :data:`SUM_TOLERANCE`).
    """
    lik = check_table(name, value, ndim=3)
    if (lik < 0).any():
        a, h, o = (int(i) for i in np.argwhere(lik < 0)[0])
        raise ValueError(
            f"{name} has a negative probability {lik[a, h, o]:g} at action {a}, "
            f"hypothesis {h}, observation {o}"
        )
    sums = lik.sum(axis=2)
    off = np.abs(sums - 1.0) > SUM_TOLERANCE
    if off.any():
        a, h = (int(i) for i in np.argwhere(off)[0])
        raise ValueError(
            f"{name}[{a}, {h}, :] (action {a}, hypothesis {h}) sums to {sums[a, h]:.6g}; "
            "every row P(. | hypothesis, action) must sum to 1"
        )
    return lik


def check_distribution(name: str, value: object, n: int, what: str = "") -> np.ndarray:
    """A probability vector of ``n`` entries (``what`` says what they are over).

    Every entry is finite and >= 0 and the entries sum to 1 (within :data:`SUM_TOLERANCE`).
    """
    p = check_table(name, value, ndim=1)
    check_matching(name, p.size, n, what or f"{n} probabilities")
    if (p < 0).any():
        i = int(np.argmax(p < 0))
        raise ValueError(f"{name} has a negative probability {p[i]:g} at index {i}")
    total = float(p.sum())
    if abs(total - 1.0) > SUM_TOLERANCE:
        raise ValueError(f"{name} sums to {total:.6g}; a probability vector must sum to 1")
    return p


def check_matching(name: str, size: int, expected: int, what: str) -> None:
    """``size`` (of ``name``) equals ``expected`` (``what`` says where that comes from)."""
    if size != expected:
        raise ValueError(f"{name} has {size} entries; expected {expected} ({what})")


def check_output_path(path: object, name: str = "out") -> Path:
    """A file path whose folder exists or can be made and is writable, before any work.

    A missing folder is fine when its nearest existing ancestor is a writable folder
    (the writers of :mod:`hapnb.results` make it). Whether it is writable is tried, with a
    temporary file made and removed at once in that folder: ``os.access`` says yes to the
    root user on a read-only file system, and a long run would fail only at its end.
    """
    if not isinstance(path, str | os.PathLike):
        raise TypeError(f"{name} must be a path (str or Path); got {show(path)}")
    out = Path(path)
    if out.is_dir():
        raise ValueError(f"{name} {str(out)!r} is a folder; expected a file path")
    folder = out.parent
    existing = folder
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        raise ValueError(f"{name} {str(out)!r} cannot be written: {str(existing)!r} is a file")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise ValueError(f"{name} {str(out)!r} cannot be written: {str(existing)!r} is read-only")
    try:
        with tempfile.TemporaryFile(dir=existing):
            pass
    except OSError as err:
        raise ValueError(
            f"{name} {str(out)!r} cannot be written: a file cannot be made in "
            f"{str(existing)!r} ({err.strerror})"
        ) from None
    return out
