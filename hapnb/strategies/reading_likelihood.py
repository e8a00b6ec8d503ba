"""A measurement model over the whole reading vector: p(readings | class) from practice grasps.

A *class* is what a grasp shows (an object at a pose, a beam at an AoA). Every candidate
model lives in one space, the readings *whitened* by the pooled within-class covariance
(the classes' own spread, pooled over every class, so a direction in which repeats of one
class scatter counts less than one in which classes differ), and every candidate is a
density there:

* ``"gaussian"``: a Gaussian per class with the pooled covariance (linear discriminant
  analysis's model);
* ``"student-t"``: a multivariate Student t per class with the pooled covariance as its
  covariance and ``nu`` degrees of freedom: heavier tails, so one odd grasp is not fatal;
* ``"class-gaussian"``: a Gaussian per class whose covariance is its own, shrunk towards the
  pooled one by ``shrink`` (regularised quadratic discriminant analysis);
* ``"kernel"``: a kernel density per class, a Gaussian kernel of width ``bandwidth`` (in
  pooled standard deviations) at each practice grasp.

:func:`fit_reading_likelihood` chooses among them (and their parameters) by the mean
log-likelihood of held-out practice grasps: the grasps of every class are split into folds,
every candidate is fitted (whitening included) on all folds but one and scored on the one
left out, and the best mean over folds wins. Nothing about identification is looked at.
"""

from __future__ import annotations

import copy
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt
import pandas as pd
from scipy.linalg import solve_triangular
from scipy.special import gammaln, logsumexp

from hapnb.checks import check_int, check_number, check_table, show

__all__ = [
    "CANDIDATES",
    "SPREADS",
    "Candidate",
    "ReadingLikelihood",
    "fit_reading_likelihood",
    "held_out_class_log_loss",
    "held_out_log_likelihood",
]


_FAMILIES = ("gaussian", "student-t", "class-gaussian", "kernel")


@dataclass(frozen=True)
class Candidate:
    """One candidate model: a family and its one parameter (NaN for none)."""

    family: str
    parameter: float = float("nan")

    def __post_init__(self) -> None:
        if self.family not in _FAMILIES:
            raise ValueError(f"unknown candidate {self!r}; families: {_FAMILIES}")
        if self.family == "gaussian":
            if not (isinstance(self.parameter, float) and np.isnan(self.parameter)):
                raise ValueError(f"gaussian takes no parameter; got {show(self.parameter)}")
            return
        low, high = {"student-t": (2.0, None), "class-gaussian": (0.0, 1.0), "kernel": (0.0, None)}[
            self.family
        ]
        what = {
            "student-t": "degrees of freedom nu (> 2: a finite covariance)",
            "class-gaussian": "a shrinkage in (0, 1]",
            "kernel": "a bandwidth > 0",
        }[self.family]
        try:
            check_number(
                f"{self.family}'s parameter", self.parameter, low=low, high=high, low_open=True
            )
        except (TypeError, ValueError) as err:
            raise type(err)(f"{self.family} needs {what}: {err}") from None
        object.__setattr__(self, "parameter", float(self.parameter))

    @property
    def name(self) -> str:
        """``family`` with its parameter, e.g. ``"kernel(0.5)"``."""
        return self.family if np.isnan(self.parameter) else f"{self.family}({self.parameter:g})"


#: The candidates :func:`fit_reading_likelihood` tries. The grids were set before any
#: model was fitted to simulated grasps: degrees of freedom from nearly Cauchy to nearly
#: Gaussian, shrinkages across (0, 1), kernel widths from a fifth of a pooled standard
#: deviation to one.
CANDIDATES: tuple[Candidate, ...] = (
    Candidate("gaussian"),
    *(Candidate("student-t", nu) for nu in (3.0, 5.0, 10.0, 30.0)),
    *(Candidate("class-gaussian", s) for s in (0.1, 0.3, 0.6)),
    *(Candidate("kernel", h) for h in (0.2, 0.35, 0.5, 0.7, 1.0)),
)

#: Ridge added to the pooled covariance, relative to its mean variance, so that a
#: direction without within-class spread does not divide by zero (a numerical guard).
_RIDGE = 1e-6
_CHUNK = 2**22  # cells of a (readings x classes x points) block of the kernel density


@dataclass
class ReadingLikelihood:
    """p(readings | class) of one candidate family, fitted on practice grasps.

    Build it with :meth:`fit` (or choose one with :func:`fit_reading_likelihood`).

    Attributes
    ----------
    candidate : Candidate
        The family and its parameter.
    n_classes_ : int
    mean_ : ndarray of shape (n_features,)
        Centre of the whitening.
    transform_ : ndarray of shape (n_features, n_features)
        The whitening: z = (x - mean_) @ transform_ has the pooled within-class covariance I.
    log_det_ : float
        log |det transform_|: log p(x) = log p(z) + log_det_.
    centres_ : ndarray of shape (n_classes, n_features)
        Class means in z.
    spread_ : float
        Every class's density widened about its centre by this factor (1: as fitted):
        p(z | c) = spread^-k p_fit(mu_c + (z - mu_c) / spread | c), still a density
        (:meth:`widened`; :func:`fit_reading_likelihood` chooses it).
    """

    candidate: Candidate
    n_classes_: int = field(init=False)
    mean_: np.ndarray = field(init=False, repr=False)
    transform_: np.ndarray = field(init=False, repr=False)
    log_det_: float = field(init=False)
    centres_: np.ndarray = field(init=False, repr=False)
    spread_: float | np.ndarray = field(init=False, default=1.0)
    _points: list = field(init=False, repr=False, default_factory=list)
    _chol: np.ndarray | None = field(init=False, repr=False, default=None)
    _chol_logdet: np.ndarray | None = field(init=False, repr=False, default=None)

    def fit(
        self, readings: npt.ArrayLike, classes: npt.ArrayLike, n_classes: int | None = None
    ) -> ReadingLikelihood:
        """Fit on practice grasps (checked as :func:`fit_reading_likelihood` checks them).

        Parameters
        ----------
        readings : array-like of shape (n_grasps, n_features)
        classes : array-like of int, shape (n_grasps,)
            The class of each grasp, in 0 .. n_classes - 1; every class at least 2 grasps.
        n_classes : int, optional
            ``max(classes) + 1`` by default.
        """
        x, y, n_classes = _check_inputs(readings, classes, n_classes)
        return self._fit(x, y, n_classes)

    def _fit(self, x: np.ndarray, y: np.ndarray, n_classes: int) -> ReadingLikelihood:
        """:meth:`fit` on checked inputs (a held-out fold may leave a class one grasp)."""
        family, p = self.candidate.family, self.candidate.parameter
        self.n_classes_ = n_classes
        count = np.bincount(y, minlength=n_classes).astype(float)
        sums = np.zeros((n_classes, x.shape[1]))
        np.add.at(sums, y, x)
        means = sums / count[:, None]
        resid = x - means[y]
        pooled = resid.T @ resid / (len(x) - n_classes)
        pooled += _RIDGE * max(float(np.trace(pooled)) / len(pooled), 1e-300) * np.eye(len(pooled))
        evals, evecs = np.linalg.eigh(pooled)
        self.transform_ = evecs / np.sqrt(evals)
        self.log_det_ = float(-0.5 * np.log(evals).sum())
        self.mean_ = x.mean(axis=0)
        z = self.whiten(x)
        self.centres_ = (means - self.mean_) @ self.transform_
        order = np.argsort(y, kind="stable")
        bounds = np.cumsum(count.astype(int))[:-1]
        self._points = np.split(z[order], bounds)
        if family == "class-gaussian":
            k = z.shape[1]
            chol = np.empty((n_classes, k, k))
            for c, pts in enumerate(self._points):
                own = np.cov(pts, rowvar=False, ddof=1).reshape(k, k)
                chol[c] = np.linalg.cholesky((1.0 - p) * own + p * np.eye(k))
            self._chol = chol
            self._chol_logdet = np.log(np.diagonal(chol, axis1=1, axis2=2)).sum(axis=1)
        if family == "kernel" and len({len(q) for q in self._points}) == 1:
            self._points = np.stack(self._points)  # (n_classes, n_per_class, k)
        return self

    def whiten(self, readings: npt.ArrayLike) -> np.ndarray:
        """Readings in the whitened space, shape (n, n_features)."""
        return (np.asarray(readings, dtype=float) - self.mean_) @ self.transform_

    def _check_fitted(self) -> None:
        if not hasattr(self, "centres_"):
            raise ValueError(
                f"this ReadingLikelihood ({self.candidate.name}) is not fitted: call fit() "
                "or fit_reading_likelihood() first"
            )

    def check_readings(self, readings: npt.ArrayLike, name: str = "readings") -> np.ndarray:
        """``readings`` as a finite (n, n_features) array of this model's features.

        A single reading vector (n_features,) becomes one row.
        """
        self._check_fitted()
        try:
            x = np.asarray(readings, dtype=float)
        except (TypeError, ValueError):
            raise TypeError(
                f"{name} must be numbers (n, n_features); got {show(readings)}"
            ) from None
        x = check_table(name, x.reshape(1, -1) if x.ndim == 1 else x, ndim=2)
        if x.shape[1] != self.mean_.size:
            raise ValueError(
                f"{name} have {x.shape[1]} features; the model was fitted on {self.mean_.size}"
            )
        return x

    def check_classes(self, classes: npt.ArrayLike, name: str = "classes") -> np.ndarray:
        """``classes`` as a 1-D integer array of this model's classes (0 .. n_classes - 1)."""
        self._check_fitted()
        cls = np.asarray(classes)
        if cls.ndim != 1 or not (np.issubdtype(cls.dtype, np.integer) or cls.size == 0):
            raise ValueError(
                f"{name} must be a 1-D array of integer class ids; got {show(classes)}"
            )
        if cls.size and (cls.min() < 0 or cls.max() >= self.n_classes_):
            bad = int(cls[(cls < 0) | (cls >= self.n_classes_)][0])
            raise ValueError(
                f"{name} holds class {bad}; the model knows classes 0..{self.n_classes_ - 1}"
            )
        return cls

    def log_density(
        self, readings: npt.ArrayLike, classes: npt.ArrayLike | None = None
    ) -> np.ndarray:
        """log p(readings | class) in the readings' own units.

        Parameters
        ----------
        readings : array-like of shape (n, n_features) or (n_features,)
        classes : array-like of int, optional
            The classes to score against; all by default.

        Returns
        -------
        ndarray of shape (n, n_classes scored)
        """
        x = self.check_readings(readings)
        cls = np.arange(self.n_classes_) if classes is None else self.check_classes(classes)
        return self.log_density_z(self.whiten(x), cls) + self.log_det_

    def log_density_z(self, z: np.ndarray, classes: np.ndarray) -> np.ndarray:
        """log p(z | class) in the whitened space, shape (len(z), len(classes)).

        Private in spirit: ``z`` must already be whitened (:meth:`whiten`).
        """
        family, p = self.candidate.family, self.candidate.parameter
        k = z.shape[1]
        if family in ("gaussian", "student-t"):
            mu = self.centres_[classes]
            d2 = (z * z).sum(1)[:, None] - 2 * z @ mu.T + (mu * mu).sum(1)[None, :]
            return self._pooled(np.maximum(d2, 0.0), k, self.spreads(classes)[None, :])
        if family == "class-gaussian":
            assert self._chol is not None
            assert self._chol_logdet is not None
            out = np.empty((len(z), len(classes)))
            spread = self.spreads(classes)
            for j, c in enumerate(classes):
                u = solve_triangular(self._chol[c], (z - self.centres_[c]).T, lower=True)
                u /= spread[j]
                out[:, j] = (
                    -0.5 * (u * u).sum(0)
                    - self._chol_logdet[c]
                    - k * np.log(spread[j])
                    - 0.5 * k * np.log(2 * np.pi)
                )
            return out
        return self._kernel_log_density(z, classes, p * self.spreads(classes))

    def spreads(self, classes: np.ndarray) -> np.ndarray:
        """The spread of each of ``classes`` (see ``spread_``)."""
        return np.broadcast_to(np.asarray(self.spread_, dtype=float), (self.n_classes_,))[classes]

    def _pooled(self, d2: np.ndarray, k: int, spread: np.ndarray) -> np.ndarray:
        """log density of the pooled families at squared whitened distances ``d2``."""
        s2 = spread**2
        if self.candidate.family == "gaussian":
            return -0.5 * d2 / s2 - 0.5 * k * np.log(2 * np.pi * s2)
        # Covariance spread^2 I: scale (nu - 2) / nu spread^2 I, so the squared Mahalanobis
        # distance is d2 nu / ((nu - 2) spread^2).
        nu = self.candidate.parameter
        return (
            gammaln((nu + k) / 2)
            - gammaln(nu / 2)
            - 0.5 * k * np.log((nu - 2) * np.pi * s2)
            - 0.5 * (nu + k) * np.log1p(d2 / ((nu - 2) * s2))
        )

    def widened(self, spread: float | npt.ArrayLike) -> ReadingLikelihood:
        """A copy whose class densities are widened about their centres by ``spread``.

        ``spread`` is one factor for every class, or one per class (n_classes,).
        """
        self._check_fitted()
        try:
            new = np.asarray(spread, dtype=float)
        except (TypeError, ValueError):
            raise TypeError(f"spread must be a number or numbers; got {show(spread)}") from None
        if new.ndim > 1 or (new.ndim == 1 and new.shape != (self.n_classes_,)):
            raise ValueError(f"spread must be a number or one per class ({self.n_classes_})")
        if not (new > 0).all():
            raise ValueError(f"spread must be > 0; got {spread!r}")
        out = copy.copy(self)
        factor = np.broadcast_to(new, (self.n_classes_,)) / self.spreads(np.arange(self.n_classes_))
        out.spread_ = float(new) if new.ndim == 0 else new.copy()
        if self.candidate.family == "kernel":
            # A kernel density widened about mu_c is the kernel density of the points moved
            # away from mu_c by the factor, with the kernel widened by it (see spread_).
            if isinstance(self._points, np.ndarray):
                c = self.centres_[:, None, :]
                out._points = c + factor[:, None, None] * (self._points - c)
            else:
                out._points = [
                    m + f * (q - m)
                    for m, f, q in zip(self.centres_, factor, self._points, strict=True)
                ]
        return out

    def log_density_own(self, z: np.ndarray, classes: np.ndarray) -> np.ndarray:
        """log p(z_i | classes[i]) of each whitened row against its own class only: (n,)."""
        family = self.candidate.family
        k = z.shape[1]
        if family in ("gaussian", "student-t"):
            return self._pooled(
                ((z - self.centres_[classes]) ** 2).sum(1), k, self.spreads(classes)
            )
        out = np.empty(len(z))
        for c in np.unique(classes):
            rows = classes == c
            out[rows] = self.log_density_z(z[rows], np.array([c]))[:, 0]
        return out

    def _kernel_log_density(self, z: np.ndarray, classes: np.ndarray, h: np.ndarray) -> np.ndarray:
        k = z.shape[1]
        norm = -0.5 * k * np.log(2 * np.pi * h * h)  # (m,)
        out = np.empty((len(z), len(classes)))
        if isinstance(self._points, np.ndarray):
            pts_all = self._points
            n_pts = pts_all.shape[1]
            step = max(1, _CHUNK // max(1, len(classes) * n_pts * k))
            pts = pts_all[classes]  # (m, n_pts, k)
            sq = (pts * pts).sum(-1)  # (m, n_pts)
            for start in range(0, len(z), step):
                zz = z[start : start + step]
                d2 = (zz * zz).sum(1)[:, None, None] - 2 * np.einsum("nk,mpk->nmp", zz, pts) + sq
                d2 = np.maximum(d2, 0.0)
                out[start : start + step] = (
                    logsumexp(-0.5 * d2 / (h * h)[None, :, None], axis=2) - np.log(n_pts) + norm
                )
            return out
        for j, c in enumerate(classes):
            pts = self._points[c]
            d2 = ((z[:, None, :] - pts[None, :, :]) ** 2).sum(-1)
            out[:, j] = logsumexp(-0.5 * d2 / (h[j] * h[j]), axis=1) - np.log(len(pts)) + norm[j]
        return out

    def sample_z(self, n: int, rng: np.random.Generator, classes: np.ndarray) -> np.ndarray:
        """``n`` draws of the model for each class, in the whitened space: (len(classes), n, k)."""
        family, p = self.candidate.family, self.candidate.parameter
        k = self.centres_.shape[1]
        eps = rng.standard_normal((len(classes), n, k))
        s = self.spreads(classes)[:, None, None]
        if family == "gaussian":
            return self.centres_[classes][:, None, :] + s * eps
        if family == "student-t":
            w = rng.chisquare(p, size=(len(classes), n, 1)) / p
            return self.centres_[classes][:, None, :] + s * eps * np.sqrt((p - 2) / p / w)
        if family == "class-gaussian":
            assert self._chol is not None
            return self.centres_[classes][:, None, :] + s * np.einsum(
                "cij,cnj->cni", self._chol[classes], eps
            )
        out = np.empty((len(classes), n, k))
        for j, c in enumerate(classes):
            pts = self._points[c]  # already moved out by the spread
            out[j] = pts[rng.integers(len(pts), size=n)] + p * s[j] * eps[j]
        return out


def _check_inputs(
    readings: npt.ArrayLike, classes: npt.ArrayLike, n_classes: int | None
) -> tuple[np.ndarray, np.ndarray, int]:
    try:
        x = np.asarray(readings, dtype=float)
    except (TypeError, ValueError):
        raise TypeError("readings must be numeric (n_grasps, n_features)") from None
    if x.ndim != 2 or x.shape[0] == 0 or x.shape[1] == 0:
        raise ValueError(
            f"readings must be a non-empty (n_grasps, n_features) array; got {x.shape}"
        )
    if not np.isfinite(x).all():
        row = int(np.argwhere(~np.isfinite(x))[0, 0])
        raise ValueError(f"readings hold a missing or infinite value (grasp {row})")
    y = np.asarray(classes)
    if y.shape != (len(x),):
        raise ValueError(f"classes must have one entry per grasp ({len(x)}); got shape {y.shape}")
    if not np.issubdtype(y.dtype, np.integer) or (y.size and y.min() < 0):
        raise ValueError("classes must be non-negative integer class ids")
    n = int(y.max()) + 1 if n_classes is None else check_int("n_classes", n_classes, low=1)
    if y.max() >= n:
        raise ValueError(f"n_classes must be above every class id ({int(y.max())}); got {n}")
    count = np.bincount(y, minlength=n)
    if count.min() < 2:
        raise ValueError(
            f"class {int(np.argmin(count))} has {int(count.min())} practice grasp(s); "
            "every class needs at least 2"
        )
    if len(x) - n < x.shape[1]:
        raise ValueError(
            f"{len(x)} grasps of {n} classes leave {len(x) - n} degrees of freedom for a pooled "
            f"covariance of {x.shape[1]} features; more practice grasps are needed"
        )
    return x, y, int(n)


def _check_candidate(candidate: object) -> Candidate:
    if not isinstance(candidate, Candidate):
        raise TypeError(
            f"candidate must be a Candidate (e.g. Candidate('kernel', 0.5)); got {show(candidate)}"
        )
    return candidate


def _check_spreads(spreads: object) -> list[float]:
    if isinstance(spreads, str) or not isinstance(spreads, Sequence | np.ndarray):
        raise TypeError(f"spreads must be a sequence of numbers; got {show(spreads)}")
    if len(spreads) == 0:
        raise ValueError("spreads is empty; give at least one spread (1: the density as fitted)")
    return [check_number(f"spreads[{i}]", v, low=0, low_open=True) for i, v in enumerate(spreads)]


def _folds(classes: np.ndarray, n_folds: int) -> np.ndarray:
    """Fold of each grasp: its rank among its class's grasps, modulo ``n_folds``."""
    order = np.argsort(classes, kind="stable")
    rank = np.empty(len(classes), dtype=int)
    sorted_cls = classes[order]
    starts = np.searchsorted(sorted_cls, sorted_cls, side="left")
    rank[order] = np.arange(len(classes)) - starts
    return rank % n_folds


def held_out_log_likelihood(
    readings: npt.ArrayLike,
    classes: npt.ArrayLike,
    candidate: Candidate,
    *,
    n_classes: int | None = None,
    n_folds: int = 5,
) -> float:
    """Mean log p(held-out grasp | its class) of one candidate over ``n_folds`` folds.

    Fold f holds out the grasps whose rank within their class is f modulo ``n_folds``
    (no more folds than the fewest grasps of a class, so every class keeps a grasp in
    every training part); the model, whitening included, is fitted on the other folds.
    """
    x, y, n = _check_inputs(readings, classes, n_classes)
    candidate = _check_candidate(candidate)
    n_folds = check_int("n_folds", n_folds, low=2)
    fold = _folds(y, min(n_folds, int(np.bincount(y, minlength=n).min())))
    total = 0.0
    for f in np.unique(fold):
        train, test = fold != f, fold == f
        part = ReadingLikelihood(candidate)
        in_train = np.bincount(y[train], minlength=n)
        if int(train.sum()) - n < x.shape[1] or in_train.min() < 1:
            raise ValueError(
                f"held-out scoring leaves {int(train.sum())} training grasps of {n} classes: "
                f"too few for a pooled covariance of {x.shape[1]} features (more grasps needed)"
            )
        if in_train.min() < 2 and candidate.family == "class-gaussian":
            return float("-inf")  # a class covariance needs two grasps
        part._fit(x[train], y[train], n)
        ll = part.log_density_own(part.whiten(x[test]), y[test])
        total += float(ll.sum() + part.log_det_ * ll.size)
    return total / len(x)


#: Spreads :func:`fit_reading_likelihood` tries (1: the density as fitted). Set before any
#: identification with a widened model was run, up to 4; 6 and 8 were added when the beams'
#: training grasps chose 4, the grid's end (a calibration of the grid, by the practice
#: grasps' own criterion).
SPREADS: tuple[float, ...] = (1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 6.0, 8.0)


def held_out_class_log_loss(
    readings: npt.ArrayLike,
    classes: npt.ArrayLike,
    candidate: Candidate,
    rivals: npt.ArrayLike,
    *,
    groups: npt.ArrayLike | None = None,
    spreads: Sequence[float] = SPREADS,
    n_classes: int | None = None,
    n_folds: int = 5,
) -> np.ndarray:
    """Mean -log posterior of each held-out grasp's answer group, at every spread.

    The posterior is over the grasp's *rivals* (the classes it could be confused with: the
    other objects at its pose), uniform before the grasp, from one grasp; the folds are
    those of :func:`held_out_log_likelihood`.

    Returns
    -------
    ndarray of shape (len(spreads), n_rival_groups)
        Column g: the mean over the held-out grasps of the g-th rival group (in sorted
        order of ``rivals``' values).
    """
    x, y, n = _check_inputs(readings, classes, n_classes)
    candidate = _check_candidate(candidate)
    n_folds = check_int("n_folds", n_folds, low=2)
    spreads = _check_spreads(spreads)
    riv = np.asarray(rivals)
    grp = np.arange(n) if groups is None else np.asarray(groups)
    if riv.shape != (n,) or grp.shape != (n,):
        raise ValueError(f"rivals and groups must have one entry per class ({n})")
    fold = _folds(y, min(n_folds, int(np.bincount(y, minlength=n).min())))
    names, riv_index = np.unique(riv, return_inverse=True)
    loss = np.zeros((len(spreads), names.size))
    for f in np.unique(fold):
        train, test = fold != f, fold == f
        part = ReadingLikelihood(candidate)._fit(x[train], y[train], n)
        z, yt = part.whiten(x[test]), y[test]
        for i, spread in enumerate(spreads):
            wide = part.widened(spread)
            for g in np.unique(riv_index[yt]):
                members = np.flatnonzero(riv_index == g)
                rows = riv_index[yt] == g
                ll = wide.log_density_z(z[rows], members)
                post = ll - logsumexp(ll, axis=1, keepdims=True)
                same = grp[members][None, :] == grp[yt[rows]][:, None]
                loss[i, g] -= logsumexp(np.where(same, post, -np.inf), axis=1).sum()
    count = np.bincount(riv_index[y], minlength=names.size)
    return loss / np.maximum(count, 1)


def fit_reading_likelihood(
    readings: npt.ArrayLike,
    classes: npt.ArrayLike,
    *,
    n_classes: int | None = None,
    candidates: Sequence[Candidate] = CANDIDATES,
    n_folds: int = 5,
    rivals: npt.ArrayLike | None = None,
    groups: npt.ArrayLike | None = None,
    spreads: Sequence[float] = SPREADS,
) -> tuple[ReadingLikelihood, pd.DataFrame]:
    """The candidate of highest held-out log-likelihood, refitted on every practice grasp.

    With ``rivals``, the chosen model is then *widened* (:meth:`ReadingLikelihood.widened`),
    each group of rivals (the objects at one pose) by the spread of lowest held-out log-loss
    of the answer a single grasp of that group gives (:func:`held_out_class_log_loss`): a
    density can fit held-out grasps well on average and still state ratios between classes
    surer than they are, the more so at some poses than at others, and a policy that seeks
    the poses the model thinks most telling finds those first; the spreads are chosen on the
    practice grasps alone, as the model is.

    Parameters
    ----------
    readings : array-like of shape (n_grasps, n_features)
        The practice grasps' readings (e.g. min-max normalised sensor columns).
    classes : array-like of int, shape (n_grasps,)
        The class of each grasp (0 .. n_classes - 1), every class with at least 2 grasps.
    n_classes : int, optional
        Number of classes; ``max(classes) + 1`` by default.
    candidates : sequence of Candidate, default=CANDIDATES
        The models tried; the first of equal scores wins.
    n_folds : int, default=5
        Folds of the held-out score (fewer if a class has fewer grasps).
    rivals : array-like of shape (n_classes,), optional
        Classes with equal entries compete for a grasp (the objects at one pose); without
        it the model is not widened.
    groups : array-like of shape (n_classes,), optional
        Classes with equal entries are one answer (symmetric repeats).
    spreads : sequence of float, default=SPREADS
        The spreads tried.

    Returns
    -------
    model : ReadingLikelihood
    scores : DataFrame
        ``model``, ``family``, ``parameter``, ``held_out_log_likelihood`` (nats per grasp)
        and ``chosen`` for every candidate; with ``rivals``, one row per spread of the chosen
        model follows, with ``spread`` and ``held_out_class_log_loss`` (nats per grasp).

    Raises
    ------
    ValueError
        Naming the bad argument: readings not a finite 2-D array, a class with fewer than
        2 grasps, too few grasps for a pooled covariance, an unknown family.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> x = np.r_[rng.normal(0, 1, (40, 2)), rng.normal(3, 1, (40, 2))]
    >>> y = np.repeat([0, 1], 40)
    >>> model, scores = fit_reading_likelihood(x, y, candidates=[Candidate("gaussian")])
    >>> model.log_density([[0.0, 0.0]]).argmax()
    np.int64(0)
    """
    x, y, n = _check_inputs(readings, classes, n_classes)
    n_folds = check_int("n_folds", n_folds, low=2)
    if isinstance(candidates, str | Candidate) or not isinstance(candidates, Sequence | tuple):
        raise TypeError(f"candidates must be a sequence of Candidate; got {show(candidates)}")
    cands = [_check_candidate(c) for c in candidates]
    if not cands:
        raise ValueError("candidates is empty")
    if rivals is not None:
        spreads = _check_spreads(spreads)
    # One candidate leaves nothing to choose: it is not scored (NaN).
    scores = (
        [held_out_log_likelihood(x, y, c, n_classes=n, n_folds=n_folds) for c in cands]
        if len(cands) > 1
        else [float("nan")]
    )
    best = int(np.argmax(scores)) if len(cands) > 1 else 0
    table = pd.DataFrame(
        {
            "model": [c.name for c in cands],
            "family": [c.family for c in cands],
            "parameter": [c.parameter for c in cands],
            "held_out_log_likelihood": scores,
            "chosen": [i == best for i in range(len(cands))],
        }
    )
    table["spread"] = np.nan
    model = ReadingLikelihood(cands[best])._fit(x, y, n)
    if rivals is None:
        return model, table
    loss = held_out_class_log_loss(
        x, y, cands[best], rivals, groups=groups, spreads=spreads, n_classes=n, n_folds=n_folds
    )
    # One spread per rival group (each pose's objects), each by its own held-out grasps.
    pick = np.argmin(loss, axis=0)
    if len(spreads) > 1 and (pick == len(spreads) - 1).any() and max(spreads) == spreads[-1]:
        warnings.warn(
            f"fit_reading_likelihood chose the largest spread tried ({spreads[-1]:g}) for "
            f"{int((pick == len(spreads) - 1).sum())} rival group(s); a larger one may fit "
            "better: widen the grid",
            stacklevel=2,
        )
    names, riv_index = np.unique(np.asarray(rivals), return_inverse=True)
    rows = pd.DataFrame(
        {
            "model": cands[best].name,
            "family": cands[best].family,
            "parameter": cands[best].parameter,
            "rival_group": np.repeat(names, len(spreads)),
            "spread": np.tile(spreads, names.size),
            "held_out_class_log_loss": loss.T.ravel(),
            "chosen": (np.arange(len(spreads))[None, :] == pick[:, None]).ravel(),
        }
    )
    per_class = np.asarray(spreads)[pick][riv_index]
    widened = model.widened(per_class if names.size > 1 else float(per_class[0]))
    return widened, pd.concat([table, rows], ignore_index=True)
