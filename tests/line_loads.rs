//! Distributed loads (issue 11): line forces and moments per length at stations, dead or
//! follower, against gravity (a dead line force rhoA g is gravity), linear beam theory, their
//! tangents (finite differences of the assembled step residual), and the snapshot.

use quatbeam::linsolve::LinearSolverKind;
use quatbeam::loads::Wrench;
use quatbeam::math::{quat_log, Vec3};
use quatbeam::model::{BeamModel, Discretisation, Geometry, ModelSpec, NodeRef, Section, Segment, SupportKind};
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Scheme, Simulation, Snapshot, SolverSettings};

const SECTION: Section =
    Section { ea: 1e7, ga2: 5e6, ga3: 5e6, gj: 300.0, ei2: 200.0, ei3: 400.0, rho_a: 2.0, rho_j: [0.02, 0.01, 0.01] };

fn cantilever(gravity: [f64; 3], elements: usize, order: usize) -> ModelSpec {
    ModelSpec {
        geometry: Geometry {
            origin: [0.0; 3],
            initial_frame: [1.0, 0.0, 0.0, 0.0],
            segments: vec![Segment::straight(1.5, elements, SECTION), Segment::straight(1.0, elements, SECTION)],
        },
        discretisation: Discretisation { order, placement: NodePlacement::GaussLobatto, quadrature_points: None },
        supports: vec![(NodeRef::Start, SupportKind::Clamped)],
        gravity,
        damping: 0.0,
    }
}

/// A dead line force of rhoA g over the whole beam is gravity: the same states to round-off, in
/// statics and in both schemes, whether given over the whole beam or per segment.
#[test]
fn dead_line_force_equals_gravity() {
    let g = Vec3::new(0.3, -2.0, -9.81);
    let q = g * SECTION.rho_a;
    for scheme in [None, Some(Scheme::Midpoint), Some(Scheme::BetaGamma { beta: 0.6, gamma: 0.6 })] {
        let run = |with_gravity: bool, per_segment: bool| {
            let spec = cantilever(if with_gravity { g.into() } else { [0.0; 3] }, 3, 3);
            let settings = SolverSettings { scheme: scheme.unwrap_or(Scheme::Midpoint), tolerance: 1e-12, ..Default::default() };
            let mut sim = Simulation::new(BeamModel::build(&spec).unwrap(), settings).unwrap();
            if !with_gravity {
                let value = Wrench::new(q, Vec3::zeros());
                if per_segment {
                    for s in 0..2 {
                        let id = sim.add_line_load(Some(s), &[0.0, 0.5, 1.0], false).unwrap();
                        sim.set_line_load(id, &[value; 3]);
                    }
                } else {
                    let id = sim.add_line_load(None, &[0.0, 1.0], false).unwrap();
                    sim.set_line_load(id, &[value; 2]);
                }
            }
            match scheme {
                None => {
                    sim.solve_static(0.0, 2).unwrap();
                }
                Some(_) => {
                    sim.advance(0.05, 0.005).unwrap();
                }
            }
            sim.nodes().iter().map(|n| n.r).collect::<Vec<_>>()
        };
        let a = run(true, false);
        let scale = a.iter().map(|r| r.norm()).fold(0.0, f64::max);
        for per_segment in [false, true] {
            let b = run(false, per_segment);
            let d = a.iter().zip(&b).map(|(x, y)| (x - y).norm()).fold(0.0, f64::max);
            assert!(d <= 1e-12 * scale, "{scheme:?} per segment {per_segment}: {d:e}");
        }
    }
}

/// Linear theory of a cantilever (length L, EI3 about axis 3) under a uniform dead line moment
/// m per length about axis 3 and, separately, a linearly varying line force q(x) = q1 x / L
/// along axis 2: tip rotation m L^2 / (2 EI) and deflection m L^3 / (3 EI); tip deflection
/// 11 q1 L^4 / (120 EI) (plus the shear part q1 L^2 / (3 GA)). Small loads, to 1e-5 relative.
#[test]
fn line_loads_match_linear_theory() {
    let l: f64 = 2.5;
    let ei = SECTION.ei3;
    let ga = SECTION.ga2;
    for (moment, q1) in [(1e-3f64, 0.0f64), (0.0, 1e-3)] {
        let model = BeamModel::build(&cantilever([0.0; 3], 4, 4)).unwrap();
        let tip = model.last_node();
        let mut sim = Simulation::new(model, SolverSettings { tolerance: 1e-12, ..Default::default() }).unwrap();
        let id = sim.add_line_load(None, &[0.0, 1.0], false).unwrap();
        let m = Vec3::new(0.0, 0.0, moment);
        sim.set_line_load(id, &[Wrench::new(Vec3::zeros(), m), Wrench::new(Vec3::new(0.0, q1, 0.0), m)]);
        sim.solve_static(0.0, 1).unwrap();
        let u = sim.node_position(tip).y;
        let theta = quat_log(&sim.node_orientation(tip)).z;
        if moment != 0.0 {
            let (u0, t0) = (moment * l.powi(3) / (3.0 * ei), moment * l * l / (2.0 * ei));
            println!("line moment: tip deflection {u:.6e} (theory {u0:.6e}), rotation {theta:.6e} (theory {t0:.6e})");
            assert!((u - u0).abs() <= 1e-5 * u0 && (theta - t0).abs() <= 1e-5 * t0);
        } else {
            let u0 = 11.0 * q1 * l.powi(4) / (120.0 * ei) + q1 * l * l / (3.0 * ga);
            println!("linear line force: tip deflection {u:.6e} (theory {u0:.6e})");
            assert!((u - u0).abs() <= 1e-5 * u0);
        }
    }
}

/// The assembled step tangent with dead and follower line forces and moments equals central
/// differences of the step residual (midpoint, scheme A, static step), at unknowns with a
/// rotation of about 0.5 rad per step.
#[test]
fn line_load_tangents_match_differences() {
    for (scheme, static_step) in
        [(Scheme::Midpoint, false), (Scheme::BetaGamma { beta: 0.6, gamma: 0.55 }, false), (Scheme::Midpoint, true)]
    {
        let model = BeamModel::build(&cantilever([0.0, 0.0, -9.81], 2, 3)).unwrap();
        let mut sim = Simulation::new(model, SolverSettings { scheme, ..Default::default() }).unwrap();
        let w = |f: [f64; 3], m: [f64; 3]| Wrench::new(Vec3::from(f), Vec3::from(m));
        let dead = sim.add_line_load(None, &[0.0, 0.3, 1.0], false).unwrap();
        sim.set_line_load(
            dead,
            &[w([1.0, -2.0, 3.0], [0.5, 0.2, -0.4]), w([0.0, 4.0, 1.0], [1.0, -1.0, 0.0]), w([-2.0, 1.0, 0.5], [0.1, 0.3, 0.7])],
        );
        sim.set_line_load_rate(dead, &[w([3.0, 0.0, 1.0], [0.0, 2.0, 0.0]); 3]);
        let follower = sim.add_line_load(Some(1), &[0.0, 1.0], true).unwrap();
        sim.set_line_load(follower, &[w([2.0, 5.0, -3.0], [0.3, -0.6, 0.9]), w([-1.0, 2.0, 4.0], [0.0, 0.4, -0.2])]);
        sim.advance(0.1, 0.01).unwrap();
        let h = if static_step { 1.0 } else { 0.05 };
        let nn = sim.nodes().len();
        let mut u = sim.step_predictor(h);
        for i in 1..nn {
            let k = i as f64;
            for c in 0..3 {
                u[6 * i + 3 + c] += [0.5, -0.3, 0.4][c] / h * (1.0 + 0.1 * k.sin());
                u[6 * i + c] += 0.01 * (k * (c as f64 + 1.0)).cos();
            }
        }
        let (_, jac) = sim.step_jacobian(h, &u, static_step);
        let jmax = jac.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let mut err = 0.0f64;
        for j in 6..6 * nn {
            let eps = 1e-6 * (1.0 + u[j].abs());
            let (mut up, mut um) = (u.clone(), u.clone());
            up[j] += eps;
            um[j] -= eps;
            let (rp, _) = sim.step_jacobian(h, &up, static_step);
            let (rm, _) = sim.step_jacobian(h, &um, static_step);
            for i in 6..6 * nn {
                err = err.max(((rp[i] - rm[i]) / (2.0 * eps) - jac[(i, j)]).abs());
            }
        }
        println!("{scheme:?} static {static_step}: tangent error / |J|max = {:.2e}", err / jmax);
        assert!(err <= 1e-7 * jmax, "{scheme:?} static {static_step}: {:e}", err / jmax);
    }
}

/// The tangent assembled into the node-block LU's blocks equals, bit for bit, the one assembled
/// row-major and scattered into the sparse LU's CSC values, when an element mixes points with a
/// line load (the general kernel, added after the plain points) and points without one (the plain
/// kernel; last or first in the element): the block path's sums are the scatter's.
#[test]
fn mixed_line_loaded_elements_assemble_the_same_tangent_in_blocks_and_csc() {
    let w = |f: [f64; 3], m: [f64; 3]| Wrench::new(Vec3::from(f), Vec3::from(m));
    let tangent = |linear_solver: LinearSolverKind| {
        let model = BeamModel::build(&cantilever([0.0, 0.0, -9.81], 2, 3)).unwrap();
        let mut sim = Simulation::new(model, SolverSettings { linear_solver, ..Default::default() }).unwrap();
        // a dead moment on the first 0.5 m only (element 0: points 1 and 2 loaded, 3 not) and a
        // follower force from 1.25 m on (element 1: points 1 and 2 not loaded, 3 loaded)
        let dead = sim.add_line_load(None, &[0.0, 0.2, 1.0], false).unwrap();
        sim.set_line_load(dead, &[w([0.0; 3], [0.5, -2.0, 1.0]), w([0.0; 3], [0.0; 3]), w([0.0; 3], [0.0; 3])]);
        let follower = sim.add_line_load(None, &[0.0, 0.5, 1.0], true).unwrap();
        sim.set_line_load(follower, &[w([0.0; 3], [0.0; 3]), w([0.0; 3], [0.0; 3]), w([2.0, 5.0, -3.0], [0.3, -0.6, 0.9])]);
        // at the start (a run before would reach other states through the two solvers' round-off),
        // with unknowns of about 0.5 rad per step
        let h = 0.01;
        let mut u = sim.step_predictor(h);
        for i in 1..sim.nodes().len() {
            let k = i as f64;
            for c in 0..3 {
                u[6 * i + 3 + c] += [0.5, -0.3, 0.4][c] / h * (1.0 + 0.1 * k.sin());
                u[6 * i + c] += 0.01 * (k * (c as f64 + 1.0)).cos();
            }
        }
        sim.step_jacobian(h, &u, false)
    };
    let (r_blocks, j_blocks) = tangent(LinearSolverKind::BlockBanded);
    let (r_csc, j_csc) = tangent(LinearSolverKind::SparseLu);
    let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&r_blocks), bits(&r_csc), "residual");
    assert!(j_blocks.iter().any(|&x| x != 0.0));
    for (k, (a, b)) in j_blocks.iter().zip(j_csc.iter()).enumerate() {
        assert_eq!(a.to_bits(), b.to_bits(), "tangent entry {k}: {a:e} in blocks, {b:e} in CSC");
    }
}

/// Line loads are part of the snapshot: encoded, decoded and restored, the run continues bit
/// for bit; a line load placed differently is refused.
#[test]
fn line_loads_are_held_in_the_snapshot() {
    let model = BeamModel::build(&cantilever([0.0; 3], 2, 2)).unwrap();
    let mut sim = Simulation::new(model, SolverSettings::default()).unwrap();
    let id = sim.add_line_load(Some(0), &[0.0, 1.0], true).unwrap();
    sim.set_line_load(id, &[Wrench::new(Vec3::new(0.0, 1.0, 2.0), Vec3::zeros()); 2]);
    sim.set_line_load_rate(id, &[Wrench::new(Vec3::new(0.0, 5.0, 0.0), Vec3::new(1.0, 0.0, 0.0)); 2]);
    sim.advance(0.02, 0.005).unwrap();
    let snap = sim.snapshot();
    let mut bytes = Vec::new();
    snap.encode(&mut bytes);
    let decoded = Snapshot::decode(&bytes).unwrap();
    assert!(decoded == snap);
    sim.advance(0.02, 0.005).unwrap();
    let a = sim.snapshot();
    sim.restore(&decoded).unwrap();
    sim.advance(0.02, 0.005).unwrap();
    assert!(sim.snapshot() == a);
    let mut other = Simulation::new(BeamModel::build(&cantilever([0.0; 3], 2, 2)).unwrap(), SolverSettings::default()).unwrap();
    other.add_line_load(Some(1), &[0.0, 1.0], true).unwrap();
    assert!(other.restore(&decoded).is_err());
}
