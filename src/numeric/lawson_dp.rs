//! Lawson's integrating-factor form of the Dormand–Prince 5(4) pair for the forced modal
//! oscillators of [`super::lawson`], `y' = A y + g(t, y)` with A block-diagonal in damped
//! 2 × 2 oscillators, and its adaptive advance over one communication step.
//!
//! **The scheme.** Dormand & Prince's pair (J. R. Dormand, P. J. Prince, "A family of
//! embedded Runge–Kutta formulae", J. Comp. Appl. Math. 6 (1980) 19–26; the tableau of
//! Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.5, Table 5.2) applied, as Lawson's
//! generalized RK (J. D. Lawson, SIAM J. Numer. Anal. 4 (1967) 372–380), to
//! v = e^{−A(t−tₙ)} y and written back in y (E(τ) = e^{τhA}, the exact propagator):
//!
//! ```text
//! Kᵢ = g(tₙ + cᵢh, Yᵢ),   Yᵢ = E(cᵢ) yₙ + h Σⱼ aᵢⱼ E(cᵢ − cⱼ) Kⱼ,
//! yₙ₊₁ = E(1) yₙ + h Σⱼ bⱼ E(1 − cⱼ) Kⱼ,   yₙ₊₁ − ŷₙ₊₁ = h Σⱼ (bⱼ − b̂ⱼ) E(1 − cⱼ) Kⱼ.
//! ```
//!
//! The seventh stage is at yₙ₊₁ itself (bⱼ = a₇ⱼ, "first same as last"): K₇ of a sub-step
//! is K₁ of the next, so an accepted sub-step costs six evaluations of g and no stage is
//! evaluated twice. The oscillators are propagated exactly (no stability limit from the
//! highest mode); the forcing is integrated to fifth order, the solution advanced with the
//! fifth-order weights (local extrapolation, HNW I §II.4), and the difference to the
//! embedded fourth-order one is the error estimate — from the stages already evaluated.
//! The estimate is relative to ‖yₙ₊₁‖∞, as the step doubling it replaces ([`super::lawson`]).
//!
//! **The step-size control** (HNW I §II.4, Eq. 4.13; the constants ours, within the ranges
//! given there): the next sub-step h·min(5, max(0.2, 0.9 (tol/err)^{1/5})), no growth
//! right after a rejection. A communication step of length H is cut into n = ⌈H/h⌉ equal
//! sub-steps from the size carried over from the last accepted sub-step (the caller keeps
//! it as state); a rejected sub-step re-cuts what is left of the step by the reduced size.
//! Equal sub-steps of one size reuse the propagators ([`CACHE`] sizes kept).

use super::lawson::{NonFinite, propagator};

/// The nodes cᵢ.
const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];

/// The coefficients aᵢⱼ, row i (0-based) holding j < i.
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];

/// bⱼ − b̂ⱼ (the fifth-order weights, row 7 of A, minus the embedded fourth-order ones).
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Stages of g per accepted or rejected sub-step (the first is the previous one's last).
pub const STAGES_PER_SUBSTEP: usize = 6;

/// Sub-step sizes whose propagators are kept.
const CACHE: usize = 4;

/// The controller's constants (module documentation).
const SAFETY: f64 = 0.9;
const GROW_MAX: f64 = 5.0;
const SHRINK_MAX: f64 = 0.2;

/// The propagators of one sub-step size: `e[k]` for the fraction `taus[k]` of it.
#[derive(Debug, Clone, PartialEq)]
struct Propagators {
    h: u64,
    taus: Vec<f64>,
    e: Vec<Vec<[f64; 4]>>,
    /// Index into `e` of E(cᵢ − cⱼ) (`None`: aᵢⱼ = 0 or the identity τ = 0).
    stage: [[Option<usize>; 7]; 7],
    /// E(cᵢ) and E(1 − cⱼ).
    node: [Option<usize>; 7],
    rest: [Option<usize>; 7],
}

impl Propagators {
    fn new(w: &[f64], zeta: f64, h: f64) -> Propagators {
        let mut p = Propagators {
            h: h.to_bits(),
            taus: Vec::new(),
            e: Vec::new(),
            stage: [[None; 7]; 7],
            node: [None; 7],
            rest: [None; 7],
        };
        let index = |tau: f64, p: &mut Propagators| {
            if tau.abs() < 1e-14 {
                return None;
            }
            if let Some(k) = p.taus.iter().position(|&t| (t - tau).abs() < 1e-14) {
                return Some(k);
            }
            p.taus.push(tau);
            p.e.push(w.iter().map(|&wi| propagator(wi, zeta, tau * h)).collect());
            Some(p.taus.len() - 1)
        };
        for i in 0..7 {
            p.node[i] = index(C[i], &mut p);
            p.rest[i] = index(1.0 - C[i], &mut p);
            for j in 0..i {
                if A[i][j] != 0.0 {
                    p.stage[i][j] = index(C[i] - C[j], &mut p);
                }
            }
        }
        p
    }
}

/// `out (+)= s · E x` for the block propagators `e` (None: E = I); x, out interleaved pairs,
/// then the plain components (E = I on them).
fn apply_add(e: Option<&[[f64; 4]]>, s: f64, x: &[f64], out: &mut [f64], add: bool) {
    let pairs = e.map_or(0, <[_]>::len);
    if let Some(e) = e {
        for (i, m) in e.iter().enumerate() {
            let (a, b) = (x[2 * i], x[2 * i + 1]);
            let (u, v) = (s * (m[0] * a + m[1] * b), s * (m[2] * a + m[3] * b));
            if add {
                out[2 * i] += u;
                out[2 * i + 1] += v;
            } else {
                out[2 * i] = u;
                out[2 * i + 1] = v;
            }
        }
    }
    for (o, xi) in out[2 * pairs..].iter_mut().zip(&x[2 * pairs..]) {
        *o = if add { *o + s * xi } else { s * xi };
    }
}

/// How a communication step is cut into sub-steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Control {
    /// The relative local error accepted per sub-step.
    pub tolerance: f64,
    /// Fixed: this many equal sub-steps, none refused (0: adaptive).
    pub fixed: usize,
    /// The largest sub-step, s (the caller's bound; infinite for none).
    pub max_substep: f64,
    /// The most sub-steps one communication step may take.
    pub max_substeps: usize,
    /// The most evaluations of g one communication step may spend (its work cap).
    pub max_evaluations: usize,
}

/// What an advance did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Advanced {
    /// The largest error estimate of the accepted sub-steps, relative to ‖y‖∞.
    pub error: f64,
    /// The sub-step size the next communication step starts from (adaptive; the fixed
    /// mode returns the size it took).
    pub next: f64,
    /// Evaluations of g.
    pub evaluations: usize,
    /// Accepted and rejected sub-steps.
    pub accepted: usize,
    pub rejected: usize,
}

/// Why an advance stopped (y is then not a result).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Failure {
    /// A value stopped being finite.
    NonFinite(NonFinite),
    /// The tolerance needs more than `max_substeps` sub-steps; the last estimate.
    Tolerance { substeps: usize, error: f64 },
    /// The next sub-step would pass `max_evaluations`: the evaluations spent and asked.
    Work { evaluations: usize, substeps: usize },
}

/// The stepper of a set of oscillators and plain first-order components.
#[derive(Debug, Clone, PartialEq)]
pub struct LawsonDp54 {
    w: Vec<f64>,
    zeta: f64,
    plain: usize,
    cache: Vec<Propagators>,
    /// The stages K₁…K₇ (expanded: (0, f₀, 0, f₁, …, plain)), the stage state, the result.
    k: Vec<Vec<f64>>,
    f: Vec<f64>,
    ys: Vec<f64>,
    next: Vec<f64>,
}

impl LawsonDp54 {
    /// Oscillators of circular frequencies `w` (> 0) and damping ratio `zeta`, followed by
    /// `plain` components y' = g(t, y) (the classical Dormand–Prince pair on them).
    pub fn new(w: Vec<f64>, zeta: f64, plain: usize) -> LawsonDp54 {
        let m = 2 * w.len() + plain;
        LawsonDp54 {
            f: vec![0.0; w.len() + plain],
            w,
            zeta,
            plain,
            cache: Vec::new(),
            k: vec![vec![0.0; m]; 7],
            ys: vec![0.0; m],
            next: vec![0.0; m],
        }
    }

    fn propagators(&mut self, h: f64) -> usize {
        if let Some(i) = self.cache.iter().position(|p| p.h == h.to_bits()) {
            return i;
        }
        if self.cache.len() == CACHE {
            self.cache.remove(0);
        }
        self.cache.push(Propagators::new(&self.w, self.zeta, h));
        self.cache.len() - 1
    }

    /// g at (t, y) into stage `k` (expanded), checked for finite values.
    fn eval(
        &mut self,
        t: f64,
        stage: usize,
        from_ys: bool,
        y: &[f64],
        force: &mut impl FnMut(f64, &[f64], &mut [f64]),
    ) -> Result<(), NonFinite> {
        let n = self.w.len();
        force(t, if from_ys { &self.ys } else { y }, &mut self.f);
        if let Some(index) = self.f.iter().position(|v| !v.is_finite()) {
            return Err(NonFinite {
                in_force: true,
                index,
                value: self.f[index],
                time: t,
            });
        }
        let k = &mut self.k[stage];
        for i in 0..n {
            k[2 * i] = 0.0;
            k[2 * i + 1] = self.f[i];
        }
        k[2 * n..].copy_from_slice(&self.f[n..]);
        Ok(())
    }

    /// One sub-step from (t, y) to `t_end` = t + h, K₁ in stage 0; the result in
    /// `self.next`, K₇ in stage 6; returns the relative error estimate.
    fn attempt(
        &mut self,
        t: f64,
        h: f64,
        t_end: f64,
        y: &[f64],
        force: &mut impl FnMut(f64, &[f64], &mut [f64]),
    ) -> Result<f64, NonFinite> {
        let pi = self.propagators(h);
        for i in 1..7 {
            {
                let p = &self.cache[pi];
                let e_of = |k: Option<usize>| k.map(|k| &p.e[k][..]);
                let ys = &mut self.ys;
                apply_add(e_of(p.node[i]), 1.0, y, ys, false);
                for (j, &a) in A[i][..i].iter().enumerate() {
                    if a != 0.0 {
                        apply_add(e_of(p.stage[i][j]), h * a, &self.k[j], ys, true);
                    }
                }
            }
            if i == 6 {
                self.next.copy_from_slice(&self.ys);
                if let Some(index) = self.next.iter().position(|v| !v.is_finite()) {
                    return Err(NonFinite {
                        in_force: false,
                        index,
                        value: self.next[index],
                        time: t_end,
                    });
                }
            }
            let tau = if C[i] == 1.0 { t_end } else { t + C[i] * h };
            self.eval(tau, i, true, y, force)?;
        }
        // The estimate h Σ eⱼ E(1 − cⱼ) Kⱼ, into ys.
        let p = &self.cache[pi];
        let ys = &mut self.ys;
        ys.iter_mut().for_each(|v| *v = 0.0);
        for (j, &ej) in E.iter().enumerate() {
            if ej != 0.0 {
                apply_add(p.rest[j].map(|k| &p.e[k][..]), h * ej, &self.k[j], ys, true);
            }
        }
        let diff = ys.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let scale = self.next.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        Ok(if scale > 0.0 {
            diff / scale
        } else if diff > 0.0 {
            f64::INFINITY
        } else {
            0.0
        })
    }

    /// Advance `y` from `t` over `h` under `control`, the adaptive sub-steps starting from
    /// the size `carried` (≤ 0 or not finite: from `control.max_substep`, or one sub-step).
    /// `force(t, y, f)` writes the modal forces, then the plain components' derivatives.
    /// On failure `y` is not a result.
    pub fn advance(
        &mut self,
        t: f64,
        h: f64,
        y: &mut [f64],
        force: &mut impl FnMut(f64, &[f64], &mut [f64]),
        control: &Control,
        carried: f64,
    ) -> Result<Advanced, Failure> {
        let adaptive = control.fixed == 0;
        let bound = control.max_substep.min(h);
        let mut size = if adaptive && carried.is_finite() && carried > 0.0 {
            carried.min(bound)
        } else {
            bound
        };
        let cut = |length: f64, size: f64| {
            if adaptive {
                (length / size).ceil().max(1.0)
            } else {
                control.fixed as f64
            }
        };
        // The current cut: `count` sub-steps of `length / count` from `start`.
        let (mut start, mut length) = (t, h);
        let mut count = cut(length, size);
        let mut index = 0usize;
        let mut out = Advanced {
            error: 0.0,
            next: size,
            evaluations: 0,
            accepted: 0,
            rejected: 0,
        };
        let mut grow = GROW_MAX;
        let too_many =
            |count: f64, out: &Advanced| count as usize + out.accepted > control.max_substeps;
        if count > control.max_substeps as f64 {
            return Err(Failure::Tolerance {
                substeps: count as usize,
                error: f64::NAN,
            });
        }
        if control.max_evaluations < 1 + STAGES_PER_SUBSTEP {
            return Err(Failure::Work {
                evaluations: 0,
                substeps: count as usize,
            });
        }
        self.eval(t, 0, false, y, force)
            .map_err(Failure::NonFinite)?;
        out.evaluations = 1;
        while (index as f64) < count {
            if out.evaluations + STAGES_PER_SUBSTEP > control.max_evaluations {
                return Err(Failure::Work {
                    evaluations: out.evaluations,
                    substeps: out.accepted + (count as usize - index),
                });
            }
            let hs = length / count;
            let tk = start + index as f64 * hs;
            let t_end = if index + 1 == count as usize {
                start + length
            } else {
                start + (index + 1) as f64 * hs
            };
            let err = self
                .attempt(tk, hs, t_end, y, force)
                .map_err(Failure::NonFinite)?;
            out.evaluations += STAGES_PER_SUBSTEP;
            if !adaptive || err <= control.tolerance {
                y.copy_from_slice(&self.next);
                self.k.swap(0, 6);
                out.accepted += 1;
                out.error = out.error.max(err);
                index += 1;
                let fac = if err > 0.0 {
                    SAFETY * (control.tolerance / err).powf(0.2)
                } else {
                    GROW_MAX
                };
                out.next = (hs * fac.clamp(SHRINK_MAX, grow)).min(control.max_substep);
                grow = GROW_MAX;
                if !adaptive {
                    out.next = hs;
                }
                continue;
            }
            // Rejected: what is left of the step, re-cut by the reduced size.
            out.rejected += 1;
            let fac = if err.is_finite() {
                SAFETY * (control.tolerance / err).powf(0.2)
            } else {
                SHRINK_MAX
            };
            size = hs * fac.clamp(SHRINK_MAX, 1.0);
            grow = 1.0;
            start = tk;
            length -= index as f64 * hs;
            index = 0;
            count = cut(length, size);
            if too_many(count, &out) {
                return Err(Failure::Tolerance {
                    substeps: count as usize + out.accepted,
                    error: err,
                });
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests;
