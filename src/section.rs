//! Cross-sections: the user's section data ([`Section`], the diagonal short form, and
//! [`SectionData`], either form, given at [`Station`]s along a segment) and the built
//! constitutive and inertia matrices of a cross-section ([`CrossSection`]) with the stress,
//! tangent, energy and inertia the integration-point kernels take from it.
//!
//! Material axes: 1 along the beam, 2 and 3 in the section. Strain order of the 6x6 stiffness:
//! `(Gamma1, Gamma2, Gamma3, K1, K2, K3)` (extension, the two shears, torsion, the two
//! curvatures); `(N, M) = C (Gamma - Gamma0, K - K0)`. Velocity order of the 6x6 mass matrix per
//! length: `(V1, V2, V3, Omega1, Omega2, Omega3)` (material velocity of the reference line and
//! material angular velocity), of the rigid-section form
//! `[[m I, -m [c]x], [m [c]x, J]]` with `c` the centre of mass in the section and `J` the
//! inertia tensor per length about the reference line. The diagonal short form is
//! `C = diag(EA, GA2, GA3, GJ, EI2, EI3)`, `c = 0`, `J = diag(rhoJ1, rhoJ2, rhoJ3)`; it keeps
//! its own cheap arm in every method. The kernels ask a section for its stress, tangent and
//! inertia and never read its entries.
//!
//! The section law is docs/theory.md (1.8) and (1.8a) (damping terms of the schemes: (3.6),
//! (4.7)); the inertia of an offset centre of mass (1.11)-(1.13); the strain energy density is
//! the integrand of (8.4); stations and their interpolation (2.1a)-(2.1c).

use crate::math::{Mat3, Real, Vec3};
use nalgebra::{Matrix6, Vector3};
use serde::{Deserialize, Serialize};
use std::fmt;

/// 6x6 matrix (section stiffness, damping and mass matrices).
pub type Mat6 = Matrix6<f64>;

/// Cross-section properties of a segment as the user writes them (linear elastic, principal
/// axes: diagonal section matrices). Built into a [`CrossSection`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Section {
    /// Axial stiffness EA (N).
    pub ea: f64,
    /// Shear stiffness along axis 2, shear coefficient included (N).
    pub ga2: f64,
    /// Shear stiffness along axis 3 (N).
    pub ga3: f64,
    /// Torsional stiffness GJ (N m^2).
    pub gj: f64,
    /// Bending stiffness about axis 2 (N m^2).
    pub ei2: f64,
    /// Bending stiffness about axis 3 (N m^2).
    pub ei3: f64,
    /// Mass per unit length (kg/m).
    pub rho_a: f64,
    /// Mass moments of inertia per unit length about the material axes 1, 2, 3 (kg m).
    pub rho_j: [f64; 3],
}

/// A section property that is not finite, or not positive where it must be.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BadProperty {
    /// The property's name as the user knows it (EA, GA2, ..., rhoJ3).
    pub property: &'static str,
    pub value: f64,
}

impl Section {
    /// Diagonal of the force-strain matrix C_N.
    pub fn stiffness_n(&self) -> Vec3 {
        Vec3::new(self.ea, self.ga2, self.ga3)
    }
    /// Diagonal of the moment-curvature matrix C_M.
    pub fn stiffness_m(&self) -> Vec3 {
        Vec3::new(self.gj, self.ei2, self.ei3)
    }
    /// Diagonal of the section inertia J.
    pub fn inertia(&self) -> Vec3 {
        Vec3::new(self.rho_j[0], self.rho_j[1], self.rho_j[2])
    }

    /// Checks that every property is finite; stiffnesses must be positive, masses non-negative
    /// (a static model may have no mass at all).
    pub fn check(&self) -> Result<(), BadProperty> {
        let named = [
            ("EA", self.ea, true),
            ("GA2", self.ga2, true),
            ("GA3", self.ga3, true),
            ("GJ", self.gj, true),
            ("EI2", self.ei2, true),
            ("EI3", self.ei3, true),
            ("rhoA", self.rho_a, false),
            ("rhoJ1", self.rho_j[0], false),
            ("rhoJ2", self.rho_j[1], false),
            ("rhoJ3", self.rho_j[2], false),
        ];
        for (property, value, strictly_positive) in named {
            let ok = value.is_finite() && if strictly_positive { value > 0.0 } else { value >= 0.0 };
            if !ok {
                return Err(BadProperty { property, value });
            }
        }
        Ok(())
    }
}

/// The section at a station: the diagonal short form or full 6x6 matrices.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum SectionData {
    /// Principal axes, no couplings, centre of mass on the reference line.
    Diagonal(Section),
    /// Full matrices in the material frame: a symmetric positive definite stiffness in the
    /// strain order `(Gamma1, Gamma2, Gamma3, K1, K2, K3)` and a symmetric positive
    /// semi-definite mass matrix per length of the rigid-section form
    /// `[[m I, -m [c]x], [m [c]x, J]]` in the order `(V1, V2, V3, Omega1, Omega2, Omega3)`
    /// (row-major).
    Full { stiffness: Box<[[f64; 6]; 6]>, mass: Box<[[f64; 6]; 6]> },
}

/// A cross-section and an initial twist at a position along a segment. Between stations
/// everything is linear in the arc length (the matrices entry by entry, the twist angle), as in
/// BeamDyn; docs/theory.md (2.1a)-(2.1c).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Station {
    /// Position as a fraction 0..1 of the segment's length.
    pub at: f64,
    pub section: SectionData,
    /// Initial twist angle (rad) about the reference line, added to the segment's frame.
    pub twist: f64,
}

/// What is wrong with a station's data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StationProblem {
    /// A number that is not finite, or not positive where it must be (`what` names it).
    BadValue { what: &'static str, value: f64 },
    /// `at` outside 0..1.
    OutsideSegment { at: f64 },
    /// `at` not after the previous station's.
    OutOfOrder { at: f64, previous: f64 },
    /// The first station is not at 0.
    FirstNotAtStart { at: f64 },
    /// The last station is not at 1 (with more than one station).
    LastNotAtEnd { at: f64 },
    /// Entry (row, col) of the stiffness or mass matrix differs from (col, row) by more than
    /// the relative tolerance [`SYMMETRY_TOLERANCE`] (1-based indices in the message).
    NotSymmetric { matrix: &'static str, row: usize, col: usize },
    /// The stiffness matrix is not positive definite.
    StiffnessNotPositiveDefinite,
    /// The mass matrix is not of the form `[[m I, -m [c]x], [m [c]x, J]]`: entry (row, col).
    MassNotRigid { row: usize, col: usize },
    /// The mass matrix is not positive semi-definite (negative mass, or an inertia about the
    /// centre of mass that is not positive semi-definite).
    MassNotPositive,
}

/// Relative tolerance of the symmetry and rigid-form checks: `|A_ij - A_ji| <= tol sqrt(|A_ii
/// A_jj|)` (tables printed with six or more digits pass; the matrices are symmetrised on build).
pub const SYMMETRY_TOLERANCE: f64 = 1e-6;

impl fmt::Display for StationProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StationProblem::BadValue { what, value } => write!(f, "{what} = {value} is not allowed"),
            StationProblem::OutsideSegment { at } => write!(f, "its position {at} is outside 0..1 of the segment"),
            StationProblem::OutOfOrder { at, previous } => {
                write!(f, "its position {at} is not after the previous station's ({previous}): stations must be in increasing order")
            }
            StationProblem::FirstNotAtStart { at } => write!(f, "the first station must be at 0, not at {at}"),
            StationProblem::LastNotAtEnd { at } => write!(f, "the last station must be at 1, not at {at}"),
            StationProblem::NotSymmetric { matrix, row, col } => write!(
                f,
                "the {matrix} matrix is not symmetric: entries ({}, {}) and ({}, {}) differ",
                row + 1,
                col + 1,
                col + 1,
                row + 1
            ),
            StationProblem::StiffnessNotPositiveDefinite => write!(f, "the stiffness matrix is not positive definite"),
            StationProblem::MassNotRigid { row, col } => write!(
                f,
                "the mass matrix is not of the rigid-section form [[m I, -m [c]x], [m [c]x, J]]: entry ({}, {})",
                row + 1,
                col + 1
            ),
            StationProblem::MassNotPositive => write!(
                f,
                "the mass matrix is not positive semi-definite (negative mass, or an inertia about the centre of mass that is not)"
            ),
        }
    }
}

fn check_symmetric(a: &Mat6, matrix: &'static str) -> Result<(), StationProblem> {
    for i in 0..6 {
        for j in i + 1..6 {
            let scale = (a[(i, i)] * a[(j, j)]).abs().sqrt().max(a[(i, j)].abs().max(a[(j, i)].abs()) * 1e-300);
            if (a[(i, j)] - a[(j, i)]).abs() > SYMMETRY_TOLERANCE * scale {
                return Err(StationProblem::NotSymmetric { matrix, row: i, col: j });
            }
        }
    }
    Ok(())
}

impl SectionData {
    /// The stiffness and mass matrices (symmetrised), checked: docs/theory.md (1.8a), (1.11).
    fn matrices(&self) -> Result<(Mat6, Mat6), StationProblem> {
        match self {
            SectionData::Diagonal(s) => {
                s.check().map_err(|b| StationProblem::BadValue { what: b.property, value: b.value })?;
                let c = Mat6::from_diagonal(&nalgebra::Vector6::new(s.ea, s.ga2, s.ga3, s.gj, s.ei2, s.ei3));
                let m =
                    Mat6::from_diagonal(&nalgebra::Vector6::new(s.rho_a, s.rho_a, s.rho_a, s.rho_j[0], s.rho_j[1], s.rho_j[2]));
                Ok((c, m))
            }
            SectionData::Full { stiffness, mass } => {
                let c = Mat6::from_fn(|i, j| stiffness[i][j]);
                let m = Mat6::from_fn(|i, j| mass[i][j]);
                for (what, a) in [("a stiffness entry", &c), ("a mass entry", &m)] {
                    if let Some(v) = a.iter().find(|v| !v.is_finite()) {
                        return Err(StationProblem::BadValue { what, value: *v });
                    }
                }
                check_symmetric(&c, "stiffness")?;
                check_symmetric(&m, "mass")?;
                let c = (c + c.transpose()) * 0.5;
                let m = (m + m.transpose()) * 0.5;
                // positive definite, judged on the matrix scaled to a unit diagonal
                if (0..6).any(|i| c[(i, i)] <= 0.0) {
                    return Err(StationProblem::StiffnessNotPositiveDefinite);
                }
                let d = nalgebra::Vector6::from_fn(|i, _| 1.0 / c[(i, i)].sqrt());
                let scaled = Mat6::from_fn(|i, j| c[(i, j)] * d[i] * d[j]);
                let min_eig = scaled.symmetric_eigenvalues().min();
                if min_eig.is_nan() || min_eig <= 1e-12 {
                    return Err(StationProblem::StiffnessNotPositiveDefinite);
                }
                rigid_inertia(&m)?;
                Ok((c, m))
            }
        }
    }
}

/// Mass, centre of mass and inertia tensor (about the reference line) of a rigid-section mass
/// matrix, checked for the form and positive semi-definiteness: docs/theory.md (1.11).
fn rigid_inertia(m6: &Mat6) -> Result<(f64, Vec3, Mat3), StationProblem> {
    let mass = (m6[(0, 0)] + m6[(1, 1)] + m6[(2, 2)]) / 3.0;
    let tol = SYMMETRY_TOLERANCE * (mass.abs() + m6.fixed_view::<3, 3>(3, 3).abs().max() * 1e-300);
    for i in 0..3 {
        for j in 0..3 {
            let want = if i == j { mass } else { 0.0 };
            if (m6[(i, j)] - want).abs() > tol {
                return Err(StationProblem::MassNotRigid { row: i, col: j });
            }
        }
    }
    if mass < 0.0 {
        return Err(StationProblem::MassNotPositive);
    }
    // top right block B = -m [c]x: antisymmetric
    let b: Mat3 = m6.fixed_view::<3, 3>(0, 3).into_owned();
    let jn = m6.fixed_view::<3, 3>(3, 3).abs().max();
    let tol_b = SYMMETRY_TOLERANCE * (mass * jn).sqrt();
    for i in 0..3 {
        if b[(i, i)].abs() > tol_b {
            return Err(StationProblem::MassNotRigid { row: i, col: 3 + i });
        }
        for j in i + 1..3 {
            if (b[(i, j)] + b[(j, i)]).abs() > tol_b {
                return Err(StationProblem::MassNotRigid { row: i, col: 3 + j });
            }
        }
    }
    let mc = Vec3::new(-0.5 * (b[(2, 1)] - b[(1, 2)]), -0.5 * (b[(0, 2)] - b[(2, 0)]), -0.5 * (b[(1, 0)] - b[(0, 1)]));
    let c = if mass > 0.0 {
        mc / mass
    } else if mc.norm() > 0.0 {
        return Err(StationProblem::MassNotPositive);
    } else {
        Vec3::zeros()
    };
    let j: Mat3 = m6.fixed_view::<3, 3>(3, 3).into_owned();
    let jc = j - (Mat3::identity() * c.norm_squared() - c * c.transpose()) * mass;
    let eig = jc.symmetric_eigenvalues();
    if eig.min() < -1e-9 * (jn + f64::MIN_POSITIVE) || eig.iter().any(|v| v.is_nan()) {
        return Err(StationProblem::MassNotPositive);
    }
    Ok((mass, c, j))
}

/// Checks the stations of a segment (positions and data); the index of the first bad one and
/// what is wrong with it.
pub fn check_stations(stations: &[Station]) -> Result<(), (usize, StationProblem)> {
    for (k, st) in stations.iter().enumerate() {
        let err = |p| Err((k, p));
        if !st.at.is_finite() || !(0.0..=1.0).contains(&st.at) {
            return err(StationProblem::OutsideSegment { at: st.at });
        }
        if !st.twist.is_finite() {
            return err(StationProblem::BadValue { what: "twist", value: st.twist });
        }
        if k == 0 && st.at != 0.0 {
            return err(StationProblem::FirstNotAtStart { at: st.at });
        }
        if k > 0 && st.at <= stations[k - 1].at {
            return err(StationProblem::OutOfOrder { at: st.at, previous: stations[k - 1].at });
        }
        if k + 1 == stations.len() && k > 0 && st.at != 1.0 {
            return err(StationProblem::LastNotAtEnd { at: st.at });
        }
        st.section.matrices().map_err(|p| (k, p))?;
    }
    Ok(())
}

/// Interval of the stations holding fraction `f` and the weight of its right end: `(k, t)` with
/// the section `(1 - t) S_k + t S_{k+1}` (one station: `(0, 0)`).
fn interval(stations: &[Station], f: f64) -> (usize, f64) {
    if stations.len() == 1 {
        return (0, 0.0);
    }
    let k = stations.partition_point(|s| s.at <= f).saturating_sub(1).min(stations.len() - 2);
    let (a, b) = (stations[k].at, stations[k + 1].at);
    (k, ((f - a) / (b - a)).clamp(0.0, 1.0))
}

/// Twist angle and twist rate (per unit arc length of a segment of length `length`) at fraction
/// `f`: docs/theory.md (2.1b).
pub fn twist_at(stations: &[Station], length: f64, f: f64) -> (f64, f64) {
    if stations.len() < 2 {
        return (stations.first().map_or(0.0, |s| s.twist), 0.0);
    }
    let (k, t) = interval(stations, f);
    let (a, b) = (&stations[k], &stations[k + 1]);
    (a.twist * (1.0 - t) + b.twist * t, (b.twist - a.twist) / ((b.at - a.at) * length))
}

/// The built section at fraction `f` of a segment with `stations` (checked ones), linear
/// between stations: docs/theory.md (2.1c). Diagonal stations give a diagonal section.
pub fn section_at(stations: &[Station], f: f64, damping: &Damping) -> CrossSection {
    let (k, t) = interval(stations, f);
    let a = &stations[k].section;
    let b = stations.get(k + 1).map_or(a, |s| &s.section);
    if let (SectionData::Diagonal(a), SectionData::Diagonal(b)) = (a, b) {
        let mix = |x: f64, y: f64| if t == 0.0 { x } else { x * (1.0 - t) + y * t };
        let s = Section {
            ea: mix(a.ea, b.ea),
            ga2: mix(a.ga2, b.ga2),
            ga3: mix(a.ga3, b.ga3),
            gj: mix(a.gj, b.gj),
            ei2: mix(a.ei2, b.ei2),
            ei3: mix(a.ei3, b.ei3),
            rho_a: mix(a.rho_a, b.rho_a),
            rho_j: [mix(a.rho_j[0], b.rho_j[0]), mix(a.rho_j[1], b.rho_j[1]), mix(a.rho_j[2], b.rho_j[2])],
        };
        return CrossSection::from_section(&s, damping);
    }
    let (ca, ma) = a.matrices().expect("stations are checked on build");
    let (cb, mb) = b.matrices().expect("stations are checked on build");
    CrossSection::from_matrices(&(ca * (1.0 - t) + cb * t), &(ma * (1.0 - t) + mb * t), damping)
        .expect("a convex combination of checked sections is a section")
}

/// Stiffness-proportional damping of a section.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Damping {
    /// The same time constant eta (s) for all six strains (`ModelSpec::damping`, the short
    /// form): `(N, M) += eta C (dGamma/dt, dK/dt)`.
    Uniform(f64),
    /// BeamDyn's `mu1..mu6` (s) per strain component, quatbeam's strain order: the damping
    /// stress `mu_i C_ij de_j/dt` (docs/theory.md (1.8a)).
    PerStrain([f64; 6]),
}

impl Damping {
    /// Six equal coefficients are the short form (bit-identical to it).
    pub fn normalised(self) -> Self {
        match self {
            Damping::PerStrain(mu) if mu.iter().all(|&v| v == mu[0]) => Damping::Uniform(mu[0]),
            d => d,
        }
    }
}

/// The constitutive matrix of a section, `(N, M) = C (Gamma - Gamma0, K - K0)`.
#[derive(Clone, Debug, PartialEq)]
pub enum Stiffness {
    /// Uncoupled principal axes: `N = diag(n) eg`, `M = diag(m) ek`.
    Diagonal { n: Vec3, m: Vec3 },
    /// A full symmetric positive definite 6x6 matrix (any couplings).
    Full(Box<Mat6>),
}

/// The inertia of a section per unit length (material frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Inertia {
    /// Mass `rho_a` on the reference line and the diagonal of `J`.
    Diagonal { rho_a: f64, j: Vec3 },
    /// Mass `rho_a`, centre of mass `c` in the section, inertia tensor `j` about the reference
    /// line and `j_c = j - rho_a (|c|^2 I - c c^T)` about the centre of mass.
    Full { rho_a: f64, c: Vec3, j: Mat3, j_c: Mat3 },
}

#[inline(always)]
fn hadamard<T: Real>(c: &Vec3, v: &Vector3<T>) -> Vector3<T> {
    Vector3::new(v.x.scale(c.x), v.y.scale(c.y), v.z.scale(c.z))
}

/// `A v` of a real 3x3 block `A` (rows `r0..r0+3`, columns `c0..c0+3` of a 6x6) and a kernel
/// vector.
#[inline(always)]
fn block_times<T: Real>(a: &Mat6, r0: usize, c0: usize, v: &Vector3<T>) -> Vector3<T> {
    Vector3::new(
        v.x.scale(a[(r0, c0)]) + v.y.scale(a[(r0, c0 + 1)]) + v.z.scale(a[(r0, c0 + 2)]),
        v.x.scale(a[(r0 + 1, c0)]) + v.y.scale(a[(r0 + 1, c0 + 1)]) + v.z.scale(a[(r0 + 1, c0 + 2)]),
        v.x.scale(a[(r0 + 2, c0)]) + v.y.scale(a[(r0 + 2, c0 + 1)]) + v.z.scale(a[(r0 + 2, c0 + 2)]),
    )
}

/// `(N, M) = A (g, k)` for a 6x6 `A` in kernel scalars.
#[inline(always)]
fn six_times<T: Real>(a: &Mat6, g: &Vector3<T>, k: &Vector3<T>) -> (Vector3<T>, Vector3<T>) {
    (block_times(a, 0, 0, g) + block_times(a, 0, 3, k), block_times(a, 3, 0, g) + block_times(a, 3, 3, k))
}

#[inline(always)]
fn mat3_times<T: Real>(a: &Mat3, v: &Vector3<T>) -> Vector3<T> {
    crate::math::mat_vec(a, v)
}

fn block(a: &Mat6, r0: usize, c0: usize) -> Mat3 {
    a.fixed_view::<3, 3>(r0, c0).into_owned()
}

/// The constitutive tangent `d(N, M)/d(Gamma, K)` of a section as 3x3 blocks: `nn`, `mm` and,
/// for a coupled section, `(nm, mn)` = `(dN/dK, dM/dGamma)`.
#[derive(Clone, Copy, Debug)]
pub struct SectionTangent {
    pub nn: Mat3,
    pub mm: Mat3,
    pub coupling: Option<(Mat3, Mat3)>,
}

/// The built cross-section at an integration point (or shared by all points of a uniform
/// segment): constitutive, damping and inertia matrices. Points refer to it by its index in the
/// model's table of sections.
#[derive(Clone, Debug, PartialEq)]
pub struct CrossSection {
    pub stiffness: Stiffness,
    pub inertia: Inertia,
    /// `diag(mu) C` of per-strain damping (`None`: uniform damping, the point's eta).
    pub damping_matrix: Option<Box<Mat6>>,
    /// The uniform damping time constant (0 with per-strain damping).
    pub eta: f64,
}

impl From<&Section> for CrossSection {
    fn from(s: &Section) -> Self {
        CrossSection::from_section(s, &Damping::Uniform(0.0))
    }
}

impl CrossSection {
    /// The diagonal short form with its damping.
    pub fn from_section(s: &Section, damping: &Damping) -> Self {
        let stiffness = Stiffness::Diagonal { n: s.stiffness_n(), m: s.stiffness_m() };
        let (damping_matrix, eta) = match damping.normalised() {
            Damping::Uniform(eta) => (None, eta),
            Damping::PerStrain(mu) => {
                let c = Mat6::from_diagonal(&nalgebra::Vector6::new(s.ea, s.ga2, s.ga3, s.gj, s.ei2, s.ei3));
                (Some(Box::new(Mat6::from_diagonal(&nalgebra::Vector6::from_column_slice(&mu)) * c)), 0.0)
            }
        };
        CrossSection { stiffness, inertia: Inertia::Diagonal { rho_a: s.rho_a, j: s.inertia() }, damping_matrix, eta }
    }

    /// A section from full stiffness and mass matrices (checked: symmetry, positive
    /// definiteness, the rigid-section form of the mass matrix).
    pub fn from_matrices(c: &Mat6, m: &Mat6, damping: &Damping) -> Result<Self, StationProblem> {
        let (c, m) = SectionData::Full {
            stiffness: Box::new(std::array::from_fn(|i| std::array::from_fn(|j| c[(i, j)]))),
            mass: Box::new(std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))),
        }
        .matrices()?;
        let (rho_a, offset, j) = rigid_inertia(&m)?;
        let j_c = j - (Mat3::identity() * offset.norm_squared() - offset * offset.transpose()) * rho_a;
        let (damping_matrix, eta) = match damping.normalised() {
            Damping::Uniform(eta) => (None, eta),
            Damping::PerStrain(mu) => (Some(Box::new(Mat6::from_diagonal(&nalgebra::Vector6::from_column_slice(&mu)) * c)), 0.0),
        };
        Ok(CrossSection {
            stiffness: Stiffness::Full(Box::new(c)),
            inertia: Inertia::Full { rho_a, c: offset, j, j_c },
            damping_matrix,
            eta,
        })
    }

    /// Whether this is the plain section: diagonal stiffness, uniform damping, no inertia
    /// couplings (the kernels' cheap path).
    #[inline(always)]
    pub fn is_plain(&self) -> bool {
        self.plain_diagonals().is_some()
    }

    /// The plain section's diagonals: stiffness `(n, m)`, mass per length and the inertia about
    /// the centre of mass (on the reference line); `None` for any other section.
    #[inline(always)]
    pub fn plain_diagonals(&self) -> Option<(Vec3, Vec3, f64, Vec3)> {
        match (&self.stiffness, &self.inertia, &self.damping_matrix) {
            (Stiffness::Diagonal { n, m }, Inertia::Diagonal { rho_a, j }, None) => Some((*n, *m, *rho_a, *j)),
            _ => None,
        }
    }

    /// The square of the fastest translational (axial or shear) wave speed, c^2 = k / rhoA with
    /// k the largest diagonal entry of the force-strain block of C (m^2/s^2; infinite for a
    /// massless section).
    pub fn translational_wave_speed_squared(&self) -> f64 {
        let k = match &self.stiffness {
            Stiffness::Diagonal { n, .. } => n.max(),
            Stiffness::Full(c) => c[(0, 0)].max(c[(1, 1)]).max(c[(2, 2)]),
        };
        let rho_a = match self.inertia {
            Inertia::Diagonal { rho_a, .. } | Inertia::Full { rho_a, .. } => rho_a,
        };
        if rho_a > 0.0 {
            k / rho_a
        } else {
            f64::INFINITY
        }
    }

    /// The 6x6 stiffness matrix.
    pub fn stiffness_matrix(&self) -> Mat6 {
        match &self.stiffness {
            Stiffness::Diagonal { n, m } => Mat6::from_diagonal(&nalgebra::Vector6::new(n.x, n.y, n.z, m.x, m.y, m.z)),
            Stiffness::Full(c) => **c,
        }
    }

    /// Stress resultants `(N, M)` of the strains `(eg, ek)` = `(Gamma - Gamma0, K - K0)` (plus
    /// uniform damping terms), in any scalar the kernels use (f64 or dual numbers).
    #[inline(always)]
    pub fn stress<T: Real>(&self, eg: &Vector3<T>, ek: &Vector3<T>) -> (Vector3<T>, Vector3<T>) {
        match &self.stiffness {
            Stiffness::Diagonal { n, m } => (hadamard(n, eg), hadamard(m, ek)),
            Stiffness::Full(c) => six_times(c, eg, ek),
        }
    }

    /// The per-strain damping stress `diag(mu) C (rg, rk)` of strain rates `(rg, rk)` (zero
    /// without per-strain damping).
    #[inline(always)]
    pub fn damping_stress<T: Real>(&self, rg: &Vector3<T>, rk: &Vector3<T>) -> Option<(Vector3<T>, Vector3<T>)> {
        self.damping_matrix.as_ref().map(|d| six_times(d, rg, rk))
    }

    /// [`CrossSection::stress`] in `f64`.
    #[inline(always)]
    pub fn stress_f64(&self, eg: &Vec3, ek: &Vec3) -> (Vec3, Vec3) {
        match &self.stiffness {
            Stiffness::Diagonal { n, m } => (n.component_mul(eg), m.component_mul(ek)),
            Stiffness::Full(c) => six_times(c, eg, ek),
        }
    }

    /// The constitutive tangent times `factor` (the strain factor of the scheme, uniform
    /// damping included).
    #[inline(always)]
    pub fn stress_tangent(&self, factor: f64) -> SectionTangent {
        match &self.stiffness {
            Stiffness::Diagonal { n, m } => {
                SectionTangent { nn: Mat3::from_diagonal(&(n * factor)), mm: Mat3::from_diagonal(&(m * factor)), coupling: None }
            }
            Stiffness::Full(c) => {
                let c = **c * factor;
                SectionTangent { nn: block(&c, 0, 0), mm: block(&c, 3, 3), coupling: Some((block(&c, 0, 3), block(&c, 3, 0))) }
            }
        }
    }

    /// The tangent `fe C + fd diag(mu) C` of per-strain damping `dm = diag(mu) C`.
    pub fn stress_tangent_damped(&self, fe: f64, fd: f64, dm: &Mat6) -> SectionTangent {
        let t = self.stiffness_matrix() * fe + *dm * fd;
        SectionTangent { nn: block(&t, 0, 0), mm: block(&t, 3, 3), coupling: Some((block(&t, 0, 3), block(&t, 3, 0))) }
    }

    /// Strain energy density (per unit length) at the strains `(eg, ek)`.
    #[inline]
    pub fn energy(&self, eg: &Vec3, ek: &Vec3) -> f64 {
        match &self.stiffness {
            Stiffness::Diagonal { n, m } => 0.5 * (eg.dot(&n.component_mul(eg)) + ek.dot(&m.component_mul(ek))),
            Stiffness::Full(_) => {
                let (n, m) = self.stress_f64(eg, ek);
                0.5 * (eg.dot(&n) + ek.dot(&m))
            }
        }
    }

    /// The largest force and moment stiffness (round-off level of the residual).
    #[inline]
    pub fn stiffness_scale(&self) -> (f64, f64) {
        match &self.stiffness {
            Stiffness::Diagonal { n, m } => (n.max(), m.max()),
            Stiffness::Full(c) => (block(c, 0, 0).abs().max(), block(c, 3, 3).abs().max()),
        }
    }

    /// The diagonals of the force and moment blocks of the stiffness.
    pub fn stiffness_diagonals(&self) -> (Vec3, Vec3) {
        let c = self.stiffness_matrix();
        (Vec3::new(c[(0, 0)], c[(1, 1)], c[(2, 2)]), Vec3::new(c[(3, 3)], c[(4, 4)], c[(5, 5)]))
    }

    /// Mass per unit length.
    #[inline(always)]
    pub fn rho_a(&self) -> f64 {
        match &self.inertia {
            Inertia::Diagonal { rho_a, .. } | Inertia::Full { rho_a, .. } => *rho_a,
        }
    }

    /// The centre of mass in the section, if it is off the reference line (and the section has
    /// mass).
    #[inline(always)]
    pub fn offset(&self) -> Option<Vec3> {
        match &self.inertia {
            Inertia::Full { rho_a, c, .. } if *rho_a > 0.0 && *c != Vec3::zeros() => Some(*c),
            _ => None,
        }
    }

    /// `J w` (inertia about the reference line) in any kernel scalar.
    #[inline(always)]
    pub fn inertia_times<T: Real>(&self, w: &Vector3<T>) -> Vector3<T> {
        match &self.inertia {
            Inertia::Diagonal { j, .. } => hadamard(j, w),
            Inertia::Full { j, .. } => mat3_times(j, w),
        }
    }

    /// `J_c w` (inertia about the centre of mass) in any kernel scalar.
    #[inline(always)]
    pub fn inertia_cm_times<T: Real>(&self, w: &Vector3<T>) -> Vector3<T> {
        match &self.inertia {
            Inertia::Diagonal { j, .. } => hadamard(j, w),
            Inertia::Full { j_c, .. } => mat3_times(j_c, w),
        }
    }

    /// `J w` in `f64`.
    #[inline(always)]
    pub fn inertia_times_f64(&self, w: &Vec3) -> Vec3 {
        match &self.inertia {
            Inertia::Diagonal { j, .. } => j.component_mul(w),
            Inertia::Full { j, .. } => j * w,
        }
    }

    /// The inertia matrix `J` (about the reference line).
    #[inline(always)]
    pub fn inertia_matrix(&self) -> Mat3 {
        match &self.inertia {
            Inertia::Diagonal { j, .. } => Mat3::from_diagonal(j),
            Inertia::Full { j, .. } => *j,
        }
    }

    /// The inertia matrix `J_c` about the centre of mass.
    #[inline(always)]
    pub fn inertia_cm_matrix(&self) -> Mat3 {
        match &self.inertia {
            Inertia::Diagonal { j, .. } => Mat3::from_diagonal(j),
            Inertia::Full { j_c, .. } => *j_c,
        }
    }
}
