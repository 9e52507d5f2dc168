//! The beam's geometry: `<geometry>` (placement and start frame of the beam) and its
//! `<segment>`s (straight or arc shape, pretwist, kink frame, section, elements).

use crate::error::{Entity, SceneError, Violation, R};
use crate::params::{field, identifier, label, Builder, Param, ParamValue, Rule, P, V3};
use crate::section::Section;
use serde::Deserialize;
use std::collections::BTreeSet;

/// `<geometry>`: the beam's placement and its segments.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawGeometry {
    #[serde(rename = "@origin")]
    pub origin: Option<String>,
    #[serde(rename = "@axis")]
    pub axis: Option<String>,
    #[serde(rename = "@rotation")]
    pub rotation: Option<String>,
    #[serde(rename = "@frame")]
    pub frame: Option<String>,
    #[serde(rename = "segment", default)]
    pub segments: Vec<RawSegment>,
}

/// `<segment>`: a straight or arc segment.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSegment {
    #[serde(rename = "@name")]
    pub name: Option<String>,
    #[serde(rename = "@length")]
    pub length: Option<String>,
    #[serde(rename = "@radius")]
    pub radius: Option<String>,
    #[serde(rename = "@angle")]
    pub angle: Option<String>,
    #[serde(rename = "@bend")]
    pub bend: Option<String>,
    #[serde(rename = "@curvature")]
    pub curvature: Option<String>,
    #[serde(rename = "@pretwist")]
    pub pretwist: Option<String>,
    #[serde(rename = "@axis")]
    pub axis: Option<String>,
    #[serde(rename = "@rotation")]
    pub rotation: Option<String>,
    #[serde(rename = "@frame")]
    pub frame: Option<String>,
    #[serde(rename = "@elements")]
    pub elements: Option<String>,
    #[serde(rename = "@section")]
    pub section: Option<String>,
}

/// A material frame given by data.
#[derive(Clone, Debug, PartialEq)]
pub enum Frame {
    /// Axis 1 along this global direction, the smallest rotation from global x.
    Axis(V3),
    /// The rotation vector (global, rad) of the frame.
    Rotation(V3),
    /// The unit quaternion (w, x, y, z; normalised).
    Quaternion([P; 4]),
}

/// The reference shape of a segment.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// Straight, or with a constant material curvature (twist rate first).
    Straight { length: P, curvature: Option<V3> },
    /// A circular arc of `radius` through `angle` about the material axis `bend`.
    Arc { radius: P, angle: P, bend: V3 },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    pub name: Option<String>,
    pub shape: Shape,
    pub pretwist: Option<P>,
    /// Start frame: a kink against the end of the previous segment.
    pub frame: Option<Frame>,
    pub elements: P,
    /// Index into [`Scene::sections`](crate::Scene::sections).
    pub section: usize,
}

/// Largest element count accepted (a typo such as 2e9 elements must fail with a message,
/// not abort the host on memory exhaustion).
pub const MAX_ELEMENTS: i32 = 10_000;

/// `<geometry>`: the beam's origin and start frame (structure parameters, after the segments' shapes).
pub(crate) fn origin_and_frame(b: &mut Builder, g: &RawGeometry) -> R<(Option<V3>, Option<Frame>)> {
    let origin = match &g.origin {
        Some(t) => Some(b.vector::<3>("origin".into(), t, &field(Some("m"), None, Rule::Finite), |_, c| {
            format!("Undeformed position of the first node of the beam, global {c}")
        })?),
        None => None,
    };
    let frame = frame_of(b, None, "beam", Entity::Geometry, [&g.axis, &g.rotation, &g.frame])?;
    Ok((origin, frame))
}

pub(crate) fn check_segment_names(segs: &[RawSegment]) -> R<()> {
    let mut seen = BTreeSet::new();
    for n in segs.iter().filter_map(|s| s.name.as_ref()) {
        identifier("segment", n)?;
        if !seen.insert(n.clone()) {
            return Err(SceneError::TwoNamed { kinds: "segments", name: n.clone() });
        }
    }
    Ok(())
}

/// What a segment's data describe ("the beam" if it is the only, unnamed one).
fn whose(s: &RawSegment, i: usize, single_segment: bool) -> String {
    if single_segment {
        "the beam".to_owned()
    } else {
        format!("segment {}", label(&s.name, i))
    }
}

/// A segment's reference shape, pretwist and start frame (its structure parameters).
pub(crate) fn segment_shape(
    b: &mut Builder,
    s: &RawSegment,
    i: usize,
    single_segment: bool,
) -> R<(Shape, Option<P>, Option<Frame>)> {
    let prefix = s.name.as_deref();
    let whose = whose(s, i, single_segment);
    let at = Entity::Segment(label(&s.name, i));
    let shape = match (&s.length, &s.radius, &s.angle) {
        (Some(l), None, None) => {
            if s.bend.is_some() {
                return Err(SceneError::rule(at, Violation::BendOnStraight));
            }
            let length = b.real(
                Builder::name(prefix, "length"),
                l,
                &field(Some("m"), Some("mm"), Rule::Positive),
                format!("Undeformed length of {whose} (must be finite and > 0)"),
            )?;
            let curvature = match &s.curvature {
                Some(t) => Some(b.vector::<3>(
                    Builder::name(prefix, "curvature"),
                    t,
                    &field(Some("rad/m"), None, Rule::Finite),
                    |i, c| {
                        let what = [
                            "twist rate about material axis 1",
                            "curvature about material axis 2",
                            "curvature about material axis 3",
                        ][i];
                        format!("Reference {what} of {whose} (component {c} = material axis {})", i + 1)
                    },
                )?),
                None => None,
            };
            Shape::Straight { length, curvature }
        }
        (None, Some(r), Some(a)) => {
            if s.curvature.is_some() {
                return Err(SceneError::rule(at, Violation::CurvatureOnArc));
            }
            let radius = b.real(
                Builder::name(prefix, "radius"),
                r,
                &field(Some("m"), None, Rule::Positive),
                format!("Radius of the circular arc {whose} (> 0)"),
            )?;
            let angle = b.real(
                Builder::name(prefix, "angle"),
                a,
                &field(Some("rad"), Some("deg"), Rule::Positive),
                format!("Angle the arc {whose} turns through (> 0)"),
            )?;
            let bend_text = s.bend.as_deref().ok_or_else(|| SceneError::rule(at.clone(), Violation::ArcWithoutBend))?;
            let bend = b.vector::<3>(Builder::name(prefix, "bend"), bend_text, &field(None, None, Rule::Finite), |i, c| {
                format!(
                    "Material axis the arc {whose} bends about, component {c} = material axis {} (normalised; non-zero)",
                    i + 1
                )
            })?;
            let v = start_values(&b.params, &bend);
            if v[1] * v[1] + v[2] * v[2] <= 1e-12 * (v[0] * v[0]) {
                return Err(SceneError::rule(at, Violation::BendAlongAxis));
            }
            Shape::Arc { radius, angle, bend }
        }
        _ => return Err(SceneError::rule(at, Violation::NoShape)),
    };
    let pretwist = match &s.pretwist {
        Some(t) => Some(b.real(
            Builder::name(prefix, "pretwist"),
            t,
            &field(Some("rad/m"), None, Rule::Finite),
            format!("Linear pretwist rate of {whose} about its centre line"),
        )?),
        None => None,
    };
    let frame = frame_of(b, prefix, &whose, at.clone(), [&s.axis, &s.rotation, &s.frame])?;
    if i == 0 && frame.is_some() {
        return Err(SceneError::rule(at, Violation::FirstSegmentFrame));
    }
    Ok((shape, pretwist, frame))
}

/// A material frame from at most one of `axis`, `rotation`, `frame` (quaternion).
fn frame_of(b: &mut Builder, prefix: Option<&str>, whose: &str, at: Entity, given: [&Option<String>; 3]) -> R<Option<Frame>> {
    if given.iter().filter(|x| x.is_some()).count() > 1 {
        return Err(SceneError::rule(at, Violation::SeveralFrames));
    }
    let none = field(None, None, Rule::Finite);
    let [axis, rotation, quaternion] = given;
    if let Some(t) = axis {
        let v = b.vector::<3>(Builder::name(prefix, "axis"), t, &none, |i, c| {
            if i == 0 {
                format!("Undeformed {whose} direction, global {c} component (normalised; the section axes follow by the smallest rotation from global x)")
            } else {
                format!("Undeformed {whose} direction, global {c} component")
            }
        })?;
        return Ok(Some(Frame::Axis(v)));
    }
    if let Some(t) = rotation {
        let rad = field(Some("rad"), None, Rule::Finite);
        let v = b.vector::<3>(Builder::name(prefix, "rotation"), t, &rad, |_, c| {
            format!("Rotation vector of the {whose} material frame from the global axes (axis times angle), global {c}")
        })?;
        return Ok(Some(Frame::Rotation(v)));
    }
    if let Some(t) = quaternion {
        let v = b.vector::<4>(Builder::name(prefix, "frame"), t, &none, |_, c| {
            format!("Unit quaternion of the {whose} material frame (material to global; normalised), {c} part")
        })?;
        return Ok(Some(Frame::Quaternion(v)));
    }
    Ok(None)
}

/// A segment with its section resolved (elements follow in the numerics block).
pub(crate) fn segment(s: &RawSegment, i: usize, shape: (Shape, Option<P>, Option<Frame>), sections: &[Section]) -> R<Segment> {
    let at = || Entity::Segment(label(&s.name, i));
    let section = match &s.section {
        Some(n) => sections
            .iter()
            .position(|x| x.name.as_deref() == Some(n.as_str()))
            .ok_or_else(|| SceneError::rule(at(), Violation::UnknownSection(n.clone())))?,
        None if sections.len() == 1 => 0,
        None => return Err(SceneError::rule(at(), Violation::SectionNotNamed)),
    };
    let (shape, pretwist, frame) = shape;
    Ok(Segment { name: s.name.clone(), shape, pretwist, frame, elements: 0, section })
}

/// A segment's element count (numerics block).
pub(crate) fn elements(b: &mut Builder, s: &RawSegment, i: usize, single_segment: bool) -> R<P> {
    let on = if single_segment { String::new() } else { format!(" on segment {}", label(&s.name, i)) };
    let t = s
        .elements
        .as_deref()
        .ok_or_else(|| SceneError::rule(Entity::Segment(label(&s.name, i)), Violation::Missing("elements")))?;
    b.int(
        Builder::name(s.name.as_deref(), "elements"),
        t,
        &field(None, None, Rule::Int { lo: 1, hi: MAX_ELEMENTS }),
        format!(
            "Number of finite elements{on}, from 1 to 10000 (the whole model is also bounded by its memory, docs/reliability.md)"
        ),
    )
}

// ------------------------------------------------------------------ degenerate geometry

type M3 = [[f64; 3]; 3];

fn start_values<const N: usize>(params: &[Param], v: &[P; N]) -> [f64; N] {
    v.map(|p| match params[p].start {
        ParamValue::Real(x) => x,
        _ => 0.0,
    })
}

fn mul(a: &M3, b: &M3) -> M3 {
    let mut c = [[0.0; 3]; 3];
    for (i, row) in c.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

/// The rotation matrix of a rotation vector (Rodrigues).
fn rotation(v: [f64; 3]) -> M3 {
    let th = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if th < 1e-300 {
        return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    }
    let k = v.map(|x| x / th);
    let (s, c) = th.sin_cos();
    let mut r = [[0.0; 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            let skew = match (i, j) {
                (0, 1) => -k[2],
                (0, 2) => k[1],
                (1, 0) => k[2],
                (1, 2) => -k[0],
                (2, 0) => -k[1],
                (2, 1) => k[0],
                _ => 0.0,
            };
            *x = if i == j { c } else { 0.0 } + s * skew + (1.0 - c) * k[i] * k[j];
        }
    }
    r
}

/// The frame a [`Frame`] gives (start values), as the model builds it (axis: smallest
/// rotation from global x, a half turn about z for -x).
fn frame_matrix(params: &[Param], f: &Frame) -> M3 {
    match f {
        Frame::Rotation(v) => rotation(start_values(params, v)),
        Frame::Axis(v) => {
            let d = start_values(params, v);
            let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            let d = d.map(|x| x / n.max(1e-300));
            let axis = [0.0, -d[2], d[1]];
            let s = (d[1] * d[1] + d[2] * d[2]).sqrt();
            if d[0] < -1.0 + 1e-12 {
                rotation([0.0, 0.0, std::f64::consts::PI])
            } else if s < 1e-300 {
                rotation([0.0; 3])
            } else {
                rotation(axis.map(|x| x / s * s.atan2(d[0])))
            }
        }
        Frame::Quaternion(q) => {
            let q = start_values(params, q);
            let n = q.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-300);
            let [w, x, y, z] = q.map(|c| c / n);
            [
                [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y)],
                [2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x)],
                [2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)],
            ]
        }
    }
}

/// Refuses a kink that turns the beam back onto itself: a segment whose start tangent
/// (material axis 1 of its frame) is opposite to the end tangent of the segment before it
/// (to 1e-9; frames from the start values, the end frame R_s exp(L [K0]x) of docs/theory.md
/// (2.1); the kink of (2.2)).
pub(crate) fn check_fold_back(params: &[Param], frame: Option<&Frame>, segments: &[Segment]) -> R<()> {
    let value = |p: P| match params[p].start {
        ParamValue::Real(x) => x,
        _ => 0.0,
    };
    let mut r = frame.map(|f| frame_matrix(params, f)).unwrap_or_else(|| rotation([0.0; 3]));
    for (i, s) in segments.iter().enumerate() {
        if let (Some(f), true) = (&s.frame, i > 0) {
            let next = frame_matrix(params, f);
            let dot: f64 = (0..3).map(|k| r[k][0] * next[k][0]).sum();
            if dot < -1.0 + 1e-9 {
                let before = label(&segments[i - 1].name, i - 1);
                return Err(SceneError::rule(
                    Entity::Segment(label(&s.name, i)),
                    Violation::FoldBack(format!("segment {before}")),
                ));
            }
            r = next;
        }
        let twist = s.pretwist.map(value).unwrap_or(0.0);
        let turn = match &s.shape {
            Shape::Straight { length, curvature } => {
                let k = curvature.map(|c| start_values(params, &c)).unwrap_or([0.0; 3]);
                let l = value(*length);
                [(k[0] + twist) * l, k[1] * l, k[2] * l]
            }
            Shape::Arc { radius, angle, bend } => {
                let b = start_values(params, bend);
                let n = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt().max(1e-300);
                let (a, l) = (value(*angle), value(*radius) * value(*angle));
                [b[0] / n * a + twist * l, b[1] / n * a, b[2] / n * a]
            }
        };
        r = mul(&r, &rotation(turn));
    }
    Ok(())
}
