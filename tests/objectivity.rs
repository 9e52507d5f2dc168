//! Objectivity (frame indifference) of the discrete problem.
//!
//! Oracle: a rigid rotation Q superposed on the whole problem (reference geometry: origin,
//! initial frame and kink start frames; dead loads F -> Q F, M -> Q M; gravity -> Q g; drive
//! velocities -> Q v, Q w; follower loads and material quantities unchanged) must give the
//! rotated solution: r2 = Q r1, q2 = Q q1, v2 = Q v1, reactions rotated; material quantities
//! (integration-point strains Gamma and curvatures K, material angular velocities), energies
//! and Newton iteration counts unchanged. With every step solved to round-off the two runs
//! differ only by round-off, so the tolerance is 1e-10 relative to each quantity's magnitude
//! (measured: at most 2e-13 after about 1000 Newton solves per run). The coupled variants give
//! the straight and kinked segments coupled 6x6 stations with offset centres of mass and a
//! varying twist, and the arc per-strain damping (issue 11).

mod sections;

use quatbeam::math::{quat_exp, rot, Mat3, Quat, Vec3};
use quatbeam::model::{BeamModel, Discretisation, Geometry, ModelSpec, NodeRef, Section, Segment, SupportKind};
use quatbeam::scenes;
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
}

fn to_arr(q: Quat) -> [f64; 4] {
    [q.w, q.i, q.j, q.k]
}
fn from_arr(a: [f64; 4]) -> Quat {
    Quat::new(a[0], a[1], a[2], a[3])
}

/// The same problem with the rigid rotation `q` superposed (about the global origin).
fn rotate_spec(spec: &ModelSpec, q: &Quat) -> ModelSpec {
    let r = rot(q);
    let mut s = spec.clone();
    s.geometry.origin = (r * Vec3::from(spec.geometry.origin)).into();
    s.geometry.initial_frame = to_arr(q * from_arr(spec.geometry.initial_frame));
    for seg in &mut s.geometry.segments {
        if let Some(f) = seg.start_frame {
            seg.start_frame = Some(to_arr(q * from_arr(f)));
        }
    }
    s.gravity = (r * Vec3::from(spec.gravity)).into();
    s
}

fn the_rotation() -> Quat {
    // a generic rotation of about 2.3 rad
    quat_exp(&Vec3::new(1.1, -1.7, 1.0))
}

/// A point load of the scene: (node, follower, F, M, dF/dt, dM/dt) in the unrotated problem.
type Load = (usize, bool, Vec3, Vec3, Vec3, Vec3);

struct Pair {
    a: Simulation,
    b: Simulation,
    q: Quat,
    ids: Vec<(usize, usize)>,
    /// Also require equal Newton iteration counts (see `newton_iterations_are_objective`).
    check_iterations: bool,
}

impl Pair {
    fn new(spec: &ModelSpec, settings: SolverSettings, q: Quat) -> Self {
        let a = Simulation::new(BeamModel::build(spec).unwrap(), settings).unwrap();
        let b = Simulation::new(BeamModel::build(&rotate_spec(spec, &q)).unwrap(), settings).unwrap();
        Pair { a, b, q, ids: Vec::new(), check_iterations: false }
    }
    fn add_load(&mut self, node: usize, follower: bool) {
        let ia = self.a.add_point_load(node, follower);
        let ib = self.b.add_point_load(node, follower);
        self.ids.push((ia, ib));
    }
    /// Sets load `k` (unrotated values); dead loads are rotated for the second simulation.
    fn set_load(&mut self, k: usize, l: &Load) {
        let r = rot(&self.q);
        let (ia, ib) = self.ids[k];
        let rr = if l.1 { Mat3::identity() } else { r };
        self.a.set_load(ia, l.2, l.3);
        self.a.set_load_rate(ia, l.4, l.5);
        self.b.set_load(ib, rr * l.2, rr * l.3);
        self.b.set_load_rate(ib, rr * l.4, rr * l.5);
    }
    fn set_drive(&mut self, node: usize, v: Vec3, w: Vec3, dv: Vec3, dw: Vec3) {
        let r = rot(&self.q);
        self.a.set_drive(node, v, w, dv, dw);
        self.b.set_drive(node, r * v, r * w, r * dv, r * dw);
    }
    fn advance(&mut self, d: f64, h: f64) {
        let sa = self.a.advance(d, h).expect("advance (original)");
        let sb = self.b.advance(d, h).expect("advance (rotated)");
        assert_eq!(sa.steps, sb.steps, "internal steps differ");
        if self.check_iterations {
            assert_eq!(sa, sb, "step statistics differ");
        }
    }
    fn solve_static(&mut self, d: f64, steps: usize) {
        let sa = self.a.solve_static(d, steps).expect("static (original)");
        let sb = self.b.solve_static(d, steps).expect("static (rotated)");
        assert_eq!(sa.steps, sb.steps, "static load steps differ");
        if self.check_iterations {
            assert_eq!(sa, sb, "static step statistics differ");
        }
    }

    /// Checks that the second simulation is the rotated first one.
    fn compare(&self, label: &str) {
        const TOL: f64 = 1e-10;
        let (a, b) = (&self.a, &self.b);
        let r = rot(&self.q);
        let rel = |x: f64, scale: f64| if scale == 0.0 { x } else { x / scale };
        let nn = a.nodes().len();
        let mut worst = [0.0f64; 8];
        let smax = |f: &dyn Fn(usize) -> f64, n: usize| (0..n).map(f).fold(0.0, f64::max);
        // nodes
        let rs = smax(&|i| a.node_position(i).norm(), nn);
        let vs = smax(&|i| a.node_velocity(i).norm(), nn);
        let ws = smax(&|i| a.nodes()[i].omega.norm(), nn);
        for i in 0..nn {
            worst[0] = worst[0].max(rel((b.node_position(i) - r * a.node_position(i)).norm(), rs));
            let qa = self.q * a.node_orientation(i);
            let qb = b.node_orientation(i);
            worst[1] = worst[1].max((qb - qa).norm().min((qb + qa).norm()));
            worst[2] = worst[2].max(rel((b.node_velocity(i) - r * a.node_velocity(i)).norm(), vs));
            // material angular velocity unchanged, global one rotated
            worst[3] = worst[3].max(rel((b.nodes()[i].omega - a.nodes()[i].omega).norm(), ws));
            worst[3] = worst[3].max(rel((b.node_angular_velocity(i) - r * a.node_angular_velocity(i)).norm(), ws));
        }
        // integration points: strains unchanged, frames and tangents rotated
        let np = a.points().len();
        let gs = smax(&|g| (a.points()[g].gamma).norm(), np);
        let ks = smax(&|g| (a.points()[g].kappa).norm(), np);
        for g in 0..np {
            let (pa, pb) = (&a.points()[g], &b.points()[g]);
            worst[4] = worst[4].max(rel((pb.gamma - pa.gamma).norm(), gs));
            worst[4] = worst[4].max(rel((pb.kappa - pa.kappa).norm(), ks));
            worst[4] = worst[4].max(rel((pb.dr - r * pa.dr).norm(), gs));
            let qa = self.q * pa.q;
            worst[1] = worst[1].max((pb.q - qa).norm().min((pb.q + qa).norm()));
        }
        // reactions
        for i in 0..nn {
            if let (Some(ra), Some(rb)) = (a.support_reaction(i), b.support_reaction(i)) {
                let (fa, ma, fb, mb) = (ra.force, ra.moment, rb.force, rb.moment);
                worst[5] = worst[5].max(rel((fb - r * fa).norm(), fa.norm()));
                worst[5] = worst[5].max(rel((mb - r * ma).norm(), ma.norm()));
            }
        }
        // energies
        let (ka, kb) = (a.kinetic_energy(), b.kinetic_energy());
        let (ua, ub) = (a.strain_energy(), b.strain_energy());
        worst[6] = rel((kb - ka).abs(), ka + ua).max(rel((ub - ua).abs(), ka + ua));
        // momenta (about the global origin, which the rotation keeps fixed)
        let (pa, pb) = (a.linear_momentum(), b.linear_momentum());
        let (la, lb) = (a.angular_momentum(), b.angular_momentum());
        worst[7] = rel((pb - r * pa).norm(), pa.norm()).max(rel((lb - r * la).norm(), la.norm()));
        println!(
            "{label}: t = {:.3}, iterations {} / {}, E = {:.6e}, rel. differences r {:.1e} q {:.1e} v {:.1e} omega {:.1e} strains {:.1e} reactions {:.1e} energy {:.1e} momenta {:.1e}",
            a.time(), a.last_iterations(), b.last_iterations(), ka + ua,
            worst[0], worst[1], worst[2], worst[3], worst[4], worst[5], worst[6], worst[7]
        );
        let names = ["position", "orientation", "velocity", "angular velocity", "strain", "reaction", "energy", "momentum"];
        for (w, n) in worst.iter().zip(names) {
            assert!(*w <= TOL, "{label}: {n} not objective: relative difference {w:e}");
        }
        assert!(ka + ua > 0.0, "{label}: trivial state");
        // Newton sees the same problem: the same number of iterations (the convergence measure
        // is a max over global components, so this also checks it is not too close to the
        // tolerance to be decided by the orientation of the axes).
        if self.check_iterations {
            assert_eq!(a.last_iterations(), b.last_iterations(), "{label}: Newton iterations differ");
        }
        assert_eq!(a.time(), b.time());
    }
}

fn section() -> Section {
    Section { ea: 2.0e4, ga2: 1.2e4, ga3: 0.9e4, gj: 60.0, ei2: 90.0, ei3: 140.0, rho_a: 1.3, rho_j: [0.03, 0.012, 0.018] }
}

/// Straight segment, pretwisted arc, kinked segment; root clamped or driven.
fn curved_spec(support: SupportKind, coupled: bool) -> ModelSpec {
    let mut segments = vec![
        Segment::straight(1.0, 3, section()),
        Segment::arc(0.8, 1.2, [0.0, 0.6, 0.8], 3, section()).with_pretwist(0.7),
        Segment::straight(0.7, 2, section()).with_start_frame(quat_exp(&Vec3::new(0.9, -0.6, 1.1))),
    ];
    if coupled {
        let mut rng = sections::Rng(0x4242_1717_abab_0303);
        let diag = [2.0e4, 1.2e4, 0.9e4, 60.0, 90.0, 140.0];
        let jc = [0.03, 0.012, 0.018];
        segments[0].stations = sections::coupled_stations(&mut rng, diag, 1.3, 0.1, jc);
        segments[2].stations = sections::coupled_stations(&mut rng, diag, 1.0, 0.06, jc);
        segments[1].damping = Some([0.002, 0.001, 0.003, 0.002, 0.004, 0.001]);
    }
    ModelSpec {
        geometry: Geometry { origin: [0.4, -0.2, 0.3], initial_frame: to_arr(quat_exp(&Vec3::new(0.3, -0.4, 0.2))), segments },
        discretisation: Discretisation { order: 3, placement: NodePlacement::GaussLobatto, quadrature_points: None },
        supports: vec![(NodeRef::Start, support)],
        gravity: [0.5, -1.0, -9.81],
        damping: 0.002,
    }
}

/// Newton settings. The objectivity tests proper solve every step to round-off (increment
/// criterion 1e-12), so that the two runs differ by round-off only and not by up to the Newton
/// tolerance; the iteration-count test uses the default settings of a user.
fn settings(scheme: Scheme, default_newton: bool) -> SolverSettings {
    if default_newton {
        SolverSettings { scheme, ..Default::default() }
    } else {
        SolverSettings { scheme, increment_tolerance: 1e-12, ..Default::default() }
    }
}

fn curved_pair(scheme: Scheme, support: SupportKind, coupled: bool, rng: &mut Rng, check_iterations: bool) -> (Pair, Vec<Load>) {
    let spec = curved_spec(support, coupled);
    let model = BeamModel::build(&spec).unwrap();
    let nodes = [model.node(NodeRef::SegmentEnd(0)).unwrap(), model.node(NodeRef::SegmentEnd(1)).unwrap(), 5, model.last_node()];
    let mut pair = Pair::new(&spec, settings(scheme, check_iterations), the_rotation());
    pair.check_iterations = check_iterations;
    let mut loads = Vec::new();
    for (k, &n) in nodes.iter().enumerate() {
        for follower in [false, true] {
            pair.add_load(n, follower);
            loads.push((n, follower, rng.vec(3.0), rng.vec(1.0), rng.vec(10.0), rng.vec(3.0)));
            let l = loads[loads.len() - 1];
            pair.set_load(2 * k + follower as usize, &l);
        }
    }
    (pair, loads)
}

/// Dynamic run of the curved, kinked beam under changing dead and follower loads and gravity,
/// with the root clamped or driven (drive velocities rotated as well).
fn dynamic_curved(scheme: Scheme, support: SupportKind, seed: u64, check_iterations: bool) {
    dynamic_curved_sections(scheme, support, false, seed, check_iterations);
}

fn dynamic_curved_sections(scheme: Scheme, support: SupportKind, coupled: bool, seed: u64, check_iterations: bool) {
    let mut rng = Rng(seed);
    let (mut p, loads) = curved_pair(scheme, support, coupled, &mut rng, check_iterations);
    if support == SupportKind::Driven {
        p.set_drive(0, rng.vec(0.5), rng.vec(2.0), rng.vec(1.0), rng.vec(2.0));
    }
    for stage in 0..6 {
        p.advance(0.1, 0.01);
        p.compare(&format!("{scheme:?} {support:?} stage {stage}"));
        // new load values (same random numbers for both problems)
        for (k, l) in loads.iter().enumerate() {
            let l = (l.0, l.1, rng.vec(3.0), rng.vec(1.0), rng.vec(10.0), rng.vec(3.0));
            p.set_load(k, &l);
        }
    }
}

/// Static load path of the curved, kinked cantilever (large deflections).
fn static_curved(check_iterations: bool) {
    static_curved_sections(false, check_iterations);
}

fn static_curved_sections(coupled: bool, check_iterations: bool) {
    let mut rng = Rng(0xdead_beef_cafe_f00d);
    let (mut p, loads) = curved_pair(Scheme::Midpoint, SupportKind::Clamped, coupled, &mut rng, check_iterations);
    for stage in 0..3 {
        for (k, l) in loads.iter().enumerate() {
            let l = (l.0, l.1, rng.vec(4.0), rng.vec(1.2), Vec3::zeros(), Vec3::zeros());
            p.set_load(k, &l);
        }
        p.solve_static(1.0, 5);
        let tip = p.a.model().last_node();
        let u_tip = (p.a.node_position(tip) - p.a.model().node_x0[tip]).norm() / p.a.model().total_length();
        println!("static stage {stage}: tip displacement / L = {u_tip:.3}");
        p.compare(&format!("static stage {stage}"));
    }
}

/// S2 flying spaghetti (free beam, dead force and moments at end A): momenta rotate too.
fn free_flight_s2(check_iterations: bool) {
    let spec = scenes::s2(2, 3, NodePlacement::GaussLobatto, true);
    for scheme in [Scheme::Midpoint, Scheme::BetaGamma { beta: 0.6, gamma: 0.6 }] {
        // The S2 load starts from zero, so a0 = 0 is the consistent initial acceleration (the
        // free beam's reduced-integration mass matrix is singular: the core cannot solve for it).
        let settings = SolverSettings { consistent_initial_acceleration: false, ..settings(scheme, check_iterations) };
        let mut p = Pair::new(&spec, settings, the_rotation());
        p.check_iterations = check_iterations;
        p.add_load(0, false);
        let mut t = 0.0;
        for stage in 0..8 {
            // S2 load history, piecewise linear: value and rate at the start of each stage
            let (pv, dp) = scenes::s2_p(t + 1e-12);
            let l = (
                0,
                false,
                Vec3::new(pv / 10.0, 0.0, 0.0),
                Vec3::new(0.0, pv, pv / 2.0),
                Vec3::new(dp / 10.0, 0.0, 0.0),
                Vec3::new(0.0, dp, dp / 2.0),
            );
            p.set_load(0, &l);
            p.advance(0.5, 0.1);
            t += 0.5;
            p.compare(&format!("S2 {scheme:?} stage {stage}"));
        }
    }
}

#[test]
fn objective_midpoint_clamped() {
    dynamic_curved(Scheme::Midpoint, SupportKind::Clamped, 0x1111_2222_3333_4445, false);
}

#[test]
fn objective_beta_gamma_clamped() {
    dynamic_curved(Scheme::BetaGamma { beta: 0.6, gamma: 0.55 }, SupportKind::Clamped, 0x5555_6666_7777_8889, false);
}

#[test]
fn objective_midpoint_driven_root() {
    dynamic_curved(Scheme::Midpoint, SupportKind::Driven, 0x9999_aaaa_bbbb_cccd, false);
}

#[test]
fn objective_beta_gamma_driven_root() {
    dynamic_curved(Scheme::BetaGamma { beta: 0.5, gamma: 0.5 }, SupportKind::Driven, 0x0123_4567_89ab_cdef, false);
}

#[test]
fn objective_static() {
    static_curved(false);
}

#[test]
fn objective_coupled_sections_midpoint_clamped() {
    dynamic_curved_sections(Scheme::Midpoint, SupportKind::Clamped, true, 0x1111_2222_3333_4445, false);
}

#[test]
fn objective_coupled_sections_beta_gamma_driven_root() {
    dynamic_curved_sections(
        Scheme::BetaGamma { beta: 0.6, gamma: 0.55 },
        SupportKind::Driven,
        true,
        0x0123_4567_89ab_cdef,
        false,
    );
}

#[test]
fn objective_coupled_sections_static() {
    static_curved_sections(true, false);
}

#[test]
fn objective_free_flight_s2() {
    free_flight_s2(false);
}

/// The same runs, now also requiring equal Newton iteration counts: Newton sees the same
/// problem in rotated axes, so its stopping test must not depend on the orientation of the
/// global axes. It does: `assemble` (src/simulation.rs) measures the translational residual and
/// the term magnitudes by the largest *global component* (max_k |R_k|, sum of |component|), which
/// changes under a rotation by up to a factor sqrt(3); measured: relative residual 8.5e-9
/// (converged) in one frame and 1.17e-8 (one more iteration) in the other, at iterates equal
/// to 1e-15. With per-node Euclidean norms of the 3-vectors instead, every count below is equal.
#[test]
fn newton_iterations_are_objective() {
    dynamic_curved(Scheme::Midpoint, SupportKind::Clamped, 0x1111_2222_3333_4445, true);
    dynamic_curved(Scheme::BetaGamma { beta: 0.6, gamma: 0.55 }, SupportKind::Clamped, 0x5555_6666_7777_8889, true);
    dynamic_curved(Scheme::Midpoint, SupportKind::Driven, 0x9999_aaaa_bbbb_cccd, true);
    dynamic_curved(Scheme::BetaGamma { beta: 0.5, gamma: 0.5 }, SupportKind::Driven, 0x0123_4567_89ab_cdef, true);
    static_curved(true);
    free_flight_s2(true);
}
