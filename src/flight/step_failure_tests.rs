//! A forward-flight step that meets a non-finite value says which quantity, its value and
//! the time, instead of an "estimated error" (a NaN drops out of the error's maximum, so the
//! estimate of a NaN state read 0).

use crate::model::{AeroModel, Inputs, Model, Parameters, PitchMode};
use crate::numeric::lawson::NonFinite;

// The stepper's own naming of the first non-finite force or state is tested with it
// (`numeric::lawson_dp`).

/// The model's message for a state and a force, and for a rotor's blade and inflow.
#[test]
fn the_message_names_the_quantity() {
    let at = |in_force, index| NonFinite {
        in_force,
        index,
        value: f64::NAN,
        time: 0.1 + 0.2,
    };
    let m = super::response::non_finite_message(&at(false, 5), 4, 1);
    assert!(
        m.starts_with("the modal velocity q̇ of mode 3 is NaN at t = 0.3 s"),
        "{m}"
    );
    let m = super::response::non_finite_message(&at(true, 6), 4, 2);
    assert!(
        m.starts_with("the modal force on blade 2 mode 3 is NaN"),
        "{m}"
    );
    let m = super::response::non_finite_message(&at(false, 17), 4, 2);
    assert!(
        m.starts_with("the inflow state inflow.state[2] is NaN"),
        "{m}"
    );
}

/// Through the model: the loads of an absurd air density overflow within the first step.
#[test]
fn a_step_whose_loads_overflow_names_them() {
    let params = Parameters {
        rho: 1e300,
        pitch_mode: PitchMode::Fixed,
        flight: crate::model::FlightParameters {
            model: AeroModel::BladeElement,
            ..Default::default()
        },
        ..Parameters::default()
    };
    let mut m = Model::new(params, Inputs::default(), 0.0).expect("the model");
    let e = m.step(1e-2).expect_err("overflowing loads").to_string();
    println!("{e}");
    assert!(!e.contains("estimated error"), "{e}");
    assert!(e.contains("mode") && e.contains(" at t = "), "{e}");
}
