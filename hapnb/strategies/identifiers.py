"""Identifiers: hard elimination (Xia et al. 2021) and a Bayesian posterior.

* :class:`EliminationIdentifier`: keep the candidates whose label at the
  grasped pose equals the measured cluster; stop at one candidate (or none:
  "unidentified").
* :class:`BayesIdentifier`: a posterior over hypotheses updated with a
  measurement model P(observation | hypothesis, action) learnt from training
  repeats (Laplace-smoothed counts); it stops when the top posterior reaches a
  confidence level, and answers "unidentified" only when the budget runs out.
* :class:`Observing`: an identifier reading raw grasps through a lookup table.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from hapnb.checks import check_index, check_likelihood, check_matching, check_number
from hapnb.strategies.gains import encode_labels
from hapnb.strategies.protocols import Identifier

__all__ = [
    "BayesIdentifier",
    "EliminationIdentifier",
    "Observing",
    "PosteriorStop",
    "log_normalised",
]


def check_groups(groups: object, n_hypotheses: int) -> np.ndarray | None:
    """``groups`` as a 1-D array of non-negative integers, one per hypothesis (or None)."""
    if groups is None:
        return None
    g = np.asarray(groups)
    if g.ndim != 1 or not np.issubdtype(g.dtype, np.integer):
        raise ValueError(
            f"groups must be a 1-D array of integer group ids; got dtype {g.dtype}, shape {g.shape}"
        )
    check_matching("groups", g.size, n_hypotheses, "one group id per hypothesis")
    if (g < 0).any():
        raise ValueError(f"groups must be non-negative group ids; got {int(g.min())}")
    return g


def log_normalised(log_p: np.ndarray, axis: int = -1) -> np.ndarray:
    """``log_p`` shifted so that ``exp`` of it sums to 1 along ``axis`` (a log-sum-exp).

    The largest entry is taken out before exponentiating, so nothing overflows;
    ``-inf`` entries stay ``-inf``.
    """
    log_p = np.asarray(log_p)
    top = log_p.max(axis=axis, keepdims=True)
    return log_p - (top + np.log(np.exp(log_p - top).sum(axis=axis, keepdims=True)))


@dataclass
class EliminationIdentifier:
    """Hard elimination on a label table (Xia et al. 2021)."""

    labels: np.ndarray
    allows_repeats: bool = False
    groups: np.ndarray | None = None
    mask: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        self.labels = np.asarray(self.labels)
        if self.labels.ndim != 2 or self.labels.size == 0:
            raise ValueError(
                f"labels must be a non-empty 2-D (hypotheses x actions) table; "
                f"got shape {self.labels.shape}"
            )
        encode_labels(self.labels)  # refuses a missing (NaN or None) label: it would match nothing
        self.n_hypotheses = self.labels.shape[0]
        self.groups = check_groups(self.groups, self.n_hypotheses)
        self.reset()

    def reset(self) -> None:
        self.mask = np.ones(self.n_hypotheses, dtype=bool)

    def update(self, action: int, observation: int) -> None:
        check_index("action", action, self.labels.shape[1], "the label table's poses")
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


class PosteriorStop:
    """The stopping rule and answer of every posterior identifier (one place).

    The class using it keeps ``log_post`` (log posterior over hypotheses), ``groups``
    (answer group of each hypothesis) and ``confidence``: it stops once the summed
    posterior of one group reaches ``confidence`` and answers that group's most probable
    member; otherwise the answer is ``None``.
    """

    log_post: np.ndarray
    groups: np.ndarray | None
    confidence: float
    n_hypotheses: int
    #: The ``log_post`` array the kept posterior was computed from, and that posterior
    #: (:meth:`_posterior`); class defaults until the first read, set per instance after.
    _posterior_of: np.ndarray | None = None
    _posterior_value: np.ndarray | None = None

    def reset(self) -> None:
        """Forget every measurement: a uniform prior."""
        self.log_post = np.full(self.n_hypotheses, -np.log(self.n_hypotheses))

    def belief(self) -> np.ndarray:
        """The posterior (a new array)."""
        return np.exp(self.log_post)

    def _posterior(self) -> np.ndarray:
        """The posterior, computed once per ``log_post`` (which every update replaces).

        For the stopping rule's own reads (a loop step asks for it three times); not to be
        changed by the caller.
        """
        if self._posterior_of is not self.log_post or self._posterior_value is None:
            self._posterior_value = np.exp(self.log_post)
            self._posterior_of = self.log_post
        return self._posterior_value

    def candidates(self) -> np.ndarray:
        """Hypotheses within a factor 1000 of the most probable."""
        post = self._posterior()
        return post >= 1e-3 * post.max()

    def _group_mass(self) -> tuple[int, float]:
        mass = np.bincount(self.groups, weights=self._posterior())
        top = int(mass.argmax())
        return top, float(mass[top])

    def finished(self) -> bool:
        """Whether one group's posterior has reached ``confidence``."""
        return self._group_mass()[1] >= self.confidence

    def answer(self) -> int | None:
        """The most probable member of the group at ``confidence``, or None."""
        group, mass = self._group_mass()
        if mass < self.confidence:
            return None
        members = np.flatnonzero(self.groups == group)
        return int(members[np.argmax(self._posterior()[members])])


@dataclass
class BayesIdentifier(PosteriorStop):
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
        :meth:`hapnb.strategies.descriptions.GraspDescriber.likelihood` and
        :func:`hapnb.strategies.descriptions.identify_held_out` choose theirs for that.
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
        self.confidence = check_number(
            "confidence", self.confidence, low=0, high=1, low_open=True, high_open=True
        )
        self.likelihood = check_likelihood(self.likelihood)
        self.n_hypotheses = self.likelihood.shape[1]
        with np.errstate(divide="ignore"):  # an impossible observation has log P = -inf
            self._log_lik = np.log(self.likelihood)
        self.groups = check_groups(self.groups, self.n_hypotheses)
        if self.groups is None:
            self.groups = np.arange(self.n_hypotheses)
        self.reset()

    def update(self, action: int, observation: int) -> None:
        n_actions, _, n_observations = self._log_lik.shape
        check_index("action", action, n_actions, "the likelihood's actions")
        check_index("observation", observation, n_observations, "the likelihood's observations")
        self.log_post = log_normalised(self.log_post + self._log_lik[action, :, observation])


@dataclass
class Observing:
    """An identifier that sees measurements through a lookup table.

    Measurements are indices of raw grasps (e.g. rows of a bank); each
    identifier reads them through its own model: the cluster, the codebook
    code or the forest's votes of that grasp (a 1-D ``lookup``), or the grasp's
    reading vector (a 2-D ``lookup``, one row per grasp).
    """

    inner: Identifier
    lookup: np.ndarray

    def __getattr__(self, name: str) -> object:
        return getattr(self.inner, name)

    def update(self, action: int, observation: int) -> None:
        # A 1-D lookup gives a code or cluster; a 2-D one a reading vector (its row).
        value = self.lookup[observation]
        self.inner.update(action, int(value) if np.ndim(value) == 0 else value)
