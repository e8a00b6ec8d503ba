"""Object catalogues: objects as stacks of cross-sections, declared in TOML files.

The catalogues ship with the package in ``hapnb/sim/catalogues/``:

* ``xia2021-objects``: the 23 objects of Xia et al. (2021), 4 heights x 4
  approach angles (16 poses, numbered as in their Table 1);
* ``beams-table1``: the 9 beam members of the beam study's Table I, one
  section, 36 approach angles in 10-degree steps (poses named by angle).

A catalogue file declares named ``[shapes]`` (see
:data:`hapnb.sim.geometry.SHAPES`), ``[materials]`` (effective contact
stiffness in kPa) and ``[[objects]]``, each with one section per height.
:func:`load_catalogue` also reads a user's own file of the same form.
"""

from __future__ import annotations

import math
import os
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from .convex import Piece, convex_pieces, piece_extent
from .geometry import SHAPES, Section, section_from_spec

__all__ = [
    "CATALOGUES",
    "MAX_EXTENT_MM",
    "Catalogue",
    "CatalogueObject",
    "Material",
    "Pose",
    "load_catalogue",
]

#: Largest distance of a section's boundary from its centre that a hand can close on, mm.
MAX_EXTENT_MM = 150.0

#: Where an object stands: free on a table under gravity, or fixed like a truss member.
MOUNTS = ("table", "fixed")

#: Catalogues shipped with the package, by name.
CATALOGUES = {
    "xia2021-objects": "xia2021_objects.toml",
    "beams-table1": "beams_table1.toml",
}


@dataclass(frozen=True)
class Pose:
    """A grasp pose: its id, height (index and mm) and approach angle (degrees)."""

    id: int
    height_index: int
    height: float
    angle: float


@dataclass(frozen=True)
class Material:
    """A material: contact stiffness (kPa), friction coefficient, envelope density (kg/m^3)."""

    name: str
    stiffness: float
    friction: float
    density: float


@dataclass(frozen=True)
class CatalogueObject:
    """One object: a section, its convex pieces and a material at each height.

    ``sphere_mm``: a ball's diameter, mm. The scene then builds the object as one sphere
    of that diameter resting on the table, of the first height's material, instead of
    extruding its sections (which stay its cross-sections, for the planar views). None:
    the sections extruded over their height bands.
    """

    id: Any
    name: str
    sections: tuple[Section, ...]
    section_names: tuple[str, ...]
    pieces: tuple[tuple[Piece, ...], ...]
    materials: tuple[Material, ...]
    aoa_collected: Any = None
    sphere_mm: float | None = None

    @property
    def stiffness(self) -> tuple[float, ...]:
        """Contact stiffness at each height, kPa."""
        return tuple(m.stiffness for m in self.materials)


@dataclass(frozen=True)
class Catalogue:
    """Objects and the poses at which each of them can be grasped."""

    name: str
    description: str
    objects: tuple[CatalogueObject, ...]
    poses: tuple[Pose, ...]
    band: float = 55.0
    mount: str = "table"

    def object(self, object_id: Any) -> CatalogueObject:
        """The object with this id; ``ValueError`` naming it if there is none."""
        if isinstance(object_id, bool | np.bool_):
            raise TypeError(f"an object id is expected, not the bool {object_id!r}")
        for obj in self.objects:
            if obj.id == object_id or str(obj.id) == str(object_id):
                return obj
        raise ValueError(
            f"unknown object {object_id!r} in catalogue {self.name!r}; "
            f"known: {[o.id for o in self.objects]}"
        )

    def pose(self, pose_id: Any) -> Pose:
        """The pose with this id; ``ValueError`` naming it if there is none."""
        if isinstance(pose_id, bool | np.bool_):
            raise TypeError(f"a pose id is expected, not the bool {pose_id!r}")
        for pose in self.poses:
            if pose.id == pose_id or (isinstance(pose_id, int | float) and pose.id == pose_id):
                return pose
        raise ValueError(
            f"pose {pose_id!r} is outside catalogue {self.name!r}'s poses "
            f"{[p.id for p in self.poses]}"
        )

    @property
    def object_ids(self) -> list[Any]:
        """Ids of all objects, in file order."""
        return [o.id for o in self.objects]


def _resolve(spec: Any, shapes: Mapping[str, Any], seen: tuple[str, ...] = ()) -> Any:
    if isinstance(spec, str):
        if spec in seen:
            raise ValueError(f"shape {spec!r} refers to itself through {list(seen)}")
        if spec not in shapes:
            raise ValueError(f"unknown shape name {spec!r}; declared shapes: {sorted(shapes)}")
        return _resolve(shapes[spec], shapes, (*seen, spec))
    if isinstance(spec, Mapping):
        return {
            k: _resolve(v, shapes, seen) if k in ("parts", "base", "cut") else v
            for k, v in spec.items()
        }
    if isinstance(spec, list):
        return [_resolve(s, shapes, seen) for s in spec]
    return spec


def _number(value: Any, where: str, *, positive: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ValueError(f"{where} must be a finite number; got {value!r}")
    if value < 0 or (positive and value == 0):
        raise ValueError(f"{where} must be {'> 0' if positive else '>= 0'}; got {value!r}")
    return float(value)


def _coordinate(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ValueError(f"{where} must be a finite number; got {value!r}")
    return float(value)


def _crosses(p: tuple, q: tuple, r: tuple, s: tuple) -> bool:
    """Whether segments pq and rs meet (touching counts)."""

    def side(a: tuple, b: tuple, c: tuple) -> float:
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])

    d1, d2, d3, d4 = side(r, s, p), side(r, s, q), side(p, q, r), side(p, q, s)
    if d1 * d2 < 0 and d3 * d4 < 0:
        return True

    def on(a: tuple, b: tuple, c: tuple, d: float) -> bool:
        inside = min(a[0], b[0]) <= c[0] <= max(a[0], b[0])
        return d == 0 and inside and min(a[1], b[1]) <= c[1] <= max(a[1], b[1])

    return on(r, s, p, d1) or on(r, s, q, d2) or on(p, q, r, d3) or on(p, q, s, d4)


def _check_polygon(vertices: Any, where: str) -> None:
    """No edge of a polygon crosses another (the rest of its checks are convex_pieces')."""
    try:
        pts = [(float(x), float(y)) for x, y in vertices]
    except (TypeError, ValueError):
        return  # not [[x, y], ...]: convex_pieces names it
    n = len(pts)
    if n < 4 or len(set(pts)) != n or not all(math.isfinite(c) for p in pts for c in p):
        return  # a triangle cannot cross itself; the others convex_pieces names
    for i in range(n):
        for j in range(i + 2, n):
            if i == 0 and j == n - 1:
                continue  # neighbouring edges share a vertex
            if _crosses(pts[i], pts[(i + 1) % n], pts[j], pts[(j + 1) % n]):
                raise ValueError(
                    f"{where}: the polygon intersects itself (edge {i + 1} meets edge {j + 1})"
                )


def _check_spec(spec: Any, where: str) -> None:
    """Every field of a (resolved) section spec, before any geometry is built from it."""
    if not isinstance(spec, Mapping):
        raise ValueError(f"{where}: a section is a shape name or a {{shape = ...}} table")
    kind = spec.get("shape")
    if kind not in SHAPES:
        raise ValueError(f"{where}: unknown shape {kind!r}; known: {sorted(SHAPES)}")
    if "at" in spec:
        at = spec["at"]
        if not isinstance(at, list) or len(at) != 2:
            raise ValueError(f"{where}: at must be [x, y]; got {at!r}")
        for c in at:
            _coordinate(c, f"{where}: at")
    if "angle" in spec:
        _coordinate(spec["angle"], f"{where}: angle")
    required = {
        "circle": ("r",),
        "rounded_rect": ("w", "h"),
        "polygon": ("vertices",),
        "union": ("parts",),
        "difference": ("base", "cut"),
        "empty": (),
    }[kind]
    lacking = [k for k in required if k not in spec]
    if lacking:
        raise ValueError(f"{where}: shape {kind!r} needs {lacking} ({SHAPES[kind]})")
    if kind == "polygon":
        _check_polygon(spec["vertices"], where)
    elif kind == "union":
        if not isinstance(spec["parts"], list) or not spec["parts"]:
            raise ValueError(f"{where}: parts must be a non-empty list of shapes")
        for k, part in enumerate(spec["parts"]):
            _check_spec(part, f"{where}, part {k + 1}")
    elif kind == "difference":
        _check_spec(spec["base"], f"{where}, base")
        _check_spec(spec["cut"], f"{where}, cut")


def _poses(table: Any, where: str) -> tuple[tuple[Pose, ...], float]:
    if not isinstance(table, Mapping):
        raise ValueError(f"{where}: missing [poses] table (heights_mm, angles_deg)")
    for key in ("heights_mm", "angles_deg"):
        if key not in table:
            raise ValueError(f"{where}: [poses] has no {key!r}")
        if not isinstance(table[key], list) or not table[key]:
            raise ValueError(f"{where}: [poses] {key} must be a non-empty list; got {table[key]!r}")
    heights = [_number(h, f"{where}: [poses] heights_mm entry") for h in table["heights_mm"]]
    angles = [
        float(_number(abs(a), f"{where}: [poses] angles_deg entry")) and float(a)
        for a in table["angles_deg"]
    ]
    pose_id = table.get("pose_id", "index")
    if pose_id not in ("index", "angle"):
        raise ValueError(f"{where}: [poses] pose_id must be 'index' or 'angle'; got {pose_id!r}")
    by_angle = pose_id == "angle"
    if by_angle and len(heights) > 1:
        raise ValueError(
            f"{where}: [poses] pose_id = 'angle' names poses by angle alone, so it needs one "
            f"height; got {len(heights)} heights (ids would collide)"
        )
    if len(set(angles)) != len(angles) or len(set(heights)) != len(heights):
        raise ValueError(f"{where}: [poses] repeats a height or an angle (pose ids would collide)")
    spacing = min(np.diff(sorted(heights))) if len(heights) > 1 else 55.0
    band = _number(table.get("band_mm", spacing), f"{where}: [poses] band_mm", positive=True)
    poses = []
    for hi, height in enumerate(heights):
        for ai, angle in enumerate(angles):
            pid = round(angle) if by_angle else hi * len(angles) + ai + 1
            poses.append(Pose(pid, hi, height, angle))
    return tuple(poses), band


def _materials(table: Any, where: str) -> dict[str, Material]:
    out = {}
    for name, entry in (table or {}).items():
        field = f"{where}: material {name!r}"
        if not isinstance(entry, Mapping):
            raise ValueError(f"{field} must be a table {{stiffness_kpa, friction, density}}")
        for key in ("stiffness_kpa", "friction", "density"):
            if key not in entry:
                raise ValueError(f"{field} has no {key!r}")
        out[name] = Material(
            name,
            _number(entry["stiffness_kpa"], f"{field} stiffness_kpa", positive=True),
            _number(entry["friction"], f"{field} friction", positive=True),
            _number(entry["density"], f"{field} density", positive=True),
        )
    return out


def load_catalogue(catalogue: str | Path | Catalogue) -> Catalogue:
    """Load a catalogue by name (see :data:`CATALOGUES`) or from a TOML file.

    Parameters
    ----------
    catalogue : str, Path or Catalogue
        A shipped catalogue's name, a path to a TOML file, or a loaded catalogue
        (returned as it is).

    Returns
    -------
    Catalogue

    Raises
    ------
    ValueError
        For an unknown name, an empty catalogue, an unknown shape or material,
        or an object whose number of sections is not the number of heights.
    """
    if isinstance(catalogue, Catalogue):
        return catalogue
    if not isinstance(catalogue, str | os.PathLike):
        raise TypeError(
            f"catalogue must be a catalogue's name {sorted(CATALOGUES)}, a TOML path or a "
            f"loaded Catalogue; got {catalogue!r}"
        )
    if isinstance(catalogue, str) and catalogue in CATALOGUES:
        text = resources.files("hapnb.sim.catalogues").joinpath(CATALOGUES[catalogue]).read_text()
    else:
        path = Path(catalogue)
        if not path.suffix == ".toml" or not path.is_file():
            raise ValueError(
                f"unknown catalogue {str(catalogue)!r}: neither a shipped catalogue "
                f"({sorted(CATALOGUES)}) nor an existing .toml file"
            )
        text = path.read_text()
    where_file = (
        str(catalogue)
        if not isinstance(catalogue, str) or catalogue not in CATALOGUES
        else CATALOGUES[catalogue]
    )
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise ValueError(f"{where_file}: not valid TOML ({err})") from None
    name = data.get("name", str(catalogue))
    where = f"catalogue {where_file}"
    entries = data.get("objects", [])
    if not entries:
        raise ValueError(f"{where}: catalogue {name!r} is empty: it declares no [[objects]]")
    poses, band = _poses(data.get("poses"), where)
    n_heights = len(data["poses"]["heights_mm"])
    mount = data.get("scene", {}).get("mount", "table")
    if mount not in MOUNTS:
        raise ValueError(f"{where}: [scene] mount must be one of {MOUNTS}; got {mount!r}")
    shapes = data.get("shapes", {})
    materials = _materials(data.get("materials"), where)
    objects = []
    for k, entry in enumerate(entries):
        if "id" not in entry:
            raise ValueError(
                f"{where}: object #{k + 1} ({entry.get('name', 'unnamed')!r}) has no 'id'"
            )
        oid = entry["id"]
        obj_where = f"{where}, object {oid!r}"
        if isinstance(oid, bool) or not isinstance(oid, int | str):
            raise ValueError(f"{obj_where}: id must be an integer or a string; got {oid!r}")
        if not isinstance(entry.get("name", ""), str):
            raise ValueError(f"{obj_where}: name must be a string; got {entry['name']!r}")
        collected = entry.get("aoa_collected")
        if collected is not None and collected != "all":
            if not isinstance(collected, list) or len(collected) != 2:
                raise ValueError(
                    f'{obj_where}: aoa_collected must be "all" or [first, last] degrees; '
                    f"got {collected!r}"
                )
            for c in collected:
                _coordinate(c, f"{obj_where}: aoa_collected")
        if "sections" not in entry or not isinstance(entry["sections"], list):
            raise ValueError(f"{obj_where}: missing 'sections' (one shape per height)")
        names = list(entry["sections"])
        if len(names) != n_heights:
            raise ValueError(
                f"{obj_where} has {len(names)} sections; catalogue {name!r} has {n_heights} heights"
            )
        mats = entry.get("section_materials", [entry.get("material")] * n_heights)
        if not isinstance(mats, list) or len(mats) != n_heights:
            raise ValueError(
                f"{obj_where}: section_materials must list one material per height "
                f"({n_heights}); got {mats!r}"
            )
        unknown = [m for m in mats if m not in materials]
        if unknown:
            raise ValueError(
                f"{obj_where} uses unknown material(s) {unknown}; declared: {sorted(materials)}"
            )
        sphere = entry.get("sphere_mm")
        if sphere is not None:
            sphere = _number(sphere, f"{obj_where}: sphere_mm", positive=True)
            if mount != "table":
                raise ValueError(
                    f"{obj_where}: sphere_mm needs a free object on the table; "
                    f"the catalogue's mount is {mount!r}"
                )
        specs = [_resolve(n, shapes) for n in names]
        pieces = []
        for h, spec in enumerate(specs):
            field = f"{obj_where}, section {h + 1} ({names[h] if isinstance(names[h], str) else 'inline'})"
            _check_spec(spec, field)
            found = tuple(convex_pieces(spec, field))
            extent = piece_extent(list(found))
            if extent > MAX_EXTENT_MM:
                raise ValueError(
                    f"{field}: reaches {extent:.0f} mm from its centre, beyond the scene's "
                    f"{MAX_EXTENT_MM:.0f} mm"
                )
            pieces.append(found)
        try:
            sections = tuple(section_from_spec(s) for s in specs)
        except ValueError as err:
            raise ValueError(f"{obj_where}: {err}") from None
        objects.append(
            CatalogueObject(
                id=oid,
                name=entry.get("name", str(oid)),
                sections=sections,
                section_names=tuple(str(n) for n in names),
                pieces=tuple(pieces),
                materials=tuple(materials[m] for m in mats),
                aoa_collected=entry.get("aoa_collected"),
                sphere_mm=sphere,
            )
        )
    ids = [o.id for o in objects]
    if len(set(map(str, ids))) != len(ids):
        raise ValueError(f"{where}: catalogue {name!r} has repeated object ids: {ids}")
    return Catalogue(name, data.get("description", ""), tuple(objects), poses, band, mount)
