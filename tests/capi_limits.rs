//! The C API's limits, called as a C host would: the model's clock (|t| ≤ 1e12 s, as the FMU
//! has it), argument checks that are `RB_STATUS_INVALID_ARGUMENT` naming the argument, its
//! value in short form and its range, every Real variable read by name, and, after each
//! refusal, an instance or configuration that still works.

use rotorblade::capi::*;
use std::ffi::{CStr, CString};

fn last_error() -> String {
    // SAFETY: rb_last_error returns a NUL-terminated thread-local string.
    unsafe { CStr::from_ptr(rb_last_error()) }
        .to_string_lossy()
        .into_owned()
}

/// The last error contains every fragment and no run of more than 17 digits (a real value in
/// short form, `1e15`, never `1000000000000000`; a time with the 17 significant digits that
/// tell it from the clock's limit, `1.000000000000001e12`; a 32-bit integer whole).
fn assert_error(fragments: &[&str]) {
    let e = last_error();
    for f in fragments {
        assert!(e.contains(f), "{f:?} not in {e:?}");
    }
    let longest = e
        .split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0);
    assert!(longest <= 17, "a long number in {e:?}");
}

fn set_real(cfg: *mut RbConfig, name: &str, value: f64) {
    let n = CString::new(name).unwrap();
    // SAFETY: cfg from rb_config_new, n NUL-terminated.
    let st = unsafe { rb_config_set_real(cfg, n.as_ptr(), value) };
    assert_eq!(st, RbStatus::Ok, "{name}: {}", last_error());
}

fn set_integer(cfg: *mut RbConfig, name: &str, value: i32) {
    let n = CString::new(name).unwrap();
    // SAFETY: cfg from rb_config_new, n NUL-terminated.
    let st = unsafe { rb_config_set_integer(cfg, n.as_ptr(), value) };
    assert_eq!(st, RbStatus::Ok, "{name}: {}", last_error());
}

fn new_instance(cfg: *const RbConfig, start: f64) -> *mut RbInstance {
    let mut inst = std::ptr::null_mut();
    // SAFETY: cfg from rb_config_new; inst writable.
    let st = unsafe { rb_instance_new(cfg, start, &mut inst) };
    assert_eq!(st, RbStatus::Ok, "{}", last_error());
    inst
}

fn outputs(inst: *const RbInstance) -> RbOutputs {
    let mut o = RbOutputs::default();
    // SAFETY: inst from rb_instance_new; o writable.
    let st = unsafe { rb_instance_outputs(inst, &mut o) };
    assert_eq!(st, RbStatus::Ok, "{}", last_error());
    o
}

fn output(inst: *const RbInstance, name: &str) -> (RbStatus, f64) {
    let n = CString::new(name).unwrap();
    let mut v = f64::NAN;
    // SAFETY: inst from rb_instance_new; n NUL-terminated; v writable.
    let st = unsafe { rb_instance_output(inst, n.as_ptr(), &mut v) };
    (st, v)
}

/// The bits of a step's outputs, to compare two instances exactly.
fn bits(o: &RbOutputs) -> [u64; 4] {
    [o.tip_w, o.tip_w_dot, o.tip_theta, o.root_shear].map(f64::to_bits)
}

/// A step past the clock (1e15 s gave tip.w = −3e7 m with OK, 1e20 s NaN outputs with OK) or
/// below its resolution is refused by name and value; nothing moves, so the next good step
/// gives the bits of an instance that never saw the bad ones.
#[test]
fn a_step_past_the_clock_is_refused_and_the_instance_stays_usable() {
    let cfg = rb_config_new();
    let inst = new_instance(cfg, 0.0);
    let fresh = new_instance(cfg, 0.0);
    // SAFETY: instances from rb_instance_new.
    unsafe {
        for (h, shown) in [
            (1e15, "h = 1e15"),
            (1e20, "h = 1e20"),
            (1.5e12, "h = 1.5e12"),
        ] {
            assert_eq!(
                rb_instance_step(inst, h),
                RbStatus::InvalidArgument,
                "{h:e}"
            );
            assert_error(&[shown, "1e12 s"]);
            assert_eq!(rb_instance_time(inst), 0.0);
        }
        assert_eq!(rb_instance_step(inst, -1.0), RbStatus::InvalidArgument);
        assert_error(&["h = -1", "positive"]);
        assert_eq!(rb_instance_step(inst, f64::NAN), RbStatus::InvalidArgument);
        assert_error(&["h = NaN", "not finite"]);
        assert_eq!(
            rb_instance_step(inst, 1e-3),
            RbStatus::Ok,
            "{}",
            last_error()
        );
        assert_eq!(rb_instance_step(fresh, 1e-3), RbStatus::Ok);
        assert_eq!(bits(&outputs(inst)), bits(&outputs(fresh)));
        rb_instance_free(inst);
        rb_instance_free(fresh);
    }
    // At the clock's end: a step up to 1e12 s is taken, one past it refused; near it a step
    // below the clock's resolution (one ulp of 1e11 is 1.5e-5 s) would not move the time.
    let late = new_instance(cfg, 1e12 - 1.0);
    let mid = new_instance(cfg, 1e11);
    // SAFETY: instances from rb_instance_new.
    unsafe {
        assert_eq!(
            rb_instance_step(late, 1.0),
            RbStatus::Ok,
            "{}",
            last_error()
        );
        assert_eq!(rb_instance_step(late, 1e-3), RbStatus::InvalidArgument);
        assert_error(&["h = 0.001", "1e12 s"]);
        assert_eq!(rb_instance_step(mid, 1e-6), RbStatus::InvalidArgument);
        assert_error(&["h = 1e-6", "resolution at t = 1e11 s"]);
        assert_eq!(rb_instance_time(mid), 1e11);
        assert_eq!(
            rb_instance_step(mid, 1e-3),
            RbStatus::Ok,
            "{}",
            last_error()
        );
        let o = outputs(mid);
        assert!(o.tip_w.is_finite() && o.tip_w.abs() < 1.0, "{o:?}");
        rb_instance_free(late);
        rb_instance_free(mid);
        rb_config_free(cfg);
    }
}

/// A start time past the clock (1e300 was accepted) is the argument's error, for both
/// constructors; the configuration stays usable.
#[test]
fn a_start_time_past_the_clock_is_refused() {
    let cfg = rb_config_new();
    let mut inst = std::ptr::null_mut();
    // SAFETY: cfg from rb_config_new; inst writable; n = 0 reads no arrays.
    unsafe {
        for (t, shown) in [
            (1e300, "start_time = 1e300"),
            (-2e12, "start_time = -2e12"),
            (f64::INFINITY, "start_time = inf"),
        ] {
            assert_eq!(
                rb_instance_new(cfg, t, &mut inst),
                RbStatus::InvalidArgument
            );
            assert_error(&[shown]);
            assert!(inst.is_null());
            let (names, values) = (std::ptr::null(), std::ptr::null());
            assert_eq!(
                rb_instance_new_at(cfg, t, names, values, 0, &mut inst),
                RbStatus::InvalidArgument
            );
            assert_error(&[shown]);
            assert!(inst.is_null());
        }
        assert_error(&["not finite"]);
        assert_eq!(
            rb_instance_new(cfg, 1e300, &mut inst),
            RbStatus::InvalidArgument
        );
        assert_error(&["1e12 s"]);
        let inst = new_instance(cfg, -1e12);
        assert_eq!(rb_instance_time(inst), -1e12);
        assert_eq!(rb_instance_step(inst, 1e-3), RbStatus::Ok);
        rb_instance_free(inst);
        rb_config_free(cfg);
    }
}

/// `rb_section_outline` takes an int: 3, 7, −1 (undefined behaviour as a C enum, and OK before)
/// are refused by name; the three contours are closed curves of the chord, the mid and inner
/// ones inside the outer.
#[test]
fn a_contour_out_of_range_is_refused() {
    let cfg = rb_config_new();
    let mut n = 0usize;
    // SAFETY: cfg from rb_config_new; n writable; xy NULL with capacity 0.
    unsafe {
        for c in [3, 7, -1, i32::MIN, i32::MAX] {
            let st = rb_section_outline(cfg, c, std::ptr::null_mut(), 0, &mut n);
            assert_eq!(st, RbStatus::InvalidArgument, "{c}");
            assert_error(&[&format!("contour = {c}"), "RB_CONTOUR_INNER (2)"]);
        }
    }
    let chord = 0.27; // blade.chord of docs/INTERFACE.md's default blade
    set_real(cfg, "blade.chord", chord);
    let mut extent = Vec::new();
    for c in [RB_CONTOUR_OUTER, RB_CONTOUR_MID, RB_CONTOUR_INNER] {
        // SAFETY: as above, then xy writable for 2n doubles.
        unsafe {
            let st = rb_section_outline(cfg, c, std::ptr::null_mut(), 0, &mut n);
            assert_eq!(st, RbStatus::Ok, "{}", last_error());
            let mut xy = vec![f64::NAN; 2 * n];
            let st = rb_section_outline(cfg, c, xy.as_mut_ptr(), n, &mut n);
            assert_eq!(st, RbStatus::Ok, "{}", last_error());
            let xs = xy.iter().step_by(2);
            let (lo, hi) = xs.fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
            let ys = xy.iter().skip(1).step_by(2);
            let thick = ys.fold(0.0f64, |a, &y| a.max(y.abs()));
            extent.push((lo, hi, thick));
        }
    }
    let (lo, hi, _) = extent[0];
    assert!(
        lo.abs() < 1e-3 * chord && (hi - chord).abs() < 1e-3 * chord,
        "the outer contour spans the chord from the leading edge: {extent:?}"
    );
    assert!(
        extent
            .windows(2)
            .all(|w| w[1].2 < w[0].2 && w[1].0 > w[0].0),
        "each contour lies inside the one before: {extent:?}"
    );
    // SAFETY: from rb_config_new, freed once.
    unsafe { rb_config_free(cfg) };
}

/// The lowest frequency of `kind` of `rb_modal_analysis` (the C API's modal analysis, no
/// instance), Hz.
fn lowest_of_kind(cfg: *const RbConfig, omega: f64, pitch: f64, kind: i32) -> f64 {
    let mut m = std::ptr::null_mut();
    // SAFETY: cfg from rb_config_new; m writable, then from rb_modal_analysis.
    unsafe {
        let st = rb_modal_analysis(cfg, omega, pitch, 12, &mut m);
        assert_eq!(st, RbStatus::Ok, "{}", last_error());
        let f = (0..rb_modes_count(m)).find_map(|i| {
            let mut mode = RbMode::default();
            assert_eq!(rb_modes_get(m, i, &mut mode), RbStatus::Ok);
            (mode.kind == kind).then_some(mode.frequency)
        });
        rb_modes_free(m);
        f.expect("a mode of the kind among the lowest 12")
    }
}

/// Every Real variable of the table reads by name (parameters, calculated parameters,
/// inputs, outputs, states), each against an independent source; the other types are
/// refused, naming their type.
#[test]
fn every_real_variable_reads_by_name() {
    let cfg = rb_config_new();
    set_real(cfg, "blade.length", 5.0);
    let inst = new_instance(cfg, 0.0);
    let v_inf = CString::new("aero.V_inf").unwrap();
    // SAFETY: inst from rb_instance_new; names NUL-terminated.
    unsafe {
        assert_eq!(
            rb_instance_set_input(inst, v_inf.as_ptr(), 3.0),
            RbStatus::Ok
        );
        for _ in 0..10 {
            assert_eq!(rb_instance_step(inst, 1e-3), RbStatus::Ok);
        }
    }
    // What was set, read back.
    assert_eq!(output(inst, "blade.length"), (RbStatus::Ok, 5.0));
    assert_eq!(output(inst, "aero.V_inf"), (RbStatus::Ok, 3.0));
    assert_eq!(output(inst, "rotor.collective"), (RbStatus::Ok, 0.0));
    // Outputs as the struct has them.
    let o = outputs(inst);
    assert_eq!(output(inst, "tip.w"), (RbStatus::Ok, o.tip_w));
    assert_eq!(output(inst, "root.torque"), (RbStatus::Ok, o.root_torque));
    // Calculated parameters against the C API's own section and modal analysis of the same
    // configuration (another path: no instance).
    let mut s = RbSection::default();
    // SAFETY: cfg from rb_config_new; s writable.
    assert_eq!(unsafe { rb_section_properties(cfg, &mut s) }, RbStatus::Ok);
    assert_eq!(output(inst, "section.EI"), (RbStatus::Ok, s.ei));
    let (_, omega) = output(inst, "rotor.omega");
    let (_, pitch) = output(inst, "rotor.pitch_trim");
    for (name, kind) in [
        ("freq.bending[1]", RB_MODE_BENDING),
        ("freq.torsion[1]", RB_MODE_TORSION),
    ] {
        let (st, f) = output(inst, name);
        assert_eq!(st, RbStatus::Ok, "{name}: {}", last_error());
        let expected = lowest_of_kind(cfg, omega, pitch, kind);
        assert!(
            (f - expected).abs() <= 1e-9 * expected,
            "{name} = {f}, modes {expected}"
        );
    }
    // Every Real variable reads, OK; a non-Real one is refused by type.
    let table = rotorblade::model::variables::variables();
    let mut real = 0;
    for v in table {
        let (st, x) = output(inst, &v.name);
        if v.base_type() == rotorblade::model::variables::BaseType::Real {
            assert_eq!(st, RbStatus::Ok, "{}: {}", v.name, last_error());
            real += 1;
            let calculated =
                v.causality == rotorblade::model::variables::Causality::CalculatedParameter;
            assert!(x.is_finite() || calculated, "{} = {x}", v.name);
        } else {
            assert_eq!(st, RbStatus::InvalidArgument, "{}", v.name);
            assert_error(&[&v.name, "not a Real variable"]);
        }
    }
    assert!(real > 300, "{real} Real variables");
    assert_eq!(output(inst, "hub.speed").0, RbStatus::InvalidArgument);
    assert_error(&["\"hub.speed\" is not a variable"]);
    // SAFETY: from rb_instance_new / rb_config_new, freed once.
    unsafe {
        rb_instance_free(inst);
        rb_config_free(cfg);
    }
}

/// `freq.lag[1]` ("is not an output" before) of a real blade, which has a lag field: the
/// lowest lag mode of the C API's modal analysis of the same blade.
#[test]
fn a_calculated_lag_frequency_reads_by_name() {
    let cfg = rb_config_new();
    let (name, path) = (
        CString::new("blade.properties").unwrap(),
        CString::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/data/blades/csv/certtest_blade.csv"
        ))
        .unwrap(),
    );
    // SAFETY: cfg from rb_config_new; strings NUL-terminated.
    let st = unsafe { rb_config_set_string(cfg, name.as_ptr(), path.as_ptr()) };
    assert_eq!(st, RbStatus::Ok, "{}", last_error());
    set_integer(cfg, "rotor.pitch_mode", 2); // fixed
    set_real(cfg, "rotor.pitch_base", 0.0);
    let inst = new_instance(cfg, 0.0);
    let (st, f) = output(inst, "freq.lag[1]");
    assert_eq!(st, RbStatus::Ok, "{}", last_error());
    let (_, omega) = output(inst, "rotor.omega");
    let expected = lowest_of_kind(cfg, omega, 0.0, RB_MODE_LAG);
    assert!(
        (f - expected).abs() <= 1e-9 * expected,
        "freq.lag[1] = {f}, modes {expected}"
    );
    // SAFETY: from rb_instance_new / rb_config_new, freed once.
    unsafe {
        rb_instance_free(inst);
        rb_config_free(cfg);
    }
}

/// A name given twice to `rb_instance_new_at` (the second value silently won before) is
/// refused, naming both places; the same call with each name once works.
#[test]
fn an_input_named_twice_is_refused() {
    let cfg = rb_config_new();
    let names = [
        CString::new("aero.V_inf").unwrap(),
        CString::new("rotor.collective").unwrap(),
        CString::new("aero.V_inf").unwrap(),
    ];
    let ptrs: Vec<_> = names.iter().map(|n| n.as_ptr()).collect();
    let values = [1.0, 0.01, 2.0];
    let mut inst = std::ptr::null_mut();
    // SAFETY: arrays of the stated lengths; inst writable.
    unsafe {
        let st = rb_instance_new_at(cfg, 0.0, ptrs.as_ptr(), values.as_ptr(), 3, &mut inst);
        assert_eq!(st, RbStatus::InvalidArgument);
        assert_error(&["names[2] = \"aero.V_inf\" repeats names[0]"]);
        assert!(inst.is_null());
        let st = rb_instance_new_at(cfg, 0.0, ptrs.as_ptr(), values.as_ptr(), 2, &mut inst);
        assert_eq!(st, RbStatus::Ok, "{}", last_error());
    }
    assert_eq!(output(inst, "aero.V_inf"), (RbStatus::Ok, 1.0));
    // SAFETY: from rb_instance_new_at / rb_config_new, freed once.
    unsafe {
        rb_instance_free(inst);
        rb_config_free(cfg);
    }
}

/// Out-of-range `samples` (MODEL_ERROR before) and `omega` (MODEL_ERROR from
/// rb_paper_frequencies before) are the caller's arguments: INVALID_ARGUMENT naming the
/// argument, its value and the range; a good call afterwards works.
#[test]
fn out_of_range_arguments_are_invalid_arguments() {
    let cfg = rb_config_new();
    let inst = new_instance(cfg, 0.0);
    let mut lin = std::ptr::null_mut();
    // SAFETY: inst from rb_instance_new; lin writable, then from rb_instance_linearize.
    unsafe {
        for (samples, shown) in [
            (0, "samples = 0"),
            (361, "samples = 361"),
            (u32::MAX, "samples = 4294967295"),
        ] {
            let st = rb_instance_linearize(inst, samples, &mut lin);
            assert_eq!(st, RbStatus::InvalidArgument, "{samples}");
            assert_error(&[shown, "1..=360"]);
            assert!(lin.is_null());
        }
        assert_eq!(
            rb_instance_linearize(inst, 1, &mut lin),
            RbStatus::Ok,
            "{}",
            last_error()
        );
        rb_linearization_free(lin);
        rb_instance_free(inst);
    }
    set_real(cfg, "rotor.omega", 0.0);
    set_integer(cfg, "rotor.pitch_mode", 2); // fixed: no trim at rest
    let rest = new_instance(cfg, 0.0);
    // SAFETY: as above.
    unsafe {
        assert_eq!(
            rb_instance_linearize(rest, 2, &mut lin),
            RbStatus::InvalidArgument
        );
        assert_error(&["samples = 2", "turning rotor"]);
        rb_instance_free(rest);
    }
    let mut f = RbFrequencies::default();
    // SAFETY: cfg from rb_config_new; f writable.
    unsafe {
        for (omega, shown) in [
            (f64::NAN, "omega (rotor.omega) = NaN"),
            (-1e300, "= -1e300"),
        ] {
            let st = rb_paper_frequencies(cfg, omega, &mut f);
            assert_eq!(st, RbStatus::InvalidArgument, "{omega}");
            assert_error(&[shown, "zero or positive"]);
        }
        assert_eq!(rb_paper_frequencies(cfg, 44.5, &mut f), RbStatus::Ok);
        assert!(f.bending[0] > 0.0);
        rb_config_free(cfg);
    }
}
