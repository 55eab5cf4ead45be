//! Numbers in messages and tables, printed compactly: Rust's `{}` writes 1e300 as a 301-digit
//! decimal, which buries the message; [`Compact`] writes it as `1e300`.

use std::fmt;

/// `{}` of an `f64`, in exponent form below 1e-5 and from 1e15 on (`1e300`, `1.5e-7`);
/// shortest round-trip digits either way. A precision is honoured: `{:.2}` writes `355.56`, or
/// `2.25e301` where `{:.2}` of the `f64` would write 302 digits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compact(pub f64);

impl fmt::Display for Compact {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        let magnitude = v.abs();
        let extreme = v.is_finite() && v != 0.0 && !(1e-5..1e15).contains(&magnitude);
        match (extreme, f.precision()) {
            (true, Some(digits)) => write!(f, "{v:.digits$e}"),
            (true, None) => write!(f, "{v:e}"),
            (false, Some(digits)) => write!(f, "{v:.digits$}"),
            (false, None) => write!(f, "{v}"),
        }
    }
}

/// A value as short as it is exact, in [`Compact`] form (for ids and tables).
pub fn short(value: f64) -> String {
    let text = Compact(value).to_string();
    text.strip_suffix(".0").map_or(text.clone(), str::to_string)
}

#[cfg(test)]
mod tests {
    use super::Compact;

    #[test]
    fn ordinary_numbers_print_as_with_display_and_extreme_ones_with_an_exponent() {
        let cases = [
            (14000.0, "14000"),
            (0.001, "0.001"),
            (-5.0, "-5"),
            (0.0, "0"),
            (1e15, "1e15"),
            (1e308, "1e308"),
            (-2.5e-300, "-2.5e-300"),
            (123_456_789_012_345.0, "123456789012345"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
        ];
        for (value, text) in cases {
            assert_eq!(Compact(value).to_string(), text, "{value:e}");
        }
    }

    #[test]
    fn a_precision_is_honoured_in_both_forms() {
        assert_eq!(format!("{:.2}", Compact(355.555_6)), "355.56");
        assert_eq!(format!("{:.4}", Compact(2.25e301)), "2.2500e301");
        assert_eq!(format!("{:.1}", Compact(-3e-9)), "-3.0e-9");
        assert_eq!(format!("{:.1}", Compact(0.0)), "0.0");
    }
}
