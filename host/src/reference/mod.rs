//! Reference data the host compares with that the physics crates do not hold: seed Table 1
//! of the EN 50318 line for the static table (`contactline statics`, `contactline validate`),
//! read from tests/reference/seed.toml (crate `contactline-reference`).

use std::sync::OnceLock;

use catenary::analysis::ReferencePoint;

/// Seed Table 1 for the EN 50318 reference catenary: support and droppers d1–d9 of a span, as
/// the reference points of [`catenary::analysis::StaticAnalysis::table`].
pub fn en50318_reference() -> &'static [ReferencePoint] {
    static POINTS: OnceLock<Vec<ReferencePoint>> = OnceLock::new();
    POINTS.get_or_init(|| {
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
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_table_1_has_the_support_and_nine_droppers_with_their_numbers() {
        let points = en50318_reference();
        let names: Vec<&str> = points.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "support", "d1", "d2", "d3", "d4", "d5", "d6", "d7", "d8", "d9"
            ]
        );
        let data = &contactline_reference::seed().table_1.points;
        for (point, row) in points.iter().zip(data) {
            assert_eq!(
                (point.pre_sag, point.elasticity),
                (row.pre_sag, row.elasticity)
            );
        }
    }
}
