//! Classical lamination theory for the composite shell (paper Eqs. 1 and 11).
//!
//! A ply of an orthotropic material (E₁, E₂, G₁₂, ν₁₂) has the reduced stiffness
//!
//! ```text
//! Q11 = E1/(1−ν12ν21)   Q22 = E2/(1−ν12ν21)   Q12 = ν12·Q22   Q66 = G12,   ν21 = ν12·E2/E1
//! ```
//!
//! rotated to the laminate axes by the ply angle θ (Q̄ = T⁻¹ Q T⁻ᵀ). With the plies stacked
//! from z = −h/2 to z = h/2,
//!
//! ```text
//! A = Σ Q̄ₖ (zₖ − zₖ₋₁),   B = ½ Σ Q̄ₖ (zₖ² − zₖ₋₁²),   D = ⅓ Σ Q̄ₖ (zₖ³ − zₖ₋₁³).
//! ```
//!
//! The shell's equivalent axial modulus is Eq. 1, E_shell = (A11·A22 − A12²)/(h·A22), and its
//! shear modulus Eq. 11, G_shell = A66/h. The paper says only "a balanced laminate built up
//! with four plies"; the project's default `[45/-45]s` reproduces its Tables 5–6 (PAPER-NOTES.md
//! item 1).

use crate::numeric::short::Quoted;
use nalgebra::Matrix3;
use std::fmt;

/// Elastic constants of one unidirectional ply (paper Table 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlyMaterial {
    /// E₁, modulus along the fibres, Pa.
    pub e1: f64,
    /// E₂, modulus across the fibres, Pa.
    pub e2: f64,
    /// G₁₂, in-plane shear modulus, Pa.
    pub g12: f64,
    /// ν₁₂, major Poisson's ratio.
    pub nu12: f64,
}

impl PlyMaterial {
    /// Reduced (plane-stress) stiffness Q in the ply axes, Voigt order (1, 2, 6).
    pub fn reduced_stiffness(&self) -> Matrix3<f64> {
        let nu21 = self.nu12 * self.e2 / self.e1;
        let d = 1.0 - self.nu12 * nu21;
        let q11 = self.e1 / d;
        let q22 = self.e2 / d;
        let q12 = self.nu12 * q22;
        Matrix3::new(q11, q12, 0.0, q12, q22, 0.0, 0.0, 0.0, self.g12)
    }

    /// Transformed reduced stiffness Q̄(θ) of a ply at angle `theta` (rad) to the laminate x axis.
    pub fn transformed_stiffness(&self, theta: f64) -> Matrix3<f64> {
        let q = self.reduced_stiffness();
        let (q11, q12, q22, q66) = (q[(0, 0)], q[(0, 1)], q[(1, 1)], q[(2, 2)]);
        let (s, c) = theta.sin_cos();
        let (c2, s2) = (c * c, s * s);
        let (c4, s4, c2s2) = (c2 * c2, s2 * s2, c2 * s2);
        let b11 = q11 * c4 + 2.0 * (q12 + 2.0 * q66) * c2s2 + q22 * s4;
        let b22 = q11 * s4 + 2.0 * (q12 + 2.0 * q66) * c2s2 + q22 * c4;
        let b12 = (q11 + q22 - 4.0 * q66) * c2s2 + q12 * (c4 + s4);
        let b66 = (q11 + q22 - 2.0 * q12 - 2.0 * q66) * c2s2 + q66 * (c4 + s4);
        let b16 = (q11 - q12 - 2.0 * q66) * s * c * c2 + (q12 - q22 + 2.0 * q66) * s * s2 * c;
        let b26 = (q11 - q12 - 2.0 * q66) * s * s2 * c + (q12 - q22 + 2.0 * q66) * s * c * c2;
        Matrix3::new(b11, b12, b16, b12, b22, b26, b16, b26, b66)
    }
}

/// A malformed layup string; the message names the offending token.
#[derive(Debug, Clone, PartialEq)]
pub struct LayupError {
    /// The whole layup string as given.
    pub layup: String,
    /// What is wrong, naming the token.
    pub reason: String,
}

impl fmt::Display for LayupError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "shell.layup = {}: {}", Quoted(&self.layup), self.reason)
    }
}

impl std::error::Error for LayupError {}

/// Ply angles (rad) from bottom (z = −h/2) to top, parsed from the standard notation.
///
/// Grammar: `[` token (`/` token)* `]` then optionally a repeat count and/or `s` (symmetric), as
/// in `[0/90/±45]s`, `[45/-45/-45/45]`, `[0_2/90]s`, `[0/90]2s`. A token is an angle in degrees
/// with an optional sign, `±`/`+-` (expands to +a, −a) or `∓`/`-+`, and an optional `_n`
/// repetition. Brackets may be left out for a plain list (`45/-45/-45/45`).
pub fn parse_layup(layup: &str) -> Result<Vec<f64>, LayupError> {
    let err = |reason: String| LayupError {
        layup: layup.to_string(),
        reason,
    };
    let s = layup.trim();
    if s.is_empty() {
        return Err(err("empty layup".into()));
    }
    let (body, suffix) = if let Some(rest) = s.strip_prefix('[') {
        let close = rest
            .find(']')
            .ok_or_else(|| err("missing closing ']'".into()))?;
        (&rest[..close], rest[close + 1..].trim())
    } else {
        (s, "")
    };
    let mut plies = Vec::new();
    for token in body.split('/') {
        let token = token.trim();
        if token.is_empty() {
            return Err(err("empty ply between '/'".into()));
        }
        let (angle_part, count) = match token.split_once('_') {
            Some((a, n)) => {
                let n: usize = n
                    .trim()
                    .parse()
                    .ok()
                    .filter(|&n| (1..=100).contains(&n))
                    .ok_or_else(|| err(format!("bad repetition count in token \"{token}\"")))?;
                (a.trim(), n)
            }
            None => (token, 1),
        };
        let (signs, magnitude): (&[f64], &str) = if let Some(m) = angle_part
            .strip_prefix('±')
            .or_else(|| angle_part.strip_prefix("+-"))
        {
            (&[1.0, -1.0], m)
        } else if let Some(m) = angle_part
            .strip_prefix('∓')
            .or_else(|| angle_part.strip_prefix("-+"))
        {
            (&[-1.0, 1.0], m)
        } else {
            (&[1.0], angle_part)
        };
        let deg: f64 = magnitude
            .trim()
            .parse()
            .ok()
            .filter(|d: &f64| d.is_finite() && d.abs() <= 360.0)
            .ok_or_else(|| err(format!("bad ply angle in token \"{token}\"")))?;
        for _ in 0..count {
            for sign in signs {
                plies.push(sign * deg.to_radians());
            }
        }
    }
    let (repeat_text, symmetric) = match suffix.strip_suffix(['s', 'S']) {
        Some(r) => (r.trim(), true),
        None => (suffix, false),
    };
    let repeat: usize = if repeat_text.is_empty() {
        1
    } else {
        repeat_text
            .parse()
            .ok()
            .filter(|&n| (1..=100).contains(&n))
            .ok_or_else(|| err(format!("bad suffix \"{suffix}\" after ']'")))?
    };
    let base = plies.clone();
    for _ in 1..repeat {
        plies.extend_from_slice(&base);
    }
    if symmetric {
        let mirrored: Vec<f64> = plies.iter().rev().copied().collect();
        plies.extend(mirrored);
    }
    if plies.len() > 1000 {
        return Err(err(format!("{} plies is more than 1000", plies.len())));
    }
    Ok(plies)
}

/// The A, B, D stiffness matrices of a laminate (N/m, N, N m).
#[derive(Debug, Clone, PartialEq)]
pub struct Laminate {
    /// Total thickness h, m.
    pub thickness: f64,
    /// Ply angles from bottom to top, rad.
    pub plies: Vec<f64>,
    /// Extensional stiffness A, N/m.
    pub a: Matrix3<f64>,
    /// Coupling stiffness B, N.
    pub b: Matrix3<f64>,
    /// Bending stiffness D, N m.
    pub d: Matrix3<f64>,
}

impl Laminate {
    /// Laminate of equal-thickness plies (ply thickness = `thickness` / number of plies).
    pub fn new(material: &PlyMaterial, plies: &[f64], thickness: f64) -> Laminate {
        let n = plies.len().max(1) as f64;
        let t = thickness / n;
        let mut a = Matrix3::zeros();
        let mut b = Matrix3::zeros();
        let mut d = Matrix3::zeros();
        for (k, &theta) in plies.iter().enumerate() {
            let q = material.transformed_stiffness(theta);
            let z0 = -thickness / 2.0 + k as f64 * t;
            let z1 = z0 + t;
            a += q * (z1 - z0);
            b += q * ((z1 * z1 - z0 * z0) / 2.0);
            d += q * ((z1.powi(3) - z0.powi(3)) / 3.0);
        }
        Laminate {
            thickness,
            plies: plies.to_vec(),
            a,
            b,
            d,
        }
    }

    /// Eq. 1: E_shell = (A11·A22 − A12²)/(h·A22), Pa.
    pub fn e_shell(&self) -> f64 {
        let a = &self.a;
        (a[(0, 0)] * a[(1, 1)] - a[(0, 1)] * a[(0, 1)]) / (self.thickness * a[(1, 1)])
    }

    /// Eq. 11: G_shell = A66/h, Pa.
    pub fn g_shell(&self) -> f64 {
        self.a[(2, 2)] / self.thickness
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GLASS: PlyMaterial = PlyMaterial {
        e1: 45e9,
        e2: 12e9,
        g12: 5.5e9,
        nu12: 0.28,
    };

    fn deg(v: &[f64]) -> Vec<f64> {
        v.iter().map(|d| d.to_radians()).collect()
    }

    #[test]
    fn parses_standard_notation() {
        assert_eq!(
            parse_layup("[45/-45]s").unwrap(),
            deg(&[45., -45., -45., 45.])
        );
        assert_eq!(
            parse_layup("[0/90/±45]s").unwrap(),
            deg(&[0., 90., 45., -45., -45., 45., 90., 0.])
        );
        assert_eq!(
            parse_layup("[0_2/90]s").unwrap(),
            deg(&[0., 0., 90., 90., 0., 0.])
        );
        assert_eq!(
            parse_layup("[0/90]2s").unwrap(),
            deg(&[0., 90., 0., 90., 90., 0., 90., 0.])
        );
        assert_eq!(
            parse_layup("45/-45/-45/45").unwrap(),
            deg(&[45., -45., -45., 45.])
        );
        assert_eq!(parse_layup("[+-30]").unwrap(), deg(&[30., -30.]));
    }

    #[test]
    fn malformed_layups_name_the_token() {
        for (bad, token) in [
            ("[45/x5]s", "x5"),
            ("[45//45]", "empty ply"),
            ("[45/-45", "']'"),
            ("[0_0/90]", "0_0"),
            ("[0/90]q", "q"),
            ("", "empty"),
            ("[1e9]", "1e9"),
        ] {
            let e = parse_layup(bad).unwrap_err();
            let msg = e.to_string();
            assert!(msg.contains(token), "{bad}: {msg}");
            assert!(msg.starts_with("shell.layup"), "{msg}");
        }
    }

    /// Unidirectional 0° laminate: A = Q·h exactly, so E_shell = E₁ (Eq. 1 removes the
    /// Poisson coupling: (Q11Q22 − Q12²)/Q22 = E₁) and G_shell = G₁₂.
    #[test]
    fn unidirectional_recovers_ply_moduli() {
        let lam = Laminate::new(&GLASS, &deg(&[0.0; 4]), 0.002);
        assert!((lam.e_shell() / 45e9 - 1.0).abs() < 1e-12);
        assert!((lam.g_shell() / 5.5e9 - 1.0).abs() < 1e-12);
        assert!(lam.b.norm() < 1e-6);
    }

    /// Angle-ply ±45 worked by hand: Q̄11 = (Q11 + Q22 + 2Q12 + 4Q66)/4,
    /// Q̄12 = (Q11 + Q22 − 4Q66)/4 + Q12/2, Q̄66 = (Q11 + Q22 − 2Q12)/4 (at 45°), Q̄16 = ±(Q11 − Q22)/4.
    /// In a [45/-45]s laminate the ±Q̄16 cancel in A, and B = 0 (symmetric).
    #[test]
    fn angle_ply_by_hand() {
        let q = GLASS.reduced_stiffness();
        let (q11, q12, q22, q66) = (q[(0, 0)], q[(0, 1)], q[(1, 1)], q[(2, 2)]);
        let h = 0.002;
        let lam = Laminate::new(&GLASS, &parse_layup("[45/-45]s").unwrap(), h);
        let a11 = (q11 + q22 + 2.0 * q12 + 4.0 * q66) / 4.0 * h;
        let a12 = ((q11 + q22 - 4.0 * q66) / 4.0 + q12 / 2.0) * h;
        let a66 = (q11 + q22 - 2.0 * q12) / 4.0 * h;
        assert!((lam.a[(0, 0)] / a11 - 1.0).abs() < 1e-12);
        assert!((lam.a[(0, 1)] / a12 - 1.0).abs() < 1e-12);
        assert!((lam.a[(2, 2)] / a66 - 1.0).abs() < 1e-12);
        assert!(lam.a[(0, 2)].abs() < 1e-6 * a11);
        assert!(lam.b.norm() < 1e-6);
        // D16 does not vanish for [45/-45]s: (45 outer plies dominate): D16 = Q̄16 h³/12 · (1 − 2·(1/8)·...)
        // worked: outer plies z ∈ ±[h/4, h/2] carry +Q̄16, inner −Q̄16 → D16 = Q̄16·(2/3)((h/2)³ − 2(h/4)³) .
        let q16 = (q11 - q22) / 4.0;
        let d16 = q16 * (2.0 / 3.0) * ((h / 2.0_f64).powi(3) - 2.0 * (h / 4.0_f64).powi(3));
        assert!((lam.d[(0, 2)] / d16 - 1.0).abs() < 1e-9);
        // PAPER-NOTES item 1: E_shell ≈ 16.44 GPa, G_shell ≈ 12.84 GPa.
        assert!(
            (lam.e_shell() / 16.44e9 - 1.0).abs() < 1e-3,
            "{}",
            lam.e_shell()
        );
        assert!(
            (lam.g_shell() / 12.84e9 - 1.0).abs() < 1e-3,
            "{}",
            lam.g_shell()
        );
    }

    /// Cross-ply [0/90]s by hand: A11 = A22 = (Q11 + Q22)h/2, A12 = Q12 h, A66 = Q66 h;
    /// D11 = Q11·(2/3)((h/2)³ − (h/4)³) + Q22·(2/3)(h/4)³.
    #[test]
    fn cross_ply_by_hand() {
        let q = GLASS.reduced_stiffness();
        let (q11, q12, q22, q66) = (q[(0, 0)], q[(0, 1)], q[(1, 1)], q[(2, 2)]);
        let h = 0.002;
        let lam = Laminate::new(&GLASS, &parse_layup("[0/90]s").unwrap(), h);
        assert!((lam.a[(0, 0)] / ((q11 + q22) * h / 2.0) - 1.0).abs() < 1e-12);
        assert!((lam.a[(1, 1)] / ((q11 + q22) * h / 2.0) - 1.0).abs() < 1e-12);
        assert!((lam.a[(0, 1)] / (q12 * h) - 1.0).abs() < 1e-12);
        assert!((lam.a[(2, 2)] / (q66 * h) - 1.0).abs() < 1e-12);
        let d11 = q11 * (2.0 / 3.0) * ((h / 2.0_f64).powi(3) - (h / 4.0_f64).powi(3))
            + q22 * (2.0 / 3.0) * (h / 4.0_f64).powi(3);
        assert!((lam.d[(0, 0)] / d11 - 1.0).abs() < 1e-12);
    }

    /// An unsymmetric [0/90] laminate has B11 = (Q22 − Q11)h²/8 ≠ 0.
    #[test]
    fn unsymmetric_coupling() {
        let q = GLASS.reduced_stiffness();
        let h = 0.002;
        let lam = Laminate::new(&GLASS, &parse_layup("[0/90]").unwrap(), h);
        let b11 = (q[(1, 1)] - q[(0, 0)]) * h * h / 8.0;
        assert!((lam.b[(0, 0)] / b11 - 1.0).abs() < 1e-12);
    }
}
