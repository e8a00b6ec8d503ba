// Report: reproduction of Xia et al. (2021), "On the Efficiency of Haptic Based
// Object Identification". Built by `nox -s reproduce`; every number below is
// read from reports/results/, written by the notebooks in notebooks/, and every
// number of the paper from data/external/paper_values.toml.
#set document(title: "hapnb — Xia et al. (2021) reproduced", date: none)
#set page(paper: "a4", margin: 2cm, numbering: "1")
#set text(size: 10pt)
#set heading(numbering: "1.")
// Figures float to the top or bottom of a page, so a figure that does not fit leaves no half-empty page.
#set figure(placement: auto)
#show table.cell.where(y: 0): strong

#let t1 = json("results/table1_summary.json")
#let t2 = json("results/table2_comparison.json")
#let f6 = json("results/figure6_summary.json")
#let seqs = csv("results/ig_sequences.csv", row-type: dictionary)
#let st1 = json("results/sim_table1_summary.json")
#let s2 = json("results/scenario2_summary.json")
#let acc = csv("results/figure7_accuracy.csv", row-type: dictionary)
#let eff = csv("results/figure8_grasps.csv", row-type: dictionary)
#let sim = json("results/sim_summary.json")
#let chk = json("results/sim_physics_checks.json").at("xia2021-objects")
#let mat = csv("results/sim_material_response.csv", row-type: dictionary)
#let planar = toml("planar_model_results.toml")
#let earlier = toml("earlier_runs.toml").xia2021.comparison
#let px = toml("../data/external/paper_values.toml").xia2021
#let pct(x) = str(calc.round(100 * x, digits: 1)) + "%"
#let ids(xs) = xs.map(str).join(", ")
#let r1(x) = str(calc.round(x, digits: 1))
#let r2(x) = str(calc.round(x, digits: 2))
#let r3(x) = str(calc.round(x, digits: 3))
// x with exactly n decimals (0.1 -> "0.10"), as the paper prints.
#let fixed(x, n) = {
  let s = str(calc.round(x, digits: n))
  let parts = s.split(".")
  let frac = if parts.len() > 1 { parts.at(1) } else { "" }
  parts.at(0) + if n > 0 { "." + frac + "0" * (n - frac.len()) } else { "" }
}
// A power of ten as 10^e (1e-12 -> 10^-12), other numbers as m × 10^e.
#let sci(x) = {
  let e = int(calc.floor(calc.log(x)))
  let m = x / calc.pow(10.0, e)
  if calc.abs(m - 1) < 1e-9 { $10^(#e)$ } else { $#calc.round(m, digits: 2) times 10^(#e)$ }
}
#let pose_list(xs) = xs.map(str).join(", ", last: " and ")
#let verdict(ok) = if ok { text(fill: rgb("#1a7f37"), weight: "bold")[matches] } else { text(fill: rgb("#b42318"), weight: "bold")[differs] }

#align(center)[
  #text(size: 16pt, weight: "bold")[Xia et al. (2021) reproduced with hapnb]\
  #text(size: 10pt)[The paper's Tables 1–2 and Figure 6 from its published labels; Scenario 2 and more on simulated grasps]
]

*What this is.* Each table and figure of the paper that can be computed from its published
Table 1 is recomputed here and set beside the paper's own numbers, with a line saying whether
they match and, where they do not, why. Sections 1–3 use the published Table 1 only
(`data/external/xia2021_table1_labels.csv`), with exact label look-ups as measurements. The paper's raw
readings are not public: from section 4 on, the experiments that need them take them from the
simulator, and say so. Every number is read from `reports/results/`, written by the notebooks when
`nox -s reproduce` runs them; the report's figures are numbered in order, and each caption names the
paper's figure it corresponds to.

= Table 1: the object descriptions

#figure(image("figures/table1_labels.png"),
  caption: [Table 1 of the paper as stored in `data/external/`: the grasp cluster of each object at each pose.]) <fig-table1>

#table(columns: 4, align: (left, right, right, left),
  table.header([quantity], [paper], [data file], []),
  [objects], [#px.n_objects], [#t1.n_objects], verdict(t1.n_objects == px.n_objects),
  [poses], [#px.n_poses], [#t1.n_poses], verdict(t1.n_poses == px.n_poses),
  [clusters K (elbow method)], [#px.n_clusters], [#t1.n_clusters], verdict(t1.n_clusters == px.n_clusters),
)
No two objects share a description (duplicates found: #t1.duplicate_descriptions.len()). The closest
pair, #t1.closest_pairs.map(p => [objects #p.at(0) and #p.at(1)]).join(", "), differs at
#t1.fewest_differing_poses pose(s), as the paper says of objects 9 and 10 (the bump on the cap).

= Table 2: information gain at the first iteration

G(o#sub[i], p#sub[j]) of eq. 11 was computed exactly for all #t1.n_objects objects and #t1.n_poses poses, with the
average (AIG) and minimum (MIG) over objects, then rounded to the paper's #px.table2.decimals decimals.

#table(columns: 4, align: (left, right, right, left),
  table.header([comparison], [paper], [computed], []),
  [cells equal at #px.table2.decimals decimals (#t1.n_objects×#t1.n_poses + AIG + MIG rows)], [#t2.cells], [#t2.matching], verdict(t2.matching == t2.cells),
  [first pose chosen by Algorithm 1], [Pose #px.table2.first_pose], [Pose #t2.first_pose.pose], verdict(t2.first_pose.pose == px.table2.first_pose),
  [poses sharing the largest MIG], [#ids(px.table2.mig_tied_poses)], [#ids(t2.first_pose.mig_tied)], verdict(t2.first_pose.mig_tied == px.table2.mig_tied_poses),
  [largest MIG], [#fixed(px.table2.max_mig, px.table2.decimals)], [#r3(t2.first_pose.max_mig)], verdict(calc.round(t2.first_pose.max_mig, digits: px.table2.decimals) == px.table2.max_mig),
  [AIG of Pose #px.table2.first_pose], [#fixed(px.table2.first_pose_aig, px.table2.decimals)], [#r3(t2.first_pose.aig_of_tied.at(str(px.table2.first_pose)))], verdict(calc.round(t2.first_pose.aig_of_tied.at(str(px.table2.first_pose)), digits: px.table2.decimals) == px.table2.first_pose_aig),
)
The computed cell nearest to a rounding boundary is #t2.closest_to_rounding_boundary.row at
#t2.closest_to_rounding_boundary.column (#str(calc.round(t2.closest_to_rounding_boundary.value, digits: 5)),
#str(calc.round(t2.closest_to_rounding_boundary.distance, digits: 5)) from the boundary), so no cell's
agreement depends on a rounding convention. Ties between poses are decided on exact values
(tolerance #sci(t2.first_pose.tolerance) bits), not on the printed #(px.table2.decimals)-decimal values: Poses
#pose_list(t2.first_pose.mig_tied) all print #fixed(t2.first_pose.max_mig, px.table2.decimals) as MIG and they are
equal within that tolerance; their AIGs differ, and Pose #(t2.first_pose.pose)'s is the largest.

#figure(image("figures/table2_ig.png"),
  caption: [Table 2 recomputed from Table 1 (exact values shown to #px.table2.decimals decimals).])

= The paper's Figure 6: grasps per object without uncertainty

For each object the figure shows the grasps of the IG approach (Algorithm 1), the random baseline
(Algorithm 2) over #f6.n_trials efficiency trials per object (Algorithm 4, seed #f6.seed), the
baseline's exact expectation, and the grasps of the _optimal_ adaptive policy: the policy with the
least average number of grasps over the #f6.n_objects objects, found by exhaustive search. Its average is the
dashed line: no policy that stops when one candidate is left can do better on this table.

#figure(image("figures/figure6_grasps.png"),
  caption: [Grasps per object without uncertainty (the paper's Figure 6), recomputed from the published Table 1
  with exact measurements.])

#table(columns: 4, align: (left, right, right, left),
  table.header([average grasps over the #f6.n_objects objects], [paper], [from Table 1], []),
  [IG approach (Algorithm 1)], [#fixed(px.figure6.ig_mean, 2)], [#r3(f6.ig_mean) (#int(f6.ig_total) grasps)], verdict(calc.round(f6.ig_mean, digits: 2) == px.figure6.ig_mean),
  [random baseline, #f6.n_trials trials per object], [#fixed(px.figure6.baseline_mean, 2)], [#r3(f6.baseline_mean_trials)], verdict(calc.round(f6.baseline_mean_trials, digits: 2) == px.figure6.baseline_mean),
  [random baseline, exact expectation], [—], [#r3(f6.baseline_exact_mean)], [],
  [optimal adaptive policy (limit)], [—], [#r3(f6.optimal_mean) (#int(f6.optimal_total) grasps)], [],
)

*Why the IG average differs.* The paper's #fixed(px.figure6.ig_mean, 2) implies #r2(f6.paper_ig_total_implied) ≈ #calc.round(f6.paper_ig_total_implied) grasps
over the #f6.n_objects objects. On the printed Table 1, Algorithm 1 takes #int(f6.ig_total) grasps, and so does the
optimal policy: #int(f6.optimal_total) is the fewest grasps _any_ adaptive policy can spend on these #f6.n_objects
descriptions when it stops at one candidate (#fixed(f6.optimal_mean, 2) at two decimals). An average of #fixed(px.figure6.ig_mean, 2) is therefore below
what Table 1 allows; it cannot come from Algorithm 1 run on the printed labels with exact measurements.
It would need one grasp fewer somewhere (for instance a run of the Lego group 18–23 that ended one grasp
early), or a dataset that differs from the printed one. The per-object sequences below are deterministic
and can be checked by hand against Table 1.

*Why the baseline average differs.* The baseline's grasps are random; their exact expectation on Table 1
is #r3(f6.baseline_exact_mean). An average over #f6.n_trials trials per object has a standard error of
#r3(f6.baseline_se_of_trial_mean) (from the exact distribution of each object's grasps), so the paper's
#fixed(px.figure6.baseline_mean, 2) lies #r2(f6.paper_baseline_z) standard errors above the expectation, which is
unlikely for Algorithm 2 as written (poses drawn without repeats, elimination after every grasp) on this
table. Our own #(f6.n_trials)-trial run gives #r3(f6.baseline_mean_trials), within the expected spread.
The difference points to a baseline that differs from Algorithm 2 as published, or to other labels.

== Grasp sequences of Algorithm 1

#table(columns: 4, align: (right, right, left, left),
  table.header([object], [grasps], [poses grasped], [outcome]),
  ..seqs.map(r => (r.object, r.grasps, r.poses, r.outcome)).flatten(),
)

= The simulator behind the raw-data experiments <simulator>

The paper's raw sensor readings are not public. The experiments that need them (building the
dataset from readings, the ±#(px.scenario2.orientation_error_deg)° scenario) take them from `hapnb.sim`, which runs every grasp in
MuJoCo #sim.mujoco_version. Each object is a stack of cross-sections, one per 80 mm height band, declared
in `hapnb/sim/catalogues/xia2021_objects.toml` from the paper's section 3.1.1 and built into MuJoCo geoms
in code (`MjSpec`: cylinders, and convex mesh prisms for polygons, non-convex sections split into
convex pieces; the two balls are spheres); it stands free on a table under gravity, with a mass and a friction of its material, so
the closing fingers can push and turn it. The ReFlex-like hand is mounted with its fingers horizontal
(placement from the ReFlex's URDF: fingers 1 and 2 side by side, here 26 mm above and below the thumb).
Each finger is a proximal link on a tendon servo, position-controlled along a closing ramp with its force
limited to the torque threshold, and a distal link on a flexure (a spring joint), so a blocked proximal
link lets the distal link wrap: the under-actuated design. The palm and the fingers are solid to each other.
Each finger stops at its torque threshold, against the palm or another finger, or at a joint limit. Its 9 pressure sensors (5 proximal, 4 distal) read the contact force that the pad rubber
spreads over each sensor's footprint, as a TakkTile barometer would: 0 to 25 kPa in steps of 0.05 kPa
(`hapnb/sim/defaults.py` gives the sources). *Everything in this section is simulated, not the paper's data.*

#figure(image("figures/sim_objects_gallery.png"),
  caption: [Settled simulated grasps of some of the #sim.n_objects objects, each as a top view at the grasp height
  and a side view, in the hand's frame. Pads coloured by force; red dots: contacts. Simulated data.])

== Physics checks

Over the noise-free dataset (#chk.n_grasps grasps: every object at every pose):

#table(columns: 2, align: (left, right),
  table.header([check], [simulated]),
  [deepest interpenetration, rigid material (glass, ceramic, metal, hard plastic)], [#r2(chk.deepest_rigid_mm) mm],
  [deepest interpenetration, soft material (balls, bottles)], [#r2(chk.deepest_soft_mm) mm],
  [grasps in which the object slid over 1 mm or turned over 2°], [#pct(chk.moved_share)],
  [mean slide of the object while the fingers close], [#r2(chk.mean_shift_mm) mm],
  [grasps in which the open hand stood back to clear the object], [#pct(chk.standoff_share)],
  [finger stops at the torque threshold while touching], [#chk.stops.torque],
  [finger stops at a joint limit (closing on air)], [#chk.stops.joint_limit],
  [finger stops against the palm or another finger (closing on air)], [#chk.stops.at("hand", default: 0)],
  [finger stops neither touching nor at a limit], [#chk.stops.stall],
  [pads pressed per touching grasp (of #chk.n_tactile)], [#r2(chk.pressed_touching)],
  [distal pads pressed per touching grasp], [#r2(chk.distal_pressed_touching)],
)

*Force over indentation.* The catalogue's stiffness of each material sets the softness of its contacts
(`hapnb/sim/scene.py`: the stiffness in series with the pad rubber's; for the ReFlex, times the pad's width, as
the direct `solref` of each link–object pair, so that the force per millimetre does not depend on the bodies'
masses; for the beam gripper, mapped to MuJoCo's contact time constant). The mean force the fingers press with and the mean force-weighted indentation it causes:

#table(columns: 5, align: (left, right, right, right, right),
  table.header([material], [stiffness (kPa)], [force (N)], [indentation (mm)], [N/mm]),
  ..mat.filter(r => r.catalogue == "xia2021-objects").map(r => (r.material, r.stiffness_kpa, r2(float(r.force_n)), r3(float(r.indentation_mm)), if r.force_per_mm == "" [—] else [#calc.round(float(r.force_per_mm))])).flatten(),
)
Force over indentation grows with the stiffness up to that of the pad rubber and levels off above it, as
springs in series do: on rigid bodies the pad is the compliant part. Of three behaviours once listed here
as gaps, one is now a test that passes in `tests/test_sim.py`: the stiffer of the two balls presses no more pads, its
contact patch being no wider (`test_stiffer_object_presses_no_more_pads`). The test once asked for the higher peak
pressure as well; that held only while the links' impact, at an earlier model's 5.7 rad/s closing, pressed both
balls alike. The other two passed at the 4 ms step and are expected failures at the model's 2 ms step (@xia-hand):
a round object's readings under rotation stay within the dataset's sensor noise
(`test_round_objects_read_alike_under_rotation`), and a box turned by up to 15° turns, on average, toward the fingers'
alignment as they close (`test_free_box_turns_toward_the_fingers`).

#figure(image("figures/sim_object_readings.png"),
  caption: [Simulated readings of one object at its #sim.n_object_poses poses (mean of repeats, each sensor scaled to its
  range). Simulated data.])

== Predictions, before and after the change of physics

The same numbers from the planar contact model the MuJoCo engine replaced (its last report, kept in
`reports/planar_model_results.toml`), and from the MuJoCo engine:

#table(columns: 4, align: (left, right, right, right),
  table.header([prediction], [paper], [planar model], [MuJoCo]),
  [K chosen by the elbow method], [#px.n_clusters], [#planar.xia2021.elbow_k], [#st1.elbow_k],
  [(object, pose) pairs whose repeats split over clusters], [none (assumed)], [#pct(planar.xia2021.split_poses_share)], [#pct(st1.split_poses_share)],
  [Scenario 2: share identified correctly], [not stated], [#pct(planar.xia2021.scenario2_correct)], [#pct(s2.overall_correct)],
  [Scenario 2: average grasps with ±#(px.scenario2.orientation_error_deg)° error], [#fixed(px.scenario2.mean_grasps, 2)], [≥ #planar.xia2021.scenario2_mean_grasps], [#r2(s2.mean_grasps)],
  [average grasps without uncertainty (simulated Table 1)], [#fixed(px.scenario2.mean_grasps_without, 2)], [#planar.xia2021.mean_grasps_without_uncertainty], [#r2(s2.mean_grasps_without)],
)

= From raw readings: the simulated Table 1 (section 2.1)

The dataset was rebuilt from *simulated* readings: the #sim.n_objects objects at the #sim.n_object_poses exact poses, #st1.repeats
repeats each (#st1.n_grasps grasps), with the repeat noise of `hapnb.sim.defaults.DATASET_NOISE`
(#sim.dataset_noise.sensor_noise kPa on the pressures, #sim.dataset_noise.encoder_noise° on the encoders,
#sim.dataset_noise.jitter_angle° and #sim.dataset_noise.jitter_position mm of re-placement between repeats;
set once, with their reasons, and not tuned). Min-max normalisation, K-means with the elbow method and the majority
cluster of each (object, pose) give the descriptions. K-means runs #st1.kmeans_n_init times from different starts
(`n_init`) with seed #st1.kmeans_random_state (`random_state`, the dataset's seed); the elbow is searched
#st1.elbow_search.replace("-", " ") over K = #st1.k_range.at(0) to #st1.k_range.at(1). The elbow rule is local (the corner
of the curve's lower convex hull where the slope falls by the largest factor), so how far the range reaches past the
elbow does not move it; on synthetic grasps with 53 clusters known in advance it finds K within 10% of 53.

#table(columns: 4, align: (left, right, right, left),
  table.header([quantity], [paper], [simulated], []),
  [K chosen by the elbow method], [#px.n_clusters], [#st1.elbow_k], verdict(st1.elbow_k == px.n_clusters),
  [K used (smallest K ≥ elbow with all descriptions unique)], [#px.n_clusters], [#st1.k_used], verdict(st1.k_used == px.n_clusters),
  [objects left indistinguishable at the elbow's K], [none], [#if st1.duplicates_at_elbow.len() == 0 [none] else { st1.duplicates_at_elbow.map(g => "{" + ids(g) + "}").join(", ") }], verdict(st1.duplicates_at_elbow.len() == 0),
  [(object, pose) whose repeats split over clusters], [none (assumed)], [#st1.split_poses of #st1.n_cells (#pct(st1.split_poses_share))], verdict(st1.split_poses == 0),
  [agreement with the published partition (adjusted Rand index)], [1], [#str(calc.round(st1.adjusted_rand_index, digits: 3))], [],
  [first pose of Algorithm 1 on the table], [Pose #px.table2.first_pose], [Pose #st1.first_pose.pose], verdict(st1.first_pose.pose == px.table2.first_pose),
)

*What agrees.* Much of the published table's structure re-emerges from physics alone (compare @fig-table1
and @fig-sim-table1). Every grasp that closes on air falls into one shared cluster, as the paper's cluster 3 does for short
objects at their upper heights. Round objects mostly read alike at the four angles of a height.
180°-symmetric bodies (the spray bottle, the Oral-B bottles, the Lego assemblies) tend to alternate between
two clusters around the angles, as the paper's 47/48 do. Each Lego variant 19–22 differs from 18 at the height
of its extra part, though split repeats add differences at some other poses. Objects whose within-object pose
pattern matches the published one exactly: #ids(st1.same_pose_pattern).

*What does not.* The elbow of the simulated inertia curve lies at K = #(st1.elbow_k), #if st1.elbow_k < px.n_clusters [below] else if st1.elbow_k > px.n_clusters [above] else [at] the paper's #(px.n_clusters).
#if st1.duplicates_at_elbow.len() > 0 [At that K the groups #st1.duplicates_at_elbow.map(g => "{" + ids(g) + "}").join(" and ")
share descriptions, and the paper's premise that all objects are distinguishable is enforced by raising K
to #(st1.k_used).] else [At that K no two objects share a description, so the paper's premise that all objects are
distinguishable holds without raising K (K used: #(st1.k_used)).] The repeats of #pct(st1.split_poses_share) of the (object, pose) pairs fall into more than one
cluster (the worst has only #pct(st1.worst_split_majority_share) in its majority cluster), which the paper
assumes never happens. Two things move a repeat's contacts: the degree of re-placement turns a flat face
against the pads, and the free-standing object slides and turns while the fingers close (in
#pct(chk.moved_share) of the noise-free grasps by more than 1 mm or 2°), settling where the three torque-limited
fingers balance. #if st1.first_pose.pose != px.scenario2.first_pose [On the simulated table Algorithm 1's IG policy
starts at Pose #st1.first_pose.pose (largest MIG #r3(st1.first_pose.max_mig), tied at Pose(s) #pose_list(st1.first_pose.mig_tied)),
not at Pose #px.scenario2.first_pose where the paper's runs start. The Scenario 2 runs below start at Pose #s2.start_pose, as the
paper's did, and choose their later poses on the simulated table; runs that start at IG's own first pose are reported
beside them (@xia-hand).] else [On the simulated table too, Algorithm 1's IG policy starts at Pose #st1.first_pose.pose.]

#let pf = st1.paper_faithful
#let pressed = st1.noise_columns_pressed_noise_free.pairs().filter(p => p.at(1) > 0)
*A deviation from the paper: the noisy-column drop.* The paper normalises every sensor with plain min-max.
`GraspDescriber` by default also leaves out every column whose repeat-to-repeat variance (within each object and
pose) is more than `max_noise_share` (here #st1.max_noise_share) of its total variance, since min-max scaling would
stretch such a column to [0, 1] and its repeat noise would then weigh as much as a real difference. This is a
deviation; the table below shows what it changes. Its reason is not that the left-out columns belong to sensors the dataset never
presses: of the #st1.noise_columns.len() columns left out, #pressed.len() are pressed in noise-free grasps
(#pressed.map(p => raw(p.at(0)) + [ in #p.at(1) #if p.at(1) == 1 [cell] else [cells]]).join(", "), out of #st1.n_cells cells). What they share is that
their readings vary more between repeats than between objects and poses. Both settings, on the same grasps:

#table(columns: 3, align: (left, right, right),
  table.header([simulated Table 1], [noisy columns left out (used above)], [plain min-max (the paper's)]),
  [`max_noise_share`], [#st1.max_noise_share], [none],
  [sensor columns used], [#st1.n_features], [#pf.n_features],
  [K chosen by the elbow method], [#st1.elbow_k], [#pf.elbow_k],
  [K used (all descriptions unique)], [#st1.k_used], [#pf.k_used],
  [(object, pose) whose repeats split over clusters], [#st1.split_poses of #st1.n_cells], [#pf.split_poses of #pf.n_cells],
  [adjusted Rand index with the published partition], [#r3(st1.adjusted_rand_index)], [#r3(pf.adjusted_rand_index)],
  [first pose of Algorithm 1], [Pose #st1.first_pose.pose], [Pose #pf.first_pose.pose],
)
Everything after this table uses the left-out setting; notebook 05's `max_noise_share` parameter switches it (1.0 keeps
every column).

#figure(image("figures/sim_elbow.png"), caption: [Elbow method on the simulated dataset. Simulated data.])
#figure(image("figures/sim_table1.png"), caption: [The simulated Table 1 (compare with @fig-table1). Simulated data.]) <fig-sim-table1>

= Scenario 2: ±#(px.scenario2.orientation_error_deg)° orientation error (section 4.2.2) <scenario2>

Each identification grasp is simulated with a uniform orientation error of up to ±#(s2.orientation_error)° plus the dataset's
noise, classified to its nearest cluster, and Algorithm 1 eliminates candidates as in Scenario 1.
Accuracy (Algorithm 3) and efficiency (Algorithm 4) use #s2.trials trials per object (the paper: #px.trials_per_object),
drawing from #s2.bank_size pre-simulated noisy grasps per (object, pose), never the same grasp twice in one
identification (a grasp read twice would count as two independent measurements).

*How trials are scored* (`hapnb.strategies.evaluation`, the one evaluator of every study). Accuracy is read from
each trial's first attempt: an attempt is an independent identification, distributed as an Algorithm 3 trial. The
grasps of a trial (Algorithm 4) count every grasp of every attempt until one is correct. A trial still wrong after
the evaluator's `max_attempts` attempts stops, keeps the grasps it spent and is flagged `gave_up`: a mean over trials
that include one is a lower bound, and the number of such trials is reported beside it (here #s2.gave_up_trials).

#figure(image("figures/figure7_accuracy.png"), caption: [Accuracy per object with
±#(s2.orientation_error)° orientation error (the paper's Figure 7). Simulated data.])
#figure(image("figures/figure8_grasps.png"), caption: [Grasps per object with
±#(s2.orientation_error)° orientation error (the paper's Figure 8; log scale; bars: mean with 95% interval;
ticks: median). Simulated data.])

#table(columns: 4, align: (left, right, right, left),
  table.header([quantity], [paper], [simulated], []),
  [average grasps without uncertainty], [#fixed(px.scenario2.mean_grasps_without, 2)], [#r2(s2.mean_grasps_without)], verdict(calc.round(s2.mean_grasps_without, digits: 2) == px.scenario2.mean_grasps_without),
  [average grasps with ±#(px.scenario2.orientation_error_deg)° error], [#fixed(px.scenario2.mean_grasps, 2)], [#r2(s2.mean_grasps)], verdict(calc.round(s2.mean_grasps, digits: 2) == px.scenario2.mean_grasps),
  [share of trials identified correctly], [not stated], [#pct(s2.overall_correct)], [],
  [misidentified / unidentified], [not stated], [#pct(s2.overall_misidentified) / #pct(s2.overall_unidentified)], [],
  [most affected objects (by grasps)], [#ids(px.scenario2.most_affected)], [#ids(s2.most_affected_by_grasps)], [#if s2.overlap_with_paper.len() > 0 [shared: #ids(s2.overlap_with_paper)] else [none shared]],
  [average grasps, round objects (#ids(s2.round_objects))], [—], [#r2(s2.mean_grasps_round)], [],
  [average grasps, objects with edges], [—], [#r2(s2.mean_grasps_not_round)], [],
)

#let gg = s2.grasps_not_round_minus_round
#let cg = s2.correct_round_minus_not_round
#let gap_words(g, more, fewer) = if g.at(1) == none [no interval, too few objects in a group] else if g.at(1) > 0 [#more] else if g.at(2) < 0 [#fewer] else [no clear difference]
*What agrees.* On average #r2(s2.mean_grasps_round) grasps for the round objects against
#r2(s2.mean_grasps_not_round) for the others (the others' mean less the round ones' #r2(gg.at(0))#if gg.at(1) != none [, 95% interval
#r2(gg.at(1))–#r2(gg.at(2)) over objects]: #gap_words(gg, [the edged objects need more], [the edged objects need fewer])),
and #pct(s2.correct_round) against #pct(s2.correct_not_round) correct (difference #r1(100 * cg.at(0)) percentage points#if cg.at(1) != none [,
#r1(100 * cg.at(1))–#r1(100 * cg.at(2))]: #gap_words(cg, [the round objects are identified more often], [the round objects are identified less often])).
#if gg.at(1) != none and cg.at(1) != none and gg.at(1) > 0 and cg.at(1) > 0 [As in the paper, round objects shrug off the orientation error and objects with
sharp, angular features do not.] else [The paper's finding, that round objects shrug off the orientation error and
objects with sharp, angular features do not, is not shown at this interval.] The reason is the one the paper gives: turning an edge by up to #(s2.orientation_error)° moves its contact onto other
sensors of the finger, while a circle turned by any angle presses the same sensors.

*What does not, and why.* The simulated uncertainty costs far more than the paper's #fixed(px.scenario2.mean_grasps, 2) grasps: only
#pct(s2.bank_agreement) of the noisy grasps land in the cluster the dataset describes, against #pct(s2.scenario1.bank_agreement) of fresh grasps at the
known poses (Scenario 1, @xia-hand). A turn of up to #(s2.orientation_error)° changes where a flat face meets the pads, and the free object then settles into
another balance of the three fingers; the paper's ±#(px.scenario2.orientation_error_deg)° is a bound, not necessarily a uniform spread. The
simulated numbers are predictions of this model, not estimates of the paper's hardware; no simulator parameter
was adjusted to move them. The bank holds #s2.bank_size grasps per (object, pose) (the planar model's report
used #planar.xia2021.scenario2_bank_size\; the MuJoCo engine is slower, and #s2.bank_size keeps `nox -s reproduce` within its time). #if s2.gave_up_trials > 0 [#s2.gave_up_trials efficiency trials gave up at the attempt limit;
they keep the grasps they spent, so the averages are lower bounds.]

#include "xia_hand.typ"

= Beyond the paper: every strategy on the same simulated data <comparison>

#let cmp = csv("results/comparison_objects.csv", row-type: dictionary)
#let cms = json("results/comparison_objects_summary.json")
#let gaps = csv("results/policy_gap_to_optimum.csv", row-type: dictionary)

One interface (`hapnb.strategies`) runs every policy with every identifier on the same simulated grasps.
The policies are Algorithm 1's IG, the random baseline, the beam paper's variance rule, and the expected
information gain (EIG) computed exactly over outcomes. The identifiers are the paper's hard elimination, and
a Bayesian posterior whose measurement model P(code | object, pose) is learnt, with smoothing, from an
independent bank of practice grasps under the same conditions. Grasps are seen through a finer K-means
codebook (K = #(cms.codebook_k)\; the descriptions keep K = #(cms.descriptions_k)), because the descriptions'
clusters erase differences such as the bump of object 10. The measurement model spreads each practice
grasp's count over the codes near it (a Gaussian kernel over the codebook's centres) and adds Perks'
pseudo-count 1/K (#calc.round(cms.alpha_20, digits: 5)). The bandwidth is chosen on the practice grasps alone, by their
leave-one-out log-likelihood (`select_smoothing`; at ±20°: #cms.bandwidth_20 times the median distance between
neighbouring codes; the grid of bandwidths was set around identifications run by hand at ±20° with bandwidths
#earlier.hand_bandwidths.map(str).join("–"), so it is not blind to results). The pseudo-count is a prior: chosen the same way (in an earlier run,
`reports/earlier_runs.toml`), it ran to the floor of its grid (#earlier.pseudo_count_floor) in #earlier.pseudo_count_at_floor
of the #earlier.pseudo_count_settings settings, and at #earlier.worse_at_sensor_noise_kpa kPa of sensor noise it did worse than the earlier model. The earlier
model, a pseudo-count of 0.5 and no spread, stays in the table as "Bayes, Lidstone": at ±20° EIG with it
reaches #pct(cms.lidstone_accuracy_20) with #r2(cms.lidstone_grasps_20) grasps
(#pct(cms.lidstone_unidentified_20) unidentified). The Bayesian identifier stops at a posterior of
#cms.confidence and answers "unidentified" only when its budget of #cms.budget grasps runs out. Both were
raised after seeing results (they were #earlier.earlier_confidence and #earlier.earlier_budget): a level of
#earlier.earlier_confidence cannot give the goal of #pct(cms.accuracy_goal) accuracy unless the model is exact, and at
#earlier.tried_confidence a budget of #earlier.earlier_budget left trials unidentified. Each pair: #cms.trials_per_object
trials per object, scored by the one evaluator (@scenario2): accuracy at the first attempt (Algorithm 3) and grasps
to a correct answer with restarts (Algorithm 4; a trial still wrong after `max_attempts` attempts keeps the grasps it
spent and is counted under "gave up", so a mean with gave-up trials is a lower bound).

#figure(image("figures/comparison_objects.png"), caption: [Every pair without and with ±#(px.scenario2.orientation_error_deg)°
orientation error. Hatched: the paper's method. Simulated data.])

#table(columns: 6, align: (left, left, left, right, right, right),
  table.header([policy], [identifier], [uncertainty], [accuracy], [grasps (95% interval)], [gave up]),
  ..cmp.map(r => (r.policy, r.identifier, if r.uncertainty == "none" [none (repeat noise)] else [#r.uncertainty], pct(float(r.accuracy)),
    r2(float(r.mean_grasps)) + " (" + r2(float(r.ci_low)) + "–" + r2(float(r.ci_high)) + ")", r.gave_up)).flatten(),
)

#let ig_none = cmp.find(r => r.policy == "IG" and r.identifier == "elimination" and r.uncertainty == "none")
#if ig_none != none [*Two meanings of "without uncertainty".* The setting "none (repeat noise)" above is not Scenario 2's
"without uncertainty" (@scenario2). There every grasp reads its (object, pose)'s description exactly, as in
Scenario 1, and IG + elimination needs #r2(s2.mean_grasps_without) grasps on average. Here every grasp is a fresh
simulated grasp with the dataset's repeat noise (no orientation error), classified to its nearest cluster, so a
grasp of an (object, pose) whose repeats split (#pct(st1.split_poses_share) of them) can land outside its description:
IG + elimination reaches #pct(float(ig_none.accuracy)) accuracy at the first attempt, with
#r2(float(ig_none.mean_grasps)) grasps to a correct answer.]

*The goals, measured in one run.* With ±#(px.scenario2.orientation_error_deg)° orientation error the paper's method (IG + elimination)
reaches #pct(cms.paper_method_accuracy_20) accuracy and needs at least #r2(cms.paper_method_grasps_20) grasps
to a correct answer. EIG + Bayes reaches #pct(cms.bayes_eig_accuracy_20) (95% interval from
#pct(cms.bayes_eig_accuracy_20_ci_low)) with #r2(cms.bayes_eig_grasps_20) grasps, that is
#pct(cms.bayes_eig_grasps_ratio_to_paper) of the paper's. Accuracy ≥ #pct(cms.accuracy_goal):
#if cms.goal_accuracy_met [met by the point estimate] else [not met]#if cms.bayes_eig_accuracy_20_ci_low < cms.accuracy_goal [ (the interval's lower end lies below #pct(cms.accuracy_goal))]. At most half the grasps: #if cms.goal_half_grasps_met [met by the point estimate] else [not met]. These are not the figures of Scenario 2 (@scenario2: #pct(s2.overall_correct) and #r2(s2.mean_grasps) grasps from
Pose #(s2.start_pose)\; #pct(s2.ig_start.overall_correct) and #r2(s2.ig_start.mean_grasps) from IG's own first pose): here every
policy chooses its first pose, the test bank is drawn apart (#cms.bank_size grasps per (object, pose), against #s2.bank_size),
each object gets #cms.trials_per_object trials (against #s2.trials), and a trial gives up after fewer attempts (both
grasp figures are lower bounds; this one is cut sooner).

#figure(image("figures/comparison_objects_sweep.png"), caption: [Where each strategy breaks as
the orientation error grows. Every setting's banks come from one seed (common random numbers: the same draws,
scaled by each setting's levels), so neighbouring points are correlated. The planning pairs and "Bayes, Lidstone"
run in the two main settings only (0° and ±20°), for run time. Simulated data.])
#figure(image("figures/comparison_objects_noise.png"), caption: [The same against the pressure
sensors' noise, without orientation error. Simulated data.])

// The paragraph and its table on one page: the floating figures above would otherwise part them.
#block(breakable: false)[*The optimum as a reference.* With exact measurements each policy's average is set beside
the least any adaptive policy can reach (the exhaustive search of section 3). Here each policy makes its first grasp at
the pose it chooses itself. The runs of Scenario 2 start at Pose #s2.start_pose, as the paper's did: from there IG needs
#r2(s2.mean_grasps_without) grasps on the simulated Table 1 without uncertainty (@scenario2), against its row for the
simulated Table 1 below.

#table(columns: 4, align: (left, left, right, right),
  table.header([label table], [policy], [average grasps], [above the optimum]),
  ..gaps.map(r => (r.table, r.policy, r2(float(r.mean_grasps)), pct(float(r.gap)))).flatten(),
)]
#let pub_gap(name) = gaps.find(r => r.table == "published Table 1" and r.policy == name)
#let at_optimum(name) = { let r = pub_gap(name); r != none and float(r.gap) == 0 }
#let random_tables = csv("results/policies_vs_optimum.csv", row-type: dictionary)
#let greedy_above = random_tables.filter(r => r.policy in ("EIG", "IG (Algorithm 1)")).all(r => float(r.mean_ratio) > 1)
#if at_optimum("EIG") and at_optimum("IG") [On the published Table 1 the EIG policy (@fig-tree) and Algorithm 1 both
reach the optimum.] else [On the published Table 1 the EIG policy (@fig-tree) is #pct(float(pub_gap("EIG").gap)) and
Algorithm 1 #pct(float(pub_gap("IG").gap)) above the optimum.] #if greedy_above [On every family of random label
tables both stay above it on average (@optimum): a greedy one-step policy cannot be optimal in general.]

#figure(image("figures/policy_tree.png"), caption: [The EIG policy on the published Table 1 as a
decision tree, read from left to right: the pose grasped at each node (one column per grasp), the cluster measured on
each branch, the object and the grasps it took at each leaf.]) <fig-tree>

#include "xia_readings.typ"

= How close to the optimum <optimum>

#let pvo = csv("results/policies_vs_optimum.csv", row-type: dictionary)
#let pvs = json("results/planning_vs_eig_objects.json")
#let r4(x) = str(calc.round(x, digits: 4))

Greedy policies choose the next grasp by one step of information. The policies of `hapnb.strategies.planning` plan in the
expected number of grasps instead, and run through the same loop. The *rollout of EIG* scores every pose that
splits the candidates by greedy EIG's exact cost-to-go on every branch, and grasps the pose with the least
expected total. By the cost improvement property of rollout it is never worse than EIG. The *rollout of depth
2* rolls out that rollout. The *exact policy* follows the exhaustive search of section 3 wherever the candidate
sets reachable from the current set, counted before the search starts, fit a budget (`ExactPolicy.max_states`). Beyond the budget
it falls back to the rollout. With exact measurements, on seeded random label tables (#pvo.first().tables per
family, each cell a uniformly drawn cluster), each policy's average grasps divided by the optimum of its table:

#table(columns: 6, align: (left, left, right, right, right, right),
  table.header([family], [policy], [mean ratio], [worst ratio], [within 1%], [at the optimum]),
  ..pvo.map(r => (r.family, r.policy, r4(float(r.mean_ratio)), r4(float(r.worst_ratio)),
    pct(float(r.within_1pct)), pct(float(r.at_optimum)))).flatten(),
)
The time per decision is measured by `benchmarks/bench_policies.py`, side by side for every policy in one run; it is not part of the reproduce, so no time is printed here.

*With uncertainty.* With the Bayesian identifier the planning policy is a sampled rollout
(`SampledRolloutPolicy`, at its default bounds). The #cms.rollout_candidates actions of largest EIG are each scored
by #cms.rollout_scenarios scenarios, all drawn from the policy's own seeded generator. Each scenario draws an object from the
posterior and outcomes from the learnt likelihood, then follows greedy EIG, #cms.rollout_horizon grasps in all at most. It
counts the grasps until the posterior reaches #cms.confidence. The same trials as EIG + Bayes (same objects, trial
numbers, test bank and seed), with a paired bootstrap 95% interval over trials:

#table(columns: 5, align: (left, right, right, right, right),
  table.header([uncertainty], [grasps, rollout / EIG (95% interval)], [accuracy, rollout + Bayes], [accuracy, EIG + Bayes], [trials]),
  ..pvs.pairs().map(((name, c)) => (name, r3(c.ratio) + " (" + r3(c.ci_low) + "–" + r3(c.ci_high) + ")",
    pct(c.accuracy), pct(c.against_accuracy), str(c.trials))).flatten(),
)
#let u20 = pvs.at("±20°")
#let goal(u) = {
  let level = u.accuracy >= cms.accuracy_goal
  let good = level and u.accuracy >= u.against_accuracy
  let grasps = if u.ci_high < 1 [fewer grasps (the interval lies below 1)] else if u.ci_low > 1 [more grasps (the interval lies above 1)] else [no clear difference in grasps (the interval #r3(u.ci_low)–#r3(u.ci_high) includes 1)]
  let short = int(calc.round((u.against_accuracy - u.accuracy) * u.trials))
  if u.ci_high < 1 and good { [met: the whole interval lies below 1] } else if good { [not shown: #grasps] } else if not level { [not met: the accuracy is below the goal, with #grasps] } else { [not met as worded: its accuracy, #pct(u.accuracy), is below EIG + Bayes's #pct(u.against_accuracy) by #short of #u.trials trials (no interval was computed for that difference), with #grasps] }
}
At ±20° the goal (fewer grasps than EIG + Bayes at equal or better accuracy, at least #pct(cms.accuracy_goal)) is
#goal(u20). Without orientation error it is #goal(pvs.at("none")). Simulated data.
How the accuracy of both pairs grows with the training bank (the Bayesian model's practice grasps, here
#cms.bank_size per object and pose) is measured by `python -m hapnb.objects.training_curve`, on the same test bank
and trials; it is not part of the reproduce, whose time it would double.
The same command measures, with `--pairs 'summed rollout+Bayes'`, a rollout whose scores carry no sampling
noise (`ExpectedRolloutPolicy`): each candidate's expected grasps are summed over the posterior predictive's
outcomes instead of drawn, the fewest outcomes holding #pct(cms.summed_mass) of each branch's predictive one by one
and the others as one branch. It is not in the sweep above, whose time it would push past the reproduce's bound, so no result of it is printed here.

#v(1em)
#text(size: 8pt, fill: gray)[Built by `nox -s reproduce` (the notebooks through papermill, then this
Typst source). Sections 1–3 use the published Table 1 only; the later sections are simulated, except where a table or figure names the published Table 1.]
