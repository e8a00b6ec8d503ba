"""One grasp stepped by hand, every step checked: the depths the settled state cannot show.

:func:`hapnb.sim.simulate.settle_grasps` reads a grasp once it has settled; a link that
sinks into a member or into the other finger on the way and comes back out leaves no trace
there. :func:`trace_grasp` runs the same grasp (the same scene, initial state, servo ramp
and mount) with :func:`mujoco.mj_step`, one step at a time over the whole closing ramp and
hold, and records at every step the deepest overlap between the hand and the object and
between links of different fingers.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np
import pandas as pd

from . import cache
from .catalogue import Catalogue, load_catalogue
from .hand_names import get_hand
from .hands import Hand
from .scene import Scene, build_scene
from .settling import _STATE
from .simulate import _GraspSetup

__all__ = ["GraspTrace", "start_grasp", "static_stiffness", "step_depths", "trace_grasp"]

_MM = 1e-3


@dataclass(frozen=True)
class GraspTrace:
    """The per-step depths of one grasp, mm.

    Attributes
    ----------
    object_depth_mm : ndarray of shape (n_step,)
        Deepest overlap of a hand geom with the object at each step (0 without contact).
    object_excess_mm : ndarray of shape (n_step,)
        Deepest overlap with the object beyond the pad's own compression at each step: each
        contact's depth less its normal force over its force per indentation at rest
        (MuJoCo's ``K d / R`` of its normal row: :func:`static_stiffness`); a contact the
        solver does not hold counts whole.
    finger_depth_mm : ndarray of shape (n_step,)
        Deepest overlap between links of different fingers at each step.
    palm_depth_mm : ndarray of shape (n_step,) or None
        Deepest overlap between a link and the palm at each step (a hand with
        ``palm_collision``; None for one without).
    """

    object_depth_mm: np.ndarray
    object_excess_mm: np.ndarray
    finger_depth_mm: np.ndarray
    palm_depth_mm: np.ndarray | None = None


def static_stiffness(data: mujoco.MjData, contact: int) -> float:
    """A contact's force per indentation at rest, N/m: ``K d / R`` of its normal row.

    MuJoCo's soft constraint at rest pushes with ``K d r / R`` at a violation r, K the
    reference stiffness, d the impedance and R the regulariser (``efc_KBIP``, ``efc_R``).
    A material contact (:func:`hapnb.sim.scene.material_contact`) sets it to the pair's
    stiffness. NaN for a contact the solver does not hold.
    """
    row = int(data.contact.efc_address[contact])
    if row < 0:
        return float("nan")
    k, _b, impedance, _p = data.efc_KBIP[row]
    return float(k * impedance / data.efc_R[row])


def start_grasp(
    catalogue: str | Catalogue, hand: str | Hand, object_id: Any, angle_deg: float
) -> tuple[Scene, mujoco.MjData, np.ndarray]:
    """One noise-free grasp set up to be stepped by hand, as the simulator starts it.

    The scene, its data in the grasp's initial state with the mount placed, and the servo
    targets of every step of the closing ramp and hold, shape (n_step, n_fingers): step
    ``t`` sets ``data.ctrl[scene.actuator_ids] = ctrl[t]`` and calls :func:`mujoco.mj_step`.

    Parameters
    ----------
    catalogue, hand, object_id, angle_deg
        As for :func:`trace_grasp`.
    """
    cat = load_catalogue(catalogue)
    scene = build_scene(cat, object_id, get_hand(hand))
    data = mujoco.MjData(scene.model)
    setup = _GraspSetup.of(
        scene, cat, data, np.zeros(1, dtype=int), np.array([float(angle_deg)]), np.zeros((1, 2))
    )
    mujoco.mj_setState(scene.model, data, setup.state0, _STATE)
    data.mocap_pos[scene.mocap_id] = setup.mocap_pos[0]
    data.mocap_quat[scene.mocap_id] = setup.mocap_quat[0]
    return scene, data, setup.ctrl


def trace_grasp(
    catalogue: str | Catalogue, hand: str | Hand, object_id: Any, angle_deg: float
) -> GraspTrace:
    """Step one noise-free grasp at approach angle ``angle_deg`` and record its depths.

    Parameters
    ----------
    catalogue, hand
        As for :func:`hapnb.sim.simulate_grasps`.
    object_id : object
        The object (or member).
    angle_deg : float
        Approach angle, degrees (height band 0).

    Returns
    -------
    GraspTrace
    """
    scene, data, ctrl = start_grasp(catalogue, hand, object_id, angle_deg)
    model, the_hand = scene.model, scene.hand
    finger_of = np.full(model.ngeom, -1)
    for k, f in enumerate(the_hand.fingers):
        for j in range(len(f.links)):
            finger_of[model.geom_bodyid == model.body(f"{f.name}_l{j}").id] = k
    is_object = np.zeros(model.ngeom, dtype=bool)
    is_object[scene.object_geoms] = True
    is_hand = np.zeros(model.ngeom, dtype=bool)
    is_hand[scene.hand_geoms] = True
    is_palm = np.zeros(model.ngeom, dtype=bool)
    is_palm[model.geom("palm").id] = True
    n_step = len(ctrl)
    object_depth = np.zeros(n_step)
    object_excess = np.zeros(n_step)
    wrench = np.zeros(6)
    finger_depth = np.zeros(n_step)
    palm_depth = np.zeros(n_step)
    for t in range(n_step):
        data.ctrl[scene.actuator_ids] = ctrl[t]
        mujoco.mj_step(model, data)
        ncon = data.ncon
        if not ncon:
            continue
        pair = data.contact.geom[:ncon]
        depth = -data.contact.dist[:ncon] / _MM
        a, b = pair[:, 0], pair[:, 1]
        on_object = (is_object[a] & is_hand[b]) | (is_object[b] & is_hand[a])
        between = (finger_of[a] >= 0) & (finger_of[b] >= 0) & (finger_of[a] != finger_of[b])
        if on_object.any():
            object_depth[t] = max(float(depth[on_object].max()), 0.0)
            for c in np.flatnonzero(on_object & (depth > 0.0)):
                mujoco.mj_contactForce(model, data, int(c), wrench)
                stiffness = static_stiffness(data, int(c))
                compression = wrench[0] / stiffness / _MM if stiffness > 0.0 else 0.0
                object_excess[t] = max(object_excess[t], float(depth[c]) - compression)
        if between.any():
            finger_depth[t] = max(float(depth[between].max()), 0.0)
        on_palm = (is_palm[a] & (finger_of[b] >= 0)) | (is_palm[b] & (finger_of[a] >= 0))
        if on_palm.any():
            palm_depth[t] = max(float(depth[on_palm].max()), 0.0)
    palm = palm_depth if the_hand.palm_collision else None
    return GraspTrace(object_depth, object_excess, finger_depth, palm)


def step_depths(
    catalogue: str | Catalogue, hand: str | Hand, grasps: Iterable[tuple[Any, float]]
) -> pd.DataFrame:
    """The deepest overlap at any step of each grasp (:func:`trace_grasp`), one row per grasp.

    Parameters
    ----------
    catalogue, hand
        As for :func:`trace_grasp`.
    grasps : iterable of (object, float)
        Each grasp's object (or member) and approach angle, degrees.

    Returns
    -------
    DataFrame
        ``object``, ``angle_deg``, ``object_depth_mm`` (with the object),
        ``object_excess_mm`` (with the object, beyond the pad's own compression: see
        :class:`GraspTrace`), ``finger_overlap_mm`` (between fingers) and ``palm_overlap_mm`` (a link in the palm;
        NaN for a hand without ``palm_collision``).

    Notes
    -----
    With ``HAPNB_SIM_CACHE`` set, the table is cached as the simulated datasets are
    (:mod:`hapnb.sim.cache`), keyed by the catalogue, the hand, the grasps and the
    simulator's source.
    """
    cat, the_hand = load_catalogue(catalogue), get_hand(hand)
    grasps = [(obj, float(angle)) for obj, angle in grasps]
    folder = cache.cache_dir()
    key = cache.cache_key(cat, the_hand, kind="step_depths", grasps=grasps)
    if folder is not None and (kept := cache.load(folder, key)) is not None:
        return kept
    rows = []
    for obj, angle in grasps:
        trace = trace_grasp(cat, the_hand, obj, angle)
        palm = trace.palm_depth_mm
        rows.append(
            {
                "object": obj,
                "angle_deg": float(angle),
                "object_depth_mm": float(trace.object_depth_mm.max()),
                "object_excess_mm": float(trace.object_excess_mm.max()),
                "finger_overlap_mm": float(trace.finger_depth_mm.max()),
                "palm_overlap_mm": float(palm.max()) if palm is not None else float("nan"),
            }
        )
    table = pd.DataFrame(rows)
    if folder is not None:
        cache.store(folder, key, table)
    return table
