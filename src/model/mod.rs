//! The one model type the FMI layer and the C API wrap, in the manner of OpenFAST's module
//! framework: typed [`Parameters`], [`Inputs`], state and [`Outputs`], with
//! [`Model::new`] (init), [`Model::step`] (update states) and [`Model::outputs`] (calculate
//! outputs). Nothing here knows of FMI or C.
//!
//! Time stepping is the exact modal response of [`crate::response`] on the finite-element
//! modes, from the initial shape of Eqs. 30–31 (w = w_slope·x, θ = θ_slope·x, at rest) or
//! the steady state under the start's loads (`init.state`, [`start`]).

pub mod dynamics;
pub mod feedthrough;
pub mod flight;
pub mod input;
pub mod limits;
pub mod linearize;
mod parameters;
mod rotor;
mod shared;
pub mod sources;
mod start;
mod state_checks;
pub mod states;
mod trim;
pub mod variables;
pub mod work;

pub use dynamics::Dynamics;
pub use flight::{AeroModel, FlightParameters, InflowKind, RootKind, TrimMode};
pub use input::{Input, Inputs, N_INPUTS};
pub use parameters::{Parameters, PitchMode, disk_loading_lift};
pub use sources::SourceFile;
pub use start::InitState;
pub use states::{DynamicState, Slot};

use crate::aero;
use crate::blade::BladeFile;
use crate::numeric::short::Short;
use crate::response::RotorOutputs;
use crate::response::{LoadInputs, Response, ResponseError};
use crate::section::SectionProperties;
use crate::structure::closed_form::PaperFrequencies;
use crate::structure::fem::{FeModel, ModeKind, Modes, StructureError};
use std::fmt;
use std::sync::{Arc, OnceLock};

/// A known of a directional derivative: an input or a continuous state (0..MAX_MODES: qᵢ,
/// then q̇ᵢ).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Known {
    /// An input.
    Input(Input),
    /// A Model Exchange state.
    State(usize),
}

/// Quantities computed from the parameters at initialization (calculated parameters).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Derived {
    /// The section in use.
    pub section: SectionProperties,
    /// Closed-form frequencies at Ω.
    pub paper: PaperFrequencies,
    /// The solved trim pitch, rad; reported under `fixed` too, NaN there if trim is unreachable.
    pub pitch_trim: f64,
    /// Hover inflow u_p of Eq. 24, m/s.
    pub inflow_hover: f64,
    /// The trimmed controls (θ₀, θ_1c, θ_1s) added to the pitch inputs, rad (0 unless
    /// `trim.mode = thrust_and_moments`; [`trim`]).
    pub trim: [f64; 3],
}

/// Why a model could not be built or advanced; names the variable and its value.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelError(pub String);

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ModelError {}

impl From<crate::section::SectionError> for ModelError {
    fn from(e: crate::section::SectionError) -> Self {
        ModelError(e.0)
    }
}

impl From<StructureError> for ModelError {
    fn from(e: StructureError) -> Self {
        ModelError(e.to_string())
    }
}

impl From<ResponseError> for ModelError {
    fn from(e: ResponseError) -> Self {
        ModelError(e.0)
    }
}

impl From<aero::AeroError> for ModelError {
    fn from(e: aero::AeroError) -> Self {
        ModelError(e.0)
    }
}

pub(crate) fn check(name: &str, value: f64, ok: bool, what: &str) -> Result<(), ModelError> {
    crate::numeric::require(name, value, ok, what).map_err(ModelError)
}

/// The blade: parameters, inputs, derived quantities, state.
#[derive(Debug, Clone)]
pub struct Model {
    params: Parameters,
    inputs: Inputs,
    /// The inputs the derivation (trim, and the beam at the trim pitch) was made at: those of
    /// initialization or of the last rotor-speed change.
    trim_inputs: Inputs,
    derived: Derived,
    /// Shared, immutable once derived: a clone (an FMU state, the directional derivative's
    /// perturbed copies) does not copy the dense matrices.
    fe: Arc<FeModel>,
    modes: Arc<shared::SharedModes>,
    /// The modes reported beyond the kept ones, solved on first read.
    reported: Arc<Reported>,
    /// The blade file of `blade.properties`, read once at initialization.
    blade: Option<Arc<BladeFile>>,
    /// The blades' responses (`rotor.blades` = N of them), blade 1 first; blade k at
    /// ψₖ = ψ + 2π(k−1)/N. They share the finite-element model and the modes.
    blades: Vec<Dynamics>,
    /// The rotor's inflow state, under `rotor.inflow = pitt_peters` or `momentum`.
    inflow: Option<crate::flight::rotor::DynamicInflow>,
    /// What the paper response needs for blade 1's frame outputs (blade k's differ by its
    /// azimuth, [`Model::extras_of`]).
    extras: dynamics::PaperExtras,
    /// The airfoil table of `aero.airfoil_table`, read once at initialization.
    airfoil: Option<Arc<crate::aero::table::AirfoilTable>>,
    /// Rates of every input over the next steps (interpolated inputs).
    input_rates: Inputs,
    /// Whether any of `input_rates` is non-zero (set with them: the step asks it each time).
    moving: bool,
    time: f64,
    /// The files read at initialization, with the hashes of their bytes (an FMU state
    /// carries them: [`sources`]).
    sources: Vec<SourceFile>,
    /// Model Exchange: the values of the declared states no blade uses (modes past
    /// `solver.modes`, blades past `rotor.blades`, the inflow states without dynamic
    /// inflow), by state slot; empty while all are 0. FMI 2 fixes the count in the XML
    /// ([`variables::N_STATES`]). They are decoupled from the rotor: what the host sets is
    /// kept and read back, with d(q)/dt = q̇, d(q̇)/dt = 0 (0 for an inflow slot), and no
    /// output depends on them. Not part of the serialized FMU state (they restart at 0).
    spare: Vec<f64>,
}

/// The model's outputs: blade 1's ([`crate::response::Outputs`], with the hub loads summed
/// over the rotor's blades) and the rotor's; blade 1's fields are read through it as its own
/// (`Deref`). Kept apart so that the blade-level computations copy only a blade's fields.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    pub blade: crate::response::Outputs,
    pub rotor: RotorOutputs,
}

impl std::ops::Deref for Outputs {
    type Target = crate::response::Outputs;
    fn deref(&self) -> &crate::response::Outputs {
        &self.blade
    }
}

impl std::ops::DerefMut for Outputs {
    fn deref_mut(&mut self) -> &mut crate::response::Outputs {
        &mut self.blade
    }
}

/// Which response [`Model::response_for`] builds.
enum Kind {
    Paper,
    /// Forward flight, with the airfoil table's polar (None: linear lift).
    Flight(Option<Arc<dyn crate::flight::Polar>>),
}

impl Kind {
    fn of(flight: bool, airfoil: &Option<Arc<crate::aero::table::AirfoilTable>>) -> Kind {
        if flight {
            Kind::Flight(airfoil.clone().map(|t| t as Arc<dyn crate::flight::Polar>))
        } else {
            Kind::Paper
        }
    }
}

/// Modes reported (`modes.frequency[1..MAX_MODES]`): every one up to MAX_MODES (at least
/// `solver.modes`, which is validated to at most MAX_MODES), at most the mesh's degrees of
/// freedom.
fn modes_to_report(n_dofs: usize) -> usize {
    variables::MAX_MODES.min(n_dofs)
}

/// The reported modes beyond the kept ones, solved once on first read and shared by the
/// model's clones (the FE model they are of is immutable; a rotor-speed change starts a new
/// one); None: the larger eigenproblem failed, reported as NaN.
type Reported = OnceLock<Option<Arc<shared::SharedModes>>>;

impl Model {
    /// Initialize: section analysis, closed-form frequencies, inflow and trim.
    pub fn new(params: Parameters, inputs: Inputs, start_time: f64) -> Result<Model, ModelError> {
        Self::new_of_kind(params, inputs, start_time, None, None)
    }

    /// Rebuild a model of a known response kind (`flight`: the forward-flight response), as
    /// an FMU state restores it: the kind chosen at the original initialization, whatever the
    /// inputs the rebuild starts from.
    ///
    /// `trim`: the trimmed controls the model ran with (`Derived::trim`), taken as they are
    /// instead of solving the trim again (a restore reproduces the controls of a trim solved
    /// at another time, after a rotor-speed change, exactly; and costs no trim).
    pub fn rebuild(
        params: Parameters,
        inputs: Inputs,
        start_time: f64,
        flight: bool,
        trim: Option<[f64; 3]>,
    ) -> Result<Model, ModelError> {
        Self::new_of_kind(params, inputs, start_time, Some(flight), trim)
    }

    /// Whether the forward-flight response is the one in use.
    pub fn is_flight(&self) -> bool {
        matches!(self.blades[0], Dynamics::Flight(_))
    }

    fn new_of_kind(
        params: Parameters,
        inputs: Inputs,
        start_time: f64,
        kind: Option<bool>,
        trim: Option<[f64; 3]>,
    ) -> Result<Model, ModelError> {
        params.validate()?;
        validate_inputs(&inputs)?;
        let mut sources = Vec::new();
        let (params, blade) = params.with_blade_file_recorded(&mut sources)?;
        let params = params.with_hinge_offset();
        let section = params.section.analyse()?;
        let (derived, fe, modes) = Self::derive(&params, section, &inputs, blade.as_deref())?;
        let u0 = params.initial_shape(&fe);
        let fresh = kind.is_none();
        let flight = kind.unwrap_or_else(|| params.uses_flight(&inputs));
        if flight {
            flight::check_advance_ratio(&params, &inputs)?;
        }
        let airfoil = params.airfoil_table_recorded(&mut sources)?;
        let kind = Kind::of(flight, &airfoil);
        let blades = Self::blades_for(&params, &derived, &fe, &modes, &inputs, &u0, &kind)?;
        let extras = Self::extras(&params, &fe);
        let inflow = Self::inflow_for(&params, flight);
        let mut model = Model {
            params,
            inputs,
            trim_inputs: inputs,
            derived,
            fe,
            modes,
            reported: Arc::default(),
            blade,
            inflow,
            blades,
            extras,
            airfoil,
            input_rates: Inputs::ZERO,
            moving: false,
            time: start_time,
            sources,
            spare: Vec::new(),
        };
        if model.inflow.is_some() {
            model.check_response_takes(&inputs, &Inputs::ZERO)?;
            model.apply_inputs();
        }
        match (model.trims(), trim) {
            (true, Some(c)) => {
                model.check_controls(c)?;
                model.derived.trim = c;
                model.apply_inputs();
            }
            // The trimmed orbit is the start unless the paper's shape is asked for.
            (true, None) => model.trim_rotor(model.params.init_state != InitState::Paper)?,
            (false, Some(c)) => model.check_controls(c)?,
            (false, None) => {}
        }
        // A fresh start (a rebuild is restored to its state next).
        if fresh && !model.trims() && model.params.starts_in_equilibrium(&inputs) {
            model.start_in_equilibrium()?;
        }
        Ok(model)
    }

    /// The modal response on the kept modes from the displacement `u0` at rest, inputs held:
    /// the paper's exact hover stepping, or the forward-flight response when `flight`.
    fn response_for(
        params: &Parameters,
        derived: &Derived,
        fe: &FeModel,
        modes: &Modes,
        inputs: &Inputs,
        u0: &nalgebra::DVector<f64>,
        kind: &Kind,
    ) -> Result<Dynamics, ResponseError> {
        if let Kind::Flight(polar) = kind {
            let polar = polar.clone();
            let setup = params.flight_setup(Self::base_pitch_of(params, derived), polar);
            return Ok(Dynamics::Flight(Box::new(
                crate::flight::FlightResponse::new(
                    fe,
                    modes,
                    params.modes as usize,
                    setup,
                    *inputs,
                    u0,
                )?,
            )));
        }
        let mut response = Response::new(
            fe,
            modes,
            params.modes as usize,
            params.damping_ratio,
            &Self::load(params, derived, inputs),
            u0,
        )?;
        response.set_tolerance(params.flight.tolerance);
        Ok(Dynamics::Paper(response))
    }

    /// What the paper response needs for the frame outputs: the centrifugal root tension
    /// ∫ m Ω² r dx (+ the tip mass's) and the rotor's geometry.
    fn extras(params: &Parameters, fe: &FeModel) -> dynamics::PaperExtras {
        let c = &fe.config;
        let mut tension = 0.0;
        for (e, dens) in fe.densities.iter().enumerate() {
            let h = fe.mesh.length_of(e);
            for &(_, wt, ref d) in dens {
                tension += wt * h * d.cf;
            }
        }
        if let Some(t) = &fe.tip {
            tension += t.axial_cf;
        }
        dynamics::PaperExtras {
            tension,
            omega: params.omega,
            azimuth0: params.azimuth,
            root_offset: c.root_offset,
            length: c.length,
            clockwise: params.flight.clockwise,
            cone: params.precone.sin_cos(),
        }
    }

    /// Set the inputs and rates on the response (the paper's load, or forward flight's
    /// inputs).
    fn apply_inputs(&mut self) {
        // The trimmed controls are added to the pitch inputs (zero without trim).
        let mut inputs = crate::flight::rotor::with_controls(self.inputs, self.derived.trim);
        let mut rates = self.input_rates;
        if let Some(d) = &self.inflow {
            // The inflow is the rotor's state, held over a stage (not an input's rate).
            inputs = crate::flight::rotor::with_inflow(inputs, d.nu);
            rates = crate::flight::rotor::with_inflow(rates, [0.0; 3]);
        }
        let load = Self::load_with_rates(&self.params, &self.derived, &inputs, &rates);
        for (k, b) in self.blades.iter_mut().enumerate() {
            match b {
                Dynamics::Paper(r) => {
                    let mut load = load;
                    load.azimuth += rotor::azimuth_offset(k, self.params.flight.blades);
                    r.set_load(&load)
                }
                Dynamics::Flight(f) => f.set_inputs(inputs, rates),
            }
        }
    }

    fn base_pitch_of(params: &Parameters, derived: &Derived) -> f64 {
        match params.pitch_mode {
            PitchMode::Trim => derived.pitch_trim,
            PitchMode::Fixed => params.pitch_base,
        }
    }

    fn load(params: &Parameters, derived: &Derived, inputs: &Inputs) -> LoadInputs {
        Self::load_with_rates(params, derived, inputs, &Inputs::ZERO)
    }

    fn load_with_rates(
        params: &Parameters,
        derived: &Derived,
        inputs: &Inputs,
        rates: &Inputs,
    ) -> LoadInputs {
        LoadInputs {
            k: params.blade_element().k(),
            pitch: Self::base_pitch_of(params, derived) + inputs[Input::Collective],
            inflow: derived.inflow_hover + inputs[Input::InflowDelta],
            v_inf: inputs[Input::VInf],
            arm: params.moment_arm,
            azimuth: params.azimuth,
            aero_damping: params.aero_damping,
            rates: Input::PAPER.map(|i| rates[i]),
        }
    }

    fn derive(
        params: &Parameters,
        section: SectionProperties,
        inputs: &Inputs,
        blade: Option<&BladeFile>,
    ) -> Result<(Derived, Arc<FeModel>, Arc<shared::SharedModes>), ModelError> {
        let paper = params.paper_frequencies(&section, params.omega);
        // No inflow without aerodynamics (and ρ may be 0 there).
        let inflow_hover = if params.flight.model == AeroModel::None {
            0.0
        } else {
            aero::hover_inflow(params.gross_weight, params.rho, params.disk_area)
        };
        let trim = params.blade_element().trim_pitch(
            params.lift_target,
            inflow_hover + inputs[Input::InflowDelta],
            params.omega,
            inputs[Input::VInf],
        );
        let (pitch_trim, base_pitch) = match params.pitch_mode {
            PitchMode::Trim => {
                let t = trim?;
                (t, t)
            }
            // Still reported, when it can be solved, so a user of `fixed` sees what trim needs.
            PitchMode::Fixed => (trim.unwrap_or(f64::NAN), params.pitch_base),
        };
        // A failure of a blade file's structure names the file.
        let traced = |e: ModelError| match blade {
            Some(file) => params.with_blade_context(file, e),
            None => e,
        };
        let fe = params
            .fe_model(&section, blade, params.omega, base_pitch)
            .map_err(traced)?;
        if params.modes as usize > fe.n_dofs() {
            return Err(ModelError(format!(
                "solver.modes = {}: more than the {} degrees of freedom of {} elements",
                params.modes,
                fe.n_dofs(),
                params.elements
            )));
        }
        // Only the kept modes (validated: 1 ≤ solver.modes ≤ the degrees of freedom); the
        // rest of the reported ones are solved when first read ([`Model::reported_modes`]).
        let fe = Arc::new(fe);
        let modes = shared::modes(&fe, params.modes as usize).map_err(|e| traced(e.into()))?;
        let derived = Derived {
            section,
            paper,
            pitch_trim,
            inflow_hover,
            trim: [0.0; 3],
        };
        Ok((derived, fe, modes))
    }

    /// The parameters in use.
    pub fn params(&self) -> &Parameters {
        &self.params
    }

    /// The inputs in use.
    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    /// Quantities derived at initialization.
    pub fn derived(&self) -> &Derived {
        &self.derived
    }

    /// The finite-element model in use.
    pub fn fe(&self) -> &FeModel {
        &self.fe
    }

    /// The kept modes of the finite-element model at the current Ω (`solver.modes` of them).
    pub fn modes(&self) -> &Modes {
        &self.modes
    }

    /// The reported modes (`modes.frequency[1..MAX_MODES]`: up to MAX_MODES), the kept ones
    /// first; solved on first call when more than the kept ones (None if that failed).
    pub fn reported_modes(&self) -> Option<&Modes> {
        let want = modes_to_report(self.fe.n_dofs());
        if want <= self.modes.len() {
            return Some(&self.modes);
        }
        self.reported
            .get_or_init(|| shared::modes(&self.fe, want).ok())
            .as_ref()
            .map(|m| &***m)
    }

    /// The first three FE frequencies of `kind` at Ω among the reported modes, Hz (NaN if
    /// fewer were found, or without a lag field for [`ModeKind::Lag`]).
    pub fn kind_frequencies(&self, kind: ModeKind) -> [f64; 3] {
        let modes = self.reported_modes();
        [1, 2, 3].map(|n| modes.and_then(|m| m.nth(kind, n)).unwrap_or(f64::NAN))
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Set the inputs (held over the next step); clears the input rates.
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), ModelError> {
        self.set_inputs_and_rates(inputs, Inputs::ZERO)
    }

    /// Rates (first time derivatives) of (`rotor.collective`, `aero.V_inf`,
    /// `aero.inflow_delta`): the inputs move linearly over the following steps, integrated
    /// exactly (fmi2SetRealInputDerivatives).
    pub fn set_input_rates(&mut self, rates: Inputs) -> Result<(), ModelError> {
        self.set_inputs_and_rates(self.inputs, rates)
    }

    /// The inputs and their rates at once (one rebuild of the load).
    pub fn set_inputs_and_rates(
        &mut self,
        inputs: Inputs,
        rates: Inputs,
    ) -> Result<(), ModelError> {
        validate_inputs(&inputs)?;
        if let Some(i) = Input::ALL.into_iter().find(|&i| !rates[i].is_finite()) {
            let name = i.info().name;
            check(&format!("der({name})"), rates[i], true, "must be finite")?;
        }
        self.check_response_takes(&inputs, &rates)?;
        self.inputs = inputs;
        self.input_rates = rates;
        self.moving = rates != Inputs::ZERO;
        self.apply_inputs();
        Ok(())
    }

    /// The paper response refuses forward-flight inputs and rates (it was chosen at
    /// initialization, docs/model.md §8); forward flight checks the advance ratio.
    fn check_response_takes(&self, inputs: &Inputs, rates: &Inputs) -> Result<(), ModelError> {
        if let Some(d) = &self.inflow
            && let Some(i) = [Input::Nu0, Input::NuSin, Input::NuCos]
                .into_iter()
                .find(|&i| inputs[i] != 0.0 || rates[i] != 0.0)
        {
            let which = match d.kind {
                crate::flight::rotor::InflowDynamics::PittPeters => "pitt_peters",
                crate::flight::rotor::InflowDynamics::Momentum => "momentum",
            };
            return Err(ModelError(format!(
                "{} = {}: rotor.inflow = {which} computes the inflow; the inflow.nu \
                 inputs are for rotor.inflow = external",
                i.info().name,
                Short(inputs[i])
            )));
        }
        match &self.blades[0] {
            Dynamics::Paper(_) => {
                let moving = Input::ALL
                    .into_iter()
                    .find(|&i| i.is_flight() && rates[i] != 0.0);
                if let Some(i) = inputs.any_flight().or(moving) {
                    let (name, v) = (i.info().name, inputs[i]);
                    return Err(ModelError(format!(
                        "{name} = {}: the paper's hover model was chosen at initialization \
                         (every forward-flight input was zero then and aero.model = {}); set \
                         aero.model = blade_element for forward flight",
                        Short(v),
                        if self.params.flight.model == AeroModel::Paper {
                            "paper"
                        } else {
                            "auto"
                        }
                    )));
                }
                Ok(())
            }
            Dynamics::Flight(_) => flight::check_advance_ratio(&self.params, inputs),
        }
    }

    /// The inputs the trim and the beam were derived at ([`Model::new`]'s, or the current
    /// ones at the last [`Model::set_omega`]): a model rebuilt from them derives the same.
    pub fn trim_inputs(&self) -> &Inputs {
        &self.trim_inputs
    }

    /// Whether the inputs move along non-zero rates over the next steps.
    pub fn inputs_moving(&self) -> bool {
        self.moving
    }

    /// The rates the inputs move along (zero unless set by [`Model::set_input_rates`]; they
    /// stay in force across a rotor-speed change and a new input value).
    pub fn input_rates(&self) -> Inputs {
        self.input_rates
    }

    /// Directional derivative d/dε of `eval(model)` along `seed` over `knowns` (inputs and
    /// modal states), by the five-point stencil [8(f(δ) − f(−δ)) − (f(2δ) − f(−2δ))]/(12δ),
    /// exact for degree ≤ 4: exact for the paper's model, whose outputs and state derivatives
    /// are linear in the states and polynomial of degree ≤ 3 in the inputs (α·V∞² is the
    /// highest term); fourth order in δ for forward flight (its strip loads are not polynomial:
    /// reverse flow, tip loss, tables, the inflow).
    pub fn directional_derivative(
        &self,
        knowns: &[Known],
        seed: &[f64],
        eval: impl Fn(&Model) -> Vec<f64>,
    ) -> Vec<f64> {
        let norm = seed.iter().fold(0.0f64, |a, s| a.max(s.abs()));
        if norm == 0.0 {
            return vec![0.0; eval(self).len()];
        }
        // The step: 1e-2 along the seed; 1e-4 when an inflow state is a known (ours: ν0 of a
        // rotor in forward flight is ~0.01, and a step of its size would cross the kink of
        // |λ| in the wake skew X = μ/(V_T + |λ|)).
        let inflow = knowns
            .iter()
            .any(|k| matches!(k, Known::State(s) if matches!(states::slot(*s), Slot::Inflow(_))));
        let delta = if inflow { 1e-4 } else { 1e-2 } / norm;
        let at = |eps: f64| {
            let mut m = self.clone();
            let mut inputs = m.inputs;
            let mut touched_inputs = false;
            for (k, s) in knowns.iter().zip(seed) {
                match *k {
                    Known::Input(k) => inputs[k] += eps * s,
                    Known::State(i) => {
                        let x = m.state_value(i);
                        m.set_state_value(i, x + eps * s);
                    }
                }
                touched_inputs |= matches!(k, Known::Input(_));
            }
            if touched_inputs {
                m.inputs = inputs;
                m.apply_inputs();
            }
            eval(&m)
        };
        let (p1, m1, p2, m2) = (at(delta), at(-delta), at(2.0 * delta), at(-2.0 * delta));
        (0..p1.len())
            .map(|j| (8.0 * (p1[j] - m1[j]) - (p2[j] - m2[j])) / (12.0 * delta))
            .collect()
    }

    /// Change the rotor speed at a communication point: everything that depends on Ω is
    /// re-derived; on error the model is left unchanged.
    pub fn set_omega(&mut self, omega: f64) -> Result<(), ModelError> {
        if self.trims() {
            // The trim is solved again at the new speed (the blades keep their state); on
            // error the model is put back.
            let backup = self.clone();
            return self.set_omega_untrimmed(omega).and_then(|()| {
                self.trim_rotor(false).map_err(|e| {
                    *self = backup;
                    ModelError(format!("rotor.omega = {omega}: {e}"))
                })
            });
        }
        self.set_omega_untrimmed(omega)
    }

    fn set_omega_untrimmed(&mut self, omega: f64) -> Result<(), ModelError> {
        let mut params = self.params.clone();
        params.omega = omega;
        params.validate()?;
        if self.is_flight() {
            flight::check_advance_ratio(&params, &self.inputs)?;
        }
        let (derived, fe, modes) = Self::derive(
            &params,
            self.derived.section,
            &self.inputs,
            self.blade.as_deref(),
        )?;
        // Carry each blade's physical displacement and velocity over by projection on the new
        // modes (q_new = Φ_newᵀ M Φ_old q_old); what the new truncated modes cannot represent
        // is lost, and the quasi-static residual is recomputed for the new Ω. The response is
        // rebuilt of the same kind for blade 1; blade k's is that response turned to its
        // azimuth, as at initialization.
        let kind = Kind::of(self.is_flight(), &self.airfoil);
        let mut blades: Vec<Dynamics> = Vec::with_capacity(self.blades.len());
        for (k, old) in self.blades.iter().enumerate() {
            let phi_old = self.modes.shapes.columns(0, old.n_modes());
            let (q, v): (Vec<f64>, Vec<f64>) = old.state().into_iter().unzip();
            let u = phi_old * nalgebra::DVector::from_vec(q);
            let ud = phi_old * nalgebra::DVector::from_vec(v);
            let mut d = match blades.first() {
                None => {
                    Self::response_for(&params, &derived, &fe, &modes, &self.inputs, &u, &kind)?
                }
                Some(first) => {
                    let mut d = first.clone();
                    d.shift_azimuth(rotor::azimuth_offset(k, params.flight.blades));
                    d
                }
            };
            let n_new = d.n_modes();
            let mu = &fe.mass * &u;
            let q_new = (0..n_new).map(|i| modes.shapes.column(i).dot(&mu));
            let v_new = modes.shapes.columns(0, n_new).transpose() * (&fe.mass * &ud);
            d.set_state(q_new.zip(v_new.iter().copied()));
            blades.push(d);
        }
        let extras = Self::extras(&params, &fe);
        self.blades = blades;
        if let Some(d) = &mut self.inflow {
            d.reset_stepper();
        }
        self.derived = derived;
        self.fe = fe;
        self.modes = modes;
        self.reported = Arc::default();
        self.extras = extras;
        self.params = params;
        // The input rates stay in force across the change (fmi2SetRealInputDerivatives).
        self.apply_inputs();
        self.trim_inputs = self.inputs;
        Ok(())
    }

    /// Base pitch in use, rad.
    pub fn base_pitch(&self) -> f64 {
        Self::base_pitch_of(&self.params, &self.derived)
    }

    /// Blade 1's time-domain response.
    pub fn dynamics(&self) -> &Dynamics {
        &self.blades[0]
    }

    /// Blade 1's exact hover response, when the paper's model is the one in use.
    pub fn paper_response(&self) -> Option<&Response> {
        match &self.blades[0] {
            Dynamics::Paper(r) => Some(r),
            Dynamics::Flight(_) => None,
        }
    }

    /// Advance from the current time by `dt` with the inputs held (forward flight's work
    /// bounded by [`work::MAX_WORK`]).
    pub fn step(&mut self, dt: f64) -> Result<(), ModelError> {
        self.step_within(dt, work::MAX_WORK).map(|_| ())
    }

    /// [`Model::step`] within `budget` load points of work ([`work`]); returns the work
    /// spent. Refused (nothing moved) when the step's estimate passes the budget.
    pub(crate) fn step_within(&mut self, dt: f64, budget: f64) -> Result<f64, ModelError> {
        check("communicationStepSize", dt, dt > 0.0, "must be positive")?;
        let moving = self.moving;
        let mut next = Inputs::ZERO;
        if moving {
            // The inputs move along their rates; they must stay in the range fmi2SetReal
            // enforces, at the end of the step (they are linear over it). On error nothing
            // has moved.
            next = self.inputs.advanced(&self.input_rates, dt);
            validate_inputs(&next)
                .and_then(|()| {
                    if self.is_flight() {
                        flight::check_advance_ratio(&self.params, &next)
                    } else {
                        Ok(())
                    }
                })
                .map_err(|e| {
                    ModelError(format!(
                        "{e}: reached at t = {} along the input derivatives (refused; set \
                     another derivative or value)",
                        self.time + dt
                    ))
                })?;
        }
        let spent = self.step_blades(dt, budget)?;
        self.time += dt;
        if moving {
            // The inputs stand at their values at the end of the step, and so does the load.
            self.inputs = next;
            self.apply_inputs();
        }
        Ok(spent)
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> Outputs {
        let mut o = Outputs::default();
        self.outputs_into(&mut o);
        o
    }

    /// The outputs at the current time, written into `out` (every field; the FMI layer's
    /// cache is filled in place, not moved).
    pub fn outputs_into(&self, out: &mut Outputs) {
        self.rotor_outputs_into(out);
        out.pitch = self.applied_pitch();
    }

    /// The pitch applied, rad (`rotor.pitch`): base + collective + the trim's collective.
    fn applied_pitch(&self) -> f64 {
        // The collective as the load has it (`apply_inputs`): the same bits as the pitch flown.
        let flown = crate::flight::rotor::with_controls(self.inputs, self.derived.trim);
        self.base_pitch() + flown[Input::Collective]
    }

    /// Blade 1's own outputs at the current time into `o`: the fields of the C API's
    /// `rb_outputs` (tip and root values, lift, pitch and their lag parts), bit for bit those
    /// of [`Model::outputs_into`]. The other fields are not the model's values: on the hover
    /// map's path they are left as they are, on the others written in passing (ours, issue
    /// 14: the probe, frame-load and rotor outputs are evaluated only for a host that reads
    /// them; forward flight evaluates blade 1's outputs whole).
    pub fn own_outputs_into(&self, o: &mut crate::response::Outputs) {
        match &self.blades[0] {
            Dynamics::Paper(r) => r.own_outputs_into(self.time, o),
            Dynamics::Flight(_) => self.blade_outputs_into(0, o),
        }
        o.pitch = self.applied_pitch();
    }

    /// Whether [`Model::own_outputs_into`] costs less than [`Model::outputs_into`] (the hover
    /// path; forward flight evaluates a blade's outputs whole either way).
    pub fn own_outputs_are_cheaper(&self) -> bool {
        !self.is_flight()
    }

    /// The `order`-th time derivative of the outputs at the current time, the inputs moving
    /// along their rates (fmi2SetRealInputDerivatives; held when zero).
    ///
    /// The paper response's own outputs are exact at every order; the frame outputs of
    /// [`dynamics`] and every output of forward flight are differentiated numerically for
    /// order ≥ 1 ([`dynamics::numerical_derivative`]).
    pub fn output_derivatives(&self, order: usize) -> Outputs {
        // The applied pitch moves with the collective, linearly (order 0: `outputs_into`).
        let pitch = match order {
            1 => self.input_rates[Input::Collective],
            _ => 0.0,
        };
        let t = self.time;
        let mut out = match (&self.blades[0], order) {
            (_, 0) => return self.outputs(),
            (Dynamics::Paper(r), _) => {
                let exact = r.output_derivatives(t, order);
                let num = dynamics::numerical_derivative(self, order);
                dynamics::merge_exact(num, exact)
            }
            (Dynamics::Flight(_), _) => dynamics::numerical_derivative(self, order),
        };
        out.pitch = pitch;
        out
    }
}

/// Largest |V∞| and |inflow δ| accepted, m/s (ours): the blade-element lift of Eq. 21 is
/// incompressible, so speeds past sound's at sea level (340 m/s) are outside the model; the
/// bound also keeps V∞² and the load polynomials far from overflow.
pub const MAX_AIR_SPEED: f64 = 340.0;

/// The least value of a parameter that must be positive, declared as its min (FMI 2.0
/// section 2.2.7: min is inclusive, so the declared bound is one the model accepts): the
/// smallest normal double. Subnormal values, which carry too few digits to be a length or a
/// density, are refused with zero and the negative ones.
pub const POSITIVE_MIN: f64 = f64::MIN_POSITIVE;

/// The message of a value below [`POSITIVE_MIN`].
pub(crate) const POSITIVE: &str = "must be positive (at least 2.22507e-308, the declared min)";

fn validate_inputs(inputs: &Inputs) -> Result<(), ModelError> {
    inputs.check().map_err(ModelError)
}
