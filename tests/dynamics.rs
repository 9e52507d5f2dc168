//! Dynamic benchmarks: S2 flying spaghetti (energy and momentum conservation) and S1
//! right-angle cantilever (published behaviour, convergence in mesh and step), docs/scenes.md.

use quatbeam::math::Vec3;
use quatbeam::model::{BeamModel, NodeRef};
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Scheme, Simulation, SolverSettings, TangentUpdate};

struct S2Run {
    /// (t, total energy, linear momentum, angular momentum)
    history: Vec<(f64, f64, Vec3, Vec3)>,
    sim: Simulation,
}

fn run_s2(scheme: Scheme, h: f64, t_end: f64) -> S2Run {
    // as published (Zupan & Zupan 2019): 2 elements of order 3 with 4 Gauss points each
    let mut spec = scenes::s2(2, 3, NodePlacement::Equispaced, false);
    spec.discretisation.quadrature_points = Some(4);
    let model = BeamModel::build(&spec).unwrap();
    let mut sim = Simulation::new(model, SolverSettings { scheme, ..Default::default() }).unwrap();
    let id = sim.add_point_load(0, false);
    let mut history = Vec::new();
    let steps = (t_end / h).round() as usize;
    for k in 0..steps {
        let t = k as f64 * h;
        let [force, moment, force_rate, moment_rate] = scenes::s2_load_over(t, h);
        sim.set_load(id, force, moment);
        sim.set_load_rate(id, force_rate, moment_rate);
        sim.advance(h, h).unwrap_or_else(|e| panic!("S2 step at t = {t}: {e}"));
        history.push((sim.time(), sim.kinetic_energy() + sim.strain_energy(), sim.linear_momentum(), sim.angular_momentum()));
    }
    S2Run { history, sim }
}

/// Scheme B conserves energy and linear momentum once the loads are off (t >= 5), to 1e-8
/// relative (docs/theory.md (4.14); Zupan & Zupan 2019 Example 5.1 publish ~875 for the
/// energy); angular momentum drifts at first order in h (see below).
#[test]
fn s2_midpoint_conserves_energy_and_momentum() {
    let run = run_s2(Scheme::Midpoint, 0.1, 30.0);
    let after: Vec<_> = run.history.iter().filter(|(t, ..)| *t >= 5.0 - 1e-9).collect();
    let (e0, p0, l0) = (after[0].1, after[0].2, after[0].3);
    let de = after.iter().map(|(_, e, _, _)| (e - e0).abs()).fold(0.0, f64::max) / e0;
    let dp = after.iter().map(|(_, _, p, _)| (p - p0).norm()).fold(0.0, f64::max) / p0.norm();
    let dl = after.iter().map(|(_, _, _, l)| (l - l0).norm()).fold(0.0, f64::max) / l0.norm();
    let ux = run.sim.node_position(0).x - 6.0;
    println!("S2 midpoint h = 0.1: energy {e0:.3} (drift {de:.2e}), momentum drift {dp:.2e}, angular momentum drift {dl:.2e}; u_x(A, 30) = {ux:.2}");
    assert!((e0 - 875.0).abs() < 0.02 * 875.0, "energy after the loads {e0}, published about 875");
    assert!(de <= 1e-8, "energy drift {de:e}");
    assert!(dp <= 1e-8, "linear momentum drift {dp:e}");
    // Angular momentum is not an exact invariant of this formulation: the rotational inertia
    // J (Ω^{n+1} - Ω^n) + h Ω̄ x J Ω̄ and the additive interpolation of material angular
    // velocities conserve energy but not R J Ω. Measured drift 4.1e-4 at h = 0.1, 2.0e-4 at
    // h = 0.05 (first order in h, independent of the mesh): bound it at the measured level.
    assert!(dl <= 5e-4, "angular momentum drift {dl:e}");
    // | |q| - 1 | for every stored quaternion (issue item 7)
    assert!(run.sim.max_quaternion_norm_error() <= 1e-12);
    // exact compatibility of the strain update (Gamma = R^T r')
    assert!(run.sim.compatibility_drift() <= 1e-12, "{}", run.sim.compatibility_drift());
}

/// Dissipative beta-gamma (0.6, 0.6): energy never increases once the loads are off.
#[test]
fn s2_dissipative_beta_gamma_does_not_gain_energy() {
    let run = run_s2(Scheme::BetaGamma { beta: 0.6, gamma: 0.6 }, 0.1, 30.0);
    let after: Vec<_> = run.history.iter().filter(|(t, ..)| *t >= 5.0 - 1e-9).map(|h| h.1).collect();
    let rise = after.windows(2).map(|w| w[1] - w[0]).fold(f64::NEG_INFINITY, f64::max);
    println!("S2 beta-gamma 0.6: energy {:.3} -> {:.3}, largest rise per step {rise:.2e}", after[0], after[after.len() - 1]);
    // non-increasing up to the Newton tolerance (1e-8 of the energy)
    assert!(rise <= 1e-8 * after[0], "energy rose by {rise}");
    assert!(after[after.len() - 1] < after[0]);
}

/// Out-of-plane displacement histories (elbow, free end) of S1.
fn run_s1(per_leg: usize, h: f64, t_end: f64, scheme: Scheme) -> (Vec<f64>, Vec<f64>, Vec<f64>, Simulation) {
    let model = BeamModel::build(&scenes::s1(per_leg, 2, NodePlacement::Equispaced)).unwrap();
    let elbow = model.node(NodeRef::SegmentEnd(0)).unwrap();
    let end = model.last_node();
    let mut sim = Simulation::new(model, SolverSettings { scheme, ..Default::default() }).unwrap();
    let id = sim.add_point_load(elbow, false);
    let (mut ts, mut ue, mut uf) = (vec![0.0], vec![0.0], vec![0.0]);
    let steps = (t_end / h).round() as usize;
    for k in 0..steps {
        let t = k as f64 * h;
        let (f0, _) = scenes::s1_force(t);
        let (f1, _) = scenes::s1_force(t + h);
        sim.set_load(id, Vec3::new(0.0, 0.0, f0), Vec3::zeros());
        sim.set_load_rate(id, Vec3::new(0.0, 0.0, (f1 - f0) / h), Vec3::zeros());
        sim.advance(h, h).unwrap_or_else(|e| panic!("S1 step at t = {t}: {e}"));
        ts.push(sim.time());
        ue.push(sim.node_position(elbow).z);
        uf.push(sim.node_position(end).z);
    }
    (ts, ue, uf, sim)
}

fn extremum(ts: &[f64], u: &[f64], t_lo: f64, t_hi: f64, max: bool) -> (f64, f64) {
    let s = if max { 1.0 } else { -1.0 };
    ts.iter().zip(u).filter(|(t, _)| **t >= t_lo && **t <= t_hi).fold((0.0, f64::NEG_INFINITY), |(bt, bu), (t, u)| {
        if s * u > bu {
            (*t, s * u)
        } else {
            (bt, bu)
        }
    })
}

/// docs/scenes.md S1: the free end reaches about -9.7 near t = 16 and the elbow about +6.1 near
/// t = 25.25 (two independent solvers: -9.727 at 15.87 and 6.113 at 25.25).
#[test]
fn s1_right_angle_published_behaviour() {
    let (ts, ue, uf, sim) = run_s1(5, 0.1, 30.0, Scheme::Midpoint);
    let (tf, umin) = extremum(&ts, &uf, 10.0, 20.0, false);
    let (te, umax) = extremum(&ts, &ue, 20.0, 30.0, true);
    println!("S1 h = 0.1, 5 el/leg: free end min {:.3} at {tf:.2}; elbow max {umax:.3} at {te:.2}", -umin);
    assert!((-umin + 9.727).abs() < 0.1 && (tf - 15.87).abs() < 0.5, "free end {} at {tf}", -umin);
    assert!((umax - 6.113).abs() < 0.1 && (te - 25.25).abs() < 0.5, "elbow {umax} at {te}");
    assert!(sim.max_quaternion_norm_error() <= 1e-12);
}

/// S1 converges in step (second order for the midpoint scheme) and in mesh.
#[test]
fn s1_converges_in_step_and_mesh() {
    let t_end = 10.0;
    let tip_err = |a: &[f64], b: &[f64], stride: usize| {
        a.iter().zip(b.iter().step_by(stride)).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
    };
    let (_, _, r, _) = run_s1(5, 0.0125, t_end, Scheme::Midpoint);
    let (_, _, a, _) = run_s1(5, 0.1, t_end, Scheme::Midpoint);
    let (_, _, b, _) = run_s1(5, 0.05, t_end, Scheme::Midpoint);
    let (ea, eb) = (tip_err(&a, &r, 8), tip_err(&b, &r, 4));
    println!("S1 step convergence: h = 0.1 -> {ea:.3e}, h = 0.05 -> {eb:.3e}, ratio {:.2}", ea / eb);
    assert!(ea / eb > 3.0, "expected about 4 (second order): {}", ea / eb);
    let (_, _, m10, _) = run_s1(10, 0.05, t_end, Scheme::Midpoint);
    let (_, _, m3, _) = run_s1(3, 0.05, t_end, Scheme::Midpoint);
    let (e3, e5) = (tip_err(&m3, &m10, 1), tip_err(&b, &m10, 1));
    println!("S1 mesh convergence vs 10 el/leg: 3 el/leg {e3:.3e}, 5 el/leg {e5:.3e}");
    assert!(e5 < 0.5 * e3, "mesh refinement must reduce the difference: {e3} -> {e5}");
}

/// The angular-momentum drift of S2 is a time-discretisation error: it halves with the step.
#[test]
fn s2_angular_momentum_drift_is_first_order_in_h() {
    let drift = |h: f64| {
        let run = run_s2(Scheme::Midpoint, h, 15.0);
        let after: Vec<_> = run.history.iter().filter(|(t, ..)| *t >= 5.0 - 1e-9).collect();
        let l0 = after[0].3;
        after.iter().map(|(_, _, _, l)| (l - l0).norm()).fold(0.0, f64::max) / l0.norm()
    };
    let (a, b) = (drift(0.1), drift(0.05));
    println!("S2 angular momentum drift to t = 15: h = 0.1 {a:.3e}, h = 0.05 {b:.3e}");
    assert!(a / b > 1.7, "drift must shrink at least linearly with h: {a} -> {b}");
}

/// docs/theory.md section 9 (interpolation (2.5)): additive interpolation of material angular
/// velocities is exact for a rigid rotation only on straight elements. The static residual of an
/// unstressed beam at a rigid rotation increment (Δr_a = (Λ - I)(r_a - c), ΔΘ_a = R_a^T θ,
/// 1.2 rad) measures the strain it creates: zero to round-off on a straight beam,
/// interpolation-size on a 45-degree arc (S5 geometry), shrinking with the element order.
#[test]
fn rigid_rotation_strains_straight_exactly_zero_curved_converging() {
    let residual = |order: usize, curved: bool| {
        let mut spec = if curved {
            scenes::s5(2, order, NodePlacement::GaussLobatto)
        } else {
            scenes::s3(2, order, NodePlacement::GaussLobatto)
        };
        spec.supports.clear();
        let model = BeamModel::build(&spec).unwrap();
        let ea = spec.geometry.segments[0].section.ea;
        let mut sim = Simulation::new(model, SolverSettings::default()).unwrap();
        let theta = Vec3::new(0.3, -0.5, 0.8).normalize() * 1.2;
        let lam = quatbeam::math::exp_map_matrix(&theta);
        let c = sim.node_position(0);
        let n = sim.model().node_count();
        let mut u = vec![0.0; 6 * n];
        for i in 0..n {
            let r = sim.node_position(i);
            let dr = (lam - nalgebra::Matrix3::identity()) * (r - c);
            let dth = quatbeam::math::rot(&sim.node_orientation(i)).transpose() * theta;
            u[6 * i..6 * i + 3].copy_from_slice(dr.as_slice());
            u[6 * i + 3..6 * i + 6].copy_from_slice(dth.as_slice());
        }
        let (res, _) = sim.step_jacobian(1.0, &u, true);
        // forces relative to EA: the spurious axial/shear strain the rotation creates
        res.iter()
            .enumerate()
            .map(|(k, r)| if k % 6 < 3 { r.abs() } else { r.abs() / spec.geometry.segments[0].length })
            .fold(0.0, f64::max)
            / ea
    };
    let straight = residual(3, false);
    println!("straight beam, rigid rotation of 1.2 rad: residual / EA {straight:.2e}");
    assert!(straight < 1e-14, "a rigid rotation of a straight beam must not strain it");
    let mut prev = f64::INFINITY;
    for order in [2, 3, 4, 5] {
        let s = residual(order, true);
        println!("45-degree arc, order {order}: residual / EA {s:.2e}");
        assert!(s < 0.3 * prev, "spurious strain must shrink with the order: {prev} -> {s}");
        prev = s;
    }
}

/// Reusing the factorised tangent changes the Newton path, not the converged answer: S1 with
/// the tangent kept across steps agrees with exact Newton to the tolerance.
#[test]
fn tangent_reuse_converges_to_the_same_solution() {
    let model = BeamModel::build(&scenes::s1(5, 2, NodePlacement::Equispaced)).unwrap();
    let elbow = model.node(NodeRef::SegmentEnd(0)).unwrap();
    let end = model.last_node();
    let run = |reuse: bool| {
        let mut sim = Simulation::new(
            model.clone(),
            SolverSettings {
                tangent: if reuse { TangentUpdate::AcrossSteps } else { TangentUpdate::EveryIteration },
                tolerance: 1e-10,
                ..Default::default()
            },
        )
        .unwrap();
        let id = sim.add_point_load(elbow, false);
        let h = 0.1;
        let mut its = 0;
        for k in 0..100 {
            let t = k as f64 * h;
            let (f0, _) = scenes::s1_force(t);
            let (f1, _) = scenes::s1_force(t + h);
            sim.set_load(id, Vec3::new(0.0, 0.0, f0), Vec3::zeros());
            sim.set_load_rate(id, Vec3::new(0.0, 0.0, (f1 - f0) / h), Vec3::zeros());
            sim.advance(h, h).unwrap();
            its += sim.last_iterations();
        }
        (sim.node_position(end), its)
    };
    let (a, ia) = run(false);
    let (b, ib) = run(true);
    println!("S1 to t = 10: exact Newton {ia} iterations, reused tangent {ib}; tip difference {:.2e}", (a - b).norm());
    assert!((a - b).norm() < 1e-6, "{a} vs {b}");
}
