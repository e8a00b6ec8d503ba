"""Conventions every figure of the package shares: its data-source line and plain log ticks."""

from __future__ import annotations

from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.ticker import LogFormatter

__all__ = ["add_source", "plain_log_ticks"]


def add_source(fig: Figure, text: str, *, fontsize: float = 7, color: str = "0.35") -> None:
    """Write where the figure's data come from, left-aligned under everything else.

    The line is the figure's ``supxlabel``, for which a constrained layout keeps room, so it
    never runs into the axes' own labels (a ``fig.text`` at a fixed height did).

    Parameters
    ----------
    fig : Figure
        A figure with ``layout="constrained"``.
    text : str
        The source, e.g. ``"Data: hapnb simulator (not the papers' measurements)"``; it may
        hold line breaks.
    fontsize : float, default=7
    color : str, default="0.35"
    """
    fig.supxlabel(text, x=0.01, ha="left", fontsize=fontsize, color=color)


def plain_log_ticks(ax: Axes, axis: str = "y") -> None:
    """Label a log axis with plain numbers (3, 10, 20), not powers of ten (3 x 10^0).

    Which ticks carry a label stays matplotlib's choice: every decade, and the minor ticks
    2, 3, 4, 6 of each decade where the axis spans less than about two decades.
    """
    target = ax.yaxis if axis == "y" else ax.xaxis
    target.set_major_formatter(LogFormatter())
    target.set_minor_formatter(LogFormatter(labelOnlyBase=False, minor_thresholds=(2, 0.4)))
