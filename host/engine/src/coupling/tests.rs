//! Interface resolution on the test fixture's model description.

use super::names::CatenaryNames;
use crate::fmi::model_description::ModelDescription;

use super::interface::{InterfaceError, resolve_catenary};

fn fixture(supports: usize) -> ModelDescription {
    let mut lines = String::new();
    for j in 1..=supports {
        lines.push_str(&format!(
            "<Float64 name=\"support[{j}].uplift\" valueReference=\"{}\" causality=\"output\" unit=\"m\"/>\n",
            60 + j
        ));
    }
    let xml = include_str!("../../../tests/fixtures/test_catenary.xml").replace("SUPPORTS", &lines);
    ModelDescription::parse(&xml).unwrap()
}

#[test]
fn catenary_slots_optional_outputs_and_supports_are_resolved() {
    let md = fixture(3);
    let ports = resolve_catenary(&md, "cat", &CatenaryNames::default(), 2).unwrap();
    assert_eq!(ports.slots.len(), 2);
    assert_eq!(
        ports.slots[1].contact_force,
        ("pantograph[2].contact_force".into(), 42)
    );
    assert_eq!(
        ports.slots[0].position,
        Some(("pantograph[1].x".into(), 51))
    );
    assert_eq!(ports.slots[0].wire_height, None);
    assert_eq!(
        ports.slots[0].offset.as_deref(),
        Some("pantograph[1].offset")
    );
    assert_eq!(ports.support_uplifts.len(), 3);
    assert!(ports.support_positions.is_empty());
    assert_eq!(ports.pantograph_count.as_deref(), Some("pantograph_count"));
    assert_eq!(ports.speed.as_deref(), Some("speed"));
}

#[test]
fn more_pantographs_than_catenary_slots_is_an_error() {
    let err = resolve_catenary(&fixture(0), "cat", &CatenaryNames::default(), 3).unwrap_err();
    assert_eq!(
        err,
        InterfaceError::Missing {
            fmu: "cat".into(),
            interface: "catenary",
            name: "pantograph[3].head_position".into(),
            meaning: "input collector displacement, m",
        }
    );
}

#[test]
fn an_input_used_as_output_is_a_causality_error() {
    let names = CatenaryNames {
        contact_force: "pantograph[{i}].head_velocity".into(),
        ..CatenaryNames::default()
    };
    let err = resolve_catenary(&fixture(0), "cat", &names, 1).unwrap_err();
    assert!(matches!(err, InterfaceError::Causality { .. }), "{err}");
    let names = CatenaryNames {
        head_position: "pantograph_count".into(),
        ..CatenaryNames::default()
    };
    let err = resolve_catenary(&fixture(0), "cat", &names, 1).unwrap_err();
    assert!(err.to_string().contains("causality Parameter"), "{err}");
}

#[test]
fn pantograph_ports_that_are_fmi2_aliases_of_one_value_are_refused_naming_both() {
    // A valid FMI 2 alias set (no start values, nothing settable twice) that the parser
    // accepts, but head_velocity would then always equal head_position.
    let xml = crate::fmi::tests::FMI2_XML
        .replace(
            r#"name="head_velocity" valueReference="3""#,
            r#"name="head_velocity" valueReference="2""#,
        )
        .replace(r#"<Real unit="m" start="0"/>"#, r#"<Real unit="m"/>"#)
        .replace(r#"<Real unit="m/s" start="0"/>"#, r#"<Real unit="m/s"/>"#);
    let md = ModelDescription::parse(&xml).unwrap();
    let err = super::interface::resolve_pantograph(
        &md,
        "p.fmu",
        &super::names::PantographNames::default(),
    )
    .unwrap_err();
    assert_eq!(
        err,
        InterfaceError::SharedReference {
            fmu: "p.fmu".into(),
            interface: "pantograph",
            first: "head_position".into(),
            second: "head_velocity".into(),
            reference: 2,
        }
    );
    assert!(
        err.to_string()
            .contains("'head_position' and 'head_velocity'")
    );
}
