"""The one schema of a grasp dataset, shared by the simulator and users' own data.

A grasp dataset is a tidy table with one row per grasp:

========== =========================================================
column     meaning
========== =========================================================
object     object identifier (any hashable value; ints or strings)
pose       pose identifier, the same set for every object
trial      repeat index of that (object, pose), 0, 1, ...
height     optional: grasp height of the pose (mm)
angle      optional: approach angle of the pose (degrees)
<sensor>   one numeric column per sensor reading (every other column)
========== =========================================================

The simulator names its sensor columns by finger, link and sensor index
(``f1_proximal_p3``, ``f2_distal_s1``, ``f3_spool_angle``). Users' files may
name theirs freely. :func:`validate_grasp_frame` checks a table against the
schema and says what is wrong, naming the column, object or pose.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

__all__ = ["ID_COLUMNS", "POSE_COLUMNS", "sensor_columns_of", "validate_grasp_frame"]

ID_COLUMNS = ("object", "pose", "trial")
POSE_COLUMNS = ("height", "angle")


def _show(value: object) -> str:
    """A value as the user wrote it: numpy scalars as plain numbers, strings quoted."""
    return repr(value.item() if hasattr(value, "item") else value)


def sensor_columns_of(frame: pd.DataFrame) -> list[str]:
    """The sensor columns of a grasp table: every column that is not an id or pose column."""
    return [c for c in frame.columns if c not in ID_COLUMNS + POSE_COLUMNS]


def validate_grasp_frame(
    frame: pd.DataFrame,
    *,
    sensor_columns: Sequence[str] | None = None,
    require_repeats: bool = True,
    require_full_grid: bool = True,
) -> list[str]:
    """Check a grasp table against the schema.

    Parameters
    ----------
    frame : DataFrame
        The grasps.
    sensor_columns : sequence of str, optional
        The sensor columns; by default every column but the id and pose ones.
    require_repeats : bool, default=True
        Every (object, pose) must have at least two trials (clustering needs
        repeats to tell noise from difference).
    require_full_grid : bool, default=True
        Every object must be grasped at every pose, and all objects at the
        same poses.

    Returns
    -------
    list of str
        The sensor columns.

    Raises
    ------
    ValueError
        Naming the first problem found: an empty table, a missing column,
        a non-numeric or missing sensor value, an object that misses a pose
        or has a pose the others lack, or a single trial where repeats are
        needed.
    """
    if frame is not None and not isinstance(frame, pd.DataFrame):
        raise TypeError(
            f"the grasp table must be a pandas DataFrame; got {type(frame).__name__} "
            "(load a file with hapnb.io.load_grasp_table)"
        )
    if frame is None or len(frame) == 0:
        raise ValueError("the grasp table is empty: it has no rows")
    missing = [c for c in ID_COLUMNS if c not in frame.columns]
    if missing:
        raise ValueError(
            f"the grasp table is missing column(s) {missing}; it has {list(frame.columns)}"
        )
    sensors = list(sensor_columns) if sensor_columns is not None else sensor_columns_of(frame)
    twice = sorted({str(c) for c in sensors if sensors.count(c) > 1})
    if twice:
        raise ValueError(f"sensor_columns lists {twice} more than once (each would weigh double)")
    ids = [c for c in sensors if c in ID_COLUMNS]
    if ids:
        raise ValueError(f"sensor_columns includes {ids}: the object, pose and trial columns")
    absent = [c for c in sensors if c not in frame.columns]
    if absent:
        raise ValueError(f"sensor column(s) {absent} are not in the grasp table")
    if not sensors:
        raise ValueError("the grasp table has no sensor columns besides object, pose and trial")
    for col in sensors:
        if not pd.api.types.is_numeric_dtype(frame[col]) or pd.api.types.is_bool_dtype(frame[col]):
            coerced = pd.to_numeric(frame[col], errors="coerce")
            bad = frame.loc[coerced.isna() & frame[col].notna(), col]
            if len(bad):
                row = bad.index[0]
                raise ValueError(
                    f"sensor column {_show(col)} is not numeric: value {bad.iloc[0]!r} in row {row} "
                    f"(object {_show(frame.loc[row, 'object'])}, pose {_show(frame.loc[row, 'pose'])})"
                )
        values = pd.to_numeric(frame[col], errors="coerce")
        if values.isna().any():
            row = values.index[values.isna().to_numpy()][0]
            raise ValueError(
                f"sensor column {_show(col)} has a missing value in row {row} "
                f"(object {_show(frame.loc[row, 'object'])}, pose {_show(frame.loc[row, 'pose'])})"
            )
        if not np.isfinite(values.to_numpy(dtype=float)).all():
            raise ValueError(f"sensor column {_show(col)} has an infinite value")
    for col in (c for c in POSE_COLUMNS if c in frame.columns):
        values = pd.to_numeric(frame[col], errors="coerce")
        bad = values.isna() | ~np.isfinite(values.fillna(0.0).to_numpy(dtype=float))
        if bad.any() or pd.api.types.is_bool_dtype(frame[col]):
            row = frame.index[bad.to_numpy()][0] if bad.any() else frame.index[0]
            unit = "mm" if col == "height" else "degrees"
            raise ValueError(
                f"pose column {col!r} must hold finite numbers ({unit}): value "
                f"{frame.loc[row, col]!r} in row {row}"
            )
        if col == "angle" and (values.abs() > 360.0).any():
            row = frame.index[(values.abs() > 360.0).to_numpy()][0]
            raise ValueError(
                f"pose column 'angle' must be in degrees within -360..360: value "
                f"{frame.loc[row, col]!r} in row {row}"
            )
    for col in ID_COLUMNS:
        if frame[col].isna().any():
            row = frame.index[frame[col].isna().to_numpy()][0]
            raise ValueError(f"column {_show(col)} has a missing value in row {row}")
    if frame.duplicated(list(ID_COLUMNS)).any():
        row = frame.loc[frame.duplicated(list(ID_COLUMNS))].iloc[0]
        raise ValueError(
            f"object {_show(row['object'])}, pose {_show(row['pose'])}, trial {_show(row['trial'])} "
            "appears more than once"
        )
    if require_full_grid:
        poses_by_object = frame.groupby("object", sort=True)["pose"].agg(frozenset)
        all_poses = frozenset(frame["pose"])
        for obj, poses in poses_by_object.items():
            if poses != all_poses:
                lacking = sorted(all_poses - poses, key=str)
                raise ValueError(
                    f"object {_show(obj)} was not grasped at every pose: it lacks pose(s) {lacking} "
                    "that other objects have (poses must be the same for every object)"
                )
    if require_repeats:
        trials = frame.groupby(["object", "pose"], sort=True)["trial"].nunique()
        single = trials[trials < 2]
        if len(single):
            obj, pose = single.index[0]
            raise ValueError(
                f"object {_show(obj)} at pose {_show(pose)} has a single trial in this table; "
                f"clustering needs at least 2 repeats per (object, pose) ({len(single)} pair(s) "
                "have only one). If a trial was held out for testing, the file needs 3 or more."
            )
    return sensors
