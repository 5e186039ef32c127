//! The Rayleigh–Ritz blade solver of `tests/common/blade_ritz.rs` (the second method for the
//! finite-element beam, solving the functional of `docs/structure-formulation.md`) checked
//! against closed forms and published tables, and, `#[ignore]`d, against BModes' published
//! results for its certification blades (`cargo test --release --test blade_reference --
//! --ignored --nocapture`).

mod common;

use std::f64::consts::{PI, TAU};
use std::path::Path;

use common::blade_ritz::{Blade, Field, Fields, Section, TipMass, solve};
use common::bmodes_files::{Case, TipReading, bmodes_case};

/// Roots β_n L of 1 + cos βL cosh βL = 0 (the clamped–free beam).
const BETA_L: [f64; 3] = [
    1.875_104_068_711_961,
    4.694_091_132_974_175,
    7.854_757_438_237_613,
];

fn uniform(m: f64, ei_flap: f64, ei_edge: f64, gj: f64, inertia: f64) -> Section {
    Section {
        mass: m,
        flap_inertia: inertia / 2.0,
        edge_inertia: inertia / 2.0,
        ei_flap,
        ei_edge,
        gj,
        ea: 1e12,
        ..Section::default()
    }
}

fn blade<'a>(
    length: f64,
    omega: f64,
    section: &'a dyn Fn(f64) -> Section,
    fields: Fields,
) -> Blade<'a> {
    Blade {
        length,
        hub_radius: 0.0,
        omega,
        pitch: 0.0,
        precone: 0.0,
        tip: TipMass::default(),
        tip_mass_in_tension: false,
        section,
        breaks: Vec::new(),
        fields,
    }
}

fn of_kind(modes: &[common::blade_ritz::Mode], field: Field) -> Vec<f64> {
    modes
        .iter()
        .filter(|m| m.field() == field)
        .map(|m| m.frequency)
        .collect()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn uniform_cantilever_bending_matches_the_exact_roots() {
    let (l, m, ei) = (2.5, 3.0, 7.0e4);
    let sec = move |_x: f64| uniform(m, ei, 4.0 * ei, 1.0, 1e-3);
    let modes = solve(&blade(l, 0.0, &sec, Fields::BENDING_TORSION), 16).unwrap();
    let flap = of_kind(&modes, Field::Flap);
    let lag = of_kind(&modes, Field::Lag);
    for (n, bl) in BETA_L.iter().enumerate() {
        let exact = bl * bl / (l * l) * (ei / m).sqrt() / TAU;
        assert!(
            rel(flap[n], exact) < 1e-9,
            "flap {n}: {} vs {exact}",
            flap[n]
        );
        assert!(
            rel(lag[n], 2.0 * exact) < 1e-9,
            "lag {n}: {} vs {}",
            lag[n],
            2.0 * exact
        );
    }
}

#[test]
fn uniform_torsion_and_axial_match_the_exact_roots_with_and_without_the_propeller_moment() {
    let (l, gj, ea, m) = (4.0, 2.0e4, 3.0e7, 5.0);
    let (i_f, i_e) = (0.01, 0.05);
    let sec = move |_x: f64| Section {
        mass: m,
        flap_inertia: i_f,
        edge_inertia: i_e,
        ei_flap: 1e9,
        ei_edge: 1e9,
        gj,
        ea,
        ..Section::default()
    };
    let torsion_only = Fields {
        flap: false,
        lag: false,
        torsion: true,
        axial: true,
    };
    for (omega, pitch) in [(0.0, 0.0), (30.0, 0.0), (30.0, 0.4)] {
        let mut b = blade(l, omega, &sec, torsion_only);
        b.pitch = pitch;
        let modes = solve(&b, 14).unwrap();
        let tor = of_kind(&modes, Field::Torsion);
        let axial = of_kind(&modes, Field::Axial);
        for n in 0..3 {
            let k = (2 * n + 1) as f64 * PI / (2.0 * l);
            // The propeller moment Ω²(I_e − I_f) cos 2θ is a uniform spring on φ.
            let w2 = k * k * gj / (i_f + i_e)
                + omega * omega * (i_e - i_f) * (2.0 * pitch).cos() / (i_f + i_e);
            assert!(
                rel(tor[n], w2.sqrt() / TAU) < 1e-10,
                "Ω {omega}, θ {pitch}, torsion {n}"
            );
            assert!(
                rel(axial[n], k * (ea / m).sqrt() / TAU) < 1e-10,
                "axial {n}"
            );
        }
    }
}

/// Wright, Smith, Thresher & Wang (1982), *Vibration modes of centrifugally stiffened beams*,
/// J. Appl. Mech. 49, 197–202, Table 1 (also Hodges & Rutkowski 1981, AIAA J. 19, 1459–1466):
/// uniform cantilever, r0 = 0, ω̄ = ω √(mL⁴/EI) against λ = Ω √(mL⁴/EI); first two modes.
const WRIGHT: [(f64, f64, f64); 4] = [
    (1.0, 3.6817, 22.1810),
    (2.0, 4.1373, 22.6149),
    (10.0, 11.2023, 33.6404),
    (12.0, 13.1702, 37.6031),
];

#[test]
fn rotating_uniform_cantilever_matches_wright_et_al_1982() {
    let (l, m, ei) = (1.0, 1.0, 1.0);
    let sec = move |_x: f64| uniform(m, ei, ei, 1.0, 1e-3);
    for (lambda, w1, w2) in WRIGHT {
        let modes = solve(&blade(l, lambda, &sec, Fields::FLAP), 18).unwrap();
        let flap = of_kind(&modes, Field::Flap);
        let got = [flap[0] * TAU, flap[1] * TAU];
        println!(
            "λ = {lambda:4}: Wright {w1} {w2}, Ritz {:.5} {:.5}",
            got[0], got[1]
        );
        assert!(
            (got[0] - w1).abs() < 6e-5 && (got[1] - w2).abs() < 6e-5,
            "λ = {lambda}: {got:?}"
        );
    }
}

#[test]
fn lag_obeys_omega_lag_squared_equals_omega_flap_squared_minus_omega_squared() {
    // Equal stiffness, zero pitch: the lag equation is the flap equation with −Ω² m v added.
    let (l, m, ei) = (5.0, 8.0, 3.0e5);
    let sec = move |x: f64| {
        uniform(
            m * (1.0 - 0.3 * x / l),
            ei * (1.0 - 0.5 * x / l),
            ei * (1.0 - 0.5 * x / l),
            1.0,
            1e-3,
        )
    };
    for (omega, r0) in [(20.0, 0.0), (40.0, 1.0)] {
        let mut b = blade(l, omega, &sec, Fields::BENDING_TORSION);
        b.hub_radius = r0;
        let modes = solve(&b, 18).unwrap();
        let flap = of_kind(&modes, Field::Flap);
        let lag = of_kind(&modes, Field::Lag);
        for n in 0..3 {
            let predicted = ((flap[n] * TAU).powi(2) - omega * omega).sqrt() / TAU;
            assert!(
                rel(lag[n], predicted) < 1e-9,
                "Ω {omega}, r0 {r0}, mode {n}: {} vs {predicted}",
                lag[n]
            );
        }
    }
}

/// Clamped–free beam with a tip mass M: 1 + cos β cosh β + μ β (cos β sinh β − sin β cosh β) = 0,
/// μ = M/(mL) (Blevins, *Formulas for Natural Frequency and Mode Shape*, 1979, Table 8-1).
fn tip_mass_root(mu: f64) -> f64 {
    let f = |b: f64| 1.0 + b.cos() * b.cosh() + mu * b * (b.cos() * b.sinh() - b.sin() * b.cosh());
    let (mut a, mut b) = (0.1, 1.875_104_068_711_961);
    assert!(f(a) * f(b) < 0.0);
    for _ in 0..200 {
        let c = 0.5 * (a + b);
        if f(a) * f(c) <= 0.0 { b = c } else { a = c }
    }
    0.5 * (a + b)
}

#[test]
fn tip_mass_matches_the_frequency_equation() {
    let (l, m, ei) = (3.0, 2.0, 5.0e4);
    let sec = move |_x: f64| uniform(m, ei, ei, 1.0, 1e-3);
    for mu in [0.2, 1.0, 4.0] {
        let mut b = blade(l, 0.0, &sec, Fields::FLAP);
        b.tip = TipMass {
            mass: mu * m * l,
            ..TipMass::default()
        };
        let f = solve(&b, 16).unwrap()[0].frequency;
        let bl = tip_mass_root(mu);
        let exact = bl * bl / (l * l) * (ei / m).sqrt() / TAU;
        assert!(rel(f, exact) < 1e-8, "μ {mu}: {f} vs {exact}");
    }
}

#[test]
fn frequencies_fall_monotonically_and_converge_with_the_degree() {
    // Rayleigh–Ritz on nested spaces: every frequency is an upper bound that can only fall.
    let case = Case::load(Path::new(
        "tests/data/blades/certtest01_nonunif_blade/Test01_nonunif_blade.bmi",
    ))
    .unwrap();
    let sec = |x: f64| case.exact_section(x);
    let b = case.blade(&sec, false, TipReading::AsWritten, Fields::ALL);
    let runs: Vec<Vec<f64>> = [6, 8, 10, 12]
        .iter()
        .map(|&p| {
            solve(&b, p)
                .unwrap()
                .iter()
                .take(10)
                .map(|m| m.frequency)
                .collect()
        })
        .collect();
    for w in runs.windows(2) {
        for (hi, lo) in w[0].iter().zip(&w[1]) {
            assert!(lo <= &(hi * (1.0 + 1e-12)), "{lo} > {hi}");
        }
    }
    for (a, b) in runs[2].iter().zip(&runs[3]) {
        assert!(rel(*a, *b) < 1e-6, "degree 10 vs 12: {a} {b}");
    }
}

#[test]
fn precone_scales_the_tension_and_softens_flap_by_omega_squared_sin_squared() {
    // The precone terms (not BModes'): the blade coned at its root has the tension
    // Ω² cos βp ∫ m (r0 + ξ cos βp) = (Ω cos βp)² ∫ m (r0/cos βp + ξ), that of a flat blade at
    // Ω cos βp on a hub of radius r0/cos βp, and the softening −½Ω² sin²βp ∫ m w², so in flap
    // alone ω²(Ω, βp; r0) = ω²(Ω cos βp, 0; r0/cos βp) − Ω² sin²βp for any mass and stiffness
    // distribution.
    let (l, m, ei) = (6.0, 4.0, 2.0e5);
    let sec = move |x: f64| {
        uniform(
            m * (1.0 - 0.4 * x / l),
            ei * (1.0 - 0.6 * x / l),
            ei,
            1.0,
            1e-3,
        )
    };
    let (omega, beta) = (12.0, 0.2);
    let mut coned = blade(l, omega, &sec, Fields::FLAP);
    coned.hub_radius = 0.5;
    coned.precone = beta;
    let mut flat = blade(l, omega * beta.cos(), &sec, Fields::FLAP);
    flat.hub_radius = 0.5 / beta.cos();
    let (a, b) = (solve(&coned, 14).unwrap(), solve(&flat, 14).unwrap());
    for n in 0..4 {
        let predicted =
            ((b[n].frequency * TAU).powi(2) - (omega * beta.sin()).powi(2)).sqrt() / TAU;
        assert!(
            rel(a[n].frequency, predicted) < 1e-9,
            "mode {n}: {} vs {predicted}",
            a[n].frequency
        );
    }
}

#[test]
fn pitch_turns_the_principal_bending_axes() {
    // A uniform beam bends in its principal planes whatever the pitch: at rest the frequencies
    // are those of EI_f and EI_e alone; at θ = 90° and rotating, the out-of-plane field w takes
    // EI_e and the in-plane v takes EI_f with the lag softening: ω_v² = ω(EI_f)² − Ω².
    let (l, m, ei_f, ei_e) = (2.0, 1.5, 2.0e4, 9.0e4);
    let sec = move |_x: f64| uniform(m, ei_f, ei_e, 1.0, 1e-3);
    let flap_only = |ei: f64, omega: f64| {
        let s = move |_x: f64| uniform(m, ei, ei, 1.0, 1e-3);
        of_kind(
            &solve(&blade(l, omega, &s, Fields::FLAP), 16).unwrap(),
            Field::Flap,
        )
    };
    let mut b = blade(l, 0.0, &sec, Fields::BENDING_TORSION);
    b.pitch = 0.6;
    let mut got: Vec<f64> = solve(&b, 16)
        .unwrap()
        .iter()
        .filter(|m| m.field() != Field::Torsion)
        .map(|m| m.frequency)
        .collect();
    got.truncate(4);
    let mut want = [flap_only(ei_f, 0.0), flap_only(ei_e, 0.0)].concat();
    want.sort_by(|a, b| a.partial_cmp(b).unwrap());
    for (g, w) in got.iter().zip(&want) {
        assert!(rel(*g, *w) < 1e-9, "θ = 0.6 at rest: {got:?} vs {want:?}");
    }
    let omega = 25.0;
    let mut b = blade(l, omega, &sec, Fields::BENDING_TORSION);
    b.pitch = std::f64::consts::FRAC_PI_2;
    let modes = solve(&b, 16).unwrap();
    let (w, v) = (of_kind(&modes, Field::Flap), of_kind(&modes, Field::Lag));
    let (we, wf) = (flap_only(ei_e, omega), flap_only(ei_f, omega));
    for n in 0..3 {
        assert!(rel(w[n], we[n]) < 1e-9, "θ = 90°, flap {n}");
        let lag = ((wf[n] * TAU).powi(2) - omega * omega).sqrt() / TAU;
        assert!(rel(v[n], lag) < 1e-9, "θ = 90°, lag {n}: {} vs {lag}", v[n]);
    }
}

#[test]
fn certification_blades_with_bmodes_properties_land_on_bmodes_published_frequencies() {
    // BModes' 12 cubic elements sit above the converged solution of the same functional (an
    // FE solution is an upper bound), by up to 0.3 % at the 10th mode; the published mode shapes
    // are clearly flap, lag, flap, lag, flap, torsion for modes 1-6 and torsion for mode 9.
    let kinds = [
        Field::Flap,
        Field::Lag,
        Field::Flap,
        Field::Lag,
        Field::Flap,
        Field::Torsion,
    ];
    for (file, published) in [
        ("Test01_nonunif_blade.bmi", &BMODES_TEST01),
        ("Test02_blade_with_tip_mass.bmi", &BMODES_TEST02),
    ] {
        let case = Case::load(&bmodes_case(file)).unwrap();
        let mid = |x: f64| case.midpoint_section(x);
        let modes = solve(
            &case.blade(&mid, true, TipReading::BModesV3, Fields::ALL),
            8,
        )
        .unwrap();
        for (i, p) in published.iter().enumerate() {
            let d = modes[i].frequency / p - 1.0;
            assert!(
                (-3.5e-3..1e-4).contains(&d),
                "{file} mode {}: {} vs {p} ({:+.3} %)",
                i + 1,
                modes[i].frequency,
                100.0 * d
            );
        }
        for (i, k) in kinds.iter().enumerate() {
            assert_eq!(modes[i].field(), *k, "{file} mode {}", i + 1);
        }
        assert_eq!(modes[8].field(), Field::Torsion, "{file} mode 9");
    }
}

/// BModes v3.00.00's published frequencies (Hz), `CertTest/TestFiles/*.out` (table and
/// provenance in `docs/structure-formulation.md`).
const BMODES_TEST01: [f64; 10] = [
    1.7517, 1.9444, 4.1912, 6.3492, 8.2913, 10.250, 14.021, 14.536, 18.855, 21.607,
];
const BMODES_TEST02: [f64; 10] = [
    1.6266, 1.8294, 3.6155, 5.6497, 7.3368, 9.9827, 12.582, 13.006, 16.942, 20.195,
];

fn compare(file: &str, published: &[f64; 10]) {
    let case = Case::load(&bmodes_case(file)).unwrap();
    let mid = |x: f64| case.midpoint_section(x);
    let exact = |x: f64| case.exact_section(x);
    let runs = [
        (
            "midpoint, BModes v3 tip",
            solve(
                &case.blade(&mid, true, TipReading::BModesV3, Fields::ALL),
                12,
            )
            .unwrap(),
        ),
        (
            "midpoint, tip as written",
            solve(
                &case.blade(&mid, true, TipReading::AsWritten, Fields::ALL),
                12,
            )
            .unwrap(),
        ),
        (
            "midpoint, no axial",
            solve(
                &case.blade(&mid, true, TipReading::BModesV3, Fields::BENDING_TORSION),
                12,
            )
            .unwrap(),
        ),
        (
            "exact, tip as written",
            solve(
                &case.blade(&exact, false, TipReading::AsWritten, Fields::ALL),
                14,
            )
            .unwrap(),
        ),
    ];
    println!("{file}");
    print!("{:>4} {:>9}", "mode", "BModes");
    for (name, _) in &runs {
        print!(" | {name:>26}");
    }
    println!();
    for (i, p) in published.iter().enumerate() {
        print!("{:>4} {:>9.4}", i + 1, p);
        for (_, modes) in &runs {
            let m = &modes[i];
            let kind = match m.field() {
                Field::Flap => "flap",
                Field::Lag => "lag",
                Field::Torsion => "tors",
                Field::Axial => "axial",
            };
            print!(
                " | {:>9.4} {:>+8.3}% {:>5} {:>2.0}",
                m.frequency,
                100.0 * (m.frequency / p - 1.0),
                kind,
                100.0 * m.shares.iter().cloned().fold(0.0, f64::max)
            );
        }
        println!();
    }
}

#[test]
#[ignore = "prints the comparison with BModes' published results (run with --ignored --nocapture)"]
fn certification_blades_against_bmodes_published_results() {
    compare("Test01_nonunif_blade.bmi", &BMODES_TEST01);
    compare("Test02_blade_with_tip_mass.bmi", &BMODES_TEST02);
}
