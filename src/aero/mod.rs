//! Blade-element hover aerodynamics (paper Eqs. 21–25) and trim.
//!
//! With the small-angle assumptions of the paper, the lift per length at station x is
//!
//! ```text
//! F_z/l (x, t) = ½ ρ c a (α u_t² − u_p u_t),   u_t = Ω (r₀ + x) + V∞ sin Ωt,      (Eqs. 21, 23)
//! M_x/l (x, t) = arm · F_z/l (x, t),                                            (Eq. 22)
//! u_p = √(W_g / (2 ρ A_d)) + δu,                                                (Eq. 24)
//! ```
//!
//! a quadratic polynomial in x (PAPER-NOTES.md "Useful structure"), so every span integral is
//! exact in closed form. Ours, beyond the paper: the root offset r₀ in u_t (Eq. 23 has Ωx), and
//! `inflow_delta` δu for a host's own inflow model.

use crate::numeric::short::Short;
use std::fmt;

pub mod table;

/// Largest trimmed pitch accepted: beyond it the linear, unstalled lift of Eq. 21 and its
/// small-angle assumption no longer hold.
pub const MAX_TRIM_PITCH: f64 = 0.35;

/// How input errors state the [`MAX_TRIM_PITCH`] range (a constant: inputs are checked on
/// every set).
pub const PITCH_RANGE: &str = "must lie within ±0.35 rad (linear unstalled lift)";

/// Blade-element parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BladeElement {
    /// ρ_air, kg/m³.
    pub rho: f64,
    /// Lift-curve slope a, 1/rad.
    pub lift_slope: f64,
    /// Chord c, m.
    pub chord: f64,
    /// Blade length l, m.
    pub length: f64,
    /// Root offset r₀, m.
    pub root_offset: f64,
}

impl BladeElement {
    /// ½ ρ c a.
    pub fn k(&self) -> f64 {
        0.5 * self.rho * self.chord * self.lift_slope
    }

    /// ∫₀ˡ (r₀ + x)ⁿ dx for n = 0, 1, 2.
    fn radius_moments(&self) -> [f64; 3] {
        let (r0, l) = (self.root_offset, self.length);
        let r1 = r0 + l;
        [
            l,
            (r1 * r1 - r0 * r0) / 2.0,
            (r1.powi(3) - r0.powi(3)) / 3.0,
        ]
    }

    /// Coefficients of F_z/l as a polynomial in x: F = c₀ + c₁x + c₂x², for pitch `alpha`,
    /// inflow `u_p`, rotor speed `omega` and the tangential gust `v` = V∞ sin Ωt.
    pub fn lift_polynomial(&self, alpha: f64, u_p: f64, omega: f64, v: f64) -> [f64; 3] {
        // u_t = a0 + a1 x with a0 = Ω r₀ + v, a1 = Ω.
        let k = self.k();
        let a0 = omega * self.root_offset + v;
        let a1 = omega;
        [
            k * (alpha * a0 * a0 - u_p * a0),
            k * (alpha * 2.0 * a0 * a1 - u_p * a1),
            k * alpha * a1 * a1,
        ]
    }

    /// Total lift ∫₀ˡ F_z/l dx, N.
    pub fn total_lift(&self, alpha: f64, u_p: f64, omega: f64, v: f64) -> f64 {
        let [i0, i1, i2] = self.radius_moments();
        let k = self.k();
        let u1 = omega * i1 + v * i0; // ∫ u_t
        let u2 = omega * omega * i2 + 2.0 * omega * v * i1 + v * v * i0; // ∫ u_t²
        k * (alpha * u2 - u_p * u1)
    }

    /// Eq. 25: the pitch α at which the lift averaged over one revolution equals `target`
    /// (⟨sin Ωt⟩ = 0, ⟨sin² Ωt⟩ = ½; ours: the paper states no averaging).
    pub fn trim_pitch(
        &self,
        target: f64,
        u_p: f64,
        omega: f64,
        v_inf: f64,
    ) -> Result<f64, AeroError> {
        let [i0, i1, i2] = self.radius_moments();
        let k = self.k();
        let mean_u2 = omega * omega * i2 + 0.5 * v_inf * v_inf * i0;
        let mean_u1 = omega * i1;
        if k * mean_u2 <= 0.0 || !mean_u2.is_finite() {
            return Err(AeroError(format!(
                "aero.lift_target = {}: unreachable, the blade has no dynamic pressure (rotor.omega = {}); {FIXED_ADVICE}",
                Short(target),
                Short(omega)
            )));
        }
        let alpha = (target / k + u_p * mean_u1) / mean_u2;
        if !alpha.is_finite() || alpha.abs() > MAX_TRIM_PITCH {
            return Err(AeroError(format!(
                "aero.lift_target = {}: unreachable, trim needs a pitch of {} rad ({} deg), beyond the {MAX_TRIM_PITCH} rad range of linear unstalled lift (Eq. 21) at rotor.omega = {}; {FIXED_ADVICE}",
                Short(target),
                Short(alpha),
                Short(alpha.to_degrees()),
                Short(omega)
            )));
        }
        Ok(alpha)
    }
}

/// What a failed trim tells the user to do instead (at rest, or far from the design speed).
const FIXED_ADVICE: &str =
    "choose rotor.pitch_mode = fixed (base pitch = rotor.pitch_base) or change aero.lift_target";

/// Eq. 24: hover inflow u_p = √(W_g / (2 ρ A_d)), m/s.
pub fn hover_inflow(gross_weight: f64, rho: f64, disk_area: f64) -> f64 {
    (gross_weight / (2.0 * rho * disk_area)).sqrt()
}

/// An aerodynamic input the model cannot meet; names the variable and its value.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroError(pub String);

impl fmt::Display for AeroError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for AeroError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pitch_range_message_states_the_limit() {
        assert!(PITCH_RANGE.contains(&format!("±{MAX_TRIM_PITCH} rad")));
    }

    fn bo105() -> BladeElement {
        BladeElement {
            rho: 1.225,
            lift_slope: 5.7,
            chord: 0.27,
            length: 4.91,
            root_offset: 0.0,
        }
    }

    /// PAPER-NOTES item 7: u_p ≈ 11.48 m/s; at α = 0.5° the lift is ≈ −5.2 kN; Eq. 25 is met
    /// at α ≈ 4.85°.
    #[test]
    fn paper_hover_case() {
        let be = bo105();
        let up = hover_inflow(24525.0, 1.225, 76.0);
        assert!((up - 11.48).abs() < 0.01, "{up}");
        let lift = be.total_lift(0.5f64.to_radians(), up, 44.5, 0.0);
        assert!((lift / -5.2e3 - 1.0).abs() < 0.02, "{lift}");
        let target = 24525.0 / 76.0 * 0.27 * 4.91;
        let a = be.trim_pitch(target, up, 44.5, 0.5).unwrap();
        assert!((a.to_degrees() - 4.85).abs() < 0.01, "{}", a.to_degrees());
    }

    /// The polynomial integrates (Simpson, exact for a quadratic) to the total lift, with a
    /// root offset and a gust, and matches a pointwise evaluation of Eq. 21.
    #[test]
    fn polynomial_matches_eq21() {
        let be = BladeElement {
            root_offset: 0.4,
            ..bo105()
        };
        let (alpha, up, om, v) = (0.07, 11.0, 40.0, 0.3);
        let c = be.lift_polynomial(alpha, up, om, v);
        let f = |x: f64| c[0] + c[1] * x + c[2] * x * x;
        for x in [0.0, 1.3, 4.91] {
            let ut = om * (0.4 + x) + v;
            let eq21 = 0.5 * 1.225 * ut * ut * 0.27 * 5.7 * (alpha - up / ut);
            assert!((f(x) - eq21).abs() < 1e-9 * eq21.abs().max(1.0));
        }
        let l = be.length;
        let simpson = l / 6.0 * (f(0.0) + 4.0 * f(l / 2.0) + f(l));
        assert!((simpson / be.total_lift(alpha, up, om, v) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn unreachable_target_is_named() {
        let be = bo105();
        let e = be.trim_pitch(1e6, 11.48, 44.5, 0.5).unwrap_err();
        assert!(e.0.starts_with("aero.lift_target = 1e6: "), "{}", e.0);
        assert!(be.trim_pitch(400.0, 11.48, 0.0, 0.0).is_err());
    }
}
