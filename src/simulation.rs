//! The simulation: the driver of a beam in time over the solver core, and its outputs.
//!
//! [`Simulation`] owns a built model, the [`BeamState`], the [`Loads`] and the solver storage,
//! and drives them: sub-steps of an `advance` (landing exactly on its end), the rotation limit,
//! halving of failed steps within the work cap, static load paths, the consistent initial
//! acceleration, and the means of the support reactions over an advance (impulse / duration).
//! One step is the scheme's predictor ([`crate::scheme`]; in scheme B extrapolated from the last
//! steps where that predicts better, `predictor.rs`), Newton ([`crate::newton`]) on the
//! assembled residual and tangent ([`crate::assembly`]), and the commit of the converged state.
//! The outputs read the state ([`crate::outputs`]); a [`Snapshot`] saves and restores it all.
//!
//! docs/theory.md: step control (6.7) (sub-steps, rotation limit, halving, work cap), static
//! load paths (5.1), the consistent initial acceleration (3.9), reaction means (8.2).
//!
//! ```
//! use quatbeam::model::*;
//! use quatbeam::simulation::*;
//! use quatbeam::math::Vec3;
//! let section = Section { ea: 1e6, ga2: 1e6, ga3: 1e6, gj: 1e2, ei2: 1e2, ei3: 1e2,
//!                         rho_a: 1.0, rho_j: [1e-2, 5e-3, 5e-3] };
//! let spec = ModelSpec {
//!     geometry: Geometry { origin: [0.0; 3], initial_frame: [1.0, 0.0, 0.0, 0.0],
//!                          segments: vec![Segment::straight(1.0, 4, section)] },
//!     discretisation: Discretisation::default(),
//!     supports: vec![(NodeRef::Start, SupportKind::Clamped)],
//!     gravity: [0.0; 3], damping: 0.0,
//! };
//! let model = BeamModel::build(&spec).unwrap();
//! let tip = model.last_node();
//! let mut sim = Simulation::new(model, SolverSettings::default()).unwrap();
//! let load = sim.add_point_load(tip, false);
//! sim.set_load(load, Vec3::new(0.0, 0.0, -1.0), Vec3::zeros());
//! sim.advance(0.01, 1e-3).unwrap();
//! assert!(sim.node_position(tip).z < 0.0);
//! ```

use crate::assembly::{Assembly, StepInputs};
use crate::linsolve::MatrixCopy;
use crate::loads::{Drive, LineLoad, LineLoadError, Loads, PointLoad, Wrench};
use crate::math::{rot, Quat, Vec3};
use crate::model::{BeamModel, SupportKind};
pub use crate::newton::TangentUpdate;
use crate::newton::{self, NewtonError, NewtonMemory, NextStart};
use crate::outputs;
use crate::profile::Profile;
pub use crate::scheme::Scheme;
pub use crate::state::{BeamState, KeptTangent, NodeState, PointState, Snapshot};
use std::sync::Arc;
use std::time::Instant;

mod control;
mod errors;
mod predictor;
mod settings;
pub use control::{local_error, rotation_weights, ErrorControl, ERROR_TOLERANCE_RANGE, NEWTON_FRACTION};
pub use errors::{AdvanceError, StateError, StepError};
use settings::check_settings;
pub use settings::{SolverSettings, StepStats, MIN_TOLERANCE};

/// The driver's accumulators within one `advance` call: impulses of the support reactions (sum
/// of reaction x h) and the time and steps they cover.
#[derive(Clone, Debug)]
struct Impulses {
    impulse: Vec<Wrench>,
    time: f64,
    steps: usize,
}

/// A beam in time: model, state, loads and solver.
#[derive(Clone)]
pub struct Simulation {
    model: Arc<BeamModel>,
    settings: SolverSettings,
    state: BeamState,
    loads: Loads,
    initialized: bool,
    stepped: bool,
    /// Length of the last internal dynamic step (0 before the first).
    last_step: f64,
    /// Scratch: the point loads at the start and the end of the running step.
    step_loads: (Vec<Wrench>, Vec<Wrench>),
    last_iterations: usize,
    /// Internal step attempts the running `advance` may still make (its work cap).
    attempts_left: usize,
    /// Newton iterations the running call may still make, and when it must give up.
    iterations_left: usize,
    deadline: Option<Instant>,
    /// The state before the commit of the running step (rolled back into if the committed
    /// state is not finite); kept to reuse its allocation.
    before_commit: BeamState,
    /// The state before a static solve (restored if it fails) and the load buffers of its path:
    /// kept to reuse their allocations (a static doStep allocates nothing).
    before_static: BeamState,
    static_loads: StaticBuffers,
    /// The model's largest stiffness contrast ([`stiffness_contrast`]; the model is fixed).
    contrast: f64,
    impulses: Impulses,
    asm: Assembly,
    newton: NewtonMemory,
    /// The step-size controller's memory and estimates (error control only).
    control: control::ControlMemory,
    /// The factorisation the next step may inherit as of the last committed step.
    kept: Kept,
    /// The last steps' unknowns that Newton's start extrapolates (scheme B).
    predictor: predictor::Predictor,
}

/// The tangent kept across steps as of the last committed step (`TangentUpdate::AcrossSteps`,
/// docs/theory.md (6.5e); under `PerStep` the factorisation a rough or slow step ends with, which
/// the next step's first increment is solved with, (6.5f), or that the next step inherits,
/// (6.5g)): what a snapshot carries and what the
/// solver is set back to when a step fails (a failed step may have factorised others).
#[derive(Clone, Debug)]
struct Kept {
    /// Scheme and step length of the kept factorisation (`None`: the next step refactorises).
    key: Option<(Scheme, f64)>,
    /// Newton's contraction memory after that step ([`NewtonMemory::contraction`]).
    contraction: f64,
    /// How the step after it starts under `PerStep` ([`NewtonMemory::next`]).
    next: NextStart,
    /// Its matrix, in the solver's layout (room allocated only where the run keeps tangents).
    matrix: MatrixCopy,
    /// The node frames it was made in ([`Assembly::factored_frames`], docs/theory.md (6.5h)).
    frames: Vec<Quat>,
}

/// Steps shorter than this fraction of the last internal step taken only advance the clock
/// (a host's closing 1e-13 s step must not meet the 1/h terms of the scheme).
const NEGLIGIBLE_STEP: f64 = 1e-9;
/// Steps shorter than this many ulps of the clock cannot be told apart from no step.
const NEGLIGIBLE_ON_CLOCK: f64 = 4.0 * f64::EPSILON;
/// The largest stiffness contrast max(EA, GA) Le^2 / min(GJ, EI) of an element that dynamics
/// resolves in double precision (docs/reliability.md, "Numerics": the very-stiff sweep).
pub const DYNAMIC_CONTRAST_LIMIT: f64 = 1e13;
/// The same for the static solve, whose Newton from the unloaded state has a basin that
/// shrinks with EA / EI (docs/reliability.md, "Numerics").
pub const STATIC_CONTRAST_LIMIT: f64 = 1e8;
/// Largest | |q| - 1 | of a committed node quaternion that a host may read.
const QUATERNION_NORM_SLACK: f64 = 1e-6;

/// The largest max(EA, GA2, GA3) Le^2 / min(GJ, EI2, EI3) over the elements (from the
/// diagonals of the section's constitutive matrices).
pub fn stiffness_contrast(model: &BeamModel) -> f64 {
    model
        .elements
        .iter()
        .flat_map(|e| (e.first_point..e.first_point + e.weight.len()).map(move |pi| (e, pi)))
        .map(|(e, pi)| {
            let sec = model.point_section(pi);
            let (cn, _) = sec.stiffness_scale();
            let (_, cm) = sec.stiffness_diagonals();
            let soft = cm.min();
            if soft > 0.0 {
                cn * e.length * e.length / soft
            } else {
                f64::INFINITY
            }
        })
        .fold(0.0, f64::max)
}
/// Relative slack of the sub-step count of `advance`: ceil(duration / max_step (1 - slack)).
const STEP_COUNT_SLACK: f64 = 1e-9;

impl Simulation {
    /// Sets up the reference state (at rest, unstrained) and the solver.
    pub fn new(model: BeamModel, settings: SolverSettings) -> Result<Self, StepError> {
        check_settings(&settings)?;
        let contrast = stiffness_contrast(&model);
        if contrast.is_nan() || contrast > DYNAMIC_CONTRAST_LIMIT {
            return Err(StepError::StiffnessContrast { contrast, limit: DYNAMIC_CONTRAST_LIMIT, static_solve: false });
        }
        let nn = model.node_count();
        let linerr = |source| StepError::LinearSolve { time: 0.0, step: 0.0, source };
        let asm = Assembly::new(&model, settings.linear_solver).map_err(linerr)?;
        let impulses = Impulses { impulse: vec![Wrench::zero(); model.support.len()], time: 0.0, steps: 0 };
        let newton = NewtonMemory::new(6 * nn);
        let keeps = settings.tangent != TangentUpdate::EveryIteration;
        let matrix = if keeps { asm.solver.new_matrix_copy() } else { MatrixCopy::default() };
        let frames = asm.factored_frames.clone();
        let kept = Kept { key: None, contraction: 0.0, next: NextStart::Fresh, matrix, frames };
        Ok(Simulation {
            before_commit: BeamState::reference(&model),
            before_static: BeamState::reference(&model),
            static_loads: StaticBuffers::default(),
            contrast,
            iterations_left: usize::MAX,
            deadline: None,
            state: BeamState::reference(&model),
            loads: Loads::new(&model.support),
            model: Arc::new(model),
            settings,
            initialized: false,
            stepped: false,
            last_step: 0.0,
            step_loads: (Vec::new(), Vec::new()),
            last_iterations: 0,
            attempts_left: usize::MAX,
            impulses,
            asm,
            newton,
            control: control::ControlMemory::default(),
            kept,
            predictor: predictor::Predictor::new(6 * nn),
        })
    }

    /// The model.
    pub fn model(&self) -> &BeamModel {
        &self.model
    }
    /// The solver settings.
    pub fn settings(&self) -> &SolverSettings {
        &self.settings
    }
    /// Current time.
    pub fn time(&self) -> f64 {
        self.state.time
    }
    /// Sets the start time (loads and drives keep their values).
    pub fn set_time(&mut self, t0: f64) {
        self.loads.set_time(t0);
        self.state.time = t0;
    }

    // ---------------------------------------------------------------- loads and drives

    /// Adds a point load (zero) on `node`; returns its id for [`Simulation::set_load`].
    pub fn add_point_load(&mut self, node: usize, follower: bool) -> usize {
        self.loads.add_point_load(node.min(self.model.last_node()), follower, self.state.time)
    }

    /// Sets the value of a load at the current time; its rates are kept.
    pub fn set_load(&mut self, id: usize, force: Vec3, moment: Vec3) {
        self.loads.set_load(id, force, moment, self.state.time);
    }

    /// Sets the time derivative of a load, used from now until changed.
    pub fn set_load_rate(&mut self, id: usize, force_rate: Vec3, moment_rate: Vec3) {
        self.loads.set_load_rate(id, force_rate, moment_rate, self.state.time);
    }

    /// Adds a zero line load (force and moment per length) with stations at the fractions `at`
    /// of segment `segment` (or of the whole beam for `None`), dead or follower; returns its id.
    pub fn add_line_load(&mut self, segment: Option<usize>, at: &[f64], follower: bool) -> Result<usize, LineLoadError> {
        self.loads.add_line_load(&self.model, segment, at, follower, self.state.time)
    }

    /// Sets the station values (force, moment per length) of a line load at the current time.
    pub fn set_line_load(&mut self, id: usize, values: &[Wrench]) {
        self.loads.set_line_load(id, values, self.state.time);
    }

    /// Sets the time derivatives of a line load's station values from the current time on.
    pub fn set_line_load_rate(&mut self, id: usize, rates: &[Wrench]) {
        self.loads.set_line_load_rate(id, rates, self.state.time);
    }

    /// The line loads.
    pub fn line_loads(&self) -> &[LineLoad] {
        &self.loads.line
    }

    /// The point loads.
    pub fn loads(&self) -> &[PointLoad] {
        &self.loads.point
    }

    /// Prescribes the motion of a driven node from now on: velocity and angular velocity
    /// (global) at the current time and their rates. Ignored for a node that is not driven.
    pub fn set_drive(&mut self, node: usize, velocity: Vec3, angular_velocity: Vec3, velocity_rate: Vec3, angular_rate: Vec3) {
        let t_set = self.state.time;
        self.loads.set_drive(node, Drive { velocity, angular_velocity, velocity_rate, angular_rate, t_set, profile: None });
    }

    /// Gives load `id` a scheduled part that adds to its set values (None: none).
    pub fn set_load_profile(&mut self, id: usize, profile: Option<Arc<Profile>>) {
        self.loads.set_load_profile(id, profile);
    }

    /// Gives the drive of a driven node a scheduled part that adds to its set motion.
    pub fn set_drive_profile(&mut self, node: usize, profile: Option<Arc<Profile>>) {
        self.loads.set_drive_profile(node, profile);
    }

    /// Gives every free or driven node the velocity of a rigid motion, `v = velocity +
    /// angular_velocity x (r - about)` and angular velocity `angular_velocity` (global): an
    /// initial condition for free flight and spinning tests. Strains are not touched.
    pub fn set_rigid_velocity(&mut self, velocity: Vec3, angular_velocity: Vec3, about: Vec3) {
        for (i, n) in self.state.nodes.iter_mut().enumerate() {
            if self.model.support[i] == Some(SupportKind::Clamped) {
                continue;
            }
            n.v = velocity + angular_velocity.cross(&(n.r - about));
            n.omega = rot(&n.q).transpose() * angular_velocity;
        }
        self.predictor.clear();
    }

    // ---------------------------------------------------------------- driver

    /// Consistent initial accelerations `M a0 = F_ext(t0) - F_int(t0)` (docs/theory.md eq. (3.9);
    /// section 9: scheme A is first order without it). Called by the first step if not before;
    /// may be called again until then (after changing loads).
    pub fn initialize(&mut self) -> Result<(), StepError> {
        if self.stepped {
            return Ok(());
        }
        if self.settings.consistent_initial_acceleration {
            // the mass matrix replaces any kept tangent in the solver
            self.kept.key = None;
            self.newton.next = NextStart::Fresh;
            let before: Vec<(Vec3, Vec3)> = self.state.nodes.iter().map(|n| (n.a, n.alpha)).collect();
            match self.compute_initial_acceleration() {
                // loads that overflow double precision give no acceleration a host can read:
                // keep the previous one (the state stays as it was) and fail
                Ok(()) if !self.state.nodes.iter().all(|n| n.a.iter().chain(n.alpha.iter()).all(|x| x.is_finite())) => {
                    for (n, (a, alpha)) in self.state.nodes.iter_mut().zip(before) {
                        (n.a, n.alpha) = (a, alpha);
                    }
                    return Err(StepError::NonFiniteResult {
                        time: self.state.time,
                        step: 0.0,
                        what: "node acceleration at the start",
                    });
                }
                Ok(()) => {}
                // The midpoint scheme does not use a0 (it is an output at t0 only): a free beam
                // with reduced integration has a singular mass matrix, and then a0 stays zero.
                Err(StepError::LinearSolve { time, step, source }) => {
                    if self.settings.scheme.uses_initial_acceleration() {
                        return Err(StepError::InitialAcceleration { time, step, source });
                    }
                }
                Err(e) => return Err(e),
            }
        }
        self.initialized = true;
        Ok(())
    }

    /// Advances by `duration` in internal steps of at most `max_step`, landing exactly on
    /// `t + duration`. Steps are further subdivided to respect the rotation limit and halved on
    /// Newton failure, within the work cap `SolverSettings::max_substeps_per_step` (attempts per
    /// nominal step) and the caps of one call, `max_steps_per_call` and
    /// `max_iterations_per_call` ([`StepError::WorkLimit`] beyond them, [`StepError::TooManySteps`]
    /// before the first step if `ceil(duration / max_step)` exceeds the first), and its
    /// `time_limit` ([`StepError::TimeLimit`]). A converged step whose state is not finite is
    /// rejected ([`StepError::NonFiniteResult`]). On error the state is that of the last
    /// completed internal step.
    pub fn advance(&mut self, duration: f64, max_step: f64) -> Result<StepStats, AdvanceError> {
        let t0 = self.state.time;
        let fail = |error| AdvanceError { last_successful_time: t0, error };
        if !(duration.is_finite() && duration >= 0.0) {
            return Err(fail(StepError::BadInput { what: "step duration".into(), value: duration }));
        }
        if !(max_step.is_finite() && max_step > 0.0) {
            return Err(fail(StepError::BadInput { what: "maximum step".into(), value: max_step }));
        }
        let steps = ((duration / max_step) * (1.0 - STEP_COUNT_SLACK)).ceil().max(1.0);
        let limit = self.settings.max_steps_per_call;
        if steps > limit as f64 {
            return Err(fail(StepError::TooManySteps { duration, max_step, steps, limit }));
        }
        // a0 consistent with the loads of the first step, however they were set before it
        self.initialize().map_err(fail)?;
        let mut stats = StepStats::default();
        let previous_iterations = self.last_iterations;
        // negligible against the last step taken (a host's closing 1e-13 s step) or on the
        // clock; never against max_step alone (a max_step 1e6 times the step is no reason to
        // drop it)
        if duration <= NEGLIGIBLE_STEP * self.last_step || duration <= NEGLIGIBLE_ON_CLOCK * t0.abs() || duration == 0.0 {
            self.last_iterations = 0;
            self.state.time = t0 + duration;
            return Ok(stats);
        }
        self.last_iterations = 0;
        self.reset_impulses();
        if let Some(ec) = self.settings.error_control {
            self.start_call_budget();
            let r = self.advance_controlled(t0 + duration, max_step, ec, &mut stats);
            self.last_iterations = stats.iterations;
            if let Err(error) = r {
                if self.state.time == t0 {
                    self.last_iterations = previous_iterations;
                }
                return Err(AdvanceError { last_successful_time: self.state.time, error });
            }
            self.state.time = t0 + duration;
            self.mean_reactions();
            return Ok(stats);
        }
        // A duration that exceeds a multiple of max_step only by round-off (a host's t_k + H
        // carries the round-off of t_k: 2e-12 of H = 1 ms at t = 8 s) takes that many steps,
        // not one more: a surplus sub-step would change the discretisation mid-run.
        let n = steps as usize;
        let h = duration / n as f64;
        self.attempts_left = n.saturating_mul(self.settings.max_substeps_per_step).min(limit);
        self.start_call_budget();
        for k in 0..n {
            let t_start = self.state.time;
            // land exactly on t0 + duration
            let h_k = if k + 1 == n { t0 + duration - t_start } else { h };
            match self.step_robust(h_k, 0, &mut stats) {
                Ok(()) => {}
                Err(error) => {
                    // a rejected first step leaves the whole state (this count included) as it was
                    self.last_iterations = if k == 0 { previous_iterations } else { stats.iterations };
                    return Err(AdvanceError { last_successful_time: self.state.time, error });
                }
            }
        }
        self.state.time = t0 + duration;
        self.last_iterations = stats.iterations;
        self.mean_reactions();
        Ok(stats)
    }

    /// The length of the last step when the node accelerations of the state are the means
    /// over it (scheme B after a dynamic step; part of the snapshot, so a restored state
    /// predicts alike): the predictor's step history ([`Scheme::predictor`]).
    fn mean_history(&self) -> Option<f64> {
        (self.stepped && self.settings.scheme == Scheme::Midpoint).then_some(self.last_step)
    }

    /// The iteration cap and the deadline of the call that starts now.
    fn start_call_budget(&mut self) {
        self.iterations_left = self.settings.max_iterations_per_call;
        self.deadline = self.settings.time_limit.and_then(|t| Instant::now().checked_add(t));
    }

    fn reset_impulses(&mut self) {
        let w = &mut self.impulses;
        w.impulse.iter_mut().for_each(|x| *x = Wrench::zero());
        w.time = 0.0;
        w.steps = 0;
    }

    /// Adds the reactions of the step of length h just committed to the impulses.
    fn add_impulses(&mut self, h: f64) {
        let w = &mut self.impulses;
        for (acc, r) in w.impulse.iter_mut().zip(&self.state.reactions) {
            if let Some(r) = r {
                acc.force += r.force * h;
                acc.moment += r.moment * h;
            }
        }
        w.time += h;
        w.steps += 1;
    }

    /// After an advance of several internal steps: the reactions become their means over the
    /// call (impulse / duration), what a host coupling through them needs (the momentum
    /// exchanged over its communication step). One step: its reaction as it is, bit for bit.
    fn mean_reactions(&mut self) {
        let w = &self.impulses;
        if w.steps > 1 && w.time > 0.0 {
            for (r, acc) in self.state.reactions.iter_mut().zip(&w.impulse) {
                if let Some(r) = r {
                    *r = Wrench { force: acc.force / w.time, moment: acc.moment / w.time };
                }
            }
        }
    }

    /// Static equilibrium under the loads at `t + duration`, reached from the last static
    /// equilibrium in `load_steps` equal load increments (halved on failure). Velocities and
    /// accelerations are set to zero; the time becomes `t + duration`.
    pub fn solve_static(&mut self, duration: f64, load_steps: usize) -> Result<StepStats, AdvanceError> {
        let t0 = self.state.time;
        let fail = |error| AdvanceError { last_successful_time: t0, error };
        if !(duration.is_finite() && duration >= 0.0) {
            return Err(fail(StepError::BadInput { what: "static time step".into(), value: duration }));
        }
        let contrast = self.contrast;
        if contrast.is_nan() || contrast > STATIC_CONTRAST_LIMIT {
            return Err(fail(StepError::StiffnessContrast { contrast, limit: STATIC_CONTRAST_LIMIT, static_solve: true }));
        }
        let t1 = t0 + duration;
        // the path's ends: the loads of the last static solve (moved out of `loads` for the
        // call) and those at t1 (into a kept buffer); no allocation once the buffers have the
        // model's sizes
        let mut buf = std::mem::take(&mut self.static_loads);
        self.loads.point_values_into(t1, &mut buf.target.point);
        self.loads.line_values_into(t1, &mut buf.target.line);
        buf.target.gravity = 1.0;
        self.attempts_left = self.settings.max_steps_per_call;
        self.start_call_budget();
        let start = StaticLoads {
            point: std::mem::take(&mut self.loads.static_start),
            line: std::mem::take(&mut self.loads.static_line),
            gravity: self.loads.static_gravity,
        };
        copy_state(&mut self.before_static, &self.state);
        let mut stats = StepStats::default();
        let n = load_steps.max(1);
        let mut lambda = 0.0;
        for k in 1..=n {
            let l1 = k as f64 / n as f64;
            if let Err(e) = self.static_path(&start, &buf.target, &mut buf.mixed, lambda, l1, 0, &mut stats) {
                copy_state(&mut self.state, &self.before_static);
                (self.loads.static_start, self.loads.static_line) = (start.point, start.line);
                self.static_loads = buf;
                self.last_iterations = stats.iterations;
                return Err(fail(e));
            }
            lambda = l1;
        }
        for n in &mut self.state.nodes {
            n.v = Vec3::zeros();
            n.a = Vec3::zeros();
            n.omega = Vec3::zeros();
            n.alpha = Vec3::zeros();
        }
        // the target is the next solve's start; the old start's vectors the next target buffer
        self.loads.static_start = std::mem::replace(&mut buf.target.point, start.point);
        self.loads.static_line = std::mem::replace(&mut buf.target.line, start.line);
        self.static_loads = buf;
        self.loads.static_gravity = 1.0;
        self.predictor.clear();
        self.state.time = t1;
        self.initialized = true;
        self.stepped = true;
        self.last_iterations = stats.iterations;
        Ok(stats)
    }

    /// One increment of the static load path from load fraction `l0` to `l1` (docs/theory.md
    /// (5.1)): every load, gravity and line loads included, at `start + l1 (target - start)`;
    /// halved on failure.
    #[allow(clippy::too_many_arguments)]
    fn static_path(
        &mut self,
        start: &StaticLoads,
        target: &StaticLoads,
        mixed: &mut StaticLoads,
        l0: f64,
        l1: f64,
        depth: usize,
        stats: &mut StepStats,
    ) -> Result<(), StepError> {
        mixed.mix_of(start, target, l1);
        if self.attempts_left == 0 {
            let attempts = stats.steps + stats.halvings;
            return Err(StepError::WorkLimit { time: self.state.time, step: l1 - l0, attempts });
        }
        self.attempts_left -= 1;
        // a failed step leaves the state as it was
        let loads = LoadValues::Fixed { point: &mixed.point, line: &mixed.line, gravity: mixed.gravity };
        match self.step_once(Scheme::Static, 1.0, &loads, stats) {
            Ok(()) => {
                stats.steps += 1;
                Ok(())
            }
            Err(e) => {
                if e.ends_the_call() {
                    return Err(e);
                }
                if depth >= self.settings.max_halvings {
                    return Err(StepError::LoadIncrementTooSmall { time: self.state.time, from: l0, to: l1, last: Box::new(e) });
                }
                stats.halvings += 1;
                let lm = 0.5 * (l0 + l1);
                self.static_path(start, target, mixed, l0, lm, depth + 1, stats)?;
                self.static_path(start, target, mixed, lm, l1, depth + 1, stats)
            }
        }
    }

    fn step_robust(&mut self, h: f64, depth: usize, stats: &mut StepStats) -> Result<(), StepError> {
        // Subdivide ahead when the predicted rotation per step is beyond the limit.
        let wmax = self.state.nodes.iter().map(|n| n.omega.norm()).fold(0.0, f64::max);
        let limit = self.settings.max_rotation_per_step;
        if depth < self.settings.max_halvings && wmax * h > limit {
            let parts = ((wmax * h / limit).ceil() as usize).min(1 << 10);
            let hk = h / parts as f64;
            for _ in 0..parts {
                self.step_robust(hk, self.settings.max_halvings.min(depth + 1), stats)?;
            }
            return Ok(());
        }
        if self.attempts_left == 0 {
            let attempts = stats.steps + stats.halvings;
            return Err(StepError::WorkLimit { time: self.state.time, step: h, attempts });
        }
        self.attempts_left -= 1;
        let kind = self.settings.scheme;
        let t_start = self.state.time;
        // a failed step leaves the state as it was
        match self.step_once(kind, h, &LoadValues::Timed, stats) {
            Ok(()) => {
                stats.steps += 1;
                self.stepped = true;
                self.last_step = h;
                self.state.time = t_start + h;
                self.add_impulses(h);
                Ok(())
            }
            Err(e) => {
                if e.ends_the_call() {
                    return Err(e);
                }
                if depth >= self.settings.max_halvings {
                    return Err(StepError::StepTooSmall { time: self.state.time, step: h, last: Box::new(e) });
                }
                stats.halvings += 1;
                // the impulses need no rollback: a failed advance does not use them
                let saved = self.state.clone();
                let r = self.step_robust(0.5 * h, depth + 1, stats).and_then(|_| self.step_robust(0.5 * h, depth + 1, stats));
                if r.is_err() {
                    self.state = saved;
                }
                r
            }
        }
    }

    /// Loads (force, moment) of every load at time t.
    fn loads_at(&self, t: f64) -> Vec<Wrench> {
        self.loads.at(t)
    }

    /// One step of scheme `kind` from the current state; commits the new state on success and
    /// leaves it unchanged on failure, the kept tangent included (docs/theory.md (6.5e)).
    fn step_once(&mut self, kind: Scheme, h: f64, loads: &LoadValues, stats: &mut StepStats) -> Result<(), StepError> {
        let factorisations = stats.factorisations;
        let r = self.solve_step(kind, h, loads, stats);
        match self.settings.tangent {
            TangentUpdate::AcrossSteps if r.is_ok() => self.keep_tangent(stats.factorisations > factorisations),
            // the factorisation the next step takes its first increment with (6.5f) or inherits
            // (6.5g)
            TangentUpdate::PerStep if r.is_ok() => {
                if self.newton.next != NextStart::Fresh {
                    self.keep_tangent(stats.factorisations > factorisations);
                    if self.kept.key.is_none() {
                        self.newton.next = NextStart::Fresh;
                    }
                } else {
                    self.kept.key = None;
                }
            }
            // a failed step leaves the kept factorisation as it was
            TangentUpdate::AcrossSteps | TangentUpdate::PerStep => self.reload_tangent(),
            TangentUpdate::EveryIteration => {}
        }
        r
    }

    /// After a committed step: the solver's factorisation becomes the kept one if it is of the
    /// run's scheme (`refactored`: the step factorised, so its matrix is copied), else none.
    fn keep_tangent(&mut self, refactored: bool) {
        match self.asm.factored_for {
            Some(key) if key.0 == self.settings.scheme => {
                if refactored || self.kept.key != Some(key) {
                    self.asm.solver.copy_matrix(&mut self.kept.matrix);
                    self.kept.frames.copy_from_slice(&self.asm.factored_frames);
                    self.kept.key = Some(key);
                }
            }
            _ => self.kept.key = None,
        }
        self.kept.contraction = self.newton.contraction;
        self.kept.next = self.newton.next;
    }

    /// Sets the solver back to the kept factorisation (after a failed step, a restore or a
    /// test hook that used the solver): the same factors, bit for bit.
    fn reload_tangent(&mut self) {
        self.asm.factored_for = None;
        if let Some(key) = self.kept.key {
            if self.asm.solver.refactor_from_copy(&self.kept.matrix).is_ok() {
                self.asm.factored_for = Some(key);
                self.asm.factored_frames.copy_from_slice(&self.kept.frames);
            } else {
                // (a matrix that factorised once factorises again: only a forged one fails)
                self.kept.key = None;
            }
        }
        self.newton.contraction = self.kept.contraction;
        // under `PerStep` a kept factorisation is there for the next step's first increment or
        // for it to inherit
        let per_step = self.settings.tangent == TangentUpdate::PerStep && self.asm.factored_for.is_some();
        self.newton.next = if per_step { self.kept.next } else { NextStart::Fresh };
    }

    fn solve_step(&mut self, kind: Scheme, h: f64, loads: &LoadValues, stats: &mut StepStats) -> Result<(), StepError> {
        let t = self.state.time;
        // the point loads at the step's ends, into buffers kept across steps (a step allocates
        // nothing; tests/no_alloc.rs)
        let history = self.mean_history();
        let (l_start, l_end) = &mut self.step_loads;
        let gravity = match loads {
            LoadValues::Timed => {
                if !self.loads.line.is_empty() {
                    self.asm.set_line_loads_at(&self.loads.line, (t, t + h), kind.distributed_weights());
                }
                self.loads.point_values_into(t, l_start);
                self.loads.point_values_into(t + h, l_end);
                1.0
            }
            LoadValues::Fixed { point, line, gravity } => {
                if !self.loads.line.is_empty() {
                    self.asm.set_line_loads(&self.loads.line, line, line, (0.0, 1.0));
                }
                l_start.clear();
                l_start.extend_from_slice(point);
                l_end.clear();
                l_end.extend_from_slice(point);
                *gravity
            }
        };
        let (l_start, l_end) = (&*l_start, &*l_end);
        self.asm.prepare_points(&self.model, &self.state, gravity);
        write_predictor(&self.model, &self.state, &self.loads, kind, h, history, &mut self.asm.u);
        if kind == Scheme::Midpoint {
            self.predictor.start(t, h, &self.model.support, &mut self.asm.u);
        }
        let step = StepInputs {
            scheme: kind,
            h,
            nodes: &self.state.nodes,
            loads: &self.loads.point,
            l0: l_start,
            l1: l_end,
            tolerance: self.settings.newton_tolerance(),
        };
        let mut controls = self.settings.newton();
        // the call's iteration cap binds when it is below the per-step limit
        let capped = self.iterations_left < controls.max_iterations;
        controls.max_iterations = controls.max_iterations.min(self.iterations_left);
        controls.deadline = self.deadline;
        if kind.is_static() {
            // a static load step is no per-step cost of a run: exact Newton, whose iteration
            // counts the static results are known by
            controls.tangent = TangentUpdate::EveryIteration;
        }
        let iterations_left = &mut self.iterations_left;
        let mut spend = |stats: &mut StepStats, iterations: usize| {
            stats.iterations += iterations;
            *iterations_left = iterations_left.saturating_sub(iterations);
        };
        let time_limit = self.settings.time_limit.map_or(0.0, |d| d.as_secs_f64());
        let report = newton::solve(&self.model, &step, &controls, &mut self.asm, &mut self.newton).map_err(|e| match e {
            NewtonError::NoConvergence { iterations, .. } if capped => {
                spend(stats, iterations);
                StepError::WorkLimit { time: t, step: h, attempts: stats.steps + stats.halvings + 1 }
            }
            NewtonError::NoConvergence { iterations, residual } => {
                spend(stats, iterations);
                StepError::NoConvergence { time: t, step: h, iterations, residual }
            }
            NewtonError::NonFinite { iterations } => {
                spend(stats, iterations);
                StepError::NonFinite { time: t, step: h, iterations }
            }
            NewtonError::TimeLimit { iterations } => {
                spend(stats, iterations);
                StepError::TimeLimit { time: t, step: h, limit: time_limit }
            }
            NewtonError::LinearSolve(source) => StepError::LinearSolve { time: t, step: h, source },
        })?;
        let iterations = report.iterations;
        spend(stats, iterations);
        stats.factorisations += report.factorisations;
        // rotation limit
        if !kind.is_static() {
            // measured by Newton on the converged unknowns (`newton::largest_rotation`)
            let rmax = self.newton.turned;
            if rmax > self.settings.max_rotation_per_step * 1.5 {
                return Err(StepError::RotationTooLarge { time: t, step: h, rotation: rmax });
            }
        }
        // commit, and roll back a state a host could not use (docs/reliability.md, "Numerics")
        copy_state(&mut self.before_commit, &self.state);
        self.asm.commit(&self.model, &mut self.state, kind, h);
        if let Some(what) = unusable(&self.state) {
            copy_state(&mut self.state, &self.before_commit);
            return Err(StepError::NonFiniteResult { time: t, step: h, what });
        }
        if kind == Scheme::Midpoint {
            self.predictor.finish(t, h, &self.model.support, &self.asm.u);
        }
        Ok(())
    }

    fn compute_initial_acceleration(&mut self) -> Result<(), StepError> {
        let t = self.state.time;
        let values = self.loads_at(t);
        let err = |source| StepError::LinearSolve { time: t, step: 0.0, source };
        self.asm.initial_acceleration(&self.model, &mut self.state, &self.loads, &values).map_err(err)
    }

    // ---------------------------------------------------------------- outputs

    /// Position of node i.
    pub fn node_position(&self, i: usize) -> Vec3 {
        self.state.nodes[i].r
    }
    /// Frame of node i (material to global, unit quaternion).
    pub fn node_orientation(&self, i: usize) -> Quat {
        self.state.nodes[i].q
    }
    /// Velocity of node i.
    pub fn node_velocity(&self, i: usize) -> Vec3 {
        self.state.nodes[i].v
    }
    /// Acceleration of node i.
    pub fn node_acceleration(&self, i: usize) -> Vec3 {
        self.state.nodes[i].a
    }
    /// Angular velocity of node i (global).
    pub fn node_angular_velocity(&self, i: usize) -> Vec3 {
        rot(&self.state.nodes[i].q) * self.state.nodes[i].omega
    }
    /// Angular acceleration of node i (global).
    pub fn node_angular_acceleration(&self, i: usize) -> Vec3 {
        rot(&self.state.nodes[i].q) * self.state.nodes[i].alpha
    }
    /// Force and moment (about the node) that the beam exerts on the support at node i
    /// (global): after `advance`, the mean over the call (impulse / duration; for one internal
    /// step of the midpoint scheme that step's average force), after a static solve the static
    /// reaction. None if not supported.
    pub fn support_reaction(&self, i: usize) -> Option<Wrench> {
        self.state.reactions.get(i).copied().flatten()
    }
    /// Newton iterations of the last advance or static solve.
    pub fn last_iterations(&self) -> usize {
        self.last_iterations
    }
    /// Node states.
    pub fn nodes(&self) -> &[NodeState] {
        &self.state.nodes
    }
    /// Integration-point states.
    pub fn points(&self) -> &[PointState] {
        &self.state.points
    }

    /// Kinetic energy (same quadrature as the residual).
    pub fn kinetic_energy(&self) -> f64 {
        outputs::kinetic_energy(&self.model, &self.state)
    }
    /// Strain energy.
    pub fn strain_energy(&self) -> f64 {
        outputs::strain_energy(&self.model, &self.state)
    }
    /// Linear momentum.
    pub fn linear_momentum(&self) -> Vec3 {
        outputs::linear_momentum(&self.model, &self.state)
    }
    /// Angular momentum about the origin: ∫ (r x rhoA v + R J Omega).
    pub fn angular_momentum(&self) -> Vec3 {
        outputs::angular_momentum(&self.model, &self.state)
    }
    /// Largest |Gamma - R^T r'| over the integration points: drift of the strain integration
    /// from compatibility (a diagnostic; zero to round-off for the midpoint scheme).
    pub fn compatibility_drift(&self) -> f64 {
        outputs::compatibility_drift(&self.state)
    }
    /// Largest | |q| - 1 | over all stored quaternions.
    pub fn max_quaternion_norm_error(&self) -> f64 {
        outputs::max_quaternion_norm_error(&self.state)
    }

    // ---------------------------------------------------------------- state

    /// The state (clock, nodes, integration points, reactions).
    pub fn state(&self) -> &BeamState {
        &self.state
    }

    /// Everything that changes in time, with the factorised tangent the next step may inherit
    /// (`TangentUpdate::AcrossSteps`; docs/theory.md (6.5e)).
    pub fn snapshot(&self) -> Snapshot {
        let kept = &self.kept;
        let tangent = kept.key.map(|(scheme, h)| KeptTangent {
            scheme,
            h,
            contraction: kept.contraction,
            next: kept.next,
            values: self.asm.solver.copy_to_csc(&kept.matrix),
            frames: kept.frames.clone(),
        });
        Snapshot {
            state: self.state.clone(),
            loads: self.loads.clone(),
            initialized: self.initialized,
            stepped: self.stepped,
            last_step: self.last_step,
            last_iterations: self.last_iterations,
            tangent,
            means: self.predictor.means.clone(),
        }
    }

    /// Restores a snapshot taken from a simulation of the same model.
    pub fn restore(&mut self, s: &Snapshot) -> Result<(), StateError> {
        let check = |what: &'static str, snapshot: usize, model: usize| {
            if snapshot != model {
                Err(StateError::Count { what, snapshot, model })
            } else {
                Ok(())
            }
        };
        let (state, loads) = (&s.state, &s.loads);
        check("nodes", state.nodes.len(), self.state.nodes.len())?;
        check("integration points", state.points.len(), self.state.points.len())?;
        check("drives", loads.drives.len(), self.loads.drives.len())?;
        check("reactions", state.reactions.len(), self.state.reactions.len())?;
        check("static loads", loads.static_start.len(), loads.point.len())?;
        check("line loads", loads.line.len(), self.loads.line.len())?;
        check("static line loads", loads.static_line.len(), loads.line.len())?;
        for (i, (a, b)) in loads.line.iter().zip(&self.loads.line).enumerate() {
            if a.points != b.points || a.follower != b.follower || a.stations.len() != b.stations.len() {
                return Err(StateError::LineLoad { load: i });
            }
        }
        for (i, (a, b)) in loads.drives.iter().zip(&self.loads.drives).enumerate() {
            if a.is_some() != b.is_some() {
                return Err(StateError::Support { node: i, what: "driven support" });
            }
        }
        for (i, (a, b)) in state.reactions.iter().zip(&self.state.reactions).enumerate() {
            if a.is_some() != b.is_some() {
                return Err(StateError::Support { node: i, what: "support" });
            }
        }
        if let Some(l) = loads.point.iter().find(|l| l.node >= self.state.nodes.len()) {
            return Err(StateError::LoadNode { node: l.node, nodes: self.state.nodes.len() });
        }
        let keeps = self.settings.tangent != TangentUpdate::EveryIteration;
        if let Some(t) = s.tangent.as_ref().filter(|_| keeps) {
            check("tangent entries", t.values.len(), self.asm.solver.pattern().nnz())?;
            check("tangent frames", t.frames.len(), self.state.nodes.len())?;
        }
        for st in &s.means.steps {
            check("velocity history entries", st.u.len(), 6 * self.state.nodes.len())?;
        }
        self.state = state.clone();
        self.loads.restore(loads);
        self.initialized = s.initialized;
        self.stepped = s.stepped;
        self.last_step = s.last_step;
        self.last_iterations = s.last_iterations;
        self.predictor.restore(&s.means);
        // the controller restarts from the restored step (its estimates are not in the snapshot)
        self.control.h_next = s.last_step;
        self.control.ratio_prev = 1.0;
        self.control.history.clear();
        // the factorisation kept across steps is the snapshot's, factorised again (a run that
        // does not keep tangents ignores it); without one the next step refactorises
        self.kept.key = None;
        self.kept.contraction = 0.0;
        self.kept.next = NextStart::Fresh;
        if let Some(t) = s.tangent.as_ref().filter(|_| keeps) {
            self.kept.matrix.set_csc(&t.values);
            self.kept.key = Some((t.scheme, t.h));
            self.kept.contraction = t.contraction;
            self.kept.next = t.next;
            self.kept.frames.copy_from_slice(&t.frames);
        }
        self.reload_tangent();
        Ok(())
    }

    // ---------------------------------------------------------------- test hooks
    //
    // For tests, benchmarks and diagnostics: Newton's start and the Newton system of the next
    // step at given unknowns. Neither changes the time or the state.

    /// The unknowns Newton starts the next dynamic step of length h from (6 per node, as
    /// `step_jacobian` takes them).
    pub fn step_predictor(&self, h: f64) -> Vec<f64> {
        let mut u = vec![0.0; 6 * self.state.nodes.len()];
        write_predictor(&self.model, &self.state, &self.loads, self.settings.scheme, h, self.mean_history(), &mut u);
        if self.settings.scheme == Scheme::Midpoint {
            self.predictor.peek(self.state.time, h, &self.model.support, &mut u);
        }
        u
    }

    /// Residual of the next step of length `h` at the unknowns `u` (6 per node: v̄ global,
    /// Ω̄ in the node frame; prescribed nodes' entries are used as given) and the tangent of the
    /// free dofs, both over all nodes (`6 n` entries; rows and columns of supported nodes of the
    /// tangent are zero).
    pub fn step_jacobian(&mut self, h: f64, u: &[f64], static_step: bool) -> (Vec<f64>, nalgebra::DMatrix<f64>) {
        let kind = if static_step { Scheme::Static } else { self.settings.scheme };
        let (l0, l1) = (self.loads_at(self.state.time), self.loads_at(self.state.time + h));
        let t = self.state.time;
        self.asm.set_line_loads_at(&self.loads.line, (t, t + h), kind.distributed_weights());
        self.asm.prepare_points(&self.model, &self.state, 1.0);
        self.asm.u.copy_from_slice(u);
        self.asm.factored_for = None;
        let step = StepInputs {
            scheme: kind,
            h,
            nodes: &self.state.nodes,
            loads: &self.loads.point,
            l0: &l0,
            l1: &l1,
            tolerance: self.settings.tolerance,
        };
        self.asm.assemble(&self.model, &step, true);
        let out = (self.asm.res.clone(), self.asm.dense_tangent());
        // the next step finds the kept factorisation as it was
        self.reload_tangent();
        out
    }
}

/// `dst = src` without allocating (the vectors have the model's lengths).
fn copy_state(dst: &mut BeamState, src: &BeamState) {
    dst.time = src.time;
    dst.nodes.clone_from_slice(&src.nodes);
    dst.points.clone_from_slice(&src.points);
    dst.reactions.clone_from_slice(&src.reactions);
}

/// What of a committed state a host could not use, if anything: a node position, velocity,
/// acceleration (linear or angular) or frame, a point strain or a reaction not finite, or a
/// node quaternion off unit length.
fn unusable(state: &BeamState) -> Option<&'static str> {
    if usable(state) {
        return None;
    }
    let finite = |v: &Vec3| v.iter().all(|x| x.is_finite());
    for n in &state.nodes {
        if !(finite(&n.r) && finite(&n.v) && finite(&n.a)) {
            return Some("node position, velocity or acceleration");
        }
        if !(finite(&n.omega) && finite(&n.alpha)) {
            return Some("node angular velocity or acceleration");
        }
        let norm_error = (n.q.norm() - 1.0).abs();
        if norm_error.is_nan() || norm_error > QUATERNION_NORM_SLACK {
            return Some("node orientation (quaternion of unit length)");
        }
    }
    for p in &state.points {
        if !(finite(&p.gamma) && finite(&p.kappa) && finite(&p.dr) && p.q.coords.iter().all(|x| x.is_finite())) {
            return Some("strain");
        }
    }
    for r in state.reactions.iter().flatten() {
        if !(finite(&r.force) && finite(&r.moment)) {
            return Some("support reaction");
        }
    }
    None
}

/// Whether [`unusable`] finds nothing, in one pass without a branch per value (the common
/// case of every step; `unusable` then names what it is only for a state that fails): `0 x` is
/// a zero for a finite `x` and NaN otherwise, so a sum of them is a zero exactly when every
/// value is finite; the quaternions' norms are checked as `unusable` checks them.
fn usable(state: &BeamState) -> bool {
    let zero = |v: &Vec3| v * 0.0;
    let (mut sum, mut sum_q) = (Vec3::zeros(), nalgebra::Vector4::zeros());
    let mut unit = true;
    for n in &state.nodes {
        sum += zero(&n.r) + zero(&n.v) + zero(&n.a) + zero(&n.omega) + zero(&n.alpha);
        // not NaN and within the slack, as `unusable` asks
        unit &= (n.q.norm() - 1.0).abs() <= QUATERNION_NORM_SLACK;
    }
    for p in &state.points {
        sum += zero(&p.gamma) + zero(&p.kappa) + zero(&p.dr);
        sum_q += p.q.coords * 0.0;
    }
    for r in state.reactions.iter().flatten() {
        sum += zero(&r.force) + zero(&r.moment);
    }
    unit && sum == Vec3::zeros() && sum_q == nalgebra::Vector4::zeros()
}

/// Newton's start for a step of scheme `kind` and length h from `state` into `u` (6 per node).
/// `last_step`: see [`Scheme::predictor`].
fn write_predictor(
    model: &BeamModel,
    state: &BeamState,
    loads: &Loads,
    kind: Scheme,
    h: f64,
    last_step: Option<f64>,
    u: &mut [f64],
) {
    let t = state.time;
    for (i, node) in state.nodes.iter().enumerate() {
        let (vb, ob) = kind.predictor(model.support[i], node, || loads.drive(i), t, h, last_step);
        u[6 * i..6 * i + 3].copy_from_slice(vb.as_slice());
        u[6 * i + 3..6 * i + 6].copy_from_slice(ob.as_slice());
    }
}

enum LoadValues<'a> {
    /// Loads from their time functions at the step's ends.
    Timed,
    /// The same loads at both ends (static load steps): point loads, line-load station values
    /// and the fraction of gravity.
    Fixed { point: &'a [Wrench], line: &'a [Vec<Wrench>], gravity: f64 },
}

/// Every load of a static load path at one of its ends (or between them).
#[derive(Clone, Debug, Default)]
struct StaticLoads {
    point: Vec<Wrench>,
    line: Vec<Vec<Wrench>>,
    gravity: f64,
}

impl StaticLoads {
    /// `start + l (target - start)` into `self`, its allocations reused.
    fn mix_of(&mut self, start: &StaticLoads, target: &StaticLoads, l: f64) {
        let mix = |s: &Wrench, t: &Wrench| Wrench {
            force: s.force + (t.force - s.force) * l,
            moment: s.moment + (t.moment - s.moment) * l,
        };
        self.point.clear();
        self.point.extend(start.point.iter().zip(&target.point).map(|(s, t)| mix(s, t)));
        self.line.resize_with(start.line.len(), Vec::new);
        for ((out, s), t) in self.line.iter_mut().zip(&start.line).zip(&target.line) {
            out.clear();
            out.extend(s.iter().zip(t).map(|(s, t)| mix(s, t)));
        }
        self.gravity = start.gravity + (target.gravity - start.gravity) * l;
    }
}

/// The buffers of [`Simulation::solve_static`]: the path's target and its current increment.
#[derive(Clone, Debug, Default)]
struct StaticBuffers {
    target: StaticLoads,
    mixed: StaticLoads,
}
