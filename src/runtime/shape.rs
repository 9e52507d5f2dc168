//! A point of the centreline at a fraction of the beam's reference arc length (the scene's
//! `<shape>` outputs), evaluated only when read: the element that holds the point, its local
//! coordinate ξ, and there the finite-element fields of that element —
//!
//! position    r(ξ) = Σ_b N_b(ξ) r_b                                  (the FE interpolation)
//! orientation q(ξ) = q̂_a ∘ exp(Σ_b N_b(ξ) log(q̂_a* ∘ q̂_b)),  q̂_b = q_b ∘ c_{e,b}
//!
//! with N_b the element's Lagrange shape functions, q_b the node frames, c_{e,b} the element's
//! node offsets (the identity except at kinks) and a the element's first node: the rotation
//! interpolated on the rotations relative to one node, exact at the nodes (N_b(ξ_a) = δ_ab),
//! so a point on a node reads that node's position and (away from kinks) orientation.
//! (An interim evaluation in the runtime; the core's output stations of the blade issue
//! compute the same fields at any point and replace it when they land.)

use crate::math::{quat_exp, quat_log, Quat, Vec3};
use crate::model::BeamModel;
use crate::shape::{lagrange_basis, node_positions};
use crate::simulation::Simulation;
use nalgebra::{Rotation3, UnitQuaternion};

/// Element and ξ in [-1, 1] of the point at `fraction` (0..1) of the reference arc length.
fn locate(model: &BeamModel, fraction: f64) -> (usize, f64) {
    let total: f64 = model.elements.iter().map(|e| e.length).sum();
    let s = fraction.clamp(0.0, 1.0) * total;
    let mut start = 0.0;
    let last = model.elements.len() - 1;
    for (i, e) in model.elements.iter().enumerate() {
        if s <= start + e.length || i == last {
            let xi = (2.0 * (s - start) / e.length - 1.0).clamp(-1.0, 1.0);
            return (i, xi);
        }
        start += e.length;
    }
    (last, 1.0)
}

/// Position and orientation (material to global) of the centreline at `fraction` of the
/// reference arc length.
pub(super) fn point(sim: &Simulation, fraction: f64) -> (Vec3, Quat) {
    let model = sim.model();
    let (ei, xi) = locate(model, fraction);
    let e = &model.elements[ei];
    let d = &model.spec().discretisation;
    let (n, _) = lagrange_basis(&node_positions(d.order, d.placement), xi);
    let frame = |b: usize| -> Quat {
        let q = sim.node_orientation(e.nodes[b]);
        match &e.offsets[b] {
            None => q,
            Some(c) => q * *UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*c)).quaternion(),
        }
    };
    let mut r = Vec3::zeros();
    let qa = frame(0);
    let mut theta = Vec3::zeros();
    for (b, &nb) in n.iter().enumerate() {
        r += sim.node_position(e.nodes[b]) * nb;
        if b > 0 && nb != 0.0 {
            theta += quat_log(&(qa.conjugate() * frame(b))) * nb;
        }
    }
    (r, qa * quat_exp(&theta))
}
