//! The C API's time domain (`rb_instance_*`): a [`Model`] stepped by the host, its inputs and
//! outputs by struct or by FMI name.

use super::*;
use crate::model::limits;
use crate::numeric::short::Short;

/// Opaque time-domain instance: the blade's modal forced response.
pub struct RbInstance {
    model: Model,
    /// Why the instance stopped: a step left its state not finite. Every later call but
    /// `rb_instance_time` and `rb_instance_free` then fails with this message.
    stopped: Option<String>,
}

impl RbInstance {
    /// A model of `params` initialized at `inputs`, at `start` (s, within the model's clock,
    /// [`limits::check_time`]).
    pub(super) fn at(params: Parameters, inputs: Inputs, start: f64) -> Result<Self, RbStatus> {
        limits::check_time("start_time", start)
            .map_err(|e| fail(RbStatus::InvalidArgument, e.0))?;
        Model::new(params, inputs, start)
            .map(|model| RbInstance {
                model,
                stopped: None,
            })
            .map_err(|e| fail(RbStatus::ModelError, e.0))
    }

    /// `Ok` unless the instance stopped (then the error saying why).
    fn running(&self) -> Result<(), RbStatus> {
        match &self.stopped {
            None => Ok(()),
            Some(why) => Err(fail(RbStatus::ModelError, why.clone())),
        }
    }

    /// The model.
    pub(super) fn model(&self) -> &Model {
        &self.model
    }
}

/// Inputs, held over the next step (SI; see docs/INTERFACE.md). Start from
/// `rb_inputs_default()`: a zero-initialized struct means V∞ = 0, not the model's 0.5 m/s.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct RbInputs {
    /// `rotor.collective`, rad: pitch added to the base pitch.
    pub collective: f64,
    /// `aero.V_inf`, m/s.
    pub v_inf: f64,
    /// `aero.inflow_delta`, m/s.
    pub inflow_delta: f64,
}

/// Outputs at the instance's current time (SI; see docs/INTERFACE.md).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct RbOutputs {
    /// `tip.w`, m.
    pub tip_w: f64,
    /// `tip.w_dot`, m/s.
    pub tip_w_dot: f64,
    /// `tip.theta`, rad.
    pub tip_theta: f64,
    /// `tip.theta_dot`, rad/s.
    pub tip_theta_dot: f64,
    /// `root.shear`, N, positive up.
    pub root_shear: f64,
    /// `root.flap_moment`, N m, positive tip-up.
    pub root_flap_moment: f64,
    /// `root.torque`, N m, positive nose-up.
    pub root_torque: f64,
    /// `aero.lift`, N.
    pub aero_lift: f64,
    /// `rotor.pitch`, rad.
    pub pitch: f64,
    /// `tip.v`, m, lag, positive in the direction of rotation (0 for the paper's blade).
    pub tip_v: f64,
    /// `tip.v_dot`, m/s.
    pub tip_v_dot: f64,
    /// `root.inplane_shear`, N, positive in the direction of rotation.
    pub root_inplane_shear: f64,
    /// `root.lag_moment`, N m (edgewise).
    pub root_lag_moment: f64,
}

impl RbOutputs {
    /// The FMI names of [`RbOutputs::values`].
    const NAMES: [&'static str; 13] = [
        "tip.w",
        "tip.w_dot",
        "tip.theta",
        "tip.theta_dot",
        "root.shear",
        "root.flap_moment",
        "root.torque",
        "aero.lift",
        "rotor.pitch",
        "tip.v",
        "tip.v_dot",
        "root.inplane_shear",
        "root.lag_moment",
    ];

    /// Every field, in declaration order.
    fn values(&self) -> [f64; 13] {
        [
            self.tip_w,
            self.tip_w_dot,
            self.tip_theta,
            self.tip_theta_dot,
            self.root_shear,
            self.root_flap_moment,
            self.root_torque,
            self.aero_lift,
            self.pitch,
            self.tip_v,
            self.tip_v_dot,
            self.root_inplane_shear,
            self.root_lag_moment,
        ]
    }
}

impl From<&crate::response::Outputs> for RbOutputs {
    fn from(o: &crate::response::Outputs) -> RbOutputs {
        let &crate::response::Outputs {
            tip_w,
            tip_w_dot,
            tip_theta,
            tip_theta_dot,
            root_shear,
            root_flap_moment,
            root_torque,
            aero_lift,
            pitch,
            tip_v,
            tip_v_dot,
            root_inplane_shear,
            root_lag_moment,
            ..
        } = o;
        RbOutputs {
            tip_w,
            tip_w_dot,
            tip_theta,
            tip_theta_dot,
            root_shear,
            root_flap_moment,
            root_torque,
            aero_lift,
            pitch,
            tip_v,
            tip_v_dot,
            root_inplane_shear,
            root_lag_moment,
        }
    }
}

/// The model's default inputs (the FMU's start values: `rotor.collective` 0, `aero.V_inf`
/// 0.5 m/s, `aero.inflow_delta` 0), to change field by field.
#[unsafe(no_mangle)]
pub extern "C" fn rb_inputs_default() -> RbInputs {
    let d = Inputs::default();
    RbInputs {
        collective: d[Input::Collective],
        v_inf: d[Input::VInf],
        inflow_delta: d[Input::InflowDelta],
    }
}

/// The instance behind `p`, unless it is NULL or stopped.
///
/// SAFETY: `p` is NULL or from `rb_instance_new`.
unsafe fn instance_mut<'a>(p: *mut RbInstance) -> Result<&'a mut RbInstance, RbStatus> {
    // SAFETY: the caller's contract.
    let inst =
        unsafe { p.as_mut() }.ok_or_else(|| fail(RbStatus::InvalidArgument, "instance is NULL"))?;
    inst.running()?;
    Ok(inst)
}

/// The instance behind `p`, unless it is NULL or stopped.
///
/// SAFETY: `p` is NULL or from `rb_instance_new`.
pub(super) unsafe fn instance_ref<'a>(p: *const RbInstance) -> Result<&'a RbInstance, RbStatus> {
    // SAFETY: the caller's contract.
    let inst =
        unsafe { p.as_ref() }.ok_or_else(|| fail(RbStatus::InvalidArgument, "instance is NULL"))?;
    inst.running()?;
    Ok(inst)
}

/// Create a time-domain instance of the configuration at `start_time` (s; finite, |t| ≤ 1e12
/// s, the clock the FMU has too), with the default inputs (`rb_inputs_default()`) and the
/// initial shape of Eqs. 30–31. On failure `*out` is NULL and `rb_last_error` names the
/// variable and value (`RB_STATUS_INVALID_ARGUMENT` for a `start_time` out of range).
///
/// # Safety
/// `cfg` from `rb_config_new`; `out` a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rb_instance_new(
    cfg: *const RbConfig,
    start_time: f64,
    out: *mut *mut RbInstance,
) -> RbStatus {
    // SAFETY: the caller's contract; no inputs (n = 0) are read.
    unsafe {
        super::rb_instance_new_at(cfg, start_time, std::ptr::null(), std::ptr::null(), 0, out)
    }
}

/// Set the inputs for the next steps. On error the previous inputs stay.
///
/// # Safety
/// `inst` from `rb_instance_new`; `inputs` a readable `rb_inputs`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rb_instance_set_inputs(
    inst: *mut RbInstance,
    inputs: *const RbInputs,
) -> RbStatus {
    guarded(|| {
        // SAFETY: the caller's contract.
        let inst = match unsafe { instance_mut(inst) } {
            Ok(i) => i,
            Err(s) => return s,
        };
        // SAFETY: the caller's contract.
        let Some(i) = (unsafe { inputs.as_ref() }) else {
            return fail(RbStatus::InvalidArgument, "inputs is NULL");
        };
        let mut inputs = *inst.model.inputs();
        inputs[Input::Collective] = i.collective;
        inputs[Input::VInf] = i.v_inf;
        inputs[Input::InflowDelta] = i.inflow_delta;
        match inst.model.set_inputs(inputs) {
            Ok(()) => RbStatus::Ok,
            Err(e) => fail(RbStatus::InvalidArgument, e.0),
        }
    })
}

/// Advance by `h` seconds, exactly for the held inputs. `h` must be positive and finite, and
/// the step must end within |t| ≤ 1e12 s (the model's clock, the FMU's too) and move the
/// clock (above its resolution at the current time); otherwise
/// `RB_STATUS_INVALID_ARGUMENT`, nothing has moved and the instance stays usable. A step
/// that leaves the state not finite returns `RB_STATUS_MODEL_ERROR` naming the state and
/// its value, and stops the instance: every later call on it but `rb_instance_time` and
/// `rb_instance_free` fails with that message (free it and create a new one).
///
/// # Safety
/// `inst` from `rb_instance_new`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rb_instance_step(inst: *mut RbInstance, h: f64) -> RbStatus {
    guarded(|| {
        // SAFETY: the caller's contract.
        let inst = match unsafe { instance_mut(inst) } {
            Ok(i) => i,
            Err(s) => return s,
        };
        let t = inst.model.time();
        if let Err(e) = limits::check_step("h", t, h) {
            return fail(RbStatus::InvalidArgument, e.0);
        }
        if let Err(e) = inst.model.step(h) {
            return fail(RbStatus::ModelError, e.0);
        }
        match inst.model.non_finite_state() {
            None => RbStatus::Ok,
            Some(what) => {
                let why = format!(
                    "the step h = {} from t = {} s left the state not finite ({what}): the \
                     instance is stopped; free it and create a new one",
                    Short(h),
                    Short(t)
                );
                inst.stopped = Some(why.clone());
                fail(RbStatus::ModelError, why)
            }
        }
    })
}

/// The outputs at the instance's current time. Never a non-finite value with
/// `RB_STATUS_OK`: one is `RB_STATUS_MODEL_ERROR` naming the output (nothing is written).
///
/// # Safety
/// `inst` from `rb_instance_new`; `out` a writable `rb_outputs`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rb_instance_outputs(
    inst: *const RbInstance,
    out: *mut RbOutputs,
) -> RbStatus {
    guarded(|| {
        // SAFETY: the caller's contract.
        let inst = match unsafe { instance_ref(inst) } {
            Ok(i) => i,
            Err(s) => return s,
        };
        if out.is_null() {
            return fail(RbStatus::InvalidArgument, "out is NULL");
        }
        // Blade 1's own outputs alone: rb_outputs holds no others.
        let mut o = crate::response::Outputs::default();
        inst.model.own_outputs_into(&mut o);
        let o = RbOutputs::from(&o);
        let values = o.values();
        // Branch-free on the way that succeeds; the name is looked for only on failure.
        if !values.iter().fold(true, |ok, v| ok & v.is_finite()) {
            let k = values.iter().position(|v| !v.is_finite()).unwrap_or(0);
            return not_finite(inst, RbOutputs::NAMES[k], values[k]);
        }
        // SAFETY: checked non-null; the caller's writable struct.
        unsafe { *out = o };
        RbStatus::Ok
    })
}

/// The input of FMI name `name`, or an error naming it.
pub(super) fn input_named(name: &str) -> Result<Input, RbStatus> {
    Input::by_name(name)
        .ok_or_else(|| fail(RbStatus::InvalidArgument, format!("{name} is not an input")))
}

/// Set one input by its FMI name (docs/INTERFACE.md: `rotor.cyclic_sin`, `hub.velocity[1]`,
/// …), the others kept; the forward-flight inputs need a model that runs forward flight
/// (`aero.model = 3`, or any forward-flight parameter). On error the previous value stays.
///
/// # Safety
/// `inst` from `rb_instance_new`; `name` a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rb_instance_set_input(
    inst: *mut RbInstance,
    name: *const c_char,
    value: f64,
) -> RbStatus {
    guarded(|| {
        // SAFETY: the caller's contract.
        let inst = match unsafe { instance_mut(inst) } {
            Ok(i) => i,
            Err(s) => return s,
        };
        // SAFETY: the caller's contract.
        let name = match unsafe { text(name, "name") } {
            Ok(n) => n,
            Err(s) => return s,
        };
        let k = match input_named(name) {
            Ok(k) => k,
            Err(s) => return s,
        };
        let mut inputs = *inst.model.inputs();
        inputs[k] = value;
        // The model checks the value (finite, within the input's range).
        match inst.model.set_inputs(inputs) {
            Ok(()) => RbStatus::Ok,
            Err(e) => fail(RbStatus::InvalidArgument, e.0),
        }
    })
}

/// Any Real variable by its FMI name (docs/variables.md) at the instance's current time,
/// into `*out`: an output (`hub.force[3]`, `root.flap_angle`), an input (`aero.V_inf`), a
/// Real parameter (`blade.length`), a calculated parameter (`freq.lag[1]`, `rotor.pitch_trim`) or a
/// state (`modes.q[1]`); the variable table the FMU declares, read as fmi2GetReal reads it.
/// An unknown name, or an Integer, Boolean or String variable, is
/// `RB_STATUS_INVALID_ARGUMENT`. A non-finite output or state is `RB_STATUS_MODEL_ERROR`
/// naming it (`*out` not written); a calculated parameter may be NaN where its description
/// says so (e.g. `freq.lag[1]` of the paper's blade, which has no lag field), as over FMI.
///
/// # Safety
/// `inst` from `rb_instance_new`; `name` a NUL-terminated string; `out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rb_instance_output(
    inst: *const RbInstance,
    name: *const c_char,
    out: *mut f64,
) -> RbStatus {
    guarded(|| {
        // SAFETY: the caller's contract.
        let inst = match unsafe { instance_ref(inst) } {
            Ok(i) => i,
            Err(s) => return s,
        };
        // SAFETY: the caller's contract.
        let name = match unsafe { text(name, "name") } {
            Ok(n) => n,
            Err(s) => return s,
        };
        if out.is_null() {
            return fail(RbStatus::InvalidArgument, "out is NULL");
        }
        let Some(v) = variables::by_name(name) else {
            return fail(
                RbStatus::InvalidArgument,
                format!("\"{name}\" is not a variable of RotorBlade"),
            );
        };
        let m = &inst.model;
        let value = match v.access {
            Access::Real(get, _) => get(m.params()),
            Access::Input(k) => m.inputs()[k],
            Access::Calculated(get, i) => get(m, i),
            Access::Output(get) => get.of(&m.outputs()),
            Access::Local(get, i) => get(m, i),
            Access::Integer(..)
            | Access::CalculatedInteger(..)
            | Access::Boolean(..)
            | Access::String(..) => {
                return fail(
                    RbStatus::InvalidArgument,
                    format!(
                        "{name} is not a Real variable (rb_instance_output reads Real ones; \
                         its type is {:?})",
                        v.base_type()
                    ),
                );
            }
        };
        // The calculated parameters document their NaN ("not applicable"), as over FMI.
        if !value.is_finite() && !matches!(v.access, Access::Calculated(..)) {
            return not_finite(inst, name, value);
        }
        // SAFETY: checked non-null; the caller's writable double.
        unsafe { *out = value };
        RbStatus::Ok
    })
}

/// The error of a non-finite output or state `name` = `value` (cold: out of the reads' way).
#[cold]
fn not_finite(inst: &RbInstance, name: &str, value: f64) -> RbStatus {
    fail(
        RbStatus::ModelError,
        format!(
            "{name} = {} at t = {} s: not finite (the parameters and inputs lie outside what \
             the model represents)",
            Short(value),
            Short(inst.model.time())
        ),
    )
}

/// The instance's current time, s (NaN for NULL).
///
/// # Safety
/// `inst` NULL or from `rb_instance_new`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rb_instance_time(inst: *const RbInstance) -> f64 {
    // SAFETY: the caller's contract.
    unsafe { inst.as_ref() }.map_or(f64::NAN, |i| i.model.time())
}

/// Free an instance (NULL is ignored).
///
/// # Safety
/// `inst` NULL or from `rb_instance_new`, freed once.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rb_instance_free(inst: *mut RbInstance) {
    if !inst.is_null() {
        // SAFETY: the caller's contract.
        drop(unsafe { Box::from_raw(inst) });
    }
}

#[cfg(test)]
mod tests;
