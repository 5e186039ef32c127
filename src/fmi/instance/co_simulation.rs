//! The Co-Simulation functions of [`Instance`] (FMI 2.0 chapter 4): fmi2DoStep with the
//! stop time and the communication-point tolerance, input and output derivatives, the
//! status queries. The state machine and the common functions are in the parent module.

use super::{Instance, Kind, STATUS, State, Status, input_index, time_tolerance};
use crate::fmi::description;
use crate::model::variables::{Access, BaseType};
use crate::numeric::short::Exact;

impl Instance {
    fn cs_only(&self, function: &str) -> Result<(), Status> {
        if self.kind != Kind::CoSimulation {
            return Err(self.error(&format!(
                "{function}: a Co-Simulation function called on a Model Exchange instance"
            )));
        }
        Ok(())
    }

    /// fmi2DoStep.
    pub fn do_step(&mut self, current: f64, step: f64) -> Status {
        const F: &str = "fmi2DoStep";
        if let Err(s) = self.cs_only(F).and_then(|()| self.allowed(F, 4)) {
            return s;
        }
        let model = self
            .core
            .model
            .as_mut()
            .expect("initialized in StepComplete");
        let t = model.time();
        if !(step > 0.0 && step.is_finite()) {
            return self.error(&format!(
                "{F}: communicationStepSize = {} must be positive and finite",
                Exact(step)
            ));
        }
        if !current.is_finite() || (current - t).abs() > time_tolerance(t, step) {
            let msg = format!(
                "{F}: currentCommunicationPoint = {} does not match the instance time {}",
                Exact(current),
                Exact(t)
            );
            return self.error(&msg);
        }
        let end = current + step;
        if let Some(stop) = self.stop_time
            && end - stop > time_tolerance(stop, step)
        {
            return self.error(&format!(
                "{F}: the step to t = {} passes stopTime = {} (fmi2SetupExperiment)",
                Exact(end),
                Exact(stop)
            ));
        }
        if let Err(e) = crate::model::limits::check_step("communicationStepSize", current, step) {
            return self.error(&format!("{F}: {e}"));
        }
        // Step from the host's time (equal within the tolerance): no drift between the
        // clocks.
        self.outputs.clear();
        model.set_time(current);
        let result = model.step(step);
        // Interpolated inputs stand at their end-of-step values.
        if model.inputs_moving() {
            self.core.inputs = *model.inputs();
        }
        match result {
            Ok(()) => Status::Ok,
            Err(e) => self.error(&format!("{F}: {e}")),
        }
    }

    /// fmi2SetRealInputDerivatives: first derivatives of inputs (order 1; the inputs then move
    /// linearly over the following steps, integrated exactly).
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Status {
        const F: &str = "fmi2SetRealInputDerivatives";
        if let Err(s) = self.allowed(F, 1 | 2 | 4) {
            return s;
        }
        if self.kind != Kind::CoSimulation {
            return self.error(&format!(
                "{F}: a Co-Simulation function called on a Model Exchange instance"
            ));
        }
        let mut rates = self.rates();
        for ((vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let v = match self.variable(F, *vr, BaseType::Real) {
                Ok(v) => v,
                Err(s) => return s,
            };
            let Some(k) = input_index(&v.name) else {
                return self.error(&format!("{F}: {} is not an input", v.name));
            };
            if order != 1 {
                return self.error(&format!(
                    "{F}: order {order} for {}: this FMU interpolates inputs linearly (order 1)",
                    v.name
                ));
            }
            if !value.is_finite() {
                return self.error(&format!("{F}: der({}) = {value} is not finite", v.name));
            }
            rates[k] = value;
        }
        if self.before_exit() {
            self.core.input_rates = rates;
            self.invalidate();
            return Status::Ok;
        }
        self.outputs_changed();
        let result = match self.core.model.as_mut() {
            Some(model) => model.set_input_rates(rates),
            None => Ok(()),
        };
        if let Err(e) = result {
            return self.error(&format!("{F}: {e}"));
        }
        self.core.input_rates = rates;
        Status::Ok
    }

    /// fmi2GetRealOutputDerivatives: exact time derivatives (order 1 or 2) of outputs.
    pub fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> Status {
        const F: &str = "fmi2GetRealOutputDerivatives";
        if let Err(s) = self.allowed(F, 4 | 8 | 16 | 32 | 64) {
            return s;
        }
        if self.kind != Kind::CoSimulation {
            return self.error(&format!(
                "{F}: a Co-Simulation function called on a Model Exchange instance"
            ));
        }
        if self.core.model.is_none() {
            return self.error(&format!("{F}: no values: the model failed to initialize"));
        }
        // Every output's derivative of one order comes from one evaluation (for forward flight
        // and the frame outputs a numerical difference over copies of the model stepped
        // ahead: once per order and call, not once per variable).
        let mut by_order: [Option<crate::model::Outputs>;
            description::MAX_OUTPUT_DERIVATIVE_ORDER as usize + 1] = Default::default();
        for ((vr, &order), out) in vrs.iter().zip(orders).zip(values.iter_mut()) {
            let v = match self.variable(F, *vr, BaseType::Real) {
                Ok(v) => v,
                Err(s) => return s,
            };
            let Access::Output(get) = v.access else {
                return self.error(&format!("{F}: {} is not an output", v.name));
            };
            if !(1..=description::MAX_OUTPUT_DERIVATIVE_ORDER as i32).contains(&order) {
                return self.error(&format!(
                    "{F}: order {order} for {}: must be 1..={}",
                    v.name,
                    description::MAX_OUTPUT_DERIVATIVE_ORDER
                ));
            }
            let model = self.core.model.as_ref().expect("checked above");
            let derivatives = by_order[order as usize]
                .get_or_insert_with(|| model.output_derivatives(order as usize));
            *out = get.of(derivatives);
            if !out.is_finite() {
                return self.error(&format!(
                    "{F}: d{order}({})/dt{order} evaluated to {out}",
                    v.name
                ));
            }
        }
        Status::Ok
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime) and friends: the current time.
    pub fn last_successful_time(&self) -> Result<f64, Status> {
        self.cs_only("fmi2GetRealStatus")?;
        self.allowed("fmi2GetRealStatus", STATUS)?;
        Ok(self
            .core
            .model
            .as_ref()
            .map_or(self.core.start_time, |m| m.time()))
    }

    /// fmi2GetBooleanStatus(fmi2Terminated).
    pub fn terminated(&self) -> Result<bool, Status> {
        self.cs_only("fmi2GetBooleanStatus")?;
        self.allowed("fmi2GetBooleanStatus", STATUS)?;
        Ok(self.core.state == State::Terminated)
    }
}
