//! The exported FMI 2.0 functions: the only place (with the C API) where `unsafe` lives.
//!
//! Each function checks its pointers, copies what the host passes (callbacks, instance name)
//! and runs its body under `catch_unwind`, so no panic unwinds into the host: a panic becomes
//! fmi2Error with a logged message and the instance is put in its error state.

use super::description;
use super::instance::{Instance, Kind, Logger, Status};
use super::state::Snapshot;
use std::ffi::{CStr, CString, c_char, c_int, c_uint, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

type Fmi2Status = c_int;
type Fmi2Component = *mut c_void;
type Fmi2Boolean = c_int;
type Fmi2Vr = c_uint;

/// fmi2CallbackLogger: a printf-style variadic function.
type LoggerFn =
    unsafe extern "C" fn(*mut c_void, *const c_char, Fmi2Status, *const c_char, *const c_char, ...);

/// fmi2CallbackFunctions.
#[repr(C)]
pub struct CallbackFunctions {
    logger: Option<LoggerFn>,
    allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, Fmi2Status)>,
    component_environment: *mut c_void,
}

const MAGIC: u64 = 0x526f_746f_7242_6c64; // "RotorBld"

/// What the host's fmi2Component points to.
struct Component {
    magic: u64,
    instance: Instance,
    /// Keeps fmi2GetString results alive until the next call.
    strings: Vec<CString>,
}

/// The host's logger and environment, copied at instantiation.
struct HostLogger {
    logger: LoggerFn,
    env: *mut c_void,
    name: CString,
}

// SAFETY: the FMI standard lets the instance be used from the thread the host chooses; the
// environment pointer is the host's and is only handed back to its own logger.
unsafe impl Send for HostLogger {}

/// `text` as a C string for the host's logger, every interior NUL (which would cut the
/// message there) shown as a space: built from bytes that hold no NUL, so it cannot fail.
fn c_text(text: &str) -> CString {
    let bytes: Vec<u8> = text
        .bytes()
        .map(|b| if b == 0 { b' ' } else { b })
        .collect();
    CString::new(bytes).expect("no NUL byte is left")
}

impl HostLogger {
    fn log(&self, status: Status, category: &str, message: &str) {
        // The message is a printf format: escape '%'; '#' starts a variable reference
        // (#r45#) that a logger may rewrite, and "##" stands for '#' (FMI 2.0 section
        // 2.1.5); drop interior NULs.
        let text = message
            .replace('%', "%%")
            .replace('#', "##")
            .replace('\0', " ");
        let (msg, cat) = (c_text(&text), c_text(category));
        // SAFETY: a non-null function pointer from the host; all strings are NUL-terminated
        // and live across the call; no variadic arguments (the format has no conversions).
        unsafe {
            (self.logger)(
                self.env,
                self.name.as_ptr(),
                status as Fmi2Status,
                cat.as_ptr(),
                msg.as_ptr(),
            )
        };
    }
}

fn status(s: Status) -> Fmi2Status {
    s as Fmi2Status
}

/// Run `f` on the instance behind `c`; null or foreign pointers and panics become fmi2Error.
fn with<R>(c: Fmi2Component, on_error: R, f: impl FnOnce(&mut Component) -> R) -> R {
    if c.is_null() {
        return on_error;
    }
    // SAFETY: a non-null fmi2Component is one we returned from fmi2Instantiate (checked by
    // the magic number below; a freed or foreign pointer is the host's error, and the magic
    // check catches the common cases).
    let comp = unsafe { &mut *(c as *mut Component) };
    if comp.magic != MAGIC {
        return on_error;
    }
    match catch_unwind(AssertUnwindSafe(|| f(&mut *comp))) {
        Ok(r) => r,
        Err(_) => {
            comp.instance
                .fail("internal error (panic) caught at the FMI boundary; instance in error state");
            on_error
        }
    }
}

/// A slice from a host array; None (and an error) for a null pointer with a positive length.
///
/// SAFETY: `ptr` must point to `n` valid elements when non-null (the host's contract).
unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: the caller's contract.
        Some(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// Mutable counterpart of [`slice`].
unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: the caller's contract.
        Some(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

/// SAFETY: `p` is null or a NUL-terminated string.
unsafe fn str_arg<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the caller's contract.
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

#[unsafe(no_mangle)]
extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2Instantiate(
    instance_name: *const c_char,
    fmu_type: c_int,
    guid: *const c_char,
    resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let result = catch_unwind(|| {
        // SAFETY: the host passes a valid callbacks struct or NULL; we copy what we need.
        let callbacks = unsafe { functions.as_ref() };
        // SAFETY: NUL-terminated strings or NULL, valid during this call.
        let name = unsafe { str_arg(instance_name) };
        let host = callbacks.and_then(|cb| {
            cb.logger.map(|logger| HostLogger {
                logger,
                env: cb.component_environment,
                name: c_text(name.unwrap_or("RotorBlade")),
            })
        });
        let fail = |msg: &str| {
            if let Some(h) = &host {
                h.log(Status::Error, "logStatusError", msg);
            }
            std::ptr::null_mut::<c_void>()
        };
        // The name lives on in the host logger (it prefixes every message).
        if name.is_none() {
            return fail("fmi2Instantiate: instanceName is NULL or not UTF-8");
        }
        if callbacks.is_none() {
            return std::ptr::null_mut();
        }
        let kind = match fmu_type {
            0 => Kind::ModelExchange,
            1 => Kind::CoSimulation,
            _ => {
                return fail(&format!(
                    "fmi2Instantiate: fmuType = {fmu_type}: must be fmi2ModelExchange (0) or fmi2CoSimulation (1)"
                ));
            }
        };
        // SAFETY: as above.
        let guid = unsafe { str_arg(guid) };
        if guid != Some(description::guid()) {
            return fail(&format!(
                "fmi2Instantiate: GUID {:?} does not match this FMU's {}",
                guid.unwrap_or("(NULL)"),
                description::guid()
            ));
        }
        // SAFETY: as above.
        let resources = unsafe { str_arg(resource_location) };
        let logger: Logger = match host {
            Some(h) => Box::new(move |s, c, m| h.log(s, c, m)),
            None => Box::new(|_, _, _| {}),
        };
        let mut instance = Instance::new(kind, logger, logging_on != 0);
        match resources.filter(|r| !r.is_empty()).map(resource_dir) {
            Some(Some(dir)) => instance.set_resource_dir(Some(dir)),
            Some(None) => instance.log(
                Status::Warning,
                "logStatusWarning",
                &format!(
                    "fmi2Instantiate: resource location \"{}\" is not a file: URI of this machine; ignored (relative blade.properties and aero.airfoil_table names are then read from the working directory)",
                    resources.unwrap_or_default()
                ),
            ),
            None => {}
        }
        let comp = Box::new(Component {
            magic: MAGIC,
            instance,
            strings: Vec::new(),
        });
        Box::into_raw(comp) as Fmi2Component
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// The folder of a `file:` URI (`file:///abs/path`, `file:/abs/path`, `file://localhost/…`),
/// percent-decoded (RFC 8089); `None` for any other scheme. The scheme and the host are
/// case-insensitive (RFC 3986 §3.1 and §3.2.2): `FILE:///…` and `File://LOCALHOST/…` are the
/// same URI as `file:///…`.
fn resource_dir(uri: &str) -> Option<std::path::PathBuf> {
    let scheme = uri.get(..5)?;
    if !scheme.eq_ignore_ascii_case("file:") {
        return None;
    }
    let rest = &uri[5..];
    let path = if let Some(r) = rest.strip_prefix("//") {
        // An authority: empty or localhost.
        let slash = r.find('/')?;
        let host = &r[..slash];
        if host.is_empty() || host.eq_ignore_ascii_case("localhost") {
            &r[slash..]
        } else {
            return None;
        }
    } else {
        rest
    };
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        if bytes[i] == b'%'
            && i + 2 < bytes.len()
            && let (Some(h), Some(l)) = (hex(bytes[i + 1]), hex(bytes[i + 2]))
        {
            out.push((h * 16 + l) as u8);
            i += 3;
            continue;
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8(out).ok().map(std::path::PathBuf::from)
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    let ok = with(c, false, |comp| {
        comp.magic = 0;
        true
    });
    if ok {
        // SAFETY: `c` came from Box::into_raw in fmi2Instantiate and is freed once (the magic
        // was cleared above, so a second free is ignored).
        drop(unsafe { Box::from_raw(c as *mut Component) });
    }
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const *const c_char,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: the host's array of n strings.
        let Some(cats) = (unsafe { slice(categories, n) }) else {
            return status(
                comp.instance
                    .error("fmi2SetDebugLogging: categories is NULL"),
            );
        };
        let mut names = Vec::with_capacity(n);
        for &p in cats {
            // SAFETY: NUL-terminated strings.
            match unsafe { str_arg(p) } {
                Some(s) => names.push(s),
                None => {
                    return status(
                        comp.instance
                            .error("fmi2SetDebugLogging: a category is NULL"),
                    );
                }
            }
        }
        status(comp.instance.set_debug_logging(logging_on != 0, &names))
    })
}

#[unsafe(no_mangle)]
extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        let stop = (stop_time_defined != 0).then_some(stop_time);
        status(comp.instance.setup_experiment(start_time, stop))
    })
}

#[unsafe(no_mangle)]
extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        status(comp.instance.enter_initialization_mode())
    })
}

#[unsafe(no_mangle)]
extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        status(comp.instance.exit_initialization_mode())
    })
}

#[unsafe(no_mangle)]
extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        status(comp.instance.terminate())
    })
}

#[unsafe(no_mangle)]
extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        status(comp.instance.reset())
    })
}

macro_rules! null_error {
    ($comp:expr, $f:literal) => {
        return status(
            $comp
                .instance
                .error(concat!($f, ": NULL array with a positive length")),
        )
    };
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2Vr,
    n: usize,
    value: *mut f64,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: host arrays of n elements.
        let (Some(vr), Some(value)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) })
        else {
            null_error!(comp, "fmi2GetReal")
        };
        status(comp.instance.get_real(vr, value))
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2Vr,
    n: usize,
    value: *mut c_int,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: host arrays of n elements.
        let (Some(vr), Some(value)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) })
        else {
            null_error!(comp, "fmi2GetInteger")
        };
        status(comp.instance.get_integer(vr, value))
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2Vr,
    n: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: host arrays of n elements.
        let (Some(vr), Some(value)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) })
        else {
            null_error!(comp, "fmi2GetBoolean")
        };
        let mut b = vec![false; n];
        let s = comp.instance.get_boolean(vr, &mut b);
        if s == Status::Ok {
            for (out, v) in value.iter_mut().zip(b) {
                *out = v as Fmi2Boolean;
            }
        }
        status(s)
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2Vr,
    n: usize,
    value: *mut *const c_char,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: host arrays of n elements.
        let (Some(vr), Some(value)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) })
        else {
            null_error!(comp, "fmi2GetString")
        };
        match comp.instance.get_string(vr) {
            Ok(strings) => {
                comp.strings = strings;
                for (out, s) in value.iter_mut().zip(&comp.strings) {
                    *out = s.as_ptr();
                }
                status(Status::Ok)
            }
            Err(s) => status(s),
        }
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2Vr,
    n: usize,
    value: *const f64,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: host arrays of n elements.
        let (Some(vr), Some(value)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
            null_error!(comp, "fmi2SetReal")
        };
        status(comp.instance.set_real(vr, value))
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2Vr,
    n: usize,
    value: *const c_int,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: host arrays of n elements.
        let (Some(vr), Some(value)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
            null_error!(comp, "fmi2SetInteger")
        };
        status(comp.instance.set_integer(vr, value))
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2Vr,
    n: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: host arrays of n elements.
        let (Some(vr), Some(value)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
            null_error!(comp, "fmi2SetBoolean")
        };
        let b: Vec<bool> = value.iter().map(|&v| v != 0).collect();
        status(comp.instance.set_boolean(vr, &b))
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2Vr,
    n: usize,
    value: *const *const c_char,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: host arrays of n elements.
        let (Some(vr), Some(value)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
            null_error!(comp, "fmi2SetString")
        };
        let mut strings = Vec::with_capacity(n);
        for &p in value {
            // SAFETY: NUL-terminated strings.
            match unsafe { str_arg(p) } {
                Some(s) => strings.push(s),
                None => {
                    return status(
                        comp.instance
                            .error("fmi2SetString: a value is NULL or not UTF-8"),
                    );
                }
            }
        }
        status(comp.instance.set_string(vr, &strings))
    })
}

#[unsafe(no_mangle)]
extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current: f64,
    step: f64,
    _no_set_prior: Fmi2Boolean,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        status(comp.instance.do_step(current, step))
    })
}

#[unsafe(no_mangle)]
extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        status(
            comp.instance
                .error("fmi2CancelStep: no step is pending (fmi2DoStep is synchronous)"),
        )
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2GetStatus(c: Fmi2Component, kind: c_int, value: *mut c_int) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        if value.is_null() {
            return status(comp.instance.error("fmi2GetStatus: value is NULL"));
        }
        status(comp.instance.error(&format!(
            "fmi2GetStatus: status kind {kind} has no fmi2Status value here (no asynchronous steps)"
        )))
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut f64,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        if value.is_null() {
            return status(comp.instance.error("fmi2GetRealStatus: value is NULL"));
        }
        if kind != 2 {
            return status(comp.instance.error(&format!(
                "fmi2GetRealStatus: status kind {kind} is not fmi2LastSuccessfulTime (2)"
            )));
        }
        match comp.instance.last_successful_time() {
            Ok(t) => {
                // SAFETY: checked non-null; the host's out parameter.
                unsafe { *value = t };
                status(Status::Ok)
            }
            Err(s) => status(s),
        }
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    kind: c_int,
    _value: *mut c_int,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        status(comp.instance.error(&format!(
            "fmi2GetIntegerStatus: status kind {kind} has no Integer value"
        )))
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        if value.is_null() {
            return status(comp.instance.error("fmi2GetBooleanStatus: value is NULL"));
        }
        if kind != 3 {
            return status(comp.instance.error(&format!(
                "fmi2GetBooleanStatus: status kind {kind} is not fmi2Terminated (3)"
            )));
        }
        match comp.instance.terminated() {
            Ok(t) => {
                // SAFETY: checked non-null; the host's out parameter.
                unsafe { *value = t as Fmi2Boolean };
                status(Status::Ok)
            }
            Err(s) => status(s),
        }
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: c_int,
    _value: *mut *const c_char,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        status(comp.instance.error(&format!(
            "fmi2GetStringStatus: status kind {kind}: no asynchronous step is pending"
        )))
    })
}

// ---- Model Exchange ------------------------------------------------------------------

/// fmi2EventInfo.
#[repr(C)]
pub struct EventInfo {
    new_discrete_states_needed: Fmi2Boolean,
    terminate_simulation: Fmi2Boolean,
    nominals_changed: Fmi2Boolean,
    values_changed: Fmi2Boolean,
    next_event_time_defined: Fmi2Boolean,
    next_event_time: f64,
}

#[unsafe(no_mangle)]
extern "C" fn fmi2SetTime(c: Fmi2Component, time: f64) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        status(comp.instance.set_time(time))
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2SetContinuousStates(
    c: Fmi2Component,
    x: *const f64,
    nx: usize,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: the host's array of nx states.
        let Some(x) = (unsafe { slice(x, nx) }) else {
            null_error!(comp, "fmi2SetContinuousStates")
        };
        status(comp.instance.set_continuous_states(x))
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2GetContinuousStates(
    c: Fmi2Component,
    x: *mut f64,
    nx: usize,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: the host's array of nx states.
        let Some(x) = (unsafe { slice_mut(x, nx) }) else {
            null_error!(comp, "fmi2GetContinuousStates")
        };
        status(comp.instance.get_continuous_states(x))
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2GetDerivatives(c: Fmi2Component, dx: *mut f64, nx: usize) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: the host's array of nx derivatives.
        let Some(dx) = (unsafe { slice_mut(dx, nx) }) else {
            null_error!(comp, "fmi2GetDerivatives")
        };
        status(comp.instance.get_derivatives(dx))
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: Fmi2Component,
    x: *mut f64,
    nx: usize,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: the host's array of nx nominals.
        let Some(x) = (unsafe { slice_mut(x, nx) }) else {
            null_error!(comp, "fmi2GetNominalsOfContinuousStates")
        };
        status(comp.instance.get_nominals(x))
    })
}

#[unsafe(no_mangle)]
extern "C" fn fmi2GetEventIndicators(c: Fmi2Component, _z: *mut f64, ni: usize) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        status(comp.instance.get_event_indicators(ni))
    })
}

#[unsafe(no_mangle)]
extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        status(comp.instance.enter_event_mode())
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2NewDiscreteStates(c: Fmi2Component, info: *mut EventInfo) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        if info.is_null() {
            return status(
                comp.instance
                    .error("fmi2NewDiscreteStates: fmi2EventInfo is NULL"),
            );
        }
        match comp.instance.new_discrete_states() {
            Ok(changed) => {
                // SAFETY: checked non-null; the host's struct.
                unsafe {
                    *info = EventInfo {
                        new_discrete_states_needed: 0,
                        terminate_simulation: 0,
                        nominals_changed: 0,
                        values_changed: changed as Fmi2Boolean,
                        next_event_time_defined: 0,
                        next_event_time: 0.0,
                    }
                };
                status(Status::Ok)
            }
            Err(s) => status(s),
        }
    })
}

#[unsafe(no_mangle)]
extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        status(comp.instance.enter_continuous_time_mode())
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: Fmi2Component,
    _no_set_prior: Fmi2Boolean,
    enter_event_mode: *mut Fmi2Boolean,
    terminate: *mut Fmi2Boolean,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        if enter_event_mode.is_null() || terminate.is_null() {
            return status(
                comp.instance
                    .error("fmi2CompletedIntegratorStep: NULL out parameter"),
            );
        }
        let s = comp.instance.completed_integrator_step();
        if s == Status::Ok {
            // SAFETY: checked non-null out parameters.
            unsafe {
                *enter_event_mode = 0;
                *terminate = 0;
            }
        }
        status(s)
    })
}

const STATE_MAGIC: u64 = 0x5242_5374_6174_6531; // "RBState1"

/// What an fmi2FMUstate points to.
struct StateBox {
    magic: u64,
    snapshot: Snapshot,
    /// Serialized form, made on first request.
    bytes: Option<Vec<u8>>,
}

/// SAFETY: `s` is NULL or an fmi2FMUstate from this library (checked by the magic number).
unsafe fn state_ref<'a>(s: *mut c_void) -> Option<&'a mut StateBox> {
    if s.is_null() {
        return None;
    }
    // SAFETY: the caller's contract; the magic check rejects foreign pointers in practice.
    let b = unsafe { &mut *(s as *mut StateBox) };
    (b.magic == STATE_MAGIC).then_some(b)
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut *mut c_void) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        if state.is_null() {
            return status(comp.instance.error("fmi2GetFMUstate: FMUstate is NULL"));
        }
        let snapshot = match comp.instance.snapshot() {
            Ok(s) => s,
            Err(s) => return status(s),
        };
        // SAFETY: checked non-null; the host's out parameter, NULL or a state of ours.
        let existing = unsafe { state_ref(*state) };
        match existing {
            Some(b) => {
                b.snapshot = snapshot;
                b.bytes = None;
            }
            None => {
                let b = Box::new(StateBox {
                    magic: STATE_MAGIC,
                    snapshot,
                    bytes: None,
                });
                // SAFETY: as above.
                unsafe { *state = Box::into_raw(b) as *mut c_void };
            }
        }
        status(Status::Ok)
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: *mut c_void) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: NULL or a state of ours.
        match unsafe { state_ref(state) } {
            Some(b) => status(comp.instance.restore(&b.snapshot)),
            None => status(
                comp.instance
                    .error("fmi2SetFMUstate: not an FMU state of this FMU"),
            ),
        }
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2FreeFMUstate(c: Fmi2Component, state: *mut *mut c_void) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        if state.is_null() {
            return status(comp.instance.error("fmi2FreeFMUstate: FMUstate is NULL"));
        }
        // SAFETY: checked non-null; the host's pointer to its state handle.
        let handle = unsafe { *state };
        if handle.is_null() {
            return status(Status::Ok);
        }
        // SAFETY: NULL or a state of ours.
        match unsafe { state_ref(handle) } {
            Some(b) => {
                b.magic = 0;
                // SAFETY: a Box we made in fmi2GetFMUstate/fmi2DeSerializeFMUstate, freed once.
                drop(unsafe { Box::from_raw(handle as *mut StateBox) });
                // SAFETY: as above.
                unsafe { *state = std::ptr::null_mut() };
                status(Status::Ok)
            }
            None => status(
                comp.instance
                    .error("fmi2FreeFMUstate: not an FMU state of this FMU"),
            ),
        }
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: *mut c_void,
    size: *mut usize,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        if size.is_null() {
            return status(
                comp.instance
                    .error("fmi2SerializedFMUstateSize: size is NULL"),
            );
        }
        // SAFETY: NULL or a state of ours.
        let Some(b) = (unsafe { state_ref(state) }) else {
            return status(
                comp.instance
                    .error("fmi2SerializedFMUstateSize: not an FMU state of this FMU"),
            );
        };
        let n = b.bytes.get_or_insert_with(|| b.snapshot.serialize()).len();
        // SAFETY: checked non-null out parameter.
        unsafe { *size = n };
        status(Status::Ok)
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: *mut c_void,
    buffer: *mut c_char,
    size: usize,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: NULL or a state of ours.
        let Some(b) = (unsafe { state_ref(state) }) else {
            return status(
                comp.instance
                    .error("fmi2SerializeFMUstate: not an FMU state of this FMU"),
            );
        };
        let bytes = b.bytes.get_or_insert_with(|| b.snapshot.serialize());
        if buffer.is_null() || size < bytes.len() {
            return status(comp.instance.error(&format!(
                "fmi2SerializeFMUstate: buffer of {size} bytes (or NULL) for a state of {}",
                bytes.len()
            )));
        }
        // SAFETY: the host's buffer of at least `size` ≥ len bytes, checked non-null.
        unsafe { std::ptr::copy_nonoverlapping(bytes.as_ptr(), buffer as *mut u8, bytes.len()) };
        status(Status::Ok)
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    buffer: *const c_char,
    size: usize,
    state: *mut *mut c_void,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        if state.is_null() {
            return status(
                comp.instance
                    .error("fmi2DeSerializeFMUstate: FMUstate is NULL"),
            );
        }
        // SAFETY: the host's buffer of `size` bytes.
        let Some(bytes) = (unsafe { slice(buffer as *const u8, size) }) else {
            return status(
                comp.instance
                    .error("fmi2DeSerializeFMUstate: buffer is NULL"),
            );
        };
        match Snapshot::deserialize(bytes, comp.instance.resource_dir()) {
            Ok(snapshot) => {
                let b = Box::new(StateBox {
                    magic: STATE_MAGIC,
                    snapshot,
                    bytes: None,
                });
                // SAFETY: checked non-null out parameter.
                unsafe { *state = Box::into_raw(b) as *mut c_void };
                status(Status::Ok)
            }
            Err(e) => status(
                comp.instance
                    .error(&format!("fmi2DeSerializeFMUstate: {e}")),
            ),
        }
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    v_unknown: *const Fmi2Vr,
    n_unknown: usize,
    v_known: *const Fmi2Vr,
    n_known: usize,
    dv_known: *const f64,
    dv_unknown: *mut f64,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: host arrays of the given lengths.
        let (Some(u), Some(k), Some(seed), Some(out)) = (
            unsafe { slice(v_unknown, n_unknown) },
            unsafe { slice(v_known, n_known) },
            unsafe { slice(dv_known, n_known) },
            unsafe { slice_mut(dv_unknown, n_unknown) },
        ) else {
            null_error!(comp, "fmi2GetDirectionalDerivative")
        };
        status(comp.instance.get_directional_derivative(u, k, seed, out))
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    vr: *const Fmi2Vr,
    n: usize,
    order: *const c_int,
    value: *const f64,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: host arrays of n elements.
        let (Some(vr), Some(order), Some(value)) = (
            unsafe { slice(vr, n) },
            unsafe { slice(order, n) },
            unsafe { slice(value, n) },
        ) else {
            null_error!(comp, "fmi2SetRealInputDerivatives")
        };
        status(comp.instance.set_real_input_derivatives(vr, order, value))
    })
}

#[unsafe(no_mangle)]
unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    vr: *const Fmi2Vr,
    n: usize,
    order: *const c_int,
    value: *mut f64,
) -> Fmi2Status {
    with(c, status(Status::Error), |comp| {
        // SAFETY: host arrays of n elements.
        let (Some(vr), Some(order), Some(value)) = (
            unsafe { slice(vr, n) },
            unsafe { slice(order, n) },
            unsafe { slice_mut(value, n) },
        ) else {
            null_error!(comp, "fmi2GetRealOutputDerivatives")
        };
        status(comp.instance.get_real_output_derivatives(vr, order, value))
    })
}

/// Run when the library is unloaded (dlclose) or the process exits: give back the variable
/// table, the one heap block a Rust static holds (statics are never dropped), so that a host
/// loading and unloading the FMU a thousand times does not keep a thousand tables.
/// No code of the library runs after it.
extern "C" fn release_at_unload() {
    if let Some(table) = crate::model::variables::table_allocation() {
        // SAFETY: the table was leaked from a Box in `variables()` and is freed exactly once
        // here, as the last act of the library: nothing reads it afterwards.
        drop(unsafe { Box::from_raw(table) });
    }
}

#[used]
#[unsafe(link_section = ".fini_array")]
static RELEASE_AT_UNLOAD: extern "C" fn() = release_at_unload;
