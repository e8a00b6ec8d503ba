"""hapnb: active haptic object identification.

A robot hand grasps an object at known poses; ``hapnb`` decides where to grasp
next so that the object is identified in as few grasps as possible.

Modules
-------
datasets
    Loaders for the published data in ``data/external``.
information
    Binary entropy, the information gain G(o_i, p_j) of Xia et al. (2021),
    MIG/AIG and the pose choice of their Algorithm 1.
identification
    The identification loops (Algorithms 1 and 2) and the accuracy and
    efficiency procedures (Algorithms 3 and 4).
references
    Exact references: the random baseline's expected grasps and the
    minimum-expected-grasps adaptive policy.
schema, grasp_io, descriptions
    The grasp-table schema, loading a researcher's own measurements, and the
    estimator that turns raw grasps into object descriptions (section 2.1).
scenario2, xia2021
    The paper's tables and figures, and Scenario 2 on simulated readings.
beams, beam_plots, beam_confusions
    The beam study: forest votes, a threshold and the next best AoA; why a
    single glance confuses pairs (Fig. 5's causes).
strategies, comparison, beam_comparison, policy_tree
    One interface for every policy and identifier (Bayesian identification,
    expected information gain), and the side-by-side comparisons.
planning, optimum_gap
    Policies that plan in expected grasps or time (rollout of EIG, the exact
    optimum within a budget, a sampled rollout under uncertainty), and their
    ratio to the optimum on random label tables.
sim
    The MuJoCo grasp simulator that provides raw readings.
plotting, comparison_plots, results, paths, pipeline
    Figures, atomic result files, project paths, notebook execution.
"""

from __future__ import annotations

__version__ = "0.1.0"

__all__ = ["__version__"]
