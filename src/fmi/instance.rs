//! The FMI-version-neutral instance: variable values, phase, time bookkeeping and the running
//! scene, with one method per operation. Methods return values or an [`InstanceError`] with
//! its [`Severity`]; a front end (`fmi2/api.rs`) turns those into its statuses and words them
//! in its log messages.

use super::binding::{SceneInterface, Value};
use super::phase::Phase;
use crate::runtime::{AdvanceToError, BuildCache, BuildError, Counts, InitError, ParamError, ReadError, Running};
use crate::scene::interface::{Causality, Kind, Role, Variability};
use crate::simulation::{Snapshot, StateError};
use crate::simulation::{StepError, StepStats};
use std::sync::Arc;

/// How bad a failure is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// A step could not be completed; the state of its last completed internal step is kept.
    Discard,
    /// The call is refused, nothing changed.
    Error,
}

/// Why a variable cannot be set now.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NotSettable {
    /// A tunable parameter outside initialisation and step mode.
    TunableNow,
    /// A fixed parameter after initialisation (the phase it is in).
    FixedAfterInit(Phase),
    Output,
    Independent,
    Other,
}

/// A refused or failed operation of the instance, with the variables (indices into the
/// interface) and values at fault. Each front end words it in its own vocabulary.
#[derive(Debug)]
pub enum InstanceError {
    /// A parameter value the scene does not accept.
    Param(ParamError),
    /// The model or the solver cannot be built.
    Build(BuildError),
    /// The initial state cannot be computed.
    Init(InitError),
    StartTime(f64),
    StopTime {
        stop: f64,
        start: f64,
    },
    /// Variable `0` was read as an output but is not one.
    NotAnOutput(usize),
    /// Output `0` was read, but no model is built (after an error).
    NoModelFor(usize),
    /// A step was asked for, but no model is built (after an error).
    NoModel,
    /// A reaction was read at port `0`, which has no support.
    NotSupported(usize),
    NotSettable {
        var: usize,
        why: NotSettable,
    },
    /// A Real value that is NaN or infinite.
    NotFinite {
        var: usize,
        value: f64,
    },
    /// A slope for a variable that is not an input.
    NotAnInput(usize),
    DerivativeOrder {
        var: usize,
        order: i32,
    },
    DerivativeNotFinite {
        var: usize,
        value: f64,
    },
    StepSize(f64),
    /// The step does not start at the instance's time.
    CommunicationPoint {
        expected: f64,
        given: f64,
    },
    PastStop {
        target: f64,
        stop: f64,
    },
    /// The step was refused before any work (it would take too many internal steps of
    /// maxStep); nothing changed.
    StepRefused(AdvanceToError),
    /// The step from `t` to `target` failed; the state is that at `last_successful_time`.
    StepFailed {
        t: f64,
        target: f64,
        error: StepError,
        last_successful_time: f64,
    },
    /// An FMU state of another scene or interface (its GUID; this instance's).
    ForeignState {
        found: String,
        expected: String,
    },
    /// An FMU state that does not fit the model built from its own parameters.
    Restore(StateError),
}

impl InstanceError {
    pub fn severity(&self) -> Severity {
        match self {
            InstanceError::StepFailed { .. } => Severity::Discard,
            _ => Severity::Error,
        }
    }
}

impl From<ParamError> for InstanceError {
    fn from(e: ParamError) -> InstanceError {
        InstanceError::Param(e)
    }
}

impl From<BuildError> for InstanceError {
    fn from(e: BuildError) -> InstanceError {
        InstanceError::Build(e)
    }
}

impl From<InitError> for InstanceError {
    fn from(e: InitError) -> InstanceError {
        InstanceError::Init(e)
    }
}

pub type Outcome<T = ()> = Result<T, InstanceError>;

/// What a completed communication step did, for `logSolver`: a value, formatted only when logged.
#[derive(Clone, Copy, Debug)]
pub struct StepSummary {
    pub t: f64,
    pub target: f64,
    pub stats: StepStats,
}

impl std::fmt::Display for StepSummary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let StepSummary { t, target, stats } = self;
        write!(
            f,
            "t = {t} -> {target}: {} internal steps, {} Newton iterations, {} halvings",
            stats.steps, stats.iterations, stats.halvings
        )
    }
}

/// Relative tolerance on `currentCommunicationPoint` against the FMU's own time.
pub const TIME_EPS: f64 = 1e-10;

/// The instance: values, phase, times and the running scene.
#[derive(Clone)]
pub struct Core {
    /// The scene: its interface and the binding of its variables (shared, immutable).
    pub si: Arc<SceneInterface>,
    pub phase: Phase,
    /// One value per variable of the interface (outputs and time keep their start, unused).
    pub values: Vec<Value>,
    /// d/dt of Real inputs for the next communication step only.
    pub slopes: Vec<f64>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// The host's relative tolerance (fmi2SetupExperiment, fmi3EnterInitializationMode):
    /// error-controlled steps at it (docs/accuracy.md).
    pub host_tolerance: Option<f64>,
    /// The current communication point.
    pub time: f64,
    pub running: Option<Running>,
    /// A parameter changed since `running` was built.
    pub model_stale: bool,
    /// An input changed since the initial acceleration was computed (initialisation mode).
    pub inputs_stale: bool,
    pub terminated: bool,
    pub last_successful_time: f64,
}

/// What an FMU state holds: the instance without its running scene ([`Saved::core`], whose
/// `running` is `None`) and the physical state of that scene ([`Saved::model`]) — nodes,
/// integration-point history, clocks, loads and slopes, not the solver workspace. Bound to its
/// scene (`core.si`, its GUID) and to its parameter set (`core.values`): restoring it rebuilds
/// the model from those or reuses the instance's own if it is the same. Encoded by
/// [`super::serialize`].
#[derive(Clone)]
pub struct Saved {
    pub core: Core,
    pub model: Option<ModelState>,
}

/// The running scene's part of an FMU state.
#[derive(Clone)]
pub struct ModelState {
    pub snapshot: Snapshot,
    pub counts: Counts,
}

impl Saved {
    /// The parameter values the model of this state is built from (the build cache's key).
    pub fn params(&self) -> Vec<Value> {
        self.core.params()
    }
}

impl Core {
    /// The instantiated state with every start value (what a reset returns to).
    pub fn new(si: Arc<SceneInterface>) -> Core {
        let n = si.variables().len();
        Core {
            values: si.variables().iter().map(Value::start_of).collect(),
            si,
            phase: Phase::Instantiated,
            slopes: vec![0.0; n],
            start_time: 0.0,
            stop_time: None,
            host_tolerance: None,
            time: 0.0,
            running: None,
            model_stale: true,
            inputs_stale: true,
            terminated: false,
            last_successful_time: 0.0,
        }
    }

    /// The values of the parameters (what the model is built from).
    pub fn params(&self) -> Vec<Value> {
        self.si.iface.param_var.iter().filter_map(|&i| self.values.get(i).cloned()).collect()
    }

    /// The FMU state of the instance. A model about to be rebuilt (a parameter changed in
    /// initialisation mode, maybe refused) is not kept: every use rebuilds it first.
    pub fn save(&self) -> Saved {
        let model = match &self.running {
            Some(running) if !self.model_stale => Some(ModelState { snapshot: running.snapshot(), counts: running.counts() }),
            _ => None,
        };
        let core = Core {
            si: self.si.clone(),
            phase: self.phase,
            values: self.values.clone(),
            slopes: self.slopes.clone(),
            start_time: self.start_time,
            stop_time: self.stop_time,
            host_tolerance: self.host_tolerance,
            time: self.time,
            running: None,
            model_stale: self.model_stale,
            inputs_stale: self.inputs_stale,
            terminated: self.terminated,
            last_successful_time: self.last_successful_time,
        };
        Saved { core, model }
    }

    /// Becomes the state `saved` (of this scene: else [`InstanceError::ForeignState`]). Its
    /// physical state goes into the instance's own model if that was built from the same
    /// parameters and start time, else into a build of its parameters (a clone of `builds`'
    /// fresh build when it has one). Nothing changes if it is refused.
    pub fn restore(&mut self, saved: &Saved, builds: &mut BuildCache<Vec<Value>>) -> Outcome<()> {
        if saved.core.si.guid() != self.si.guid() {
            return Err(InstanceError::ForeignState {
                found: saved.core.si.guid().to_owned(),
                expected: self.si.guid().to_owned(),
            });
        }
        let params = saved.params();
        let running = match &saved.model {
            None => None,
            Some(m) => {
                let same = !self.model_stale
                    && self.start_time.to_bits() == saved.core.start_time.to_bits()
                    && self.running.is_some()
                    && self.params() == params;
                let mut running = match self.running.take() {
                    Some(own) if same => own,
                    own => {
                        self.running = own;
                        let si = &self.si;
                        builds
                            .build(params, saved.core.start_time, || si.setup(&saved.core.values).map_err(InstanceError::from))?
                    }
                };
                if let Err(e) = running.restore(&m.snapshot) {
                    if same {
                        self.running = Some(running);
                    }
                    return Err(InstanceError::Restore(e));
                }
                running.set_counts(m.counts);
                Some(running)
            }
        };
        let c = &saved.core;
        *self = Core {
            si: self.si.clone(),
            phase: c.phase,
            values: c.values.clone(),
            slopes: c.slopes.clone(),
            start_time: c.start_time,
            stop_time: c.stop_time,
            host_tolerance: self.host_tolerance,
            time: c.time,
            running,
            model_stale: c.model_stale,
            inputs_stale: c.inputs_stale,
            terminated: c.terminated,
            last_successful_time: c.last_successful_time,
        };
        Ok(())
    }

    /// The experiment's start and (optional) stop time (the host's tolerance:
    /// [`Core::set_host_tolerance`]).
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Outcome<()> {
        if !start.is_finite() {
            return Err(InstanceError::StartTime(start));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(InstanceError::StopTime { stop, start });
            }
        }
        self.start_time = start;
        self.time = start;
        self.stop_time = stop;
        self.model_stale = true;
        Ok(())
    }

    /// The host's relative tolerance, if it sets one: when the scene's `stepTolerance` switches
    /// error control on, the internal steps are controlled at the host's tolerance instead
    /// (docs/accuracy.md).
    pub fn set_host_tolerance(&mut self, tolerance: Option<f64>) {
        if self.host_tolerance != tolerance {
            self.host_tolerance = tolerance;
            self.model_stale = true;
        }
    }

    /// The end of the simulation: only inspection, states, reset and free are left.
    pub fn terminate(&mut self) {
        self.phase = Phase::Terminated;
    }

    pub fn enter_initialization(&mut self) {
        self.time = self.start_time;
        self.phase = Phase::InitializationMode;
    }

    /// Builds the model if a parameter changed, sets the loads and computes the consistent
    /// initial state if an input changed: outputs are valid afterwards (initialisation mode).
    fn prepare(&mut self) -> Outcome<()> {
        if self.model_stale || self.running.is_none() {
            let mut setup = self.si.setup(&self.values)?;
            setup.use_host_tolerance(self.host_tolerance, self.stop_time.map(|s| s - self.start_time));
            self.running = Some(Running::build(&setup, self.start_time)?);
            self.model_stale = false;
            self.inputs_stale = true;
        }
        if self.inputs_stale {
            let running = self.running.as_mut().ok_or(InstanceError::NoModel)?;
            self.si.apply_inputs(running, &self.values, &self.slopes);
            running.initialize()?;
            self.inputs_stale = false;
        }
        Ok(())
    }

    pub fn exit_initialization(&mut self) -> Outcome<()> {
        self.prepare()?;
        self.phase = Phase::StepComplete;
        self.terminated = false;
        self.last_successful_time = self.time;
        if let Some(running) = &mut self.running {
            running.reset_counts();
        }
        Ok(())
    }

    fn output(&mut self, i: usize) -> Outcome<f64> {
        let Role::Output(probe) = self.si.variables()[i].role else {
            return Err(InstanceError::NotAnOutput(i));
        };
        if self.phase == Phase::InitializationMode {
            self.prepare()?;
        }
        let running = self.running.as_ref().ok_or(InstanceError::NoModelFor(i))?;
        running.read(probe).map_err(|ReadError::NotSupported(port)| InstanceError::NotSupported(port))
    }

    /// The value of variable index `i` (its type already checked by the front end).
    pub fn get(&mut self, i: usize) -> Outcome<Value> {
        match self.si.variables()[i].role {
            Role::Time => Ok(Value::Real(self.time)),
            Role::Output(_) => {
                let x = self.output(i)?;
                Ok(match self.si.variables()[i].kind {
                    Kind::Integer => Value::Integer(x as i32),
                    _ => Value::Real(x),
                })
            }
            Role::Param(_) | Role::Load { .. } | Role::Drive { .. } | Role::LineLoad { .. } => Ok(self.values[i].clone()),
        }
    }

    /// Whether variable `i` may be set now; the reason if not.
    fn settable(&self, i: usize) -> Outcome<()> {
        let v = &self.si.variables()[i];
        let before_step_mode = matches!(self.phase, Phase::Instantiated | Phase::InitializationMode);
        let ok = match v.causality {
            Causality::Input => true,
            Causality::Parameter => match v.variability {
                Variability::Fixed => before_step_mode,
                Variability::Tunable => before_step_mode || self.phase == Phase::StepComplete,
                _ => false,
            },
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let why = match v.causality {
            Causality::Parameter if v.variability == Variability::Tunable => NotSettable::TunableNow,
            Causality::Parameter => NotSettable::FixedAfterInit(self.phase),
            Causality::Output => NotSettable::Output,
            Causality::Independent => NotSettable::Independent,
            _ => NotSettable::Other,
        };
        Err(InstanceError::NotSettable { var: i, why })
    }

    /// Sets several variables atomically: every value is checked first, nothing is changed
    /// if one is refused. `assignments` is walked twice (checked, then made), so that a
    /// host's set of inputs needs no buffer: no allocation in a communication step (issue 13).
    /// Its items carry the front end's errors (a value reference it could not resolve).
    pub fn set<I, E>(&mut self, assignments: I) -> Result<(), E>
    where
        I: Iterator<Item = Result<(usize, Value), E>> + Clone,
        E: From<InstanceError>,
    {
        let mut parameters = false;
        for a in assignments.clone() {
            let (i, value) = a?;
            self.settable(i)?;
            if let Value::Real(x) = value {
                if !x.is_finite() {
                    return Err(InstanceError::NotFinite { var: i, value: x }.into());
                }
            }
            parameters |= self.si.variables()[i].causality == Causality::Parameter;
        }
        let step_mode = self.phase == Phase::StepComplete;
        let mut retuned = None;
        if step_mode && parameters {
            // A tunable parameter takes effect at the next step: check it now, as there is
            // no later validation point.
            let mut candidate = self.values.clone();
            for a in assignments.clone() {
                let (i, v) = a?;
                candidate[i] = v;
            }
            retuned = Some(self.si.setup(&candidate).map_err(InstanceError::from)?);
        }
        for a in assignments {
            let (i, value) = a?;
            match self.si.variables()[i].causality {
                Causality::Input => self.inputs_stale = true,
                _ if !step_mode => self.model_stale = true,
                _ => {}
            }
            self.values[i] = value;
        }
        if let (Some(setup), Some(running)) = (retuned, self.running.as_mut()) {
            running.retune(&setup);
        }
        Ok(())
    }

    /// Order-1 slopes of Real inputs for the next communication step (atomically, walked
    /// twice as in [`Core::set`]).
    pub fn set_slopes<I, E>(&mut self, slopes: I) -> Result<(), E>
    where
        I: Iterator<Item = Result<(usize, i32, f64), E>> + Clone,
        E: From<InstanceError>,
    {
        for s in slopes.clone() {
            let (i, order, d) = s?;
            if self.si.variables()[i].causality != Causality::Input {
                return Err(InstanceError::NotAnInput(i).into());
            }
            if order != 1 {
                return Err(InstanceError::DerivativeOrder { var: i, order }.into());
            }
            if !d.is_finite() {
                return Err(InstanceError::DerivativeNotFinite { var: i, value: d }.into());
            }
        }
        for s in slopes {
            let (i, _, d) = s?;
            self.slopes[i] = d;
            self.inputs_stale = true;
        }
        Ok(())
    }

    /// One communication step from `t` to `t + h`. Ok carries a summary for `logSolver`
    /// (formatted only if that category is on).
    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome<StepSummary> {
        if !(h.is_finite() && h > 0.0) {
            return Err(InstanceError::StepSize(h));
        }
        let tol = TIME_EPS * self.time.abs().max(1.0);
        if !t.is_finite() || (t - self.time).abs() > tol {
            return Err(InstanceError::CommunicationPoint { expected: self.time, given: t });
        }
        let target = t + h;
        if let Some(stop) = self.stop_time {
            if target > stop + TIME_EPS * stop.abs().max(1.0) {
                return Err(InstanceError::PastStop { target, stop });
            }
        }
        let running = self.running.as_mut().ok_or(InstanceError::NoModel)?;
        self.si.apply_inputs(running, &self.values, &self.slopes);
        // Land on the host's t + h (our clock may differ from t by the accepted round-off).
        let result = running.advance_to(target);
        // Slopes hold for one step: a host that stops sending them gets held inputs.
        self.slopes.iter_mut().for_each(|s| *s = 0.0);
        self.inputs_stale = false;
        match result {
            Ok(stats) => {
                self.time = target;
                self.last_successful_time = target;
                Ok(StepSummary { t, target, stats })
            }
            Err(e @ AdvanceToError::TooManySteps { .. }) => Err(InstanceError::StepRefused(e)),
            Err(AdvanceToError::Failed(e)) => {
                self.time = e.last_successful_time;
                self.last_successful_time = e.last_successful_time;
                self.terminated = true;
                self.phase = Phase::StepFailed;
                Err(InstanceError::StepFailed { t, target, error: e.error, last_successful_time: e.last_successful_time })
            }
        }
    }
}

#[cfg(test)]
impl Core {
    /// One variable set (the tests' shorthand of [`Core::set`]).
    pub(crate) fn set_one(&mut self, i: usize, value: Value) -> Outcome<()> {
        self.set(std::iter::once((i, value)).map(Ok))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn started() -> Core {
        let si = SceneInterface::default_scene().unwrap();
        let mut core = Core::new(si.clone());
        core.setup_experiment(0.0, None).unwrap();
        core.enter_initialization();
        let fz = si.iface.index_of("tip.force.z").unwrap();
        core.set_one(fz, Value::Real(-80.0)).unwrap();
        core.exit_initialization().unwrap();
        core
    }

    /// The tunable maxStep set between steps applies from the next step on; a refused one
    /// changes nothing.
    #[test]
    fn max_step_is_tunable_between_steps() {
        let mut core = started();
        let steps = |core: &Core| core.running.as_ref().unwrap().counts().steps;
        core.do_step(0.0, 1e-3).unwrap();
        assert_eq!(steps(&core), 1, "maxStep = 1e-3: one internal step");
        let ms = core.si.iface.index_of("maxStep").unwrap();
        core.set_one(ms, Value::Real(2.5e-4)).unwrap();
        core.do_step(1e-3, 1e-3).unwrap();
        assert_eq!(steps(&core), 4, "maxStep = 2.5e-4: four internal steps");
        let e = core.set_one(ms, Value::Real(-1.0)).unwrap_err();
        assert!(matches!(e, InstanceError::Param(ParamError::NotAllowed { .. })), "{e:?}");
        assert_eq!(core.values[ms], Value::Real(2.5e-4));
        core.do_step(2e-3, 1e-3).unwrap();
        assert_eq!(steps(&core), 4);
    }

    /// A failed step is a Discard with the time it reached; the phase says so.
    #[test]
    fn a_failed_step_is_a_discard() {
        let mut core = started();
        let fz = core.si.iface.index_of("tip.force.z").unwrap();
        core.set_one(fz, Value::Real(-1e14)).unwrap();
        let e = core.do_step(0.0, 1e-3).unwrap_err();
        assert_eq!(e.severity(), Severity::Discard);
        assert!(matches!(e, InstanceError::StepFailed { last_successful_time, .. } if last_successful_time == core.time));
        assert_eq!(core.phase, Phase::StepFailed);
        assert!(core.terminated);
    }

    /// A state of another scene is refused, nothing changes; a state of the same scene with
    /// other parameters is restored into a build of its own parameters.
    #[test]
    fn a_state_is_bound_to_its_scene_and_parameters() {
        let mut core = started();
        core.do_step(0.0, 1e-3).unwrap();
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/right-angle.xml");
        let text = std::fs::read_to_string(path).unwrap();
        let other = SceneInterface::new(crate::scene::interface::Interface::from_scene_text(&text).unwrap());
        let mut foreign = Core::new(other);
        foreign.setup_experiment(0.0, None).unwrap();
        foreign.enter_initialization();
        foreign.exit_initialization().unwrap();
        let mut builds = BuildCache::default();
        let before = crate::fmi::serialize::encode(&core.save()).unwrap();
        let e = core.restore(&foreign.save(), &mut builds).unwrap_err();
        assert!(matches!(e, InstanceError::ForeignState { .. }), "{e:?}");
        assert_eq!(crate::fmi::serialize::encode(&core.save()).unwrap(), before, "nothing changed");
        // same scene, another EA: restored into a model of EA = 2e6
        let mut stiff = Core::new(core.si.clone());
        stiff.setup_experiment(0.0, None).unwrap();
        stiff.enter_initialization();
        let ea = core.si.iface.index_of("EA").unwrap();
        stiff.set_one(ea, Value::Real(2e6)).unwrap();
        stiff.exit_initialization().unwrap();
        core.restore(&stiff.save(), &mut builds).unwrap();
        let sim = core.running.as_ref().unwrap().simulation();
        assert_eq!(sim.model().spec().geometry.segments[0].section.ea, 2e6);
        assert_eq!(core.time, 0.0);
    }
}
