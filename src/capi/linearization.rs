//! The C API's linear rotor model (`rb_instance_new_at`, `rb_instance_linearize`,
//! `rb_linearization_*`): an instance initialized at given inputs (the flight condition a
//! trim is solved at) and its linearization in multiblade coordinates
//! ([`crate::model::linearize`]).

use super::instance::{input_named, instance_ref};
use super::*;
use crate::model::linearize::Linearization;

/// Opaque linear model of `rb_instance_linearize`: A, B, C, D and the names of the states,
/// inputs and outputs; free it with `rb_linearization_free`. Immutable.
pub struct RbLinearization {
    lin: Linearization,
    names: [Vec<CString>; 3],
}

/// `rb_linearization_name`'s `kind` of a state.
pub const RB_LINEAR_STATE: i32 = 0;
/// `rb_linearization_name`'s `kind` of an input.
pub const RB_LINEAR_INPUT: i32 = 1;
/// `rb_linearization_name`'s `kind` of an output.
pub const RB_LINEAR_OUTPUT: i32 = 2;

/// Create a time-domain instance of the configuration at `start_time` (s) with the inputs
/// `names[i]` = `values[i]` (FMI names, e.g. "hub.velocity[1]"; the others at their
/// defaults) at initialization — what `trim.mode` trims at. `n` may be 0 (then `names` and
/// `values` may be NULL): as `rb_instance_new`. An unknown name, a name given twice or a
/// value out of its input's range is `RB_STATUS_INVALID_ARGUMENT`. On failure `*out` is
/// NULL and `rb_last_error` names the variable and value.
///
/// # Safety
/// `cfg` from `rb_config_new`; `names` and `values` readable arrays of `n` (NUL-terminated
/// strings; doubles); `out` a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rb_instance_new_at(
    cfg: *const RbConfig,
    start_time: f64,
    names: *const *const c_char,
    values: *const f64,
    n: usize,
    out: *mut *mut RbInstance,
) -> RbStatus {
    // SAFETY: the caller's contract.
    unsafe {
        new_object(out, || {
            let cfg = config(cfg)?;
            if n > 0 && (names.is_null() || values.is_null()) {
                return Err(fail(RbStatus::InvalidArgument, "names or values is NULL"));
            }
            let mut inputs = Inputs::default();
            // Where each input was given (a second value would silently replace the first).
            let mut given = [None; crate::model::N_INPUTS];
            for i in 0..n {
                // The caller's arrays of n.
                let (p, v) = (*names.add(i), *values.add(i));
                let name = text(p, &format!("names[{i}]"))?;
                let k = input_named(name)?;
                if let Some(first) = given[k.index()].replace(i) {
                    return Err(fail(
                        RbStatus::InvalidArgument,
                        format!(
                            "names[{i}] = \"{name}\" repeats names[{first}]: give each input once"
                        ),
                    ));
                }
                inputs[k] = v;
            }
            // Finite and within range, as rb_instance_set_input has them (the input named).
            inputs
                .check()
                .map_err(|e| fail(RbStatus::InvalidArgument, e))?;
            RbInstance::at(cfg.params.clone(), inputs, start_time)
        })
    }
}

/// The instance's linear model in multiblade coordinates at its current state
/// (`samples` = 1) or averaged over `samples` (1…360) azimuths of the next revolution along
/// its own response (the instance does not move); docs/model.md §9. A `samples` out of
/// 1…360, or above 1 on a rotor at rest, is `RB_STATUS_INVALID_ARGUMENT`. Free `*out` with
/// `rb_linearization_free`.
///
/// # Safety
/// `inst` from `rb_instance_new`; `out` a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rb_instance_linearize(
    inst: *const RbInstance,
    samples: u32,
    out: *mut *mut RbLinearization,
) -> RbStatus {
    // SAFETY: the caller's contract.
    unsafe {
        new_object(out, || {
            let inst = instance_ref(inst)?;
            let samples = samples as usize;
            inst.model()
                .check_samples(samples)
                .map_err(|e| fail(RbStatus::InvalidArgument, e.0))?;
            let lin = inst
                .model()
                .linearize(samples)
                .map_err(|e| fail(RbStatus::ModelError, e.0))?;
            let c = |v: &[String]| -> Vec<CString> {
                v.iter()
                    // The variable table's names: ASCII, no NUL.
                    .map(|s| CString::new(s.as_str()).expect("a variable name holds no NUL"))
                    .collect()
            };
            let names = [c(&lin.states), c(&lin.inputs), c(&lin.outputs)];
            Ok(RbLinearization { lin, names })
        })
    }
}

/// The numbers of states, inputs and outputs, into the non-NULL pointers.
///
/// # Safety
/// `lin` from `rb_instance_linearize`; each pointer NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rb_linearization_dims(
    lin: *const RbLinearization,
    n_states: *mut usize,
    n_inputs: *mut usize,
    n_outputs: *mut usize,
) -> RbStatus {
    guarded(|| {
        // SAFETY: the caller's contract.
        let Some(l) = (unsafe { lin.as_ref() }) else {
            return fail(RbStatus::InvalidArgument, "linearization is NULL");
        };
        for (p, v) in [
            (n_states, l.names[0].len()),
            (n_inputs, l.names[1].len()),
            (n_outputs, l.names[2].len()),
        ] {
            if !p.is_null() {
                // SAFETY: non-null, the caller's writable size_t.
                unsafe { *p = v };
            }
        }
        RbStatus::Ok
    })
}

/// Matrix `which` ('A', 'B', 'C' or 'D') in row-major order into `out` of `len` doubles
/// (A: states × states, B: states × inputs, C: outputs × states, D: outputs × inputs); a
/// `len` other than the matrix's size is refused.
///
/// # Safety
/// `lin` from `rb_instance_linearize`; `out` writable for `len` doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rb_linearization_matrix(
    lin: *const RbLinearization,
    which: c_char,
    out: *mut f64,
    len: usize,
) -> RbStatus {
    guarded(|| {
        // SAFETY: the caller's contract.
        let Some(l) = (unsafe { lin.as_ref() }) else {
            return fail(RbStatus::InvalidArgument, "linearization is NULL");
        };
        let m = match which as u8 {
            b'A' => &l.lin.a,
            b'B' => &l.lin.b,
            b'C' => &l.lin.c,
            b'D' => &l.lin.d,
            w => {
                return fail(
                    RbStatus::InvalidArgument,
                    format!("which = {w}: must be 'A', 'B', 'C' or 'D'"),
                );
            }
        };
        if len != m.len() {
            return fail(
                RbStatus::InvalidArgument,
                format!(
                    "len = {len}: matrix {} is {} x {} = {}",
                    which as u8 as char,
                    m.nrows(),
                    m.ncols(),
                    m.len()
                ),
            );
        }
        if out.is_null() {
            return fail(RbStatus::InvalidArgument, "out is NULL");
        }
        // SAFETY: non-null, writable for len = rows × cols doubles (the caller's contract).
        let dst = unsafe { std::slice::from_raw_parts_mut(out, len) };
        for r in 0..m.nrows() {
            for c in 0..m.ncols() {
                dst[r * m.ncols() + c] = m[(r, c)];
            }
        }
        RbStatus::Ok
    })
}

/// The name of state, input or output `i` (`kind` `RB_LINEAR_STATE`, `_INPUT`, `_OUTPUT`):
/// e.g. "q[1].cos1", "rotor.collective", "hub.moment[2]"; NULL out of range. Valid while
/// `lin` is.
///
/// # Safety
/// `lin` NULL or from `rb_instance_linearize`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rb_linearization_name(
    lin: *const RbLinearization,
    kind: i32,
    i: usize,
) -> *const c_char {
    // SAFETY: the caller's contract.
    let Some(l) = (unsafe { lin.as_ref() }) else {
        return std::ptr::null();
    };
    usize::try_from(kind)
        .ok()
        .and_then(|k| l.names.get(k))
        .and_then(|v| v.get(i))
        .map_or(std::ptr::null(), |s| s.as_ptr())
}

/// Free a linear model (NULL is ignored).
///
/// # Safety
/// `lin` NULL or from `rb_instance_linearize`, freed once.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rb_linearization_free(lin: *mut RbLinearization) {
    if !lin.is_null() {
        // SAFETY: the caller's contract.
        drop(unsafe { Box::from_raw(lin) });
    }
}
