//! A distributed load, `<lineLoad>`: line force and/or line moment per length given at
//! stations (fractions of the whole beam's length), each station's components inputs
//! `<name>[k].force.x|y|z`, `<name>[k].moment.x|y|z` (k from 1), interpolated linearly between
//! the stations (the way an aerodynamic code hands loads to a structural one), dead (global
//! components) or follower (the material frame there).

use crate::error::{Entity, SceneError, Violation, R};
use crate::params::{identifier, vec3, Builder, P};
use serde::Deserialize;

/// `<lineLoad>`: stations, start values, follower switch.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawLineLoad {
    #[serde(rename = "@name")]
    pub name: String,
    /// Increasing fractions of the beam's length.
    #[serde(rename = "@at")]
    pub at: String,
    /// Start value of every station's line force (N/m).
    #[serde(rename = "@force")]
    pub force: Option<String>,
    /// Start value of every station's line moment (N.m/m).
    #[serde(rename = "@moment")]
    pub moment: Option<String>,
    #[serde(rename = "@follower")]
    pub follower: Option<String>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct LineLoad {
    pub name: String,
    /// The stations: increasing fractions of the beam's length (data of the interface: they
    /// decide which inputs exist).
    pub at: Vec<f64>,
    /// Start value of the line force inputs at every station (None: no force inputs).
    pub force: Option<[f64; 3]>,
    /// Start value of the line moment inputs (None: no moment inputs).
    pub moment: Option<[f64; 3]>,
    /// The follower switch (None: dead, global components).
    pub follower: Option<P>,
}

/// A line load (its follower switch follows in the numerics block).
pub(crate) fn line_load(rl: &RawLineLoad, taken: &[String]) -> R<LineLoad> {
    let n = &rl.name;
    identifier("line load", n)?;
    if taken.contains(n) || ["energy", "momentum", "solver", "time", "initial"].contains(&n.as_str()) {
        return Err(SceneError::PortNameTaken(n.clone()));
    }
    let here = || Entity::LineLoad(n.clone());
    let bad = || SceneError::rule(here(), Violation::LineLoadStations(rl.at.clone()));
    let at = rl
        .at
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|s| !s.is_empty())
        .map(|s| s.parse::<f64>().ok().filter(|x| (0.0..=1.0).contains(x)).ok_or_else(bad))
        .collect::<R<Vec<f64>>>()?;
    if at.len() < 2 || at.windows(2).any(|w| w[1] <= w[0]) {
        return Err(bad());
    }
    let force = rl.force.as_deref().map(|t| vec3(&format!("line load {n}: force"), t)).transpose()?;
    let moment = rl.moment.as_deref().map(|t| vec3(&format!("line load {n}: moment"), t)).transpose()?;
    if force.is_none() && moment.is_none() {
        return Err(SceneError::rule(here(), Violation::EmptyLoad));
    }
    Ok(LineLoad { name: n.clone(), at, force, moment, follower: None })
}

/// A line load's follower switch `<name>.follower` (a numerics parameter).
pub(crate) fn line_follower(b: &mut Builder, rl: &RawLineLoad, load: &mut LineLoad) -> R<()> {
    let Some(t) = &rl.follower else { return Ok(()) };
    let n = &load.name;
    load.follower = Some(b.boolean(
        format!("{n}.follower"),
        t,
        format!("true: the line loads {n}[k] are given in the material frame at their station and turn with it; false: global frame (dead load)"),
    )?);
    Ok(())
}
