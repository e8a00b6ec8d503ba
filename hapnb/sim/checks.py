"""The physics checks the reports print, computed from a dataset and its diagnostics."""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from hapnb.io.schema import sensor_columns_of

from .catalogue import Catalogue, load_catalogue
from .hand_names import get_hand
from .simulate import STOPS, settle_grasps
from .trace import step_depths

__all__ = [
    "BOXES",
    "RIGID_KPA",
    "TRACED_ANGLES",
    "box_turn_checks",
    "box_turns",
    "material_response",
    "physics_checks",
    "rigid_objects",
    "step_depth_checks",
]

#: Materials at least this stiff (kPa) count as rigid: glass, ceramic, metal, hard plastic, steel.
RIGID_KPA = 2.0e4
#: An object counts as moved when it slid further than this (mm) or turned more than
#: ``MOVED_DEG`` degrees while the fingers closed.
MOVED_MM = 1.0
MOVED_DEG = 2.0
#: Approach angles (degrees) at which :func:`step_depth_checks` steps each rigid object: the
#: paper's first two and the diagonals between them, where a box meets the fingers on a corner.
TRACED_ANGLES = (0.0, 45.0, 90.0, 135.0)
#: The flat-sided boxes of ``xia2021-objects`` (spray bottle, cuboid can, the two Oral-B
#: bottles): a box grasped off its faces should be turned by the closing fingers.
BOXES = (5, 6, 13, 14)


def box_turns(hand: Any, offset_deg: float) -> np.ndarray:
    """How far each box turns towards the fingers when grasped ``offset_deg`` off its faces.

    Each of :data:`BOXES` at the four poses of height 1, noise-free, with the hand turned
    by ``offset_deg`` more than the pose says. The hand turns by ``-(angle + offset)``, so a
    box turning by ``-offset`` squares up with the fingers: the turn towards them is
    ``-sign(offset) x`` the box's yaw, degrees (``offset_deg`` its full size).

    Returns
    -------
    ndarray of shape (len(BOXES) x 4,)
    """
    if not (np.isfinite(offset_deg) and offset_deg != 0.0):
        raise ValueError(f"offset_deg must be a finite, non-zero angle; got {offset_deg!r}")
    cat, the_hand = load_catalogue("xia2021-objects"), get_hand(hand)
    poses = [cat.pose(p) for p in (1, 2, 3, 4)]
    angles = np.array([p.angle for p in poses]) + offset_deg
    heights = np.array([p.height_index for p in poses])
    turns = []
    for obj in BOXES:
        out = settle_grasps(cat, the_hand, obj, heights, angles, np.zeros((len(poses), 2)))
        turns.append(-np.sign(offset_deg) * out.object_yaw_deg)
    return np.concatenate(turns)


def box_turn_checks(hand: Any, offset_deg: float = 15.0) -> dict[str, float | int]:
    """:func:`box_turns` at ``+offset_deg`` and ``-offset_deg``, summarised.

    Returns
    -------
    dict
        ``offset_deg``, ``n_grasps``, ``mean_turn_deg`` (towards the fingers), its
        ``share_of_offset``, and ``min_turn_deg`` and ``max_turn_deg``.
    """
    turns = np.concatenate([box_turns(hand, offset_deg), box_turns(hand, -offset_deg)])
    return {
        "offset_deg": float(abs(offset_deg)),
        "n_grasps": int(turns.size),
        "mean_turn_deg": float(turns.mean()),
        "share_of_offset": float(turns.mean() / abs(offset_deg)),
        "min_turn_deg": float(turns.min()),
        "max_turn_deg": float(turns.max()),
    }


def _material_of_rows(frame: pd.DataFrame, catalogue: Catalogue) -> pd.DataFrame:
    rows = []
    for o, p in zip(frame["object"], frame["pose"], strict=True):
        m = catalogue.object(o).materials[catalogue.pose(p).height_index]
        rows.append((m.name, m.stiffness))
    return pd.DataFrame(rows, columns=["material", "stiffness_kpa"], index=frame.index)


def physics_checks(
    frame: pd.DataFrame, diagnostics: pd.DataFrame, catalogue: str | Catalogue
) -> dict[str, Any]:
    """Penetration, movement and finger stops over a noise-free dataset.

    Returns
    -------
    dict
        ``n_grasps``; ``deepest_rigid_mm`` and ``deepest_soft_mm`` (hand-object
        interpenetration on rigid and soft material); ``moved_share`` (objects
        that slid over 1 mm or turned over 2 degrees), ``mean_shift_mm``;
        ``standoff_share`` (grasps where the open hand had to stand back to clear
        the object); ``stops`` (finger stops by kind) and ``stall_share``;
        ``mean_pressed`` of ``n_tactile`` (tactile sensors reading above zero in a
        grasp, on average: how much of the hand the object covers);
        ``touching_grasps``, ``pressed_touching`` and ``distal_pressed_touching``: over the
        grasps in which a finger touches the object or the table (the diagnostics'
        ``*_touch`` columns), the sensors reading above zero, all of them and those on
        distal links (columns with ``_distal_``) only.
    """
    cat = load_catalogue(catalogue)
    mats = _material_of_rows(frame, cat)
    rigid = mats["stiffness_kpa"] >= RIGID_KPA
    pen = diagnostics["penetration_mm"]
    stops = pd.concat([diagnostics[c] for c in diagnostics.columns if c.endswith("_stop")])
    moved = (diagnostics["object_shift_mm"] > MOVED_MM) | (
        diagnostics["object_yaw_deg"].abs() > MOVED_DEG
    )
    counts = stops.value_counts()
    tactile = [c for c in sensor_columns_of(frame) if not c.endswith("_angle")]
    on = frame[tactile].to_numpy(dtype=float) > 0
    pressed = on.sum(axis=1)
    distal = on[:, ["_distal_" in c for c in tactile]].sum(axis=1)
    touch_cols = [c for c in diagnostics.columns if c.endswith("_touch")]
    touching = diagnostics[touch_cols].to_numpy(dtype=bool).any(axis=1)
    return {
        "n_grasps": len(frame),
        "deepest_rigid_mm": float(pen[rigid].max()) if rigid.any() else 0.0,
        "deepest_soft_mm": float(pen[~rigid].max()) if (~rigid).any() else 0.0,
        "moved_share": float(moved.mean()),
        "mean_shift_mm": float(diagnostics["object_shift_mm"].mean()),
        "standoff_share": float((diagnostics["standoff_mm"] > 0).mean()),
        "stops": {k: int(counts.get(k, 0)) for k in STOPS},
        "stall_share": float(counts.get("stall", 0) / len(stops)),
        "mean_pressed": float(pressed.mean()),
        "n_tactile": len(tactile),
        "touching_grasps": int(touching.sum()),
        "pressed_touching": float(pressed[touching].mean()) if touching.any() else 0.0,
        "distal_pressed_touching": float(distal[touching].mean()) if touching.any() else 0.0,
    }


def material_response(
    frame: pd.DataFrame, diagnostics: pd.DataFrame, catalogue: str | Catalogue
) -> pd.DataFrame:
    """Force over indentation by material, beside the catalogue's stiffness.

    Over grasps with contact: the mean summed normal force (N), the mean
    force-weighted indentation (mm) and their ratio (N/mm).
    """
    cat = load_catalogue(catalogue)
    mats = _material_of_rows(frame, cat)
    touched = diagnostics["contact_force_n"] > 0
    table = (
        pd.concat([mats, diagnostics[["contact_force_n", "indentation_mm"]]], axis=1)[touched]
        .groupby(["material", "stiffness_kpa"], as_index=False)
        .agg(
            grasps=("contact_force_n", "size"),
            force_n=("contact_force_n", "mean"),
            indentation_mm=("indentation_mm", "mean"),
        )
    )
    table["force_per_mm"] = table["force_n"] / table["indentation_mm"].where(
        table["indentation_mm"] > 0
    )
    return table.sort_values("stiffness_kpa").reset_index(drop=True)


def rigid_objects(catalogue: str | Catalogue) -> list[Any]:
    """The objects made of rigid materials only (every height at least :data:`RIGID_KPA`)."""
    cat = load_catalogue(catalogue)
    return [obj.id for obj in cat.objects if all(m.stiffness >= RIGID_KPA for m in obj.materials)]


def step_depth_checks(
    catalogue: str | Catalogue, hand: Any, angles: tuple[float, ...] = TRACED_ANGLES
) -> dict[str, Any]:
    """The deepest overlaps at any step of every rigid object's grasps (height band 0).

    Each rigid object (:func:`rigid_objects`) at each angle, stepped one step at a time
    (:func:`hapnb.sim.trace.step_depths`): the settled state of :func:`physics_checks` does
    not show a link that sinks in on the way and comes back out.

    Returns
    -------
    dict
        ``n_traces``; ``deepest_rigid_mm`` with its ``deepest_object`` and
        ``deepest_angle_deg``; ``over_1mm`` (traces deeper than 1 mm);
        ``deepest_excess_mm`` and ``excess_over_1mm``, the same beyond the pad's own
        compression (:attr:`hapnb.sim.trace.GraspTrace.object_excess_mm`);
        ``finger_overlap_mm`` and ``palm_overlap_mm`` (the deepest overlap of the hand with
        itself).
    """
    grasps = [(obj, a) for obj in rigid_objects(catalogue) for a in angles]
    depths = step_depths(catalogue, hand, grasps)
    worst = int(depths["object_depth_mm"].to_numpy().argmax())
    return {
        "n_traces": len(depths),
        "deepest_rigid_mm": float(depths["object_depth_mm"].iloc[worst]),
        "deepest_object": grasps[worst][0],
        "deepest_angle_deg": float(grasps[worst][1]),
        "over_1mm": int((depths["object_depth_mm"] > 1.0).sum()),
        "deepest_excess_mm": float(depths["object_excess_mm"].max()),
        "excess_over_1mm": int((depths["object_excess_mm"] > 1.0).sum()),
        "finger_overlap_mm": float(depths["finger_overlap_mm"].max()),
        "palm_overlap_mm": float(depths["palm_overlap_mm"].max()),
    }
