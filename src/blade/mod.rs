//! Blade property files: BModes main (`.bmi`) and section (`.dat`)
//! files, OpenFAST ElastoDyn blade files (current and older format), a CSV of ours and a CSV
//! of composite sections by station (analysed by `crate::section`, [`sections`]), read
//! into one validated [`BladeTable`] of [`BeamSection`]s. Pure data and parsers: no finite
//! elements, no FMI, no C.
//!
//! Every error names the file, the 1-based line and column of the offending token and the
//! value ([`BladeFileError`], `path:line:column: message`); no input makes a reader panic
//! (fuzzed: `fuzz/fuzz_targets/blade_parse.rs`). Formats and sign conventions:
//! `docs/blade-files.md` and the submodules.

mod bmodes;
mod csv;
mod elastodyn;
mod error;
pub mod sections;
mod table;
mod text;

pub use bmodes::{BmodesMain, MAX_TIP_SPEED, Origin, TipMass};
pub use error::{BladeFileError, TableError};
pub use table::{BeamSection, BladeTable, Columns, END_TOLERANCE, Field, Station};
pub use text::Reader;

use std::path::Path;
use text::{Ctx, lines, tokens};

/// The file formats [`load`] recognises (from the content, not the name).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// BModes main input (`.bmi`), naming its section file.
    BmodesMain,
    /// BModes section-property file alone.
    BmodesSections,
    /// ElastoDyn blade file: `BlFract PitchAxis StrcTwst BMassDen FlpStff EdgStff`.
    ElastoDynBlade,
    /// The older FAST/ElastoDyn blade file with `GJStff EAStff Alpha FlpIner EdgIner ...`.
    ElastoDynBladeOld,
    /// Our CSV (`docs/blade-files.md`).
    Csv,
    /// Our CSV of cross-sections by station (`span_fraction, chord, airfoil, shell_thickness,
    /// layup`), each station analysed by the section analysis ([`sections`]).
    Sections,
    /// A table given as arrays (the C API's `rb_config_set_blade_table`), no file.
    Arrays,
}

/// A blade file read: its format, its table (multipliers and adjustment factors applied) and,
/// for a `.bmi`, the rest of the main input.
#[derive(Debug, Clone, PartialEq)]
pub struct BladeFile {
    pub format: Format,
    pub table: BladeTable,
    pub main: Option<BmodesMain>,
}

/// Larger files are refused (a blade table is a few kB): [`crate::files::MAX_FILE_BYTES`].
pub const MAX_FILE_BYTES: u64 = crate::files::MAX_FILE_BYTES;

/// Reads a regular file of at most [`MAX_FILE_BYTES`], without blocking on a FIFO
/// ([`crate::files::read`], the reader of every file the model opens).
pub fn read_file(path: &Path) -> std::io::Result<Vec<u8>> {
    crate::files::read(path)
}

/// Reads a blade file, detecting its format from the content. A `.bmi`'s section file is
/// resolved relative to the `.bmi`'s folder (or absolute).
pub fn load(path: &Path) -> Result<BladeFile, BladeFileError> {
    let bytes = read_file(path).map_err(|e| BladeFileError {
        path: path.to_path_buf(),
        line: 0,
        column: 0,
        message: format!("cannot read the blade file: {e}"),
    })?;
    parse(path, &bytes, &mut read_file)
}

/// As [`load`], with the section inputs a sections table ([`Format::Sections`]) is analysed
/// with (every other format ignores them).
pub fn load_with_sections(
    path: &Path,
    section: &crate::section::SectionInputs,
) -> Result<BladeFile, BladeFileError> {
    load_with_sections_via(path, section, &mut read_file, &|_| Ok(()))
}

/// As [`load_with_sections`], every file (the blade file, and the section file a `.bmi`
/// names) read through `read`: a caller that records what it read (an FMU state hashes
/// every file the model depends on) sees them all; and a sections table's span fractions
/// first passed to `check` (the mesh they make: refused before any station is analysed, at
/// the first station's line).
pub fn load_with_sections_via(
    path: &Path,
    section: &crate::section::SectionInputs,
    read: &mut Reader,
    check: sections::StationCheck,
) -> Result<BladeFile, BladeFileError> {
    let bytes = read(path).map_err(|e| BladeFileError {
        path: path.to_path_buf(),
        line: 0,
        column: 0,
        message: format!("cannot read the blade file: {e}"),
    })?;
    parse_with_sections_checked(path, &bytes, read, Some(section), check)
}

/// As [`load`] on `bytes` already read from `path`; `read` reads the files it names. A
/// sections table is refused (it needs the section inputs: [`parse_with_sections`]).
pub fn parse(path: &Path, bytes: &[u8], read: &mut Reader) -> Result<BladeFile, BladeFileError> {
    parse_with_sections(path, bytes, read, None)
}

/// As [`parse`], analysing a sections table with `section` (refused when `None`).
pub fn parse_with_sections(
    path: &Path,
    bytes: &[u8],
    read: &mut Reader,
    section: Option<&crate::section::SectionInputs>,
) -> Result<BladeFile, BladeFileError> {
    parse_with_sections_checked(path, bytes, read, section, &|_| Ok(()))
}

/// As [`parse_with_sections`], a sections table's span fractions passed to `check` before
/// any station is analysed ([`load_with_sections_checked`]).
pub fn parse_with_sections_checked(
    path: &Path,
    bytes: &[u8],
    read: &mut Reader,
    section: Option<&crate::section::SectionInputs>,
    check: sections::StationCheck,
) -> Result<BladeFile, BladeFileError> {
    let ctx = Ctx::new(path);
    let text = text::decode(&ctx, bytes)?;
    match detect(text) {
        Some(Format::Sections) => sections::parse(&ctx, text, section, check),
        Some(Format::Csv) => csv::parse(&ctx, text),
        Some(Format::ElastoDynBlade | Format::ElastoDynBladeOld) => elastodyn::parse(&ctx, text),
        Some(Format::BmodesMain) => bmodes::parse_main(&ctx, text, read),
        Some(Format::BmodesSections) => {
            let table = bmodes::parse_sections(&ctx, text, &bmodes::Multipliers::ONE)?;
            Ok(BladeFile {
                format: Format::BmodesSections,
                table,
                main: None,
            })
        }
        // `detect` never answers Arrays (no file has that format).
        None | Some(Format::Arrays) => Err(ctx.err(
            1,
            1,
            "unknown blade file format: expected a BModes main (.bmi) or section file (line 2: \
             n_secs), an ElastoDyn blade file (a NBlInpSt line) or a RotorBlade CSV (a header \
             row with span_fraction; with chord too, a sections table)",
        )),
    }
}

/// The format from the content: our CSV's header (with a `chord` column: the sections
/// table), ElastoDyn's `NBlInpSt` line, BModes'
/// `beam_type` line (main input) or `n_secs` on line 2 / a `sec_loc` title (sections).
/// ElastoDyn's old and current formats are told apart by the reader (`GJStff` in the header).
pub fn detect(text: &str) -> Option<Format> {
    let ls = lines(text);
    let named = |l: &str, k: usize, name: &str| {
        tokens(0, l, false)
            .get(k)
            .is_some_and(|t| t.text.trim_end_matches(':').eq_ignore_ascii_case(name))
    };
    let first_data = ls.iter().find(|l| {
        let t = l.trim();
        !t.is_empty() && !t.starts_with('#')
    });
    if first_data.is_some_and(|l| sections::is_sections_header(l)) {
        return Some(Format::Sections);
    }
    if first_data.is_some_and(|l| l.split(',').any(|c| c.trim() == "span_fraction")) {
        return Some(Format::Csv);
    }
    if ls.iter().take(200).any(|l| named(l, 1, "NBlInpSt")) {
        return Some(Format::ElastoDynBlade);
    }
    if ls.iter().take(40).any(|l| named(l, 1, "beam_type")) {
        return Some(Format::BmodesMain);
    }
    if ls.get(1).is_some_and(|l| named(l, 1, "n_secs"))
        || ls.iter().take(10).any(|l| named(l, 0, "sec_loc"))
    {
        return Some(Format::BmodesSections);
    }
    None
}
