//! Beam model: reference geometry, sections, discretisation and supports.
//!
//! A [`ModelSpec`] is plain data written by the user; [`BeamModel::build`] checks it and
//! produces the immutable finite-element model (nodes, elements, integration points and their
//! reference frames, and the table of built cross-sections the points refer to) that a
//! simulation runs on.

use crate::math::{left_integral, quat_exp, rot, Mat3, Quat, Vec3};
use crate::section::{check_stations, section_at, twist_at, CrossSection, Damping};
pub use crate::section::{Section, SectionData, Station, StationProblem};
use crate::shape::{gauss_legendre, lagrange_basis, node_positions, NodePlacement};
use serde::{Deserialize, Serialize};
use std::fmt;

/// One piece of the reference geometry with constant reference curvature.
///
/// The material frame along the segment is `R(s) = R_start exp(s [K0]x)`, the centre line is
/// tangent to the first material axis. `curvature = 0` is a straight segment, `(tau, 0, 0)` a
/// straight pretwisted one, `(0, 0, 1/R)` a circular arc bending about material axis 3, and any
/// combination a helix.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    /// Arc length of the segment.
    pub length: f64,
    /// Reference curvature K0 in material components (twist rate first).
    pub curvature: [f64; 3],
    /// Absolute material frame at the start of the segment. `None` continues smoothly from the
    /// end of the previous segment (or the geometry's initial frame); a frame that differs
    /// from the previous end frame makes a rigid kink at the junction node.
    pub start_frame: Option<[f64; 4]>,
    /// Number of finite elements on this segment.
    pub elements: usize,
    /// Section properties of the whole segment (the diagonal short form; not used when
    /// `stations` are given).
    pub section: Section,
    /// Sections and initial twist along the segment (empty: `section` everywhere, no twist).
    /// The first at 0, the last at 1, in increasing order; linear in between.
    #[serde(default)]
    pub stations: Vec<Station>,
    /// Per-strain damping coefficients mu1..mu6 (s) of this segment (BeamDyn's, quatbeam's
    /// strain order); `None` uses `ModelSpec::damping` for all six.
    #[serde(default)]
    pub damping: Option<[f64; 6]>,
}

impl Segment {
    /// A straight segment.
    pub fn straight(length: f64, elements: usize, section: Section) -> Self {
        Segment { length, curvature: [0.0; 3], start_frame: None, elements, section, stations: Vec::new(), damping: None }
    }

    /// A circular arc of the given radius through `angle` (rad), bending about the material axis
    /// `bend_axis` (material components, perpendicular to axis 1; normalised here).
    pub fn arc(radius: f64, angle: f64, bend_axis: [f64; 3], elements: usize, section: Section) -> Self {
        let a = Vec3::from(bend_axis);
        let a = if a.norm() > 0.0 { a / a.norm() } else { a };
        let k = a / radius;
        Segment {
            length: radius * angle,
            curvature: [k.x, k.y, k.z],
            start_frame: None,
            elements,
            section,
            stations: Vec::new(),
            damping: None,
        }
    }

    /// Adds a linear pretwist (rad per unit length) about the centre line.
    pub fn with_pretwist(mut self, rate: f64) -> Self {
        self.curvature[0] += rate;
        self
    }

    /// Sections and twist given at stations (replacing `section`).
    pub fn with_stations(mut self, stations: Vec<Station>) -> Self {
        self.stations = stations;
        self
    }

    /// Per-strain damping coefficients mu1..mu6 (s).
    pub fn with_damping(mut self, mu: [f64; 6]) -> Self {
        self.damping = Some(mu);
        self
    }

    /// Checks length, element count, curvature, section, stations and damping of segment `si`.
    fn check(&self, si: usize) -> Result<(), ModelError> {
        if !(self.length.is_finite() && self.length > 0.0) {
            return Err(ModelError::BadLength { segment: si, value: self.length });
        }
        if self.elements == 0 {
            return Err(ModelError::NoElements { segment: si });
        }
        if self.curvature.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::BadGeometry { what: "curvature is not finite", segment: Some(si) });
        }
        if let Some(mu) = self.damping {
            if let Some(&v) = mu.iter().find(|v| !v.is_finite() || **v < 0.0) {
                return Err(ModelError::BadParameter { name: "damping coefficient mu", value: v });
            }
        }
        if !self.stations.is_empty() {
            return check_stations(&self.stations).map_err(|(station, problem)| ModelError::BadStation {
                segment: si,
                station,
                problem,
            });
        }
        self.section.check().map_err(|b| ModelError::BadSection { segment: si, property: b.property, value: b.value })
    }

    /// Twist angle and rate at fraction `f` (zero without stations).
    fn twist(&self, f: f64) -> (f64, f64) {
        twist_at(&self.stations, self.length, f)
    }

    /// Fixes the material frame at the start of this segment (w, x, y, z; normalised on build).
    pub fn with_start_frame(mut self, q: Quat) -> Self {
        self.start_frame = Some([q.w, q.i, q.j, q.k]);
        self
    }
}

/// The reference geometry: a chain of segments starting at `origin` with `initial_frame`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Geometry {
    /// Position of the first node.
    pub origin: [f64; 3],
    /// Material frame at the origin (w, x, y, z), material to global. Axis 1 is the tangent.
    pub initial_frame: [f64; 4],
    /// The segments, in order along the beam.
    pub segments: Vec<Segment>,
}

/// Element interpolation and quadrature.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Discretisation {
    /// Lagrange order P of every element (1..=6): P + 1 nodes per element.
    pub order: usize,
    /// Where the element nodes sit.
    pub placement: NodePlacement,
    /// Gauss-Legendre points per element; `None` is reduced integration (P points), the
    /// default, since full integration shear-locks for P = 1, 2.
    pub quadrature_points: Option<usize>,
}

impl Default for Discretisation {
    fn default() -> Self {
        Discretisation { order: 2, placement: NodePlacement::Equispaced, quadrature_points: None }
    }
}

/// A node of the model named by its place in the geometry, resolved on build.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum NodeRef {
    /// The first node (start of the first segment).
    Start,
    /// The last node (end of the last segment).
    End,
    /// The node at the end of segment `i` (the junction with segment `i + 1`).
    SegmentEnd(usize),
    /// A node by its global index.
    Index(usize),
}

/// How a node is held.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum SupportKind {
    /// Position and rotation fixed.
    Clamped,
    /// Velocity and angular velocity prescribed by the caller at every step.
    Driven,
}

/// Everything that defines a beam model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModelSpec {
    /// Reference geometry and sections.
    pub geometry: Geometry,
    /// Element order, node placement and quadrature.
    pub discretisation: Discretisation,
    /// Supported nodes; every other node is free.
    pub supports: Vec<(NodeRef, SupportKind)>,
    /// Gravitational acceleration (global, m/s^2); loads every segment with rhoA g.
    pub gravity: [f64; 3],
    /// Stiffness-proportional (Kelvin-Voigt) damping time constant eta (s):
    /// N += eta C_N dGamma/dt, M += eta C_M dK/dt. Zero for none.
    pub damping: f64,
}

/// A model that cannot be built, with what is wrong and where.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    /// The geometry has no segment.
    NoSegments,
    /// A segment length is not finite and positive.
    BadLength { segment: usize, value: f64 },
    /// A segment has no element.
    NoElements { segment: usize },
    /// A curvature, frame or origin component is not finite, or a frame is zero.
    BadGeometry { what: &'static str, segment: Option<usize> },
    /// A section property is not finite, or not positive where it must be.
    BadSection { segment: usize, property: &'static str, value: f64 },
    /// Element order outside 1..=6.
    BadOrder { order: usize },
    /// Quadrature points outside 1..=10.
    BadQuadrature { points: usize },
    /// A node reference that names no node.
    BadNode { node: NodeRef },
    /// Two supports on one node.
    DuplicateSupport { node: usize },
    /// Damping or gravity not finite, or negative damping.
    BadParameter { name: &'static str, value: f64 },
    /// A station of a segment with bad data (index from 0 in the segment's list).
    BadStation { segment: usize, station: usize, problem: StationProblem },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::NoSegments => write!(f, "the geometry has no segment"),
            ModelError::BadLength { segment, value } => {
                write!(f, "segment {segment}: length = {value} must be finite and > 0")
            }
            ModelError::NoElements { segment } => write!(f, "segment {segment}: elements must be >= 1"),
            ModelError::BadGeometry { what, segment: Some(s) } => write!(f, "segment {s}: {what}"),
            ModelError::BadGeometry { what, segment: None } => write!(f, "geometry: {what}"),
            ModelError::BadSection { segment, property, value } => write!(
                f,
                "segment {segment}: {property} = {value} must be finite and {}",
                if property.starts_with("rho") { ">= 0" } else { "> 0" }
            ),
            ModelError::BadOrder { order } => write!(f, "element order = {order} must be in 1..=6"),
            ModelError::BadQuadrature { points } => {
                write!(f, "quadrature points = {points} must be in 1..=10")
            }
            ModelError::BadNode { node } => write!(f, "{node:?} names no node of the model"),
            ModelError::DuplicateSupport { node } => write!(f, "node {node} has two supports"),
            ModelError::BadParameter { name, value } => write!(f, "{name} = {value} is not allowed"),
            ModelError::BadStation { segment, station, problem } => write!(f, "segment {segment}, station {station}: {problem}"),
        }
    }
}

impl std::error::Error for ModelError {}

/// One element of the built model.
#[derive(Clone, Debug)]
pub struct Element {
    /// Global node indices, P + 1 of them, in order along the element.
    pub nodes: Vec<usize>,
    /// Reference length of the element.
    pub length: f64,
    /// Segment the element belongs to.
    pub segment: usize,
    /// Constant offset c_{e,a} per element node (element frame = node frame * offset), as a
    /// rotation matrix; `None` where it is the identity (everywhere but at kinks).
    pub offsets: Vec<Option<Mat3>>,
    /// Shape functions at the integration points: `shape[g][a]`.
    pub shape: Vec<Vec<f64>>,
    /// Derivatives d/dx (physical) of the shape functions at the integration points.
    pub shape_dx: Vec<Vec<f64>>,
    /// Quadrature weight times the Jacobian L_e/2, per integration point.
    pub weight: Vec<f64>,
    /// Index of the element's first integration point in the model-wide list.
    pub first_point: usize,
}

/// Reference data of one integration point.
#[derive(Clone, Debug)]
pub struct PointRef {
    /// Reference material frame.
    pub q0: Quat,
    /// Reference tangent r'(x) (global).
    pub dr0: Vec3,
    /// Reference strains Gamma0 (= e1) and curvature K0 (material).
    pub gamma0: Vec3,
    /// Reference curvature (material).
    pub kappa0: Vec3,
    /// Index of the point's cross-section in [`BeamModel::sections`].
    pub section: usize,
}

/// The built, immutable finite-element model.
#[derive(Clone, Debug)]
pub struct BeamModel {
    spec: ModelSpec,
    /// Reference node positions.
    pub node_x0: Vec<Vec3>,
    /// Reference node frames (material to global).
    pub node_q0: Vec<Quat>,
    /// Elements in order along the beam.
    pub elements: Vec<Element>,
    /// Integration points of all elements, element by element.
    pub points: Vec<PointRef>,
    /// Built cross-sections: one per uniform segment (shared by its points), one per
    /// integration point of a segment with stations; points refer to them by index.
    pub sections: Vec<CrossSection>,
    /// Support per node (None = free).
    pub support: Vec<Option<SupportKind>>,
    /// Segment end nodes (index of the last node of segment i).
    pub segment_end: Vec<usize>,
}

impl BeamModel {
    /// Checks the specification and builds nodes, elements and integration points.
    pub fn build(spec: &ModelSpec) -> Result<Self, ModelError> {
        let geo = &spec.geometry;
        if geo.segments.is_empty() {
            return Err(ModelError::NoSegments);
        }
        let disc = spec.discretisation;
        if !(1..=6).contains(&disc.order) {
            return Err(ModelError::BadOrder { order: disc.order });
        }
        let ngp = disc.quadrature_points.unwrap_or(disc.order);
        if !(1..=10).contains(&ngp) {
            return Err(ModelError::BadQuadrature { points: ngp });
        }
        if !spec.damping.is_finite() || spec.damping < 0.0 {
            return Err(ModelError::BadParameter { name: "damping", value: spec.damping });
        }
        for (i, g) in spec.gravity.iter().enumerate() {
            if !g.is_finite() {
                let name = ["gravity.x", "gravity.y", "gravity.z"][i];
                return Err(ModelError::BadParameter { name, value: *g });
            }
        }
        if geo.origin.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::BadGeometry { what: "origin is not finite", segment: None });
        }
        let mut frame = unit_frame(geo.initial_frame, None)?;
        let mut pos = Vec3::from(geo.origin);
        if let Some(seg) = geo.segments.first() {
            seg.check(0)?;
            // The first node carries the material frame of the beam's start (its twist).
            frame *= quat_exp(&(Vec3::x() * seg.twist(0.0).0));
        }

        let p = disc.order;
        let xi_nodes = node_positions(p, disc.placement);
        let (xi_g, w_g) = gauss_legendre(ngp);
        let mut node_x0 = vec![pos];
        let mut node_q0 = vec![frame];
        let mut elements = Vec::new();
        let mut points = Vec::new();
        let mut segment_end = Vec::new();
        let mut sections = Vec::with_capacity(geo.segments.len());

        for (si, seg) in geo.segments.iter().enumerate() {
            seg.check(si)?;
            let damping = match seg.damping {
                Some(mu) => Damping::PerStrain(mu),
                None => Damping::Uniform(spec.damping),
            };
            let uniform = seg.stations.is_empty().then(|| {
                sections.push(CrossSection::from_section(&seg.section, &damping));
                sections.len() - 1
            });
            // The untwisted frame of the segment's start (docs/theory.md (2.1), (2.1b)).
            let start_frame = match seg.start_frame {
                Some(q) => unit_frame(q, Some(si))?,
                None if si == 0 => unit_frame(geo.initial_frame, None)?,
                None => frame * quat_exp(&(Vec3::x() * -seg.twist(0.0).0)),
            };
            // Offset of this segment's frame relative to the junction node's frame.
            let junction = node_x0.len() - 1;
            let offset = node_q0[junction].conjugate() * start_frame * quat_exp(&(Vec3::x() * seg.twist(0.0).0));
            let kinked = (offset.w.abs() - 1.0).abs() > 1e-15;
            let k0 = Vec3::from(seg.curvature);
            let le = seg.length / seg.elements as f64;
            // position, material frame and reference curvature at arc length s (2.1), (2.1b)
            let at = |s: f64| -> (Vec3, Quat, Vec3) {
                let r = pos + rot(&start_frame) * (left_integral(&k0, s) * Vec3::x());
                let (tw, rate) = seg.twist(s / seg.length);
                if seg.stations.is_empty() {
                    return (r, start_frame * quat_exp(&(k0 * s)), k0);
                }
                let q = start_frame * quat_exp(&(k0 * s)) * quat_exp(&(Vec3::x() * tw));
                let kappa = crate::math::exp_map_matrix(&(Vec3::x() * tw)).transpose() * k0 + Vec3::x() * rate;
                (r, q, kappa)
            };
            for e in 0..seg.elements {
                let s0 = e as f64 * le;
                let mut nodes = Vec::with_capacity(p + 1);
                let mut offsets = vec![None; p + 1];
                nodes.push(node_x0.len() - 1);
                if e == 0 && kinked {
                    offsets[0] = Some(rot(&offset));
                }
                for xi in xi_nodes.iter().skip(1) {
                    let (r, q, _) = at(s0 + (xi + 1.0) * 0.5 * le);
                    node_x0.push(r);
                    node_q0.push(q);
                    nodes.push(node_x0.len() - 1);
                }
                let mut shape = Vec::with_capacity(ngp);
                let mut shape_dx = Vec::with_capacity(ngp);
                let mut weight = Vec::with_capacity(ngp);
                let first_point = points.len();
                for (g, &xg) in xi_g.iter().enumerate() {
                    let (n, dn) = lagrange_basis(&xi_nodes, xg);
                    shape.push(n);
                    shape_dx.push(dn.iter().map(|d| d * 2.0 / le).collect());
                    weight.push(w_g[g] * 0.5 * le);
                    let sg = s0 + (xg + 1.0) * 0.5 * le;
                    let (_, q, kappa0) = at(sg);
                    let section = uniform.unwrap_or_else(|| {
                        sections.push(section_at(&seg.stations, sg / seg.length, &damping));
                        sections.len() - 1
                    });
                    points.push(PointRef { q0: q, dr0: rot(&q) * Vec3::x(), gamma0: Vec3::x(), kappa0, section });
                }
                elements.push(Element { nodes, length: le, segment: si, offsets, shape, shape_dx, weight, first_point });
            }
            let (end_r, end_q, _) = at(seg.length);
            pos = end_r;
            frame = end_q;
            segment_end.push(node_x0.len() - 1);
        }

        let nn = node_x0.len();
        let mut support = vec![None; nn];
        let model_stub = (nn, &segment_end);
        for (nref, kind) in &spec.supports {
            let idx = resolve_node(*nref, model_stub.0, model_stub.1)?;
            if support[idx].is_some() {
                return Err(ModelError::DuplicateSupport { node: idx });
            }
            support[idx] = Some(*kind);
        }
        Ok(BeamModel { spec: spec.clone(), node_x0, node_q0, elements, points, sections, support, segment_end })
    }

    /// The specification the model was built from.
    pub fn spec(&self) -> &ModelSpec {
        &self.spec
    }
    /// Number of nodes.
    pub fn node_count(&self) -> usize {
        self.node_x0.len()
    }
    /// Index of the last node.
    pub fn last_node(&self) -> usize {
        self.node_x0.len() - 1
    }
    /// Global index of a named node.
    pub fn node(&self, node: NodeRef) -> Result<usize, ModelError> {
        resolve_node(node, self.node_count(), &self.segment_end)
    }
    /// Cross-section of integration point `point` (model-wide index).
    #[inline(always)]
    pub fn point_section(&self, point: usize) -> &CrossSection {
        &self.sections[self.points[point].section]
    }
    /// Per node, the largest (c / l)^2 over the integration points of its elements: c the
    /// fastest translational wave speed of the point's section
    /// ([`CrossSection::translational_wave_speed_squared`]), l the element's node spacing L_e / P.
    /// A step of length h with h^2 (c / l)^2 > 1 does not resolve that wave across a node
    /// spacing: the stiffness, not the inertia, dominates the node's translational block of the
    /// Newton matrix (docs/theory.md (6.5h)).
    pub fn node_wave_rates(&self) -> Vec<f64> {
        let mut rates = vec![0.0f64; self.node_count()];
        let order = self.spec.discretisation.order as f64;
        for e in &self.elements {
            let l = e.length / order;
            let c2 = (0..e.weight.len())
                .map(|g| self.point_section(e.first_point + g).translational_wave_speed_squared())
                .fold(0.0, f64::max);
            for &n in &e.nodes {
                rates[n] = rates[n].max(c2 / (l * l));
            }
        }
        rates
    }
    /// Total reference length.
    pub fn total_length(&self) -> f64 {
        self.spec.geometry.segments.iter().map(|s| s.length).sum()
    }
    /// Gravity vector.
    pub fn gravity(&self) -> Vec3 {
        Vec3::from(self.spec.gravity)
    }
    /// Damping time constant.
    pub fn damping(&self) -> f64 {
        self.spec.damping
    }
    /// Rotation matrix of the reference frame of the element at its local node `a`.
    pub fn element_offset(&self, element: usize, a: usize) -> Option<&Mat3> {
        self.elements[element].offsets[a].as_ref()
    }
}

fn resolve_node(node: NodeRef, nn: usize, segment_end: &[usize]) -> Result<usize, ModelError> {
    let idx = match node {
        NodeRef::Start => Some(0),
        NodeRef::End => Some(nn - 1),
        NodeRef::SegmentEnd(i) => segment_end.get(i).copied(),
        NodeRef::Index(i) => (i < nn).then_some(i),
    };
    idx.ok_or(ModelError::BadNode { node })
}

fn unit_frame(q: [f64; 4], segment: Option<usize>) -> Result<Quat, ModelError> {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    if !n.is_finite() || n == 0.0 {
        return Err(ModelError::BadGeometry { what: "frame quaternion is zero or not finite", segment });
    }
    Ok(Quat::new(q[0] / n, q[1] / n, q[2] / n, q[3] / n))
}

/// Frame that maps material axis 1 onto the unit vector `d`, with the smallest rotation from the
/// identity (a convenience for straight beams given by a direction).
pub fn frame_along(d: Vec3) -> Quat {
    let d = d / d.norm();
    let e1 = Vec3::x();
    let c = e1.dot(&d);
    if c < -1.0 + 1e-12 {
        // Half turn about axis 3 maps e1 to -e1.
        return Quat::new(0.0, 0.0, 0.0, 1.0);
    }
    let axis = e1.cross(&d);
    let s = axis.norm();
    if s < 1e-300 {
        return Quat::new(1.0, 0.0, 0.0, 0.0);
    }
    let angle = s.atan2(c);
    quat_exp(&(axis / s * angle))
}
