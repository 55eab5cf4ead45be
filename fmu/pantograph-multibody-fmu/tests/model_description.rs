//! The committed `modelDescription/PantographMultibody/FMI{2,3}.xml` are exactly what the
//! variable table generates (regenerate with `cargo xtask xml`).

use fmi_export::Model;
use fmi_export::description::{fmi2_xml, fmi3_xml};
use pantograph_multibody_fmu::PantographMultibodyFmu;

fn committed(version: u32) -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription")
        .join(<PantographMultibodyFmu as Model>::MODEL_IDENTIFIER)
        .join(format!("FMI{version}.xml"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn committed_xml_matches_the_variable_table() {
    assert_eq!(
        committed(2),
        fmi2_xml::<PantographMultibodyFmu>(),
        "FMI2.xml is stale: run `cargo xtask xml`"
    );
    assert_eq!(
        committed(3),
        fmi3_xml::<PantographMultibodyFmu>(),
        "FMI3.xml is stale: run `cargo xtask xml`"
    );
    let xml = committed(3);
    for name in [
        "contact_force",
        "head_position",
        "head_velocity",
        "static_contact_force",
    ] {
        assert!(xml.contains(&format!("name=\"{name}\"")), "{name} missing");
    }
}
