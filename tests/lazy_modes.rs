//! Issue 14: initialization solves the kept modes only; the other reported ones are solved on
//! first read. Against a direct solve of every reported mode (the path before): the reported
//! frequencies and kinds are that solve's, and the kept modes agree with its lowest ones to
//! round-off (the model's results move by round-off only).

use rotorblade::model::{Inputs, Model, Parameters};
use rotorblade::structure::fem::{ModeKind, Modes};

#[test]
fn reported_modes_are_a_full_solve_and_the_kept_ones_agree_with_it() {
    let m = Model::new(Parameters::default(), Inputs::default(), 0.0).expect("model");
    assert_eq!(m.modes().len(), m.params().modes as usize);
    let full = Modes::solve(m.fe(), 40).expect("full solve");
    let copy = m.clone();
    let reported = m.reported_modes().expect("reported");
    assert_eq!(reported.frequencies, full.frequencies);
    assert_eq!(reported.kinds, full.kinds);
    // A copy made before the first read shares the solve.
    assert!(std::ptr::eq(copy.reported_modes().expect("copy"), reported));
    let mut worst: f64 = 0.0;
    for i in 0..m.modes().len() {
        let (a, b) = (m.modes().shapes.column(i), full.shapes.column(i));
        worst = worst.max((a - b).amax() / b.amax());
        assert!((m.modes().frequencies[i] / full.frequencies[i] - 1.0).abs() < 1e-14);
    }
    println!("kept shapes vs the 40-mode solve: {worst:.1e}");
    assert!(worst < 1e-13, "{worst}");
    assert_eq!(
        m.kind_frequencies(ModeKind::Torsion)[2],
        full.nth(ModeKind::Torsion, 3).unwrap()
    );
}
