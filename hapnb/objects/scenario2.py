"""Xia et al. (2021) from raw readings: the simulated dataset and Scenario 2 (section 4.2.2).

The dataset is built from simulated repeats at the exact poses
(:data:`hapnb.sim.defaults.DATASET_NOISE`) by :class:`hapnb.strategies.descriptions.GraspDescriber`.
Identification then grasps with the Scenario 2 uncertainty
(:data:`hapnb.sim.defaults.SCENARIO2_NOISE`: +/- 20 degrees of orientation
error), classifies each grasp to its nearest cluster and runs Algorithm 1 on
the fitted descriptions, exactly as Scenario 1 does.

To keep thousands of identification runs fast, the noisy grasps are drawn
from a :class:`ClusterBank`: for every (object, pose), ``n`` independent
noisy grasps are simulated in one batch and classified once; a measurement
draws one of them uniformly at random with the caller's generator, never the
same grasp twice within one identification
(:class:`hapnb.strategies.evaluation.BankDraws`): a grasp of an identification
is a new one, as on the robot. Each attempt's draws are then an independent
sample of fresh grasps; across attempts they share the bank.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
from sklearn.metrics import adjusted_rand_score

from hapnb.io.paper_values import load_paper_values
from hapnb.objects.xia2021 import first_pose_choice
from hapnb.sim import Hand, Noise, load_catalogue, simulate_grasps
from hapnb.sim.defaults import DATASET_NOISE, SCENARIO2_NOISE
from hapnb.stats import mean_difference_interval, wilson_interval
from hapnb.strategies.descriptions import GraspDescriber
from hapnb.strategies.evaluation import (
    BankDraws,
    accuracy_evaluation,
    efficiency_evaluation,
    exact_measure,
)
from hapnb.strategies.policies import IGPolicy, StartAt

__all__ = [
    "PAPER_START_POSE",
    "ClusterBank",
    "Scenario2Run",
    "compare_descriptions",
    "round_objects",
    "run_scenario2",
    "scenario2_summary",
    "scenario2_tables",
    "simulated_dataset",
    "start_policy",
]

#: The pose every identification of the paper starts at (Xia et al. 2021, sections 4.2.1
#: and 4.2.2: "the first grasp is carried out at Pose 1", the pose IG picks on the paper's
#: Table 1); Algorithm 1 chooses from the second grasp on.
PAPER_START_POSE = 1


def start_policy(labels: np.ndarray, poses: list, start_pose: Any = None) -> Any:
    """Algorithm 1's IG policy, with its first grasp fixed at ``start_pose`` if one is given.

    Parameters
    ----------
    labels : ndarray of shape (n_objects, n_poses)
        The descriptions.
    poses : list
        Pose ids of the columns of ``labels``.
    start_pose : pose id, optional
        The pose of the first grasp (:class:`~hapnb.strategies.policies.StartAt`); None
        lets IG choose it too.

    Raises
    ------
    ValueError
        If ``start_pose`` is not one of ``poses``.
    """
    policy = IGPolicy(labels)
    if start_pose is None:
        return policy
    if start_pose not in poses:
        raise ValueError(f"start_pose {start_pose!r} is not one of the poses {poses}")
    return StartAt(policy, first=poses.index(start_pose))


@dataclass(frozen=True)
class ClusterBank:
    """Pre-classified noisy grasps: ``clusters[i, j, r]`` for object row i, pose column j.

    Attributes
    ----------
    clusters : ndarray of shape (n_objects, n_poses, n)
        Canonical cluster of each simulated grasp.
    objects, poses : list
        Object ids and pose ids, in the describer's row and column order.
    codes : ndarray of shape (n_objects, n_poses, n), optional
        Code of each grasp in a finer codebook.
    readings : ndarray of shape (n_objects, n_poses, n, n_features), optional
        Each grasp's normalised readings (the describer's feature columns and scaling).
    """

    clusters: np.ndarray
    objects: list
    poses: list
    codes: np.ndarray | None = None
    readings: np.ndarray | None = None

    @classmethod
    def simulate(
        cls,
        describer: GraspDescriber,
        noise: Noise,
        n: int,
        seed: int,
        *,
        catalogue: str = "xia2021-objects",
        hand: str | Hand = "reflex-takktile",
        codebook: GraspDescriber | None = None,
    ) -> ClusterBank:
        """Simulate ``n`` noisy grasps per (object, pose) and classify them.

        Parameters
        ----------
        describer : GraspDescriber
            Fitted on the dataset; its descriptions fix the object and pose order.
        noise : Noise
            Uncertainty of the identification grasps.
        n : int
            Grasps per (object, pose).
        seed : int
            Seed of the simulation.
        catalogue : str
            What to simulate.
        hand : str or Hand
            With what (a registry name or a variant, such as
            :func:`hapnb.sim.reflex.at_driver_force_limit`).
        codebook : GraspDescriber, optional
            A second, finer clustering of the same grasps, stored as ``codes``.
        """
        objects = list(describer.descriptions_.index)
        poses = list(describer.descriptions_.columns)
        cat = load_catalogue(catalogue)
        grasps = simulate_grasps(
            cat, hand, objects=objects, poses=poses, repeats=n, noise=noise, seed=seed
        )
        shape = (len(objects), len(poses), n)
        labels = describer.predict(grasps).reshape(shape)
        codes = None if codebook is None else codebook.predict(grasps).reshape(shape)
        features = describer.scaler_.transform(grasps[describer.feature_columns_].to_numpy(float))
        return cls(labels, objects, poses, codes, features.reshape(*shape, -1))

    def measure(
        self, rng: np.random.Generator, *, codes: bool = False, rows: bool = False
    ) -> BankDraws:
        """A measurement ``(object row, pose column) -> cluster`` drawing from the bank.

        Within one attempt no grasp of the bank is drawn twice (:class:`BankDraws`).
        With ``codes=True`` it returns the finer codebook's code of the drawn grasp; with
        ``rows=True`` the grasp's row of ``readings.reshape(-1, n_features)`` (for an
        :class:`~hapnb.strategies.identifiers.Observing` identifier). The same ``rng``
        draws the same grasps whichever is returned.
        """
        table = self.codes if codes else self.clusters
        if rows:
            table = np.arange(self.clusters.size).reshape(self.clusters.shape)
        if table is None:
            raise ValueError("this bank was simulated without a codebook")
        n_poses = table.shape[1]
        return BankDraws(
            list(table.reshape(-1, table.shape[2])), lambda obj, pose: obj * n_poses + pose, rng
        )

    def agreement(self, descriptions: pd.DataFrame) -> pd.DataFrame:
        """Share of the bank's grasps that land in the described cluster, per (object, pose)."""
        hit = self.clusters == descriptions.to_numpy()[:, :, None]
        return pd.DataFrame(
            hit.mean(axis=2), index=descriptions.index, columns=descriptions.columns
        )


def scenario2_tables(
    describer: GraspDescriber,
    bank: ClusterBank,
    n_trials: int,
    rng: np.random.Generator,
    *,
    max_attempts: int = 200,
    start_pose: Any = None,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Figure 7 (accuracy, Algorithm 3) and Figure 8 (efficiency, Algorithm 4) per object.

    Parameters
    ----------
    describer : GraspDescriber
        The fitted dataset.
    bank : ClusterBank
        Noisy, classified grasps.
    n_trials : int
        Trials per object for each procedure.
    rng : numpy.random.Generator
        Drives the draws from the bank.
    max_attempts : int, default=200
        Attempts after which an efficiency trial gives up; it keeps the grasps
        it spent (a lower bound) and is counted in ``gave_up``.
    start_pose : pose id, optional
        Pose of every attempt's first grasp (the paper's runs start at Pose 1,
        :data:`PAPER_START_POSE`); None lets IG choose the first pose too.

    Returns
    -------
    accuracy : DataFrame
        ``object``, ``trials``, ``correct``, ``misidentified``, ``unidentified``,
        ``correct_ci_low``, ``correct_ci_high`` (Wilson 95 %), ``mean_grasps``.
    efficiency : DataFrame
        ``object``, ``trials``, ``mean_grasps``, ``sd_grasps``, ``ci_low``,
        ``ci_high`` (95 % interval of the mean, normal approximation),
        ``median_grasps``, ``max_grasps``, ``gave_up``.
    """
    labels = describer.descriptions_.to_numpy()
    names = list(describer.descriptions_.index)
    measure = bank.measure(rng)
    policy = start_policy(labels, list(describer.descriptions_.columns), start_pose)
    accuracy = accuracy_evaluation(labels, measure, policy, n_trials, rng, object_names=names)
    low, high = wilson_interval(accuracy["correct"] * n_trials, np.full(len(accuracy), n_trials))
    accuracy["correct_ci_low"], accuracy["correct_ci_high"] = low, high
    runs = efficiency_evaluation(
        labels, measure, policy, n_trials, rng, object_names=names, max_attempts=max_attempts
    )
    # Trials that gave up keep the grasps they spent (a lower bound; counted in gave_up).
    grouped = runs.groupby("object", sort=False)["grasps"]
    mean, sd, count = grouped.mean(), grouped.std(ddof=1), grouped.count()
    gave_up = runs.groupby("object", sort=False)["gave_up"].sum()
    half = 1.96 * sd / np.sqrt(count)
    efficiency = pd.DataFrame(
        {
            "object": mean.index,
            "trials": n_trials,
            "mean_grasps": mean.to_numpy(),
            "sd_grasps": sd.to_numpy(),
            "ci_low": (mean - half).to_numpy(),
            "ci_high": (mean + half).to_numpy(),
            "median_grasps": grouped.median().to_numpy(),
            "max_grasps": grouped.max().to_numpy(),
            "gave_up": gave_up.to_numpy(),
        }
    )
    return accuracy, efficiency


def round_objects(catalogue: str = "xia2021-objects") -> dict[Any, bool]:
    """Whether each object is round at every height it has (circles only).

    Returns
    -------
    dict
        Object id -> True if every non-empty section is a circle.
    """
    cat = load_catalogue(catalogue)
    return {
        obj.id: all(json.loads(sec.spec)["shape"] in ("circle", "empty") for sec in obj.sections)
        for obj in cat.objects
    }


def __getattr__(name: str) -> Any:
    """``PAPER_SCENARIO2``: what the paper reports for Scenario 2 (section 4.2.2).

    Read from ``data/external/paper_values.toml`` (table ``xia2021.scenario2``)
    when first asked for, not at import time.
    """
    if name == "PAPER_SCENARIO2":
        return _paper_scenario2()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _paper_scenario2() -> dict[str, Any]:
    return load_paper_values()["xia2021.scenario2"]


def scenario2_summary(
    accuracy: pd.DataFrame,
    efficiency: pd.DataFrame,
    without: pd.DataFrame,
    round_flags: dict[Any, bool],
    *,
    n_most: int = 5,
) -> dict[str, Any]:
    """The Scenario 2 numbers the report sets beside the paper's.

    Parameters
    ----------
    accuracy, efficiency : DataFrame
        From :func:`scenario2_tables`.
    without : DataFrame
        ``object`` and ``grasps`` without uncertainty.
    round_flags : dict
        From :func:`round_objects`.
    n_most : int, default=5
        How many most-affected objects to name.

    Returns
    -------
    dict
        ``grasps_not_round_minus_round`` and ``correct_round_minus_not_round`` hold
        (difference, low, high) over objects (:func:`hapnb.stats.mean_difference_interval`),
        None where a group has too few objects for it.
    """
    paper = _paper_scenario2()
    eff = efficiency.set_index("object")
    acc = accuracy.set_index("object")
    most = list(eff["mean_grasps"].sort_values(ascending=False, kind="stable").index[:n_most])
    least_accurate = list(acc["correct"].sort_values(kind="stable").index[:n_most])
    is_round = pd.Series({o: round_flags[o] for o in eff.index})
    # Objects are the units: the edged objects' mean less the round ones', over objects.
    grasps_gap = mean_difference_interval(
        eff.loc[~is_round.to_numpy(), "mean_grasps"], eff.loc[is_round.to_numpy(), "mean_grasps"]
    )
    correct_gap = mean_difference_interval(
        acc.loc[is_round.to_numpy(), "correct"], acc.loc[~is_round.to_numpy(), "correct"]
    )
    return {
        "trials": int(eff["trials"].iloc[0]),
        "mean_grasps": float(eff["mean_grasps"].mean()),
        "mean_grasps_without": float(without["grasps"].mean()),
        "overall_correct": float(acc["correct"].mean()),
        "overall_misidentified": float(acc["misidentified"].mean()),
        "overall_unidentified": float(acc["unidentified"].mean()),
        "most_affected_by_grasps": [_plain(o) for o in most],
        "least_accurate": [_plain(o) for o in least_accurate],
        "paper_most_affected": paper["most_affected"],
        "overlap_with_paper": sorted(_plain(o) for o in set(most) & set(paper["most_affected"])),
        "round_objects": [_plain(o) for o in is_round.index[is_round.to_numpy()]],
        "mean_grasps_round": float(eff.loc[is_round.to_numpy(), "mean_grasps"].mean()),
        "mean_grasps_not_round": float(eff.loc[~is_round.to_numpy(), "mean_grasps"].mean()),
        "correct_round": float(acc.loc[is_round.to_numpy(), "correct"].mean()),
        "correct_not_round": float(acc.loc[~is_round.to_numpy(), "correct"].mean()),
        "grasps_not_round_minus_round": _finite_or_none(grasps_gap),
        "correct_round_minus_not_round": _finite_or_none(correct_gap),
        "paper_mean_grasps": paper["mean_grasps"],
        "paper_mean_grasps_without": paper["mean_grasps_without"],
        "gave_up_trials": int(eff["gave_up"].sum()),
    }


def _finite_or_none(values: tuple[float, ...]) -> list[float | None]:
    """The values with NaN as None (null in the JSON the report reads; NaN is not JSON)."""
    return [None if math.isnan(v) else v for v in values]


def _plain(value: Any) -> Any:
    return value.item() if hasattr(value, "item") else value


def compare_descriptions(published: pd.DataFrame, simulated: pd.DataFrame) -> dict[str, Any]:
    """How a simulated Table 1 agrees with the published one.

    Cluster ids are arbitrary in both, so the comparison is of partitions:
    the adjusted Rand index over all (object, pose) cells, and, per object,
    whether its poses fall into the same groups of equal clusters.

    Returns
    -------
    dict
        ``k_published``, ``k_simulated`` (distinct ids), ``adjusted_rand_index``,
        ``same_pose_pattern`` (objects whose within-object pattern agrees),
        ``different_pose_pattern``.
    """
    if published.shape != simulated.shape:
        raise ValueError(f"tables differ in shape: {published.shape} vs {simulated.shape}")
    pub, sim = published.to_numpy(), simulated.to_numpy()

    def pattern(row: np.ndarray) -> tuple:
        _, inverse = np.unique(row, return_inverse=True)
        first = {}
        return tuple(first.setdefault(v, len(first)) for v in inverse.tolist())

    same = [
        o for o, a, b in zip(published.index, pub, sim, strict=True) if pattern(a) == pattern(b)
    ]
    different = [o for o in published.index if o not in same]
    return {
        "k_published": int(np.unique(pub).size),
        "k_simulated": int(np.unique(sim).size),
        "adjusted_rand_index": float(adjusted_rand_score(pub.ravel(), sim.ravel())),
        "same_pose_pattern": [_plain(o) for o in same],
        "different_pose_pattern": [_plain(o) for o in different],
    }


def simulated_dataset(
    *, repeats: int, seed: int, hand: str | Hand = "reflex-takktile"
) -> pd.DataFrame:
    """The simulated dataset of notebooks 05 and 08: every object and pose of the catalogue.

    ``repeats`` grasps of each (object, pose) of ``xia2021-objects`` by the ReFlex (or a
    variant of it, ``hand``) under :data:`~hapnb.sim.defaults.DATASET_NOISE`, drawn with
    ``seed``.
    """
    return simulate_grasps("xia2021-objects", hand, repeats=repeats, noise=DATASET_NOISE, seed=seed)


@dataclass(frozen=True)
class Scenario2Run:
    """Everything :func:`run_scenario2` makes, from the simulated dataset to the summary.

    Attributes
    ----------
    grasps : DataFrame
        The simulated dataset (tidy grasp frame).
    describer : GraspDescriber
        Fitted on it: the simulated Table 1.
    without : DataFrame
        ``object`` and ``grasps``: Algorithm 1 on the descriptions themselves (exact
        measurements, every grasp reads its cell's description).
    bank : ClusterBank
        The noisy grasps Scenario 2 draws from.
    accuracy, efficiency : DataFrame
        Figures 7 and 8 (:func:`scenario2_tables`).
    summary : dict
        :func:`scenario2_summary`, with ``bank_size``, ``orientation_error``,
        ``bank_agreement`` (the share of bank grasps classified as their cell's
        description), ``start_pose`` and ``scenario1`` and ``ig_start`` (below).
    scenario1_accuracy, scenario1_efficiency : DataFrame
        Scenario 1 as the paper ran it: Algorithms 3 and 4 on fresh grasps at the
        known poses (the dataset's repeat noise, no orientation error).
    """

    grasps: pd.DataFrame
    describer: GraspDescriber
    without: pd.DataFrame
    bank: ClusterBank
    accuracy: pd.DataFrame
    efficiency: pd.DataFrame
    summary: dict[str, Any]
    scenario1_accuracy: pd.DataFrame | None = None
    scenario1_efficiency: pd.DataFrame | None = None


def run_scenario2(
    *,
    repeats: int,
    k_max: int,
    max_noise_share: float,
    bank_size: int,
    n_trials: int,
    dataset_seed: int,
    bank_seed: int,
    trial_seed: int,
    scenario1_bank_size: int = 10,
    start_pose: Any = PAPER_START_POSE,
    progress: bool = True,
    hand: str | Hand = "reflex-takktile",
) -> Scenario2Run:
    """Notebook 05's chain: the simulated dataset, its Table 1, and Scenario 2 at +-20 degrees.

    The dataset is ``repeats`` grasps of every object and pose under
    :data:`~hapnb.sim.defaults.DATASET_NOISE`; the describer raises the elbow's K to unique
    descriptions, tries K up to ``k_max`` and leaves out columns whose repeat variance is
    more than ``max_noise_share`` of their variance (1 or more keeps every column, as the
    paper does). Scenario 2 draws from a bank of ``bank_size`` grasps per object and pose
    under :data:`~hapnb.sim.defaults.SCENARIO2_NOISE`, ``n_trials`` trials per object, with
    Algorithm 1 and hard elimination; every attempt's first grasp is at ``start_pose``
    (Pose 1, as in the paper; None lets IG choose it). Scenario 1 is scored as the paper
    scored it, on fresh grasps: a bank of ``scenario1_bank_size`` new grasps per object and
    pose under :data:`~hapnb.sim.defaults.DATASET_NOISE` (the known pose, the repeat noise)
    drawn with a child seed of ``bank_seed``. One generator seeded with ``trial_seed`` drives
    the exact run, then Scenario 2, then Scenario 1, then Scenario 2 again from IG's own first
    pose (``summary["ig_start"]``, reported beside the Pose 1 start). ``hand`` simulates
    every grasp of the chain (the ReFlex by default; a variant such as
    :func:`hapnb.sim.reflex.at_driver_force_limit` for a what-if).
    :mod:`hapnb.objects.prediction_spread` runs this chain under other seeds.

    Returns
    -------
    Scenario2Run
    """
    grasps = simulated_dataset(repeats=repeats, seed=dataset_seed, hand=hand)
    describer = GraspDescriber(
        unique_descriptions=True,
        k_range=(2, k_max),
        max_noise_share=None if max_noise_share >= 1 else max_noise_share,
        random_state=dataset_seed,
        progress=progress,
    ).fit(grasps)
    descriptions = describer.descriptions_
    labels = descriptions.to_numpy()
    poses = list(descriptions.columns)
    rng = np.random.default_rng(trial_seed)
    without = efficiency_evaluation(
        labels,
        exact_measure(labels),
        start_policy(labels, poses, start_pose),
        1,
        rng,
        object_names=list(descriptions.index),
    )[["object", "grasps"]]
    bank = ClusterBank.simulate(describer, SCENARIO2_NOISE, bank_size, seed=bank_seed, hand=hand)
    accuracy, efficiency = scenario2_tables(describer, bank, n_trials, rng, start_pose=start_pose)
    summary = scenario2_summary(accuracy, efficiency, without, round_objects())
    summary["bank_size"] = bank_size
    summary["orientation_error"] = SCENARIO2_NOISE.orientation_error
    summary["bank_agreement"] = float(bank.agreement(descriptions).to_numpy().mean())
    summary["start_pose"] = _plain(start_pose)
    scenario1_seed = int(np.random.SeedSequence([bank_seed, 1]).generate_state(1)[0])
    fresh = ClusterBank.simulate(
        describer, DATASET_NOISE, scenario1_bank_size, seed=scenario1_seed, hand=hand
    )
    accuracy1, efficiency1 = scenario2_tables(
        describer, fresh, n_trials, rng, start_pose=start_pose
    )
    summary["scenario1"] = {
        "bank_size": scenario1_bank_size,
        "bank_agreement": float(fresh.agreement(descriptions).to_numpy().mean()),
        "correct": float(accuracy1["correct"].mean()),
        "misidentified": float(accuracy1["misidentified"].mean()),
        "unidentified": float(accuracy1["unidentified"].mean()),
        "mean_grasps": float(efficiency1["mean_grasps"].mean()),
        "gave_up_trials": int(efficiency1["gave_up"].sum()),
    }
    # IG's own first pose (Algorithm 1 on the simulated Table 1), beside the Pose 1 start.
    accuracy_ig, efficiency_ig = scenario2_tables(describer, bank, n_trials, rng)
    summary["ig_start"] = {
        "pose": _plain(first_pose_choice(descriptions)["pose"]),
        "overall_correct": float(accuracy_ig["correct"].mean()),
        "mean_grasps": float(efficiency_ig["mean_grasps"].mean()),
        "gave_up_trials": int(efficiency_ig["gave_up"].sum()),
    }
    return Scenario2Run(
        grasps, describer, without, bank, accuracy, efficiency, summary, accuracy1, efficiency1
    )
