#!/usr/bin/env -S uv run --script
# /// script
# dependencies = ["nox[uv]"]
# ///
"""nox sessions: ``reproduce`` rebuilds every result and report; ``tests`` runs the tests.

python3 -m pip install "nox[uv]"
nox -s reproduce      # notebooks -> reports/results, reports/figures, reports/*.pdf
nox -s tests          # unit, property and notebook tests
nox -s lint           # ruff and sp-repo-review
nox -s benchmark      # speed comparisons, printed side by side
nox -s lab            # JupyterLab on the project's environment (notebook group installed)
nox -s own-data -- my_grasps.csv --object-col item   # notebook 06 on your own grasp table
nox -s mutation       # mutmut over the strategy core, both methods, the describer, sensor noise
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

import nox

nox.needs_version = ">=2025.2.9"
nox.options.default_venv_backend = "uv|virtualenv"

PYPROJECT = nox.project.load_toml("pyproject.toml")


def _bytecode(session: nox.Session) -> dict[str, str]:
    """Let the session's processes keep compiled bytecode, in the session's own folder.

    Without .pyc files every notebook kernel compiles numpy, scipy, pandas and scikit-learn
    from source again (measured: 12.1 s to import the two comparison modules and pyplot,
    3.9 s with their bytecode kept); a shell that sets ``PYTHONDONTWRITEBYTECODE`` would
    impose that on each of the reproduce's ten kernels. The bytecode goes under the
    session's virtualenv (``PYTHONPYCACHEPREFIX``), never beside the project's sources.
    """
    return {
        "PYTHONDONTWRITEBYTECODE": "",
        "PYTHONPYCACHEPREFIX": str(Path(session.virtualenv.location) / "pycache"),
    }


def _install(session: nox.Session, *groups: str) -> None:
    session.install("-e", ".")
    for group in groups:
        session.install(*nox.project.dependency_groups(PYPROJECT, group))


@nox.session
def reproduce(session: nox.Session) -> None:
    """Run every notebook through papermill, write results and figures, build the PDFs."""
    # The pins last: the numerical libraries at the versions the reports were made with.
    _install(session, "notebooks", "report", "reproduce-pins")
    # Simulated datasets are cached by a hash of all their inputs (hapnb.sim.cache).
    cache = Path(__file__).parent / "data" / "interim" / "sim-cache"
    env = {"HAPNB_SIM_CACHE": str(cache), **_bytecode(session)}
    session.run("python", "-m", "hapnb.pipeline", *session.posargs, env=env)


@nox.session
def tests(session: nox.Session) -> None:
    """Unit and property tests, the package's doctests, and a papermill smoke run of every
    notebook (small parameters)."""
    _install(session, "test")
    args = session.posargs or ["tests", "hapnb", "--doctest-modules"]
    session.run("pytest", *args, env=_bytecode(session))


def lab_arguments(posargs: list[str], *, as_root: bool) -> list[str]:
    """The ``jupyter lab`` command line: ``--allow-root`` added when running as root.

    JupyterLab refuses to start as root ("Running as root is not recommended")
    unless told, and containers and many lab machines run as root.
    """
    root = ["--allow-root"] if as_root and "--allow-root" not in posargs else []
    return ["jupyter", "lab", "notebooks/", *root, *posargs]


@nox.session(default=False)
def lab(session: nox.Session) -> None:
    """JupyterLab on this session's environment, with the package and the notebook group.

    The notebooks name the kernel ``python3``; the kernel spec is installed into this
    environment (``--sys-prefix``), so ``python3`` there runs this environment's Python.
    As root, JupyterLab is started with ``--allow-root``.
    """
    _install(session, "notebooks")
    session.run("python", "-m", "ipykernel", "install", "--sys-prefix", "--name", "python3")
    as_root = hasattr(os, "geteuid") and os.geteuid() == 0
    session.run(*lab_arguments(session.posargs, as_root=as_root))


#: ``nox -s own-data`` options and the notebook 06 parameter each sets.
OWN_DATA_OPTIONS = {
    "--object-col": "object_col",
    "--pose-col": "pose_col",
    "--trial-col": "trial_col",
    "--sensor-columns": "sensor_columns",
    "--sep": "sep",
    "--held-out": "held_out",
    "--n-clusters": "n_clusters",
    "--k-max": "k_max",
    "--confidence": "confidence",
    "--strategies": "strategies",
}


def own_data_arguments(posargs: list[str], invoked_from: str | Path) -> list[str]:
    """The pipeline command line of ``nox -s own-data -- TABLE [options]``.

    Parameters
    ----------
    posargs : list of str
        The grasp table, then options of :data:`OWN_DATA_OPTIONS` (and
        ``--no-progress``).
    invoked_from : str or Path
        The folder nox was started in: a relative table path is taken from there.

    Returns
    -------
    list of str
        ``python -m hapnb.pipeline --only 06-your-own-data.ipynb -p ... --no-report``:
        the pipeline checks every parameter against the notebook before it runs,
        creates ``reports/executed``, ``reports/results`` and ``reports/figures``,
        and writes the executed notebook there.

    Raises
    ------
    SystemExit
        For a missing table or an unknown option, with argparse's message.
    """
    parser = argparse.ArgumentParser(
        prog="nox -s own-data --",
        description="Run notebook 06 on your own grasp table (CSV or Parquet).",
    )
    parser.add_argument("table", help="the grasp table, one row per grasp")
    for option, name in OWN_DATA_OPTIONS.items():
        parser.add_argument(option, dest=name, default=None, help=f"notebook 06's {name}")
    parser.add_argument("--no-progress", action="store_true", help="no progress bars")
    args = parser.parse_args(posargs)
    table = Path(args.table)
    table = table if table.is_absolute() else Path(invoked_from) / table
    if not table.is_file():
        parser.error(f"grasp table {str(table)!r} does not exist")
    command = ["python", "-m", "hapnb.pipeline", "--only", "06-your-own-data.ipynb"]
    command += ["-p", "data_path", str(table.resolve())]
    for name in OWN_DATA_OPTIONS.values():
        value = getattr(args, name)
        if value is not None:
            command += ["-p", name, value]
    if args.no_progress:
        command += ["-p", "progress", "false"]
    return [*command, "--jobs", "1", "--no-report"]


@nox.session(name="own-data", default=False)
def own_data(session: nox.Session) -> None:
    """Notebook 06 on your own grasp table: ``nox -s own-data -- table.csv --object-col item``.

    Writes the executed notebook to ``reports/executed/06-your-own-data.ipynb``, its
    numbers to ``reports/results/template_*`` and its figures to
    ``reports/figures/template_*.png``; ``--help`` lists the options.
    """
    command = own_data_arguments(session.posargs, session.invoked_from)
    _install(session, "notebooks")
    session.run(*command)


@nox.session(default=False)
def lint(session: nox.Session) -> None:
    """ruff, and the Scientific Python repo-review checks."""
    session.install(*nox.project.dependency_groups(PYPROJECT, "lint"))
    session.run("ruff", "check", ".")
    session.run("ruff", "format", "--check", ".")
    session.run("repo-review", ".")


@nox.session(default=False)
def benchmark(session: nox.Session) -> None:
    """Speed benchmarks, each reporting ratios measured side by side in one run."""
    _install(session)
    session.run("python", "benchmarks/bench_information_gain.py", *session.posargs)
    session.run("python", "benchmarks/bench_simulator.py")
    session.run("python", "benchmarks/bench_policies.py")
    session.run("python", "benchmarks/bench_describer.py")


#: The mutants ``nox -s mutation`` runs by default (fnmatch patterns on mutmut's mutant
#: names): every mutant of the files in ``[tool.mutmut] only_mutate`` except the
#: argument checks (gains.encode_labels/_candidate_codes, evaluation's _check_* and
#: wrappers, references' _checked_codes/label_classes, the describer's fit,
#: parameter checks, K search, prediction and identification helpers), which a full
#: run (``nox -s mutation -- run``) adds at about four times the cost.
MUTATION_SUBSET = (
    "hapnb.strategies.ties.*",
    "hapnb.strategies.gains.x_binary_entropy__*",
    "hapnb.strategies.gains.x__gain_by_cluster_size__*",
    "hapnb.strategies.gains.x__pose_cluster_counts__*",
    "hapnb.strategies.gains.x_information_gain__*",
    "hapnb.strategies.gains.x_pose_gain_summary__*",
    "hapnb.strategies.gains.x_choose_pose_ig__*",
    "hapnb.strategies.gains.x_expected_information_gain*",
    "hapnb.strategies.likelihood.*",
    "hapnb.strategies.identifiers.*",
    "hapnb.strategies.policies.*",
    "hapnb.strategies.loop.*",
    "hapnb.strategies.evaluation.x_evaluate__*",
    "hapnb.strategies.evaluation.x_summarise__*",
    "hapnb.strategies.references.x__separating_counts__*",
    "hapnb.strategies.references.x_random_grasps_distribution__*",
    "hapnb.strategies.references.x_expected_random_grasps__*",
    "hapnb.strategies.references.x_optimal_policy__*",
    "hapnb.strategies.references.xǁOptimalPolicyǁ*",
    "hapnb.strategies.descriptions.x__canonical__*",
    "hapnb.strategies.descriptions.x_elbow_k__*",
    "hapnb.strategies.descriptions.xǁGraspDescriberǁ_describe__*",
    "hapnb.beams.method.*",
    "hapnb.objects.xia2021.*",
    "hapnb.sim.noise.*",
    "hapnb.sim.sensors.*",
)


@nox.session(default=False)
def mutation(session: nox.Session) -> None:
    """Mutation testing (mutmut) of the files and with the fast tests named in ``[tool.mutmut]``.

    ``nox -s mutation`` runs the mutants of :data:`MUTATION_SUBSET` (2959 of the 4995;
    more than half an hour on two shared cores) and prints every result;
    ``nox -s mutation -- run`` runs them all, ``-- run 'hapnb.strategies.gains.*'`` some,
    and ``-- results``, ``-- show <mutant>`` or ``-- browse`` inspect them. Mutants go to
    ``mutants/``. The simulated datasets some tests build are cached in the session's
    folder, so a mutant of the sensor models is judged by the tests that call the
    sensors directly.
    """
    _install(session, "mutation")
    # One BLAS/OpenMP thread: mutmut forks its workers from a process whose numerical
    # libraries have started their thread pools, and a forked child can wait for ever on a
    # lock a thread held at the fork (workers idle at 0% CPU until mutmut times them out,
    # counted as "timeout" though no test ran to its end).
    env = {
        "HAPNB_SIM_CACHE": str(Path(session.virtualenv.location) / "sim-cache"),
        "OMP_NUM_THREADS": "1",
        "OPENBLAS_NUM_THREADS": "1",
        "MKL_NUM_THREADS": "1",
    }
    if session.posargs:
        session.run("mutmut", *session.posargs, env=env)
        return
    session.run("mutmut", "run", "--max-children", "2", *MUTATION_SUBSET, env=env)
    session.run("mutmut", "results", "--all", "true", env=env)


if __name__ == "__main__":
    nox.main()
