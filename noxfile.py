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
nox -s mutation       # mutmut over the strategy core, both methods, the describer, sensor noise
"""

from __future__ import annotations

from pathlib import Path

import nox

nox.needs_version = ">=2025.2.9"
nox.options.default_venv_backend = "uv|virtualenv"

PYPROJECT = nox.project.load_toml("pyproject.toml")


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
    session.run(
        "python", "-m", "hapnb.pipeline", *session.posargs, env={"HAPNB_SIM_CACHE": str(cache)}
    )


@nox.session
def tests(session: nox.Session) -> None:
    """Unit and property tests, and a papermill smoke run of every notebook (small parameters)."""
    _install(session, "test")
    args = session.posargs or ["tests"]
    session.run("pytest", *args)


@nox.session(default=False)
def lab(session: nox.Session) -> None:
    """JupyterLab on this session's environment, with the package and the notebook group.

    The notebooks name the kernel ``python3``; the kernel spec is installed into this
    environment (``--sys-prefix``), so ``python3`` there runs this environment's Python.
    """
    _install(session, "notebooks")
    session.run("python", "-m", "ipykernel", "install", "--sys-prefix", "--name", "python3")
    session.run("jupyter", "lab", "notebooks/", *session.posargs)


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

    ``nox -s mutation`` runs the mutants of :data:`MUTATION_SUBSET` (2169 of the 3594;
    more than half an hour on two shared cores) and prints every result;
    ``nox -s mutation -- run`` runs them all, ``-- run 'hapnb.strategies.gains.*'`` some,
    and ``-- results``, ``-- show <mutant>`` or ``-- browse`` inspect them. Mutants go to
    ``mutants/``. The simulated datasets some tests build are cached in the session's
    folder, so a mutant of the sensor models is judged by the tests that call the
    sensors directly.
    """
    _install(session, "mutation")
    env = {"HAPNB_SIM_CACHE": str(Path(session.virtualenv.location) / "sim-cache")}
    if session.posargs:
        session.run("mutmut", *session.posargs, env=env)
        return
    session.run("mutmut", "run", "--max-children", "2", *MUTATION_SUBSET, env=env)
    session.run("mutmut", "results", "--all", "true", env=env)


if __name__ == "__main__":
    nox.main()
