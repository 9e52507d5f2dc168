//! The time integration and Newton settings, `<solver>`: scheme, beta and gamma, step
//! length, tolerance, iterations, the static mode and its load steps.

use crate::error::{Entity, SceneError, Violation, R};
use crate::params::{field, Builder, ParamValue, Rule, P};
use crate::section::Section;
use serde::Deserialize;

/// Smallest `maxStep` (s): below it the internal steps of an ordinary communication step
/// number in the millions (1 ms at 1e-9 s: a million), and the clock's round-off (1e-16 of
/// t) approaches the step. See docs/reliability.md, "Parameter bounds".
pub const MIN_MAX_STEP: f64 = 1e-9;
/// `tolerance` from the round-off floor of a relative residual in double precision to the
/// loosest value that still means "converged" (docs/reliability.md).
pub const TOLERANCE_RANGE: (f64, f64) = (1e-14, 0.1);
/// Most Newton iterations per internal step (`maxIterations`): Newton converges in a handful
/// or not at all; more only lengthens a failing step.
pub const MAX_ITERATIONS: i32 = 1000;
/// Most static load increments per communication step (`loadSteps`).
pub const MAX_LOAD_STEPS: i32 = 10_000;
/// Smallest `timeLimit` (s): a limit below a few Newton iterations of a small model would
/// refuse ordinary steps.
pub const MIN_TIME_LIMIT: f64 = 1e-3;
/// `maxRotationPerStep` (rad): from a limit that still lets a step halve 12 times and land
/// under it to just under pi (a rotation increment's logarithm is unique below pi).
pub const MAX_ROTATION_RANGE: (f64, f64) = (1e-3, 3.0);
/// `stepTolerance`: 0 for fixed steps, else the relative time error per second of the
/// error-controlled steps, from 1e-12 to 0.1 (docs/accuracy.md).
pub const STEP_TOLERANCE_RANGE: (f64, f64) = (0.0, 0.1);

/// `<solver>`: scheme, step, Newton and static settings.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSolver {
    #[serde(rename = "@scheme")]
    pub scheme: Option<String>,
    #[serde(rename = "@beta")]
    pub beta: Option<String>,
    #[serde(rename = "@gamma")]
    pub gamma: Option<String>,
    #[serde(rename = "@maxStep")]
    pub max_step: Option<String>,
    #[serde(rename = "@tolerance")]
    pub tolerance: Option<String>,
    #[serde(rename = "@maxIterations")]
    pub max_iterations: Option<String>,
    #[serde(rename = "@static")]
    pub static_mode: Option<String>,
    #[serde(rename = "@loadSteps")]
    pub load_steps: Option<String>,
    #[serde(rename = "@maxRotationPerStep")]
    pub max_rotation: Option<String>,
    #[serde(rename = "@timeLimit")]
    pub time_limit: Option<String>,
    #[serde(rename = "@stepTolerance")]
    pub step_tolerance: Option<String>,
}

/// Solver data the file states (each a parameter); None takes the built-in default.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Solver {
    pub scheme: Option<P>,
    pub beta: Option<P>,
    pub gamma: Option<P>,
    pub max_step: Option<P>,
    pub tolerance: Option<P>,
    pub max_iterations: Option<P>,
    pub static_mode: Option<P>,
    pub load_steps: Option<P>,
    pub max_rotation: Option<P>,
    pub time_limit: Option<P>,
    pub step_tolerance: Option<P>,
}

/// `<solver>`: each stated datum a parameter; checked against the sections' mass data.
pub(crate) fn solver(b: &mut Builder, raw: Option<&RawSolver>, sections: &[Section]) -> R<Solver> {
    let mut solver = Solver::default();
    if let Some(s) = raw {
        if let Some(t) = &s.scheme {
            let code = match t.trim() {
                "midpoint" | "0" => "0",
                "beta-gamma" | "1" => "1",
                _ => return Err(SceneError::rule(Entity::Solver, Violation::Scheme(t.clone()))),
            };
            solver.scheme = Some(b.int(
                "scheme".into(),
                code,
                &field(None, None, Rule::Int { lo: 0, hi: 1 }),
                "Time scheme: 0 = energy-conserving midpoint, 1 = beta-gamma (Newmark-type, uses beta and gamma)".into(),
            )?);
        }
        for (slot, text, n) in [(&mut solver.beta, &s.beta, "beta"), (&mut solver.gamma, &s.gamma, "gamma")] {
            if let Some(t) = text {
                *slot = Some(b.real(
                    n.into(),
                    t,
                    &field(None, None, Rule::UnitInterval),
                    format!("{n} of the beta-gamma scheme (used when scheme = 1; in (0, 1])"),
                )?);
            }
        }
        if let Some(t) = &s.max_step {
            let p = b.real(
                "maxStep".into(),
                t,
                &field(Some("s"), Some("ms"), Rule::AtLeast(MIN_MAX_STEP)),
                "Largest internal time step (at least 1e-9 s; at most 100000 internal steps per fmi2DoStep). Tunable: a new value set in step mode applies from the next fmi2DoStep on"
                    .into(),
            )?;
            b.params[p].tunable = true;
            solver.max_step = Some(p);
        }
        if let Some(t) = &s.tolerance {
            solver.tolerance = Some(b.real(
                "tolerance".into(),
                t,
                &field(None, None, Rule::Range(TOLERANCE_RANGE.0, TOLERANCE_RANGE.1)),
                "Newton convergence tolerance on the relative residual, from 1e-14 to 0.1".into(),
            )?);
        }
        if let Some(t) = &s.max_iterations {
            solver.max_iterations = Some(b.int(
                "maxIterations".into(),
                t,
                &field(None, None, Rule::Int { lo: 1, hi: MAX_ITERATIONS }),
                "Newton iterations per internal step before the step is halved, from 1 to 1000".into(),
            )?);
        }
        if let Some(t) = &s.static_mode {
            solver.static_mode = Some(
                b.boolean(
                    "static".into(),
                    t,
                    "true: every fmi2DoStep solves static equilibrium under the inputs at its end (no inertia); false: dynamics"
                        .into(),
                )?,
            );
        }
        if let Some(t) = &s.load_steps {
            solver.load_steps = Some(b.int(
                "loadSteps".into(),
                t,
                &field(None, None, Rule::Int { lo: 1, hi: MAX_LOAD_STEPS }),
                "Static mode: equal load increments per fmi2DoStep, each halved on failure, from 1 to 10000".into(),
            )?);
        }
        if let Some(t) = &s.max_rotation {
            solver.max_rotation = Some(b.real(
                "maxRotationPerStep".into(),
                t,
                &field(Some("rad"), Some("deg"), Rule::Range(MAX_ROTATION_RANGE.0, MAX_ROTATION_RANGE.1)),
                "Largest rotation per internal step at any node, from 0.001 to 3 rad; longer steps are subdivided".into(),
            )?);
        }
        if let Some(t) = &s.time_limit {
            solver.time_limit = Some(b.real(
                "timeLimit".into(),
                t,
                &field(Some("s"), None, Rule::AtLeast(MIN_TIME_LIMIT)),
                "Wall-clock limit of one fmi2DoStep (at least 0.001 s): a step still unfinished then answers fmi2Discard with the state of its last completed internal step".into(),
            )?);
        }
        if let Some(t) = &s.step_tolerance {
            solver.step_tolerance = Some(b.real(
                "stepTolerance".into(),
                t,
                &field(None, None, Rule::Range(STEP_TOLERANCE_RANGE.0, STEP_TOLERANCE_RANGE.1)),
                "Time error control: 0 = fixed internal steps of maxStep; else the relative local time error per second (position over the beam length, rotation in rad) each internal step is kept under, from 1e-12 to 0.1, steps at most maxStep; Newton's tolerance is tightened to 1e-3 of it. A host tolerance (fmi2SetupExperiment) replaces it. Not the Newton tolerance `tolerance`".into(),
            )?);
        }
    }
    let is_static_scene = solver.static_mode.is_some_and(|p| b.params[p].start == ParamValue::Boolean(true));
    if solver.static_mode.is_none() && sections.iter().any(|s| !s.has_mass()) {
        return Err(SceneError::DynamicWithoutMass);
    }
    if is_static_scene && solver.max_step.is_some() && sections.iter().all(|s| !s.has_mass()) {
        return Err(SceneError::rule(Entity::Solver, Violation::MaxStepWithoutMass));
    }
    Ok(solver)
}
