//! Scenario parsing: the built-in default, the annotated example and rejected files.

use std::path::Path;

use super::{MasterKind, ParameterValue, Scenario, ScenarioError};

fn example_path() -> &'static Path {
    Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/scenarios/en50318-320.toml"
    ))
}

#[test]
fn builtin_default_is_the_en50318_case_at_320_kmh() {
    let s = Scenario::builtin_default().unwrap();
    assert_eq!(s.simulation.speed_kmh, 320.0);
    assert_eq!(s.simulation.step_s, 5e-4);
    assert_eq!(s.simulation.master, MasterKind::GaussSeidel);
    assert_eq!(s.step_count(), 8000);
    assert_eq!(s.catenary.fmu, Path::new("target/fmu/fmi3/Catenary.fmu"));
    assert_eq!(s.pantographs.len(), 1);
    assert_eq!(
        s.pantographs[0].fmu,
        Path::new("target/fmu/fmi3/PantographLumped.fmu")
    );
    assert_eq!((s.analysis.start_m, s.analysis.end_m), (220.0, 330.0));
}

#[test]
fn annotated_example_equals_the_builtin_default_up_to_paths() {
    let example = Scenario::from_file(example_path()).unwrap();
    let mut builtin = Scenario::builtin_default().unwrap();
    let base = example_path().parent().unwrap();
    builtin.catenary.fmu = base.join("../../target/fmu/fmi3/Catenary.fmu");
    builtin.pantographs[0].fmu = base.join("../../target/fmu/fmi3/PantographLumped.fmu");
    builtin.output.dir = base.join("../../out/en50318-320");
    assert_eq!(example, builtin);
}

fn parse(text: &str) -> Result<Scenario, ScenarioError> {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.toml");
    std::fs::write(&path, text).unwrap();
    Scenario::from_file(&path)
}

const MINIMAL: &str = r#"
title = "t"
[simulation]
speed_kmh = 250.0
stop_time_s = 1.0
[catenary]
fmu = "c.fmu"
[catenary.parameters]
line = "en50318"
contact_stiffness = 50000.0
pantograph_count = 2
[[pantograph]]
name = "a"
fmu = "/abs/p.fmu"
[pantograph.variables]
contact_force = "Fc"
[analysis]
start_m = 10.0
end_m = 20.0
[output]
dir = "out"
"#;

#[test]
fn minimal_file_gets_defaults_and_relative_paths() {
    let s = parse(MINIMAL).unwrap();
    assert_eq!(s.simulation.step_s, 5e-4);
    assert_eq!(s.simulation.master, MasterKind::GaussSeidel);
    assert!(s.catenary.fmu.is_absolute() && s.catenary.fmu.ends_with("c.fmu"));
    assert_eq!(s.pantographs[0].fmu, Path::new("/abs/p.fmu"));
    assert_eq!(s.pantographs[0].variables.contact_force, "Fc");
    assert_eq!(s.pantographs[0].variables.head_position, "head_position");
    assert_eq!(
        s.catenary.parameters["line"],
        ParameterValue::Text("en50318".into())
    );
    assert_eq!(
        s.catenary.parameters["pantograph_count"],
        ParameterValue::Integer(2)
    );
    assert_eq!(
        s.catenary.parameters["contact_stiffness"],
        ParameterValue::Real(50000.0)
    );
}

#[test]
fn bad_files_are_rejected_with_the_reason() {
    let typo = MINIMAL.replace("speed_kmh", "sped_kmh");
    let err = parse(&typo).unwrap_err().to_string();
    assert!(err.contains("sped_kmh"), "{err}");
    let fraction = MINIMAL.replace("stop_time_s = 1.0", "stop_time_s = 1.00025");
    let err = parse(&fraction).unwrap_err().to_string();
    assert!(err.contains("whole number of steps"), "{err}");
    let negative = MINIMAL.replace("speed_kmh = 250.0", "speed_kmh = -1.0");
    assert!(
        parse(&negative)
            .unwrap_err()
            .to_string()
            .contains("must be positive")
    );
    let window = MINIMAL.replace("end_m = 20.0", "end_m = 5.0");
    assert!(parse(&window).unwrap_err().to_string().contains("end_m"));
    let master = MINIMAL.replace(
        "stop_time_s = 1.0",
        "stop_time_s = 1.0\nmaster = \"newton\"",
    );
    assert!(parse(&master).unwrap_err().to_string().contains("newton"));
    let missing = Scenario::from_file(Path::new("/nonexistent/s.toml")).unwrap_err();
    assert!(missing.to_string().contains("cannot read"));
}

#[test]
fn overrides_replace_fmus_add_pantographs_and_keep_whole_steps() {
    use super::overrides::Overrides;
    let mut s = Scenario::builtin_default().unwrap();
    s.apply(&Overrides {
        pantographs: vec!["a.fmu".into(), "b.fmu".into()],
        speed_kmh: Some(250.0),
        step_s: Some(2.5e-4),
        master: Some(MasterKind::Iterative),
        ..Overrides::default()
    })
    .unwrap();
    assert_eq!(s.pantographs.len(), 2);
    assert_eq!(s.pantographs[0].name, "leading");
    assert_eq!(s.pantographs[0].fmu, Path::new("a.fmu"));
    assert_eq!(s.pantographs[1].fmu, Path::new("b.fmu"));
    assert_eq!(s.pantographs[1].behind_m, None);
    assert_eq!(s.behind_m(1), 200.0);
    // the leading one starts 200 m ahead of the trailing one, which starts at the line start
    assert_eq!(s.start_positions_m(), vec![200.0, 0.0]);
    assert_eq!(s.simulation.master, MasterKind::Iterative);
    // 4 s at 320 km/h takes the single pantograph to 355.6 m; the trailing one, starting at
    // 0 m, gets there at 250 km/h after 5.12 s = 20480 steps of 0.25 ms
    assert_eq!(s.step_count(), 20480);
    assert!((s.simulation.stop_time_s - 5.12).abs() < 1e-9);
    let err = s
        .apply(&Overrides {
            speed_kmh: Some(-3.0),
            ..Overrides::default()
        })
        .unwrap_err();
    assert!(
        err.to_string().contains("speed_kmh = -3 must be positive"),
        "{err}"
    );
}

#[test]
fn pantograph_positions_follow_spacing_behind_and_leading_start() {
    let two = MINIMAL.replace(
        "[analysis]",
        "[[pantograph]]\nname = \"b\"\nfmu = \"p.fmu\"\n[[pantograph]]\nname = \"c\"\nfmu = \"p.fmu\"\nbehind_m = 150.0\n[train]\npantograph_spacing_m = 60.0\n[analysis]",
    );
    let s = parse(&two).unwrap();
    assert_eq!(
        (0..3).map(|i| s.behind_m(i)).collect::<Vec<_>>(),
        vec![0.0, 60.0, 150.0]
    );
    assert_eq!(s.start_positions_m(), vec![150.0, 90.0, 0.0]);
    let placed = two.replace("[analysis]", "leading_start_m = 400.0\n[analysis]");
    assert_eq!(
        parse(&placed).unwrap().start_positions_m(),
        vec![400.0, 340.0, 250.0]
    );
    let unordered = two.replace("behind_m = 150.0", "behind_m = 30.0");
    let err = parse(&unordered).unwrap_err().to_string();
    assert!(
        err.contains("'c' is 30 m behind the leading one, not behind pantograph 'b' (60 m)"),
        "{err}"
    );
    let spacing = two.replace("pantograph_spacing_m = 60.0", "pantograph_spacing_m = -5.0");
    let err = parse(&spacing).unwrap_err().to_string();
    assert!(
        err.contains("pantograph_spacing_m = -5 must be positive"),
        "{err}"
    );
    let leading_behind = MINIMAL.replace("name = \"a\"", "name = \"a\"\nbehind_m = 3.0");
    let err = parse(&leading_behind).unwrap_err().to_string();
    assert!(
        err.contains("'a' leads, so its behind_m must be 0"),
        "{err}"
    );
}
