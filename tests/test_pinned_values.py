"""Values computed by hand, boundaries of every threshold and budget, predict-time transforms,
symmetric noise: what a test of an ordering alone lets through.

Every expected value below is worked out in the comment beside it, not by the code under
test.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

# --- Information gain (Xia et al. eq. 11): G = H_b(1/N) - (d/N) H_b(1/d) --------------------

# H_b(1/4) = 0.25 * 2 + 0.75 * log2(4/3) = 0.5 + 0.311278... = 0.811278...
HB_QUARTER = 0.5 + 0.75 * np.log2(4 / 3)


def test_gain_of_two_pairs_is_hb_quarter_minus_a_half():
    from hapnb.strategies.gains import information_gain

    # N = 4, every cluster of size d = 2: G = H_b(1/4) - (2/4) * H_b(1/2) = 0.811278 - 0.5.
    g = information_gain([[0], [0], [1], [1]])
    np.testing.assert_allclose(g, HB_QUARTER - 0.5, rtol=0, atol=1e-12)
    assert g[0, 0] == pytest.approx(0.311278124459, abs=1e-11)


def test_mig_and_aig_of_clusters_two_one_one():
    from hapnb.strategies.gains import pose_gain_summary

    # Pose 0: sizes (2, 1, 1) of N = 4. G(d=2) = H_b(1/4) - 1/2; G(d=1) = H_b(1/4) - 0.
    # MIG = G(2); AIG = (2 G(2) + 1 G(1) + 1 G(1)) / 4 = H_b(1/4) - 1/4.
    # Pose 1: one cluster of 4: G(4) = H_b(1/4) - H_b(1/4) = 0.
    mig, aig = pose_gain_summary([[0, 5], [0, 5], [1, 5], [2, 5]])
    np.testing.assert_allclose(mig, [HB_QUARTER - 0.5, 0.0], atol=1e-12)
    np.testing.assert_allclose(aig, [HB_QUARTER - 0.25, 0.0], atol=1e-12)


def test_expected_gain_of_exact_measurements_is_the_outcome_entropy():
    from hapnb.strategies.gains import expected_information_gain_exact

    # Belief (1/2, 1/4, 1/4). Pose 0 splits {0} | {1, 2}: H(1/2, 1/2) = 1 bit.
    # Pose 1 splits {0, 1} | {2}: H(3/4, 1/4) = 0.811278 bits. Pose 2 splits all: 1.5 bits.
    belief = np.array([0.5, 0.25, 0.25])
    labels = np.array([[0, 0, 0], [1, 0, 1], [1, 1, 2]])
    np.testing.assert_allclose(
        expected_information_gain_exact(belief, labels), [1.0, HB_QUARTER, 1.5], atol=1e-12
    )


def test_information_gain_of_a_likelihood_by_hand():
    from hapnb.strategies.gains import InformationGain

    # One action, two hypotheses, P(o | h) = (0.9, 0.1) and (0.1, 0.9), belief (1/2, 1/2):
    # P(o) = (1/2, 1/2), H(O) = 1; H(O | h) = H_b(0.1) for both; I = 1 - H_b(0.1).
    hb = -(0.1 * np.log2(0.1) + 0.9 * np.log2(0.9))  # 0.468996
    lik = np.array([[[0.9, 0.1], [0.1, 0.9]]])
    assert InformationGain(lik)(np.array([0.5, 0.5]))[0] == pytest.approx(1 - hb, abs=1e-12)


# --- Likelihoods ----------------------------------------------------------------------------


def test_learnt_likelihood_by_hand():
    from hapnb.strategies.likelihood import learn_likelihood

    # One object, one pose, repeats (0, 0, 1), K = 2, alpha = 0.5:
    # P(0) = (2 + 0.5) / (3 + 0.5 * 2) = 0.625, P(1) = (1 + 0.5) / 4 = 0.375.
    lik = learn_likelihood(np.array([[[0, 0, 1]]]), 2, alpha=0.5)
    np.testing.assert_allclose(lik, [[[0.625, 0.375]]], atol=1e-15)


def test_leave_one_out_log_likelihood_by_hand():
    from hapnb.strategies.likelihood import leave_one_out_log_likelihood

    # Repeats (0, 0, 1), K = 2, alpha = 0.5. Leaving a 0 out: the other two hold one 0,
    # P(0) = (1 + 0.5) / (2 + 1) = 0.5 (twice). Leaving the 1 out: P(1) = (0 + 0.5) / 3.
    expected = (2 * np.log(0.5) + np.log(0.5 / 3)) / 3
    got = leave_one_out_log_likelihood(np.array([[[0, 0, 1]]]), 2, 0.5)
    assert got == pytest.approx(expected, abs=1e-12)


def test_kernel_spread_by_hand():
    from hapnb.strategies.likelihood import kernel_spread

    # Centres 0, 1, 3 on a line: nearest distances 1, 1, 2, median 1, so h = bandwidth = 1.
    # Row 0: exp(-0/2), exp(-1/2), exp(-9/2), normalised.
    w = np.exp(-np.array([0.0, 1.0, 9.0]) / 2)
    spread = kernel_spread(np.array([[0.0], [1.0], [3.0]]), 1.0)
    np.testing.assert_allclose(spread[0], w / w.sum(), atol=1e-15)


# --- Boundaries: a posterior exactly at confidence, a vote exactly at tau, the last grasp ---


def _two_hypotheses(p: float) -> np.ndarray:
    return np.array([[[p, 1 - p], [1 - p, p]]])


def test_bayes_stops_at_the_confidence_and_not_below_it():
    from hapnb.strategies.identifiers import BayesIdentifier

    # Prior (1/2, 1/2), P(o=0 | h) = (0.75, 0.25): the posterior after o = 0 is (0.75, 0.25)
    # (0.375 / 0.5). With confidence 0.75 it stops (>=); a hair above, it does not.
    for level, done in ((0.75 - 1e-9, True), (0.75 + 1e-9, False)):
        ident = BayesIdentifier(_two_hypotheses(0.75), confidence=level)
        ident.update(0, 0)
        assert ident.belief() == pytest.approx([0.75, 0.25], abs=1e-12)
        assert ident.finished() is done
        assert ident.answer() == (0 if done else None)


def test_a_vote_exactly_at_tau_is_not_above_it():
    from hapnb.beams.method import VotesIdentifier

    votes = np.zeros((1, 36))
    votes[0, 3] = 0.25
    votes[0, 5] = 0.25 + 1e-9
    ident = VotesIdentifier(votes, np.arange(36), tau=0.25)
    ident.update(0, 0)
    assert np.flatnonzero(ident.candidates_).tolist() == [5]  # 0.25 is not above 0.25
    assert ident.finished()
    assert ident.answer() == 5
    below = VotesIdentifier(votes, np.arange(36), tau=0.25 + 1e-9)
    below.update(0, 0)
    assert below.below
    assert below.answer() is None


def test_the_last_grasp_of_the_budget_is_taken():
    from hapnb.strategies.identifiers import EliminationIdentifier
    from hapnb.strategies.loop import run
    from hapnb.strategies.policies import IGPolicy

    # A staircase: object 0 differs from 1 only at pose 2, after poses 0 and 1 tell 2 and 3.
    # Algorithm 1 on object 0 grasps 3 poses; budget 3 identifies it, budget 2 does not.
    labels = np.array([[0, 0, 0], [0, 0, 1], [0, 1, 1], [1, 1, 1]])

    def measure(truth: int, pose: int) -> int:
        return int(labels[truth, pose])

    grasps = {}
    for budget in (1, 2, 3, 4):
        r = run(
            EliminationIdentifier(labels),
            IGPolicy(labels),
            measure,
            0,
            np.random.default_rng(0),
            n_actions=3,
            budget=budget,
        )
        grasps[budget] = (r.grasps, r.answer, r.finished)
    need = grasps[4][0]
    assert grasps[4][1] == 0
    assert grasps[need] == (need, 0, True)
    assert grasps[need - 1] == (need - 1, None, False)


def test_the_last_allowed_attempt_counts():
    from hapnb.strategies.evaluation import evaluate
    from hapnb.strategies.identifiers import EliminationIdentifier
    from hapnb.strategies.policies import IGPolicy

    # Two objects told apart at pose 0. The measurement lies on the first two attempts
    # (reports the other object's cluster) and is right from the third on.
    labels = np.array([[0], [1]])

    class Liar:
        def __init__(self) -> None:
            self.attempt = 0

        def reset(self) -> None:
            self.attempt += 1

        def __call__(self, truth: int, pose: int) -> int:
            return int(labels[truth if self.attempt >= 3 else 1 - truth, pose])

    for max_attempts, solved in ((3, True), (2, False)):
        [trial] = evaluate(
            EliminationIdentifier(labels),
            IGPolicy(labels),
            Liar(),
            [0],
            np.random.default_rng(0),
            n_actions=1,
            budget=1,
            max_attempts=max_attempts,
        )
        assert trial.attempts == max_attempts
        assert trial.gave_up is not solved
        assert trial.grasps == max_attempts  # one grasp per attempt
        assert trial.first.outcome() == "misidentified"


def test_summarise_by_hand():
    from hapnb.strategies.evaluation import Trial, summarise
    from hapnb.strategies.loop import Run

    # Four trials: first attempts correct, correct, wrong, none; grasps 1, 2, 3, 6.
    runs = [Run(0, 0, (0,)), Run(1, 1, (0, 1)), Run(0, 1, (0,)), Run(1, None, (0, 1), (), False)]
    trials = [
        Trial(0, runs[0], 1, 1, False),
        Trial(1, runs[1], 2, 1, False),
        Trial(0, runs[2], 3, 2, False),
        Trial(1, runs[3], 6, 3, True),
    ]
    row = summarise(trials)
    assert (row["n"], row["accuracy"], row["misidentified"], row["unidentified"]) == (
        4,
        0.5,
        0.25,
        0.25,
    )
    assert row["mean_grasps"] == 3.0  # (1 + 2 + 3 + 6) / 4
    assert row["first_grasps"] == 1.5  # (1 + 2 + 1 + 2) / 4
    assert row["gave_up"] == 1
    # Normal 95 % interval: sd of (1, 2, 3, 6) with ddof 1 is sqrt(14/3); se = that / 2.
    half = 1.96 * np.sqrt(14 / 3) / 2  # hapnb.stats.mean_interval's z
    assert row["ci_low"] == pytest.approx(3.0 - half, rel=1e-6)
    assert row["ci_high"] == pytest.approx(3.0 + half, rel=1e-6)


# --- Exact references by hand -----------------------------------------------------------------


def test_optimal_and_random_grasps_of_a_staircase_by_hand():
    from hapnb.strategies.references import expected_random_grasps, optimal_policy

    # Three objects (0,0), (0,1), (1,1). Optimal: pose 0 tells object 2 (1 grasp), then
    # pose 1 tells 0 from 1 (2 grasps each): 5 in total (pose 1 first also costs 5; the
    # tie goes to pose 0). Random: pose 1 alone tells object 0 (1 grasp if it comes first,
    # probability 1/2, else 2): 1.5; object 1 needs both poses: 2; pose 0 alone tells
    # object 2: 1.5.
    labels = [[0, 0], [0, 1], [1, 1]]
    best = optimal_policy(labels)
    assert best.total_grasps == 5
    assert best.grasps.tolist() == [2, 2, 1]
    assert expected_random_grasps(labels) == [1.5, 2.0, 1.5]


def test_exact_policy_gives_its_own_budget_to_the_search(monkeypatch):
    from hapnb.strategies import planning
    from hapnb.strategies.optimum_gap import exact_grasps

    seen = []
    original = planning.optimal_policy

    def spy(labels, *, max_states=200_000):  # optimal_policy's default
        seen.append(max_states)
        return original(labels, max_states=max_states)

    monkeypatch.setattr(planning, "optimal_policy", spy)
    labels = np.array([[0, 0], [0, 1], [1, 1]])
    grasps = exact_grasps(labels, planning.ExactPolicy(labels, max_states=300_000))
    assert seen == [300_000]  # the policy's budget, not optimal_policy's default
    assert grasps.tolist() == [2, 2, 1]


# --- A fitted transform is reused at predict time ---------------------------------------------


def test_predict_uses_the_training_scaling_not_the_test_grasps():
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from synthetic_grasps import make_grasps

    from hapnb.strategies.descriptions import GraspDescriber

    grasps = make_grasps(n_objects=4, n_poses=3, n_trials=4, n_sensors=4)
    d = GraspDescriber(n_clusters=6, progress=False).fit(grasps)
    cols = d.feature_columns_
    lo, hi = grasps[cols].min().to_numpy(), grasps[cols].max().to_numpy()
    # One grasp at the training minimum and one at the maximum of every column: min-max
    # features 0 and 1 whatever the two rows alone would give if refitted.
    rows = pd.DataFrame([lo, hi], columns=cols)
    np.testing.assert_allclose(d._features(rows), [np.zeros(len(cols)), np.ones(len(cols))])
    beyond = pd.DataFrame([hi + (hi - lo)], columns=cols)
    np.testing.assert_allclose(d._features(beyond), [np.full(len(cols), 2.0)])  # not clipped
    # Each training grasp alone gets the cluster it gets among all of them.
    every = d.predict(grasps)
    alone = [int(d.predict(grasps.iloc[[i]])[0]) for i in range(0, len(grasps), 7)]
    assert alone == every[::7].tolist()


# --- Sensor noise is symmetric ---------------------------------------------------------------


def test_takktile_noise_is_symmetric_about_the_noiseless_reading():
    from hapnb.sim.sensors import TakkTile

    sensor = TakkTile(range_kpa=100.0, resolution_kpa=0.5)
    # 0.1 N on 2e-6 m^2 is 50 kPa; +-3 kPa of noise reads 53 and 47.
    force = np.array([0.1, 0.1, 0.1])
    got = sensor.read(force, 2e-6, np.array([0.0, 3.0, -3.0]))
    np.testing.assert_allclose(got, [50.0, 53.0, 47.0])
    # Clipping at both ends: 0 below, the range above.
    np.testing.assert_allclose(sensor.read(force, 2e-6, np.array([-60.0, 60.0, 0.2])), [0, 100, 50])


def test_fsr_noise_is_symmetric_about_the_noiseless_count():
    from hapnb.sim.sensors import FSR

    sensor = FSR(turn_on_n=0.25, half_scale_n=0.25, full_scale=1023, gain_spread=0.0)
    # f = 3 N, gain 1: 1023 * 3 / 3.25 = 944.3 -> 944; +-2 counts: 946 and 942.
    got = sensor.read(np.full(3, 3.0), np.ones(3), np.array([0.0, 2.0, -2.0]))
    assert got.tolist() == [944, 946, 942]
    # Below the turn-on force it reads 0 (0.24 N), at it the curve: 1023 * 0.25 / 0.5 =
    # 511.5 -> 512 (numpy rounds half to even); the gain scales the force first (2 x 0.125).
    at = sensor.read(np.array([0.24, 0.25, 0.125]), np.array([1.0, 1.0, 2.0]), np.zeros(3))
    assert at.tolist() == [0, 512, 512]
    # The drawn part-to-part gains: 1 + spread * N(0, 1), so without spread exactly 1.
    assert sensor.gains(4, seed=0).tolist() == [1.0, 1.0, 1.0, 1.0]


def test_fsr_gains_are_symmetric_about_one():
    from hapnb.sim.sensors import FSR

    sensor = FSR(turn_on_n=0.2, half_scale_n=1.0, full_scale=1023, gain_spread=0.1)
    z = np.random.default_rng(7).standard_normal(5)
    np.testing.assert_allclose(sensor.gains(5, seed=7), np.clip(1 + 0.1 * z, 0.5, 1.5))
    g = sensor.gains(20_000, seed=1)
    # Mean 1 within 4 standard errors (0.1 / sqrt(20000) = 7e-4), and as many above as below.
    assert abs(g.mean() - 1.0) < 4 * 0.1 / np.sqrt(g.size)
    assert abs((g > 1).mean() - 0.5) < 4 * 0.5 / np.sqrt(g.size)


# --- The smoothing chosen by leave-one-out, by hand ----------------------------------------------


def test_select_smoothing_scores_by_hand():
    from hapnb.strategies.likelihood import select_smoothing

    # One cell, repeats (0, 1), centres 0 and 1 (nearest distance 1, so h = bandwidth).
    # Bandwidth 0: leaving one repeat out, P(its code) = (0 + 0.5) / (1 + 0.5 * 2) = 0.25.
    # Bandwidth 1: the other repeat lends it exp(-1/2) / (1 + exp(-1/2)) = 0.3775 of a count:
    # P = (0.3775 + 0.5) / 2 = 0.4388, so bandwidth 1 wins (the largest tried: a warning).
    share = np.exp(-0.5) / (1 + np.exp(-0.5))
    with pytest.warns(UserWarning, match="largest bandwidth tried"):
        chosen = select_smoothing(
            np.array([[[0, 1]]]), [[0.0], [1.0]], bandwidths=(0.0, 1.0), alphas=(0.5,)
        )
    np.testing.assert_allclose(
        chosen.scores["loo_log_likelihood"], [np.log(0.25), np.log((share + 0.5) / 2)], atol=1e-12
    )
    assert (chosen.bandwidth, chosen.alpha) == (1.0, 0.5)


def test_smoothed_likelihood_spreads_the_counts_by_hand():
    from hapnb.strategies.likelihood import smoothed_likelihood

    # Repeats (0, 0, 1) of one cell, centres 0 and 1, alpha = 1 / K = 0.5. With the chosen
    # bandwidth b, a repeat keeps r = 1 / (1 + exp(-1 / (2 b^2))) of its count and lends the
    # rest: P(0) = (2 r + (1 - r) + 0.5) / (3 + 1).
    with pytest.warns(UserWarning, match="largest bandwidth tried"):
        lik, chosen = smoothed_likelihood(np.array([[[0, 0, 1]]]), [[0.0], [1.0]])
    b = chosen.bandwidth
    assert b > 0
    r = 1 / (1 + np.exp(-1 / (2 * b**2)))
    p0 = (2 * r + (1 - r) + 0.5) / 4
    np.testing.assert_allclose(lik, [[[p0, 1 - p0]]], atol=1e-12)
    assert chosen.alpha == 0.5


def test_compare_with_printed_by_hand():
    from hapnb.objects.xia2021 import compare_with_printed

    # 0.124 prints as 0.12 (a match); 1000.0 is not 1000.01 (a mismatch, however large the
    # value: the tolerance is absolute, half a unit of the next decimal).
    computed = pd.DataFrame([[0.124, 1000.0]], columns=["a", "b"])
    printed = pd.DataFrame([[0.12, 1000.01]], columns=["a", "b"])
    out = compare_with_printed(computed, printed)
    assert (out["cells"], out["matching"]) == (2, 1)
    assert [(m["row"], m["column"]) for m in out["mismatches"]] == [(0, "b")]


def test_kernel_spread_scales_by_the_median_nearest_distance():
    from hapnb.strategies.likelihood import kernel_spread

    # Centres 0, 2, 6: nearest distances 2, 2, 4, median 2, so bandwidth 1 is h = 2:
    # row 0 is exp(-(0, 4, 36) / (2 * 2^2)), normalised.
    w = np.exp(-np.array([0.0, 4.0, 36.0]) / 8)
    got = kernel_spread(np.array([[0.0], [2.0], [6.0]]), 1.0)
    np.testing.assert_allclose(got[0], w / w.sum(), atol=1e-15)
    # A width so small that d^2 / width overflows: weight 0 off the diagonal, no warning.
    assert kernel_spread(np.array([[0.0], [2.0], [6.0]]), 1e-155).tolist() == np.eye(3).tolist()
    for bad in (np.array([0.0, 1.0]), np.array([[0.0]])):
        with pytest.raises(ValueError, match=r"centres must be an \(n_clusters >= 2, n_features\)"):
            kernel_spread(bad, 1.0)
    with pytest.raises(ValueError, match=r"^the centres coincide: no distance to scale"):
        kernel_spread(np.zeros((3, 2)), 1.0)


def test_variance_policy_ties_and_its_stop():
    from hapnb.strategies.policies import VariancePolicy

    class All:
        def candidates(self):
            return np.ones(2, dtype=bool)

    # Two hypotheses, four actions; actions 0 and 3 carry the same variance (0.25 each:
    # readings 0 and 1), 1 and 2 none. After action 2, not cyclic: the lowest index (0);
    # cyclic: the smallest turn forward from 2 (3).
    expected = np.zeros((2, 4, 1))
    expected[1, [0, 3], 0] = 1.0
    rng = np.random.default_rng(0)
    for cyclic, want in ((False, 0), (True, 3)):
        policy = VariancePolicy(expected, cyclic=cyclic)
        policy.observe(2, 0)
        assert policy.choose(All(), np.ones(4, dtype=bool), rng) == want
    np.testing.assert_allclose(policy.information(All()), [0.25, 0, 0, 0.25])
    # Stopping when uninformative: 0.25 > 0 is informative; with only 1 and 2 left, stop.
    stop = VariancePolicy(expected, stop_when_uninformative=True)
    assert stop.choose(All(), np.ones(4, dtype=bool), rng) == 0
    assert stop.choose(All(), np.array([False, True, True, False]), rng) is None


def test_placement_noise_is_symmetric_and_bounded_by_its_levels():
    from hapnb.sim.noise import Noise, placement_draws

    n = 20_000
    noise = Noise(
        orientation_error=20.0, position_offset=3.0, jitter_angle=1.0, jitter_position=0.5
    )
    orient, offset, jit_a, jit_p = placement_draws(noise, n, np.random.default_rng(5))
    assert orient.shape == (n,)
    assert offset.shape == (n, 2)
    assert jit_a.shape == (n,)
    assert jit_p.shape == (n, 2)
    # Uniform on [-20, 20]: inside the bounds, reaching both ends, mean 0 within 4 standard
    # errors (20 / sqrt(3 n) = 0.082), as many above 0 as below.
    assert -20.0 <= orient.min() < -19.9
    assert 19.9 < orient.max() <= 20.0
    assert abs(orient.mean()) < 4 * 20.0 / np.sqrt(3 * n)
    assert abs((orient > 0).mean() - 0.5) < 4 * 0.5 / np.sqrt(n)
    assert np.abs(offset).max() <= 3.0
    assert offset.min() < -2.99
    assert offset.max() > 2.99
    assert np.abs(offset.mean(axis=0)).max() < 4 * 3.0 / np.sqrt(3 * n)
    # Normal jitter: mean 0 and its standard deviation, each within 4 standard errors.
    assert abs(jit_a.mean()) < 4 * 1.0 / np.sqrt(n)
    assert abs(jit_a.std() - 1.0) < 4 * 1.0 / np.sqrt(2 * n)
    assert abs(jit_p.std() - 0.5) < 4 * 0.5 / np.sqrt(2 * 2 * n)
    assert abs((jit_p > 0).mean() - 0.5) < 4 * 0.5 / np.sqrt(2 * n)


def test_placement_draws_scale_one_unit_draw_in_a_fixed_order():
    from hapnb.sim.noise import Noise, placement_draws

    rng = np.random.default_rng(11)
    u = rng.uniform(-1.0, 1.0, 4)
    v = rng.uniform(-1.0, 1.0, (4, 2))
    a = rng.standard_normal(4)
    p = rng.standard_normal((4, 2))
    got = placement_draws(
        Noise(orientation_error=20.0, position_offset=2.0, jitter_angle=1.5, jitter_position=0.5),
        4,
        np.random.default_rng(11),
    )
    for drawn, want in zip(got, (20.0 * u, 2.0 * v, 1.5 * a, 0.5 * p), strict=True):
        np.testing.assert_array_equal(drawn, want)
    # Levels of zero give exact zeros, and the draws after them do not move.
    zero = placement_draws(Noise(jitter_position=0.5), 4, np.random.default_rng(11))
    assert not zero[0].any()
    assert not zero[1].any()
    assert not zero[2].any()
    np.testing.assert_array_equal(zero[3], 0.5 * p)


def test_a_difference_of_means_and_its_interval_by_hand():
    from hapnb.stats import mean_difference_interval

    # (1, 2, 3): mean 2, variance 1; (4, 6): mean 5, variance 2 (ddof 1).
    # se = sqrt(1/3 + 2/2) = sqrt(4/3); half-width 1.96 x that = 2.2632.
    diff, low, high = mean_difference_interval([1, 2, 3], [4, 6])
    assert diff == -3.0
    assert low == pytest.approx(-3.0 - 1.96 * np.sqrt(4 / 3), rel=1e-9)
    assert high == pytest.approx(-0.7368, abs=1e-4)
    # One value on a side: the difference, but no interval.
    diff, low, high = mean_difference_interval([1.0], [4, 6])
    assert diff == -4.0
    assert np.isnan(low)
    assert np.isnan(high)
    assert all(np.isnan(mean_difference_interval([], [1, 2])))
