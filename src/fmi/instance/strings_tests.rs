//! Strings a C host cannot carry: a NUL byte is refused where it would come in
//! (fmi2SetString from a Rust caller) and is an error, never an empty string, where it would
//! go out (fmi2GetString).

use super::tests::{instance, vr};
use super::*;
use std::sync::{Arc, Mutex};

fn last(log: &Arc<Mutex<Vec<String>>>) -> String {
    log.lock().unwrap().last().cloned().unwrap_or_default()
}

#[test]
fn set_string_refuses_a_nul_naming_the_variable_and_keeps_the_value() {
    let (mut inst, log) = instance();
    let layup = vr("shell.layup");
    let before = inst.core.params.section.layup.clone();
    assert_eq!(inst.set_string(&[layup], &["[0/90]\0s"]), Status::Error);
    let text = last(&log);
    assert!(
        text.contains("fmi2SetString: shell.layup") && text.contains("NUL"),
        "{text}"
    );
    assert_eq!(inst.core.params.section.layup, before);
    // Usable: a good value is taken and the model initializes.
    assert_eq!(inst.set_string(&[layup], &["[0/90]s"]), Status::Ok);
    assert_eq!(inst.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
}

#[test]
fn get_string_of_a_value_with_a_nul_is_an_error_not_an_empty_string() {
    let (mut inst, log) = instance();
    assert_eq!(inst.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    let layup = vr("shell.layup");
    let good = inst.get_string(&[layup]).unwrap();
    assert_eq!(good[0].to_str().unwrap(), inst.core.params.section.layup);
    // No setter or state lets a NUL in: put one there directly.
    inst.core.params.section.layup = "[0/90]\0s".into();
    assert_eq!(inst.get_string(&[layup]), Err(Status::Error));
    let text = last(&log);
    assert!(
        text.contains("fmi2GetString: shell.layup") && text.contains("NUL"),
        "{text}"
    );
}
