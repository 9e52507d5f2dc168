//! The state of a beam in time and its byte encoding.
//!
//! [`BeamState`] is what one step changes: the clock, the nodes, the integration points (whose
//! strains are integrated in time, never recomputed: docs/theory.md section 2, "Stored state")
//! and the support reactions of the last step. A failed step is rolled back by restoring a saved
//! `BeamState`. [`Snapshot`] adds the loads and the solver history, including the tangent that
//! Newton keeps across steps ([`KeptTangent`]): enough to continue a run bit for bit;
//! `Simulation::snapshot` and `Simulation::restore` take and put it.
//!
//! Both encode to bytes for checkpoints ([`BeamState::encode`], [`Snapshot::encode`]) in the
//! framed, checksummed format of [`crate::bytes`] (every `f64` by its bits: a decoded state
//! continues bit for bit); FMU states carry a snapshot inside theirs ([`Snapshot::write`]).

use crate::bytes::{frame, unframe, Kind, Reader, Writer, R};
use crate::loads::{Drive, LineLoad, LineStation, Loads, PointLoad, Wrench};
use crate::math::{Quat, Vec3};
use crate::model::BeamModel;
use crate::newton::NextStart;
use crate::scheme::Scheme;

/// Kinematic state of a node.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NodeState {
    /// Position (global).
    pub r: Vec3,
    /// Node frame, material to global.
    pub q: Quat,
    /// Velocity and acceleration (global).
    pub v: Vec3,
    pub a: Vec3,
    /// Angular velocity and acceleration (material, node frame).
    pub omega: Vec3,
    pub alpha: Vec3,
}

/// State of an integration point: strains are integrated in time here, never recomputed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointState {
    /// Material frame.
    pub q: Quat,
    /// Tangent r' (global).
    pub dr: Vec3,
    /// Strain Gamma and curvature K (material).
    pub gamma: Vec3,
    pub kappa: Vec3,
}

/// Everything one step changes: clock, nodes, integration points and support reactions.
#[derive(Clone, Debug, PartialEq)]
pub struct BeamState {
    /// Time.
    pub time: f64,
    pub nodes: Vec<NodeState>,
    pub points: Vec<PointState>,
    /// Force and moment (global) the beam exerts on the support at each node of the last
    /// step or static solve (`None` for a free node).
    pub reactions: Vec<Option<Wrench>>,
}

/// Everything that changes in time: enough to continue a run bit for bit.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    pub state: BeamState,
    pub loads: Loads,
    /// Whether the initial acceleration was set up.
    pub initialized: bool,
    /// Whether a step was taken (the initial acceleration is then final).
    pub stepped: bool,
    /// Length of the last internal dynamic step.
    pub last_step: f64,
    pub last_iterations: usize,
    /// The factorised tangent Newton keeps for the next step (`TangentUpdate::AcrossSteps`,
    /// docs/theory.md (6.5e); under `PerStep` the one a rough or slow step ended with, for the
    /// next step's first increment, (6.5f), or for the next step to inherit, (6.5g)), if any: the next step depends on it, so a restore
    /// refactorises it.
    pub tangent: Option<KeptTangent>,
    /// The last steps' unknowns that Newton's start extrapolates (scheme B; docs/theory.md (6.1b)).
    pub means: StepMeans,
}

/// The unknowns of the last dynamic steps of scheme B (every node's mean velocity and angular
/// velocity over the step) and how well each order of extrapolation predicted them: what
/// Newton's next start reads (docs/theory.md (6.1b)).
#[derive(Clone, Debug, PartialEq)]
pub struct StepMeans {
    /// At most [`MEAN_STEPS`] consecutive steps, oldest first.
    pub steps: Vec<MeanStep>,
    /// Per extrapolation order (0, 1, 2): the smoothed natural logarithm of its relative
    /// prediction error over the steps taken (`+inf`: not measured yet).
    pub scores: [f64; MEAN_STEPS],
}

/// Steps of [`StepMeans`] kept: order 2 extrapolates the last three.
pub const MEAN_STEPS: usize = 3;

/// One step of [`StepMeans`].
#[derive(Clone, Debug, PartialEq)]
pub struct MeanStep {
    /// Start time and length of the step.
    pub t0: f64,
    pub h: f64,
    /// Its converged unknowns, 6 per node (v̄ global, Ω̄ in the node frame).
    pub u: Vec<f64>,
}

/// Two steps of [`StepMeans`] are consecutive when one ends within this fraction of its length
/// from where the next starts (the clock's last step of an error-controlled call lands on the
/// call's end, an ulp from start + length).
pub const CHAIN_SLACK: f64 = 1e-6;

impl MeanStep {
    /// Whether the step ends at `t` (to [`CHAIN_SLACK`] of its length).
    pub fn ends_at(&self, t: f64) -> bool {
        (self.t0 + self.h - t).abs() <= CHAIN_SLACK * self.h
    }
}

impl Default for StepMeans {
    fn default() -> Self {
        StepMeans { steps: Vec::new(), scores: [f64::INFINITY; MEAN_STEPS] }
    }
}

/// The tangent a Newton solve left factorised for the steps that follow, as the data that
/// rebuilds its factors exactly: the assembled matrix (the factorisation is a deterministic
/// function of it) and what the next step's start condition reads.
#[derive(Clone, Debug, PartialEq)]
pub struct KeptTangent {
    /// Scheme and step length of the step it was assembled for.
    pub scheme: Scheme,
    pub h: f64,
    /// The largest contraction of a kept-tangent increment in the last step (docs/theory.md (6.5e)).
    pub contraction: f64,
    /// How the next step starts under `PerStep` (docs/theory.md (6.5f), (6.5g)).
    pub next: NextStart,
    /// The matrix in the column-compressed order of the solver's pattern.
    pub values: Vec<f64>,
    /// The node frames it was made in, one per node: the step's start (docs/theory.md (6.5h)).
    pub frames: Vec<Quat>,
}

pub use crate::bytes::DecodeError;

/// Format of both encodings below (bump on any change of their layout). Format 6 added the
/// frames of the kept tangent ([`KeptTangent::frames`]), format 5 how the
/// next step starts ([`KeptTangent::next`]), format 4 the step means ([`StepMeans`]), format 3
/// the kept tangent ([`KeptTangent`]).
pub const FORMAT: u32 = 6;
const BEAM: Kind = Kind { magic: b"QBBEAM\0\0", format: FORMAT, name: "beam state" };
const SNAPSHOT: Kind = Kind { magic: b"QBSNAP\0\0", format: FORMAT, name: "snapshot" };

impl BeamState {
    /// The reference state of a model at t = 0: at rest, unstrained, no reactions.
    pub fn reference(model: &BeamModel) -> Self {
        let nodes = (0..model.node_count())
            .map(|i| NodeState {
                r: model.node_x0[i],
                q: model.node_q0[i],
                v: Vec3::zeros(),
                a: Vec3::zeros(),
                omega: Vec3::zeros(),
                alpha: Vec3::zeros(),
            })
            .collect();
        let points = model.points.iter().map(|p| PointState { q: p.q0, dr: p.dr0, gamma: p.gamma0, kappa: p.kappa0 }).collect();
        let reactions = model.support.iter().map(|s| s.map(|_| Wrench::zero())).collect();
        BeamState { time: 0.0, nodes, points, reactions }
    }

    /// Writes the payload (no frame: for encodings that carry a snapshot inside theirs).
    pub fn write(&self, w: &mut Writer) {
        // exhaustive destructuring: a new field fails to compile here, not silently
        let BeamState { time, nodes, points, reactions } = self;
        w.f64(*time);
        w.len(nodes.len());
        for NodeState { r, q, v, a, omega, alpha } in nodes {
            w.vec3(r);
            w.quat(q);
            [v, a, omega, alpha].iter().for_each(|x| w.vec3(x));
        }
        w.len(points.len());
        for PointState { q, dr, gamma, kappa } in points {
            w.quat(q);
            [dr, gamma, kappa].iter().for_each(|x| w.vec3(x));
        }
        w.len(reactions.len());
        for r in reactions {
            w.bool(r.is_some());
            if let Some(r) = r {
                w.wrench(r);
            }
        }
    }

    /// Reads what [`Self::write`] wrote.
    pub fn read(r: &mut Reader) -> R<Self> {
        let time = r.f64()?;
        let n = r.len(16 * 8)?;
        let mut nodes = Vec::with_capacity(n);
        for _ in 0..n {
            nodes.push(NodeState { r: r.vec3()?, q: r.quat()?, v: r.vec3()?, a: r.vec3()?, omega: r.vec3()?, alpha: r.vec3()? });
        }
        let n = r.len(13 * 8)?;
        let mut points = Vec::with_capacity(n);
        for _ in 0..n {
            points.push(PointState { q: r.quat()?, dr: r.vec3()?, gamma: r.vec3()?, kappa: r.vec3()? });
        }
        let n = r.len(1)?;
        let mut reactions = Vec::with_capacity(n);
        for _ in 0..n {
            reactions.push(if r.bool()? { Some(r.wrench()?) } else { None });
        }
        Ok(BeamState { time, nodes, points, reactions })
    }

    /// Appends the encoding of this state to `out` (see the module doc).
    pub fn encode(&self, out: &mut Vec<u8>) {
        frame(out, BEAM, |w| self.write(w));
    }

    /// Decodes a state made by [`BeamState::encode`]; `bytes` must be exactly one encoding.
    pub fn decode(bytes: &[u8]) -> Result<Self, DecodeError> {
        unframe(bytes, BEAM, BeamState::read)
    }
}

impl Snapshot {
    /// Writes the payload (no frame: for encodings that carry a snapshot inside theirs).
    pub fn write(&self, w: &mut Writer) {
        let Snapshot {
            state,
            loads: Loads { point, drives, static_start, line, static_line, static_gravity },
            initialized,
            stepped,
            last_step,
            last_iterations,
            tangent,
            means: StepMeans { steps, scores },
        } = self;
        w.bool(*initialized);
        w.bool(*stepped);
        w.f64(*last_step);
        w.len(*last_iterations);
        w.bool(tangent.is_some());
        if let Some(KeptTangent { scheme, h, contraction, next, values, frames }) = tangent {
            match scheme {
                Scheme::Midpoint => w.u8(0),
                Scheme::BetaGamma { beta, gamma } => {
                    w.u8(1);
                    w.f64(*beta);
                    w.f64(*gamma);
                }
                Scheme::Static => w.u8(2),
            }
            w.f64(*h);
            w.f64(*contraction);
            w.u8(match next {
                NextStart::Fresh => 0,
                NextStart::FirstIncrement => 1,
                NextStart::Inherit => 2,
            });
            w.len(values.len());
            values.iter().for_each(|v| w.f64(*v));
            w.len(frames.len());
            frames.iter().for_each(|q| w.quat(q));
        }
        scores.iter().for_each(|x| w.f64(*x));
        w.len(steps.len());
        for MeanStep { t0, h, u } in steps {
            w.f64(*t0);
            w.f64(*h);
            w.len(u.len());
            u.iter().for_each(|x| w.f64(*x));
        }
        state.write(w);
        w.len(point.len());
        for PointLoad { node, follower, force, moment, force_rate, moment_rate, t_set, .. } in point {
            w.len(*node);
            w.bool(*follower);
            [force, moment, force_rate, moment_rate].iter().for_each(|v| w.vec3(v));
            w.f64(*t_set);
        }
        w.len(drives.len());
        for d in drives {
            w.bool(d.is_some());
            if let Some(Drive { velocity, angular_velocity, velocity_rate, angular_rate, t_set, .. }) = d {
                [velocity, angular_velocity, velocity_rate, angular_rate].iter().for_each(|v| w.vec3(v));
                w.f64(*t_set);
            }
        }
        w.len(static_start.len());
        static_start.iter().for_each(|s| w.wrench(s));
        w.len(line.len());
        for (l, start) in line.iter().zip(static_line) {
            w.bool(l.segment.is_some());
            w.len(l.segment.unwrap_or(0));
            w.bool(l.follower);
            w.f64(l.t_set);
            w.len(l.stations.len());
            for (st, s0) in l.stations.iter().zip(start) {
                w.f64(st.at);
                [&st.force, &st.moment, &st.force_rate, &st.moment_rate].iter().for_each(|v| w.vec3(v));
                w.wrench(s0);
            }
            w.len(l.points.len());
            for &(p, k, t) in &l.points {
                w.len(p);
                w.len(k);
                w.f64(t);
            }
        }
        w.f64(*static_gravity);
    }

    /// Reads what [`Self::write`] wrote.
    pub fn read(r: &mut Reader) -> R<Self> {
        let initialized = r.bool()?;
        let stepped = r.bool()?;
        let last_step = r.f64()?;
        let last_iterations = r.index()?;
        let tangent = if r.bool()? {
            let at = r.offset();
            let scheme = match r.u8()? {
                0 => Scheme::Midpoint,
                1 => Scheme::BetaGamma { beta: r.f64()?, gamma: r.f64()? },
                2 => Scheme::Static,
                _ => return Err(DecodeError::Invalid { what: "time scheme", offset: at }),
            };
            let (h, contraction) = (r.f64()?, r.f64()?);
            let at = r.offset();
            let next = match r.u8()? {
                0 => NextStart::Fresh,
                1 => NextStart::FirstIncrement,
                2 => NextStart::Inherit,
                _ => return Err(DecodeError::Invalid { what: "start of the next step", offset: at }),
            };
            let n = r.len(8)?;
            let mut values = Vec::with_capacity(n);
            for _ in 0..n {
                values.push(r.f64()?);
            }
            let n = r.len(4 * 8)?;
            let mut frames = Vec::with_capacity(n);
            for _ in 0..n {
                frames.push(r.quat()?);
            }
            Some(KeptTangent { scheme, h, contraction, next, values, frames })
        } else {
            None
        };
        let mut scores = [0.0; MEAN_STEPS];
        for x in &mut scores {
            *x = r.f64()?;
        }
        let n = r.len(3 * 8)?;
        let mut steps = Vec::with_capacity(n);
        for _ in 0..n {
            let (t0, h) = (r.f64()?, r.f64()?);
            let m = r.len(8)?;
            let mut u = Vec::with_capacity(m);
            for _ in 0..m {
                u.push(r.f64()?);
            }
            steps.push(MeanStep { t0, h, u });
        }
        let means = StepMeans { steps, scores };
        let state = BeamState::read(r)?;
        let n = r.len(8 + 1 + 13 * 8)?;
        let mut point = Vec::with_capacity(n);
        for _ in 0..n {
            point.push(PointLoad {
                node: r.index()?,
                follower: r.bool()?,
                force: r.vec3()?,
                moment: r.vec3()?,
                force_rate: r.vec3()?,
                moment_rate: r.vec3()?,
                t_set: r.f64()?,
                profile: None,
            });
        }
        let n = r.len(1)?;
        let mut drives = Vec::with_capacity(n);
        for _ in 0..n {
            drives.push(if r.bool()? {
                Some(Drive {
                    velocity: r.vec3()?,
                    angular_velocity: r.vec3()?,
                    velocity_rate: r.vec3()?,
                    angular_rate: r.vec3()?,
                    t_set: r.f64()?,
                    profile: None,
                })
            } else {
                None
            });
        }
        let n = r.len(6 * 8)?;
        let mut static_start = Vec::with_capacity(n);
        for _ in 0..n {
            static_start.push(r.wrench()?);
        }
        let n = r.len(8 + 1 + 8 + 8 + 8)?;
        let (mut line, mut static_line) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for _ in 0..n {
            let has_segment = r.bool()?;
            let segment = r.index()?;
            let follower = r.bool()?;
            let t_set = r.f64()?;
            let ns = r.len(8 + 18 * 8)?;
            let (mut stations, mut start) = (Vec::with_capacity(ns), Vec::with_capacity(ns));
            for _ in 0..ns {
                stations.push(LineStation {
                    at: r.f64()?,
                    force: r.vec3()?,
                    moment: r.vec3()?,
                    force_rate: r.vec3()?,
                    moment_rate: r.vec3()?,
                });
                start.push(r.wrench()?);
            }
            let np = r.len(24)?;
            let mut points = Vec::with_capacity(np);
            for _ in 0..np {
                points.push((r.index()?, r.index()?, r.f64()?));
            }
            line.push(LineLoad { segment: has_segment.then_some(segment), follower, stations, t_set, points });
            static_line.push(start);
        }
        let static_gravity = r.f64()?;
        Ok(Snapshot {
            state,
            loads: Loads { point, drives, static_start, line, static_line, static_gravity },
            initialized,
            stepped,
            last_step,
            last_iterations,
            tangent,
            means,
        })
    }

    /// Appends the encoding of this snapshot to `out` (see the module doc).
    pub fn encode(&self, out: &mut Vec<u8>) {
        frame(out, SNAPSHOT, |w| self.write(w));
    }

    /// Decodes a snapshot made by [`Snapshot::encode`]; `bytes` must be exactly one encoding.
    /// Whether it fits a model is checked by `Simulation::restore`.
    pub fn decode(bytes: &[u8]) -> Result<Self, DecodeError> {
        unframe(bytes, SNAPSHOT, Snapshot::read)
    }
}

/// Largest accepted deviation of a frame quaternion's norm from 1 in a decoded state (the
/// solver keeps it within round-off: about 1e-15 per step).
pub const UNIT_TOLERANCE: f64 = 1e-10;

/// Why a decoded snapshot is not a state the solver can produce: a value the setters refuse
/// or a shape that is not the model's.
#[derive(Clone, Debug, PartialEq)]
pub enum InvalidState {
    /// A value that must be finite is NaN or infinite (`what` number `index`).
    NotFinite { what: &'static str, index: usize },
    /// A frame quaternion that is not of unit length.
    NotUnit { what: &'static str, index: usize, norm: f64 },
    /// Another number of `what` than the model has, or another kind at entry `index`.
    Shape { what: &'static str, index: usize },
    /// The length of the last internal step is negative or not finite.
    LastStep(f64),
    /// The step length of the kept tangent is not positive or not finite.
    TangentStep(f64),
    /// The length of a step whose unknowns Newton's start extrapolates is not positive.
    MeanStep(f64),
}

impl std::fmt::Display for InvalidState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            InvalidState::NotFinite { what, index } => {
                write!(f, "{what} {index} has a value that is not finite (NaN or infinite)")
            }
            InvalidState::NotUnit { what, index, norm } => {
                write!(f, "the orientation of {what} {index} has norm {norm} (a rotation has norm 1 within {UNIT_TOLERANCE:e})")
            }
            InvalidState::Shape { what, index } => write!(f, "its {what} do not fit this model (at entry {index})"),
            InvalidState::LastStep(h) => write!(f, "the last internal step {h} is not a step length"),
            InvalidState::TangentStep(h) => write!(f, "the step {h} of the kept Newton tangent is not a step length"),
            InvalidState::MeanStep(h) => write!(f, "the step {h} of the velocity history is not a step length"),
        }
    }
}

impl std::error::Error for InvalidState {}

fn finite(what: &'static str, index: usize, xs: &[f64]) -> Result<(), InvalidState> {
    if xs.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(InvalidState::NotFinite { what, index })
    }
}

fn unit(what: &'static str, index: usize, q: &Quat) -> Result<(), InvalidState> {
    finite(what, index, &[q.w, q.i, q.j, q.k])?;
    let norm = q.norm();
    if (norm - 1.0).abs() <= UNIT_TOLERANCE {
        Ok(())
    } else {
        Err(InvalidState::NotUnit { what, index, norm })
    }
}

impl Snapshot {
    /// Checks a decoded snapshot against `reference`, a snapshot of the model it is meant
    /// for (e.g. that of a fresh build): the same nodes, integration points, supports, drives
    /// and point loads, every value finite, every frame a unit quaternion, a valid last step.
    /// What a solver run produces passes; forged or damaged values do not.
    pub fn check(&self, reference: &Snapshot) -> Result<(), InvalidState> {
        let shape = |what, ok: bool, index| if ok { Ok(()) } else { Err(InvalidState::Shape { what, index }) };
        let (s, r) = (&self.state, &reference.state);
        shape("nodes", s.nodes.len() == r.nodes.len(), s.nodes.len())?;
        shape("integration points", s.points.len() == r.points.len(), s.points.len())?;
        shape("supports", s.reactions.len() == r.reactions.len(), s.reactions.len())?;
        for (i, (a, b)) in s.reactions.iter().zip(&r.reactions).enumerate() {
            shape("supports", a.is_some() == b.is_some(), i)?;
        }
        let (l, lr) = (&self.loads, &reference.loads);
        shape("drives", l.drives.len() == lr.drives.len(), l.drives.len())?;
        for (i, (a, b)) in l.drives.iter().zip(&lr.drives).enumerate() {
            shape("drives", a.is_some() == b.is_some(), i)?;
        }
        shape("point loads", l.point.len() == lr.point.len(), l.point.len())?;
        for (i, (a, b)) in l.point.iter().zip(&lr.point).enumerate() {
            shape("point loads", a.node == b.node && a.follower == b.follower, i)?;
        }
        shape("static loads", l.static_start.len() == lr.static_start.len(), l.static_start.len())?;
        shape("line loads", l.line.len() == lr.line.len() && l.static_line.len() == l.line.len(), l.line.len())?;
        for (i, (a, b)) in l.line.iter().zip(&lr.line).enumerate() {
            let same = a.segment == b.segment
                && a.follower == b.follower
                && a.points == b.points
                && a.stations.len() == b.stations.len()
                && a.stations.iter().zip(&b.stations).all(|(x, y)| x.at == y.at)
                && l.static_line[i].len() == a.stations.len();
            shape("line loads", same, i)?;
        }
        finite("the clock", 0, &[s.time])?;
        if !(self.last_step.is_finite() && self.last_step >= 0.0) {
            return Err(InvalidState::LastStep(self.last_step));
        }
        let m = &self.means;
        shape("velocity history entries", m.steps.len() <= MEAN_STEPS, m.steps.len())?;
        for (i, st) in m.steps.iter().enumerate() {
            shape("velocity history entries", st.u.len() == 6 * s.nodes.len(), i)?;
            finite("velocity history entry", i, &[st.t0, st.h])?;
            finite("velocity history entry", i, &st.u)?;
            if st.h <= 0.0 {
                return Err(InvalidState::MeanStep(st.h));
            }
        }
        // consecutive steps (the solver keeps no other; Newton's start divides by their spacing)
        for (i, w) in m.steps.windows(2).enumerate() {
            shape("velocity history entries", w[0].ends_at(w[1].t0), i + 1)?;
        }
        if let Some(i) = m.scores.iter().position(|x| !(x.is_finite() || *x == f64::INFINITY)) {
            return Err(InvalidState::NotFinite { what: "velocity history score", index: i });
        }
        for (i, n) in s.nodes.iter().enumerate() {
            unit("node", i, &n.q)?;
            for v in [&n.r, &n.v, &n.a, &n.omega, &n.alpha] {
                finite("node", i, v.as_slice())?;
            }
        }
        for (i, p) in s.points.iter().enumerate() {
            unit("integration point", i, &p.q)?;
            for v in [&p.dr, &p.gamma, &p.kappa] {
                finite("integration point", i, v.as_slice())?;
            }
        }
        for (i, w) in s.reactions.iter().enumerate().filter_map(|(i, w)| w.as_ref().map(|w| (i, w))) {
            finite("support reaction", i, w.force.as_slice())?;
            finite("support reaction", i, w.moment.as_slice())?;
        }
        for (i, p) in l.point.iter().enumerate() {
            for v in [&p.force, &p.moment, &p.force_rate, &p.moment_rate] {
                finite("point load", i, v.as_slice())?;
            }
            finite("point load", i, &[p.t_set])?;
        }
        for (i, d) in l.drives.iter().enumerate().filter_map(|(i, d)| d.as_ref().map(|d| (i, d))) {
            for v in [&d.velocity, &d.angular_velocity, &d.velocity_rate, &d.angular_rate] {
                finite("drive", i, v.as_slice())?;
            }
            finite("drive", i, &[d.t_set])?;
        }
        for (i, w) in l.static_start.iter().enumerate() {
            finite("static load", i, w.force.as_slice())?;
            finite("static load", i, w.moment.as_slice())?;
        }
        for (i, (ld, start)) in l.line.iter().zip(&l.static_line).enumerate() {
            for st in &ld.stations {
                for v in [&st.force, &st.moment, &st.force_rate, &st.moment_rate] {
                    finite("line load", i, v.as_slice())?;
                }
            }
            for w in start {
                finite("line load", i, w.force.as_slice())?;
                finite("line load", i, w.moment.as_slice())?;
            }
            finite("line load", i, &[ld.t_set])?;
        }
        if !(l.static_gravity == 0.0 || l.static_gravity == 1.0) {
            return Err(InvalidState::Shape { what: "static gravity", index: 0 });
        }
        if let Some(t) = &self.tangent {
            // (its number of entries is the model's: `Simulation::restore` checks it)
            let scheme = match t.scheme {
                Scheme::BetaGamma { beta, gamma } => vec![beta, gamma],
                _ => vec![],
            };
            finite("kept tangent", 0, &scheme)?;
            finite("kept tangent", 0, &[t.contraction])?;
            finite("kept tangent", 0, &t.values)?;
            shape("kept tangent frames", t.frames.len() == s.nodes.len(), t.frames.len())?;
            for (i, q) in t.frames.iter().enumerate() {
                unit("kept tangent frame", i, q)?;
            }
            if !(t.h.is_finite() && t.h > 0.0) {
                return Err(InvalidState::TangentStep(t.h));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Snapshot {
        let v = |k: f64| Vec3::new(k.sin(), (2.0 * k).cos() * 1e-300, -k / 3.0);
        let node = |k: f64| NodeState {
            r: v(k),
            q: Quat::new(0.1 * k, -0.2, 0.3, 1.0 / 3.0),
            v: v(k + 1.0),
            a: v(k + 2.0),
            omega: v(k + 3.0),
            alpha: Vec3::new(f64::MIN_POSITIVE / 2.0, -0.0, f64::MAX),
        };
        let point = |k: f64| PointState { q: Quat::new(k, 0.5, -0.5, 0.7), dr: v(k * 7.0), gamma: v(k * 11.0), kappa: v(-k) };
        let state = BeamState {
            time: 0.1 + 0.2,
            nodes: (0..5).map(|k| node(k as f64)).collect(),
            points: (0..4).map(|k| point(k as f64)).collect(),
            reactions: vec![Some(Wrench::new(v(9.0), v(10.0))), None, None, None, Some(Wrench::zero())],
        };
        let mut loads = Loads::new(&[None, None, None, None, Some(crate::model::SupportKind::Driven)]);
        let id = loads.add_point_load(2, true, 0.05);
        loads.set_load(id, v(4.0), v(5.0), 0.07);
        loads.set_load_rate(id, v(6.0), v(7.0), 0.09);
        loads.set_drive(
            4,
            Drive {
                velocity: v(1.5),
                angular_velocity: v(2.5),
                velocity_rate: v(3.5),
                angular_rate: v(4.5),
                t_set: 0.2,
                profile: None,
            },
        );
        loads.static_start[0] = Wrench::new(v(8.0), v(8.5));
        let tangent = Some(KeptTangent {
            scheme: Scheme::BetaGamma { beta: 0.6, gamma: 0.55 },
            h: 1e-3,
            contraction: 0.03,
            next: NextStart::Inherit,
            values: vec![1.5, -0.0, f64::MIN_POSITIVE, -2e300],
            frames: (0..5).map(|k| crate::math::quat_exp(&v(k as f64 + 0.5))).collect(),
        });
        let mean = |t0: f64, k: f64| MeanStep {
            t0,
            h: 1e-3,
            u: (0..30).map(|i| if i == 7 { -0.0 } else { k * i as f64 - 1.0 }).collect(),
        };
        let means = StepMeans { steps: vec![mean(0.1, 0.25), mean(0.101, -1e-300)], scores: [-3.5, f64::INFINITY, -0.0] };
        Snapshot { state, loads, initialized: true, stepped: false, last_step: 1e-3, last_iterations: 17, tangent, means }
    }

    fn bits(s: &Snapshot) -> Vec<u64> {
        // every f64 of the snapshot by its bits (PartialEq would let -0.0 == 0.0 pass)
        let mut out = Vec::new();
        s.encode(&mut out);
        out.chunks(8).map(|c| c.iter().fold(0u64, |h, &b| h << 8 | u64::from(b))).collect()
    }

    #[test]
    fn beam_state_and_snapshot_round_trip_bit_exactly() {
        let s = sample();
        let mut bytes = Vec::new();
        s.state.encode(&mut bytes);
        let back = BeamState::decode(&bytes).unwrap();
        assert_eq!(back, s.state);
        let mut again = Vec::new();
        back.encode(&mut again);
        assert_eq!(again, bytes);
        let mut bytes = Vec::new();
        s.encode(&mut bytes);
        let back = Snapshot::decode(&bytes).unwrap();
        assert_eq!(back, s);
        assert_eq!(bits(&back), bits(&s));
        assert_eq!(back.state.nodes[0].alpha.y.to_bits(), (-0.0f64).to_bits());
    }

    #[test]
    fn truncated_garbled_or_foreign_bytes_are_refused() {
        let s = sample();
        let mut bytes = Vec::new();
        s.encode(&mut bytes);
        for n in [0, 7, 8, 19, 20, bytes.len() / 2, bytes.len() - 1] {
            assert!(Snapshot::decode(&bytes[..n]).is_err(), "truncated to {n} bytes");
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(matches!(Snapshot::decode(&longer), Err(DecodeError::Length { .. })));
        for k in [0, 9, 13, 25, bytes.len() / 2, bytes.len() - 3] {
            let mut bad = bytes.clone();
            bad[k] ^= 0x10;
            assert!(Snapshot::decode(&bad).is_err(), "byte {k} flipped");
        }
        let mut bad = bytes.clone();
        bad[30] ^= 1;
        assert_eq!(Snapshot::decode(&bad), Err(DecodeError::Checksum));
        let mut state = Vec::new();
        s.state.encode(&mut state);
        assert_eq!(Snapshot::decode(&state), Err(DecodeError::WrongMagic { expected: "snapshot" }));
        assert_eq!(BeamState::decode(&bytes), Err(DecodeError::WrongMagic { expected: "beam state" }));
        let mut future = state.clone();
        future[8] = 9;
        assert_eq!(BeamState::decode(&future), Err(DecodeError::Format { found: 9, supported: FORMAT }));
        // a count beyond the data, with a valid checksum: refused by the bounds checks
        let mut forged = Vec::new();
        frame(&mut forged, BEAM, |w| {
            w.f64(0.0);
            w.u64(u64::MAX);
        });
        assert!(matches!(BeamState::decode(&forged), Err(DecodeError::Invalid { .. })));
        let mut forged = Vec::new();
        frame(&mut forged, BEAM, |w| {
            s.state.write(w);
            w.bool(true);
        });
        assert_eq!(BeamState::decode(&forged), Err(DecodeError::Trailing { bytes: 1 }));
    }
}
