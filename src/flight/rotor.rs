//! N identical blades on one hub with Pitt–Peters inflow ([`super::pitt_peters`]): the
//! blades' modal states and the three inflow states integrated as one system (ours), so that
//! each blade sees the inflow the whole rotor's thrust and moments drive, at every stage.
//! The momentum inflow is the same system with the uniform state alone
//! ([`InflowDynamics::Momentum`]; νs = νc = 0 throughout).
//!
//! Each blade is a [`FlightResponse`] set up with external inflow; the rotor hands every
//! blade the inflow state as its (ν0, νs, νc) inputs. The stepping is the blades' own —
//! Lawson's form of the Dormand–Prince pair with the oscillators propagated exactly, here
//! with the inflow states as plain components ([`LawsonDp54::new`]) — with one sub-step
//! control for the rotor, as a blade's ([`super::response`]'s `stepping`: the azimuth
//! bound, the size carried from the last step, the embedded estimate within the
//! tolerance). Without dynamic inflow the blades do not interact and the model steps each on
//! its own, exactly as a single-blade unit at the same azimuth would.

use super::FlightResponse;
use super::pitt_peters::{Condition, momentum_rate, rate};
use super::response::{Integrals, control, failure};
use crate::model::work;
use crate::model::{Input, Inputs};
use crate::numeric::lawson_dp::LawsonDp54;
use crate::response::ResponseError;
use std::f64::consts::PI;

/// Which inflow equations the rotor's inflow state obeys.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InflowDynamics {
    /// Pitt–Peters' three states (ν0, νs, νc) driven by the thrust and the first-harmonic
    /// moments ([`rate`]).
    PittPeters,
    /// The uniform state ν0 alone, lagging onto Glauert's momentum inflow of the rotor's
    /// current thrust ([`momentum_rate`]); νs = νc = 0.
    Momentum,
}

impl InflowDynamics {
    /// How many of (ν0, νs, νc) are states: 3, or ν0 alone.
    pub fn states(self) -> usize {
        match self {
            InflowDynamics::PittPeters => 3,
            InflowDynamics::Momentum => 1,
        }
    }

    /// dν/d(Ωt) at the state `nu` under the loading `c` = (C_T, C_s, C_c).
    pub fn rate(self, nu: [f64; 3], c: [f64; 3], cond: Condition) -> [f64; 3] {
        match self {
            InflowDynamics::PittPeters => rate(nu, c, cond),
            InflowDynamics::Momentum => [momentum_rate(nu[0], c[0], cond), 0.0, 0.0],
        }
    }
}

/// The inflow state and its stepper.
#[derive(Debug, Clone)]
pub struct DynamicInflow {
    /// The equations.
    pub kind: InflowDynamics,
    /// (ν0, νs, νc); νs = νc = 0 under [`InflowDynamics::Momentum`].
    pub nu: [f64; 3],
    stepper: Option<LawsonDp54>,
    /// The last step's error estimate (relative, the embedded pair's).
    pub last_error: f64,
    /// The sub-step size the next step starts from, s (0: none yet; an FMU state's).
    pub step_size: f64,
}

/// `inputs` with the inflow inputs replaced by the state `nu`.
pub fn with_inflow(mut inputs: Inputs, nu: [f64; 3]) -> Inputs {
    inputs[Input::Nu0] = nu[0];
    inputs[Input::NuSin] = nu[1];
    inputs[Input::NuCos] = nu[2];
    inputs
}

/// `inputs` with the trim's controls (θ₀, θ_1c, θ_1s) added to the collective and the two
/// cyclics (the host's inputs perturb about the trim).
pub fn with_controls(mut inputs: Inputs, controls: [f64; 3]) -> Inputs {
    inputs[Input::Collective] += controls[0];
    inputs[Input::CyclicCos] += controls[1];
    inputs[Input::CyclicSin] += controls[2];
    inputs
}

/// The flight condition of the inflow equations at `inputs` (μ and the climb ratio over ΩR;
/// the hub velocity in the hub frame, z down, so the climb is −V_z).
pub fn condition(inputs: &Inputs, omega_r: f64) -> Condition {
    let [vx, vy, vz] = inputs.vec3(Input::HubVelocityX);
    if omega_r == 0.0 {
        return Condition {
            mu: 0.0,
            climb: 0.0,
        };
    }
    Condition {
        mu: (vx * vx + vy * vy).sqrt() / omega_r,
        climb: -vz / omega_r,
    }
}

/// ρπR²(ΩR)², the force the thrust coefficient is of (C_T = T/(ρπR²(ΩR)²), N.
pub fn thrust_unit(rho: f64, omega: f64, radius: f64) -> f64 {
    rho * PI * radius * radius * (omega * radius) * (omega * radius)
}

/// (C_T, C_s, C_c) of the blades' aerodynamic loads, blade k's span integrals `ints[k]` at
/// azimuth `psi[k]` (the module documentation of [`super::pitt_peters`]).
pub(crate) fn loading(
    ints: &[Integrals],
    psi: &[f64],
    rho: f64,
    omega: f64,
    radius: f64,
) -> [f64; 3] {
    let mut c = [0.0; 3];
    for (i, &p) in ints.iter().zip(psi) {
        let (s, co) = p.sin_cos();
        c[0] += i.lift;
        c[1] += s * i.lift_moment;
        c[2] += co * i.lift_moment;
    }
    coefficients(c, rho, omega, radius)
}

/// (C_T, C_s, C_c) of the rotor's summed lift Σ∫F dr and lift moments Σ sin ψ ∫rF dr,
/// Σ cos ψ ∫rF dr (zero without rotation): the normalisation of [`loading`], shared with the
/// trim's revolution means.
pub(crate) fn coefficients(sums: [f64; 3], rho: f64, omega: f64, radius: f64) -> [f64; 3] {
    let q = thrust_unit(rho, omega, radius);
    if q == 0.0 {
        return [0.0; 3];
    }
    [sums[0] / q, sums[1] / (q * radius), sums[2] / (q * radius)]
}

impl DynamicInflow {
    /// From rest (ν = 0) or a given state.
    pub fn new(kind: InflowDynamics, nu: [f64; 3]) -> DynamicInflow {
        DynamicInflow {
            kind,
            nu,
            stepper: None,
            last_error: 0.0,
            step_size: 0.0,
        }
    }

    /// Forget the cached stepper (the blades' frequencies changed).
    pub fn reset_stepper(&mut self) {
        self.stepper = None;
    }

    /// dν/dt (1/s) and the modal forces of every blade at (t, ys, nu), the inputs `inputs`;
    /// `f` holds each blade's n forces in turn, then the three inflow rates; `scratch` the
    /// blades' span integrals and azimuths.
    fn derivative(
        kind: InflowDynamics,
        blades: &[&FlightResponse],
        t: f64,
        y: &[f64],
        inputs: &Inputs,
        f: &mut [f64],
        scratch: (&mut [Integrals], &mut [f64]),
    ) {
        let (ints, psi) = scratch;
        let n = blades[0].n_modes();
        let m = 2 * n;
        let nb = blades.len();
        let nu = [y[nb * m], y[nb * m + 1], y[nb * m + 2]];
        let at = with_inflow(*inputs, nu);
        for (k, b) in blades.iter().enumerate() {
            b.lift_forces(
                t,
                &y[k * m..(k + 1) * m],
                &at,
                &mut f[k * n..(k + 1) * n],
                &mut ints[k],
            );
            psi[k] = b.azimuth(t);
        }
        let b = &blades[0];
        let (omega, radius) = (b.setup().omega, b.radius());
        let c = loading(ints, psi, b.setup().strip.rho, omega, radius);
        let d = kind.rate(nu, c, condition(&at, omega * radius));
        for j in 0..3 {
            f[nb * n + j] = omega * d[j];
        }
    }

    /// Modal forces of every blade and dν/dt at the blades' current state.
    pub fn rates_now(&self, blades: &[&FlightResponse], t: f64, f: &mut [f64]) {
        let y = Self::gather(blades, self.nu);
        let (inputs, _) = blades[0].inputs_and_rates();
        let mut ints = vec![Integrals::default(); blades.len()];
        let mut psi = vec![0.0; blades.len()];
        Self::derivative(self.kind, blades, t, &y, &inputs, f, (&mut ints, &mut psi));
    }

    fn gather(blades: &[&FlightResponse], nu: [f64; 3]) -> Vec<f64> {
        let mut y: Vec<f64> = blades.iter().flat_map(|b| b.y().iter().copied()).collect();
        y.extend(nu);
        y
    }

    /// Advance the blades and the inflow from t by h together. On error nothing has moved.
    pub fn step(
        &mut self,
        blades_mut: &mut [&mut FlightResponse],
        t: f64,
        h: f64,
    ) -> Result<(), ResponseError> {
        self.step_within(blades_mut, t, h, work::MAX_WORK)
            .map(|_| ())
    }

    /// [`DynamicInflow::step`] within `budget` load points ([`work`]): a sub-step that would
    /// take the step's work past it refuses the step; returns the work spent.
    pub fn step_within(
        &mut self,
        blades_mut: &mut [&mut FlightResponse],
        t: f64,
        h: f64,
        budget: f64,
    ) -> Result<f64, ResponseError> {
        let blades: Vec<&FlightResponse> = blades_mut.iter().map(|b| &**b).collect();
        let b0 = blades[0];
        let setup = b0.setup();
        let nb = blades.len();
        let (modes, stations) = (b0.n_modes(), b0.n_stations());
        let per = nb as f64 * work::load(modes, stations);
        let what = "the rotor step";
        let control = control(what, setup, h, budget, per)?;
        let (inputs, rates) = b0.inputs_and_rates();
        let mut stepper = self.stepper.take().unwrap_or_else(|| {
            let w: Vec<f64> = blades
                .iter()
                .flat_map(|b| b.frequencies().iter().copied())
                .collect();
            LawsonDp54::new(w, setup.damping_ratio, 3)
        });
        let mut ints = vec![Integrals::default(); nb];
        let mut psi = vec![0.0; nb];
        let mut y = Self::gather(&blades, self.nu);
        let kind = self.kind;
        let blades_ref = &blades[..];
        let mut force = |tau: f64, y: &[f64], f: &mut [f64]| {
            let at = inputs.advanced(&rates, tau - t);
            Self::derivative(kind, blades_ref, tau, y, &at, f, (&mut ints, &mut psi));
        };
        let result = stepper.advance(t, h, &mut y, &mut force, &control, self.step_size);
        self.stepper = Some(stepper);
        let a =
            result.map_err(|e| failure(what, (t, h), e, setup.tolerance, (nb, modes, stations)))?;
        drop(blades);
        let m = y.len() - 3;
        let per_blade = m / nb;
        for (k, b) in blades_mut.iter_mut().enumerate() {
            b.set_y(&y[k * per_blade..(k + 1) * per_blade]);
        }
        self.nu = [y[m], y[m + 1], y[m + 2]];
        self.last_error = a.error;
        self.step_size = a.next;
        Ok(a.evaluations as f64 * per)
    }
}
