//! Multiblade (Coleman) coordinates of N identical blades at ψₖ = ψ + 2π(k−1)/N
//! (R. P. Coleman and A. M. Feingold, NACA Report 1351, 1958; Johnson, *Helicopter Theory*,
//! 1980, §8.4; OpenFAST's MBC3 in the same form):
//!
//! ```text
//! β₀ = (1/N) Σₖ βₖ,   β₁c = (2/N) Σₖ βₖ cos ψₖ,   β₁s = (2/N) Σₖ βₖ sin ψₖ,
//! β_d = (1/N) Σₖ βₖ (−1)ᵏ        (even N only; 0 otherwise),
//! ```
//!
//! returned in the order (collective, cosine, sine, differential). For N = 3 and N = 4 these
//! are all the coordinates and the transform inverts exactly,
//! βₖ = β₀ + β₁c cos ψₖ + β₁s sin ψₖ + β_d (−1)ᵏ; for N > 4 the higher cyclic coordinates
//! are not reported, for N < 3 the cyclic pair is not independent of the collective
//! (N = 1: β₀ = β₁, the cyclics are 2β₁ cos ψ₁, 2β₁ sin ψ₁ as the sums say).

use std::f64::consts::TAU;

/// Azimuth of blade `k` (0-based) of `n` when blade 0 is at ψ.
pub fn blade_azimuth(psi: f64, k: usize, n: usize) -> f64 {
    psi + TAU * k as f64 / n as f64
}

/// (collective, cosine, sine, differential) of the per-blade values `v`, blade k at the
/// sine and cosine `sc[k]` of its azimuth.
pub fn coordinates(v: &[f64], sc: &[(f64, f64)]) -> [f64; 4] {
    let n = v.len() as f64;
    let (mut c0, mut cc, mut cs, mut cd) = (0.0, 0.0, 0.0, 0.0);
    for (k, (&x, &(s, c))) in v.iter().zip(sc).enumerate() {
        c0 += x;
        cc += x * c;
        cs += x * s;
        // (−1)ᵏ with k counted from 1.
        cd += if k % 2 == 0 { -x } else { x };
    }
    let d = if v.len().is_multiple_of(2) {
        cd / n
    } else {
        0.0
    };
    [c0 / n, 2.0 * cc / n, 2.0 * cs / n, d]
}

/// The per-blade values of the coordinates `m` (the inverse for N = 3, 4).
pub fn blade_values(m: [f64; 4], sc: &[(f64, f64)]) -> Vec<f64> {
    let even = sc.len().is_multiple_of(2);
    sc.iter()
        .enumerate()
        .map(|(k, &(s, c))| {
            let d = if even {
                if k % 2 == 0 { -m[3] } else { m[3] }
            } else {
                0.0
            };
            m[0] + m[1] * c + m[2] * s + d
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn azimuths(psi: f64, n: usize) -> Vec<(f64, f64)> {
        (0..n).map(|k| blade_azimuth(psi, k, n).sin_cos()).collect()
    }

    /// A prescribed blade signal βₖ = a + b cos ψₖ + c sin ψₖ + d(−1)ᵏ: the coordinates are
    /// (a, b, c, d) for N = 4 and (a, b, c, 0) for N = 3 with d = 0; the inverse recovers
    /// the blade values to round-off.
    #[test]
    fn closed_form_and_inverse() {
        let (a, b, c, d) = (0.03, -0.012, 0.007, 0.002);
        for psi in [0.0, 0.4, 2.9, -1.3] {
            for (n, dd) in [(4, d), (3, 0.0), (6, d)] {
                let sc = azimuths(psi, n);
                let v: Vec<f64> = sc
                    .iter()
                    .enumerate()
                    .map(|(k, &(s, co))| a + b * co + c * s + if k % 2 == 0 { -dd } else { dd })
                    .collect();
                let m = coordinates(&v, &sc);
                for (got, want) in m.iter().zip([a, b, c, dd]) {
                    assert!((got - want).abs() < 1e-16, "N {n} ψ {psi}: {m:?}");
                }
                let back = blade_values(m, &sc);
                for (x, y) in back.iter().zip(&v) {
                    assert!((x - y).abs() < 1e-16, "N {n}: {back:?} {v:?}");
                }
            }
        }
    }
}
