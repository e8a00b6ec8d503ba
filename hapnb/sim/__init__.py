"""A planar grasp simulator: readings from geometry, contact and sensor models.

Neither paper's raw sensor data is public, so every experiment that needs raw
measurements takes them from here, and every figure made from them says so.

* :mod:`~hapnb.sim.geometry`: cross-sections as signed distance functions;
* :mod:`~hapnb.sim.catalogue`: the object and beam catalogues (TOML data);
* :mod:`~hapnb.sim.hands`: the ReFlex-TakkTile-like hand, the soft gripper,
  and the closing routine they share;
* :mod:`~hapnb.sim.simulate`: :func:`simulate_grasps`, the batch call.
"""

from __future__ import annotations

from .catalogue import CATALOGUES, Catalogue, load_catalogue
from .hands import HANDS, Hand, get_hand
from .simulate import Noise, simulate_grasps

__all__ = [
    "CATALOGUES",
    "HANDS",
    "Catalogue",
    "Hand",
    "Noise",
    "get_hand",
    "load_catalogue",
    "simulate_grasps",
]
