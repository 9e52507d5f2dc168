//! The node-block banded LU (`LinearSolverKind::BlockBanded`) on the real Newton tangents of
//! S3 (clamped cantilever), S1 (right-angle kink, clamped root) and S2 (free-free, no clamped
//! node) at several states along a run, against the scalar banded LU and a dense LU (nalgebra).
//!
//! Oracle: the dense LU of the same matrix (nalgebra, partial pivoting) and the residual of the
//! solve, `||A x - b||_inf <= 1e-12 ||A||_inf ||x||_inf`. The tangents are well conditioned
//! enough here (no fallback expected); the fallback itself is tested in `src/linsolve.rs`.

use nalgebra::{DMatrix, DVector};
use quatbeam::linsolve::{LinearSolver, LinearSolverKind, SparsityPattern};
use quatbeam::math::Vec3;
use quatbeam::model::{BeamModel, NodeRef};
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Simulation, SolverSettings};

/// The Newton pattern exactly as `Simulation::new` builds it; also the free-dof numbering.
fn newton_pattern(model: &BeamModel) -> (SparsityPattern, Vec<Option<usize>>) {
    quatbeam::assembly::newton_pattern(model).expect("pattern")
}

/// Factor + solve the free-dof tangent of `sim`'s next step (h, predictor) with every kind and
/// check them against the dense solve. Returns the worst block-vs-dense relative difference.
fn check_state(sim: &mut Simulation, h: f64, solvers: &mut [LinearSolver], dof: &[Option<usize>], what: &str) -> f64 {
    let u = sim.step_predictor(h);
    let (res, jac) = sim.step_jacobian(h, &u, false);
    let pattern = solvers[0].pattern().clone();
    let n = pattern.n();
    let mut free = vec![usize::MAX; n];
    for (i, d) in dof.iter().enumerate() {
        if let Some(d) = d {
            for k in 0..6 {
                free[d + k] = 6 * i + k;
            }
        }
    }
    let mut a = DMatrix::zeros(n, n);
    for (r, &fr) in free.iter().enumerate() {
        for (c, &fc) in free.iter().enumerate() {
            a[(r, c)] = jac[(fr, fc)];
        }
    }
    // every nonzero of the free tangent is in the pattern
    for r in 0..n {
        for c in 0..n {
            if a[(r, c)] != 0.0 {
                assert!(pattern.index_of(r, c).is_some(), "{what}: ({r}, {c}) outside the pattern");
            }
        }
    }
    let vals: Vec<f64> = (0..n)
        .flat_map(|c| (pattern.col_ptr()[c]..pattern.col_ptr()[c + 1]).map(move |k| (k, c)))
        .map(|(k, c)| a[(pattern.row_idx()[k], c)])
        .collect();
    let mut b: Vec<f64> = free.iter().map(|&f| -res[f]).collect();
    if b.iter().all(|&v| v == 0.0) {
        // at rest with no load the Newton residual is zero: use a fixed generic rhs instead
        b = (0..n).map(|i| (1.0 + i as f64).sin()).collect();
    }
    let bv = DVector::from_column_slice(&b);
    let x_ref = a.clone().lu().solve(&bv).expect("dense solve");
    let anorm = a.row_iter().map(|r| r.iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max);
    let mut xs: Vec<Vec<f64>> = Vec::new();
    for s in solvers.iter_mut() {
        s.values_mut().copy_from_slice(&vals);
        s.factor().unwrap_or_else(|e| panic!("{what} {:?}: {e}", s.kind()));
        let mut x = b.clone();
        s.solve_in_place(&mut x).expect("solve");
        let xv = DVector::from_column_slice(&x);
        let rel_res = (&a * &xv - &bv).amax() / (anorm * xv.amax());
        assert!(rel_res <= 1e-12, "{what} {:?}: relative residual {rel_res:e}", s.kind());
        xs.push(x);
    }
    // a copy of the matrix in the block solver's own layout (node blocks, as Newton assembles
    // it) writes back the CSC values and factorises again to the same factors, bit for bit
    let mut held = LinearSolver::new(pattern.clone(), LinearSolverKind::BlockBanded).expect("solver");
    held.values_mut().copy_from_slice(&vals);
    held.blocks_mut().expect("blocks").expect("a block solver");
    let mut copy = held.new_matrix_copy();
    held.copy_matrix(&mut copy);
    assert_eq!(held.copy_to_csc(&copy), vals, "{what}: the block copy in CSC order");
    let mut again = LinearSolver::new(pattern.clone(), LinearSolverKind::BlockBanded).expect("solver");
    again.refactor_from_copy(&copy).expect("refactor from the copy");
    let mut x = b.clone();
    again.solve_in_place(&mut x).expect("solve");
    assert_eq!(x, xs[0], "{what}: the refactorised copy solves as the original, bit for bit");
    let scale = x_ref.amax();
    let diff = |x: &[f64]| x.iter().zip(x_ref.iter()).fold(0.0f64, |m, (p, q)| m.max((p - q).abs())) / scale;
    let (d_block, d_band) = (diff(&xs[0]), diff(&xs[1]));
    // forward error bound of a backward-stable solve: ~ n eps kappa (both solutions carry one)
    let ainv = a.clone().try_inverse().expect("inverse");
    let kappa = anorm * ainv.row_iter().map(|r| r.iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max);
    let tol = 2.0 * n as f64 * f64::EPSILON * kappa;
    println!(
        "{what}: n {n}, kappa_inf {kappa:.2e}, |x_block - x_dense| {d_block:.2e}, |x_banded - x_dense| {d_band:.2e} (relative), bound {tol:.1e}"
    );
    assert!(d_block <= tol, "{what}: block solution off by {d_block:e} > {tol:e}");
    d_block
}

fn run_scene(mut sim: Simulation, h: f64, steps: usize, every: usize, name: &str, mut load: impl FnMut(&mut Simulation, f64)) {
    let (pattern, dof) = newton_pattern(sim.model());
    assert_eq!(LinearSolverKind::Auto.resolve(&pattern), LinearSolverKind::BlockBanded, "{name}");
    let mut solvers: Vec<LinearSolver> = [LinearSolverKind::BlockBanded, LinearSolverKind::Banded, LinearSolverKind::SparseLu]
        .into_iter()
        .map(|k| LinearSolver::new(pattern.clone(), k).expect("solver"))
        .collect();
    let mut t = 0.0;
    for k in 0..steps {
        if k % every == 0 {
            check_state(&mut sim, h, &mut solvers, &dof, &format!("{name} step {k}"));
        }
        load(&mut sim, t + h);
        sim.advance(h, h).unwrap_or_else(|e| panic!("{name} step {k}: {e}"));
        t += h;
    }
    assert_eq!(solvers[0].block_fallbacks(), 0, "{name}: block LU fell back on a real tangent");
}

#[test]
fn s3_tangents() {
    for (elements, order) in [(8, 2), (8, 4), (32, 2), (3, 1)] {
        let model = BeamModel::build(&scenes::s3(elements, order, NodePlacement::Equispaced)).expect("S3");
        let tip = model.last_node();
        let mut sim = Simulation::new(model, SolverSettings::default()).expect("sim");
        let id = sim.add_point_load(tip, false);
        sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
        sim.initialize().expect("init");
        run_scene(sim, 1e-3, 60, 15, &format!("S3 {elements} el P{order}"), |_, _| {});
    }
}

#[test]
fn s1_tangents() {
    for (epl, order) in [(4, 2), (5, 3)] {
        let model = BeamModel::build(&scenes::s1(epl, order, NodePlacement::Equispaced)).expect("S1");
        let elbow = model.node(NodeRef::SegmentEnd(0)).expect("elbow");
        let mut sim = Simulation::new(model, SolverSettings::default()).expect("sim");
        let id = sim.add_point_load(elbow, false);
        sim.initialize().expect("init");
        // the force ramp is sped up 10x so that the beam deforms within the steps checked
        run_scene(sim, 0.02, 40, 8, &format!("S1 {epl}+{epl} el P{order}"), |s, t| {
            let (f, _) = scenes::s1_force(10.0 * t);
            s.set_load(id, Vec3::new(0.0, 0.0, f), Vec3::zeros());
        });
    }
}

#[test]
fn s2_tangents() {
    for (elements, order) in [(5, 2), (10, 3)] {
        let model = BeamModel::build(&scenes::s2(elements, order, NodePlacement::Equispaced, false)).expect("S2");
        let mut sim = Simulation::new(model, SolverSettings::default()).expect("sim");
        let id = sim.add_point_load(0, false);
        sim.initialize().expect("init");
        run_scene(sim, 0.01, 80, 16, &format!("S2 {elements} el P{order}"), |s, t| {
            let (p, _) = scenes::s2_p(t);
            s.set_load(id, Vec3::new(p / 10.0, 0.0, 0.0), Vec3::new(0.0, p, p / 2.0));
        });
    }
}
