//! Timing of `Modes::solve` on the paper's blade (run with `--ignored --nocapture`; nothing
//! is asserted on time).

use std::hint::black_box;
use std::time::Instant;

use rotorblade::structure::fem::{BeamConfig, BeamSection, FeModel, Modes};

fn paper_section() -> BeamSection {
    BeamSection {
        ei: 2215.0,
        gj: 5005.0,
        mass: 2.4867,
        polar_inertia: 2.4867 * 2.457e-5 / (1.06e-3 + 4.927e-3),
        offset: 0.009,
        inertia_difference: 0.0,
    }
}

fn config(elements: usize) -> BeamConfig {
    BeamConfig {
        length: 4.91,
        root_offset: 0.3,
        omega: 44.5,
        pitch: 0.5_f64.to_radians(),
        elements,
    }
}

#[test]
#[ignore = "timing only: run with --ignored --nocapture"]
fn timing_modes_solve() {
    for (elements, modes) in [
        (40, 10),
        (40, 40),
        (100, 10),
        (200, 10),
        (200, 40),
        (400, 10),
    ] {
        let model = FeModel::assemble(&paper_section(), &config(elements)).unwrap();
        let mut best = f64::INFINITY;
        let mut median = Vec::new();
        let reps = if elements >= 200 { 5 } else { 20 };
        for _ in 0..reps {
            let start = Instant::now();
            let mut runs = 0;
            while start.elapsed().as_secs_f64() < 0.02 || runs == 0 {
                black_box(Modes::solve(black_box(&model), modes).unwrap());
                runs += 1;
            }
            let per = start.elapsed().as_secs_f64() / runs as f64;
            best = best.min(per);
            median.push(per);
        }
        median.sort_by(f64::total_cmp);
        println!(
            "{elements:3} elements ({:4} DOFs), {modes:2} modes: median {:.3} ms, min {:.3} ms",
            model.n_dofs(),
            1e3 * median[median.len() / 2],
            1e3 * best
        );
    }
}
