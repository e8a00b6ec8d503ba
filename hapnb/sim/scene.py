"""MuJoCo scenes built in code (``MjSpec``): one object or beam, one hand, a table.

World frame (metres inside MuJoCo; the catalogues and hands are in mm): the
table top is the plane z = 0; a free object stands on it with its section's
centre on the z axis; a fixed member is a body without joints whose axis is
the z axis. Height band k of an object spans ``[heights_mm[k], heights_mm[k]
+ band_mm]`` above the table (for a fixed member, ``band_mm`` centred on
z = 0), and a grasp at height k closes at the band's middle.

The hand hangs from a mocap body, the *mount*, whose pose is set per grasp:
a grasp at approach angle theta turns the mount by -theta about the z axis
through the object's centre, so the hand sees the face of the section that
points in direction theta of the section's frame (for a free object this is
the same as turning the object by theta, and it leaves the table alone).

Pieces (:mod:`hapnb.sim.convex`) become geoms: a circle is a cylinder, a
convex polygon a mesh prism; each is extruded over its height band. A ball (a
catalogue object with ``sphere_mm``) is one sphere resting on the table. Convex
collisions return several contact points where two surfaces meet along a line
or a face (MuJoCo's multi-CCD), not one point at an arbitrary end of it.

Contact softness. MuJoCo's contact is a soft constraint whose restitution is
set by ``solref = (timeconst, dampratio)``. The object's stiffness E (kPa, from
the catalogue) is put in series with the pad rubber's, E_s = 1 / (1 / E +
1 / E_skin), and mapped to ``timeconst = T_RIGID * sqrt(E_RIGID / E_s)``,
clipped to [T_RIGID, T_SOFT]: a spring's period grows as the inverse square
root of its stiffness, so softer pairs let the fingers sink further for the
same torque. ``T_RIGID`` is twice the time step (MuJoCo's lower bound for a
stable constraint, :func:`rigid_time` of the hand's own ``Hand.timestep``) and
belongs to the skin on a rigid body. The object's geoms
get a higher ``priority`` than the fingers', so their ``solref``, ``solimp``
and friction govern every contact they are part of. The report sets the
measured force over indentation of each material beside its stiffness.

That time constant makes the force per mm grow with the bodies' masses (MuJoCo's
time-constant solref is mass-normalised). A hand with ``contact="material"`` (the
ReFlex) has every link-object pair explicit instead, with a direct solref (-k, -b)
chosen from the pair's ``diagApprox`` so that its force per mm is the two materials'
(:func:`contact_stiffness`, :func:`material_contact`) whatever the masses; the beam
gripper keeps the time constants.
"""

from __future__ import annotations

import math
import threading
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from .catalogue import Catalogue, CatalogueObject, Material
from .convex import Circle
from .hands import DEFAULT_TIMESTEP, Hand

__all__ = [
    "DT",
    "E_RIGID",
    "SHELL_DAMPRATIO",
    "T_RIGID",
    "T_SOFT",
    "Scene",
    "band_of",
    "build_scene",
    "contact_solref",
    "contact_stiffness",
    "gear_solref",
    "grasp_height",
    "material_contact",
    "rigid_time",
    "series_stiffness",
]

#: Simulation time step of a hand that sets none (``Hand.timestep``), s.
DT = DEFAULT_TIMESTEP
#: Stiffness (kPa) above which a pair counts as rigid (the skin's own, as for the ReFlex).
E_RIGID = 1000.0
#: Longest contact time constant (the softest pair), s.
T_SOFT = 0.05
#: solimp of every contact: impedance 0.95 -> 0.99 over 0.5 mm.
SOLIMP = (0.95, 0.99, 0.0005, 0.5, 2.0)

#: Impedance from which a material contact's reference spring is set (``Hand.contact ==
#: "material"``, :func:`material_contact`): MuJoCo's default ``solimp[0]``. Each pair's own
#: impedance is this or higher (where the step clips the spring), the same at any depth, so
#: that its force per mm does not change with the depth (``SOLIMP`` ramps from 0.95).
#: Chosen among 0.99 (before), 0.9 and 0.5 on the per-step depths of the rigid objects'
#: traces (a physics check, no accuracy looked at): the deepest 3.86, 1.89 and 1.43 mm; 0.9
#: because it is MuJoCo's default and a lower impedance lets held objects creep more.
MATERIAL_IMPEDANCE = 0.9
#: The largest impedance MuJoCo keeps (``mjMAXIMP``; larger values are clamped to it).
MAX_IMPEDANCE = 0.9999
#: solimp of a material contact less its impedance (width 0.5 mm, midpoint 0.5, power 2).
_MATERIAL_SOLIMP_TAIL = (0.0005, 0.5, 2.0)

#: Friction-constraint settings of the drive's gear friction (the tendon's ``frictionloss``).
#:
#: MuJoCo's friction loss is a soft constraint: below its bound it does not hold a load
#: still, it lets it creep at ``v = F R / b`` for a held force F, with ``b = 2 / (dmax
#: timeconst)`` and the regulariser ``R = (1 - d) / d * A`` (A: the tendon's inverse inertia,
#: about 3e4 for a ReFlex finger; d is ``solimp[0]``, since a friction row has no violation).
#: MuJoCo's defaults (timeconst 0.02 s, d = 0.9) give v of the order of a rad/s at the bound:
#: the fingers went on closing slowly until the servo's full force stood on the flexures.
#: The gear of a Dynamixel-driven spool is rigid and holds a stopped finger, so its friction
#: gets the rigid time constant (:func:`rigid_time` of the step) and an impedance of 0.9999:
#: v = F (1e-4 A) dmax timeconst / 2, about 1e-3 rad/s at the full 0.06 N m of the ReFlex.
#: The finger then stops where the servo's limit, less the friction, balances the flexures
#: (a distal flexure of 0.1 N m/rad at about 34 degrees on a blocked proximal link).
#: Its ``solref`` is :func:`gear_solref` of the hand's step, with this damping ratio.
GEAR_DAMPRATIO = 1.0
GEAR_SOLIMP = (0.9999, 0.9999, 0.001, 0.5, 2.0)
#: Frictional-to-normal impedance ratio of the (elliptic) contacts. Contact friction is a
#: soft constraint too: at MuJoCo's default of 1 a grasped object crept through the fingers
#: and over the table at several mm/s for as long as the grasp ran, and the fingers with it.
#: A ratio r divides the friction rows' regulariser, hence that creep speed, by r.
IMPRATIO = 30.0

#: Damping ratio of the contacts between the fingers' shells (a hand with
#: ``Hand.finger_margin``, :func:`_add_shells`), the pair on a rigid body's time constant.
#: A calibration, made after results were seen, on the physics only (no accuracy was looked
#: at): at MuJoCo's critical 1 a distal phalanx held between the other finger's tip and the
#: steel (the L 50 at 100 and 170 degrees) chattered between the two contacts and was still
#: turning at 0.32 rad/s when the hold ended; at 2, the value tried next, every beam grasp
#: settled (4 also did). The two fingers meet polyurethane on polyurethane, a lossy pair.
SHELL_DAMPRATIO = 2.0

_MM = 1e-3
# Collision bits (contype, conaffinity): the hand touches objects and the table, never itself;
# objects touch both.
_OBJECT_BITS = (1, 7)
_HAND_BITS = (2, 5)
_TABLE_BITS = (4, 3)
#: With ``Hand.finger_collision``: finger k's links also get bit ``8 << k`` as their contype and
#: every other finger's bit as their conaffinity, so links of different fingers collide and
#: links of one finger do not (MuJoCo collides two geoms when either's contype meets the
#: other's conaffinity).
_FINGER_BIT = 8


def rigid_time(dt: float = DT) -> float:
    """The shortest contact time constant a step of ``dt`` seconds holds: two steps, s.

    >>> rigid_time(0.004), rigid_time(0.002)
    (0.008, 0.004)
    """
    return 2.0 * dt


#: Contact time constant of the pad on a rigid body at the default step, s.
T_RIGID = rigid_time(DT)


def gear_solref(dt: float = DT) -> tuple[float, float]:
    """``solref`` of the drive's gear friction at a step of ``dt``: the rigid time constant.

    >>> gear_solref(0.002)
    (0.004, 1.0)
    """
    return (rigid_time(dt), GEAR_DAMPRATIO)


def contact_solref(stiffness_kpa: float, skin_kpa: float, dt: float = DT) -> tuple[float, float]:
    """``(timeconst, dampratio)`` of the contact between a pad and a material, at step ``dt``.

    Examples
    --------
    >>> math.isclose(contact_solref(1e9, 1000.0)[0], T_RIGID, rel_tol=1e-6)
    True
    >>> contact_solref(300.0, 1000.0)[0] > contact_solref(3000.0, 1000.0)[0]
    True
    >>> round(contact_solref(1e9, 1000.0, dt=0.002)[0], 6)  # the rigid time constant at 2 ms
    0.004
    """
    rigid = rigid_time(dt)
    series = series_stiffness(stiffness_kpa, skin_kpa)
    t = rigid * math.sqrt(E_RIGID / series) if series < E_RIGID else rigid
    t = min(max(t, rigid), T_SOFT)
    return (t, 1.0)


def contact_stiffness(stiffness_kpa: float, skin_kpa: float, width_mm: float) -> float:
    """Force per indentation of a pad pressed into a material, N/m.

    The material's stiffness in series with the pad rubber's (kPa), times the pad's
    width: a strip pressed across the pad, whose force per unit length and unit depth is
    of the order of the pair's modulus (plane strain). An estimate, set once.

    Examples
    --------
    >>> round(contact_stiffness(math.inf, 1000.0, 20.0))  # 1 MPa x 20 mm
    20000
    """
    return series_stiffness(stiffness_kpa, skin_kpa) * 1e3 * width_mm * _MM


def material_contact(
    stiffness: float, inverse_weight: float, dt: float = DT
) -> tuple[tuple[float, float], tuple[float, ...]]:
    """Direct ``solref`` (-k, -b) and ``solimp`` of a pair with a given force per indentation.

    MuJoCo's soft contact at rest: force = K d r / R, with ``K = k / d^2`` for a direct
    solref, ``R = (1 - d) / d A`` and d the impedance, A the pair's ``diagApprox`` (the
    bodies' ``body_invweight0`` summed): force / r = k / ((1 - d) A). The penetration
    itself follows the reference spring, ``r'' = -b r' - k r`` (MuJoCo's reference
    acceleration, which the constraint tracks to the impedance's share): the stiffer k, the
    less a link closing at speed sinks in before the contact stops it. So k is set from the
    material, ``k = stiffness (1 - d0) A`` with d0 :data:`MATERIAL_IMPEDANCE`, and clipped
    at the stiffest spring the step ``dt`` holds (``k <= 1 / rigid_time(dt)^2``, MuJoCo's
    stability bound of a time constant of two steps); the impedance is then
    ``d = 1 - k / (stiffness A)``, d0 or higher, which keeps force / r at the material's stiffness whatever the bodies'
    masses, clipped or not. The reference spring is critically damped (``b = 2 sqrt(k)``).

    Parameters
    ----------
    stiffness : float
        Force per indentation, N/m (:func:`contact_stiffness`).
    inverse_weight : float
        The pair's A, 1/kg.
    dt : float, default=:data:`DT`
        The scene's time step, s (``Hand.timestep``).

    Returns
    -------
    solref : (float, float)
        Both negative.
    solimp : tuple of float
        The impedance d at any depth, then MuJoCo's width, midpoint and power.

    Examples
    --------
    >>> (k, b), imp = material_contact(1000.0, 50.0)
    >>> round(-k, 6), round(-b, 6), imp[:2]  # 1000 x (1 - 0.9) x 50 = 5000; 2 sqrt(5000)
    (5000.0, 141.421356, (0.9, 0.9))
    >>> (k, b), imp = material_contact(20000.0, 100.0)  # 2e5 clipped to 1 / 0.008^2
    >>> round(-k, 3), round(imp[0], 5)  # d = 1 - 15625 / 2e6
    (15625.0, 0.99219)
    >>> (k, b), imp = material_contact(20000.0, 100.0, dt=0.002)  # clipped to 1 / 0.004^2
    >>> round(-k, 3), round(imp[0], 5)  # d = 1 - 62500 / 2e6
    (62500.0, 0.96875)

    A pair so stiff for its weight that d would pass MuJoCo's bound (1 - 15625 / 1e9) is
    refused rather than clamped:

    >>> material_contact(1e7, 100.0)
    Traceback (most recent call last):
    ...
    ValueError: a material contact of 1e+07 N/m on a pair of inverse weight 100 1/kg needs an impedance of 0.999984, above MuJoCo's 0.9999: at a 4 ms step no contact spring can hold it; use a softer material or pad, heavier links, or a shorter step
    """
    if not (stiffness > 0.0 and inverse_weight > 0.0):
        raise ValueError(
            f"a material contact needs a positive stiffness and inverse weight; got "
            f"{stiffness!r} N/m and {inverse_weight!r} 1/kg"
        )
    physical = stiffness * inverse_weight
    k = min(physical * (1.0 - MATERIAL_IMPEDANCE), 1.0 / rigid_time(dt) ** 2)
    d = 1.0 - k / physical
    if d > MAX_IMPEDANCE:
        # MuJoCo would clamp d to its bound, and the force per indentation would fall below
        # the material's without a word.
        raise ValueError(
            f"a material contact of {stiffness:g} N/m on a pair of inverse weight "
            f"{inverse_weight:g} 1/kg needs an impedance of {d:.6f}, above MuJoCo's "
            f"{MAX_IMPEDANCE}: at a {dt * 1e3:g} ms step no contact spring can hold it; use a "
            f"softer material or pad, heavier links, or a shorter step"
        )
    return (-k, -2.0 * math.sqrt(k)), (d, d, *_MATERIAL_SOLIMP_TAIL)


def grasp_height(catalogue: Catalogue, height_index: int, hand: Hand) -> float:
    """Height of the hand's centre line for a grasp at a height band, mm.

    The middle of the band, raised where needed so that the lowest finger clears
    the table by 2 mm.
    """
    z0, z1 = band_of(catalogue, height_index)
    middle = (z0 + z1) / 2
    if catalogue.mount != "table":
        return middle
    lowest = min(f.base[2] for f in hand.fingers) - hand.width / 2
    return max(middle, 2.0 - lowest)


def band_of(catalogue: Catalogue, height_index: int) -> tuple[float, float]:
    """The (bottom, top) of a height band, mm in the world frame."""
    if catalogue.mount == "fixed":
        return (-catalogue.band / 2, catalogue.band / 2)
    h = sorted({p.height for p in catalogue.poses})[height_index]
    return (h, h + catalogue.band)


@dataclass(frozen=True)
class Scene:
    """A compiled scene and the indices the simulation reads.

    Attributes
    ----------
    model : mujoco.MjModel
        The compiled model.
    hand : Hand
        Its hand.
    object_body : int
        Body id of the object (or member).
    free : bool
        Whether the object has a free joint (stands on the table).
    proximal_qpos, tendon_ids, actuator_ids : ndarray of int
        Per finger: the first joint's qpos address, its tendon, its servo.
    joint_qpos, joint_dof : list of ndarray
        Per finger: the qpos and the qvel addresses of all its joints.
    hand_geoms, object_geoms : ndarray of int
        Geom ids of the hand and of the object.
    pad_body : ndarray of int, shape (n_pads,)
        The link body that carries each pad, in pad order.
    pad_pos, pad_half : ndarray of shape (n_pads, 3)
        Each pad's centre on its link's inner face (a fingertip pad: on the tilted fingertip
        face) and its half-sizes, in the link's frame, m (the pad's footprint, reaching 2 mm either side of the surface). Pads are
        not sites of the model: MuJoCo would compute every site's pose at every step, and
        only the drawings need them.
    mocap_id : int
        The mount's mocap index.
    geom_radius_mm, geom_contact_kpa : ndarray of float, shape (ngeom,)
        Per geom of the model: the radius of curvature of its side in the horizontal plane
        (a round piece's radius; inf for a flat-sided prism and for every geom that is not
        the object's), and the contact stiffness of the object's material in series with the
        pad rubber, kPa (inf for geoms that are not the object's). They set the width of a
        contact's patch (:mod:`hapnb.sim.simulate`).
    """

    model: mujoco.MjModel
    hand: Hand
    object_body: int
    free: bool
    proximal_qpos: np.ndarray
    tendon_ids: np.ndarray
    actuator_ids: np.ndarray
    joint_qpos: tuple[np.ndarray, ...]
    joint_dof: tuple[np.ndarray, ...]
    hand_geoms: np.ndarray
    object_geoms: np.ndarray
    pad_body: np.ndarray
    pad_pos: np.ndarray
    pad_half: np.ndarray
    mocap_id: int
    geom_radius_mm: np.ndarray
    geom_contact_kpa: np.ndarray


def _prism(spec: mujoco.MjSpec, name: str, vertices: np.ndarray, z0: float, z1: float) -> str:
    v = np.asarray(vertices, dtype=float) * _MM
    top = np.column_stack([v, np.full(len(v), z1 * _MM)])
    bottom = np.column_stack([v, np.full(len(v), z0 * _MM)])
    mesh = spec.add_mesh(name=name)
    mesh.uservert = np.concatenate([bottom, top]).ravel().tolist()
    return name


def series_stiffness(stiffness_kpa: float, skin_kpa: float) -> float:
    """The object's stiffness in series with the pad rubber's, kPa."""
    return 1.0 / (1.0 / stiffness_kpa + 1.0 / skin_kpa)


def _object_geom(n: int, mat: Material, hand: Hand) -> dict[str, Any]:
    """The attributes every geom of an object shares: name, material and contact, bits."""
    return {
        "name": f"object_g{n}",
        "density": mat.density,
        "friction": [mat.friction, 0.005, 0.0001],
        "solref": list(contact_solref(mat.stiffness, hand.skin_stiffness, hand.timestep)),
        "solimp": list(SOLIMP),
        "priority": 1,
        "contype": _OBJECT_BITS[0],
        "conaffinity": _OBJECT_BITS[1],
        "rgba": [0.55, 0.6, 0.7, 1.0],
    }


def _add_object(
    spec: mujoco.MjSpec, catalogue: Catalogue, obj: CatalogueObject, hand: Hand
) -> dict[str, tuple[float, float]]:
    free = catalogue.mount == "table"
    body = spec.worldbody.add_body(name="object")
    if free:
        body.add_freejoint(name="object_free")
    n = 0
    shape: dict[str, tuple[float, float]] = {}  # geom name -> (side radius mm, contact kPa)
    if obj.sphere_mm is not None:  # a ball: one sphere resting on the table
        mat = obj.materials[0]
        radius = obj.sphere_mm / 2
        body.add_geom(
            type=mujoco.mjtGeom.mjGEOM_SPHERE,
            size=[radius * _MM, 0, 0],
            pos=[0, 0, radius * _MM],
            **_object_geom(0, mat, hand),
        )
        return {"object_g0": (radius, series_stiffness(mat.stiffness, hand.skin_stiffness))}
    for k, pieces in enumerate(obj.pieces):
        z0, z1 = band_of(catalogue, k)
        mat = obj.materials[k]
        for piece in pieces:
            geom_kw = _object_geom(n, mat, hand)
            contact_kpa = series_stiffness(mat.stiffness, hand.skin_stiffness)
            shape[f"object_g{n}"] = (
                piece.r if isinstance(piece, Circle) else math.inf,
                contact_kpa,
            )
            if isinstance(piece, Circle):
                body.add_geom(
                    type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                    size=[piece.r * _MM, (z1 - z0) / 2 * _MM, 0],
                    pos=[piece.centre[0] * _MM, piece.centre[1] * _MM, (z0 + z1) / 2 * _MM],
                    **geom_kw,
                )
            else:
                mesh = _prism(spec, f"object_m{n}", piece.vertices, z0, z1)
                body.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=mesh, **geom_kw)
            n += 1
    if n == 0:  # nothing at any height: an invisible speck keeps the body valid
        body.add_geom(name="object_g0", size=[0.001, 0, 0], contype=0, conaffinity=0, mass=0.01)
    return shape


def _add_hand(spec: mujoco.MjSpec, hand: Hand) -> None:
    mount = spec.worldbody.add_body(name="mount", mocap=True)
    spec.default.geom.contype = _HAND_BITS[0]
    spec.default.geom.conaffinity = _HAND_BITS[1]
    half_w = hand.width / 2 * _MM
    if hand.sag_deg:
        # The hand's droop: palm and fingers pitched about the closing axis (v), tips down.
        half = math.radians(hand.sag_deg) / 2
        mount = mount.add_body(name="sag", quat=[math.cos(half), 0.0, math.sin(half), 0.0])
    finger_bits = [_FINGER_BIT << k for k in range(len(hand.fingers))]
    # The palm: its face at u = 0.
    mount.add_geom(
        name="palm",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[0.006, 0.07, 0.045],
        pos=[-0.006, 0, 0],
        rgba=[0.25, 0.25, 0.28, 1],
    )
    for k, f in enumerate(hand.fingers):
        parent = mount
        pos = [f.base[0] * _MM, f.base[1] * _MM, f.base[2] * _MM]
        others = sum(b for i, b in enumerate(finger_bits) if i != k)
        if hand.finger_collision and not hand.finger_margin:
            spec.default.geom.contype = _HAND_BITS[0] | finger_bits[k]
            spec.default.geom.conaffinity = _HAND_BITS[1] | others
            # A finger meets the other's rigid core (the printed backing): a pad on a rigid
            # body (the object's own settings govern every contact with the object, by its
            # priority).
            spec.default.geom.solref = list(
                contact_solref(math.inf, hand.skin_stiffness, hand.timestep)
            )
            spec.default.geom.solimp = list(SOLIMP)
        tendon = spec.add_tendon(name=f"{f.name}_tendon")
        # Gear friction of the drive: it holds a stopped finger against back-driving. A
        # stroke-driven hand has none: its actuator holds its position by itself, and the
        # servo's gain is the compliance between it and the joints.
        tendon.frictionloss = 0.5 * hand.torque_limit if hand.drive == "torque" else 0.0
        tendon.solref_friction = list(gear_solref(hand.timestep))
        tendon.solimp_friction = list(GEAR_SOLIMP)
        for j, link in enumerate(f.links):
            if link.offset:  # the joint's axis, on the pad side of the previous one's
                pos = [pos[0], -f.side * link.offset * _MM, 0]
            body = parent.add_body(name=f"{f.name}_l{j}", pos=pos)
            body.add_joint(
                name=f"{f.name}_j{j}",
                type=mujoco.mjtJoint.mjJNT_HINGE,
                axis=[0, 0, -f.side],
                range=[math.radians(link.range_deg[0]), math.radians(link.range_deg[1])],
                limited=mujoco.mjtLimited.mjLIMITED_TRUE,
                stiffness=link.stiffness,
                damping=hand.damping,
                armature=hand.armature,
            )
            length = link.length * _MM
            half_t = hand.thickness / 2 * _MM
            pad_t = hand.pad_thickness * _MM
            # The link: a rigid core with the pad rubber on its inner face, one box, its inner
            # face link.surface(hand) from the axis (the pad side is -side along the link's y).
            half_core = half_t + pad_t / 2
            if link.pad_surface is None:
                centre = -f.side * pad_t / 2
            else:
                centre = -f.side * (link.pad_surface * _MM - half_core)
            corner = link.corner(hand)
            flat = length if corner is None else corner * _MM
            body.add_geom(
                name=f"{f.name}_l{j}_core",
                type=mujoco.mjtGeom.mjGEOM_BOX,
                size=[flat / 2, half_core, half_w],
                pos=[flat / 2, centre, 0],
                mass=hand.link_mass,
                rgba=[0.3, 0.3, 0.35, 1],
            )
            if j == len(f.links) - 1 and link.fingertip is not None:
                # The fingertip face: a box tilted by the face's tilt about the joint's axis,
                # from the flat face's end to the link's end, the fingertip sensor on it.
                tilt_deg = link.fingertip[2]
                tilt = math.radians(tilt_deg)
                c, s = math.cos(tilt), math.sin(tilt)
                half_len = (length - flat) / c / 2
                # Middle of the tilted face (link frame: x along, y with the pad on -side).
                mid_x = flat + half_len * c
                mid_in = link.surface(hand) * _MM - half_len * s
                body.add_geom(
                    name=f"{f.name}_tip",
                    type=mujoco.mjtGeom.mjGEOM_BOX,
                    size=[half_len, half_core, half_w],
                    pos=[mid_x - half_core * s, -f.side * (mid_in - half_core * c), 0],
                    quat=[math.cos(f.side * tilt / 2), 0, 0, math.sin(f.side * tilt / 2)],
                    mass=0.001,
                    rgba=[0.3, 0.3, 0.35, 1],
                )
            elif j == len(f.links) - 1:  # a rounded tip
                body.add_geom(
                    name=f"{f.name}_tip",
                    type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                    size=[half_t, half_w, 0],
                    pos=[length, 0, 0],
                    mass=0.001,
                    rgba=[0.3, 0.3, 0.35, 1],
                )
            if hand.finger_collision and hand.finger_margin:
                _add_shells(body, f"{f.name}_l{j}", hand, length, finger_bits[k], others, f.side)
            tendon.wrap_joint(f"{f.name}_j{j}", 1.0)
            parent, pos = body, [length, 0, 0]
        act = spec.add_actuator(
            name=f"{f.name}_servo",
            target=f"{f.name}_tendon",
            trntype=mujoco.mjtTrn.mjTRN_TENDON,
        )
        act.set_to_position(kp=hand.servo_gain)
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.forcerange = [-hand.torque_limit, hand.torque_limit]
    if hand.palm_collision:
        # MuJoCo never collides a body with its parent (the proximal links with the mount
        # that carries the palm), whatever the collision bits: explicit pairs do.
        for f in hand.fingers:
            names = [f"{f.name}_l{j}_core" for j in range(len(f.links))] + [f"{f.name}_tip"]
            for name in names:
                pair = spec.add_pair(geomname1="palm", geomname2=name)
                pair.condim = 3
                pair.solref = list(contact_solref(math.inf, hand.skin_stiffness, hand.timestep))
                pair.solimp = list(SOLIMP)


def _add_shells(
    body: mujoco.MjsBody, name: str, hand: Hand, length: float, bit: int, others: int, side: int
) -> None:
    """A link's finger-finger collision shell: a capsule round its core and its tip.

    With ``Hand.finger_margin`` the links of different fingers meet through these shells
    alone (their own collision bits: they touch neither the object nor the table nor the
    palm), at the shells' margin. The core's box does not serve: MuJoCo's box-box collider
    misses contacts within the margin where two boxes meet edge to edge (it finds them face
    to face), so two distal phalanges closing on each other at an angle met only once they
    overlapped. A convex mesh of the box honoured the margin, but two flat faces pressed
    together touch at one point that flips between their ends with rounding: the SQ 51 read
    differently at 80 and 170 degrees, the same grasp by its symmetry. A capsule of the
    core's half-thickness (pad included) along the link, whose rounded end is the tip, has
    one contact point against another and an analytic collider that honours the margin; its
    rounded edges are the cast fingers'. It is as tall as it is thick, not as tall as the
    finger is wide: the fingers close in one plane (both sag alike), where they meet. Massless,
    so the dynamics are the cores'.
    """
    half_t = hand.thickness / 2 * _MM
    pad_t = hand.pad_thickness * _MM
    radius = half_t + pad_t / 2
    # Along the link (the capsule's own axis is its z): its rounded end is the tip's.
    half = math.sqrt(0.5)
    body.add_geom(
        name=f"{name}_shell",
        type=mujoco.mjtGeom.mjGEOM_CAPSULE,
        size=[radius, length / 2, 0],
        pos=[length / 2, -side * pad_t / 2, 0],
        quat=[half, 0.0, half, 0.0],
        contype=bit,
        conaffinity=others,
        margin=hand.finger_margin * _MM,
        solref=[contact_solref(math.inf, hand.skin_stiffness, hand.timestep)[0], SHELL_DAMPRATIO],
        solimp=list(SOLIMP),
        mass=0.0,
        group=3,
        rgba=[0.3, 0.3, 0.35, 0.0],
    )


def _material_pairs(
    spec: mujoco.MjSpec,
    model: mujoco.MjModel,
    hand: Hand,
    shape: dict[str, tuple[float, float]],
) -> mujoco.MjModel:
    """Every link-object pair made explicit, its solref from the two materials; recompiled.

    The links' automatic contacts with the object are excluded (MuJoCo's ``<exclude>``
    leaves explicit pairs alone). Each pair's A is the two bodies' ``body_invweight0``
    (translational) summed, read from the first compile; its friction is the object's.
    """
    iw = model.body_invweight0[:, 0]
    obj = model.body("object").id
    for f in hand.fingers:
        for j in range(len(f.links)):
            body = model.body(f"{f.name}_l{j}").id
            spec.add_exclude(bodyname1=f"{f.name}_l{j}", bodyname2="object")
            for g in np.flatnonzero(model.geom_bodyid == body):
                if model.geom(int(g)).name.endswith("_shell"):
                    continue  # finger-finger shells touch no object (_add_shells)
                for name, (_, kpa) in shape.items():
                    og = model.geom(name).id
                    stiffness = contact_stiffness(kpa, math.inf, hand.width)
                    pair = spec.add_pair(geomname1=model.geom(int(g)).name, geomname2=name)
                    pair.condim = 3
                    solref, solimp = material_contact(
                        stiffness, float(iw[body] + iw[obj]), hand.timestep
                    )
                    pair.solref, pair.solimp = list(solref), list(solimp)
                    mu = float(model.geom_friction[og, 0])
                    pair.friction = [mu, mu, 0.005, 0.0001, 0.0001]
    return spec.compile()


_SCENES: dict[tuple, Scene] = {}
_SCENES_LOCK = threading.Lock()  # the simulator's threads share the cache


def _build(catalogue: Catalogue, obj: CatalogueObject, hand: Hand) -> Scene:
    spec = mujoco.MjSpec()
    spec.modelname = f"hapnb_{catalogue.name}_{obj.id}_{hand.name}"
    spec.compiler.degree = False
    spec.option.timestep = hand.timestep
    spec.option.gravity = [0, 0, -9.81]
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    spec.option.noslip_iterations = 0
    spec.option.impratio = IMPRATIO
    if not hand.implicit_damping:
        spec.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_EULERDAMP
    # Multi-point convex collision stays on (MuJoCo's default): a flat link face on a
    # cylinder's side or on a prism's face touches along a line or over an area, and a
    # single contact point would sit at one end of it or the other (a bistable contact
    # whose side flips with rounding, and whose torque tips and turns the object).
    if catalogue.mount == "table":
        spec.worldbody.add_geom(
            name="table",
            type=mujoco.mjtGeom.mjGEOM_PLANE,
            size=[0.5, 0.5, 0.01],
            friction=[0.5, 0.005, 0.0001],
            contype=_TABLE_BITS[0],
            conaffinity=_TABLE_BITS[1],
            rgba=[0.8, 0.8, 0.75, 1],
        )
    shape = _add_object(spec, catalogue, obj, hand)
    _add_hand(spec, hand)
    model = spec.compile()
    if hand.contact == "material":
        model = _material_pairs(spec, model, hand, shape)
    geom_radius = np.full(model.ngeom, math.inf)
    geom_kpa = np.full(model.ngeom, math.inf)
    for name, (radius, kpa) in shape.items():
        geom_radius[model.geom(name).id] = radius
        geom_kpa[model.geom(name).id] = kpa
    pad_body, pad_pos, pad_half = [], [], []
    for f in hand.fingers:
        for j, link in enumerate(f.links):
            face = -f.side * link.surface(hand) * _MM
            for i, centre in enumerate(link.sensors):
                pad_body.append(model.body(f"{f.name}_l{j}").id)
                if link.fingertip is not None and i == len(link.sensors) - 1:
                    # On the tilted fingertip face (drawn untilted).
                    pad_pos.append([centre * _MM, -f.side * link.fingertip[1] * _MM, 0.0])
                else:
                    pad_pos.append([centre * _MM, face, 0.0])
                pad_half.append([hand.pad_length / 2 * _MM, 0.002, hand.width / 2 * _MM * 1.05])
    body = model.body("object").id
    geom_body = model.geom_bodyid
    object_geoms = np.flatnonzero(geom_body == body)
    hand_bodies = (
        {model.body("mount").id}
        | {model.body(name).id for name in ("sag",) if hand.sag_deg}
        | {model.body(f"{f.name}_l{j}").id for f in hand.fingers for j in range(len(f.links))}
    )
    # The hand's geoms that can touch the object or the table (not the finger-finger shells
    # of a hand with ``finger_margin``, :func:`_add_shells`).
    reaches = (model.geom_contype & _OBJECT_BITS[1]) | (model.geom_conaffinity & _OBJECT_BITS[0])
    hand_geoms = np.flatnonzero(np.isin(geom_body, list(hand_bodies)) & (reaches != 0))
    return Scene(
        model=model,
        hand=hand,
        object_body=body,
        free=catalogue.mount == "table",
        proximal_qpos=np.array(
            [model.jnt_qposadr[model.joint(f"{f.name}_j0").id] for f in hand.fingers]
        ),
        tendon_ids=np.array([model.tendon(f"{f.name}_tendon").id for f in hand.fingers]),
        actuator_ids=np.array([model.actuator(f"{f.name}_servo").id for f in hand.fingers]),
        joint_qpos=tuple(
            np.array(
                [model.jnt_qposadr[model.joint(f"{f.name}_j{j}").id] for j in range(len(f.links))]
            )
            for f in hand.fingers
        ),
        joint_dof=tuple(
            np.array(
                [model.jnt_dofadr[model.joint(f"{f.name}_j{j}").id] for j in range(len(f.links))]
            )
            for f in hand.fingers
        ),
        hand_geoms=hand_geoms,
        object_geoms=object_geoms,
        pad_body=np.array(pad_body, dtype=int),
        pad_pos=np.array(pad_pos).reshape(-1, 3),
        pad_half=np.array(pad_half).reshape(-1, 3),
        mocap_id=int(model.body_mocapid[model.body("mount").id]),
        geom_radius_mm=geom_radius,
        geom_contact_kpa=geom_kpa,
    )


def build_scene(catalogue: Catalogue, object_id: object, hand: Hand) -> Scene:
    """Compile (and cache) the scene of one object and one hand.

    Parameters
    ----------
    catalogue : Catalogue
        A loaded catalogue.
    object_id : object
        The object's id.
    hand : Hand
        The hand.

    Returns
    -------
    Scene
    """
    obj = catalogue.object(object_id)
    key = (
        catalogue.mount,
        catalogue.band,
        tuple(sorted({p.height for p in catalogue.poses})),
        tuple(s.spec for s in obj.sections),
        obj.materials,
        obj.sphere_mm,
        hand,
    )
    with _SCENES_LOCK:
        scene = _SCENES.get(key)
        if scene is None:
            if len(_SCENES) > 128:
                _SCENES.clear()
            scene = _SCENES[key] = _build(catalogue, obj, hand)
    return scene
