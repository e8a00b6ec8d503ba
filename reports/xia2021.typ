// Report: reproduction of Xia et al. (2021), "On the Efficiency of Haptic Based
// Object Identification". Built by `nox -s reproduce`; every number below is
// read from reports/results/, written by the notebooks in notebooks/.
#set document(title: "hapnb — Xia et al. (2021) reproduced", date: none)
#set page(paper: "a4", margin: 2cm, numbering: "1")
#set text(size: 10pt)
#set heading(numbering: "1.")
#show table.cell.where(y: 0): strong

#let t1 = json("results/table1_summary.json")
#let t2 = json("results/table2_comparison.json")
#let f6 = json("results/figure6_summary.json")
#let seqs = csv("results/ig_sequences.csv", row-type: dictionary)
#let r2(x) = str(calc.round(x, digits: 2))
#let r3(x) = str(calc.round(x, digits: 3))
#let verdict(ok) = if ok { text(fill: rgb("#1a7f37"), weight: "bold")[matches] } else { text(fill: rgb("#b42318"), weight: "bold")[differs] }

#align(center)[
  #text(size: 16pt, weight: "bold")[Xia et al. (2021) reproduced with hapnb]\
  #text(size: 10pt)[Tables 1–2 and Figure 6 (Scenario 1, no uncertainty)]
]

*What this is.* Each table and figure of the paper that can be computed from its published
Table 1 is recomputed here and set beside the paper's own numbers, with a line saying whether
they match and, where they do not, why. The data is the published Table 1
(`data/external/xia2021_table1_labels.csv`); no simulator is used in this report, and
measurements are exact label look-ups. Every number is read from `reports/results/`,
written by the notebooks `01`–`03` when `nox -s reproduce` runs them.

= Table 1: the object descriptions

#figure(image("figures/table1_labels.png", width: 92%),
  caption: [Table 1 of the paper as stored in `data/external/`: the grasp cluster of each object at each pose.])

#table(columns: 4, align: (left, right, right, left),
  [quantity], [paper], [data file], [],
  [objects], [23], [#t1.n_objects], verdict(t1.n_objects == 23),
  [poses], [16], [#t1.n_poses], verdict(t1.n_poses == 16),
  [clusters K (elbow method)], [53], [#t1.n_clusters], verdict(t1.n_clusters == 53),
)
No two objects share a description (duplicates found: #t1.duplicate_descriptions.len()). The closest
pair, #t1.closest_pairs.map(p => [objects #p.at(0) and #p.at(1)]).join(", "), differs at
#t1.fewest_differing_poses pose(s), as the paper says of objects 9 and 10 (the bump on the cap).

= Table 2: information gain at the first iteration

G(o#sub[i], p#sub[j]) of eq. 11 was computed exactly for all 23 objects and 16 poses, with the
average (AIG) and minimum (MIG) over objects, then rounded to the paper's 2 decimals.

#table(columns: 4, align: (left, right, right, left),
  [comparison], [paper], [computed], [],
  [cells equal at 2 decimals (23×16 + AIG + MIG rows)], [#t2.cells], [#t2.matching], verdict(t2.matching == t2.cells),
  [first pose chosen by Algorithm 1], [Pose 1], [Pose #t2.first_pose.pose], verdict(t2.first_pose.pose == 1),
  [poses sharing the largest MIG], [1, 2, 5, 6], [#t2.first_pose.mig_tied.map(str).join(", ")], verdict(t2.first_pose.mig_tied == (1, 2, 5, 6)),
  [largest MIG], [0.10], [#r3(t2.first_pose.max_mig)], verdict(calc.round(t2.first_pose.max_mig, digits: 2) == 0.10),
  [AIG of Pose 1], [0.20], [#r3(t2.first_pose.aig_of_tied.at("1"))], verdict(calc.round(t2.first_pose.aig_of_tied.at("1"), digits: 2) == 0.20),
)
The computed cell nearest to a rounding boundary is #t2.closest_to_rounding_boundary.row at
#t2.closest_to_rounding_boundary.column (#str(calc.round(t2.closest_to_rounding_boundary.value, digits: 5)),
#str(calc.round(t2.closest_to_rounding_boundary.distance, digits: 5)) from the boundary), so no cell's
agreement depends on a rounding convention. Ties between poses are decided on exact values
(tolerance #t2.first_pose.tolerance bits), not on the printed 2-decimal values: Poses 1, 2, 5 and 6 all
print 0.10 as MIG and they are exactly equal; their AIGs differ, and Pose 1's is the largest.

#figure(image("figures/table2_ig.png", width: 92%),
  caption: [Table 2 recomputed from Table 1 (exact values shown to 2 decimals).])

= Figure 6: grasps per object without uncertainty

For each object the figure shows the grasps of the IG approach (Algorithm 1), the random baseline
(Algorithm 2) over #f6.n_trials efficiency trials per object (Algorithm 4, seed #f6.seed), the
baseline's exact expectation, and the grasps of the _optimal_ adaptive policy: the policy with the
least average number of grasps over the 23 objects, found by exhaustive search. Its average is the
dashed line: no policy that stops when one candidate is left can do better on this table.

#figure(image("figures/figure6_grasps.png", width: 100%),
  caption: [Figure 6 recomputed from the published Table 1 with exact measurements.])

#table(columns: 4, align: (left, right, right, left),
  [average grasps over the 23 objects], [paper], [from Table 1], [],
  [IG approach (Algorithm 1)], [#f6.paper_ig_mean], [#r3(f6.ig_mean) (#int(f6.ig_total) grasps)], verdict(calc.round(f6.ig_mean, digits: 2) == f6.paper_ig_mean),
  [random baseline, #f6.n_trials trials per object], [#f6.paper_baseline_mean], [#r3(f6.baseline_mean_trials)], verdict(calc.round(f6.baseline_mean_trials, digits: 2) == f6.paper_baseline_mean),
  [random baseline, exact expectation], [—], [#r3(f6.baseline_exact_mean)], [],
  [optimal adaptive policy (limit)], [—], [#r3(f6.optimal_mean) (#int(f6.optimal_total) grasps)], [],
)

*Why the IG average differs.* The paper's 1.65 implies #r2(f6.paper_ig_total_implied) ≈ 38 grasps
over the 23 objects. On the printed Table 1, Algorithm 1 takes #int(f6.ig_total) grasps, and so does the
optimal policy: #int(f6.optimal_total) is the fewest grasps _any_ adaptive policy can spend on these 23
descriptions when it stops at one candidate (1.70 at two decimals). An average of 1.65 is therefore below
what Table 1 allows; it cannot come from Algorithm 1 run on the printed labels with exact measurements.
It would need one grasp fewer somewhere (for instance a run of the Lego group 18–23 that ended one grasp
early), or a dataset that differs from the printed one. The per-object sequences below are deterministic
and can be checked by hand against Table 1.

*Why the baseline average differs.* The baseline's grasps are random; their exact expectation on Table 1
is #r3(f6.baseline_exact_mean). An average over #f6.n_trials trials per object has a standard error of
#r3(f6.baseline_se_of_trial_mean) (from the exact distribution of each object's grasps), so the paper's
#f6.paper_baseline_mean lies #r2(f6.paper_baseline_z) standard errors above the expectation, which is
unlikely for Algorithm 2 as written (poses drawn without repeats, elimination after every grasp) on this
table. Our own #(f6.n_trials)-trial run gives #r3(f6.baseline_mean_trials), within the expected spread.
The difference points to a baseline that differs from Algorithm 2 as published, or to other labels.

== Grasp sequences of Algorithm 1

#table(columns: 4, align: (right, right, left, left),
  [object], [grasps], [poses grasped], [outcome],
  ..seqs.map(r => (r.object, r.grasps, r.poses, r.outcome)).flatten(),
)

= The simulator behind the raw-data experiments <simulator>

The paper's raw sensor readings are not public. The experiments that need them (building the
dataset from readings, the ±20° scenario) take them from `hapnb.sim`, a planar grasp simulator:
each object is a stack of cross-sections (one per grasp height, declared in
`hapnb/sim/catalogues/xia2021_objects.toml` from the paper's section 3.1.1), the ReFlex-like hand closes
two-link fingers on it until they touch, and each of its 9 pressure sensors per finger reads the
compression of its skin. *Everything in this section is simulated, not the paper's data.*

#figure(image("figures/sim_objects_gallery.png", width: 100%),
  caption: [Simulated grasps of some of the 23 objects (top view of the grasp height; sensors coloured by
  pressure). Simulated data.])

#figure(image("figures/sim_object_readings.png", width: 90%),
  caption: [Simulated readings of one object at its 16 poses (mean of repeats, each sensor scaled to its
  range). Simulated data.])

#v(1em)
#text(size: 8pt, fill: gray)[Built by `nox -s reproduce` (the notebooks through papermill, then this
Typst source). Sections 1–3 use the published Table 1 only; section 4 is simulated.]
