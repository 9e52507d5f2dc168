//! Newton's start in scheme B from the unknowns of the last steps (docs/theory.md (6.1b)).
//!
//! A scheme-B step's unknowns are the nodes' mean velocities and angular velocities over the
//! step, smooth in time where the end velocities of the midpoint recursion alternate. The
//! constant start (6.1a, order 0) takes the last step's means; orders 1 and 2 extrapolate the
//! last two or three steps' means to the new step's centre (Lagrange in the step centres, so
//! step changes are exact). Each order's relative error on the step just taken is measured,
//! its logarithm smoothed over the steps ([`SCORE_WEIGHT`]), and a higher order is taken only
//! where its smoothed error is below 1 / [`ORDER_MARGIN`] of that of the lower order chosen.
//! Where the means are not smooth (S3's unresolved axial waves after its load step) no order
//! predicts better than the constant start, which then stays, bit for bit.
//!
//! The history is the snapshot's [`StepMeans`]: a restored run starts alike. Kept steps that end
//! after the next step's start (a rejected step, its state rolled back) are dropped; the rest is
//! extrapolated from only if its newest step ends where the next one starts (a clock moved: the
//! history starts again at the next step).

use crate::math::larger;
use crate::model::SupportKind;
use crate::state::{MeanStep, StepMeans, CHAIN_SLACK, MEAN_STEPS};

/// A higher order is taken where its smoothed error is below 1 / `ORDER_MARGIN` of the lower
/// order chosen (measured: a margin of 2 keeps S3 at the constant start's iterations, none
/// gives away 1 to 5 % there; docs/benchmarks.md, "sixth round").
const ORDER_MARGIN: f64 = 2.0;

/// Weight of the newest step in the smoothed log error: `s = (1 - w) s + w ln e`.
const SCORE_WEIGHT: f64 = 0.5;

/// Prediction errors below this (relative) count as this: at round-off the orders tie, and a
/// rotated problem, whose round-off differs, chooses alike (tests/objectivity.rs).
const ERROR_FLOOR: f64 = 1e-13;

/// Steps whose lengths differ by at most this fraction count as equal ([`Predictor::weights`]).
const EQUAL_STEPS: f64 = 1e-9;

/// The history and the running step's candidates.
#[derive(Clone, Debug)]
pub(super) struct Predictor {
    pub(super) means: StepMeans,
    /// Allocations of dropped steps, reused (a step allocates nothing: tests/no_alloc.rs).
    spare: Vec<Vec<f64>>,
    /// The constant start (6.1a) of the running step, to score order 0 on it.
    constant: Vec<f64>,
    /// The orders the running step could choose from (0: no step running).
    available: usize,
}

impl Predictor {
    pub(super) fn new(unknowns: usize) -> Self {
        Predictor {
            means: StepMeans { steps: Vec::with_capacity(MEAN_STEPS), scores: [f64::INFINITY; MEAN_STEPS] },
            spare: Vec::with_capacity(MEAN_STEPS),
            constant: vec![0.0; unknowns],
            available: 0,
        }
    }

    /// Forgets the steps and the scores (the velocities were set anew).
    pub(super) fn clear(&mut self) {
        self.spare.extend(self.means.steps.drain(..).map(|s| s.u));
        self.means.scores = [f64::INFINITY; MEAN_STEPS];
        self.available = 0;
    }

    /// Takes a snapshot's history (checked by `Snapshot::check` where it came from bytes; steps
    /// that are not consecutive with positive lengths are not taken).
    pub(super) fn restore(&mut self, means: &StepMeans) {
        self.clear();
        let steps = &means.steps[means.steps.len().saturating_sub(MEAN_STEPS)..];
        let consecutive = steps.iter().all(|s| s.h > 0.0) && steps.windows(2).all(|w| w[0].ends_at(w[1].t0));
        self.means.scores = means.scores;
        if !consecutive {
            return;
        }
        for st in steps {
            let mut u = self.spare.pop().unwrap_or_default();
            u.clone_from(&st.u);
            self.means.steps.push(MeanStep { t0: st.t0, h: st.h, u });
        }
    }

    /// The steps of the history that end no later than `t` (the others were rolled back from).
    fn live(&self, t: f64) -> usize {
        self.means.steps.iter().take_while(|s| s.t0 + s.h - t <= CHAIN_SLACK * s.h).count()
    }

    /// The steps of the history that a step from `t` continues (0 to 3): the live ones if the
    /// newest of them ends at `t`.
    fn chain(&self, t: f64) -> usize {
        let n = self.live(t);
        match n.checked_sub(1).map(|i| &self.means.steps[i]) {
            Some(last) if last.ends_at(t) => n,
            _ => 0,
        }
    }

    /// Drops the steps that end after `t`, keeping their allocations.
    fn prune(&mut self, t: f64) {
        let n = self.live(t);
        self.spare.extend(self.means.steps.drain(n..).map(|s| s.u));
    }

    /// The order the next start uses, of the `available` ones.
    fn order(&self, available: usize) -> usize {
        let s = &self.means.scores;
        let mut best = 0;
        for o in 1..available {
            if s[o] < s[best] - ORDER_MARGIN.ln() {
                best = o;
            }
        }
        best
    }

    /// The Lagrange weights of the last `order + 1` of the first `n` steps (newest first) at the centre `c` of a
    /// step of length `h`: for steps of one length (to [`EQUAL_STEPS`]) exactly `(2, -1)` and
    /// `(3, -3, 1)`, so that a run predicts alike whether its steps are a host's communication
    /// steps or the sub-steps of longer ones (their lengths differ in the last bits).
    fn weights(&self, n: usize, order: usize, c: f64, h: f64) -> [f64; MEAN_STEPS] {
        if order == 0 {
            return [1.0, 0.0, 0.0];
        }
        if self.means.steps[n - 1 - order..n].iter().all(|s| (s.h - h).abs() <= EQUAL_STEPS * h) {
            return if order == 1 { [2.0, -1.0, 0.0] } else { [3.0, -3.0, 1.0] };
        }
        let centre = |j: usize| {
            let s = &self.means.steps[n - 1 - j];
            s.t0 + 0.5 * s.h
        };
        let mut w = [0.0; MEAN_STEPS];
        for (j, wj) in w.iter_mut().enumerate().take(order + 1) {
            *wj = (0..=order).filter(|&m| m != j).map(|m| (c - centre(m)) / (centre(j) - centre(m))).product();
        }
        w
    }

    /// The unknowns of the first `n` steps, newest first (`MEAN_STEPS` slices; the missing ones
    /// empty).
    fn newest_first(&self, n: usize) -> [&[f64]; MEAN_STEPS] {
        std::array::from_fn(|j| if j < n { &self.means.steps[n - 1 - j].u[..] } else { &[][..] })
    }

    /// Overwrites the free nodes' entries of `u` with the order-`order` extrapolation to the
    /// centre of the step `[t, t + h]` (`order` < the chain's length `n`).
    fn extrapolate(&self, n: usize, order: usize, t: f64, h: f64, support: &[Option<SupportKind>], u: &mut [f64]) {
        let w = self.weights(n, order, t + 0.5 * h, h);
        let st = self.newest_first(n);
        for (i, s) in support.iter().enumerate() {
            if s.is_none() {
                for (k, x) in u.iter_mut().enumerate().skip(6 * i).take(6) {
                    *x = extrapolated(order, &w, &st, k);
                }
            }
        }
    }

    /// Newton's start for the step `[t, t + h]` into `u`, which holds the constant start (6.1a):
    /// the order that predicted best (the constant start kept to score order 0 at
    /// [`Self::finish`]).
    pub(super) fn start(&mut self, t: f64, h: f64, support: &[Option<SupportKind>], u: &mut [f64]) {
        self.prune(t);
        let n = self.chain(t);
        self.available = n.clamp(1, MEAN_STEPS);
        self.constant.copy_from_slice(u);
        let best = self.order(self.available);
        if best > 0 {
            self.extrapolate(n, best, t, h, support, u);
        }
    }

    /// The start [`Self::start`] would write, without keeping anything (a test hook).
    pub(super) fn peek(&self, t: f64, h: f64, support: &[Option<SupportKind>], u: &mut [f64]) {
        let n = self.chain(t);
        let best = self.order(n.clamp(1, MEAN_STEPS));
        if best > 0 {
            self.extrapolate(n, best, t, h, support, u);
        }
    }

    /// After the step `[t, t + h]` started by [`Self::start`] converged to `u`: scores the
    /// orders it could choose from on it, and keeps it.
    pub(super) fn finish(&mut self, t: f64, h: f64, support: &[Option<SupportKind>], u: &[f64]) {
        let available = std::mem::take(&mut self.available);
        if available > 0 {
            let errors = self.errors(available, t, h, support, u);
            for (s, e) in self.means.scores.iter_mut().zip(errors).take(available) {
                if e.is_finite() {
                    let l = e.ln();
                    *s = if s.is_finite() { (1.0 - SCORE_WEIGHT) * *s + SCORE_WEIGHT * l } else { l };
                }
            }
        }
        // steps the state was rolled back from, and a chain that does not end here, go
        self.prune(t);
        if self.chain(t) == 0 {
            self.spare.extend(self.means.steps.drain(..).map(|s| s.u));
        }
        let mut v = if self.means.steps.len() == MEAN_STEPS {
            self.means.steps.remove(0).u
        } else {
            self.spare.pop().unwrap_or_default()
        };
        v.clear();
        v.extend_from_slice(u);
        self.means.steps.push(MeanStep { t0: t, h, u: v });
    }

    /// The relative error of each of the first `available` orders' starts against the converged
    /// `u` (of the step `[t, t + h]`): over the free nodes, per kind (velocity, angular
    /// velocity) the largest error over the largest magnitude of `u` (Euclidean norms per node:
    /// the same for a rotated problem); the larger of the two kinds, at least [`ERROR_FLOOR`].
    fn errors<'a>(
        &'a self,
        available: usize,
        t: f64,
        h: f64,
        support: &[Option<SupportKind>],
        u: &'a [f64],
    ) -> [f64; MEAN_STEPS] {
        let c = t + 0.5 * h;
        let n = self.means.steps.len();
        let w1 = self.weights(n, 1.min(available - 1), c, h);
        let w2 = self.weights(n, 2.min(available - 1), c, h);
        // the history newest first, steps it does not have stood in for by the constant start
        // (the orders that would need them are not available); the orders' starts as
        // `extrapolate` writes them
        let st = self.newest_first(n);
        let hist: [&[f64]; MEAN_STEPS] = std::array::from_fn(|j| if st[j].is_empty() { &self.constant[..] } else { st[j] });
        // per node its six entries of `u`, the constant start and the history as arrays (no
        // index checks in the loop), in the order of the entries
        let six = |v: &'a [f64]| v[..u.len()].as_chunks::<6>().0;
        let rows = six(u).iter().zip(six(&self.constant)).zip(six(hist[0])).zip(six(hist[1])).zip(six(hist[2]));
        // squared: per order and kind the largest error, per kind the largest magnitude
        // (running maxima, never NaN, of sums of squares, >= 0 or NaN, which `larger` ignores)
        let (mut err, mut size) = ([[0.0f64; 2]; MEAN_STEPS], [0.0f64; 2]);
        for (s, ((((x, c0), p0), p1), p2)) in support.iter().zip(rows) {
            if s.is_some() {
                continue;
            }
            let node = [&p0[..], &p1[..], &p2[..]];
            for kind in 0..2 {
                let (mut e, mut m) = ([0.0f64; MEAN_STEPS], 0.0);
                for i in 3 * kind..3 * kind + 3 {
                    m += x[i] * x[i];
                    let d = [c0[i], extrapolated(1, &w1, &node, i), extrapolated(2, &w2, &node, i)].map(|p| p - x[i]);
                    for o in 0..MEAN_STEPS {
                        e[o] += d[o] * d[o];
                    }
                }
                size[kind] = larger(size[kind], m);
                for o in 0..MEAN_STEPS {
                    err[o][kind] = larger(err[o][kind], e[o]);
                }
            }
        }
        std::array::from_fn(|o| (0..2).map(|k| (err[o][k] / size[k].max(f64::MIN_POSITIVE)).sqrt()).fold(ERROR_FLOOR, f64::max))
    }
}

/// The order-`order` extrapolation of entry `k` from the steps `st` (newest first) with the
/// weights `w`.
#[inline(always)]
fn extrapolated(order: usize, w: &[f64; MEAN_STEPS], st: &[&[f64]; MEAN_STEPS], k: usize) -> f64 {
    match order {
        1 => w[0] * st[0][k] + w[1] * st[1][k],
        _ => w[0] * st[0][k] + w[1] * st[1][k] + w[2] * st[2][k],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Lagrange extrapolation in the step centres is exact for means linear (order 1) and
    /// quadratic (order 2) in time, steps of unequal length included.
    #[test]
    fn extrapolation_is_exact_for_polynomials_of_its_order() {
        let support = [Some(SupportKind::Clamped), None];
        let f = |c: f64| [1.0 + 2.0 * c - 3.0 * c * c, -0.5 * c * c, 4.0, c, 0.0, 7.0 * c * c - c];
        let mut p = Predictor::new(12);
        let steps = [(0.0, 0.1), (0.1, 0.05), (0.15, 0.2)];
        for &(t0, h) in &steps {
            let mut u = vec![9.0; 12];
            u[6..].copy_from_slice(&f(t0 + 0.5 * h));
            p.means.steps.push(MeanStep { t0, h, u });
        }
        let (t, h) = (0.35, 0.3);
        let mut u = vec![0.0; 12];
        p.extrapolate(3, 2, t, h, &support, &mut u);
        let want = f(t + 0.5 * h);
        for k in 0..6 {
            assert!((u[6 + k] - want[k]).abs() < 1e-12, "{k}: {} {}", u[6 + k], want[k]);
            assert_eq!(u[k], 0.0, "a supported node is not extrapolated");
        }
        // order 1 through the last two centres
        let (c1, c2) = (0.25, 0.125);
        let lin = |k: usize| {
            let (y1, y2) = (f(c1)[k], f(c2)[k]);
            y1 + (y1 - y2) * (t + 0.5 * h - c1) / (c1 - c2)
        };
        p.extrapolate(3, 1, t, h, &support, &mut u);
        for k in 0..6 {
            assert!((u[6 + k] - lin(k)).abs() < 1e-12);
        }
    }

    /// The order taken follows the scores with the margin, within the chain that ends at the
    /// step's start; a step that does not follow the chain replaces it.
    #[test]
    fn order_follows_scores_and_chain() {
        let support = [None];
        let mut p = Predictor::new(6);
        p.means.scores = [-10.0, -10.5, -20.0];
        assert_eq!(p.order(3), 2);
        assert_eq!(p.order(2), 0, "order 1 is within the margin of order 0");
        p.means.scores = [-10.0, -11.0, -11.5];
        assert_eq!(p.order(3), 1, "order 2 is within the margin of order 1");
        // the means grow linearly in time: orders 1 and 2 predict them to round-off, order 0 does not
        p.means.scores = [f64::INFINITY; MEAN_STEPS];
        for k in 1..=4 {
            let t = 0.01 * k as f64;
            let mut u = [(k - 1) as f64; 6];
            p.start(t, 0.01, &support, &mut u);
            if k == 4 {
                assert!(u.iter().all(|x| (x - 4.0).abs() < 1e-13), "order 1 is taken once it has predicted better: {u:?}");
            }
            p.finish(t, 0.01, &support, &[k as f64; 6]);
        }
        assert_eq!(p.means.steps.len(), MEAN_STEPS);
        assert_eq!(p.chain(0.05), 3);
        assert_eq!(p.chain(0.045), 0, "a state between two steps' ends does not extrapolate");
        // rolled back to the end of the step before the newest: that one was rejected, the two
        // before it go on
        assert_eq!(p.chain(0.04), 2);
        let mut u = [3.0; 6];
        let scores = p.means.scores;
        p.peek(0.04, 0.01, &support, &mut u);
        let mut v = [3.0; 6];
        p.clone().start(0.04, 0.01, &support, &mut v);
        assert_eq!(u, v, "the test hook predicts as the step does");
        assert!(u.iter().all(|x| (x - 4.0).abs() < 1e-13), "order 1 from the two live steps: {u:?}");
        assert_eq!(p.means.scores, scores);
        assert!(p.means.scores[1] == ERROR_FLOOR.ln() && p.means.scores[0] > -2.0, "{:?}", p.means.scores);
        p.finish(0.045, 0.005, &support, &[0.0; 6]);
        assert_eq!(p.means.steps.len(), 1);
        assert_eq!(p.means.steps[0].t0, 0.045);
    }
}
