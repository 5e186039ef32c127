//! Our CSV (ours): a header row naming the columns `alpha_deg, cl, cd, cm` and,
//! optionally, `mach`, in any order, comma-separated; one row per (α, M); lines whose first
//! non-blank character is `#` are comments, blank lines are skipped.
//!
//! Without a `mach` column the table has one Mach number (held for every M). With it, the
//! rows of one Mach number form a block (consecutive rows), the blocks come in strictly
//! increasing Mach order and each has its own α grid (at least two rows, α strictly
//! increasing within [−180°, 180°]); cl, cd and cm share the block's α grid.

use super::text::{Src, Tok, check_alpha, check_mach, lines, number, split};
use super::{AirfoilTable, Coefficient, Curve, Format, Surface, TableError};
use crate::numeric::short::Short;

const NAMES: [&str; 5] = ["alpha_deg", "cl", "cd", "cm", "mach"];

/// The column of each of [`NAMES`] (mach optional) and the number of columns.
struct Header {
    col: [Option<usize>; 5],
    n: usize,
}

/// The rows of one Mach number.
struct Block {
    mach: f64,
    first_line: usize,
    alpha: Vec<f64>,
    values: [Vec<f64>; 3],
}

pub(super) fn parse(text: &str, source: &str) -> Result<AirfoilTable, TableError> {
    let src = Src(source);
    let mut header: Option<(Header, usize)> = None;
    let mut blocks: Vec<Block> = Vec::new();
    let mut prev_alpha: Option<(f64, usize)> = None;
    for (n, l) in lines(text) {
        let t = l.trim();
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        let fields = split(n, l, |c| c == ',', true);
        let Some((h, _)) = &header else {
            header = Some((parse_header(src, n, &fields)?, n));
            continue;
        };
        if fields.len() != h.n {
            return Err(width(src, n, l, &fields, h.n));
        }
        let get = |k: usize| -> Result<Option<(f64, Tok)>, TableError> {
            match h.col[k] {
                Some(c) => Ok(Some((number(src, &fields[c], NAMES[k])?, fields[c]))),
                None => Ok(None),
            }
        };
        // The header check makes the four required columns present.
        let cell = |k: usize| get(k)?.ok_or_else(|| src.err(n, 1, "internal: column missing"));
        let (a, at) = cell(0)?;
        let vals = [cell(1)?.0, cell(2)?.0, cell(3)?.0];
        let (mach, mt) = get(4)?.unwrap_or((0.0, at));
        if blocks.last().is_none_or(|b| b.mach != mach) {
            check_mach(src, &mt, mach, blocks.last().map(|b| b.mach), "mach")?;
            if let Some(b) = blocks.last() {
                too_few(src, b)?;
            }
            blocks.push(Block {
                mach,
                first_line: n,
                alpha: Vec::new(),
                values: [Vec::new(), Vec::new(), Vec::new()],
            });
            prev_alpha = None;
        }
        check_alpha(src, &at, a, prev_alpha, &format!("mach = {}", Short(mach)))?;
        prev_alpha = Some((a, n));
        if let Some(b) = blocks.last_mut() {
            b.alpha.push(a.to_radians());
            for (v, x) in b.values.iter_mut().zip(vals) {
                v.push(x);
            }
        }
    }
    let header_line = header.as_ref().map_or(1, |h| h.1);
    match blocks.last() {
        None => {
            return Err(src.err(
                header_line,
                1,
                "too few rows: the table has no data rows after the header (a curve needs at \
                 least 2 angles of attack)",
            ));
        }
        Some(b) => too_few(src, b)?,
    }
    let mach: Vec<f64> = blocks.iter().map(|b| b.mach).collect();
    let surfaces = Coefficient::ALL.map(|c| Surface {
        mach: mach.clone(),
        curves: blocks
            .iter()
            .map(|b| Curve {
                alpha: b.alpha.clone(),
                value: b.values[c as usize].clone(),
            })
            .collect(),
    });
    Ok(AirfoilTable::new(source.to_string(), Format::Csv, surfaces))
}

fn parse_header(src: Src, n: usize, fields: &[Tok]) -> Result<Header, TableError> {
    let mut col = [None; 5];
    for (i, f) in fields.iter().enumerate() {
        let name = f.text.to_ascii_lowercase();
        let Some(k) = NAMES.iter().position(|&x| x == name) else {
            return Err(src.at(
                f,
                format!(
                    "unknown column '{}': the columns are alpha_deg, cl, cd, cm and, optionally, \
                     mach",
                    f.text
                ),
            ));
        };
        if col[k].is_some() {
            return Err(src.at(f, format!("the column {} is given twice", NAMES[k])));
        }
        col[k] = Some(i);
    }
    if let Some(k) = (0..4).find(|&k| col[k].is_none()) {
        return Err(src.err(
            n,
            1,
            format!("the header row lacks the column {}", NAMES[k]),
        ));
    }
    Ok(Header {
        col,
        n: fields.len(),
    })
}

/// A row with the wrong number of fields.
fn width(src: Src, n: usize, line: &str, fields: &[Tok], want: usize) -> TableError {
    if fields.len() > want {
        src.at(
            &fields[want],
            format!(
                "extra value '{}': the header has {want} columns",
                fields[want].text
            ),
        )
    } else {
        src.err(
            n,
            line.chars().count() + 1,
            format!("short row: {} of the header's {want} values", fields.len()),
        )
    }
}

fn too_few(src: Src, b: &Block) -> Result<(), TableError> {
    if b.alpha.len() < 2 {
        return Err(src.err(
            b.first_line,
            1,
            format!(
                "too few rows: the block mach = {} has {} row; a curve needs at least 2 angles \
                 of attack",
                Short(b.mach),
                b.alpha.len()
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_with_their_own_alpha_grids() {
        let t = "\
# two Mach numbers
mach, alpha_deg, cl, cd, cm
0.0, -10, -1.0, 0.02, 0.0
0.0,  10,  1.0, 0.02, 0.0
0.5, -20, -2.2, 0.03, 0.01
0.5,   0,  0.0, 0.01, 0.0
0.5,  20,  2.2, 0.03, -0.01
";
        let tab = parse(t, "t.csv").unwrap();
        assert_eq!(tab.mach_numbers(Coefficient::Moment), [0.0, 0.5]);
        assert_eq!(tab.curve(Coefficient::Lift, 1).unwrap().0.len(), 3);
        // At 5°, M = 0.25: the mean of 0.5 (M = 0) and 0.55 (M = 0.5).
        let c = tab.coefficients(5f64.to_radians(), 0.25);
        assert!((c.cl - 0.525).abs() < 1e-12, "{c:?}");
    }

    #[test]
    fn errors_name_line_and_column() {
        let cases = [
            ("alpha_deg, cl, cd\n", 1, 1, "lacks the column cm"),
            ("alpha_deg, cl, cd, cm, re\n", 1, 24, "unknown column 're'"),
            ("alpha_deg, cl, cd, cm\n0, 0, 0.01\n", 2, 11, "short row"),
            (
                "alpha_deg, cl, cd, cm\n0, 0, 0.01, 0, 9\n",
                2,
                16,
                "extra value '9'",
            ),
            (
                "alpha_deg, cl, cd, cm\n0, 0, 0.01, 0\n",
                2,
                1,
                "too few rows",
            ),
            ("alpha_deg, cl, cd, cm\n", 1, 1, "no data rows"),
            (
                "alpha_deg,cl,cd,cm\n0,0,x,0\n1,0,0,0\n",
                2,
                5,
                "cd = 'x' is not a number",
            ),
            (
                "alpha_deg,cl,cd,cm\n0,0,NaN,0\n",
                2,
                5,
                "not a finite number",
            ),
            (
                "alpha_deg,cl,cd,cm\n0,0,0,0\n0,1,0,0\n",
                3,
                1,
                "repeats the previous",
            ),
            (
                "alpha_deg,cl,cd,cm\n5,0,0,0\n1,1,0,0\n",
                3,
                1,
                "is below the previous",
            ),
            (
                "alpha_deg,cl,cd,cm\n181,0,0,0\n",
                2,
                1,
                "outside [-180, 180]",
            ),
            (
                "mach,alpha_deg,cl,cd,cm\n.5,0,0,0,0\n.5,1,0,0,0\n.3,0,0,0,0\n.3,1,0,0,0\n",
                4,
                1,
                "not greater than the previous 0.5",
            ),
        ];
        for (t, line, col, msg) in cases {
            let e = parse(t, "f.csv").unwrap_err();
            assert_eq!((e.line, e.column), (line, col), "{t:?}: {e}");
            assert!(e.message.contains(msg), "{t:?}: {e}");
        }
    }
}
