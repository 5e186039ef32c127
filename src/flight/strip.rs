//! Quasi-steady blade-element (strip) loads of one section in forward flight.
//!
//! The section sees the air at U_T (tangential, positive onto the leading edge), U_P
//! (perpendicular to the disc, positive down through it) and pitch θ. Two load models:
//!
//! **Linear lift** (the default): the paper's Eq. 21 with small angles, extended to reverse
//! flow by writing U_T² as U_T|U_T| (the usual treatment of linear lift in forward-flight
//! rotor analysis, e.g. Johnson, *Helicopter Theory*, 1980, ch. 5): with k = ½ρca,
//!
//! ```text
//! F_n = k (θ U_T|U_T| − U_P|U_T|)                  normal force, up,
//! F_t = −k (θ U_P|U_T| − U_P² sgn U_T) − ½ρc c_d0 U_T|U_T|   in-plane, direction of rotation,
//! M   = arm · F_n                                       nose-up about the elastic axis (Eq. 22).
//! ```
//!
//! In normal flow (U_T > 0) F_n is Eq. 21's k(α u_t² − u_p u_t) and F_t = −(F_n φ + D) with
//! φ = U_P/U_T the inflow angle (the induced drag and the profile drag). In reverse flow the
//! lift keeps its sign convention relative to the flow and the drag turns (ours, stated).
//!
//! **Airfoil table** ([`Polar`]): exact angles, α = θ − atan2(U_P, U_T) wrapped to (−π, π],
//! U² = U_T² + U_P², Mach U/a, L = ½ρcU² c_l, D = ½ρcU² c_d, and
//!
//! ```text
//! F_n = L cos φ − D sin φ,   F_t = −L sin φ − D cos φ,   M = arm · F_n + ½ρc²U² c_m,
//! ```
//!
//! φ = atan2(U_P, U_T): stall, reverse flow and compressibility are the table's.
//!
//! Left out (stated): in reverse flow the aerodynamic centre moves to about the 3/4 chord; the
//! moment here keeps the arm of Eq. 22 (the table's c_m is about the quarter chord as tabulated).
//!
//! **Tip loss** (optional): Prandtl's factor F = (2/π) arccos e^{−f},
//! f = (N/2)(R − r)/(r |sin φ|) (the blade-element-momentum form, e.g. AeroDyn's), multiplies
//! the lift (not the profile drag).

use crate::aero::table::wrap_angle;

/// A section polar: (c_l, c_d, c_m) at angle of attack α (rad, any value) and Mach number.
pub trait Polar: std::fmt::Debug + Send + Sync {
    /// Lift, drag and quarter-chord moment coefficients.
    fn coefficients(&self, alpha: f64, mach: f64) -> (f64, f64, f64);
}

/// The section constants of the strip loads.
#[derive(Debug, Clone)]
pub struct Strip {
    /// ρ, kg/m³.
    pub rho: f64,
    /// Chord, m.
    pub chord: f64,
    /// Lift-curve slope a, 1/rad (linear model).
    pub lift_slope: f64,
    /// Profile drag coefficient c_d0 (linear model).
    pub cd0: f64,
    /// Arm of Eq. 22 (aerodynamic centre ahead of the elastic axis), m.
    pub arm: f64,
    /// Speed of sound, m/s (the table's Mach number).
    pub speed_of_sound: f64,
    /// Blades N of Prandtl's tip loss, or None for no tip loss.
    pub tip_loss_blades: Option<f64>,
    /// The airfoil table, or None for linear lift.
    pub polar: Option<std::sync::Arc<dyn Polar>>,
}

/// The loads per unit span of one section.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SectionLoads {
    /// Normal (out-of-plane) force, up, N/m.
    pub normal: f64,
    /// In-plane force, in the direction of rotation, N/m.
    pub inplane: f64,
    /// Pitching moment about the elastic axis, nose up, N m/m.
    pub moment: f64,
}

impl Strip {
    /// Prandtl's tip-loss factor at radius `r` of a rotor of radius `big_r`, inflow angle
    /// with sine `sin_phi` (1 without tip loss).
    pub fn tip_loss(&self, r: f64, big_r: f64, sin_phi: f64) -> f64 {
        let Some(n) = self.tip_loss_blades else {
            return 1.0;
        };
        if r >= big_r {
            return 0.0;
        }
        let s = sin_phi.abs().max(1e-6);
        let f = 0.5 * n * (big_r - r) / (r.max(1e-9) * s);
        (2.0 / std::f64::consts::PI) * (-f).exp().clamp(0.0, 1.0).acos()
    }

    /// The angle of attack at (U_T, U_P, θ), rad: θ − U_P/U_T of linear lift (θ at U_T = 0),
    /// θ − atan2(U_P, U_T) wrapped with an airfoil table. Apart from [`Strip::loads`]: the
    /// station loop does not need it, only the probe outputs.
    pub fn alpha(&self, ut: f64, up: f64, theta: f64) -> f64 {
        match &self.polar {
            None if ut != 0.0 => theta - up / ut,
            None => theta,
            Some(_) if ut == 0.0 && up == 0.0 => theta,
            Some(_) => wrap_angle(theta - up.atan2(ut)),
        }
    }

    /// Prandtl's factor at (U_T, U_P), radius `r` of `big_r`; 1 without tip loss, with no
    /// square root or division spent on it.
    fn loss(&self, ut: f64, up: f64, r: f64, big_r: f64) -> f64 {
        if self.tip_loss_blades.is_none() {
            return 1.0;
        }
        let u = (ut * ut + up * up).sqrt();
        let sin_phi = if u > 0.0 { up / u } else { 0.0 };
        self.tip_loss(r, big_r, sin_phi)
    }

    /// The loads at (U_T, U_P, θ), radius `r` of `big_r`.
    pub fn loads(&self, ut: f64, up: f64, theta: f64, r: f64, big_r: f64) -> SectionLoads {
        let fl = self.loss(ut, up, r, big_r);
        match &self.polar {
            None => {
                let k = 0.5 * self.rho * self.chord * self.lift_slope;
                let at = ut.abs();
                let sgn = if ut >= 0.0 { 1.0 } else { -1.0 };
                let normal = fl * k * (theta * ut * at - up * at);
                let induced = -fl * k * (theta * up * at - up * up * sgn);
                let profile = -0.5 * self.rho * self.chord * self.cd0 * ut * at;
                SectionLoads {
                    normal,
                    inplane: induced + profile,
                    moment: self.arm * normal,
                }
            }
            Some(p) => {
                let u2 = ut * ut + up * up;
                let u = u2.sqrt();
                if u == 0.0 {
                    return SectionLoads::default();
                }
                let phi = up.atan2(ut);
                let alpha = wrap_angle(theta - phi);
                let (cl, cd, cm) = p.coefficients(alpha, u / self.speed_of_sound);
                let q = 0.5 * self.rho * self.chord * u2;
                let (lift, drag) = (fl * q * cl, q * cd);
                let (cp, sp) = (ut / u, up / u);
                let normal = lift * cp - drag * sp;
                SectionLoads {
                    normal,
                    inplane: -lift * sp - drag * cp,
                    moment: self.arm * normal + q * self.chord * cm,
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strip() -> Strip {
        Strip {
            rho: 1.225,
            chord: 0.27,
            lift_slope: 5.7,
            cd0: 0.01,
            arm: 0.05,
            speed_of_sound: 340.0,
            tip_loss_blades: None,
            polar: None,
        }
    }

    /// Normal flow: Eq. 21 k(α u_t² − u_p u_t) and F_t = −(F_n φ + D).
    #[test]
    fn normal_flow_is_eq21_with_induced_and_profile_drag() {
        let s = strip();
        let (ut, up, th) = (150.0, 10.0, 0.1);
        let l = s.loads(ut, up, th, 3.0, 4.91);
        let k = 0.5 * 1.225 * 0.27 * 5.7;
        assert!((l.normal - k * (th * ut * ut - up * ut)).abs() < 1e-9);
        let d = 0.5 * 1.225 * 0.27 * 0.01 * ut * ut;
        assert!((l.inplane + l.normal * up / ut + d).abs() < 1e-9);
        assert!((l.moment - 0.05 * l.normal).abs() < 1e-12);
        assert!((s.alpha(ut, up, th) - (th - up / ut)).abs() < 1e-15);
    }

    /// A flat plate at θ = 0 in reverse flow with a down-flow is pushed down (the down-flow
    /// hits the upper surface whatever the chordwise flow), and at θ > 0 with no down-flow
    /// too (the flow meets the upper surface from the trailing edge).
    #[test]
    fn reverse_flow_signs() {
        let s = strip();
        assert!(s.loads(-20.0, 5.0, 0.0, 0.5, 4.91).normal < 0.0);
        assert!(s.loads(-20.0, 0.0, 0.1, 0.5, 4.91).normal < 0.0);
        // The profile drag turns with the flow: it pushes the blade backwards in normal
        // flow, forwards in reverse flow.
        let s0 = Strip {
            lift_slope: 0.0,
            ..strip()
        };
        assert!(s0.loads(30.0, 0.0, 0.0, 1.0, 4.91).inplane < 0.0);
        assert!(s0.loads(-30.0, 0.0, 0.0, 1.0, 4.91).inplane > 0.0);
    }

    /// A linear polar through the table path equals the linear model to first order in the
    /// inflow angle φ: they differ by the drag's normal component D sin φ, of relative size
    /// (c_d/c_l) φ ≈ 2.5·10⁻⁴ here, and by O(φ²).
    #[derive(Debug)]
    struct Thin;
    impl Polar for Thin {
        fn coefficients(&self, alpha: f64, _mach: f64) -> (f64, f64, f64) {
            (5.7 * alpha, 0.01, 0.0)
        }
    }

    #[test]
    fn the_table_path_agrees_with_the_linear_model_at_small_angles() {
        let lin = strip();
        let tab = Strip {
            polar: Some(std::sync::Arc::new(Thin)),
            ..strip()
        };
        let (ut, up, th) = (200.0, 0.5, 0.02);
        let (a, b) = (
            lin.loads(ut, up, th, 4.0, 4.91),
            tab.loads(ut, up, th, 4.0, 4.91),
        );
        assert!((a.normal / b.normal - 1.0).abs() < 5e-4, "{a:?} {b:?}");
        assert!((a.inplane / b.inplane - 1.0).abs() < 1e-3, "{a:?} {b:?}");
    }

    /// Prandtl's factor: 0 at the tip, → 1 inboard, and the closed form at one point.
    #[test]
    fn prandtl_tip_loss() {
        let s = Strip {
            tip_loss_blades: Some(4.0),
            ..strip()
        };
        assert_eq!(s.tip_loss(4.91, 4.91, 0.05), 0.0);
        assert!((s.tip_loss(1.0, 4.91, 0.05) - 1.0).abs() < 1e-12);
        let (r, big_r, sp): (f64, f64, f64) = (4.7, 4.91, 0.06);
        let f = 2.0 * (big_r - r) / (r * sp);
        let expect = 2.0 / std::f64::consts::PI * (-f).exp().acos();
        assert!((s.tip_loss(r, big_r, sp) - expect).abs() < 1e-15);
    }
}
