//! Error-controlled internal steps (docs/accuracy.md; docs/theory.md (6.8)-(6.12)): the local
//! error estimate of a converged step, the PI step-size controller, rejection and retry from the
//! saved state, and steps that land exactly on the end of the `advance`.
//!
//! Both schemes are second order with the local error of the trapezoidal rule in the node
//! positions and frames, `h^3/12` times the third derivative (6.8). The third derivative comes
//! from the mean velocities of this step and the last two (6.9b), which stay bounded by a mode's
//! amplitude where the step does not resolve it; for the first two steps (and after a restore)
//! from the change of acceleration across the step (6.9): scheme A stores the acceleration at the
//! step's end, scheme B the mean over the last step (the acceleration at its middle to second
//! order). The error of a step (6.10) is the largest over the nodes of the root mean square error
//! of the positions of the section's material points, over the beam's length: the position
//! error and the rotation error weighted by the section's `J / rhoA` (a frame error that moves
//! little material, as in the shear modes of a thin rod, weighs little). The controller
//! equidistributes the error over the steps (6.11): each step may make the tolerance times the
//! mean step so far, so that the accumulated estimate stays near `tolerance x elapsed /
//! time_scale`, the global error is proportional to the tolerance, and the steps are where the
//! error per step is the same, the cheapest distribution for a given sum. It changes h only
//! between steps: what a step conserves (the energy of scheme B) it still conserves.

use super::{copy_state, LoadValues, Simulation, StepError, StepStats, TangentUpdate, NEGLIGIBLE_ON_CLOCK};
use crate::math::{Mat3, Vec3};
use crate::model::BeamModel;
use crate::state::BeamState;

/// Error control of the internal steps: on with a relative tolerance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorControl {
    /// Relative local error per mean step (docs/theory.md (6.10), (6.11)): the local error of a
    /// step (the material points' positions over the beam's length) is kept near `tolerance x
    /// h_mean / time_scale`, with `h_mean` the mean step since the start, so that the accumulated
    /// estimate over a time t is about `tolerance x t / time_scale`. Accepted in 1e-12 to 0.1.
    pub tolerance: f64,
    /// The time over which the tolerance is the accumulated error (s); default 1 s.
    pub time_scale: f64,
}

impl ErrorControl {
    /// Error control with `tolerance` over the default time scale of 1 s.
    pub fn new(tolerance: f64) -> Self {
        ErrorControl { tolerance, time_scale: 1.0 }
    }

    /// The Newton tolerance that does not fight this step tolerance: the given Newton tolerance,
    /// tightened to `NEWTON_FRACTION x tolerance` when that is smaller (docs/accuracy.md).
    pub fn newton_tolerance(&self, newton: f64) -> f64 {
        newton.min(NEWTON_FRACTION * self.tolerance).max(super::MIN_TOLERANCE)
    }
}

/// The tolerance range of [`ErrorControl`].
pub const ERROR_TOLERANCE_RANGE: (f64, f64) = (1e-12, 0.1);
/// Newton's residual tolerance as a fraction of the step tolerance at most.
pub const NEWTON_FRACTION: f64 = 1e-3;
/// Controller constants (docs/theory.md (6.12)): safety factor, exponents of the PI law for an
/// error ratio of order 3 in h, and the limits of one change of h.
const SAFETY: f64 = 0.9;
const ORDER: f64 = 3.0;
const BETA2: f64 = 0.4 / ORDER / 5.0;
const BETA1: f64 = 1.0 / ORDER - 0.75 * BETA2;
const GROW_MAX: f64 = 2.0;
/// The error ratio above which a step is rejected and retried (docs/theory.md (6.11)): the
/// controller aims at `SAFETY`; a step up to twice its share is kept and the next one shortened.
const REJECT: f64 = 2.0;
const SHRINK_MIN: f64 = 0.2;
/// The shortest step the controller proposes, as a fraction of the maximum step: below it the
/// advance fails at once ([`StepError::ToleranceNotMet`], or the last Newton failure) instead
/// of crawling into the work cap (a step load exciting modes of 1e5 Hz: docs/accuracy.md).
const MIN_STEP_FRACTION: f64 = 1e-4;
/// With the factorisation kept across steps (`AcrossSteps`, or a `PerStep` step that the next
/// one inherits, (6.5g)), a proposed growth of the step up to this factor is
/// not taken: the step stays, and so does the factorisation made for its length (docs/theory.md
/// (6.12a); Hairer & Wanner's RADAU5 keeps its LU decomposition by the same rule, with 1.2: its
/// QUOT1 = 1, QUOT2 = 1.2). Measured on `tests/error_control.rs` (cost at equal error): 1.2 leaves S1 at 1e-5
/// 1.34 times the fixed-step work, 1.5 1.24.
const KEPT_GROWTH_MAX: f64 = 1.5;
/// Shrink factor of a step whose Newton failed.
const FAILED_SHRINK: f64 = 0.25;

/// What the controller remembers between steps, and the estimates a host may read.
#[derive(Clone, Debug, Default)]
pub(super) struct ControlMemory {
    /// The next step the controller proposes (0: none yet, start from the maximum step).
    pub h_next: f64,
    /// The last accepted step's error ratio (6.11) (1 before the first).
    pub ratio_prev: f64,
    /// The last accepted step's relative local estimate (6.10).
    pub last_estimate: f64,
    /// The sum of the local estimates of the accepted steps since the start.
    pub accumulated: f64,
    /// Steps rejected for their error since the start.
    pub rejected: usize,
    /// Accepted steps since the start and the time they cover (the mean step of (6.11)).
    pub accepted: usize,
    pub elapsed: f64,
    /// The state at the start of the running attempt.
    pub saved: Option<BeamState>,
    /// The rotation weights of the model ([`rotation_weights`]; empty until the first step).
    pub weights: Vec<Mat3>,
    /// The mean velocities of the last two accepted steps (6.9b).
    pub history: MeanHistory,
}

/// The mean velocities `(v̄, Ω̄)` per node of the last two accepted steps and their lengths,
/// newest first, for the jerk of (6.9b).
#[derive(Clone, Debug, Default)]
pub(super) struct MeanHistory {
    /// Per node: v̄ and Ω̄ of the last step, then of the one before.
    means: Vec<[Vec3; 4]>,
    /// The lengths of the last step and of the one before.
    steps: [f64; 2],
    /// How many of the two are there (0 after a restore or at the start).
    count: usize,
}

impl MeanHistory {
    /// Forgets the steps (after the state was replaced).
    pub fn clear(&mut self) {
        self.count = 0;
    }

    /// Records the accepted step of length `h` from `before` to `after`.
    fn push(&mut self, before: &BeamState, after: &BeamState, h: f64) {
        self.means.resize(before.nodes.len(), [Vec3::zeros(); 4]);
        for (m, (n0, n1)) in self.means.iter_mut().zip(before.nodes.iter().zip(&after.nodes)) {
            *m = [(n0.v + n1.v) * 0.5, (n0.omega + n1.omega) * 0.5, m[0], m[1]];
        }
        self.steps = [h, self.steps[0]];
        self.count = (self.count + 1).min(2);
    }
}

/// The relative local error estimate (6.8), (6.9b), (6.10) of the step of length `h` from
/// `before` to `after` from the mean velocities of this step and the last two: the second
/// divided difference of the position increments, which stays bounded by a mode's amplitude
/// where the step does not resolve it (a mode alternating from step to step has mean velocities
/// of the size of its amplitude over h, not of its velocity). None without two steps before.
fn mean_velocity_error(
    before: &BeamState,
    after: &BeamState,
    h: f64,
    history: &MeanHistory,
    length: f64,
    weights: &[Mat3],
) -> Option<f64> {
    if history.count < 2 {
        return None;
    }
    let [h1, h2] = history.steps;
    let (g_new, g_old, span) = (0.5 * (h + h1), 0.5 * (h1 + h2), 0.5 * h + h1 + 0.5 * h2);
    let jerk = |x0: Vec3, x1: Vec3, x2: Vec3| ((x0 - x1) / g_new - (x1 - x2) / g_old) * (2.0 / span);
    let worst = before
        .nodes
        .iter()
        .zip(&after.nodes)
        .zip(history.means.iter().zip(weights))
        .map(|((n0, n1), (m, w))| {
            let dr = jerk((n0.v + n1.v) * 0.5, m[0], m[2]);
            let dtheta = jerk((n0.omega + n1.omega) * 0.5, m[1], m[3]);
            dr.norm_squared() + dtheta.dot(&(w * dtheta)).max(0.0)
        })
        .fold(0.0, f64::max);
    Some(h * h * h / 12.0 * worst.sqrt() / length)
}

/// The weights of the rotation errors per node (docs/theory.md (6.10)): `J / rhoA` of the
/// sections around the node in the node's frame, the mean over the integration points of the
/// elements that share it, so that `e_r^2 + e_theta . W e_theta` is the mean square error of the
/// positions of the section's material points. A section without mass weighs rotations by its
/// element's length squared.
pub fn rotation_weights(model: &BeamModel) -> Vec<Mat3> {
    let mut sum = vec![(Mat3::zeros(), 0.0); model.node_count()];
    for (ei, e) in model.elements.iter().enumerate() {
        for (g, &w) in e.weight.iter().enumerate() {
            let s = model.point_section(e.first_point + g);
            let (j, rho_a) = (s.inertia_matrix(), s.rho_a());
            let per_mass = if rho_a > 0.0 { j / rho_a } else { Mat3::identity() * (e.length * e.length) };
            for (a, &n) in e.nodes.iter().enumerate() {
                let m = match model.element_offset(ei, a) {
                    Some(c) => c * per_mass * c.transpose(),
                    None => per_mass,
                };
                sum[n].0 += m * w;
                sum[n].1 += w;
            }
        }
    }
    sum.into_iter().map(|(m, w)| if w > 0.0 { m / w } else { Mat3::zeros() }).collect()
}

/// The relative local error estimate (docs/theory.md (6.8)-(6.10)) of the step of length `h`
/// from `before` to `after`. `prev_step` is the step that ended at `before` (0 when `before` holds
/// a point acceleration: the start of the run, or scheme A), `mean_acc` whether the scheme stores
/// the mean acceleration of the last step (scheme B), `length` the beam's length, `weights` the
/// rotation weights per node ([`rotation_weights`]).
pub fn local_error(
    before: &BeamState,
    after: &BeamState,
    h: f64,
    prev_step: f64,
    mean_acc: bool,
    length: f64,
    weights: &[Mat3],
) -> f64 {
    // (6.9): the time between the two acceleration samples
    let dt = if mean_acc {
        if prev_step > 0.0 {
            0.5 * (h + prev_step)
        } else {
            0.5 * h
        }
    } else {
        h
    };
    let c = h * h * h / (12.0 * dt);
    let worst = before
        .nodes
        .iter()
        .zip(&after.nodes)
        .zip(weights)
        .map(|((n0, n1), w)| {
            let (da, dalpha) = (n1.a - n0.a, n1.alpha - n0.alpha);
            da.norm_squared() + dalpha.dot(&(w * dalpha)).max(0.0)
        })
        .fold(0.0, f64::max);
    c * worst.sqrt() / length
}

/// The PI step-size factor (docs/theory.md (6.12)) after an accepted step of error ratio `r`
/// following one of ratio `r_prev`.
fn accepted_factor(r: f64, r_prev: f64) -> f64 {
    let r = r.max(1e-10);
    (SAFETY * r.powf(-BETA1) * r_prev.max(1e-10).powf(BETA2)).clamp(SHRINK_MIN, GROW_MAX)
}

/// The factor after a step rejected with error ratio `r` > 1.
fn rejected_factor(r: f64) -> f64 {
    (SAFETY * r.powf(-1.0 / ORDER)).clamp(SHRINK_MIN, 1.0)
}

impl Simulation {
    /// Whether the next step starts from the factorisation the last one left: under
    /// `AcrossSteps`, or under `PerStep` when it inherits it (docs/theory.md (6.5g)), provided it
    /// is as long.
    fn keeps_factorisation(&self) -> bool {
        match self.settings.tangent {
            TangentUpdate::AcrossSteps => true,
            TangentUpdate::PerStep => self.newton.next == crate::newton::NextStart::Inherit,
            TangentUpdate::EveryIteration => false,
        }
    }

    /// The relative local error estimate of the last accepted internal step (docs/accuracy.md);
    /// 0 without error control or before the first step.
    pub fn last_error_estimate(&self) -> f64 {
        self.control.last_estimate
    }
    /// The sum of the local error estimates of the accepted steps since the start (relative to
    /// the beam's length): an estimate of the global time error, not a bound.
    pub fn accumulated_error_estimate(&self) -> f64 {
        self.control.accumulated
    }
    /// The length of the last internal step (0 before the first).
    pub fn last_step_size(&self) -> f64 {
        self.last_step
    }
    /// Steps rejected by the error control since the start.
    pub fn rejected_steps(&self) -> usize {
        self.control.rejected
    }

    /// Error-controlled steps from now to `t_end`, each at most `max_step` (within 1e-9 of it:
    /// the steps of the rest are equal), the last landing
    /// exactly on `t_end` (docs/theory.md (6.11), (6.12)). On error the state is that of the
    /// last accepted step.
    pub(super) fn advance_controlled(
        &mut self,
        t_end: f64,
        max_step: f64,
        ec: ErrorControl,
        stats: &mut StepStats,
    ) -> Result<(), StepError> {
        self.attempts_left = self.settings.max_steps_per_call;
        let kind = self.settings.scheme;
        let length = self.model.total_length();
        if self.control.weights.is_empty() {
            self.control.weights = rotation_weights(&self.model);
        }
        let mut saved = self.control.saved.take().unwrap_or_else(|| self.state.clone());
        if self.control.ratio_prev <= 0.0 {
            self.control.ratio_prev = 1.0;
        }
        let mut last_failure = None;
        let mut last_ratio = 0.0;
        let result = loop {
            let t = self.state.time;
            let remaining = t_end - t;
            if remaining <= NEGLIGIBLE_ON_CLOCK * t_end.abs() || remaining <= 0.0 {
                break Ok(());
            }
            let proposal = if self.control.h_next > 0.0 { self.control.h_next } else { max_step };
            let mut h = proposal.min(max_step);
            // the rotation limit, ahead (the predictor's angular velocity)
            let wmax = self.state.nodes.iter().map(|n| n.omega.norm()).fold(0.0, f64::max);
            if wmax * h > self.settings.max_rotation_per_step {
                h = self.settings.max_rotation_per_step / wmax;
            }
            // land on t_end in equal steps: the fewest of at most h (within 1e-9 of it) that
            // cover the rest, so that a step shortened to land is as long as the others and the
            // next one can inherit its factorisation (docs/theory.md (6.12a), (6.5g))
            let n = (remaining / h * (1.0 - 1e-9)).ceil().max(1.0);
            let last = n <= 1.0;
            h = remaining / n;
            if proposal < MIN_STEP_FRACTION * max_step || h <= 4.0 * f64::EPSILON * t.abs() {
                let last = last_failure.take().unwrap_or(StepError::ToleranceNotMet { time: t, step: h, ratio: last_ratio });
                break Err(StepError::StepTooSmall { time: t, step: h, last: Box::new(last) });
            }
            if self.attempts_left == 0 {
                break Err(StepError::WorkLimit { time: t, step: h, attempts: stats.steps + stats.halvings });
            }
            self.attempts_left -= 1;
            copy_state(&mut saved, &self.state);
            match self.step_once(kind, h, &LoadValues::Timed, stats) {
                Err(e) if e.ends_the_call() => break Err(e),
                Err(e) => {
                    // Newton failed: retry shorter
                    last_failure = Some(e);
                    stats.halvings += 1;
                    self.control.h_next = h * FAILED_SHRINK;
                }
                Ok(()) => {
                    let prev = if self.stepped && kind.stores_mean_acceleration() { self.last_step } else { 0.0 };
                    let weights = &self.control.weights;
                    let est = mean_velocity_error(&saved, &self.state, h, &self.control.history, length, weights).unwrap_or_else(
                        || local_error(&saved, &self.state, h, prev, kind.stores_mean_acceleration(), length, weights),
                    );
                    // (6.11): the error per mean step, the mean over the accepted steps and this one
                    let mean_step = (self.control.elapsed + h) / (self.control.accepted + 1) as f64;
                    let r = est * ec.time_scale / (mean_step * ec.tolerance);
                    last_ratio = r;
                    if r > REJECT {
                        copy_state(&mut self.state, &saved);
                        self.control.rejected += 1;
                        self.control.h_next = h * rejected_factor(r);
                        continue;
                    }
                    stats.steps += 1;
                    self.stepped = true;
                    self.last_step = h;
                    self.state.time = if last { t_end } else { t + h };
                    self.add_impulses(h);
                    self.control.last_estimate = est;
                    self.control.accumulated += est;
                    self.control.accepted += 1;
                    self.control.history.push(&saved, &self.state, h);
                    self.control.elapsed += h;
                    let mut next = h * accepted_factor(r, self.control.ratio_prev);
                    if self.keeps_factorisation() && (1.0..=KEPT_GROWTH_MAX).contains(&(next / h)) {
                        // a growth this small is not worth the factorisation it costs (6.12a)
                        next = h;
                    }
                    // a step shortened (to land, by the rotation limit) keeps the proposal it was
                    // cut from where the controller would grow it; a shrink it asks for is taken
                    // from the step made
                    self.control.h_next = if h < proposal && next >= h { next.max(proposal) } else { next };
                    last_failure = None;
                    self.control.ratio_prev = r;
                }
            }
        };
        self.control.saved = Some(saved);
        result
    }
}
