//! A blade's communication step, and the pieces a rotor's step shares with it: the sub-step
//! control of [`crate::numeric::lawson_dp`] set up from the model's parameters, and the
//! failures in the model's words.
//!
//! Adaptive (`solver.substeps = 0`): the sub-steps are at most [`MAX_AZIMUTH_STEP`] of
//! azimuth and start from the size the last accepted sub-step's controller proposed (state
//! of the response, saved with an FMU state), so that a step neither starts from a size that
//! nearly always fails nor depends on what the host's step was before (ours). Fixed: the
//! given number of equal sub-steps, none refused, the estimate still reported.

use super::{FlightResponse, FlightSetup, MAX_AZIMUTH_STEP, MAX_SUBSTEPS, non_finite_message};
use crate::model::work;
use crate::numeric::lawson_dp::{Control, Failure, LawsonDp54};
use crate::numeric::short::Short;
use crate::response::ResponseError;

/// The sub-step control of a step of `h` s under `setup` within `budget` load points, one
/// evaluation of the forcing costing `per_evaluation` ([`work`]); `what` names the step
/// ("the forward-flight step", "the rotor step") in a refusal.
pub(crate) fn control(
    what: &str,
    setup: &FlightSetup,
    h: f64,
    budget: f64,
    per_evaluation: f64,
) -> Result<Control, ResponseError> {
    let omega = setup.omega.abs();
    let first = ((h * omega) / MAX_AZIMUTH_STEP).ceil().max(1.0);
    if setup.substeps == 0 && first > MAX_SUBSTEPS as f64 {
        return Err(ResponseError(format!(
            "{what} of {h} s sweeps {:.0} revolutions: more than {MAX_SUBSTEPS} sub-steps of \
             at most 5 degrees; take shorter communication steps",
            h * omega / std::f64::consts::TAU
        )));
    }
    let evaluations = (budget / per_evaluation).floor();
    Ok(Control {
        tolerance: setup.tolerance,
        fixed: setup.substeps,
        max_substep: if omega > 0.0 {
            MAX_AZIMUTH_STEP / omega
        } else {
            f64::INFINITY
        },
        max_substeps: MAX_SUBSTEPS,
        max_evaluations: if evaluations >= usize::MAX as f64 {
            usize::MAX
        } else {
            evaluations.max(0.0) as usize
        },
    })
}

/// A failed advance in the model's words: `what` the step, from `t` over `h`, of `blades`
/// blades of `modes` modes at `stations` stations.
pub(crate) fn failure(
    what: &str,
    (t, h): (f64, f64),
    f: Failure,
    tolerance: f64,
    (blades, modes, stations): (usize, usize, usize),
) -> ResponseError {
    let at = format!("{what} from t = {} s over {} s", Short(t), Short(h));
    ResponseError(match f {
        Failure::NonFinite(nf) => {
            format!("{at} stopped: {}", non_finite_message(&nf, modes, blades))
        }
        Failure::Tolerance { substeps, error } => format!(
            "{at} did not meet solver.tolerance = {} within {MAX_SUBSTEPS} sub-steps ({substeps} \
             asked, estimated error {}): the loads change faster than the integrator resolves",
            Short(tolerance),
            Short(error)
        ),
        Failure::Work { substeps, .. } => work::refused(
            &format!(
                "{at} ({substeps} sub-steps, {}{modes} modes at {stations} stations)",
                if blades > 1 {
                    format!("{blades} blades of ")
                } else {
                    String::new()
                }
            ),
            work::step_pass(blades, modes, stations, substeps),
            "take shorter communication steps",
        ),
    })
}

impl FlightResponse {
    /// Advance from `t` by `h` (the sub-steps of the module documentation).
    pub fn step(&mut self, t: f64, h: f64) -> Result<(), ResponseError> {
        self.step_within(t, h, work::MAX_WORK).map(|_| ())
    }

    /// [`FlightResponse::step`] within `budget` load points ([`work`]): a sub-step that
    /// would take the step's work past it refuses the step (nothing has moved); returns the
    /// work spent.
    pub(crate) fn step_within(
        &mut self,
        t: f64,
        h: f64,
        budget: f64,
    ) -> Result<f64, ResponseError> {
        let stations = self.stations.len();
        let per = work::load(self.n, stations);
        let what = "the forward-flight step";
        let control = control(what, &self.setup, h, budget, per)?;
        let (inputs, rates) = (self.inputs, self.rates);
        let mut y = self.y.clone();
        let mut stepper = std::mem::replace(&mut self.stepper, LawsonDp54::new(Vec::new(), 0.0, 0));
        let this = &*self;
        let mut force = |tau: f64, y: &[f64], f: &mut [f64]| {
            let at = inputs.advanced(&rates, tau - t);
            this.forces(tau, y, &at, f, None);
        };
        let result = stepper.advance(t, h, &mut y, &mut force, &control, self.step_size);
        self.stepper = stepper;
        let a = result
            .map_err(|e| failure(what, (t, h), e, self.setup.tolerance, (1, self.n, stations)))?;
        self.y = y;
        self.last_error = a.error;
        self.step_size = a.next;
        Ok(a.evaluations as f64 * per)
    }
}
