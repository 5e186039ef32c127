//! The sandwich cross-section computed from the airfoil (ours: the paper took these from CAD
//! and a 10th-degree MATLAB fit of the reference curve).
//!
//! * outer contour: the NACA profile at chord c (open trailing edge);
//! * shell: between the outer contour and its inward offset by h; its reference (mid) curve
//!   is the offset by h/2 (Eqs. 2–3);
//! * core: inside the offset by h, Rohacell forward of x = `rohacell_to`·c, honeycomb aft;
//! * torsion constants (approximations, documented as such): Bredt–Batho for the shell cell,
//!   γ = 4A_m²t/∮ds, and Saint-Venant's estimate for the solid core, γ ≈ A⁴/(4π²J_p);
//! * the shear centre of the shell cell (the core's shear stiffness, G_core/G_shell ≈ 0.4 %,
//!   is neglected there).

use super::airfoil::{Naca, Profile};
use super::polygon::{AreaProperties, clip_to_strip};
use super::thin_wall::{self, ThinWallCell};
use crate::numeric::short::Short;
use std::f64::consts::PI;

/// Everything the airfoil gives the section analysis.
#[derive(Debug, Clone)]
pub struct AirfoilSection {
    /// Outer contour.
    pub outer: Profile,
    /// Reference (mid) curve of the shell, offset h/2.
    pub mid: Profile,
    /// Inner contour of the shell, offset h.
    pub inner: Profile,
    /// The solid outer section.
    pub solid: AreaProperties,
    /// The shell (solid minus inner region).
    pub shell: AreaProperties,
    /// The Rohacell part of the core.
    pub rohacell: AreaProperties,
    /// The honeycomb part of the core.
    pub honeycomb: AreaProperties,
    /// The whole core.
    pub core: AreaProperties,
    /// The shell as a thin-walled cell on its mid-line.
    pub cell: ThinWallCell,
    /// Arc lengths of the upper and lower reference curves, m (Eq. 2).
    pub s_upper: f64,
    /// See `s_upper`.
    pub s_lower: f64,
    /// ∫(y − ȳ_shell)² ds over both reference curves, m³ (the bracket of Eq. 3).
    pub reference_y2: f64,
    /// Saint-Venant torsion constant of the core, m⁴.
    pub gamma_core: f64,
}

/// ∫ (y − y0)² ds along a polyline, exact for straight segments.
fn y2_integral(points: &[[f64; 2]], y0: f64) -> f64 {
    points
        .windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let l = (b[0] - a[0]).hypot(b[1] - a[1]);
            let (y1, y2) = (a[1] - y0, b[1] - y0);
            l * (y1 * y1 + y1 * y2 + y2 * y2) / 3.0
        })
        .sum()
}

impl AirfoilSection {
    /// Build the section; errors name the variable (`blade.airfoil`, `shell.thickness`).
    pub fn new(
        airfoil: &str,
        chord: f64,
        thickness: f64,
        rohacell_to: f64,
        points: usize,
    ) -> Result<AirfoilSection, String> {
        let naca = Naca::parse(airfoil).map_err(|e| format!("blade.airfoil: {e}"))?;
        let outer = Profile::naca(&naca, chord, points, false);
        let too_thick = |e: &dyn std::fmt::Display| {
            format!(
                "shell.thickness = {}: too thick for a {} m {airfoil} (maximum thickness {} m): {e}",
                Short(thickness),
                Short(chord),
                Short(outer.max_thickness())
            )
        };
        let mid = outer
            .offset_inward(thickness / 2.0)
            .map_err(|e| too_thick(&e))?;
        let inner = outer.offset_inward(thickness).map_err(|e| too_thick(&e))?;
        let solid = AreaProperties::of_polygon(&outer.polygon());
        let inner_poly = inner.polygon();
        let core = AreaProperties::of_polygon(&inner_poly);
        let shell = solid.subtract(&core);
        let x_split = rohacell_to * chord;
        let part = |x0: f64, x1: f64| {
            let p = clip_to_strip(&inner_poly, x0, x1);
            if p.len() < 3 {
                AreaProperties::ZERO
            } else {
                AreaProperties::of_polygon(&p)
            }
        };
        let rohacell = part(-1.0, x_split);
        let honeycomb = part(x_split, 2.0 * chord + 1.0);
        let cell = thin_wall::analyse(&mid.polygon(), thickness);
        let reference_y2 = y2_integral(&mid.upper, shell.cy) + y2_integral(&mid.lower, shell.cy);
        let gamma_core = core.area.powi(4) / (4.0 * PI * PI * core.polar());
        Ok(AirfoilSection {
            s_upper: mid.upper_length(),
            s_lower: mid.lower_length(),
            outer,
            mid,
            inner,
            solid,
            shell,
            rohacell,
            honeycomb,
            core,
            cell,
            reference_y2,
            gamma_core,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bo105() -> AirfoilSection {
        AirfoilSection::new("NACA23012", 0.27, 0.002, 0.1812, 200).unwrap()
    }

    /// Against the values the paper lists (from CAD). Tolerances: areas 3 % (our offset is
    /// exact; the paper's A_shell is 1.06e-3 against perimeter·h ≈ 1.08e-3); the Rohacell split
    /// default was chosen for A_r; γ by the stated approximations within 15 %.
    #[test]
    fn matches_the_papers_listed_geometry() {
        let s = bo105();
        let rel = |a: f64, b: f64| (a / b - 1.0).abs();
        assert!(
            rel(s.shell.area, 1.06e-3) < 0.03,
            "A_shell {}",
            s.shell.area
        );
        assert!(
            rel(s.rohacell.area, 8.97e-4) < 0.005,
            "A_r {}",
            s.rohacell.area
        );
        assert!(
            rel(s.honeycomb.area, 4.03e-3) < 0.01,
            "A_h {}",
            s.honeycomb.area
        );
        assert!(rel(s.rohacell.area + s.honeycomb.area, s.core.area) < 1e-9);
        assert!(
            (s.shell.cy - 2.86e-3).abs() < 0.3e-3,
            "ybar_shell {}",
            s.shell.cy
        );
        assert!(
            (s.core.cy - 3.57e-3).abs() < 0.3e-3,
            "ybar_core {}",
            s.core.cy
        );
        assert!(
            rel(s.core.principal().0, 2.27e-7) < 0.05,
            "I_core {}",
            s.core.principal().0
        );
        assert!(
            rel(s.shell.principal().0, 1.33e-7) < 0.05,
            "I_shell {}",
            s.shell.principal().0
        );
        assert!(
            rel(s.cell.torsion_constant, 3.869e-7) < 0.15,
            "gamma_shell {}",
            s.cell.torsion_constant
        );
        assert!(
            rel(s.gamma_core, 7.839e-7) < 0.15,
            "gamma_core {}",
            s.gamma_core
        );
    }

    /// Eq. 3 is the thin-wall limit of the shell's second moment: B∫y²ds/E = (A/S)∫y²ds must
    /// approach the polygon's I_xx of the shell as h → 0 (relative gap of order h/thickness).
    #[test]
    fn eq3_is_the_thin_wall_limit() {
        for (h, tol) in [(0.002, 0.03), (0.0005, 0.01)] {
            let s = AirfoilSection::new("NACA23012", 0.27, h, 0.18, 400).unwrap();
            let eq3 = s.shell.area / (s.s_upper + s.s_lower) * s.reference_y2;
            assert!(
                (eq3 / s.shell.ixx - 1.0).abs() < tol,
                "h {h}: {eq3} vs {}",
                s.shell.ixx
            );
        }
    }

    #[test]
    fn too_thick_a_shell_is_named() {
        let e = AirfoilSection::new("NACA0012", 0.27, 0.04, 0.18, 200).unwrap_err();
        assert!(e.starts_with("shell.thickness = 0.04"), "{e}");
        let e = AirfoilSection::new("NACA12", 0.27, 0.002, 0.18, 200).unwrap_err();
        assert!(e.starts_with("blade.airfoil"), "{e}");
    }
}
