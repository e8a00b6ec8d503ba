"""Figure 6 and Scenario 2 on tables small enough to work out by hand."""

from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from hapnb.objects.scenario2 import ClusterBank, scenario2_summary, scenario2_tables
from hapnb.objects.xia2021 import figure6_summary, figure6_table

# Three objects, two poses. Pose 0 puts objects 0 and 1 together, pose 1 puts 0 and 2.
# Algorithm 1: both poses have the same MIG and AIG, so it takes pose 0; object 2 is then
# alone (1 grasp) and objects 0 and 1 need pose 1 as well (2 grasps).
# The random baseline: object 0 always needs both poses (2); object 1 is alone after pose 1
# (1 grasp, half the time) and otherwise needs 2: expectation 1.5, sd 0.5; object 2 likewise.
LABELS = pd.DataFrame([[0, 0], [0, 1], [1, 0]], index=["a", "b", "c"], columns=[1, 2])


def test_figure6_table_by_hand():
    table = figure6_table(LABELS, n_trials=400, rng=np.random.default_rng(0))
    assert table["object"].tolist() == ["a", "b", "c"]
    assert table["ig_grasps"].tolist() == [2.0, 2.0, 1.0]
    np.testing.assert_allclose(table["baseline_exact"], [2.0, 1.5, 1.5])
    np.testing.assert_allclose(table["baseline_exact_sd"], [0.0, 0.5, 0.5])
    # Either first pose is optimal: 5 grasps over the three objects.
    assert table["optimal_grasps"].sum() == 5.0
    # 400 seeded trials of the baseline land within 3 standard errors of the expectation.
    se = 0.5 / np.sqrt(400)
    assert abs(table.loc[1, "baseline_mean"] - 1.5) < 3 * se
    assert table.loc[0, "baseline_mean"] == 2.0
    assert table.loc[0, "baseline_sd"] == 0.0


def test_figure6_summary_by_hand():
    table = pd.DataFrame(
        {
            "object": ["a", "b", "c"],
            "ig_grasps": [2.0, 2.0, 1.0],
            "baseline_mean": [2.0, 1.5, 1.75],
            "baseline_sd": [0.0, 0.5, 0.4],
            "baseline_exact": [2.0, 1.5, 1.5],
            "baseline_exact_sd": [0.0, 0.5, 0.5],
            "optimal_grasps": [2.0, 2.0, 1.0],
        }
    )
    summary = figure6_summary(table, n_trials=4)
    assert summary["ig_mean"] == pytest.approx(5 / 3)
    assert summary["ig_total"] == 5.0
    assert summary["baseline_mean_trials"] == pytest.approx(5.25 / 3)
    assert summary["baseline_exact_mean"] == pytest.approx(5 / 3)
    # The mean of 3 objects x 4 trials: sqrt(sum of variances / 4) / 3.
    se = np.sqrt(0.5 / 4) / 3
    assert summary["baseline_se_of_trial_mean"] == pytest.approx(se)
    assert summary["paper_baseline_z"] == pytest.approx(
        (summary["paper_baseline_mean"] - 5 / 3) / se
    )
    assert summary["paper_ig_total_implied"] == pytest.approx(summary["paper_ig_mean"] * 3)


def _describer():
    return SimpleNamespace(descriptions_=LABELS)


def test_scenario2_with_an_exact_bank_is_scenario1():
    bank = ClusterBank(np.repeat(LABELS.to_numpy()[:, :, None], 3, axis=2), ["a", "b", "c"], [1, 2])
    accuracy, efficiency = scenario2_tables(_describer(), bank, 5, np.random.default_rng(0))
    assert accuracy["correct"].tolist() == [1.0, 1.0, 1.0]
    assert efficiency["mean_grasps"].tolist() == [2.0, 2.0, 1.0]
    assert efficiency["gave_up"].tolist() == [0, 0, 0]
    assert (accuracy["correct_ci_low"] < 1.0).all()


def test_scenario2_a_flaky_grasp_by_hand():
    # Object c reads cluster 0 at pose 0 in half the bank's grasps. Then a and b remain,
    # pose 1 reads c's 0, and a is named: misidentified. Otherwise c is named at once.
    clusters = np.repeat(LABELS.to_numpy()[:, :, None], 2, axis=2)
    clusters[2, 0, 1] = 0
    bank = ClusterBank(clusters, ["a", "b", "c"], [1, 2])
    accuracy, efficiency = scenario2_tables(_describer(), bank, 400, np.random.default_rng(1))
    row = accuracy.set_index("object").loc["c"]
    se = 0.5 / np.sqrt(400)
    assert abs(row["correct"] - 0.5) < 3 * se
    assert row["correct"] + row["misidentified"] == pytest.approx(1.0)
    # Grasps to a correct answer: a geometric number of failed 2-grasp attempts, then 1
    # grasp: 1 + 2 * (1 - p) / p = 3 for p = 1/2.
    c = efficiency.set_index("object").loc["c"]
    assert abs(c["mean_grasps"] - 3.0) < 3 * c["sd_grasps"] / np.sqrt(400)
    # a and b never see the flaky grasp.
    assert accuracy.set_index("object").loc[["a", "b"], "correct"].tolist() == [1.0, 1.0]


def test_scenario2_summary_by_hand():
    accuracy = pd.DataFrame(
        {
            "object": ["a", "b", "c"],
            "correct": [1.0, 0.5, 0.75],
            "misidentified": [0.0, 0.5, 0.0],
            "unidentified": [0.0, 0.0, 0.25],
        }
    )
    efficiency = pd.DataFrame(
        {
            "object": ["a", "b", "c"],
            "trials": [4, 4, 4],
            "mean_grasps": [2.0, 6.0, 4.0],
            "gave_up": [0, 1, 0],
        }
    )
    without = pd.DataFrame({"object": ["a", "b", "c"], "grasps": [2, 2, 1]})
    summary = scenario2_summary(
        accuracy, efficiency, without, {"a": True, "b": False, "c": False}, n_most=2
    )
    assert summary["mean_grasps"] == 4.0
    assert summary["mean_grasps_without"] == pytest.approx(5 / 3)
    assert summary["most_affected_by_grasps"] == ["b", "c"]
    assert summary["least_accurate"] == ["b", "c"]
    assert summary["overall_correct"] == pytest.approx(0.75)
    assert summary["mean_grasps_round"] == 2.0
    assert summary["mean_grasps_not_round"] == 5.0
    assert summary["correct_not_round"] == pytest.approx(0.625)
    assert summary["gave_up_trials"] == 1
    # One round object: its group has no spread, so the difference (5 - 2 = 3 grasps;
    # 0.625 - 1 = -0.375 correct) comes without an interval, as null (NaN is not JSON).
    assert summary["grasps_not_round_minus_round"] == [3.0, None, None]
    assert summary["correct_round_minus_not_round"] == [pytest.approx(0.375), None, None]
    json.loads(json.dumps(summary), parse_constant=lambda c: pytest.fail(f"{c} in the JSON"))


def test_scenario2_starting_at_a_fixed_pose_by_hand():
    # IG would start at pose 1 (column 0). Started at pose 2 instead: b is alone after
    # pose 2 (1 grasp); a and c share cluster 0 there and need pose 1 too (2 grasps).
    bank = ClusterBank(np.repeat(LABELS.to_numpy()[:, :, None], 3, axis=2), ["a", "b", "c"], [1, 2])
    _, from_1 = scenario2_tables(_describer(), bank, 5, np.random.default_rng(0), start_pose=1)
    _, from_2 = scenario2_tables(_describer(), bank, 5, np.random.default_rng(0), start_pose=2)
    assert from_1["mean_grasps"].tolist() == [2.0, 2.0, 1.0]
    assert from_2["mean_grasps"].tolist() == [2.0, 1.0, 2.0]
    with pytest.raises(ValueError, match=r"start_pose 3 is not one of the poses \[1, 2\]"):
        scenario2_tables(_describer(), bank, 5, np.random.default_rng(0), start_pose=3)


def test_the_prediction_spread_refuses_an_unknown_force_limit_before_any_work(tmp_path):
    from hapnb.objects.prediction_spread import main, prediction_spread
    from hapnb.paths import ProjectPaths

    with pytest.raises(ValueError, match="force_limit must be one of"):
        prediction_spread([0], ProjectPaths(tmp_path), "stall")
    with pytest.raises(SystemExit) as stop:
        main(["--force-limit", "stall"])
    assert stop.value.code == 2


@pytest.mark.parametrize("step", [0.0, -0.002, 0.05, float("nan")])
def test_the_prediction_spread_refuses_a_bad_timestep_before_any_work(tmp_path, step):
    from hapnb.objects.prediction_spread import main, prediction_spread
    from hapnb.paths import ProjectPaths

    with pytest.raises(ValueError, match="timestep must be a number of seconds"):
        prediction_spread([0], ProjectPaths(tmp_path), "model", step)
    with pytest.raises(SystemExit) as stop:
        main(["--timestep", str(step)])
    assert stop.value.code == 2
