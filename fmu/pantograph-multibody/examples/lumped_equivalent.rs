//! Prints the static set-up and the equivalent lumped parameters at the working height.
//!
//! `cargo run --release -p pantograph-multibody --example lumped_equivalent [speed_kmh]`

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
    let [f1, f2] = linear.natural_frequencies();
    println!("natural frequencies           {f1:.4} Hz, {f2:.4} Hz");
    Ok(())
}
