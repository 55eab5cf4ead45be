//! Loop closure along a sweep of the rising angle.

use pantograph_multibody::PantographParameters;
use pantograph_multibody::kinematics::FrameKinematics;

#[test]
fn loop_closes_to_1e12_along_the_sweep() {
    let p = PantographParameters::default();
    let (mut worst, mut worst_rate, mut assembled) = (0.0f64, 0.0f64, 0);
    let mut last_height = f64::NEG_INFINITY;
    for i in 0..=2000 {
        let alpha = 0.05 + 1.05 * i as f64 / 2000.0; // 2.9° … 63°
        let k = FrameKinematics::try_at(&p, alpha).expect("default frame assembles on 3°–63°");
        assembled += 1;
        worst = worst.max(k.closure_residual());
        worst_rate = worst_rate.max(k.closure_rate_residual());
        // the link lengths are what the closure says they are
        let bd =
            (k.d.x.value + p.base_horizontal_offset).hypot(k.d.z.value - p.base_vertical_offset);
        let cd = (k.d.x.value - k.c.x.value).hypot(k.d.z.value - k.c.z.value);
        assert!((bd - p.lower_link_length).abs() < 1e-12);
        assert!((cd - p.rod_cd_length).abs() < 1e-12);
        assert!(
            k.e.z.value > last_height,
            "head must rise monotonically with alpha"
        );
        last_height = k.e.z.value;
    }
    println!(
        "closure residual max {worst:.3e} m, rate residual max {worst_rate:.3e} m/rad over {assembled} angles"
    );
    assert!(worst < 1e-12, "position closure {worst}");
    assert!(worst_rate < 1e-12, "velocity closure {worst_rate}");
}

#[test]
fn impossible_assembly_is_an_error_not_a_panic() {
    let p = PantographParameters {
        lower_link_length: 0.5, // far too short to reach the elbow
        ..PantographParameters::default()
    };
    assert!(FrameKinematics::try_at(&p, 0.5).is_err());
}
