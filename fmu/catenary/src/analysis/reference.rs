//! Static reference of the EN 50318 reference catenary: seed Table 1, "Benchmark" column
//! (Yang et al. 2021, Shock and Vibration 2021:9922404, quoting Bruni et al. 2015);
//! shared/reference/en50318.toml `[benchmark.static]`, status `seed` / `cross-checked`.

/// Reference pre-sag and elasticity at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferencePoint {
    /// `support`, `d1`..`d9`.
    pub name: &'static str,
    /// Pre-sag (m).
    pub pre_sag: f64,
    /// Elasticity (m/N).
    pub elasticity: f64,
}

/// Support and droppers d1–d9 of a span (symmetric about midspan).
pub const EN50318_REFERENCE: [ReferencePoint; 10] = [
    ReferencePoint {
        name: "support",
        pre_sag: 0.0,
        elasticity: 0.206e-3,
    },
    ReferencePoint {
        name: "d1",
        pre_sag: 0.0,
        elasticity: 0.165e-3,
    },
    ReferencePoint {
        name: "d2",
        pre_sag: 0.024,
        elasticity: 0.273e-3,
    },
    ReferencePoint {
        name: "d3",
        pre_sag: 0.041,
        elasticity: 0.345e-3,
    },
    ReferencePoint {
        name: "d4",
        pre_sag: 0.052,
        elasticity: 0.388e-3,
    },
    ReferencePoint {
        name: "d5",
        pre_sag: 0.055,
        elasticity: 0.400e-3,
    },
    ReferencePoint {
        name: "d6",
        pre_sag: 0.052,
        elasticity: 0.388e-3,
    },
    ReferencePoint {
        name: "d7",
        pre_sag: 0.041,
        elasticity: 0.345e-3,
    },
    ReferencePoint {
        name: "d8",
        pre_sag: 0.024,
        elasticity: 0.273e-3,
    },
    ReferencePoint {
        name: "d9",
        pre_sag: 0.0,
        elasticity: 0.165e-3,
    },
];
