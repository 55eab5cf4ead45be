//! The Catenary FMU declares every real parameter with the unit, start value and range that
//! `catenary::parameters` holds, and that range is what is enforced: a value outside it is
//! refused on `set` (by the FMI glue, from the declaration) and by `CatenaryParameters::set`
//! (the host's monolithic run), a value at its bounds is accepted and initialises.

use catenary::parameters::{self, CatenaryParameters, ParameterValue, REAL_PARAMETERS};
use catenary_fmu::{CatenaryFmu, MAX_PANTOGRAPHS, vr};
use fmi_export::instance::check_f64;
use fmi_export::{Causality, Model, Start, Variable, VariableType};

fn variable(name: &str) -> &'static Variable {
    CatenaryFmu::VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("the Catenary FMU has no variable {name}"))
}

/// Every real parameter of the FMU with the `catenary::parameters` entry it stands for.
fn real_parameters() -> Vec<(String, parameters::RealParameter)> {
    let mut all: Vec<_> = REAL_PARAMETERS
        .iter()
        .map(|p| (p.name.to_string(), *p))
        .collect();
    for i in 1..=MAX_PANTOGRAPHS {
        all.push((format!("pantograph[{i}].offset"), parameters::OFFSET));
        all.push((
            format!("pantograph[{i}].static_force"),
            parameters::STATIC_FORCE,
        ));
    }
    all
}

#[test]
fn every_real_parameter_declares_the_unit_start_and_range_of_catenary_parameters() {
    let specs = real_parameters();
    for (name, p) in &specs {
        let v = variable(name);
        // f64::MIN / f64::MAX mean unbounded and are not declared.
        let min = (p.min > f64::MIN).then_some(p.min);
        let max = (p.max < f64::MAX).then_some(p.max);
        assert_eq!((v.min, v.max), (min, max), "{name}: declared range");
        // A dimensionless parameter declares no unit.
        let unit = (p.unit != "1").then_some(p.unit);
        assert_eq!(v.unit, unit, "{name}: unit");
        assert_eq!(v.start, Some(Start::Float64(p.default)), "{name}: start");
        assert_eq!(v.description, p.description, "{name}: description");
    }
    // No real parameter of the table is declared by hand.
    for v in CatenaryFmu::VARIABLES {
        if v.causality == Causality::Parameter && v.ty == VariableType::Float64 {
            assert!(
                specs.iter().any(|(name, _)| name == v.name),
                "{} is not from catenary::parameters",
                v.name
            );
        }
    }
    assert_eq!(variable("time_step").max, Some(2e-3));
}

#[test]
fn values_outside_the_declared_range_are_refused_on_set_and_the_bounds_are_accepted() {
    for p in REAL_PARAMETERS {
        let v = variable(p.name);
        let mut host_side = CatenaryParameters::default();
        for bound in [p.min, p.max] {
            assert_eq!(check_f64(v, bound), Ok(()), "{} = {bound}", p.name);
            host_side
                .set(p.name, ParameterValue::Real(bound))
                .unwrap_or_else(|e| panic!("{} = {bound}: {e}", p.name));
        }
        let below = p.min - p.min.abs().max(f64::MIN_POSITIVE) * 1e-9;
        let above = p.max + p.max.abs() * 1e-9;
        for (outside, bounded) in [(below, p.min > f64::MIN), (above, p.max < f64::MAX)] {
            if !bounded {
                continue;
            }
            assert!(check_f64(v, outside).is_err(), "{} = {outside}", p.name);
            assert!(
                host_side
                    .set(p.name, ParameterValue::Real(outside))
                    .is_err(),
                "{} = {outside}",
                p.name
            );
        }
    }
    // The defect: 0.05 s passed the declaration and failed mid-run (now: refused on set).
    let e = check_f64(variable("time_step"), 0.05).unwrap_err();
    assert!(e.contains("above max 0.002"), "{e}");
    assert!(check_f64(variable("speed"), 0.0).is_err());
}

#[test]
fn the_bounds_of_speed_and_time_step_initialise() {
    // The largest time step and the smallest speed the model description allows are not
    // refused at initialisation (the 60 m test wire).
    for (speed, time_step) in [
        (50.0, parameters::TIME_STEP.max),
        (parameters::SPEED.min, 5e-4),
    ] {
        let mut fmu = CatenaryFmu::instantiate(None).unwrap();
        fmu.set_string(vr::LINE, "single-wire").unwrap();
        fmu.set_f64(vr::SPEED, speed).unwrap();
        fmu.set_f64(vr::TIME_STEP, time_step).unwrap();
        fmu.set_f64(vr::PANTOGRAPH + vr::OFFSET, 10.0).unwrap();
        fmu.set_f64(vr::PANTOGRAPH + vr::STATIC_FORCE, 120.0)
            .unwrap();
        fmu.enter_initialization(0.0).unwrap();
        fmu.exit_initialization()
            .unwrap_or_else(|e| panic!("speed {speed}, time_step {time_step}: {e:?}"));
        fmu.do_step(0.0, time_step)
            .unwrap_or_else(|e| panic!("speed {speed}, time_step {time_step}: {e:?}"));
    }
}
