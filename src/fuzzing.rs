//! Fuzzing harnesses (`fuzz/`, cargo-fuzz) — also run by `tests/fuzz_regressions.rs` on the
//! kept regression inputs and on a deterministic pseudo-random sample, so that `make test`
//! exercises them. Each harness must never panic; the FMI sequence also checks that every
//! output it reads is finite.

use crate::fmi::instance::{Instance, Kind, Logger, State, Status};
use crate::fmi::state::Snapshot;
use crate::model::variables::{self, Access, BaseType, Causality};
use crate::section::airfoil::{Naca, Profile};
use crate::section::geometry::AirfoilSection;
use crate::section::laminate::parse_layup;

/// Deserialize arbitrary bytes as an FMU state; serialize what parses and parse it again.
pub fn state_deserialize(data: &[u8]) {
    if let Ok(s) = Snapshot::deserialize(data, None) {
        let bytes = s.serialize();
        let again = Snapshot::deserialize(&bytes, None).expect("a serialized state parses");
        assert_eq!(
            again.serialize(),
            bytes,
            "a parsed state serializes to the same bytes"
        );
    }
}

/// Parse arbitrary text as a layup.
pub fn layup_parse(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    if let Ok(plies) = parse_layup(&text) {
        assert!(!plies.is_empty() && plies.iter().all(|p| p.is_finite()));
    }
}

fn f64_at(data: &[u8], at: usize) -> f64 {
    let mut b = [0u8; 8];
    for (i, v) in b.iter_mut().enumerate() {
        *v = data.get(at + i).copied().unwrap_or(0);
    }
    f64::from_le_bytes(b)
}

/// Parse arbitrary text as an airfoil and build its section with arbitrary dimensions.
pub fn airfoil_parse(data: &[u8]) {
    let (head, text) = data.split_at(data.len().min(24));
    let name = String::from_utf8_lossy(text);
    if let Ok(naca) = Naca::parse(&name) {
        let chord = f64_at(head, 0).abs().clamp(1e-3, 10.0);
        let h = f64_at(head, 8).abs();
        let split = f64_at(head, 16).abs().fract();
        let profile = Profile::naca(&naca, chord, 60, false);
        let _ = profile.offset_inward(if h.is_finite() { h.min(chord) } else { 0.0 });
        let section = (h.is_finite() && h > 0.0)
            .then(|| AirfoilSection::new(&name, chord, h.min(chord), split, 60).ok())
            .flatten();
        if let Some(s) = section {
            assert!(s.shell.area.is_finite() && s.core.area >= 0.0);
        }
    }
}

/// A sequence of FMI calls decoded from bytes: each byte picks a call, the following bytes
/// its arguments (value references from the table, reals from 8 bytes).
pub fn fmi_sequence(data: &[u8]) {
    let logger: Logger = Box::new(|_, _, _| {});
    let kind = if data.first().is_some_and(|b| b & 1 == 1) {
        Kind::ModelExchange
    } else {
        Kind::CoSimulation
    };
    let mut inst = Instance::new(kind, logger, false);
    let table = variables::variables();
    let mut i = 1;
    let mut time = 0.0;
    let mut snapshot: Option<Snapshot> = None;
    while i < data.len() && i < 400 {
        let op = data[i] % 20;
        let arg = data.get(i + 1).copied().unwrap_or(0) as usize;
        let x = f64_at(data, i + 2);
        i += 10;
        let var = &table[arg * table.len() / 256];
        let vr = [var.vr];
        match op {
            0 => {
                inst.setup_experiment(0.0, None);
            }
            1 => {
                inst.enter_initialization_mode();
            }
            2 => {
                inst.exit_initialization_mode();
            }
            3..=5 => {
                let h = if op == 3 {
                    x
                } else {
                    1e-3 * (1 + arg % 20) as f64
                };
                if inst.do_step(time, h) == Status::Ok {
                    time += h;
                }
            }
            6 => {
                // A value near the default, or the raw bytes.
                let value = match (var.base_type(), var.start()) {
                    (BaseType::Real, Some(variables::Value::Real(d))) if arg.is_multiple_of(2) => {
                        d * (1.0 + (x.fract()).clamp(-0.5, 0.5))
                    }
                    _ => x,
                };
                inst.set_real(&vr, &[value]);
            }
            7 => {
                inst.set_integer(&vr, &[(x.to_bits() % 7) as i32 - 1]);
            }
            8 => {
                inst.set_boolean(&vr, &[arg.is_multiple_of(2)]);
            }
            9 => {
                let s = String::from_utf8_lossy(&data[i.min(data.len())..data.len().min(i + 12)]);
                inst.set_string(&vr, &[&s]);
            }
            10 => {
                let mut out = [0.0];
                if inst.get_real(&vr, &mut out) == Status::Ok && var.causality == Causality::Output
                {
                    assert!(out[0].is_finite(), "{} = {}", var.name, out[0]);
                }
                // Never a stale cached output: every output served equals an
                // evaluation now, without the cache, bit for bit.
                for v in table.iter().filter(|v| v.causality == Causality::Output) {
                    let Access::Output(get) = v.access else {
                        continue;
                    };
                    if inst.get_real(&[v.vr], &mut out) == Status::Ok
                        && let Some(m) = inst.model()
                    {
                        let now = get.of(&m.outputs());
                        assert_eq!(out[0].to_bits(), now.to_bits(), "{}: stale", v.name);
                    }
                }
            }
            11 => {
                let mut out = [0];
                inst.get_integer(&vr, &mut out);
            }
            12 => {
                let _ = inst.get_string(&vr);
            }
            13 => {
                inst.terminate();
            }
            14 => {
                inst.reset();
                time = 0.0;
            }
            15 => {
                snapshot = inst.snapshot().ok();
            }
            16 => {
                if let Some(s) = &snapshot {
                    inst.restore(s);
                    time = inst.model().map_or(0.0, |m| m.time());
                    if inst.state() == State::Instantiated {
                        time = 0.0;
                    }
                }
            }
            17 => {
                inst.set_time(x);
                inst.enter_continuous_time_mode();
            }
            18 => {
                let mut states = vec![x.fract(); variables::N_STATES];
                inst.set_continuous_states(&states);
                inst.get_derivatives(&mut states);
            }
            _ => {
                if let Some(s) = &snapshot {
                    let bytes = s.serialize();
                    let cut = arg * bytes.len() / 256;
                    let _ = Snapshot::deserialize(&bytes[..cut], None);
                }
            }
        }
    }
}

/// A BModes section table every `.bmi` the blade fuzzer parses is given as its section file.
const FUZZ_SECTIONS: &str = "t\n2 n_secs\n\nsec_loc ...\n(-) ...\n\
    0 1 1 10 1 1 1e4 1e5 1e3 1e7 0 0 0\n1 0 0 8 1 1 1e4 1e5 1e3 1e7 0.1 0 0\n";

/// Parse arbitrary bytes as a blade file (every format); a table that parses holds its
/// invariants, and an error names a position in the file.
pub fn blade_parse(data: &[u8]) {
    use crate::blade::{self, Field};
    let mut read = |_: &std::path::Path| Ok(FUZZ_SECTIONS.as_bytes().to_vec());
    match blade::parse(std::path::Path::new("fuzz.bmi"), data, &mut read) {
        Ok(f) => {
            let st = f.table.stations();
            assert!(st.len() >= 2 && st[0].span_fraction == 0.0);
            assert!(
                st.iter()
                    .all(|s| Field::ALL.iter().all(|f| f.get(s).is_finite()))
            );
            let mid = f.table.sample(0.5);
            assert!(mid.mass > 0.0 && mid.flap_stiffness > 0.0);
        }
        Err(e) => {
            assert!(!e.message.is_empty() && e.line >= 1 && e.column >= 1, "{e}");
            let _ = e.to_string();
        }
    }
}
