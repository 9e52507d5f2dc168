//! Statics under every load kind continued in load steps (issue 11): the self-weight cantilever
//! (L = 10, EI = 100, GJ = 200, EA = GA = 1e4, rhoA = 1, g = 9.806: qL^3/EI = 98) solved in one
//! call from the unloaded state, gravity scaled by the load fraction and the increments refined
//! automatically; its tip converged in elements and order and independent of the load-step
//! count. Large deflection with coupled sections likewise.

mod sections;

use quatbeam::math::Vec3;
use quatbeam::model::{BeamModel, Discretisation, Geometry, ModelSpec, NodeRef, Section, SectionData, Segment, SupportKind};
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Simulation, SolverSettings, StepStats};

fn self_weight(elements: usize, order: usize) -> ModelSpec {
    let section =
        Section { ea: 1e4, ga2: 1e4, ga3: 1e4, gj: 200.0, ei2: 100.0, ei3: 100.0, rho_a: 1.0, rho_j: [0.02, 0.01, 0.01] };
    ModelSpec {
        geometry: Geometry {
            origin: [0.0; 3],
            initial_frame: [1.0, 0.0, 0.0, 0.0],
            segments: vec![Segment::straight(10.0, elements, section)],
        },
        discretisation: Discretisation { order, placement: NodePlacement::GaussLobatto, quadrature_points: None },
        supports: vec![(NodeRef::Start, SupportKind::Clamped)],
        gravity: [0.0, 0.0, -9.806],
        damping: 0.0,
    }
}

fn tip(spec: &ModelSpec, load_steps: usize) -> (Vec3, StepStats) {
    let model = BeamModel::build(spec).unwrap();
    let tip = model.last_node();
    let settings = SolverSettings { tolerance: 1e-12, ..Default::default() };
    let mut sim = Simulation::new(model, settings).unwrap();
    let stats = sim.solve_static(0.0, load_steps).unwrap_or_else(|e| panic!("self-weight static solve: {e}"));
    (sim.node_position(tip), stats)
}

/// One call with one load step reaches the equilibrium (the path is refined by itself: 47
/// halvings at 2 elements); the tip converges with the elements (order 2, against 16 elements
/// of order 5: 8.2e-2, 3.4e-2, 5.7e-3, 4.8e-4 at 2, 4, 8, 16 elements, rates 1.3, 2.6, 3.6:
/// pre-asymptotic at first for qL^3/EI = 98) and with the order (4 elements: 3.4e-2, 6.2e-3,
/// 4.9e-4 at orders 2, 3, 4); the equilibrium does not depend on the number of load steps.
#[test]
fn self_weight_cantilever_converges_without_help() {
    let (reference, _) = tip(&self_weight(16, 5), 4);
    println!("reference (16 el. P5): tip = {reference:?}");
    // hangs down: the tip well below and towards the root
    assert!(reference.z < -5.0 && reference.x < 8.0, "{reference:?}");
    let mut last = f64::INFINITY;
    let mut errors = Vec::new();
    for elements in [2, 4, 8, 16] {
        let (t, stats) = tip(&self_weight(elements, 2), 1);
        let e = (t - reference).norm();
        let rate = (last / e).log2();
        println!(
            "{elements:>2} el. P2: tip error {e:.3e} (rate {rate:.2}), {} increments, {} halvings",
            stats.steps, stats.halvings
        );
        assert!(stats.halvings > 0 || elements > 2, "the one-step path should have needed refinement");
        errors.push(e);
        last = e;
    }
    let mut by_order = Vec::new();
    for order in [2, 3, 4] {
        let (t, _) = tip(&self_weight(4, order), 1);
        let e = (t - reference).norm();
        println!(" 4 el. P{order}: tip error {e:.3e}");
        by_order.push(e);
    }
    println!("P2 {errors:?}, by order {by_order:?}");
    for k in 1..errors.len() {
        assert!(errors[k] < errors[k - 1] / 2.0, "P2 convergence: {errors:?}");
    }
    assert!(errors[3] < errors[2] / 8.0, "P2 asymptotic rate: {errors:?}");
    assert!(by_order[1] < by_order[0] / 4.0 && by_order[2] < by_order[1] / 4.0, "order convergence: {by_order:?}");
    // independent of the load-step count
    let (a, _) = tip(&self_weight(8, 3), 1);
    let (b, _) = tip(&self_weight(8, 3), 7);
    let (c, _) = tip(&self_weight(8, 3), 40);
    println!("8 el. P3 with 1, 7, 40 load steps: {a:?} {b:?} {c:?}");
    assert!((a - b).norm() <= 1e-9 * a.norm() && (a - c).norm() <= 1e-9 * a.norm());
}

/// A large deflection of a cantilever with coupled 6x6 stations (twist included, stations on
/// element boundaries) under a dead tip force and gravity: the tip converges in elements and
/// order and does not depend on the load-step count.
#[test]
fn coupled_large_deflection_converges() {
    let spec = |elements: usize, order: usize| {
        let mut rng = sections::Rng(0x0bad_cafe_1234_9876);
        let diag = [1e5, 4e4, 4e4, 150.0, 200.0, 300.0];
        let mut stations = sections::coupled_stations(&mut rng, diag, 1.5, 0.05, [0.02, 0.01, 0.01]);
        // couplings halved: correlations up to about 0.45 (with the helper's up to 0.9, nearly
        // singular matrices, the same test converges only at rate 1.4 to 1.8 in elements and
        // slowly in order: measured 4.0e-2, 1.5e-2, 4.5e-3 and 4.0e-2, 1.5e-2, 6.3e-3)
        for st in &mut stations {
            if let SectionData::Full { stiffness, .. } = &mut st.section {
                for (i, row) in stiffness.iter_mut().enumerate() {
                    for (j, v) in row.iter_mut().enumerate() {
                        if i != j {
                            *v *= 0.5;
                        }
                    }
                }
            }
        }
        let section = Section { ea: 1.0, ga2: 1.0, ga3: 1.0, gj: 1.0, ei2: 1.0, ei3: 1.0, rho_a: 0.0, rho_j: [0.0; 3] };
        ModelSpec {
            geometry: Geometry {
                origin: [0.0; 3],
                initial_frame: [1.0, 0.0, 0.0, 0.0],
                segments: vec![Segment::straight(2.0, elements, section).with_stations(stations)],
            },
            discretisation: Discretisation { order, placement: NodePlacement::GaussLobatto, quadrature_points: None },
            supports: vec![(NodeRef::Start, SupportKind::Clamped)],
            gravity: [0.0, 0.0, -9.81],
            damping: 0.0,
        }
    };
    let run = |elements: usize, order: usize, steps: usize| {
        let model = BeamModel::build(&spec(elements, order)).unwrap();
        let tip = model.last_node();
        let mut sim = Simulation::new(model, SolverSettings { tolerance: 1e-12, ..Default::default() }).unwrap();
        let id = sim.add_point_load(tip, false);
        sim.set_load(id, Vec3::new(-20.0, 60.0, -80.0), Vec3::new(10.0, 0.0, 5.0));
        sim.solve_static(0.0, steps).unwrap_or_else(|e| panic!("{elements} el. P{order}: {e}"));
        sim.node_position(tip)
    };
    let reference = run(20, 5, 2);
    let u = (reference - Vec3::new(2.0, 0.0, 0.0)).norm();
    println!("reference (20 el. P5): tip {reference:?}, displacement {u:.3}");
    assert!(u > 0.5, "not a large deflection: {u}");
    let mut errors = Vec::new();
    for elements in [5, 10, 20] {
        let e = (run(elements, 2, 1) - reference).norm();
        println!("{elements:>2} el. P2: tip error {e:.3e}");
        errors.push(e);
    }
    let mut by_order = Vec::new();
    for order in [2, 3, 4] {
        let e = (run(5, order, 1) - reference).norm();
        println!(" 5 el. P{order}: tip error {e:.3e}");
        by_order.push(e);
    }
    println!("P2 {errors:?}, by order {by_order:?}");
    assert!(errors[1] < errors[0] / 8.0 && errors[2] < errors[1] / 8.0, "{errors:?}");
    assert!(by_order[1] < by_order[0] / 20.0 && by_order[2] < by_order[1] / 20.0, "{by_order:?}");
    let (a, b) = (run(10, 3, 1), run(10, 3, 25));
    println!("10 el. P3 with 1 and 25 load steps: {a:?} {b:?}");
    assert!((a - b).norm() <= 1e-9 * a.norm());
}

/// A static solve that cannot be continued says so in load fractions (no time step in the
/// message): the self-weight cantilever in one increment without halving.
#[test]
fn failed_static_path_speaks_of_load_fractions() {
    let model = BeamModel::build(&self_weight(4, 2)).unwrap();
    let settings = SolverSettings { max_halvings: 0, ..Default::default() };
    let mut sim = Simulation::new(model, settings).unwrap();
    let e = sim.solve_static(0.0, 1).unwrap_err();
    let text = e.to_string();
    println!("{text}");
    assert!(text.contains("load increment from 0.0000 % to 100.0000 % of the loads (gravity and line loads included)"), "{text}");
    assert!(!text.contains(" h = "), "{text}");
}
