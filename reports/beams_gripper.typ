// The beam paper's gripper as the simulator builds it (hapnb.sim.soft_gripper), included from
// reports/beams.typ. Every number is read from reports/results/ or, for the gripper before it,
// from reports/beams_pinch_gripper_results.toml and reports/beams_box_fingers_results.toml.
#let gr = json("results/beams_gripper.json")
#let gsearch = csv("results/beams_gripper_search.csv", row-type: dictionary)
#let pinch = toml("beams_pinch_gripper_results.toml").beams
#let boxf = toml("beams_box_fingers_results.toml").beams
#let gg = json("results/beams_gripper_grasps.json")
#let sgg = json("results/beams_single_glance.json")
#let ccg = json("results/beams_confusion_causes.json")
#let t2g = csv("results/table2_threshold_sweep.csv", row-type: dictionary)
#let pbg = toml("../data/external/paper_values.toml").beams
#let simg = json("results/sim_summary.json")
#let p2g = csv("../data/external/beams_table2_printed.csv", row-type: dictionary)
#let g15 = t2g.find(r => calc.abs(float(r.tau) - pbg.table2.tau) < 1e-9)
#let p15g = p2g.find(r => calc.abs(float(r.tau) - pbg.table2.tau) < 1e-9)
#let f1(x) = str(calc.round(x, digits: 1))
#let f2(x) = str(calc.round(x, digits: 2))
#let f3(x) = str(calc.round(x, digits: 3))
#let pc1(x) = str(calc.round(100 * x, digits: 1)) + "%"

== The paper's gripper

The paper's rig (section IV-A) is built from its description (`hapnb/sim/soft_gripper.py`); what the
paper does not give is an estimate, said so, or a calibration, declared with what was seen first.

- *Phalanges.* Two rigid phalanges per finger (the printed backings), #f1(gr.proximal_mm) mm with six Interlink FSR 400
  sensors in a row and #f1(gr.distal_mm) mm with three (7.62 mm across, the data sheet's; lengths estimated).
- *Flexures.* Both joints are flexures of the polyurethane F-180 (Shore A #gr.shore_a): Young's modulus
  #f2(gr.modulus_mpa) MPa by Gent's relation (A. N. Gent, Rubber Chem. Technol. 31, 896, 1958), a strip of assumed
  section #gr.flexure_section_mm.map(str).join(" × ") mm (width × thickness × length) in bending, E w t³/(12 L) =
  #f3(gr.flexure_stiffness) N·m/rad. Across the hardness tolerance (75–85) the modulus runs from #f1(gr.modulus_range_mpa.at(0)) to #f1(gr.modulus_range_mpa.at(1)) MPa.
- *Drive.* A position-controlled stroke: the tendon target ramps in #f1(gr.close_time_s) s to #gr.stroke_deg° and is held; the
  grasp is read at the end of the stroke, once still. The actuator reaches the joints through the finger's elastomer,
  a strip (#gr.drive_section_mm.map(str).join(" × ") mm) in tension at a #f1(gr.drive_arm_mm) mm moment arm:
  #f3(gr.drive_stiffness) N·m/rad; its force limit, #gr.force_limit N·m, an estimate, is never reached.
- *The fingers collide* with each other, through capsules round their links (their rounded edges the cast fingers') at a
  contact margin of #f1(gr.finger_margin_mm) mm, and the hand *sags* by #gr.sag_deg° (an estimate: the paper says the sag was left
  uncorrected, not how large it was). The base stays put for an AoA's repeats.

*Calibrations, each on the physics only (no accuracy was looked at):* the drive's moment arm (a longer first estimate
sank the fingers several millimetres into the steel and the drive hit its limit); the stroke's duration (a faster first
estimate bent the distal flexures before the proximal phalanges arrived, fewer FSRs in contact); the joints' armature and
damping (#gr.armature kg·m², #gr.damping N·m·s/rad; with lighter, less damped joints a distal phalanx striking a flange's end
sank millimetres into it on the way, MuJoCo's soft contact yielding in proportion to force over effective mass); the
fingers' contact margin and damping ratio (#f1(gr.finger_margin_mm) mm and #gr.shell_dampratio: where the two fingertips met on the way they
closed by more than a bound's worth in one time step, and MuJoCo, which finds a contact once two bodies overlap, let them overlap by
#f2(boxf.step_finger_overlap_mm) mm; a margin finds the contact that much before, bounding the overlap by a step's travel less the
margin. MuJoCo's box-box
collider ignores the margin where two boxes meet edge to edge, and two flat faces pressed together touch at one point that
rounding moves from end to end, hence capsules; at a damping ratio of 1 a distal phalanx held between the other fingertip
and the steel chattered and never settled). The margin's price: fingers pressed on each other rest up to
#f1(gr.finger_margin_mm) mm apart. Each constant's docstring in `hapnb/sim/soft_gripper.py` and `hapnb/sim/scene.py` says
what was tried and what it gave.

*The set distance and spacing, by the paper's criterion.* The paper gives neither; it chose the distance for power grasps,
"the maximum number of sensors in contact". Both are chosen by that criterion alone, the mean number of FSRs pressed over
the #gr.n_grasps noise-free grasps of the collected pairs (settings whose fingers sink over 1 mm into a member are not
eligible), on a grid of set distances and half-spacings (`python -m hapnb.beams.gripper_search`). The choice,
#gr.set_distance_mm mm from the palm to the member's centre and #gr.finger_spacing_mm mm from the axis to each finger's
base, is checked at every reproduce against its four neighbours, by the same criterion
(#if gr.search_agrees [it is the best of them] else [*it is not the best of them*: the check returned
#gr.search_chosen.map(str).join(", ")]):

#table(columns: 7, align: right,
  table.header([set distance (mm)], [half-spacing (mm)], [mean FSRs pressed], [both phalanges of a finger], [deepest penetration (mm)], [stood back], [chosen]),
  ..gsearch.map(r => (r.set_distance_mm, r.finger_spacing_mm, f2(float(r.mean_pressed)), pc1(float(r.both_phalanges_share)),
    f2(float(r.max_penetration_mm)), pc1(float(r.standoff_share)), if r.chosen == "True" [yes] else [])).flatten(),
)

*A deviation: not one set distance for every member.* At the chosen setting the open gripper overlaps the larger members,
so in #pc1(gr.standoff_share) of the grasps it stands back from the set distance until it clears them
(by member: #gr.standoff_by_beam.pairs().map(p => p.at(0) + " " + pc1(p.at(1))).join(", ")). The paper grasped every member
at one set distance. The paper-faithful setting beside it, the one with the most FSRs in contact among those at which the
open gripper clears every member (`hapnb.beams.gripper_search.CLEAR_SETTING`: #gr.clear_setting_mm.map(str).join(" mm, ") mm,
stood back in #pc1(gr.clear_standoff_share) of the grasps), presses #f2(gr.clear_mean_pressed) FSRs per grasp, fewer than the
pinch gripper's #pinch.mean_pressed_207, and #pc1(gr.clear_both_phalanges_share) of its grasps press both phalanges of a finger.
The criterion as the paper states it prefers the closer setting, and the simulator's stand-back keeps it physically possible;
the predictions below are at the chosen setting.

*What it grasps.* The gripper presses #f2(gr.mean_pressed) FSRs per grasp on average (the pinch gripper before it:
#pinch.mean_pressed_207\; the goal set for this gripper was 4.5), and #pc1(gr.both_phalanges_share) of its grasps press FSRs on both
phalanges of some finger (the goal: most). Per member: #gr.pressed_by_beam.pairs().map(p => p.at(0) + " " + f1(p.at(1))).join(", ").
Neither goal is met, and the settled joints say why (`hapnb.beams.gripper_grasps`, over the #gg.n_fingers fingers of the
collected pairs): the distal phalanx does not wrap after the proximal one has stopped on the member; it curls first, round the
member's far corners (its joint #f1(gg.mean_distal_deg)° on average, at its limit in #pc1(gg.distal_at_limit_share) of the fingers),
and the contact force there, pushing the distal pad away from the palm, has a moment about the proximal joint that opens it:
#pc1(gg.proximal_opened_share) of the proximal joints end opened beyond straight (#f1(gg.mean_proximal_deg)° on average), and only
#pc1(gg.proximal_over_10_share) closed by more than #gg.closed_deg°. This is the ejection of an under-actuated finger whose joints share one
tendon's torque, as the design literature describes it (L. Birglen, T. Laliberté and C. Gosselin, _Underactuated Robotic Hands_,
Springer, 2008); what the real fingers do about it, the paper does not say. Most contacts lie on a corner of the section's
convex hull (within #gg.corner_mm mm; by member: #gg.corner_share_by_beam.pairs().filter(p => p.at(1) != none).map(p => p.at(0) + " " + pc1(p.at(1))).join(", ")).
The PLUS50 is touched by no FSR at any AoA: the fingers close past its arms and stop on each other beyond it.

*Two finer models, beside it, at the same setting.* A chain of one rigid link per FSR, as the paper's "FSRs backed with 3D printed
support pieces" reads (`soft_gripper(backings="fsr")`: the elastomer between two pieces a flexure over their gap that bends until
their inner corners meet), presses #f2(gg.chain_mean_pressed) FSRs per grasp, #pc1(gg.chain_both_phalanges_share) of its grasps on both
phalanges of a finger, and opens #pc1(gg.chain_proximal_opened_share) of its proximal joints; at some step it sinks
#f2(gg.chain_step_member_depth_mm) mm into a member. Each proximal phalanx split into two segments of three FSRs on flexures of the
same section presses #f2(gr.finer_mean_pressed) FSRs, #pc1(gr.finer_both_phalanges_share) on both phalanges.
#if gg.chain_mean_pressed < gr.mean_pressed and gr.finer_mean_pressed < gr.mean_pressed [Neither presses as many FSRs as
the two-phalanx model, which stays the default: the paper's criterion prefers it.] else [*One of them presses more FSRs than the
two-phalanx model*, which the paper's criterion would prefer.]

*Why the I sections read the same at 0° and 90°: physics, not a bug.* An I of flange width equal to its depth fills the
corners of its bounding square, so its convex hull is that square, which a quarter turn leaves as it was; the section is not
(a quarter turn takes the web onto the channel beside it, `tests/test_soft_gripper.py` checks both by hand). Every contact of
the I 50's grasps lies on a hull corner (#pc1(gg.corner_share_by_beam.I50)), so a grasp cannot see the turn: the I 50 reads
the same at every AoA and a quarter turn on (#gg.quarter_turns.I50.identical of #pbg.n_aoa AoAs identical, as the square SQ 51's
#gg.quarter_turns.SQ51.identical). The I 75, which the gripper stands back from and touches off its corners
(#pc1(gg.corner_share_by_beam.I75) of the contacts on them), reads differently at 0° and 90° (by #gg.quarter_turns.I75.at_0_and_90 counts).
So the I 50's expected failures (`tests/test_soft_gripper.py`, and the period test of `tests/test_sim.py`, with the PLUS50's)
stay, with this cause.

*Invariants at every step.* Over #gr.n_traced grasps stepped one step at a time (`hapnb.sim.trace`; where the fingertips
meet and where a phalanx strikes a flange's end), the deepest penetration of a member at any step is
#f2(gr.step_member_depth_mm) mm (the bound: 1 mm), and the deepest overlap of the two fingers #f2(gr.step_finger_overlap_mm) mm
(the bound: 0.5 mm; #gr.step_finger_overlap_over_half_mm of these grasps pass it; with the boxes colliding and no margin,
#f2(boxf.step_finger_overlap_mm) mm). Settled, no grasp sinks deeper than #f2(gr.max_penetration_mm) mm.

*The noise, stated from the rig.* The base is locked into the angle tool for an AoA's ten repeats and only the actuator
moves, so the placement does not change from repeat to repeat (#simg.beam_noise.jitter_angle°, #simg.beam_noise.jitter_position mm); what varies is the
reading, the data sheet's single-part repeatability of ±2 %, at most #simg.beam_noise.sensor_noise counts on the simulated
curve (`hapnb.sim.defaults.BEAM_NOISE`). Nothing is calibrated to an accuracy.

*Predictions before and after*, beside the paper:

#table(columns: 5, align: (left, right, right, right, right),
  table.header([prediction], [paper], [pinch gripper (noise-free)], [the paper's gripper, boxes meeting (stated noise)], [the paper's gripper (stated noise)]),
  [single-glance accuracy, #sgg.n_pairs pairs], [#str(calc.round(100 * pbg.single_glance.accuracy_324, digits: 2))%], [#pc1(pinch.accuracy_324)], [#pc1(boxf.accuracy_324)], [#pc1(sgg.accuracy_324)],
  [single-glance accuracy, #sgg.n_unique_pairs pairs], [#pc1(pbg.single_glance.accuracy_207)], [#pc1(pinch.accuracy_207)], [#pc1(boxf.accuracy_207)], [#pc1(sgg.accuracy_207)],
  [confused pairs among the #sgg.n_unique_pairs], [#pbg.single_glance.confused_pairs_207], [#pinch.confused_pairs_207], [#boxf.confused_pairs_207], [#ccg.confused_pairs_207],
  [Table II at τ = #pc1(pbg.table2.tau): average glances], [#pbg.table2.mean_glances], [#f2(pinch.table2_tau15_mean_glances)], [#f2(boxf.table2_tau15_mean_glances)], [#f2(float(g15.mean_glances))],
  [Table II at τ = #pc1(pbg.table2.tau): misidentified], [#p15g.misclassified], [#pinch.table2_tau15_misidentified], [#boxf.table2_tau15_misidentified], [#g15.misidentified],
  [noise], [—], [none (calibrated scale #pinch.noise_scale)], [#simg.beam_noise.sensor_noise counts, as stated], [#simg.beam_noise.sensor_noise counts, as stated],
  [mean FSRs pressed per grasp], [—], [#pinch.mean_pressed_207], [#f2(boxf.mean_pressed_207)], [#f2(gr.mean_pressed)],
)

#let sg_goal = calc.abs(sgg.accuracy_324 - pbg.single_glance.accuracy_324) <= 0.1 and calc.abs(sgg.accuracy_207 - pbg.single_glance.accuracy_207) <= 0.1
#let t2_goal = float(g15.mean_glances) <= 1.1 * pbg.table2.mean_glances and int(g15.misidentified) <= 10
*How far it lands.* The single glance identifies #pc1(sgg.accuracy_324) of the #sgg.n_pairs pairs and #pc1(sgg.accuracy_207) of the
#sgg.n_unique_pairs unique ones, #f1(100 * (pbg.single_glance.accuracy_324 - sgg.accuracy_324)) and
#f1(100 * (pbg.single_glance.accuracy_207 - sgg.accuracy_207)) points under the paper
(#if sg_goal [within] else [outside] the 10 points set as the goal), and Table II at τ = #pc1(pbg.table2.tau) takes
#f2(float(g15.mean_glances)) glances with #g15.misidentified misidentified (the goal, within ×1.1 of #pbg.table2.mean_glances glances and at most
10 misidentified, #if t2_goal [is met] else [is not met]). Against the same gripper with its boxes meeting, the
single glance on the unique pairs differs by #f1(100 * (sgg.accuracy_207 - boxf.accuracy_207)) points (one held-out split each, no
interval computed), and one change stands out: the PLUS50 reads nothing at any AoA (#f1(gr.pressed_by_beam.PLUS50) FSRs per grasp,
against #f2(boxf.pressed_plus50) with the boxes, which overlapped each other where the fingertips met beyond it), so its pairs are
told apart by chance only. The rest of the gap to the paper is the grasps' own: the fingers meet the members'
hull corners (above), so members and AoAs of one hull read alike, and #ccg.by_cause_207.insufficient_contact of the
#ccg.confused_pairs_207 confused unique pairs are confusions of insufficient contact.
