"""How far the simulated predictions move from one realisation of the simulated data to another.

``python -m hapnb.objects.prediction_spread`` repeats notebook 05's chain
(:func:`hapnb.objects.scenario2.run_scenario2`) with other seeds: the dataset (10 repeats
of every object and pose under ``DATASET_NOISE``), the describer (elbow, raised to unique
descriptions, K up to 80, columns that are mostly noise left
out), and Scenario 2 at ±20° (a bank of 50 grasps per object and pose, 100 trials per
object, Algorithm 1 with hard elimination). Realisation r takes the seeds ``1 + 10 r``
(dataset), ``2 + 10 r`` (bank) and ``3 + 10 r`` (trials); realisation 0 is notebook 05's
own, so its row reproduces ``scenario2_summary.json`` and ``sim_table1_summary.json``.
The physics is the same; only the noise draws differ. Each realisation takes about two
minutes on 2 cores, and the command is not part of ``nox -s reproduce``.

``--force-limit driver`` runs the same chain with the ReFlex at the force limit its
driver's overload threshold implies (:func:`hapnb.sim.reflex.at_driver_force_limit`, a
what-if: the model keeps 0.12 N m, see :func:`hapnb.sim.hands.reflex_takktile`).
``--timestep 0.004`` runs it with the ReFlex stepped at another time step
(:func:`hapnb.sim.reflex.at_timestep`; the model steps at 2 ms,
:data:`hapnb.sim.hands.REFLEX_TIMESTEP`): the predictions of the default 4 ms step.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from hapnb.checks import check_output_path
from hapnb.io.published import load_published_labels
from hapnb.objects.scenario2 import compare_descriptions, run_scenario2
from hapnb.paths import ProjectPaths
from hapnb.pipeline import notebook_parameters
from hapnb.results import write_csv
from hapnb.sim import Hand, get_hand
from hapnb.sim.hands import REFLEX_TIMESTEP
from hapnb.sim.reflex import at_driver_force_limit, at_timestep

__all__ = ["FORCE_LIMITS", "prediction_spread"]

#: The notebook whose chain the spread repeats; its parameters fix every size and seed.
NOTEBOOK = "05-scenario2-uncertainty.ipynb"
#: The force limits the chain can run at: the model's, and the one the driver implies.
FORCE_LIMITS = ("model", "driver")


def _hand(force_limit: str, timestep: float | None = None) -> Hand:
    if force_limit not in FORCE_LIMITS:
        raise ValueError(f"force_limit must be one of {FORCE_LIMITS}; got {force_limit!r}")
    hand = get_hand("reflex-takktile") if force_limit == "model" else at_driver_force_limit()
    # The hand checks the step itself (a number of seconds in (0, 0.01]).
    return hand if timestep is None else at_timestep(timestep, hand)


def _realisation(
    r: int,
    published: pd.DataFrame,
    p: dict[str, Any],
    force_limit: str,
    timestep: float | None = None,
) -> dict[str, float | int | str | None]:
    dataset_seed, bank_seed, trial_seed = (
        p[k] + 10 * r for k in ("dataset_seed", "bank_seed", "trial_seed")
    )
    hand = _hand(force_limit, timestep)
    chain = run_scenario2(
        repeats=p["repeats"],
        k_max=p["k_max"],
        max_noise_share=p["max_noise_share"],
        bank_size=p["bank_size"],
        scenario1_bank_size=p.get("scenario1_bank_size", 10),
        n_trials=p["n_trials"],
        dataset_seed=dataset_seed,
        bank_seed=bank_seed,
        trial_seed=trial_seed,
        progress=False,
        hand=hand,
    )
    describer, summary = chain.describer, chain.summary
    return {
        "realisation": r,
        "force_limit": force_limit,
        "timestep_s": hand.timestep,
        "dataset_seed": dataset_seed,
        "elbow_k": None if describer.elbow_k_ is None else int(describer.elbow_k_),
        "k_used": int(describer.n_clusters_),
        "adjusted_rand_index": compare_descriptions(published, describer.descriptions_)[
            "adjusted_rand_index"
        ],
        "bank_agreement": summary["bank_agreement"],
        "correct": summary["overall_correct"],
        "mean_grasps": summary["mean_grasps"],
        "mean_grasps_without": summary["mean_grasps_without"],
        "gave_up_trials": summary["gave_up_trials"],
        "scenario1_correct": summary["scenario1"]["correct"],
        "ig_start_pose": summary["ig_start"]["pose"],
    }


def prediction_spread(
    realisations: Sequence[int],
    paths: ProjectPaths,
    force_limit: str = "model",
    timestep: float | None = None,
) -> pd.DataFrame:
    """One row per realisation: the describer's K and the Scenario 2 predictions.

    Parameters
    ----------
    realisations : sequence of int
        Realisation numbers (0 is notebook 05's seeds).
    paths : ProjectPaths
        The project: the published Table 1, and notebook 05's parameters
        (:func:`hapnb.pipeline.notebook_parameters`).
    force_limit : {"model", "driver"}, default="model"
        The ReFlex's force limit: the model's, or the driver's (a what-if).
    timestep : float, optional
        The ReFlex's time step, s (a what-if; :func:`hapnb.sim.reflex.at_timestep`). None:
        the model's own.

    Returns
    -------
    DataFrame
        ``realisation``, ``force_limit``, ``timestep_s``, ``dataset_seed``, ``elbow_k``,
        ``k_used``, ``adjusted_rand_index`` (against the published Table 1), ``bank_agreement``,
        ``correct`` and ``mean_grasps`` (Scenario 2), ``mean_grasps_without`` (exact
        measurements), ``gave_up_trials``, ``scenario1_correct`` (fresh grasps at the
        known poses) and ``ig_start_pose`` (IG's own first pose; every run starts at Pose 1).
    """
    if any(int(r) < 0 for r in realisations):
        raise ValueError(f"realisations must be >= 0; got {list(realisations)}")
    _hand(force_limit, timestep)  # refused before any work
    published = load_published_labels(paths.external / "xia2021_table1_labels.csv")
    parameters = notebook_parameters(paths, NOTEBOOK)
    rows = [
        _realisation(int(r), published, parameters, force_limit, timestep) for r in realisations
    ]
    return pd.DataFrame(rows)


def main(argv: Sequence[str] | None = None) -> None:
    """Print the spread (and write it as CSV with ``--out``)."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--realisations", type=int, default=4, help="how many, from 0")
    parser.add_argument("--root", default=None, help="project root (found from the cwd by default)")
    parser.add_argument("--out", help="CSV file to write")
    parser.add_argument(
        "--force-limit",
        choices=FORCE_LIMITS,
        default="model",
        help="the ReFlex's force limit: the model's (default) or the driver's (a what-if)",
    )
    parser.add_argument(
        "--timestep",
        type=float,
        default=None,
        help=f"the ReFlex's time step, s (default: the model's {REFLEX_TIMESTEP:g}; a what-if)",
    )
    args = parser.parse_args(argv)
    if args.realisations < 1:
        parser.error(f"--realisations must be >= 1; got {args.realisations}")
    if args.out:
        try:
            check_output_path(args.out, "--out")
        except ValueError as err:
            parser.error(str(err))
    if args.timestep is not None:
        try:
            _hand(args.force_limit, args.timestep)
        except ValueError as err:
            parser.error(f"--timestep: {err}")
    try:
        paths = ProjectPaths.discover(args.root)
    except (FileNotFoundError, ValueError) as err:
        parser.error(f"--root: {err}")
    table = prediction_spread(range(args.realisations), paths, args.force_limit, args.timestep)
    print(table.round(4).to_string(index=False))
    summary = table[["elbow_k", "k_used", "correct", "mean_grasps"]].agg(
        ["mean", "std", "min", "max"]
    )
    print(summary.round(4).to_string())
    if args.out:
        write_csv(table, Path(args.out))


if __name__ == "__main__":
    main()
