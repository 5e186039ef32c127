//! `aero.damping`: the blade's own flap velocity in the inflow (ours; the paper leaves it
//! out). With u_p → u_p + ẇ in Eq. 21 the lift gains F_d = −k u_t ẇ (k = ½ρca) and the
//! torque arm·F_d, so the modal equations couple through an aerodynamic damping matrix
//!
//! ```text
//! q̈ + (D + C₀ + V∞ sin ψ · C₁) q̇ + Ω_d² q = P(t),
//! C₀ᵢⱼ = k ∫ Ω(r₀ + x) φ_wⱼ (φ_wᵢ + arm φ_θᵢ) dx,   C₁ᵢⱼ = k ∫ φ_wⱼ (φ_wᵢ + arm φ_θᵢ) dx,
//! ```
//!
//! D = diag(2ζωᵢ), Ω_d = diag(ωᵢ), ψ = Ωt + ψ₀. The constant part is integrated exactly (the
//! matrix exponential of the coupled system with its forcing, including the polynomial
//! forcing of inputs moving along their rates, [`AeroDamping::prepare_polynomial`]); the
//! periodic part, of relative size V∞/(Ω(r₀ + l)) ≈ 0.2 % for the Bo 105 at V∞ = 0.5 m/s, by
//! the exponential midpoint rule (sin ψ frozen at the step's midpoint, to second order in
//! V∞C₁h through the first and second derivative terms of the exponential, from Van Loan's
//! block-triangular exponential). With V∞ = 0 the stepping is exact at any step size, held
//! or moving inputs alike.
//!
//! With V∞ ≠ 0 it is not exact: second order in h (the frozen sin ψ). Measured (ours),
//! default blade, 0.1 s, one step per host step, relative error of tip.theta_dot against the
//! same run at h = 0.05 ms: V∞ = 5 m/s: 3.0e-6 at h = 1 ms, 1.1e-5 at 2 ms; V∞ = 10: 1.3e-5
//! at 1 ms (6.0e-5 with the first-order term alone), 3.0e-2 at 20 ms; V∞ = 20: 6.0e-5;
//! V∞ = 40: 4.9e-4 at 1 ms (about V∞²h²). So the host's step would show in the result.
//!
//! **Sub-steps.** Each communication step is therefore split into n equal sub-steps
//! ([`AeroDamping::substeps`]), n the least for which the step-doubling estimate of one
//! sub-step's local error ([`AeroDamping::error_estimate`]: the propagator of one sub-step
//! against two of half the size, largest over the phase, relative to the state in the energy
//! scaling) meets `solver.tolerance`. The estimate is a function of (h, V∞) only, found once
//! and remembered with the propagators of its sub-step, so a constant host step and gust cost
//! no rebuilds; with V∞ = 0 it is one sub-step, the exact stepping as before. Measured (ours),
//! V∞ = 10 m/s moving at 5 m/s², the collective at 0.2 rad/s, 0.2 s, against RK4 on the
//! modal equations at 5 µs (src/response/step_size_tests.rs): at the default tolerance 10⁻⁷
//! the sub-step is 0.17 ms and one 20 ms step and twenty 1 ms steps both land within
//! 3.2·10⁻⁶ of the peak tip θ̇ (7.9·10⁻² for the 20 ms step as one step); at 10⁻¹⁰, 3.2·10⁻⁸
//! (the error goes as tol^(2/3), the rule's order). The estimate exceeds the actual local
//! error by a factor 4 to 50 over sub-steps of 0.2 to 4 ms.
//!
//! The quasi-static residual of the truncated modes is not damped (it carries no velocity).

use super::GAUSS5;
use crate::numeric::short::Short;
use crate::structure::fem::FeModel;
use nalgebra::{DMatrix, DVector, SVector};

/// The aerodynamic damping of the kept modes and its step propagators.
#[derive(Debug, Clone)]
pub struct AeroDamping {
    n: usize,
    /// C₀ and C₁ (for unit V∞).
    c0: DMatrix<f64>,
    c1: DMatrix<f64>,
    /// Span integrals of the damping lift per unit q̇ⱼ: k∫u φ_wⱼ, k∫x u φ_wⱼ (u = Ω(r₀+x)),
    /// and for unit V∞ sin ψ: k∫φ_wⱼ, k∫x φ_wⱼ.
    lift0: DVector<f64>,
    moment0: DVector<f64>,
    lift1: DVector<f64>,
    moment1: DVector<f64>,
    /// Cached propagators for the step `h`.
    h: f64,
    e0: DMatrix<f64>,
    e1: DMatrix<f64>,
    /// The second-order term: exp(h(A + sA₁)) = E₀ + sE₁ + s²E₂ + O(s³).
    e2: DMatrix<f64>,
    /// Γ for the forcing mₖ zⱼ: [k][j], 2N × 5; and their V∞ sin ψ derivatives.
    g0: Vec<DMatrix<f64>>,
    g1: Vec<DMatrix<f64>>,
    g2: Vec<DMatrix<f64>>,
    /// Γ for the forcing mₖ τⁿ zⱼ, n = 1…3 (inputs moving along their rates): [k][j][n − 1],
    /// built for the step `h` on the first interpolated step (empty until then).
    gp: Vec<DMatrix<f64>>,
    /// Scratch state (no allocation per step).
    x: DVector<f64>,
    xn: DVector<f64>,
    /// The last sub-step count chosen: (communication step, gust bound, tolerance, count).
    split: (f64, f64, f64, usize),
}

/// Phases ψ at which the sub-step's error estimate is evaluated (its largest value counts):
/// the error is a trigonometric polynomial in ψ of degree ≤ 4 (s² in each of two half steps),
/// so 32 samples find its maximum to within a few per cent.
const PHASES: usize = 32;

/// Most sub-steps of one communication step before the step is refused (as forward flight).
pub(crate) const MAX_SUBSTEPS: usize = 1 << 14;

impl AeroDamping {
    /// Build the damping matrices of `shapes` (free DOFs × N) on `fe`.
    pub fn new(fe: &FeModel, shapes: &[DVector<f64>], k: f64, arm: f64) -> AeroDamping {
        let n = shapes.len();
        let c = &fe.config;
        let mut c0 = DMatrix::zeros(n, n);
        let mut c1 = DMatrix::zeros(n, n);
        let (mut lift0, mut moment0) = (DVector::zeros(n), DVector::zeros(n));
        let (mut lift1, mut moment1) = (DVector::zeros(n), DVector::zeros(n));
        let mut w = vec![0.0; n];
        let mut g = vec![0.0; n];
        for e in 0..fe.mesh.n_elements() {
            let xa = fe.mesh.nodes()[e];
            let h = fe.mesh.length_of(e);
            for &(xi, wt) in &GAUSS5 {
                let x = xa + xi * h;
                let dx = wt * h;
                for (j, phi) in shapes.iter().enumerate() {
                    let (wv, _, th) = fe.interpolate(phi, x);
                    w[j] = wv;
                    g[j] = wv + arm * th;
                }
                let u = c.omega * (c.root_offset + x);
                for i in 0..n {
                    for j in 0..n {
                        c0[(i, j)] += dx * k * u * w[j] * g[i];
                        c1[(i, j)] += dx * k * w[j] * g[i];
                    }
                    lift0[i] += dx * k * u * w[i];
                    moment0[i] += dx * k * x * u * w[i];
                    lift1[i] += dx * k * w[i];
                    moment1[i] += dx * k * x * w[i];
                }
            }
        }
        AeroDamping {
            n,
            c0,
            c1,
            lift0,
            moment0,
            lift1,
            moment1,
            h: f64::NAN,
            e0: DMatrix::zeros(0, 0),
            e1: DMatrix::zeros(0, 0),
            e2: DMatrix::zeros(0, 0),
            g0: Vec::new(),
            g1: Vec::new(),
            g2: Vec::new(),
            gp: Vec::new(),
            x: DVector::zeros(2 * n),
            xn: DVector::zeros(2 * n),
            split: (f64::NAN, f64::NAN, f64::NAN, 1),
        }
    }

    fn system(&self, w: &[f64], zeta: f64) -> DMatrix<f64> {
        let n = self.n;
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
            a[(n + i, i)] = -w[i] * w[i];
            a[(n + i, n + i)] = -2.0 * zeta * w[i];
        }
        let mut blk = a.view_mut((n, n), (n, n));
        blk -= &self.c0;
        a
    }

    /// The periodic part A₁ of the system matrix per unit V∞ sin ψ: −C₁ on the velocities.
    fn periodic_system(&self) -> DMatrix<f64> {
        let n = self.n;
        let mut a1 = DMatrix::zeros(2 * n, 2 * n);
        let mut blk = a1.view_mut((n, n), (n, n));
        blk -= &self.c1;
        a1
    }

    /// The homogeneous propagator's expansion exp(h(A + sA₁)) = E₀ + sE₁ + s²E₂ + O(s³),
    /// from Van Loan's block-triangular exponential of [[A, A₁, 0], [0, A, A₁], [0, 0, A]]
    /// (C. F. Van Loan, "Computing integrals involving the matrix exponential", IEEE Trans.
    /// Autom. Control 23 (1978) 395–404), as [`AeroDamping::prepare`] builds it with the
    /// forcing.
    fn expansion(a: &DMatrix<f64>, a1: &DMatrix<f64>, h: f64) -> [DMatrix<f64>; 3] {
        let d = a.nrows();
        let mut big = DMatrix::zeros(3 * d, 3 * d);
        for blk in [0, d, 2 * d] {
            big.view_mut((blk, blk), (d, d)).copy_from(a);
        }
        big.view_mut((0, d), (d, d)).copy_from(a1);
        big.view_mut((d, 2 * d), (d, d)).copy_from(a1);
        let ex = (big * h).exp();
        [0, d, 2 * d].map(|c| ex.view((0, c), (d, d)).into_owned())
    }

    /// The local error of one step of `h` at gust amplitude `v`, relative to the state, by
    /// step doubling on the homogeneous propagator (Hairer, Nørsett & Wanner, *Solving ODEs
    /// I*, §II.4): the rule's step M_h(ψ) = E₀ + s E₁ + s² E₂ with s = v sin ψ at the step's
    /// midpoint, against two half steps M_{h/2}(ψ + Ωh/2)·M_{h/2}(ψ). The rule's local error is
    /// O(h³), so the halves carry a quarter of the full step's and the difference three
    /// quarters: the estimate is 4/3 of it. Measured in the energy scaling S = diag(ωᵢ, 1)
    /// (the displacement ωᵢqᵢ and the velocity q̇ᵢ of every mode on one footing) as the induced
    /// max-norm ‖S ΔM S⁻¹‖∞, largest over [`PHASES`] phases ψ: the sub-step's error is at most
    /// this times ‖S x‖∞ whatever the state and the phase. The forcing enters the step through
    /// the same frozen periodic damping and is covered by the same relative bound on the
    /// response it drives.
    pub(super) fn error_estimate(&self, h: f64, v: f64, w: &[f64], zeta: f64, omega: f64) -> f64 {
        let n = self.n;
        let a = self.system(w, zeta);
        let a1 = self.periodic_system();
        let full = Self::expansion(&a, &a1, h);
        let half = Self::expansion(&a, &a1, h / 2.0);
        let at = |e: &[DMatrix<f64>; 3], s: f64| &e[0] + &e[1] * s + &e[2] * (s * s);
        // S ΔM S⁻¹: row i scaled by Sᵢ, column j by 1/Sⱼ.
        let scale = |i: usize| if i < n { w[i] } else { 1.0 };
        let mut worst: f64 = 0.0;
        for k in 0..PHASES {
            let psi = std::f64::consts::TAU * k as f64 / PHASES as f64;
            let s = |frac: f64| v * (psi + omega * h * frac).sin();
            let m_full = at(&full, s(0.5));
            let m_pair = at(&half, s(0.75)) * at(&half, s(0.25));
            let d = m_full - m_pair;
            for i in 0..2 * n {
                let row: f64 = (0..2 * n)
                    .map(|j| d[(i, j)].abs() * scale(i) / scale(j))
                    .sum();
                worst = worst.max(row);
            }
        }
        4.0 / 3.0 * worst
    }

    /// The number of equal sub-steps of the communication step `h` whose error estimate
    /// ([`AeroDamping::error_estimate`]) at gust amplitudes up to `v` meets `tolerance`: one
    /// when `v` = 0 (the stepping is exact), else grown by the cube root of the estimate's
    /// excess (the local error is O(h³)) until it meets it. Remembered for the last (h, v,
    /// tolerance):
    /// a constant host step and gust cost one choice. A function of (h, v) and the model
    /// alone, never of the state, so that a restored FMU state repeats the run to the bit.
    #[allow(clippy::too_many_arguments)]
    pub fn substeps(
        &mut self,
        h: f64,
        v: f64,
        w: &[f64],
        zeta: f64,
        omega: f64,
        tolerance: f64,
    ) -> Result<usize, String> {
        if v == 0.0 {
            self.split = (h, v, tolerance, 1);
            return Ok(1);
        }
        let (ch, cv, ct, cn) = self.split;
        if cv == v && ct == tolerance && (h - ch).abs() <= 1e-12 * h.abs() {
            return Ok(cn);
        }
        let mut n = 1usize;
        loop {
            let est = self.error_estimate(h / n as f64, v, w, zeta, omega);
            if est <= tolerance {
                break;
            }
            if !est.is_finite() || n >= MAX_SUBSTEPS {
                return Err(format!(
                    "the error estimate {} of {n} sub-steps still exceeds solver.tolerance \
                     = {} (at most {MAX_SUBSTEPS} sub-steps)",
                    Short(est),
                    Short(tolerance)
                ));
            }
            // Aim 10 % below the tolerance, at least one more sub-step.
            let grow = (est / (0.9 * tolerance)).cbrt();
            n = ((n as f64 * grow).ceil() as usize)
                .max(n + 1)
                .min(MAX_SUBSTEPS);
        }
        self.split = (h, v, tolerance, n);
        Ok(n)
    }

    /// The sub-step count of the last communication step (one when exact).
    #[cfg(test)]
    pub(super) fn last_substeps(&self) -> usize {
        self.split.3
    }

    /// Build the propagators for step `h` (when `h` changes).
    #[allow(clippy::needless_range_loop)]
    pub fn prepare(&mut self, h: f64, w: &[f64], zeta: f64, omega: f64, modal_load: &[[f64; 3]]) {
        if (h - self.h).abs() <= 1e-12 * h.abs() {
            return;
        }
        let n = self.n;
        let m = 2 * n + 5;
        let a = self.system(w, zeta);
        let az = super::z_generator(omega);
        let a1 = self.periodic_system();
        self.g0.clear();
        self.g1.clear();
        self.g2.clear();
        self.gp.clear();
        for k in 0..3 {
            for &zj in &super::FORCED {
                // [[A, B mₖ eⱼᵀ], [0, A_z]] on the diagonal three times, A₁ on the two
                // superdiagonal blocks: the exponential's block (0, 1) is the first and block
                // (0, 2) the second derivative term in s of exp(h(A + sA₁)) (Van Loan).
                let mut big = DMatrix::zeros(3 * m, 3 * m);
                for blk in [0, m, 2 * m] {
                    big.view_mut((blk, blk), (2 * n, 2 * n)).copy_from(&a);
                    big.view_mut((blk + 2 * n, blk + 2 * n), (5, 5))
                        .copy_from(&az);
                    for i in 0..n {
                        big[(blk + n + i, blk + 2 * n + zj)] = modal_load[i][k];
                    }
                }
                big.view_mut((0, m), (2 * n, 2 * n)).copy_from(&a1);
                big.view_mut((m, 2 * m), (2 * n, 2 * n)).copy_from(&a1);
                let ex = (big * h).exp();
                if self.g0.is_empty() {
                    self.e0 = ex.view((0, 0), (2 * n, 2 * n)).into_owned();
                    self.e1 = ex.view((0, m), (2 * n, 2 * n)).into_owned();
                    self.e2 = ex.view((0, 2 * m), (2 * n, 2 * n)).into_owned();
                }
                self.g0.push(ex.view((0, 2 * n), (2 * n, 5)).into_owned());
                self.g1
                    .push(ex.view((0, m + 2 * n), (2 * n, 5)).into_owned());
                self.g2
                    .push(ex.view((0, 2 * m + 2 * n), (2 * n, 5)).into_owned());
            }
        }
        self.h = h;
    }

    /// Build Γ for the polynomial forcings mₖ τⁿ zⱼ (n = 1…3) of the prepared step: the
    /// exponential of the coupled system driven by the chain uₘ = τᵐ/m!·z (u̇ₘ = uₘ₋₁ + A_z uₘ)
    /// with n!·(uₙ)ⱼ, the block from z(t₀) = u₀(0) to x(h) (as `forced_block` for one mode).
    #[allow(clippy::needless_range_loop)]
    pub fn prepare_polynomial(
        &mut self,
        w: &[f64],
        zeta: f64,
        omega: f64,
        modal_load: &[[f64; 3]],
    ) {
        if !self.gp.is_empty() {
            return;
        }
        let n = self.n;
        let a = self.system(w, zeta);
        let az = super::z_generator(omega);
        for k in 0..3 {
            for &zj in &super::FORCED {
                for deg in 1..=3usize {
                    let dim = 2 * n + 5 * (deg + 1);
                    let mut big = DMatrix::zeros(dim, dim);
                    big.view_mut((0, 0), (2 * n, 2 * n)).copy_from(&a);
                    for m in 0..=deg {
                        let o = 2 * n + 5 * m;
                        big.view_mut((o, o), (5, 5)).copy_from(&az);
                        if m > 0 {
                            for r in 0..5 {
                                big[(o + r, o - 5 + r)] = 1.0;
                            }
                        }
                    }
                    let factorial: f64 = (1..=deg).map(|v| v as f64).product();
                    for i in 0..n {
                        big[(n + i, 2 * n + 5 * deg + zj)] = factorial * modal_load[i][k];
                    }
                    let ex = (big * self.h).exp();
                    self.gp.push(ex.view((0, 2 * n), (2 * n, 5)).into_owned());
                }
            }
        }
    }

    /// Advance the modal state `x` from `t` by `h` (prepared), with load coefficients
    /// `load[k][j]` (held; at the step's midpoint for moving inputs), gust amplitude `v`,
    /// phase ψ(t) = `omega`·t + `phase`. `poly`: for inputs moving along their rates, the
    /// load's polynomial coefficients `[k][j][n]` in τ (prepared by
    /// [`AeroDamping::prepare_polynomial`]): the constant damping part then takes the exact
    /// polynomial forcing, and `load` serves the periodic part's first-order term only.
    #[allow(clippy::too_many_arguments, clippy::needless_range_loop)]
    pub fn step(
        &mut self,
        x: &mut crate::numeric::modal_step::State,
        t: f64,
        h: f64,
        load: &[[f64; 3]; 3],
        poly: Option<&[[[f64; 4]; 3]; 3]>,
        v: f64,
        omega: f64,
        phase: f64,
    ) {
        let n = self.n;
        for (i, (q, v)) in x.pairs().enumerate() {
            self.x[i] = q;
            self.x[n + i] = v;
        }
        let psi = omega * t + phase;
        let z = SVector::<f64, 5>::new(
            1.0,
            psi.sin(),
            psi.cos(),
            (2.0 * psi).sin(),
            (2.0 * psi).cos(),
        );
        let s_mid = v * (omega * (t + h / 2.0) + phase).sin();
        self.xn.gemv(1.0, &self.e0, &self.x, 0.0);
        self.xn.gemv(s_mid, &self.e1, &self.x, 1.0);
        self.xn.gemv(s_mid * s_mid, &self.e2, &self.x, 1.0);
        for k in 0..3 {
            for (slot, _) in super::FORCED.iter().enumerate() {
                let c = load[k][slot];
                let idx = 3 * k + slot;
                match poly {
                    Some(p) => {
                        let c = &p[k][slot];
                        if c[0] != 0.0 {
                            self.xn.gemv(c[0], &self.g0[idx], &z, 1.0);
                        }
                        for deg in 1..=3 {
                            if c[deg] != 0.0 {
                                self.xn.gemv(c[deg], &self.gp[3 * idx + deg - 1], &z, 1.0);
                            }
                        }
                    }
                    None if c != 0.0 => self.xn.gemv(c, &self.g0[idx], &z, 1.0),
                    None => {}
                }
                if c != 0.0 && s_mid != 0.0 {
                    self.xn.gemv(c * s_mid, &self.g1[idx], &z, 1.0);
                    self.xn.gemv(c * s_mid * s_mid, &self.g2[idx], &z, 1.0);
                }
            }
        }
        for i in 0..n {
            x.set(i, (self.xn[i], self.xn[n + i]));
        }
    }

    /// C₀ᵢⱼ + vs·C₁ᵢⱼ.
    pub fn coefficient(&self, i: usize, j: usize, vs: f64) -> f64 {
        self.c0[(i, j)] + vs * self.c1[(i, j)]
    }

    /// C₁ᵢⱼ (per unit V∞ sin ψ).
    pub fn periodic(&self, i: usize, j: usize) -> f64 {
        self.c1[(i, j)]
    }

    /// (k∫uφ_wⱼ, k∫xuφ_wⱼ, k∫φ_wⱼ, k∫xφ_wⱼ): the damping lift and root moment per q̇ⱼ.
    pub fn lift_integrals(&self, j: usize) -> [f64; 4] {
        [
            self.lift0[j],
            self.moment0[j],
            self.lift1[j],
            self.moment1[j],
        ]
    }
}
