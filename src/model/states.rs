//! The model's dynamic state as Model Exchange and the FMU state see it: every blade's modal
//! pairs and the inflow state, in the slots FMI 2 fixes in the XML ([`variables::N_STATES`]).
//!
//! Slot s < MAX_BLADES·2M (M = [`variables::MAX_MODES`]) is blade b = s / 2M, and within it
//! j = s mod 2M: q of mode j for j < M, q̇ of mode j − M after (blade 1's slots are the
//! single-blade unit's, unchanged); the last three are the inflow state (ν0, νs, νc).

use super::{Dynamics, Model, ModelError, variables};
use crate::response::Azimuth;

/// What a state slot holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Slot {
    /// (blade, mode): the modal coordinate.
    Q(usize, usize),
    /// (blade, mode): the modal velocity.
    V(usize, usize),
    /// The inflow state 0, 1, 2 (ν0, νs, νc).
    Inflow(usize),
}

/// Slots of one blade.
pub const PER_BLADE: usize = 2 * variables::MAX_MODES;

/// The slot of state index `s` (0-based, < N_STATES).
pub fn slot(s: usize) -> Slot {
    let m = variables::MAX_MODES;
    let blades = super::flight::MAX_BLADES as usize;
    if s >= blades * PER_BLADE {
        return Slot::Inflow(s - blades * PER_BLADE);
    }
    let (b, j) = (s / PER_BLADE, s % PER_BLADE);
    if j < m {
        Slot::Q(b, j)
    } else {
        Slot::V(b, j - m)
    }
}

/// The dynamic state of an FMU state: per blade its modal pairs, its paper carrier, its
/// last step's error estimate and the sub-step size its next step starts from; the inflow
/// state, its last step's error estimate and the rotor's carried sub-step size.
///
/// The estimates are kept apart, as the model holds them: `solver.error_estimate` is their
/// maximum, and under Pitt–Peters inflow only the inflow's moves (the rotor steps as one
/// system); one maximum restored into every part would stay there for good.
#[derive(Debug, Clone, PartialEq)]
pub struct DynamicState {
    pub pairs: Vec<Vec<(f64, f64)>>,
    pub carriers: Vec<Azimuth>,
    /// Each blade's last error estimate (0 for the exact paper stepping).
    pub errors: Vec<f64>,
    /// Each blade's carried sub-step size, s (0: none yet, and for the paper stepping).
    pub step_sizes: Vec<f64>,
    pub inflow: Option<[f64; 3]>,
    /// The inflow's last error estimate (0 without dynamic inflow).
    pub inflow_error: f64,
    /// The rotor's carried sub-step size under dynamic inflow, s (0 without).
    pub inflow_step_size: f64,
}

impl Model {
    /// The dynamic state to serialize.
    pub fn dynamic_state(&self) -> DynamicState {
        DynamicState {
            pairs: self.blades.iter().map(Dynamics::state).collect(),
            carriers: self.blades.iter().map(Dynamics::azimuth_carrier).collect(),
            errors: self.blades.iter().map(Dynamics::error_estimate).collect(),
            step_sizes: self.blades.iter().map(Dynamics::step_size).collect(),
            inflow: self.inflow.as_ref().map(|d| d.nu),
            inflow_error: self.inflow.as_ref().map_or(0.0, |d| d.last_error),
            inflow_step_size: self.inflow.as_ref().map_or(0.0, |d| d.step_size),
        }
    }

    /// The last step's error estimate (the largest over the blades and the inflow).
    pub fn error_estimate(&self) -> f64 {
        let blades = self.blades.iter().map(Dynamics::error_estimate);
        let inflow = self.inflow.as_ref().map(|d| d.last_error);
        blades.chain(inflow).fold(0.0, f64::max)
    }

    /// Restore the dynamic state (as from [`Model::dynamic_state`]) at `time`. The
    /// parameters and inputs must be the ones the state was taken with. Every value is
    /// checked first ([`Model::check_dynamic_state`]); on error nothing has changed.
    pub fn restore(&mut self, time: f64, state: &DynamicState) -> Result<(), ModelError> {
        if !time.is_finite() {
            return Err(ModelError(format!(
                "FMU state: time = {time:e} is not finite"
            )));
        }
        self.check_dynamic_state(state)?;
        for (k, b) in self.blades.iter_mut().enumerate() {
            b.set_azimuth_carrier(state.carriers[k])
                .map_err(|e| ModelError(e.0))?;
        }
        for (k, b) in self.blades.iter_mut().enumerate() {
            b.set_error_estimate(state.errors[k]);
            b.set_step_size(state.step_sizes[k]);
            b.set_state(state.pairs[k].iter().copied());
        }
        if let (Some(d), Some(nu)) = (&mut self.inflow, state.inflow) {
            d.nu = nu;
            d.last_error = state.inflow_error;
            d.step_size = state.inflow_step_size;
            self.apply_inputs();
        }
        self.time = time;
        Ok(())
    }

    /// Model Exchange: set the time (the state is kept).
    pub fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    /// Whether slot `s` is a state the rotor uses (not a spare one).
    fn in_use(&self, s: Slot) -> bool {
        match s {
            Slot::Q(b, i) | Slot::V(b, i) => self.blades.get(b).is_some_and(|d| i < d.n_modes()),
            Slot::Inflow(j) => self.inflow.as_ref().is_some_and(|d| j < d.kind.states()),
        }
    }

    fn spare_value(&self, s: usize) -> f64 {
        self.spare.get(s).copied().unwrap_or(0.0)
    }

    /// Model Exchange: the value of state `s` (0-based, [`slot`]).
    pub fn state_value(&self, s: usize) -> f64 {
        let sl = slot(s);
        if !self.in_use(sl) {
            return self.spare_value(s);
        }
        match sl {
            Slot::Q(b, i) => self.blades[b].pair(i).0,
            Slot::V(b, i) => self.blades[b].pair(i).1,
            Slot::Inflow(j) => self.inflow.as_ref().map_or(0.0, |d| d.nu[j]),
        }
    }

    /// Model Exchange: set state `s`.
    pub fn set_state_value(&mut self, s: usize, v: f64) {
        let sl = slot(s);
        if !self.in_use(sl) {
            self.spare.resize(variables::N_STATES, 0.0);
            self.spare[s] = v;
            return;
        }
        match sl {
            Slot::Q(b, i) | Slot::V(b, i) => {
                let mut all = self.blades[b].state();
                if matches!(sl, Slot::Q(..)) {
                    all[i].0 = v;
                } else {
                    all[i].1 = v;
                }
                self.blades[b].set_state(all);
            }
            Slot::Inflow(j) => {
                if let Some(d) = &mut self.inflow {
                    d.nu[j] = v;
                }
                self.apply_inputs();
            }
        }
    }

    /// Model Exchange: set every state (`x` is [`variables::N_STATES`] long).
    pub fn set_states(&mut self, x: &[f64]) {
        let m = variables::MAX_MODES;
        for (b, d) in self.blades.iter_mut().enumerate() {
            let base = b * PER_BLADE;
            let n = d.n_modes();
            d.set_state((0..n).map(|i| (x[base + i], x[base + m + i])));
        }
        // Every slot's value is kept (the spare ones are read from here); the buffer is
        // reused across the integrator's calls.
        self.spare.clear();
        self.spare.extend_from_slice(x);
        if let Some(d) = &mut self.inflow {
            // The states the inflow has (the momentum inflow's ν0 alone; the others spare).
            let at = variables::N_STATES - 3;
            let k = d.kind.states();
            d.nu = std::array::from_fn(|j| if j < k { x[at + j] } else { 0.0 });
            self.apply_inputs();
        }
    }

    /// Model Exchange: the time derivative of every state into `dx` (N_STATES long), from one
    /// evaluation of each blade's forcing.
    pub fn state_derivatives(&self, dx: &mut [f64]) {
        let m = variables::MAX_MODES;
        let blades = super::flight::MAX_BLADES as usize;
        // Every q slot's derivative is its q̇ slot; the q̇ and inflow slots are 0 (the spare
        // ones stay so) until the rotor's own fill theirs below.
        for b in 0..blades {
            for i in 0..m {
                dx[b * PER_BLADE + i] = self.state_value(b * PER_BLADE + m + i);
                dx[b * PER_BLADE + m + i] = 0.0;
            }
        }
        let at = variables::N_STATES - 3;
        dx[at..].iter_mut().for_each(|v| *v = 0.0);
        if let (Some(d), Some(flights)) = (&self.inflow, self.flight_blades()) {
            // One evaluation of every blade's forcing serves the blades and the inflow.
            let n = flights[0].n_modes();
            let mut f = vec![0.0; flights.len() * n + 3];
            d.rates_now(&flights, self.time, &mut f);
            for (b, fl) in flights.iter().enumerate() {
                for i in 0..n {
                    dx[b * PER_BLADE + m + i] = fl.acceleration(i, f[b * n + i]);
                }
            }
            dx[at..].copy_from_slice(&f[flights.len() * n..]);
            return;
        }
        for (b, d) in self.blades.iter().enumerate() {
            let n = d.n_modes();
            let base = b * PER_BLADE + m;
            d.accelerations(self.time, &mut dx[base..base + n]);
        }
    }

    /// Model Exchange: the time derivative of state `s`.
    pub fn state_derivative(&self, s: usize) -> f64 {
        let m = variables::MAX_MODES;
        let sl = slot(s);
        match (sl, self.in_use(sl)) {
            (Slot::Q(..), _) => self.state_value(s + m),
            (Slot::V(b, i), true) => self.blades[b].acceleration(self.time, i),
            (Slot::Inflow(j), true) => self.inflow_rates().map_or(0.0, |r| r[j]),
            _ => 0.0,
        }
    }

    /// dν/dt of the inflow state at the current state, 1/s.
    fn inflow_rates(&self) -> Option<[f64; 3]> {
        let d = self.inflow.as_ref()?;
        let flights = self.flight_blades()?;
        let n = flights[0].n_modes();
        let mut f = vec![0.0; flights.len() * n + 3];
        d.rates_now(&flights, self.time, &mut f);
        let at = f.len() - 3;
        Some([f[at], f[at + 1], f[at + 2]])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every state index maps to one slot and back: blade 1's are the single-blade unit's
    /// (q then q̇), the inflow the last three.
    #[test]
    fn slots_cover_the_states_once() {
        let m = variables::MAX_MODES;
        assert_eq!(slot(0), Slot::Q(0, 0));
        assert_eq!(slot(m), Slot::V(0, 0));
        assert_eq!(slot(PER_BLADE + 1), Slot::Q(1, 1));
        assert_eq!(slot(variables::N_STATES - 3), Slot::Inflow(0));
        let mut seen = std::collections::HashSet::new();
        for s in 0..variables::N_STATES {
            assert!(seen.insert(slot(s)), "{s}");
        }
    }
}
