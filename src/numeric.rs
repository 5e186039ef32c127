//! Small numeric kernels and checks shared by the section, structure and model layers.

/// Σ aᵢbᵢ over the common length, in four independent partial sums (so that the compiler can
/// vectorise it): `(s₀ + s₁) + (s₂ + s₃) + tail`. The sparse and banded factorisations and the
/// Lanczos re-orthogonalisation spend their time here.
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut s = [0.0; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in ca.zip(cb) {
        for k in 0..4 {
            s[k] += x[k] * y[k];
        }
    }
    (s[0] + s[1]) + (s[2] + s[3]) + tail
}

/// `Ok` if `value` is finite and `ok` holds, else the message `"{name} = {value}: {what}"`
/// (every input error names the variable and the value).
pub(crate) fn require(name: &str, value: f64, ok: bool, what: &str) -> Result<(), String> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(format!("{name} = {value}: {what}"))
    }
}
