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
//! With V∞ ≠ 0 it is not exact: second order in h (the frozen sin ψ). Measured (ours, issue
//! 16), default blade, 0.1 s, relative error of tip.theta_dot against the same run at
//! h = 0.05 ms: V∞ = 5 m/s: 3.0e-6 at h = 1 ms, 1.1e-5 at 2 ms; V∞ = 10: 1.3e-5 at 1 ms
//! (6.0e-5 with the first-order term alone), 3.0e-2 at 20 ms; V∞ = 20: 6.0e-5; V∞ = 40:
//! 4.9e-4 at 1 ms (about V∞²h²). The stated bound, tested in
//! tests/python/test_conformance.py: below 3e-5 for V∞ ≤ 10 m/s at h ≤ 1 ms.
//!
//! The quasi-static residual of the truncated modes is not damped (it carries no velocity).

use super::GAUSS5;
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
}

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
        let mut a1 = DMatrix::zeros(2 * n, 2 * n);
        let mut blk = a1.view_mut((n, n), (n, n));
        blk -= &self.c1;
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
