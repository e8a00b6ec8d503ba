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

import tomllib
from collections.abc import Mapping
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

from .geometry import Section, section_from_spec

__all__ = ["CATALOGUES", "Catalogue", "CatalogueObject", "Pose", "load_catalogue"]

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
class CatalogueObject:
    """One object: a section and a contact stiffness (kPa) at each height."""

    id: Any
    name: str
    sections: tuple[Section, ...]
    section_names: tuple[str, ...]
    stiffness: tuple[float, ...]
    aoa_collected: Any = None


@dataclass(frozen=True)
class Catalogue:
    """Objects and the poses at which each of them can be grasped."""

    name: str
    description: str
    objects: tuple[CatalogueObject, ...]
    poses: tuple[Pose, ...]

    def object(self, object_id: Any) -> CatalogueObject:
        """The object with this id; ``ValueError`` naming it if there is none."""
        for obj in self.objects:
            if obj.id == object_id or str(obj.id) == str(object_id):
                return obj
        raise ValueError(
            f"unknown object {object_id!r} in catalogue {self.name!r}; "
            f"known: {[o.id for o in self.objects]}"
        )

    def pose(self, pose_id: Any) -> Pose:
        """The pose with this id; ``ValueError`` naming it if there is none."""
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


def _poses(table: Mapping[str, Any]) -> tuple[Pose, ...]:
    heights = [float(h) for h in table["heights_mm"]]
    angles = [float(a) for a in table["angles_deg"]]
    by_angle = table.get("pose_id") == "angle"
    poses = []
    for hi, height in enumerate(heights):
        for ai, angle in enumerate(angles):
            pid = round(angle) if by_angle else hi * len(angles) + ai + 1
            poses.append(Pose(pid, hi, height, angle))
    return tuple(poses)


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
    data = tomllib.loads(text)
    name = data.get("name", str(catalogue))
    entries = data.get("objects", [])
    if not entries:
        raise ValueError(f"catalogue {name!r} is empty: it declares no [[objects]]")
    poses = _poses(data["poses"])
    n_heights = len(data["poses"]["heights_mm"])
    shapes = data.get("shapes", {})
    materials = data.get("materials", {})
    objects = []
    for entry in entries:
        oid = entry["id"]
        names = list(entry["sections"])
        if len(names) != n_heights:
            raise ValueError(
                f"object {oid!r} has {len(names)} sections; catalogue {name!r} has "
                f"{n_heights} heights"
            )
        mats = entry.get("section_materials", [entry.get("material")] * n_heights)
        unknown = [m for m in mats if m not in materials]
        if unknown:
            raise ValueError(
                f"object {oid!r} uses unknown material(s) {unknown}; declared: {sorted(materials)}"
            )
        sections = tuple(section_from_spec(_resolve(n, shapes)) for n in names)
        objects.append(
            CatalogueObject(
                id=oid,
                name=entry.get("name", str(oid)),
                sections=sections,
                section_names=tuple(str(n) for n in names),
                stiffness=tuple(float(materials[m]) for m in mats),
                aoa_collected=entry.get("aoa_collected"),
            )
        )
    ids = [o.id for o in objects]
    if len(set(map(str, ids))) != len(ids):
        raise ValueError(f"catalogue {name!r} has repeated object ids: {ids}")
    return Catalogue(name, data.get("description", ""), tuple(objects), poses)
