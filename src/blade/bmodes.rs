//! BModes input: the main file (`.bmi`) and the section-property file it names.
//!
//! Layout as BModes v3 reads it (old-NWTC/BModes `src/BModes.f90`: `ReadCom` skips a line,
//! `ReadVar` takes the first token of a line; the CertTest `.bmi` files): header, title,
//! blank, comment; `Echo`, `beam_type`, `rot_rpm`, `rpm_mult`, `radius`, `hub_rad`, `precone`
//! (deg), `bl_thp` (deg), `hub_conn`, `modepr`, `TabDelim`, `mid_node_tw`; blank, comment; the
//! tip-mass block `tip_mass cm_loc cm_axial ixx_tip iyy_tip izz_tip ixy_tip izx_tip iyz_tip`;
//! blank, comment; `id_mat`, the quoted section file name; blank, comment; ten property
//! multipliers; blank, comment; `nselt`, comment, `el_loc` (nselt + 1 values, may span lines).
//! Towers (`beam_type = 2`) and their wire/platform blocks are refused.
//!
//! Section file: title, `n_secs`, blank, column titles, units, then n_secs rows of 13 columns
//! `sec_loc str_tw tw_iner mass_den flp_iner edge_iner flp_stff edge_stff tor_stff axial_stff
//! cg_offst sc_offst tc_offst` (twists in degrees). Unlike Fortran's list-directed read, a
//! short row is an error (it does not run on into the next row) and the row count is checked
//! against `n_secs` both ways.
//!
//! Multipliers (ours to note): each multiplies its property. BModes v1.03's source applies
//! `flp_iner_mult`/`lag_iner_mult` to the radius of gyration and `sc_offst_mult` also to the
//! tension centre; every shipped case uses 1.0, where the readings agree.

use super::error::BladeFileError;
use super::table::{BladeTable, Field, Station};
use super::text::{Cells, Ctx, Cursor, Reader, Tok, blank_station, lines, real, tokens};
use super::{BladeFile, Format};
use crate::numeric::short::Short;
use std::path::{Path, PathBuf};

/// BModes' tip-mass block, SI units, in BModes' tip-section axes (offsets positive aft like
/// the table's).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TipMass {
    /// kg (`tip_mass`).
    pub mass: f64,
    /// m, chordwise offset of its centre of mass from the blade axis (`cm_loc`).
    pub cm_offset: f64,
    /// m, axial offset of its centre of mass (`cm_axial`).
    pub cm_axial: f64,
    /// kg m², about the tip-section x axis: lag (`ixx_tip`).
    pub ixx_lag: f64,
    /// kg m², about y: flap (`iyy_tip`).
    pub iyy_flap: f64,
    /// kg m², about z: torsion (`izz_tip`).
    pub izz_torsion: f64,
    /// kg m², products of inertia (`ixy_tip`, `izx_tip`, `iyz_tip`).
    pub ixy: f64,
    pub izx: f64,
    pub iyz: f64,
}

/// The rest of a `.bmi` main input, SI units and radians.
#[derive(Debug, Clone, PartialEq)]
pub struct BmodesMain {
    pub title: String,
    /// rad/s = rot_rpm · rpm_mult · 2π/60.
    pub rotor_speed: f64,
    /// m, tip radius along the coned blade axis (flexible length = radius − hub_radius).
    pub radius: f64,
    /// m.
    pub hub_radius: f64,
    /// rad (`precone`).
    pub precone: f64,
    /// rad (`bl_thp`).
    pub pitch: f64,
    /// BModes' root condition: always 1, cantilevered (the root clamped in all six degrees of
    /// freedom, the one condition the finite elements have); 2 free-free, 3 axial and
    /// torsion constrained only and 4 pinned-free are refused when read.
    pub hub_conn: u8,
    pub tip: TipMass,
    /// Element boundaries as span fractions (`el_loc`, nselt + 1 values from 0 to 1).
    pub element_boundaries: Vec<f64>,
    /// The section file, resolved against the `.bmi`'s folder.
    pub section_file: PathBuf,
    /// Where the values the model takes over stand in the file: a check the model makes on
    /// one of them later names the file's field and position ([`Origin`]).
    pub origins: Vec<Origin>,
}

/// A value of the main input as the file gives it: its field (`rot_rpm`, `precone`, ...),
/// its text and the 1-based line and column of the token.
#[derive(Debug, Clone, PartialEq)]
pub struct Origin {
    pub field: &'static str,
    pub text: String,
    pub line: usize,
    pub column: usize,
}

impl BmodesMain {
    /// Where `field` stands in the file (None for a field not recorded).
    pub fn origin(&self, field: &str) -> Option<&Origin> {
        self.origins.iter().find(|o| o.field == field)
    }
}

/// The fastest blade tip accepted, m/s: Ω·radius from `rot_rpm`, `rpm_mult` and `radius`.
/// 1000 m/s is about Mach 3 at sea level; helicopter rotor tips run near Mach 0.65 and wind
/// turbine tips near 80–100 m/s, so no rotor blade comes close. Far beyond it the rotation
/// terms swamp the elastic stiffness and the structure model fails without pointing at the
/// file's value.
pub const MAX_TIP_SPEED: f64 = 1000.0;

/// The ten property multipliers, in file order.
pub(crate) struct Multipliers(pub [f64; 10]);

const MULTIPLIED: [(&str, Field, bool); 10] = [
    // (name, field, must be > 0)
    ("sec_mass_mult", Field::Mass, true),
    ("flp_iner_mult", Field::FlapInertia, false),
    ("lag_iner_mult", Field::LagInertia, false),
    ("flp_stff_mult", Field::FlapStiffness, true),
    ("edge_stff_mult", Field::LagStiffness, true),
    ("tor_stff_mult", Field::TorsionStiffness, true),
    ("axial_stff_mult", Field::AxialStiffness, true),
    ("cg_offst_mult", Field::CgOffset, false),
    ("sc_offst_mult", Field::ScOffset, false),
    ("tc_offst_mult", Field::TcOffset, false),
];

impl Multipliers {
    pub const ONE: Multipliers = Multipliers([1.0; 10]);
}

/// The 13 columns of a section file: name, field, degrees.
const COLUMNS: [(&str, Field, bool); 13] = [
    ("sec_loc", Field::SpanFraction, false),
    ("str_tw", Field::StructuralTwist, true),
    ("tw_iner", Field::InertiaTwist, true),
    ("mass_den", Field::Mass, false),
    ("flp_iner", Field::FlapInertia, false),
    ("edge_iner", Field::LagInertia, false),
    ("flp_stff", Field::FlapStiffness, false),
    ("edge_stff", Field::LagStiffness, false),
    ("tor_stff", Field::TorsionStiffness, false),
    ("axial_stff", Field::AxialStiffness, false),
    ("cg_offst", Field::CgOffset, false),
    ("sc_offst", Field::ScOffset, false),
    ("tc_offst", Field::TcOffset, false),
];

fn is_number(t: &Tok) -> bool {
    let ctx = Ctx::new(Path::new(""));
    real(&ctx, t, "").is_ok()
}

/// A section-property file; `mult` applied (`note` added to errors when they are not all 1).
pub(crate) fn parse_sections(
    ctx: &Ctx,
    text: &str,
    mult: &Multipliers,
) -> Result<BladeTable, BladeFileError> {
    let mut cur = Cursor {
        ctx,
        lines: lines(text),
        next: 0,
    };
    cur.skip("the title line")?;
    let (n_secs, n_tok) = cur.int("n_secs")?;
    if n_secs < 2 {
        return Err(ctx.at(
            &n_tok,
            format!("n_secs = {n_secs}: at least 2 sections needed"),
        ));
    }
    cur.skip("the blank line after n_secs")?;
    cur.skip("the column-title line")?;
    cur.skip("the units line")?;
    let mut stations: Vec<Station> = Vec::new();
    let mut cells = Cells {
        rows: Vec::new(),
        fallback: (n_tok.line, n_tok.column),
    };
    let ls = cur.lines.clone();
    let mut i = cur.next;
    let mismatch = |line: usize, found: usize| {
        ctx.err(
            line,
            1,
            format!(
                "n_secs = {n_secs} (line {}) but the table has {found} rows",
                n_tok.line
            ),
        )
    };
    loop {
        while i < ls.len() && ls[i].trim().is_empty() {
            i += 1;
        }
        let line_no = i + 1;
        let toks = if i < ls.len() {
            tokens(line_no, ls[i], true)
        } else {
            Vec::new()
        };
        let numeric = toks.first().is_some_and(is_number);
        if stations.len() as i64 == n_secs {
            if numeric {
                return Err(ctx.err(
                    line_no,
                    1,
                    format!(
                        "n_secs = {n_secs} (line {}) but the table has more rows",
                        n_tok.line
                    ),
                ));
            }
            break;
        }
        if !numeric {
            return Err(mismatch(line_no, stations.len()));
        }
        let mut st = blank_station();
        let mut pos = [(line_no, 1); 13];
        for (k, (name, field, deg)) in COLUMNS.iter().enumerate() {
            let Some(t) = toks.get(k) else {
                let end = ls[i].chars().count() + 1;
                return Err(ctx.err(
                    line_no,
                    end,
                    format!(
                        "short row: {} values, 13 expected ({name} missing)",
                        toks.len()
                    ),
                ));
            };
            let v = real(ctx, t, name)?;
            field.set(&mut st, if *deg { v.to_radians() } else { v });
            let slot = Field::ALL.iter().position(|f| f == field).unwrap_or(0);
            pos[slot] = (t.line, t.column);
        }
        if let Some(t) = toks.get(13).filter(|t| is_number(t)) {
            return Err(ctx.at(
                t,
                format!("extra value '{}': a section row has 13 columns", t.text),
            ));
        }
        stations.push(st);
        cells.rows.push(pos);
        i += 1;
    }
    for (k, (_, field, _)) in MULTIPLIED.iter().enumerate() {
        BladeTable::scale(&mut stations, *field, mult.0[k]);
    }
    let note = if mult.0.iter().any(|&m| m != 1.0) {
        " (after the .bmi's property multipliers)"
    } else {
        ""
    };
    BladeTable::new(stations, true, true, true).map_err(|e| cells.error(ctx, e, note))
}

/// The quoted (or bare) file name on a line and its column.
fn file_name<'a>(ctx: &Ctx, n: usize, l: &'a str) -> Result<(&'a str, usize), BladeFileError> {
    let start = l.len() - l.trim_start().len();
    let col = l[..start].chars().count() + 1;
    let rest = &l[start..];
    let quote = rest.chars().next().filter(|c| *c == '\'' || *c == '"');
    let (name, col) = match quote {
        Some(q) => match rest[1..].find(q) {
            Some(end) => (&rest[1..1 + end], col + 1),
            None => return Err(ctx.err(n, col, "sec_props_file: the quote is not closed")),
        },
        None => (rest.split_whitespace().next().unwrap_or(""), col),
    };
    if name.trim().is_empty() {
        return Err(ctx.err(n, col, "sec_props_file: no file name"));
    }
    Ok((name, col))
}

fn check(ctx: &Ctx, t: &Tok, ok: bool, message: String) -> Result<(), BladeFileError> {
    if ok { Ok(()) } else { Err(ctx.at(t, message)) }
}

/// A `.bmi` main input and the section file it names (read through `read`).
pub(crate) fn parse_main(
    ctx: &Ctx,
    text: &str,
    read: &mut Reader,
) -> Result<BladeFile, BladeFileError> {
    let mut cur = Cursor {
        ctx,
        lines: lines(text),
        next: 0,
    };
    cur.skip("the header line")?;
    let (_, title) = cur.line("the title line")?;
    let title = title.trim().to_string();
    cur.skip("the blank line")?;
    cur.skip("the general-parameters comment line")?;
    cur.first("Echo")?;
    let (beam_type, t) = cur.int("beam_type")?;
    check(
        ctx,
        &t,
        beam_type == 1,
        format!("beam_type = {beam_type}: only blades (1) are read, not towers (2)"),
    )?;
    let mut origins = Vec::new();
    let mut keep = |field: &'static str, t: &Tok| {
        origins.push(Origin {
            field,
            text: t.text.to_string(),
            line: t.line,
            column: t.column,
        })
    };
    let (rpm, rpm_tok) = cur.real("rot_rpm")?;
    keep("rot_rpm", &rpm_tok);
    check(
        ctx,
        &rpm_tok,
        rpm >= 0.0,
        format!("rot_rpm = {} must be >= 0", Short(rpm)),
    )?;
    let (rpm_mult, t) = cur.real("rpm_mult")?;
    check(
        ctx,
        &t,
        rpm_mult >= 0.0,
        format!("rpm_mult = {rpm_mult} must be >= 0"),
    )?;
    let (radius, t) = cur.real("radius")?;
    keep("radius", &t);
    check(
        ctx,
        &t,
        radius > 0.0,
        format!("radius = {radius} must be > 0"),
    )?;
    let tip_speed = rpm * rpm_mult * std::f64::consts::TAU / 60.0 * radius;
    check(
        ctx,
        &rpm_tok,
        tip_speed <= MAX_TIP_SPEED,
        format!(
            "rot_rpm = {} (x rpm_mult = {}) turns the tip (radius = {}) at {} m/s, beyond \
             the {MAX_TIP_SPEED} m/s (about Mach 3) of any rotor blade",
            Short(rpm),
            Short(rpm_mult),
            Short(radius),
            Short(tip_speed)
        ),
    )?;
    let (hub_radius, t) = cur.real("hub_rad")?;
    keep("hub_rad", &t);
    check(
        ctx,
        &t,
        (0.0..radius).contains(&hub_radius),
        format!("hub_rad = {hub_radius} must be >= 0 and below radius = {radius}"),
    )?;
    let (precone, t) = cur.real("precone")?;
    keep("precone", &t);
    // The model's precone range, (−90°, 90°) exclusive: at ±90° the blade lies along the
    // shaft.
    check(
        ctx,
        &t,
        precone.abs() < 90.0,
        format!(
            "precone = {} deg must lie strictly within (-90, 90) deg",
            Short(precone)
        ),
    )?;
    let (pitch, t) = cur.real("bl_thp")?;
    keep("bl_thp", &t);
    let (hub_conn, t) = cur.real("hub_conn")?;
    let other = match hub_conn {
        2.0 => Some(" (2 = free-free)"),
        3.0 => Some(" (3 = axial and torsion constrained only)"),
        4.0 => Some(" (4 = pinned-free)"),
        _ => None,
    };
    check(
        ctx,
        &t,
        hub_conn == 1.0,
        format!(
            "hub_conn = {}{}: only hub_conn = 1 (cantilevered: the root clamped in all six \
             degrees of freedom) is supported; other root conditions would be computed as \
             cantilevered",
            Short(hub_conn),
            other.unwrap_or(" (BModes knows 1 to 4)")
        ),
    )?;
    cur.first("modepr")?;
    cur.first("TabDelim")?;
    cur.first("mid_node_tw")?;
    cur.skip("the blank line")?;
    cur.skip("the tip-mass comment line")?;
    let mut tip = [0.0; 9];
    let names = [
        "tip_mass", "cm_loc", "cm_axial", "ixx_tip", "iyy_tip", "izz_tip", "ixy_tip", "izx_tip",
        "iyz_tip",
    ];
    for (k, name) in names.iter().enumerate() {
        let (v, t) = cur.real(name)?;
        keep(name, &t);
        let nonneg = matches!(k, 0 | 3 | 4 | 5);
        check(
            ctx,
            &t,
            !nonneg || v >= 0.0,
            format!("{name} = {v} must be >= 0"),
        )?;
        tip[k] = v;
    }
    cur.skip("the blank line")?;
    cur.skip("the distributed-property comment line")?;
    let (id_mat, t) = cur.int("id_mat")?;
    check(
        ctx,
        &t,
        id_mat == 1,
        format!("id_mat = {id_mat} must be 1 (isotropic)"),
    )?;
    let (n, l) = cur.line("sec_props_file")?;
    let (name, name_col) = file_name(ctx, n, l)?;
    cur.skip("the blank line")?;
    cur.skip("the property-scaling comment line")?;
    let mut mult = Multipliers::ONE;
    for (k, (mname, _, positive)) in MULTIPLIED.iter().enumerate() {
        let (v, t) = cur.real(mname)?;
        let ok = if *positive {
            v > 0.0
        } else {
            v >= 0.0 || k >= 7
        };
        let rule = if *positive { "> 0" } else { ">= 0" };
        check(ctx, &t, ok, format!("{mname} = {v} must be {rule}"))?;
        mult.0[k] = v;
    }
    cur.skip("the blank line")?;
    cur.skip("the finite-element comment line")?;
    let (nselt, t) = cur.int("nselt")?;
    check(
        ctx,
        &t,
        (1..=100_000).contains(&nselt),
        format!("nselt = {nselt} must be between 1 and 100000"),
    )?;
    cur.skip("the el_loc comment line")?;
    let bounds = element_boundaries(&mut cur, nselt as usize)?;

    let section_file = match Path::new(name) {
        p if p.is_absolute() => p.to_path_buf(),
        p => ctx.path.parent().unwrap_or(Path::new("")).join(p),
    };
    let bytes = read(&section_file).map_err(|e| {
        ctx.err(
            n,
            name_col,
            format!(
                "sec_props_file '{name}' ({}) cannot be read: {e}",
                section_file.display()
            ),
        )
    })?;
    let sctx = Ctx::new(&section_file);
    let stext = super::text::decode(&sctx, &bytes)?;
    let table = parse_sections(&sctx, stext, &mult)?;
    let [
        mass,
        cm_offset,
        cm_axial,
        ixx_lag,
        iyy_flap,
        izz_torsion,
        ixy,
        izx,
        iyz,
    ] = tip;
    Ok(BladeFile {
        format: Format::BmodesMain,
        table,
        main: Some(BmodesMain {
            title,
            rotor_speed: rpm * rpm_mult * std::f64::consts::TAU / 60.0,
            radius,
            hub_radius,
            precone: precone.to_radians(),
            pitch: pitch.to_radians(),
            hub_conn: hub_conn as u8,
            tip: TipMass {
                mass,
                cm_offset,
                cm_axial,
                ixx_lag,
                iyy_flap,
                izz_torsion,
                ixy,
                izx,
                iyz,
            },
            element_boundaries: bounds,
            section_file,
            origins,
        }),
    })
}

/// `el_loc`: nselt + 1 numbers from 0 to 1, strictly increasing, on one or more lines.
fn element_boundaries(cur: &mut Cursor, nselt: usize) -> Result<Vec<f64>, BladeFileError> {
    let ctx = cur.ctx;
    let mut out: Vec<f64> = Vec::with_capacity(nselt + 1);
    while out.len() < nselt + 1 {
        let (n, l) = cur.line(&format!(
            "el_loc ({} of {} values read)",
            out.len(),
            nselt + 1
        ))?;
        for t in tokens(n, l, true) {
            if out.len() == nselt + 1 {
                break;
            }
            let v = real(ctx, &t, "el_loc")?;
            let k = out.len();
            let bad = if k == 0 {
                (v.abs() > super::END_TOLERANCE).then(|| format!("el_loc(1) = {v} must be 0"))
            } else if v <= out[k - 1] {
                Some(format!(
                    "el_loc({}) = {v} must exceed el_loc({k}) = {}",
                    k + 1,
                    out[k - 1]
                ))
            } else if k == nselt && (v - 1.0).abs() > super::END_TOLERANCE {
                Some(format!(
                    "el_loc({}) = {v}, the last boundary, must be 1",
                    k + 1
                ))
            } else {
                None
            };
            if let Some(m) = bad {
                return Err(ctx.at(&t, m));
            }
            out.push(v);
        }
    }
    out[0] = 0.0;
    out[nselt] = 1.0;
    Ok(out)
}
