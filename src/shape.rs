//! Lagrange shape functions on [-1, 1], node placements and Gauss-Legendre quadrature.

use serde::{Deserialize, Serialize};

/// Where the P + 1 nodes of an element sit on the reference interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum NodePlacement {
    /// Equally spaced.
    Equispaced,
    /// Gauss-Lobatto-Legendre points (better high-order convergence).
    GaussLobatto,
}

/// Legendre polynomial P_n and its derivative at x.
fn legendre(n: usize, x: f64) -> (f64, f64) {
    if n == 0 {
        return (1.0, 0.0);
    }
    let (mut p0, mut p1) = (1.0, x);
    for k in 2..=n {
        let k = k as f64;
        let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    // derivative from the recurrence (valid for |x| < 1; endpoints handled by callers)
    let dp = if (1.0 - x * x).abs() > 1e-300 {
        n as f64 * (p0 - x * p1) / (1.0 - x * x)
    } else {
        let s = if x > 0.0 || n % 2 == 1 { 1.0 } else { -1.0 };
        s * (n * (n + 1)) as f64 / 2.0
    };
    (p1, dp)
}

/// Gauss-Legendre points and weights on [-1, 1] (n >= 1), exact to round-off.
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n {
        // Chebyshev-like initial guess, then Newton on P_n.
        let mut xi = -(std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        for _ in 0..100 {
            let (p, dp) = legendre(n, xi);
            let dx = p / dp;
            xi -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let (_, dp) = legendre(n, xi);
        x[i] = xi;
        w[i] = 2.0 / ((1.0 - xi * xi) * dp * dp);
    }
    (x, w)
}

/// The P + 1 element node coordinates on [-1, 1], ascending, endpoints included.
pub fn node_positions(p: usize, placement: NodePlacement) -> Vec<f64> {
    match placement {
        NodePlacement::Equispaced => (0..=p).map(|i| -1.0 + 2.0 * i as f64 / p as f64).collect(),
        NodePlacement::GaussLobatto => {
            let mut x = vec![-1.0; p + 1];
            x[p] = 1.0;
            // interior points: roots of P'_p, by Newton from Chebyshev-Gauss-Lobatto guesses
            for (i, xi_out) in x.iter_mut().enumerate().take(p).skip(1) {
                let mut xi = -(std::f64::consts::PI * i as f64 / p as f64).cos();
                for _ in 0..100 {
                    // f = P'_p, f' = P''_p = (2x P'_p - p(p+1) P_p) / (1 - x^2)
                    let (pp, dp) = legendre(p, xi);
                    let ddp = (2.0 * xi * dp - (p * (p + 1)) as f64 * pp) / (1.0 - xi * xi);
                    let dx = dp / ddp;
                    xi -= dx;
                    if dx.abs() < 1e-16 {
                        break;
                    }
                }
                *xi_out = xi;
            }
            x
        }
    }
}

/// Lagrange basis on `nodes` at `xi`: values and derivatives d/dxi.
pub fn lagrange_basis(nodes: &[f64], xi: f64) -> (Vec<f64>, Vec<f64>) {
    let n = nodes.len();
    let mut val = vec![0.0; n];
    let mut der = vec![0.0; n];
    for a in 0..n {
        let mut l = 1.0;
        for b in 0..n {
            if b != a {
                l *= (xi - nodes[b]) / (nodes[a] - nodes[b]);
            }
        }
        val[a] = l;
        let mut d = 0.0;
        for c in 0..n {
            if c == a {
                continue;
            }
            let mut term = 1.0 / (nodes[a] - nodes[c]);
            for b in 0..n {
                if b != a && b != c {
                    term *= (xi - nodes[b]) / (nodes[a] - nodes[b]);
                }
            }
            d += term;
        }
        der[a] = d;
    }
    (val, der)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_integrates_polynomials_exactly() {
        for n in 1..=10 {
            let (x, w) = gauss_legendre(n);
            for deg in 0..2 * n {
                let num: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(deg as i32)).sum();
                let exact = if deg % 2 == 1 { 0.0 } else { 2.0 / (deg as f64 + 1.0) };
                assert!((num - exact).abs() < 1e-14, "n {n} deg {deg}: {num} vs {exact}");
            }
        }
    }

    #[test]
    fn lobatto_points_known_values() {
        let x = node_positions(3, NodePlacement::GaussLobatto);
        let r = (1.0f64 / 5.0).sqrt();
        assert!((x[1] + r).abs() < 1e-15 && (x[2] - r).abs() < 1e-15);
        let x = node_positions(4, NodePlacement::GaussLobatto);
        assert!(x[2].abs() < 1e-15 && (x[3] - (3.0f64 / 7.0).sqrt()).abs() < 1e-15);
    }

    #[test]
    fn basis_is_partition_of_unity_and_derivatives_match() {
        for p in 1..=6 {
            for placement in [NodePlacement::Equispaced, NodePlacement::GaussLobatto] {
                let nodes = node_positions(p, placement);
                let xi = 0.3141;
                let (n, dn) = lagrange_basis(&nodes, xi);
                assert!((n.iter().sum::<f64>() - 1.0).abs() < 1e-13);
                assert!(dn.iter().sum::<f64>().abs() < 1e-12);
                // reproduces x exactly: sum N_a x_a = xi, sum dN_a x_a = 1
                let xs: f64 = n.iter().zip(&nodes).map(|(a, b)| a * b).sum();
                let dxs: f64 = dn.iter().zip(&nodes).map(|(a, b)| a * b).sum();
                assert!((xs - xi).abs() < 1e-13 && (dxs - 1.0).abs() < 1e-12);
                let h = 1e-6;
                let (np, _) = lagrange_basis(&nodes, xi + h);
                let (nm, _) = lagrange_basis(&nodes, xi - h);
                for a in 0..=p {
                    assert!(((np[a] - nm[a]) / (2.0 * h) - dn[a]).abs() < 1e-7);
                }
            }
        }
    }
}
