//! A forward-flight step that meets a non-finite value says which quantity, its value and
//! the time, instead of an "estimated error" (a NaN drops out of the error's maximum, so the
//! estimate of a NaN state read 0).

use crate::model::{AeroModel, Inputs, Model, Parameters, PitchMode};
use crate::numeric::lawson::{Lawson4, NonFinite};

/// A forcing that turns NaN on mode 2 from t = 0.3: the first evaluation at or past 0.3 is
/// named, with its time, and the advance stops there.
#[test]
fn the_stepper_names_the_first_non_finite_force() {
    let mut l = Lawson4::new(vec![3.0, 7.0], 0.01);
    let mut y = vec![0.1, 0.0, 0.0, 0.2];
    let r = l.advance_checked(0.0, 1.0, 10, &mut y, &mut |t, _, f| {
        f[0] = 1.0;
        f[1] = if t >= 0.3 { f64::NAN } else { 0.0 };
    });
    let nf = r.expect_err("a NaN force");
    assert!(nf.in_force && nf.index == 1 && nf.value.is_nan(), "{nf:?}");
    // Sub-steps of 0.1 with half steps: the stages fall on multiples of 0.05.
    assert!((0.3..=0.3 + 1e-12).contains(&nf.time), "{nf:?}");
}

/// Finite forces whose sum overflows: the state is named (q̇ of mode 1: index 1), at the end
/// of the first sub-step.
#[test]
fn the_stepper_names_a_state_that_overflows() {
    let mut l = Lawson4::new(vec![1.0], 0.0);
    let mut y = vec![0.0, 0.0];
    let r = l.advance_checked(0.0, 2.0, 2, &mut y, &mut |_, _, f| f[0] = f64::MAX);
    let nf = r.expect_err("an infinite state");
    assert!(!nf.in_force && nf.value.is_infinite(), "{nf:?}");
    assert_eq!(nf.time, 1.0, "{nf:?}");
}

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
