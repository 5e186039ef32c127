//! The sections table (`src/blade/sections.rs`, issue 11 item 3): chord, airfoil, shell
//! thickness and layup by station, each station analysed by the section analysis, run through
//! the coupled beam. Checked against (1) the paper's uniform blade through the existing
//! uniform-beam path, (2) each station's section analysis called directly and the second
//! method of `tests/common` (Rayleigh–Ritz) on the table so obtained, (3) malformed rows named
//! by file, line and column.

mod blade_common;
mod common;

use blade_common::{assert_at, col, data, rel};
use common::blade_ritz::{self, Blade, Fields, Section};
use rotorblade::blade::{self, BeamSection, BladeFile, BladeFileError, Format};
use rotorblade::model::Parameters;
use rotorblade::section::{SectionInputs, SectionSource};
use rotorblade::structure::fem::{FeModel, ModeKind, Modes};
use std::path::Path;

fn parse(name: &str, text: &str, s: &SectionInputs) -> Result<BladeFile, BladeFileError> {
    let mut none = |_: &Path| Err(std::io::Error::other("no file"));
    blade::parse_with_sections(Path::new(name), text.as_bytes(), &mut none, Some(s))
}

/// The paper's parameters with the airfoil source (the source a sections table uses).
fn airfoil_params() -> Parameters {
    let mut p = Parameters::default();
    p.section.source = SectionSource::Airfoil;
    p
}

/// A table whose stations are all the default section gives the uniform paper blade's flap
/// and torsion frequencies. The two paths solve different formulations: the paper's uniform
/// beam (`structure::beam`, flap + torsion) and the coupled flap–lag–torsion beam
/// (`structure::coupled`, BModes' functional) on the same mesh, at pitch 0 where lag
/// decouples. Their one difference here is the propeller moment: the paper's Eq. 19 takes
/// Ω² ΔI (ΔI about the CG), the coupled beam Ω² (I_e − I_f) with the inertias about the shear
/// centre, Ω² m e² more (e = 5.9 cm under the airfoil source). So (1) with ΔI + m e² given to
/// the uniform beam the two agree to round-off (measured 1.4e-13; bound 1e-6), and (2) as they
/// stand the torsion frequency differs by the first-order shift of that term,
/// Δf/f ≈ ½ Ω² m e² / (ω_t² I_sc) for a pure torsion mode (measured 0.89 % against 0.81 %:
/// the mode is not pure, it carries flap through e). Checked exactly to first order instead:
/// the term adds ΔK to the uniform model's stiffness (M unchanged), so in the uniform model's
/// mass-normalised modes Φ, with Δ = ΦᵀΔKΦ, the torsion eigenvalue moves to
/// λ_t + Δ_tt + Σ_{j≠t} Δ_tj²/(λ_t − λ_j) + O(Δ³) (Rayleigh–Schrödinger perturbation; Wilkinson,
/// *The Algebraic Eigenvalue Problem*, ch. 2): the exact eigenvalue of the blade with the term
/// (its 12 lowest modes; the farther ones, with larger gaps, contribute less) lies within the
/// third-order remainder of that, bounded by twice the second-order term times the largest
/// ratio of a coupling (and of Δ_tt) to its gap. The flap ones move by less (measured
/// 2e-7, 0.30 %, 0.37 % for the first three; bound the torsion shift).
#[test]
fn uniform_table_gives_the_papers_uniform_blade() {
    let p = airfoil_params();
    let s = &p.section;
    let text = format!(
        "span_fraction, chord, airfoil, shell_thickness, layup\n-, m, -, m, -\n\
         0, {c}, {a}, {t}, {l}\n1, {c}, {a}, {t}, {l}\n",
        c = s.chord,
        a = s.airfoil,
        t = s.shell_thickness,
        l = s.layup
    );
    let file = parse("uniform.csv", &text, s).unwrap();
    assert_eq!(file.format, Format::Sections);
    let section = s.analyse().unwrap();
    let (omega, pitch) = (p.omega, 0.0);
    let solve = |sec: &rotorblade::section::SectionProperties, f: Option<&BladeFile>| {
        Modes::solve(&p.fe_model(sec, f, omega, pitch).unwrap(), 12).unwrap()
    };
    let coupled = solve(&section, Some(&file));
    let b = section.beam;
    let me2 = b.mass * b.offset() * b.offset();
    let mut same_term = section;
    same_term.beam = BeamSection::paper(
        b.flap_stiffness,
        b.torsion_stiffness,
        b.mass,
        b.polar_inertia(),
        b.offset(),
        b.inertia_difference() + me2,
    );
    let matched = solve(&same_term, None);
    let uniform = solve(&section, None);
    let freq = |m: &Modes, k: ModeKind, n: usize| m.nth(k, n).unwrap();
    let mut kinds = vec![(ModeKind::Torsion, 1)];
    kinds.extend((1..=3).map(|n| (ModeKind::Bending, n)));
    for (k, n) in kinds.iter().copied() {
        let (a, b) = (freq(&matched, k, n), freq(&coupled, k, n));
        eprintln!(
            "{k:?} {n}: uniform with m e^2 {a} coupled {b} rel {:e}",
            rel(a, b)
        );
        assert!(rel(a, b) < 1e-6, "{k:?} {n}: {a} vs {b}");
    }
    let (ft, fc) = (
        freq(&uniform, ModeKind::Torsion, 1),
        freq(&coupled, ModeKind::Torsion, 1),
    );
    let shift = fc / ft - 1.0;
    let fe_u = p.fe_model(&section, None, omega, pitch).unwrap();
    let fe_m = p.fe_model(&same_term, None, omega, pitch).unwrap();
    assert!(
        (&fe_m.mass - &fe_u.mass).amax() == 0.0,
        "the term is a stiffness"
    );
    let dk = &fe_m.stiffness - &fe_u.stiffness;
    let phi = &uniform.shapes;
    let delta = phi.transpose() * &dk * phi;
    let t = uniform.nth_index(ModeKind::Torsion, 1).unwrap();
    let lam = &uniform.eigenvalues;
    let first = lam[t] + delta[(t, t)];
    let others = || (0..lam.len()).filter(move |&j| j != t);
    // The second-order term and its third-order remainder's scale: the largest ratio of a
    // coupling to its gap times the second-order term (and Δ_tt over the gaps, the shift of
    // the denominators).
    let second: f64 = others()
        .map(|j| delta[(t, j)].powi(2) / (lam[t] - lam[j]))
        .sum();
    let ratio = others()
        .map(|j| (delta[(t, j)].abs() + delta[(t, t)].abs()) / (lam[t] - lam[j]).abs())
        .fold(0.0, f64::max);
    let exact = matched.eigenvalues[matched.nth_index(ModeKind::Torsion, 1).unwrap()];
    let w = std::f64::consts::TAU * ft;
    let i_sc = b.polar_inertia() + me2;
    let pure = 0.5 * omega * omega * me2 / (w * w * i_sc);
    eprintln!(
        "torsion: uniform {ft} coupled {fc} shift {shift:e} (pure-torsion estimate {pure:e}); \
         eigenvalue {exact} against first order {first}, off by {:e}, second-order sum {second:e}",
        exact - first
    );
    let third = 2.0 * ratio * second.abs();
    eprintln!(
        "  second order leaves {:e}, third-order scale {third:e}",
        exact - first - second
    );
    assert!(
        (exact - first - second).abs() <= third + 1e-12 * exact,
        "{exact} vs {first} + {second} (third order {third})"
    );
    assert!(delta[(t, t)] > 0.0 && second.abs() < 0.1 * delta[(t, t)]);
    for n in 1..=3 {
        let (a, b) = (
            freq(&uniform, ModeKind::Bending, n),
            freq(&coupled, ModeKind::Bending, n),
        );
        eprintln!("flap {n}: uniform {a} coupled {b} rel {:e}", rel(a, b));
        assert!(rel(a, b) < shift, "flap {n}: {a} vs {b}");
    }
}

/// The shipped tapered table: every station equals the section analysis of that station's
/// inputs called here directly (mass Eq. 15, D_b Eq. 10, D_t Eq. 13, the chordwise EI, the
/// inertias as the two parts of the polar inertia, e as the CG offset); the coupled beam on
/// it against the Rayleigh–Ritz second method on the same stations (1e-6 on 8 modes, the
/// agreement `tests/coupled_vs_ritz.rs` establishes); and the taper's trend: the tip lighter
/// and softer than the root, the blade's first flap frequency at Ω = 0 lies above the uniform
/// blade of the root section's (a tapered cantilever's fundamental rises with taper).
#[test]
fn tapered_table_is_each_stations_analysis() {
    let p = airfoil_params();
    let path = data("sections/tapered_sections.csv");
    let file = blade::load_with_sections(&path, &p.section).unwrap();
    assert_eq!(file.format, Format::Sections);
    let rows = [
        (0.0, 0.30, 2.5e-3, "[45/-45/0]s"),
        (0.25, 0.28, 2.2e-3, "[45/-45/0]s"),
        (0.5, 0.26, 2.0e-3, "[45/-45]s"),
        (0.75, 0.24, 1.75e-3, "[45/-45]s"),
        (1.0, 0.22, 1.5e-3, "[45/-45]s"),
    ];
    let st = file.table.stations();
    assert_eq!(st.len(), rows.len());
    let mut ritz_sections = Vec::new();
    for (s, (x, chord, t, layup)) in st.iter().zip(rows) {
        let mut i = p.section.clone();
        i.chord = chord;
        i.shell_thickness = t;
        i.layup = layup.into();
        let a = i.analyse().unwrap().beam;
        let lag = i.chordwise_stiffness().unwrap().ei;
        let c = &s.section;
        assert_eq!(s.span_fraction, x);
        assert!(rel(c.mass, a.mass) < 1e-12);
        assert!(rel(c.flap_stiffness, a.flap_stiffness) < 1e-12);
        assert!(rel(c.torsion_stiffness, a.torsion_stiffness) < 1e-12);
        assert!(rel(c.lag_stiffness, lag) < 1e-12);
        // About the shear centre: the polar inertia plus m e² (parallel axes).
        let about_sc = a.polar_inertia() + a.mass * a.offset() * a.offset();
        assert!(rel(c.flap_inertia + c.lag_inertia, about_sc) < 1e-12);
        let diff = a.inertia_difference() + a.mass * a.offset() * a.offset();
        assert!(rel(c.lag_inertia - c.flap_inertia, diff) < 1e-12);
        assert!(rel(c.cg_offset, a.offset()) < 1e-12);
        assert!(c.flap_inertia < c.lag_inertia && lag > c.flap_stiffness);
        ritz_sections.push((x, *c));
    }
    // The taper: mass and every stiffness fall from root to tip.
    for w in st.windows(2) {
        let (a, b) = (&w[0].section, &w[1].section);
        assert!(b.mass < a.mass && b.flap_stiffness < a.flap_stiffness);
        assert!(b.lag_stiffness < a.lag_stiffness && b.torsion_stiffness < a.torsion_stiffness);
    }

    // Second method: Rayleigh–Ritz on the same table, properties linear between stations.
    let len = p.length;
    let interp = move |x: f64| {
        let f = x / len;
        let k = ritz_sections
            .windows(2)
            .position(|w| f <= w[1].0)
            .unwrap_or(ritz_sections.len() - 2);
        let ((x0, a), (x1, b)) = (ritz_sections[k], ritz_sections[k + 1]);
        let t = (f - x0) / (x1 - x0);
        let l = |u: f64, v: f64| u + (v - u) * t;
        Section {
            mass: l(a.mass, b.mass),
            flap_inertia: l(a.flap_inertia, b.flap_inertia),
            edge_inertia: l(a.lag_inertia, b.lag_inertia),
            ei_flap: l(a.flap_stiffness, b.flap_stiffness),
            ei_edge: l(a.lag_stiffness, b.lag_stiffness),
            gj: l(a.torsion_stiffness, b.torsion_stiffness),
            ea: 0.0,
            cg_offset: l(a.cg_offset, b.cg_offset),
            tension_offset: 0.0,
            twist: 0.0,
        }
    };
    let pitch = 0.05;
    let ritz = blade_ritz::solve(
        &Blade {
            length: len,
            hub_radius: p.root_offset,
            omega: p.omega,
            pitch,
            precone: 0.0,
            tip: Default::default(),
            tip_mass_in_tension: false,
            section: &interp,
            breaks: [0.25, 0.5, 0.75].map(|f| f * len).to_vec(),
            fields: Fields::BENDING_TORSION,
        },
        10,
    )
    .unwrap();
    let mut fine = p.clone();
    fine.elements = 80;
    let section = p.section.analyse().unwrap();
    let fe = Modes::solve(
        &fine
            .fe_model(&section, Some(&file), p.omega, pitch)
            .unwrap(),
        10,
    )
    .unwrap();
    for (k, r) in ritz.iter().enumerate().take(8) {
        let f = fe.frequencies[k];
        eprintln!(
            "mode {}: FE {f} Ritz {} rel {:e}",
            k + 1,
            r.frequency,
            rel(f, r.frequency)
        );
        assert!(
            rel(f, r.frequency) < 1e-6,
            "mode {}: FE {f} vs Ritz {}",
            k + 1,
            r.frequency
        );
    }

    // Trend at Ω = 0: tapered above uniform at the root section.
    let root = "span_fraction, chord, airfoil, shell_thickness, layup\n-, m, -, m, -\n\
                0, 0.30, NACA23012, 0.0025, [45/-45/0]s\n1, 0.30, NACA23012, 0.0025, [45/-45/0]s\n";
    let uniform_root = parse("root.csv", root, &p.section).unwrap();
    let first = |f: &BladeFile| {
        let m: FeModel = p.fe_model(&section, Some(f), 0.0, 0.0).unwrap();
        Modes::solve(&m, 6)
            .unwrap()
            .nth(ModeKind::Bending, 1)
            .unwrap()
    };
    let (tapered, uniform) = (first(&file), first(&uniform_root));
    eprintln!("first flap at rest: tapered {tapered} uniform root {uniform}");
    assert!(tapered > uniform, "tapered {tapered} uniform {uniform}");
}

/// Malformed tables: the error names the file, line, column and value.
#[test]
fn malformed_sections_are_named() {
    let s = airfoil_params().section;
    let head = "span_fraction, chord, airfoil, shell_thickness, layup\n-, m, -, m, -\n";
    let good = "0, 0.27, NACA23012, 0.002, [45/-45]s\n";
    let cases: [(&str, &str, &[&str]); 5] = [
        (
            "1, 0.27x, NACA23012, 0.002, [45/-45]s",
            "0.27x",
            &["chord", "0.27x"],
        ),
        (
            "1, -0.27, NACA23012, 0.002, [45/-45]s",
            "-0.27",
            &["blade.chord = -0.27", "station 2"],
        ),
        (
            "1, 0.27, NACA9x12, 0.002, [45/-45]s",
            "NACA9x12",
            &["blade.airfoil", "station 2"],
        ),
        (
            "1, 0.27, NACA23012, 0.002, [45/q]s",
            "[45/q]s",
            &["shell.layup", "q"],
        ),
        (
            "1, 0.27, NACA23012, 0.002, [45/-45]s, 8",
            "8",
            &["extra value '8'"],
        ),
    ];
    for (row, needle, words) in cases {
        let text = format!("{head}{good}{row}\n");
        let e = parse("t.csv", &text, &s).unwrap_err();
        assert_at(&e, "t.csv", 4, col(&text, 4, needle), words);
    }
    // Shell too thick for the airfoil: the thickness cell.
    let text = format!("{head}{good}1, 0.27, NACA23012, 0.05, [45/-45]s\n");
    let e = parse("t.csv", &text, &s).unwrap_err();
    assert_at(
        &e,
        "t.csv",
        4,
        col(&text, 4, "0.05"),
        &["shell.thickness = 0.05"],
    );
    // A unit that is not a length.
    let text = head.replace("-, m, -, m, -", "-, kg, -, m, -") + good;
    let e = parse("t.csv", &text, &s).unwrap_err();
    assert_at(&e, "t.csv", 2, col(&text, 2, "kg"), &["chord", "'kg'"]);
    // Missing column; a station out of order (the table's check, at its span cell).
    let e = parse(
        "t.csv",
        "span_fraction, chord, airfoil, layup\n-, m, -, -\n",
        &s,
    )
    .unwrap_err();
    assert_at(&e, "t.csv", 1, 1, &["missing column 'shell_thickness'"]);
    let text = format!(
        "{head}{good}0.5, 0.27, NACA23012, 0.002, [45/-45]s\n0.2, 0.27, NACA23012, 0.002, [45/-45]s\n"
    );
    let e = parse("t.csv", &text, &s).unwrap_err();
    assert_eq!((e.line, e.column), (5, 1), "{e}");
    // Without the section inputs (blade::load) the table is refused, saying why.
    let e = blade::load(&data("sections/tapered_sections.csv")).unwrap_err();
    assert!(e.message.contains("section inputs"), "{e}");
    // The instance's path: blade.properties names the file in its error.
    let mut p = airfoil_params();
    p.blade_properties = "/nonexistent/sections.csv".into();
    assert!(p.with_blade_file().is_err());
}
