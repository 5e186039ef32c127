//! Numerical kernels, knowing nothing of blades: one method per file, each citing its
//! reference (in the manner of nalgebra's `linalg/`), plus the small checks shared by the
//! section, structure and model layers.
//!
//! - [`band`]: symmetric band storage; [`cholesky`]: its Cholesky factor;
//! - [`compensated`]: lane-blocked band rows with compensated products (Dot2);
//! - [`band_lu`]: banded LU with pivoting and inverse iteration;
//! - [`tridiagonal`]: QL, inverse iteration and Sturm bisection on a tridiagonal matrix;
//! - [`inertia`]: Sylvester inertia counts of a pencil;
//! - [`lanczos`]: shift-invert Lanczos; [`eigen`]: the lowest eigenpairs of a pencil;
//! - [`static_solve`]: `K u = f` with iterative refinement;
//! - [`fnv`]: 64-bit FNV-1a (checksums, cache keys, the GUID);
//! - [`gauss_tail`]: partial integrals of a function known at the nodes of a Gauss rule;
//! - [`lawson`]: Lawson's integrating-factor RK4 for forced modal oscillators;
//! - [`lawson_dp`]: Lawson's form of the Dormand–Prince 5(4) pair, its sub-step control;
//! - [`modal_map`]: a linear map of the modal state (the outputs), AVX2 at run time;
//! - [`modal_step`]: the exact step of uncoupled modal oscillators under harmonics, blocked
//!   for SIMD with a run-time choice of AVX2;
//! - [`newton`]: Newton–chord iteration with a difference Jacobian and a step bound;
//! - [`short`]: the short form of a number in every message.

pub(crate) mod band;
pub(crate) mod band_lu;
pub(crate) mod cholesky;
pub(crate) mod compensated;
pub(crate) mod eigen;
pub(crate) mod fnv;
pub(crate) mod gauss_tail;
pub(crate) mod inertia;
pub(crate) mod lanczos;
pub(crate) mod lawson;
pub(crate) mod lawson_dp;
pub(crate) mod modal_map;
pub(crate) mod modal_step;
pub(crate) mod newton;
pub(crate) mod short;
pub mod static_solve;
pub(crate) mod tridiagonal;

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
        Err(format!("{name} = {}: {what}", short::Short(value)))
    }
}
