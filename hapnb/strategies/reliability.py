"""Does a stated posterior mean what it says? Reliability tables of held-out identifications.

A Bayesian identifier states, after every measurement, the posterior of its most probable
answer. On held-out identifications (the test bank's grasps, never the practice ones) the
stated value is compared with how often that answer is right:

* :func:`posterior_steps` replays a :class:`~hapnb.strategies.loop.Run`'s measurements
  through its identifier and records, after each one, the top answer group's posterior
  (the *stated* confidence) and whether that group is the truth's;
* :func:`reliability_table` bins the stated values and gives each bin's observed accuracy
  with its Wilson 95 % interval, and :func:`expected_calibration_error` the count-weighted
  mean of |accuracy - stated| over the bins (ECE);
* :func:`stopped_at` reads from the same steps what an identification stopping at another
  level would have answered: the loop's choices before a stop do not depend on the level,
  so the first step at which the stated value reaches it is exactly where that
  identification would have stopped, on the same draws.

Steps of one identification are not independent of each other; the intervals of the
every-step table treat them as if they were (the at-stop rows have one value per
identification and do not).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt
import pandas as pd

from hapnb.checks import check_number, check_table, show
from hapnb.stats import wilson_interval
from hapnb.strategies.loop import Run
from hapnb.strategies.protocols import Identifier

__all__ = [
    "CALIBRATION_COLUMNS",
    "RELIABILITY_EDGES",
    "expected_calibration_error",
    "posterior_steps",
    "reliability_frame",
    "reliability_summary",
    "reliability_table",
    "stopped_at",
]

#: Bin edges of the stated posterior (the last bins are narrow: the stops sit there).
RELIABILITY_EDGES: tuple[float, ...] = (0.0, 0.5, 0.8, 0.9, 0.95, 0.99, 0.999, 1.0)


def posterior_steps(
    identifier: Identifier, r: Run, groups: npt.ArrayLike | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """The stated top-group posterior and its correctness after each measurement of ``r``.

    Parameters
    ----------
    identifier : Identifier
        The identifier that made ``r`` (it is reset and fed ``r``'s measurements again).
    r : Run
        One identification.
    groups : array-like of int, optional
        Answer group of each hypothesis; each its own by default.

    Returns
    -------
    stated : ndarray of shape (r.grasps,)
    correct : ndarray of bool, shape (r.grasps,)
    """
    for method in ("reset", "update", "belief"):
        if not callable(getattr(identifier, method, None)):
            raise TypeError(
                f"identifier must be an Identifier (reset, update, belief); "
                f"got {type(identifier).__name__}"
            )
    if not isinstance(r, Run):
        raise TypeError(f"r must be a Run (hapnb.strategies.loop.run); got {type(r).__name__}")
    identifier.reset()
    g = np.arange(identifier.n_hypotheses) if groups is None else np.asarray(groups)
    if g.shape != (identifier.n_hypotheses,) or not np.issubdtype(g.dtype, np.integer):
        raise ValueError(
            f"groups must hold one integer group id per hypothesis ({identifier.n_hypotheses}); "
            f"got {show(groups)}"
        )
    stated = np.empty(r.grasps)
    correct = np.empty(r.grasps, dtype=bool)
    for i, (action, obs) in enumerate(zip(r.actions, r.observations, strict=True)):
        identifier.update(action, obs)
        mass = np.bincount(g, weights=identifier.belief(), minlength=g.max() + 1)
        top = int(np.argmax(mass))
        stated[i], correct[i] = mass[top], top == g[r.truth]
    return stated, correct


def _check(stated: npt.ArrayLike, correct: npt.ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    try:
        s = np.asarray(stated, dtype=float).ravel()
    except (TypeError, ValueError):
        raise TypeError(
            f"stated must be posteriors (numbers in [0, 1]); got {show(stated)}"
        ) from None
    c = np.asarray(correct).ravel()
    if c.size and c.dtype != bool:
        raise TypeError(f"correct must be booleans (right or wrong); got dtype {c.dtype}")
    c = c.astype(bool)
    if s.shape != c.shape:
        raise ValueError(f"stated and correct differ in length: {s.size} and {c.size}")
    if s.size and not np.isfinite(s).all():
        raise ValueError(f"stated has a missing value at index {int(np.argmax(~np.isfinite(s)))}")
    if s.size and (s.min() < 0 or s.max() > 1 + 1e-9):
        raise ValueError("stated posteriors must lie in [0, 1]")
    return s, c


def _check_steps(steps: object) -> list[tuple[np.ndarray, np.ndarray]]:
    """``steps`` as a list of (stated, correct) pairs of equal lengths."""
    if isinstance(steps, str) or not isinstance(steps, Sequence):
        raise TypeError(f"steps must be a list of (stated, correct) pairs; got {show(steps)}")
    out = []
    for i, pair in enumerate(steps):
        if not isinstance(pair, tuple | list) or len(pair) != 2:
            raise ValueError(f"steps[{i}] must be a (stated, correct) pair; got {show(pair)}")
        out.append(_check(*pair))
    return out


def _bins(s: np.ndarray, edges: Sequence[float]) -> np.ndarray:
    e = check_table("edges", edges, ndim=1)
    if e.ndim != 1 or e.size < 2 or (np.diff(e) <= 0).any() or e[0] > 0 or e[-1] < 1:
        raise ValueError(f"edges must increase from <= 0 to >= 1; got {list(edges)}")
    return np.clip(np.searchsorted(e, s, side="right") - 1, 0, e.size - 2)


def reliability_table(
    stated: npt.ArrayLike,
    correct: npt.ArrayLike,
    edges: Sequence[float] = RELIABILITY_EDGES,
) -> pd.DataFrame:
    """Stated posterior against observed accuracy, bin by bin.

    Returns
    -------
    DataFrame
        One row per non-empty bin: ``bin_low``, ``bin_high``, ``n``, ``stated`` (mean),
        ``accuracy`` with its Wilson interval ``acc_ci_low``/``acc_ci_high``, and ``gap``
        (accuracy - stated).

    Examples
    --------
    >>> reliability_table([0.6, 0.7, 0.995], [True, False, True])[["n", "accuracy"]].values.tolist()
    [[2.0, 0.5], [1.0, 1.0]]
    """
    s, c = _check(stated, correct)
    b = _bins(s, edges)
    rows = []
    for k in np.unique(b):
        sel = b == k
        n, hits = int(sel.sum()), int(c[sel].sum())
        lo, hi = wilson_interval(np.array([hits]), np.array([n]))
        rows.append(
            {
                "bin_low": float(edges[k]),
                "bin_high": float(edges[k + 1]),
                "n": n,
                "stated": float(s[sel].mean()),
                "accuracy": hits / n,
                "acc_ci_low": float(lo[0]),
                "acc_ci_high": float(hi[0]),
            }
        )
    out = pd.DataFrame(
        rows,
        columns=["bin_low", "bin_high", "n", "stated", "accuracy", "acc_ci_low", "acc_ci_high"],
    )
    out["gap"] = out["accuracy"] - out["stated"]
    return out


def expected_calibration_error(
    stated: npt.ArrayLike,
    correct: npt.ArrayLike,
    edges: Sequence[float] = RELIABILITY_EDGES,
) -> float:
    """ECE: sum over bins of (n_bin / n) |accuracy_bin - mean stated_bin|.

    Examples
    --------
    >>> round(expected_calibration_error([0.6, 0.7, 0.995], [True, False, True]), 4)
    0.1017
    """
    table = reliability_table(stated, correct, edges)
    n = table["n"].sum()
    return float((table["n"] * table["gap"].abs()).sum() / n) if n else float("nan")


def stopped_at(
    steps: Sequence[tuple[np.ndarray, np.ndarray]], level: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """What identifications stopping at ``level`` answer, from their :func:`posterior_steps`.

    Returns
    -------
    stated : ndarray
        The stated posterior where each stopped (its last step if it never reached ``level``).
    correct : ndarray of bool
        Whether it stopped with the right answer (False if it never reached ``level``).
    stopped : ndarray of bool
        Whether it reached ``level`` within its measurements.
    """
    level = check_number("level", level, low=0, high=1, low_open=True, high_open=True)
    steps = _check_steps(steps)
    stated, correct, stopped = [], [], []
    for s, c in steps:
        hit = np.flatnonzero(s >= level)
        i = int(hit[0]) if hit.size else s.size - 1
        stated.append(s[i] if s.size else 0.0)
        correct.append(bool(hit.size) and bool(c[i]))
        stopped.append(bool(hit.size))
    return np.array(stated), np.array(correct, dtype=bool), np.array(stopped, dtype=bool)


def reliability_summary(
    steps: Sequence[tuple[np.ndarray, np.ndarray]],
    *,
    level: float = 0.99,
    edges: Sequence[float] = RELIABILITY_EDGES,
) -> dict[str, float]:
    """The calibration figures of a set of identifications (one comparison row's).

    Returns
    -------
    dict
        ``ece_steps`` (every step's stated posterior), ``ece_final`` (each identification's
        last step), and for a stop at ``level``: ``level``, ``accuracy_at_level`` with its
        Wilson interval ``at_level_ci_low``/``at_level_ci_high`` (over every
        identification; one that never reached the level counts as not correct),
        ``stopped_at_level`` (share that reached it) and ``grasps_at_level`` (mean
        measurements to the stop, or to the end).
    """
    level = check_number("level", level, low=0, high=1, low_open=True, high_open=True)
    steps = _check_steps(steps)
    stated = np.concatenate([s for s, _ in steps]) if steps else np.array([])
    correct = np.concatenate([c for _, c in steps]) if steps else np.array([], bool)
    last_s = np.array([s[-1] for s, _ in steps if s.size])
    last_c = np.array([c[-1] for s, c in steps if s.size], dtype=bool)
    _, c_lv, stopped = stopped_at(steps, level)
    n = len(steps)
    lo, hi = wilson_interval(np.array([c_lv.sum()]), np.array([max(n, 1)]))
    grasps = [
        (int(np.flatnonzero(s >= level)[0]) + 1) if (s >= level).any() else s.size for s, _ in steps
    ]
    return {
        "ece_steps": expected_calibration_error(stated, correct, edges),
        "ece_final": expected_calibration_error(last_s, last_c, edges),
        "level": level,
        "accuracy_at_level": float(c_lv.mean()) if n else float("nan"),
        "at_level_ci_low": float(lo[0]),
        "at_level_ci_high": float(hi[0]),
        "stopped_at_level": float(stopped.mean()) if n else float("nan"),
        "grasps_at_level": float(np.mean(grasps)) if n else float("nan"),
    }


def reliability_frame(
    table: pd.DataFrame,
    *,
    edges: Sequence[float] = RELIABILITY_EDGES,
    keys: Sequence[str] = ("uncertainty", "policy", "identifier"),
) -> pd.DataFrame:
    """The reliability tables of every comparison row that carries ``steps``.

    Parameters
    ----------
    table : DataFrame
        Comparison rows; those of Bayesian pairs have ``steps`` (one
        :func:`posterior_steps` pair per trial's first attempt).
    edges : sequence of float, default=RELIABILITY_EDGES
    keys : sequence of str
        The columns naming a row, copied to its bins.

    Returns
    -------
    DataFrame
        The ``keys``, ``kind`` (``"every step"``: after every measurement; ``"final"``:
        at each identification's last measurement) and the columns of
        :func:`reliability_table`.
    """
    if not isinstance(table, pd.DataFrame):
        raise TypeError(f"table must be a DataFrame of comparison rows; got {type(table).__name__}")
    missing = [k for k in keys if k not in table.columns]
    if missing:
        raise ValueError(f"table has no column(s) {missing} (keys); it has {list(table.columns)}")
    if "steps" not in table.columns:
        raise ValueError("the comparison rows have no 'steps' column (no Bayesian pair)")
    parts = []
    for _, row in table.iterrows():
        steps = row["steps"]
        if not isinstance(steps, tuple | list) or not steps:
            continue
        every = reliability_table(
            np.concatenate([s for s, _ in steps]), np.concatenate([c for _, c in steps]), edges
        )
        final = reliability_table(
            [s[-1] for s, _ in steps if s.size], [c[-1] for s, c in steps if s.size], edges
        )
        for kind, part in (("every step", every), ("final", final)):
            parts.append(part.assign(**{k: row[k] for k in keys}, kind=kind))
    if not parts:
        return pd.DataFrame(columns=[*keys, "kind"])
    out = pd.concat(parts, ignore_index=True)
    return out[[*keys, "kind", *[c for c in out.columns if c not in (*keys, "kind")]]]


#: The calibration fields of a comparison row (:func:`reliability_summary`'s).
CALIBRATION_COLUMNS: tuple[str, ...] = (
    "accuracy",
    "acc_ci_low",
    "acc_ci_high",
    "mean_grasps",
    "ece_steps",
    "ece_final",
    "level",
    "accuracy_at_level",
    "at_level_ci_low",
    "at_level_ci_high",
    "stopped_at_level",
    "grasps_at_level",
)
