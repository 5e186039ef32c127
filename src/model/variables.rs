//! The one table of variables: it drives modelDescription.xml, fmi2Get/Set, the C API's
//! by-name configuration and the documentation page.
//!
//! Each row names an FMI variable (structured naming, arrays as `name[i]`, 1-based), its
//! causality, variability, unit and meaning, and how to read or write it on the typed
//! [`Parameters`], [`Inputs`], [`Outputs`] or [`Model`]. Start values are read from
//! `Parameters::default()` and `Inputs::default()`, so the XML cannot drift from the code.

use super::{Input, Inputs, Model, Outputs, Parameters, PitchMode};
use crate::section::{SectionSource, TorsionModel};
use crate::structure::fem::{ModeKind, Sampling};
use std::sync::OnceLock;

mod flight;
mod init;
mod paper;
mod rotor;
mod solver;
mod trim;

/// Largest `solver.modes`; `modes.frequency[1..MAX_MODES]` are declared.
pub const MAX_MODES: usize = 40;

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// `parameter`.
    Parameter,
    /// `calculatedParameter`.
    CalculatedParameter,
    /// `input`.
    Input,
    /// `output`.
    Output,
    /// `local`: the continuous states of Model Exchange and their derivatives.
    Local,
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// `fixed`.
    Fixed,
    /// `tunable`.
    Tunable,
    /// `continuous`.
    Continuous,
}

/// An enumeration type (FMI `SimpleType`), items numbered from 1.
#[derive(Debug)]
pub struct EnumType {
    /// Type name.
    pub name: &'static str,
    /// Item names and descriptions, in order (value = position + 1).
    pub items: &'static [(&'static str, &'static str)],
}

/// `section.source`.
pub static SECTION_SOURCE: EnumType = EnumType {
    name: "SectionSource",
    items: &[
        ("published", "the section values listed in the paper"),
        (
            "airfoil",
            "everything computed from the airfoil, chord and shell",
        ),
        ("direct", "the section.direct.* values"),
    ],
};

/// `section.torsion`.
pub static TORSION_MODEL: EnumType = EnumType {
    name: "TorsionModel",
    items: &[
        (
            "thin_wall",
            "Bredt-Batho (shell) and Saint-Venant's estimate (core), Eq. 13",
        ),
        (
            "fe",
            "2-D finite-element Saint-Venant torsion of the bonded shell and core",
        ),
    ],
};

/// `rotor.pitch_mode`.
pub static PITCH_MODE: EnumType = EnumType {
    name: "PitchMode",
    items: &[
        ("trim", "base pitch solved from Eq. 25 at initialization"),
        ("fixed", "base pitch = rotor.pitch_base"),
    ],
};

/// `modes.kind[i]`.
pub static MODE_KIND: EnumType = EnumType {
    name: "ModeKind",
    items: &[
        (
            "bending",
            "bending-governed: most of the modal kinetic energy in w",
        ),
        (
            "torsion",
            "torsion-governed: most of the modal kinetic energy in theta",
        ),
        (
            "lag",
            "lag-governed: most of the modal kinetic energy in the in-plane deflection v",
        ),
        (
            "axial",
            "axial-governed (reserved: the axial field is condensed out, no mode has this kind)",
        ),
    ],
};

/// `solver.property_sampling`.
pub static PROPERTY_SAMPLING: EnumType = EnumType {
    name: "PropertySampling",
    items: &[
        (
            "exact",
            "properties at every quadrature point (the converged answer)",
        ),
        (
            "midpoint",
            "each element takes the properties at its midpoint: BModes' convention and problem",
        ),
    ],
};

/// Every enumeration type, for `TypeDefinitions`.
pub static ENUM_TYPES: [&EnumType; 10] = [
    &SECTION_SOURCE,
    &TORSION_MODEL,
    &PITCH_MODE,
    &MODE_KIND,
    &PROPERTY_SAMPLING,
    &flight::AERO_MODEL,
    &flight::BLADE_ROOT,
    &flight::INFLOW,
    &trim::TRIM_MODE,
    &init::INIT_STATE,
];

/// How a variable is read and written.
#[derive(Clone, Copy)]
pub enum Access {
    /// A Real parameter.
    Real(fn(&Parameters) -> f64, fn(&mut Parameters, f64)),
    /// An Integer or Enumeration parameter; the setter rejects values out of range.
    Integer(
        fn(&Parameters) -> i32,
        fn(&mut Parameters, i32) -> Result<(), String>,
    ),
    /// A Boolean parameter.
    Boolean(fn(&Parameters) -> bool, fn(&mut Parameters, bool)),
    /// A String parameter.
    String(fn(&Parameters) -> &str, fn(&mut Parameters, &str)),
    /// A Real input.
    Input(Input),
    /// A Real output.
    Output(OutputGet),
    /// A Real calculated parameter, with an array index (0-based) passed through.
    Calculated(fn(&Model, usize) -> f64, usize),
    /// An Integer or Enumeration calculated parameter, with an array index (0-based).
    CalculatedInteger(fn(&Model, usize) -> i32, usize),
    /// A continuous state or state derivative (local), with its mode index (0-based).
    Local(fn(&Model, usize) -> f64, usize),
}

/// How an output is read from [`Outputs`].
#[derive(Clone, Copy)]
pub enum OutputGet {
    /// A scalar field.
    Field(fn(&Outputs) -> f64),
    /// A scalar field of blade 1's own outputs ([`crate::model::Model::own_outputs_into`]:
    /// served without evaluating the others).
    Own(fn(&Outputs) -> f64),
    /// Element `.1` of an array field.
    Indexed(fn(&Outputs, usize) -> f64, usize),
}

impl OutputGet {
    /// The value in `o`.
    #[inline]
    pub fn of(&self, o: &Outputs) -> f64 {
        match *self {
            OutputGet::Field(f) | OutputGet::Own(f) => f(o),
            OutputGet::Indexed(f, i) => f(o, i),
        }
    }

    /// Whether the value is one of blade 1's own outputs.
    #[inline]
    pub fn is_own(&self) -> bool {
        matches!(self, OutputGet::Own(_))
    }
}

/// The FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    /// fmi2Real.
    Real,
    /// fmi2Integer (Integer and Enumeration).
    Integer,
    /// fmi2Boolean.
    Boolean,
    /// fmi2String.
    String,
}

/// One row of the table.
#[derive(Clone)]
pub struct Variable {
    /// Structured name.
    pub name: String,
    /// Value reference (unique across all types).
    pub vr: u32,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Unit (empty for none).
    pub unit: &'static str,
    /// Meaning.
    pub description: String,
    /// Enumeration type, when the variable is one.
    pub enumeration: Option<&'static EnumType>,
    /// For a state derivative: the value reference (= 1-based index) of its state.
    pub derivative_of: Option<u32>,
    /// Accessors.
    pub access: Access,
}

impl Variable {
    /// FMI base type.
    #[inline]
    pub fn base_type(&self) -> BaseType {
        match self.access {
            Access::Integer(..) | Access::CalculatedInteger(..) => BaseType::Integer,
            Access::Boolean(..) => BaseType::Boolean,
            Access::String(..) => BaseType::String,
            _ => BaseType::Real,
        }
    }
}

/// Value of a variable, for start values and documentation.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// Real.
    Real(f64),
    /// Integer or enumeration.
    Integer(i32),
    /// Boolean.
    Boolean(bool),
    /// String.
    String(String),
}

impl Variable {
    /// The start value: the default parameter or input; None for outputs and calculated
    /// parameters.
    pub fn start(&self) -> Option<Value> {
        let p = Parameters::default();
        let i = Inputs::default();
        match self.access {
            Access::Real(get, _) => Some(Value::Real(get(&p))),
            Access::Integer(get, _) => Some(Value::Integer(get(&p))),
            Access::Boolean(get, _) => Some(Value::Boolean(get(&p))),
            Access::String(get, _) => Some(Value::String(get(&p).to_string())),
            Access::Input(k) => Some(Value::Real(i[k])),
            Access::Output(_)
            | Access::Calculated(..)
            | Access::CalculatedInteger(..)
            | Access::Local(..) => None,
        }
    }
}

struct Table {
    rows: Vec<Variable>,
}

impl Table {
    fn push(
        &mut self,
        name: impl Into<String>,
        causality: Causality,
        variability: Variability,
        unit: &'static str,
        description: impl Into<String>,
        access: Access,
    ) -> &mut Variable {
        let vr = self.rows.len() as u32 + 1;
        self.rows.push(Variable {
            name: name.into(),
            vr,
            causality,
            variability,
            unit,
            description: description.into(),
            enumeration: None,
            derivative_of: None,
            access,
        });
        self.rows.last_mut().expect("just pushed")
    }

    fn real(
        &mut self,
        name: &str,
        unit: &'static str,
        desc: &str,
        get: fn(&Parameters) -> f64,
        set: fn(&mut Parameters, f64),
    ) {
        self.push(
            name,
            Causality::Parameter,
            Variability::Fixed,
            unit,
            desc,
            Access::Real(get, set),
        );
    }

    /// The row of input `k`, from its [`Input::info`].
    fn input(&mut self, k: Input) {
        let info = k.info();
        self.push(
            info.name,
            Causality::Input,
            Variability::Continuous,
            info.unit,
            info.description,
            Access::Input(k),
        );
    }

    fn output(&mut self, name: &str, unit: &'static str, desc: &str, get: fn(&Outputs) -> f64) {
        self.output_row(name, unit, desc, OutputGet::Field(get));
    }

    /// An output among blade 1's own ([`OutputGet::Own`]).
    fn own_output(&mut self, name: &str, unit: &'static str, desc: &str, get: fn(&Outputs) -> f64) {
        self.output_row(name, unit, desc, OutputGet::Own(get));
    }

    fn output_row(&mut self, name: &str, unit: &'static str, desc: &str, get: OutputGet) {
        self.push(
            name,
            Causality::Output,
            Variability::Continuous,
            unit,
            desc,
            Access::Output(get),
        );
    }

    /// An output that is element `index` of an array of [`Outputs`].
    fn output_indexed(
        &mut self,
        name: &str,
        unit: &'static str,
        desc: &str,
        get: fn(&Outputs, usize) -> f64,
        index: usize,
    ) {
        self.output_row(name, unit, desc, OutputGet::Indexed(get, index));
    }

    fn calculated(
        &mut self,
        name: &str,
        tunable: bool,
        unit: &'static str,
        desc: &str,
        get: fn(&Model, usize) -> f64,
        index: usize,
    ) {
        let variability = if tunable {
            Variability::Tunable
        } else {
            Variability::Fixed
        };
        self.push(
            name,
            Causality::CalculatedParameter,
            variability,
            unit,
            desc,
            Access::Calculated(get, index),
        );
    }

    fn array3(
        &mut self,
        base: &str,
        unit: &'static str,
        what: &str,
        get: fn(&Model, usize) -> f64,
    ) {
        for i in 0..3 {
            self.calculated(
                &format!("{base}[{}]", i + 1),
                true,
                unit,
                &format!("{what}, mode {}", i + 1),
                get,
                i,
            );
        }
    }
}

fn build() -> Vec<Variable> {
    let mut t = Table { rows: Vec::new() };
    paper::parameters(&mut t);
    // ---- inputs ----------------------------------------------------------------------
    // The paper's three where they always were (value references stay); the forward-flight
    // inputs after the real-blade variables.
    for k in Input::PAPER {
        t.input(k);
    }
    // ---- outputs ---------------------------------------------------------------------
    t.own_output("tip.w", "m", "flap deflection at the tip x = l", |o| {
        o.tip_w
    });
    t.own_output("tip.w_dot", "m/s", "flap velocity at the tip", |o| {
        o.tip_w_dot
    });
    t.own_output("tip.theta", "rad", "twist at the tip x = l, nose-up", |o| {
        o.tip_theta
    });
    t.own_output("tip.theta_dot", "rad/s", "twist rate at the tip", |o| {
        o.tip_theta_dot
    });
    t.own_output(
        "root.shear",
        "N",
        "vertical shear at the root, positive up (force summation: lift minus inertial load)",
        |o| o.root_shear,
    );
    t.own_output("root.flap_moment", "N.m", "flap bending moment at the root, positive tip-up (force summation, with the centrifugal terms)", |o| o.root_flap_moment);
    t.own_output("root.torque", "N.m", "torsional moment at the root, positive nose-up (force summation, with the centrifugal terms)", |o| o.root_torque);
    t.own_output(
        "aero.lift",
        "N",
        "total blade-element lift on the blade (Eqs. 21-24)",
        |o| o.aero_lift,
    );
    t.own_output(
        "rotor.pitch",
        "rad",
        "pitch applied at the root (base + collective, with the trim's collective under trim.mode)",
        |o| o.pitch,
    );
    paper::calculated(&mut t);
    t.rows
}

/// Model Exchange continuous states: per blade q₁…q_M then q̇₁…q̇_M, M = [`MAX_MODES`],
/// for [`crate::model::flight::MAX_BLADES`] blades, then the three inflow states (slots
/// not in use are spare states decoupled from the rotor: `Model::set_states`).
pub const N_STATES: usize = crate::model::flight::MAX_BLADES as usize * 2 * MAX_MODES + 3;

fn states(t: &mut Table) {
    let first = t.rows.len() as u32 + 1;
    for i in 0..MAX_MODES {
        t.push(
            format!("modes.q[{}]", i + 1),
            Causality::Local,
            Variability::Continuous,
            // sqrt(kg).m: no FMI unit (FMI 2 base units take integer exponents).
            "",
            format!(
                "modal coordinate of mode {} (mass-normalised, sqrt(kg).m; past solver.modes \
                 a spare state: kept as set, no output depends on it)",
                i + 1
            ),
            Access::Local(|m, i| m.state_value(i), i),
        );
    }
    for i in 0..MAX_MODES {
        t.push(
            format!("modes.q_dot[{}]", i + 1),
            Causality::Local,
            Variability::Continuous,
            "",
            format!("modal velocity of mode {} (sqrt(kg).m/s)", i + 1),
            Access::Local(|m, i| m.state_value(i), MAX_MODES + i),
        );
    }
    for i in 0..MAX_MODES {
        t.push(
            format!("der(modes.q[{}])", i + 1),
            Causality::Local,
            Variability::Continuous,
            "",
            format!("time derivative of modes.q[{}] (sqrt(kg).m/s)", i + 1),
            Access::Local(|m, i| m.state_derivative(i), i),
        )
        .derivative_of = Some(first + i as u32);
    }
    for i in 0..MAX_MODES {
        t.push(
            format!("der(modes.q_dot[{}])", i + 1),
            Causality::Local,
            Variability::Continuous,
            "",
            format!("time derivative of modes.q_dot[{}] (sqrt(kg).m/s2)", i + 1),
            Access::Local(|m, i| m.state_derivative(i), MAX_MODES + i),
        )
        .derivative_of = Some(first + (MAX_MODES + i) as u32);
    }
}

/// The real-blade variables, after every earlier one so that no value reference
/// moves.
fn blade_variables(t: &mut Table) {
    use Causality as C;
    use Variability as V;
    t.push(
        "blade.properties",
        C::Parameter,
        V::Fixed,
        "",
        "blade property file: a BModes main (.bmi) or section file, an OpenFAST ElastoDyn blade file (current or older format), our CSV, or our table of sections by station (chord, airfoil, shell thickness, layup: each station analysed like the section parameters; docs/blade-files.md); relative to the FMU's resources/ folder (which ships examples under blades/) or absolute; empty: the paper's uniform blade from the section analysis. A .bmi's rotor speed, hub radius, length, precone, pitch and tip mass apply to those parameters left at their defaults",
        Access::String(|p| &p.blade_properties, |p, v| p.blade_properties = v.to_string()),
    );
    t.push(
        "solver.property_sampling",
        C::Parameter,
        V::Fixed,
        "",
        "how an element samples a blade file's properties: exact (at every quadrature point) or midpoint (BModes' convention and problem, to reproduce its results)",
        Access::Integer(
            |p| p.property_sampling as i32,
            |p, v| {
                p.property_sampling = match v {
                    1 => Sampling::Exact,
                    2 => Sampling::Midpoint,
                    _ => return Err(format!("solver.property_sampling = {v}: must be 1 (exact) or 2 (midpoint)")),
                };
                Ok(())
            },
        ),
    )
    .enumeration = Some(&PROPERTY_SAMPLING);
    t.real(
        "rotor.precone",
        "rad",
        "precone of the blade axis (scales the centrifugal tension by cos^2; BModes ignores it)",
        |p| p.precone,
        |p, v| p.precone = v,
    );
    t.real(
        "blade.tip_mass",
        "kg",
        "tip mass at the blade tip (a blade file's is used when this stays 0)",
        |p| p.tip.mass,
        |p, v| p.tip.mass = v,
    );
    t.real("blade.tip_mass_offset", "m", "chordwise offset of the tip mass's centre of mass from the blade axis (the blade file's sign)", |p| p.tip.cm_offset, |p, v| p.tip.cm_offset = v);
    t.real(
        "blade.tip_inertia_lag",
        "kg.m2",
        "tip mass's moment of inertia for lag rotation",
        |p| p.tip.ixx_lag,
        |p, v| p.tip.ixx_lag = v,
    );
    t.real(
        "blade.tip_inertia_flap",
        "kg.m2",
        "tip mass's moment of inertia for flap rotation",
        |p| p.tip.iyy_flap,
        |p, v| p.tip.iyy_flap = v,
    );
    t.real(
        "blade.tip_inertia_torsion",
        "kg.m2",
        "tip mass's moment of inertia for torsion",
        |p| p.tip.izz_torsion,
        |p, v| p.tip.izz_torsion = v,
    );
    t.own_output("tip.v", "m", "tip lag (edgewise) deflection, positive in the direction of rotation (0 for the paper's blade, which has no lag field)", |o| o.tip_v);
    t.own_output("tip.v_dot", "m/s", "tip lag velocity", |o| o.tip_v_dot);
    t.own_output("root.inplane_shear", "N", "root in-plane shear, positive in the direction of rotation: in-plane inertial and centrifugal forces summed (no in-plane aerodynamic load in hover)", |o| o.root_inplane_shear);
    t.own_output("root.lag_moment", "N.m", "root lag (edgewise) bending moment by force summation, the centrifugal force at the deflected centre of mass included", |o| o.root_lag_moment);
    t.array3("freq.lag", "Hz", "lag-governed natural frequency of the finite-element model at rotor.omega (NaN for the paper's blade, which has no lag field, or if not among the solved modes)", |m, i| m.kind_frequencies(crate::structure::fem::ModeKind::Lag)[i]);
}
/// The table, built once on first use and kept as a leaked box, so that the library's
/// unload hook can give it back ([`table_allocation`]; a Rust static is never dropped, and a
/// host that loads and unloads the library a thousand times must not keep a thousand
/// tables).
static TABLE: OnceLock<&'static [Variable]> = OnceLock::new();

/// The table, built once.
#[inline]
pub fn variables() -> &'static [Variable] {
    TABLE.get_or_init(|| {
        let mut t = Table { rows: build() };
        states(&mut t);
        blade_variables(&mut t);
        flight::variables(&mut t);
        rotor::variables(&mut t);
        trim::variables(&mut t);
        init::variables(&mut t);
        solver::variables(&mut t);
        Box::leak(t.rows.into_boxed_slice())
    })
}

/// The table's allocation, if it was built: for the library's unload hook only (which frees
/// it when no code of the library can run any more).
pub fn table_allocation() -> Option<*mut [Variable]> {
    TABLE
        .get()
        .map(|t| *t as *const [Variable] as *mut [Variable])
}

/// Look a variable up by value reference.
#[inline]
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    let t = variables();
    // Value references are the 1-based row numbers.
    t.get((vr as usize).wrapping_sub(1)).filter(|v| v.vr == vr)
}

/// Look a variable up by name.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    variables().iter().find(|v| v.name == name)
}

/// Every unit the table uses, with its SI base-unit exponents (kg, m, s, rad) for
/// `UnitDefinitions`.
pub fn unit_exponents(unit: &str) -> Option<[i32; 4]> {
    Some(match unit {
        "m" => [0, 1, 0, 0],
        // A length per length: dimensionless.
        "m/m" => [0, 0, 0, 0],
        "m/s" => [0, 1, -1, 0],
        "rad" => [0, 0, 0, 1],
        "rad/s" => [0, 0, -1, 1],
        "rad/m" => [0, -1, 0, 1],
        "1/rad" => [0, 0, 0, -1],
        "N" => [1, 1, -2, 0],
        "N.m" => [1, 2, -2, 0],
        "N.m2" => [1, 3, -2, 0],
        "Pa" => [1, -1, -2, 0],
        "kg/m" => [1, -1, 0, 0],
        "kg/m3" => [1, -3, 0, 0],
        "kg.m" => [1, 1, 0, 0],
        "kg" => [1, 0, 0, 0],
        "kg.m2" => [1, 2, 0, 0],
        "m2" => [0, 2, 0, 0],
        "m4" => [0, 4, 0, 0],
        "Hz" | "1/s" => [0, 0, -1, 0],
        "1/s2" => [0, 0, -2, 0],
        "1" => [0, 0, 0, 0],
        "m/s2" => [0, 1, -2, 0],
        "rad/s2" => [0, 0, -2, 1],
        "N.m/rad" => [1, 2, -2, -1],
        "N.m.s/rad" => [1, 2, -1, -1],
        "W" => [1, 2, -3, 0],
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    /// fmi2SetReal re-derives a tunable parameter through Model::set_omega only.
    #[test]
    fn rotor_omega_is_the_only_tunable_real_parameter() {
        let tunable: Vec<&str> = variables()
            .iter()
            .filter(|v| {
                v.causality == Causality::Parameter
                    && v.variability == Variability::Tunable
                    && matches!(v.access, Access::Real(..))
            })
            .map(|v| v.name.as_str())
            .collect();
        assert_eq!(tunable, ["rotor.omega"]);
    }

    #[test]
    fn names_and_references_are_unique_and_units_declared() {
        let t = variables();
        let names: HashSet<_> = t.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names.len(), t.len());
        for (i, v) in t.iter().enumerate() {
            assert_eq!(v.vr as usize, i + 1);
            assert!(
                v.unit.is_empty() || unit_exponents(v.unit).is_some(),
                "{}",
                v.unit
            );
            assert!(by_vr(v.vr).is_some_and(|w| w.name == v.name));
        }
        assert!(by_vr(0).is_none() && by_vr(u32::MAX).is_none());
    }

    /// Every parameter setter writes what its getter reads (a cross-wired row would fail).
    #[test]
    fn parameter_accessors_round_trip() {
        for v in variables() {
            let mut p = Parameters::default();
            match v.access {
                Access::Real(get, set) => {
                    set(&mut p, 1234.5);
                    assert_eq!(get(&p), 1234.5, "{}", v.name);
                    // and no other Real parameter moved
                    for w in variables() {
                        if let (Access::Real(other, _), true) = (w.access, w.vr != v.vr) {
                            assert_eq!(
                                other(&p).to_bits(),
                                other(&Parameters::default()).to_bits(),
                                "{} also writes {}",
                                v.name,
                                w.name
                            );
                        }
                    }
                }
                Access::Integer(get, set) => {
                    set(&mut p, 2).unwrap();
                    assert_eq!(get(&p), 2, "{}", v.name);
                }
                Access::String(get, set) => {
                    set(&mut p, "xyz");
                    assert_eq!(get(&p), "xyz");
                }
                Access::Boolean(get, set) => {
                    set(&mut p, true);
                    assert!(get(&p));
                }
                _ => {}
            }
        }
    }
}
