//! The forward-flight solver's rows of the variable table appended after the initial
//! state's, so that no value reference moves: `solver.substeps`.

use super::{Access, Causality as C, Table, Variability as V};

pub(super) fn variables(t: &mut Table) {
    t.push(
        "solver.substeps",
        C::Parameter,
        V::Fixed,
        "",
        "forward flight: equal sub-steps of every communication step, none refused (0..16384; the error estimate still reported); 0, the default: adaptive sub-steps within solver.tolerance, at most 5 degrees of azimuth each, starting from the size the last step's control proposed",
        Access::Integer(
            |p| p.flight.substeps,
            |p, v| {
                p.flight.substeps = v;
                Ok(())
            },
        ),
    );
}
