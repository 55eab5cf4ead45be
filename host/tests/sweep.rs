//! `contactline sweep` on a 2 × 2 study of two pantographs on a short line (the EN 50318 data on
//! 4 spans, pantographs 20 or 30 m apart, messenger tension 14 or 16 kN, 1.15 s at 320 km/h):
//! the results, a resumed sweep, a failing case and the bad inputs refused before any case runs.
//! The packaged FMUs of `cargo xtask fmus` are used.

mod support;

use std::path::{Path, PathBuf};

use support::{contactline, contactline_bounded, packaged_fmu, write_short_line};

/// Base scenario: two lumped pantographs `spacing` apart (the rear one starts at x = 0) over
/// the 4-span line, section 40–100 m.
fn base_scenario(dir: &Path, line: &Path) -> PathBuf {
    let path = dir.join("base.toml");
    std::fs::write(
        &path,
        format!(
            r#"title = "sweep test: two pantographs on 4 spans"
[simulation]
speed_kmh = 320.0
stop_time_s = 1.15
step_s = 0.0005
[catenary]
fmu = "{catenary}"
[catenary.parameters]
line = "{line}"
contact_stiffness = 50000.0
[[pantograph]]
name = "leading"
fmu = "{pantograph}"
[[pantograph]]
name = "trailing"
fmu = "{pantograph}"
[train]
pantograph_spacing_m = 20.0
[analysis]
start_m = 40.0
end_m = 100.0
[output]
dir = "unused"
"#,
            catenary = packaged_fmu("fmi3", "Catenary").display(),
            pantograph = packaged_fmu("fmi3", "PantographLumped").display(),
            line = line.display(),
        ),
    )
    .unwrap();
    path
}

/// A study on the base scenario with the given axis tables.
fn study(dir: &Path, name: &str, axes: &str) -> PathBuf {
    let line = write_short_line(dir, 4);
    base_scenario(dir, &line);
    let path = dir.join(name);
    std::fs::write(
        &path,
        format!("title = \"sweep test\"\nscenario = \"base.toml\"\n{axes}"),
    )
    .unwrap();
    path
}

const GRID: &str = r#"
[[axis]]
parameter = "train.pantograph_spacing_m"
label = "pantograph interval"
unit = "m"
values = [20.0, 30.0]

[[axis]]
parameter = "line.wires.messenger.tension"
label = "messenger tension"
unit = "N"
display_unit = "kN"
display_factor = 0.001
from = 14000.0
to = 16000.0
step = 2000.0
"#;

fn sweep(cwd: &Path, args: &[&str]) -> (bool, String, String) {
    let mut all = vec!["sweep"];
    all.extend_from_slice(args);
    contactline(cwd, &all)
}

fn csv_rows(out: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(out.join("cases.csv"))
        .unwrap()
        .lines()
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

fn column(rows: &[Vec<String>], name: &str) -> usize {
    rows[0]
        .iter()
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("no column {name} in {:?}", rows[0]))
}

fn stats(out: &Path, case: &str) -> serde_json::Value {
    serde_json::from_str(
        &std::fs::read_to_string(out.join("cases").join(case).join("stats.json")).unwrap(),
    )
    .unwrap()
}

#[test]
fn two_by_two_sweep_runs_every_case_as_contactline_run_does() {
    let dir = tempfile::tempdir().unwrap();
    let file = study(dir.path(), "study.toml", GRID);
    let out = dir.path().join("out");
    let (ok, stdout, stderr) = sweep(
        dir.path(),
        &[
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--jobs",
            "2",
        ],
    );
    assert!(ok, "{stdout}\n{stderr}");
    let rows = csv_rows(&out);
    assert_eq!(rows.len(), 5, "header + 4 cases");
    let (spacing, tension) = (
        column(&rows, "train.pantograph_spacing_m"),
        column(&rows, "line.wires.messenger.tension"),
    );
    let grid: Vec<(&str, &str)> = rows[1..]
        .iter()
        .map(|r| (r[spacing].as_str(), r[tension].as_str()))
        .collect();
    assert_eq!(
        grid,
        [
            ("20", "14000"),
            ("20", "16000"),
            ("30", "14000"),
            ("30", "16000")
        ]
    );
    assert!(rows[1..].iter().all(|r| r[1] == "done"), "{rows:?}");
    // Each case re-form-found a line of its own tension, and the tension changes the result.
    let line = std::fs::read_to_string(out.join("cases/case-001/line.toml")).unwrap();
    let messenger = line.split("[wires.messenger]").nth(1).unwrap();
    assert!(messenger.contains("tension = 16000"), "{messenger}");
    let trailing_std = column(&rows, "trailing.std_N");
    assert_ne!(rows[1][trailing_std], rows[2][trailing_std]);
    assert_ne!(rows[1][trailing_std], rows[3][trailing_std]);
    // The leading pantograph starts `interval` ahead of the trailing one.
    let scenario = std::fs::read_to_string(out.join("cases/case-002/scenario.toml")).unwrap();
    assert!(scenario.contains("pantograph_spacing_m = 30"), "{scenario}");
    for file in [
        "sweep.json",
        "report.md",
        "heatmap_actual_min.svg",
        "heatmap_stat_min.svg",
        "trailing_vs_pantograph_spacing_m.svg",
        "leading_vs_tension.svg",
    ] {
        assert!(out.join(file).is_file(), "{file} missing");
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("4 cases, 4 done, 0 failed"), "{report}");
    // A study that asks for no reference comparison (this one, at 320 km/h) gets our EN 50367
    // verdict per pantograph and none of the seed's 378 km/h columns or conclusions.
    let plain_header = rows[0].clone();
    let en50367 = column(&rows, "trailing.en50367_pass");
    assert_eq!(plain_header[en50367 + 1], "error", "{plain_header:?}");
    assert!(
        !rows[0]
            .iter()
            .any(|c| c.contains("seed") || c.contains("minima")),
        "{:?}",
        rows[0]
    );
    assert!(
        report.contains("| leading EN 50367 | trailing Fm−3σ |"),
        "{report}"
    );
    assert!(!report.contains("seed"), "{report}");

    // The same cases collected for a study that asks for the seed's comparison: its two verdict
    // columns follow our EN 50367 verdict of every pantograph, and its conclusions are in the
    // report (the comparison reads the cases' records, so nothing runs again).
    let seed_study = dir.path().join("study-seed.toml");
    let grid_with_roles = GRID
        .replace(
            "values = [20.0, 30.0]\n",
            "values = [20.0, 30.0]\nrole = \"interval\"\n",
        )
        .replace(
            "step = 2000.0\n",
            "step = 2000.0\nrole = \"messenger-tension\"\n",
        );
    std::fs::write(
        &seed_study,
        format!(
            "title = \"sweep test\"\nscenario = \"base.toml\"\ncompare = \"seed-378\"\n\
             {grid_with_roles}"
        ),
    )
    .unwrap();
    let (ok, _, stderr) = sweep(
        dir.path(),
        &[
            seed_study.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--collect",
        ],
    );
    assert!(ok, "{stderr}");
    let seed_rows = csv_rows(&out);
    let mut expected_header = plain_header.clone();
    for p in ["trailing", "leading"] {
        let at = column(&rows, &format!("{p}.en50367_pass")) + 1;
        expected_header.insert(at, format!("{p}.minima_positive"));
        expected_header.insert(at, format!("{p}.seed_criteria_pass"));
    }
    assert_eq!(seed_rows[0], expected_header);
    for (plain, seed) in rows[1..].iter().zip(&seed_rows[1..]) {
        let kept: Vec<&String> = seed
            .iter()
            .zip(&seed_rows[0])
            .filter(|(_, c)| !c.ends_with("seed_criteria_pass") && !c.ends_with("minima_positive"))
            .map(|(v, _)| v)
            .collect();
        assert_eq!(kept, plain.iter().collect::<Vec<_>>());
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        report.contains("| leading seed criteria | leading minima > 0 |")
            && report.contains("## Against the seed's conclusion (section 4.3)"),
        "{report}"
    );

    // Case 3 through `contactline run` on its own scenario gives the same statistics.
    let again = dir.path().join("again");
    let (ok, _, stderr) = contactline(
        dir.path(),
        &[
            "run",
            out.join("cases/case-003/scenario.toml").to_str().unwrap(),
            "--out",
            again.to_str().unwrap(),
            "--quiet",
        ],
    );
    assert!(ok, "{stderr}");
    let direct: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(again.join("stats.json")).unwrap()).unwrap();
    assert_eq!(
        direct["pantographs"],
        stats(&out, "case-003")["pantographs"]
    );
}

#[test]
fn killed_sweep_resumes_without_rerunning_finished_cases_and_gives_the_same_csv() {
    let dir = tempfile::tempdir().unwrap();
    let file = study(dir.path(), "study.toml", GRID);
    let file = file.to_str().unwrap();
    // The uninterrupted sweep.
    let whole = dir.path().join("whole");
    let (ok, _, stderr) = sweep(
        dir.path(),
        &[file, "--out", whole.to_str().unwrap(), "--quiet"],
    );
    assert!(ok, "{stderr}");
    // A killed one: cases 0 and 2 finished, case 1 killed mid-run (its folder has inputs and
    // an incomplete record but no stats.json), case 3 never started.
    let killed = dir.path().join("killed");
    for k in ["0", "2"] {
        let (ok, _, stderr) = sweep(
            dir.path(),
            &[file, "--out", killed.to_str().unwrap(), "--case", k],
        );
        assert!(ok, "{stderr}");
    }
    let partial = killed.join("cases/case-001");
    std::fs::create_dir_all(&partial).unwrap();
    std::fs::write(partial.join("scenario.toml"), "half written").unwrap();
    std::fs::write(partial.join("timeseries.csv"), "time_s\n0\n").unwrap();
    let finished = std::fs::read(killed.join("cases/case-000/stats.json")).unwrap();

    // Without --resume the folder is refused and left as it is.
    let (ok, _, stderr) = sweep(dir.path(), &[file, "--out", killed.to_str().unwrap()]);
    assert!(!ok);
    assert!(
        stderr.contains("already holds results of this study (2 of 4 cases finished)")
            && stderr.contains("--resume"),
        "{stderr}"
    );
    assert!(!killed.join("cases.csv").exists());

    let (ok, stdout, stderr) = sweep(
        dir.path(),
        &[file, "--out", killed.to_str().unwrap(), "--resume"],
    );
    assert!(ok, "{stderr}");
    assert!(
        stdout.contains("4 cases: 2 run now, 2 kept from before, 0 failed"),
        "{stdout}"
    );
    assert_eq!(
        std::fs::read(killed.join("cases/case-000/stats.json")).unwrap(),
        finished,
        "a finished case was run again"
    );
    assert_eq!(
        std::fs::read_to_string(killed.join("cases.csv")).unwrap(),
        std::fs::read_to_string(whole.join("cases.csv")).unwrap()
    );
}

#[test]
fn a_failing_case_is_reported_and_the_others_finish() {
    let dir = tempfile::tempdir().unwrap();
    // The Catenary FMU refuses a contact stiffness below 1 N/m when it is set: case 1 passes
    // the checks and fails inside its run.
    let file = study(
        dir.path(),
        "study.toml",
        "[[axis]]\nparameter = \"catenary.parameters.contact_stiffness\"\nvalues = [50000.0, 0.5]\n",
    );
    let out = dir.path().join("out");
    let (ok, stdout, stderr) = sweep(
        dir.path(),
        &[file.to_str().unwrap(), "--out", out.to_str().unwrap()],
    );
    assert!(!ok, "{stdout}");
    assert!(
        stderr.contains("1 of 2 cases failed") && stderr.contains("case-001"),
        "{stderr}"
    );
    assert!(stderr.contains("below min"), "{stderr}");
    let rows = csv_rows(&out);
    assert_eq!(rows[1][1], "done");
    assert_eq!(rows[2][1], "failed");
    assert!(
        rows[2].last().unwrap().contains("below min"),
        "{:?}",
        rows[2]
    );
    assert!(out.join("cases/case-000/stats.json").is_file());
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("## Failed cases"), "{report}");
}

#[test]
fn bad_studies_are_refused_before_any_case_runs() {
    let cases: [(&str, &str, &str); 9] = [
        (
            "an unknown comparison",
            "compare = \"seed-320\"\n[[axis]]\nparameter = \"train.pantograph_spacing_m\"\nvalues = [20.0]\n",
            "compare = \"seed-320\" is not a known study comparison (known: seed-378)",
        ),
        (
            "a role without a comparison",
            "[[axis]]\nparameter = \"train.pantograph_spacing_m\"\nvalues = [20.0]\nrole = \"interval\"\n",
            "axis 1 (train.pantograph_spacing_m): role = \"interval\" ties the axis to a reference \
             comparison's conclusions, but the study asks for none (set `compare = \"seed-378\"`",
        ),
        (
            "a [set] key that is also an axis",
            "[set]\n\"train.pantograph_spacing_m\" = 25.0\n[[axis]]\nparameter = \"train.pantograph_spacing_m\"\nvalues = [20.0]\n",
            "the parameter is also fixed in [set]",
        ),
        (
            "a [set] key of the line file",
            "[set]\n\"line.wires.messenger.tension\" = 15000.0\n[[axis]]\nparameter = \"train.pantograph_spacing_m\"\nvalues = [20.0]\n",
            "only keys of the base scenario can be set",
        ),
        (
            "unknown parameter",
            "[[axis]]\nparameter = \"train.pantograph_spacing_mm\"\nvalues = [20.0]\n",
            "unknown parameter: the base scenario",
        ),
        (
            "unknown line parameter",
            "[[axis]]\nparameter = \"line.wires.messenger.tensoin\"\nvalues = [1.0]\n",
            "does not set `wires.messenger.tensoin`",
        ),
        (
            "empty axis",
            "[[axis]]\nparameter = \"train.pantograph_spacing_m\"\nvalues = []\n",
            "the axis has no values",
        ),
        (
            "impossible tension",
            "[[axis]]\nparameter = \"line.wires.messenger.tension\"\nvalues = [16000.0, -1000.0]\n",
            "case case-001 (line.wires.messenger.tension = -1000) is impossible",
        ),
        (
            "impossible interval",
            "[[axis]]\nparameter = \"train.pantograph_spacing_m\"\nvalues = [20.0, 150.0]\n",
            "case case-001 (train.pantograph_spacing_m = 150) is impossible",
        ),
    ];
    for (what, axes, expected) in cases {
        let dir = tempfile::tempdir().unwrap();
        let file = study(dir.path(), "study.toml", axes);
        let out = dir.path().join("out");
        let (ok, _, stderr) = sweep(
            dir.path(),
            &[file.to_str().unwrap(), "--out", out.to_str().unwrap()],
        );
        assert!(!ok, "{what} accepted");
        assert!(stderr.contains(expected), "{what}: {stderr}");
        assert!(!out.exists(), "{what}: the output folder was created");
    }

    // A folder holding another study's results is refused and left alone.
    let dir = tempfile::tempdir().unwrap();
    let first = study(
        dir.path(),
        "first.toml",
        "[[axis]]\nparameter = \"train.pantograph_spacing_m\"\nvalues = [20.0]\n",
    );
    let second = study(
        dir.path(),
        "second.toml",
        "[[axis]]\nparameter = \"train.pantograph_spacing_m\"\nvalues = [25.0]\n",
    );
    let out = dir.path().join("out");
    let (ok, _, stderr) = sweep(
        dir.path(),
        &[
            first.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--list",
        ],
    );
    assert!(ok, "{stderr}");
    let claim = std::fs::read(out.join("sweep.json")).unwrap();
    for args in [vec![], vec!["--resume"]] {
        let mut all = vec![second.to_str().unwrap(), "--out", out.to_str().unwrap()];
        all.extend(args);
        let (ok, _, stderr) = sweep(dir.path(), &all);
        assert!(!ok);
        assert!(
            stderr.contains("it holds the results of another study"),
            "{stderr}"
        );
    }
    assert_eq!(std::fs::read(out.join("sweep.json")).unwrap(), claim);
}

/// Counts and numbers nobody bounded: too many cases (one axis or the product of axes), a
/// `max_cases` outside its range, values and display factors that are not finite or too large.
/// Each is refused at once (20 s bound, 4 GiB address space) with its numbers written compactly
/// (`1e15`, not 16 digits; `1e300`, not 301), before the output folder exists.
#[test]
fn study_sizes_and_numbers_out_of_bounds_are_refused_at_once_and_compactly() {
    let spacing =
        |values: &str| format!("[[axis]]\nparameter = \"train.pantograph_spacing_m\"\n{values}\n");
    let tension = "[[axis]]\nparameter = \"line.wires.messenger.tension\"\n\
                   from = 10000.0\nto = 19900.0\nstep = 100.0\n";
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "a range of 10^15 values",
            spacing("from = 1.0\nto = 1e15\nstep = 1.0"),
            "from = 1, to = 1e15, step = 1 gives 1e15 values, more than the limit of 1000 cases \
             (set `max_cases = N` in the study file to raise it, up to 1000000)",
        ),
        (
            "a list of 1001 values",
            spacing(&format!(
                "values = [{}]",
                (0..1001)
                    .map(|k| format!("{}.0", 20 + k))
                    .collect::<Vec<_>>()
                    .join(", ")
            )),
            "1001 values, more than the limit of 1000 cases",
        ),
        (
            "100 × 100 cases",
            format!("{}{tension}", spacing("from = 10.0\nto = 49.6\nstep = 0.4")),
            "10000 cases (100 × 100), more than the limit of 1000 (set `max_cases = N`",
        ),
        (
            "max_cases = 0",
            format!("max_cases = 0\n{}", spacing("values = [20.0]")),
            "max_cases = 0 must be 1 to 1000000",
        ),
        (
            "max_cases above the ceiling",
            format!("max_cases = 2000000\n{}", spacing("values = [20.0]")),
            "max_cases = 2000000 must be 1 to 1000000",
        ),
        (
            "three values over max_cases = 2",
            format!("max_cases = 2\n{}", spacing("values = [20.0, 25.0, 30.0]")),
            "3 values, more than the limit of 2 cases",
        ),
        (
            "a value of 1e300",
            spacing("values = [20.0, 1e300]"),
            "value 1e300 is not a finite number of magnitude at most 1e15",
        ),
        (
            "an infinite bound",
            spacing("from = 1.0\nto = inf\nstep = 1.0"),
            "from = 1, to = inf, step = 1: step must be positive, bounds finite",
        ),
        (
            "display_factor = nan",
            spacing("values = [20.0]\ndisplay_factor = nan"),
            "display_factor = NaN must be a finite number of magnitude 1e-15 to 1e15",
        ),
        (
            "display_factor = inf",
            spacing("values = [20.0]\ndisplay_factor = inf"),
            "display_factor = inf must be a finite number",
        ),
        (
            "display_factor = 1e308",
            spacing("values = [20.0]\ndisplay_factor = 1e308"),
            "display_factor = 1e308 must be a finite number",
        ),
        (
            "display_factor = 0",
            spacing("values = [20.0]\ndisplay_factor = 0.0"),
            "display_factor = 0 must be a finite number",
        ),
        (
            "a shown value above 1e15",
            spacing("values = [20.0, 30.0]\ndisplay_factor = 1e15"),
            "value 20 shown with display_factor = 1e15 is 2e16, above the largest shown magnitude 1e15",
        ),
        (
            "a value given twice",
            spacing("values = [20.0, 25.0, 20.0]"),
            "value 20 is given twice",
        ),
    ];
    for (what, axes, expected) in cases {
        let dir = tempfile::tempdir().unwrap();
        let file = study(dir.path(), "study.toml", &axes);
        let out = dir.path().join("out");
        let (ok, _, stderr) = contactline_bounded(
            dir.path(),
            &[
                "sweep",
                file.to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
                "--list",
            ],
            std::time::Duration::from_secs(20),
        );
        assert!(!ok, "{what} accepted");
        assert!(stderr.contains(expected), "{what}: {stderr}");
        assert!(
            !stderr.contains("0000000000000000"),
            "{what}: a number printed in full: {stderr}"
        );
        assert!(!out.exists(), "{what}: the output folder was created");
    }
    // max_cases raises the limit: 3 values with max_cases = 3 are listed.
    let dir = tempfile::tempdir().unwrap();
    let file = study(
        dir.path(),
        "study.toml",
        &format!("max_cases = 3\n{}", spacing("values = [20.0, 25.0, 30.0]")),
    );
    let out = dir.path().join("out");
    let (ok, stdout, stderr) = sweep(
        dir.path(),
        &[
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--list",
        ],
    );
    assert!(ok, "{stderr}");
    assert_eq!(stdout.lines().count(), 3, "{stdout}");
}

#[test]
fn set_values_reach_every_case_scenario_and_the_fingerprint() {
    let dir = tempfile::tempdir().unwrap();
    let file = study(
        dir.path(),
        "study.toml",
        "[set]\n\"catenary.parameters.model\" = \"linearised\"\n\"simulation.master\" = \"jacobi\"\n[[axis]]\nparameter = \"train.pantograph_spacing_m\"\nvalues = [20.0, 30.0]\n",
    );
    let fixed = contactline::sweep::Study::from_file(&file).unwrap();
    assert_eq!(fixed.fixed.len(), 2);
    let out = dir.path().join("out");
    for case in &fixed.cases {
        let scenario = fixed
            .prepare(case, &out.join(&case.id), &out.join(&case.id))
            .unwrap();
        assert_eq!(
            scenario.catenary.parameters.get("model"),
            Some(&contactline::scenario::ParameterValue::Text(
                "linearised".into()
            )),
            "{}",
            case.id
        );
        assert_eq!(scenario.simulation.master.as_str(), "jacobi");
    }
    // The fixed values are part of the study's identity: without them it is another study.
    let plain = study(
        dir.path(),
        "plain.toml",
        "[[axis]]\nparameter = \"train.pantograph_spacing_m\"\nvalues = [20.0, 30.0]\n",
    );
    let plain = contactline::sweep::Study::from_file(&plain).unwrap();
    assert_ne!(plain.fingerprint(), fixed.fingerprint());
}

#[test]
fn the_seed_study_and_its_scenarios_are_valid_before_anything_runs() {
    let root = support::workspace();
    for scenario in [
        "chengdu-chongqing-378.toml",
        "chengdu-chongqing-378-double.toml",
        "chengdu-chongqing-378-dsa380.toml",
    ] {
        let path = root.join("examples/scenarios").join(scenario);
        let scenario = contactline::scenario::Scenario::from_file(&path).unwrap();
        contactline::scenario::track::check_section(&scenario).unwrap();
        assert!(scenario.compare.is_some(), "{}", path.display());
    }
    let study = contactline::sweep::Study::from_file(
        &root.join("examples/studies/chengdu-chongqing-378.toml"),
    )
    .unwrap();
    // It asks for the seed's comparison (its verdict columns in cases.csv, as in
    // docs/study-378/*/cases.csv).
    assert_eq!(
        study.compare,
        Some(contactline::reference::StudyComparison::Seed378)
    );
    // Seed section 4.3: 190-230 m in 5 m steps x 19-29 kN in 2 kN steps.
    assert_eq!(study.axes[0].values.len(), 9);
    assert_eq!(study.axes[1].values, [19e3, 21e3, 23e3, 25e3, 27e3, 29e3]);
    assert_eq!(study.cases.len(), 54);
    assert_eq!(
        (study.axes[0].base_value, study.axes[1].base_value),
        (210.0, 21e3)
    );
    // Every case fits the line (the leading pantograph 230 m ahead stays on it) and its line
    // passes the line checks.
    study.check_all().unwrap();
    // A case's report names the case, not the base scenario's 210 m.
    let (scenario, _) = study
        .case_inputs(
            &study.cases[0],
            std::path::Path::new("line.toml"),
            std::path::Path::new("out"),
        )
        .unwrap();
    let scenario: toml::Table = toml::from_str(&scenario).unwrap();
    assert_eq!(
        scenario["title"].as_str().unwrap(),
        "Chengdu-Chongqing 378 km/h: pantograph interval x messenger tension (seed section 4.3): \
         case-000, pantograph interval 190 m, messenger tension 19 kN"
    );
    // The same 54 cases on the linearised catenary model.
    let linearised = contactline::sweep::Study::from_file(
        &root.join("examples/studies/chengdu-chongqing-378-linearised.toml"),
    )
    .unwrap();
    assert_eq!(linearised.axes[0].values, study.axes[0].values);
    assert_eq!(linearised.axes[1].values, study.axes[1].values);
    assert_eq!(linearised.fixed[0].key, "catenary.parameters.model");
    assert_eq!(linearised.compare, study.compare);
    linearised.check_all().unwrap();
}

#[cfg(unix)]
#[test]
fn sigterm_to_the_sweep_stops_its_running_case_starts_no_other_and_keeps_the_folder_resumable() {
    use support::{entries, send_signal, wait_for_unpacked_fmu};
    let dir = tempfile::tempdir().unwrap();
    let file = study(dir.path(), "study.toml", GRID);
    let out = dir.path().join("out");
    let tmp = dir.path().join("tmp");
    std::fs::create_dir(&tmp).unwrap();
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_contactline"))
        .current_dir(dir.path())
        .env("TMPDIR", &tmp)
        .args(["sweep", file.to_str().unwrap(), "--out"])
        .arg(&out)
        .args(["--jobs", "1", "--quiet"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // The first case's process has unpacked its FMUs; the signal goes to the sweep only (as
    // from `kill` or a service manager, not a terminal's process group), which passes it on.
    wait_for_unpacked_fmu(&tmp, &mut child);
    std::thread::sleep(std::time::Duration::from_millis(300));
    send_signal(child.id(), "TERM");
    let output = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(143), "{stderr}");
    assert!(
        stderr
            .contains("SIGTERM: the sweep stopped; 0 of 4 cases are done, 1 were stopped mid-run")
            && stderr.contains("continue with --resume"),
        "{stderr}"
    );
    let case = out.join("cases/case-000");
    let incomplete = std::fs::read_to_string(case.join("INCOMPLETE")).unwrap();
    assert!(
        incomplete.contains("interrupted by SIGTERM"),
        "{incomplete}"
    );
    assert!(
        !case.join("FAILED").exists(),
        "an interrupted case is not failed"
    );
    let log = std::fs::read_to_string(out.join("cases/case-000.log")).unwrap();
    assert!(log.contains("SIGTERM: case case-000 stopped"), "{log}");
    assert!(
        !out.join("cases/case-001").exists(),
        "a case started after the signal"
    );
    let rows = csv_rows(&out);
    assert!(rows[1..].iter().all(|r| r[1] == "pending"), "{rows:?}");
    assert!(entries(&tmp).is_empty(), "{:?}", entries(&tmp));
    // The interrupted case is pending: a resumed sweep runs it again.
    let (ok, stdout, stderr) = sweep(
        dir.path(),
        &[
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--resume",
            "--list",
        ],
    );
    assert!(ok, "{stderr}");
    assert!(
        stdout
            .lines()
            .next()
            .unwrap()
            .contains(r#""state":"pending""#),
        "{stdout}"
    );
}

#[test]
fn a_moved_checkout_keeps_its_fingerprint_and_another_line_does_not() {
    // The same study, base scenario and line in two folders, paths relative as in examples/:
    // the case scenarios name different absolute paths but are the same study.
    let write = |dir: &Path, tension: &str| {
        let line =
            std::fs::read_to_string(support::workspace().join("examples/lines/short-3span.toml"))
                .unwrap()
                .replacen("tension = 16000.0", tension, 1);
        std::fs::create_dir_all(dir.join("scenarios")).unwrap();
        std::fs::write(dir.join("scenarios/line.toml"), line).unwrap();
        let base = std::fs::read_to_string(base_scenario(dir, Path::new("line.toml"))).unwrap();
        std::fs::write(dir.join("scenarios/base.toml"), base).unwrap();
        std::fs::write(
            dir.join("study.toml"),
            "title = \"moved\"\nscenario = \"scenarios/base.toml\"\n[[axis]]\nparameter = \"train.pantograph_spacing_m\"\nvalues = [20.0, 30.0]\n",
        )
        .unwrap();
        contactline::sweep::Study::from_file(&dir.join("study.toml")).unwrap()
    };
    let here = tempfile::tempdir().unwrap();
    let there = tempfile::tempdir().unwrap();
    let a = write(here.path(), "tension = 16000.0");
    let b = write(&there.path().join("deeper"), "tension = 16000.0");
    assert_eq!(a.fingerprint(), b.fingerprint());
    let other = tempfile::tempdir().unwrap();
    let c = write(other.path(), "tension = 17000.0");
    assert_ne!(a.fingerprint(), c.fingerprint());
}

const ONE_CASE: &str = "[[axis]]\nparameter = \"train.pantograph_spacing_m\"\nvalues = [20.0]\n";

/// Links planted in a sweep folder (as `cases.csv`, `report.md`, a case's log, a case folder)
/// or given as the folder are never written through: `--resume` and `--collect` replace the
/// links with their own files and leave what the links point at as it was.
#[test]
fn links_in_or_as_a_sweep_folder_are_never_written_through() {
    let dir = tempfile::tempdir().unwrap();
    let file = study(dir.path(), "study.toml", ONE_CASE);
    let file = file.to_str().unwrap();
    let outside = dir.path().join("outside");
    std::fs::create_dir(&outside).unwrap();
    for name in ["a", "b", "c"] {
        std::fs::write(outside.join(name), "keep").unwrap();
    }
    let outside_dir = outside.join("dir");
    std::fs::create_dir(&outside_dir).unwrap();
    // The folder itself, and its `cases`, as links.
    let linked = dir.path().join("linked");
    std::os::unix::fs::symlink(&outside, &linked).unwrap();
    let (ok, _, stderr) = sweep(
        dir.path(),
        &[file, "--out", linked.to_str().unwrap(), "--list"],
    );
    assert!(!ok);
    assert!(
        stderr.contains("is a symbolic link; give the real directory"),
        "{stderr}"
    );
    let out = dir.path().join("out");
    let (ok, _, stderr) = sweep(
        dir.path(),
        &[file, "--out", out.to_str().unwrap(), "--list"],
    );
    assert!(ok, "{stderr}");
    let link = |target: &Path, name: &str| {
        let path = out.join(name);
        let _ = std::fs::remove_dir_all(&path);
        let _ = std::fs::remove_file(&path);
        std::os::unix::fs::symlink(target, &path).unwrap();
    };
    link(&outside.join("a"), "cases.csv");
    link(&outside.join("b"), "report.md");
    link(&outside.join("c"), "cases/case-000.log");
    link(&outside_dir, "cases/case-000");
    let (ok, _, stderr) = sweep(
        dir.path(),
        &[file, "--out", out.to_str().unwrap(), "--resume", "--quiet"],
    );
    assert!(ok, "{stderr}");
    for name in ["a", "b", "c"] {
        assert_eq!(
            std::fs::read_to_string(outside.join(name)).unwrap(),
            "keep",
            "{name} written through a link"
        );
    }
    assert!(
        support::entries(&outside_dir).is_empty(),
        "{:?}",
        support::entries(&outside_dir)
    );
    for name in [
        "cases.csv",
        "report.md",
        "cases/case-000.log",
        "cases/case-000",
    ] {
        let meta = std::fs::symlink_metadata(out.join(name)).unwrap();
        assert!(!meta.file_type().is_symlink(), "{name} is still a link");
    }
    assert!(out.join("cases/case-000/stats.json").is_file());
    // --collect replaces links planted after the run, including one as a plot.
    link(&outside.join("a"), "cases.csv");
    link(&outside.join("b"), "leading_vs_pantograph_spacing_m.svg");
    let (ok, _, stderr) = sweep(
        dir.path(),
        &[file, "--out", out.to_str().unwrap(), "--collect"],
    );
    assert!(ok, "{stderr}");
    for name in ["a", "b"] {
        assert_eq!(std::fs::read_to_string(outside.join(name)).unwrap(), "keep");
    }
    assert!(csv_rows(&out)[1].iter().any(|v| v == "done"));
    // `cases` as a link is refused before anything is written.
    std::fs::rename(out.join("cases"), dir.path().join("cases-moved")).unwrap();
    std::os::unix::fs::symlink(&outside, out.join("cases")).unwrap();
    let (ok, _, stderr) = sweep(
        dir.path(),
        &[file, "--out", out.to_str().unwrap(), "--collect"],
    );
    assert!(!ok);
    assert!(stderr.contains("cases is a symbolic link"), "{stderr}");
}

/// Two sweeps on one folder, or a `--resume` after `kill -9` of the sweep while its orphaned
/// case process still runs, would run the same case twice at once: the folder lock names the
/// live sweep's pid, the case lock the orphan's, and once the orphan is gone its stale lock is
/// taken over.
#[test]
fn a_sweep_folder_is_locked_by_its_sweep_and_its_running_cases() {
    use support::{send_signal, wait_for_unpacked_fmu};
    let dir = tempfile::tempdir().unwrap();
    let file = study(dir.path(), "study.toml", ONE_CASE);
    let file = file.to_str().unwrap();
    let out = dir.path().join("out");
    let tmp = dir.path().join("tmp");
    std::fs::create_dir(&tmp).unwrap();
    let mut first = std::process::Command::new(env!("CARGO_BIN_EXE_contactline"))
        .current_dir(dir.path())
        .env("TMPDIR", &tmp)
        .args(["sweep", file, "--out"])
        .arg(&out)
        .args(["--jobs", "1", "--quiet"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    wait_for_unpacked_fmu(&tmp, &mut first);
    let resume = || {
        sweep(
            dir.path(),
            &[file, "--out", out.to_str().unwrap(), "--resume", "--list"],
        )
    };
    let (ok, _, stderr) = resume();
    assert!(!ok, "a second sweep ran beside the first");
    assert!(
        stderr.contains(&format!(
            "is in use by another contactline process (pid {})",
            first.id()
        )),
        "{stderr}"
    );
    // kill -9: the sweep is gone, its case process runs on.
    first.kill().unwrap();
    first.wait().unwrap();
    let case_lock = std::fs::read_to_string(out.join("cases/case-000.lock")).unwrap();
    let orphan: u32 = case_lock
        .trim()
        .strip_prefix("pid ")
        .unwrap()
        .parse()
        .unwrap();
    let (ok, _, stderr) = resume();
    assert!(!ok, "--resume ran beside the orphaned case process");
    assert!(
        stderr.contains(&format!(
            "case case-000 of sweep folder {} is in use by another contactline process (pid \
             {orphan}), probably left running by an earlier sweep",
            out.display()
        )),
        "{stderr}"
    );
    send_signal(orphan, "KILL");
    let started = std::time::Instant::now();
    loop {
        let (ok, stdout, stderr) = resume();
        if ok {
            assert!(stdout.contains(r#""state":"pending""#), "{stdout}");
            break;
        }
        assert!(
            started.elapsed().as_secs() < 30,
            "the dead case process's lock was not taken over: {stderr}"
        );
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
}
