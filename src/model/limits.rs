//! The bounds both shells (the FMI layer and the C API) put around the model's clock and
//! state, in one place: the largest |t| ([`MAX_TIME`]), the check of a start time
//! ([`check_time`]) and of a step's end ([`check_step`]), and the finite-state check after a
//! step ([`Model::non_finite_state`]). Nothing here knows of FMI or C: the caller passes the
//! name its user knows the value by (`startTime`, `start_time`, `h`, …).

use super::{Dynamics, Model, ModelError};
use crate::numeric::short::{Exact, Short};

/// Largest |time| the model accepts, s (ours; about 31 700 years from the epoch): beyond it
/// the clock's resolution (ulp ≥ 1.2e-4 s) cannot hold millisecond steps and Ωt loses its
/// phase. Past it the exact modal step degrades (from t = 0, one step of 1e15 s gives a tip
/// deflection of −3e7 m, one of 1e20 s a NaN state), so a time beyond it is refused, never
/// stepped to.
pub const MAX_TIME: f64 = 1e12;

/// `Ok` if `t` (named `name`) is finite and |t| ≤ [`MAX_TIME`], else the error naming it and
/// its value (every digit: [`Exact`]).
pub fn check_time(name: &str, t: f64) -> Result<(), ModelError> {
    let why = if !t.is_finite() {
        "not finite".to_string()
    } else if t.abs() > MAX_TIME {
        format!("must lie within ±{MAX_TIME:e} s (the model's clock)")
    } else {
        return Ok(());
    };
    Err(ModelError(format!("{name} = {}: {why}", Exact(t))))
}

/// `Ok` if a step of `h` (named `name`) from the time `t` is positive and finite, ends
/// within ±[`MAX_TIME`], and moves the clock (t + h > t: above its resolution at t); else
/// the error naming the step and its value in short form.
pub fn check_step(name: &str, t: f64, h: f64) -> Result<(), ModelError> {
    let end = t + h;
    let why = if !h.is_finite() {
        "not finite".to_string()
    } else if h <= 0.0 {
        "must be positive".to_string()
    } else if end.abs() > MAX_TIME {
        format!(
            "the step from t = {} s ends at {} s, beyond the model's clock (|t| ≤ {MAX_TIME:e} s)",
            Exact(t),
            Exact(end)
        )
    } else if end <= t {
        format!(
            "below the clock's resolution at t = {} s (the time would not move)",
            Exact(t)
        )
    } else {
        return Ok(());
    };
    Err(ModelError(format!("{name} = {}: {why}", Exact(h))))
}

impl Model {
    /// The first part of the dynamic state that is not finite, named with its value in short
    /// form ("q of mode 2 of blade 1 = NaN"), or None when every modal coordinate, modal
    /// velocity and inflow state is finite. A shell checks it after a step: a state that
    /// overflowed is an error, never outputs of NaN reported as a success.
    pub fn non_finite_state(&self) -> Option<String> {
        // One pass over the state's arrays without a branch per value (the check follows
        // every step); the search for the value to name only on failure.
        let blades = self.blades.iter().fold(true, |ok, d| {
            ok & match d {
                Dynamics::Paper(r) => r.state_is_finite(),
                Dynamics::Flight(f) => f.y().iter().all(|x| x.is_finite()),
            }
        });
        let nu = self.inflow.as_ref().map_or([0.0; 3], |d| d.nu);
        if blades & nu.iter().all(|x| x.is_finite()) & self.time.is_finite() {
            return None;
        }
        self.name_non_finite_state()
    }

    /// The search of [`Model::non_finite_state`] for the value to name (out of line).
    #[cold]
    #[inline(never)]
    fn name_non_finite_state(&self) -> Option<String> {
        for (b, d) in self.blades.iter().enumerate() {
            for i in 0..d.n_modes() {
                let (q, v) = d.pair(i);
                for (what, x) in [("q", q), ("q_dot", v)] {
                    if !x.is_finite() {
                        return Some(format!(
                            "{what} of mode {} of blade {} = {}",
                            i + 1,
                            b + 1,
                            Short(x)
                        ));
                    }
                }
            }
        }
        let nu = self.inflow.as_ref().map_or([0.0; 3], |d| d.nu);
        if let Some(j) = (0..3).find(|&j| !nu[j].is_finite()) {
            return Some(format!("inflow state {} = {}", j + 1, Short(nu[j])));
        }
        (!self.time.is_finite()).then(|| format!("time = {}", Short(self.time)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_beyond_the_clock_are_refused_by_name_in_short_form() {
        assert!(check_time("start_time", MAX_TIME).is_ok());
        assert!(check_time("start_time", -MAX_TIME).is_ok());
        let e = check_time("start_time", 1e300).unwrap_err().0;
        assert!(e.starts_with("start_time = 1e300: "), "{e}");
        assert!(e.contains("±1e12 s"), "{e}");
        assert_eq!(
            check_time("t", f64::NAN).unwrap_err().0,
            "t = NaN: not finite"
        );
    }

    #[test]
    fn steps_past_the_clock_or_below_its_resolution_are_refused() {
        assert!(check_step("h", 0.0, 1e-3).is_ok());
        assert!(check_step("h", 0.0, MAX_TIME).is_ok());
        let e = check_step("h", 0.0, 1e15).unwrap_err().0;
        assert!(e.starts_with("h = 1e15: "), "{e}");
        assert!(e.contains("ends at 1e15 s"), "{e}");
        assert!(check_step("h", MAX_TIME, 1.0).is_err());
        // One ulp of 1e11 is 1.5e-5 s: a 1 µs step would not move the clock.
        let e = check_step("h", 1e11, 1e-6).unwrap_err().0;
        assert!(e.contains("resolution at t = 1e11 s"), "{e}");
        for h in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(check_step("h", 0.0, h).is_err(), "{h}");
        }
    }
}
