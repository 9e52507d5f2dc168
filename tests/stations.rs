//! Output stations (issue 11): kinematics interpolated from the element, and the internal force
//! and moment resultants of the section law at any point. Oracles: statics (the resultants at a
//! station equal the loads outboard of it), the support reaction (dynamics, at the root), the
//! nodes (a station on a node reads the node).

mod sections;

use quatbeam::math::{quat_exp, rot, Vec3};
use quatbeam::model::{BeamModel, Discretisation, Geometry, ModelSpec, NodeRef, Section, Segment, SupportKind};
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Simulation, SolverSettings};
use quatbeam::station::{locate, station, Place, StationError};
use sections::Rng;

fn section() -> Section {
    Section { ea: 2.0e4, ga2: 1.2e4, ga3: 0.9e4, gj: 60.0, ei2: 90.0, ei3: 140.0, rho_a: 1.3, rho_j: [0.03, 0.012, 0.018] }
}

/// A cantilever of two segments (straight, then coupled stations with twist and offsets; the
/// stations at 0, 0.4 and 1 fall on element boundaries for element counts divisible by 5).
fn spec(elements: usize, order: usize) -> ModelSpec {
    let mut rng = Rng(0x5151_2323_abcd_ef01);
    let diag = [2.0e4, 1.2e4, 0.9e4, 60.0, 90.0, 140.0];
    let seg1 = Segment::straight(1.0, elements, section()).with_stations(sections::coupled_stations(
        &mut rng,
        diag,
        1.3,
        0.08,
        [0.03, 0.012, 0.018],
    ));
    ModelSpec {
        geometry: Geometry {
            origin: [0.1, 0.2, -0.3],
            initial_frame: {
                let q = quat_exp(&Vec3::new(0.2, -0.1, 0.4));
                [q.w, q.i, q.j, q.k]
            },
            segments: vec![Segment::straight(1.2, elements, section()), seg1],
        },
        discretisation: Discretisation { order, placement: NodePlacement::GaussLobatto, quadrature_points: None },
        supports: vec![(NodeRef::Start, SupportKind::Clamped)],
        gravity: [0.0; 3],
        damping: 0.0,
    }
}

const PLACES: [Place; 6] = [
    Place::ArcLength(0.0),
    Place::ArcLength(0.37),
    Place::Segment { segment: 0, fraction: 0.5 },
    Place::ArcLength(1.2),
    Place::Segment { segment: 1, fraction: 0.71 },
    Place::Segment { segment: 1, fraction: 0.95 },
];

/// Statics, large deflection under a dead tip force and moment: at every station the force
/// resultant equals the tip force to the Newton tolerance (reduced integration reproduces a
/// constant force exactly at the integration points, and its interpolant is that constant),
/// and the moment resultant equals the moment of the outboard loads, M + (r_tip - r) x F, to the
/// discretisation error: measured (largest over the stations, relative) 8.6e-4, 4.2e-4, 2.1e-4 at
/// 5, 10, 20 elements per segment of order 2 and 1.9e-4 at 5 elements of order 4, the largest at
/// the station on the junction with the coupled table (first order there; 1e-7 to 1e-5 at the
/// stations of the uniform segment). Asserted: below 2e-3, halving with the element size.
#[test]
fn static_resultants_equal_the_outboard_loads() {
    let f = Vec3::new(-3.0, 4.0, 6.0);
    let mo = Vec3::new(1.0, -2.0, 0.5);
    let mut errors = Vec::new();
    for (elements, order) in [(5, 2), (10, 2), (20, 2), (5, 4)] {
        let model = BeamModel::build(&spec(elements, order)).unwrap();
        let tip = model.last_node();
        let mut sim = Simulation::new(model, SolverSettings { tolerance: 1e-11, ..Default::default() }).unwrap();
        let id = sim.add_point_load(tip, false);
        sim.set_load(id, f, mo);
        sim.solve_static(0.0, 4).unwrap();
        let r_tip = sim.node_position(tip);
        let u = (r_tip - sim.model().node_x0[tip]).norm();
        let (mut ef, mut em) = (0.0f64, 0.0f64);
        for place in PLACES {
            let s = station(sim.model(), sim.state(), place).unwrap();
            let m_out = mo + (r_tip - s.kinematics.position).cross(&f);
            ef = ef.max((s.force - f).norm() / f.norm());
            em = em.max((s.moment - m_out).norm() / m_out.norm());
            let rq = rot(&s.kinematics.orientation);
            assert!((rq * s.force_local - s.force).norm() <= 1e-12 * f.norm());
            assert!((rq * s.moment_local - s.moment).norm() <= 1e-12 * m_out.norm());
        }
        println!("{elements} el. P{order}: tip displacement {u:.3}, force error {ef:.2e}, moment error {em:.2e}");
        assert!(u > 0.3, "not a large deflection: {u}");
        assert!(ef <= 1e-8, "{elements} el. P{order}: force resultant error {ef:e}");
        errors.push(em);
    }
    assert!(errors[0] < 2e-3 && errors[1] < errors[0] / 1.8 && errors[2] < errors[1] / 1.8, "{errors:?}");
    assert!(errors[3] < 5e-4, "{errors:?}");
}

/// A station on a node reads the node: position, orientation, velocity and angular velocity;
/// between nodes the kinematics are those of the element's shape functions.
#[test]
fn stations_on_nodes_read_the_nodes() {
    let model = BeamModel::build(&spec(3, 3)).unwrap();
    let tip = model.last_node();
    let mut sim = Simulation::new(model, SolverSettings::default()).unwrap();
    let id = sim.add_point_load(tip, true);
    sim.set_load(id, Vec3::new(1.0, 20.0, -30.0), Vec3::new(5.0, 1.0, -2.0));
    sim.advance(0.2, 0.01).unwrap();
    let model = sim.model();
    for (place, node) in [
        (Place::ArcLength(0.0), 0),
        (Place::Segment { segment: 0, fraction: 1.0 / 3.0 }, 3),
        (Place::ArcLength(1.2), model.node(NodeRef::SegmentEnd(0)).unwrap()),
        (Place::Segment { segment: 1, fraction: 1.0 }, tip),
    ] {
        let s = station(model, sim.state(), place).unwrap().kinematics;
        let n = &sim.nodes()[node];
        let scale = 1.0 + n.v.norm();
        assert!((s.position - n.r).norm() <= 1e-13, "{place:?}");
        assert!((rot(&s.orientation) - rot(&n.q)).norm() <= 1e-13, "{place:?}");
        assert!((s.velocity - n.v).norm() <= 1e-13 * scale, "{place:?}");
        assert!((s.angular_velocity - rot(&n.q) * n.omega).norm() <= 1e-12 * (1.0 + n.omega.norm()), "{place:?}");
    }
    // a point between nodes: the shape functions' interpolation of the positions
    let p = locate(model, Place::Segment { segment: 0, fraction: 0.5 }).unwrap();
    let e = &model.elements[p.element];
    let x = p.xi;
    let (n, _) = quatbeam::shape::lagrange_basis(&quatbeam::shape::node_positions(3, NodePlacement::GaussLobatto), x);
    let r: Vec3 = e.nodes.iter().zip(&n).map(|(&k, s)| sim.nodes()[k].r * *s).sum();
    assert!((p.kinematics(model, sim.state()).position - r).norm() <= 1e-14);
}

/// Dynamics: the resultants at the root station equal the support reaction. The reaction of the
/// midpoint scheme is the mean force over a step (docs/theory.md (8.1)); the resultants of the
/// midpoint strains are the mean of the station's resultants at the step's ends to second order,
/// so that mean is compared. The difference is the inertia of the beam near the root that the
/// root node's residual carries (about half the first element's mass times its acceleration)
/// and the extrapolation of the resultants from the integration points to the root: it
/// vanishes with the mesh. The tip load is ramped over 0.1 s (no shock). Measured (max over
/// 0.3 s, relative to the largest reaction): see the printed table; asserted: it converges and
/// is below 1e-2 on the finest mesh.
#[test]
fn root_resultants_equal_the_support_reaction() {
    let mut last = f64::INFINITY;
    for (elements, order, h) in [(2usize, 2usize, 2e-3f64), (4, 2, 1e-3), (8, 2, 5e-4), (8, 4, 5e-4)] {
        let model = BeamModel::build(&spec(elements, order)).unwrap();
        let tip = model.last_node();
        let root = locate(&model, Place::ArcLength(0.0)).unwrap();
        let mut sim = Simulation::new(model, SolverSettings::default()).unwrap();
        let id = sim.add_point_load(tip, false);
        let (f, mo) = (Vec3::new(0.0, 20.0, -30.0), Vec3::new(3.0, 0.0, 1.0));
        sim.set_load_rate(id, f * 10.0, mo * 10.0);
        let (mut err, mut scale) = (0.0f64, 0.0f64);
        let steps = (0.3 / h).round() as usize;
        let mut before = root.values(sim.model(), sim.state());
        for k in 0..steps {
            if k == (0.1 / h).round() as usize {
                sim.set_load(id, f, mo);
                sim.set_load_rate(id, Vec3::zeros(), Vec3::zeros());
            }
            sim.advance(h, h).unwrap();
            let after = root.values(sim.model(), sim.state());
            let r = sim.support_reaction(0).unwrap();
            let (fm, mm) = ((before.force + after.force) * 0.5, (before.moment + after.moment) * 0.5);
            err = err.max((fm - r.force).norm()).max((mm - r.moment).norm());
            scale = scale.max(r.force.norm()).max(r.moment.norm());
            before = after;
        }
        let rel = err / scale;
        println!("{elements} el. P{order}, h = {h}: root resultant vs reaction {rel:.2e} (largest reaction {scale:.1})");
        assert!(rel < last, "no convergence: {rel} after {last}");
        last = rel;
    }
    assert!(last < 1e-2, "{last}");
}

/// Places that name no point are refused.
#[test]
fn bad_places_are_refused() {
    let model = BeamModel::build(&spec(2, 2)).unwrap();
    assert_eq!(
        locate(&model, Place::Segment { segment: 2, fraction: 0.5 }).unwrap_err(),
        StationError::NoSegment { segment: 2, segments: 2 }
    );
    assert!(matches!(locate(&model, Place::Segment { segment: 0, fraction: 1.5 }), Err(StationError::BadFraction { .. })));
    assert!(matches!(locate(&model, Place::ArcLength(-0.1)), Err(StationError::BadArcLength { .. })));
    assert!(matches!(locate(&model, Place::ArcLength(f64::NAN)), Err(StationError::BadArcLength { .. })));
    let e = locate(&model, Place::ArcLength(3.0)).unwrap_err().to_string();
    assert!(e.contains("within 0..2.2"), "{e}");
}
