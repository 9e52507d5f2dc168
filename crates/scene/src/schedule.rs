//! A port's time tables, `<schedule>`: loads or drive velocities as functions of time that
//! add to the port's inputs, so that a scene reproduces its benchmark with no input at all
//! (and a host's inputs act on top). Nested in the `<port>` they act on:
//!
//! ```xml
//! <port name="elbow" at="leg1.end">
//!   <load force="0 0 0"/>
//!   <schedule times="0 1 2" values="0 1 0" force="0 0 50"/>          <!-- piecewise linear -->
//! </port>
//! <port name="hub" at="start" support="driven">
//!   <schedule ramp="cycloidal" start="0" duration="15" angularVelocity="0 0 6"/>
//! </port>
//! ```
//!
//! A schedule is a scalar time function p(t) (a table, or a smooth ramp from 0 to 1) times
//! the amplitude vectors it names: `force`, `moment` on a port with a `<load>` (in the load's
//! frame: global, or material if the follower switch is on), `velocity`, `angularVelocity`
//! (global) on a driven support. Several schedules of a port add up. The tables are data of
//! the scene, not parameters; one parameter per port, `<port>.schedule` (start value 1),
//! scales all of that port's schedules (0 switches them off).

use crate::error::{Entity, SceneError, Violation, R};
use crate::params::{field, number, vec3, Builder, Rule, P};
use crate::port::{RawPort, Support};
use serde::Deserialize;

/// `<schedule>`: a time function and the amplitudes it multiplies.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSchedule {
    #[serde(rename = "@times")]
    pub times: Option<String>,
    #[serde(rename = "@values")]
    pub values: Option<String>,
    #[serde(rename = "@ramp")]
    pub ramp: Option<String>,
    #[serde(rename = "@start")]
    pub start: Option<String>,
    #[serde(rename = "@duration")]
    pub duration: Option<String>,
    #[serde(rename = "@force")]
    pub force: Option<String>,
    #[serde(rename = "@moment")]
    pub moment: Option<String>,
    #[serde(rename = "@velocity")]
    pub velocity: Option<String>,
    #[serde(rename = "@angularVelocity")]
    pub angular_velocity: Option<String>,
}

/// The scalar time function p(t) of a schedule.
#[derive(Clone, Debug, PartialEq)]
pub enum TimeTable {
    /// Piecewise linear through (times[k], values[k]), times strictly increasing; held
    /// at the first value before the first time and at the last value after the last.
    Linear { times: Vec<f64>, values: Vec<f64> },
    /// p = (1 - cos(pi s)) / 2 with s = (t - start) / duration clamped to [0, 1].
    Cosine { start: f64, duration: f64 },
    /// p = s - sin(2 pi s) / (2 pi), s as above: zero slope at both ends (the rate of the
    /// spin-up angle of S6).
    Cycloidal { start: f64, duration: f64 },
}

/// What a schedule drives at its port.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scheduled {
    Force,
    Moment,
    Velocity,
    AngularVelocity,
}

impl Scheduled {
    pub const ALL: [(&'static str, Scheduled); 4] = [
        ("force", Scheduled::Force),
        ("moment", Scheduled::Moment),
        ("velocity", Scheduled::Velocity),
        ("angularVelocity", Scheduled::AngularVelocity),
    ];
    pub fn name(self) -> &'static str {
        Scheduled::ALL.iter().find(|(_, q)| *q == self).map(|(n, _)| *n).unwrap_or("force")
    }
}

/// A checked schedule: p(t) and the amplitude of each quantity it drives.
#[derive(Clone, Debug, PartialEq)]
pub struct Schedule {
    pub table: TimeTable,
    pub amplitudes: Vec<(Scheduled, [f64; 3])>,
}

/// The schedules of a port, checked against its load and support, and the scale parameter
/// `<port>.schedule` when there is at least one (a numerics parameter, after the load
/// switches).
pub(crate) fn schedules(
    b: &mut Builder,
    rp: &RawPort,
    support: Option<Support>,
    has_load: bool,
) -> R<(Vec<Schedule>, Option<P>)> {
    let pn = &rp.name;
    let here = || Entity::Port(pn.clone());
    let mut out = Vec::new();
    for rs in &rp.schedules {
        let what = |a: &str| format!("port {pn}: schedule {a}");
        let table = match (&rs.times, &rs.values, &rs.ramp) {
            (Some(t), Some(v), None) => {
                if rs.start.is_some() || rs.duration.is_some() {
                    return Err(SceneError::rule(here(), Violation::ScheduleStartWithTable));
                }
                let times = list(&what("times"), t)?;
                let values = list(&what("values"), v)?;
                if times.len() != values.len() || times.is_empty() {
                    return Err(SceneError::rule(
                        here(),
                        Violation::ScheduleLengths { times: times.len(), values: values.len() },
                    ));
                }
                if let Some(k) = times.windows(2).position(|w| w[1] <= w[0]) {
                    return Err(SceneError::rule(
                        here(),
                        Violation::ScheduleTimesOrder(times[k].to_string(), times[k + 1].to_string()),
                    ));
                }
                TimeTable::Linear { times, values }
            }
            (None, None, Some(kind)) => {
                let start = rs.start.as_deref().map(|s| number(&what("start"), s)).transpose()?.unwrap_or(0.0);
                let duration = rs
                    .duration
                    .as_deref()
                    .map(|s| number(&what("duration"), s))
                    .transpose()?
                    .ok_or_else(|| SceneError::rule(here(), Violation::Missing("duration (of the schedule's ramp)")))?;
                if duration <= 0.0 {
                    return Err(SceneError::rule(here(), Violation::ScheduleDuration(duration.to_string())));
                }
                match kind.as_str() {
                    "cosine" => TimeTable::Cosine { start, duration },
                    "cycloidal" => TimeTable::Cycloidal { start, duration },
                    other => return Err(SceneError::rule(here(), Violation::ScheduleRamp(other.to_owned()))),
                }
            }
            _ => return Err(SceneError::rule(here(), Violation::ScheduleShape)),
        };
        let mut amplitudes = Vec::new();
        for (text, q) in [&rs.force, &rs.moment, &rs.velocity, &rs.angular_velocity].into_iter().zip(Scheduled::ALL) {
            let Some(text) = text else { continue };
            let (name, q) = q;
            let fits = match q {
                Scheduled::Force | Scheduled::Moment => has_load,
                Scheduled::Velocity | Scheduled::AngularVelocity => support == Some(Support::Driven),
            };
            if !fits {
                return Err(SceneError::rule(here(), Violation::ScheduleQuantity(name)));
            }
            amplitudes.push((q, vec3(&what(name), text)?));
        }
        if amplitudes.is_empty() {
            return Err(SceneError::rule(here(), Violation::ScheduleEmpty));
        }
        out.push(Schedule { table, amplitudes });
    }
    let scale = if out.is_empty() {
        None
    } else {
        Some(b.real(
            Builder::name(Some(pn), "schedule"),
            "1",
            &field(None, None, Rule::Finite),
            format!("Factor on the scheduled loads or drive of port {pn} (the <schedule> tables of the scene file; 1 as written, 0 switches them off); they add to the inputs"),
        )?)
    };
    Ok((out, scale))
}

/// A list of finite numbers (times or values of a table).
fn list(what: &str, text: &str) -> R<Vec<f64>> {
    text.split(|c: char| c.is_whitespace() || c == ',').filter(|s| !s.is_empty()).map(|s| number(what, s)).collect()
}

#[cfg(test)]
mod tests {
    use crate::error::{Entity, SceneError, Violation};
    use crate::parse;
    use crate::schedule::{Scheduled, TimeTable};

    fn right_angle() -> String {
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/right-angle.xml")).unwrap()
    }

    #[test]
    fn the_right_angle_elbow_force_is_scheduled() {
        let s = parse(&right_angle()).unwrap();
        let elbow = &s.ports[s.port("elbow").unwrap()];
        assert_eq!(elbow.schedules.len(), 1);
        assert_eq!(elbow.schedules[0].table, TimeTable::Linear { times: vec![0.0, 1.0, 2.0], values: vec![0.0, 1.0, 0.0] });
        assert_eq!(elbow.schedules[0].amplitudes, vec![(Scheduled::Force, [0.0, 0.0, 50.0])]);
        assert_eq!(s.params[elbow.schedule_scale.unwrap()].name, "elbow.schedule");
    }

    #[test]
    fn schedule_errors_say_what_to_change() {
        let base = right_angle();
        let elbow = || Entity::Port("elbow".into());
        for (from, to, rule) in [
            ("times=\"0 1 2\"", "times=\"0 2 1\"", Violation::ScheduleTimesOrder("2".into(), "1".into())),
            ("times=\"0 1 2\"", "times=\"0 1\"", Violation::ScheduleLengths { times: 2, values: 3 }),
            ("force=\"0 0 50\"", "velocity=\"0 0 50\"", Violation::ScheduleQuantity("velocity")),
            ("force=\"0 0 50\"", "", Violation::ScheduleEmpty),
            ("times=\"0 1 2\" values=\"0 1 0\"", "ramp=\"cosine\" duration=\"-1\"", Violation::ScheduleDuration("-1".into())),
            ("times=\"0 1 2\" values=\"0 1 0\"", "ramp=\"smooth\" duration=\"1\"", Violation::ScheduleRamp("smooth".into())),
            ("times=\"0 1 2\"", "", Violation::ScheduleShape),
            ("values=\"0 1 0\"", "values=\"0 1 0\" start=\"1\"", Violation::ScheduleStartWithTable),
        ] {
            let text = base.replacen(from, to, 1);
            assert_ne!(text, base, "{from}");
            assert_eq!(parse(&text).unwrap_err().unlocated(), &SceneError::rule(elbow(), rule), "{to}");
        }
        let msg = parse(&base.replacen("times=\"0 1 2\"", "times=\"0 2 1\"", 1)).unwrap_err().to_string();
        assert_eq!(msg, "port elbow: the schedule's times must increase (2 is followed by 1) (line 28, column 15)");
    }
}
