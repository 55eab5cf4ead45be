//! Cubic Hermite shape functions of the gradient-deficient ANCF element.
//!
//! The element position field is $r(x) = \sum_k S_k(x)\, e_k$ with the four
//! 3-vectors $e = [r_A, r'_A, r_B, r'_B]$ and $x \in [0, l_0]$ the material
//! (unstrained) arc-length coordinate, $\xi = x / l_0$:
//!
//! $S_1 = 1 - 3\xi^2 + 2\xi^3$, $S_2 = l_0(\xi - 2\xi^2 + \xi^3)$,
//! $S_3 = 3\xi^2 - 2\xi^3$, $S_4 = l_0(-\xi^2 + \xi^3)$.
//!
//! Derivatives are with respect to the material coordinate $x$ (not $\xi$).
//! Entry points: [`hermite`], [`hermite_dx`], [`hermite_dxx`] for the four scalar
//! weights, [`position`] / [`slope`] to evaluate the field, [`shape_matrix`]
//! ($S$, 3×12, the Jacobian of $r(\xi)$ with respect to $e$) and
//! [`point_force`] ($S^\top F$, the consistent nodal load of a point force, used
//! for a moving contact or a point load located on an element).

use nalgebra::{SMatrix, SVector, Vector3};

/// The four Hermite weights $S_k(\xi)$ for an element of unstrained length `l0` (m).
pub fn hermite(xi: f64, l0: f64) -> [f64; 4] {
    let xi2 = xi * xi;
    let xi3 = xi2 * xi;
    [
        1.0 - 3.0 * xi2 + 2.0 * xi3,
        l0 * (xi - 2.0 * xi2 + xi3),
        3.0 * xi2 - 2.0 * xi3,
        l0 * (-xi2 + xi3),
    ]
}

/// First derivatives $\partial S_k / \partial x$ (1/m for $S_1, S_3$; dimensionless for $S_2, S_4$).
pub fn hermite_dx(xi: f64, l0: f64) -> [f64; 4] {
    let xi2 = xi * xi;
    let d1 = (6.0 * xi2 - 6.0 * xi) / l0;
    [d1, 1.0 - 4.0 * xi + 3.0 * xi2, -d1, -2.0 * xi + 3.0 * xi2]
}

/// Second derivatives $\partial^2 S_k / \partial x^2$.
pub fn hermite_dxx(xi: f64, l0: f64) -> [f64; 4] {
    let d1 = (12.0 * xi - 6.0) / (l0 * l0);
    [d1, (6.0 * xi - 4.0) / l0, -d1, (6.0 * xi - 2.0) / l0]
}

/// Powers of $l_0$ in the weights of [`hermite_dx`]: $\partial S'_k/\partial l_0 = -p_k S'_k / l_0$.
pub(crate) const DX_L0_POWER: [f64; 4] = [1.0, 0.0, 1.0, 0.0];
/// Powers of $l_0$ in the weights of [`hermite_dxx`]: $\partial S''_k/\partial l_0 = -p_k S''_k / l_0$.
pub(crate) const DXX_L0_POWER: [f64; 4] = [2.0, 1.0, 2.0, 1.0];

/// Combination $\sum_k w_k e_k$ of the four nodal 3-vectors of `e` with weights `w`.
pub(crate) fn combine(w: &[f64; 4], e: &SVector<f64, 12>) -> Vector3<f64> {
    let mut r = Vector3::zeros();
    for (k, wk) in w.iter().enumerate() {
        r += *wk * e.fixed_rows::<3>(3 * k);
    }
    r
}

/// Position $r(\xi)$ (m) of the element with coordinates `e` at $\xi \in [0, 1]$.
pub fn position(e: &SVector<f64, 12>, xi: f64, l0: f64) -> Vector3<f64> {
    combine(&hermite(xi, l0), e)
}

/// Slope $r'(\xi) = \partial r / \partial x$; its norm is the stretch (deformed / unstrained length).
pub fn slope(e: &SVector<f64, 12>, xi: f64, l0: f64) -> Vector3<f64> {
    combine(&hermite_dx(xi, l0), e)
}

/// Shape matrix $S(\xi) = [S_1 I_3, S_2 I_3, S_3 I_3, S_4 I_3]$ (3×12), $r = S e$.
pub fn shape_matrix(xi: f64, l0: f64) -> SMatrix<f64, 3, 12> {
    let w = hermite(xi, l0);
    let mut s = SMatrix::<f64, 3, 12>::zeros();
    for (k, wk) in w.iter().enumerate() {
        for i in 0..3 {
            s[(i, 3 * k + i)] = *wk;
        }
    }
    s
}

/// Consistent generalised force $S(\xi)^\top F$ of a point force `force` (N) applied at $\xi$.
///
/// Add it to the external force vector of the element; for a penalty contact of
/// stiffness $k$ in direction $n$ the matching tangent term is $k\,S^\top n n^\top S$.
pub fn point_force(xi: f64, l0: f64, force: &Vector3<f64>) -> SVector<f64, 12> {
    let w = hermite(xi, l0);
    let mut q = SVector::<f64, 12>::zeros();
    for (k, wk) in w.iter().enumerate() {
        q.fixed_rows_mut::<3>(3 * k).copy_from(&(*wk * force));
    }
    q
}

/// Coordinates of a straight element from `r_a` to `r_b` of unstrained length `l0`:
/// both slopes are $(r_B - r_A)/l_0$, so the stretch is $\|r_B - r_A\| / l_0$ everywhere.
pub fn straight_coordinates(r_a: &Vector3<f64>, r_b: &Vector3<f64>, l0: f64) -> SVector<f64, 12> {
    let slope = (r_b - r_a) / l0;
    let mut e = SVector::<f64, 12>::zeros();
    e.fixed_rows_mut::<3>(0).copy_from(r_a);
    e.fixed_rows_mut::<3>(3).copy_from(&slope);
    e.fixed_rows_mut::<3>(6).copy_from(r_b);
    e.fixed_rows_mut::<3>(9).copy_from(&slope);
    e
}
