//! The output map of the modal state: y = Σⱼ zⱼ Zⱼ + Σᵢ (Qᵢ qᵢ + Vᵢ q̇ᵢ), with dense rows
//! Zⱼ of the load's harmonics and Qᵢ, Vᵢ of each mode — the outputs of the paper response
//! (`Response::own_outputs_into`, the folded output map of the functionals of Eqs. 50–55).
//!
//! Ours: the loop over the modes keeps one accumulator per output and adds the
//! modes in order, each as (Qᵢ qᵢ + Vᵢ q̇ᵢ), so every output is summed exactly as a scalar
//! loop over the modes sums it. The outputs of one mode are one vector operation per term
//! (8 outputs: two AVX2 vectors; the 4 lag outputs: one). Compiled for the baseline x86-64
//! and with AVX2, the one the CPU supports chosen at run time (`multiversion`), without fused
//! multiply–add: the same bits on every machine. A zero entry of a row adds an exact zero.

use multiversion::multiversion;

/// Rows (Qᵢ, Vᵢ) of one mode for W outputs.
pub type Rows<const W: usize> = [[f64; W]; 2];

/// Σⱼ zⱼ Zⱼ, in order from zero.
#[inline(always)]
fn harmonics<const W: usize>(z: &[f64; 5], z_rows: &[[f64; W]; 5]) -> [f64; W] {
    let mut y = [0.0; W];
    for (zj, row) in z.iter().zip(z_rows) {
        for o in 0..W {
            y[o] += zj * row[o];
        }
    }
    y
}

/// The second part of a map: the lag outputs (tip v, v̇, in-plane shear, lag moment) of a
/// blade with a lag field, their harmonic rows and per mode their rows.
pub type Lag<'a> = (&'a [[f64; 4]; 5], &'a [Rows<4>]);

/// The output map of the modal state in one pass over the modes, for 8 outputs and, with
/// `lag`, 4 more:
///
/// - y = Σⱼ zⱼ Zⱼ + Σᵢ (Qᵢ qᵢ + Vᵢ q̇ᵢ): the harmonic rows summed in order from zero, the
///   modes summed in order from zero, then the two added, except at the outputs `free` marks
///   as having no modal part (left at the first sum);
/// - y_lag = Σⱼ zⱼ Zⱼ, then each mode's (Qᵢ qᵢ + Vᵢ q̇ᵢ) added to it in order.
///
/// The modes are zipped with their rows (the common length).
#[multiversion(targets("x86_64+avx2"))]
pub fn eval(
    z: &[f64; 5],
    q: &[f64],
    v: &[f64],
    (z_rows, rows): (&[[f64; 8]; 5], &[Rows<8>]),
    free: &[bool; 8],
    lag: Option<Lag>,
) -> ([f64; 8], [f64; 4]) {
    eval_body(z, q, v, (z_rows, rows), free, lag)
}

/// The body of [`eval`], compiled into each of its versions (and, called directly, for the
/// baseline: the tests compare the two).
#[inline(always)]
fn eval_body(
    z: &[f64; 5],
    q: &[f64],
    v: &[f64],
    (z_rows, rows): (&[[f64; 8]; 5], &[Rows<8>]),
    free: &[bool; 8],
    lag: Option<Lag>,
) -> ([f64; 8], [f64; 4]) {
    let mut y = harmonics(z, z_rows);
    let mut modal = [0.0; 8];
    let mut y_lag = [0.0; 4];
    match lag {
        None => {
            for ((qi, vi), r) in q.iter().zip(v).zip(rows) {
                for o in 0..8 {
                    modal[o] += r[0][o] * qi + r[1][o] * vi;
                }
            }
        }
        Some((lag_z_rows, lag_rows)) => {
            // One pass: the two sums' dependency chains run side by side.
            y_lag = harmonics(z, lag_z_rows);
            for (((qi, vi), r), l) in q.iter().zip(v).zip(rows).zip(lag_rows) {
                for o in 0..8 {
                    modal[o] += r[0][o] * qi + r[1][o] * vi;
                }
                for o in 0..4 {
                    y_lag[o] += l[0][o] * qi + l[1][o] * vi;
                }
            }
        }
    }
    for o in 0..8 {
        if !free[o] {
            y[o] += modal[o];
        }
    }
    (y, y_lag)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The dispatched kernel and its body compiled for the baseline against the scalar loops
    /// over the harmonic rows and the modes per output, bit for bit,
    /// with rows that have zero entries (as the output map's do), for 0 … 12 modes, with and
    /// without the lag part.
    #[test]
    fn equals_the_scalar_sums_bit_for_bit() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut rand = move || 2.0 * crate::numeric::lanczos::next_random(&mut seed);
        for n in 0..13 {
            let mut row = |w: usize| -> Vec<f64> {
                (0..w)
                    .map(|o| if o % 3 == 1 { 0.0 } else { rand() * 1e3 })
                    .collect()
            };
            let rows: Vec<Rows<8>> = (0..n)
                .map(|_| [0, 1].map(|_| row(8).try_into().unwrap()))
                .collect();
            let lag_rows: Vec<Rows<4>> = (0..n)
                .map(|_| [0, 1].map(|_| row(4).try_into().unwrap()))
                .collect();
            let q: Vec<f64> = (0..n).map(|_| rand()).collect();
            let v: Vec<f64> = (0..n).map(|_| rand() * 40.0).collect();
            let z: [f64; 5] = std::array::from_fn(|_| rand());
            let z_rows: [[f64; 8]; 5] = std::array::from_fn(|_| std::array::from_fn(|_| rand()));
            let lag_z: [[f64; 4]; 5] = std::array::from_fn(|_| std::array::from_fn(|_| rand()));
            let free = [false, false, true, false, false, false, false, true];
            for with_lag in [false, true] {
                let lag = with_lag.then_some((&lag_z, &lag_rows[..]));
                let (y, y_lag) = eval(&z, &q, &v, (&z_rows, &rows), &free, lag);
                // The same body compiled for the baseline (the default version).
                let base = eval_body(&z, &q, &v, (&z_rows, &rows), &free, lag);
                let bits = |(a, b): ([f64; 8], [f64; 4])| -> Vec<u64> {
                    a.iter().chain(&b).map(|x| x.to_bits()).collect()
                };
                assert_eq!(
                    bits((y, y_lag)),
                    bits(base),
                    "{n} modes: dispatched and baseline"
                );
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
                    assert_eq!(y[o].to_bits(), s.to_bits(), "{n} modes, output {o}");
                }
                for o in 0..4 {
                    let mut s = 0.0;
                    if with_lag {
                        for j in 0..5 {
                            s += z[j] * lag_z[j][o];
                        }
                        for i in 0..n {
                            s += lag_rows[i][0][o] * q[i] + lag_rows[i][1][o] * v[i];
                        }
                    }
                    assert_eq!(y_lag[o].to_bits(), s.to_bits(), "{n} modes, lag {o}");
                }
            }
        }
    }
}
