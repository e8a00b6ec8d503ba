# ruff: noqa: ARG005 - every case takes the temporary folder; most do not need it
"""The bad-input table: every public loader, estimator, loop and the pipeline CLI.

Each :class:`Case` calls the package with one bad (or awkward but valid) input
and says what a researcher should get:

* an **error case** (``names``): an exception of a clear kind (ValueError,
  TypeError, FileNotFoundError, NotFittedError, RuntimeError, or the CLI's exit
  with a message) whose message names every string in ``names``;
* a **valid case** (``check``): an input that is legitimate and must give the
  right answer (``check(result)`` is True), derived by hand.

:func:`classify` sorts an outcome into ``clear`` (the error named the problem,
or the valid input gave the right answer), ``raw`` (another exception, or a
message that does not name it) and ``silent`` (accepted: a bad input taken as
good, or a wrong answer). ``tests/test_bad_inputs.py`` requires ``clear`` for
every case; ``benchmarks/count_bad_inputs.py`` counts the classes, also on an
older checkout of the package (cases marked ``new`` use functions that did not
exist before and are left out there).
"""

from __future__ import annotations

import contextlib
import io
import shutil
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Case:
    """One bad input."""

    id: str
    call: Callable[[Path], Any]
    names: tuple[str, ...] = ()
    check: Callable[[Any], bool] | None = None
    new: bool = False  # uses a function or argument added with the fix


class Accepted(Exception):
    """Raised by the stubbed notebook runner: the CLI accepted the input and ran a notebook."""


def _clear_kinds() -> tuple[type[BaseException], ...]:
    from sklearn.exceptions import NotFittedError

    return (ValueError, TypeError, FileNotFoundError, NotFittedError, RuntimeError)


def classify(case: Case, tmp: Path) -> tuple[str, str]:
    """Run one case: (``clear`` | ``raw`` | ``silent``, what happened)."""
    err_stream = io.StringIO()
    try:
        with warnings.catch_warnings(record=True) as caught, contextlib.redirect_stderr(err_stream):
            warnings.simplefilter("always")
            result = case.call(tmp)
    except Accepted:
        return "silent", "accepted: a notebook would have run"
    except SystemExit as exc:  # argparse
        message = err_stream.getvalue()
        if exc.code in (0, None):
            return "silent", "exit 0"
        return _named(case, message, "SystemExit")
    except _clear_kinds() as exc:
        if case.check is not None:  # a valid input must give its answer, not an error
            return "raw", f"refused a valid input: {type(exc).__name__}: {str(exc)[:160]}"
        return _named(case, str(exc), type(exc).__name__)
    except BaseException as exc:  # noqa: BLE001 - classifying every outcome is the point
        return "raw", f"{type(exc).__name__}: {str(exc)[:160]}"
    if case.check is not None:
        try:
            ok = bool(case.check(result))
        except Exception as exc:  # noqa: BLE001
            return "raw", f"check failed: {type(exc).__name__}: {exc}"
        return ("clear", "right answer") if ok else ("silent", f"wrong answer {result!r:.160}")
    for w in caught:
        if all(n.lower() in str(w.message).lower() for n in case.names):
            return "clear", f"warned {w.category.__name__}: {str(w.message)[:160]}"
    if isinstance(result, int) and not isinstance(result, bool) and result != 0:
        return _named(case, err_stream.getvalue(), f"exit {result}")
    return "silent", f"accepted, returned {type(result).__name__}"


def _named(case: Case, message: str, kind: str) -> tuple[str, str]:
    missing = [n for n in case.names if n.lower() not in message.lower()]
    text = f"{kind}: {message.strip()[:200]}"
    return ("raw", f"does not name {missing}; {text}") if missing else ("clear", text)


# ---------------------------------------------------------------------------------------------
# Helpers that build inputs


def _long(**cluster: Any) -> pd.DataFrame:
    values = cluster.get("values", [0, 1, 0, 2])
    return pd.DataFrame({"object": [1, 1, 2, 2], "pose": [1, 2, 1, 2], "cluster": values})


def _grasps(n_trials: int = 4, extra: dict[int, int] | None = None) -> pd.DataFrame:
    import sys

    sys.path.insert(0, str(ROOT / "tests"))
    from synthetic_grasps import make_grasps

    return make_grasps(n_objects=4, n_poses=3, n_trials=n_trials, n_sensors=4, extra_trials=extra)


def _csv(tmp: Path, frame: pd.DataFrame, name: str = "g.csv", **kwargs: Any) -> Path:
    path = tmp / name
    frame.to_csv(path, index=False, **kwargs)
    return path


def _load(tmp: Path, frame: pd.DataFrame, **kwargs: Any) -> pd.DataFrame:
    from hapnb.io.grasp_tables import load_grasp_table

    return load_grasp_table(_csv(tmp, frame), **kwargs)


def _describer(**params: Any) -> Any:
    from hapnb.strategies.descriptions import GraspDescriber

    return GraspDescriber(progress=False, **params)


_FITTED: dict[str, Any] = {}


def _fitted() -> tuple[Any, pd.DataFrame, pd.DataFrame]:
    if "d" not in _FITTED:
        g = _grasps(n_trials=5)
        train, test = g[g["trial"] < 4], g[g["trial"] == 4]
        _FITTED["d"] = (_describer(n_clusters=6).fit(train), train, test)
    return _FITTED["d"]


def _eig_grasps(labels: np.ndarray) -> float:
    from hapnb.strategies.optimum_gap import exact_grasps
    from hapnb.strategies.policies import EIGPolicy

    return float(exact_grasps(labels, EIGPolicy.from_labels(labels)).mean())


def _identify(labels: Any, truth: int = 0, **kw: Any) -> Any:
    from hapnb.strategies.evaluation import exact_measure, identify
    from hapnb.strategies.policies import IGPolicy

    return identify(
        labels, truth, exact_measure(labels), IGPolicy(labels), np.random.default_rng(0), **kw
    )


def _accuracy(labels: Any = ((0, 1), (1, 0)), n_trials: Any = 2, rng: Any = None, **kw: Any) -> Any:
    from hapnb.strategies.evaluation import accuracy_evaluation, exact_measure
    from hapnb.strategies.policies import IGPolicy

    rng = np.random.default_rng(0) if rng is None else rng
    labels = np.asarray(labels)
    return accuracy_evaluation(labels, exact_measure(labels), IGPolicy(labels), n_trials, rng, **kw)


def _efficiency(**kw: Any) -> Any:
    from hapnb.strategies.evaluation import efficiency_evaluation, exact_measure
    from hapnb.strategies.policies import IGPolicy

    labels = np.array([[0, 1], [1, 0]])
    return efficiency_evaluation(
        labels, exact_measure(labels), IGPolicy(labels), 1, np.random.default_rng(0), **kw
    )


def _project(tmp: Path) -> Path:
    root = tmp / "project"
    if not root.exists():
        shutil.copytree(ROOT / "data" / "external", root / "data" / "external")
        shutil.copy(ROOT / "pyproject.toml", root)
        shutil.copytree(ROOT / "notebooks", root / "notebooks")
    return root


def _cli(*argv: str) -> Callable[[Path], Any]:
    def call(tmp: Path) -> Any:
        import papermill as pm

        from hapnb import pipeline

        def refuse(*_args: Any, **_kwargs: Any) -> None:
            raise Accepted

        original = pm.execute_notebook
        pm.execute_notebook = refuse
        try:
            # In this process (one job), where papermill is stubbed.
            return pipeline.main(
                ["--root", str(_project(tmp)), "--no-report", "--jobs", "1", *argv]
            )
        finally:
            pm.execute_notebook = original

    return call


def _staircase(n: int) -> np.ndarray:
    return np.tril(np.ones((n, n), dtype=int))


# ---------------------------------------------------------------------------------------------
# The table


def _label_table_cases() -> list[Case]:
    from hapnb.io.published import label_table_from_long as lt

    return [
        Case(
            "labels-huge-ids-overflow",
            lambda t: lt(_long(values=[1e19, 2e19, 1e19, 1e19])),
            ("1e+19", "int64"),
        ),
        Case(
            "labels-huge-int-ids-overflow",
            lambda t: lt(_long(values=[10**19, 2 * 10**19, 10**19, 10**19])),
            ("10000000000000000000", "int64"),
        ),
        Case("labels-inf-id", lambda t: lt(_long(values=[np.inf, 1, 0, 2])), ("inf", "cluster")),
        Case(
            "labels-nan-object",
            lambda t: lt(_long().assign(object=[1, 1, np.nan, np.nan])),
            ("object", "missing"),
        ),
        Case(
            "labels-nan-pose",
            lambda t: lt(_long().assign(pose=[1, np.nan, 1, np.nan])),
            ("pose", "missing"),
        ),
        Case(
            "labels-object-col-is-pose-col",
            lambda t: lt(_long(), pose_col="object"),
            ("object_col", "pose_col"),
        ),
        Case("labels-not-a-frame", lambda t: lt([[1, 1, 0]]), ("DataFrame",)),
        Case("labels-string-cluster", lambda t: lt(_long(values=["a", 1, 0, 2])), ("'a'",)),
        Case("labels-fractional-cluster", lambda t: lt(_long(values=[1.5, 1, 0, 2])), ("1.5",)),
        Case(
            "labels-bool-cluster",
            lambda t: lt(_long(values=[True, False, True, True])),
            ("cluster", "boolean"),
        ),
        Case(
            "labels-duplicate-pair",
            lambda t: lt(_long().assign(pose=[1, 1, 1, 2])),
            ("object 1", "pose 1"),
        ),
        Case("labels-missing-column", lambda t: lt(_long().drop(columns="cluster")), ("cluster",)),
        Case("labels-missing-pose", lambda t: lt(_long().iloc[:3]), ("object 2", "pose 2")),
        Case(
            "labels-pose-order-kept",
            lambda t: lt(_long().assign(pose=["top", "side", "top", "side"])),
            check=lambda r: list(r.columns) == ["top", "side"],
        ),
    ]


def _information_cases() -> list[Case]:
    from hapnb.strategies.gains import choose_pose_ig, information_gain, pose_gain_summary

    return [
        Case(
            "ig-nan-label",
            lambda t: information_gain([[0.0, 1.0], [np.nan, 1.0]]),
            ("missing", "row 1"),
        ),
        Case(
            "ig-duplicate-candidates",
            lambda t: information_gain([[0, 1], [1, 1], [1, 0]], [0, 0, 1]),
            ("candidate index 0", "more than once"),
        ),
        Case(
            "ig-float-candidates",
            lambda t: information_gain([[0, 1], [1, 1]], [0.5]),
            ("candidates",),
        ),
        Case(
            "ig-candidate-out-of-range",
            lambda t: information_gain([[0, 1], [1, 1]], [5]),
            ("out of range", "5"),
        ),
        Case("ig-1d-labels", lambda t: information_gain([0, 1, 2]), ("2-d",)),
        Case("ig-empty-labels", lambda t: information_gain(np.zeros((0, 3))), ("empty",)),
        Case(
            "ig-mixed-labels",
            lambda t: information_gain(np.array([[0, "a"], [None, 1]], dtype=object)),
            ("missing",),
        ),
        Case(
            "ig-incomparable-labels",
            lambda t: information_gain(np.array([[0, "a"], [1.5, 1]], dtype=object)),
            ("cannot be compared",),
        ),
        Case(
            "ig-available-shape",
            lambda t: choose_pose_ig([[0, 1], [1, 1]], None, [True]),
            ("available",),
        ),
        Case(
            "ig-negative-ids",
            lambda t: pose_gain_summary([[0, -1], [0, 0], [1, 1], [1, 2]]),
            check=lambda r: np.allclose(
                r[0], pose_gain_summary([[0, 0], [0, 1], [2, 2], [2, 3]])[0]
            ),
        ),
    ]


def _strategy_cases() -> list[Case]:
    from hapnb.strategies.identifiers import BayesIdentifier
    from hapnb.strategies.likelihood import one_hot_likelihood

    return [
        Case(
            "eig-negative-ids-wrong-grasps",
            lambda t: _eig_grasps(np.array([[0, -1], [0, 0], [1, 1], [1, 2]])),
            check=lambda r: r == 1.0,
        ),  # pose 2 tells all four apart: one grasp each
        Case(
            "eig-negative-id-first-pose",
            lambda t: _eig_grasps(np.array([[-1, 0], [0, 0], [1, 1]])),
            check=lambda r: r == 1.0,
        ),  # pose 1 holds three distinct ids
        Case(
            "eig-huge-ids",
            lambda t: _eig_grasps(np.array([[0, 10**12], [0, 0]])),
            check=lambda r: r == 1.0,
        ),
        Case(
            "onehot-negative-id",
            lambda t: one_hot_likelihood([[0, -1], [1, 0]]),
            ("-1", "negative"),
        ),
        Case(
            "onehot-float-ids", lambda t: one_hot_likelihood([[0.5, 1.0], [1.0, 0.0]]), ("integer",)
        ),
        Case(
            "onehot-huge-id", lambda t: one_hot_likelihood([[0, 2**40], [1, 0]]), ("1099511627776",)
        ),
        Case(
            "bayes-confidence-above-one",
            lambda t: BayesIdentifier(np.full((1, 2, 2), 0.5), confidence=1.5),
            ("confidence",),
        ),
    ]


def _identification_cases() -> list[Case]:
    return [
        Case(
            "identify-float-labels-truncated",
            lambda t: _identify([[0.5, 1.5], [0.5, 2.5]], truth=0),
            check=lambda r: r.answer == 0,
        ),
        Case(
            "identify-string-labels",
            lambda t: _identify([["a", "b"], ["a", "c"]], truth=1),
            check=lambda r: r.answer == 1,
        ),
        Case("identify-nan-labels", lambda t: _identify([[0.0, np.nan], [0.0, 1.0]]), ("missing",)),
        Case(
            "identify-truth-out-of-range",
            lambda t: _identify([[0, 1], [1, 0]], truth=2),
            ("truth", "2"),
        ),
        Case(
            "identify-truth-fraction",
            lambda t: _identify([[0, 1], [1, 0]], truth=0.5),
            ("truth", "0.5"),
        ),
        Case(
            "identify-rng-is-a-seed",
            lambda t: __import__("hapnb.strategies.evaluation", fromlist=["identify"]).identify(
                [[0, 1], [1, 0]], 0, lambda o, p: 0, lambda *a: 0, 7
            ),
            ("rng", "Generator"),
        ),
        Case("accuracy-fractional-trials", lambda t: _accuracy(n_trials=2.5), ("n_trials", "2.5")),
        Case("accuracy-zero-trials", lambda t: _accuracy(n_trials=0), ("n_trials", "0")),
        Case("accuracy-rng-is-a-seed", lambda t: _accuracy(rng=3), ("rng", "Generator")),
        Case(
            "accuracy-names-length", lambda t: _accuracy(object_names=["a"]), ("object_names", "1")
        ),
        Case("accuracy-object-out-of-range", lambda t: _accuracy(objects=[9]), ("9",)),
        Case("accuracy-object-fraction", lambda t: _accuracy(objects=[0.7]), ("0.7",)),
        Case("efficiency-zero-attempts", lambda t: _efficiency(max_attempts=0), ("max_attempts",)),
    ]


def _reference_cases() -> list[Case]:
    from hapnb.strategies.references import expected_random_grasps, optimal_policy

    return [
        Case(
            "optimal-identity-18-unbounded",
            lambda t: optimal_policy(np.eye(18, dtype=int)),
            ("max_states", "18 x 18"),
        ),
        Case(
            "optimal-staircase-1200-recursion",
            lambda t: optimal_policy(_staircase(1200)),
            ("max_states",),
        ),
        Case(
            "optimal-max-states-zero",
            lambda t: optimal_policy([[0, 1]], max_states=0),
            ("max_states",),
            new=True,
        ),
        Case(
            "random-too-many-poses",
            lambda t: expected_random_grasps(np.zeros((2, 21), dtype=int)),
            ("20 poses",),
        ),
    ]


def _loader_cases() -> list[Case]:
    from hapnb.io.grasp_tables import load_grasp_table

    g = _grasps()
    renamed = g.rename(columns={"object": "item"})
    return [
        Case(
            "load-sensors-include-object",
            lambda t: _load(t, renamed, object_col="item", sensor_columns=["item", "s01"]),
            ("item",),
        ),
        Case(
            "load-item-beside-object",
            lambda t: _load(t, renamed.assign(object=1), object_col="item"),
            ("'object'", "'item'"),
        ),
        Case(
            "load-object-col-is-pose-col",
            lambda t: _load(t, g, object_col="pose"),
            ("object_col", "pose_col"),
        ),
        Case(
            "load-latin1",
            lambda t: load_grasp_table(_csv(t, g.assign(object="caf\u00e9"), encoding="latin-1")),
            ("encoding",),
        ),
        Case(
            "load-corrupt-parquet",
            lambda t: (
                (t / "bad.parquet").write_bytes(b"PAR1 not really")
                and load_grasp_table(t / "bad.parquet")
            ),
            ("bad.parquet", "parquet"),
        ),
        Case("load-semicolon-csv", lambda t: load_grasp_table(_csv(t, g, sep=";")), ("sep", ";")),
        Case("load-missing-file", lambda t: load_grasp_table(t / "nope.csv"), ("nope.csv",)),
        Case("load-folder", load_grasp_table, ("folder",)),
        Case(
            "load-empty-file",
            lambda t: (t / "e.csv").write_text("") or load_grasp_table(t / "e.csv"),
            ("empty",),
        ),
        Case(
            "load-text-sensor",
            lambda t: _load(t, g.assign(s02=g["s02"].astype(object).where(g.index != 5, "x"))),
            ("s02", "'x'"),
        ),
        Case(
            "load-nan-object",
            lambda t: _load(t, g.assign(object=g["object"].where(g.index != 2))),
            ("object", "missing"),
        ),
        Case(
            "load-sensor-columns-string",
            lambda t: _load(t, g, sensor_columns="s01"),
            ("sensor_columns",),
        ),
        Case(
            "load-uneven-trials-said-up-front",
            lambda t: _load(t, _grasps(extra={1: 1})),
            ("obj-01", "trial"),
        ),
        Case(
            "load-pose-order-kept",
            lambda t: _load(t, g),
            check=lambda r: list(pd.unique(r["pose"])) == list(pd.unique(g["pose"])),
        ),
        Case(
            "fit-two-trials-one-held-out",
            lambda t: _describer(n_clusters=3).fit(_grasps(n_trials=2).query("trial == 0")),
            ("single trial", "held out"),
        ),
        Case(
            "split-two-trials",
            lambda t: __import__("hapnb.io.grasp_tables", fromlist=["x"]).split_last_trial(
                _grasps(n_trials=2)
            ),
            ("2 trial", "at least 3"),
            new=True,
        ),
    ]


def _describer_cases() -> list[Case]:
    g = _grasps()

    def fitted_predict(frame: pd.DataFrame) -> Any:
        return _fitted()[0].predict(frame)

    return [
        Case("describer-predict-before-fit", lambda t: _describer().predict(g), ("fit",)),
        Case(
            "describer-fractional-k",
            lambda t: _describer(n_clusters=2.7).fit(g),
            ("n_clusters", "2.7"),
        ),
        Case(
            "describer-unknown-k",
            lambda t: _describer(n_clusters="auto").fit(g),
            ("n_clusters", "auto"),
        ),
        Case("describer-k-range-zero", lambda t: _describer(k_range=(0, 5)).fit(g), ("k_range",)),
        Case(
            "describer-k-range-one-value", lambda t: _describer(k_range=(5,)).fit(g), ("k_range",)
        ),
        Case(
            "describer-n-init-zero",
            lambda t: _describer(n_clusters=3, n_init=0).fit(g),
            ("n_init",),
        ),
        Case(
            "describer-negative-seed",
            lambda t: _describer(n_clusters=3, random_state=-1).fit(g),
            ("random_state",),
        ),
        Case(
            "describer-noise-share-above-one",
            lambda t: _describer(n_clusters=3, max_noise_share=2).fit(g),
            ("max_noise_share",),
        ),
        Case("describer-fit-array", lambda t: _describer().fit(g.to_numpy()), ("DataFrame",)),
        Case(
            "describer-predict-missing-column",
            lambda t: fitted_predict(g.drop(columns="s01")),
            ("s01",),
        ),
        Case(
            "describer-predict-nan",
            lambda t: fitted_predict(g.assign(s01=np.nan)),
            ("missing", "s01"),
        ),
        Case("describer-predict-text", lambda t: fitted_predict(g.assign(s01="high")), ("s01",)),
        Case(
            "describer-pose-order-kept",
            lambda t: _describer(n_clusters=3).fit(g),
            check=lambda r: list(r.descriptions_.columns) == list(pd.unique(g["pose"])),
        ),
    ]


def _held_out_cases() -> list[Case]:
    from hapnb.strategies.descriptions import identify_held_out

    def held(mutate: Callable[[pd.DataFrame], pd.DataFrame], **kw: Any) -> Any:
        d, _, test = _fitted()
        return identify_held_out(d, mutate(test), **kw)

    return [
        Case(
            "held-out-two-per-pair",
            lambda t: held(lambda f: pd.concat([f, f.iloc[:1]])),
            ("obj-00", "pose"),
        ),
        Case("held-out-missing-pose", lambda t: held(lambda f: f.iloc[1:]), ("obj-00", "top")),
        Case(
            "held-out-unknown-object",
            lambda t: held(lambda f: f.assign(object=f["object"].replace("obj-00", "obj-zz"))),
            ("obj-zz",),
        ),
        Case(
            "held-out-unfitted", lambda t: identify_held_out(_describer(), _fitted()[2]), ("fit",)
        ),
        Case(
            "held-out-unknown-strategy",
            lambda t: held(lambda f: f, strategy="bayes"),
            ("strategy", "bayes"),
            new=True,
        ),
        Case(
            "held-out-unknown-name",
            lambda t: held(lambda f: f, objects=["obj-99"]),
            ("obj-99",),
            new=True,
        ),
        Case(
            "held-out-names-out",
            lambda t: held(lambda f: f, strategy="bayes+eig"),
            check=lambda r: (
                set(r["predicted"].dropna()) <= {"obj-00", "obj-01", "obj-02", "obj-03"}
            ),
            new=True,
        ),
    ]


def _cli_cases() -> list[Case]:
    return [
        Case(
            "cli-only-misspelt",
            _cli("--only", "01-table1-datset.ipynb"),
            ("01-table1-datset.ipynb", "01-table1-dataset.ipynb"),
        ),
        Case("cli-only-empty", _cli("--only"), ("--only",)),
        Case(
            "cli-p-not-an-int",
            _cli("--only", "03-figure6-grasps.ipynb", "-p", "n_trials", "abc"),
            ("n_trials", "abc", "int"),
        ),
        Case(
            "cli-p-fractional-int",
            _cli("--only", "03-figure6-grasps.ipynb", "-p", "n_trials", "2.5"),
            ("n_trials", "2.5", "int"),
        ),
        Case(
            "cli-p-negative-seed",
            _cli("--only", "03-figure6-grasps.ipynb", "-p", "seed", "-1"),
            ("seed", "-1"),
        ),
        Case(
            "cli-p-undeclared",
            _cli("--only", "06-your-own-data.ipynb", "-p", "holdout_trial", "9"),
            ("holdout_trial",),
        ),
        Case(
            "cli-p-twice",
            _cli("--only", "03-figure6-grasps.ipynb", "-p", "seed", "1", "-p", "seed", "2"),
            ("seed",),
        ),
        Case(
            "cli-report-only-with-only",
            _cli("--report-only", "--only", "03-figure6-grasps.ipynb"),
            ("--only",),
        ),
    ]


# --- The kinds an independent trial of new users' inputs found (shapes, domains, types,
# files, catalogues, late failures); every one answered before any work.


def _lik(n_actions: int = 2, n_hyp: int = 3, n_obs: int = 2, row_sum: float = 1.0) -> np.ndarray:
    lik = np.full((n_actions, n_hyp, n_obs), 1.0 / n_obs)
    lik[0] = np.eye(n_hyp, n_obs) * 0.8 + 0.2 / n_obs if n_obs >= n_hyp else lik[0]
    return lik * row_sum


def _run(identifier: Any, policy: Any = None, **kw: Any) -> Any:
    from hapnb.strategies.loop import run
    from hapnb.strategies.policies import RandomPolicy

    args = {"n_actions": 2, "budget": 2, **kw}
    rng = args.pop("rng", np.random.default_rng(0))
    measure = args.pop("measure", lambda truth, action: 0)
    return run(identifier, policy or RandomPolicy(), measure, 0, rng, **args)


def _bayes(**kw: Any) -> Any:
    from hapnb.strategies.identifiers import BayesIdentifier

    return BayesIdentifier(kw.pop("likelihood", _lik(n_obs=3)), **kw)


def _votes(tau: Any = 0.15, n_classes: int = 72, n_groups: int = 72) -> Any:
    from hapnb.beams.method import VotesIdentifier

    return VotesIdentifier(np.full((4, n_classes), 1.0 / n_classes), np.arange(n_groups), tau)


def _problem() -> Any:
    from hapnb.beams.method import BeamProblem

    n = 72
    return BeamProblem(
        ["A", "B"],
        [f"{b}@{a}" for b in "AB" for a in range(-170, 190, 10)],
        np.arange(n),
        (np.arange(n)[:, None] // 36) * 36 + (np.arange(n)[:, None] + np.arange(36)) % 36,
        np.random.default_rng(0).random((n, 36, 3)),
    )


def _beam(**kw: Any) -> Any:
    from hapnb.beams.method import identify_beam

    args = {"votes": np.eye(72), "beam": "A", "start_aoa": 0, "tau": 0.5, **kw}
    return identify_beam(_problem(), **args)


def _learn(**kw: Any) -> Any:
    from hapnb.strategies.likelihood import learn_likelihood

    args = {"observations": np.array([[[0, 1], [1, 1]], [[1, 0], [0, 0]]]), "n_clusters": 2}
    return learn_likelihood(**{**args, **kw})


def _catalogue(tmp: Path, sections: str, extra: str = "") -> Any:
    from hapnb.sim.catalogue import load_catalogue

    path = tmp / "cat.toml"
    path.write_text(
        'name = "mine"\n[poses]\nheights_mm = [0.0, 50.0]\nangles_deg = [0.0, 90.0]\n'
        "[materials]\nwood = { stiffness_kpa = 1.0e6, friction = 0.5, density = 600.0 }\n"
        f'[[objects]]\nid = "cup-7"\nmaterial = "wood"\nsections = {sections}\n{extra}'
    )
    return load_catalogue(path)


def _with_env(name: str, value: str, call: Callable[[], Any]) -> Any:
    import os

    old = os.environ.get(name)
    os.environ[name] = value
    try:
        return call()
    finally:
        if old is None:
            del os.environ[name]
        else:
            os.environ[name] = old


def _shape_cases() -> list[Case]:
    from hapnb.strategies.evaluation import evaluate
    from hapnb.strategies.gains import expected_information_gain_exact
    from hapnb.strategies.identifiers import EliminationIdentifier
    from hapnb.strategies.policies import EIGPolicy
    from hapnb.strategies.ties import first_best

    table3 = np.array([[0, 1], [1, 0], [1, 1]])
    return [
        Case(
            "eig-likelihood-of-4-on-a-3-object-table",
            lambda t: _run(EliminationIdentifier(table3), EIGPolicy(_lik(n_hyp=4, n_obs=4))),
            ("belief", "4"),
        ),
        Case(
            "eig-2-actions-run-with-3",
            lambda t: _run(_bayes(), EIGPolicy(_lik(n_obs=3)), n_actions=3),
            ("available", "3", "2"),
        ),
        Case(
            "bayes-groups-wrong-length",
            lambda t: _bayes(groups=np.array([0, 1])),
            ("groups", "2", "3"),
        ),
        Case(
            "elimination-groups-wrong-length",
            lambda t: EliminationIdentifier(table3, groups=np.array([0, 0, 1, 1])),
            ("groups", "4", "3"),
        ),
        Case(
            "votes-72-classes-groups-36",
            lambda t: _votes(n_groups=36),
            ("groups", "36", "72"),
        ),
        Case("votes-not-36-per-beam", lambda t: _votes(n_classes=40, n_groups=40), ("40", "36")),
        Case(
            "measure-returns-unknown-cluster",
            lambda t: _run(_bayes(), measure=lambda truth, action: 7),
            ("observation", "7"),
        ),
        Case(
            "evaluate-groups-wrong-length",
            lambda t: evaluate(
                _bayes(),
                EIGPolicy(_lik(n_obs=3)),
                lambda h, a: 0,
                [0],
                np.random.default_rng(0),
                n_actions=2,
                budget=2,
                groups=[0, 1],
            ),
            ("groups", "2", "3"),
        ),
        Case("beam-votes-wrong-shape", lambda t: _beam(votes=np.eye(36)), ("votes", "72")),
        Case(
            "learn-id-beyond-n-clusters",
            lambda t: _learn(n_clusters=1),
            ("observations", "1"),
        ),
        Case(
            "eig-exact-belief-wrong-length",
            lambda t: expected_information_gain_exact(np.ones(3) / 3, np.eye(2, dtype=int)),
            ("belief", "3"),
        ),
        Case(
            "exact-grasps-1d-labels",
            lambda t: __import__("hapnb.strategies.optimum_gap", fromlist=["x"]).exact_grasps(
                np.array([0, 1]), EIGPolicy(_lik())
            ),
            ("labels", "2-D"),
        ),
        Case(
            "first-best-order-wrong-length",
            lambda t: first_best([1.0, 1.0, 0.0], order=[1, 0]),
            ("order",),
        ),
    ]


def _domain_cases() -> list[Case]:
    from hapnb.beams.method import threshold_sweep
    from hapnb.strategies.identifiers import BayesIdentifier
    from hapnb.strategies.likelihood import kernel_spread
    from hapnb.strategies.planning import (
        ExactPolicy,
        ExpectedRolloutPolicy,
        SampledRolloutPolicy,
        likely_outcomes,
    )
    from hapnb.strategies.policies import EIGPolicy, RandomPolicy, StartAt

    return [
        Case("tau-above-one", lambda t: _votes(tau=1.5), ("tau", "1.5")),
        Case("tau-nan", lambda t: _votes(tau=float("nan")), ("tau", "nan")),
        Case("tau-negative", lambda t: _votes(tau=-0.2), ("tau", "-0.2")),
        Case("beam-tau-above-one", lambda t: _beam(tau=1.5), ("tau", "1.5")),
        Case("run-budget-zero", lambda t: _run(_bayes(), budget=0), ("budget", "0")),
        Case("run-budget-negative", lambda t: _run(_bayes(), budget=-1), ("budget", "-1")),
        Case("learn-alpha-negative", lambda t: _learn(alpha=-0.5), ("alpha", "-0.5")),
        Case(
            "bayes-rows-sum-to-0.2",
            lambda t: BayesIdentifier(_lik(row_sum=0.2)),
            ("likelihood", "0.2"),
        ),
        Case(
            "eig-rows-sum-to-1.8",
            lambda t: EIGPolicy(_lik(row_sum=1.8)),
            ("likelihood", "1.8"),
        ),
        Case(
            "bayes-negative-probability",
            lambda t: BayesIdentifier(_lik() * np.array([1.5, -0.5])),
            ("likelihood", "negative"),
        ),
        Case(
            "rollout-horizon-zero",
            lambda t: SampledRolloutPolicy(_lik(), horizon=0),
            ("horizon", "0"),
        ),
        Case(
            "rollout-confidence-above-one",
            lambda t: SampledRolloutPolicy(_lik(), confidence=1.5),
            ("confidence", "1.5"),
        ),
        Case(
            "rollout-prune-one", lambda t: SampledRolloutPolicy(_lik(), prune=1.0), ("prune", "1")
        ),
        Case(
            "summed-rollout-mass-zero",
            lambda t: ExpectedRolloutPolicy(_lik(), mass=0.0),
            ("mass", "0"),
        ),
        Case("likely-outcomes-mass-two", lambda t: likely_outcomes(np.eye(2), 2.0), ("mass", "2")),
        Case(
            "exact-max-states-zero",
            lambda t: ExactPolicy([[0, 1], [1, 0]], max_states=0),
            ("max_states", "0"),
        ),
        Case(
            "eig-cost-negative",
            lambda t: EIGPolicy(_lik(), cost=lambda previous, action: -1.0),
            ("cost", "-1"),
        ),
        Case("beam-start-aoa-5", lambda t: _beam(start_aoa=5), ("start_aoa", "5")),
        Case("beam-max-glances-zero", lambda t: _beam(max_glances=0), ("max_glances", "0")),
        Case(
            "start-at-negative",
            lambda t: StartAt(RandomPolicy(), first=-1),
            ("first", "-1"),
        ),
        Case(
            "start-at-beyond-the-actions",
            lambda t: _run(_bayes(), StartAt(RandomPolicy(), first=5)),
            ("first", "5"),
        ),
        Case(
            "paired-ratio-no-resamples",
            lambda t: __import__("hapnb.strategies.evaluation", fromlist=["x"]).paired_ratio(
                [1, 2], [2, 3], n_boot=0
            ),
            ("n_boot", "0"),
        ),
        Case(
            "bank-pool-of-not-callable",
            lambda t: __import__("hapnb.strategies.evaluation", fromlist=["x"]).BankDraws(
                [np.arange(3)], 0, np.random.default_rng(0)
            ),
            ("pool_of",),
        ),
        Case(
            "turn-cost-zero-step",
            lambda t: __import__("hapnb.strategies.planning", fromlist=["x"]).TurnCost(
                2.0, 0.1, step=0.0
            ),
            ("step", "0"),
        ),
        Case(
            "ig-negative-tolerance",
            lambda t: __import__("hapnb.strategies.gains", fromlist=["x"]).choose_pose_ig(
                [[0, 1], [1, 1]], tol=-1.0
            ),
            ("tol", "-1"),
        ),
        Case(
            "spread-bandwidth-negative",
            lambda t: kernel_spread(np.eye(3), -1.0),
            ("bandwidth", "-1"),
        ),
        Case(
            "sweep-tau-above-one",
            lambda t: threshold_sweep(_problem(), np.eye(72), taus=(0.2, 1.5), progress=False),
            ("taus", "1.5"),
        ),
    ]


def _type_cases() -> list[Case]:
    from hapnb.strategies.evaluation import evaluate
    from hapnb.strategies.planning import RolloutPolicy
    from hapnb.strategies.policies import EIGPolicy
    from hapnb.strategies.references import optimal_policy

    def evaluate_n(n: Any) -> Any:
        return evaluate(
            _bayes(),
            EIGPolicy(_lik(n_obs=3)),
            lambda h, a: h,
            [0, 1],
            np.random.default_rng(0),
            n_actions=2,
            budget=2,
            n_trials=n,
        )

    return [
        Case("run-rng-is-a-seed", lambda t: _run(_bayes(), rng=42), ("rng", "Generator")),
        Case(
            "evaluate-rng-is-a-seed",
            lambda t: evaluate(
                _bayes(), EIGPolicy(_lik(n_obs=3)), lambda h, a: 0, [0], 42, n_actions=2, budget=2
            ),
            ("rng", "Generator"),
        ),
        Case("run-measure-not-callable", lambda t: _run(_bayes(), measure=5), ("measure", "5")),
        Case("run-n-actions-float", lambda t: _run(_bayes(), n_actions=2.0), ("n_actions", "2.0")),
        Case(
            "rollout-depth-fraction",
            lambda t: RolloutPolicy([[0, 1], [1, 0]], depth=1.5),
            ("depth", "1.5"),
        ),
        Case(
            "bayes-confidence-text",
            lambda t: _bayes(confidence="high"),
            ("confidence", "'high'"),
        ),
        Case(
            "optimal-max-states-numpy-int",
            lambda t: optimal_policy([[0, 1], [1, 0]], max_states=np.int64(1000)).total_grasps,
            check=lambda r: r == 2,
        ),
        Case(
            "rollout-depth-numpy-int",
            lambda t: RolloutPolicy([[0, 0], [0, 1], [1, 1]], depth=np.int64(2)).mean_grasps,
            check=lambda r: r == 5 / 3,
        ),  # pose 1 first splits {0} | {1, 2}: 1, 2 and 2 grasps
        Case(
            "evaluate-numpy-int-trials",
            lambda t: len(evaluate_n(np.int64(3))),
            check=lambda r: r == 6,
        ),
    ]


def _file_cases() -> list[Case]:
    import gzip

    from hapnb.io.grasp_tables import load_grasp_table

    g = _grasps()
    zeros = g.assign(object=g["object"].str.replace("obj-", "0"))  # "00", "01", ...

    def gz(t: Path, name: str) -> Path:
        (t / name).write_bytes(gzip.compress(g.to_csv(index=False).encode()))
        return t / name

    def twice(t: Path) -> Any:
        path = _csv(t, g)
        lines = path.read_text().splitlines()
        lines[0] = lines[0].replace("s02", "s01")
        path.write_text("\n".join(lines) + "\n")
        return load_grasp_table(path)

    return [
        Case(
            "load-leading-zero-ids-kept",
            lambda t: _load(t, zeros),
            check=lambda r: sorted(set(r["object"])) == ["000", "001", "002", "003"],
        ),
        Case(
            "load-integer-ids-stay-integers",
            lambda t: _load(t, g.assign(object=g["object"].str[-1].astype(int) + 1)),
            check=lambda r: sorted(set(r["object"])) == [1, 2, 3, 4],
        ),
        Case(
            "load-saved-with-its-index",
            lambda t: load_grasp_table(g.to_csv(t / "i.csv") or t / "i.csv"),
            ("Unnamed: 0", "index"),
        ),
        Case("load-duplicated-header", twice, ("s01", "twice")),
        Case(
            "load-sensor-listed-twice",
            lambda t: _load(t, g, sensor_columns=["s01", "s01", "s02"]),
            ("s01", "more than once"),
        ),
        Case(
            "load-gzip-bytes-named-csv",
            lambda t: load_grasp_table(gz(t, "z.csv")),
            ("z.csv", "gzip"),
        ),
        Case(
            "load-csv-gz-read",
            lambda t: load_grasp_table(gz(t, "z.csv.gz")),
            check=lambda r: len(r) == len(g),
        ),
        Case(
            "load-comma-file-read-with-semicolon",
            lambda t: load_grasp_table(_csv(t, g), sep=";"),
            ("sep=','",),
        ),
    ]


def _catalogue_cases() -> list[Case]:
    from hapnb.sim.cache import ENV_VAR, cache_dir, load

    bowtie = '[{ shape = "polygon", vertices = [[0, 0], [10, 10], [10, 0], [0, 20]] }, "e"]'
    e = '\n[shapes]\ne = { shape = "empty" }\n'

    def zero_byte(t: Path) -> Any:
        (t / "k.pkl").write_bytes(b"")
        return load(t, "k")

    def out_cli(module: str, *argv: str) -> Callable[[Path], Any]:
        def call(t: Path) -> Any:
            (t / "file").write_text("")
            main = __import__(f"hapnb.objects.{module}", fromlist=["main"]).main
            return main([*argv, "--root", str(_project(t)), "--out", str(t / "file" / "x.csv")])

        return call

    return [
        Case(
            "catalogue-self-intersecting-polygon",
            lambda t: _catalogue(t, bowtie, e),
            ("cup-7", "intersects"),
        ),
        Case(
            "catalogue-difference-without-cut",
            lambda t: _catalogue(t, '[{ shape = "difference", base = "e" }, "e"]', e),
            ("cup-7", "cut"),
        ),
        Case(
            "catalogue-union-without-parts",
            lambda t: _catalogue(t, '[{ shape = "union" }, "e"]', e),
            ("cup-7", "parts"),
        ),
        Case(
            "catalogue-radius-is-text",
            lambda t: _catalogue(t, '[{ shape = "circle", r = "ten" }, "e"]', e),
            ("cup-7", "r", "'ten'"),
        ),
        Case(
            "catalogue-section-materials-short",
            lambda t: _catalogue(t, '["e", "e"]', 'section_materials = ["wood"]' + e),
            ("cup-7", "section_materials", "2"),
        ),
        Case(
            "catalogue-aoa-collected-text",
            lambda t: _catalogue(t, '["e", "e"]', 'aoa_collected = ["zero", 10]' + e),
            ("cup-7", "aoa_collected", "'zero'"),
        ),
        Case(
            "catalogue-valid-polygon",
            lambda t: _catalogue(
                t, '[{ shape = "polygon", vertices = [[0, 0], [20, 0], [0, 20]] }, "e"]', e
            ),
            check=lambda r: r.objects[0].id == "cup-7",
        ),
        Case(
            "cache-variable-is-a-file",
            lambda t: (t / "f").write_text("") or _with_env(ENV_VAR, str(t / "f"), cache_dir),
            (ENV_VAR, "is a file"),
        ),
        Case("cache-zero-byte-entry", zero_byte, ("damaged", "k.pkl")),
        Case(
            "training-curve-out-under-a-file",
            out_cli("training_curve", "--sizes", "1"),
            ("--out", "is a file"),
        ),
        Case(
            "prediction-spread-out-under-a-file",
            out_cli("prediction_spread", "--realisations", "1"),
            ("--out", "is a file"),
        ),
        Case(
            "cli-list-parameter-with-text",
            _cli("--only", "08-comparison-objects.ipynb", "-p", "sensor_levels", "[1.0, 'x']"),
            ("sensor_levels", "'x'", "float"),
        ),
    ]


def _reading_model() -> Any:
    """A Gaussian reading model of two classes in two features, fitted once."""
    from hapnb.strategies.reading_likelihood import Candidate, fit_reading_likelihood

    rng = np.random.default_rng(0)
    x = np.r_[rng.normal(0, 1, (20, 2)), rng.normal(3, 1, (20, 2))]
    return fit_reading_likelihood(x, np.repeat([0, 1], 20), candidates=[Candidate("gaussian")])[0]


def _practice() -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(1)
    return rng.normal(0, 1, (12, 2)), np.repeat([0, 1], 6)


def _reading_cases() -> list[Case]:
    """The reading-vector identifier, its EIG and the reliability tables."""
    from hapnb.strategies.reading_identifier import (
        ReadingEIGPolicy,
        ReadingGain,
        ReadingIdentifier,
        class_table,
    )
    from hapnb.strategies.reading_likelihood import (
        Candidate,
        ReadingLikelihood,
        fit_reading_likelihood,
        held_out_class_log_loss,
        held_out_log_likelihood,
    )
    from hapnb.strategies.reliability import (
        posterior_steps,
        reliability_frame,
        reliability_summary,
        reliability_table,
        stopped_at,
    )

    x, y = _practice()
    table = np.array([[0], [1]])
    one = [(np.array([0.5, 0.995]), np.array([False, True]))]
    return [
        Case(
            "reading-kernel-bandwidth-0",
            lambda t: Candidate("kernel", 0.0),
            ("kernel", "0"),
            new=True,
        ),
        Case(
            "reading-student-t-nu-2",
            lambda t: Candidate("student-t", 2.0),
            ("student-t", "2"),
            new=True,
        ),
        Case(
            "reading-bandwidth-text",
            lambda t: Candidate("kernel", "wide"),
            ("kernel", "wide"),
            new=True,
        ),
        Case(
            "reading-gaussian-with-parameter",
            lambda t: Candidate("gaussian", 0.5),
            ("gaussian", "0.5"),
            new=True,
        ),
        Case(
            "reading-candidates-a-string",
            lambda t: fit_reading_likelihood(x, y, candidates="kernel"),
            ("candidates", "'kernel'"),
            new=True,
        ),
        Case(
            "reading-n-classes-text",
            lambda t: fit_reading_likelihood(x, y, n_classes="2"),
            ("n_classes", "'2'"),
            new=True,
        ),
        Case(
            "reading-spreads-text",
            lambda t: fit_reading_likelihood(x, y, rivals=[0, 0], spreads=["wide"]),
            ("spreads[0]", "'wide'"),
            new=True,
        ),
        Case(
            "reading-held-out-candidate-a-string",
            lambda t: held_out_log_likelihood(x, y, "gaussian"),
            ("candidate", "'gaussian'"),
            new=True,
        ),
        Case(
            "reading-held-out-spread-negative",
            lambda t: held_out_class_log_loss(x, y, Candidate("gaussian"), [0, 0], spreads=[-1.0]),
            ("spreads[0]", "-1"),
            new=True,
        ),
        Case(
            "reading-model-not-fitted",
            lambda t: ReadingLikelihood(Candidate("gaussian")).log_density([[0.0, 0.0]]),
            ("not fitted", "fit"),
            new=True,
        ),
        Case(
            "reading-of-5-features-for-a-2-feature-model",
            lambda t: _reading_model().log_density(np.ones((3, 5))),
            ("readings", "5", "2"),
            new=True,
        ),
        Case(
            "reading-class-outside-the-model",
            lambda t: _reading_model().log_density([[0.0, 0.0]], [5]),
            ("classes", "5", "0..1"),
            new=True,
        ),
        Case(
            "reading-with-a-missing-value",
            lambda t: _reading_model().log_density([[np.nan, 1.0]]),
            ("readings", "nan"),
            new=True,
        ),
        Case(
            "reading-identifier-action-outside",
            lambda t: ReadingIdentifier(_reading_model(), table).update(3, [0.0, 0.0]),
            ("action", "3", "0..0"),
            new=True,
        ),
        Case(
            "reading-identifier-observation-of-3",
            lambda t: ReadingIdentifier(_reading_model(), table).update(0, [0.0, 0.0, 0.0]),
            ("observation", "3", "2"),
            new=True,
        ),
        Case(
            "reading-identifier-groups-as-text",
            lambda t: ReadingIdentifier(_reading_model(), table, groups=["a", "b"]),
            ("groups",),
            new=True,
        ),
        Case(
            "reading-identifier-confidence-text",
            lambda t: ReadingIdentifier(_reading_model(), table, confidence="high"),
            ("confidence", "'high'"),
            new=True,
        ),
        Case(
            "reading-gain-seed-text",
            lambda t: ReadingGain(_reading_model(), table, seed="a"),
            ("seed", "'a'"),
            new=True,
        ),
        Case(
            "reading-gain-belief-of-1-for-2",
            lambda t: ReadingGain(_reading_model(), table).gains([1.0]),
            ("belief", "1", "2"),
            new=True,
        ),
        Case(
            "reading-gain-belief-negative",
            lambda t: ReadingGain(_reading_model(), table).gains([1.5, -0.5]),
            ("belief", "-0.5"),
            new=True,
        ),
        Case(
            "reading-gain-belief-summing-to-0.6",
            lambda t: ReadingGain(_reading_model(), table).gains([0.3, 0.3]),
            ("belief", "0.6"),
            new=True,
        ),
        Case("reading-policy-without-gain", lambda t: ReadingEIGPolicy(None), ("gain",), new=True),
        Case(
            "class-table-of-minus-1", lambda t: class_table(-1, 2), ("n_hypotheses", "-1"), new=True
        ),
        Case(
            "reliability-stated-nan",
            lambda t: reliability_table([np.nan, 0.5], [True, False]),
            ("stated", "missing"),
            new=True,
        ),
        Case(
            "reliability-correct-as-numbers",
            lambda t: reliability_table([0.5, 0.7], [0.5, 1.0]),
            ("correct", "float64"),
            new=True,
        ),
        Case(
            "reliability-level-text",
            lambda t: stopped_at(one, "high"),
            ("level", "'high'"),
            new=True,
        ),
        Case(
            "reliability-steps-not-pairs",
            lambda t: reliability_summary([np.array([0.5])]),
            ("steps[0]", "pair"),
            new=True,
        ),
        Case(
            "reliability-frame-of-a-list",
            lambda t: reliability_frame([1, 2]),
            ("table", "list"),
            new=True,
        ),
        Case(
            "posterior-steps-of-no-identifier",
            lambda t: posterior_steps(None, None),
            ("identifier", "NoneType"),
            new=True,
        ),
        Case(
            "reading-stop-at-the-level-exactly",
            lambda t: stopped_at([(np.array([0.5, 0.99]), np.array([False, True]))], 0.99),
            check=lambda r: r[2].tolist() == [True] and r[1].tolist() == [True],
            new=True,
        ),
    ]


def _sim(**kw: Any) -> Any:
    from hapnb.sim import simulate_grasps

    args = {"objects": [1], "poses": [1], "cache": False, **kw}
    return simulate_grasps(args.pop("catalogue", "xia2021-objects"), "reflex-takktile", **args)


def _angles(values: list[Any]) -> Any:
    from hapnb.io.schema import validate_grasp_frame

    g = _grasps()
    return validate_grasp_frame(g.assign(angle=(values * len(g))[: len(g)]))


def _evaluate(**kw: Any) -> Any:
    from hapnb.strategies.evaluation import evaluate, exact_measure
    from hapnb.strategies.identifiers import EliminationIdentifier
    from hapnb.strategies.policies import IGPolicy

    labels = np.array([[0, 1, 2], [1, 1, 0], [2, 0, 0]])
    args = {"truths": [0, 1, 2], "n_actions": 3, "budget": 3, **kw}
    return evaluate(
        EliminationIdentifier(labels),
        IGPolicy(labels),
        exact_measure(labels),
        rng=np.random.default_rng(0),
        **args,
    )


def _second_review_cases() -> list[Case]:
    """Inputs an independent review tried that got raw tracebacks or silent results."""
    from hapnb.io.grasp_tables import load_grasp_table
    from hapnb.io.schema import validate_grasp_frame
    from hapnb.strategies.evaluation import exact_measure
    from hapnb.strategies.identifiers import BayesIdentifier, EliminationIdentifier
    from hapnb.strategies.policies import EIGPolicy, IGPolicy, VariancePolicy

    labels = np.array([[0, 1, 2], [1, 1, 0], [2, 0, 0]])
    return [
        Case("load-path-none", lambda t: load_grasp_table(None), ("path", "None"), new=True),
        Case(
            "load-unknown-encoding",
            lambda t: _load(t, _grasps(), encoding="nope-enc"),
            ("encoding", "nope-enc"),
            new=True,
        ),
        Case(
            "validate-a-list",
            lambda t: validate_grasp_frame([[1, 2, 3]]),
            ("DataFrame", "list"),
            new=True,
        ),
        Case("angle-in-text", lambda t: _angles(["abc"]), ("angle", "abc"), new=True),
        Case("angle-of-720", lambda t: _angles([720.0]), ("angle", "720", "degrees"), new=True),
        Case(
            "identify-no-grasps",
            lambda t: _identify_object(0),
            ("no grasp",),
            new=True,
        ),
        Case(
            "identify-confidence-text",
            lambda t: _identify_object(2, confidence="x"),
            ("confidence", "'x'"),
            new=True,
        ),
        Case(
            "held-out-strategy-as-text",
            lambda t: _held_out_table(strategies="bayes+eig"),
            check=lambda r: set(r[0]["strategy"]) == {"bayes+eig"},
            new=True,
        ),
        Case(
            "held-out-an-int",
            lambda t: _held_out_table(held_out=3),
            ("held_out", "3"),
            new=True,
        ),
        Case(
            "held-out-an-array-table",
            lambda t: _held_out_table(table=_grasps(n_trials=3).to_numpy()),
            ("DataFrame", "ndarray"),
            new=True,
        ),
        Case(
            "elimination-nan-label",
            lambda t: EliminationIdentifier(np.array([[0.0, np.nan], [1.0, 0.0]])),
            ("missing",),
            new=True,
        ),
        Case(
            "elimination-action-out-of-table",
            lambda t: EliminationIdentifier(labels).update(99, 0),
            ("action", "99", "0..2"),
            new=True,
        ),
        Case(
            "bayes-nested-list",
            lambda t: BayesIdentifier(_lik(n_obs=3).tolist()).update(0, 0),
            check=lambda r: r is None,
            new=True,
        ),
        Case(
            "eig-likelihood-list",
            lambda t: EIGPolicy(likelihood=_lik(n_obs=3).tolist()).choose(
                _bayes(), np.ones(2, bool), np.random.default_rng(0)
            ),
            check=lambda r: r == 0,
            new=True,
        ),  # action 0 separates the three hypotheses; action 1 tells nothing
        Case(
            "variance-expected-list",
            lambda t: VariancePolicy(np.arange(12.0).reshape(3, 2, 2).tolist()).choose(
                EliminationIdentifier(np.zeros((3, 2), int)),
                np.ones(2, bool),
                np.random.default_rng(0),
            ),
            check=lambda r: r == 0,
            new=True,
        ),  # both actions' readings spread alike: the tie goes to the lowest
        Case(
            "variance-other-hypotheses",
            lambda t: VariancePolicy(np.zeros((5, 3, 2))).choose(
                EliminationIdentifier(labels), np.ones(3, bool), np.random.default_rng(0)
            ),
            ("candidates", "5"),
            new=True,
        ),
        Case(
            "ig-other-poses",
            lambda t: IGPolicy(labels[:, :2]).choose(
                EliminationIdentifier(labels), np.ones(3, bool), np.random.default_rng(0)
            ),
            ("IGPolicy", "2 poses", "3 actions"),
            new=True,
        ),
        Case(
            "eig-cost-text",
            lambda t: EIGPolicy(likelihood=_lik(n_obs=3), cost=lambda p, a: "x"),
            ("cost", "'x'"),
            new=True,
        ),
        Case("evaluate-unknown-truth", lambda t: _evaluate(truths=[99]), ("truth", "99"), new=True),
        Case(
            "evaluate-more-actions",
            lambda t: _evaluate(n_actions=20),
            ("n_actions", "20", "3 actions"),
            new=True,
        ),
        Case(
            "identify-policy-class",
            lambda t: _identify_with(IGPolicy),
            ("class", "IGPolicy"),
            new=True,
        ),
        Case(
            "exact-measure-negative-row",
            lambda t: exact_measure(labels)(-1, 0),
            ("obj", "-1"),
            new=True,
        ),
        Case("sim-threads-negative", lambda t: _sim(n_threads=-1), ("n_threads", "-1"), new=True),
        Case("sim-threads-text", lambda t: _sim(n_threads="2"), ("n_threads", "'2'"), new=True),
        Case("sim-threads-zero", lambda t: _sim(n_threads=0), ("n_threads", "0"), new=True),
        Case("sim-threads-fraction", lambda t: _sim(n_threads=1.5), ("n_threads", "1.5"), new=True),
        Case("sim-object-twice", lambda t: _sim(objects=[1, 1]), ("objects", "more than once")),
        Case("sim-object-bool", lambda t: _sim(objects=[True]), ("objects", "bool"), new=True),
        Case("sim-objects-an-int", lambda t: _sim(objects=1), ("objects", "list"), new=True),
        Case("sim-catalogue-none", lambda t: _sim(catalogue=None), ("catalogue", "None"), new=True),
        Case(
            "cli-repeats-zero",
            _cli("--only", "04-simulator.ipynb", "-p", "repeats", "0"),
            ("repeats", "count"),
        ),
        Case(
            "cli-share-nan",
            _cli("--only", "05-scenario2-uncertainty.ipynb", "-p", "max_noise_share", "nan"),
            ("max_noise_share", "finite"),
        ),
        Case(
            "cli-confidence-above-one",
            _cli("--only", "06-your-own-data.ipynb", "-p", "confidence", "1.5"),
            ("confidence", "between 0 and 1"),
        ),
        Case(
            "cli-negative-noise-scale",
            _cli("--only", "09-comparison-beams.ipynb", "-p", "noise_scales", "[-1.0]"),
            ("noise_scales", "-1.0"),
        ),
        Case(
            "cli-missing-data-file",
            _cli("--only", "06-your-own-data.ipynb", "-p", "data_path", "/nonexistent/x.csv"),
            ("data_path", "/nonexistent/x.csv", "no such file"),
            new=True,
        ),
    ]


def _identify_object(n_grasps: int, **kw: Any) -> Any:
    from hapnb.strategies.descriptions import identify_object

    describer, _, test = _fitted()
    one = test[test["object"] == test["object"].iloc[0]].iloc[:n_grasps]
    return identify_object(describer, one, **kw)


def _held_out_table(table: Any = None, **kw: Any) -> Any:
    from hapnb.strategies.descriptions import held_out_identification

    grasps = _grasps(n_trials=3) if table is None else table
    return held_out_identification(_describer(n_clusters=6), grasps, **kw)


def _identify_with(policy: Any) -> Any:
    from hapnb.strategies.evaluation import exact_measure, identify

    labels = np.array([[0, 1], [1, 0]])
    return identify(labels, 0, exact_measure(labels), policy, np.random.default_rng(0))


def all_cases() -> list[Case]:
    """Every case of the table."""
    return [
        *_label_table_cases(),
        *_information_cases(),
        *_strategy_cases(),
        *_identification_cases(),
        *_reference_cases(),
        *_loader_cases(),
        *_describer_cases(),
        *_held_out_cases(),
        *_cli_cases(),
        *_shape_cases(),
        *_domain_cases(),
        *_type_cases(),
        *_file_cases(),
        *_catalogue_cases(),
        *_reading_cases(),
        *_second_review_cases(),
    ]
