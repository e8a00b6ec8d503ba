"""Run the notebooks through papermill and build the report PDFs.

``python -m hapnb.pipeline`` (what ``nox -s reproduce`` calls) executes every
notebook in :data:`NOTEBOOKS` with its parameters, writing the executed copy
to ``reports/executed/``; each notebook writes its numbers to
``reports/results/`` and its figures to ``reports/figures/``. Then every
Typst source in :data:`REPORTS` is compiled to a PDF beside it. A failing
notebook stops the run with the failing cell's error.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .paths import ProjectPaths

__all__ = ["NOTEBOOKS", "REPORTS", "NotebookRun", "build_reports", "main", "run_notebooks"]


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
    """

    name: str
    parameters: Mapping[str, Any] = field(default_factory=dict)
    smoke: Mapping[str, Any] = field(default_factory=dict)


NOTEBOOKS: tuple[NotebookRun, ...] = (
    NotebookRun("01-table1-dataset.ipynb"),
    NotebookRun("02-table2-information-gain.ipynb"),
    NotebookRun("03-figure6-grasps.ipynb", {"n_trials": 10, "seed": 2021}, {"n_trials": 2}),
    NotebookRun("04-simulator.ipynb", {"repeats": 10}, {"repeats": 2}),
    NotebookRun(
        "05-scenario2-uncertainty.ipynb",
        {"repeats": 10, "k_max": 80, "bank_size": 200, "n_trials": 100},
        {"repeats": 3, "k_max": 30, "bank_size": 8, "n_trials": 3},
    ),
    NotebookRun("06-your-own-data.ipynb", {}, {"k_max": 20}),
    NotebookRun("07-beam-study.ipynb", {"calibration_steps": 8}, {"calibration_steps": 1}),
    NotebookRun(
        "08-comparison-objects.ipynb",
        {"bank_size": 100, "n_trials": 20},
        {
            "repeats": 3,
            "codebook_k": 40,
            "bank_size": 6,
            "n_trials": 1,
            "orientation_levels": [0.0, 20.0],
            "sensor_levels": [10.0],
            "n_jobs": 1,
            "n_random_tables": 3,
            "n_boot": 200,
        },
    ),
    NotebookRun("09-comparison-beams.ipynb", {"n_trials": 1}, {"noise_scales": [1.0], "n_jobs": 1}),
)

#: Typst sources in ``reports/`` compiled to PDFs of the same name.
REPORTS: tuple[str, ...] = ("xia2021.typ", "beams.typ")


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
        Run only these notebook names.
    progress : bool, default=True
        Show papermill's per-cell progress bar.

    Returns
    -------
    list of Path
        The executed notebooks.

    Raises
    ------
    papermill.PapermillExecutionError
        If a cell fails; its message names the cell and the error.
    """
    import papermill as pm  # imported here: only needed when notebooks run

    output_dir = output_dir or paths.executed
    results_dir = results_dir or paths.results
    figures_dir = figures_dir or paths.figures
    processed_dir = processed_dir or paths.processed
    output_dir.mkdir(parents=True, exist_ok=True)
    wanted = None if only is None else set(only)
    executed = []
    for run in NOTEBOOKS:
        if wanted is not None and run.name not in wanted:
            continue
        source = paths.notebooks / run.name
        declared = pm.inspect_notebook(str(source))
        common = {
            "project_root": str(paths.root),
            "results_dir": str(results_dir),
            "figures_dir": str(figures_dir),
            "processed_dir": str(processed_dir),
        }
        if "data_path" in declared:  # the template reads what notebook 05 wrote
            common["data_path"] = str(processed_dir / "xia2021_simulated_grasps.csv")
        parameters = {
            **{k: v for k, v in common.items() if k in declared},
            **run.parameters,
            **(run.smoke if smoke else {}),
        }
        target = output_dir / run.name
        print(f"[hapnb] running {run.name} -> {target}", flush=True)
        pm.execute_notebook(
            str(source),
            str(target),
            parameters=parameters,
            cwd=str(paths.notebooks),
            kernel_name="python3",
            progress_bar=progress,
        )
        executed.append(target)
    return executed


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
    """
    import typst  # imported here: only the report step needs it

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
    parser = argparse.ArgumentParser(prog="python -m hapnb.pipeline", description=__doc__)
    parser.add_argument("--root", default=None, help="project root (found from the cwd by default)")
    parser.add_argument("--smoke", action="store_true", help="small parameters, for a quick check")
    parser.add_argument("--only", nargs="*", default=None, help="notebook names to run")
    parser.add_argument("--no-report", action="store_true", help="skip the PDF step")
    parser.add_argument("--report-only", action="store_true", help="only build the PDFs")
    args = parser.parse_args(argv)
    paths = ProjectPaths.discover(args.root)
    if not args.report_only:
        import papermill as pm

        try:
            run_notebooks(paths, smoke=args.smoke, only=args.only)
        except pm.PapermillExecutionError as err:
            print(f"[hapnb] notebook failed: {err}", file=sys.stderr, flush=True)
            return 1
    if not args.no_report:
        build_reports(paths)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
