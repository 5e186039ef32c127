//! Airfoil coefficient tables: the section lift, drag and quarter-chord pitching
//! moment coefficients cl, cd, cm against angle of attack α and Mach number M, read from a C81
//! file or from our CSV, with stall wherever the table has it. Pure physics: no FMI, no C.
//!
//! # Formats (chosen by content, not by file name)
//!
//! The first line that is neither blank nor a comment (`#` as its first non-blank character)
//! decides: if it contains the column name `alpha_deg` the file is **our CSV**
//! (`table/csv.rs`), otherwise it is a **C81** table (`table/c81.rs`), the rotorcraft format
//! of CAMRAD, RCAS, CHARM, Dymore and MBDyn. `docs/airfoil-tables.md` describes both with
//! examples.
//!
//! # Interpolation (ours)
//!
//! Each coefficient is a set of curves, one per Mach number of its own grid (C81 gives cl, cd
//! and cm separate Mach and α grids; our CSV gives each Mach block its own α grid):
//!
//! - α is first wrapped to [−π, π) ([`wrap_angle`]): a rotor blade in reverse flow sees ±180°.
//! - Linear in α within a curve (a node is reproduced exactly).
//! - Linear in M between the two curves that bracket it; **below the first and above the last
//!   Mach number of a grid, the end curve is held** (no extrapolation in M: C81 tables end
//!   where the data end, and a linear extrapolation past M = 0.9 or so would be unphysical).
//! - Outside a curve's α range (a table that does not span −180°…180°, see
//!   [`BLEND_SPAN`]): a linear blend from the table's end value to the **flat plate**
//!   ([`flat_plate`]) over [`BLEND_SPAN`] beyond each end, pure flat plate further out. The
//!   result is continuous in α everywhere (also across ±180°, where the flat plate is).
//!
//! Non-finite α or a NaN Mach number give NaN coefficients: the caller, which knows the
//! variable's name, reports it. Every table this module accepts gives finite coefficients for
//! every finite α and every non-NaN Mach number (the fuzz test checks it).

use std::f64::consts::PI;
use std::fmt;
use std::path::Path;

mod c81;
mod csv;
mod text;

/// Normal-force coefficient of a two-dimensional flat plate normal to the flow, 1.98
/// (Hoerner, *Fluid-Dynamic Drag*, 1965, ch. 3: 2-D plate, c_D ≈ 1.98), the "c_D,max" of the
/// flat-plate terms of Viterna & Corrigan (NASA CP-2230, 1982) for an infinite aspect ratio.
pub const FLAT_PLATE_CN: f64 = 1.98;

/// Span of α, beyond each end of a table's α range, over which the coefficients are blended
/// linearly from the table's end value to the flat plate: 20° (ours; C81 tables that stop
/// short of ±180° stop past stall, where the flat plate is the deep-stall limit; see
/// [`flat_plate`]). When the gap between the table's ends (through ±180°) is narrower than
/// twice this, the blend spans half the gap from each end.
pub const BLEND_SPAN: f64 = 20.0 * PI / 180.0;

/// The three coefficients at one (α, M).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    /// Lift coefficient c_l.
    pub cl: f64,
    /// Drag coefficient c_d.
    pub cd: f64,
    /// Pitching-moment coefficient c_m about the quarter chord, positive nose up.
    pub cm: f64,
}

/// Which coefficient.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coefficient {
    Lift,
    Drag,
    Moment,
}

impl Coefficient {
    pub const ALL: [Coefficient; 3] = [Coefficient::Lift, Coefficient::Drag, Coefficient::Moment];

    /// The name in messages and in our CSV: `cl`, `cd`, `cm`.
    pub fn name(self) -> &'static str {
        match self {
            Coefficient::Lift => "cl",
            Coefficient::Drag => "cd",
            Coefficient::Moment => "cm",
        }
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// The format a table was read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    C81,
    Csv,
}

/// An error in a table: `source` (the file's path, or the name given to
/// [`AirfoilTable::from_text`]), 1-based `line` and `column` (characters) of the offending
/// token, and a message naming the value. `line = 0` only when the file cannot be read.
#[derive(Debug, Clone, PartialEq)]
pub struct TableError {
    pub source: String,
    pub line: usize,
    pub column: usize,
    pub message: String,
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}: {}",
            self.source, self.line, self.column, self.message
        )
    }
}

impl std::error::Error for TableError {}

/// One coefficient at one Mach number: α (rad, strictly increasing within [−π, π], at least
/// two) and the values.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Curve {
    pub alpha: Vec<f64>,
    pub value: Vec<f64>,
}

/// One coefficient over its Mach grid (strictly increasing, at least one): one curve each.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Surface {
    pub mach: Vec<f64>,
    pub curves: Vec<Curve>,
}

/// An airfoil's cl, cd, cm tables.
#[derive(Debug, Clone, PartialEq)]
pub struct AirfoilTable {
    name: String,
    format: Format,
    /// cl, cd, cm in [`Coefficient::index`] order.
    surfaces: [Surface; 3],
}

impl AirfoilTable {
    /// Reads a C81 or CSV table from `path` (the format from the content, see the module
    /// documentation) through [`crate::files::read`]: a regular file of at most
    /// [`crate::files::MAX_FILE_BYTES`], never a device, FIFO or directory. Errors name the
    /// path, line and column.
    pub fn read(path: &Path) -> Result<AirfoilTable, TableError> {
        Self::read_via(path, &mut crate::files::read)
    }

    /// As [`AirfoilTable::read`], the bytes read through `read` (a caller that records what
    /// it read: an FMU state hashes every file the model depends on).
    pub fn read_via(
        path: &Path,
        read: &mut dyn FnMut(&Path) -> std::io::Result<Vec<u8>>,
    ) -> Result<AirfoilTable, TableError> {
        let source = path.display().to_string();
        let bytes = read(path).map_err(|e| TableError {
            source: source.clone(),
            line: 0,
            column: 0,
            message: format!("cannot read the airfoil table: {e}"),
        })?;
        let text = text::decode(&source, &bytes)?;
        Self::from_text(text, &source)
    }

    /// Parses a table from `text`; `source` names it in errors.
    pub fn from_text(text: &str, source: &str) -> Result<AirfoilTable, TableError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let first = text
            .lines()
            .map(str::trim)
            .find(|l| !l.is_empty() && !l.starts_with('#'));
        match first {
            None => Err(TableError {
                source: source.to_string(),
                line: 1,
                column: 1,
                message: "the airfoil table is empty: expected a C81 header or a CSV header \
                          row with alpha_deg, cl, cd, cm"
                    .into(),
            }),
            Some(l) if l.to_ascii_lowercase().contains("alpha_deg") => csv::parse(text, source),
            Some(_) => c81::parse(text, source),
        }
    }

    pub(crate) fn new(name: String, format: Format, surfaces: [Surface; 3]) -> Self {
        AirfoilTable {
            name,
            format,
            surfaces,
        }
    }

    /// The airfoil's name: the C81 header's first 30 characters (trimmed); for our CSV, the
    /// source it was read from.
    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn format(&self) -> Format {
        self.format
    }

    /// The Mach grid of one coefficient.
    pub fn mach_numbers(&self, which: Coefficient) -> &[f64] {
        &self.surfaces[which.index()].mach
    }

    /// One curve of a coefficient: (α in rad, values) at its `mach_index`-th Mach number.
    pub fn curve(&self, which: Coefficient, mach_index: usize) -> Option<(&[f64], &[f64])> {
        self.surfaces[which.index()]
            .curves
            .get(mach_index)
            .map(|c| (c.alpha.as_slice(), c.value.as_slice()))
    }

    /// cl, cd, cm at angle of attack `alpha` (rad, any real value: wrapped to [−π, π)) and
    /// Mach number `mach` (≥ 0; held at the grid's ends outside it). See the module
    /// documentation for the rules.
    pub fn coefficients(&self, alpha: f64, mach: f64) -> Coefficients {
        let [cl, cd, cm] = Coefficient::ALL.map(|c| self.coefficient(c, alpha, mach));
        Coefficients { cl, cd, cm }
    }

    /// One coefficient at (α, M).
    pub fn coefficient(&self, which: Coefficient, alpha: f64, mach: f64) -> f64 {
        if !alpha.is_finite() || mach.is_nan() {
            return f64::NAN;
        }
        let a = wrap_angle(alpha);
        let s = &self.surfaces[which.index()];
        let eval = |i: usize| s.curves[i].eval(which, a);
        match bracket(&s.mach, mach) {
            Bracket::Node(i) => eval(i),
            Bracket::Between(i, t) => lerp(eval(i), eval(i + 1), t),
        }
    }
}

impl Curve {
    /// The value at wrapped α `a` (within [−π, π)).
    fn eval(&self, which: Coefficient, a: f64) -> f64 {
        let n = self.alpha.len();
        let (a0, an) = (self.alpha[0], self.alpha[n - 1]);
        if (a0..=an).contains(&a) {
            return match bracket(&self.alpha, a) {
                Bracket::Node(i) => self.value[i],
                Bracket::Between(i, t) => lerp(self.value[i], self.value[i + 1], t),
            };
        }
        // The gap between the table's ends, through ±180°, and where `a` lies in it.
        let gap = a0 + 2.0 * PI - an;
        let s = if a > an { a - an } else { a + 2.0 * PI - an };
        let span = BLEND_SPAN.min(gap / 2.0);
        let (edge, w) = if s <= gap / 2.0 {
            (self.value[n - 1], (s / span).min(1.0))
        } else {
            (self.value[0], ((gap - s) / span).min(1.0))
        };
        lerp(edge, flat_plate(which, a), w.clamp(0.0, 1.0))
    }
}

/// The flat plate in deep stall (the leading, flat-plate terms of Viterna & Corrigan 1982,
/// as in AirfoilPrep/AeroDyn, with c_D,max = [`FLAT_PLATE_CN`]): normal force
/// c_n = C_N sin α, c_l = c_n cos α, c_d = c_n sin α, and c_m about the quarter chord with the
/// centre of pressure at mid-chord, c_m = −c_n / 4 (ours: Hoerner's stalled plates have the
/// centre of pressure near mid-chord; a thin plate's c_d at 0° and 180° is 0).
pub fn flat_plate(which: Coefficient, alpha: f64) -> f64 {
    let cn = FLAT_PLATE_CN * alpha.sin();
    match which {
        Coefficient::Lift => cn * alpha.cos(),
        Coefficient::Drag => cn * alpha.sin(),
        Coefficient::Moment => -cn / 4.0,
    }
}

/// `alpha` wrapped to [−π, π): α − 2π·⌊(α + π)/2π⌋ (exact, i.e. `alpha` itself, when it is
/// already in the range).
pub fn wrap_angle(alpha: f64) -> f64 {
    if (-PI..PI).contains(&alpha) {
        return alpha;
    }
    let w = alpha - 2.0 * PI * ((alpha + PI) / (2.0 * PI)).floor();
    // Rounding can land on the excluded end or just outside the range.
    if w >= PI {
        w - 2.0 * PI
    } else if w < -PI {
        -PI
    } else {
        w
    }
}

enum Bracket {
    /// Exactly (or held at) node i.
    Node(usize),
    /// Between nodes i and i + 1, at fraction t ∈ (0, 1).
    Between(usize, f64),
}

/// Where `x` lies in the strictly increasing, non-empty `grid`; outside it, the end node.
fn bracket(grid: &[f64], x: f64) -> Bracket {
    let n = grid.len();
    if n < 2 || x <= grid[0] {
        return Bracket::Node(0);
    }
    if x >= grid[n - 1] {
        return Bracket::Node(n - 1);
    }
    // First node > x: in 1..n-1 here.
    let j = grid.partition_point(|&g| g <= x);
    let i = j - 1;
    if x == grid[i] {
        Bracket::Node(i)
    } else {
        Bracket::Between(i, (x - grid[i]) / (grid[j] - grid[i]))
    }
}

/// (1 − t) a + t b: exactly a at t = 0 and b at t = 1.
fn lerp(a: f64, b: f64, t: f64) -> f64 {
    (1.0 - t) * a + t * b
}

#[cfg(test)]
mod tests {
    use super::*;

    fn curve(alpha_deg: &[f64], value: &[f64]) -> Curve {
        Curve {
            alpha: alpha_deg.iter().map(|a| a.to_radians()).collect(),
            value: value.to_vec(),
        }
    }

    /// cl = 0.1 α_deg (1 + M), cd = 0.01 + 0.001 α_deg², cm = −0.01 M on two Mach numbers
    /// and α from −10° to 10°.
    fn small() -> AirfoilTable {
        let a = [-10.0, -5.0, 0.0, 5.0, 10.0];
        let surf = |f: &dyn Fn(f64, f64) -> f64| Surface {
            mach: vec![0.2, 0.6],
            curves: [0.2, 0.6]
                .iter()
                .map(|&m| curve(&a, &a.map(|x| f(x, m))))
                .collect(),
        };
        AirfoilTable::new(
            "small".into(),
            Format::Csv,
            [
                surf(&|x, m| 0.1 * x * (1.0 + m)),
                surf(&|x, _| 0.01 + 0.001 * x * x),
                surf(&|_, m| -0.01 * m),
            ],
        )
    }

    #[test]
    fn wrap_is_exact_in_range_and_periodic() {
        for a in [-PI, -1.0, 0.0, 0.3, PI - 1e-15] {
            assert_eq!(wrap_angle(a), a);
        }
        assert_eq!(wrap_angle(PI), -PI);
        for k in [-3.0, -1.0, 1.0, 7.0, 1e6] {
            let w = wrap_angle(0.5 + 2.0 * PI * k);
            assert!((w - 0.5).abs() < 1e-9 * k.abs().max(1.0), "{k}: {w}");
        }
        for a in [1e300, -1e300, 3.0 * PI, -3.0 * PI] {
            let w = wrap_angle(a);
            assert!((-PI..PI).contains(&w), "{a}: {w}");
        }
    }

    #[test]
    fn nodes_exact_and_linear_between() {
        let t = small();
        for m in [0.2, 0.6] {
            for x in [-10.0f64, -5.0, 0.0, 5.0, 10.0] {
                let c = t.coefficients(x.to_radians(), m);
                assert_eq!(c.cl, 0.1 * x * (1.0 + m));
            }
        }
        // cl is bilinear in (α, M): reproduced between nodes and between Mach numbers.
        for (x, m) in [(2.5, 0.4), (-7.3, 0.25), (9.99, 0.59)] {
            let c = t.coefficients(f64::to_radians(x), m);
            assert!((c.cl - 0.1 * x * (1.0 + m)).abs() < 1e-12, "{x} {m}: {c:?}");
            assert!((c.cm + 0.01 * m).abs() < 1e-15);
        }
        // cd is a chord of the parabola between nodes: at 2.5°, the mean of 0° and 5°.
        let c = t.coefficients(2.5f64.to_radians(), 0.3);
        assert!((c.cd - (0.01 + 0.001 * 12.5)).abs() < 1e-15);
    }

    #[test]
    fn mach_held_outside_its_range() {
        let t = small();
        let a = 5f64.to_radians();
        assert_eq!(t.coefficients(a, 0.0), t.coefficients(a, 0.2));
        assert_eq!(t.coefficients(a, -1.0), t.coefficients(a, 0.2));
        assert_eq!(t.coefficients(a, 3.0), t.coefficients(a, 0.6));
        assert_eq!(t.coefficients(a, f64::INFINITY), t.coefficients(a, 0.6));
    }

    /// The out-of-range rule: continuous at the end, a linear blend over BLEND_SPAN, the flat
    /// plate further out (closed forms c_l = 0.99 sin 2α, c_d = 1.98 sin²α, c_m = −0.495 sin α).
    #[test]
    fn flat_plate_beyond_the_table() {
        let t = small();
        let end = t.coefficients(10f64.to_radians(), 0.2);
        let just = t.coefficients(10f64.to_radians() + 1e-12, 0.2);
        assert!((just.cl - end.cl).abs() < 1e-9 && (just.cd - end.cd).abs() < 1e-9);
        for x in [40.0f64, 90.0, 150.0, -40.0, -120.0, -180.0, 179.9] {
            let a = x.to_radians();
            let c = t.coefficients(a, 0.2);
            assert!((c.cl - 0.99 * (2.0 * a).sin()).abs() < 1e-12, "{x}: {c:?}");
            assert!((c.cd - 1.98 * a.sin().powi(2)).abs() < 1e-12, "{x}: {c:?}");
            assert!((c.cm + 0.495 * a.sin()).abs() < 1e-12, "{x}: {c:?}");
        }
        // Halfway through the blend (20° = 10° + 10°): the mean of the end and the plate.
        let a = 20f64.to_radians();
        let c = t.coefficients(a, 0.2);
        let plate = 0.99 * (2.0 * a).sin();
        assert!((c.cl - 0.5 * (end.cl + plate)).abs() < 1e-12, "{c:?}");
        // Below the table's start, from the start value: at −20° halfway to the plate.
        let start = t.coefficients(-10f64.to_radians(), 0.2);
        let c = t.coefficients(-a, 0.2);
        assert!((c.cl - 0.5 * (start.cl - plate)).abs() < 1e-12, "{c:?}");
    }

    /// A table that nearly spans the circle (−170°…170°): the blend takes half the 20° gap
    /// from each end and is pure flat plate only at 180°.
    #[test]
    fn narrow_gap_blends_from_both_ends() {
        let c = curve(&[-170.0, 0.0, 170.0], &[0.4, 0.0, -0.4]);
        let at = |x: f64| c.eval(Coefficient::Lift, wrap_angle(x.to_radians()));
        assert!((at(170.0) + 0.4).abs() < 1e-15);
        assert!((at(-170.0) - 0.4).abs() < 1e-15);
        assert!(at(180.0).abs() < 1e-12); // the plate's c_l at 180° is 0
        let plate = |x: f64| flat_plate(Coefficient::Lift, x.to_radians());
        assert!((at(175.0) - 0.5 * (-0.4 + plate(175.0))).abs() < 1e-12);
        assert!((at(-175.0) - 0.5 * (0.4 + plate(-175.0))).abs() < 1e-12);
    }

    #[test]
    fn non_finite_inputs_give_nan() {
        let t = small();
        for (a, m) in [(f64::NAN, 0.3), (f64::INFINITY, 0.3), (0.1, f64::NAN)] {
            let c = t.coefficients(a, m);
            assert!(c.cl.is_nan() && c.cd.is_nan() && c.cm.is_nan());
        }
    }

    #[test]
    fn format_detection() {
        let csv = "# a comment\n\nalpha_deg, cl, cd, cm\n-5, -0.5, 0.01, 0\n5, 0.5, 0.01, 0\n";
        assert_eq!(
            AirfoilTable::from_text(csv, "t").unwrap().format(),
            Format::Csv
        );
        let e = AirfoilTable::from_text("  \n# only\n", "t.csv").unwrap_err();
        assert_eq!((e.line, e.column), (1, 1));
        assert!(
            e.to_string()
                .starts_with("t.csv:1:1: the airfoil table is empty")
        );
    }
}
