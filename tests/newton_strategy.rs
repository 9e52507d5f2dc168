//! The Newton strategy (issue 13, docs/theory.md (6.5b), (6.5c)): modified Newton, which keeps
//! the factorised tangent of a step's first iterate over its iterations, reaches the accuracy of
//! exact Newton. The oracle is the energy conservation of scheme B, which holds to the Newton
//! error: S2's energy after the loads (t >= 5 s) stays as constant as with exact Newton, while
//! the step factorises fewer tangents; and S3's steps lie as close to the root as exact Newton's.
//! An iterate of a kept tangent accepted at the plain tolerance (kappa = 1 in (6.5b), the stop
//! of the earlier `reuse_tangent`) fails the S3 test (7.7e-9 against exact Newton's 1.3e-9);
//! on S2 it drifted 700 times more than exact Newton when that was 1.3e-10 at h = 0.1, and now
//! that exact Newton's own drift there is 1.2e-8 it drifts as much, which the S2 test refuses
//! by asking a tenth of exact Newton's drift at h = 0.1 (docs/theory.md, "How kappa is chosen").

use quatbeam::math::Vec3;
use quatbeam::model::BeamModel;
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Simulation, SolverSettings, StepStats, TangentUpdate};
use quatbeam::state::Snapshot;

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
            // at h = 0.1 exact Newton's last iterate lies near tol (since the extrapolated start,
            // 1.2e-8) and the bound above no longer refuses the plain stop (kappa = 1 in (6.5b):
            // 1.1e-8); the kept-tangent stop keeps S2 ten times and more below it (6.2e-11 at
            // kappa = 1e-2, 8.2e-10 at 1e-1; docs/theory.md "How kappa is chosen")
            if h == 0.1 {
                assert!(modified <= 0.1 * exact, "{tangent:?} drift {modified:e}, exact Newton {exact:e}");
            }
        }
    }
}

/// S3 (the steel rod under its tip force step) with `elements` of `order`: the simulation and
/// the tip node.
fn s3(elements: usize, order: usize, settings: SolverSettings) -> (Simulation, usize) {
    let model = BeamModel::build(&scenes::s3(elements, order, NodePlacement::Equispaced)).unwrap();
    let tip = model.last_node();
    let mut sim = Simulation::new(model, settings).unwrap();
    let id = sim.add_point_load(tip, false);
    sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
    (sim, tip)
}

/// S1 (the right-angle cantilever) with `elements` of `order` per leg: the simulation, its elbow
/// load and the tip node; [`s1_force`] sets the load of a step.
fn s1(elements: usize, order: usize, settings: SolverSettings) -> (Simulation, usize, usize) {
    let model = BeamModel::build(&scenes::s1(elements, order, NodePlacement::Equispaced)).unwrap();
    let elbow = model.node(quatbeam::model::NodeRef::SegmentEnd(0)).unwrap();
    let tip = model.last_node();
    let mut sim = Simulation::new(model, settings).unwrap();
    let id = sim.add_point_load(elbow, false);
    (sim, id, tip)
}

/// S1's elbow force ramp over the step [t, t + h] on the load `id` (value and rate).
fn s1_force(sim: &mut Simulation, id: usize, t: f64, h: f64) {
    let (f0, f1) = (scenes::s1_force(t).0, scenes::s1_force(t + h).0);
    sim.set_load(id, Vec3::new(0.0, 0.0, f0), Vec3::zeros());
    sim.set_load_rate(id, Vec3::new(0.0, 0.0, (f1 - f0) / h), Vec3::zeros());
}

/// S3 (the default scene, 8 elements of order 2, h = 1 ms, 100 steps): its steps do not resolve
/// the rod's axial and shear waves (Courant number 83 over a node spacing), its nodes turn
/// by up to 0.02 rad per step, and each step takes its first increment with the factorisation
/// of the step before, turned with the nodes' frames (docs/theory.md (6.5h)): the tangent
/// refreshed where that increment lands then converges in few kept iterations, and the tip is
/// exact Newton's to the Newton error, with fewer factorisations. Measured: 538 iterations, 101
/// factorisations (785 and 136 before (6.5h), when the factorisation of a step that turned by
/// more than 0.01 rad was not handed on, nor turned where it was; exact Newton 340 and 340).
#[test]
fn s3_steps_start_from_the_last_factorisation_turned_with_the_nodes() {
    let run = |tangent| {
        let (mut sim, tip) = s3(8, 2, SolverSettings { tangent, ..Default::default() });
        let s = sim.advance(0.1, 1e-3).unwrap();
        (sim.node_position(tip), s)
    };
    let (a, sa) = run(TangentUpdate::EveryIteration);
    let (b, sb) = run(TangentUpdate::PerStep);
    let d = (a - b).norm() / a.norm();
    println!("S3 100 steps: exact {sa:?}, modified {sb:?}; tip difference {d:.2e} relative");
    assert!(d < 1e-10, "{d:e}");
    assert!(sb.iterations <= 600 && sb.factorisations <= 110, "{sb:?}");
}

/// A tight iteration limit (4 per step, where S3 needs 3.4 on average with exact Newton): the
/// modified default cuts no more steps than exact Newton (its refresh rule (6.5c) and the exact
/// retry (6.5d)), and lands on the same tip to the Newton error.
#[test]
fn tight_iteration_limit_cuts_no_more_steps_than_exact_newton() {
    let run = |tangent| {
        let (mut sim, tip) = s3(8, 2, SolverSettings { tangent, max_iterations: 4, ..Default::default() });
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
    let sim = |tangent, tolerance| s3(8, 2, SolverSettings { tangent, tolerance, ..Default::default() }).0;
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

/// One step of h of three runs of one problem: `kept` as it goes, `fresh` from its own state with
/// the kept factorisation taken out (a fresh tangent at the start), `exact` (exact Newton); the
/// iterations and factorisations of the first two added to `stats`.
fn step_kept_fresh_exact([kept, fresh, exact]: [&mut Simulation; 3], h: f64, [sk, sf]: [&mut StepStats; 2]) {
    let s = kept.advance(h, h).unwrap();
    sk.iterations += s.iterations;
    sk.factorisations += s.factorisations;
    fresh.restore(&Snapshot { tangent: None, ..fresh.snapshot() }).unwrap();
    let s = fresh.advance(h, h).unwrap();
    sf.iterations += s.iterations;
    sf.factorisations += s.factorisations;
    exact.advance(h, h).unwrap();
}

/// S3 on the report's 1e-3 cell (4 elements of order 3, h = 1.25e-4): from a fresh tangent at
/// the start a step converges with that one factorisation, but in four or five increments (its
/// kept increments contract by 1e-2 to 1e-3 towards kappa tol). Such a step is *slow* and hands
/// its factorisation to the next, which solves its first increment with it and refreshes the
/// tangent where that lands; from there the refreshed tangent's exact increment reaches the
/// tolerance, and a step that converged so quickly hands on again (docs/theory.md (6.5f)). The
/// run takes one factorisation per step and about half the iterations of the same steps started
/// fresh (each from the run's state with the kept factorisation taken out), and lands on exact
/// Newton's tip to the Newton error.
#[test]
fn slow_steps_hand_their_factorisation_on() {
    let (h, steps) = (1.25e-4, 80);
    let sim = |tangent| s3(4, 3, SolverSettings { tangent, ..Default::default() });
    let (mut chained, tip) = sim(TangentUpdate::PerStep);
    let (mut fresh, _) = sim(TangentUpdate::PerStep);
    let (mut exact, _) = sim(TangentUpdate::EveryIteration);
    let (mut sc, mut sf, mut carried) = (StepStats::default(), StepStats::default(), 0);
    for _ in 0..steps {
        step_kept_fresh_exact([&mut chained, &mut fresh, &mut exact], h, [&mut sc, &mut sf]);
        carried += usize::from(chained.snapshot().tangent.is_some());
    }
    let x = exact.node_position(tip);
    let d = |p: Vec3| (p - x).norm() / x.norm();
    let (dc, df) = (d(chained.node_position(tip)), d(fresh.node_position(tip)));
    println!(
        "S3 4 el. P3, {steps} steps of {h}: handed on {sc:?} (the factorisation carried after {carried} steps), \
         fresh starts {sf:?}; tip from exact Newton's {dc:.2e} / {df:.2e} relative"
    );
    // measured: 177 iterations and 80 factorisations handed on (the factorisation carried after
    // every step), 329 and 80 from fresh starts; tips 1.7e-13 and 1.7e-14 from exact Newton's
    assert!(sc.factorisations <= steps && carried + 2 >= steps, "{sc:?}, carried after {carried} steps");
    assert!(10 * sc.iterations <= 6 * sf.iterations, "{sc:?} against {sf:?}");
    assert!(dc < 1e-10 && df < 1e-10, "{dc:e} {df:e}");
}

/// S1 (the right-angle cantilever) on the report's 1e-4 cell (4 elements of order 4 per leg,
/// h = 0.0125) along its force ramp, 0 to 1.5 s: its steps start
/// within 1e-3 to 1e-2 of the root (measure (6.4)) and converge on the increments of their own
/// tangent, so the next step inherits the factorisation and keeps it while it contracts by 0.1
/// or better (docs/theory.md (6.5g)): a fraction of the factorisations of the same steps started
/// fresh (each from the run's state with the kept factorisation taken out: one per step, the
/// default before (6.5g)), and the tip where exact Newton puts it to the Newton error. S3 (the
/// default scene), whose steps start 0.13 to 0.8 from the root, keeps the factorisations of its
/// rough steps.
#[test]
fn smooth_steps_inherit_the_factorisation() {
    let (h, steps) = (0.0125, 120);
    let sim = |tangent| s1(4, 4, SolverSettings { tangent, ..Default::default() });
    let (mut inherited, id, tip) = sim(TangentUpdate::PerStep);
    let (mut fresh, _, _) = sim(TangentUpdate::PerStep);
    let (mut exact, _, _) = sim(TangentUpdate::EveryIteration);
    let (mut si, mut sf) = (StepStats::default(), StepStats::default());
    for k in 0..steps {
        for s in [&mut inherited, &mut fresh, &mut exact] {
            s1_force(s, id, k as f64 * h, h);
        }
        step_kept_fresh_exact([&mut inherited, &mut fresh, &mut exact], h, [&mut si, &mut sf]);
    }
    let x = exact.node_position(tip);
    let d = |p: Vec3| (p - x).norm() / x.norm();
    let (di, df) = (d(inherited.node_position(tip)), d(fresh.node_position(tip)));
    println!(
        "S1 4 el. P4 per leg, {steps} steps of {h}: inherited {si:?}, fresh starts {sf:?}; tip from exact Newton's \
         {di:.2e} / {df:.2e} relative"
    );
    // measured: 451 iterations and 43 factorisations inherited, 145 and 120 from fresh starts;
    // tips 4.3e-12 and 1.5e-15 from exact Newton's
    assert!(sf.factorisations >= steps, "{sf:?}");
    assert!(2 * si.factorisations <= steps, "{si:?}: the steps did not inherit the factorisation");
    assert!(di < 1e-10 && df < 1e-10, "{di:e} {df:e}");
    // S3: every step rough, none inherited
    let (mut sim, _) = s3(8, 2, SolverSettings::default());
    let s = sim.advance(0.06, 1e-3).unwrap();
    assert!(s.factorisations >= s.steps, "{s:?}");
}
