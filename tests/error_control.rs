//! Error-controlled internal steps (docs/accuracy.md, docs/theory.md (6.8)-(6.12)): tolerance
//! proportionality of the global error on S1, S2, S3r and S6 (docs/scenes.md), the honesty of
//! the accumulated estimate, S2's energy under error control, and the cost against fixed steps.
//! Short horizons and coarse meshes; the references are fixed-step runs refined until their own
//! error (from the next halving) is far below the errors measured.

use quatbeam::math::Vec3;
use quatbeam::model::{BeamModel, NodeRef};
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{local_error, rotation_weights, ErrorControl, Simulation, SolverSettings};

/// A scene of the test: its model, its inputs at the start of each communication step, the
/// observed node, the communication step and the horizon.
struct Case {
    name: &'static str,
    model: fn() -> BeamModel,
    inputs: fn(&mut Simulation, f64, f64),
    node: fn(&BeamModel) -> usize,
    comm: f64,
    horizon: f64,
}

/// Piecewise linear inputs over one communication step: value at t and the rate to t + H.
fn linear(f: impl Fn(f64) -> f64, t: f64, h: f64) -> (f64, f64) {
    let (a, b) = (f(t), f(t + h));
    (a, (b - a) / h)
}

fn s1() -> Case {
    Case {
        name: "S1",
        model: || BeamModel::build(&scenes::s1(2, 2, NodePlacement::Equispaced)).unwrap(),
        inputs: |sim, t, h| {
            let (f, df) = linear(|t| scenes::s1_force(t).0, t, h);
            sim.set_load(0, Vec3::new(0.0, 0.0, f), Vec3::zeros());
            sim.set_load_rate(0, Vec3::new(0.0, 0.0, df), Vec3::zeros());
        },
        node: |m| m.last_node(),
        comm: 0.1,
        horizon: 4.0,
    }
}

fn s2() -> Case {
    Case {
        name: "S2",
        // full quadrature: the reduced one leaves a free beam's mass matrix singular, and the
        // massless mode's velocities alternate from step to step (docs/accuracy.md)
        model: || {
            let mut spec = scenes::s2(2, 2, NodePlacement::Equispaced, false);
            spec.discretisation.quadrature_points = Some(3);
            BeamModel::build(&spec).unwrap()
        },
        inputs: |sim, t, h| {
            let (p, dp) = linear(|t| scenes::s2_p(t).0, t, h);
            sim.set_load(0, Vec3::new(p / 10.0, 0.0, 0.0), Vec3::new(0.0, p, p / 2.0));
            sim.set_load_rate(0, Vec3::new(dp / 10.0, 0.0, 0.0), Vec3::new(0.0, dp, dp / 2.0));
        },
        node: |_| 0,
        comm: 0.1,
        horizon: 6.0,
    }
}

fn s3r() -> Case {
    Case {
        name: "S3r",
        model: || BeamModel::build(&scenes::s3(2, 2, NodePlacement::Equispaced)).unwrap(),
        inputs: |sim, t, h| {
            let (a, da) = linear(|t| scenes::s3r_ramp(t).0, t, h);
            let f = Vec3::from(scenes::S3_FORCE);
            sim.set_load(0, f * a, Vec3::zeros());
            sim.set_load_rate(0, f * da, Vec3::zeros());
        },
        node: |m| m.last_node(),
        comm: 0.01,
        horizon: 0.3,
    }
}

fn s6() -> Case {
    Case {
        name: "S6",
        model: || BeamModel::build(&scenes::s6(2, 2, NodePlacement::Equispaced)).unwrap(),
        inputs: |sim, t, h| {
            let (w, dw) = linear(|t| scenes::s6_hub(t, 6.0, 15.0).1, t, h);
            sim.set_drive(0, Vec3::zeros(), Vec3::new(0.0, 0.0, w), Vec3::zeros(), Vec3::new(0.0, 0.0, dw));
        },
        node: |m| m.last_node(),
        comm: 0.1,
        horizon: 5.0,
    }
}

/// S3q: the steel rod of S3 released, a co-simulation with changing time scales: the tip load of
/// S3 brought on slowly (a half cosine over 0.8 s), held to 1 s, and released in 2 ms (a half
/// cosine), as a partner would set it at communication steps of 1 ms; then free vibration to 1.2 s.
/// Representative of a beam that a partner loads quasi-statically and lets go (a cable that
/// snaps, a contact that opens, a gripper that lets go): for 1 s nothing needs steps below the
/// communication step, after the release the rod rings in its bending modes (7 Hz and up) and
/// needs steps ten times shorter; a fixed step pays the fine steps over the whole run.
fn s3q() -> Case {
    Case {
        name: "S3q",
        model: || BeamModel::build(&scenes::s3(2, 2, NodePlacement::Equispaced)).unwrap(),
        inputs: |sim, t, h| {
            let (a, da) = linear(s3q_load, t, h);
            let f = Vec3::from(scenes::S3_FORCE);
            sim.set_load(0, f * a, Vec3::zeros());
            sim.set_load_rate(0, f * da, Vec3::zeros());
        },
        node: |m| m.last_node(),
        comm: 1e-3,
        horizon: 1.2,
    }
}

/// The load factor of S3q at time t.
fn s3q_load(t: f64) -> f64 {
    use std::f64::consts::PI;
    let (ramp, hold, release) = (0.8, 1.0, 2e-3);
    if t < ramp {
        0.5 * (1.0 - (PI * t / ramp).cos())
    } else if t < hold {
        1.0
    } else if t < hold + release {
        0.5 * (1.0 + (PI * (t - hold) / release).cos())
    } else {
        0.0
    }
}

/// One run: the observed node's position at every communication point, the accumulated
/// estimate, the Newton iterations, and the largest change of the energy after `quiet_after`.
struct Run {
    trace: Vec<Vec3>,
    accumulated: f64,
    iterations: usize,
    factorisations: usize,
    steps: usize,
    rejected: usize,
    energy_drift: f64,
    /// CPU time of the run (s): printed for the report, never asserted.
    cpu: f64,
}

fn run(case: &Case, settings: SolverSettings, max_step: f64, quiet_after: f64) -> Run {
    let model = (case.model)();
    let node = (case.node)(&model);
    let start = std::time::Instant::now();
    let mut sim = Simulation::new(model, settings).unwrap();
    if case.name != "S6" {
        let target = if case.name == "S1" { sim.model().node(NodeRef::SegmentEnd(0)).unwrap() } else { sim.model().last_node() };
        let target = if case.name == "S2" { 0 } else { target };
        sim.add_point_load(target, false);
    }
    let n = (case.horizon / case.comm).round() as usize;
    let (mut trace, mut iterations, mut factorisations, mut steps) = (Vec::new(), 0, 0, 0);
    let mut energy: Option<f64> = None;
    let mut energy_drift: f64 = 0.0;
    for k in 0..n {
        let t = k as f64 * case.comm;
        (case.inputs)(&mut sim, t, case.comm);
        let stats = sim.advance(case.comm, max_step).unwrap_or_else(|e| panic!("{} at t = {t}: {e}", case.name));
        iterations += stats.iterations;
        factorisations += stats.factorisations;
        steps += stats.steps;
        trace.push(sim.node_position(node));
        if sim.time() >= quiet_after - 1e-9 {
            let e = sim.kinetic_energy() + sim.strain_energy();
            let e0 = *energy.get_or_insert(e);
            energy_drift = energy_drift.max((e - e0).abs() / e0.abs());
        }
    }
    Run {
        trace,
        accumulated: sim.accumulated_error_estimate(),
        iterations,
        factorisations,
        steps,
        rejected: sim.rejected_steps(),
        energy_drift,
        cpu: start.elapsed().as_secs_f64(),
    }
}

fn error(a: &[Vec3], b: &[Vec3], length: f64) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).norm()).fold(0.0, f64::max) / length
}

fn controlled(tol: f64) -> SolverSettings {
    SolverSettings { error_control: Some(ErrorControl::new(tol)), tolerance: 1e-10, ..Default::default() }
}

fn fixed() -> SolverSettings {
    SolverSettings { tolerance: 1e-10, ..Default::default() }
}

/// The reference of a case: fixed steps `h_ref`, with its own error from the run at 2 h_ref.
fn reference(case: &Case, h_ref: f64) -> (Vec<Vec3>, f64) {
    let length = (case.model)().total_length();
    let fine = run(case, fixed(), h_ref, f64::INFINITY).trace;
    let coarse = run(case, fixed(), 2.0 * h_ref, f64::INFINITY).trace;
    // second order: the error of the fine run is a third of the difference
    let own = error(&fine, &coarse, length) / 3.0;
    (fine, own)
}

/// Least-squares slope of log(error) over log(tolerance).
fn slope(tols: &[f64], errs: &[f64]) -> f64 {
    let x: Vec<f64> = tols.iter().map(|t| t.ln()).collect();
    let y: Vec<f64> = errs.iter().map(|e| e.ln()).collect();
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

fn proportionality(case: Case, h_ref: f64, tols: &[f64]) {
    let length = (case.model)().total_length();
    let (reference, own) = reference(&case, h_ref);
    let mut errs = Vec::new();
    for &tol in tols {
        let r = run(&case, controlled(tol), case.comm, f64::INFINITY);
        let e = error(&r.trace, &reference, length);
        println!(
            "{} tol {tol:.0e}: error {e:.3e} (e/tol {:.2}), accumulated estimate {:.3e} (est/err {:.2}), {} steps, {} iterations; reference error {own:.1e}",
            case.name,
            e / tol,
            r.accumulated,
            r.accumulated / e,
            r.steps,
            r.iterations
        );
        assert!(own < 0.1 * e, "{}: the reference error {own:.2e} is not far below {e:.2e}", case.name);
        errs.push((e, r.accumulated));
    }
    let e: Vec<f64> = errs.iter().map(|x| x.0).collect();
    let k = slope(tols, &e);
    println!("{}: fitted slope {k:.3}", case.name);
    // monotone, and within 10x of C tol for one C (the geometric mean of e / tol)
    assert!(e.windows(2).all(|w| w[1] < w[0]), "{}: errors not monotone in the tolerance: {e:?}", case.name);
    let c = (e.iter().zip(tols).map(|(e, t)| (e / t).ln()).sum::<f64>() / e.len() as f64).exp();
    for (e, t) in e.iter().zip(tols) {
        assert!(
            *e < 10.0 * c * t && *e > 0.1 * c * t,
            "{}: error {e:.2e} at tol {t:.0e} is not within 10x of {c:.2} tol",
            case.name
        );
    }
    // the estimate is honest: within 10x of the measured error either way (docs/accuracy.md
    // reports the factors)
    for (e, acc) in &errs {
        assert!(acc / e < 10.0 && acc / e > 0.1, "{}: accumulated estimate {acc:.2e} against the error {e:.2e}", case.name);
    }
}

#[test]
fn s1_tolerance_proportionality_and_honest_estimate() {
    // at 1e-3 the steps are the maximum step (the communication step) throughout; below 1e-6
    // the control starts resolving the axial and shear modes (docs/accuracy.md)
    proportionality(s1(), 5e-4, &[1e-3, 1e-4, 1e-5, 1e-6]);
}

#[test]
fn s2_tolerance_proportionality_and_honest_estimate() {
    proportionality(s2(), 5e-4, &[1e-2, 1e-3, 1e-4, 1e-5]);
}

#[test]
fn s3r_tolerance_proportionality_and_honest_estimate() {
    proportionality(s3r(), 1e-5, &[1e-1, 1e-2, 1e-3, 1e-4]);
}

#[test]
fn s6_tolerance_proportionality_and_honest_estimate() {
    // above 1e-4 the steps are mostly the maximum step (the communication step)
    proportionality(s6(), 2.5e-4, &[1e-4, 1e-5, 1e-6, 1e-7]);
}

/// S2 under error control keeps the energy constant once the loads are off (t >= 5) to the
/// Newton tolerance: the controller changes h only between steps, and every step of scheme B
/// conserves energy (docs/theory.md (4.14)).
#[test]
fn s2_energy_constant_under_error_control() {
    let mut case = s2();
    case.horizon = 8.0;
    let settings = SolverSettings { error_control: Some(ErrorControl::new(1e-3)), tolerance: 1e-10, ..Default::default() };
    let r = run(&case, settings, case.comm, 5.0);
    println!("S2 error control 1e-3: energy drift after the loads {:.2e} in {} steps", r.energy_drift, r.steps);
    assert!(r.energy_drift < 1e-9, "energy drift {:.2e}", r.energy_drift);
}

/// The steps land exactly on every communication point, whatever the controller proposes, and
/// no step exceeds the maximum step.
#[test]
fn controlled_steps_land_on_communication_points_within_max_step() {
    let case = s1();
    let mut sim = Simulation::new((case.model)(), controlled(1e-3)).unwrap();
    let elbow = sim.model().node(NodeRef::SegmentEnd(0)).unwrap();
    sim.add_point_load(elbow, false);
    let (comm, max_step) = (0.07, 0.05);
    let mut steps = 0;
    for k in 0..40 {
        let t = k as f64 * comm;
        (case.inputs)(&mut sim, t, comm);
        let before = sim.time();
        steps += sim.advance(comm, max_step).unwrap().steps;
        assert_eq!(sim.time(), before + comm);
        assert!(sim.last_step_size() <= max_step && sim.last_step_size() > 0.0);
        // (6.11): no accepted step above twice the tolerance times the mean step
        assert!(sim.last_error_estimate() <= 2.0 * 1e-3 * sim.time() / steps as f64);
    }
}

/// An iteration on a kept tangent (a residual assembly and a solve) against one with a new tangent
/// (tangent assembly, factorisation and solve): 44 k against 368 k instructions on S3
/// (docs/benchmarks.md, "What one assembly costs").
const KEPT_ITERATION_COST: f64 = 44.0 / 368.0;

/// The work of a run in units of a Newton iteration with a new tangent: its factorisations, and
/// its other iterations at [`KEPT_ITERATION_COST`].
fn work(r: &Run) -> f64 {
    r.factorisations as f64 + (r.iterations - r.factorisations) as f64 * KEPT_ITERATION_COST
}

/// Cost at equal error, deterministic (unlike timings): the controlled run at a tolerance against
/// fixed steps h = H / 2^k, the fixed cost at the controlled run's error interpolated (log-log)
/// between the last fixed run less accurate and the first at least as accurate (or, when already
/// H is as accurate, scaled from it by error ~ h^2 and cost ~ 1/h). Returns the ratio of the works
/// ([`work`]); prints those of the iterations and of the factorisations too.
fn cost_ratio(case: &Case, reference: &[Vec3], tol: f64) -> f64 {
    let length = (case.model)().total_length();
    let a = run(case, controlled(tol), case.comm, f64::INFINITY);
    let ea = error(&a.trace, reference, length);
    let mut h = case.comm;
    let mut coarser: Option<(f64, Run)> = None;
    loop {
        let f = run(case, fixed(), h, f64::INFINITY);
        let ef = error(&f.trace, reference, length);
        if ef <= ea {
            // the fixed cost at error ea of each measure, from the runs at h (and 2h)
            let at_equal = |cost: &dyn Fn(&Run) -> f64| match &coarser {
                Some((ec, c)) => {
                    let s = (ea / ef).ln() / (ec / ef).ln();
                    (cost(&f).ln() + s * (cost(c).ln() - cost(&f).ln())).exp()
                }
                None => cost(&f) * (ef / ea).sqrt(),
            };
            let ratio = work(&a) / at_equal(&work);
            let iterations = a.iterations as f64 / at_equal(&|r: &Run| r.iterations as f64);
            let factorisations = a.factorisations as f64 / at_equal(&|r: &Run| r.factorisations as f64);
            let cpu = a.cpu / at_equal(&|r: &Run| r.cpu);
            println!(
                "{} tol {tol:.0e}: controlled error {ea:.2e} in {} iterations, {} factorisations ({} steps, {} rejected); fixed h = {h:.2e} error {ef:.2e} in {} iterations, {} factorisations: ratio at equal error {ratio:.2} (work), {iterations:.2} (iterations), {factorisations:.2} (factorisations), {cpu:.2} (CPU of this run, noisy)",
                case.name, a.iterations, a.factorisations, a.steps, a.rejected, f.iterations, f.factorisations
            );
            return ratio;
        }
        coarser = Some((ef, f));
        h /= 2.0;
    }
}

/// The cost against the best fixed step at equal error, measured on S1, S2, S3r and S6
/// (docs/accuracy.md): at most 1.3 times, at two tolerances where the control is active (S1 and
/// S6 take the maximum step throughout at 1e-3).
#[test]
fn cost_at_equal_error_against_the_best_fixed_step() {
    for (case, h_ref, tols) in
        [(s1(), 5e-4, [1e-4, 1e-5]), (s2(), 5e-4, [1e-3, 1e-4]), (s3r(), 1e-5, [1e-3, 1e-4]), (s6(), 5e-4, [1e-4, 1e-5])]
    {
        let (reference, _) = reference(&case, h_ref);
        for tol in tols {
            let r = cost_ratio(&case, &reference, tol);
            assert!(r <= 1.3, "{} at tol {tol:.0e}: {r:.2} times the fixed-step cost", case.name);
        }
    }
}

/// On the released rod (S3q, changing time scales) error control is cheaper than every fixed
/// step at equal error, and its estimate is honest (docs/accuracy.md).
#[test]
fn released_rod_error_control_is_cheaper_than_any_fixed_step() {
    let case = s3q();
    let (reference, own) = reference(&case, 1e-5);
    for tol in [1e-3, 1e-4] {
        let r = run(&case, controlled(tol), case.comm, f64::INFINITY);
        let e = error(&r.trace, &reference, 1.0);
        assert!(own < 0.1 * e, "the reference error {own:.2e} is not far below {e:.2e}");
        let honest = r.accumulated / e;
        println!("S3q tol {tol:.0e}: error {e:.3e}, accumulated estimate / error {honest:.2}");
        assert!(honest > 0.1 && honest < 10.0, "S3q at tol {tol:.0e}: estimate / error {honest:.2}");
        let ratio = cost_ratio(&case, &reference, tol);
        assert!(ratio < 1.0, "S3q at tol {tol:.0e}: {ratio:.2} times the cost of the best fixed step");
    }
}

/// Report command (docs/accuracy.md, "A host's tolerance"): the step load of S3 (t = 0) under
/// error control, on the default scene's mesh (8 elements of order 2, over 20 ms) and on 2
/// elements of order 2 (over 50 ms), against fixed steps of 1 ms.
/// `cargo test --release --test error_control default_scene -- --ignored --nocapture`
#[test]
#[ignore = "a report command: about 1 min"]
fn default_scene_step_load_under_error_control() {
    let cases = [
        (
            Case {
                name: "S3 8x2",
                model: || BeamModel::build(&scenes::s3(8, 2, NodePlacement::Equispaced)).unwrap(),
                inputs: |sim, _, _| sim.set_load(0, Vec3::from(scenes::S3_FORCE), Vec3::zeros()),
                node: |m| m.last_node(),
                comm: 1e-3,
                horizon: 0.02,
            },
            &[1e-2, 1e-3][..],
        ),
        (
            Case {
                name: "S3 2x2",
                model: || BeamModel::build(&scenes::s3(2, 2, NodePlacement::Equispaced)).unwrap(),
                inputs: |sim, _, _| sim.set_load(0, Vec3::from(scenes::S3_FORCE), Vec3::zeros()),
                node: |m| m.last_node(),
                comm: 1e-3,
                horizon: 0.05,
            },
            &[1e-2, 1e-3, 1e-4][..],
        ),
    ];
    for (case, tols) in cases {
        let (reference, own) = reference(&case, 1e-6);
        let f = run(&case, fixed(), case.comm, f64::INFINITY);
        let name = case.name;
        println!(
            "{name} fixed 1e-3: error {:.2e} in {} steps (reference error {own:.1e})",
            error(&f.trace, &reference, 1.0),
            f.steps
        );
        for &tol in tols {
            let r = run(&case, controlled(tol), case.comm, f64::INFINITY);
            let e = error(&r.trace, &reference, 1.0);
            println!(
                "{name} tol {tol:.0e}: error {e:.2e}, accumulated estimate {:.2e} ({:.1} x the error), {} steps ({} rejected), {} iterations",
                r.accumulated,
                r.accumulated / e,
                r.steps,
                r.rejected,
                r.iterations
            );
            // it completes (run panics on a failed advance) within 10x of the tolerance's share
            assert!(e < 10.0 * tol * case.horizon, "{name} at tol {tol:.0e}: error {e:.2e}");
        }
    }
}

/// The split of the estimate at fixed steps (docs/accuracy.md, "Where the factor came from"): the
/// sum over the run of the local estimates (6.8), (6.9) in three norms against the measured
/// error: positions only, rotations over 1 rad, and (6.10), the material points' positions. (6.10)
/// is within 10x of the error either way (asserted); the others are reported.
#[test]
fn estimate_split_at_fixed_steps() {
    let mut s3 = s3r();
    s3.name = "S3";
    s3.inputs = |sim, _, _| sim.set_load(0, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
    (s3.horizon, s3.comm) = (0.02, 1e-3);
    for (case, h_ref, hs) in [
        (s1(), 5e-4, [0.02, 0.01]),
        (s2(), 5e-4, [0.02, 0.01]),
        (s3r(), 1e-5, [1e-3, 5e-4]),
        (s6(), 5e-4, [0.02, 0.01]),
        (s3, 1e-6, [1e-4, 1.25e-5]),
    ] {
        let (reference, _) = reference(&case, h_ref);
        for h in hs {
            let model = (case.model)();
            let (length, node, weights) = (model.total_length(), (case.node)(&model), rotation_weights(&model));
            let none = vec![quatbeam::math::Mat3::zeros(); weights.len()];
            let unit = vec![quatbeam::math::Mat3::identity() * (length * length); weights.len()];
            let mut sim = Simulation::new(model, fixed()).unwrap();
            if case.name != "S6" {
                let target =
                    if case.name == "S1" { sim.model().node(NodeRef::SegmentEnd(0)).unwrap() } else { sim.model().last_node() };
                sim.add_point_load(if case.name == "S2" { 0 } else { target }, false);
            }
            let (n, m) = ((case.horizon / case.comm).round() as usize, (case.comm / h).round() as usize);
            let (mut sums, mut trace, mut prev) = ([0.0; 3], Vec::new(), 0.0);
            for k in 0..n {
                (case.inputs)(&mut sim, k as f64 * case.comm, case.comm);
                for _ in 0..m {
                    let before = sim.state().clone();
                    let hk = case.comm / m as f64;
                    sim.advance(hk, hk).unwrap();
                    // positions only; rotations over 1 rad (positions weighted by zero: the
                    // unit weights give L^2 |e_theta|^2, over L: |e_theta|); (6.10)
                    let est = |w: &[quatbeam::math::Mat3]| local_error(&before, sim.state(), hk, prev, true, length, w);
                    let positions = est(&none);
                    let with_rotations = est(&unit);
                    sums[0] += positions;
                    sums[1] += with_rotations;
                    sums[2] += est(&weights);
                    prev = hk;
                }
                trace.push(sim.node_position(node));
            }
            let e = error(&trace, &reference, length);
            println!(
                "{} h {h:.2e}: error {e:.2e}; sum of estimates / error: positions {:.1}, positions and rotations over 1 rad {:.1}, (6.10) {:.1}",
                case.name,
                sums[0] / e,
                sums[1] / e,
                sums[2] / e
            );
            assert!(sums[2] / e < 10.0 && sums[2] / e > 0.1, "{} h {h:.2e}: (6.10) sum / error {:.2}", case.name, sums[2] / e);
        }
    }
}

/// Report command (docs/accuracy.md, "Measured"): the CPU at equal error against the bracketing
/// fixed steps, as in [`cost_ratio`], each run repeated and its CPU time averaged (timings are
/// noisy: printed, never asserted). `cargo test --release --test error_control cpu -- --ignored
/// --nocapture`
#[test]
#[ignore = "a report command: timings, about 1 min"]
fn cpu_at_equal_error_against_the_best_fixed_step() {
    let repeats = 20;
    let mean_cpu = |case: &Case, settings: SolverSettings, h: f64| {
        (0..repeats).map(|_| run(case, settings, h, f64::INFINITY).cpu).sum::<f64>() / repeats as f64
    };
    let cases = [
        (s1(), 5e-4, [1e-4, 1e-5]),
        (s2(), 5e-4, [1e-3, 1e-4]),
        (s3r(), 1e-5, [1e-3, 1e-4]),
        (s6(), 5e-4, [1e-4, 1e-5]),
        (s3q(), 1e-5, [1e-3, 1e-4]),
    ];
    for (case, h_ref, tols) in cases {
        let (reference, _) = reference(&case, h_ref);
        let length = (case.model)().total_length();
        for tol in tols {
            let ea = error(&run(&case, controlled(tol), case.comm, f64::INFINITY).trace, &reference, length);
            let (mut h, mut coarser) = (case.comm, None);
            let (ef, fine_h) = loop {
                let ef = error(&run(&case, fixed(), h, f64::INFINITY).trace, &reference, length);
                if ef <= ea {
                    break (ef, h);
                }
                coarser = Some(ef);
                h /= 2.0;
            };
            let (ca, cf) = (mean_cpu(&case, controlled(tol), case.comm), mean_cpu(&case, fixed(), fine_h));
            let at_equal = match coarser {
                Some(ec) => {
                    let cc = mean_cpu(&case, fixed(), 2.0 * fine_h);
                    (cf.ln() + (ea / ef).ln() / (ec / ef).ln() * (cc.ln() - cf.ln())).exp()
                }
                None => cf * (ef / ea).sqrt(),
            };
            println!(
                "{} tol {tol:.0e}: controlled {:.2} ms, fixed h = {fine_h:.2e} {:.2} ms, fixed at equal error {:.2} ms: CPU ratio {:.2}",
                case.name,
                ca * 1e3,
                cf * 1e3,
                at_equal * 1e3,
                ca / at_equal
            );
        }
    }
}

/// The constant of (6.8) on the linear oscillator (docs/theory.md 6.1): the axial mode of one
/// element of order 1 with one integration point, clamped, its tip started at axial velocity v0:
/// x(t) = (v0 / w) sin(w t), w = 2 sqrt(EA / rhoA) / L (tip mass rhoA L / 4, stiffness EA / L).
/// The midpoint map advances the phase by 2 atan(w h / 2) per step, so the global error after n
/// steps is A n (w h - 2 atan(w h / 2)) at the crests, and the local estimates (6.9) sum to 2 / pi
/// of it (the mean of |sin|).
#[test]
fn linear_oscillator_estimate_constant() {
    let mut spec = scenes::s3(1, 1, NodePlacement::Equispaced);
    spec.discretisation.quadrature_points = Some(1);
    let model = BeamModel::build(&spec).unwrap();
    let (tip, length, weights) = (model.last_node(), model.total_length(), rotation_weights(&model));
    let sec = scenes::S3_SECTION;
    let w = 2.0 * (sec.ea / sec.rho_a).sqrt() / length;
    let (v0, h) = (1.0, 0.05 / w);
    let amplitude = v0 / w;
    let mut sim = Simulation::new(model, SolverSettings { tolerance: 1e-13, ..Default::default() }).unwrap();
    sim.set_rigid_velocity(Vec3::new(v0, 0.0, 0.0), Vec3::zeros(), Vec3::zeros());
    let steps = (2.0 * std::f64::consts::PI / (w * h) * 5.0).round() as usize;
    let (mut sum, mut worst, mut prev) = (0.0, 0.0f64, 0.0);
    for n in 1..=steps {
        let before = sim.state().clone();
        sim.advance(h, h).unwrap();
        sum += local_error(&before, sim.state(), h, prev, true, length, &weights);
        prev = h;
        let x = sim.node_position(tip).x - length;
        worst = worst.max((x - amplitude * (w * h * n as f64).sin()).abs() / length);
    }
    let phase = steps as f64 * (w * h - 2.0 * (0.5 * w * h).atan());
    let predicted = amplitude * phase / length;
    println!(
        "linear oscillator, w h = 0.05, {steps} steps: global error {worst:.4e}, A x phase error {predicted:.4e} (ratio {:.4}); sum of local estimates / global error {:.4} (2/pi = {:.4})",
        worst / predicted,
        sum / worst,
        2.0 / std::f64::consts::PI
    );
    assert!((worst / predicted - 1.0).abs() < 0.02, "global error {worst:.3e} against {predicted:.3e}");
    assert!((sum / worst - 2.0 / std::f64::consts::PI).abs() < 0.03, "sum of estimates / error {:.4}", sum / worst);
}
