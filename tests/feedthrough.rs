//! Direct feedthrough as modelDescription.xml declares it (`ModelStructure/Outputs`,
//! `dependencies`), against a finite-difference check written here.
//!
//! The declaration is read back from the XML text (not from `model::feedthrough`), and the
//! check is made on configurations the derivation does not use: the paper's hover blade, and
//! a coned two-blade rotor in forward flight with the hub moving. At a fixed state and time
//! (no step), each input and each continuous state is moved by a small step in turn and every
//! output that changes by more than rounding is observed to depend on it directly. FMI 2.0
//! §2.2.8 permits declaring more than a configuration shows, never less; so observed ⊆
//! declared is required, and every declared pair the configuration does not show must have
//! a stated reason ([`check`]).

use rotorblade::model::variables::{self, Access};
use rotorblade::model::{AeroModel, Input, Inputs, Model, Parameters, feedthrough};
use std::collections::{BTreeMap, BTreeSet};
use std::sync::OnceLock;

/// The value of attribute `name` in the XML element text `el`.
fn attr<'a>(el: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let at = el.find(&key)? + key.len();
    Some(&el[at..at + el[at..].find('"')?])
}

/// The elements `<tag .../>` or `<tag ...>` inside `<section>…</section>` of `xml`.
fn elements<'a>(xml: &'a str, section: &str, tag: &str) -> Vec<&'a str> {
    let start = xml
        .find(&format!("<{section}>"))
        .unwrap_or_else(|| panic!("no <{section}>"));
    let end = start
        + xml[start..]
            .find(&format!("</{section}>"))
            .unwrap_or_else(|| panic!("no </{section}>"));
    let open = format!("<{tag} ");
    let body = &xml[start..end];
    let mut out = Vec::new();
    let mut rest = body;
    while let Some(at) = rest.find(&open) {
        let el = &rest[at..];
        let close = el.find('>').expect("an element closes");
        out.push(&el[..=close]);
        rest = &el[close..];
    }
    out
}

/// What the XML says: the variables (name, causality) in order, the continuous states'
/// 1-based indices, and per output index its declared dependencies (1-based indices).
struct Declared {
    names: Vec<String>,
    causality: Vec<String>,
    states: BTreeSet<usize>,
    outputs: BTreeMap<usize, Vec<usize>>,
}

/// The ScalarVariable elements with the text up to their closing tag (the `derivative`
/// attribute sits on the inner `<Real>`).
fn scalar_variables(xml: &str) -> Vec<&str> {
    let start = xml.find("<ModelVariables>").expect("ModelVariables");
    let end = xml.find("</ModelVariables>").expect("/ModelVariables");
    let mut out = Vec::new();
    let mut rest = &xml[start..end];
    while let Some(at) = rest.find("<ScalarVariable ") {
        let el = &rest[at..];
        let close = el
            .find("</ScalarVariable>")
            .or_else(|| el.find("/>"))
            .expect("a ScalarVariable closes");
        out.push(&el[..close]);
        rest = &el[close..];
    }
    out
}

fn declared(xml: &str) -> Declared {
    let vars = scalar_variables(xml);
    let names = vars
        .iter()
        .map(|v| attr(v, "name").expect("name").to_string())
        .collect();
    let causality = vars
        .iter()
        .map(|v| attr(v, "causality").unwrap_or("local").to_string())
        .collect();
    let states = vars
        .iter()
        .filter_map(|v| attr(v, "derivative").map(|d| d.parse().expect("an index")))
        .collect();
    let mut outputs = BTreeMap::new();
    for u in elements(xml, "Outputs", "Unknown") {
        let index: usize = attr(u, "index").expect("index").parse().expect("an index");
        let deps = attr(u, "dependencies").unwrap_or_else(|| {
            panic!("output {index}: no dependencies (would mean: on every known)")
        });
        let deps = deps
            .split_whitespace()
            .map(|d| d.parse().expect("an index"))
            .collect();
        outputs.insert(index, deps);
    }
    Declared {
        names,
        causality,
        states,
        outputs,
    }
}

/// FMI 2.0 §2.2.8 rules on the Outputs list: every output listed once, ascending; indices
/// 1-based into ModelVariables; dependencies ascending, unique, each an input or a
/// continuous state; dependenciesKind present exactly when dependencies is, one kind per
/// dependency, from the kinds the standard names.
#[test]
fn outputs_structure_follows_fmi2_rules() {
    let xml = rotorblade::fmi::description::model_description();
    let d = declared(&xml);
    let n = d.names.len();
    let units = elements(&xml, "Outputs", "Unknown");
    let listed: Vec<usize> = units
        .iter()
        .map(|u| attr(u, "index").unwrap().parse().unwrap())
        .collect();
    let outputs: Vec<usize> = (1..=n)
        .filter(|&i| d.causality[i - 1] == "output")
        .collect();
    assert_eq!(listed, outputs, "Outputs: every output, once, ascending");
    for u in &units {
        let index: usize = attr(u, "index").unwrap().parse().unwrap();
        let deps = attr(u, "dependencies");
        let kinds = attr(u, "dependenciesKind");
        assert_eq!(
            deps.is_some(),
            kinds.is_some(),
            "{}: dependenciesKind given exactly when dependencies is",
            d.names[index - 1]
        );
        let deps: Vec<usize> = d.outputs[&index].clone();
        let kinds: Vec<&str> = kinds.unwrap().split_whitespace().collect();
        assert_eq!(kinds.len(), deps.len(), "{}", d.names[index - 1]);
        assert!(
            kinds
                .iter()
                .all(|k| ["dependent", "constant", "fixed", "tunable", "discrete"].contains(k)),
            "{}: {kinds:?}",
            d.names[index - 1]
        );
        assert!(
            deps.windows(2).all(|w| w[0] < w[1]),
            "{}: dependencies ascending and unique",
            d.names[index - 1]
        );
        for &k in &deps {
            assert!((1..=n).contains(&k), "index {k} out of 1..={n}");
            assert!(
                d.causality[k - 1] == "input" || d.states.contains(&k),
                "{} lists {}, neither an input nor a continuous state",
                d.names[index - 1],
                d.names[k - 1]
            );
        }
    }
    // The algebraic loop a host closes through the hub: hub.force on hub.acceleration.
    let idx = |name: &str| d.names.iter().position(|v| v == name).unwrap() + 1;
    for c in 1..=3 {
        let force = idx(&format!("hub.force[{c}]"));
        assert!(d.outputs[&force].contains(&idx(&format!("hub.acceleration[{c}]"))));
    }
}

/// A known of the table: an input, or a continuous state by its slot.
#[derive(Clone, Copy, Debug)]
enum Known {
    Input(Input),
    State(usize),
}

/// The outputs' values on `m`, by table row.
fn outputs(m: &Model) -> Vec<(usize, f64)> {
    let o = m.outputs();
    variables::variables()
        .iter()
        .enumerate()
        .filter_map(|(row, v)| match v.access {
            Access::Output(get) => Some((row, get.of(&o))),
            _ => None,
        })
        .collect()
}

/// The two steps of a known at `x`, relative to its size (at least 1): a dependency moves
/// the output in proportion to the step (by 100 times more at the larger), rounding does not.
const STEPS: [f64; 2] = [1e-6, 1e-4];

/// Least ratio of the changes at the two [`STEPS`] (100 for a linear dependency, 10⁴ for one
/// even at the point) counted as a dependency; rounding's ratio is of order 1.
const PROPORTIONAL: f64 = 30.0;

/// `m` with `known` (table row) moved by `step` of its size; None if the model refuses
/// the input (the paper's model takes no forward-flight input, which then cannot move).
fn moved(m: &Model, known: Known, step: f64) -> Option<Model> {
    let mut moved = m.clone();
    match known {
        Known::Input(k) => {
            let mut i = *m.inputs();
            i[k] += step * i[k].abs().max(1.0);
            moved.set_inputs(i).ok()?;
        }
        Known::State(s) => {
            let x = m.state_value(s);
            moved.set_state_value(s, x + step * x.abs().max(1.0));
        }
    }
    Some(moved)
}

/// Observed direct dependencies on `m`: (output row, known row) pairs whose change scales
/// with the step ([`PROPORTIONAL`]); with the least ratio counted, the largest not counted
/// (among nonzero changes at the larger step) and the number of nonzero changes not counted.
fn observe(m: &Model) -> (BTreeSet<(usize, usize)>, f64, f64, usize) {
    let table = variables::variables();
    let state_vrs: BTreeSet<u32> = table.iter().filter_map(|v| v.derivative_of).collect();
    let base = outputs(m);
    let mut found = BTreeSet::new();
    let (mut least_counted, mut largest_not, mut noise) = (f64::INFINITY, 0.0f64, 0);
    for (row, v) in table.iter().enumerate() {
        let known = match v.access {
            Access::Input(k) => Known::Input(k),
            Access::Local(_, slot) if state_vrs.contains(&v.vr) => Known::State(slot),
            _ => continue,
        };
        let (Some(small), Some(large)) = (moved(m, known, STEPS[0]), moved(m, known, STEPS[1]))
        else {
            continue;
        };
        let (small, large) = (outputs(&small), outputs(&large));
        for ((out, y0), ((_, ys), (_, yl))) in base.iter().zip(small.iter().zip(&large)) {
            let (ds, dl) = ((ys - y0).abs(), (yl - y0).abs());
            // A change within 64 roundings of the output's value is rounding (a sum
            // over blades that cancels by symmetry leaves a few ulps that move with any known):
            // a dependency moves it by about the step, 10⁻⁴ of its size, at the larger step.
            if dl <= 64.0 * f64::EPSILON * y0.abs().max(yl.abs()) {
                continue;
            }
            let ratio = dl / ds;
            if ratio >= PROPORTIONAL {
                found.insert((*out, row));
                least_counted = least_counted.min(ratio);
            } else {
                largest_not = largest_not.max(ratio);
                noise += 1;
            }
        }
    }
    (found, least_counted, largest_not, noise)
}

fn stepped(p: Parameters, i: Inputs, steps: usize) -> Model {
    let mut m = Model::new(p, i, 0.0).expect("initializes");
    for _ in 0..steps {
        m.step(2e-3).expect("steps");
    }
    m
}

/// The pairs this file's check observes on the configurations the declaration is derived
/// on ([`rotorblade::model::feedthrough::configurations`]), computed once.
fn observed_on_derivation() -> &'static BTreeSet<(usize, usize)> {
    static SEEN: OnceLock<BTreeSet<(usize, usize)>> = OnceLock::new();
    SEEN.get_or_init(|| {
        feedthrough::configurations()
            .into_iter()
            .flat_map(|(p, i)| observe(&stepped(p, i, 7)).0)
            .collect()
    })
}

/// Observed ⊆ declared on `m`, and every declared pair `m` does not show explained: the
/// known moves no output of this configuration, or the output moves with no known (both:
/// a part of the model the configuration does not have: a forward-flight input under the
/// paper's model, `inflow.nu` under the rotor's own inflow, a mode past `solver.modes`, a
/// blade past `rotor.blades`, the lag outputs of a blade without a lag field), or this
/// file's check observes the pair on one of the derivation's configurations.
fn check(name: &str, m: &Model) {
    let xml = rotorblade::fmi::description::model_description();
    let d = declared(&xml);
    let (observed, least_counted, largest_not, noise) = observe(m);
    eprintln!(
        "{name}: {} pairs observed, least change ratio counted {least_counted:.1}; \
         {noise} changes at rounding, largest ratio {largest_not:.1}",
        observed.len()
    );
    // Between rounding and a dependency a gap, or the ratio decides nothing.
    assert!(
        least_counted > 90.0 && largest_not < PROPORTIONAL / 1.5,
        "{name}: no gap"
    );
    let declared_pairs: BTreeSet<(usize, usize)> = d
        .outputs
        .iter()
        .flat_map(|(o, ks)| ks.iter().map(move |k| (o - 1, k - 1)))
        .collect();
    let missing: Vec<String> = observed
        .difference(&declared_pairs)
        .map(|&(o, k)| format!("{} on {}", d.names[o], d.names[k]))
        .collect();
    assert!(
        missing.is_empty(),
        "{name}: observed, not declared: {missing:?}"
    );
    let live_knowns: BTreeSet<usize> = observed.iter().map(|&(_, k)| k).collect();
    let live_outputs: BTreeSet<usize> = observed.iter().map(|&(o, _)| o).collect();
    let mut reasons: BTreeMap<&str, usize> = BTreeMap::new();
    let mut unexplained = Vec::new();
    for &(o, k) in declared_pairs.difference(&observed) {
        let reason = if !live_knowns.contains(&k) {
            "known moves no output here"
        } else if !live_outputs.contains(&o) {
            "output moves with no known here"
        } else if observed_on_derivation().contains(&(o, k)) {
            "shown by a configuration of the derivation"
        } else {
            unexplained.push(format!("{} on {}", d.names[o], d.names[k]));
            continue;
        };
        *reasons.entry(reason).or_default() += 1;
    }
    eprintln!("{name}: declared, not observed: {reasons:?}");
    assert!(
        unexplained.is_empty(),
        "{name}: declared, shown nowhere: {unexplained:?}"
    );
}

/// The paper's hover blade (Table 1 parameters, collective 0.1 rad, V∞ 3 m/s), its flap
/// velocity in the inflow.
#[test]
fn hover_blade_declares_what_it_shows() {
    let p = Parameters {
        aero_damping: true,
        ..Default::default()
    };
    check("hover blade", &stepped(p, Inputs::paper(0.1, 3.0, 1.0), 20));
}

/// A coned two-blade rotor in forward flight at 30 m/s, the hub translating, turning and
/// accelerating, gravity tilted.
#[test]
fn two_blade_forward_flight_declares_what_it_shows() {
    let mut p = Parameters {
        modes: 6,
        precone: 0.03,
        ..Default::default()
    };
    p.flight.model = AeroModel::BladeElement;
    p.flight.blades = 2;
    let mut i = Inputs::default();
    for (k, v) in [
        (Input::Collective, 0.08),
        (Input::CyclicCos, -0.02),
        (Input::CyclicSin, 0.015),
        (Input::HubVelocityX, 30.0),
        (Input::HubVelocityY, -1.0),
        (Input::HubVelocityZ, 1.5),
        (Input::HubRateX, -0.04),
        (Input::HubRateY, 0.07),
        (Input::HubRateZ, -0.03),
        (Input::HubAccelerationX, -0.7),
        (Input::HubAccelerationY, 0.4),
        (Input::HubAccelerationZ, -1.2),
        (Input::HubAngularAccelerationX, -0.2),
        (Input::HubAngularAccelerationY, 0.25),
        (Input::HubAngularAccelerationZ, -0.15),
        (Input::GravityX, -0.4),
        (Input::GravityY, 0.6),
        (Input::GravityZ, 9.79),
    ] {
        i[k] = v;
    }
    check("two-blade forward flight", &stepped(p, i, 20));
}
