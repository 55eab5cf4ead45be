//! Numbers in messages and tables, printed compactly: Rust's `{}` writes 1e300 as a 301-digit
//! decimal, which buries the message; [`Compact`] writes it as `1e300`.

use std::fmt;

/// `{}` of an `f64`, in exponent form below 1e-5 and from 1e15 on (`1e300`, `1.5e-7`);
/// shortest round-trip digits either way.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compact(pub f64);

impl fmt::Display for Compact {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        let magnitude = v.abs();
        if v.is_finite() && v != 0.0 && !(1e-5..1e15).contains(&magnitude) {
            write!(f, "{v:e}")
        } else {
            write!(f, "{v}")
        }
    }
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
}
