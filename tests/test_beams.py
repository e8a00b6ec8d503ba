from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest
from synthetic_beams import beam_problem

from hapnb.beams.dataset import (
    build_beam_dataset,
    collected_aoas,
    rotational_period,
    wrap_angle,
)
from hapnb.beams.forest import held_out_votes, train_forest, tree_votes
from hapnb.beams.method import (
    BeamProblem,
    identify_beam,
    table2_outcome,
    threshold_sweep,
    trace,
)
from hapnb.sim import Noise, load_catalogue
from hapnb.strategies.policies import VariancePolicy


@pytest.fixture(scope="module")
def exact():
    data = build_beam_dataset(Noise(), seed=0)
    forest, train, test = train_forest(data, seed=0)
    return data, forest, train, test


def _information(periods, expected, candidates):
    """I_a (eqs. 1-3) of every AoA shift from the start, over candidate (beam, AoA index) pairs."""
    problem = beam_problem(periods, expected)
    mask = np.zeros(len(problem.labels), dtype=bool)
    mask[[b * 36 + a for b, a in candidates]] = True
    return VariancePolicy(problem.expected, cyclic=True).information(
        SimpleNamespace(candidates=lambda: mask)
    )


def test_information_by_hand():
    # 2 beams x 36 AoAs x 2 sensors; candidates (beam 0, AoA 0) and (beam 1, AoA 0).
    expected = np.zeros((2, 36, 2))
    expected[0, 1] = [1.0, 2.0]  # at a shift of 10 degrees the two candidates read
    expected[1, 1] = [3.0, 2.0]  # [1, 2] and [3, 2]: variances 1 and 0, I = 1
    expected[0, 5] = [0.0, 0.0]
    expected[1, 5] = [0.0, 6.0]  # shift 50: variances 0 and 9, I = 9
    info = _information({"A": 360, "B": 360}, expected, [(0, 0), (1, 0)])
    assert info.shape == (36,)  # shifts 0, 10, ..., 350 degrees
    assert info[1] == pytest.approx(1.0)
    assert info[5] == pytest.approx(9.0)
    assert int(np.argmax(info)) == 5
    # Three candidates, one sensor: readings 0, 3, 6 -> population variance 6.
    expected = np.zeros((3, 36, 1))
    expected[:, 2, 0] = [0.0, 3.0, 6.0]
    periods = {"A": 360, "B": 360, "C": 360}
    assert _information(periods, expected, [(0, 0), (1, 0), (2, 0)])[2] == pytest.approx(6.0)


def _votes(problem, table):
    """Held-out votes (class x class): ``table[label]`` = {label: share} of that class's glance."""
    votes = np.zeros((len(problem.labels), len(problem.labels)))
    for shown, shares in table.items():
        for label, share in shares.items():
            votes[problem.labels.index(shown), problem.labels.index(label)] = share
    return votes


def test_chosen_shift_is_the_most_informative():
    expected = np.zeros((2, 36, 1))
    expected[1, 3, 0] = 5.0  # only a shift of 30 degrees tells A@-170 from B@-170
    problem = beam_problem({"A": 360, "B": 360}, expected)
    votes = _votes(
        problem,
        {
            "B@-170": {"A@-170": 0.5, "B@-170": 0.5},
            "B@-140": {"B@-140": 1.0},
        },
    )
    r = identify_beam(problem, votes, "B", -170, 0.15)
    glances = trace(problem, votes, r, 0.15)
    assert glances.shifts == [30]
    assert glances.aoas == [-170, -140]
    assert table2_outcome(r, problem.groups) == "identified"
    assert glances.answer == ["B@-140"]


def test_symmetric_repeats_stop_and_votes_below_tau_fail():
    problem = beam_problem({"S": 90}, np.zeros((1, 36, 1)))
    r = identify_beam(
        problem, _votes(problem, {"S@0": {"S@0": 0.4, "S@90": 0.4, "S@10": 0.2}}), "S", 0, 0.3
    )
    assert r.grasps == 1
    assert table2_outcome(r, problem.groups) == "identified"
    votes = _votes(problem, {"S@0": {"S@0": 0.4, "S@90": 0.4, "S@10": 0.2}})
    assert sorted(trace(problem, votes, r, 0.3).answer) == ["S@0", "S@90"]
    votes = _votes(problem, {"S@0": {"S@0": 0.3, "S@90": 0.3, "S@10": 0.4}})
    r = identify_beam(problem, votes, "S", 0, 0.5)
    assert table2_outcome(r, problem.groups) == "all_below"
    assert r.answer is None
    assert r.finished


def test_candidates_carry_over_the_rotation():
    expected = np.zeros((1, 36, 1))
    # Only A@10 reads anything: shifts of 10 (A@0 -> A@10) and 350 (A@20 -> A@10) are
    # equally informative, every other shift tells nothing.
    expected[0, 18, 0] = 1.0
    problem = beam_problem({"A": 360}, expected)
    votes = _votes(
        problem,
        {
            "A@0": {"A@0": 0.5, "A@20": 0.5},  # first glance: A@0 or A@20
            # after the +10 shift: votes for A@10 and A@40; only A@10 is a shifted candidate
            "A@10": {"A@10": 0.5, "A@40": 0.5},
        },
    )
    r = identify_beam(problem, votes, "A", 0, 0.15)
    glances = trace(problem, votes, r, 0.15)
    assert glances.information[0][0] == pytest.approx(0.25)
    assert glances.information[0][34] == pytest.approx(0.25)
    assert glances.shifts == [10]  # a tie: the smallest shift
    assert glances.candidates == [["A@0", "A@20"], ["A@10"]]
    assert table2_outcome(r, problem.groups) == "identified"


def test_the_method_never_glances_twice_at_the_current_aoa():
    # Two candidates that only the current AoA would tell apart (by construction of
    # `expected`): the policy must not choose it again (the beam paper excludes it).
    expected = np.zeros((2, 36, 1))
    expected[0, 0, 0], expected[1, 0, 0] = 0.0, 9.0  # both at -170: differ only there
    expected[1, 5, 0] = 1.0  # and a little at -120
    problem = beam_problem({"A": 360, "B": 360}, expected)
    votes = _votes(problem, {"A@-170": {"A@-170": 0.5, "B@-170": 0.5}})
    r = identify_beam(problem, votes, "A", -170, 0.15, max_glances=2)
    assert r.actions == (0, 5)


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
    problem = BeamProblem.from_dataset(data)
    votes = held_out_votes(forest, data, test)
    table, runs = threshold_sweep(problem, votes, taus=[0.10], progress=False)
    failed = [r for r in runs[0.10] if table2_outcome(r, problem.groups) != "identified"]
    print(f"zero noise, tau 10%: {len(failed)} of 324 starts not identified")
    assert all(_has_twin(data, problem.beam_of(r.truth), problem.aoa_of(r.truth)) for r in failed)
    # No vote above tau at the first glance only where at least 1 / tau labels read exactly
    # alike: a tree fitted to exact data cannot split identical readings, so it votes for one
    # of their k labels and one of them gets at least 1 / k of the votes.
    flat = data.expected.reshape(-1, data.expected.shape[-1])
    below = np.flatnonzero((votes > 0.10).sum(axis=1) == 0)
    alike = [int((np.abs(flat - flat[h]).max(axis=1) <= 1e-9).sum()) for h in below]
    print(f"starts with no vote above 10%: {len(below)}, each reading like {set(alike)} labels")
    assert table.iloc[0]["all_below"] == len(below)
    assert all(k >= 10 for k in alike)


def test_table2_counts_each_start_by_its_own_run(exact):
    # Each column of Table II recounted by hand from the runs, start by start.
    data, forest, _, test = exact
    problem = BeamProblem.from_dataset(data)
    votes = held_out_votes(forest, data, test)
    table, runs = threshold_sweep(problem, votes, taus=[0.15, 0.30], progress=False)
    for row, tau in zip(table.itertuples(), [0.15, 0.30], strict=True):
        kinds = [table2_outcome(r, problem.groups) for r in runs[tau]]
        one = sum(
            k == "identified" and r.grasps == 1 for k, r in zip(kinds, runs[tau], strict=True)
        )
        assert row.glances_1 == one
        assert row.misidentified == kinds.count("misidentified")
        # A start is identified in one glance exactly when the first glance's votes above
        # tau all name the true start's answer group.
        for h in range(0, 324, 37):
            above = np.flatnonzero(votes[h] > tau)
            alone = above.size > 0 and np.unique(problem.groups[above]).size == 1
            if alone:
                assert runs[tau][h].grasps == 1
                correct = problem.groups[above[0]] == problem.groups[h]
                assert kinds[h] == ("identified" if correct else "misidentified")


def test_unknown_glance_is_named(exact):
    data, forest, _, test = exact
    with pytest.raises(ValueError, match="has 0 test grasps"):
        held_out_votes(forest, data, test.iloc[1:])


def test_table2_and_the_comparison_run_the_same_method_start_by_start(exact):
    # The comparison's "variance + votes" pair, given a glance bank holding exactly the
    # held-out grasp of each class, must take the same glances and reach the same answer
    # as Table II, for every one of the 324 starts.
    from hapnb.beams.comparison import BeamSetup, _strategy, bank_measure
    from hapnb.strategies.loop import run

    data, forest, _, test = exact
    problem = BeamProblem.from_dataset(data)
    votes = held_out_votes(forest, data, test)
    _, runs = threshold_sweep(problem, votes, taus=[0.15], progress=False)
    n = len(problem.labels)
    setup = BeamSetup("held-out", problem, np.arange(n), votes, None, None, None, None)
    setup.rows_of_class = [np.array([c]) for c in range(n)]
    identifier, policy = _strategy("variance", "votes", setup, 0.15)
    rng = np.random.default_rng(0)
    same = 0
    for h in range(n):
        r = run(identifier, policy, bank_measure(setup, rng), h, rng, n_actions=36, budget=10)
        assert r.actions == runs[0.15][h].actions, f"start {problem.labels[h]}"
        assert r.answer == runs[0.15][h].answer
        same += 1
    assert same == 324
