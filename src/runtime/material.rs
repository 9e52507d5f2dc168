//! Section resultants from a material and a shape (a scene's `<section E=".." nu=".."
//! shape="tube" ...>`): computed when the model is set up, from the parameter values, so a
//! diameter or a modulus is one parameter and every resultant follows it consistently.
//!
//! Area A, second moments I2 = ∫ x3² dA, I3 = ∫ x2² dA (x2, x3 the section axes 2, 3), torsion
//! constant J_t and shear coefficient k (Cowper 1966) per shape:
//!
//! | shape | A | I2, I3 | J_t | k (Cowper 1966, Table 1) |
//! |---|---|---|---|---|
//! | circle, diameter d | π d²/4 | π d⁴/64 | π d⁴/32 | 6(1+ν)/(7+6ν) |
//! | tube, r_o = d/2, r_i = r_o - t, m = r_i/r_o | π(r_o² - r_i²) | π(r_o⁴ - r_i⁴)/4 | π(r_o⁴ - r_i⁴)/2 | 6(1+ν)(1+m²)² / ((7+6ν)(1+m²)² + (20+12ν)m²) |
//! | rectangle, width b (axis 2), height h (axis 3) | b h | b h³/12, h b³/12 | Saint-Venant's series (below) | 10(1+ν)/(12+11ν) |
//!
//! Rectangle torsion (Timoshenko and Goodier, Theory of Elasticity, 3rd ed., §109): with a the
//! longer and c the shorter side, J_t = a c³ [1/3 - (64/π⁵)(c/a) Σ_{n odd} tanh(nπa/(2c))/n⁵]
//! (0.1406 a⁴ for a square). Then EA = E A, GA2 = GA3 = k G A, GJ = G J_t, EI2 = E I2,
//! EI3 = E I3, rhoA = ρ A, rhoJ1 = ρ (I2 + I3), rhoJ2 = ρ I2, rhoJ3 = ρ I3, with
//! G = E / (2 (1 + ν)) or ν = E / (2 G) - 1. (Cowper, G. R., "The shear coefficient in
//! Timoshenko's beam theory", J. Appl. Mech. 33 (1966) 335-340.)

use std::f64::consts::PI;

/// A shape with its dimensions (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShapeSize {
    Circle {
        diameter: f64,
    },
    /// Outer diameter and wall thickness (at most half the diameter).
    Tube {
        diameter: f64,
        thickness: f64,
    },
    Rectangle {
        width: f64,
        height: f64,
    },
}

/// Geometric properties of a shape: area, second moments about axes 2 and 3, torsion
/// constant, Cowper's shear coefficient (for Poisson's ratio `nu`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometric {
    pub area: f64,
    pub i2: f64,
    pub i3: f64,
    pub torsion: f64,
    pub shear_coefficient: f64,
}

/// Saint-Venant's torsion constant of a solid rectangle (series to round-off).
fn rectangle_torsion(b: f64, h: f64) -> f64 {
    let (a, c) = if b >= h { (b, h) } else { (h, b) };
    let mut sum = 0.0;
    let mut n = 1.0_f64;
    loop {
        let term = (n * PI * a / (2.0 * c)).tanh() / n.powi(5);
        sum += term;
        if term < 1e-17 * sum {
            break;
        }
        n += 2.0;
    }
    a * c.powi(3) * (1.0 / 3.0 - 64.0 / PI.powi(5) * (c / a) * sum)
}

impl ShapeSize {
    pub fn geometric(self, nu: f64) -> Geometric {
        match self {
            ShapeSize::Circle { diameter: d } => Geometric {
                area: PI * d * d / 4.0,
                i2: PI * d.powi(4) / 64.0,
                i3: PI * d.powi(4) / 64.0,
                torsion: PI * d.powi(4) / 32.0,
                shear_coefficient: 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu),
            },
            ShapeSize::Tube { diameter, thickness } => {
                let ro = diameter / 2.0;
                let ri = (ro - thickness).max(0.0);
                let m2 = (ri / ro).powi(2);
                let i = PI * (ro.powi(4) - ri.powi(4)) / 4.0;
                Geometric {
                    area: PI * (ro * ro - ri * ri),
                    i2: i,
                    i3: i,
                    torsion: 2.0 * i,
                    shear_coefficient: 6.0 * (1.0 + nu) * (1.0 + m2).powi(2)
                        / ((7.0 + 6.0 * nu) * (1.0 + m2).powi(2) + (20.0 + 12.0 * nu) * m2),
                }
            }
            ShapeSize::Rectangle { width: b, height: h } => Geometric {
                area: b * h,
                i2: b * h.powi(3) / 12.0,
                i3: h * b.powi(3) / 12.0,
                torsion: rectangle_torsion(b, h),
                shear_coefficient: 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu),
            },
        }
    }
}

/// The resultants of the short form: `[EA, GA2, GA3, GJ, EI2, EI3]` and
/// `[rhoA, rhoJ1, rhoJ2, rhoJ3]` (zero masses without a density).
pub fn resultants(e: f64, g: f64, rho: f64, shape: ShapeSize) -> ([f64; 6], [f64; 4]) {
    let nu = e / (2.0 * g) - 1.0;
    let p = shape.geometric(nu);
    let ga = p.shear_coefficient * g * p.area;
    ([e * p.area, ga, ga, g * p.torsion, e * p.i2, e * p.i3], [rho * p.area, rho * (p.i2 + p.i3), rho * p.i2, rho * p.i3])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed forms, against values computed by hand and the published limits: Cowper's
    /// circle at nu = 0.3 is 0.8864, the rectangle's 0.8497 (Cowper 1966, Table 1); a tube
    /// as thick as its radius is the solid circle; a thin tube tends to 2(1+nu)/(4+3nu); the
    /// square's torsion constant is 0.1406 a^4 and a thin strip's a c^3 / 3 (1 - 0.630 c/a).
    #[test]
    fn closed_forms() {
        let nu = 0.3;
        let c = ShapeSize::Circle { diameter: 0.1 }.geometric(nu);
        assert!((c.shear_coefficient - 0.886_363_6).abs() < 1e-6);
        assert!((c.area - PI * 0.0025).abs() < 1e-18);
        assert!((c.torsion - 2.0 * c.i2).abs() < 1e-20);
        let r = ShapeSize::Rectangle { width: 0.2, height: 0.1 }.geometric(nu);
        assert!((r.shear_coefficient - 13.0 / 15.3).abs() < 1e-12);
        assert!((r.i2 - 0.2 * 1e-3 / 12.0).abs() < 1e-18 && (r.i3 - 0.1 * 0.008 / 12.0).abs() < 1e-18);
        let solid = ShapeSize::Tube { diameter: 0.1, thickness: 0.05 }.geometric(nu);
        assert!((solid.shear_coefficient - c.shear_coefficient).abs() < 1e-15);
        assert!((solid.area - c.area).abs() < 1e-18 && (solid.i2 - c.i2).abs() < 1e-20);
        let thin = ShapeSize::Tube { diameter: 1.0, thickness: 1e-5 }.geometric(nu);
        assert!((thin.shear_coefficient - 2.0 * 1.3 / 4.9).abs() < 1e-4, "{}", thin.shear_coefficient);
        let sq = rectangle_torsion(1.0, 1.0);
        assert!((sq - 0.140_577).abs() < 1e-5, "{sq}");
        let strip = rectangle_torsion(1.0, 0.01);
        assert!((strip / (0.01f64.powi(3) / 3.0 * (1.0 - 0.630_2 * 0.01)) - 1.0).abs() < 1e-4, "{strip}");
        assert_eq!(rectangle_torsion(0.3, 0.1), rectangle_torsion(0.1, 0.3));
        let (k, m) = resultants(2.1e11, 8.1e10, 7850.0, ShapeSize::Circle { diameter: 0.01 });
        assert!((k[0] - 2.1e11 * c.area / 100.0).abs() < 1e-3 * k[0] * 1e-9);
        assert!((m[1] - m[2] - m[3]).abs() < 1e-20 && m[0] > 0.0);
    }
}
