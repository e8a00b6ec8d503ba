"""Policies: where to grasp next.

* :class:`IGPolicy`: Algorithm 1 of Xia et al. (2021) (largest MIG, then AIG, then order).
* :class:`RandomPolicy`: their Algorithm 2 (a pose not grasped yet).
* :class:`VariancePolicy`: the beam paper's eqs. 1-3: the pose with the
  largest summed variance, across the current candidates, of the expected
  (normalised) readings.
* :class:`EIGPolicy`: the action that maximises the expected reduction of the
  posterior's entropy, E_o[H(prior) - H(posterior | o)] = I(H; O | action),
  computed exactly over every possible observation, optionally divided by a
  cost of moving the hand there.
* :class:`StartAt`: any policy with a fixed first action.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from hapnb.checks import check_index, check_int, check_likelihood, check_matching, check_table
from hapnb.strategies.gains import (
    InformationGain,
    choose_pose_ig,
    encode_labels,
    expected_information_gain_exact,
)
from hapnb.strategies.kept import Kept
from hapnb.strategies.protocols import Identifier, Memoryless, Policy
from hapnb.strategies.ties import first_best

__all__ = [
    "EIGPolicy",
    "IGPolicy",
    "RandomPolicy",
    "StartAt",
    "VariancePolicy",
    "cost_table",
    "costs_after",
]


def cost_table(cost: Callable[[int | None, int], float] | None, n_actions: int) -> np.ndarray:
    """Every ``cost(previous, action)`` at once: shape (n_actions + 1, n_actions).

    Row ``p + 1`` holds the cost of each action after action ``p``; row 0 the first
    move's (``previous=None``). All ones without a cost model (one per grasp).
    """
    if cost is None:
        return np.ones((n_actions + 1, n_actions))
    if not callable(cost):
        raise TypeError(f"cost must be callable (previous, action) -> seconds; got {cost!r}")

    def one(p: int | None, a: int) -> float:
        value = cost(p, a)
        try:
            return float(value)
        except (TypeError, ValueError):
            raise TypeError(
                f"cost({p}, {a}) must return a number of seconds; got {value!r}"
            ) from None

    table = np.array([[one(p, a) for a in range(n_actions)] for p in [None, *range(n_actions)]])
    if not (np.isfinite(table) & (table > 0)).all():
        p, a = (int(i) for i in np.argwhere(~(np.isfinite(table) & (table > 0)))[0])
        raise ValueError(
            f"cost({None if p == 0 else p - 1}, {a}) = {float(table[p, a])!r}: every action's cost "
            "must be positive and finite"
        )
    return table


def costs_after(table: np.ndarray, previous: int | npt.ArrayLike | None) -> np.ndarray:
    """The rows of a :func:`cost_table` for the moves after ``previous``.

    ``previous`` is one action, or an array of them (one row each); None or -1 stands for
    the first move.
    """
    if previous is None:
        return table[0]
    return table[np.asarray(previous) + 1]


@dataclass
class IGPolicy(Memoryless):
    """Algorithm 1 on the label table, over the identifier's current candidates.

    Algorithm 1's choice is a function of the candidates and the available poses alone
    (its ties go to the lowest index, no randomness), and the identifications of one
    evaluation pass through the same few of them many times: each choice is kept, keyed
    by the two masks, and computed once (``_chosen``, a :class:`~hapnb.strategies.kept.Kept`);
    ``labels`` is not to change after.
    """

    labels: np.ndarray
    _chosen: Kept[int | None] = field(default_factory=Kept, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        self.labels = np.asarray(self.labels)
        encode_labels(self.labels)  # refuses a table that is not one

    def choose(
        self,
        identifier: Identifier,
        available: np.ndarray,
        rng: np.random.Generator,  # noqa: ARG002 - one signature for every policy
    ) -> int | None:
        candidates = np.asarray(identifier.candidates())
        mask = np.asarray(available, dtype=bool)
        n_objects, n_poses = self.labels.shape
        if candidates.size != n_objects or mask.size != n_poses:
            raise ValueError(
                f"IGPolicy's labels are {n_objects} objects x {n_poses} poses; the identifier "
                f"holds {candidates.size} candidates and the loop offers {mask.size} actions"
            )
        key = (candidates.tobytes(), candidates.dtype.char, mask.tobytes())
        return self._chosen.get(key, lambda: choose_pose_ig(self.labels, candidates, mask))


@dataclass
class RandomPolicy(Memoryless):
    """A uniformly random available action (Algorithm 2; the randomness is the loop's)."""

    def choose(
        self,
        identifier: Identifier,  # noqa: ARG002 - the baseline ignores the belief
        available: np.ndarray,
        rng: np.random.Generator,
    ) -> int | None:
        actions = np.flatnonzero(available)
        return int(rng.choice(actions)) if actions.size else None


@dataclass
class EIGPolicy:
    """The action with the largest expected information gain (optionally per unit cost).

    Parameters
    ----------
    likelihood : ndarray of shape (n_actions, n_hypotheses, n_observations), optional
        The measurement model the expectation is taken under.
    cost : callable, optional
        ``cost(previous_action, action) -> float > 0``; the gain is divided by it.
        It is evaluated once for every pair when the policy is made (:func:`cost_table`).
    labels : ndarray of shape (n_hypotheses, n_actions), optional
        Exact measurements on a label table instead of ``likelihood``
        (:meth:`from_labels`).

    Ties go to the lowest action index. The policy stops (returns None) when no
    available action carries information.
    """

    likelihood: np.ndarray | None = None
    cost: Callable[[int | None, int], float] | None = None
    labels: np.ndarray | None = None
    last: int | None = field(default=None, init=False)
    #: On a label table, the exact gains of each belief met, keyed by its bytes (an
    #: elimination's beliefs are uniform over the few candidate sets it reaches).
    _exact: Kept[np.ndarray] = field(default_factory=Kept, init=False, repr=False, compare=False)

    _gain: InformationGain | None = field(default=None, init=False, repr=False)
    _costs: np.ndarray | None = field(default=None, init=False, repr=False)

    def __post_init__(self) -> None:
        if (self.likelihood is None) == (self.labels is None):
            raise ValueError("EIGPolicy needs exactly one of likelihood and labels")
        if self.labels is not None:
            self.labels = np.asarray(self.labels)
            encode_labels(self.labels)  # refuses a table that is not one
        if self.likelihood is not None:
            self.likelihood = check_likelihood(self.likelihood)
            self._gain = InformationGain(self.likelihood)
        if self.cost is not None:
            n_actions = (
                self.likelihood.shape[0] if self.likelihood is not None else self.labels.shape[1]
            )
            self._costs = cost_table(self.cost, n_actions)

    @classmethod
    def from_labels(cls, labels: npt.ArrayLike, **kwargs: object) -> EIGPolicy:
        """The policy for exact measurements on a label table (no likelihood array needed)."""
        return cls(labels=np.asarray(labels), **kwargs)  # type: ignore[arg-type]

    def reset(self) -> None:
        """Forget the last action (the cost of the first move is ``cost(None, a)``)."""
        self.last = None

    def observe(self, action: int, observation: int) -> None:  # noqa: ARG002
        """Remember the action, which the cost of the next move starts from."""
        self.last = action

    def gains(self, identifier: Identifier) -> np.ndarray:
        """Expected information gain (per unit cost) of every action."""
        if self.labels is not None:
            belief = np.asarray(identifier.belief(), dtype=float)
            labels = self.labels
            kept = self._exact.get(
                belief.tobytes(), lambda: expected_information_gain_exact(belief, labels)
            )
            gain = kept.copy()  # the kept gains are not the caller's to change
        else:
            assert self._gain is not None
            gain = self._gain(identifier.belief())
        if self._costs is not None:
            gain = gain / costs_after(self._costs, self.last)
        return gain

    def choose(
        self,
        identifier: Identifier,
        available: np.ndarray,
        rng: np.random.Generator,  # noqa: ARG002 - one signature for every policy
    ) -> int | None:
        gains = self.gains(identifier)
        check_matching("available", np.size(available), gains.size, "one per action of the policy")
        return first_best(np.where(available, gains, -np.inf), floor=0.0)


@dataclass
class VariancePolicy:
    """The beam paper's eqs. 1-3 on expected readings: largest summed variance over candidates.

    For every action a, with F the (n, N) matrix of the n candidates' expected
    readings at a, mu_i = mean_j F_ij (eq. 1), sigma_i^2 = mean_j (F_ij - mu_i)^2
    (eq. 2, the population variance) and I_a = sum_i sigma_i^2 (eq. 3). As in
    the paper, the action just taken (the current perceived AoA) is excluded.

    Parameters
    ----------
    expected : ndarray of shape (n_hypotheses, n_actions, n_sensors)
        Expected (e.g. min-max normalised) readings of each hypothesis at each action.
    cyclic : bool, default=False
        Whether the actions are angles on a circle (the beams' cumulative AoA
        shifts). Ties then go to the smallest turn forward from the last action
        (the beam paper's "smallest shift"); otherwise to the lowest index.
    stop_when_uninformative : bool, default=False
        Stop (return None) when no allowed action has any variance across the
        candidates. The beam paper's loop (Fig. 2) has no such stop: it glances
        again while more than one class is kept, and then every I_a ties at 0,
        so the tie-break decides (a turn of one step). False is that.
    """

    expected: np.ndarray
    cyclic: bool = False
    stop_when_uninformative: bool = False
    last: int | None = field(default=None, init=False)

    def __post_init__(self) -> None:
        self.expected = check_table("expected", self.expected, ndim=3)

    def reset(self) -> None:
        """Forget the last action."""
        self.last = None

    def observe(self, action: int, observation: int) -> None:  # noqa: ARG002
        """Remember the action: it is excluded from the next choice."""
        self.last = action

    def information(self, identifier: Identifier) -> np.ndarray:
        """I_a (eq. 3) of every action over the identifier's current candidates."""
        mask = np.asarray(identifier.candidates())
        check_matching(
            "the identifier's candidates",
            mask.size,
            self.expected.shape[0],
            "one per hypothesis of expected",
        )
        return self.expected[np.flatnonzero(mask)].var(axis=0).sum(axis=-1)

    def choose(
        self,
        identifier: Identifier,
        available: np.ndarray,
        rng: np.random.Generator,  # noqa: ARG002 - one signature for every policy
    ) -> int | None:
        if np.count_nonzero(identifier.candidates()) < 2:
            return None
        allowed = available.copy()
        check_matching("available", allowed.size, self.expected.shape[1], "one per action")
        if self.last is not None:
            allowed[self.last] = False
        info = np.where(allowed, self.information(identifier), -np.inf)
        order = None
        if self.cyclic and self.last is not None:
            order = (np.arange(info.size) - self.last) % info.size
        return first_best(info, order, floor=0.0 if self.stop_when_uninformative else None)


@dataclass
class StartAt:
    """A policy whose first action is fixed (the first glance at the start pose).

    Every measurement is passed on to the wrapped policy through
    :meth:`observe`, the fixed first one included, so its history is complete.
    """

    policy: Policy
    first: int = 0
    count: int = field(default=0, init=False)

    def __post_init__(self) -> None:
        if not callable(getattr(self.policy, "choose", None)):
            raise TypeError(f"policy must be a policy object; got {self.policy!r}")
        self.first = check_int("first", self.first, low=0)

    def reset(self) -> None:
        """Start again at the fixed first action."""
        self.count = 0
        self.policy.reset()

    def observe(self, action: int, observation: int) -> None:
        """Pass the measurement on to the wrapped policy."""
        self.policy.observe(action, observation)

    def choose(
        self, identifier: Identifier, available: np.ndarray, rng: np.random.Generator
    ) -> int | None:
        self.count += 1
        if self.count == 1:
            return check_index("first", self.first, np.size(available), "the actions")
        return self.policy.choose(identifier, available, rng)
