//! Random coupled cross-sections for the tests of 6x6 sections (tests/sections6.rs,
//! tests/tangent.rs, tests/objectivity.rs): symmetric positive definite stiffness matrices with
//! strong couplings and rigid-section mass matrices with an offset centre of mass.

use quatbeam::math::{exp_map_matrix, skew, Mat3, Vec3};
use quatbeam::model::{SectionData, Station};
use quatbeam::section::Mat6;

/// Tiny xorshift64 generator: uniform numbers in [-1, 1].
pub struct Rng(pub u64);
impl Rng {
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 as f64 / u64::MAX as f64) * 2.0 - 1.0
    }
    pub fn vec(&mut self, scale: f64) -> Vec3 {
        Vec3::new(self.next(), self.next(), self.next()) * scale
    }
}

/// A symmetric positive definite 6x6 matrix with the given diagonal and a random correlation
/// matrix `G / sqrt(diag G diag G^T)`, `G = A A^T + 0.05 I`: off-diagonal correlations up to
/// about 0.9 (strong couplings of every kind).
pub fn spd(rng: &mut Rng, diag: [f64; 6]) -> Mat6 {
    let a = Mat6::from_fn(|_, _| rng.next());
    let g = a * a.transpose() + Mat6::identity() * 0.05;
    Mat6::from_fn(|i, j| g[(i, j)] / (g[(i, i)] * g[(j, j)]).sqrt() * (diag[i] * diag[j]).sqrt())
}

/// The rigid-section mass matrix `[[m I, -m [c]x], [m [c]x, J]]` of mass `m`, centre of mass
/// `c` and a random inertia about the centre of mass with principal values `jc`.
pub fn mass(rng: &mut Rng, m: f64, c: Vec3, jc: [f64; 3]) -> Mat6 {
    let q = exp_map_matrix(&rng.vec(2.0));
    let j_c = q * Mat3::from_diagonal(&Vec3::from(jc)) * q.transpose();
    let j = j_c + (Mat3::identity() * c.norm_squared() - c * c.transpose()) * m;
    let sc = skew(&c) * m;
    let mut mm = Mat6::zeros();
    for i in 0..3 {
        mm[(i, i)] = m;
        for k in 0..3 {
            mm[(i, 3 + k)] = -sc[(i, k)];
            mm[(3 + i, k)] = sc[(i, k)];
            mm[(3 + i, 3 + k)] = j[(i, k)];
        }
    }
    mm
}

pub fn to_rows(a: &Mat6) -> Box<[[f64; 6]; 6]> {
    Box::new(std::array::from_fn(|i| std::array::from_fn(|j| a[(i, j)])))
}

/// A full section: random coupled stiffness around the diagonal `diag`, mass `m` with its
/// centre of mass at `c`.
pub fn coupled(rng: &mut Rng, diag: [f64; 6], m: f64, c: Vec3, jc: [f64; 3]) -> SectionData {
    SectionData::Full { stiffness: to_rows(&spd(rng, diag)), mass: to_rows(&mass(rng, m, c, jc)) }
}

/// Three coupled stations (at 0, 0.4, 1) of stiffnesses around `diag` times 1, 0.7, 1.2, masses
/// around `m` with centres of mass of about `offset`, and an initial twist varying by about 0.8
/// rad along the segment.
pub fn coupled_stations(rng: &mut Rng, diag: [f64; 6], m: f64, offset: f64, jc: [f64; 3]) -> Vec<Station> {
    [(0.0, 1.0, 0.1), (0.4, 0.7, 0.5), (1.0, 1.2, 0.9)]
        .into_iter()
        .map(|(at, f, twist)| {
            let c = Vec3::new(0.0, rng.next(), rng.next()) * offset;
            let mass = m * (1.0 + 0.2 * rng.next());
            let section = coupled(rng, diag.map(|d| d * f), mass, c, jc);
            Station { at, section, twist: twist + 0.1 * rng.next() }
        })
        .collect()
}
