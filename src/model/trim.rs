//! The rotor's trim (`trim.mode = thrust_and_moments`, issue 13 §4): the controls solved by
//! [`crate::flight::trim`] at initialization (and again at a rotor-speed change) for
//! `trim.thrust_target` and zero mean hub roll and pitch moments at the inputs' flight
//! condition, reported as `trim.collective`, `trim.cyclic_cos`, `trim.cyclic_sin` and added
//! to the pitch inputs; at initialization the blades start on the trimmed periodic orbit
//! (and the Pitt–Peters state at its steady value), not from the initial shape of
//! Eqs. 30–31.

use super::{Dynamics, Inputs, Model, ModelError, RootKind, TrimMode, dynamics};
use crate::flight::FlightResponse;
use crate::flight::trim::{self, Problem, Sample};

/// Largest |pitch| a trim iterates to with an airfoil table, rad (45°).
const TABLE_PITCH_LIMIT: f64 = std::f64::consts::FRAC_PI_4;

impl Model {
    /// Whether the trim is asked for.
    pub(super) fn trims(&self) -> bool {
        self.params.flight.trim == TrimMode::ThrustAndMoments
    }

    /// Solve the trim at the current inputs into `derived.trim`; with `start`, put the
    /// blades on the trimmed orbit at the current time (and the inflow at its steady state).
    pub(super) fn trim_rotor(&mut self, start: bool) -> Result<(), ModelError> {
        let Dynamics::Flight(first) = &self.blades[0] else {
            return Err(ModelError(
                "trim.mode = thrust_and_moments: the trim needs the blade-element response \
                 (aero.model = paper was chosen)"
                    .into(),
            ));
        };
        let f = &self.params.flight;
        if f.root == RootKind::Hinged && self.params.root_offset == 0.0 && f.flap_stiffness == 0.0 {
            return Err(ModelError(
                "trim.mode = thrust_and_moments: a centrally hinged rotor (hinge.offset = 0, \
                 hinge.flap_stiffness = 0) puts no flap moment on the hub, so zero hub \
                 moments do not determine the cyclic; give a hinge offset or a flap spring"
                    .into(),
            ));
        }
        let mut blade: FlightResponse = (**first).clone();
        blade.set_inputs(self.inputs, Inputs::ZERO);
        let (r0, clockwise) = (self.extras.root_offset, self.params.flight.clockwise);
        let measure = |b: &FlightResponse, t: f64| {
            let f = b.outputs(t);
            let o = dynamics::complete_flight(&f, b.azimuth(t), r0, clockwise);
            Sample {
                thrust: o.root_shear,
                roll: o.hub_moment[0],
                pitch: o.hub_moment[1],
                lift: f.base.aero_lift,
                lift_moment: f.lift_moment,
            }
        };
        let table = self.airfoil.is_some();
        let problem = Problem {
            thrust: self.params.flight.thrust_target,
            blades: self.blades.len(),
            t0: self.time,
            pitt_peters: self.inflow.is_some(),
            // Linear lift holds within the model's pitch range; a table carries its own stall
            // (ours: 45 degrees, deep in it).
            pitch_limit: if table {
                TABLE_PITCH_LIMIT
            } else {
                crate::aero::MAX_TRIM_PITCH
            },
            pitch_model: if table {
                "the airfoil table's trim range"
            } else {
                "linear unstalled lift"
            },
        };
        let solved = trim::solve(&blade, &problem, &measure)?;
        self.derived.trim = solved.controls;
        if start {
            for (b, y) in self.blades.iter_mut().zip(&solved.states) {
                if let Dynamics::Flight(f) = b {
                    f.set_y(y);
                }
            }
            if let Some(d) = &mut self.inflow {
                *d = crate::flight::rotor::DynamicInflow::new(solved.nu);
            }
        }
        self.apply_inputs();
        Ok(())
    }
}
