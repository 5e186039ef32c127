//! Direct feedthrough: which outputs depend directly on which inputs and continuous states,
//! as the modelDescription.xml declares it (FMI 2.0 §2.2.8, `ModelStructure/Outputs`,
//! `dependencies`: for outputs the knowns are the inputs and the continuous-time states).
//!
//! An output depends directly on a known when moving that known alone, at a fixed time and
//! with every other known held, moves the output: the algebraic loop a host closes through
//! `hub.acceleration` in and `hub.force` out is one. The lists are found on the model itself,
//! not typed: each configuration of [`configurations`] is initialized and stepped a few steps
//! off its start (so that the velocities and the inflow states are generic), then every
//! input and every state in turn is moved by two finite steps ([`perturbed`]; finite rather
//! than a derivative, so that a dependency whose derivative vanishes at the point, such as an
//! even function of a hub velocity at zero, still shows) and each output whose change scales
//! with the step, as no rounding does, depends on it. The declaration is the union over the configurations: FMI
//! permits declaring a dependency that a particular configuration lacks, never omitting one.
//!
//! The configurations between them reach every path of the response: the paper's hover (with
//! the flap velocity in its inflow, `aero.damping`), forward flight of eight blades on every
//! kept mode with the hub moving, a hinged clockwise coned rotor with Pitt–Peters inflow and
//! a lag damper, coned blades with a lag field (an in-memory blade table) under a host's
//! external inflow, and a single coned blade with a lag field (the rotors of several blades
//! cancel cross terms of the hub loads that one or two blades show). `tests/feedthrough.rs`
//! checks the declaration on configurations it does not use.

use super::variables::{self, Access, Causality, MAX_MODES, Variable};
use super::{
    AeroModel, InflowKind, InitState, Input, Inputs, Model, ModelError, Parameters, RootKind,
};
use std::collections::BTreeSet;
use std::sync::OnceLock;

/// The outputs' direct dependencies: per output row of the variable table (0-based, in table
/// order), the rows of the knowns it depends on, ascending.
#[derive(Debug, Clone, PartialEq)]
pub struct Dependencies {
    /// (output row, known rows).
    pub outputs: Vec<(usize, Vec<usize>)>,
}

impl Dependencies {
    /// The known rows output row `row` depends on (None: not an output).
    pub fn of(&self, row: usize) -> Option<&[usize]> {
        self.outputs
            .iter()
            .find(|(r, _)| *r == row)
            .map(|(_, k)| k.as_slice())
    }
}

/// The knowns of the outputs: (row, what it is).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Known {
    /// An input.
    Input(Input),
    /// A continuous state, by its Model Exchange slot ([`super::states::slot`]).
    State(usize),
}

/// Every known of the table, with its row: the inputs, and the states (the variables a
/// state derivative names).
pub fn knowns() -> Vec<(usize, Known)> {
    let t = variables::variables();
    let states: BTreeSet<u32> = t.iter().filter_map(|v| v.derivative_of).collect();
    t.iter()
        .enumerate()
        .filter_map(|(row, v)| match v.access {
            Access::Input(k) => Some((row, Known::Input(k))),
            Access::Local(_, slot) if states.contains(&v.vr) => Some((row, Known::State(slot))),
            _ => None,
        })
        .collect()
}

/// The output rows of the table.
fn output_rows() -> Vec<(usize, &'static Variable)> {
    variables::variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .collect()
}

/// Every output's value, in [`output_rows`] order.
fn output_values(m: &Model, rows: &[(usize, &Variable)]) -> Vec<f64> {
    let o = m.outputs();
    rows.iter()
        .map(|(_, v)| match v.access {
            Access::Output(get) => get.of(&o),
            _ => unreachable!("an output row reads an output"),
        })
        .collect()
}

/// The two relative steps a known is moved by ([`moved`]): a dependency moves an output in
/// proportion to the step (100 times more at the larger; 10⁴ for one even at the point, such
/// as a drag of a hub velocity at zero), rounding by amounts unrelated to it.
const STEPS: [f64; 2] = [1e-4, 1e-2];

/// Least ratio of an output's changes at the two [`STEPS`] counted as a dependency (rounding
/// gives ratios of order 1: in-plane hub accelerations reach the thrust only through the
/// order of a sum).
const PROPORTIONAL: f64 = 30.0;

/// `x` moved by `step` of its size (at least 1), towards the inside of ±`limit`.
pub fn perturbed(x: f64, step: f64, limit: f64) -> f64 {
    let d = step * x.abs().max(1.0);
    if (x + d).abs() <= limit { x + d } else { x - d }
}

/// `m` with known `known` moved by `step` ([`perturbed`]); None when the model refuses the
/// input in its configuration (a forward-flight input under the paper's model), which then
/// cannot move.
fn moved(m: &Model, known: Known, step: f64) -> Option<Model> {
    let mut moved = m.clone();
    match known {
        Known::Input(k) => {
            let mut i = *m.inputs();
            i[k] = perturbed(i[k], step, k.info().limit);
            moved.set_inputs(i).ok()?;
        }
        Known::State(s) => {
            let v = m.state_value(s);
            moved.set_state_value(s, perturbed(v, step, f64::INFINITY));
        }
    }
    Some(moved)
}

/// The (output row, known row) pairs observed on `m` as it stands: every known moved in turn
/// by the two [`STEPS`], at the same time and state, and an output whose change scales with
/// the step ([`PROPORTIONAL`]) depends on it.
pub fn observed(m: &Model) -> BTreeSet<(usize, usize)> {
    let rows = output_rows();
    let base = output_values(m, &rows);
    let mut found = BTreeSet::new();
    for (row, known) in knowns() {
        let (Some(small), Some(large)) = (moved(m, known, STEPS[0]), moved(m, known, STEPS[1]))
        else {
            continue;
        };
        let (small, large) = (output_values(&small, &rows), output_values(&large, &rows));
        for (j, b) in base.iter().enumerate() {
            let (ds, dl) = ((small[j] - b).abs(), (large[j] - b).abs());
            // Within 64 roundings of the output's value a change is rounding (a sum
            // over blades that cancels by symmetry leaves a few ulps that move with any known).
            let rounding = 64.0 * f64::EPSILON * b.abs().max(large[j].abs());
            if dl > rounding && dl >= PROPORTIONAL * ds {
                found.insert((rows[j].0, row));
            }
        }
    }
    found
}

/// A uniform blade with a lag field and a centre-of-mass offset (so that flap, lag and
/// torsion all move): two stations of the in-memory blade table.
fn lag_blade() -> crate::blade::BladeTable {
    let two = |v: f64| [v, v];
    let (mass, flap, lag, torsion) = (two(10.0), two(4e4), two(4e5), two(3e4));
    let (jf, jl, cg) = (two(0.02), two(0.2), two(0.01));
    crate::blade::BladeTable::from_columns(&crate::blade::Columns {
        span_fraction: &[0.0, 1.0],
        mass: &mass,
        flap_stiffness: &flap,
        lag_stiffness: &lag,
        flap_inertia: Some(&jf),
        lag_inertia: Some(&jl),
        torsion_stiffness: Some(&torsion),
        cg_offset: Some(&cg),
        ..Default::default()
    })
    .expect("a uniform blade table")
}

/// The configurations the declaration is found on (module documentation): parameters,
/// inputs.
pub fn configurations() -> Vec<(Parameters, Inputs)> {
    let moving = |i: &mut Inputs| {
        for (k, v) in [
            (Input::Collective, 0.04),
            (Input::CyclicCos, 0.01),
            (Input::CyclicSin, -0.03),
            (Input::HubVelocityX, 40.0),
            (Input::HubVelocityY, 3.0),
            (Input::HubVelocityZ, -2.0),
            (Input::HubRateX, 0.1),
            (Input::HubRateY, -0.05),
            (Input::HubRateZ, 0.02),
            (Input::HubAccelerationX, 1.0),
            (Input::HubAccelerationY, -0.5),
            (Input::HubAccelerationZ, 2.0),
            (Input::HubAngularAccelerationX, 0.3),
            (Input::HubAngularAccelerationY, -0.2),
            (Input::HubAngularAccelerationZ, 0.1),
            (Input::GravityX, 0.5),
            (Input::GravityY, -0.3),
            (Input::GravityZ, 9.8),
            (Input::InflowDelta, 0.5),
        ] {
            i[k] = v;
        }
    };
    let all_modes = |p: &mut Parameters| {
        p.modes = MAX_MODES as i32;
        p.flight.blades = super::flight::MAX_BLADES;
    };
    let mut out = Vec::new();
    // The paper's hover, its flap velocity in the inflow.
    let p = Parameters {
        aero_damping: true,
        modes: MAX_MODES as i32,
        ..Default::default()
    };
    out.push((p, Inputs::paper(0.02, 3.0, 0.5)));
    // Forward flight of eight blades on every kept mode, the hub moving, the elastic twist in
    // the angle of attack, tip loss and profile drag.
    let mut p = Parameters::default();
    p.flight.model = AeroModel::BladeElement;
    all_modes(&mut p);
    p.flight.elastic_twist = true;
    p.flight.tip_loss = true;
    p.flight.drag_coefficient = 0.01;
    p.flight.twist = -0.1;
    let mut i = Inputs::default();
    moving(&mut i);
    out.push((p, i));
    // A hinged clockwise coned rotor (the axial part of the centrifugal force of a coned
    // blade) with Pitt–Peters inflow and a lag spring and damper.
    let mut p = Parameters::default();
    p.flight.model = AeroModel::BladeElement;
    all_modes(&mut p);
    p.precone = 0.05;
    p.flight.root = RootKind::Hinged;
    p.flight.hinge_offset = 0.2;
    p.flight.flap_stiffness = 1e3;
    p.flight.lag_stiffness = 2e4;
    p.flight.lag_damping = 300.0;
    p.flight.inflow = InflowKind::PittPeters;
    p.flight.clockwise = true;
    out.push((p, i));
    // Coned blades with a lag field under a host's external inflow.
    let mut p = Parameters::default();
    p.flight.model = AeroModel::BladeElement;
    all_modes(&mut p);
    p.precone = -0.03;
    p.blade_table = Some(std::sync::Arc::new(lag_blade()));
    p.flight.inflow = InflowKind::External;
    p.flight.elastic_twist = true;
    for (k, v) in [
        (Input::Nu0, 0.05),
        (Input::NuSin, 0.01),
        (Input::NuCos, -0.01),
    ] {
        i[k] = v;
    }
    out.push((p, i));
    // A single coned blade with a lag field: a rotor of three blades or more has an in-plane
    // inertia the same in every direction, and its hub loads cancel the cross terms that a
    // blade alone (or two) shows (a sideways force of a forward hub acceleration, through the
    // modal accelerations; a thrust of a rolling hub acceleration).
    let mut p = Parameters::default();
    p.flight.model = AeroModel::BladeElement;
    p.modes = MAX_MODES as i32;
    p.flight.blades = 1;
    p.blade_table = Some(std::sync::Arc::new(lag_blade()));
    p.precone = 0.02;
    let mut i = Inputs::default();
    moving(&mut i);
    out.push((p, i));
    // Each from rest in the paper's initial shape: a generic state a few steps on, reached
    // in steps of the same cost whatever the configuration (an equilibrium start of the
    // stiff lag blade on every mode would take sub-steps past the work cap).
    for (p, _) in &mut out {
        p.init_state = InitState::Paper;
    }
    out
}

/// Steps taken off the start before the knowns are moved.
const START_STEPS: usize = 5;

/// Initialize `p`, `i` and step [`START_STEPS`] steps of 1 ms: the point the dependencies are
/// observed at.
pub fn stepped(p: Parameters, i: Inputs) -> Result<Model, ModelError> {
    let mut m = Model::new(p, i, 0.0)?;
    for _ in 0..START_STEPS {
        m.step(1e-3)?;
    }
    Ok(m)
}

/// The declaration: the union over [`configurations`], computed once.
///
/// # Errors
/// A configuration that does not initialize or step (a fault of this module).
pub fn dependencies() -> Result<&'static Dependencies, ModelError> {
    static DEPS: OnceLock<Result<Dependencies, ModelError>> = OnceLock::new();
    DEPS.get_or_init(|| {
        let mut all = BTreeSet::new();
        for (p, i) in configurations() {
            all.extend(observed(&stepped(p, i)?));
        }
        Ok(Dependencies {
            outputs: output_rows()
                .into_iter()
                .map(|(row, _)| {
                    let k = all
                        .range((row, 0)..(row + 1, 0))
                        .map(|&(_, known)| known)
                        .collect();
                    (row, k)
                })
                .collect(),
        })
    })
    .as_ref()
    .map_err(Clone::clone)
}
