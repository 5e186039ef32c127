//! The first torsion frequency of the NREL 5 MW blade (our CSV of OpenFAST's BeamDyn
//! properties) at rest, against a second method written here: the table has no
//! centre-of-mass or tension-centre offsets, so at rest torsion decouples from bending
//! (docs/structure-formulation.md, "The functional": every flap–torsion term carries e_g or
//! e_T, or Ω²), and the first torsion mode is the lowest root of
//! (GJ θ′)′ + ω² (I_f + I_e) θ = 0, θ(0) = 0, GJ θ′(l) = 0,
//! with GJ and the inertias linear in the span between the table's stations. Solved by
//! shooting: RK4 on (θ, GJ θ′) with 64 steps per station interval (its error, O(h⁴), checked
//! by halving), the root in ω bracketed and bisected. The CSV is parsed here, not by the
//! model's reader.

use rotorblade::fmi::campbell::{NREL5MW_CSV, nrel5mw_parameters, sweep};
use rotorblade::structure::fem::ModeKind;
use std::f64::consts::TAU;

/// (span fraction, GJ, I_f + I_e) per station of the CSV.
fn torsion_table() -> Vec<(f64, f64, f64)> {
    let text = std::fs::read_to_string(NREL5MW_CSV).expect("the CSV");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().unwrap().split(',').map(str::trim).collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (s, gj, fi, li) = (
        col("span_fraction"),
        col("torsion_stiffness"),
        col("flap_inertia"),
        col("lag_inertia"),
    );
    lines.next(); // units
    lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap()).collect();
            (v[s], v[gj], v[fi] + v[li])
        })
        .collect()
}

/// GJ θ′ at the tip for θ(0) = 0, GJ θ′(0) = 1 at ω, by RK4 with `per` steps per interval.
fn tip_torque(table: &[(f64, f64, f64)], length: f64, omega: f64, per: usize) -> f64 {
    let (mut theta, mut tau) = (0.0, 1.0);
    for w in table.windows(2) {
        let ((s0, g0, i0), (s1, g1, i1)) = (w[0], w[1]);
        let dx = (s1 - s0) * length;
        if dx <= 0.0 {
            continue;
        }
        let at = |x: f64| {
            let f = x / dx;
            (g0 + f * (g1 - g0), i0 + f * (i1 - i0))
        };
        let rhs = |x: f64, th: f64, ta: f64| {
            let (g, i) = at(x);
            (ta / g, -omega * omega * i * th)
        };
        let h = dx / per as f64;
        for k in 0..per {
            let x = k as f64 * h;
            let k1 = rhs(x, theta, tau);
            let k2 = rhs(x + h / 2.0, theta + h / 2.0 * k1.0, tau + h / 2.0 * k1.1);
            let k3 = rhs(x + h / 2.0, theta + h / 2.0 * k2.0, tau + h / 2.0 * k2.1);
            let k4 = rhs(x + h, theta + h * k3.0, tau + h * k3.1);
            theta += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            tau += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        }
    }
    tau
}

/// The lowest ω (rad/s) with a free tip: the first sign change of the tip torque on a scan
/// from 0.5 Hz, bisected to rounding.
fn first_torsion(table: &[(f64, f64, f64)], length: f64, per: usize) -> f64 {
    let f = |w: f64| tip_torque(table, length, w, per);
    let (mut a, mut b) = (TAU * 0.5, TAU * 0.5);
    while f(a).signum() == f(b).signum() {
        a = b;
        b += TAU * 0.05;
        assert!(b < TAU * 20.0, "no torsion root below 20 Hz");
    }
    for _ in 0..80 {
        let m = 0.5 * (a + b);
        if f(a).signum() == f(m).signum() {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

#[test]
fn first_torsion_frequency_at_rest_is_the_uncoupled_shaft() {
    let table = torsion_table();
    let p = nrel5mw_parameters();
    let reference = first_torsion(&table, p.length, 64) / TAU;
    let coarse = first_torsion(&table, p.length, 32) / TAU;
    // RK4's O(h⁴): the error of the 64-step answer is about (coarse − reference)/15.
    let own = (coarse - reference).abs() / 15.0;
    let model = |elements: i32| {
        let q = rotorblade::model::Parameters {
            elements,
            ..p.clone()
        };
        let pts = sweep(&q, 0.0, 1, 12).expect("modes");
        pts[0]
            .modes
            .iter()
            .find(|m| m.1 == ModeKind::Torsion)
            .expect("a torsion mode")
            .0
    };
    let (fe, fine) = (model(p.elements), model(2 * p.elements));
    // The model's mesh error, by its own refinement: conforming elements converge from above,
    // the error at least halving when the mesh is halved (order ≥ 1; measured: it falls to a
    // third), so |f(n) − f| ≤ 2 |f(n) − f(2n)|.
    let mesh = (fe - fine).abs();
    println!(
        "first torsion at rest: shooting {reference:.6} Hz (own error {own:.1e}), model {fe:.6} Hz \
         ({} elements; {fine:.6} with {}), {:+.2e} relative",
        p.elements,
        2 * p.elements,
        fe / reference - 1.0
    );
    assert!(own < 1e-7 * reference, "{own}");
    assert!(fine >= reference * (1.0 - 1e-9), "{fine} below {reference}");
    assert!(
        (fe - reference).abs() <= 2.0 * mesh + 1e-7 * reference,
        "{fe} vs {reference} (mesh {mesh})"
    );
}
