//! The analytic (dual-number) tangent of a whole time step, `Simulation::step_jacobian`, against
//! a central finite-difference Jacobian of the residual it returns.
//!
//! Oracle: central differences of the assembled residual, column by column, on a randomly
//! deformed, moving beam made of a straight segment, a pretwisted circular arc and a kinked
//! segment (the kink puts constant frame offsets into the assembly), with dead and follower point
//! forces and moments on free nodes, gravity and Kelvin-Voigt damping, for scheme B (midpoint),
//! scheme A (beta = 0.6, gamma = 0.55) and the static step. The unknowns are taken near the
//! predictor but with a superposed rigid rotation increment of 0.5 to 1 rad per step at every node
//! (docs/theory.md (1.4) and section 9: Lambda vs Lambda^T or J_r vs J_r^T errors are O(1) only
//! there). The coupled variant replaces the sections of the straight and kinked segments by
//! coupled 6x6 stations with offset centres of mass and a varying twist, and gives the arc
//! per-strain damping (issue 11).

mod sections;

use quatbeam::math::{exp_map_matrix, quat_exp, rot, Quat, Vec3};
use quatbeam::model::{BeamModel, Discretisation, Geometry, ModelSpec, NodeRef, Section, Segment, SupportKind};
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Scheme, Simulation, SolverSettings};

/// Tiny xorshift64 generator: uniform numbers in [-1, 1].
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 as f64 / u64::MAX as f64) * 2.0 - 1.0
    }
    fn vec(&mut self, scale: f64) -> Vec3 {
        Vec3::new(self.next(), self.next(), self.next()) * scale
    }
    /// A random vector of length in [lo, hi].
    fn vec_len(&mut self, lo: f64, hi: f64) -> Vec3 {
        let d = loop {
            let d = self.vec(1.0);
            if d.norm() > 0.2 {
                break d.normalize();
            }
        };
        d * (lo + (hi - lo) * 0.5 * (1.0 + self.next()))
    }
}

fn section(f: f64) -> Section {
    // anisotropic section (all six stiffnesses and three inertias different), moderately stiff so
    // that the step is strongly nonlinear in the rotations yet Newton converges when advancing
    Section {
        ea: 2.0e4 * f,
        ga2: 1.2e4 * f,
        ga3: 0.9e4 * f,
        gj: 60.0 * f,
        ei2: 90.0 * f,
        ei3: 140.0 * f,
        rho_a: 1.3,
        rho_j: [0.03, 0.012, 0.018],
    }
}

fn frame(q: Quat) -> [f64; 4] {
    [q.w, q.i, q.j, q.k]
}

/// Straight segment, circular arc with pretwist, kinked straight segment (coupled: 6x6
/// stations with offset centres of mass and twist on the straight ones, per-strain damping on
/// the arc).
fn spec(order: usize, placement: NodePlacement, driven_start: bool, coupled: bool) -> ModelSpec {
    let kink = quat_exp(&Vec3::new(0.9, -0.6, 1.1));
    let mut segments = vec![
        Segment::straight(1.0, 2, section(1.0)),
        Segment::arc(0.8, 1.2, [0.0, 0.6, 0.8], 2, section(0.7)).with_pretwist(0.7),
        Segment::straight(0.7, 2, section(1.3)).with_start_frame(kink),
    ];
    if coupled {
        let mut rng = sections::Rng(0x77aa_1234_5678_9abc);
        let diag = [2.0e4, 1.2e4, 0.9e4, 60.0, 90.0, 140.0];
        let jc = [0.03, 0.012, 0.018];
        segments[0].stations = sections::coupled_stations(&mut rng, diag, 1.3, 0.1, jc);
        segments[2].stations = sections::coupled_stations(&mut rng, diag.map(|d| 1.3 * d), 1.1, 0.07, jc);
        segments[1].damping = Some([0.004, 0.001, 0.006, 0.002, 0.005, 0.003]);
    }
    ModelSpec {
        geometry: Geometry { origin: [0.1, -0.2, 0.3], initial_frame: frame(quat_exp(&Vec3::new(0.3, -0.4, 0.2))), segments },
        discretisation: Discretisation { order, placement, quadrature_points: None },
        supports: vec![(NodeRef::Start, if driven_start { SupportKind::Driven } else { SupportKind::Clamped })],
        gravity: [0.5, -1.0, -9.81],
        damping: 0.004,
    }
}

struct Scene {
    sim: Simulation,
    /// (load id, follower)
    loads: Vec<(usize, bool)>,
    driven: Option<usize>,
}

fn set_random_loads(s: &mut Scene, rng: &mut Rng, scale: f64) {
    for &(id, _) in &s.loads {
        s.sim.set_load(id, rng.vec(3.0 * scale), rng.vec(1.0 * scale));
        s.sim.set_load_rate(id, rng.vec(30.0 * scale), rng.vec(10.0 * scale));
    }
    if let Some(n) = s.driven {
        s.sim.set_drive(n, rng.vec(0.5 * scale), rng.vec(1.0 * scale), rng.vec(2.0 * scale), rng.vec(3.0 * scale));
    }
}

/// Builds the scene and moves it into a deformed, moving state by advancing under random loads.
fn moving_scene(order: usize, placement: NodePlacement, driven: bool, coupled: bool, scheme: Scheme, rng: &mut Rng) -> Scene {
    let model = BeamModel::build(&spec(order, placement, driven, coupled)).unwrap();
    let j0 = model.node(NodeRef::SegmentEnd(0)).unwrap();
    let j1 = model.node(NodeRef::SegmentEnd(1)).unwrap(); // the kink node
    let tip = model.last_node();
    let mut sim = Simulation::new(model, SolverSettings { scheme, ..Default::default() }).unwrap();
    let loads = vec![
        (sim.add_point_load(j0, false), false),
        (sim.add_point_load(j1, true), true),
        (sim.add_point_load(3, true), true),
        (sim.add_point_load(tip, false), false),
        (sim.add_point_load(tip, true), true),
    ];
    let mut s = Scene { sim, loads, driven: driven.then_some(0) };
    for _ in 0..4 {
        set_random_loads(&mut s, rng, 1.0);
        s.sim.advance(0.02, 0.01).expect("advance under random loads");
    }
    set_random_loads(&mut s, rng, 1.0);
    s
}

/// Unknowns near the predictor with a superposed rigid rotation of about 0.5..1 rad over the
/// step (rotation vector `h w_c` about the point `c`) plus noise. For the static step (h = 1)
/// the unknowns are increments of position and material rotation.
fn unknowns(sim: &Simulation, h: f64, static_step: bool, rng: &mut Rng) -> Vec<f64> {
    let nn = sim.nodes().len();
    let c = sim.node_position(nn / 2) + rng.vec(0.3);
    let theta_c = rng.vec_len(0.5, 0.85);
    let lam = exp_map_matrix(&theta_c);
    let mut u = vec![0.0; 6 * nn];
    for i in 0..nn {
        let n = &sim.nodes()[i];
        let (v, om) = match sim.model().support[i] {
            Some(SupportKind::Clamped) => (Vec3::zeros(), Vec3::zeros()),
            // a driven node's entries are used as given: any value
            Some(SupportKind::Driven) => (rng.vec(1.0), rng.vec(0.3 / h)),
            None => {
                let rigid_v = (lam - quatbeam::math::Mat3::identity()) * (n.r - c) / h;
                let rigid_w = rot(&n.q).transpose() * theta_c / h;
                if static_step {
                    (rigid_v + rng.vec(0.02), rigid_w + rng.vec(0.1))
                } else {
                    (n.v + rigid_v + rng.vec(0.3), n.omega + rigid_w + rng.vec(0.1 / h))
                }
            }
        };
        u[6 * i..6 * i + 3].copy_from_slice(v.as_slice());
        u[6 * i + 3..6 * i + 6].copy_from_slice(om.as_slice());
    }
    u
}

/// Compares the analytic tangent with central differences; returns (global, worst column) errors.
fn check(sim: &mut Simulation, h: f64, static_step: bool, u: &[f64], label: &str) -> (f64, f64) {
    let before = sim.snapshot();
    let (res, jac) = sim.step_jacobian(h, u, static_step);
    // step_jacobian is a pure evaluation: the state must not change
    assert!(sim.snapshot() == before, "{label}: step_jacobian changed the state");
    let nn = sim.nodes().len();
    let free: Vec<usize> = (0..6 * nn).filter(|k| sim.model().support[k / 6].is_none()).collect();
    // supported rows and columns of the tangent are zero
    for k in 0..6 * nn {
        if sim.model().support[k / 6].is_some() {
            assert!(jac.row(k).iter().all(|x| *x == 0.0) && jac.column(k).iter().all(|x| *x == 0.0));
        }
    }
    let rmax = free.iter().map(|&k| res[k].abs()).fold(0.0, f64::max);
    assert!(rmax > 1e-3, "{label}: residual {rmax} is trivially small: the state is not generic");
    let jmax = jac.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let (mut err_global, mut err_col) = (0.0f64, 0.0f64);
    for &j in &free {
        let eps = 1e-6 * (1.0 + u[j].abs());
        let mut up = u.to_vec();
        let mut um = u.to_vec();
        up[j] += eps;
        um[j] -= eps;
        let (rp, _) = sim.step_jacobian(h, &up, static_step);
        let (rm, _) = sim.step_jacobian(h, &um, static_step);
        let cmax = free.iter().map(|&i| jac[(i, j)].abs()).fold(0.0, f64::max);
        let mut cerr = 0.0f64;
        for &i in &free {
            let fd = (rp[i] - rm[i]) / (2.0 * eps);
            cerr = cerr.max((fd - jac[(i, j)]).abs());
        }
        err_global = err_global.max(cerr / jmax);
        // column scaled, floored at 1e-6 of the largest entry (columns that are almost zero
        // carry only the round-off of the differences)
        err_col = err_col.max(cerr / cmax.max(1e-6 * jmax));
    }
    println!("{label}: n = {}, |J|max = {jmax:.3e}, |R|max = {rmax:.3e}, error/|J|max = {err_global:.2e}, worst column-scaled = {err_col:.2e}", free.len());
    (err_global, err_col)
}

fn run(order: usize, placement: NodePlacement, driven: bool, seed: u64) {
    run_sections(order, placement, driven, false, seed);
}

fn run_sections(order: usize, placement: NodePlacement, driven: bool, coupled: bool, seed: u64) {
    let bg = Scheme::BetaGamma { beta: 0.6, gamma: 0.55 };
    for scheme in [Scheme::Midpoint, bg] {
        let mut rng = Rng(seed);
        let mut s = moving_scene(order, placement, driven, coupled, scheme, &mut rng);
        let steps: &[bool] = if scheme == Scheme::Midpoint { &[false, true] } else { &[false] };
        for &static_step in steps {
            let h = if static_step { 1.0 } else { 0.05 };
            for trial in 0..2 {
                let u = unknowns(&s.sim, h, static_step, &mut rng);
                let label = format!(
                    "P={order} {placement:?} {}{} {} trial {trial}",
                    if driven { "driven" } else { "clamped" },
                    if coupled { " coupled" } else { "" },
                    if static_step { "static".to_string() } else { format!("{scheme:?}") }
                );
                let (eg, ec) = check(&mut s.sim, h, static_step, &u, &label);
                // Central differences with eps = 1e-6 (1 + |u|): truncation O(eps^2) ~ 1e-12 and
                // round-off ~ 1e-16 |R| / eps ~ 1e-10 relative; measured errors are 1e-9 (global)
                // and 1e-8 (column-scaled). A transposed operator at 1 rad is an O(1) error.
                assert!(eg <= 1e-6, "{label}: tangent error {eg:e} of the largest entry");
                assert!(ec <= 1e-5, "{label}: column-scaled tangent error {ec:e}");
            }
        }
    }
}

#[test]
fn tangent_order2_equispaced_clamped() {
    run(2, NodePlacement::Equispaced, false, 0x1234_5678_9abc_def1);
}

#[test]
fn tangent_order3_lobatto_clamped() {
    run(3, NodePlacement::GaussLobatto, false, 0x0fed_cba9_8765_4321);
}

#[test]
fn tangent_order3_equispaced_driven() {
    run(3, NodePlacement::Equispaced, true, 0x2545_f491_4f6c_dd1d);
}

#[test]
fn tangent_order2_lobatto_driven() {
    run(2, NodePlacement::GaussLobatto, true, 0x9e37_79b9_7f4a_7c15);
}

#[test]
fn tangent_coupled_sections_order3_lobatto_clamped() {
    run_sections(3, NodePlacement::GaussLobatto, false, true, 0x3c6e_f372_fe94_f82b);
}

#[test]
fn tangent_coupled_sections_order2_equispaced_driven() {
    run_sections(2, NodePlacement::Equispaced, true, true, 0xa54f_f53a_5f1d_36f1);
}
