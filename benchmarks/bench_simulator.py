"""Benchmark: simulated grasps per second, for both hands.

Run with ``nox -s benchmark``. Times ``simulate_grasps`` on the full catalogue
(best of several runs after a warm-up) and prints grasps per second; the
goal for the ReFlex-like hand is at least 10,000 per second on this machine.
"""

from __future__ import annotations

import argparse
import time

from hapnb.sim import Noise, load_catalogue, simulate_grasps


def rate(catalogue: str, hand: str, repeats: int, runs: int) -> float:
    """Best grasps per second over ``runs`` runs."""
    cat = load_catalogue(catalogue)
    noise = Noise(orientation_error=20, sensor_noise=5, encoder_noise=0.5)
    simulate_grasps(cat, hand, repeats=1, noise=noise)  # warm-up: sections and caches
    best = float("inf")
    n = 0
    for seed in range(runs):
        start = time.perf_counter()
        frame = simulate_grasps(cat, hand, repeats=repeats, noise=noise, seed=seed)
        best = min(best, time.perf_counter() - start)
        n = len(frame)
    return n / best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=30)
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    for catalogue, hand in (
        ("xia2021-objects", "reflex-takktile"),
        ("beams-table1", "soft-gripper"),
    ):
        r = rate(catalogue, hand, args.repeats, args.runs)
        print(f"{hand:16s} on {catalogue:16s}: {r:10,.0f} grasps/s")
    print("goal: >= 10,000 grasps/s for reflex-takktile")


if __name__ == "__main__":
    main()
