"""From raw grasp measurements to object descriptions (Xia et al. 2021, section 2.1).

:class:`GraspDescriber` is a scikit-learn-style estimator that does the
paper's three steps on a grasp table (:mod:`hapnb.schema`):

1. **Min-max normalisation** (section 2.1.1) of every sensor column, fitted on
   the dataset and applied unchanged to later grasps
   (:class:`sklearn.preprocessing.MinMaxScaler`). A column that never changes
   in the dataset carries no information and would divide by zero: it is left
   out of the features and listed in ``constant_columns_``. So is, by
   default, a column that the repeats show to be mostly noise: one whose
   repeat-to-repeat variance (within each object and pose) is more than
   ``max_noise_share`` of its total variance (a sensor never touched in the
   dataset reads only noise, and min-max scaling would blow that noise up to
   the full [0, 1] range, where it would outweigh the real differences).
   ``max_noise_share=None`` keeps every non-constant column, as the paper's
   plain min-max normalisation does.
2. **K-means** (section 2.1.2) over all normalised grasps of all poses of all
   objects, with K chosen by the elbow method made deterministic by
   :func:`elbow_k`.
3. **Object descriptions** (section 2.1.3): for each (object, pose) the
   cluster most of its repeats fall into. Every (object, pose) whose repeats
   fall into more than one cluster is listed in ``split_poses_`` (the paper
   assumes this never happens) and every group of objects left with the same
   description in ``duplicate_descriptions_`` (they cannot be told apart).

Cluster ids are made canonical: numbered 0, 1, ... in order of first
appearance along the sorted objects, poses and trials, so that the descriptions do not
depend on the arbitrary labels K-means returns.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import numpy.typing as npt
import pandas as pd
from sklearn.base import BaseEstimator, ClusterMixin, TransformerMixin
from sklearn.cluster import KMeans
from sklearn.preprocessing import MinMaxScaler
from sklearn.utils.validation import check_is_fitted
from tqdm.auto import tqdm

from .identification import identify, ig_policy
from .schema import validate_grasp_frame

__all__ = ["GraspDescriber", "elbow_k", "identify_held_out"]


def elbow_k(ks: Sequence[int], inertias: Sequence[float]) -> int:
    """The elbow of an inertia curve, by a fixed rule.

    Both axes are scaled to [0, 1] (K from the first to the last K tried,
    inertia from its smallest to its largest value); the elbow is the K whose
    point lies farthest below the straight line joining the curve's first and
    last points (the "kneedle" construction). Ties go to the smallest K.

    Parameters
    ----------
    ks : sequence of int
        Increasing numbers of clusters tried (at least 3).
    inertias : sequence of float
        K-means inertia (within-cluster sum of squares) at each K.

    Returns
    -------
    int
        The chosen K.

    Raises
    ------
    ValueError
        If fewer than three K were tried or the sequences differ in length.

    Examples
    --------
    >>> elbow_k([1, 2, 3, 4, 5], [100.0, 20.0, 10.0, 8.0, 7.0])
    2
    """
    k = np.asarray(ks, dtype=float)
    y = np.asarray(inertias, dtype=float)
    if k.shape != y.shape or k.size < 3:
        raise ValueError(
            f"elbow_k needs at least 3 (K, inertia) pairs of equal length; got {k.size}, {y.size}"
        )
    x = (k - k[0]) / (k[-1] - k[0])
    span = y.max() - y.min()
    yn = (y - y.min()) / span if span > 0 else np.zeros_like(y)
    chord = yn[0] + (yn[-1] - yn[0]) * x
    below = chord - yn
    return int(k[int(np.argmax(below >= below.max() - 1e-12))])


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
        of distinct grasps).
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
        share of their total variance; ``None`` keeps them all.
    n_init : int, default=4
        K-means restarts per K.
    random_state : int, default=0
        Seed of K-means.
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
        k_range: tuple[int, int] = (2, 80),
        sensor_columns: Sequence[str] | None = None,
        unique_descriptions: bool = False,
        max_noise_share: float | None = 0.5,
        n_init: int = 4,
        random_state: int = 0,
        progress: bool = True,
    ) -> None:
        self.n_clusters = n_clusters
        self.k_range = k_range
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
            A grasp table (:mod:`hapnb.schema`) with repeats.
        y : ignored

        Returns
        -------
        self
        """
        if not isinstance(X, pd.DataFrame):
            raise TypeError(f"fit needs a grasp table (DataFrame); got {type(X).__name__}")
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
            ks = list(range(lo, hi + 1))
            inertias = []
            for k in tqdm(ks, desc="K-means for the elbow", disable=not self.progress):
                inertias.append(self._kmeans(k).fit(features).inertia_)
            self.inertia_curve_ = pd.DataFrame({"k": ks, "inertia": inertias})
            self.n_clusters_ = self.elbow_k_ = elbow_k(ks, inertias)
        else:
            self.elbow_k_ = None
            k = int(self.n_clusters)
            if not 1 <= k <= n_distinct:
                raise ValueError(
                    f"n_clusters must lie in 1..{n_distinct} (distinct grasps); got {k}"
                )
            self.n_clusters_ = k
        k_max = min(self.k_range[1], n_distinct)
        # Canonical ids follow the (object, pose, trial) order, not the file's row order.
        keys = X[["object", "pose", "trial"]].reset_index(drop=True)
        row_order = keys.sort_values(["object", "pose", "trial"], kind="stable").index.to_numpy()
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

    def _kmeans(self, k: int) -> KMeans:
        return KMeans(n_clusters=k, n_init=self.n_init, random_state=self.random_state)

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
            values = X[self.feature_columns_].to_numpy(dtype=float)
        else:
            arr = np.asarray(X, dtype=float)
            arr = arr.reshape(1, -1) if arr.ndim == 1 else arr
            if arr.shape[1] != len(self.feature_columns_):
                raise ValueError(
                    f"expected {len(self.feature_columns_)} feature columns "
                    f"({self.feature_columns_[:3]}...); got {arr.shape[1]}"
                )
            values = arr
        if not np.isfinite(values).all():
            raise ValueError("grasps contain missing or infinite sensor values")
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
        return self._label_map[self.kmeans_.predict(self._features(X))]

    def transform(self, X: pd.DataFrame | npt.ArrayLike) -> np.ndarray:
        """The cluster of each grasp as one column, shape (n_grasps, 1), for pipelines."""
        return self.predict(X).reshape(-1, 1)

    def fit_predict(self, X: pd.DataFrame, y: Any = None, **kwargs: Any) -> np.ndarray:  # noqa: ARG002
        """Fit, then return the canonical cluster of every grasp of ``X``."""
        return self.fit(X).labels_


def identify_held_out(describer: GraspDescriber, grasps: pd.DataFrame) -> pd.DataFrame:
    """Identify each object from held-out grasps with Algorithm 1 on the fitted descriptions.

    The measurement at a pose is the cluster of that object's held-out grasp
    at that pose (one grasp per (object, pose)).

    Parameters
    ----------
    describer : GraspDescriber
        Fitted on the other trials.
    grasps : DataFrame
        One grasp per (object, pose) of the fitted objects and poses.

    Returns
    -------
    DataFrame
        One row per object: ``object``, ``grasps``, ``outcome``, ``predicted``
        and ``poses`` (the poses grasped, joined by ``-``).

    Raises
    ------
    ValueError
        If an (object, pose) has no held-out grasp or more than one.
    """

    check_is_fitted(describer, "descriptions_")
    objects = list(describer.descriptions_.index)
    poses = list(describer.descriptions_.columns)
    counts = grasps.groupby(["object", "pose"]).size()
    if (counts > 1).any():
        obj, pose = counts[counts > 1].index[0]
        raise ValueError(f"object {obj!r} has more than one held-out grasp at pose {pose!r}")
    clusters = grasps.assign(cluster=describer.predict(grasps)).set_index(["object", "pose"])[
        "cluster"
    ]
    missing = [(o, p) for o in objects for p in poses if (o, p) not in clusters.index]
    if missing:
        raise ValueError(f"no held-out grasp of object {missing[0][0]!r} at pose {missing[0][1]!r}")
    table = np.array([[clusters[(o, p)] for p in poses] for o in objects])
    labels = describer.descriptions_.to_numpy()
    rows = []
    for i, obj in enumerate(objects):
        run = identify(
            labels, i, lambda o, p: int(table[o, p]), ig_policy, np.random.default_rng(0)
        )
        rows.append(
            {
                "object": obj,
                "grasps": run.grasps,
                "outcome": run.outcome,
                "predicted": None if run.prediction is None else objects[run.prediction],
                "poses": "-".join(str(poses[p]) for p in run.poses),
            }
        )
    return pd.DataFrame(rows)
