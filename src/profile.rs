//! Time profiles: a load's or a drive's scheduled part, evaluated at any time t.
//!
//! A [`Profile`] is a sum of terms p_k(t) (a_k, b_k): a scalar time function times two
//! vectors (force and moment of a point load, or velocity and angular velocity of a drive).
//! It adds to what a host sets (`crate::loads`): F(t) = F_set + F' (t - t_set) + Σ p_k(t) a_k.
//! The time functions (the `<schedule>` of scenes/README.md):
//!
//! - piecewise linear through (t_j, p_j), held at p_0 before t_0 and at the last value after
//!   the last time;
//! - the cosine ramp p = (1 - cos(pi s)) / 2 and the cycloidal ramp p = s - sin(2 pi s) / (2 pi),
//!   with s = (t - start) / duration clamped to [0, 1] (0 before the ramp, 1 after). The
//!   cycloidal ramp has zero slope at both ends and is the rate of S6's spin-up angle.
//!
//! Kinks of a table inside an internal step: the schemes take loads and drives at the step's
//! ends (the midpoint impulse is their mean times h), so a kink inside a step costs an
//! O(h^2) impulse error in that one step, the order of the scheme's own error; a kink on a
//! step boundary costs nothing. The shipped scenes put their breakpoints on the
//! communication grid.

use crate::math::Vec3;
use std::f64::consts::PI;

/// A scalar function of time.
#[derive(Clone, Debug, PartialEq)]
pub enum TimeFunction {
    /// Piecewise linear through (times[j], values[j]); times strictly increasing, at least one.
    Linear { times: Vec<f64>, values: Vec<f64> },
    /// (1 - cos(pi s)) / 2.
    Cosine { start: f64, duration: f64 },
    /// s - sin(2 pi s) / (2 pi).
    Cycloidal { start: f64, duration: f64 },
}

impl TimeFunction {
    /// The ramp's s = (t - start) / duration, and whether t is inside the ramp.
    fn s(t: f64, start: f64, duration: f64) -> (f64, bool) {
        let s = (t - start) / duration;
        (s.clamp(0.0, 1.0), (0.0..1.0).contains(&s))
    }

    /// Value at t.
    pub fn value(&self, t: f64) -> f64 {
        match self {
            TimeFunction::Linear { times, values } => {
                let j = times.partition_point(|&x| x <= t);
                if j == 0 {
                    values[0]
                } else if j == times.len() {
                    values[j - 1]
                } else {
                    let (t0, t1, p0, p1) = (times[j - 1], times[j], values[j - 1], values[j]);
                    p0 + (p1 - p0) * ((t - t0) / (t1 - t0))
                }
            }
            TimeFunction::Cosine { start, duration } => {
                let (s, _) = Self::s(t, *start, *duration);
                0.5 * (1.0 - (PI * s).cos())
            }
            TimeFunction::Cycloidal { start, duration } => {
                let (s, _) = Self::s(t, *start, *duration);
                s - (2.0 * PI * s).sin() / (2.0 * PI)
            }
        }
    }

    /// Time derivative at t (a table's slope is the one of the interval starting at t).
    pub fn rate(&self, t: f64) -> f64 {
        match self {
            TimeFunction::Linear { times, values } => {
                let j = times.partition_point(|&x| x <= t);
                if j == 0 || j == times.len() {
                    0.0
                } else {
                    (values[j] - values[j - 1]) / (times[j] - times[j - 1])
                }
            }
            TimeFunction::Cosine { start, duration } => match Self::s(t, *start, *duration) {
                (s, true) => 0.5 * PI * (PI * s).sin() / duration,
                _ => 0.0,
            },
            TimeFunction::Cycloidal { start, duration } => match Self::s(t, *start, *duration) {
                (s, true) => (1.0 - (2.0 * PI * s).cos()) / duration,
                _ => 0.0,
            },
        }
    }
}

/// One term p(t) (a, b).
#[derive(Clone, Debug, PartialEq)]
pub struct Term {
    pub function: TimeFunction,
    /// Force (load) or velocity (drive) amplitude.
    pub a: Vec3,
    /// Moment (load) or angular velocity (drive) amplitude.
    pub b: Vec3,
}

/// The scheduled part of a load or a drive: Σ p_k(t) (a_k, b_k).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Profile {
    pub terms: Vec<Term>,
}

impl Profile {
    /// (Σ p_k(t) a_k, Σ p_k(t) b_k).
    pub fn at(&self, t: f64) -> (Vec3, Vec3) {
        self.terms.iter().fold((Vec3::zeros(), Vec3::zeros()), |(a, b), k| {
            let p = k.function.value(t);
            (a + k.a * p, b + k.b * p)
        })
    }

    /// Time derivative of [`Profile::at`].
    pub fn rate(&self, t: f64) -> (Vec3, Vec3) {
        self.terms.iter().fold((Vec3::zeros(), Vec3::zeros()), |(a, b), k| {
            let p = k.function.rate(t);
            (a + k.a * p, b + k.b * p)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenes::{s1_force, s2_p, s6_hub};

    fn table(times: &[f64], values: &[f64]) -> TimeFunction {
        TimeFunction::Linear { times: times.to_vec(), values: values.to_vec() }
    }

    /// The tables of the shipped scenes equal the benchmark histories of src/scenes.rs.
    #[test]
    fn tables_reproduce_the_benchmark_histories() {
        let s1 = table(&[0.0, 1.0, 2.0], &[0.0, 50.0, 0.0]);
        let s2 = table(&[0.0, 2.5, 5.0], &[0.0, 200.0, 0.0]);
        for k in 0..=700 {
            let t = -0.5 + 0.01 * k as f64;
            let (f, df) = if t < 0.0 { (0.0, 0.0) } else { s1_force(t) };
            assert!((s1.value(t) - f).abs() <= 1e-12 * 50.0, "t = {t}");
            // away from the kinks the slopes agree (at a kink the rate is the next interval's)
            if [0.0, 1.0, 2.0].iter().all(|b| (t - b).abs() > 1e-9) {
                assert_eq!(s1.rate(t), df, "t = {t}");
            }
            let (p, _) = if t < 0.0 { (0.0, 0.0) } else { s2_p(t) };
            assert!((s2.value(t) - p).abs() <= 1e-12 * 200.0, "t = {t}");
        }
        assert_eq!(table(&[1.0], &[3.0]).value(-5.0), 3.0);
        assert_eq!(table(&[1.0], &[3.0]).rate(7.0), 0.0);
    }

    /// The cycloidal ramp times w_s is S6's hub rate theta'(t), and its integral the angle.
    #[test]
    fn the_cycloidal_ramp_is_the_spin_up_rate() {
        let f = TimeFunction::Cycloidal { start: 0.0, duration: 15.0 };
        let (ws, ts) = (6.0, 15.0);
        let mut angle = 0.0;
        let n = 20_000;
        let dt = 20.0 / n as f64;
        for k in 0..n {
            let t = k as f64 * dt;
            let (theta, rate, acc) = s6_hub(t, ws, ts);
            assert!((ws * f.value(t) - rate).abs() <= 1e-12 * ws, "t = {t}");
            assert!((ws * f.rate(t) - acc).abs() <= 1e-12 * ws, "t = {t}");
            assert!((angle - theta).abs() <= 1e-6 * (1.0 + theta), "t = {t}: {angle} vs {theta}");
            // Simpson over [t, t + dt]
            angle += dt / 6.0 * ws * (f.value(t) + 4.0 * f.value(t + 0.5 * dt) + f.value(t + dt));
        }
    }

    /// Every rate is the derivative of its value (central differences), the ramps run from
    /// 0 to 1, and a profile sums its terms.
    #[test]
    fn rates_are_derivatives_and_profiles_sum() {
        let fs = [
            table(&[0.0, 1.0, 3.0], &[2.0, -1.0, 4.0]),
            TimeFunction::Cosine { start: 0.5, duration: 2.0 },
            TimeFunction::Cycloidal { start: -1.0, duration: 3.0 },
        ];
        for f in &fs {
            for k in 0..80 {
                let t = -2.0 + 0.0625 * k as f64 + 0.013;
                let h = 1e-6;
                let fd = (f.value(t + h) - f.value(t - h)) / (2.0 * h);
                assert!((fd - f.rate(t)).abs() < 1e-7, "{f:?} at {t}: {fd} vs {}", f.rate(t));
            }
        }
        for f in &fs[1..] {
            assert_eq!(f.value(-10.0), 0.0);
            assert!((f.value(10.0) - 1.0).abs() < 1e-15);
        }
        let p = Profile {
            terms: vec![
                Term { function: fs[0].clone(), a: Vec3::new(1.0, 0.0, 0.0), b: Vec3::new(0.0, 2.0, 0.0) },
                Term { function: fs[1].clone(), a: Vec3::new(0.0, 0.0, 3.0), b: Vec3::zeros() },
            ],
        };
        let t = 1.7;
        let (a, b) = p.at(t);
        assert_eq!(a, Vec3::new(fs[0].value(t), 0.0, 3.0 * fs[1].value(t)));
        assert_eq!(b, Vec3::new(0.0, 2.0 * fs[0].value(t), 0.0));
        let (da, _) = p.rate(t);
        assert_eq!(da, Vec3::new(fs[0].rate(t), 0.0, 3.0 * fs[1].rate(t)));
    }
}
