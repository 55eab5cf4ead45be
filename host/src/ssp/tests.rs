//! The SSP model on small texts: what is read, and the rules whose breach is refused.

use contactline_engine::fmi::Value;

use super::SspError;
use super::model::{
    Component, Connection, Connector, ConnectorKind, Package, RunSettings, TypeKind, parse_ssd,
};
use super::write;

fn no_ssv(source: &str) -> Result<String, SspError> {
    Err(SspError::Missing {
        what: "the parameter set".into(),
        name: source.into(),
    })
}

fn connector(name: &str, kind: ConnectorKind) -> Connector {
    Connector {
        name: name.into(),
        kind,
        value_type: Some(TypeKind::Real),
        unit: None,
    }
}

fn package() -> Package {
    Package {
        name: "two <units> & \"quotes\"".into(),
        system: "s".into(),
        start_time: Some(0.0),
        stop_time: Some(1.5),
        step_size: Some(2.5e-4),
        run: Some(RunSettings {
            title: "t".into(),
            speed_kmh: 300.0,
            master: "jacobi".into(),
            hold: "sample".into(),
            analysis_start_m: 1.0,
            analysis_end_m: 2.0,
            filter: "butterworth".into(),
        }),
        components: vec![
            Component {
                name: "a".into(),
                source: "resources/a.fmu".into(),
                connectors: vec![connector("y", ConnectorKind::Output)],
                parameter_sources: vec!["resources/a.ssv".into()],
                parameters: vec![
                    ("k".into(), Value::Real(0.1)),
                    ("n".into(), Value::Integer(-3)),
                    ("on".into(), Value::Bool(true)),
                    ("line".into(), Value::Text("a \"b\" <c>".into())),
                ],
            },
            Component {
                name: "b".into(),
                source: "resources/b.fmu".into(),
                connectors: vec![connector("u", ConnectorKind::Input)],
                parameter_sources: Vec::new(),
                parameters: Vec::new(),
            },
        ],
        connections: vec![Connection {
            start_element: Some("a".into()),
            start_connector: "y".into(),
            end_element: Some("b".into()),
            end_connector: "u".into(),
        }],
    }
}

fn parse(package: &Package) -> Result<Package, SspError> {
    let ssv = write::ssv(&package.components[0].parameters);
    parse_ssd(&write::ssd(package), &|source| {
        if source == "resources/a.ssv" {
            Ok(ssv.clone())
        } else {
            no_ssv(source)
        }
    })
}

#[test]
fn written_package_reads_back_the_same() {
    let written = package();
    assert_eq!(parse(&written).unwrap(), written);
}

fn refusal(ssd: &str) -> String {
    let ssv = write::ssv(&package().components[0].parameters);
    match parse_ssd(ssd, &|_| Ok(ssv.clone())) {
        Ok(p) => panic!("accepted: {p:?}"),
        Err(e) => e.to_string(),
    }
}

fn edited(from: &str, to: &str) -> String {
    let text = write::ssd(&package());
    assert!(text.contains(from), "no {from} in\n{text}");
    text.replacen(from, to, 1)
}

#[test]
fn broken_rules_are_refused_with_the_rule() {
    let cases = [
        (edited(" version=\"1.0\" name=", " version=\"2.0\" name="), "is not SSP 1.0"),
        (edited(" name=\"two", " title=\"two"), "required attribute 'name'"),
        (edited("kind=\"output\"", "kind=\"outlet\""), "kind 'outlet' is not one of"),
        (edited("kind=\"output\"", "kind=\"input\""), "starts at a connector of kind input"),
        (edited("kind=\"input\"", "kind=\"output\""), "ends at a connector of kind output"),
        (edited("<ssc:Real/></ssd:Connector>\n        </ssd:Connectors>\n        <ssd:ParameterBindings>", "<ssc:String/></ssd:Connector>\n        </ssd:Connectors>\n        <ssd:ParameterBindings>"), "connects a String to a Real"),
        (edited("name=\"b\"", "name=\"a\""), "two elements are named 'a'"),
        (edited("endElement=\"b\"", "endElement=\"c\""), "there is no element 'c'"),
        (edited("endConnector=\"u\"", "endConnector=\"v\""), "component 'b' has no connector 'v'"),
        (edited("startConnector=\"y\"", ""), "required attribute 'startConnector'"),
        (edited("stopTime=\"1.5\"", "stopTime=\"-1\""), "is not after startTime"),
        (edited("stopTime=\"1.5\"", "stopTime=\"NaN\""), "is not a finite number"),
        (edited("type=\"application/x-fmu-sharedlibrary\"", "type=\"application/x-ssp-definition\""), "contactline runs FMUs"),
        (edited("source=\"resources/b.fmu\"", ""), "required attribute 'source'"),
        (edited("ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"", "ssd:SystemStructureDescription xmlns:ssd=\"urn:other\""), "not ssd:SystemStructureDescription"),
        ("<ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" version=\"1.0\" name=\"n\"/>".to_string(), "required element ssd:System"),
        ("<a><b></a>".to_string(), "malformed XML"),
    ];
    for (text, expected) in cases {
        let message = refusal(&text);
        assert!(
            message.contains(expected),
            "expected '{expected}', got: {message}"
        );
    }
}

#[test]
fn two_connections_into_one_input_are_refused() {
    let mut p = package();
    p.connections.push(p.connections[0].clone());
    let message = parse(&p).unwrap_err().to_string();
    assert!(
        message.contains("driven by more than one connection"),
        "{message}"
    );
}

#[test]
fn broken_parameter_sets_are_refused_naming_the_parameter() {
    let good = write::ssv(&[("k".into(), Value::Real(1.0))]);
    let cases = [
        (good.replace("<ssv:Real value=\"1.0\"/>", "<ssv:Real value=\"fast\"/>"), "parameter 'k': value = 'fast' is not a finite number"),
        (good.replace("<ssv:Real value=\"1.0\"/>", "<ssv:Integer value=\"1.5\"/>"), "Integer value '1.5' is not a 32-bit integer"),
        (good.replace("<ssv:Real value=\"1.0\"/>", "<ssv:Real value=\"1\"/><ssv:Real value=\"2\"/>"), "needs exactly one of"),
        (good.replace("<ssv:Real value=\"1.0\"/>", ""), "needs exactly one of"),
        (good.replace("version=\"1.0\"", "version=\"1.1\""), "is not SSP 1.0"),
        (good.replace("</ssv:Parameters>", "<ssv:Parameter name=\"k\"><ssv:Real value=\"2\"/></ssv:Parameter></ssv:Parameters>"), "parameter 'k': is given twice"),
    ];
    let ssd = write::ssd(&package());
    for (ssv, expected) in cases {
        let message = parse_ssd(&ssd, &|_| Ok(ssv.clone()))
            .unwrap_err()
            .to_string();
        assert!(
            message.contains(expected),
            "expected '{expected}', got: {message}"
        );
    }
}

#[test]
fn the_coupling_table_names_every_slot() {
    use crate::plan::{Subsystem, connections};
    use crate::scenario::{CatenaryNames, PantographNames};
    use contactline_engine::coupling::system::Quantity;
    let renamed = PantographNames {
        contact_force: "F".into(),
        head_position: "z".into(),
        head_velocity: "dz".into(),
    };
    let list = connections(
        &CatenaryNames::default(),
        &[&PantographNames::default(), &renamed],
    );
    let text: Vec<String> = list
        .iter()
        .map(|c| {
            format!(
                "{:?}.{} -> {:?}.{}",
                c.from.subsystem, c.from.variable, c.to.subsystem, c.to.variable
            )
        })
        .collect();
    assert_eq!(
        text,
        [
            "Catenary.pantograph[1].contact_force -> Pantograph(0).contact_force",
            "Pantograph(0).head_position -> Catenary.pantograph[1].head_position",
            "Pantograph(0).head_velocity -> Catenary.pantograph[1].head_velocity",
            "Catenary.pantograph[2].contact_force -> Pantograph(1).F",
            "Pantograph(1).z -> Catenary.pantograph[2].head_position",
            "Pantograph(1).dz -> Catenary.pantograph[2].head_velocity",
        ]
    );
    assert_eq!(list[5].quantity, Quantity::Velocity { position: 4 });
    assert_eq!(Subsystem::Pantograph(1).slave(), 2);
}

#[test]
fn sources_outside_the_package_are_refused() {
    use std::path::Path;
    let root = Path::new("/unpacked");
    for source in ["resources/a.fmu", "./resources/a.fmu", "a.fmu"] {
        assert!(
            super::import::inside(root, source, "c")
                .unwrap()
                .starts_with(root),
            "{source}"
        );
    }
    for source in [
        "../a.fmu",
        "resources/../../a.fmu",
        "/etc/a.fmu",
        "file:///tmp/a.fmu",
        "https://example.org/a.fmu",
        "",
    ] {
        let message = super::import::inside(root, source, "c")
            .unwrap_err()
            .to_string();
        assert!(
            message.contains("is not a relative path inside the package"),
            "{source}: {message}"
        );
    }
}
