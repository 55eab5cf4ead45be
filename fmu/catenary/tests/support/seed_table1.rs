//! Seed Table 1 (tests/reference/seed.toml) as the static table's reference points, for the
//! catenary's tests and benches (the host reads it in `host/src/reference/mod.rs`).

use catenary::analysis::ReferencePoint;

/// Support and droppers d1–d9 of a span of the EN 50318 reference catenary.
pub fn en50318_reference() -> Vec<ReferencePoint> {
    contactline_reference::seed()
        .table_1
        .points
        .iter()
        .map(|p| ReferencePoint {
            name: p.name.clone(),
            pre_sag: p.pre_sag,
            elasticity: p.elasticity,
        })
        .collect()
}
