//! A number in the short form error messages use: at most six significant digits, plain
//! between 10⁻³ and 10⁶ ("0.05", "360", "-1.5"), `{:e}`-style outside ("1e15", "1e300",
//! "-2.99e7", "1e-9"); so a message never carries the 300 digits `{}` writes for 1e300.

use std::fmt;

/// `x` in short form when displayed (`format!("{}", Short(1e15))` is "1e15").
#[derive(Debug, Clone, Copy)]
pub struct Short(pub f64);

impl fmt::Display for Short {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if !x.is_finite() || x == 0.0 {
            // "NaN", "inf", "-inf", "0", "-0".
            return write!(f, "{x}");
        }
        let e = format!("{x:.5e}");
        let (mantissa, exponent) = e.split_once('e').unwrap_or((&e, "0"));
        let exp: i32 = exponent.parse().unwrap_or(0);
        if (-3..6).contains(&exp) {
            // Six significant digits as a plain decimal, trailing zeros dropped.
            let decimals = (5 - exp).max(0) as usize;
            let plain = format!("{x:.decimals$}");
            return f.write_str(trim_zeros(&plain));
        }
        write!(f, "{}e{exp}", trim_zeros(mantissa))
    }
}

/// "1.50000" → "1.5", "2.00000" → "2", "360" → "360".
fn trim_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::Short;

    #[test]
    fn short_forms() {
        for (x, shown) in [
            (1e15, "1e15"),
            (1e300, "1e300"),
            (-29861614.2400632, "-2.98616e7"),
            (1e-9, "1e-9"),
            (0.05, "0.05"),
            (0.1 + 0.2, "0.3"),
            (360.0, "360"),
            (-1.5, "-1.5"),
            (999999.0, "999999"),
            (1e6, "1e6"),
            (0.001, "0.001"),
            (0.0, "0"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
            (f64::MAX, "1.79769e308"),
            (5e-324, "4.94066e-324"),
        ] {
            assert_eq!(Short(x).to_string(), shown, "{x:e}");
        }
    }
}
