//! Step-size independence of the hover stepping with `aero.damping` and a gust (V∞ ≠ 0).
//! The periodic damping V∞ sin ψ·C₁ is stepped by the exponential midpoint rule, not
//! exactly, so each communication step is split into the sub-steps its error estimate needs
//! to meet `solver.tolerance`. Checked against an independent reference: the classical
//! fourth-order Runge–Kutta method on the Model Exchange right-hand side (the modal equations
//! evaluated directly, none of the exponential propagators), at a step far below any the
//! stepping takes.

use crate::model::variables::{MAX_MODES, N_STATES};
use crate::model::{Inputs, Model, Parameters};

/// Interval between the compared points, s, and their number.
const INTERVAL: f64 = 20e-3;
const POINTS: usize = 10;

/// The case: aerodynamic damping on, V∞ = 10 m/s, the collective and V∞ moving along their
/// rates (fmi2SetRealInputDerivatives).
fn case(tolerance: f64) -> (Model, Inputs, Inputs) {
    let mut params = Parameters {
        aero_damping: true,
        ..Parameters::default()
    };
    params.flight.tolerance = tolerance;
    let inputs = Inputs::paper(0.0, 10.0, 0.0);
    let rates = Inputs::paper_rates([0.2, 5.0, 0.0]);
    let mut m = Model::new(params, inputs, 0.0).expect("the damped hover model");
    m.set_input_rates(rates).expect("the rates");
    (m, inputs, rates)
}

fn response(m: &Model) -> &super::Response {
    m.paper_response().expect("the paper response")
}

/// A stepped run: tip θ̇ at every point and the number of sub-steps taken to the last.
struct Run {
    theta_dot: Vec<f64>,
    substeps: usize,
}

/// Steps of `h` to every point.
fn stepped(tolerance: f64, h: f64) -> Run {
    let (mut m, _, _) = case(tolerance);
    let per = (INTERVAL / h).round() as usize;
    let mut run = Run {
        theta_dot: Vec::new(),
        substeps: 0,
    };
    for k in 1..=POINTS * per {
        m.step(h).expect("the step");
        let aero = response(&m).aero.as_ref().expect("aero damping");
        run.substeps += aero.last_substeps();
        if k % per == 0 {
            run.theta_dot.push(m.outputs().tip_theta_dot);
        }
    }
    run
}

/// The reference: tip θ̇ at every point, the largest ‖S x‖∞ over the run (S = diag(ωᵢ, 1),
/// the scaling of the error estimate) and the states at the points.
struct Reference {
    theta_dot: Vec<f64>,
    peak_scaled: f64,
    states: Vec<Vec<f64>>,
}

/// `‖S x‖∞` of blade 1's modal state in the Model Exchange layout.
fn scaled_norm(w: &[f64], x: &[f64]) -> f64 {
    w.iter().enumerate().fold(0.0f64, |a, (i, wi)| {
        a.max((wi * x[i]).abs()).max(x[MAX_MODES + i].abs())
    })
}

/// RK4 on the Model Exchange derivatives, the inputs set at each stage time on their ramps,
/// `per` steps per interval from `x0` at `t0` (the case's own start when `None`). Tip θ̇ at
/// the end of each interval from the model's outputs at the reference state with the same
/// inputs and rates.
fn reference(per: usize, intervals: usize, start: Option<(f64, &[f64])>, h_int: f64) -> Reference {
    let (mut m, inputs, rates) = case(1e-7);
    let w = response(&m).w.clone();
    let (t0, mut x) = match start {
        Some((t, x)) => (t, x.to_vec()),
        None => (0.0, (0..N_STATES).map(|s| m.state_value(s)).collect()),
    };
    let h = h_int / per as f64;
    let rhs = |m: &mut Model, t: f64, x: &[f64], dx: &mut [f64]| {
        m.set_time(t);
        m.set_inputs(inputs.advanced(&rates, t))
            .expect("the inputs");
        m.set_states(x);
        m.state_derivatives(dx);
    };
    let mut k = [(); 4].map(|_| vec![0.0; N_STATES]);
    let mut s = vec![0.0; N_STATES];
    let mut out = Reference {
        theta_dot: Vec::new(),
        peak_scaled: scaled_norm(&w, &x),
        states: Vec::new(),
    };
    for c in 0..intervals {
        for j in 0..per {
            let t = t0 + c as f64 * h_int + j as f64 * h;
            let [k1, k2, k3, k4] = &mut k;
            rhs(&mut m, t, &x, k1);
            for j in 0..N_STATES {
                s[j] = x[j] + 0.5 * h * k1[j];
            }
            rhs(&mut m, t + 0.5 * h, &s, k2);
            for j in 0..N_STATES {
                s[j] = x[j] + 0.5 * h * k2[j];
            }
            rhs(&mut m, t + 0.5 * h, &s, k3);
            for j in 0..N_STATES {
                s[j] = x[j] + h * k3[j];
            }
            rhs(&mut m, t + h, &s, k4);
            for j in 0..N_STATES {
                x[j] += h / 6.0 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]);
            }
            out.peak_scaled = out.peak_scaled.max(scaled_norm(&w, &x));
        }
        let t = t0 + (c + 1) as f64 * h_int;
        m.set_time(t);
        m.set_inputs_and_rates(inputs.advanced(&rates, t), rates)
            .expect("the inputs");
        m.set_states(&x);
        out.theta_dot.push(m.outputs().tip_theta_dot);
        out.states.push(x.clone());
    }
    out
}

/// Largest |a − b| over the points.
fn largest_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |e, (x, y)| e.max((x - y).abs()))
}

/// One 20 ms step, twenty 1 ms steps and a fine reference agree within a bound from the
/// tolerance (they differed by 8 % of the peak tip θ̇ when each host step was one step of
/// the midpoint rule). The bound: each sub-step's local error is at most tol·‖S x‖∞ (the
/// estimate's promise, `the_estimate_bounds_the_local_error`), and the damped blade does not
/// amplify errors beyond the √2 by which an oscillator's rotation can stretch a max-norm, so
/// after N sub-steps the scaled state is off by at most √2·N·tol·max‖S x‖∞ and tip θ̇ =
/// Σᵢ φ_θᵢ(l) q̇ᵢ + (the residual, the same in every run) by at most Σᵢ |φ_θᵢ(l)| times
/// that. The reference's own error (RK4 at 5 µs, fourth order) is below 1e-8 of the peak:
/// the same run at 10 µs. And the rule converges as its order says: the local error is
/// O(hₛ³), so the sub-step goes as tol^(1/3) and the difference, O(hₛ²), as tol^(2/3): a
/// thousand times smaller tolerance makes it about a hundred times smaller (at least ten
/// asked).
#[test]
fn a_long_step_lands_where_short_steps_and_the_reference_do() {
    let r = reference(4000, POINTS, None, INTERVAL);
    let coarse = reference(2000, POINTS, None, INTERVAL);
    let peak = r.theta_dot.iter().fold(0.0f64, |p, v| p.max(v.abs()));
    let ref_err = largest_difference(&coarse.theta_dot, &r.theta_dot);
    assert!(ref_err < 1e-8 * peak, "the reference moved by {ref_err:e}");
    let (m, _, _) = case(1e-7);
    let gain: f64 = response(&m)
        .mode_out
        .iter()
        .map(|f| f.tip_theta.abs())
        .sum();
    let mut diffs = Vec::new();
    for tol in [1e-7, 1e-10] {
        let mut runs = Vec::new();
        for h in [20e-3, 1e-3] {
            let run = stepped(tol, h);
            let bound = std::f64::consts::SQRT_2 * run.substeps as f64 * tol * r.peak_scaled * gain
                + ref_err;
            let diff = largest_difference(&run.theta_dot, &r.theta_dot);
            println!(
                "tol = {tol:e}, h = {h:e} s: {} sub-steps, |Δθ̇| = {:.3e} of the peak \
                 (bound {:.3e})",
                run.substeps,
                diff / peak,
                bound / peak
            );
            assert!(
                diff <= bound,
                "tol = {tol:e}, h = {h:e}: {diff:e} > {bound:e}"
            );
            diffs.push(diff);
            runs.push((run, bound));
        }
        let between = largest_difference(&runs[0].0.theta_dot, &runs[1].0.theta_dot);
        assert!(between <= runs[0].1 + runs[1].1, "{between:e}");
    }
    for k in 0..2 {
        assert!(
            diffs[2 + k] <= diffs[k] / 10.0,
            "the tolerance does not govern the error: {:e} → {:e}",
            diffs[k],
            diffs[2 + k]
        );
    }
}

/// The error estimate bounds a sub-step's actual local error: one step of the rule from a
/// state of the reference run against RK4 from the same state, |Δ(S x)|∞ ≤ estimate·‖S x‖∞,
/// over a range of sub-steps and several starting times (phases).
#[test]
fn the_estimate_bounds_the_local_error() {
    let r = reference(400, 5, None, INTERVAL / 4.0);
    for (start, x0) in r.states.iter().enumerate() {
        let t0 = (start + 1) as f64 * INTERVAL / 4.0;
        for h in [2e-4, 1e-3, 4e-3] {
            // A loose tolerance: one sub-step, the rule's own step.
            let (mut m, inputs, rates) = case(1e-2);
            m.set_time(t0);
            m.set_inputs_and_rates(inputs.advanced(&rates, t0), rates)
                .expect("the inputs");
            m.set_states(x0);
            m.step(h).expect("the step");
            let resp = response(&m);
            let aero = resp.aero.as_ref().expect("aero damping");
            assert_eq!(aero.last_substeps(), 1);
            let v = resp.inputs.v_inf.abs();
            let est = aero.error_estimate(h, v, &resp.w, resp.damping, resp.omega);
            let x1: Vec<f64> = (0..N_STATES).map(|s| m.state_value(s)).collect();
            let fine = reference(2000, 1, Some((t0, x0)), h);
            let xr = &fine.states[0];
            let diff: Vec<f64> = x1.iter().zip(xr).map(|(a, b)| a - b).collect();
            let err = scaled_norm(&resp.w, &diff);
            let size = scaled_norm(&resp.w, x0);
            println!(
                "t0 = {t0:e}, h = {h:e}: error {:.3e}, estimate {est:.3e} (relative)",
                err / size
            );
            assert!(
                err <= est * size,
                "t0 = {t0}, h = {h}: {err:e} > {est:e}·{size:e}"
            );
        }
    }
}

/// A step that would need more than the most sub-steps is refused with an error naming the
/// step, the gust and `solver.tolerance`, in short numbers, and nothing moves: the model
/// steps on at a shorter step afterwards.
#[test]
fn a_step_past_the_most_sub_steps_is_refused() {
    let mut params = Parameters {
        aero_damping: true,
        ..Parameters::default()
    };
    params.flight.tolerance = 1e-7;
    let mut m = Model::new(params, Inputs::paper(0.0, 300.0, 0.0), 0.0).expect("the model");
    let before: Vec<f64> = (0..N_STATES).map(|s| m.state_value(s)).collect();
    let e = m.step(1.0).expect_err("too many sub-steps").to_string();
    println!("{e}");
    for part in [
        "aero.damping",
        "over 1 s",
        "300 m/s",
        "solver.tolerance = 1e-7",
    ] {
        assert!(e.contains(part), "{part:?} in {e}");
    }
    assert_eq!(m.time(), 0.0);
    let after: Vec<f64> = (0..N_STATES).map(|s| m.state_value(s)).collect();
    assert_eq!(before, after);
    m.step(1e-3).expect("a shorter step");
    assert!(m.outputs().tip_theta_dot.is_finite());
}
