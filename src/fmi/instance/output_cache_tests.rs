//! The output cache of [`Instance`]: after every kind of change a get serves the
//! fresh value. Each test reads the outputs (filling the cache), makes one change that moves
//! them, and compares what fmi2GetReal serves — in one call and as one call per variable —
//! bit for bit with an evaluation that bypasses the cache ([`Model::outputs`] on the
//! instance's model). Removing the invalidation of that change makes its test fail: the
//! tests first check that the change does move the outputs.

use super::*;
use crate::fmi::state::Snapshot;

fn instance(kind: Kind) -> Instance {
    Instance::new(kind, Box::new(|_, _, _| {}), false)
}

fn vr(name: &str) -> u32 {
    variables::by_name(name).unwrap().vr
}

type Getter = crate::model::variables::OutputGet;

/// Every output variable: value reference and getter.
fn outputs() -> Vec<(u32, Getter)> {
    variables::variables()
        .iter()
        .filter_map(|v| match v.access {
            Access::Output(get) => Some((v.vr, get)),
            _ => None,
        })
        .collect()
}

/// The outputs fmi2GetReal serves, in one call; checked equal bit for bit to the same
/// served one variable per call, and to blade 1's own outputs read first on their own (the
/// cache then holds those alone on the hover path).
fn served(inst: &mut Instance) -> Vec<f64> {
    let own: Vec<u32> = outputs()
        .iter()
        .filter(|(_, g)| g.is_own())
        .map(|(v, _)| *v)
        .collect();
    let mut first = vec![0.0; own.len()];
    assert_eq!(inst.get_real(&own, &mut first), Status::Ok);
    let vrs: Vec<u32> = outputs().iter().map(|(v, _)| *v).collect();
    let mut all = vec![0.0; vrs.len()];
    assert_eq!(inst.get_real(&vrs, &mut all), Status::Ok);
    for (i, vr) in vrs.iter().enumerate() {
        let mut one = [0.0];
        assert_eq!(inst.get_real(&[*vr], &mut one), Status::Ok);
        assert_eq!(one[0].to_bits(), all[i].to_bits(), "vr {vr}");
        if let Some(k) = own.iter().position(|v| v == vr) {
            assert_eq!(first[k].to_bits(), all[i].to_bits(), "own output vr {vr}");
        }
    }
    all
}

/// The outputs evaluated now, without the cache.
fn fresh(inst: &Instance) -> Vec<f64> {
    let o = inst.model().expect("initialized").outputs();
    outputs().iter().map(|(_, get)| get.of(&o)).collect()
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Read (filling the cache), apply `change`, and check that the outputs moved and that the
/// served ones are the fresh ones.
fn check_after(inst: &mut Instance, what: &str, change: impl FnOnce(&mut Instance)) {
    let before = served(inst);
    assert_eq!(bits(&before), bits(&fresh(inst)), "before {what}");
    change(inst);
    // Served first: in Initialization Mode the get rebuilds the provisional model.
    let got = served(inst);
    let now = fresh(inst);
    assert_ne!(
        bits(&before),
        bits(&now),
        "{what} does not move the outputs"
    );
    assert_eq!(bits(&got), bits(&now), "stale outputs after {what}");
}

fn initialized(kind: Kind) -> Instance {
    let mut inst = instance(kind);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    inst
}

/// A CS instance a few steps into a run, with a non-zero collective and V∞.
fn running() -> Instance {
    let mut inst = initialized(Kind::CoSimulation);
    let mut t = 0.0;
    assert_eq!(
        inst.set_real(&[vr("rotor.collective"), vr("aero.V_inf")], &[0.02, 0.5]),
        Status::Ok
    );
    for _ in 0..5 {
        assert_eq!(inst.do_step(t, 1e-3), Status::Ok);
        t += 1e-3;
    }
    inst
}

#[test]
fn a_step_invalidates() {
    let mut inst = running();
    let t = inst.model().unwrap().time();
    check_after(&mut inst, "fmi2DoStep", |i| {
        assert_eq!(i.do_step(t, 1e-3), Status::Ok)
    });
}

#[test]
fn setting_an_input_invalidates() {
    let mut inst = running();
    for (name, value) in [
        ("rotor.collective", 0.05),
        ("aero.V_inf", 1.5),
        ("aero.inflow_delta", 0.01),
    ] {
        check_after(&mut inst, name, |i| {
            assert_eq!(i.set_real(&[vr(name)], &[value]), Status::Ok)
        });
    }
}

#[test]
fn an_input_derivative_invalidates() {
    // The outputs at the current time do not depend on the rates (the inputs start from
    // their values), but a rate is a change of input: the cache is cleared, and the step
    // that follows serves the outputs of the interpolated inputs.
    let mut inst = running();
    let t = inst.model().unwrap().time();
    served(&mut inst);
    let r = inst.set_real_input_derivatives(&[vr("rotor.collective")], &[1], &[2.0]);
    assert_eq!(r, Status::Ok);
    assert_eq!(
        inst.outputs.fresh(),
        Fresh::Nothing,
        "the cache survived an input derivative"
    );
    assert_eq!(bits(&served(&mut inst)), bits(&fresh(&inst)));
    check_after(&mut inst, "a step with an input derivative", |i| {
        assert_eq!(i.do_step(t, 1e-3), Status::Ok)
    });
}

#[test]
fn a_tunable_parameter_invalidates() {
    let mut inst = running();
    check_after(&mut inst, "rotor.omega", |i| {
        assert_eq!(i.set_real(&[vr("rotor.omega")], &[30.0]), Status::Ok)
    });
}

#[test]
fn an_fmu_state_restore_invalidates() {
    let mut inst = running();
    let saved = inst.snapshot().unwrap();
    let t = inst.model().unwrap().time();
    for k in 0..3 {
        assert_eq!(inst.do_step(t + k as f64 * 1e-3, 1e-3), Status::Ok);
    }
    check_after(&mut inst, "fmi2SetFMUstate", |i| {
        assert_eq!(i.restore(&saved), Status::Ok)
    });
    // And a deserialized one.
    let bytes = saved.serialize();
    assert_eq!(inst.do_step(t, 1e-3), Status::Ok);
    check_after(
        &mut inst,
        "fmi2DeSerializeFMUstate + fmi2SetFMUstate",
        |i| {
            let s = Snapshot::deserialize(&bytes, None).unwrap();
            assert_eq!(i.restore(&s), Status::Ok)
        },
    );
}

#[test]
fn reset_and_reinitialization_invalidate() {
    let mut inst = running();
    check_after(&mut inst, "fmi2Reset + initialization", |i| {
        assert_eq!(i.reset(), Status::Ok);
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
    });
}

#[test]
fn a_change_in_initialization_mode_invalidates() {
    let mut inst = instance(Kind::CoSimulation);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    check_after(&mut inst, "a collective set in Initialization Mode", |i| {
        assert_eq!(i.set_real(&[vr("rotor.collective")], &[0.05]), Status::Ok)
    });
    check_after(&mut inst, "a parameter set in Initialization Mode", |i| {
        assert_eq!(i.set_real(&[vr("blade.length")], &[6.0]), Status::Ok)
    });
}

#[test]
fn model_exchange_time_and_states_invalidate() {
    let mut inst = initialized(Kind::ModelExchange);
    assert_eq!(inst.set_real(&[vr("aero.V_inf")], &[0.5]), Status::Ok);
    assert_eq!(inst.enter_continuous_time_mode(), Status::Ok);
    check_after(&mut inst, "fmi2SetTime", |i| {
        assert_eq!(i.set_time(0.013), Status::Ok)
    });
    let mut x = vec![0.0; variables::N_STATES];
    assert_eq!(inst.get_continuous_states(&mut x), Status::Ok);
    x[0] += 1e-3;
    x[variables::MAX_MODES] += 1e-2;
    check_after(&mut inst, "fmi2SetContinuousStates", |i| {
        assert_eq!(i.set_continuous_states(&x), Status::Ok)
    });
    // An input in Continuous-Time Mode.
    check_after(&mut inst, "aero.V_inf in Continuous-Time Mode", |i| {
        assert_eq!(i.set_real(&[vr("aero.V_inf")], &[1.0]), Status::Ok)
    });
    // A tunable parameter in Event Mode.
    assert_eq!(inst.enter_event_mode(), Status::Ok);
    check_after(&mut inst, "rotor.omega in Event Mode", |i| {
        assert_eq!(i.set_real(&[vr("rotor.omega")], &[30.0]), Status::Ok)
    });
}

/// A CS run with input derivatives and a ME run with the host's own explicit Euler: the
/// outputs served through the cache equal, bit for bit at every point, those evaluated
/// without it; and so does tip.w against an instance never read before the end.
#[test]
fn served_outputs_equal_uncached_ones_over_runs() {
    let mut a = running();
    let mut b = running();
    let rates = [vr("rotor.collective"), vr("aero.V_inf")];
    for inst in [&mut a, &mut b] {
        let r = inst.set_real_input_derivatives(&rates, &[1, 1], &[0.5, 2.0]);
        assert_eq!(r, Status::Ok);
    }
    let t0 = a.model().unwrap().time();
    for k in 0..200 {
        let t = t0 + k as f64 * 1e-3;
        assert_eq!(a.do_step(t, 1e-3), Status::Ok);
        assert_eq!(b.do_step(t, 1e-3), Status::Ok);
        assert_eq!(bits(&served(&mut a)), bits(&fresh(&a)), "CS step {k}");
    }
    assert_eq!(bits(&served(&mut b)), bits(&served(&mut a)));

    let mut me = initialized(Kind::ModelExchange);
    assert_eq!(me.set_real(&[vr("aero.V_inf")], &[0.5]), Status::Ok);
    assert_eq!(me.enter_continuous_time_mode(), Status::Ok);
    let n = variables::N_STATES;
    let (mut x, mut dx) = (vec![0.0; n], vec![0.0; n]);
    assert_eq!(me.get_continuous_states(&mut x), Status::Ok);
    let h = 1e-5;
    for k in 1..=200 {
        assert_eq!(me.get_derivatives(&mut dx), Status::Ok);
        x.iter_mut().zip(&dx).for_each(|(x, d)| *x += h * d);
        assert_eq!(me.set_time(k as f64 * h), Status::Ok);
        assert_eq!(me.set_continuous_states(&x), Status::Ok);
        assert_eq!(bits(&served(&mut me)), bits(&fresh(&me)), "ME step {k}");
    }
}

/// Blade 1's own outputs ([`Model::own_outputs_into`]) written over outputs that are all NaN:
/// every variable marked own ([`OutputGet::Own`]) reads its value from the whole evaluation,
/// bit for bit, for the hover path (with and without a lag field, with aerodynamic damping,
/// with moving inputs) and forward flight; and the hover path writes nothing else.
#[test]
fn own_outputs_are_exactly_the_own_variables() {
    use crate::model::{Inputs, Parameters};
    use crate::response::Outputs as Blade;
    let nan = f64::NAN;
    let nan3 = [nan; 3];
    let nan5 = [nan; 5];
    // Every field, no `..`: a new field must be added here.
    let all_nan = Blade {
        tip_w: nan,
        tip_w_dot: nan,
        tip_theta: nan,
        tip_theta_dot: nan,
        root_shear: nan,
        root_flap_moment: nan,
        root_torque: nan,
        aero_lift: nan,
        pitch: nan,
        tip_v: nan,
        tip_v_dot: nan,
        root_inplane_shear: nan,
        root_lag_moment: nan,
        root_force: nan3,
        root_moment: nan3,
        hub_force: nan3,
        hub_moment: nan3,
        flap_angle: nan,
        lag_angle: nan,
        azimuth: nan,
        alpha: nan5,
        inflow: nan5,
        error_estimate: nan,
    };
    let lag_blade = Parameters {
        blade_table: Some(std::sync::Arc::new(
            crate::blade::BladeTable::coupled_test_blade(),
        )),
        pitch_base: 0.3,
        ..Parameters::default()
    };
    let damped = Parameters {
        aero_damping: true,
        ..Parameters::default()
    };
    let mut flight = Parameters::default();
    flight.flight.model = crate::model::flight::AeroModel::BladeElement;
    let inputs = Inputs::paper(0.02, 3.0, 0.1);
    for (case, params, rates) in [
        ("default", Parameters::default(), false),
        ("lag blade", lag_blade, false),
        ("aerodynamic damping", damped, false),
        ("moving inputs", Parameters::default(), true),
        ("forward flight", flight, false),
    ] {
        let mut m = Model::new(params, inputs, 0.0).unwrap();
        if rates {
            m.set_input_rates(Inputs::paper_rates([0.01, 2.0, -0.1]))
                .unwrap();
        }
        for _ in 0..7 {
            m.step(1e-3).unwrap();
        }
        let whole = m.outputs();
        let mut own = crate::model::Outputs {
            blade: all_nan,
            ..Default::default()
        };
        m.own_outputs_into(&mut own.blade);
        let mut marked = 0;
        for v in variables::variables() {
            let Access::Output(get) = v.access else {
                continue;
            };
            if get.is_own() {
                marked += 1;
                let (a, b) = (get.of(&own), get.of(&whole));
                assert_eq!(a.to_bits(), b.to_bits(), "{case}: {} {a} vs {b}", v.name);
            }
        }
        if matches!(case, "default" | "lag blade") {
            // The output map's path: the probe, frame and rotor outputs are not evaluated.
            let b = &own.blade;
            assert!(m.own_outputs_are_cheaper(), "{case}");
            for x in [
                b.alpha[0],
                b.inflow[4],
                b.hub_force[2],
                b.root_moment[0],
                b.azimuth,
            ] {
                assert!(x.is_nan(), "{case}: the own evaluation wrote {x}");
            }
        }
        assert_eq!(marked, 13, "the fields of rb_outputs");
    }
}

/// One fmi2GetReal evaluates the outputs at most once, whatever it mixes (blade 1's own first,
/// then others); a call of own outputs alone evaluates those alone, and a later read of
/// another output evaluates them all.
#[test]
fn one_call_evaluates_once() {
    let mut inst = running();
    let t = inst.model().unwrap().time();
    let own: Vec<u32> = outputs()
        .iter()
        .filter(|(_, g)| g.is_own())
        .map(|(v, _)| *v)
        .collect();
    let all: Vec<u32> = outputs().iter().map(|(v, _)| *v).collect();
    assert!(
        variables::by_vr(all[0]).is_some_and(|v| v.name == "tip.w"),
        "own first"
    );
    let fills = |i: &Instance| i.outputs.fills;
    assert_eq!(inst.do_step(t, 1e-3), Status::Ok);
    let before = fills(&inst);
    let mut values = vec![0.0; all.len()];
    assert_eq!(inst.get_real(&all, &mut values), Status::Ok);
    assert_eq!(fills(&inst) - before, 1, "one call of every output");
    assert_eq!(inst.outputs.fresh(), Fresh::All);
    // Own ones alone, then a frame load.
    assert_eq!(inst.do_step(t + 1e-3, 1e-3), Status::Ok);
    let before = fills(&inst);
    assert_eq!(inst.get_real(&own, &mut values[..own.len()]), Status::Ok);
    assert_eq!(inst.outputs.fresh(), Fresh::Own);
    assert_eq!(inst.get_real(&own, &mut values[..own.len()]), Status::Ok);
    assert_eq!(
        fills(&inst) - before,
        1,
        "own outputs served from the cache"
    );
    assert_eq!(
        inst.get_real(&[vr("hub.force[3]")], &mut values[..1]),
        Status::Ok
    );
    assert_eq!(inst.outputs.fresh(), Fresh::All);
    assert_eq!(fills(&inst) - before, 2);
}
