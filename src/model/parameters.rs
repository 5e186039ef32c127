//! The model's parameters: every parameter of INTERFACE.md as one typed record, its defaults
//! (the paper's case), its validation, and how it turns into the structure (the blade file,
//! the beam, the finite-element model) and the aerodynamics.

use super::{FlightParameters, ModelError, RootKind, check, variables};
use crate::aero::{self, BladeElement};
use crate::blade::{BladeFile, BladeTable, Format, TipMass};
use crate::section::{SectionInputs, SectionProperties};
use crate::structure::closed_form::{ClosedFormBeam, PaperFrequencies};
use crate::structure::fem::{
    BeamConfig, BeamSection, Compatibility, CoupledBlade, FeModel, Mesh, Sampling,
};
use std::sync::Arc;

/// How the base pitch is chosen (INTERFACE.md numbering, from 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PitchMode {
    /// Solved from Eq. 25 at initialization.
    Trim = 1,
    /// `rotor.pitch_base`.
    Fixed = 2,
}

impl PitchMode {
    /// From the 1-based enumeration value.
    pub fn from_index(i: i32) -> Option<PitchMode> {
        match i {
            1 => Some(PitchMode::Trim),
            2 => Some(PitchMode::Fixed),
            _ => None,
        }
    }
}

/// Every parameter of INTERFACE.md, SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameters {
    /// l, m.
    pub length: f64,
    /// Hub radius to the blade root, m.
    pub root_offset: f64,
    /// Section analysis inputs (chord, airfoil, shell, core, source).
    pub section: SectionInputs,
    /// Ω, rad/s.
    pub omega: f64,
    /// Trim or fixed base pitch.
    pub pitch_mode: PitchMode,
    /// Base pitch for `fixed`, rad.
    pub pitch_base: f64,
    /// Azimuth offset ψ of this blade: the gust is V∞ sin(Ωt + ψ), rad.
    pub azimuth: f64,
    /// ρ_air, kg/m³.
    pub rho: f64,
    /// Lift-curve slope a, 1/rad.
    pub lift_slope: f64,
    /// Arm of Eq. 22, m.
    pub moment_arm: f64,
    /// W_g, N.
    pub gross_weight: f64,
    /// A_d, m².
    pub disk_area: f64,
    /// Trim target F_z|DL, N.
    pub lift_target: f64,
    /// Include the blade's flap velocity in the inflow.
    pub aero_damping: bool,
    /// Initial flap slope (Eq. 30), m/m.
    pub w_slope: f64,
    /// Initial twist rate (Eq. 31), rad/m.
    pub theta_slope: f64,
    /// Finite elements along the blade.
    pub elements: i32,
    /// Modes kept in the modal model.
    pub modes: i32,
    /// Modal structural damping ratio.
    pub damping_ratio: f64,
    /// `blade.properties`: a blade property file (BModes, ElastoDyn, our CSV), relative to
    /// [`Parameters::resource_dir`] or absolute; empty for the paper's uniform blade.
    pub blade_properties: String,
    /// `solver.property_sampling`.
    pub property_sampling: Sampling,
    /// `rotor.precone`, rad.
    pub precone: f64,
    /// `blade.tip_mass*`: the tip mass (zero: none).
    pub tip: TipMass,
    /// The FMU's `resources/` folder (set by the FMI layer, not a variable): relative blade
    /// files are found there.
    pub resource_dir: Option<std::path::PathBuf>,
    /// A blade table given as arrays (the C API's `rb_config_set_blade_table`, not a
    /// variable): used instead of `blade.properties`.
    pub blade_table: Option<Arc<BladeTable>>,
    /// The blade file's values have been applied to these parameters
    /// ([`Parameters::with_blade_file`]; carried by the FMU state), so they are not applied
    /// again.
    pub blade_applied: bool,
    /// The forward-flight parameters (issue 12).
    pub flight: FlightParameters,
}

/// Eq. 25's disk-loading target for a blade: (W_g/A_d)·c·l.
pub fn disk_loading_lift(gross_weight: f64, disk_area: f64, chord: f64, length: f64) -> f64 {
    gross_weight / disk_area * chord * length
}

/// The default `aero.gross_weight`, N: the paper's 2500 kg Bo 105.
pub const DEFAULT_GROSS_WEIGHT: f64 = 24525.0;

impl Default for Parameters {
    fn default() -> Self {
        let (length, chord, gross_weight, disk_area) = (4.91, 0.27, DEFAULT_GROSS_WEIGHT, 76.0);
        Parameters {
            length,
            root_offset: 0.0,
            section: SectionInputs {
                chord,
                ..SectionInputs::paper()
            },
            omega: 44.5,
            pitch_mode: PitchMode::Trim,
            pitch_base: 0.5f64.to_radians(),
            azimuth: 0.0,
            rho: 1.225,
            lift_slope: 5.7,
            moment_arm: 0.0555,
            gross_weight,
            disk_area,
            lift_target: disk_loading_lift(gross_weight, disk_area, chord, length),
            aero_damping: false,
            w_slope: 0.0175,
            theta_slope: 0.005332,
            elements: 40,
            modes: 10,
            damping_ratio: 0.0,
            blade_properties: String::new(),
            property_sampling: Sampling::Exact,
            precone: 0.0,
            tip: TipMass::default(),
            resource_dir: None,
            blade_table: None,
            blade_applied: false,
            flight: FlightParameters::default(),
        }
    }
}

impl Parameters {
    /// Validate everything outside the section analysis (which validates its own inputs).
    pub fn validate(&self) -> Result<(), ModelError> {
        check(
            "blade.length",
            self.length,
            self.length > 0.0,
            "must be positive",
        )?;
        check(
            "blade.root_offset",
            self.root_offset,
            self.root_offset >= 0.0,
            "must be zero or positive",
        )?;
        check(
            "rotor.omega",
            self.omega,
            self.omega >= 0.0,
            "must be zero or positive",
        )?;
        check(
            "rotor.pitch_base",
            self.pitch_base,
            self.pitch_base.abs() <= aero::MAX_TRIM_PITCH,
            aero::PITCH_RANGE,
        )?;
        check("rotor.azimuth", self.azimuth, true, "must be finite")?;
        check("aero.rho", self.rho, self.rho > 0.0, "must be positive")?;
        check(
            "aero.lift_slope",
            self.lift_slope,
            self.lift_slope > 0.0,
            "must be positive",
        )?;
        check(
            "aero.moment_arm",
            self.moment_arm,
            // (An invalid chord is the section analysis's to report.)
            self.section.chord.is_nan()
                || self.section.chord <= 0.0
                || self.moment_arm.abs() <= self.section.chord,
            "must lie within ±blade.chord (the aerodynamic centre lies in the section)",
        )?;
        check(
            "aero.gross_weight",
            self.gross_weight,
            self.gross_weight >= 0.0,
            "must be zero or positive",
        )?;
        check(
            "aero.disk_area",
            self.disk_area,
            self.disk_area > 0.0,
            "must be positive",
        )?;
        check("aero.lift_target", self.lift_target, true, "must be finite")?;
        check("init.w_slope", self.w_slope, true, "must be finite")?;
        check("init.theta_slope", self.theta_slope, true, "must be finite")?;
        let max = crate::structure::fem::MAX_ELEMENTS as i32;
        if !(1..=max).contains(&self.elements) {
            return Err(ModelError(format!(
                "solver.elements = {}: must lie in 1..={max} (initialization grows as the cube)",
                self.elements
            )));
        }
        if !(1..=variables::MAX_MODES as i32).contains(&self.modes) {
            return Err(ModelError(format!(
                "solver.modes = {}: must lie in 1..={}",
                self.modes,
                variables::MAX_MODES
            )));
        }
        check(
            "damping.ratio",
            self.damping_ratio,
            (0.0..1.0).contains(&self.damping_ratio),
            "must lie in [0, 1)",
        )?;
        check(
            "rotor.precone",
            self.precone,
            self.precone.abs() < 0.5 * std::f64::consts::PI,
            "must lie in (-pi/2, pi/2)",
        )?;
        let t = &self.tip;
        for (name, v) in [
            ("blade.tip_mass", t.mass),
            ("blade.tip_inertia_lag", t.ixx_lag),
            ("blade.tip_inertia_flap", t.iyy_flap),
            ("blade.tip_inertia_torsion", t.izz_torsion),
        ] {
            check(name, v, v >= 0.0, "must be non-negative")?;
        }
        check("blade.tip_mass_offset", t.cm_offset, true, "must be finite")?;
        self.flight.validate()?;
        if self.flight.root == RootKind::Hinged
            && self.flight.hinge_offset != 0.0
            && self.root_offset != 0.0
            && self.flight.hinge_offset != self.root_offset
        {
            return Err(ModelError(format!(
                "hinge.offset = {} and blade.root_offset = {}: with blade.root = hinged the \
                 blade starts at the hinge; set one of them (or both equal)",
                self.flight.hinge_offset, self.root_offset
            )));
        }
        Ok(())
    }

    /// The blade file named by `blade.properties`, resolved: an absolute path as it is, a
    /// relative one against [`Parameters::resource_dir`] (the FMU's `resources/`), else
    /// against the working directory.
    pub fn blade_path(&self) -> Option<std::path::PathBuf> {
        self.resource_path(&self.blade_properties)
    }

    /// A file parameter's path: None when empty; absolute as it is; relative against
    /// [`Parameters::resource_dir`] (the FMU's `resources/`), else the working directory.
    fn resource_path(&self, name: &str) -> Option<std::path::PathBuf> {
        let name = name.trim();
        if name.is_empty() {
            return None;
        }
        let path = std::path::Path::new(name);
        Some(match &self.resource_dir {
            Some(dir) if path.is_relative() => dir.join(path),
            _ => path.to_path_buf(),
        })
    }

    /// Loads `blade.properties` (if set) and applies what a BModes main file gives — rotor
    /// speed, hub radius, flexible length, precone, pitch (as `fixed`), tip mass — to every
    /// one of those parameters still at its default (ours: "explicitly set" is read as
    /// "differs from the default", so that a host that writes every start value back does not
    /// silence the file). With any blade file a default `rotor.pitch_mode = trim` becomes
    /// `fixed` (the trim of Eq. 25 targets the paper's helicopter).
    ///
    /// # Errors
    /// The file's own error, naming the file, line and column.
    pub fn with_blade_file(&self) -> Result<(Parameters, Option<Arc<BladeFile>>), ModelError> {
        if let Some(table) = &self.blade_table {
            let mut p = self.clone();
            if p.pitch_mode == Parameters::default().pitch_mode {
                p.pitch_mode = PitchMode::Fixed;
            }
            let file = BladeFile {
                format: Format::Arrays,
                table: (**table).clone(),
                main: None,
            };
            return Ok((p, Some(Arc::new(file))));
        }
        let Some(path) = self.blade_path() else {
            return Ok((self.clone(), None));
        };
        // The mesh a sections table makes is checked before any station is analysed.
        let mesh = |spans: &[f64]| self.check_table_mesh(spans);
        let file =
            crate::blade::load_with_sections_checked(&path, &self.section, &mesh).map_err(|e| {
                ModelError(format!(
                    "blade.properties = \"{}\": {e}",
                    self.blade_properties
                ))
            })?;
        let d = Parameters::default();
        let mut p = self.clone();
        if p.blade_applied {
            return Ok((p, Some(Arc::new(file))));
        }
        p.blade_applied = true;
        if let Some(m) = &file.main {
            if p.omega == d.omega {
                p.omega = m.rotor_speed;
            }
            if p.root_offset == d.root_offset {
                p.root_offset = m.hub_radius;
            }
            if p.length == d.length {
                p.length = m.radius - m.hub_radius;
            }
            if p.precone == d.precone {
                p.precone = m.precone;
            }
            if p.pitch_base == d.pitch_base {
                p.pitch_base = m.pitch;
            }
            if p.tip == d.tip {
                p.tip = m.tip;
            }
        }
        if p.pitch_mode == d.pitch_mode {
            p.pitch_mode = PitchMode::Fixed;
        }
        p.validate()?;
        Ok((p, Some(Arc::new(file))))
    }

    /// The size of the mesh a table of stations at `spans` makes ([`Parameters::coupled_blade`]),
    /// checked from the span fractions alone: under `exact` a node at every station may take
    /// the mesh past [`crate::structure::fem::MAX_ELEMENTS`] elements.
    fn check_table_mesh(&self, spans: &[f64]) -> Result<(), String> {
        if self.property_sampling != Sampling::Exact {
            return Ok(());
        }
        let n = self.elements.max(1) as usize;
        let elements = exact_boundaries(spans, n).len().saturating_sub(1);
        let max = crate::structure::fem::MAX_ELEMENTS;
        if elements > max {
            return Err(format!(
                "solver.elements = {} with a node at each of the {} stations makes a mesh of \
                 {elements} elements, more than {max} (solver.property_sampling = exact; \
                 refused before any station is analysed)",
                self.elements,
                spans.len()
            ));
        }
        Ok(())
    }

    /// The coupled beam of a real blade at rotor speed `omega` and pitch `pitch`. The mesh:
    /// under `midpoint`, the file's element boundaries (BModes `el_loc`) unless
    /// `solver.elements` differs from its default, else `solver.elements` equal elements;
    /// under `exact`, `solver.elements` equal elements with a node added at every station of
    /// the table (a property kink inside an element would cut the convergence from h⁴ to h²;
    /// uniform nodes closer than a third of an element to a station give way to it).
    /// `midpoint` reproduces BModes exactly ([`Compatibility::Bmodes`]); `exact` adds
    /// precone and the tip mass to the tension.
    pub fn coupled_blade(&self, file: &BladeFile, omega: f64, pitch: f64) -> CoupledBlade {
        let default_elements = Parameters::default().elements;
        let n = self.elements.max(1) as usize;
        let boundaries = match (&file.main, self.property_sampling) {
            (Some(m), Sampling::Midpoint) if self.elements == default_elements => {
                m.element_boundaries.clone()
            }
            (_, Sampling::Midpoint) => Mesh::uniform_nodes(1.0, n),
            (_, Sampling::Exact) => {
                let stations: Vec<f64> = file
                    .table
                    .stations()
                    .iter()
                    .map(|s| s.span_fraction)
                    .collect();
                exact_boundaries(&stations, n)
            }
        };
        CoupledBlade {
            table: file.table.clone(),
            length: self.length,
            hub_radius: self.root_offset,
            omega,
            pitch,
            precone: self.precone,
            tip: self.tip,
            boundaries,
            sampling: self.property_sampling,
            compatibility: match self.property_sampling {
                Sampling::Midpoint => Compatibility::Bmodes,
                Sampling::Exact => Compatibility::Physical,
            },
            root: self.structure_root(),
        }
    }

    /// The paper's closed-form frequencies (Eqs. 43–45) of `section` at rotor speed `omega`.
    /// Eqs. 43–44 use the paper's k² = J̄/A (A = A_shell + A_core) where the section has a
    /// geometry, `polar_inertia / mass` under `direct`.
    pub fn paper_frequencies(&self, section: &SectionProperties, omega: f64) -> PaperFrequencies {
        let g = &section.geometry;
        let k2 = section.j_bar / (g.a_shell + g.a_rohacell + g.a_honeycomb);
        let mut beam = ClosedFormBeam::new(section.beam, self.length);
        if k2.is_finite() {
            beam.rotary_inertia = section.beam.mass * k2;
        }
        PaperFrequencies::new(&beam, omega)
    }

    /// The finite-element beam of `section` at rotor speed `omega` and pitch `pitch`.
    pub fn beam(
        &self,
        section: &SectionProperties,
        omega: f64,
        pitch: f64,
    ) -> (BeamSection, BeamConfig) {
        (
            section.beam,
            BeamConfig {
                length: self.length,
                root_offset: self.root_offset,
                omega,
                pitch,
                elements: self.elements as usize,
                root: self.structure_root(),
            },
        )
    }

    /// The airfoil table of `aero.airfoil_table`, resolved like `blade.properties` (absolute,
    /// or relative to the FMU's `resources/`, else to the working directory); None when empty.
    ///
    /// # Errors
    /// The table's own error (file, line, column, value), named by the parameter.
    pub fn airfoil_table(
        &self,
    ) -> Result<Option<Arc<crate::aero::table::AirfoilTable>>, ModelError> {
        let name = self.flight.airfoil_table.trim();
        let Some(path) = self.resource_path(name) else {
            return Ok(None);
        };
        crate::aero::table::AirfoilTable::read(&path)
            .map(|t| Some(Arc::new(t)))
            .map_err(|e| ModelError(format!("aero.airfoil_table = \"{name}\": {e}")))
    }

    /// The root condition of the structure (`blade.root`, `hinge.*`).
    pub fn structure_root(&self) -> crate::structure::fem::Root {
        let f = &self.flight;
        match f.root {
            RootKind::Clamped => crate::structure::fem::Root::Clamped,
            RootKind::Hinged => crate::structure::fem::Root::Hinged {
                flap_stiffness: f.flap_stiffness,
                lag_stiffness: f.lag_stiffness,
            },
        }
    }

    /// With `blade.root = hinged` the blade starts at the hinge: a set `hinge.offset` is the
    /// root offset in use (and `blade.root_offset` reads it back); the other way round, the
    /// root offset is the hinge's radius (`validate` refuses two different values).
    pub fn with_hinge_offset(mut self) -> Parameters {
        if self.flight.root == RootKind::Hinged {
            if self.flight.hinge_offset != 0.0 {
                self.root_offset = self.flight.hinge_offset;
            } else {
                self.flight.hinge_offset = self.root_offset;
            }
        }
        self
    }

    /// The finite-element model at rotor speed `omega` and pitch `pitch`: the paper's uniform
    /// beam of `section`, or the coupled beam of the blade file (the one path the model and
    /// the C API take).
    ///
    /// # Errors
    /// A structural input error, naming the variable.
    pub fn fe_model(
        &self,
        section: &SectionProperties,
        blade: Option<&BladeFile>,
        omega: f64,
        pitch: f64,
    ) -> Result<FeModel, ModelError> {
        Ok(match blade {
            None => {
                let (beam, config) = self.beam(section, omega, pitch);
                FeModel::assemble(&beam, &config)?
            }
            Some(file) => FeModel::assemble_coupled(&self.coupled_blade(file, omega, pitch))?,
        })
    }

    /// The blade-element constants of these parameters.
    pub fn blade_element(&self) -> BladeElement {
        BladeElement {
            rho: self.rho,
            lift_slope: self.lift_slope,
            chord: self.section.chord,
            length: self.length,
            root_offset: self.root_offset,
        }
    }
}

/// The element boundaries under `exact` sampling ([`Parameters::coupled_blade`]): `n` equal
/// elements with a node added at every station; uniform nodes closer than a third of an
/// element to a station give way to it.
fn exact_boundaries(stations: &[f64], n: usize) -> Vec<f64> {
    let near = |x: f64| {
        stations
            .iter()
            .any(|&s| (s - x).abs() < 1.0 / (3 * n) as f64)
    };
    let mut b: Vec<f64> = Mesh::uniform_nodes(1.0, n)
        .into_iter()
        .filter(|&x| !near(x))
        .chain(stations.iter().copied())
        .collect();
    b.sort_by(f64::total_cmp);
    b.dedup();
    b
}
