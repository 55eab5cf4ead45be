//! Reference points for the static table: what a caller compares a span with (the host reads
//! seed Table 1 of the EN 50318 line from tests/reference/seed.toml; this crate holds no
//! reference numbers).

/// Reference pre-sag (m) and elasticity (m/N) at one named point (`support`, `d1`..`d9`).
#[derive(Debug, Clone, PartialEq)]
pub struct ReferencePoint {
    /// `support`, `d1`..`d9`: matched with the span's point names.
    pub name: String,
    /// Pre-sag, m.
    pub pre_sag: f64,
    /// Elasticity, m/N.
    pub elasticity: f64,
}
