//! A state that is no longer finite (as an overflow leaves it; the public calls cannot make
//! one within the clock's limit, so it is set here through the model's state access): the
//! step and every read say so instead of returning NaN with `RB_STATUS_OK`.

use super::*;

fn error() -> String {
    LAST_ERROR.with(|e| e.borrow().to_string_lossy().into_owned())
}

fn instance() -> RbInstance {
    RbInstance::at(Parameters::default(), Inputs::default(), 0.0).expect("the default model")
}

#[test]
fn a_non_finite_state_is_an_error_and_stops_the_instance() {
    let mut inst = instance();
    inst.model.set_state_value(1, f64::NAN);
    let p: *mut RbInstance = &mut inst;
    let mut o = RbOutputs::default();
    let (tip, mut w) = (CString::new("tip.w").unwrap(), 0.0);
    // SAFETY: p points at a live instance; o and w writable; tip NUL-terminated.
    unsafe {
        // The reads refuse the NaN they would return (before any step).
        assert_eq!(rb_instance_outputs(p, &mut o), RbStatus::ModelError);
        assert!(
            error().starts_with("tip.w = NaN at t = 0 s: not finite"),
            "{}",
            error()
        );
        assert_eq!(
            rb_instance_output(p, tip.as_ptr(), &mut w),
            RbStatus::ModelError
        );
        assert!(error().starts_with("tip.w = NaN"), "{}", error());
        assert_eq!(w, 0.0, "not written");
        // The step says which state, and stops the instance.
        assert_eq!(rb_instance_step(p, 1e-3), RbStatus::ModelError);
        let why = error();
        assert!(why.contains("q of mode 2 of blade 1 = NaN"), "{why}");
        assert!(why.contains("stopped"), "{why}");
        assert_eq!(rb_instance_step(p, 1e-3), RbStatus::ModelError);
        assert_eq!(rb_instance_outputs(p, &mut o), RbStatus::ModelError);
        assert_eq!(error(), why);
        let inputs = rb_inputs_default();
        assert_eq!(rb_instance_set_inputs(p, &inputs), RbStatus::ModelError);
        assert_eq!(rb_instance_time(p), 1e-3);
    }
    // A good instance is untouched by it.
    let mut good = instance();
    let p: *mut RbInstance = &mut good;
    // SAFETY: as above.
    unsafe {
        assert_eq!(rb_instance_step(p, 1e-3), RbStatus::Ok);
        assert_eq!(rb_instance_outputs(p, &mut o), RbStatus::Ok);
    }
    assert!(o.tip_w.is_finite());
}

/// Forward flight: never OK with the state not finite either, and the state check names it.
#[test]
fn a_non_finite_forward_flight_state_is_named_too() {
    let mut params = Parameters::default();
    let Some(Access::Integer(_, set)) = variables::by_name("aero.model").map(|v| v.access) else {
        panic!("aero.model is an Integer parameter");
    };
    set(&mut params, 3).expect("aero.model = 3 (forward flight)");
    let mut inst = RbInstance::at(params, Inputs::default(), 0.0).expect("a forward-flight model");
    assert!(inst.model.is_flight());
    inst.model
        .set_state_value(variables::MAX_MODES, f64::INFINITY);
    let p: *mut RbInstance = &mut inst;
    let mut o = RbOutputs::default();
    // SAFETY: p points at a live instance; o writable.
    unsafe {
        // The forward-flight integrator itself refuses the step (its message is its own).
        assert_eq!(rb_instance_step(p, 1e-3), RbStatus::ModelError);
        assert_eq!(rb_instance_outputs(p, &mut o), RbStatus::ModelError);
    }
    assert!(error().contains("not finite"), "{}", error());
    assert_eq!(
        inst.model.non_finite_state().as_deref(),
        Some("q_dot of mode 1 of blade 1 = inf")
    );
}
