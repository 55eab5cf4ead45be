use super::FrameKinematics;
use crate::parameters::PantographParameters;

#[test]
fn velocity_ratios_match_finite_differences_of_the_closure() {
    let p = PantographParameters::default();
    let h = 1e-6;
    for &alpha in &[0.2, 0.45, 0.7, 0.95] {
        let k = FrameKinematics::try_at(&p, alpha).unwrap();
        let plus = FrameKinematics::try_at(&p, alpha + h).unwrap();
        let minus = FrameKinematics::try_at(&p, alpha - h).unwrap();
        let q1 = (plus.beta.value - minus.beta.value) / (2.0 * h);
        let q2 = (plus.gamma.value - minus.gamma.value) / (2.0 * h);
        assert!((k.beta.d1 - q1).abs() < 1e-8, "q1 {} vs {q1}", k.beta.d1);
        assert!((k.gamma.d1 - q2).abs() < 1e-8, "q2 {} vs {q2}", k.gamma.d1);
        let q2_slope = (plus.gamma.d1 - minus.gamma.d1) / (2.0 * h);
        assert!((k.gamma.d2 - q2_slope).abs() < 1e-7);
    }
}
