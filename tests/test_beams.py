from __future__ import annotations

import numpy as np
import pytest

from hapnb.beams import (
    BeamDataset,
    build_beam_dataset,
    collected_aoas,
    held_out_glances,
    identify_beam,
    information_per_shift,
    rotational_period,
    threshold_sweep,
    train_forest,
    tree_votes,
    wrap_angle,
)
from hapnb.sim import Noise, load_catalogue


@pytest.fixture(scope="module")
def exact():
    data = build_beam_dataset(Noise(), seed=0)
    forest, train, test = train_forest(data, seed=0)
    return data, forest, train, test


def test_information_by_hand():
    # 2 beams x 36 AoAs x 2 sensors; candidates (beam 0, AoA 0) and (beam 1, AoA 0).
    expected = np.zeros((2, 36, 2))
    expected[0, 1] = [1.0, 2.0]  # at a shift of 10 degrees the two candidates read
    expected[1, 1] = [3.0, 2.0]  # [1, 2] and [3, 2]: variances 1 and 0, I = 1
    expected[0, 5] = [0.0, 0.0]
    expected[1, 5] = [0.0, 6.0]  # shift 50: variances 0 and 9, I = 9
    info = information_per_shift(expected, [(0, 0), (1, 0)])
    assert info.shape == (35,)
    assert info[0] == pytest.approx(1.0)
    assert info[4] == pytest.approx(9.0)
    assert int(np.argmax(info)) == 4
    # Three candidates, one sensor: readings 0, 3, 6 -> population variance 6.
    expected = np.zeros((3, 36, 1))
    expected[:, 2, 0] = [0.0, 3.0, 6.0]
    assert information_per_shift(expected, [(0, 0), (1, 0), (2, 0)])[1] == pytest.approx(6.0)


def test_chosen_shift_is_the_most_informative():
    data = BeamDataset(
        grasps=None,
        periods={"A": 360, "B": 360},
        sensors=["s"],
        labels=[],
        expected=np.zeros((2, 36, 1)),
        beams=["A", "B"],
    )
    data.expected[1, 3, 0] = 5.0  # only a shift of 30 degrees tells A@-170 from B@-170
    classes = ["A@-170", "B@-170", "A@-140", "B@-140"]

    def votes(beam, aoa):
        if aoa == -170:
            return np.array([0.5, 0.5, 0.0, 0.0])
        return np.array([0.0, 0.0, 1.0, 0.0]) if beam == "A" else np.array([0.0, 0.0, 0.0, 1.0])

    run = identify_beam(data, classes, votes, "B", -170, 0.15)
    assert run.shifts == [30]
    assert run.aoas == [-170, -140]
    assert run.outcome == "identified"
    assert run.answer == ["B@-140"]


def test_symmetric_repeats_stop_and_votes_below_tau_fail():
    data = BeamDataset(
        grasps=None,
        periods={"S": 90},
        sensors=["s"],
        labels=[],
        expected=np.zeros((1, 36, 1)),
        beams=["S"],
    )
    classes = ["S@0", "S@90", "S@10"]
    run = identify_beam(data, classes, lambda _b, _a: np.array([0.4, 0.4, 0.2]), "S", 0, 0.3)
    assert run.glances == 1
    assert run.outcome == "identified"
    assert sorted(run.answer) == ["S@0", "S@90"]
    run = identify_beam(data, classes, lambda _b, _a: np.array([0.3, 0.3, 0.4]), "S", 0, 0.5)
    assert run.outcome == "all_below"


def test_candidates_carry_over_the_rotation():
    data = BeamDataset(
        grasps=None,
        periods={"A": 360},
        sensors=["s"],
        labels=[],
        expected=np.zeros((1, 36, 1)),
        beams=["A"],
    )
    # Only A@10 reads anything: shifts of 10 (A@0 -> A@10) and 350 (A@20 -> A@10) are
    # equally informative, every other shift tells nothing.
    data.expected[0, 18, 0] = 1.0
    classes = ["A@0", "A@10", "A@20", "A@40"]

    def votes(_beam, aoa):
        if aoa == 0:  # first glance: A@0 or A@20
            return np.array([0.5, 0.0, 0.5, 0.0])
        # after the +10 shift: votes for A@10 and A@40; only A@10 is a shifted candidate
        return np.array([0.0, 0.5, 0.0, 0.5])

    run = identify_beam(data, classes, votes, "A", 0, 0.15)
    assert run.information[0][0] == pytest.approx(0.25)
    assert run.information[0][34] == pytest.approx(0.25)
    assert run.shifts == [10]  # a tie: the smallest shift
    assert run.candidates == [["A@0", "A@20"], ["A@10"]]
    assert run.outcome == "identified"


def test_symmetry_is_derived_from_geometry_and_matches_table_1():
    cat = load_catalogue("beams-table1")
    periods = {o.id: rotational_period(o.sections[0]) for o in cat.objects}
    assert periods == {
        "L50": 360,
        "L75": 360,
        "SQ51": 90,
        "PLUS50": 90,
        "PLUS75": 90,
        "T50": 360,
        "T75": 360,
        "I50": 180,
        "I75": 180,
    }
    counts = {o.id: len(collected_aoas(o.aoa_collected)) for o in cat.objects}
    assert sum(counts.values()) == 207
    assert (counts["SQ51"], counts["I50"], counts["L50"]) == (9, 18, 36)
    assert collected_aoas([0, -80]) == [0, -10, -20, -30, -40, -50, -60, -70, -80]
    assert (wrap_angle(-180), wrap_angle(190)) == (180, -170)


def test_dataset_has_324_pairs_and_every_pair_a_test_grasp(exact):
    data, _, train, test = exact
    assert data.grasps["label"].nunique() == 324
    assert data.grasps["unique_label"].nunique() == 207
    assert len(data.grasps) == 3240
    assert sorted(test["label"]) == sorted(data.labels)
    assert len(test) == 324
    # No test grasp has an identical copy in training under another label.
    shared = set(map(tuple, train[["object", "source_aoa", "trial"]].to_numpy())) & set(
        map(tuple, test[["object", "source_aoa", "trial"]].to_numpy())
    )
    assert not shared


def test_votes_are_tree_predictions(exact):
    data, forest, _, test = exact
    X = test[data.sensors].to_numpy()[:5]
    votes = tree_votes(forest, X)
    np.testing.assert_allclose(votes.sum(axis=1), 1.0)
    manual = np.zeros_like(votes)
    index = {c: i for i, c in enumerate(forest.classes_)}
    for tree in forest.estimators_:
        for row, k in enumerate(tree.predict(X).astype(int)):
            manual[row, index[forest.classes_[k]]] += 1
    np.testing.assert_allclose(votes, manual / len(forest.estimators_))


def _has_twin(data, beam, aoa):
    """Whether another (beam, AoA), not a symmetric repeat of this one, reads exactly alike."""
    b = data.beams.index(beam)
    a = (int(wrap_angle(aoa)) + 170) // 10
    same = np.abs(data.expected - data.expected[b, a]).max(axis=2) <= 1e-9  # (beams, 36)
    period = data.periods[beam] // 10
    for k in range(36):
        if (k - a) % period == 0:
            same[b, k] = False  # the same physical grasp, by symmetry
    return bool(same.any())


def test_zero_noise_failures_are_physically_indistinguishable_starts(exact):
    # Without noise the method can only fail where the physics gives it nothing to go on:
    # the start's readings equal those of another member, or of the same member at an AoA
    # its symmetry does not explain (the beam paper's "insufficient contact").
    data, forest, _, test = exact
    classes, glance_votes, _ = held_out_glances(data, forest, test)
    table, runs = threshold_sweep(data, classes, glance_votes, taus=[0.10], progress=False)
    failed = [r for r in runs[0.10] if r.outcome != "identified"]
    print(f"zero noise, tau 10%: {len(failed)} of 324 starts not identified")
    assert all(_has_twin(data, r.true_beam, r.start_aoa) for r in failed)
    assert table.iloc[0]["all_below"] == 0


def test_table2_rows_add_up(exact):
    data, forest, _, test = exact
    classes, glance_votes, _ = held_out_glances(data, forest, test)
    table, _ = threshold_sweep(data, classes, glance_votes, progress=False)
    assert list(table["tau"]) == [0.10, 0.15, 0.20, 0.25, 0.30]
    parts = [c for c in table.columns if c.startswith("glances_")] + [
        "misclassified",
        "all_below",
        "unresolved",
    ]
    assert (table[parts].sum(axis=1) == 324).all()
    assert (table["total"] == 324).all()


def test_unknown_glance_is_named(exact):
    data, forest, _, test = exact
    _, glance_votes, _ = held_out_glances(data, forest, test)
    with pytest.raises(ValueError, match="no test grasp of beam 'X9' at AoA 0"):
        glance_votes("X9", 0)


def _fake_accuracy(monkeypatch, curve):
    import hapnb.beams as beams_module

    monkeypatch.setattr(beams_module, "build_beam_dataset", lambda noise, **_: noise)
    monkeypatch.setattr(beams_module, "train_forest", lambda data, **_: (data, None, None))
    monkeypatch.setattr(
        beams_module,
        "single_glance_accuracy",
        lambda data, *_: {"accuracy_207": curve(data.sensor_noise), "accuracy_324": 0.0},
    )


def test_calibration_returns_an_evaluated_scale_that_meets_the_target(monkeypatch):
    # Accuracy falls linearly from 0.9 (no noise) to 0.4 (full noise): 0.8 is met up to 0.2.
    from hapnb.beams import calibrate_noise_scale

    _fake_accuracy(monkeypatch, lambda sigma: 0.9 - 0.5 * sigma / 10.0)
    scale, steps = calibrate_noise_scale(
        Noise(sensor_noise=10.0), 0.8, iterations=8, progress=False
    )
    assert scale in set(steps["scale"])
    row = steps[steps["scale"] == scale].iloc[0]
    assert row["accuracy_207"] >= 0.8
    assert 0.2 - 1 / 2**8 <= scale <= 0.2


def test_calibration_says_when_no_scale_reaches_the_target(monkeypatch):
    from hapnb.beams import calibrate_noise_scale

    _fake_accuracy(monkeypatch, lambda sigma: 0.7 - 0.01 * sigma)
    scale, steps = calibrate_noise_scale(Noise(sensor_noise=10.0), 0.8, progress=False)
    assert scale == 0.0
    assert list(steps["scale"]) == [0.0]
    assert not steps["meets_target"].any()
