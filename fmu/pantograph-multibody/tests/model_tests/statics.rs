//! Static equilibrium at the working height.

use pantograph_multibody::statics::static_contact_force;

use super::{configuration, pantograph_at};

#[test]
fn static_contact_force_at_working_height_is_static_plus_aero() {
    for &speed in &[0.0, 250.0, 320.0, 350.0] {
        let pantograph = pantograph_at(speed);
        let (p, setup) = (pantograph.parameters(), pantograph.setup());
        assert!(
            (configuration(p, setup.working_angle).head_joint.1 - p.working_height).abs() < 1e-12
        );
        let force = static_contact_force(p, &setup.preload, setup.working_angle).unwrap();
        let wanted = p.static_force + p.aerodynamic_uplift();
        println!("{speed} km/h: static contact force {force:.9} N, wanted {wanted:.9} N");
        assert!((force - wanted).abs() < 1e-9, "{force} vs {wanted}");
    }
    // the Chinese formula at 350 km/h gives 116.8 N of uplift (high_speed_350.toml)
    let uplift = pantograph_at(350.0).parameters().aerodynamic_uplift();
    assert!(
        (uplift - 116.77).abs() < 0.01,
        "aerodynamic uplift {uplift}"
    );
}

#[test]
fn virtual_work_of_the_frame_gives_the_static_force() {
    // independent path: finite differences of the frame's potential along the mechanism
    let pantograph = pantograph_at(0.0);
    let (p, preload) = (pantograph.parameters(), pantograph.setup().preload);
    let alpha = preload.working_angle;
    let potential = |a: f64| {
        let c = configuration(p, a);
        let masses = [p.lower_arm_mass, p.lower_link_mass, p.upper_arm_mass];
        let gravity: f64 = (0..3).map(|i| masses[i] * p.gravity * c.centres[i].1).sum();
        gravity - preload.uplift_moment * a
            + 0.5 * preload.uplift_moment_stiffness * (a - alpha).powi(2)
    };
    let h = 1e-5;
    let dv = (potential(alpha + h) - potential(alpha - h)) / (2.0 * h);
    let dz = (configuration(p, alpha + h).head_joint.1 - configuration(p, alpha - h).head_joint.1)
        / (2.0 * h);
    let force_at_e = -dv / dz;
    let contact = force_at_e - p.head_mass * p.gravity + p.aerodynamic_uplift();
    println!("virtual work: frame force at E {force_at_e:.6} N, contact force {contact:.6} N");
    assert!((contact - (p.static_force + p.aerodynamic_uplift())).abs() < 1e-5);
}

#[test]
fn held_static_force_keeps_the_pantograph_at_rest() {
    let mut pantograph = pantograph_at(320.0);
    let held = pantograph.parameters().equilibrium_contact_force();
    let mut worst = 0.0f64;
    for _ in 0..4000 {
        pantograph.step(5e-4, held).unwrap();
        worst = worst.max(pantograph.head_position().abs());
    }
    println!("drift at rest over 2 s: {worst:.3e} m");
    assert!(worst < 1e-10, "drift {worst}");
    // 1 N more pushes the head down, 1 N less lets it rise
    let mut pushed = pantograph.clone();
    let mut released = pantograph.clone();
    for _ in 0..200 {
        pushed.step(5e-4, held + 1.0).unwrap();
        released.step(5e-4, held - 1.0).unwrap();
    }
    assert!(pushed.head_position() < -1e-6 && released.head_position() > 1e-6);
}
