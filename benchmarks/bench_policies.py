"""Benchmark: the expected-information-gain policy against the optimum, and pose-choice cost.

Run with ``nox -s benchmark``.

1. With exact measurements, the average grasps of the EIG policy (and of
   Algorithm 1's IG policy) divided by the optimum's (the exhaustive search
   of :func:`hapnb.references.optimal_policy`), on the published Table 1 and
   on many seeded random label tables.
2. The time of one pose choice as the object set grows (100 to 10,000
   objects, 16 to 1,000 poses, 50 clusters), for the EIG policy (exact
   measurements) and for Algorithm 1, measured side by side, with the growth
   exponent fitted over the object counts.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from hapnb.datasets import load_published_labels
from hapnb.identification import exact_measure
from hapnb.information import choose_pose_ig
from hapnb.references import optimal_policy
from hapnb.strategies import (
    EIGPolicy,
    EliminationIdentifier,
    IGPolicy,
    expected_information_gain_exact,
    run,
)


def mean_grasps(labels: np.ndarray, policy: object) -> float:
    """Average grasps of ``policy`` with hard elimination and exact measurements."""
    measure = exact_measure(labels)
    rng = np.random.default_rng(0)
    n_obj, n_pose = labels.shape
    return float(
        np.mean(
            [
                run(
                    EliminationIdentifier(labels),
                    policy,
                    measure,
                    o,
                    rng,
                    n_actions=n_pose,
                    budget=n_pose,
                ).grasps
                for o in range(n_obj)
            ]
        )
    )


def ratios(labels: np.ndarray) -> tuple[float, float]:
    """(EIG / optimum, IG / optimum) average grasps on one table."""
    best = optimal_policy(labels).mean_grasps
    return (
        mean_grasps(labels, EIGPolicy.from_labels(labels)) / best,
        mean_grasps(labels, IGPolicy(labels)) / best,
    )


def best_time(func, repeats: int = 5) -> float:
    """Least wall time of ``repeats`` calls."""
    out = []
    for _ in range(repeats):
        start = time.perf_counter()
        func()
        out.append(time.perf_counter() - start)
    return min(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--tables", type=int, default=200)
    args = parser.parse_args()

    table1 = load_published_labels().to_numpy()
    eig, ig = ratios(table1)
    print(f"published Table 1: EIG / optimum = {eig:.4f}, IG / optimum = {ig:.4f}")
    rng = np.random.default_rng(2021)
    # Families: few clusters (hard, many ties) and a Table-1-like size.
    for n_objects, n_poses, n_clusters in ((20, 8, 3), (23, 16, 4), (23, 16, 10)):
        found = []
        for _ in range(args.tables):
            labels = rng.integers(0, n_clusters, size=(n_objects, n_poses))
            found.append(ratios(labels))
        found = np.array(found)
        print(
            f"{args.tables} random tables ({n_objects} objects x {n_poses} poses, "
            f"{n_clusters} clusters):"
        )
        for name, col in (("EIG", 0), ("IG", 1)):
            r = found[:, col]
            print(
                f"  {name} / optimum: mean {r.mean():.4f}, worst {r.max():.4f}, "
                f"share within 2%: {np.mean(r <= 1.02):.3f}"
            )

    print("one pose choice (full candidate set), seconds:")
    print(f"  {'objects':>8} {'poses':>6} {'EIG exact':>10} {'IG (Alg. 1)':>12}")
    timings = {}
    for n_poses in (16, 100, 1000):
        for n_objects in (100, 1000, 10_000):
            labels = rng.integers(0, 50, size=(n_objects, n_poses))
            belief = np.full(n_objects, 1.0 / n_objects)
            t_eig = best_time(
                lambda b=belief, t=labels: expected_information_gain_exact(b, t).argmax()
            )
            t_ig = best_time(lambda t=labels: choose_pose_ig(t))
            timings[(n_objects, n_poses)] = (t_eig, t_ig)
            print(f"  {n_objects:>8} {n_poses:>6} {t_eig:>10.5f} {t_ig:>12.5f}")
    for n_poses in (16, 100, 1000):
        t = np.array([timings[(n, n_poses)][0] for n in (100, 1000, 10_000)])
        slope = np.polyfit(np.log10([100, 1000, 10_000]), np.log10(t), 1)[0]
        print(f"  EIG time ~ objects^{slope:.2f} at {n_poses} poses")


if __name__ == "__main__":
    main()
