//! The model as a rotor: `rotor.blades` = N identical blades at
//! ψₖ = ψ + 2π(k−1)/N on one finite-element model and one set of modes, each with its own
//! modal state; their loads summed at the hub; Pitt–Peters inflow coupling them
//! ([`crate::flight::rotor`]); the shaft's thrust, torque and power and the multiblade
//! coordinates of the tip motion ([`crate::flight::multiblade`]). The momentum inflow (the
//! default for N ≥ 2) couples them through its uniform state in the same way.
//!
//! Ours: with uniform or external inflow the blades do not interact, and each is stepped on
//! its own exactly as a single-blade unit at its azimuth (`rotor.azimuth` + 2π(k−1)/N), so
//! N = 4 is four N = 1 units to the last bit.

use super::{Dynamics, Kind, Model, Outputs, Parameters, dynamics};
use crate::flight::FlightResponse;
use crate::flight::multiblade;
use crate::flight::response::MAX_AZIMUTH_STEP;
use crate::flight::rotor::{DynamicInflow, InflowDynamics};
use crate::model::flight::InflowKind;
use crate::numeric::short::Short;
use crate::response::{BladeOutputs, ResponseError};
use crate::structure::fem::{FeModel, Modes};

/// Azimuth of blade `k` (0-based) of `blades` relative to blade 1, rad.
pub(super) fn azimuth_offset(k: usize, blades: i32) -> f64 {
    multiblade::blade_azimuth(0.0, k, blades.max(1) as usize)
}

impl Model {
    /// Every blade's response: blade k's is blade 1's set up at its own azimuth.
    pub(super) fn blades_for(
        params: &Parameters,
        derived: &super::Derived,
        fe: &FeModel,
        modes: &Modes,
        inputs: &super::Inputs,
        u0: &nalgebra::DVector<f64>,
        kind: &Kind,
    ) -> Result<Vec<Dynamics>, ResponseError> {
        let first = Self::response_for(params, derived, fe, modes, inputs, u0, kind)?;
        let n = params.flight.blades.max(1) as usize;
        let mut blades = Vec::with_capacity(n);
        for k in 1..n {
            let mut d = first.clone();
            d.shift_azimuth(azimuth_offset(k, params.flight.blades));
            blades.push(d);
        }
        blades.insert(0, first);
        Ok(blades)
    }

    /// The inflow state (from rest) under `rotor.inflow = pitt_peters` or `momentum`.
    pub(super) fn inflow_for(params: &Parameters, flight: bool) -> Option<DynamicInflow> {
        let kind = match params.flight.inflow_kind() {
            InflowKind::PittPeters => InflowDynamics::PittPeters,
            InflowKind::Momentum => InflowDynamics::Momentum,
            _ => return None,
        };
        flight.then(|| DynamicInflow::new(kind, [0.0; 3]))
    }

    /// The blades' forward-flight responses (None under the paper's hover model).
    pub(super) fn flight_blades(&self) -> Option<Vec<&FlightResponse>> {
        self.blades
            .iter()
            .map(|d| match d {
                Dynamics::Flight(f) => Some(&**f),
                Dynamics::Paper(_) => None,
            })
            .collect()
    }

    /// Blade `k`'s paper extras (its own azimuth).
    fn extras_of(&self, k: usize) -> dynamics::PaperExtras {
        let mut x = self.extras;
        if k > 0 {
            x.azimuth0 += azimuth_offset(k, self.params.flight.blades);
        }
        x
    }

    /// Advance every blade (and the inflow) from the current time by `dt`, inputs held,
    /// within `budget` load points of work ([`super::work`]); returns the work spent.
    pub(super) fn step_blades(&mut self, dt: f64, budget: f64) -> Result<f64, ResponseError> {
        let t = self.time;
        self.check_step_work(dt, budget)?;
        if let Some(inflow) = &mut self.inflow {
            let mut flights: Vec<&mut FlightResponse> = self
                .blades
                .iter_mut()
                .filter_map(|d| match d {
                    Dynamics::Flight(f) => Some(&mut **f),
                    Dynamics::Paper(_) => None,
                })
                .collect();
            let spent = inflow.step_within(&mut flights, t, dt, budget)?;
            self.apply_inputs();
            return Ok(spent);
        }
        // One blade (the paper's case): nothing to put back, and no copy of the state.
        if let [blade] = &mut self.blades[..] {
            return blade.step_within(t, dt, budget);
        }
        // On error nothing has moved: the blades stepped so far are put back. The blades
        // share one work budget ([`super::work`]).
        let saved: Vec<_> = self.blades.iter().map(Dynamics::state).collect();
        let mut spent = 0.0;
        for k in 0..self.blades.len() {
            match self.blades[k].step_within(t, dt, budget - spent) {
                Ok(w) => spent += w,
                Err(e) => {
                    for (b, s) in self.blades.iter_mut().zip(saved).take(k) {
                        b.set_state(s);
                    }
                    // Which blade of a rotor (each steps on its own here).
                    if self.blades.len() > 1 {
                        return Err(ResponseError(format!("blade {}: {}", k + 1, e.0)));
                    }
                    return Err(e);
                }
            }
        }
        Ok(spent)
    }

    /// A forward-flight step of `dt` whose fewest sub-steps (the azimuth bound's, or
    /// `solver.substeps`) over every blade pass the work cap is refused before anything moves, with the
    /// longest step that fits ([`super::work`]).
    fn check_step_work(&self, dt: f64, budget: f64) -> Result<(), ResponseError> {
        let Dynamics::Flight(f) = &self.blades[0] else {
            return Ok(());
        };
        let omega = self.params.omega.abs();
        let fixed = self.params.flight.substeps.max(0) as f64;
        let first = if fixed > 0.0 {
            fixed
        } else {
            ((dt * omega) / MAX_AZIMUTH_STEP).ceil().max(1.0)
        };
        let (nb, modes, stations) = (self.blades.len(), f.n_modes(), f.n_stations());
        let estimate = super::work::step_pass(nb, modes, stations, first as usize);
        if estimate <= budget {
            return Ok(());
        }
        let fits = super::work::substeps_within(nb, modes, stations, budget);
        let advice = if fixed > 0.0 && fits >= 1.0 {
            format!("set solver.substeps to at most {fits}")
        } else if fits >= 1.0 && omega > 0.0 {
            format!(
                "take communication steps of at most {:.3e} s ({fits} sub-steps of 5 degrees)",
                fits * MAX_AZIMUTH_STEP / omega
            )
        } else {
            "fewer solver.modes, solver.elements or rotor.blades".to_string()
        };
        let what = if fixed > 0.0 {
            "sub-steps (solver.substeps)".to_string()
        } else {
            "sub-steps of 5 degrees".to_string()
        };
        Err(ResponseError(super::work::refused(
            &format!(
                "the step of {} s: {first} {what} of {nb} blades of {modes} modes at \
                 {stations} stations",
                Short(dt)
            ),
            estimate,
            &advice,
        )))
    }

    /// Blade `k`'s order-0 outputs at the current time (its hub loads its own), into `o`
    /// (every field but the pitch and the error estimate, which are the rotor's).
    pub(super) fn blade_outputs_into(&self, k: usize, o: &mut crate::response::Outputs) {
        let t = self.time;
        match &self.blades[k] {
            Dynamics::Paper(r) => {
                // The response's own fields; the completion writes the others (the pitch and
                // the error estimate are the rotor's, `rotor_outputs_into`).
                r.own_outputs_into(t, o);
                let a = r.azimuth_carrier();
                let sc = (a.t == t).then_some((a.sin, a.cos));
                dynamics::complete_paper(o, &self.extras_of(k), r.load_inputs(), t, sc);
            }
            Dynamics::Flight(f) => {
                let psi = self.params.omega * t + self.extras_of(k).azimuth0;
                *o = dynamics::complete_flight(
                    &f.outputs(t),
                    psi,
                    self.extras.root_offset,
                    self.params.flight.clockwise,
                );
            }
        }
    }

    /// The order-0 outputs of the whole rotor into `out`: blade 1's own fields, the hub loads
    /// summed over the blades, the rotor's outputs (every field written, in place).
    pub(super) fn rotor_outputs_into(&self, out: &mut Outputs) {
        self.blade_outputs_into(0, &mut out.blade);
        let r0 = self.extras.root_offset;
        let o = &mut out.blade;
        let r = &mut out.rotor;
        r.blade[0] = BladeOutputs::of(o);
        let mut torque = -(o.root_moment[2] + r0 * o.root_force[1]);
        let mut thrust = o.root_shear;
        let n = self.blades.len();
        let mut sc = [(0.0, 0.0); crate::response::MAX_BLADES];
        sc[0] = self.azimuth_sc(0, o);
        if n > 1 {
            let mut b = crate::response::Outputs::default();
            for (k, sck) in sc.iter_mut().enumerate().take(n).skip(1) {
                self.blade_outputs_into(k, &mut b);
                r.blade[k] = BladeOutputs::of(&b);
                for j in 0..3 {
                    o.hub_force[j] += b.hub_force[j];
                    o.hub_moment[j] += b.hub_moment[j];
                }
                torque -= b.root_moment[2] + r0 * b.root_force[1];
                thrust += b.root_shear;
                *sck = self.azimuth_sc(k, &b);
            }
        }
        r.blade[n..].fill(BladeOutputs::default());
        o.error_estimate = self.error_estimate();
        let radius = r0 + self.extras.length;
        let q = crate::flight::rotor::thrust_unit(self.params.rho, self.params.omega, radius);
        let sc = &sc[..n];
        let coords = |f: fn(&BladeOutputs) -> f64, blades: &[BladeOutputs]| {
            let v: [f64; crate::response::MAX_BLADES] = std::array::from_fn(|k| f(&blades[k]));
            multiblade::coordinates(&v[..n], sc)
        };
        r.thrust = thrust;
        r.ct = if q > 0.0 { thrust / q } else { 0.0 };
        r.shaft_torque = torque;
        r.power = torque * self.params.omega;
        r.mbc_flap = coords(|b| b.tip_w, &r.blade);
        r.mbc_lag = coords(|b| b.tip_v, &r.blade);
        r.mbc_twist = coords(|b| b.tip_theta, &r.blade);
    }

    /// (sin ψₖ, cos ψₖ) of blade `k` in the sense of rotation: the paper response's carried
    /// azimuth when it is for now (no trigonometry), else from the reported azimuth.
    fn azimuth_sc(&self, k: usize, o: &crate::response::Outputs) -> (f64, f64) {
        if let Dynamics::Paper(r) = &self.blades[k] {
            let a = r.azimuth_carrier();
            if a.t == self.time {
                return (a.sin, a.cos);
            }
        }
        o.azimuth.sin_cos()
    }
}
