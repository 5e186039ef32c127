//! Rotor trim (issue 13 §4) against its definition, checked through the model's own time
//! stepping (not the trim's integration): started on the trimmed orbit, the rotor's mean
//! thrust over the next revolution is the target and its mean hub roll and pitch moments are
//! below 1e-6 of thrust × radius, at μ = 0.1, 0.2, 0.3; and the trimmed controls vary
//! smoothly with μ.

use rotorblade::model::{InflowKind, Input, Inputs, Model, Parameters, TrimMode};
use std::f64::consts::TAU;

const BLADES: i32 = 4;

fn trimmed(mu: f64, thrust: f64) -> Model {
    trimmed_with(mu, thrust, InflowKind::Uniform)
}

fn trimmed_with(mu: f64, thrust: f64, inflow: InflowKind) -> Model {
    let mut p = Parameters::default();
    p.flight.inflow = inflow;
    p.flight.blades = BLADES;
    p.flight.trim = TrimMode::ThrustAndMoments;
    p.flight.thrust_target = thrust;
    let radius = p.root_offset + p.length;
    let mut i = Inputs::default();
    i[Input::VInf] = 0.0;
    i[Input::HubVelocityX] = mu * p.omega * radius;
    Model::new(p, i, 0.0).expect("trim")
}

/// Mean thrust, roll and pitch moment over one revolution of the model's stepping
/// (trapezoidal rule over `steps` equal communication steps: spectral for a periodic signal),
/// and the thrust's ripple over it, (max − min)/(2 mean).
fn revolution_means(m: &mut Model, steps: usize) -> ([f64; 3], f64) {
    let h = TAU / m.params().omega / steps as f64;
    let mut s = [0.0; 3];
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for _ in 0..steps {
        let o = m.outputs();
        s[0] += o.rotor.thrust;
        s[1] += o.hub_moment[0];
        s[2] += o.hub_moment[1];
        lo = lo.min(o.rotor.thrust);
        hi = hi.max(o.rotor.thrust);
        m.step(h).expect("step");
    }
    let means = s.map(|v| v / steps as f64);
    (means, (hi - lo) / (2.0 * means[0]))
}

/// What the trim leaves out under a dynamic inflow, bounded from the method. The trim holds
/// the inflow at the steady state of the revolution-mean loading; the stepped rotor's inflow
/// carries the N/rev ripple of its loading. Averaged over a revolution the inflow equation
/// M ν̇ = C − V L⁻¹ ν is linear in the loading and nonlinear in ν only through V_T =
/// √(μ² + λ²): averaging f(ν) = ν V_T over the ripple δν shifts the mean inflow by
/// Δν = −½ (f″/f′) ⟨δν²⟩, f″/f′ = ν(3μ² + 2ν²)/((μ² + ν²)(μ² + 2ν²)) ≤ 3/ν, and the inflow
/// follows the thrust's relative ripple r at most one for one (ν ∝ C_T/V_T quasi-steadily;
/// its lag only shrinks it), ⟨δν²⟩ ≤ r² ν²/2: |Δν|/ν ≤ ¾ r². The mean thrust and hub moments
/// (of T R) move by at most 4 times that relative inflow change at these trims
/// (|∂ ln T/∂ ln ν| = λ/(2(θ/3 − λ/2)) ≈ 1 for the blade-element thrust): 3 r².
fn ripple_bound(r: f64) -> f64 {
    3.0 * r * r
}

/// Revolutions stepped before the means are taken under a dynamic inflow: the stepped inflow
/// starts at the trim's mean, not on its periodic orbit, and that start's transient decays
/// at least as fast as the uniform state's own time constant M₀/(2V_T) ≈ 0.85/(2·0.105) ≈ 4 rad
/// of azimuth at μ = 0.1 (shorter above, V_T growing with μ; the thrust's feedback shortens it
/// further): by e⁻⁴·⁷ ≈ 1e-2 after three revolutions, the first revolution's 0.9–2.6e-5 to
/// below 3e-7.
const SETTLE: usize = 3;

/// The trim at μ = 0.1, 0.2, 0.3 and the model stepped from it (its own adaptive steps): the
/// stepped means of thrust, roll and pitch moment against the target and zero, within
/// `thrust` (relative) and `moments` (of T R) over the first revolution, or, where `None`,
/// the ripple's second-order bound over the revolution after [`SETTLE`].
fn stepped_means_meet_the_trim(inflow: InflowKind, bounds: Option<(f64, f64)>) {
    let thrust = 20000.0;
    for mu in [0.1, 0.2, 0.3] {
        let mut m = trimmed_with(mu, thrust, inflow);
        let c = m.derived().trim;
        let radius = m.params().root_offset + m.params().length;
        if bounds.is_none() {
            for _ in 0..SETTLE {
                revolution_means(&mut m, 360);
            }
        }
        let (means, ripple) = revolution_means(&mut m, 360);
        let scale = thrust * radius;
        let (thrust_bound, moment_bound) =
            bounds.unwrap_or((ripple_bound(ripple), ripple_bound(ripple)));
        println!(
            "{inflow:?} mu {mu}: controls {c:?} rad; stepped means: thrust {:.3e} rel, roll \
             {:.3e}, pitch {:.3e} of T R; thrust ripple {ripple:.3e}, bounds {thrust_bound:.2e}, \
             {moment_bound:.2e}",
            means[0] / thrust - 1.0,
            means[1] / scale,
            means[2] / scale
        );
        assert!((means[0] / thrust - 1.0).abs() < thrust_bound, "{means:?}");
        assert!(
            means[1].abs() < moment_bound * scale && means[2].abs() < moment_bound * scale,
            "{means:?}"
        );
    }
}

#[test]
fn trim_meets_thrust_and_zero_hub_moments_in_the_stepped_response() {
    // The thrust to the trim's integration error (its fixed steps against the model's
    // adaptive ones, measured ≤ 2e-8), the moments to the 1e-6 of T R.
    stepped_means_meet_the_trim(InflowKind::Uniform, Some((5e-7, 1e-6)));
}

/// Continuity in μ: at nine equally spaced μ from 0.1 to 0.3 each control is a smooth curve —
/// a least-squares quartic through the nine values leaves residuals below 1 % of the control's
/// range over them (a jump to another solution branch would leave a residual of the jump's
/// size; the collective's minimum, the power bucket, is no jump).
#[test]
fn trimmed_controls_are_continuous_in_advance_ratio() {
    let mus: Vec<f64> = (0..9).map(|k| 0.1 + 0.025 * k as f64).collect();
    let controls: Vec<[f64; 3]> = mus
        .iter()
        .map(|&mu| trimmed(mu, 20000.0).derived().trim)
        .collect();
    let x = nalgebra::DMatrix::from_fn(9, 5, |r, c| (mus[r] - 0.2).powi(c as i32));
    for j in 0..3 {
        let y = nalgebra::DVector::from_fn(9, |r, _| controls[r][j]);
        let coef = x.clone().svd(true, true).solve(&y, 1e-14).expect("fit");
        let residual = (&x * coef - &y).amax();
        let range = y.max() - y.min();
        println!("control {j}: range {range:.3e} rad, quartic-fit residual {residual:.2e}");
        assert!(residual < 0.01 * range, "control {j}: {controls:?}");
    }
}

/// Under Pitt–Peters the trim takes the inflow at the steady state of the revolution-mean
/// loading; the stepped rotor then carries the inflow's 4/rev ripple, which the trim leaves
/// out: bounded by its second order ([`ripple_bound`]) once the start's transient has decayed
/// (measured: thrust 1e-8 at μ = 0.1, 3.6e-6 at μ = 0.3, against 3 r² = 3.5e-7 and 4.2e-4;
/// the first revolution carries the transient, 0.9–2.6e-5).
#[test]
fn pitt_peters_trim_in_the_stepped_response() {
    stepped_means_meet_the_trim(InflowKind::PittPeters, None);
}

/// Under the momentum inflow (a rotor's default) the trim takes ν0 at Glauert's inflow of the
/// revolution-mean thrust; the stepped rotor's ν0 then follows the 4/rev thrust ripple
/// through its lag, which the trim leaves out: bounded as for Pitt–Peters.
#[test]
fn momentum_trim_in_the_stepped_response() {
    stepped_means_meet_the_trim(InflowKind::Momentum, None);
}
