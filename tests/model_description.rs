//! The committed `modelDescription/<Model>/FMI{2,3}.xml` agree with the binaries and with the Rust
//! variable tables; a disagreement fails with the variable and attribute that differ.

use std::collections::BTreeMap;

use fmi_export::{Model, Start, Variable};
use integration_tests::{attribute, fmus::FMUS, load, root};
use pantograph_lumped_fmu::PantographLumpedFmu;
use quick_xml::XmlVersion;
use quick_xml::events::Event;

fn committed(model: &str, version: u32) -> String {
    let path = root()
        .join("modelDescription")
        .join(model)
        .join(format!("FMI{version}.xml"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

type DescriptionFn = unsafe extern "C" fn(u32, *mut std::ffi::c_char, usize) -> usize;

fn binary_description(fmu: &integration_tests::LoadedFmu, version: u32) -> String {
    let describe: DescriptionFn = fmu.symbol("fmi_export_model_description");
    // SAFETY: snprintf contract of fmi_export_model_description.
    unsafe {
        let length = describe(version, std::ptr::null_mut(), 0);
        let mut buffer = vec![0u8; length + 1];
        describe(version, buffer.as_mut_ptr().cast(), buffer.len());
        buffer.truncate(length);
        String::from_utf8(buffer).expect("UTF-8")
    }
}

#[test]
fn committed_xml_is_what_each_binary_expects_and_what_is_packaged() {
    for spec in FMUS {
        for version in [2, 3] {
            let fmu = load(spec.model_identifier, version);
            let xml = committed(spec.model_identifier, version);
            assert!(
                binary_description(&fmu, version) == xml,
                "modelDescription/{}/FMI{version}.xml differs from the binary's variable table: \
                 run `cargo xtask xml` and commit the result",
                spec.model_identifier
            );
            assert_eq!(
                fmu.model_description, xml,
                "packaged XML is the committed one"
            );
        }
    }
}

/// Every `ModelVariables` entry as attribute maps (FMI 2: ScalarVariable merged with its type
/// element; FMI 3: the typed element, plus a String `<Start value>`), in document order.
fn variables(xml: &str) -> Vec<BTreeMap<String, String>> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut inside = false;
    let mut list: Vec<BTreeMap<String, String>> = Vec::new();
    let mut depth_in_variable = 0;
    loop {
        let event = reader.read_event().expect("well-formed XML");
        let (element, is_start) = match &event {
            Event::Start(e) => (Some(e.clone()), true),
            Event::Empty(e) => (Some(e.clone()), false),
            Event::End(e) => {
                if e.name().as_ref() == "ModelVariables" {
                    inside = false;
                } else if inside && depth_in_variable > 0 {
                    depth_in_variable -= 1;
                }
                (None, false)
            }
            Event::Eof => break,
            _ => (None, false),
        };
        let Some(element) = element else { continue };
        let name = AsRef::<str>::as_ref(&element.name()).to_owned();
        if name == "ModelVariables" {
            inside = true;
            continue;
        }
        if !inside {
            continue;
        }
        let mut attributes: BTreeMap<String, String> = element
            .attributes()
            .map(|a| {
                let a = a.expect("attribute");
                let key = AsRef::<str>::as_ref(&a.key).to_owned();
                (
                    key,
                    a.normalized_value(XmlVersion::Implicit1_0)
                        .expect("value")
                        .into_owned(),
                )
            })
            .collect();
        if depth_in_variable == 0 {
            attributes.insert("element".into(), name);
            list.push(attributes);
        } else if let Some(current) = list.last_mut() {
            if name == "Start" {
                if let Some(value) = attributes.remove("value") {
                    current.insert("start".into(), value);
                }
            } else {
                current.insert("type".into(), name);
                current.extend(attributes);
            }
        }
        if is_start {
            depth_in_variable += 1;
        }
    }
    list
}

fn start_text(start: &Option<Start>) -> Option<String> {
    start.map(|s| match s {
        Start::Float64(v) => format!("{v:e}"),
        Start::Int32(v) => v.to_string(),
        Start::Boolean(v) => v.to_string(),
        Start::String(v) => v.to_owned(),
    })
}

/// Compare one XML file with a table: names, value references, causality, variability,
/// initial, start values and the token. Returns every disagreement.
fn disagreements(xml: &str, model_identifier: &str, table: &[Variable]) -> Vec<String> {
    let mut problems = Vec::new();
    let token = fmi_export::token(model_identifier, table);
    let in_xml = attribute(xml, "guid").or_else(|| attribute(xml, "instantiationToken"));
    if in_xml.as_deref() != Some(token.as_str()) {
        problems.push(format!(
            "token {in_xml:?} in the XML, {token} from the table"
        ));
    }
    let listed = variables(xml);
    let (time, rest) = listed.split_first().expect("at least time");
    if time.get("name").map(String::as_str) != Some("time")
        || time.get("valueReference").map(String::as_str) != Some("0")
    {
        problems.push(format!(
            "first variable must be time with value reference 0: {time:?}"
        ));
    }
    if rest.len() != table.len() {
        problems.push(format!(
            "{} variables in the XML, {} in the table",
            rest.len(),
            table.len()
        ));
    }
    for (entry, variable) in rest.iter().zip(table) {
        let get = |k: &str| entry.get(k).cloned();
        let expect = |what: &str,
                      xml_value: Option<String>,
                      table_value: Option<String>,
                      problems: &mut Vec<String>| {
            if xml_value != table_value {
                problems.push(format!(
                    "{}: {what} is {xml_value:?} in the XML, {table_value:?} in the table",
                    variable.name
                ));
            }
        };
        expect(
            "name",
            get("name"),
            Some(variable.name.to_owned()),
            &mut problems,
        );
        expect(
            "valueReference",
            get("valueReference"),
            Some(variable.value_reference.to_string()),
            &mut problems,
        );
        expect(
            "causality",
            get("causality"),
            Some(variable.causality.as_str().to_owned()),
            &mut problems,
        );
        expect(
            "variability",
            get("variability"),
            Some(variable.variability.as_str().to_owned()),
            &mut problems,
        );
        expect(
            "initial",
            get("initial"),
            variable.initial().map(|i| i.as_str().to_owned()),
            &mut problems,
        );
        expect(
            "unit",
            get("unit"),
            variable.unit.map(str::to_owned),
            &mut problems,
        );
        let xml_start = get("start").map(|s| match variable.start {
            Some(Start::Float64(_)) => s.parse::<f64>().map_or(s.clone(), |v| format!("{v:e}")),
            _ => s,
        });
        expect(
            "start",
            xml_start,
            start_text(&variable.start),
            &mut problems,
        );
    }
    problems
}

#[test]
fn pantograph_xml_agrees_with_its_variable_table() {
    let model = <PantographLumpedFmu as Model>::MODEL_IDENTIFIER;
    let table = <PantographLumpedFmu as Model>::VARIABLES;
    for version in [2, 3] {
        let problems = disagreements(&committed(model, version), model, table);
        assert!(
            problems.is_empty(),
            "FMI{version}.xml vs table:\n{}",
            problems.join("\n")
        );
    }
}

#[test]
fn a_changed_start_value_name_or_token_is_detected() {
    let model = <PantographLumpedFmu as Model>::MODEL_IDENTIFIER;
    let table = <PantographLumpedFmu as Model>::VARIABLES;
    for version in [2, 3] {
        let xml = committed(model, version);
        let wrong_start = xml.replacen("start=\"7.5\"", "start=\"7.6\"", 1);
        assert_ne!(wrong_start, xml);
        let problems = disagreements(&wrong_start, model, table);
        assert!(
            problems.iter().any(|p| p.starts_with("m3: start")),
            "{problems:?}"
        );
        let wrong_name = xml.replacen("name=\"k2\"", "name=\"k_2\"", 1);
        assert!(
            disagreements(&wrong_name, model, table)
                .iter()
                .any(|p| p.starts_with("k2: name"))
        );
        let wrong_causality = xml.replacen("causality=\"output\"", "causality=\"local\"", 1);
        assert!(!disagreements(&wrong_causality, model, table).is_empty());
        let token = fmi_export::token(model, table);
        let wrong_token = xml.replacen(&token, "{00000000-0000-0000-0000-000000000000}", 1);
        assert!(
            disagreements(&wrong_token, model, table)
                .iter()
                .any(|p| p.starts_with("token"))
        );
    }
}
