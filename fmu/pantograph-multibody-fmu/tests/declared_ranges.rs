//! The PantographMultibody FMU declares for each bounded parameter the range the model checks
//! (`pantograph_multibody::parameters`): a value just outside a declared bound is refused on
//! set (by the FMI glue, from the declaration) and by the model itself at initialisation; the
//! bounds of the parameters that do not shape the frame's geometry initialise. (A length or
//! working height at its bound is in range but gives a frame that cannot close: that is the
//! model's closure check, not a range.)

use fmi_export::instance::check_f64;
use fmi_export::{Causality, Model, VariableType};
use pantograph_multibody_fmu::PantographMultibodyFmu;

/// Parameters whose every value in range gives a closable frame.
const NOT_GEOMETRY: [&str; 6] = [
    "lower_arm_mass",
    "lower_link_mass",
    "upper_arm_mass",
    "head_mass",
    "head_stiffness",
    "max_internal_step",
];

fn initialise_with(vr: u32, value: f64) -> Result<(), String> {
    let mut fmu = PantographMultibodyFmu::instantiate(None).unwrap();
    fmu.set_f64(vr, value).unwrap();
    fmu.enter_initialization(0.0).unwrap();
    fmu.exit_initialization().map_err(|e| format!("{e:?}"))
}

#[test]
fn values_outside_a_declared_range_are_refused_by_the_model_too() {
    let mut bounds = 0;
    for v in PantographMultibodyFmu::VARIABLES {
        if v.causality != Causality::Parameter || v.ty != VariableType::Float64 {
            continue;
        }
        let below = v.min.map(|m| (m, m - m.abs().max(1.0) * 1e-9));
        let above = v.max.map(|m| (m, m + m.abs().max(1.0) * 1e-9));
        for (bound, outside) in below.into_iter().chain(above) {
            bounds += 1;
            assert!(check_f64(v, outside).is_err(), "{} = {outside}", v.name);
            let refused = initialise_with(v.value_reference, outside).expect_err(&format!(
                "{} = {outside} is declared invalid but the model accepts it",
                v.name
            ));
            assert!(refused.contains(v.name), "{}: {refused}", v.name);
            if NOT_GEOMETRY.contains(&v.name) {
                initialise_with(v.value_reference, bound)
                    .unwrap_or_else(|e| panic!("{} = {bound} (its bound) refused: {e}", v.name));
            }
        }
    }
    assert!(bounds >= 30, "{bounds} bounds");
}
