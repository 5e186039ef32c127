//! The forward-flight parameters and which response a model uses.
//!
//! `aero.model = auto` (the default) keeps the paper's exact hover stepping whenever nothing
//! of forward flight is asked for — every forward-flight parameter at its default and every
//! forward-flight input zero at initialization — so that every result of the paper holds
//! unchanged; anything else selects the blade-element response of [`crate::flight`]. Under
//! the paper model a forward-flight input set away from zero after initialization is refused
//! with an error that says to choose `aero.model = blade_element`.

use super::{Input, Inputs, ModelError, Parameters, check};
use crate::flight::{FlightSetup, InflowModel, Strip};
use crate::numeric::short::Short;

/// `aero.model` (INTERFACE.md numbering, from 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AeroModel {
    /// The paper's model unless forward flight is asked for.
    Auto = 1,
    /// The paper's prescribed hover loads, stepped exactly (Eqs. 21–25, 46–49).
    Paper = 2,
    /// Quasi-steady blade-element loads in forward flight with the blade's motion, stepped
    /// by Lawson's RK4.
    BladeElement = 3,
    /// No aerodynamic load and no inflow (ground-resonance and shake tests): the
    /// blade-element response with every strip load zero, the inertial, hub-motion, gravity,
    /// hinge and centrifugal loads kept ([`Parameters::flight_setup`]).
    None = 4,
}

/// `blade.root`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RootKind {
    /// Hingeless: w = w′ = v = v′ = θ = 0 at the root.
    Clamped = 1,
    /// Flap and lag hinges at the root (radius `hinge.offset`) with springs and a lag damper.
    Hinged = 2,
}

/// `rotor.inflow`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InflowKind {
    /// Glauert's uniform momentum inflow of the gross weight.
    Uniform = 1,
    /// Pitt–Peters three-state dynamic inflow driven by the rotor's thrust and moments.
    PittPeters = 2,
    /// λ = ν0 + (r/R)(νs sin ψ + νc cos ψ) from the `inflow.nu` inputs.
    External = 3,
    /// Uniform inflow of the rotor's own current thrust: Glauert's momentum inflow reached
    /// through the first-order lag of the uniform row of Pitt–Peters
    /// ([`crate::flight::rotor::InflowDynamics::Momentum`]).
    Momentum = 4,
    /// The default: `momentum` for a rotor of two blades or more, `uniform` for the paper's
    /// blade alone and under `aero.model = paper` ([`FlightParameters::inflow_kind`]).
    Auto = 5,
}

/// `trim.mode`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrimMode {
    /// The controls are the inputs alone.
    None = 1,
    /// Collective and cyclics solved at initialization for `trim.thrust_target` and zero
    /// mean hub roll and pitch moments ([`crate::flight::trim`]).
    ThrustAndMoments = 2,
}

macro_rules! from_index {
    ($t:ty, $($v:ident = $i:literal),+) => {
        impl $t {
            /// From the 1-based enumeration value.
            pub fn from_index(i: i32) -> Option<Self> {
                match i {
                    $($i => Some(<$t>::$v),)+
                    _ => None,
                }
            }
        }
    };
}
from_index!(AeroModel, Auto = 1, Paper = 2, BladeElement = 3, None = 4);
from_index!(RootKind, Clamped = 1, Hinged = 2);
from_index!(
    InflowKind,
    Uniform = 1,
    PittPeters = 2,
    External = 3,
    Momentum = 4,
    Auto = 5
);
from_index!(TrimMode, None = 1, ThrustAndMoments = 2);

/// The forward-flight parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct FlightParameters {
    /// `aero.model`.
    pub model: AeroModel,
    /// `blade.root`.
    pub root: RootKind,
    /// `hinge.offset`, m: the hinges' radius (with `blade.root = hinged` the blade starts
    /// there).
    pub hinge_offset: f64,
    /// `hinge.flap_stiffness`, N m/rad.
    pub flap_stiffness: f64,
    /// `hinge.lag_stiffness`, N m/rad.
    pub lag_stiffness: f64,
    /// `hinge.lag_damping`, N m s/rad.
    pub lag_damping: f64,
    /// `blade.twist`, rad over the blade (θ_tw x/l).
    pub twist: f64,
    /// `aero.tip_loss`.
    pub tip_loss: bool,
    /// `aero.airfoil_table`: a C81 or CSV table file, empty for linear lift.
    pub airfoil_table: String,
    /// `aero.drag_coefficient` c_d0 of linear lift.
    pub drag_coefficient: f64,
    /// `aero.speed_of_sound`, m/s.
    pub speed_of_sound: f64,
    /// `rotor.inflow`.
    pub inflow: InflowKind,
    /// `rotor.clockwise`.
    pub clockwise: bool,
    /// `rotor.blades`: the blade count of Prandtl's tip loss.
    pub blades: i32,
    /// `aero.elastic_twist`: the elastic twist enters the angle of attack.
    pub elastic_twist: bool,
    /// `solver.tolerance`: the relative local error per sub-step of the forward-flight
    /// stepping, and of the hover stepping with aerodynamic damping under a gust.
    pub tolerance: f64,
    /// `solver.substeps`: equal sub-steps of every forward-flight communication step, none
    /// refused (0: adaptive, sized by `solver.tolerance`).
    pub substeps: i32,
    /// `trim.mode`.
    pub trim: TrimMode,
    /// `trim.thrust_target`, N: the rotor thrust the trim solves for.
    pub thrust_target: f64,
}

/// The default `trim.thrust_target`, N: the default `aero.gross_weight`.
pub const DEFAULT_THRUST_TARGET: f64 = super::parameters::DEFAULT_GROSS_WEIGHT;

/// Largest |`trim.thrust_target`|, N (ours: 100 times the default, past any helicopter).
pub const MAX_THRUST_TARGET: f64 = 100.0 * DEFAULT_THRUST_TARGET;

/// The range of `solver.tolerance`, both ends accepted (ours). A relative local error of
/// 1e-12 is about 4500 units in the last place of the state: below it the step-doubling
/// difference of a sub-step is more and more the rounding of its own stage sums, and the step
/// control would halve without end; above 1e-2 the estimate is no longer a local error.
pub const TOLERANCE_RANGE: (f64, f64) = (1e-12, 1e-2);

impl Default for FlightParameters {
    fn default() -> Self {
        FlightParameters {
            model: AeroModel::Auto,
            root: RootKind::Clamped,
            hinge_offset: 0.0,
            flap_stiffness: 0.0,
            lag_stiffness: 0.0,
            lag_damping: 0.0,
            twist: 0.0,
            tip_loss: false,
            airfoil_table: String::new(),
            drag_coefficient: 0.0,
            speed_of_sound: 340.3,
            inflow: InflowKind::Auto,
            clockwise: false,
            blades: 1,
            elastic_twist: false,
            tolerance: 1e-7,
            substeps: 0,
            trim: TrimMode::None,
            thrust_target: DEFAULT_THRUST_TARGET,
        }
    }
}

/// Largest `solver.substeps`: the most sub-steps a forward-flight communication step takes
/// ([`crate::flight::response::MAX_SUBSTEPS`]).
pub const MAX_SUBSTEPS: i32 = crate::flight::response::MAX_SUBSTEPS as i32;

/// Largest `rotor.blades`.
pub const MAX_BLADES: i32 = crate::response::MAX_BLADES as i32;

impl FlightParameters {
    /// Range checks, naming the parameter and its value.
    pub fn validate(&self) -> Result<(), ModelError> {
        check(
            "hinge.offset",
            self.hinge_offset,
            self.hinge_offset >= 0.0,
            "must be zero or positive",
        )?;
        for (name, v) in [
            ("hinge.flap_stiffness", self.flap_stiffness),
            ("hinge.lag_stiffness", self.lag_stiffness),
            ("hinge.lag_damping", self.lag_damping),
        ] {
            check(name, v, v >= 0.0, "must be zero or positive")?;
        }
        check(
            "blade.twist",
            self.twist,
            self.twist.abs() <= 1.0,
            "must lie within ±1 rad over the blade",
        )?;
        check(
            "aero.drag_coefficient",
            self.drag_coefficient,
            (0.0..=2.0).contains(&self.drag_coefficient),
            "must lie in [0, 2]",
        )?;
        check(
            "aero.speed_of_sound",
            self.speed_of_sound,
            self.speed_of_sound >= super::POSITIVE_MIN,
            super::POSITIVE,
        )?;
        check(
            "solver.tolerance",
            self.tolerance,
            (TOLERANCE_RANGE.0..=TOLERANCE_RANGE.1).contains(&self.tolerance),
            "must lie in [1e-12, 0.01]",
        )?;
        if !(0..=MAX_SUBSTEPS).contains(&self.substeps) {
            return Err(ModelError(format!(
                "solver.substeps = {}: must lie in 0..={MAX_SUBSTEPS} (0: adaptive sub-steps \
                 within solver.tolerance)",
                self.substeps
            )));
        }
        check(
            "trim.thrust_target",
            self.thrust_target,
            self.thrust_target.abs() <= MAX_THRUST_TARGET,
            &format!("must lie within ±{MAX_THRUST_TARGET} N"),
        )?;
        if !(1..=MAX_BLADES).contains(&self.blades) {
            return Err(ModelError(format!(
                "rotor.blades = {}: must lie in 1..={MAX_BLADES}",
                self.blades
            )));
        }
        if self.model == AeroModel::Paper && self.inflow == InflowKind::Momentum {
            return Err(ModelError(
                "rotor.inflow = momentum: the inflow of the rotor's own thrust needs the \
                 blade-element response (the paper model's loads take the gross weight's \
                 inflow, Eq. 24); choose aero.model = auto or blade_element"
                    .into(),
            ));
        }
        if self.model == AeroModel::Paper && self.trim != TrimMode::None {
            return Err(ModelError(
                "trim.mode = thrust_and_moments: the trim needs the blade-element response; \
                 choose aero.model = auto or blade_element"
                    .into(),
            ));
        }
        if self.model == AeroModel::None {
            if self.trim != TrimMode::None {
                return Err(ModelError(
                    "trim.mode = thrust_and_moments: aero.model = none has no aerodynamic load \
                     to trim the thrust and moments with; choose trim.mode = none"
                        .into(),
                ));
            }
            // Under `none` there is no inflow. `uniform` (the default) is read as that: its
            // induced velocity is zero. An inflow the user chose on purpose (a dynamic inflow
            // driven by the aerodynamic loads, or a host's prescribed one) cannot act and is
            // refused rather than silently dropped.
            if matches!(self.inflow, InflowKind::PittPeters | InflowKind::External) {
                return Err(ModelError(format!(
                    "rotor.inflow = {}: aero.model = none has no aerodynamic load and no \
                     inflow; choose rotor.inflow = uniform (no induced inflow under none) or \
                     another aero.model",
                    match self.inflow {
                        InflowKind::PittPeters => "pitt_peters",
                        _ => "external",
                    }
                )));
            }
        }
        if self.model == AeroModel::Paper
            && self.root == RootKind::Hinged
            && self.lag_damping != 0.0
        {
            return Err(ModelError(format!(
                "hinge.lag_damping = {}: a lag damper is not a modal damping, which the paper \
                 model's exact stepping needs; choose aero.model = blade_element",
                self.lag_damping
            )));
        }
        Ok(())
    }

    /// The inflow model `rotor.inflow` stands for: `auto` is `momentum` for a rotor of two
    /// blades or more (the inflow of its own thrust, what a rotor's user expects) and
    /// `uniform` for one blade (the paper's Eq. 24, so that its results hold) and under
    /// `aero.model = paper` (whose prescribed loads take the gross weight's inflow). A
    /// rule, not a start value that follows `rotor.blades`: FMI declares one start value.
    pub fn inflow_kind(&self) -> InflowKind {
        match self.inflow {
            InflowKind::Auto if self.blades >= 2 && self.model != AeroModel::Paper => {
                InflowKind::Momentum
            }
            InflowKind::Auto => InflowKind::Uniform,
            k => k,
        }
    }

    /// The forward-flight parameter that asks for the blade-element response, if any.
    pub fn asks_for_flight(&self) -> Option<&'static str> {
        let d = FlightParameters::default();
        if matches!(self.model, AeroModel::BladeElement | AeroModel::None) {
            Some("aero.model")
        } else if self.root != d.root {
            Some("blade.root")
        } else if self.twist != 0.0 {
            Some("blade.twist")
        } else if self.tip_loss {
            Some("aero.tip_loss")
        } else if !self.airfoil_table.trim().is_empty() {
            Some("aero.airfoil_table")
        } else if self.drag_coefficient != 0.0 {
            Some("aero.drag_coefficient")
        } else if self.inflow_kind() != InflowKind::Uniform {
            Some("rotor.inflow")
        } else if self.clockwise {
            Some("rotor.clockwise")
        } else if self.elastic_twist {
            Some("aero.elastic_twist")
        } else if self.trim != d.trim {
            Some("trim.mode")
        } else {
            None
        }
    }
}

impl Parameters {
    /// Whether the model uses the blade-element response for these inputs at
    /// initialization (module documentation).
    pub fn uses_flight(&self, inputs: &Inputs) -> bool {
        match self.flight.model {
            AeroModel::Paper => false,
            AeroModel::BladeElement | AeroModel::None => true,
            AeroModel::Auto => {
                self.flight.asks_for_flight().is_some()
                    || inputs.any_flight().is_some()
                    || self.precone != 0.0
            }
        }
    }

    /// The forward-flight setup at base pitch `base_pitch`.
    pub fn flight_setup(
        &self,
        base_pitch: f64,
        polar: Option<std::sync::Arc<dyn crate::flight::Polar>>,
    ) -> FlightSetup {
        let f = &self.flight;
        // `aero.model = none`: the strips see air of zero density, so that every strip load
        // (normal, in-plane, moment, of the linear lift and of an airfoil table alike) is
        // exactly zero while the kinematics (U_T, U_P, α) keep their meaning; and no induced
        // inflow (Glauert's inflow of a zero hover velocity is zero).
        let aero = f.model != AeroModel::None;
        FlightSetup {
            omega: self.omega,
            azimuth0: self.azimuth,
            base_pitch,
            twist: f.twist,
            elastic_twist: f.elastic_twist,
            clockwise: f.clockwise,
            precone: self.precone,
            strip: Strip {
                rho: if aero { self.rho } else { 0.0 },
                chord: self.section.chord,
                lift_slope: self.lift_slope,
                cd0: f.drag_coefficient,
                arm: self.moment_arm,
                speed_of_sound: f.speed_of_sound,
                tip_loss_blades: f.tip_loss.then_some(f.blades as f64),
                polar,
            },
            inflow: match f.inflow_kind() {
                _ if !aero => InflowModel::Uniform { vh: 0.0 },
                // Pitt–Peters and momentum hand the blades their state as the external
                // (ν0, νs, νc).
                InflowKind::External | InflowKind::PittPeters | InflowKind::Momentum => {
                    InflowModel::External
                }
                // Under trim the uniform inflow is the trimmed thrust's (the rotor carries
                // trim.thrust_target); else the gross weight's (Eq. 24).
                _ => InflowModel::Uniform {
                    vh: crate::aero::hover_inflow(
                        if f.trim == TrimMode::ThrustAndMoments {
                            f.thrust_target.abs()
                        } else {
                            self.gross_weight
                        },
                        self.rho,
                        self.disk_area,
                    ),
                },
            },
            lag_damping: f.lag_damping,
            damping_ratio: self.damping_ratio,
            tolerance: f.tolerance,
            substeps: f.substeps.max(0) as usize,
        }
    }
}

/// The advance ratio μ = in-plane hub airspeed / ΩR must not pass 1 (ours: past it the
/// retreating side is in reverse flow beyond the hub and the quasi-steady strip theory is
/// outside its range); a rotor at rest in a wind is refused likewise.
pub fn check_advance_ratio(params: &Parameters, inputs: &Inputs) -> Result<(), ModelError> {
    let [vx, vy, _] = inputs.vec3(Input::HubVelocityX);
    let vip = (vx * vx + vy * vy).sqrt();
    if vip == 0.0 {
        return Ok(());
    }
    let radius = params.root_offset + params.length;
    let mu = vip / (params.omega * radius);
    if mu.is_nan() || mu > 1.0 {
        return Err(ModelError(format!(
            "hub.velocity = ({}, {}, ..) m/s: advance ratio mu = {} at rotor.omega = {} \
             rad/s and radius {} m passes 1 (reverse flow beyond the hub on the \
             retreating side; outside the quasi-steady strip theory)",
            Short(vx),
            Short(vy),
            Short(mu),
            Short(params.omega),
            Short(radius)
        )));
    }
    Ok(())
}
