//! One-dimensional finite-element model of the coupled flap-bending / torsion
//! vibration of a rotating blade (the paper's Eqs. 16–20 and 26–29).
//!
//! # Kinematics and sign convention
//!
//! The blade lies along `x` from the clamped root (`x = 0`) to the free tip
//! (`x = l`); a station sits at radius `r = r0 + x`. The unknowns are the flap
//! deflection `w(x, t)` of the shear centre (positive up, in the lift
//! direction) and the elastic twist `θ(x, t)` about the shear centre (positive
//! nose up). The centre of mass lies a chordwise distance `e` *aft* of the
//! shear centre, so the vertical displacement of the CG is `w − eθ` (Eq. 16).
//! The paper's own offset is `e_paper = −e`; this module uses the convention
//! below throughout, which makes every matrix symmetric.
//!
//! # Energies
//!
//! With `m = ρA`, `I_cg` the mass polar moment per length about the CG,
//! `ΔI = ρA(κ_m2² − κ_m1²)`, `Ω` the rotor speed and `β` the pitch angle:
//!
//! * kinetic energy `E_kin = ½∫₀ˡ [ m (ẇ − eθ̇)² + I_cg θ̇² ] dx`, i.e.
//!   `½∫ [ m ẇ² − 2 m e ẇ θ̇ + (I_cg + m e²) θ̇² ] dx`;
//! * strain energy `U_s = ½∫₀ˡ [ EI w''² + GJ θ'² ] dx` (`EI = D_b`, `GJ = D_t`);
//! * centrifugal stiffening (Eq. 20 with root offset)
//!   `U_T = ½∫₀ˡ T(x) w'² dx`, with the tension
//!   `T(x) = ∫ₓˡ m Ω² (r0 + ξ) dξ = m Ω² [ r0 (l − x) + (l² − x²)/2 ]`;
//! * propeller moment (Eq. 19) `U_p = ½∫₀ˡ ΔI Ω² cos 2β θ² dx`;
//! * rotating CG-offset coupling (Eqs. 18–19 in this sign convention): the
//!   radial centrifugal force `m Ω² r` acting at the CG has the component
//!   `−m Ω² r w'` normal to the deflected blade; a downward force `e` aft of the
//!   shear centre produces the nose-up moment `e m Ω² r w'` per length, so
//!
//!   `U_c = −∫₀ˡ m e Ω² r cos β · w' θ dx`.
//!
//!   Its variations are `+(m e Ω² cos β · r θ)'` in the flap equation and
//!   `−m e Ω² r cos β · w'` in the torsion equation, which are the paper's
//!   terms `−ρA e_p Ω² cos β (xθ)'` and `+ρA e_p Ω² x w' cos β` with
//!   `e_p = −e` and `r0 = 0`.
//!
//! Hamilton's principle then gives the equations of motion (Eqs. 16–19)
//!
//! ```text
//! m (ẅ − eθ̈) + EI w'''' − (T w')' + (c θ)' = q
//! −m e ẅ + (I_cg + m e²) θ̈ − GJ θ'' + ΔI Ω² cos2β θ − c w' = t
//! c(x) = m e Ω² (r0 + x) cos β
//! ```
//!
//! with the clamped root `w = w' = θ = 0` at `x = 0` (Eq. 28) and the natural
//! tip conditions `EI w'' = 0`, `EI w''' − T w' − c θ = 0`, `GJ θ' = 0` at
//! `x = l` (Eq. 29), which the weak form satisfies automatically.
//!
//! # Discretisation of the variational form
//!
//! Uniform mesh of `N` elements of length `h = l/N`. In each element, with
//! `ξ = (x − x_a)/h ∈ [0, 1]`:
//!
//! * `w` is a Hermite cubic, `w = N₁ w_a + N₂ w'_a + N₃ w_b + N₄ w'_b` with
//!   `N₁ = 1 − 3ξ² + 2ξ³`, `N₂ = h(ξ − 2ξ² + ξ³)`, `N₃ = 3ξ² − 2ξ³`,
//!   `N₄ = h(ξ³ − ξ²)`;
//! * `θ` is a quadratic Lagrange polynomial through the end nodes and the
//!   element mid-node, `θ = L₁ θ_a + L_m θ_m + L₂ θ_b` with
//!   `L₁ = (1 − ξ)(1 − 2ξ)`, `L_m = 4ξ(1 − ξ)`, `L₂ = ξ(2ξ − 1)`.
//!
//! The element matrices are (with `N`, `L` the shape-function columns)
//!
//! ```text
//! M_ww = ∫ m N Nᵀ,   M_wθ = −∫ m e N Lᵀ,   M_θθ = ∫ (I_cg + m e²) L Lᵀ
//! K_ww = ∫ (EI N'' N''ᵀ + T N' N'ᵀ),   K_wθ = −∫ c N' Lᵀ
//! K_θθ = ∫ (GJ L' L'ᵀ + ΔI Ω² cos2β L Lᵀ)
//! ```
//!
//! integrated with 5-point Gauss–Legendre quadrature, which is exact for
//! polynomial integrands up to degree 9 (the highest here is degree 6,
//! `T(x) N' N'ᵀ`), so the matrices are exact.
//!
//! # Global degrees of freedom
//!
//! The full (unconstrained) numbering is `4i + 0` → `w_i`, `4i + 1` → `w'_i`,
//! `4i + 2` → `θ_i` for node `i = 0..=N`, and `4i + 3` → the mid-node twist of
//! element `i`. The clamped root removes the first three (`w_0, w'_0, θ_0`), so
//! the **free** index is the full index minus 3:
//!
//! ```text
//! free: [θm_0, w_1, w'_1, θ_1, θm_1, w_2, w'_2, θ_2, …, θm_{N−1}, w_N, w'_N, θ_N]
//! ```
//!
//! giving `4N` free DOFs and matrices with half-bandwidth 6.
//!
//! # Eigenproblem
//!
//! [`Modes::solve`] solves `K φ = ω² M φ` for the lowest modes. A reduction
//! with the Cholesky factor of `M` resolves the lowest `ω²` only to an
//! absolute accuracy `≈ ε·ω²_max`, i.e. a relative error `≈ ε·ω²_max/ω²_1`
//! (measured: 3·10⁻⁵ on the first frequency at 400 elements), so the pencil
//! is inverted instead (spectral transformation):
//!
//! 1. banded Cholesky `K + σM = L Lᵀ` (`σ = 0` unless `K` is indefinite). The
//!    operator `A = (K + σM)⁻¹ M` is self-adjoint in the `M` inner product
//!    `⟨x, y⟩ = xᵀ M y` and has the eigenvalues `μ = 1/(ω² + σ)` with the same
//!    eigenvectors, so the lowest modes are its best-separated largest `μ`;
//! 2. shift-invert Lanczos on `A` in the `M` inner product: from a fixed
//!    pseudo-random start `q₁` (`q₁ᵀ M q₁ = 1`),
//!    `A q_j = β_{j−1} q_{j−1} + α_j q_j + β_j q_{j+1}` (one banded solve and
//!    one banded product per step), with full re-orthogonalisation of every
//!    new vector against all previous ones (classical Gram–Schmidt in the
//!    `M` inner product, applied twice), so that `Q_mᵀ M Q_m = I` and
//!    `A Q_m = Q_m T_m + β_m q_{m+1} e_mᵀ` hold to rounding. A vanishing
//!    `β_j` (invariant subspace, e.g. a repeated eigenvalue) restarts with a
//!    new pseudo-random vector `M`-orthogonal to `Q` (`β_j = 0` in `T_m`);
//! 3. Ritz pairs `(θ_i, y_i = Q_m s_i)`: the eigenvalues of the `m × m`
//!    tridiagonal `T_m` by implicit QL, its eigenvectors `s_i` by inverse
//!    iteration on `T_m`. `m = min(n, max(2 n_modes, n_modes + 20))` steps to
//!    begin with, extended until the residuals
//!    `‖A y_i − θ_i y_i‖_M = |β_m s_{m,i}|` are at most `10⁻⁸ θ_i` for the
//!    `n_modes` largest and at most a quarter of the gap `θ_n − θ_{n+1}` for
//!    the next one;
//! 4. a Ritz vector is accurate to `(|β_m s_{m,i}| + m ε θ_1)/δ_i` (`δ_i` the
//!    distance of `θ_i` to its neighbours; the second term bounds the
//!    rounding of the Lanczos relation). If that is at most `10⁻¹⁰` it is the
//!    mode shape (normalised to `φᵀ M φ = 1`); otherwise it starts inverse
//!    iteration on the banded `K − ω̃² M` at `ω̃² = 1/θ_i − σ` (LU with
//!    partial pivoting), `M`-orthogonalised against the modes already found;
//! 5. `ω² = φᵀ K φ` (Rayleigh quotient), evaluated with compensated dot
//!    products (as if in twice the working precision): a plain sum carries
//!    the rounding error `ε |φ|ᵀ|K||φ|` (about 10⁻⁹ relative on the first
//!    mode at 100 elements, growing as `N⁴`: the terms `K_ij φ_j` of a smooth
//!    shape cancel), the compensated one is the Rayleigh quotient of the
//!    assembled `K` to a few ulps. (The rounding of the assembled entries
//!    themselves still perturbs the eigenvalues of the exact model by up to
//!    that floor.);
//! 6. guard against a missed mode (Sylvester's law of inertia): the number of
//!    negative pivots of the banded `LDLᵀ` factorisation of `K − sM` is the
//!    number of eigenvalues below `s`; with `s` between the highest mode
//!    found and the upper bound `θ_{n+1} + r_{n+1}` of the next one (halfway
//!    in `μ`), it must equal `n_modes`.
//!
//! If the Lanczos process breaks down, does not converge within `n` steps,
//! or the inertia count disagrees, and for small problems (`n ≤ 60` DOFs, or
//! `n_modes` so large that the Lanczos basis would span the whole space), the
//! dense reduction supplies the shifts instead: `C = L⁻¹ M L⁻ᵀ` (eigenvalues
//! `μ`), Householder tridiagonalisation (nalgebra `SymmetricTridiagonal`),
//! Sturm bisection for the `n_modes` largest `μ`, then inverse iteration
//! from pseudo-random starts and step 5. It costs `O(n³)`; the Lanczos path
//! costs `O(n m (b + m))` for the half-bandwidth `b = 6`.
//!
//! The shapes are mass-orthonormal, `Φᵀ M Φ = I`.
//!
//! # Static solutions
//!
//! [`FeModel::static_solver`] factorises `K = L Lᵀ` (banded Cholesky; an
//! error names static divergence if `K` is not positive definite);
//! [`StaticSolver::solve`] solves `K u = f` by forward and back substitution
//! and refines `u` with the compensated residual `f − K u`.

use crate::numeric::dot;
use std::fmt;

use nalgebra::{DMatrix, DVector, SymmetricTridiagonal};

/// Number of elements used when nothing else is specified.
pub const DEFAULT_ELEMENTS: usize = 40;

/// Largest accepted number of elements (`solver.elements`).
pub const MAX_ELEMENTS: usize = 400;

/// Gauss–Legendre points and weights on `[0, 1]` (5 points, exact to degree 9).
pub(crate) const GAUSS: [(f64, f64); 5] = [
    (0.046_910_077_030_668_004, 0.118_463_442_528_094_54),
    (0.230_765_344_947_158_45, 0.239_314_335_249_683_23),
    (0.5, 0.284_444_444_444_444_45),
    (0.769_234_655_052_841_6, 0.239_314_335_249_683_23),
    (0.953_089_922_969_332, 0.118_463_442_528_094_54),
];

/// Uniform cross-section properties of the blade.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamSection {
    /// Flap bending stiffness `EI = D_b`, N m².
    pub ei: f64,
    /// Torsional stiffness `GJ = D_t`, N m².
    pub gj: f64,
    /// Mass per unit length `m = ρA`, kg/m.
    pub mass: f64,
    /// Mass polar moment of inertia per unit length about the CG, `I_cg`, kg m.
    pub polar_inertia: f64,
    /// Chordwise offset `e` of the CG from the shear centre, positive aft, m.
    pub offset: f64,
    /// `ΔI = ρA(κ_m2² − κ_m1²)`, kg m: the propeller-moment term of Eq. 19.
    pub inertia_difference: f64,
}

/// Blade geometry, operating point and mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamConfig {
    /// Blade length `l` from the clamped root to the tip, m.
    pub length: f64,
    /// Radius `r0` of the clamped root, m.
    pub root_offset: f64,
    /// Rotor speed `Ω`, rad/s.
    pub omega: f64,
    /// Pitch angle `β` of Eqs. 18–19, rad.
    pub pitch: f64,
    /// Number of finite elements `N`.
    pub elements: usize,
}

/// Errors of the structural model.
#[derive(Debug, Clone, PartialEq)]
pub enum StructureError {
    /// An input is non-finite or non-physical.
    InvalidInput {
        /// Name of the variable, e.g. `"section.EI"`.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// Why it was rejected.
        reason: &'static str,
    },
    /// The eigen-solution failed.
    Eigen(String),
    /// The static solution `K u = f` failed (e.g. static divergence: `K` is
    /// not positive definite).
    Static(String),
}

impl fmt::Display for StructureError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidInput {
                name,
                value,
                reason,
            } => write!(f, "{name} = {value}: {reason}"),
            Self::Eigen(msg) => write!(f, "modal analysis failed: {msg}"),
            Self::Static(msg) => write!(f, "static solution failed: {msg}"),
        }
    }
}

impl std::error::Error for StructureError {}

fn require(
    ok: bool,
    name: &'static str,
    value: f64,
    reason: &'static str,
) -> Result<(), StructureError> {
    if ok {
        Ok(())
    } else {
        Err(StructureError::InvalidInput {
            name,
            value,
            reason,
        })
    }
}

fn positive(name: &'static str, value: f64) -> Result<(), StructureError> {
    require(
        value.is_finite() && value > 0.0,
        name,
        value,
        "must be finite and positive",
    )
}

fn finite(name: &'static str, value: f64) -> Result<(), StructureError> {
    require(value.is_finite(), name, value, "must be finite")
}

fn non_negative(name: &'static str, value: f64) -> Result<(), StructureError> {
    require(
        value.is_finite() && value >= 0.0,
        name,
        value,
        "must be finite and non-negative",
    )
}

impl BeamSection {
    /// Mass moment of inertia per length about the shear centre, `I_cg + m e²`, kg m.
    pub fn inertia_about_shear_centre(&self) -> f64 {
        self.polar_inertia + self.mass * self.offset * self.offset
    }

    /// Checks that every property is finite and `EI, GJ, m, I_cg > 0`.
    ///
    /// # Errors
    /// [`StructureError::InvalidInput`] naming the first offending field.
    pub fn validate(&self) -> Result<(), StructureError> {
        positive("section.EI", self.ei)?;
        positive("section.GJ", self.gj)?;
        positive("section.mass", self.mass)?;
        positive("section.polar_inertia", self.polar_inertia)?;
        finite("section.offset", self.offset)?;
        finite("section.inertia_difference", self.inertia_difference)
    }
}

impl BeamConfig {
    /// Checks `l > 0`, `r0 ≥ 0`, `Ω ≥ 0`, finite `β` and
    /// `1 ≤ N ≤ MAX_ELEMENTS`.
    ///
    /// # Errors
    /// [`StructureError::InvalidInput`] naming the first offending field.
    pub fn validate(&self) -> Result<(), StructureError> {
        positive("blade.length", self.length)?;
        non_negative("blade.root_offset", self.root_offset)?;
        non_negative("rotor.omega", self.omega)?;
        finite("rotor.pitch", self.pitch)?;
        require(
            (1..=MAX_ELEMENTS).contains(&self.elements),
            "solver.elements",
            self.elements as f64,
            "must be between 1 and 400",
        )
    }
}

/// Kind of a free degree of freedom.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DofKind {
    /// Nodal flap deflection `w`.
    Deflection,
    /// Nodal flap slope `w'`.
    Slope,
    /// Nodal twist `θ` at an element end node.
    Twist,
    /// Twist `θ` at an element mid-node.
    MidTwist,
}

/// Uniform mesh and its DOF map (see the module documentation for the
/// numbering).
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    nodes: Vec<f64>,
    length: f64,
}

impl Mesh {
    /// Uniform mesh of `elements` elements on `[0, length]`.
    ///
    /// # Panics
    /// If `elements == 0`.
    pub fn uniform(length: f64, elements: usize) -> Self {
        assert!(elements > 0, "a mesh needs at least one element");
        let h = length / elements as f64;
        let nodes = (0..=elements)
            .map(|i| if i == elements { length } else { i as f64 * h })
            .collect();
        Self { nodes, length }
    }

    /// End-node positions `x_0 = 0 < … < x_N = l`, m.
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// Number of elements `N`.
    pub fn n_elements(&self) -> usize {
        self.nodes.len() - 1
    }

    /// Element length `h = l/N`, m.
    pub fn element_length(&self) -> f64 {
        self.length / self.n_elements() as f64
    }

    /// Blade length `l`, m.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Number of free DOFs, `4N`.
    pub fn n_free_dofs(&self) -> usize {
        4 * self.n_elements()
    }

    fn free(full: usize) -> Option<usize> {
        full.checked_sub(3)
    }

    /// Free index of the deflection `w` at `node` (`None` at the clamped root).
    pub fn w_dof(&self, node: usize) -> Option<usize> {
        Self::free(4 * node)
    }

    /// Free index of the slope `w'` at `node` (`None` at the clamped root).
    pub fn slope_dof(&self, node: usize) -> Option<usize> {
        Self::free(4 * node + 1)
    }

    /// Free index of the twist `θ` at `node` (`None` at the clamped root).
    pub fn theta_dof(&self, node: usize) -> Option<usize> {
        Self::free(4 * node + 2)
    }

    /// Free index of the mid-node twist of `element`.
    pub fn mid_theta_dof(&self, element: usize) -> usize {
        4 * element
    }

    /// Kind of the free DOF `index`.
    pub fn dof_kind(&self, index: usize) -> DofKind {
        match (index + 3) % 4 {
            0 => DofKind::Deflection,
            1 => DofKind::Slope,
            2 => DofKind::Twist,
            _ => DofKind::MidTwist,
        }
    }

    /// Free indices of the element DOFs in the local order
    /// `[w_a, w'_a, w_b, w'_b, θ_a, θ_m, θ_b]` (`None` = clamped).
    pub fn element_dofs(&self, element: usize) -> [Option<usize>; 7] {
        let b = 4 * element;
        [
            Self::free(b),
            Self::free(b + 1),
            Self::free(b + 4),
            Self::free(b + 5),
            Self::free(b + 2),
            Self::free(b + 3),
            Self::free(b + 6),
        ]
    }

    /// Element containing `x` (clamped to `[0, l]`) and the local coordinate
    /// `ξ ∈ [0, 1]`.
    pub fn locate(&self, x: f64) -> (usize, f64) {
        let n = self.n_elements();
        let h = self.element_length();
        let x = x.clamp(0.0, self.length);
        let e = ((x / h).floor() as usize).min(n - 1);
        (e, ((x - self.nodes[e]) / h).clamp(0.0, 1.0))
    }
}

/// Hermite cubic shape functions and their first and second `x`-derivatives
/// at `ξ` for an element of length `h`.
fn hermite(xi: f64, h: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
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
fn lagrange(xi: f64, h: f64) -> ([f64; 3], [f64; 3]) {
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
fn poly(coeffs: &[f64], x: f64) -> f64 {
    coeffs.iter().rev().fold(0.0, |acc, &c| acc * x + c)
}

/// Constrained (free-DOF) global finite-element matrices of the blade.
#[derive(Debug, Clone)]
pub struct FeModel {
    /// Consistent mass matrix `M` (free DOFs), symmetric positive definite.
    pub mass: DMatrix<f64>,
    /// Stiffness matrix `K = K_s + K_T + K_p + K_c` (free DOFs), symmetric.
    pub stiffness: DMatrix<f64>,
    /// Mesh and DOF map.
    pub mesh: Mesh,
    /// Section used for the assembly.
    pub section: BeamSection,
    /// Configuration used for the assembly.
    pub config: BeamConfig,
}

impl FeModel {
    /// Validates the inputs and assembles `M` and `K` from the element
    /// matrices of the module documentation (energies of Eqs. 16–20; clamped
    /// root of Eq. 28 by deleting `w_0, w'_0, θ_0`).
    ///
    /// # Errors
    /// [`StructureError::InvalidInput`] for a non-finite or non-physical
    /// section or configuration value.
    pub fn assemble(section: &BeamSection, config: &BeamConfig) -> Result<Self, StructureError> {
        section.validate()?;
        config.validate()?;
        let mesh = Mesh::uniform(config.length, config.elements);
        let n = mesh.n_free_dofs();
        let h = mesh.element_length();
        let s = section;
        let (l, r0, om2) = (config.length, config.root_offset, config.omega.powi(2));
        let i_sc = s.inertia_about_shear_centre();
        let k_prop = s.inertia_difference * om2 * (2.0 * config.pitch).cos();
        let c_coef = s.mass * s.offset * om2 * config.pitch.cos();

        // Shape functions at the Gauss points (identical for every element).
        let shapes: [_; 5] = GAUSS.map(|(xi, wt)| (xi, wt * h, hermite(xi, h), lagrange(xi, h)));

        let mut mass = DMatrix::<f64>::zeros(n, n);
        let mut stiff = DMatrix::<f64>::zeros(n, n);
        for e in 0..mesh.n_elements() {
            let xa = mesh.nodes[e];
            let mut me = [[0.0; 7]; 7];
            let mut ke = [[0.0; 7]; 7];
            for &(xi, wt, (nw, nd, ndd), (lt, ld)) in &shapes {
                let x = xa + xi * h;
                let tension = s.mass * om2 * (r0 * (l - x) + 0.5 * (l * l - x * x));
                let c = c_coef * (r0 + x);
                for i in 0..4 {
                    for j in 0..4 {
                        me[i][j] += wt * s.mass * nw[i] * nw[j];
                        ke[i][j] += wt * (s.ei * ndd[i] * ndd[j] + tension * nd[i] * nd[j]);
                    }
                    for j in 0..3 {
                        let mc = -wt * s.mass * s.offset * nw[i] * lt[j];
                        let kc = -wt * c * nd[i] * lt[j];
                        me[i][4 + j] += mc;
                        me[4 + j][i] += mc;
                        ke[i][4 + j] += kc;
                        ke[4 + j][i] += kc;
                    }
                }
                for i in 0..3 {
                    for j in 0..3 {
                        me[4 + i][4 + j] += wt * i_sc * lt[i] * lt[j];
                        ke[4 + i][4 + j] += wt * (s.gj * ld[i] * ld[j] + k_prop * lt[i] * lt[j]);
                    }
                }
            }
            let dofs = mesh.element_dofs(e);
            for (a, ga) in dofs.iter().enumerate() {
                let Some(ga) = *ga else { continue };
                for (b, gb) in dofs.iter().enumerate() {
                    let Some(gb) = *gb else { continue };
                    mass[(ga, gb)] += me[a][b];
                    stiff[(ga, gb)] += ke[a][b];
                }
            }
        }
        Ok(Self {
            mass,
            stiffness: stiff,
            mesh,
            section: *section,
            config: *config,
        })
    }

    /// Number of free DOFs (`4N`).
    pub fn n_dofs(&self) -> usize {
        self.mesh.n_free_dofs()
    }

    /// Consistent load vector `f = ∫ (q N + t L) dx` of a distributed flap
    /// force `q(x) = Σ_k a_k x^k` (N/m, `a = force_poly`) and torque
    /// `t(x) = Σ_k b_k x^k` (N m/m, `b = torque_poly`), `x` in metres from
    /// the root. The 5-point rule makes it exact for polynomials up to degree
    /// 6, so `fᵀu = ∫ (q w + t θ) dx` for any FE field `u`.
    pub fn load_vector(&self, force_poly: &[f64], torque_poly: &[f64]) -> DVector<f64> {
        let mut f = DVector::zeros(self.n_dofs());
        let h = self.mesh.element_length();
        for e in 0..self.mesh.n_elements() {
            let xa = self.mesh.nodes[e];
            let mut fe = [0.0; 7];
            for &(xi, wt) in &GAUSS {
                let x = xa + xi * h;
                let (q, t) = (poly(force_poly, x) * wt * h, poly(torque_poly, x) * wt * h);
                let (nw, _, _) = hermite(xi, h);
                let (lt, _) = lagrange(xi, h);
                for i in 0..4 {
                    fe[i] += q * nw[i];
                }
                for i in 0..3 {
                    fe[4 + i] += t * lt[i];
                }
            }
            for (a, g) in self.mesh.element_dofs(e).iter().enumerate() {
                if let Some(g) = *g {
                    f[g] += fe[a];
                }
            }
        }
        f
    }

    /// Physical `(w, w_x, θ)` at station `x` (clamped to `[0, l]`) of the
    /// free-DOF vector `u`, by the element interpolation.
    ///
    /// # Panics
    /// If `u.len() != self.n_dofs()`.
    pub fn interpolate(&self, u: &DVector<f64>, x: f64) -> (f64, f64, f64) {
        assert_eq!(u.len(), self.n_dofs(), "vector length must equal n_dofs()");
        let (e, xi) = self.mesh.locate(x);
        let h = self.mesh.element_length();
        let (nw, nd, _) = hermite(xi, h);
        let (lt, _) = lagrange(xi, h);
        let dofs = self.mesh.element_dofs(e);
        let val = |a: usize| dofs[a].map_or(0.0, |g| u[g]);
        let (mut w, mut wx, mut th) = (0.0, 0.0, 0.0);
        for i in 0..4 {
            w += nw[i] * val(i);
            wx += nd[i] * val(i);
        }
        for (i, l) in lt.iter().enumerate() {
            th += l * val(4 + i);
        }
        (w, wx, th)
    }

    /// Free-DOF vector interpolating the fields: `w(x)` returns `(w, w_x)`
    /// at a node, `theta(x)` the twist at end and mid nodes. Root values are
    /// dropped (they are clamped to zero). Cubic `w` and quadratic `θ` are
    /// reproduced exactly.
    pub fn nodal_vector(
        &self,
        w: impl Fn(f64) -> (f64, f64),
        theta: impl Fn(f64) -> f64,
    ) -> DVector<f64> {
        let mut u = DVector::zeros(self.n_dofs());
        let nodes = &self.mesh.nodes;
        for (i, &x) in nodes.iter().enumerate().skip(1) {
            let (wv, ws) = w(x);
            let free = |dof: Option<usize>| dof.expect("nodes past the root are free");
            u[free(self.mesh.w_dof(i))] = wv;
            u[free(self.mesh.slope_dof(i))] = ws;
            u[free(self.mesh.theta_dof(i))] = theta(x);
        }
        for e in 0..self.mesh.n_elements() {
            u[self.mesh.mid_theta_dof(e)] = theta(0.5 * (nodes[e] + nodes[e + 1]));
        }
        u
    }

    /// `K⁻¹` for static solutions `K u = f`: the banded Cholesky factor
    /// `K = L Lᵀ` of the stiffness (half-bandwidth 6; every entry is checked
    /// to be finite, only the lower triangle is used), see
    /// [`StaticSolver::solve`].
    ///
    /// # Errors
    /// [`StructureError::Static`] if `K` does not match the mesh or is not
    /// positive definite (static divergence, possible only for a strongly
    /// negative propeller-moment term), or has non-finite entries.
    pub fn static_solver(&self) -> Result<StaticSolver, StructureError> {
        let n = self.n_dofs();
        if self.stiffness.shape() != (n, n) {
            return Err(StructureError::Static(
                "stiffness matrix size differs from the mesh".into(),
            ));
        }
        let k = Band::lower_of(&self.stiffness)
            .ok_or_else(|| StructureError::Static("non-finite stiffness matrix entry".into()))?;
        let zero = Band {
            n,
            b: k.b,
            data: vec![0.0; k.data.len()],
        };
        let chol = k.cholesky(&zero, 0.0).ok_or_else(|| {
            StructureError::Static(
                "the stiffness matrix is not positive definite (static divergence)".into(),
            )
        })?;
        Ok(StaticSolver {
            k: BlockRows::new(&k),
            chol,
        })
    }
}

/// Solver of `K u = f` by the banded Cholesky factor of the stiffness
/// ([`FeModel::static_solver`]).
#[derive(Debug, Clone)]
pub struct StaticSolver {
    chol: Cholesky,
    k: BlockRows,
}

impl StaticSolver {
    /// `u = K⁻¹ f`: forward and back substitution with the banded factor,
    /// then iterative refinement `u ← u + K⁻¹ (f − K u)` with the residual
    /// evaluated by compensated dot products, until the correction is below
    /// `ε |u|` (at most three steps). A plain solve carries a relative error
    /// up to `ε |K||u| / |f|` (≈ 10⁻¹¹ for a distributed load on the
    /// 40-element blade: the entries `K_ij u_j` of a smooth deflection
    /// cancel); the refinement reduces it to rounding of `u` itself while
    /// `ε κ(K) ≪ 1`.
    ///
    /// # Panics
    /// If `f.len()` differs from the number of DOFs of the model.
    pub fn solve(&self, f: &DVector<f64>) -> DVector<f64> {
        assert_eq!(f.len(), self.chol.l.n, "vector length must equal n_dofs()");
        let mut u = f.clone();
        self.chol.solve(u.as_mut_slice());
        for _ in 0..3 {
            let mut r = self.k.residual_accurate(u.as_slice(), f.as_slice());
            self.chol.solve(&mut r);
            let (size, correction) = (u.amax(), r.iter().fold(0.0_f64, |a, v| a.max(v.abs())));
            for (ui, ri) in u.iter_mut().zip(&r) {
                *ui += ri;
            }
            if correction.is_nan() || correction <= f64::EPSILON * size {
                break;
            }
        }
        u
    }

    /// Number of DOFs.
    pub fn n_dofs(&self) -> usize {
        self.chol.l.n
    }
}

/// Dominant motion of a mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeKind {
    /// Flap-bending governed (`bending_share ≥ ½`).
    Bending,
    /// Torsion governed (`bending_share < ½`).
    Torsion,
}

/// Natural modes of an [`FeModel`].
#[derive(Debug, Clone)]
pub struct Modes {
    /// Rotor speed `Ω` of the model, rad/s.
    pub omega: f64,
    /// Eigenvalues `ω²`, (rad/s)², ascending.
    pub eigenvalues: Vec<f64>,
    /// Natural frequencies `f = √(ω²)/2π`, Hz, ascending. A negative
    /// eigenvalue (static divergence, possible only for a strongly negative
    /// propeller-moment term) is reported as `−√(−ω²)/2π`.
    pub frequencies: Vec<f64>,
    /// Mode shapes (free DOFs × modes), mass-normalised, `Φᵀ M Φ = I`.
    /// Sign: the tip deflection `w(l)` is positive for bending modes and the
    /// tip twist `θ(l)` is positive for torsion modes (if that tip value
    /// vanishes, the largest-magnitude component is made positive).
    pub shapes: DMatrix<f64>,
    /// Classification of every mode from `bending_share`.
    pub kinds: Vec<ModeKind>,
    /// Bending share `E_w / (E_w + E_θ)` of the modal kinetic energy with
    /// `E_w = ∫ m w² dx = φ_wᵀ M_ww φ_w` (translation of the shear centre)
    /// and `E_θ = ∫ (I_cg + m e²) θ² dx = φ_θᵀ M_θθ φ_θ` (rotation about it);
    /// the inertial cross term `−2∫ m e w θ dx` is excluded.
    pub bending_share: Vec<f64>,
}

impl Modes {
    /// Solves `K φ = ω² M φ` for the lowest `n_modes` modes (see the module
    /// documentation, *Eigenproblem*): banded Cholesky `K + σM = L Lᵀ`;
    /// shift-invert Lanczos on `A = (K + σM)⁻¹ M` (self-adjoint in the `M`
    /// inner product, eigenvalues `μ = 1/(ω² + σ)`) with full
    /// re-orthogonalisation (classical Gram–Schmidt, twice), until the
    /// `n_modes` largest Ritz values have converged
    /// (`|β_m s_{m,i}| ≤ 10⁻⁸ θ_i`); each Ritz vector taken as the shape if
    /// it is accurate to `10⁻¹⁰`, else refined by inverse iteration on the
    /// banded pencil at `1/θ_i − σ`, `M`-orthogonalised against the modes
    /// already found; Rayleigh quotients `ω² = φᵀKφ` by compensated dot
    /// products; a Sylvester inertia count of `K − sM` (`s` just above the
    /// highest mode found) that must equal `n_modes`. If that guard fails, if
    /// Lanczos breaks down or does not converge, and for `n ≤ 60` DOFs (or
    /// when the Lanczos basis would span the whole space), the dense
    /// reduction (Householder tridiagonalisation of `L⁻¹ M L⁻ᵀ`, Sturm
    /// bisection, inverse iteration) is used instead. Then ascending order
    /// and the sign convention of [`Modes::shapes`]. Every entry of
    /// `model.mass` and `model.stiffness` is checked to be finite; only their
    /// lower triangles are used.
    ///
    /// # Errors
    /// [`StructureError::InvalidInput`] (`solver.modes`) unless
    /// `1 ≤ n_modes ≤ n_dofs`; [`StructureError::Eigen`] if the matrices are
    /// inconsistent with the mesh, non-finite, or `M` is not positive
    /// definite, or if inverse iteration fails.
    pub fn solve(model: &FeModel, n_modes: usize) -> Result<Self, StructureError> {
        Self::solve_with(model, n_modes, None).map(|(modes, _)| modes)
    }

    /// [`Modes::solve`] with the path forced (`Some`) or chosen by size
    /// (`None`); also returns the path that produced the modes (a forced
    /// Lanczos path still falls back to the dense one if its guard fails).
    fn solve_with(
        model: &FeModel,
        n_modes: usize,
        force: Option<Method>,
    ) -> Result<(Self, Method), StructureError> {
        let n = model.n_dofs();
        require(
            (1..=n).contains(&n_modes),
            "solver.modes",
            n_modes as f64,
            "must be between 1 and the number of free DOFs",
        )?;
        if model.mass.shape() != (n, n) || model.stiffness.shape() != (n, n) {
            return Err(StructureError::Eigen(
                "matrix size differs from the mesh".into(),
            ));
        }
        let pencil = Pencil::new(model)?;
        let try_lanczos = match force {
            Some(Method::Dense) => false,
            Some(Method::Lanczos) => true,
            None => n > DENSE_MAX_DOFS && lanczos_steps(n, n_modes) < n,
        };
        let lanczos = if try_lanczos {
            lanczos_modes(&pencil, n_modes)
        } else {
            None
        };
        let (mut found, method) = match lanczos {
            Some(found) => (found, Method::Lanczos),
            None => (dense_modes(&pencil, n_modes)?, Method::Dense),
        };
        found.sort_by(|p, q| p.0.total_cmp(&q.0));
        Ok((Self::finish(model, &pencil.mb, found), method))
    }

    /// Ascending eigenpairs `(ω², φ, Mφ)` → frequencies, kinds, bending
    /// shares and the sign convention of [`Modes::shapes`].
    fn finish(model: &FeModel, mb: &Band, found: Found) -> Self {
        let n = model.n_dofs();
        let b = mb.b;
        let mesh = &model.mesh;
        let tip = mesh.n_elements();
        let is_w: Vec<bool> = (0..n)
            .map(|i| matches!(mesh.dof_kind(i), DofKind::Deflection | DofKind::Slope))
            .collect();
        let (mut xw, mut xt) = (vec![0.0; n], vec![0.0; n]);
        let mut shapes = DMatrix::<f64>::zeros(n, found.len());
        let mut eigenvalues = Vec::with_capacity(found.len());
        let mut frequencies = Vec::with_capacity(found.len());
        let mut kinds = Vec::with_capacity(found.len());
        let mut bending_share = Vec::with_capacity(found.len());
        for (k, (lam, mut phi, _)) in found.into_iter().enumerate() {
            eigenvalues.push(lam);
            frequencies.push(lam.signum() * lam.abs().sqrt() / std::f64::consts::TAU);
            // E_w = φ_wᵀ M_ww φ_w and E_θ = φ_θᵀ M_θθ φ_θ from the lower band.
            let (mut ew, mut et) = (0.0, 0.0);
            let x = phi.as_slice();
            // xw, xt: the w and the θ components of φ.
            for i in 0..n {
                xw[i] = if is_w[i] { x[i] } else { 0.0 };
                xt[i] = x[i] - xw[i];
            }
            for i in 0..n {
                let row = &mb.data[i * (b + 1)..(i + 1) * (b + 1)];
                let (src, acc) = if is_w[i] {
                    (&xw, &mut ew)
                } else {
                    (&xt, &mut et)
                };
                let mut r = 0.5 * row[0] * x[i];
                for d in 1..=b.min(i) {
                    r += row[d] * src[i - d];
                }
                *acc += 2.0 * r * x[i];
            }
            let share = ew / (ew + et);
            let kind = if share >= 0.5 {
                ModeKind::Bending
            } else {
                ModeKind::Torsion
            };
            // The tip node is always free (N ≥ 1); fall back to the largest
            // component should it not be.
            let reference = match kind {
                ModeKind::Bending => mesh.w_dof(tip),
                ModeKind::Torsion => mesh.theta_dof(tip),
            }
            .filter(|&r| r < n);
            let pivot = match reference {
                Some(r) if phi[r].abs() > 1e-9 * phi.amax() => phi[r],
                _ => phi
                    .iter()
                    .copied()
                    .fold(0.0_f64, |p, v| if v.abs() > p.abs() { v } else { p }),
            };
            if pivot < 0.0 {
                phi.neg_mut();
            }
            shapes.set_column(k, &phi);
            bending_share.push(share);
            kinds.push(kind);
        }
        Self {
            omega: model.config.omega,
            eigenvalues,
            frequencies,
            shapes,
            kinds,
            bending_share,
        }
    }

    /// Number of modes held.
    pub fn len(&self) -> usize {
        self.frequencies.len()
    }

    /// `true` if no mode is held (never the case for a solved model).
    pub fn is_empty(&self) -> bool {
        self.frequencies.is_empty()
    }

    /// Frequency (Hz) of the `n`-th (1-based) mode of `kind` among the held
    /// modes, or `None`.
    pub fn nth(&self, kind: ModeKind, n: usize) -> Option<f64> {
        let i = self.nth_index(kind, n)?;
        Some(self.frequencies[i])
    }

    /// Index (into `frequencies`, `shapes` columns) of the `n`-th (1-based)
    /// mode of `kind`, or `None`.
    pub fn nth_index(&self, kind: ModeKind, n: usize) -> Option<usize> {
        self.kinds
            .iter()
            .enumerate()
            .filter(|&(_, &k)| k == kind)
            .nth(n.checked_sub(1)?)
            .map(|(i, _)| i)
    }
}

/// Lower band of a symmetric matrix: `get(i, d) = A[i, i − d]`, `0 ≤ d ≤ b`.
#[derive(Debug, Clone)]
struct Band {
    n: usize,
    b: usize,
    data: Vec<f64>,
}

/// `true` if every entry is finite: `v·0` is `0` for a finite `v` and NaN
/// otherwise, summed in eight independent lanes (vectorisable).
fn all_finite(x: &[f64]) -> bool {
    let mut acc = [0.0_f64; 8];
    let chunks = x.chunks_exact(8);
    let tail = chunks.remainder().iter().fold(0.0, |a, v| a + v * 0.0);
    for c in chunks {
        for l in 0..8 {
            acc[l] += c[l] * 0.0;
        }
    }
    acc.iter().sum::<f64>() + tail == 0.0
}

/// Index of the last entry of `x` that is not `±0` (NaN counts as
/// non-zero), scanning blocks of 8 from the end.
fn last_nonzero(x: &[f64]) -> Option<usize> {
    let mut end = x.len();
    while end > 0 {
        let begin = end.saturating_sub(8);
        let block = &x[begin..end];
        if block.iter().fold(0_u64, |acc, v| acc | (v.to_bits() << 1)) != 0 {
            return block.iter().rposition(|&v| v != 0.0).map(|p| begin + p);
        }
        end = begin;
    }
    None
}

impl Band {
    /// Lower band of `a`, with `b` the actual lower half-bandwidth, or
    /// `None` if any entry of `a` (either triangle) is not finite: one pass
    /// over each column, which also finds its last non-zero below the band.
    fn lower_of(a: &DMatrix<f64>) -> Option<Self> {
        let n = a.nrows();
        let s = a.as_slice();
        let mut b = 0;
        for (j, col) in s.chunks_exact(n.max(1)).enumerate().take(n) {
            if !all_finite(col) {
                return None;
            }
            // Only rows below j + b can widen the band.
            let start = j + b + 1;
            if start < n
                && let Some(p) = last_nonzero(&col[start..])
            {
                b = start + p - j;
            }
        }
        let w = b + 1;
        let mut data = vec![0.0; n * w];
        for (j, col) in s.chunks_exact(n.max(1)).enumerate().take(n) {
            for d in 0..=b.min(n - 1 - j) {
                data[(j + d) * w + d] = col[j + d];
            }
        }
        Some(Self { n, b, data })
    }

    /// The same matrix stored with a (larger) half-bandwidth `b`.
    fn widened(self, b: usize) -> Self {
        if b == self.b {
            return self;
        }
        let mut data = vec![0.0; self.n * (b + 1)];
        for i in 0..self.n {
            for d in 0..=self.b.min(i) {
                data[i * (b + 1) + d] = self.get(i, d);
            }
        }
        Self { n: self.n, b, data }
    }

    fn get(&self, i: usize, d: usize) -> f64 {
        self.data[i * (self.b + 1) + d]
    }

    /// Symmetric entry `A[r, c]` (zero outside the band).
    fn sym(&self, r: usize, c: usize) -> f64 {
        let (i, j) = if r >= c { (r, c) } else { (c, r) };
        if i - j <= self.b {
            self.get(i, i - j)
        } else {
            0.0
        }
    }

    /// `max_i Σ_j |A_ij|`.
    fn inf_norm(&self) -> f64 {
        let mut rows = vec![0.0; self.n];
        for i in 0..self.n {
            rows[i] += self.get(i, 0).abs();
            for d in 1..=self.b.min(i) {
                rows[i] += self.get(i, d).abs();
                rows[i - d] += self.get(i, d).abs();
            }
        }
        rows.into_iter().fold(0.0, f64::max)
    }

    /// Banded Cholesky factor of `self + sigma·m` (`m` of the same
    /// bandwidth), or `None` if that matrix is not positive definite.
    fn cholesky(&self, m: &Band, sigma: f64) -> Option<Cholesky> {
        let (n, b) = (self.n, self.b);
        let w = b + 1;
        let mut l = vec![0.0; n * w];
        let mut inv_diag = vec![0.0; n];
        let mut row = vec![0.0; w];
        for i in 0..n {
            let lo = i.saturating_sub(b);
            // Row i of L, row[d] = L[i, i − d], built in a local copy.
            for j in lo..=i {
                let d = i - j;
                let mut s = self.data[i * w + d] + sigma * m.data[i * w + d];
                // Σ_{k = lo}^{j − 1} L[i, k] L[j, k]: L[i, k] = row[i − k]
                // for i − k = d + 1 ..= i − lo, L[j, k] at j − k = 1 ..= j − lo.
                if d == 0 {
                    for a in &row[1..=i - lo] {
                        s -= a * a;
                    }
                } else {
                    let rj = &l[j * w + 1..j * w + 1 + (j - lo)];
                    for (a, c) in row[d + 1..=i - lo].iter().zip(rj) {
                        s -= a * c;
                    }
                }
                if d == 0 {
                    if !(s > 0.0 && s.is_finite()) {
                        return None;
                    }
                    row[0] = s.sqrt();
                    inv_diag[i] = 1.0 / row[0];
                } else {
                    row[d] = s * inv_diag[j];
                }
            }
            l[i * w..i * w + (i - lo) + 1].copy_from_slice(&row[..=i - lo]);
        }
        Some(Cholesky::new(Band { n, b, data: l }, inv_diag))
    }
}

/// Lanes of [`BlockRows`].
const LANES: usize = 4;

/// A symmetric band matrix as full rows (`2b + 1` entries, row `i` holding
/// columns `i − b ..= i + b`, zero outside the matrix), stored in blocks of
/// [`LANES`] consecutive rows interleaved entry by entry, so that products
/// and the compensated form below work on four independent rows at a time.
#[derive(Debug, Clone)]
struct BlockRows {
    n: usize,
    b: usize,
    /// Block `r`, entry `t`, lane `l` at `(r (2b + 1) + t) LANES + l`.
    data: Vec<f64>,
    /// Veltkamp halves of `data` (for the compensated form).
    hi: Vec<f64>,
    lo: Vec<f64>,
}

/// Veltkamp splitting `a = hi + lo` into halves of at most 26 significant
/// bits, so that products of halves are exact.
fn split(a: f64) -> (f64, f64) {
    const FACTOR: f64 = 134_217_729.0; // 2^27 + 1
    let t = FACTOR * a;
    let hi = t - (t - a);
    (hi, a - hi)
}

impl BlockRows {
    fn new(a: &Band) -> Self {
        let (n, b) = (a.n, a.b);
        let width = 2 * b + 1;
        let blocks = n.div_ceil(LANES);
        let mut data = vec![0.0; blocks * width * LANES];
        let at = |i: usize, t: usize| (i / LANES * width + t) * LANES + i % LANES;
        for i in 0..n {
            for d in 0..=b.min(i) {
                // A[i, i − d] is entry b − d of row i and entry b + d of row i − d.
                let v = a.get(i, d);
                data[at(i, b - d)] = v;
                data[at(i - d, b + d)] = v;
            }
        }
        let (hi, lo) = data.iter().map(|&v| split(v)).unzip();
        Self { n, b, data, hi, lo }
    }

    /// `x` with `b` zeros before and enough after for the last block.
    fn padded(&self, x: &[f64]) -> Vec<f64> {
        let mut p = vec![0.0; self.n.div_ceil(LANES) * LANES + 2 * self.b];
        p[self.b..self.b + self.n].copy_from_slice(x);
        p
    }

    /// `y = A x`.
    fn mul_into(&self, x: &[f64], y: &mut [f64]) {
        let width = 2 * self.b + 1;
        let xp = self.padded(x);
        for (r, block) in self.data.chunks_exact(width * LANES).enumerate() {
            let mut acc = [0.0; LANES];
            for (t, a) in block.chunks_exact(LANES).enumerate() {
                let xs = &xp[r * LANES + t..r * LANES + t + LANES];
                for l in 0..LANES {
                    acc[l] += a[l] * xs[l];
                }
            }
            for (l, v) in acc.iter().enumerate() {
                if let Some(yi) = y.get_mut(r * LANES + l) {
                    *yi = *v;
                }
            }
        }
    }

    /// `xᵀ A x` accurate to a few ulps of the result even when it is much
    /// smaller than `|x|ᵀ|A||x|` (the rounding floor of the plain sum, about
    /// 10⁻⁹ relative for the first blade mode at 100 elements): the
    /// compensated dot product of Ogita, Rump & Oishi (2005, *Dot2*), as if
    /// in twice the working precision, for each `(A x)_i`, kept as a pair
    /// `hi + lo`, then for `Σ x_i (A x)_i`. A product `a·x = p + e` is split
    /// error-free by Dekker's algorithm, a sum `s + p = s' + f` by Knuth's;
    /// the errors `e + f` are accumulated in plain arithmetic.
    fn quadratic_form_accurate(&self, x: &[f64]) -> f64 {
        let width = 2 * self.b + 1;
        let xp = self.padded(x);
        let (xh, xl): (Vec<f64>, Vec<f64>) = xp.iter().map(|&v| split(v)).unzip();
        let mut acc = Dot2Lanes::default();
        for r in 0..self.n.div_ceil(LANES) {
            let mut row = Dot2Lanes::default();
            for t in 0..width {
                let (o, xo) = ((r * width + t) * LANES, r * LANES + t);
                row.add(
                    [&self.data[o..], &self.hi[o..], &self.lo[o..]],
                    [&xp[xo..], &xh[xo..], &xl[xo..]],
                );
            }
            // Σ x_i (hi_i + lo_i) over the rows of the block.
            let xo = self.b + r * LANES;
            let xs = [&xp[xo..], &xh[xo..], &xl[xo..]];
            for part in row.parts() {
                let (ph, pl): (Vec<f64>, Vec<f64>) = part.iter().map(|&v| split(v)).unzip();
                acc.add([&part, &ph, &pl], xs);
            }
        }
        let mut total = Dot2::default();
        for part in acc.parts() {
            for v in part {
                total.add(v, 1.0);
            }
        }
        total.value()
    }

    /// The residual `f − A x`, each entry by the compensated dot product
    /// (accurate to a few ulps of itself even when `|f − A x| ≪ |A||x|`).
    fn residual_accurate(&self, x: &[f64], f: &[f64]) -> Vec<f64> {
        let width = 2 * self.b + 1;
        let neg: Vec<f64> = x.iter().map(|v| -v).collect();
        let xp = self.padded(&neg);
        let (xh, xl): (Vec<f64>, Vec<f64>) = xp.iter().map(|&v| split(v)).unzip();
        let fp = self.padded(f);
        let (fh, fl): (Vec<f64>, Vec<f64>) = fp.iter().map(|&v| split(v)).unzip();
        let (one, zero) = ([1.0; LANES], [0.0; LANES]);
        let mut r = vec![0.0; self.n];
        for blk in 0..self.n.div_ceil(LANES) {
            let mut row = Dot2Lanes::default();
            let fo = self.b + blk * LANES;
            row.add([&fp[fo..], &fh[fo..], &fl[fo..]], [&one, &one, &zero]);
            for t in 0..width {
                let (o, xo) = ((blk * width + t) * LANES, blk * LANES + t);
                row.add(
                    [&self.data[o..], &self.hi[o..], &self.lo[o..]],
                    [&xp[xo..], &xh[xo..], &xl[xo..]],
                );
            }
            let [hi, lo] = row.parts();
            for l in 0..LANES {
                if let Some(ri) = r.get_mut(blk * LANES + l) {
                    *ri = hi[l] + lo[l];
                }
            }
        }
        r
    }
}

/// [`LANES`] independent compensated dot products (Ogita, Rump & Oishi
/// 2005, *Dot2*): running sums `s` and accumulated rounding errors `c` of the
/// error-free transformations `a·x = p + e` (Dekker's product of the
/// pre-split halves) and `s + p = s' + f` (Knuth's sum).
#[derive(Debug, Clone, Copy, Default)]
struct Dot2Lanes {
    s: [f64; LANES],
    c: [f64; LANES],
}

impl Dot2Lanes {
    /// Adds `a_l x_l` to lane `l`; `a = [a, hi(a), lo(a)]`, `x` likewise
    /// (at least [`LANES`] entries each).
    #[inline(always)]
    fn add(&mut self, a: [&[f64]; 3], x: [&[f64]; 3]) {
        let ([a, ah, al], [x, xh, xl]) = (a.map(|v| &v[..LANES]), x.map(|v| &v[..LANES]));
        for l in 0..LANES {
            let p = a[l] * x[l];
            let e = al[l] * xl[l] - (((p - ah[l] * xh[l]) - al[l] * xh[l]) - ah[l] * xl[l]);
            let s = self.s[l] + p;
            let z = s - self.s[l];
            let f = (self.s[l] - (s - z)) + (p - z);
            self.s[l] = s;
            self.c[l] += f + e;
        }
    }

    /// Each lane's sum as an unevaluated pair `hi + lo`: `[hi, lo]`.
    fn parts(&self) -> [[f64; LANES]; 2] {
        let mut hi = [0.0; LANES];
        let mut lo = [0.0; LANES];
        for l in 0..LANES {
            hi[l] = self.s[l] + self.c[l];
            lo[l] = self.c[l] - (hi[l] - self.s[l]);
        }
        [hi, lo]
    }
}

/// Compensated dot product `Σ a_k b_k` (Ogita, Rump & Oishi 2005, *Dot2*),
/// one term at a time (see [`Dot2Lanes`]).
#[derive(Debug, Clone, Copy, Default)]
struct Dot2 {
    s: f64,
    c: f64,
}

impl Dot2 {
    fn add(&mut self, a: f64, b: f64) {
        let p = a * b;
        let ((ah, al), (bh, bl)) = (split(a), split(b));
        let e = al * bl - (((p - ah * bh) - al * bh) - ah * bl);
        let s = self.s + p;
        let z = s - self.s;
        let f = (self.s - (s - z)) + (p - z);
        self.s = s;
        self.c += f + e;
    }

    fn value(self) -> f64 {
        self.s + self.c
    }
}

/// Banded Cholesky factor `L` (lower band, as a [`Band`]) of a symmetric
/// positive definite matrix, with the reciprocals of its diagonal and the
/// band scaled by them for the substitutions.
#[derive(Debug, Clone)]
struct Cholesky {
    l: Band,
    inv_diag: Vec<f64>,
    /// `fwd[i (b + 1) + d] = L[i, i − d] / L[i, i]` (`d ≥ 1`).
    fwd: Vec<f64>,
    /// `bwd[j (b + 1) + d] = L[j + d, j] / L[j, j]` (`d ≥ 1`).
    bwd: Vec<f64>,
}

impl Cholesky {
    fn new(l: Band, inv_diag: Vec<f64>) -> Self {
        let (n, w) = (l.n, l.b + 1);
        let mut fwd = vec![0.0; n * w];
        let mut bwd = vec![0.0; n * w];
        for i in 0..n {
            for d in 1..=l.b.min(i) {
                let v = l.data[i * w + d];
                fwd[i * w + d] = v * inv_diag[i];
                bwd[(i - d) * w + d] = v * inv_diag[i - d];
            }
        }
        Self {
            l,
            inv_diag,
            fwd,
            bwd,
        }
    }

    /// Solves `L Lᵀ x = rhs` in place, both substitutions row by row as
    /// `x_i = r_i / L_ii − Σ_d (L_{i,i∓d} / L_ii) x_{i∓d}` with the term of
    /// the neighbour just computed last, so that only one multiply-subtract
    /// per row is on the critical path.
    fn solve(&self, x: &mut [f64]) {
        let (n, b, w) = (self.l.n, self.l.b, self.l.b + 1);
        for i in 0..n {
            let row = &self.fwd[i * w..(i + 1) * w];
            let mut s = x[i] * self.inv_diag[i];
            for d in (2..=b.min(i)).rev() {
                s -= row[d] * x[i - d];
            }
            if i > 0 && b > 0 {
                s -= row[1] * x[i - 1];
            }
            x[i] = s;
        }
        for i in (0..n).rev() {
            let row = &self.bwd[i * w..(i + 1) * w];
            let mut s = x[i] * self.inv_diag[i];
            for d in (2..=b.min(n - 1 - i)).rev() {
                s -= row[d] * x[i + d];
            }
            if i + 1 < n && b > 0 {
                s -= row[1] * x[i + 1];
            }
            x[i] = s;
        }
    }

    /// Forward substitution `L Z = B` in place for the `n × n` row-major
    /// `z` (`n` right-hand sides); row `i` of the result is only computed in
    /// columns `..limit(i)` (the rest is known to vanish).
    fn forward_rows(&self, z: &mut [f64], limit: impl Fn(usize) -> usize) {
        let (n, w) = (self.l.n, self.l.b + 1);
        for i in 0..n {
            let cols = limit(i);
            let (done, rest) = z.split_at_mut(i * n);
            let row = &mut rest[..cols];
            for d in 1..=self.l.b.min(i) {
                let l = self.l.data[i * w + d];
                let prev = &done[(i - d) * n..(i - d) * n + cols];
                for (r, p) in row.iter_mut().zip(prev) {
                    *r -= l * p;
                }
            }
            let inv = self.inv_diag[i];
            for r in row.iter_mut() {
                *r *= inv;
            }
        }
    }
}

/// LU factorisation with partial pivoting of the banded `K − s M` (lower
/// bandwidth `b`, upper bandwidth `2b` after interchanges).
struct BandLu {
    n: usize,
    b: usize,
    /// Row `i` holds columns `i − b ..= i + 2b`.
    a: Vec<f64>,
    piv: Vec<usize>,
    /// Reciprocals of the pivots.
    inv_pivot: Vec<f64>,
}

impl BandLu {
    fn width(b: usize) -> usize {
        3 * b + 1
    }

    /// Factorises `K − s M` (`k`, `m` of the same bandwidth); pivots
    /// smaller than `tiny` are replaced by `±tiny`.
    fn factor(k: &Band, m: &Band, s: f64, tiny: f64) -> Self {
        let (n, b) = (k.n, k.b);
        let w = Self::width(b);
        let bw = b + 1;
        // Entry (i, j) of row i sits at i·w + j + b − i.
        let mut a = vec![0.0; n * w];
        for i in 0..n {
            let (kr, mr) = (&k.data[i * bw..(i + 1) * bw], &m.data[i * bw..(i + 1) * bw]);
            for d in 0..=b.min(i) {
                let v = kr[d] - s * mr[d];
                a[i * w + b - d] = v;
                if d > 0 {
                    a[(i - d) * w + b + d] = v;
                }
            }
        }
        let mut piv = vec![0; n];
        let mut inv_pivot = vec![0.0; n];
        for c in 0..n {
            let last = (c + b).min(n - 1);
            // Column c of row i sits at i·w + c + b − i.
            let mut p = c;
            let mut best = a[c * w + b].abs();
            for i in c + 1..=last {
                let v = a[i * w + c + b - i].abs();
                if v > best {
                    p = i;
                    best = v;
                }
            }
            piv[c] = p;
            let len = (c + 2 * b).min(n - 1) - c + 1;
            if p != c {
                let (head, tail) = a.split_at_mut(p * w);
                let row_c = &mut head[c * w + b..c * w + b + len];
                let row_p = &mut tail[c + b - p..c + b - p + len];
                row_c.swap_with_slice(row_p);
            }
            let d = c * w + b;
            if a[d].abs() < tiny {
                // Exactly singular at an eigenvalue: perturb the pivot, the
                // standard device of inverse iteration.
                a[d] = if a[d] < 0.0 { -tiny } else { tiny };
            }
            let inv = 1.0 / a[d];
            inv_pivot[c] = inv;
            let (head, tail) = a.split_at_mut((c + 1) * w);
            let row_c = &head[c * w + b + 1..c * w + b + len];
            for i in c + 1..=last {
                let off = (i - c - 1) * w + c + b - i;
                let row_i = &mut tail[off..off + len];
                let f = row_i[0] * inv;
                row_i[0] = f;
                if f != 0.0 {
                    for (x, y) in row_i[1..].iter_mut().zip(row_c) {
                        *x -= f * y;
                    }
                }
            }
        }
        Self {
            n,
            b,
            a,
            piv,
            inv_pivot,
        }
    }

    /// Solves `(K − sM) x = rhs` in place.
    fn solve_mut(&self, x: &mut [f64]) {
        let (n, b) = (self.n, self.b);
        let w = Self::width(b);
        for c in 0..n {
            x.swap(c, self.piv[c]);
            let xc = x[c];
            let end = (c + b + 1).min(n);
            for (i, xi) in (c + 1..end).zip(&mut x[c + 1..end]) {
                *xi -= self.a[i * w + c + b - i] * xc;
            }
        }
        for i in (0..n).rev() {
            // Row i of U: columns i ..= i + 2b at i·w + b ...
            let row = &self.a[i * w + b..(i + 1) * w];
            let mut s = 0.0;
            for j in (i + 2..(i + 2 * b + 1).min(n)).rev() {
                s += row[j - i] * x[j];
            }
            let mut v = x[i] - s;
            if i + 1 < n && b > 0 {
                v -= row[1] * x[i + 1];
            }
            x[i] = v * self.inv_pivot[i];
        }
    }
}

/// Unit M-norm eigenvector of `K φ = λ M φ` nearest to `shift`, by inverse
/// iteration on the banded `K − shift·M` from `start` (`M`-normalised) or a
/// pseudo-random vector drawn from `seed`, kept M-orthogonal to the vectors
/// in `found` (classical Gram–Schmidt applied twice). Returns `(φ, Mφ)`.
fn inverse_iteration(
    p: &Pencil,
    shift: f64,
    found: &[(f64, DVector<f64>, DVector<f64>)],
    start: Option<&DVector<f64>>,
    seed: &mut u64,
) -> Option<(DVector<f64>, DVector<f64>)> {
    let n = p.kb.n;
    let (k_norm, m_norm) = p.norms;
    let tiny = f64::EPSILON * (k_norm + shift.abs() * m_norm).max(f64::MIN_POSITIVE);
    let lu = BandLu::factor(&p.kb, &p.mb, shift, tiny);
    let mut v = match start {
        Some(v) => v.clone(),
        None => DVector::from_fn(n, |_, _| next_random(seed)),
    };
    let mut mv = DVector::zeros(n);
    p.m_rows.mul_into(v.as_slice(), mv.as_mut_slice());
    let phis: Vec<&[f64]> = found.iter().map(|f| f.1.as_slice()).collect();
    let mphis: Vec<&[f64]> = found.iter().map(|f| f.2.as_slice()).collect();
    let mut coef = Vec::with_capacity(found.len());
    let (mut y, mut my) = (DVector::zeros(n), DVector::zeros(n));
    for _ in 0..12 {
        y.copy_from(&mv);
        lu.solve_mut(y.as_mut_slice());
        for _ in 0..2 {
            gram_schmidt(&phis, &mphis, y.as_mut_slice(), &mut coef);
        }
        p.m_rows.mul_into(y.as_slice(), my.as_mut_slice());
        let norm = dot(y.as_slice(), my.as_slice()).sqrt();
        if !(norm.is_finite() && norm > 0.0) {
            return None;
        }
        let scale = if dot(y.as_slice(), mv.as_slice()) < 0.0 {
            -1.0
        } else {
            1.0
        } / norm;
        y *= scale;
        my *= scale;
        let change = y
            .iter()
            .zip(v.iter())
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let converged = change <= 1e-10 * y.amax();
        std::mem::swap(&mut v, &mut y);
        std::mem::swap(&mut mv, &mut my);
        if converged {
            return Some((v, mv));
        }
    }
    // Slow convergence (clustered eigenvalues): accept a small backward error.
    let mut kv = DVector::zeros(n);
    p.k_rows.mul_into(v.as_slice(), kv.as_mut_slice());
    let lambda = v.dot(&kv);
    let residual = (kv - lambda * &mv).amax();
    let scale = (k_norm + lambda.abs() * m_norm) * v.amax();
    (residual <= 1e-8 * scale).then_some((v, mv))
}

/// Eigenpairs `(ω², φ, Mφ)` with `φᵀ M φ = 1`.
type Found = Vec<(f64, DVector<f64>, DVector<f64>)>;

/// Path of [`Modes::solve`] that supplies the eigenvalue estimates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Method {
    /// Dense reduction `L⁻¹ M L⁻ᵀ`, Householder tridiagonalisation.
    Dense,
    /// Shift-invert Lanczos on the banded pencil.
    Lanczos,
}

/// Up to this many DOFs the dense reduction is used (it is as fast there).
const DENSE_MAX_DOFS: usize = 60;

/// Convergence of a Ritz value `θ`: `|β_m s_{m,i}| ≤ RITZ_TOL · θ`.
const RITZ_TOL: f64 = 1e-8;

/// Initial number of Lanczos steps for `n_modes` modes of `n` DOFs.
fn lanczos_steps(n: usize, n_modes: usize) -> usize {
    (2 * n_modes).max(n_modes + 20).min(n)
}

/// Banded pencil `(K, M)` (common half-bandwidth) with the Cholesky factor
/// of `K + σM`.
struct Pencil {
    kb: Band,
    mb: Band,
    /// `K` and `M` as lane-blocked full rows (products, accurate forms).
    k_rows: BlockRows,
    m_rows: BlockRows,
    chol: Cholesky,
    sigma: f64,
    /// `(‖K‖_∞, ‖M‖_∞)`.
    norms: (f64, f64),
}

impl Pencil {
    /// Bands of `model`'s matrices and the smallest shift of the sequence
    /// `0, 1 + Ω²(1 + |ΔI|/I_sc), ×10, …` making `K + σM` positive definite
    /// (`σ = 0` unless the propeller moment or the coupling destabilise the
    /// blade).
    fn new(model: &FeModel) -> Result<Self, StructureError> {
        let non_finite = || StructureError::Eigen("non-finite matrix entry".into());
        let kb = Band::lower_of(&model.stiffness).ok_or_else(non_finite)?;
        let mb = Band::lower_of(&model.mass).ok_or_else(non_finite)?;
        let b = kb.b.max(mb.b);
        let (kb, mb) = (kb.widened(b), mb.widened(b));
        let s = &model.section;
        let om2 = model.config.omega.powi(2);
        let i_sc = s.inertia_about_shear_centre();
        let mut sigma = 0.0;
        let mut next_sigma = 1.0 + om2 * (1.0 + s.inertia_difference.abs() / i_sc);
        let chol = loop {
            if let Some(l) = kb.cholesky(&mb, sigma) {
                break l;
            }
            if sigma > 1e30 {
                return Err(StructureError::Eigen(
                    "mass matrix is not positive definite".into(),
                ));
            }
            sigma = next_sigma;
            next_sigma *= 10.0;
        };
        let norms = (kb.inf_norm(), mb.inf_norm());
        Ok(Self {
            k_rows: BlockRows::new(&kb),
            m_rows: BlockRows::new(&mb),
            kb,
            mb,
            chol,
            sigma,
            norms,
        })
    }
}

/// The dense path: `C = L⁻¹ M L⁻ᵀ`, Householder tridiagonalisation, Sturm
/// bisection for the `n_modes` largest `μ`, inverse iteration from
/// pseudo-random starts at `1/μ − σ`, Rayleigh quotients (unsorted).
fn dense_modes(p: &Pencil, n_modes: usize) -> Result<Found, StructureError> {
    let (n, b) = (p.kb.n, p.kb.b);
    // C = L⁻¹ M L⁻ᵀ = L⁻¹ (L⁻¹ M)ᵀ, both solves row-oriented on row-major
    // storage so that the inner loops run over contiguous right-hand sides.
    let mut x = vec![0.0; n * n];
    for i in 0..n {
        for j in i.saturating_sub(b)..(i + b + 1).min(n) {
            x[i * n + j] = p.mb.sym(i, j);
        }
    }
    // Row i of L⁻¹ M vanishes beyond column i + b.
    p.chol.forward_rows(&mut x, |i| (i + b + 1).min(n));
    let mut c = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            c[j * n + i] = x[i * n + j];
        }
    }
    p.chol.forward_rows(&mut c, |_| n);
    // C is symmetric: its row-major storage is also column-major.
    let c_mat = DMatrix::from_vec(n, n, c);
    let (diag, off) = SymmetricTridiagonal::new(c_mat).unpack_tridiagonal();
    // Largest μ first ⇔ lowest ω² first.
    let mus = tridiagonal_top_eigenvalues(diag.as_slice(), off.as_slice(), n_modes);

    // Inverse iteration at each estimate; the eigenvalue is the Rayleigh
    // quotient φᵀKφ (φᵀMφ = 1). Its rounding error ε|φ|ᵀ|K||φ| is the
    // floor set by the rounding of the assembled K itself (≈ 1e-9
    // relative for the first mode at 100 elements, growing as N⁴); the
    // reduced estimate 1/μ − σ is used only as the shift.
    let mut found: Found = Vec::with_capacity(n_modes);
    let mut seed = 0x9E37_79B9_7F4A_7C15_u64;
    for (k, &mu) in mus.iter().enumerate() {
        if !(mu > 0.0 && mu.is_finite()) {
            return Err(StructureError::Eigen(format!(
                "mode {} is not resolved by the reduced eigenproblem",
                k + 1
            )));
        }
        let shift = 1.0 / mu - p.sigma;
        let (phi, mphi) =
            inverse_iteration(p, shift, &found, None, &mut seed).ok_or_else(|| {
                StructureError::Eigen(format!(
                    "inverse iteration did not converge for mode {}",
                    k + 1
                ))
            })?;
        let lambda = p.k_rows.quadratic_form_accurate(phi.as_slice());
        found.push((lambda, phi, mphi));
    }
    Ok(found)
}

/// The Lanczos path (unsorted eigenpairs), or `None` if Lanczos breaks down,
/// does not converge, inverse iteration fails or the inertia guard rejects
/// the result (the caller then uses [`dense_modes`]).
///
/// Shift-invert Lanczos on `A = (K + σM)⁻¹ M` in the `M` inner product with
/// full re-orthogonalisation (classical Gram–Schmidt, twice):
/// `w = A q_j`, `α_j = q_jᵀ M w`, `w ← w − α_j q_j − β_{j−1} q_{j−1}`,
/// `w ← w − Q (QᵀM w)` twice, `β_j = ‖w‖_M`, `q_{j+1} = w/β_j`. A Ritz pair
/// `(θ_i, y_i = Q s_i)` of `T_m` whose vector is accurate to rounding
/// (`(|β_m s_{m,i}| + m ε θ_1)/δ_i ≤ 10⁻¹⁰`, `δ_i` the distance to the
/// neighbouring Ritz values) is taken as it is; the others seed inverse
/// iteration on the pencil at `1/θ_i − σ`.
fn lanczos_modes(p: &Pencil, n_modes: usize) -> Option<Found> {
    let n = p.kb.n;
    let k = n_modes;
    let mut target = lanczos_steps(n, k);
    let mut seed = 0x2545_F491_4F6C_DD1D_u64;
    let mut basis = Basis {
        n,
        q: Vec::with_capacity(n * (target + 1)),
        mq: Vec::with_capacity(n * (target + 1)),
    };
    let mut alpha: Vec<f64> = Vec::with_capacity(target);
    let mut beta: Vec<f64> = Vec::with_capacity(target);
    let mut w = vec![0.0; n];
    let mut mw = vec![0.0; n];
    let mut coef = Vec::with_capacity(target + 1);
    if !basis.push_random(&p.m_rows, &mut seed, &mut w, &mut mw, &mut coef) {
        return None;
    }
    loop {
        while alpha.len() < target {
            let j = alpha.len();
            let (qj, mqj) = (basis.col(j), basis.m_col(j));
            w.copy_from_slice(mqj);
            p.chol.solve(&mut w);
            let mut a = dot(mqj, &w);
            axpy(-a, qj, &mut w);
            let b_prev = if j > 0 {
                let b = beta[j - 1];
                axpy(-b, basis.col(j - 1), &mut w);
                b
            } else {
                0.0
            };
            for _ in 0..2 {
                basis.orthogonalise(&mut w, &mut coef);
                a += coef[j];
            }
            alpha.push(a);
            if j + 1 == n {
                // The basis spans the space: A Q = Q T exactly.
                beta.push(0.0);
                break;
            }
            p.m_rows.mul_into(&w, &mut mw);
            let b = dot(&w, &mw).sqrt();
            if !(b.is_finite() && a.is_finite()) {
                return None;
            }
            if b <= 64.0 * f64::EPSILON * (a.abs() + b_prev) {
                // Invariant subspace: continue from a new direction.
                beta.push(0.0);
                if !basis.push_random(&p.m_rows, &mut seed, &mut w, &mut mw, &mut coef) {
                    return None;
                }
            } else {
                beta.push(b);
                basis.push_scaled(&w, &mw, 1.0 / b);
            }
        }
        let m = alpha.len();
        let beta_m = beta[m - 1];
        let count = (k + 1).min(m);
        let mut theta = tridiagonal_eigenvalues(&alpha, &beta[..m - 1])?;
        theta.sort_by(|x, y| y.total_cmp(x));
        theta.truncate(count);
        let mut vectors = DMatrix::<f64>::zeros(m, count);
        for i in 0..count {
            let s =
                tridiagonal_eigenvector(&alpha, &beta[..m - 1], &theta, i, &vectors, &mut seed)?;
            vectors.column_mut(i).copy_from_slice(&s);
        }
        let residual: Vec<f64> = (0..count)
            .map(|i| (beta_m * vectors[(m - 1, i)]).abs())
            .collect();
        let wanted = (0..k).all(|i| theta[i] > 0.0 && residual[i] <= RITZ_TOL * theta[i]);
        let next = count == k || residual[k] <= 0.25 * (theta[k - 1] - theta[k]);
        if !(wanted && next) {
            if m == n {
                return None;
            }
            target = (target + k.max(10)).min(n);
            continue;
        }

        // Ritz vectors Y = Q S and M Y = (MQ) S.
        let s = vectors.columns(0, k);
        let y = DMatrix::from_column_slice(n, m, &basis.q[..n * m]) * s;
        let my = DMatrix::from_column_slice(n, m, &basis.mq[..n * m]) * s;
        let rounding = m as f64 * f64::EPSILON * theta[0];
        let mut found: Found = Vec::with_capacity(k);
        for i in 0..k {
            let below = if i + 1 < count {
                theta[i] - theta[i + 1]
            } else {
                f64::INFINITY
            };
            let above = if i > 0 {
                theta[i - 1] - theta[i]
            } else {
                f64::INFINITY
            };
            let gap = below.min(above);
            let (phi, mphi) = if residual[i] + rounding <= 1e-10 * gap {
                let (phi, mphi) = (y.column(i).into_owned(), my.column(i).into_owned());
                let norm = phi.dot(&mphi).sqrt();
                if !(norm.is_finite() && norm > 0.0) {
                    return None;
                }
                (phi / norm, mphi / norm)
            } else {
                let shift = 1.0 / theta[i] - p.sigma;
                let start = y.column(i).into_owned();
                inverse_iteration(p, shift, &found, Some(&start), &mut seed)?
            };
            let lambda = p.k_rows.quadratic_form_accurate(phi.as_slice());
            found.push((lambda, phi, mphi));
        }
        if count > k {
            let lambdas: Vec<f64> = found.iter().map(|f| f.0).collect();
            let top = lambdas.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            // Between the highest mode found, μ_k = 1/(λ_k + σ), and the upper
            // bound θ + r of the next eigenvalue: halfway in μ, or nearby
            // should that count be unreliable.
            let (mu_k, mu_next) = (1.0 / (top + p.sigma), theta[k] + residual[k]);
            if !(mu_k > mu_next && mu_next > 0.0) {
                return None;
            }
            let shifts = [0.5, 0.4, 0.6].map(|f| 1.0 / (mu_next + f * (mu_k - mu_next)) - p.sigma);
            if !sturm_guard(&p.kb, &p.mb, &lambdas, &shifts) {
                return None;
            }
        }
        // Otherwise k = n M-orthonormal eigenvectors: none can be missed.
        return Some(found);
    }
}

/// `M`-orthonormal Lanczos basis `Q` and `MQ`, column-major (column `j`
/// at `j·n`).
struct Basis {
    n: usize,
    q: Vec<f64>,
    mq: Vec<f64>,
}

impl Basis {
    fn col(&self, j: usize) -> &[f64] {
        &self.q[j * self.n..(j + 1) * self.n]
    }

    fn m_col(&self, j: usize) -> &[f64] {
        &self.mq[j * self.n..(j + 1) * self.n]
    }

    /// `w ← w − Q (MQ)ᵀ w`: one classical Gram–Schmidt pass in the `M`
    /// inner product; the coefficients `q_jᵀ M w` are left in `coef`.
    fn orthogonalise(&self, w: &mut [f64], coef: &mut Vec<f64>) {
        let q: Vec<&[f64]> = self.q.chunks_exact(self.n).collect();
        let mq: Vec<&[f64]> = self.mq.chunks_exact(self.n).collect();
        gram_schmidt(&q, &mq, w, coef);
    }

    /// Appends `scale·w` (and `scale·Mw`).
    fn push_scaled(&mut self, w: &[f64], mw: &[f64], scale: f64) {
        self.q.extend(w.iter().map(|v| v * scale));
        self.mq.extend(mw.iter().map(|v| v * scale));
    }

    /// Appends a pseudo-random vector `M`-orthonormalised against the basis
    /// (twice); `false` if nothing is left of it (`w`, `mw`, `coef` are
    /// scratch).
    fn push_random(
        &mut self,
        m: &BlockRows,
        seed: &mut u64,
        w: &mut [f64],
        mw: &mut [f64],
        coef: &mut Vec<f64>,
    ) -> bool {
        for v in w.iter_mut() {
            *v = next_random(seed);
        }
        m.mul_into(w, mw);
        let before = dot(w, mw).sqrt();
        for _ in 0..2 {
            self.orthogonalise(w, coef);
        }
        m.mul_into(w, mw);
        let norm = dot(w, mw).sqrt();
        if !(norm.is_finite() && norm > 1e-8 * before) {
            return false;
        }
        self.push_scaled(w, mw, 1.0 / norm);
        true
    }
}

/// One classical Gram–Schmidt pass in the `M` inner product:
/// `c_j = (M q_j)ᵀ w` for all `j` (left in `coef`), then `w ← w − Σ c_j q_j`,
/// four vectors at a time (`w` is read once per four dot products and
/// updated once per four vectors).
fn gram_schmidt(q: &[&[f64]], mq: &[&[f64]], w: &mut [f64], coef: &mut Vec<f64>) {
    coef.clear();
    let mut groups = mq.chunks_exact(4);
    for g in &mut groups {
        coef.extend(dot4([g[0], g[1], g[2], g[3]], w));
    }
    coef.extend(groups.remainder().iter().map(|c| dot(c, w)));
    let mut groups = q.chunks_exact(4);
    for (g, c) in (&mut groups).zip(coef.chunks_exact(4)) {
        sub4([c[0], c[1], c[2], c[3]], [g[0], g[1], g[2], g[3]], w);
    }
    let done = coef.len() / 4 * 4;
    for (c, col) in coef[done..].iter().zip(groups.remainder()) {
        axpy(-c, col, w);
    }
}

/// `[c_kᵀ w]` for four columns `c_k` (each with four partial sums).
fn dot4(cols: [&[f64]; 4], w: &[f64]) -> [f64; 4] {
    let n = w.len();
    let body = n / 4 * 4;
    let mut acc = [[0.0; 4]; 4];
    for i in (0..body).step_by(4) {
        let x = &w[i..i + 4];
        for (a, col) in acc.iter_mut().zip(&cols) {
            let c = &col[i..i + 4];
            for l in 0..4 {
                a[l] += c[l] * x[l];
            }
        }
    }
    let mut out = [0.0; 4];
    for (k, (a, col)) in acc.iter().zip(&cols).enumerate() {
        let tail: f64 = (body..n).map(|i| col[i] * w[i]).sum();
        out[k] = (a[0] + a[1]) + (a[2] + a[3]) + tail;
    }
    out
}

/// `w ← w − Σ_k c_k col_k` for four columns.
fn sub4(c: [f64; 4], cols: [&[f64]; 4], w: &mut [f64]) {
    let n = w.len();
    let [c0, c1, c2, c3] = cols.map(|v| &v[..n]);
    for i in 0..n {
        w[i] -= (c[0] * c0[i] + c[1] * c1[i]) + (c[2] * c2[i] + c[3] * c3[i]);
    }
}

/// `y ← y + a x`.
fn axpy(a: f64, x: &[f64], y: &mut [f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += a * xi;
    }
}

/// Next pseudo-random number in `[−½, ½)` (xorshift64).
fn next_random(seed: &mut u64) -> f64 {
    *seed ^= *seed << 13;
    *seed ^= *seed >> 7;
    *seed ^= *seed << 17;
    (*seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
}

/// All eigenvalues (unordered) of the symmetric tridiagonal (`diag`, `off`)
/// by the implicit QL algorithm with Wilkinson shifts (EISPACK `tql1`, no
/// eigenvectors), on the matrix scaled to `max |T_ij| = 1`; absolute error
/// `≈ ε‖T‖`. `None` if an eigenvalue needs more than 60 iterations.
fn tridiagonal_eigenvalues(diag: &[f64], off: &[f64]) -> Option<Vec<f64>> {
    let n = diag.len();
    let scale = diag.iter().chain(off).fold(0.0_f64, |a, v| a.max(v.abs()));
    if !(scale.is_finite() && scale > 0.0) {
        return (scale == 0.0).then(|| vec![0.0; n]);
    }
    let mut d: Vec<f64> = diag.iter().map(|v| v / scale).collect();
    // e[i] couples rows i and i + 1; e[n − 1] = 0.
    let mut e: Vec<f64> = off.iter().map(|v| v / scale).collect();
    e.push(0.0);
    for l in 0..n {
        let mut iterations = 0;
        loop {
            let mut m = l;
            while m + 1 < n && e[m].abs() > f64::EPSILON * (d[m].abs() + d[m + 1].abs()) {
                m += 1;
            }
            if m == l {
                break;
            }
            iterations += 1;
            if iterations > 60 {
                return None;
            }
            // Wilkinson shift from the leading 2 × 2 block.
            let mut g = (d[l + 1] - d[l]) / (2.0 * e[l]);
            let mut r = (g * g + 1.0).sqrt();
            g = d[m] - d[l] + e[l] / (g + r.copysign(g));
            let (mut s, mut c, mut p) = (1.0, 1.0, 0.0);
            let mut deflated = false;
            for i in (l..m).rev() {
                let f = s * e[i];
                let bb = c * e[i];
                r = (f * f + g * g).sqrt();
                e[i + 1] = r;
                if r == 0.0 {
                    // Underflow: the matrix splits at i + 1.
                    d[i + 1] -= p;
                    e[m] = 0.0;
                    deflated = true;
                    break;
                }
                let inv_r = 1.0 / r;
                s = f * inv_r;
                c = g * inv_r;
                g = d[i + 1] - p;
                r = (d[i] - g) * s + 2.0 * c * bb;
                p = s * r;
                d[i + 1] = g + p;
                g = c * r - bb;
            }
            if deflated {
                continue;
            }
            d[l] -= p;
            e[l] = g;
            e[m] = 0.0;
        }
    }
    Some(d.into_iter().map(|v| v * scale).collect())
}

/// Unit eigenvector of the symmetric tridiagonal (`diag`, `off`) for its
/// accurate eigenvalue `thetas[i]`: two steps of inverse iteration on
/// `T − θ I` (Gaussian elimination with partial pivoting, as LAPACK's
/// `dgttrf`/`dgtts2`; small pivots replaced by `ε‖T‖`) from a pseudo-random
/// start, each followed by modified Gram–Schmidt against the vectors
/// `previous[.., l < i]` of nearby eigenvalues (`|θ − θ_l| ≤ 10⁻³ ‖T‖`, as
/// LAPACK's `dstein`). `None` if the iteration produces no finite vector.
fn tridiagonal_eigenvector(
    diag: &[f64],
    off: &[f64],
    thetas: &[f64],
    i: usize,
    previous: &DMatrix<f64>,
    seed: &mut u64,
) -> Option<Vec<f64>> {
    let n = diag.len();
    let theta = thetas[i];
    let scale = diag
        .iter()
        .chain(off)
        .fold(0.0_f64, |a, v| a.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    let tiny = f64::EPSILON * scale;
    // LU of T − θI: U has the diagonal d and superdiagonals du, du2; l the
    // multipliers; swap[r] if rows r and r + 1 were interchanged.
    let mut d: Vec<f64> = diag.iter().map(|v| v - theta).collect();
    let mut du: Vec<f64> = off.to_vec();
    let mut l: Vec<f64> = off.to_vec();
    let mut du2 = vec![0.0; n.saturating_sub(2)];
    let mut swap = vec![false; n.saturating_sub(1)];
    for r in 0..n.saturating_sub(1) {
        if d[r].abs() >= l[r].abs() {
            if d[r] != 0.0 {
                let f = l[r] / d[r];
                l[r] = f;
                d[r + 1] -= f * du[r];
            }
        } else {
            let f = d[r] / l[r];
            d[r] = l[r];
            l[r] = f;
            let t = du[r];
            du[r] = d[r + 1];
            d[r + 1] = t - f * d[r + 1];
            if r + 2 < n {
                du2[r] = du[r + 1];
                du[r + 1] *= -f;
            }
            swap[r] = true;
        }
    }
    let inv: Vec<f64> = d
        .iter()
        .map(|&v| 1.0 / if v.abs() < tiny { tiny.copysign(v) } else { v })
        .collect();
    let close: Vec<usize> = (0..i)
        .filter(|&q| (thetas[q] - theta).abs() <= 1e-7 * scale)
        .collect();
    let mut x: Vec<f64> = (0..n).map(|_| next_random(seed)).collect();
    for _ in 0..2 {
        for r in 0..n.saturating_sub(1) {
            if swap[r] {
                let t = x[r];
                x[r] = x[r + 1];
                x[r + 1] = t - l[r] * x[r];
            } else {
                x[r + 1] -= l[r] * x[r];
            }
        }
        for r in (0..n).rev() {
            let mut s = x[r];
            if r + 2 < n {
                s -= du2[r] * x[r + 2];
            }
            if r + 1 < n {
                s -= du[r] * x[r + 1];
            }
            x[r] = s * inv[r];
        }
        for &q in &close {
            let v = previous.column(q);
            let v = v.as_slice();
            let c = dot(v, &x);
            axpy(-c, v, &mut x);
        }
        let norm = dot(&x, &x).sqrt();
        if !(norm.is_finite() && norm > 0.0) {
            return None;
        }
        for v in &mut x {
            *v /= norm;
        }
    }
    Some(x)
}

/// Number of eigenvalues of `K φ = λ M φ` below `s` (`M` positive
/// definite): by Sylvester's law of inertia, the number of negative pivots
/// `D_i` of the banded `K − sM = L D Lᵀ` (no pivoting: the Sturm count of
/// the pencil). `None` if a pivot is not finite or smaller than `10⁻¹⁰` of
/// its diagonal entry `|K_ii| + |s| M_ii` (the count is then not reliable:
/// `s` is too close to an eigenvalue of a leading block).
fn inertia_count(k: &Band, m: &Band, s: f64) -> Option<usize> {
    let (n, b) = (k.n, k.b.max(m.b));
    let entry = |i: usize, d: usize| {
        let kv = if d <= k.b { k.get(i, d) } else { 0.0 };
        let mv = if d <= m.b { m.get(i, d) } else { 0.0 };
        (kv - s * mv, kv.abs() + s.abs() * mv.abs())
    };
    let w = b + 1;
    // l[i·w + d] = L[i, i − d] (d ≥ 1); inv_d[i] = 1/D_i; t[j − lo] = L[i, j] D_j.
    let mut l = vec![0.0; n * w];
    let mut inv_d = vec![0.0; n];
    let mut t = vec![0.0; w];
    let mut negative = 0;
    for i in 0..n {
        let lo = i.saturating_sub(b);
        for j in lo..i {
            let mut v = entry(i, i - j).0;
            for p in lo..j {
                v -= t[p - lo] * l[j * w + j - p];
            }
            t[j - lo] = v;
            l[i * w + i - j] = v * inv_d[j];
        }
        let (mut d, size) = entry(i, 0);
        for j in lo..i {
            d -= t[j - lo] * l[i * w + i - j];
        }
        if !(d.is_finite() && d.abs() > 1e-10 * size) {
            return None;
        }
        negative += usize::from(d < 0.0);
        inv_d[i] = 1.0 / d;
    }
    Some(negative)
}

/// `true` if `eigenvalues` can be the lowest eigenvalues of the pencil: all
/// lie below the shift `s` and exactly `eigenvalues.len()` eigenvalues of
/// the pencil do ([`inertia_count`]), at the first of `shifts` whose count
/// is reliable; `false` if none is.
fn sturm_guard(k: &Band, m: &Band, eigenvalues: &[f64], shifts: &[f64]) -> bool {
    shifts
        .iter()
        .find_map(|&s| inertia_count(k, m, s).map(|count| (s, count)))
        .is_some_and(|(s, count)| count == eigenvalues.len() && eigenvalues.iter().all(|&l| l < s))
}

/// The `count` largest eigenvalues, in descending order, of the symmetric
/// tridiagonal matrix (`diag`, `off`): bisection on the Sturm count (the
/// number of negative `LDLᵀ` pivots of `T − x I` is the number of
/// eigenvalues below `x`), all brackets advanced in lock-step so that the
/// divisions of different brackets are independent.
fn tridiagonal_top_eigenvalues(diag: &[f64], off: &[f64], count: usize) -> Vec<f64> {
    let n = diag.len();
    let radius = |i: usize| {
        (if i > 0 { off[i - 1].abs() } else { 0.0 }) + off.get(i).map_or(0.0, |v| v.abs())
    };
    let lo0 = (0..n)
        .map(|i| diag[i] - radius(i))
        .fold(f64::INFINITY, f64::min);
    let hi0 = (0..n)
        .map(|i| diag[i] + radius(i))
        .fold(f64::NEG_INFINITY, f64::max);
    let scale = lo0.abs().max(hi0.abs()).max(f64::MIN_POSITIVE);
    let tiny = f64::MIN_POSITIVE.sqrt() * scale;
    let tol = 4.0 * f64::EPSILON * scale;
    let off2: Vec<f64> = std::iter::once(0.0)
        .chain(off.iter().map(|v| v * v))
        .collect();
    // Lane k seeks the eigenvalue with n − 1 − k eigenvalues below it.
    let mut lo = vec![lo0; count];
    let mut hi = vec![hi0; count];
    let mut mid = vec![0.0; count];
    let mut piv = vec![0.0; count];
    let mut below = vec![0usize; count];
    for _ in 0..200 {
        let mut active = false;
        for k in 0..count {
            mid[k] = 0.5 * (lo[k] + hi[k]);
            active |= hi[k] - lo[k] > tol && mid[k] > lo[k] && mid[k] < hi[k];
        }
        if !active {
            break;
        }
        piv.fill(1.0);
        below.fill(0);
        for i in 0..n {
            let (a, o2) = (diag[i], off2[i]);
            for k in 0..count {
                let mut d = a - mid[k] - o2 / piv[k];
                if d.abs() < tiny {
                    d = -tiny;
                }
                below[k] += usize::from(d < 0.0);
                piv[k] = d;
            }
        }
        // Every count brackets every lane.
        for k in 0..count {
            for q in 0..count {
                if below[k] > n - 1 - q {
                    hi[q] = hi[q].min(mid[k]);
                } else {
                    lo[q] = lo[q].max(mid[k]);
                }
            }
        }
    }
    (0..count).map(|k| 0.5 * (lo[k] + hi[k])).collect()
}

/// Assembles the model and solves for its lowest `n_modes` modes.
///
/// # Errors
/// As [`FeModel::assemble`] and [`Modes::solve`].
pub fn solve_blade(
    section: &BeamSection,
    config: &BeamConfig,
    n_modes: usize,
) -> Result<(FeModel, Modes), StructureError> {
    let model = FeModel::assemble(section, config)?;
    let modes = Modes::solve(&model, n_modes)?;
    Ok((model, modes))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Cholesky;

    fn section(offset: f64) -> BeamSection {
        BeamSection {
            ei: 2215.0,
            gj: 5005.0,
            mass: 2.4867,
            polar_inertia: 2.4867 * 2.457e-5 / (1.06e-3 + 4.927e-3),
            offset,
            inertia_difference: 0.0,
        }
    }

    fn config(omega: f64, elements: usize) -> BeamConfig {
        BeamConfig {
            length: 4.91,
            root_offset: 0.3,
            omega,
            pitch: 0.5_f64.to_radians(),
            elements,
        }
    }

    #[test]
    fn matrices_are_symmetric_and_positive_definite() {
        let mut s = section(0.009);
        s.inertia_difference = 1e-3;
        let m = FeModel::assemble(&s, &config(44.5, 12)).unwrap();
        assert_eq!(m.n_dofs(), 48);
        for mat in [&m.mass, &m.stiffness] {
            let scale = mat.amax();
            assert!((mat - mat.transpose()).amax() <= 1e-14 * scale);
            assert!(Cholesky::new(mat.clone()).is_some());
        }
        // Half-bandwidth 6.
        for i in 0..48_usize {
            for j in 0..48 {
                if i.abs_diff(j) > 6 {
                    assert_eq!(m.mass[(i, j)], 0.0);
                    assert_eq!(m.stiffness[(i, j)], 0.0);
                }
            }
        }
    }

    #[test]
    fn shapes_are_mass_orthonormal_and_signed() {
        let (m, modes) = solve_blade(&section(0.009), &config(44.5, 10), 12).unwrap();
        let g = modes.shapes.transpose() * &m.mass * &modes.shapes;
        assert!((g - DMatrix::identity(12, 12)).amax() < 1e-10);
        let kphi = &m.stiffness * &modes.shapes;
        for k in 0..12 {
            let res = kphi.column(k) - modes.eigenvalues[k] * (&m.mass * modes.shapes.column(k));
            assert!(res.amax() < 1e-8 * kphi.column(k).amax());
            let (w, _, th) = m.interpolate(&modes.shapes.column(k).into_owned(), 4.91);
            match modes.kinds[k] {
                ModeKind::Bending => assert!(w > 0.0),
                ModeKind::Torsion => assert!(th > 0.0),
            }
        }
        assert!(modes.frequencies.windows(2).all(|p| p[0] <= p[1]));
        assert!(modes.nth(ModeKind::Bending, 0).is_none());
        assert_eq!(modes.nth(ModeKind::Bending, 1), Some(modes.frequencies[0]));
    }

    #[test]
    fn static_tip_load_and_torque_are_exact() {
        let s = section(0.009);
        let (l, ei, gj) = (4.91, s.ei, s.gj);
        let m = FeModel::assemble(&s, &config(0.0, 7)).unwrap();
        let chol = Cholesky::new(m.stiffness.clone()).unwrap();
        let tip = m.mesh.n_elements();
        // Tip force P: w(l) = P l³ / 3EI, θ = 0.
        let p = 12.5;
        let mut f = DVector::zeros(m.n_dofs());
        f[m.mesh.w_dof(tip).unwrap()] = p;
        let u = chol.solve(&f);
        let (w, wx, th) = m.interpolate(&u, l);
        assert!((w / (p * l.powi(3) / (3.0 * ei)) - 1.0).abs() < 1e-12);
        assert!((wx / (p * l * l / (2.0 * ei)) - 1.0).abs() < 1e-12);
        assert!(th.abs() < 1e-14);
        // Uniform torque t: θ = t (l x − x²/2)/GJ, exact everywhere.
        let t = 3.0;
        let u = chol.solve(&m.load_vector(&[], &[t]));
        for x in [0.3, 1.7, 2.455, 4.91] {
            let (w, _, th) = m.interpolate(&u, x);
            assert!((th / (t * (l * x - 0.5 * x * x) / gj) - 1.0).abs() < 1e-12);
            assert!(w.abs() < 1e-14);
        }
        // Uniform load q: nodal values exact, w(l) = q l⁴ / 8EI.
        let q = 2.0;
        let u = chol.solve(&m.load_vector(&[q], &[]));
        let (w, _, _) = m.interpolate(&u, l);
        assert!((w / (q * l.powi(4) / (8.0 * ei)) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn load_vector_and_interpolation_are_exact_for_polynomials() {
        let m = FeModel::assemble(&section(0.0), &config(30.0, 5)).unwrap();
        // w = x² + 0.5 x³ (cubic, clamped), θ = 0.2 x − 0.03 x² (quadratic).
        let w = |x: f64| (x * x + 0.5 * x.powi(3), 2.0 * x + 1.5 * x * x);
        let th = |x: f64| 0.2 * x - 0.03 * x * x;
        let u = m.nodal_vector(w, th);
        for x in [0.0, 0.1, 1.234, 2.5, 4.0, 4.91] {
            let (wi, wxi, ti) = m.interpolate(&u, x);
            assert!((wi - w(x).0).abs() < 1e-12);
            assert!((wxi - w(x).1).abs() < 1e-12);
            assert!((ti - th(x)).abs() < 1e-14);
        }
        // q = 1 − x + 0.25 x⁴, t = 2 + x²: ∫ (q w + t θ) dx in closed form.
        let q = [1.0, -1.0, 0.0, 0.0, 0.25];
        let t = [2.0, 0.0, 1.0];
        let work = m.load_vector(&q, &t).dot(&u);
        // Antiderivatives of the polynomial products (coefficients by hand).
        let qw = [0.0, 0.0, 1.0, -0.5, -0.5, 0.0, 0.25, 0.125];
        let tt = [0.0, 0.4, -0.06, 0.2, -0.03];
        let integral = |c: &[f64], l: f64| {
            c.iter()
                .enumerate()
                .map(|(k, &a)| a * l.powi(k as i32 + 1) / (k as f64 + 1.0))
                .sum::<f64>()
        };
        let exact = integral(&qw, 4.91) + integral(&tt, 4.91);
        assert!((work / exact - 1.0).abs() < 1e-13, "{work} vs {exact}");
    }

    #[test]
    fn repeated_eigenvalues_give_orthonormal_shapes() {
        // Synthetic diagonal pencil (bandwidth 0) with triple eigenvalues.
        let mut m = FeModel::assemble(&section(0.0), &config(0.0, 3)).unwrap();
        let n = m.n_dofs();
        m.mass = DMatrix::from_diagonal_element(n, n, 2.0);
        m.stiffness = DMatrix::from_fn(n, n, |i, j| {
            if i == j {
                (1 + (i * 7) % 4) as f64
            } else {
                0.0
            }
        });
        let modes = Modes::solve(&m, n).unwrap();
        for (k, &lam) in modes.eigenvalues.iter().enumerate() {
            assert!((lam - (1 + k / 3) as f64 / 2.0).abs() < 1e-14, "{k}: {lam}");
        }
        let g = modes.shapes.transpose() * &m.mass * &modes.shapes;
        assert!((g - DMatrix::identity(n, n)).amax() < 1e-12);
        let r = &m.stiffness * &modes.shapes
            - &m.mass
                * &modes.shapes
                * DMatrix::from_diagonal(&DVector::from_vec(modes.eigenvalues.clone()));
        assert!(r.amax() < 1e-12);
    }

    /// Largest relative eigenvalue difference, largest `|1 − |φᵀ M φ_ref||`,
    /// largest shape difference (relative to the largest component) and
    /// largest bending-share difference between two solutions.
    fn compare(model: &FeModel, a: &Modes, b: &Modes) -> [f64; 4] {
        let mut worst = [0.0_f64; 4];
        let mphi = &model.mass * &b.shapes;
        for k in 0..a.len() {
            let (la, lb) = (a.eigenvalues[k], b.eigenvalues[k]);
            worst[0] = worst[0].max((la / lb - 1.0).abs());
            let g = a.shapes.column(k).dot(&mphi.column(k));
            worst[1] = worst[1].max((1.0 - g.abs()).abs());
            let d = (a.shapes.column(k) - b.shapes.column(k)).amax() / b.shapes.column(k).amax();
            worst[2] = worst[2].max(d);
            worst[3] = worst[3].max((a.bending_share[k] - b.bending_share[k]).abs());
        }
        worst
    }

    #[test]
    fn lanczos_matches_dense_on_the_default_blade() {
        for omega in [0.0, 44.5] {
            for elements in [40, 100] {
                let model = FeModel::assemble(&section(0.009), &config(omega, elements)).unwrap();
                for n_modes in [10, 40] {
                    let (lanczos, used) =
                        Modes::solve_with(&model, n_modes, Some(Method::Lanczos)).unwrap();
                    assert_eq!(used, Method::Lanczos);
                    let (auto, used) = Modes::solve_with(&model, n_modes, None).unwrap();
                    assert_eq!(used, Method::Lanczos);
                    assert_eq!(auto.eigenvalues, lanczos.eigenvalues);
                    let (dense, used) =
                        Modes::solve_with(&model, n_modes, Some(Method::Dense)).unwrap();
                    assert_eq!(used, Method::Dense);
                    let [ev, gram, shape, share] = compare(&model, &lanczos, &dense);
                    println!(
                        "Ω = {omega}, {elements} elements, {n_modes} modes: eigenvalues {ev:.1e}, \
                         |1 − |φᵀMφ_ref|| {gram:.1e}, shapes {shape:.1e}, bending share {share:.1e}"
                    );
                    assert!(ev < 1e-10, "{ev}");
                    assert!(gram < 1e-7, "{gram}");
                    assert!(shape < 1e-7, "{shape}");
                    assert!(share < 1e-8, "{share}");
                    assert_eq!(lanczos.kinds, dense.kinds);
                }
            }
        }
    }

    /// Uniform spring–mass chain fixed at both ends (`n` masses `mass`,
    /// springs `k`): `K = k·tridiag(−1, 2, −1)`, `M = mass·I`, eigenvalues
    /// `λ_j = 2k/mass · (1 − cos(jπ/(n + 1)))`.
    fn chain(n: usize, k: f64, mass: f64) -> (Band, Band, Vec<f64>) {
        let kd = DMatrix::from_fn(n, n, |i, j| match i.abs_diff(j) {
            0 => 2.0 * k,
            1 => -k,
            _ => 0.0,
        });
        let md = DMatrix::from_diagonal_element(n, n, mass);
        let exact = (1..=n)
            .map(|j| {
                2.0 * k / mass * (1.0 - (j as f64 * std::f64::consts::PI / (n + 1) as f64).cos())
            })
            .collect();
        let kb = Band::lower_of(&kd).unwrap();
        let mb = Band::lower_of(&md).unwrap().widened(kb.b);
        (kb, mb, exact)
    }

    #[test]
    fn inertia_count_is_the_number_of_eigenvalues_below_the_shift() {
        let (kb, mb, lam) = chain(12, 3.0, 2.0);
        assert_eq!(inertia_count(&kb, &mb, 0.5 * lam[0]), Some(0));
        for j in 1..lam.len() {
            for f in [0.3, 0.7] {
                let s = lam[j - 1] + f * (lam[j] - lam[j - 1]);
                assert_eq!(inertia_count(&kb, &mb, s), Some(j), "s = {s}");
            }
        }
        assert_eq!(inertia_count(&kb, &mb, 2.0 * lam[11]), Some(12));
        // Negative shifts: K − sM is positive definite.
        assert_eq!(inertia_count(&kb, &mb, -1.0), Some(0));
        // s = 3 = (λ6 + λ7)/2 zeroes the first pivot although K − sM is
        // regular: no count (the guard then tries another shift).
        assert_eq!(inertia_count(&kb, &mb, 3.0), None);
        let shifts = [3.0, lam[5] + 0.4 * (lam[6] - lam[5])];
        assert!(sturm_guard(&kb, &mb, &lam[..6], &shifts));
        // A diagonal pencil with a non-uniform M: eigenvalues k_i / m_i.
        let kd = DMatrix::from_diagonal(&DVector::from_vec(vec![4.0, 1.0, 9.0, 2.0]));
        let md = DMatrix::from_diagonal(&DVector::from_vec(vec![2.0, 4.0, 1.0, 0.5]));
        let (kb, mb) = (Band::lower_of(&kd).unwrap(), Band::lower_of(&md).unwrap());
        // Eigenvalues 2, 0.25, 9, 4.
        for (s, count) in [(0.1, 0), (1.0, 1), (3.0, 2), (5.0, 3), (10.0, 4)] {
            assert_eq!(inertia_count(&kb, &mb, s), Some(count), "s = {s}");
        }
    }

    #[test]
    fn sturm_guard_rejects_a_wrong_eigenvalue_list() {
        let (kb, mb, lam) = chain(12, 3.0, 2.0);
        let between = |j: usize| [lam[j - 1] + 0.4 * (lam[j] - lam[j - 1])];
        // The four lowest, s between λ4 and λ5: accepted.
        assert!(sturm_guard(&kb, &mb, &lam[..4], &between(4)));
        // λ3 missed: [λ1, λ2, λ4, λ5] with s just above λ5 counts five.
        let missed = [lam[0], lam[1], lam[3], lam[4]];
        assert!(!sturm_guard(&kb, &mb, &missed, &between(5)));
        // A mode found twice: [λ1, λ2, λ2, λ3] with s above λ3 counts three.
        let twice = [lam[0], lam[1], lam[1], lam[2]];
        assert!(!sturm_guard(&kb, &mb, &twice, &between(3)));
        // Right list, but s beyond the next eigenvalue.
        assert!(!sturm_guard(&kb, &mb, &lam[..4], &between(6)));
        // Right list, but s below its highest member.
        assert!(!sturm_guard(&kb, &mb, &lam[..4], &between(3)));
        // No reliable count at all.
        assert!(!sturm_guard(&kb, &mb, &lam[..6], &[3.0]));
    }

    /// Eigenvalues and mass orthonormality of `modes` for the diagonal
    /// pencil `K = diag(d)`, `M = 2I`.
    fn check_diagonal(m: &FeModel, modes: &Modes, d: &[f64]) {
        let mut sorted = d.to_vec();
        sorted.sort_by(f64::total_cmp);
        for (k, &lam) in modes.eigenvalues.iter().enumerate() {
            assert!((lam - sorted[k] / 2.0).abs() < 1e-13, "{k}: {lam}");
        }
        let g = modes.shapes.transpose() * &m.mass * &modes.shapes;
        assert!((g - DMatrix::identity(modes.len(), modes.len())).amax() < 1e-12);
    }

    #[test]
    fn repeated_eigenvalues_are_found_or_handed_to_the_dense_path() {
        // Diagonal pencils of 80 DOFs: in exact arithmetic a Krylov space
        // holds one vector per distinct eigenvalue.
        let mut m = FeModel::assemble(&section(0.0), &config(0.0, 20)).unwrap();
        let n = m.n_dofs();
        m.mass = DMatrix::from_diagonal_element(n, n, 2.0);
        // (a) d = 1 + i, except d = 5 and d = 9 doubled.
        let d: Vec<f64> = (0..n)
            .map(|i| match i {
                40 => 5.0,
                41 => 9.0,
                _ if i < 40 => 1.0 + i as f64,
                _ => 100.0 + i as f64,
            })
            .collect();
        m.stiffness = DMatrix::from_diagonal(&DVector::from_vec(d.clone()));
        // Six modes: the first 26 Lanczos steps converge without the second
        // copy of λ = 2.5; the inertia count (7 below s) rejects the list.
        let (modes, used) = Modes::solve_with(&m, 6, Some(Method::Lanczos)).unwrap();
        assert_eq!(used, Method::Dense);
        check_diagonal(&m, &modes, &d);
        // Twelve modes: the extended run (56 steps) resolves both copies of
        // λ = 2.5 and λ = 4.5 from the rounding-level components.
        let (modes, used) = Modes::solve_with(&m, 12, Some(Method::Lanczos)).unwrap();
        assert_eq!(used, Method::Lanczos);
        check_diagonal(&m, &modes, &d);
        // (b) five distinct values, 16 copies each: every five steps β_j
        // collapses to rounding level and the process goes on in a new
        // direction (the re-orthogonalised residue, or a pseudo-random
        // restart if β_j vanishes).
        let d: Vec<f64> = (0..n).map(|i| (1 + i % 5) as f64).collect();
        m.stiffness = DMatrix::from_diagonal(&DVector::from_vec(d.clone()));
        for n_modes in [16, 20] {
            let (modes, _) = Modes::solve_with(&m, n_modes, Some(Method::Lanczos)).unwrap();
            check_diagonal(&m, &modes, &d);
        }
    }

    #[test]
    fn static_solver_matches_dense_cholesky() {
        for (omega, elements) in [(0.0, 40), (44.5, 40), (44.5, 100)] {
            let m = FeModel::assemble(&section(0.009), &config(omega, elements)).unwrap();
            let solver = m.static_solver().unwrap();
            assert_eq!(solver.n_dofs(), m.n_dofs());
            let dense = m.stiffness.clone().cholesky().unwrap();
            let mut tip = DVector::zeros(m.n_dofs());
            tip[m.mesh.w_dof(elements).unwrap()] = 1.0;
            tip[m.mesh.theta_dof(elements).unwrap()] = -0.3;
            let loads = [
                m.load_vector(&[1.0, -0.2, 0.03], &[0.0, 0.1]),
                m.load_vector(&[], &[2.0]),
                tip,
                DVector::from_fn(m.n_dofs(), |i, _| ((i * 37 % 11) as f64 - 5.0) / 7.0),
            ];
            // A plain solve of either kind is accurate only to ε|K||u|/|f|
            // (≈ 10⁻¹¹ here): the reference is nalgebra's dense solve refined
            // once with a compensated residual written out here (Dot2 with
            // FMA product errors over the dense lower triangle), independent
            // of the banded solver's own residual.
            let residual = |x: &DVector<f64>, f: &DVector<f64>| {
                let k = &m.stiffness;
                DVector::from_fn(f.len(), |i, _| {
                    let (mut s, mut c) = (f[i], 0.0_f64);
                    for j in 0..f.len() {
                        let a = -if i >= j { k[(i, j)] } else { k[(j, i)] };
                        let p = a * x[j];
                        let e = a.mul_add(x[j], -p);
                        let t = s + p;
                        let z = t - s;
                        c += (s - (t - z)) + (p - z) + e;
                        s = t;
                    }
                    s + c
                })
            };
            let (mut worst, mut plain) = (0.0_f64, 0.0_f64);
            for f in &loads {
                let u = solver.solve(f);
                let mut reference = dense.solve(f);
                plain = plain.max((&u - &reference).amax() / reference.amax());
                let r = residual(&reference, f);
                reference += dense.solve(&r);
                worst = worst.max((&u - &reference).amax() / reference.amax());
            }
            println!(
                "Ω = {omega}, {elements} elements: static solver vs dense Cholesky {plain:.1e} \
                 (refined dense {worst:.1e})"
            );
            assert!(worst < 1e-12, "{worst}");
            assert!(plain < 1e-9, "{plain}");
        }
    }

    #[test]
    fn static_solver_reports_divergence_and_bad_matrices() {
        // ΔI Ω² cos 2β far below −GJ (π/2l)²: the first torsion mode diverges.
        let mut s = section(0.0);
        s.inertia_difference = -1.0;
        let m = FeModel::assemble(&s, &config(44.5, 40)).unwrap();
        let e = m.static_solver().unwrap_err();
        assert!(matches!(e, StructureError::Static(_)));
        assert!(e.to_string().contains("static divergence"), "{e}");
        // The modes still solve (shifted factorisation): one negative ω².
        let (modes, used) = Modes::solve_with(&m, 10, None).unwrap();
        assert_eq!(used, Method::Lanczos);
        assert!(modes.eigenvalues[0] < 0.0 && modes.eigenvalues[1] > 0.0);
        let (dense, _) = Modes::solve_with(&m, 10, Some(Method::Dense)).unwrap();
        for (a, b) in modes.eigenvalues.iter().zip(&dense.eigenvalues) {
            assert!((a / b - 1.0).abs() < 1e-10, "{a} vs {b}");
        }
        let mut bad = FeModel::assemble(&section(0.0), &config(0.0, 4)).unwrap();
        bad.stiffness[(0, 5)] = f64::NAN;
        assert!(matches!(
            bad.static_solver(),
            Err(StructureError::Static(_))
        ));
        assert!(matches!(
            Modes::solve(&bad, 2),
            Err(StructureError::Eigen(_))
        ));
        bad.stiffness = DMatrix::zeros(3, 3);
        assert!(matches!(
            bad.static_solver(),
            Err(StructureError::Static(_))
        ));
    }

    #[test]
    fn invalid_inputs_are_named() {
        let mut s = section(0.0);
        s.ei = -1.0;
        let e = FeModel::assemble(&s, &config(0.0, 4)).unwrap_err();
        assert_eq!(
            e.to_string(),
            "section.EI = -1: must be finite and positive"
        );
        let s = section(f64::NAN);
        let e = FeModel::assemble(&s, &config(0.0, 4)).unwrap_err();
        assert!(e.to_string().starts_with("section.offset = NaN"));
        let cases: [(BeamConfig, &str); 5] = [
            (
                BeamConfig {
                    length: 0.0,
                    ..config(0.0, 4)
                },
                "blade.length",
            ),
            (
                BeamConfig {
                    root_offset: -0.1,
                    ..config(0.0, 4)
                },
                "blade.root_offset",
            ),
            (config(f64::INFINITY, 4), "rotor.omega"),
            (
                BeamConfig {
                    pitch: f64::NAN,
                    ..config(0.0, 4)
                },
                "rotor.pitch",
            ),
            (config(0.0, 2001), "solver.elements"),
        ];
        for (c, name) in cases {
            match FeModel::assemble(&section(0.0), &c) {
                Err(StructureError::InvalidInput { name: n, .. }) => assert_eq!(n, name),
                other => panic!("{name}: {other:?}"),
            }
        }
        let (m, _) = solve_blade(&section(0.0), &config(0.0, 2), 1).unwrap();
        for bad in [0, 9] {
            let e = Modes::solve(&m, bad).unwrap_err();
            assert!(e.to_string().starts_with("solver.modes"));
        }
    }
}
