"""The one evaluator: accuracy (Algorithm 3) and grasps to a correct answer (Algorithm 4).

Every study scores every strategy with :func:`evaluate`, which repeats
:func:`hapnb.strategies.loop.run`:

* A **trial** presents one hypothesis and identifies it. Its *first attempt*
  is one identification: its outcome (correct, misidentified, unidentified)
  is what Algorithm 3 counts.
* If that answer is wrong or missing, the trial **restarts** and keeps going
  until an attempt is correct (Algorithm 4); every grasp of every attempt
  counts towards the trial's total.
* **Giving up.** A trial still wrong after ``max_attempts`` attempts stops and
  keeps the grasps it spent, flagged ``gave_up``. A mean over trials that
  include one is therefore a lower bound, and every summary reports how many
  trials gave up beside it. This is the one convention; nothing is dropped.

Algorithm 3 and Algorithm 4 are separate runs in the paper. Here accuracy is
read from the first attempt of each trial: an attempt is an independent
identification (fresh measurements, the same policy), so it is distributed
as an Algorithm 3 trial, and both figures come from the same draws.

:func:`identify`, :func:`accuracy_evaluation` and :func:`efficiency_evaluation`
are Xia et al.'s names for these on a label table with hard elimination.

Two details the paper leaves open are fixed here:

* A pose is never grasped twice in one identification with hard elimination
  (Algorithm 2 says so; in Algorithm 1 a grasped pose has zero gain for every
  remaining candidate and is never the unique best choice unless no pose is
  informative).
* If the remaining candidates cannot be told apart at any pose left (equal
  descriptions), or every pose has been grasped, the loop stops and the
  outcome is "unidentified" (Null), since Algorithm 1 would otherwise loop
  for ever.
"""

from __future__ import annotations

import numbers
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt
import pandas as pd
from joblib import Parallel, delayed
from tqdm.auto import tqdm

from hapnb.checks import (
    check_callable,
    check_count,
    check_index,
    check_int,
    check_matching,
    check_rng,
)
from hapnb.seeds import child_seeds
from hapnb.stats import mean_interval, wilson_interval
from hapnb.strategies.gains import encode_labels
from hapnb.strategies.identifiers import EliminationIdentifier
from hapnb.strategies.loop import Run, run
from hapnb.strategies.protocols import Identifier, Policy

__all__ = [
    "BankDraws",
    "Measure",
    "Trial",
    "accuracy_evaluation",
    "efficiency_evaluation",
    "evaluate",
    "exact_measure",
    "identify",
    "paired_grasp_ratio",
    "paired_ratio",
    "summarise",
    "sweep_settings",
]

Measure = Callable[[int, int], int]


@dataclass(frozen=True)
class Trial:
    """One trial of :func:`evaluate`.

    Attributes
    ----------
    truth : int
        The presented hypothesis.
    first : Run
        The first attempt (Algorithm 3 scores its outcome).
    grasps : int
        Grasps over all attempts until a correct one, or until giving up (Algorithm 4).
    attempts : int
        Attempts made.
    gave_up : bool
        Still wrong after ``max_attempts``: ``grasps`` is then a lower bound.
    cost : float
        The summed cost of every attempt's actions (0 without a cost model).
    """

    truth: int
    first: Run
    grasps: int
    attempts: int
    gave_up: bool
    cost: float = 0.0


def evaluate(
    identifier: Identifier,
    policy: Policy,
    measure: Measure,
    truths: Iterable[int],
    rng: np.random.Generator,
    *,
    n_actions: int,
    budget: int,
    n_trials: int = 1,
    max_attempts: int = 1,
    groups: npt.ArrayLike | None = None,
    cost: Callable[[Sequence[int]], float] | None = None,
) -> list[Trial]:
    """Run ``n_trials`` trials of every truth, restarting wrong answers (see the module docstring).

    Parameters
    ----------
    identifier, policy
        The strategy; both are reset before every attempt by the loop.
    measure : callable
        ``measure(truth, action) -> observation``.
    truths : iterable of int
        The hypotheses presented, in order.
    rng : numpy.random.Generator
        The one stream for the policy and (through ``measure``, if it draws) the measurements.
    n_actions, budget
        As for :func:`hapnb.strategies.loop.run`.
    n_trials : int, default=1
        Trials per truth.
    max_attempts : int, default=1
        Attempts per trial; 1 is Algorithm 3 alone.
    groups : array-like of int, optional
        Hypotheses that count as one answer.
    cost : callable, optional
        ``cost(actions) -> float``: the cost of one attempt's actions (e.g. time).

    Returns
    -------
    list of Trial
        Truth by truth, trial by trial.
    """
    n_trials = _check_count("n_trials", n_trials)
    max_attempts = _check_count("max_attempts", max_attempts)
    _check_rng(rng)
    check_count("n_actions", n_actions)
    check_count("budget", budget)
    n_hypotheses = getattr(identifier, "n_hypotheses", None)
    if groups is not None and n_hypotheses is not None:
        groups = np.asarray(groups)
        check_matching("groups", groups.size, n_hypotheses, "one per hypothesis")
    identifier_actions = _n_actions_of(identifier)
    if identifier_actions is not None and n_actions != identifier_actions:
        raise ValueError(
            f"n_actions is {n_actions}; the identifier's table has {identifier_actions} actions"
        )
    truths = list(truths)
    if n_hypotheses is not None:
        for truth in truths:
            check_index("truth", truth, n_hypotheses, "a hypothesis of the identifier")
    trials = []
    for truth in truths:
        for _ in range(n_trials):
            attempts: list[Run] = []
            solved = False
            while not solved and len(attempts) < max_attempts:
                attempts.append(
                    run(identifier, policy, measure, truth, rng, n_actions=n_actions, budget=budget)
                )
                solved = attempts[-1].outcome(groups) == "correct"
            trials.append(
                Trial(
                    truth,
                    attempts[0],
                    sum(a.grasps for a in attempts),
                    len(attempts),
                    not solved,
                    sum(cost(a.actions) for a in attempts) if cost is not None else 0.0,
                )
            )
    return trials


def summarise(trials: Sequence[Trial], groups: npt.ArrayLike | None = None) -> dict[str, Any]:
    """One comparison row from trials: accuracy and grasps, each with a 95 % interval.

    Returns
    -------
    dict
        ``n`` (trials), ``accuracy`` (first attempts correct) with its Wilson
        interval ``acc_ci_low``/``acc_ci_high``, ``misidentified`` and
        ``unidentified`` (shares of first attempts), ``mean_grasps`` (to a
        correct answer; a lower bound when ``gave_up`` > 0) with
        ``ci_low``/``ci_high`` (normal 95 % interval of the mean),
        ``first_grasps`` (mean grasps of the first attempts), ``gave_up``,
        ``mean_cost``, and ``trial_grasps``/``trial_cost`` (per trial, in
        order, for paired comparisons, :func:`paired_ratio`).
    """
    outcomes = [t.first.outcome(groups) for t in trials]
    n = len(trials)
    correct = outcomes.count("correct")
    lo, hi = wilson_interval(np.array([correct]), np.array([n])) if n else ([np.nan], [np.nan])
    grasps = np.array([t.grasps for t in trials], dtype=float)
    mean, g_lo, g_hi = mean_interval(grasps)
    return {
        "n": n,
        "accuracy": correct / n if n else float("nan"),
        "acc_ci_low": float(lo[0]),
        "acc_ci_high": float(hi[0]),
        "misidentified": outcomes.count("misidentified") / n if n else float("nan"),
        "unidentified": outcomes.count("unidentified") / n if n else float("nan"),
        "mean_grasps": mean,
        "ci_low": g_lo,
        "ci_high": g_hi,
        "first_grasps": float(np.mean([t.first.grasps for t in trials])) if n else float("nan"),
        "gave_up": int(sum(t.gave_up for t in trials)),
        "mean_cost": float(np.mean([t.cost for t in trials])) if n else float("nan"),
        "trial_grasps": tuple(int(t.grasps) for t in trials),
        "trial_cost": tuple(float(t.cost) for t in trials),
    }


def paired_ratio(
    a: Sequence[float], b: Sequence[float], *, n_boot: int = 4000, seed: int = 0
) -> dict[str, float]:
    """Ratio of the means of two paired samples, with a paired bootstrap 95 % interval.

    Trial i of both is the same truth and trial number, on the same draws; the
    bootstrap resamples trials (the same indices for both) and takes the ratio
    of the two means; the interval is the 2.5 and 97.5 percentiles.
    """
    n_boot, seed = check_count("n_boot", n_boot), check_int("seed", seed, low=0)
    ga, gb = np.asarray(a, float), np.asarray(b, float)
    if ga.size == 0:
        raise ValueError("paired_ratio needs at least one trial; got none")
    if ga.shape != gb.shape:
        raise ValueError(f"the pairs ran different numbers of trials: {ga.size} and {gb.size}")
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, ga.size, size=(n_boot, ga.size))
    boot = ga[idx].mean(axis=1) / gb[idx].mean(axis=1)
    lo, hi = np.percentile(boot, [2.5, 97.5])
    return {
        "ratio": float(ga.mean() / gb.mean()),
        "ci_low": float(lo),
        "ci_high": float(hi),
        "trials": int(ga.size),
        "n_boot": n_boot,
        "seed": seed,
    }


def paired_grasp_ratio(
    table: pd.DataFrame,
    uncertainty: str,
    pair: tuple[str, str],
    against: tuple[str, str],
    *,
    n_boot: int = 4000,
    seed: int = 0,
    column: str = "trial_grasps",
) -> dict[str, Any]:
    """Ratio of mean grasps of two pairs on the same trials, with a paired bootstrap 95 % interval.

    (Or of any per-trial column, e.g. seconds.)

    Trial i of both pairs is the same object and trial number, drawn from the
    same test bank with the same seed. The bootstrap resamples trials (the same
    indices for both pairs) and takes the ratio of the two means; the interval
    is the 2.5 and 97.5 percentiles.

    Parameters
    ----------
    table : DataFrame
        Comparison rows (e.g. of :func:`hapnb.objects.comparison.sweep` or
        :func:`hapnb.beams.comparison.beam_sweep`), with ``trial_grasps``.
    uncertainty : str
        The setting.
    pair, against : (policy, identifier)
        Ratio = mean grasps of ``pair`` / mean grasps of ``against``.
    n_boot : int, default=4000
    seed : int, default=0
    column : str, default="trial_grasps"
        The per-trial column compared (``"trial_seconds"`` on the beams: time).

    Returns
    -------
    dict
        ``ratio``, ``ci_low``, ``ci_high``, ``trials``, ``n_boot``, ``seed``, and
        both pairs' ``accuracy``.
    """

    def row(p: tuple[str, str]) -> pd.Series:
        hit = table[
            (table["uncertainty"] == uncertainty)
            & (table["policy"] == p[0])
            & (table["identifier"] == p[1])
        ]
        if len(hit) != 1:
            raise ValueError(
                f"expected one row of {p[0]} + {p[1]} at {uncertainty!r}; got {len(hit)}"
            )
        return hit.iloc[0]

    a, b = row(pair), row(against)
    ratio = paired_ratio(a[column], b[column], n_boot=n_boot, seed=seed)
    return {
        "pair": f"{pair[0]} + {pair[1]}",
        "against": f"{against[0]} + {against[1]}",
        "uncertainty": uncertainty,
        "quantity": column,
        **ratio,
        "accuracy": float(a["accuracy"]),
        "against_accuracy": float(b["accuracy"]),
    }


def sweep_settings(
    task: Callable[..., list[dict[str, Any]]],
    settings: Sequence[tuple[str, Any]],
    seed: int,
    *,
    desc: str,
    n_jobs: int = 2,
    progress: bool = True,
    **kwargs: Any,
) -> pd.DataFrame:
    """One joblib task per setting, ``task(name, noise, seed, **kwargs) -> rows``, with a progress bar.

    Setting k gets the k-th of :func:`hapnb.seeds.child_seeds` of ``seed``, so its
    numbers do not depend on where or in which order the work runs: a local
    process pool, or a dask cluster inside ``joblib.parallel_config(backend="dask")``.
    """
    seeds = child_seeds(seed, len(settings))
    tasks = (
        delayed(task)(name, noise, s, **kwargs)
        for (name, noise), s in zip(settings, seeds, strict=True)
    )
    rows: list[dict[str, Any]] = []
    for part in tqdm(
        Parallel(n_jobs=n_jobs, return_as="generator")(tasks),
        total=len(settings),
        desc=desc,
        disable=not progress,
    ):
        rows.extend(part)
    return pd.DataFrame(rows)


# --- Xia et al.'s procedures on a label table -------------------------------------------


def exact_measure(labels: npt.ArrayLike) -> Measure:
    """A measurement that returns the dataset's own label (Scenario 1, no uncertainty).

    Parameters
    ----------
    labels : array-like of shape (n_objects, n_poses)
        The label table.

    Returns
    -------
    callable
        ``measure(object_index, pose_index) -> cluster``: the label itself,
        unchanged (a float or string label is not truncated to an int).
    """
    table = _check_labels(labels)
    n_objects, n_poses = table.shape

    def measure(obj: int, pose: int) -> int:
        check_index("obj", obj, n_objects, "a row of labels")
        check_index("pose", pose, n_poses, "a column of labels")
        value = table[obj, pose]
        return value.item() if hasattr(value, "item") else value

    return measure


class BankDraws:
    """A measurement that draws recorded grasps from a bank, never one twice in an attempt.

    A bank holds several grasps of each thing a hand can be shown (an object at a pose,
    a beam at an AoA). One identification grasps afresh every time, so within one
    attempt a grasp of the bank is drawn at most once, until every grasp of its pool has
    been drawn (they are then drawn again, as a new round): a grasp read twice would be
    counted as two independent measurements by an identifier that allows repeats, and
    make it surer than its evidence. :func:`hapnb.strategies.loop.run` calls
    :meth:`reset` at the start of every attempt.

    Each draw is uniform over the grasps of its pool not yet drawn in the attempt, with one
    ``rng.integers`` call; a pool's first draw in an attempt is therefore the same as a
    draw with replacement from the whole pool.

    Parameters
    ----------
    pools : sequence of ndarray
        ``pools[k]``: the observations (clusters, codes, bank rows) of pool k's grasps.
    pool_of : callable
        ``pool_of(truth, action) -> k``: the pool that the truth shows after the action.
    rng : numpy.random.Generator
        The stream of the draws.

    Examples
    --------
    >>> draws = BankDraws([np.array([10, 11, 12])], lambda truth, action: 0,
    ...                   np.random.default_rng(0))
    >>> sorted(draws(0, a) for a in range(3))
    [10, 11, 12]
    """

    def __init__(
        self,
        pools: Sequence[npt.ArrayLike],
        pool_of: Callable[[int, int], int],
        rng: np.random.Generator,
    ) -> None:
        self._pools = [np.asarray(p) for p in pools]
        for k, pool in enumerate(self._pools):
            if pool.ndim != 1 or pool.size == 0:
                raise ValueError(f"pool {k} must be a non-empty 1-D array; got shape {pool.shape}")
        self._pool_of = check_callable("pool_of", pool_of, "(truth, action) -> pool index")
        self._rng = _check_rng(rng)
        self._left: dict[int, list[int]] = {}

    def reset(self) -> None:
        """Start a new attempt: every grasp of every pool can be drawn again."""
        self._left.clear()

    def __call__(self, truth: int, action: int) -> int:
        k = int(self._pool_of(truth, action))
        pool = self._pools[k]
        left = self._left.get(k)
        if not left:
            left = self._left[k] = list(range(pool.size))
        return int(pool[left.pop(int(self._rng.integers(len(left))))])


def _check_labels(labels: npt.ArrayLike) -> np.ndarray:
    table = np.asarray(labels)
    if table.ndim != 2 or table.size == 0:
        raise ValueError(
            f"labels must be a non-empty 2-D (objects x poses) table; got shape {table.shape}"
        )
    encode_labels(table)  # refuses missing labels and values that cannot be compared
    return table


_check_count = check_count
_check_rng = check_rng


def _n_actions_of(identifier: object) -> int | None:
    """How many actions the identifier's table has (a label table's poses, a likelihood's
    actions), or None when it does not say."""
    labels = getattr(identifier, "labels", None)
    if isinstance(labels, np.ndarray) and labels.ndim == 2:
        return int(labels.shape[1])
    likelihood = getattr(identifier, "likelihood", None)
    if isinstance(likelihood, np.ndarray) and likelihood.ndim == 3:
        return int(likelihood.shape[0])
    return None


def _check_policy(policy: object) -> Policy:
    if isinstance(policy, type):
        raise TypeError(
            f"policy must be a policy object, not the class {policy.__name__}: make one first "
            f"(e.g. {policy.__name__}(labels))"
        )
    if not all(callable(getattr(policy, m, None)) for m in ("reset", "observe", "choose")):
        raise TypeError(
            "policy must be a policy object of hapnb.strategies.policies (e.g. "
            f"IGPolicy(labels), RandomPolicy()); got {type(policy).__name__}"
        )
    return policy  # type: ignore[return-value]


def _check_measure(measure: object) -> Measure:
    if not callable(measure):
        raise TypeError(f"measure must be callable (obj, pose) -> cluster; got {measure!r}")
    return measure  # type: ignore[return-value]


def identify(
    labels: npt.ArrayLike,
    truth: int,
    measure: Measure,
    policy: Policy,
    rng: np.random.Generator,
    *,
    max_grasps: int | None = None,
) -> Run:
    """Identify one presented object by grasping and eliminating candidates.

    Algorithm 1 with ``policy=IGPolicy(labels)``, Algorithm 2 with
    ``policy=RandomPolicy()``.

    Parameters
    ----------
    labels : array-like of shape (n_objects, n_poses)
        The object descriptions (the dataset).
    truth : int
        Row index of the presented object; only ``measure`` sees it.
    measure : callable
        ``measure(truth, pose) -> cluster``: the grasp.
    policy : Policy
        Where to grasp next.
    rng : numpy.random.Generator
        Source of randomness for the policy (and nothing else).
    max_grasps : int, optional
        Budget; by default the number of poses.

    Returns
    -------
    Run
    """
    table = _check_labels(labels)
    n_objects, n_poses = table.shape
    _check_truth(truth, n_objects)
    _check_rng(rng)
    _check_measure(measure)
    _check_policy(policy)
    budget = n_poses if max_grasps is None else min(_check_count("max_grasps", max_grasps), n_poses)
    return run(
        EliminationIdentifier(table), policy, measure, truth, rng, n_actions=n_poses, budget=budget
    )


def _check_truth(truth: object, n_objects: int) -> None:
    check_index("truth", truth, n_objects, "a row of labels")


def _object_rows(n_objects: int, objects: Sequence[int] | None) -> list[int]:
    if objects is None:
        return list(range(n_objects))
    rows = list(objects)
    kinds = [o for o in rows if isinstance(o, bool) or not isinstance(o, numbers.Integral)]
    if kinds:
        raise ValueError(f"objects must be row indices (integers); got {kinds[0]!r}")
    rows = [int(o) for o in rows]
    bad = [o for o in rows if not 0 <= o < n_objects]
    if bad:
        raise ValueError(f"object row index {bad[0]} outside 0..{n_objects - 1}")
    return rows


def _names(n_objects: int, object_names: Sequence[object] | None) -> list[object]:
    names = list(range(n_objects)) if object_names is None else list(object_names)
    if len(names) != n_objects:
        raise ValueError(f"object_names has {len(names)} names for {n_objects} objects (rows)")
    return names


def _label_trials(
    labels: npt.ArrayLike,
    measure: Measure,
    policy: Policy,
    n_trials: int,
    rng: np.random.Generator,
    objects: Sequence[int] | None,
    object_names: Sequence[object] | None,
    max_attempts: int,
) -> tuple[list[Trial], list[object]]:
    table = _check_labels(labels)
    _check_count("n_trials", n_trials)
    _check_rng(rng)
    _check_measure(measure)
    _check_policy(policy)
    names = _names(table.shape[0], object_names)
    n_poses = table.shape[1]
    trials = evaluate(
        EliminationIdentifier(table),
        policy,
        measure,
        _object_rows(table.shape[0], objects),
        rng,
        n_actions=n_poses,
        budget=n_poses,
        n_trials=n_trials,
        max_attempts=max_attempts,
    )
    return trials, names


def accuracy_evaluation(
    labels: npt.ArrayLike,
    measure: Measure,
    policy: Policy,
    n_trials: int,
    rng: np.random.Generator,
    *,
    objects: Sequence[int] | None = None,
    object_names: Sequence[object] | None = None,
) -> pd.DataFrame:
    """Algorithm 3: fractions correct / misidentified / unidentified per object.

    :func:`evaluate` with one attempt per trial.

    Parameters
    ----------
    labels : array-like of shape (n_objects, n_poses)
        The object descriptions.
    measure, policy, rng
        As for :func:`identify`.
    n_trials : int
        Identification trials per object (the paper uses 10).
    objects : sequence of int, optional
        Row indices to evaluate; all by default.
    object_names : sequence, optional
        Names for the rows (e.g. the label table's index).

    Returns
    -------
    DataFrame
        One row per object: ``object``, ``trials``, ``correct``,
        ``misidentified``, ``unidentified`` (fractions), ``mean_grasps``.
    """
    trials, names = _label_trials(
        labels, measure, policy, n_trials, rng, objects, object_names, max_attempts=1
    )
    rows = []
    for start in range(0, len(trials), n_trials):
        chunk = trials[start : start + n_trials]
        row = summarise(chunk)
        rows.append(
            {
                "object": names[chunk[0].truth],
                "trials": n_trials,
                "correct": row["accuracy"],
                "misidentified": row["misidentified"],
                "unidentified": row["unidentified"],
                "mean_grasps": row["first_grasps"],
            }
        )
    return pd.DataFrame(rows)


def efficiency_evaluation(
    labels: npt.ArrayLike,
    measure: Measure,
    policy: Policy,
    n_trials: int,
    rng: np.random.Generator,
    *,
    objects: Sequence[int] | None = None,
    object_names: Sequence[object] | None = None,
    max_attempts: int = 1000,
) -> pd.DataFrame:
    """Algorithm 4: grasps until a correct identification, restarting after failures.

    :func:`evaluate`; every grasp of a failed attempt counts towards the
    trial's total, as in the paper.

    Parameters
    ----------
    labels : array-like of shape (n_objects, n_poses)
        The object descriptions.
    measure, policy, rng
        As for :func:`identify`.
    n_trials : int
        Correct identifications per object (the paper uses 10).
    objects, object_names
        As for :func:`accuracy_evaluation`.
    max_attempts : int, default=1000
        Attempts after which a trial gives up (an object that can never be
        identified, e.g. a duplicate description); its ``grasps`` are then
        those spent, a lower bound, and ``gave_up`` is True.

    Returns
    -------
    DataFrame
        One row per (object, trial): ``object``, ``trial``, ``grasps``,
        ``attempts``, ``gave_up``.
    """
    trials, names = _label_trials(
        labels, measure, policy, n_trials, rng, objects, object_names, max_attempts
    )
    return pd.DataFrame(
        {
            "object": [names[t.truth] for t in trials],
            "trial": [i % n_trials for i in range(len(trials))],
            "grasps": [float(t.grasps) for t in trials],
            "attempts": [t.attempts for t in trials],
            "gave_up": [t.gave_up for t in trials],
        }
    )
