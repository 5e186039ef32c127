//! Forward flight's sub-step control (Lawson's form of the Dormand–Prince 5(4) pair, the
//! sub-step size carried from one communication step to the next) against the same method
//! run at far higher accuracy, through the library's `Model` API: at μ = 0.2 with cyclic
//! (the benchmark's condition, bench/run.py), one blade and four blades with Pitt–Peters
//! inflow, from the paper's initial shape (a transient of every kept mode, the harder case
//! for a step control than the periodic orbit).
//!
//! **The reference** is the run at `solver.tolerance` = 1e-11, four decades below the
//! default: with local errors proportional to the tolerance (the control keeps every
//! accepted estimate within it) its own error is some 1e-4 of the default run's, so the
//! difference measures the default run's global error. That it is converged is checked, not
//! assumed: the run at 1e-10 is within a tenth of the bound below of it.
//!
//! **The bounds.** 4e-7 of the peak in blade 1's root shear and the hub moments: the global
//! error the stepping documented before this control, with step doubling of Lawson's RK4 at
//! the default tolerance (docs/model.md §8; measured there for these runs at 2.3e-7 and
//! 1.7e-7 of the peak, one blade and four). The host's step: a run at 0.25 ms steps against
//! one at 1 ms, both at the default tolerance, sampled at the same 1 ms points, within 1e-6
//! of the peak — each within 4e-7 of the reference, so within 8e-7 of each other, whatever
//! sub-steps each took. And the fixed mode (`solver.substeps`): equal sub-steps, as many as
//! the adaptive runs take and four times more, against the same reference (the fifth order:
//! four times the sub-steps, 4⁵ ≈ 1000 times less error).

use rotorblade::model::{AeroModel, InflowKind, InitState, Input, Inputs, Model, Parameters};

/// The benchmark's forward flight (μ = 43.7 / (44.5 × 4.91) = 0.2, θ_1s = −0.04), `blades`
/// blades (four with Pitt–Peters inflow), from the paper's shape.
fn model(blades: i32, tolerance: f64, substeps: i32) -> Model {
    let mut p = Parameters::default();
    p.flight.model = AeroModel::BladeElement;
    p.flight.blades = blades;
    if blades > 1 {
        p.flight.inflow = InflowKind::PittPeters;
    }
    p.flight.tolerance = tolerance;
    p.flight.substeps = substeps;
    p.init_state = InitState::Paper;
    let mut i = Inputs::default();
    i[Input::HubVelocityX] = 43.7;
    i[Input::CyclicSin] = -0.04;
    Model::new(p, i, 0.0).expect("the model builds")
}

/// The compared outputs: blade 1's root shear and the hub moments (hub frame, the rotor's).
fn sample(m: &Model) -> [f64; 4] {
    let o = m.outputs();
    [o.root_shear, o.hub_moment[0], o.hub_moment[1], o.hub_moment[2]]
}

/// Outputs every 1 ms over `t_end` s, stepped at `dt` (a divisor of 1 ms).
fn run(mut m: Model, dt: f64, t_end: f64) -> Vec<[f64; 4]> {
    let per = (1e-3 / dt).round() as usize;
    let samples = (t_end / 1e-3).round() as usize;
    let mut out = vec![sample(&m)];
    for _ in 0..samples {
        for _ in 0..per {
            m.step(dt).expect("the step");
        }
        out.push(sample(&m));
    }
    out
}

/// The largest difference of each output over the run, relative to its peak in `reference`.
fn errors(a: &[[f64; 4]], reference: &[[f64; 4]]) -> [f64; 4] {
    std::array::from_fn(|k| {
        let peak = reference.iter().fold(0.0f64, |p, s| p.max(s[k].abs()));
        let worst = a
            .iter()
            .zip(reference)
            .fold(0.0f64, |w, (x, r)| w.max((x[k] - r[k]).abs()));
        worst / peak
    })
}

fn check(blades: i32, t_end: f64) {
    let reference = run(model(blades, 1e-11, 0), 1e-3, t_end);
    let default = run(model(blades, 1e-7, 0), 1e-3, t_end);
    let global = errors(&default, &reference);
    println!("blades {blades}: default against 1e-11 {global:.2e}");
    let converged = errors(&run(model(blades, 1e-10, 0), 1e-3, t_end), &reference);
    println!("blades {blades}: 1e-10 against 1e-11 {converged:.2e}");
    let quarter = errors(&run(model(blades, 1e-7, 0), 2.5e-4, t_end), &default);
    println!("blades {blades}: 0.25 ms against 1 ms {quarter:.2e}");
    for k in 0..4 {
        assert!(global[k] <= 4e-7, "blades {blades}, output {k}: {global:e}");
        assert!(converged[k] <= 4e-8, "blades {blades}, output {k}: {converged:e}");
        assert!(quarter[k] <= 1e-6, "blades {blades}, output {k}: {quarter:e}");
    }
    // The fixed mode: as many equal sub-steps as the adaptive runs take at 1 ms (two), and
    // four times as many.
    let two = errors(&run(model(blades, 1e-7, 2), 1e-3, t_end), &reference);
    let eight = errors(&run(model(blades, 1e-7, 8), 1e-3, t_end), &reference);
    println!("blades {blades}: substeps 2 {two:.2e}, 8 {eight:.2e}");
    for k in 0..4 {
        assert!(two[k] <= 4e-7, "blades {blades}, output {k}: {two:e}");
        assert!(eight[k] <= two[k] / 100.0 + 1e-10, "output {k}: {two:e} {eight:e}");
    }
}

/// One blade, uniform inflow, two revolutions.
#[test]
fn one_blade_is_within_the_documented_global_error() {
    check(1, 0.3);
}

/// Four blades with Pitt–Peters inflow (one system of 4 × 10 modes and three inflow
/// states), one revolution.
#[test]
fn four_blades_with_pitt_peters_are_within_the_documented_global_error() {
    check(4, 0.15);
}

/// `solver.substeps` refused out of its range, naming the variable and the value.
#[test]
fn bad_substeps_are_refused_by_name() {
    for bad in [-1, 16385, i32::MAX] {
        let mut p = Parameters::default();
        p.flight.model = AeroModel::BladeElement;
        p.flight.substeps = bad;
        let e = Model::new(p, Inputs::default(), 0.0)
            .expect_err("refused")
            .to_string();
        assert!(
            e.contains(&format!("solver.substeps = {bad}")) && e.contains("0..=16384"),
            "{e}"
        );
    }
}
