//! What a restored dynamic state may hold: a serialized FMU state comes from outside, and a
//! buffer with a valid checksum can still be crafted. Every value is checked against what
//! the model can reach, each error naming the value (in `{:e}` form) and the bound.
//!
//! The bounds (ours), for a state of mass-normalised modes (`Φᵀ M Φ = I`,
//! [`crate::structure::fem::Modes`]):
//!
//! - Modal coordinates. With `u = Φ q` the nodal displacement of the kept modes,
//!   `Σ qᵢ² = uᵀ M u`, the blade's kinetic-energy form. Linear beam theory, the model's,
//!   stops meaning anything at deflections far below the blade's length L; a bound far
//!   past any meaningful state is `|v|, |w| ≤ D = 10 L` and `|φ| ≤ D/L = 10 rad` (the runs
//!   of the tests below reach at most 0.6 % of the Q it gives). The section's inertia densities form a positive semi-definite matrix, so
//!   `|m_ij| ≤ √(m_ii m_jj)` and `uᵀ M u ≤ 3 D² ∫ (m_vv + m_ww + m_φφ / L²) dx` (+ the tip
//!   mass's `3 D² (2 M + (I_xx + I_yy + I_zz + M c²) / L²)`), so every `|qᵢ| ≤ Q` with `Q²`
//!   that sum.
//! - Modal velocities. An oscillation of amplitude Q at the highest kept frequency ω_n, or
//!   carried round at the rotor speed Ω, moves at most `(ω_n + |Ω|) Q`: `|q̇ᵢ| ≤ (ω_n + |Ω|) Q`.
//! - Inflow (ν0, νs, νc, normalised by the tip speed ΩR): momentum theory gives
//!   `ν = √(C_T / 2)`, 0.07 at a helicopter's C_T ≈ 0.01; `|ν| ≤ 10` (a thrust coefficient of
//!   200) is past any rotor.
//! - Error estimates: an adaptive step is accepted only when its estimate is within
//!   `solver.tolerance`, and the exact paper stepping has none: `0 ≤ e ≤ solver.tolerance`
//!   (with fixed `solver.substeps` none is refused: `0 ≤ e`, finite).
//! - Carried sub-step sizes: `0 ≤ h`, finite, and adaptive at most the 5° of azimuth the
//!   controller bounds them by (`h ≤ 5° / |Ω|`).
//! - The paper response's azimuth carrier: a point of the unit circle, `sin² + cos² = 1` to
//!   1e-12 (the carried values stay within a few 1e-15 of it).

use super::{DynamicState, Model, ModelError};

/// Largest deflection of a restored state, in blade lengths (the module documentation).
const DEFLECTION_LENGTHS: f64 = 10.0;

/// Largest |ν| of a restored inflow state (the module documentation).
pub const MAX_INFLOW: f64 = 10.0;

/// How far `sin² + cos²` of a restored azimuth may be from 1.
const UNIT_CIRCLE: f64 = 1e-12;

impl Model {
    /// The bound Q on every restored modal coordinate (the module documentation).
    pub fn modal_coordinate_bound(&self) -> f64 {
        let fe = &self.fe;
        let l = fe.config.length;
        let mut sum = 0.0;
        for (e, dens) in fe.densities.iter().enumerate() {
            let h = fe.mesh.length_of(e);
            for (_, wt, d) in dens {
                sum += wt * h * (d.m_vv + d.m_ww + d.m_phiphi / (l * l));
            }
        }
        if let Some(t) = &fe.tip {
            let m = t.mass;
            sum += 2.0 * m
                + (t.ixx_lag + t.iyy_flap + t.izz_torsion + m * t.offset * t.offset) / (l * l);
        }
        let d = DEFLECTION_LENGTHS * l;
        (3.0 * sum).sqrt() * d
    }

    /// The bound on every restored modal velocity: `(ω_n + |Ω|) Q`.
    pub fn modal_velocity_bound(&self) -> f64 {
        let top = self
            .modes
            .eigenvalues
            .iter()
            .fold(0.0f64, |a, l| a.max(l.abs()));
        (top.sqrt() + self.params.omega.abs()) * self.modal_coordinate_bound()
    }

    /// Check a dynamic state before [`Model::restore`] takes it: its shape is the model's,
    /// and every value is finite and within the bounds of the module documentation.
    pub fn check_dynamic_state(&self, state: &DynamicState) -> Result<(), ModelError> {
        let n = self.blades.len();
        if state.pairs.len() != n || state.carriers.len() != n || state.errors.len() != n {
            return Err(ModelError(format!(
                "FMU state has {} blades, the model {n}",
                state.pairs.len()
            )));
        }
        if state.inflow.is_some() != self.inflow.is_some() {
            return Err(ModelError(
                "FMU state: the inflow state does not match rotor.inflow".into(),
            ));
        }
        let tolerance = self.params.flight.tolerance;
        let fixed = self.params.flight.substeps > 0;
        let estimate = |what: String, e: f64| {
            let most = if fixed { f64::INFINITY } else { tolerance };
            if e.is_finite() && (0.0..=most).contains(&e) {
                Ok(())
            } else if fixed {
                Err(ModelError(format!(
                    "FMU state: {what} = {e:e}: must be finite and zero or positive"
                )))
            } else {
                Err(ModelError(format!(
                    "FMU state: {what} = {e:e}: must lie within 0 and solver.tolerance = \
                     {tolerance:e} (a step is accepted within it)"
                )))
            }
        };
        let omega = self.params.omega.abs();
        let most = if fixed || omega == 0.0 {
            f64::INFINITY
        } else {
            crate::flight::response::MAX_AZIMUTH_STEP / omega
        };
        let step_size = |what: String, h: f64| {
            if h.is_finite() && h >= 0.0 && h <= most {
                Ok(())
            } else {
                Err(ModelError(format!(
                    "FMU state: {what} = {h:e} s: must be finite, zero or positive and at \
                     most {most:e} s (5 degrees of azimuth)"
                )))
            }
        };
        if state.step_sizes.len() != n {
            return Err(ModelError(format!(
                "FMU state has {} sub-step sizes, the model {n} blades",
                state.step_sizes.len()
            )));
        }
        let (q_max, v_max) = (self.modal_coordinate_bound(), self.modal_velocity_bound());
        for (k, (b, pairs)) in self.blades.iter().zip(&state.pairs).enumerate() {
            let blade = k + 1;
            if pairs.len() != b.n_modes() {
                return Err(ModelError(format!(
                    "FMU state has {} modal coordinates for blade {blade}, the model {}",
                    pairs.len(),
                    b.n_modes()
                )));
            }
            for (i, &(q, v)) in pairs.iter().enumerate() {
                let mode = i + 1;
                if !(q.is_finite() && q.abs() <= q_max) {
                    return Err(ModelError(format!(
                        "FMU state: blade {blade}'s modal coordinate of mode {mode} = {q:e}: \
                         beyond {q_max:.3e} (a deflection of {DEFLECTION_LENGTHS} blade lengths)"
                    )));
                }
                if !(v.is_finite() && v.abs() <= v_max) {
                    return Err(ModelError(format!(
                        "FMU state: blade {blade}'s modal velocity of mode {mode} = {v:e}: \
                         beyond {v_max:.3e} (that deflection at the highest kept frequency)"
                    )));
                }
            }
            estimate(format!("blade {blade}'s error estimate"), state.errors[k])?;
            step_size(
                format!("blade {blade}'s sub-step size"),
                state.step_sizes[k],
            )?;
            let a = &state.carriers[k];
            let norm = a.sin * a.sin + a.cos * a.cos;
            let on_circle = norm.is_finite() && (norm - 1.0).abs() <= UNIT_CIRCLE;
            if !(a.t.is_nan() || a.t.is_finite()) || !on_circle {
                return Err(ModelError(format!(
                    "FMU state: blade {blade}'s azimuth (sin, cos) = ({:e}, {:e}) at t = {:e}: \
                     sin² + cos² = {norm:e}, not 1",
                    a.sin, a.cos, a.t
                )));
            }
        }
        if let Some(nu) = state.inflow {
            // The momentum inflow has ν0 alone: its νs, νc are 0.
            let states = self.inflow.as_ref().map_or(3, |d| d.kind.states());
            if let Some(j) = (states..3).find(|&j| nu[j] != 0.0) {
                return Err(ModelError(format!(
                    "FMU state: inflow.state[{}] = {:e}: rotor.inflow = momentum has the \
                     uniform state inflow.state[1] alone",
                    j + 1,
                    nu[j]
                )));
            }
            for (j, v) in nu.into_iter().enumerate() {
                if !(v.is_finite() && v.abs() <= MAX_INFLOW) {
                    return Err(ModelError(format!(
                        "FMU state: inflow.state[{}] = {v:e}: beyond ±{MAX_INFLOW:e} (normalised \
                         by the tip speed; momentum theory gives 0.07 at C_T = 0.01)",
                        j + 1
                    )));
                }
            }
            estimate("the inflow's error estimate".into(), state.inflow_error)?;
            step_size("the rotor's sub-step size".into(), state.inflow_step_size)?;
        } else if state.inflow_step_size != 0.0 {
            return Err(ModelError(format!(
                "FMU state: the rotor's sub-step size = {:e} s without an inflow state",
                state.inflow_step_size
            )));
        } else if state.inflow_error != 0.0 {
            return Err(ModelError(format!(
                "FMU state: the inflow's error estimate = {:e} without an inflow state",
                state.inflow_error
            )));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{AeroModel, InflowKind, Input, Inputs, Parameters, TrimMode};

    /// The largest |qᵢ| / Q and |q̇ᵢ| / V over `steps` steps of `dt` from initialization.
    fn worst(params: Parameters, inputs: Inputs, steps: usize, dt: f64) -> (f64, f64) {
        let mut m = Model::new(params, inputs, 0.0).expect("the model builds");
        let (q_max, v_max) = (m.modal_coordinate_bound(), m.modal_velocity_bound());
        let (mut wq, mut wv) = (0.0f64, 0.0f64);
        for _ in 0..=steps {
            for pairs in &m.dynamic_state().pairs {
                for &(q, v) in pairs {
                    wq = wq.max(q.abs() / q_max);
                    wv = wv.max(v.abs() / v_max);
                }
            }
            m.step(dt).expect("a step");
        }
        (wq, wv)
    }

    fn forward_flight(blades: i32, inflow: InflowKind) -> (Parameters, Inputs) {
        let mut p = Parameters {
            elements: 10,
            modes: 4,
            ..Parameters::default()
        };
        p.flight.model = AeroModel::BladeElement;
        p.flight.blades = blades;
        p.flight.inflow = inflow;
        let mut i = Inputs::default();
        i[Input::HubVelocityX] = 40.0;
        i[Input::VInf] = 0.0;
        (p, i)
    }

    /// States the model reaches lie far inside the restore bounds (measured: the largest
    /// ratio printed), so the bounds refuse only what no run produces: the paper's hover
    /// from its initial shape, a real blade (the BModes certification blade), forward flight
    /// with Pitt–Peters inflow and a trimmed four-blade rotor, over a revolution or more.
    #[test]
    fn reached_states_lie_far_inside_the_bounds() {
        let blade = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/data/blades/certtest01_nonunif_blade/Test01_nonunif_blade.bmi"
        );
        let real = Parameters {
            blade_properties: blade.into(),
            elements: 12,
            ..Parameters::default()
        };
        let (pp, pp_in) = forward_flight(3, InflowKind::PittPeters);
        let (mut trim, trim_in) = forward_flight(4, InflowKind::Uniform);
        trim.flight.trim = TrimMode::ThrustAndMoments;
        trim.flight.thrust_target = 15000.0;
        let cases = [
            (
                "paper hover",
                Parameters::default(),
                Inputs::default(),
                200,
                1e-3,
            ),
            ("real blade", real, Inputs::default(), 200, 1e-3),
            ("Pitt-Peters", pp, pp_in, 150, 1e-3),
            ("trimmed", trim, trim_in, 150, 1e-3),
        ];
        for (label, p, i, steps, dt) in cases {
            let (q, v) = worst(p, i, steps, dt);
            println!("{label}: max |q|/Q = {q:.2e}, max |q̇|/V = {v:.2e}");
            assert!(q < 1e-2 && v < 1e-2, "{label}: {q:e}, {v:e}");
        }
    }
}
