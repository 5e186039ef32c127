use super::*;
use std::sync::{Arc, Mutex};

/// A Co-Simulation instance whose logger keeps every message (also for the sibling test
/// modules).
pub(super) fn instance() -> (Instance, Arc<Mutex<Vec<String>>>) {
    let log = Arc::new(Mutex::new(Vec::new()));
    let sink = log.clone();
    let logger: Logger = Box::new(move |s, c, m| {
        sink.lock().unwrap().push(format!("{s:?} {c} {m}"));
    });
    (Instance::new(Kind::CoSimulation, logger, false), log)
}

pub(super) fn vr(name: &str) -> u32 {
    variables::by_name(name).unwrap().vr
}

#[test]
fn illegal_calls_are_errors_that_leave_the_instance_usable() {
    let (mut inst, log) = instance();
    assert_eq!(inst.do_step(0.0, 1e-3), Status::Error);
    assert!(
        log.lock()
            .unwrap()
            .last()
            .unwrap()
            .contains("fmi2DoStep: not allowed")
    );
    let mut out = [0.0];
    assert_eq!(inst.get_real(&[vr("tip.w")], &mut out), Status::Error);
    assert_eq!(inst.setup_experiment(0.0, Some(2.0)), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    assert_eq!(inst.do_step(0.5, 1e-3), Status::Error);
    assert_eq!(inst.do_step(0.0, -1.0), Status::Error);
    assert_eq!(inst.do_step(0.0, 1e-3), Status::Ok);
    assert_eq!(inst.do_step(1e-3 + 1e-15, 1e-3), Status::Ok);
    assert_eq!(inst.set_real(&[vr("blade.length")], &[3.0]), Status::Error);
    assert!(
        log.lock()
            .unwrap()
            .last()
            .unwrap()
            .contains("blade.length is a fixed parameter")
    );
    assert_eq!(inst.set_real(&[9999], &[3.0]), Status::Error);
    assert_eq!(
        inst.set_real(&[vr("aero.V_inf")], &[f64::NAN]),
        Status::Error
    );
    assert_eq!(inst.get_real(&[vr("tip.w")], &mut out), Status::Ok);
    assert_eq!(inst.terminate(), Status::Ok);
    assert_eq!(inst.reset(), Status::Ok);
    assert_eq!(inst.state(), State::Instantiated);
}

#[test]
fn bad_parameter_fails_initialization_with_its_name() {
    let (mut inst, log) = instance();
    assert_eq!(inst.set_real(&[vr("core.nu")], &[0.7]), Status::Ok);
    inst.enter_initialization_mode();
    assert_eq!(inst.exit_initialization_mode(), Status::Error);
    assert!(
        log.lock()
            .unwrap()
            .last()
            .unwrap()
            .contains("core.nu = 0.7")
    );
    assert_eq!(inst.state(), State::Error);
    assert_eq!(inst.reset(), Status::Ok);
    inst.enter_initialization_mode();
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
}

#[test]
fn a_failure_enters_the_error_state_and_reset_leads_out() {
    let (mut inst, log) = instance();
    inst.enter_initialization_mode();
    inst.exit_initialization_mode();
    assert_eq!(inst.fail("boom 100%"), Status::Error);
    assert_eq!(inst.state(), State::Error);
    assert!(log.lock().unwrap().last().unwrap().ends_with("boom 100%"));
    assert_eq!(inst.do_step(0.0, 1e-3), Status::Error);
    assert_eq!(inst.reset(), Status::Ok);
    assert_eq!(inst.state(), State::Instantiated);
}

#[test]
fn tunable_omega_rederives() {
    let (mut inst, _) = instance();
    inst.enter_initialization_mode();
    inst.exit_initialization_mode();
    let f = vr("freq.paper.bending[1]");
    let mut a = [0.0];
    let mut b = [0.0];
    inst.get_real(&[f], &mut a);
    assert_eq!(inst.set_real(&[vr("rotor.omega")], &[20.0]), Status::Ok);
    inst.get_real(&[f], &mut b);
    assert!(b[0] < a[0] / 2.0, "{a:?} {b:?}");
    // Rejected changes leave the model as it was: negative speed, and a speed at which
    // trim is unreachable.
    assert_eq!(inst.set_real(&[vr("rotor.omega")], &[-1.0]), Status::Error);
    assert_eq!(inst.set_real(&[vr("rotor.omega")], &[0.0]), Status::Error);
    let mut c = [0.0];
    inst.get_real(&[vr("rotor.omega")], &mut c);
    assert_eq!(c[0], 20.0);
    inst.get_real(&[f], &mut c);
    assert_eq!(c[0], b[0]);
}
