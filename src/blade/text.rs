//! Shared text handling of the readers: lines, tokens with their 1-based line and column,
//! Fortran-style numbers, and the map from a table error to the cell it came from.

use super::error::{BladeFileError, TableError};
use super::table::{Field, Station};
use std::path::{Path, PathBuf};

/// The file being read, for error positions.
pub(crate) struct Ctx {
    pub path: PathBuf,
}

impl Ctx {
    pub fn new(path: &Path) -> Self {
        Ctx {
            path: path.to_path_buf(),
        }
    }

    pub fn err(&self, line: usize, column: usize, message: impl Into<String>) -> BladeFileError {
        BladeFileError {
            path: self.path.clone(),
            line,
            column,
            message: message.into(),
        }
    }

    pub fn at(&self, t: &Tok, message: impl Into<String>) -> BladeFileError {
        self.err(t.line, t.column, message)
    }
}

/// A token: its text and where it starts (1-based line, 1-based character column).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Tok<'a> {
    pub text: &'a str,
    pub line: usize,
    pub column: usize,
}

/// The bytes as text: UTF-8 (a leading byte-order mark dropped), else an error at the first
/// invalid byte.
pub(crate) fn decode<'a>(ctx: &Ctx, bytes: &'a [u8]) -> Result<&'a str, BladeFileError> {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    std::str::from_utf8(bytes).map_err(|e| {
        let ok = &bytes[..e.valid_up_to()];
        // `ok` is valid UTF-8 by construction.
        let ok = std::str::from_utf8(ok).unwrap_or("");
        let line = ok.matches('\n').count() + 1;
        let column = ok.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        ctx.err(line, column, "the file is not UTF-8 text (invalid byte)")
    })
}

/// The lines of `text` (1-based numbers by position in the vector + 1), without `\r`.
pub(crate) fn lines(text: &str) -> Vec<&str> {
    text.split('\n')
        .map(|l| l.strip_suffix('\r').unwrap_or(l))
        .collect()
}

/// The tokens of one line, separated by whitespace and, with `commas`, by commas (Fortran
/// list-directed input accepts both).
pub(crate) fn tokens(line_no: usize, line: &str, commas: bool) -> Vec<Tok<'_>> {
    let mut out = Vec::new();
    let mut start: Option<(usize, usize)> = None; // (byte, column)
    let is_sep = |c: char| c.is_whitespace() || (commas && c == ',');
    for (col0, (byte, c)) in line.char_indices().enumerate() {
        match (is_sep(c), start) {
            (true, Some((b, col))) => {
                out.push(Tok {
                    text: &line[b..byte],
                    line: line_no,
                    column: col,
                });
                start = None;
            }
            (false, None) => start = Some((byte, col0 + 1)),
            _ => {}
        }
    }
    if let Some((b, col)) = start {
        out.push(Tok {
            text: &line[b..],
            line: line_no,
            column: col,
        });
    }
    out
}

/// A real number as Fortran writes it (`1.`, `.5`, `7681.46E+06`, `1.0D+06`); NaN, Inf and
/// overflow are errors. The message names `name` and the text.
pub(crate) fn real(ctx: &Ctx, t: &Tok, name: &str) -> Result<f64, BladeFileError> {
    let s = t.text.replace(['d', 'D'], "e");
    let plain = s
        .chars()
        .all(|c| c.is_ascii_digit() || matches!(c, '+' | '-' | '.' | 'e' | 'E'));
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && plain => Ok(v),
        Ok(_) => Err(ctx.at(t, format!("{name} = '{}' is not a finite number", t.text))),
        Err(_) => Err(ctx.at(t, format!("{name} = '{}' is not a number", t.text))),
    }
}

/// A whole number (`21`, `+3`); the message names `name` and the text.
pub(crate) fn int(ctx: &Ctx, t: &Tok, name: &str) -> Result<i64, BladeFileError> {
    t.text
        .parse::<i64>()
        .map_err(|_| ctx.at(t, format!("{name} = '{}' is not a whole number", t.text)))
}

/// Where each station's fields came from, to turn a [`TableError`] into a file position.
pub(crate) struct Cells {
    /// Per station: the (line, column) of each field in `Field::ALL` order (absent columns:
    /// the start of the row).
    pub rows: Vec<[(usize, usize); 13]>,
    /// Where to point for an error not tied to a row (too few stations).
    pub fallback: (usize, usize),
}

impl Cells {
    pub fn error(&self, ctx: &Ctx, e: TableError, note: &str) -> BladeFileError {
        let k = Field::ALL.iter().position(|f| *f == e.field).unwrap_or(0);
        let (line, column) = self.rows.get(e.index).map_or(self.fallback, |r| r[k]);
        let row = if e.index < self.rows.len() {
            format!(" (station {})", e.index + 1)
        } else {
            String::new()
        };
        ctx.err(line, column, format!("{}{row}{note}", e.message))
    }
}

/// A fresh station with every field 0, for the readers to fill.
pub(crate) fn blank_station() -> Station {
    Station {
        span_fraction: 0.0,
        section: Default::default(),
    }
}

/// Reads a file named by another (the `.bmi`'s section file) or the file itself.
pub type Reader<'r> = dyn FnMut(&Path) -> std::io::Result<Vec<u8>> + 'r;

/// A cursor over the lines of a positional file (BModes main input: one value per line, its
/// first token, as Fortran's `ReadVar`; `ReadCom` skips a line).
pub(crate) struct Cursor<'a> {
    pub ctx: &'a Ctx,
    pub lines: Vec<&'a str>,
    pub next: usize,
}

impl<'a> Cursor<'a> {
    /// The next line (number, text), or an error at the end of the file naming `what`.
    pub fn line(&mut self, what: &str) -> Result<(usize, &'a str), BladeFileError> {
        // A final newline gives an empty last piece: it is not a line.
        let real_len = match self.lines.last() {
            Some(&"") => self.lines.len() - 1,
            _ => self.lines.len(),
        };
        if self.next >= real_len {
            return Err(self.ctx.err(
                real_len + 1,
                1,
                format!("the file ends where {what} was expected"),
            ));
        }
        self.next += 1;
        Ok((self.next, self.lines[self.next - 1]))
    }

    pub fn skip(&mut self, what: &str) -> Result<(), BladeFileError> {
        self.line(what).map(|_| ())
    }

    /// The first token of the next line.
    pub fn first(&mut self, name: &str) -> Result<Tok<'a>, BladeFileError> {
        let (n, l) = self.line(name)?;
        tokens(n, l, true).into_iter().next().ok_or_else(|| {
            self.ctx
                .err(n, 1, format!("{name}: expected a value, the line is empty"))
        })
    }

    pub fn real(&mut self, name: &str) -> Result<(f64, Tok<'a>), BladeFileError> {
        let t = self.first(name)?;
        Ok((real(self.ctx, &t, name)?, t))
    }

    pub fn int(&mut self, name: &str) -> Result<(i64, Tok<'a>), BladeFileError> {
        let t = self.first(name)?;
        Ok((int(self.ctx, &t, name)?, t))
    }
}
