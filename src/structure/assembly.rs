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
//! # Hinged root (ours)
//!
//! With [`Root::Hinged`](super::beam::Root::Hinged) the root slope `w'_0` stays free (first free index, ahead of
//! `θm_0`; [`Mesh`] documents the numbering) and the flap-hinge spring adds `½ k_β w'(0)²` to
//! the strain energy, i.e. `k_β` to that diagonal entry of `K`; nothing else changes. The weak
//! form's root boundary term then gives the hinge condition `EI w''(0) = k_β w'(0)` (`= 0`
//! without a spring), and the tension `T(x)`, which already carries the root offset, supplies
//! the centrifugal restoring moment of the rigid flap mode, `ν_β² = 1 + (3/2) e/(R − e)` for a
//! uniform blade with `e = r0`.
//!

use nalgebra::{DMatrix, DVector};

use super::beam::{BeamConfig, StructureError};
use super::element::{Densities, GAUSS, LAG, TWIST, element_matrices, hermite, lagrange, poly};
use super::mesh::{Field, Mesh};
use super::modes::Modes;
use super::section_properties::BeamSection;
use crate::numeric::static_solve::StaticSolver;

/// Constrained (free-DOF) global finite-element matrices of the blade.
#[derive(Debug, Clone)]
pub struct FeModel {
    /// Consistent mass matrix `M` (free DOFs), symmetric positive definite.
    pub mass: DMatrix<f64>,
    /// Stiffness matrix `K = K_s + K_T + K_p + K_c` (free DOFs), symmetric.
    pub stiffness: DMatrix<f64>,
    /// Mesh and DOF map.
    pub mesh: Mesh,
    /// Section used for the assembly (the paper's uniform beam; a nominal one for a real
    /// blade, [`FeModel::assemble_coupled`]).
    pub section: BeamSection,
    /// Configuration used for the assembly.
    pub config: BeamConfig,
    /// The quadrature points `(ξ, wt)` of every element and the energy densities there (what
    /// the matrices were integrated from): the response's span functionals (root loads) use
    /// them, so that they hold for properties varying along the span.
    pub(crate) densities: Vec<Vec<(f64, f64, Densities)>>,
    /// A point mass at the tip (a real blade's tip mass), for the root loads.
    pub(crate) tip: Option<TipPoint>,
}

/// The tip mass as the root loads see it: its inertia (mass, chordwise offset `c` of its
/// centre of mass, rotary inertias) and its centrifugal terms (zero where the stiffness has
/// none, as in BModes' problem).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct TipPoint {
    pub mass: f64,
    pub offset: f64,
    pub ixx_lag: f64,
    pub iyy_flap: f64,
    pub izz_torsion: f64,
    /// Its axial centrifugal force `M Ω² cos²βp (r0 + L)`.
    pub axial_cf: f64,
    /// Its lateral centrifugal stiffness `Ω² M` in-plane and `Ω² sin²βp M` out of plane.
    pub inplane_cf: f64,
    pub flap_cf: f64,
}

impl FeModel {
    /// Validates the inputs and assembles `M` and `K` from the element
    /// matrices of the module documentation (energies of Eqs. 16–20; clamped
    /// root of Eq. 28 by deleting `w_0, w'_0, θ_0`, or the hinged root of the module
    /// documentation keeping `w'_0` with its spring).
    ///
    /// # Errors
    /// [`StructureError::InvalidInput`] for a non-finite or non-physical
    /// section or configuration value, or a hinged root with nothing holding its rigid flap
    /// mode ([`Root::validate`](super::beam::Root::validate)).
    pub fn assemble(section: &BeamSection, config: &BeamConfig) -> Result<Self, StructureError> {
        section.validate_uniform()?;
        config.validate()?;
        let mesh = Mesh::with_root(
            Mesh::uniform_nodes(config.length, config.elements),
            &[Field::Flap, Field::Torsion],
            config.root,
        );
        let h = mesh.element_length();
        let s = section;
        let (l, r0, om2) = (config.length, config.root_offset, config.omega.powi(2));
        let i_sc = s.inertia_about_shear_centre();
        let e = s.offset();
        let k_prop = s.inertia_difference() * om2 * (2.0 * config.pitch).cos();
        let c_coef = s.mass * e * om2 * config.pitch.cos();
        // Eqs. 16–20 as energy densities: M_ww = m, M_wθ = −m e, M_θθ = I_cg + m e²,
        // EI = D_b, T(x), K_wθ = −c(x) w'θ, GJ = D_t, ΔI Ω² cos 2β.
        let densities = |x: f64| Densities {
            m_ww: s.mass,
            m_wphi: -s.mass * e,
            m_phiphi: i_sc,
            ei_ww: s.flap_stiffness,
            tension: s.mass * om2 * (r0 * (l - x) + 0.5 * (l * l - x * x)),
            cf: s.mass * om2 * (r0 + x),
            gj: s.torsion_stiffness,
            k_phiphi: k_prop,
            k_w1phi: -c_coef * (r0 + x),
            ..Densities::default()
        };
        let (mass, stiff, densities) = assemble_global(
            &mesh,
            |_| GAUSS.to_vec(),
            |e, xi| densities(mesh.nodes[e] + xi * h),
        );
        Ok(Self {
            mass,
            stiffness: stiff,
            mesh,
            section: *section,
            config: *config,
            densities,
            tip: None,
        })
    }

    /// The first trial shift σ of the eigen-solution, used only if `K` is indefinite (a
    /// strongly negative propeller moment): `1 + Ω²(1 + r)` with `r` the largest
    /// `|k_φφ|/(Ω² m_φφ)` over the quadrature points (the paper's `|ΔI| cos 2β / I_sc`), from
    /// the energy densities, so that it holds for any blade.
    pub fn trial_shift(&self) -> f64 {
        let om2 = self.config.omega.powi(2);
        let r = self
            .densities
            .iter()
            .flatten()
            .filter(|(_, _, d)| d.m_phiphi > 0.0 && om2 > 0.0)
            .map(|(_, _, d)| d.k_phiphi.abs() / (om2 * d.m_phiphi))
            .fold(0.0, f64::max);
        1.0 + om2 * (1.0 + r)
    }

    /// Number of free DOFs (`4N`, plus the root slope of a hinged root).
    pub fn n_dofs(&self) -> usize {
        self.mesh.n_free_dofs()
    }

    /// Free indices of the root slopes `(w'(0), v'(0))`: the flap and lag hinge angles of a
    /// hinged root; `None` when clamped or the field is absent.
    pub fn root_slope_dofs(&self) -> (Option<usize>, Option<usize>) {
        (self.mesh.slope_dof(0), self.mesh.lag_slope_dof(0))
    }

    /// Consistent load vector `f = ∫ (q N + t L) dx` of a distributed flap
    /// force `q(x) = Σ_k a_k x^k` (N/m, `a = force_poly`) and torque
    /// `t(x) = Σ_k b_k x^k` (N m/m, `b = torque_poly`), `x` in metres from
    /// the root. The 5-point rule makes it exact for polynomials up to degree
    /// 6, so `fᵀu = ∫ (q w + t θ) dx` for any FE field `u`.
    pub fn load_vector(&self, force_poly: &[f64], torque_poly: &[f64]) -> DVector<f64> {
        let mut f = DVector::zeros(self.n_dofs());
        for e in 0..self.mesh.n_elements() {
            let xa = self.mesh.nodes[e];
            let h = self.mesh.length_of(e);
            let mut fe = [0.0; 11];
            for &(xi, wt) in &GAUSS {
                let x = xa + xi * h;
                let (q, t) = (poly(force_poly, x) * wt * h, poly(torque_poly, x) * wt * h);
                let (nw, _, _) = hermite(xi, h);
                let (lt, _) = lagrange(xi, h);
                for i in 0..4 {
                    fe[i] += q * nw[i];
                }
                for i in 0..3 {
                    fe[TWIST + i] += t * lt[i];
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
        let h = self.mesh.length_of(e);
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
            th += l * val(TWIST + i);
        }
        (w, wx, th)
    }

    /// Physical `(v, v_x)` (lag) at station `x` of the free-DOF vector `u`; `(0, 0)` without
    /// a lag field.
    ///
    /// # Panics
    /// If `u.len() != self.n_dofs()`.
    pub fn interpolate_lag(&self, u: &DVector<f64>, x: f64) -> (f64, f64) {
        assert_eq!(u.len(), self.n_dofs(), "vector length must equal n_dofs()");
        let (e, xi) = self.mesh.locate(x);
        let h = self.mesh.length_of(e);
        let (nw, nd, _) = hermite(xi, h);
        let dofs = self.mesh.element_dofs(e);
        let val = |a: usize| dofs[LAG + a].map_or(0.0, |g| u[g]);
        (0..4).fold((0.0, 0.0), |(v, vx), i| {
            (v + nw[i] * val(i), vx + nd[i] * val(i))
        })
    }

    /// Free-DOF vector interpolating the fields: `w(x)` returns `(w, w_x)`
    /// at a node, `theta(x)` the twist at end and mid nodes. Root values are
    /// dropped where held (all of them when clamped; a hinged root keeps `w_x(0)`). Cubic
    /// `w` and quadratic `θ` are reproduced exactly.
    pub fn nodal_vector(
        &self,
        w: impl Fn(f64) -> (f64, f64),
        theta: impl Fn(f64) -> f64,
    ) -> DVector<f64> {
        let mut u = DVector::zeros(self.n_dofs());
        let nodes = &self.mesh.nodes;
        let mut put = |dof: Option<usize>, value: f64| {
            if let Some(d) = dof {
                u[d] = value;
            }
        };
        for (i, &x) in nodes.iter().enumerate() {
            let (wv, ws) = w(x);
            put(self.mesh.w_dof(i), wv);
            put(self.mesh.slope_dof(i), ws);
            put(self.mesh.theta_dof(i), theta(x));
        }
        if self.mesh.has(Field::Torsion) {
            for e in 0..self.mesh.n_elements() {
                put(
                    Some(self.mesh.mid_theta_dof(e)),
                    theta(0.5 * (nodes[e] + nodes[e + 1])),
                );
            }
        }
        u
    }

    /// `K⁻¹` for static solutions `K u = f`: the banded Cholesky factor
    /// `K = L Lᵀ` of the stiffness (every entry is checked to be finite, only the lower
    /// triangle is used), see [`StaticSolver::solve`].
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
        StaticSolver::new(&self.stiffness).map_err(|e| {
            StructureError::Static(if e.contains("positive definite") {
                "the stiffness matrix is not positive definite (static divergence)".into()
            } else {
                e
            })
        })
    }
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

/// Global `M` and `K` (free DOFs) of `mesh` from the energy densities `at(element, ξ)` on
/// the quadrature rule `rule(element)`: element matrices ([`element_matrices`]) scattered
/// through the DOF map (clamped and inactive DOFs dropped), plus the hinge springs of a
/// hinged root on the root slopes (`k_β` at `w'_0`, `k_ζ` at `v'_0`, module documentation);
/// also the densities at every element's quadrature points.
#[allow(clippy::type_complexity)]
pub(crate) fn assemble_global(
    mesh: &Mesh,
    mut rule: impl FnMut(usize) -> Vec<(f64, f64)>,
    mut at: impl FnMut(usize, f64) -> Densities,
) -> (DMatrix<f64>, DMatrix<f64>, Vec<Vec<(f64, f64, Densities)>>) {
    let n = mesh.n_free_dofs();
    let mut mass = DMatrix::<f64>::zeros(n, n);
    let mut stiff = DMatrix::<f64>::zeros(n, n);
    let mut all = Vec::with_capacity(mesh.n_elements());
    for e in 0..mesh.n_elements() {
        let points = rule(e);
        let mut at_points = Vec::with_capacity(points.len());
        let (me, ke) = element_matrices(mesh.length_of(e), &points, |xi| {
            let d = at(e, xi);
            at_points.push(d);
            d
        });
        all.push(
            points
                .iter()
                .zip(at_points)
                .map(|(&(xi, wt), d)| (xi, wt, d))
                .collect(),
        );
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
    if let Some((k_flap, k_lag)) = mesh.root().springs() {
        for (dof, k) in [(mesh.slope_dof(0), k_flap), (mesh.lag_slope_dof(0), k_lag)] {
            if let Some(d) = dof {
                stiff[(d, d)] += k;
            }
        }
    }
    (mass, stiff, all)
}
