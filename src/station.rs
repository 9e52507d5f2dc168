//! Output stations: the state of the beam at any point along it (segment and fraction, or arc
//! length from the start), interpolated from its element, computed only when asked.
//!
//! [`locate`] resolves a [`Place`] once into a [`StationPoint`] (element, shape functions at the
//! point, weights of the element's integration points there, the section at the point);
//! [`StationPoint::kinematics`] and [`StationPoint::values`] then read a [`BeamState`] with a
//! few dozen operations, so a host may call them in a loop over many points every step
//! (shape outputs). docs/theory.md (8.7)-(8.9).
//!
//! Kinematics are interpolated with the element's shape functions: position and velocity
//! (global), material angular velocity (element frame, then global), and the orientation by
//! interpolating the nodes' rotations relative to the element's first node (exact at nodes).
//! The internal force and moment resultants come from the section law where the strains live:
//! at each integration point of the element `n_g = R_g N_g`, `m_g = R_g M_g` (global), with
//! `(N_g, M_g) = C_g (Gamma_g - Gamma0, K_g - K0)` from the stored strains (integrated in time,
//! never recomputed) and the point's own section; these are interpolated to the station by the
//! Lagrange polynomial through the integration points, and turned into the station's frame for
//! the local components. Why not strains interpolated and multiplied by the section at the
//! station: with strongly coupled sections varying along the span, `C_station C_g^-1` is far
//! from the identity and the result far from equilibrium (measured: 20 times the load on a
//! random coupled table); and material components interpolated between points whose frames
//! differ mix frames (0.2 % off under a tip load). Interpolating the global resultants of the
//! points is exact for the force of point loads (reduced integration reproduces a constant force
//! exactly at the integration points), needs no assembly and costs one element's work; the
//! moment carries the discretisation error of the strains (tests/stations.rs).

use crate::math::{quat_exp, quat_log, rot, Quat, Vec3};
use crate::model::BeamModel;
use crate::shape::{gauss_legendre, lagrange_basis, node_positions};
use crate::state::BeamState;
use std::fmt;

/// Where a station sits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Place {
    /// A fraction 0..1 of segment `segment`'s length.
    Segment { segment: usize, fraction: f64 },
    /// Arc length from the start of the beam (reference configuration), 0..total length.
    ArcLength(f64),
}

/// A place that names no point of the beam.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StationError {
    /// The segment index is not one of the model's.
    NoSegment { segment: usize, segments: usize },
    /// The fraction is not finite or outside 0..1.
    BadFraction { value: f64 },
    /// The arc length is not finite or outside 0..total length.
    BadArcLength { value: f64, length: f64 },
}

impl fmt::Display for StationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StationError::NoSegment { segment, segments } => {
                write!(f, "station on segment {segment}: the beam has segments 0 to {}", segments.saturating_sub(1))
            }
            StationError::BadFraction { value } => {
                write!(f, "station at fraction {value}: it must be within 0..1 of its segment")
            }
            StationError::BadArcLength { value, length } => {
                write!(f, "station at arc length {value}: it must be within 0..{length} (the beam's length)")
            }
        }
    }
}

impl std::error::Error for StationError {}

/// A resolved station: its element and the interpolation weights there.
#[derive(Clone, Debug)]
pub struct StationPoint {
    /// Element holding the point.
    pub element: usize,
    /// Local coordinate in [-1, 1].
    pub xi: f64,
    /// Shape functions of the element's nodes at the point.
    shape: Vec<f64>,
    /// Lagrange weights of the element's integration points at the point.
    point_weights: Vec<f64>,
}

/// Kinematics at a station (global components).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StationKinematics {
    pub position: Vec3,
    /// Material frame (material to global).
    pub orientation: Quat,
    pub velocity: Vec3,
    pub angular_velocity: Vec3,
}

/// Everything at a station: kinematics and the internal force and moment resultants (the force
/// and moment the part of the beam beyond the station exerts on the part before it), in global
/// and in local section (material) components.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StationValues {
    pub kinematics: StationKinematics,
    pub force: Vec3,
    pub moment: Vec3,
    pub force_local: Vec3,
    pub moment_local: Vec3,
}

/// Resolves a place into its element and interpolation weights (docs/theory.md (8.7)). A point
/// on an element boundary belongs to the element after it (the last element at the end).
pub fn locate(model: &BeamModel, place: Place) -> Result<StationPoint, StationError> {
    let segments = &model.spec().geometry.segments;
    let (segment, fraction) = match place {
        Place::Segment { segment, fraction } => {
            if segment >= segments.len() {
                return Err(StationError::NoSegment { segment, segments: segments.len() });
            }
            if !(fraction.is_finite() && (0.0..=1.0).contains(&fraction)) {
                return Err(StationError::BadFraction { value: fraction });
            }
            (segment, fraction)
        }
        Place::ArcLength(s) => {
            let length = model.total_length();
            if !(s.is_finite() && (0.0..=length).contains(&s)) {
                return Err(StationError::BadArcLength { value: s, length });
            }
            let mut start = 0.0;
            let mut found = (segments.len() - 1, 1.0);
            for (i, seg) in segments.iter().enumerate() {
                if s < start + seg.length || i + 1 == segments.len() {
                    found = (i, ((s - start) / seg.length).clamp(0.0, 1.0));
                    break;
                }
                start += seg.length;
            }
            found
        }
    };
    let first: usize = segments[..segment].iter().map(|s| s.elements).sum();
    let n = segments[segment].elements;
    let local = fraction * n as f64;
    let k = (local.floor() as usize).min(n - 1);
    let xi = (2.0 * (local - k as f64) - 1.0).clamp(-1.0, 1.0);
    let disc = model.spec().discretisation;
    let (shape, _) = lagrange_basis(&node_positions(disc.order, disc.placement), xi);
    let (xg, _) = gauss_legendre(disc.quadrature_points.unwrap_or(disc.order));
    let (point_weights, _) = lagrange_basis(&xg, xi);
    Ok(StationPoint { element: first + k, xi, shape, point_weights })
}

impl StationPoint {
    /// Position, orientation, velocity and angular velocity at the station (8.8).
    pub fn kinematics(&self, model: &BeamModel, state: &BeamState) -> StationKinematics {
        let e = &model.elements[self.element];
        let frame = |a: usize| node_frame(e, state, a);
        let q_ref = frame(0);
        let (mut r, mut v, mut om, mut theta) = (Vec3::zeros(), Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
        for (a, &node) in e.nodes.iter().enumerate() {
            let s = self.shape[a];
            let n = &state.nodes[node];
            r += n.r * s;
            v += n.v * s;
            om += e.offsets[a].as_ref().map_or(n.omega, |c| c.transpose() * n.omega) * s;
            if a > 0 {
                theta += quat_log(&(q_ref.conjugate() * frame(a))) * s;
            }
        }
        let q = q_ref * quat_exp(&theta);
        StationKinematics { position: r, orientation: q, velocity: v, angular_velocity: rot(&q) * om }
    }

    /// Kinematics and the internal resultants at the station (8.9).
    pub fn values(&self, model: &BeamModel, state: &BeamState) -> StationValues {
        let kinematics = self.kinematics(model, state);
        let e = &model.elements[self.element];
        let (mut n, mut m) = (Vec3::zeros(), Vec3::zeros());
        for (g, w) in self.point_weights.iter().enumerate() {
            let pi = e.first_point + g;
            let (p, r) = (&state.points[pi], &model.points[pi]);
            let (ng, mg) = model.point_section(pi).stress_f64(&(p.gamma - r.gamma0), &(p.kappa - r.kappa0));
            let rg = rot(&p.q);
            n += rg * ng * *w;
            m += rg * mg * *w;
        }
        let rt = rot(&kinematics.orientation).transpose();
        StationValues { kinematics, force: n, moment: m, force_local: rt * n, moment_local: rt * m }
    }
}

/// The values at a place (resolves it every call; resolve once with [`locate`] to read often).
pub fn station(model: &BeamModel, state: &BeamState, place: Place) -> Result<StationValues, StationError> {
    Ok(locate(model, place)?.values(model, state))
}

/// The frame of element `e`'s node `a` as the element sees it: the node's orientation, times
/// the node's kink offset on this element's side if it has one.
pub(crate) fn node_frame(e: &crate::model::Element, state: &BeamState, a: usize) -> Quat {
    let q = state.nodes[e.nodes[a]].q;
    match &e.offsets[a] {
        Some(c) => q * quat_from_matrix(c),
        None => q,
    }
}

/// The unit quaternion of a rotation matrix (the kink offsets are stored as matrices).
fn quat_from_matrix(c: &crate::math::Mat3) -> Quat {
    let r = nalgebra::Rotation3::from_matrix_unchecked(*c);
    let u = nalgebra::UnitQuaternion::from_rotation_matrix(&r);
    *u.quaternion()
}
