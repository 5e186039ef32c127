//! One FMU instance: the FMI 2.0 Co-Simulation and Model Exchange state machines over a
//! [`Model`], in safe Rust.
//!
//! Every call checks the state it is allowed in (the masks follow the state tables of the FMI
//! 2.0 standard, sections 3.2.3 and 4.2.4, as the FMU SDK encodes them). An illegal call or a
//! bad value returns [`Status::Error`] with a logged message that names the function, the
//! variable and the value, and leaves the instance as it was, so the host can correct and go
//! on. Only a model that cannot be initialized (or a panic caught at the FMI boundary) puts the
//! instance in the `Error` state, from which `fmi2Reset` and `fmi2FreeInstance` lead out.
//!
//! Here: the state machine, initialization, get/set, FMU state and directional derivatives;
//! the Model Exchange functions in `instance/model_exchange.rs`, the Co-Simulation ones in
//! `instance/co_simulation.rs`.

use crate::fmi::description;
use crate::fmi::state::Snapshot;
use crate::model::variables::{self, Access, BaseType, Causality, OutputGet, Variability};
use crate::model::{Known, Model, Outputs, Parameters};
use crate::numeric::short::Short;

mod co_simulation;
mod model_exchange;

/// fmi2Status.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    /// fmi2OK.
    Ok = 0,
    /// fmi2Warning.
    Warning = 1,
    /// fmi2Discard.
    Discard = 2,
    /// fmi2Error.
    Error = 3,
    /// fmi2Fatal.
    Fatal = 4,
    /// fmi2Pending.
    Pending = 5,
}

/// The states of the Co-Simulation state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated = 1,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode = 2,
    /// Ready for fmi2DoStep.
    StepComplete = 4,
    /// A step failed (unused: a step the model cannot take — a forward-flight step past
    /// the integrator's limits, inputs ramped out of range — is refused with fmi2Error before
    /// anything moves, and the instance stays in StepComplete).
    StepFailed = 8,
    /// A step was cancelled (unused: steps are synchronous).
    StepCanceled = 16,
    /// After fmi2Terminate.
    Terminated = 32,
    /// After an error the model could not recover from.
    Error = 64,
    /// Model Exchange: event mode.
    EventMode = 128,
    /// Model Exchange: continuous-time mode.
    ContinuousTimeMode = 256,
}

/// Which interface the instance was made for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// fmi2ModelExchange.
    ModelExchange,
    /// fmi2CoSimulation.
    CoSimulation,
}

const ANY_OPEN: u32 = 1 | 2 | 4 | 8 | 16 | 32 | 64 | 128 | 256;
const GET: u32 = 2 | 4 | 8 | 16 | 32 | 64 | 128 | 256;
/// fmi2SetReal: Instantiated, InitializationMode, StepComplete, EventMode, ContinuousTimeMode.
const SET: u32 = 1 | 2 | 4 | 128 | 256;
/// fmi2SetInteger/Boolean/String: as fmi2SetReal but not in ContinuousTimeMode (the standard's
/// Model Exchange table; only continuous Real inputs change there).
const SET_DISCRETE: u32 = 1 | 2 | 4 | 128;
/// fmi2Terminate: StepComplete, StepFailed, EventMode, ContinuousTimeMode.
const TERMINATE: u32 = 4 | 8 | 128 | 256;
/// fmi2Get*Status: StepComplete, StepFailed, Terminated (StepInProgress never happens here).
const STATUS: u32 = 4 | 8 | 32;
const EVENT: u32 = 128;
const CONTINUOUS: u32 = 256;

/// Callback the instance logs through: (status, category, message). The FFI layer escapes
/// `%` and adds the instance name.
pub type Logger = Box<dyn Fn(Status, &str, &str) + Send>;

/// An FMU instance.
pub struct Instance {
    kind: Kind,
    logger: Logger,
    logging_on: bool,
    categories: Vec<bool>,
    /// Everything fmi2GetFMUstate copies and fmi2Reset resets: the state machine's state,
    /// parameters, inputs (and the rates waiting for initialization), the model and whether
    /// it is out of date with the parameters.
    core: Snapshot,
    /// The FMU's `resources/` folder from fmi2Instantiate (relative blade files are read
    /// there); kept across fmi2Reset and FMU-state restores.
    resource_dir: Option<std::path::PathBuf>,
    /// Why the model could not be built from the current parameters (logged once; cleared
    /// when a parameter, an input or a rate changes).
    init_failure: Option<String>,
    /// stopTime of fmi2SetupExperiment, when defined: fmi2DoStep may not pass it.
    stop_time: Option<f64>,
    /// Model Exchange: a change in Event Mode re-projected the continuous states (a
    /// rotor-speed change); the next fmi2NewDiscreteStates reports
    /// valuesOfContinuousStatesChanged and clears it.
    states_changed: bool,
    /// The outputs at the model's current time, state and inputs, evaluated by the first
    /// fmi2GetReal of an output after a change and served to every later one (ours, issue
    /// 14: a host reading seven outputs in seven calls pays one evaluation). A call that
    /// reads only blade 1's own outputs evaluates only those; the first later read of another
    /// output evaluates them all (a host that reads both kinds in separate calls pays the own
    /// ones twice). Cleared by every
    /// call that can change an output ([`Instance::outputs_changed`]): a step, a set of an
    /// input, an input derivative or a tunable parameter, fmi2SetTime and
    /// fmi2SetContinuousStates, a rebuilt model, an FMU-state restore, fmi2Reset, a caught
    /// panic. Not part of the FMU state (a restore clears it).
    outputs: OutputCache,
}

/// The cached outputs and how many of them are for the model as it is now (filled in
/// place).
pub(crate) struct OutputCache {
    fresh: Fresh,
    value: Outputs,
    /// Bit `vr` set: value reference `vr` is an output other than blade 1's own (a bit set
    /// per instance, so that a miss tells at a few instructions per value reference whether
    /// the call needs all outputs).
    others: Vec<u64>,
    /// Evaluations so far (the tests count them).
    #[cfg(test)]
    pub(crate) fills: u32,
}

impl Default for OutputCache {
    fn default() -> OutputCache {
        let table = variables::variables();
        let top = table.iter().map(|v| v.vr as usize).max().unwrap_or(0);
        let mut others = vec![0u64; top / 64 + 1];
        for v in table {
            if let Access::Output(get) = v.access
                && !get.is_own()
            {
                others[v.vr as usize / 64] |= 1 << (v.vr % 64);
            }
        }
        OutputCache {
            fresh: Fresh::Nothing,
            value: Outputs::default(),
            others,
            #[cfg(test)]
            fills: 0,
        }
    }
}

/// What of the [`OutputCache`] is current: nothing, blade 1's own outputs
/// ([`Model::own_outputs_into`]), or all of them.
#[derive(Default, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug)]
pub(crate) enum Fresh {
    #[default]
    Nothing,
    Own,
    All,
}

impl OutputCache {
    /// What the cache holds of the current outputs.
    #[cfg(test)]
    pub(crate) fn fresh(&self) -> Fresh {
        self.fresh
    }

    /// Forget the cached outputs.
    #[inline]
    pub(crate) fn clear(&mut self) {
        self.fresh = Fresh::Nothing;
    }

    /// The outputs now, at least those `get` reads: the cached ones, or evaluated once into
    /// the cache — blade 1's own alone when that is all `get` and the rest of the call
    /// (`rest`, the value references still to be read) need and costs less, so that one call
    /// evaluates once.
    #[inline]
    fn get(&mut self, model: &Model, get: &OutputGet, rest: &[u32]) -> &Outputs {
        let need = if get.is_own() { Fresh::Own } else { Fresh::All };
        if self.fresh < need {
            let need = if need == Fresh::Own && !self.reads_others(rest) {
                Fresh::Own
            } else {
                Fresh::All
            };
            self.fill(model, need);
        }
        &self.value
    }

    /// Whether any of `vrs` is an output other than blade 1's own.
    fn reads_others(&self, vrs: &[u32]) -> bool {
        vrs.iter().any(|&vr| {
            self.others
                .get(vr as usize / 64)
                .is_some_and(|w| w & (1 << (vr % 64)) != 0)
        })
    }

    /// Evaluate at least `need` into the cache (out of line: fmi2GetReal's loop over the
    /// value references stays small for the reads the cache serves).
    #[inline(never)]
    fn fill(&mut self, model: &Model, need: Fresh) {
        #[cfg(test)]
        {
            self.fills += 1;
        }
        if need == Fresh::Own && model.own_outputs_are_cheaper() {
            model.own_outputs_into(&mut self.value.blade);
            self.fresh = Fresh::Own;
        } else {
            model.outputs_into(&mut self.value);
            self.fresh = Fresh::All;
        }
    }
}

/// The input of an input variable's name.
fn input_index(name: &str) -> Option<crate::model::Input> {
    crate::model::Input::by_name(name)
}

/// The continuous-state index of a state variable (its slot, `model::states`).
fn state_index(v: &variables::Variable) -> Option<usize> {
    match v.access {
        Access::Local(_, i) if v.derivative_of.is_none() => Some(i),
        _ => None,
    }
}

/// `s` cut to at most `max` characters (on a character boundary), with the full length said
/// when cut: for echoing user strings and long messages into the log.
pub fn bounded(s: &str, max: usize) -> String {
    match s.char_indices().nth(max) {
        None => s.to_string(),
        Some((end, _)) => format!("{}… ({} bytes in all)", &s[..end], s.len()),
    }
}

/// Longest log message, in characters: longer ones (quoting a user's string) are cut.
pub const MAX_LOG_CHARS: usize = 1000;

/// How far a communication point may lie from the instance's time: 1e-9 of the step, or a few
/// units in the last place of the time, whichever is larger (2.95 vs 2.9500000000030000 from
/// a host summing steps; at epoch clocks, t ≈ 1.7e9 s, one ulp is 2.4e-7 s). Never whole
/// seconds: the tolerance does not grow with |t| beyond its resolution.
fn time_tolerance(t: f64, step: f64) -> f64 {
    let ulp = |x: f64| {
        let x = x.abs();
        f64::from_bits(x.to_bits() + 1) - x
    };
    (1e-9 * step).max(4.0 * ulp(t))
}

/// Largest |time| this FMU accepts: the model's, which the C API shares.
pub use crate::model::limits::MAX_TIME;

impl Instance {
    /// fmi2Instantiate, after the FFI layer has checked the arguments.
    pub fn new(kind: Kind, logger: Logger, logging_on: bool) -> Instance {
        Instance {
            kind,
            logger,
            logging_on,
            categories: vec![true; description::LOG_CATEGORIES.len()],
            core: Snapshot::instantiated(),
            resource_dir: None,
            init_failure: None,
            states_changed: false,
            stop_time: None,
            outputs: OutputCache::default(),
        }
    }

    /// The resources folder of fmi2Instantiate, if it gave one.
    pub fn resource_dir(&self) -> Option<&std::path::Path> {
        self.resource_dir.as_deref()
    }

    /// The resources folder of fmi2Instantiate's `fmuResourceLocation` (a `file:` URI).
    pub fn set_resource_dir(&mut self, dir: Option<std::path::PathBuf>) {
        self.core.params.resource_dir = dir.clone();
        self.resource_dir = dir;
    }

    /// A parameter, input, rate or the start time changed before initialization completed:
    /// the model (a provisional one built for a get in Initialization Mode) is out of date
    /// and is rebuilt from the final values at fmi2ExitInitializationMode (or the next get).
    fn invalidate(&mut self) {
        self.core.dirty = true;
        self.init_failure = None;
        self.outputs_changed();
    }

    /// The model's time, state, inputs or parameters are about to change (or may have): the
    /// cached outputs are stale.
    #[inline]
    fn outputs_changed(&mut self) {
        self.outputs.clear();
    }

    /// Whether the instance has not yet left Initialization Mode.
    fn before_exit(&self) -> bool {
        matches!(
            self.core.state,
            State::Instantiated | State::InitializationMode
        )
    }

    /// Current state.
    pub fn state(&self) -> State {
        self.core.state
    }

    /// The model, once initialized.
    pub fn model(&self) -> Option<&Model> {
        self.core.model.as_ref()
    }

    /// Log under `category` if logging is on for it; errors are always logged.
    pub fn log(&self, status: Status, category: &str, message: &str) {
        let idx = description::LOG_CATEGORIES
            .iter()
            .position(|(c, _)| *c == category);
        let enabled = match idx {
            Some(i) => self.logging_on && (self.categories[i] || self.categories[3]),
            None => self.logging_on,
        };
        if enabled || status >= Status::Error {
            // Bounded: a message may quote a user's string (a 1 MB blade.airfoil).
            (self.logger)(status, category, &bounded(message, MAX_LOG_CHARS));
        }
    }

    /// Log an error and return [`Status::Error`].
    pub fn error(&self, message: &str) -> Status {
        self.log(Status::Error, "logStatusError", message);
        Status::Error
    }

    /// Log an error and put the instance in its error state (after a caught panic, whose
    /// half-done work may have left the model inconsistent): only fmi2Reset, fmi2FreeInstance,
    /// the getters and the FMU state functions lead on.
    pub fn fail(&mut self, message: &str) -> Status {
        self.core.state = State::Error;
        self.outputs_changed();
        self.error(message)
    }

    /// The state-machine check of every call: inlined, the message built out of line.
    #[inline]
    fn allowed(&self, function: &str, mask: u32) -> Result<(), Status> {
        if self.core.state as u32 & mask != 0 {
            Ok(())
        } else {
            Err(self.not_allowed(function))
        }
    }

    #[cold]
    #[inline(never)]
    fn not_allowed(&self, function: &str) -> Status {
        self.error(&format!(
            "{function}: not allowed in state {:?}",
            self.core.state
        ))
    }

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        if let Err(s) = self.allowed("fmi2SetDebugLogging", ANY_OPEN) {
            return s;
        }
        self.logging_on = on;
        if categories.is_empty() {
            self.categories.iter_mut().for_each(|c| *c = on);
            return Status::Ok;
        }
        for cat in categories {
            match description::LOG_CATEGORIES
                .iter()
                .position(|(c, _)| c == cat)
            {
                Some(i) => self.categories[i] = on,
                None => {
                    return self.error(&format!(
                        "fmi2SetDebugLogging: unknown log category \"{cat}\""
                    ));
                }
            }
        }
        Status::Ok
    }

    /// fmi2SetupExperiment: the start time, and a stop time that fmi2DoStep may not pass.
    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status {
        const F: &str = "fmi2SetupExperiment";
        if let Err(s) = self.allowed(F, 1) {
            return s;
        }
        if let Err(e) = crate::model::limits::check_time("startTime", start_time) {
            return self.error(&format!("{F}: {e}"));
        }
        if let Some(stop) = stop_time
            && !(stop.is_finite() && stop >= start_time)
        {
            return self.error(&format!(
                "{F}: stopTime = {stop} must be finite and not before startTime = {start_time}"
            ));
        }
        self.core.start_time = start_time;
        self.stop_time = stop_time;
        self.invalidate();
        Status::Ok
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.allowed("fmi2EnterInitializationMode", 1) {
            return s;
        }
        self.core.state = State::InitializationMode;
        Status::Ok
    }

    /// The input rates in force: the model's once it is built and current, else the ones
    /// waiting for initialization.
    fn rates(&self) -> crate::model::Inputs {
        match self.core.model.as_ref().filter(|_| !self.core.dirty) {
            Some(m) => m.input_rates(),
            None => self.core.input_rates,
        }
    }

    /// Build the model from the current parameters, inputs and rates if they changed. The
    /// result depends on those values only, never on when it was first asked for: every
    /// change before the end of initialization invalidates it ([`Instance::invalidate`]). A
    /// failure is logged in full once and remembered until the values change.
    fn ensure_model(&mut self, function: &str) -> Result<(), Status> {
        if !self.core.dirty && self.core.model.is_some() {
            return Ok(());
        }
        if !self.core.dirty
            && let Some(e) = &self.init_failure
        {
            // Named, not repeated: the full message was logged when the build failed.
            let name = e.split(" = ").next().unwrap_or(e);
            return Err(self.error(&format!(
                "{function}: no value: the model cannot be initialized ({} is invalid, as \
                 logged before); correct it first",
                bounded(name, 60)
            )));
        }
        self.outputs_changed();
        match Model::new(
            self.core.params.clone(),
            self.core.inputs,
            self.core.start_time,
        )
        .and_then(|mut m| {
            m.set_input_rates(self.core.input_rates)?;
            Ok(m)
        }) {
            Ok(m) => {
                self.core.model = Some(m);
                self.core.dirty = false;
                self.init_failure = None;
                self.log(Status::Ok, "logEvents", "model initialized");
                Ok(())
            }
            Err(e) => {
                self.core.model = None;
                self.core.dirty = false;
                let s = self.error(&format!("initialization failed: {e}"));
                self.init_failure = Some(e.to_string());
                Err(s)
            }
        }
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.allowed("fmi2ExitInitializationMode", 2) {
            return s;
        }
        if self.init_failure.is_some() {
            // Rebuild, so that the failure is logged in full by this call too.
            self.core.dirty = true;
        }
        match self.ensure_model("fmi2ExitInitializationMode") {
            Ok(()) => {
                // From here on the parameters read back are those in use: a blade file's
                // (a .bmi's rotor speed, length, pitch …) where the host left the default.
                if let Some(m) = &self.core.model {
                    self.core.params = m.params().clone();
                }
                self.core.state = match self.kind {
                    Kind::CoSimulation => State::StepComplete,
                    Kind::ModelExchange => State::EventMode,
                };
                Status::Ok
            }
            Err(s) => {
                self.core.state = State::Error;
                s
            }
        }
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.allowed("fmi2Terminate", TERMINATE) {
            return s;
        }
        self.core.state = State::Terminated;
        Status::Ok
    }

    /// fmi2Reset: back to the state after fmi2Instantiate, parameters at their defaults.
    pub fn reset(&mut self) -> Status {
        if let Err(s) = self.allowed("fmi2Reset", ANY_OPEN) {
            return s;
        }
        self.core = Snapshot::instantiated();
        self.core.params.resource_dir = self.resource_dir.clone();
        self.init_failure = None;
        self.states_changed = false;
        self.stop_time = None;
        self.outputs_changed();
        Status::Ok
    }

    /// The variable of `vr`, by direct index into the table ([`variables::by_vr`]: value
    /// references are the row numbers), checked to be of type `base`. Inlined into the
    /// getters and setters; the messages are built out of line.
    #[inline]
    fn variable(
        &self,
        function: &str,
        vr: u32,
        base: BaseType,
    ) -> Result<&'static variables::Variable, Status> {
        match variables::by_vr(vr) {
            Some(v) if v.base_type() == base => Ok(v),
            other => Err(self.bad_reference(function, vr, base, other)),
        }
    }

    #[cold]
    #[inline(never)]
    fn bad_reference(
        &self,
        function: &str,
        vr: u32,
        base: BaseType,
        found: Option<&variables::Variable>,
    ) -> Status {
        match found {
            Some(v) => self.error(&format!(
                "{function}: value reference {vr} ({}) is not of type {base:?}",
                v.name
            )),
            None => self.error(&format!("{function}: unknown value reference {vr}")),
        }
    }

    /// Check the state for a get; `needs_model`: some value asked for is computed by the
    /// model (in Initialization Mode it is built, provisionally, from the current values).
    fn ready_to_get(&mut self, function: &str, needs_model: bool) -> Result<(), Status> {
        self.allowed(function, GET)?;
        if needs_model && self.core.state == State::InitializationMode {
            self.ensure_model(function)?;
        }
        Ok(())
    }

    /// [`Instance::ready_to_get`] for `vrs`: whether any is computed is asked only in
    /// Initialization Mode, the one state where the answer matters (a second pass over the
    /// value references saved on every get after initialization).
    #[inline]
    fn ready_to_get_vrs(&mut self, function: &str, vrs: &[u32]) -> Result<(), Status> {
        self.allowed(function, GET)?;
        if self.core.state == State::InitializationMode && Self::any_computed(vrs) {
            self.ensure_model(function)?;
        }
        Ok(())
    }

    /// Whether any of `vrs` is a value the model computes (not a parameter or an input).
    fn any_computed(vrs: &[u32]) -> bool {
        vrs.iter().any(|vr| {
            variables::by_vr(*vr).is_some_and(|v| {
                matches!(
                    v.access,
                    Access::Output(_)
                        | Access::Calculated(..)
                        | Access::Local(..)
                        | Access::CalculatedInteger(..)
                )
            })
        })
    }

    /// fmi2GetReal (inlined into the exported function: the per-variable reads
    /// pay no second call).
    #[inline(always)]
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Status {
        const F: &str = "fmi2GetReal";
        if let Err(s) = self.ready_to_get_vrs(F, vrs) {
            return s;
        }
        for (k, (vr, out)) in vrs.iter().zip(values.iter_mut()).enumerate() {
            let v = match self.variable(F, *vr, BaseType::Real) {
                Ok(v) => v,
                Err(s) => return s,
            };
            *out = match v.access {
                Access::Real(get, _) => get(&self.core.params),
                Access::Input(k) => self.core.inputs[k],
                Access::Output(_) | Access::Calculated(..) | Access::Local(..) => {
                    let Some(model) = self.core.model.as_ref() else {
                        return self.no_value(F, v);
                    };
                    let value = match v.access {
                        // Evaluated once after a change, on the first output asked for.
                        Access::Output(get) => get.of(self.outputs.get(model, &get, &vrs[k..])),
                        Access::Calculated(get, i) | Access::Local(get, i) => get(model, i),
                        _ => unreachable!(),
                    };
                    // The last guard: never a non-finite output or state with fmi2OK (the
                    // calculated parameters document their NaN for "not found").
                    if !value.is_finite() && !matches!(v.access, Access::Calculated(..)) {
                        return self.not_finite(F, v, value);
                    }
                    value
                }
                _ => unreachable!("base type checked"),
            };
        }
        Status::Ok
    }

    /// The error of a computed value asked for without a model (out of line: the gets stay
    /// small).
    #[cold]
    #[inline(never)]
    fn no_value(&self, function: &str, v: &variables::Variable) -> Status {
        self.error(&format!(
            "{function}: {} has no value: the model failed to initialize",
            v.name
        ))
    }

    /// The error of a non-finite output or state.
    #[cold]
    #[inline(never)]
    fn not_finite(&self, function: &str, v: &variables::Variable, value: f64) -> Status {
        self.error(&format!(
            "{function}: {} evaluated to {value}: the parameters and inputs lie outside what \
             the model represents",
            v.name
        ))
    }

    /// fmi2GetInteger (Integer and Enumeration variables).
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Status {
        const F: &str = "fmi2GetInteger";
        if let Err(s) = self.ready_to_get_vrs(F, vrs) {
            return s;
        }
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            let v = match self.variable(F, *vr, BaseType::Integer) {
                Ok(v) => v,
                Err(s) => return s,
            };
            *out = match v.access {
                Access::Integer(get, _) => get(&self.core.params),
                Access::CalculatedInteger(get, i) => match self.core.model.as_ref() {
                    Some(model) => get(model, i),
                    None => return self.no_value(F, v),
                },
                _ => unreachable!("base type checked"),
            };
        }
        Status::Ok
    }

    /// fmi2GetBoolean.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Status {
        const F: &str = "fmi2GetBoolean";
        if let Err(s) = self.ready_to_get(F, false) {
            return s;
        }
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            match self.variable(F, *vr, BaseType::Boolean) {
                Ok(v) => {
                    if let Access::Boolean(get, _) = v.access {
                        *out = get(&self.core.params);
                    }
                }
                Err(s) => return s,
            }
        }
        Status::Ok
    }

    /// fmi2GetString: the values as C strings, for the FFI layer to keep alive until the
    /// next call. A value a C string cannot carry (a NUL byte: no setter and no FMU state
    /// lets one in) is an error naming the variable, never an empty string.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<std::ffi::CString>, Status> {
        const F: &str = "fmi2GetString";
        self.ready_to_get(F, false)?;
        vrs.iter()
            .map(|vr| {
                let v = self.variable(F, *vr, BaseType::String)?;
                let value = match v.access {
                    Access::String(get, _) => get(&self.core.params),
                    _ => unreachable!("base type checked"),
                };
                std::ffi::CString::new(value).map_err(|e| {
                    self.error(&format!(
                        "{F}: {} holds a NUL byte (at byte {} of {}): a C string cannot carry it",
                        v.name,
                        e.nul_position(),
                        value.len()
                    ))
                })
            })
            .collect()
    }

    /// Check that `v` may be set now; returns whether it is a tunable change after
    /// initialization.
    fn settable(&self, function: &str, v: &variables::Variable) -> Result<bool, Status> {
        match (v.causality, self.core.state) {
            (Causality::Output | Causality::CalculatedParameter, _) => Err(self.error(&format!(
                "{function}: {} is {:?} and cannot be set",
                v.name, v.causality
            ))),
            (Causality::Local, _) => Err(self.error(&format!(
                "{function}: {} is a continuous state or derivative: use fmi2SetContinuousStates",
                v.name
            ))),
            (Causality::Input, _) => Ok(false),
            (Causality::Parameter, State::Instantiated | State::InitializationMode) => Ok(false),
            (Causality::Parameter, State::StepComplete | State::EventMode)
                if v.variability == Variability::Tunable =>
            {
                Ok(true)
            }
            (Causality::Parameter, State::ContinuousTimeMode)
                if v.variability == Variability::Tunable =>
            {
                Err(self.error(&format!(
                    "{function}: {} is tunable, but only in Event Mode: call fmi2EnterEventMode first",
                    v.name
                )))
            }
            (Causality::Parameter, _) => Err(self.error(&format!(
                "{function}: {} is a fixed parameter and cannot be changed after initialization",
                v.name
            ))),
        }
    }

    /// fmi2SetReal. Values are checked for finiteness here; physical ranges at initialization
    /// (they depend on each other), or here for inputs and tunable parameters.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        const F: &str = "fmi2SetReal";
        if let Err(s) = self.allowed(F, SET) {
            return s;
        }
        for (vr, &value) in vrs.iter().zip(values) {
            let v = match self.variable(F, *vr, BaseType::Real) {
                Ok(v) => v,
                Err(s) => return s,
            };
            let tunable = match self.settable(F, v) {
                Ok(t) => t,
                Err(s) => return s,
            };
            if !value.is_finite() {
                return self.error(&format!("{F}: {} = {value} is not finite", v.name));
            }
            match v.access {
                Access::Real(_, set) if tunable => {
                    self.outputs_changed();
                    let model = self.core.model.as_mut().expect("initialized");
                    let mut p = model.params().clone();
                    set(&mut p, value);
                    // rotor.omega is the one tunable Real parameter (variables.rs): the
                    // model re-derives what depends on it.
                    debug_assert!(
                        Parameters {
                            omega: model.params().omega,
                            ..p.clone()
                        } == *model.params(),
                        "{} is tunable but not rotor.omega",
                        v.name
                    );
                    if let Err(e) = model.set_omega(p.omega) {
                        return self.error(&format!("{F}: {e}"));
                    }
                    self.core.params = model.params().clone();
                    self.states_changed = true;
                    self.log(
                        Status::Ok,
                        "logEvents",
                        &format!("{} changed to {}", v.name, Short(value)),
                    );
                }
                Access::Real(_, set) => {
                    set(&mut self.core.params, value);
                    self.invalidate();
                }
                Access::Input(k) => {
                    let mut inputs = self.core.inputs;
                    inputs[k] = value;
                    // The input's derivative stays in force: the standard orders neither
                    // call before the other.
                    let rates = self.rates();
                    if self.before_exit() {
                        // Checked with the others when the model is built.
                        self.core.inputs = inputs;
                        self.invalidate();
                        continue;
                    }
                    self.outputs_changed();
                    let result = match self.core.model.as_mut() {
                        Some(model) => model.set_inputs_and_rates(inputs, rates),
                        None => Ok(()),
                    };
                    if let Err(e) = result {
                        return self.error(&format!("{F}: {e}"));
                    }
                    self.core.inputs = inputs;
                    self.core.input_rates = rates;
                }
                _ => unreachable!("base type checked"),
            }
        }
        Status::Ok
    }

    /// fmi2SetInteger (Integer and Enumeration parameters).
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        const F: &str = "fmi2SetInteger";
        if let Err(s) = self.allowed(F, SET_DISCRETE) {
            return s;
        }
        for (vr, &value) in vrs.iter().zip(values) {
            let v = match self.variable(F, *vr, BaseType::Integer) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if let Err(s) = self.settable(F, v) {
                return s;
            }
            if let Access::Integer(_, set) = v.access {
                if let Err(e) = set(&mut self.core.params, value) {
                    return self.error(&format!("{F}: {e}"));
                }
                self.invalidate();
            }
        }
        Status::Ok
    }

    /// fmi2SetBoolean.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        const F: &str = "fmi2SetBoolean";
        if let Err(s) = self.allowed(F, SET_DISCRETE) {
            return s;
        }
        for (vr, &value) in vrs.iter().zip(values) {
            let v = match self.variable(F, *vr, BaseType::Boolean) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if let Err(s) = self.settable(F, v) {
                return s;
            }
            if let Access::Boolean(_, set) = v.access {
                set(&mut self.core.params, value);
                self.invalidate();
            }
        }
        Status::Ok
    }

    /// fmi2SetString.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Status {
        const F: &str = "fmi2SetString";
        if let Err(s) = self.allowed(F, SET_DISCRETE) {
            return s;
        }
        for (vr, &value) in vrs.iter().zip(values) {
            let v = match self.variable(F, *vr, BaseType::String) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if let Err(s) = self.settable(F, v) {
                return s;
            }
            // A value fmi2GetString could not hand back (from C it cannot hold a NUL; the
            // Rust callers can pass one).
            if let Some(at) = value.find('\0') {
                return self.error(&format!(
                    "{F}: {} = \"{}\" holds a NUL byte (at byte {at}): a C string cannot carry it",
                    v.name,
                    bounded(&value.replace('\0', "\\0"), 80)
                ));
            }
            if let Access::String(_, set) = v.access {
                set(&mut self.core.params, value);
                self.invalidate();
            }
        }
        Status::Ok
    }

    /// fmi2GetDirectionalDerivative: d(unknowns)/d(knowns)·seed; knowns are inputs or
    /// continuous states, unknowns outputs or state derivatives (exact; see
    /// [`Model::directional_derivative`]).
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        const F: &str = "fmi2GetDirectionalDerivative";
        let mask = match self.kind {
            Kind::CoSimulation => 2 | 4 | 8 | 16 | 32 | 64,
            Kind::ModelExchange => 2 | EVENT | CONTINUOUS | 32 | 64,
        };
        if let Err(s) = self
            .ready_to_get(F, true)
            .and_then(|()| self.allowed(F, mask))
        {
            return s;
        }
        let mut ks = Vec::with_capacity(knowns.len());
        for vr in knowns {
            let v = match self.variable(F, *vr, BaseType::Real) {
                Ok(v) => v,
                Err(s) => return s,
            };
            match (input_index(&v.name), state_index(v)) {
                (Some(k), _) => ks.push(Known::Input(k)),
                (None, Some(i)) => ks.push(Known::State(i)),
                _ => {
                    return self.error(&format!(
                        "{F}: {} is not an input or a continuous state",
                        v.name
                    ));
                }
            }
        }
        let mut us = Vec::with_capacity(unknowns.len());
        for vr in unknowns {
            let v = match self.variable(F, *vr, BaseType::Real) {
                Ok(v) => v,
                Err(s) => return s,
            };
            match v.access {
                Access::Output(_) => us.push(v.access),
                Access::Local(..) if v.derivative_of.is_some() => us.push(v.access),
                _ => {
                    return self.error(&format!(
                        "{F}: {} is not an output or a state derivative",
                        v.name
                    ));
                }
            }
        }
        if let Some(bad) = seed.iter().find(|s| !s.is_finite()) {
            return self.error(&format!("{F}: seed value {bad} is not finite"));
        }
        let Some(model) = self.core.model.as_ref() else {
            return self.error(&format!("{F}: no values: the model failed to initialize"));
        };
        let eval = |m: &Model| -> Vec<f64> {
            let o = m.outputs();
            us.iter()
                .map(|a| match *a {
                    Access::Output(get) => get.of(&o),
                    Access::Local(get, i) => get(m, i),
                    _ => unreachable!("checked above"),
                })
                .collect()
        };
        let d = model.directional_derivative(&ks, seed, eval);
        for (o, v) in out.iter_mut().zip(d) {
            *o = v;
        }
        Status::Ok
    }

    /// fmi2GetFMUstate: a copy of everything the instance holds.
    pub fn snapshot(&self) -> Result<Snapshot, Status> {
        self.allowed("fmi2GetFMUstate", ANY_OPEN)?;
        Ok(Snapshot {
            input_rates: self.rates(),
            ..self.core.clone()
        })
    }

    /// fmi2SetFMUstate: back to a snapshot.
    pub fn restore(&mut self, s: &Snapshot) -> Status {
        const F: &str = "fmi2SetFMUstate";
        if let Err(st) = self.allowed(F, ANY_OPEN) {
            return st;
        }
        // A deserialized state comes from outside: check it is one this instance can be in.
        let foreign = match self.kind {
            Kind::CoSimulation => matches!(s.state, State::EventMode | State::ContinuousTimeMode),
            Kind::ModelExchange => matches!(
                s.state,
                State::StepComplete | State::StepFailed | State::StepCanceled
            ),
        };
        if foreign {
            return self.error(&format!(
                "{F}: the FMU state is in state {:?}, which a {:?} instance cannot be in",
                s.state, self.kind
            ));
        }
        let needs_model = matches!(
            s.state,
            State::StepComplete
                | State::StepFailed
                | State::StepCanceled
                | State::EventMode
                | State::ContinuousTimeMode
        );
        if needs_model && s.model.is_none() {
            return self.error(&format!(
                "{F}: inconsistent FMU state: state {:?} without an initialized model",
                s.state
            ));
        }
        self.core = s.clone();
        self.core.params.resource_dir = self.resource_dir.clone();
        self.init_failure = None;
        self.outputs_changed();
        // The host takes its states from the restored instance.
        self.states_changed = false;
        Status::Ok
    }
}

#[cfg(test)]
mod output_cache_tests;
#[cfg(test)]
mod strings_tests;
#[cfg(test)]
mod tests;
