//! What the forward-flight response is set up with: the model's parameters, resolved.

use super::strip::Strip;

/// The inflow model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InflowModel {
    /// Glauert's uniform momentum inflow of thrust W_g: `vh` = √(W_g/(2ρA_d)), m/s.
    Uniform {
        /// Hover induced velocity, m/s.
        vh: f64,
    },
    /// λ from the `inflow.nu[1..3]` inputs.
    External,
}

/// Everything the forward-flight response is set up with (the model's parameters, resolved).
#[derive(Debug, Clone)]
pub struct FlightSetup {
    /// Ω, rad/s.
    pub omega: f64,
    /// ψ₀, rad.
    pub azimuth0: f64,
    /// Base pitch (trim or fixed), rad.
    pub base_pitch: f64,
    /// Linear twist over the blade, rad (θ_tw x/l).
    pub twist: f64,
    /// The elastic twist enters θ (off: the paper's prescribed moment, Eq. 22, which for an
    /// aerodynamic centre well ahead of the elastic axis would otherwise diverge).
    pub elastic_twist: bool,
    /// Clockwise rotor (the mirror image).
    pub clockwise: bool,
    /// Precone β_p of the blade axis, rad (`rotor.precone`).
    pub precone: f64,
    /// The section's aerodynamics.
    pub strip: Strip,
    /// The inflow model.
    pub inflow: InflowModel,
    /// Lag damper c_ζ at the hinge, N m s/rad.
    pub lag_damping: f64,
    /// Modal damping ratio ζ.
    pub damping_ratio: f64,
    /// Relative local error accepted per sub-step (the embedded estimate of
    /// [`crate::numeric::lawson_dp`]).
    pub tolerance: f64,
    /// Equal sub-steps per communication step, none refused (0: adaptive).
    pub substeps: usize,
}
