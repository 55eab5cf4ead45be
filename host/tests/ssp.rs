//! `contactline export-ssp` and `contactline run FILE.ssp` on the short 3-span case
//! (examples/scenarios/short-3span-ssp.toml, FMI 2.0 FMUs of `cargo xtask fmus`, Jacobi, 0.6 s):
//! what the package holds, the round trip (the package runs exactly like the scenario) and the
//! packages refused before anything runs.

mod support;

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use contactline::ssp::model::{Connection, parameter_set, parse_ssd};
use contactline::ssp::xml;
use contactline_engine::fmi::Value;
use support::{contactline, packaged_fmu, workspace};

fn scenario() -> PathBuf {
    packaged_fmu("fmi2", "Catenary");
    packaged_fmu("fmi2", "PantographLumped");
    workspace().join("examples/scenarios/short-3span-ssp.toml")
}

/// Exports the short case into `dir`; returns the package path.
fn export(dir: &Path) -> PathBuf {
    let package = dir.join("short.ssp");
    let (ok, stdout, stderr) = contactline(
        dir,
        &[
            "export-ssp",
            scenario().to_str().unwrap(),
            "--out",
            package.to_str().unwrap(),
        ],
    );
    assert!(ok, "export failed:\n{stdout}\n{stderr}");
    package
}

/// Every entry of a zip: name → bytes.
fn entries(path: &Path) -> Vec<(String, Vec<u8>)> {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    (0..archive.len())
        .map(|i| {
            let mut entry = archive.by_index(i).unwrap();
            let mut bytes = Vec::new();
            entry.read_to_end(&mut bytes).unwrap();
            (entry.name().unwrap().to_string(), bytes)
        })
        .collect()
}

fn write_zip(path: &Path, entries: &[(String, Vec<u8>)]) {
    let mut zip = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), zip::write::SimpleFileOptions::default())
            .unwrap();
        zip.write_all(bytes).unwrap();
    }
    zip.finish().unwrap();
}

fn text_of(entries: &[(String, Vec<u8>)], name: &str) -> String {
    let (_, bytes) = entries
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("no {name} in the package"));
    String::from_utf8(bytes.clone()).unwrap()
}

fn stats(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("stats.json")).unwrap()).unwrap()
}

#[test]
fn exported_package_holds_the_fmus_the_coupling_and_the_host_parameters() {
    let dir = tempfile::tempdir().unwrap();
    let package = export(dir.path());
    let entries = entries(&package);
    let mut names: Vec<&str> = entries.iter().map(|(n, _)| n.as_str()).collect();
    names.sort_unstable();
    assert_eq!(
        names,
        [
            "SystemStructure.ssd",
            "resources/Catenary.fmu",
            "resources/PantographLumped.fmu",
            "resources/catenary.ssv",
            "resources/leading.ssv",
            "resources/short-3span.toml",
        ]
    );
    // The FMUs and the line travel unchanged.
    let same = |inside: &str, outside: PathBuf| {
        let (_, bytes) = entries.iter().find(|(n, _)| n == inside).unwrap();
        assert_eq!(*bytes, std::fs::read(outside).unwrap(), "{inside}");
    };
    same("resources/Catenary.fmu", packaged_fmu("fmi2", "Catenary"));
    same(
        "resources/PantographLumped.fmu",
        packaged_fmu("fmi2", "PantographLumped"),
    );
    same(
        "resources/short-3span.toml",
        workspace().join("examples/lines/short-3span.toml"),
    );

    let read_ssv = |source: &str| Ok(text_of(&entries, source));
    let ssd = parse_ssd(&text_of(&entries, "SystemStructure.ssd"), &read_ssv).unwrap();
    assert_eq!((ssd.start_time, ssd.stop_time), (Some(0.0), Some(0.6)));
    assert_eq!(ssd.step_size, Some(0.0005));
    let connection = |a: &str, b: &str, c: &str, d: &str| Connection {
        start_element: Some(a.into()),
        start_connector: b.into(),
        end_element: Some(c.into()),
        end_connector: d.into(),
    };
    assert_eq!(
        ssd.connections,
        [
            connection(
                "catenary",
                "pantograph[1].contact_force",
                "leading",
                "contact_force"
            ),
            connection(
                "leading",
                "head_position",
                "catenary",
                "pantograph[1].head_position"
            ),
            connection(
                "leading",
                "head_velocity",
                "catenary",
                "pantograph[1].head_velocity"
            ),
        ]
    );
    let catenary = ssd.component("catenary").unwrap();
    assert_eq!(catenary.source, "resources/Catenary.fmu");
    let value = |name: &str| {
        catenary
            .parameters
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.clone())
            .unwrap_or_else(|| panic!("no catenary parameter {name}"))
    };
    // 320 km/h in m/s; the lumped pantograph's EN 50318 static force (169 N, seed Table 2's
    // case); the communication step as the catenary's internal step; the line inside.
    assert_eq!(value("speed"), Value::Real(320.0 / 3.6));
    assert_eq!(value("pantograph_count"), Value::Integer(1));
    assert_eq!(value("pantograph[1].offset"), Value::Real(0.0));
    assert_eq!(value("time_step"), Value::Real(0.0005));
    match value("pantograph[1].static_force") {
        Value::Real(f) => assert!((f - 169.0).abs() < 1e-9, "{f}"),
        other => panic!("{other:?}"),
    }
    assert_eq!(
        value("line"),
        Value::Text("resources/short-3span.toml".into())
    );
    let leading = ssd.component("leading").unwrap();
    assert_eq!(
        leading.parameters,
        [("speed".to_string(), Value::Real(320.0 / 3.6))]
    );
    // Every parameter set is an SSP 1.0 ParameterSet of the same name (Ecos applies by name).
    for source in ["resources/catenary.ssv", "resources/leading.ssv"] {
        let root = xml::parse(&text_of(&entries, source)).unwrap();
        assert_eq!(root.attribute("name"), Some("contactline"));
        parameter_set(&root, source).unwrap();
    }
}

#[test]
fn exported_package_runs_exactly_like_its_scenario() {
    let dir = tempfile::tempdir().unwrap();
    let package = export(dir.path());
    let from_package = dir.path().join("from-package");
    let from_scenario = dir.path().join("from-scenario");
    for (input, out) in [
        (package.as_path(), &from_package),
        (scenario().as_path(), &from_scenario),
    ] {
        let (ok, stdout, stderr) = contactline(
            dir.path(),
            &[
                "run",
                input.to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
                "--quiet",
            ],
        );
        assert!(ok, "run {} failed:\n{stdout}\n{stderr}", input.display());
    }
    let (a, b) = (stats(&from_package), stats(&from_scenario));
    assert_eq!(a["master"], "jacobi");
    assert_eq!(a["pantographs"], b["pantographs"]);
    assert!(a["pantographs"][0]["std_N"].as_f64().unwrap() > 5.0);
    assert_eq!(
        std::fs::read(from_package.join("timeseries.csv")).unwrap(),
        std::fs::read(from_scenario.join("timeseries.csv")).unwrap(),
        "the package's run differs from the scenario's"
    );
}

/// Writes the exported package with `change` applied, runs it and returns stderr; asserts the
/// run was refused before any output directory was made.
fn refused(change: impl FnOnce(&mut Vec<(String, Vec<u8>)>)) -> String {
    let dir = tempfile::tempdir().unwrap();
    let mut entries = entries(&export(dir.path()));
    change(&mut entries);
    let bad = dir.path().join("bad.ssp");
    write_zip(&bad, &entries);
    let out = dir.path().join("out");
    let (ok, stdout, stderr) = contactline(
        dir.path(),
        &[
            "run",
            bad.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--quiet",
        ],
    );
    assert!(!ok, "a bad package ran:\n{stdout}");
    assert!(!out.exists(), "the refused run made {}", out.display());
    stderr
}

fn edit(entries: &mut [(String, Vec<u8>)], name: &str, from: &str, to: &str) {
    let entry = entries.iter_mut().find(|(n, _)| n == name).unwrap();
    let text = String::from_utf8(entry.1.clone()).unwrap();
    assert!(text.contains(from), "{name} has no {from}");
    entry.1 = text.replacen(from, to, 1).into_bytes();
}

#[test]
fn package_without_an_fmu_is_refused_naming_it() {
    let stderr = refused(|entries| entries.retain(|(n, _)| n != "resources/PantographLumped.fmu"));
    assert!(
        stderr.contains(
            "the FMU of component 'leading' is not in the package: resources/PantographLumped.fmu"
        ),
        "{stderr}"
    );
}

#[test]
fn connection_to_an_unknown_connector_is_refused_naming_it() {
    let stderr = refused(|entries| {
        edit(
            entries,
            "SystemStructure.ssd",
            "startElement=\"leading\" startConnector=\"head_velocity\"",
            "startElement=\"leading\" startConnector=\"head_speed\"",
        )
    });
    assert!(
        stderr.contains("component 'leading' has no connector 'head_speed'"),
        "{stderr}"
    );
}

#[test]
fn parameter_of_the_wrong_type_is_refused_naming_it() {
    let stderr = refused(|entries| {
        edit(
            entries,
            "resources/catenary.ssv",
            "<ssv:Integer value=\"1\"/>",
            "<ssv:String value=\"one\"/>",
        )
    });
    assert!(
        stderr.contains("parameter 'pantograph_count' is given as String (\"one\"), but the FMU variable is Integer"),
        "{stderr}"
    );
}

#[test]
fn zip_slip_entry_is_refused_naming_it() {
    let stderr = refused(|entries| entries.push(("../escaped.txt".into(), b"outside".to_vec())));
    assert!(
        stderr.contains("unsafe zip entry '../escaped.txt': path contains '..'"),
        "{stderr}"
    );
}

#[test]
fn connection_outside_the_coupling_is_refused() {
    // A well-formed SSP connection the host's coupling does not have: the head velocity into
    // the catenary's head position input instead of the head position.
    let stderr = refused(|entries| {
        edit(
            entries,
            "SystemStructure.ssd",
            "startConnector=\"head_position\" endElement=\"catenary\" endConnector=\"pantograph[1].head_position\"",
            "startConnector=\"head_velocity\" endElement=\"catenary\" endConnector=\"pantograph[1].head_position\"",
        )
    });
    // Its connectors' units (m/s into m) refuse it before the coupling is compared.
    assert!(
        stderr.contains(
            "leading.head_velocity -> catenary.pantograph[1].head_position: connects unit 'm/s' \
             to unit 'm'"
        ),
        "{stderr}"
    );
}

/// Our package rewritten the way another tool might write it: other namespace prefixes, the
/// leading pantograph's parameters inline in the .ssd, no contactline annotation (so the step
/// comes from the OSP annotation and the section from the command line).
fn foreign(entries: &mut Vec<(String, Vec<u8>)>) {
    let ssd = text_of(entries, "SystemStructure.ssd");
    let ours = ssd
        .find("  <ssd:Annotations>\n    <ssc:Annotation type=\"org.contactline.run\">")
        .expect("our annotation");
    let end = ssd[ours..].find("  </ssd:Annotations>\n").unwrap() + ours;
    let mut ssd = format!(
        "{}{}",
        &ssd[..ours],
        &ssd[end + "  </ssd:Annotations>\n".len()..]
    );
    let ssv = text_of(entries, "resources/leading.ssv");
    let inline = ssv.split_once("?>\n").unwrap().1;
    ssd = ssd.replace(
        "<ssd:ParameterBinding type=\"application/x-ssp-parameter-set\" source=\"resources/leading.ssv\"/>",
        &format!("<ssd:ParameterBinding><ssd:ParameterValues>{inline}</ssd:ParameterValues></ssd:ParameterBinding>"),
    );
    let ssd = ssd
        .replace("<ssd:", "<d:")
        .replace("</ssd:", "</d:")
        .replace("xmlns:ssd=", "xmlns:d=");
    assert!(!ssd.contains("org.contactline.run") && ssd.contains("<d:ParameterValues>"));
    entries.retain(|(n, _)| n != "resources/leading.ssv" && n != "SystemStructure.ssd");
    entries.insert(0, ("SystemStructure.ssd".into(), ssd.into_bytes()));
}

#[test]
fn package_written_by_another_tool_runs_like_the_scenario() {
    let dir = tempfile::tempdir().unwrap();
    let mut entries = entries(&export(dir.path()));
    foreign(&mut entries);
    let package = dir.path().join("foreign.ssp");
    write_zip(&package, &entries);
    let run = |args: &[&str], out: &Path| {
        let mut all = vec!["run"];
        all.extend_from_slice(args);
        all.extend_from_slice(&["--out", out.to_str().unwrap(), "--quiet"]);
        let (ok, stdout, stderr) = contactline(dir.path(), &all);
        (ok, format!("{stdout}\n{stderr}"))
    };
    // Without our annotation the package does not say which section to analyse.
    let (ok, output) = run(&[package.to_str().unwrap()], &dir.path().join("unsaid"));
    assert!(
        !ok && output.contains("does not give the analysis section"),
        "{output}"
    );
    let from_package = dir.path().join("from-package");
    let (ok, output) = run(
        &[
            package.to_str().unwrap(),
            "--master",
            "jacobi",
            "--hold",
            "sample",
            "--analysis-start",
            "10",
            "--analysis-end",
            "50",
        ],
        &from_package,
    );
    assert!(ok, "{output}");
    let from_scenario = dir.path().join("from-scenario");
    let (ok, output) = run(&[scenario().to_str().unwrap()], &from_scenario);
    assert!(ok, "{output}");
    assert_eq!(
        stats(&from_package)["pantographs"],
        stats(&from_scenario)["pantographs"]
    );
    assert_eq!(
        std::fs::read(from_package.join("timeseries.csv")).unwrap(),
        std::fs::read(from_scenario.join("timeseries.csv")).unwrap()
    );
}

#[test]
fn two_pantographs_of_two_fmi_versions_come_back_in_their_places() {
    use contactline::cosim::RunOptions;
    use contactline::scenario::Scenario;
    use contactline::ssp::{ImportOptions, export as export_ssp, import};
    let dir = tempfile::tempdir().unwrap();
    let text = format!(
        r#"title = "two pantographs"
[simulation]
speed_kmh = 250.0
stop_time_s = 0.3
step_s = 0.001
[catenary]
fmu = "{catenary}"
[catenary.parameters]
line = "{line}"
contact_stiffness = 50000
model = "linearised"
[[pantograph]]
name = "front"
fmu = "{fmi3}"
[[pantograph]]
name = "rear/../1"
fmu = "{fmi2}"
[pantograph.parameters]
static_force = 150.0
[train]
pantograph_spacing_m = 20.0
leading_start_m = 30.0
[analysis]
start_m = 35.0
end_m = 45.0
[output]
dir = "unused"
"#,
        catenary = packaged_fmu("fmi3", "Catenary").display(),
        fmi3 = packaged_fmu("fmi3", "PantographLumped").display(),
        fmi2 = packaged_fmu("fmi2", "PantographLumped").display(),
        line = workspace()
            .join("examples/lines/short-3span.toml")
            .display(),
    );
    let original = Scenario::from_toml(&text, Path::new("two.toml"), dir.path()).unwrap();
    let package = dir.path().join("two.ssp");
    let exported = export_ssp(&original, &package, &RunOptions::default()).unwrap();
    // One file per distinct FMU, named apart.
    assert!(
        exported
            .files
            .contains(&"resources/PantographLumped.fmu".to_string())
    );
    assert!(
        exported
            .files
            .contains(&"resources/PantographLumped-2.fmu".to_string())
    );
    let imported = import(&package, &ImportOptions::default()).unwrap();
    let back = &imported.scenario;
    assert_eq!(back.start_positions_m(), [30.0, 10.0]);
    assert_eq!(back.start_positions_m(), original.start_positions_m());
    let names: Vec<&str> = back.pantographs.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["front", "rear/../1"]);
    // A component name is not a path: its parameter set is a plain file name.
    assert!(
        exported
            .files
            .contains(&"resources/rear____1.ssv".to_string())
    );
    assert_eq!(back.simulation, original.simulation);
    assert_eq!(back.analysis, original.analysis);
    // The integer stiffness is written as the real its variable is.
    assert_eq!(
        back.catenary.parameters.get("contact_stiffness"),
        Some(&Value::Real(50000.0))
    );
    assert_eq!(
        back.catenary.parameters.get("pantograph[2].static_force"),
        Some(&Value::Real(150.0))
    );
    assert_eq!(
        back.catenary.parameters.get("model"),
        Some(&Value::Text("linearised".into()))
    );
    assert_eq!(
        back.catenary.parameters.get("pantograph_count"),
        Some(&Value::Integer(2))
    );
    assert_eq!(
        back.pantographs[1].parameters.get("static_force"),
        Some(&Value::Real(150.0))
    );
    // The FMUs run from the unpacked package.
    assert!(back.catenary.fmu.starts_with(imported.directory()));
    assert_eq!(
        std::fs::read(&back.pantographs[1].fmu).unwrap(),
        std::fs::read(packaged_fmu("fmi2", "PantographLumped")).unwrap()
    );
}

const POSITION_CONNECTION: &str = "startConnector=\"head_position\" endElement=\"catenary\" endConnector=\"pantograph[1].head_position\"";
const VELOCITY_CONNECTION: &str = "startConnector=\"head_velocity\" endElement=\"catenary\" endConnector=\"pantograph[1].head_velocity\"";

/// The head position and velocity crossed onto the catenary's inputs has the coupling's shape
/// (it ran, σ 2.2 N instead of 28 N); the roles' units tell them apart.
#[test]
fn head_position_and_velocity_crossed_onto_the_catenary_are_refused() {
    let cross = |entries: &mut Vec<(String, Vec<u8>)>| {
        edit(
            entries,
            "SystemStructure.ssd",
            POSITION_CONNECTION,
            "startConnector=\"HEAD_VELOCITY\" endElement=\"catenary\" endConnector=\"pantograph[1].head_position\"",
        );
        edit(
            entries,
            "SystemStructure.ssd",
            VELOCITY_CONNECTION,
            "startConnector=\"head_position\" endElement=\"catenary\" endConnector=\"pantograph[1].head_velocity\"",
        );
        edit(
            entries,
            "SystemStructure.ssd",
            "HEAD_VELOCITY",
            "head_velocity",
        );
    };
    let stderr = refused(cross);
    assert!(
        stderr.contains(
            "leading.head_velocity -> catenary.pantograph[1].head_position: connects unit 'm/s' \
             to unit 'm'"
        ),
        "{stderr}"
    );
    // Without units on the connectors, the FMUs' variables tell the roles apart.
    let stderr = refused(|entries| {
        cross(entries);
        let entry = entries
            .iter_mut()
            .find(|(n, _)| n == "SystemStructure.ssd")
            .unwrap();
        let text = String::from_utf8(entry.1.clone()).unwrap();
        entry.1 = text
            .replace("<ssc:Real unit=\"m\"/>", "<ssc:Real/>")
            .replace("<ssc:Real unit=\"m/s\"/>", "<ssc:Real/>")
            .into_bytes();
    });
    assert!(
        stderr.contains(
            "connection leading.head_velocity -> catenary.pantograph[1].head_position (head \
             position of pantograph 1): leading.head_velocity has unit 'm/s', a head position is \
             in m"
        ),
        "{stderr}"
    );
}

/// Every transformation SSP 1.0 defines on a connection is refused, not dropped; so is a unit
/// conversion implied by different connector units.
#[test]
fn connection_transformations_and_unit_conversions_are_refused_not_dropped() {
    for transformation in [
        "<ssc:LinearTransformation factor=\"2.0\" offset=\"0.0\"/>",
        "<ssc:BooleanMappingTransformation><ssc:MapEntry source=\"true\" target=\"false\"/></ssc:BooleanMappingTransformation>",
        "<ssc:IntegerMappingTransformation><ssc:MapEntry source=\"1\" target=\"2\"/></ssc:IntegerMappingTransformation>",
        "<ssc:EnumerationMappingTransformation><ssc:MapEntry source=\"a\" target=\"b\"/></ssc:EnumerationMappingTransformation>",
    ] {
        let name = transformation[1..]
            .split([' ', '>'])
            .next()
            .unwrap()
            .to_string();
        let stderr = refused(|entries| {
            edit(
                entries,
                "SystemStructure.ssd",
                &format!("{POSITION_CONNECTION}/>"),
                &format!("{POSITION_CONNECTION}>{transformation}</ssd:Connection>"),
            )
        });
        assert!(
            stderr.contains(&format!(
                "leading.head_position -> catenary.pantograph[1].head_position: <{name}> is not \
                 applied by contactline"
            )),
            "{name}: {stderr}"
        );
    }
    let stderr = refused(|entries| {
        edit(
            entries,
            "SystemStructure.ssd",
            "<ssd:Connector name=\"pantograph[1].head_velocity\" kind=\"input\"><ssc:Real unit=\"m/s\"/>",
            "<ssd:Connector name=\"pantograph[1].head_velocity\" kind=\"input\"><ssc:Real unit=\"km/h\"/>",
        )
    });
    assert!(
        stderr.contains("connects unit 'm/s' to unit 'km/h'") || stderr.contains("km/h"),
        "{stderr}"
    );
}

/// One speed: a parameter set whose speed disagrees with the annotation is refused (the .ssv
/// drove the FMUs while the report, the band and the track check used the annotation); two
/// run annotations are refused rather than the second silently used.
#[test]
fn disagreeing_speeds_and_two_run_annotations_are_refused() {
    let stderr = refused(|entries| {
        edit(
            entries,
            "resources/catenary.ssv",
            "<ssv:Parameter name=\"speed\"><ssv:Real value=\"88.88888888888889\"/>",
            "<ssv:Parameter name=\"speed\"><ssv:Real value=\"44.44444444444444\"/>",
        )
    });
    assert!(
        stderr.contains(
            "speedKmh = 320 disagrees with the catenary parameter 'speed' = 44.44444444444444 m/s"
        ),
        "{stderr}"
    );
    let stderr = refused(|entries| {
        edit(
            entries,
            "resources/leading.ssv",
            "<ssv:Real value=\"88.88888888888889\"/>",
            "<ssv:Real value=\"50\"/>",
        )
    });
    assert!(
        stderr.contains(
            "the pantograph 'leading''s parameter 'speed' = 50 m/s (180 km/h) disagrees with the \
             package's speed 320 km/h"
        ),
        "{stderr}"
    );
    let stderr = refused(|entries| {
        let ssd = text_of(entries, "SystemStructure.ssd");
        let start = ssd
            .find("    <ssc:Annotation type=\"org.contactline.run\">")
            .unwrap();
        let end =
            ssd[start..].find("</ssc:Annotation>\n").unwrap() + start + "</ssc:Annotation>\n".len();
        let second = ssd[start..end].replace("speedKmh=\"320.0\"", "speedKmh=\"160.0\"");
        let twice = format!("{}{second}{}", &ssd[..end], &ssd[end..]);
        let entry = entries
            .iter_mut()
            .find(|(n, _)| n == "SystemStructure.ssd")
            .unwrap();
        entry.1 = twice.into_bytes();
    });
    assert!(
        stderr.contains("two ssc:Annotation type=\"org.contactline.run\""),
        "{stderr}"
    );
}

/// A pantograph component named so that it would split the record's CSV header (`a,b`) or a
/// Markdown heading (a newline, written `&#10;` in the XML) is refused with the reason, as the
/// same name in a scenario is.
#[test]
fn component_names_that_cannot_be_written_are_refused() {
    for (name, reason) in [
        ("a,b", "holds ','"),
        ("two&#10;lines", "holds the control character '\\n'"),
        ("a|b", "holds '|'"),
    ] {
        let stderr = refused(|entries| {
            let entry = entries
                .iter_mut()
                .find(|(n, _)| n == "SystemStructure.ssd")
                .unwrap();
            let ssd = String::from_utf8(entry.1.clone()).unwrap();
            assert_eq!(ssd.matches("\"leading\"").count(), 4);
            entry.1 = ssd
                .replace("\"leading\"", &format!("\"{name}\""))
                .into_bytes();
        });
        assert!(
            stderr.contains("pantograph name") && stderr.contains(reason),
            "{name}: {stderr}"
        );
    }
}

/// `run FILE.ssp --speed 160` runs the FMUs at 160 km/h (it changed only the report and the
/// stop time): the same as the scenario run with `--speed 160`, to the bit. A package whose
/// parameter set fixes the speed (no annotation) refuses `--speed`.
#[test]
fn a_speed_override_changes_what_runs_or_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let package = export(dir.path());
    let run = |input: &Path, out: &Path, extra: &[&str]| {
        let mut args = vec![
            "run",
            input.to_str().unwrap(),
            "--speed",
            "160",
            "--out",
            out.to_str().unwrap(),
            "--quiet",
        ];
        args.extend_from_slice(extra);
        contactline(dir.path(), &args)
    };
    let (from_package, from_scenario) = (dir.path().join("p"), dir.path().join("s"));
    let (ok, _, stderr) = run(&package, &from_package, &[]);
    assert!(ok, "{stderr}");
    let (ok, _, stderr) = run(&scenario(), &from_scenario, &[]);
    assert!(ok, "{stderr}");
    assert_eq!(stats(&from_package)["speed_kmh"], 160.0);
    assert_eq!(
        std::fs::read(from_package.join("timeseries.csv")).unwrap(),
        std::fs::read(from_scenario.join("timeseries.csv")).unwrap(),
        "the package did not run at the overridden speed"
    );
    let mut entries = entries(&package);
    foreign(&mut entries);
    let foreign_package = dir.path().join("foreign.ssp");
    write_zip(&foreign_package, &entries);
    let (ok, _, stderr) = run(
        &foreign_package,
        &dir.path().join("f"),
        &["--analysis-start", "10", "--analysis-end", "50"],
    );
    assert!(!ok);
    assert!(
        stderr.contains("--speed cannot change the SSP package")
            && stderr.contains("its catenary parameter 'speed' fixes the speed"),
        "{stderr}"
    );
}

/// A small package that inflates far beyond its size is refused at 32 times its size (at
/// least 64 MiB), not at the absolute 4 GiB.
#[test]
fn a_package_unpacking_to_far_more_than_its_size_is_refused() {
    assert_eq!(contactline::ssp::unpacked_cap(9_000_000), 288_000_000);
    assert_eq!(contactline::ssp::unpacked_cap(1000), 64 << 20);
    assert_eq!(contactline::ssp::unpacked_cap(1 << 40), 4 << 30);
    let stderr =
        refused(|entries| entries.push(("resources/zeros.bin".into(), vec![0; 300 << 20])));
    assert!(
        stderr.contains("unpacked size exceeds the limit of"),
        "{stderr}"
    );
}
