"""Two hands, each a small set of parameters, and the one closing routine they share.

The hand frame: the palm lies along the x axis at y = 0 and faces +y; the
object's centre sits at (0, ``palm_distance``) before any offset. Each finger
is a planar two-link chain (proximal and distal link) whose proximal joint
sits on the palm at ``base``; open, it points along +y; it flexes towards the
object (``side`` +1 rotates counter-clockwise, -1 clockwise).

Closing (:func:`close_fingers`), vectorised over grasps:

1. The tendon turns the whole finger, distal link straight, about the
   proximal joint until any point of either link's skin touches the object;
   the proximal link stops there (under-actuation: contact on the proximal
   link stops it, the tendon then bends the distal joint).
2. The distal link turns about the distal joint until it touches too.
3. The motor stops at its torque threshold. This is modelled as a fixed
   compression ``squeeze`` of the skin at the first contact point: the
   stopping test uses the skin surface pushed ``squeeze`` into the object.
   Joint angles therefore depend on geometry alone, and the object's
   stiffness enters only the pressure, never the angles. (With a true torque
   limit a softer object would let the finger travel a little further; the
   skin is modelled as the compliant part, so that travel is neglected.)

Contact is found exactly for a sampled boundary: a boundary point at polar
coordinates (r, psi) about the pivot, psi measured from the link's start
direction in the flexing sense, is first reached by the link's inner face
(at distance h from its axis) after turning q = psi - asin(h / r), provided
it lies within the link's length and not behind it. The smallest such q over
all boundary points is the contact angle. No time stepping, no iteration.

Sensors sit on the inner skin surface. A sensor reads the mean skin
compression over its footprint (5 samples along the link), as pressure
p = E_eff * compression / skin_thickness with 1 / E_eff = 1 / E_skin +
1 / E_object (skin and object as springs in series). A sensor out of
contact reads 0 before noise. Force-sensitive resistors (the soft gripper)
turn pressure into a saturating analog count, ``full_scale * p / (p +
p_half)``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "HANDS",
    "Finger",
    "Hand",
    "close_fingers",
    "get_hand",
    "reflex_takktile",
    "soft_gripper",
]


@dataclass(frozen=True)
class Finger:
    """One two-link finger.

    Attributes
    ----------
    name : str
        Prefix of its sensor columns (``f1``, ``f2``, ...).
    base : (float, float)
        Proximal joint in the hand frame, mm.
    side : int
        +1 flexes counter-clockwise, -1 clockwise.
    proximal_length, distal_length : float
        Link lengths, mm.
    proximal_sensors, distal_sensors : tuple of float
        Sensor centres along each link, mm from that link's joint.
    """

    name: str
    base: tuple[float, float]
    side: int
    proximal_length: float
    distal_length: float
    proximal_sensors: tuple[float, ...]
    distal_sensors: tuple[float, ...]


@dataclass(frozen=True)
class Hand:
    """A hand: its fingers, skin, sensors and closing limits.

    Attributes
    ----------
    name : str
        Registry name.
    fingers : tuple of Finger
        The fingers.
    palm_distance : float
        Distance of the object's centre from the palm, mm (the set distance).
    core_half_width : float
        Half-thickness of a link's rigid core, mm.
    skin_thickness : float
        Compliant skin over the sensors, mm.
    skin_modulus : float
        Skin stiffness, kPa.
    squeeze : float
        Skin compression at first contact when the motor stops, mm.
    proximal_max, distal_max : float
        Joint limits, degrees.
    open_angle : float
        How far each finger is splayed outwards before closing, degrees; the
        proximal encoder reads 0 at the straight (not splayed) position.
    sensor_length : float
        Footprint of one sensor along the link, mm.
    sensor_kind : {"pressure", "fsr"}
        Pressure in kPa (TakkTile) or a 10-bit FSR count.
    fsr_half_pressure : float
        Pressure at which an FSR reads half scale, kPa.
    fsr_full_scale : float
        FSR count at infinite pressure.
    encoders : bool
        Whether the hand reports joint angles (proximal and tendon spool).
    gravity_sag : float
        Drop of the hand under gravity in the object's frame, mm (the soft gripper's sag).
    """

    name: str
    fingers: tuple[Finger, ...]
    palm_distance: float
    core_half_width: float
    skin_thickness: float
    skin_modulus: float
    squeeze: float
    proximal_max: float
    distal_max: float
    sensor_length: float
    open_angle: float = 20.0
    sensor_kind: str = "pressure"
    fsr_half_pressure: float = 200.0
    fsr_full_scale: float = 1023.0
    encoders: bool = True
    gravity_sag: float = 0.0
    _columns: tuple[str, ...] = field(default=(), repr=False, compare=False)

    @property
    def sensor_columns(self) -> list[str]:
        """Column names of every reading, finger by finger."""
        cols: list[str] = []
        tag = "p" if self.sensor_kind == "pressure" else "s"
        for f in self.fingers:
            if self.encoders:
                cols += [f"{f.name}_proximal_angle", f"{f.name}_spool_angle"]
            cols += [f"{f.name}_proximal_{tag}{i + 1}" for i in range(len(f.proximal_sensors))]
            cols += [f"{f.name}_distal_{tag}{i + 1}" for i in range(len(f.distal_sensors))]
        return cols


def reflex_takktile() -> Hand:
    """A ReFlex-TakkTile-like hand: three under-actuated fingers, 9 pressure sensors each.

    Fingers 1 and 2 sit side by side on one side of the palm, finger 3 is
    opposed. On the real hand the pair is stacked across the grasp plane, so
    the two never collide; the planar model lets both act on the grasp
    height's section, with their joints at two places on the palm, so that
    they touch the section at two places. Each finger: 5 sensors on the proximal link, 4 on the distal
    one, a proximal encoder and a tendon-spool encoder (the sum of both
    joint angles). Link lengths and spacing are of the ReFlex's order of
    size; they are not read from the paper, which does not give them.
    """
    prox = (9.0, 18.0, 27.0, 36.0, 45.0)
    dist = (6.0, 14.0, 22.0, 30.0)
    return Hand(
        name="reflex-takktile",
        fingers=(
            Finger("f1", (54.0, 0.0), +1, 54.0, 38.0, prox, dist),
            Finger("f2", (42.0, 0.0), +1, 54.0, 38.0, prox, dist),
            Finger("f3", (-48.0, 0.0), -1, 54.0, 38.0, prox, dist),
        ),
        palm_distance=42.0,
        core_half_width=5.0,
        skin_thickness=2.0,
        skin_modulus=1000.0,
        squeeze=0.6,
        proximal_max=110.0,
        distal_max=100.0,
        sensor_length=6.0,
    )


def soft_gripper() -> Hand:
    """A soft two-finger gripper with FSRs: 6 on each proximal, 3 on each distal phalanx.

    It approaches the beam perpendicularly and closes to a power grasp at a
    set distance from the beam's centre (``palm_distance``), as in the beam
    study. FSR readings are 10-bit counts. ``gravity_sag`` is zero here; set
    it with :func:`dataclasses.replace`.
    """
    prox = (8.0, 16.0, 24.0, 32.0, 40.0, 48.0)
    dist = (6.0, 15.0, 24.0)
    return Hand(
        name="soft-gripper",
        fingers=(
            Finger("f1", (42.0, 0.0), +1, 56.0, 32.0, prox, dist),
            Finger("f2", (-42.0, 0.0), -1, 56.0, 32.0, prox, dist),
        ),
        palm_distance=52.0,
        core_half_width=5.0,
        skin_thickness=3.0,
        skin_modulus=600.0,
        squeeze=1.2,
        proximal_max=100.0,
        distal_max=90.0,
        sensor_length=5.0,
        sensor_kind="fsr",
        encoders=False,
    )


#: Hands by name.
HANDS = {"reflex-takktile": reflex_takktile, "soft-gripper": soft_gripper}


def get_hand(hand: str | Hand) -> Hand:
    """Return a :class:`Hand` given itself or its registry name.

    Raises
    ------
    ValueError
        For an unknown name, listing the known ones.
    """
    if isinstance(hand, Hand):
        return hand
    if hand not in HANDS:
        raise ValueError(f"unknown hand {hand!r}; known hands: {sorted(HANDS)}")
    return HANDS[hand]()


def _direction(angle: np.ndarray) -> np.ndarray:
    return np.stack([np.cos(angle), np.sin(angle)], axis=-1)


def _first_contact(
    px: np.ndarray,
    py: np.ndarray,
    pivot: np.ndarray,
    start: np.ndarray,
    side: int,
    half_width: float,
    length: float,
    q_max: float,
) -> np.ndarray:
    """Smallest turn q in [0, q_max] at which a turning link's inner face meets a point.

    ``px``, ``py`` (G, N): boundary points in the hand frame (NaN is never
    reached); ``pivot`` (G, 2); ``start`` (G, 2): the link's unit start
    direction.

    With d the start direction, v = point - pivot, c = side * (d x v),
    a = d . v, the point lies at angle psi = atan2(c, a) ahead of the link and
    the inner face (at distance h from the axis) reaches it after turning
    q = psi - asin(h / r), when it is t = sqrt(r^2 - h^2) along the link. By the
    angle-difference identity, r^2 sin q = c t - a h and r^2 cos q = a t + c h.
    A point is reachable if it lies ahead of the outer face (c >= 0, or
    c >= -h with a > 0) and t <= length. Over [0, pi] the turn grows as
    -cos q falls, so the smallest turn is found with one division per point and
    a single ``arccos`` per grasp; a point already under the skin (sin q < 0)
    counts as q = 0.
    """
    f32 = np.float32
    dx = start[:, 0:1].astype(f32)
    dy = start[:, 1:2].astype(f32)
    vx = px - pivot[:, 0:1].astype(f32)
    vy = py - pivot[:, 1:2].astype(f32)
    a = dx * vx
    a += dy * vy
    c = dx * vy
    c -= dy * vx
    if side < 0:
        np.negative(c, out=c)
    vx *= vx
    vy *= vy
    r2 = vx
    r2 += vy  # vx and vy are spent from here on
    h = f32(half_width)
    t = np.subtract(r2, h * h, out=vy)
    valid = t > 0
    valid &= t <= f32(length) * f32(length)
    np.sqrt(np.maximum(t, f32(0.0), out=t), out=t)
    valid &= (c >= 0) | ((c >= -h) & (a > 0))
    sin_q = c * t
    sin_q -= h * a
    cos_q = a * t
    cos_q += h * c
    # -cos q = -cos_q / r2 ranks the turns in [0, pi]; sin q < 0 means q < 0.
    np.divide(cos_q, r2, out=cos_q)
    np.negative(cos_q, out=cos_q)
    cos_q[sin_q < 0] = -1.0
    cos_q[~valid] = np.inf
    best = cos_q.min(axis=1).astype(np.float64)
    q = np.arccos(np.clip(-best, -1.0, 1.0))
    return np.where(np.isfinite(best), np.minimum(q, q_max), q_max)


@dataclass(frozen=True)
class ClosedPose:
    """Joint angles (radians) and link frames of every finger after closing, per grasp."""

    proximal: np.ndarray  # (G, F)
    distal: np.ndarray  # (G, F)
    base: np.ndarray  # (F, 2)
    joint: np.ndarray  # (G, F, 2) distal joint positions
    proximal_dir: np.ndarray  # (G, F, 2)
    distal_dir: np.ndarray  # (G, F, 2)


def close_fingers(hand: Hand, px: np.ndarray, py: np.ndarray) -> ClosedPose:
    """Close every finger of ``hand`` on the given boundaries (hand frame).

    Parameters
    ----------
    hand : Hand
        The hand.
    px, py : ndarray of shape (n_grasps, n_points)
        Boundary points of each grasp's section in the hand frame, mm; NaN for
        an empty section.

    Returns
    -------
    ClosedPose
        Joint angles measured from the open pose (the finger splayed
        ``hand.open_angle`` degrees outwards).
    """
    n = px.shape[0]
    h = hand.core_half_width + hand.skin_thickness - hand.squeeze
    # Opposed fingers meet at the hand's mid-plane x = 0: a wall of points there
    # stops a finger that finds nothing else (each reaches it with its skin).
    wall_y = np.arange(0.0, 160.0, 4.0)
    px = np.concatenate([px, np.zeros((n, wall_y.size))], axis=1).astype(np.float32)
    py = np.concatenate([py, np.broadcast_to(wall_y, (n, wall_y.size))], axis=1).astype(np.float32)
    open_ = np.radians(hand.open_angle)
    qp_max = np.radians(hand.proximal_max) + open_
    qd_max = np.radians(hand.distal_max)
    n_f = len(hand.fingers)
    prox = np.empty((n, n_f))
    dist = np.empty((n, n_f))
    joint = np.empty((n, n_f, 2))
    pdir = np.empty((n, n_f, 2))
    ddir = np.empty((n, n_f, 2))
    for k, f in enumerate(hand.fingers):
        start_angle = np.pi / 2 - f.side * open_
        start = np.broadcast_to(_direction(np.asarray(start_angle)), (n, 2))
        base = np.broadcast_to(np.asarray(f.base, dtype=float), (n, 2))
        q1 = _first_contact(
            px, py, base, start, f.side, h, f.proximal_length + f.distal_length, qp_max
        )
        a1 = start_angle + f.side * q1
        d1 = _direction(a1)
        j = base + f.proximal_length * d1
        q2 = _first_contact(px, py, j, d1, f.side, h, f.distal_length, qd_max)
        prox[:, k], dist[:, k] = q1 - open_, q2
        joint[:, k] = j
        pdir[:, k] = d1
        ddir[:, k] = _direction(a1 + f.side * q2)
    bases = np.array([f.base for f in hand.fingers], dtype=float)
    return ClosedPose(prox, dist, bases, joint, pdir, ddir)


_FOOTPRINT = np.array([-1.0, -0.5, 0.0, 0.5, 1.0])


def sensor_points(hand: Hand, pose: ClosedPose) -> np.ndarray:
    """Footprint sample points of every sensor on the skin surface, hand frame.

    Returns
    -------
    ndarray of shape (n_grasps, n_sensors, 5, 2)
        Sensors in the order of :attr:`Hand.sensor_columns` (encoders excluded).
    """
    out = []
    offset = hand.core_half_width + hand.skin_thickness
    spread = _FOOTPRINT * hand.sensor_length / 2
    for k, f in enumerate(hand.fingers):
        for origin, direction, positions in (
            (
                np.broadcast_to(pose.base[k], pose.joint[:, k].shape),
                pose.proximal_dir[:, k],
                f.proximal_sensors,
            ),
            (pose.joint[:, k], pose.distal_dir[:, k], f.distal_sensors),
        ):
            normal = f.side * np.stack([-direction[:, 1], direction[:, 0]], axis=-1)
            along = np.asarray(positions)[:, None] + spread[None, :]  # (S, 5)
            pts = (
                origin[:, None, None, :]
                + along[None, :, :, None] * direction[:, None, None, :]
                + offset * normal[:, None, None, :]
            )
            out.append(pts)
    return np.concatenate(out, axis=1)
