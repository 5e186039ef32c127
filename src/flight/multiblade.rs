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

use nalgebra::DMatrix;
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

/// The complete multiblade transform of N blades, for linear models (Bir, *Multi-blade
/// coordinate transformation and its application to wind turbine analysis*, AIAA
/// 2008-1300, eqs. 5–13 — OpenFAST's MBC3): the blade values are β = T m with the N
/// coordinates m = (collective, cos 1ψ, sin 1ψ, …, cos nψ, sin nψ, differential (even N)),
/// n = ⌊(N−1)/2⌋, Tₖⱼ the basis function j at blade k's azimuth ψₖ:
/// 1, cos jψₖ, sin jψₖ, (−1)ᵏ (k counted from 1). T is square and invertible for every N;
/// for N = 3, 4 its inverse is [`coordinates`]. `dt`, `ddt` are dT/dψ and d²T/dψ².
#[derive(Debug, Clone)]
pub struct Basis {
    /// T, N × N.
    pub t: DMatrix<f64>,
    /// dT/dψ.
    pub dt: DMatrix<f64>,
    /// d²T/dψ².
    pub ddt: DMatrix<f64>,
    /// The coordinates' names, in column order: `collective`, `cos1`, `sin1`, …,
    /// `differential`.
    pub names: Vec<String>,
}

impl Basis {
    /// The basis at blade 1's azimuth `psi` for `n` blades.
    pub fn at(psi: f64, n: usize) -> Basis {
        let harmonics = (n.max(1) - 1) / 2;
        let mut names = vec!["collective".to_string()];
        for h in 1..=harmonics {
            names.push(format!("cos{h}"));
            names.push(format!("sin{h}"));
        }
        let even = n >= 2 && n.is_multiple_of(2);
        if even {
            names.push("differential".into());
        }
        let (mut t, mut dt, mut ddt) = (
            DMatrix::zeros(n, n),
            DMatrix::zeros(n, n),
            DMatrix::zeros(n, n),
        );
        for k in 0..n {
            let pk = blade_azimuth(psi, k, n);
            t[(k, 0)] = 1.0;
            for h in 1..=harmonics {
                let hf = h as f64;
                let (s, c) = (hf * pk).sin_cos();
                let (jc, js) = (2 * h - 1, 2 * h);
                t[(k, jc)] = c;
                t[(k, js)] = s;
                dt[(k, jc)] = -hf * s;
                dt[(k, js)] = hf * c;
                ddt[(k, jc)] = -hf * hf * c;
                ddt[(k, js)] = -hf * hf * s;
            }
            if even {
                t[(k, n - 1)] = if k % 2 == 0 { -1.0 } else { 1.0 };
            }
        }
        Basis { t, dt, ddt, names }
    }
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

    /// The complete basis inverts for every N, agrees with [`coordinates`] for N = 3, 4, and
    /// its derivatives are T's by central differences.
    #[test]
    fn basis_is_complete_and_consistent() {
        for n in 1..=8 {
            let psi = 0.7;
            let b = Basis::at(psi, n);
            assert_eq!(b.names.len(), n);
            let inv = b.t.clone().try_inverse().expect("invertible");
            if n == 3 || n == 4 {
                let sc = azimuths(psi, n);
                let v: Vec<f64> = (0..n).map(|k| 0.1 * k as f64 + 0.03).collect();
                let m = coordinates(&v, &sc);
                let mi = &inv * nalgebra::DVector::from_vec(v.clone());
                for j in 0..n {
                    let want = if j == n - 1 && n == 4 { m[3] } else { m[j] };
                    assert!((mi[j] - want).abs() < 1e-15, "N {n}: {mi} {m:?}");
                }
            }
            let h = 1e-5;
            let (p, q) = (Basis::at(psi + h, n), Basis::at(psi - h, n));
            let d = (&p.t - &q.t) / (2.0 * h);
            let dd = (&p.t - 2.0 * &b.t + &q.t) / (h * h);
            assert!((d - &b.dt).amax() < 1e-9, "N {n}");
            assert!((dd - &b.ddt).amax() < 1e-4, "N {n}");
        }
    }
}
