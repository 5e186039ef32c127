//! In-process timing of the Rust model (`make bench` runs it through `bench/run.py`).
//!
//! A small harness instead of criterion: no extra dependencies (criterion and its plotting
//! stack would double the crate's build on a fresh clone), and what `make bench` needs is a
//! handful of robust numbers, not criterion's statistics. Each benchmark is warmed up, then
//! timed as `samples` samples of `iters` back-to-back calls each (`iters` chosen so that one
//! sample lasts about `--sample-ms`); it reports the median and the minimum over the samples of
//! the time per call, with `std::hint::black_box` around inputs and results.
//!
//! Benchmarks: `Model::new` (section analysis, finite elements, eigenproblem, modal set-up) at
//! 10…200 elements; one communication step `model.step(1e-3)` + `model.outputs()` at 5…40
//! modes; and the phases of initialization at the default mesh (section, assembly, modes),
//! to show where the initialization time goes.
//!
//! Real blades: the same `Model::new` and step + outputs with `blade.properties`
//! set (`--blade`, by default the BModes certification blade 1, its `.bmi` main file with
//! the 21-station section file: the coupled flap–lag–torsion FE of `structure/coupled.rs`),
//! at 40 elements, exact property sampling, 10 kept modes; each timed call includes reading
//! and parsing the file, as a user's `Model::new` does.

use clap::Parser;
use rotorblade::model::{Inputs, Model, Parameters};
use rotorblade::structure::fem::{FeModel, Modes, Sampling};
use std::fmt::Write as _;
use std::hint::black_box;
use std::path::PathBuf;
use std::time::{Duration, Instant};

#[derive(Parser)]
#[command(about = "Time RotorBlade's initialization and communication step in-process")]
struct Args {
    /// Write the results as JSON here (otherwise a table is printed).
    #[arg(long)]
    json: Option<PathBuf>,
    /// Samples per benchmark.
    #[arg(long, default_value_t = 15)]
    samples: usize,
    /// Target duration of one sample, ms.
    #[arg(long, default_value_t = 20.0)]
    sample_ms: f64,
    /// Communication step, s.
    #[arg(long, default_value_t = 1e-3)]
    step: f64,
    /// Run only the benchmarks whose name contains this (e.g. under `perf record`).
    #[arg(long)]
    only: Option<String>,
    /// The real blade (`blade.properties`) of the flap–lag–torsion benchmarks.
    #[arg(long, default_value = concat!(env!("CARGO_MANIFEST_DIR"),
        "/tests/data/blades/certtest01_nonunif_blade/Test01_nonunif_blade.bmi"))]
    blade: PathBuf,
}

/// One measured benchmark.
struct Record {
    group: &'static str,
    name: String,
    elements: i32,
    modes: i32,
    median_ns: f64,
    min_ns: f64,
    max_ns: f64,
    samples: usize,
    iters: u64,
}

struct Harness {
    only: Option<String>,
    samples: usize,
    sample: Duration,
    records: Vec<Record>,
}

impl Harness {
    /// Warm up for ~1/4 of the sample budget (at least one call), then `samples` samples.
    fn run(
        &mut self,
        group: &'static str,
        name: String,
        (elements, modes): (i32, i32),
        mut f: impl FnMut(),
    ) {
        if self
            .only
            .as_ref()
            .is_some_and(|o| !name.contains(o.as_str()))
        {
            return;
        }
        let warm = self.sample.mul_f64(self.samples as f64 / 4.0);
        let start = Instant::now();
        let mut calls = 0u64;
        while calls == 0 || start.elapsed() < warm {
            f();
            calls += 1;
        }
        let per_call = start.elapsed().as_secs_f64() / calls as f64;
        let iters = ((self.sample.as_secs_f64() / per_call) as u64).max(1);
        let mut times: Vec<f64> = (0..self.samples)
            .map(|_| {
                let t = Instant::now();
                for _ in 0..iters {
                    f();
                }
                t.elapsed().as_secs_f64() * 1e9 / iters as f64
            })
            .collect();
        times.sort_by(f64::total_cmp);
        let n = times.len();
        let median = if n % 2 == 1 {
            times[n / 2]
        } else {
            0.5 * (times[n / 2 - 1] + times[n / 2])
        };
        eprintln!(
            "  {group:<12} {name:<40} {median:>14.1} ns  (min {:.1})",
            times[0]
        );
        self.records.push(Record {
            group,
            name,
            elements,
            modes,
            median_ns: median,
            min_ns: times[0],
            max_ns: times[n - 1],
            samples: n,
            iters,
        });
    }
}

fn params(elements: i32, modes: i32) -> Parameters {
    Parameters {
        elements,
        modes,
        ..Parameters::default()
    }
}

/// The real blade of `--blade` at `elements` elements, exact sampling, `modes` kept modes.
fn real_params(blade: &std::path::Path, elements: i32, modes: i32) -> Parameters {
    Parameters {
        blade_properties: blade.to_string_lossy().into_owned(),
        property_sampling: Sampling::Exact,
        ..params(elements, modes)
    }
}

/// `Model::new` and step + outputs of the real blade, beside the paper blade's (the ratios
/// `make bench` prints).
fn bench_real(h: &mut Harness, blade: &std::path::Path, dt: f64) {
    let (elements, modes) = (40, 10);
    let p = real_params(blade, elements, modes);
    h.run(
        "init_real",
        format!("Model::new, real blade (flap-lag-torsion), {elements} elements, {modes} modes"),
        (elements, modes),
        || {
            let m = Model::new(black_box(p.clone()), black_box(Inputs::default()), 0.0);
            black_box(m.expect("the real blade builds"));
        },
    );
    let mut m = Model::new(p.clone(), Inputs::default(), 0.0).expect("the real blade builds");
    h.run(
        "step_real",
        format!("step({dt:e}) + outputs(), real blade, {modes} modes"),
        (elements, modes),
        || {
            m.step(black_box(dt)).expect("steps");
            black_box(m.outputs());
        },
    );
}

fn model(elements: i32, modes: i32) -> Model {
    Model::new(params(elements, modes), Inputs::default(), 0.0).expect("the default model builds")
}

fn bench_init(h: &mut Harness, elements: i32, modes: i32) {
    h.run(
        "init",
        format!("Model::new, {elements} elements, {modes} modes"),
        (elements, modes),
        || {
            let m = Model::new(
                black_box(params(elements, modes)),
                black_box(Inputs::default()),
                0.0,
            );
            black_box(m.expect("builds"));
        },
    );
}

fn bench_step(h: &mut Harness, elements: i32, modes: i32, dt: f64) {
    let mut m = model(elements, modes);
    h.run(
        "step",
        format!("step({dt:e}) + outputs(), {modes} modes"),
        (elements, modes),
        || {
            m.step(black_box(dt)).expect("steps");
            black_box(m.outputs());
        },
    );
}

/// The phases of `Model::new` at the default mesh, each timed alone (as `Model::new` does
/// them); the rest of `Model::new` (trim, the modal set-up of `Response::new`: the dense
/// Cholesky of K for the quasi-static residual and the output functionals) is what the
/// total exceeds their sum by.
fn bench_phases(h: &mut Harness, dt: f64) {
    let p = Parameters::default();
    let (e, n) = (p.elements, p.modes);
    h.run("init_phase", "section analysis".into(), (e, n), || {
        black_box(black_box(&p.section).analyse().expect("section"));
    });
    // First, with no other model alive (nothing shared):
    // What a host pays that reads every reported frequency: the lazy solve of the
    // reported modes on top of Model::new.
    h.run(
        "init_phase",
        "Model::new + every reported mode read".into(),
        (e, n),
        || {
            let m = model(e, n);
            black_box(m.reported_modes().map(|r| r.len()));
        },
    );
    // A second instance of the same blade while the first is alive: the modes are shared,
    // the eigenproblem not solved again.
    let alive = model(e, n);
    h.run(
        "init_phase",
        "Model::new while an equal model is alive (shared modes)".into(),
        (e, n),
        || {
            black_box(model(e, n));
        },
    );
    drop(alive);
    let reference = model(e, n);
    let section = reference.derived().section;
    let pitch = reference.derived().pitch_trim;
    let (beam, config) = p.beam(&section, p.omega, pitch);
    h.run(
        "init_phase",
        "finite-element assembly".into(),
        (e, n),
        || {
            black_box(FeModel::assemble(black_box(&beam), black_box(&config)).expect("fe"));
        },
    );
    let fe = FeModel::assemble(&beam, &config).expect("fe");
    // The count the old path solved at initialization: every reported mode.
    let solved = reference.reported_modes().map_or(0, |m| m.len());
    for k in [n as usize, solved] {
        h.run(
            "init_phase",
            format!("Modes::solve, {k} modes of {} DOFs", fe.n_dofs()),
            (e, k as i32),
            || {
                black_box(Modes::solve(black_box(&fe), k).expect("modes"));
            },
        );
    }
    // How the eigenproblem grows with the mesh (Lanczos on the banded pencil).
    for elements in [200, 400] {
        let fine = model(elements, n);
        let fe = fine.fe();
        h.run(
            "eigen_growth",
            format!("Modes::solve, {n} modes of {} DOFs", fe.n_dofs()),
            (elements, n),
            || {
                black_box(Modes::solve(black_box(fe), n as usize).expect("modes"));
            },
        );
    }
    // The step's two halves.
    let mut m = model(e, n);
    h.run("step_phase", format!("step({dt:e}) alone"), (e, n), || {
        m.step(black_box(dt)).expect("steps");
    });
    h.run("step_phase", "outputs() alone".into(), (e, n), || {
        black_box(black_box(&m).outputs());
    });
}

fn json_string(s: &str) -> String {
    let mut o = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            c if (c as u32) < 0x20 => {
                let _ = write!(o, "\\u{:04x}", c as u32);
            }
            c => o.push(c),
        }
    }
    o.push('"');
    o
}

fn to_json(args: &Args, records: &[Record]) -> String {
    let mut o = String::from("{\n");
    let _ = writeln!(
        o,
        "  \"harness\": {},",
        json_string(
            "in-process, std::time::Instant; median and min over samples of back-to-back calls"
        )
    );
    let _ = writeln!(o, "  \"samples\": {},", args.samples);
    let _ = writeln!(o, "  \"sample_ms\": {},", args.sample_ms);
    let _ = writeln!(o, "  \"step_s\": {:e},", args.step);
    o.push_str("  \"records\": [\n");
    for (i, r) in records.iter().enumerate() {
        let _ = write!(
            o,
            "    {{\"group\": {}, \"name\": {}, \"elements\": {}, \"modes\": {}, \
             \"median_ns\": {:.3}, \"min_ns\": {:.3}, \"max_ns\": {:.3}, \"samples\": {}, \
             \"iters_per_sample\": {}}}",
            json_string(r.group),
            json_string(&r.name),
            r.elements,
            r.modes,
            r.median_ns,
            r.min_ns,
            r.max_ns,
            r.samples,
            r.iters
        );
        o.push_str(if i + 1 < records.len() { ",\n" } else { "\n" });
    }
    o.push_str("  ]\n}\n");
    o
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = Args::parse();
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if args.samples == 0 || !positive(args.sample_ms) || !positive(args.step) {
        return Err("--samples, --sample-ms and --step must be positive".into());
    }
    let mut h = Harness {
        only: args.only.clone(),
        samples: args.samples,
        sample: Duration::from_secs_f64(args.sample_ms * 1e-3),
        records: Vec::new(),
    };
    eprintln!(
        "rotorblade-bench: {} samples of ~{} ms",
        args.samples, args.sample_ms
    );
    // The brief's four headline numbers.
    bench_init(&mut h, 40, 10);
    bench_init(&mut h, 200, 10);
    bench_step(&mut h, 40, 10, args.step);
    bench_step(&mut h, 40, 30, args.step);
    // How the cost grows.
    for e in [10, 20, 80, 160] {
        bench_init(&mut h, e, 10);
    }
    for n in [5, 20, 40] {
        bench_step(&mut h, 40, n, args.step);
    }
    for n in [5, 20, 30, 40] {
        bench_init(&mut h, 40, n);
    }
    bench_phases(&mut h, args.step);
    bench_real(&mut h, &args.blade, args.step);
    let json = to_json(&args, &h.records);
    match &args.json {
        Some(path) => {
            if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
                std::fs::create_dir_all(dir)?;
            }
            std::fs::write(path, json)?;
        }
        None => print!("{json}"),
    }
    Ok(())
}
