//! The files a model was built from, by content: every file read at initialization (the
//! blade file of `blade.properties` and the section file a `.bmi` names, the airfoil table of
//! `aero.airfoil_table`) is recorded with the 64-bit FNV-1a hash of its bytes
//! ([`crate::numeric::fnv`]). A serialized FMU state carries the records: the state holds
//! the parameters, not the files, and a restore rebuilds the model by reading them again, so
//! a file rewritten in between would rebuild another blade under the saved modal state. The
//! hashes let the restore refuse that, naming the parameter and the file.

use super::{Model, ModelError, Parameters};
use crate::numeric::fnv::fnv1a;
use std::path::{Path, PathBuf};

/// The parameter naming a blade file.
pub const BLADE_FILE: &str = "blade.properties";
/// The parameter naming an airfoil table.
pub const AIRFOIL_TABLE: &str = "aero.airfoil_table";

/// A file the model read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SourceFile {
    /// The parameter that names it (directly, or through the `.bmi` it names).
    pub parameter: String,
    /// The path it was read from.
    pub path: PathBuf,
    /// FNV-1a-64 of its bytes.
    pub hash: u64,
}

impl SourceFile {
    /// A reader that reads through `read` and records each file it read into `sources`,
    /// under `parameter`.
    pub fn recorder<'s>(
        parameter: &'static str,
        sources: &'s mut Vec<SourceFile>,
        read: impl Fn(&Path) -> std::io::Result<Vec<u8>> + 's,
    ) -> impl FnMut(&Path) -> std::io::Result<Vec<u8>> + 's {
        move |path| {
            let bytes = read(path)?;
            sources.push(SourceFile {
                parameter: parameter.to_string(),
                path: path.to_path_buf(),
                hash: fnv1a(&bytes, 0),
            });
            Ok(bytes)
        }
    }

    fn changed(&self, value: &str, path: &Path) -> ModelError {
        ModelError(format!(
            "{} = \"{value}\": {} changed since the state was saved (its FNV-1a-64 hash was \
             {:016x}); restore the file, or initialize afresh",
            self.parameter,
            path.display(),
            self.hash
        ))
    }
}

/// Before a model is rebuilt for a restore: every file of `saved` that can be read now and
/// hashes differently is an error naming its parameter and the file. The first file of a
/// parameter is the one the parameter names in `params` (resolved as the model resolves
/// it: the instance's resources folder may differ from the saving one's); a later one (a
/// `.bmi`'s section file) is read where it was read. A file that cannot be read is left to
/// the rebuild, whose error names it.
pub fn check_unchanged(params: &Parameters, saved: &[SourceFile]) -> Result<(), ModelError> {
    for (i, s) in saved.iter().enumerate() {
        let first = saved[..i].iter().all(|p| p.parameter != s.parameter);
        let Some((named, value)) = params.file_parameter(&s.parameter)? else {
            return Err(ModelError(format!(
                "FMU state: a file of \"{}\", which names no file",
                s.parameter
            )));
        };
        let path = if first { named } else { s.path.clone() };
        if let Ok(bytes) = crate::blade::read_file(&path)
            && fnv1a(&bytes, 0) != s.hash
        {
            return Err(s.changed(value, &path));
        }
    }
    Ok(())
}

impl Model {
    /// The files the model was built from.
    pub fn sources(&self) -> &[SourceFile] {
        &self.sources
    }

    /// After a rebuild for a restore: the model read the files of `saved`, with the same
    /// contents, or the error names the parameter and the file that differs.
    pub fn check_sources(&self, saved: &[SourceFile]) -> Result<(), ModelError> {
        let now = &self.sources;
        for (k, s) in saved.iter().enumerate() {
            let value = self
                .params
                .file_parameter(&s.parameter)
                .ok()
                .flatten()
                .map_or("", |(_, v)| v);
            match now.get(k) {
                Some(n) if n.parameter == s.parameter && n.hash == s.hash => {}
                Some(n) if n.parameter == s.parameter => return Err(s.changed(value, &n.path)),
                _ => return Err(s.changed(value, &s.path)),
            }
        }
        if let Some(extra) = now.get(saved.len()) {
            return Err(ModelError(format!(
                "{} = \"{}\": reads {}, which it did not when the state was saved: the files \
                 changed since the state was saved",
                extra.parameter,
                self.params
                    .file_parameter(&extra.parameter)
                    .ok()
                    .flatten()
                    .map_or("", |(_, v)| v),
                extra.path.display()
            )));
        }
        Ok(())
    }
}
