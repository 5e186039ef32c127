//! Text handling shared by the two readers: UTF-8 decoding, tokens with their 1-based line and
//! column, numbers as Fortran writes them, touching fields, and the checks every curve gets.

use super::TableError;
use crate::numeric::short::Short;

/// Where errors point: the source's name.
#[derive(Clone, Copy)]
pub(super) struct Src<'a>(pub &'a str);

impl Src<'_> {
    pub fn err(&self, line: usize, column: usize, message: impl Into<String>) -> TableError {
        TableError {
            source: self.0.to_string(),
            line,
            column,
            message: message.into(),
        }
    }

    pub fn at(&self, t: &Tok, message: impl Into<String>) -> TableError {
        self.err(t.line, t.column, message)
    }
}

/// A token: its text and where it starts (1-based line, 1-based character column).
#[derive(Debug, Clone, Copy)]
pub(super) struct Tok<'a> {
    pub text: &'a str,
    pub line: usize,
    pub column: usize,
}

/// The bytes as UTF-8 text (a byte-order mark dropped), else an error at the first invalid
/// byte.
pub(super) fn decode<'a>(source: &str, bytes: &'a [u8]) -> Result<&'a str, TableError> {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    std::str::from_utf8(bytes).map_err(|e| {
        let ok = std::str::from_utf8(&bytes[..e.valid_up_to()]).unwrap_or("");
        let line = ok.matches('\n').count() + 1;
        let column = ok.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        Src(source).err(line, column, "the file is not UTF-8 text (invalid byte)")
    })
}

/// The lines of `text` as (1-based number, text without `\r`); a final newline does not start
/// a line.
pub(super) fn lines(text: &str) -> Vec<(usize, &str)> {
    let mut v: Vec<&str> = text
        .split('\n')
        .map(|l| l.strip_suffix('\r').unwrap_or(l))
        .collect();
    if v.last() == Some(&"") {
        v.pop();
    }
    v.into_iter().enumerate().map(|(i, l)| (i + 1, l)).collect()
}

/// The tokens of one line separated by characters for which `sep` holds; with `keep_empty`,
/// empty fields between separators are tokens too (CSV).
pub(super) fn split<'a>(
    line_no: usize,
    line: &'a str,
    sep: impl Fn(char) -> bool,
    keep_empty: bool,
) -> Vec<Tok<'a>> {
    let mut out = Vec::new();
    let mut start = (0usize, 1usize); // (byte, column) of the current field
    let push = |b0: usize, b1: usize, c: usize, out: &mut Vec<Tok<'a>>| {
        let raw = &line[b0..b1];
        let lead = raw.len() - raw.trim_start().len();
        let text = raw.trim();
        if keep_empty || !text.is_empty() {
            out.push(Tok {
                text,
                line: line_no,
                column: c + raw[..lead].chars().count(),
            });
        }
    };
    for (col, (byte, ch)) in (1usize..).zip(line.char_indices()) {
        if sep(ch) {
            push(start.0, byte, start.1, &mut out);
            start = (byte + ch.len_utf8(), col + 1);
        }
    }
    push(start.0, line.len(), start.1, &mut out);
    out
}

/// Whitespace-separated tokens.
pub(super) fn words(line_no: usize, line: &str) -> Vec<Tok<'_>> {
    split(line_no, line, char::is_whitespace, false)
}

/// A finite real number as Fortran writes it (`1.`, `.5`, `-.5`, `1.0E+03`, `1.0D+03`); the
/// message names `name` and the text.
pub(super) fn number(src: Src, t: &Tok, name: &str) -> Result<f64, TableError> {
    match parse(t.text) {
        Ok(v) => Ok(v),
        Err(NotFinite) => Err(src.at(t, format!("{name} = '{}' is not a finite number", t.text))),
        Err(NotNumber) => Err(src.at(t, format!("{name} = '{}' is not a number", t.text))),
    }
}

pub(super) enum Bad {
    NotNumber,
    NotFinite,
}
use Bad::*;

fn parse(text: &str) -> Result<f64, Bad> {
    let lower = text.to_ascii_lowercase();
    if lower.contains("nan") || lower.contains("inf") {
        return Err(NotFinite);
    }
    let plain = !text.is_empty()
        && text.chars().any(|c| c.is_ascii_digit())
        && text
            .chars()
            .all(|c| c.is_ascii_digit() || matches!(c, '+' | '-' | '.' | 'e' | 'E' | 'd' | 'D'));
    if !plain {
        return Err(NotNumber);
    }
    match lower.replace('d', "e").parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(NotFinite),
        Err(_) => Err(NotNumber),
    }
}

/// Splits a token of numbers written without blanks between them, at a sign that follows a
/// digit or a point (`-1.161-1.161` → `-1.161`, `-1.161`; `1.5E-03` stays whole).
pub(super) fn unglue<'a>(t: &Tok<'a>) -> Vec<Tok<'a>> {
    let mut out = Vec::new();
    let mut prev: Option<char> = None;
    let (mut b0, mut c0) = (0usize, 0usize);
    for (k, (b, ch)) in t.text.char_indices().enumerate() {
        if matches!(ch, '+' | '-') && prev.is_some_and(|p| p.is_ascii_digit() || p == '.') {
            out.push(Tok {
                text: &t.text[b0..b],
                line: t.line,
                column: t.column + c0,
            });
            (b0, c0) = (b, k);
        }
        prev = Some(ch);
    }
    out.push(Tok {
        text: &t.text[b0..],
        line: t.line,
        column: t.column + c0,
    });
    out
}

/// The numbers on one line of a C81 table, from column `from` (1-based; 8 on a Mach or
/// continuation line, whose columns 1–7 are the format's 7X field): whitespace-separated,
/// touching numbers split at their signs ([`unglue`]); if that fails, fixed 7-character fields
/// (the format's F7.0); if both fail, the error of the first.
pub(super) fn c81_values(
    src: Src,
    line_no: usize,
    line: &str,
    from: usize,
    what: &str,
) -> Result<Vec<(f64, Tok<'static>)>, TableError> {
    match free_values(src, line_no, line, from, what) {
        Ok(v) => Ok(v),
        Err(e) => fixed_values(line_no, line, from).ok_or(e),
    }
}

/// The positions of the values are what errors need; the text is not kept.
fn pos(t: &Tok) -> Tok<'static> {
    Tok {
        text: "",
        line: t.line,
        column: t.column,
    }
}

fn free_values(
    src: Src,
    line_no: usize,
    line: &str,
    from: usize,
    what: &str,
) -> Result<Vec<(f64, Tok<'static>)>, TableError> {
    let mut out = Vec::new();
    for t in words(line_no, line) {
        if t.column < from {
            let end = t.column + t.text.chars().count() - 1;
            if end >= from {
                return Err(src.at(
                    &t,
                    format!(
                        "'{}' runs from column {} into column {from}: columns 1–{} of this \
                         line are the C81 format's blank (7X) field",
                        t.text,
                        t.column,
                        from - 1
                    ),
                ));
            }
            // A label in the blank field (MBDyn's tables put one there): ignored, as by 7X.
            continue;
        }
        match parse(t.text) {
            Ok(v) => out.push((v, pos(&t))),
            Err(NotFinite) => return Err(number(src, &t, what).unwrap_err()),
            Err(NotNumber) => {
                let parts = unglue(&t);
                if parts.len() < 2 {
                    return Err(number(src, &t, what).unwrap_err());
                }
                for p in &parts {
                    out.push((number(src, p, what)?, pos(p)));
                }
            }
        }
    }
    Ok(out)
}

/// Fixed 7-character fields from column `from`: `None` unless every non-blank field is a
/// number.
fn fixed_values(line_no: usize, line: &str, from: usize) -> Option<Vec<(f64, Tok<'static>)>> {
    let chars: Vec<char> = line.chars().collect();
    if chars.len() < from || chars[..from - 1].iter().any(|c| !c.is_whitespace()) {
        return None;
    }
    let mut out = Vec::new();
    let mut col = from; // 1-based
    while col <= chars.len() {
        let end = (col - 1 + 7).min(chars.len());
        let field: String = chars[col - 1..end].iter().collect();
        let text = field.trim();
        if !text.is_empty() {
            let v = parse(text).ok()?;
            let lead = field.chars().count() - field.trim_start().chars().count();
            out.push((
                v,
                Tok {
                    text: "",
                    line: line_no,
                    column: col + lead,
                },
            ));
        }
        col += 7;
    }
    Some(out)
}

/// Checks α (deg) of one curve's next row: within [−180, 180] and greater than the previous.
pub(super) fn check_alpha(
    src: Src,
    t: &Tok,
    alpha: f64,
    prev: Option<(f64, usize)>,
    what: &str,
) -> Result<(), TableError> {
    if !(-180.0..=180.0).contains(&alpha) {
        return Err(src.at(
            t,
            format!(
                "{what}: alpha = {} deg is outside [-180, 180]",
                Short(alpha)
            ),
        ));
    }
    if let Some((p, line)) = prev
        && alpha <= p
    {
        let how = if alpha == p { "repeats" } else { "is below" };
        return Err(src.at(
            t,
            format!(
                "{what}: alpha = {} deg {how} the previous alpha = {} deg (line {line}): \
                 alpha must increase strictly",
                Short(alpha),
                Short(p)
            ),
        ));
    }
    Ok(())
}

/// Checks the next Mach number of a grid: ≥ 0 and greater than the previous.
pub(super) fn check_mach(
    src: Src,
    t: &Tok,
    mach: f64,
    prev: Option<f64>,
    what: &str,
) -> Result<(), TableError> {
    if mach < 0.0 {
        return Err(src.at(
            t,
            format!("{what}: Mach number {} is negative", Short(mach)),
        ));
    }
    if let Some(p) = prev
        && mach <= p
    {
        return Err(src.at(
            t,
            format!(
                "{what}: Mach number {} is not greater than the previous {}: the Mach \
                 numbers must increase strictly",
                Short(mach),
                Short(p)
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers() {
        for (s, v) in [("1.", 1.0), (".5", 0.5), ("-.5", -0.5), ("1.0D+03", 1e3)] {
            assert_eq!(parse(s).ok(), Some(v), "{s}");
        }
        for s in ["NaN", "inf", "-Infinity", "1e999"] {
            assert!(matches!(parse(s), Err(NotFinite)), "{s}");
        }
        for s in ["", ".", "abc", "1,5", "0x1", "--1"] {
            assert!(matches!(parse(s), Err(NotNumber)), "{s}");
        }
    }

    #[test]
    fn glued_fields_split_at_signs() {
        let t = Tok {
            text: "-1.161-1.161+2.5E-03",
            line: 3,
            column: 9,
        };
        let parts: Vec<_> = unglue(&t).iter().map(|p| (p.text, p.column)).collect();
        assert_eq!(parts, [("-1.161", 9), ("-1.161", 15), ("+2.5E-03", 21)]);
    }

    #[test]
    fn fixed_fields_when_numbers_touch_without_a_sign() {
        // 7-character fields "  12.5 ", "1.23451", ".234500" are not separable by blanks.
        let v = c81_values(Src("t"), 1, "  12.5 1.23451.234500", 1, "x").unwrap();
        let vals: Vec<f64> = v.iter().map(|x| x.0).collect();
        assert_eq!(vals, [12.5, 1.23451, 0.2345]);
        assert_eq!(v[2].1.column, 15);
        let e = c81_values(Src("t"), 4, "  12.5  1.2.3 x", 1, "cl").unwrap_err();
        assert_eq!((e.line, e.column), (4, 9));
        assert!(
            e.message.contains("cl = '1.2.3' is not a number"),
            "{}",
            e.message
        );
    }

    #[test]
    fn label_field_and_straddling_token() {
        let v = c81_values(Src("t"), 1, "  0.     0.     .20", 8, "Mach").unwrap();
        assert_eq!(v.iter().map(|x| x.0).collect::<Vec<_>>(), [0.0, 0.2]);
        let e = c81_values(Src("t"), 2, "     0.25 0.5", 8, "Mach").unwrap_err();
        assert_eq!((e.line, e.column), (2, 6));
        assert!(e.message.contains("7X"), "{}", e.message);
    }

    #[test]
    fn csv_fields_and_columns() {
        let t = split(5, " a, b ,,c", |c| c == ',', true);
        let v: Vec<_> = t.iter().map(|t| (t.text, t.column)).collect();
        assert_eq!(v, [("a", 2), ("b", 5), ("", 8), ("c", 9)]);
    }
}
