//! The spanwise table of beam cross-sections ([`BeamSection`], the one section type of
//! `crate::structure::section_properties`), validated once, sampled by linear interpolation.
//!
//! Conventions (ours; every reader maps its format onto them; the section's own in
//! [`crate::structure::section_properties`]):
//! - stations are span fractions of the flexible length, 0 at the root, 1 at the tip;
//! - SI units, angles in radians;
//! - the three chordwise offsets (`cg_offset`, `sc_offset`, `tc_offset`) are measured from the
//!   file's reference axis (BModes: the blade reference axis; ElastoDyn: the pitch axis),
//!   **positive towards the trailing edge (aft)**, the sign of `section.offset` in INTERFACE.md.
//!   BModes' `cg_offst`/`sc_offst`/`tc_offst` and ElastoDyn's `EdgcgOf`/`EdgEAOf` (along the
//!   blade y_b axis, which ElastoDyn points at the trailing edge) are already in that sign;
//! - twists keep the files' sign (BModes `str_tw`, ElastoDyn `StrcTwst`: positive towards
//!   feather, +13.3° at the root of the NREL 5 MW blade in both files).

use super::error::TableError;
use crate::numeric::short::Short;
pub use crate::structure::section_properties::BeamSection;

/// A section at a span fraction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Station {
    pub span_fraction: f64,
    pub section: BeamSection,
}

/// One column of the table: the station coordinate or one field of [`BeamSection`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Field {
    SpanFraction,
    Mass,
    FlapInertia,
    LagInertia,
    FlapStiffness,
    LagStiffness,
    TorsionStiffness,
    AxialStiffness,
    StructuralTwist,
    InertiaTwist,
    CgOffset,
    ScOffset,
    TcOffset,
}

impl Field {
    /// Every field, in the order of [`BeamSection`] (after the span fraction).
    pub const ALL: [Field; 13] = [
        Field::SpanFraction,
        Field::Mass,
        Field::FlapInertia,
        Field::LagInertia,
        Field::FlapStiffness,
        Field::LagStiffness,
        Field::TorsionStiffness,
        Field::AxialStiffness,
        Field::StructuralTwist,
        Field::InertiaTwist,
        Field::CgOffset,
        Field::ScOffset,
        Field::TcOffset,
    ];

    /// The name used in our CSV header, in [`Columns`] and in error messages.
    pub fn name(self) -> &'static str {
        match self {
            Field::SpanFraction => "span_fraction",
            Field::Mass => "mass",
            Field::FlapInertia => "flap_inertia",
            Field::LagInertia => "lag_inertia",
            Field::FlapStiffness => "flap_stiffness",
            Field::LagStiffness => "lag_stiffness",
            Field::TorsionStiffness => "torsion_stiffness",
            Field::AxialStiffness => "axial_stiffness",
            Field::StructuralTwist => "structural_twist",
            Field::InertiaTwist => "inertia_twist",
            Field::CgOffset => "cg_offset",
            Field::ScOffset => "sc_offset",
            Field::TcOffset => "tc_offset",
        }
    }

    pub fn get(self, s: &Station) -> f64 {
        let c = &s.section;
        match self {
            Field::SpanFraction => s.span_fraction,
            Field::Mass => c.mass,
            Field::FlapInertia => c.flap_inertia,
            Field::LagInertia => c.lag_inertia,
            Field::FlapStiffness => c.flap_stiffness,
            Field::LagStiffness => c.lag_stiffness,
            Field::TorsionStiffness => c.torsion_stiffness,
            Field::AxialStiffness => c.axial_stiffness,
            Field::StructuralTwist => c.structural_twist,
            Field::InertiaTwist => c.inertia_twist,
            Field::CgOffset => c.cg_offset,
            Field::ScOffset => c.sc_offset,
            Field::TcOffset => c.tc_offset,
        }
    }

    pub fn set(self, s: &mut Station, v: f64) {
        let c = &mut s.section;
        let slot = match self {
            Field::SpanFraction => &mut s.span_fraction,
            Field::Mass => &mut c.mass,
            Field::FlapInertia => &mut c.flap_inertia,
            Field::LagInertia => &mut c.lag_inertia,
            Field::FlapStiffness => &mut c.flap_stiffness,
            Field::LagStiffness => &mut c.lag_stiffness,
            Field::TorsionStiffness => &mut c.torsion_stiffness,
            Field::AxialStiffness => &mut c.axial_stiffness,
            Field::StructuralTwist => &mut c.structural_twist,
            Field::InertiaTwist => &mut c.inertia_twist,
            Field::CgOffset => &mut c.cg_offset,
            Field::ScOffset => &mut c.sc_offset,
            Field::TcOffset => &mut c.tc_offset,
        };
        *slot = v;
    }
}

/// How far the first and last stations may lie from 0 and 1 (they are then set to exactly 0
/// and 1): files print them as `0.0` and `1.0`; this only absorbs a decimal conversion.
pub const END_TOLERANCE: f64 = 1e-9;

/// The smallest spacing of two stations, as a span fraction.
pub const MIN_STATION_SPACING: f64 = 1e-6;

/// The physically meaningful range of a field, `(lowest, highest)` of its magnitude (0 and
/// negative values keep their own rules in [`BladeTable::new`]): generous bounds around
/// every blade there is, so that a mistyped exponent (`1e300` for `1e3`) is refused at its
/// cell instead of overflowing the finite elements into a failed eigen solve.
/// - mass per length, kg/m: 1e-6 to 1e6. The NREL 5 MW blade's root, 679 kg/m
///   (`tests/data/blades/nrel5mw_elastodyn`, Jonkman et al., NREL/TP-500-38060, 2009),
///   is among the heaviest sections of any blade; a model rotor's is grams per metre;
/// - bending and torsion stiffness, N m², and axial stiffness, N: 1e-6 to 1e20. That root's
///   flap stiffness is 1.8e10 N m², a steel tower's base about 5e11 N m²; files mark a
///   direction they hold rigid by a stiffness far above the real one (the pyBModes NREL 5 MW
///   blade: axial 1e6 times the flap stiffness, 1.8e16 N), which the bound leaves room for;
/// - mass moments of inertia per length, kg m: at most 1e6 (0 allowed);
/// - chordwise offsets, m: at most 1e3 in magnitude (no section is a kilometre wide);
/// - twists, rad: at most π in magnitude (±180°).
pub fn range(field: Field) -> (f64, f64) {
    match field {
        Field::Mass => (1e-6, 1e6),
        Field::FlapStiffness
        | Field::LagStiffness
        | Field::TorsionStiffness
        | Field::AxialStiffness => (1e-6, 1e20),
        Field::FlapInertia | Field::LagInertia => (0.0, 1e6),
        Field::CgOffset | Field::ScOffset | Field::TcOffset => (0.0, 1e3),
        Field::StructuralTwist | Field::InertiaTwist => (0.0, std::f64::consts::PI),
        Field::SpanFraction => (0.0, f64::INFINITY),
    }
}

/// A validated blade table: ≥ 2 stations, the first at 0, the last at 1, strictly increasing,
/// every value finite, mass and flap/lag stiffness > 0, torsion (axial) stiffness > 0 when
/// `has_torsion` (`has_axial`) and 0 otherwise, inertias ≥ 0.
#[derive(Debug, Clone, PartialEq)]
pub struct BladeTable {
    stations: Vec<Station>,
    /// The file gives a torsion stiffness (BModes, old ElastoDyn, CSV with the column).
    pub has_torsion: bool,
    /// The file gives the flap and lag mass moments of inertia.
    pub has_inertias: bool,
    /// The file gives an axial stiffness.
    pub has_axial: bool,
}

/// The table as arrays (the C API's "table as arrays"): required columns as slices, optional
/// groups as `None` (then 0 and the matching `has_*` flag false).
#[derive(Debug, Clone, Copy, Default)]
pub struct Columns<'a> {
    pub span_fraction: &'a [f64],
    pub mass: &'a [f64],
    pub flap_stiffness: &'a [f64],
    pub lag_stiffness: &'a [f64],
    pub flap_inertia: Option<&'a [f64]>,
    pub lag_inertia: Option<&'a [f64]>,
    pub torsion_stiffness: Option<&'a [f64]>,
    pub axial_stiffness: Option<&'a [f64]>,
    pub structural_twist: Option<&'a [f64]>,
    pub inertia_twist: Option<&'a [f64]>,
    pub cg_offset: Option<&'a [f64]>,
    pub sc_offset: Option<&'a [f64]>,
    pub tc_offset: Option<&'a [f64]>,
}

impl<'a> Columns<'a> {
    fn column(&self, f: Field) -> Option<&'a [f64]> {
        match f {
            Field::SpanFraction => Some(self.span_fraction),
            Field::Mass => Some(self.mass),
            Field::FlapStiffness => Some(self.flap_stiffness),
            Field::LagStiffness => Some(self.lag_stiffness),
            Field::FlapInertia => self.flap_inertia,
            Field::LagInertia => self.lag_inertia,
            Field::TorsionStiffness => self.torsion_stiffness,
            Field::AxialStiffness => self.axial_stiffness,
            Field::StructuralTwist => self.structural_twist,
            Field::InertiaTwist => self.inertia_twist,
            Field::CgOffset => self.cg_offset,
            Field::ScOffset => self.sc_offset,
            Field::TcOffset => self.tc_offset,
        }
    }
}

fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + (b - a) * t
}

impl BladeTable {
    /// Validates `stations` (see the type's invariants). The error names the station index and
    /// the field; the file readers turn it into file, line and column.
    pub fn new(
        mut stations: Vec<Station>,
        has_torsion: bool,
        has_inertias: bool,
        has_axial: bool,
    ) -> Result<Self, TableError> {
        let err = |index: usize, field: Field, value: f64, message: String| TableError {
            index,
            field,
            value,
            message,
        };
        let n = stations.len();
        if n < 2 {
            return Err(err(
                n,
                Field::SpanFraction,
                n as f64,
                format!("a blade table needs at least 2 stations, got {n}"),
            ));
        }
        for (i, s) in stations.iter().enumerate() {
            for f in Field::ALL {
                let v = f.get(s);
                if !v.is_finite() {
                    return Err(err(i, f, v, format!("{} = {v} is not finite", f.name())));
                }
                let positive = match f {
                    Field::Mass | Field::FlapStiffness | Field::LagStiffness => Some(true),
                    Field::TorsionStiffness => Some(has_torsion),
                    Field::AxialStiffness => Some(has_axial),
                    _ => None,
                };
                let bad = match positive {
                    Some(true) => v <= 0.0,
                    Some(false) => v != 0.0,
                    None => matches!(f, Field::FlapInertia | Field::LagInertia) && v < 0.0,
                };
                if bad {
                    let rule = match positive {
                        Some(true) => "must be > 0",
                        Some(false) => "must be 0 when the table has no such column",
                        None => "must be >= 0",
                    };
                    return Err(err(i, f, v, format!("{} = {} {rule}", f.name(), Short(v))));
                }
                let (low, high) = range(f);
                if v != 0.0 && !(low..=high).contains(&v.abs()) {
                    let unit = match f {
                        Field::Mass => " kg/m",
                        Field::FlapStiffness | Field::LagStiffness | Field::TorsionStiffness => {
                            " N m^2"
                        }
                        Field::AxialStiffness => " N",
                        Field::FlapInertia | Field::LagInertia => " kg m",
                        Field::CgOffset | Field::ScOffset | Field::TcOffset => " m",
                        Field::StructuralTwist | Field::InertiaTwist => " rad",
                        Field::SpanFraction => "",
                    };
                    let bound = if low > 0.0 {
                        format!("between {} and {}{unit}", Short(low), Short(high))
                    } else {
                        format!("at most {}{unit} in magnitude", Short(high))
                    };
                    return Err(err(
                        i,
                        f,
                        v,
                        format!(
                            "{} = {}{unit} is outside the physically meaningful range: it must \
                             be {bound}",
                            f.name(),
                            Short(v)
                        ),
                    ));
                }
            }
        }
        let first = stations[0].span_fraction;
        if first.abs() > END_TOLERANCE {
            return Err(err(
                0,
                Field::SpanFraction,
                first,
                format!("the first station must be at span fraction 0, got {first}"),
            ));
        }
        let last = stations[n - 1].span_fraction;
        if (last - 1.0).abs() > END_TOLERANCE {
            return Err(err(
                n - 1,
                Field::SpanFraction,
                last,
                format!("the last station must be at span fraction 1, got {last}"),
            ));
        }
        stations[0].span_fraction = 0.0;
        stations[n - 1].span_fraction = 1.0;
        for i in 1..n {
            let (a, b) = (stations[i - 1].span_fraction, stations[i].span_fraction);
            if b <= a {
                return Err(err(
                    i,
                    Field::SpanFraction,
                    b,
                    format!("span fractions must increase strictly: {b} follows {a} (station {i})"),
                ));
            }
            // Every station is a node of the exact mesh: closer stations would make an
            // element of a length the stiffness cannot resolve (a step in a property is two
            // stations 1e-6 apart, ~0.1 mm on a 60 m blade).
            if b - a < MIN_STATION_SPACING {
                return Err(err(
                    i,
                    Field::SpanFraction,
                    b,
                    format!(
                        "stations {a} and {b} are closer than {MIN_STATION_SPACING} of the span \
                         (station {i}): merge them or move them apart"
                    ),
                ));
            }
        }
        if has_torsion && !has_inertias {
            return Err(err(
                0,
                Field::FlapInertia,
                0.0,
                "a torsion stiffness needs the flap and lag mass moments of inertia \
                 (flap_inertia, lag_inertia): without them the twist has no inertia"
                    .to_string(),
            ));
        }
        Ok(BladeTable {
            stations,
            has_torsion,
            has_inertias,
            has_axial,
        })
    }

    /// The table from arrays of equal length. Errors name the array and the index
    /// (`TableError::index`, 0-based).
    pub fn from_columns(c: &Columns) -> Result<Self, TableError> {
        let n = c.span_fraction.len();
        let mut stations = vec![
            Station {
                span_fraction: 0.0,
                section: BeamSection::default(),
            };
            n
        ];
        for f in Field::ALL {
            if let Some(col) = c.column(f) {
                if col.len() != n {
                    return Err(TableError {
                        index: col.len().min(n),
                        field: f,
                        value: col.len() as f64,
                        message: format!(
                            "{} has {} values but span_fraction has {n}",
                            f.name(),
                            col.len()
                        ),
                    });
                }
                for (s, &v) in stations.iter_mut().zip(col) {
                    f.set(s, v);
                }
            }
        }
        BladeTable::new(
            stations,
            c.torsion_stiffness.is_some(),
            c.flap_inertia.is_some() || c.lag_inertia.is_some(),
            c.axial_stiffness.is_some(),
        )
    }

    /// A uniform coupled blade for the crate's tests: flap, lag and torsion with the centre
    /// of mass 1 cm off the elastic axis (lag/flap stiffness ratio 10).
    #[cfg(test)]
    pub(crate) fn coupled_test_blade() -> Self {
        let sec = BeamSection {
            mass: 2.5,
            flap_inertia: 0.002,
            lag_inertia: 0.008,
            flap_stiffness: 2200.0,
            lag_stiffness: 22000.0,
            torsion_stiffness: 5000.0,
            axial_stiffness: 1e8,
            cg_offset: 0.01,
            ..BeamSection::default()
        };
        Self::uniform(sec, true, true, true).expect("a valid section")
    }

    /// A uniform blade: `section` at the root and at the tip (the flags as in [`Self::new`]).
    pub fn uniform(
        section: BeamSection,
        has_torsion: bool,
        has_inertias: bool,
        has_axial: bool,
    ) -> Result<Self, TableError> {
        let at = |span_fraction| Station {
            span_fraction,
            section,
        };
        BladeTable::new(vec![at(0.0), at(1.0)], has_torsion, has_inertias, has_axial)
    }

    pub fn stations(&self) -> &[Station] {
        &self.stations
    }

    /// Every field scaled by `factor` (the readers' multipliers and adjustment factors).
    pub(crate) fn scale(stations: &mut [Station], field: Field, factor: f64) {
        for s in stations {
            let v = field.get(s) * factor;
            field.set(s, v);
        }
    }

    /// The section at span fraction `s`, every field interpolated linearly between the two
    /// stations around it; `s` outside [0, 1] (or NaN) is taken at the nearer end (NaN: root).
    pub fn sample(&self, s: f64) -> BeamSection {
        let mut out = Station {
            span_fraction: s,
            section: BeamSection::default(),
        };
        for f in Field::ALL.into_iter().skip(1) {
            let v = self.interpolate(s, |st| f.get(st));
            f.set(&mut out, v);
        }
        out.section
    }

    /// Any quantity of the stations (`value`, e.g. a ratio of two fields) interpolated
    /// linearly at span fraction `s`, taken at the nearer end outside [0, 1] (NaN: root).
    pub fn interpolate(&self, s: f64, value: impl Fn(&Station) -> f64) -> f64 {
        let st = &self.stations;
        if s.is_nan() || s <= 0.0 {
            return value(&st[0]);
        }
        if s >= 1.0 {
            return value(&st[st.len() - 1]);
        }
        // First station strictly above s: 1 ≤ k ≤ n − 1 since st[0] = 0 < s < 1 = st[n−1].
        let k = st.partition_point(|x| x.span_fraction <= s);
        let (a, b) = (&st[k - 1], &st[k]);
        let t = (s - a.span_fraction) / (b.span_fraction - a.span_fraction);
        lerp(value(a), value(b), t)
    }

    /// The section at the midpoint (a + b)/2 of an element from `a` to `b`: BModes gives each
    /// element the properties at its midpoint (`solver.property_sampling = midpoint`).
    pub fn sample_midpoint(&self, a: f64, b: f64) -> BeamSection {
        self.sample(0.5 * (a + b))
    }
}
