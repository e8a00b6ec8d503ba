"""Sensor models: from a pad's normal contact force to the reading a hand reports.

* :class:`TakkTile`: a barometer cast in rubber (Tenzer, Jentoft and Howe,
  "The Feel of MEMS Barometers", IEEE Robotics & Automation Magazine 2014).
  It reads the pressure under its pad, linear up to its saturation, in steps of
  its resolution; an untouched sensor reads its noise about zero, floored at 0
  (the ReFlex driver tares the sensors at start).
* :class:`FSR`: a force-sensing resistor on a 10-bit ADC (Interlink FSR 400
  data sheet): nothing below its turn-on force, then a saturating
  force-to-count curve ``full_scale * F / (F + F_half)``, each part with its
  own gain (part-to-part variation), integer counts in [0, 1023].

Noise is added before quantisation and clipping, so no reading lies below the
sensor's floor or above its range. The constants and their sources are in
:mod:`hapnb.sim.defaults`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["FSR", "TakkTile"]


@dataclass(frozen=True)
class TakkTile:
    """A TakkTile pressure sensor (kPa).

    Attributes
    ----------
    range_kpa : float
        Saturation pressure, kPa.
    resolution_kpa : float
        Quantisation step, kPa.
    """

    range_kpa: float
    resolution_kpa: float

    def read(self, force_n: np.ndarray, area_m2: float, noise: np.ndarray) -> np.ndarray:
        """Readings (kPa) of pads pressed with ``force_n`` newtons, plus ``noise`` (kPa)."""
        pressure = force_n / area_m2 / 1000.0 + noise
        stepped = np.round(pressure / self.resolution_kpa) * self.resolution_kpa
        return np.clip(stepped, 0.0, self.range_kpa)

    @property
    def bounds(self) -> tuple[float, float]:
        """(floor, range) of a reading."""
        return (0.0, self.range_kpa)


@dataclass(frozen=True)
class FSR:
    """A force-sensing resistor read as a 10-bit count.

    Attributes
    ----------
    turn_on_n : float
        Force below which it reads 0, N.
    half_scale_n : float
        Force at which it reads half of ``full_scale``, N.
    full_scale : int
        ADC count at infinite force.
    gain_spread : float
        Relative standard deviation of the part-to-part gain.
    """

    turn_on_n: float
    half_scale_n: float
    full_scale: int
    gain_spread: float

    def gains(self, n_pads: int, seed: int) -> np.ndarray:
        """One fixed gain per part, drawn once for the hand from ``seed``."""
        rng = np.random.default_rng(seed)
        return np.clip(1.0 + self.gain_spread * rng.standard_normal(n_pads), 0.5, 1.5)

    def read(self, force_n: np.ndarray, gains: np.ndarray, noise: np.ndarray) -> np.ndarray:
        """Integer counts of pads pressed with ``force_n`` newtons, plus ``noise`` counts."""
        f = force_n * gains
        counts = np.where(f >= self.turn_on_n, self.full_scale * f / (f + self.half_scale_n), 0.0)
        return np.clip(np.round(counts + noise), 0, self.full_scale - 0).astype(np.int64)

    @property
    def bounds(self) -> tuple[float, float]:
        """(floor, range) of a reading."""
        return (0.0, float(self.full_scale))
