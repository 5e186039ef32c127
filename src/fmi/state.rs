//! FMU state: in-memory snapshots (fmi2GetFMUstate/SetFMUstate) and their serialized form.
//!
//! A snapshot is a copy of everything the instance holds, the model itself included. The
//! serialized form is a versioned, checked byte format, not a memory image:
//!
//! ```text
//! "RBFS" | version u32 | payload length u64 | payload | FNV-1a-64 of the payload
//! payload: instance state u8 | dirty u8 | start time f64 | inputs N×f64 | input rates N×f64
//!        | every parameter of the variable table, in table order (Real f64, Integer i32,
//!          Boolean u8, String u32 length + UTF-8)
//!        | blade file applied u8
//!        | has model u8 [ time f64 | trim inputs N×f64 | blades u32
//!                        | per blade: modal pairs u32 | (q, q̇) f64 pairs
//!                                   | azimuth carrier t, sin, cos f64 | age u32
//!                                   | last error estimate f64 | carried sub-step f64
//!                        | inflow u8 [ ν0, νs, νc f64 | last error estimate f64
//!                                    | carried sub-step f64 ]
//!                        | flight u8 | trimmed controls 3×f64
//!                        | files u32 | per file: parameter (u32 length + UTF-8)
//!                                   | path (u32 length + UTF-8) | FNV-1a-64 of its bytes u64 ]
//! ```
//!
//! little-endian; N = [`crate::model::N_INPUTS`], in the order of [`crate::model::Input`].
//!
//! Deserializing rebuilds the model from the parameters (the eigenproblem is deterministic)
//! and restores time and modal state. The files the model was built from (the blade file,
//! the section file a `.bmi` names, the airfoil table) are read again for that: each must
//! hash as it did when the state was saved, or the restore is refused naming the parameter
//! and the file ([`crate::model::SourceFile`]). A buffer with a valid checksum can still be
//! crafted, so every field is checked: a time within the FMI layer's
//! [`crate::model::limits::MAX_TIME`]; every input within its declared range, every rate and
//! Real parameter finite, every string free of NUL (a C host could not read it back); the
//! trimmed controls within the trim's own bounds; the modal coordinates, velocities and
//! inflow finite and below the physical bounds of [`crate::model::Model::check_dynamic_state`].
//! A truncated, corrupted, foreign or impossible buffer is an error that names what is
//! wrong, with the value in `{:e}` form.

use super::instance::State;
use crate::model::variables::{Access, Causality, variables};
use crate::model::{DynamicState, Input, Inputs, Model, Parameters, SourceFile};
use crate::numeric::fnv::fnv1a;
use crate::response::Azimuth;

const MAGIC: &[u8; 4] = b"RBFS";
/// 2: the input rates follow the inputs; the model block holds the inputs it was derived at
/// and, after the modal pairs, the carried azimuth (sin ψ, cos ψ, age). 3: the real-blade
/// parameters in the table and the "blade file applied" byte after them. 4: every input of
/// [`crate::model::Input`] and its rate, and the forward-flight parameters.
/// 5: after the azimuth carrier, forward flight's last error estimate and the response kind
/// (1 forward flight, 0 the paper's), so that a restore rebuilds the response it was.
/// 6: every blade's pairs and carrier, the inflow state. 7: after the response kind, the
/// trimmed controls (3 f64), taken as they are on a restore instead of solving the trim again.
/// 8: each blade's error estimate after its carrier and the inflow's after the inflow state
/// (one maximum restored into every part stayed there); after the controls, the files the
/// model was built from with the hashes of their bytes. 9: the table's `init.state` and
/// `init.v_slope` parameters (the start is a function of the parameters: no new state).
/// 10: the `solver.substeps` parameter; after each blade's error estimate and after the
/// inflow's, the sub-step size the next step starts from (the adaptive stepping carries it).
const VERSION: u32 = 10;

/// Everything an instance holds, as fmi2GetFMUstate copies it.
#[derive(Debug, Clone)]
pub struct Snapshot {
    /// The state-machine state.
    pub state: State,
    /// Parameters.
    pub params: Parameters,
    /// Inputs.
    pub inputs: Inputs,
    /// Rates of the inputs (fmi2SetRealInputDerivatives), in the order of `inputs`.
    pub input_rates: Inputs,
    /// Start time of the experiment.
    pub start_time: f64,
    /// The model (None before initialization).
    pub model: Option<Model>,
    /// Parameters changed since the model was built.
    pub dirty: bool,
}

/// Every state, in the order of its one-byte code.
const STATES: [State; 9] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepFailed,
    State::StepCanceled,
    State::Terminated,
    State::Error,
    State::EventMode,
    State::ContinuousTimeMode,
];

fn state_code(s: State) -> u8 {
    STATES
        .iter()
        .position(|x| *x == s)
        .expect("every state is listed") as u8
}

fn state_from(code: u8) -> Option<State> {
    STATES.get(code as usize).copied()
}

/// `bytes` as a u32 length and the bytes.
fn put_text(p: &mut Vec<u8>, bytes: &[u8]) {
    p.extend_from_slice(&(bytes.len() as u32).to_le_bytes());
    p.extend_from_slice(bytes);
}

impl Snapshot {
    /// A freshly instantiated (or reset) instance: default parameters and inputs, no model.
    pub fn instantiated() -> Snapshot {
        Snapshot {
            state: State::Instantiated,
            params: Parameters::default(),
            inputs: Inputs::default(),
            input_rates: Inputs::ZERO,
            start_time: 0.0,
            model: None,
            dirty: true,
        }
    }

    /// The state of a Co-Simulation instance stepping `model` (its parameters, inputs and
    /// input rates are the model's).
    pub fn stepping(model: Model, start_time: f64) -> Snapshot {
        Snapshot {
            state: State::StepComplete,
            params: model.params().clone(),
            inputs: *model.inputs(),
            input_rates: model.input_rates(),
            start_time,
            model: Some(model),
            dirty: false,
        }
    }

    /// The serialized bytes.
    pub fn serialize(&self) -> Vec<u8> {
        let mut p = Vec::with_capacity(1024);
        p.push(state_code(self.state));
        p.push(self.dirty as u8);
        p.extend_from_slice(&self.start_time.to_le_bytes());
        for v in self.inputs.0.into_iter().chain(self.input_rates.0) {
            p.extend_from_slice(&v.to_le_bytes());
        }
        for var in variables()
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
        {
            match var.access {
                Access::Real(get, _) => p.extend_from_slice(&get(&self.params).to_le_bytes()),
                Access::Integer(get, _) => p.extend_from_slice(&get(&self.params).to_le_bytes()),
                Access::Boolean(get, _) => p.push(get(&self.params) as u8),
                Access::String(get, _) => put_text(&mut p, get(&self.params).as_bytes()),
                _ => unreachable!("parameters are Real, Integer, Boolean or String"),
            }
        }
        // Whether a blade file's values were applied already (a restore must not apply them
        // again to a parameter that happens to equal its default).
        p.push(self.params.blade_applied as u8);
        match &self.model {
            None => p.push(0),
            Some(m) => {
                p.push(1);
                p.extend_from_slice(&m.time().to_le_bytes());
                let t = m.trim_inputs();
                for v in t.0 {
                    p.extend_from_slice(&v.to_le_bytes());
                }
                let d = m.dynamic_state();
                p.extend_from_slice(&(d.pairs.len() as u32).to_le_bytes());
                for (((pairs, a), e), hs) in d
                    .pairs
                    .iter()
                    .zip(&d.carriers)
                    .zip(&d.errors)
                    .zip(&d.step_sizes)
                {
                    p.extend_from_slice(&(pairs.len() as u32).to_le_bytes());
                    for (q, v) in pairs {
                        p.extend_from_slice(&q.to_le_bytes());
                        p.extend_from_slice(&v.to_le_bytes());
                    }
                    for v in [a.t, a.sin, a.cos] {
                        p.extend_from_slice(&v.to_le_bytes());
                    }
                    p.extend_from_slice(&a.age.to_le_bytes());
                    p.extend_from_slice(&e.to_le_bytes());
                    p.extend_from_slice(&hs.to_le_bytes());
                }
                match d.inflow {
                    None => p.push(0),
                    Some(nu) => {
                        p.push(1);
                        for v in nu {
                            p.extend_from_slice(&v.to_le_bytes());
                        }
                        p.extend_from_slice(&d.inflow_error.to_le_bytes());
                        p.extend_from_slice(&d.inflow_step_size.to_le_bytes());
                    }
                }
                p.push(m.is_flight() as u8);
                for v in m.derived().trim {
                    p.extend_from_slice(&v.to_le_bytes());
                }
                let files = m.sources();
                p.extend_from_slice(&(files.len() as u32).to_le_bytes());
                for f in files {
                    put_text(&mut p, f.parameter.as_bytes());
                    put_text(&mut p, f.path.to_string_lossy().as_bytes());
                    p.extend_from_slice(&f.hash.to_le_bytes());
                }
            }
        }
        let mut out = Vec::with_capacity(p.len() + 24);
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&VERSION.to_le_bytes());
        out.extend_from_slice(&(p.len() as u64).to_le_bytes());
        out.extend_from_slice(&p);
        out.extend_from_slice(&fnv1a(&p, 0).to_le_bytes());
        out
    }

    /// Parse and rebuild a snapshot from serialized bytes.
    pub fn deserialize(
        bytes: &[u8],
        resource_dir: Option<&std::path::Path>,
    ) -> Result<Snapshot, String> {
        if bytes.len() < 24 || &bytes[..4] != MAGIC {
            return Err("not a RotorBlade FMU state (bad magic or too short)".into());
        }
        let version = u32::from_le_bytes(bytes[4..8].try_into().expect("4 bytes"));
        if version != VERSION {
            return Err(format!(
                "FMU state version {version}, this FMU reads {VERSION}"
            ));
        }
        let len = u64::from_le_bytes(bytes[8..16].try_into().expect("8 bytes"));
        if len != (bytes.len() - 24) as u64 {
            return Err(format!(
                "FMU state of {} bytes declares a payload of {len}: truncated or padded",
                bytes.len()
            ));
        }
        let payload = &bytes[16..bytes.len() - 8];
        let sum = u64::from_le_bytes(bytes[bytes.len() - 8..].try_into().expect("8 bytes"));
        if sum != fnv1a(payload, 0) {
            return Err("FMU state checksum mismatch: the buffer is corrupted".into());
        }
        let mut r = Reader {
            bytes: payload,
            at: 0,
        };
        let state = state_from(r.u8()?).ok_or("FMU state: unknown instance state")?;
        let dirty = r.u8()? != 0;
        let start_time = r.f64()?;
        let inputs = r.inputs()?;
        let input_rates = r.inputs()?;
        check_time("start time", start_time)?;
        check_inputs(&inputs, &input_rates)?;
        // The resources folder is the instance's, not the state's (relative blade files).
        let mut params = Parameters {
            resource_dir: resource_dir.map(std::path::Path::to_path_buf),
            ..Parameters::default()
        };
        for var in variables()
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
        {
            match var.access {
                Access::Real(_, set) => {
                    let v = r.f64()?;
                    if !v.is_finite() {
                        return Err(format!("FMU state: {} = {v:e}: must be finite", var.name));
                    }
                    set(&mut params, v)
                }
                Access::Integer(_, set) => {
                    set(&mut params, r.i32()?).map_err(|e| format!("FMU state: {e}"))?
                }
                Access::Boolean(_, set) => set(&mut params, r.u8()? != 0),
                Access::String(_, set) => set(&mut params, &r.text(&var.name)?),
                _ => unreachable!("parameters are Real, Integer, Boolean or String"),
            }
        }
        params.blade_applied = match r.u8()? {
            0 => false,
            1 => true,
            _ => return Err("FMU state: bad blade flag".into()),
        };
        let model = match r.u8()? {
            0 => None,
            1 => {
                let time = r.f64()?;
                check_time("time", time)?;
                let trim_inputs = r.inputs()?;
                check_inputs(&trim_inputs, &Inputs::ZERO)
                    .map_err(|e| format!("{e} (the inputs the model was derived at)"))?;
                let blades = r.u32()? as usize;
                if blades > crate::response::MAX_BLADES {
                    return Err(format!("FMU state: {blades} blades is implausible"));
                }
                let mut d = DynamicState {
                    pairs: Vec::with_capacity(blades),
                    carriers: Vec::with_capacity(blades),
                    errors: Vec::with_capacity(blades),
                    step_sizes: Vec::with_capacity(blades),
                    inflow: None,
                    inflow_error: 0.0,
                    inflow_step_size: 0.0,
                };
                for k in 0..blades {
                    let n = r.u32()? as usize;
                    if n > 100_000 {
                        return Err(format!("FMU state: {n} modal pairs is implausible"));
                    }
                    let mut pairs = Vec::with_capacity(n);
                    for _ in 0..n {
                        pairs.push((r.f64()?, r.f64()?));
                    }
                    d.pairs.push(pairs);
                    let carrier = Azimuth {
                        t: r.f64()?,
                        sin: r.f64()?,
                        cos: r.f64()?,
                        age: r.u32()?,
                    };
                    if !carrier.t.is_nan() {
                        check_time(&format!("blade {}'s azimuth time", k + 1), carrier.t)?;
                    }
                    d.carriers.push(carrier);
                    d.errors.push(r.f64()?);
                    d.step_sizes.push(r.f64()?);
                }
                d.inflow = match r.u8()? {
                    0 => None,
                    1 => {
                        let nu = [r.f64()?, r.f64()?, r.f64()?];
                        d.inflow_error = r.f64()?;
                        d.inflow_step_size = r.f64()?;
                        Some(nu)
                    }
                    _ => return Err("FMU state: bad inflow flag".into()),
                };
                let flight = match r.u8()? {
                    0 => false,
                    1 => true,
                    _ => return Err("FMU state: bad response kind".into()),
                };
                let controls = [r.f64()?, r.f64()?, r.f64()?];
                let n_files = r.u32()? as usize;
                if n_files > 16 {
                    return Err(format!("FMU state: {n_files} files is implausible"));
                }
                let mut files = Vec::with_capacity(n_files);
                for _ in 0..n_files {
                    files.push(SourceFile {
                        parameter: r.text("a file's parameter")?,
                        path: r.text("a file's path")?.into(),
                        hash: r.u64()?,
                    });
                }
                // The files first: a rebuild on a rewritten file is refused as that, not by
                // whatever the new file makes of the model.
                crate::model::sources::check_unchanged(&params, &files)
                    .map_err(|e| format!("FMU state: {e}"))?;
                // Rebuilt at the inputs it was derived at (the trim depends on them), then
                // moved to the current inputs and rates.
                let mut m = Model::rebuild(
                    params.clone(),
                    trim_inputs,
                    start_time,
                    flight,
                    Some(controls),
                )
                .map_err(|e| format!("FMU state: rebuilding the model: {e}"))?;
                m.check_sources(&files)
                    .map_err(|e| format!("FMU state: {e}"))?;
                m.set_inputs_and_rates(inputs, input_rates)
                    .map_err(|e| format!("FMU state: {e}"))?;
                m.restore(time, &d).map_err(|e| e.0)?;
                Some(m)
            }
            _ => return Err("FMU state: bad model flag".into()),
        };
        if r.at != payload.len() {
            return Err("FMU state: trailing bytes after the payload".into());
        }
        Ok(Snapshot {
            state,
            params,
            inputs,
            input_rates,
            start_time,
            model,
            dirty,
        })
    }
}

/// A time of the state: the model's clock limit ([`crate::model::limits::check_time`]).
fn check_time(what: &str, t: f64) -> Result<(), String> {
    crate::model::limits::check_time(what, t).map_err(|e| format!("FMU state: {e}"))
}

/// Every input within its declared range ([`crate::model::input::InputInfo`]) and every rate
/// finite, each error naming the variable.
fn check_inputs(inputs: &Inputs, rates: &Inputs) -> Result<(), String> {
    for i in Input::ALL {
        let info = i.info();
        let (v, rate) = (inputs[i], rates[i]);
        if !(v.is_finite() && v.abs() <= info.limit) {
            return Err(format!("FMU state: {} = {v:e}: {}", info.name, info.range));
        }
        if !rate.is_finite() {
            return Err(format!(
                "FMU state: der({}) = {rate:e}: must be finite",
                info.name
            ));
        }
    }
    Ok(())
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or("FMU state truncated")?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    /// A u32 length and that many bytes of UTF-8 text with no NUL (a C string could not
    /// carry it: fmi2GetString would cut it); errors name `what`.
    fn text(&mut self, what: &str) -> Result<String, String> {
        let n = self.u32()? as usize;
        let s = std::str::from_utf8(self.take(n)?)
            .map_err(|_| format!("FMU state: {what} is not UTF-8"))?;
        if let Some(at) = s.find('\0') {
            return Err(format!(
                "FMU state: {what} holds a NUL byte (at byte {at} of {n}), which a C string \
                 cannot carry"
            ));
        }
        Ok(s.to_string())
    }
    fn inputs(&mut self) -> Result<Inputs, String> {
        let mut out = Inputs::ZERO;
        for v in out.0.iter_mut() {
            *v = self.f64()?;
        }
        Ok(out)
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
}

#[cfg(test)]
mod crafted_tests;
#[cfg(test)]
mod tests {
    use super::*;

    fn snapshot() -> Snapshot {
        let mut params = Parameters::default();
        params.section.layup = "[0/90/±45]s".into();
        params.omega = 40.0;
        let mut inputs = Inputs::default();
        inputs[crate::model::Input::Collective] = 0.01;
        let mut m = Model::new(params.clone(), inputs, 0.0).unwrap();
        let mut rates = Inputs::ZERO;
        rates.0[..3].copy_from_slice(&[0.02, 3.0, -0.1]);
        m.set_input_rates(rates).unwrap();
        for _ in 0..37 {
            m.step(1e-3).unwrap();
        }
        Snapshot::stepping(m, 0.0)
    }

    /// Every state, Model Exchange's included, has the one-byte code of the published format
    /// (written out here, not read from `STATES`): codes stay stable across versions.
    #[test]
    fn every_state_code_round_trips() {
        let wire = [
            (State::Instantiated, 0),
            (State::InitializationMode, 1),
            (State::StepComplete, 2),
            (State::StepFailed, 3),
            (State::StepCanceled, 4),
            (State::Terminated, 5),
            (State::Error, 6),
            (State::EventMode, 7),
            (State::ContinuousTimeMode, 8),
        ];
        assert_eq!(STATES.len(), wire.len());
        for (s, code) in wire {
            assert_eq!(state_code(s), code, "{s:?}");
            assert_eq!(state_from(code), Some(s));
        }
        assert_eq!(state_from(wire.len() as u8), None);
    }

    #[test]
    fn round_trip_restores_outputs_exactly() {
        let s = snapshot();
        let bytes = s.serialize();
        let back = Snapshot::deserialize(&bytes, None).unwrap();
        assert_eq!(back.params, s.params);
        assert_eq!(back.inputs, s.inputs);
        assert_eq!(back.input_rates, s.input_rates);
        let (mut a, mut b) = (s.model.unwrap(), back.model.unwrap());
        assert_eq!(a.time(), b.time());
        assert_eq!(a.outputs(), b.outputs());
        // The inputs keep moving along their rates after the restore.
        for _ in 0..20 {
            a.step(1e-3).unwrap();
            b.step(1e-3).unwrap();
            assert_eq!(a.outputs(), b.outputs());
            assert_eq!(a.inputs(), b.inputs());
        }
    }

    #[test]
    fn every_truncation_and_every_flipped_byte_is_an_error() {
        let bytes = snapshot().serialize();
        for n in 0..bytes.len() {
            assert!(
                Snapshot::deserialize(&bytes[..n], None).is_err(),
                "truncated at {n}"
            );
        }
        for i in (0..bytes.len()).step_by(7) {
            let mut b = bytes.clone();
            b[i] ^= 0x5a;
            assert!(Snapshot::deserialize(&b, None).is_err(), "flipped byte {i}");
        }
    }
}
