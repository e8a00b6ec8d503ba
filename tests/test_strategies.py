from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from hapnb.strategies.evaluation import Trial, evaluate, exact_measure, identify, summarise
from hapnb.strategies.gains import (
    binary_entropy,
    choose_pose_ig,
    expected_information_gain,
    expected_information_gain_exact,
)
from hapnb.strategies.identifiers import BayesIdentifier, EliminationIdentifier
from hapnb.strategies.likelihood import learn_likelihood, one_hot_likelihood
from hapnb.strategies.loop import Run, run
from hapnb.strategies.policies import (
    EIGPolicy,
    IGPolicy,
    RandomPolicy,
    StartAt,
    VariancePolicy,
)
from hapnb.strategies.references import optimal_policy
from hapnb.strategies.tree import policy_tree

# Two objects, two poses. Pose 0 tells nothing; at pose 1 object 0 shows cluster 0
# with probability 0.9, object 1 shows cluster 1 with probability 0.8.
LIK = np.array(
    [
        [[1.0, 0.0], [1.0, 0.0]],
        [[0.9, 0.1], [0.2, 0.8]],
    ]
)


def test_two_by_two_posterior_by_hand():
    ident = BayesIdentifier(LIK + 1e-300, confidence=0.85)
    ident.update(1, 1)
    # pi ~ (0.5 * 0.1, 0.5 * 0.8) = (1/9, 8/9)
    np.testing.assert_allclose(ident.belief(), [1 / 9, 8 / 9])
    assert ident.finished()
    assert ident.answer() == 1
    ident.reset()
    ident.update(1, 0)  # (0.45, 0.10) / 0.55
    np.testing.assert_allclose(ident.belief(), [0.45 / 0.55, 0.10 / 0.55])
    assert not ident.finished()
    assert ident.answer() is None


def test_two_by_two_expected_gain_by_hand():
    gain = expected_information_gain(np.array([0.5, 0.5]), LIK)
    # I = H(C) - H(C | O) with P(c = 1) = 0.45.
    expected = binary_entropy(0.45) - 0.5 * binary_entropy(0.1) - 0.5 * binary_entropy(0.2)
    assert gain[0] == pytest.approx(0.0, abs=1e-12)
    assert gain[1] == pytest.approx(float(expected))
    ident = BayesIdentifier(LIK + 1e-300, confidence=0.99)
    assert EIGPolicy(LIK).choose(ident, np.array([True, True]), np.random.default_rng(0)) == 1


def test_gain_per_unit_cost():
    lik = np.array([[[1.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [0.0, 1.0]]])  # both poses: 1 bit
    ident = BayesIdentifier(lik + 1e-12)
    cheap_second = EIGPolicy(lik, cost=lambda _prev, a: 1.0 + (a == 0))
    assert cheap_second.choose(ident, np.array([True, True]), np.random.default_rng(0)) == 1


def test_learned_likelihood_by_hand():
    obs = np.array([[[0, 0, 1]], [[1, 1, 1]]])  # 2 objects, 1 pose, 3 repeats
    lik = learn_likelihood(obs, n_clusters=2, alpha=1.0)
    np.testing.assert_allclose(lik[0], [[3 / 5, 2 / 5], [1 / 5, 4 / 5]])


def test_bayes_budget_gives_unidentified():
    lik = np.array([[[0.5, 0.5], [0.5, 0.5]]])  # nothing can be learnt
    result = run(
        BayesIdentifier(lik, confidence=0.9),
        RandomPolicy(),
        lambda _o, _a: 0,
        0,
        np.random.default_rng(0),
        n_actions=1,
        budget=5,
    )
    assert result.grasps == 5
    assert result.answer is None


def test_elimination_with_ig_through_the_interface_equals_algorithm_1(table1):
    labels = table1.to_numpy()
    measure = exact_measure(labels)
    for obj in range(len(labels)):
        old = identify(labels, obj, measure, IGPolicy(labels), np.random.default_rng(0))
        new = run(
            EliminationIdentifier(labels),
            IGPolicy(labels),
            measure,
            obj,
            np.random.default_rng(0),
            n_actions=16,
            budget=16,
        )
        assert new.actions == old.actions
        assert new.answer == old.answer


def test_random_through_the_interface_equals_algorithm_2(table1):
    labels = table1.to_numpy()
    measure = exact_measure(labels)
    old = [identify(labels, 17, measure, RandomPolicy(), np.random.default_rng(3)).actions]
    new = [
        run(
            EliminationIdentifier(labels),
            RandomPolicy(),
            measure,
            17,
            np.random.default_rng(3),
            n_actions=16,
            budget=16,
        ).actions
    ]
    assert old == new


def test_variance_policy_by_hand():
    expected = np.zeros((3, 2, 1))
    expected[:, 1, 0] = [0.0, 1.0, 2.0]  # pose 1 spreads the candidates, pose 0 does not
    ident = EliminationIdentifier(np.zeros((3, 2), dtype=int))
    assert (
        VariancePolicy(expected).choose(ident, np.array([True, True]), np.random.default_rng(0))
        == 1
    )


label_tables = st.integers(2, 9).flatmap(
    lambda n: st.integers(1, 5).flatmap(
        lambda m: arrays(np.int64, (n, m), elements=st.integers(0, 3))
    )
)


@settings(max_examples=50, deadline=None)
@given(label_tables)
def test_exact_gain_equals_general_gain_and_is_bounded(labels):
    rng = np.random.default_rng(0)
    belief = rng.dirichlet(np.ones(labels.shape[0]))
    a = expected_information_gain_exact(belief, labels)
    b = expected_information_gain(belief, one_hot_likelihood(labels))
    np.testing.assert_allclose(a, b, atol=1e-10)
    prior = -(belief * np.log2(belief)).sum()
    assert np.all(a >= -1e-12)
    assert np.all(a <= prior + 1e-9)


def test_policy_tree_matches_the_loop(table1):
    labels = table1.to_numpy()
    tree = policy_tree(labels, EIGPolicy.from_labels(labels))
    depths = tree.depth_of()
    measure = exact_measure(labels)
    for obj in range(len(labels)):
        r = run(
            EliminationIdentifier(labels),
            EIGPolicy.from_labels(labels),
            measure,
            obj,
            np.random.default_rng(0),
            n_actions=16,
            budget=16,
        )
        assert r.grasps == depths[obj]
    assert tree.pose == 0  # Pose 1 first, as for the IG policy
    assert sum(depths.values()) >= optimal_policy(labels).total_grasps  # no policy beats it


def test_votes_identifier_carries_candidates_over_the_shift():
    from hapnb.beams.comparison import VotesIdentifier

    n = 2 * 36  # two beams, AoA index 0..35 each
    groups = np.arange(n)
    votes = np.zeros((3, n))
    votes[0, [0, 2]] = 0.5  # glance 1: beam 0 at AoA index 0 or 2
    votes[1, [1, 36 + 5]] = 0.5  # after a shift of 1 step: beam 0 @1 (= 0 + 1) or beam 1 @5
    votes[2, :] = 1.0 / n  # every vote below tau
    ident = VotesIdentifier(votes, groups, tau=0.15)
    ident.update(0, 0)
    assert np.flatnonzero(ident.candidates()).tolist() == [0, 2]
    assert not ident.finished()
    ident.update(1, 1)  # hypotheses about the first pose: beam 0 @0, beam 1 @4
    assert np.flatnonzero(ident.candidates_).tolist() == [0]
    assert ident.finished()
    assert ident.answer() == 0
    ident.reset()
    ident.update(0, 2)
    assert ident.finished()
    assert ident.answer() is None  # all votes below tau: the paper's failure column


def test_gap_to_optimum_is_never_negative(table1):
    from hapnb.objects.comparison import gap_to_optimum

    gaps = gap_to_optimum(table1.to_numpy(), "published")
    assert (gaps["gap"] >= -1e-12).all()
    assert set(gaps["policy"]) == {
        "IG",
        "EIG",
        "rollout of EIG",
        "rollout, depth 2",
        "exact (budget)",
        "random (exact expectation)",
    }
    assert gaps.loc[gaps["policy"] == "exact (budget)", "gap"].iloc[0] == pytest.approx(
        0, abs=1e-12
    )
    by_policy = gaps.set_index("policy")["mean_grasps"]
    assert by_policy["random (exact expectation)"] > by_policy["IG"]


def _trial(truth, answer, grasps, first_grasps, gave_up=False):
    first = Run(truth, answer, tuple(range(first_grasps)))
    return Trial(truth, first, grasps, 1, gave_up)


def test_summarised_trials_by_hand():
    trials = [
        _trial(0, 0, 1, 1),
        _trial(1, 1, 2, 2),
        _trial(2, None, 3, 1),  # unidentified at first, right on the second attempt
        _trial(3, 3, 2, 2),
    ]
    row = summarise(trials)
    assert row["accuracy"] == 0.75
    assert row["unidentified"] == 0.25
    assert row["mean_grasps"] == 2.0
    assert row["first_grasps"] == 1.5
    half = 1.96 * np.std([1, 2, 3, 2], ddof=1) / 2
    assert row["ci_low"] == pytest.approx(2.0 - half)
    assert row["acc_ci_low"] < 0.75 < row["acc_ci_high"]
    # With groups, an answer in the truth's group counts as correct.
    row = summarise([_trial(0, 1, 1, 1), _trial(2, 1, 1, 1)], groups=np.array([0, 0, 1]))
    assert row["accuracy"] == 0.5
    assert row["misidentified"] == 0.5


def test_evaluate_restarts_until_correct_and_gives_up_with_what_it_spent():
    labels = np.array([[0, 0], [0, 1], [1, 0]])
    calls = {"n": 0}

    def wrong_twice(obj, pose):
        calls["n"] += 1
        return 9 if calls["n"] <= 2 else int(labels[obj, pose])

    trials = evaluate(
        EliminationIdentifier(labels),
        IGPolicy(labels),
        wrong_twice,
        [2],
        np.random.default_rng(0),
        n_actions=2,
        budget=2,
        max_attempts=5,
    )
    # Attempts 1 and 2: one grasp each, measured 9, nobody left. Attempt 3: pose 0 alone.
    assert (trials[0].attempts, trials[0].grasps, trials[0].gave_up) == (3, 3, False)
    assert trials[0].first.outcome() == "unidentified"
    trials = evaluate(
        EliminationIdentifier(labels),
        IGPolicy(labels),
        lambda _o, _p: 9,
        [2],
        np.random.default_rng(0),
        n_actions=2,
        budget=2,
        max_attempts=4,
    )
    assert (trials[0].attempts, trials[0].grasps, trials[0].gave_up) == (4, 4, True)


def test_start_at_tells_the_wrapped_policy_its_first_action():
    # Two hypotheses that only action 0 tells apart. After the fixed first glance at 0,
    # the variance rule must exclude 0 (the current AoA) and take the next informative one.
    expected = np.zeros((2, 3, 1))
    expected[1, 0, 0] = 9.0
    expected[1, 2, 0] = 1.0
    labels = np.array([[0, 0, 0], [0, 0, 0]])  # elimination learns nothing: both stay
    policy = StartAt(VariancePolicy(expected), first=0)
    r = run(
        EliminationIdentifier(labels),
        policy,
        lambda _h, _a: 0,
        0,
        np.random.default_rng(0),
        n_actions=3,
        budget=2,
    )
    assert r.actions == (0, 2)


def test_variance_ties_go_to_the_smallest_turn_forward_when_cyclic():
    expected = np.zeros((2, 6, 1))
    expected[1, [1, 4], 0] = 1.0  # actions 1 and 4 tie
    identifier = EliminationIdentifier(np.zeros((2, 6), dtype=int))
    policy = VariancePolicy(expected, cyclic=True)
    policy.observe(3, 0)  # the current action is 3: 4 is one step forward, 1 is four
    assert policy.choose(identifier, np.ones(6, bool), np.random.default_rng(0)) == 4
    policy = VariancePolicy(expected)  # not cyclic: the lowest index
    policy.observe(3, 0)
    assert policy.choose(identifier, np.ones(6, bool), np.random.default_rng(0)) == 1


def test_best_first_ranks_round_off_ties_by_index():
    from hapnb.strategies.ties import best_first

    # 1.0 and 1.0 - 1e-15 are one tie (index order); -inf is left out; 0.7 before 0.5.
    assert best_first([0.5, 1.0, 1.0 - 1e-15, -np.inf, 0.7]).tolist() == [1, 2, 4, 0]
    assert best_first([1.0 - 1e-15, 1.0]).tolist() == [0, 1]
    assert best_first([2.0, 1.0]).tolist() == [0, 1]
    assert best_first([-np.inf]).tolist() == []


def test_information_gain_of_a_perfect_and_a_blind_action():
    from hapnb.strategies.gains import InformationGain

    # Action 0 tells two equally likely hypotheses apart (1 bit); action 1 sees nothing.
    lik = np.array([[[1.0, 0.0], [0.0, 1.0]], [[0.5, 0.5], [0.5, 0.5]]])
    np.testing.assert_allclose(InformationGain(lik)(np.array([0.5, 0.5])), [1.0, 0.0], atol=1e-12)
    # With the belief on one hypothesis nothing is left to learn.
    np.testing.assert_allclose(InformationGain(lik)(np.array([1.0, 0.0])), [0.0, 0.0], atol=1e-12)


def test_first_best_rows_is_first_best_row_by_row():
    from hapnb.strategies.ties import first_best_rows

    rows = [[0.5, 1.0, 1.0 - 1e-15], [np.inf, 0.2, 0.3], [-np.inf, np.nan, -np.inf], [3.0, 3.0]]
    # inf (a zero cost) and NaN are excluded as first_best excludes them; none left: -1
    assert first_best_rows([r + [-np.inf] * (3 - len(r)) for r in rows]).tolist() == [1, 2, -1, 0]


def test_cost_table_holds_every_move_after_every_action():
    from hapnb.strategies.policies import cost_table

    table = cost_table(lambda prev, a: 1.0 + a + (0 if prev is None else 10 * prev), 3)
    # row 0: the first move; row p + 1: after action p
    assert table.tolist() == [[1, 2, 3], [1, 2, 3], [11, 12, 13], [21, 22, 23]]
    assert cost_table(None, 2).tolist() == [[1, 1], [1, 1], [1, 1]]
    from hapnb.strategies.policies import costs_after

    # The first move (None or -1) and the moves after action 1; rows for several at once.
    assert costs_after(table, None).tolist() == costs_after(table, -1).tolist() == [1, 2, 3]
    assert costs_after(table, 1).tolist() == [11, 12, 13]
    assert costs_after(table, [2, -1]).tolist() == [[21, 22, 23], [1, 2, 3]]


# --- spread (kernel) smoothing of the learnt likelihood ----------------------------------------


def test_a_spread_shares_each_repeats_count_by_hand():
    from hapnb.strategies.likelihood import learn_likelihood

    spread = np.array([[0.75, 0.25], [0.25, 0.75]])
    # Two repeats observed as 0: spread counts 1.5 and 0.5; (c + 0.5) / (2 + 0.5 * 2).
    got = learn_likelihood(np.array([[[0, 0]]]), 2, alpha=0.5, spread=spread)
    np.testing.assert_allclose(got[0, 0], [2 / 3, 1 / 3])
    with pytest.raises(ValueError, match="sum to 1"):
        learn_likelihood(np.array([[[0, 0]]]), 2, spread=np.array([[1.0, 1.0], [0.0, 1.0]]))
    with pytest.raises(ValueError, match="2 x 2"):
        learn_likelihood(np.array([[[0, 0]]]), 2, spread=np.eye(3))


def test_kernel_spread_by_hand():
    from hapnb.strategies.likelihood import kernel_spread

    # Centres at 0, 1 and 3: nearest distances 1, 1, 2, median 1; bandwidth 1 -> sigma 1.
    got = kernel_spread(np.array([[0.0], [1.0], [3.0]]), 1.0)
    row0 = np.exp(-np.array([0.0, 1.0, 9.0]) / 2)
    np.testing.assert_allclose(got[0], row0 / row0.sum())
    row2 = np.exp(-np.array([9.0, 4.0, 0.0]) / 2)
    np.testing.assert_allclose(got[2], row2 / row2.sum())
    np.testing.assert_array_equal(kernel_spread(np.array([[0.0], [1.0]]), 0.0), np.eye(2))


def test_leave_one_out_log_likelihood_by_hand():
    from hapnb.strategies.likelihood import leave_one_out_log_likelihood

    # Repeats 0, 0, 1 with K = 2, alpha = 1: leaving out a 0 leaves {0, 1}, P(0) = 2/4;
    # leaving out the 1 leaves {0, 0}, P(1) = 1/4.
    got = leave_one_out_log_likelihood(np.array([[[0, 0, 1]]]), 2, alpha=1.0)
    assert got == pytest.approx((2 * np.log(0.5) + np.log(0.25)) / 3)
    # With a spread, the left-out repeat's whole row leaves the counts: rest = one 0 and
    # one 1, spread to [0.75 + 0.25, 0.25 + 0.75] = [1, 1]; P(0) = (1 + 1) / (2 + 2).
    spread = np.array([[0.75, 0.25], [0.25, 0.75]])
    got = leave_one_out_log_likelihood(np.array([[[0, 1, 0]]]), 2, alpha=1.0, spread=spread)
    # leaving out the 1: rest {0, 0} -> [1.5, 0.5]; P(1) = (0.5 + 1) / 4.
    expected = (2 * np.log(2 / 4) + np.log(1.5 / 4)) / 3
    assert got == pytest.approx(expected)


def test_select_smoothing_keeps_identical_repeats_unspread():
    from hapnb.strategies.likelihood import select_smoothing

    # Every repeat of every cell shows the same code: any spread or larger pseudo-count
    # moves probability off it, so the best is no spread and the smallest alpha.
    obs = np.zeros((2, 3, 5), dtype=int)
    obs[1] = 2
    chosen = select_smoothing(obs, np.array([[0.0], [1.0], [2.0]]), (0.0, 0.5, 1.0), (0.01, 0.1))
    default = select_smoothing(obs, np.array([[0.0], [1.0], [2.0]]), (0.0, 0.5))
    assert (default.bandwidth, default.alpha) == (0.0, 1 / 3)  # Perks: 1 / K
    assert (chosen.bandwidth, chosen.alpha) == (0.0, 0.01)
    assert len(chosen.scores) == 6


def test_describer_centres_are_classified_as_their_own_cluster():
    from synthetic_grasps import make_grasps

    from hapnb.strategies.descriptions import GraspDescriber

    grasps = make_grasps()
    d = GraspDescriber(n_clusters=6, progress=False).fit(grasps)
    centres = d.centres()
    assert centres.shape == (6, len(d.feature_columns_))
    # Back in reading units, each centre is a grasp the describer puts in its own cluster.
    as_grasps = pd.DataFrame(d.scaler_.inverse_transform(centres), columns=d.feature_columns_)
    np.testing.assert_array_equal(d.predict(as_grasps), np.arange(6))


def test_log_normalised_by_hand():
    from hapnb.strategies.identifiers import log_normalised

    got = log_normalised(np.log(np.array([[1.0, 3.0], [2.0, 2.0]])), axis=1)
    np.testing.assert_allclose(np.exp(got), [[0.25, 0.75], [0.5, 0.5]])
    # Far below the float range once exponentiated, still normalised; -inf stays -inf.
    got = log_normalised(np.array([-1000.0, -1000.0 + np.log(3.0), -np.inf]))
    np.testing.assert_allclose(np.exp(got), [0.25, 0.75, 0.0])


# --- BankDraws: no bank grasp drawn twice in one attempt -------------------------------


def test_bank_draws_never_repeat_a_grasp_within_an_attempt_until_the_pool_is_spent():
    from hapnb.strategies.evaluation import BankDraws

    pools = [np.array([10, 11, 12, 13]), np.array([20, 21])]
    draws = BankDraws(pools, lambda _truth, action: action, np.random.default_rng(3))
    first_round = [draws(0, 0) for _ in range(4)]
    assert sorted(first_round) == [10, 11, 12, 13]
    second_round = [draws(0, 0) for _ in range(4)]  # spent: a new round of all four
    assert sorted(second_round) == [10, 11, 12, 13]
    assert sorted([draws(5, 1), draws(7, 1)]) == [20, 21]  # the pool, whatever the truth


def test_bank_draws_first_draw_of_a_pool_is_a_draw_with_replacement():
    # The same single rng.integers(n) call as pool[rng.integers(n)], so runs that draw each
    # pool at most once per attempt (hard elimination) see the same grasps as before.
    from hapnb.strategies.evaluation import BankDraws

    pool = np.arange(100, 125)
    draws = BankDraws([pool], lambda *_: 0, np.random.default_rng(8))
    reference = np.random.default_rng(8)
    for _ in range(20):
        draws.reset()
        assert draws(0, 0) == pool[reference.integers(25)]


def test_the_loop_starts_every_attempt_with_fresh_bank_draws():
    from hapnb.strategies.evaluation import BankDraws

    class TwoGrasps:
        allows_repeats = True

        def reset(self):
            self.seen = []

        def update(self, _action, observation):
            self.seen.append(observation)

        def finished(self):
            return False

        def answer(self):
            return None

    class AlwaysZero:
        def reset(self):
            pass

        def observe(self, action, observation):
            pass

        def choose(self, *_):
            return 0

    pool = np.array([0, 1, 2, 3])
    rng = np.random.default_rng(0)
    draws = BankDraws([pool], lambda *_: 0, rng)
    overlaps = 0
    for _ in range(200):
        one = run(TwoGrasps(), AlwaysZero(), draws, 0, rng, n_actions=1, budget=2)
        two = run(TwoGrasps(), AlwaysZero(), draws, 0, rng, n_actions=1, budget=2)
        assert len(set(one.observations)) == 2
        assert len(set(two.observations)) == 2
        overlaps += bool(set(one.observations) & set(two.observations))
    # Without the reset the second attempt could only draw the first one's two leftovers.
    assert overlaps > 100  # 5/6 of pairs of 2-subsets of 4 overlap


def test_bank_draws_refuse_an_empty_pool():
    from hapnb.strategies.evaluation import BankDraws

    with pytest.raises(ValueError, match="pool 1 must be a non-empty"):
        BankDraws([np.array([1]), np.array([])], lambda *_: 0, np.random.default_rng(0))


@settings(max_examples=40, deadline=None)
@given(
    arrays(np.int8, (6, 5), elements=st.integers(0, 2)),
    st.lists(st.tuples(arrays(bool, 6), arrays(bool, 5)), min_size=1, max_size=12),
)
def test_ig_policy_kept_choices_equal_algorithm_1(labels, states):
    """IGPolicy keeps each choice by (candidates, available): asked again in any order, and
    for states that differ in one mask only, it answers as Algorithm 1 does afresh."""

    class Fixed:
        def __init__(self, mask):
            self.mask = mask

        def candidates(self):
            return self.mask

    policy = IGPolicy(labels)
    rng = np.random.default_rng(0)
    for drawn, available in [*states, *reversed(states)]:
        candidates = drawn.copy()
        candidates[0] = True  # an identification always has a candidate
        got = policy.choose(Fixed(candidates), available, rng)
        assert got == choose_pose_ig(labels, candidates, available)


@settings(max_examples=30, deadline=None)
@given(
    arrays(np.int8, (6, 5), elements=st.integers(0, 2)),
    st.lists(arrays(bool, 6), min_size=1, max_size=10),
)
def test_eig_policy_kept_gains_equal_the_exact_gain_afresh(labels, masks):
    """EIGPolicy on a label table keeps each belief's gains: asked again, in any order, it
    gives the exact gain computed afresh, and a caller changing the returned array changes
    nothing kept."""

    class Uniform:
        def __init__(self, mask):
            self.mask = mask

        def belief(self):
            return self.mask / self.mask.sum()

    policy = EIGPolicy.from_labels(labels)
    for drawn in [*masks, *reversed(masks)]:
        mask = drawn.copy()
        mask[0] = True
        got = policy.gains(Uniform(mask))
        np.testing.assert_array_equal(
            got, expected_information_gain_exact(mask / mask.sum(), labels)
        )
        got[:] = -1.0  # the caller's copy
