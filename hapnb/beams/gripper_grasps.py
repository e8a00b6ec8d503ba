"""How the beam gripper's fingers end a grasp: their postures, and where they touch the section.

Two questions a roboticist asks of the grasps, measured from the settled MuJoCo state:

* **Does the distal phalanx wrap after the proximal one stops?** :func:`grasp_postures`
  reads each finger's two joint angles at the end of the stroke: a power grasp closes the
  proximal phalanx on the member first, then curls the distal one round it.
* **Which part of the section do the fingers touch?** The share of a grasp's contacts that
  lie on a corner of the section's convex hull. A grasp that touches the hull's corners
  alone cannot tell two sections with the same hull apart, nor one section from itself
  turned by a symmetry of its hull: the I sections' hull is a square, the same after a
  quarter turn, while the section is not (:func:`quarter_turns`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd
from scipy.spatial import ConvexHull

from hapnb.beams.dataset import collected_aoas
from hapnb.io.schema import sensor_columns_of
from hapnb.sim import load_catalogue, simulate_grasps
from hapnb.sim.convex import Circle
from hapnb.sim.hands import Hand
from hapnb.sim.simulate import settle_grasps
from hapnb.sim.soft_gripper import soft_gripper

__all__ = [
    "CLOSED_DEG",
    "CORNER_MM",
    "LIMIT_DEG",
    "grasp_postures",
    "hull_corners",
    "postures_summary",
    "quarter_turns",
]

#: A contact this close to a corner of the section's convex hull (mm) is on that corner.
CORNER_MM = 1.5
#: A joint this close to its upper limit (degrees) is at the limit.
LIMIT_DEG = 1.0
#: A proximal joint bent further than this (degrees) has closed on the member.
CLOSED_DEG = 10.0


def hull_corners(object_id: Any, catalogue: str = "beams-table1") -> np.ndarray:
    """The corners of a member's section hull, shape (n, 2), mm, in the member's frame.

    Raises
    ------
    ValueError
        For a member with a round piece (its hull has no corners).
    """
    obj = load_catalogue(catalogue).object(object_id)
    points = []
    for pieces in obj.pieces:
        for piece in pieces:
            if isinstance(piece, Circle):
                raise ValueError(f"member {object_id!r} has a round piece: its hull has no corners")
            points.append(np.asarray(piece.vertices, dtype=float))
    cloud = np.vstack(points)
    return cloud[ConvexHull(cloud).vertices]


def grasp_postures(hand: Hand | None = None, catalogue: str = "beams-table1") -> pd.DataFrame:
    """Each finger's joint angles at the end of every noise-free grasp of the collected pairs.

    Returns
    -------
    DataFrame
        One row per (member, AoA, finger): ``object``, ``pose``, ``finger``,
        ``proximal_deg`` and ``distal_deg`` (the first and the last joint of the finger),
        ``distal_at_limit`` (within :data:`LIMIT_DEG` of its upper limit), and per grasp
        ``corner_share``, the share of its contacts within :data:`CORNER_MM` of a corner of
        the section's hull (NaN for a grasp without contact).
    """
    hand = hand or soft_gripper()
    cat = load_catalogue(catalogue)
    rows = []
    for obj in cat.objects:
        aoas = np.asarray(collected_aoas(obj.aoa_collected), dtype=float)
        settled = settle_grasps(
            cat, hand, obj.id, np.zeros(len(aoas), dtype=int), aoas, np.zeros((len(aoas), 2))
        )
        corners = hull_corners(obj.id, catalogue)
        for i, aoa in enumerate(aoas):
            points = settled.contacts[i]
            if len(points):
                gap = np.linalg.norm(points[:, None, :2] - corners[None], axis=-1).min(axis=1)
                share = float((gap < CORNER_MM).mean())
            else:
                share = float("nan")
            for k, finger in enumerate(hand.fingers):
                q = np.degrees(settled.qpos[i, settled.scene.joint_qpos[k]])
                rows.append(
                    {
                        "object": obj.id,
                        "pose": float(aoa),
                        "finger": finger.name,
                        "proximal_deg": float(q[0]),
                        "distal_deg": float(q[-1]),
                        "distal_at_limit": bool(q[-1] >= finger.links[-1].range_deg[1] - LIMIT_DEG),
                        "corner_share": share,
                    }
                )
    return pd.DataFrame(rows)


def quarter_turns(
    beams: Sequence[Any] = ("I50", "I75", "SQ51"),
    hand: Hand | None = None,
    catalogue: str = "beams-table1",
) -> pd.DataFrame:
    """How differently each member reads at an AoA and a quarter turn later (noise-free).

    Returns
    -------
    DataFrame
        One row per member: ``object``, ``largest_difference`` (the largest FSR difference,
        counts, between an AoA and the AoA 90 degrees on, over all 36), ``at_0_and_90``
        (the same at 0 and 90 degrees) and ``identical`` (AoAs that read exactly as a
        quarter turn on).
    """
    hand = hand or soft_gripper()
    frame = simulate_grasps(catalogue, hand, objects=list(beams))
    cols = sensor_columns_of(frame)
    rows = []
    for beam in beams:
        sub = frame[frame["object"] == beam]
        by_angle = {
            round(a) % 360: r for a, r in zip(sub["angle"], sub[cols].to_numpy(), strict=True)
        }
        gap = {a: float(np.abs(r - by_angle[(a + 90) % 360]).max()) for a, r in by_angle.items()}
        rows.append(
            {
                "object": beam,
                "largest_difference": max(gap.values()),
                "at_0_and_90": gap[0],
                "identical": sum(g == 0 for g in gap.values()),
            }
        )
    return pd.DataFrame(rows)


def postures_summary(
    postures: pd.DataFrame,
    turns: pd.DataFrame,
    chain_contacts: pd.DataFrame,
    chain_postures: pd.DataFrame,
    chain_depths: pd.DataFrame,
) -> dict[str, Any]:
    """The figures the report states.

    Parameters
    ----------
    postures, turns : DataFrame
        :func:`grasp_postures` and :func:`quarter_turns` of the default gripper.
    chain_contacts, chain_postures : DataFrame
        :func:`hapnb.beams.gripper_search.contact_table` and :func:`grasp_postures` of the
        chain of support pieces (``soft_gripper(backings="fsr")``) at the same setting.
    chain_depths : DataFrame
        :func:`hapnb.beams.gripper_search.step_depths` of that chain.
    """
    per_grasp = postures.groupby(["object", "pose"], sort=False)["corner_share"].first()
    return {
        "chain_mean_pressed": float(chain_contacts["pressed"].mean()),
        "chain_both_phalanges_share": float(chain_contacts["both_phalanges"].mean()),
        "chain_max_penetration_mm": float(chain_contacts["penetration_mm"].max()),
        "chain_proximal_opened_share": float((chain_postures["proximal_deg"] < 0).mean()),
        "chain_step_member_depth_mm": float(chain_depths["member_depth_mm"].max()),
        "chain_step_finger_overlap_mm": float(chain_depths["finger_overlap_mm"].max()),
        "n_fingers": len(postures),
        "mean_proximal_deg": float(postures["proximal_deg"].mean()),
        "mean_distal_deg": float(postures["distal_deg"].mean()),
        "proximal_opened_share": float((postures["proximal_deg"] < 0).mean()),
        "proximal_over_10_share": float((postures["proximal_deg"] > CLOSED_DEG).mean()),
        "closed_deg": CLOSED_DEG,
        "distal_at_limit_share": float(postures["distal_at_limit"].mean()),
        # None for a member no grasp touches.
        "corner_share_by_beam": {
            str(k): None if np.isnan(v) else float(v)
            for k, v in per_grasp.groupby(level="object").mean().items()
        },
        "quarter_turns": {
            str(r["object"]): {
                "largest_difference": float(r["largest_difference"]),
                "at_0_and_90": float(r["at_0_and_90"]),
                "identical": int(r["identical"]),
            }
            for _, r in turns.iterrows()
        },
        "corner_mm": CORNER_MM,
    }
