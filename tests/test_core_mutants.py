"""Tests written to kill mutants that survived ``nox -s mutation`` in the strategy core.

Every expected value is derived by hand in the comments (or from the paper's
formulas written out again here with :mod:`math`), never read back from the code
under test. The first tests pin the three bugs an earlier hand mutation found
to slip through: Algorithm 1 comparing AIG before MIG, a description taken from
the first trial instead of the majority, and the variance policy choosing the
action it has just taken.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from hapnb.strategies.descriptions import GraspDescriber
from hapnb.strategies.gains import choose_pose_ig, information_gain, pose_gain_summary
from hapnb.strategies.policies import VariancePolicy


def _hb(p: float) -> float:
    return 0.0 if p in (0.0, 1.0) else -p * math.log2(p) - (1 - p) * math.log2(1 - p)


def _g(n: int, d: int) -> float:
    """Eq. 11 reduced: G = H_b(1/N) - (d/N) H_b(1/d)."""
    return _hb(1 / n) - d / n * _hb(1 / d)


class _Candidates:
    """A stand-in identifier: a fixed candidate mask."""

    allows_repeats = True

    def __init__(self, mask):
        self.mask = np.asarray(mask, dtype=bool)
        self.n_hypotheses = self.mask.size

    def candidates(self):
        return self.mask

    def belief(self):
        return self.mask / self.mask.sum()


# --- (a) Algorithm 1: MIG first, AIG only among MIG ties ---------------------------------

# Six objects. Pose 0 splits them 3 + 1 + 1 + 1, pose 1 splits them 2 + 2 + 2.
# With N = 6: G(d=1) = H_b(1/6) = 0.6500, G(2) = 0.6500 - 1/3 = 0.3167,
# G(3) = 0.6500 - 0.5 * H_b(1/3) = 0.1909.
# Pose 0: MIG = 0.1909, AIG = (3 * 0.1909 + 3 * 0.6500) / 6 = 0.4205.
# Pose 1: MIG = 0.3167, AIG = 0.3167.
# MIG prefers pose 1, AIG prefers pose 0: Algorithm 1 must take pose 1.
DISAGREE = np.array(
    [
        [0, 0],
        [0, 0],
        [0, 1],
        [1, 1],
        [2, 2],
        [3, 2],
    ]
)


def test_mig_and_aig_disagree_by_hand():
    mig, aig = pose_gain_summary(DISAGREE)
    assert mig == pytest.approx([_g(6, 3), _g(6, 2)], abs=1e-12)
    assert aig == pytest.approx([(3 * _g(6, 3) + 3 * _g(6, 1)) / 6, _g(6, 2)], abs=1e-12)
    assert mig[1] > mig[0]
    assert aig[0] > aig[1]


def test_algorithm_1_compares_mig_before_aig():
    assert choose_pose_ig(DISAGREE) == 1
    # Reversing the columns moves the answer with its pose.
    assert choose_pose_ig(DISAGREE[:, ::-1]) == 0
    # Only the AIG-preferred pose available: it is taken.
    assert choose_pose_ig(DISAGREE, available=[True, False]) == 0


def test_algorithm_1_uses_aig_among_mig_ties_then_the_lowest_index():
    # N = 4. Pose 0: 2 + 2 (MIG = AIG = G(2)); pose 1: 2 + 1 + 1 (MIG = G(2),
    # AIG = (2 G(2) + 2 G(1)) / 4 > G(2)); pose 2 repeats pose 1.
    labels = np.array([[0, 0, 0], [0, 0, 0], [1, 1, 1], [1, 2, 2]])
    mig, aig = pose_gain_summary(labels)
    assert mig == pytest.approx([_g(4, 2)] * 3, abs=1e-12)
    assert aig == pytest.approx([_g(4, 2)] + [(2 * _g(4, 2) + 2 * _g(4, 1)) / 4] * 2, abs=1e-12)
    assert choose_pose_ig(labels) == 1  # AIG breaks the MIG tie, the lower index the AIG tie
    assert choose_pose_ig(labels, available=[True, False, True]) == 2
    assert choose_pose_ig(labels, candidates=[0, 1]) is None  # 0 and 1 never differ


def test_information_gain_matrix_by_hand():
    gains = information_gain(DISAGREE)
    # Objects 0-2 share pose 0's cluster of 3, objects 3-5 are alone there; every
    # object shares pose 1's cluster with one other.
    expected = np.array([[_g(6, 3), _g(6, 2)]] * 3 + [[_g(6, 1), _g(6, 2)]] * 3)
    assert gains == pytest.approx(expected, abs=1e-12)


# --- (b) descriptions: the majority of the repeats, not the first trial ------------------


def _split_table():
    # Sensor s reads 0 or 10 (two exact clusters). Object "a" reads 0 at both poses;
    # object "b" at pose 1 reads 0 on trial 0 and 10 on trials 1 and 2: its
    # majority is the "10" cluster, its first trial the "0" cluster.
    readings = {
        ("a", 1): [0, 0, 0],
        ("a", 2): [0, 0, 0],
        ("b", 1): [0, 10, 10],
        ("b", 2): [10, 10, 10],
    }
    rows = [
        {"object": o, "pose": p, "trial": t, "s": float(v)}
        for (o, p), values in readings.items()
        for t, v in enumerate(values)
    ]
    return pd.DataFrame(rows)


def test_description_is_the_majority_of_the_repeats():
    d = GraspDescriber(n_clusters=2, max_noise_share=None, progress=False).fit(_split_table())
    # Canonical ids by first appearance along (object, pose, trial): "0" -> 0, "10" -> 1.
    assert d.descriptions_.loc["a"].tolist() == [0, 0]
    assert d.descriptions_.loc["b"].tolist() == [1, 1]
    assert d.labels_.tolist() == [0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1]
    assert d.duplicate_descriptions_ == []
    split = d.split_poses_
    assert split[["object", "pose"]].to_numpy().tolist() == [["b", 1]]
    assert split["clusters"].iloc[0] == {0: 1, 1: 2}
    assert split["majority_share"].iloc[0] == pytest.approx(2 / 3)


def test_description_majority_does_not_depend_on_which_trial_comes_first():
    frame = _split_table()
    # Renumber b's trials at pose 1 so that the odd reading is the last trial.
    frame.loc[(frame.object == "b") & (frame.pose == 1), "trial"] = [2, 0, 1]
    d = GraspDescriber(n_clusters=2, max_noise_share=None, progress=False).fit(frame)
    assert d.descriptions_.loc["b"].tolist() == [1, 1]


def test_description_tie_goes_to_the_smallest_canonical_id():
    frame = _split_table()
    # b at pose 1: 10, 10, 0, 0 -> two of each; the tie goes to id 0 ("0").
    extra = pd.DataFrame([{"object": "b", "pose": 1, "trial": 3, "s": 0.0}])
    frame = pd.concat([frame, extra], ignore_index=True)
    frame.loc[(frame.object == "b") & (frame.pose == 1), "s"] = [10.0, 10.0, 0.0, 0.0]
    d = GraspDescriber(n_clusters=2, max_noise_share=None, progress=False).fit(frame)
    assert d.descriptions_.loc["b", 1] == 0
    assert d.split_poses_["majority_share"].iloc[0] == pytest.approx(0.5)


# --- (c) the variance policy excludes the action just taken --------------------------------


def _variance_table():
    # 2 hypotheses x 4 actions x 1 sensor. Readings (h0, h1) per action:
    # a0: (0, 10) var 25; a1: (0, 2) var 1; a2: (0, 10) var 25; a3: (5, 5) var 0.
    expected = np.zeros((2, 4, 1))
    expected[1, :, 0] = [10.0, 2.0, 10.0, 0.0]
    expected[:, 3, 0] = 5.0
    return expected


def test_variance_information_by_hand():
    policy = VariancePolicy(_variance_table())
    assert policy.information(_Candidates([True, True])) == pytest.approx([25.0, 1.0, 25.0, 0.0])
    # Two sensors: the variances add (eq. 3).
    two = np.concatenate([_variance_table(), 2 * _variance_table()], axis=2)
    info = VariancePolicy(two).information(_Candidates([True, True]))
    assert info == pytest.approx([125.0, 5.0, 125.0, 0.0])


def test_variance_policy_excludes_the_action_just_taken():
    rng = np.random.default_rng(0)
    ident = _Candidates([True, True])
    available = np.ones(4, dtype=bool)
    policy = VariancePolicy(_variance_table())
    policy.reset()
    assert policy.choose(ident, available, rng) == 0  # 25 at a0 and a2: the lower index
    policy.observe(0, 0)
    assert policy.choose(ident, available, rng) == 2  # a0 just taken
    assert available.all()  # the caller's mask is not changed
    policy.observe(2, 0)
    assert policy.choose(ident, available, rng) == 0
    policy.reset()
    assert policy.choose(ident, available, rng) == 0


def test_cyclic_variance_ties_go_to_the_smallest_turn_forward():
    rng = np.random.default_rng(0)
    ident = _Candidates([True, True])
    available = np.ones(4, dtype=bool)
    policy = VariancePolicy(_variance_table(), cyclic=True)
    policy.observe(1, 0)  # from a1: a2 is one step forward, a0 three
    assert policy.choose(ident, available, rng) == 2
    policy.observe(3, 0)  # from a3: a0 is one step forward, a2 three
    assert policy.choose(ident, available, rng) == 0
    linear = VariancePolicy(_variance_table())
    linear.observe(3, 0)
    assert linear.choose(ident, available, rng) == 0
    linear.observe(1, 0)
    assert linear.choose(ident, available, rng) == 0  # not cyclic: the lowest index


def test_variance_policy_stops_with_one_candidate_or_no_information():
    rng = np.random.default_rng(0)
    available = np.ones(4, dtype=bool)
    policy = VariancePolicy(_variance_table(), stop_when_uninformative=True)
    assert policy.choose(_Candidates([True, False]), available, rng) is None
    only_flat = np.array([False, False, False, True])
    assert policy.choose(_Candidates([True, True]), only_flat, rng) is None
    # The paper's loop has no such stop: by default the tie-break picks the flat action.
    paper = VariancePolicy(_variance_table())
    assert paper.choose(_Candidates([True, False]), available, rng) is None  # one left
    assert paper.choose(_Candidates([True, True]), only_flat, rng) == 3


# --- identifiers ---------------------------------------------------------------------------


def test_elimination_belief_is_zero_when_every_candidate_is_ruled_out():
    from hapnb.strategies.identifiers import EliminationIdentifier

    ident = EliminationIdentifier(np.array([[0, 1], [1, 1], [1, 0]]))
    assert ident.belief().tolist() == pytest.approx([1 / 3] * 3)
    ident.update(0, 1)
    assert ident.belief().tolist() == [0.0, 0.5, 0.5]
    ident.update(1, 5)  # no candidate shows cluster 5
    belief = ident.belief()
    assert belief.shape == (3,)
    assert belief.tolist() == [0.0, 0.0, 0.0]
    assert ident.finished()
    assert ident.answer() is None


def test_bayes_candidates_are_within_a_thousandth_of_the_top():
    from hapnb.strategies.identifiers import BayesIdentifier

    ident = BayesIdentifier(np.full((1, 4, 2), 0.5))
    ident.log_post = np.log([0.5, 0.4986, 0.001, 0.0004])
    # Threshold 1e-3 * 0.5 = 5e-4: the third stays, the fourth goes.
    assert ident.candidates().tolist() == [True, True, True, False]
    ident.log_post = np.log([0.9, 0.1, 1e-300, 1e-300])
    assert ident.candidates().tolist() == [True, True, False, False]


# --- likelihoods ---------------------------------------------------------------------------


def test_one_hot_likelihood_by_hand_and_its_messages():
    from hapnb.strategies.likelihood import one_hot_likelihood

    out = one_hot_likelihood([[0]])
    assert out.shape == (1, 1, 1)
    assert out.tolist() == [[[1.0]]]
    out = one_hot_likelihood([[1, 0], [2, 0]])
    assert out.shape == (2, 2, 3)  # poses x objects x clusters
    assert out[0].tolist() == [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    assert out[1].tolist() == [[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]
    with pytest.raises(ValueError, match=r"labels must be a non-empty 2-D table; got shape \(3,\)"):
        one_hot_likelihood([1, 2, 3])
    with pytest.raises(ValueError, match=r"non-empty 2-D table; got shape \(0, 2\)"):
        one_hot_likelihood(np.zeros((0, 2), dtype=int))
    with pytest.raises(
        ValueError,
        match=r"integer cluster ids; got dtype float64 "
        r"\(renumber them with hapnb.strategies.gains.encode_labels\)",
    ):
        one_hot_likelihood([[0.0, 1.0]])
    with pytest.raises(
        ValueError,
        match=r"cluster id -1 at object row 1, pose column 0 is negative: ids index the "
        r"observation axis \(renumber with hapnb.strategies.gains.encode_labels\)",
    ):
        one_hot_likelihood([[0, 0], [-1, 0]])


def test_one_hot_likelihood_size_limit_is_two_to_the_27_cells():
    from hapnb.strategies.likelihood import one_hot_likelihood

    # 1 pose x 2 objects x 2**26 clusters = 2**27 cells: allowed (np.zeros does not
    # touch the pages it does not write).
    out = one_hot_likelihood([[0], [2**26 - 1]])
    assert out.shape == (1, 2, 2**26)
    assert out[0, 1, 2**26 - 1] == 1.0
    del out
    with pytest.raises(
        ValueError,
        match=r"largest cluster id 67108864 would need a 1 x 2 x 67108865 likelihood array; "
        r"renumber the ids with hapnb.strategies.gains.encode_labels",
    ):
        one_hot_likelihood([[0], [2**26]])


# --- policies ------------------------------------------------------------------------------


def test_random_policy_stops_when_nothing_is_available():
    from hapnb.strategies.policies import RandomPolicy

    rng = np.random.default_rng(0)
    ident = _Candidates([True, True])
    assert RandomPolicy().choose(ident, np.zeros(3, dtype=bool), rng) is None
    assert RandomPolicy().choose(ident, np.array([False, True, False]), rng) == 1


def test_eig_policy_from_labels_passes_its_options_on():
    from hapnb.strategies.policies import EIGPolicy

    def cost(_last, action):
        return 1.0 + action

    policy = EIGPolicy.from_labels([[0, 0], [1, 1]], cost=cost)
    assert policy.cost is cost
    assert policy.likelihood is None
    # Both poses carry 1 bit; the cost 1 + a halves the second.
    assert policy.gains(_Candidates([True, True])) == pytest.approx([1.0, 0.5])


# --- references ----------------------------------------------------------------------------


def test_random_grasps_of_a_single_object_is_zero_grasps():
    from hapnb.strategies.references import expected_random_grasps, random_grasps_distribution

    assert random_grasps_distribution([[4, 2]]).tolist() == [[1.0, 0.0, 0.0]]
    assert expected_random_grasps([[4, 2]]) == [0.0]


def test_random_grasps_distribution_by_hand():
    from fractions import Fraction

    from hapnb.strategies.references import expected_random_grasps, random_grasps_distribution

    labels = [[0, 0], [0, 1], [1, 0]]
    # Object 0 needs both poses; 1 needs pose 1 (first with probability 1/2); 2 needs pose 0.
    assert random_grasps_distribution(labels).tolist() == [
        [0.0, 0.0, 1.0],
        [0.0, 0.5, 0.5],
        [0.0, 0.5, 0.5],
    ]
    exact = expected_random_grasps(labels, as_fraction=True)
    assert exact == [Fraction(2), Fraction(3, 2), Fraction(3, 2)]
    assert all(type(v) is Fraction for v in exact)
    floats = expected_random_grasps(labels)
    assert floats == [2.0, 1.5, 1.5]
    assert all(type(v) is float for v in floats)


def test_optimal_policy_ties_to_the_lowest_pose_and_counts_in_integers():
    from hapnb.strategies.references import optimal_policy

    # Either pose first costs 3 + 2 = 5 grasps: the tie goes to pose 0.
    opt = optimal_policy([[0, 0], [0, 1], [1, 0]])
    assert opt.first_pose == 0
    assert opt.total_grasps == 5
    assert opt.grasps.tolist() == [2, 2, 1]
    assert opt.grasps.dtype.kind == "i"
    assert opt.unresolved == ()
    # Every reachable set of two or more: {0, 1} splits at pose 1, {0, 2} at pose 0.
    assert opt.tree == {0b111: 0, 0b011: 1, 0b101: 0}
    single = optimal_policy([[3, 1]])
    assert single.total_grasps == 0
    assert single.mean_grasps == 0.0
    assert single.first_pose is None


def test_optimal_policy_lists_a_pair_of_equal_descriptions_as_unresolved():
    from hapnb.strategies.references import optimal_policy

    opt = optimal_policy([[0, 0], [0, 0], [1, 0]])
    assert opt.unresolved == (0, 1)
    assert opt.grasps.tolist() == [1, 1, 1]
    assert opt.total_grasps == 3


def test_optimal_policy_state_limit_counts_sets_of_two_or_more():
    from hapnb.strategies.references import optimal_policy

    # Two objects: only the full set is a state (singletons are not counted).
    assert optimal_policy([[0], [1]], max_states=1).total_grasps == 2
    # [[0, 0], [0, 1], [1, 0]] reaches the full set, {0, 1} and {0, 2}: 3 states.
    assert optimal_policy([[0, 0], [0, 1], [1, 0]], max_states=3).total_grasps == 5
    with pytest.raises(
        ValueError, match=r"more than 2 candidate sets .* or use fewer objects or poses"
    ):
        optimal_policy([[0, 0], [0, 1], [1, 0]], max_states=2)
    for bad in (0, True, 2.5, "10", None):
        with pytest.raises(
            (ValueError, TypeError), match=r"max_states must be an integer >= 1; got"
        ):
            optimal_policy([[0], [1]], max_states=bad)


def test_optimal_policy_as_a_policy_respects_the_available_poses():
    from hapnb.strategies.references import optimal_policy

    opt = optimal_policy([[0, 0], [0, 1], [1, 0]])
    rng = np.random.default_rng(0)
    ident = _Candidates([True, True, True])
    assert opt.choose(ident, np.array([True, True]), rng) == 0
    assert opt.choose(ident, np.array([False, True]), rng) is None
    assert opt.choose(_Candidates([True, True, False]), np.array([True, True]), rng) == 1
    assert opt.choose(_Candidates([True, False, False]), np.array([True, True]), rng) is None


# --- evaluation ----------------------------------------------------------------------------


def test_summarise_by_hand():
    from hapnb.strategies.evaluation import Trial, summarise
    from hapnb.strategies.loop import Run

    trials = [
        Trial(0, Run(0, 0, (1, 2)), grasps=2, attempts=1, gave_up=False, cost=1.5),
        Trial(1, Run(1, 0, (0,)), grasps=4, attempts=2, gave_up=False, cost=2.5),
        Trial(2, Run(2, None, (0, 1, 2), finished=False), grasps=3, attempts=1, gave_up=True),
    ]
    out = summarise(trials)
    z = 1.96
    p, n = 1 / 3, 3
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    sd = math.sqrt(((2 - 3) ** 2 + (4 - 3) ** 2 + 0) / 2)
    assert out == {
        "n": 3,
        "accuracy": pytest.approx(1 / 3),
        "acc_ci_low": pytest.approx(centre - half),
        "acc_ci_high": pytest.approx(centre + half),
        "misidentified": pytest.approx(1 / 3),
        "unidentified": pytest.approx(1 / 3),
        "mean_grasps": 3.0,
        "ci_low": pytest.approx(3 - z * sd / math.sqrt(3)),
        "ci_high": pytest.approx(3 + z * sd / math.sqrt(3)),
        "first_grasps": 2.0,
        "gave_up": 1,
        "mean_cost": pytest.approx(4 / 3),
        "trial_grasps": (2, 4, 3),
        "trial_cost": (1.5, 2.5, 0.0),
    }
    # With groups, answer 0 for truth 1 is correct when 0 and 1 are one group.
    grouped = summarise(trials, groups=[0, 0, 1])
    assert grouped["accuracy"] == pytest.approx(2 / 3)
    assert grouped["misidentified"] == 0.0


@pytest.mark.filterwarnings("ignore::RuntimeWarning")
def test_summarise_of_no_trials_is_not_a_number():
    from hapnb.strategies.evaluation import summarise

    out = summarise([])
    assert out["n"] == 0
    for key in ("accuracy", "misidentified", "unidentified", "mean_grasps", "first_grasps",
                "mean_cost"):  # fmt: skip
        assert math.isnan(out[key]), key
    assert out["gave_up"] == 0
    assert out["trial_grasps"] == ()
    assert out["trial_cost"] == ()


def test_random_grasps_distribution_first_column_is_one_grasp_by_hand():
    # Objects of [[0, 0], [0, 1], [1, 0]]: object 0 never after one grasp, objects 1 and 2
    # with probability 1/2 (the one separating pose first).
    from hapnb.strategies.references import random_grasps_distribution

    pmf = random_grasps_distribution(np.array([[0, 0], [0, 1], [1, 0]]))
    np.testing.assert_allclose(pmf[:, 0], [0.0, 0.0, 0.0])
    np.testing.assert_allclose(pmf[:, 1], [0.0, 0.5, 0.5])
    np.testing.assert_allclose(pmf[:, 2], [1.0, 0.5, 0.5])
    # A lone object is identified before any grasp: all its mass sits at 0 grasps.
    np.testing.assert_allclose(random_grasps_distribution(np.array([[0, 1]])), [[1.0, 0.0, 0.0]])


# --- Survivors of the full run of the default subset ------------------------------------------


def test_ranking_ties_within_the_tolerance_given_keep_index_order():
    from hapnb.strategies.ties import best_first, first_best_rows

    # 1 - 1e-6 and 1 are tied within 1e-3 (index order: 0 first), not within the default 1e-12.
    assert best_first([1.0 - 1e-6, 1.0, 0.5], tol=1e-3).tolist() == [0, 1, 2]
    assert best_first([1.0 - 1e-6, 1.0, 0.5]).tolist() == [1, 0, 2]
    assert first_best_rows([[1.0 - 1e-6, 1.0]], tol=1e-3).tolist() == [0]
    assert first_best_rows([[1.0 - 1e-6, 1.0]]).tolist() == [1]


def test_costs_after_reads_the_first_move_row_for_none_and_minus_one():
    from hapnb.strategies.policies import costs_after

    # Row 0 of a cost table is the first move; row k + 1 the moves after action k.
    table = np.array([[1.0, 1.0], [0.5, 2.0], [3.0, 0.25]])
    assert costs_after(table, None).tolist() == [1.0, 1.0]
    assert costs_after(table, -1).tolist() == [1.0, 1.0]
    assert costs_after(table, 1).tolist() == [3.0, 0.25]
    assert costs_after(table, [0, 1]).tolist() == [[0.5, 2.0], [3.0, 0.25]]


def test_variance_policy_never_chooses_an_unavailable_action():
    # Two candidates; action 0 tells them apart most (variance 1 against 0.25), but it is
    # not available: the policy must take action 1.
    expected = np.array([[[0.0], [0.0]], [[2.0], [1.0]]])
    policy = VariancePolicy(expected)
    got = policy.choose(
        _Candidates([True, True]), np.array([False, True]), np.random.default_rng(0)
    )
    assert got == 1


def test_start_at_passes_the_loops_generator_on():
    from hapnb.strategies.policies import RandomPolicy, StartAt

    available = np.ones(6, dtype=bool)
    ident = _Candidates([True, True])
    # After the fixed first action the wrapped random policy draws with the loop's generator:
    # the same draws as RandomPolicy with a generator in the same state.
    policy = StartAt(RandomPolicy(), first=2)
    rng = np.random.default_rng(5)
    got = [policy.choose(ident, available, rng) for _ in range(4)]
    ref = np.random.default_rng(5)
    want = [2] + [int(ref.choice(np.arange(6))) for _ in range(3)]
    assert got == want


def test_observing_passes_a_reading_vector_on_whole():
    from hapnb.strategies.identifiers import Observing

    class Record:
        def update(self, action, observation):
            self.seen = (action, observation)

    inner = Record()
    Observing(inner, np.array([[0.5, 1.5], [2.0, 3.0]])).update(1, 1)
    assert inner.seen[0] == 1
    assert np.asarray(inner.seen[1]).tolist() == [2.0, 3.0]
    # A 1-D lookup gives a Python int (a code).
    Observing(inner, np.array([4, 7])).update(0, 1)
    assert inner.seen == (0, 7)
    assert type(inner.seen[1]) is int


def test_select_smoothing_warns_at_the_grid_end_only():
    import warnings

    from hapnb.strategies.likelihood import select_smoothing

    # Six repeats spread evenly over three neighbouring clusters: the widest kernel fits
    # the left-out repeats best, the grid's end.
    obs = np.array([[[0, 1, 2, 0, 1, 2]]])
    centres = [[0.0], [1.0], [2.0]]
    with pytest.warns(UserWarning, match="widen the grid"):
        best = select_smoothing(obs, centres, bandwidths=(0.0, 10.0))
    assert best.bandwidth == 10.0
    # One bandwidth leaves nothing to choose: no warning.
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert select_smoothing(obs, centres, bandwidths=(10.0,)).bandwidth == 10.0


def test_leave_one_out_names_its_two_repeats():
    from hapnb.strategies.likelihood import leave_one_out_log_likelihood

    with pytest.raises(
        ValueError, match=r"^leave-one-out needs at least 2 repeats per \(object, pose\)$"
    ):
        leave_one_out_log_likelihood(np.array([[[0]]]), 2, 0.5)
