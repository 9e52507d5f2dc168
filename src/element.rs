//! Integration-point kernels: strain update, stress resultants and the residual of the time
//! schemes and the static step (docs/theory.md sections 3, 4 and 5: kernels (3.7), (4.8) and the
//! static step), with their tangents (section 7). `assembly.rs` builds the element residual and
//! tangent from them.
//!
//! At an integration point the residual depends on the unknowns only through four local
//! vectors `u = (v̄, v̄', Ω̄, Ω̄')`, and the nodal residual of local node `a` is
//! `R_r^a = Σ_g w (I_a f0 + I_a' f1)`, `R_Θ^a = Σ_g w (I_a f2 + I_a' f3)`. The kernel maps
//! the 12 local inputs to the 12 numbers `f`; its exact 12x12 Jacobian is derived by hand for
//! every [`Scheme`] and checked against forward-mode dual numbers: the element tangent is
//! `Σ_g w G_a^T (df/du) G_b`. The kernels take the point's data ([`PointData`]) and its
//! cross-section ([`CrossSection`]: stress, constitutive tangent, inertia) as arguments.

use crate::math::{
    exp_map_matrix, lift, mat_vec, mul3, quat_exp, right_tangent, rot, rot_coefficients, skew, skew_lanes, skew_times, vscale,
    Dual, Lane, Mat3, Quat, Real, RotOps, Vec3, F2,
};
use crate::scheme::Scheme;
use crate::section::CrossSection;
use nalgebra::{Matrix3, Vector3};

/// Everything an integration point needs from the converged state at t_n and the model.
#[derive(Clone, Copy, Debug)]
pub struct PointData {
    /// R(q_g^n).
    pub rot_n: Mat3,
    /// r'_g^n (global).
    pub dr_n: Vec3,
    /// `R^{n T} r'^n` (material), `rot_n.transpose() * dr_n`: the part of the mid-step strain
    /// (4.4) that is constant over a step, computed once per step.
    pub g_n: Vec3,
    /// Gamma_g^n, K_g^n (material).
    pub gamma_n: Vec3,
    pub kappa_n: Vec3,
    /// Reference strains.
    pub gamma0: Vec3,
    pub kappa0: Vec3,
    /// Index of the point's cross-section in [`crate::model::BeamModel::sections`] (the
    /// kernels take the section itself as an argument).
    pub section: usize,
    /// Nodal history interpolated at the point: v^n, a^n (global), Omega^n, alpha^n (element
    /// frame).
    pub v_n: Vec3,
    pub a_n: Vec3,
    pub omega_n: Vec3,
    pub alpha_n: Vec3,
    /// Distributed force per length (global).
    pub n_ext: Vec3,
    /// Gravitational acceleration (global): with an offset centre of mass it also makes the
    /// moment `c x R^T rhoA g` per length.
    pub gravity: Vec3,
    /// Line loads other than the dead force (which is in `n_ext`): dead moment per length
    /// (global), follower force and moment per length (material); `line_loaded` when any is
    /// nonzero (the general kernel path then).
    pub m_ext: Vec3,
    pub nf_ext: Vec3,
    pub mf_ext: Vec3,
    pub line_loaded: bool,
    /// Kelvin-Voigt damping time constant (uniform damping; 0 with per-strain damping, which
    /// the section carries).
    pub eta: f64,
}

/// Kernel output: the four residual vectors `f0..f3` (see the module doc).
pub type PointForces<T> = [Vector3<T>; 4];

/// Residual vectors of one integration point for local inputs `u = (v̄, v̄', Ω̄, Ω̄')`.
///
/// Written with vector operators only ([`RotOps`]: no 3x3 products of kernel scalars), so that
/// its dual-number evaluation stays cheap.
///
/// The plain midpoint path (the default scene's) is inlined into the caller, the others are
/// called ([`other_residual`]).
#[inline(always)]
pub fn point_residual<T: Real>(d: &PointData, s: &CrossSection, kind: Scheme, h: f64, u: &[Vector3<T>; 4]) -> PointForces<T> {
    if kind == Scheme::Midpoint && plain(d, s) {
        residual::<T, false>(d, s, Scheme::Midpoint, h, u)
    } else {
        other_residual(d, s, kind, h, u)
    }
}

/// [`point_residual`] of every point but a plain one of the midpoint scheme (out of line).
#[inline(never)]
fn other_residual<T: Real>(d: &PointData, s: &CrossSection, kind: Scheme, h: f64, u: &[Vector3<T>; 4]) -> PointForces<T> {
    if plain(d, s) {
        residual::<T, false>(d, s, kind, h, u)
    } else {
        residual::<T, true>(d, s, kind, h, u)
    }
}

/// Whether a point takes the plain path: plain section, no line load but a dead force.
#[inline(always)]
pub fn plain(d: &PointData, s: &CrossSection) -> bool {
    s.is_plain() && !d.line_loaded
}

/// [`point_residual`]; `GENERAL = false` is the plain section (no coupled terms' code).
#[inline(always)]
fn residual<T: Real, const GENERAL: bool>(
    d: &PointData,
    s: &CrossSection,
    kind: Scheme,
    h: f64,
    u: &[Vector3<T>; 4],
) -> PointForces<T> {
    let [vb, dvb, ob, dob] = u;
    let rt_n = d.rot_n.transpose();
    match kind {
        Scheme::BetaGamma { .. } | Scheme::Static => {
            // docs/theory.md (3.4)-(3.7): compatible update to t_{n+1}, equilibrium there.
            let op = RotOps::new(vscale(ob, h));
            let dr = lift::<T>(&d.dr_n) + vscale(dvb, h);
            let kappa = op.lam_t(&lift::<T>(&d.kappa_n)) + op.jr(&vscale(dob, h));
            let gamma = op.lam_t(&mat_vec(&rt_n, &dr));
            let mut eg = gamma - lift::<T>(&d.gamma0);
            let mut ek = kappa - lift::<T>(&d.kappa0);
            if d.eta > 0.0 && kind != Scheme::Static {
                eg += vscale(&(gamma - lift::<T>(&d.gamma_n)), d.eta / h);
                ek += vscale(&(kappa - lift::<T>(&d.kappa_n)), d.eta / h);
            }
            let (mut n, mut m) = s.stress(&eg, &ek);
            if GENERAL && s.damping_matrix.is_some() && kind != Scheme::Static {
                // per-strain damping (1.8a), (3.6)
                let rg = vscale(&(gamma - lift::<T>(&d.gamma_n)), 1.0 / h);
                let rk = vscale(&(kappa - lift::<T>(&d.kappa_n)), 1.0 / h);
                if let Some((dn, dm)) = s.damping_stress(&rg, &rk) {
                    n += dn;
                    m += dm;
                }
            }
            let f1 = mat_vec(&d.rot_n, &op.lam(&n));
            let f3 = m;
            let mut f2 = n.cross(&gamma) + m.cross(&kappa);
            let mut f0 = -lift::<T>(&d.n_ext);
            if let Scheme::BetaGamma { beta, gamma: gm } = kind {
                let bg = 1.0 / (beta * gm * h);
                let acc = lift::<T>(&(d.a_n * ((gm - 1.0) / gm) - d.v_n * bg)) + vscale(vb, bg);
                let om = lift::<T>(&(d.omega_n * ((beta - 1.0) / beta))) + vscale(ob, 1.0 / beta);
                let alpha = lift::<T>(&(d.alpha_n * ((gm - 1.0) / gm) - d.omega_n * bg)) + vscale(ob, bg);
                f0 += vscale(&acc, s.rho_a());
                f2 += s.inertia_times(&alpha) + om.cross(&s.inertia_times(&om));
                if let Some(c) = s.offset().filter(|_| GENERAL) {
                    // offset centre of mass (3.7a): f0 += m R_{n+1} (alpha x c + om x (om x c)),
                    // f2 += m c x R_{n+1}^T (a - g)
                    let cl = lift::<T>(&c);
                    let y = alpha.cross(&cl) + om.cross(&om.cross(&cl));
                    f0 += vscale(&mat_vec(&d.rot_n, &op.lam(&y)), s.rho_a());
                    let u = mat_vec(&rt_n, &acc) - lift::<T>(&(rt_n * d.gravity));
                    f2 += vscale(&cl.cross(&op.lam_t(&u)), s.rho_a());
                }
            } else if let Some(c) = s.offset().filter(|_| GENERAL) {
                // static: the moment of gravity at the centre of mass (3.7a)
                let u = lift::<T>(&(rt_n * d.gravity));
                f2 -= vscale(&lift::<T>(&c).cross(&op.lam_t(&u)), s.rho_a());
            }
            if GENERAL && d.line_loaded {
                // line loads (3.8a): follower force in the frame at t_{n+1}, dead moment pulled back
                f0 -= mat_vec(&d.rot_n, &op.lam(&lift::<T>(&d.nf_ext)));
                f2 -= op.lam_t(&lift::<T>(&(rt_n * d.m_ext))) + lift::<T>(&d.mf_ext);
            }
            [f0, f1, f2, f3]
        }
        Scheme::Midpoint => {
            // docs/theory.md (4.2)-(4.8): exactly compatible rate form about the mid-step.
            let op = RotOps::new(vscale(ob, 0.5 * h));
            let dpsi = vscale(dob, 0.5 * h);
            let gamma_n = lift::<T>(&d.gamma_n);
            let kappa_n = lift::<T>(&d.kappa_n);
            // Gamma^{n+1/2} = Lambda_h^T R_n^T (r'^n + h/2 v̄')
            let rt_dvb = op.lam_t(&mat_vec(&rt_n, dvb));
            let gh = op.lam_t(&lift::<T>(&d.g_n)) + vscale(&rt_dvb, 0.5 * h);
            let kh = op.lam_t(&kappa_n) + op.jr(&dpsi);
            let gamma1 = gamma_n + vscale(&(op.sym_lam(&rt_dvb) + gh.cross(ob) * op.a), h);
            let kappa1 = kappa_n + vscale(&(op.sym_jr(dob) + kh.cross(ob) * op.a), h);
            let mut eg = vscale(&(gamma1 + gamma_n), 0.5) - lift::<T>(&d.gamma0);
            let mut ek = vscale(&(kappa1 + kappa_n), 0.5) - lift::<T>(&d.kappa0);
            if d.eta > 0.0 {
                eg += vscale(&(gamma1 - gamma_n), d.eta / h);
                ek += vscale(&(kappa1 - kappa_n), d.eta / h);
            }
            let (mut n, mut m) = s.stress(&eg, &ek);
            // per-strain damping (1.8a), (4.7)
            if GENERAL && s.damping_matrix.is_some() {
                let rg = vscale(&(gamma1 - gamma_n), 1.0 / h);
                let rk = vscale(&(kappa1 - kappa_n), 1.0 / h);
                if let Some((dn, dm)) = s.damping_stress(&rg, &rk) {
                    n += dn;
                    m += dm;
                }
            }
            let mut f0 = vscale(&(vb - lift::<T>(&d.v_n)), 2.0 * s.rho_a()) - lift::<T>(&(d.n_ext * h));
            let f1 = vscale(&mat_vec(&d.rot_n, &op.lam(&op.sym_lam(&n))), h);
            let jo = s.inertia_cm_times(ob);
            let mut f2 = vscale(&s.inertia_cm_times(&(ob - lift::<T>(&d.omega_n))), 2.0)
                + vscale(&ob.cross(&jo), h)
                + (n.cross(&gh) + m.cross(&kh)) * op.a.scale(h);
            if let Some(c) = s.offset().filter(|_| GENERAL) {
                // offset centre of mass (4.8a): w = v + R (Omega x c) the velocity of the
                // centre of mass, f0 += m (R_{n+1} (Omega^{n+1} x c) - R_n (Omega^n x c)),
                // f2 += m c x S e + m h/2 a ((Ω̄ - Omega^n) x c) x e - h m a c x Lambda_h^T R_n^T g,
                // e = Lambda_h^T R_n^T (w^{n+1} - w^n)
                let rho = s.rho_a();
                let cl = lift::<T>(&c);
                let z = (vscale(ob, 2.0) - lift::<T>(&d.omega_n)).cross(&cl);
                let r1z = mat_vec(&d.rot_n, &op.lam(&op.lam(&z)));
                let dy = r1z - lift::<T>(&(d.rot_n * d.omega_n.cross(&c)));
                f0 += vscale(&dy, rho);
                let dw = vscale(&(vb - lift::<T>(&d.v_n)), 2.0) + dy;
                let e = op.lam_t(&mat_vec(&rt_n, &dw));
                let p = (ob - lift::<T>(&d.omega_n)).cross(&cl);
                let gl = op.lam_t(&lift::<T>(&(rt_n * d.gravity)));
                f2 += vscale(&cl.cross(&op.sym_lam(&e)), rho) + p.cross(&e) * op.a.scale(0.5 * h * rho)
                    - cl.cross(&gl) * op.a.scale(h * rho);
            }
            if GENERAL && d.line_loaded {
                // line loads (4.9a): the mid-step frame
                f0 -= vscale(&mat_vec(&d.rot_n, &op.lam(&lift::<T>(&d.nf_ext))), h);
                f2 -= vscale(&op.lam_t(&lift::<T>(&(rt_n * d.m_ext))), h) + lift::<T>(&(d.mf_ext * h));
            }
            let f3 = vscale(&op.sym_jr(&m), h);
            [f0, f1, f2, f3]
        }
    }
}

/// `d(O v)/d psi` of a rotation-vector operator `O v = v + alpha W v + beta W^2 v` (`W = [psi]x`,
/// `alpha`, `beta` functions of `s = psi.psi` with slopes `alpha_s`, `beta_s`) at a fixed `v`:
/// `(W v) 2 alpha_s psi^T + (W^2 v) 2 beta_s psi^T - alpha [v]x - beta ([W v]x + W [v]x)`,
/// docs/theory.md (1.6).
///
/// Evaluated without 3x3 products: `[W v]x + W [v]x = 2 v psi^T - psi v^T - (psi.v) I` (from
/// `[a x b]x = b a^T - a b^T` and `[a]x [b]x = b a^T - (a.b) I`), so the Jacobian is
/// `p psi^T + beta psi v^T + beta (psi.v) I - alpha [v]x` with
/// `p = 2 alpha_s W v + 2 beta_s W^2 v - 2 beta v` (docs/theory.md (1.6a)).
#[inline]
pub(crate) fn op_dpsi(psi: &Vec3, alpha: (f64, f64), beta: (f64, f64), v: &Vec3) -> Mat3 {
    dpsi_lanes::<f64>(psi, alpha, beta, v)
}

/// The frame-dependent term of a point load at a node turned by `theta` within the step
/// (docs/theory.md (3.8), (4.9)): a follower force `R_n Lambda(theta) f` or a dead moment
/// `Lambda(theta)^T R_n^T m` (the other part of the load does not depend on the unknowns), and,
/// if `tangent`, its derivative in `theta`: `R_n D_Lambda(theta; f)` or `D_{Lambda^T}(theta;
/// R_n^T m)` ((1.6), (7.21)). Vector operators and (1.6a): no 3x3 products.
///
/// Without the tangent the coefficients' slopes are not needed: a dual number without
/// derivatives (`Dual<0>`) gives the values of the `Dual<1>` coefficients bit for bit (the same
/// operations on the values) without the slopes' series.
#[inline]
pub fn point_load_term(rn: &Mat3, theta: &Vec3, follower: bool, v: &Vec3, tangent: bool) -> (Vec3, Option<Mat3>) {
    let s = theta.dot(theta);
    let (a, a_s, b, b_s) = if tangent {
        let (ca, cb, _) = rot_coefficients(Dual::<1>::variable(s, 0));
        (ca.re, ca.eps[0], cb.re, cb.eps[0])
    } else {
        let (ca, cb, _) = rot_coefficients(Dual::<0>::constant(s));
        (ca.re, 0.0, cb.re, 0.0)
    };
    if follower {
        let w1 = theta.cross(v);
        let w2 = theta.cross(&w1);
        let term = rn * (v + w1 * a + w2 * b);
        (term, tangent.then(|| rn * op_dpsi(theta, (a, a_s), (b, b_s), v)))
    } else {
        let x = rn.transpose() * v;
        let w1 = theta.cross(&x);
        let w2 = theta.cross(&w1);
        let term = x - w1 * a + w2 * b;
        (term, tangent.then(|| op_dpsi(theta, (-a, -a_s), (b, b_s), &x)))
    }
}

/// Hand-derived Jacobian of the midpoint kernel (docs/theory.md section 7.3, eqs. (7.9)-(7.20))
/// with respect to `(v̄', Ω̄, Ω̄')`: rows f1, f2, f3, columns v̄', Ω̄, Ω̄' (3x3 blocks). The same
/// intermediate quantities as [`point_residual`] in `f64`, differentiated by the chain rule
/// through the operators `Lambda^T`, `J_r`, `S`, `B`, `Lambda` of `psi = h Ω̄ / 2`; checked against
/// the dual-number Jacobian in the tests.
///
/// This is the general section's (coupled stiffness, per-strain damping, an offset centre of
/// mass, line loads other than a dead force); the plain section's is [`midpoint_plain`], which
/// also returns the residual vectors.
#[inline(always)]
fn midpoint_tangent(
    d: &PointData,
    s: &CrossSection,
    h: f64,
    u: &[Vec3; 4],
    inertial: &mut Option<(Mat3, Mat3)>,
) -> [[Mat3; 3]; 3] {
    let [vb, dvb, ob, dob] = u;
    let hh = 0.5 * h;
    let psi = ob * hh;
    // coefficients and their slopes in s = psi.psi
    let (ca, cb, cc) = rot_coefficients(Dual::<1>::variable(psi.dot(&psi), 0));
    let (a, a_s) = (ca.re, ca.eps[0]);
    let (b, b_s) = (cb.re, cb.eps[0]);
    let (c, c_s) = (cc.re, cc.eps[0]);
    let w = skew(&psi);
    let w2 = skew_times(&psi, &w);
    let i3 = Mat3::identity();
    let lam_t = i3 - w * a + w2 * b;
    let lam = i3 + w * a + w2 * b;
    let jr = i3 - w * b + w2 * c;
    let sm = i3 + w2 * b;
    let bm = i3 + w2 * c;
    let (op_lam_t, op_lam, op_jr, op_s, op_b) = ((-a, -a_s), (a, a_s), (-b, -b_s), (0.0, 0.0), (0.0, 0.0));
    let rt_n = d.rot_n.transpose();
    // da/dΩ̄ (row)
    let ga = psi.transpose() * (2.0 * a_s * hh);
    // rt_dvb = Lambda^T R_n^T v̄'
    let q = rt_n * dvb;
    let rt_dvb = lam_t * q;
    let drt_p = mul3(&lam_t, &rt_n);
    let drt_w = op_dpsi(&psi, op_lam_t, (b, b_s), &q) * hh;
    // gh = Lambda^T g0 + h/2 rt_dvb
    let g0 = d.g_n;
    let gh = lam_t * g0 + rt_dvb * hh;
    let dgh_p = drt_p * hh;
    let dgh_w = op_dpsi(&psi, op_lam_t, (b, b_s), &g0) * hh + drt_w * hh;
    // kh = Lambda^T K^n + J_r psi'
    let dpsi = dob * hh;
    let kh = lam_t * d.kappa_n + jr * dpsi;
    let dkh_k = jr * hh;
    let dkh_w = (op_dpsi(&psi, op_lam_t, (b, b_s), &d.kappa_n) + op_dpsi(&psi, op_jr, (c, c_s), &dpsi)) * hh;
    let gamma1 = d.gamma_n + (sm * rt_dvb + gh.cross(ob) * a) * h;
    let kappa1 = d.kappa_n + (bm * dob + kh.cross(ob) * a) * h;
    // Gamma^{n+1}, K^{n+1}
    let dg1_p = (mul3(&sm, &drt_p) - skew_times(ob, &dgh_p) * a) * h;
    let dg1_w = (mul3(&sm, &drt_w) + op_dpsi(&psi, op_s, (b, b_s), &rt_dvb) * hh + gh.cross(ob) * ga
        - skew_times(ob, &dgh_w) * a
        + skew(&(gh * a)))
        * h;
    let dk1_k = (bm - skew_times(ob, &dkh_k) * a) * h;
    let dk1_w = (op_dpsi(&psi, op_b, (c, c_s), dob) * hh + kh.cross(ob) * ga - skew_times(ob, &dkh_w) * a + skew(&(kh * a))) * h;
    // stress resultants
    let fac = if d.eta > 0.0 { 0.5 + d.eta / h } else { 0.5 };
    let mut eg = (gamma1 + d.gamma_n) * 0.5 - d.gamma0;
    let mut ek = (kappa1 + d.kappa_n) * 0.5 - d.kappa0;
    if d.eta > 0.0 {
        eg += (gamma1 - d.gamma_n) * (d.eta / h);
        ek += (kappa1 - d.kappa_n) * (d.eta / h);
    }
    let (mut n, mut m) = s.stress_f64(&eg, &ek);
    let t = match &s.damping_matrix {
        Some(dmat) => {
            let (dn, dm) = six_rates(dmat, &gamma1, &d.gamma_n, &kappa1, &d.kappa_n, h);
            n += dn;
            m += dm;
            s.stress_tangent_damped(0.5, 1.0 / h, dmat)
        }
        _ => s.stress_tangent(fac),
    };
    let (cn, cm) = (t.nn, t.mm);
    let dn_p = tangent_times::<true>(&cn, &dg1_p);
    let mut dn_w = tangent_times::<true>(&cn, &dg1_w);
    let dm_k = tangent_times::<true>(&cm, &dk1_k);
    let mut dm_w = tangent_times::<true>(&cm, &dk1_w);
    // coupled sections: dN/dK and dM/dGamma (dN/dΩ̄', dM/dv̄')
    let cross = t.coupling.map(|(nm, mn)| {
        dn_w += nm * dk1_w;
        dm_w += mn * dg1_w;
        (nm * dk1_k, mn * dg1_p)
    });
    // f1 = h R_n Lambda S n
    let y = sm * n;
    let hr = d.rot_n * h;
    let lam_s = mul3(&lam, &sm);
    let df1_p = mul3(&hr, &mul3(&lam_s, &dn_p));
    let df1_w = mul3(
        &hr,
        &(mul3(&lam_s, &dn_w) + mul3(&lam, &op_dpsi(&psi, op_s, (b, b_s), &n)) * hh + op_dpsi(&psi, op_lam, (b, b_s), &y) * hh),
    );
    // f2 = 2 J_c (Ω̄ - Ω^n) + h Ω̄ x J_c Ω̄ + h a (n x gh + m x kh)
    let jm = s.inertia_cm_matrix();
    let jo = s.inertia_cm_times(ob);
    let ha = h * a;
    let mut df2_p = (skew_times(&n, &dgh_p) - skew_times(&gh, &dn_p)) * ha;
    let mut df2_k = (skew_times(&m, &dkh_k) - skew_times(&kh, &dm_k)) * ha;
    let df2_w = (skew_times(&n, &dgh_w) - skew_times(&gh, &dn_w) + skew_times(&m, &dkh_w) - skew_times(&kh, &dm_w)) * ha
        + (n.cross(&gh) + m.cross(&kh)) * ga * h
        + jm * 2.0
        + (skew_times(ob, &jm) - skew(&jo)) * h;
    // f3 = h B m
    let df3_k = mul3(&bm, &dm_k) * h;
    let df3_w = (mul3(&bm, &dm_w) + op_dpsi(&psi, op_b, (c, c_s), &m) * hh) * h;
    let mut blocks = [[df1_p, df1_w, Mat3::zeros()], [df2_p, df2_w, df2_k], [Mat3::zeros(), df3_w, df3_k]];
    if let Some((dn_k, dm_p)) = cross {
        blocks[0][2] = hr * (lam_s * dn_k);
        df2_p -= skew_times(&kh, &dm_p) * ha;
        df2_k -= skew_times(&gh, &dn_k) * ha;
        blocks[1][0] = df2_p;
        blocks[1][2] = df2_k;
        blocks[2][0] = bm * dm_p * h;
    }
    // offset centre of mass (4.8a), its tangent (7.20a)
    *inertial = s.offset().map(|cv| {
        let rho = s.rho_a();
        let sc = skew(&cv);
        let z = (ob * 2.0 - d.omega_n).cross(&cv);
        let lz = lam * z;
        let r1 = d.rot_n * lam * lam;
        let dy = d.rot_n * (lam * lz) - d.rot_n * d.omega_n.cross(&cv);
        let ddw_w =
            d.rot_n * (op_dpsi(&psi, op_lam, (b, b_s), &lz) + lam * op_dpsi(&psi, op_lam, (b, b_s), &z)) * hh - r1 * sc * 2.0;
        let dw = (vb - d.v_n) * 2.0 + dy;
        let g = rt_n * dw;
        let e = lam_t * g;
        let de_v = lam_t * rt_n * 2.0;
        let de_w = lam_t * rt_n * ddw_w + op_dpsi(&psi, op_lam_t, (b, b_s), &g) * hh;
        let dse_v = sm * de_v;
        let dse_w = sm * de_w + op_dpsi(&psi, op_s, (b, b_s), &e) * hh;
        let p = (ob - d.omega_n).cross(&cv);
        let sp = skew(&p);
        let k2 = 0.5 * h * rho;
        let gn = rt_n * d.gravity;
        let gl = lam_t * gn;
        let df2_v = sc * dse_v * rho + sp * de_v * (k2 * a);
        let df2x_w = sc * dse_w * rho + (p.cross(&e) * ga + (skew(&e) * sc + sp * de_w) * a) * k2
            - sc * (gl * ga + op_dpsi(&psi, op_lam_t, (b, b_s), &gn) * (hh * a)) * (h * rho);
        blocks[1][1] += df2x_w;
        (ddw_w * rho, df2_v)
    });
    if d.line_loaded {
        // line loads (4.9a), their tangent (7.21a)
        let f0w = -(d.rot_n * op_dpsi(&psi, op_lam, (b, b_s), &d.nf_ext)) * (h * hh);
        blocks[1][1] -= op_dpsi(&psi, op_lam_t, (b, b_s), &(rt_n * d.m_ext)) * (h * hh);
        *inertial = Some(match inertial.take() {
            Some((a0, c0)) => (a0 + f0w, c0),
            None => (f0w, Mat3::zeros()),
        });
    }
    blocks
}

/// An integration point of the plain midpoint kernel: its data, section and local inputs.
pub type PlainPoint<'a> = (&'a PointData, &'a CrossSection, &'a [Vec3; 4]);

/// `f(point)` of every point in its lane.
#[inline(always)]
fn lanes_v<L: Lane>(pts: &[PlainPoint], f: impl Fn(&PlainPoint) -> Vec3) -> Vector3<L> {
    Vector3::new(L::from_lanes(|i| f(&pts[i])[0]), L::from_lanes(|i| f(&pts[i])[1]), L::from_lanes(|i| f(&pts[i])[2]))
}

/// `f(point)` of every point in its lane.
#[inline(always)]
fn lanes_s<L: Lane>(pts: &[PlainPoint], f: impl Fn(&PlainPoint) -> f64) -> L {
    L::from_lanes(|i| f(&pts[i]))
}

/// The diagonals of a plain section's stiffness `(n, m)`, its mass and the diagonal of its
/// inertia (about the centre of mass, which is on the reference line). Only plain sections
/// reach the plain kernel ([`plain`]); were another one to, its couplings would be lost, so it
/// gets NaN instead and the step fails rather than give a wrong answer.
#[inline(always)]
fn plain_constants(s: &CrossSection) -> (Vec3, Vec3, f64, Vec3) {
    let nan = Vec3::repeat(f64::NAN);
    s.plain_diagonals().unwrap_or((nan, nan, f64::NAN, nan))
}

/// The plain section's midpoint kernel (diagonal stiffness, uniform damping, centre of mass on
/// the reference line; docs/theory.md (4.8) and its Jacobian (7.9)-(7.20)) of `L::N` points at
/// once, one per lane of `L` (`f64`: one point; [`F2`]: two, whose `eta > 0` must agree): the
/// residual vectors and the Jacobian's blocks of f1..f3 over (v̄', Ω̄, Ω̄') (`d f1 / d Ω̄'` and
/// `d f3 / d v̄'` zero). The operations of [`midpoint_tangent`] without its coupled terms, the
/// same in every lane, so each lane's values are those of the one-point evaluation.
#[inline(always)]
fn midpoint_plain<L: Lane>(pts: &[PlainPoint], h: f64) -> ([Vector3<L>; 4], [[Matrix3<L>; 3]; 3]) {
    let k = L::splat;
    let vb = lanes_v::<L>(pts, |p| p.2[0]);
    let dvb = lanes_v::<L>(pts, |p| p.2[1]);
    let ob = lanes_v::<L>(pts, |p| p.2[2]);
    let dob = lanes_v::<L>(pts, |p| p.2[3]);
    let rot_n = Matrix3::from_fn(|r, c| L::from_lanes(|i| pts[i].0.rot_n[(r, c)]));
    let g0 = lanes_v::<L>(pts, |p| p.0.g_n);
    let gamma_n = lanes_v::<L>(pts, |p| p.0.gamma_n);
    let kappa_n = lanes_v::<L>(pts, |p| p.0.kappa_n);
    let gamma0 = lanes_v::<L>(pts, |p| p.0.gamma0);
    let kappa0 = lanes_v::<L>(pts, |p| p.0.kappa0);
    let v_n = lanes_v::<L>(pts, |p| p.0.v_n);
    let omega_n = lanes_v::<L>(pts, |p| p.0.omega_n);
    let n_ext = lanes_v::<L>(pts, |p| p.0.n_ext);
    let cn_d = lanes_v::<L>(pts, |p| plain_constants(p.1).0);
    let cm_d = lanes_v::<L>(pts, |p| plain_constants(p.1).1);
    let rho_a = lanes_s::<L>(pts, |p| plain_constants(p.1).2);
    let j_d = lanes_v::<L>(pts, |p| plain_constants(p.1).3);
    let damped = pts[0].0.eta > 0.0;
    let eta_h = lanes_s::<L>(pts, |p| p.0.eta / h);
    let fac = lanes_s::<L>(pts, |p| if p.0.eta > 0.0 { 0.5 + p.0.eta / h } else { 0.5 });
    let hh = 0.5 * h;
    let psi = ob * k(hh);
    // coefficients and their slopes in s = psi.psi (per lane: the series or the closed form)
    let s2 = psi.dot(&psi);
    let c0 = rot_coefficients(Dual::<1>::variable(s2.lane(0), 0));
    let coef = [c0, if L::N > 1 { rot_coefficients(Dual::<1>::variable(s2.lane(1), 0)) } else { c0 }];
    let (a, a_s) = (L::from_lanes(|i| coef[i].0.re), L::from_lanes(|i| coef[i].0.eps[0]));
    let (b, b_s) = (L::from_lanes(|i| coef[i].1.re), L::from_lanes(|i| coef[i].1.eps[0]));
    let (c, c_s) = (L::from_lanes(|i| coef[i].2.re), L::from_lanes(|i| coef[i].2.eps[0]));
    let w = skew_lanes(&psi);
    let w2 = skew_times(&psi, &w);
    let i3 = Matrix3::<L>::identity();
    // `w a` as the skew of `psi a` (the same entries), `w^2 b`, `w^2 c` once for all operators
    let (wa, wb, w2b, w2c) = (skew_lanes(&(psi * a)), skew_lanes(&(psi * b)), w2 * b, w2 * c);
    let lam_t = i3 - wa + w2b;
    let lam = i3 + wa + w2b;
    let jr = i3 - wb + w2c;
    let sm = i3 + w2b;
    let bm = i3 + w2c;
    let (op_lam_t, op_lam, op_jr) = ((-a, -a_s), (a, a_s), (-b, -b_s));
    let rt_n = rot_n.transpose();
    // da/dΩ̄ (row)
    let ga = psi.transpose() * (k(2.0) * a_s * k(hh));
    // rt_dvb = Lambda^T R_n^T v̄'
    let q = rt_n * dvb;
    let rt_dvb = lam_t * q;
    let drt_p = mul3(&lam_t, &rt_n);
    let drt_w = dpsi_lanes(&psi, op_lam_t, (b, b_s), &q) * k(hh);
    // gh = Lambda^T g0 + h/2 rt_dvb
    let gh = lam_t * g0 + rt_dvb * k(hh);
    let dgh_p = drt_p * k(hh);
    let dgh_w = dpsi_lanes(&psi, op_lam_t, (b, b_s), &g0) * k(hh) + drt_w * k(hh);
    // kh = Lambda^T K^n + J_r psi'
    let dpsi = dob * k(hh);
    let kh = lam_t * kappa_n + jr * dpsi;
    let dkh_k = jr * k(hh);
    let dkh_w = (dpsi_lanes(&psi, op_lam_t, (b, b_s), &kappa_n) + dpsi_lanes(&psi, op_jr, (c, c_s), &dpsi)) * k(hh);
    let gamma1 = gamma_n + (sm * rt_dvb + gh.cross(&ob) * a) * k(h);
    let kappa1 = kappa_n + (bm * dob + kh.cross(&ob) * a) * k(h);
    // Gamma^{n+1}, K^{n+1}
    let dg1_p = (mul3(&sm, &drt_p) - skew_times(&ob, &dgh_p) * a) * k(h);
    let dg1_w = (mul3(&sm, &drt_w) + dpsi_sym_lanes(&psi, (b, b_s), &rt_dvb) * k(hh) + gh.cross(&ob) * ga
        - skew_times(&ob, &dgh_w) * a
        + skew_lanes(&(gh * a)))
        * k(h);
    let dk1_k = (bm - skew_times(&ob, &dkh_k) * a) * k(h);
    let dk1_w = (dpsi_sym_lanes(&psi, (c, c_s), &dob) * k(hh) + kh.cross(&ob) * ga - skew_times(&ob, &dkh_w) * a
        + skew_lanes(&(kh * a)))
        * k(h);
    // stress resultants
    let mut eg = (gamma1 + gamma_n) * k(0.5) - gamma0;
    let mut ek = (kappa1 + kappa_n) * k(0.5) - kappa0;
    if damped {
        eg += (gamma1 - gamma_n) * eta_h;
        ek += (kappa1 - kappa_n) * eta_h;
    }
    let (n, m) = (cn_d.component_mul(&eg), cm_d.component_mul(&ek));
    // the diagonal section tangent as a row scaling
    let (cn, cm) = (cn_d * fac, cm_d * fac);
    let rows = |d: &Vector3<L>, x: &Matrix3<L>| Matrix3::from_fn(|i, j| d[i] * x[(i, j)]);
    let dn_p = rows(&cn, &dg1_p);
    let dn_w = rows(&cn, &dg1_w);
    let dm_k = rows(&cm, &dk1_k);
    let dm_w = rows(&cm, &dk1_w);
    // f1 = h R_n Lambda S n
    let y = sm * n;
    let hr = rot_n * k(h);
    let lam_s = mul3(&lam, &sm);
    let df1_p = mul3(&hr, &mul3(&lam_s, &dn_p));
    let df1_w = mul3(
        &hr,
        &(mul3(&lam_s, &dn_w)
            + mul3(&lam, &dpsi_sym_lanes(&psi, (b, b_s), &n)) * k(hh)
            + dpsi_lanes(&psi, op_lam, (b, b_s), &y) * k(hh)),
    );
    // f2 = 2 J_c (Ω̄ - Ω^n) + h Ω̄ x J_c Ω̄ + h a (n x gh + m x kh)
    // J_c diagonal: its products as scalings (the same values, the other terms exact zeros)
    let sw_jm = Matrix3::from_fn(|i, j| if i == j { L::zero() } else { skew_lanes(&ob)[(i, j)] * j_d[j] });
    let jo = Vector3::new(ob.x * j_d.x, ob.y * j_d.y, ob.z * j_d.z);
    let ha = k(h) * a;
    let df2_p = (skew_times(&n, &dgh_p) - skew_times(&gh, &dn_p)) * ha;
    let df2_k = (skew_times(&m, &dkh_k) - skew_times(&kh, &dm_k)) * ha;
    let df2_w = (skew_times(&n, &dgh_w) - skew_times(&gh, &dn_w) + skew_times(&m, &dkh_w) - skew_times(&kh, &dm_w)) * ha
        + (n.cross(&gh) + m.cross(&kh)) * ga * k(h)
        + Matrix3::from_diagonal(&(j_d * k(2.0)))
        + (sw_jm - skew_lanes(&jo)) * k(h);
    // f3 = h B m
    let df3_k = mul3(&bm, &dm_k) * k(h);
    let df3_w = (mul3(&bm, &dm_w) + dpsi_sym_lanes(&psi, (c, c_s), &m) * k(hh)) * k(h);
    // the residual (4.8): f0 = 2 rhoA (v̄ - v^n) - h n_ext, f1 = h R_n Lambda S n, f2 as above,
    // f3 = h B m
    let forces = [
        (vb - v_n) * (k(2.0) * rho_a) - n_ext * k(h),
        hr * (lam * y),
        (ob - omega_n).component_mul(&j_d) * k(2.0) + ob.cross(&jo) * k(h) + (n.cross(&gh) + m.cross(&kh)) * ha,
        bm * m * k(h),
    ];
    let z = Matrix3::zeros();
    (forces, [[df1_p, df1_w, z], [df2_p, df2_w, df2_k], [z, df3_w, df3_k]])
}

/// [`dpsi_lanes`] of an operator without the `alpha` term (`S`, `B`: `alpha = 0`): the same
/// values without its exact zeros.
#[inline(always)]
fn dpsi_sym_lanes<L: Lane>(psi: &Vector3<L>, (beta, beta_s): (L, L), v: &Vector3<L>) -> Matrix3<L> {
    let w2v = psi.cross(&psi.cross(v));
    let p = w2v * (L::splat(2.0) * beta_s) - v * (L::splat(2.0) * beta);
    let q = psi * beta;
    let d = beta * psi.dot(v);
    Matrix3::from_fn(|i, j| if i == j { p[i] * psi[j] + q[i] * v[j] + d } else { p[i] * psi[j] + q[i] * v[j] })
}

/// The Jacobian (1.6a) of [`op_dpsi`] in lane scalars (the same operations in every lane; `op_dpsi` is
/// its `f64` instance).
#[inline(always)]
fn dpsi_lanes<L: Lane>(psi: &Vector3<L>, (alpha, alpha_s): (L, L), (beta, beta_s): (L, L), v: &Vector3<L>) -> Matrix3<L> {
    let wv = psi.cross(v);
    let w2v = psi.cross(&wv);
    let p = wv * (L::splat(2.0) * alpha_s) + w2v * (L::splat(2.0) * beta_s) - v * (L::splat(2.0) * beta);
    let q = psi * beta;
    let d = beta * psi.dot(v);
    let (av0, av1, av2) = (alpha * v[0], alpha * v[1], alpha * v[2]);
    let e = |i: usize, j: usize| p[i] * psi[j] + q[i] * v[j];
    Matrix3::new(
        e(0, 0) + d,
        e(0, 1) + av2,
        e(0, 2) - av1,
        e(1, 0) - av2,
        e(1, 1) + d,
        e(1, 2) + av0,
        e(2, 0) + av1,
        e(2, 1) - av0,
        e(2, 2) + d,
    )
}

/// `c m` for a block `c` of the section tangent: on the plain path (`GENERAL = false`) `c` is
/// diagonal and the product a row scaling, the same values as the full product (whose other
/// terms are exact zeros).
#[inline(always)]
fn tangent_times<const GENERAL: bool>(c: &Mat3, m: &Mat3) -> Mat3 {
    if GENERAL {
        c * m
    } else {
        Mat3::from_fn(|i, j| c[(i, i)] * m[(i, j)])
    }
}

/// The per-strain damping stress `D (Gamma^{n+1} - Gamma^n, K^{n+1} - K^n) / h` in `f64`.
#[inline]
fn six_rates(dmat: &crate::section::Mat6, g1: &Vec3, g0: &Vec3, k1: &Vec3, k0: &Vec3, h: f64) -> (Vec3, Vec3) {
    let mut e = nalgebra::Vector6::zeros();
    for i in 0..3 {
        e[i] = (g1[i] - g0[i]) * (1.0 / h);
        e[3 + i] = (k1[i] - k0[i]) * (1.0 / h);
    }
    let r = dmat * e;
    (Vec3::new(r[0], r[1], r[2]), Vec3::new(r[3], r[4], r[5]))
}

/// Hand-derived Jacobian of the scheme A and static kernels (docs/theory.md section 7.2, eqs.
/// (7.3)-(7.8)), blocks as in [`midpoint_tangent`]: the compatible update to t_{n+1} through
/// `Lambda^T`, `J_r` and `Lambda` of `theta = h Ω̄`, and the inertia of scheme A.
#[inline(always)]
fn update_tangent<const GENERAL: bool>(
    d: &PointData,
    s: &CrossSection,
    kind: Scheme,
    h: f64,
    u: &[Vec3; 4],
    inertial: &mut Option<(Mat3, Mat3)>,
) -> [[Mat3; 3]; 3] {
    let [vb, dvb, ob, dob] = u;
    let theta = ob * h;
    let (ca, cb, cc) = rot_coefficients(Dual::<1>::variable(theta.dot(&theta), 0));
    let (a, a_s) = (ca.re, ca.eps[0]);
    let (b, b_s) = (cb.re, cb.eps[0]);
    let (c, c_s) = (cc.re, cc.eps[0]);
    let w = skew(&theta);
    let w2 = w * w;
    let i3 = Mat3::identity();
    let lam_t = i3 - w * a + w2 * b;
    let lam = i3 + w * a + w2 * b;
    let jr = i3 - w * b + w2 * c;
    let rt_n = d.rot_n.transpose();
    let rdr = rt_n * (d.dr_n + dvb * h);
    let dth = dob * h;
    let gamma = lam_t * rdr;
    let kappa = lam_t * d.kappa_n + jr * dth;
    let dg_p = lam_t * rt_n * h;
    let dg_w = op_dpsi(&theta, (-a, -a_s), (b, b_s), &rdr) * h;
    let dk_k = jr * h;
    let dk_w = (op_dpsi(&theta, (-a, -a_s), (b, b_s), &d.kappa_n) + op_dpsi(&theta, (-b, -b_s), (c, c_s), &dth)) * h;
    let damped = d.eta > 0.0 && kind != Scheme::Static;
    let fac = if damped { 1.0 + d.eta / h } else { 1.0 };
    let mut eg = gamma - d.gamma0;
    let mut ek = kappa - d.kappa0;
    if damped {
        eg += (gamma - d.gamma_n) * (d.eta / h);
        ek += (kappa - d.kappa_n) * (d.eta / h);
    }
    let (mut n, mut m) = s.stress_f64(&eg, &ek);
    let t = match &s.damping_matrix {
        Some(dmat) if GENERAL && kind != Scheme::Static => {
            let (dn, dm) = six_rates(dmat, &gamma, &d.gamma_n, &kappa, &d.kappa_n, h);
            n += dn;
            m += dm;
            s.stress_tangent_damped(1.0, 1.0 / h, dmat)
        }
        _ => s.stress_tangent(fac),
    };
    let (cn, cm) = (t.nn, t.mm);
    let (dn_p, mut dn_w) = (tangent_times::<GENERAL>(&cn, &dg_p), tangent_times::<GENERAL>(&cn, &dg_w));
    let (dm_k, mut dm_w) = (tangent_times::<GENERAL>(&cm, &dk_k), tangent_times::<GENERAL>(&cm, &dk_w));
    let cross = t.coupling.filter(|_| GENERAL).map(|(nm, mn)| {
        dn_w += nm * dk_w;
        dm_w += mn * dg_w;
        (nm * dk_k, mn * dg_p)
    });
    // f1 = R_n Lambda n
    let df1_p = d.rot_n * lam * dn_p;
    let df1_w = d.rot_n * (lam * dn_w + op_dpsi(&theta, (a, a_s), (b, b_s), &n) * h);
    // f2 = n x Gamma + m x K (+ J alpha + om x J om)
    let (sg, sk, sn, sm) = (skew(&gamma), skew(&kappa), skew(&n), skew(&m));
    let df2_p = sn * dg_p - sg * dn_p;
    let df2_k = sm * dk_k - sk * dm_k;
    let mut df2_w = sn * dg_w - sg * dn_w + sm * dk_w - sk * dm_w;
    let op_lam_t = ((-a, -a_s), (b, b_s));
    if let Scheme::BetaGamma { beta, gamma: gm } = kind {
        let bg = 1.0 / (beta * gm * h);
        let om = d.omega_n * ((beta - 1.0) / beta) + ob / beta;
        let jm = s.inertia_matrix();
        let jo = s.inertia_times_f64(&om);
        df2_w += jm * bg + (skew(&om) * jm - skew(&jo)) / beta;
        if let Some(cv) = s.offset().filter(|_| GENERAL) {
            // offset centre of mass (3.7a), its tangent (7.8a)
            let rho = s.rho_a();
            let sc = skew(&cv);
            let alpha = d.alpha_n * ((gm - 1.0) / gm) - d.omega_n * bg + ob * bg;
            let acc = d.a_n * ((gm - 1.0) / gm) - d.v_n * bg + vb * bg;
            let y = alpha.cross(&cv) + om.cross(&om.cross(&cv));
            let dy_w = -sc * bg + (Mat3::identity() * om.dot(&cv) + om * cv.transpose() - cv * om.transpose() * 2.0) / beta;
            let df0_w = d.rot_n * (op_dpsi(&theta, (a, a_s), (b, b_s), &y) * h + lam * dy_w) * rho;
            let uu = rt_n * (acc - d.gravity);
            df2_w += sc * op_dpsi(&theta, op_lam_t.0, op_lam_t.1, &uu) * (h * rho);
            *inertial = Some((df0_w, sc * lam_t * rt_n * (bg * rho)));
        }
    } else if let Some(cv) = s.offset().filter(|_| GENERAL) {
        // static: the moment of gravity at the centre of mass (3.7a)
        let uu = rt_n * d.gravity;
        df2_w -= skew(&cv) * op_dpsi(&theta, op_lam_t.0, op_lam_t.1, &uu) * (h * s.rho_a());
    }
    if GENERAL && d.line_loaded {
        // line loads (3.8a), their tangent (7.21a)
        let f0w = -(d.rot_n * op_dpsi(&theta, (a, a_s), (b, b_s), &d.nf_ext)) * h;
        df2_w -= op_dpsi(&theta, op_lam_t.0, op_lam_t.1, &(rt_n * d.m_ext)) * h;
        *inertial = Some(match inertial.take() {
            Some((a0, c0)) => (a0 + f0w, c0),
            None => (f0w, Mat3::zeros()),
        });
    }
    // f3 = m
    let mut blocks = [[df1_p, df1_w, Mat3::zeros()], [df2_p, df2_w, df2_k], [Mat3::zeros(), dm_w, dm_k]];
    if let Some((dn_k, dm_p)) = cross {
        blocks[0][2] = d.rot_n * lam * dn_k;
        blocks[1][0] -= sk * dm_p;
        blocks[1][2] -= sg * dn_k;
        blocks[2][0] = dm_p;
    }
    blocks
}

/// The kernel Jacobian of one integration point in the blocks the assembly adds from
/// (docs/theory.md (7.1), (7.2)): `d f0 / d v̄ = dv I`, the 3x3 blocks `blocks[i][j] =
/// d f_{i+1} / d u_{j+1}` of f1..f3 over `(v̄', Ω̄, Ω̄')`, and the inertial couplings
/// `(d f0 / d Ω̄, d f2 / d v̄)` of an offset centre of mass or a follower line force where they
/// are nonzero. Every other block of the 12 x 12 Jacobian is zero (f0 depends on v̄ and, through
/// `inertial`, on Ω̄ only; f1..f3 not on v̄ but through `inertial`), and at a [`plain`] point
/// so are `blocks[0][2]` (d f1 / d Ω̄') and `blocks[2][0]` (d f3 / d v̄').
#[derive(Clone, Copy, Debug)]
pub struct PointTangent {
    pub dv: f64,
    pub blocks: [[Mat3; 3]; 3],
    pub inertial: Option<(Mat3, Mat3)>,
}

impl Default for PointTangent {
    fn default() -> Self {
        PointTangent { dv: 0.0, blocks: [[Mat3::zeros(); 3]; 3], inertial: None }
    }
}

/// Residual vectors and their Jacobian `jac[i][j] = d f_i / d u_j` (12 x 12, f and u
/// flattened as four 3-vectors). The Jacobian is derived by hand (`midpoint_plain`,
/// `midpoint_tangent`, `update_tangent`); [`point_residual_and_tangent_dual`] is the dual-number oracle.
pub fn point_residual_and_tangent(
    d: &PointData,
    s: &CrossSection,
    kind: Scheme,
    h: f64,
    u: &[Vec3; 4],
) -> ([Vec3; 4], [[f64; 12]; 12]) {
    let mut t = PointTangent::default();
    let f = point_residual_and_blocks(d, s, kind, h, u, &mut t);
    let mut jac = [[0.0; 12]; 12];
    tangent_from_blocks(&t.blocks, t.dv, &t.inertial, &mut jac);
    (f, jac)
}

/// Residual vectors and the kernel Jacobian in blocks ([`PointTangent`], written into `t`):
/// the form the assembly calls (no 12 x 12 array per point).
#[inline]
pub fn point_residual_and_blocks(
    d: &PointData,
    s: &CrossSection,
    kind: Scheme,
    h: f64,
    u: &[Vec3; 4],
    t: &mut PointTangent,
) -> [Vec3; 4] {
    if !plain(d, s) {
        return general_residual_and_tangent(d, s, kind, h, u, t);
    }
    if kind != Scheme::Midpoint {
        return update_residual_and_tangent(d, s, kind, h, u, t);
    }
    let (f, blocks) = midpoint_plain::<f64>(&[(d, s, u)], h);
    t.dv = kind.inertia_diagonal(s.rho_a(), h);
    t.blocks = blocks;
    t.inertial = None;
    f
}

/// Whether two points can be evaluated together by [`pair_residual_and_lane_blocks`]: both plain
/// ([`plain`]), the midpoint scheme, uniform damping on both or on neither.
#[inline(always)]
pub fn pairable(kind: Scheme, p: PlainPoint, q: PlainPoint) -> bool {
    kind == Scheme::Midpoint && plain(p.0, p.1) && plain(q.0, q.1) && (p.0.eta > 0.0) == (q.0.eta > 0.0)
}

/// The kernel Jacobian of two [`pairable`] points in the lanes of [`F2`] (lane i: point i): the
/// [`PointTangent`] of each without splitting the lanes, so that the assembly builds the two
/// points' element matrices lane by lane (a plain point: no inertial couplings, `blocks[0][2]`
/// and `blocks[2][0]` zero).
#[derive(Clone, Copy, Debug)]
pub struct PairTangent {
    pub dv: F2,
    pub blocks: [[Matrix3<F2>; 3]; 3],
}

/// [`point_residual_and_blocks`] of two [`pairable`] points of the midpoint scheme in the two
/// lanes of [`F2`]: each point's residual vectors and their Jacobian in lanes ([`PairTangent`];
/// the same values as two calls).
#[inline]
pub fn pair_residual_and_lane_blocks(p: PlainPoint, q: PlainPoint, h: f64) -> ([[Vec3; 4]; 2], PairTangent) {
    let (f, blocks) = midpoint_plain::<F2>(&[p, q], h);
    let dv = F2([p, q].map(|x| Scheme::Midpoint.inertia_diagonal(x.1.rho_a(), h)));
    let mut out = [[Vec3::zeros(); 4]; 2];
    for (i, o) in out.iter_mut().enumerate() {
        for (o, v) in o.iter_mut().zip(&f) {
            *o = v.map(|x| x.lane(i));
        }
    }
    (out, PairTangent { dv, blocks })
}

impl PairTangent {
    /// The Jacobian of the point in lane `g` into `t` (its blocks that a plain point takes:
    /// `t.blocks[0][2]` and `t.blocks[2][0]` are left as they are, and so is `t.inertial`).
    #[inline(always)]
    pub fn lane_into(&self, g: usize, t: &mut PointTangent) {
        t.dv = self.dv.0[g];
        for (bi, bj) in [(0, 0), (0, 1), (1, 0), (1, 1), (1, 2), (2, 1), (2, 2)] {
            let (m, o) = (&self.blocks[bi][bj], &mut t.blocks[bi][bj]);
            for (o, x) in o.as_mut_slice().iter_mut().zip(m.as_slice()) {
                *o = x.0[g];
            }
        }
    }
}

/// [`point_residual_and_blocks`] of a coupled section, an offset centre of mass or
/// per-strain damping, all schemes (out of line: the plain section's path stays as before).
#[inline(never)]
fn general_residual_and_tangent(
    d: &PointData,
    s: &CrossSection,
    kind: Scheme,
    h: f64,
    u: &[Vec3; 4],
    t: &mut PointTangent,
) -> [Vec3; 4] {
    let f = point_residual::<f64>(d, s, kind, h, u);
    let mut inertial = None;
    t.blocks = if kind == Scheme::Midpoint {
        midpoint_tangent(d, s, h, u, &mut inertial)
    } else {
        update_tangent::<true>(d, s, kind, h, u, &mut inertial)
    };
    t.dv = kind.inertia_diagonal(s.rho_a(), h);
    t.inertial = inertial;
    f
}

/// [`point_residual_and_blocks`] of scheme A and the static step (kept out of line: the
/// default midpoint path measured 4 % slower per step when both were inlined together).
#[inline(never)]
fn update_residual_and_tangent(
    d: &PointData,
    s: &CrossSection,
    kind: Scheme,
    h: f64,
    u: &[Vec3; 4],
    t: &mut PointTangent,
) -> [Vec3; 4] {
    let f = point_residual::<f64>(d, s, kind, h, u);
    t.blocks = update_tangent::<false>(d, s, kind, h, u, &mut None);
    t.dv = kind.inertia_diagonal(s.rho_a(), h);
    t.inertial = None;
    f
}

/// The 12 x 12 kernel Jacobian from the v̄ diagonal `dv`, the 3x3 blocks of f1..f3 over
/// (v̄', Ω̄, Ω̄') and the inertial couplings `(d f0 / d Ω̄, d f2 / d v̄)` of an offset centre of
/// mass, written into `jac`.
#[inline(always)]
fn tangent_from_blocks(blocks: &[[Mat3; 3]; 3], dv: f64, inertial: &Option<(Mat3, Mat3)>, jac: &mut [[f64; 12]; 12]) {
    // every entry written once: rows of f0 (v̄ diagonal, zero or the inertial block over Ω̄),
    // then the rows of f1..f3 (zero or the inertial block over v̄, the blocks over v̄', Ω̄, Ω̄')
    for (i, row) in jac.iter_mut().enumerate().take(3) {
        *row = [0.0; 12];
        row[i] = dv;
        if let Some((f0w, _)) = inertial {
            for c in 0..3 {
                row[6 + c] = f0w[(i, c)];
            }
        }
    }
    for (bi, brow) in blocks.iter().enumerate() {
        for r in 0..3 {
            let row = &mut jac[3 + 3 * bi + r];
            for c in 0..3 {
                row[c] = match inertial {
                    Some((_, f2v)) if bi == 1 => f2v[(r, c)],
                    _ => 0.0,
                };
            }
            for (bj, m) in brow.iter().enumerate() {
                for c in 0..3 {
                    row[3 + 3 * bj + c] = m[(r, c)];
                }
            }
        }
    }
}

/// [`point_residual_and_tangent`] through forward-mode dual numbers (all kinds): the test
/// oracle of the hand-derived tangents.
pub fn point_residual_and_tangent_dual(
    d: &PointData,
    s: &CrossSection,
    kind: Scheme,
    h: f64,
    u: &[Vec3; 4],
) -> ([Vec3; 4], [[f64; 12]; 12]) {
    // The dual numbers carry all 12 directions of (v̄, v̄', Ω̄, Ω̄').
    let mut ud: [Vector3<Dual<12>>; 4] = [Vector3::zeros(); 4];
    for (k, uk) in u.iter().enumerate() {
        for i in 0..3 {
            ud[k][i] = Dual::variable(uk[i], 3 * k + i);
        }
    }
    let f = point_residual(d, s, kind, h, &ud);
    let mut val = [Vec3::zeros(); 4];
    let mut jac = [[0.0; 12]; 12];
    for k in 0..4 {
        for i in 0..3 {
            val[k][i] = f[k][i].re;
            jac[3 * k + i].copy_from_slice(&f[k][i].eps);
        }
    }
    (val, jac)
}

/// Converged integration-point state at t_{n+1}.
#[derive(Clone, Copy, Debug)]
pub struct PointUpdate {
    pub q: Quat,
    pub dr: Vec3,
    pub gamma: Vec3,
    pub kappa: Vec3,
}

/// The kinematically compatible update of an integration point (same formulas as the residual):
/// docs/theory.md (3.4)-(3.5) (scheme A, static) and (4.4)-(4.6) (scheme B).
pub fn point_update(q_n: &Quat, d: &PointData, kind: Scheme, h: f64, u: &[Vec3; 4]) -> PointUpdate {
    let [_, dvb, ob, dob] = u;
    let theta = ob * h;
    let q = q_n * quat_exp(&theta);
    let dr = d.dr_n + dvb * h;
    match kind {
        Scheme::BetaGamma { .. } | Scheme::Static => {
            let lam = exp_map_matrix(&theta);
            let kappa = lam.transpose() * d.kappa_n + right_tangent(&theta) * (dob * h);
            let gamma = rot(&q).transpose() * dr;
            PointUpdate { q, dr, gamma, kappa }
        }
        Scheme::Midpoint => {
            let psi = ob * (0.5 * h);
            let dpsi = dob * (0.5 * h);
            let (ca, cb, cc) = rot_coefficients(psi.dot(&psi));
            let w = skew(&psi);
            // the 3x3 products written out (`mul3`: nalgebra's sums, without its loops)
            let w2 = mul3(&w, &w);
            let lam = Mat3::identity() + w * ca + w2 * cb;
            let jr = Mat3::identity() - w * cb + w2 * cc;
            let rh = mul3(&d.rot_n, &lam);
            let gh = rh.transpose() * (d.dr_n + dvb * (0.5 * h));
            let kh = lam.transpose() * d.kappa_n + jr * dpsi;
            let gamma = d.gamma_n + ((Mat3::identity() + w2 * cb) * (rh.transpose() * dvb) + gh.cross(ob) * ca) * h;
            let kappa = d.kappa_n + ((Mat3::identity() + w2 * cc) * dob + kh.cross(ob) * ca) * h;
            PointUpdate { q, dr, gamma, kappa }
        }
    }
}

/// Internal (elastic, gyroscopic, distributed-load) forces at a converged state: `f` of the
/// static residual plus `Omega x J Omega`; used for the consistent initial acceleration
/// (docs/theory.md (3.9)).
pub fn point_internal(d: &PointData, s: &CrossSection, rot_g: &Mat3, omega: &Vec3) -> [Vec3; 4] {
    let (n, m) = s.stress_f64(&(d.gamma_n - d.gamma0), &(d.kappa_n - d.kappa0));
    let jo = s.inertia_times_f64(omega);
    let mut f = [-d.n_ext, rot_g * n, n.cross(&d.gamma_n) + m.cross(&d.kappa_n) + omega.cross(&jo), m];
    if d.line_loaded {
        f[0] -= rot_g * d.nf_ext;
        f[2] -= rot_g.transpose() * d.m_ext + d.mf_ext;
    }
    if let Some(c) = s.offset() {
        // offset centre of mass (3.9a): the centripetal part of f0 and the moment of gravity
        f[0] += rot_g * omega.cross(&omega.cross(&c)) * s.rho_a();
        f[2] -= c.cross(&(rot_g.transpose() * d.gravity)) * s.rho_a();
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::section::{Inertia, Stiffness};

    fn sample_point(seed: u64) -> (PointData, CrossSection, [Vec3; 4]) {
        let mut s = seed;
        let mut r = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s as f64 / u64::MAX as f64) * 2.0 - 1.0
        };
        let mut v = |scale: f64| Vec3::new(r(), r(), r()) * scale;
        let rot_n = exp_map_matrix(&v(1.0));
        let dr_n = rot_n * (Vec3::x() + v(0.01));
        let d = PointData {
            rot_n,
            dr_n,
            g_n: rot_n.transpose() * dr_n,
            gamma_n: rot_n.transpose() * dr_n,
            kappa_n: v(0.3),
            gamma0: Vec3::x(),
            kappa0: v(0.1),
            section: 0,
            v_n: v(1.0),
            a_n: v(1.0),
            omega_n: v(1.0),
            alpha_n: v(1.0),
            n_ext: v(2.0),
            gravity: Vec3::zeros(),
            m_ext: Vec3::zeros(),
            nf_ext: Vec3::zeros(),
            mf_ext: Vec3::zeros(),
            line_loaded: false,
            eta: 0.01,
        };
        let u = [v(1.0), v(0.5), v(4.0), v(2.0)];
        let s = CrossSection {
            stiffness: Stiffness::Diagonal { n: Vec3::new(1e4, 5e3, 6e3), m: Vec3::new(300.0, 500.0, 700.0) },
            inertia: Inertia::Diagonal { rho_a: 1.3, j: Vec3::new(10.0, 7.0, 5.0) },
            damping_matrix: None,
            eta: 0.0,
        };
        (d, s, u)
    }

    /// The dual-number Jacobian of the kernel equals central finite differences, for all three
    /// step kinds, at rotation increments near 1 rad per step (h |Ω̄| ~ 1).
    #[test]
    fn kernel_tangent_matches_finite_differences() {
        for kind in [Scheme::Midpoint, Scheme::BetaGamma { beta: 0.6, gamma: 0.55 }, Scheme::Static] {
            for seed in [1u64, 77, 12345] {
                let (d, s, u) = sample_point(seed);
                let h = if kind == Scheme::Static { 1.0 } else { 0.25 };
                let (f, jac) = point_residual_and_tangent(&d, &s, kind, h, &u);
                let f64val = point_residual::<f64>(&d, &s, kind, h, &u);
                for k in 0..4 {
                    assert!((f[k] - f64val[k]).norm() <= 1e-12 * (1.0 + f[k].norm()));
                }
                let scale = jac.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
                for j in 0..12 {
                    let eps = 1e-6;
                    let mut up = u;
                    let mut um = u;
                    up[j / 3][j % 3] += eps;
                    um[j / 3][j % 3] -= eps;
                    let fp = point_residual::<f64>(&d, &s, kind, h, &up);
                    let fm = point_residual::<f64>(&d, &s, kind, h, &um);
                    for i in 0..12 {
                        let fd = (fp[i / 3][i % 3] - fm[i / 3][i % 3]) / (2.0 * eps);
                        assert!(
                            (fd - jac[i][j]).abs() <= 1e-6 * scale,
                            "{kind:?} seed {seed} ({i},{j}): fd {fd} ad {}",
                            jac[i][j]
                        );
                    }
                }
            }
        }
    }

    /// The hand-derived tangents equal the dual-number ones for all three step kinds, with and
    /// without damping, at rotations per step from 1e-4 rad (series branch of the
    /// coefficients) to about 2.5 rad (closed-form branch, |theta|^2 >= 1).
    #[test]
    fn hand_tangent_matches_dual() {
        let kinds = [
            Scheme::Midpoint,
            Scheme::BetaGamma { beta: 0.6, gamma: 0.55 },
            Scheme::BetaGamma { beta: 0.5, gamma: 0.5 },
            Scheme::Static,
        ];
        for (kind, seed) in kinds.into_iter().flat_map(|k| [1u64, 2, 77, 12345, 999].map(|s| (k, s))) {
            for (scale, eta) in [(1e-4, 0.0), (0.3, 0.0), (1.0, 0.01), (2.5, 0.0), (2.5, 0.02)] {
                let (mut d, s, mut u) = sample_point(seed);
                d.eta = eta;
                let h = if kind == Scheme::Static { 1.0 } else { 0.25 };
                u[2] = u[2].normalize() * (scale / h);
                let (f, jac) = point_residual_and_tangent(&d, &s, kind, h, &u);
                let (fd, jd) = point_residual_and_tangent_dual(&d, &s, kind, h, &u);
                for k in 0..4 {
                    assert!((f[k] - fd[k]).norm() <= 1e-12 * (1.0 + fd[k].norm()));
                }
                let jmax = jd.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
                for i in 0..12 {
                    for j in 0..12 {
                        assert!(
                            (jac[i][j] - jd[i][j]).abs() <= 1e-12 * jmax,
                            "{kind:?} seed {seed} rotation {scale} eta {eta} ({i},{j}): hand {} dual {}",
                            jac[i][j],
                            jd[i][j]
                        );
                    }
                }
            }
        }
    }

    /// Two points evaluated together in the lanes of `F2` get exactly (bit for bit) the residual
    /// and Jacobian blocks of their one-point evaluations, also when one lane takes the series
    /// branch of the rotation coefficients and the other the closed form, with and without
    /// damping (of different time constants in the two lanes), and with different sections in
    /// the two lanes.
    #[test]
    fn paired_points_equal_single_points_bit_for_bit() {
        let h = 0.25;
        for (s0, s1) in [(1u64, 2u64), (77, 12345), (999, 3), (5, 5)] {
            for (r0, r1, eta) in [(1e-4, 2.5, 0.0), (2.5, 0.3, 0.01), (1.0, 1.0, 0.0), (0.3, 1e-4, 0.02)] {
                let (mut d0, c0, mut u0) = sample_point(s0);
                let (mut d1, mut c1, mut u1) = sample_point(s1);
                if let Stiffness::Diagonal { n, .. } = &mut c1.stiffness {
                    *n *= 1.7;
                }
                (d0.eta, d1.eta) = (eta, 1.9 * eta);
                u0[2] = u0[2].normalize() * (r0 / h);
                u1[2] = u1[2].normalize() * (r1 / h);
                let (p, q) = ((&d0, &c0, &u0), (&d1, &c1, &u1));
                assert!(pairable(Scheme::Midpoint, p, q));
                let (mut t0, mut t1) = (PointTangent::default(), PointTangent::default());
                let ([f0, f1], pair) = pair_residual_and_lane_blocks(p, q, h);
                pair.lane_into(0, &mut t0);
                pair.lane_into(1, &mut t1);
                for ((d, c, u), f, t) in [(p, f0, t0), (q, f1, t1)] {
                    let mut single = PointTangent::default();
                    let fs = point_residual_and_blocks(d, c, Scheme::Midpoint, h, u, &mut single);
                    let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                    for k in 0..4 {
                        assert_eq!(bits(f[k].as_slice()), bits(fs[k].as_slice()), "seeds {s0} {s1} rotation {r0} {r1} f{k}");
                    }
                    assert_eq!(t.dv.to_bits(), single.dv.to_bits());
                    for i in 0..3 {
                        for j in 0..3 {
                            assert_eq!(
                                bits(t.blocks[i][j].as_slice()),
                                bits(single.blocks[i][j].as_slice()),
                                "seeds {s0} {s1} rotation {r0} {r1} block ({i}, {j})"
                            );
                        }
                    }
                }
            }
        }
        // points of different damping do not pair (their strains take different operations)
        let (d0, c0, u0) = sample_point(1);
        let (mut d1, c1, u1) = sample_point(2);
        d1.eta = 0.0;
        assert!(!pairable(Scheme::Midpoint, (&d0, &c0, &u0), (&d1, &c1, &u1)));
        assert!(!pairable(Scheme::Static, (&d0, &c0, &u0), (&d0, &c0, &u0)));
    }

    /// Scheme B strain update is exactly compatible: Gamma^{n+1} = R(q^{n+1})^T r'^{n+1} and
    /// K^{n+1} = Lambda(theta)^T K^n + J_r(theta) theta' (the exact curvature of q^{n+1}),
    /// also at a rotation of about 2 rad per step.
    #[test]
    fn midpoint_update_is_compatible() {
        for seed in [3u64, 4, 5] {
            let (mut d, _, mut u) = sample_point(seed);
            let q_n = crate::math::quat_exp(&Vec3::new(0.3, -0.2, 0.9));
            d.rot_n = rot(&q_n);
            d.gamma_n = d.rot_n.transpose() * d.dr_n;
            u[2] *= 2.0;
            let h = 0.25;
            let up = point_update(&q_n, &d, Scheme::Midpoint, h, &u);
            let gamma_exact = rot(&up.q).transpose() * up.dr;
            assert!((up.gamma - gamma_exact).norm() < 1e-13, "{}", (up.gamma - gamma_exact).norm());
            let theta = u[2] * h;
            let k_exact = exp_map_matrix(&theta).transpose() * d.kappa_n + right_tangent(&theta) * (u[3] * h);
            assert!((up.kappa - k_exact).norm() < 1e-13, "{}", (up.kappa - k_exact).norm());
        }
    }
}
