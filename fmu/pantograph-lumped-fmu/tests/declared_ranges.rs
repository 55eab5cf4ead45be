//! The PantographLumped FMU declares for each parameter the bound the model checks: a value at
//! a declared bound initialises, one just outside it is refused on set (by the FMI glue, from
//! the declaration) and by the model itself (`PantographParameters::validate`, which the host's
//! monolithic run uses too).

use fmi_export::instance::check_f64;
use fmi_export::{Causality, Model, VariableType};
use pantograph_lumped_fmu::PantographLumpedFmu;

fn initialise_with(vr: u32, value: f64) -> Result<(), String> {
    let mut fmu = PantographLumpedFmu::instantiate(None).unwrap();
    fmu.set_f64(vr, value).unwrap();
    fmu.enter_initialization(0.0).unwrap();
    fmu.exit_initialization().map_err(|e| format!("{e:?}"))
}

#[test]
fn each_declared_bound_is_the_bound_the_model_checks() {
    let mut bounds = 0;
    for v in PantographLumpedFmu::VARIABLES {
        if v.causality != Causality::Parameter || v.ty != VariableType::Float64 {
            continue;
        }
        let below = v.min.map(|m| (m, m - m.abs().max(1.0) * 1e-9));
        let above = v.max.map(|m| (m, m + m.abs().max(1.0) * 1e-9));
        for (bound, outside) in below.into_iter().chain(above) {
            bounds += 1;
            initialise_with(v.value_reference, bound)
                .unwrap_or_else(|e| panic!("{} = {bound} (its bound) refused: {e}", v.name));
            assert!(check_f64(v, outside).is_err(), "{} = {outside}", v.name);
            assert!(
                initialise_with(v.value_reference, outside).is_err(),
                "{} = {outside} is declared invalid but the model accepts it",
                v.name
            );
        }
    }
    // m1-m3, k1-k3, c1-c3, static_force, speed.
    assert_eq!(bounds, 11);
}
