"""The MuJoCo engine: scenes built in code (``MjSpec``), contact physics, sensor models.

Experimental in this release: the pipeline's datasets still come from the planar
engine (:func:`hapnb.sim.simulate_grasps`); this engine has its own
:func:`~hapnb.sim.physics.simulate.simulate_grasps` with the same table schema and a
diagnostics table, and its invariants are tested in ``tests/test_sim_physics.py``.

* :mod:`~hapnb.sim.physics.hands`: the ReFlex-like hand and the soft gripper, as parameters;
* :mod:`~hapnb.sim.physics.scene`: MuJoCo scenes from the catalogues;
* :mod:`~hapnb.sim.physics.sensors`: TakkTile and FSR models;
* :mod:`~hapnb.sim.physics.simulate`: batches of grasps through ``mujoco.rollout``;
* :mod:`~hapnb.sim.physics.drawing`: matplotlib top and side views of settled grasps.
"""

from __future__ import annotations

from .hands import HANDS, Hand, get_hand
from .simulate import STOPS, SettledGrasp, settle_grasps, simulate_grasps

__all__ = ["HANDS", "STOPS", "Hand", "SettledGrasp", "get_hand", "settle_grasps", "simulate_grasps"]
