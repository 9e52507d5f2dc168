//! Newton's start in scheme B (docs/theory.md (6.1a), (6.1b)). The oracle is the step's own
//! solution: a step's unknowns are the nodes' mean velocities over it, `(v_n + v_{n+1}) / 2`
//! (and the same for the material angular velocities, (4.1)), so after each step the start it
//! was given can be measured against what it converged to.

use quatbeam::math::Vec3;
use quatbeam::model::{BeamModel, NodeRef};
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{BeamState, Simulation, SolverSettings};

/// The unknowns a scheme-B step converged to, from the states at its ends.
fn step_means(before: &BeamState, after: &BeamState) -> Vec<f64> {
    let mut u = Vec::new();
    for (a, b) in before.nodes.iter().zip(&after.nodes) {
        u.extend(((a.v + b.v) * 0.5).iter());
        u.extend(((a.omega + b.omega) * 0.5).iter());
    }
    u
}

/// The constant start (6.1a) from a state after a step of length `h`: the last step's means.
fn constant_start(s: &BeamState, h: f64) -> Vec<f64> {
    let mut u = Vec::new();
    for n in &s.nodes {
        u.extend((n.v - n.a * (0.5 * h)).iter());
        u.extend((n.omega - n.alpha * (0.5 * h)).iter());
    }
    u
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt()
}

/// S1 (4 elements per leg of order 2, h = 0.05; the elbow force rises, falls and is released):
/// the start Newton is given lies far closer to the step's solution than the constant start
/// (6.1a): 20 times closer summed over the run (measured 2026-12-17: 1.29 against 26.4, most of
/// the rest at the two breaks of the load, which no extrapolation sees coming); asked: 10.
#[test]
fn s1_starts_from_an_extrapolation_far_closer_than_the_last_steps_means() {
    let model = BeamModel::build(&scenes::s1(4, 2, NodePlacement::Equispaced)).unwrap();
    let elbow = model.node(NodeRef::SegmentEnd(0)).unwrap();
    let mut sim = Simulation::new(model, SolverSettings::default()).unwrap();
    let id = sim.add_point_load(elbow, false);
    let h = 0.05;
    let (mut extrapolated, mut constant, mut iterations) = (0.0, 0.0, 0);
    for k in 0..80 {
        let t = k as f64 * h;
        // linear over the step between its end values (exact: the breaks fall on step ends)
        let (f0, f1) = (scenes::s1_force(t).0, scenes::s1_force(t + h).0);
        sim.set_load(id, Vec3::new(0.0, 0.0, f0), Vec3::zeros());
        sim.set_load_rate(id, Vec3::new(0.0, 0.0, (f1 - f0) / h), Vec3::zeros());
        let start = sim.step_predictor(h);
        let (before, last) = (sim.state().clone(), sim.last_step_size());
        let stats = sim.advance(h, h).unwrap();
        let u = step_means(&before, sim.state());
        if k >= 4 {
            // from the fifth step on: three steps are kept and scored
            extrapolated += distance(&start, &u);
            constant += distance(&constant_start(&before, last), &u);
            iterations += stats.iterations;
        }
    }
    println!(
        "S1: summed distance of the start to the step's solution: extrapolated {extrapolated:.3e}, constant {constant:.3e}; \
         {:.2} Newton iterations per step",
        iterations as f64 / 76.0
    );
    assert!(extrapolated < constant / 10.0, "{extrapolated:e} vs {constant:e}");
}

/// S3, the default scene (8 elements of order 2, h = 1 ms, the load step): the axial waves the
/// step leaves are not resolved, no extrapolation predicts twice as well as the last step's
/// means, and the start is the constant one (6.1a) bit for bit at every step.
#[test]
fn s3_keeps_the_constant_start() {
    let model = BeamModel::build(&scenes::s3(8, 2, NodePlacement::Equispaced)).unwrap();
    let tip = model.last_node();
    let mut sim = Simulation::new(model, SolverSettings::default()).unwrap();
    let id = sim.add_point_load(tip, false);
    sim.set_load(id, Vec3::new(0.0, 30.0, -80.0), Vec3::zeros());
    let h = 1e-3;
    sim.advance(h, h).unwrap();
    for _ in 0..150 {
        let start = sim.step_predictor(h);
        // (the internal step of an advance of h from t is (t + h) - t, within an ulp of h)
        assert_eq!(start, constant_start(sim.state(), sim.last_step_size()), "at t = {}", sim.time());
        sim.advance(h, h).unwrap();
    }
}
