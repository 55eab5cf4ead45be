//! Reference points for the static table. The numbers (seed Table 1 for the EN 50318 line)
//! live in tests/reference/seed.toml, read by the crate `contactline-reference`.

/// Reference pre-sag (m) and elasticity (m/N) at one named point (`support`, `d1`..`d9`).
pub use contactline_reference::StaticPoint as ReferencePoint;

/// Seed Table 1 for the EN 50318 reference catenary: support and droppers d1–d9 of a span.
pub fn en50318_reference() -> &'static [ReferencePoint] {
    &contactline_reference::seed().table_1.points
}
