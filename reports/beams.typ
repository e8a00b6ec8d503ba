// Report: the beam study (next best Angle-of-Approach for truss beam members).
// Built by `nox -s reproduce`; every number is read from reports/results/, and every
// number of the paper from data/external/paper_values.toml.
#set document(title: "hapnb — the beam study", date: none)
#set page(paper: "a4", margin: 2cm, numbering: "1")
#set text(size: 10pt)
#set heading(numbering: "1.")
// Figures float to the top or bottom of a page, so a figure that does not fit leaves no half-empty page.
#set figure(placement: auto)
#show table.cell.where(y: 0): strong

#let sim = json("results/sim_summary.json")
#let sg = json("results/beams_single_glance.json")
#let cal = csv("results/beams_calibration.csv", row-type: dictionary)
#let t2 = csv("results/table2_threshold_sweep.csv", row-type: dictionary)
#let cs = json("results/beams_case_studies.json")
#let paper2 = csv("../data/external/beams_table2_printed.csv", row-type: dictionary)
#let cc = json("results/beams_confusion_causes.json")
#let chk = json("results/sim_physics_checks.json").at("beams-table1")
#let planar = toml("planar_model_results.toml")
#let pb = toml("../data/external/paper_values.toml").beams
#let bt2 = json("results/beams_table2_summary.json")
#let pct(x) = str(calc.round(100 * x, digits: 1)) + "%"
#let r2(x) = str(calc.round(x, digits: 2))
#let pct2(x) = str(calc.round(100 * x, digits: 2)) + "%"
#let cause_name = (symmetric: "a symmetric repeat", insufficient_contact: "insufficient contact", shared_portion: "a shared portion")
#let verdict(ok) = if ok { text(fill: rgb("#1a7f37"), weight: "bold")[matches] } else { text(fill: rgb("#b42318"), weight: "bold")[differs] }

#align(center)[
  #text(size: 16pt, weight: "bold")[The beam study with hapnb]\
  #text(size: 10pt)[Next best Angle-of-Approach for touch-based identification of beam members]
]

*What this is.* The beam paper's method, reproduced end to end on *simulated* FSR data: the paper's
readings are not public. Every figure and number here comes from the simulator, the forest and the
decision loop of `hapnb`, and is set beside the paper's where a comparison means something. Simulated
numbers are predictions of the model, not measurements of the paper's gripper.

= Data (Table I)

The soft two-finger gripper (#sim.gripper_sensors FSRs: six on each proximal and three on each distal
phalanx) closes at a set distance chosen for power grasps (see "The paper's gripper") on the #sim.n_beams members of Table I
(`hapnb/sim/catalogues/beams_table1.toml`). Table I prints "T" twice; its second pair, collected from
0° to −170° (a section symmetric under 180°), is the I section the text names. The symmetry of each
section is derived from its geometry, not declared: L and T none, I 180°, square and "+" 90°. It agrees
with Table I's AoA ranges, giving #sg.n_unique_pairs unique beam-angle pairs (the paper: #pb.n_unique_pairs), expanded to #sg.n_pairs
(the paper: #pb.n_pairs) by copying the data of the AoA each repeated AoA repeats, with N#sub[g] = #pb.grasps_per_aoa grasps per
collected AoA, as in the paper.

*The noise, stated, not calibrated.* The noise of the repeats is stated from the rig (`hapnb.sim.defaults.BEAM_NOISE`:
#sim.beam_noise.sensor_noise FSR counts, the FSR 400's single-part repeatability, and #sim.beam_noise.jitter_angle° and
#sim.beam_noise.jitter_position mm of re-placement, since the base stays locked for an AoA's repeats; see "The paper's gripper"
below). It was once calibrated against the paper's single-glance accuracy on the #pb.n_unique_pairs unique pairs; with the
gripper before this one even no noise missed that target and the calibration returned scale 0. Nothing is calibrated to an
accuracy now; the stated noise, evaluated once:

#table(columns: 4, align: (right, right, right, right),
  table.header([noise scale], [accuracy, #sg.n_pairs pairs], [accuracy, #sg.n_unique_pairs unique grasps], [#(sg.n_unique_pairs)-pair rule, by row]),
  ..cal.map(r => (str(calc.round(float(r.scale), digits: 5)), pct(float(r.accuracy_324)), pct(float(r.accuracy_207)),
    if "accuracy_207_by_row" in r { pct(float(r.accuracy_207_by_row)) } else [—])).flatten(),
)

= A single haptic glance (section V-A, the paper's Fig. 5)

A random forest of #pb.n_trees trees is trained on #pct(pb.train_share) of the complete set and tested on the other
#pct(1 - pb.train_share): one of the #pb.grasps_per_aoa grasps of every collected pair, with all its copies at the repeated
AoAs, so that every one of the #sg.n_pairs pairs has a test grasp (#sg.n_test test rows, #sg.n_test_unique of them unique grasps)
and no test grasp has an identical copy in training under another label.

#figure(image("figures/beams_confusion.png"), caption: [Single-glance confusions (the paper's Fig. 5), each
confusion filled with the colour of its cause: red a symmetric repeat, green insufficient contact, blue a portion shared
with another member. Simulated data.])

*Why the glance confuses pairs.* Each confusion is classified from MuJoCo's noise-free grasp of the true pair
(`hapnb.beams.confusions`): a symmetric repeat (the named pair is the same physical grasp), insufficient
contact (fewer than 3 finger links touch the member, i.e. at most one per finger: the sensors see where the
two fingers stop and nothing of the shape between; a declared definition, first set after seeing the counts), or a portion that
reads like a part of another pair. The cause is given only to grasps the forest confuses. Of the #sg.n_test test grasps,
#cc.by_cause_324.values().sum() are confused:
#cc.by_cause_324.pairs().map(p => str(p.at(1)) + " by " + cause_name.at(p.at(0), default: p.at(0).replace("_", " "))).join(", ", last: " and ").
How many links touch, over all #sg.n_test test grasps, confused or not:
#cc.links_touching.pairs().map(p => str(p.at(1)) + " with " + p.at(0) + " links or tips").join(", ").
#if cc.links_touching.keys().all(k => int(k) < 3) [So every test grasp, the correctly named ones too, has
"insufficient contact" by this definition: here it says why a confusion that is not a symmetric repeat can happen,
not which grasps are confused.]
Among the #sg.n_unique_pairs unique pairs, *#cc.confused_pairs_207 are confused* (the paper: #pb.single_glance.confused_pairs_207).

#figure(image("figures/beams_fig6_patterns.png"), caption: [Noise-free FSR patterns of confused pairs
(the paper's Fig. 6), the true pair beside the pair the forest named. Simulated data.])
#figure(image("figures/beams_fig7_contacts.png"), caption: [The gripper's points of contact (red) on
members of similar cross-section at 180° (the paper's Fig. 7). Simulated data.])

#table(columns: 4, align: (left, right, right, left),
  table.header([single-glance accuracy], [paper], [simulated], []),
  [#sg.n_pairs beam-angle pairs, exact class], [#pct2(pb.single_glance.accuracy_324)], [#pct(sg.accuracy_324)], verdict(calc.abs(sg.accuracy_324 - pb.single_glance.accuracy_324) < 0.005),
  [#sg.n_unique_pairs unique grasps, symmetric repeats merged (the paper's)], [#pct(pb.single_glance.accuracy_207)], [#pct(sg.accuracy_207)], verdict(calc.abs(sg.accuracy_207 - pb.single_glance.accuracy_207) < 0.005),
  [the same rule over the #sg.n_test test rows (not the paper's)], [—], [#pct(sg.accuracy_207_by_row)], [],
)
The paper's #(pb.n_unique_pairs)-pair figure is over the dataset "reduced to #pb.n_unique_pairs unique AoAs" (section V-A): one test grasp per
collected pair, which is `accuracy_207` here. Counting the same merged rule over all #sg.n_test test rows instead
(`accuracy_207_by_row`) weighs each grasp of a square or "+" member four times and of an I member twice, since those rows are
copies of one grasp; it is shown only to make the difference visible.
The #(sg.n_pairs)-pair accuracy cannot exceed #sg.n_unique_pairs/#sg.n_pairs = #pct(sg.n_unique_pairs / sg.n_pairs) for any classifier: a test grasp of a square or "+"
member is one of four identical copies and of an I member one of two, and the forest can only guess which.
The red diagonals of the figure are exactly those guesses.

*Votes and `predict_proba`.* The votes are the shares of trees whose own prediction is each class.
scikit-learn's `predict_proba` averages the trees' class probabilities instead. The two are equal for fully
grown trees only if every leaf is pure. Here they differ by up to #r2(sg.votes_vs_predict_proba_max_difference)
(#r2(sg.votes_vs_predict_proba_max_difference_symmetric) on symmetric members,
#r2(sg.votes_vs_predict_proba_max_difference_asymmetric) on the others): identical readings with different labels
(the symmetric copies, and AoAs the gripper cannot tell apart) leave mixed leaves that no split can purify.
The loop uses the votes.

= Multiple haptic glances (Table II)

The loop of the paper's Fig. 2 starts once from every one of the #sg.n_pairs pairs, using the test grasps as glance data, as
the paper does. After each glance the classes with votes above τ are kept. The loop stops on a single
class, or on classes that are all repeated AoAs of one symmetric member. Otherwise it turns the gripper by
the AoA shift with the largest information I#sub[a] (eqs. 1–3). *Candidate carry-over*, which the paper
leaves open: candidates are hypotheses about the current pose. After a turn by Δ each candidate (beam, θ)
becomes (beam, θ + Δ), and the new glance keeps those of them it votes above τ. If none is kept, the new
glance's classes of the same members are used (as the paper's Fig. 9 "discounts" a vote for another member). If there
are none of those either, the new glance alone is used.

#table(columns: 11, align: right,
  table.header([τ], [1], [2], [3], [4], [5], [> 5], [misidentified], [all votes < τ], [unresolved], [mean glances]),
  ..t2.map(r => (pct(float(r.tau)), r.glances_1, r.glances_2, r.glances_3, r.glances_4, r.glances_5,
                 r.glances_more_than_5, r.misidentified, r.all_below, r.unresolved, r2(float(r.mean_glances)))).flatten(),
)
Table II's column "misclassified" is called "misidentified" in our code and in the table above (a wrong answer
above τ, Xia et al.'s word); the paper's table, as printed (`data/external/beams_table2_printed.csv`), keeps its word:

#table(columns: 8, align: right,
  table.header([τ], [1], [2], [3], [4], [5], [misclassified (our "misidentified")], [all votes < τ]),
  ..paper2.map(r => (pct(float(r.tau)), r.glances_1, r.glances_2, r.glances_3, r.glances_4, r.glances_5,
                     r.misclassified, r.all_below)).flatten(),
)

#let s15 = t2.find(r => calc.abs(float(r.tau) - pb.table2.tau) < 1e-9)
#let p15 = paper2.find(r => calc.abs(float(r.tau) - pb.table2.tau) < 1e-9)
#table(columns: 4, align: (left, right, right, left),
  table.header([at τ = #pct(pb.table2.tau)], [paper], [simulated], []),
  [identified with one glance], [#p15.glances_1], [#s15.glances_1], verdict(p15.glances_1 == s15.glances_1),
  [misidentified (paper: misclassified)], [#p15.misclassified], [#s15.misidentified], verdict(p15.misclassified == s15.misidentified),
  [all votes below τ], [#p15.all_below], [#s15.all_below], verdict(p15.all_below == s15.all_below),
  [average glances], [#pb.table2.mean_glances], [#r2(float(s15.mean_glances))], verdict(calc.round(float(s15.mean_glances), digits: 2) == pb.table2.mean_glances),
)

*The paper's statements about Table II, each beside ours* (computed from the simulated Table II by
`hapnb.beams.summaries.table2_summary`, and from the paper's printed Table II in `tests/test_paper_values.py`):

#table(columns: 3, align: (left, right, right),
  table.header([statement], [paper], [simulated]),
  [share of starts identified with one glance, over the thresholds], [#pct(pb.table2.one_glance_share_low)–#pct(pb.table2.one_glance_share_high)], [#pct(bt2.one_glance_share_low)–#pct(bt2.one_glance_share_high)],
  [starts not settled by one glance at τ = #pct(bt2.tau)], [#pb.table2.more_than_one_glance (#pct2(pb.table2.more_than_one_glance_share))], [#bt2.more_than_one_glance (#pct2(bt2.more_than_one_glance_share))],
  [of those, identified correctly with more glances], [#pb.table2.more_than_one_glance], [#bt2.identified_after_more_than_one],
  [most glances any start needed at τ = #pct(bt2.tau)], [#pb.table2.max_glances], [#cs.hardest.glances],
  [highest τ at which every start is identified correctly], [#pct(pb.table2.highest_tau_all_correct)], [#if bt2.highest_tau_all_correct == none [none] else [#pct(bt2.highest_tau_all_correct)]],
)
"Identified correctly" is every start counted under 1 to > 5 glances: none misidentified, none with every vote below τ, none
unresolved. The paper discusses τ = #pct(pb.table2.tau) as that highest threshold; #if bt2.highest_tau_all_correct == none [no
simulated threshold reaches it.] else if calc.abs(bt2.highest_tau_all_correct - pb.table2.highest_tau_all_correct) < 1e-9 [the
simulated Table II agrees.] else [on the simulated Table II it is #pct(bt2.highest_tau_all_correct). This report keeps the paper's
τ = #pct(pb.table2.tau) for the case studies and the comparisons, to compare like with like.]
The unresolved column counts the starts still open when the glance budget (`max_glances` of `threshold_sweep`) runs out, a column the paper does not have. Where no AoA shift separates the candidates' expected readings, every I#sub[a] is 0 and the method, like the paper's loop, glances again at the smallest shift. As in the
paper, most pairs are settled by one glance, and raising τ leaves more starts with every vote below τ. What
differs: the simulated first glances are less certain (single-glance accuracy #pct(sg.accuracy_207) against
#pct(pb.single_glance.accuracy_207)), so more starts end misidentified: a wrong vote above τ alone ends a run.

= Case studies (the paper's Figs. 8 and 9, τ = #pct(cs.tau))

#let case(c) = [#c.glances glance(s), #c.outcome as #c.answer.join(", ")]
#let pc = pb.case_studies
- *#pc.fig8_beam at #(pc.fig8_aoa)°* (the paper's Fig. 8: votes for T, L and I members, then one turn settles it): simulated,
  #case(cs.t50_180). The first glance's votes above τ: #cs.t50_180.first_votes.pairs().map(p => p.at(0) + " " + pct(p.at(1))).join(", ").
- *#pc.fig9_beam at #(pc.fig9_aoa)°* (the paper's Fig. 9: two AoAs of this member stay in doubt, then more glances settle it): simulated,
  #case(cs.l50_minus100).

#if cs.t50_180.glances == 1 and cs.l50_minus100.glances == 1 [In the simulated data neither of the paper's two
hard starts is hard: the simulated gripper's readings at these AoAs are distinct.] The start that needs the
most glances at τ = #pct(cs.tau) is shown as well:
#cs.hardest.beam at #cs.hardest.start°, #case(cs.hardest), turning by #cs.hardest.shifts.map(str).join(", ")°.

#figure(image("figures/beams_case_hardest.png"), caption: [The hardest simulated start: votes above τ
after each glance (left) and the information of every candidate shift (right). Simulated data.]) <fig-hardest>

#let hs = cs.hardest
#let same_turn = (hs.shifts.len() > 1 and hs.shifts.dedup().len() == 1
  and hs.answer.sorted() == hs.first_votes.keys().sorted())
#if same_turn [The hardest start is not the case of every I#sub[a] being 0. Its first glance votes above τ for
#hs.first_votes.keys().join(", ", last: " and "); the shift of largest I#sub[a] is #(hs.shifts.first())°, since the
candidates' expected readings differ most there (@fig-hardest, right). #if hs.beam.starts-with("I") and calc.rem(hs.shifts.first(), 180) == 0 [The
#hs.beam is symmetric under 180°, so every such turn meets the same physical grasp again, and the forest votes as
before.] No turned candidate is voted above τ, so the carry-over falls back on the new glance's classes, the same ones
again, and the loop turns by #(hs.shifts.first())° #hs.shifts.len() times until its budget of #hs.glances glances
ends (#hs.outcome, with #hs.answer.join(", ", last: " and ") still open).]
#figure(stack(spacing: 0.6em, image("figures/beams_case_t50.png"), image("figures/beams_case_l50.png")),
  caption: [The starts of the paper's Fig. 8, #pc.fig8_beam at #(pc.fig8_aoa)° (top), and Fig. 9,
  #pc.fig9_beam at #(pc.fig9_aoa)° (bottom). Simulated data.])

= The simulated gripper

The gripper and the members are MuJoCo scenes built in code (`hapnb.sim`). Each member is a fixed body, like a
truss member, made of convex pieces of its section (L, T, + and I split into their flanges and web). The pad
spreads each contact force over the FSRs' footprints, and an FSR reads nothing below 0.2 N, then a saturating
10-bit count with its own part-to-part gain (`hapnb/sim/defaults.py` gives the sources).

#include "beams_gripper.typ"

#figure(image("figures/sim_beams_gallery.png"),
  caption: [Settled simulated grasps of the beam members, top and side views; pads coloured by force, red dots:
  contacts. Simulated data.])

*Physics checks* over the #chk.n_grasps noise-free grasps (every member at every AoA): the deepest
interpenetration of finger and steel is #str(calc.round(chk.deepest_rigid_mm, digits: 2)) mm; the fingers stopped
#chk.stops.stroke times at the end of the actuator's stroke, #chk.stops.torque times at the drive's force limit,
#chk.stops.joint_limit times at a joint limit and #chk.stops.stall times at none of them; in #pct(chk.standoff_share) of the grasps the open gripper stood back from its set
distance to clear the member.

*Predictions of the planar contact model*, beside the MuJoCo engine's and the paper's: the planar model that the MuJoCo engine
replaced (its last report, kept in `reports/planar_model_results.toml`):

#table(columns: 4, align: (left, right, right, right),
  table.header([prediction], [paper], [planar model], [MuJoCo]),
  [noise scale], [—], [#planar.beams.noise_scale (never evaluated)], [#str(calc.round(sg.noise_scale, digits: 4)) (as stated)],
  [single-glance accuracy, #sg.n_pairs pairs], [#pct2(pb.single_glance.accuracy_324)], [#pct(planar.beams.accuracy_324)], [#pct(sg.accuracy_324)],
  [single-glance accuracy, #sg.n_unique_pairs pairs], [#pct(pb.single_glance.accuracy_207)], [#pct(planar.beams.accuracy_207)], [#pct(sg.accuracy_207)],
  [confused pairs among the #sg.n_unique_pairs], [#pb.single_glance.confused_pairs_207], [—], [#cc.confused_pairs_207],
  [Table II at τ = #pct(pb.table2.tau): average glances], [#pb.table2.mean_glances], [#planar.beams.table2_tau15_mean_glances], [#r2(float(s15.mean_glances))],
  [Table II at τ = #pct(pb.table2.tau): misidentified], [#p15.misclassified], [#planar.beams.table2_tau15_misclassified], [#s15.misidentified],
)

= Beyond the paper: every strategy on the beams

#let cmb = csv("results/comparison_beams.csv", row-type: dictionary)

The strategy interface of `hapnb.strategies` runs on the beams too. Hypotheses are the #sg.n_pairs beam-angle pairs
of the first glance, and actions are the cumulative AoA shifts. The identifiers are the paper's votes above
τ = #pct(pb.table2.tau) (with the carry-over rule above), Xia et al.'s hard elimination on the beams' own K-means
descriptions, and a Bayesian posterior whose P(code | beam-angle pair) is learnt from the training grasps,
smoothed as on the objects: each training grasp is spread over the codebook codes near it, by the bandwidth of highest
leave-one-out log-likelihood (column `bandwidth` of `results/comparison_beams.csv`), and Perks' pseudo-count 1/K is added (it was a pseudo-count of 0.5).
#let n_run = json("results/planning_vs_eig_beams.json").comparisons.first().trials
The policies are the variance rule, EIG, Algorithm 1's IG and random. #if n_run == sg.n_pairs [Every one of the #sg.n_pairs starts is run,] else [#n_run of the #sg.n_pairs starts are run (a regular subset, every start in #calc.round(sg.n_pairs / n_run) for the reproduce's time: `start_stride` of notebook 09),]
with glances drawn from a bank of fresh simulated grasps (the same draws for every pair, none twice in one attempt), with no
noise and at the stated noise `BEAM_NOISE` (scale 1, "planned"). Every pair is scored by the one evaluator of both studies
(`hapnb.strategies.evaluation`): accuracy is read from each trial's first attempt (an independent identification);
the glances of a trial count every glance of every attempt until one is correct; a trial still wrong after
`max_attempts` attempts stops, keeps the glances it spent and is counted under "gave up", so a mean over trials that
include one is a lower bound. (Table II above is one attempt per start, as in the paper.)

#figure(image("figures/comparison_beams.png"), caption: [Every pair with no noise and at the
stated noise. Hatched: the beam paper's method. Simulated data.])

#table(columns: 6, align: (left, left, left, right, right, right),
  table.header([policy], [identifier], [noise], [accuracy], [glances (95% interval)], [gave up]),
  ..cmb.map(r => (r.policy, r.identifier, r.uncertainty, pct(float(r.accuracy)),
    r2(float(r.mean_grasps)) + " (" + r2(float(r.ci_low)) + "–" + r2(float(r.ci_high)) + ")", r.gave_up)).flatten(),
)

#let eigb = cmb.filter(r => r.policy == "EIG" and r.identifier == "Bayes")
#let bayes_stop = json("results/planning_vs_eig_beams.json")
#let settings = cmb.map(r => r.uncertainty).dedup()
// "fewer" only where the 95% intervals of the two groups do not overlap.
#let votes_vs_rest(u) = {
  let rows = cmb.filter(r => r.uncertainty == u)
  let paper = rows.find(r => r.policy == "variance" and r.identifier == "votes")
  if rows.len() == 0 or paper == none { return [] }
  let fast = rows.sorted(key: r => float(r.mean_grasps)).first()
  let span(r) = r2(float(r.mean_grasps)) + " (" + r2(float(r.ci_low)) + "–" + r2(float(r.ci_high)) + ")"
  let second = rows.sorted(key: r => float(r.mean_grasps)).at(1, default: none)
  if fast == paper and second != none and float(second.ci_low) > float(paper.ci_high) [In the setting "#u", the beam
    paper's method needs the fewest glances of every pair, #span(paper), its interval below every other pair's. ] else if fast == paper [In the
    setting "#u", the beam paper's method needs the fewest glances on average, #span(paper), and
    #if second != none [#second.policy + #second.identifier the next fewest, #span(second): the intervals overlap, so no
    difference is shown.] ] else [In the setting "#u", #fast.policy + #fast.identifier needs the fewest glances,
    #span(fast), and the beam paper's method (variance + votes) #span(paper): #if float(paper.ci_low) > float(fast.ci_high) [the
    intervals do not overlap, so the paper's method needs more glances.] else [the intervals overlap, so no difference is shown.] ]
}
#let against_eig(u, lead: none) = {
  let var = cmb.find(r => r.uncertainty == u and r.policy == "variance" and r.identifier == "Bayes")
  let eig = cmb.find(r => r.uncertainty == u and r.policy == "EIG" and r.identifier == "Bayes")
  if var == none or eig == none { return [] }
  let word = if float(var.ci_low) > float(eig.ci_high) [variance + Bayes needs more glances] else if float(var.ci_high) < float(eig.ci_low) [variance + Bayes needs fewer glances] else [the intervals overlap, so no difference is shown]
  [#if lead == none [In the setting "#u"] else [#lead], variance + Bayes needs #r2(float(var.mean_grasps)) glances
  (#r2(float(var.ci_low))–#r2(float(var.ci_high))) and EIG + Bayes #r2(float(eig.mean_grasps))
  (#r2(float(eig.ci_low))–#r2(float(eig.ci_high))): #word. ]
}
#for u in settings { votes_vs_rest(u) }
A wrong vote above τ ends a run. The Bayesian identifier
with EIG answers only once its posterior reaches #pct(bayes_stop.confidence), within a budget of
#bayes_stop.budget glances per attempt. Its accuracy is #eigb.map(r => pct(float(r.accuracy)) + " in the setting “" + r.uncertainty + "”").join(" and "),
with #eigb.map(r => pct(float(r.unidentified))).join(" and ") of the starts left unidentified when the budget ran out.
The variance rule ignores what has already been observed and can return to shifts that no longer separate the
candidates. #let bayes_rows(u) = cmb.filter(r => r.uncertainty == u and r.identifier == "Bayes" and r.policy in ("variance", "EIG")).map(r => (r.policy, r.accuracy, r.mean_grasps, r.ci_low, r.ci_high))
#if settings.len() > 1 and settings.all(u => bayes_rows(u) == bayes_rows(settings.first())) [#against_eig(settings.first(), lead: [In every setting (#settings.map(u => "“" + u + "”").join(", ", last: " and "))]) The
  two settings give these two pairs the same figures, trial for trial: the Bayesian identifier reads each glance's
  codebook code, and at this noise a glance keeps the code its noise-free reading has in all but a few cases (each
  beam and angle falls into one code); the identifiers that read votes or whole readings do see the noise. ] else [#for u in settings { against_eig(u) }]

#let sweep_levels = csv("results/comparison_beams_sweep.csv", row-type: dictionary).map(r => r.noise_scale).dedup()
#if sweep_levels.len() >= 3 [#figure(image("figures/comparison_beams_sweep.png"), caption: [Where each strategy
breaks as the gripper noise grows, at #sweep_levels.len() noise scales. Simulated data.])] else [The reproduce runs
the noise sweep at #sweep_levels.len() noise scales only (#sweep_levels.join(" and ") times the planned noise: the
two settings of the figure above), to keep within its time; two points show no trend, so no sweep figure is drawn
here. `python -m hapnb.pipeline --only 09-comparison-beams.ipynb -p noise_scales "[0.5, 1.0, 2.0]" --no-report`
runs more scales and draws it (`reports/figures/comparison_beams_sweep.png`).]

#include "beams_readings.typ"

= How close to the optimum

#let pvo = csv("results/policies_vs_optimum.csv", row-type: dictionary)
#let pvb = json("results/planning_vs_eig_beams.json")
#let r3(x) = str(calc.round(x, digits: 3))
#let r4(x) = str(calc.round(x, digits: 4))

*With exact measurements.* The exact optimum is known for label tables with exact measurements (the exhaustive
search of `hapnb.strategies.references.optimal_policy`). The comparison on seeded random label tables
(#pvo.first().tables per family) does not depend on the study; its table is in the report on Xia et al. (section
"How close to the optimum"). In short, each policy's average grasps divided by the optimum, at worst over the
families (mean ratio; 1 is the optimum):
#pvo.map(r => r.policy).dedup().map(name => {
  let rows = pvo.filter(r => r.policy == name)
  name + " " + r4(calc.max(..rows.map(r => float(r.mean_ratio))))
}).join(", ", last: " and ").

*On the beams, with uncertainty and with the cost of turning.* The sampled rollout plans with the Bayesian
identifier in expected glances to #pct(pvb.confidence), with fewer scenarios and a shorter horizon than on the objects
(`BEAM_ROLLOUT`, set for run time). The `/time` variants plan in expected time instead. EIG's gain is divided
by the cost of the move, and the rollout sums the costs of its scenarios. The cost model is an assumption, set
before any result was seen, since the beam paper gives no timings: #pvb.cost_model.seconds_per_glance s per
glance, plus #r3(pvb.cost_model.seconds_per_degree) s per degree turned, the shorter way round. Every row of
`results/comparison_beams.csv` (the table of every pair above) also carries `mean_seconds` under this model. The same
starts, bank and seed for every pair, with paired bootstrap 95% intervals over trials:

#table(columns: 6, align: (left, left, left, right, right, right),
  table.header([pair], [against], [noise], [ratio (95% interval)], [accuracy], [accuracy, against]),
  ..pvb.comparisons.map(c => (c.pair, c.against, c.uncertainty,
    (if c.quantity == "trial_seconds" [time] else [glances]) + [ ] + r3(c.ratio) + " (" + r3(c.ci_low) + "–" + r3(c.ci_high) + ")",
    pct(c.accuracy), pct(c.against_accuracy))).flatten(),
)
#let timed(against) = pvb.comparisons.filter(c => c.uncertainty == "1 x planned" and c.pair == "rollout/time + Bayes" and c.against == against)
#for against in ("variance + votes", "variance + Bayes") {
  let hit = timed(against)
  if hit.len() == 1 {
    let c = hit.first()
    [At the planned noise, against the variance rule with #against.split(" + ").at(1): the time-aware rollout
    with the Bayesian identifier takes #pct(c.ratio) of its time (95% interval #pct(c.ci_low) to
    #pct(c.ci_high)), #if c.ci_high < 1 [a saving] else if c.ci_low > 1 [longer, not a saving] else [no clear difference], at
    #pct(c.accuracy) accuracy against #pct(c.against_accuracy). ]
  }
}
Simulated data; the time depends on the assumed cost model.
