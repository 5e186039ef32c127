//! The modal forced response against independent references: direct Newmark integration of
//! the full finite-element system, the static solution K⁻¹F, the initial shape of Eqs. 30–31,
//! the beam's internal root moments, and step-size independence.

use nalgebra::{DMatrix, DVector};
use rotorblade::model::{Input, Inputs, Model, Parameters};
use rotorblade::structure::fem::FeModel;

/// The blade-element load at time t as the full-system load vector, from Eq. 21 directly.
fn load_vector(m: &Model, t: f64) -> DVector<f64> {
    let p = m.params();
    let be = p.blade_element();
    let inputs = m.inputs();
    let v = inputs[Input::VInf] * (p.omega * t + p.azimuth).sin();
    let up = m.derived().inflow_hover + inputs[Input::InflowDelta];
    let alpha = m.base_pitch() + inputs[Input::Collective];
    let force = be.lift_polynomial(alpha, up, p.omega, v);
    let torque = force.map(|c| c * p.moment_arm);
    m.fe().load_vector(&force, &torque)
}

fn initial_shape(m: &Model) -> DVector<f64> {
    let p = m.params();
    let (ws, ts) = (p.w_slope, p.theta_slope);
    m.fe().nodal_vector(|x| (ws * x, ws), |x| ts * x)
}

fn tip(fe: &FeModel, u: &DVector<f64>) -> (f64, f64) {
    let (w, _, th) = fe.interpolate(u, fe.config.length);
    (w, th)
}

/// Newmark average acceleration (trapezoidal, unconditionally stable, second order) of
/// M ü + K u = f(t) on the full system, from u₀ at rest; tip (w, θ) at every `every` steps.
fn newmark(m: &Model, dt: f64, steps: usize, every: usize) -> Vec<(f64, f64)> {
    let fe = m.fe();
    let (mm, kk) = (&fe.mass, &fe.stiffness);
    let a0 = 4.0 / (dt * dt);
    let keff: DMatrix<f64> = kk + mm * a0;
    let chol = keff.cholesky().expect("K + 4M/dt² is positive definite");
    let mut u = initial_shape(m);
    let mut v = DVector::zeros(u.len());
    let f0 = load_vector(m, 0.0);
    let mut a = mm.clone().cholesky().unwrap().solve(&(f0 - kk * &u));
    let mut out = vec![tip(fe, &u)];
    for n in 1..=steps {
        let t = n as f64 * dt;
        let rhs = load_vector(m, t) + mm * (&u * a0 + &v * (4.0 / dt) + &a);
        let u_new = chol.solve(&rhs);
        let a_new = (&u_new - &u) * a0 - &v * (4.0 / dt) - &a;
        v += (&a + &a_new) * (dt / 2.0);
        u = u_new;
        a = a_new;
        if n % every == 0 {
            out.push(tip(fe, &u));
        }
    }
    out
}

fn run(
    params: Parameters,
    inputs: Inputs,
    dt: f64,
    steps: usize,
) -> Vec<rotorblade::model::Outputs> {
    let mut m = Model::new(params, inputs, 0.0).unwrap();
    let mut out = vec![m.outputs()];
    for _ in 0..steps {
        m.step(dt).unwrap();
        out.push(m.outputs());
    }
    out
}

/// The modal response (with its quasi-static residual) follows the full system integrated
/// directly, and more closely as `solver.modes` grows. Tolerance: the truncated modes' own
/// free vibration from the initial shape, which the modal model leaves out.
#[test]
fn modal_response_matches_full_system_newmark() {
    let params = Parameters {
        elements: 20,
        ..Parameters::default()
    };
    let m = Model::new(params.clone(), Inputs::default(), 0.0).unwrap();
    let (dt, steps, every) = (2e-5, 15_000, 50); // 0.3 s, output every 1 ms
    let reference = newmark(&m, dt, steps, every);
    let amplitude = reference.iter().map(|r| r.0.abs()).fold(0.0, f64::max);
    let twist_amp = reference.iter().map(|r| r.1.abs()).fold(0.0, f64::max);
    let mut errors = Vec::new();
    for modes in [4, 8, 16] {
        let p = Parameters {
            modes,
            ..params.clone()
        };
        let modal = run(p, Inputs::default(), 1e-3, steps / every);
        let ew = modal
            .iter()
            .zip(&reference)
            .map(|(o, r)| (o.tip_w - r.0).abs())
            .fold(0.0, f64::max)
            / amplitude;
        let et = modal
            .iter()
            .zip(&reference)
            .map(|(o, r)| (o.tip_theta - r.1).abs())
            .fold(0.0, f64::max)
            / twist_amp;
        println!(
            "modes {modes}: max tip w error {ew:.2e}, tip theta error {et:.2e} (relative to peak)"
        );
        errors.push((ew, et));
    }
    assert!(errors[2].0 < 5e-3, "{errors:?}");
    assert!(errors[2].1 < 3e-2, "{errors:?}");
    assert!(
        errors[2].0 < errors[0].0 && errors[2].1 < errors[0].1,
        "{errors:?}"
    );
}

/// Over a long run the mean tip deflection is the static deflection K⁻¹F̄ of the full system
/// under the mean load, and the mean root shear is the mean total lift (Eq. 25's target).
#[test]
fn long_run_mean_is_the_static_deflection() {
    let params = Parameters::default();
    let m = Model::new(params.clone(), Inputs::default(), 0.0).unwrap();
    // Mean load over a revolution: average the load vector over one period (exact by a
    // fine trapezoid rule of a trigonometric polynomial).
    let period = 2.0 * std::f64::consts::PI / params.omega;
    let n = 64;
    let mut fbar = DVector::zeros(m.fe().n_dofs());
    for j in 0..n {
        fbar += load_vector(&m, period * j as f64 / n as f64) / n as f64;
    }
    let ustat = m.fe().stiffness.clone().cholesky().unwrap().solve(&fbar);
    let (w_static, th_static) = tip(m.fe(), &ustat);
    let dt = 1e-3;
    let out = run(params.clone(), Inputs::default(), dt, 40_000);
    let mean = |f: &dyn Fn(&rotorblade::model::Outputs) -> f64| {
        out[1..].iter().map(f).sum::<f64>() / (out.len() - 1) as f64
    };
    let w_mean = mean(&|o| o.tip_w);
    let th_mean = mean(&|o| o.tip_theta);
    println!(
        "tip w: mean {w_mean:.6}, static {w_static:.6}; tip theta: mean {th_mean:.6}, static {th_static:.6}"
    );
    assert!((w_mean / w_static - 1.0).abs() < 5e-3);
    assert!((th_mean / th_static - 1.0).abs() < 2e-2);
    let shear = mean(&|o| o.root_shear);
    let lift = mean(&|o| o.aero_lift);
    assert!((shear / lift - 1.0).abs() < 5e-3, "{shear} vs {lift}");
    assert!(
        (lift / params.lift_target - 1.0).abs() < 1e-3,
        "{lift} vs {}",
        params.lift_target
    );
}

/// At t = 0 the tip shows the initial shape of Eqs. 30–31 up to the truncation error, which
/// the test computes: u(0) = ΦΦᵀMu₀ + (K⁻¹ − ΦΩ⁻²Φᵀ) f(0).
#[test]
fn initial_tip_values_are_eqs_30_31_within_truncation() {
    let params = Parameters::default();
    let m = Model::new(params.clone(), Inputs::default(), 0.0).unwrap();
    let fe = m.fe();
    let modes = m.modes();
    let n = params.modes as usize;
    let phi = modes.shapes.columns(0, n);
    let u0 = initial_shape(&m);
    let f0 = load_vector(&m, 0.0);
    let projected = phi * (phi.transpose() * (&fe.mass * &u0));
    let mut residual = fe.stiffness.clone().cholesky().unwrap().solve(&f0);
    for i in 0..n {
        residual -= phi.column(i) * (phi.column(i).dot(&f0) / modes.eigenvalues[i]);
    }
    let expect = tip(fe, &(projected + residual));
    let o = m.outputs();
    assert!(
        (o.tip_w - expect.0).abs() < 1e-12,
        "{} {}",
        o.tip_w,
        expect.0
    );
    assert!(
        (o.tip_theta - expect.1).abs() < 1e-12,
        "{} {}",
        o.tip_theta,
        expect.1
    );
    let (w0, th0) = (0.0175 * 4.91, 0.005332 * 4.91);
    let (tw, tt) = ((expect.0 - w0).abs(), (expect.1 - th0).abs());
    println!(
        "tip.w(0) {} vs {w0} (truncation {tw:.2e}); tip.theta(0) {} vs {th0} (truncation {tt:.2e})",
        o.tip_w, o.tip_theta
    );
    assert!(tw < 0.01 * w0 && tt < 0.1 * th0);
}

/// Inputs held: 1e-4, 1e-3 and 1e-2 s steps agree at the common points to 1e-9 relative.
#[test]
fn result_does_not_depend_on_the_step_size() {
    let params = Parameters::default();
    let coarse = run(params.clone(), Inputs::default(), 1e-2, 100);
    let mid = run(params.clone(), Inputs::default(), 1e-3, 1000);
    let fine = run(params, Inputs::default(), 1e-4, 10_000);
    let scale_w = coarse.iter().map(|o| o.tip_w.abs()).fold(0.0, f64::max);
    let scale_t = coarse.iter().map(|o| o.tip_theta.abs()).fold(0.0, f64::max);
    let scale_s = coarse
        .iter()
        .map(|o| o.root_shear.abs())
        .fold(0.0, f64::max);
    for (k, c) in coarse.iter().enumerate() {
        for other in [&mid[10 * k], &fine[100 * k]] {
            assert!((c.tip_w - other.tip_w).abs() < 1e-9 * scale_w, "k {k}");
            assert!(
                (c.tip_theta - other.tip_theta).abs() < 1e-9 * scale_t,
                "k {k}"
            );
            assert!(
                (c.root_shear - other.root_shear).abs() < 1e-9 * scale_s,
                "k {k}"
            );
        }
    }
}

/// In the static state the force-summation root loads equal the beam's internal moments
/// EI w''(0) and GJ θ'(0) of the static solution (a second method: derivatives of the
/// converged finite-element solution at the root).
#[test]
fn static_root_loads_equal_the_internal_moments() {
    let params = Parameters {
        damping_ratio: 0.6,
        elements: 200,
        ..Parameters::default()
    };
    let inputs = Inputs::paper(0.0, 0.0, 0.0);
    let mut m = Model::new(params.clone(), inputs, 0.0).unwrap();
    for _ in 0..100 {
        m.step(0.1).unwrap();
    }
    let o = m.outputs();
    let fe = m.fe();
    let ustat = fe
        .stiffness
        .clone()
        .cholesky()
        .unwrap()
        .solve(&load_vector(&m, 0.0));
    // EI w''(0) and GJ θ'(0) by one-sided differences of the interpolated solution.
    let h = 1e-4;
    let (w1, _, t1) = fe.interpolate(&ustat, h);
    let (w2, _, t2) = fe.interpolate(&ustat, 2.0 * h);
    let s = m.derived().section;
    let wpp = (w2 - 2.0 * w1) / (h * h); // w(0) = 0
    let tp = (4.0 * t1 - t2) / (2.0 * h); // θ(0) = 0, second order
    let (moment, torque) = (s.beam.flap_stiffness * wpp, s.beam.torsion_stiffness * tp);
    println!(
        "root flap moment {} vs EI w''(0) {moment}; root torque {} vs GJ θ'(0) {torque}",
        o.root_flap_moment, o.root_torque
    );
    assert!((o.root_flap_moment / moment - 1.0).abs() < 1e-2);
    assert!((o.root_torque / torque - 1.0).abs() < 1e-2);
    assert!((o.root_shear / o.aero_lift - 1.0).abs() < 1e-9);
}

/// The exact time derivatives of the outputs match five-point differences of the exactly
/// stepped trajectory (error δ⁴f⁽⁵⁾/30: about 1e-5 of the derivative at δ = 2e-6 s for the
/// fastest kept mode, ω ≈ 1600 rad/s).
#[test]
#[allow(clippy::needless_range_loop)]
fn output_derivatives_match_the_trajectory() {
    let mut m = Model::new(Parameters::default(), Inputs::default(), 0.0).unwrap();
    for _ in 0..123 {
        m.step(1e-3).unwrap();
    }
    let d = 2e-6;
    let fields = |o: &rotorblade::model::Outputs| {
        [
            o.tip_w,
            o.tip_w_dot,
            o.tip_theta,
            o.tip_theta_dot,
            o.root_shear,
            o.root_flap_moment,
            o.root_torque,
            o.aero_lift,
        ]
    };
    let mut y = Vec::new();
    let mut exact = (Vec::new(), Vec::new());
    for k in 0..5 {
        if k > 0 {
            m.step(d).unwrap();
        }
        y.push(fields(&m.outputs()));
        if k == 2 {
            exact = (
                fields(&m.output_derivatives(1)).to_vec(),
                fields(&m.output_derivatives(2)).to_vec(),
            );
        }
    }
    for k in 0..8 {
        let fd1 = (y[0][k] - 8.0 * y[1][k] + 8.0 * y[3][k] - y[4][k]) / (12.0 * d);
        let fd2 = (-y[0][k] + 16.0 * y[1][k] - 30.0 * y[2][k] + 16.0 * y[3][k] - y[4][k])
            / (12.0 * d * d);
        assert!(
            (exact.0[k] - fd1).abs() < 1e-4 * fd1.abs().max(1.0),
            "output {k}: {} vs {fd1}",
            exact.0[k]
        );
        assert!(
            (exact.1[k] - fd2).abs() < 2e-2 * fd2.abs().max(1e3),
            "output {k}: {} vs {fd2}",
            exact.1[k]
        );
    }
    // tip.w_dot is the first derivative of tip.w.
    assert!((exact.0[0] - y[2][1]).abs() < 1e-12 * y[2][1].abs().max(1.0));
}

/// Inputs moving linearly over a step (fmi2SetRealInputDerivatives) are integrated
/// exactly: one 10 ms step with a collective and gust ramp equals 2000 substeps with the
/// inputs held at each substep's midpoint value (the exponential midpoint rule, second order).
#[test]
fn interpolated_inputs_match_fine_midpoint_steps() {
    let p = Parameters::default();
    let start = Inputs::default();
    let (h, rates) = (1e-2, [0.5, 20.0, -40.0]); // rad/s, m/s², m/s²
    let mut a = Model::new(p.clone(), start, 0.0).unwrap();
    let mut b = Model::new(p, start, 0.0).unwrap();
    for _ in 0..50 {
        a.step(1e-3).unwrap();
        b.step(1e-3).unwrap();
    }
    let t0 = a.time();
    a.set_input_rates(Inputs::paper_rates(rates)).unwrap();
    a.step(h).unwrap();
    let n = 2000;
    let hs = h / n as f64;
    for i in 0..n {
        let tau = (i as f64 + 0.5) * hs;
        b.set_inputs(Inputs::paper(
            start[Input::Collective] + rates[0] * tau,
            start[Input::VInf] + rates[1] * tau,
            start[Input::InflowDelta] + rates[2] * tau,
        ))
        .unwrap();
        b.step(hs).unwrap();
    }
    b.set_inputs(*a.inputs()).unwrap();
    assert!((a.time() - t0 - h).abs() < 1e-15 && (b.time() - a.time()).abs() < 1e-12);
    assert!((a.inputs()[Input::Collective] - rates[0] * h).abs() < 1e-15);
    let (oa, ob) = (a.outputs(), b.outputs());
    let held = {
        let mut c = Model::new(Parameters::default(), start, 0.0).unwrap();
        for _ in 0..50 {
            c.step(1e-3).unwrap();
        }
        c.step(h).unwrap();
        c.outputs()
    };
    println!(
        "interpolated {} midpoint {} held {}",
        oa.tip_w, ob.tip_w, held.tip_w
    );
    let effect = (oa.tip_w - held.tip_w).abs();
    assert!(effect > 1e-5, "the ramp must matter: {effect}");
    assert!(
        (oa.tip_w - ob.tip_w).abs() < 1e-6 * effect.max(oa.tip_w.abs()),
        "{} {}",
        oa.tip_w,
        ob.tip_w
    );
    assert!((oa.root_shear - ob.root_shear).abs() < 1e-6 * oa.root_shear.abs());
}

/// The full-system damping matrix of `aero.damping`, assembled here from the element shape
/// functions by quadrature: C_ab = ∫ k Ω(r₀ + x) w_b (w_a + arm θ_a) dx.
fn aero_damping_matrix(m: &Model) -> DMatrix<f64> {
    let fe = m.fe();
    let p = m.params();
    let k = p.blade_element().k();
    let n = fe.n_dofs();
    let units: Vec<DVector<f64>> = (0..n)
        .map(|a| {
            let mut e = DVector::zeros(n);
            e[a] = 1.0;
            e
        })
        .collect();
    let mut c = DMatrix::zeros(n, n);
    let h = fe.mesh.element_length();
    let g = [
        (
            0.5 - 0.5 * (3.0f64 / 7.0 + 2.0 / 7.0 * (6.0f64 / 5.0).sqrt()).sqrt(),
            (18.0 - 30f64.sqrt()) / 72.0,
        ),
        (
            0.5 - 0.5 * (3.0f64 / 7.0 - 2.0 / 7.0 * (6.0f64 / 5.0).sqrt()).sqrt(),
            (18.0 + 30f64.sqrt()) / 72.0,
        ),
        (
            0.5 + 0.5 * (3.0f64 / 7.0 - 2.0 / 7.0 * (6.0f64 / 5.0).sqrt()).sqrt(),
            (18.0 + 30f64.sqrt()) / 72.0,
        ),
        (
            0.5 + 0.5 * (3.0f64 / 7.0 + 2.0 / 7.0 * (6.0f64 / 5.0).sqrt()).sqrt(),
            (18.0 - 30f64.sqrt()) / 72.0,
        ),
    ];
    for e in 0..fe.mesh.n_elements() {
        for &(xi, wt) in &g {
            let x = fe.mesh.nodes()[e] + xi * h;
            let u = p.omega * (p.root_offset + x);
            let vals: Vec<(f64, f64)> = units
                .iter()
                .map(|v| {
                    let (w, _, th) = fe.interpolate(v, x);
                    (w, th)
                })
                .collect();
            for a in 0..n {
                let ga = vals[a].0 + p.moment_arm * vals[a].1;
                if ga == 0.0 {
                    continue;
                }
                for b in 0..n {
                    c[(a, b)] += wt * h * k * u * vals[b].0 * ga;
                }
            }
        }
    }
    c
}

/// `aero.damping` against the full system: Newmark on M ü + C u̇ + K u = f with the damping
/// matrix assembled independently (V∞ = 0, where the modal stepping is exact), and
/// step-size independence with V∞ ≠ 0 (second order in the periodic part).
#[test]
fn aero_damping_matches_full_system_and_damps_the_flap_mode() {
    let params = Parameters {
        elements: 20,
        modes: 16,
        aero_damping: true,
        ..Parameters::default()
    };
    let calm = Inputs::paper(0.0, 0.0, 0.0);
    let m = Model::new(params.clone(), calm, 0.0).unwrap();
    let fe = m.fe();
    let c = aero_damping_matrix(&m);
    let (dt, steps, every) = (2e-5, 15_000, 50);
    let (mm, kk) = (&fe.mass, &fe.stiffness);
    let a0 = 4.0 / (dt * dt);
    let keff: DMatrix<f64> = kk + &c * (2.0 / dt) + mm * a0;
    let chol = keff.lu();
    let mut u = initial_shape(&m);
    let mut v = DVector::zeros(u.len());
    let f = load_vector(&m, 0.0); // V∞ = 0: the load is constant
    let mut a = mm
        .clone()
        .cholesky()
        .unwrap()
        .solve(&(&f - kk * &u - &c * &v));
    let mut reference = vec![tip(fe, &u)];
    for n in 1..=steps {
        let rhs = &f + mm * (&u * a0 + &v * (4.0 / dt) + &a) + &c * (&u * (2.0 / dt) + &v);
        let u_new = chol.solve(&rhs).unwrap();
        let v_new = (&u_new - &u) * (2.0 / dt) - &v;
        let a_new = (&v_new - &v) * (2.0 / dt) - &a;
        u = u_new;
        v = v_new;
        a = a_new;
        if n % every == 0 {
            reference.push(tip(fe, &u));
        }
    }
    let modal = run(params.clone(), calm, 1e-3, steps / every);
    let peak = reference.iter().map(|r| r.0.abs()).fold(0.0, f64::max);
    let err = modal
        .iter()
        .zip(&reference)
        .map(|(o, r)| (o.tip_w - r.0).abs())
        .fold(0.0, f64::max)
        / peak;
    println!("aero damping: max tip w error vs Newmark {err:.2e} of the peak");
    assert!(err < 5e-3, "{err}");
    // The flap transient decays: the last 0.1 s stays within 1 % of the static deflection.
    let ustat = fe.stiffness.clone().cholesky().unwrap().solve(&f);
    let w_static = tip(fe, &ustat).0;
    let late = run(params.clone(), calm, 1e-3, 1000);
    for o in &late[900..] {
        assert!(
            (o.tip_w / w_static - 1.0).abs() < 1e-2,
            "{} vs {w_static}",
            o.tip_w
        );
    }
    // With the gust: 1 ms and 0.1 ms steps agree to 1e-7 of the peak (second order).
    let a1 = run(params.clone(), Inputs::default(), 1e-3, 200);
    let a2 = run(params, Inputs::default(), 1e-4, 2000);
    let scale = a1.iter().map(|o| o.tip_w.abs()).fold(0.0, f64::max);
    for (k, o) in a1.iter().enumerate() {
        assert!((o.tip_w - a2[10 * k].tip_w).abs() < 1e-7 * scale, "k {k}");
    }
}

/// Directional derivatives against closed forms: ∂tip.w/∂q₁ = φ₁(l) (mode shape at the tip),
/// ∂aero.lift/∂collective = k∫u_t² dx (Eq. 21 is linear in α), ∂q̈ᵢ/∂qᵢ = −ωᵢ², and the
/// quadratic V∞ dependence of the lift exactly.
#[test]
fn directional_derivatives_match_closed_forms() {
    use rotorblade::model::Known;
    let mut m = Model::new(Parameters::default(), Inputs::default(), 0.0).unwrap();
    for _ in 0..77 {
        m.step(1e-3).unwrap();
    }
    let t = m.time();
    let tip_w = |m: &Model| vec![m.outputs().tip_w];
    let d = m.directional_derivative(&[Known::State(0)], &[1.0], tip_w)[0];
    let phi1 = m.modes().shapes.column(0).into_owned();
    let (w_tip, _, _) = m.fe().interpolate(&phi1, m.fe().config.length);
    assert!((d - w_tip).abs() < 1e-10 * w_tip.abs(), "{d} {w_tip}");
    let p = m.params().clone();
    let lift = |m: &Model| vec![m.outputs().aero_lift];
    let up = m.derived().inflow_hover;
    let v = 0.5 * (p.omega * t).sin();
    let alpha = m.base_pitch();
    // Eq. 21 integrated over the span by hand: F = k(α u_t² − u_p u_t), u_t = Ω r + v,
    // r from r₀ to r₀ + l, k = ρ a c / 2.
    let total_lift = |alpha: f64, v: f64| {
        let k = 0.5 * p.rho * p.section.chord * p.lift_slope;
        let (r0, r1, l) = (p.root_offset, p.root_offset + p.length, p.length);
        let u1 = p.omega * (r1 * r1 - r0 * r0) / 2.0 + v * l;
        let u2 = p.omega * p.omega * (r1.powi(3) - r0.powi(3)) / 3.0
            + p.omega * v * (r1 * r1 - r0 * r0)
            + v * v * l;
        k * (alpha * u2 - up * u1)
    };
    let exact = total_lift(alpha + 1.0, v) - total_lift(alpha, v);
    let d = m.directional_derivative(&[Known::Input(Input::Collective)], &[1.0], lift)[0];
    assert!((d / exact - 1.0).abs() < 1e-10, "{d} {exact}");
    // d lift / d V∞ at V∞ = 0.5: the exact derivative of the quadratic in V.
    let f = |vv: f64| total_lift(alpha, vv * (p.omega * t).sin());
    let exact_v = (f(1.5) - f(-0.5)) / 2.0; // central difference: exact for a quadratic
    let d = m.directional_derivative(&[Known::Input(Input::VInf)], &[1.0], lift)[0];
    assert!((d / exact_v - 1.0).abs() < 1e-9, "{d} {exact_v}");
    // The state matrix: ∂(der q̇₃)/∂q₃ = −ω₃².
    let acc = |m: &Model| vec![m.state_derivative(rotorblade::model::variables::MAX_MODES + 2)];
    let d = m.directional_derivative(&[Known::State(2)], &[1.0], acc)[0];
    let w2 = m.modes().eigenvalues[2];
    assert!((d / -w2 - 1.0).abs() < 1e-9, "{d} {}", -w2);
}

/// A change of rotor.omega at a communication point projects the modal state on the new
/// modes: the loss is what the new kept modes cannot represent. Measured here in the mass
/// norm for 44.5 → 40 rad/s after 0.5 s of hover (10 modes): below 1e-3.
#[test]
fn omega_change_projection_loss_is_small() {
    let mut m = Model::new(Parameters::default(), Inputs::default(), 0.0).unwrap();
    for _ in 0..500 {
        m.step(1e-3).unwrap();
    }
    let n = m.paper_response().expect("the paper response").n_modes();
    let phi = m.modes().shapes.columns(0, n).into_owned();
    let q: Vec<f64> = m
        .paper_response()
        .expect("the paper response")
        .state()
        .map(|s| s.0)
        .collect();
    let u = &phi * DVector::from_vec(q);
    m.set_omega(40.0).unwrap();
    let phi_new = m.modes().shapes.columns(0, n).into_owned();
    let mass = &m.fe().mass;
    let kept = &phi_new * (phi_new.transpose() * (mass * &u));
    let lost = &u - &kept;
    let norm = |v: &DVector<f64>| v.dot(&(mass * v)).sqrt();
    let loss = norm(&lost) / norm(&u);
    println!("omega 44.5 -> 40: relative mass-norm loss of the displacement {loss:.2e}");
    assert!(loss < 1e-3, "{loss}");
    // The new state is that projection.
    let q_new: Vec<f64> = m
        .paper_response()
        .expect("the paper response")
        .state()
        .map(|s| s.0)
        .collect();
    let expect = phi_new.transpose() * (mass * &u);
    for (a, b) in q_new.iter().zip(expect.iter()) {
        assert!((a - b).abs() < 1e-12 * b.abs().max(1e-6));
    }
}
