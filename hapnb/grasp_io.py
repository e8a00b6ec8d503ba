"""Reading a researcher's own grasp measurements.

The file is a CSV or Parquet table in the schema of :mod:`hapnb.schema`: one
row per grasp with an object, a pose, a trial and one numeric column per
sensor. Columns may have other names in the file; say which is which and
:func:`load_grasp_table` renames them to ``object``, ``pose`` and ``trial``.
Every sensor column must be numeric and complete; every object must be
grasped at the same poses, each at least twice (clustering needs repeats).
The file is read, never written.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import pandas as pd

from .schema import validate_grasp_frame

__all__ = ["load_grasp_table"]


def load_grasp_table(
    path: str | Path,
    *,
    object_col: str = "object",
    pose_col: str = "pose",
    trial_col: str = "trial",
    sensor_columns: Sequence[str] | None = None,
    require_repeats: bool = True,
) -> pd.DataFrame:
    """Load and validate a grasp table from CSV or Parquet.

    Parameters
    ----------
    path : str or Path
        ``.csv`` or ``.parquet`` file.
    object_col, pose_col, trial_col : str
        The file's names for the object, pose and trial columns.
    sensor_columns : sequence of str, optional
        The sensor columns; by default every other column (``height`` and
        ``angle``, if present, are kept as pose information).
    require_repeats : bool, default=True
        Refuse (object, pose) pairs with a single trial.

    Returns
    -------
    DataFrame
        Columns ``object``, ``pose``, ``trial``, the optional pose columns and
        the sensor columns (as floats), sorted by object, pose and trial.

    Raises
    ------
    FileNotFoundError
        If the file does not exist.
    ValueError
        For an unknown format, an empty file, or any schema problem, with a
        message that names it (see :func:`hapnb.schema.validate_grasp_frame`).
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"grasp table {str(path)!r} does not exist")
    suffix = path.suffix.lower()
    if suffix == ".csv":
        if path.stat().st_size == 0:
            raise ValueError(f"grasp table {str(path)!r} is empty: the file has no content")
        try:
            frame = pd.read_csv(path)
        except pd.errors.EmptyDataError:
            raise ValueError(f"grasp table {str(path)!r} is empty: no header, no rows") from None
    elif suffix in (".parquet", ".pq"):
        try:
            frame = pd.read_parquet(path)
        except ImportError as err:
            raise ValueError(
                "reading Parquet needs pyarrow: pip install pyarrow (or save the table as CSV)"
            ) from err
    else:
        raise ValueError(f"grasp table {str(path)!r}: expected a .csv or .parquet file")
    renames = {object_col: "object", pose_col: "pose", trial_col: "trial"}
    missing = [name for name in renames if name not in frame.columns]
    if missing:
        raise ValueError(
            f"grasp table {str(path)!r} is missing column(s) {missing}; "
            f"it has {list(frame.columns)}"
        )
    frame = frame.rename(columns={k: v for k, v in renames.items() if k != v})
    sensors = validate_grasp_frame(
        frame, sensor_columns=sensor_columns, require_repeats=require_repeats
    )
    keep = ["object", "pose", "trial"] + [c for c in ("height", "angle") if c in frame.columns]
    out = frame[keep + [c for c in sensors if c not in keep]].copy()
    out[sensors] = out[sensors].astype(float)
    return out.sort_values(["object", "pose", "trial"], kind="stable").reset_index(drop=True)
