use super::collector::penalty_force;

#[test]
fn penalty_force_is_zero_without_penetration_and_scaled_by_the_compliance() {
    assert_eq!(penalty_force(5e4, -1e-3, 0.0), (0.0, 0.0));
    let (f, k) = penalty_force(5e4, 2e-3, 0.0);
    assert!((f - 100.0).abs() < 1e-12 && (k - 5e4).abs() < 1e-9);
    // A compliant head in series: 1/k_eff = 1/k_c + c.
    let (f, k) = penalty_force(5e4, 2e-3, 1e-5);
    assert!((k - 1.0 / (1.0 / 5e4 + 1e-5)).abs() < 1e-6);
    assert!((f - k * 2e-3).abs() < 1e-9);
}
