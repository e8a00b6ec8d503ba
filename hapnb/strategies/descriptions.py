"""From raw grasp measurements to object descriptions (Xia et al. 2021, section 2.1).

:class:`GraspDescriber` is a scikit-learn-style estimator that does the
paper's three steps on a grasp table (:mod:`hapnb.io.schema`):

1. **Min-max normalisation** (section 2.1.1) of every sensor column, fitted on
   the dataset and applied unchanged to later grasps
   (:class:`sklearn.preprocessing.MinMaxScaler`). A column that never changes
   in the dataset carries no information and would divide by zero: it is left
   out of the features and listed in ``constant_columns_``. So is, by
   default, a column that the repeats show to be mostly noise: one whose
   repeat-to-repeat variance (within each object and pose) is more than
   ``max_noise_share`` of its total variance: min-max scaling stretches every
   column to the full [0, 1] range, so a column whose readings vary more
   between repeats than between objects and poses would weigh its repeat noise
   as much as a real difference. Such a column need not be one the dataset
   never presses: on the simulated dataset several left-out sensors are
   pressed in noise-free grasps (notebook 05 writes the counts to
   ``sim_table1_summary.json``). The drop is a **deviation** from the paper,
   which normalises every column with plain min-max; ``max_noise_share=None``
   keeps every non-constant column, as the paper does.
2. **K-means** (section 2.1.2) over all normalised grasps of all poses of all
   objects, with K chosen by the elbow method made deterministic by
   :func:`elbow_k`: the corner of the inertia curve's lower convex hull where
   the inertia lost per added cluster falls by the largest factor. The rule
   is local, so the K it picks does not move with ``k_range``'s upper end
   (the "kneedle" rule used before joined the curve's two ends with a chord,
   and its K grew with the largest K tried: on synthetic grasps with 53
   clusters known in advance it gave 17-30 with K tried to 80 and 39-55 with
   K tried to 150). By default the curve is searched coarse to fine (about a
   dozen K spread geometrically over ``k_range``, then the gaps on both sides
   of the current elbow halved until its neighbours are adjacent K, one
   K-means start per K); ``elbow_search="full"`` fits every K with ``n_init``
   starts. The K tried are kept in ``inertia_curve_``.
3. **Object descriptions** (section 2.1.3): for each (object, pose) the
   cluster most of its repeats fall into. Every (object, pose) whose repeats
   fall into more than one cluster is listed in ``split_poses_`` (the paper
   assumes this never happens) and every group of objects left with the same
   description in ``duplicate_descriptions_`` (they cannot be told apart).

Cluster ids are made canonical: numbered 0, 1, ... in order of first
appearance along the sorted objects, poses and trials, so that the descriptions
do not depend on the arbitrary labels K-means returns nor on the row order.
The columns of ``descriptions_`` (and the likelihood's pose axis) keep the
order in which the poses first appear in the table, which for a table from
:func:`hapnb.io.grasp_tables.load_grasp_table` is the file's order.

From descriptions to identification: :meth:`GraspDescriber.likelihood` turns
the training grasps' clusters into the measurement model of
:class:`hapnb.strategies.identifiers.BayesIdentifier`, and :func:`identify_held_out` and
:func:`identify_object` identify objects from new grasps by name, with hard
elimination and the IG pose choice (Algorithm 1) or the Bayesian posterior
with the EIG pose choice.
"""

from __future__ import annotations

import numbers
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import numpy.typing as npt
import pandas as pd
from scipy.special import entr
from sklearn.base import BaseEstimator, ClusterMixin, TransformerMixin, clone
from sklearn.cluster import KMeans
from sklearn.preprocessing import MinMaxScaler
from sklearn.utils.validation import check_is_fitted
from tqdm.auto import tqdm

from hapnb.checks import check_number
from hapnb.io.grasp_tables import (
    held_out_trials,
    leave_one_trial_out,
    split_last_trial,
    split_trials,
)
from hapnb.io.schema import _show, validate_grasp_frame
from hapnb.stats import mean_interval, wilson_interval
from hapnb.strategies.gains import pose_gain_summary
from hapnb.strategies.identifiers import BayesIdentifier, EliminationIdentifier
from hapnb.strategies.likelihood import learn_likelihood
from hapnb.strategies.loop import run
from hapnb.strategies.policies import EIGPolicy, IGPolicy
from hapnb.strategies.reading_identifier import (
    ReadingEIGPolicy,
    ReadingGain,
    ReadingIdentifier,
    class_table,
)
from hapnb.strategies.reading_likelihood import fit_reading_likelihood
from hapnb.strategies.ties import first_best

__all__ = [
    "DEFAULT_CONFIDENCE",
    "DEFAULT_K_RANGE",
    "STRATEGIES",
    "GraspDescriber",
    "diagnostics",
    "elbow_k",
    "held_out_identification",
    "identify_held_out",
    "identify_object",
    "summarise_identification",
]

#: The K the elbow method tries by default, smallest and largest (notebook 06's
#: ``k_max = 0`` means this range too).
DEFAULT_K_RANGE = (2, 80)

#: The identification strategies of :func:`identify_held_out` and :func:`identify_object`.
STRATEGIES = ("elimination+ig", "bayes+eig", "readings+eig")
Strategy = Literal["elimination+ig", "bayes+eig", "readings+eig"]

#: Posterior level at which the Bayesian identification stops (a choice, see
#: :func:`identify_held_out`; :class:`~hapnb.strategies.identifiers.BayesIdentifier` itself defaults to 0.99).
DEFAULT_CONFIDENCE = 0.95


def elbow_k(ks: Sequence[int], inertias: Sequence[float]) -> int:
    """The elbow of an inertia curve, by a fixed rule that does not depend on the range tried.

    The rule looks at the curve's lower convex hull: the convex, decreasing
    polyline through the lowest points (a K-means fit stuck in a poor local
    optimum lies above it and is passed over). At each corner of the hull the
    inertia falls faster before it than after it; the elbow is the corner
    where the slope (inertia lost per added cluster) falls by the largest
    factor, slope before over slope after. Where the curve reaches its floor
    (a slope of zero after a corner) that factor is infinite. Ties go to the
    smallest K; a curve with no corner (a straight or flat line) gives the
    smallest K tried.

    The rule is local: a corner's factor depends only on the two hull segments
    that meet there, so trying more K past the elbow does not move it. It
    replaces the "kneedle" rule (the point farthest below the chord joining
    the curve's two ends), whose chord and so whose answer move with the
    largest K tried (see tests/test_descriptions.py, the known-answer tests).

    Parameters
    ----------
    ks : sequence of int
        Increasing numbers of clusters tried (at least 3); they need not be
        consecutive (the slopes are per cluster added).
    inertias : sequence of float
        K-means inertia (within-cluster sum of squares) at each K.

    Returns
    -------
    int
        The chosen K.

    Raises
    ------
    ValueError
        If fewer than three K were tried, the sequences differ in length or
        the K do not increase.

    Examples
    --------
    >>> elbow_k([1, 2, 3, 4, 5], [100.0, 20.0, 10.0, 8.0, 7.0])
    2
    """
    k = np.asarray(ks, dtype=float)
    y = np.asarray(inertias, dtype=float)
    if k.shape != y.shape or k.ndim != 1 or k.size < 3:
        raise ValueError(
            f"elbow_k needs at least 3 (K, inertia) pairs of equal length; got {k.size}, {y.size}"
        )
    if not (np.diff(k) > 0).all():
        raise ValueError(f"elbow_k needs increasing K; got {list(ks)}")
    hull = _lower_hull(k, y)
    if len(hull) < 3:
        return int(k[0])
    hk, hy = k[hull], y[hull]
    slopes = -np.diff(hy) / np.diff(hk)  # inertia lost per added cluster, decreasing
    before, after = slopes[:-1], slopes[1:]
    scale = max(float(np.abs(y).max()), 1e-300)
    floor = 1e-12 * scale
    ratio = np.where(
        after > floor,
        before / np.maximum(after, floor),
        np.where(before > floor, np.inf, 1.0),
    )
    floor_reached = np.isinf(ratio)
    if floor_reached.any():
        return int(hk[1:-1][np.flatnonzero(floor_reached)[0]])
    return int(hk[1:-1][first_best(ratio)])


def _lower_hull(k: np.ndarray, y: np.ndarray) -> list[int]:
    """Indices of the lower convex hull of the points (k, y), k increasing (monotone chain)."""
    hull: list[int] = []
    for i in range(k.size):
        while len(hull) >= 2:
            a, b = hull[-2], hull[-1]
            # Drop b if it lies on or above the segment a -> i.
            cross = (k[b] - k[a]) * (y[i] - y[a]) - (y[b] - y[a]) * (k[i] - k[a])
            if cross <= 0:
                hull.pop()
            else:
                break
        hull.append(i)
    return hull


def _canonical(labels: np.ndarray, order: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Renumber labels 0, 1, ... by first appearance along ``order`` (row indices).

    Returns the new labels and the old-to-new map.
    """
    ordered = labels[order]
    _, first = np.unique(ordered, return_index=True)
    order = ordered[np.sort(first)]
    mapping = np.empty(labels.max() + 1, dtype=int)
    mapping[order] = np.arange(order.size)
    return mapping[labels], mapping


class GraspDescriber(ClusterMixin, TransformerMixin, BaseEstimator):
    """Min-max normalisation, K-means grasp clusters and object descriptions.

    Parameters
    ----------
    n_clusters : int or "elbow", default="elbow"
        K, or ``"elbow"`` to choose it with :func:`elbow_k` over ``k_range``.
    k_range : (int, int), default=(2, 80)
        Smallest and largest K tried by the elbow method (capped at the number
        of distinct grasps). The range must reach past the elbow; how far
        past does not move it (see the module notes).
    elbow_search : {"coarse-to-fine", "full"}, default="coarse-to-fine"
        How the inertia curve is sampled: a geometric grid, then the gaps
        either side of its elbow halved down to adjacent K, with one K-means
        start per K; or every K in ``k_range`` with
        ``n_init`` starts (the slower search of earlier versions). The final
        K-means always uses ``n_init`` starts.
    sensor_columns : sequence of str, optional
        Sensor columns of the grasp tables; by default every column but
        ``object``, ``pose``, ``trial``, ``height`` and ``angle``.
    unique_descriptions : bool, default=False
        After the elbow, raise K one step at a time (up to ``k_range[1]``)
        until no two objects share a description: the paper's premise that
        every object in the set is distinguishable. ``elbow_k_`` keeps the
        elbow's own K.
    max_noise_share : float or None, default=0.5
        Leave out columns whose within-(object, pose) variance exceeds this
        share of their total variance; ``None`` keeps them all. A deviation
        from the paper's plain min-max normalisation.
    n_init : int, default=4
        K-means restarts of the final fit (and per K with ``elbow_search="full"``).
    random_state : int, default=0
        Seed of K-means (0 .. 2**32 - 1).
    progress : bool, default=True
        Show a progress bar over the K tried.

    Attributes
    ----------
    feature_columns_ : list of str
        Sensor columns used as features.
    constant_columns_ : list of str
        Sensor columns left out because they never change in the dataset.
    noise_columns_ : list of str
        Sensor columns left out because the repeats show them to be mostly noise.
    noise_share_ : Series
        Within-(object, pose) share of each sensor column's variance.
    scaler_ : MinMaxScaler
        The fitted normalisation.
    inertia_curve_ : DataFrame
        ``k`` and ``inertia`` of every K tried (empty if K was given).
    n_clusters_ : int
        The K used.
    elbow_k_ : int or None
        The K the elbow method chose (None if K was given).
    kmeans_ : KMeans
        The fitted K-means.
    labels_ : ndarray of shape (n_grasps,)
        Canonical cluster of every grasp of the dataset.
    descriptions_ : DataFrame of shape (n_objects, n_poses)
        The object descriptions (Table 1): majority cluster per (object, pose).
    split_poses_ : DataFrame
        One row per (object, pose) whose repeats fall into more than one
        cluster: ``object``, ``pose``, ``clusters`` (dict cluster -> count),
        ``majority_share``.
    duplicate_descriptions_ : list of list
        Groups of objects with equal descriptions.

    Examples
    --------
    >>> from hapnb.sim import simulate_grasps
    >>> grasps = simulate_grasps("xia2021-objects", "reflex-takktile", objects=[1, 3, 11],
    ...                          repeats=2)
    >>> describer = GraspDescriber(n_clusters=6, progress=False).fit(grasps)
    >>> describer.descriptions_.shape
    (3, 16)
    """

    def __init__(
        self,
        *,
        n_clusters: int | str = "elbow",
        k_range: tuple[int, int] = DEFAULT_K_RANGE,
        elbow_search: str = "coarse-to-fine",
        sensor_columns: Sequence[str] | None = None,
        unique_descriptions: bool = False,
        max_noise_share: float | None = 0.5,
        n_init: int = 4,
        random_state: int = 0,
        progress: bool = True,
    ) -> None:
        self.n_clusters = n_clusters
        self.k_range = k_range
        self.elbow_search = elbow_search
        self.sensor_columns = sensor_columns
        self.unique_descriptions = unique_descriptions
        self.max_noise_share = max_noise_share
        self.n_init = n_init
        self.random_state = random_state
        self.progress = progress

    def fit(self, X: pd.DataFrame, y: Any = None) -> GraspDescriber:  # noqa: ARG002
        """Fit normalisation, clusters and descriptions on a grasp table.

        Parameters
        ----------
        X : DataFrame
            A grasp table (:mod:`hapnb.io.schema`) with repeats.
        y : ignored

        Returns
        -------
        self
        """
        if not isinstance(X, pd.DataFrame):
            raise TypeError(f"fit needs a grasp table (DataFrame); got {type(X).__name__}")
        self._check_params()
        sensors = validate_grasp_frame(X, sensor_columns=self.sensor_columns)
        values = X[sensors].to_numpy(dtype=float)
        constant = np.ptp(values, axis=0) == 0
        total = values.var(axis=0)
        within = (
            (X[sensors].astype(float) - X.groupby(["object", "pose"])[sensors].transform("mean"))
            .to_numpy()
            .var(axis=0)
        )
        share = np.divide(within, total, out=np.zeros_like(total), where=total > 0)
        self.noise_share_ = pd.Series(share, index=sensors)
        noisy = ~constant & (
            share > self.max_noise_share
            if self.max_noise_share is not None
            else np.zeros_like(constant)
        )
        self.constant_columns_ = [c for c, k in zip(sensors, constant, strict=True) if k]
        self.noise_columns_ = [c for c, k in zip(sensors, noisy, strict=True) if k]
        keep = ~constant & ~noisy
        self.feature_columns_ = [c for c, k in zip(sensors, keep, strict=True) if k]
        if not self.feature_columns_:
            raise ValueError(
                "no informative sensor column: every one is constant or mostly noise "
                f"(constant: {self.constant_columns_}, noise: {self.noise_columns_})"
            )
        self.scaler_ = MinMaxScaler().fit(values[:, keep])
        features = self.scaler_.transform(values[:, keep])
        n_distinct = np.unique(np.round(features, 12), axis=0).shape[0]
        self.inertia_curve_ = pd.DataFrame(
            {"k": pd.Series(dtype=int), "inertia": pd.Series(dtype=float)}
        )
        if self.n_clusters == "elbow":
            lo, hi = self.k_range
            hi = min(hi, n_distinct)
            if hi - lo < 2:
                raise ValueError(
                    f"the elbow method needs at least 3 values of K; k_range {self.k_range} "
                    f"with {n_distinct} distinct grasps leaves {max(hi - lo + 1, 0)}"
                )
            curve = self._inertia_curve(features, lo, hi)
            self.inertia_curve_ = pd.DataFrame({"k": list(curve), "inertia": list(curve.values())})
            self.n_clusters_ = self.elbow_k_ = elbow_k(list(curve), list(curve.values()))
        else:
            self.elbow_k_ = None
            k = int(self.n_clusters)
            if not 1 <= k <= n_distinct:
                raise ValueError(
                    f"n_clusters must lie in 1..{n_distinct} (distinct grasps); got {k}"
                )
            self.n_clusters_ = k
        k_max = min(self.k_range[1], n_distinct)
        # Canonical ids follow the sorted (object, pose, trial) order, not the row order,
        # so they do not depend on how the rows are shuffled; the columns of
        # descriptions_ keep the order in which the poses first appear.
        self._poses = list(pd.unique(X["pose"]))
        self._train_keys = X[["object", "pose"]].reset_index(drop=True)
        self._train_features = features
        keys = X[["object", "pose", "trial"]].reset_index(drop=True)
        try:
            row_order = keys.sort_values(["object", "pose", "trial"], kind="stable").index
        except TypeError as err:
            raise ValueError(
                "object, pose and trial values must each be of one sortable kind "
                "(e.g. all numbers or all strings)"
            ) from err
        row_order = row_order.to_numpy()
        while True:
            self.kmeans_ = self._kmeans(self.n_clusters_).fit(features)
            self.labels_, self._label_map = _canonical(self.kmeans_.labels_, row_order)
            self._describe(X)
            if not (
                self.unique_descriptions
                and self.duplicate_descriptions_
                and self.n_clusters_ < k_max
            ):
                return self
            self.n_clusters_ += 1

    def _kmeans(self, k: int, n_init: int | None = None) -> KMeans:
        return KMeans(
            n_clusters=k,
            n_init=self.n_init if n_init is None else n_init,
            random_state=self.random_state,
        )

    def _check_params(self) -> None:
        k = self.n_clusters
        if not (
            k == "elbow" or (isinstance(k, numbers.Integral) and not isinstance(k, bool) and k >= 1)
        ):
            raise ValueError(f'n_clusters must be "elbow" or an integer >= 1; got {k!r}')
        kr = self.k_range
        if (
            not isinstance(kr, tuple | list)
            or len(kr) != 2
            or not all(isinstance(v, numbers.Integral) and not isinstance(v, bool) for v in kr)
            or not 1 <= kr[0] < kr[1]
        ):
            raise ValueError(f"k_range must be two integers (lo, hi) with 1 <= lo < hi; got {kr!r}")
        if self.elbow_search not in ("coarse-to-fine", "full"):
            raise ValueError(
                f'elbow_search must be "coarse-to-fine" or "full"; got {self.elbow_search!r}'
            )
        n = self.n_init
        if isinstance(n, bool) or not isinstance(n, numbers.Integral) or n < 1:
            raise ValueError(f"n_init must be an integer >= 1; got {n!r}")
        r = self.random_state
        if isinstance(r, bool) or not isinstance(r, numbers.Integral) or not 0 <= r < 2**32:
            raise ValueError(f"random_state must be an integer in 0 .. 2**32 - 1; got {r!r}")
        m = self.max_noise_share
        if m is not None and (
            isinstance(m, bool) or not isinstance(m, numbers.Real) or not 0 < m <= 1
        ):
            raise ValueError(f"max_noise_share must be None or a number in (0, 1]; got {m!r}")
        if isinstance(self.sensor_columns, str):
            raise TypeError(
                f"sensor_columns must be a list of column names, not the string "
                f"{self.sensor_columns!r}"
            )

    def _inertia_curve(self, features: np.ndarray, lo: int, hi: int) -> dict[int, float]:
        """Inertia at the K the elbow search samples, by K (sorted)."""
        if self.elbow_search == "full":
            ks = list(range(lo, hi + 1))
            return {
                k: self._kmeans(k).fit(features).inertia_
                for k in tqdm(ks, desc="K-means for the elbow", disable=not self.progress)
            }
        curve: dict[int, float] = {}
        bar = tqdm(desc="K-means for the elbow (coarse to fine)", disable=not self.progress)

        def sample(ks: Sequence[int]) -> None:
            for k in ks:
                if k not in curve:
                    curve[k] = self._kmeans(k, n_init=1).fit(features).inertia_
                    bar.update()

        sample(sorted({int(k) for k in np.round(np.geomspace(lo, hi, 12))} | {lo, hi}))
        while True:  # halve the gaps on both sides of the elbow until its neighbours are adjacent
            ks = sorted(curve)
            i = ks.index(elbow_k(ks, [curve[k] for k in ks]))
            left, here, right = ks[max(i - 1, 0)], ks[i], ks[min(i + 1, len(ks) - 1)]
            new = [(a + b) // 2 for a, b in ((left, here), (here, right)) if b - a > 1]
            if not new:
                break
            sample(new)
        bar.close()
        return dict(sorted(curve.items()))

    def _describe(self, X: pd.DataFrame) -> None:
        grasps = X[["object", "pose"]].assign(cluster=self.labels_)
        counts = grasps.groupby(["object", "pose", "cluster"], sort=True).size()
        rows, split = {}, []
        for (obj, pose), group in counts.groupby(level=[0, 1], sort=True):
            by_cluster = group.droplevel([0, 1])
            # Majority; ties to the smallest canonical id.
            top = by_cluster[by_cluster == by_cluster.max()].index.min()
            rows[(obj, pose)] = int(top)
            if len(by_cluster) > 1:
                split.append(
                    {
                        "object": obj,
                        "pose": pose,
                        "clusters": {int(c): int(n) for c, n in by_cluster.items()},
                        "majority_share": float(by_cluster.max() / by_cluster.sum()),
                    }
                )
        table = pd.Series(rows).unstack()  # noqa: PD010 - a Series of (object, pose) keys
        table = table[self._poses]  # the poses in the table's order
        table.index.name, table.columns.name = "object", "pose"
        self.descriptions_ = table.astype(int)
        self.split_poses_ = pd.DataFrame(
            split, columns=["object", "pose", "clusters", "majority_share"]
        )
        groups: dict[tuple, list] = {}
        for obj, row in self.descriptions_.iterrows():
            groups.setdefault(tuple(row.tolist()), []).append(obj)
        self.duplicate_descriptions_ = [g for g in groups.values() if len(g) > 1]

    def _features(self, X: pd.DataFrame | npt.ArrayLike) -> np.ndarray:
        check_is_fitted(self, "kmeans_")
        if isinstance(X, pd.DataFrame):
            missing = [c for c in self.feature_columns_ if c not in X.columns]
            if missing:
                raise ValueError(f"grasps lack the sensor column(s) {missing} seen in fit")
            try:
                values = X[self.feature_columns_].to_numpy(dtype=float)
            except (TypeError, ValueError):
                bad = [
                    c
                    for c in self.feature_columns_
                    if pd.to_numeric(X[c], errors="coerce").isna().any()
                ]
                raise ValueError(f"sensor column(s) {bad} hold non-numeric values") from None
        else:
            try:
                arr = np.asarray(X, dtype=float)
            except (TypeError, ValueError):
                raise ValueError("grasps must be numeric sensor values") from None
            arr = arr.reshape(1, -1) if arr.ndim == 1 else arr
            if arr.ndim != 2 or arr.shape[1] != len(self.feature_columns_):
                raise ValueError(
                    f"expected {len(self.feature_columns_)} feature columns "
                    f"({self.feature_columns_[:3]}...); got shape {arr.shape}"
                )
            values = arr
        if not np.isfinite(values).all():
            row, col = np.argwhere(~np.isfinite(values))[0]
            raise ValueError(
                f"grasps contain a missing or infinite sensor value: column "
                f"{self.feature_columns_[col]!r}, grasp {row}"
            )
        return self.scaler_.transform(values)

    def predict(self, X: pd.DataFrame | npt.ArrayLike) -> np.ndarray:
        """The canonical cluster of each grasp: the nearest centroid after normalisation.

        Parameters
        ----------
        X : DataFrame or array-like of shape (n_grasps, n_features)
            Grasps with the fitted sensor columns (a DataFrame), or the feature
            columns in ``feature_columns_`` order.

        Returns
        -------
        ndarray of shape (n_grasps,)
        """
        check_is_fitted(self, "kmeans_")
        return self._label_map[self.kmeans_.predict(self._features(X))]

    def transform(self, X: pd.DataFrame | npt.ArrayLike) -> np.ndarray:
        """The cluster of each grasp as one column, shape (n_grasps, 1), for pipelines."""
        return self.predict(X).reshape(-1, 1)

    def centres(self) -> np.ndarray:
        """Each canonical cluster's K-means centre in the normalised feature space.

        Returns
        -------
        ndarray of shape (n_clusters_, n_features)
            Row c: the centre of the cluster :meth:`predict` calls c.
        """
        check_is_fitted(self, "kmeans_")
        out = np.empty_like(self.kmeans_.cluster_centers_)
        out[self._label_map] = self.kmeans_.cluster_centers_
        return out

    def likelihood(self, alpha: float | None = None) -> np.ndarray:
        """The measurement model of :class:`hapnb.strategies.identifiers.BayesIdentifier` from the fit.

        P(cluster | object, pose) from the clusters of the training grasps
        (``labels_``), Lidstone-smoothed by
        :func:`hapnb.strategies.likelihood.learn_likelihood` for each (object, pose) with
        its own number of trials (counts may differ).

        Parameters
        ----------
        alpha : float, optional
            Pseudo-count per (object, pose, cluster). By default ``1 / K``
            (Perks' prior): one pseudo-observation per (object, pose) spread
            over the K clusters, so the smoothing does not grow with K. (With
            ``learn_likelihood``'s 0.5, K = 13 clusters and 15 repeats, no
            observation gets more than 0.72, and a confidence of 0.99 is
            rarely reached in a few grasps.)

        Returns
        -------
        ndarray of shape (n_poses, n_objects, n_clusters_)
            Poses and objects in ``descriptions_`` order; rows sum to 1.
        """
        check_is_fitted(self, "descriptions_")
        k = self.n_clusters_
        alpha = 1.0 / k if alpha is None else alpha
        if isinstance(alpha, bool) or not isinstance(alpha, numbers.Real) or not alpha > 0:
            raise ValueError(f"alpha must be a number > 0; got {alpha!r}")
        objects = list(self.descriptions_.index)
        poses = list(self.descriptions_.columns)
        out = np.empty((len(poses), len(objects), k))
        groups = self._train_keys.assign(cluster=self.labels_).groupby(
            ["object", "pose"], sort=False
        )["cluster"]
        for (obj, pose), clusters in groups:
            obs = clusters.to_numpy().reshape(1, 1, -1)
            out[poses.index(pose), objects.index(obj)] = learn_likelihood(obs, k, float(alpha))[
                0, 0
            ]
        return out

    def fit_predict(self, X: pd.DataFrame, y: Any = None, **kwargs: Any) -> np.ndarray:  # noqa: ARG002
        """Fit, then return the canonical cluster of every grasp of ``X``."""
        return self.fit(X).labels_


def _check_strategy(strategy: str) -> str:
    if not isinstance(strategy, str) or strategy.lower() not in STRATEGIES:
        raise ValueError(f"strategy must be one of {STRATEGIES}; got {strategy!r}")
    return strategy.lower()


def _one_grasp_per_pose(
    describer: GraspDescriber, grasps: pd.DataFrame, what: str, readings: bool = False
) -> dict[object, Any]:
    """The cluster (or reading vector) of each pose's single grasp, keyed by pose."""
    poses = list(describer.descriptions_.columns)
    if "pose" not in grasps.columns:
        raise ValueError(f"{what} have no 'pose' column")
    if len(grasps) == 0:
        raise ValueError(f"{what} hold no grasp: at least one grasp of the object is needed")
    unknown = [p for p in pd.unique(grasps["pose"]) if p not in poses]
    if unknown:
        raise ValueError(f"{what}: pose {_show(unknown[0])} was not in the fitted table {poses}")
    twice = grasps["pose"].duplicated()
    if twice.any():
        raise ValueError(
            f"{what} have more than one grasp at pose {_show(grasps.loc[twice, 'pose'].iloc[0])}"
        )
    if readings:
        return dict(zip(grasps["pose"], list(describer._features(grasps)), strict=True))
    clusters = describer.predict(grasps)
    return dict(zip(grasps["pose"], clusters.tolist(), strict=True))


def _strategy_parts(
    describer: GraspDescriber, strategy: str, confidence: float, alpha: float | None
) -> tuple[Any, Any]:
    # Checked for every strategy, the elimination too (which stops at one candidate and
    # does not read it), so that a bad value is never silently ignored.
    confidence = check_number(
        "confidence", confidence, low=0, high=1, low_open=True, high_open=True
    )
    if strategy == "elimination+ig":
        labels = describer.descriptions_.to_numpy()
        return EliminationIdentifier(labels), IGPolicy(labels)
    if strategy == "readings+eig":
        return _reading_parts(describer, confidence)
    likelihood = describer.likelihood(alpha)
    identifier = BayesIdentifier(likelihood, confidence=confidence, allows_repeats=False)
    return identifier, EIGPolicy(likelihood)


def _reading_parts(describer: GraspDescriber, confidence: float) -> tuple[Any, Any]:
    """The reading-vector identifier and its EIG, fitted on the describer's training grasps."""
    objects = list(describer.descriptions_.index)
    poses = list(describer.descriptions_.columns)
    keys = describer._train_keys
    obj = keys["object"].map({o: i for i, o in enumerate(objects)}).to_numpy()
    pose = keys["pose"].map({p: j for j, p in enumerate(poses)}).to_numpy()
    classes = class_table(len(objects), len(poses))
    model, _ = fit_reading_likelihood(
        describer._train_features,
        classes[obj, pose],
        n_classes=classes.size,
        rivals=np.tile(np.arange(len(poses)), len(objects)),  # the objects at one pose
    )
    identifier = ReadingIdentifier(model, classes, confidence=confidence, allows_repeats=False)
    return identifier, ReadingEIGPolicy(ReadingGain(model, classes))


@dataclass
class _Restricted:
    """A policy that never chooses a pose without a grasp to read."""

    policy: Any
    mask: np.ndarray

    def reset(self) -> None:
        """Reset the wrapped policy for a new trial."""
        self.policy.reset()

    def observe(self, action: int, observation: int) -> None:
        """Pass the measurement on to the wrapped policy."""
        self.policy.observe(action, observation)

    def choose(
        self, identifier: Any, available: np.ndarray, rng: np.random.Generator
    ) -> int | None:
        return self.policy.choose(identifier, available & self.mask, rng)


def _identify_one(
    describer: GraspDescriber,
    by_pose: dict[object, Any],
    parts: tuple[Any, Any],
    truth: int,
) -> dict[str, Any]:
    objects = list(describer.descriptions_.index)
    poses = list(describer.descriptions_.columns)
    available = [p in by_pose for p in poses]

    def measure(_truth: int, pose: int) -> Any:
        return by_pose[poses[pose]]

    identifier, policy = parts
    mask = np.array(available)
    result = run(
        identifier,
        _Restricted(policy, mask),
        measure,
        truth,
        np.random.default_rng(0),
        n_actions=len(poses),
        budget=int(mask.sum()),
    )
    return {
        "predicted": None if result.answer is None else objects[result.answer],
        "grasps": result.grasps,
        "poses": "-".join(str(poses[p]) for p in result.actions),
    }


def identify_object(
    describer: GraspDescriber,
    grasps: pd.DataFrame,
    *,
    strategy: Strategy = "elimination+ig",
    confidence: float = DEFAULT_CONFIDENCE,
    alpha: float | None = None,
) -> dict[str, Any]:
    """Identify one unknown object from its grasps, by name.

    Parameters
    ----------
    describer : GraspDescriber
        Fitted on the known objects.
    grasps : DataFrame
        At most one grasp per pose of the unknown object (a ``pose`` column and
        the fitted sensor columns; any ``object`` column is ignored). The
        strategy chooses the poses; poses without a grasp are never chosen.
    strategy : {"elimination+ig", "bayes+eig", "readings+eig"}
        Hard elimination with the IG pose choice (Algorithm 1), or the
        Bayesian posterior (:meth:`GraspDescriber.likelihood`) with the EIG
        pose choice, without repeats (a recorded grasp read twice is not new
        evidence), stopping at ``confidence``; or the posterior over whole reading
        vectors (:class:`~hapnb.strategies.reading_identifier.ReadingIdentifier`, its
        model chosen on the training grasps by
        :func:`~hapnb.strategies.reading_likelihood.fit_reading_likelihood`; at least 2
        training grasps per (object, pose)) with its Monte Carlo EIG, likewise.
    confidence : float, default=0.95
        Posterior level at which the Bayesian identification stops.
    alpha : float, optional
        Smoothing of the likelihood (default ``1 / K``).

    Returns
    -------
    dict
        ``predicted`` (an object name of ``descriptions_.index``, or None for
        "unidentified"), ``grasps`` (how many were used) and ``poses`` (joined
        by ``-``, in the order grasped).
    """
    check_is_fitted(describer, "descriptions_")
    strategy = _check_strategy(strategy)
    if not isinstance(grasps, pd.DataFrame):
        raise TypeError(f"grasps must be a DataFrame; got {type(grasps).__name__}")
    by_pose = _one_grasp_per_pose(describer, grasps, "the grasps", strategy == "readings+eig")
    parts = _strategy_parts(describer, strategy, confidence, alpha)
    return _identify_one(describer, by_pose, parts, -1)


def identify_held_out(
    describer: GraspDescriber,
    grasps: pd.DataFrame,
    *,
    strategy: Strategy = "elimination+ig",
    objects: Sequence[object] | None = None,
    confidence: float = DEFAULT_CONFIDENCE,
    alpha: float | None = None,
) -> pd.DataFrame:
    """Identify each object from its held-out grasps, names in and names out.

    The measurement at a pose is the cluster of that object's held-out grasp
    at that pose (one grasp per (object, pose), e.g. the test part of
    :func:`hapnb.io.grasp_tables.split_last_trial`).

    Parameters
    ----------
    describer : GraspDescriber
        Fitted on the other trials.
    grasps : DataFrame
        One grasp per (object, pose) of the fitted objects and poses.
    strategy : {"elimination+ig", "bayes+eig", "readings+eig"}
        As for :func:`identify_object`.
    objects : sequence, optional
        Names of the objects to identify (values of ``descriptions_.index``);
        all by default.
    confidence : float, default=0.95
        Bayesian stopping level. A choice, not the 0.99 of
        :class:`~hapnb.strategies.identifiers.BayesIdentifier`: on a file of a few poses
        and tens of repeats, one grasp moves the posterior by a likelihood
        ratio of at most (n + alpha) / alpha, and the identification has only
        as many grasps as poses (no repeats), so 0.99 leaves many objects
        "unidentified" that the posterior already ranks first.
    alpha : float, optional
        Smoothing of the likelihood (default ``1 / K``, see
        :meth:`GraspDescriber.likelihood`).

    Returns
    -------
    DataFrame
        One row per object: ``object``, ``strategy``, ``grasps``, ``outcome``
        (correct / misidentified / unidentified), ``predicted`` and ``poses``
        (the poses grasped, joined by ``-``).

    Raises
    ------
    ValueError
        If an (object, pose) has no held-out grasp or more than one, an object
        or pose was not fitted, or an argument is invalid, naming it.
    """
    check_is_fitted(describer, "descriptions_")
    strategy = _check_strategy(strategy)
    if not isinstance(grasps, pd.DataFrame):
        raise TypeError(f"grasps must be a DataFrame; got {type(grasps).__name__}")
    missing_cols = [c for c in ("object", "pose") if c not in grasps.columns]
    if missing_cols:
        raise ValueError(f"held-out grasps lack column(s) {missing_cols}")
    fitted = list(describer.descriptions_.index)
    poses = list(describer.descriptions_.columns)
    names = fitted if objects is None else list(objects)
    unknown = [o for o in names if o not in fitted]
    if unknown:
        raise ValueError(f"object {_show(unknown[0])} was not in the fitted table {fitted}")
    strangers = [o for o in pd.unique(grasps["object"]) if o not in fitted]
    if strangers:
        raise ValueError(
            f"held-out grasps of object {_show(strangers[0])}, which was not fitted {fitted}"
        )
    per_pair = grasps.groupby(["object", "pose"], sort=False).size()
    # One grasp per (object, pose): one identification per object. More: one per
    # (object, trial), each held-out trial an identification of its own.
    by_trial = "trial" in grasps.columns and bool((per_pair > 1).any())
    keys = ["object", "pose", "trial"] if by_trial else ["object", "pose"]
    counts = grasps.groupby(keys, sort=False).size()
    if (counts > 1).any():
        twice = counts[counts > 1]
        obj, pose = twice.index[0][:2]
        raise ValueError(
            f"object {_show(obj)} has {int(twice.iloc[0])} held-out grasps at pose {_show(pose)}"
            + (f" in trial {_show(twice.index[0][2])}" if by_trial else "")
            + "; one per (object, pose"
            + (", trial)" if by_trial else ")")
            + " is needed (split_last_trial holds out each pair's last trial, split_trials "
            "whole trials)"
        )
    parts = _strategy_parts(describer, strategy, confidence, alpha)
    rows = []
    for name in names:
        own = grasps[grasps["object"] == name]
        groups = own.groupby("trial", sort=True) if by_trial else [(None, own)]
        for trial, one in groups:
            where = f"object {_show(name)}" + ("" if trial is None else f" trial {_show(trial)}")
            by_pose = _one_grasp_per_pose(
                describer, one, f"held-out grasps of {where}", strategy == "readings+eig"
            )
            lacking = [p for p in poses if p not in by_pose]
            if lacking:
                raise ValueError(f"no held-out grasp of {where} at pose {_show(lacking[0])}")
            row = _identify_one(describer, by_pose, parts, fitted.index(name))
            pred = row["predicted"]
            outcome = (
                "unidentified" if pred is None else ("correct" if pred == name else "misidentified")
            )
            extra = {} if trial is None else {"trial": trial}
            rows.append({"object": name, **extra, "strategy": strategy, **row, "outcome": outcome})
    columns = ["object", "strategy", "grasps", "outcome", "predicted", "poses"]
    if by_trial:
        columns.insert(1, "trial")
    return pd.DataFrame(rows, columns=columns)


def held_out_identification(
    describer: GraspDescriber,
    grasps: pd.DataFrame,
    *,
    held_out: str | Sequence[object] = "last",
    strategies: Sequence[str] = STRATEGIES,
    confidence: float = DEFAULT_CONFIDENCE,
    alpha: float | None = None,
    progress: bool = False,
) -> tuple[pd.DataFrame, GraspDescriber]:
    """Fit on the training trials and identify every held-out trial of every object.

    The one route from a whole grasp table to an identification table:
    the split (:mod:`hapnb.io.grasp_tables`), the fit (a clone of
    ``describer``) and :func:`identify_held_out` for each strategy.

    Parameters
    ----------
    describer : GraspDescriber
        The settings to fit (not fitted here: a clone is fitted per split).
    grasps : DataFrame
        A whole grasp table (:func:`hapnb.io.grasp_tables.load_grasp_table`).
    held_out : str or sequence, default="last"
        ``"last"``: each (object, pose)'s own last trial, one identification
        per object. A list of trials (or text such as ``"11-20"``, see
        :func:`hapnb.io.grasp_tables.held_out_trials`): one identification per
        object and listed trial, with one fit on the other trials.
        ``"leave-one-out"``: every trial held out in turn, a fit per trial.
    strategies : sequence of str, default=STRATEGIES
    confidence, alpha
        As for :func:`identify_held_out`.
    progress : bool, default=False
        A progress bar over the fits of ``"leave-one-out"``.

    Returns
    -------
    identification : DataFrame
        :func:`identify_held_out`'s rows of every strategy, with a ``fold``
        column (the held-out trial for ``"leave-one-out"``, else 0) and, for
        held-out trials, ``trial``.
    fitted : GraspDescriber
        The describer of the first (or only) fit, for the diagnostics.
    """
    if not isinstance(grasps, pd.DataFrame):
        raise TypeError(
            f"grasps must be a DataFrame (hapnb.io.load_grasp_table); got {type(grasps).__name__}"
        )
    if isinstance(strategies, str):
        strategies = [strategies]  # one strategy named alone, not its letters
    for s in strategies:
        _check_strategy(s)
    if not isinstance(held_out, str | Sequence | np.ndarray):
        raise TypeError(
            "held_out must be 'last', 'leave-one-out' or a list of trial ids; "
            f"got {held_out!r} ({type(held_out).__name__})"
        )
    spec = held_out
    if isinstance(spec, str):
        spec = held_out_trials(spec, grasps["trial"])
    if spec == "last":
        folds = [(0, *split_last_trial(grasps))]
    elif spec == "leave-one-out":
        folds = leave_one_trial_out(grasps)
    else:
        folds = [(0, *split_trials(grasps, list(spec)))]
    tables, first = [], None
    for fold, train, test in tqdm(folds, desc="held-out trials", disable=not progress):
        fitted = clone(describer).fit(train)
        first = fitted if first is None else first
        for s in strategies:
            table = identify_held_out(fitted, test, strategy=s, confidence=confidence, alpha=alpha)
            tables.append(table.assign(fold=fold))
    return pd.concat(tables, ignore_index=True), first


def summarise_identification(identification: pd.DataFrame) -> pd.DataFrame:
    """Accuracy and grasps per strategy of a table from :func:`identify_held_out`.

    Identifications and objects are counted apart: holding out 10 trials of
    10 objects makes 100 identifications of 10 objects. The intervals are over
    identifications (taken as independent draws of these objects' grasps): they
    say how well the accuracy and the grasps on *these* objects are known, not
    how they would be on other objects.

    Parameters
    ----------
    identification : DataFrame
        Rows of :func:`identify_held_out` (one or more strategies concatenated),
        with an ``object`` column.

    Returns
    -------
    DataFrame
        One row per strategy, in order of appearance: ``strategy``,
        ``identifications``, ``objects`` (distinct), ``accuracy`` (fraction
        correct) with its Wilson 95% interval ``accuracy_low`` /
        ``accuracy_high``, ``misidentified`` and ``unidentified`` (counts),
        ``mean_grasps`` with its normal 95% interval ``grasps_low`` /
        ``grasps_high`` (NaN for a single identification).

    Examples
    --------
    >>> rows = pd.DataFrame({"strategy": ["s", "s"], "object": ["a", "a"],
    ...                      "outcome": ["correct", "unidentified"], "grasps": [1, 3]})
    >>> out = summarise_identification(rows)
    >>> int(out.loc[0, "identifications"]), int(out.loc[0, "objects"]), float(out.loc[0, "accuracy"])
    (2, 1, 0.5)
    """
    needed = ("strategy", "object", "outcome", "grasps")
    missing = [c for c in needed if c not in identification.columns]
    if missing:
        raise ValueError(f"identification table lacks column(s) {missing}")
    rows = []
    for strategy, group in identification.groupby("strategy", sort=False):
        outcome = group["outcome"]
        n, correct = len(group), int((outcome == "correct").sum())
        low, high = wilson_interval(correct, n)
        mean, g_low, g_high = mean_interval(group["grasps"])
        rows.append(
            {
                "strategy": strategy,
                "identifications": n,
                "objects": int(group["object"].nunique()),
                "accuracy": correct / n,
                "accuracy_low": float(low),
                "accuracy_high": float(high),
                "misidentified": int((outcome == "misidentified").sum()),
                "unidentified": int((outcome == "unidentified").sum()),
                "mean_grasps": mean,
                "grasps_low": g_low,
                "grasps_high": g_high,
            }
        )
    return pd.DataFrame(rows)


def diagnostics(describer: GraspDescriber) -> dict[str, pd.DataFrame]:
    """What to read first about a fit: split pairs, bits per pose, objects no pose tells apart.

    Parameters
    ----------
    describer : GraspDescriber
        Fitted.

    Returns
    -------
    dict of DataFrame
        ``"split"``: every (object, pose) whose repeats fall into more than one
        cluster, with ``clusters`` (cluster: count), the ``majority`` cluster
        (its description), ``majority_share`` and ``tie`` (True where two or
        more clusters share the largest count and the smallest id was taken),
        largest split first. ``"pose_bits"``: per pose, ``bits`` (the
        entropy of its clusters over the objects: what one exact grasp there
        tells about a uniformly drawn object, at most log2 of the number of
        objects), ``clusters``, and Algorithm 1's ``aig`` and ``mig`` (eq. 11),
        most informative first.
        ``"indistinguishable"``: each group of objects whose descriptions are
        equal at every pose (no pose tells them apart), one row per group.
    """
    check_is_fitted(describer, "descriptions_")
    table = describer.descriptions_
    split = describer.split_poses_.copy()
    split["majority"] = [
        int(table.loc[o, p]) for o, p in zip(split["object"], split["pose"], strict=True)
    ]
    split["tie"] = [sum(n == max(c.values()) for n in c.values()) > 1 for c in split["clusters"]]
    split = split[["object", "pose", "clusters", "majority", "majority_share", "tie"]]
    split = split.sort_values("majority_share", kind="stable").reset_index(drop=True)
    mig, aig = pose_gain_summary(table.to_numpy())
    shares = [table[p].value_counts(normalize=True).to_numpy() for p in table.columns]
    bits = pd.DataFrame(
        {
            "pose": list(table.columns),
            "bits": [float(entr(q).sum() / np.log(2)) for q in shares],
            "clusters": [q.size for q in shares],
            "aig": aig,
            "mig": mig,
        }
    ).sort_values("bits", ascending=False, kind="stable")
    groups = describer.duplicate_descriptions_
    same = pd.DataFrame(
        {"group": range(len(groups)), "objects": [", ".join(map(str, g)) for g in groups]}
    )
    return {"split": split, "pose_bits": bits.reset_index(drop=True), "indistinguishable": same}
