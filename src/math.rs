//! Rotation and small-vector maths (docs/theory.md section 1, eqs. (1.1)-(1.6)).
//!
//! Rotations are unit quaternions `q = (w, x, y, z)`, Hamilton product, `R(q) v = q v q*` maps
//! material to global components. Nothing here renormalises a quaternion: the exponential keeps
//! the norm to round-off.
//!
//! The kernels are generic over [`Real`] so that the element residual can be evaluated with
//! forward-mode dual numbers ([`Dual`]), which gives the exact tangent.

use nalgebra::{ClosedAddAssign, ClosedDivAssign, ClosedMulAssign, ClosedSubAssign, Matrix3, Quaternion, Vector3};
use num_traits::{One, Zero};
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// Global/material 3-vector.
pub type Vec3 = Vector3<f64>;
/// 3x3 matrix.
pub type Mat3 = Matrix3<f64>;
/// Quaternion (kept unit by construction, never renormalised).
pub type Quat = Quaternion<f64>;

/// A real scalar the kernels can be evaluated with: `f64`, or a dual number for derivatives.
pub trait Real:
    nalgebra::Scalar + Copy + Zero + One + ClosedAddAssign + ClosedSubAssign + ClosedMulAssign + ClosedDivAssign + Neg<Output = Self>
{
    /// A constant.
    fn c(x: f64) -> Self;
    /// The value part.
    fn re(self) -> f64;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn sqrt(self) -> Self;
    /// Product with a real constant (cheaper than lifting the constant).
    fn scale(self, x: f64) -> Self;
    /// Whether the type carries derivatives (`false` for `f64`: the slope of a scalar function
    /// need not be computed then).
    const HAS_DERIVATIVES: bool;
    /// `g(self)` for a scalar function `g` with value `value` and slope `slope` at `self.re()`
    /// (the chain rule, for functions evaluated in `f64`).
    fn chain_scalar(self, value: f64, slope: f64) -> Self;
}

impl Real for f64 {
    const HAS_DERIVATIVES: bool = false;
    #[inline(always)]
    fn chain_scalar(self, value: f64, _slope: f64) -> Self {
        value
    }
    #[inline(always)]
    fn scale(self, x: f64) -> Self {
        self * x
    }
    #[inline(always)]
    fn c(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn re(self) -> f64 {
        self
    }
    #[inline(always)]
    fn sin(self) -> Self {
        f64::sin(self)
    }
    #[inline(always)]
    fn cos(self) -> Self {
        f64::cos(self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
}

/// Forward-mode dual number with `N` derivative directions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<const N: usize> {
    /// Value.
    pub re: f64,
    /// Derivatives along the N seeded directions.
    pub eps: [f64; N],
}

impl<const N: usize> Dual<N> {
    /// A constant (all derivatives zero).
    #[inline(always)]
    pub fn constant(re: f64) -> Self {
        Dual { re, eps: [0.0; N] }
    }
    /// The independent variable number `i` with value `re`.
    #[inline(always)]
    pub fn variable(re: f64, i: usize) -> Self {
        let mut eps = [0.0; N];
        eps[i] = 1.0;
        Dual { re, eps }
    }
    #[inline(always)]
    fn chain(self, f: f64, df: f64) -> Self {
        let mut eps = self.eps;
        for e in eps.iter_mut() {
            *e *= df;
        }
        Dual { re: f, eps }
    }
}

impl<const N: usize> Add for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn add(mut self, o: Self) -> Self {
        self.re += o.re;
        for i in 0..N {
            self.eps[i] += o.eps[i];
        }
        self
    }
}
impl<const N: usize> Sub for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(mut self, o: Self) -> Self {
        self.re -= o.re;
        for i in 0..N {
            self.eps[i] -= o.eps[i];
        }
        self
    }
}
impl<const N: usize> Mul for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        let mut eps = [0.0; N];
        for (e, (a, b)) in eps.iter_mut().zip(self.eps.iter().zip(&o.eps)) {
            *e = a * o.re + self.re * b;
        }
        Dual { re: self.re * o.re, eps }
    }
}
impl<const N: usize> Div for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        let inv = 1.0 / o.re;
        let re = self.re * inv;
        let mut eps = [0.0; N];
        for (e, (a, b)) in eps.iter_mut().zip(self.eps.iter().zip(&o.eps)) {
            *e = (a - re * b) * inv;
        }
        Dual { re, eps }
    }
}
impl<const N: usize> Neg for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn neg(mut self) -> Self {
        self.re = -self.re;
        for e in self.eps.iter_mut() {
            *e = -*e;
        }
        self
    }
}
macro_rules! assign_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<const N: usize> $tr for Dual<N> {
            #[inline(always)]
            fn $f(&mut self, o: Self) {
                *self = *self $op o;
            }
        }
    };
}
assign_op!(AddAssign, add_assign, +);
assign_op!(SubAssign, sub_assign, -);
assign_op!(MulAssign, mul_assign, *);
assign_op!(DivAssign, div_assign, /);

impl<const N: usize> Zero for Dual<N> {
    fn zero() -> Self {
        Dual::constant(0.0)
    }
    fn is_zero(&self) -> bool {
        self.re == 0.0 && self.eps.iter().all(|e| *e == 0.0)
    }
}
impl<const N: usize> One for Dual<N> {
    fn one() -> Self {
        Dual::constant(1.0)
    }
}

impl<const N: usize> Real for Dual<N> {
    const HAS_DERIVATIVES: bool = true;
    #[inline(always)]
    fn chain_scalar(self, value: f64, slope: f64) -> Self {
        self.chain(value, slope)
    }
    #[inline(always)]
    fn scale(self, x: f64) -> Self {
        let mut eps = self.eps;
        for e in eps.iter_mut() {
            *e *= x;
        }
        Dual { re: self.re * x, eps }
    }
    #[inline(always)]
    fn c(x: f64) -> Self {
        Dual::constant(x)
    }
    #[inline(always)]
    fn re(self) -> f64 {
        self.re
    }
    #[inline(always)]
    fn sin(self) -> Self {
        self.chain(self.re.sin(), self.re.cos())
    }
    #[inline(always)]
    fn cos(self) -> Self {
        self.chain(self.re.cos(), -self.re.sin())
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let s = self.re.sqrt();
        self.chain(s, 0.5 / s)
    }
}

/// Below this value of `s = theta.theta` (|theta| < 1 rad) the rotation coefficients use their
/// Taylor series (10 terms: truncation below 1/21! ~ 2e-20), so that they and their
/// derivatives stay smooth at zero and free of the cancellation in `phi - sin(phi)`.
const SERIES_LIMIT: f64 = 1.0;

/// The coefficients `1 / (2k + first)!`, k = 0..10, of [`alternating_factorial_series`].
#[inline(always)]
fn series_coefficients(first: u32) -> [f64; 10] {
    let mut fact = [0.0f64; 10];
    let mut f = (1..=first).map(f64::from).product::<f64>();
    for (k, slot) in fact.iter_mut().enumerate() {
        *slot = 1.0 / f;
        let n = 2 * k as u32 + first;
        f *= f64::from(n + 1) * f64::from(n + 2);
    }
    fact
}

/// Horner evaluation of `p(s) = sum_k (-s)^k / (2k + first)!` for k = 0..10, in `f64`, and, if
/// `T` carries derivatives, of its slope `p'(s) = -sum_{k>=1} k (-s)^(k-1) / (2k + first)!`,
/// applied to `s` by the chain rule: one scaling of the derivative part instead of a dual
/// Horner loop. The value is computed with exactly the operations of a `T` Horner loop.
#[inline(always)]
fn alternating_factorial_series<T: Real>(s: T, first: u32) -> T {
    let fact = series_coefficients(first);
    let x = s.re();
    let mut acc = fact[9];
    for k in (0..9).rev() {
        acc = fact[k] - x * acc;
    }
    let slope = if T::HAS_DERIVATIVES {
        let mut d = 9.0 * fact[9];
        for k in (1..9).rev() {
            d = k as f64 * fact[k] - x * d;
        }
        -d
    } else {
        0.0
    };
    s.chain_scalar(acc, slope)
}

/// The three coefficients of the rotation-vector maps as smooth functions of `s = |theta|^2`:
/// `a = sin(phi)/phi`, `b = (1 - cos(phi))/phi^2`, `c = (phi - sin(phi))/phi^3`.
#[inline]
pub fn rot_coefficients<T: Real>(s: T) -> (T, T, T) {
    if s.re() < SERIES_LIMIT {
        (alternating_factorial_series(s, 1), alternating_factorial_series(s, 2), alternating_factorial_series(s, 3))
    } else {
        let phi = s.sqrt();
        let (sn, cs) = (phi.sin(), phi.cos());
        (sn / phi, (T::one() - cs) / s, (phi - sn) / (s * phi))
    }
}

/// Skew matrix `[v]x` with `[v]x w = v x w`.
#[inline]
pub fn skew<T: Real>(v: &Vector3<T>) -> Matrix3<T> {
    let z = T::zero();
    Matrix3::new(z, -v.z, v.y, v.z, z, -v.x, -v.y, v.x, z)
}

/// Rotation matrix `Lambda(theta)` of a rotation vector (Rodrigues).
#[inline]
pub fn exp_map_matrix<T: Real>(theta: &Vector3<T>) -> Matrix3<T> {
    let (a, b, _) = rot_coefficients(theta.dot(theta));
    let w = skew(theta);
    Matrix3::identity() + w * a + w * w * b
}

/// Right tangent operator `J_r(theta) = I - b [theta]x + c [theta]x^2`: the curvature of the
/// rotation field `Lambda(theta(x))` is `J_r(theta) theta'`.
#[inline]
pub fn right_tangent<T: Real>(theta: &Vector3<T>) -> Matrix3<T> {
    let (_, b, c) = rot_coefficients(theta.dot(theta));
    let w = skew(theta);
    Matrix3::identity() - w * b + w * w * c
}

/// `integral_0^s exp(u [k]x) du = s J_r(s k)^T`: the chord of a segment of constant curvature.
pub fn left_integral(k: &Vec3, s: f64) -> Mat3 {
    right_tangent(&(k * s)).transpose() * s
}

/// Quaternion `e(theta) = exp(theta/2) = (cos(phi/2), sin(phi/2) theta/phi)` of a rotation vector.
#[inline]
pub fn quat_exp(theta: &Vec3) -> Quat {
    let half = theta * 0.5;
    let s = half.dot(&half);
    // cos(phi/2) and sin(phi/2)/(phi/2) from the smooth coefficients of the half vector.
    let (a, b, _) = rot_coefficients(s);
    // cos x = 1 - x^2 b(x^2)
    let w = 1.0 - s * b;
    let v = half * a;
    Quat::new(w, v.x, v.y, v.z)
}

/// Rotation matrix of a unit quaternion (no normalisation).
#[inline]
pub fn rot(q: &Quat) -> Mat3 {
    let (w, x, y, z) = (q.w, q.i, q.j, q.k);
    let (xx, yy, zz) = (x * x, y * y, z * z);
    let (xy, xz, yz, wx, wy, wz) = (x * y, x * z, y * z, w * x, w * y, w * z);
    Mat3::new(
        1.0 - 2.0 * (yy + zz),
        2.0 * (xy - wz),
        2.0 * (xz + wy),
        2.0 * (xy + wz),
        1.0 - 2.0 * (xx + zz),
        2.0 * (yz - wx),
        2.0 * (xz - wy),
        2.0 * (yz + wx),
        1.0 - 2.0 * (xx + yy),
    )
}

/// Rotation vector of a unit quaternion (principal value, |theta| <= pi).
pub fn quat_log(q: &Quat) -> Vec3 {
    let (w, v) = if q.w < 0.0 { (-q.w, -q.imag()) } else { (q.w, q.imag()) };
    let sn = v.norm();
    if sn < 1e-300 {
        return Vec3::zeros();
    }
    let angle = 2.0 * sn.atan2(w);
    v * (angle / sn)
}

/// `m v` for a real matrix and a kernel vector.
#[inline(always)]
pub fn mat_vec<T: Real>(m: &Mat3, v: &Vector3<T>) -> Vector3<T> {
    Vector3::new(
        v.x.scale(m[(0, 0)]) + v.y.scale(m[(0, 1)]) + v.z.scale(m[(0, 2)]),
        v.x.scale(m[(1, 0)]) + v.y.scale(m[(1, 1)]) + v.z.scale(m[(1, 2)]),
        v.x.scale(m[(2, 0)]) + v.y.scale(m[(2, 1)]) + v.z.scale(m[(2, 2)]),
    )
}

/// `v * x` for a kernel vector and a real number.
#[inline(always)]
pub fn vscale<T: Real>(v: &Vector3<T>, x: f64) -> Vector3<T> {
    Vector3::new(v.x.scale(x), v.y.scale(x), v.z.scale(x))
}

/// The rotation-vector operators applied to vectors without forming matrices:
/// with `w = theta x` and the coefficients `(a, b, c)` of `rot_coefficients(|theta|^2)`,
/// `Lambda v = v + a w v + b w^2 v`, `Lambda^T v = v - a w v + b w^2 v`,
/// `J_r v = v - b w v + c w^2 v`, and the midpoint operators `S v = v + b w^2 v`,
/// `B v = v + c w^2 v`.
#[derive(Clone, Copy, Debug)]
pub struct RotOps<T: Real> {
    pub theta: Vector3<T>,
    pub a: T,
    pub b: T,
    pub c: T,
}

impl<T: Real> RotOps<T> {
    #[inline(always)]
    pub fn new(theta: Vector3<T>) -> Self {
        let (a, b, c) = rot_coefficients(theta.dot(&theta));
        RotOps { theta, a, b, c }
    }
    #[inline(always)]
    fn parts(&self, v: &Vector3<T>) -> (Vector3<T>, Vector3<T>) {
        let w1 = self.theta.cross(v);
        let w2 = self.theta.cross(&w1);
        (w1, w2)
    }
    /// `Lambda(theta) v`.
    #[inline(always)]
    pub fn lam(&self, v: &Vector3<T>) -> Vector3<T> {
        let (w1, w2) = self.parts(v);
        v + w1 * self.a + w2 * self.b
    }
    /// `Lambda(theta)^T v`.
    #[inline(always)]
    pub fn lam_t(&self, v: &Vector3<T>) -> Vector3<T> {
        let (w1, w2) = self.parts(v);
        v - w1 * self.a + w2 * self.b
    }
    /// `J_r(theta) v`.
    #[inline(always)]
    pub fn jr(&self, v: &Vector3<T>) -> Vector3<T> {
        let (w1, w2) = self.parts(v);
        v - w1 * self.b + w2 * self.c
    }
    /// `S v = (Lambda + Lambda^T)/2 v`.
    #[inline(always)]
    pub fn sym_lam(&self, v: &Vector3<T>) -> Vector3<T> {
        let (_, w2) = self.parts(v);
        v + w2 * self.b
    }
    /// `B v = sym(J_r) v`.
    #[inline(always)]
    pub fn sym_jr(&self, v: &Vector3<T>) -> Vector3<T> {
        let (_, w2) = self.parts(v);
        v + w2 * self.c
    }
}

/// `f64::max(m, x)` of a running maximum `m` that is never NaN, in one comparison: `x` where it
/// is larger, else `m` (a NaN `x` leaves `m`, as `f64::max` ignores it).
#[inline(always)]
pub fn larger(m: f64, x: f64) -> f64 {
    if x > m {
        x
    } else {
        m
    }
}

/// Converts a real 3-vector into one of the kernel scalar type.
#[inline]
pub fn lift<T: Real>(v: &Vec3) -> Vector3<T> {
    Vector3::new(T::c(v.x), T::c(v.y), T::c(v.z))
}

/// A lane scalar of the plain midpoint kernel: `f64` (one integration point) or [`F2`] (two
/// points in the two lanes of an SSE2 register, every operation lane by lane, so that each lane
/// gets the values of the `f64` evaluation).
pub trait Lane:
    nalgebra::Scalar + Copy + Zero + One + ClosedAddAssign + ClosedSubAssign + ClosedMulAssign + Neg<Output = Self>
{
    /// The number of lanes.
    const N: usize;
    /// `x` in every lane.
    fn splat(x: f64) -> Self;
    /// Lane i from `f(i)`.
    fn from_lanes(f: impl FnMut(usize) -> f64) -> Self;
    /// The value of lane i.
    fn lane(self, i: usize) -> f64;
}

impl Lane for f64 {
    const N: usize = 1;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn from_lanes(mut f: impl FnMut(usize) -> f64) -> Self {
        f(0)
    }
    #[inline(always)]
    fn lane(self, _: usize) -> f64 {
        self
    }
}

/// Two `f64` lanes (see [`Lane`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(16))]
pub struct F2(pub [f64; 2]);

macro_rules! f2_op {
    ($tr:ident, $f:ident, $atr:ident, $af:ident, $op:tt) => {
        impl $tr for F2 {
            type Output = F2;
            #[inline(always)]
            fn $f(self, o: F2) -> F2 {
                F2([self.0[0] $op o.0[0], self.0[1] $op o.0[1]])
            }
        }
        impl $atr for F2 {
            #[inline(always)]
            fn $af(&mut self, o: F2) {
                *self = *self $op o;
            }
        }
    };
}
f2_op!(Add, add, AddAssign, add_assign, +);
f2_op!(Sub, sub, SubAssign, sub_assign, -);
f2_op!(Mul, mul, MulAssign, mul_assign, *);

impl Neg for F2 {
    type Output = F2;
    #[inline(always)]
    fn neg(self) -> F2 {
        F2([-self.0[0], -self.0[1]])
    }
}
impl Zero for F2 {
    #[inline(always)]
    fn zero() -> Self {
        F2([0.0; 2])
    }
    fn is_zero(&self) -> bool {
        self.0 == [0.0; 2]
    }
}
impl One for F2 {
    #[inline(always)]
    fn one() -> Self {
        F2([1.0; 2])
    }
}
impl Lane for F2 {
    const N: usize = 2;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        F2([x; 2])
    }
    #[inline(always)]
    fn from_lanes(mut f: impl FnMut(usize) -> f64) -> Self {
        F2([f(0), f(1)])
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f64 {
        self.0[i]
    }
}

/// `[v]x` of a lane vector.
#[inline(always)]
pub fn skew_lanes<T: Lane>(v: &Vector3<T>) -> Matrix3<T> {
    let z = T::zero();
    Matrix3::new(z, -v.z, v.y, v.z, z, -v.x, -v.y, v.x, z)
}

/// `[v]x m` as the cross products of `v` with the columns of `m`: for finite entries the same
/// values as `skew(v) * m` up to the sign of a zero (each entry of that product is a sum of two
/// products and an exact zero), at a third fewer operations (docs/theory.md (1.6b)).
#[inline(always)]
pub fn skew_times<T: Lane>(v: &Vector3<T>, m: &Matrix3<T>) -> Matrix3<T> {
    let col = |j: usize| v.cross(&Vector3::new(m[(0, j)], m[(1, j)], m[(2, j)]));
    Matrix3::from_columns(&[col(0), col(1), col(2)])
}

/// `a b` of two 3x3 matrices, written out: entry (i, j) is `(a_i0 b_0j + a_i1 b_1j) + a_i2 b_2j`,
/// the sums in the order of nalgebra's product (the same values), without its loops.
#[inline(always)]
pub fn mul3<T: Lane>(a: &Matrix3<T>, b: &Matrix3<T>) -> Matrix3<T> {
    Matrix3::from_fn(|i, j| a[(i, 0)] * b[(0, j)] + a[(i, 1)] * b[(1, j)] + a[(i, 2)] * b[(2, j)])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rand_vec(seed: &mut u64, scale: f64) -> Vec3 {
        let mut next = || {
            *seed ^= *seed << 13;
            *seed ^= *seed >> 7;
            *seed ^= *seed << 17;
            (*seed as f64 / u64::MAX as f64) * 2.0 - 1.0
        };
        Vec3::new(next(), next(), next()) * scale
    }

    #[test]
    fn exp_matches_matrix_and_is_unit() {
        let mut seed = 0x9e3779b97f4a7c15;
        for scale in [1e-9, 1e-4, 0.05, 0.3, 1.0, 2.5, 3.1] {
            for _ in 0..20 {
                let th = rand_vec(&mut seed, scale);
                if th.norm() > 3.1 {
                    continue;
                }
                let q = quat_exp(&th);
                assert!((q.norm() - 1.0).abs() < 1e-15, "norm {}", q.norm());
                let d = rot(&q) - exp_map_matrix(&th);
                assert!(d.norm() < 1e-14, "exp vs Rodrigues {}", d.norm());
                // log inverts exp for |theta| < pi
                assert!((quat_log(&q) - th).norm() < 1e-12 * (1.0 + th.norm()));
            }
        }
    }

    #[test]
    fn coefficients_are_continuous_at_series_limit() {
        let below = rot_coefficients(SERIES_LIMIT * (1.0 - 1e-15));
        let above = rot_coefficients(SERIES_LIMIT * (1.0 + 1e-15));
        assert!((below.0 - above.0).abs() < 1e-15);
        assert!((below.1 - above.1).abs() < 1e-15);
        assert!((below.2 - above.2).abs() < 1e-15);
        // derivative of the coefficients too (dual numbers): smooth across the branch
        let db = rot_coefficients(Dual::<1>::variable(SERIES_LIMIT * (1.0 - 1e-15), 0));
        let da = rot_coefficients(Dual::<1>::variable(SERIES_LIMIT * (1.0 + 1e-15), 0));
        assert!((db.0.eps[0] - da.0.eps[0]).abs() < 1e-12);
        assert!((db.1.eps[0] - da.1.eps[0]).abs() < 1e-12);
        assert!((db.2.eps[0] - da.2.eps[0]).abs() < 1e-11);
    }

    /// The slopes of the series branch (f64 Horner + chain rule) equal central differences of
    /// the values, and the dual values equal the f64 ones bit for bit.
    #[test]
    fn series_slopes_match_differences() {
        for s in [0.0, 1e-3, 0.3, 0.9] {
            let d = rot_coefficients(Dual::<1>::variable(s, 0));
            let f = rot_coefficients(s);
            assert_eq!((d.0.re, d.1.re, d.2.re), f);
            let e = 1e-6;
            let (p, m) = (rot_coefficients(s + e), rot_coefficients(s - e));
            for (slope, fd) in [
                (d.0.eps[0], (p.0 - m.0) / (2.0 * e)),
                (d.1.eps[0], (p.1 - m.1) / (2.0 * e)),
                (d.2.eps[0], (p.2 - m.2) / (2.0 * e)),
            ] {
                assert!((slope - fd).abs() < 1e-9, "s = {s}: {slope} vs {fd}");
            }
        }
    }

    /// `J_r(theta) theta'` is the material curvature of the field `Lambda(theta(x))`:
    /// `[K]x = Lambda^T dLambda/dx`. Checked at rotations near 1 rad, where `J_r` vs `J_r^T`
    /// or `Lambda` vs `Lambda^T` differ at O(1) (docs/theory.md (1.4) and section 9).
    #[test]
    fn right_tangent_gives_material_curvature() {
        let mut seed = 12345;
        for scale in [1e-3, 0.1, 1.0, 2.0] {
            let th = rand_vec(&mut seed, scale);
            let dth = rand_vec(&mut seed, 1.0);
            let h = 1e-6;
            let lp = exp_map_matrix(&(th + dth * h));
            let lm = exp_map_matrix(&(th - dth * h));
            let dl = (lp - lm) / (2.0 * h);
            let kx = exp_map_matrix(&th).transpose() * dl;
            let k = Vec3::new(kx[(2, 1)], kx[(0, 2)], kx[(1, 0)]);
            let k_exact = right_tangent(&th) * dth;
            assert!((k - k_exact).norm() < 1e-8, "scale {scale}: {}", (k - k_exact).norm());
            assert!((kx + kx.transpose()).norm() < 1e-8);
        }
    }

    #[test]
    fn left_integral_is_chord_of_arc() {
        // quarter circle of radius 2 bending about axis 3: chord (2, 2, 0)
        let k = Vec3::new(0.0, 0.0, 0.5);
        let s = std::f64::consts::PI;
        let chord = left_integral(&k, s) * Vec3::x();
        assert!((chord - Vec3::new(2.0, 2.0, 0.0)).norm() < 1e-14);
    }

    #[test]
    fn dual_derivatives_match_finite_differences() {
        let x0 = 0.7;
        let d = Dual::<1>::variable(x0, 0);
        let f = |x: Dual<1>| (x.sin() * x.cos() + x.sqrt()) / (x * x + Dual::constant(1.0));
        let g = |x: f64| (x.sin() * x.cos() + x.sqrt()) / (x * x + 1.0);
        let fd = (g(x0 + 1e-6) - g(x0 - 1e-6)) / 2e-6;
        assert!((f(d).eps[0] - fd).abs() < 1e-9);
    }
}
