"""Identify from the readings themselves: a posterior over whole grasps, and EIG over them.

* :class:`ReadingIdentifier`: the posterior over hypotheses updated with
  p(readings | class) of a :class:`~hapnb.strategies.reading_likelihood.ReadingLikelihood`,
  where hypothesis h shows class ``class_of[h, a]`` after action a. Its observation is a
  grasp's reading vector, not a symbol; it stops as
  :class:`~hapnb.strategies.identifiers.BayesIdentifier` does
  (:class:`~hapnb.strategies.identifiers.PosteriorStop`).
* :class:`ReadingGain`: the expected information gain of every action,
  EIG(a) = I(H; X_a) = sum_h pi_h E_{x ~ p(x | h, a)}[log p(x | h, a) - log sum_h' pi_h' p(x | h', a)],
  by Monte Carlo over draws of the model itself (``n_samples`` per class, drawn once when
  it is made), vectorised over actions, hypotheses and draws.
* :class:`ReadingEIGPolicy`: the action of largest EIG.

**The error of the Monte Carlo EIG.** Two parts, both stated by :meth:`ReadingGain.gains`:

1. *Sampling.* With m draws per hypothesis the estimate is sum_h pi_h mean_r g_{h,r}; its
   standard error is ``se = sqrt(sum_h pi_h^2 var_r(g_{h,r}) / m)``. The estimate lies
   within ``3 se`` of the model's exact EIG with probability about 0.997 (the central
   limit theorem over the draws); :attr:`ReadingGain.Z` is that 3.
2. *Truncation.* Hypotheses of the belief's smallest entries, holding together at most
   ``tail`` of it, are left out and the rest renormalised. Writing pi as the mixture
   (1 - d) pi' + d pi'' of the kept and the dropped part (d <= tail) and Z for which part
   h is in, I(H; X) = I(Z; X) + I(H; X | Z), so
   -d I(pi') <= I(pi) - I(pi') <= d log n + h2(d), with h2 the binary entropy:
   at most ``tail * log(n_hypotheses) + h2(tail)`` nats (2e-5 for tail = 1e-6 and 324
   hypotheses).
3. *Rounding.* The log-densities are kept and combined in float32 (half the memory of
   float64 to gather and exponentiate, a quarter of the time of float64's ``exp``): each is
   stored within eps = 2^-24 of its magnitude, and the log of a sum of k float32 terms
   (pairwise) is within (log2 k + 4) eps, so every term ``log p(x | h) - log sum_h' ...``
   is within ``2 eps (2 L + log2 k + 4)`` nats of its float64 value, with L the largest
   finite |log-density| of the table (twice the bound, for the float32 ``exp`` and ``log``).

:meth:`ReadingGain.gains` returns ``se * Z`` plus the truncation and rounding bounds.

Every decision's work is bounded: when the kept hypotheses k over the a actions would need
more than ``max_cells`` = a k^2 m log-densities, fewer draws are used (the error above then
grows, and is stated).
"""

from __future__ import annotations

import inspect
from dataclasses import dataclass, field, fields

import numpy as np
import numpy.typing as npt
from scipy.special import xlogy

from hapnb.checks import check_count, check_distribution, check_index, check_int, check_number
from hapnb.strategies.identifiers import PosteriorStop, check_groups, log_normalised
from hapnb.strategies.protocols import Identifier, Memoryless, Observation
from hapnb.strategies.reading_likelihood import (
    CANDIDATES,
    SPREADS,
    ReadingLikelihood,
    fit_reading_likelihood,
)
from hapnb.strategies.ties import first_best

#: The type the Monte Carlo EIG's log-density table is kept and combined in
#: (:class:`ReadingGain`): half the memory of float64 to gather and exponentiate.
_TABLE_DTYPE = np.float32

__all__ = [
    "ReadingEIGPolicy",
    "ReadingGain",
    "ReadingIdentifier",
    "class_table",
    "reading_settings",
]


def class_table(n_hypotheses: int, n_actions: int) -> np.ndarray:
    """``class_of`` when every (hypothesis, action) is its own class: h * n_actions + a.

    The objects' case: an object at a pose. (On the beams a hypothesis at a shift shows
    another start's class: :attr:`hapnb.beams.method.BeamProblem.shifted`.)
    """
    n_hypotheses = check_count("n_hypotheses", n_hypotheses)
    n_actions = check_count("n_actions", n_actions)
    return np.arange(n_hypotheses * n_actions).reshape(n_hypotheses, n_actions)


def _check_class_of(class_of: npt.ArrayLike, n_classes: int) -> np.ndarray:
    table = np.asarray(class_of)
    if table.ndim != 2 or table.size == 0 or not np.issubdtype(table.dtype, np.integer):
        raise ValueError(
            f"class_of must be a non-empty (n_hypotheses, n_actions) integer table; "
            f"got shape {table.shape}, dtype {table.dtype}"
        )
    if table.min() < 0 or table.max() >= n_classes:
        raise ValueError(f"class_of holds a class outside the model's 0..{n_classes - 1}")
    return table


def _check_model(model: object) -> ReadingLikelihood:
    if not isinstance(model, ReadingLikelihood) or not hasattr(model, "centres_"):
        raise TypeError(
            "model must be a fitted ReadingLikelihood "
            f"(hapnb.strategies.reading_likelihood.fit_reading_likelihood); got {type(model).__name__}"
        )
    return model


@dataclass
class ReadingIdentifier(PosteriorStop):
    """A posterior over hypotheses from whole reading vectors.

    Parameters
    ----------
    model : ReadingLikelihood
        p(readings | class), fitted on practice grasps.
    class_of : ndarray of int, shape (n_hypotheses, n_actions)
        The class hypothesis h shows after action a.
    confidence : float, default=0.99
        Stop once one answer group's posterior reaches this.
    groups : ndarray of shape (n_hypotheses,), optional
        Hypotheses that count as one answer.
    allows_repeats : bool, default=True
        As for :class:`~hapnb.strategies.identifiers.BayesIdentifier`: False when a repeat
        would re-read a recorded grasp.
    """

    model: ReadingLikelihood
    class_of: np.ndarray
    confidence: float = 0.99
    groups: np.ndarray | None = None
    allows_repeats: bool = True
    log_post: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self.model = _check_model(self.model)
        self.class_of = _check_class_of(self.class_of, self.model.n_classes_)
        self.confidence = check_number(
            "confidence", self.confidence, low=0, high=1, low_open=True, high_open=True
        )
        self.n_hypotheses = self.class_of.shape[0]
        self.groups = check_groups(self.groups, self.n_hypotheses)
        if self.groups is None:
            self.groups = np.arange(self.n_hypotheses)
        self.reset()

    def update(self, action: int, observation: Observation) -> None:
        """Multiply in p(readings | class_of[h, action]) for every hypothesis h."""
        action = check_index("action", action, self.class_of.shape[1], "class_of's actions")
        x = self.model.check_readings(observation, "observation")
        if len(x) != 1:
            raise ValueError(f"observation must be one reading vector; got {len(x)} rows")
        ll = self.model.log_density(x, self.class_of[:, action])[0]
        self.log_post = log_normalised(self.log_post + ll)


@dataclass
class ReadingGain:
    """Monte Carlo EIG of every action under a reading model (see the module docstring).

    Parameters
    ----------
    model : ReadingLikelihood
    class_of : ndarray of int, shape (n_hypotheses, n_actions)
    n_samples : int, default=32
        Draws of the model per class, made once here.
    seed : int, default=0
        Seed of the draws.
    tail : float, default=1e-6
        Belief mass of the least likely hypotheses left out of each decision.
    max_cells : int, default=2_000_000
        Most log-densities gathered per decision (fewer draws are used beyond it).
    """

    model: ReadingLikelihood
    class_of: np.ndarray
    n_samples: int = 32
    seed: int = 0
    tail: float = 1e-6
    max_cells: int = 2_000_000
    #: Multiple of the standard error stated as the sampling error (about 99.7 %).
    Z = 3.0

    def __post_init__(self) -> None:
        self.model = _check_model(self.model)
        self.class_of = _check_class_of(self.class_of, self.model.n_classes_)
        self.n_samples = check_int("n_samples", self.n_samples, low=2)
        self.max_cells = check_int("max_cells", self.max_cells, low=2)
        self.seed = check_int("seed", self.seed, low=0)
        self.tail = check_number("tail", self.tail, low=0, high=0.5, high_open=True)
        self._memo: dict[bytes, tuple[np.ndarray, np.ndarray]] = {}
        rng = np.random.default_rng(self.seed)
        # The classes seen at each action, as one "rival set" per distinct set of classes:
        # table[s][i, r, j] = log p(draw r of class i of set s | class j of set s).
        sets: dict[tuple, int] = {}
        members: list[np.ndarray] = []
        set_of = np.empty(self.class_of.shape[1], dtype=int)
        for a in range(self.class_of.shape[1]):
            key = tuple(np.unique(self.class_of[:, a]))
            if key not in sets:
                sets[key] = len(members)
                members.append(np.array(key))
            set_of[a] = sets[key]
        width = max(len(m) for m in members)
        draws = self.model.sample_z(
            self.n_samples, rng, np.unique(np.concatenate(members))
        )  # one draw set per class
        drawn_classes = np.unique(np.concatenate(members))
        where = {int(c): i for i, c in enumerate(drawn_classes)}
        table = np.full((len(members), width, self.n_samples, width), -np.inf)
        for s, cls in enumerate(members):
            z = draws[[where[int(c)] for c in cls]].reshape(-1, draws.shape[-1])
            ll = self.model.log_density_z(z, cls).reshape(len(cls), self.n_samples, len(cls))
            table[s, : len(cls), :, : len(cls)] = ll
        self._table = table.astype(_TABLE_DTYPE)
        finite = np.isfinite(table)
        self._largest = float(np.abs(table[finite]).max()) if finite.any() else 0.0
        self._set_of = set_of
        pos = np.empty_like(self.class_of)
        for a in range(self.class_of.shape[1]):
            cls = members[set_of[a]]
            pos[:, a] = np.searchsorted(cls, self.class_of[:, a])
        self._pos = pos.T  # (n_actions, n_hypotheses)
        # Small problems (the objects) keep the table in hypothesis order, every action's
        # own: nothing to gather while every hypothesis is kept.
        n_act, n_hyp = self._pos.shape
        self._by_hypothesis = None
        if n_act * n_hyp * n_hyp * self.n_samples <= 4 * self.max_cells:
            self._by_hypothesis = self._gather(np.arange(n_hyp), self.n_samples)

    def _gather(self, keep: np.ndarray, m: int) -> np.ndarray:
        """log p(draw r of kept hypothesis i at action a | kept hypothesis j): (A, k, m, k)."""
        if self._by_hypothesis is not None:
            t = self._by_hypothesis
            if keep.size < t.shape[1]:
                t = t[:, keep][:, :, :, keep]
            return t[:, :, :m]
        pos = self._pos[:, keep]
        # Action by action, rows then columns (two plain takes: a third of the time of one
        # four-index gather).
        out = np.empty((pos.shape[0], keep.size, m, keep.size), dtype=self._table.dtype)
        for a, s in enumerate(self._set_of):
            np.take(self._table[s, pos[a], :m], pos[a], axis=2, out=out[a])
        return out

    def kept(self, belief: np.ndarray) -> np.ndarray:
        """Hypotheses kept: all but the smallest entries holding at most ``tail`` of the belief."""
        order = np.argsort(belief)
        dropped = np.cumsum(belief[order]) <= self.tail
        keep = np.ones(belief.size, dtype=bool)
        keep[order[dropped]] = False
        return np.flatnonzero(keep)

    def gains(self, belief: npt.ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """EIG of every action (nats) and its stated error (see the module docstring).

        Returns
        -------
        gain : ndarray of shape (n_actions,)
        error : ndarray of shape (n_actions,)
            ``Z`` standard errors of the draws plus the truncation bound.
        """
        pi = check_distribution("belief", belief, self.class_of.shape[0], "one per hypothesis")
        key = pi.tobytes()
        if key in self._memo:  # every identification's first decision is at the same prior
            return self._memo[key]
        result = self._gains(pi)
        if len(self._memo) < 4:
            self._memo[key] = result
        return result

    def _gains(self, pi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        keep = self.kept(pi)
        w = pi[keep] / pi[keep].sum()
        dropped = float(1.0 - pi[keep].sum())
        n_act, k = self._pos.shape[0], keep.size
        m = int(min(self.n_samples, max(2, self.max_cells // max(1, n_act * k * k))))
        g = self._gather(keep, m)  # (A, k, m, k)
        own = np.diagonal(g, axis1=1, axis2=3).transpose(0, 2, 1)  # (A, k, m): log p(r | h)
        # log sum_j w_j p(r | j), in place on one (A, k, m, k) array of _TABLE_DTYPE.
        shifted = g + np.log(w).astype(g.dtype)
        top = shifted.max(axis=3, keepdims=True)
        shifted -= top
        np.exp(shifted, out=shifted)
        mix = top[..., 0] + np.log(shifted.sum(axis=3))
        inf = (own - mix).astype(float)  # (A, k, m)
        gain = (w[None, :] * inf.mean(axis=2)).sum(axis=1)
        se = np.sqrt((w[None, :] ** 2 * inf.var(axis=2, ddof=1)).sum(axis=1) / m)
        d = min(dropped, 0.5)
        bound = d * np.log(pi.size) - xlogy(d, d) - xlogy(1 - d, 1 - d) if d > 0 else 0.0
        eps = float(np.finfo(_TABLE_DTYPE).eps) / 2  # float32's unit roundoff, 2^-24
        rounding = 2 * eps * (2 * self._largest + np.log2(max(k, 1)) + 4)
        return gain, self.Z * se + bound + rounding


@dataclass
class ReadingEIGPolicy(Memoryless):
    """The action of largest Monte Carlo EIG (:class:`ReadingGain`) under the identifier's belief.

    Ties go to the lowest action; the policy stops (None) when no available action's
    estimated gain is positive.
    """

    gain: ReadingGain

    def __post_init__(self) -> None:
        if not isinstance(self.gain, ReadingGain):
            raise TypeError(
                f"gain must be a ReadingGain (model, class_of); got {type(self.gain).__name__}"
            )

    def gains(self, identifier: Identifier) -> np.ndarray:
        """Estimated EIG of every action."""
        return self.gain.gains(identifier.belief())[0]

    def choose(
        self,
        identifier: Identifier,
        available: np.ndarray,
        rng: np.random.Generator,  # noqa: ARG002 - one signature for every policy
    ) -> int | None:
        return first_best(np.where(available, self.gains(identifier), -np.inf), floor=0.0)


def reading_settings() -> dict[str, float]:
    """The reading identifier's fixed settings, for a report to print.

    ``n_candidates`` (models tried), ``n_folds`` (of the held-out scores), ``largest_spread``
    (of the widening grid), and :class:`ReadingGain`'s defaults ``n_samples``, ``tail`` and
    ``z`` (standard errors stated).
    """
    defaults = {f.name: f.default for f in fields(ReadingGain)}
    return {
        "n_candidates": len(CANDIDATES),
        "n_folds": inspect.signature(fit_reading_likelihood).parameters["n_folds"].default,
        "largest_spread": max(SPREADS),
        "n_samples": defaults["n_samples"],
        "tail": defaults["tail"],
        "z": ReadingGain.Z,
    }
