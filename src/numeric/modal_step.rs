//! One exact step of n uncoupled two-state modal systems under a load of four harmonics — the
//! paper response's stepping (`Response::step`; the step matrices are the matrix exponential
//! of Eqs. 46–49 with the load's harmonics appended, Van Loan's construction):
//!
//! for each mode and row r ∈ {0 (q), 1 (q̇)},
//! x_r ← P_r q + P_{2+r} q̇ + P_{4+r} + P_{6+r} z₁ + P_{8+r} z₂ + P_{10+r} z₃ + P_{12+r} z₄,
//! evaluated left to right.
//!
//! Ours: the 14 coefficients are stored as structure of arrays
//! ([`Coefficients`]: one array per coefficient over the modes) and the state likewise
//! ([`State`]: q and q̇ as two arrays, padded to whole vectors), so that the loop over the
//! modes is one vector multiply and add per term for [`LANES`] modes at a time. The kernel is
//! compiled for x86-64 twice, for the baseline (SSE2, two lanes) and with AVX2 (four lanes),
//! the one the CPU supports chosen at run time (the `multiversion` crate). Every mode's
//! operations and their order are those of the scalar expression above, with no fused
//! multiply–add, so both versions and the scalar expression give the same bits on every
//! machine.

use multiversion::multiversion;

/// The state is padded to a multiple of this many modes (the AVX2 vector width in f64), so
/// that the vector loop covers every mode (the coefficients have [`MAX_MODES`] entries).
pub const LANES: usize = 4;

/// Most modes a [`Coefficients`] holds.
pub const MAX_MODES: usize = 64;

/// Every mode's coefficients, one array per coefficient: `p[k][i]` = P_k of mode i (structure
/// of arrays; unused modes zero). The arrays have a fixed length, so that the kernel reaches
/// all 14 from one address with constant offsets.
#[derive(Debug, Clone, PartialEq)]
pub struct Coefficients {
    p: Box<[[f64; MAX_MODES]; 14]>,
}

impl Coefficients {
    /// All coefficients zero (a mode without coefficients keeps a zero state).
    pub fn zeros() -> Coefficients {
        Coefficients {
            p: Box::new([[0.0; MAX_MODES]; 14]),
        }
    }

    /// Set mode `i`'s coefficients P_0 … P_13 (`i` < [`MAX_MODES`]).
    pub fn set(&mut self, i: usize, p: &[f64; 14]) {
        for (row, v) in self.p.iter_mut().zip(p) {
            row[i] = *v;
        }
    }
}

/// The modal state (qᵢ, q̇ᵢ) of n modes as two arrays, padded with zeros to whole blocks of
/// [`LANES`] (the padding stays zero: its coefficients are zero).
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    q: Vec<f64>,
    v: Vec<f64>,
    n: usize,
}

impl State {
    /// `n` modes at rest.
    pub fn zeros(n: usize) -> State {
        let padded = n.div_ceil(LANES) * LANES;
        State {
            q: vec![0.0; padded],
            v: vec![0.0; padded],
            n,
        }
    }

    /// Number of modes.
    pub fn modes(&self) -> usize {
        self.n
    }

    /// (qᵢ, q̇ᵢ).
    #[inline]
    pub fn get(&self, i: usize) -> (f64, f64) {
        debug_assert!(i < self.n, "mode {i} of {}", self.n);
        (self.q[i], self.v[i])
    }

    /// Set (qᵢ, q̇ᵢ) (i below the number of modes: the padding stays zero).
    #[inline]
    pub fn set(&mut self, i: usize, (q, v): (f64, f64)) {
        assert!(i < self.n, "mode {i} of {}", self.n);
        self.q[i] = q;
        self.v[i] = v;
    }

    /// The coordinates q₁ … qₙ.
    pub fn q(&self) -> &[f64] {
        &self.q[..self.n]
    }

    /// The velocities q̇₁ … q̇ₙ.
    pub fn v(&self) -> &[f64] {
        &self.v[..self.n]
    }

    /// Whether every qᵢ and q̇ᵢ is finite: x·0 is 0 for a finite x and NaN otherwise, summed
    /// in [`LANES`] independent lanes over the padded blocks (one vector operation a block,
    /// cheap enough to follow every step).
    pub fn is_finite(&self) -> bool {
        let mut acc = [0.0; LANES];
        for xs in [&self.q, &self.v] {
            for block in xs.chunks_exact(LANES) {
                for k in 0..LANES {
                    acc[k] += block[k] * 0.0;
                }
            }
        }
        acc == [0.0; LANES]
    }

    /// Every mode's (qᵢ, q̇ᵢ).
    pub fn pairs(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.q().iter().copied().zip(self.v().iter().copied())
    }

    /// Every mode at rest.
    pub fn clear(&mut self) {
        self.q.fill(0.0);
        self.v.fill(0.0);
    }
}

/// Advance every mode of `x` by one step with coefficients `p` (for as many modes) and the
/// harmonics z = (z₁, z₂, z₃, z₄).
pub fn step(x: &mut State, p: &Coefficients, z: [f64; 4]) {
    let [z1, z2, z3, z4] = z;
    step_modes(&mut x.q, &mut x.v, &p.p, z1, z2, z3, z4);
}

/// [`step`] on the arrays (as arguments: the compiler knows they do not overlap; the
/// harmonics in registers, not an array the callee reloads from the caller's fresh stores).
#[multiversion(targets("x86_64+avx2"))]
fn step_modes(
    q: &mut [f64],
    v: &mut [f64],
    p: &[[f64; MAX_MODES]; 14],
    z1: f64,
    z2: f64,
    z3: f64,
    z4: f64,
) {
    step_body(q, v, p, [z1, z2, z3, z4]);
}

/// The body of [`step_modes`], compiled into each of its versions (and, called directly, for
/// the baseline: the tests compare the two).
#[inline(always)]
fn step_body(q: &mut [f64], v: &mut [f64], p: &[[f64; MAX_MODES]; 14], z: [f64; 4]) {
    let [z1, z2, z3, z4] = z;
    debug_assert!(
        q.len() == v.len() && q.len() <= MAX_MODES,
        "{} modes",
        q.len()
    );
    let n = q.len().min(v.len()).min(MAX_MODES);
    let (q, v) = (&mut q[..n], &mut v[..n]);
    for i in 0..n {
        let (qi, vi) = (q[i], v[i]);
        // P_r q + P_{2+r} q̇ + P_{4+r} + Σₖ P_{4+2k+r} zₖ, left to right.
        q[i] = p[0][i] * qi
            + p[2][i] * vi
            + p[4][i]
            + p[6][i] * z1
            + p[8][i] * z2
            + p[10][i] * z3
            + p[12][i] * z4;
        v[i] = p[1][i] * qi
            + p[3][i] * vi
            + p[5][i]
            + p[7][i] * z1
            + p[9][i] * z2
            + p[11][i] * z3
            + p[13][i] * z4;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The dispatched kernel (AVX2 where the CPU has it) and its body compiled for the
    /// baseline against the scalar expression written out per mode, bit for bit, for every count of modes from 0 to 13 (full and partial blocks), over
    /// 50 steps with coefficients and harmonics of mixed sign and magnitude.
    #[test]
    fn equals_the_scalar_expression_bit_for_bit() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut rand = move || 2.0 * crate::numeric::lanczos::next_random(&mut seed);
        for n in (0..14).chain([MAX_MODES - 1, MAX_MODES]) {
            let coeff: Vec<[f64; 14]> = (0..n)
                .map(|_| std::array::from_fn(|k| rand() * 10f64.powi(k as i32 % 5 - 2)))
                .collect();
            let mut p = Coefficients::zeros();
            for (i, c) in coeff.iter().enumerate() {
                p.set(i, c);
            }
            let mut y: Vec<[f64; 2]> = (0..n).map(|_| [rand(), rand() * 30.0]).collect();
            let mut x = State::zeros(n);
            for (i, s) in y.iter().enumerate() {
                x.set(i, (s[0], s[1]));
            }
            let mut base = x.clone();
            for _ in 0..50 {
                let z = [rand(), rand(), rand(), rand()];
                step(&mut x, &p, z);
                // The same body compiled for the baseline (SSE2), as the default version
                // that runs where the CPU has no AVX2.
                step_body(&mut base.q, &mut base.v, &p.p, z);
                let bits = |s: &State| -> Vec<u64> {
                    s.q.iter().chain(&s.v).map(|a| a.to_bits()).collect()
                };
                assert_eq!(bits(&x), bits(&base), "{n} modes: dispatched and baseline");
                for (s, c) in y.iter_mut().zip(&coeff) {
                    let (q, v) = (s[0], s[1]);
                    for r in 0..2 {
                        s[r] = c[r] * q
                            + c[2 + r] * v
                            + c[4 + r]
                            + c[6 + r] * z[0]
                            + c[8 + r] * z[1]
                            + c[10 + r] * z[2]
                            + c[12 + r] * z[3];
                    }
                }
            }
            for (a, b) in x.pairs().zip(&y) {
                assert_eq!(a.0.to_bits(), b[0].to_bits(), "{n} modes");
                assert_eq!(a.1.to_bits(), b[1].to_bits(), "{n} modes");
            }
            assert_eq!(x.pairs().count(), n);
        }
    }
}
