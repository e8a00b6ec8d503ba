from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from hapnb.identification import exact_measure, identify, ig_policy, random_policy
from hapnb.information import binary_entropy
from hapnb.policy_tree import eig_chooser, policy_tree
from hapnb.references import optimal_policy
from hapnb.strategies import (
    BayesIdentifier,
    EIGPolicy,
    EliminationIdentifier,
    IGPolicy,
    RandomPolicy,
    VariancePolicy,
    expected_information_gain,
    expected_information_gain_exact,
    learn_likelihood,
    one_hot_likelihood,
    run,
)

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
        old = identify(labels, obj, measure, ig_policy, np.random.default_rng(0))
        new = run(
            EliminationIdentifier(labels),
            IGPolicy(labels),
            measure,
            obj,
            np.random.default_rng(0),
            n_actions=16,
            budget=16,
        )
        assert new.actions == old.poses
        assert new.answer == old.prediction


def test_random_through_the_interface_equals_algorithm_2(table1):
    labels = table1.to_numpy()
    measure = exact_measure(labels)
    old = [identify(labels, 17, measure, random_policy, np.random.default_rng(3)).poses]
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
    tree = policy_tree(labels, eig_chooser(labels))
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
    from hapnb.beam_comparison import VotesIdentifier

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
    from hapnb.comparison import gap_to_optimum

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


def test_summarised_trials_by_hand():
    from hapnb.comparison import summarise_trials

    row = summarise_trials(
        "p", "i", "none", 2, correct=3, unidentified=1, n=4, grasps=[1.0, 2.0, 3.0, 2.0], gave_up=0
    )
    assert row["accuracy"] == 0.75
    assert row["unidentified"] == 0.25
    assert row["mean_grasps"] == 2.0
    half = 1.96 * np.std([1, 2, 3, 2], ddof=1) / 2
    assert row["ci_low"] == pytest.approx(2.0 - half)
    assert row["acc_ci_low"] < 0.75 < row["acc_ci_high"]
