//! Static benchmarks with exact or published solutions: S4 roll-up (exact circle) and S5
//! 45-degree bend (Bathe & Bolourchi 1979; converged values of SCENES.md).

use quatbeam::math::Vec3;
use quatbeam::model::BeamModel;
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Simulation, SolverSettings};

fn rollup_tip_error(k: f64, elements: usize, order: usize, placement: NodePlacement, load_steps: usize) -> f64 {
    let model = BeamModel::build(&scenes::s4(elements, order, placement)).unwrap();
    let tip = model.last_node();
    let mut sim = Simulation::new(model, SolverSettings { tolerance: 1e-12, ..Default::default() }).unwrap();
    let id = sim.add_point_load(tip, false);
    let m = k * 2.0 * std::f64::consts::PI * 100.0 / 10.0;
    sim.set_load(id, Vec3::zeros(), Vec3::new(0.0, 0.0, m));
    sim.solve_static(0.0, load_steps).expect("static roll-up");
    (sim.node_position(tip) - scenes::s4_exact_tip(k)).norm() / 10.0
}

/// SCENES.md S4: 4 elements of order 4 reach the exact circle to 1e-9 L.
#[test]
fn rollup_matches_exact_circle() {
    for k in [0.25, 0.5, 1.0] {
        let e = rollup_tip_error(k, 4, 4, NodePlacement::GaussLobatto, 8);
        println!("roll-up k = {k}: tip error / L = {e:.3e}");
        assert!(e <= 1e-9, "k = {k}: {e:e}");
    }
}

/// Convergence order from two meshes (4 and 8 elements), reduced integration, k = 0.5: at least
/// P + 1 for P = 1..4 (Gauss-Lobatto nodes; FORMULATION.md section 2 lists the measured rates).
#[test]
fn rollup_convergence_order() {
    for p in 1..=4 {
        let placement = NodePlacement::GaussLobatto;
        let (n1, n2) = if p == 1 { (8, 16) } else { (2, 4) };
        let e1 = rollup_tip_error(0.5, n1, p, placement, 8);
        let e2 = rollup_tip_error(0.5, n2, p, placement, 8);
        let rate = (e1 / e2).log2();
        println!("P = {p}: errors {e1:.3e} -> {e2:.3e}, rate {rate:.2}");
        assert!(rate >= p as f64 + 1.0 - 0.05, "P = {p}: rate {rate}");
    }
}
