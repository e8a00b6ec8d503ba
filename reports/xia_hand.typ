// The simulated ReFlex beside its documents, and Xia's procedures checked against known
// answers. Included from xia2021.typ; every number is read from reports/results/ (written
// by notebook 05), from xia_hand_before.toml (the predictions before the change) or from
// data/external/paper_values.toml.
#let s2 = json("results/scenario2_summary.json")
#let st1 = json("results/sim_table1_summary.json")
#let hand = csv("results/xia_hand_constants.csv", row-type: dictionary)
#let dims = csv("results/xia_object_dimensions.csv", row-type: dictionary)
#let checks = json("results/sim_physics_checks.json")
#let model_chk = checks.at("xia2021-objects")
#let driver_chk = checks.at("xia2021-objects, driver force limit")
#let paper_chk = checks.at("xia2021-objects, paper closing speed")
#let steps = json("results/sim_step_depths.json")
#let turns = json("results/sim_box_turns.json")
#let spring = toml("xia_hand_before.toml").xia2021_reference_spring
#let before = toml("xia_hand_before.toml").xia2021
#let solid = toml("xia_hand_before.toml").xia2021_solid
#let at4 = toml("xia_hand_before.toml").xia2021_4ms_step
#let px = toml("../data/external/paper_values.toml").xia2021
#let pct(x) = str(calc.round(100 * x, digits: 1)) + "%"
#let r2(x) = str(calc.round(x, digits: 2))

= The simulated hand and the procedures, checked <xia-hand>

*The elbow finds a known answer.* The elbow rule (`hapnb.strategies.descriptions.elbow_k`) takes the corner of the
inertia curve's lower convex hull where the inertia lost per added cluster falls by the largest factor. The rule it
replaces (the point farthest below the chord joining the curve's two ends) moved with the largest K tried. On
synthetic grasps that meet the paper's assumption (23 objects × 16 poses × 10 repeats, cells falling into
#px.n_clusters clusters as Table 1 partitions them or in equal shares, repeats much closer than clusters) the new
rule's K lies within 10% of #px.n_clusters and is the same whether K is tried up to 80 or up to 150
(`tests/test_descriptions.py`); the old rule's K moved with that upper end. On the simulated dataset it picks
K = #st1.elbow_k, against #before.elbow_k before.

*Scenario 1 as the paper ran it.* The paper grasped every object again at its known poses and scored those fresh grasps.
The chain now does the same: #s2.scenario1.bank_size fresh grasps per (object, pose) with the dataset's repeat noise,
classified and identified by Algorithms 3 and 4. Every run starts at Pose #s2.start_pose, as the paper's did
(section 4.2.2: "the first grasp is carried out at Pose 1"); Algorithm 1's own first pose on the simulated Table 1
is Pose #s2.ig_start.pose, and Scenario 2 run from that pose is reported beside it.

#block(breakable: false)[#text(size: 9pt)[#table(columns: 7, align: (left, right, right, right, right, right, left),
  table.header([prediction], [paper], [before], [solid hand], [4 ms step], [now], []),
  [K chosen by the elbow], [#px.n_clusters], [#before.elbow_k], [#solid.elbow_k], [#at4.elbow_k], [#st1.elbow_k], [],
  [K used (raised to unique descriptions)], [#px.n_clusters], [#before.k_used], [#solid.k_used], [#at4.k_used], [#st1.k_used], [],
  [(object, pose) cells whose repeats split], [0 (assumed)], [#before.split_poses], [#solid.split_poses], [#at4.split_poses], [#st1.split_poses], [],
  [first pose of every run], [#px.scenario2.first_pose], [#before.start_pose (IG's)], [#solid.start_pose], [#at4.start_pose], [#s2.start_pose], [IG's own: #s2.ig_start.pose],
  [Scenario 1, fresh grasps: first attempts correct], [100%], [#pct(before.scenario1_correct)], [#pct(solid.scenario1_correct)], [#pct(at4.scenario1_correct)], [#pct(s2.scenario1.correct)], [],
  [Scenario 1, fresh grasps: grasps to a correct answer], [#px.scenario2.mean_grasps_without], [#r2(before.scenario1_mean_grasps)], [#r2(solid.scenario1_mean_grasps)], [#r2(at4.scenario1_mean_grasps)], [#r2(s2.scenario1.mean_grasps)], [gave up: #before.scenario1_gave_up, #solid.scenario1_gave_up, #at4.scenario1_gave_up, #s2.scenario1.gave_up_trials],
  [Scenario 1 on the descriptions themselves: grasps], [#px.scenario2.mean_grasps_without], [#r2(before.scenario1_on_descriptions)], [#r2(solid.scenario1_on_descriptions)], [#r2(at4.scenario1_on_descriptions)], [#r2(s2.mean_grasps_without)], [100% by construction],
  [Scenario 2 (±#(px.scenario2.orientation_error_deg)°): grasps], [#px.scenario2.mean_grasps], [#r2(before.scenario2_mean_grasps)], [#r2(solid.scenario2_mean_grasps)], [#r2(at4.scenario2_mean_grasps)], [#r2(s2.mean_grasps)], [from IG's first pose: #r2(s2.ig_start.mean_grasps)],
  [Scenario 2: first attempts correct], [not stated], [#pct(before.scenario2_correct)], [#pct(solid.scenario2_correct)], [#pct(at4.scenario2_correct)], [#pct(s2.overall_correct)], [from IG's first pose: #pct(s2.ig_start.overall_correct)],
  [Scenario 2: trials given up (of #(23 * s2.trials))], [none stated], [#before.scenario2_gave_up], [#solid.scenario2_gave_up], [#at4.scenario2_gave_up], [#s2.gave_up_trials], [from IG's first pose: #s2.ig_start.gave_up_trials],
)]]
"Before": the kneedle elbow, Scenario 1 scored on the descriptions, every run from IG's first pose. "Solid hand": the
procedures as the paper ran them and the palm and fingers solid, before the hand's sensors, pads and contacts were
built from its documents. "4 ms step": those too (below), stepped at the default 4 ms. "Now": the ReFlex at its own
finer step (below).

#let ratio = s2.mean_grasps / px.scenario2.mean_grasps
Scenario 2 lands at #r2(ratio) times the paper's #px.scenario2.mean_grasps grasps, #if ratio <= 1.5 [within] else [outside] the
goal of 1.5 times. The means over trials that gave up are lower bounds. Fresh grasps at the known poses land in their
described cluster in #pct(s2.scenario1.bank_agreement) of cases, grasps at ±#(px.scenario2.orientation_error_deg)° in
#pct(s2.bank_agreement): the simulated hand's readings vary between grasps of one (object, pose) far more than the
paper's clusters allow, and the simulated hand is not yet the hand of the documents (below). Nothing was tuned toward
the paper's numbers. With the sensors, the pads and the contacts built from the documents, fresh grasps at the known
poses land in their described cluster in #pct(s2.scenario1.bank_agreement) of cases against
#pct(solid.scenario1_bank_agreement) with the solid hand, and #s2.gave_up_trials Scenario 2 trials give up against
#solid.scenario2_gave_up.
#if s2.mean_grasps > at4.scenario2_mean_grasps [The finer step moved Scenario 2 from #r2(at4.scenario2_mean_grasps) to
#r2(s2.mean_grasps) grasps: raising K until every object's description is unique took #st1.k_used clusters where it took
#at4.k_used at 4 ms, and with more clusters more (object, pose) cells split (#st1.split_poses against
#at4.split_poses); ±20° grasps land in their described cluster in #pct(s2.bank_agreement) of cases, against
#pct(at4.scenario2_bank_agreement) at 4 ms. The step was chosen on the physics alone
(below), before these predictions were seen, and is kept.] What makes the grasps vary (objects pushed across the table while the fingers close, contacts that sit
where the proximal and distal links meet) is not resolved here.

*The hand beside its documents.* Each constant of the simulated ReFlex (`hapnb.sim.hands.reflex_takktile`) beside
the value of the maker's documents (`RightHandRobotics/reflex-ros-pkg`: the URDF, `tf_geometry.yaml`,
`reflex_takktile.yaml`) or the servo's datasheet (Dynamixel MX-28), from `hapnb.sim.reflex.reflex_constants`.
Where the model differs from the documents it is a *deviation*. Built from the documents now: the sensor positions
and their pitch, the pad surfaces' distance from the axles, the distal joint's place and the fingertip sensor on its
tilted face (`tf_geometry.yaml`; the distal frame stands out from the flexure's centre as `reflex/src/tf_broadcaster.cpp`
places it), each pad one sensor pitch long, and the closing speed: the driver's default motor speed at the spool
(`reflex_takktile.yaml`), where the model closed about twice as fast before. The paper's own grasps closed slower
still, 3 rad over 6 s (section 4.1), a sixth of that: a deviation, kept for the simulation's time. At the paper's
rate (`hapnb.sim.reflex.at_paper_closing_speed`, notebook 04) a touching grasp presses
#r2(paper_chk.pressed_touching) pads, #r2(paper_chk.distal_pressed_touching) of them distal
(#r2(model_chk.pressed_touching) and #r2(model_chk.distal_pressed_touching) at the driver's speed), the links sink
up to #r2(paper_chk.deepest_rigid_mm) mm into rigid objects (#r2(model_chk.deepest_rigid_mm) mm) and
#pct(paper_chk.moved_share) of the objects are pushed (#pct(model_chk.moved_share)). Not built: the force limit the
driver's overload threshold implies. At it (notebook 04, `hapnb.sim.reflex.at_driver_force_limit`), over the
#driver_chk.n_grasps noise-free grasps, the links sink up to #r2(driver_chk.deepest_rigid_mm) mm into rigid objects
(#r2(model_chk.deepest_rigid_mm) mm at the model's limit) and push #pct(driver_chk.moved_share) of the objects
(#pct(model_chk.moved_share)), by #r2(driver_chk.mean_shift_mm) mm on average, and stepped one step at a time they
sink up to #r2(steps.at("driver force limit").deepest_excess_mm) mm beyond the pads' own compression on the way
(#steps.at("driver force limit").excess_over_1mm of #steps.at("driver force limit").n_traces traces over 1 mm): the
contacts from the pads' rubber cannot carry that force, so the limit stays a deviation, its documented value beside
the model's in the table.
At it, too, a touching grasp presses #r2(driver_chk.distal_pressed_touching) distal pads
(#r2(model_chk.distal_pressed_touching) at the model's limit), and the four boxes grasped
#calc.round(turns.model.offset_deg)° off their faces turn #r2(turns.at("driver force limit").mean_turn_deg)° towards the
fingers on average (#r2(turns.model.mean_turn_deg)°; #r2(turns.at("paper closing speed").mean_turn_deg)° at the paper's
closing rate; `hapnb.sim.checks.box_turn_checks`)#if (driver_chk.distal_pressed_touching >= 1 and turns.at("driver force limit").mean_turn_deg >= turns.model.offset_deg / 2) [: the wrap and the squaring-up the tests ask for
(at least one distal pad, and half the offset) come with the documented force, and what keeps that force a deviation is
the pads' contact, not the hand's shape]. What that force would do to the predictions is measured outside the
reproduce: `python -m hapnb.objects.prediction_spread --force-limit driver` runs notebook 05's chain at it. Where the maker's documents are silent (its URDF gives no mass, damping or joint limit), the table sets the figures of
a published Gazebo model of the hand (`axkoenig/reflex_stack`) beside the model's estimates: link masses, joint
damping and the distal flexure. They are listed, not adopted: that model drives each joint by its own position
controller, where this one pulls one tendon over both joints, and its joint damping alone would take more than the
model's force limit at the driver's closing speed. The palm and the fingers are solid to each other (`Hand.palm_collision`,
`Hand.finger_collision`): a grasp of air ends with the fingers on each other or on the palm.

The two balls are spheres of the catalogue's diameter (the rules of tennis give the ball's range), no longer
cylinders; every other object stays a stack of extruded cross-sections, round ones as cylinders, so a bottle's
shoulder is a step, not a slope. The paper's object list gives no dimensions: every size in the catalogue is an
estimate, listed below as the simulator builds each object (notebook 04, `hapnb.sim.dimensions.object_dimensions`).
What the paper does state is checked (`tests/test_object_list.py`): the names in its order; each object empty at a
height exactly where Table 1 puts every grasp in the cluster of air; and the pairs it calls the same (9 and 10 but
for the cap's bump, the two balls, the full and the empty sports drink bottle, the Lego blocks 19–23 against 18)
differ only where it says.

#block(breakable: false)[*The 23 objects as the simulator builds them* (every size an estimate: the paper gives none).
#text(size: 7.5pt)[#table(columns: 6, align: (right, left, right, right, left, right), inset: 3pt,
  table.header([object], [name (the paper's list)], [height (mm)], [width × depth (mm)], [materials, bottom up], [mass (g)]),
  ..dims.map(r => ([#r.object], [#r.name], [#calc.round(float(r.height_mm))], [#calc.round(float(r.width_mm)) × #calc.round(float(r.depth_mm))], [#r.materials.replace("_", " ")], [#calc.round(float(r.mass_g))])).flatten(),
)]]
 Each contact of a link with the object now takes its force per millimetre from the two materials: the
object's stiffness in series with the pad rubber's, over the pad's width (an estimate), set as MuJoCo's direct
`solref` of an explicit pair from the pair's `diagApprox`, so that one object made heavier presses no harder per
millimetre (`tests/test_sim.py` prints the figures; with the time constants of before, the force per millimetre grew
with the object's mass). How fast such a contact pushes a link back out is set by MuJoCo's reference spring: it
comes from the material too, a tenth of the pair's physical spring or, where that is stiffer, the stiffest the time
step holds, with the impedance chosen so that the force per millimetre stays the materials'
(`hapnb.sim.scene.material_contact`; at the ReFlex's step below no pair of the catalogue reaches that bound, where at
4 ms the stiffer pairs were clipped to it). Before, it was set at an impedance of 0.99, a hundredth of the physical spring.
#let m4 = steps.at("4 ms step")
#let m1 = steps.at("1 ms step")
#let step_ms = hand.find(r => r.quantity == "simulation time step").model
#let link_g = float(hand.find(r => r.quantity == "proximal link mass, with its pad").model)
#let pad_k = float(hand.find(r => r.quantity == "contact force per mm on a rigid object").model)
#let ring_ms = 2 * calc.pi * calc.sqrt(link_g * 1e-3 / (pad_k * 1e3)) * 1e3
The ReFlex now steps at #step_ms ms, where every scene stepped at 4 ms before (`hapnb.sim.hands.REFLEX_TIMESTEP`):
a #link_g g link on the #pad_k N/mm pad rings with a period of #calc.round(ring_ms, digits: 1) ms, under two steps
of 4 ms, and a link closing at the driver's speed moved into an object in the one step before the contact could act. Stepped one
step at a time over the #steps.model.n_traces grasps of the rigid objects at 0°, 45°, 90° and 135° (notebook 04,
`hapnb.sim.checks.step_depth_checks`), the links sink up to #r2(steps.model.deepest_rigid_mm) mm into a rigid
object on the way (object #steps.model.deepest_object at #steps.model.deepest_angle_deg°; deeper than 1 mm:
#steps.model.over_1mm of the #steps.model.n_traces), against #r2(spring.step_deepest_rigid_mm) mm
(#spring.step_over_1mm of #spring.n_traces) with the spring of before. Beyond the pad's own compression (each contact's depth less its normal force over the pair's force per
millimetre, `hapnb.sim.trace.GraspTrace`) they sink up to #r2(steps.model.deepest_excess_mm) mm (over 1 mm:
#steps.model.excess_over_1mm of #steps.model.n_traces); at 4 ms #r2(m4.deepest_excess_mm) mm (over 1 mm:
#m4.excess_over_1mm), at 1 ms #r2(m1.deepest_excess_mm) mm (#m1.excess_over_1mm)#if calc.abs(steps.model.deepest_excess_mm - m1.deepest_excess_mm) < 0.05 [: the figure has converged in the step by #step_ms ms] else [: the figure has not converged in the step by #step_ms ms],
and the step was chosen on this check alone, no accuracy looked at (a calibration of a numerical setting). At the
paper's closing rate the deepest is #r2(steps.at("paper closing speed").deepest_rigid_mm) mm in all (over 1 mm:
#steps.at("paper closing speed").over_1mm). #if steps.model.excess_over_1mm == 0 [Met at the
driver's speed: no step of these grasps sinks a link more than 1 mm beyond its pad's compression into rigid
material.] else [Not met at the driver's speed: some steps sink a link more than 1 mm beyond its pad's compression.]
The finer step has a cost and side effects, marked in the tests: the simulator is slower
(`benchmarks/bench_simulator.py`), and a cylinder grasped at 36 angles no longer reads alike at all of them (fingers
1 and 2 touch it between the last proximal and the first distal pad, and at a few angles, in scenes that differ only
by rounding, it ends pushed further and read on the distal pad). Still not met, and marked as such in the tests: a touching
grasp presses fewer than one distal pad on average, and boxes grasped off their faces turn little towards the fingers.

// The source column gets the room (the rows stay short), and no row is split across pages.
#text(size: 8pt)[#set table.cell(breakable: false)
#table(columns: (1.2fr, 1fr, 1fr, 0.9fr, 2.3fr), align: (left, left, left, left, left),
  table.header([quantity (unit)], [model], [documents], [status], [source]),
  ..hand.map(r => ([#r.quantity (#r.unit)], [#r.model], [#r.document], [#r.status], [#r.source])).flatten(),
)]
