//! The C81 reader.
//!
//! The layout, as documented with MBDyn's C81 reader ("C81 DATA FORMAT", MBDyn, Politecnico
//! di Milano) for the format of the C-81 rotorcraft program used by CAMRAD, RCAS, CHARM and
//! Dymore:
//!
//! ```text
//! name, NML NAL NMD NAD NMM NAM                     A30, 6I2
//! ML(1) … ML(NML)                                   7X, 9F7.0  (continued: 7X, 9F7.0)
//! AL(i) CL(i,1) … CL(i,NML)      i = 1 … NAL        10F7.0 / (7X, 9F7.0)
//! MD(1) … MD(NMD)                                   the drag block, likewise
//! AD(i) CD(i,1) … CD(i,NMD)      i = 1 … NAD
//! MM(1) … MM(NMM)                                   the moment block, likewise
//! AM(i) CM(i,1) … CM(i,NMM)      i = 1 … NAM
//! ```
//!
//! N·M are the numbers of Mach numbers and N·A of angles of attack (degrees) of each block.
//!
//! Ours, to read the files found in practice (which are often not column-aligned):
//! - the counts are read from columns 31–42; if those are not six integers, from the last six
//!   whitespace-separated tokens of line 1 (the name is the text before them);
//! - numbers are whitespace-separated; numbers written without a blank between them are split
//!   at their signs (`-1.161-1.161`); if a line still does not parse, its fixed 7-character
//!   fields are tried (numbers that touch without a sign);
//! - columns 1–7 of the first Mach line of a block are the 7X field: a label there is ignored
//!   (MBDyn's tables have one); a continuation line (of the Mach numbers or of a row) must
//!   have columns 1–7 blank: a value there starts a new row, so the previous row was short;
//! - blank lines are skipped; text after the moment block is an error (the counts are wrong).

use super::text::{Src, Tok, c81_values, check_alpha, check_mach, lines};
use super::{AirfoilTable, Coefficient, Curve, Format, Surface, TableError};
use crate::numeric::short::Short;

/// The header's count names, in order.
const COUNTS: [&str; 6] = ["NML", "NAL", "NMD", "NAD", "NMM", "NAM"];

pub(super) fn parse(text: &str, source: &str) -> Result<AirfoilTable, TableError> {
    let src = Src(source);
    let lines = lines(text);
    let (name, counts) = header(src, lines.first().copied())?;
    let mut cur = Cursor {
        lines: &lines,
        next: 1,
    };
    let mut surfaces = Vec::with_capacity(3);
    for (k, which) in Coefficient::ALL.into_iter().enumerate() {
        surfaces.push(block(
            src,
            &mut cur,
            which,
            counts[2 * k],
            counts[2 * k + 1],
        )?);
    }
    if let Some((n, l)) = cur.peek() {
        let column = l.chars().take_while(|c| c.is_whitespace()).count() + 1;
        return Err(src.err(
            n,
            column,
            format!(
                "text after the CM block ({} rows, NAM = {}): the counts in the header do not \
                 match the blocks",
                counts[5], counts[5]
            ),
        ));
    }
    let [cl, cd, cm]: [Surface; 3] = surfaces
        .try_into()
        .map_err(|_| src.err(1, 1, "internal: three blocks expected"))?;
    Ok(AirfoilTable::new(name, Format::C81, [cl, cd, cm]))
}

/// The name and the six counts of line 1.
fn header(src: Src, line: Option<(usize, &str)>) -> Result<(String, [usize; 6]), TableError> {
    let expect = "expected the C81 header: a 30-character name, then six 2-digit counts \
                  NML NAL NMD NAD NMM NAM in columns 31-42";
    let Some((_, l)) = line.filter(|(_, l)| !l.trim().is_empty()) else {
        return Err(src.err(1, 1, format!("line 1 is blank: {expect}")));
    };
    let chars: Vec<char> = l.chars().collect();
    let fixed: Option<Vec<usize>> = (chars.len() >= 42)
        .then(|| {
            (0..6)
                .map(|i| {
                    let f: String = chars[30 + 2 * i..32 + 2 * i].iter().collect();
                    f.trim().parse::<usize>().ok()
                })
                .collect()
        })
        .flatten();
    let trailing = chars.len() > 42 && chars[42..].iter().any(|c| !c.is_whitespace());
    let (name, counts, cols): (String, Vec<usize>, Vec<usize>) = match fixed {
        Some(c) if !trailing => (
            chars[..30].iter().collect::<String>().trim().to_string(),
            c,
            (0..6).map(|i| 31 + 2 * i).collect(),
        ),
        _ => {
            let w = super::text::words(1, l);
            let tail = &w[w.len().saturating_sub(6)..];
            let c: Option<Vec<usize>> = tail.iter().map(|t| t.text.parse().ok()).collect();
            match c {
                Some(c) if tail.len() == 6 => {
                    let start: usize = l
                        .char_indices()
                        .nth(tail[0].column - 1)
                        .map_or(l.len(), |(b, _)| b);
                    (
                        l[..start].trim().to_string(),
                        c,
                        tail.iter().map(|t| t.column).collect(),
                    )
                }
                _ => return Err(src.err(1, 31.min(chars.len() + 1), expect)),
            }
        }
    };
    let mut out = [0usize; 6];
    for i in 0..6 {
        let min = if i % 2 == 0 { 1 } else { 2 };
        if counts[i] < min {
            let what = if i % 2 == 0 {
                "Mach numbers"
            } else {
                "angles of attack"
            };
            return Err(src.err(
                1,
                cols[i],
                format!(
                    "{} = {}: a block needs at least {min} {what}",
                    COUNTS[i], counts[i]
                ),
            ));
        }
        out[i] = counts[i];
    }
    Ok((name, out))
}

/// The non-blank lines after the header.
struct Cursor<'a> {
    lines: &'a [(usize, &'a str)],
    next: usize,
}

impl<'a> Cursor<'a> {
    fn peek(&mut self) -> Option<(usize, &'a str)> {
        while let Some(&(n, l)) = self.lines.get(self.next) {
            if !l.trim().is_empty() {
                return Some((n, l));
            }
            self.next += 1;
        }
        None
    }

    /// The next non-blank line, or an error at the end of the file saying what was expected.
    fn line(&mut self, src: Src, what: &str) -> Result<(usize, &'a str), TableError> {
        let l = self.peek().ok_or_else(|| {
            let end = self.lines.last().map_or(1, |(n, _)| n + 1);
            src.err(end, 1, format!("the file ends where {what} was expected"))
        })?;
        self.next += 1;
        Ok(l)
    }
}

/// A continuation line must leave columns 1–7 blank: a value there starts a new row.
fn continuation(
    src: Src,
    (n, l): (usize, &str),
    short: impl FnOnce() -> String,
) -> Result<(), TableError> {
    match l.chars().take(7).position(|c| !c.is_whitespace()) {
        Some(k) => Err(src.err(
            n,
            k + 1,
            format!(
                "{}; this line has a value in columns 1-7, so it is not a continuation line",
                short()
            ),
        )),
        None => Ok(()),
    }
}

/// One block: its Mach numbers and `n_alpha` rows.
fn block(
    src: Src,
    cur: &mut Cursor,
    which: Coefficient,
    n_mach: usize,
    n_alpha: usize,
) -> Result<Surface, TableError> {
    let blk = which.name().to_uppercase();
    let (nm, na) = match which {
        Coefficient::Lift => ("NML", "NAL"),
        Coefficient::Drag => ("NMD", "NAD"),
        Coefficient::Moment => ("NMM", "NAM"),
    };
    let block_name = format!("{blk} block");
    // The Mach numbers.
    let mut mach: Vec<f64> = Vec::new();
    let mut first = true;
    while mach.len() < n_mach {
        let what = format!("the {blk} block's Mach numbers ({nm} = {n_mach})");
        let line = cur.line(src, &what)?;
        if !first {
            continuation(src, line, || {
                format!(
                    "the {blk} block's Mach numbers end after {} of {nm} = {n_mach}",
                    mach.len()
                )
            })?;
        }
        first = false;
        for (v, t) in c81_values(src, line.0, line.1, 8, "Mach number")? {
            if mach.len() == n_mach {
                return Err(extra(src, &t, &blk, nm, n_mach, "Mach numbers"));
            }
            check_mach(src, &t, v, mach.last().copied(), &block_name)?;
            mach.push(v);
        }
    }
    // The rows.
    let mut alpha: Vec<f64> = Vec::new();
    let mut prev: Option<(f64, usize)> = None;
    let mut columns: Vec<Vec<f64>> = vec![Vec::new(); n_mach];
    for row in 0..n_alpha {
        let what = format!("row {} of {na} = {n_alpha} of the {blk} block", row + 1);
        let (n, l) = cur.line(src, &what)?;
        let mut vals = c81_values(src, n, l, 1, which.name())?.into_iter();
        let Some((a, at)) = vals.next() else {
            return Err(src.err(n, 1, format!("{what}: expected alpha and values")));
        };
        check_alpha(src, &at, a, prev, &block_name)?;
        prev = Some((a, n));
        let mut got = 0usize;
        let mut take = |vals: Vec<(f64, Tok<'static>)>, got: &mut usize| {
            for (v, t) in vals {
                if *got == n_mach {
                    return Err(extra(src, &t, &blk, nm, n_mach, "values in a row"));
                }
                columns[*got].push(v);
                *got += 1;
            }
            Ok(())
        };
        take(vals.collect(), &mut got)?;
        while got < n_mach {
            let line = cur.line(src, &format!("the rest of {what} (alpha = {})", Short(a)))?;
            continuation(src, line, || {
                format!(
                    "the {blk} block's row alpha = {a} (line {n}) has {got} of {nm} = {n_mach} \
                     values"
                )
            })?;
            take(c81_values(src, line.0, line.1, 8, which.name())?, &mut got)?;
        }
        alpha.push(a.to_radians());
    }
    let curves = columns
        .into_iter()
        .map(|value| Curve {
            alpha: alpha.clone(),
            value,
        })
        .collect();
    Ok(Surface { mach, curves })
}

fn extra(src: Src, t: &Tok, blk: &str, nm: &str, n: usize, what: &str) -> TableError {
    src.at(
        t,
        format!("too many {what}: the {blk} block has {nm} = {n} Mach numbers"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const T: &str = "\
TINY                          02020102 102
          0.0    0.5
 -10.0   -1.0   -0.8
  10.0    1.0    0.8
          0.3
 -10.0   0.02
  10.0   0.02
          0.3
 -10.0   0.01
  10.0  -0.01
";

    #[test]
    fn a_tiny_table() {
        let t = parse(T, "t.c81").unwrap();
        assert_eq!(t.name(), "TINY");
        assert_eq!(t.mach_numbers(Coefficient::Lift), [0.0, 0.5]);
        assert_eq!(t.mach_numbers(Coefficient::Drag), [0.3]);
        let c = t.coefficients(0.0, 0.25);
        assert!(c.cl.abs() < 1e-15 && (c.cd - 0.02).abs() < 1e-15 && c.cm.abs() < 1e-15);
    }

    #[test]
    fn free_format_header() {
        let t = T.replacen(
            "TINY                          02020102 102",
            "my foil 2 2 1 2 1 2",
            1,
        );
        assert_eq!(parse(&t, "t").unwrap().name(), "my foil");
    }

    #[test]
    fn short_row_is_named() {
        let t = T.replacen(" -10.0   -1.0   -0.8", " -10.0   -1.0", 1);
        let e = parse(&t, "t.c81").unwrap_err();
        assert_eq!((e.line, e.column), (4, 3));
        assert!(
            e.message.contains("has 1 of NML = 2 values"),
            "{}",
            e.message
        );
    }

    #[test]
    fn header_errors() {
        let e = parse("NAME ONLY\n", "t").unwrap_err();
        assert_eq!((e.line, e.column), (1, 10));
        let e = parse(&T.replacen("02020102 102", "02010102 102", 1), "t").unwrap_err();
        assert_eq!((e.line, e.column), (1, 33));
        assert!(e.message.starts_with("NAL = 1"), "{}", e.message);
    }
}
