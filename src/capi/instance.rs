//! The C API's time domain (`rb_instance_*`): a [`Model`] stepped by the host, its inputs and
//! outputs by struct or by FMI name.

use super::*;

/// Opaque time-domain instance: the blade's modal forced response.
pub struct RbInstance {
    model: Model,
}

impl RbInstance {
    /// A model of `params` initialized at `inputs`.
    pub(super) fn at(params: Parameters, inputs: Inputs, start: f64) -> Result<Self, RbStatus> {
        if !start.is_finite() {
            return Err(fail(
                RbStatus::InvalidArgument,
                format!("start_time = {start} is not finite"),
            ));
        }
        Model::new(params, inputs, start)
            .map(|model| RbInstance { model })
            .map_err(|e| fail(RbStatus::ModelError, e.0))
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

/// SAFETY: `p` is NULL or from `rb_instance_new`.
unsafe fn instance_mut<'a>(p: *mut RbInstance) -> Result<&'a mut RbInstance, RbStatus> {
    // SAFETY: the caller's contract.
    unsafe { p.as_mut() }.ok_or_else(|| fail(RbStatus::InvalidArgument, "instance is NULL"))
}

/// SAFETY: `p` is NULL or from `rb_instance_new`.
pub(super) unsafe fn instance_ref<'a>(p: *const RbInstance) -> Result<&'a RbInstance, RbStatus> {
    // SAFETY: the caller's contract.
    unsafe { p.as_ref() }.ok_or_else(|| fail(RbStatus::InvalidArgument, "instance is NULL"))
}

/// Create a time-domain instance of the configuration at `start_time` (s), with the default
/// inputs (`rb_inputs_default()`) and the initial shape of Eqs. 30–31. On failure `*out`
/// is NULL and `rb_last_error` names the variable and value.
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

/// Advance by `h` seconds (h > 0), exactly for the held inputs.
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
        if !(h > 0.0 && h.is_finite()) {
            return fail(
                RbStatus::InvalidArgument,
                format!("h = {h}: the step must be positive and finite"),
            );
        }
        match inst.model.step(h) {
            Ok(()) => RbStatus::Ok,
            Err(e) => fail(RbStatus::ModelError, e.0),
        }
    })
}

/// The outputs at the instance's current time.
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
        // Blade 1's own outputs alone: rb_outputs holds no others (issue 14).
        let mut o = crate::response::Outputs::default();
        inst.model.own_outputs_into(&mut o);
        // SAFETY: checked non-null; the caller's writable struct.
        unsafe { *out = (&o).into() };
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

/// One output by its FMI name (any output of docs/INTERFACE.md, e.g. `hub.force[3]`,
/// `root.flap_angle`) at the instance's current time, into `*out`.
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
        let Some(Access::Output(get)) = variables::by_name(name).map(|v| v.access) else {
            return fail(
                RbStatus::InvalidArgument,
                format!("{name} is not an output"),
            );
        };
        // SAFETY: checked non-null; the caller's writable double.
        unsafe { *out = get.of(&inst.model.outputs()) };
        RbStatus::Ok
    })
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
