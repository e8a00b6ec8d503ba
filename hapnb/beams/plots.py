"""Figures of the beam study: the confusion matrix (Fig. 5) and the case studies (Figs. 8-9)."""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from hapnb.beams.confusions import CAUSES
from hapnb.beams.dataset import AOA_STEP, BeamDataset
from hapnb.beams.method import GlanceTrace
from hapnb.figures import add_source

__all__ = ["plot_case_study", "plot_confusion"]

_SOURCE = "Data: hapnb MuJoCo simulator (not the paper's measurements)"


def plot_confusion(
    confusion: np.ndarray,
    data: BeamDataset,
    *,
    title: str,
    causes: pd.DataFrame | None = None,
) -> Figure:
    """The 324 x 324 confusion matrix, beams blocked, symmetric-repeat cells outlined in red.

    With ``causes`` (:func:`hapnb.beams.confusions.confusion_causes`) each confused cell is
    filled with the colour of its cause, as in the paper's Fig. 5: red a symmetric repeat,
    green insufficient contact, blue a portion shared with another member.

    Parameters
    ----------
    confusion : ndarray of shape (324, 324)
        Counts, rows true class and columns predicted class, in ``data.labels`` order.
    data : BeamDataset
        For the labels and symmetries.
    title : str
        Title.
    causes : DataFrame, optional
        The cause of each confusion.

    Returns
    -------
    matplotlib.figure.Figure
    """
    n = len(data.labels)
    fig = Figure(figsize=(8.6, 8.0), layout="constrained")
    ax = fig.add_subplot()
    shown = np.where(confusion > 0, confusion, np.nan)
    ax.imshow(
        shown,
        cmap="Greys",
        vmin=0,
        vmax=max(1, np.nanmax(shown)),
        interpolation="nearest",
        origin="upper",
    )
    per_beam = n // len(data.beams)
    for k in range(1, len(data.beams)):
        ax.axhline(k * per_beam - 0.5, color="0.6", lw=0.5)
        ax.axvline(k * per_beam - 0.5, color="0.6", lw=0.5)
    for k, beam in enumerate(data.beams):
        period = data.periods[beam]
        if period == 360:
            continue
        step = period // AOA_STEP
        for i in range(per_beam):
            for j in range(i % step, per_beam, step):
                if i != j:
                    ax.add_patch(
                        Rectangle(
                            (k * per_beam + j - 0.5, k * per_beam + i - 0.5),
                            1,
                            1,
                            fill=False,
                            ec="red",
                            lw=0.3,
                        )
                    )
    if causes is not None and len(causes):
        index = {label: i for i, label in enumerate(data.labels)}
        for _, row in causes.iterrows():
            i, j = index[row["true"]], index[row["predicted"]]
            ax.add_patch(
                Rectangle((j - 1.5, i - 1.5), 3, 3, color=CAUSES[row["cause"]], alpha=0.8, lw=0)
            )
    centres = [k * per_beam + per_beam / 2 for k in range(len(data.beams))]
    ax.set_xticks(centres, [str(b) for b in data.beams], rotation=90, fontsize=7)
    ax.set_yticks(centres, [str(b) for b in data.beams], fontsize=7)
    ax.set_xlabel("predicted beam-angle pair (AoA -170 ... 180 within each beam)")
    ax.set_ylabel("true beam-angle pair")
    ax.set_title(title, fontsize=9)
    add_source(
        fig,
        _SOURCE + "; black: a test grasp predicted there; red outlines: repeated AoAs of\n"
        "symmetric beams; filled: confusions by cause (red symmetric repeat, green "
        "insufficient contact, blue shared portion)",
    )
    return fig


def plot_case_study(run: GlanceTrace, tau: float, *, title: str, top: int = 8) -> Figure:
    """Votes above tau after each glance (left) and I_a of each shift (right), as in Fig. 9.

    Parameters
    ----------
    run : GlanceTrace
        One identification.
    tau : float
        The threshold.
    title : str
        Title.
    top : int, default=8
        Most votes shown per glance.

    Returns
    -------
    matplotlib.figure.Figure
    """
    rows = run.glances
    fig = Figure(figsize=(10, 2.3 * rows + 0.8), layout="constrained")
    axes = fig.subplots(rows, 2, squeeze=False)
    for g in range(rows):
        ax = axes[g, 0]
        votes = list(run.votes_above[g].items())[:top]
        labels = [k for k, _ in votes]
        ax.barh(range(len(votes)), [100 * v for _, v in votes], color="tab:blue")
        ax.set_yticks(range(len(votes)), labels, fontsize=7)
        ax.invert_yaxis()
        ax.axvline(100 * tau, color="black", ls="--", lw=0.8)
        ax.set_xlim(0, 100)
        ax.set_xlabel("votes (%)", fontsize=8)
        ax.set_title(
            f"glance {g + 1} at true AoA {run.aoas[g]}°: votes above τ = {tau:.0%}", fontsize=8
        )
        ax = axes[g, 1]
        if g < len(run.information):
            info = run.information[g]
            shifts = np.arange(1, len(info) + 1) * AOA_STEP
            ax.bar(shifts, info, width=8, color="tab:orange")
            chosen = run.shifts[g]
            ax.bar(
                [chosen],
                [info[chosen // AOA_STEP - 1]],
                width=8,
                color="tab:red",
                label=f"next: shift {chosen}°",
            )
            ax.legend(fontsize=7, frameon=False)
            ax.set_xlabel("AoA shift (degrees, counter-clockwise)", fontsize=8)
            ax.set_ylabel("I_a (counts²)", fontsize=8)
            ax.set_title("information of each candidate shift (eqs. 1-3)", fontsize=8)
        else:
            ax.set_axis_off()
            ax.text(
                0.5,
                0.5,
                f"{run.outcome}: {', '.join(run.answer)}",
                ha="center",
                va="center",
                fontsize=9,
                transform=ax.transAxes,
            )
    fig.suptitle(title, fontsize=10)
    add_source(fig, _SOURCE)
    return fig
