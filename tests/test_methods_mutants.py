"""Tests written to kill mutants that survived ``nox -s mutation`` in the studies' methods.

Xia et al.'s tables (:mod:`hapnb.objects.xia2021`), the beam method
(:mod:`hapnb.beams.method`) and the simulator's noise and sensor models
(:mod:`hapnb.sim.noise`, :mod:`hapnb.sim.sensors`). Every expected value is
worked out by hand in the comments from the papers' formulas, never read back
from the code under test.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from hapnb.objects.xia2021 import (
    PAPER_FIGURE6_MEANS,
    compare_with_printed,
    figure6_summary,
    figure6_table,
    first_pose_choice,
    ig_sequences,
    table1_summary,
    table2,
)


def _hb(p: float) -> float:
    return 0.0 if p in (0.0, 1.0) else -p * math.log2(p) - (1 - p) * math.log2(1 - p)


def _g(n: int, d: int) -> float:
    """Eq. 11 reduced: G = H_b(1/N) - (d/N) H_b(1/d)."""
    return _hb(1 / n) - d / n * _hb(1 / d)


# Three objects, two poses; each pair told apart at one pose only (the doctest of
# expected_random_grasps). N = 3: at either pose the clusters are 2 + 1, so
# MIG = G(3, 2) = H_b(1/3) - 2/3 and AIG = (2 G(3, 2) + G(3, 1)) / 3 at both: a full tie.
THREE = pd.DataFrame([[0, 0], [0, 1], [1, 0]], index=["z", "y", "x"], columns=["a", "b"])


# --- Xia et al. (2021): tables -------------------------------------------------------------


def test_table1_summary_by_hand():
    labels = pd.DataFrame(
        [[0, 0, 0], [0, 0, 1], [0, 0, 1], [1, 2, 1]], index=["p", "q", "r", "s"], columns=[1, 2, 3]
    )
    # Differing poses: p-q 1, p-r 1, p-s 3, q-r 0, q-s 2, r-s 2.
    assert table1_summary(labels) == {
        "n_objects": 4,
        "n_poses": 3,
        "n_clusters": 3,
        "duplicate_descriptions": [["q", "r"]],
        "fewest_differing_poses": 0,
        "closest_pairs": [["q", "r"]],
    }
    distinct = labels.drop(index="r")  # p-q 1, p-s 3, q-s 2
    assert table1_summary(distinct) == {
        "n_objects": 3,
        "n_poses": 3,
        "n_clusters": 3,
        "duplicate_descriptions": [],
        "fewest_differing_poses": 1,
        "closest_pairs": [["p", "q"]],
    }
    # Two pairs share the fewest differences: both are listed, in row order.
    four = pd.DataFrame([[0, 0], [0, 1], [5, 5], [5, 6]], index=list("abcd"), columns=[1, 2])
    summary = table1_summary(four)
    assert summary["fewest_differing_poses"] == 1
    assert summary["closest_pairs"] == [["a", "b"], ["c", "d"]]
    assert summary["n_clusters"] == 4
    two = table1_summary(pd.DataFrame([[0, 1], [0, 2]], index=["u", "v"], columns=[1, 2]))
    assert two["fewest_differing_poses"] == 1
    assert two["closest_pairs"] == [["u", "v"]]
    one = table1_summary(pd.DataFrame([[3, 4]], index=["only"], columns=[1, 2]))
    assert one["fewest_differing_poses"] == 0
    assert one["closest_pairs"] == []
    assert one["n_objects"] == 1
    assert one["n_poses"] == 2


def test_first_pose_choice_when_mig_and_aig_disagree():
    # Pose "x": 3 + 1 + 1 + 1 (MIG G(6,3), AIG (3 G(6,3) + 3 G(6,1)) / 6, larger);
    # pose "y": 2 + 2 + 2 (MIG = AIG = G(6,2), the larger MIG). Algorithm 1 takes "y".
    labels = pd.DataFrame([[0, 0], [0, 0], [0, 1], [1, 1], [2, 2], [3, 2]], columns=["x", "y"])
    choice = first_pose_choice(labels)
    assert choice["pose"] == "y"
    assert choice["max_mig"] == pytest.approx(_g(6, 2), abs=1e-12)
    assert choice["mig_tied"] == ["y"]
    assert choice["aig_of_tied"] == {"y": pytest.approx(_g(6, 2), abs=1e-12)}
    assert choice["tolerance"] == 1e-12


def test_first_pose_choice_with_ties_and_with_nothing_to_tell():
    choice = first_pose_choice(THREE)
    assert choice["pose"] == "a"  # full tie: the lowest index
    assert choice["mig_tied"] == ["a", "b"]
    aig = (2 * _g(3, 2) + _g(3, 1)) / 3
    assert choice["aig_of_tied"] == {"a": pytest.approx(aig), "b": pytest.approx(aig)}
    assert choice["max_mig"] == pytest.approx(_hb(1 / 3) - 2 / 3)
    same = first_pose_choice(pd.DataFrame([[1, 2], [1, 2]], columns=[7, 8]))
    assert same["pose"] is None
    assert same["max_mig"] == 0.0


def test_table2_rows_columns_and_values_by_hand():
    frame = table2(THREE)
    assert list(frame.index) == ["z", "y", "x", "AIG", "MIG"]
    assert frame.index.name == "row"
    assert list(frame.columns) == ["pose_a", "pose_b"]
    g2, g1 = _g(3, 2), _g(3, 1)
    expected = [[g2, g2], [g2, g1], [g1, g2], [(2 * g2 + g1) / 3] * 2, [g2, g2]]
    assert frame.to_numpy() == pytest.approx(np.array(expected), abs=1e-12)


def _computed_and_printed():
    computed = pd.DataFrame(
        [[0.314, 0.1251], [0.5049, 1.0]], index=["o1", "o2"], columns=["pose_1", "pose_2"]
    )
    printed = pd.DataFrame(
        [[0.31, 0.13], [0.50, 0.99]], index=["o1", "o2"], columns=["pose_1", "pose_2"]
    )
    return computed, printed


def test_compare_with_printed_by_hand():
    computed, printed = _computed_and_printed()
    out = compare_with_printed(computed, printed)
    # Rounded to 2 places: 0.31, 0.13, 0.50, 1.00 -> only (o2, pose_2) differs.
    assert out["decimals"] == 2
    assert out["cells"] == 4
    assert out["matching"] == 3
    assert out["mismatches"] == [
        {"row": "o2", "column": "pose_2", "computed": 1.0, "printed": 0.99}
    ]
    # Distance to the nearest rounding boundary (x.xx5): 0.314 -> 0.001, 0.1251 ->
    # 0.0001 (above 0.125), 0.5049 -> 0.0001 (below 0.505), 1.0 -> 0.005. 0.1251 comes
    # first in row order (the two 0.0001 differ only by round-off).
    closest = out["closest_to_rounding_boundary"]
    assert (closest["row"], closest["column"]) == ("o1", "pose_2")
    assert closest["value"] == pytest.approx(0.1251)
    assert closest["distance"] == pytest.approx(0.0001, abs=1e-9)
    # One decimal: 0.3, 0.1, 0.5, 1.0 against 0.31, 0.13, 0.50, 0.99: only 0.50 matches.
    one = compare_with_printed(computed, printed, decimals=1)
    assert one["decimals"] == 1
    assert one["matching"] == 1
    assert [(m["row"], m["column"]) for m in one["mismatches"]] == [
        ("o1", "pose_1"),
        ("o1", "pose_2"),
        ("o2", "pose_2"),
    ]


def test_compare_with_printed_tolerates_float_noise_only():
    computed = pd.DataFrame([[0.26 + 1e-13, 0.07]], index=["o"], columns=["c1", "c2"])
    printed = pd.DataFrame([[0.26, 0.08]], index=["o"], columns=["c1", "c2"])
    out = compare_with_printed(computed, printed)
    assert out["matching"] == 1
    assert out["mismatches"][0]["column"] == "c2"


def test_compare_with_printed_refuses_other_rows_or_columns():
    computed, printed = _computed_and_printed()
    with pytest.raises(
        ValueError, match=r"^computed and printed tables must have the same rows and columns$"
    ):
        compare_with_printed(computed, printed.rename(index={"o2": "o3"}))
    with pytest.raises(ValueError, match="same rows and columns"):
        compare_with_printed(computed, printed.rename(columns={"pose_2": "pose_3"}))


def test_ig_sequences_by_hand():
    # Full tie at the start -> pose "a". z = (0, 0): a -> {z, y}, then b splits them.
    # y = (0, 1): a -> {z, y}, b -> {y}. x = (1, 0): a -> {x} at once.
    out = ig_sequences(THREE)
    assert out.to_dict("list") == {
        "object": ["z", "y", "x"],
        "grasps": [2, 2, 1],
        "poses": ["a-b", "a-b", "a"],
        "outcome": ["correct", "correct", "correct"],
    }
    # Two equal descriptions: both end unidentified after the one informative pose.
    twins = pd.DataFrame([[0, 0], [0, 0], [1, 0]], index=[1, 2, 3], columns=[5, 6])
    out = ig_sequences(twins)
    assert out["outcome"].tolist() == ["unidentified", "unidentified", "correct"]
    assert out["poses"].tolist() == ["5", "5", "5"]


def test_figure6_table_by_hand():
    out = figure6_table(THREE, 400, np.random.default_rng(0))
    assert list(out.columns) == [
        "object",
        "ig_grasps",
        "baseline_mean",
        "baseline_sd",
        "baseline_exact",
        "baseline_exact_sd",
        "optimal_grasps",
    ]
    assert out["object"].tolist() == ["z", "y", "x"]
    assert out["ig_grasps"].tolist() == [2.0, 2.0, 1.0]
    # Random order: z needs both poses (always 2); y needs pose b, x pose a, each
    # first with probability 1/2: 1 or 2 grasps, mean 3/2, sd 1/2.
    assert out["baseline_exact"].tolist() == pytest.approx([2.0, 1.5, 1.5])
    assert out["baseline_exact_sd"].tolist() == pytest.approx([0.0, 0.5, 0.5])
    assert out["baseline_mean"].iloc[0] == 2.0
    assert out["baseline_sd"].iloc[0] == 0.0
    # 400 trials: the standard error of the mean is 0.025; 0.1 is four of them.
    assert out["baseline_mean"].iloc[1:].tolist() == pytest.approx([1.5, 1.5], abs=0.1)
    assert out["baseline_sd"].iloc[1:].tolist() == pytest.approx([0.5, 0.5], abs=0.05)
    # The optimum (cost 5 either way, ties to pose a) grasps like Algorithm 1 here.
    assert out["optimal_grasps"].tolist() == [2.0, 2.0, 1.0]


def test_figure6_table_with_one_trial_has_zero_spread():
    out = figure6_table(THREE, 1, np.random.default_rng(1))
    assert out["baseline_sd"].tolist() == [0.0, 0.0, 0.0]
    assert set(out["baseline_mean"].tolist()) <= {1.0, 2.0}


def test_figure6_summary_by_hand():
    figure6 = pd.DataFrame(
        {
            "object": [1, 2],
            "ig_grasps": [2.0, 1.0],
            "baseline_mean": [3.0, 4.0],
            "baseline_sd": [0.0, 0.0],
            "baseline_exact": [2.5, 3.5],
            "baseline_exact_sd": [1.0, 2.0],
            "optimal_grasps": [1.0, 2.0],
        }
    )
    out = figure6_summary(figure6, n_trials=5)
    # se = sqrt((1 + 4) / 5) / 2 = 0.5; z = (4.81 - 3.0) / 0.5 = 3.62.
    assert out == {
        "n_objects": 2,
        "n_trials": 5,
        "ig_mean": 1.5,
        "ig_total": 3.0,
        "baseline_mean_trials": 3.5,
        "baseline_exact_mean": 3.0,
        "baseline_se_of_trial_mean": pytest.approx(0.5),
        "optimal_mean": 1.5,
        "optimal_total": 3.0,
        "paper_ig_mean": 1.65,
        "paper_baseline_mean": 4.81,
        "paper_ig_total_implied": pytest.approx(3.3),
        "paper_baseline_z": pytest.approx(3.62),
    }
    assert PAPER_FIGURE6_MEANS == {"ig": 1.65, "baseline": 4.81}


# --- the simulator's noise and sensor models ----------------------------------------------


def test_noise_defaults_to_exact_grasps():
    from hapnb.sim.noise import Noise

    noise = Noise()
    assert [noise.orientation_error, noise.position_offset, noise.sensor_noise] == [0.0] * 3
    assert [noise.encoder_noise, noise.jitter_angle, noise.jitter_position] == [0.0] * 3
    assert Noise(sensor_noise=2, jitter_angle=0.5).sensor_noise == 2  # ints are numbers


@pytest.mark.parametrize(
    "field",
    [
        "orientation_error",
        "position_offset",
        "sensor_noise",
        "encoder_noise",
        "jitter_angle",
        "jitter_position",
    ],
)
@pytest.mark.parametrize("bad", [-1.0, -1e-9, float("nan"), float("inf"), True, "1", None])
def test_noise_refuses_negative_infinite_or_non_numeric_levels(field, bad):
    from hapnb.sim.noise import Noise

    with pytest.raises(ValueError, match=f"noise level {field} must be a finite number >= 0; got"):
        Noise(**{field: bad})


def test_noise_accepts_zero_and_positive_levels_on_every_field():
    from hapnb.sim.noise import Noise

    noise = Noise(0.0, 1.5, 2.0, 0.0, 3, 4.0)
    assert noise.position_offset == 1.5
    assert noise.jitter_position == 4.0


def test_takktile_reading_by_hand():
    from hapnb.sim.sensors import TakkTile

    tile = TakkTile(range_kpa=100.0, resolution_kpa=0.5)
    force = np.array([1.0, 0.0, 0.0, 2.0, 0.0, 1.0])
    noise = np.array([0.3, -2.0, 0.2, 0.0, 0.26, 0.0])
    # 1 N on 1e-4 m^2 = 10 kPa; +0.3 -> 10.3 -> 20.6 steps -> 21 steps = 10.5 kPa.
    # 0 N - 2 kPa -> clipped to 0. 0.2 kPa -> 0.4 steps -> 0. 2 N on 1e-4 m^2 -> 20 kPa.
    # 0.26 kPa -> 0.52 steps -> 1 step = 0.5. 1 N, no noise -> 10.
    out = tile.read(force, 1e-4, noise)
    assert out.tolist() == pytest.approx([10.5, 0.0, 0.0, 20.0, 0.5, 10.0])
    # Saturation: 2 N on 1e-5 m^2 = 200 kPa -> the 100 kPa range.
    assert tile.read(np.array([2.0]), 1e-5, np.array([0.0])).tolist() == [100.0]
    assert tile.bounds == (0.0, 100.0)
    fine = TakkTile(range_kpa=50.0, resolution_kpa=0.01)
    assert fine.read(np.array([0.3]), 1e-4, np.array([0.004])).tolist() == pytest.approx([3.0])
    assert fine.bounds == (0.0, 50.0)
    # 10 N on 1e-4 m^2 is exactly 100 kPa (kPa = Pa / 1000), fine enough to see.
    wide = TakkTile(range_kpa=200.0, resolution_kpa=0.01)
    assert wide.read(np.array([10.0]), 1e-4, np.array([0.0])).tolist() == pytest.approx([100.0])


def test_fsr_reading_by_hand():
    from hapnb.sim.sensors import FSR

    fsr = FSR(turn_on_n=0.2, half_scale_n=10.0, full_scale=1023, gain_spread=0.1)
    force = np.array([10.0, 5.0, 0.1, 0.2, 0.0, 1e6, 30.0])
    gains = np.array([1.0, 2.0, 1.0, 1.0, 1.0, 1.0, 1.0])
    noise = np.array([0.25, 0.25, 3.0, 0.0, -5.0, 10.0, -0.4])
    # 10 N x 1: 1023 * 10 / 20 = 511.5, +0.25 -> 512. 5 N x gain 2 = 10 N: the same.
    # 0.1 N is below the 0.2 N turn-on: 0 + 3 -> 3. 0.2 N reaches it: 1023 * 0.2 / 10.2 = 20.06
    # -> 20. 0 N - 5 -> clipped to 0. 1e6 N: 1022.99 + 10 -> clipped to 1023.
    # 30 N: 1023 * 30 / 40 = 767.25 - 0.4 -> 766.85 -> 767.
    out = fsr.read(force, gains, noise)
    assert out.tolist() == [512, 512, 3, 20, 0, 1023, 767]
    assert out.dtype == np.int64
    assert fsr.bounds == (0.0, 1023.0)
    assert isinstance(fsr.bounds[1], float)


def test_fsr_part_gains_are_seeded_and_clipped():
    from hapnb.sim.sensors import FSR

    fsr = FSR(turn_on_n=0.2, half_scale_n=10.0, full_scale=1023, gain_spread=0.05)
    g = fsr.gains(20_000, seed=3)
    assert g.shape == (20_000,)
    assert np.array_equal(g, fsr.gains(20_000, seed=3))
    assert not np.array_equal(g, fsr.gains(20_000, seed=4))
    # Mean 1 and spread 0.05 (4 standard errors: 0.0015 and 0.001).
    assert g.mean() == pytest.approx(1.0, abs=0.0015)
    assert g.std() == pytest.approx(0.05, abs=0.001)
    assert FSR(0.2, 10.0, 1023, 0.0).gains(5, seed=0).tolist() == [1.0] * 5
    wide = FSR(0.2, 10.0, 1023, 10.0).gains(2000, seed=0)
    assert wide.min() == 0.5
    assert wide.max() == 1.5
    assert ((wide == 0.5) | (wide == 1.5)).mean() > 0.9


# --- the beam method ----------------------------------------------------------------------


def _beam_problem(periods=None, expected=None):
    from synthetic_beams import beam_problem

    periods = periods or {"A": 360, "B": 180}
    if expected is None:
        # Reading of beam b at AoA index a: distinct everywhere (b * 100 + a).
        expected = np.array([[[b * 100.0 + a] for a in range(36)] for b in range(len(periods))])
    return beam_problem(periods, expected)


def test_beam_problem_from_dataset_by_hand():
    p = _beam_problem()
    assert p.beams == ["A", "B"]
    assert p.labels[0] == "A@-170"
    assert p.labels[35] == "A@180"
    assert p.labels[36] == "B@-170"
    assert len(p.labels) == 72
    # shifted[h, s] = beam * 36 + (aoa + s) mod 36.
    assert p.shifted.shape == (72, 36)
    assert p.shifted[0].tolist() == list(range(36))
    assert p.shifted[35, 1] == 0
    assert p.shifted[36 + 35, 2] == 36 + 1
    assert p.shifted[40, 0] == 40
    # A (360 degrees): every class its own group; B (180 = 18 steps): a and a + 18 share one.
    assert p.groups[:36].tolist() == list(range(36))
    assert p.groups[36 + 20] == 36 + 2
    assert p.groups[36 + 17] == 36 + 17
    assert p.groups[36 + 18] == 36
    assert np.unique(p.groups[36:]).size == 18
    # expected[h, s] = reading of the class shifted[h, s]: b * 100 + (a + s) mod 36.
    assert p.expected.shape == (72, 36, 1)
    assert p.expected[3, 5, 0] == 8.0
    assert p.expected[36 + 34, 3, 0] == 101.0
    assert p.expected[0, 35, 0] == 35.0


def test_beam_problem_names_and_indices():
    p = _beam_problem()
    assert p.hypothesis("B", -160) == 37
    assert p.hypothesis("A", 180) == 35
    assert p.hypothesis("A", -180) == 35  # -180 is 180
    assert p.hypothesis("A", 0) == 17
    assert p.aoa_of(37) == -160
    assert p.aoa_of(35) == 180
    assert p.aoa_of(0) == -170
    assert p.beam_of(37) == "B"
    assert p.beam_of(35) == "A"
    assert p.group_labels(np.isin(np.arange(72), [1, 36, 71])) == ["A@-160", "B@-170", "B@180"]
    with pytest.raises(ValueError, match="unknown beam 'C'; the beams are \\['A', 'B'\\]"):
        p.hypothesis("C", 0)


def _votes(rows):
    votes = np.zeros((72, 72))
    for obs, shares in rows.items():
        for cls, share in shares.items():
            votes[obs, cls] = share
    return votes


def test_votes_identifier_first_glance_by_hand():
    from hapnb.beams.method import VotesIdentifier

    p = _beam_problem()
    # Glance 0 votes class 5 (A@-120) 0.6, class 40 (B@-130) 0.3, class 10 exactly tau.
    votes = _votes({0: {5: 0.6, 40: 0.3, 10: 0.15}})
    ident = VotesIdentifier(votes, p.groups, tau=0.15)
    assert ident.tau == 0.15
    assert ident.allows_repeats is True
    assert ident.n_hypotheses == 72
    # Before any glance: no candidates, uniform belief over all 72, every class possible.
    assert not ident.candidates_.any()
    assert ident.belief() == pytest.approx(np.full(72, 1 / 72))
    assert ident.candidates().all()
    assert not ident.finished()
    assert ident.answer() is None
    # seen after a shift of 3: start hypotheses 5 - 3 = 2 and 36 + (4 - 3) = 37.
    assert np.flatnonzero(ident.seen(3, 0)).tolist() == [2, 37]
    # After a shift of 7 they wrap: (5 - 7) mod 36 = 34, 36 + (4 - 7) mod 36 = 69.
    assert np.flatnonzero(ident.seen(7, 0)).tolist() == [34, 69]
    ident.update(3, 0)
    assert ident.n_updates == 1
    assert np.flatnonzero(ident.candidates_).tolist() == [2, 37]
    assert np.flatnonzero(ident.candidates()).tolist() == [2, 37]
    assert ident.belief()[[2, 37]].tolist() == [0.5, 0.5]
    assert ident.belief().sum() == pytest.approx(1.0)
    assert not ident.below
    assert not ident.finished()  # two beams
    assert ident.answer() is None
    ident.reset()
    assert ident.n_updates == 0
    assert not ident.candidates_.any()
    assert not ident.below


def test_votes_identifier_carries_candidates_over_rotations():
    from hapnb.beams.method import VotesIdentifier

    p = _beam_problem()
    votes = _votes(
        {
            0: {5: 0.5, 41: 0.5},  # A@-120 or B@-120
            1: {7: 0.9},  # consistent with A: 7 - 2 = 5
            2: {50: 0.9},  # B only: 50 - 2 = 48, not a candidate; same beam as 41
            3: {20: 0.9},  # A only, candidate 18 - neither consistent nor B's
            4: {1: 0.05},  # nothing above tau
        }
    )
    ident = VotesIdentifier(votes, p.groups, tau=0.15)
    ident.update(0, 0)
    assert np.flatnonzero(ident.candidates_).tolist() == [5, 41]
    ident.update(2, 1)  # consistent: keep the intersection
    assert np.flatnonzero(ident.candidates_).tolist() == [5]
    assert ident.finished()
    assert ident.answer() == 5
    assert ident.n_updates == 2

    ident.reset()
    ident.update(0, 0)
    ident.update(2, 2)  # not consistent: the new glance's classes of the candidate beams
    assert np.flatnonzero(ident.candidates_).tolist() == [48]
    ident.update(2, 4)  # a glance below tau after the first leaves them unchanged
    assert np.flatnonzero(ident.candidates_).tolist() == [48]
    assert not ident.below
    assert ident.n_updates == 3

    ident.reset()
    ident.update(0, 1)  # candidate A@-110 (7) alone
    ident.update(2, 2)  # 48 is beam B, no candidate of B: the new glance alone
    assert np.flatnonzero(ident.candidates_).tolist() == [48]


def test_votes_identifier_symmetric_repeats_and_a_first_glance_below_tau():
    from hapnb.beams.method import VotesIdentifier

    p = _beam_problem()
    # B has period 180: B@-170 (36) and B@10 (54) are one answer group.
    votes = _votes({0: {36: 0.4, 54: 0.4}, 1: {3: 0.1, 4: 0.1}})
    ident = VotesIdentifier(votes, p.groups, tau=0.15)
    ident.update(0, 0)
    assert ident.finished()
    assert ident.answer() == 36  # the first row of the group
    ident.reset()
    ident.update(0, 1)
    assert ident.below
    assert ident.finished()
    assert ident.answer() is None
    assert ident.candidates().all()
    assert ident.belief() == pytest.approx(np.full(72, 1 / 72))
    # A higher threshold turns the first glance into "all below" as well.
    strict = VotesIdentifier(votes, p.groups, tau=0.4)
    strict.update(0, 0)
    assert strict.below


def test_paper_strategy_is_votes_and_variance_from_the_start():
    from hapnb.beams.method import VotesIdentifier, paper_strategy
    from hapnb.strategies.policies import StartAt, VariancePolicy

    p = _beam_problem()
    votes = _votes({})
    identifier, policy = paper_strategy(p, votes, 0.25)
    assert isinstance(identifier, VotesIdentifier)
    assert identifier.tau == 0.25
    assert identifier.groups is p.groups
    assert identifier.votes is votes
    assert isinstance(policy, StartAt)
    assert policy.first == 0
    assert isinstance(policy.policy, VariancePolicy)
    assert policy.policy.cyclic is True
    assert policy.policy.expected is p.expected


def test_table2_outcome_by_hand():
    from hapnb.beams.method import table2_outcome
    from hapnb.strategies.loop import Run

    groups = np.array([0, 0, 1])
    assert table2_outcome(Run(0, 1, (0,), (0,), True), groups) == "identified"  # same group
    assert table2_outcome(Run(0, 2, (0,), (0,), True), groups) == "misidentified"
    assert table2_outcome(Run(0, None, (0,), (0,), True), groups) == "all_below"
    assert table2_outcome(Run(0, None, (0, 1), (0, 1), False), groups) == "unresolved"
    assert table2_outcome(Run(0, 0, (0,), (0,), False), groups) == "unresolved"


def _sweep_votes():
    # Every glance votes its own class, except: class 0 votes B@-170 (misidentified),
    # class 1 votes ten classes 0.1 each (all below 0.15), class 2 votes A@-150 and
    # B@-150 equally (two beams: a second glance is needed).
    votes = np.eye(72)
    votes[0] = 0.0
    votes[0, 36] = 1.0
    votes[1] = 0.0
    votes[1, 10:20] = 0.1
    votes[2] = 0.0
    votes[2, [2, 38]] = 0.5
    return votes


def test_threshold_sweep_by_hand():
    from hapnb.beams.method import threshold_sweep

    p = _beam_problem({"A": 360, "B": 360})
    table, runs = threshold_sweep(p, _sweep_votes(), taus=(0.15, 0.6), progress=False)
    assert list(table.columns) == [
        "tau", "glances_1", "glances_2", "glances_3", "glances_4", "glances_5",
        "glances_more_than_5", "misidentified", "all_below", "unresolved", "starts",
        "mean_glances",
    ]  # fmt: skip
    low = table.iloc[0].to_dict()
    # tau 0.15: 69 starts at once, start 2 after a second glance, 0 wrong, 1 below.
    assert low == {
        "tau": 0.15, "glances_1": 69, "glances_2": 1, "glances_3": 0, "glances_4": 0,
        "glances_5": 0, "glances_more_than_5": 0, "misidentified": 1, "all_below": 1,
        "unresolved": 0, "starts": 72, "mean_glances": pytest.approx(71 / 70),
    }  # fmt: skip
    # tau 0.6: start 2's votes (0.5) fall below as well.
    high = table.iloc[1].to_dict()
    assert (high["glances_1"], high["glances_2"], high["all_below"]) == (69, 0, 2)
    assert high["misidentified"] == 1
    assert high["mean_glances"] == pytest.approx(1.0)
    assert sorted(runs) == [0.15, 0.6]
    assert [r.truth for r in runs[0.15]] == list(range(72))
    assert runs[0.15][2].grasps == 2
    assert runs[0.15][2].answer == 2
    assert runs[0.15][0].answer == 36


def test_threshold_sweep_budget_and_an_empty_row():
    from hapnb.beams.method import threshold_sweep

    p = _beam_problem({"A": 360, "B": 360})
    table, _ = threshold_sweep(p, _sweep_votes(), taus=(0.15,), max_glances=1, progress=False)
    row = table.iloc[0]
    assert (row["glances_1"], row["glances_2"], row["unresolved"]) == (69, 0, 1)
    assert row["mean_glances"] == pytest.approx(1.0)
    table, _ = threshold_sweep(p, _sweep_votes(), taus=(1.0,), progress=False)
    row = table.iloc[0]
    assert row["all_below"] == 72
    assert row[[f"glances_{k}" for k in range(1, 6)]].tolist() == [0] * 5
    assert row["glances_more_than_5"] == 0
    assert math.isnan(row["mean_glances"])


def test_threshold_sweep_counts_long_runs_as_more_than_five():
    from hapnb.beams.method import threshold_sweep

    votes = np.eye(72)
    # Starting at A@-170 (class 0), glances of classes 0..5 vote A and B at the same
    # AoA (ambiguous); from class 6 on, the glance is clear.
    for c in range(6):
        votes[c] = 0.0
        votes[c, [c, 36 + c]] = 0.5
    expected = np.zeros((2, 36, 1))  # readings that only the shifts 1 step on tell apart
    expected[1, :, 0] = 1.0
    p = _beam_problem({"A": 360, "B": 360}, expected)
    table, runs = threshold_sweep(p, votes, taus=(0.15,), progress=False)
    row = table.iloc[0]
    # Every shift has the same information (B reads 1, A 0): ties go to the smallest
    # turn forward, one step each glance: the start at class 0 sees classes 0, 1, ...,
    # 6 and is identified at the 7th glance; start c (1..5) at the (7 - c)th.
    assert [runs[0.15][c].grasps for c in range(6)] == [7, 6, 5, 4, 3, 2]
    assert row["glances_more_than_5"] == 2
    assert [row[f"glances_{k}"] for k in range(1, 6)] == [66, 1, 1, 1, 1]


def test_glance_trace_summary_by_hand():
    from hapnb.beams.method import GlanceTrace

    t = GlanceTrace("B", -160)
    assert t.glances == 0
    assert t.outcome == "unresolved"
    assert t.summary()["first_votes"] == {}
    t.aoas += [-160, -140]
    t.votes_above.append({"B@-160": 0.6})
    t.shifts.append(20)
    t.answer = ["B@-140"]
    t.outcome = "identified"
    assert t.glances == 2
    assert t.summary() == {
        "beam": "B",
        "start": -160,
        "glances": 2,
        "outcome": "identified",
        "aoas": [-160, -140],
        "shifts": [20],
        "answer": ["B@-140"],
        "first_votes": {"B@-160": 0.6},
    }
    assert GlanceTrace(7, 0).summary()["beam"] == "7"


def _long_run(n_ambiguous):
    """A and B (360 degrees); glances of classes 0 .. n_ambiguous - 1 vote A 0.6, B 0.3."""
    votes = np.eye(72)
    for c in range(n_ambiguous):
        votes[c] = 0.0
        votes[c, c] = 0.6
        votes[c, 36 + c] = 0.3
    votes[0, 20] = 0.15  # exactly tau: not above it
    # B reads 1 more than A at every AoA, and A's readings rise with the AoA index:
    # for candidates (A@a, B@a), every shift carries the same information (variance 1/4).
    expected = np.zeros((2, 36, 2))
    expected[1, :, 0] = 1.0
    expected[:, :, 1] = np.arange(36)[None, :]
    return _beam_problem({"A": 360, "B": 360}, expected), votes


def test_identify_beam_stops_at_ten_glances_by_default():
    from hapnb.beams.method import identify_beam, table2_outcome

    p, votes = _long_run(11)  # start A@-170 needs 12 glances (classes 0 .. 11)
    r = identify_beam(p, votes, "A", -170, 0.15)
    assert r.grasps == 10
    assert r.actions == tuple(range(10))
    assert not r.finished
    assert table2_outcome(r, p.groups) == "unresolved"
    r = identify_beam(p, votes, "A", -170, 0.15, max_glances=12)
    assert r.grasps == 12
    assert r.answer == 0
    assert table2_outcome(r, p.groups) == "identified"


def test_trace_of_a_long_run_by_hand():
    from hapnb.beams.method import identify_beam, trace

    p, votes = _long_run(3)
    r = identify_beam(p, votes, "A", -170, 0.15)
    assert r.actions == (0, 1, 2, 3)
    t = trace(p, votes, r, 0.15)
    assert (t.beam, t.start_aoa) == ("A", -170)
    assert t.aoas == [-170, -160, -150, -140]
    # Largest vote first; 0.15 is not above tau.
    assert list(t.votes_above[0]) == ["A@-170", "B@-170"]
    assert t.votes_above[0] == {"A@-170": 0.6, "B@-170": 0.3}
    assert t.votes_above[3] == {"A@-140": 1.0}
    assert t.candidates == [
        ["A@-170", "B@-170"],
        ["A@-160", "B@-160"],
        ["A@-150", "B@-150"],
        ["A@-140"],
    ]
    assert t.shifts == [10, 10, 10]
    assert len(t.information) == 3
    for info in t.information:
        assert info.shape == (35,)
        assert info == pytest.approx(np.full(35, 0.25))
    assert t.outcome == "identified"
    assert t.answer == ["A@-140"]


def test_trace_information_is_over_forward_shifts():
    from hapnb.beams.method import identify_beam, trace

    # Candidates (A@a, B@a) after the first glance; A reads 0 everywhere, B reads the
    # square of its AoA index, so I differs from shift to shift.
    expected = np.zeros((2, 36, 1))
    expected[1, :, 0] = np.arange(36) ** 2
    votes = np.eye(72)
    votes[5] = 0.0
    votes[5, [5, 41]] = 0.5
    p = _beam_problem({"A": 360, "B": 360}, expected)
    r = identify_beam(p, votes, "A", -120, 0.15)  # class 5
    t = trace(p, votes, r, 0.15)
    # Reading of B at class 5 + k, A reads 0: variance ((5 + k) mod 36)^2 / 2)^2.
    k = np.arange(1, 36)
    assert t.information[0] == pytest.approx((((5 + k) % 36) ** 2 / 2.0) ** 2)
    assert t.shifts == [300]  # the largest: class 35, 30 steps forward
    assert r.actions == (0, 30)


def test_trace_keeps_the_symmetric_answer_and_handles_a_run_without_glances():
    from hapnb.beams.method import identify_beam, trace
    from hapnb.strategies.loop import Run

    p = _beam_problem()  # B has period 180
    votes = np.eye(72)
    votes[36 + 20] = 0.0
    votes[36 + 20, [36 + 2, 36 + 20]] = 0.5  # B@-150 or B@30: one answer group
    r = identify_beam(p, votes, "B", 30, 0.15)
    assert r.answer == 38
    t = trace(p, votes, r, 0.15)
    assert t.outcome == "identified"  # 38 and 56 are one group, though not the truth
    assert t.answer == ["B@-150", "B@30"]
    empty = trace(p, votes, Run(3, None, (), (), False), 0.15)
    assert empty.glances == 0
    assert empty.answer == []
    assert empty.outcome == "unresolved"
    with pytest.raises(ValueError, match="zip"):
        trace(p, votes, Run(3, None, (0, 1), (3,), False), 0.15)


def test_rounding_boundary_distance_of_an_odd_hundredth():
    # 0.1349 lies 0.0001 below the boundary 0.135, whatever the parity of its hundredths
    # digit; 0.142 lies 0.003 above 0.1415... i.e. 0.003 from 0.145 and 0.005 from 0.135.
    idx, cols = ["o1", "o2"], ["p"]
    computed = pd.DataFrame([[0.1349], [0.142]], index=idx, columns=cols)
    printed = pd.DataFrame([[0.13], [0.14]], index=idx, columns=cols)
    closest = compare_with_printed(computed, printed)["closest_to_rounding_boundary"]
    assert closest["row"] == "o1"
    assert closest["distance"] == pytest.approx(0.0001, abs=1e-9)


def test_figure6_baseline_sd_is_the_sample_sd_over_trials():
    # Object "b" of THREE (the sample sd with ddof=1 over the seeded trials, recomputed by
    # hand from the trial grasps that efficiency_evaluation draws with the same stream).
    from hapnb.strategies.evaluation import efficiency_evaluation, exact_measure
    from hapnb.strategies.policies import IGPolicy, RandomPolicy

    values = THREE.to_numpy()
    rng = np.random.default_rng(5)
    table = figure6_table(THREE, n_trials=6, rng=rng)
    again = np.random.default_rng(5)
    efficiency_evaluation(values, exact_measure(values), IGPolicy(values), 1, again)
    base = efficiency_evaluation(values, exact_measure(values), RandomPolicy(), 6, again)
    grasps = base[base["object"] == 1]["grasps"].to_numpy()
    assert table.loc[1, "baseline_sd"] == pytest.approx(np.std(grasps, ddof=1))
    assert grasps.std(ddof=1) != pytest.approx(grasps.std(ddof=2)) or grasps.std() == 0


# --- Survivors of the full run of the default subset ------------------------------------------


def test_compare_with_printed_tolerance_is_a_twentieth_of_the_last_place():
    # decimals = 2: a printed value within 0.05 * 0.01 = 5e-4 of the rounded one matches,
    # one beyond does not (4.9e-4 and 5.1e-4 off 0.26).
    computed = pd.DataFrame([[0.26, 0.26]], index=["o"], columns=["c1", "c2"])
    printed = pd.DataFrame([[0.26 + 4.9e-4, 0.26 + 5.1e-4]], index=["o"], columns=["c1", "c2"])
    out = compare_with_printed(computed, printed)
    assert out["matching"] == 1
    assert [m["column"] for m in out["mismatches"]] == ["c2"]


def test_threshold_sweep_gives_up_after_ten_glances_by_default():
    from bad_inputs import _problem  # 2 beams x 36 AoAs: hypothesis h = beam * 36 + start AoA

    from hapnb.beams.method import threshold_sweep

    # Every class gets the same vote 1/72 > tau: no glance narrows anything, so every start
    # is unresolved when the paper's budget of 10 glances runs out.
    problem = _problem()
    votes = np.full((72, 72), 1 / 72)
    table, runs = threshold_sweep(problem, votes, taus=(0.005,), progress=False)
    assert table.loc[0, "unresolved"] == 72
    assert {r.grasps for r in runs[0.005]} == {10}


def test_votes_identifier_keeps_the_same_beam_when_nothing_is_consistent():
    from hapnb.beams.method import VotesIdentifier

    votes = np.zeros((3, 72))
    votes[0, 0] = 1.0  # glance 0: class A@0 only
    votes[1, 7] = votes[1, 36 + 3] = 0.5  # then A@7 and B@3: after a shift of 1, starts 6 and 38
    votes[2, 36 + 5] = 1.0  # or B@5 only: start 36 + 4 = 40, another beam
    ident = VotesIdentifier(votes, np.arange(72), 0.3)
    ident.update(0, 0)
    assert np.flatnonzero(ident.candidates_).tolist() == [0]
    ident.update(1, 1)
    # Neither 6 nor 38 is consistent with start 0; 6 is on start 0's beam, 38 is not.
    assert np.flatnonzero(ident.candidates_).tolist() == [6]
    ident.update(1, 2)
    # No candidate's beam is seen: everything seen (start 40) is kept.
    assert np.flatnonzero(ident.candidates_).tolist() == [40]


def test_fsr_gains_are_clipped_to_half_and_one_and_a_half():
    from hapnb.sim.sensors import FSR

    # A spread of 10: nearly every draw lies beyond [0.5, 1.5] and is clipped to its ends.
    g = FSR(turn_on_n=0.2, half_scale_n=1.0, full_scale=1023, gain_spread=10.0).gains(400, seed=3)
    assert g.min() == 0.5
    assert g.max() == 1.5
    z = np.random.default_rng(3).standard_normal(400)
    np.testing.assert_array_equal(g, np.clip(1 + 10.0 * z, 0.5, 1.5))
