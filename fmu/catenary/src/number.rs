//! Numbers in messages, printed compactly: Rust's `{}` writes 1e300 as a 301-digit decimal,
//! which buries the message a host shows from the FMU log; [`Compact`] writes `1e300`.
//! The host writes its own messages with it too (`host/src/number.rs`).

use std::fmt;

/// `{}` of an `f64`, in exponent form below 1e-5 and from 1e15 on (`1e300`, `1.5e-7`); a
/// precision is honoured in both forms (`{:.1}` of 3.6e300 writes `3.6e300`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compact(pub f64);

impl fmt::Display for Compact {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        let extreme = v.is_finite() && v != 0.0 && !(1e-5..1e15).contains(&v.abs());
        match (extreme, f.precision()) {
            (true, Some(digits)) => write!(f, "{v:.digits$e}"),
            (true, None) => write!(f, "{v:e}"),
            (false, Some(digits)) => write!(f, "{v:.digits$}"),
            (false, None) => write!(f, "{v}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Compact;

    #[test]
    fn message_numbers_keep_their_digits_and_extreme_ones_take_an_exponent() {
        assert_eq!(Compact(277.5).to_string(), "277.5");
        assert_eq!(Compact(1e300).to_string(), "1e300");
        assert_eq!(Compact(-2.5e-300).to_string(), "-2.5e-300");
        assert_eq!(Compact(f64::NAN).to_string(), "NaN");
        assert_eq!(format!("{:.1}", Compact(3.6e300)), "3.6e300");
        assert_eq!(format!("{:.2}", Compact(127.664)), "127.66");
    }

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
