"""Reading a researcher's own grasp measurements.

The file is a CSV or Parquet table in the schema of :mod:`hapnb.io.schema`: one
row per grasp with an object, a pose, a trial and one numeric column per
sensor. Columns may have other names in the file; say which is which and
:func:`load_grasp_table` renames them to ``object``, ``pose`` and ``trial``.
Every sensor column must be numeric and complete; every object must be
grasped at the same poses, each at least twice (clustering needs repeats).
Trial counts may differ between (object, pose) pairs: the loader says which
differ (:class:`UnevenTrialsWarning`), and :func:`split_last_trial` holds out
each pair's own last trial, whatever the counts. The file is read, never
written.
"""

from __future__ import annotations

import codecs
import contextlib
import csv
import numbers
import os
import re
import warnings
from collections.abc import Iterator, Sequence
from pathlib import Path

import pandas as pd

from hapnb.io.schema import _show, validate_grasp_frame

__all__ = [
    "UnevenTrialsWarning",
    "held_out_trials",
    "leave_one_trial_out",
    "load_grasp_table",
    "split_last_trial",
    "split_trials",
    "uneven_trials",
]


class UnevenTrialsWarning(UserWarning):
    """Some (object, pose) pairs have more or fewer trials than the others."""


#: An id written with a leading zero (``007``, ``-01``): kept as text, as written.
_LEADING_ZERO = re.compile(r"^[+-]?0\d")
#: What the first bytes of a file that is not CSV text say it is.
_MAGIC = {b"\x1f\x8b": "gzip-compressed (name it .csv.gz, or decompress it)", b"PAR1": "Parquet"}


def _ids_as_written(frame: pd.DataFrame, columns: Sequence[str]) -> pd.DataFrame:
    """Id columns read as text: numbers again unless an id has a leading zero."""
    for col in columns:
        if col not in frame.columns:
            continue
        text = frame[col].dropna().astype(str)
        if not text.map(lambda v: bool(_LEADING_ZERO.match(v.strip()))).any():
            with contextlib.suppress(TypeError, ValueError):
                frame[col] = pd.to_numeric(frame[col])
    return frame


def _check_header(path: Path, frame: pd.DataFrame, sep: str, encoding: str) -> None:
    """Refuse an unnamed column (a saved index) and a header that names a column twice."""
    name = str(path)
    unnamed = [c for c in frame.columns if re.fullmatch(r"Unnamed: \d+", str(c))]
    if unnamed:
        raise ValueError(
            f"grasp table {name!r}: column {int(unnamed[0].split()[1]) + 1} has no header "
            f"(read as {unnamed[0]!r}; a table saved with its index?): save it with "
            "index=False or name the column"
        )
    with path.open(newline="", encoding=encoding, errors="replace") as handle:
        header = next(csv.reader(handle, delimiter=sep), [])
    twice = sorted({h for h in header if header.count(h) > 1})
    if twice:
        raise ValueError(f"grasp table {name!r}: the header names column(s) {twice} twice")


def _read(path: Path, sep: str, encoding: str, id_columns: Sequence[str] = ()) -> pd.DataFrame:
    suffix = "".join(path.suffixes[-2:]).lower() if path.suffix.lower() == ".gz" else path.suffix
    suffix = suffix.lower()
    name = str(path)
    if suffix in (".csv", ".csv.gz"):
        if path.stat().st_size == 0:
            raise ValueError(f"grasp table {name!r} is empty: the file has no content")
        with path.open("rb") as handle:
            start = handle.read(4)
        for magic, kind in _MAGIC.items():
            if suffix == ".csv" and start.startswith(magic):
                raise ValueError(f"grasp table {name!r} is not CSV text: its bytes are {kind}")
        try:
            frame = pd.read_csv(
                path, sep=sep, encoding=encoding, dtype=dict.fromkeys(id_columns, str)
            )
        except pd.errors.EmptyDataError:
            raise ValueError(f"grasp table {name!r} is empty: no header, no rows") from None
        except UnicodeDecodeError as err:
            raise ValueError(
                f"grasp table {name!r} is not valid {encoding} text (byte {err.start}); "
                "pass encoding=, e.g. encoding='latin-1', or save the file as UTF-8"
            ) from None
        except pd.errors.ParserError as err:
            raise ValueError(f"grasp table {name!r} is not a readable CSV: {err}") from None
        if frame.shape[1] == 1:
            header = str(frame.columns[0])
            for other in (",", ";", "\t", "|"):
                if other != sep and other in header:
                    raise ValueError(
                        f"grasp table {name!r} reads as a single column {header[:60]!r}: "
                        f"it looks separated by {other!r}; pass sep={other!r}"
                    )
        if suffix == ".csv":
            _check_header(path, frame, sep, encoding)
        return _ids_as_written(frame, id_columns)
    if suffix in (".parquet", ".pq"):
        try:
            return pd.read_parquet(path)
        except ImportError as err:
            raise ValueError(
                "reading Parquet needs pyarrow: pip install pyarrow (or save the table as CSV)"
            ) from err
        except Exception as err:  # noqa: BLE001 - pyarrow raises its own types for damaged files
            raise ValueError(
                f"grasp table {name!r} is not a readable Parquet file ({type(err).__name__}: "
                f"{str(err)[:200]})"
            ) from None
    raise ValueError(f"grasp table {name!r}: expected a .csv, .csv.gz or .parquet file")


def uneven_trials(grasps: pd.DataFrame) -> pd.DataFrame:
    """The (object, pose) pairs whose number of trials differs from the most common one.

    Parameters
    ----------
    grasps : DataFrame
        A grasp table (columns ``object``, ``pose``, ``trial``).

    Returns
    -------
    DataFrame
        ``object``, ``pose``, ``trials`` and ``usual`` (the most common count,
        ties to the smaller); empty when every pair has the same count.
    """
    counts = grasps.groupby(["object", "pose"], sort=False)["trial"].nunique()
    usual = 0
    if len(counts):
        top = counts.value_counts()
        usual = int(min(top[top == top.max()].index))
    odd = counts[counts != usual]
    return pd.DataFrame(
        {
            "object": odd.index.get_level_values(0),
            "pose": odd.index.get_level_values(1),
            "trials": odd.to_numpy(),
            "usual": usual,
        }
    )


def load_grasp_table(
    path: str | Path,
    *,
    object_col: str = "object",
    pose_col: str = "pose",
    trial_col: str = "trial",
    sensor_columns: Sequence[str] | None = None,
    require_repeats: bool = True,
    sep: str = ",",
    encoding: str = "utf-8",
) -> pd.DataFrame:
    """Load and validate a grasp table from CSV or Parquet.

    Parameters
    ----------
    path : str or Path
        ``.csv`` or ``.parquet`` file.
    object_col, pose_col, trial_col : str
        The file's names for the object, pose and trial columns (three
        different columns).
    sensor_columns : sequence of str, optional
        The sensor columns; by default every other column (``height`` and
        ``angle``, if present, are kept as pose information). They may not
        include the object, pose or trial column.
    require_repeats : bool, default=True
        Refuse (object, pose) pairs with a single trial.
    sep : str, default=","
        CSV field separator (``";"`` for many European spreadsheets).
    encoding : str, default="utf-8"
        CSV text encoding.

    Returns
    -------
    DataFrame
        Columns ``object``, ``pose``, ``trial``, the optional pose columns and
        the sensor columns (as floats), sorted by object, then pose in the
        order the poses first appear in the file, then trial.

    Warns
    -----
    UnevenTrialsWarning
        If (object, pose) pairs have different numbers of trials, naming them
        (see :func:`uneven_trials`).

    Raises
    ------
    FileNotFoundError
        If the file does not exist.
    TypeError
        If a column argument is not a string.
    ValueError
        For an unknown format, an empty, undecodable or damaged file, a
        separator that leaves one column, column arguments that name the same
        column or clash with a column already called ``object``/``pose``/
        ``trial``, or any schema problem, with a message that names it (see
        :func:`hapnb.io.schema.validate_grasp_frame`).
    """
    if not isinstance(path, str | os.PathLike):
        raise TypeError(f"path must be a file path (str or Path); got {path!r}")
    if not isinstance(encoding, str):
        raise TypeError(f"encoding must be a codec name (str), e.g. 'utf-8'; got {encoding!r}")
    try:
        codecs.lookup(encoding)
    except LookupError:
        raise ValueError(
            f"encoding {encoding!r} is not a text encoding Python knows (e.g. 'utf-8', 'latin-1')"
        ) from None
    path = Path(path)
    if path.is_dir():
        raise FileNotFoundError(f"grasp table {str(path)!r} is a folder, not a file")
    if not path.is_file():
        raise FileNotFoundError(f"grasp table {str(path)!r} does not exist")
    given = {"object_col": object_col, "pose_col": pose_col, "trial_col": trial_col}
    for arg, value in given.items():
        if not isinstance(value, str):
            raise TypeError(f"{arg} must be a column name (str); got {value!r}")
    if len(set(given.values())) < 3:
        raise ValueError(f"object_col, pose_col and trial_col must name three columns; {given}")
    if sensor_columns is not None:
        if isinstance(sensor_columns, str):
            raise TypeError(
                f"sensor_columns must be a list of column names, not the string {sensor_columns!r}"
            )
        ids = [c for c in sensor_columns if c in given.values()]
        if ids:
            raise ValueError(
                f"sensor_columns includes {ids}, which is the object, pose or trial column"
            )
    frame = _read(path, sep, encoding, (object_col, pose_col))
    renames = {object_col: "object", pose_col: "pose", trial_col: "trial"}
    missing = [name for name in renames if name not in frame.columns]
    if missing:
        raise ValueError(
            f"grasp table {str(path)!r} is missing column(s) {missing}; "
            f"it has {list(frame.columns)}"
        )
    for source, target in renames.items():
        if source != target and target in frame.columns and target not in renames:
            raise ValueError(
                f"grasp table {str(path)!r} has a column {target!r} besides "
                f"{source!r}, which was named as the {target} column; rename or drop one"
            )
    frame = frame.rename(columns={k: v for k, v in renames.items() if k != v})
    if sensor_columns is not None:
        sensor_columns = [renames.get(c, c) for c in sensor_columns]
    sensors = validate_grasp_frame(
        frame, sensor_columns=sensor_columns, require_repeats=require_repeats
    )
    keep = ["object", "pose", "trial"] + [c for c in ("height", "angle") if c in frame.columns]
    out = frame[keep + [c for c in sensors if c not in keep]].copy()
    out[sensors] = out[sensors].astype(float)
    pose_order = {p: i for i, p in enumerate(pd.unique(out["pose"]))}
    try:
        out = out.assign(_pose_order=out["pose"].map(pose_order)).sort_values(
            ["object", "_pose_order", "trial"], kind="stable"
        )
    except TypeError:
        kinds = {
            c: sorted({type(v).__name__ for v in out[c]})
            for c in ("object", "trial")
            if len(set(out[c].map(type))) > 1
        }
        raise ValueError(
            f"grasp table {str(path)!r}: column(s) mix kinds of values that cannot be "
            f"sorted: {kinds}"
        ) from None
    out = out.drop(columns="_pose_order").reset_index(drop=True)
    odd = uneven_trials(out)
    if len(odd):
        shown = ", ".join(
            f"object {_show(r.object)} pose {_show(r.pose)}: {r.trials}"
            for r in odd.head(5).itertuples()
        )
        more = f" and {len(odd) - 5} more" if len(odd) > 5 else ""
        warnings.warn(
            f"grasp table {str(path)!r}: trial counts differ; most (object, pose) pairs have "
            f"{odd['usual'].iloc[0]} trials, but {shown}{more}. Hold out with "
            "split_last_trial (each pair's own last trial).",
            UnevenTrialsWarning,
            stacklevel=2,
        )
    return out


def split_last_trial(grasps: pd.DataFrame) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Hold out each (object, pose)'s own last trial: training grasps and one test grasp each.

    Works whatever the trial counts; the last trial is the largest ``trial``
    value of that pair.

    Parameters
    ----------
    grasps : DataFrame
        A grasp table (columns ``object``, ``pose``, ``trial``).

    Returns
    -------
    train, test : DataFrame
        ``test`` holds exactly one grasp per (object, pose); ``train`` the rest.

    Raises
    ------
    ValueError
        If a pair has fewer than three trials: the training part would keep a
        single trial of it, and clustering needs two.
    """
    if not isinstance(grasps, pd.DataFrame):
        raise TypeError(f"split_last_trial needs a grasp table (DataFrame); got {type(grasps)}")
    missing = [c for c in ("object", "pose", "trial") if c not in grasps.columns]
    if missing:
        raise ValueError(f"the grasp table is missing column(s) {missing}")
    counts = grasps.groupby(["object", "pose"], sort=False)["trial"].transform("nunique")
    if (counts < 3).any():
        row = grasps.loc[counts < 3].iloc[0]
        n = int(counts[counts < 3].iloc[0])
        raise ValueError(
            f"object {_show(row['object'])} at pose {_show(row['pose'])} has {n} trial(s): "
            f"holding out its last one would leave {n - 1} for training, and the clusters need "
            "at least 2 repeats per (object, pose), so at least 3 trials are needed"
        )
    last = grasps.groupby(["object", "pose"], sort=False)["trial"].transform("max")
    held = (grasps["trial"] == last).to_numpy()
    return grasps.loc[~held].reset_index(drop=True), grasps.loc[held].reset_index(drop=True)


def held_out_trials(spec: str, trials: Sequence[object]) -> list[object] | str:
    """The trials a hold-out specification names, as values of the table's ``trial`` column.

    Parameters
    ----------
    spec : str
        ``"last"`` (each (object, pose)'s own last trial, :func:`split_last_trial`),
        ``"leave-one-out"`` (every trial in turn, :func:`leave_one_trial_out`), or
        trial values separated by commas, with ``a-b`` for an inclusive range of
        integer trials: ``"11-20"``, ``"3,7,9"``.
    trials : sequence
        The table's trial values.

    Returns
    -------
    list or str
        The listed trials (in the table's kind: integers where the table's trials
        are integers), or ``"last"`` / ``"leave-one-out"``.

    Raises
    ------
    ValueError
        If the text is empty or names a trial the table does not have, naming it
        and the trials there are.

    Examples
    --------
    >>> held_out_trials("2-4, 7", [0, 1, 2, 3, 4, 5, 6, 7])
    [2, 3, 4, 7]
    """
    if not isinstance(spec, str) or not spec.strip():
        raise ValueError(
            f"held_out must be 'last', 'leave-one-out' or a list of trials such as '11-20'; "
            f"got {spec!r}"
        )
    text = spec.strip().lower()
    if text in ("last", "leave-one-out"):
        return text
    known = pd.unique(pd.Series(list(trials))).tolist()
    numeric = all(isinstance(t, numbers.Integral) for t in known)
    chosen: list[object] = []
    for part in (p.strip() for p in spec.split(",")):
        if not part:
            raise ValueError(f"held_out {spec!r} has an empty item between commas")
        bounds = part.split("-") if numeric and part.count("-") == 1 else [part]
        try:
            values = [int(b) for b in bounds] if numeric else [part]
        except ValueError:
            raise ValueError(
                f"held_out {spec!r}: {part!r} is not a trial number nor a range a-b "
                f"(the table's trials are integers)"
            ) from None
        if len(values) == 2:
            lo, hi = values
            if lo > hi:
                raise ValueError(f"held_out {spec!r}: range {part!r} runs backwards")
            values = list(range(lo, hi + 1))
        chosen.extend(v for v in values if v not in chosen)
    absent = [t for t in chosen if t not in known]
    if absent:
        shown = known if len(known) <= 12 else [*known[:5], "...", *known[-5:]]
        raise ValueError(
            f"held_out {spec!r} names trial(s) {absent} that the table does not have; "
            f"its trials are {shown}"
        )
    return chosen


def split_trials(
    grasps: pd.DataFrame, trials: Sequence[object]
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Hold out the grasps of the listed trials: training grasps and test grasps.

    Each listed trial is one identification of every object that has it (one
    grasp per pose, see
    :func:`hapnb.strategies.descriptions.identify_held_out`).

    Parameters
    ----------
    grasps : DataFrame
        A grasp table (columns ``object``, ``pose``, ``trial``).
    trials : sequence
        Values of the ``trial`` column to hold out.

    Returns
    -------
    train, test : DataFrame

    Raises
    ------
    ValueError
        If no trial is listed, a listed trial is not in the table, or an
        (object, pose) would keep fewer than 2 training trials, naming it.
    """
    if not isinstance(grasps, pd.DataFrame):
        raise TypeError(f"split_trials needs a grasp table (DataFrame); got {type(grasps)}")
    missing = [c for c in ("object", "pose", "trial") if c not in grasps.columns]
    if missing:
        raise ValueError(f"the grasp table is missing column(s) {missing}")
    trials = list(trials)
    if not trials:
        raise ValueError("split_trials needs at least one trial to hold out")
    known = set(grasps["trial"])
    absent = [t for t in trials if t not in known]
    if absent:
        raise ValueError(f"trial(s) {absent} are not in the grasp table")
    held = grasps["trial"].isin(trials).to_numpy()
    left = grasps.loc[~held].groupby(["object", "pose"], sort=False)["trial"].nunique()
    left = left.reindex(pd.MultiIndex.from_frame(grasps[["object", "pose"]].drop_duplicates()))
    short = left[left.fillna(0) < 2]
    if len(short):
        obj, pose = short.index[0]
        n = int(0 if pd.isna(short.iloc[0]) else short.iloc[0])
        raise ValueError(
            f"holding out trial(s) {trials} leaves object {_show(obj)} at pose {_show(pose)} "
            f"{n} training trial(s); the clusters need at least 2 per (object, pose)"
        )
    return grasps.loc[~held].reset_index(drop=True), grasps.loc[held].reset_index(drop=True)


def leave_one_trial_out(
    grasps: pd.DataFrame,
) -> Iterator[tuple[object, pd.DataFrame, pd.DataFrame]]:
    """Every trial held out in turn: ``(trial, train, test)`` for each trial value.

    Parameters
    ----------
    grasps : DataFrame
        A grasp table (columns ``object``, ``pose``, ``trial``).

    Yields
    ------
    trial, train, test
        The held-out trial value and :func:`split_trials`'s two parts.
    """
    for trial in sorted(pd.unique(grasps["trial"])):
        train, test = split_trials(grasps, [trial])
        yield trial, train, test
