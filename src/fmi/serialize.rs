//! Byte format of a serialised FMU state: the version-neutral instance
//! [`Core`] with the snapshot of its running scene.
//!
//! ```text
//! magic "QBFMUST\0" | format u32 | payload length u64 | payload | FNV-1a-64 of all before
//! payload: guid | state | times and flags | step counts | variable values (tagged) |
//!          input slopes | has model u8 [ | simulation snapshot (Snapshot::write) ]
//! ```
//! The frame and its checks are the core's ([`crate::bytes`]), and so is the snapshot's
//! payload ([`Snapshot::write`]): library checkpoints and FMU states share one encoding of the
//! beam. Decoding checks magic, version, length, checksum and the guid before it reads the
//! payload with bounds checks, then checks every value with the setters' rules (finite
//! values, unit quaternions, consistent clocks and state code) and the beam state against a
//! fresh build of the serialised parameters (the instance's [`BuildCache`]: the parameters
//! are re-checked by the scene), so a forged or damaged state is refused. The result is an
//! in-memory state ([`Saved`]); nothing of the decoding instance's state is touched (the
//! cache may keep a new fresh build: it holds no state).

use super::binding::{SceneInterface, Value};
use super::instance::{Core, ModelState, Saved, TIME_EPS};
use super::phase::Phase;
use crate::bytes::{self, frame, unframe, Reader, Writer};
use crate::runtime::{BuildCache, BuildError, Counts, ParamError};
use crate::scene::interface::{Causality, Kind, Role};
use crate::simulation::Snapshot;
use crate::state::InvalidState;
use std::fmt;
use std::sync::Arc;

/// Why bytes are not a state of this FMU.
#[derive(Debug)]
pub enum DecodeError {
    /// Not a framed state of this format, or its bytes are damaged (see [`bytes::DecodeError`]).
    Bytes(bytes::DecodeError),
    /// The state is of another interface.
    Guid {
        found: String,
        expected: String,
    },
    Phase(u8),
    Values {
        n: usize,
        expected: usize,
    },
    /// The value of variable `index` has a tag that does not fit its type.
    Tag {
        index: usize,
        name: String,
        tag: u8,
        kind: Kind,
    },
    Slopes {
        n: usize,
        expected: usize,
    },
    /// The serialised parameters are refused.
    Param(ParamError),
    Build(BuildError),
    /// The simulation snapshot holds values the solver cannot produce.
    Invalid(InvalidState),
    /// Variable `index` holds a Real value that is not finite (the setters refuse those).
    NotFinite {
        index: usize,
        name: String,
    },
    /// A slope that is not finite, or one of a variable that is not an input.
    Slope {
        index: usize,
        name: String,
    },
    /// The clocks do not fit together (`what`, the value found).
    Clock {
        what: &'static str,
        value: f64,
    },
    /// A negative step count.
    Counts,
    /// Output `index` of the state would not be finite.
    Output {
        index: usize,
        name: String,
    },
    /// The state code says the FMU has (or has not) a model, the state disagrees.
    Model {
        phase: Phase,
        has_model: bool,
    },
}

impl fmt::Display for DecodeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DecodeError::Bytes(bytes::DecodeError::Format { found, supported }) => {
                let by = if found < supported { "an earlier" } else { "a later" };
                write!(
                    f,
                    "the state was saved by {by} version of this FMU (state format {found}; this version reads format \
                     {supported} only): restore it with the version that saved it, or run to that point again and save \
                     the state with this version"
                )
            }
            DecodeError::Bytes(e) => e.fmt(f),
            DecodeError::Guid { found, expected } => {
                write!(f, "the state belongs to another interface (guid {found}, this FMU is {expected})")
            }
            DecodeError::Phase(c) => write!(f, "invalid state code {c}"),
            DecodeError::Values { n, expected } => write!(f, "{n} variable values, the interface has {expected}"),
            DecodeError::Tag { index, name, tag, kind } => {
                write!(f, "value {index} ({name}): tag {tag} does not fit type {}", kind.name())
            }
            DecodeError::Slopes { n, expected } => write!(f, "{n} input slopes, the interface has {expected} variables"),
            DecodeError::Param(e) => e.fmt(f),
            DecodeError::Build(e) => e.fmt(f),
            DecodeError::Invalid(e) => write!(f, "the beam state is not one the solver can produce: {e}"),
            DecodeError::NotFinite { index, name } => {
                write!(f, "value {index} ({name}) is not finite (NaN or infinite), which fmi2SetReal refuses")
            }
            DecodeError::Slope { index, name } => {
                write!(f, "the input slope of {name} (value {index}) is not finite or not that of an input")
            }
            DecodeError::Clock { what, value } => write!(f, "{what} ({value}) does not fit the other times of the state"),
            DecodeError::Counts => write!(f, "a negative step count"),
            DecodeError::Output { index, name } => {
                write!(f, "output {name} (value {index}) of the state is not finite (the state holds values out of range)")
            }
            DecodeError::Model { phase, has_model } => {
                write!(f, "the state code ({phase}) does not fit a state {} a model", if *has_model { "with" } else { "without" })
            }
        }
    }
}

impl std::error::Error for DecodeError {}

impl From<bytes::DecodeError> for DecodeError {
    fn from(e: bytes::DecodeError) -> DecodeError {
        DecodeError::Bytes(e)
    }
}

impl From<ParamError> for DecodeError {
    fn from(e: ParamError) -> DecodeError {
        DecodeError::Param(e)
    }
}

impl From<BuildError> for DecodeError {
    fn from(e: BuildError) -> DecodeError {
        DecodeError::Build(e)
    }
}

impl From<InvalidState> for DecodeError {
    fn from(e: InvalidState) -> DecodeError {
        DecodeError::Invalid(e)
    }
}

/// Format 7: the snapshot's kept tangent carries the node frames it was made in (format 6 did
/// not); format 6 added how the next step starts;
/// format 5 added the step means Newton's start extrapolates, format 4 the tangent Newton keeps
/// across steps, format 2 wrote its own copy of the snapshot.
const FMU_STATE: bytes::Kind = bytes::Kind { magic: b"QBFMUST\0", format: 7, name: "FMU state" };

type R<T> = Result<T, DecodeError>;

/// The phase codes of the format (3 and 5 were StepInProgress and StepCanceled, never entered).
fn phase_code(p: Phase) -> u8 {
    match p {
        Phase::Instantiated => 0,
        Phase::InitializationMode => 1,
        Phase::StepComplete => 2,
        Phase::StepFailed => 4,
        Phase::Terminated => 6,
        Phase::Error => 7,
    }
}

fn phase_from(c: u8) -> R<Phase> {
    Ok(match c {
        0 => Phase::Instantiated,
        1 => Phase::InitializationMode,
        2 => Phase::StepComplete,
        4 => Phase::StepFailed,
        6 => Phase::Terminated,
        7 => Phase::Error,
        _ => return Err(DecodeError::Phase(c)),
    })
}

fn write_core(p: &mut Writer, saved: &Saved) {
    let core = &saved.core;
    p.str(core.si.guid());
    p.u8(phase_code(core.phase));
    p.f64(core.start_time);
    p.bool(core.stop_time.is_some());
    p.f64(core.stop_time.unwrap_or(0.0));
    p.f64(core.time);
    p.bool(core.model_stale);
    p.bool(core.inputs_stale);
    p.bool(core.terminated);
    p.f64(core.last_successful_time);
    // the counts of the last step live in the running scene (zero without one)
    let counts = saved.model.as_ref().map(|m| m.counts).unwrap_or_default();
    p.i32(counts.iterations);
    p.i32(counts.steps);
    p.i32(counts.halvings);
    p.len(core.values.len());
    for v in &core.values {
        match v {
            Value::Real(x) => {
                p.u8(0);
                p.f64(*x);
            }
            Value::Integer(x) => {
                p.u8(1);
                p.i32(*x);
            }
            Value::Boolean(x) => {
                p.u8(2);
                p.bool(*x);
            }
            Value::String(s) => {
                p.u8(3);
                p.str(s);
            }
        }
    }
    p.len(core.slopes.len());
    core.slopes.iter().for_each(|x| p.f64(*x));
    p.bool(saved.model.is_some());
    if let Some(m) = &saved.model {
        m.snapshot.write(p);
    }
}

/// An upper estimate of the encoded size (reserved at once, so that a failed allocation is
/// an error, not an abort).
fn size_estimate(saved: &Saved) -> usize {
    let core = &saved.core;
    let strings: usize = core.values.iter().map(|v| if let Value::String(s) = v { s.len() } else { 0 }).sum();
    let snapshot = saved.model.as_ref().map_or(0, |m| {
        let (s, l) = (&m.snapshot.state, &m.snapshot.loads);
        64 + s.nodes.len() * 19 * 8
            + s.points.len() * 13 * 8
            + s.reactions.len() * (1 + 6 * 8)
            + l.point.len() * (9 + 13 * 8)
            + l.drives.len() * (1 + 13 * 8)
            + l.static_start.len() * 6 * 8
            + 64
    });
    256 + core.si.guid().len() + core.values.len() * 17 + strings + core.slopes.len() * 8 + snapshot
}

/// Encodes an FMU state; Err if the buffer cannot be allocated.
pub fn encode(saved: &Saved) -> Result<Vec<u8>, std::collections::TryReserveError> {
    let mut out = Vec::new();
    out.try_reserve_exact(size_estimate(saved))?;
    frame(&mut out, FMU_STATE, |p| write_core(p, saved));
    Ok(out)
}

/// Decodes an FMU state made by [`encode`] (of this interface) and checks every value with
/// the setters' rules: finite values, unit quaternions, consistent clocks, the state code
/// consistent with having a model, the parameters accepted by the scene and the beam state of
/// the shape of the model they build (through `builds`, which keeps the last build).
pub fn decode(bytes: &[u8], si: &Arc<SceneInterface>, builds: &mut BuildCache<Vec<Value>>) -> R<Saved> {
    unframe(bytes, FMU_STATE, |r| read_core(r, si, builds))
}

fn read_core(r: &mut Reader, si: &Arc<SceneInterface>, builds: &mut BuildCache<Vec<Value>>) -> R<Saved> {
    let guid = r.str()?;
    if guid != si.guid() {
        return Err(DecodeError::Guid { found: guid, expected: si.guid().to_owned() });
    }
    let mut core = Core::new(si.clone());
    let variables = si.variables();
    core.phase = phase_from(r.u8()?)?;
    core.start_time = r.f64()?;
    let has_stop = r.bool()?;
    let stop = r.f64()?;
    core.stop_time = has_stop.then_some(stop);
    core.time = r.f64()?;
    core.model_stale = r.bool()?;
    core.inputs_stale = r.bool()?;
    core.terminated = r.bool()?;
    core.last_successful_time = r.f64()?;
    let counts = Counts { iterations: r.i32()?, steps: r.i32()?, halvings: r.i32()? };
    let n = r.len(2)?;
    if n != variables.len() {
        return Err(DecodeError::Values { n, expected: variables.len() });
    }
    for (i, v) in variables.iter().enumerate() {
        let value = match (r.u8()?, v.kind) {
            (0, Kind::Real) => Value::Real(r.f64()?),
            (1, Kind::Integer) => Value::Integer(r.i32()?),
            (2, Kind::Boolean) => Value::Boolean(r.bool()?),
            (3, Kind::String) => Value::String(r.str()?),
            (tag, kind) => return Err(DecodeError::Tag { index: i, name: v.name.clone(), tag, kind }),
        };
        core.values[i] = value;
    }
    let n = r.len(8)?;
    if n != variables.len() {
        return Err(DecodeError::Slopes { n, expected: variables.len() });
    }
    for s in core.slopes.iter_mut() {
        *s = r.f64()?;
    }
    let snapshot = if r.bool()? { Some(Snapshot::read(r)?) } else { None };
    check_core(&core, &counts, snapshot.is_some())?;
    let model = match snapshot {
        // a model about to be rebuilt (parameters changed in initialisation mode) is not
        // part of the state (states of earlier versions may carry one)
        Some(_) if core.model_stale => None,
        Some(snapshot) => {
            let running = builds.fresh(core.params(), core.start_time, || si.setup(&core.values).map_err(DecodeError::from))?;
            snapshot.check(&running.snapshot())?;
            // what the host will read of it: finite (a finite but huge value can overflow)
            let mut probe = running.clone();
            probe.restore(&snapshot).map_err(|_| InvalidState::Shape { what: "beam state", index: 0 })?;
            for (i, v) in si.variables().iter().enumerate() {
                if let Role::Output(p) = v.role {
                    if probe.read(p).is_ok_and(|x| !x.is_finite()) {
                        return Err(DecodeError::Output { index: i, name: v.name.clone() });
                    }
                }
            }
            let t = snapshot.state.time;
            if (t - core.time).abs() > TIME_EPS * core.time.abs().max(1.0) {
                return Err(DecodeError::Clock { what: "the beam's time", value: t });
            }
            Some(ModelState { snapshot, counts })
        }
        None => None,
    };
    Ok(Saved { core, model })
}

/// The setters' and the state machine's rules on what was decoded besides the beam.
fn check_core(core: &Core, counts: &Counts, has_model: bool) -> R<()> {
    let variables = core.si.variables();
    for (i, (v, value)) in variables.iter().zip(&core.values).enumerate() {
        if matches!(value, Value::Real(x) if !x.is_finite()) {
            return Err(DecodeError::NotFinite { index: i, name: v.name.clone() });
        }
    }
    for (i, (v, s)) in variables.iter().zip(&core.slopes).enumerate() {
        if !s.is_finite() || (*s != 0.0 && v.causality != Causality::Input) {
            return Err(DecodeError::Slope { index: i, name: v.name.clone() });
        }
    }
    if counts.iterations < 0 || counts.steps < 0 || counts.halvings < 0 {
        return Err(DecodeError::Counts);
    }
    let clock = |what, value: f64| Err(DecodeError::Clock { what, value });
    let (start, t) = (core.start_time, core.time);
    if !start.is_finite() {
        return clock("startTime", start);
    }
    let tol = |x: f64| TIME_EPS * x.abs().max(1.0);
    if let Some(stop) = core.stop_time {
        if !(stop.is_finite() && stop >= start) {
            return clock("stopTime", stop);
        }
        if t > stop + tol(stop) {
            return clock("the time", t);
        }
    }
    if !(t.is_finite() && t >= start - tol(start)) {
        return clock("the time", t);
    }
    let lst = core.last_successful_time;
    let stepping = matches!(core.phase, Phase::StepComplete | Phase::StepFailed | Phase::Terminated);
    if !lst.is_finite() || (stepping && !(lst >= start - tol(start) && lst <= t + tol(t))) {
        return clock("the last successful time", lst);
    }
    let consistent = match core.phase {
        Phase::Instantiated => !has_model,
        Phase::StepComplete | Phase::StepFailed | Phase::Terminated => has_model && !core.model_stale,
        Phase::InitializationMode | Phase::Error => true,
    };
    if !consistent {
        return Err(DecodeError::Model { phase: core.phase, has_model });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A state decoded through the build cache (hit) is the state decoded from a fresh build:
    /// the same bytes again, and the same next steps.
    #[test]
    fn decoding_through_the_build_cache_equals_a_fresh_build() {
        let si = SceneInterface::default_scene().unwrap();
        let mut core = Core::new(si.clone());
        core.setup_experiment(0.0, None).unwrap();
        core.enter_initialization();
        let fz = si.iface.index_of("tip.force.z").unwrap();
        core.set_one(fz, Value::Real(-80.0)).unwrap();
        core.exit_initialization().unwrap();
        for k in 0..3 {
            core.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        let bytes = encode(&core.save()).unwrap();
        let mut cache = BuildCache::default();
        let restore = |saved: &Saved, cache: &mut BuildCache<Vec<Value>>| {
            let mut c = Core::new(si.clone());
            c.restore(saved, cache).unwrap();
            c
        };
        let fresh = restore(&decode(&bytes, &si, &mut BuildCache::default()).unwrap(), &mut BuildCache::default());
        let first = restore(&decode(&bytes, &si, &mut cache).unwrap(), &mut cache); // builds
        let mut again = restore(&decode(&bytes, &si, &mut cache).unwrap(), &mut cache); // clones the cached build
        assert_eq!(encode(&first.save()).unwrap(), bytes);
        assert_eq!(encode(&again.save()).unwrap(), bytes);
        let mut fresh = fresh;
        for k in 3..6 {
            fresh.do_step(k as f64 * 1e-3, 1e-3).unwrap();
            again.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        assert_eq!(encode(&again.save()).unwrap(), encode(&fresh.save()).unwrap());
        // another parameter set is built anew, not taken from the cache
        let ea = si.iface.index_of("EA").unwrap();
        let mut other = Core::new(si.clone());
        other.setup_experiment(0.0, None).unwrap();
        other.enter_initialization();
        other.set_one(ea, Value::Real(2e7)).unwrap();
        other.exit_initialization().unwrap();
        let decoded = restore(&decode(&encode(&other.save()).unwrap(), &si, &mut cache).unwrap(), &mut cache);
        assert_eq!(decoded.values[ea], Value::Real(2e7));
        let sim = decoded.running.as_ref().unwrap().simulation();
        assert_eq!(sim.model().spec().geometry.segments[0].section.ea, 2e7);
    }
}
