"""Every policy x identifier pair on the beams, through the strategy interface.

Hypotheses are the 324 beam-angle pairs (beam, theta0) of the *first* glance;
an action is the cumulative AoA shift s (0 ... 350 degrees) of the next
glance, so hypothesis (beam, theta0) predicts the readings of class
(beam, theta0 + s). The first action is always s = 0 (the glance at the
start). Symmetric repeats form one answer group.

Measurements are grasps drawn from a *glance bank* of fresh simulated grasps
of every class (the same draws for every pair); each identifier reads a
grasp through its own model:

* ``votes``: the beam paper's rule (forest votes above tau, candidates carried
  over the rotation; :class:`VotesIdentifier`);
* ``elimination``: Xia et al.'s hard elimination on the beams' own K-means
  descriptions (the cross pairing "IG on the beams' clusters");
* ``Bayes``: a posterior with P(code | class) learnt from the training grasps
  through a finer K-means codebook.

Policies: the paper's variance rule (eqs. 1-3 on the expected raw FSR
readings), expected information gain under the Bayesian model, Algorithm 1's
IG on the descriptions, random, and the sampled rollout of EIG of
:mod:`hapnb.planning` (expected glances to 99 %). ``EIG/time`` and
``rollout/time`` plan in expected time under :data:`TURN_COST` (EIG's gain
divided by the cost of the move, the rollout summing it).

Every row also reports ``mean_seconds``: the time to a correct answer under
:data:`TURN_COST`, each attempt starting at shift 0.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd
from joblib import Parallel, delayed
from tqdm.auto import tqdm

from .beams import N_AOA, BeamDataset, build_beam_dataset, train_forest, tree_votes
from .comparison import summarise_trials
from .descriptions import GraspDescriber
from .planning import SampledRolloutPolicy, TurnCost
from .sim import Noise, simulate_grasps
from .strategies import (
    BayesIdentifier,
    EIGPolicy,
    EliminationIdentifier,
    IGPolicy,
    Observing,
    RandomPolicy,
    StartAt,
    VariancePolicy,
    run,
)

__all__ = [
    "BEAM_STRATEGIES",
    "TURN_COST",
    "BeamSetup",
    "VotesIdentifier",
    "beam_setup",
    "beam_sweep",
    "evaluate_beam_pair",
]

#: (policy, identifier) pairs compared on the beams; the first is the beam paper's method.
BEAM_STRATEGIES: tuple[tuple[str, str], ...] = (
    ("variance", "votes"),
    ("random", "votes"),
    ("EIG", "votes"),
    ("IG", "elimination"),
    ("variance", "elimination"),
    ("variance", "Bayes"),
    ("random", "Bayes"),
    ("EIG", "Bayes"),
    ("rollout", "Bayes"),
    ("EIG/time", "Bayes"),
    ("rollout/time", "Bayes"),
)

#: The cost model of the beam gripper: an assumption, not from the beam paper (which
#: reports no timings): 2 s to grasp, read and release, and 30 degrees per second of
#: turning (the shorter way round). Set before any result was seen.
TURN_COST = TurnCost(seconds_per_glance=2.0, seconds_per_degree=1 / 30, step=10.0, n_actions=N_AOA)

#: The sampled rollout's bounds on the beams (324 hypotheses, 36 actions): fewer scenarios
#: and a shorter horizon than the objects' defaults, set for run time (about 35 ms a decision
#: on the 2-core machine) before any of its results was seen.
BEAM_ROLLOUT: dict[str, int] = {"n_candidates": 3, "n_samples": 8, "horizon": 2}


@dataclass
class VotesIdentifier:
    """The beam paper's identifier: forest votes above tau, candidates carried over rotations.

    Observations are rows of ``votes`` (a glance's vote vector over the 324
    classes, in hypothesis order). See :mod:`hapnb.beams` for the rule.
    """

    votes: np.ndarray
    groups: np.ndarray
    tau: float = 0.15
    allows_repeats: bool = True
    candidates_: np.ndarray = field(init=False)
    n_updates: int = 0
    below: bool = False

    def __post_init__(self) -> None:
        self.n_hypotheses = self.votes.shape[1]
        beam = np.arange(self.n_hypotheses) // N_AOA
        self._beam = beam
        self.reset()

    def reset(self) -> None:
        self.candidates_ = np.zeros(self.n_hypotheses, dtype=bool)
        self.n_updates = 0
        self.below = False

    def _initial(self, classes: np.ndarray, shift: int) -> np.ndarray:
        """Hypotheses (beam, theta0) implied by current-pose classes after a shift."""
        beam, aoa = classes // N_AOA, classes % N_AOA
        return beam * N_AOA + (aoa - shift) % N_AOA

    def update(self, action: int, observation: int) -> None:
        above = np.flatnonzero(self.votes[observation] > self.tau)
        seen = np.zeros(self.n_hypotheses, dtype=bool)
        seen[self._initial(above, action)] = True
        if self.n_updates == 0:
            self.candidates_ = seen
            self.below = not seen.any()
        elif seen.any():
            consistent = self.candidates_ & seen
            same_beam = seen & np.isin(self._beam, self._beam[self.candidates_])
            self.candidates_ = (
                consistent if consistent.any() else (same_beam if same_beam.any() else seen)
            )
        self.n_updates += 1

    def belief(self) -> np.ndarray:
        n = self.candidates_.sum()
        return self.candidates_ / n if n else np.full(self.n_hypotheses, 1 / self.n_hypotheses)

    def candidates(self) -> np.ndarray:
        return self.candidates_ if self.candidates_.any() else np.ones(self.n_hypotheses, bool)

    def finished(self) -> bool:
        if self.below:
            return True
        return self.n_updates > 0 and np.unique(self.groups[self.candidates_]).size == 1

    def answer(self) -> int | None:
        if self.below or not self.candidates_.any():
            return None
        rows = np.flatnonzero(self.candidates_)
        return int(rows[0]) if np.unique(self.groups[rows]).size == 1 else None


@dataclass
class BeamSetup:
    """One noise setting of the beam comparison."""

    name: str
    groups: np.ndarray
    bank_class: np.ndarray
    bank_votes: np.ndarray
    bank_cluster: np.ndarray
    bank_code: np.ndarray
    table: np.ndarray  # (324, 36) description cluster of class (b, theta0 + s)
    likelihood: np.ndarray  # (36, 324, K)
    expected: np.ndarray  # (324, 36, n_sensors)
    rows_of_class: list = field(default_factory=list)


def _shifted(n_beams: int) -> np.ndarray:
    """cls[h, s]: the class index hypothesis h predicts at shift s."""
    h = np.arange(n_beams * N_AOA)
    beam, aoa = h // N_AOA, h % N_AOA
    return beam[:, None] * N_AOA + (aoa[:, None] + np.arange(N_AOA)[None, :]) % N_AOA


def beam_setup(
    name: str, noise: Noise, *, seed: int, bank_size: int = 10, codebook_k: int = 120
) -> BeamSetup:
    """Dataset, forest, descriptions, codebook and glance bank of one noise setting."""
    data: BeamDataset = build_beam_dataset(noise, seed=seed)
    forest, train, _ = train_forest(data, seed=seed)
    index = {lab: i for i, lab in enumerate(data.labels)}
    describer = GraspDescriber(
        k_range=(2, 60), sensor_columns=data.sensors, random_state=seed, progress=False
    ).fit(train)
    codebook = GraspDescriber(
        n_clusters=codebook_k, sensor_columns=data.sensors, random_state=seed, progress=False
    ).fit(train)
    cls = _shifted(len(data.beams))
    desc = describer.descriptions_.reindex(
        index=data.beams, columns=list(range(-170, 190, 10))
    ).to_numpy()
    table = desc.reshape(-1)[cls]
    train_codes = codebook.predict(train)
    train_class = np.array([index[lab] for lab in train["label"]])
    per_class = max(np.bincount(train_class))
    codes = np.full((len(data.labels), per_class), -1)
    fill = np.zeros(len(data.labels), dtype=int)
    for c, code in zip(train_class, train_codes, strict=True):
        codes[c, fill[c]] = code
        fill[c] += 1
    counts = np.zeros((len(data.labels), codebook.n_clusters_))
    for c in range(len(data.labels)):
        np.add.at(counts[c], codes[c, : fill[c]], 1.0)
    alpha = 0.5
    per_class_lik = (counts + alpha) / (fill[:, None] + alpha * codebook.n_clusters_)
    likelihood = np.transpose(per_class_lik[cls], (1, 0, 2))  # (36, 324, K)
    glances = []
    for k, beam in enumerate(data.beams):
        g = simulate_grasps(
            "beams-table1",
            "soft-gripper",
            objects=[beam],
            repeats=bank_size,
            noise=noise,
            seed=seed * 7919 + 13 * k + 1,
        )
        glances.append(g)
    bank = pd.concat(glances, ignore_index=True)
    bank_class = np.array(
        [index[f"{b}@{a}"] for b, a in zip(bank["object"], bank["pose"], strict=True)]
    )
    votes = tree_votes(forest, bank[data.sensors].to_numpy())
    order = np.array([list(forest.classes_).index(lab) for lab in data.labels])
    votes = votes[:, order]
    groups_of = {lab: i for i, lab in enumerate(dict.fromkeys(data.grasps["unique_label"]))}
    unique_of = dict(zip(data.grasps["label"], data.grasps["unique_label"], strict=False))
    groups = np.array([groups_of[unique_of[lab]] for lab in data.labels])
    expected = data.expected.reshape(-1, data.expected.shape[-1])[cls]
    setup = BeamSetup(
        name,
        groups,
        bank_class,
        votes,
        describer.predict(bank),
        codebook.predict(bank),
        table,
        likelihood,
        expected,
    )
    setup.rows_of_class = [np.flatnonzero(bank_class == c) for c in range(len(data.labels))]
    return setup


def _identifier(kind: str, s: BeamSetup, tau: float) -> Any:
    if kind == "votes":
        return Observing(VotesIdentifier(s.bank_votes, s.groups, tau), np.arange(len(s.bank_class)))
    if kind == "elimination":
        return Observing(EliminationIdentifier(s.table, groups=s.groups), s.bank_cluster)
    return Observing(BayesIdentifier(s.likelihood, confidence=0.99, groups=s.groups), s.bank_code)


def _policy(kind: str, s: BeamSetup) -> Any:
    inner = {
        "variance": lambda: VariancePolicy(s.expected),
        "random": RandomPolicy,
        "EIG": lambda: EIGPolicy(s.likelihood),
        "IG": lambda: IGPolicy(s.table),
        "rollout": lambda: SampledRolloutPolicy(
            s.likelihood, confidence=0.99, groups=s.groups, **BEAM_ROLLOUT
        ),
        "EIG/time": lambda: EIGPolicy(s.likelihood, cost=TURN_COST),
        "rollout/time": lambda: SampledRolloutPolicy(
            s.likelihood, confidence=0.99, groups=s.groups, cost=TURN_COST, **BEAM_ROLLOUT
        ),
    }[kind]()
    return StartAt(inner, first=0)


def evaluate_beam_pair(
    policy: str,
    identifier: str,
    s: BeamSetup,
    n_trials: int,
    seed: int,
    *,
    tau: float = 0.15,
    budget: int = 10,
    max_attempts: int = 20,
    start_stride: int = 1,
) -> dict[str, Any]:
    """Accuracy and grasps to a correct answer (restarting after failures) from the starts.

    Every ``start_stride``-th of the 324 starts is run (all of them by default; the
    notebooks' smoke runs take fewer), each trial restarting up to ``max_attempts`` times.
    """
    rng = np.random.default_rng(seed)
    ident, pol = _identifier(identifier, s, tau), _policy(policy, s)
    cls = _shifted(len(s.groups) // N_AOA)

    def measure(h: int, action: int) -> int:
        rows = s.rows_of_class[cls[h, action]]
        return int(rows[rng.integers(rows.size)])

    n = len(s.groups)
    starts = range(0, n, start_stride)
    correct = 0
    unidentified = 0
    grasps = []
    seconds = []
    gave_up = 0
    for h in starts:
        for _ in range(n_trials):
            total, time_spent, ok, attempts = 0, 0.0, False, 0
            while not ok and attempts < max_attempts:
                r = run(ident, pol, measure, h, rng, n_actions=N_AOA, budget=budget)
                ok = r.answer is not None and s.groups[r.answer] == s.groups[h]
                if attempts == 0:
                    correct += ok
                    unidentified += r.answer is None
                total += r.grasps
                time_spent += TURN_COST.total(r.actions)
                attempts += 1
            grasps.append(total)
            seconds.append(time_spent)
            gave_up += not ok
    row = summarise_trials(
        policy,
        identifier,
        s.name,
        n_trials,
        correct,
        unidentified,
        len(starts) * n_trials,
        grasps,
        gave_up,
    )
    row["mean_seconds"] = float(np.mean(seconds))
    row["trial_grasps"] = tuple(grasps)
    row["trial_seconds"] = tuple(seconds)
    return row


def _beam_task(
    name: str,
    noise: Noise,
    seed: int,
    n_trials: int,
    strategies: tuple[tuple[str, str], ...],
    max_attempts: int,
    start_stride: int,
) -> list[dict[str, Any]]:
    setup = beam_setup(name, noise, seed=seed)
    rows = []
    for policy, identifier in strategies:
        row = evaluate_beam_pair(
            policy,
            identifier,
            setup,
            n_trials,
            seed=seed + 100,
            max_attempts=max_attempts,
            start_stride=start_stride,
        )
        row["sensor_noise"] = noise.sensor_noise
        rows.append(row)
    return rows


def beam_sweep(
    settings: list[tuple[str, Noise]],
    *,
    seed: int,
    n_trials: int = 1,
    strategies: tuple[tuple[str, str], ...] = BEAM_STRATEGIES,
    max_attempts: int = 20,
    start_stride: int = 1,
    n_jobs: int = 2,
    progress: bool = True,
) -> pd.DataFrame:
    """Every beam strategy under every noise setting, one joblib task per setting.

    ``max_attempts`` and ``start_stride`` are passed to :func:`evaluate_beam_pair`.

    Works under any joblib backend (``joblib.parallel_config(backend="dask")`` for a
    cluster); shows a progress bar over settings.
    """
    tasks = (
        delayed(_beam_task)(name, noise, seed, n_trials, strategies, max_attempts, start_stride)
        for name, noise in settings
    )
    rows: list[dict[str, Any]] = []
    for part in tqdm(
        Parallel(n_jobs=n_jobs, return_as="generator")(tasks),
        total=len(settings),
        desc="beam noise settings",
        disable=not progress,
    ):
        rows.extend(part)
    return pd.DataFrame(rows)
