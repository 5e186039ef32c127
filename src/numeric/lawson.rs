//! Lawson's integrating-factor Runge–Kutta method of classical order 4 for modal oscillators
//! with a forcing that depends on time and state,
//!
//! ```text
//! q̈ᵢ + 2ζᵢωᵢ q̇ᵢ + ωᵢ² qᵢ = fᵢ(t, q, q̇),   i.e.  y' = A y + g(t, y),  y = (q₀, q̇₀, q₁, q̇₁, …),
//! ```
//!
//! with A block-diagonal in 2 × 2 damped oscillators (J. D. Lawson, "Generalized Runge–Kutta
//! processes for stable systems with large Lipschitz constants", SIAM J. Numer. Anal. 4 (1967)
//! 372–380): the classical RK4 applied to v = e^{−A(t−tₙ)} y, written back in y,
//!
//! ```text
//! K₁ = g(tₙ, yₙ)
//! K₂ = g(tₙ + h/2, E½ (yₙ + h/2 K₁))
//! K₃ = g(tₙ + h/2, E½ yₙ + h/2 K₂)
//! K₄ = g(tₙ + h,   E yₙ + h E½ K₃)
//! yₙ₊₁ = E yₙ + h/6 (E K₁ + 2 E½ (K₂ + K₃) + K₄),      E = e^{hA}, E½ = e^{hA/2}.
//! ```
//!
//! The oscillators are propagated exactly (no stability limit from the highest mode, exact
//! free vibration at any step); the forcing is integrated to fourth order. The trim's fixed
//! steps take it; the communication step takes the embedded fifth-order pair of
//! [`super::lawson_dp`], which shares [`propagator`] and [`NonFinite`].

/// e^{τA} of one oscillator ẋ = [[0, 1], [−ω², −2ζω]] x, row-major `[a11, a12, a21, a22]`
/// (underdamped, 0 ≤ ζ < 1, ω > 0: the closed form of the damped harmonic oscillator).
pub fn propagator(w: f64, zeta: f64, tau: f64) -> [f64; 4] {
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let decay = (-zeta * w * tau).exp();
    let (s, c) = (wd * tau).sin_cos();
    let zw = zeta * w / wd;
    [
        decay * (c + zw * s),
        decay * s / wd,
        -decay * w * w / wd * s,
        decay * (c - zw * s),
    ]
}

/// Where a value stopped being finite while stepping ([`super::lawson_dp::LawsonDp54`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NonFinite {
    /// In the forcing (`force`'s output: a modal force, or a plain component's derivative)
    /// or in the state y after a sub-step.
    pub in_force: bool,
    /// The component: of `force`'s output (modal forces, then the plain components) or of y
    /// (interleaved pairs (qᵢ, q̇ᵢ), then the plain components).
    pub index: usize,
    /// The value found (NaN or ±∞).
    pub value: f64,
    /// The time it was found at: the forcing's evaluation time, or the end of the sub-step.
    pub time: f64,
}

/// The Lawson RK4 stepper of a set of oscillators, with its propagators cached per step size.
#[derive(Debug, Clone, PartialEq)]
pub struct Lawson4 {
    w: Vec<f64>,
    zeta: f64,
    /// Trailing first-order components after the oscillators' pairs, advanced by the
    /// classical RK4 (Lawson's scheme with A = 0 on them: E = I), ours for a rotor's inflow
    /// states.
    plain: usize,
    /// The step the propagators are for.
    h: f64,
    e_half: Vec<[f64; 4]>,
    e_full: Vec<[f64; 4]>,
    scratch: Scratch,
}

/// The stages' vectors, kept between steps.
#[derive(Debug, Clone, PartialEq, Default)]
struct Scratch {
    f: Vec<f64>,
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    s: Vec<f64>,
    ey: Vec<f64>,
    eh: Vec<f64>,
}

impl Scratch {
    fn new(n: usize, plain: usize) -> Scratch {
        let v = || vec![0.0; 2 * n + plain];
        Scratch {
            f: vec![0.0; n + plain],
            k1: v(),
            k2: v(),
            k3: v(),
            k4: v(),
            s: v(),
            ey: v(),
            eh: v(),
        }
    }
}

/// `out = E x` for the block propagators `e` (x, out interleaved pairs, then the plain
/// components, which E leaves as they are).
fn apply(e: &[[f64; 4]], x: &[f64], out: &mut [f64]) {
    for (i, m) in e.iter().enumerate() {
        let (a, b) = (x[2 * i], x[2 * i + 1]);
        out[2 * i] = m[0] * a + m[1] * b;
        out[2 * i + 1] = m[2] * a + m[3] * b;
    }
    let m = 2 * e.len();
    out[m..].copy_from_slice(&x[m..]);
}

impl Lawson4 {
    /// Oscillators of circular frequencies `w` (> 0) and common damping ratio `zeta`.
    pub fn new(w: Vec<f64>, zeta: f64) -> Lawson4 {
        Self::with_plain(w, zeta, 0)
    }

    /// The oscillators of [`Lawson4::new`] followed by `plain` first-order components
    /// y' = g(t, y) (classical RK4 on them).
    pub fn with_plain(w: Vec<f64>, zeta: f64, plain: usize) -> Lawson4 {
        Lawson4 {
            w,
            zeta,
            plain,
            h: f64::NAN,
            e_half: Vec::new(),
            e_full: Vec::new(),
            scratch: Scratch::default(),
        }
    }

    /// Number of oscillators.
    fn len(&self) -> usize {
        self.w.len()
    }

    fn prepare(&mut self, h: f64) {
        if self.h.to_bits() != h.to_bits() {
            self.e_half = self
                .w
                .iter()
                .map(|&w| propagator(w, self.zeta, h / 2.0))
                .collect();
            self.e_full = self
                .w
                .iter()
                .map(|&w| propagator(w, self.zeta, h))
                .collect();
            self.h = h;
        }
    }

    /// One step of `h` from `(t, y)` in place; `force(t, y, f)` writes the modal forces fᵢ
    /// (the accelerations beyond the oscillators' own) into `f` (length [`Lawson4::len`]),
    /// followed by the plain components' derivatives.
    /// Allocates nothing once the scratch exists (the first step).
    pub fn step(
        &mut self,
        t: f64,
        h: f64,
        y: &mut [f64],
        force: &mut impl FnMut(f64, &[f64], &mut [f64]),
    ) {
        self.prepare(h);
        let n = self.len();
        let plain = self.plain;
        let m = 2 * n + plain;
        let sc = &mut self.scratch;
        if sc.f.len() != n + plain {
            *sc = Scratch::new(n, plain);
        }
        let Scratch {
            f,
            k1,
            k2,
            k3,
            k4,
            s,
            ey,
            eh,
        } = sc;
        // The forcing acts on the velocities: K = (0, f₀, 0, f₁, …).
        let as_k = |f: &[f64], k: &mut [f64]| {
            for i in 0..n {
                k[2 * i] = 0.0;
                k[2 * i + 1] = f[i];
            }
            k[2 * n..].copy_from_slice(&f[n..]);
        };
        force(t, y, f);
        as_k(f, k1);
        for j in 0..m {
            s[j] = y[j] + 0.5 * h * k1[j];
        }
        apply(&self.e_half, s, eh);
        force(t + 0.5 * h, eh, f);
        as_k(f, k2);
        apply(&self.e_half, y, eh);
        for j in 0..m {
            s[j] = eh[j] + 0.5 * h * k2[j];
        }
        force(t + 0.5 * h, s, f);
        as_k(f, k3);
        apply(&self.e_full, y, ey);
        apply(&self.e_half, k3, eh);
        for j in 0..m {
            s[j] = ey[j] + h * eh[j];
        }
        force(t + h, s, f);
        as_k(f, k4);
        // y ← E y + h/6 (E K₁ + 2 E½ (K₂ + K₃) + K₄)
        apply(&self.e_full, k1, s);
        for j in 0..m {
            k2[j] += k3[j];
        }
        apply(&self.e_half, k2, eh);
        for j in 0..m {
            y[j] = ey[j] + h / 6.0 * (s[j] + 2.0 * eh[j] + k4[j]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The propagator against the matrix exponential (nalgebra's Padé) of the same matrix.
    #[test]
    fn propagator_is_the_exponential() {
        for &(w, z, t) in &[(3.0, 0.0, 0.7), (50.0, 0.05, 0.013), (1.0, 0.9, 2.0)] {
            let a = nalgebra::Matrix2::new(0.0, 1.0, -w * w, -2.0 * z * w) * t;
            let e = a.exp();
            let p = propagator(w, z, t);
            for (k, v) in [e[(0, 0)], e[(0, 1)], e[(1, 0)], e[(1, 1)]]
                .iter()
                .enumerate()
            {
                assert!(
                    (p[k] - v).abs() < 1e-12 * (1.0 + v.abs()),
                    "{k}: {} {v}",
                    p[k]
                );
            }
        }
    }

    /// A forced oscillator q̈ + ω²q = F cos νt with a known closed form: fourth order (the
    /// error falls by 2⁴ per halving), and exact free vibration.
    #[test]
    fn fourth_order_on_a_forced_oscillator() {
        let (w, nu, f0) = (7.0, 3.0, 2.0);
        let exact = |t: f64| f0 / (w * w - nu * nu) * ((nu * t).cos() - (w * t).cos());
        let run = |n: usize| {
            let mut l = Lawson4::new(vec![w], 0.0);
            let mut y = vec![0.0, 0.0];
            let h = 2.0 / n as f64;
            for k in 0..n {
                l.step(k as f64 * h, h, &mut y, &mut |t, _y, f| {
                    f[0] = f0 * (nu * t).cos()
                });
            }
            (y[0] - exact(2.0)).abs()
        };
        let (e1, e2) = (run(40), run(80));
        let order = (e1 / e2).log2();
        assert!((3.8..4.3).contains(&order), "order {order} ({e1}, {e2})");
        // Free vibration: exact at one huge step.
        let mut l = Lawson4::new(vec![w], 0.0);
        let mut y = vec![1.0, 0.0];
        l.step(0.0, 5.0, &mut y, &mut |_, _, f| f[0] = 0.0);
        assert!((y[0] - (w * 5.0).cos()).abs() < 1e-13);
    }

    /// A plain component coupled to an oscillator: ẋ = −a x drives q̈ + ω²q = x; closed
    /// form x = e^{−at}, q = (e^{−at} − cos ωt + (a/ω) sin ωt)/(ω² + a²) from rest. Fourth
    /// order in both.
    #[test]
    fn plain_components_are_classical_rk4() {
        let (w, a): (f64, f64) = (4.0, 1.5);
        let t_end = 2.0;
        let x_exact = (-a * t_end).exp();
        let q_exact =
            ((-a * t_end).exp() - (w * t_end).cos() + a / w * (w * t_end).sin()) / (w * w + a * a);
        let run = |n: usize| {
            let mut l = Lawson4::with_plain(vec![w], 0.0, 1);
            let mut y = vec![0.0, 0.0, 1.0];
            let h = t_end / n as f64;
            for k in 0..n {
                l.step(k as f64 * h, h, &mut y, &mut |_, y, f| {
                    f[0] = y[2];
                    f[1] = -a * y[2];
                });
            }
            ((y[0] - q_exact).abs(), (y[2] - x_exact).abs())
        };
        let ((q1, x1), (q2, x2)) = (run(40), run(80));
        for (e1, e2) in [(q1, q2), (x1, x2)] {
            let order = (e1 / e2).log2();
            assert!((3.7..4.4).contains(&order), "order {order} ({e1}, {e2})");
        }
        assert!(q2 < 1e-6 && x2 < 1e-7, "{q2} {x2}");
    }
}
