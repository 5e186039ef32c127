//! The coupled flap–lag–torsion beam of a real blade: properties varying along the span (a
//! [`BladeTable`]), pre-twist, pitch, hub radius and a tip mass, rotating.
//!
//! # Functional
//!
//! The linearised free-vibration problem BModes v3.00 solves (Bir, *User's Guide to BModes*,
//! NREL/CP-500-39133, 2007; the term-by-term reading of its source is `docs/structure-
//! formulation.md`), with `θ = θp + str_tw(x)`, chord axis `ĉ = (cos θ, sin θ)` and normal
//! `n̂ = (−sin θ, cos θ)` in the `(v, w)` plane, `κ = (v'', w'')`, `e` the CG offset and
//! `e_T = tc − sc` the tension-centre offset (both as the file gives them, with the twist as
//! the file gives it: negating the twist and every offset together mirrors the section and
//! leaves every frequency unchanged):
//!
//! ```text
//! T = ½∫ [m (v̇² + ẇ²) + 2 m e φ̇ (cos θ ẇ − sin θ v̇) + (I_f + I_e) φ̇²] + T_tip
//! U = ½∫ [EI_e' (ĉ·κ)² + EI_f (n̂·κ)² + GJ φ'² + T(x)(v'² + w'²)]
//!   − ½Ω²∫ m v² + Ω²∫ m e [sin θ vφ + r (cos θ w' − sin θ v') φ] + ½Ω²∫ (I_e − I_f) cos 2θ φ²
//! T(x) = Ω² cos βp ∫ₓᴸ m (r0 + ξ cos βp) dξ,   r = r0 + x
//! ```
//!
//! Ours, where it departs from BModes:
//! - the axial field is condensed out instead of kept: for the low modes axial inertia is
//!   negligible, `u' = e_T ĉ·κ` minimises `½EA(u' − e_T ĉ·κ)² − ½EA e_T²(ĉ·κ)²`, which leaves
//!   `EI_e' = EI_e − EA e_T²` (BModes keeps `u` and prints its axial modes among the others);
//! - precone `βp` (the blade coned at its root, at `r0` in the hub plane) makes the tension
//!   `Ω² cos βp ∫ m (r0 + ξ cos βp)` (the axial component of the centrifugal force of the coned
//!   blade) and adds the out-of-plane softening `−½Ω² sin²βp ∫ m (w + e cos θ φ)²`
//!   (the flap displacement's radial component `−w sin βp`); BModes leaves precone out of the
//!   free vibration ([`Compatibility::Bmodes`] does too);
//! - the tip mass adds `M Ω² cos βp (r0 + L cos βp)` to the tension (BModes adds none; again not in
//!   the compatibility mode).
//!
//! The inertias `I_f, I_e` are those of the table turned from the inertia axes to the stiffness
//! axes, `I_{f,e} = Ī ∓ ΔI cos 2(str_tw − tw_iner)` (the product of inertia dropped), as BModes
//! does. Coriolis terms are left out of the eigenproblem, as in BModes.

use nalgebra::DMatrix;

use super::assembly::{FeModel, TipPoint, assemble_global};
use super::beam::StructureError;
use super::beam::{BeamConfig, Root};
use super::element::{Densities, piecewise_rule};
use super::mesh::{Field, Mesh};
use super::section_properties::BeamSection;
use crate::blade::{BladeTable, TipMass};

/// How the properties are sampled along an element (`solver.property_sampling`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sampling {
    /// At every quadrature point, interpolated linearly between stations (converged answer).
    Exact = 1,
    /// BModes' convention: each element takes the properties at its midpoint (the twist is
    /// still interpolated at every quadrature point), the inertias as `m·k²` of the
    /// interpolated radii of gyration `k² = I/m`.
    Midpoint = 2,
}

/// Which of our departures from BModes apply.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Compatibility {
    /// Precone in the tension and the tip mass in the tension (the default).
    Physical,
    /// BModes v3.00's free-vibration problem exactly (no precone, no tip mass in the tension).
    Bmodes,
}

/// A real blade and its operating point.
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledBlade {
    /// The spanwise table (span fractions of the flexible length).
    pub table: BladeTable,
    /// Flexible length `L`, m.
    pub length: f64,
    /// Hub radius `r0` at the root of the flexible blade, m.
    pub hub_radius: f64,
    /// Rotor speed `Ω`, rad/s.
    pub omega: f64,
    /// Blade pitch `θp`, rad (added to the structural twist).
    pub pitch: f64,
    /// Precone `βp`, rad.
    pub precone: f64,
    /// Tip mass (zero mass: none).
    pub tip: TipMass,
    /// Element boundaries as span fractions (`0 = s_0 < … < s_N = 1`).
    pub boundaries: Vec<f64>,
    /// Property sampling along elements.
    pub sampling: Sampling,
    /// Departures from BModes on or off.
    pub compatibility: Compatibility,
    /// Root condition at `x = 0` (radius `hub_radius`): clamped, or flap and lag hinges with
    /// springs ([`Root`]).
    pub root: Root,
}

fn invalid(name: &'static str, value: f64, reason: &'static str) -> StructureError {
    StructureError::InvalidInput {
        name,
        value,
        reason,
    }
}

impl CoupledBlade {
    /// Checks the scalars and the element boundaries.
    ///
    /// # Errors
    /// [`StructureError::InvalidInput`] naming the first offending value.
    pub fn validate(&self) -> Result<(), StructureError> {
        let pos = |n, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(invalid(n, v, "must be finite and positive"))
            }
        };
        let fin = |n, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(invalid(n, v, "must be finite"))
            }
        };
        pos("blade.length", self.length)?;
        fin("blade.root_offset", self.hub_radius)?;
        if self.hub_radius < 0.0 {
            return Err(invalid(
                "blade.root_offset",
                self.hub_radius,
                "must be non-negative",
            ));
        }
        fin("rotor.omega", self.omega)?;
        fin("rotor.pitch", self.pitch)?;
        self.root
            .validate(self.omega.abs(), self.hub_radius, true)?;
        fin("rotor.precone", self.precone)?;
        for (name, v) in [
            ("tip.mass", self.tip.mass),
            ("tip.ixx_lag", self.tip.ixx_lag),
            ("tip.iyy_flap", self.tip.iyy_flap),
            ("tip.izz_torsion", self.tip.izz_torsion),
        ] {
            fin(name, v)?;
            if v < 0.0 {
                return Err(invalid(name, v, "must be non-negative"));
            }
        }
        fin("tip.cm_offset", self.tip.cm_offset)?;
        let b = &self.boundaries;
        if b.len() < 2 || b.len() > super::beam::MAX_ELEMENTS + 1 {
            return Err(invalid(
                "the blade's mesh (solver.elements with a node at every table station, or a .bmi's el_loc)",
                b.len().saturating_sub(1) as f64,
                "must have between 1 and 400 elements",
            ));
        }
        // The condensed edgewise stiffness EI_e − EA e_T² must stay positive.
        for st in self.table.stations() {
            let sec = &st.section;
            let e_t = sec.tc_offset - sec.sc_offset;
            let ei = sec.lag_stiffness - sec.axial_stiffness * e_t * e_t;
            if ei.is_nan() || ei <= 0.0 {
                return Err(invalid(
                    "blade.properties: tc_offset - sc_offset at a station",
                    e_t,
                    "makes the edgewise stiffness EI_e - EA (tc - sc)^2 non-positive",
                ));
            }
        }
        if b[0] != 0.0
            || b[b.len() - 1] != 1.0
            || b.windows(2)
                .any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
        {
            return Err(invalid(
                "element boundaries",
                b.iter().copied().find(|v| !v.is_finite()).unwrap_or(b[0]),
                "must rise strictly from 0 to 1",
            ));
        }
        Ok(())
    }

    /// The active fields: flap and lag always, torsion when the table has a torsion stiffness.
    pub fn fields(&self) -> Vec<Field> {
        let mut f = vec![Field::Flap, Field::Lag];
        if self.table.has_torsion {
            f.push(Field::Torsion);
        }
        f
    }

    /// The section of element `e` at local coordinate `ξ` (by [`Sampling`]), at `s = s_e +
    /// ξ (s_{e+1} − s_e)`.
    fn section(&self, e: usize, xi: f64) -> BeamSection {
        let (a, b) = (self.boundaries[e], self.boundaries[e + 1]);
        let s = a + xi * (b - a);
        match self.sampling {
            Sampling::Exact => self.table.sample(s),
            Sampling::Midpoint => {
                let mut sec = self.table.sample_midpoint(a, b);
                // BModes interpolates the radii of gyration k² = I/m, not I.
                let (kf, kl) = self.gyration_squared(0.5 * (a + b));
                sec.flap_inertia = sec.mass * kf;
                sec.lag_inertia = sec.mass * kl;
                let at = self.table.sample(s);
                sec.structural_twist = at.structural_twist;
                sec.inertia_twist = at.inertia_twist;
                sec
            }
        }
    }

    /// `(I_f/m, I_e/m)` at span fraction `s`, interpolated linearly between stations.
    fn gyration_squared(&self, s: f64) -> (f64, f64) {
        let ratio = |inertia: fn(&BeamSection) -> f64| {
            self.table
                .interpolate(s, |st| inertia(&st.section) / st.section.mass)
        };
        (ratio(|c| c.flap_inertia), ratio(|c| c.lag_inertia))
    }

    /// Energy densities of the functional (module documentation) for section `sec` at `x`
    /// with tension `t`.
    fn densities(&self, sec: &BeamSection, x: f64, tension: f64) -> Densities {
        let om2 = self.omega * self.omega;
        let theta = self.pitch + sec.structural_twist;
        let (s, c) = theta.sin_cos();
        let m = sec.mass;
        let e = sec.cg_offset;
        let e_t = sec.tc_offset - sec.sc_offset;
        // Inertias turned from the inertia axes to the stiffness axes (product dropped).
        let mean = 0.5 * (sec.lag_inertia + sec.flap_inertia);
        let half = 0.5 * (sec.lag_inertia - sec.flap_inertia);
        let twist_gap: f64 = sec.structural_twist - sec.inertia_twist;
        let c2d = (2.0 * twist_gap).cos();
        let (i_f, i_e) = (mean - half * c2d, mean + half * c2d);
        let ei_e = sec.lag_stiffness - sec.axial_stiffness * e_t * e_t;
        let ei_f = sec.flap_stiffness;
        let r = self.hub_radius + x;
        // Precone's out-of-plane softening −½Ω² sin²βp m w_cg², w_cg = w + e cos θ φ (not in
        // the compatibility mode).
        let sb2 = match self.compatibility {
            Compatibility::Physical => self.precone.sin().powi(2),
            Compatibility::Bmodes => 0.0,
        };
        Densities {
            m_vv: m,
            m_ww: m,
            m_vphi: -m * e * s,
            m_wphi: m * e * c,
            m_phiphi: i_f + i_e,
            ei_vv: ei_e * c * c + ei_f * s * s,
            ei_vw: (ei_e - ei_f) * s * c,
            ei_ww: ei_e * s * s + ei_f * c * c,
            tension,
            gj: sec.torsion_stiffness,
            k_vv: -om2 * m,
            k_ww: -om2 * sb2 * m,
            k_vphi: om2 * m * e * s,
            k_wphi: -om2 * sb2 * m * e * c,
            k_phiphi: om2 * (i_e - i_f) * (2.0 * theta).cos() - om2 * sb2 * m * e * e * c * c,
            k_v1phi: -om2 * m * e * r * s,
            k_w1phi: om2 * m * e * r * c,
            cf: self.tension_factor() * m * (self.tension_radius() + x),
        }
    }

    /// The radius the tension is taken about: a blade coned at its root, at `r0` in the hub
    /// plane, has its point ξ at `r0 + ξ cos βp` from the shaft, and the axial part of its
    /// centrifugal force is `Ω² cos βp (r0 + ξ cos βp) = Ω² cos²βp (r0/cos βp + ξ)` per mass:
    /// `r0/cos βp` with [`Self::tension_factor`] (`r0` in the compatibility mode).
    fn tension_radius(&self) -> f64 {
        match self.compatibility {
            Compatibility::Physical => self.hub_radius / self.precone.cos(),
            Compatibility::Bmodes => self.hub_radius,
        }
    }

    /// `Ω² cos²βp` (or `Ω²` in the compatibility mode): the tension per `∫ m r dξ`.
    fn tension_factor(&self) -> f64 {
        let om2 = self.omega * self.omega;
        match self.compatibility {
            Compatibility::Physical => om2 * self.precone.cos().powi(2),
            Compatibility::Bmodes => om2,
        }
    }

    /// Validates and assembles the free-DOF `M`, `K` and the mesh (clamped or hinged root:
    /// the hinge springs on the root slopes, [`assemble_global`]).
    ///
    /// # Errors
    /// [`StructureError::InvalidInput`] for a bad scalar or mesh.
    #[allow(clippy::type_complexity)]
    pub(crate) fn assemble(
        &self,
    ) -> Result<
        (
            DMatrix<f64>,
            DMatrix<f64>,
            Mesh,
            Vec<Vec<(f64, f64, Densities)>>,
        ),
        StructureError,
    > {
        self.validate()?;
        let l = self.length;
        let nodes: Vec<f64> = self.boundaries.iter().map(|s| s * l).collect();
        let mesh = Mesh::with_root(nodes.clone(), &self.fields(), self.root);
        let n_el = mesh.n_elements();
        let r0 = self.tension_radius();
        let factor = self.tension_factor();
        // Under exact sampling the properties have kinks at the table's stations: every
        // integral is split there (exact for the piecewise-linear properties).
        let stations: Vec<f64> = match self.sampling {
            Sampling::Exact => self
                .table
                .stations()
                .iter()
                .map(|s| s.span_fraction * l)
                .collect(),
            Sampling::Midpoint => Vec::new(),
        };
        // The local ξ of the stations strictly inside [x_a, x_b] of element e.
        let breaks = |e: usize, xa: f64, xb: f64| -> Vec<f64> {
            let (na, h) = (nodes[e], nodes[e + 1] - nodes[e]);
            let (a, b) = ((xa - na) / h, (xb - na) / h);
            stations
                .iter()
                .map(|&x| (x - na) / h)
                .filter(|&xi| xi > a + 1e-12 && xi < b - 1e-12)
                .map(|xi| (xi - a) / (b - a))
                .collect()
        };
        // ∫ m (r0 + ξ) dξ over [xa, xb] inside element e.
        let moment = |e: usize, xa: f64, xb: f64| -> f64 {
            let (na, h) = (nodes[e], nodes[e + 1] - nodes[e]);
            piecewise_rule(&breaks(e, xa, xb))
                .iter()
                .map(|&(g, wt)| {
                    let x = xa + g * (xb - xa);
                    let sec = self.section(e, (x - na) / h);
                    wt * (xb - xa) * sec.mass * (r0 + x)
                })
                .sum()
        };
        // Tension at the outer end of each element, accumulated from the tip inward.
        let mut outer = vec![0.0; n_el];
        let tip_force = match self.compatibility {
            Compatibility::Physical => self.tip.mass * (r0 + l),
            Compatibility::Bmodes => 0.0,
        };
        let mut acc = tip_force;
        for e in (0..n_el).rev() {
            outer[e] = acc;
            acc += moment(e, nodes[e], nodes[e + 1]);
        }
        let rule = |e: usize| piecewise_rule(&breaks(e, nodes[e], nodes[e + 1]));
        let (mut mass, mut stiff, densities) = assemble_global(&mesh, rule, |e, xi| {
            let (xa, xb) = (nodes[e], nodes[e + 1]);
            let x = xa + xi * (xb - xa);
            let t = factor * (outer[e] + moment(e, x, xb));
            let sec = self.section(e, xi);
            self.densities(&sec, x, t)
        });
        self.add_tip_mass(&mesh, &mut mass, &mut stiff);
        Ok((mass, stiff, mesh, densities))
    }

    /// The tip mass's inertia at the tip node: `½M(v̇² + ẇ²) + M c ẇφ̇ + ½(I_lag + M c²) v̇'² +
    /// ½ I_flap ẇ'² + ½(I_tor + M c²) φ̇² + I_xy v̇'ẇ' + I_zx v̇'φ̇ + I_yz ẇ'φ̇` (`c` the chordwise
    /// offset, along the unpitched lag axis as in BModes). BModes gives it no stiffness; with
    /// our physics it is in the tension, its centrifugal force `F_t` acts at its offset centre
    /// of mass (`F_t c w'_t φ_t`, as the span's), and it softens the in-plane and (with precone)
    /// the out-of-plane motion: `−½Ω²M v_t² − ½Ω² sin²βp M (w_t + c φ_t)²`.
    fn add_tip_mass(&self, mesh: &Mesh, mass: &mut DMatrix<f64>, stiff: &mut DMatrix<f64>) {
        let t = &self.tip;
        let tip = mesh.n_elements();
        // BModes v3.00 reads the `cm_axial` line into its chordwise offset (docs/structure-
        // formulation.md, tip mass); the compatibility mode does the same.
        let c = match self.compatibility {
            Compatibility::Physical => t.cm_offset,
            Compatibility::Bmodes => t.cm_axial,
        };
        let (v, vs, w, ws, ph) = (
            mesh.v_dof(tip),
            mesh.lag_slope_dof(tip),
            mesh.w_dof(tip),
            mesh.slope_dof(tip),
            mesh.theta_dof(tip),
        );
        let mut add = |a: Option<usize>, b: Option<usize>, value: f64| {
            if let (Some(a), Some(b)) = (a, b) {
                mass[(a, b)] += value;
                if a != b {
                    mass[(b, a)] += value;
                }
            }
        };
        add(v, v, t.mass);
        add(w, w, t.mass);
        add(w, ph, t.mass * c);
        add(vs, vs, t.ixx_lag + t.mass * c * c);
        add(ws, ws, t.iyy_flap);
        add(ph, ph, t.izz_torsion + t.mass * c * c);
        add(vs, ws, t.ixy);
        add(vs, ph, t.izx);
        add(ws, ph, t.iyz);
        if self.compatibility == Compatibility::Physical {
            let om2 = self.omega * self.omega;
            let sb2 = self.precone.sin().powi(2);
            let mut add_k = |a: Option<usize>, b: Option<usize>, value: f64| {
                if let (Some(a), Some(b)) = (a, b) {
                    stiff[(a, b)] += value;
                    if a != b {
                        stiff[(b, a)] += value;
                    }
                }
            };
            add_k(v, v, -om2 * t.mass);
            // Its axial centrifugal force acting at the offset centre of mass (the span's
            // k_w1φ term): F_t c w'_t φ_t.
            let f_t = self.tension_factor() * t.mass * (self.tension_radius() + self.length);
            add_k(ws, ph, f_t * c);
            add_k(w, w, -om2 * sb2 * t.mass);
            add_k(w, ph, -om2 * sb2 * t.mass * c);
            add_k(ph, ph, -om2 * sb2 * t.mass * c * c);
        }
    }
}

impl CoupledBlade {
    /// The tip mass as the root loads see it (the offset as the stiffness reads it).
    fn tip_point(&self) -> TipPoint {
        let t = &self.tip;
        let om2 = self.omega * self.omega;
        let (offset, physical) = match self.compatibility {
            Compatibility::Physical => (t.cm_offset, 1.0),
            Compatibility::Bmodes => (t.cm_axial, 0.0),
        };
        TipPoint {
            mass: t.mass,
            offset,
            ixx_lag: t.ixx_lag,
            iyy_flap: t.iyy_flap,
            izz_torsion: t.izz_torsion,
            axial_cf: physical
                * self.tension_factor()
                * t.mass
                * (self.tension_radius() + self.length),
            inplane_cf: physical * om2 * t.mass,
            flap_cf: physical * om2 * self.precone.sin().powi(2) * t.mass,
        }
    }
}

impl FeModel {
    /// The finite-element model of a real blade ([`CoupledBlade::assemble`]). Its `section`
    /// and `config` hold the blade's length, hub radius, speed and pitch and a nominal section
    /// (unit mass and inertia): they describe the operating point, not the properties.
    ///
    /// # Errors
    /// As [`CoupledBlade::assemble`].
    pub fn assemble_coupled(blade: &CoupledBlade) -> Result<FeModel, StructureError> {
        let (mass, stiffness, mesh, densities) = blade.assemble()?;
        Ok(FeModel {
            mass,
            stiffness,
            config: BeamConfig {
                length: blade.length,
                root_offset: blade.hub_radius,
                omega: blade.omega,
                pitch: blade.pitch,
                elements: mesh.n_elements(),
                root: blade.root,
            },
            mesh,
            section: BeamSection::paper(1.0, 1.0, 1.0, 1.0, 0.0, 0.0),
            densities,
            tip: (blade.tip.mass > 0.0).then(|| blade.tip_point()),
        })
    }
}
