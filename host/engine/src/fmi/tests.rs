//! Importer tests on hand-made archives: each broken FMU must give a clear error and leave
//! nothing behind outside the temporary directory.

use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;

use super::archive::ArchiveError;
use super::model_description::{
    Causality, FmiVersion, ModelDescription, ModelDescriptionError, ValueType, Variability,
};
use super::{Fmu, FmuError, LoadOptions};

pub(crate) const FMI2_XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PantographTest" guid="{abc-123}"
  variableNamingConvention="structured">
  <CoSimulation modelIdentifier="PantographTest" canGetAndSetFMUstate="true"
    canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions><Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit><Unit name="m"/></UnitDefinitions>
  <TypeDefinitions><SimpleType name="Force"><Real quantity="Force" unit="N"/></SimpleType></TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="contact_force" valueReference="1" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/></ScalarVariable>
    <ScalarVariable name="head_position" valueReference="2" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="head_velocity" valueReference="3" causality="output" initial="exact">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <ScalarVariable name="static_force" valueReference="4" causality="parameter" variability="fixed">
      <Real unit="N" start="120"/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="5" causality="parameter" variability="fixed">
      <Integer start="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2" dependencies=""/><Unknown index="3" dependencies=""/></Outputs></ModelStructure>
</fmiModelDescription>"#;

pub(crate) const FMI3_XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PantographTest" instantiationToken="{abc-123}">
  <CoSimulation modelIdentifier="PantographTest" canGetAndSetFMUState="true"/>
  <UnitDefinitions><Unit name="N"/><Unit name="m"/><Unit name="s"/></UnitDefinitions>
  <TypeDefinitions><Float64Type name="Force" unit="N"/></TypeDefinitions>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="contact_force" valueReference="1" causality="input" declaredType="Force" start="0"/>
    <Float64 name="head_position" valueReference="2" causality="output" unit="m"/>
    <Float64 name="head_velocity" valueReference="3" causality="output" unit="m/s"/>
    <Float64 name="static_force" valueReference="4" causality="parameter" variability="tunable" unit="N" start="120"/>
    <Int32 name="mode" valueReference="5" causality="parameter" variability="fixed" start="1"/>
  </ModelVariables>
  <ModelStructure><Output valueReference="2" dependencies=""/><Output valueReference="3" dependencies=""/></ModelStructure>
</fmiModelDescription>"#;

/// Writes a zip with `entries` (name, content) to `path`.
pub(crate) fn write_zip(path: &Path, entries: &[(&str, &[u8])]) {
    let file = std::fs::File::create(path).unwrap();
    let mut zip = zip::ZipWriter::new(file);
    for (name, content) in entries {
        zip.start_file(*name, SimpleFileOptions::default()).unwrap();
        zip.write_all(content).unwrap();
    }
    zip.finish().unwrap();
}

/// A scratch area: `fmus/` for inputs, `tmp/` as the only place the loader may unpack to.
struct Scratch {
    root: tempfile::TempDir,
}

impl Scratch {
    fn new() -> Self {
        let root = tempfile::tempdir().unwrap();
        std::fs::create_dir(root.path().join("fmus")).unwrap();
        std::fs::create_dir(root.path().join("tmp")).unwrap();
        Self { root }
    }
    fn fmu(&self, name: &str) -> PathBuf {
        self.root.path().join("fmus").join(name)
    }
    fn options(&self) -> LoadOptions {
        LoadOptions {
            temp_parent: Some(self.root.path().join("tmp")),
            ..LoadOptions::default()
        }
    }
    /// Everything in the scratch area except the input FMUs.
    fn leftovers(&self) -> Vec<PathBuf> {
        let mut found = Vec::new();
        for entry in std::fs::read_dir(self.root.path()).unwrap() {
            let path = entry.unwrap().path();
            if path.ends_with("fmus") {
                continue;
            }
            if path.ends_with("tmp") {
                found.extend(std::fs::read_dir(&path).unwrap().map(|e| e.unwrap().path()));
            } else {
                found.push(path);
            }
        }
        found
    }
    fn load(&self, name: &str) -> Result<Fmu, FmuError> {
        Fmu::load(&self.fmu(name), &self.options())
    }
}

#[test]
fn the_committed_catenary_descriptions_give_the_model_start_value_in_both_versions() {
    // FMI 3 writes a String start as a child element, FMI 2 as an attribute.
    let root =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../modelDescription/Catenary");
    for file in ["FMI2.xml", "FMI3.xml"] {
        let xml = std::fs::read_to_string(root.join(file)).unwrap();
        let md = ModelDescription::parse(&xml).unwrap();
        assert_eq!(
            md.variable("model").and_then(|v| v.start.as_deref()),
            Some(catenary::parameters::DEFAULT_MODEL.name()),
            "{file}"
        );
    }
}

#[test]
fn parses_fmi2_model_description_with_units_and_flags() {
    let md = ModelDescription::parse(FMI2_XML).unwrap();
    assert_eq!(md.version, FmiVersion::V2);
    assert_eq!(md.token, "{abc-123}");
    assert_eq!(md.co_simulation.model_identifier, "PantographTest");
    assert!(md.co_simulation.can_get_and_set_state);
    assert!(md.co_simulation.can_handle_variable_step);
    assert_eq!(md.units, ["N", "m"]);
    let force = md.variable("contact_force").unwrap();
    assert_eq!(
        (force.value_reference, force.causality, force.variability),
        (1, Causality::Input, Variability::Continuous)
    );
    assert_eq!(
        force.unit.as_deref(),
        Some("N"),
        "unit through declaredType"
    );
    assert_eq!(force.value_type, ValueType::Float64);
    let parameter = md.variable("static_force").unwrap();
    assert_eq!(parameter.start.as_deref(), Some("120"));
    assert_eq!(parameter.variability, Variability::Fixed);
    assert_eq!(
        md.variable("mode").unwrap().value_type,
        ValueType::Other("Integer".into())
    );
    assert_eq!(md.variables.len(), 5);
}

#[test]
fn parses_fmi3_model_description_with_units_and_flags() {
    let md = ModelDescription::parse(FMI3_XML).unwrap();
    assert_eq!(md.version, FmiVersion::V3);
    assert_eq!(md.token, "{abc-123}");
    assert!(md.co_simulation.can_get_and_set_state);
    assert!(!md.co_simulation.can_handle_variable_step);
    assert_eq!(md.variables.len(), 6);
    assert_eq!(
        md.variable("time").unwrap().causality,
        Causality::Independent
    );
    assert_eq!(
        md.variable("contact_force").unwrap().unit.as_deref(),
        Some("N")
    );
    assert_eq!(
        md.variable("head_position").unwrap().unit.as_deref(),
        Some("m")
    );
    assert_eq!(
        md.variable("static_force").unwrap().variability,
        Variability::Tunable
    );
    assert_eq!(
        md.variable("mode").unwrap().value_type,
        ValueType::Other("Int32".into())
    );
}

#[test]
fn model_description_errors_name_the_problem() {
    let no_reference = FMI3_XML.replace(
        r#"name="head_velocity" valueReference="3""#,
        r#"name="head_velocity""#,
    );
    assert_eq!(
        ModelDescription::parse(&no_reference)
            .unwrap_err()
            .to_string(),
        "<Float64> has no valueReference attribute"
    );
    let bad_causality = FMI2_XML.replace(r#"causality="input""#, r#"causality="sideways""#);
    assert!(matches!(
        ModelDescription::parse(&bad_causality),
        Err(ModelDescriptionError::BadAttribute {
            attribute: "causality",
            ..
        })
    ));
    let no_cs = FMI3_XML.replace("<CoSimulation", "<ModelExchange");
    assert_eq!(
        ModelDescription::parse(&no_cs),
        Err(ModelDescriptionError::NoCoSimulation)
    );
    let v1 = FMI2_XML.replace(r#"fmiVersion="2.0""#, r#"fmiVersion="1.0""#);
    assert_eq!(
        ModelDescription::parse(&v1),
        Err(ModelDescriptionError::Version("1.0".into()))
    );
    assert!(matches!(
        ModelDescription::parse("<fmiModelDescription fmiVersion=\"3.0\""),
        Err(ModelDescriptionError::Xml(_)) | Err(ModelDescriptionError::Root(_))
    ));
    assert!(matches!(
        ModelDescription::parse("<other/>"),
        Err(ModelDescriptionError::Root(_))
    ));
}

#[test]
fn non_zip_file_is_rejected() {
    let scratch = Scratch::new();
    std::fs::write(scratch.fmu("text.fmu"), "this is not a zip archive").unwrap();
    let err = scratch.load("text.fmu").unwrap_err();
    assert!(
        matches!(
            &err,
            FmuError::Archive {
                source: ArchiveError::NotZip(_),
                ..
            }
        ),
        "{err}"
    );
    assert!(
        err.to_string()
            .contains("text.fmu: not a valid zip archive"),
        "{err}"
    );
    assert!(scratch.leftovers().is_empty(), "{:?}", scratch.leftovers());
}

#[test]
fn missing_file_is_rejected() {
    let scratch = Scratch::new();
    let err = scratch.load("absent.fmu").unwrap_err();
    assert!(err.to_string().contains("absent.fmu: cannot open"), "{err}");
}

#[test]
fn corrupt_zip_is_rejected() {
    let scratch = Scratch::new();
    let path = scratch.fmu("corrupt.fmu");
    let payload = vec![b'x'; 4000];
    write_zip(
        &path,
        &[
            ("modelDescription.xml", FMI2_XML.as_bytes()),
            ("resources/data.bin", &payload),
        ],
    );
    let bytes = std::fs::read(&path).unwrap();
    // Truncated: the central directory is gone.
    std::fs::write(scratch.fmu("truncated.fmu"), &bytes[..bytes.len() / 2]).unwrap();
    let err = scratch.load("truncated.fmu").unwrap_err();
    assert!(matches!(err, FmuError::Archive { .. }), "{err}");
    // Compressed data damaged: the CRC check fails while inflating.
    let mut damaged = bytes.clone();
    let start = 60; // inside the first entry's compressed data, after its local header
    for byte in &mut damaged[start..start + 40] {
        *byte ^= 0x5a;
    }
    std::fs::write(scratch.fmu("damaged.fmu"), &damaged).unwrap();
    let err = scratch.load("damaged.fmu").unwrap_err();
    assert!(
        matches!(
            &err,
            FmuError::Archive {
                source: ArchiveError::Corrupt { .. },
                ..
            }
        ),
        "{err}"
    );
    assert!(scratch.leftovers().is_empty(), "{:?}", scratch.leftovers());
}

/// Writes a zip whose entry name is `name`, by writing a same-length placeholder and patching
/// the bytes (zip writers refuse such names).
fn zip_with_raw_name(path: &Path, name: &str) {
    let placeholder: String = "Q".repeat(name.len());
    write_zip(
        path,
        &[
            ("modelDescription.xml", FMI2_XML.as_bytes()),
            (&placeholder, b"owned"),
        ],
    );
    let mut bytes = std::fs::read(path).unwrap();
    let needle = placeholder.as_bytes();
    let mut i = 0;
    while i + needle.len() <= bytes.len() {
        if &bytes[i..i + needle.len()] == needle {
            bytes[i..i + needle.len()].copy_from_slice(name.as_bytes());
            i += needle.len();
        } else {
            i += 1;
        }
    }
    std::fs::write(path, bytes).unwrap();
}

#[test]
fn zip_slip_and_absolute_entries_are_rejected_before_anything_is_written() {
    let scratch = Scratch::new();
    for (file, name, reason) in [
        ("slip.fmu", "../../evil.txt", "path contains '..'"),
        (
            "inner.fmu",
            "resources/../../evil.txt",
            "path contains '..'",
        ),
        ("absolute.fmu", "/tmp/contactline-evil.txt", "absolute path"),
        ("backslash.fmu", "..\\evil.txt", "backslash"),
    ] {
        zip_with_raw_name(&scratch.fmu(file), name);
        let err = scratch.load(file).unwrap_err();
        assert!(
            matches!(
                &err,
                FmuError::Archive {
                    source: ArchiveError::UnsafeEntry { .. },
                    ..
                }
            ),
            "{file}: {err}"
        );
        let text = err.to_string();
        assert!(text.contains(name) && text.contains(reason), "{text}");
    }
    assert!(!scratch.root.path().join("evil.txt").exists());
    assert!(!Path::new("/tmp/contactline-evil.txt").exists());
    assert!(scratch.leftovers().is_empty(), "{:?}", scratch.leftovers());
}

#[test]
fn symlink_entry_is_rejected() {
    let scratch = Scratch::new();
    let path = scratch.fmu("link.fmu");
    let file = std::fs::File::create(&path).unwrap();
    let mut zip = zip::ZipWriter::new(file);
    zip.start_file("modelDescription.xml", SimpleFileOptions::default())
        .unwrap();
    zip.write_all(FMI2_XML.as_bytes()).unwrap();
    zip.add_symlink(
        "resources/passwd",
        "/etc/passwd",
        SimpleFileOptions::default(),
    )
    .unwrap();
    zip.finish().unwrap();
    let err = scratch.load("link.fmu").unwrap_err();
    assert!(
        err.to_string()
            .contains("'resources/passwd': symbolic link"),
        "{err}"
    );
    assert!(scratch.leftovers().is_empty());
}

#[test]
fn unpacked_size_is_capped_by_bytes_actually_inflated() {
    let scratch = Scratch::new();
    let big = vec![0u8; 100_000];
    write_zip(
        &scratch.fmu("big.fmu"),
        &[
            ("modelDescription.xml", FMI2_XML.as_bytes()),
            ("resources/big.bin", &big),
        ],
    );
    let options = LoadOptions {
        max_unpacked_bytes: 50_000,
        ..scratch.options()
    };
    let err = Fmu::load(&scratch.fmu("big.fmu"), &options).unwrap_err();
    assert!(
        matches!(
            &err,
            FmuError::Archive {
                source: ArchiveError::TooLarge { limit: 50_000 },
                ..
            }
        ),
        "{err}"
    );
    assert!(scratch.leftovers().is_empty());
}

#[test]
fn missing_model_description_is_reported() {
    let scratch = Scratch::new();
    write_zip(
        &scratch.fmu("empty.fmu"),
        &[("resources/readme.txt", b"hello")],
    );
    let err = scratch.load("empty.fmu").unwrap_err();
    assert!(
        err.to_string()
            .contains("modelDescription.xml: invalid XML: cannot read"),
        "{err}"
    );
}

#[test]
fn missing_binary_for_this_platform_names_the_expected_path() {
    let scratch = Scratch::new();
    write_zip(
        &scratch.fmu("nobin2.fmu"),
        &[
            ("modelDescription.xml", FMI2_XML.as_bytes()),
            ("binaries/win64/PantographTest.dll", b"MZ"),
        ],
    );
    write_zip(
        &scratch.fmu("nobin3.fmu"),
        &[("modelDescription.xml", FMI3_XML.as_bytes())],
    );
    let err = scratch.load("nobin2.fmu").unwrap_err();
    assert!(matches!(err, FmuError::MissingBinary { .. }), "{err}");
    if cfg!(all(target_arch = "x86_64", target_os = "linux")) {
        assert!(
            err.to_string()
                .contains("binaries/linux64/PantographTest.so"),
            "{err}"
        );
        let err = scratch.load("nobin3.fmu").unwrap_err();
        assert!(
            err.to_string()
                .contains("binaries/x86_64-linux/PantographTest.so"),
            "{err}"
        );
    }
    assert!(scratch.leftovers().is_empty());
}

#[test]
fn a_binary_that_is_not_a_library_is_reported() {
    let scratch = Scratch::new();
    let folder = super::platform::binary_folder(FmiVersion::V3).unwrap();
    let entry = format!(
        "binaries/{folder}/PantographTest.{}",
        super::platform::library_extension()
    );
    write_zip(
        &scratch.fmu("garbage.fmu"),
        &[
            ("modelDescription.xml", FMI3_XML.as_bytes()),
            (&entry, b"not an ELF file"),
        ],
    );
    let err = scratch.load("garbage.fmu").unwrap_err();
    assert!(matches!(err, FmuError::Library { .. }), "{err}");
    assert!(scratch.leftovers().is_empty());
}

#[test]
fn resource_uri_is_percent_encoded() {
    assert_eq!(
        super::instance::file_uri(Path::new("/tmp/a b/ü/resources")),
        "file:///tmp/a%20b/%C3%BC/resources"
    );
}

#[test]
fn fmi3_variables_sharing_a_value_reference_are_refused_naming_both() {
    // FMI 3: every variable has its own valueReference; aliases are <Alias> children.
    let shared = FMI3_XML.replace(
        r#"name="head_velocity" valueReference="3""#,
        r#"name="head_velocity" valueReference="2""#,
    );
    let err = ModelDescription::parse(&shared).unwrap_err();
    assert!(
        matches!(
            &err,
            ModelDescriptionError::DuplicateValueReference { reference: 2, first, second, .. }
                if first == "head_position" && second == "head_velocity"
        ),
        "{err:?}"
    );
    let message = err.to_string();
    assert!(
        message.contains("'head_position'") && message.contains("'head_velocity'"),
        "{message}"
    );
    // Across types too (an input sharing an output's reference).
    let across = FMI3_XML.replace(
        r#"name="mode" valueReference="5""#,
        r#"name="mode" valueReference="1""#,
    );
    assert!(matches!(
        ModelDescription::parse(&across),
        Err(ModelDescriptionError::DuplicateValueReference { reference: 1, .. })
    ));
    // An <Alias> child is not a second variable.
    let alias = FMI3_XML.replace(
        r#"<Float64 name="head_velocity" valueReference="3" causality="output" unit="m/s"/>"#,
        r#"<Float64 name="head_velocity" valueReference="3" causality="output" unit="m/s"><Alias name="collector_velocity"/></Float64>"#,
    );
    assert_ne!(alias, FMI3_XML);
    assert!(ModelDescription::parse(&alias).is_ok());
}

#[test]
fn fmi2_value_reference_collisions_within_a_type_are_refused_unless_valid_aliases() {
    // head_position and head_velocity with different start values: not one value.
    let shared = FMI2_XML
        .replace(
            r#"name="head_velocity" valueReference="3""#,
            r#"name="head_velocity" valueReference="2""#,
        )
        .replace(
            r#"<Real unit="m/s" start="0"/>"#,
            r#"<Real unit="m/s" start="0.5"/>"#,
        );
    let err = ModelDescription::parse(&shared).unwrap_err();
    assert!(
        matches!(
            &err,
            ModelDescriptionError::DuplicateValueReference { reference: 2, first, second, .. }
                if first == "head_position" && second == "head_velocity"
        ),
        "{err:?}"
    );
    // Two settable variables (input and parameter) in one alias set.
    let settable = FMI2_XML
        .replace(
            r#"name="static_force" valueReference="4""#,
            r#"name="static_force" valueReference="1""#,
        )
        .replace(r#"<Real unit="N" start="120"/>"#, r#"<Real unit="N"/>"#);
    assert!(matches!(
        ModelDescription::parse(&settable),
        Err(ModelDescriptionError::DuplicateValueReference { reference: 1, .. })
    ));
    // The same number in another base type is not a collision (Integer 'mode' vs Real).
    let other_type = FMI2_XML.replace(
        r#"name="mode" valueReference="5""#,
        r#"name="mode" valueReference="2""#,
    );
    assert!(ModelDescription::parse(&other_type).is_ok());
    // A valid alias (one start value, one settable member at most) is accepted and known.
    let alias = FMI2_XML.replace(
        r#"<ScalarVariable name="mode""#,
        r#"<ScalarVariable name="collector_position" valueReference="2" causality="local">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="mode""#,
    );
    let md = ModelDescription::parse(&alias).unwrap();
    assert_eq!(md.aliases_of("head_position"), ["collector_position"]);
}

#[test]
fn model_identifier_must_be_a_plain_c_identifier() {
    for bad in [
        "../outside",
        "../../../../tmp/evil",
        "sub/dir",
        "/abs",
        "a.b",
        "",
        "1abc",
        "with space",
        "back\\slash",
    ] {
        let xml = FMI3_XML.replace(
            r#"modelIdentifier="PantographTest""#,
            &format!(r#"modelIdentifier="{bad}""#),
        );
        let err = ModelDescription::parse(&xml).unwrap_err();
        assert!(
            err == ModelDescriptionError::ModelIdentifier(bad.to_string()),
            "{bad:?}: {err:?}"
        );
    }
    for good in ["PantographTest", "_x1", "A_B_C"] {
        let xml = FMI3_XML.replace(
            r#"modelIdentifier="PantographTest""#,
            &format!(r#"modelIdentifier="{good}""#),
        );
        assert!(ModelDescription::parse(&xml).is_ok(), "{good}");
    }
}

#[test]
fn fmi_version_must_be_2_0_or_a_3_x_version() {
    for bad in [
        "3.junk", "3.", "3", "3.0junk", "3.0 ", "2.0.1", "2", "4.0", "3.-1",
    ] {
        let (template, from) = if bad.starts_with('2') {
            (FMI2_XML, r#"fmiVersion="2.0""#)
        } else {
            (FMI3_XML, r#"fmiVersion="3.0""#)
        };
        let xml = template.replace(from, &format!(r#"fmiVersion="{bad}""#));
        assert_eq!(
            ModelDescription::parse(&xml),
            Err(ModelDescriptionError::Version(bad.into())),
            "{bad}"
        );
    }
    for good in ["3.0", "3.1", "3.0.1", "3.0-beta.1", "3.0-alpha.2"] {
        let xml = FMI3_XML.replace(r#"fmiVersion="3.0""#, &format!(r#"fmiVersion="{good}""#));
        assert_eq!(
            ModelDescription::parse(&xml).map(|md| md.version),
            Ok(FmiVersion::V3),
            "{good}"
        );
    }
}

#[test]
fn a_model_identifier_pointing_outside_the_unpacked_fmu_is_not_loaded() {
    let scratch = Scratch::new();
    let folder = super::platform::binary_folder(FmiVersion::V3).unwrap();
    let extension = super::platform::library_extension();
    // binaries/<platform>/../../../outside.so from the unpack directory is tmp/outside.so.
    std::fs::write(
        scratch.root.path().join(format!("tmp/outside.{extension}")),
        b"x",
    )
    .unwrap();
    let xml = FMI3_XML.replace(
        r#"modelIdentifier="PantographTest""#,
        r#"modelIdentifier="../../../outside""#,
    );
    write_zip(
        &scratch.fmu("traversal.fmu"),
        &[
            ("modelDescription.xml", xml.as_bytes()),
            (
                &format!("binaries/{folder}/PantographTest.{extension}"),
                b"x",
            ),
        ],
    );
    let err = scratch.load("traversal.fmu").unwrap_err();
    assert!(
        matches!(
            &err,
            FmuError::ModelDescription {
                source: ModelDescriptionError::ModelIdentifier(_),
                ..
            }
        ),
        "{err:?}"
    );
}

#[test]
fn unpack_directories_are_private_and_stale_ones_are_removed() {
    use std::os::unix::fs::PermissionsExt;
    let scratch = Scratch::new();
    let parent = scratch.root.path().join("tmp");
    let (live, live_lock) = super::unpack_dir::create(&parent).unwrap();
    let mode = std::fs::metadata(live.path()).unwrap().permissions().mode();
    assert_eq!(mode & 0o777, 0o700, "{mode:o}");
    // A killed process: its directory stays, nobody holds its lock.
    let (dead, dead_lock) = super::unpack_dir::create(&parent).unwrap();
    let dead = dead.keep();
    drop(dead_lock);
    // Not ours: other names and links are left alone.
    std::fs::create_dir(parent.join("someone-else")).unwrap();
    assert_eq!(super::unpack_dir::remove_stale(&parent), 1);
    assert!(!dead.exists());
    assert!(live.path().is_dir());
    assert!(parent.join("someone-else").is_dir());
    drop(live_lock);
}
