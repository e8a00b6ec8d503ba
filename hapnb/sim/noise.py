"""The uncertainty of a simulated grasp, all of it explicit."""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, fields

import numpy as np

__all__ = ["Noise", "placement_draws"]


@dataclass(frozen=True)
class Noise:
    """Uncertainty of a simulated grasp. All zero by default (exact, repeatable grasps).

    Attributes
    ----------
    orientation_error : float
        Half-width of a uniform rotation of the object about its vertical axis
        relative to the hand, drawn per grasp, degrees (the paper's Scenario 2 uses 20).
    position_offset : float
        Half-width of a uniform offset of the object's centre along each hand
        axis, mm.
    sensor_noise : float
        Standard deviation of Gaussian noise on every tactile reading, in the
        sensor's units (kPa, or FSR counts), before the sensor's quantisation and
        clipping to its range.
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
            if (
                isinstance(value, bool)
                or not isinstance(value, numbers.Real)  # numpy's numbers too
                or not math.isfinite(value)
                or value < 0
            ):
                raise ValueError(
                    f"noise level {f.name} must be a finite number >= 0; got {value!r}"
                )


def placement_draws(
    noise: Noise, n: int, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The placement noise of ``n`` grasps, drawn in one fixed order whatever the levels.

    Returns
    -------
    orientation : ndarray of shape (n,)
        Uniform on [-orientation_error, orientation_error], degrees.
    offset : ndarray of shape (n, 2)
        Uniform on [-position_offset, position_offset] along each hand axis, mm.
    jitter_angle : ndarray of shape (n,)
        Normal, mean 0, standard deviation ``jitter_angle``, degrees.
    jitter_position : ndarray of shape (n, 2)
        Normal, mean 0, standard deviation ``jitter_position``, mm.

    Every draw is symmetric about 0: a level scales a fixed unit draw, so levels of 0 give
    exact zeros and the same ``rng`` state gives the same unit draws at every level.
    """
    orientation = rng.uniform(-1.0, 1.0, n) * noise.orientation_error
    offset = rng.uniform(-1.0, 1.0, (n, 2)) * noise.position_offset
    jitter_angle = rng.standard_normal(n) * noise.jitter_angle
    jitter_position = rng.standard_normal((n, 2)) * noise.jitter_position
    return orientation, offset, jitter_angle, jitter_position
