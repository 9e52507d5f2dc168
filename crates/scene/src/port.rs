//! A port, `<port>`: a named node (`at`) with its support, `<load>`, `<drive>` and
//! `<outputs>` (global, or `relativeTo` another port), and the load's follower switch (its
//! `<schedule>`s are read by `crate::schedule`).

use crate::error::{Entity, SceneError, Violation, R};
use crate::geometry::RawSegment;
use crate::params::{identifier, vec3, Builder, P};
use crate::schedule::{RawSchedule, Schedule};
use serde::Deserialize;

/// `<port>`: a named node with its support, load, drive and outputs.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPort {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@at")]
    pub at: String,
    #[serde(rename = "@support")]
    pub support: Option<String>,
    pub load: Option<RawLoad>,
    pub drive: Option<RawDrive>,
    #[serde(rename = "outputs", default)]
    pub outputs: Vec<RawOutputs>,
    #[serde(rename = "schedule", default)]
    pub schedules: Vec<RawSchedule>,
}

/// `<load>`: start values of the force and moment inputs.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawLoad {
    #[serde(rename = "@force")]
    pub force: Option<String>,
    #[serde(rename = "@moment")]
    pub moment: Option<String>,
    #[serde(rename = "@follower")]
    pub follower: Option<String>,
}

/// `<drive>`: start values of a driven support's inputs.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawDrive {
    #[serde(rename = "@velocity")]
    pub velocity: Option<String>,
    #[serde(rename = "@angularVelocity")]
    pub angular_velocity: Option<String>,
}

/// `<outputs>` of a port (global, or `relativeTo` another port).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawOutputs {
    #[serde(rename = "@relativeTo")]
    pub relative_to: Option<String>,
    #[serde(rename = "$text", default)]
    pub text: String,
}

/// Where a port sits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum At {
    Start,
    End,
    /// The end of segment i (its junction with segment i + 1).
    SegmentEnd(usize),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Support {
    Clamped,
    /// Velocity and angular velocity are inputs.
    Driven,
}

/// A kinematic or reaction quantity at a port.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    Position,
    Velocity,
    Acceleration,
    Orientation,
    AngularVelocity,
    AngularAcceleration,
    /// Reaction force the beam exerts on the support.
    Force,
    /// Reaction moment the beam exerts on the support, about the support point.
    Moment,
}

impl Quantity {
    pub const ALL: &'static [(&'static str, Quantity)] = &[
        ("position", Quantity::Position),
        ("velocity", Quantity::Velocity),
        ("acceleration", Quantity::Acceleration),
        ("orientation", Quantity::Orientation),
        ("angularVelocity", Quantity::AngularVelocity),
        ("angularAcceleration", Quantity::AngularAcceleration),
        ("force", Quantity::Force),
        ("moment", Quantity::Moment),
    ];
    pub fn name(self) -> &'static str {
        Quantity::ALL.iter().find(|(_, q)| *q == self).map(|(n, _)| *n).unwrap_or("?")
    }
    /// Components: 4 for the quaternion, else 3.
    pub fn components(self) -> &'static [&'static str] {
        if self == Quantity::Orientation {
            &["w", "x", "y", "z"]
        } else {
            &["x", "y", "z"]
        }
    }
}

/// A point load with force and/or moment inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct Load {
    /// Start values of the force inputs (None: no force inputs).
    pub force: Option<[f64; 3]>,
    /// Start values of the moment inputs (None: no moment inputs).
    pub moment: Option<[f64; 3]>,
    /// The follower switch (None: always dead, global components).
    pub follower: Option<P>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Port {
    pub name: String,
    pub at: At,
    pub support: Option<Support>,
    pub load: Option<Load>,
    /// Start values of a driven support's velocity and angular velocity inputs.
    pub drive_start: [[f64; 3]; 2],
    /// Outputs in the global frame, in file order.
    pub outputs: Vec<Quantity>,
    /// Outputs relative to another port (index), in that port's frame.
    pub relative: Option<(usize, Vec<Quantity>)>,
    /// Time tables adding to the port's load or drive inputs (crate::schedule).
    pub schedules: Vec<Schedule>,
    /// The parameter scaling every schedule of the port (Some iff there are schedules).
    pub schedule_scale: Option<P>,
}

/// Where `at` sits: start, end, or a segment end named `<segment>.start|end`.
fn parse_at(at: &str, segments: &[RawSegment], port: &str) -> R<At> {
    match at {
        "start" => return Ok(At::Start),
        "end" => return Ok(At::End),
        _ => {}
    }
    let bad = || SceneError::rule(Entity::Port(port.to_owned()), Violation::At(at.to_owned()));
    let (seg, which) = at.rsplit_once('.').ok_or_else(bad)?;
    let i = segments.iter().position(|s| s.name.as_deref() == Some(seg)).ok_or_else(bad)?;
    match which {
        "end" if i + 1 == segments.len() => Ok(At::End),
        "end" => Ok(At::SegmentEnd(i)),
        "start" if i == 0 => Ok(At::Start),
        "start" => Ok(At::SegmentEnd(i - 1)),
        _ => Err(bad()),
    }
}

/// A list of port quantities (`position velocity ...`), each at most once.
fn quantities(port: &str, text: &str) -> R<Vec<Quantity>> {
    let at = || Entity::Port(port.to_owned());
    let mut out: Vec<Quantity> = Vec::new();
    for tok in text.split_whitespace() {
        let q = Quantity::ALL.iter().find(|(n, _)| *n == tok).map(|(_, q)| *q).ok_or_else(|| {
            let known = Quantity::ALL.iter().map(|(n, _)| *n).collect();
            SceneError::rule(at(), Violation::UnknownOutput { token: tok.to_owned(), known })
        })?;
        if out.contains(&q) {
            return Err(SceneError::rule(at(), Violation::OutputTwice(tok.to_owned())));
        }
        out.push(q);
    }
    Ok(out)
}

/// A port: node, support, drive start values, load, outputs (`relativeTo` resolved later,
/// the follower switch too).
pub(crate) fn port(rp: &RawPort, segs: &[RawSegment], before: &[Port]) -> R<Port> {
    let pn = &rp.name;
    identifier("port", pn)?;
    if before.iter().any(|p| &p.name == pn) || ["energy", "momentum", "solver", "time", "initial"].contains(&pn.as_str()) {
        return Err(SceneError::PortNameTaken(pn.clone()));
    }
    let here = || Entity::Port(pn.clone());
    let at = parse_at(&rp.at, segs, pn)?;
    if let Some(other) = before.iter().find(|p| p.at == at) {
        return Err(SceneError::rule(here(), Violation::SameNode(other.name.clone())));
    }
    let support = match rp.support.as_deref() {
        None | Some("free") => None,
        Some("clamped") => Some(Support::Clamped),
        Some("driven") => Some(Support::Driven),
        Some(s) => return Err(SceneError::rule(here(), Violation::Support(s.to_owned()))),
    };
    if rp.drive.is_some() && support != Some(Support::Driven) {
        return Err(SceneError::rule(here(), Violation::DriveWithoutDrivenSupport));
    }
    let mut drive_start = [[0.0; 3]; 2];
    if let Some(dr) = &rp.drive {
        if let Some(t) = &dr.velocity {
            drive_start[0] = vec3(&format!("port {pn}: drive velocity"), t)?;
        }
        if let Some(t) = &dr.angular_velocity {
            drive_start[1] = vec3(&format!("port {pn}: drive angularVelocity"), t)?;
        }
    }
    let load = match &rp.load {
        None => None,
        Some(l) => {
            if support.is_some() {
                return Err(SceneError::rule(here(), Violation::LoadOnSupport));
            }
            let force = l.force.as_deref().map(|t| vec3(&format!("port {pn}: load force"), t)).transpose()?;
            let moment = l.moment.as_deref().map(|t| vec3(&format!("port {pn}: load moment"), t)).transpose()?;
            if force.is_none() && moment.is_none() {
                return Err(SceneError::rule(here(), Violation::EmptyLoad));
            }
            Some(Load { force, moment, follower: None })
        }
    };
    let (outputs, relative) = port_outputs(pn, &rp.outputs)?;
    for q in &outputs {
        if matches!(q, Quantity::Force | Quantity::Moment) && support.is_none() {
            return Err(SceneError::rule(here(), Violation::ReactionAtFreePort(q.name())));
        }
        if matches!(q, Quantity::Velocity | Quantity::AngularVelocity) && support == Some(Support::Driven) {
            return Err(SceneError::rule(here(), Violation::DrivenVelocityOutput(q.name())));
        }
    }
    // relativeTo is resolved by `resolve_relative`, once every port name is known
    let relative = relative.map(|qs| (usize::MAX, qs));
    Ok(Port { name: pn.clone(), at, support, load, drive_start, outputs, relative, schedules: Vec::new(), schedule_scale: None })
}

/// A port's global outputs and its relative ones (at most one `<outputs>` of each kind).
fn port_outputs(pn: &str, raw: &[RawOutputs]) -> R<(Vec<Quantity>, Option<Vec<Quantity>>)> {
    let here = || Entity::Port(pn.to_owned());
    let mut outputs = Vec::new();
    let mut relative = None;
    for o in raw {
        let qs = quantities(pn, &o.text)?;
        if o.relative_to.is_none() {
            if !outputs.is_empty() {
                return Err(SceneError::rule(here(), Violation::SecondGlobalOutputs));
            }
            outputs = qs;
            continue;
        }
        if relative.is_some() {
            return Err(SceneError::rule(here(), Violation::SecondRelativeOutputs));
        }
        if let Some(q) = qs
            .iter()
            .find(|q| !matches!(q, Quantity::Position | Quantity::Velocity | Quantity::Orientation | Quantity::AngularVelocity))
        {
            return Err(SceneError::rule(here(), Violation::NotRelative(q.name())));
        }
        relative = Some(qs);
    }
    Ok((outputs, relative))
}

/// Resolves every port's `relativeTo` to a port index.
pub(crate) fn resolve_relative(raw: &[RawPort], ports: &mut [Port]) -> R<()> {
    for (pi, rp) in raw.iter().enumerate() {
        let Some(other) = rp.outputs.iter().find_map(|o| o.relative_to.as_ref()) else { continue };
        let here = || Entity::Port(rp.name.clone());
        let oi = ports
            .iter()
            .position(|p| &p.name == other)
            .ok_or_else(|| SceneError::rule(here(), Violation::UnknownRelative(other.clone())))?;
        if oi == pi {
            return Err(SceneError::rule(here(), Violation::RelativeToItself));
        }
        if let Some((slot, _)) = &mut ports[pi].relative {
            *slot = oi;
        }
    }
    Ok(())
}

/// A load's follower switch (a numerics parameter, after the solver's).
pub(crate) fn follower(b: &mut Builder, rp: &RawPort, port: &mut Port) -> R<()> {
    let (Some(l), Some(load)) = (&rp.load, port.load.as_mut()) else { return Ok(()) };
    let Some(t) = &l.follower else { return Ok(()) };
    let what = match (load.force.is_some(), load.moment.is_some()) {
        (true, true) => "force and moment inputs are",
        (true, false) => "force inputs are",
        _ => "moment inputs are",
    };
    let pn = &port.name;
    load.follower = Some(b.boolean(
        "followerLoad".into(),
        t,
        format!("true: the {pn} {what} given in the {pn} material frame and turn with it; false: global frame (dead load)"),
    )?);
    Ok(())
}
