//! The FMI-version-neutral instance: variable values, phase, time bookkeeping and the running
//! simulation, with one method per operation. Methods return values or a [`Failure`] with the
//! message; the C boundary (`api.rs`) turns those into statuses and log calls.

use super::ffi::fmi2Status;
use super::scene::{Binding, Params, Role, Running, SceneParameters};
use super::state::State;
use super::variables::{Causality, Kind, Start, Variability, VARIABLES};

/// The value of one variable.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    fn start(s: Start) -> Value {
        match s {
            Start::Real(x) => Value::Real(x),
            Start::Integer(x) => Value::Integer(x),
            Start::Boolean(x) => Value::Boolean(x),
            Start::String(x) => Value::String(x.to_owned()),
        }
    }
}

/// A refused or failed operation: status (Error, or Discard for a failed step) and why.
#[derive(Debug)]
pub struct Failure {
    pub status: fmi2Status,
    pub message: String,
}

impl Failure {
    pub fn error(message: impl Into<String>) -> Failure {
        Failure { status: fmi2Status::fmi2Error, message: message.into() }
    }
}

pub type Outcome<T = ()> = Result<T, Failure>;

/// Relative tolerance on `currentCommunicationPoint` against the FMU's own time.
pub const TIME_EPS: f64 = 1e-10;

/// Load increments of one static solve (each fmi2DoStep continues from the last equilibrium;
/// the solver halves the increments on failure).
pub const STATIC_LOAD_STEPS: usize = 1;

/// Everything an FMU state holds: cloned by fmi2GetFMUstate, encoded by fmi2SerializeFMUstate.
#[derive(Clone)]
pub struct Core {
    pub state: State,
    /// One value per entry of `VARIABLES` (outputs and time keep their start, unused).
    pub values: Vec<Value>,
    /// d/dt of Real inputs for the next fmi2DoStep only (fmi2SetRealInputDerivatives).
    pub slopes: Vec<f64>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// The current communication point.
    pub time: f64,
    pub running: Option<Running>,
    /// A parameter changed since `running` was built.
    pub model_stale: bool,
    /// An input changed since the initial acceleration was computed (initialisation mode).
    pub inputs_stale: bool,
    pub terminated: bool,
    pub last_successful_time: f64,
    /// Newton iterations of the last fmi2DoStep.
    pub iterations: i32,
}

/// Where a value came from, for messages.
fn describe(i: usize) -> String {
    let v = &VARIABLES[i];
    format!("{} (vr {})", v.name, v.vr)
}

impl Core {
    /// The instantiated state with every start value (what fmi2Reset returns to).
    pub fn new() -> Core {
        Core {
            state: State::Instantiated,
            values: VARIABLES.iter().map(|v| Value::start(v.start)).collect(),
            slopes: vec![0.0; VARIABLES.len()],
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            running: None,
            model_stale: true,
            inputs_stale: true,
            terminated: false,
            last_successful_time: 0.0,
            iterations: 0,
        }
    }

    pub fn scene(&self) -> Outcome<SceneParameters> {
        SceneParameters::read(&Params { values: &self.values }).map_err(Failure::error)
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Outcome<String> {
        if !start.is_finite() {
            return Err(Failure::error(format!("startTime = {start} must be finite")));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(Failure::error(format!("stopTime = {stop} must be finite and >= startTime = {start}")));
            }
        }
        self.start_time = start;
        self.time = start;
        self.stop_time = stop;
        self.model_stale = true;
        Ok(match tolerance {
            Some(t) => format!(
                "startTime = {start}, stopTime = {stop:?}; the host tolerance {t} is not used: Newton uses the parameter `tolerance`"
            ),
            None => format!("startTime = {start}, stopTime = {stop:?}"),
        })
    }

    pub fn enter_initialization(&mut self) {
        self.time = self.start_time;
        self.state = State::InitializationMode;
    }

    /// Builds the model if a parameter changed, sets the loads and computes the consistent
    /// initial state if an input changed: outputs are valid afterwards (initialisation mode).
    fn prepare(&mut self, binding: &Binding) -> Outcome<()> {
        if self.model_stale || self.running.is_none() {
            let scene = self.scene()?;
            self.running = Some(Running::build(&scene, binding, self.start_time).map_err(Failure::error)?);
            self.model_stale = false;
            self.inputs_stale = true;
        }
        if self.inputs_stale {
            let running = self.running.as_mut().ok_or_else(|| Failure::error("no model"))?;
            running.apply_inputs(binding, &self.values, &self.slopes);
            if running.static_mode {
                // Static mode: the state at t0 is already the equilibrium under the inputs at t0.
                running.sim.solve_static(0.0, STATIC_LOAD_STEPS).map_err(|e| {
                    Failure::error(format!("static equilibrium under the initial inputs not found: {e}"))
                })?;
            } else {
                running.sim.initialize().map_err(|e| {
                    Failure::error(format!("the initial state cannot be computed (consistent initial acceleration): {e}"))
                })?;
            }
            self.inputs_stale = false;
        }
        Ok(())
    }

    pub fn exit_initialization(&mut self, binding: &Binding) -> Outcome<()> {
        self.prepare(binding)?;
        self.state = State::StepComplete;
        self.terminated = false;
        self.last_successful_time = self.time;
        self.iterations = 0;
        Ok(())
    }

    fn output(&mut self, binding: &Binding, i: usize) -> Outcome<f64> {
        let Role::Output(probe) = binding.roles[i] else {
            return Err(Failure::error(format!("{} is not an output", describe(i))));
        };
        if self.state == State::InitializationMode {
            self.prepare(binding)?;
        }
        let running = self
            .running
            .as_ref()
            .ok_or_else(|| Failure::error(format!("{}: no model has been built (a previous error?)", describe(i))))?;
        running.read(probe, self.iterations).map_err(Failure::error)
    }

    /// fmi2GetReal / Integer / Boolean / String of variable index `i` (type already checked).
    pub fn get(&mut self, binding: &Binding, i: usize) -> Outcome<Value> {
        match binding.roles[i] {
            Role::Time => Ok(Value::Real(self.time)),
            Role::Output(_) => {
                let x = self.output(binding, i)?;
                Ok(match VARIABLES[i].kind() {
                    Kind::Integer => Value::Integer(x as i32),
                    _ => Value::Real(x),
                })
            }
            Role::Parameter | Role::Load { .. } => Ok(self.values[i].clone()),
        }
    }

    /// Whether variable `i` may be set now; the reason if not.
    fn settable(&self, i: usize) -> Outcome<()> {
        let v = &VARIABLES[i];
        let before_step_mode = matches!(self.state, State::Instantiated | State::InitializationMode);
        let ok = match v.causality {
            Causality::Input => true,
            Causality::Parameter => match v.variability {
                Variability::Fixed => before_step_mode,
                Variability::Tunable => before_step_mode || self.state == State::StepComplete,
                _ => false,
            },
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let why = match v.causality {
            Causality::Parameter if v.variability == Variability::Tunable => {
                "a tunable parameter can be changed only before initialisation or between steps".to_owned()
            }
            Causality::Parameter => format!(
                "it is a fixed parameter (it defines the model) and the FMU has left initialisation (state {:?}); use fmi2Reset to change it",
                self.state
            ),
            Causality::Output => "it is an output".to_owned(),
            Causality::Independent => "it is the independent variable".to_owned(),
            _ => "it cannot be set".to_owned(),
        };
        Err(Failure::error(format!("cannot set {}: {why}", describe(i))))
    }

    /// Sets several variables atomically: every value is checked first, nothing is changed
    /// if one is refused.
    pub fn set(&mut self, assignments: Vec<(usize, Value)>) -> Outcome<()> {
        for (i, value) in &assignments {
            self.settable(*i)?;
            if let Value::Real(x) = value {
                if !x.is_finite() {
                    return Err(Failure::error(format!(
                        "{} = {x} refused: values must be finite; nothing was set",
                        describe(*i)
                    )));
                }
            }
        }
        let step_mode = self.state == State::StepComplete;
        if step_mode && assignments.iter().any(|(i, _)| VARIABLES[*i].causality == Causality::Parameter) {
            // A tunable parameter takes effect at the next step: check it now, as there is
            // no later validation point.
            let mut candidate = self.values.clone();
            for (i, v) in &assignments {
                candidate[*i] = v.clone();
            }
            SceneParameters::read(&Params { values: &candidate }).map_err(Failure::error)?;
        }
        for (i, value) in assignments {
            match VARIABLES[i].causality {
                Causality::Input => self.inputs_stale = true,
                _ if !step_mode => self.model_stale = true,
                _ => {}
            }
            self.values[i] = value;
        }
        Ok(())
    }

    /// fmi2SetRealInputDerivatives: order-1 slopes of Real inputs for the next step.
    pub fn set_slopes(&mut self, slopes: Vec<(usize, i32, f64)>) -> Outcome<()> {
        for (i, order, d) in &slopes {
            if VARIABLES[*i].causality != Causality::Input {
                return Err(Failure::error(format!("{} is not an input", describe(*i))));
            }
            if *order != 1 {
                return Err(Failure::error(format!(
                    "{}: derivative order {order} is not supported (only 1: inputs are interpolated linearly)",
                    describe(*i)
                )));
            }
            if !d.is_finite() {
                return Err(Failure::error(format!("{}: derivative {d} refused: must be finite", describe(*i))));
            }
        }
        for (i, _, d) in slopes {
            self.slopes[i] = d;
            self.inputs_stale = true;
        }
        Ok(())
    }

    /// One communication step from `t` to `t + h`. Ok carries a summary for `logSolver`.
    pub fn do_step(&mut self, binding: &Binding, t: f64, h: f64) -> Outcome<String> {
        if !(h.is_finite() && h > 0.0) {
            return Err(Failure::error(format!("communicationStepSize = {h} must be finite and > 0")));
        }
        let tol = TIME_EPS * self.time.abs().max(1.0);
        if !t.is_finite() || (t - self.time).abs() > tol {
            return Err(Failure::error(format!(
                "expected currentCommunicationPoint = {:.17} but was {t:.17} (relative tolerance {TIME_EPS:e}); to go back in time use fmi2SetFMUstate",
                self.time
            )));
        }
        let target = t + h;
        if let Some(stop) = self.stop_time {
            if target > stop + TIME_EPS * stop.abs().max(1.0) {
                return Err(Failure::error(format!(
                    "currentCommunicationPoint + communicationStepSize = {target:.17} is past stopTime = {stop:.17}"
                )));
            }
        }
        let max_step = self.scene()?.max_step;
        let running = self.running.as_mut().ok_or_else(|| Failure::error("no model (a previous error?)"))?;
        running.apply_inputs(binding, &self.values, &self.slopes);
        // Land on the host's t + h (our clock may differ from t by the accepted round-off).
        let duration = (target - running.sim.time()).max(0.0);
        let result = if running.static_mode {
            running.sim.solve_static(duration, STATIC_LOAD_STEPS)
        } else {
            running.sim.advance(duration, max_step)
        };
        // Slopes hold for one step: a host that stops sending them gets held inputs.
        self.slopes.iter_mut().for_each(|s| *s = 0.0);
        self.inputs_stale = false;
        self.iterations = i32::try_from(running.sim.last_iterations()).unwrap_or(i32::MAX);
        match result {
            Ok(stats) => {
                self.time = target;
                self.last_successful_time = target;
                Ok(format!(
                    "t = {t} -> {target}: {} internal steps, {} Newton iterations, {} halvings",
                    stats.steps, stats.iterations, stats.halvings
                ))
            }
            Err(e) => {
                self.time = e.last_successful_time;
                self.last_successful_time = e.last_successful_time;
                self.terminated = true;
                self.state = State::StepFailed;
                Err(Failure {
                    status: fmi2Status::fmi2Discard,
                    message: format!(
                        "the step from t = {t} to t = {target} failed: {}. The FMU holds the state at t = {} (fmi2LastSuccessfulTime) and reports fmi2Terminated; roll back with fmi2SetFMUstate, e.g. to retry with a smaller maxStep",
                        e.error, e.last_successful_time
                    ),
                })
            }
        }
    }
}

impl Default for Core {
    fn default() -> Self {
        Core::new()
    }
}
