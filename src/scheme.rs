//! The time schemes and the static solve as one type, [`Scheme`], whose decisions are its
//! methods: Newton's start (predictor), where in the step loads and reactions are taken, the
//! scale of the residual, the inertia of the kernels and the update of the nodes after
//! convergence. The integration-point kernels (`element.rs`) match on it for their formulas.
//!
//! A new time scheme is a new variant, the arms of these methods and its kernel formulas.
//! Each method cites the equation of docs/theory.md it implements.

use crate::loads::{Drive, Wrench};
use crate::math::{quat_exp, rot, Vec3};
use crate::model::SupportKind;
use crate::state::NodeState;

/// How one step is integrated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scheme {
    /// Scheme B: energy-conserving midpoint, exactly compatible (the default time scheme).
    Midpoint,
    /// Scheme A: the beta-gamma scheme of Zupan & Zupan, equilibrium at t_{n+1};
    /// beta = gamma = 1/2 is second order, larger values dissipate.
    BetaGamma { beta: f64, gamma: f64 },
    /// Static equilibrium: no inertia, the unknowns are increments (step length 1). Not a time
    /// scheme: `Simulation::solve_static` steps with it.
    Static,
}

impl Scheme {
    /// Whether this is the static solve.
    #[inline]
    pub fn is_static(self) -> bool {
        self == Scheme::Static
    }

    /// The step length the kernels and the node update see: h, or 1 for the static solve
    /// (whose unknowns are increments; docs/theory.md section 5).
    #[inline]
    pub fn step_length(self, h: f64) -> f64 {
        if self.is_static() {
            1.0
        } else {
            h
        }
    }

    /// Whether the start of the run needs the consistent initial acceleration (the midpoint
    /// scheme does not use a0: it is an output at t0 only).
    pub fn uses_initial_acceleration(self) -> bool {
        matches!(self, Scheme::BetaGamma { .. })
    }

    /// Whether the nodes' accelerations after a step are the mean over that step (scheme B, the
    /// acceleration at the step's middle to second order) rather than the value at its end
    /// (scheme A): where the local error estimate samples them (docs/theory.md (6.9)).
    pub fn stores_mean_acceleration(self) -> bool {
        self == Scheme::Midpoint
    }

    /// Newton's start at a node: driven nodes the exact unknowns of their drive over
    /// `[t, t + h]`, clamped ones (and everything in the static solve) zero (docs/theory.md
    /// (6.1)). A free node starts from the mean velocity and angular velocity (material) of the
    /// last step, `v - (h_last / 2) a`, in scheme B when `last_step` is `Some(h_last)` (its
    /// acceleration is that step's mean, (4.1), so this is the step's unknowns again: the
    /// step means are smooth in time where the end velocities of the recursion alternate,
    /// docs/theory.md (6.1a)); otherwise from its current velocity and angular velocity. (The
    /// simulation replaces a free node's start in scheme B by an extrapolation of the last
    /// steps' means where that predicted better: `simulation/predictor.rs`, (6.1b).)
    #[inline]
    pub fn predictor(
        self,
        support: Option<SupportKind>,
        node: &NodeState,
        drive: impl FnOnce() -> Drive,
        t: f64,
        h: f64,
        last_step: Option<f64>,
    ) -> (Vec3, Vec3) {
        let beta = match self {
            Scheme::BetaGamma { beta, .. } => beta,
            _ => 0.5,
        };
        match (support, self) {
            (Some(SupportKind::Clamped), _) => (Vec3::zeros(), Vec3::zeros()),
            (Some(SupportKind::Driven), Scheme::Static) => (Vec3::zeros(), Vec3::zeros()),
            (Some(SupportKind::Driven), _) => {
                let d = drive();
                let (v0, w0) = d.at(t);
                let (v1, w1) = d.at(t + h);
                let rt = rot(&node.q).transpose();
                let vb = v1 * beta + v0 * (1.0 - beta);
                let wb = w1 * beta + w0 * (1.0 - beta);
                (vb, rt * wb)
            }
            (None, Scheme::Static) => (Vec3::zeros(), Vec3::zeros()),
            (None, Scheme::Midpoint) => match last_step {
                Some(hl) => (node.v - node.a * (0.5 * hl), node.omega - node.alpha * (0.5 * hl)),
                None => (node.v, node.omega),
            },
            (None, _) => (node.v, node.omega),
        }
    }

    /// What a point load with values `l0`, `l1` at the step's ends contributes to the residual
    /// (the midpoint scheme's residual is an impulse over the step, the others' a force at its
    /// end), and the fraction of the step at which its frame is taken (docs/theory.md (3.8),
    /// (4.9)).
    #[inline]
    pub fn point_load(self, l0: &Wrench, l1: &Wrench, h: f64) -> (Vec3, Vec3, f64) {
        match self {
            Scheme::Midpoint => ((l0.force + l1.force) * (0.5 * h), (l0.moment + l1.moment) * (0.5 * h), 0.5),
            Scheme::BetaGamma { .. } | Scheme::Static => (l1.force, l1.moment, 1.0),
        }
    }

    /// Weights of a distributed load's values at the step's ends: the midpoint scheme takes their
    /// mean (its residual is the impulse over the step), the others the end value
    /// (docs/theory.md (3.8a), (4.9a)).
    #[inline]
    pub fn distributed_weights(self) -> (f64, f64) {
        match self {
            Scheme::Midpoint => (0.5, 0.5),
            Scheme::BetaGamma { .. } | Scheme::Static => (0.0, 1.0),
        }
    }

    /// Factor of the residual relative to a force (h for the midpoint scheme's impulse):
    /// `phi_h` of docs/theory.md (6.4).
    #[inline]
    pub fn residual_scale(self, h: f64) -> f64 {
        if self == Scheme::Midpoint {
            h
        } else {
            1.0
        }
    }

    /// Support reactions from the nodal residual: (factor to a force, fraction of the step at
    /// which the node frame is taken; docs/theory.md (8.1)).
    #[inline]
    pub fn reaction_scale(self, h: f64) -> (f64, f64) {
        match self {
            Scheme::Midpoint => (1.0 / h, 0.5),
            _ => (1.0, 1.0),
        }
    }

    /// The diagonal of the kernel Jacobian over v̄ (translational inertia) for mass rhoA: `d_v`
    /// of docs/theory.md (7.2).
    #[inline(always)]
    pub fn inertia_diagonal(self, rho_a: f64, h: f64) -> f64 {
        match self {
            Scheme::Midpoint => 2.0 * rho_a,
            Scheme::BetaGamma { beta, gamma } => rho_a / (beta * gamma * h),
            Scheme::Static => 0.0,
        }
    }

    /// The node recursion after convergence: position and frame from the unknowns `(v̄, Ω̄)`,
    /// and the new velocities and accelerations: docs/theory.md (3.1)-(3.3) (scheme A, and
    /// (3.1) for the static step) and (4.1) (scheme B).
    #[inline]
    pub fn update_node(self, n: &mut NodeState, vb: Vec3, ob: Vec3, h: f64) {
        let hh = self.step_length(h);
        n.r += vb * hh;
        n.q *= quat_exp(&(ob * hh));
        match self {
            Scheme::Static => {}
            Scheme::BetaGamma { beta, gamma } => {
                let bg = 1.0 / (beta * gamma * h);
                let (v0, w0) = (n.v, n.omega);
                n.v = v0 * ((beta - 1.0) / beta) + vb / beta;
                n.omega = w0 * ((beta - 1.0) / beta) + ob / beta;
                n.a = n.a * ((gamma - 1.0) / gamma) - v0 * bg + vb * bg;
                n.alpha = n.alpha * ((gamma - 1.0) / gamma) - w0 * bg + ob * bg;
            }
            Scheme::Midpoint => {
                // The scheme needs no acceleration; the output is the mean over the last
                // step (a(t_{n+1/2}) to second order), which, unlike the trapezoidal
                // recursion, does not ring forever after a load step.
                let (v0, w0) = (n.v, n.omega);
                n.v = vb * 2.0 - v0;
                n.omega = ob * 2.0 - w0;
                n.a = (n.v - v0) / h;
                n.alpha = (n.omega - w0) / h;
            }
        }
    }
}
