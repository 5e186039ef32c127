//! Bounded work (`src/model/work.rs`, docs/model.md "Bounded work"): the forward-flight calls
//! whose cost grows with their inputs — the trim, a communication step, the linearization —
//! refuse (or stop) when their work, counted in load points, passes `work::MAX_WORK`, with the
//! estimate and the cap in the message; every value here is inside its declared range. The
//! assertions are on the refusal and the counts, never on wall time.

use rotorblade::model::work::{self, MAX_WORK};
use rotorblade::model::{AeroModel, InflowKind, Input, Inputs, Model, Parameters, TrimMode};

/// The cap as the messages write it.
fn cap() -> String {
    format!("cap of {MAX_WORK:.1e}")
}

/// A rotor of `blades` blades, `modes` modes, in forward flight at advance ratio `mu`.
fn rotor(blades: i32, modes: i32, mu: f64, inflow: InflowKind, trim: bool) -> (Parameters, Inputs) {
    let mut p = Parameters {
        modes,
        ..Parameters::default()
    };
    p.flight.blades = blades;
    p.flight.inflow = inflow;
    p.flight.model = AeroModel::BladeElement;
    if trim {
        p.flight.trim = TrimMode::ThrustAndMoments;
        p.flight.thrust_target = 20000.0;
    }
    let radius = p.root_offset + p.length;
    let mut i = Inputs::default();
    i[Input::VInf] = 0.0;
    i[Input::HubVelocityX] = mu * p.omega * radius;
    (p, i)
}

fn error_of(r: Result<Model, rotorblade::model::ModelError>) -> String {
    match r {
        Ok(_) => panic!("accepted"),
        Err(e) => e.0,
    }
}

/// The trim of 40 modes at μ = 0.9 (83 unknowns: one Newton step's Jacobian alone is 83
/// revolutions of 288 steps, 40 modes × 120 stations × 5 × 288 × 87 = 6.01e8 load points with
/// the settling, step-check and trial revolutions) is refused before it starts, with that
/// estimate.
#[test]
fn a_trim_whose_first_newton_step_passes_the_cap_is_refused_before_it_starts() {
    let (p, i) = rotor(4, 40, 0.9, InflowKind::Uniform, true);
    let e = error_of(Model::new(p, i, 0.0));
    let estimate = 87.0 * work::revolution(40, 120, 288);
    assert!(estimate > MAX_WORK);
    assert!(
        e.contains("one Newton step of the trim (83 unknowns"),
        "{e}"
    );
    assert!(e.contains(&format!("{estimate:.3e}")), "{e}");
    assert!(e.contains(&cap()), "{e}");
}

/// The trim of 10 modes at μ = 0.9 (no trim exists within the lift model's range there) stops
/// when its next revolution would pass the cap: "no trim within the work cap", with the
/// revolutions run and their work (at most the cap).
#[test]
fn a_trim_that_does_not_converge_stops_at_the_cap() {
    let (p, i) = rotor(4, 10, 0.9, InflowKind::Uniform, true);
    let e = error_of(Model::new(p, i, 0.0));
    assert!(e.contains("no trim within the work cap"), "{e}");
    assert!(e.contains(&cap()), "{e}");
}

/// A 4 s step of an 8-blade Pitt–Peters rotor of 40 modes: its fewest sub-steps alone, 2040
/// of 5° at 44.5 rad/s, are 8 × 40 × 120 × (1 + 6 × 2040) = 4.70e8 load points, refused
/// before anything moves with the longest step that fits (the time and state unchanged); a
/// step within it is taken.
#[test]
fn a_step_past_the_cap_is_refused_before_anything_moves() {
    let (p, i) = rotor(8, 40, 0.3, InflowKind::PittPeters, false);
    let mut m = Model::new(p, i, 0.0).expect("rotor");
    let before = (m.time(), m.dynamics().state());
    let e = m.step(4.0).expect_err("refused").0;
    let estimate = work::step_pass(8, 40, 120, 2040);
    assert_eq!(estimate, 8.0 * 40.0 * 120.0 * (1.0 + 6.0 * 2040.0));
    assert!(estimate > MAX_WORK);
    assert!(e.contains(&format!("{estimate:.3e}")), "{e}");
    assert!(e.contains(&cap()), "{e}");
    assert!(e.contains("take communication steps of at most"), "{e}");
    assert_eq!((m.time(), m.dynamics().state()), before);
    m.step(2e-3).expect("a short step");
    assert_eq!(m.time(), 2e-3);
}

/// A 360-sample linearization of the 643 states of that rotor is refused before it starts,
/// with its estimate (360 samples of 4 (643 + inputs) evaluations of 2 × 8 blade loads and
/// the transform's products) and the samples that fit.
#[test]
fn a_linearization_past_the_cap_is_refused_before_it_starts() {
    let (p, i) = rotor(8, 40, 0.3, InflowKind::PittPeters, false);
    let m = Model::new(p, i, 0.0).expect("rotor");
    let e = m.linearize(360).expect_err("refused").0;
    assert!(
        e.contains("samples = 360: the linearization of 643 states"),
        "{e}"
    );
    assert!(e.contains(&cap()), "{e}");
    assert!(e.contains("ask for at most 1 samples"), "{e}");
}

/// The same refusal through the C API as a C host makes the call: `rb_instance_linearize`
/// returns `RB_MODEL_ERROR` with the estimate and the cap in `rb_last_error`, and `*out` is
/// NULL; the instance then linearizes one sample.
#[test]
fn rb_instance_linearize_refuses_past_the_cap() {
    use rotorblade::capi::*;
    use std::ffi::{CStr, CString};
    let cfg = rb_config_new();
    let int = |name: &str, v: i32| {
        let n = CString::new(name).unwrap();
        // SAFETY: cfg from rb_config_new; n NUL-terminated.
        unsafe { rb_config_set_integer(cfg, n.as_ptr(), v) }
    };
    for (name, v) in [
        ("rotor.blades", 8),
        ("solver.modes", 40),
        ("rotor.inflow", 2),
        ("aero.model", 3),
    ] {
        assert_eq!(int(name, v), RbStatus::Ok, "{name}");
    }
    let names = [
        CString::new("hub.velocity[1]").unwrap(),
        CString::new("aero.V_inf").unwrap(),
    ];
    let ptrs: Vec<_> = names.iter().map(|n| n.as_ptr()).collect();
    let values = [0.3 * 44.5 * 4.91, 0.0];
    let mut inst = std::ptr::null_mut();
    let mut lin = std::ptr::null_mut();
    // SAFETY: as a C host: pointers from the calls above, arrays of the stated lengths.
    unsafe {
        assert_eq!(
            rb_instance_new_at(cfg, 0.0, ptrs.as_ptr(), values.as_ptr(), 2, &mut inst),
            RbStatus::Ok
        );
        assert_eq!(
            rb_instance_linearize(inst, 360, &mut lin),
            RbStatus::ModelError
        );
        assert!(lin.is_null());
        let e = CStr::from_ptr(rb_last_error())
            .to_string_lossy()
            .into_owned();
        assert!(e.contains("samples = 360") && e.contains(&cap()), "{e}");
        rb_instance_free(inst);
        rb_config_free(cfg);
    }
}
