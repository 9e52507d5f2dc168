//! Newton's method for one step: the convergence model, the residual-only check of an iterate
//! expected to be converged, back-tracking, and the reuse of a factorised tangent.
//!
//! [`solve`] starts from the unknowns in [`Assembly::u`] (the scheme's predictor) and leaves the
//! converged unknowns there, with their residual in [`Assembly::res`]; the caller commits them.
//! Within an iteration `Assembly::res` may hold the increment: where the free nodes are
//! consecutive, the increment is solved in place in their entries (no gather into
//! [`Assembly::rhs`]); the next assembly overwrites it, and a successful `solve` returns only after
//! one (after an error `res` may hold an increment: the caller rolls the step back).
//! Everything it needs comes in as arguments: the model, the step's inputs, the settings and
//! the solver storage.
//!
//! docs/theory.md section 6: the update (6.2), the convergence test (6.5) on the residual
//! measure (6.3)-(6.4) that the assembly returns and on the relative increment, back-tracking
//! (6.6), and the reuse of the tangent.

use crate::assembly::{Assembly, ResidualSize, StepInputs};
use crate::linsolve::LinearSolveError;
use crate::math::{rot, Mat3, Vec3};
use crate::model::BeamModel;
use crate::scheme::Scheme;
use crate::state::NodeState;
use std::fmt;
use std::time::Instant;

/// A Newton increment this small relative to the unknowns, with a residual that stopped
/// decreasing, is round-off: the step is converged.
const ROUNDOFF_INCREMENT: f64 = 1e-12;

/// Newton checks an iterate with a residual-only assembly first when the quadratic model
/// predicts a residual below this multiple of the tolerance.
const PREDICTED_CONVERGENCE_MARGIN: f64 = 100.0;

/// A kept (not freshly factorised) tangent is refreshed at an iterate whose residual did not
/// drop below this fraction of the last one (docs/theory.md (6.5c)).
pub const REFRESH_CONTRACTION: f64 = 0.5;

/// A kept tangent that reduced the unfloored residual to at most this fraction and then no
/// longer halves it has reached round-off (docs/theory.md (6.5b)).
const KEPT_ROUNDOFF_CONTRACTION: f64 = 0.25;

/// An iterate reached through a kept tangent counts as converged only when its residual is
/// below this fraction of the tolerance (docs/theory.md (6.5b)).
pub const KEPT_TANGENT_TOLERANCE: f64 = 1e-2;

/// A factorisation kept from an earlier step serves a step of the same scheme whose length is
/// within this relative change of the one it was made for (docs/theory.md (6.5e)).
pub const ACROSS_STEP_RATIO: f64 = 0.2;

/// ... and whose kept-tangent increments contracted by at most this in the last step (6.5e).
pub const ACROSS_CONTRACTION: f64 = 0.3;

/// An iterate of a step that started from an inherited factorisation counts as converged (the
/// tightened clause of (6.5b)) only below this fraction of the tolerance (docs/theory.md (6.5e)).
/// 1e-5 until the twelfth round of issue 13: at the default tolerance 1e-8 that stop lies at the
/// residual's round-off (1e-13), where a problem and its rotated copy took 7 and 8 iterations
/// for one inherited step (`tests/objectivity.rs`); at 1e-4 S2's energy drifts as before
/// (2.5e-11 / 1.0e-11 under `AcrossSteps` at h = 0.1 / 0.01, 6.2e-11 / 2.6e-11 under `PerStep`).
pub const KEPT_ACROSS_TOLERANCE: f64 = 1e-4;

/// A step that takes its first increment with the factorisation of the last step (`PerStep`,
/// docs/theory.md (6.5f)) goes back to its start when that increment leaves a residual above
/// this multiple of the start's (both on the start's scales (6.3)).
pub const FROM_KEPT_GROWTH: f64 = 2.0;

/// A step from a fresh tangent that converged with that one factorisation but took this many
/// increments or more (its exact first one and at least two kept ones) is *slow*: the next step
/// takes its first increment with that factorisation (`PerStep`, docs/theory.md (6.5f)). So does
/// the step after one that started so and converged within this many increments.
pub const SLOW_INCREMENTS: usize = 3;

/// ... provided that step's first increment left a residual (6.4) above this: one that the last
/// step's factorisation brings this close to the root is nearly linear, and a fresh tangent at
/// its start converges in one or two increments (docs/theory.md (6.5f)).
pub const KEPT_LANDING_RESIDUAL: f64 = 1e-4;

/// A kept factorisation follows the frame of a node (docs/theory.md (6.5h)) where the step's
/// Courant number c h / l of the fastest translational wave over the node spacing exceeds this:
/// there the stiffness, which turns with the node, dominates the node's translational block;
/// below it the inertia does, whose coupling between neighbouring nodes (the consistent mass)
/// does not turn (S2 at h = 0.01, Courant number 0.6: one residual-only iteration more in its
/// inherited steps when its nodes' turns are followed; at 0.05 and 0.1, 3 and 6: fewer).
pub const FOLLOW_COURANT: f64 = 1.0;

/// Steps whose lengths differ by at most this fraction count as equal: a `PerStep` step inherits
/// the factorisation of the last step only if it is as long (docs/theory.md (6.5g); the tangent
/// carries the scheme's 1/h terms, and a host's communication steps differ in the last bits).
pub const INHERIT_EQUAL_LENGTH: f64 = 1e-9;

/// A `PerStep` step that may inherit the last step's factorisation keeps it only if its start's
/// residual (6.4) is at most this: nearly linear, and well predicted (S1 at h = 0.0125 starts at
/// 1e-3 to 9e-3, S2 at h = 0.01 mostly below 2e-2); a start farther from the root (S3's steps,
/// 0.13 to 0.8) takes only its first increment with it and refreshes the tangent where that
/// lands, as after a slow step (docs/theory.md (6.5g)). 2e-2 in the eleventh round; 5e-2 since
/// the factorisation follows the nodes' frames (6.5h), for the error-controlled runs, whose steps
/// are longer than the fixed steps of equal error and start farther from the root (S6 at
/// tolerance 1e-5: 1.52 times the best fixed step's work at 2e-2, 1.26 at 5e-2).
pub const INHERIT_START_RESIDUAL: f64 = 5e-2;

/// ... and the last step's kept increments contracted by at most this (none: a step that
/// converged on the increments of its own tangent): at a slower contraction an inherited
/// step needs more residual-only iterations to reach [`KEPT_ACROSS_TOLERANCE`] than a
/// refresh costs (docs/theory.md (6.5g)).
pub const INHERIT_CONTRACTION: f64 = 0.1;

/// How the next step of a `PerStep` run starts, decided at the end of a solve from how it
/// converged ([`next_start`], docs/theory.md (6.5f), (6.5g)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum NextStart {
    /// From a fresh tangent at its start.
    #[default]
    Fresh,
    /// Its first increment with the factorisation this solve ended with, the tangent refreshed
    /// where that increment lands (6.5f).
    FirstIncrement,
    /// From the factorisation this solve ended with, kept while it contracts, if the step is
    /// as long ([`INHERIT_EQUAL_LENGTH`]) and starts within [`INHERIT_START_RESIDUAL`] of the
    /// root; otherwise as [`Self::FirstIncrement`] (6.5g).
    Inherit,
}

/// When Newton assembles and factorises a fresh tangent (docs/theory.md (6.2), (6.5b)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum TangentUpdate {
    /// Exact Newton: a fresh tangent at every iterate.
    EveryIteration,
    /// Modified Newton: the tangent of the step's first iterate (the predictor) is kept for the
    /// step's iterations while the residual contracts by at least [`REFRESH_CONTRACTION`]
    /// per iteration, and refreshed at the iterate where it does not; an iterate reached with a
    /// kept tangent is accepted only below a tightened tolerance (6.5b). A step starts from a
    /// fresh tangent, except after a *rough* step (6.5f): one whose first increment had to be
    /// refreshed and whose tangent refreshed there served the rest of the step; after a *slow*
    /// one, which converged with its first tangent alone but in [`SLOW_INCREMENTS`] or more; and
    /// after a step that started so and converged quickly but not from near the root. The
    /// next step then takes its first increment with that factorisation and refreshes the
    /// tangent where it lands, so that its later iterates, and the one accepted, come from its
    /// own tangent as in any other step. After a step whose kept increments contracted by at
    /// most [`INHERIT_CONTRACTION`], the next step of the same length *inherits* the
    /// factorisation if it starts within [`INHERIT_START_RESIDUAL`] of the root: it keeps it
    /// while it contracts, as [`AcrossSteps`](Self::AcrossSteps) does (6.5g). A factorisation
    /// made for an earlier step is turned with the nodes' frames where the step does not resolve
    /// the translational waves (6.5h). The snapshot carries the factorisation either way. This
    /// is the default; `AcrossSteps` inherits wherever the last step contracted by 0.3, which
    /// pays on smooth runs and loses elsewhere (docs/benchmarks.md).
    #[default]
    PerStep,
    /// As `PerStep`, and the factorisation is also kept from step to step (6.5e): a step of the
    /// same scheme, of a length within [`ACROSS_STEP_RATIO`] of the one it was made for, after
    /// a step whose kept increments contracted by at most [`ACROSS_CONTRACTION`], starts from
    /// it (its first iterate a residual-only one) and is accepted below
    /// [`KEPT_ACROSS_TOLERANCE`] of the tolerance (which keeps S2's energy at exact Newton's
    /// level; at that depth the acceptance of an iterate meets the residual's round-off, so the
    /// iteration counts of a rotated problem can differ by one). The snapshot carries the kept
    /// factorisation, so a restored state continues bit for bit.
    AcrossSteps,
}

/// The controls of Newton's method (from `SolverSettings`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewtonSettings {
    /// Relative residual tolerance.
    pub tolerance: f64,
    /// Tolerance on the relative increment (infinite: off).
    pub increment_tolerance: f64,
    /// Iterations before the step counts as failed.
    pub max_iterations: usize,
    /// When the tangent is assembled and factorised (see [`TangentUpdate`]).
    pub tangent: TangentUpdate,
    /// Give up (with [`NewtonError::TimeLimit`]) once this instant has passed, checked before
    /// every iteration.
    pub deadline: Option<Instant>,
}

/// A converged Newton solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NewtonReport {
    /// Iterations (linear solves) taken.
    pub iterations: usize,
    /// Tangents factorised (equal to `iterations` for exact Newton).
    pub factorisations: usize,
}

/// Why Newton failed.
#[derive(Clone, Debug, PartialEq)]
pub enum NewtonError {
    /// The tolerance was not reached within the iteration limit.
    NoConvergence { iterations: usize, residual: f64 },
    /// The residual became NaN or infinite (and back-tracking did not help).
    NonFinite { iterations: usize },
    /// The tangent could not be factorised or solved.
    LinearSolve(LinearSolveError),
    /// The deadline passed before convergence.
    TimeLimit { iterations: usize },
}

impl fmt::Display for NewtonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NewtonError::NoConvergence { iterations, residual } => {
                write!(f, "Newton did not converge: relative residual {residual:.3e} after {iterations} iterations")
            }
            NewtonError::NonFinite { iterations } => write!(f, "the residual became NaN or infinite (iteration {iterations})"),
            NewtonError::LinearSolve(e) => write!(f, "linear solve failed: {e}"),
            NewtonError::TimeLimit { iterations } => write!(f, "the time limit passed after {iterations} Newton iterations"),
        }
    }
}

impl std::error::Error for NewtonError {}

/// Newton's scratch vectors.
#[derive(Clone, Debug)]
pub struct NewtonMemory {
    u_prev: Vec<f64>,
    u_full: Vec<f64>,
    /// The start of the step (the predictor), for the exact-Newton retry of a modified Newton
    /// that failed.
    u_start: Vec<f64>,
    /// Tangents factorised by the running solve (both attempts).
    factorisations: usize,
    /// The largest contraction e_k / e_(k-1) of a kept-tangent increment in the last solve
    /// (0 without one): whether the next step may inherit the factorisation (6.5e).
    pub contraction: f64,
    /// How the next step starts ([`next_start`]): under `PerStep` a step of the same scheme
    /// takes its first increment with the solver's factorisation after a rough or slow step, or a
    /// quick kept start (about the same length, (6.5f)), or inherits it after a step whose kept
    /// increments contracted well (the same length, (6.5g)).
    pub next: NextStart,
    /// The largest rotation by which the last converged solve turns a node
    /// ([`largest_rotation`]): for the step's rotation limit.
    pub turned: f64,
    /// Per node, how its frame turned since the start of the step the solver's factorisation
    /// was made for, R(q) R(q_f)^T ([`follow_frames`], docs/theory.md (6.5h)): the running
    /// solve's increments from that factorisation are turned with the nodes.
    turn: Vec<Mat3>,
}

impl NewtonMemory {
    /// Scratch for `n` unknowns.
    pub fn new(n: usize) -> Self {
        NewtonMemory {
            u_prev: vec![0.0; n],
            u_full: vec![0.0; n],
            u_start: vec![0.0; n],
            factorisations: 0,
            contraction: 0.0,
            next: NextStart::Fresh,
            turned: 0.0,
            turn: vec![Mat3::identity(); n / 6],
        }
    }
}

/// Solves the step `step` from the unknowns in `asm.u`.
///
/// A modified Newton (a kept tangent, [`TangentUpdate`]) that fails to converge or meets a
/// non-finite residual is retried once from the same start with exact Newton, so that a step
/// is cut (halved by the caller) only where exact Newton fails too (docs/theory.md (6.5d)); the
/// report then counts the iterations and factorisations of both.
pub fn solve(
    model: &BeamModel,
    step: &StepInputs,
    settings: &NewtonSettings,
    asm: &mut Assembly,
    memory: &mut NewtonMemory,
) -> Result<NewtonReport, NewtonError> {
    memory.factorisations = 0;
    let next = std::mem::take(&mut memory.next);
    if settings.tangent == TangentUpdate::EveryIteration {
        return solve_with(model, step, settings, asm, memory);
    }
    memory.u_start.copy_from_slice(&asm.u);
    let per_step = settings.tangent == TangentUpdate::PerStep && !step.scheme.is_static();
    let key = (step.scheme, step.h);
    let kept = per_step && made_for(asm.factored_for, key, ACROSS_STEP_RATIO);
    let inherit = kept && next == NextStart::Inherit && made_for(asm.factored_for, key, INHERIT_EQUAL_LENGTH);
    let start = Start { from_kept: kept && next != NextStart::Fresh && !inherit, inherit };
    match solve_with_start(model, step, settings, asm, memory, start) {
        Err(NewtonError::NoConvergence { iterations: first, .. } | NewtonError::NonFinite { iterations: first }) => {
            asm.u.copy_from_slice(&memory.u_start);
            let exact = NewtonSettings { tangent: TangentUpdate::EveryIteration, ..*settings };
            let add = |n: usize| n + first;
            match solve_with(model, step, &exact, asm, memory) {
                Ok(r) => Ok(NewtonReport { iterations: add(r.iterations), factorisations: r.factorisations }),
                Err(NewtonError::NoConvergence { iterations, residual }) => {
                    Err(NewtonError::NoConvergence { iterations: add(iterations), residual })
                }
                Err(NewtonError::NonFinite { iterations }) => Err(NewtonError::NonFinite { iterations: add(iterations) }),
                Err(NewtonError::TimeLimit { iterations }) => Err(NewtonError::TimeLimit { iterations: add(iterations) }),
                Err(e) => Err(e),
            }
        }
        other => other,
    }
}

fn solve_with(
    model: &BeamModel,
    step: &StepInputs,
    settings: &NewtonSettings,
    asm: &mut Assembly,
    memory: &mut NewtonMemory,
) -> Result<NewtonReport, NewtonError> {
    solve_with_start(model, step, settings, asm, memory, Start::default())
}

/// How a step starts besides from a fresh tangent ([`solve_with_start`]).
#[derive(Clone, Copy, Debug, Default)]
struct Start {
    /// The first increment is solved with the solver's factorisation (made for a step like this
    /// one: [`made_for`] within [`ACROSS_STEP_RATIO`]) and the tangent is refreshed at the iterate it reaches, unless that
    /// iterate's residual exceeds [`FROM_KEPT_GROWTH`] times the start's: then the step starts
    /// again from the start with a fresh tangent (6.5f).
    from_kept: bool,
    /// The step inherits the solver's factorisation (made for a step of the same scheme and
    /// length, [`made_for`] within [`INHERIT_EQUAL_LENGTH`]): its first iterate is a residual-only one, the factorisation is kept
    /// while it contracts, and an iterate reached with it is accepted below
    /// [`KEPT_ACROSS_TOLERANCE`] of the tolerance (6.5g), as under `AcrossSteps` (6.5e).
    inherit: bool,
}

/// [`solve_with`] from the start `start`.
fn solve_with_start(
    model: &BeamModel,
    step: &StepInputs,
    settings: &NewtonSettings,
    asm: &mut Assembly,
    memory: &mut NewtonMemory,
    start: Start,
) -> Result<NewtonReport, NewtonError> {
    let mut from_kept = start.from_kept;
    let tol = settings.tolerance;
    let mut iterations = 0;
    let mut err_prev = f64::INFINITY;
    let inc_tol = settings.increment_tolerance;
    let mut inc_err = f64::INFINITY;
    let reuse = settings.tangent != TangentUpdate::EveryIteration;
    let step_key = (step.scheme, step.h);
    let free = free_range(&asm.dof, asm.ndof);
    // Across steps: the factorisation in the solver serves this step (6.5e)?
    let inherited = start.inherit
        || (settings.tangent == TangentUpdate::AcrossSteps && inherits(asm.factored_for, step_key, memory.contraction));
    let mut need_tangent = !(from_kept || inherited);
    // a factorisation made for an earlier step serves this one turned with the nodes (6.5h)
    let mut turning = !need_tangent && follow_frames(asm, step.nodes, step.h, &mut memory.turn);
    let mut contraction = 0.0f64;
    let kappa = std::cell::Cell::new(if need_tangent || from_kept { KEPT_TANGENT_TOLERANCE } else { KEPT_ACROSS_TOLERANCE });
    // (6.5f): whether the first increment had to be refreshed, the residual of the start on its
    // own scales, the residual measure (6.4) where a kept first increment landed, and the solves
    // of a first increment given up
    let mut rough = false;
    let mut start_size = ResidualSize::default();
    let mut landing_err = 0.0;
    let mut given_up = 0;
    let mut kept_first = from_kept;
    // residual errors of the two previous iterates (quadratic convergence model)
    let mut err_prev2 = f64::INFINITY;
    // An iterate that only the round-off floor brings under the tolerance must also show it
    // is converged by its last increment (docs/theory.md (6.5)): a very stiff section
    // (EA / EI ~ 1e12 and more) has a floor eps C_N |Gamma| above the whole bending residual,
    // and without this the predictor itself would pass (0 iterations, a frozen beam).
    let floor_tol = tol.sqrt();
    // the unfloored error of the last iterate (whether Newton still reduces it)
    let mut unfloored_prev = f64::INFINITY;
    // whether the last increment was solved with the tangent of the iterate it started from
    // (exact Newton); a reused tangent converges linearly, so its slow contraction is no sign
    // of round-off
    let mut exact_increment = false;
    // and of the one before it (whether a kept tangent contracted before the last iterate)
    let mut unfloored_prev2 = f64::INFINITY;
    let converged =
        |err: f64, unfloored: f64, err_prev: f64, inc_err: f64, unfloored_prev: [f64; 2], iterations: usize, exact: bool| {
            let [unfloored_prev, unfloored_prev2] = unfloored_prev;
            // Converged: residual within tolerance (and the increment, if asked), or Newton has
            // stalled at round-off: the residual no longer halves while the increment is below
            // 1e-12 of the unknowns (stiff sections, EA ~ 1e7, leave residuals of eps EA |Gamma|
            // that a tighter tolerance cannot see through).
            let stalled = inc_err <= ROUNDOFF_INCREMENT && err > 0.5 * err_prev;
            let residual_ok = if iterations > 0 && !exact {
                // An iterate from a kept tangent converges linearly: it must pass the tightened
                // tolerance kappa tol that exact Newton's quadratic step overshoots, or have reached
                // round-off, where a kept tangent that contracted well (by 4 at least) suddenly no
                // longer halves the unfloored error (docs/theory.md (6.5b)).
                let tight = kappa.get() * tol;
                let at_roundoff = iterations >= 2
                    && unfloored > 0.5 * unfloored_prev
                    && unfloored_prev <= KEPT_ROUNDOFF_CONTRACTION * unfloored_prev2;
                (err <= tight && unfloored <= tight) || (err <= tol && at_roundoff)
            } else {
                // (or, after two iterations, the unfloored error no longer halves: a residual made
                // of round-off alone, e.g. an unloaded curved beam)
                let at_roundoff = iterations >= 2 && exact && unfloored > 0.5 * unfloored_prev;
                // A step that inherited its factorisation and refreshed the tangent on the way is
                // held to its tightened tolerance to the end: the refresh comes where the kept
                // contraction ran out, far from the root, and the exact increment's iterate
                // lies near tol, not far below it (docs/theory.md (6.5h); S2 at h = 0.1 under
                // `AcrossSteps`: energy drift 2.9e-9 without this, 2.5e-11 with it).
                let held = kappa.get() < KEPT_TANGENT_TOLERANCE && iterations > 0 && !at_roundoff;
                err <= tol && (unfloored <= tol || inc_err <= floor_tol || at_roundoff) && (!held || err <= kappa.get() * tol)
            };
            err == 0.0 || (residual_ok && (inc_tol.is_infinite() || inc_err <= inc_tol)) || stalled
        };
    loop {
        // An exact-Newton iterate that the quadratic model e_k = C e_{k-1}^2 (C from the last
        // two residuals) expects to be converged is first checked by a residual-only
        // assembly: the tangent of the last iterate of a step is never used. A wrong guess
        // costs one residual-only assembly (a fraction of a tangent assembly).
        // (Not with tangent reuse: there an iterate is assembled without tangent anyway, and
        // one that asks for a fresh tangent was just found unconverged.)
        let check_first = !reuse && need_tangent && iterations > 0 && {
            let c = if err_prev2.is_finite() && err_prev2 > 0.0 { err_prev / (err_prev2 * err_prev2) } else { 1.0 };
            c * err_prev * err_prev <= PREDICTED_CONVERGENCE_MARGIN * tol || inc_err <= ROUNDOFF_INCREMENT
        };
        if check_first {
            let err = asm.assemble(model, step, false);
            if err.is_finite()
                && converged(
                    err,
                    asm.unfloored_error,
                    err_prev,
                    inc_err,
                    [unfloored_prev, unfloored_prev2],
                    iterations,
                    exact_increment,
                )
            {
                break;
            }
        }
        // the iterate the kept factorisation's first increment reached: the refresh (6.5f)
        let landing = from_kept && iterations == 1;
        need_tangent |= landing;
        let mut err = asm.assemble(model, step, need_tangent);
        if iterations == 0 {
            start_size = asm.residual_size;
            if start.inherit && given_up == 0 && (err > INHERIT_START_RESIDUAL || err.is_nan()) {
                // a start this far from the root takes only its first increment with the
                // inherited factorisation and refreshes the tangent where it lands (6.5g)
                from_kept = true;
                kept_first = true;
                kappa.set(KEPT_TANGENT_TOLERANCE);
            }
        } else if landing {
            from_kept = false;
            landing_err = err;
            let grown = asm.residual_size.on_scales_of(&start_size) > FROM_KEPT_GROWTH * start_size.on_scales_of(&start_size);
            if !err.is_finite() || grown {
                // back to the start, which then takes a fresh tangent
                asm.u.copy_from_slice(&memory.u_prev);
                given_up += 1;
                kept_first = false;
                (iterations, err_prev, err_prev2, inc_err) = (0, f64::INFINITY, f64::INFINITY, f64::INFINITY);
                (unfloored_prev, unfloored_prev2, exact_increment) = (f64::INFINITY, f64::INFINITY, false);
                continue;
            }
            rough = kept_tangent_too_slow(err, err_prev, kappa.get() * tol, settings.max_iterations - iterations);
        }
        if need_tangent {
            // the assembled tangent replaces the factors once factorised below
            asm.factored_for = None;
        }
        if !err.is_finite() {
            if iterations > 0 && err_prev.is_finite() {
                // back-track towards the previous iterate
                if backtrack(model, step, asm, memory, err_prev).is_some() {
                    need_tangent = true;
                    continue;
                }
            }
            return Err(NewtonError::NonFinite { iterations });
        }
        if converged(err, asm.unfloored_error, err_prev, inc_err, [unfloored_prev, unfloored_prev2], iterations, exact_increment)
        {
            break;
        }
        if iterations >= settings.max_iterations {
            return Err(NewtonError::NoConvergence { iterations, residual: err });
        }
        if settings.deadline.is_some_and(|d| Instant::now() >= d) {
            return Err(NewtonError::TimeLimit { iterations });
        }
        if iterations > 0 && !need_tangent && !exact_increment {
            contraction = contraction.max(err / err_prev);
        }
        if iterations > 0
            && !need_tangent
            && kept_tangent_too_slow(err, err_prev, kappa.get() * tol, settings.max_iterations - iterations)
        {
            // a kept tangent that contracts slowly: refresh it at this iterate (6.5c)
            need_tangent = true;
            rough |= iterations == 1;
            continue;
        }
        if iterations > 0 && need_tangent && err > 2.0 * err_prev && !landing {
            // the residual grew under an exact tangent: back-track along the increment (not
            // where the kept factorisation's increment of (6.5f) landed: its growth was just
            // checked on the start's scales)
            if let Some(e) = backtrack(model, step, asm, memory, err_prev) {
                err = e;
            }
        }
        err_prev2 = err_prev;
        err_prev = err;
        unfloored_prev2 = unfloored_prev;
        unfloored_prev = asm.unfloored_error;
        exact_increment = need_tangent;
        if need_tangent {
            asm.solver.factor().map_err(NewtonError::LinearSolve)?;
            asm.factored_for = Some(step_key);
            for (f, n) in asm.factored_frames.iter_mut().zip(step.nodes) {
                *f = n.q;
            }
            turning = false;
            memory.factorisations += 1;
        }
        need_tangent = !reuse;
        // the increment from a factorisation made in frames the nodes have turned from: the
        // forces pulled back by each node's turn, the velocities turned forward (6.5h)
        if turning {
            turn_forces_back(&asm.dof, &memory.turn, &mut asm.res);
        }
        // the increment: solved in place in the residual where the free nodes' entries are
        // the solver's unknowns in order (the residual is not read again before the next
        // assembly), else gathered into `rhs`
        let x = match free {
            Some((a, b)) => {
                asm.solver.solve_in_place(&mut asm.res[a..b]).map_err(NewtonError::LinearSolve)?;
                &mut asm.res[a..b]
            }
            None => {
                for (i, d) in asm.dof.iter().enumerate() {
                    if let Some(d) = d {
                        asm.rhs[*d..*d + 6].copy_from_slice(&asm.res[6 * i..6 * i + 6]);
                    }
                }
                asm.solver.solve_in_place(&mut asm.rhs).map_err(NewtonError::LinearSolve)?;
                &mut asm.rhs[..]
            }
        };
        if turning {
            turn_velocities_forward(&asm.dof, &memory.turn, x);
        }
        memory.u_prev.copy_from_slice(&asm.u);
        inc_err = apply_increment(&asm.dof, x, &mut asm.u);
        iterations += 1;
    }
    memory.contraction = contraction;
    let c = Convergence { iterations, factorisations: memory.factorisations, contraction, landing_err };
    let per_step = settings.tangent == TangentUpdate::PerStep;
    memory.turned = largest_rotation(&asm.u, step.h);
    memory.next = next_start(per_step, kept_first, rough, c);
    Ok(NewtonReport { iterations: iterations + given_up, factorisations: memory.factorisations })
}

/// How a converged solve went, for [`hands_on`].
#[derive(Clone, Copy, Debug)]
struct Convergence {
    /// Increments (after a first increment given up: from the fresh start).
    iterations: usize,
    factorisations: usize,
    /// The largest contraction of a kept-tangent increment.
    contraction: f64,
    /// The residual measure (6.4) where a first increment from the kept factorisation landed.
    landing_err: f64,
}

/// Whether the next step takes its first increment with the factorisation a solve ended with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum HandOn {
    No,
    /// A rough step whose refreshed tangent served.
    Rough,
    /// A slow step, or a quick one from a kept factorisation.
    Slow,
}

/// Whether the next step takes its first increment with the factorisation this solve ended with
/// (`PerStep`, docs/theory.md (6.5f)). `kept_first`: this step did so itself (and refreshed the
/// tangent where that increment landed); `rough`: its first increment had to be refreshed (for a
/// kept first increment: would have been).
/// - a step from a fresh tangent hands on when it was rough and the tangent refreshed at iterate 1
///   served (two factorisations), or when it was slow: the one tangent served, but only after
///   [`SLOW_INCREMENTS`] increments or more, its kept ones contracting by at most
///   [`ACROSS_CONTRACTION`] (slower contraction: a strongly nonlinear step, whose factorisation
///   says little about the next);
/// - a step from a kept factorisation hands on when the tangent refreshed where it landed served,
///   and it was rough or converged within [`SLOW_INCREMENTS`] increments, its first one leaving
///   a residual above [`KEPT_LANDING_RESIDUAL`] (quick).
fn hands_on(kept_first: bool, rough: bool, c: Convergence) -> HandOn {
    let served = c.factorisations == if kept_first { 1 } else { 2 };
    let slow = if kept_first {
        c.factorisations == 1 && c.iterations <= SLOW_INCREMENTS && c.landing_err > KEPT_LANDING_RESIDUAL
    } else {
        c.factorisations == 1 && c.iterations >= SLOW_INCREMENTS && c.contraction <= ACROSS_CONTRACTION
    };
    if rough && served {
        HandOn::Rough
    } else if slow {
        HandOn::Slow
    } else {
        HandOn::No
    }
}

/// How the step after a solve that converged as `c` starts (docs/theory.md (6.5f), (6.5g)):
/// after a rough step whose refreshed tangent served ([`hands_on`]) it takes its first increment
/// with this solve's factorisation; otherwise, under `PerStep` (`per_step`), it inherits that
/// factorisation if the kept increments contracted by at most [`INHERIT_CONTRACTION`] (none: 0,
/// a step that converged on the increments of its own tangent): its factorisation, turned with
/// the nodes (6.5h), serves the next step as it served this one (a next step that starts far
/// from the root, or is not as long, takes only its first increment with it, as after a slow
/// step). Else a slow or quick step hands its factorisation on to the next step's first
/// increment; a rough step whose refreshed tangent did not serve either (it refactorised again)
/// leaves the next step to start fresh.
fn next_start(per_step: bool, kept_first: bool, rough: bool, c: Convergence) -> NextStart {
    match hands_on(kept_first, rough, c) {
        HandOn::Rough => NextStart::FirstIncrement,
        // a rough step whose refreshed tangent did not serve either: refactorised again
        HandOn::No if rough => NextStart::Fresh,
        _ if per_step && c.contraction <= INHERIT_CONTRACTION => NextStart::Inherit,
        HandOn::Slow => NextStart::FirstIncrement,
        HandOn::No => NextStart::Fresh,
    }
}

/// The largest rotation |Ω̄_i| h by which the step of length `h` with the unknowns `u` (six per
/// node, the mean angular velocity last) turns a node.
fn largest_rotation(u: &[f64], h: f64) -> f64 {
    u.chunks_exact(6).map(|n| Vec3::from_row_slice(&n[3..6]).norm() * h).fold(0.0, f64::max)
}

/// How each free node's frame turned since the start of the step the solver's factorisation was
/// made for: `turn[i] = R(q_i) R(q_f,i)^T` with `q_f` the frames in
/// [`Assembly::factored_frames`], for the nodes where a step of length `h` does not resolve the
/// fastest translational wave across a node spacing (`h^2` times [`Assembly::wave_rates`] above
/// [`FOLLOW_COURANT`] squared); the identity for the others and where the frame is the same.
/// Returns whether any free node turns (docs/theory.md (6.5h)).
fn follow_frames(asm: &Assembly, nodes: &[NodeState], h: f64, turn: &mut [Mat3]) -> bool {
    let mut turning = false;
    let nodes = nodes.iter().zip(&asm.factored_frames).zip(&asm.wave_rates);
    for ((d, ((n, f), rate)), t) in asm.dof.iter().zip(nodes).zip(turn.iter_mut()) {
        *t = if d.is_some() && n.q != *f && h * h * rate > FOLLOW_COURANT * FOLLOW_COURANT {
            turning = true;
            rot(&(n.q * f.conjugate()))
        } else {
            Mat3::identity()
        };
    }
    turning
}

/// `f_i <- Q_i^T f_i` for the force residual of every free node (`res`: six entries per node,
/// the force first).
fn turn_forces_back(dof: &[Option<usize>], turn: &[Mat3], res: &mut [f64]) {
    for ((d, q), r) in dof.iter().zip(turn).zip(res.chunks_exact_mut(6)) {
        if d.is_some() {
            let f = q.tr_mul(&Vec3::new(r[0], r[1], r[2]));
            r[..3].copy_from_slice(f.as_slice());
        }
    }
}

/// `v_i <- Q_i v_i` for the velocity increment of every free node (`x`: the solver's unknowns,
/// node `i`'s from its first dof on, the velocity first).
fn turn_velocities_forward(dof: &[Option<usize>], turn: &[Mat3], x: &mut [f64]) {
    for (d, q) in dof.iter().zip(turn) {
        if let Some(d) = *d {
            let v = q * Vec3::new(x[d], x[d + 1], x[d + 2]);
            x[d..d + 3].copy_from_slice(v.as_slice());
        }
    }
}

/// Whether a step `(scheme, h)` starts from the factorisation kept from an earlier one, made
/// for `factored` and whose kept increments contracted by at most `contraction` in the last
/// step (docs/theory.md (6.5e)).
fn inherits(factored: Option<(Scheme, f64)>, step: (Scheme, f64), contraction: f64) -> bool {
    made_for(factored, step, ACROSS_STEP_RATIO) && contraction <= ACROSS_CONTRACTION
}

/// Whether the solver's factorisation, made for `factored`, is one for a step `(scheme, h)`:
/// the same scheme and a length within `ratio` of it. A step after a rough or slow one takes
/// its first increment with it within [`ACROSS_STEP_RATIO`] (6.5f), as `AcrossSteps` inherits it
/// (6.5e); a `PerStep` step inherits it within [`INHERIT_EQUAL_LENGTH`] (6.5g).
fn made_for(factored: Option<(Scheme, f64)>, (scheme, h): (Scheme, f64), ratio: f64) -> bool {
    factored.is_some_and(|(s, hf)| s == scheme && (h / hf - 1.0).abs() <= ratio)
}

/// Whether a kept tangent must be refreshed at an iterate with residual `err` after one with
/// `err_prev` (docs/theory.md (6.5c)): it contracted by less than [`REFRESH_CONTRACTION`], or at
/// its contraction it would not reach the tightened tolerance `target` within the `left`
/// iterations of the step.
fn kept_tangent_too_slow(err: f64, err_prev: f64, target: f64, left: usize) -> bool {
    let theta = err / err_prev;
    if theta.is_nan() || theta > REFRESH_CONTRACTION {
        return true;
    }
    // iterations still needed at this contraction (theta > 0 here: err > 0 is unconverged)
    let needed = ((target / err).ln() / theta.ln()).ceil();
    needed > left as f64
}

/// The range `(start, end)` of the per-node vectors ([`Assembly::res`]) that holds the
/// `ndof` free dofs in the solver's order, if there is one (the free nodes consecutive).
fn free_range(dof: &[Option<usize>], ndof: usize) -> Option<(usize, usize)> {
    let first = dof.iter().position(Option::is_some)?;
    let consecutive = dof.iter().enumerate().all(|(i, d)| match d {
        Some(d) => *d + 6 * first == 6 * i,
        None => 6 * i < 6 * first || 6 * i >= 6 * first + ndof,
    });
    consecutive.then_some((6 * first, 6 * first + ndof))
}

/// `U -= ΔU` over the free nodes (`x[d..d + 6]` the increment of the node with first dof
/// `d`); returns the increment measure: the largest |ΔU| over the largest |U| (before the
/// update) of the same kind (velocities, angular velocities).
fn apply_increment(dof: &[Option<usize>], x: &[f64], u: &mut [f64]) -> f64 {
    let (mut du, mut uu) = ([0.0f64; 2], [0.0f64; 2]);
    for (d, u) in dof.iter().zip(u.chunks_exact_mut(6)) {
        let Some(d) = *d else { continue };
        let x: &[f64; 6] = x[d..d + 6].try_into().expect("six dofs per node");
        for k in 0..2 {
            let (a, b) = (3 * k, 3 * k + 3);
            du[k] = du[k].max(Vec3::new(x[a], x[a + 1], x[a + 2]).norm());
            uu[k] = uu[k].max(Vec3::new(u[a], u[a + 1], u[a + 2]).norm());
            for (u, x) in u[a..b].iter_mut().zip(&x[a..b]) {
                *u -= x;
            }
        }
    }
    (0..2).map(|k| if du[k] == 0.0 { 0.0 } else { du[k] / uu[k] }).fold(0.0, f64::max)
}

/// Halves the last Newton increment up to four times until the residual drops below
/// `err_ref`; leaves the last tried iterate assembled. Returns its residual if it improved.
fn backtrack(model: &BeamModel, step: &StepInputs, asm: &mut Assembly, memory: &mut NewtonMemory, err_ref: f64) -> Option<f64> {
    memory.u_full.copy_from_slice(&asm.u);
    let mut alpha = 1.0;
    for _ in 0..4 {
        alpha *= 0.5;
        for k in 0..asm.u.len() {
            asm.u[k] = memory.u_prev[k] + alpha * (memory.u_full[k] - memory.u_prev[k]);
        }
        let err = asm.assemble(model, step, false);
        if err.is_finite() && err < err_ref {
            return Some(err);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn free_range_only_for_consecutive_free_nodes() {
        // a clamped root, a clamped tip, both: the free dofs are one range of the node vectors
        assert_eq!(free_range(&[None, Some(0), Some(6)], 12), Some((6, 18)));
        assert_eq!(free_range(&[Some(0), Some(6), None], 12), Some((0, 12)));
        assert_eq!(free_range(&[None, Some(0), Some(6), None], 12), Some((6, 18)));
        // a support between free nodes, no free node
        assert_eq!(free_range(&[Some(0), None, Some(6)], 12), None);
        assert_eq!(free_range(&[None, None], 0), None);
    }

    #[test]
    fn which_steps_hand_their_factorisation_on() {
        let c = |iterations, factorisations, contraction, landing_err| Convergence {
            iterations,
            factorisations,
            contraction,
            landing_err,
        };
        // from a fresh tangent: rough and served (two factorisations), or slow (one, three
        // increments or more, kept increments contracting by at most 0.3)
        use HandOn::{No, Rough, Slow};
        assert_eq!(hands_on(false, true, c(6, 2, 0.1, 0.0)), Rough);
        assert_eq!(hands_on(false, true, c(8, 3, 0.1, 0.0)), No);
        assert_eq!(hands_on(false, false, c(3, 1, 0.3, 0.0)), Slow);
        assert_eq!(hands_on(false, false, c(2, 1, 0.01, 0.0)), No);
        assert_eq!(hands_on(false, false, c(12, 1, 0.45, 0.0)), No);
        // from the kept factorisation: the one refresh where it landed, rough or quick from a
        // landing far from the root
        assert_eq!(hands_on(true, true, c(7, 1, 0.1, 0.3)), Rough);
        assert_eq!(hands_on(true, false, c(3, 1, 0.0, 1e-2)), Slow);
        assert_eq!(hands_on(true, false, c(2, 1, 0.0, 2e-6)), No);
        assert_eq!(hands_on(true, false, c(4, 1, 0.1, 1e-2)), No);
        assert_eq!(hands_on(true, true, c(5, 2, 0.1, 0.3)), No);
    }

    #[test]
    fn which_steps_the_next_one_inherits() {
        let c =
            |iterations, factorisations, contraction| Convergence { iterations, factorisations, contraction, landing_err: 0.0 };
        use NextStart::{FirstIncrement, Fresh, Inherit};
        // a step that converged on its own tangent's increments (contraction 0): inherited
        // under PerStep only
        assert_eq!(next_start(true, false, false, c(1, 1, 0.0)), Inherit);
        assert_eq!(next_start(false, false, false, c(1, 1, 0.0)), Fresh);
        // a kept contraction above INHERIT_CONTRACTION: not inherited
        assert_eq!(next_start(true, false, false, c(2, 1, 0.2)), Fresh);
        // inherited before a slow step's hand-on (which it becomes where the next step starts
        // far from the root), not before a rough one's
        assert_eq!(next_start(true, false, false, c(3, 1, 0.05)), Inherit);
        assert_eq!(next_start(true, false, false, c(3, 1, 0.2)), FirstIncrement);
        assert_eq!(next_start(true, false, true, c(6, 2, 0.05)), FirstIncrement);
        // a rough step that refactorised again (its kept contraction says nothing): fresh
        assert_eq!(next_start(true, false, true, c(6, 3, 0.0)), Fresh);
        assert_eq!(next_start(true, true, true, c(6, 2, 0.0)), Fresh);
    }

    #[test]
    fn a_step_inherits_only_a_factorisation_of_its_own_length() {
        let (m, bg) = (Scheme::Midpoint, Scheme::BetaGamma { beta: 0.6, gamma: 0.55 });
        let f = Some((m, 0.01));
        let as_long = |f, step| made_for(f, step, INHERIT_EQUAL_LENGTH);
        assert!(as_long(f, (m, 0.01 * (1.0 + 1e-12))) && as_long(f, (m, 0.01)));
        // a controller's step a few per cent longer takes only its first increment with it
        assert!(!as_long(f, (m, 0.0101)) && made_for(f, (m, 0.0101), ACROSS_STEP_RATIO));
        assert!(!as_long(f, (bg, 0.01)) && !as_long(None, (m, 0.01)));
    }

    #[test]
    fn increment_measured_before_the_update() {
        // node 0 supported; node 1: |v| = 5, |ΔU_v| = 1; node 2: |Ω| = 2, |ΔU_Ω| = 1
        let dof = [None, Some(0), Some(6)];
        let mut u = vec![9.0, 9.0, 9.0, 9.0, 9.0, 9.0, 3.0, 4.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0];
        let x = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
        let inc = apply_increment(&dof, &x, &mut u);
        assert_eq!(inc, 0.5);
        assert_eq!(u, [9.0, 9.0, 9.0, 9.0, 9.0, 9.0, 2.0, 4.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0, -1.0]);
    }
}
