"""Intervals the reports print: Wilson for proportions, normal for means and their differences."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

__all__ = ["mean_difference_interval", "mean_interval", "wilson_interval"]


def wilson_interval(successes: np.ndarray, trials: np.ndarray, z: float = 1.96) -> tuple:
    """Wilson score interval for binomial proportions (vectorised).

    Returns
    -------
    low, high : ndarray
    """
    k = np.asarray(successes, dtype=float)
    n = np.asarray(trials, dtype=float)
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return centre - half, centre + half


def mean_interval(values: npt.ArrayLike, z: float = 1.96) -> tuple[float, float, float]:
    """The mean and its normal 95 % interval, mean -/+ z s / sqrt(n).

    Returns
    -------
    mean, low, high : float
        NaN for an empty sample; the interval is NaN for fewer than 2 values.
    """
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        return float("nan"), float("nan"), float("nan")
    mean = float(v.mean())
    half = z * v.std(ddof=1) / np.sqrt(v.size) if v.size > 1 else float("nan")
    return mean, mean - half, mean + half


def mean_difference_interval(
    first: npt.ArrayLike, second: npt.ArrayLike, z: float = 1.96
) -> tuple[float, float, float]:
    """The difference of two sample means and its normal 95 % interval (Welch's standard error).

    ``mean(first) - mean(second)`` -/+ ``z * sqrt(s1^2 / n1 + s2^2 / n2)``, the samples
    independent, each value one unit (an object's mean, say).

    Returns
    -------
    difference, low, high : float
        NaN for an empty sample; the interval is NaN unless both samples hold 2 or more values.
    """
    a = np.asarray(first, dtype=float)
    b = np.asarray(second, dtype=float)
    if a.size == 0 or b.size == 0:
        return float("nan"), float("nan"), float("nan")
    difference = float(a.mean() - b.mean())
    if a.size < 2 or b.size < 2:
        return difference, float("nan"), float("nan")
    half = z * float(np.sqrt(a.var(ddof=1) / a.size + b.var(ddof=1) / b.size))
    return difference, difference - half, difference + half
