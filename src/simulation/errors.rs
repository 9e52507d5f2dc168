//! Why a step, an advance or a restore failed.

use crate::linsolve::LinearSolveError;
use std::fmt;

/// Why a step failed.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// Newton did not reach the tolerance within the iteration limit.
    NoConvergence { time: f64, step: f64, iterations: usize, residual: f64 },
    /// The residual or the unknowns became NaN or infinite.
    NonFinite { time: f64, step: f64, iterations: usize },
    /// The converged rotation increment per step exceeds the limit.
    RotationTooLarge { time: f64, step: f64, rotation: f64 },
    /// The tangent could not be factorised.
    LinearSolve { time: f64, step: f64, source: LinearSolveError },
    /// The consistent initial acceleration could not be computed (singular mass matrix, e.g. a
    /// free beam with reduced integration): use `quadrature_points = order + 1`, or start from
    /// a0 = 0 (`consistent_initial_acceleration = false`).
    InitialAcceleration { time: f64, step: f64, source: LinearSolveError },
    /// Error control: the step's local error estimate stays above the tolerance (by `ratio`,
    /// docs/theory.md (6.11)) down to the shortest step.
    ToleranceNotMet { time: f64, step: f64, ratio: f64 },
    /// Halving did not help down to the smallest allowed step.
    StepTooSmall { time: f64, step: f64, last: Box<StepError> },
    /// A static solve: halving the load increment did not help; the increment from load
    /// fraction `from` to `to` (of the way from the last static equilibrium to the new loads,
    /// gravity and line loads included) failed.
    LoadIncrementTooSmall { time: f64, from: f64, to: f64, last: Box<StepError> },
    /// The call used up its work cap (`SolverSettings::max_substeps_per_step` attempts per
    /// nominal step, at most `max_steps_per_call` attempts, `max_iterations_per_call` Newton
    /// iterations) before reaching its end; `time` and `step` are those of the step that would
    /// have exceeded it.
    WorkLimit { time: f64, step: f64, attempts: usize },
    /// One call would need more internal steps than `SolverSettings::max_steps_per_call`
    /// (`ceil(duration / max_step)` of them); refused before any step is taken.
    TooManySteps { duration: f64, max_step: f64, steps: f64, limit: usize },
    /// The call ran past `SolverSettings::time_limit` (checked between Newton iterations);
    /// `time` and `step` are those of the step it was in.
    TimeLimit { time: f64, step: f64, limit: f64 },
    /// A converged step gave a state a host cannot use (a position, velocity, strain or reaction
    /// not finite, a quaternion off unit length): the step is rejected, the state rolled back.
    NonFiniteResult { time: f64, step: f64, what: &'static str },
    /// A section is stiffer in extension or shear than double precision can resolve next to its
    /// bending and torsion on elements of this length: `contrast` = max(EA, GA) Le^2 / min(GJ, EI)
    /// of the worst element, above `limit` for this kind of solve.
    StiffnessContrast { contrast: f64, limit: f64, static_solve: bool },
    /// A caller-supplied number is not usable.
    BadInput { what: String, value: f64 },
    /// The settings name the static scheme as the time scheme.
    NotATimeScheme,
}

impl StepError {
    /// Whether this failure ends the whole call instead of asking for a halved step (work cap,
    /// time limit, refusals that no step length changes).
    pub fn ends_the_call(&self) -> bool {
        matches!(
            self,
            StepError::WorkLimit { .. }
                | StepError::TimeLimit { .. }
                | StepError::TooManySteps { .. }
                | StepError::StiffnessContrast { .. }
                | StepError::BadInput { .. }
                | StepError::NotATimeScheme
        )
    }
}

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StepError::NoConvergence { time, step, iterations, residual } => write!(
                f,
                "Newton did not converge in the step from t = {time} with h = {step}: relative residual {residual:.3e} after {iterations} iterations"
            ),
            StepError::NonFinite { time, step, iterations } => write!(
                f,
                "the residual became NaN or infinite in the step from t = {time} with h = {step} (iteration {iterations})"
            ),
            StepError::RotationTooLarge { time, step, rotation } => write!(
                f,
                "the rotation per step reached {rotation:.3} rad in the step from t = {time} with h = {step}"
            ),
            StepError::LinearSolve { time, step, source } => {
                write!(f, "linear solve failed in the step from t = {time} with h = {step}: {source}")
            }
            StepError::InitialAcceleration { time, source, .. } => write!(
                f,
                "the consistent initial acceleration at t = {time} cannot be computed ({source}); the mass matrix of a free beam with reduced integration is singular: use order + 1 quadrature points or start from zero acceleration"
            ),
            StepError::ToleranceNotMet { time, step, ratio } => write!(
                f,
                "the time error of the step from t = {time} with h = {step:.3e} is {ratio:.3e} times the step tolerance (stepTolerance); loosen the step tolerance or smooth the inputs"
            ),
            StepError::StepTooSmall { time, step, last } => write!(
                f,
                "step from t = {time} failed even after halving down to h = {step:.3e}; last failure: {last}"
            ),
            StepError::LoadIncrementTooSmall { time, from, to, last } => write!(
                f,
                "static equilibrium at t = {time} was not reached: the load increment from {:.4} % to {:.4} % of the loads (gravity and line loads included) failed even after halving it {} times; last failure: {}",
                from * 100.0,
                to * 100.0,
                halvings_of(*from, *to),
                static_words(last)
            ),
            StepError::WorkLimit { time, step, attempts } => write!(
                f,
                "the step from t = {time} was given up after {attempts} internal step attempts (the most one call may make; the last tried h = {step:.3e}): the internal steps keep failing; take a smaller maxStep or shorter communication steps, or a looser tolerance"
            ),
            StepError::TooManySteps { duration, max_step, steps, limit } => write!(
                f,
                "a step of {duration} with maxStep = {max_step} needs {steps:.3e} internal steps, more than the {limit} one call may take: raise maxStep to at least {:.3e}",
                duration / *limit as f64
            ),
            StepError::TimeLimit { time, step, limit } => write!(
                f,
                "the step from t = {time} with h = {step:.3e} was given up after the time limit of {limit} s per call; raise the time limit (timeLimit) or make the step easier (smaller maxStep, looser tolerance)"
            ),
            StepError::NonFiniteResult { time, step, what } => write!(
                f,
                "the step from t = {time} with h = {step:.3e} gave a {what} that is not finite: the inputs overflow double precision (reduce the loads or drives)"
            ),
            StepError::StiffnessContrast { contrast, limit, static_solve } => write!(
                f,
                "a section is too stiff in extension or shear for its bending and torsion on these elements: max(EA, GA2, GA3) Le^2 / min(GJ, EI2, EI3) = {contrast:.3e} exceeds {limit:.0e}, the most double precision resolves in {} (Le: element length); lower EA and GA (an inextensible rod is modelled well with EA, GA = {limit:.0e} min(GJ, EI) / Le^2 or less) or use longer elements",
                if *static_solve { "a static solve" } else { "dynamics" }
            ),
            StepError::BadInput { what, value } => write!(f, "{what} = {value} is not usable"),
            StepError::NotATimeScheme => {
                write!(f, "the static scheme is not a time scheme: static equilibrium is reached by a static solve")
            }
        }
    }
}

impl std::error::Error for StepError {}

/// How often a unit load path was halved to reach an increment from `from` to `to`.
fn halvings_of(from: f64, to: f64) -> u32 {
    let d = (to - from).abs();
    if d > 0.0 {
        (1.0 / d).log2().round().max(0.0) as u32
    } else {
        0
    }
}

/// A failure inside a static load increment, in words of the static solve (no time step).
fn static_words(e: &StepError) -> String {
    match e {
        StepError::NoConvergence { iterations, residual, .. } => {
            format!("Newton did not converge (relative residual {residual:.3e} after {iterations} iterations)")
        }
        StepError::NonFinite { iterations, .. } => format!("the residual became NaN or infinite (iteration {iterations})"),
        StepError::LinearSolve { source, .. } => format!("the linear solve failed ({source})"),
        StepError::NonFiniteResult { what, .. } => format!("the equilibrium gave a {what} that is not finite"),
        other => other.to_string(),
    }
}

/// A failed [`Simulation::advance`](super::Simulation::advance): the state is that of the last completed internal step.
#[derive(Clone, Debug, PartialEq)]
pub struct AdvanceError {
    /// Time of the state the simulation was left in.
    pub last_successful_time: f64,
    /// What failed.
    pub error: StepError,
}

impl fmt::Display for AdvanceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} (state kept at t = {})", self.error, self.last_successful_time)
    }
}

impl std::error::Error for AdvanceError {}

/// A snapshot that does not fit the simulation it is restored into.
#[derive(Clone, Debug, PartialEq)]
pub enum StateError {
    /// The snapshot is of a different model: it has another number of `what`.
    Count { what: &'static str, snapshot: usize, model: usize },
    /// Node `node` is a `what` in one and not in the other.
    Support { node: usize, what: &'static str },
    /// A load acts on a node the model does not have.
    LoadNode { node: usize, nodes: usize },
    /// Line load `load` is placed differently in the snapshot and in the simulation.
    LineLoad { load: usize },
}

impl fmt::Display for StateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "state does not fit this model: ")?;
        match self {
            StateError::Count { what, snapshot, model } => write!(f, "{what}: snapshot has {snapshot}, model has {model}"),
            StateError::Support { node, what } => write!(f, "node {node}: {what} differs"),
            StateError::LoadNode { node, nodes } => write!(f, "a load acts on node {node}, the model has {nodes}"),
            StateError::LineLoad { load } => write!(f, "line load {load} is placed differently in the snapshot"),
        }
    }
}

impl std::error::Error for StateError {}
