//! A linear map of the modal state, y += Σᵢ (Qᵢ qᵢ + Vᵢ q̇ᵢ), with dense rows Qᵢ, Vᵢ of W
//! outputs: the outputs of the paper response (`Response::own_outputs_into`, the folded
//! output map of the functionals of Eqs. 50–55).
//!
//! Ours (issue 14): the loop over the modes keeps one accumulator per output and adds the
//! modes in order, each as (Qᵢ qᵢ + Vᵢ q̇ᵢ), so every output is summed exactly as a scalar
//! loop over the modes sums it; the W outputs of one mode are one vector operation per term
//! (W = 8: two AVX2 vectors), compiled for the baseline x86-64 and with AVX2, the one the CPU
//! supports chosen at run time (`multiversion`), without fused multiply–add: the same bits
//! on every machine. A zero entry of a row adds an exact zero.

use multiversion::multiversion;

/// Rows (Qᵢ, Vᵢ) of one mode for W outputs.
pub type Rows<const W: usize> = [[f64; W]; 2];

#[inline(always)]
fn accumulate<const W: usize>(acc: &mut [f64; W], q: &[f64], v: &[f64], rows: &[Rows<W>]) {
    for ((qi, vi), r) in q.iter().zip(v).zip(rows) {
        for o in 0..W {
            acc[o] += r[0][o] * qi + r[1][o] * vi;
        }
    }
}

/// y = Σⱼ zⱼ Zⱼ + Σᵢ (Qᵢ qᵢ + Vᵢ q̇ᵢ) for 8 outputs: the rows Zⱼ of the load's harmonics
/// summed in order from zero, the modes summed in order from zero ([`add8`]), then the two
/// added, except at the outputs `free` marks as having no modal part (left at the first sum).
#[multiversion(targets("x86_64+avx2+fma"))]
pub fn eval8(
    z: &[f64; 5],
    z_rows: &[[f64; 8]; 5],
    q: &[f64],
    v: &[f64],
    rows: &[Rows<8>],
    free: &[bool; 8],
) -> [f64; 8] {
    let mut y = [0.0; 8];
    for (zj, row) in z.iter().zip(z_rows) {
        for o in 0..8 {
            y[o] += zj * row[o];
        }
    }
    let mut modal = [0.0; 8];
    accumulate(&mut modal, q, v, rows);
    for o in 0..8 {
        if !free[o] {
            y[o] += modal[o];
        }
    }
    y
}

/// y += Σᵢ (Qᵢ qᵢ + Vᵢ q̇ᵢ) over the common length of `q`, `v` and `rows`, for 8 outputs.
#[multiversion(targets("x86_64+avx2+fma"))]
pub fn add8(acc: &mut [f64; 8], q: &[f64], v: &[f64], rows: &[Rows<8>]) {
    accumulate(acc, q, v, rows);
}

/// The same for 4 outputs.
#[multiversion(targets("x86_64+avx2+fma"))]
pub fn add4(acc: &mut [f64; 4], q: &[f64], v: &[f64], rows: &[Rows<4>]) {
    accumulate(acc, q, v, rows);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the scalar loops over the modes (and the harmonic rows) per output, bit for
    /// bit, with rows that have zero entries (as the output map's do), for 0 … 12 modes.
    #[test]
    fn equals_the_scalar_sums_bit_for_bit() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut rand = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for n in 0..13 {
            let rows: Vec<Rows<8>> = (0..n)
                .map(|_| {
                    std::array::from_fn(|_| {
                        std::array::from_fn(|o| if o % 3 == 1 { 0.0 } else { rand() * 1e3 })
                    })
                })
                .collect();
            let q: Vec<f64> = (0..n).map(|_| rand()).collect();
            let v: Vec<f64> = (0..n).map(|_| rand() * 40.0).collect();
            let start: [f64; 8] = std::array::from_fn(|_| rand());
            let mut acc = start;
            add8(&mut acc, &q, &v, &rows);
            for o in 0..8 {
                let mut s = start[o];
                for i in 0..n {
                    s += rows[i][0][o] * q[i] + rows[i][1][o] * v[i];
                }
                assert_eq!(acc[o].to_bits(), s.to_bits(), "{n} modes, output {o}");
            }
            // eval8: the harmonic rows, then the modes, summed as the scalar loops sum them.
            let z: [f64; 5] = std::array::from_fn(|_| rand());
            let z_rows: [[f64; 8]; 5] = std::array::from_fn(|_| std::array::from_fn(|_| rand()));
            let free = [false, false, true, false, false, false, false, true];
            let y = eval8(&z, &z_rows, &q, &v, &rows, &free);
            for o in 0..8 {
                let mut s = 0.0;
                for j in 0..5 {
                    s += z[j] * z_rows[j][o];
                }
                let mut m = 0.0;
                for i in 0..n {
                    m += rows[i][0][o] * q[i] + rows[i][1][o] * v[i];
                }
                if !free[o] {
                    s += m;
                }
                assert_eq!(y[o].to_bits(), s.to_bits(), "{n} modes, eval8 output {o}");
            }
            let rows4: Vec<Rows<4>> = rows
                .iter()
                .map(|r| {
                    [
                        std::array::from_fn(|o| r[0][o]),
                        std::array::from_fn(|o| r[1][o]),
                    ]
                })
                .collect();
            let mut acc4 = [0.0; 4];
            add4(&mut acc4, &q, &v, &rows4);
            for o in 0..4 {
                let s = (0..n).fold(0.0, |s, i| {
                    s + (rows[i][0][o] * q[i] + rows[i][1][o] * v[i])
                });
                assert_eq!(acc4[o].to_bits(), s.to_bits(), "{n} modes, lag output {o}");
            }
        }
    }
}
