//! Shared kernels of the 12-coordinate ANCF elements ([`super::AncfBeam`], [`super::AncfCable`]).
//!
//! Every energy density here depends on the slope $a = r'$ and the second derivative
//! $b = r''$ at one material point; both are linear in the element coordinates
//! ($a = \sum_k S'_k e_k$, $b = \sum_k S''_k e_k$), so the element force and tangent are the
//! pull-back of the point gradient and Hessian with the Hermite weights:
//! $Q_k = \sum_{gp} w\,l_0\,(S'_k g_a + S''_k g_b)$ and the same for the 3×3 Hessian blocks.
//!
//! Axial: engineering strain $\varepsilon = \|a\| - 1$. The constitutive law acts on the element
//! **mean** strain $\bar\varepsilon = l_0^{-1}\int\varepsilon\,dx$, the deviation from the mean is
//! always linear:
//! $U_a = l_0\,[\tfrac12 EA\,\overline{\varepsilon^2} - \tfrac12 EA\,\bar\varepsilon^2 + \Phi(\bar\varepsilon)]$,
//! $\Phi' = \bar N(\bar\varepsilon)$, so the local force is
//! $N(x) = EA(\varepsilon(x) - \bar\varepsilon) + \bar N(\bar\varepsilon)$. For the linear law
//! ($\bar N = EA\bar\varepsilon$) this is exactly $\tfrac12 EA\int\varepsilon^2$. For the tension-only
//! cable it means: the cable as a whole goes slack ($\bar N = 0$ for $\bar\varepsilon \le 0$), but a
//! non-uniform stretch along it stays stiff, so a slack straight cable has no free
//! "slopes scaled along the axis" mode that would drift and snap when it goes taut again. Bending: $\tfrac12 EI \kappa^2$ with
//! $\kappa^2 = \|a \times b\|^2 / \|a\|^6 = (hp - c^2)/h^3$, $h = a\cdot a$, $p = b\cdot b$, $c = a\cdot b$:
//! a rational function of $(a, b)$, smooth at zero curvature, so the tangent is exact and
//! regular for straight elements (no $\|a\times b\|$ in a denominator).

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use super::quadrature::{AXIAL_RULE, BENDING_RULE};
use super::shape::{DX_L0_POWER, DXX_L0_POWER, combine, hermite_dx, hermite_dxx};

/// 12-vector of ANCF element coordinates or forces.
pub type Vector12 = SVector<f64, 12>;
/// 12×12 ANCF element matrix.
pub type Matrix12 = SMatrix<f64, 12, 12>;

/// Constitutive law of the axial force as a function of engineering strain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum AxialLaw {
    /// $N = EA\,\varepsilon$ in tension and compression.
    Linear { ea: f64 },
    /// Mean force $\bar N = EA\,\bar\varepsilon$ for $\bar\varepsilon > 0$, $r\,EA\,\bar\varepsilon$ otherwise.
    TensionOnly { ea: f64, compression_ratio: f64 },
    /// The tension-only law on its slack branch whatever the strain: mean force
    /// $r\,EA\,\bar\varepsilon$ (the linearised model's slack dropper, evaluated at its taut state).
    Slack { ea: f64, compression_ratio: f64 },
}

impl AxialLaw {
    /// $EA$ of the deviation from the mean strain.
    fn ea(self) -> f64 {
        match self {
            AxialLaw::Linear { ea }
            | AxialLaw::TensionOnly { ea, .. }
            | AxialLaw::Slack { ea, .. } => ea,
        }
    }
    /// Axial stiffness $dN/d\varepsilon$ at strain `strain`.
    fn stiffness(self, strain: f64) -> f64 {
        match self {
            AxialLaw::Linear { ea } => ea,
            AxialLaw::TensionOnly {
                ea,
                compression_ratio,
            } => {
                if strain > 0.0 {
                    ea
                } else {
                    compression_ratio * ea
                }
            }
            AxialLaw::Slack {
                ea,
                compression_ratio,
            } => compression_ratio * ea,
        }
    }
    /// Axial force $N(\varepsilon)$ (N, tension positive).
    pub(crate) fn force(self, strain: f64) -> f64 {
        self.stiffness(strain) * strain
    }
    /// Energy density per unit unstrained length $\int_0^\varepsilon N\,d\varepsilon$ (J/m).
    fn energy(self, strain: f64) -> f64 {
        0.5 * self.stiffness(strain) * strain * strain
    }
}

/// Consistent mass matrix $\rho A \int_0^{l_0} S^\top S\,dx$ (exact, closed form).
pub(crate) fn consistent_mass(rho_a: f64, l0: f64) -> Matrix12 {
    let l = l0;
    let c = [
        [13.0 / 35.0, 11.0 * l / 210.0, 9.0 / 70.0, -13.0 * l / 420.0],
        [
            11.0 * l / 210.0,
            l * l / 105.0,
            13.0 * l / 420.0,
            -l * l / 140.0,
        ],
        [9.0 / 70.0, 13.0 * l / 420.0, 13.0 / 35.0, -11.0 * l / 210.0],
        [
            -13.0 * l / 420.0,
            -l * l / 140.0,
            -11.0 * l / 210.0,
            l * l / 105.0,
        ],
    ];
    let mut m = Matrix12::zeros();
    for (i, row) in c.iter().enumerate() {
        for (j, cij) in row.iter().enumerate() {
            for d in 0..3 {
                m[(3 * i + d, 3 * j + d)] = rho_a * l * cij;
            }
        }
    }
    m
}

/// Consistent gravity load $\rho A \int S^\top (-g\,e_z)\,dx$ for gravity `g` (m/s², > 0, along −z).
pub(crate) fn gravity(rho_a: f64, l0: f64, g: f64) -> Vector12 {
    let w = rho_a * l0 * g;
    let mut q = Vector12::zeros();
    q[2] = -0.5 * w;
    q[5] = -w * l0 / 12.0;
    q[8] = -0.5 * w;
    q[11] = w * l0 / 12.0;
    q
}

/// $\partial/\partial l_0$ of [`gravity`].
pub(crate) fn d_gravity_d_l0(rho_a: f64, l0: f64, g: f64) -> Vector12 {
    let w = rho_a * g;
    let mut q = Vector12::zeros();
    q[2] = -0.5 * w;
    q[5] = -w * l0 / 6.0;
    q[8] = -0.5 * w;
    q[11] = w * l0 / 6.0;
    q
}

/// Engineering strain $\|r'\| - 1$ at $\xi$.
pub(crate) fn strain_at(e: &Vector12, xi: f64, l0: f64) -> f64 {
    combine(&hermite_dx(xi, l0), e).norm() - 1.0
}

/// Mean engineering strain $\bar\varepsilon$ over the axial rule.
pub(crate) fn mean_strain(e: &Vector12, l0: f64) -> f64 {
    AXIAL_RULE
        .iter()
        .map(|&(xi, w)| w * strain_at(e, xi, l0))
        .sum()
}

/// Local axial force $N(\xi) = EA(\varepsilon(\xi) - \bar\varepsilon) + \bar N(\bar\varepsilon)$.
pub(crate) fn axial_force_at(law: AxialLaw, e: &Vector12, xi: f64, l0: f64) -> f64 {
    let mean = mean_strain(e, l0);
    law.ea() * (strain_at(e, xi, l0) - mean) + law.force(mean)
}

/// Mean axial force $\bar N(\bar\varepsilon)$ (the force a dropper carries).
pub(crate) fn mean_axial_force(law: AxialLaw, e: &Vector12, l0: f64) -> f64 {
    law.force(mean_strain(e, l0))
}

/// Kinematics of one axial Gauss point.
#[derive(Clone, Copy)]
struct AxialPoint {
    weight: f64,
    s1: [f64; 4],
    norm: f64,
    strain: f64,
    t: Vector3<f64>,
}

/// Gradient $(g_a, g_b)$ and Hessian blocks of $\tfrac12 EI \kappa^2$ at one point.
struct BendingPoint {
    energy: f64,
    grad_a: Vector3<f64>,
    grad_b: Vector3<f64>,
    h_aa: Matrix3<f64>,
    /// $\partial^2\psi / \partial a\,\partial b$ (rows $a$, columns $b$).
    h_ab: Matrix3<f64>,
    h_bb: Matrix3<f64>,
}

/// Energy and gradient $(g_a, g_b)$ of $\tfrac12 EI \kappa^2$ at one point: the force-only
/// part of [`bending_point`] (same formulas, so forces agree bit for bit), without the
/// Hessian blocks that modified-Newton iterations on a reused factorisation do not need.
fn bending_gradient(
    ei: f64,
    a: &Vector3<f64>,
    b: &Vector3<f64>,
) -> (f64, Vector3<f64>, Vector3<f64>) {
    let h = a.dot(a);
    let p = b.dot(b);
    let c = a.dot(b);
    let f = h * p - c * c;
    let w = h.powi(-3);
    let fa = 2.0 * p * a - 2.0 * c * b;
    let fb = 2.0 * h * b - 2.0 * c * a;
    let wa = -6.0 * h.powi(-4) * a;
    let s = 0.5 * ei;
    (s * f * w, s * (w * fa + f * wa), s * (w * fb))
}

fn bending_point(ei: f64, a: &Vector3<f64>, b: &Vector3<f64>) -> BendingPoint {
    let h = a.dot(a);
    let p = b.dot(b);
    let c = a.dot(b);
    let f = h * p - c * c; // |a x b|^2
    let w = h.powi(-3);
    let id = Matrix3::identity();
    let fa = 2.0 * p * a - 2.0 * c * b;
    let fb = 2.0 * h * b - 2.0 * c * a;
    let f_aa = 2.0 * p * id - 2.0 * b * b.transpose();
    let f_bb = 2.0 * h * id - 2.0 * a * a.transpose();
    let f_ab = 4.0 * a * b.transpose() - 2.0 * b * a.transpose() - 2.0 * c * id;
    let wa = -6.0 * h.powi(-4) * a;
    let w_aa = -6.0 * h.powi(-4) * id + 48.0 * h.powi(-5) * a * a.transpose();
    let s = 0.5 * ei;
    BendingPoint {
        energy: s * f * w,
        grad_a: s * (w * fa + f * wa),
        grad_b: s * (w * fb),
        h_aa: s * (w * f_aa + fa * wa.transpose() + wa * fa.transpose() + f * w_aa),
        h_ab: s * (w * f_ab + wa * fb.transpose()),
        h_bb: s * (w * f_bb),
    }
}

/// What to evaluate in [`evaluate`].
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum Want {
    Force,
    ForceAndTangent,
    DForceDL0,
}

/// Result of [`evaluate`]; fields not asked for stay zero.
pub(crate) struct Evaluation {
    pub energy: f64,
    pub force: Vector12,
    pub tangent: Matrix12,
    pub d_force_d_l0: Vector12,
}

fn add_block(m: &mut Matrix12, i: usize, j: usize, block: &Matrix3<f64>) {
    let mut view = m.fixed_view_mut::<3, 3>(3 * i, 3 * j);
    view += block;
}

fn add_vec(v: &mut Vector12, i: usize, x: &Vector3<f64>) {
    let mut view = v.fixed_rows_mut::<3>(3 * i);
    view += x;
}

/// $\xi$-polynomials of the slope weights at the points of `rule`, with the $l_0$ powers
/// taken out: $S'_1 = p_1/l_0 = -S'_3$, $S'_2 = p_2$, $S'_4 = p_4$ (see [`hermite_dx`]).
const fn slope_polynomials<const N: usize>(rule: &[(f64, f64)]) -> [[f64; 3]; N] {
    let mut out = [[0.0; 3]; N];
    let mut i = 0;
    while i < N {
        let xi = rule[i].0;
        let xi2 = xi * xi;
        out[i] = [
            6.0 * xi2 - 6.0 * xi,
            1.0 - 4.0 * xi + 3.0 * xi2,
            -2.0 * xi + 3.0 * xi2,
        ];
        i += 1;
    }
    out
}

/// Slope polynomials at the axial points.
const AXIAL_SLOPE: [[f64; 3]; 5] = slope_polynomials::<5>(AXIAL_RULE);
/// Slope polynomials at the bending points.
const BENDING_SLOPE: [[f64; 3]; 3] = slope_polynomials::<3>(BENDING_RULE);
/// Curvature polynomials at the bending points, $l_0$ powers taken out:
/// $S''_1 = q_1/l_0^2 = -S''_3$, $S''_2 = q_2/l_0$, $S''_4 = q_4/l_0$ (see [`hermite_dxx`]).
const BENDING_CURVATURE: [[f64; 3]; 3] = {
    let mut out = [[0.0; 3]; 3];
    let mut i = 0;
    while i < 3 {
        let xi = BENDING_RULE[i].0;
        out[i] = [12.0 * xi - 6.0, 6.0 * xi - 4.0, 6.0 * xi - 2.0];
        i += 1;
    }
    out
};

/// Internal force $Q = \partial U/\partial e$ only: the force of [`evaluate`] (equal to
/// rounding, ~1e-15 relative) without the energy, the tangent and the bending Hessian — the
/// element kernel of modified-Newton iterations, called ~3 times per step for every element.
///
/// Cheaper arrangement of the same sums: the Hermite weights of $r_A$ and $r_B$ are opposite
/// ($S'_3 = -S'_1$, $S''_3 = -S''_1$), so slopes and curvatures combine the chord
/// $r_A - r_B$ and the two nodal slopes only, and the force on $r_B$ is minus that on $r_A$;
/// the $\xi$-polynomials of the weights are constants of the rules, $l_0$ enters through one
/// reciprocal, and each point needs one division ($N/\|a\|$, $1/h$).
pub(crate) fn internal_force(law: AxialLaw, ei: f64, l0: f64, e: &Vector12) -> Vector12 {
    let inv_l0 = 1.0 / l0;
    let chord = Vector3::new(e[0] - e[6], e[1] - e[7], e[2] - e[8]);
    let slope_a = Vector3::new(e[3], e[4], e[5]);
    let slope_b = Vector3::new(e[9], e[10], e[11]);
    let ea = law.ea();
    let mut a = [Vector3::zeros(); 5];
    let mut norm = [0.0; 5];
    let mut mean = 0.0;
    for i in 0..5 {
        let [p1, p2, p4] = AXIAL_SLOPE[i];
        a[i] = (p1 * inv_l0) * chord + p2 * slope_a + p4 * slope_b;
        norm[i] = a[i].norm();
        mean += AXIAL_RULE[i].1 * (norm[i] - 1.0);
    }
    let mean_force = law.force(mean);
    // Q_A = sum w p1 g, Q_A' = l0 sum w p2 g, Q_B' = l0 sum w p4 g with g = N a / |a|.
    let mut q_a = Vector3::zeros();
    let mut q_slope_a = Vector3::zeros();
    let mut q_slope_b = Vector3::zeros();
    for i in 0..5 {
        let n = ea * ((norm[i] - 1.0) - mean) + mean_force;
        let g = (AXIAL_RULE[i].1 * n / norm[i]) * a[i];
        let [p1, p2, p4] = AXIAL_SLOPE[i];
        q_a += p1 * g;
        q_slope_a += p2 * g;
        q_slope_b += p4 * g;
    }
    q_slope_a *= l0;
    q_slope_b *= l0;
    if ei != 0.0 {
        let inv_l0_sq = inv_l0 * inv_l0;
        for j in 0..3 {
            let [p1, p2, p4] = BENDING_SLOPE[j];
            let [c1, c2, c4] = BENDING_CURVATURE[j];
            let a = (p1 * inv_l0) * chord + p2 * slope_a + p4 * slope_b;
            let b = (c1 * inv_l0_sq) * chord + (c2 * inv_l0) * slope_a + (c4 * inv_l0) * slope_b;
            let h = a.dot(&a);
            let p = b.dot(&b);
            let c = a.dot(&b);
            let inv_h = 1.0 / h;
            let f = h * p - c * c;
            // Gradient of EI/2 (h p - c^2)/h^3, times the weight.
            let s = BENDING_RULE[j].1 * ei * inv_h * inv_h * inv_h;
            let grad_a = s * ((p - 3.0 * f * inv_h) * a - c * b);
            let grad_b = s * (h * b - c * a);
            // w l0 (S' g_a + S'' g_b) with the l0 powers of the weights.
            q_a += p1 * grad_a + (c1 * inv_l0) * grad_b;
            q_slope_a += (p2 * l0) * grad_a + c2 * grad_b;
            q_slope_b += (p4 * l0) * grad_a + c4 * grad_b;
        }
    }
    let mut force = Vector12::zeros();
    force.fixed_rows_mut::<3>(0).copy_from(&q_a);
    force.fixed_rows_mut::<3>(3).copy_from(&q_slope_a);
    force.fixed_rows_mut::<3>(6).copy_from(&(-q_a));
    force.fixed_rows_mut::<3>(9).copy_from(&q_slope_b);
    force
}

/// Integrates the axial and bending energies of one element.
// `k`, `m` index the four nodal blocks and several parallel weight arrays at once.
#[allow(clippy::needless_range_loop)]
pub(crate) fn evaluate(law: AxialLaw, ei: f64, l0: f64, e: &Vector12, want: Want) -> Evaluation {
    let mut out = Evaluation {
        energy: 0.0,
        force: Vector12::zeros(),
        tangent: Matrix12::zeros(),
        d_force_d_l0: Vector12::zeros(),
    };
    let ea = law.ea();
    let points: [AxialPoint; 5] = std::array::from_fn(|i| {
        let (xi, weight) = AXIAL_RULE[i];
        let s1 = hermite_dx(xi, l0);
        let a = combine(&s1, e);
        let norm = a.norm();
        AxialPoint {
            weight,
            s1,
            norm,
            strain: norm - 1.0,
            t: a / norm,
        }
    });
    let mean: f64 = points.iter().map(|p| p.weight * p.strain).sum();
    let mean_force = law.force(mean);
    let mean_stiffness = law.stiffness(mean);
    let mean_square: f64 = points.iter().map(|p| p.weight * p.strain * p.strain).sum();
    out.energy += l0 * (0.5 * ea * (mean_square - mean * mean) + law.energy(mean));
    let local_force = |p: &AxialPoint| ea * (p.strain - mean) + mean_force;
    for p in &points {
        let n = local_force(p);
        for k in 0..4 {
            add_vec(&mut out.force, k, &(p.weight * l0 * p.s1[k] * n * p.t));
        }
    }
    match want {
        Want::Force => {}
        Want::ForceAndTangent => {
            let mut mean_gradient = [Vector3::zeros(); 4];
            for p in &points {
                let n = local_force(p);
                let tt = p.t * p.t.transpose();
                let hess = ea * tt + (n / p.norm) * (Matrix3::identity() - tt);
                let wl = p.weight * l0;
                for k in 0..4 {
                    mean_gradient[k] += p.weight * p.s1[k] * p.t;
                    for m in 0..4 {
                        add_block(&mut out.tangent, k, m, &(wl * p.s1[k] * p.s1[m] * hess));
                    }
                }
            }
            // The mean strain follows the law's stiffness instead of EA: a rank-one term.
            let c = l0 * (mean_stiffness - ea);
            if c != 0.0 {
                for k in 0..4 {
                    for m in 0..4 {
                        let block = c * mean_gradient[k] * mean_gradient[m].transpose();
                        add_block(&mut out.tangent, k, m, &block);
                    }
                }
            }
        }
        Want::DForceDL0 => {
            let mut d_strain = [0.0; 5];
            let mut d_t = [Vector3::zeros(); 5];
            let mut ds1 = [[0.0; 4]; 5];
            for (i, p) in points.iter().enumerate() {
                ds1[i] = std::array::from_fn(|k| -DX_L0_POWER[k] * p.s1[k] / l0);
                let da = combine(&ds1[i], e);
                d_strain[i] = p.t.dot(&da);
                d_t[i] = (da - p.t * d_strain[i]) / p.norm;
            }
            let d_mean: f64 = points
                .iter()
                .zip(&d_strain)
                .map(|(p, d)| p.weight * d)
                .sum();
            for (i, p) in points.iter().enumerate() {
                let n = local_force(p);
                let dn = ea * (d_strain[i] - d_mean) + mean_stiffness * d_mean;
                let wl = p.weight * l0;
                for k in 0..4 {
                    let term = p.weight * p.s1[k] * n * p.t
                        + wl * (ds1[i][k] * n * p.t + p.s1[k] * (dn * p.t + n * d_t[i]));
                    add_vec(&mut out.d_force_d_l0, k, &term);
                }
            }
        }
    }
    if ei == 0.0 {
        return out;
    }
    for &(xi, weight) in BENDING_RULE {
        let s1 = hermite_dx(xi, l0);
        let s2 = hermite_dxx(xi, l0);
        let a = combine(&s1, e);
        let b = combine(&s2, e);
        let wl = weight * l0;
        if want == Want::Force {
            let (energy, grad_a, grad_b) = bending_gradient(ei, &a, &b);
            out.energy += wl * energy;
            for k in 0..4 {
                add_vec(&mut out.force, k, &(wl * (s1[k] * grad_a + s2[k] * grad_b)));
            }
            continue;
        }
        let bp = bending_point(ei, &a, &b);
        out.energy += wl * bp.energy;
        for k in 0..4 {
            add_vec(
                &mut out.force,
                k,
                &(wl * (s1[k] * bp.grad_a + s2[k] * bp.grad_b)),
            );
        }
        match want {
            Want::Force => {}
            Want::ForceAndTangent => {
                let h_ba = bp.h_ab.transpose();
                for k in 0..4 {
                    for m in 0..4 {
                        let block = s1[k] * s1[m] * bp.h_aa
                            + s1[k] * s2[m] * bp.h_ab
                            + s2[k] * s1[m] * h_ba
                            + s2[k] * s2[m] * bp.h_bb;
                        add_block(&mut out.tangent, k, m, &(wl * block));
                    }
                }
            }
            Want::DForceDL0 => {
                let ds1: [f64; 4] = std::array::from_fn(|k| -DX_L0_POWER[k] * s1[k] / l0);
                let ds2: [f64; 4] = std::array::from_fn(|k| -DXX_L0_POWER[k] * s2[k] / l0);
                let da = combine(&ds1, e);
                let db = combine(&ds2, e);
                let dga = bp.h_aa * da + bp.h_ab * db;
                let dgb = bp.h_ab.transpose() * da + bp.h_bb * db;
                for k in 0..4 {
                    let term = weight * (s1[k] * bp.grad_a + s2[k] * bp.grad_b)
                        + wl * (ds1[k] * bp.grad_a
                            + ds2[k] * bp.grad_b
                            + s1[k] * dga
                            + s2[k] * dgb);
                    add_vec(&mut out.d_force_d_l0, k, &term);
                }
            }
        }
    }
    out
}
