"""Identification loops and evaluation procedures of Xia et al. (2021).

* :func:`identify` is the loop shared by Algorithm 1 (IG-based) and
  Algorithm 2 (random baseline): choose a pose, grasp, eliminate every
  candidate whose label at that pose differs from the measured cluster, and
  repeat while more than one candidate remains. It is
  :func:`hapnb.strategies.run` with an
  :class:`~hapnb.strategies.EliminationIdentifier`.
* :func:`ig_policy` and :func:`random_policy` are the two pose choices.
* :func:`accuracy_evaluation` (Algorithm 3) and
  :func:`efficiency_evaluation` (Algorithm 4) repeat the loop over trials.

The measurement is a callable ``measure(object_index, pose_index) -> cluster``
so that exact look-ups (Scenario 1) and noisy simulated grasps (Scenario 2)
share the same loop.

Two details the paper leaves open are fixed here:

* A pose is never grasped twice in one identification (Algorithm 2 says so;
  in Algorithm 1 a grasped pose has zero gain for every remaining candidate
  and is never the unique best choice unless no pose is informative).
* If the remaining candidates cannot be told apart at any pose left (equal
  descriptions), or every pose has been grasped, the loop stops and the
  outcome is "unidentified" (Null), since Algorithm 1 would otherwise loop
  for ever.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt
import pandas as pd

from .information import choose_pose_ig, encode_labels
from .strategies import EliminationIdentifier, run

__all__ = [
    "IdentificationResult",
    "Measure",
    "Outcome",
    "Policy",
    "accuracy_evaluation",
    "efficiency_evaluation",
    "exact_measure",
    "identify",
    "ig_policy",
    "random_policy",
]

Outcome = Literal["correct", "misidentified", "unidentified"]
Measure = Callable[[int, int], int]
#: ``policy(labels, candidates_mask, available_mask, rng) -> pose index or None``
Policy = Callable[[np.ndarray, np.ndarray, np.ndarray, np.random.Generator], "int | None"]


@dataclass(frozen=True)
class IdentificationResult:
    """The outcome of one identification run.

    Attributes
    ----------
    truth : int
        Row index of the presented object.
    prediction : int or None
        Row index of the identified object; ``None`` for "unidentified".
    poses : tuple of int
        Pose indices grasped, in order.
    clusters : tuple of int
        The cluster measured at each of those poses.
    """

    truth: int
    prediction: int | None
    poses: tuple[int, ...]
    clusters: tuple[int, ...]

    @property
    def grasps(self) -> int:
        """Number of grasps made."""
        return len(self.poses)

    @property
    def outcome(self) -> Outcome:
        """``"correct"``, ``"misidentified"`` or ``"unidentified"`` (Algorithm 3)."""
        if self.prediction is None:
            return "unidentified"
        return "correct" if self.prediction == self.truth else "misidentified"


def ig_policy(
    labels: np.ndarray,
    candidates: np.ndarray,
    available: np.ndarray,
    rng: np.random.Generator,  # noqa: ARG001 - deterministic policy, same signature as the others
) -> int | None:
    """Algorithm 1's pose choice: largest MIG, then AIG, then pose order.

    See :func:`hapnb.information.choose_pose_ig`; ``rng`` is unused.
    """
    return choose_pose_ig(labels, candidates, available)


def random_policy(
    labels: np.ndarray,  # noqa: ARG001 - the baseline ignores the dataset by design
    candidates: np.ndarray,  # noqa: ARG001
    available: np.ndarray,
    rng: np.random.Generator,
) -> int | None:
    """Algorithm 2's pose choice: uniformly at random among the poses not yet grasped."""
    poses = np.flatnonzero(available)
    if poses.size == 0:
        return None
    return int(rng.choice(poses))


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

    def measure(obj: int, pose: int) -> int:
        value = table[obj, pose]
        return value.item() if hasattr(value, "item") else value

    return measure


def _check_labels(labels: npt.ArrayLike) -> np.ndarray:
    table = np.asarray(labels)
    if table.ndim != 2 or table.size == 0:
        raise ValueError(
            f"labels must be a non-empty 2-D (objects x poses) table; got shape {table.shape}"
        )
    encode_labels(table)  # refuses missing labels and values that cannot be compared
    return table


def _check_count(name: str, value: object) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < 1:
        raise ValueError(f"{name} must be an integer >= 1; got {value!r}")
    return int(value)


def _check_rng(rng: object) -> np.random.Generator:
    if not isinstance(rng, np.random.Generator):
        raise TypeError(
            f"rng must be a numpy.random.Generator (np.random.default_rng(seed)); "
            f"got {type(rng).__name__}"
        )
    return rng


def identify(
    labels: npt.ArrayLike,
    truth: int,
    measure: Measure,
    policy: Policy,
    rng: np.random.Generator,
    *,
    max_grasps: int | None = None,
) -> IdentificationResult:
    """Identify one presented object by grasping and eliminating candidates.

    Algorithm 1 with ``policy=ig_policy``, Algorithm 2 with
    ``policy=random_policy``.

    Parameters
    ----------
    labels : array-like of shape (n_objects, n_poses)
        The object descriptions (the dataset).
    truth : int
        Row index of the presented object; only ``measure`` sees it.
    measure : callable
        ``measure(truth, pose) -> cluster``: the grasp.
    policy : callable
        ``policy(labels, candidates_mask, available_mask, rng) -> pose or None``.
    rng : numpy.random.Generator
        Source of randomness for the policy (and nothing else).
    max_grasps : int, optional
        Budget; by default the number of poses.

    Returns
    -------
    IdentificationResult
    """
    table = _check_labels(labels)
    n_objects, n_poses = table.shape
    if (
        isinstance(truth, bool)
        or not isinstance(truth, numbers.Integral)
        or not 0 <= truth < n_objects
    ):
        raise ValueError(f"truth must be a row index in 0..{n_objects - 1}; got {truth!r}")
    _check_rng(rng)
    if not callable(measure):
        raise TypeError(f"measure must be callable (obj, pose) -> cluster; got {measure!r}")
    if not callable(policy):
        raise TypeError(f"policy must be callable; got {type(policy).__name__}")
    budget = n_poses if max_grasps is None else min(_check_count("max_grasps", max_grasps), n_poses)
    result = run(
        EliminationIdentifier(table),
        _LabelPolicy(policy, table),
        measure,
        truth,
        rng,
        n_actions=n_poses,
        budget=budget,
    )
    return IdentificationResult(truth, result.answer, result.actions, result.observations)


@dataclass(frozen=True)
class _LabelPolicy:
    """A ``policy(labels, candidates, available, rng)`` callable as a :mod:`strategies` policy."""

    policy: Policy
    labels: np.ndarray

    def reset(self) -> None:
        """Nothing to forget: the callables of this module keep no state."""

    def choose(
        self, identifier: EliminationIdentifier, available: np.ndarray, rng: np.random.Generator
    ) -> int | None:
        return self.policy(self.labels, identifier.candidates(), available, rng)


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
    table = _check_labels(labels)
    n_trials = _check_count("n_trials", n_trials)
    _check_rng(rng)
    names = _names(table.shape[0], object_names)
    rows = []
    for obj in _object_rows(table.shape[0], objects):
        runs = [identify(table, obj, measure, policy, rng) for _ in range(n_trials)]
        outcomes = [r.outcome for r in runs]
        rows.append(
            {
                "object": names[obj],
                "trials": n_trials,
                "correct": outcomes.count("correct") / n_trials,
                "misidentified": outcomes.count("misidentified") / n_trials,
                "unidentified": outcomes.count("unidentified") / n_trials,
                "mean_grasps": float(np.mean([r.grasps for r in runs])),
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

    Every grasp of a failed attempt counts towards the trial's total, as in
    the paper.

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
        Attempts after which a trial gives up; its ``grasps`` is then NaN
        (an object that can never be identified, e.g. a duplicate description).

    Returns
    -------
    DataFrame
        One row per (object, trial): ``object``, ``trial``, ``grasps``,
        ``attempts``.
    """
    table = _check_labels(labels)
    n_trials = _check_count("n_trials", n_trials)
    _check_rng(rng)
    names = _names(table.shape[0], object_names)
    max_attempts = _check_count("max_attempts", max_attempts)
    rows = []
    for obj in _object_rows(table.shape[0], objects):
        for trial in range(n_trials):
            grasps = 0
            for attempt in range(1, max_attempts + 1):
                run = identify(table, obj, measure, policy, rng)
                grasps += run.grasps
                if run.outcome == "correct":
                    rows.append(
                        {
                            "object": names[obj],
                            "trial": trial,
                            "grasps": float(grasps),
                            "attempts": attempt,
                        }
                    )
                    break
            else:
                rows.append(
                    {
                        "object": names[obj],
                        "trial": trial,
                        "grasps": math.nan,
                        "attempts": max_attempts,
                    }
                )
    return pd.DataFrame(rows)
