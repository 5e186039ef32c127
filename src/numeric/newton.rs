//! Newton's method for F(z) = 0 with a forward-difference Jacobian that is kept while the
//! iteration contracts — the chord method with Jacobian refresh (Shamanskii's method; Kelley,
//! *Solving Nonlinear Equations with Newton's Method*, SIAM 2003, §2.3 for the difference
//! Jacobian and §5.4 for the refresh rule) — and each step scaled down so that no unknown
//! moves more than its bound (a trust region of box shape, ours). A residual that is not
//! finite rejects the point: a trial there counts as no decrease, a difference there is taken
//! backward instead.
//!
//! The residual is expected in scaled form: convergence is ‖F‖∞ ≤ `tolerance`.

use nalgebra::{DMatrix, DVector};

/// How [`solve`] runs.
#[derive(Debug, Clone)]
pub struct Options {
    /// Forward-difference increment of each unknown.
    pub increments: Vec<f64>,
    /// Largest change of each unknown in one step (f64::INFINITY: unbounded).
    pub max_step: Vec<f64>,
    /// Converged when ‖F‖∞ ≤ tolerance.
    pub tolerance: f64,
    /// Most iterations (steps) before giving up.
    pub max_iterations: usize,
    /// The Jacobian is rebuilt when a step reduces ‖F‖∞ by less than this factor (Kelley's
    /// ρ; 0.5 is his default).
    pub refresh: f64,
}

/// A converged (or the last) iterate.
#[derive(Debug, Clone)]
pub struct Solution {
    /// The unknowns.
    pub z: Vec<f64>,
    /// F(z), scaled as the caller returns it.
    pub residual: Vec<f64>,
    /// Steps taken.
    pub iterations: usize,
    /// Jacobians built.
    pub jacobians: usize,
    /// The last Jacobian's factors (to start a related solve with: [`solve_from`]).
    pub lu: Option<Lu>,
}

/// An LU factorisation of a Jacobian.
pub type Lu = nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>;

/// Why [`solve`] stopped without converging.
#[derive(Debug, Clone)]
pub enum Failure<E> {
    /// F could not be evaluated (the caller's error).
    Evaluation(E),
    /// The difference Jacobian is singular at the iterate.
    Singular(Box<Solution>),
    /// `max_iterations` steps did not reach the tolerance.
    NotConverged(Box<Solution>),
}

/// Halvings of a fresh Jacobian's step before the iteration is declared stuck.
const BACKTRACKS: usize = 8;

/// ‖v‖∞, NaN if any entry is (`f64::max` alone would drop it and call a NaN residual
/// converged).
pub(crate) fn norm(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |a, x| {
        if x.is_nan() || a.is_nan() {
            f64::NAN
        } else {
            a.max(x.abs())
        }
    })
}

/// Kelley's sufficient-decrease constant α of the Armijo rule ‖F(z − λd)‖ < (1 − αλ)‖F(z)‖.
const ARMIJO: f64 = 1e-4;

/// Solve F(z) = 0 from `z0`; `f` returns the scaled residual (its length may differ from
/// z's only if the caller's problem is not square, which is refused as singular).
#[cfg(test)]
pub fn solve<E>(
    f: impl FnMut(&[f64]) -> Result<Vec<f64>, E>,
    z0: &[f64],
    opts: &Options,
) -> Result<Solution, Failure<E>> {
    solve_from(f, z0, None, opts)
}

/// [`solve`] starting with the Jacobian factors `lu` of a related problem (kept while they
/// contract, as any Jacobian; rebuilt when they do not).
pub fn solve_from<E>(
    mut f: impl FnMut(&[f64]) -> Result<Vec<f64>, E>,
    z0: &[f64],
    lu: Option<Lu>,
    opts: &Options,
) -> Result<Solution, Failure<E>> {
    let n = z0.len();
    let mut z = z0.to_vec();
    let mut r = f(&z).map_err(Failure::Evaluation)?;
    let mut jacobians = 0;
    let mut lu = lu.filter(|l| l.l().nrows() == n);
    // The factors reach the result only when they are the last Jacobian's.
    let at = |z: &[f64], r: &[f64], iterations, jacobians| Solution {
        z: z.to_vec(),
        residual: r.to_vec(),
        iterations,
        jacobians,
        lu: None,
    };
    for it in 0..=opts.max_iterations {
        let size = norm(&r);
        if size <= opts.tolerance {
            let mut s = at(&z, &r, it, jacobians);
            s.lu = lu;
            return Ok(s);
        }
        if it == opts.max_iterations || !size.is_finite() {
            return Err(Failure::NotConverged(Box::new(at(&z, &r, it, jacobians))));
        }
        let fresh = lu.is_none();
        if fresh {
            if r.len() != n {
                return Err(Failure::Singular(Box::new(at(&z, &r, it, jacobians))));
            }
            let mut j = DMatrix::zeros(n, n);
            for c in 0..n {
                // Forward differences; backward where the forward point is rejected (a
                // non-finite residual: an iterate at the edge of the caller's region).
                let mut column = None;
                for h in [opts.increments[c], -opts.increments[c]] {
                    let mut zc = z.clone();
                    zc[c] += h;
                    let rc = f(&zc).map_err(Failure::Evaluation)?;
                    if rc.iter().all(|v| v.is_finite()) {
                        column = Some((rc, h));
                        break;
                    }
                }
                let Some((rc, h)) = column else {
                    return Err(Failure::Singular(Box::new(at(&z, &r, it, jacobians))));
                };
                for (row, (a, b)) in rc.iter().zip(&r).enumerate() {
                    j[(row, c)] = (a - b) / h;
                }
            }
            jacobians += 1;
            lu = Some(j.lu());
        }
        let Some(mut dz) = lu
            .as_ref()
            .and_then(|lu| lu.solve(&DVector::from_vec(r.clone())))
        else {
            return Err(Failure::Singular(Box::new(at(&z, &r, it, jacobians))));
        };
        let shrink = dz.iter().zip(&opts.max_step).fold(1.0f64, |s, (d, m)| {
            if d.abs() * s > *m { m / d.abs() } else { s }
        });
        dz *= shrink;
        // A fresh Jacobian's step is halved until it reduces ‖F‖ enough (backtracking with
        // the Armijo rule, Kelley §1.6); a kept Jacobian's step that does not is dropped and
        // the Jacobian rebuilt. A trial whose residual is not finite (the caller's way to
        // reject a point) counts as no decrease.
        let mut lambda = 1.0;
        let mut accepted = None;
        for _ in 0..if fresh { BACKTRACKS } else { 1 } {
            let next: Vec<f64> = z
                .iter()
                .zip(dz.iter())
                .map(|(a, d)| a - lambda * d)
                .collect();
            let rn = f(&next).map_err(Failure::Evaluation)?;
            // A NaN norm fails the test: no decrease.
            let rn_size = norm(&rn);
            if rn_size < (1.0 - ARMIJO * lambda) * size {
                accepted = Some((next, rn, rn_size));
                break;
            }
            lambda *= 0.5;
        }
        match accepted {
            Some((next, rn, rn_size)) => {
                if rn_size > opts.refresh * size {
                    lu = None;
                }
                z = next;
                r = rn;
            }
            None if fresh => {
                return Err(Failure::NotConverged(Box::new(at(&z, &r, it, jacobians))));
            }
            None => lu = None,
        }
    }
    unreachable!("the last iteration returns")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts(n: usize) -> Options {
        Options {
            increments: vec![1e-7; n],
            max_step: vec![f64::INFINITY; n],
            tolerance: 1e-12,
            max_iterations: 50,
            refresh: 0.5,
        }
    }

    /// Rosenbrock's system 10(z₂ − z₁²) = 0, 1 − z₁ = 0 (Kelley §5.7's kind of test): the
    /// root (1, 1).
    #[test]
    fn rosenbrock_root() {
        let f = |z: &[f64]| -> Result<Vec<f64>, ()> {
            Ok(vec![10.0 * (z[1] - z[0] * z[0]), 1.0 - z[0]])
        };
        let s = solve(f, &[-1.2, 1.0], &opts(2)).unwrap();
        assert!(
            (s.z[0] - 1.0).abs() < 1e-10 && (s.z[1] - 1.0).abs() < 1e-10,
            "{s:?}"
        );
    }

    /// A linear system converges in one step with one Jacobian.
    #[test]
    fn linear_one_step() {
        let f =
            |z: &[f64]| -> Result<Vec<f64>, ()> { Ok(vec![2.0 * z[0] + z[1] - 3.0, z[0] - z[1]]) };
        let s = solve(f, &[0.0, 0.0], &opts(2)).unwrap();
        assert_eq!(s.jacobians, 1);
        assert!(s.iterations <= 2, "{s:?}");
        assert!((s.z[0] - 1.0).abs() < 1e-9 && (s.z[1] - 1.0).abs() < 1e-9);
    }

    /// The step bound holds: x − 100 = 0 from 0 with steps of at most 10 takes 10 steps.
    #[test]
    fn step_bound() {
        let f = |z: &[f64]| -> Result<Vec<f64>, ()> { Ok(vec![z[0] - 100.0]) };
        let mut o = opts(1);
        o.max_step = vec![10.0];
        let s = solve(f, &[0.0], &o).unwrap();
        assert_eq!(s.iterations, 10);
    }

    /// A NaN residual is never a root.
    #[test]
    fn nan_is_not_converged() {
        let f = |_: &[f64]| -> Result<Vec<f64>, ()> { Ok(vec![f64::NAN]) };
        assert!(matches!(
            solve(f, &[0.0], &opts(1)),
            Err(Failure::NotConverged(_))
        ));
    }

    /// A rejected region (infinite residual past x = 0.5) makes the step backtrack: the
    /// root x = 0.4 of atan(10(x − 0.4)) from 0, whose first Newton step (2.25, bounded to 1)
    /// lands in the region, is found.
    #[test]
    fn rejected_trials_backtrack() {
        let f = |z: &[f64]| -> Result<Vec<f64>, ()> {
            Ok(vec![if z[0] > 0.5 {
                f64::INFINITY
            } else {
                (10.0 * (z[0] - 0.4)).atan()
            }])
        };
        let mut o = opts(1);
        o.max_step = vec![1.0];
        let s = solve(f, &[0.0], &o).unwrap();
        assert!((s.z[0] - 0.4).abs() < 1e-10, "{s:?}");
    }

    /// No root: x² + 1 = 0 is reported as not converged (or singular), never as a root.
    #[test]
    fn no_root() {
        let f = |z: &[f64]| -> Result<Vec<f64>, ()> { Ok(vec![z[0] * z[0] + 1.0]) };
        let mut o = opts(1);
        o.max_step = vec![1.0];
        assert!(solve(f, &[0.5], &o).is_err());
    }
}
