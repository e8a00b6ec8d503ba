"""Simulate batches of grasps: (catalogue, hand, poses, repeats, noise, seed) -> tidy table.

The output follows :mod:`hapnb.schema`: one row per grasp, columns
``object``, ``pose``, ``height``, ``angle``, ``trial`` and one column per
sensor of the hand (:attr:`hapnb.sim.hands.Hand.sensor_columns`); encoder
readings in degrees, TakkTile pressures in kPa, FSR readings in 10-bit counts.

All uncertainty is explicit in :class:`Noise` and all randomness comes from
one seeded generator, drawn in a fixed order, so a seed gives the same table
twice; with every noise level at zero no random number changes the result.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, fields
from typing import Any

import numpy as np
import pandas as pd

from .catalogue import Catalogue, load_catalogue
from .hands import ClosedPose, Hand, close_fingers, get_hand, sensor_points

__all__ = ["GraspGeometry", "Noise", "grasp_geometry", "simulate_grasps"]

_CHUNK = 256


@dataclass(frozen=True)
class Noise:
    """Uncertainty of a simulated grasp. All zero by default (exact, repeatable grasps).

    Attributes
    ----------
    orientation_error : float
        Half-width of a uniform error on the approach angle, degrees (the
        paper's Scenario 2 uses 20).
    position_offset : float
        Half-width of a uniform offset of the object's centre along each hand
        axis, mm.
    sensor_noise : float
        Standard deviation of additive Gaussian noise on every tactile reading,
        in the sensor's units (kPa, or FSR counts).
    encoder_noise : float
        Standard deviation of Gaussian noise on the joint encoders, degrees.
    jitter_angle : float
        Standard deviation of the repeat-to-repeat change of approach angle, degrees.
    jitter_position : float
        Standard deviation of the repeat-to-repeat change of position, mm.
    """

    orientation_error: float = 0.0
    position_offset: float = 0.0
    sensor_noise: float = 0.0
    encoder_noise: float = 0.0
    jitter_angle: float = 0.0
    jitter_position: float = 0.0

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if not isinstance(value, int | float) or not math.isfinite(value) or value < 0:
                raise ValueError(
                    f"noise level {f.name} must be a finite number >= 0; got {value!r}"
                )


def _rotate(points: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rotate points (G, ..., 2) counter-clockwise by angle (G,) radians."""
    c = np.cos(angle).reshape((-1,) + (1,) * (points.ndim - 2))
    s = np.sin(angle).reshape((-1,) + (1,) * (points.ndim - 2))
    x, y = points[..., 0], points[..., 1]
    return np.stack([c * x - s * y, s * x + c * y], axis=-1)


def _readings(
    hand: Hand,
    boundaries: np.ndarray,
    sdfs: Sequence[Any],
    section_idx: np.ndarray,
    stiffness: np.ndarray,
    angle: np.ndarray,
    centre: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, ClosedPose, np.ndarray, np.ndarray]:
    """Noise-free readings of one chunk.

    Returns encoders (G, F, 2) in degrees, tactile (G, S), the closed pose,
    the sensor footprint points (G, S, 5, 2) in the hand frame and the
    object's centre after the palm's push (G, 2).
    """
    pts = boundaries[section_idx]  # (G, N, 2), object frame
    cos, sin = np.cos(-angle)[:, None], np.sin(-angle)[:, None]
    ox, oy = pts[..., 0], pts[..., 1]
    px = cos * ox - sin * oy + centre[:, 0:1]
    py = sin * ox + cos * oy + centre[:, 1:2]
    # The palm stops the approach: an object that would reach behind the palm
    # (y < 0) is met by the palm and sits further out.
    push = np.maximum(-np.min(np.where(np.isnan(py), np.inf, py), axis=1), 0.0)
    py = py + push[:, None]
    centre = centre + np.column_stack([np.zeros_like(push), push])
    pose = close_fingers(hand, px, py)
    sensors = sensor_points(hand, pose)  # (G, S, 5, 2), hand frame
    local = _rotate(sensors - centre[:, None, None, :], angle)
    depth = np.zeros(local.shape[:-1])
    for k in np.unique(section_idx):
        rows = section_idx == k
        depth[rows] = -sdfs[k](local[rows])
    compression = np.clip(depth, 0.0, hand.skin_thickness).mean(axis=-1)
    modulus = 1.0 / (1.0 / hand.skin_modulus + 1.0 / stiffness)
    pressure = modulus[:, None] * compression / hand.skin_thickness
    if hand.sensor_kind == "fsr":
        tactile = hand.fsr_full_scale * pressure / (pressure + hand.fsr_half_pressure)
    else:
        tactile = pressure
    angles = np.degrees(np.stack([pose.proximal, pose.proximal + pose.distal], axis=-1))
    return angles, tactile, pose, sensors, centre


def simulate_grasps(
    catalogue: str | Catalogue,
    hand: str | Hand,
    *,
    poses: Sequence[Any] | None = None,
    objects: Sequence[Any] | None = None,
    repeats: int = 1,
    noise: Noise | None = None,
    seed: int | np.random.Generator | None = 0,
) -> pd.DataFrame:
    """Simulate every (object, pose, repeat) grasp of a batch.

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

    Returns
    -------
    DataFrame
        One row per grasp (see :mod:`hapnb.schema`), ordered by object, pose, trial.

    Raises
    ------
    ValueError
        For an unknown catalogue, hand, object or pose, a negative noise level or
        ``repeats`` below 1.

    Examples
    --------
    >>> frame = simulate_grasps("xia2021-objects", "reflex-takktile", objects=[11], poses=[1])
    >>> frame[["object", "pose", "trial"]].to_numpy().tolist()
    [[11, 1, 0]]
    """
    cat = load_catalogue(catalogue)
    the_hand = get_hand(hand)
    noise = Noise() if noise is None else noise
    if not isinstance(noise, Noise):
        raise TypeError(f"noise must be a hapnb.sim.Noise; got {type(noise).__name__}")
    if int(repeats) != repeats or repeats < 1:
        raise ValueError(f"repeats must be a whole number >= 1; got {repeats!r}")
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    chosen_objects = [cat.object(o) for o in (cat.object_ids if objects is None else objects)]
    chosen_poses = [cat.pose(p) for p in ([p.id for p in cat.poses] if poses is None else poses)]
    if not chosen_objects or not chosen_poses:
        raise ValueError("nothing to simulate: the object or pose list is empty")

    # One stacked table of all sections in the batch.
    sections, section_of = [], {}
    for obj in chosen_objects:
        for sec in obj.sections:
            if sec.spec not in section_of:
                section_of[sec.spec] = len(sections)
                sections.append(sec)
    n_b = max((len(s.boundary) for s in sections), default=0) or 1
    boundaries = np.full((len(sections), n_b, 2), np.nan)
    for k, sec in enumerate(sections):
        if not sec.is_empty:
            boundaries[k, : len(sec.boundary)] = sec.boundary
    sdfs = [s.sdf for s in sections]

    rows = [(o, p, t) for o in chosen_objects for p in chosen_poses for t in range(int(repeats))]
    n = len(rows)
    section_idx = np.array([section_of[o.sections[p.height_index].spec] for o, p, _ in rows])
    stiffness = np.array([o.stiffness[p.height_index] for o, p, _ in rows])
    nominal = np.radians([p.angle for _, p, _ in rows])

    # Randomness, in a fixed order, whatever the levels are.
    orient = rng.uniform(-1.0, 1.0, n) * noise.orientation_error
    offset = rng.uniform(-1.0, 1.0, (n, 2)) * noise.position_offset
    jit_a = rng.standard_normal(n) * noise.jitter_angle
    jit_p = rng.standard_normal((n, 2)) * noise.jitter_position
    angle = nominal + np.radians(orient + jit_a)
    centre = np.column_stack([np.zeros(n), np.full(n, the_hand.palm_distance)]) + offset + jit_p
    if the_hand.gravity_sag:
        centre += _rotate(np.tile([0.0, the_hand.gravity_sag], (n, 1))[:, None, :], -angle)[:, 0]

    n_f = len(the_hand.fingers)
    encoders = np.empty((n, n_f, 2))
    tactile = np.empty(
        (n, sum(len(f.proximal_sensors) + len(f.distal_sensors) for f in the_hand.fingers))
    )
    for start in range(0, n, _CHUNK):
        sl = slice(start, start + _CHUNK)
        encoders[sl], tactile[sl], _, _, _ = _readings(
            the_hand, boundaries, sdfs, section_idx[sl], stiffness[sl], angle[sl], centre[sl]
        )
    tactile = tactile + rng.standard_normal(tactile.shape) * noise.sensor_noise
    encoders = encoders + rng.standard_normal(encoders.shape) * noise.encoder_noise

    columns: dict[str, Any] = {
        "object": [o.id for o, _, _ in rows],
        "pose": [p.id for _, p, _ in rows],
        "height": [p.height for _, p, _ in rows],
        "angle": [p.angle for _, p, _ in rows],
        "trial": [t for _, _, t in rows],
    }
    col = 0
    for k, f in enumerate(the_hand.fingers):
        if the_hand.encoders:
            columns[f"{f.name}_proximal_angle"] = encoders[:, k, 0]
            columns[f"{f.name}_spool_angle"] = encoders[:, k, 1]
        n_s = len(f.proximal_sensors) + len(f.distal_sensors)
        tag = "p" if the_hand.sensor_kind == "pressure" else "s"
        names = [f"{f.name}_proximal_{tag}{i + 1}" for i in range(len(f.proximal_sensors))] + [
            f"{f.name}_distal_{tag}{i + 1}" for i in range(len(f.distal_sensors))
        ]
        for j, name in enumerate(names):
            columns[name] = tactile[:, col + j]
        col += n_s
    return pd.DataFrame(columns)


@dataclass(frozen=True)
class GraspGeometry:
    """Everything about one simulated grasp that a drawing needs (hand frame, mm).

    Attributes
    ----------
    sdf : callable
        The section's SDF in the hand frame.
    pose : ClosedPose
        The closed fingers (one grasp).
    sensors : ndarray of shape (n_sensors, 5, 2)
        Sensor footprints.
    tactile : ndarray of shape (n_sensors,)
        Noise-free readings.
    encoders : ndarray of shape (n_fingers, 2)
        Proximal and spool angles, degrees.
    hand : Hand
        The hand.
    """

    sdf: Any
    pose: ClosedPose
    sensors: np.ndarray
    tactile: np.ndarray
    encoders: np.ndarray
    hand: Hand


def grasp_geometry(
    catalogue: str | Catalogue,
    hand: str | Hand,
    object_id: Any,
    pose_id: Any,
    *,
    angle_error: float = 0.0,
) -> GraspGeometry:
    """The closed hand, sensors and readings of one noise-free grasp, for drawing.

    Parameters
    ----------
    catalogue, hand
        As for :func:`simulate_grasps`.
    object_id, pose_id
        The grasp.
    angle_error : float, default=0
        An orientation error to apply, degrees.

    Returns
    -------
    GraspGeometry
    """
    cat = load_catalogue(catalogue)
    the_hand = get_hand(hand)
    obj, pose = cat.object(object_id), cat.pose(pose_id)
    section = obj.sections[pose.height_index]
    n_b = max(len(section.boundary), 1)
    boundary = np.full((1, n_b, 2), np.nan)
    if not section.is_empty:
        boundary[0] = section.boundary
    angle = np.radians([pose.angle + angle_error])
    centre = np.array([[0.0, the_hand.palm_distance]])
    if the_hand.gravity_sag:
        centre += _rotate(np.array([[[0.0, the_hand.gravity_sag]]]), -angle)[:, 0]
    enc, tac, closed, sensors, centre = _readings(
        the_hand,
        boundary,
        [section.sdf],
        np.zeros(1, dtype=int),
        np.array([obj.stiffness[pose.height_index]]),
        angle,
        centre,
    )

    def hand_sdf(p: np.ndarray) -> np.ndarray:
        flat = p.reshape(1, -1, 2)
        local = _rotate(flat - centre[:, None, :], angle)
        return section.sdf(local).reshape(p.shape[:-1])

    return GraspGeometry(hand_sdf, closed, sensors[0], tac[0], enc[0], the_hand)
