//! The spatial error indicator (docs/theory.md section 11, docs/accuracy.md "Spatial error
//! indicator") against the mesh error of the free end's position measured by refinement: S3
//! static (docs/scenes.md, the default scene's rod and load), S1 and S3r dynamic. Meshes:
//! 1, 2, 4, 8 elements (per leg for S1) of order 2 and 2 elements of orders 1 to 4. The
//! references are finer meshes whose own error (from their next refinement) is far below every
//! error measured. The dynamic runs compare meshes at the same time step, and the step is small
//! enough that halving it changes no measured mesh error by more than a tenth on S1, a quarter
//! on S3r (asserted; the rod's axial and shear modes are not resolved by any practical step, and
//! the two meshes' parts of them differ).

use quatbeam::indicator::{spatial_estimate, SpatialEstimate};
use quatbeam::loads::Wrench;
use quatbeam::math::Vec3;
use quatbeam::model::{BeamModel, ModelSpec, NodeRef};
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Simulation, SolverSettings};

const MESHES: [(usize, usize); 7] = [(1, 2), (2, 2), (4, 2), (8, 2), (2, 1), (2, 3), (2, 4)];

/// The mesh, its measured error and the indicator, both relative to the length.
struct Row {
    mesh: (usize, usize),
    error: f64,
    estimate: f64,
}

/// Every pair of meshes whose errors differ by more than a factor 3 has its estimates in the
/// same order, and every estimate is within `[low, high]` times its error. (Closer pairs may
/// swap: the estimate is accurate to a factor of a few, not better; the strict ranking is
/// printed.)
fn check(name: &str, rows: &[Row], low: f64, high: f64) {
    for r in rows {
        println!(
            "{name} {} el. P{}: mesh error {:.3e}, estimate {:.3e}, estimate / error {:.2}",
            r.mesh.0,
            r.mesh.1,
            r.error,
            r.estimate,
            r.estimate / r.error
        );
    }
    let mut swapped = Vec::new();
    for a in rows {
        for b in rows {
            if a.error > b.error && a.estimate <= b.estimate {
                swapped.push((a.mesh, b.mesh));
                assert!(
                    a.error < 3.0 * b.error,
                    "{name}: {:?} has a larger error than {:?} ({:.2e} > {:.2e}) but the smaller estimate ({:.2e} <= {:.2e})",
                    a.mesh,
                    b.mesh,
                    a.error,
                    b.error,
                    a.estimate,
                    b.estimate
                );
            }
        }
        let ratio = a.estimate / a.error;
        assert!((low..=high).contains(&ratio), "{name} {:?}: estimate / error {ratio:.3} outside {low}..{high}", a.mesh);
    }
    println!("{name}: pairs ranked against their errors (larger error first): {swapped:?}");
}

/// S3 static under `scale` times its tip force: the free end and the indicator.
fn s3_static(elements: usize, order: usize, scale: f64) -> (Vec3, SpatialEstimate) {
    let model = BeamModel::build(&scenes::s3(elements, order, NodePlacement::Equispaced)).unwrap();
    let node = model.last_node();
    let mut sim = Simulation::new(model, SolverSettings { tolerance: 1e-12, ..Default::default() }).unwrap();
    let id = sim.add_point_load(node, false);
    sim.set_load(id, Vec3::from(scenes::S3_FORCE) * scale, Vec3::zeros());
    sim.solve_static(1.0, 10).unwrap();
    let s = spatial_estimate(sim.model(), sim.state(), sim.loads(), sim.line_loads()).unwrap();
    assert_eq!(s.free_end, node);
    (sim.node_position(node), s)
}

/// Where the stresses are exact, the chord part (11.6) is the whole mesh error: S3 static at a
/// tenth of its force (nearly linear: reduced integration reproduces the linear moment), order 2.
#[test]
fn s3_static_chord_part_is_the_error_where_the_stresses_are_exact() {
    let (reference, _) = s3_static(32, 4, 0.1);
    for n in [1, 2, 4, 8] {
        let (r, s) = s3_static(n, 2, 0.1);
        let e = (r - reference).norm();
        println!(
            "S3 static x 0.1, {n} el. P2: error {e:.3e}, chord part {:.3}, stress part {:.1e} of it",
            s.chord_part / e,
            s.stress_part / e
        );
        assert!((s.chord_part / e - 1.0).abs() < 0.02 && s.stress_part < 0.01 * e);
    }
}

#[test]
fn s3_static_indicator_ranks_the_meshes_within_10x() {
    let (reference, _) = s3_static(32, 4, 1.0);
    let (finer, _) = s3_static(64, 4, 1.0);
    let own = (reference - finer).norm();
    let rows: Vec<Row> = MESHES
        .iter()
        .map(|&(n, p)| {
            let (r, s) = s3_static(n, p, 1.0);
            Row { mesh: (n, p), error: (r - reference).norm(), estimate: s.estimate }
        })
        .collect();
    println!("S3 static: reference 32 el. P4, own error {own:.1e}");
    assert!(rows.iter().all(|r| own < 0.01 * r.error));
    check("S3 static", &rows, 0.1, 10.0);
}

/// S3 static under a uniform line load (global, 100 N/m along -z and 25 N/m along y) instead
/// of the tip force: the line loads' part of (11.1). Orders 2 and 3 within 10x, order 2 ranked
/// over 1 to 8 elements (across orders it is not: 2 el. P3 is under, 8 el. P2 over, errors 11x
/// apart); order 1 is over-estimated (measured 68x to 274x; docs/accuracy.md), never under.
#[test]
fn s3_static_line_load_indicator_ranks_the_meshes_within_10x() {
    let solve = |elements: usize, order: usize| {
        let model = BeamModel::build(&scenes::s3(elements, order, NodePlacement::Equispaced)).unwrap();
        let node = model.last_node();
        let mut sim = Simulation::new(model, SolverSettings { tolerance: 1e-12, ..Default::default() }).unwrap();
        let id = sim.add_line_load(None, &[0.0, 1.0], false).unwrap();
        let q = Wrench::new(Vec3::new(0.0, 25.0, -100.0), Vec3::zeros());
        sim.set_line_load(id, &[q, q]);
        sim.solve_static(1.0, 10).unwrap();
        let s = spatial_estimate(sim.model(), sim.state(), sim.loads(), sim.line_loads()).unwrap();
        (sim.node_position(node), s.estimate)
    };
    let (reference, _) = solve(32, 4);
    let row = |&(n, p): &(usize, usize)| {
        let (r, estimate) = solve(n, p);
        Row { mesh: (n, p), error: (r - reference).norm(), estimate }
    };
    let rows: Vec<Row> = [(1, 2), (2, 2), (4, 2), (8, 2)].iter().map(row).collect();
    check("S3 static, line load", &rows, 0.1, 10.0);
    let p3 = row(&(2, 3));
    assert!((0.1..=10.0).contains(&(p3.estimate / p3.error)), "2 el. P3: {:.2e} for {:.2e}", p3.estimate, p3.error);
    let order1: Vec<Row> = [(1, 1), (2, 1), (4, 1), (8, 1)].iter().map(row).collect();
    check("S3 static, line load, order 1", &order1, 10.0, 1000.0);
}

/// A dynamic scene: its model for a mesh, the loaded node, the load at time t, the
/// communication step and the horizon.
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

fn run(case: &Case, (elements, order): (usize, usize), h: f64) -> Run {
    let model = BeamModel::build(&(case.spec)(elements, order)).unwrap();
    let length = model.total_length();
    let node = model.last_node();
    let loaded = (case.loaded)(&model);
    let mut sim = Simulation::new(model, SolverSettings { tolerance: 1e-11, ..Default::default() }).unwrap();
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
        estimate.push(spatial_estimate(sim.model(), sim.state(), sim.loads(), sim.line_loads()).unwrap().estimate);
    }
    Run { trace, estimate, length }
}

/// Max over the communication points of the distance between two runs' free ends, over L.
fn error(a: &Run, b: &Run) -> f64 {
    a.trace.iter().zip(&b.trace).map(|(x, y)| (x - y).norm()).fold(0.0, f64::max) / a.length
}

/// The rows of a dynamic case at step `h`: error = max over time against the reference at the
/// same step, estimate = max over time of the indicator. Checks the reference's own error and
/// that halving the step changes the measured errors (of the meshes `time_checked`) by less
/// than `settled` of them.
fn dynamic(
    case: &Case,
    h: f64,
    reference: (usize, usize),
    meshes: &[(usize, usize)],
    time_checked: &[(usize, usize)],
    settled: f64,
) -> Vec<Row> {
    let fine = run(case, reference, h);
    let own = error(&fine, &run(case, (reference.0 * 2, reference.1), h));
    println!("{}: reference {} el. P{} at h = {h}, own error {own:.1e}", case.name, reference.0, reference.1);
    let fine_half = (!time_checked.is_empty()).then(|| run(case, reference, h / 2.0));
    meshes
        .iter()
        .map(|&mesh| {
            let r = run(case, mesh, h);
            let e = error(&r, &fine);
            assert!(own < 0.1 * e, "{}: the reference's own error {own:.1e} is not far below {e:.2e}", case.name);
            if time_checked.contains(&mesh) {
                let e2 = error(&run(case, mesh, h / 2.0), fine_half.as_ref().unwrap());
                println!("{} {mesh:?}: mesh error {e:.3e} at h, {e2:.3e} at h / 2", case.name);
                assert!((e2 - e).abs() < settled * e, "{} {mesh:?}: the time step changes the mesh error", case.name);
            }
            Row { mesh, error: e, estimate: r.estimate.iter().copied().fold(0.0, f64::max) }
        })
        .collect()
}

#[test]
fn s1_indicator_ranks_the_meshes_within_10x() {
    let rows = dynamic(&s1(), 0.01, (8, 4), &MESHES, &MESHES, 0.1);
    check("S1", &rows, 0.1, 10.0);
}

#[test]
fn s3r_indicator_ranks_the_meshes_but_underestimates_the_phase_error() {
    // without 2 el. P4: its mesh error (about 1e-6) is not separable from the step's (it
    // changes by 60 % from h = 2e-4 to 1e-4 and by 40 % again to 5e-5)
    let rows = dynamic(&s3r(), 1e-4, (8, 4), &MESHES[..6], &[(8, 2), (2, 3)], 0.25);
    // measured 0.07 to 0.11: the dynamic mesh error of S3r is the phase error of the bending
    // modes whose frequencies the mesh misplaces, up to 66 times the static error of the same
    // mesh, which an estimate of the instantaneous configuration does not see (docs/accuracy.md)
    check("S3r", &rows, 0.05, 10.0);
}
