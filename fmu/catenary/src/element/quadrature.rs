//! Gauss–Legendre rules on $[0, 1]$ as `const` arrays of `(point, weight)`.
//!
//! The weights sum to 1; integrate over an element of length $l_0$ as
//! $\int_0^{l_0} f\,dx \approx l_0 \sum_i w_i f(\xi_i)$. A rule with $n$ points is
//! exact for polynomials of degree $2n - 1$.

/// One Gauss point and its weight on $[0, 1]$.
pub type GaussPoint = (f64, f64);

/// 2-point rule (exact to degree 3).
pub const GAUSS_2: [GaussPoint; 2] = [
    (0.211_324_865_405_187_1, 0.5),
    (0.788_675_134_594_812_9, 0.5),
];

/// 3-point rule (exact to degree 5); used for the bending energy.
pub const GAUSS_3: [GaussPoint; 3] = [
    (0.112_701_665_379_258_3, 5.0 / 18.0),
    (0.5, 8.0 / 18.0),
    (0.887_298_334_620_741_7, 5.0 / 18.0),
];

/// 4-point rule (exact to degree 7).
pub const GAUSS_4: [GaussPoint; 4] = [
    (0.069_431_844_202_973_71, 0.173_927_422_568_726_93),
    (0.330_009_478_207_571_9, 0.326_072_577_431_273_07),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_07),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_93),
];

/// 5-point rule (exact to degree 9); used for the axial energy.
pub const GAUSS_5: [GaussPoint; 5] = [
    (0.046_910_077_030_668_0, 0.118_463_442_528_094_54),
    (0.230_765_344_947_158_45, 0.239_314_335_249_683_24),
    (0.5, 0.284_444_444_444_444_44),
    (0.769_234_655_052_841_5, 0.239_314_335_249_683_24),
    (0.953_089_922_969_332, 0.118_463_442_528_094_54),
];

/// Rule used for the axial (membrane) energy of the ANCF elements.
pub const AXIAL_RULE: &[GaussPoint] = &GAUSS_5;
/// Rule used for the bending energy of the ANCF elements.
pub const BENDING_RULE: &[GaussPoint] = &GAUSS_3;
