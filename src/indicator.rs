//! Spatial (mesh) error indicator: docs/theory.md section 11, equations (11.1)-(11.7).
//!
//! The observed output is the position of the beam's free end. Between the support and that
//! end, the end's position is the sum of the element chords, and every chord of the discrete
//! solution is, exactly, the Gauss rule of the element's integration points applied to its
//! tangent `R Gamma`. Its error therefore has two parts:
//!
//! - the error of the tangent at the integration points, which comes from the error of the
//!   stresses: the resultants of the discrete solution (the section law at the points,
//!   interpolated, (8.8)) against resultants in equilibrium with everything acting between a
//!   point and the free end (point loads, gravity, line loads, the inertia of the discrete
//!   motion), integrated from the free end (11.1)-(11.2); their compliance-weighted difference
//!   estimates the error energy per element (11.3), and the free end's position error is
//!   bounded by its norm times the error norm of the dual problems (unit forces at the end),
//!   whose equilibrium moment is known exactly and whose discrete moment is that moment
//!   interpolated through the integration points (11.4)-(11.5);
//! - the quadrature error of the chords themselves, the same tangent field integrated by a
//!   finer rule (11.6).
//!
//! Both converge at the rate 2P of the nodal error of Lagrange elements of order P with
//! reduced integration (11.7). Everything is evaluated on read, from the model, a state and the
//! loads; nothing is computed per step.

use crate::loads::{LineLoad, PointLoad, Wrench};
use crate::math::{quat_exp, quat_log, rot, Mat3, Quat, Vec3};
use crate::model::{BeamModel, Element};
use crate::section::Mat6;
use crate::shape::{gauss_legendre, lagrange_basis, node_positions};
use crate::state::BeamState;
use nalgebra::Vector6;
use std::fmt;

/// The parts of the indicator of one element (docs/theory.md (11.3)-(11.6)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElementEstimate {
    /// Estimated energy of the discretisation error of the stresses (J), (11.3).
    pub error_energy: f64,
    /// Squared error norm of the dual problems' moments, summed over the three unit forces at
    /// the free end (m/N), (11.4).
    pub dual_error: f64,
    /// The quadrature defect of the element's chord (global, m), (11.6).
    pub chord_defect: Vec3,
}

impl ElementEstimate {
    /// The element's own estimate of the free end's position error (m), (11.7).
    pub fn position_error(&self) -> f64 {
        (2.0 * self.error_energy * self.dual_error).sqrt() + self.chord_defect.norm()
    }
}

/// The indicator of one state: per element and for the whole beam.
#[derive(Clone, Debug, PartialEq)]
pub struct SpatialEstimate {
    /// Per element; `None` for the elements beyond the first support met from the free end
    /// (they do not move the free end relative to that support).
    pub elements: Vec<Option<ElementEstimate>>,
    /// The node the estimate is for: the free end the integration started from.
    pub free_end: usize,
    /// The stress part of the free end's position error (m), (11.5).
    pub stress_part: f64,
    /// The chord quadrature part (m): the length of the summed defects (11.6).
    pub chord_part: f64,
    /// The estimate of the free end's position error relative to the beam length (11.7).
    pub estimate: f64,
}

/// A beam whose mesh error the indicator cannot estimate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IndicatorError {
    /// Both ends are supported: the equilibrium resultants (11.2) need a free end to start
    /// from.
    NoFreeEnd,
}

impl fmt::Display for IndicatorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IndicatorError::NoFreeEnd => {
                f.write_str("the spatial error estimate integrates equilibrium from a free beam end, and both ends are supported")
            }
        }
    }
}

impl std::error::Error for IndicatorError {}

/// The fields of an element at one place, for (11.1)-(11.3).
struct Sample {
    r: Vec3,
    rot: Mat3,
    /// Distributed force (global, per length): gravity minus translational inertia (11.1).
    force: Vec3,
    /// Distributed moment about the centre line (global, per length): the moment of gravity
    /// at an offset centre of mass minus the rotational inertia (11.1).
    moment: Vec3,
}

/// What one element needs to be sampled anywhere along it.
struct ElementFields<'a> {
    model: &'a BeamModel,
    element: &'a Element,
    state: &'a BeamState,
    nodes_xi: Vec<f64>,
    points_xi: Vec<f64>,
    /// Element frame at the first node, and the rotation vectors of the other nodes from it.
    q_ref: Quat,
    theta: Vec<Vec3>,
    /// Per integration point: the discrete resultants (global), (8.8), and the line loads
    /// (global, per length).
    resultants: Vec<(Vec3, Vec3)>,
    line: Vec<(Vec3, Vec3)>,
    gravity: Vec3,
}

impl<'a> ElementFields<'a> {
    fn new(model: &'a BeamModel, state: &'a BeamState, index: usize, line: Vec<(Vec3, Vec3)>) -> Self {
        let element = &model.elements[index];
        let disc = model.spec().discretisation;
        let frame = |a: usize| {
            let q = state.nodes[element.nodes[a]].q;
            match &element.offsets[a] {
                Some(c) => q * quat_from_matrix(c),
                None => q,
            }
        };
        let q_ref = frame(0);
        let theta = (0..element.nodes.len()).map(|a| quat_log(&(q_ref.conjugate() * frame(a)))).collect();
        let resultants = (0..element.weight.len())
            .map(|g| {
                let pi = element.first_point + g;
                let (p, r) = (&state.points[pi], &model.points[pi]);
                let (ng, mg) = model.point_section(pi).stress_f64(&(p.gamma - r.gamma0), &(p.kappa - r.kappa0));
                let rg = rot(&p.q);
                (rg * ng, rg * mg)
            })
            .collect();
        ElementFields {
            model,
            element,
            state,
            nodes_xi: node_positions(disc.order, disc.placement),
            points_xi: gauss_legendre(element.weight.len()).0,
            q_ref,
            theta,
            resultants,
            line,
            gravity: model.gravity(),
        }
    }

    /// The element's integration point nearest to `xi` (its section is used there).
    fn nearest_point(&self, xi: f64) -> usize {
        let mut best = 0;
        for (g, x) in self.points_xi.iter().enumerate() {
            if (x - xi).abs() < (self.points_xi[best] - xi).abs() {
                best = g;
            }
        }
        best
    }

    /// Position, frame and the distributed loads of (11.1) at `xi`.
    fn sample(&self, xi: f64) -> Sample {
        let e = self.element;
        let (shape, _) = lagrange_basis(&self.nodes_xi, xi);
        let (mut r, mut acc, mut om, mut alpha, mut theta) =
            (Vec3::zeros(), Vec3::zeros(), Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
        for (a, &node) in e.nodes.iter().enumerate() {
            let s = shape[a];
            let n = &self.state.nodes[node];
            let to_element = |w: Vec3| e.offsets[a].as_ref().map_or(w, |c| c.transpose() * w);
            r += n.r * s;
            acc += n.a * s;
            om += to_element(n.omega) * s;
            alpha += to_element(n.alpha) * s;
            theta += self.theta[a] * s;
        }
        let q = self.q_ref * quat_exp(&theta);
        let rq = rot(&q);
        let section = self.model.point_section(e.first_point + self.nearest_point(xi));
        let m = section.rho_a();
        // (1.13): inertia of the section, gravity at the centre of mass
        let mut force = (self.gravity - acc) * m;
        let mut moment_material = -(section.inertia_times_f64(&alpha) + om.cross(&section.inertia_times_f64(&om)));
        if let Some(c) = section.offset() {
            force -= rq * (alpha.cross(&c) + om.cross(&om.cross(&c))) * m;
            moment_material -= c.cross(&(rq.transpose() * acc)) * m;
            moment_material += c.cross(&(rq.transpose() * self.gravity)) * m;
        }
        let mut moment = rq * moment_material;
        if !self.line.is_empty() {
            let (weights, _) = lagrange_basis(&self.points_xi, xi);
            for (w, (f, mo)) in weights.iter().zip(&self.line) {
                force += f * *w;
                moment += mo * *w;
            }
        }
        Sample { r, rot: rq, force, moment }
    }

    /// The tangent `R Gamma` (global) at `xi`: the interpolated frame (8.7) times the strain
    /// interpolated through the integration points.
    fn tangent(&self, xi: f64) -> Vec3 {
        let (weights, _) = lagrange_basis(&self.points_xi, xi);
        let gamma: Vec3 =
            weights.iter().enumerate().map(|(g, w)| self.state.points[self.element.first_point + g].gamma * *w).sum();
        self.sample(xi).rot * gamma
    }

    /// The quadrature defect of the element's chord (11.6): the chord of the discrete solution
    /// is the Gauss rule of its integration points applied to the tangent, exactly; the same
    /// tangent field integrated by a rule of 2P + 4 points, minus that.
    fn chord_defect(&self) -> Vec3 {
        let half = 0.5 * self.element.length;
        let (wg, hw) = gauss_legendre(2 * self.nodes_xi.len() + 2);
        let fine: Vec3 = wg.iter().zip(&hw).map(|(x, w)| self.tangent(*x) * (*w * half)).sum();
        let (_, pw) = gauss_legendre(self.points_xi.len());
        let coarse: Vec3 = self.points_xi.iter().zip(&pw).map(|(x, w)| self.tangent(*x) * (*w * half)).sum();
        fine - coarse
    }

    /// The position interpolated through its values at the integration points, at `xi`.
    fn points_interpolant(&self, xi: f64) -> Vec3 {
        let (weights, _) = lagrange_basis(&self.points_xi, xi);
        let mut r = Vec3::zeros();
        for (g, w) in weights.iter().enumerate() {
            let rg: Vec3 =
                self.element.nodes.iter().enumerate().map(|(a, &n)| self.state.nodes[n].r * self.element.shape[g][a]).sum();
            r += rg * *w;
        }
        r
    }

    /// The discrete resultants (global) at `xi`, (8.8).
    fn resultants(&self, xi: f64) -> (Vec3, Vec3) {
        let (weights, _) = lagrange_basis(&self.points_xi, xi);
        let (mut n, mut m) = (Vec3::zeros(), Vec3::zeros());
        for (w, (ng, mg)) in weights.iter().zip(&self.resultants) {
            n += ng * *w;
            m += mg * *w;
        }
        (n, m)
    }
}

/// Force and moment about the global origin accumulated from the free end (11.2).
#[derive(Clone, Copy)]
struct Accumulated {
    force: Vec3,
    moment: Vec3,
}

impl Accumulated {
    fn add_point(&mut self, r: Vec3, w: &Wrench) {
        self.force += w.force;
        self.moment += w.moment + r.cross(&w.force);
    }
}

/// The point loads at time `t`, global, summed per node.
fn nodal_loads(model: &BeamModel, state: &BeamState, loads: &[PointLoad], t: f64) -> Vec<Wrench> {
    let mut out = vec![Wrench::zero(); model.node_count()];
    for l in loads {
        let w = l.at(t);
        let (f, m) = if l.follower {
            let r = rot(&state.nodes[l.node].q);
            (r * w.force, r * w.moment)
        } else {
            (w.force, w.moment)
        };
        out[l.node].force += f;
        out[l.node].moment += m;
    }
    out
}

/// The line loads at time `t` at every integration point (global, per length).
fn point_line_loads(model: &BeamModel, state: &BeamState, lines: &[LineLoad], t: f64) -> Vec<(Vec3, Vec3)> {
    let mut out = vec![(Vec3::zeros(), Vec3::zeros()); model.points.len()];
    for l in lines {
        let values = l.at(t);
        for &(pi, k, s) in &l.points {
            let lo = &values[k];
            let hi = values.get(k + 1).unwrap_or(lo);
            let (mut f, mut m) = (lo.force * (1.0 - s) + hi.force * s, lo.moment * (1.0 - s) + hi.moment * s);
            if l.follower {
                let r = rot(&state.points[pi].q);
                f = r * f;
                m = r * m;
            }
            out[pi].0 += f;
            out[pi].1 += m;
        }
    }
    out
}

/// The spatial error indicator of `state` (docs/theory.md (11.1)-(11.5)), with the point
/// loads and line loads acting at the state's time.
///
/// The equilibrium resultants start from the beam's last node if it is free, else from its
/// first; elements beyond the first support met are not covered (`None`).
/// Damping stresses are not part of the resultants compared: with damping the estimate also
/// sees the damping forces (an over-estimate of the order of the damping's share of the stress).
pub fn spatial_estimate(
    model: &BeamModel,
    state: &BeamState,
    loads: &[PointLoad],
    lines: &[LineLoad],
) -> Result<SpatialEstimate, IndicatorError> {
    let last = model.last_node();
    let (free_end, from_end) = if model.support[last].is_none() {
        (last, true)
    } else if model.support[0].is_none() {
        (0, false)
    } else {
        return Err(IndicatorError::NoFreeEnd);
    };
    let t = state.time;
    let nodal = nodal_loads(model, state, loads, t);
    let line = if lines.is_empty() { Vec::new() } else { point_line_loads(model, state, lines, t) };
    let order: Vec<usize> =
        if from_end { (0..model.elements.len()).rev().collect() } else { (0..model.elements.len()).collect() };
    let p = model.spec().discretisation.order;
    // Simpson's rule over 2P intervals (11.3); each interval integrated by P + 2 Gauss points
    // (11.2), exact for the polynomial parts of the integrands.
    let intervals = 2 * p;
    let (gx, gw) = gauss_legendre(p + 2);
    let sign = if from_end { 1.0 } else { -1.0 };
    let mut acc = Accumulated { force: Vec3::zeros(), moment: Vec3::zeros() };
    let mut elements = vec![None; model.elements.len()];
    let reference = BeamState::reference(model);
    for &ei in &order {
        let e = &model.elements[ei];
        let np = e.nodes.len();
        // the node the integration enters the element through, and the one it leaves through
        let (enter, leave) = if from_end { (np - 1, 0) } else { (0, np - 1) };
        // a support inside the element, or where it is entered, ends the covered part
        if e.nodes.iter().enumerate().any(|(a, &n)| a != leave && model.support[n].is_some()) {
            break;
        }
        let line_e = if line.is_empty() { Vec::new() } else { line[e.first_point..e.first_point + e.weight.len()].to_vec() };
        let fields = ElementFields::new(model, state, ei, line_e);
        let compliance: Vec<Mat6> = (0..e.weight.len())
            .map(|g| model.point_section(e.first_point + g).stiffness_matrix().try_inverse().unwrap_or_else(Mat6::zeros))
            .collect();
        acc.add_point(state.nodes[e.nodes[enter]].r, &nodal[e.nodes[enter]]);
        let half = 0.5 * e.length;
        // samples from the entering end: xi_k = +-(1 - 2k / intervals)
        let xi_at = |k: usize| sign * (1.0 - 2.0 * k as f64 / intervals as f64);
        let (mut energy, mut dual_error) = (0.0, 0.0);
        let mut interior = 1; // next interior node (in the order of integration) not yet passed
        for k in 0..=intervals {
            let xi = xi_at(k);
            if k > 0 {
                let x0 = xi_at(k - 1);
                let jac = half * 0.5 * (x0 - xi).abs();
                for (x, w) in gx.iter().zip(&gw) {
                    let s = fields.sample(0.5 * (x0 + xi) + 0.5 * (xi - x0) * x);
                    acc.force += s.force * (w * jac);
                    acc.moment += (s.r.cross(&s.force) + s.moment) * (w * jac);
                }
                // interior nodes passed in this interval
                while interior < np - 1 {
                    let a = if from_end { np - 1 - interior } else { interior };
                    let xa = fields.nodes_xi[a];
                    if (from_end && xa < xi) || (!from_end && xa > xi) {
                        break;
                    }
                    acc.add_point(state.nodes[e.nodes[a]].r, &nodal[e.nodes[a]]);
                    interior += 1;
                }
            }
            let s = fields.sample(xi);
            // (11.2): resultants in equilibrium with the part beyond the sample
            let n_eq = acc.force * sign;
            let m_eq = (acc.moment - s.r.cross(&acc.force)) * sign;
            let (n_h, m_h) = fields.resultants(xi);
            let rt = s.rot.transpose();
            let d = Vector6::from_iterator((rt * (n_eq - n_h)).iter().chain((rt * (m_eq - m_h)).iter()).copied());
            let c_inv = &compliance[fields.nearest_point(xi)];
            let density = d.dot(&(c_inv * d));
            // the dual problems: a unit force e_j at the free end; their equilibrium moment
            // (r_free - r) x e_j against its interpolation through the integration points (11.4)
            let dr = s.r - fields.points_interpolant(xi);
            let mut dual = 0.0;
            for j in 0..3 {
                let dg = Vector6::from_iterator(Vec3::zeros().iter().chain((rt * dr.cross(&Vec3::ith(j, 1.0))).iter()).copied());
                dual += dg.dot(&(c_inv * dg));
            }
            let simpson = if k == 0 || k == intervals {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            energy += simpson * density;
            dual_error += simpson * dual;
        }
        // Simpson's weights: (2 / intervals) / 3 in xi, times L_e / 2
        let weight = 2.0 / intervals as f64 / 3.0 * half;
        elements[ei] = Some(ElementEstimate {
            error_energy: 0.5 * energy * weight,
            dual_error: dual_error * weight,
            // less the defect of the reference configuration (nonzero on curved segments: the
            // exact reference positions are not the quadrature of their tangent)
            chord_defect: fields.chord_defect() - ElementFields::new(model, &reference, ei, Vec::new()).chord_defect(),
        });
    }
    let (mut energy_sum, mut dual_sum, mut chord) = (0.0, 0.0, Vec3::zeros());
    for e in elements.iter().flatten() {
        energy_sum += e.error_energy;
        dual_sum += e.dual_error;
        chord += e.chord_defect;
    }
    let stress_part = (2.0 * energy_sum * dual_sum).sqrt();
    let chord_part = chord.norm();
    // (11.7)
    let estimate = (stress_part + chord_part) / model.total_length();
    Ok(SpatialEstimate { elements, free_end, stress_part, chord_part, estimate })
}

/// The unit quaternion of a rotation matrix (the kink offsets are stored as matrices).
fn quat_from_matrix(c: &Mat3) -> Quat {
    let r = nalgebra::Rotation3::from_matrix_unchecked(*c);
    let u = nalgebra::UnitQuaternion::from_rotation_matrix(&r);
    *u.quaternion()
}
