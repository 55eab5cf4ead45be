//! Unit tests of the element kernels: finite-difference tangents, rigid motion, slackness,
//! mass and the exact straight-element tension.

use nalgebra::{Rotation3, SMatrix, SVector, Vector3};

use super::quadrature::{GAUSS_2, GAUSS_3, GAUSS_4, GAUSS_5, GaussPoint};
use super::shape::{
    hermite, hermite_dx, hermite_dxx, point_force, position, shape_matrix, slope,
    straight_coordinates,
};
use super::*;

/// Small deterministic generator (no dependency): uniform in [-1, 1).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
    fn vec3(&mut self) -> Vector3<f64> {
        Vector3::new(self.next(), self.next(), self.next())
    }
}

const WIRE: Section = Section {
    ea: 1.44e7,
    ei: 195.0,
    rho_a: 1.35,
};
/// Axially soft section so that the bending part dominates the tangent check.
const BENDING_DOMINATED: Section = Section {
    ea: 50.0,
    ei: 195.0,
    rho_a: 1.35,
};

/// Stretched and curved configuration: straight with stretch `1 + strain`, then slopes and
/// end point perturbed by `curve` (relative).
fn configuration(rng: &mut Lcg, l0: f64, strain: f64, curve: f64) -> Vector12 {
    let dir = rng.vec3().normalize();
    let r_a = 5.0 * rng.vec3();
    let r_b = r_a + l0 * (1.0 + strain) * dir;
    let mut e = straight_coordinates(&r_a, &r_b, l0);
    for k in [1, 3] {
        let perturbation = curve * rng.vec3();
        let mut view = e.fixed_rows_mut::<3>(3 * k);
        view += perturbation;
    }
    let end = curve * l0 * 0.1 * rng.vec3();
    let mut view = e.fixed_rows_mut::<3>(6);
    view += end;
    e
}

fn fd_jacobian<const N: usize>(
    f: impl Fn(&SVector<f64, N>) -> SVector<f64, N>,
    x: &SVector<f64, N>,
    h: f64,
) -> SMatrix<f64, N, N> {
    let mut jac = SMatrix::<f64, N, N>::zeros();
    for j in 0..N {
        let mut xp = *x;
        let mut xm = *x;
        xp[j] += h;
        xm[j] -= h;
        jac.set_column(j, &((f(&xp) - f(&xm)) / (2.0 * h)));
    }
    jac
}

fn fd_gradient<const N: usize>(
    f: impl Fn(&SVector<f64, N>) -> f64,
    x: &SVector<f64, N>,
    h: f64,
) -> SVector<f64, N> {
    SVector::<f64, N>::from_fn(|j, _| {
        let mut xp = *x;
        let mut xm = *x;
        xp[j] += h;
        xm[j] -= h;
        (f(&xp) - f(&xm)) / (2.0 * h)
    })
}

fn relative_error<const R: usize, const C: usize>(
    a: &SMatrix<f64, R, C>,
    reference: &SMatrix<f64, R, C>,
) -> f64 {
    (a - reference).amax() / reference.amax()
}

#[test]
fn gauss_rules_integrate_polynomials_exactly() {
    let rules: [(&[GaussPoint], i32); 4] =
        [(&GAUSS_2, 3), (&GAUSS_3, 5), (&GAUSS_4, 7), (&GAUSS_5, 9)];
    for (rule, degree) in rules {
        for p in 0..=degree {
            let sum: f64 = rule.iter().map(|(x, w)| w * x.powi(p)).sum();
            let exact = 1.0 / f64::from(p + 1);
            assert!(
                (sum - exact).abs() < 1e-15,
                "degree {p} of rule {}",
                rule.len()
            );
        }
    }
}

#[test]
fn hermite_derivatives_match_finite_differences_and_interpolate_nodes() {
    let l0 = 0.37;
    for &xi in &[0.0, 0.13, 0.5, 0.81, 1.0] {
        let h = 1e-6;
        let s_p = hermite(xi + h, l0);
        let s_m = hermite(xi - h, l0);
        let d = hermite_dx(xi, l0);
        let dp = hermite_dx(xi + h, l0);
        let dm = hermite_dx(xi - h, l0);
        let dd = hermite_dxx(xi, l0);
        for k in 0..4 {
            let fd = (s_p[k] - s_m[k]) / (2.0 * h * l0);
            assert!((fd - d[k]).abs() < 1e-8, "S'_{k} at {xi}");
            let fd2 = (dp[k] - dm[k]) / (2.0 * h * l0);
            assert!((fd2 - dd[k]).abs() < 1e-6, "S''_{k} at {xi}");
        }
    }
    let mut rng = Lcg(3);
    let e = Vector12::from_fn(|_, _| rng.next());
    assert!((position(&e, 0.0, l0) - e.fixed_rows::<3>(0)).norm() < 1e-15);
    assert!((position(&e, 1.0, l0) - e.fixed_rows::<3>(6)).norm() < 1e-15);
    assert!((slope(&e, 0.0, l0) - e.fixed_rows::<3>(3)).norm() < 1e-14);
    assert!((slope(&e, 1.0, l0) - e.fixed_rows::<3>(9)).norm() < 1e-14);
    let xi = 0.3;
    assert!((shape_matrix(xi, l0) * e - position(&e, xi, l0)).norm() < 1e-14);
    let force = Vector3::new(1.0, -2.0, 120.0);
    let q = point_force(xi, l0, &force);
    assert!((q - shape_matrix(xi, l0).transpose() * force).norm() < 1e-12);
    // virtual work: q . de = F . S de
    assert!((q.dot(&e) - force.dot(&position(&e, xi, l0))).abs() < 1e-12);
}

fn check_beam_tangent(section: Section, strain: f64, curve: f64, seed: u64) {
    let mut rng = Lcg(seed);
    for _ in 0..8 {
        let l0 = 0.25 + 0.5 * rng.next().abs();
        let beam = AncfBeam::try_new(section, l0).unwrap();
        let e = configuration(&mut rng, l0, strain, curve);
        let (q, k) = beam.internal_force_and_tangent(&e);
        // The force-only kernel sums the same terms in another order: equal to rounding of
        // the bending terms (each of size EI/l0^2; they cancel for a straight element).
        let scale = q.norm() + section.ei / (l0 * l0);
        assert!((q - beam.internal_force(&e)).norm() <= 1e-12 * scale);
        let k_fd = fd_jacobian(|x| beam.internal_force(x), &e, 1e-6);
        let err = relative_error(&k, &k_fd);
        assert!(
            err <= 1e-6,
            "tangent error {err:e} (strain {strain}, curve {curve})"
        );
        assert!(
            relative_error(&k, &k.transpose()) < 1e-12,
            "tangent not symmetric"
        );
        let q_fd = fd_gradient(|x| beam.strain_energy(x), &e, 1e-7);
        let err_q = (q - q_fd).amax() / q.amax().max(1e-6);
        assert!(err_q <= 1e-6, "force vs energy gradient error {err_q:e}");
    }
}

#[test]
fn beam_tangent_matches_finite_differences_stretched_and_curved() {
    check_beam_tangent(WIRE, 1.4e-3, 0.2, 1);
    check_beam_tangent(WIRE, -2e-3, 0.3, 2);
    check_beam_tangent(BENDING_DOMINATED, 1e-3, 0.2, 3);
}

#[test]
fn beam_tangent_matches_finite_differences_near_straight() {
    check_beam_tangent(WIRE, 1.4e-3, 1e-4, 4);
    check_beam_tangent(BENDING_DOMINATED, 1.4e-3, 1e-4, 5);
    check_beam_tangent(BENDING_DOMINATED, 1.4e-3, 0.0, 6);
}

#[test]
fn beam_bending_tangent_is_regular_for_a_straight_beam() {
    // A straight unstretched beam: transverse end displacement must meet EI stiffness
    // (the 12 EI / l^3 of Euler-Bernoulli for a clamped-guided end).
    let l0 = 0.5;
    let beam = AncfBeam::try_new(BENDING_DOMINATED, l0).unwrap();
    let e = straight_coordinates(&Vector3::zeros(), &Vector3::new(l0, 0.0, 0.0), l0);
    let (_, k) = beam.internal_force_and_tangent(&e);
    let expected = 12.0 * BENDING_DOMINATED.ei / l0.powi(3);
    assert!(
        (k[(8, 8)] - expected).abs() < 1e-9 * expected,
        "k_zz = {}",
        k[(8, 8)]
    );
    assert!(k.iter().all(|v| v.is_finite()));
}

#[test]
fn beam_d_internal_force_d_l0_matches_finite_differences() {
    let mut rng = Lcg(11);
    let bending_only = Section {
        ea: 1e-9,
        ..BENDING_DOMINATED
    };
    for section in [WIRE, BENDING_DOMINATED, bending_only] {
        for curve in [0.0, 1e-2, 0.2] {
            if section.ea < 1.0 && curve == 0.0 {
                continue; // no force at all: nothing to compare relative to
            }
            let l0 = 0.3;
            let e = configuration(&mut rng, l0, 1.4e-3, curve);
            let beam = AncfBeam::try_new(section, l0).unwrap();
            // l0 enters b = r'' through (r_A - r_B)/l0^2 terms that cancel to O(curve):
            // a larger step keeps the round-off of the difference quotient below 1e-7.
            let h = 1e-5;
            let plus = AncfBeam { l0: l0 + h, ..beam };
            let minus = AncfBeam { l0: l0 - h, ..beam };
            let fd = (plus.internal_force(&e) - minus.internal_force(&e)) / (2.0 * h);
            let analytic = beam.d_internal_force_d_l0(&e);
            let err = relative_error(&analytic, &fd);
            assert!(err <= 1e-6, "d/dl0 error {err:e}");
            let g_fd = (plus.gravity_force(9.81) - minus.gravity_force(9.81)) / (2.0 * h);
            assert!(relative_error(&beam.d_gravity_force_d_l0(9.81), &g_fd) < 1e-8);
        }
    }
}

#[test]
fn rigid_motion_of_a_stress_free_beam_gives_zero_force() {
    let l0 = 0.25;
    let beam = AncfBeam::try_new(WIRE, l0).unwrap();
    let r_a = Vector3::new(1.0, 2.0, 3.0);
    let e0 = straight_coordinates(&r_a, &(r_a + Vector3::new(l0, 0.0, 0.0)), l0);
    assert!(beam.internal_force(&e0).amax() < 1e-6);
    let rotation = Rotation3::from_euler_angles(0.3, -1.1, 2.0);
    let shift = Vector3::new(-4.0, 7.5, 0.2);
    let mut e = Vector12::zeros();
    for k in 0..4 {
        let v = e0.fixed_rows::<3>(3 * k).into_owned();
        let moved = if k % 2 == 0 {
            rotation * v + shift
        } else {
            rotation * v
        };
        e.fixed_rows_mut::<3>(3 * k).copy_from(&moved);
    }
    let q = beam.internal_force(&e);
    // Scale: EA times a strain of 1e-12 would be 1.4e-5 N.
    assert!(q.amax() < 1e-6, "rigid motion force {}", q.amax());
    assert!(beam.strain_energy(&e).abs() < 1e-15);
}

#[test]
fn straight_prestretched_beam_gives_exactly_ea_strain() {
    let l0 = 0.25;
    let strain = 20_000.0 / WIRE.ea;
    let beam = AncfBeam::try_new(WIRE, l0).unwrap();
    let dir = Vector3::new(3.0, -1.0, 0.5).normalize();
    let r_a = Vector3::new(0.1, 0.2, 5.3);
    let e = straight_coordinates(&r_a, &(r_a + l0 * (1.0 + strain) * dir), l0);
    for &xi in &[0.0, 0.2, 0.5, 0.77, 1.0] {
        let n = beam.axial_force(&e, xi);
        assert!((n - 20_000.0).abs() < 1e-7, "N = {n} at {xi}");
    }
    let q = beam.internal_force(&e);
    let tension = 20_000.0 * dir;
    let mut expected = Vector12::zeros();
    expected.fixed_rows_mut::<3>(0).copy_from(&(-tension));
    expected.fixed_rows_mut::<3>(6).copy_from(&tension);
    assert!((q - expected).amax() < 1e-7, "force {q}");
}

#[test]
fn bending_energy_of_a_circular_arc_is_half_ei_over_r_squared() {
    let radius = 20.0;
    let l0 = 0.5;
    let beam = AncfBeam::try_new(BENDING_DOMINATED, l0).unwrap();
    let angle = l0 / radius;
    let r_a = Vector3::new(0.0, 0.0, 0.0);
    let r_b = Vector3::new(radius * angle.sin(), 0.0, radius * (1.0 - angle.cos()));
    let mut e = Vector12::zeros();
    e.fixed_rows_mut::<3>(0).copy_from(&r_a);
    e.fixed_rows_mut::<3>(3)
        .copy_from(&Vector3::new(1.0, 0.0, 0.0));
    e.fixed_rows_mut::<3>(6).copy_from(&r_b);
    e.fixed_rows_mut::<3>(9)
        .copy_from(&Vector3::new(angle.cos(), 0.0, angle.sin()));
    let expected = 0.5 * BENDING_DOMINATED.ei * l0 / (radius * radius);
    let energy = beam.strain_energy(&e);
    // The Hermite arc is not exactly arc-length parametrised: axial energy at ea = 50 N is
    // negligible, the curvature error of a 1.4° cubic arc is well below 1 %.
    assert!(
        (energy / expected - 1.0).abs() < 1e-2,
        "{energy} vs {expected}"
    );
}

#[test]
fn mass_matrix_integrates_to_total_mass_and_matches_quadrature() {
    let l0 = 0.31;
    let beam = AncfBeam::try_new(WIRE, l0).unwrap();
    let m = beam.mass_matrix();
    let mut translation = Vector12::zeros();
    translation[2] = 1.0;
    translation[8] = 1.0;
    let total = translation.dot(&(m * translation));
    assert!(
        (total - WIRE.rho_a * l0).abs() < 1e-14,
        "total mass {total}"
    );
    let mut m_q = Matrix12::zeros();
    for &(xi, w) in &GAUSS_4 {
        let s = shape_matrix(xi, l0);
        m_q += WIRE.rho_a * l0 * w * s.transpose() * s;
    }
    assert!(relative_error(&m, &m_q) < 1e-13);
    // gravity = M times the uniform acceleration -g e_z (S1 + S3 = 1)
    let gravity = beam.gravity_force(9.81);
    assert!(((m * (-9.81 * translation)) - gravity).amax() < 1e-13);
    assert!(
        (gravity.sum() + 9.81 * WIRE.rho_a * l0).abs()
            < 1e-12 + gravity.amax() * 1e-14 + (gravity[5] + gravity[11]).abs()
    );
}

const DROPPER: Section = Section {
    ea: 2.0e5,
    ei: 1e-2,
    rho_a: 0.117,
};

#[test]
fn slack_dropper_carries_no_compression_and_has_zero_axial_tangent() {
    let l0 = 1.2;
    let dir = Vector3::new(0.0, 0.0, 1.0);
    let r_a = Vector3::new(10.0, 0.0, 5.0);
    let compressed = straight_coordinates(&r_a, &(r_a + 0.99 * l0 * dir), l0);
    let bare = AncfCable::try_new(Section { ei: 0.0, ..DROPPER }, l0).unwrap();
    let (q, _) = bare.internal_force_and_tangent(&compressed);
    // Round-off of eps(x) - mean(eps) only: EA * 1e-16 ~ 1e-11 N.
    assert!(q.amax() < 1e-9, "slack cable force {}", q.amax());
    assert!(bare.axial_force(&compressed, 0.5).abs() < 1e-9);
    assert_eq!(bare.mean_axial_force(&compressed), 0.0);
    assert_eq!(bare.status(&compressed), CableStatus::Slack);

    let cable = AncfCable::try_new(DROPPER, l0).unwrap();
    let (q, k) = cable.internal_force_and_tangent(&compressed);
    assert!(q.amax() < 1e-9, "slack straight cable force {}", q.amax());
    // axial stretch mode of the straight cable: move B and scale both slopes
    let mut stretch = Vector12::zeros();
    stretch.fixed_rows_mut::<3>(3).copy_from(&(dir / l0));
    stretch.fixed_rows_mut::<3>(6).copy_from(&dir);
    stretch.fixed_rows_mut::<3>(9).copy_from(&(dir / l0));
    assert!(
        (k * stretch).amax() < 1e-9,
        "axial tangent of slack cable {}",
        (k * stretch).amax()
    );

    // ... but a non-uniform stretch of the slack cable (slopes changed in opposite senses,
    // zero mean strain change) keeps its EA stiffness: no drifting slope mode.
    let mut uneven = Vector12::zeros();
    uneven.fixed_rows_mut::<3>(3).copy_from(&dir);
    uneven.fixed_rows_mut::<3>(9).copy_from(&(-dir));
    let stiffness = uneven.dot(&(k * uneven));
    assert!(
        stiffness > 1e-2 * DROPPER.ea * l0,
        "non-uniform mode stiffness {stiffness}"
    );
    assert_eq!(cable.mean_axial_force(&compressed), 0.0);

    let taut = straight_coordinates(&r_a, &(r_a + 1.001 * l0 * dir), l0);
    assert_eq!(cable.status(&taut), CableStatus::Taut);
    assert!(cable.is_taut(&taut) && !cable.is_taut(&compressed));
    assert!((cable.mean_axial_force(&taut) - DROPPER.ea * 1e-3).abs() < 1e-6);
    assert!((cable.axial_force(&taut, 0.3) - DROPPER.ea * 1e-3).abs() < 1e-6);
    let (_, k_taut) = cable.internal_force_and_tangent(&taut);
    let axial = stretch.dot(&(k_taut * stretch));
    assert!(
        (axial - DROPPER.ea / l0).abs() < 1e-6 * DROPPER.ea / l0,
        "{axial}"
    );

    let soft = cable.with_compression_ratio(0.02).unwrap();
    assert!((soft.axial_force(&compressed, 0.5) + 0.02 * DROPPER.ea * 0.01).abs() < 1e-6);
    assert!(cable.with_compression_ratio(1.5).is_err());
}

#[test]
fn cable_tangent_matches_finite_differences_taut_and_slack() {
    let mut rng = Lcg(21);
    for strain in [2e-3, -2e-3] {
        for _ in 0..6 {
            let l0 = 0.5 + rng.next().abs();
            let cable = AncfCable::try_new(DROPPER, l0).unwrap();
            let e = configuration(&mut rng, l0, strain, 1e-4);
            let status = cable.status(&e);
            let (q, k) = cable.internal_force_and_tangent(&e);
            // Force-only kernel against the tangent kernel's force (see check_beam_tangent):
            // slack, the axial terms of size EA |strain| cancel to the small bending force.
            let force_scale = q.norm() + DROPPER.ea * strain.abs() + DROPPER.ei / (l0 * l0);
            assert!((q - cable.internal_force(&e)).norm() <= 1e-12 * force_scale);
            let k_fd = fd_jacobian(|x| cable.internal_force(x), &e, 1e-7);
            let scale = k_fd.amax().max(DROPPER.ei);
            assert!(
                (k - k_fd).amax() / scale <= 1e-6,
                "cable tangent ({status:?})"
            );
            let h = 1e-4;
            let plus = AncfCable {
                l0: l0 + h,
                ..cable
            };
            let minus = AncfCable {
                l0: l0 - h,
                ..cable
            };
            let fd = (plus.internal_force(&e) - minus.internal_force(&e)) / (2.0 * h);
            let d = cable.d_internal_force_d_l0(&e);
            assert!(
                (d - fd).amax() / fd.amax().max(1e-9) <= 1e-6,
                "cable d/dl0 {status:?}: {:e} vs {:e}",
                (d - fd).amax(),
                fd.amax()
            );
            if strain < 0.0 {
                // A bent slack cable keeps only the forces of its non-uniform stretch.
                assert_eq!(cable.mean_axial_force(&e), 0.0);
                assert!(
                    q.amax() < DROPPER.ea * 1e-3,
                    "slack cable force {}",
                    q.amax()
                );
            }
        }
    }
}

#[test]
fn truss_tangent_and_rigid_motion() {
    let truss = Truss::try_new(2.0e6, 1.0, 1.1).unwrap();
    let mut rng = Lcg(31);
    for _ in 0..8 {
        let r_a = rng.vec3();
        let r_b = r_a + 1.1 * (1.0 + 0.01 * rng.next()) * rng.vec3().normalize();
        let e = Vector6::new(r_a.x, r_a.y, r_a.z, r_b.x, r_b.y, r_b.z);
        let (_, k) = truss.internal_force_and_tangent(&e);
        let k_fd = fd_jacobian(|x| truss.internal_force(x), &e, 1e-7);
        assert!(relative_error(&k, &k_fd) <= 1e-6);
        let q_fd = fd_gradient(|x| truss.strain_energy(x), &e, 1e-7);
        assert!(relative_error(&truss.internal_force(&e), &q_fd) <= 1e-6);
        let h = 1e-7;
        let plus = Truss {
            l0: 1.1 + h,
            ..truss
        };
        let minus = Truss {
            l0: 1.1 - h,
            ..truss
        };
        let fd = (plus.internal_force(&e) - minus.internal_force(&e)) / (2.0 * h);
        assert!(relative_error(&truss.d_internal_force_d_l0(&e), &fd) <= 1e-6);
    }
    let rotation = Rotation3::from_euler_angles(0.4, 0.2, -0.9);
    let b = rotation * Vector3::new(1.1, 0.0, 0.0) + Vector3::new(1.0, 1.0, 1.0);
    let e = Vector6::new(1.0, 1.0, 1.0, b.x, b.y, b.z);
    assert!(truss.internal_force(&e).amax() < 1e-8);
    let m = truss.mass_matrix();
    let ones = Vector6::new(0.0, 0.0, 1.0, 0.0, 0.0, 1.0);
    assert!((ones.dot(&(m * ones)) - 1.1).abs() < 1e-14);
}

#[test]
fn spring_damper_force_matches_its_stiffness_matrix() {
    let spring =
        LinearSpringDamper::try_new(1.0e5, 50.0, Vector3::new(0.0, 0.0, 2.0), 0.0).unwrap();
    let e = Vector6::new(0.0, 0.0, 0.0, 0.3, -0.2, 0.01);
    let q = spring.internal_force(&e);
    assert!((q[5] - 1.0e3).abs() < 1e-9 && (q[2] + 1.0e3).abs() < 1e-9);
    assert!((spring.stiffness_matrix() * e - q).amax() < 1e-9);
    assert!(LinearSpringDamper::try_new(1.0, 1.0, Vector3::zeros(), 0.0).is_err());
    assert!(PointMass::try_new(-1.0).is_err());
    assert_eq!(
        PointMass::try_new(2.0).unwrap().gravity_force(10.0).z,
        -20.0
    );
}

#[test]
fn bad_parameters_are_rejected_with_their_name() {
    let err = AncfBeam::try_new(WIRE, 0.0).unwrap_err();
    assert!(err.to_string().contains("l0"), "{err}");
    let err = AncfBeam::try_new(
        Section {
            ea: f64::NAN,
            ..WIRE
        },
        1.0,
    )
    .unwrap_err();
    assert!(err.to_string().contains("ea"), "{err}");
    let err = AncfCable::try_new(Section { ei: -1.0, ..WIRE }, 1.0).unwrap_err();
    assert!(err.to_string().contains("ei"), "{err}");
}
