"""Simulate batches of grasps in MuJoCo: (catalogue, hand, poses, repeats, noise, seed) -> table.

Every grasp is one MuJoCo rollout of the scene of :mod:`hapnb.sim.scene`: the
hand's mount is placed for the pose (height, approach angle, this grasp's
orientation error, offset and jitter), the tendon servos are ramped from the
open to the closed pose, and the state is read once the grasp has settled (its
fingers and the object still, see :data:`hapnb.sim.settling.SETTLE_SPEED`) or its longest
hold is over. A batch is cut into work units of one object's grasps, which threads run
side by side (:func:`_settle_batch`); a unit's grasps run together in
:func:`mujoco.rollout.rollout`, in chunks of simulated time between which the settled
grasps are set aside, their common swing through free space run once
(:mod:`hapnb.sim.settling`).

The output follows :mod:`hapnb.io.schema`: one row per grasp, columns ``object``,
``pose``, ``height``, ``angle``, ``trial`` and one column per sensor of the
hand (:attr:`hapnb.sim.hands.Hand.sensor_columns`); encoders in degrees,
TakkTile pressures in kPa, FSR readings in integer 10-bit counts.

All uncertainty is explicit in :class:`hapnb.sim.Noise` (the same fields as the
planar engine's; the orientation error turns the object about its vertical axis
relative to the hand), and all randomness comes from
one seeded generator, drawn in a fixed order, so a seed gives the same table
twice; with every noise level at zero no random number changes the result.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np
import pandas as pd
from scipy.special import erf as _erf
from tqdm.auto import tqdm

from hapnb.checks import check_int

from . import cache as _cache
from .catalogue import Catalogue, load_catalogue
from .hand_names import get_hand
from .hands import Hand
from .noise import Noise, placement_draws
from .scene import Scene, build_scene, grasp_height
from .settling import _STATE, _finger_speed, _object_speed, _roll_until_settled

__all__ = ["STOPS", "SettledGrasp", "settle_grasps", "simulate_grasps"]

#: What stopped a finger: its servo at the torque limit while touching, a joint limit, the end
#: of the actuator's stroke (``Hand.drive == "stroke"``), its servo at the torque limit
#: against the hand itself (the palm or another finger, for a hand with ``palm_collision``
#: or ``finger_collision``), or none of them.
STOPS = ("torque", "joint_limit", "stall", "stroke", "hand")

_MM = 1e-3


@dataclass(frozen=True)
class SettledGrasp:
    """The settled MuJoCo state of grasps of one object, and what it says.

    Attributes
    ----------
    scene : Scene
        The scene they ran in.
    qpos : ndarray of shape (n, nq)
        Final joint positions.
    mocap_pos, mocap_quat : ndarray of shape (n, 3), (n, 4)
        The mount's pose in each grasp.
    pad_force : ndarray of shape (n, n_pads)
        Normal force on each pad, N.
    proximal, spool : ndarray of shape (n, n_fingers)
        First-joint angle and tendon length (sum of the joint angles), degrees.
    penetration_mm : ndarray of shape (n,)
        Deepest interpenetration of hand and object, mm (0 without contact).
    indentation_mm : ndarray of shape (n,)
        Contact-force-weighted mean interpenetration, mm: how far the fingers sink in.
    contact_force_n : ndarray of shape (n,)
        Sum of the normal forces between hand and object, N.
    object_shift_mm, object_yaw_deg : ndarray of shape (n,)
        How far the object moved on the table, and how much it turned.
    standoff_mm : ndarray of shape (n,)
        How far the hand stood back from its set distance so that the open
        fingers cleared the object (0 for most grasps).
    stops : ndarray of shape (n, n_fingers) of str
        What stopped each finger (:data:`STOPS`).
    touching : ndarray of shape (n, n_fingers) of bool
        Whether each finger ends touching the object or the table (within 0.5 mm).
    finger_speed : ndarray of shape (n, n_fingers)
        Each finger's fastest joint at the end, rad/s.
    object_speed : ndarray of shape (n,)
        The object's speed at the end, m/s (0 for a fixed member).
    duration_s : ndarray of shape (n,)
        Simulated time until the grasp settled (or its time ran out), s.
    contacts : list of ndarray
        Per grasp, the world positions (mm) of hand-object contacts.
    contact_geoms : list of ndarray of int
        Per grasp, the hand geom of each of those contacts (a link or a fingertip).
    """

    scene: Scene
    qpos: np.ndarray
    mocap_pos: np.ndarray
    mocap_quat: np.ndarray
    pad_force: np.ndarray
    proximal: np.ndarray
    spool: np.ndarray
    penetration_mm: np.ndarray
    indentation_mm: np.ndarray
    contact_force_n: np.ndarray
    object_shift_mm: np.ndarray
    object_yaw_deg: np.ndarray
    standoff_mm: np.ndarray
    stops: np.ndarray
    touching: np.ndarray
    finger_speed: np.ndarray
    object_speed: np.ndarray
    duration_s: np.ndarray
    contacts: list[np.ndarray]
    contact_geoms: list[np.ndarray]


def _near(
    model: mujoco.MjModel, data: mujoco.MjData, geoms: list[int], others: np.ndarray, within: float
) -> bool:
    """Whether any of ``geoms`` lies within ``within`` metres of any of ``others``."""
    fromto = np.zeros(6)
    for g in geoms:
        for o in others:
            if mujoco.mj_geomDistance(model, data, g, int(o), within, fromto) < within:
                return True
    return False


def _phi(x: np.ndarray) -> np.ndarray:
    """Standard normal CDF."""
    return 0.5 * (1.0 + _erf(x / math.sqrt(2.0)))


def _hertz_half_width(force: float, radius: float, modulus: float, length: float) -> float:
    """Half-width (m) of the contact strip of a cylinder pressed on a flat (Hertz line contact).

    ``b = sqrt(4 F R / (pi L E*))`` for a normal force F (N) over a contact length L (m),
    the cylinder's radius R (m) and the pair's effective modulus E* (Pa): a softer object
    spreads the same force over a wider strip. 0 for a flat side (R infinite: its contact
    is the several points of the face's overlap) or a rigid pair.
    """
    if not (math.isfinite(radius) and math.isfinite(modulus)) or force <= 0.0:
        return 0.0
    return math.sqrt(4.0 * force * radius / (math.pi * length * modulus))


def _yaw_quat(yaw: np.ndarray) -> np.ndarray:
    return np.column_stack(
        [np.cos(yaw / 2), np.zeros_like(yaw), np.zeros_like(yaw), np.sin(yaw / 2)]
    )


def _mount(
    yaw: np.ndarray, u: np.ndarray, v: np.ndarray, height: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Mocap position (m) and quaternion of the mount at hand-frame (u, v) mm, turned by yaw."""
    c, s = np.cos(yaw), np.sin(yaw)
    pos = np.column_stack([c * u - s * v, s * u + c * v, height]) * _MM
    return pos, _yaw_quat(np.atleast_1d(yaw))


def _standoff(
    scene: Scene,
    data: mujoco.MjData,
    state0: np.ndarray,
    yaw: np.ndarray,
    heights: np.ndarray,
    offset_mm: np.ndarray,
    step_mm: float = 4.0,
    max_steps: int = 20,
) -> np.ndarray:
    """How far (mm) each grasp's open hand must stand back so that it clears the object."""
    model = scene.model
    is_object = np.zeros(model.ngeom, dtype=bool)
    is_object[scene.object_geoms] = True
    is_hand = np.zeros(model.ngeom, dtype=bool)
    is_hand[scene.hand_geoms] = True
    out = np.zeros(len(yaw))
    mujoco.mj_setState(model, data, state0, _STATE)
    for i in range(len(yaw)):
        for k in range(max_steps + 1):
            # Only the mount moves between these checks: the rest of state0 stays set.
            pos, quat = _mount(
                yaw[i : i + 1],
                -scene.hand.object_distance - k * step_mm - offset_mm[i : i + 1, 0],
                -offset_mm[i : i + 1, 1],
                heights[i : i + 1],
            )
            data.mocap_pos[scene.mocap_id] = pos[0]
            data.mocap_quat[scene.mocap_id] = quat[0]
            mujoco.mj_kinematics(model, data)
            mujoco.mj_collision(model, data)
            geoms = data.contact.geom[: data.ncon]
            obj, hand = is_object[geoms], is_hand[geoms]
            if not ((obj[:, 0] & hand[:, 1]) | (obj[:, 1] & hand[:, 0])).any():
                out[i] = k * step_mm
                break
        else:
            out[i] = max_steps * step_mm
    return out


def _check_ids(name: str, ids: object) -> None:
    """``objects`` or ``poses`` of :func:`simulate_grasps`: None, or a list of ids (no bools)."""
    if ids is None:
        return
    if isinstance(ids, str | bytes) or not isinstance(ids, Sequence | np.ndarray):
        raise TypeError(f"{name} must be a list of ids, e.g. [1, 2]; got {ids!r}")
    for i in ids:
        if isinstance(i, bool | np.bool_):
            raise TypeError(f"{name} holds {i!r}: an id, not a bool, is expected")


def _n_threads() -> int:
    return max(1, min(os.cpu_count() or 1, 8))


@dataclass(frozen=True)
class _GraspSetup:
    """Where grasps of one scene start and what they are commanded (see :meth:`of`)."""

    state0: np.ndarray
    ctrl: np.ndarray
    mocap_pos: np.ndarray
    mocap_quat: np.ndarray
    standoff: np.ndarray

    @classmethod
    def of(
        cls,
        scene: Scene,
        catalogue: Catalogue,
        data: mujoco.MjData,
        height_index: np.ndarray,
        angle_deg: np.ndarray,
        offset_mm: np.ndarray,
    ) -> _GraspSetup:
        """The initial state, the servo ramp (n_step, n_fingers) and each grasp's mount."""
        model, hand = scene.model, scene.hand
        # Initial state: the object at rest on the table, fingers splayed open.
        mujoco.mj_resetData(model, data)
        open_ = math.radians(hand.open_angle)
        for adr in scene.proximal_qpos:
            data.qpos[adr] = -open_
        if scene.free:
            data.qpos[2] = 0.0005  # 0.5 mm above the table: it settles in the first steps
        state0 = np.empty(mujoco.mj_stateSize(model, _STATE))
        mujoco.mj_getState(model, data, state0, _STATE)

        # The mount, per grasp: turned by -theta about the object's axis, and backed
        # off in 4 mm steps where the open hand would overlap the object.
        yaw = -np.radians(angle_deg)
        heights = np.array([grasp_height(catalogue, int(k), hand) for k in height_index])
        standoff = _standoff(scene, data, state0, yaw, heights, offset_mm)
        mocap_pos, mocap_quat = _mount(
            yaw, -hand.object_distance - standoff - offset_mm[:, 0], -offset_mm[:, 1], heights
        )

        dt = hand.timestep
        n_step = round((hand.close_time + hand.settle_time) / dt)
        t = np.minimum(np.arange(1, n_step + 1) * dt / hand.close_time, 1.0)
        closed = np.array([hand.closed_target(f) for f in hand.fingers])
        ctrl = -open_ + t[:, None] * (closed + open_)[None, :]  # (n_step, n_fingers)
        return cls(state0, ctrl, mocap_pos, mocap_quat, standoff)


def settle_grasps(
    catalogue: Catalogue,
    hand: Hand,
    object_id: Any,
    height_index: np.ndarray,
    angle_deg: np.ndarray,
    offset_mm: np.ndarray,
    *,
    n_threads: int | None = None,
    share_approach: bool = True,
) -> SettledGrasp:
    """Run grasps of one object and read their settled states.

    Parameters
    ----------
    catalogue : Catalogue
        A loaded catalogue.
    hand : Hand
        The hand.
    object_id : object
        The object.
    height_index : ndarray of int, shape (n,)
        Height band of each grasp.
    angle_deg : ndarray, shape (n,)
        Approach angle of each grasp, with any error added, degrees.
    offset_mm : ndarray, shape (n, 2)
        Offset of the object's centre in the hand's (u, v) axes, mm.
    n_threads : int, optional
        Threads for the rollout; all cores (at most 8) by default.
    share_approach : bool, default=True
        Run the fingers' swing through free space once for all the grasps, up to each
        grasp's first touch (see :func:`hapnb.sim.settling._roll_until_settled`). False runs every grasp
        from the start, as before 2026-12: the same physics, with every grasp's arithmetic
        in its own frame, so the states differ by rounding, and the grasps that push or
        turn the object amplify it.

    Returns
    -------
    SettledGrasp
    """
    scene = build_scene(catalogue, object_id, hand)
    model = scene.model
    n = len(angle_deg)
    threads = n_threads or _n_threads()
    datas = [mujoco.MjData(model) for _ in range(min(threads, max(n, 1)))]
    data = datas[0]
    setup = _GraspSetup.of(scene, catalogue, data, height_index, angle_deg, offset_mm)
    state0, ctrl = setup.state0, setup.ctrl
    mocap_pos, mocap_quat, standoff = setup.mocap_pos, setup.mocap_quat, setup.standoff
    final, settle_step = _roll_until_settled(
        scene, datas, state0, ctrl, mocap_pos, mocap_quat, share_approach=share_approach
    )

    nq = model.nq
    qpos = final[:, 1 : 1 + nq]
    penetration = np.zeros(n)
    indentation = np.zeros(n)
    contact_force = np.zeros(n)
    pad_force = np.zeros((n, hand.n_pads))
    stops = np.empty((n, len(hand.fingers)), dtype=object)
    touched = np.zeros((n, len(hand.fingers)), dtype=bool)
    contacts: list[np.ndarray] = []
    contact_geoms: list[np.ndarray] = []
    object_geoms = set(scene.object_geoms.tolist())
    table = {g for g in range(model.ngeom) if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE}
    # Each finger geom: its finger, the frame its pads' centres are measured in (its link's
    # body, or the geom itself for a tilted fingertip face: ``True``), its first pad's index
    # and their centres along that frame's x axis, m. On a link with a fingertip face, the
    # core carries the flat pads and the tilted tip the fingertip pad.
    link_of_geom: dict[int, tuple[int, int, bool, int, np.ndarray]] = {}
    first = 0
    for k, f in enumerate(hand.fingers):
        for j, link in enumerate(f.links):
            body = model.body(f"{f.name}_l{j}").id
            tip = model.geom(f"{f.name}_tip").id if j == len(f.links) - 1 else -1
            for g in np.flatnonzero(model.geom_bodyid == body):
                centres = np.asarray(link.sensors) * _MM
                if link.fingertip is None:
                    link_of_geom[int(g)] = (k, body, False, first, centres)
                elif g != tip:
                    link_of_geom[int(g)] = (k, body, False, first, centres[:-1])
                else:
                    point = np.array([centres[-1], -f.side * link.fingertip[1] * _MM, 0.0])
                    rot = np.zeros(9)
                    mujoco.mju_quat2Mat(rot, model.geom_quat[g])
                    along = (point - model.geom_pos[g]) @ rot.reshape(3, 3)[:, 0]
                    link_of_geom[int(g)] = (
                        k,
                        int(g),
                        True,
                        first + len(centres) - 1,
                        np.array([along]),
                    )
            first += len(link.sensors)
    finger_geoms = [
        [g for g, (k2, *_rest) in link_of_geom.items() if k2 == k] for k in range(len(hand.fingers))
    ]
    half_pad = hand.pad_length / 2 * _MM
    sigma = hand.spread * _MM
    radius_m = scene.geom_radius_mm * _MM
    contact_pa = scene.geom_contact_kpa * 1000.0
    contact_length = hand.width * _MM
    hand_geoms = set(scene.hand_geoms.tolist())
    act_force = np.empty((n, len(hand.fingers)))
    # Within 1 degree of a joint's upper limit counts as at the limit.
    upper = [
        np.array(
            [model.jnt_range[model.joint(f"{f.name}_j{j}").id][1] for j in range(len(f.links))]
        )
        - math.radians(1.0)
        for f in hand.fingers
    ]
    wrench = np.zeros(6)
    # A stroke-driven hand's grasp ends at the end of its stroke, or not at all.
    stroke_over = (settle_step * hand.timestep >= hand.close_time) & (hand.drive == "stroke")
    for i in range(n):
        mujoco.mj_setState(model, data, final[i], _STATE)
        # The solver's warm start is not part of the state: left as it was, it would be
        # whichever grasp this thread's data ran last, and the forces would differ in
        # their last digits from run to run.
        data.qacc_warmstart[:] = 0.0
        data.mocap_pos[scene.mocap_id] = mocap_pos[i]
        data.mocap_quat[scene.mocap_id] = mocap_quat[i]
        data.ctrl[:] = ctrl[settle_step[i] - 1]  # the servo targets when it ended
        mujoco.mj_forward(model, data)
        touching = np.zeros(len(hand.fingers), dtype=bool)
        on_hand = np.zeros(len(hand.fingers), dtype=bool)
        pts: list[np.ndarray] = []
        geoms: list[int] = []
        deepest, depth_force, total_force = 0.0, 0.0, 0.0
        # Hand-object contacts: (hand geom, object geom, normal force, position).
        found: list[tuple[int, int, float, np.ndarray]] = []
        ncon = data.ncon
        pair = data.contact.geom[:ncon]
        efc_address = data.contact.efc_address[:ncon]
        dist = data.contact.dist[:ncon]
        where = data.contact.pos[:ncon]
        for c_index in range(ncon):
            g1, g2 = int(pair[c_index, 0]), int(pair[c_index, 1])
            for a, b in ((g1, g2), (g2, g1)):
                if a in table and b in link_of_geom:
                    touching[link_of_geom[b][0]] = True
                if (
                    (a in hand_geoms or a in link_of_geom)  # a link's shell too
                    and b in link_of_geom
                    and link_of_geom.get(a, (-1,))[0] != (link_of_geom[b][0])
                ):
                    on_hand[link_of_geom[b][0]] = True
            if g1 in object_geoms and g2 in hand_geoms:
                finger_geom, obj_geom = g2, g1
            elif g2 in object_geoms and g1 in hand_geoms:
                finger_geom, obj_geom = g1, g2
            else:
                continue
            if finger_geom in link_of_geom:
                touching[link_of_geom[finger_geom][0]] = True
            if efc_address[c_index] < 0:
                continue
            mujoco.mj_contactForce(model, data, c_index, wrench)
            normal = float(wrench[0])
            depth = -float(dist[c_index])
            deepest = max(deepest, depth)
            depth_force += normal * max(depth, 0.0)
            total_force += normal
            pos = where[c_index].copy()
            pts.append(pos / _MM)
            geoms.append(finger_geom)
            found.append((finger_geom, obj_geom, normal, pos))
        pair_force: dict[tuple[int, int], float] = {}
        for finger_geom, obj_geom, normal, _ in found:
            key = (finger_geom, obj_geom)
            pair_force[key] = pair_force.get(key, 0.0) + normal
        for finger_geom, obj_geom, normal, pos in found:
            if finger_geom not in link_of_geom:
                continue
            _, frame, on_geom, start, centres = link_of_geom[finger_geom]
            if on_geom:
                along = (pos - data.geom_xpos[frame]) @ data.geom_xmat[frame].reshape(3, 3)[:, 0]
            else:
                along = (pos - data.xpos[frame]) @ data.xmat[frame].reshape(3, 3)[:, 0]
            # The load is spread along the link twice over: by the contact patch itself,
            # of Hertz half-width b for a round side pressed against the flat pad (a
            # semi-ellipse, variance b^2 / 4), and by the pad rubber (a Gaussian of
            # sigma = spread). Each pad reads the share of it that falls on its footprint.
            b = _hertz_half_width(
                pair_force[(finger_geom, obj_geom)],
                radius_m[obj_geom],
                contact_pa[obj_geom],
                contact_length,
            )
            s_eff = math.sqrt(sigma * sigma + b * b / 4.0)
            share = _phi((centres + half_pad - along) / s_eff) - _phi(
                (centres - half_pad - along) / s_eff
            )
            pad_force[i, start : start + len(centres)] += normal * share
        penetration[i] = deepest / _MM
        indentation[i] = depth_force / total_force / _MM if total_force > 0 else 0.0
        contact_force[i] = total_force
        contacts.append(np.array(pts).reshape(-1, 3))
        contact_geoms.append(np.array(geoms, dtype=int))
        act_force[i] = data.actuator_force[scene.actuator_ids]
        for k in np.flatnonzero(~touching):
            touching[k] = _near(model, data, finger_geoms[k], scene.object_geoms, 0.5 * _MM)
        touched[i] = touching
        for k in range(len(hand.fingers)):
            at_limit = bool((data.qpos[scene.joint_qpos[k]] >= upper[k]).any())
            if touching[k] and act_force[i, k] >= 0.95 * hand.torque_limit:
                stops[i, k] = "torque"
            elif touching[k] and stroke_over[i]:
                stops[i, k] = "stroke"
            elif at_limit:
                stops[i, k] = "joint_limit"
            elif stroke_over[i]:  # at the stroke's end in free space
                stops[i, k] = "stroke"
            elif on_hand[k] and act_force[i, k] >= 0.95 * hand.torque_limit:
                stops[i, k] = "hand"
            else:
                stops[i, k] = "stall"

    qvel = final[:, 1 + nq : 1 + nq + model.nv]
    finger_speed = _finger_speed(scene, qvel)
    object_speed = _object_speed(scene, qvel)
    proximal = np.degrees(qpos[:, scene.proximal_qpos])
    spool = np.degrees(np.stack([qpos[:, adr].sum(axis=1) for adr in scene.joint_qpos], axis=1))
    if scene.free:
        shift = np.hypot(qpos[:, 0], qpos[:, 1]) / _MM
        w, z = qpos[:, 3], qpos[:, 6]
        yaw_change = np.degrees(2 * np.arctan2(z, w))
        yaw_change = (yaw_change + 180.0) % 360.0 - 180.0
    else:
        shift = np.zeros(n)
        yaw_change = np.zeros(n)
    return SettledGrasp(
        scene=scene,
        qpos=qpos,
        mocap_pos=mocap_pos,
        mocap_quat=mocap_quat,
        pad_force=pad_force,
        proximal=proximal,
        spool=spool,
        penetration_mm=penetration,
        indentation_mm=indentation,
        contact_force_n=contact_force,
        object_shift_mm=shift,
        object_yaw_deg=yaw_change,
        standoff_mm=standoff,
        stops=stops,
        touching=touched,
        finger_speed=finger_speed,
        object_speed=object_speed,
        duration_s=settle_step * hand.timestep,
        contacts=contacts,
        contact_geoms=contact_geoms,
    )


def _units(obj_index: np.ndarray, n_objects: int, threads: int) -> list[tuple[int, np.ndarray]]:
    """Split a batch into work units: (object, its grasps' rows), at most ``threads`` per object.

    Every grasp's physics depends on its own state only (see :func:`hapnb.sim.settling._roll_until_settled`),
    so how the grasps are split does not change any result; splitting each object into as
    many parts as there are threads keeps every thread busy up to the batch's end.
    """
    units = []
    for k in range(n_objects):
        sel = np.flatnonzero(obj_index == k)
        if len(sel):
            units.extend((k, part) for part in np.array_split(sel, min(threads, len(sel))))
    return units


def _settle_batch(
    cat: Catalogue,
    hand: Hand,
    chosen_objects: list,
    obj_index: np.ndarray,
    height_index: np.ndarray,
    angle: np.ndarray,
    shift: np.ndarray,
    n_threads: int | None,
    progress: bool,
) -> dict[str, Any]:
    """Settle every grasp of a batch: the noise-free pad forces and encoders.

    The batch is cut into work units of one object's grasps (:func:`_units`), and each
    thread runs whole units, one rollout thread each: MuJoCo releases the GIL while it
    steps, so one thread's Python (reading a settled state) overlaps another's physics,
    and no thread waits for the others between chunks of simulated time.

    Returns
    -------
    dict
        ``force`` (n, n_pads), ``encoders`` (n, n_fingers, 2: proximal, spool, degrees),
        ``diag`` (per-grasp diagnostics), ``stops``, ``touch`` and ``finger_speed``
        (n, n_fingers).
    """
    n = len(angle)
    n_f = len(hand.fingers)
    force = np.empty((n, hand.n_pads))
    encoders = np.empty((n, n_f, 2))
    names = (
        "object_shift_mm",
        "object_yaw_deg",
        "penetration_mm",
        "indentation_mm",
        "contact_force_n",
        "standoff_mm",
        "object_speed",
        "duration_s",
    )
    diag = {name: np.empty(n) for name in names}
    stops = np.empty((n, n_f), dtype=object)
    touch = np.zeros((n, n_f), dtype=bool)
    finger_speed = np.empty((n, n_f))
    threads = n_threads or _n_threads()
    units = _units(obj_index, len(chosen_objects), threads)

    def run(unit: tuple[int, np.ndarray]) -> tuple[np.ndarray, SettledGrasp]:
        k, sel = unit
        settled = settle_grasps(
            cat,
            hand,
            chosen_objects[k].id,
            height_index[sel],
            angle[sel],
            shift[sel],
            n_threads=1,
        )
        return sel, settled

    with (
        ThreadPoolExecutor(max_workers=threads) as pool,
        tqdm(total=n, desc="grasps", disable=not progress) as bar,
    ):
        for sel, settled in pool.map(run, units):
            force[sel] = settled.pad_force
            encoders[sel, :, 0] = settled.proximal
            encoders[sel, :, 1] = settled.spool
            for name in names:
                diag[name][sel] = getattr(settled, name)
            stops[sel] = settled.stops
            touch[sel] = settled.touching
            finger_speed[sel] = settled.finger_speed
            bar.update(len(sel))
    return {
        "force": force,
        "encoders": encoders,
        "diag": diag,
        "stops": stops,
        "touch": touch,
        "finger_speed": finger_speed,
    }


def _distinct_rows(
    obj_index: np.ndarray, height_index: np.ndarray, angle: np.ndarray, shift: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """The first row of each distinct drawn pose, in batch order, and each row's distinct pose.

    Returns ``(rows, expand)``: ``rows`` indexes the batch, and row ``i`` of the batch is the
    grasp ``rows[expand[i]]``.
    """
    keys = np.column_stack([obj_index, height_index, angle, shift])
    _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    order = np.argsort(first)
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    return first[order], rank[np.asarray(inverse).ravel()]


def _expand(physics: dict[str, Any], expand: np.ndarray) -> dict[str, Any]:
    """A batch's physics (:func:`_settle_batch`) from that of its distinct grasps."""
    out = {k: v[expand] for k, v in physics.items() if k != "diag"}
    out["diag"] = {k: v[expand] for k, v in physics["diag"].items()}
    return out


def simulate_grasps(
    catalogue: str | Catalogue,
    hand: str | Hand,
    *,
    poses: Sequence[Any] | None = None,
    objects: Sequence[Any] | None = None,
    repeats: int = 1,
    noise: Noise | None = None,
    seed: int | np.random.Generator | None = 0,
    with_diagnostics: bool = False,
    n_threads: int | None = None,
    progress: bool = False,
    cache: bool = True,
) -> pd.DataFrame | tuple[pd.DataFrame, pd.DataFrame]:
    """Simulate every (object, pose, repeat) grasp of a batch in MuJoCo.

    Parameters
    ----------
    catalogue : str or Catalogue
        ``"xia2021-objects"``, ``"beams-table1"``, a TOML path or a loaded catalogue.
    hand : str or Hand
        ``"reflex-takktile"``, ``"soft-gripper"`` or a :class:`Hand`.
    poses : sequence, optional
        Pose ids (``1..16`` for the objects, AoAs in degrees for the beams); all by default.
    objects : sequence, optional
        Object ids; all by default.
    repeats : int, default=1
        Grasps per (object, pose), numbered by ``trial``.
    noise : Noise, optional
        Uncertainty; none by default.
    seed : int or numpy.random.Generator, default=0
        Source of all randomness.
    with_diagnostics : bool, default=False
        Also return the physical diagnostics of each grasp, row by row: the
        object's settled displacement (``object_shift_mm``) and yaw change
        (``object_yaw_deg``), the deepest penetration (``penetration_mm``) and
        what stopped each finger (``<finger>_stop``, one of :data:`STOPS`), whether it
        ends touching the object or the table (``<finger>_touch``) and its fastest joint's
        speed at the end (``<finger>_speed``, rad/s), the object's (``object_speed``, m/s), the
        simulated time until the grasp settled (``duration_s``), the
        force-weighted indentation (``indentation_mm``), the summed normal force
        (``contact_force_n``) and how far the hand stood back to clear the object
        (``standoff_mm``).
    n_threads : int, optional
        Threads for the rollouts; all cores (at most 8) by default.
    progress : bool, default=False
        Show a progress bar over objects.
    cache : bool, default=True
        Reuse (and store) the batch's physics in the folder named by
        ``HAPNB_SIM_CACHE`` when it is set, keyed by the drawn poses (see
        :mod:`hapnb.sim.cache`); the sensor models and noise are applied on every call.

    Returns
    -------
    DataFrame, or (DataFrame, DataFrame) with ``with_diagnostics``
        One row per grasp (see :mod:`hapnb.io.schema`), ordered by object, pose, trial.

    Raises
    ------
    ValueError
        For an unknown catalogue, hand, object or pose, an object or pose listed twice, a
        negative noise level, ``repeats`` below 1 or ``n_threads`` below 1.
    TypeError
        For a catalogue that is no name, path or Catalogue, ``objects`` or ``poses`` that
        are not lists of ids (or hold a bool), or an ``n_threads`` that is no integer.

    Examples
    --------
    >>> frame = simulate_grasps("xia2021-objects", "reflex-takktile", objects=[11], poses=[1])
    >>> frame[["object", "pose", "trial"]].to_numpy().tolist()
    [[11, 1, 0]]
    """
    from .defaults import FSR_GAIN_SEED, FSR_MODEL, TAKKTILE_MODEL  # noqa: PLC0415 (a cycle)

    cat = load_catalogue(catalogue)
    the_hand = get_hand(hand)
    noise = Noise() if noise is None else noise
    if not isinstance(noise, Noise):
        raise TypeError(f"noise must be a hapnb.sim.Noise; got {type(noise).__name__}")
    if isinstance(repeats, bool) or not isinstance(repeats, int | np.integer) or repeats < 1:
        raise ValueError(f"repeats must be a whole number >= 1; got {repeats!r}")
    if seed is not None and not isinstance(seed, np.random.Generator | int | np.integer):
        raise TypeError(f"seed must be an int or a numpy Generator; got {type(seed).__name__}")
    if isinstance(seed, int | np.integer) and seed < 0:
        raise ValueError(f"seed must be >= 0; got {seed!r}")
    if n_threads is not None:
        check_int("n_threads", n_threads, low=1)
    for name, ids in (("objects", objects), ("poses", poses)):
        _check_ids(name, ids)
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    chosen_objects = [cat.object(o) for o in (cat.object_ids if objects is None else objects)]
    chosen_poses = [cat.pose(p) for p in ([p.id for p in cat.poses] if poses is None else poses)]
    for name, chosen in (("objects", chosen_objects), ("poses", chosen_poses)):
        ids = [c.id for c in chosen]
        twice = sorted({str(i) for i in ids if ids.count(i) > 1})
        if twice:
            raise ValueError(
                f"{name} lists {twice} more than once: each (object, pose, trial) is one grasp; "
                "ask for more repeats instead"
            )
    if not chosen_objects or not chosen_poses:
        raise ValueError("nothing to simulate: the object or pose list is empty")

    rows = [(o, p, t) for o in chosen_objects for p in chosen_poses for t in range(int(repeats))]
    n = len(rows)
    # Randomness, in a fixed order, whatever the levels are.
    orient, offset, jit_a, jit_p = placement_draws(noise, n, rng)
    angle = np.array([p.angle for _, p, _ in rows]) + orient + jit_a
    shift = offset + jit_p
    height_index = np.array([p.height_index for _, p, _ in rows])
    obj_index = np.array([chosen_objects.index(o) for o, _, _ in rows])

    # The physics of the batch is a pure function of the drawn poses: cached by them, so
    # batches that differ only in their sensor or encoder noise share it.
    # Grasps whose poses are drawn identical (repeats without placement noise) are one grasp:
    # every grasp's physics depends on its own state only, so it is settled (and cached) once
    # and copied to its repeats (bit-identical to settling each). A batch of distinct poses is
    # its own distinct batch, in its own order, under the same cache key as before.
    rows_u, expand = _distinct_rows(obj_index, height_index, angle, shift)
    u_obj, u_height, u_angle, u_shift = (
        obj_index[rows_u],
        height_index[rows_u],
        angle[rows_u],
        shift[rows_u],
    )
    folder = _cache.cache_dir() if cache else None
    key = None
    physics = None
    if folder is not None:
        key = _cache.cache_key(
            cat,
            the_hand,
            objects=[str(o.id) for o in chosen_objects],
            draws=_cache.array_digest(u_obj, u_height, u_angle, u_shift),
        )
        physics = _cache.load(folder, key)
    if physics is None:
        physics = _settle_batch(
            cat,
            the_hand,
            chosen_objects,
            u_obj,
            u_height,
            u_angle,
            u_shift,
            n_threads,
            progress,
        )
        if folder is not None and key is not None:
            _cache.store(folder, key, physics)
    physics = _expand(physics, expand)
    force, encoders = physics["force"], physics["encoders"]
    diag = dict(physics["diag"])
    stops, touch, finger_speed = physics["stops"], physics["touch"], physics["finger_speed"]

    tactile_noise = rng.standard_normal(force.shape) * noise.sensor_noise
    encoder_noise = rng.standard_normal(encoders.shape) * noise.encoder_noise
    area = the_hand.pad_area
    if the_hand.sensor_kind == "takktile":
        tactile = TAKKTILE_MODEL.read(force, area, tactile_noise)
    else:
        gains = FSR_MODEL.gains(the_hand.n_pads, FSR_GAIN_SEED)
        tactile = FSR_MODEL.read(force, gains[None, :], tactile_noise)
    encoders = np.round((encoders + encoder_noise) / 0.1) * 0.1

    columns: dict[str, Any] = {
        "object": [o.id for o, _, _ in rows],
        "pose": [p.id for _, p, _ in rows],
        "height": [p.height for _, p, _ in rows],
        "angle": [p.angle for _, p, _ in rows],
        "trial": [t for _, _, t in rows],
    }
    col = 0
    tag = "p" if the_hand.sensor_kind == "takktile" else "s"
    for k, f in enumerate(the_hand.fingers):
        if the_hand.encoders:
            columns[f"{f.name}_proximal_angle"] = encoders[:, k, 0]
            columns[f"{f.name}_spool_angle"] = encoders[:, k, 1]
        for link_index, link in enumerate(f.links):
            first = sum(len(lk.sensors) for lk in f.links[:link_index] if lk.tag == link.tag)
            for i in range(len(link.sensors)):
                columns[f"{f.name}_{link.tag}_{tag}{first + i + 1}"] = tactile[:, col]
                col += 1
    frame = pd.DataFrame(columns)
    result: pd.DataFrame | tuple[pd.DataFrame, pd.DataFrame] = frame
    if with_diagnostics:
        for k, f in enumerate(the_hand.fingers):
            diag[f"{f.name}_stop"] = stops[:, k]
            diag[f"{f.name}_touch"] = touch[:, k]
            diag[f"{f.name}_speed"] = finger_speed[:, k]
        result = (frame, pd.DataFrame(diag, index=frame.index))
    return result
