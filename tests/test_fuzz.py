"""A property-based fuzz of every public entry point of the strategy core and the beam method.

For each entry point, hypothesis generates valid arguments (integers of Python's and
numpy's kinds alike) and checks that the result is sensible (a property that holds for
every valid input: an answer that is the truth or none under exact measurements, rows
that sum to 1, grasps within the budget, the optimum no worse than any policy). Then it
replaces one argument with a generated bad value (of the wrong kind, outside its domain,
or of a shape that disagrees with the others) and checks the contract: a ``ValueError`` or
``TypeError`` whose message names the argument, raised before any work (no measurement
made). Every case is counted in :data:`COUNTS`:

* ``valid`` / ``invalid``: cases run;
* ``raw``: another exception, or a message that does not name the argument;
* ``silent``: a bad value accepted, or a valid one giving a result that is not sensible;
* ``late``: the refusal came after a measurement was made.

Any break fails the test it occurs in; ``test_fuzz_counts`` checks the totals when the
whole module runs (``pytest tests/test_fuzz.py -s`` prints them).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

COUNTS: Counter[str] = Counter()
FUZZ = settings(
    max_examples=60,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)

#: Bad values of an integer argument that must be >= 1 (a count, a budget).
BAD_COUNTS = [0, -1, -7, 2.5, 3.0, "3", None, True, float("nan"), [2], np.float64(2.0)]
#: Bad values of a probability-like argument in (0, 1).
BAD_LEVELS = [0.0, 1.0, 1.5, -0.2, float("nan"), float("inf"), "high", None, [0.5]]
#: Bad values of a generator argument.
BAD_RNGS = [42, None, "seed", np.random.RandomState(0), np.int64(3)]


def integers(lo: int, hi: int) -> st.SearchStrategy[Any]:
    """An integer in [lo, hi] as a Python int or one of numpy's integer kinds."""
    kinds = st.sampled_from([int, np.int64, np.int32, np.intp])
    return st.builds(lambda k, v: k(v), kinds, st.integers(lo, hi))


def label_tables(max_objects: int = 6, max_poses: int = 4) -> st.SearchStrategy[np.ndarray]:
    """Label tables of 2..max_objects objects, 1..max_poses poses, 1..3 clusters per pose."""
    return st.builds(
        lambda seed, n, m, k: np.random.default_rng(seed).integers(0, k, size=(n, m)),
        st.integers(0, 2**16),
        st.integers(2, max_objects),
        st.integers(1, max_poses),
        st.integers(1, 3),
    )


def likelihoods(n_actions: int = 3, n_hyp: int = 4, n_obs: int = 3) -> st.SearchStrategy[Any]:
    """Random measurement models: Dirichlet rows, each (action, hypothesis) summing to 1."""
    return st.builds(
        lambda seed: np.random.default_rng(seed).dirichlet(np.ones(n_obs), (n_actions, n_hyp)),
        st.integers(0, 2**16),
    )


class Measure:
    """Exact measurements on a label table that count the measurements made."""

    def __init__(self, labels: np.ndarray) -> None:
        self.labels = np.asarray(labels)
        self.calls = 0

    def __call__(self, truth: int, action: int) -> int:
        self.calls += 1
        return int(self.labels[truth, action])


def valid(ok: bool, what: str) -> None:
    """Count a valid case; a result that is not sensible is a silent break."""
    COUNTS["valid"] += 1
    if not ok:
        COUNTS["silent"] += 1
        raise AssertionError(f"valid input, result not sensible: {what}")


def refused(call: Callable[[], Any], name: str, measure: Measure | None = None) -> None:
    """Count an invalid case: it must raise ValueError/TypeError naming ``name``, early."""
    COUNTS["invalid"] += 1
    try:
        call()
    except (ValueError, TypeError) as err:
        if name.lower() not in str(err).lower():
            COUNTS["raw"] += 1
            raise AssertionError(f"{type(err).__name__} does not name {name!r}: {err}") from err
        if measure is not None and measure.calls:
            COUNTS["late"] += 1
            raise AssertionError(f"{name} refused after {measure.calls} measurements") from err
        return
    except Exception as err:
        COUNTS["raw"] += 1
        raise AssertionError(f"raw {type(err).__name__} for bad {name}: {err}") from err
    COUNTS["silent"] += 1
    raise AssertionError(f"bad {name} accepted")


# --- The loop and the evaluator -------------------------------------------------------------


@FUZZ
@given(labels=label_tables(), data=st.data())
def test_run_and_evaluate(labels, data):
    from hapnb.strategies.evaluation import evaluate
    from hapnb.strategies.identifiers import EliminationIdentifier
    from hapnb.strategies.loop import run
    from hapnb.strategies.policies import IGPolicy, RandomPolicy

    n, m = labels.shape
    truth = data.draw(integers(0, n - 1))
    budget = data.draw(integers(1, m + 2))
    policy = data.draw(st.sampled_from([RandomPolicy(), IGPolicy(labels)]))
    measure = Measure(labels)
    args = {"n_actions": m, "budget": budget}
    r = run(EliminationIdentifier(labels), policy, measure, truth, np.random.default_rng(0), **args)
    # Exact measurements never eliminate the truth: the answer is the truth or none.
    valid(r.grasps <= min(budget, m) and r.answer in (None, truth), f"{r}")
    n_trials = data.draw(integers(1, 3))
    trials = evaluate(
        EliminationIdentifier(labels),
        policy,
        measure,
        range(n),
        np.random.default_rng(0),
        n_trials=n_trials,
        **args,
    )
    valid(len(trials) == n * n_trials and all(t.grasps <= budget for t in trials), "evaluate")

    bad = data.draw(st.sampled_from(["n_actions", "budget", "rng", "measure", "n_trials"]))
    measure = Measure(labels)
    kw: dict[str, Any] = {"n_actions": m, "budget": budget, "rng": np.random.default_rng(0)}
    if bad in ("n_actions", "budget"):
        kw[bad] = data.draw(st.sampled_from(BAD_COUNTS))
    elif bad == "rng":
        kw["rng"] = data.draw(st.sampled_from(BAD_RNGS))
    callee: Any = data.draw(st.sampled_from([5, None, "measure"])) if bad == "measure" else measure
    rng = kw.pop("rng")
    ident = EliminationIdentifier(labels)
    if bad == "n_trials":
        n_bad = data.draw(st.sampled_from(BAD_COUNTS))
        refused(
            lambda: evaluate(ident, policy, measure, [truth], rng, n_trials=n_bad, **kw),
            "n_trials",
            measure,
        )
    else:
        refused(lambda: run(ident, policy, callee, truth, rng, **kw), bad, measure)
        refused(lambda: evaluate(ident, policy, callee, [truth], rng, **kw), bad, measure)


@FUZZ
@given(labels=label_tables(), data=st.data())
def test_xia_procedures(labels, data):
    from hapnb.strategies.evaluation import accuracy_evaluation, identify
    from hapnb.strategies.policies import IGPolicy

    n, m = labels.shape
    truth = data.draw(integers(0, n - 1))
    r = identify(labels, truth, Measure(labels), IGPolicy(labels), np.random.default_rng(0))
    valid(r.answer in (None, truth) and r.grasps <= m, f"{r}")
    table = accuracy_evaluation(
        labels,
        Measure(labels),
        IGPolicy(labels),
        data.draw(integers(1, 2)),
        np.random.default_rng(0),
    )
    shares = table[["correct", "misidentified", "unidentified"]].sum(axis=1)
    valid(len(table) == n and np.allclose(shares, 1.0) and (table["misidentified"] == 0).all(), "")

    bad = data.draw(st.sampled_from(["truth", "max_grasps", "rng", "n_trials", "objects"]))
    measure = Measure(labels)
    rng: Any = np.random.default_rng(0)
    if bad == "truth":
        t_bad = data.draw(st.sampled_from([n, -1, n + 5, 0.5, "0", None, True]))
        refused(lambda: identify(labels, t_bad, measure, IGPolicy(labels), rng), "truth", measure)
    elif bad == "max_grasps":
        g_bad = data.draw(st.sampled_from([b for b in BAD_COUNTS if b is not None]))  # None: all
        refused(
            lambda: identify(labels, truth, measure, IGPolicy(labels), rng, max_grasps=g_bad),
            "max_grasps",
            measure,
        )
    elif bad == "rng":
        rng = data.draw(st.sampled_from(BAD_RNGS))
        refused(lambda: identify(labels, truth, measure, IGPolicy(labels), rng), "rng", measure)
    elif bad == "n_trials":
        k = data.draw(st.sampled_from(BAD_COUNTS))
        refused(
            lambda: accuracy_evaluation(labels, measure, IGPolicy(labels), k, rng),
            "n_trials",
            measure,
        )
    else:
        o_bad = data.draw(st.sampled_from([[n], [-1], [0.5], ["a"]]))
        refused(
            lambda: accuracy_evaluation(labels, measure, IGPolicy(labels), 1, rng, objects=o_bad),
            "object",
            measure,
        )


# --- Identifiers and likelihoods --------------------------------------------------------------


@FUZZ
@given(lik=likelihoods(), data=st.data())
def test_bayes_identifier(lik, data):
    from hapnb.strategies.identifiers import BayesIdentifier

    confidence = data.draw(st.floats(0.01, 0.99))
    ident = BayesIdentifier(lik, confidence=confidence)
    for action, obs in data.draw(st.lists(st.tuples(integers(0, 2), integers(0, 2)), max_size=4)):
        ident.update(action, obs)
    belief = ident.belief()
    answer = ident.answer()
    valid(
        np.isclose(belief.sum(), 1.0)
        and (belief >= 0).all()
        and (answer is None) != ident.finished()
        and (answer is None or belief[answer] >= confidence),
        f"{belief}",
    )

    bad = data.draw(st.sampled_from(["confidence", "likelihood", "groups", "observation"]))
    if bad == "confidence":
        c_bad = data.draw(st.sampled_from(BAD_LEVELS))
        refused(lambda: BayesIdentifier(lik, confidence=c_bad), "confidence")
    elif bad == "likelihood":
        scale = data.draw(st.sampled_from([0.2, 1.8, -1.0, np.nan]))
        lik_bad = lik.copy()
        lik_bad[data.draw(integers(0, 2)), data.draw(integers(0, 3))] *= scale
        shape_bad = data.draw(st.sampled_from([lik_bad, lik[0], lik[None], "lik"]))
        refused(lambda: BayesIdentifier(shape_bad), "likelihood")
    elif bad == "groups":
        g_bad = data.draw(st.sampled_from([np.arange(3), np.arange(5), np.zeros(4) + 0.5]))
        refused(lambda: BayesIdentifier(lik, groups=g_bad), "groups")
    else:
        o_bad = data.draw(st.sampled_from([3, 7, -1, 2**40]))
        refused(lambda: BayesIdentifier(lik).update(0, o_bad), "observation")


@FUZZ
@given(data=st.data())
def test_learnt_likelihoods(data):
    from hapnb.strategies.likelihood import kernel_spread, learn_likelihood

    k = data.draw(integers(1, 4))
    seed = data.draw(st.integers(0, 2**16))
    obs = np.random.default_rng(seed).integers(0, k, size=(3, 2, data.draw(st.integers(1, 4))))
    alpha = data.draw(st.floats(0.01, 5.0))
    lik = learn_likelihood(obs, k, alpha)
    valid(lik.shape == (2, 3, k) and np.allclose(lik.sum(axis=2), 1) and (lik > 0).all(), "")
    centres = np.random.default_rng(seed).random((3, 2)) * 10
    spread = kernel_spread(centres, data.draw(st.floats(0.0, 3.0)))
    valid(np.allclose(spread.sum(axis=1), 1) and (spread >= 0).all(), f"{spread}")

    bad = data.draw(st.sampled_from(["alpha", "n_clusters", "observations", "bandwidth"]))
    if bad == "alpha":
        a_bad = data.draw(st.sampled_from([-0.5, -1e-9, float("nan"), float("inf"), "x", None]))
        refused(lambda: learn_likelihood(obs, k, a_bad), "alpha")
    elif bad == "n_clusters":
        k_bad = data.draw(st.sampled_from([*BAD_COUNTS, int(obs.max())]))
        refused(
            lambda: learn_likelihood(obs, k_bad, alpha),
            "n_clusters" if k_bad != int(obs.max()) or k_bad < 1 else "observations",
        )
    elif bad == "observations":
        o_bad = data.draw(st.sampled_from([obs[0], obs + 0.5, obs - 1 - obs.max(), obs + k]))
        refused(lambda: learn_likelihood(o_bad, k, alpha), "observations")
    else:
        b_bad = data.draw(st.sampled_from([-1.0, float("nan"), "wide", None]))
        refused(lambda: kernel_spread(centres, b_bad), "bandwidth")


# --- Policies and planners ------------------------------------------------------------------


@FUZZ
@given(lik=likelihoods(), data=st.data())
def test_likelihood_policies(lik, data):
    from hapnb.strategies.identifiers import BayesIdentifier
    from hapnb.strategies.planning import ExpectedRolloutPolicy, SampledRolloutPolicy
    from hapnb.strategies.policies import EIGPolicy, StartAt

    available = np.array(data.draw(st.lists(st.booleans(), min_size=3, max_size=3)))
    ident = BayesIdentifier(lik)
    kind = data.draw(st.sampled_from(["eig", "sampled", "summed", "start"]))
    policy: Any = {
        "eig": lambda: EIGPolicy(lik),
        "sampled": lambda: SampledRolloutPolicy(
            lik, n_samples=data.draw(integers(1, 4)), horizon=data.draw(integers(1, 3))
        ),
        "summed": lambda: ExpectedRolloutPolicy(lik, mass=data.draw(st.floats(0.1, 1.0))),
        "start": lambda: StartAt(EIGPolicy(lik), first=data.draw(integers(0, 2))),
    }[kind]()
    policy.reset()
    choice = policy.choose(ident, available, np.random.default_rng(0))
    valid(choice is None or (kind == "start") or bool(available[choice]), f"{kind}: {choice}")

    bad = data.draw(
        st.sampled_from(
            [
                *("likelihood", "cost", "confidence", "horizon", "n_samples", "n_candidates"),
                *("prune", "seed", "mass", "first", "available"),
            ]
        )
    )
    if bad == "likelihood":
        refused(lambda: EIGPolicy(lik * data.draw(st.sampled_from([0.2, 1.8]))), "likelihood")
    elif bad == "cost":
        c = data.draw(st.sampled_from([-1.0, 0.0, float("nan"), float("inf")]))
        refused(lambda: EIGPolicy(lik, cost=lambda _p, _a: c), "cost")
    elif bad == "confidence":
        level = data.draw(st.sampled_from(BAD_LEVELS))
        refused(lambda: SampledRolloutPolicy(lik, confidence=level), "confidence")
    elif bad in ("horizon", "n_samples", "n_candidates"):
        v = data.draw(st.sampled_from(BAD_COUNTS))
        refused(lambda: SampledRolloutPolicy(lik, **{bad: v}), bad)
    elif bad == "prune":
        p_bad = data.draw(st.sampled_from([1.0, 1.5, -0.1, float("nan"), "x"]))
        refused(lambda: SampledRolloutPolicy(lik, prune=p_bad), "prune")
    elif bad == "seed":
        s_bad = data.draw(st.sampled_from([-1, 0.5, "0", None]))
        refused(lambda: SampledRolloutPolicy(lik, seed=s_bad), "seed")
    elif bad == "mass":
        m_bad = data.draw(st.sampled_from([0.0, 1.5, -1.0, float("nan"), "most"]))
        refused(lambda: ExpectedRolloutPolicy(lik, mass=m_bad), "mass")
    elif bad == "first":
        f_bad = data.draw(st.sampled_from([-1, 1.5, "0", None, True]))
        refused(lambda: StartAt(EIGPolicy(lik), first=f_bad), "first")
    else:
        a_bad = np.ones(data.draw(st.sampled_from([2, 4, 7])), dtype=bool)
        refused(lambda: EIGPolicy(lik).choose(ident, a_bad, np.random.default_rng(0)), "available")


@FUZZ
@given(labels=label_tables(max_objects=7), data=st.data())
def test_label_planners_and_references(labels, data):
    from hapnb.strategies.optimum_gap import exact_grasps
    from hapnb.strategies.planning import ExactPolicy, RolloutPolicy
    from hapnb.strategies.references import expected_random_grasps, optimal_policy

    depth = data.draw(integers(1, 2))
    rollout = RolloutPolicy(labels, depth=depth)
    best = optimal_policy(labels, max_states=data.draw(integers(200, 10_000)))
    exact = exact_grasps(labels, ExactPolicy(labels, max_states=data.draw(integers(1, 500))))
    random = expected_random_grasps(labels)
    m = labels.shape[1]
    valid(
        best.mean_grasps <= rollout.mean_grasps + 1e-12 <= rollout.base_mean_grasps + 2e-12
        and best.mean_grasps <= float(np.mean(random)) + 1e-12
        and all(0 <= g <= m for g in random)
        and exact.mean() <= rollout.mean_grasps + 1e-12,
        f"optimum {best.mean_grasps}, rollout {rollout.mean_grasps}, random {random}",
    )

    bad = data.draw(st.sampled_from(["depth", "max_states", "exact max_states", "labels"]))
    if bad == "depth":
        d = data.draw(st.sampled_from(BAD_COUNTS))
        refused(lambda: RolloutPolicy(labels, depth=d), "depth")
    elif bad == "max_states":
        s = data.draw(st.sampled_from(BAD_COUNTS))
        refused(lambda: optimal_policy(labels, max_states=s), "max_states")
    elif bad == "exact max_states":
        s = data.draw(st.sampled_from(BAD_COUNTS))
        refused(lambda: ExactPolicy(labels, max_states=s), "max_states")
    else:
        missing = labels.astype(float)
        missing[-1, -1] = np.nan
        table = data.draw(st.sampled_from([labels[0], labels[:0], missing]))
        call = data.draw(st.sampled_from([optimal_policy, expected_random_grasps, RolloutPolicy]))
        refused(lambda: call(table), "label")


@FUZZ
@given(labels=label_tables(), data=st.data())
def test_gains_and_ties(labels, data):
    from hapnb.strategies.gains import (
        choose_pose_ig,
        expected_information_gain_exact,
        information_gain,
        pose_gain_summary,
    )
    from hapnb.strategies.ties import first_best

    n, m = labels.shape
    gains = information_gain(labels)
    mig, aig = pose_gain_summary(labels)
    top = -(1 / n) * np.log2(1 / n) - (1 - 1 / n) * np.log2(1 - 1 / n)
    pose = choose_pose_ig(labels)
    belief = np.random.default_rng(0).dirichlet(np.ones(n))
    eig = expected_information_gain_exact(belief, labels)
    valid(
        (gains >= -1e-12).all()
        and (gains <= top + 1e-12).all()
        and np.allclose(mig, gains.min(axis=0))
        and np.allclose(aig, gains.mean(axis=0))
        and (pose is None or mig[pose] == mig.max())
        and (eig >= -1e-12).all()
        and (eig <= np.log2(n) + 1e-9).all(),
        f"{gains}",
    )
    scores = np.asarray(data.draw(st.lists(st.floats(-5, 5), min_size=1, max_size=5)))
    i = first_best(scores)
    valid(i is not None and scores[i] >= scores.max() - 1e-12, f"{scores} -> {i}")

    bad = data.draw(st.sampled_from(["candidates", "available", "belief", "order"]))
    if bad == "candidates":
        c = data.draw(st.sampled_from([[n], [-1], [0, 0], [0.5], np.ones(n + 1, bool), []]))
        refused(lambda: information_gain(labels, c), "candidate")
    elif bad == "available":
        refused(lambda: choose_pose_ig(labels, None, np.ones(m + 1, bool)), "available")
    elif bad == "belief":
        refused(lambda: expected_information_gain_exact(np.ones(n + 1) / (n + 1), labels), "belief")
    else:
        refused(lambda: first_best(scores, order=np.arange(scores.size + 1)), "order")


# --- The beam method ------------------------------------------------------------------------


def _problem(seed: int) -> Any:
    from hapnb.beams.method import BeamProblem

    n = 72
    h = np.arange(n)
    return BeamProblem(
        ["A", "B"],
        [f"{b}@{a}" for b in "AB" for a in range(-170, 190, 10)],
        h,
        (h[:, None] // 36) * 36 + (h[:, None] + np.arange(36)) % 36,
        np.random.default_rng(seed).random((n, 36, 2)),
    )


@settings(FUZZ, max_examples=25)
@given(seed=st.integers(0, 2**16), data=st.data())
def test_beam_method(seed, data):
    from hapnb.beams.method import VotesIdentifier, identify_beam, table2_outcome

    problem = _problem(seed)
    votes = np.random.default_rng(seed).dirichlet(np.ones(72) * 0.05, 72)
    tau = data.draw(st.floats(0.0, 0.99))
    start = data.draw(st.sampled_from([-170, -90, 0, 10, 180, 350, -350]))
    budget = data.draw(integers(1, 6))
    r = identify_beam(problem, votes, "B", start, tau, max_glances=budget)
    kind = table2_outcome(r, problem.groups)
    valid(
        r.grasps <= budget
        and kind in ("identified", "misidentified", "all_below", "unresolved")
        and (kind != "identified" or problem.groups[r.answer] == problem.groups[r.truth]),
        f"{r}",
    )

    bad = data.draw(st.sampled_from(["tau", "start_aoa", "max_glances", "votes", "groups"]))
    if bad == "tau":
        t_bad = data.draw(st.sampled_from([1.5, -0.2, float("nan"), "0.15", None]))
        refused(lambda: identify_beam(problem, votes, "B", 0, t_bad), "tau")
    elif bad == "start_aoa":
        a_bad = data.draw(st.sampled_from([5, 0.5, -175, float("nan"), "0", None]))
        refused(lambda: identify_beam(problem, votes, "B", a_bad, tau), "start_aoa")
    elif bad == "max_glances":
        g_bad = data.draw(st.sampled_from(BAD_COUNTS))
        refused(
            lambda: identify_beam(problem, votes, "B", 0, tau, max_glances=g_bad), "max_glances"
        )
    elif bad == "votes":
        v_bad = data.draw(st.sampled_from([votes[:36], votes[:, :36], votes[0]]))
        refused(lambda: identify_beam(problem, v_bad, "B", 0, tau), "votes")
    else:
        g = data.draw(st.sampled_from([np.arange(36), np.arange(73)]))
        refused(lambda: VotesIdentifier(votes, g, tau), "groups")


# --- The reading-vector identifier, its EIG and the reliability tables ------------------------


@settings(FUZZ, max_examples=30)
@given(
    seed=st.integers(0, 2**16),
    n_classes=st.integers(2, 4),
    n_features=st.integers(1, 3),
    per_class=st.integers(4, 8),
    data=st.data(),
)
def test_reading_identifier(seed, n_classes, n_features, per_class, data):
    from hapnb.strategies.reading_identifier import (
        ReadingEIGPolicy,
        ReadingGain,
        ReadingIdentifier,
    )
    from hapnb.strategies.reading_likelihood import Candidate, fit_reading_likelihood
    from hapnb.strategies.reliability import reliability_table, stopped_at

    rng = np.random.default_rng(seed)
    centres = 20.0 * rng.normal(size=(n_classes, n_features))  # far apart against spread 1
    y = np.repeat(np.arange(n_classes), per_class)
    x = centres[y] + rng.normal(size=(y.size, n_features))
    family = data.draw(st.sampled_from([Candidate("gaussian"), Candidate("kernel", 0.5)]))
    model, _ = fit_reading_likelihood(x, y, candidates=[family])
    # One action; hypothesis h shows class h.
    class_of = np.arange(n_classes)[:, None]
    truth = data.draw(integers(0, n_classes - 1))
    ident = ReadingIdentifier(model, class_of)
    ident.update(data.draw(integers(0, 0)), centres[truth])
    belief = ident.belief()
    gain, error = ReadingGain(model, class_of, n_samples=8).gains(np.full(n_classes, 1 / n_classes))
    valid(
        np.isclose(belief.sum(), 1.0)
        and int(np.argmax(belief)) == truth
        and gain.shape == error.shape == (1,)
        and gain[0] <= np.log(n_classes) + error[0] + 1e-9
        and gain[0] >= -error[0] - 1e-9,
        f"belief {belief}, truth {truth}, gain {gain} +- {error}",
    )
    stated = data.draw(st.lists(st.floats(0, 1), min_size=1, max_size=6))
    table = reliability_table(stated, [True] * len(stated))
    valid(int(table["n"].sum()) == len(stated), f"{table}")

    bad = data.draw(
        st.sampled_from(
            [
                "readings",
                "classes",
                "n_folds",
                "observation",
                "action",
                "belief",
                "n_samples",
                "gain",
                "level",
                "stated",
            ]
        )
    )
    if bad == "readings":
        r_bad = data.draw(
            st.sampled_from(
                [
                    x[:, 0, None, None],
                    "x",
                    x[:0],
                    np.where(np.arange(x.size).reshape(x.shape) == 0, np.nan, x),
                ]
            )
        )
        refused(lambda: fit_reading_likelihood(r_bad, y), "readings")
    elif bad == "classes":
        c_bad = data.draw(
            st.sampled_from([y[:-1], y.astype(float) + 0.5, y - 1, np.zeros_like(y).astype(str)])
        )
        refused(lambda: fit_reading_likelihood(x, c_bad), "classes")
    elif bad == "n_folds":
        f_bad = data.draw(st.sampled_from([*BAD_COUNTS, 1]))
        refused(lambda: fit_reading_likelihood(x, y, n_folds=f_bad), "n_folds")
    elif bad == "observation":
        o_bad = data.draw(st.sampled_from([np.zeros(n_features + 1), [np.nan] * n_features, "ab"]))
        refused(lambda: ReadingIdentifier(model, class_of).update(0, o_bad), "observation")
    elif bad == "action":
        a_bad = data.draw(st.sampled_from([1, -1, 2.5, "0", None]))
        refused(lambda: ReadingIdentifier(model, class_of).update(a_bad, centres[0]), "action")
    elif bad == "belief":
        b_bad = data.draw(
            st.sampled_from(
                [
                    np.ones(n_classes),
                    np.ones(n_classes + 1) / (n_classes + 1),
                    np.r_[1.5, -0.5, np.zeros(n_classes - 2)],
                    [np.nan] * n_classes,
                ]
            )
        )
        refused(lambda: ReadingGain(model, class_of, n_samples=4).gains(b_bad), "belief")
    elif bad == "n_samples":
        n_bad = data.draw(st.sampled_from([*BAD_COUNTS, 1]))
        refused(lambda: ReadingGain(model, class_of, n_samples=n_bad), "n_samples")
    elif bad == "gain":
        refused(lambda: ReadingEIGPolicy(data.draw(st.sampled_from([None, model, 3]))), "gain")
    elif bad == "level":
        l_bad = data.draw(st.sampled_from(BAD_LEVELS))
        refused(lambda: stopped_at([(np.array([0.5]), np.array([True]))], l_bad), "level")
    else:
        s_bad = data.draw(st.sampled_from([[1.5], [-0.1], [np.nan], ["a"]]))
        refused(lambda: reliability_table(s_bad, [True]), "stated")


def test_fuzz_counts():
    """The totals over the module (when it runs whole): cases run, and not one break."""
    if not COUNTS["valid"]:
        pytest.skip("the fuzz tests did not run in this session")
    print(f"\nfuzz: {dict(COUNTS)}")
    assert COUNTS["invalid"] >= 200
    assert COUNTS["raw"] == COUNTS["silent"] == COUNTS["late"] == 0
