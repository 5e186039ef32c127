//! A number in the short form every message uses: at most six significant digits, in
//! positional notation between 10⁻⁴ and 10⁶ and in exponent notation (`1e300`,
//! `-2.5e-7`) outside, so that a value of 1e300 is four characters, not three hundred.
//! Rust's own `{}` of an `f64` is the shortest round-trip form, which is positional at every
//! magnitude.

use std::fmt;

/// Significant digits of the short form.
const DIGITS: usize = 6;

/// Displays an `f64` in the short form (ours): `Short(0.0175)` is `0.0175`,
/// `Short(π/2)` is `1.5708`, `Short(1e15)` is `1e15`, `Short(f64::NAN)` is
/// `NaN`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Short(pub f64);

impl fmt::Display for Short {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if !x.is_finite() || x == 0.0 {
            // NaN, inf, -inf, 0 and -0 as Rust writes them.
            return write!(f, "{x}");
        }
        // Rounded to DIGITS significant digits first, so that the notation is chosen on the
        // number as it is shown (999999.7 shows as 1e6, not 1000000).
        let e = format!("{:.*e}", DIGITS - 1, x);
        let (mantissa, exponent) = e.split_once('e').expect("{:e} writes an exponent");
        let exponent: i32 = exponent.parse().expect("{:e} writes an integer exponent");
        if (-4..6).contains(&exponent) {
            let decimals = (DIGITS as i32 - 1 - exponent).max(0) as usize;
            let s = format!("{:.*}", decimals, x);
            f.write_str(trim_zeros(&s))
        } else {
            write!(f, "{}e{exponent}", trim_zeros(mantissa))
        }
    }
}

/// Displays an `f64` with every digit it needs to read back to the same double (Rust's
/// shortest round-trip digits), positional between 10⁻⁴ and 10⁶ and in exponent notation
/// outside (ours): for times and step sizes, where two values a message compares may differ
/// in their last digit. `Exact(0.1 + 0.2)` is `0.30000000000000004`, `Exact(1e300)` is
/// `1e300`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Exact(pub f64);

impl fmt::Display for Exact {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if !x.is_finite() || x == 0.0 || (1e-4..1e6).contains(&x.abs()) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

/// A user's string quoted in a message, cut to [`QUOTED_CHARS`] characters (on a character
/// boundary) with its full length said when cut: `"[0/0/0/…" (10070 bytes in all)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quoted<'a>(pub &'a str);

/// The most characters of a user's string a message quotes.
pub const QUOTED_CHARS: usize = 60;

impl fmt::Display for Quoted<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0.char_indices().nth(QUOTED_CHARS) {
            None => write!(f, "\"{}\"", self.0),
            Some((end, _)) => write!(f, "\"{}…\" ({} bytes in all)", &self.0[..end], self.0.len()),
        }
    }
}

/// `1.500000` → `1.5`, `2.000` → `2`, `120` stays.
fn trim_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::{Exact, QUOTED_CHARS, Quoted, Short};

    #[test]
    fn quoted_cuts_long_strings_on_a_character_boundary() {
        assert_eq!(Quoted("[45/-45]s").to_string(), "\"[45/-45]s\"");
        let long = "±".repeat(100);
        let q = Quoted(&long).to_string();
        assert_eq!(
            q,
            format!("\"{}…\" (200 bytes in all)", "±".repeat(QUOTED_CHARS))
        );
    }

    #[test]
    fn exact_reads_back_bit_for_bit_and_stays_short_at_extremes() {
        assert_eq!(Exact(0.1 + 0.2).to_string(), "0.30000000000000004");
        assert_eq!(Exact(1e-3).to_string(), "0.001");
        assert_eq!(Exact(1e12).to_string(), "1e12");
        assert_eq!(Exact(1.5e12 + 0.25).to_string(), "1.50000000000025e12");
        assert_eq!(Exact(1e300).to_string(), "1e300");
        assert_eq!(Exact(-2.5e-7).to_string(), "-2.5e-7");
        let mut x = 1.0e-300_f64;
        while x < 1e300 {
            for v in [x, -x * 1.2345678901234] {
                let t = Exact(v).to_string();
                assert_eq!(t.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{t}");
                assert!(t.len() <= 25, "{t}");
            }
            x *= 13.7;
        }
    }

    fn s(x: f64) -> String {
        Short(x).to_string()
    }

    #[test]
    fn positional_between_1e_minus_4_and_1e6() {
        assert_eq!(s(0.0175), "0.0175");
        assert_eq!(s(44.4), "44.4");
        assert_eq!(s(-44.4), "-44.4");
        assert_eq!(s(std::f64::consts::FRAC_PI_2), "1.5708");
        assert_eq!(s(0.1 + 0.2), "0.3");
        assert_eq!(s(120.0), "120");
        assert_eq!(s(123456.0), "123456");
        assert_eq!(s(0.0001), "0.0001");
        assert_eq!(s(1.234567e-4), "0.000123457");
    }

    #[test]
    fn exponent_outside() {
        assert_eq!(s(1e300), "1e300");
        assert_eq!(s(-1e300), "-1e300");
        assert_eq!(s(1e15), "1e15");
        assert_eq!(s(1e6), "1e6");
        assert_eq!(s(999999.7), "1e6");
        assert_eq!(s(-2.5e-7), "-2.5e-7");
        assert_eq!(s(f64::MIN_POSITIVE), "2.22507e-308");
        assert_eq!(s(f64::MAX), "1.79769e308");
        assert_eq!(s(5e-324), "4.94066e-324");
    }

    #[test]
    fn special_values() {
        assert_eq!(s(0.0), "0");
        assert_eq!(s(-0.0), "-0");
        assert_eq!(s(f64::NAN), "NaN");
        assert_eq!(s(f64::INFINITY), "inf");
        assert_eq!(s(f64::NEG_INFINITY), "-inf");
    }

    #[test]
    fn never_longer_than_thirteen_characters() {
        let mut x = 1.0e-300_f64;
        while x < 1e300 {
            for v in [x, -x, x * 1.2345678901, -x * 9.87654321] {
                let t = s(v);
                assert!(t.len() <= 13, "{v:e} -> {t}");
                // The short form reads back within half a unit of its sixth digit.
                let back: f64 = t.parse().unwrap();
                assert!(((back - v) / v).abs() <= 5e-6, "{v:e} -> {t}");
            }
            x *= 7.3;
        }
    }
}
