"""A synthetic grasp table shaped like a researcher's own file (not the simulator).

Each (object, pose) draws its grasps around one of a few prototype sensor
vectors, so clusters are shared between objects as in the papers' tables.
Used by the tests and by benchmarks/bench_describer.py.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

POSE_NAMES = ("top", "side", "back", "front", "bottom", "left", "right", "under")


def make_grasps(
    *,
    n_objects: int = 10,
    n_poses: int = 5,
    n_trials: int = 20,
    n_sensors: int = 12,
    n_prototypes: int = 13,
    extra_trials: dict[int, int] | None = None,
    noise: float = 2.0,
    seed: int = 0,
) -> pd.DataFrame:
    """One row per grasp: object (str), pose (str, not in sorted order), trial, s01.. sensors.

    ``extra_trials`` maps an object index to extra trials it gets at every pose.
    """
    rng = np.random.default_rng(seed)
    prototypes = rng.uniform(0, 100, size=(n_prototypes, n_sensors))
    poses = [POSE_NAMES[i] if i < len(POSE_NAMES) else f"pose{i}" for i in range(n_poses)]
    assignment = rng.integers(0, n_prototypes, size=(n_objects, n_poses))
    extra = extra_trials or {}
    rows = []
    for o in range(n_objects):
        for p, pose in enumerate(poses):
            for t in range(n_trials + extra.get(o, 0)):
                reading = prototypes[assignment[o, p]] + rng.normal(0, noise, n_sensors)
                rows.append(
                    {"object": f"obj-{o:02d}", "pose": pose, "trial": t}
                    | {f"s{j + 1:02d}": float(v) for j, v in enumerate(reading)}
                )
    return pd.DataFrame(rows)
