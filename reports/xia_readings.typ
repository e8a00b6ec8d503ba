// Included by xia2021.typ; an included file sees none of its bindings, so it makes its own.
#let px = toml("../data/external/paper_values.toml").xia2021
#let pct(x) = str(calc.round(100 * x, digits: 1)) + "%"
#let r2(x) = str(calc.round(x, digits: 2))
#let r3(x) = str(calc.round(x, digits: 3))
#let rdo = json("results/readings_objects.json")
#let cal = csv("results/calibration_objects.csv", row-type: dictionary)
#let rel = csv("results/reliability_objects.csv", row-type: dictionary)
#let rmo = csv("results/reading_models_objects_20.csv", row-type: dictionary)
#let rd_row(u) = cal.filter(r => r.uncertainty == u and r.policy == "EIG" and r.identifier == "readings").at(0)
#let cb_row(u) = cal.filter(r => r.uncertainty == u and r.policy == "EIG" and r.identifier == "Bayes").at(0)
#let ratio_text(x) = r2(x.ratio) + " (95% interval " + r2(x.ci_low) + "–" + r2(x.ci_high) + ")"
#let fewer(x) = if x.ci_high < 1 [fewer grasps] else if x.ci_low > 1 [more grasps] else [no fewer grasps within the interval]

= Beyond the symbols: identifying from the readings themselves <readings>

Both papers, and the Bayesian identifier above, turn a grasp into one symbol (a cluster, a
code) before deciding; whatever the symbol drops, no policy can win back. The identifier
`readings` reads no symbol: its observation is the grasp's whole normalised reading vector (the
describer's feature columns and min-max scaling), and its measurement model is a density
p(readings | object, pose) learnt from the same practice grasps as the codebook's
(`hapnb.strategies.reading_likelihood`). It draws the same test grasps as the codebook pairs
(the same bank, seed and stream), so the pairs are compared trial by trial. It runs in the two
main settings (0° and ±#(px.scenario2.orientation_error_deg)°), for run time.

*The model, chosen on the practice grasps alone.* #rdo.settings.n_candidates candidates live in one space (the
readings whitened by the pooled within-class covariance): a Gaussian per class with the
pooled covariance, Student t with 3–30 degrees of freedom, a Gaussian per class with its own
covariance shrunk towards the pooled one, and kernel densities. Each is scored by the mean
log-likelihood of held-out practice grasps (#rdo.settings.n_folds folds within every class, the whitening refitted
on each training part), and the best is refitted on every practice grasp. A density can fit
held-out grasps well on average and still state ratios between objects surer than they are, so
the chosen model is then widened about each class's centre (still a density), each pose's objects
by the spread of lowest held-out log-loss of the object one grasp at that pose names among them.
This second step is a calibration, made in two moves after seeing results: one spread for every
pose was added after a first run in which the unwidened model stopped wrongly at its stated
posterior far more often than that posterior allows; one spread per pose replaced it after a run
in which the single spread still did, at ±#(px.scenario2.orientation_error_deg)° (a policy that
seeks the poses the model finds most telling meets first the poses where it is surest without
reason). The grid of spreads (up to #rdo.settings.largest_spread) was set before either; both
moves choose by the practice grasps alone. At ±#(px.scenario2.orientation_error_deg)° the rule
chose #rdo.at("±20°").model, widened #r2(calc.min(..rdo.at("±20°").spread))–#r2(calc.max(..rdo.at("±20°").spread))
times across the poses; without uncertainty #rdo.none.model, widened
#r2(calc.min(..rdo.none.spread))–#r2(calc.max(..rdo.none.spread)) times.

#block(breakable: false)[#table(columns: 3, align: (left, right, right),
  table.header([model (±#(px.scenario2.orientation_error_deg)°)], [held-out log-likelihood (nats per grasp)], [chosen]),
  ..rmo.filter(r => r.spread == "").map(r => (r.model, r2(float(r.held_out_log_likelihood)),
    if r.chosen == "True" [yes] else [])).flatten(),
)]

*Its EIG.* The expected information gain of each pose is a Monte Carlo estimate over
#rdo.settings.n_samples draws of the model per (object, pose), made once per bank, vectorised
over poses, objects and draws (`ReadingGain`). Its error is stated with every estimate:
#rdo.settings.z standard errors of the draws, plus a bound of tail × log(objects) + h₂(tail)
for the least likely hypotheses, dropped while they hold at most a belief of
#rdo.settings.tail in total. A test holds the estimate within that error of the
exact EIG, computed by quadrature, on a discretised case.

*Grasps and accuracy, paired with EIG + Bayes on the codebook.*

#table(columns: 5, align: (left, right, right, right, right),
  table.header([setting], [readings: accuracy], [codebook: accuracy], [grasps, readings / codebook], [readings / paper's method]),
  ..(("none", "none"), ("±20°", "±" + str(px.scenario2.orientation_error_deg) + "°")).map(((k, label)) => (
    label,
    pct(rdo.at(k).vs_eig_bayes.accuracy),
    pct(rdo.at(k).vs_eig_bayes.against_accuracy),
    ratio_text(rdo.at(k).vs_eig_bayes),
    ratio_text(rdo.at(k).vs_paper),
  )).flatten(),
)

At ±#(px.scenario2.orientation_error_deg)° EIG + readings reaches
#pct(float(rd_row("±20°").accuracy)) accuracy (95% interval
#pct(float(rd_row("±20°").acc_ci_low))–#pct(float(rd_row("±20°").acc_ci_high))) and needs
#fewer(rdo.at("±20°").vs_eig_bayes) than EIG + Bayes on the codebook: the ratio of mean grasps
to a correct answer is #ratio_text(rdo.at("±20°").vs_eig_bayes), paired over
#rdo.at("±20°").vs_eig_bayes.trials trials. The goals set for it: at least 99% accuracy at
±#(px.scenario2.orientation_error_deg)°:
#if float(rd_row("±20°").accuracy) >= 0.99 [met by the point estimate;] else [not met;] at most half the
codebook's grasps, with the interval below 1:
#if rdo.at("±20°").vs_eig_bayes.ci_high <= 0.5 [met (the whole interval lies at or below 0.5);] else if rdo.at("±20°").vs_eig_bayes.ratio <= 0.5 and rdo.at("±20°").vs_eig_bayes.ci_high < 1 [met by the point estimate, with the interval below 1;] else [not met;] at least 99.5% without
uncertainty: #if float(rd_row("none").accuracy) >= 0.995 [met by the point estimate] else [not met]
(#pct(float(rd_row("none").accuracy)), interval from #pct(float(rd_row("none").acc_ci_low))).

*A confidence that means what it says.* For every Bayesian pair, on the test bank's grasps
(never the practice ones): the expected calibration error (ECE) of the top posterior stated
after every grasp of every first attempt, and of the last one; and what an identification
stopping at a posterior of 0.99 would have answered. The loop's choices before a stop do not
depend on the level, so the first grasp at which the stated posterior reaches 0.99 is where that
identification stops, on the same draws; one that never reaches it counts as wrong.

#table(columns: 7, align: (left, left, left, right, right, right, right),
  table.header([policy], [identifier], [setting], [ECE, every grasp], [ECE, last grasp], [accuracy stopping at 0.99 (95% interval)], [grasps to it]),
  ..cal.map(r => (r.policy, r.identifier, r.uncertainty, r3(float(r.ece_steps)), r3(float(r.ece_final)),
    pct(float(r.accuracy_at_level)) + " (" + pct(float(r.at_level_ci_low)) + "–" + pct(float(r.at_level_ci_high)) + ")",
    r2(float(r.grasps_at_level)))).flatten(),
)

The goals for the new identifier: ECE ≤ 0.02 on held-out identifications,
#let ece_verdict(v) = if float(v) <= 0.02 [met] else [not met]
#if float(rd_row("±20°").ece_steps) <= 0.02 and float(rd_row("none").ece_steps) <= 0.02 [met after every grasp] else [not met after every grasp in both settings (#ece_verdict(rd_row("none").ece_steps) without uncertainty, #r3(float(rd_row("none").ece_steps))\; #ece_verdict(rd_row("±20°").ece_steps) at ±#(px.scenario2.orientation_error_deg)°, #r3(float(rd_row("±20°").ece_steps)))]#if float(rd_row("±20°").ece_final) <= 0.02 and float(rd_row("none").ece_final) <= 0.02 [; met at the last grasp;] else [; not met at the last grasp;]
at a stop of 0.99 an accuracy of at least 99% within its interval,
#if float(rd_row("±20°").at_level_ci_high) >= 0.99 and float(rd_row("none").at_level_ci_high) >= 0.99 [met (the intervals reach 99%).] else [not met at ±#(px.scenario2.orientation_error_deg)° (the interval ends at #pct(float(rd_row("±20°").at_level_ci_high))).]
The every-grasp table counts several grasps of one identification, which are not independent;
its intervals treat them as if they were.

#let relrows = rel.filter(r => r.uncertainty == "±20°" and r.policy == "EIG" and r.kind == "every step" and (r.identifier == "readings" or r.identifier == "Bayes"))
#table(columns: 6, align: (left, left, right, right, right, right),
  table.header([identifier (EIG, ±#(px.scenario2.orientation_error_deg)°)], [stated posterior], [grasps], [mean stated], [observed accuracy (95% interval)], [gap]),
  ..relrows.map(r => (r.identifier, r.bin_low + "–" + r.bin_high, r.n, r3(float(r.stated)),
    pct(float(r.accuracy)) + " (" + pct(float(r.acc_ci_low)) + "–" + pct(float(r.acc_ci_high)) + ")",
    r3(float(r.gap)))).flatten(),
)
