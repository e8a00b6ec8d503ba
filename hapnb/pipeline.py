"""Run the notebooks through papermill and build the report PDFs.

``python -m hapnb.pipeline`` (what ``nox -s reproduce`` calls) executes every
notebook in :data:`NOTEBOOKS` with its parameters, writing the executed copy
to ``reports/executed/``, two at a time by default (``--jobs``): a notebook starts once
the notebooks that make its inputs have finished, the longest first; each notebook writes its numbers to
``reports/results/`` and its figures to ``reports/figures/``. Then every
Typst source in :data:`REPORTS` is compiled to a PDF beside it. A failing
notebook stops the run with the failing cell's error.

``--only`` names notebooks (unknown names are refused, with the known ones
listed); ``-p NAME VALUE`` sets a parameter of every selected notebook that
declares it, converted to and checked against the type its ``parameters``
cell declares (integers called ``seed`` or ``*_seed`` must be >= 0, those
called ``n_*`` >= 1). While notebooks run, ``reports/results/.incomplete.json``
lists those not finished or failed; the report step refuses to build from
results while it exists, so a failed run never yields a PDF of stale numbers.

Each notebook declares the files it reads and writes (:attr:`NotebookRun.inputs`,
:attr:`NotebookRun.outputs`), as ``results/NAME`` (in the results folder) or
``processed/NAME`` (in the processed-data folder). Before anything runs, every
input of a selected notebook must exist or be an output of a notebook selected
before it; just before a notebook runs its inputs must exist; after it, its
outputs must. A missing file is named with the notebook that needs it and the
notebook that makes it.
"""

from __future__ import annotations

import argparse
import ast
import difflib
import json
import math
import multiprocessing
import os
import re
import sys
import time
from collections.abc import Iterable, Mapping
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Self

from hapnb.paths import ProjectPaths

__all__ = [
    "INCOMPLETE_FILE",
    "NOTEBOOKS",
    "REPORTS",
    "MissingFileError",
    "NotebookRun",
    "build_reports",
    "convert_parameter",
    "declared_path",
    "main",
    "maker_of",
    "notebook_parameters",
    "run_notebooks",
    "select_notebooks",
]

#: Written into the results folder while notebooks run; lists the unfinished or failed ones.
INCOMPLETE_FILE = ".incomplete.json"


@dataclass(frozen=True)
class NotebookRun:
    """One notebook and the parameters ``reproduce`` runs it with.

    Attributes
    ----------
    name : str
        File name in ``notebooks/``.
    parameters : dict
        Parameters for the full run (merged over the notebook's defaults).
    smoke : dict
        Parameters for the quick test run (merged over ``parameters``).
    inputs : tuple of str
        Files it reads that another notebook writes: ``results/NAME`` or
        ``processed/NAME``.
    outputs : tuple of str
        Files it writes, the same way (its figures are not listed).
    input_parameters : dict
        Parameter name -> one of ``inputs``: the notebook is told that
        input's path through that parameter (if it declares it). A value given
        on the command line (``-p``) replaces the input, which is then not
        required.
    minutes : float
        About how long the full run takes with the simulation cache (measured on
        2 cores, two notebooks at a time: the warm reproduce of 2026-12-17). Used only
        to start the longest of the ready notebooks first when several run at once; no
        result depends on it.
    """

    name: str
    parameters: Mapping[str, Any] = field(default_factory=dict)
    smoke: Mapping[str, Any] = field(default_factory=dict)
    inputs: tuple[str, ...] = ()
    outputs: tuple[str, ...] = ()
    input_parameters: Mapping[str, str] = field(default_factory=dict)
    minutes: float = 0.2


class MissingFileError(FileNotFoundError):
    """A notebook's declared input is missing before it runs, or its output after."""


_SIMULATED_GRASPS = "processed/xia2021_simulated_grasps.csv"


NOTEBOOKS: tuple[NotebookRun, ...] = (
    NotebookRun("01-table1-dataset.ipynb", outputs=("results/table1_summary.json",)),
    NotebookRun(
        "02-table2-information-gain.ipynb",
        outputs=(
            "results/table2_ig_first_iteration.csv",
            "results/table2_comparison.json",
            "results/ig_sequences.csv",
        ),
    ),
    NotebookRun(
        "03-figure6-grasps.ipynb",
        {"n_trials": 10, "seed": 2021},
        {"n_trials": 2},
        outputs=("results/figure6_grasps.csv", "results/figure6_summary.json"),
    ),
    NotebookRun(
        "04-simulator.ipynb",
        {"repeats": 10},
        {"repeats": 2},
        outputs=(
            "results/sim_summary.json",
            "results/sim_physics_checks.json",
            "results/sim_step_depths.json",
            "results/sim_box_turns.json",
            "results/sim_material_response.csv",
            "results/xia_object_dimensions.csv",
        ),
        minutes=0.3,
    ),
    NotebookRun(
        "05-scenario2-uncertainty.ipynb",
        {"repeats": 10, "k_max": 80, "bank_size": 50, "scenario1_bank_size": 10, "n_trials": 100},
        {"repeats": 3, "k_max": 30, "bank_size": 8, "scenario1_bank_size": 2, "n_trials": 3},
        outputs=(
            _SIMULATED_GRASPS,
            "results/sim_table1_descriptions.csv",
            "results/sim_table1_summary.json",
            "results/figure7_accuracy.csv",
            "results/figure8_grasps.csv",
            "results/scenario2_summary.json",
            "results/scenario1_fresh_accuracy.csv",
            "results/xia_hand_constants.csv",
        ),
        minutes=0.3,
    ),
    NotebookRun(
        "06-your-own-data.ipynb",
        {},
        # The smoke dataset has 3 repeats: 2 left for training, too few for the readings model.
        {"k_max": 20, "strategies": "elimination+ig,bayes+eig"},
        inputs=(_SIMULATED_GRASPS,),
        input_parameters={"data_path": _SIMULATED_GRASPS},
        outputs=(
            "results/template_identification.csv",
            "results/template_summary.csv",
            "results/template_summary.json",
        ),
    ),
    NotebookRun(
        "07-beam-study.ipynb",
        {},
        {},
        outputs=(
            "results/beams_gripper.json",
            "results/beams_gripper_search.csv",
            "results/beams_gripper_grasps.json",
            "results/beams_calibration.csv",
            "results/beams_single_glance.json",
            "results/beams_confusion_causes.json",
            "results/table2_threshold_sweep.csv",
            "results/beams_table2_summary.json",
            "results/beams_case_studies.json",
        ),
        minutes=0.5,
    ),
    NotebookRun(
        "08-comparison-objects.ipynb",
        {"bank_size": 25, "n_trials": 20},
        {
            "repeats": 3,
            "codebook_k": 40,
            "bank_size": 6,
            "n_trials": 1,
            "orientation_levels": [0.0, 20.0],
            "sensor_levels": [1.0],
            "n_jobs": 1,
            "n_boot": 200,
        },
        outputs=(
            "results/comparison_objects_sweep.csv",
            "results/comparison_objects.csv",
            "results/calibration_objects.csv",
            "results/reliability_objects.csv",
            "results/reading_models_objects_none.csv",
            "results/reading_models_objects_20.csv",
            "results/readings_objects.json",
            "results/policy_gap_to_optimum.csv",
            "results/planning_vs_eig_objects.json",
            "results/comparison_objects_summary.json",
        ),
        minutes=1.75,
    ),
    NotebookRun(
        "09-comparison-beams.ipynb",
        # Every 3rd start and up to 10 attempts per trial, at the planned noise: run length
        # chosen to keep the reproduce within its time (an hour otherwise), not from results.
        {"n_trials": 1, "noise_scales": [1.0], "start_stride": 3, "max_attempts": 10},
        {
            "noise_scales": [1.0],
            "n_jobs": 1,
            "n_boot": 200,
            "max_attempts": 2,
            "start_stride": 27,
        },
        # Run after 07 (the beam study's own results first); 09 reads none of its numbers since
        # the beam noise is stated rather than calibrated.
        inputs=("results/beams_single_glance.json",),
        outputs=(
            "results/comparison_beams_sweep.csv",
            "results/comparison_beams.csv",
            "results/calibration_beams.csv",
            "results/reliability_beams.csv",
            "results/readings_beams.json",
            "results/planning_vs_eig_beams.json",
        ),
        minutes=1.5,
    ),
    NotebookRun(
        "10-policies-vs-optimum.ipynb",
        {},
        {"n_random_tables": 3, "n_jobs": 1},
        outputs=("results/policies_vs_optimum.csv",),
        minutes=1.45,
    ),
)

#: Typst sources in ``reports/`` compiled to PDFs of the same name.
REPORTS: tuple[str, ...] = ("xia2021.typ", "beams.typ")


def declared_path(declared: str, *, results_dir: Path, processed_dir: Path) -> Path:
    """Where a declared input or output (``results/NAME`` or ``processed/NAME``) lies.

    Raises
    ------
    ValueError
        If ``declared`` starts with neither folder.
    """
    folder, _, name = declared.partition("/")
    base = {"results": results_dir, "processed": processed_dir}.get(folder)
    if base is None or not name:
        raise ValueError(f"declared file {declared!r} must be 'results/NAME' or 'processed/NAME'")
    return Path(base) / name


def maker_of(declared: str, runs: Iterable[NotebookRun] | None = None) -> str | None:
    """The notebook of :data:`NOTEBOOKS` (or ``runs``) that declares ``declared`` as an output."""
    for run in NOTEBOOKS if runs is None else runs:
        if declared in run.outputs:
            return run.name
    return None


def _missing_input(run: NotebookRun, declared: str, path: Path) -> MissingFileError:
    maker = maker_of(declared)
    made = f"; {maker} makes it (python -m hapnb.pipeline --only {maker})" if maker else ""
    return MissingFileError(f"{run.name} needs {path}, which does not exist{made}")


def _check_given_input(paths: ProjectPaths, run: NotebookRun, parameter: str, value: Any) -> None:
    """The file a ``-p`` parameter names exists where the notebook will look for it:
    :meth:`hapnb.paths.ProjectPaths.find_input` from the kernel's working directory,
    ``notebooks/``.
    """
    try:
        paths.find_input(str(value), cwd=paths.notebooks)
    except FileNotFoundError as err:
        raise MissingFileError(
            f"-p {parameter} {str(value)!r}: {run.name} reads it, and there is no such file ({err})"
        ) from None


def select_notebooks(only: Iterable[str] | None) -> list[NotebookRun]:
    """The runs named by ``only`` (all by default), in pipeline order.

    Raises
    ------
    ValueError
        If ``only`` is given but empty, or names a notebook that is not in
        :data:`NOTEBOOKS` (the message suggests the closest name).
    """
    if only is None:
        return list(NOTEBOOKS)
    if isinstance(only, str):
        only = [only]
    wanted = list(only)
    known = [run.name for run in NOTEBOOKS]
    if not wanted:
        raise ValueError(f"--only names no notebook; choose from {known}")
    for name in wanted:
        if name not in known:
            close = difflib.get_close_matches(name, known, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise ValueError(f"no notebook {name!r} in the pipeline{hint} (known: {known})")
    return [run for run in NOTEBOOKS if run.name in set(wanted)]


def notebook_parameters(paths: ProjectPaths, name: str) -> dict[str, Any]:
    """The parameters ``reproduce`` runs a notebook with: its defaults, the pipeline's over them.

    The defaults are read from the notebook's ``parameters`` cell (``name: type = value``
    lines of literals); the values of :data:`NOTEBOOKS` replace them. Commands that repeat
    a notebook's experiment with other seeds (:mod:`hapnb.objects.training_curve`,
    :mod:`hapnb.objects.prediction_spread`) take them from here.

    Raises
    ------
    ValueError
        For a notebook that is not in :data:`NOTEBOOKS` (see :func:`select_notebooks`).
    """
    (run,) = select_notebooks([name])
    cells = json.loads((paths.notebooks / name).read_text(encoding="utf-8"))["cells"]
    (cell,) = [c for c in cells if "parameters" in c.get("metadata", {}).get("tags", [])]
    defaults = {
        node.target.id: ast.literal_eval(node.value)
        for node in ast.parse("".join(cell["source"])).body
        if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name) and node.value
    }
    return {**defaults, **run.parameters}


def _integer(text: str) -> int | None:
    try:
        value = ast.literal_eval(text.strip())
    except (ValueError, SyntaxError):
        return None
    return value if isinstance(value, int) and not isinstance(value, bool) else None


def convert_parameter(
    name: str, text: str, declared_type: str, notebook: str, *, default: str | None = None
) -> Any:
    """Turn the command-line text of a parameter into the type its notebook declares.

    Parameters
    ----------
    name : str
        Parameter name.
    text : str
        The value as typed.
    declared_type : str
        The type papermill infers from the ``parameters`` cell (``int``,
        ``float``, ``str``, ``bool``, ``list[float]``, ...).
    notebook : str
        Notebook name, for the message.
    default : str, optional
        The declared default as written; a bare ``list`` takes the kind of its entries
        (numbers, strings) from it.

    Returns
    -------
    The value.

    Raises
    ------
    ValueError
        If the text is not a value of that type, or breaks a rule of the name
        (``seed``/``*_seed`` >= 0, ``n_*`` >= 1), naming the parameter, the
        value and the notebook.
    """
    where = f"-p {name} {text!r}: {notebook} declares {name}: {declared_type}"
    kind = declared_type.strip().lower()
    if kind == "str":
        return text
    if kind == "int":
        value = _integer(text)
        if value is None:
            raise ValueError(f"{where}, and {text!r} is not an integer")
        if (name == "seed" or name.endswith("_seed")) and value < 0:
            raise ValueError(f"{where}; a seed must be >= 0, got {value}")
        # A count is >= 1; one whose declared default is 0 takes 0 as "choose it" (n_clusters).
        lowest = 0 if default is not None and default.strip() == "0" else 1
        if _is_count(name) and value < lowest:
            raise ValueError(f"{where}; a count must be >= {lowest}, got {value}")
        return value
    if kind == "float":
        try:
            value = float(text)
        except ValueError:
            raise ValueError(f"{where}, and {text!r} is not a number") from None
        if not math.isfinite(value):
            raise ValueError(f"{where}, and {text!r} is not a finite number")
        if name == "confidence" and not 0.0 < value < 1.0:
            raise ValueError(f"{where}; a confidence must lie between 0 and 1, got {value}")
        if name.endswith("_share") and not 0.0 <= value <= 1.0:
            raise ValueError(f"{where}; a share must lie in [0, 1], got {value}")
        return value
    if kind == "bool":
        lowered = text.strip().lower()
        if lowered in ("true", "1", "yes"):
            return True
        if lowered in ("false", "0", "no"):
            return False
        raise ValueError(f"{where}, and {text!r} is not true or false")
    try:
        value = ast.literal_eval(text)
    except (ValueError, SyntaxError):
        raise ValueError(f"{where}; write the value as a Python literal, e.g. [1.0, 2.0]") from None
    if kind.startswith("list") and not isinstance(value, list):
        raise ValueError(f"{where}, and {text!r} is not a list")
    element = re.fullmatch(r"list\[\s*(int|float|str|bool)\s*\]", kind)
    entry = element.group(1) if element else _entry_kind(default) if kind == "list" else None
    if entry is not None:
        kinds = {"int": (int,), "float": (int, float), "str": (str,), "bool": (bool,)}
        wanted = kinds[entry]
        for k, item in enumerate(value):
            if not isinstance(item, wanted) or (isinstance(item, bool) and bool not in wanted):
                raise ValueError(f"{where}, and entry {k + 1} ({item!r}) is not a {entry}")
            if entry in ("int", "float") and not (
                math.isfinite(item) and (item >= 0 or not _is_level(name))
            ):
                raise ValueError(
                    f"{where}, and entry {k + 1} ({item!r}) is not a finite"
                    + (" level >= 0" if _is_level(name) else " number")
                )
    return value


def _is_count(name: str) -> bool:
    """Whether an int parameter counts something (trials, repeats, a bank's grasps, K)."""
    return name.startswith("n_") or name.endswith("_size") or name in ("repeats", "k_max")


def _is_level(name: str) -> bool:
    """Whether a list parameter holds noise levels or scales (each >= 0)."""
    return name.endswith(("_levels", "_scales"))


def _entry_kind(default: str | None) -> str | None:
    """The one kind of a default list's entries (``float`` for ints and floats), or None."""
    try:
        items = ast.literal_eval(default) if default else None
    except (ValueError, SyntaxError):
        return None
    if not isinstance(items, list) or not items:
        return None
    for kind, types in (
        ("bool", (bool,)),
        ("int", (int,)),
        ("float", (int, float)),
        ("str", (str,)),
    ):
        if all(isinstance(i, types) for i in items) and (
            kind == "bool" or not any(isinstance(i, bool) for i in items)
        ):
            return kind
    return None


def _incomplete(results_dir: Path) -> dict[str, str]:
    path = results_dir / INCOMPLETE_FILE
    return json.loads(path.read_text()) if path.is_file() else {}


def _mark(results_dir: Path, name: str, status: str | None) -> None:
    from hapnb.results import write_json

    state = _incomplete(results_dir)
    if status is None:
        state.pop(name, None)
    else:
        state[name] = status
    path = results_dir / INCOMPLETE_FILE
    if state:
        write_json(state, path)
    else:
        path.unlink(missing_ok=True)


#: Thread pools of the numerical libraries, one thread each in every notebook's kernel
#: (:func:`_execute`), unless the caller's environment sets them. Two notebooks run at
#: once on a two-core machine, each with MuJoCo's rollout threads and joblib's workers;
#: OpenMP (scikit-learn's k-means) and OpenBLAS threads busy-wait for work, and spread over
#: cores already taken they made a notebook several times slower than alone. Notebook 06 on
#: a warm cache, measured on 2026-12-17: 17 s alone; 71 s beside two processes simulating
#: grasps on two threads each, with the libraries' default threads, and 16 s with one.
#: One thread in every kernel, whatever ``jobs``, so the results do not depend on it.
KERNEL_THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


def _execute(source: str, target: str, parameters: dict, cwd: str, progress: bool) -> None:
    """Run one notebook with papermill (in this process or in a pool's worker).

    The kernel inherits this process's environment, with :data:`KERNEL_THREAD_VARIABLES`
    set to 1 where they are not set.
    """
    import papermill as pm

    for name in KERNEL_THREAD_VARIABLES:
        os.environ.setdefault(name, "1")
    pm.execute_notebook(
        source, target, parameters=parameters, cwd=cwd, kernel_name="python3", progress_bar=progress
    )


class _InlineExecutor:
    """An executor that runs each task when it is submitted (for one job at a time)."""

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc: object) -> None:
        return None

    def submit(self, fn: Any, *args: Any) -> Future:
        future: Future = Future()
        try:
            future.set_result(fn(*args))
        except BaseException as err:  # noqa: BLE001 - handed to the caller in the future
            future.set_exception(err)
        return future


def _critical_minutes(runs: list[NotebookRun], after: Mapping[str, set[str]]) -> dict[str, float]:
    """Each run's minutes plus the longest chain of runs waiting on it (its start priority)."""
    longest: dict[str, float] = {}
    for run in reversed(runs):  # waiting runs come later in pipeline order
        waiting = [longest[r.name] for r in runs if run.name in after[r.name]]
        longest[run.name] = run.minutes + max(waiting, default=0.0)
    return longest


def run_notebooks(
    paths: ProjectPaths,
    *,
    output_dir: Path | None = None,
    results_dir: Path | None = None,
    figures_dir: Path | None = None,
    processed_dir: Path | None = None,
    smoke: bool = False,
    only: Iterable[str] | None = None,
    progress: bool = True,
    parameters: Mapping[str, str] | None = None,
    jobs: int = 1,
) -> list[Path]:
    """Execute the notebooks with papermill.

    Parameters
    ----------
    paths : ProjectPaths
        The project.
    output_dir, results_dir, figures_dir, processed_dir : Path, optional
        Where executed notebooks, results, figures and processed data go; the
        project's ``reports/executed``, ``reports/results``, ``reports/figures``
        and ``data/processed`` by default. Each notebook gets those of them it
        declares in its ``parameters`` cell.
    smoke : bool, default=False
        Use each notebook's small smoke-test parameters.
    only : iterable of str, optional
        Run only these notebook names (see :func:`select_notebooks`).
    progress : bool, default=True
        Show papermill's per-cell progress bar.
    parameters : mapping of str to str, optional
        Command-line parameter values (text), applied to every selected
        notebook that declares them and converted by :func:`convert_parameter`.
        Every parameter is checked before any notebook runs.
    jobs : int, default=1
        Notebooks run at once, each in its own worker process. A notebook starts
        once the selected notebooks that make its inputs have finished; of those
        ready, the one with the longest chain of :attr:`NotebookRun.minutes`
        (itself and the notebooks waiting on it) starts first. Every notebook is
        seeded, so the results do not depend on ``jobs``. With more than one job
        papermill's progress bars are off and each notebook's start and end are
        printed instead. After a failure no further notebook starts; those
        running finish.

    Returns
    -------
    list of Path
        The executed notebooks.

    Raises
    ------
    ValueError
        For an unknown notebook or a parameter no selected notebook declares or
        of the wrong type.
    MissingFileError
        If a declared input is missing (before anything runs, when no notebook
        selected earlier makes it; or just before its notebook runs), naming
        the notebook and the notebook that makes the file; or if a notebook did
        not write a declared output.
    papermill.PapermillExecutionError
        If a cell fails; its message names the cell and the error. The
        notebook stays listed in ``results_dir/.incomplete.json``.
    """
    import papermill as pm  # imported here: only needed when notebooks run

    output_dir = output_dir or paths.executed
    results_dir = results_dir or paths.results
    figures_dir = figures_dir or paths.figures
    processed_dir = processed_dir or paths.processed
    given = dict(parameters or {})
    plans = []
    used: set[str] = set()
    for run in select_notebooks(only):
        source = paths.notebooks / run.name
        declared = pm.inspect_notebook(str(source))
        common = {
            "project_root": str(paths.root),
            "results_dir": str(results_dir),
            "figures_dir": str(figures_dir),
            "processed_dir": str(processed_dir),
        }
        needed = list(run.inputs)
        for parameter, declared_input in run.input_parameters.items():
            if parameter in given:  # the command line names another file
                needed.remove(declared_input)
            elif parameter in declared:
                common[parameter] = str(
                    declared_path(
                        declared_input, results_dir=results_dir, processed_dir=processed_dir
                    )
                )
        typed = {
            name: convert_parameter(
                name,
                text,
                declared[name]["inferred_type_name"],
                run.name,
                default=declared[name].get("default"),
            )
            for name, text in given.items()
            if name in declared
        }
        used |= set(typed)
        for parameter in run.input_parameters:  # a file named on the command line: found now
            if parameter in typed:
                _check_given_input(paths, run, parameter, typed[parameter])
        values = {
            **{k: v for k, v in common.items() if k in declared},
            **run.parameters,
            **(run.smoke if smoke else {}),
            **typed,
        }
        plans.append((run, source, values, needed))
    unused = sorted(set(given) - used)
    if unused:
        names = [run.name for run, _, _, _ in plans]
        raise ValueError(f"no selected notebook declares parameter(s) {unused} (selected: {names})")
    where = {"results_dir": results_dir, "processed_dir": processed_dir}
    made: set[str] = set()
    for run, _, _, needed in plans:  # before anything runs: every input will be there
        for declared_input in needed:
            path = declared_path(declared_input, **where)
            if declared_input not in made and not path.exists():
                raise _missing_input(run, declared_input, path)
        made |= set(run.outputs)
    output_dir.mkdir(parents=True, exist_ok=True)
    results_dir.mkdir(parents=True, exist_ok=True)
    for run, _, _, _ in plans:
        _mark(results_dir, run.name, "not run yet")
    # A notebook waits for the selected notebooks that make its inputs.
    after = {
        run.name: {
            maker.name
            for maker, _, _, _ in plans[:k]
            if any(declared_input in maker.outputs for declared_input in needed)
        }
        for k, (run, _, _, needed) in enumerate(plans)
    }
    priority = _critical_minutes([run for run, _, _, _ in plans], after)
    pending = list(plans)
    running: dict[Future, tuple[Any, float]] = {}
    done: dict[str, Path] = {}
    failure: BaseException | None = None
    workers = max(1, min(jobs, len(plans)))
    pool = (
        ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn"))
        if workers > 1
        else _InlineExecutor()
    )
    with pool:
        while pending or running:
            while failure is None and pending and len(running) < workers:
                ready = [plan for plan in pending if after[plan[0].name] <= set(done)]
                if not ready:
                    break
                # One at a time: pipeline order. Several: the longest chain first (first of
                # equals).
                plan = (
                    max(ready, key=lambda plan: priority[plan[0].name]) if workers > 1 else ready[0]
                )
                pending.remove(plan)
                run, source, values, needed = plan
                for declared_input in needed:
                    path = declared_path(declared_input, **where)
                    if not path.exists():
                        failure = _missing_input(run, declared_input, path)
                        _mark(results_dir, run.name, f"failed: {failure}")
                        break
                if failure is not None:
                    break
                target = output_dir / run.name
                print(f"[hapnb] running {run.name} -> {target}", flush=True)
                _mark(results_dir, run.name, "running")
                started = time.time()
                future = pool.submit(
                    _execute,
                    str(source),
                    str(target),
                    dict(values),
                    str(paths.notebooks),
                    progress and workers == 1,
                )
                running[future] = (plan, started)
            if not running:
                break
            # Ctrl-C reaches the workers and their kernels too (one process group): they stop.
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            for future in finished:
                (run, _, _, _), started = running.pop(future)
                try:
                    future.result()
                except BaseException as err:  # noqa: BLE001 - raised once the others finish
                    _mark(results_dir, run.name, f"failed: {type(err).__name__}: {str(err)[:300]}")
                    failure = failure or err
                    continue
                stale = [
                    path
                    for path in (declared_path(out, **where) for out in run.outputs)
                    if not path.is_file() or path.stat().st_mtime < started - 1
                ]
                if stale:
                    err = MissingFileError(
                        f"{run.name} ran but did not write its declared output(s) "
                        f"{[str(p) for p in stale]} (missing, or older than this run)"
                    )
                    _mark(results_dir, run.name, f"failed: {err}")
                    failure = failure or err
                    continue
                _mark(results_dir, run.name, None)
                done[run.name] = output_dir / run.name
                print(f"[hapnb] finished {run.name} in {time.time() - started:.0f} s", flush=True)
    if failure is not None:
        raise failure
    return [done[run.name] for run, _, _, _ in plans]


def build_reports(paths: ProjectPaths, names: Iterable[str] = REPORTS) -> list[Path]:
    """Compile the Typst reports in ``reports/`` into PDFs beside them.

    The sources read ``results/`` and ``figures/`` relative to ``reports/``, and
    the published tables in ``../data/external/`` (Typst's root is the project).

    Parameters
    ----------
    paths : ProjectPaths
        The project.
    names : iterable of str
        Typst file names in ``reports/``.

    Returns
    -------
    list of Path
        The PDFs written.

    Raises
    ------
    RuntimeError
        If ``reports/results/.incomplete.json`` lists unfinished notebooks.
    """
    import typst  # imported here: only the report step needs it

    unfinished = _incomplete(paths.results)
    if unfinished:
        listed = "; ".join(f"{k}: {v}" for k, v in unfinished.items())
        raise RuntimeError(
            f"{paths.results / INCOMPLETE_FILE} says the last run did not finish ({listed}); "
            "the results may be stale. Rerun those notebooks (python -m hapnb.pipeline "
            "--only NAME) before building the reports"
        )
    built = []
    for name in names:
        source = paths.reports / name
        pdf = source.with_suffix(".pdf")
        tmp = pdf.with_name(f".{pdf.name}.tmp")
        typst.compile(str(source), output=str(tmp), root=str(paths.root))
        tmp.replace(pdf)
        print(f"[hapnb] built {pdf}", flush=True)
        built.append(pdf)
    return built


def main(argv: list[str] | None = None) -> int:
    """Command line: run the notebooks, then build the reports."""
    parser = argparse.ArgumentParser(
        prog="python -m hapnb.pipeline",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--root", default=None, help="project root (found from the cwd by default)")
    parser.add_argument("--smoke", action="store_true", help="small parameters, for a quick check")
    parser.add_argument("--only", nargs="*", default=None, help="notebook names to run")
    parser.add_argument(
        "-p",
        "--parameter",
        nargs=2,
        action="append",
        metavar=("NAME", "VALUE"),
        default=[],
        help="set a notebook parameter (checked against the notebook's parameters cell)",
    )
    parser.add_argument(
        "--jobs",
        type=int,
        default=2,
        help="notebooks run at once (default 2; results do not depend on it)",
    )
    parser.add_argument("--no-report", action="store_true", help="skip the PDF step")
    parser.add_argument("--report-only", action="store_true", help="only build the PDFs")
    args = parser.parse_args(argv)
    if args.report_only and (args.only is not None or args.parameter or args.smoke):
        parser.error("--report-only runs no notebook: --only, -p and --smoke do not apply")
    if args.report_only and args.no_report:
        parser.error("--report-only and --no-report together do nothing")
    if args.jobs < 1:
        parser.error(f"--jobs must be at least 1; got {args.jobs}")
    names = [name for name, _ in args.parameter]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        parser.error(f"parameter(s) {twice} given more than once")
    try:
        paths = ProjectPaths.discover(args.root)
        if args.only is not None:
            select_notebooks(args.only)
    except (FileNotFoundError, ValueError) as err:
        parser.error(str(err))
    if not args.report_only:
        import papermill as pm

        try:
            run_notebooks(
                paths,
                smoke=args.smoke,
                only=args.only,
                parameters=dict(args.parameter),
                jobs=args.jobs,
            )
        except ValueError as err:
            parser.error(str(err))
        except MissingFileError as err:
            print(f"[hapnb] {err}", file=sys.stderr, flush=True)
            return 1
        except pm.PapermillExecutionError as err:
            print(f"[hapnb] notebook failed: {err}", file=sys.stderr, flush=True)
            return 1
    if not args.no_report:
        try:
            build_reports(paths)
        except RuntimeError as err:
            print(f"[hapnb] {err}", file=sys.stderr, flush=True)
            return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
