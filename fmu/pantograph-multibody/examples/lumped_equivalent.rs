//! Prints the static set-up and the equivalent lumped parameters at the working height.
//!
//! `cargo run --release -p pantograph-multibody --example lumped_equivalent [speed_kmh]`

use pantograph_multibody::kinematics::FrameKinematics;
use pantograph_multibody::statics::static_contact_force;
use pantograph_multibody::{MultibodyPantograph, PantographParameters};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let speed_kmh: f64 = std::env::args().nth(1).map_or(Ok(0.0), |s| s.parse())?;
    let parameters = PantographParameters {
        speed: speed_kmh / 3.6,
        ..PantographParameters::default()
    };
    let pantograph = MultibodyPantograph::try_new(parameters)?;
    let setup = pantograph.setup();
    let linear = pantograph.linearisation()?;
    let lumped = pantograph.lumped_equivalent()?;
    let p = pantograph.parameters();
    println!("speed                         {speed_kmh:.1} km/h");
    println!("working height z_E            {:.4} m", p.working_height);
    println!(
        "working angle alpha_w         {:.6} rad ({:.3} deg)",
        setup.working_angle,
        setup.working_angle.to_degrees()
    );
    println!(
        "static uplift moment M0       {:.3} N m",
        setup.preload.uplift_moment
    );
    println!("static force F0               {:.3} N", p.static_force);
    println!(
        "aerodynamic uplift Fa         {:.3} N",
        p.aerodynamic_uplift()
    );
    println!(
        "equilibrium contact force     {:.3} N",
        p.equilibrium_contact_force()
    );
    println!(
        "uplift moment slope k_u       {:.3} N m/rad",
        setup.preload.uplift_moment_stiffness
    );
    println!(
        "Delta = dz_E/dalpha           {:.5} m/rad",
        lumped.head_lever
    );
    println!(
        "generalised inertia h1        {:.4} kg m^2",
        linear.terms.inertia
    );
    println!("equivalent lumped parameters (two-mass chain head / frame / roof):");
    println!("  head mass                   {:.4} kg", lumped.head_mass);
    println!(
        "  head stiffness              {:.2} N/m",
        lumped.head_stiffness
    );
    println!(
        "  head damping                {:.3} N s/m",
        lumped.head_damping
    );
    println!("  frame mass h1/Delta^2       {:.4} kg", lumped.frame_mass);
    println!(
        "  frame stiffness             {:.3} N/m",
        lumped.frame_stiffness
    );
    println!(
        "  frame damping               {:.3} N s/m",
        lumped.frame_damping
    );
    println!(
        "  (frame stiffness with a constant M0, k_u = 0: {:.3} N/m)",
        lumped.frame_stiffness
            - setup.preload.uplift_moment_stiffness / (lumped.head_lever * lumped.head_lever)
    );
    let [f1, f2] = linear.natural_frequencies();
    println!("natural frequencies           {f1:.4} Hz, {f2:.4} Hz");
    let k = FrameKinematics::try_at(p, setup.working_angle)?;
    println!(
        "closure at alpha_w: beta {:.4} deg, gamma {:.4} deg, q1 {:.5}, q2 {:.5}, x_E {:.4} m",
        k.beta.value.to_degrees(),
        k.gamma.value.to_degrees(),
        k.beta.d1,
        k.gamma.d1,
        k.e.x.value
    );
    let assembled: Vec<f64> = (0..=3600)
        .map(|i| i as f64 * 0.025_f64.to_radians())
        .filter(|&a| FrameKinematics::try_at(p, a).is_ok())
        .collect();
    if let (Some(first), Some(last)) = (assembled.first(), assembled.last()) {
        println!(
            "assembly range of alpha (0..90 deg scanned): {:.3} .. {:.3} deg",
            first.to_degrees(),
            last.to_degrees()
        );
    }
    println!("static characteristic (held at rest, head joint height -> contact force):");
    for step in -6..=6 {
        let alpha = setup.working_angle + 0.05 * step as f64;
        let k = FrameKinematics::try_at(p, alpha)?;
        let force = static_contact_force(p, &setup.preload, alpha)?;
        println!(
            "  alpha {:7.3} deg  z_E {:.4} m  x_E {:+.4} m  F {:.3} N",
            alpha.to_degrees(),
            k.e.z.value,
            k.e.x.value,
            force
        );
    }
    Ok(())
}
