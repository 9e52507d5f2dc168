//! Newton and stepping controls, and the statistics of a run.

use super::{ErrorControl, StepError, ERROR_TOLERANCE_RANGE};
use crate::linsolve::LinearSolverKind;
use crate::newton::{NewtonSettings, TangentUpdate};
use crate::scheme::Scheme;
use std::time::Duration;

/// The smallest `tolerance` accepted: the relative residual of a converged step is a sum of
/// terms each carrying a round-off of a few eps (2.2e-16), so a tolerance below this cannot be
/// reached by any iteration count (a denormal tolerance used to freeze the beam).
pub const MIN_TOLERANCE: f64 = 1e-14;

/// Newton and stepping controls.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverSettings {
    /// Time scheme (`Midpoint` or `BetaGamma`; the static solve is `Simulation::solve_static`).
    pub scheme: Scheme,
    /// Relative residual tolerance: the largest translational (rotational) residual entry
    /// divided by the largest magnitude of the terms summed into translational (rotational)
    /// residual entries. Default 1e-8; accepted in [`MIN_TOLERANCE`] (1e-14) to 1 (exclusive).
    pub tolerance: f64,
    /// Optional second criterion on the last Newton increment: largest |ΔU| divided by the
    /// largest |U| of the same kind (velocities, angular velocities). `f64::INFINITY` (the
    /// default) leaves it off; 1e-12 solves each step to round-off (cross-checks).
    pub increment_tolerance: f64,
    /// Newton iterations per step before the step counts as failed. Default 25.
    pub max_iterations: usize,
    /// How many times a failing step may be halved. Default 12.
    pub max_halvings: usize,
    /// Largest rotation per step |h Ω̄| (rad) at any node; larger steps are subdivided (the
    /// midpoint operators lose rank at pi). Default 1.0.
    pub max_rotation_per_step: f64,
    /// Global linear solver.
    pub linear_solver: LinearSolverKind,
    /// When Newton assembles and factorises a fresh tangent: every iteration (exact Newton),
    /// once per step and again where the residual contracts slowly (modified Newton, the
    /// default; after a rough or slow step the next one's first increment uses the factorisation
    /// that step ended with, (6.5f), and a step after one whose kept increments contracted well
    /// inherits it if it starts near the root, (6.5g); a factorisation from an earlier step is
    /// turned with the nodes' frames, (6.5h)), or kept across steps as well while it contracts
    /// (docs/theory.md (6.5e)). The converged result obeys the same test; an iterate reached with a kept tangent
    /// must pass a tolerance 100 times tighter (1e4 times in a step that inherited its factorisation;
    /// docs/theory.md (6.5b)), which keeps the accuracy of exact Newton (S2's energy).
    pub tangent: TangentUpdate,
    /// Start from the consistent initial acceleration `M a0 = F(0) - F_int(0)` (default). With
    /// `false` the run starts from a0 = 0, which makes scheme A first order under loads acting
    /// at t = 0 (kept for cross-checks with codes that do so).
    pub consistent_initial_acceleration: bool,
    /// Work cap of [`Simulation::advance`](super::Simulation::advance): at most this many internal step attempts
    /// (converged or rejected, after rotation-limit subdivision and halving) per nominal step
    /// (`ceil(duration / max_step)` of them). A call that needs more ends with
    /// [`StepError::WorkLimit`] instead of running on (a non-dissipative scheme that keeps
    /// failing can otherwise subdivide and halve into millions of steps). Default 10 000.
    pub max_substeps_per_step: usize,
    /// Cap of one [`Simulation::advance`](super::Simulation::advance) or
    /// [`Simulation::solve_static`](super::Simulation::solve_static) call on its internal step
    /// attempts, whatever the duration and maximum step: a call that would need more nominal
    /// steps is refused before it starts ([`StepError::TooManySteps`]), one that needs more
    /// attempts ends with [`StepError::WorkLimit`]. Default 100 000.
    pub max_steps_per_call: usize,
    /// Cap of one call on its Newton iterations (summed over its steps and attempts); beyond it
    /// the call ends with [`StepError::WorkLimit`]. Default 1 000 000.
    pub max_iterations_per_call: usize,
    /// Wall-clock limit of one call, checked between Newton iterations: beyond it the call ends
    /// with [`StepError::TimeLimit`], the state that of its last completed internal step.
    /// Default 10 s; `None` switches it off.
    pub time_limit: Option<Duration>,
    /// Error-controlled internal steps (docs/accuracy.md): `None` (the default) steps at
    /// `max_step` as always; `Some` chooses each step from its local error estimate, at most
    /// `max_step`, and tightens Newton's tolerance to follow ([`ErrorControl::newton_tolerance`]).
    pub error_control: Option<ErrorControl>,
}

impl SolverSettings {
    /// Checks every setting against the range that works (the checks of
    /// [`Simulation::new`](super::Simulation::new)); the error names the setting, its value
    /// and the range. A front end can call it before building anything.
    pub fn check(&self) -> Result<(), StepError> {
        check_settings(self)
    }

    /// Newton's residual tolerance: `tolerance`, tightened by the error control if it is on.
    pub fn newton_tolerance(&self) -> f64 {
        self.error_control.map_or(self.tolerance, |ec| ec.newton_tolerance(self.tolerance))
    }

    /// The controls Newton takes from these settings.
    pub fn newton(&self) -> NewtonSettings {
        NewtonSettings {
            tolerance: self.newton_tolerance(),
            increment_tolerance: self.increment_tolerance,
            max_iterations: self.max_iterations,
            tangent: self.tangent,
            deadline: None,
        }
    }
}

impl Default for SolverSettings {
    fn default() -> Self {
        SolverSettings {
            scheme: Scheme::Midpoint,
            tolerance: 1e-8,
            increment_tolerance: f64::INFINITY,
            max_iterations: 25,
            max_halvings: 12,
            max_rotation_per_step: 1.0,
            linear_solver: LinearSolverKind::Auto,
            tangent: TangentUpdate::default(),
            consistent_initial_acceleration: true,
            max_substeps_per_step: 10_000,
            max_steps_per_call: 100_000,
            max_iterations_per_call: 1_000_000,
            time_limit: Some(Duration::from_secs(10)),
            error_control: None,
        }
    }
}

/// Statistics of an advance or static solve.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StepStats {
    /// Internal steps taken (after subdivision and halving).
    pub steps: usize,
    /// Newton iterations (linear solves), summed.
    pub iterations: usize,
    /// Tangents factorised in the converged steps, summed (for exact Newton equal to
    /// `iterations` when no step failed; failed attempts count their iterations only).
    pub factorisations: usize,
    /// How many step halvings were needed.
    pub halvings: usize,
}

pub(super) fn check_settings(s: &SolverSettings) -> Result<(), StepError> {
    let bad = |what: &str, value: f64| Err(StepError::BadInput { what: what.into(), value });
    if s.scheme.is_static() {
        return Err(StepError::NotATimeScheme);
    }
    if let Scheme::BetaGamma { beta, gamma } = s.scheme {
        if !(beta.is_finite() && beta > 0.0 && beta <= 1.0) {
            return bad("beta (must be in (0, 1])", beta);
        }
        if !(gamma.is_finite() && gamma > 0.0 && gamma <= 1.0) {
            return bad("gamma (must be in (0, 1])", gamma);
        }
    }
    if !(s.tolerance.is_finite() && s.tolerance >= MIN_TOLERANCE && s.tolerance < 1.0) {
        return bad("tolerance (must be at least 1e-14, what double precision can reach, and below 1)", s.tolerance);
    }
    if s.increment_tolerance.is_nan() || s.increment_tolerance <= 0.0 {
        return bad("increment tolerance (must be > 0, or infinite for off)", s.increment_tolerance);
    }
    if s.max_iterations == 0 {
        return bad("maxIterations (must be >= 1)", 0.0);
    }
    if s.max_substeps_per_step == 0 {
        return bad("maximum substeps per step (must be >= 1)", 0.0);
    }
    if s.max_steps_per_call == 0 {
        return bad("maximum internal steps per call (must be >= 1)", 0.0);
    }
    if s.max_iterations_per_call == 0 {
        return bad("maximum Newton iterations per call (must be >= 1)", 0.0);
    }
    if let Some(t) = s.time_limit {
        if t.is_zero() {
            return bad("time limit per call in seconds (must be > 0)", 0.0);
        }
    }
    if let Some(ec) = s.error_control {
        let (lo, hi) = ERROR_TOLERANCE_RANGE;
        if !(ec.tolerance.is_finite() && ec.tolerance >= lo && ec.tolerance <= hi) {
            return bad("step tolerance (must be in 1e-12 to 0.1)", ec.tolerance);
        }
        if !(ec.time_scale.is_finite() && ec.time_scale > 0.0) {
            return bad("time scale of the step tolerance in seconds (must be > 0)", ec.time_scale);
        }
    }
    if !(s.max_rotation_per_step.is_finite() && s.max_rotation_per_step > 0.0 && s.max_rotation_per_step < 3.0) {
        return bad("maximum rotation per step (must be in (0, 3) rad)", s.max_rotation_per_step);
    }
    Ok(())
}
