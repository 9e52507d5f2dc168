//! An output station, `<station>`: a named point anywhere along the beam (a fraction `at` of
//! the whole beam's length, or an arc length `s` from its start; either a parameter) with the
//! quantities read there, interpolated from its element: kinematics and the internal force
//! and moment resultants (global, or `local` in the station's section frame).

use crate::error::{Entity, SceneError, Violation, R};
use crate::params::{field, identifier, Builder, Rule, P};
use serde::Deserialize;

/// `<station>`: a point along the beam and what to read there.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawStation {
    #[serde(rename = "@name")]
    pub name: String,
    /// Fraction of the beam's length, 0 (start) to 1 (end).
    #[serde(rename = "@at")]
    pub at: Option<String>,
    /// Arc length from the start (m).
    #[serde(rename = "@s")]
    pub s: Option<String>,
    #[serde(rename = "outputs", default)]
    pub outputs: Option<String>,
}

/// Where a station sits (the parameter holding it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Along {
    /// Fraction of the whole beam's reference length.
    Fraction(P),
    /// Arc length from the start (m; at most the beam's length).
    ArcLength(P),
}

/// A quantity at a station.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StationQuantity {
    Position,
    Velocity,
    Orientation,
    AngularVelocity,
    /// Internal force: what the part of the beam beyond the station exerts on the part before
    /// it, global components.
    Force,
    /// Internal moment (about the station's point), global components.
    Moment,
    /// The internal force along the station's material axes 1, 2, 3.
    LocalForce,
    /// The internal moment along the station's material axes 1, 2, 3.
    LocalMoment,
}

impl StationQuantity {
    pub const ALL: &'static [(&'static str, StationQuantity)] = &[
        ("position", StationQuantity::Position),
        ("velocity", StationQuantity::Velocity),
        ("orientation", StationQuantity::Orientation),
        ("angularVelocity", StationQuantity::AngularVelocity),
        ("force", StationQuantity::Force),
        ("moment", StationQuantity::Moment),
        ("localForce", StationQuantity::LocalForce),
        ("localMoment", StationQuantity::LocalMoment),
    ];
    pub fn name(self) -> &'static str {
        StationQuantity::ALL.iter().find(|(_, q)| *q == self).map(|(n, _)| *n).unwrap_or("?")
    }
    /// Components: 4 for the quaternion, else 3.
    pub fn components(self) -> &'static [&'static str] {
        if self == StationQuantity::Orientation {
            &["w", "x", "y", "z"]
        } else {
            &["x", "y", "z"]
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Station {
    pub name: String,
    pub along: Along,
    pub outputs: Vec<StationQuantity>,
}

/// A station: its place (a parameter) and its outputs, each at most once.
pub(crate) fn station(b: &mut Builder, rs: &RawStation, taken: &[String]) -> R<Station> {
    let n = &rs.name;
    identifier("station", n)?;
    if taken.contains(n) || ["energy", "momentum", "solver", "time", "initial"].contains(&n.as_str()) {
        return Err(SceneError::PortNameTaken(n.clone()));
    }
    let here = || Entity::Station(n.clone());
    b.align();
    let along = match (&rs.at, &rs.s) {
        (Some(t), None) => Along::Fraction(b.real(
            format!("{n}.at"),
            t,
            &field(None, None, Rule::Range(0.0, 1.0)),
            format!("Place of the output station {n}: fraction of the beam's reference length from its start, 0 to 1"),
        )?),
        (None, Some(t)) => Along::ArcLength(b.real(
            format!("{n}.s"),
            t,
            &field(Some("m"), None, Rule::NonNegative),
            format!(
                "Place of the output station {n}: arc length along the reference line from the beam's start (at most its length)"
            ),
        )?),
        (Some(_), Some(_)) => return Err(SceneError::rule(here(), Violation::SeveralFrames)),
        (None, None) => return Err(SceneError::rule(here(), Violation::Missing("at (a fraction) or s (an arc length)"))),
    };
    let mut outputs = Vec::new();
    for tok in rs.outputs.as_deref().unwrap_or("").split_whitespace() {
        let q = StationQuantity::ALL.iter().find(|(name, _)| *name == tok).map(|(_, q)| *q).ok_or_else(|| {
            let known = StationQuantity::ALL.iter().map(|(name, _)| *name).collect();
            SceneError::rule(here(), Violation::UnknownOutput { token: tok.to_owned(), known })
        })?;
        if outputs.contains(&q) {
            return Err(SceneError::rule(here(), Violation::OutputTwice(tok.to_owned())));
        }
        outputs.push(q);
    }
    if outputs.is_empty() {
        return Err(SceneError::rule(here(), Violation::Missing("<outputs>")));
    }
    Ok(Station { name: n.clone(), along, outputs })
}
