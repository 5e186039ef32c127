//! The Campbell diagram of a real blade, drawn as SVG from the model itself: the
//! natural frequencies of a blade file swept over the rotor speed through the one
//! `Parameters → (FeModel, Modes)` path ([`Parameters::with_blade_file`],
//! [`Parameters::coupled_blade`], [`FeModel::assemble_coupled`], [`Modes::solve`]), each point
//! marked by its kind ([`Modes::kinds`]: flap, lag, torsion), with the n/rev lines. Modes are
//! joined by kind and order per point (the k-th lag mode of one speed to the k-th lag mode of
//! the next; ours, enough where modes of one kind do not cross). Free vibration as BModes
//! solves it: undamped, Coriolis left out of the eigenproblem (docs/model.md, "Real blades").
//!
//! The documentation page inside the FMU and `docs/img/campbell_nrel5mw.svg` (for the README;
//! kept fresh by `tests/docs_fresh.rs`) are both [`nrel5mw_svg`].

use crate::model::{ModelError, Parameters};
use crate::structure::fem::FeModel;
use crate::structure::modes::{ModeKind, Modes};
use std::fmt::Write;

/// The shipped NREL 5 MW blade with torsion (our CSV of OpenFAST's BeamDyn properties;
/// `tests/data/blades/nrel5mw_csv/README.md`), in the source tree, read when the page is
/// generated (at packaging time).
pub const NREL5MW_CSV: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/blades/nrel5mw_csv/nrel5mw_blade.csv"
);

/// The NREL 5 MW rotor a CSV does not carry (Jonkman et al. 2009, NREL/TP-500-38060,
/// Table 1-1): 61.5 m flexible blade on a 1.5 m hub radius, precone −2.5°, pitch 0.
pub fn nrel5mw_parameters() -> Parameters {
    Parameters {
        blade_properties: NREL5MW_CSV.to_string(),
        length: 61.5,
        root_offset: 1.5,
        precone: (-2.5f64).to_radians(),
        pitch_base: 0.0,
        ..Parameters::default()
    }
}

/// One rotor speed of the sweep: rpm, and every solved mode's (frequency in Hz, kind).
pub struct CampbellPoint {
    /// Rotor speed, rpm.
    pub rpm: f64,
    /// The modes at that speed, ascending.
    pub modes: Vec<(f64, ModeKind)>,
}

/// The sweep: `points` rotor speeds from 0 to `max_rpm`, `n_modes` modes each, of the blade
/// of `params` (its `blade.properties`; a `.bmi`'s hub radius, length, precone, pitch and tip
/// mass apply to parameters left at their defaults; the rotor speed is the sweep's).
///
/// # Errors
/// The blade file's error, or the eigenproblem's.
pub fn sweep(
    params: &Parameters,
    max_rpm: f64,
    points: usize,
    n_modes: usize,
) -> Result<Vec<CampbellPoint>, ModelError> {
    let (p, file) = params.with_blade_file()?;
    let file = file.ok_or_else(|| {
        ModelError(format!(
            "blade.properties = \"{}\": no blade file",
            params.blade_properties
        ))
    })?;
    (0..points)
        .map(|i| {
            let rpm = max_rpm * i as f64 / (points.max(2) - 1) as f64;
            let omega = rpm * std::f64::consts::PI / 30.0;
            let blade = p.coupled_blade(&file, omega, p.pitch_base);
            let fe = FeModel::assemble_coupled(&blade)
                .map_err(|e| ModelError(format!("Campbell diagram at {rpm} rpm: {e}")))?;
            let modes = Modes::solve(&fe, n_modes)
                .map_err(|e| ModelError(format!("Campbell diagram at {rpm} rpm: {e}")))?;
            Ok(CampbellPoint {
                rpm,
                modes: modes.frequencies.iter().copied().zip(modes.kinds).collect(),
            })
        })
        .collect()
}

/// Plot geometry: the frame and the axes' ranges.
const W: f64 = 640.0;
const H: f64 = 420.0;
const LEFT: f64 = 60.0;
const RIGHT: f64 = 150.0;
const TOP: f64 = 20.0;
const BOTTOM: f64 = 50.0;
const MAX_RPM: f64 = 20.0;
const MAX_HZ: f64 = 7.0;
/// NREL 5 MW rated rotor speed, rpm (NREL/TP-500-38060, Table 1-1).
const RATED_RPM: f64 = 12.1;

fn px(rpm: f64) -> f64 {
    LEFT + (W - LEFT - RIGHT) * rpm / MAX_RPM
}
fn py(hz: f64) -> f64 {
    H - BOTTOM - (H - TOP - BOTTOM) * hz / MAX_HZ
}

/// (kind, legend, colour).
const KINDS: [(ModeKind, &str, &str); 3] = [
    (ModeKind::Bending, "flap", "#1f77b4"),
    (ModeKind::Lag, "lag (edgewise)", "#d62728"),
    (ModeKind::Torsion, "torsion", "#2ca02c"),
];

fn marker(svg: &mut String, kind: ModeKind, x: f64, y: f64, colour: &str) {
    let _ = match kind {
        ModeKind::Bending => writeln!(
            svg,
            "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"3.5\" fill=\"{colour}\"/>"
        ),
        ModeKind::Lag => writeln!(
            svg,
            "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"7\" height=\"7\" fill=\"{colour}\"/>",
            x - 3.5,
            y - 3.5
        ),
        ModeKind::Torsion => writeln!(
            svg,
            "<path d=\"M{x:.1} {:.1}L{:.1} {:.1}L{:.1} {:.1}Z\" fill=\"{colour}\"/>",
            y - 4.5,
            x + 4.0,
            y + 3.0,
            x - 4.0,
            y + 3.0
        ),
    };
}

/// The diagram of `points` as a standalone SVG element, with `note` under the title.
pub fn svg(points: &[CampbellPoint], title: &str, note: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{W:.0}\" height=\"{H:.0}\" viewBox=\"0 0 {W:.0} {H:.0}\" font-family=\"sans-serif\" font-size=\"12\">\n<title>{title}</title>\n<rect width=\"{W:.0}\" height=\"{H:.0}\" fill=\"white\"/>"
    );
    // Grid and axes.
    for i in 0..=(MAX_RPM as usize / 2) {
        let rpm = 2.0 * i as f64;
        let x = px(rpm);
        let _ = writeln!(
            s,
            "<line x1=\"{x:.1}\" y1=\"{:.1}\" x2=\"{x:.1}\" y2=\"{:.1}\" stroke=\"#eee\"/><text x=\"{x:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{rpm:.0}</text>",
            py(0.0),
            py(MAX_HZ),
            py(0.0) + 16.0
        );
    }
    for i in 0..=(MAX_HZ as usize) {
        let hz = i as f64;
        let y = py(hz);
        let _ = writeln!(
            s,
            "<line x1=\"{:.1}\" y1=\"{y:.1}\" x2=\"{:.1}\" y2=\"{y:.1}\" stroke=\"#eee\"/><text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{hz:.0}</text>",
            px(0.0),
            px(MAX_RPM),
            px(0.0) - 6.0,
            y + 4.0
        );
    }
    let _ = writeln!(
        s,
        "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"none\" stroke=\"black\"/>\n<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">rotor speed (rpm)</text>\n<text x=\"14\" y=\"{:.1}\" text-anchor=\"middle\" transform=\"rotate(-90 14 {:.1})\">frequency (Hz)</text>",
        px(0.0),
        py(MAX_HZ),
        px(MAX_RPM) - px(0.0),
        py(0.0) - py(MAX_HZ),
        px(MAX_RPM / 2.0),
        H - 12.0,
        py(MAX_HZ / 2.0),
        py(MAX_HZ / 2.0)
    );
    // n/rev lines: f = n·rpm/60, clipped to the frame.
    for n in 1..=6 {
        let end = MAX_RPM.min(MAX_HZ * 60.0 / n as f64);
        let (x, y) = (px(end), py(n as f64 * end / 60.0));
        let _ = writeln!(
            s,
            "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{x:.1}\" y2=\"{y:.1}\" stroke=\"#999\" stroke-dasharray=\"4 3\"/><text x=\"{:.1}\" y=\"{:.1}\" fill=\"#666\">{n}P</text>",
            px(0.0),
            py(0.0),
            x + 3.0,
            y - 3.0
        );
    }
    let x = px(RATED_RPM);
    let _ = writeln!(
        s,
        "<line x1=\"{x:.1}\" y1=\"{:.1}\" x2=\"{x:.1}\" y2=\"{:.1}\" stroke=\"#555\"/><text x=\"{:.1}\" y=\"{:.1}\" fill=\"#555\">rated {RATED_RPM} rpm</text>",
        py(0.0),
        py(MAX_HZ),
        x + 3.0,
        py(MAX_HZ) + 12.0,
    );
    // The modes, joined by kind and order, then the markers.
    for (kind, _, colour) in KINDS {
        let order = points
            .iter()
            .map(|p| p.modes.iter().filter(|m| m.1 == kind).count())
            .max()
            .unwrap_or(0);
        for k in 0..order {
            let line: Vec<(f64, f64)> = points
                .iter()
                .filter_map(|p| {
                    let f = p.modes.iter().filter(|m| m.1 == kind).nth(k)?.0;
                    (f <= MAX_HZ).then(|| (px(p.rpm), py(f)))
                })
                .collect();
            if line.len() > 1 {
                let d: Vec<String> = line.iter().map(|(x, y)| format!("{x:.1},{y:.1}")).collect();
                let _ = writeln!(
                    s,
                    "<polyline points=\"{}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"1.2\"/>",
                    d.join(" ")
                );
            }
        }
        for p in points {
            for &(f, k) in &p.modes {
                if k == kind && (0.0..=MAX_HZ).contains(&f) {
                    marker(&mut s, k, px(p.rpm), py(f), colour);
                }
            }
        }
    }
    // Legend and note.
    let lx = px(MAX_RPM) + 14.0;
    for (i, (kind, name, colour)) in KINDS.iter().enumerate() {
        let y = py(MAX_HZ) + 14.0 + 20.0 * i as f64;
        marker(&mut s, *kind, lx + 4.0, y - 4.0, colour);
        let _ = writeln!(s, "<text x=\"{:.1}\" y=\"{y:.1}\">{name}</text>", lx + 14.0);
    }
    let _ = writeln!(
        s,
        "<text x=\"{lx:.1}\" y=\"{:.1}\" fill=\"#666\">n P: n per rev</text>",
        py(MAX_HZ) + 74.0
    );
    for (i, line) in note.split('\n').enumerate() {
        let _ = writeln!(
            s,
            "<text x=\"{lx:.1}\" y=\"{:.1}\" font-size=\"10\" fill=\"#333\">{line}</text>",
            py(MAX_HZ) + 104.0 + 13.0 * i as f64
        );
    }
    s.push_str("</svg>\n");
    s
}

/// What the NREL 5 MW figure says about its source.
pub const NREL5MW_NOTE: &str = "NREL 5 MW blade:\nOpenFAST's BeamDyn\nproperties (49 stations,\nwith GJ), precone\n-2.5 deg, pitch 0.\nUndamped, Coriolis\nleft out (as BModes).";

/// The NREL 5 MW blade's Campbell diagram (0–20 rpm, 21 speeds, 8 modes each), as SVG.
///
/// # Errors
/// The blade file's or the eigenproblem's error.
pub fn nrel5mw_svg() -> Result<String, ModelError> {
    let points = sweep(&nrel5mw_parameters(), MAX_RPM, 21, 8)?;
    Ok(svg(
        &points,
        "Campbell diagram of the NREL 5 MW blade",
        NREL5MW_NOTE,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Southwell coefficient of the first flap mode, K = (ω² − ω₀²)/Ω², between the bounds
    /// the eigenproblem itself sets: every rotation term of the stiffness is Ω² times one
    /// matrix, K(Ω) = K₀ + Ω² K₁ (M does not change), so the lowest eigenvalue
    /// λ(s) = min_φ φᵀ(K₀ + s K₁)φ / φᵀMφ, s = Ω², is a minimum of linear functions of s and
    /// so concave, with λ′(s) = φ(s)ᵀK₁φ(s) for the mass-normalised mode (Hellmann–Feynman;
    /// the first-order Rayleigh estimate of the Southwell coefficient, Bramwell, *Helicopter
    /// Dynamics*, §8). The secant of a concave function lies between its end slopes:
    /// φ(Ω)ᵀK₁φ(Ω) ≤ K ≤ φ(0)ᵀK₁φ(0). The first flap mode is the blade's lowest.
    /// Tolerance: the eigenvalues' relative precision, 1e-10.
    fn southwell_bounds(rpm: f64) -> (f64, f64, f64) {
        let (p, file) = nrel5mw_parameters().with_blade_file().unwrap();
        let file = file.unwrap();
        let omega = rpm * std::f64::consts::PI / 30.0;
        let solve = |om: f64| {
            let fe = FeModel::assemble_coupled(&p.coupled_blade(&file, om, p.pitch_base)).unwrap();
            let modes = Modes::solve(&fe, 4).unwrap();
            (fe, modes)
        };
        let ((fe0, m0), (fe1, m1)) = (solve(0.0), solve(omega));
        assert_eq!(m0.kinds[0], ModeKind::Bending);
        assert_eq!(m1.kinds[0], ModeKind::Bending);
        let k1 = (&fe1.stiffness - &fe0.stiffness) / (omega * omega);
        let slope = |m: &Modes| {
            let phi = m.shapes.column(0);
            phi.dot(&(&k1 * phi))
        };
        let secant = (m1.eigenvalues[0] - m0.eigenvalues[0]) / (omega * omega);
        (slope(&m1), secant, slope(&m0))
    }

    #[test]
    fn nrel5mw_flap_southwell_coefficient_lies_between_the_rayleigh_bounds() {
        for rpm in [12.1, 20.0] {
            let (lo, k, hi) = southwell_bounds(rpm);
            println!("{rpm} rpm: {lo:.6} <= K {k:.6} <= {hi:.6}");
            assert!(
                lo <= k * (1.0 + 1e-10) && k <= hi * (1.0 + 1e-10),
                "{lo} {k} {hi}"
            );
        }
    }

    /// The sweep tells flap and lag apart, and centrifugal stiffening raises the first flap
    /// mode more than the first lag mode (the in-plane Ω² softening offsets part of it in lag):
    /// the flap mode of a rotating beam obeys ω² ≈ ω₀² + K Ω², its K the sweep's own within
    /// the Rayleigh bounds above; lag ω² ≈ ω₀² + (K_T − 1) Ω², the in-plane softening taking
    /// 1 off its tension's coefficient K_T (Southwell; Bramwell, *Helicopter Dynamics*, §8).
    #[test]
    fn nrel5mw_sweep_has_flap_and_lag_and_stiffens_flap_more() {
        let pts = sweep(&nrel5mw_parameters(), 20.0, 3, 8).unwrap();
        let first = |p: &CampbellPoint, k: ModeKind| {
            p.modes.iter().find(|m| m.1 == k).map(|m| m.0).unwrap()
        };
        let (a, b) = (&pts[0], &pts[2]);
        let omega = 20.0 * std::f64::consts::PI / 30.0 / (2.0 * std::f64::consts::PI);
        let kf = (first(b, ModeKind::Bending).powi(2) - first(a, ModeKind::Bending).powi(2))
            / omega.powi(2);
        let kl =
            (first(b, ModeKind::Lag).powi(2) - first(a, ModeKind::Lag).powi(2)) / omega.powi(2);
        let (lo, _, hi) = southwell_bounds(20.0);
        assert!(
            kf >= lo * (1.0 - 1e-9) && kf <= hi * (1.0 + 1e-9),
            "flap Southwell coefficient {kf} outside [{lo}, {hi}]"
        );
        assert!(kl < kf - 0.5, "flap {kf} vs lag {kl}");
        // The first torsion mode of the BeamDyn properties lies below 7 Hz, on the diagram.
        let torsion = first(a, ModeKind::Torsion);
        assert!(
            torsion > first(a, ModeKind::Lag) && torsion < 7.0,
            "{torsion}"
        );
        let svg = nrel5mw_svg().unwrap();
        assert!(svg.contains("<circle") && svg.contains("<rect x=") && svg.contains("1P"));
        assert!(
            svg.matches("fill=\"#2ca02c\"").count() > 21,
            "torsion markers"
        );
    }
}
