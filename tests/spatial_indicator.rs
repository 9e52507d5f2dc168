//! The spatial error indicator (docs/theory.md section 11, docs/accuracy.md "Spatial error
//! indicator") against the mesh error measured by refinement on S1 and S3r (docs/scenes.md).

use quatbeam::indicator::spatial_estimate;
use quatbeam::math::Vec3;
use quatbeam::model::{BeamModel, ModelSpec, NodeRef};
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Simulation, SolverSettings};

/// A scene of the test: its model for a mesh, the loaded node, the load at time t, the
/// communication step, the horizon and the internal step.
struct Case {
    name: &'static str,
    spec: fn(usize, usize) -> ModelSpec,
    loaded: fn(&BeamModel) -> usize,
    force: fn(f64) -> Vec3,
    comm: f64,
    horizon: f64,
}

fn s1() -> Case {
    Case {
        name: "S1",
        spec: |n, p| scenes::s1(n, p, NodePlacement::Equispaced),
        loaded: |m| m.node(NodeRef::SegmentEnd(0)).unwrap(),
        force: |t| Vec3::new(0.0, 0.0, scenes::s1_force(t).0),
        comm: 0.1,
        horizon: 4.0,
    }
}

fn s3r() -> Case {
    Case {
        name: "S3r",
        spec: |n, p| scenes::s3(n, p, NodePlacement::Equispaced),
        loaded: |m| m.last_node(),
        force: |t| Vec3::from(scenes::S3_FORCE) * scenes::s3r_ramp(t).0,
        comm: 0.01,
        horizon: 0.2,
    }
}

/// The free end's position and the indicator at every communication point.
struct Run {
    trace: Vec<Vec3>,
    estimate: Vec<f64>,
    length: f64,
}

fn run(case: &Case, elements: usize, order: usize, h: f64) -> Run {
    let model = BeamModel::build(&(case.spec)(elements, order)).unwrap();
    let length = model.total_length();
    let node = model.last_node();
    let loaded = (case.loaded)(&model);
    let settings = SolverSettings { tolerance: 1e-11, ..Default::default() };
    let mut sim = Simulation::new(model, settings).unwrap();
    let id = sim.add_point_load(loaded, false);
    let n = (case.horizon / case.comm).round() as usize;
    let (mut trace, mut estimate) = (Vec::new(), Vec::new());
    for k in 0..n {
        let t = k as f64 * case.comm;
        let (a, b) = ((case.force)(t), (case.force)(t + case.comm));
        sim.set_load(id, a, Vec3::zeros());
        sim.set_load_rate(id, (b - a) / case.comm, Vec3::zeros());
        sim.advance(case.comm, h).unwrap_or_else(|e| panic!("{} at t = {t}: {e}", case.name));
        trace.push(sim.node_position(node));
        let s = spatial_estimate(sim.model(), sim.state(), sim.loads(), sim.line_loads()).unwrap();
        estimate.push(s.estimate);
    }
    Run { trace, estimate, length }
}

fn error(a: &Run, b: &Run) -> f64 {
    a.trace.iter().zip(&b.trace).map(|(x, y)| (x - y).norm()).fold(0.0, f64::max) / a.length
}

fn peak(r: &Run) -> f64 {
    r.estimate.iter().copied().fold(0.0, f64::max)
}

fn study(case: Case, h: f64, reference: (usize, usize), meshes: &[(usize, usize)]) {
    let fine = run(&case, reference.0, reference.1, h);
    let finer = run(&case, reference.0 * 2, reference.1, h);
    println!("{}: reference {reference:?} own error {:.2e}, its estimate {:.2e}", case.name, error(&fine, &finer), peak(&fine));
    for &(n, p) in meshes {
        let r = run(&case, n, p, h);
        let r2 = run(&case, n, p, h / 2.0);
        let ref2 = run(&case, reference.0, reference.1, h / 2.0);
        let e = error(&r, &fine);
        let e2 = error(&r2, &ref2);
        println!(
            "{} {n} el. P{p}: mesh error {e:.3e} (at h/2 {e2:.3e}), estimate {:.3e} (at h/2 {:.3e}), ratio {:.2}",
            case.name,
            peak(&r),
            peak(&r2),
            peak(&r) / e
        );
    }
}

#[test]
fn s1_indicator_against_the_measured_mesh_error() {
    study(s1(), 0.02, (8, 4), &[(1, 2), (2, 2), (4, 2), (8, 2), (2, 1), (2, 3), (2, 4)]);
}

#[test]
fn s3r_indicator_against_the_measured_mesh_error() {
    study(s3r(), 2e-4, (8, 4), &[(1, 2), (2, 2), (4, 2), (8, 2), (2, 1), (2, 3), (2, 4)]);
}

#[test]
fn explore_static() {
    for (n, p) in [(1, 2), (2, 2), (4, 2), (8, 2), (1, 1), (2, 1), (4, 1), (8, 1), (2, 3), (2, 4), (1, 3), (1, 4), (32, 4)] {
        let model = BeamModel::build(&scenes::s3(n, p, NodePlacement::Equispaced)).unwrap();
        let node = model.last_node();
        let mut sim = Simulation::new(model, SolverSettings { tolerance: 1e-12, ..Default::default() }).unwrap();
        let id = sim.add_point_load(node, false);
        sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
        sim.solve_static(1.0, 10).unwrap();
        let s = spatial_estimate(sim.model(), sim.state(), sim.loads(), sim.line_loads()).unwrap();
        println!("static {n} {p}: tip {:?} est {:.3e} E {:.3e} U {:.3e} D {:.3e}", sim.node_position(node), s.estimate, s.error_energy, s.strain_energy, s.displacement);
    }
}
