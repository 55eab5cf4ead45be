//! Property-based fuzzing of the host's input readers: the model-description parser, the FMU
//! archive reader and the scenario parser get generated and mutated inputs. Each case must end
//! within a time bound with an error or a valid result, never a panic. The hostile probes of
//! issue 12 are kept as small files in `tests/fixtures/hostile/`; big inputs are built here.
//!
//! The sweep's study reader and the SSP description reader get the same treatment (mutated
//! study files and studies generated with hostile numbers; mutated `.ssd` and `.ssv` texts of
//! an exported package, kept in `tests/fixtures/ssp/`).
//!
//! About 5 500 cases in all, a few seconds optimised.

use std::io::Write;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::Duration;

use contactline::scenario::Scenario;
use contactline_engine::fmi::archive::{self, ArchiveError};
use contactline_engine::fmi::model_description::{FmiVersion, ModelDescription};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};

use contactline::ssp::model::parse_ssd;

/// Time one case may take (parsing a few kB takes microseconds; a hang fails the test).
const CASE_LIMIT: Duration = Duration::from_secs(10);

/// Runs `f` on its own thread and fails when it panics or takes longer than [`CASE_LIMIT`].
fn bounded<T: Send + 'static>(what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (send, receive) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = send.send(std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)));
    });
    match receive.recv_timeout(CASE_LIMIT) {
        Ok(Ok(value)) => value,
        Ok(Err(_)) => panic!("{what}: panicked"),
        Err(_) => panic!("{what}: no answer within {CASE_LIMIT:?}"),
    }
}

fn fixture(name: &str) -> String {
    std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures")
            .join(name),
    )
    .unwrap()
}

fn hostile_probes(extension: &str) -> Vec<(String, String)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/hostile");
    let mut probes: Vec<(String, String)> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == extension))
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read_to_string(&p).unwrap(),
            )
        })
        .collect();
    probes.sort();
    assert!(
        !probes.is_empty(),
        "no *.{extension} probes in {}",
        dir.display()
    );
    probes
}

/// Model descriptions the parser accepts: ours, committed in `modelDescription/`.
fn valid_model_descriptions() -> Vec<String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription");
    let mut found = Vec::new();
    for model in ["PantographLumped", "PantographMultibody", "Catenary"] {
        for version in ["FMI2", "FMI3"] {
            found.push(
                std::fs::read_to_string(root.join(model).join(format!("{version}.xml"))).unwrap(),
            );
        }
    }
    found
}

/// What a successful parse must satisfy.
fn check_valid(md: &ModelDescription) {
    let id = &md.co_simulation.model_identifier;
    assert!(
        !id.is_empty()
            && !id.starts_with(|c: char| c.is_ascii_digit())
            && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'),
        "modelIdentifier {id:?} accepted"
    );
    if md.version == FmiVersion::V3 {
        let mut references: Vec<u32> = md.variables.iter().map(|v| v.value_reference).collect();
        references.sort_unstable();
        references.dedup();
        assert_eq!(
            references.len(),
            md.variables.len(),
            "duplicate FMI 3 reference accepted"
        );
    }
}

/// Edits that break inputs in the ways a hostile or broken file would.
#[derive(Debug, Clone)]
enum Mutation {
    Truncate(usize),
    FlipByte(usize, u8),
    Insert(usize, String),
    Delete(usize, usize),
    Duplicate(usize, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let snippet = prop_oneof![
        Just("\"".to_string()),
        Just("<".to_string()),
        Just("/>".to_string()),
        Just("&lol;".to_string()),
        Just("<!DOCTYPE x [<!ENTITY a \"aaaa\">]>".to_string()),
        Just(" valueReference=\"1\"".to_string()),
        Just(" modelIdentifier=\"../x\"".to_string()),
        Just("\u{0}".to_string()),
        Just("]]>".to_string()),
        Just("=".to_string()),
        Just("[".to_string()),
        Just("nan".to_string()),
        Just("1e400".to_string()),
        Just("\n[[pantograph]]\n".to_string()),
        "[ -~]{0,12}",
    ];
    prop_oneof![
        any::<usize>().prop_map(Mutation::Truncate),
        (any::<usize>(), any::<u8>()).prop_map(|(i, b)| Mutation::FlipByte(i, b)),
        (any::<usize>(), snippet).prop_map(|(i, s)| Mutation::Insert(i, s)),
        (any::<usize>(), 0usize..64).prop_map(|(i, n)| Mutation::Delete(i, n)),
        (any::<usize>(), 0usize..64).prop_map(|(i, n)| Mutation::Duplicate(i, n)),
    ]
}

fn apply(text: &[u8], mutations: &[Mutation]) -> Vec<u8> {
    let mut bytes = text.to_vec();
    for m in mutations {
        let at = |i: usize| {
            if bytes.is_empty() {
                0
            } else {
                i % (bytes.len() + 1)
            }
        };
        match m {
            Mutation::Truncate(i) => bytes.truncate(at(*i)),
            Mutation::FlipByte(i, b) => {
                if !bytes.is_empty() {
                    let i = i % bytes.len();
                    bytes[i] ^= b | 1;
                }
            }
            Mutation::Insert(i, s) => {
                let i = at(*i);
                bytes.splice(i..i, s.bytes());
            }
            Mutation::Delete(i, n) => {
                let i = at(*i);
                let end = (i + n).min(bytes.len());
                bytes.drain(i..end);
            }
            Mutation::Duplicate(i, n) => {
                let i = at(*i);
                let end = (i + n).min(bytes.len());
                let copy = bytes[i..end].to_vec();
                bytes.splice(end..end, copy);
            }
        }
    }
    bytes
}

fn runner(cases: u32) -> TestRunner {
    TestRunner::new(Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    })
}

#[test]
fn hostile_model_description_probes_are_refused() {
    for (name, xml) in hostile_probes("xml") {
        let result = bounded(&name, move || ModelDescription::parse(&xml).map(|_| ()));
        assert!(result.is_err(), "{name} accepted");
    }
}

#[test]
fn big_model_descriptions_are_parsed_or_refused_in_bounded_time() {
    // 200 000 variables (≈ 20 MB); deep nesting; a 10 MB attribute.
    let mut many = String::from(
        r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="t"><CoSimulation modelIdentifier="M"/><ModelVariables>"#,
    );
    for i in 0..200_000 {
        many.push_str(&format!(
            r#"<Float64 name="x{i}" valueReference="{i}" causality="output"/>"#
        ));
    }
    many.push_str("</ModelVariables></fmiModelDescription>");
    let parsed = bounded("200 000 variables", move || {
        ModelDescription::parse(&many).map(|md| md.variables.len())
    });
    assert_eq!(parsed.unwrap(), 200_000);
    let deep = format!(
        r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="t"><CoSimulation modelIdentifier="M"/>{}{}</fmiModelDescription>"#,
        "<a>".repeat(100_000),
        "</a>".repeat(100_000)
    );
    bounded("deep nesting", move || {
        ModelDescription::parse(&deep).map(|_| ())
    })
    .unwrap();
    let wide = format!(
        r#"<fmiModelDescription fmiVersion="3.0" modelName="{}" instantiationToken="t"><CoSimulation modelIdentifier="M"/></fmiModelDescription>"#,
        "m".repeat(10 << 20)
    );
    bounded("10 MB attribute", move || {
        ModelDescription::parse(&wide).map(|_| ())
    })
    .unwrap();
}

#[test]
fn mutated_model_descriptions_never_panic_and_valid_results_hold_the_rules() {
    let mut seeds = valid_model_descriptions();
    seeds.push(fixture("test_catenary.xml").replace("SUPPORTS", ""));
    for seed in &seeds {
        check_valid(&ModelDescription::parse(seed).unwrap());
    }
    let seeds = std::sync::Arc::new(seeds);
    runner(1500)
        .run(
            &(0usize..64, proptest::collection::vec(mutation(), 1..6)),
            |(seed, mutations)| {
                let seeds = seeds.clone();
                let bytes = apply(seeds[seed % seeds.len()].as_bytes(), &mutations);
                let text = String::from_utf8_lossy(&bytes).into_owned();
                if let Ok(md) = bounded("mutated model description", move || {
                    ModelDescription::parse(&text)
                }) {
                    check_valid(&md);
                }
                Ok(())
            },
        )
        .unwrap();
}

/// A generated model description: random variables with random (often colliding) references,
/// types, causalities and identifiers.
fn generated_model_description() -> impl Strategy<Value = String> {
    let version = prop_oneof![
        Just("2.0".to_string()),
        Just("3.0".to_string()),
        Just("3.1".to_string()),
        Just("3.junk".to_string()),
        "[0-9.]{1,5}",
    ];
    let identifier = prop_oneof![
        Just("M".to_string()),
        Just("../M".to_string()),
        "[A-Za-z_./]{0,8}"
    ];
    let variable = (
        "[a-z]{1,3}",
        0u32..6,
        prop_oneof![
            Just("Float64"),
            Just("Int32"),
            Just("Boolean"),
            Just("Real"),
            Just("Integer")
        ],
        prop_oneof![
            Just("input"),
            Just("output"),
            Just("parameter"),
            Just("local"),
            Just("bogus")
        ],
        any::<bool>(),
    );
    (version, identifier, proptest::collection::vec(variable, 0..12)).prop_map(
        |(version, identifier, variables)| {
            let fmi2 = version.starts_with('2');
            let mut xml = format!(
                r#"<fmiModelDescription fmiVersion="{version}" modelName="M" guid="g" instantiationToken="t"><CoSimulation modelIdentifier="{identifier}"/><ModelVariables>"#
            );
            for (name, reference, kind, causality, start) in variables {
                let start = if start { r#" start="1""# } else { "" };
                if fmi2 {
                    xml.push_str(&format!(
                        r#"<ScalarVariable name="{name}" valueReference="{reference}" causality="{causality}"><{kind}{start}/></ScalarVariable>"#
                    ));
                } else {
                    xml.push_str(&format!(
                        r#"<{kind} name="{name}" valueReference="{reference}" causality="{causality}"{start}/>"#
                    ));
                }
            }
            xml.push_str("</ModelVariables></fmiModelDescription>");
            xml
        },
    )
}

#[test]
fn generated_model_descriptions_never_panic_and_valid_results_hold_the_rules() {
    runner(1000)
        .run(&generated_model_description(), |xml| {
            if let Ok(md) = bounded("generated model description", move || {
                ModelDescription::parse(&xml)
            }) {
                check_valid(&md);
            }
            Ok(())
        })
        .unwrap();
}

/// Entry names an archive may carry, hostile ones included.
fn entry_name() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("modelDescription.xml".to_string()),
        Just("binaries/x86_64-linux/M.so".to_string()),
        Just("../escape".to_string()),
        Just("a/../../escape".to_string()),
        Just("/abs/path".to_string()),
        Just("back\\slash".to_string()),
        Just("resources/".to_string()),
        Just("./resources/x".to_string()),
        "[a-z]{1,6}(/[a-z]{1,6}){0,3}",
    ]
}

fn zip_bytes(entries: &[(String, Vec<u8>, bool)]) -> Vec<u8> {
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    for (name, content, deflate) in entries {
        let method = if *deflate {
            zip::CompressionMethod::Deflated
        } else {
            zip::CompressionMethod::Stored
        };
        let options = zip::write::SimpleFileOptions::default().compression_method(method);
        // The writer itself may refuse a name; that entry is then left out.
        if zip.start_file(name.as_str(), options).is_ok() {
            let _ = zip.write_all(content);
        }
    }
    zip.finish().map(|c| c.into_inner()).unwrap_or_default()
}

/// Every path under `root`, relative; a path outside it fails the test.
fn files_under(root: &Path) -> Vec<std::path::PathBuf> {
    let mut found = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let meta = std::fs::symlink_metadata(&path).unwrap();
            assert!(
                !meta.file_type().is_symlink(),
                "link {} written",
                path.display()
            );
            if meta.is_dir() {
                stack.push(path.clone());
            }
            found.push(path);
        }
    }
    found
}

#[test]
fn generated_and_mutated_archives_are_extracted_safely_or_refused() {
    const CAP: u64 = 64 << 10;
    let entries = proptest::collection::vec(
        (
            entry_name(),
            prop_oneof![
                proptest::collection::vec(any::<u8>(), 0..256),
                (0usize..(256 << 10)).prop_map(|n| vec![0u8; n]),
            ],
            any::<bool>(),
        ),
        0..6,
    );
    runner(500)
        .run(
            &(entries, proptest::collection::vec(mutation(), 0..3)),
            |(entries, mutations)| {
                let bytes = apply(&zip_bytes(&entries), &mutations);
                let scratch = tempfile::tempdir().unwrap();
                let inside = scratch.path().join("inside");
                std::fs::create_dir(&inside).unwrap();
                let target = inside.clone();
                let result = bounded("archive", move || {
                    archive::extract(std::io::Cursor::new(bytes), &target, CAP)
                });
                // Nothing beside `inside`, nothing big inside it.
                let outside: Vec<_> = std::fs::read_dir(scratch.path())
                    .unwrap()
                    .map(|e| e.unwrap().file_name())
                    .collect();
                prop_assert_eq!(outside, vec![std::ffi::OsString::from("inside")]);
                let total: u64 = files_under(&inside)
                    .iter()
                    .filter_map(|p| std::fs::symlink_metadata(p).ok())
                    .filter(|m| m.is_file())
                    .map(|m| m.len())
                    .sum();
                prop_assert!(total <= CAP + 1, "{} bytes written", total);
                if let Err(ArchiveError::TooLarge { limit }) = result {
                    prop_assert_eq!(limit, CAP);
                }
                Ok(())
            },
        )
        .unwrap();
}

#[test]
fn hostile_scenario_probes_are_refused() {
    for (name, text) in hostile_probes("toml") {
        let result = bounded(&name, move || {
            Scenario::from_toml(&text, Path::new("probe.toml"), Path::new(".")).map(|_| ())
        });
        assert!(result.is_err(), "{name} accepted");
    }
}

#[test]
fn mutated_scenarios_never_panic_and_valid_results_are_runnable_sizes() {
    let seeds = std::sync::Arc::new(vec![
        contactline::scenario::BUILTIN_DEFAULT.to_string(),
        std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/scenarios/en50318-320.toml"),
        )
        .unwrap(),
    ]);
    runner(1000)
        .run(
            &(0usize..8, proptest::collection::vec(mutation(), 1..5)),
            |(seed, mutations)| {
                let bytes = apply(seeds[seed % seeds.len()].as_bytes(), &mutations);
                let text = String::from_utf8_lossy(&bytes).into_owned();
                let result = bounded("mutated scenario", move || {
                    Scenario::from_toml(&text, Path::new("fuzz.toml"), Path::new("."))
                });
                if let Ok(scenario) = result {
                    let steps = scenario.step_count();
                    prop_assert!(
                        (1..=contactline::scenario::MAX_STEPS).contains(&steps),
                        "{} steps accepted",
                        steps
                    );
                    prop_assert!(scenario.simulation.step_s.is_finite());
                    prop_assert!(scenario.speed_m_s().is_finite() && scenario.speed_m_s() > 0.0);
                }
                Ok(())
            },
        )
        .unwrap();
}

/// A folder with a base scenario (the built-in default on the short 3-span line) for studies.
fn study_folder() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    std::fs::copy(
        root.join("examples/lines/short-3span.toml"),
        dir.path().join("line.toml"),
    )
    .unwrap();
    let base = contactline::scenario::BUILTIN_DEFAULT.replace(
        "[[pantograph]]",
        "[catenary.parameters]\nline = \"line.toml\"\n\n[[pantograph]]",
    );
    std::fs::write(dir.path().join("base.toml"), base).unwrap();
    dir
}

const STUDY_SEED: &str = r#"title = "fuzz"
scenario = "base.toml"
max_cases = 50

[[axis]]
parameter = "train.pantograph_spacing_m"
label = "interval"
unit = "m"
from = 190.0
to = 230.0
step = 5.0

[[axis]]
parameter = "line.wires.messenger.tension"
unit = "N"
display_unit = "kN"
display_factor = 0.001
values = [19000.0, 21000.0]
"#;

/// What an accepted study must satisfy: a bounded number of cases, finite values in range.
fn check_study(study: &contactline::sweep::Study) -> Result<(), TestCaseError> {
    use contactline::sweep::study::{MAX_AXIS_MAGNITUDE, MAX_CASES_CEILING};
    prop_assert!(!study.cases.is_empty() && study.cases.len() <= MAX_CASES_CEILING);
    let product: usize = study.axes.iter().map(|a| a.values.len()).product();
    prop_assert_eq!(product, study.cases.len());
    for axis in &study.axes {
        for &v in &axis.values {
            prop_assert!(
                v.is_finite() && v.abs() <= MAX_AXIS_MAGNITUDE,
                "value {}",
                v
            );
            let shown = axis.display(v);
            prop_assert!(
                shown.is_finite() && shown.abs() <= MAX_AXIS_MAGNITUDE,
                "shown {}",
                shown
            );
        }
    }
    Ok(())
}

/// Reads `text` as `study.toml` in `dir`, bounded in time.
fn read_study(
    dir: &Path,
    text: Vec<u8>,
) -> Result<contactline::sweep::Study, contactline::sweep::StudyError> {
    let path = dir.join("study.toml");
    std::fs::write(&path, text).unwrap();
    bounded("study", move || contactline::sweep::Study::from_file(&path))
}

#[test]
fn mutated_studies_never_panic_and_accepted_ones_are_bounded() {
    let dir = study_folder();
    check_study(&read_study(dir.path(), STUDY_SEED.into()).unwrap()).unwrap();
    let accepted = AtomicUsize::new(0);
    runner(400)
        .run(&proptest::collection::vec(mutation(), 1..5), |mutations| {
            if let Ok(study) = read_study(dir.path(), apply(STUDY_SEED.as_bytes(), &mutations)) {
                check_study(&study)?;
                accepted.fetch_add(1, Ordering::Relaxed);
            }
            Ok(())
        })
        .unwrap();
    // The accepted path is exercised too, not only the refusals.
    assert!(accepted.into_inner() > 0);
}

/// Numbers a hostile study may hold.
fn hostile_number() -> impl Strategy<Value = String> {
    prop_oneof![
        (-1e6f64..1e6).prop_map(|v| format!("{v:?}")),
        (1u32..400).prop_map(|n| format!("{n}.0")),
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("1e308".to_string()),
        Just("1e15".to_string()),
        Just("1e16".to_string()),
        Just("0.0".to_string()),
        Just("-0.0".to_string()),
        Just("1e-300".to_string()),
        Just("5e-324".to_string()),
    ]
}

#[test]
fn generated_studies_with_hostile_numbers_never_panic_and_accepted_ones_are_bounded() {
    let dir = study_folder();
    let axis = (
        prop_oneof![
            Just("train.pantograph_spacing_m"),
            Just("line.wires.messenger.tension"),
            Just("simulation.speed_kmh"),
        ],
        prop_oneof![
            proptest::collection::vec(hostile_number(), 0..6)
                .prop_map(|v| format!("values = [{}]", v.join(", "))),
            (hostile_number(), hostile_number(), hostile_number())
                .prop_map(|(a, b, c)| format!("from = {a}\nto = {b}\nstep = {c}")),
        ],
        proptest::option::of(hostile_number()),
    );
    let max_cases = proptest::option::of(prop_oneof![
        Just(0i64),
        Just(1),
        Just(1000),
        Just(2_000_000),
        Just(-1),
        0i64..5000,
    ]);
    let accepted = AtomicUsize::new(0);
    runner(600)
        .run(
            &(max_cases, proptest::collection::vec(axis, 1..4)),
            |(max_cases, axes)| {
                let mut text = String::from("title = \"fuzz\"\nscenario = \"base.toml\"\n");
                if let Some(n) = max_cases {
                    text.push_str(&format!("max_cases = {n}\n"));
                }
                for (parameter, values, factor) in &axes {
                    text.push_str(&format!(
                        "[[axis]]\nparameter = \"{parameter}\"\n{values}\n"
                    ));
                    if let Some(f) = factor {
                        text.push_str(&format!("display_factor = {f}\n"));
                    }
                }
                if let Ok(study) = read_study(dir.path(), text.into_bytes()) {
                    check_study(&study)?;
                    let limit = match max_cases {
                        Some(n) => n as usize,
                        None => contactline::sweep::study::DEFAULT_MAX_CASES,
                    };
                    prop_assert!(study.cases.len() <= limit);
                    accepted.fetch_add(1, Ordering::Relaxed);
                }
                Ok(())
            },
        )
        .unwrap();
    assert!(accepted.into_inner() > 0);
}

fn ssp_fixture(name: &str) -> String {
    fixture(&format!("ssp/{name}"))
}

/// What an accepted system structure must satisfy: unique component names, connections
/// between existing connectors, no input driven twice, a finite run speed.
fn check_package(package: &contactline::ssp::model::Package) -> Result<(), TestCaseError> {
    let names: Vec<&str> = package.components.iter().map(|c| c.name.as_str()).collect();
    let mut unique = names.clone();
    unique.sort_unstable();
    unique.dedup();
    prop_assert_eq!(unique.len(), names.len());
    let mut ends = Vec::new();
    for c in &package.connections {
        for (element, connector) in [
            (&c.start_element, &c.start_connector),
            (&c.end_element, &c.end_connector),
        ] {
            if let Some(element) = element {
                let component = package.component(element);
                prop_assert!(component.is_some(), "{} has no element", c);
                prop_assert!(
                    component
                        .unwrap()
                        .connectors
                        .iter()
                        .any(|k| &k.name == connector),
                    "{} has no connector",
                    c
                );
            }
        }
        let end = (c.end_element.clone(), c.end_connector.clone());
        prop_assert!(!ends.contains(&end), "{} driven twice", c);
        ends.push(end);
    }
    if let Some(run) = &package.run {
        prop_assert!(run.speed_kmh.is_finite());
    }
    Ok(())
}

#[test]
fn mutated_ssp_descriptions_and_parameter_sets_never_panic_and_accepted_ones_hold_the_rules() {
    let ssd = ssp_fixture("SystemStructure.ssd");
    let ssvs = std::sync::Arc::new([ssp_fixture("catenary.ssv"), ssp_fixture("leading.ssv")]);
    let parse = |ssd: String, ssv_mutations: Vec<Mutation>| {
        let ssvs = ssvs.clone();
        bounded("ssd", move || {
            let read = |source: &str| -> Result<String, contactline::ssp::SspError> {
                let text = if source.ends_with("catenary.ssv") {
                    &ssvs[0]
                } else {
                    &ssvs[1]
                };
                Ok(String::from_utf8_lossy(&apply(text.as_bytes(), &ssv_mutations)).into_owned())
            };
            parse_ssd(&ssd, &read)
        })
    };
    check_package(&parse(ssd.clone(), Vec::new()).unwrap()).unwrap();
    let accepted = AtomicUsize::new(0);
    let extra = prop_oneof![
        Just(Mutation::Insert(
            0,
            "<ssc:LinearTransformation factor=\"2\"/>".into()
        )),
        Just(Mutation::Insert(
            0,
            "<ssc:Annotation type=\"org.contactline.run\"><cl:Run xmlns:cl=\"urn:contactline:ssp\" title=\"t\" speedKmh=\"nan\" stepSize=\"1e308\" master=\"jacobi\" hold=\"sample\" analysisStart=\"0\" analysisEnd=\"1\" filter=\"butterworth\"/></ssc:Annotation>".into()
        )),
        mutation(),
    ];
    runner(800)
        .run(
            &(
                proptest::collection::vec(extra, 1..5),
                proptest::collection::vec(mutation(), 0..3),
            ),
            |(mutations, ssv_mutations)| {
                let text = String::from_utf8_lossy(&apply(ssd.as_bytes(), &mutations)).into_owned();
                if let Ok(package) = parse(text, ssv_mutations) {
                    check_package(&package)?;
                    accepted.fetch_add(1, Ordering::Relaxed);
                }
                Ok(())
            },
        )
        .unwrap();
    assert!(accepted.into_inner() > 0);
}
