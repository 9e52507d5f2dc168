//! Robustness of the stepper: failed steps leave the state alone and say why, step halving
//! rescues hard steps, a host's tiny closing step is harmless, and rotations per requested step
//! beyond the midpoint operators' limit are subdivided.
//!
//! Oracles: bit-for-bit equality of `Snapshot`s (a failed step must roll back exactly), a
//! reference run that takes the completed steps one by one (exact binary step sizes so that both
//! runs do identical arithmetic), and exact conservation of energy by the midpoint scheme for a
//! free, unloaded beam (docs/theory.md section 4.2, eq. (4.14)).

use quatbeam::loads::Loads;
use quatbeam::math::{rot, Vec3};
use quatbeam::model::{BeamModel, Discretisation, Geometry, ModelSpec, Section, Segment};
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Scheme, Simulation, Snapshot, SolverSettings, StepError};

fn s3_sim(settings: SolverSettings) -> (Simulation, usize, usize) {
    let model = BeamModel::build(&scenes::s3(4, 3, NodePlacement::GaussLobatto)).unwrap();
    let tip = model.last_node();
    let mut sim = Simulation::new(model, settings).unwrap();
    let id = sim.add_point_load(tip, false);
    (sim, tip, id)
}

fn finite_state(s: &Snapshot) -> bool {
    let v = |x: &Vec3| x.iter().all(|c| c.is_finite());
    s.state.time.is_finite()
        && s.state
            .nodes
            .iter()
            .all(|n| v(&n.r) && v(&n.v) && v(&n.a) && v(&n.omega) && v(&n.alpha) && n.q.coords.iter().all(|c| c.is_finite()))
        && s.state.points.iter().all(|p| v(&p.dr) && v(&p.gamma) && v(&p.kappa) && p.q.coords.iter().all(|c| c.is_finite()))
}

/// The S3 rod after a few normal steps under its load, as a snapshot (and the settings-free
/// way to move that state into a simulation with other solver settings).
fn s3_moving_state() -> Snapshot {
    let (mut sim, _, id) = s3_sim(SolverSettings::default());
    sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
    sim.advance(0.02, 1e-3).expect("normal S3 steps");
    sim.snapshot()
}

/// (a) A step that fails (one Newton iteration allowed, no halving, a huge load) leaves the
/// state bit for bit as it was, and the error names the failure and the time.
#[test]
fn failed_step_leaves_state_unchanged() {
    let strict = SolverSettings { max_iterations: 1, max_halvings: 0, ..Default::default() };
    let (mut sim, _, id) = s3_sim(strict);
    sim.restore(&s3_moving_state()).unwrap();
    sim.set_load(id, Vec3::new(0.0, 3e4, -8e4), Vec3::new(0.0, 50.0, 0.0));
    let before = sim.snapshot();
    let t0 = sim.time();
    let err = sim.advance(1e-3, 1e-3).expect_err("one Newton iteration cannot absorb a 1000x load step");
    let text = err.to_string();
    println!("{text}");
    assert_eq!(err.last_successful_time, t0);
    assert_eq!(sim.time(), t0);
    for word in ["Newton", "iterations", "residual", &format!("t = {t0}")] {
        assert!(text.contains(word), "error text {text:?} does not mention {word:?}");
    }
    assert_state_unchanged(&sim.snapshot(), &before, "Newton failure");
}

/// Node, point, load, drive and reaction states, time and flags all equal (bit for bit).
fn assert_state_unchanged(after: &Snapshot, before: &Snapshot, what: &str) {
    // everything but the diagnostic iteration count; loads compared through their Debug text
    // (a NaN load is not == to itself)
    let strip =
        |s: &Snapshot| Snapshot { last_iterations: 0, loads: Loads { point: Vec::new(), ..s.loads.clone() }, ..s.clone() };
    assert!(strip(after) == strip(before), "{what}: the state changed");
    assert_eq!(format!("{:?}", after.loads.point), format!("{:?}", before.loads.point), "{what}: the loads changed");
}

/// The strict form of (a): the whole `Snapshot`, including `last_iterations`, is unchanged by a
/// failed advance. `advance` overwrites `last_iterations` with the count of the failed attempt
/// before returning the error, so a host that saves and compares states (FMI get/set state)
/// sees a changed state after a rejected step.
#[test]
fn failed_step_leaves_snapshot_identical() {
    let strict = SolverSettings { max_iterations: 1, max_halvings: 0, ..Default::default() };
    let (mut sim, _, id) = s3_sim(strict);
    sim.restore(&s3_moving_state()).unwrap();
    sim.set_load(id, Vec3::new(0.0, 3e4, -8e4), Vec3::zeros());
    let before = sim.snapshot();
    assert!(sim.advance(1e-3, 1e-3).is_err());
    assert!(sim.snapshot() == before, "last_iterations {} -> {}", before.last_iterations, sim.last_iterations());
}

/// (a) A NaN load (and NaN step arguments) give an error, and the state is unchanged.
#[test]
fn nan_input_gives_error_and_keeps_state() {
    let (mut sim, _, id) = s3_sim(SolverSettings::default());
    sim.restore(&s3_moving_state()).unwrap();
    let t0 = sim.time();
    for (duration, max_step) in [(f64::NAN, 1e-3), (1e-3, f64::NAN), (-1e-3, 1e-3), (1e-3, 0.0), (f64::INFINITY, 1e-3)] {
        let before = sim.snapshot();
        let err = sim.advance(duration, max_step).expect_err("bad step arguments");
        println!("advance({duration}, {max_step}): {err}");
        assert_eq!(err.last_successful_time, t0);
        assert_state_unchanged(&sim.snapshot(), &before, "bad step arguments");
    }
    sim.set_load(id, Vec3::new(0.0, f64::NAN, -80.0), Vec3::zeros());
    let before = sim.snapshot();
    let err = sim.advance(1e-3, 1e-3).expect_err("NaN load");
    let text = err.to_string();
    println!("{text}");
    assert!(text.contains("NaN"), "error text {text:?} does not say NaN");
    assert_eq!(err.last_successful_time, t0);
    assert_eq!(sim.time(), t0);
    assert_state_unchanged(&sim.snapshot(), &before, "NaN load");
    // and the run continues once the load is usable again
    sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
    sim.advance(1e-3, 1e-3).expect("continues after the NaN load is replaced");
    assert!(finite_state(&sim.snapshot()));
}

/// (a) A failure in the middle of an advance of several internal steps: the state is that of
/// the last completed internal step and `last_successful_time == time()`.
/// Oracle: a copy that takes the completed steps one `advance` each. Step sizes are powers of
/// two from t = 0, so both runs do identical arithmetic and must agree bit for bit.
#[test]
fn failure_mid_advance_keeps_last_completed_step() {
    let h = 1.0 / 1024.0;
    let n = 16;
    // No halving and few iterations; a tip force growing in time makes some later step of the
    // advance fail. Search the growth rate for one that fails strictly inside the advance (so
    // the test does not depend on exactly how many iterations Newton needs).
    let settings = SolverSettings { max_iterations: 3, max_halvings: 0, ..Default::default() };
    let mut found = false;
    for j in 0..40 {
        let rate = 100.0 * 2f64.powf(j as f64 / 2.0);
        let (mut sim, _, id) = s3_sim(settings);
        sim.set_load_rate(id, Vec3::new(0.0, 0.375, -1.0) * rate, Vec3::new(0.0, 0.0, 0.05) * rate);
        let reference = sim.clone();
        let err = match sim.advance(n as f64 * h, h) {
            Ok(_) => continue,
            Err(e) => e,
        };
        let t = sim.time();
        assert_eq!(err.last_successful_time, t, "error time vs state time");
        let k = (t / h).round() as usize;
        assert_eq!(t, k as f64 * h, "the state is not at an internal step");
        if k == 0 {
            break; // the first step fails already: larger rates will too
        }
        println!("rate {rate:.3e}: failed after {k} of {n} internal steps: {err}");
        let mut reference = reference;
        for _ in 0..k {
            reference.advance(h, h).expect("the completed steps, one by one");
        }
        assert_eq!(reference.time(), t);
        let (a, b) = (sim.snapshot(), reference.snapshot());
        assert!(a.state.nodes == b.state.nodes, "node states differ from the reference after {k} steps");
        assert!(a.state.points == b.state.points, "integration-point states differ from the reference");
        assert!(a.state.reactions == b.state.reactions, "reactions differ from the reference");
        // and the failed step itself is not committed: one more step fails the same way
        let again = sim.advance(h, h).expect_err("the same step fails again");
        assert_eq!(again.last_successful_time, t);
        found = true;
        break;
    }
    assert!(found, "no load rate made the advance fail in its middle");
}

/// (b) Step halving rescues a step that fails at full size.
/// Oracle: the same step with `max_halvings = 0` fails; with halving allowed it succeeds,
/// reports halvings > 0 and lands exactly on the requested time.
#[test]
fn halving_rescues_hard_step() {
    let h = 0.02;
    let mut rescued = false;
    for j in 0..24 {
        let scale = 2f64.powf(j as f64 / 2.0);
        let force = Vec3::from(scenes::S3_FORCE) * scale;
        let settings = SolverSettings { max_iterations: 6, ..Default::default() };
        let (mut no_halving, _, id0) = s3_sim(SolverSettings { max_halvings: 0, ..settings });
        no_halving.set_load(id0, force, Vec3::zeros());
        if no_halving.advance(h, h).is_ok() {
            continue; // not hard enough yet
        }
        let (mut sim, tip, id) = s3_sim(settings);
        sim.set_load(id, force, Vec3::zeros());
        match sim.advance(h, h) {
            Ok(stats) => {
                println!("load x{scale:.2}: full step fails, with halving {stats:?}, tip {:?}", sim.node_position(tip));
                assert!(stats.halvings > 0 && stats.steps > 1, "{stats:?}");
                assert_eq!(sim.time(), h);
                assert!(finite_state(&sim.snapshot()));
                assert!(sim.max_quaternion_norm_error() <= 1e-13);
                rescued = true;
                break;
            }
            Err(e) => println!("load x{scale:.2}: not rescued: {e}"),
        }
    }
    assert!(rescued, "no load for which halving rescues the step");
}

/// Runs S3 a little, then a tiny step of 1e-13 s with the given maximum step, then both this
/// run and a copy that skipped the tiny step on to t = 0.02. Returns (tip moved in the tiny
/// step, relative change of the tip acceleration output, later relative tip difference).
fn tiny_step(scheme: Scheme, max_step: f64) -> (f64, f64, f64) {
    let (mut sim, tip, id) = s3_sim(SolverSettings { scheme, ..Default::default() });
    sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
    sim.advance(0.01, 1e-3).unwrap();
    let mut reference = sim.clone();
    let t0 = sim.time();
    sim.advance(1e-13, max_step).expect("tiny step");
    assert_eq!(sim.time(), t0 + 1e-13, "time not advanced exactly");
    assert!(finite_state(&sim.snapshot()));
    let dr = (sim.node_position(tip) - reference.node_position(tip)).norm();
    let da = (sim.node_acceleration(tip) - reference.node_acceleration(tip)).norm() / reference.node_acceleration(tip).norm();
    let t1 = 0.02;
    sim.advance(t1 - sim.time(), 1e-3).unwrap();
    reference.advance(t1 - reference.time(), 1e-3).unwrap();
    assert!(finite_state(&sim.snapshot()));
    let (ra, rb) = (sim.node_position(tip), reference.node_position(tip));
    let rel = (ra - rb).norm() / (rb - sim.model().node_x0[tip]).norm();
    println!("{scheme:?} max_step {max_step:e}: tip moved {dr:.2e} in the tiny step, acceleration output changed {da:.2e} rel., later tip difference {rel:.2e} rel.");
    (dr, da, rel)
}

const SCHEMES: [Scheme; 3] =
    [Scheme::Midpoint, Scheme::BetaGamma { beta: 0.6, gamma: 0.6 }, Scheme::BetaGamma { beta: 0.5, gamma: 0.5 }];

/// (c) A host's tiny closing step (1e-13 s) after normal steps, with the host's usual maximum
/// step (as the FMU calls it), is harmless: state finite, time advanced exactly, outputs
/// unchanged, and the run continues as if it had not happened.
/// Oracle: a copy that skips the tiny step; after both continue they agree to 1e-9 relative
/// (a 1e-13 s time shift of a 7 Hz response is ~1e-12; measured 8e-12).
#[test]
fn tiny_final_step_is_harmless() {
    for scheme in SCHEMES {
        let (dr, da, rel) = tiny_step(scheme, 1e-3);
        assert!(dr <= 1e-12, "{scheme:?}: the tiny step moved the tip by {dr:e}");
        assert!(da <= 1e-12, "{scheme:?}: the tiny step changed the acceleration output by {da:e}");
        assert!(rel <= 1e-9, "{scheme:?}: the tiny step changed the later response by {rel:e}");
    }
}

/// The same tiny step taken by a caller whose maximum step is the step itself
/// (`advance(dt, dt)` with a closing dt = t_end - t = 1e-13, a common library loop). The step is
/// then taken for real and meets the 1/h terms: v̄ is known to the Newton tolerance only, so the
/// acceleration update (v̄ - v^n)/(beta gamma h) (scheme A state) and 2 (v^{n+1} - v^n)/h - a^n
/// (midpoint output) amplify it by 1e13. Measured: midpoint acceleration output off by 98x its
/// size; scheme A (beta = gamma = 0.6) a^{n+1} off by 8e-5 relative, and the tip at t = 0.02
/// off by 6e-7 relative (vs 8e-12 when the step is skipped).
#[test]
fn tiny_step_with_tiny_max_step() {
    for scheme in SCHEMES {
        let (dr, da, rel) = tiny_step(scheme, 1e-13);
        assert!(dr <= 1e-12, "{scheme:?}: the tiny step moved the tip by {dr:e}");
        assert!(da <= 1e-6, "{scheme:?}: the tiny step changed the acceleration output by {da:e}");
        assert!(rel <= 1e-9, "{scheme:?}: the tiny step changed the later response by {rel:e}");
    }
}

/// A free straight beam (the S2 section and length), given a rigid spin `omega` about an axis
/// tilted to the beam, through its centre.
fn spinning_free_beam(omega: Vec3, settings: SolverSettings) -> Simulation {
    let section: Section = scenes::s2_section(true);
    let spec = ModelSpec {
        geometry: Geometry {
            origin: [-5.0, 0.0, 0.0],
            initial_frame: [1.0, 0.0, 0.0, 0.0],
            segments: vec![Segment::straight(10.0, 3, section)],
        },
        discretisation: Discretisation { order: 3, placement: NodePlacement::GaussLobatto, quadrature_points: None },
        supports: vec![],
        gravity: [0.0; 3],
        damping: 0.0,
    };
    let mut sim = Simulation::new(BeamModel::build(&spec).unwrap(), settings).unwrap();
    let mut s = sim.snapshot();
    for n in &mut s.state.nodes {
        n.v = omega.cross(&n.r);
        n.omega = rot(&n.q).transpose() * omega;
    }
    sim.restore(&s).unwrap();
    sim
}

/// (d) Rotation increments near pi per requested step: h |omega| = 3.0 rad. The stepper must
/// subdivide on its own (the midpoint operators lose rank at pi). Oracle: energy conservation of
/// the midpoint scheme for a free unloaded beam, to 1e-10 relative with every step solved to
/// round-off (the scheme conserves energy exactly up to the Newton residual), and unit
/// quaternions to 1e-12 (the exponential map keeps |q| = 1 to round-off).
#[test]
fn spin_at_three_radians_per_step() {
    let h = 1.0;
    let omega = Vec3::new(0.6, 0.8, 2.0).normalize() * (3.0 / h);
    let settings = SolverSettings { increment_tolerance: 1e-12, ..Default::default() };
    let mut sim = spinning_free_beam(omega, settings);
    let e0 = sim.kinetic_energy() + sim.strain_energy();
    let (p0, l0) = (sim.linear_momentum(), sim.angular_momentum());
    let mut worst_e = 0.0f64;
    let mut steps = 0;
    for k in 0..10 {
        let stats = sim.advance(h, h).unwrap_or_else(|e| panic!("requested step {k}: {e}"));
        // 3 rad per requested step against the default limit of 1 rad per internal step
        assert!(stats.steps >= 3, "step {k} not subdivided: {stats:?}");
        steps += stats.steps;
        let e = sim.kinetic_energy() + sim.strain_energy();
        worst_e = worst_e.max(((e - e0) / e0).abs());
        assert!(finite_state(&sim.snapshot()));
    }
    let dp = (sim.linear_momentum() - p0).norm() / (l0.norm() / 10.0);
    // reported only: scheme B conserves energy and linear momentum, not angular momentum
    // (measured drift 2.3e-2 at 1 rad per internal step, 2.2e-4 at 0.125 rad: a time
    // discretisation error that converges with the step)
    let dl = (sim.angular_momentum() - l0).norm() / l0.norm();
    println!(
        "t = {}: {steps} internal steps, energy {e0:.6e}, max rel. energy error {worst_e:.2e}, strain energy {:.3e}, | |q|-1 | {:.1e}, momentum drift {dp:.1e}, angular momentum drift {dl:.1e}",
        sim.time(),
        sim.strain_energy(),
        sim.max_quaternion_norm_error()
    );
    assert_eq!(sim.time(), 10.0 * h);
    assert!(sim.strain_energy() > 1e-6 * e0, "the beam did not deform: the test is too easy");
    assert!(worst_e <= 1e-10, "energy error {worst_e:e}");
    // no external force: linear momentum conserved (measured 5e-16, scaled by |L| / length)
    assert!(dp <= 1e-10, "linear momentum drift {dp:e}");
    assert!(sim.max_quaternion_norm_error() <= 1e-12);
}

/// A host steps on t_k = k H with t_k + H rounded: at t = 8 s and H = 1 ms the requested
/// duration exceeds H by up to 2e-12 relative. Found by the two-beam chain (issue 5), where a
/// surplus half-step in one FMU made the coupled pair unstable after 8000 steps. Such a
/// duration with max_step = H must be one internal step, and a duration that exceeds H by
/// more than round-off (1e-6) two.
#[test]
fn round_off_in_the_duration_adds_no_sub_step() {
    let (mut sim, _, id) = s3_sim(SolverSettings::default());
    sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
    let h = 1e-3;
    for excess in [0.0, 2e-12, 1e-10, -2e-12] {
        let stats = sim.advance(h * (1.0 + excess), h).unwrap();
        assert_eq!(stats.steps, 1, "duration H (1 + {excess:e}) took {} steps", stats.steps);
    }
    let stats = sim.advance(h * (1.0 + 1e-6), h).unwrap();
    assert_eq!(stats.steps, 2);
}

/// The work cap of `advance`: the trapezoidal scheme (non-dissipative scheme A) on the S3 step
/// load at h = 2e-3 fails after a while, and without a cap its subdivision and halving run on
/// for millions of internal steps. With the cap the call ends with `WorkLimit` after at most
/// `max_substeps_per_step` attempts, the state is the last completed internal step (finite,
/// at the reported time), and the simulation can still be rolled back and used: a dissipative
/// scheme continues from the state before the failed call.
///
/// The trapezoidal run is chaotic: a change at round-off anywhere in the kernels moves the time
/// of its failure (0.71 to 0.72 s for the load scaled by 1 + k 1e-15, k = 0..11) and the work
/// the dissipative step needs from there (94 to 233 attempts, the rotation limit (6.7) cutting
/// the 2 ms step). So the claim is checked for the load and for the load changed at round-off,
/// and the dissipative continuation has the default cap, some 40 times what it needs.
#[test]
fn work_cap_ends_a_hopeless_advance() {
    for scale in [1.0, 1.0 + 4e-15] {
        hopeless_advance_then_damped(Vec3::from(scenes::S3_FORCE) * scale);
    }
}

/// [`work_cap_ends_a_hopeless_advance`] for the tip force `force`.
fn hopeless_advance_then_damped(force: Vec3) {
    let cap = 200;
    let settings =
        SolverSettings { scheme: Scheme::BetaGamma { beta: 0.5, gamma: 0.5 }, max_substeps_per_step: cap, ..Default::default() };
    let model = BeamModel::build(&scenes::s3(8, 2, NodePlacement::Equispaced)).unwrap();
    let tip = model.last_node();
    let mut sim = Simulation::new(model, settings).unwrap();
    let id = sim.add_point_load(tip, false);
    sim.set_load(id, force, Vec3::zeros());
    let h = 2e-3;
    let mut outcome = None;
    for k in 0..1000 {
        let before = sim.snapshot();
        match sim.advance(h, h) {
            Ok(stats) => assert!(stats.steps + stats.halvings <= cap, "step {k}: {stats:?}"),
            Err(e) => {
                outcome = Some((k, before, e));
                break;
            }
        }
    }
    let Some((k, before, e)) = outcome else {
        panic!("the trapezoidal S3 run at h = 2e-3 did not fail within 2 s of simulated time (force {force:?})")
    };
    match &e.error {
        StepError::WorkLimit { attempts, time, .. } => {
            assert!(*attempts <= cap, "{attempts} attempts");
            assert!(*time >= before.state.time && *time <= before.state.time + h, "{e}");
        }
        other => panic!("step {k}: expected the work cap, got {other}"),
    }
    // the message says what a user can change (FMI parameters), no internal setting names
    let msg = e.error.to_string();
    assert!(msg.contains("take a smaller maxStep or shorter communication steps") && !msg.contains('_'), "{msg}");
    assert_eq!(e.last_successful_time, sim.time());
    assert!(finite_state(&sim.snapshot()));
    // roll back and continue with a dissipative scheme, with the default work cap
    sim.restore(&before).unwrap();
    assert_eq!(sim.snapshot(), before);
    let damped_settings = SolverSettings {
        scheme: Scheme::BetaGamma { beta: 0.6, gamma: 0.6 },
        max_substeps_per_step: SolverSettings::default().max_substeps_per_step,
        ..settings
    };
    let mut damped = Simulation::new(sim.model().clone(), damped_settings).unwrap();
    let id = damped.add_point_load(tip, false);
    damped.restore(&before).unwrap();
    damped.set_load(id, force, Vec3::zeros());
    damped.advance(h, h).expect("a dissipative step from the same state");
}

/// The work cap must be at least one attempt per step.
#[test]
fn work_cap_setting_is_checked() {
    let model = BeamModel::build(&scenes::s3(2, 2, NodePlacement::Equispaced)).unwrap();
    let e = Simulation::new(model, SolverSettings { max_substeps_per_step: 0, ..Default::default() }).err();
    assert!(matches!(e, Some(StepError::BadInput { .. })), "{e:?}");
    assert_eq!(SolverSettings::default().max_substeps_per_step, 10_000);
}
