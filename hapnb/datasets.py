"""Loaders for the published tables kept in ``data/external``.

A *label table* is a :class:`pandas.DataFrame` with one row per object (index
``object``) and one column per pose (columns named by pose number), holding the
grasp-cluster id of that object at that pose: the object descriptions of
Table 1 in Xia et al. (2021).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from .paths import find_project_root

__all__ = [
    "TABLE1_FILE",
    "TABLE2_PRINTED_FILE",
    "label_table_from_long",
    "load_printed_table2",
    "load_published_labels",
]

TABLE1_FILE = "xia2021_table1_labels.csv"
TABLE2_PRINTED_FILE = "xia2021_table2_ig_printed.csv"


def _external(name: str, path: str | Path | None) -> Path:
    if path is not None:
        return Path(path)
    return find_project_root() / "data" / "external" / name


def label_table_from_long(
    long: pd.DataFrame,
    *,
    object_col: str = "object",
    pose_col: str = "pose",
    cluster_col: str = "cluster",
) -> pd.DataFrame:
    """Pivot a tidy (object, pose, cluster) table into a label table.

    Parameters
    ----------
    long : DataFrame
        One row per (object, pose) with the cluster id in ``cluster_col``.
    object_col, pose_col, cluster_col : str
        Column names.

    Returns
    -------
    DataFrame of shape (n_objects, n_poses)
        Index ``object``, columns the poses in sorted order, integer cluster ids.

    Raises
    ------
    ValueError
        If a column is missing, a cluster id is not an integer, an
        (object, pose) pair appears twice, or an object lacks a pose.

    Examples
    --------
    >>> long = pd.DataFrame({"object": [1, 1, 2, 2], "pose": [1, 2, 1, 2],
    ...                      "cluster": [0, 1, 0, 2]})
    >>> label_table_from_long(long).to_numpy().tolist()
    [[0, 1], [0, 2]]
    """
    missing = [c for c in (object_col, pose_col, cluster_col) if c not in long.columns]
    if missing:
        raise ValueError(f"label table is missing column(s) {missing}; has {list(long.columns)}")
    if long.empty:
        raise ValueError("label table is empty")
    clusters = pd.to_numeric(long[cluster_col], errors="coerce")
    bad = long.loc[clusters.isna() | (clusters != np.round(clusters)), cluster_col]
    if len(bad):
        raise ValueError(
            f"column {cluster_col!r} must hold integer cluster ids; "
            f"first bad value {bad.iloc[0]!r} at row {bad.index[0]}"
        )
    dup = long.duplicated([object_col, pose_col], keep=False)
    if dup.any():
        row = long.loc[dup].iloc[0]
        raise ValueError(
            f"object {row[object_col]} has more than one cluster at pose {row[pose_col]}"
        )
    # pivot, not pivot_table: duplicates were refused above, none may be aggregated.
    typed = long.assign(**{cluster_col: clusters.astype(np.int64)})
    table = typed.pivot(index=object_col, columns=pose_col, values=cluster_col)  # noqa: PD010
    table = table.sort_index().sort_index(axis=1)
    if table.isna().any().any():
        obj, pose = next(
            (o, p) for o in table.index for p in table.columns if pd.isna(table.loc[o, p])
        )
        raise ValueError(f"object {obj} has no cluster at pose {pose}")
    table = table.astype(np.int64)
    table.index.name = "object"
    table.columns.name = "pose"
    return table


def load_published_labels(path: str | Path | None = None) -> pd.DataFrame:
    """Load Table 1 of Xia et al. (2021): 23 objects x 16 poses of cluster ids.

    Parameters
    ----------
    path : str or Path, optional
        The tidy CSV (columns ``object``, ``pose``, ``cluster``); by default
        ``data/external/xia2021_table1_labels.csv`` of the project root found
        above the working directory.

    Returns
    -------
    DataFrame of shape (23, 16)
        Index ``object`` (1..23), columns ``pose`` (1..16), integer cluster ids.
    """
    long = pd.read_csv(_external(TABLE1_FILE, path), dtype={"object": int, "pose": int})
    return label_table_from_long(long)


def load_printed_table2(path: str | Path | None = None) -> pd.DataFrame:
    """Load Table 2 of Xia et al. (2021) as printed (two decimals).

    Parameters
    ----------
    path : str or Path, optional
        By default ``data/external/xia2021_table2_ig_printed.csv``.

    Returns
    -------
    DataFrame of shape (25, 16)
        Rows ``1`` .. ``23`` (objects, as strings), ``AIG`` and ``MIG``; columns
        ``pose_1`` .. ``pose_16``.
    """
    table = pd.read_csv(_external(TABLE2_PRINTED_FILE, path), dtype={"row": str})
    return table.set_index("row")
