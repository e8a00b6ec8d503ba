"""Benchmark: the vectorised IG pose choice against the literal transcription of eq. 11.

Run with ``nox -s benchmark`` (or ``python benchmarks/bench_information_gain.py``).
Both are timed side by side in one run on the same seeded random label table,
so the ratio is what to read; absolute times depend on the machine's load.
Then the vectorised choice alone is timed on 10,000 objects x 1,000 poses with
50 clusters. Last, the expected information gain under a learnt likelihood
(:class:`hapnb.strategies.gains.InformationGain`, what EIG and the sampled rollout
call at every decision) against the joint written out, on the shapes of both
studies.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
from scipy.special import xlogy

from hapnb.strategies.gains import InformationGain, choose_pose_ig

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from reference_eq11 import choose_pose_loop  # the tests' literal transcription


def best_of(func: Callable[[], object], repeats: int) -> float:
    """Least wall time of ``repeats`` calls, in seconds."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        func()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--objects", type=int, default=1000)
    parser.add_argument("--poses", type=int, default=250)
    parser.add_argument("--clusters", type=int, default=50)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)

    labels = rng.integers(0, args.clusters, size=(args.objects, args.poses))
    as_lists = labels.tolist()
    assert choose_pose_ig(labels) == choose_pose_loop(as_lists)
    loop = best_of(lambda: choose_pose_loop(as_lists), 1)
    vec = best_of(lambda: choose_pose_ig(labels), 20)
    print(f"pose choice on {args.objects} objects x {args.poses} poses, {args.clusters} clusters:")
    print(f"  literal eq. 11 loops : {loop:10.4f} s")
    print(f"  vectorised           : {vec:10.6f} s")
    print(f"  ratio (loop / vectorised): {loop / vec:,.0f}x")

    big = rng.integers(0, 50, size=(10_000, 1_000))
    choose_pose_ig(big)  # warm-up
    t_big = best_of(lambda: choose_pose_ig(big), 10)
    print("vectorised pose choice on 10,000 objects x 1,000 poses, 50 clusters:")
    print(f"  best of 10: {t_big:.4f} s (goal: < 0.1 s)")

    print("expected information gain of every action under a learnt likelihood:")
    for name, shape in (("objects", (16, 23, 160)), ("beams", (36, 324, 200))):
        lik = rng.dirichlet(np.full(shape[2], 0.1), size=shape[:2])
        belief = rng.dirichlet(np.ones(shape[1]))
        gain = InformationGain(lik)

        def joint(lik: np.ndarray = lik, belief: np.ndarray = belief) -> np.ndarray:
            j = belief[None, :, None] * lik
            m = j.sum(axis=1)
            cond = -(xlogy(lik, lik) * belief[None, :, None]).sum(axis=(1, 2))
            return (-xlogy(m, m).sum(axis=1) - cond) / np.log(2)

        assert np.allclose(joint(), gain(belief), atol=1e-12)
        t_joint = best_of(joint, 20)
        t_gain = best_of(lambda gain=gain, belief=belief: gain(belief), 20)
        print(
            f"  {name:8s} {shape}: joint {t_joint * 1e3:7.3f} ms, InformationGain "
            f"{t_gain * 1e3:7.3f} ms (ratio {t_joint / t_gain:.0f}x)"
        )


if __name__ == "__main__":
    main()
