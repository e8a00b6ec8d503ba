"""The report's selections (hapnb.objects.summaries, hapnb.beams.summaries) on hand-made tables,
and the pipeline's declared inputs and outputs."""

from __future__ import annotations

import json
import re
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from hapnb import pipeline
from hapnb.beams.summaries import (
    confusion_summary,
    hardest_start,
    table2_summary,
    votes_summary,
)
from hapnb.objects.summaries import comparison_summary, describer_summary, pick_pair, pressed_cells

# --- hapnb.objects.summaries -------------------------------------------------------------------


def _main() -> pd.DataFrame:
    rows = [
        ("IG", "elimination", "none", 1.00, 0.95, 1.7),
        ("EIG", "Bayes", "none", 1.00, 0.97, 1.8),
        ("IG", "elimination", "±20°", 0.40, 0.30, 12.0),
        ("EIG", "Bayes", "±20°", 0.99, 0.96, 6.0),  # exactly the goal and exactly half
        ("random", "Bayes", "±20°", 0.90, 0.85, 6.0),  # ties EIG + Bayes on grasps, later row
    ]
    return pd.DataFrame(
        rows,
        columns=["policy", "identifier", "uncertainty", "accuracy", "acc_ci_low", "mean_grasps"],
    )


def _gaps() -> pd.DataFrame:
    return pd.DataFrame(
        {
            "table": ["published Table 1", "published Table 1", "simulated Table 1"],
            "policy": ["IG", "EIG", "EIG"],
            "gap": [0.0, 0.0, 0.125],
        }
    )


def test_comparison_summary_by_hand():
    got = comparison_summary(
        _main(), _gaps(), extra={"codebook_k": 160}, strategies=[("IG", "elimination")]
    )
    assert got["codebook_k"] == 160
    assert got["paper_method_accuracy_20"] == 0.40
    assert got["paper_method_grasps_20"] == 12.0
    assert got["bayes_eig_accuracy_20"] == 0.99
    assert got["bayes_eig_accuracy_20_ci_low"] == 0.96
    assert got["bayes_eig_grasps_ratio_to_paper"] == 0.5
    assert got["goal_accuracy_met"] is True  # 0.99 >= 0.99
    assert got["goal_half_grasps_met"] is True  # 6 <= 12 / 2
    assert got["fewest_grasps_pair_20"] == "EIG + Bayes"  # first of the tie, in table order
    assert got["eig_gap_published"] == 0.0
    assert got["eig_gap_simulated"] == 0.125
    assert got["strategies"] == ["IG + elimination"]


def test_comparison_summary_goals_not_met():
    main = _main()
    at = (main["policy"] == "EIG") & (main["uncertainty"] == "±20°")
    main.loc[at, ["accuracy", "mean_grasps"]] = [0.9899, 6.01]
    got = comparison_summary(main, _gaps())
    assert got["goal_accuracy_met"] is False
    assert got["goal_half_grasps_met"] is False
    assert got["fewest_grasps_pair_20"] == "random + Bayes"


def test_pick_pair_names_a_missing_or_doubled_pair():
    with pytest.raises(
        ValueError, match=r"one row for rollout \+ Bayes at uncertainty '±20°', found 0"
    ):
        pick_pair(_main(), "±20°", "rollout", "Bayes")
    doubled = pd.concat([_main(), _main().iloc[[3]]])
    with pytest.raises(ValueError, match="found 2"):
        comparison_summary(doubled, _gaps())
    with pytest.raises(ValueError, match="no row at uncertainty '±30°'"):
        comparison_summary(_main(), _gaps(), setting="±30°")


def test_pressed_cells_by_hand():
    frame = pd.DataFrame(
        {
            "object": [1, 1, 1, 2, 2, 2],
            "pose": [1, 1, 2, 1, 2, 2],
            "a": [0.0, 0.5, 0.0, 0.0, 0.0, 0.0],  # pressed in one grasp of (1, 1): one cell
            "b": [1.0, 1.0, 2.0, 0.0, 3.0, 0.1],  # cells (1, 1), (1, 2), (2, 2)
            "c": [0.0] * 6,  # never pressed
        }
    )
    assert pressed_cells(frame, ["a", "b", "c"]) == {"a": 1, "b": 3, "c": 0}
    with pytest.raises(ValueError, match=r"\['d'\]"):
        pressed_cells(frame, ["d"])


def test_describer_summary_reports_the_settings_it_was_fitted_with():
    from synthetic_grasps import make_grasps

    from hapnb.objects.xia2021 import first_pose_choice
    from hapnb.strategies.descriptions import GraspDescriber

    grasps = make_grasps(n_objects=6, n_poses=4, n_trials=4, seed=3)
    describer = GraspDescriber(n_clusters=5, n_init=2, random_state=7, progress=False).fit(grasps)
    got = describer_summary(describer)
    assert got["k_used"] == 5
    assert got["elbow_k"] is None
    assert got["kmeans_n_init"] == 2
    assert got["kmeans_random_state"] == 7
    assert got["max_noise_share"] == 0.5
    assert got["split_poses"] == len(describer.split_poses_)
    assert got["split_poses_share"] == len(describer.split_poses_) / 24
    assert got["first_pose"] == first_pose_choice(describer.descriptions_)
    assert got["n_features"] + len(got["noise_columns"]) + len(got["constant_columns"]) == 12
    with pytest.raises(ValueError, match="fitted"):
        describer_summary(GraspDescriber())


# --- hapnb.beams.summaries ---------------------------------------------------------------------


def _table2(rows) -> pd.DataFrame:
    columns = [
        "tau",
        "glances_1",
        "glances_2",
        "glances_3",
        "glances_4",
        "glances_5",
        "glances_more_than_5",
        "misidentified",
        "all_below",
        "unresolved",
        "starts",
        "mean_glances",
    ]
    return pd.DataFrame(rows, columns=columns)


def test_table2_summary_by_hand():
    table = _table2(
        [
            (0.10, 6, 3, 1, 0, 0, 0, 0, 0, 0, 10, 1.5),
            (0.15, 7, 2, 0, 0, 0, 0, 1, 0, 0, 10, 1.2),  # one misidentified
            (0.20, 8, 2, 0, 0, 0, 0, 0, 0, 0, 10, 1.2),  # all correct again
            (0.25, 9, 0, 0, 0, 0, 0, 0, 1, 0, 10, 1.0),  # one with every vote below tau
        ]
    )
    got = table2_summary(table, 0.15)
    assert got["one_glance_share"] == {"0.1": 0.6, "0.15": 0.7, "0.2": 0.8, "0.25": 0.9}
    assert got["one_glance_share_low"] == 0.6
    assert got["one_glance_share_high"] == 0.9
    assert got["more_than_one_glance"] == 3  # 2 identified later, 1 misidentified
    assert got["more_than_one_glance_share"] == 0.3
    assert got["identified_after_more_than_one"] == 2
    assert got["mean_glances"] == 1.2
    assert got["all_correct_taus"] == [0.10, 0.20]
    assert got["highest_tau_all_correct"] == 0.20  # the highest, not the last before a failure


def test_table2_summary_when_no_tau_is_all_correct_and_on_bad_input():
    table = _table2([(0.10, 5, 4, 0, 0, 0, 0, 0, 0, 1, 10, 1.4)])  # one unresolved
    assert table2_summary(table, 0.10)["highest_tau_all_correct"] is None
    with pytest.raises(ValueError, match=r"τ = 0.15 is not one row"):
        table2_summary(table, 0.15)
    with pytest.raises(ValueError, match=r"lacks column\(s\) \['unresolved'\]"):
        table2_summary(table.drop(columns="unresolved"), 0.10)


def test_votes_summary_by_hand():
    votes = np.array([[0.5, 0.5], [1.0, 0.0], [0.2, 0.8]])
    proba = np.array([[0.4, 0.6], [0.7, 0.3], [0.2, 0.8]])
    got = votes_summary(votes, proba, [True, False, False])
    assert got["votes_vs_predict_proba_max_difference"] == pytest.approx(0.3)
    assert got["votes_vs_predict_proba_max_difference_symmetric"] == pytest.approx(0.1)
    assert got["votes_vs_predict_proba_max_difference_asymmetric"] == pytest.approx(0.3)
    assert (
        votes_summary(votes, proba, [False] * 3)["votes_vs_predict_proba_max_difference_symmetric"]
        == 0.0
    )
    with pytest.raises(ValueError, match="equal 2-d shapes"):
        votes_summary(votes, proba[:2], [True, False, False])


def test_confusion_summary_by_hand():
    causes = pd.DataFrame(
        {
            "cause": [
                "symmetric_repeat",
                "symmetric_repeat",
                "shared_portion",
                "shared_portion",
                "insufficient_contact",
            ],
            "true_unique": ["I50@0", "I50@10", "T50@180", "T50@180", "L50@-100"],
            "confused_207": [False, False, True, True, True],
        }
    )
    contacts = {("T50", 0): (2, 1), ("T50", 10): (3, 0), ("L50", 0): (4, 2)}
    got = confusion_summary(causes, contacts)
    assert got["by_cause_324"] == {
        "symmetric_repeat": 2,
        "shared_portion": 2,
        "insufficient_contact": 1,
    }
    assert got["by_cause_207"] == {"shared_portion": 1, "insufficient_contact": 1}  # pairs once
    assert got["confused_pairs_207"] == 2
    assert got["links_touching"] == {"3": 2, "6": 1}


def test_hardest_start_takes_the_first_of_a_tie():
    runs = [SimpleNamespace(name=n, grasps=g) for n, g in (("a", 1), ("b", 3), ("c", 3))]
    assert hardest_start(runs).name == "b"
    with pytest.raises(ValueError, match="at least one run"):
        hardest_start([])


# --- The pipeline's declared inputs and outputs ------------------------------------------------


def test_every_declared_input_is_an_output_of_an_earlier_notebook():
    made: dict[str, str] = {}
    for run in pipeline.NOTEBOOKS:
        for needed in run.inputs:
            assert needed in made, f"{run.name} reads {needed}, which no earlier notebook writes"
        assert set(run.input_parameters.values()) <= set(run.inputs)
        for out in run.outputs:
            assert out not in made, f"{out} is written by {made[out]} and {run.name}"
            made[out] = run.name


def _code(nb_path: Path) -> str:
    cells = json.loads(nb_path.read_text(encoding="utf-8"))["cells"]
    return "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")


def test_every_results_file_a_notebook_names_is_declared(paths):
    for run in pipeline.NOTEBOOKS:
        code = _code(paths.notebooks / run.name)
        named = {
            f"{folder}/{name}"
            for folder, name in re.findall(r'\b(results|processed) / "([^"]+)"', code)
        }
        declared = set(run.inputs) | set(run.outputs)
        assert named <= declared, f"{run.name} names undeclared file(s) {sorted(named - declared)}"
        assert {o for o in run.outputs if o.startswith("results/")} <= named, run.name


def test_every_results_file_a_report_reads_is_some_notebooks_output(paths):
    outputs = {o for run in pipeline.NOTEBOOKS for o in run.outputs}
    for report in pipeline.REPORTS:
        text = (paths.reports / report).read_text(encoding="utf-8")
        read = set(re.findall(r'(?:json|csv)\("(results/[^"]+)"', text))
        assert read, report
        assert read <= outputs, f"{report} reads {sorted(read - outputs)}, which no notebook writes"


def _stub(monkeypatch, *, write_outputs=True):
    import papermill as pm

    ran = []

    def execute(source, target, parameters, **_kwargs):
        name = Path(source).name
        ran.append((name, parameters))
        Path(target).write_text("{}")
        if write_outputs:
            run = next(r for r in pipeline.NOTEBOOKS if r.name == name)
            for out in run.outputs:
                path = pipeline.declared_path(
                    out,
                    results_dir=Path(parameters["results_dir"]),
                    processed_dir=Path(parameters["processed_dir"])
                    if "processed_dir" in parameters
                    else Path(parameters.get("results_dir")),
                )
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_text("{}")

    monkeypatch.setattr(pm, "execute_notebook", execute)
    return ran


def _dirs(tmp_path):
    return {
        "output_dir": tmp_path / "executed",
        "results_dir": tmp_path / "results",
        "figures_dir": tmp_path / "figures",
        "processed_dir": tmp_path / "processed",
        "progress": False,
    }


def test_a_missing_input_names_the_notebook_the_file_and_its_maker(paths, tmp_path, monkeypatch):
    ran = _stub(monkeypatch)
    with pytest.raises(
        pipeline.MissingFileError,
        match=r"09-comparison-beams\.ipynb needs .*beams_single_glance\.json.*07-beam-study\.ipynb",
    ):
        pipeline.run_notebooks(paths, only=["09-comparison-beams.ipynb"], **_dirs(tmp_path))
    assert ran == []  # refused before anything ran
    with pytest.raises(
        pipeline.MissingFileError, match=r"06-your-own-data\.ipynb needs .*05-scenario2"
    ):
        pipeline.run_notebooks(paths, only=["06-your-own-data.ipynb"], **_dirs(tmp_path))


def test_an_input_made_by_an_earlier_selected_notebook_is_fine(paths, tmp_path, monkeypatch):
    ran = _stub(monkeypatch)
    pipeline.run_notebooks(
        paths, only=["07-beam-study.ipynb", "09-comparison-beams.ipynb"], **_dirs(tmp_path)
    )
    assert [name for name, _ in ran] == ["07-beam-study.ipynb", "09-comparison-beams.ipynb"]
    assert not (tmp_path / "results" / pipeline.INCOMPLETE_FILE).exists()


def test_the_template_is_told_where_notebook_05_wrote_unless_p_says_otherwise(
    paths, tmp_path, monkeypatch
):
    ran = _stub(monkeypatch)
    dirs = _dirs(tmp_path)
    (tmp_path / "processed").mkdir()
    (tmp_path / "processed" / "xia2021_simulated_grasps.csv").write_text("x\n")
    pipeline.run_notebooks(paths, only=["06-your-own-data.ipynb"], **dirs)
    assert ran[-1][1]["data_path"] == str(tmp_path / "processed" / "xia2021_simulated_grasps.csv")
    (tmp_path / "processed" / "xia2021_simulated_grasps.csv").unlink()
    mine = tmp_path / "mine.csv"
    mine.write_text("x\n")
    pipeline.run_notebooks(
        paths, only=["06-your-own-data.ipynb"], parameters={"data_path": str(mine)}, **dirs
    )  # no longer needs 05's file
    assert ran[-1][1]["data_path"] == str(mine)
    # A file named with -p that is nowhere the notebook looks is refused before it runs.
    n_runs = len(ran)
    with pytest.raises(
        pipeline.MissingFileError, match=r"-p data_path 'absent\.csv'.*no such file"
    ):
        pipeline.run_notebooks(
            paths, only=["06-your-own-data.ipynb"], parameters={"data_path": "absent.csv"}, **dirs
        )
    assert len(ran) == n_runs


def test_a_notebook_that_does_not_write_its_outputs_fails(paths, tmp_path, monkeypatch):
    _stub(monkeypatch, write_outputs=False)
    with pytest.raises(
        pipeline.MissingFileError,
        match=r"03-figure6-grasps\.ipynb ran but did not write .*figure6_grasps\.csv",
    ):
        pipeline.run_notebooks(paths, only=["03-figure6-grasps.ipynb"], **_dirs(tmp_path))
    state = json.loads((tmp_path / "results" / pipeline.INCOMPLETE_FILE).read_text())
    assert state["03-figure6-grasps.ipynb"].startswith("failed")


def test_declared_paths_must_name_a_folder(tmp_path):
    assert (
        pipeline.declared_path(
            "processed/x.csv", results_dir=tmp_path / "r", processed_dir=tmp_path / "p"
        )
        == tmp_path / "p" / "x.csv"
    )
    with pytest.raises(ValueError, match=r"'figures/x\.png' must be"):
        pipeline.declared_path("figures/x.png", results_dir=tmp_path, processed_dir=tmp_path)
    assert pipeline.maker_of("results/beams_single_glance.json") == "07-beam-study.ipynb"
    assert pipeline.maker_of("results/nothing.json") is None
