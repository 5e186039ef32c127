//! Our CSV of cross-sections by station (users' documentation in
//! `docs/blade-files.md`): the composite section's chord, airfoil, shell thickness and layup
//! may vary along the span, and each station is analysed as the uniform blade's section is
//! ([`SectionInputs::analyse`], with the airfoil source), the rest of the section inputs —
//! ply and core materials, densities, `core.rohacell_to`, `section.torsion` — from the FMU
//! parameters.
//!
//! ```text
//! span_fraction, chord, airfoil,   shell_thickness, layup
//! -,             m,     -,         m,               -
//! 0.0,           0.30,  NACA23012, 0.0025,          [45/-45/0]s
//! 1.0,           0.24,  NACA23012, 0.0015,          [45/-45]s
//! ```
//!
//! The header names the five columns, in any order, each once; a units row follows (`-` or
//! `1` for the dimensionless columns, `m` or `mm` for the lengths). Comments (`#`) and blank
//! lines as in our blade CSV ([`super::csv`]).
//!
//! From each station's [`SectionProperties`] to a [`BeamSection`] (ours):
//! - `mass` = ρA (Eq. 15), `flap_stiffness` = D_b (Eq. 10), `torsion_stiffness` = D_t (Eq. 13
//!   or the FE torsion of `section.torsion = fe`);
//! - `lag_stiffness`: the chordwise bending stiffness of the same geometry
//!   ([`SectionInputs::chordwise_stiffness`]);
//! - the mass moments of inertia from the polar inertia's two parts, about the reference axis
//!   (the coupled beam's torsional inertia is `flap_inertia + lag_inertia` and nothing else,
//!   `docs/structure-formulation.md`): `flap_inertia` = ∫ρ(y − y_cg)² dA = (I_p − ΔI)/2 (the
//!   CG offset is chordwise, so it adds nothing) and `lag_inertia` = ∫ρ(x − x_sc)² dA =
//!   (I_p + ΔI)/2 + ρA e², with I_p = `polar_inertia()` (about the CG) and ΔI =
//!   `inertia_difference()` = ρA(κ_m2² − κ_m1²). The torsional inertia is then the uniform
//!   beam's I_cg + m e²; the propeller moment Ω²(I_e − I_f) gains the Ω² m e² the paper's
//!   Eq. 19 (ΔI only) leaves out — the one difference of the two paths on a uniform table;
//! - the reference axis is each station's shear centre: `sc_offset` = 0 and `cg_offset` = e
//!   = x_cg − x_sc, positive aft, the sign of `section.offset` and of
//!   `docs/structure-formulation.md`; `tc_offset` = 0 and no axial stiffness (the paper's beam
//!   is inextensible with its tension on the elastic axis; the table keeps that);
//! - no twist (the section analysis has none; the principal axes' ~1° is left out as in D_b).

use super::csv::{cells, row_width};
use super::error::BladeFileError;
use super::table::{BeamSection, BladeTable, Field, Station};
use super::text::{Cells, Ctx, Tok, lines, real};
use super::{BladeFile, Format};
use crate::section::{SectionInputs, SectionProperties, SectionSource};

/// Most stations of a sections table, under every `solver.property_sampling` (ours, from
/// the cost: each station is a full section analysis, about 60 ms with `section.torsion = fe`
/// on the reference 2-core machine, so 64 stations keep a table's analysis near 4 s, well
/// within the 10 s any one call may take, and within it with the other core busy). Counted,
/// with the mesh's size, before any station is analysed.
pub const MAX_STATIONS: usize = 64;

/// A check of the stations' span fractions made before any station is analysed (the mesh
/// they make: [`crate::blade::load_with_sections_via`]); its error is reported at the
/// first station's line.
pub type StationCheck<'a> = &'a dyn Fn(&[f64]) -> Result<(), String>;

/// The columns of a sections table.
const COLUMNS: [&str; 5] = [
    "span_fraction",
    "chord",
    "airfoil",
    "shell_thickness",
    "layup",
];

/// The header marks a sections table (rather than our beam-property CSV).
pub(crate) fn is_sections_header(line: &str) -> bool {
    let names: Vec<&str> = line.split(',').map(str::trim).collect();
    names.contains(&"span_fraction") && names.contains(&"chord")
}

/// One station read: its cells.
struct Row<'a> {
    cells: Vec<Tok<'a>>,
}

/// The beam section of one station's analysis (module documentation): the analysis' own
/// section with its reference axis moved from the centre of mass to the shear centre
/// ([`BeamSection::with_reference_at_shear_centre`]) and the chordwise stiffness added.
pub fn beam_section(p: &SectionProperties, lag_stiffness: f64) -> BeamSection {
    BeamSection {
        lag_stiffness,
        ..p.beam.with_reference_at_shear_centre()
    }
}

/// Analyses one station: `base` with the station's chord, airfoil, thickness and layup, the
/// airfoil source.
///
/// # Errors
/// The section analysis' error (naming the variable).
pub fn analyse_station(
    base: &SectionInputs,
    chord: f64,
    airfoil: &str,
    shell_thickness: f64,
    layup: &str,
) -> Result<BeamSection, crate::section::SectionError> {
    let mut s = base.clone();
    s.source = SectionSource::Airfoil;
    s.chord = chord;
    s.airfoil = airfoil.to_string();
    s.shell_thickness = shell_thickness;
    s.layup = layup.to_string();
    let p = s.analyse()?;
    let lag = s.chordwise_stiffness()?;
    Ok(beam_section(&p, lag.ei))
}

pub(crate) fn parse(
    ctx: &Ctx,
    text: &str,
    base: Option<&SectionInputs>,
    check: StationCheck,
) -> Result<BladeFile, BladeFileError> {
    let ls = lines(text);
    let mut data = ls.iter().enumerate().filter(|(_, l)| {
        let t = l.trim();
        !t.is_empty() && !t.starts_with('#')
    });
    let Some((h, head_line)) = data.next() else {
        return Err(ctx.err(1, 1, "no header row"));
    };
    let Some(base) = base else {
        return Err(ctx.err(
            h + 1,
            1,
            "a sections table (span_fraction, chord, airfoil, shell_thickness, layup) is \
             analysed with the section inputs: read it through blade.properties \
             (blade::load_with_sections)",
        ));
    };
    let head = cells(h + 1, head_line);
    // index[k]: the position in the row of COLUMNS[k].
    let mut index = [usize::MAX; 5];
    for (j, t) in head.iter().enumerate() {
        let Some(k) = COLUMNS.iter().position(|c| *c == t.text) else {
            return Err(ctx.at(
                t,
                format!(
                    "unknown column '{}' of a sections table (known: {})",
                    t.text,
                    COLUMNS.join(", ")
                ),
            ));
        };
        if index[k] != usize::MAX {
            return Err(ctx.at(t, format!("column '{}' appears twice", t.text)));
        }
        index[k] = j;
    }
    if let Some(k) = index.iter().position(|&j| j == usize::MAX) {
        return Err(ctx.err(h + 1, 1, format!("missing column '{}'", COLUMNS[k])));
    }
    let Some((u, unit_line)) = data.next() else {
        return Err(ctx.err(ls.len(), 1, "the units row after the header is missing"));
    };
    let units = cells(u + 1, unit_line);
    let mut scale = [1.0; 5];
    for (k, name) in COLUMNS.iter().enumerate() {
        let Some(t) = units.get(index[k]) else {
            return Err(ctx.err(
                u + 1,
                unit_line.chars().count() + 1,
                format!("units row: no unit for column '{name}'"),
            ));
        };
        let length = matches!(k, 1 | 3);
        scale[k] = match (length, t.text) {
            (false, "-" | "1") => 1.0,
            (true, "m") => 1.0,
            (true, "mm") => 1e-3,
            _ => {
                let want = if length { "m or mm" } else { "-" };
                return Err(ctx.at(
                    t,
                    format!("column '{name}': unit '{}' is not {want}", t.text),
                ));
            }
        };
    }
    if let Some(t) = units.get(head.len()) {
        return Err(ctx.at(t, format!("units row: '{}' has no column", t.text)));
    }
    let mut rows = Vec::new();
    for (i, line) in data {
        let row = cells(i + 1, line);
        row_width(ctx, i + 1, line, &row, head.len(), |k| head[k].text)?;
        rows.push(Row { cells: row });
    }
    // Every size check before the first analysis: the station count, then (from the span
    // fractions alone) the caller's mesh check.
    if let Some(r) = rows.get(MAX_STATIONS) {
        return Err(ctx.err(
            r.cells[0].line,
            1,
            format!(
                "{} stations: a sections table may have at most {MAX_STATIONS} (each is a \
                 section analysis, ~60 ms with section.torsion = fe; refused before any is \
                 analysed)",
                rows.len()
            ),
        ));
    }
    let spans = rows
        .iter()
        .map(|r| real(ctx, &r.cells[index[0]], "span_fraction"))
        .collect::<Result<Vec<f64>, _>>()?;
    if let (Err(m), Some(r)) = (check(&spans), rows.first()) {
        return Err(ctx.err(r.cells[0].line, 1, m));
    }
    let mut stations = Vec::with_capacity(rows.len());
    let mut cellmap = Cells {
        rows: Vec::new(),
        fallback: (u + 1, 1),
    };
    for (n, r) in rows.iter().enumerate() {
        let cell = |k: usize| &r.cells[index[k]];
        let span = real(ctx, cell(0), "span_fraction")?;
        let chord = real(ctx, cell(1), "chord")? * scale[1];
        let thickness = real(ctx, cell(3), "shell_thickness")? * scale[3];
        let (airfoil, layup) = (cell(2), cell(4));
        for (t, name) in [(airfoil, "airfoil"), (layup, "layup")] {
            if t.text.is_empty() {
                return Err(ctx.at(t, format!("{name} is empty")));
            }
        }
        let section =
            analyse_station(base, chord, airfoil.text, thickness, layup.text).map_err(|e| {
                // Point at the cell the section analysis names.
                let m = &e.0;
                let k = if m.starts_with("blade.chord") {
                    1
                } else if m.starts_with("blade.airfoil") {
                    2
                } else if m.starts_with("shell.thickness") {
                    3
                } else if m.contains("layup") || m.contains("ply") {
                    4
                } else {
                    0
                };
                ctx.at(
                    cell(k),
                    format!("station {} (span_fraction = {span}): {m}", n + 1),
                )
            })?;
        let row_start = (r.cells[0].line, 1);
        let mut pos = [row_start; 13];
        let k_span = Field::ALL
            .iter()
            .position(|f| *f == Field::SpanFraction)
            .unwrap_or(0);
        pos[k_span] = (cell(0).line, cell(0).column);
        stations.push(Station {
            span_fraction: span,
            section,
        });
        cellmap.rows.push(pos);
    }
    let table = BladeTable::new(stations, true, true, false)
        .map_err(|e| cellmap.error(ctx, e, " (computed by the section analysis)"))?;
    Ok(BladeFile {
        format: Format::Sections,
        table,
        main: None,
    })
}
