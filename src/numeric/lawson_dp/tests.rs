//! The pair against closed forms: fifth order on a forced oscillator and on plain
//! components, exact free vibration, the adaptive error within a few tolerances of the
//! exact solution, the evaluations the scheme's count gives, and the first non-finite value
//! named.

use super::*;

fn fixed(n: usize) -> Control {
    Control {
        tolerance: 1.0,
        fixed: n,
        max_substep: f64::INFINITY,
        max_substeps: 1 << 20,
        max_evaluations: usize::MAX,
    }
}

fn adaptive(tolerance: f64) -> Control {
    Control {
        fixed: 0,
        tolerance,
        ..fixed(0)
    }
}

/// q̈ + ω²q = F cos νt from rest, closed form F/(ω² − ν²)(cos νt − cos ωt): the error falls
/// by 2⁵ per halving of the sub-step; free vibration is exact at one huge step.
#[test]
fn fifth_order_on_a_forced_oscillator() {
    let (w, nu, f0) = (7.0, 3.0, 2.0);
    let exact = |t: f64| f0 / (w * w - nu * nu) * ((nu * t).cos() - (w * t).cos());
    let run = |n: usize| {
        let mut l = LawsonDp54::new(vec![w], 0.0, 0);
        let mut y = vec![0.0, 0.0];
        l.advance(
            0.0,
            2.0,
            &mut y,
            &mut |t, _, f| f[0] = f0 * (nu * t).cos(),
            &fixed(n),
            0.0,
        )
        .expect("finite");
        (y[0] - exact(2.0)).abs()
    };
    let (e1, e2) = (run(80), run(160));
    let order = (e1 / e2).log2();
    assert!((4.7..5.5).contains(&order), "order {order} ({e1}, {e2})");
    let mut l = LawsonDp54::new(vec![w], 0.0, 0);
    let mut y = vec![1.0, 0.0];
    l.advance(0.0, 5.0, &mut y, &mut |_, _, f| f[0] = 0.0, &fixed(1), 0.0)
        .expect("finite");
    assert!((y[0] - (w * 5.0).cos()).abs() < 1e-13, "{}", y[0]);
}

/// ẋ = −a x drives q̈ + ω²q = x: x = e^{−at}, q = (e^{−at} − cos ωt + (a/ω) sin ωt)/(ω² + a²)
/// from rest; fifth order in both (the plain component is the classical pair).
#[test]
fn plain_components_are_the_classical_pair() {
    let (w, a): (f64, f64) = (4.0, 1.5);
    let te = 2.0;
    let x_exact = (-a * te).exp();
    let q_exact = ((-a * te).exp() - (w * te).cos() + a / w * (w * te).sin()) / (w * w + a * a);
    let run = |n: usize| {
        let mut l = LawsonDp54::new(vec![w], 0.0, 1);
        let mut y = vec![0.0, 0.0, 1.0];
        let mut g = |_: f64, y: &[f64], f: &mut [f64]| {
            f[0] = y[2];
            f[1] = -a * y[2];
        };
        l.advance(0.0, te, &mut y, &mut g, &fixed(n), 0.0)
            .expect("finite");
        ((y[0] - q_exact).abs(), (y[2] - x_exact).abs())
    };
    let ((q1, x1), (q2, x2)) = (run(10), run(20));
    for (e1, e2) in [(q1, q2), (x1, x2)] {
        let order = (e1 / e2).log2();
        assert!((4.6..5.6).contains(&order), "order {order} ({e1}, {e2})");
    }
}

/// q̈ + ω²q = −c q̇ (the damping in the forcing) against the exact damped solution over ten
/// periods: the adaptive advance keeps the global error within a few hundred tolerances of
/// ‖y‖ (local errors of the tolerance, accumulated over the sub-steps), at two tolerances
/// a decade apart the error falls with them, and the reported estimate is within the
/// tolerance.
#[test]
fn the_adaptive_error_follows_the_tolerance() {
    let (w, c): (f64, f64) = (5.0, 0.8);
    let zeta = c / (2.0 * w);
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let exact = |t: f64| (-zeta * w * t).exp() * ((wd * t).cos() + zeta * w / wd * (wd * t).sin());
    let te = 10.0 * std::f64::consts::TAU / w;
    let run = |tol: f64| {
        let mut l = LawsonDp54::new(vec![w], 0.0, 0);
        let mut y = vec![1.0, 0.0];
        let mut carried = 0.0;
        let mut worst: f64 = 0.0;
        // Forty communication steps, the size carried from one to the next.
        for k in 0..40 {
            let a = l
                .advance(
                    k as f64 * te / 40.0,
                    te / 40.0,
                    &mut y,
                    &mut |_, y, f| f[0] = -c * y[1],
                    &adaptive(tol),
                    carried,
                )
                .expect("finite");
            assert!(a.error <= tol, "{a:?}");
            carried = a.next;
            worst = worst.max(a.error);
        }
        ((y[0] - exact(te)).abs(), worst)
    };
    let (e6, _) = run(1e-6);
    let (e8, w8) = run(1e-8);
    assert!(e6 < 300.0 * 1e-6 && e8 < 300.0 * 1e-8, "{e6:e} {e8:e}");
    assert!(e8 < e6 / 10.0, "{e6:e} {e8:e}");
    assert!(w8 > 0.0, "{w8:e}");
}

/// Every sub-step, accepted or rejected, costs six evaluations and the advance one more (the
/// first stage): counted in the forcing itself, from a carried size far too large (so that
/// sub-steps are rejected) and again from the size it returned (none then).
#[test]
fn evaluations_are_six_a_sub_step_and_one() {
    let w = 30.0;
    let mut calls = 0usize;
    let mut g = |t: f64, y: &[f64], f: &mut [f64]| {
        calls += 1;
        f[0] = (3.0 * t).sin() - 0.5 * y[1] * y[1].abs();
    };
    let mut l = LawsonDp54::new(vec![w], 0.02, 0);
    let mut y = vec![0.0, 0.0];
    let a = l
        .advance(0.0, 0.5, &mut y, &mut g, &adaptive(1e-9), 0.5)
        .expect("finite");
    assert!(a.rejected > 0, "{a:?}");
    assert_eq!(a.evaluations, 1 + 6 * (a.accepted + a.rejected), "{a:?}");
    let b = l
        .advance(0.5, 0.1, &mut y, &mut g, &adaptive(1e-9), a.next)
        .expect("finite");
    assert_eq!(b.evaluations, 1 + 6 * (b.accepted + b.rejected), "{b:?}");
    assert_eq!(calls, a.evaluations + b.evaluations);
}

/// A forcing that turns NaN on mode 2 from t = 0.3: the first evaluation at or past 0.3 is
/// named with its time; forces that overflow the state name the state at a sub-step's end.
#[test]
fn the_first_non_finite_value_is_named() {
    let mut l = LawsonDp54::new(vec![3.0, 7.0], 0.01, 0);
    let mut y = vec![0.1, 0.0, 0.0, 0.2];
    let r = l.advance(
        0.0,
        1.0,
        &mut y,
        &mut |t, _, f| {
            f[0] = 1.0;
            f[1] = if t >= 0.3 { f64::NAN } else { 0.0 };
        },
        &fixed(10),
        0.0,
    );
    let Err(Failure::NonFinite(nf)) = r else {
        panic!("{r:?}")
    };
    assert!(nf.in_force && nf.index == 1 && nf.value.is_nan(), "{nf:?}");
    // Sub-steps of 0.1: the stages before 0.3 are finite, the first at or past it is not.
    assert!((0.3..0.3 + 0.1 * 0.2 + 1e-12).contains(&nf.time), "{nf:?}");
    let mut l = LawsonDp54::new(vec![1.0], 0.0, 0);
    let mut y = vec![0.0, 0.0];
    let r = l.advance(
        0.0,
        2.0,
        &mut y,
        &mut |_, _, f| f[0] = f64::MAX,
        &fixed(2),
        0.0,
    );
    let Err(Failure::NonFinite(nf)) = r else {
        panic!("{r:?}")
    };
    assert!(!nf.in_force && nf.value.is_infinite(), "{nf:?}");
    assert_eq!(nf.time, 1.0, "{nf:?}");
}

/// The work cap: an advance whose next sub-step would pass `max_evaluations` stops before it,
/// naming what it spent.
#[test]
fn the_work_cap_stops_before_the_sub_step_that_passes_it() {
    let mut l = LawsonDp54::new(vec![2.0], 0.0, 0);
    let mut y = vec![1.0, 0.0];
    let control = Control {
        max_evaluations: 1 + 6 * 3,
        ..fixed(5)
    };
    let r = l.advance(0.0, 1.0, &mut y, &mut |_, _, f| f[0] = 0.0, &control, 0.0);
    assert_eq!(
        r,
        Err(Failure::Work {
            evaluations: 19,
            substeps: 5
        })
    );
}
