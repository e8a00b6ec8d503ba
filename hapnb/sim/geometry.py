"""Planar cross-sections as signed distance functions (SDFs), in millimetres.

Why SDFs in numpy rather than a 2-D geometry library: the simulator needs two
things of a cross-section, both vectorised over many grasps at once: (1) the
signed distance at arbitrary points (how deep a sensor presses into the
object) and (2) a dense sampling of the boundary (where a rotating finger link
first touches). An SDF gives (1) directly for circles, rounded rectangles and
polygons, composes by ``min``/``max`` for unions and differences, and gives
(2) by contouring its zero level set (with ``contourpy``, which matplotlib
already depends on). A geometry library such as Shapely would add a
dependency and evaluate point by point.

Sign convention: negative inside, positive outside. Unions and differences of
SDFs are exact outside the shape and a close bound inside it, which is what
shallow contact needs.

A section is described by a plain mapping (the catalogue files use the same
keys), e.g. ``{"shape": "circle", "r": 35}`` or
``{"shape": "union", "parts": [...]}``; see :func:`section_from_spec`.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import contourpy
import numpy as np

__all__ = ["SHAPES", "Section", "section_from_spec"]

SDF = Callable[[np.ndarray], np.ndarray]

#: Millimetres of boundary sampling spent per radian of turning (see _boundary).
_CORNER_WEIGHT = 4.0


def _place(sdf: SDF, at: tuple[float, float], angle_deg: float) -> SDF:
    """Move a primitive: rotate by ``angle_deg`` about its origin, then translate to ``at``."""
    c, s = np.cos(np.radians(angle_deg)), np.sin(np.radians(angle_deg))
    ox, oy = at

    def placed(p: np.ndarray) -> np.ndarray:
        x, y = p[..., 0] - ox, p[..., 1] - oy
        local = np.stack([c * x + s * y, -s * x + c * y], axis=-1)
        return sdf(local)

    return placed


def _circle(r: float) -> SDF:
    def sdf(p: np.ndarray) -> np.ndarray:
        return np.hypot(p[..., 0], p[..., 1]) - r

    return sdf


def _rounded_rect(w: float, h: float, r: float) -> SDF:
    hx, hy = w / 2 - r, h / 2 - r

    def sdf(p: np.ndarray) -> np.ndarray:
        qx = np.abs(p[..., 0]) - hx
        qy = np.abs(p[..., 1]) - hy
        outside = np.hypot(np.maximum(qx, 0), np.maximum(qy, 0))
        inside = np.minimum(np.maximum(qx, qy), 0)
        return outside + inside - r

    return sdf


def _polygon(vertices: np.ndarray) -> SDF:
    v = np.asarray(vertices, dtype=float)
    e = np.roll(v, -1, axis=0) - v
    ee = (e**2).sum(axis=1)

    def sdf(p: np.ndarray) -> np.ndarray:
        w = p[..., None, :] - v  # (..., n_edges, 2)
        t = np.clip((w * e).sum(-1) / ee, 0.0, 1.0)
        d = w - e * t[..., None]
        dist = np.sqrt((d**2).sum(-1).min(-1))
        # Crossing-number parity for inside/outside.
        vy, ny = v[:, 1], np.roll(v, -1, axis=0)[:, 1]
        py = p[..., None, 1]
        crosses = (vy > py) != (ny > py)
        x_at = v[:, 0] + (py - vy) * e[:, 0] / np.where(e[:, 1] == 0, 1.0, e[:, 1])
        inside = (crosses & (p[..., None, 0] < x_at)).sum(-1) % 2 == 1
        return np.where(inside, -dist, dist)

    return sdf


def _empty() -> SDF:
    def sdf(p: np.ndarray) -> np.ndarray:
        return np.full(p.shape[:-1], np.inf)

    return sdf


#: Primitive and composite shapes a section spec may name, with their keys.
SHAPES = {
    "circle": "r",
    "rounded_rect": "w, h, r (corner radius, default 0.5)",
    "polygon": "vertices ([[x, y], ...], counter-clockwise)",
    "union": "parts (list of specs)",
    "difference": "base (spec), cut (spec)",
    "empty": "(nothing at this height: the fingers close on air)",
}


def _build(spec: Mapping[str, Any]) -> SDF:
    if "shape" not in spec:
        raise ValueError(f"section spec {dict(spec)} has no 'shape'; known: {sorted(SHAPES)}")
    kind = spec["shape"]
    at = tuple(spec.get("at", (0.0, 0.0)))
    angle = float(spec.get("angle", 0.0))
    try:
        if kind == "circle":
            sdf = _circle(float(spec["r"]))
        elif kind == "rounded_rect":
            w, h = float(spec["w"]), float(spec["h"])
            r = float(spec.get("r", 0.5))
            if not 0 <= r <= min(w, h) / 2:
                raise ValueError(f"rounded_rect corner radius {r} outside [0, {min(w, h) / 2}]")
            sdf = _rounded_rect(w, h, r)
        elif kind == "polygon":
            sdf = _polygon(np.asarray(spec["vertices"], dtype=float))
        elif kind == "union":
            parts = [_build(p) for p in spec["parts"]]

            def sdf(p: np.ndarray, parts: list[SDF] = parts) -> np.ndarray:
                return np.minimum.reduce([f(p) for f in parts])

        elif kind == "difference":
            base, cut = _build(spec["base"]), _build(spec["cut"])

            def sdf(p: np.ndarray, base: SDF = base, cut: SDF = cut) -> np.ndarray:
                return np.maximum(base(p), -cut(p))

        elif kind == "empty":
            return _empty()
        else:
            raise ValueError(f"unknown shape {kind!r}; known: {sorted(SHAPES)}")
    except KeyError as err:
        raise ValueError(f"shape {kind!r} needs key {err.args[0]!r} ({SHAPES[kind]})") from None
    if at != (0.0, 0.0) or angle:
        sdf = _place(sdf, at, angle)  # type: ignore[arg-type]
    return sdf


@dataclass(frozen=True)
class Section:
    """One planar cross-section: its SDF and a uniform sampling of its boundary.

    Attributes
    ----------
    spec : str
        The JSON text of the spec it was built from (its identity).
    sdf : callable
        ``sdf(points)`` for points of shape (..., 2), in mm.
    boundary : ndarray of shape (n_boundary, 2)
        Boundary points, equally spaced in arc length over all closed curves;
        empty for an empty section.
    radius : float
        Largest distance of the boundary from the origin (0 if empty).
    """

    spec: str
    sdf: SDF
    boundary: np.ndarray
    radius: float

    @property
    def is_empty(self) -> bool:
        """True when nothing is there to touch."""
        return self.boundary.shape[0] == 0


def _boundary(sdf: SDF, n_points: int, resolution: float, extent: float) -> np.ndarray:
    coarse = np.arange(-extent, extent + 1.0, 2.0)
    cx, cy = np.meshgrid(coarse, coarse)
    inside = sdf(np.stack([cx, cy], axis=-1)) < 2.0
    if not inside.any():
        return np.zeros((0, 2))
    lo_x, hi_x = cx[inside].min() - 4.0, cx[inside].max() + 4.0
    lo_y, hi_y = cy[inside].min() - 4.0, cy[inside].max() + 4.0
    gx = np.arange(lo_x, hi_x + resolution / 2, resolution)
    gy = np.arange(lo_y, hi_y + resolution / 2, resolution)
    xx, yy = np.meshgrid(gx, gy)
    values = sdf(np.stack([xx, yy], axis=-1))
    if values.min() >= 0:
        return np.zeros((0, 2))
    grid = (gx, gy)
    lines = contourpy.contour_generator(grid[0], grid[1], values).lines(0.0)
    curves = [np.asarray(c, dtype=float) for c in lines if len(c) > 2]
    # Parametrise each closed curve by arc length plus _CORNER_WEIGHT x turning
    # angle, and sample it uniformly in that parameter: flat sides get evenly
    # spaced points, tight corners get many, so that a corner's extreme point is
    # never missed by more than a few micrometres whatever the curve's start.
    params = []
    for curve in curves:
        closed = np.vstack([curve, curve[:1]]) if not np.allclose(curve[0], curve[-1]) else curve
        seg = np.diff(closed, axis=0)
        length = np.hypot(seg[:, 0], seg[:, 1])
        heading = np.arctan2(seg[:, 1], seg[:, 0])
        turn = np.abs(np.angle(np.exp(1j * np.diff(np.concatenate([heading, heading[:1]])))))
        weight = length + _CORNER_WEIGHT * 0.5 * (turn + np.roll(turn, 1))
        params.append((closed, np.concatenate([[0.0], np.cumsum(weight)])))
    total = sum(p[-1] for _, p in params)
    points = []
    for closed, param in params:
        n = max(3, round(n_points * param[-1] / total))
        target = np.linspace(0.0, param[-1], n, endpoint=False)
        points.append(
            np.column_stack(
                [np.interp(target, param, closed[:, 0]), np.interp(target, param, closed[:, 1])]
            )
        )
    pts = np.concatenate(points)
    # Exactly n_points, so that sections stack into one array.
    idx = np.linspace(0, len(pts), n_points, endpoint=False).astype(int)
    return pts[idx]


@lru_cache(maxsize=512)
def _section_cached(spec_json: str, n_points: int, resolution: float) -> Section:
    spec = json.loads(spec_json)
    sdf = _build(spec)
    boundary = np.zeros((0, 2))
    if spec.get("shape") != "empty":
        boundary = _boundary(sdf, n_points, resolution, extent=150.0)
    radius = float(np.hypot(*boundary.T).max()) if len(boundary) else 0.0
    boundary.setflags(write=False)
    return Section(spec_json, sdf, boundary, radius)


def section_from_spec(
    spec: Mapping[str, Any], *, n_points: int = 720, resolution: float = 0.25
) -> Section:
    """Build (and cache) a cross-section from its spec.

    Parameters
    ----------
    spec : mapping
        ``{"shape": name, ...}`` with the keys listed in :data:`SHAPES`;
        optional ``at`` ([x, y] in mm) and ``angle`` (degrees) place it.
    n_points : int, default=720
        Boundary samples (720 keeps 0.5-degree symmetry for round shapes).
    resolution : float, default=0.25
        Grid step in mm for contouring the boundary.

    Returns
    -------
    Section

    Raises
    ------
    ValueError
        For an unknown shape or a missing key, naming it.

    Examples
    --------
    >>> s = section_from_spec({"shape": "circle", "r": 10})
    >>> round(s.radius, 1)
    10.0
    """
    key = json.dumps(spec, sort_keys=True)
    _build(json.loads(key))  # validate before caching
    return _section_cached(key, n_points, resolution)
