//! Element shape functions (Hermite cubics for bending, quadratic Lagrange for twist) and
//! the quadrature rule.

/// Gauss–Legendre points and weights on `[0, 1]` (5 points, exact to degree 9).
pub(crate) const GAUSS: [(f64, f64); 5] = [
    (0.046_910_077_030_668_004, 0.118_463_442_528_094_54),
    (0.230_765_344_947_158_45, 0.239_314_335_249_683_23),
    (0.5, 0.284_444_444_444_444_45),
    (0.769_234_655_052_841_6, 0.239_314_335_249_683_23),
    (0.953_089_922_969_332, 0.118_463_442_528_094_54),
];

/// Hermite cubic shape functions and their first and second `x`-derivatives
/// at `ξ` for an element of length `h`.
pub(crate) fn hermite(xi: f64, h: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
    let x2 = xi * xi;
    let x3 = x2 * xi;
    (
        [
            1.0 - 3.0 * x2 + 2.0 * x3,
            h * (xi - 2.0 * x2 + x3),
            3.0 * x2 - 2.0 * x3,
            h * (x3 - x2),
        ],
        [
            6.0 * (x2 - xi) / h,
            1.0 - 4.0 * xi + 3.0 * x2,
            6.0 * (xi - x2) / h,
            3.0 * x2 - 2.0 * xi,
        ],
        [
            (12.0 * xi - 6.0) / (h * h),
            (6.0 * xi - 4.0) / h,
            (6.0 - 12.0 * xi) / (h * h),
            (6.0 * xi - 2.0) / h,
        ],
    )
}

/// Quadratic Lagrange shape functions (nodes `ξ = 0, ½, 1`) and their
/// `x`-derivatives.
pub(crate) fn lagrange(xi: f64, h: f64) -> ([f64; 3], [f64; 3]) {
    (
        [
            (1.0 - xi) * (1.0 - 2.0 * xi),
            4.0 * xi * (1.0 - xi),
            xi * (2.0 * xi - 1.0),
        ],
        [
            (4.0 * xi - 3.0) / h,
            (4.0 - 8.0 * xi) / h,
            (4.0 * xi - 1.0) / h,
        ],
    )
}

/// Evaluates `Σ_k a_k x^k` by Horner's rule.
pub(crate) fn poly(coeffs: &[f64], x: f64) -> f64 {
    coeffs.iter().rev().fold(0.0, |acc, &c| acc * x + c)
}

/// Local index of the first lag DOF in an element's DOF list ([`super::mesh::ELEMENT_DOFS`]).
pub(crate) const LAG: usize = 4;
/// Local index of the first torsion DOF.
pub(crate) const TWIST: usize = 8;

/// The energy densities at one point of the span, as quadratic forms of the fields: the
/// kinetic energy `½ [m_vv v̇² + m_ww ẇ² + 2 m_vφ v̇φ̇ + 2 m_wφ ẇφ̇ + m_φφ φ̇²]` and the potential
/// `½ [ei_vv v''² + 2 ei_vw v''w'' + ei_ww w''² + T (v'² + w'²) + gj φ'²
///   + k_vv v² + k_ww w² + 2 k_vφ vφ + 2 k_wφ wφ + k_φφ φ² + 2 k_v1φ v'φ + 2 k_w1φ w'φ]`.
/// Every formulation (the paper's Eqs. 16–20, the coupled flap–lag–torsion beam) reduces to
/// these; [`element_matrices`] integrates them (ours).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Densities {
    pub m_vv: f64,
    pub m_ww: f64,
    pub m_vphi: f64,
    pub m_wphi: f64,
    pub m_phiphi: f64,
    pub ei_vv: f64,
    pub ei_vw: f64,
    pub ei_ww: f64,
    pub tension: f64,
    pub gj: f64,
    pub k_vv: f64,
    pub k_ww: f64,
    pub k_vphi: f64,
    pub k_wphi: f64,
    pub k_phiphi: f64,
    pub k_v1phi: f64,
    pub k_w1phi: f64,
    /// The axial centrifugal force per length at `x`, `m Ω² (r0 + x)` (`m Ω² cos βp (r0 +
    /// x cos βp)` with precone, the blade coned at its root): not in the matrices (the tension
    /// `T` carries it), for the root loads.
    pub cf: f64,
}

/// The quadrature rule on an element `[0, 1]` whose densities are smooth between the
/// interior break points `breaks` (ascending, in `(0, 1)`): [`GAUSS`] on every piece, so that
/// kinks of the properties (table stations) are integrated exactly (ours).
pub(crate) fn piecewise_rule(breaks: &[f64]) -> Vec<(f64, f64)> {
    let mut ends = Vec::with_capacity(breaks.len() + 2);
    ends.push(0.0);
    ends.extend(breaks.iter().copied().filter(|&b| b > 0.0 && b < 1.0));
    ends.push(1.0);
    ends.windows(2)
        .flat_map(|w| {
            GAUSS
                .iter()
                .map(move |&(g, wt)| (w[0] + g * (w[1] - w[0]), wt * (w[1] - w[0])))
        })
        .collect()
}

/// Element mass and stiffness matrices (local order of [`super::mesh::ELEMENT_DOFS`]) of an
/// element of length `h`: Σ over the points `(ξ, wt)` of `rule` (on `[0, 1]`) of `wt·h·` the
/// densities returned by `at(ξ)` times the shape-function products. With [`GAUSS`], exact for
/// polynomial densities up to degree 9 − (degree of the shape products).
pub(crate) fn element_matrices(
    h: f64,
    rule: &[(f64, f64)],
    mut at: impl FnMut(f64) -> Densities,
) -> ([[f64; 11]; 11], [[f64; 11]; 11]) {
    let mut me = [[0.0; 11]; 11];
    let mut ke = [[0.0; 11]; 11];
    for &(xi, wt) in rule {
        let wt = wt * h;
        let (nw, nd, ndd) = hermite(xi, h);
        let (lt, ld) = lagrange(xi, h);
        let d = at(xi);
        for i in 0..4 {
            for j in 0..4 {
                me[i][j] += wt * d.m_ww * nw[i] * nw[j];
                ke[i][j] += wt
                    * (d.ei_ww * ndd[i] * ndd[j]
                        + d.tension * nd[i] * nd[j]
                        + d.k_ww * nw[i] * nw[j]);
                me[LAG + i][LAG + j] += wt * d.m_vv * nw[i] * nw[j];
                ke[LAG + i][LAG + j] += wt
                    * (d.ei_vv * ndd[i] * ndd[j]
                        + d.tension * nd[i] * nd[j]
                        + d.k_vv * nw[i] * nw[j]);
                let kvw = wt * d.ei_vw * ndd[i] * ndd[j];
                ke[i][LAG + j] += kvw;
                ke[LAG + j][i] += kvw;
            }
            for j in 0..3 {
                let mc = wt * d.m_wphi * nw[i] * lt[j];
                let kc = wt * (d.k_w1phi * nd[i] + d.k_wphi * nw[i]) * lt[j];
                me[i][TWIST + j] += mc;
                me[TWIST + j][i] += mc;
                ke[i][TWIST + j] += kc;
                ke[TWIST + j][i] += kc;
                let mc = wt * d.m_vphi * nw[i] * lt[j];
                let kc = wt * (d.k_v1phi * nd[i] + d.k_vphi * nw[i]) * lt[j];
                me[LAG + i][TWIST + j] += mc;
                me[TWIST + j][LAG + i] += mc;
                ke[LAG + i][TWIST + j] += kc;
                ke[TWIST + j][LAG + i] += kc;
            }
        }
        for i in 0..3 {
            for j in 0..3 {
                me[TWIST + i][TWIST + j] += wt * d.m_phiphi * lt[i] * lt[j];
                ke[TWIST + i][TWIST + j] +=
                    wt * (d.gj * ld[i] * ld[j] + d.k_phiphi * lt[i] * lt[j]);
            }
        }
    }
    (me, ke)
}
