"""The pipeline's command line and the kernel the notebooks run on."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from hapnb import pipeline
from hapnb.paths import ProjectPaths


def test_every_notebook_names_the_kernel_of_this_environment(paths):
    from jupyter_client.kernelspec import KernelSpecManager

    names = {
        json.loads(p.read_text())["metadata"]["kernelspec"]["name"]
        for p in paths.notebooks.glob("*.ipynb")
    }
    assert names == {"python3"}
    spec = KernelSpecManager().get_kernel_spec("python3")
    # jupyter_client runs a bare "python" as the launching interpreter (sys.executable).
    exe = sys.executable if spec.argv[0] in ("python", "python3") else spec.argv[0]
    assert Path(exe).absolute().is_relative_to(Path(sys.prefix).absolute()), (spec.argv, sys.prefix)
    assert Path(spec.resource_dir).resolve().is_relative_to(Path(sys.prefix).resolve())


@pytest.mark.parametrize(
    ("declared", "text", "expected"),
    [
        ("int", "12", 12),
        ("float", "2.5", 2.5),
        ("str", "abc", "abc"),
        ("bool", "false", False),
        ("list[float]", "[0.0, 20.0]", [0.0, 20.0]),
    ],
)
def test_parameters_are_converted_to_the_declared_type(declared, text, expected):
    assert pipeline.convert_parameter("x", text, declared, "nb.ipynb") == expected


def _stub_papermill(monkeypatch, fail_on=None):
    import papermill as pm

    ran = []

    def execute(source, target, parameters, **_kwargs):
        name = Path(source).name
        ran.append((name, parameters))
        if name == fail_on:
            raise pm.PapermillExecutionError(0, 1, "boom", "RuntimeError", "boom", [])
        Path(target).write_text("{}")
        run = next(r for r in pipeline.NOTEBOOKS if r.name == name)
        for out in run.outputs:  # a real notebook writes its declared outputs
            path = pipeline.declared_path(
                out,
                results_dir=Path(parameters["results_dir"]),
                processed_dir=Path(parameters.get("processed_dir", parameters["results_dir"])),
            )
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text("{}")

    monkeypatch.setattr(pm, "execute_notebook", execute)
    return ran


def test_p_reaches_the_notebook_with_its_type(paths, tmp_path, monkeypatch):
    ran = _stub_papermill(monkeypatch)
    pipeline.run_notebooks(
        paths,
        output_dir=tmp_path / "x",
        results_dir=tmp_path / "r",
        only=["03-figure6-grasps.ipynb"],
        parameters={"n_trials": "7"},
        progress=False,
    )
    assert ran[0][1]["n_trials"] == 7
    assert not (tmp_path / "r" / pipeline.INCOMPLETE_FILE).exists()


def test_a_failed_run_stops_report_only_from_using_stale_results(tmp_path, monkeypatch, paths):
    import shutil

    root = tmp_path / "project"
    shutil.copytree(paths.external, root / "data" / "external")
    shutil.copy(paths.root / "pyproject.toml", root)
    shutil.copytree(paths.notebooks, root / "notebooks")
    (root / "reports" / "results").mkdir(parents=True)
    (root / "reports" / "results" / "figure6_grasps.csv").write_text("stale\n")
    _stub_papermill(monkeypatch, fail_on="03-figure6-grasps.ipynb")
    argv = [
        "--root",
        str(root),
        "--only",
        "02-table2-information-gain.ipynb",
        "03-figure6-grasps.ipynb",
        "--no-report",
        "--jobs",
        "1",  # in this process, where papermill is stubbed
    ]
    assert pipeline.main(argv) == 1
    state = json.loads((root / "reports" / "results" / pipeline.INCOMPLETE_FILE).read_text())
    assert list(state) == ["03-figure6-grasps.ipynb"]
    assert state["03-figure6-grasps.ipynb"].startswith("failed")
    import typst  # noqa: F401 - the report step would import it

    assert pipeline.main(["--root", str(root), "--report-only"]) == 1
    # Rerunning the failed notebook clears the mark.
    _stub_papermill(monkeypatch)
    assert (
        pipeline.main(
            ["--root", str(root), "--only", "03-figure6-grasps.ipynb", "--no-report", "--jobs", "1"]
        )
        == 0
    )
    assert not (root / "reports" / "results" / pipeline.INCOMPLETE_FILE).exists()


def test_project_paths_resolve_against_the_root_from_anywhere(paths, tmp_path, monkeypatch):
    monkeypatch.chdir(paths.notebooks)
    found = ProjectPaths.discover()
    assert found.resolve("reports/results") == paths.root / "reports" / "results"
    assert found.resolve(tmp_path) == tmp_path
    assert ProjectPaths(str(paths.root)).resolve("reports") == paths.root / "reports"  # a str root
    assert found.find_input("data/external/xia2021_table1_labels.csv").is_file()
    with pytest.raises(FileNotFoundError, match="looked in"):
        found.find_input("nowhere.csv")
    # Another working directory (a notebook kernel's) is looked in first.
    (tmp_path / "mine.csv").write_text("x\n")
    assert found.find_input("mine.csv", cwd=tmp_path) == tmp_path / "mine.csv"
    with pytest.raises(FileNotFoundError, match=r"mine\.csv"):
        found.find_input("mine.csv")  # not in notebooks/ nor at the root


def test_result_files_are_readable_by_others(tmp_path):
    import os

    import matplotlib.figure

    from hapnb.results import save_figure, write_csv, write_json

    old = os.umask(0o022)
    try:
        import pandas as pd

        paths_written = [
            write_json({"a": 1}, tmp_path / "a.json"),
            write_csv(pd.DataFrame({"a": [1.5]}), tmp_path / "a.csv"),
            save_figure(matplotlib.figure.Figure(), tmp_path / "a.png"),
        ]
    finally:
        os.umask(old)
    for path in paths_written:
        assert path.stat().st_mode & 0o777 == 0o644, path.name
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []  # no temp left


def test_a_notebook_starts_after_the_longest_chain_and_its_makers():
    a = pipeline.NotebookRun("a", outputs=("results/a.csv",), minutes=1.0)
    b = pipeline.NotebookRun("b", inputs=("results/a.csv",), minutes=2.0)
    c = pipeline.NotebookRun("c", minutes=0.5)
    longest = pipeline._critical_minutes([a, b, c], {"a": set(), "b": {"a"}, "c": set()})
    # a heads a chain of 1 + 2 minutes; b and c stand alone.
    assert longest == {"a": 3.0, "b": 2.0, "c": 0.5}


def test_no_notebook_starts_after_one_fails(paths, tmp_path, monkeypatch):
    ran = _stub_papermill(monkeypatch, fail_on="02-table2-information-gain.ipynb")
    import papermill as pm

    with pytest.raises(pm.PapermillExecutionError):
        pipeline.run_notebooks(
            paths,
            output_dir=tmp_path / "x",
            results_dir=tmp_path / "r",
            only=[
                "01-table1-dataset.ipynb",
                "02-table2-information-gain.ipynb",
                "04-simulator.ipynb",
            ],
            progress=False,
        )
    assert [name for name, _ in ran] == [
        "01-table1-dataset.ipynb",
        "02-table2-information-gain.ipynb",
    ]
    state = json.loads((tmp_path / "r" / pipeline.INCOMPLETE_FILE).read_text())
    assert state["02-table2-information-gain.ipynb"].startswith("failed")
    assert state["04-simulator.ipynb"] == "not run yet"


def test_jobs_below_one_are_refused(capsys):
    with pytest.raises(SystemExit):
        pipeline.main(["--jobs", "0"])
    assert "--jobs must be at least 1" in capsys.readouterr().err


def test_kernels_get_one_thread_per_numerical_library_unless_told(monkeypatch):
    """_execute sets OMP/OpenBLAS/MKL threads to 1 before papermill starts the kernel (which
    inherits the environment), and leaves a value the caller set."""
    import papermill

    seen = {}

    def fake_execute(*_args, **_kwargs):
        seen.update(
            {name: pipeline.os.environ.get(name) for name in pipeline.KERNEL_THREAD_VARIABLES}
        )

    monkeypatch.setattr(papermill, "execute_notebook", fake_execute)
    for name in pipeline.KERNEL_THREAD_VARIABLES:
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("MKL_NUM_THREADS", "3")
    pipeline._execute("in.ipynb", "out.ipynb", {}, ".", False)
    assert seen == {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "3"}


def test_a_count_whose_default_is_zero_takes_zero_and_others_do_not():
    # Notebook 06 declares n_clusters: int = 0 ("0 chooses K by the elbow method") and
    # k_max: int = 0 (the describer's default range); a count declared as 10 needs >= 1.
    from hapnb.pipeline import convert_parameter

    assert convert_parameter("n_clusters", "0", "int", "06", default="0") == 0
    assert convert_parameter("k_max", "0", "int", "06", default="0") == 0
    with pytest.raises(ValueError, match="a count must be >= 0, got -1"):
        convert_parameter("n_clusters", "-1", "int", "06", default="0")
    with pytest.raises(ValueError, match="a count must be >= 1, got 0"):
        convert_parameter("repeats", "0", "int", "04", default="10")
    with pytest.raises(ValueError, match="a share must lie in"):
        convert_parameter("max_noise_share", "1.5", "float", "05", default="0.5")
    assert convert_parameter("noise_scales", "[0.0, 2.5]", "list", "09", default="[1.0]") == [
        0.0,
        2.5,
    ]
