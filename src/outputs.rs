//! Outputs of a beam state: energies, momenta and diagnostics, computed from the model and a
//! [`BeamState`] (of a running simulation or a decoded checkpoint) with the quadrature of the
//! residual: docs/theory.md section 8, energies (8.3), (8.4), momenta (8.5) and the
//! diagnostics (8.6).

use crate::math::{rot, Vec3};
use crate::model::{BeamModel, Element};
use crate::state::BeamState;

/// Calls `f(element, point, weight, v, Omega (element frame), r)` at every integration point,
/// with the nodal velocities, angular velocities and positions interpolated there.
fn point_fields(model: &BeamModel, state: &BeamState, mut f: impl FnMut(&Element, usize, f64, Vec3, Vec3, Vec3)) {
    for e in &model.elements {
        for gp in 0..e.weight.len() {
            let mut v = Vec3::zeros();
            let mut om = Vec3::zeros();
            let mut r = Vec3::zeros();
            for (a, &node) in e.nodes.iter().enumerate() {
                let s = e.shape[gp][a];
                let n = &state.nodes[node];
                v += n.v * s;
                r += n.r * s;
                om += e.offsets[a].as_ref().map_or(n.omega, |c| c.transpose() * n.omega) * s;
            }
            f(e, e.first_point + gp, e.weight[gp], v, om, r);
        }
    }
}

/// Kinetic energy: `1/2 (rhoA v.v + Omega.J Omega) + rhoA v.R (Omega x c)` per length
/// ((8.3), (1.12)).
pub fn kinetic_energy(model: &BeamModel, state: &BeamState) -> f64 {
    let mut ke = 0.0;
    point_fields(model, state, |_, pi, w, v, om, _| {
        let s = model.point_section(pi);
        ke += 0.5 * w * (s.rho_a() * v.dot(&v) + om.dot(&s.inertia_times_f64(&om)));
        if let Some(c) = s.offset() {
            ke += w * s.rho_a() * v.dot(&(rot(&state.points[pi].q) * om.cross(&c)));
        }
    });
    ke
}

/// Strain energy.
pub fn strain_energy(model: &BeamModel, state: &BeamState) -> f64 {
    let mut se = 0.0;
    for e in &model.elements {
        for gp in 0..e.weight.len() {
            let pi = e.first_point + gp;
            let s = model.point_section(pi);
            let p = &state.points[pi];
            let r = &model.points[pi];
            se += e.weight[gp] * s.energy(&(p.gamma - r.gamma0), &(p.kappa - r.kappa0));
        }
    }
    se
}

/// Linear momentum: ∫ rhoA (v + R (Omega x c)) (8.5).
pub fn linear_momentum(model: &BeamModel, state: &BeamState) -> Vec3 {
    let mut p = Vec3::zeros();
    point_fields(model, state, |_, pi, w, v, om, _| {
        let s = model.point_section(pi);
        p += v * (w * s.rho_a());
        if let Some(c) = s.offset() {
            p += rot(&state.points[pi].q) * om.cross(&c) * (w * s.rho_a());
        }
    });
    p
}

/// Angular momentum about the origin: ∫ (r x rhoA v + R J Omega), with an offset centre of
/// mass ∫ (r x rhoA (v + R (Omega x c)) + R (J Omega + rhoA c x R^T v)) (8.5).
pub fn angular_momentum(model: &BeamModel, state: &BeamState) -> Vec3 {
    let mut l = Vec3::zeros();
    point_fields(model, state, |_, pi, w, v, om, r| {
        let s = model.point_section(pi);
        let rg = rot(&state.points[pi].q);
        match s.offset() {
            None => l += (r.cross(&(v * s.rho_a())) + rg * s.inertia_times_f64(&om)) * w,
            Some(c) => {
                let wc = v + rg * om.cross(&c);
                let h = s.inertia_times_f64(&om) + c.cross(&(rg.transpose() * v)) * s.rho_a();
                l += (r.cross(&(wc * s.rho_a())) + rg * h) * w;
            }
        }
    });
    l
}

/// Largest |Gamma - R^T r'| over the integration points: drift of the strain integration
/// from compatibility (a diagnostic; zero to round-off for the midpoint scheme).
pub fn compatibility_drift(state: &BeamState) -> f64 {
    state.points.iter().map(|p| (p.gamma - rot(&p.q).transpose() * p.dr).norm()).fold(0.0, f64::max)
}

/// Largest | |q| - 1 | over all stored quaternions.
pub fn max_quaternion_norm_error(state: &BeamState) -> f64 {
    state
        .nodes
        .iter()
        .map(|n| n.q.norm())
        .chain(state.points.iter().map(|p| p.q.norm()))
        .map(|n| (n - 1.0).abs())
        .fold(0.0, f64::max)
}
