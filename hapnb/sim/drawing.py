"""Drawings of settled MuJoCo grasps with matplotlib (no OpenGL).

:func:`draw_grasp` shows one grasp in the hand's frame: a top view at the grasp
height and a side view, with the links, the pads coloured by reading, the
object where it ended, and the hand-object contact points.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import mujoco
import numpy as np
import pandas as pd
from matplotlib import colormaps
from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.collections import PolyCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from scipy.spatial import ConvexHull

from hapnb.figures import add_source
from hapnb.io.schema import sensor_columns_of

from .catalogue import Catalogue, load_catalogue
from .hand_names import get_hand
from .hands import Hand
from .scene import grasp_height
from .simulate import SettledGrasp, settle_grasps

__all__ = [
    "SIMULATED",
    "draw_grasp",
    "plot_grasp_gallery",
    "plot_readings_heatmap",
    "settled_views",
]

#: The note every figure made from simulated data carries.
SIMULATED = "Data: hapnb MuJoCo simulator (not the paper's measurements)"

_MM = 1e-3


def _geom_points(model: mujoco.MjModel, data: mujoco.MjData, g: int) -> np.ndarray:
    """World points (mm) outlining geom ``g``'s volume."""
    t = model.geom_type[g]
    size = model.geom_size[g]
    if t == mujoco.mjtGeom.mjGEOM_BOX:
        local = (
            np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * size
        )
    elif t == mujoco.mjtGeom.mjGEOM_CYLINDER:
        a = np.linspace(0, 2 * np.pi, 32, endpoint=False)
        ring = np.column_stack([size[0] * np.cos(a), size[0] * np.sin(a)])
        local = np.vstack(
            [
                np.column_stack([ring, np.full(32, -size[1])]),
                np.column_stack([ring, np.full(32, size[1])]),
            ]
        )
    elif t == mujoco.mjtGeom.mjGEOM_SPHERE:
        a = np.linspace(0, 2 * np.pi, 32, endpoint=False)
        b = np.linspace(-np.pi / 2, np.pi / 2, 9)
        aa, bb = np.meshgrid(a, b)
        local = size[0] * np.column_stack(
            [
                (np.cos(bb) * np.cos(aa)).ravel(),
                (np.cos(bb) * np.sin(aa)).ravel(),
                np.sin(bb).ravel(),
            ]
        )
    elif t == mujoco.mjtGeom.mjGEOM_MESH:
        m = model.geom_dataid[g]
        start, count = model.mesh_vertadr[m], model.mesh_vertnum[m]
        local = model.mesh_vert[start : start + count]
    else:
        return np.zeros((0, 3))
    return (data.geom_xpos[g] + local @ data.geom_xmat[g].reshape(3, 3).T) / _MM


def _hull(points: np.ndarray) -> np.ndarray | None:
    if len(points) < 3:
        return None
    try:
        return points[ConvexHull(points).vertices]
    except Exception:  # noqa: BLE001 - a flat outline (a thin pad seen edge-on) has no hull
        return None


def settled_views(
    catalogue: str | Catalogue,
    hand: str | Hand,
    object_id: Any,
    pose_id: Any,
    *,
    angle_error: float = 0.0,
) -> dict[str, Any]:
    """Outlines of one settled, noise-free grasp in the hand's frame (u, v, z), mm.

    Returns a dict with ``hand``, ``settled`` (:class:`SettledGrasp`),
    ``height`` (mm), ``top`` and ``side`` (lists of (kind, polygon) with kind
    ``"object"``, ``"link"`` or ``"pad"``), ``pad_force`` (N), ``contacts``
    (hand-frame points) and ``top_object`` (outlines of the object's slice at
    the grasp height).
    """
    cat = load_catalogue(catalogue)
    the_hand = get_hand(hand)
    pose = cat.pose(pose_id)
    settled: SettledGrasp = settle_grasps(
        cat,
        the_hand,
        object_id,
        np.array([pose.height_index]),
        np.array([pose.angle + angle_error]),
        np.zeros((1, 2)),
        n_threads=1,
    )
    model = settled.scene.model
    data = mujoco.MjData(model)
    data.qpos[:] = settled.qpos[0]
    data.mocap_pos[settled.scene.mocap_id] = settled.mocap_pos[0]
    data.mocap_quat[settled.scene.mocap_id] = settled.mocap_quat[0]
    mujoco.mj_forward(model, data)
    origin = settled.mocap_pos[0] / _MM
    yaw = 2 * math.atan2(settled.mocap_quat[0, 3], settled.mocap_quat[0, 0])
    c, s = math.cos(-yaw), math.sin(-yaw)

    def to_hand(p: np.ndarray) -> np.ndarray:
        d = p - origin
        return np.column_stack([c * d[:, 0] - s * d[:, 1], s * d[:, 0] + c * d[:, 1], d[:, 2]])

    objects = set(settled.scene.object_geoms.tolist())

    top, side, top_object = [], [], []
    height = grasp_height(cat, pose.height_index, the_hand)
    for g in range(model.ngeom):
        if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE or model.geom_contype[g] == 0:
            continue
        kind = "object" if g in objects else "link"
        pts = to_hand(_geom_points(model, data, g))
        if not len(pts):
            continue
        top_hull = _hull(pts[:, :2])
        side_hull = _hull(pts[:, [0, 2]])
        if top_hull is not None:
            top.append((kind, top_hull, g))
        if side_hull is not None:
            side.append((kind, side_hull, g))
        if kind == "object" and pts[:, 2].min() <= 0 <= pts[:, 2].max() and top_hull is not None:
            top_object.append(top_hull)
    scene = settled.scene
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    for i, body in enumerate(scene.pad_body):
        rotation = data.xmat[body].reshape(3, 3)
        # The pad's footprint on the link's inner face, drawn 1 mm either side of it.
        local = scene.pad_pos[i] + corners * scene.pad_half[i] * [1.0, 0.5, 1.0]
        pts = to_hand((data.xpos[body] + local @ rotation.T) / _MM)
        for key, cols in (("top", [0, 1]), ("side", [0, 2])):
            hull = _hull(pts[:, cols])
            if hull is not None:
                (top if key == "top" else side).append(("pad", hull, i))
    contacts = to_hand(settled.contacts[0]) if len(settled.contacts[0]) else np.zeros((0, 3))
    return {
        "hand": the_hand,
        "settled": settled,
        "height": height,
        "top": top,
        "side": side,
        "top_object": top_object,
        "pad_force": settled.pad_force[0],
        "contacts": contacts,
    }


def draw_grasp(
    views: dict[str, Any],
    axes: Sequence[Axes],
    *,
    vmax: float | None = None,
    title: str | None = None,
) -> Any:
    """Draw a grasp's top view on ``axes[0]`` and side view on ``axes[1]``.

    Pads are coloured by their normal force (N). Returns the pad collection of
    the top view (for a colour bar).
    """
    force = views["pad_force"]
    vmax = vmax or max(float(force.max()), 1.0)
    cmap = colormaps["viridis"]
    result = None
    for ax, key, cols in ((axes[0], "top", (0, 1)), (axes[1], "side", (0, 2))):
        polys, colours, edges = [], [], []
        for kind, poly, g in views[key]:
            polys.append(poly)
            if kind == "object":
                full = key == "side" or any(np.array_equal(poly, o) for o in views["top_object"])
                colours.append((0.6, 0.65, 0.75, 0.9 if full else 0.25))
                edges.append("0.3")
            elif kind == "pad":
                colours.append(cmap(min(force[g] / vmax, 1.0)))
                edges.append("k")
            else:
                colours.append((0.3, 0.3, 0.33, 0.85))
                edges.append("0.1")
        collection = PolyCollection(polys, facecolors=colours, edgecolors=edges, linewidths=0.5)
        ax.add_collection(collection)
        if len(views["contacts"]):
            ax.plot(views["contacts"][:, cols[0]], views["contacts"][:, cols[1]], "r.", ms=4)
        ax.set_aspect("equal")
        ax.autoscale_view()
        ax.set_xlabel("u (mm)", fontsize=7)
        ax.set_ylabel("v (mm)" if key == "top" else "z (mm)", fontsize=7)
        ax.tick_params(labelsize=6)
        if key == "top":
            result = collection
    if title:
        axes[0].set_title(title, fontsize=7)
    axes[1].set_title("side", fontsize=7)
    return result


def plot_grasp_gallery(
    catalogue: str | Catalogue,
    hand: str | Hand,
    grasps: Sequence[tuple[Any, Any]],
    *,
    angle_error: float = 0.0,
    ncols: int = 2,
    title: str | None = None,
) -> Figure:
    """Top and side views of several noise-free grasps, ``[(object, pose), ...]``.

    Each grasp gets two panels: the top view at the grasp height (the object's
    slice there drawn solid, its other heights faint) and the side view.
    """
    cat = load_catalogue(catalogue)
    views = [settled_views(cat, hand, o, p, angle_error=angle_error) for o, p in grasps]
    vmax = max(*(float(v["pad_force"].max()) for v in views), 1.0)
    nrows = math.ceil(len(views) / ncols)
    # Under the reports' text width (6.6 in) with room for the colour bar's label, which the
    # saved bounding box adds: the 6 pt labels print at 6 pt.
    fig = Figure(figsize=(3.1 * ncols, 1.6 * nrows + 0.7), layout="constrained")
    axes = fig.subplots(nrows, 2 * ncols, squeeze=False, width_ratios=[1.25, 1] * ncols)
    last = None
    for k, (view, (o, p)) in enumerate(zip(views, grasps, strict=True)):
        r, c = divmod(k, ncols)
        obj = cat.object(o)
        stops = ", ".join(view["settled"].stops[0])
        last = draw_grasp(
            view,
            (axes[r, 2 * c], axes[r, 2 * c + 1]),
            vmax=vmax,
            title=f"{obj.name[:22]} ({o}), pose {p}\nstops: {stops}",
        )
    for k in range(len(views), nrows * ncols):
        r, c = divmod(k, ncols)
        axes[r, 2 * c].set_visible(False)
        axes[r, 2 * c + 1].set_visible(False)
    if last is not None:
        sm = ScalarMappable(cmap="viridis", norm=Normalize(0, vmax))
        fig.colorbar(sm, ax=axes, shrink=0.5, label="force on the pad (N)")
    # Wrapped at the figure's width: a longer title would widen the saved bounding box and
    # shrink every label with it in the reports.
    fig.suptitle(f"{title or 'Simulated grasps'} (red dots: contacts)", fontsize=10, wrap=True)
    add_source(fig, SIMULATED, color="0.4")
    return fig


def plot_readings_heatmap(frame: pd.DataFrame, *, title: str) -> Figure:
    """Mean readings of one object across its poses: poses as rows, sensors as columns.

    Each column is scaled to its own range so that encoders (degrees) and
    pressures (kPa) share one colour scale.
    """
    sensors = sensor_columns_of(frame)
    mean = frame.groupby("pose")[sensors].mean()
    span = (mean.max() - mean.min()).replace(0, 1.0)
    scaled = (mean - mean.min()) / span
    fig = Figure(figsize=(0.13 * len(sensors) + 1.8, 0.2 * len(mean) + 1.8), layout="constrained")
    ax = fig.add_subplot()
    image = ax.imshow(scaled.to_numpy(), aspect="auto", cmap="magma", interpolation="nearest")
    ax.set_yticks(range(len(mean)), [str(p) for p in mean.index], fontsize=7)
    ax.set_xticks(range(len(sensors)), sensors, rotation=90, fontsize=6)
    ax.set_ylabel("pose", fontsize=8)
    ax.set_title(title, fontsize=9)
    bar = fig.colorbar(image, ax=ax)
    bar.set_label("reading, scaled per sensor (0 = min, 1 = max)", fontsize=7)
    bar.ax.tick_params(labelsize=7)
    add_source(fig, SIMULATED)
    return fig
