//! Numbers in messages and tables, printed compactly: Rust's `{}` writes 1e300 as a 301-digit
//! decimal, which buries the message; [`Compact`] writes it as `1e300`. The rule is the
//! catenary's (`catenary::number`), so the host's messages and the FMU's log read alike.

pub use catenary::number::Compact;

/// A value as short as it is exact, in [`Compact`] form (for ids and tables).
pub fn short(value: f64) -> String {
    let text = Compact(value).to_string();
    text.strip_suffix(".0").map_or(text.clone(), str::to_string)
}
