//! Energy conservation of the undamped model with held loads.

use pantograph_multibody::{MultibodyPantograph, PantographParameters};

#[test]
fn undamped_energy_is_conserved_to_1e6_over_10_s() {
    let parameters = PantographParameters {
        speed: 320.0 / 3.6,
        ..PantographParameters::default().undamped()
    };
    let mut pantograph = MultibodyPantograph::try_new(parameters).unwrap();
    let held = pantograph.parameters().equilibrium_contact_force();
    let rest_energy = pantograph.energy(held).unwrap();
    // displace both coordinates: frame by 0.02 rad (≈ 47 mm at E), head 15 mm above E
    let mut snapshot = pantograph.snapshot();
    snapshot.state.alpha += 0.02;
    snapshot.state.head_height += 0.047 + 0.015;
    snapshot.state.alpha_rate = 0.05;
    pantograph.restore(snapshot);
    let start = pantograph.energy(held).unwrap();
    let oscillation = start - rest_energy;
    assert!(
        oscillation > 0.1,
        "the test must move the system ({oscillation} J)"
    );
    let (dt, mut worst, mut travelled) = (5e-4, 0.0f64, 0.0f64);
    for _ in 0..20_000 {
        pantograph.step(dt, held).unwrap();
        worst = worst.max((pantograph.energy(held).unwrap() - start).abs());
        travelled = travelled.max(pantograph.head_position().abs());
    }
    let relative = worst / oscillation;
    println!(
        "oscillation energy {oscillation:.6} J, max |E - E0| = {worst:.3e} J, relative {relative:.3e}, head travel {travelled:.4} m"
    );
    assert!(travelled > 0.01);
    assert!(relative < 1e-6, "relative energy error {relative}");
}

#[test]
fn joint_damping_dissipates() {
    let mut pantograph = MultibodyPantograph::try_new(PantographParameters::default()).unwrap();
    let held = pantograph.parameters().equilibrium_contact_force();
    let rest = pantograph.energy(held).unwrap();
    let mut snapshot = pantograph.snapshot();
    snapshot.state.alpha_rate = 0.1;
    pantograph.restore(snapshot);
    let start = pantograph.energy(held).unwrap() - rest;
    let mut previous = start;
    for _ in 0..2000 {
        pantograph.step(5e-4, held).unwrap();
        let now = pantograph.energy(held).unwrap() - rest;
        assert!(now <= previous + 1e-9, "energy must not grow with damping");
        previous = now;
    }
    assert!(
        previous < 0.5 * start,
        "damping removes energy ({previous} of {start} J)"
    );
}
