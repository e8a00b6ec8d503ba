// Report: the beam study (next best Angle-of-Approach for truss beam members).
// Built by `nox -s reproduce`; figures and numbers come from reports/figures and reports/results.
#set document(title: "hapnb — the beam study", date: none)
#set page(paper: "a4", margin: 2cm, numbering: "1")
#set text(size: 10pt)
#set heading(numbering: "1.")

#let sim = json("results/sim_summary.json")

#align(center)[
  #text(size: 16pt, weight: "bold")[The beam study with hapnb]\
  #text(size: 10pt)[Next best Angle-of-Approach for beam members in truss structures]
]

*Status.* This report holds what is built so far for the beam study: the simulated gripper and the
#sim.n_beams beam members of Table I at #sim.n_beam_poses approach angles. The random-forest votes,
the information of eq. 1–3, Table II and the case studies are not reproduced yet.

= Simulated data

The paper's FSR readings are not public. `hapnb.sim` simulates the soft two-finger gripper
(#sim.gripper_sensors FSRs: six on each proximal and three on each distal phalanx) closing to a power
grasp at a set distance on each member's cross-section, declared in
`hapnb/sim/catalogues/beams_table1.toml`. Table I prints "T" twice; its second pair, collected from
0° to −170° (a section symmetric under 180°), is the I section the text names, and is modelled as
such. *Everything in this report is simulated, not the paper's data.*

#figure(image("figures/sim_beams_gallery.png", width: 100%),
  caption: [Simulated grasps of the beam members (sensors coloured by FSR count). Simulated data.])
