from __future__ import annotations

import numpy as np
import pytest

from hapnb.identification import (
    accuracy_evaluation,
    efficiency_evaluation,
    exact_measure,
    identify,
    ig_policy,
    random_policy,
)


def test_ig_identifies_every_published_object(table1):
    labels = table1.to_numpy()
    measure = exact_measure(labels)
    rng = np.random.default_rng(0)
    runs = [identify(labels, i, measure, ig_policy, rng) for i in range(len(labels))]
    assert all(r.outcome == "correct" for r in runs)
    assert all(r.poses[0] == 0 for r in runs)  # Pose 1 first, as the paper says


def test_ig_sequences_are_deterministic(table1):
    labels = table1.to_numpy()
    measure = exact_measure(labels)
    first = [
        identify(labels, i, measure, ig_policy, np.random.default_rng(1)).poses
        for i in range(len(labels))
    ]
    second = [
        identify(labels, i, measure, ig_policy, np.random.default_rng(99)).poses
        for i in range(len(labels))
    ]
    assert first == second


def test_ig_sequence_of_object_18_by_hand(table1):
    # Object 18 shares Pose 1's cluster 47 with 20-23; Pose 13 keeps 18, 20, 21;
    # Pose 5 keeps 18, 21; Pose 9 separates them (Table 1).
    labels = table1.to_numpy()
    run = identify(labels, 17, exact_measure(labels), ig_policy, np.random.default_rng(0))
    assert [p + 1 for p in run.poses] == [1, 13, 5, 9]


def test_random_policy_never_repeats_and_is_seeded(table1):
    labels = table1.to_numpy()
    measure = exact_measure(labels)
    a = [
        identify(labels, 17, measure, random_policy, np.random.default_rng(5)).poses
        for _ in range(3)
    ]
    b = [
        identify(labels, 17, measure, random_policy, np.random.default_rng(5)).poses
        for _ in range(3)
    ]
    assert a == b
    for poses in a:
        assert len(set(poses)) == len(poses)


def test_inconsistent_measurement_is_unidentified():
    labels = np.array([[0, 0], [0, 1], [1, 0]])
    run = identify(labels, 0, lambda _o, _p: 7, ig_policy, np.random.default_rng(0))
    assert run.outcome == "unidentified"
    assert run.grasps == 1


def test_wrong_measurement_misidentifies():
    labels = np.array([[0, 0], [1, 1]])
    run = identify(labels, 0, lambda _o, _p: 1, ig_policy, np.random.default_rng(0))
    assert run.prediction == 1
    assert run.outcome == "misidentified"


def test_duplicate_descriptions_stop_and_report_null():
    labels = np.array([[0, 1], [0, 1], [2, 2]])
    run = identify(labels, 0, exact_measure(labels), ig_policy, np.random.default_rng(0))
    assert run.outcome == "unidentified"
    assert run.grasps == 1  # pose 0 separates object 2; then nothing splits 0 from 1
    run = identify(labels, 1, exact_measure(labels), random_policy, np.random.default_rng(0))
    assert run.outcome == "unidentified"
    assert run.grasps == 2  # the baseline grasps every pose


def test_accuracy_fractions():
    labels = np.array([[0, 0], [1, 1]])
    # A measurement that is right on even calls and wrong on odd ones.
    calls = {"n": 0}

    def flaky(obj, pose):
        calls["n"] += 1
        return int(labels[obj, pose]) if calls["n"] % 2 else int(labels[1 - obj, pose])

    acc = accuracy_evaluation(labels, flaky, ig_policy, 4, np.random.default_rng(0), objects=[0])
    row = acc.iloc[0]
    assert row["correct"] == 0.5
    assert row["misidentified"] == 0.5
    assert row["correct"] + row["misidentified"] + row["unidentified"] == 1


def test_efficiency_counts_failed_attempts():
    labels = np.array([[0, 0], [0, 1], [1, 0]])
    calls = {"n": 0}

    def fails_first_grasp(obj, pose):
        calls["n"] += 1
        return 9 if calls["n"] == 1 else int(labels[obj, pose])

    eff = efficiency_evaluation(
        labels, fails_first_grasp, ig_policy, 1, np.random.default_rng(0), objects=[2]
    )
    # Attempt 1: one grasp, unidentified. Attempt 2: object 2 needs one grasp at pose 0.
    assert eff.iloc[0]["attempts"] == 2
    assert eff.iloc[0]["grasps"] == 2


def test_efficiency_gives_up_on_duplicates():
    labels = np.array([[0, 1], [0, 1]])
    eff = efficiency_evaluation(
        labels, exact_measure(labels), ig_policy, 1, np.random.default_rng(0), max_attempts=3
    )
    assert eff["grasps"].isna().all()


def test_bad_arguments_are_named():
    labels = np.array([[0, 0], [1, 1]])
    with pytest.raises(ValueError, match="truth must be a row index"):
        identify(labels, 5, exact_measure(labels), ig_policy, np.random.default_rng(0))
    with pytest.raises(ValueError, match="n_trials"):
        accuracy_evaluation(labels, exact_measure(labels), ig_policy, 0, np.random.default_rng(0))
    with pytest.raises(ValueError, match="object row index 7"):
        efficiency_evaluation(
            labels, exact_measure(labels), ig_policy, 1, np.random.default_rng(0), objects=[7]
        )
