"""One interface for every strategy: identifiers (what is believed) and policies (where next).

An **identifier** holds a belief over hypotheses (the objects, or the
beam-angle pairs) and updates it from one measurement; it says when to stop
and what the answer is. A **policy** chooses the next action (a pose) from
the identifier's current belief. :func:`run` is the loop every experiment
shares.

The papers' methods are implementations:

* :class:`EliminationIdentifier`: hard elimination of Xia et al. (2021):
  keep the candidates whose label at the grasped pose equals the measured
  cluster; stop at one candidate (or none: "unidentified").
* :class:`IGPolicy`: their Algorithm 1 (largest MIG, then AIG, then order).
* :class:`RandomPolicy`: their Algorithm 2 (a pose not grasped yet).
* :class:`VariancePolicy`: the beam paper's eqs. 1-3: the pose with the
  largest summed variance, across the current candidates, of the expected
  (normalised) readings.

And what neither paper has:

* :class:`BayesIdentifier`: a posterior over hypotheses updated with a
  measurement model P(observation | hypothesis, action) learnt from training
  repeats (Laplace-smoothed counts); it stops when the top posterior reaches a
  confidence level, and answers "unidentified" only when the budget runs out.
* :class:`EIGPolicy`: the action that maximises the expected reduction of the
  posterior's entropy, E_o[H(prior) - H(posterior | o)] = I(H; O | action),
  computed exactly over every possible observation, optionally divided by a
  cost of moving the hand there.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
import numpy.typing as npt
from scipy.special import logsumexp, xlogy

from .information import choose_pose_ig, encode_labels

__all__ = [
    "BayesIdentifier",
    "EIGPolicy",
    "EliminationIdentifier",
    "IGPolicy",
    "Identifier",
    "Observing",
    "Policy",
    "RandomPolicy",
    "Run",
    "StartAt",
    "VariancePolicy",
    "expected_information_gain",
    "expected_information_gain_exact",
    "learn_likelihood",
    "one_hot_likelihood",
    "run",
]


class Identifier(Protocol):
    """What every identifier offers."""

    n_hypotheses: int
    allows_repeats: bool

    def reset(self) -> None:
        """Forget every measurement."""

    def update(self, action: int, observation: int) -> None:
        """Take one measurement into account."""

    def belief(self) -> np.ndarray:
        """Probabilities over hypotheses (sums to 1; uniform over candidates if hard)."""

    def finished(self) -> bool:
        """Whether to stop."""

    def answer(self) -> int | None:
        """The identified hypothesis, or None (unidentified)."""


class Policy(Protocol):
    """What every policy offers."""

    def reset(self) -> None:
        """Forget what the previous identification left (e.g. the last action)."""

    def choose(
        self,
        identifier: Identifier,
        available: np.ndarray,
        rng: np.random.Generator,
    ) -> int | None:
        """The next action among ``available`` (a boolean mask), or None to stop."""


def one_hot_likelihood(labels: npt.ArrayLike) -> np.ndarray:
    """The measurement model of exact measurements: P(c | o, p) = 1 if labels[o, p] == c.

    The observation axis is indexed by the cluster id itself, so the ids must
    be small non-negative integers (renumber others with
    :func:`hapnb.information.encode_labels` and measure the codes).

    Parameters
    ----------
    labels : array-like of shape (n_objects, n_poses)
        Non-negative integer cluster ids.

    Returns
    -------
    ndarray of shape (n_poses, n_objects, n_clusters)

    Raises
    ------
    ValueError
        If an id is negative or not an integer, or the largest id would make
        the array larger than 2**27 cells (1 GiB).
    """
    table = np.asarray(labels)
    if table.ndim != 2 or table.size == 0:
        raise ValueError(f"labels must be a non-empty 2-D table; got shape {table.shape}")
    if not np.issubdtype(table.dtype, np.integer):
        raise ValueError(
            f"one_hot_likelihood needs integer cluster ids; got dtype {table.dtype} "
            "(renumber them with hapnb.information.encode_labels)"
        )
    n_obj, n_pose = table.shape
    if table.min() < 0:
        obj, pose = np.argwhere(table < 0)[0]
        raise ValueError(
            f"cluster id {int(table[obj, pose])} at object row {obj}, pose column {pose} is "
            "negative: ids index the observation axis (renumber with "
            "hapnb.information.encode_labels)"
        )
    n_clusters = int(table.max()) + 1
    if n_pose * n_obj * n_clusters > 2**27:
        raise ValueError(
            f"largest cluster id {n_clusters - 1} would need a {n_pose} x {n_obj} x {n_clusters} "
            "likelihood array; renumber the ids with hapnb.information.encode_labels"
        )
    out = np.zeros((n_pose, n_obj, n_clusters))
    out[np.arange(n_pose)[None, :], np.arange(n_obj)[:, None], table] = 1.0
    return out


def learn_likelihood(observations: np.ndarray, n_clusters: int, alpha: float = 0.5) -> np.ndarray:
    """P(c | o, p) from training repeats, with additive (Laplace/Lidstone) smoothing.

    Parameters
    ----------
    observations : ndarray of shape (n_objects, n_poses, n_repeats)
        Observed cluster of each training repeat.
    n_clusters : int
        Number of possible observations.
    alpha : float, default=0.5
        Pseudo-count added to every (object, pose, cluster) cell.

    Returns
    -------
    ndarray of shape (n_poses, n_objects, n_clusters)
        (count + alpha) / (n_repeats + alpha * n_clusters).
    """
    obs = np.asarray(observations)
    n_obj, n_pose, n_rep = obs.shape
    counts = np.zeros((n_pose, n_obj, n_clusters))
    p_idx = np.broadcast_to(np.arange(n_pose)[None, :, None], obs.shape)
    o_idx = np.broadcast_to(np.arange(n_obj)[:, None, None], obs.shape)
    np.add.at(counts, (p_idx.ravel(), o_idx.ravel(), obs.ravel()), 1.0)
    return (counts + alpha) / (n_rep + alpha * n_clusters)


def expected_information_gain_exact(belief: np.ndarray, labels: np.ndarray) -> np.ndarray:
    """I(H; O | a) for exact measurements: the entropy of the outcome at each pose.

    With P(c | h, a) = 1 for c = labels[h, a], the gain is -sum_c m_c log2 m_c
    with m_c the belief mass of the hypotheses whose label at pose a is c.
    One weighted ``bincount`` over the label matrix: O(n_hypotheses x n_poses).

    Parameters
    ----------
    belief : ndarray of shape (n_hypotheses,)
    labels : ndarray of shape (n_hypotheses, n_poses)
        Cluster ids of any kind :func:`hapnb.information.encode_labels` takes
        (negative or huge ids are renumbered first; only equality matters).

    Returns
    -------
    ndarray of shape (n_poses,)
    """
    labels, n_codes = encode_labels(labels)
    n_poses = labels.shape[1]
    flat = labels + np.arange(n_poses)[None, :] * n_codes
    weights = np.broadcast_to(belief[:, None], labels.shape)
    mass = np.bincount(flat.ravel(), weights=weights.ravel(), minlength=n_poses * n_codes)
    mass = mass.reshape(n_poses, n_codes)
    return -xlogy(mass, mass).sum(axis=1) / np.log(2)


def expected_information_gain(belief: np.ndarray, likelihood: np.ndarray) -> np.ndarray:
    """I(H; O | a) for every action, exactly over all observations.

    Parameters
    ----------
    belief : ndarray of shape (n_hypotheses,)
        Current posterior pi(h).
    likelihood : ndarray of shape (n_actions, n_hypotheses, n_observations)
        P(o | h, a).

    Returns
    -------
    ndarray of shape (n_actions,)
        sum_h sum_o pi(h) P(o|h,a) log2(P(o|h,a) / P(o|a)), with P(o|a) = sum_h pi(h) P(o|h,a):
        the expected drop of the posterior's entropy after the measurement, in bits.
    """
    joint = belief[None, :, None] * likelihood  # (A, H, O)
    marginal = joint.sum(axis=1)  # (A, O)
    h_obs = -xlogy(marginal, marginal).sum(axis=1)
    h_obs_given_h = -(xlogy(likelihood, likelihood) * belief[None, :, None]).sum(axis=(1, 2))
    return (h_obs - h_obs_given_h) / np.log(2)


@dataclass
class EliminationIdentifier:
    """Hard elimination on a label table (Xia et al. 2021)."""

    labels: np.ndarray
    allows_repeats: bool = False
    groups: np.ndarray | None = None
    mask: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        self.labels = np.asarray(self.labels)
        self.n_hypotheses = self.labels.shape[0]
        self.reset()

    def reset(self) -> None:
        self.mask = np.ones(self.n_hypotheses, dtype=bool)

    def update(self, action: int, observation: int) -> None:
        self.mask &= self.labels[:, action] == observation

    def belief(self) -> np.ndarray:
        n = self.mask.sum()
        return self.mask / n if n else np.zeros(self.n_hypotheses)

    def candidates(self) -> np.ndarray:
        return self.mask

    def finished(self) -> bool:
        if self.groups is not None:
            return np.unique(self.groups[self.mask]).size <= 1
        return self.mask.sum() <= 1

    def answer(self) -> int | None:
        rows = np.flatnonzero(self.mask)
        if self.groups is not None:
            return int(rows[0]) if rows.size and np.unique(self.groups[rows]).size == 1 else None
        return int(rows[0]) if rows.size == 1 else None


@dataclass
class BayesIdentifier:
    """A posterior over hypotheses with a learnt measurement model.

    Parameters
    ----------
    likelihood : ndarray of shape (n_actions, n_hypotheses, n_observations)
        P(observation | hypothesis, action).
    confidence : float, default=0.99
        Stop once the top posterior reaches this. The answer is ``None``
        ("unidentified") whenever the budget runs out first, so the level must
        be reachable with the evidence a grasp carries: with Lidstone
        smoothing ``alpha`` over K clusters and n training repeats, one
        observation has a likelihood of at most (n + alpha) / (n + alpha K)
        (about 0.72 for alpha = 0.5, K = 13, n = 15) and a likelihood ratio of at
        most (n + alpha) / alpha against a hypothesis that never showed it.
        On small datasets a lower level or smaller ``alpha`` is needed;
        :meth:`hapnb.descriptions.GraspDescriber.likelihood` and
        :func:`hapnb.descriptions.identify_held_out` choose theirs for that.
    groups : ndarray of shape (n_hypotheses,), optional
        Hypotheses that count as one answer (e.g. symmetric repeats); the
        confidence applies to the summed posterior of a group.
    allows_repeats : bool, default=True
        Whether :func:`run` may choose an action again. Right when every
        measurement is a fresh draw (a new grasp of the object); wrong when a
        repeat re-reads the same recorded grasp (one held-out grasp per pose):
        the same evidence would then be counted twice. Pass ``False`` there.
    """

    likelihood: np.ndarray
    confidence: float = 0.99
    groups: np.ndarray | None = None
    allows_repeats: bool = True
    log_post: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        if not 0 < self.confidence < 1:
            raise ValueError(f"confidence must lie in (0, 1); got {self.confidence}")
        self.n_hypotheses = self.likelihood.shape[1]
        self._log_lik = np.log(self.likelihood)
        if self.groups is None:
            self.groups = np.arange(self.n_hypotheses)
        self.reset()

    def reset(self) -> None:
        self.log_post = np.full(self.n_hypotheses, -np.log(self.n_hypotheses))

    def update(self, action: int, observation: int) -> None:
        self.log_post = self.log_post + self._log_lik[action, :, observation]
        self.log_post -= logsumexp(self.log_post)

    def belief(self) -> np.ndarray:
        return np.exp(self.log_post)

    def candidates(self) -> np.ndarray:
        post = self.belief()
        return post >= 1e-3 * post.max()

    def _group_mass(self) -> tuple[int, float]:
        mass = np.bincount(self.groups, weights=self.belief())
        top = int(np.argmax(mass))
        return top, float(mass[top])

    def finished(self) -> bool:
        return self._group_mass()[1] >= self.confidence

    def answer(self) -> int | None:
        group, mass = self._group_mass()
        if mass < self.confidence:
            return None
        members = np.flatnonzero(self.groups == group)
        return int(members[np.argmax(self.belief()[members])])


@dataclass
class IGPolicy:
    """Algorithm 1 on the label table, over the identifier's current candidates."""

    labels: np.ndarray

    def reset(self) -> None:
        """Nothing to forget: the choice depends on the candidates only."""

    def choose(
        self,
        identifier: Identifier,
        available: np.ndarray,
        rng: np.random.Generator,  # noqa: ARG002 - one signature for every policy
    ) -> int | None:
        return choose_pose_ig(self.labels, identifier.candidates(), available)


@dataclass
class RandomPolicy:
    """A uniformly random available action (Algorithm 2)."""

    def reset(self) -> None:
        """Nothing to forget: the randomness comes from the loop's generator."""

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
    likelihood : ndarray of shape (n_actions, n_hypotheses, n_observations)
        The measurement model the expectation is taken under.
    cost : callable, optional
        ``cost(previous_action, action) -> float > 0``; the gain is divided by it.
    """

    likelihood: np.ndarray | None = None
    cost: Callable[[int | None, int], float] | None = None
    labels: np.ndarray | None = None
    last: int | None = None

    @classmethod
    def from_labels(cls, labels: npt.ArrayLike, **kwargs: object) -> EIGPolicy:
        """The policy for exact measurements on a label table (no likelihood array needed)."""
        return cls(labels=np.asarray(labels), **kwargs)  # type: ignore[arg-type]

    def reset(self) -> None:
        """Forget the last action (the cost of the first move is ``cost(None, a)``)."""
        self.last = None

    def choose(
        self,
        identifier: Identifier,
        available: np.ndarray,
        rng: np.random.Generator,  # noqa: ARG002 - one signature for every policy
    ) -> int | None:
        if self.labels is not None:
            gain = expected_information_gain_exact(identifier.belief(), self.labels)
        else:
            gain = expected_information_gain(identifier.belief(), self.likelihood)
        if self.cost is not None:
            gain = gain / np.array([self.cost(self.last, a) for a in range(gain.size)])
        gain = np.where(available, gain, -np.inf)
        if not np.isfinite(gain).any() or gain.max() <= 1e-12:
            return None
        self.last = int(np.argmax(gain >= gain.max() - 1e-12))
        return self.last


@dataclass
class VariancePolicy:
    """The beam paper's eqs. 1-3 on expected readings: largest summed variance over candidates.

    As in the paper, the action just taken (the current perceived AoA) is
    excluded.

    Parameters
    ----------
    expected : ndarray of shape (n_hypotheses, n_actions, n_sensors)
        Expected (e.g. min-max normalised) readings of each hypothesis at each action.
    """

    expected: np.ndarray
    last: int | None = None

    def reset(self) -> None:
        """Forget the last action."""
        self.last = None

    def choose(
        self,
        identifier: Identifier,
        available: np.ndarray,
        rng: np.random.Generator,  # noqa: ARG002 - one signature for every policy
    ) -> int | None:
        cands = np.flatnonzero(identifier.candidates())
        if cands.size < 2:
            return None
        info = self.expected[cands].var(axis=0).sum(axis=-1)  # (n_actions,)
        allowed = available.copy()
        if self.last is not None:
            allowed[self.last] = False
        info = np.where(allowed, info, -np.inf)
        if not np.isfinite(info).any() or info.max() <= 0:
            return None
        self.last = int(np.argmax(info >= info.max() - 1e-12))
        return self.last


@dataclass
class Observing:
    """An identifier that sees measurements through a lookup table.

    Measurements are indices of raw grasps (e.g. rows of a bank); each
    identifier reads them through its own model: the cluster, the codebook
    code or the forest's votes of that grasp.
    """

    inner: Identifier
    lookup: np.ndarray

    def __getattr__(self, name: str) -> object:
        return getattr(self.inner, name)

    def update(self, action: int, observation: int) -> None:
        self.inner.update(action, int(self.lookup[observation]))


@dataclass
class StartAt:
    """A policy whose first action is fixed (the first glance at the start pose)."""

    policy: Policy
    first: int = 0
    count: int = 0

    def reset(self) -> None:
        """Start again at the fixed first action."""
        self.count = 0
        self.policy.reset()

    def choose(
        self, identifier: Identifier, available: np.ndarray, rng: np.random.Generator
    ) -> int | None:
        self.count += 1
        if self.count == 1:
            return self.first
        return self.policy.choose(identifier, available, rng)


@dataclass(frozen=True)
class Run:
    """One identification through :func:`run`."""

    truth: int
    answer: int | None
    actions: tuple[int, ...]
    observations: tuple[int, ...] = ()

    @property
    def grasps(self) -> int:
        """Number of measurements made."""
        return len(self.actions)


def run(
    identifier: Identifier,
    policy: Policy,
    measure: Callable[[int, int], int],
    truth: int,
    rng: np.random.Generator,
    *,
    n_actions: int,
    budget: int,
) -> Run:
    """The loop shared by every strategy: choose, measure, update, until finished.

    Parameters
    ----------
    identifier, policy
        The strategy.
    measure : callable
        ``measure(truth, action) -> observation``.
    truth : int
        The presented hypothesis (only ``measure`` sees it).
    rng : numpy.random.Generator
        For the policy.
    n_actions : int
        Number of actions.
    budget : int
        Most measurements.

    Returns
    -------
    Run
    """
    identifier.reset()
    policy.reset()
    available = np.ones(n_actions, dtype=bool)
    actions: list[int] = []
    observations: list[int] = []
    while not identifier.finished() and len(actions) < budget:
        action = policy.choose(identifier, available, rng)
        if action is None:
            break
        observation = measure(truth, action)
        identifier.update(action, observation)
        actions.append(action)
        observations.append(observation)
        if not identifier.allows_repeats:
            available[action] = False
    answer = identifier.answer() if identifier.finished() else None
    return Run(truth, answer, tuple(actions), tuple(observations))
