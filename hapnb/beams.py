"""The beam study: random-forest votes, a threshold and the next best angle of approach.

Reproduces the method of the beam paper (sections III and V) on simulated
FSR data of the soft gripper (:mod:`hapnb.sim`).

Data (Table I). Each beam is grasped ``n_grasps`` times at each of the AoAs
Table I lists (207 beam-angle pairs); the AoAs a symmetric section repeats
are filled in by copying the data of the AoA they repeat, giving the complete
set of 9 x 36 = 324 pairs. A section's rotational symmetry (90, 180 or 360
degrees) is derived from its geometry by :func:`rotational_period` and checked
against Table I's AoA ranges.

Single glance (section V-A). A random forest of 100 trees is trained on 90 %
of the complete set, stratified so that every beam-angle pair keeps test
grasps. The *votes* for a grasp are the shares of trees whose prediction is
each class (:func:`tree_votes`).

Multiple glances (section III, Fig. 2), :func:`identify_beam`:

1. Glance: take the votes of a grasp; keep the classes with votes above tau.
2. Stop if one class is kept, or if every kept class is a repeated AoA of one
   symmetric beam (they cannot be told apart by any grasp).
3. Stop as a failure if no vote reaches tau at the first glance.
4. Otherwise, for every candidate AoA shift (10 ... 350 degrees), the
   information I_a (eqs. 1-3) is the sum over sensors of the variance, across
   the current candidate beam-angle pairs, of their expected FSR readings at
   that shift (the mean of the N_g collected grasps). Grasp at the shift with
   the largest I_a (ties: the smallest shift) and go to 1.

Candidate carry-over (not fully written in the paper; Fig. 9 suggests it).
Candidates are hypotheses about the current pose. After a rotation by
Delta, every candidate (beam, theta) becomes (beam, theta + Delta). The new
candidate set is the set of shifted candidates that the new glance also
votes above tau (consistent with the rotation and with every earlier
glance). If none is, the new glance's classes of the candidate beams are kept
(as in Fig. 9, where a vote for another beam is "discounted"); if there are
none of those either, the new glance's classes alone. A glance with no vote
above tau after the first leaves the shifted candidates unchanged.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd
from sklearn.ensemble import RandomForestClassifier
from tqdm.auto import tqdm

from .schema import sensor_columns_of
from .sim import Noise, load_catalogue, simulate_grasps
from .sim.catalogue import Catalogue

__all__ = [
    "BeamDataset",
    "BeamRun",
    "build_beam_dataset",
    "calibrate_noise_scale",
    "collected_aoas",
    "held_out_glances",
    "identify_beam",
    "information_per_shift",
    "rotational_period",
    "scaled_noise",
    "single_glance_accuracy",
    "threshold_sweep",
    "train_forest",
    "tree_votes",
    "wrap_angle",
]

AOA_STEP = 10
N_AOA = 36


def wrap_angle(angle: float | np.ndarray) -> Any:
    """Angles in degrees mapped to (-180, 180] (Table I's convention: 180, not -180)."""
    wrapped = -(np.mod(-np.asarray(angle) + 180.0, 360.0) - 180.0)
    return wrapped.item() if np.ndim(wrapped) == 0 else wrapped


def rotational_period(section: Any, *, tol: float = 0.05) -> int:
    """The smallest rotation (90, 180 or 360 degrees) that maps a section onto itself.

    Compares the section's signed distance on a grid with that of its
    rotated copy; ``tol`` is in mm.
    """
    grid = np.linspace(-60, 60, 121)
    xx, yy = np.meshgrid(grid, grid)
    pts = np.stack([xx, yy], axis=-1)
    base = section.sdf(pts)
    for period in (90, 180):
        a = np.radians(period)
        rot = np.stack([np.cos(a) * xx + np.sin(a) * yy, -np.sin(a) * xx + np.cos(a) * yy], -1)
        if np.nanmax(np.abs(section.sdf(rot) - base)) <= tol:
            return period
    return 360


def collected_aoas(spec: Any) -> list[int]:
    """The AoAs of Table I for one beam: "all", or [first, last] in -10 degree steps."""
    if spec == "all":
        return [int(a) for a in range(-170, 190, AOA_STEP)]
    first, last = int(spec[0]), int(spec[1])
    step = -AOA_STEP if last < first else AOA_STEP
    return [int(wrap_angle(a)) for a in range(first, last + step, step)]


@dataclass
class BeamDataset:
    """The complete beam dataset and what is derived from it.

    Attributes
    ----------
    grasps : DataFrame
        One row per grasp of the complete set: ``object`` (beam), ``pose``
        (AoA), ``trial``, ``source_aoa`` (the collected AoA the data comes from),
        ``label`` (``"beam@aoa"``), ``unique_label`` (the label of the collected
        AoA) and the sensor columns.
    periods : dict
        Beam -> rotational period in degrees.
    sensors : list of str
        Sensor columns.
    labels : list of str
        The 324 class labels, beam by beam, AoA -170 ... 180.
    expected : ndarray of shape (n_beams, 36, n_sensors)
        Mean of the collected grasps at each beam and AoA (eq. 1's F).
    """

    grasps: pd.DataFrame
    periods: dict
    sensors: list
    labels: list
    expected: np.ndarray
    beams: list = field(default_factory=list)

    def label_of(self, beam: Any, aoa: float) -> str:
        """The class label of a beam at an AoA."""
        return f"{beam}@{int(wrap_angle(aoa))}"

    def same_pose(self, beam: Any, aoa_a: float, aoa_b: float) -> bool:
        """Whether two AoAs of a beam are repeats of each other under its symmetry."""
        return wrap_angle(aoa_a - aoa_b) % self.periods[beam] == 0


def _aoa_index(aoa: float) -> int:
    return round((wrap_angle(aoa) + 170) / AOA_STEP) % N_AOA


def build_beam_dataset(
    noise: Noise,
    *,
    n_grasps: int = 10,
    seed: int = 0,
    catalogue: str | Catalogue = "beams-table1",
    hand: Any = "soft-gripper",
) -> BeamDataset:
    """Simulate Table I's 207 collected beam-angle pairs and expand them to all 324.

    Parameters
    ----------
    noise : Noise
        Uncertainty of each grasp.
    n_grasps : int, default=10
        Grasps per collected AoA (N_g).
    seed : int, default=0
        Seed of the simulation.
    catalogue, hand
        The beams and the gripper.

    Returns
    -------
    BeamDataset

    Raises
    ------
    ValueError
        If a beam's Table I AoAs do not match the symmetry of its geometry.
    """
    cat = load_catalogue(catalogue)
    periods, pieces = {}, []
    for k, obj in enumerate(cat.objects):
        period = rotational_period(obj.sections[0])
        aoas = collected_aoas(obj.aoa_collected)
        if len(aoas) != period // AOA_STEP:
            raise ValueError(
                f"beam {obj.id!r}: Table I lists {len(aoas)} AoAs but its section repeats every "
                f"{period} degrees ({period // AOA_STEP} unique AoAs)"
            )
        periods[obj.id] = period
        sim = simulate_grasps(
            cat,
            hand,
            objects=[obj.id],
            poses=aoas,
            repeats=n_grasps,
            noise=noise,
            seed=seed * 1000 + k,
        )
        for aoa in range(-170, 190, AOA_STEP):
            source = next(a for a in aoas if wrap_angle(a - aoa) % period == 0)
            part = sim[sim["pose"] == source].copy()
            part["source_aoa"] = source
            part["pose"] = aoa
            part["angle"] = float(aoa)
            pieces.append(part)
    grasps = pd.concat(pieces, ignore_index=True)
    grasps["label"] = grasps["object"].astype(str) + "@" + grasps["pose"].astype(str)
    grasps["unique_label"] = grasps["object"].astype(str) + "@" + grasps["source_aoa"].astype(str)
    sensors = [
        c for c in sensor_columns_of(grasps) if c not in ("source_aoa", "label", "unique_label")
    ]
    beams = [o.id for o in cat.objects]
    labels = [f"{b}@{a}" for b in beams for a in range(-170, 190, AOA_STEP)]
    mean = grasps.groupby(["object", "pose"], sort=False)[sensors].mean()
    expected = np.stack(
        [np.stack([mean.loc[(b, a)].to_numpy() for a in range(-170, 190, AOA_STEP)]) for b in beams]
    )
    return BeamDataset(grasps, periods, sensors, labels, expected, beams)


def train_forest(
    data: BeamDataset, *, n_trees: int = 100, seed: int = 0
) -> tuple[RandomForestClassifier, pd.DataFrame, pd.DataFrame]:
    """Train the random forest on 90 % of the complete set; test on the other 10 %.

    The split is made by *physical grasp*: for every collected beam-angle pair
    one of its N_g = 10 grasps is drawn (seeded) for testing, and all the
    copies of that grasp at the AoAs it repeats go to the test set with it.
    Every one of the 324 pairs thus has a test grasp, and no test grasp has
    an identical copy under another label in the training set (which a plain
    stratified split of the expanded set would allow, letting the forest
    recall the copy's label).

    Returns
    -------
    forest, train, test
        The fitted forest and the two parts of ``data.grasps``.
    """
    rng = np.random.default_rng(seed)
    grasps = data.grasps
    pairs = grasps[["object", "source_aoa"]].drop_duplicates()
    n_trials = grasps["trial"].nunique()
    held = {(o, a): int(rng.integers(n_trials)) for o, a in pairs.itertuples(index=False)}
    is_test = np.array(
        [
            held[(o, a)] == t
            for o, a, t in grasps[["object", "source_aoa", "trial"]].itertuples(index=False)
        ]
    )
    train, test = grasps[~is_test], grasps[is_test]
    forest = RandomForestClassifier(n_estimators=n_trees, random_state=seed, n_jobs=1)
    forest.fit(train[data.sensors].to_numpy(), train["label"].to_numpy())
    return forest, train, test


def tree_votes(forest: RandomForestClassifier, X: np.ndarray) -> np.ndarray:
    """Share of trees voting for each class, shape (n_grasps, n_classes) in ``forest.classes_`` order.

    Each tree's vote is its own prediction (``estimators_[t].predict``, which
    returns an index into ``forest.classes_``). This differs from
    ``predict_proba``, the mean of the trees' class probabilities, whenever a
    leaf holds grasps of several classes.
    """
    X = np.asarray(X, dtype=float)
    n_classes = len(forest.classes_)
    votes = np.zeros((X.shape[0], n_classes))
    rows = np.arange(X.shape[0])
    for tree in forest.estimators_:
        votes[rows, tree.predict(X).astype(int)] += 1
    return votes / len(forest.estimators_)


def information_per_shift(
    expected: np.ndarray, candidates: Sequence[tuple[int, int]]
) -> np.ndarray:
    """Information I_a of eqs. 1-3 for every AoA shift of 1 ... 35 steps.

    Parameters
    ----------
    expected : ndarray of shape (n_beams, 36, n_sensors)
        Expected FSR readings (mean of the collected grasps) per beam and AoA.
    candidates : sequence of (beam index, AoA index)
        The current candidate beam-angle pairs (n of them).

    Returns
    -------
    ndarray of shape (35,)
        I_a for shifts of 10, 20, ..., 350 degrees: with F the (n, N) matrix of
        the candidates' expected readings at the shifted AoA,
        mu_i = mean_j F_ij (eq. 1), sigma_i^2 = mean_j (F_ij - mu_i)^2 (eq. 2),
        I_a = sum_i sigma_i^2 (eq. 3).
    """
    beams = np.array([b for b, _ in candidates])
    aoas = np.array([a for _, a in candidates])
    shifts = np.arange(1, N_AOA)
    idx = (aoas[None, :] + shifts[:, None]) % N_AOA  # (35, n)
    F = expected[beams[None, :], idx]  # (35, n, N)
    return F.var(axis=1).sum(axis=1)  # population variance (eq. 2) summed (eq. 3)


@dataclass
class BeamRun:
    """One identification: the glances made and how it ended.

    Attributes
    ----------
    true_beam : Any
        The beam grasped.
    start_aoa : int
        The first AoA.
    aoas : list of int
        The true AoA of each glance.
    votes_above : list of dict
        Per glance, the classes with votes above tau and their votes.
    candidates : list of list of str
        Per glance, the candidate set after it.
    information : list of ndarray
        Per glance that led to another one, I_a of the 35 shifts.
    shifts : list of int
        The shift chosen after each such glance, degrees.
    outcome : str
        ``"identified"``, ``"misclassified"``, ``"all_below"`` (no vote reached tau)
        or ``"unresolved"`` (budget spent).
    answer : list of str
        The final candidate classes.
    """

    true_beam: Any
    start_aoa: int
    aoas: list = field(default_factory=list)
    votes_above: list = field(default_factory=list)
    candidates: list = field(default_factory=list)
    information: list = field(default_factory=list)
    shifts: list = field(default_factory=list)
    outcome: str = "unresolved"
    answer: list = field(default_factory=list)

    @property
    def glances(self) -> int:
        """Number of glances made."""
        return len(self.aoas)


def _parse(label: str) -> tuple[str, int]:
    beam, aoa = label.rsplit("@", 1)
    return beam, int(aoa)


def identify_beam(
    data: BeamDataset,
    classes: Sequence[str],
    glance_votes: Any,
    beam: Any,
    start_aoa: int,
    tau: float,
    *,
    max_glances: int = 10,
) -> BeamRun:
    """The multiple-glance loop of Fig. 2 for one start (see the module docstring).

    Parameters
    ----------
    data : BeamDataset
        Symmetries and expected readings.
    classes : sequence of str
        The forest's classes (column order of the votes).
    glance_votes : callable
        ``glance_votes(beam, aoa) -> votes`` (n_classes,) for a glance at that true AoA.
    beam, start_aoa
        The true beam and the first AoA.
    tau : float
        The vote threshold (a share, e.g. 0.15).
    max_glances : int, default=10
        Budget.

    Returns
    -------
    BeamRun
    """
    beam_index = {b: i for i, b in enumerate(data.beams)}
    parsed = [_parse(c) for c in classes]
    run = BeamRun(beam, int(start_aoa))
    aoa = int(wrap_angle(start_aoa))
    current: list[tuple[str, int]] = []
    for glance in range(max_glances):
        votes = np.asarray(glance_votes(beam, aoa))
        above = np.flatnonzero(votes > tau)
        run.aoas.append(aoa)
        run.votes_above.append(
            {classes[i]: float(votes[i]) for i in above[np.argsort(-votes[above])]}
        )
        seen = [parsed[i] for i in above]
        if glance == 0:
            if not seen:
                run.outcome = "all_below"
                return run
            current = seen
        else:
            shifted = [(b, int(wrap_angle(a + run.shifts[-1]))) for b, a in current]
            if seen:
                consistent = [c for c in shifted if c in seen]
                same_beams = [c for c in seen if c[0] in {b for b, _ in shifted}]
                current = consistent or same_beams or seen
            else:
                current = shifted
        run.candidates.append([f"{b}@{a}" for b, a in current])
        beams_left = {b for b, _ in current}
        one_pose = len(beams_left) == 1 and all(
            data.same_pose(b, a, current[0][1]) for b, a in current
        )
        if len(current) == 1 or one_pose:
            b, a = current[0]
            correct = b == str(beam) and data.same_pose(b, a, aoa)
            run.outcome = "identified" if correct else "misclassified"
            run.answer = [f"{b}@{a}" for b, a in current]
            return run
        if glance == max_glances - 1:
            break
        info = information_per_shift(
            data.expected, [(beam_index[_beam_key(data, b)], _aoa_index(a)) for b, a in current]
        )
        best = int(np.argmax(info >= info.max() - 1e-12))
        run.information.append(info)
        run.shifts.append((best + 1) * AOA_STEP)
        aoa = int(wrap_angle(aoa + run.shifts[-1]))
    run.outcome = "unresolved"
    run.answer = [f"{b}@{a}" for b, a in current]
    return run


def _beam_key(data: BeamDataset, name: str) -> Any:
    for b in data.beams:
        if str(b) == name:
            return b
    raise ValueError(f"unknown beam {name!r}")


def threshold_sweep(
    data: BeamDataset,
    classes: Sequence[str],
    glance_votes: Any,
    taus: Sequence[float] = (0.10, 0.15, 0.20, 0.25, 0.30),
    *,
    max_glances: int = 10,
    progress: bool = True,
) -> tuple[pd.DataFrame, dict[float, list[BeamRun]]]:
    """Table II: start from every one of the 324 beam-angle pairs at each threshold.

    Returns
    -------
    table : DataFrame
        One row per tau: ``tau``, ``glances_1`` ... ``glances_5``, ``glances_more``
        (identified after more than 5), ``misclassified``, ``all_below``,
        ``unresolved``, ``total`` (always 324) and ``mean_glances`` (over the
        identified starts, as the paper's average).
    runs : dict
        Threshold -> the 324 runs at it, in start order.
    """
    rows: list[dict] = []
    runs: dict[float, list[BeamRun]] = {}
    starts = [(b, a) for b in data.beams for a in range(-170, 190, AOA_STEP)]
    for tau in tqdm(taus, desc="thresholds", disable=not progress):
        counts = dict.fromkeys(
            ["1", "2", "3", "4", "5", "more", "misclassified", "all_below", "unresolved"], 0
        )
        glances = []
        runs[tau] = []
        for beam, aoa in starts:
            run = identify_beam(
                data, classes, glance_votes, beam, aoa, tau, max_glances=max_glances
            )
            runs[tau].append(run)
            if run.outcome == "identified":
                key = str(run.glances) if run.glances <= 5 else "more"
                counts[key] += 1
                glances.append(run.glances)
            else:
                counts[run.outcome] += 1
        rows.append(
            {
                "tau": tau,
                **{f"glances_{k}": v for k, v in counts.items() if k in "12345" or k == "more"},
                "misclassified": counts["misclassified"],
                "all_below": counts["all_below"],
                "unresolved": counts["unresolved"],
                "total": sum(counts.values()),
                "mean_glances": float(np.mean(glances)) if glances else float("nan"),
            }
        )
    table = pd.DataFrame(rows).rename(columns={"glances_more": "glances_more_than_5"})
    return table, runs


def single_glance_accuracy(
    data: BeamDataset, forest: RandomForestClassifier, test: pd.DataFrame
) -> dict[str, float]:
    """Accuracy of the forest's top vote on the test grasps, on 324 and on 207 classes.

    On 207 classes a prediction counts as correct when it names the right beam
    at an AoA that repeats the true one (symmetric repeats merged).
    """
    pred = forest.predict(test[data.sensors].to_numpy())
    unique_of = dict(zip(data.grasps["label"], data.grasps["unique_label"], strict=False))
    ok_324 = pred == test["label"].to_numpy()
    ok_207 = np.array([unique_of[p] == u for p, u in zip(pred, test["unique_label"], strict=True)])
    return {
        "accuracy_324": float(ok_324.mean()),
        "accuracy_207": float(ok_207.mean()),
        "n_test": len(test),
    }


def scaled_noise(noise: Noise, scale: float) -> Noise:
    """``noise`` with every level multiplied by ``scale``."""
    return Noise(**{k: v * scale for k, v in vars(noise).items()})


def calibrate_noise_scale(
    base: Noise,
    target_accuracy_207: float,
    *,
    seed: int = 0,
    iterations: int = 8,
    progress: bool = True,
) -> tuple[float, pd.DataFrame]:
    """Find, once, the largest scale of ``base`` whose 207-class accuracy meets a target.

    Every step builds the dataset and trains the forest with the same seed, so a
    scale's accuracy is a deterministic function of the scale. Scale 0 (no
    noise) is evaluated first: if even it misses the target, the target is out
    of reach and 0 is returned. Otherwise scale 1 is tried, then bisection on
    [0, 1] (accuracy falls as noise grows). The returned scale is always one that
    was evaluated, the largest that met the target (or 0), and its accuracy is
    in ``steps``. This is the one calibration the beam study allows (against the
    paper's 88.4 %); every other number is then a prediction.

    Returns
    -------
    scale : float
        The calibrated scale, one of ``steps["scale"]``.
    steps : DataFrame
        ``scale``, ``accuracy_207``, ``accuracy_324`` and ``meets_target`` of every
        evaluated scale, in the order evaluated.
    """
    steps: list[dict[str, Any]] = []

    def evaluate(scale: float) -> bool:
        data = build_beam_dataset(scaled_noise(base, scale), seed=seed)
        forest, _, test = train_forest(data, seed=seed)
        acc = single_glance_accuracy(data, forest, test)
        meets = acc["accuracy_207"] >= target_accuracy_207
        steps.append({"scale": scale, **acc, "meets_target": meets})
        return meets

    bar = tqdm(total=iterations + 2, desc="calibrating noise", disable=not progress)
    try:
        bar.update()
        if not evaluate(0.0):
            return 0.0, pd.DataFrame(steps)
        bar.update()
        if evaluate(1.0):
            return 1.0, pd.DataFrame(steps)
        lo, hi = 0.0, 1.0
        for _ in range(iterations):
            bar.update()
            mid = (lo + hi) / 2
            if evaluate(mid):
                lo = mid
            else:
                hi = mid
    finally:
        bar.close()
    return lo, pd.DataFrame(steps)


def held_out_glances(
    data: BeamDataset, forest: RandomForestClassifier, test: pd.DataFrame
) -> tuple[list[str], Any, np.ndarray]:
    """Glances from the held-out grasps: the votes of the test grasp of each (beam, AoA).

    The paper uses the 10 % test split as glance data; so does this. Returns
    the forest's classes, a ``glance_votes(beam, aoa)`` callable, and the vote
    matrix of all test grasps (rows in ``test`` order).
    """
    X = test[data.sensors].to_numpy()
    votes = tree_votes(forest, X)
    lookup = {
        (b, int(a)): votes[i]
        for i, (b, a) in enumerate(zip(test["object"], test["pose"], strict=True))
    }

    def glance_votes(beam: Any, aoa: int) -> np.ndarray:
        key = (beam, int(wrap_angle(aoa)))
        if key not in lookup:
            raise ValueError(f"no test grasp of beam {beam!r} at AoA {aoa}")
        return lookup[key]

    return [str(c) for c in forest.classes_], glance_votes, votes
