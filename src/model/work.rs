//! Bounded work (ours): the forward-flight calls whose cost grows with their inputs — a
//! communication step, the trim, the linearization — estimate their work from the inputs and
//! refuse before they start (or, for an iteration whose length is not known beforehand, stop)
//! when it passes [`MAX_WORK`], with the estimate and the cap in the message. The measure is
//! a count, not a clock: whether a call is refused does not depend on the machine's speed or
//! load, and every result of a call that is not refused is unchanged.
//!
//! **The unit** is one *load point*: one kept mode at one aerodynamic station in one
//! evaluation of a blade's strip loads (the inner loop of
//! [`crate::flight::FlightResponse`]'s modal forces, which dominates every one of these
//! calls). A blade's load evaluation is `modes × stations` load points (stations: three Gauss
//! points per element).
//!
//! - a communication step of `n` sub-steps of Lawson's Dormand–Prince pair costs
//!   `blades × modes × stations × (1 + 6 n)`: the first stage, then six a sub-step, the
//!   seventh the next one's first ([`crate::numeric::lawson_dp`]); a rejected sub-step costs
//!   its six, and the step is refused before a sub-step that would pass the budget;
//! - one trim revolution of `s` steps costs `modes × stations × 5 s` (four stages and one
//!   sample a step); the trim counts every revolution it runs;
//! - a linearization sample costs its `states + inputs` directional derivatives, four
//!   evaluations each of the rotor's state derivatives and outputs (two load evaluations per
//!   blade), plus the transform's products, `4 (states)³` flops counted as
//!   [`FLOPS_PER_LOAD_POINT`] each, plus the step to the next sample.
//!
//! **Calibration** (the reference machine: 2 cores shared, release build): a load point costs
//! 8–15 ns (measured: 8 ns in the 8-blade Pitt–Peters step of 40 modes, 12 ns in its
//! linearization, 15 ns in the four-blade trim of 10 modes; 120 stations each). [`MAX_WORK`]
//! = 4·10⁸ load points is then 3–6 s, so that a call at the cap, with its set-up (the modes,
//! the section) and another process on the second core, stays within 10 s; the defaults, the
//! four-blade examples and the trims the tests ask for use at most 1.4·10⁸ (the trim at
//! μ = 0.3 with Pitt–Peters inflow).

/// The most load points one call may cost (module documentation).
pub const MAX_WORK: f64 = 4e8;

/// Floating-point operations counted as one load point (the linearization's matrix products;
/// ours: a load point is some 25 multiply-adds with its loads' share, dense products run at
/// about that rate per flop-pair).
pub const FLOPS_PER_LOAD_POINT: f64 = 25.0;

/// One load evaluation of one blade, load points.
pub fn load(modes: usize, stations: usize) -> f64 {
    modes as f64 * stations as f64
}

/// A communication step of `substeps` sub-steps over `blades` blades (none rejected).
pub fn step_pass(blades: usize, modes: usize, stations: usize, substeps: usize) -> f64 {
    blades as f64 * load(modes, stations) * (1.0 + 6.0 * substeps as f64)
}

/// The most sub-steps a communication step over `blades` blades can take within `budget`
/// load points: the inverse of [`step_pass`] (negative when not even the first stage fits).
pub fn substeps_within(blades: usize, modes: usize, stations: usize, budget: f64) -> f64 {
    let first = step_pass(blades, modes, stations, 0);
    ((budget / first - 1.0) / 6.0).floor()
}

/// One trim revolution of `steps` steps of one blade.
pub fn revolution(modes: usize, stations: usize, steps: usize) -> f64 {
    load(modes, stations) * 5.0 * steps as f64
}

/// One linearization sample of `states` states and `inputs` inputs on `blades` blades (the
/// step to the next sample not included).
pub fn linearization_sample(
    blades: usize,
    modes: usize,
    stations: usize,
    states: usize,
    inputs: usize,
) -> f64 {
    let evaluations = 4.0 * (states + inputs) as f64;
    let n = states as f64;
    evaluations * 2.0 * blades as f64 * load(modes, stations)
        + 4.0 * n * n * n / FLOPS_PER_LOAD_POINT
}

/// The refusal's wording: what, its estimate and the cap (three significant digits).
pub fn refused(what: &str, estimate: f64, advice: &str) -> String {
    format!(
        "{what} needs about {estimate:.3e} load-point evaluations, more than the cap of \
         {MAX_WORK:.1e} that keeps a call within 10 s (docs/model.md, \"Bounded work\"); {advice}"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The step's count is the product of its factors (six load evaluations a sub-step and
    /// the first stage).
    #[test]
    fn step_pass_counts_its_factors() {
        assert_eq!(
            step_pass(8, 40, 120, 72),
            8.0 * 40.0 * 120.0 * (1.0 + 6.0 * 72.0)
        );
        assert_eq!(revolution(10, 120, 288), 10.0 * 120.0 * 5.0 * 288.0);
        // The inverse: the budget of 72 sub-steps fits 72, one load point less 71.
        let budget = step_pass(8, 40, 120, 72);
        assert_eq!(substeps_within(8, 40, 120, budget), 72.0);
        assert_eq!(substeps_within(8, 40, 120, budget - 1.0), 71.0);
    }
}
