//! NACA 4- and 5-digit airfoils: designation parsing, thickness distribution, mean
//! lines, the outer contour of a section and its inward offsets (inner surface and
//! mid-surface of the blade shell).
//!
//! # Mathematics
//!
//! Thickness (both families, x = x/c, t = thickness ratio):
//!
//! ```text
//!   y_t/c = 5 t (0.2969 √x − 0.1260 x − 0.3516 x² + 0.2843 x³ + a₄ x⁴)
//!   a₄ = −0.1015 (standard, open trailing edge, y_t(1) = 0.00126·t/0.12)
//!   a₄ = −0.1036 (modified for a closed trailing edge, y_t(1) = 0)
//! ```
//!
//! The surfaces are laid off perpendicular to the mean line y_c(x), θ = atan(dy_c/dx):
//! `x_u = x − y_t sin θ, y_u = y_c + y_t cos θ, x_l = x + y_t sin θ, y_l = y_c − y_t cos θ`
//! (Abbott & von Doenhoff, *Theory of Wing Sections*, §6.4; NACA Report 824).
//!
//! Mean lines: see [`MeanLine`].
//!
//! # Departure from the reference paper
//!
//! The paper built the Bo 105 section in SolidWorks (CAD) from tabulated NACA 23012
//! ordinates and described the shell reference (mid) curve by a 10th-degree MATLAB
//! polynomial fit. Here everything is computed directly from the NACA equations: the
//! contour is sampled with cosine spacing, the offset curves are exact normal offsets
//! of that polyline, and area properties are exact polygon integrals
//! ([`super::polygon`]). Differences with respect to the paper are therefore of the
//! order of the CAD/fit modelling differences (for the Bo 105 section: inner region
//! 4.924e-3 m² here against 4.927e-3 m², shell 1.076e-3 m² against 1.06e-3 m²), not
//! discretisation errors (≈1e-5 relative at 200 points per side).

use super::polygon::{AreaProperties, polyline_length, signed_area};
use crate::numeric::short::Short;
use std::f64::consts::PI;
use std::fmt;

/// Default number of contour points per surface (leading edge to trailing edge,
/// inclusive). Area properties converge as 1/n²: at 200 points the error is ≈1e-5.
pub const DEFAULT_POINTS_PER_SIDE: usize = 200;

/// Coefficient of x⁴ in the thickness polynomial: standard (open trailing edge).
pub const A4_OPEN_TE: f64 = -0.1015;
/// Coefficient of x⁴ in the thickness polynomial: modified for a closed trailing edge.
pub const A4_CLOSED_TE: f64 = -0.1036;

/// Smallest accepted thickness TT (% of chord). The NACA polynomial works for any
/// thickness, but sections thinner than 3 % are not plausible for a rotor blade and a
/// value like "2301" is far more likely a truncated "23012" than a 1 % section.
pub const MIN_THICKNESS_PERCENT: u32 = 3;
/// Largest accepted thickness TT (% of chord).
pub const MAX_THICKNESS_PERCENT: u32 = 39;

/// Published NACA 5-digit *reflexed* mean lines for the design lift coefficient
/// cl_i = 0.3: `(mean line, p, r, k1, k2/k1)`, from Abbott & von Doenhoff, *Theory of
/// Wing Sections* (1959), §6.5 (also NACA Report 824).
///
/// These tabulated constants are what [`Naca::parse`] uses for reflexed lines (k1
/// scaled linearly with cl_i; k2/k1 recomputed from the tabulated r with
/// `k2/k1 = (3(r − p)² − r³)/(1 − r)³`, which reproduces the tabulated k2/k1 to its
/// three significant figures and puts the maximum camber exactly at p). Solving the
/// design conditions numerically ([`reflexed_mean_line_constants`]) reproduces r to
/// 0.6 % and k1 to 1.7 % (221), 0.7 % (231), ≤ 0.5 % (241, 251): the historical
/// constants give thin-airfoil cm_c/4 ≈ ±0.001 and cl_i = 0.300–0.305 rather than
/// exactly 0 and 0.3. The tabulated values are kept because they define the airfoils
/// as built and published.
#[allow(clippy::approx_constant)] // r = 0.318 for 241 is data, not 1/π
pub const REFLEXED_MEAN_LINES: [(u32, f64, f64, f64, f64); 4] = [
    (221, 0.10, 0.130, 51.99, 0.000764),
    (231, 0.15, 0.217, 15.793, 0.00677),
    (241, 0.20, 0.318, 6.520, 0.0303),
    (251, 0.25, 0.441, 3.191, 0.1355),
];

/// Error for an airfoil designation that cannot be used.
#[derive(Debug, Clone, PartialEq)]
pub struct AirfoilError {
    /// The designation exactly as given.
    pub designation: String,
    /// Why it was rejected.
    pub reason: String,
}

impl fmt::Display for AirfoilError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "airfoil \"{}\": {}", self.designation, self.reason)
    }
}

impl std::error::Error for AirfoilError {}

/// Error for an inward offset that cannot be formed (e.g. larger than the section).
#[derive(Debug, Clone, PartialEq)]
pub struct OffsetError {
    /// Requested offset distance (same unit as the profile, metres).
    pub distance: f64,
    /// Why it failed.
    pub reason: String,
}

impl fmt::Display for OffsetError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "inward offset of {} m: {}",
            Short(self.distance),
            self.reason
        )
    }
}

impl std::error::Error for OffsetError {}

/// NACA mean (camber) line, in chord units (x = x/c ∈ [0, 1], y_c/c).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MeanLine {
    /// No camber (4-digit sections 00TT).
    Symmetric,
    /// 4-digit mean line, maximum camber `m` at `p` (two parabolas):
    ///
    /// ```text
    ///   y_c = m/p² (2p x − x²)                 0 ≤ x < p
    ///   y_c = m/(1−p)² (1 − 2p + 2p x − x²)    p ≤ x ≤ 1
    /// ```
    FourDigit { m: f64, p: f64 },
    /// 5-digit standard mean line (cubic + straight line), maximum camber at `p`:
    ///
    /// ```text
    ///   y_c = k1/6 (x³ − 3r x² + r²(3 − r) x)   0 ≤ x < r
    ///   y_c = k1 r³/6 (1 − x)                   r ≤ x ≤ 1
    /// ```
    ///
    /// `r` solves dy_c/dx(p) = 0, i.e. `p = r (1 − √(r/3))`, and `k1 = 6 cl_i / Q` gives
    /// the design lift coefficient cl_i at the ideal angle of attack (thin-airfoil
    /// theory, cl_i = π A₁), with
    /// `Q = (3r − 7r² + 8r³ − 4r⁴)/√(r(1 − r)) − 3/2 (1 − 2r)(π/2 − asin(1 − 2r))`.
    FiveDigit {
        cl_design: f64,
        p: f64,
        r: f64,
        k1: f64,
    },
    /// 5-digit reflexed mean line (designed for zero cm_c/4):
    ///
    /// ```text
    ///   y_c = k1/6 [(x − r)³ − k21 (1 − r)³ x − r³ x + r³]        0 ≤ x < r
    ///   y_c = k1/6 [k21 (x − r)³ − k21 (1 − r)³ x − r³ x + r³]    r ≤ x ≤ 1
    /// ```
    ///
    /// with `k21 = k2/k1 = (3(r − p)² − r³)/(1 − r)³` (dy_c/dx(p) = 0). `r` and `k1`
    /// come from the published table [`REFLEXED_MEAN_LINES`].
    FiveDigitReflexed {
        cl_design: f64,
        p: f64,
        r: f64,
        k1: f64,
        k2_over_k1: f64,
    },
}

impl MeanLine {
    /// Ordinate and slope `(y_c/c, dy_c/dx)` at `x` = x/c (clamped to [0, 1]).
    pub fn camber(&self, x: f64) -> (f64, f64) {
        let x = x.clamp(0.0, 1.0);
        match *self {
            MeanLine::Symmetric => (0.0, 0.0),
            MeanLine::FourDigit { m, p } => {
                if x < p {
                    let a = m / (p * p);
                    (a * (2.0 * p * x - x * x), 2.0 * a * (p - x))
                } else {
                    let a = m / ((1.0 - p) * (1.0 - p));
                    (a * (1.0 - 2.0 * p + 2.0 * p * x - x * x), 2.0 * a * (p - x))
                }
            }
            MeanLine::FiveDigit { r, k1, .. } => {
                if x < r {
                    let a = k1 / 6.0;
                    (
                        a * (x * x * x - 3.0 * r * x * x + r * r * (3.0 - r) * x),
                        a * (3.0 * x * x - 6.0 * r * x + r * r * (3.0 - r)),
                    )
                } else {
                    let a = k1 * r * r * r / 6.0;
                    (a * (1.0 - x), -a)
                }
            }
            MeanLine::FiveDigitReflexed {
                r, k1, k2_over_k1, ..
            } => {
                let a = k1 / 6.0;
                let k = k2_over_k1;
                let d = x - r;
                let lin = k * (1.0 - r).powi(3) + r * r * r;
                if x < r {
                    (
                        a * (d * d * d - lin * x + r * r * r),
                        a * (3.0 * d * d - lin),
                    )
                } else {
                    (
                        a * (k * d * d * d - lin * x + r * r * r),
                        a * (3.0 * k * d * d - lin),
                    )
                }
            }
        }
    }

    /// x/c where the mean-line formula changes (slope continuous, curvature not).
    fn junction(&self) -> Option<f64> {
        match *self {
            MeanLine::Symmetric => None,
            MeanLine::FourDigit { p, .. } => Some(p),
            MeanLine::FiveDigit { r, .. } | MeanLine::FiveDigitReflexed { r, .. } => Some(r),
        }
    }

    /// Thin-airfoil design characteristics `(cl_i, cm_c/4)`: lift coefficient at the
    /// ideal angle of attack and the quarter-chord moment coefficient,
    /// `cl_i = π A₁`, `cm_c/4 = π/4 (A₂ − A₁)`, with the Fourier coefficients of the
    /// slope `A_n = 2/π ∫₀^π dy_c/dx cos nφ dφ`, x = (1 − cos φ)/2, evaluated by
    /// Gauss–Legendre quadrature on each smooth piece (exact to rounding).
    pub fn thin_airfoil(&self) -> (f64, f64) {
        let gl = gauss_legendre(24);
        let a1 = fourier_coefficient(self, 1, &gl);
        let a2 = fourier_coefficient(self, 2, &gl);
        (PI * a1, 0.25 * PI * (a2 - a1))
    }
}

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton iteration on P_n).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (1..=n)
        .map(|i| {
            let mut x = (PI * (i as f64 - 0.25) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let kf = k as f64;
                    let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// A_n = 2/π ∫₀^π dy_c/dx(x(φ)) cos nφ dφ, split at the mean-line junction.
fn fourier_coefficient(line: &MeanLine, n: u32, gl: &[(f64, f64)]) -> f64 {
    let f = |phi: f64| line.camber(0.5 * (1.0 - phi.cos())).1 * (n as f64 * phi).cos();
    let mut pieces = vec![0.0];
    if let Some(xj) = line.junction() {
        pieces.push((1.0 - 2.0 * xj).clamp(-1.0, 1.0).acos());
    }
    pieces.push(PI);
    let mut sum = 0.0;
    for w in pieces.windows(2) {
        let (h, m) = (0.5 * (w[1] - w[0]), 0.5 * (w[1] + w[0]));
        sum += h * gl.iter().map(|&(x, wt)| wt * f(m + h * x)).sum::<f64>();
    }
    2.0 / PI * sum
}

/// NACA 5-digit standard mean line constants `(r, k1)` for maximum-camber position
/// `p` and design lift coefficient `cl_design` (see [`MeanLine::FiveDigit`]).
///
/// `r` is found by bisection of `r (1 − √(r/3)) = p` on [p, 1] (the left side is
/// increasing there for p ≤ 0.42), then `k1 = 6 cl_i / Q(r)`. For p = 0.15, cl_i = 0.3
/// (mean line 230) this gives r = 0.20268, k1 = 15.920; the published (Abbott & von
/// Doenhoff) values are r = 0.2025, k1 = 15.957. The published k1 is the same formula
/// evaluated at the *rounded* r = 0.2025 (15.955); the resulting mean lines differ by
/// < 1e-5 c.
pub fn standard_mean_line_constants(p: f64, cl_design: f64) -> (f64, f64) {
    let f = |r: f64| r * (1.0 - (r / 3.0).sqrt()) - p;
    let (mut lo, mut hi) = (p, 1.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-15 {
            break;
        }
    }
    let r = 0.5 * (lo + hi);
    let q = (3.0 * r - 7.0 * r * r + 8.0 * r.powi(3) - 4.0 * r.powi(4)) / (r * (1.0 - r)).sqrt()
        - 1.5 * (1.0 - 2.0 * r) * (0.5 * PI - (1.0 - 2.0 * r).asin());
    (r, 6.0 * cl_design / q)
}

/// NACA 5-digit *reflexed* mean line constants `(r, k1, k2/k1)` solved from the
/// design conditions (not the published table, see [`REFLEXED_MEAN_LINES`]):
/// dy_c/dx(p) = 0 (gives k2/k1 as a function of r), zero thin-airfoil moment
/// cm_c/4 = π/4 (A₂ − A₁) = 0 (root in r, bracketed by a scan and refined by
/// bisection), and cl_i = π A₁ (fixes k1, which enters linearly). `None` if no root is
/// found for r in (p, 0.99).
pub fn reflexed_mean_line_constants(p: f64, cl_design: f64) -> Option<(f64, f64, f64)> {
    let gl = gauss_legendre(24);
    let k21_of = |r: f64| (3.0 * (r - p).powi(2) - r.powi(3)) / (1.0 - r).powi(3);
    let line = |r: f64| MeanLine::FiveDigitReflexed {
        cl_design,
        p,
        r,
        k1: 1.0,
        k2_over_k1: k21_of(r),
    };
    let g = |r: f64| {
        let l = line(r);
        fourier_coefficient(&l, 1, &gl) - fourier_coefficient(&l, 2, &gl)
    };
    let step = 0.002;
    let mut a = p + step;
    let mut ga = g(a);
    while a + step < 0.99 {
        let b = a + step;
        let gb = g(b);
        if (ga > 0.0) != (gb > 0.0) {
            let (mut lo, mut hi, glo) = (a, b, ga);
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if (g(mid) > 0.0) == (glo > 0.0) {
                    lo = mid;
                } else {
                    hi = mid;
                }
                if hi - lo < 1e-14 {
                    break;
                }
            }
            let r = 0.5 * (lo + hi);
            let a1 = fourier_coefficient(&line(r), 1, &gl);
            return Some((r, cl_design / (PI * a1), k21_of(r)));
        }
        a = b;
        ga = gb;
    }
    None
}

/// A parsed NACA 4- or 5-digit designation.
#[derive(Debug, Clone, PartialEq)]
pub struct Naca {
    digits: String,
    mean_line: MeanLine,
    thickness: f64,
}

impl Naca {
    /// Parses a NACA 4-digit (MPTT) or 5-digit (LPQTT) designation.
    ///
    /// Accepted forms: `"NACA23012"`, `"NACA 23012"`, `"NACA-23012"`, `"naca0012"`,
    /// `"23012"`, `"2412"` (surrounding white space ignored, prefix case-insensitive).
    ///
    /// * 4-digit MPTT: maximum camber m = M/100 at p = P/10, thickness TT % of chord.
    ///   M = 0 is a symmetric section (P is then irrelevant); M > 0 needs P = 1..9.
    /// * 5-digit LPQTT: design lift coefficient cl_i = 0.15 L (L = 1..9), maximum
    ///   camber at p = P/20 with P = 1..5, Q = 0 standard or Q = 1 reflexed mean line
    ///   (reflexed only for P = 2..5, the published 221..251 lines), thickness TT %.
    ///   E.g. 63012 is accepted (cl_i = 0.9, mean line 630); 26012 is rejected (P = 6).
    ///
    /// The thickness must be 3..39 % of chord ([`MIN_THICKNESS_PERCENT`],
    /// [`MAX_THICKNESS_PERCENT`]; e.g. "2301" is rejected as a 1 % section, most likely
    /// a truncated "23012"). Anything else (other lengths, non-digits
    /// such as 6-series `63-012` or modified `0012-34` designations) is rejected with an
    /// [`AirfoilError`] naming the designation.
    pub fn parse(designation: &str) -> Result<Naca, AirfoilError> {
        let err = |reason: String| AirfoilError {
            designation: designation.to_string(),
            reason,
        };
        let s = designation.trim();
        let body = match s.get(..4) {
            Some(prefix) if prefix.eq_ignore_ascii_case("naca") => {
                s[4..].trim_start_matches([' ', '\t', '-', '_'])
            }
            _ => s,
        };
        if body.is_empty() {
            return Err(err(
                "no digits; expected a NACA 4-digit (MPTT) or 5-digit (LPQTT) designation"
                    .to_string(),
            ));
        }
        if let Some(c) = body.chars().find(|c| !c.is_ascii_digit()) {
            return Err(err(format!(
                "unexpected character '{c}'; only NACA 4-digit (MPTT) and 5-digit (LPQTT) \
                 designations are supported (no 6-series or modified-thickness forms)"
            )));
        }
        let d: Vec<u32> = body.bytes().map(|b| u32::from(b - b'0')).collect();
        let n = d.len();
        if n != 4 && n != 5 {
            return Err(err(format!(
                "{n} digit{}; expected 4 (MPTT) or 5 (LPQTT)",
                if n == 1 { "" } else { "s" }
            )));
        }
        let tt = 10 * d[n - 2] + d[n - 1];
        if tt == 0 {
            return Err(err("zero thickness (last two digits 00)".to_string()));
        }
        if !(MIN_THICKNESS_PERCENT..=MAX_THICKNESS_PERCENT).contains(&tt) {
            let hint = if n == 4 && tt < MIN_THICKNESS_PERCENT {
                " (a digit missing from a 5-digit designation?)"
            } else {
                ""
            };
            return Err(err(format!(
                "thickness {tt} % of chord is outside the supported range \
                 {MIN_THICKNESS_PERCENT}..{MAX_THICKNESS_PERCENT} %{hint}"
            )));
        }
        let mean_line = if n == 4 {
            let (m, p) = (d[0], d[1]);
            if m == 0 {
                MeanLine::Symmetric
            } else if p == 0 {
                return Err(err(format!(
                    "maximum camber {m} % of chord needs a camber position digit P = 1..9, got 0"
                )));
            } else {
                MeanLine::FourDigit {
                    m: f64::from(m) / 100.0,
                    p: f64::from(p) / 10.0,
                }
            }
        } else {
            let (l, pd, q) = (d[0], d[1], d[2]);
            if l == 0 {
                return Err(err(format!(
                    "design-lift digit L = 0 (no camber); use the 4-digit form 00{tt:02} \
                     for a symmetric section"
                )));
            }
            if !(1..=5).contains(&pd) {
                return Err(err(format!(
                    "mean-line position digit P = {pd} is not a NACA 5-digit mean line \
                     (P = 1..5, maximum camber at 5..25 % chord)"
                )));
            }
            if q > 1 {
                return Err(err(format!(
                    "mean-line digit Q = {q} must be 0 (standard) or 1 (reflexed)"
                )));
            }
            let cl = 0.15 * f64::from(l);
            let p = f64::from(pd) / 20.0;
            if q == 0 {
                let (r, k1) = standard_mean_line_constants(p, cl);
                MeanLine::FiveDigit {
                    cl_design: cl,
                    p,
                    r,
                    k1,
                }
            } else {
                let Some(&(_, _, r, k1_03, _)) = REFLEXED_MEAN_LINES
                    .iter()
                    .find(|e| e.0 == 200 + 10 * pd + 1)
                else {
                    return Err(err(format!(
                        "reflexed mean line {l}{pd}1 is not defined (published reflexed \
                         mean lines have P = 2..5: 221, 231, 241, 251)"
                    )));
                };
                MeanLine::FiveDigitReflexed {
                    cl_design: cl,
                    p,
                    r,
                    k1: k1_03 * cl / 0.3,
                    k2_over_k1: (3.0 * (r - p).powi(2) - r.powi(3)) / (1.0 - r).powi(3),
                }
            }
        };
        Ok(Naca {
            digits: body.to_string(),
            mean_line,
            thickness: f64::from(tt) / 100.0,
        })
    }

    /// The 4 or 5 digits of the designation.
    pub fn digits(&self) -> &str {
        &self.digits
    }

    /// The mean line with its constants.
    pub fn mean_line(&self) -> &MeanLine {
        &self.mean_line
    }

    /// Maximum thickness as a fraction of chord (TT/100).
    pub fn thickness_ratio(&self) -> f64 {
        self.thickness
    }

    /// Half-thickness y_t/c at `xc` = x/c (clamped to [0, 1]), measured perpendicular
    /// to the mean line; `closed_te` selects a₄ = −0.1036 (zero trailing-edge
    /// thickness) instead of the standard a₄ = −0.1015.
    pub fn half_thickness(&self, xc: f64, closed_te: bool) -> f64 {
        let x = xc.clamp(0.0, 1.0);
        let a4 = if closed_te { A4_CLOSED_TE } else { A4_OPEN_TE };
        let poly = 0.2969 * x.sqrt() + x * (-0.1260 + x * (-0.3516 + x * (0.2843 + x * a4)));
        (5.0 * self.thickness * poly).max(0.0)
    }

    /// Mean line `(y_c/c, dy_c/dx)` at `xc` = x/c (clamped to [0, 1]).
    pub fn camber(&self, xc: f64) -> (f64, f64) {
        self.mean_line.camber(xc)
    }
}

impl fmt::Display for Naca {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "NACA {}", self.digits)
    }
}

/// Outer contour at chord `chord`, leading edge at the origin, chord along +x, upper
/// surface towards +y, in metres.
///
/// `upper` and `lower` each run from the leading edge to the trailing edge and share
/// the leading-edge point (`upper[0] == lower[0]`). With a closed trailing edge (and
/// for inward offsets, whose trailing edge is the crossing of the two offset curves)
/// they also share the last point; otherwise the straight segment between
/// `upper.last()` and `lower.last()` closes the contour.
#[derive(Debug, Clone)]
pub struct Profile {
    pub upper: Vec<[f64; 2]>,
    pub lower: Vec<[f64; 2]>,
}

impl Profile {
    /// Standard NACA construction on `points_per_side` cosine-spaced stations
    /// x_i/c = (1 − cos(π i/(n − 1)))/2 (raised to at least 3), i.e. clustered at both
    /// edges: `x_u = x − y_t sin θ, y_u = y_c + y_t cos θ, x_l = x + y_t sin θ,
    /// y_l = y_c − y_t cos θ`, θ = atan(dy_c/dx), all scaled by `chord` (> 0).
    pub fn naca(airfoil: &Naca, chord: f64, points_per_side: usize, closed_te: bool) -> Profile {
        let n = points_per_side.max(3);
        let mut upper = Vec::with_capacity(n);
        let mut lower = Vec::with_capacity(n);
        for i in 0..n {
            let x = if i + 1 == n {
                1.0
            } else {
                0.5 * (1.0 - (PI * i as f64 / (n - 1) as f64).cos())
            };
            let yt = airfoil.half_thickness(x, closed_te);
            let (yc, slope) = airfoil.camber(x);
            let cos = 1.0 / (1.0 + slope * slope).sqrt();
            let sin = slope * cos;
            upper.push([chord * (x - yt * sin), chord * (yc + yt * cos)]);
            lower.push([chord * (x + yt * sin), chord * (yc - yt * cos)]);
        }
        if closed_te {
            let te = [chord, chord * airfoil.camber(1.0).0];
            upper[n - 1] = te;
            lower[n - 1] = te;
        }
        Profile { upper, lower }
    }

    /// Closed contour: upper surface leading edge → trailing edge, then lower surface
    /// trailing edge → leading edge (leading-edge point not repeated; a shared
    /// trailing-edge point not repeated either). An open trailing edge is closed by the
    /// implicit straight segment from the upper to the lower trailing-edge point. The
    /// orientation is clockwise (upper surface above the lower one).
    pub fn polygon(&self) -> Vec<[f64; 2]> {
        let mut v = Vec::with_capacity(self.upper.len() + self.lower.len());
        v.extend_from_slice(&self.upper);
        let mut end = self.lower.len();
        if end > 0 && self.lower.last() == self.upper.last() {
            end -= 1;
        }
        if end > 1 {
            v.extend(self.lower[1..end].iter().rev());
        }
        v
    }

    /// Area properties of the region enclosed by [`Profile::polygon`].
    pub fn area_properties(&self) -> AreaProperties {
        AreaProperties::of_polygon(&self.polygon())
    }

    /// Contour offset inward by `distance` (e.g. the inner surface of a shell of
    /// thickness `distance`, or its mid-surface at half the thickness).
    ///
    /// Every contour point is moved inward along the bisector of its two adjacent
    /// unit edge vectors, by `distance / cos(φ/2)` (φ the turning angle, a mitred
    /// offset), so that each offset edge is parallel to its contour edge at exactly
    /// `distance`. At the leading edge the neighbours are `upper[1]` and `lower[1]`,
    /// so both offset surfaces start at the same point and the offset is smooth
    /// there; at the trailing-edge ends the last edge of each surface is used. For a
    /// smooth contour this is the normal offset of the curve to O(h²) in the spacing
    /// h. The two offset curves U′, L′ are then intersected (x-monotone chain sweep,
    /// O(n)):
    ///
    /// * where the section is thinner than 2·`distance` near the trailing edge the
    ///   curves cross; both are trimmed at the crossing, which becomes the common
    ///   trailing-edge point of the result;
    /// * if the trailing edge is open and thicker than 2·`distance`, no such crossing
    ///   exists and the curves are trimmed by the trailing-edge segment offset inward
    ///   (exact corner);
    /// * if `distance` exceeds the leading-edge radius the offset curves form a
    ///   swallowtail at the nose; the crossing there becomes the new leading edge.
    ///
    /// Among the closed loops so formed the largest one with the orientation of the
    /// outer contour is returned: a simple closed polygon (verified in the tests for
    /// the Bo 105 section from 0.1 mm up to 15.8 mm, just under its 16.2 mm
    /// half-thickness, and for open and closed trailing edges). Fails if
    /// `distance` is negative or not finite, if the profile is degenerate, or if no
    /// properly oriented loop remains (offset larger than the section can hold: about
    /// half its maximum thickness). A zero distance returns a copy.
    pub fn offset_inward(&self, distance: f64) -> Result<Profile, OffsetError> {
        let fail = |reason: String| OffsetError { distance, reason };
        if !distance.is_finite() || distance < 0.0 {
            return Err(fail(
                "the distance must be finite and non-negative".to_string(),
            ));
        }
        let (nu, nl) = (self.upper.len(), self.lower.len());
        if nu < 2 || nl < 2 || self.upper[0] != self.lower[0] {
            return Err(fail(
                "the profile needs at least two points per surface and a common \
                 leading-edge point"
                    .to_string(),
            ));
        }
        if distance == 0.0 {
            return Ok(self.clone());
        }
        let outer_area = signed_area(&self.polygon());
        if outer_area == 0.0 || !outer_area.is_finite() {
            return Err(fail("the profile encloses no area".to_string()));
        }
        // Inward = right of the direction of travel for a clockwise contour.
        let orient = if outer_area < 0.0 { 1.0 } else { -1.0 };
        let d = distance;

        // Offset curves, mitred vertex offset: along the bisector n of the adjacent unit edges a, b by
        // d / cos(φ/2) = d / (n · n_a), so that every offset edge is parallel to its
        // edge at exactly the distance d (the factor is capped at 2, i.e. φ ≤ 120°).
        let mitre = |ta: [f64; 2], tb: [f64; 2], sign: f64| -> [f64; 2] {
            let m = normalize(add(ta, tb));
            let c = dot(m, ta).max(0.5);
            scale(rot_cw(m), orient * sign * d / c)
        };
        let le_shift = mitre(
            unit(self.lower[1], self.upper[0]),
            unit(self.upper[0], self.upper[1]),
            1.0,
        );
        let offset = |pts: &[[f64; 2]], sign: f64| -> Vec<[f64; 2]> {
            let n = pts.len();
            let mut out = Vec::with_capacity(n);
            out.push(add(pts[0], le_shift));
            for i in 1..n {
                let ta = unit(pts[i - 1], pts[i]);
                let tb = if i + 1 < n {
                    unit(pts[i], pts[i + 1])
                } else {
                    ta
                };
                out.push(add(pts[i], mitre(ta, tb, sign)));
            }
            out
        };
        let uo = offset(&self.upper, 1.0);
        let lo = offset(&self.lower, -1.0);

        // Crossings of the offset curves (excluding the shared start point).
        let mut cross: Vec<Crossing> = polyline_crossings(&uo, &lo)
            .into_iter()
            .filter(|c| c.su > 1e-9 || c.sl > 1e-9)
            .collect();
        cross.sort_by(|a, b| a.su.total_cmp(&b.su));
        cross.dedup_by(|b, a| (b.su - a.su).abs() < 1e-9 && (b.sl - a.sl).abs() < 1e-9);
        let start = Crossing {
            su: 0.0,
            sl: 0.0,
            p: uo[0],
        };
        let mut nodes = Vec::with_capacity(cross.len() + 1);
        nodes.push(start);
        nodes.extend(cross);

        // Candidate loops between consecutive crossings ...
        let mut best: Option<(f64, Profile)> = None;
        let mut consider = |upper: Vec<[f64; 2]>, lower: Vec<[f64; 2]>| {
            let cand = Profile { upper, lower };
            let a = signed_area(&cand.polygon()) * orient;
            if a < 0.0 && best.as_ref().is_none_or(|(b, _)| -a > *b) {
                best = Some((-a, cand));
            }
        };
        for w in nodes.windows(2) {
            let (a, b) = (w[0], w[1]);
            if b.sl > a.sl {
                consider(
                    sub_polyline(&uo, a.su, b.su, a.p, b.p),
                    sub_polyline(&lo, a.sl, b.sl, a.p, b.p),
                );
            }
        }
        // ... and from the last crossing to an open trailing edge, trimmed by the
        // inward-offset trailing-edge segment.
        let (te_u, te_l) = (self.upper[nu - 1], self.lower[nl - 1]);
        if te_u != te_l {
            let n_te = scale(normalize(rot_cw(sub(te_l, te_u))), orient);
            let base = add(te_u, scale(n_te, d));
            let last = *nodes.last().expect("start node");
            let side = |q: [f64; 2]| dot(sub(q, base), n_te);
            if let (Some((su, pu)), Some((sl, pl))) = (trim_end(&uo, &side), trim_end(&lo, &side))
                && su > last.su
                && sl > last.sl
            {
                consider(
                    sub_polyline(&uo, last.su, su, last.p, pu),
                    sub_polyline(&lo, last.sl, sl, last.p, pl),
                );
            }
        }
        match best {
            Some((_, p)) => Ok(p),
            None => Err(fail(format!(
                "the offset region collapses (the section's maximum half-thickness is \
                 about {} m)",
                Short(0.5 * self.max_thickness())
            ))),
        }
    }

    /// y of the upper surface at `x` (linear interpolation between contour points;
    /// where the surface is not x-monotone, at the nose of a cambered section, the
    /// segment nearest the trailing edge wins). Outside the surface's x range the
    /// ordinate of the nearer end point is returned.
    pub fn y_upper_at(&self, x: f64) -> f64 {
        y_at(&self.upper, x)
    }

    /// y of the lower surface at `x`; see [`Profile::y_upper_at`].
    pub fn y_lower_at(&self, x: f64) -> f64 {
        y_at(&self.lower, x)
    }

    /// Arc length of the upper surface (leading edge to trailing edge).
    pub fn upper_length(&self) -> f64 {
        polyline_length(&self.upper)
    }

    /// Arc length of the lower surface (leading edge to trailing edge).
    pub fn lower_length(&self) -> f64 {
        polyline_length(&self.lower)
    }

    /// Largest vertical distance between the surfaces, sampled at the upper-surface
    /// points (O(n²); diagnostic use).
    pub fn max_thickness(&self) -> f64 {
        self.upper
            .iter()
            .map(|p| p[1] - self.y_lower_at(p[0]))
            .fold(0.0, f64::max)
    }
}

/// Intersection of the polylines at parameters `su` (along U′: segment index +
/// fraction) and `sl` (along L′), at point `p`.
#[derive(Debug, Clone, Copy)]
struct Crossing {
    su: f64,
    sl: f64,
    p: [f64; 2],
}

fn add(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] + b[0], a[1] + b[1]]
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn scale(a: [f64; 2], s: f64) -> [f64; 2] {
    [a[0] * s, a[1] * s]
}

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

fn cross2(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// Rotate by −90°: the right-hand normal of a direction of travel.
fn rot_cw(a: [f64; 2]) -> [f64; 2] {
    [a[1], -a[0]]
}

fn normalize(a: [f64; 2]) -> [f64; 2] {
    let l = a[0].hypot(a[1]);
    if l > 0.0 {
        scale(a, 1.0 / l)
    } else {
        [0.0, 0.0]
    }
}

/// Unit vector from `a` to `b` (zero for coincident points).
fn unit(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    normalize(sub(b, a))
}

/// Linear interpolation of y(x) along a polyline, searching from its far end.
fn y_at(curve: &[[f64; 2]], x: f64) -> f64 {
    let n = curve.len();
    if n == 0 {
        return f64::NAN;
    }
    for k in (1..n).rev() {
        let (a, b) = (curve[k - 1], curve[k]);
        if (a[0] <= x && x <= b[0]) || (b[0] <= x && x <= a[0]) {
            if a[0] == b[0] {
                return b[1];
            }
            return a[1] + (x - a[0]) / (b[0] - a[0]) * (b[1] - a[1]);
        }
    }
    if (x - curve[0][0]).abs() <= (x - curve[n - 1][0]).abs() {
        curve[0][1]
    } else {
        curve[n - 1][1]
    }
}

/// The part of polyline `pts` between parameters `s0 < s1` (segment index +
/// fraction), starting exactly at `p0` and ending exactly at `p1`; coincident
/// consecutive points are dropped.
fn sub_polyline(pts: &[[f64; 2]], s0: f64, s1: f64, p0: [f64; 2], p1: [f64; 2]) -> Vec<[f64; 2]> {
    let mut out = Vec::with_capacity(pts.len());
    out.push(p0);
    let first = s0.floor() as usize + 1;
    for (k, &q) in pts.iter().enumerate().skip(first) {
        if k as f64 >= s1 {
            break;
        }
        if q != *out.last().expect("non-empty") {
            out.push(q);
        }
    }
    if p1 != *out.last().expect("non-empty") {
        out.push(p1);
    }
    out
}

/// Last point along `pts` where `side` (a signed distance) changes from ≥ 0 to < 0,
/// searching from the end: `(parameter, point)`.
fn trim_end(pts: &[[f64; 2]], side: &dyn Fn([f64; 2]) -> f64) -> Option<(f64, [f64; 2])> {
    let n = pts.len();
    if side(pts[n - 1]) >= 0.0 {
        return None; // the end itself is inside: the trailing edge does not trim
    }
    for i in (0..n - 1).rev() {
        let (fa, fb) = (side(pts[i]), side(pts[i + 1]));
        if fa >= 0.0 {
            let t = fa / (fa - fb);
            let p = add(pts[i], scale(sub(pts[i + 1], pts[i]), t));
            return Some((i as f64 + t, p));
        }
    }
    None
}

/// Maximal x-monotone runs `[start, end]` (vertex indices) of a polyline.
fn monotone_chains(pts: &[[f64; 2]]) -> Vec<(usize, usize)> {
    let mut chains = Vec::new();
    let (mut start, mut dir) = (0usize, 0i8);
    for k in 1..pts.len() {
        let dx = pts[k][0] - pts[k - 1][0];
        let s = if dx > 0.0 {
            1
        } else if dx < 0.0 {
            -1
        } else {
            0
        };
        if s != 0 {
            if dir == 0 {
                dir = s;
            } else if s != dir {
                chains.push((start, k - 1));
                start = k - 1;
                dir = s;
            }
        }
    }
    if pts.len() >= 2 {
        chains.push((start, pts.len() - 1));
    }
    chains
}

/// Segment indices of a monotone chain in order of increasing x.
fn chain_segments(pts: &[[f64; 2]], (s, e): (usize, usize)) -> Vec<usize> {
    let mut v: Vec<usize> = (s..e).collect();
    if pts[e][0] < pts[s][0] {
        v.reverse();
    }
    v
}

fn seg_x_range(pts: &[[f64; 2]], k: usize) -> (f64, f64) {
    let (a, b) = (pts[k][0], pts[k + 1][0]);
    if a <= b { (a, b) } else { (b, a) }
}

/// All crossings of two polylines: both are split into x-monotone chains and each
/// pair of chains is swept in x (merge of the two sorted segment lists), testing only
/// segments whose x ranges overlap.
fn polyline_crossings(u: &[[f64; 2]], l: &[[f64; 2]]) -> Vec<Crossing> {
    let mut out = Vec::new();
    let cu = monotone_chains(u);
    let cl = monotone_chains(l);
    for &a in &cu {
        let sa = chain_segments(u, a);
        for &b in &cl {
            let sb = chain_segments(l, b);
            let (mut i, mut j) = (0, 0);
            while i < sa.len() && j < sb.len() {
                let (ka, kb) = (sa[i], sb[j]);
                let (a0, a1) = seg_x_range(u, ka);
                let (b0, b1) = seg_x_range(l, kb);
                if a0 <= b1 && b0 <= a1 {
                    let (p, r) = (u[ka], sub(u[ka + 1], u[ka]));
                    let (q, s) = (l[kb], sub(l[kb + 1], l[kb]));
                    let den = cross2(r, s);
                    if den != 0.0 {
                        let qp = sub(q, p);
                        let t = cross2(qp, s) / den;
                        let w = cross2(qp, r) / den;
                        let eps = 1e-12;
                        if (-eps..=1.0 + eps).contains(&t) && (-eps..=1.0 + eps).contains(&w) {
                            let (t, w) = (t.clamp(0.0, 1.0), w.clamp(0.0, 1.0));
                            out.push(Crossing {
                                su: ka as f64 + t,
                                sl: kb as f64 + w,
                                p: add(p, scale(r, t)),
                            });
                        }
                    }
                }
                if a1 <= b1 {
                    i += 1;
                } else {
                    j += 1;
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::polygon::{clip_to_strip, contains_point};
    use super::*;

    const C: f64 = 0.27; // Bo 105 chord, m
    const H: f64 = 0.002; // shell thickness, m

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    fn bo105() -> Profile {
        Profile::naca(
            &Naca::parse("NACA 23012").unwrap(),
            C,
            DEFAULT_POINTS_PER_SIDE,
            false,
        )
    }

    /// Polygon simplicity (no two non-adjacent edges intersect), O(n²), tests only.
    fn is_simple(poly: &[[f64; 2]]) -> bool {
        let n = poly.len();
        for i in 0..n {
            let (p, p2) = (poly[i], poly[(i + 1) % n]);
            for j in i + 1..n {
                if j == i + 1 || (i == 0 && j == n - 1) {
                    continue;
                }
                let (q, q2) = (poly[j], poly[(j + 1) % n]);
                let (r, s) = (sub(p2, p), sub(q2, q));
                let den = cross2(r, s);
                if den == 0.0 {
                    continue;
                }
                let t = cross2(sub(q, p), s) / den;
                let u = cross2(sub(q, p), r) / den;
                if (0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u) {
                    return false;
                }
            }
        }
        true
    }

    fn dist_to_polygon(poly: &[[f64; 2]], x: [f64; 2]) -> f64 {
        let n = poly.len();
        (0..n)
            .map(|i| {
                let (a, b) = (poly[i], poly[(i + 1) % n]);
                let ab = sub(b, a);
                let t = (dot(sub(x, a), ab) / dot(ab, ab)).clamp(0.0, 1.0);
                let q = add(a, scale(ab, t));
                (x[0] - q[0]).hypot(x[1] - q[1])
            })
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn parse_accepted_forms() {
        for s in [
            "NACA23012",
            "NACA 23012",
            "naca23012",
            "  NACA-23012 ",
            "23012",
        ] {
            let a = Naca::parse(s).unwrap();
            assert_eq!(a.digits(), "23012");
            assert_eq!(a.to_string(), "NACA 23012");
            assert_eq!(a.thickness_ratio(), 0.12);
            let MeanLine::FiveDigit { cl_design, p, .. } = *a.mean_line() else {
                panic!("{s}: {:?}", a.mean_line())
            };
            assert!((cl_design - 0.3).abs() < 1e-15 && (p - 0.15).abs() < 1e-15);
        }
        let a = Naca::parse("naca0012").unwrap();
        assert_eq!(*a.mean_line(), MeanLine::Symmetric);
        let a = Naca::parse("2412").unwrap();
        assert_eq!(*a.mean_line(), MeanLine::FourDigit { m: 0.02, p: 0.4 });
        // L = 6, P = 3: a legitimate (if unusual) 5-digit section, cl_i = 0.9.
        let a = Naca::parse("NACA63012").unwrap();
        let MeanLine::FiveDigit { cl_design, p, .. } = *a.mean_line() else {
            panic!()
        };
        assert!((cl_design - 0.9).abs() < 1e-15 && (p - 0.15).abs() < 1e-15);
        let a = Naca::parse("NACA 23112").unwrap();
        assert!(matches!(a.mean_line(), MeanLine::FiveDigitReflexed { .. }));
    }

    #[test]
    fn parse_errors_name_the_designation() {
        for (s, key) in [
            ("NACA", "no digits"),
            ("", "no digits"),
            ("NACA2301", "thickness 1 %"),
            ("NACA 0002", "thickness 2 %"),
            ("NACA 2301X", "unexpected character 'X'"),
            ("NACA00", "2 digits"),
            ("NACA 63-012", "unexpected character '-'"),
            ("NACA 230120", "6 digits"),
            ("NACA0050", "thickness 50 %"),
            ("NACA0040", "thickness 40 %"),
            ("NACA0000", "zero thickness"),
            ("NACA 2012", "camber position"),
            ("NACA 26012", "P = 6"),
            ("NACA 20012", "P = 0"),
            ("NACA 00012", "L = 0"),
            ("NACA 23212", "Q = 2"),
            ("NACA 21112", "reflexed mean line 211"),
            ("NACA ２３０１２", "unexpected character"),
        ] {
            let e = Naca::parse(s).expect_err(s);
            assert_eq!(e.designation, s);
            let msg = e.to_string();
            assert!(msg.starts_with(&format!("airfoil \"{s}\": ")), "{msg}");
            assert!(msg.contains(key), "{s}: {msg}");
        }
        // "2301" is a well-formed 4-digit string, rejected for its 1 % thickness.
        assert!(
            Naca::parse("NACA2301")
                .unwrap_err()
                .reason
                .contains("digit missing")
        );
        assert!(Naca::parse("NACA 0003").is_ok() && Naca::parse("NACA 0039").is_ok());
    }

    /// NACA 0012 ordinates, Abbott & von Doenhoff, *Theory of Wing Sections*, App. I
    /// (= NACA Report 824), y/c in % at x/c in %. The table is for the standard
    /// (open) trailing edge, a₄ = −0.1015: at 100 % it lists 0.126, and at 90 % 1.448
    /// (the closed-TE polynomial would give 1.365). Tabulated to 0.001 % c, so the
    /// tolerance is 6e-6 c (rounding 5e-6).
    #[test]
    fn naca0012_ordinates() {
        let a = Naca::parse("NACA 0012").unwrap();
        let table = [
            (1.25, 1.894),
            (2.5, 2.615),
            (5.0, 3.555),
            (7.5, 4.200),
            (10.0, 4.683),
            (15.0, 5.345),
            (20.0, 5.737),
            (25.0, 5.941),
            (30.0, 6.002),
            (40.0, 5.803),
            (50.0, 5.294),
            (60.0, 4.563),
            (70.0, 3.664),
            (80.0, 2.623),
            (90.0, 1.448),
            (95.0, 0.807),
            (100.0, 0.126),
        ];
        for (x, y) in table {
            let yt = a.half_thickness(x / 100.0, false);
            assert!(
                (yt - y / 100.0).abs() < 6e-6,
                "x = {x} %: {} vs {y}",
                100.0 * yt
            );
        }
        assert!((a.half_thickness(0.9, true) - 0.01365).abs() < 1e-5);
        assert_eq!(a.half_thickness(1.0, true), 0.0);
        assert_eq!(a.half_thickness(0.0, false), 0.0);
        // Maximum 6 % at 30 % chord.
        assert!((a.half_thickness(0.3, false) - 0.06).abs() < 3e-5);
    }

    /// NACA 23012 ordinates, Abbott & von Doenhoff App. I / NACA Report 824 (from the
    /// original Report 537/610 computation), y/c in % at nominal stations x/c in %; the
    /// tabulated values are the surfaces interpolated to these stations, so we
    /// interpolate our contour the same way. The table is given to 0.01 % c but
    /// was computed by hand in the 1930s: compared with the exact equations its
    /// largest deviations are 0.03 % c (lower surface at 1.25 %, upper at 70 %;
    /// independently of whether the published or our r, k1 are used). Tolerance
    /// 3.5e-4 c, i.e. < 0.1 mm on the 0.27 m Bo 105 chord; the r.m.s. deviation must
    /// be within 1.2e-4 c (≈ table rounding).
    #[test]
    fn naca23012_ordinates() {
        let prof = Profile::naca(&Naca::parse("23012").unwrap(), 1.0, 400, false);
        let st = [
            1.25, 2.5, 5.0, 7.5, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0,
            95.0, 100.0,
        ];
        let up = [
            2.67, 3.61, 4.91, 5.80, 6.43, 7.19, 7.50, 7.60, 7.55, 7.14, 6.41, 5.47, 4.36, 3.08,
            1.68, 0.92, 0.13,
        ];
        let lo = [
            -1.23, -1.71, -2.26, -2.61, -2.92, -3.50, -3.97, -4.28, -4.46, -4.48, -4.17, -3.67,
            -3.00, -2.16, -1.23, -0.70, -0.13,
        ];
        let mut ss = 0.0;
        for k in 0..st.len() {
            let x = st[k] / 100.0;
            let (yu, yl) = (prof.y_upper_at(x), prof.y_lower_at(x));
            let (eu, el) = (yu - up[k] / 100.0, yl - lo[k] / 100.0);
            assert!(
                eu.abs() < 3.5e-4,
                "upper {} %: {:.4} vs {}",
                st[k],
                100.0 * yu,
                up[k]
            );
            assert!(
                el.abs() < 3.5e-4,
                "lower {} %: {:.4} vs {}",
                st[k],
                100.0 * yl,
                lo[k]
            );
            ss += eu * eu + el * el;
        }
        let rms = (ss / (2 * st.len()) as f64).sqrt();
        assert!(rms < 1.2e-4, "rms {rms}");
        // Leading-edge radius 1.1019 t² = 1.58 % c (table) and the slope of the radius
        // through the leading edge, dy_c/dx(0) = 0.305 (table).
        let (_, s0) = Naca::parse("23012").unwrap().camber(0.0);
        assert!((s0 - 0.305).abs() < 1e-3, "{s0}");
    }

    /// NACA 2412, Abbott & von Doenhoff App. I, same conventions as for 23012; the
    /// table deviates from the exact equations by up to 0.02 % c aft of 60 % chord.
    #[test]
    fn naca2412_ordinates() {
        let prof = Profile::naca(&Naca::parse("2412").unwrap(), 1.0, 400, false);
        let st = [
            2.5, 5.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 80.0, 90.0, 95.0,
        ];
        let up = [
            2.99, 4.13, 5.63, 7.26, 7.88, 7.80, 7.24, 6.36, 3.75, 2.08, 1.14,
        ];
        let lo = [
            -2.27, -3.01, -3.75, -4.23, -4.12, -3.80, -3.34, -2.76, -1.50, -0.82, -0.48,
        ];
        for k in 0..st.len() {
            let x = st[k] / 100.0;
            let (yu, yl) = (prof.y_upper_at(x), prof.y_lower_at(x));
            assert!(
                (yu - up[k] / 100.0).abs() < 2e-4,
                "upper {}: {:.4}",
                st[k],
                100.0 * yu
            );
            assert!(
                (yl - lo[k] / 100.0).abs() < 2e-4,
                "lower {}: {:.4}",
                st[k],
                100.0 * yl
            );
        }
        let a = Naca::parse("2412").unwrap();
        assert!((a.camber(0.4).0 - 0.02).abs() < 1e-15 && a.camber(0.4).1.abs() < 1e-15);
    }

    /// 5-digit standard mean lines against the published constants (Abbott & von
    /// Doenhoff §6.5, cl_i = 0.3): 210 (0.05, r 0.0580, k1 361.4), 220 (0.10, 0.126,
    /// 51.640), 230 (0.15, 0.2025, 15.957), 240 (0.20, 0.290, 6.643), 250 (0.25,
    /// 0.391, 3.230).
    ///
    /// Our r solves p = r(1 − √(r/3)) exactly: 230 gives r = 0.20268 (published 0.2025,
    /// 0.9e-3 relative: the published value is rounded; it gives p = 0.14989). k1 from
    /// the design condition is then 15.920, 2.3e-3 below the published 15.957, because
    /// k1 is sensitive to r (dk1/k1 ≈ −2.6 dr/r): the *same formula at the published
    /// r = 0.2025* gives 15.955, i.e. the published k1 is the formula at the rounded r
    /// (checked below to 3e-4). The two mean lines differ by < 2e-5 c. For 210 the
    /// published k1 deviates by 3 % (formula at the published r: 351.6, not 361.4).
    #[test]
    fn five_digit_standard_constants() {
        let (r, k1) = standard_mean_line_constants(0.15, 0.3);
        assert!(rel(r, 0.2025) < 1e-3, "r = {r}");
        assert!(rel(k1, 15.957) < 2.5e-3, "k1 = {k1}");
        // Published k1 = Q-formula at the rounded published r.
        let q = |r: f64| {
            (3.0 * r - 7.0 * r * r + 8.0 * r.powi(3) - 4.0 * r.powi(4)) / (r * (1.0 - r)).sqrt()
                - 1.5 * (1.0 - 2.0 * r) * (0.5 * PI - (1.0 - 2.0 * r).asin())
        };
        assert!(rel(1.8 / q(0.2025), 15.957) < 3e-4);
        let table = [
            (0.05, 0.0580, 361.4),
            (0.10, 0.126, 51.640),
            (0.15, 0.2025, 15.957),
            (0.20, 0.290, 6.643),
            (0.25, 0.391, 3.230),
        ];
        for (p, r_pub, k1_pub) in table {
            let (r, k1) = standard_mean_line_constants(p, 0.3);
            assert!(rel(r, r_pub) < 2.5e-3, "p {p}: r {r} vs {r_pub}");
            let k1_tol = if p == 0.05 { 0.035 } else { 3e-3 };
            assert!(rel(k1, k1_pub) < k1_tol, "p {p}: k1 {k1} vs {k1_pub}");
            assert!((r * (1.0 - (r / 3.0).sqrt()) - p).abs() < 1e-14);
            // Mean lines with our and the published constants agree closely.
            let ours = MeanLine::FiveDigit {
                cl_design: 0.3,
                p,
                r,
                k1,
            };
            let publ = MeanLine::FiveDigit {
                cl_design: 0.3,
                p,
                r: r_pub,
                k1: k1_pub,
            };
            let dmax = (0..=1000)
                .map(|i| {
                    (ours.camber(i as f64 / 1000.0).0 - publ.camber(i as f64 / 1000.0).0).abs()
                })
                .fold(0.0, f64::max);
            let tol = if p == 0.05 { 4e-4 } else { 1.5e-4 };
            assert!(dmax < tol, "p {p}: {dmax}");
            if p == 0.15 {
                assert!(dmax < 2e-5, "{dmax}");
            }
        }
        // Independent check of the closed-form Q: thin-airfoil quadrature of the slope
        // gives cl_i = 0.3 and the maximum camber at p (slope zero).
        let a = Naca::parse("23012").unwrap();
        let (cl, cm) = a.mean_line().thin_airfoil();
        assert!((cl - 0.3).abs() < 1e-12, "{cl}");
        assert!((cm + 0.0128).abs() < 1e-3, "{cm}"); // small nose-down moment
        assert!(a.camber(0.15).1.abs() < 1e-13);
        // y_c continuous at r.
        let MeanLine::FiveDigit { r, .. } = *a.mean_line() else {
            panic!()
        };
        assert!((a.camber(r - 1e-12).0 - a.camber(r).0).abs() < 1e-12);
        // Linear scaling with cl_i: 43012 has twice the camber of 23012.
        let b = Naca::parse("43012").unwrap();
        assert!((b.camber(0.3).0 - 2.0 * a.camber(0.3).0).abs() < 1e-15);
    }

    /// Reflexed mean lines: the published table (used by `parse`) against the
    /// numerical solution of the design conditions (dy_c/dx(p) = 0, cm_c/4 = 0,
    /// cl_i = 0.3 by thin-airfoil theory).
    #[test]
    fn five_digit_reflexed_constants() {
        for &(name, p, r_pub, k1_pub, k21_pub) in &REFLEXED_MEAN_LINES {
            let (r, k1, k21) = reflexed_mean_line_constants(p, 0.3).unwrap();
            assert!(rel(r, r_pub) < 0.01, "{name}: r {r} vs {r_pub}");
            assert!(rel(k1, k1_pub) < 0.02, "{name}: k1 {k1} vs {k1_pub}");
            // Computed line meets its conditions exactly.
            let line = MeanLine::FiveDigitReflexed {
                cl_design: 0.3,
                p,
                r,
                k1,
                k2_over_k1: k21,
            };
            let (cl, cm) = line.thin_airfoil();
            assert!(
                (cl - 0.3).abs() < 1e-10 && cm.abs() < 1e-10,
                "{name}: {cl} {cm}"
            );
            assert!(line.camber(p).1.abs() < 1e-10);
            // The tabulated k2/k1 is the slope condition at the tabulated r.
            let airfoil = Naca::parse(&format!("{name}12")).unwrap();
            let MeanLine::FiveDigitReflexed {
                k2_over_k1,
                r: r_used,
                k1: k1_used,
                ..
            } = *airfoil.mean_line()
            else {
                panic!()
            };
            assert_eq!((r_used, k1_used), (r_pub, k1_pub));
            assert!(
                rel(k2_over_k1, k21_pub) < 5e-4,
                "{name}: {k2_over_k1} vs {k21_pub}"
            );
            assert!(airfoil.camber(p).1.abs() < 1e-12);
            // The historical constants are close to, not exactly at, the conditions.
            let (cl, cm) = airfoil.mean_line().thin_airfoil();
            assert!(
                (cl - 0.3).abs() < 6e-3 && cm.abs() < 1.5e-3,
                "{name}: {cl} {cm}"
            );
            // The mean line runs from the leading to the trailing edge.
            assert!(airfoil.camber(0.0).0.abs() < 1e-15 && airfoil.camber(1.0).0.abs() < 1e-15);
        }
    }

    #[test]
    fn profile_construction() {
        let prof = bo105();
        assert_eq!(prof.upper.len(), DEFAULT_POINTS_PER_SIDE);
        assert_eq!(prof.upper[0], [0.0, 0.0]);
        assert_eq!(prof.upper[0], prof.lower[0]);
        // Open trailing edge: thickness 2·0.00126·c·cos θ.
        let te = prof.upper.last().unwrap()[1] - prof.lower.last().unwrap()[1];
        assert!((te - 2.0 * 0.00126 * C).abs() < 1e-6, "{te}");
        let poly = prof.polygon();
        assert_eq!(poly.len(), 2 * DEFAULT_POINTS_PER_SIDE - 1);
        assert!(signed_area(&poly) < 0.0);
        assert!(is_simple(&poly));
        // Closed trailing edge: shared last point, not repeated in the polygon.
        let closed = Profile::naca(&Naca::parse("23012").unwrap(), C, 50, true);
        assert_eq!(closed.upper.last(), closed.lower.last());
        assert_eq!(*closed.upper.last().unwrap(), [C, 0.0]);
        assert_eq!(closed.polygon().len(), 2 * 50 - 2);
        // Too few points are raised to 3.
        assert_eq!(
            Profile::naca(&Naca::parse("0012").unwrap(), 1.0, 0, false)
                .upper
                .len(),
            3
        );
    }

    /// Bo 105 blade section: NACA 23012, c = 0.27 m, open trailing edge, shell
    /// h = 0.002 m. Reference values from the project notes (solid section) and from
    /// the paper (CAD) for the inner region and shell.
    #[test]
    fn bo105_section() {
        let outer = bo105();
        let s = outer.area_properties();
        println!(
            "outer: {s:?}, J = {:e}, principal = {:?}",
            s.polar(),
            s.principal()
        );
        assert!(rel(s.area, 6.00e-3) < 0.01, "area {}", s.area);
        assert!(rel(s.cx, 0.113) < 0.01, "cx {}", s.cx);
        assert!(rel(s.ixx, 3.72e-7) < 0.01, "ixx {}", s.ixx);
        assert!(rel(s.iyy, 2.42e-5) < 0.01, "iyy {}", s.iyy);
        assert!(rel(s.polar(), 2.457e-5) < 0.01, "J {}", s.polar());
        // Cross-check against the thickness-polynomial integral for the area:
        // A/c² = 10 t ∫(…) dx = 0.685083 t (camber changes this only at O(slope²)).
        assert!(rel(s.area, 0.685083 * 0.12 * C * C) < 2e-3);
        // Surface ordinates at x = 0.123 m.
        let (yu, yl) = (outer.y_upper_at(0.123), outer.y_lower_at(0.123));
        println!("y_upper(0.123) = {yu}, y_lower(0.123) = {yl}");
        assert!((yu - 0.0183).abs() < 5e-4 && (yl + 0.0117).abs() < 5e-4);

        let inner = outer.offset_inward(H).unwrap();
        let si = inner.area_properties();
        let shell = s.subtract(&si);
        println!("inner: {si:?}");
        println!("shell: {shell:?}");
        // Paper: inner 4.927e-3 m², shell 1.06e-3 m² (CAD). Ours: shell ≈ 1.10e-3,
        // i.e. ≈ +4 % against the paper's CAD value; the inner area agrees to ≈0.6 %.
        println!(
            "shell vs paper: {:+.2} %, inner vs paper: {:+.2} %",
            100.0 * (shell.area / 1.06e-3 - 1.0),
            100.0 * (si.area / 4.927e-3 - 1.0)
        );
        assert!(rel(si.area, 4.9e-3) < 0.01, "inner {}", si.area);
        assert!(rel(shell.area, 1.10e-3) < 0.05, "shell {}", shell.area);
        // Thin-wall estimate perimeter × h = 1.103e-3 m² (the brief's 1.10e-3) overestimates
        // the shell where the section is thinner than 2h near the trailing edge (there the
        // shell is solid and holds less than P·h): ours is 2.4 % below it.
        let perim = outer.upper_length() + outer.lower_length();
        assert!(shell.area < perim * H && rel(shell.area, perim * H) < 0.03);
        let inner_poly = inner.polygon();
        assert!(is_simple(&inner_poly));
        assert_eq!(inner.upper.last(), inner.lower.last()); // trimmed at the crossing

        // Mid (reference) curve at h/2: exists, lies inside the outer and outside the
        // inner contour, at distance h/2 from the outer contour.
        let mid = outer.offset_inward(0.5 * H).unwrap();
        let outer_poly = outer.polygon();
        let mid_poly = mid.polygon();
        assert!(is_simple(&mid_poly));
        for &p in &mid_poly {
            assert!(contains_point(&outer_poly, p), "{p:?}");
            assert!(!contains_point(&inner_poly, p), "{p:?}");
            let dist = dist_to_polygon(&outer_poly, p);
            assert!(dist > 0.5 * H * (1.0 - 1e-3), "{p:?}: {dist}");
        }
        for &p in &inner_poly {
            assert!(contains_point(&mid_poly, p), "{p:?}");
            assert!(dist_to_polygon(&outer_poly, p) > H * (1.0 - 1e-3));
        }
        let sm = mid.area_properties();
        assert!(si.area < sm.area && sm.area < s.area);
        println!(
            "mid: upper length {} m, lower length {} m, total {} m; mid area {}",
            mid.upper_length(),
            mid.lower_length(),
            mid.upper_length() + mid.lower_length(),
            sm.area
        );
    }

    /// Rohacell (foam) nose: the part of the inner region forward of x_s, found by
    /// bisection such that its area is 8.97e-4 m² (paper value).
    #[test]
    fn bo105_rohacell_split() {
        let inner = bo105().offset_inward(H).unwrap();
        let poly = inner.polygon();
        let fwd =
            |xs: f64| AreaProperties::of_polygon(&clip_to_strip(&poly, f64::NEG_INFINITY, xs));
        let target = 8.97e-4;
        let (mut lo, mut hi) = (0.0, C);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if fwd(mid).area < target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let xs = 0.5 * (lo + hi);
        let nose = fwd(xs);
        let aft = AreaProperties::of_polygon(&clip_to_strip(&poly, xs, f64::INFINITY));
        println!(
            "Rohacell split at x = {xs} m, x/c = {}; nose {nose:?}",
            xs / C
        );
        assert!(rel(nose.area, target) < 1e-9);
        assert!((xs / C - 0.18).abs() < 0.02, "x/c = {}", xs / C);
        // The two parts add up to the inner region.
        let whole = inner.area_properties();
        let sum = nose.combine(&aft);
        assert!(rel(sum.area, whole.area) < 1e-12 && rel(sum.iyy, whole.iyy) < 1e-10);
        assert!(rel(sum.ixx, whole.ixx) < 1e-10 && (sum.ixy - whole.ixy).abs() < 1e-12 * whole.iyy);
    }

    #[test]
    fn offset_errors() {
        let outer = bo105();
        let t_half = 0.5 * outer.max_thickness();
        assert!((t_half - 0.5 * 0.12 * C).abs() < 3e-4, "{t_half}");
        for d in [0.02, 0.0165, 1.0] {
            let e = outer.offset_inward(d).expect_err("too large");
            assert!(e.to_string().contains("collapses"), "{e}");
        }
        assert!(outer.offset_inward(-1e-3).is_err());
        assert!(outer.offset_inward(f64::NAN).is_err());
        assert_eq!(outer.offset_inward(0.0).unwrap().upper, outer.upper);
    }

    /// Offsets from thin (TE-line trim) to thick (nose swallowtail, d > leading-edge
    /// radius 1.1019 t² c = 4.3 mm): the result is always a simple polygon, the area
    /// decreases with the distance, and every vertex keeps the distance d from the
    /// outer contour.
    #[test]
    fn offset_range() {
        let outer = bo105();
        let op = outer.polygon();
        let mut prev = outer.area_properties().area;
        for d in [1e-4, 5e-4, 1e-3, 2e-3, 4e-3, 6e-3, 1e-2, 0.015, 0.0158] {
            let o = outer.offset_inward(d).unwrap_or_else(|e| panic!("{e}"));
            let poly = o.polygon();
            assert!(is_simple(&poly), "d = {d}");
            let a = o.area_properties().area;
            assert!(a > 0.0 && a < prev, "d = {d}: {a}");
            prev = a;
            for &p in &poly {
                assert!(contains_point(&op, p));
                assert!(dist_to_polygon(&op, p) > d * (1.0 - 2e-3), "d = {d}");
            }
            assert_eq!(o.upper[0], o.lower[0]);
        }
    }

    /// Closed trailing edge (modified thickness a₄ = −0.1036): the offset curves always
    /// cross near the trailing edge.
    #[test]
    fn offset_closed_te() {
        let outer = Profile::naca(
            &Naca::parse("23012").unwrap(),
            C,
            DEFAULT_POINTS_PER_SIDE,
            true,
        );
        let op = outer.polygon();
        for d in [1e-4, H, 0.01] {
            let o = outer.offset_inward(d).unwrap();
            assert_eq!(o.upper.last(), o.lower.last());
            let poly = o.polygon();
            assert!(is_simple(&poly));
            assert!(
                poly.iter()
                    .all(|&p| contains_point(&op, p) && dist_to_polygon(&op, p) > d * (1.0 - 1e-9))
            );
        }
        let a_open = bo105().offset_inward(H).unwrap().area_properties().area;
        let a_closed = outer.offset_inward(H).unwrap().area_properties().area;
        // The closed-TE thickness is smaller everywhere: outer area lower by
        // ∫ 2·5t·0.0021 x⁴ dx · c² = 0.0042 t c² = 3.7e-5 m² (0.6 %).
        assert!(
            a_closed < a_open && rel(a_closed, a_open) < 0.01,
            "{a_closed} {a_open}"
        );
    }

    /// Thick open trailing edge (no crossing, trimmed by the offset TE segment): the
    /// inward parallel region of a convex polygon has the Steiner area
    /// A − P d + d² Σ tan(θ_i/2) (θ_i exterior angles), valid while no edge collapses.
    /// NACA 0012 at c = 1 m has a 2.52 mm trailing edge, so d = 0.5 mm qualifies.
    #[test]
    fn offset_open_te_steiner() {
        let prof = Profile::naca(&Naca::parse("0012").unwrap(), 1.0, 300, false);
        let d = 5e-4;
        let inner = prof.offset_inward(d).unwrap();
        assert_ne!(inner.upper.last(), inner.lower.last()); // TE segment kept
        let poly = prof.polygon();
        let n = poly.len();
        let mut sum_tan = 0.0;
        for i in 0..n {
            let (a, b, c) = (poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
            let (u, v) = (unit(a, b), unit(b, c));
            let ext = cross2(u, v).atan2(dot(u, v)).abs();
            sum_tan += (0.5 * ext).tan();
        }
        let a0 = AreaProperties::of_polygon(&poly).area;
        let perim = polyline_length(&poly)
            + (poly[n - 1][0] - poly[0][0]).hypot(poly[n - 1][1] - poly[0][1]);
        let steiner = a0 - perim * d + d * d * sum_tan;
        let a = inner.area_properties().area;
        // The mitred offset is exact for a polygon: agreement to ~1e-8 of the P·d term
        // (observed 4e-12 m², rounding in the sums).
        assert!((a - steiner).abs() < 1e-7 * perim * d, "{a} vs {steiner}");
        // The trailing-edge segment moved forward by d.
        let te_x = 0.5 * (inner.upper.last().unwrap()[0] + inner.lower.last().unwrap()[0]);
        assert!((te_x - (1.0 - d)).abs() < 1e-6, "{te_x}");
    }

    #[test]
    fn interpolation() {
        let prof = bo105();
        // At the stations themselves interpolation is exact.
        let p = prof.upper[57];
        assert!((prof.y_upper_at(p[0]) - p[1]).abs() < 1e-15);
        let q = prof.lower[120];
        assert!((prof.y_lower_at(q[0]) - q[1]).abs() < 1e-15);
        // Beyond the trailing edge: end value, no extrapolation.
        assert_eq!(prof.y_upper_at(C + 0.1), prof.upper.last().unwrap()[1]);
        assert_eq!(prof.y_lower_at(-1.0), 0.0);
        // Arc lengths: about 1.02 c each for a 12 % section.
        let (lu, ll) = (prof.upper_length(), prof.lower_length());
        assert!(
            lu > ll && lu > 1.0 * C && lu < 1.05 * C && ll > C,
            "{lu} {ll}"
        );
    }

    /// Convergence with the number of points: 200 points/side is within 1e-4 of 1600.
    #[test]
    fn convergence() {
        let a = Naca::parse("23012").unwrap();
        let fine = Profile::naca(&a, C, 1600, false);
        let coarse = bo105();
        let (sf, sc) = (fine.area_properties(), coarse.area_properties());
        assert!(
            rel(sc.area, sf.area) < 1e-4
                && rel(sc.ixx, sf.ixx) < 2e-4
                && rel(sc.iyy, sf.iyy) < 1e-4
        );
        let (fi, ci) = (
            fine.offset_inward(H).unwrap(),
            coarse.offset_inward(H).unwrap(),
        );
        assert!(rel(ci.area_properties().area, fi.area_properties().area) < 2e-4);
    }

    /// Timing (run with `cargo test --release --lib section::airfoil -- --ignored
    /// --nocapture`): parse + profile + offsets + properties at 200 points/side.
    #[test]
    #[ignore]
    fn timing() {
        let n = 2000;
        let t0 = std::time::Instant::now();
        let mut acc = 0.0;
        for _ in 0..n {
            let a = Naca::parse(std::hint::black_box("NACA 23012")).unwrap();
            let outer = Profile::naca(&a, C, DEFAULT_POINTS_PER_SIDE, false);
            let inner = outer.offset_inward(H).unwrap();
            let mid = outer.offset_inward(0.5 * H).unwrap();
            let so = outer.area_properties();
            let si = inner.area_properties();
            acc += so.subtract(&si).polar() + mid.upper_length() + mid.lower_length();
        }
        let dt = t0.elapsed().as_secs_f64() / n as f64;
        println!("per section: {:.1} µs ({acc})", dt * 1e6);
    }
}
