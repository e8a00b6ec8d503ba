"""Cross-sections as unions of convex pieces, the form a physics engine collides.

A catalogue section (see :data:`hapnb.sim.geometry.SHAPES`) becomes a list of
:class:`Circle` and :class:`ConvexPolygon` pieces whose union is the section:

* a circle stays a circle (a MuJoCo cylinder);
* a rounded rectangle is convex: one polygon with its corner arcs sampled;
* a polygon is checked (at least 3 vertices, none repeated, non-zero area), kept
  whole when convex and cut into triangles by ear clipping when not;
* a union is the list of its parts' pieces;
* a difference ``base - cut`` is cut exactly for convex cuts: each convex base
  piece P minus a convex cut C is the disjoint union, over C's edges e_i, of
  P intersected with the outside of e_i and the inside of e_1 ... e_(i-1).
  A non-convex cut is removed piece by piece. Circles in a difference are
  sampled as 64-gons first.

Everything is in millimetres, in the section's own frame.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["Circle", "ConvexPolygon", "convex_pieces", "piece_extent"]

#: Vertices per quarter circle when a rounded corner is sampled.
_ARC_STEPS = 3
#: Vertices of a circle sampled for a difference.
_CIRCLE_STEPS = 64
#: Pieces thinner than this (mm^2 of area) are dropped.
_MIN_AREA = 1e-3


@dataclass(frozen=True)
class Circle:
    """A disc of radius ``r`` centred at ``centre`` (mm)."""

    centre: tuple[float, float]
    r: float


@dataclass(frozen=True)
class ConvexPolygon:
    """A convex polygon, vertices counter-clockwise, shape (n, 2), mm."""

    vertices: np.ndarray

    def __eq__(self, other: object) -> bool:
        return isinstance(other, ConvexPolygon) and np.array_equal(self.vertices, other.vertices)

    def __hash__(self) -> int:
        return hash(self.vertices.tobytes())


Piece = Circle | ConvexPolygon


def _area(v: np.ndarray) -> float:
    x, y = v[:, 0], v[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def _is_convex(v: np.ndarray) -> bool:
    e = np.roll(v, -1, axis=0) - v
    cross = e[:, 0] * np.roll(e, -1, axis=0)[:, 1] - e[:, 1] * np.roll(e, -1, axis=0)[:, 0]
    return bool(np.all(cross >= -1e-9) or np.all(cross <= 1e-9))


def _rounded_rect(w: float, h: float, r: float) -> np.ndarray:
    hx, hy = w / 2 - r, h / 2 - r
    if r <= 0:
        return np.array([[hx, -hy], [hx, hy], [-hx, hy], [-hx, -hy]])
    pts = []
    for cx, cy, start in ((hx, -hy, -90.0), (hx, hy, 0.0), (-hx, hy, 90.0), (-hx, -hy, 180.0)):
        a = np.radians(start + np.linspace(0.0, 90.0, _ARC_STEPS + 1))
        pts.append(np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)]))
    return np.concatenate(pts)


def _circle_polygon(c: Circle) -> ConvexPolygon:
    a = np.linspace(0.0, 2 * np.pi, _CIRCLE_STEPS, endpoint=False)
    return ConvexPolygon(
        np.column_stack([c.centre[0] + c.r * np.cos(a), c.centre[1] + c.r * np.sin(a)])
    )


def _clip(poly: np.ndarray, a: np.ndarray, b: np.ndarray, keep_left: bool) -> np.ndarray:
    """Sutherland-Hodgman: keep the part of ``poly`` left (or right) of the line a->b."""
    if len(poly) == 0:
        return poly
    d = b - a
    side = d[0] * (poly[:, 1] - a[1]) - d[1] * (poly[:, 0] - a[0])
    if not keep_left:
        side = -side
    out = []
    n = len(poly)
    for i in range(n):
        p, q = poly[i], poly[(i + 1) % n]
        sp, sq = side[i], side[(i + 1) % n]
        if sp >= 0:
            out.append(p)
        if (sp >= 0) != (sq >= 0):
            t = sp / (sp - sq)
            out.append(p + t * (q - p))
    return np.array(out) if len(out) >= 3 else np.zeros((0, 2))


def _subtract(piece: np.ndarray, cut: np.ndarray) -> list[np.ndarray]:
    """Convex ``piece`` minus convex ``cut`` (both CCW) as disjoint convex polygons."""
    pieces, inside = [], piece
    n = len(cut)
    for i in range(n):
        a, b = cut[i], cut[(i + 1) % n]
        outside = _clip(inside, a, b, keep_left=False)
        if len(outside) and _area(outside) > _MIN_AREA:
            pieces.append(outside)
        inside = _clip(inside, a, b, keep_left=True)
        if len(inside) == 0:
            break
    return pieces


def _ear_clip(v: np.ndarray) -> list[np.ndarray]:
    """Triangulate a simple CCW polygon by ear clipping."""
    idx = list(range(len(v)))
    triangles = []
    guard = 0
    while len(idx) > 3 and guard < 10 * len(v):
        guard += 1
        for k in range(len(idx)):
            i0, i1, i2 = idx[k - 1], idx[k], idx[(k + 1) % len(idx)]
            tri = v[[i0, i1, i2]]
            if _area(tri) <= 1e-12:
                continue
            others = [j for j in idx if j not in (i0, i1, i2)]
            if others and _inside_triangle(v[others], tri).any():
                continue
            triangles.append(tri)
            idx.pop(k)
            break
        else:
            break
    if len(idx) == 3:
        triangles.append(v[idx])
    return triangles


def _inside_triangle(p: np.ndarray, tri: np.ndarray) -> np.ndarray:
    def edge(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return (b[0] - a[0]) * (p[:, 1] - a[1]) - (b[1] - a[1]) * (p[:, 0] - a[0])

    e1, e2, e3 = edge(tri[0], tri[1]), edge(tri[1], tri[2]), edge(tri[2], tri[0])
    return (e1 > 1e-12) & (e2 > 1e-12) & (e3 > 1e-12)


def _polygon(vertices: Any, where: str) -> list[ConvexPolygon]:
    try:
        v = np.asarray(vertices, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{where}: polygon vertices must be numbers [[x, y], ...]") from None
    if v.ndim != 2 or v.shape[1] != 2 or len(v) < 3:
        raise ValueError(f"{where}: a polygon needs at least 3 [x, y] vertices; got {v.tolist()}")
    if not np.isfinite(v).all():
        raise ValueError(f"{where}: polygon vertices must be finite; got {v.tolist()}")
    rounded = [tuple(p) for p in np.round(v, 9)]
    if len(set(rounded)) != len(rounded):
        repeated = sorted({p for p in rounded if rounded.count(p) > 1})
        raise ValueError(f"{where}: polygon repeats vertex {[float(x) for x in repeated[0]]}")
    area = _area(v)
    if abs(area) < _MIN_AREA:
        raise ValueError(f"{where}: polygon has zero area")
    if area < 0:
        v = v[::-1]
    if _is_convex(v):
        return [ConvexPolygon(v)]
    return [ConvexPolygon(t) for t in _ear_clip(v)]


def _place(pieces: list[Piece], at: tuple[float, float], angle_deg: float) -> list[Piece]:
    c, s = np.cos(np.radians(angle_deg)), np.sin(np.radians(angle_deg))
    rot = np.array([[c, -s], [s, c]])
    out: list[Piece] = []
    for p in pieces:
        if isinstance(p, Circle):
            x, y = rot @ np.asarray(p.centre)
            out.append(Circle((float(x + at[0]), float(y + at[1])), p.r))
        else:
            out.append(ConvexPolygon(p.vertices @ rot.T + np.asarray(at)))
    return out


def convex_pieces(spec: Mapping[str, Any], where: str = "section") -> list[Piece]:
    """The convex pieces whose union is a section spec.

    Parameters
    ----------
    spec : mapping
        A section spec (``{"shape": ..., ...}``, see :data:`hapnb.sim.geometry.SHAPES`).
    where : str
        Names the section in error messages (file, object, field).

    Returns
    -------
    list of Circle and ConvexPolygon
        Empty for the ``"empty"`` shape.

    Raises
    ------
    ValueError
        For a degenerate polygon or a non-positive dimension, naming ``where``.

    Examples
    --------
    >>> pieces = convex_pieces({"shape": "difference",
    ...     "base": {"shape": "rounded_rect", "w": 30, "h": 30, "r": 0},
    ...     "cut": {"shape": "rounded_rect", "w": 10, "h": 10, "r": 0}})
    >>> round(sum(abs(_area(p.vertices)) for p in pieces), 6)
    800.0
    """
    kind = spec.get("shape")
    at = tuple(float(x) for x in spec.get("at", (0.0, 0.0)))
    angle = float(spec.get("angle", 0.0))
    pieces: list[Piece]
    if kind == "empty":
        return []
    if kind == "circle":
        r = _positive(spec, "r", where)
        pieces = [Circle((0.0, 0.0), r)]
    elif kind == "rounded_rect":
        w, h = _positive(spec, "w", where), _positive(spec, "h", where)
        r = float(spec.get("r", 0.5))
        pieces = [ConvexPolygon(_rounded_rect(w, h, r))]
    elif kind == "polygon":
        pieces = list(_polygon(spec.get("vertices"), where))
    elif kind == "union":
        pieces = [q for part in spec["parts"] for q in convex_pieces(part, where)]
    elif kind == "difference":
        base = convex_pieces(spec["base"], where)
        cuts = convex_pieces(spec["cut"], where)
        polys = [p if isinstance(p, ConvexPolygon) else _circle_polygon(p) for p in base]
        current = [p.vertices for p in polys]
        for cut in cuts:
            cv = (cut if isinstance(cut, ConvexPolygon) else _circle_polygon(cut)).vertices
            current = [q for piece in current for q in _subtract(piece, cv)]
        pieces = [ConvexPolygon(v) for v in current]
    else:
        raise ValueError(f"{where}: unknown shape {kind!r}")
    return _place(pieces, at, angle) if at != (0.0, 0.0) or angle else pieces


def _positive(spec: Mapping[str, Any], key: str, where: str) -> float:
    value = spec.get(key)
    if isinstance(value, bool) or not isinstance(value, int | float) or not np.isfinite(value):
        raise ValueError(
            f"{where}: {spec.get('shape')} dimension {key!r} must be a number; got {value!r}"
        )
    if value <= 0:
        raise ValueError(
            f"{where}: {spec.get('shape')} dimension {key!r} must be > 0; got {value!r}"
        )
    return float(value)


def piece_extent(pieces: list[Piece]) -> float:
    """Largest distance of any piece's boundary from the section's origin, mm (0 if none)."""
    best = 0.0
    for p in pieces:
        if isinstance(p, Circle):
            best = max(best, float(np.hypot(*p.centre)) + p.r)
        else:
            best = max(best, float(np.hypot(p.vertices[:, 0], p.vertices[:, 1]).max()))
    return best
