//! The Newton strategy (issue 13, docs/theory.md (6.5b), (6.5c)): modified Newton, which keeps
//! the factorised tangent of a step's first iterate over its iterations, reaches the accuracy of
//! exact Newton. The oracle is the energy conservation of scheme B, which holds to the Newton
//! error: S2's energy after the loads (t >= 5 s) stays as constant as with exact Newton, while
//! the step factorises fewer tangents; and S3's steps lie as close to the root as exact Newton's.
//! An iterate of a kept tangent accepted at the plain tolerance (kappa = 1 in (6.5b), the stop
//! of the earlier `reuse_tangent`) fails the S3 test (7.7e-9 against exact Newton's 1.3e-9);
//! on S2 it drifted 700 times more than exact Newton when that was 1.3e-10 at h = 0.1, and now
//! that exact Newton's own drift there is 1.2e-8 it drifts as much (docs/theory.md, "How kappa
//! is chosen").

use quatbeam::math::Vec3;
use quatbeam::model::BeamModel;
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Simulation, SolverSettings, StepStats, TangentUpdate};

/// S2 as published (2 elements of order 3, 4 Gauss points) to `t_end` at step h: the largest
/// relative energy change after the loads, and the summed statistics.
fn s2_energy_drift(tangent: TangentUpdate, h: f64, t_end: f64) -> (f64, StepStats) {
    let mut spec = scenes::s2(2, 3, NodePlacement::Equispaced, false);
    spec.discretisation.quadrature_points = Some(4);
    let model = BeamModel::build(&spec).unwrap();
    let mut sim = Simulation::new(model, SolverSettings { tangent, ..Default::default() }).unwrap();
    let id = sim.add_point_load(0, false);
    let (mut e0, mut drift, mut total) = (None, 0.0f64, StepStats::default());
    for k in 0..(t_end / h).round() as usize {
        let t = k as f64 * h;
        let [force, moment, force_rate, moment_rate] = scenes::s2_load_over(t, h);
        sim.set_load(id, force, moment);
        sim.set_load_rate(id, force_rate, moment_rate);
        let s = sim.advance(h, h).unwrap();
        total.steps += s.steps;
        total.iterations += s.iterations;
        total.factorisations += s.factorisations;
        if sim.time() >= 5.0 - 1e-9 {
            let e = sim.kinetic_energy() + sim.strain_energy();
            let e0 = *e0.get_or_insert(e);
            drift = drift.max((e - e0).abs() / e0);
        }
    }
    (drift, total)
}

/// Modified Newton, per step (the default) and across steps, conserves S2's energy as well as
/// exact Newton, at the published h = 0.1 and at h = 0.01, and factorises less.
#[test]
fn s2_energy_with_modified_newton_is_as_constant_as_with_exact_newton() {
    assert_eq!(SolverSettings::default().tangent, TangentUpdate::PerStep);
    for (h, t_end) in [(0.1, 30.0), (0.01, 8.0)] {
        let (exact, se) = s2_energy_drift(TangentUpdate::EveryIteration, h, t_end);
        assert_eq!(se.factorisations, se.iterations);
        for tangent in [TangentUpdate::PerStep, TangentUpdate::AcrossSteps] {
            let (modified, sm) = s2_energy_drift(tangent, h, t_end);
            println!(
                "S2 h = {h}: energy drift after the loads, exact Newton {exact:.2e} ({} iterations, {} factorisations), \
                 {tangent:?} {modified:.2e} ({} iterations, {} factorisations)",
                se.iterations, se.factorisations, sm.iterations, sm.factorisations
            );
            assert!(sm.factorisations < se.factorisations, "{sm:?} vs {se:?}");
            assert!(sm.factorisations < sm.iterations, "{sm:?}");
            // the same level: within a factor 2 of exact Newton's drift, or below 1e-13 (round-off
            // of ~3000 steps' energies)
            assert!(modified <= (2.0 * exact).max(1e-13), "{tangent:?} drift {modified:e}, exact Newton {exact:e}");
        }
    }
}

/// S3 (the default scene) along 60 steps: modified Newton lands on exact Newton's tip to the
/// Newton error, and factorises fewer tangents.
#[test]
fn s3_modified_newton_follows_exact_newton() {
    let run = |tangent| {
        let model = BeamModel::build(&scenes::s3(8, 2, NodePlacement::Equispaced)).unwrap();
        let tip = model.last_node();
        let mut sim = Simulation::new(model, SolverSettings { tangent, ..Default::default() }).unwrap();
        let id = sim.add_point_load(tip, false);
        sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
        let s = sim.advance(0.06, 1e-3).unwrap();
        (sim.node_position(tip), s)
    };
    let (a, sa) = run(TangentUpdate::EveryIteration);
    let (b, sb) = run(TangentUpdate::PerStep);
    let d = (a - b).norm() / a.norm();
    println!("S3 60 steps: exact {sa:?}, modified {sb:?}; tip difference {d:.2e} relative");
    assert!(d < 1e-10, "{d:e}");
    assert!(sb.factorisations < sa.factorisations);
}

/// A tight iteration limit (4 per step, where S3 needs 3.4 on average with exact Newton): the
/// modified default cuts no more steps than exact Newton (its refresh rule (6.5c) and the exact
/// retry (6.5d)), and lands on the same tip to the Newton error.
#[test]
fn tight_iteration_limit_cuts_no_more_steps_than_exact_newton() {
    let run = |tangent| {
        let model = BeamModel::build(&scenes::s3(8, 2, NodePlacement::Equispaced)).unwrap();
        let tip = model.last_node();
        let settings = SolverSettings { tangent, max_iterations: 4, ..Default::default() };
        let mut sim = Simulation::new(model, settings).unwrap();
        let id = sim.add_point_load(tip, false);
        sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
        let s = sim.advance(0.03, 1e-3).unwrap();
        (sim.node_position(tip), s)
    };
    let (a, sa) = run(TangentUpdate::EveryIteration);
    let (b, sb) = run(TangentUpdate::PerStep);
    println!("S3 30 steps, at most 4 iterations: exact {sa:?}, modified {sb:?}");
    assert!(sb.halvings <= sa.halvings, "{sb:?} vs {sa:?}");
    assert!((a - b).norm() / a.norm() < 1e-9);
}

/// The largest difference of the velocities (of the angular velocities) of `a` and `b`, 6 per
/// node, over the largest velocity (angular velocity) of `b`: the increment measure of
/// docs/theory.md (6.4).
fn relative_difference(a: &[f64], b: &[f64]) -> f64 {
    let (mut d, mut m) = ([0.0f64; 2], [0.0f64; 2]);
    for i in 0..a.len() / 6 {
        for k in 0..2 {
            let r = 6 * i + 3 * k..6 * i + 3 * k + 3;
            let (x, y) = (Vec3::from_row_slice(&a[r.clone()]), Vec3::from_row_slice(&b[r]));
            d[k] = d[k].max((x - y).norm());
            m[k] = m[k].max(y.norm());
        }
    }
    (0..2).map(|k| if d[k] == 0.0 { 0.0 } else { d[k] / m[k] }).fold(0.0, f64::max)
}

/// Every step of S3 (the default scene, 8 elements of order 2, h = 1 ms, the first 40 steps
/// after the load step, where the beam rings hardest) solved from the same state by the
/// default modified Newton, by exact Newton at the default tolerance and by exact Newton at
/// tolerance 1e-13 (the reference: converged to round-off). The step's unknowns (the mean
/// velocities, (6.1a)) of the modified Newton lie as close to the reference as exact
/// Newton's: its stops (the tightened tolerance and the round-off clause of (6.5b)) accept no
/// iterate farther from the root than exact Newton's (1.6e-10 against 1.3e-9 at kappa = 1e-2).
#[test]
fn s3_modified_newton_steps_are_as_converged_as_exact_newton_steps() {
    let h = 1e-3;
    let sim = |tangent, tolerance| {
        let model = BeamModel::build(&scenes::s3(8, 2, NodePlacement::Equispaced)).unwrap();
        let tip = model.last_node();
        let mut sim = Simulation::new(model, SolverSettings { tangent, tolerance, ..Default::default() }).unwrap();
        let id = sim.add_point_load(tip, false);
        sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
        sim
    };
    let default_tol = SolverSettings::default().tolerance;
    let mut reference = sim(TangentUpdate::EveryIteration, 1e-13);
    let mut runs = [sim(TangentUpdate::EveryIteration, default_tol), sim(TangentUpdate::PerStep, default_tol)];
    let mut worst = [0.0f64; 2];
    let mut stats = [StepStats::default(); 2];
    for _ in 0..40 {
        let start = reference.snapshot();
        for (k, run) in runs.iter_mut().enumerate() {
            run.restore(&start).unwrap();
            let s = run.advance(h, h).unwrap();
            stats[k].steps += s.steps;
            stats[k].iterations += s.iterations;
            stats[k].factorisations += s.factorisations;
        }
        reference.advance(h, h).unwrap();
        let u_ref = reference.step_predictor(h);
        for (k, run) in runs.iter().enumerate() {
            worst[k] = worst[k].max(relative_difference(&run.step_predictor(h), &u_ref));
        }
    }
    let [exact, modified] = worst;
    println!(
        "S3 40 steps from the reference states: largest Newton error of the step's unknowns, exact Newton {exact:.2e} \
         ({:?}), modified {modified:.2e} ({:?})",
        stats[0], stats[1]
    );
    assert!(stats[1].factorisations < stats[0].factorisations);
    // the same level: within a factor 2 of exact Newton's or below 1e-12 (round-off of the
    // unknowns of the steel rod, whose residual round-off is ~1e-11 relative)
    assert!(modified <= (2.0 * exact).max(1e-12), "modified {modified:e}, exact {exact:e}");
}
