//! Serialized states that must continue bit for bit, or be refused by name: a Pitt–Peters
//! rotor's error estimate, the carried sub-step size of a blade and of a rotor, a blade file
//! rewritten since the save, a NUL in a string.

use super::*;
use crate::model::{AeroModel, InflowKind};

/// Three elastic blades at 40 m/s with Pitt–Peters inflow (a small mesh).
fn pitt_peters() -> Model {
    let mut p = Parameters {
        elements: 10,
        modes: 4,
        ..Parameters::default()
    };
    p.flight.model = AeroModel::BladeElement;
    p.flight.blades = 3;
    p.flight.inflow = InflowKind::PittPeters;
    let mut i = Inputs::default();
    i[Input::HubVelocityX] = 40.0;
    i[Input::VInf] = 0.0;
    Model::new(p, i, 0.0).expect("the model builds")
}

/// Serialized mid-transient and deserialized, a Pitt–Peters rotor steps on with the
/// original's error estimate and outputs, bit for bit, also when the estimate falls below
/// its value at the save (it is the last step's, not a maximum since).
#[test]
fn a_restored_pitt_peters_rotor_steps_the_same_error_estimate() {
    let mut a = pitt_peters();
    for _ in 0..20 {
        a.step(1e-3).unwrap();
    }
    let saved = a.error_estimate();
    let bytes = Snapshot::stepping(a.clone(), 0.0).serialize();
    let mut b = Snapshot::deserialize(&bytes, None).unwrap().model.unwrap();
    assert_eq!(b.error_estimate().to_bits(), saved.to_bits());
    let mut fell = false;
    for k in 0..20 {
        a.step(1e-3).unwrap();
        b.step(1e-3).unwrap();
        let (ea, eb) = (a.error_estimate(), b.error_estimate());
        assert_eq!(ea.to_bits(), eb.to_bits(), "step {k}: {ea:e} vs {eb:e}");
        assert_eq!(a.outputs(), b.outputs(), "step {k}");
        fell |= ea < saved;
    }
    assert!(
        fell,
        "the estimate never fell below {saved:e}: the test shows nothing"
    );
}

/// The benchmark's forward flight (μ = 0.2 with cyclic, the paper's blade and its 10 modes),
/// one blade or four with Pitt–Peters inflow: sub-steps smaller than the 1 ms step.
fn benchmark(blades: i32) -> Model {
    let mut p = Parameters::default();
    p.flight.model = AeroModel::BladeElement;
    p.flight.blades = blades;
    if blades > 1 {
        p.flight.inflow = InflowKind::PittPeters;
    }
    p.init_state = crate::model::InitState::Paper;
    let mut i = Inputs::default();
    i[Input::HubVelocityX] = 43.7;
    i[Input::CyclicSin] = -0.04;
    Model::new(p, i, 0.0).expect("the model builds")
}

/// Serialized and deserialized, the adaptive stepping goes on from the sub-step size it
/// carried: the same outputs bit for bit and the same work, step by step, for a blade and
/// for a rotor. Steps of 3 ms, so that the size carried is below the 5° of azimuth (1.96 ms)
/// a restore that lost it would start from: two sub-steps tried, a different result or a
/// refused sub-step's six evaluations a blade more.
#[test]
fn a_restored_state_steps_on_from_the_carried_sub_step_size() {
    for blades in [1, 4] {
        let mut a = benchmark(blades);
        for _ in 0..20 {
            a.step(3e-3).unwrap();
        }
        let bytes = Snapshot::stepping(a.clone(), 0.0).serialize();
        let mut b = Snapshot::deserialize(&bytes, None).unwrap().model.unwrap();
        let d = a.dynamic_state();
        let carried = if blades > 1 {
            d.inflow_step_size
        } else {
            d.step_sizes[0]
        };
        let bound = crate::flight::response::MAX_AZIMUTH_STEP / 44.5;
        assert!(
            carried > 0.0 && carried < bound,
            "blades {blades}: {carried:e}"
        );
        let cap = crate::model::work::MAX_WORK;
        for k in 0..10 {
            let (wa, wb) = (
                a.step_within(3e-3, cap).unwrap(),
                b.step_within(3e-3, cap).unwrap(),
            );
            assert_eq!(wa, wb, "blades {blades}, step {k}: work {wa:e} vs {wb:e}");
            assert_eq!(a.outputs(), b.outputs(), "blades {blades}, step {k}");
        }
    }
}

/// A unique scratch folder under the system's temporary one.
fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rb-state-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A state of a model built from a blade file is refused once the file was rewritten,
/// naming the parameter, the file and the change; with the old bytes back it restores.
#[test]
fn a_rewritten_blade_file_refuses_the_restore() {
    let dir = scratch("blade");
    let src = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/blades/csv/certtest_blade.csv"
    );
    let path = dir.join("blade.csv");
    let original = std::fs::read(src).unwrap();
    std::fs::write(&path, &original).unwrap();
    let params = Parameters {
        blade_properties: path.display().to_string(),
        elements: 10,
        ..Parameters::default()
    };
    let m = Model::new(params, Inputs::default(), 0.0).unwrap();
    assert_eq!(m.sources().len(), 1);
    let bytes = Snapshot::stepping(m, 0.0).serialize();
    let mut changed = original.clone();
    changed.extend_from_slice(b"\n");
    std::fs::write(&path, &changed).unwrap();
    let e = Snapshot::deserialize(&bytes, None).unwrap_err();
    for part in [
        "blade.properties",
        &path.display().to_string(),
        "changed since the state was saved",
    ] {
        assert!(e.contains(part), "{part:?} not in {e}");
    }
    std::fs::write(&path, &original).unwrap();
    assert!(Snapshot::deserialize(&bytes, None).is_ok());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A string parameter with a NUL byte, under a valid checksum, is refused naming it.
#[test]
fn a_nul_in_a_string_parameter_is_refused() {
    let mut s = Snapshot::instantiated();
    s.params.section.layup = "[0/90]\0s".into();
    let e = Snapshot::deserialize(&s.serialize(), None).unwrap_err();
    assert!(e.contains("shell.layup") && e.contains("NUL"), "{e}");
}
