//! A scene's parameter values → [`ModelSpec`] + [`SolverSettings`] and the run's set-up
//! (time scheme, static or dynamic, maxStep, load steps, ports, loads, initial motion), every
//! value checked against its rule with a [`ParamError`] naming the parameter and the value.

use super::material::{resultants, ShapeSize};
use crate::math::{quat_exp, Quat, Vec3};
use crate::model::{
    frame_along, Discretisation, Geometry, ModelSpec, NodeRef, Section, SectionData, Segment, Station, SupportKind,
};
use crate::profile::{Profile, Term, TimeFunction};
use crate::scene::interface::number;
use crate::scene::{At, CrossShape, Frame, ParamValue, Placement, Rule, Scene, SectionForm, Shape, Shear, Support, Table, P, V3};
use crate::scene::{Scheduled, TimeTable};
use crate::shape::NodePlacement;
use crate::simulation::{ErrorControl, Scheme, SolverSettings, ERROR_TOLERANCE_RANGE};
use crate::station::Place;
use std::fmt;
use std::sync::Arc;
use std::time::Duration;

/// What a refused value must be.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Must {
    FinitePositive,
    FiniteNonNegative,
    Finite,
    /// In (0, 1].
    UnitInterval,
    /// In the closed range.
    Range(f64, f64),
    /// Finite and at least this.
    AtLeast(f64),
    /// An integer in the closed range.
    IntRange(i32, i32),
    /// Finite, > 0 and at most half the diameter (given) of its tube.
    HalfDiameter(f64),
    /// Finite, >= 0 and at most the beam's length (given).
    WithinLength(f64),
}

impl fmt::Display for Must {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Must::FinitePositive => f.write_str("finite and > 0"),
            Must::FiniteNonNegative => f.write_str("finite and >= 0"),
            Must::Finite => f.write_str("finite"),
            Must::UnitInterval => f.write_str("in (0, 1]"),
            Must::Range(lo, hi) => write!(f, "from {} to {}", number(*lo), number(*hi)),
            Must::AtLeast(lo) => write!(f, "at least {}", number(*lo)),
            Must::IntRange(lo, hi) => write!(f, "from {lo} to {hi}"),
            Must::HalfDiameter(r) => write!(f, "finite, > 0 and at most half the tube's diameter, {}", number(*r)),
            Must::WithinLength(l) => write!(f, "from 0 to the beam's length, {}", number(*l)),
        }
    }
}

/// A parameter value the scene does not accept.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamError {
    /// The value is of another type than the parameter (Real, Integer, Boolean).
    WrongType { name: String, given: &'static str },
    /// The value breaks the parameter's rule.
    NotAllowed { name: String, value: String, must: Must },
    /// A direction vector (`base.x|y|z`) that is zero or not finite.
    Direction { base: String, value: [f64; 3] },
    /// A frame quaternion (`base.w|x|y|z`) that is zero or not finite.
    Quaternion { base: String, value: [f64; 4] },
    /// Dynamics asked for a scene with a massless section (its name, if it has one).
    Massless { section: Option<String> },
    /// The model's estimated memory ([`ModelSize::bytes`]) exceeds [`MEMORY_BUDGET`].
    TooLarge(ModelSize),
    /// `accuracy` asks for an error no row of the scene's accuracy table meets (the levels
    /// the table offers, loosest first, as text).
    AccuracyNotOffered { requested: f64, levels: String },
}

/// Most memory (bytes) a scene's model may need by [`ModelSize::bytes`]: 512 MiB.
pub const MEMORY_BUDGET: u64 = 512 << 20;
/// Estimated bytes per node: a part for every node and a part per unit of element order (the
/// band of the node-block LU and its scalar fallback, the sparse pattern, the element maps,
/// all of width ~ order). Fitted to the resident memory of built scenes (docs/reliability.md).
const NODE_BYTES: u64 = 5_600;
const NODE_BYTES_PER_ORDER: u64 = 2_900;
/// Estimated bytes per integration point (state, history, data of the element loop).
const POINT_BYTES: u64 = 700;

/// The size of a scene's model, known before anything is built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ModelSize {
    pub segments: usize,
    pub elements: usize,
    pub order: usize,
    /// Gauss points per element.
    pub quadrature: usize,
    pub nodes: usize,
    pub points: usize,
}

impl ModelSize {
    /// The size of the model `spec` defines (segments share their end nodes).
    pub fn of(spec: &ModelSpec) -> ModelSize {
        let d = &spec.discretisation;
        let elements = spec.geometry.segments.iter().map(|s| s.elements).sum::<usize>();
        let quadrature = d.quadrature_points.unwrap_or(d.order);
        ModelSize {
            segments: spec.geometry.segments.len(),
            elements,
            order: d.order,
            quadrature,
            nodes: elements * d.order + 1,
            points: elements * quadrature,
        }
    }

    /// Estimated memory of the built model, its state and its solver (an upper estimate:
    /// within 5 % of the measured resident memory where the banded solver is used, above
    /// it for larger models, which the sparse solver takes).
    pub fn bytes(&self) -> u64 {
        let per_node = NODE_BYTES + NODE_BYTES_PER_ORDER * self.order as u64;
        self.nodes as u64 * per_node + self.points as u64 * POINT_BYTES
    }

    /// Most elements in all that fit in [`MEMORY_BUDGET`] at this order and quadrature.
    pub fn max_elements(&self) -> u64 {
        let per_element =
            self.order as u64 * (NODE_BYTES + NODE_BYTES_PER_ORDER * self.order as u64) + self.quadrature as u64 * POINT_BYTES;
        MEMORY_BUDGET / per_element.max(1)
    }
}

fn bytes_text(b: u64) -> String {
    let mib = b as f64 / (1u64 << 20) as f64;
    if mib >= 1024.0 {
        format!("{:.1} GiB", mib / 1024.0)
    } else {
        format!("{mib:.0} MiB")
    }
}

/// A refused value as text: as given, unless that is long (a denormal's 324 digits).
fn value_text(x: f64) -> String {
    let plain = x.to_string();
    if plain.len() > 16 {
        number(x)
    } else {
        plain
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamError::WrongType { name, given } => write!(f, "parameter {name} has the wrong type (a {given} value was given)"),
            ParamError::NotAllowed { name, value, must } => {
                write!(f, "parameter {name} = {value} is not allowed: it must be {must}")
            }
            ParamError::Direction { base, value: [x, y, z] } => {
                write!(f, "parameters {base} = ({x}, {y}, {z}) are not allowed: the direction must be finite and non-zero")
            }
            ParamError::Quaternion { base, value: [w, x, y, z] } => {
                write!(f, "parameters {base} = ({w}, {x}, {y}, {z}) are not allowed: the quaternion must be non-zero")
            }
            ParamError::Massless { section } => {
                let which = section.as_deref().map(|n| format!("section {n}")).unwrap_or_else(|| "the section".into());
                write!(
                    f,
                    "parameter static = false is not allowed: {which} has no mass data (rhoA, rhoJ1 to rhoJ3), so this scene solves statics only"
                )
            }
            ParamError::TooLarge(s) => {
                let segments = if s.segments == 1 { "1 segment".to_owned() } else { format!("{} segments", s.segments) };
                write!(
                    f,
                    "the model is too large: {segments} with {} elements of order {} in all ({} points each) make {} nodes and {} integration points, which need about {}; the limit is {}, about {} elements at this order: use fewer elements, a lower order or fewer quadrature points",
                    s.elements,
                    s.order,
                    s.quadrature,
                    s.nodes,
                    s.points,
                    bytes_text(s.bytes()),
                    bytes_text(MEMORY_BUDGET),
                    s.max_elements()
                )
            }
            ParamError::AccuracyNotOffered { requested, levels } => write!(
                f,
                "parameter accuracy = {} is not offered: the scene's accuracy table (measured by cargo xtask tune) has the levels {levels}; request one of them or a looser error, tune the scene for it, or set accuracy = 0 and choose elements, order and maxStep yourself",
                value_text(*requested)
            ),
        }
    }
}

impl std::error::Error for ParamError {}

fn type_name(v: ParamValue) -> &'static str {
    match v {
        ParamValue::Real(_) => "Real",
        ParamValue::Integer(_) => "Integer",
        ParamValue::Boolean(_) => "Boolean",
    }
}

/// What a scene's parameter values define.
#[derive(Clone, Debug, PartialEq)]
pub struct Setup {
    pub spec: ModelSpec,
    pub settings: SolverSettings,
    /// Largest internal step (None: one internal step per communication step).
    pub max_step: Option<f64>,
    pub static_mode: bool,
    /// Static load increments per solve.
    pub load_steps: usize,
    /// The node of every port.
    pub ports: Vec<NodeRef>,
    /// Per port: Some(follower) if it carries a load.
    pub loads: Vec<Option<bool>>,
    /// Initial rigid-body motion (v0, w0, about).
    pub initial: Option<(Vec3, Vec3, Vec3)>,
    /// The place of every output station (arc length from the beam's start).
    pub stations: Vec<Place>,
    /// Every line load: its stations (fractions of the whole beam) and whether it follows.
    pub line_loads: Vec<(Vec<f64>, bool)>,
    /// The points of the scene's `<shape>` (None: no shape outputs).
    pub shape_points: Option<usize>,
    /// Per port: its scheduled load (force, moment) or drive (velocity, angular velocity).
    pub schedules: Vec<Option<Arc<Profile>>>,
}

impl Setup {
    /// Error-controlled steps at the host's relative tolerance, if it set one (clamped into
    /// [`ERROR_TOLERANCE_RANGE`]), over the experiment's duration if it is known (the
    /// accumulated estimate is then the tolerance at its end), else per second
    /// (docs/accuracy.md). Replaces the scene's `stepTolerance` when that switched error
    /// control on (> 0): a host's tolerance alone does not, since on a step load into a fine
    /// mesh of a stiff beam (the default scene) the control resolves modes that fixed steps
    /// ignore, at 95 to 2400 times the steps (docs/accuracy.md, "A host's tolerance").
    pub fn use_host_tolerance(&mut self, tolerance: Option<f64>, duration: Option<f64>) {
        if self.settings.error_control.is_none() {
            return;
        }
        if let Some(t) = tolerance.filter(|t| t.is_finite() && *t > 0.0) {
            let (lo, hi) = ERROR_TOLERANCE_RANGE;
            let time_scale = duration.filter(|d| d.is_finite() && *d > 0.0).unwrap_or(1.0);
            self.settings.error_control = Some(ErrorControl { tolerance: t.clamp(lo, hi), time_scale });
        }
    }
}

/// Reads parameter values with their rules; messages name the parameter and the value.
struct Reader<'a> {
    scene: &'a Scene,
    value: &'a dyn Fn(P) -> ParamValue,
    static_mode: bool,
}

impl Reader<'_> {
    fn name(&self, p: P) -> &str {
        &self.scene.params[p].name
    }

    fn real(&self, p: P) -> Result<f64, ParamError> {
        let name = self.name(p);
        let x = match (self.value)(p) {
            ParamValue::Real(x) => x,
            other => return Err(ParamError::WrongType { name: name.to_owned(), given: type_name(other) }),
        };
        let no = |must| Err(ParamError::NotAllowed { name: name.to_owned(), value: value_text(x), must });
        match self.scene.params[p].rule {
            Rule::Positive if !(x.is_finite() && x > 0.0) => no(Must::FinitePositive),
            Rule::NonNegative if !(x.is_finite() && x >= 0.0) => no(Must::FiniteNonNegative),
            Rule::Finite if !x.is_finite() => no(Must::Finite),
            Rule::UnitInterval if !(x.is_finite() && x > 0.0 && x <= 1.0) => no(Must::UnitInterval),
            Rule::Range(lo, hi) if !(x.is_finite() && x >= lo && x <= hi) => no(Must::Range(lo, hi)),
            Rule::AtLeast(lo) if !(x.is_finite() && x >= lo) => no(Must::AtLeast(lo)),
            Rule::Mass if self.static_mode && (!x.is_finite() || x < 0.0) => no(Must::FiniteNonNegative),
            Rule::Mass if !self.static_mode && (!x.is_finite() || x <= 0.0) => no(Must::FinitePositive),
            _ => Ok(x),
        }
    }

    fn int(&self, p: P) -> Result<usize, ParamError> {
        let name = self.name(p);
        let n = match (self.value)(p) {
            ParamValue::Integer(n) => n,
            other => return Err(ParamError::WrongType { name: name.to_owned(), given: type_name(other) }),
        };
        match self.scene.params[p].rule {
            Rule::Int { lo, hi } if !(lo..=hi).contains(&n) => {
                Err(ParamError::NotAllowed { name: name.to_owned(), value: n.to_string(), must: Must::IntRange(lo, hi) })
            }
            _ => Ok(n.max(0) as usize),
        }
    }

    fn boolean(&self, p: P) -> Result<bool, ParamError> {
        match (self.value)(p) {
            ParamValue::Boolean(b) => Ok(b),
            other => Err(ParamError::WrongType { name: self.name(p).to_owned(), given: type_name(other) }),
        }
    }

    fn vec3(&self, v: &V3) -> Result<Vec3, ParamError> {
        Ok(Vec3::new(self.real(v[0])?, self.real(v[1])?, self.real(v[2])?))
    }

    /// A direction: finite and non-zero.
    fn direction(&self, v: &V3) -> Result<Vec3, ParamError> {
        let d = self.vec3(v)?;
        let n = d.norm();
        if n.is_finite() && n > 1e-300 {
            Ok(d)
        } else {
            let base = self.name(v[0]).rsplit_once('.').map_or(self.name(v[0]), |(b, _)| b).to_owned();
            Err(ParamError::Direction { base, value: [d.x, d.y, d.z] })
        }
    }

    fn frame(&self, f: &Frame) -> Result<Quat, ParamError> {
        Ok(match f {
            Frame::Axis(v) => frame_along(self.direction(v)?),
            Frame::Rotation(v) => quat_exp(&self.vec3(v)?),
            Frame::Quaternion(q) => {
                let c = [self.real(q[0])?, self.real(q[1])?, self.real(q[2])?, self.real(q[3])?];
                let n = c.iter().map(|x| x * x).sum::<f64>().sqrt();
                if !(n.is_finite() && n > 1e-300) {
                    let base = self.name(q[0]).rsplit_once('.').map_or("frame", |(b, _)| b).to_owned();
                    return Err(ParamError::Quaternion { base, value: c });
                }
                Quat::new(c[0] / n, c[1] / n, c[2] / n, c[3] / n)
            }
        })
    }
}

fn as_array(q: Quat) -> [f64; 4] {
    [q.w, q.i, q.j, q.k]
}

/// Checks every parameter value and builds what the scene defines. The first violation is
/// returned, naming the parameter and its value.
pub fn setup(scene: &Scene, value: &dyn Fn(P) -> ParamValue) -> Result<Setup, ParamError> {
    let mut r = Reader { scene, value, static_mode: false };
    let static_mode = match scene.solver.static_mode {
        Some(p) => r.boolean(p)?,
        None => false,
    };
    r.static_mode = static_mode;
    let scheme = scheme(&r)?;
    check_every_parameter(&r)?;
    if !static_mode {
        if let Some(s) = scene.sections.iter().find(|s| !s.has_mass()) {
            return Err(ParamError::Massless { section: s.name.clone() });
        }
    }
    let sv = &scene.solver;
    let mut spec = model_spec(&r)?;
    let mut settings = settings(&r, scheme)?;
    let mut max_step = sv.max_step.map(|p| r.real(p)).transpose()?;
    if let Some(row) = accuracy_row(&r)? {
        for (segment, &n) in spec.geometry.segments.iter_mut().zip(&row.elements) {
            segment.elements = n as usize;
        }
        spec.discretisation.order = row.order as usize;
        max_step = Some(row.max_step);
        settings.error_control = (row.step_tolerance > 0.0).then(|| ErrorControl::new(row.step_tolerance));
    }
    let size = ModelSize::of(&spec);
    if size.bytes() > MEMORY_BUDGET {
        return Err(ParamError::TooLarge(size));
    }
    let stations = output_stations(&r, &spec)?;
    Ok(Setup {
        spec,
        settings,
        max_step,
        static_mode,
        load_steps: sv.load_steps.map(|p| r.int(p)).transpose()?.unwrap_or(1),
        ports: scene.ports.iter().map(|p| node(p.at)).collect(),
        loads: loads(&r)?,
        initial: initial(&r)?,
        stations,
        line_loads: scene
            .line_loads
            .iter()
            .map(|l| Ok((l.at.clone(), l.follower.map(|f| r.boolean(f)).transpose()?.unwrap_or(false))))
            .collect::<Result<Vec<_>, ParamError>>()?,
        shape_points: scene.shape.map(|s| s.points),
        schedules: schedules(&r)?,
    })
}

/// The row of the scene's accuracy table that the parameter `accuracy` selects: None for 0
/// (or a scene without a table), else the cheapest row whose level is at most the request
/// (docs/tuning.md); a request no row meets is refused.
fn accuracy_row<'a>(r: &Reader<'a>) -> Result<Option<&'a crate::scene::Level>, ParamError> {
    let Some(table) = &r.scene.accuracy else { return Ok(None) };
    let requested = r.real(table.param)?;
    if requested == 0.0 {
        return Ok(None);
    }
    match table.select(requested) {
        Some(row) => Ok(Some(row)),
        None => Err(ParamError::AccuracyNotOffered { requested, levels: table.levels_text() }),
    }
}

/// Every output station as an arc length along the reference line: a fraction of the whole
/// beam's length, or an arc length within it.
fn output_stations(r: &Reader, spec: &ModelSpec) -> Result<Vec<Place>, ParamError> {
    let length: f64 = spec.geometry.segments.iter().map(|s| s.length).sum();
    r.scene
        .stations
        .iter()
        .map(|st| match st.along {
            crate::scene::Along::Fraction(p) => Ok(Place::ArcLength(r.real(p)? * length)),
            crate::scene::Along::ArcLength(p) => {
                let s = r.real(p)?;
                if s > length {
                    let name = r.name(p).to_owned();
                    return Err(ParamError::NotAllowed { name, value: value_text(s), must: Must::WithinLength(length) });
                }
                Ok(Place::ArcLength(s))
            }
        })
        .collect()
}

/// The time scheme (beta and gamma are read, and checked, only for beta-gamma).
fn scheme(r: &Reader) -> Result<Scheme, ParamError> {
    let sv = &r.scene.solver;
    Ok(match sv.scheme {
        Some(p) if r.int(p)? == 1 => {
            let beta = sv.beta.map(|p| r.real(p)).transpose()?.unwrap_or(0.5);
            let gamma = sv.gamma.map(|p| r.real(p)).transpose()?.unwrap_or(0.5);
            Scheme::BetaGamma { beta, gamma }
        }
        _ => Scheme::Midpoint,
    })
}

/// Every other parameter by its rule, in interface order (beta and gamma only matter for
/// scheme 1 and were checked then): the first violation is the one reported.
fn check_every_parameter(r: &Reader) -> Result<(), ParamError> {
    let sv = &r.scene.solver;
    for p in 0..r.scene.params.len() {
        if Some(p) == sv.beta || Some(p) == sv.gamma {
            continue;
        }
        match r.scene.params[p].start {
            ParamValue::Real(_) => {
                r.real(p)?;
            }
            ParamValue::Integer(_) => {
                r.int(p)?;
            }
            ParamValue::Boolean(_) => {
                r.boolean(p)?;
            }
        }
    }
    Ok(())
}

/// A segment's section as the core takes it: uniform, or stations along the segment.
#[derive(Clone, Debug, PartialEq)]
enum Along {
    Uniform(Section),
    Stations(Vec<Station>),
}

fn section(r: &Reader, s: &crate::scene::Section) -> Result<Along, ParamError> {
    Ok(match &s.form {
        SectionForm::Diagonal { stiffness: k, mass } => {
            let (rho_a, rho_j) = match mass {
                Some(m) => (r.real(m[0])?, [r.real(m[1])?, r.real(m[2])?, r.real(m[3])?]),
                None => (0.0, [0.0; 3]),
            };
            Along::Uniform(Section {
                ea: r.real(k[0])?,
                ga2: r.real(k[1])?,
                ga3: r.real(k[2])?,
                gj: r.real(k[3])?,
                ei2: r.real(k[4])?,
                ei3: r.real(k[5])?,
                rho_a,
                rho_j,
            })
        }
        SectionForm::Material { e, shear, rho, shape } => {
            let e = r.real(*e)?;
            let g = match shear {
                Shear::G(g) => r.real(*g)?,
                Shear::Nu(nu) => e / (2.0 * (1.0 + r.real(*nu)?)),
            };
            let rho = rho.map(|p| r.real(p)).transpose()?.unwrap_or(0.0);
            let size = match shape {
                CrossShape::Circle { diameter } => ShapeSize::Circle { diameter: r.real(*diameter)? },
                CrossShape::Tube { diameter, thickness } => {
                    let d = r.real(*diameter)?;
                    let t = r.real(*thickness)?;
                    if t > 0.5 * d {
                        let name = r.name(*thickness).to_owned();
                        return Err(ParamError::NotAllowed { name, value: value_text(t), must: Must::HalfDiameter(0.5 * d) });
                    }
                    ShapeSize::Tube { diameter: d, thickness: t }
                }
                CrossShape::Rectangle { width, height } => {
                    ShapeSize::Rectangle { width: r.real(*width)?, height: r.real(*height)? }
                }
            };
            let (k, m) = resultants(e, g, rho, size);
            Along::Uniform(Section {
                ea: k[0],
                ga2: k[1],
                ga3: k[2],
                gj: k[3],
                ei2: k[4],
                ei3: k[5],
                rho_a: m[0],
                rho_j: [m[1], m[2], m[3]],
            })
        }
        SectionForm::Table(t) => Along::Stations(table_stations(t)),
    })
}

/// The short form of a diagonal station (stiffness and mass matrices without couplings, the
/// translational masses equal), else None.
fn diagonal(k: &crate::scene::Mat6, m: &crate::scene::Mat6) -> Option<Section> {
    let off = (0..6).any(|i| (0..6).any(|j| i != j && (k[i][j] != 0.0 || m[i][j] != 0.0)));
    if off || m[1][1] != m[0][0] || m[2][2] != m[0][0] {
        return None;
    }
    Some(Section {
        ea: k[0][0],
        ga2: k[1][1],
        ga3: k[2][2],
        gj: k[3][3],
        ei2: k[4][4],
        ei3: k[5][5],
        rho_a: m[0][0],
        rho_j: [m[3][3], m[4][4], m[5][5]],
    })
}

/// A table's rows as the core's stations: all in the short form if every row is diagonal (the
/// cheaper kernel), else all full matrices.
fn table_stations(t: &Table) -> Vec<Station> {
    let short: Option<Vec<Section>> = t.rows.iter().map(|row| diagonal(&row.stiffness, &row.mass)).collect();
    t.rows
        .iter()
        .enumerate()
        .map(|(i, row)| Station {
            at: row.eta,
            twist: row.twist,
            section: match &short {
                Some(s) => SectionData::Diagonal(s[i]),
                None => SectionData::Full { stiffness: Box::new(row.stiffness), mass: Box::new(row.mass) },
            },
        })
        .collect()
}

fn segment(r: &Reader, s: &crate::scene::Segment, sections: &[Along], mu: Option<[f64; 6]>) -> Result<Segment, ParamError> {
    let elements = r.int(s.elements)?;
    // with stations, the segment's own section is the first station's diagonal (unused by the core)
    let (section, stations) = match &sections[s.section] {
        Along::Uniform(sec) => (*sec, Vec::new()),
        Along::Stations(st) => {
            let first = match &st[0].section {
                SectionData::Diagonal(d) => *d,
                SectionData::Full { stiffness: k, mass: m } => Section {
                    ea: k[0][0],
                    ga2: k[1][1],
                    ga3: k[2][2],
                    gj: k[3][3],
                    ei2: k[4][4],
                    ei3: k[5][5],
                    rho_a: m[0][0],
                    rho_j: [m[3][3], m[4][4], m[5][5]],
                },
            };
            (first, st.clone())
        }
    };
    let mut seg = match &s.shape {
        Shape::Straight { length, curvature } => {
            let mut seg = Segment::straight(r.real(*length)?, elements, section);
            if let Some(c) = curvature {
                let k = r.vec3(c)?;
                seg.curvature = [k.x, k.y, k.z];
            }
            seg
        }
        Shape::Arc { radius, angle, bend } => {
            let b = r.direction(bend)?;
            Segment::arc(r.real(*radius)?, r.real(*angle)?, [b.x, b.y, b.z], elements, section)
        }
    };
    if let Some(p) = s.pretwist {
        seg = seg.with_pretwist(r.real(p)?);
    }
    if let Some(f) = &s.frame {
        seg = seg.with_start_frame(r.frame(f)?);
    }
    if !stations.is_empty() {
        seg = seg.with_stations(stations);
    }
    if let Some(mu) = mu {
        seg = seg.with_damping(mu);
    }
    Ok(seg)
}

fn node(at: At) -> NodeRef {
    match at {
        At::Start => NodeRef::Start,
        At::End => NodeRef::End,
        At::SegmentEnd(i) => NodeRef::SegmentEnd(i),
    }
}

/// Geometry, sections, discretisation, supports, gravity and damping.
fn model_spec(r: &Reader) -> Result<ModelSpec, ParamError> {
    let scene = r.scene;
    let sections = scene.sections.iter().map(|s| section(r, s)).collect::<Result<Vec<_>, _>>()?;
    let mu = match &scene.mu {
        Some(m) => Some([r.real(m[0])?, r.real(m[1])?, r.real(m[2])?, r.real(m[3])?, r.real(m[4])?, r.real(m[5])?]),
        None => None,
    };
    let segments = scene.segments.iter().map(|s| segment(r, s, &sections, mu)).collect::<Result<Vec<_>, _>>()?;
    let initial_frame = match &scene.frame {
        Some(f) => as_array(r.frame(f)?),
        None => [1.0, 0.0, 0.0, 0.0],
    };
    let array = |v: Vec3| [v.x, v.y, v.z];
    let origin = scene.origin.as_ref().map(|v| r.vec3(v)).transpose()?.map_or([0.0; 3], array);
    let supports = scene
        .ports
        .iter()
        .filter_map(|p| {
            p.support.map(|s| (node(p.at), if s == Support::Driven { SupportKind::Driven } else { SupportKind::Clamped }))
        })
        .collect();
    Ok(ModelSpec {
        geometry: Geometry { origin, initial_frame, segments },
        discretisation: Discretisation {
            order: r.int(scene.order)?,
            placement: match scene.placement {
                Placement::Equispaced => NodePlacement::Equispaced,
                Placement::GaussLobatto => NodePlacement::GaussLobatto,
            },
            quadrature_points: scene.quadrature.map(|p| r.int(p)).transpose()?,
        },
        supports,
        gravity: scene.gravity.as_ref().map(|g| r.vec3(g)).transpose()?.map_or([0.0; 3], array),
        damping: scene.damping.map(|p| r.real(p)).transpose()?.unwrap_or(0.0),
    })
}

/// Newton's settings: the scene's, else the library's defaults.
fn settings(r: &Reader, scheme: Scheme) -> Result<SolverSettings, ParamError> {
    let defaults = SolverSettings::default();
    let sv = &r.scene.solver;
    Ok(SolverSettings {
        scheme,
        tolerance: sv.tolerance.map(|p| r.real(p)).transpose()?.unwrap_or(defaults.tolerance),
        max_iterations: sv.max_iterations.map(|p| r.int(p)).transpose()?.unwrap_or(defaults.max_iterations),
        max_rotation_per_step: sv.max_rotation.map(|p| r.real(p)).transpose()?.unwrap_or(defaults.max_rotation_per_step),
        time_limit: match sv.time_limit {
            Some(p) => Some(Duration::from_secs_f64(r.real(p)?)),
            None => defaults.time_limit,
        },
        error_control: match sv.step_tolerance.map(|p| r.real(p)).transpose()? {
            Some(t) if t > 0.0 => Some(ErrorControl::new(t.max(ERROR_TOLERANCE_RANGE.0))),
            _ => None,
        },
        ..defaults
    })
}

/// Per port: Some(follower) if it carries a load.
fn loads(r: &Reader) -> Result<Vec<Option<bool>>, ParamError> {
    r.scene
        .ports
        .iter()
        .map(|p| p.load.as_ref().map(|l| l.follower.map(|f| r.boolean(f)).transpose().map(|b| b.unwrap_or(false))).transpose())
        .collect()
}

/// Every port's schedules as one profile, scaled by its `<port>.schedule` parameter.
fn schedules(r: &Reader) -> Result<Vec<Option<Arc<Profile>>>, ParamError> {
    let term = |table: &TimeTable, amplitudes: &[(Scheduled, [f64; 3])], scale: f64| {
        let function = match table {
            TimeTable::Linear { times, values } => TimeFunction::Linear { times: times.clone(), values: values.clone() },
            TimeTable::Cosine { start, duration } => TimeFunction::Cosine { start: *start, duration: *duration },
            TimeTable::Cycloidal { start, duration } => TimeFunction::Cycloidal { start: *start, duration: *duration },
        };
        let (mut a, mut b) = (Vec3::zeros(), Vec3::zeros());
        for (q, v) in amplitudes {
            let v = Vec3::from(*v) * scale;
            match q {
                Scheduled::Force | Scheduled::Velocity => a += v,
                Scheduled::Moment | Scheduled::AngularVelocity => b += v,
            }
        }
        Term { function, a, b }
    };
    r.scene
        .ports
        .iter()
        .map(|p| {
            let Some(sp) = p.schedule_scale else { return Ok(None) };
            let scale = r.real(sp)?;
            let terms = p.schedules.iter().map(|s| term(&s.table, &s.amplitudes, scale)).collect();
            Ok(Some(Arc::new(Profile { terms })))
        })
        .collect()
}

/// The initial rigid-body motion (v0, w0, about), if the scene has one.
fn initial(r: &Reader) -> Result<Option<(Vec3, Vec3, Vec3)>, ParamError> {
    let scene = r.scene;
    if scene.initial_velocity.is_none() && scene.initial_angular_velocity.is_none() {
        return Ok(None);
    }
    let or_zero = |v: &Option<crate::scene::V3>| v.as_ref().map(|v| r.vec3(v)).transpose().map(|v| v.unwrap_or_else(Vec3::zeros));
    Ok(Some((or_zero(&scene.initial_velocity)?, or_zero(&scene.initial_angular_velocity)?, or_zero(&scene.initial_about)?)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::interface::Interface;
    use std::path::PathBuf;

    fn root() -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR"))
    }

    /// The start values of every scene build a model.
    #[test]
    fn every_scene_builds_with_its_start_values() {
        let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("scenes"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "xml"))
            .collect();
        files.sort();
        for f in files {
            let iface = Interface::from_scene_file(&f).unwrap();
            let s = setup(&iface.scene, &|p| iface.scene.params[p].start).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
            crate::model::BeamModel::build(&s.spec).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        }
    }

    /// `timeLimit` (issue 14: a time-based give-up configurable as a parameter) reaches the
    /// solver settings; below 1 ms it is refused.
    #[test]
    fn time_limit_reaches_the_settings() {
        let text = std::fs::read_to_string(root().join("scenes/cantilever.xml")).unwrap();
        let iface = Interface::from_scene_text(&text).unwrap();
        let sc = &iface.scene;
        let with = |v: f64| {
            let k = sc.param("timeLimit").unwrap();
            setup(sc, &move |p| if p == k { ParamValue::Real(v) } else { sc.params[p].start })
        };
        let start = setup(sc, &|p| sc.params[p].start).unwrap();
        assert_eq!(start.settings.time_limit, Some(Duration::from_secs(10)));
        assert_eq!(with(0.25).unwrap().settings.time_limit, Some(Duration::from_millis(250)));
        let e = with(1e-4).unwrap_err().to_string();
        assert_eq!(e, "parameter timeLimit = 0.0001 is not allowed: it must be at least 1e-3");
    }

    /// The solver's numbers are bounded by what works (issue 14): a maxStep below 1e-9 s, a
    /// tolerance that double precision cannot reach or that means nothing, more than 1000
    /// Newton iterations are refused; the bounds themselves are accepted.
    #[test]
    fn solver_parameters_are_bounded_by_what_works() {
        let text = std::fs::read_to_string(root().join("scenes/cantilever.xml")).unwrap();
        let iface = Interface::from_scene_text(&text).unwrap();
        let sc = &iface.scene;
        let with = |name: &str, v: ParamValue| {
            let k = sc.param(name).unwrap();
            setup(sc, &move |p| if p == k { v } else { sc.params[p].start })
        };
        for (name, bad, must) in [
            ("maxStep", 1e-12, Must::AtLeast(1e-9)),
            ("maxStep", 1e-301, Must::AtLeast(1e-9)),
            ("tolerance", 5e-324, Must::Range(1e-14, 0.1)),
            ("tolerance", 1e-15, Must::Range(1e-14, 0.1)),
            ("tolerance", 0.5, Must::Range(1e-14, 0.1)),
            ("tolerance", 2.0, Must::Range(1e-14, 0.1)),
        ] {
            match with(name, ParamValue::Real(bad)) {
                Err(ParamError::NotAllowed { must: m, .. }) => assert_eq!(m, must, "{name} = {bad}"),
                other => panic!("{name} = {bad}: {other:?}"),
            }
        }
        let e = with("maxStep", ParamValue::Real(1e-12)).unwrap_err().to_string();
        assert_eq!(e, "parameter maxStep = 0.000000000001 is not allowed: it must be at least 1e-9");
        let e = with("maxIterations", ParamValue::Integer(5000)).unwrap_err().to_string();
        assert_eq!(e, "parameter maxIterations = 5000 is not allowed: it must be from 1 to 1000");
        for (name, good) in [("maxStep", 1e-9), ("tolerance", 1e-14), ("tolerance", 0.1)] {
            assert!(with(name, ParamValue::Real(good)).is_ok(), "{name} = {good}");
        }
        assert!(with("maxIterations", ParamValue::Integer(1000)).is_ok());
        let text = std::fs::read_to_string(root().join("scenes/tumbling.xml")).unwrap();
        let iface = Interface::from_scene_text(&text).unwrap();
        let sc = &iface.scene;
        let k = sc.param("maxRotationPerStep").unwrap();
        let rotation = |x: f64| setup(sc, &move |p| if p == k { ParamValue::Real(x) } else { sc.params[p].start });
        let e = rotation(1e-9).unwrap_err().to_string();
        assert_eq!(e, "parameter maxRotationPerStep = 0.000000001 is not allowed: it must be from 1e-3 to 3");
        assert!(rotation(3.5).is_err() && rotation(1e-3).is_ok() && rotation(3.0).is_ok());
    }

    /// A model whose estimated memory exceeds the budget is refused at set-up, before anything
    /// is built, with the estimate in the message: the issue's 4.5 KB file of 60 segments of
    /// 10,000 elements (9.4 GB measured) and 10,000 elements of order 6 (782 MiB measured).
    #[test]
    fn a_model_beyond_the_memory_budget_is_refused_with_its_estimate() {
        let segs: String = (0..60).map(|i| format!(r#"<segment name="s{i}" length="1" elements="10000"/>"#)).collect();
        let text = std::fs::read_to_string(root().join("scenes/cantilever.xml")).unwrap();
        // without the accuracy table (its rows have one element count, for one segment)
        let table = text.find("  <accuracy").unwrap()..text.find("</accuracy>\n").unwrap() + "</accuracy>\n".len();
        let text =
            format!("{}{}", &text[..table.start], &text[table.end..]).replace(r#"<segment length="1" elements="4"/>"#, &segs);
        let iface = Interface::from_scene_text(&text).unwrap();
        let t = std::time::Instant::now();
        let e = setup(&iface.scene, &|p| iface.scene.params[p].start).unwrap_err();
        assert!(t.elapsed().as_secs_f64() < 1.0, "refused before anything large is built");
        let size = ModelSize { segments: 60, elements: 600_000, order: 2, quadrature: 2, nodes: 1_200_001, points: 1_200_000 };
        assert_eq!(e, ParamError::TooLarge(size));
        assert_eq!(
            e.to_string(),
            "the model is too large: 60 segments with 600000 elements of order 2 in all (2 points each) make 1200001 nodes and \
             1200000 integration points, which need about 13.5 GiB; the limit is 512 MiB, about 22184 elements at this order: \
             use fewer elements, a lower order or fewer quadrature points"
        );
        let cantilever =
            Interface::from_scene_text(&std::fs::read_to_string(root().join("scenes/cantilever.xml")).unwrap()).unwrap();
        let c = &cantilever.scene;
        let (n, o) = (c.param("elements").unwrap(), c.param("order").unwrap());
        let with = |elements: i32, order: i32| {
            setup(c, &move |p| match p {
                _ if p == n => ParamValue::Integer(elements),
                _ if p == o => ParamValue::Integer(order),
                _ => c.params[p].start,
            })
        };
        assert!(matches!(with(10_000, 6), Err(ParamError::TooLarge(_))));
        assert!(with(10_000, 2).is_ok(), "20,000 nodes of order 2: 243 MB");
        assert!(with(3000, 6).is_ok());
    }

    #[test]
    fn parameter_errors_name_the_parameter_and_value() {
        let text = std::fs::read_to_string(root().join("scenes/cantilever.xml")).unwrap();
        let iface = Interface::from_scene_text(&text).unwrap();
        let sc = &iface.scene;
        let with = |name: &str, v: ParamValue| {
            let k = sc.param(name).unwrap();
            setup(sc, &move |p| if p == k { v } else { sc.params[p].start }).unwrap_err()
        };
        let e = with("EA", ParamValue::Real(-5.0));
        assert_eq!(e, ParamError::NotAllowed { name: "EA".into(), value: "-5".into(), must: Must::FinitePositive });
        assert!(e.to_string().contains("parameter EA = -5 is not allowed: it must be finite and > 0"), "{e}");
        let e = with("order", ParamValue::Integer(7)).to_string();
        assert!(e.contains("parameter order = 7 is not allowed: it must be from 1 to 6"), "{e}");
        let e = with("order", ParamValue::Real(2.0)).to_string();
        assert_eq!(e, "parameter order has the wrong type (a Real value was given)");
        let ax = [sc.param("axis.x").unwrap(), sc.param("axis.y").unwrap(), sc.param("axis.z").unwrap()];
        let e = with("tolerance", ParamValue::Real(5e-324)).to_string();
        assert_eq!(e, "parameter tolerance = 5e-324 is not allowed: it must be from 1e-14 to 0.1");
        let e = setup(sc, &|p| if ax.contains(&p) { ParamValue::Real(0.0) } else { sc.params[p].start }).unwrap_err();
        assert!(e.to_string().contains("parameters axis = (0, 0, 0) are not allowed"), "{e}");
    }
}
