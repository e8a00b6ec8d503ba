"""Drawings of simulated grasps: the section, the closed fingers, the sensors by reading."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Polygon

from ..schema import sensor_columns_of
from .catalogue import Catalogue
from .hands import Hand
from .simulate import GraspGeometry, grasp_geometry

__all__ = ["SIMULATED", "draw_grasp", "plot_grasp_gallery", "plot_readings_heatmap"]

#: The note every figure made from simulated data carries.
SIMULATED = "Data: hapnb simulator (not the paper's measurements)"


def _link_outline(
    origin: np.ndarray, direction: np.ndarray, length: float, half: float
) -> np.ndarray:
    normal = np.array([-direction[1], direction[0]])
    tip = origin + length * direction
    return np.array(
        [origin + half * normal, tip + half * normal, tip - half * normal, origin - half * normal]
    )


def draw_grasp(
    ax: Axes, geometry: GraspGeometry, *, vmax: float | None = None, title: str | None = None
) -> Any:
    """Draw one grasp on ``ax``: section filled grey, links, sensors coloured by reading.

    Returns the scatter of sensors (for a colour bar).
    """
    hand = geometry.hand
    extent = 120.0
    grid = np.linspace(-extent, extent, 481)
    xx, yy = np.meshgrid(grid, grid + 40.0)
    values = geometry.sdf(np.stack([xx, yy], axis=-1))
    if np.isfinite(values).any() and values.min() < 0:
        ax.contourf(xx, yy, values, levels=[-1e9, 0.0], colors=["0.75"])
        ax.contour(xx, yy, values, levels=[0.0], colors=["0.3"], linewidths=0.8)
    half_core = hand.core_half_width
    half_skin = hand.core_half_width + hand.skin_thickness
    pose = geometry.pose
    for k, f in enumerate(hand.fingers):
        for origin, direction, length in (
            (pose.base[k], pose.proximal_dir[0, k], f.proximal_length),
            (pose.joint[0, k], pose.distal_dir[0, k], f.distal_length),
        ):
            ax.add_patch(
                Polygon(
                    _link_outline(origin, direction, length, half_skin),
                    closed=True,
                    fc="#f2d7b6",
                    ec="none",
                    zorder=2,
                )
            )
            ax.add_patch(
                Polygon(
                    _link_outline(origin, direction, length, half_core),
                    closed=True,
                    fc="#5b6b7c",
                    ec="none",
                    zorder=3,
                )
            )
        ax.text(*(pose.base[k] + np.array([0, -9])), f.name, ha="center", fontsize=7)
    ax.plot([-70, 70], [0, 0], color="black", lw=3, zorder=1)
    centres = geometry.sensors[:, 2, :]
    vmax = vmax or max(float(geometry.tactile.max()), 1.0)
    scatter = ax.scatter(
        centres[:, 0],
        centres[:, 1],
        c=geometry.tactile,
        cmap="inferno",
        vmin=0,
        vmax=vmax,
        s=14,
        edgecolors="white",
        linewidths=0.4,
        zorder=4,
    )
    ax.set_aspect("equal")
    ax.set_xlim(-95, 95)
    ax.set_ylim(-20, 130)
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=8)
    return scatter


def plot_grasp_gallery(
    catalogue: str | Catalogue,
    hand: str | Hand,
    grasps: Sequence[tuple[Any, Any]],
    *,
    ncols: int = 4,
    title: str = "Simulated grasps",
) -> Figure:
    """A grid of :func:`draw_grasp` panels for (object, pose) pairs, one shared colour scale."""
    geometries = [grasp_geometry(catalogue, hand, o, p) for o, p in grasps]
    vmax = max(*(float(g.tactile.max()) for g in geometries), 1.0)
    nrows = int(np.ceil(len(grasps) / ncols))
    fig = Figure(figsize=(2.6 * ncols + 0.8, 2.3 * nrows + 0.6), layout="constrained")
    axes = fig.subplots(nrows, ncols, squeeze=False)
    scatter = None
    for ax, geo, (obj, pose) in zip(axes.flat, geometries, grasps, strict=False):
        scatter = draw_grasp(ax, geo, vmax=vmax, title=f"object {obj}, pose {pose}")
    for ax in axes.flat[len(grasps) :]:
        ax.set_axis_off()
    unit = "kPa" if geometries[0].hand.sensor_kind == "pressure" else "FSR counts"
    fig.colorbar(scatter, ax=axes, label=f"sensor reading ({unit})", shrink=0.7)
    fig.suptitle(title)
    fig.text(0.01, 0.005, SIMULATED, fontsize=7, color="0.35")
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
    fig = Figure(figsize=(0.22 * len(sensors) + 2.5, 0.3 * len(mean) + 2.2), layout="constrained")
    ax = fig.add_subplot()
    image = ax.imshow(scaled.to_numpy(), aspect="auto", cmap="magma", interpolation="nearest")
    ax.set_yticks(range(len(mean)), [str(p) for p in mean.index])
    ax.set_xticks(range(len(sensors)), sensors, rotation=90, fontsize=6)
    ax.set_ylabel("pose")
    ax.set_title(title, fontsize=9)
    fig.colorbar(image, ax=ax, label="reading, scaled per sensor (0 = min, 1 = max)")
    fig.text(0.01, 0.005, SIMULATED, fontsize=7, color="0.35")
    return fig
