//! The Model Exchange functions of [`Instance`] (FMI 2.0 chapter 3): time, continuous
//! states and their derivatives, event mode. The state machine and the common functions are
//! in the parent module.

use super::{CONTINUOUS, EVENT, Instance, Kind, State, Status};
use crate::model::Model;
use crate::model::variables;

impl Instance {
    fn me_model(&mut self, function: &str, mask: u32) -> Result<&mut Model, Status> {
        if self.kind != Kind::ModelExchange {
            return Err(self.error(&format!(
                "{function}: a Model Exchange function called on a Co-Simulation instance"
            )));
        }
        self.allowed(function, mask)?;
        if self.core.state == State::InitializationMode {
            self.ensure_model(function)?;
        }
        if self.core.model.is_none() {
            return Err(self.error(&format!(
                "{function}: no values: the model failed to initialize"
            )));
        }
        Ok(self.core.model.as_mut().expect("checked above"))
    }

    /// fmi2SetTime.
    pub fn set_time(&mut self, t: f64) -> Status {
        const F: &str = "fmi2SetTime";
        if let Err(e) = crate::model::limits::check_time("time", t) {
            return self.error(&format!("{F}: {e}"));
        }
        match self.me_model(F, EVENT | CONTINUOUS) {
            Ok(m) => {
                m.set_time(t);
                self.outputs_changed();
                Status::Ok
            }
            Err(s) => s,
        }
    }

    /// fmi2SetContinuousStates: x = per blade (q₁…q_M, q̇₁…q̇_M), M = MAX_MODES, for
    /// MAX_BLADES blades, then the three inflow states (`model::states`). FMI 2 fixes the
    /// state count in the XML, so all are declared whatever `solver.modes` and
    /// `rotor.blades` are; the slots not in use are spare states, decoupled from the rotor:
    /// a set is kept and read back, with d(q)/dt = q̇ and d(q̇)/dt = 0 (so an integrator's
    /// finite-difference Jacobian, which perturbs every state, sees a consistent system),
    /// and no output depends on them ([`Model::set_states`]).
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        const F: &str = "fmi2SetContinuousStates";
        if x.len() != variables::N_STATES {
            return self.error(&format!(
                "{F}: nx = {}, this FMU has {} states",
                x.len(),
                variables::N_STATES
            ));
        }
        if let Some(bad) = x.iter().position(|v| !v.is_finite()) {
            return self.error(&format!(
                "{F}: state {} = {} is not finite",
                bad + 1,
                x[bad]
            ));
        }
        match self.me_model(F, CONTINUOUS) {
            Ok(m) => {
                m.set_states(x);
                self.outputs_changed();
                Status::Ok
            }
            Err(s) => s,
        }
    }

    /// fmi2GetContinuousStates.
    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Status {
        self.states_into(
            "fmi2GetContinuousStates",
            2 | EVENT | CONTINUOUS | 32 | 64,
            x,
            false,
        )
    }

    /// fmi2GetDerivatives.
    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Status {
        self.states_into("fmi2GetDerivatives", EVENT | CONTINUOUS | 32 | 64, dx, true)
    }

    fn states_into(
        &mut self,
        function: &str,
        mask: u32,
        out: &mut [f64],
        derivative: bool,
    ) -> Status {
        if out.len() != variables::N_STATES {
            return self.error(&format!(
                "{function}: nx = {}, this FMU has {} states",
                out.len(),
                variables::N_STATES
            ));
        }
        match self.me_model(function, mask) {
            Ok(m) => {
                if derivative {
                    m.state_derivatives(out);
                } else {
                    for (i, x) in out.iter_mut().enumerate() {
                        *x = m.state_value(i);
                    }
                }
                if let Some(bad) = out.iter().position(|x| !x.is_finite()) {
                    return self.error(&format!(
                        "{function}: state {} evaluated to {}",
                        bad + 1,
                        out[bad]
                    ));
                }
                Status::Ok
            }
            Err(s) => s,
        }
    }

    /// fmi2GetNominalsOfContinuousStates: 1 for every state (the modal coordinates of the
    /// default blade are of order 0.1, their velocities of order 1-10).
    pub fn get_nominals(&mut self, x: &mut [f64]) -> Status {
        const F: &str = "fmi2GetNominalsOfContinuousStates";
        if self.kind != Kind::ModelExchange {
            return self.error(&format!(
                "{F}: a Model Exchange function called on a Co-Simulation instance"
            ));
        }
        if let Err(s) = self.allowed(F, 1 | EVENT | CONTINUOUS | 32 | 64) {
            return s;
        }
        if x.len() != variables::N_STATES {
            return self.error(&format!(
                "{F}: nx = {}, this FMU has {} states",
                x.len(),
                variables::N_STATES
            ));
        }
        x.iter_mut().for_each(|v| *v = 1.0);
        Status::Ok
    }

    /// fmi2GetEventIndicators: this FMU has none.
    pub fn get_event_indicators(&mut self, n: usize) -> Status {
        const F: &str = "fmi2GetEventIndicators";
        if n != 0 {
            return self.error(&format!("{F}: ni = {n}, this FMU has no event indicators"));
        }
        match self.me_model(F, 2 | EVENT | CONTINUOUS | 32 | 64) {
            Ok(_) => Status::Ok,
            Err(s) => s,
        }
    }

    /// fmi2EnterEventMode.
    pub fn enter_event_mode(&mut self) -> Status {
        match self.me_model("fmi2EnterEventMode", EVENT | CONTINUOUS) {
            Ok(_) => {
                self.core.state = State::EventMode;
                Status::Ok
            }
            Err(s) => s,
        }
    }

    /// fmi2NewDiscreteStates: nothing discrete here; returns valuesOfContinuousStatesChanged
    /// (FMI 2.0 section 3.2.2): true once after a rotor-speed change in Event Mode, whose
    /// projection on the new modes changed the states.
    pub fn new_discrete_states(&mut self) -> Result<bool, Status> {
        self.me_model("fmi2NewDiscreteStates", EVENT)?;
        Ok(std::mem::take(&mut self.states_changed))
    }

    /// fmi2EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&mut self) -> Status {
        match self.me_model("fmi2EnterContinuousTimeMode", EVENT) {
            Ok(_) => {
                self.core.state = State::ContinuousTimeMode;
                Status::Ok
            }
            Err(s) => s,
        }
    }

    /// fmi2CompletedIntegratorStep: no events, no termination.
    pub fn completed_integrator_step(&mut self) -> Status {
        match self.me_model("fmi2CompletedIntegratorStep", CONTINUOUS) {
            Ok(_) => Status::Ok,
            Err(s) => s,
        }
    }
}
