//! `contactline` command-line failures: clear message, non-zero exit, nothing written.

use std::path::{Path, PathBuf};

mod support;
use support::{contactline, contactline_bounded, make_fifo, packaged_fmu};

fn entries(dir: &Path) -> Vec<PathBuf> {
    let mut found: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    found.sort();
    found
}

#[test]
fn bare_run_without_the_catenary_fmu_says_what_is_missing() {
    let cwd = tempfile::tempdir().unwrap();
    let (ok, _, stderr) = contactline(cwd.path(), &["run", "--quiet"]);
    assert!(!ok);
    assert!(
        stderr.contains("catenary FMU not found: target/fmu/fmi3/Catenary.fmu"),
        "{stderr}"
    );
    assert!(stderr.contains("cargo xtask fmus"), "{stderr}");
    assert!(entries(cwd.path()).is_empty(), "{:?}", entries(cwd.path()));
}

#[test]
fn a_file_that_is_not_an_fmu_is_rejected() {
    let cwd = tempfile::tempdir().unwrap();
    std::fs::write(cwd.path().join("notes.fmu"), "plain text").unwrap();
    let (ok, _, stderr) = contactline(
        cwd.path(),
        &[
            "run",
            "--catenary",
            "notes.fmu",
            "--pantograph",
            packaged_fmu("fmi3", "PantographLumped").to_str().unwrap(),
            "--out",
            "res",
        ],
    );
    assert!(!ok);
    assert!(
        stderr.contains("notes.fmu: not a valid zip archive"),
        "{stderr}"
    );
    assert_eq!(entries(cwd.path()), [cwd.path().join("notes.fmu")]);
}

#[test]
fn a_pantograph_fmu_as_catenary_lacks_the_catenary_interface() {
    let cwd = tempfile::tempdir().unwrap();
    let fmu = packaged_fmu("fmi3", "PantographLumped");
    let (ok, _, stderr) = contactline(
        cwd.path(),
        &[
            "run",
            "--catenary",
            fmu.to_str().unwrap(),
            "--pantograph",
            fmu.to_str().unwrap(),
            "--out",
            "res",
        ],
    );
    assert!(!ok);
    assert!(
        stderr.contains(
            "does not have the catenary interface: no variable 'pantograph[1].head_position'"
        ),
        "{stderr}"
    );
    assert!(entries(cwd.path()).is_empty());
}

#[test]
fn bad_arguments_and_scenarios_exit_non_zero() {
    let cwd = tempfile::tempdir().unwrap();
    let (ok, _, stderr) = contactline(cwd.path(), &["run", "--speed=-5"]);
    assert!(!ok);
    assert!(
        stderr.contains("speed_kmh = -5 must be positive"),
        "{stderr}"
    );
    let (ok, _, stderr) = contactline(cwd.path(), &["run", "missing.toml"]);
    assert!(!ok);
    assert!(
        stderr.contains("scenario missing.toml: cannot read"),
        "{stderr}"
    );
    let (ok, _, stderr) = contactline(cwd.path(), &["run", "--master", "newton"]);
    assert!(!ok);
    assert!(stderr.contains("newton"), "{stderr}");
    assert!(entries(cwd.path()).is_empty());
}

#[test]
fn study_and_sweep_jobs_outside_1_to_64_are_refused() {
    let cwd = tempfile::tempdir().unwrap();
    for jobs in ["0", "65", "100000"] {
        for args in [
            vec!["cosim-study", "--jobs", jobs],
            vec!["sweep", "study.toml", "--out", "out", "--jobs", jobs],
        ] {
            let (ok, _, stderr) = contactline(cwd.path(), &args);
            assert!(!ok, "{args:?} accepted");
            assert!(stderr.contains("1..=64"), "{args:?}: {stderr}");
        }
    }
    assert!(entries(cwd.path()).is_empty());
}

#[test]
fn a_speed_that_implies_too_many_steps_is_refused_at_once() {
    let cwd = tempfile::tempdir().unwrap();
    let started = std::time::Instant::now();
    let (ok, _, stderr) = contactline(cwd.path(), &["run", "--speed", "1e-300"]);
    assert!(!ok);
    assert!(
        stderr.contains("communication steps, more than the maximum of 2000000"),
        "{stderr}"
    );
    assert!(started.elapsed().as_secs() < 60);
    assert!(entries(cwd.path()).is_empty());
}

#[test]
fn a_load_error_names_its_cause_once() {
    let cwd = tempfile::tempdir().unwrap();
    std::fs::write(cwd.path().join("notes.fmu"), "plain text").unwrap();
    let (ok, _, stderr) = contactline(
        cwd.path(),
        &[
            "run",
            "--catenary",
            "notes.fmu",
            "--pantograph",
            packaged_fmu("fmi3", "PantographLumped").to_str().unwrap(),
            "--out",
            "res",
        ],
    );
    assert!(!ok);
    let cause = "not a valid zip archive";
    assert_eq!(stderr.matches(cause).count(), 1, "{stderr}");
    let (ok, _, stderr) = contactline(cwd.path(), &["run", "missing.toml"]);
    assert!(!ok);
    let io = "No such file or directory";
    assert_eq!(stderr.matches(io).count(), 1, "{stderr}");
}

#[test]
fn a_communication_step_above_the_catenary_time_step_maximum_names_the_step() {
    // The catenary integrates with the communication step: 0.05 s ended mid-run in "iteration
    // matrix is not positive definite"; now it is refused when set, naming the step and the
    // limit the Catenary FMU declares, before any line is built.
    let cwd = tempfile::tempdir().unwrap();
    let fmus = [
        "--catenary",
        packaged_fmu("fmi3", "Catenary").to_str().unwrap(),
        "--pantograph",
        packaged_fmu("fmi3", "PantographLumped").to_str().unwrap(),
    ]
    .map(str::to_string);
    let mut args: Vec<&str> = vec!["run", "--quiet", "--step", "0.05", "--out", "res"];
    args.extend(fmus.iter().map(String::as_str));
    let (ok, _, stderr) = contactline(cwd.path(), &args);
    assert!(!ok);
    assert!(
        stderr.contains(
            "communication step 0.05 s: the catenary integrates with the communication step"
        ) && stderr.contains("time_step: value 0.05 is above max 0.002"),
        "{stderr}"
    );
    // The monolithic run checks the same range (catenary::parameters).
    let (ok, _, stderr) = contactline(
        cwd.path(),
        &[
            "run",
            "--quiet",
            "--monolithic",
            "--step",
            "0.05",
            "--out",
            "res",
        ],
    );
    assert!(!ok);
    assert!(
        stderr.contains("time_step = 0.05 is out of range") && stderr.contains("at most 0.002 s"),
        "{stderr}"
    );
    assert!(entries(cwd.path()).is_empty(), "{:?}", entries(cwd.path()));
}

#[test]
fn printing_into_a_closed_pipe_neither_panics_nor_fails() {
    // The reading end is closed before the program starts, so every write to stdout gets
    // EPIPE (Rust ignores SIGPIPE): what `contactline sweep --list | head -1` meets after one line.
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let cwd = tempfile::tempdir().unwrap();
    let study = support::workspace().join("examples/studies/chengdu-chongqing-378.toml");
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_contactline"))
        .current_dir(cwd.path())
        .args(["sweep", study.to_str().unwrap(), "--out", "study", "--list"])
        .stdout(writer)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(output.status.success(), "{:?}: {stderr}", output.status);
}

/// What each input that is not a regular file is: `/dev/zero` (endless), a FIFO (blocks until
/// a writer comes) and a link to `/dev/zero`, made in `dir`; (name, path).
fn files_that_are_not_files(dir: &Path) -> Vec<(&'static str, PathBuf)> {
    let fifo = dir.join("fifo.toml");
    make_fifo(&fifo);
    let link = dir.join("zero.toml");
    std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
    vec![
        ("/dev/zero", PathBuf::from("/dev/zero")),
        ("a FIFO", fifo),
        ("a link to /dev/zero", link),
    ]
}

/// A scenario, a study, a record or an FMU that is not a regular file would fill the memory or
/// block forever; each is refused at once, naming the file and what it is (an FMU that is a
/// device is not "not found").
#[test]
fn every_input_file_that_is_not_a_regular_file_is_refused_at_once() {
    let cwd = tempfile::tempdir().unwrap();
    let limit = std::time::Duration::from_secs(20);
    let line = support::write_short_line(cwd.path(), 3);
    let catenary = packaged_fmu("fmi3", "Catenary")
        .to_str()
        .unwrap()
        .to_string();
    for (what, path) in files_that_are_not_files(cwd.path()) {
        let path = path.to_str().unwrap();
        let scenario = |name: &str, parameter_file: &str, line: &str| {
            let file = cwd.path().join(name);
            std::fs::write(
                &file,
                format!(
                    "title = \"t\"\n[simulation]\nspeed_kmh = 320.0\nstop_time_s = 0.1\n\
                     step_s = 0.0005\n[catenary]\nfmu = \"c.fmu\"\n[catenary.parameters]\n\
                     line = \"{line}\"\n[[pantograph]]\nname = \"p\"\nfmu = \"p.fmu\"\n\
                     {parameter_file}[analysis]\nstart_m = 10.0\nend_m = 20.0\n[output]\ndir = \"o\"\n"
                ),
            )
            .unwrap();
            file
        };
        let line = line.to_str().unwrap();
        let with_parameter_file = scenario(
            "parameters.toml",
            &format!("parameter_file = \"{path}\"\n"),
            line,
        );
        let with_line = scenario("line.toml", "", path);
        let study = |name: &str, base: &str| {
            let file = cwd.path().join(name);
            std::fs::write(
                &file,
                format!(
                    "title = \"t\"\nscenario = \"{base}\"\n[[axis]]\n\
                     parameter = \"simulation.speed_kmh\"\nvalues = [300.0, 320.0]\n"
                ),
            )
            .unwrap();
            file.to_str().unwrap().to_string()
        };
        let study_of_base = study("base-study.toml", path);
        let study_of_line = study("line-study.toml", with_line.to_str().unwrap());
        let runs: Vec<(&str, Vec<&str>)> = vec![
            ("run scenario", vec!["run", "--quiet", path]),
            (
                "parameter_file",
                vec!["run", "--quiet", with_parameter_file.to_str().unwrap()],
            ),
            ("study file", vec!["sweep", path, "--out", "s", "--list"]),
            (
                "base scenario",
                vec!["sweep", &study_of_base, "--out", "s", "--list"],
            ),
            (
                "base line",
                vec!["sweep", &study_of_line, "--out", "s", "--list"],
            ),
            ("validate --from-csv", vec!["validate", "--from-csv", path]),
            (
                "export-ssp scenario",
                vec!["export-ssp", path, "--out", "x.ssp"],
            ),
            ("catenary FMU", vec!["run", "--quiet", "--catenary", path]),
            (
                "pantograph FMU",
                vec![
                    "run",
                    "--quiet",
                    "--catenary",
                    &catenary,
                    "--pantograph",
                    path,
                ],
            ),
        ];
        for (place, args) in runs {
            if place == "base line" && !path.ends_with(".toml") {
                continue; // a `line` not ending in .toml is a built-in line's name
            }
            let (ok, _, stderr) = contactline_bounded(cwd.path(), &args, limit);
            assert!(!ok, "{place} = {what} accepted");
            assert!(
                stderr.contains(path)
                    && (stderr.contains("not a regular file but a device")
                        || stderr.contains("not a regular file but a FIFO")),
                "{place} = {what}: {stderr}"
            );
        }
    }
    assert!(!cwd.path().join("s").exists() && !cwd.path().join("x.ssp").exists());
}

/// A scenario or a study one byte over the 1 MiB cap is refused naming the cap, not read whole.
#[test]
fn input_files_above_their_size_cap_are_refused_naming_the_cap() {
    let cwd = tempfile::tempdir().unwrap();
    let big = cwd.path().join("big.toml");
    let mut text = "# padding\n".repeat((1 << 20) / 10);
    text.push_str("# a little more than 1 MiB\n");
    std::fs::write(&big, text).unwrap();
    let limit = std::time::Duration::from_secs(20);
    for args in [
        vec!["run", "--quiet", "big.toml"],
        vec!["sweep", "big.toml", "--out", "s", "--list"],
    ] {
        let (ok, _, stderr) = contactline_bounded(cwd.path(), &args, limit);
        assert!(!ok, "{args:?}");
        assert!(
            stderr.contains("big.toml")
                && stderr.contains("larger than the limit of 1048576 bytes (1 MiB)"),
            "{args:?}: {stderr}"
        );
    }
}

/// Rust writes 1e300 as 301 digits; a message names such a number in exponent form.
#[test]
fn extreme_numbers_in_scenario_messages_are_written_compactly() {
    let cwd = tempfile::tempdir().unwrap();
    for (args, expected) in [
        (
            vec!["run", "--speed=-1e300"],
            "speed_kmh = -1e300 must be positive",
        ),
        (
            vec!["run", "--step", "1e-300"],
            "at step_s = 1e-300 s is 4.000e300 communication steps",
        ),
        (
            vec!["run", "--pantograph-spacing=-1e200"],
            "pantograph_spacing_m = -1e200 must be positive",
        ),
        (
            vec![
                "run",
                "--analysis-start",
                "1e300",
                "--analysis-end",
                "2e300",
            ],
            "the analysis section 2e300 m; it needs stop_time_s >= 2.2500e298 s",
        ),
        (
            vec!["run", "--analysis-start=-1e300", "--analysis-end", "100"],
            "not before the analysis section -1e300 m to 100 m",
        ),
    ] {
        let (ok, _, stderr) = contactline(cwd.path(), &args);
        assert!(!ok, "{args:?}");
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
        assert!(stderr.len() < 600, "{args:?}: {stderr}");
    }
    assert!(entries(cwd.path()).is_empty());
}

/// The FMUs' own refusals of an extreme value (read from their log) and the monolithic run's
/// name the value in exponent form too.
#[test]
fn extreme_numbers_in_fmu_and_monolithic_messages_are_written_compactly() {
    let cwd = tempfile::tempdir().unwrap();
    let fmus = [
        "--catenary",
        packaged_fmu("fmi3", "Catenary").to_str().unwrap(),
        "--pantograph",
        packaged_fmu("fmi3", "PantographLumped").to_str().unwrap(),
    ]
    .map(str::to_string);
    let fmus: Vec<&str> = fmus.iter().map(String::as_str).collect();
    for (mut args, expected) in [
        (
            vec!["run", "--step", "1e300"],
            "time_step: value 1e300 is above max 0.002",
        ),
        (
            vec!["run", "--speed", "1e300"],
            "speed 2.777777777777778e299 m/s (1.0e300 km/h) is at or above the contact-wire \
             wave speed",
        ),
        (
            vec!["run", "--newton-relative-tolerance", "1e300"],
            "newton_relative_tolerance: value 1e300 is above max 1",
        ),
        (
            vec![
                "run",
                "--monolithic",
                "--newton-relative-tolerance",
                "1e300",
            ],
            "'newton_relative_tolerance' = 1e300 1 is out of range [0, 1]",
        ),
    ] {
        if !args.contains(&"--monolithic") {
            args.extend(&fmus);
        }
        args.extend(["--quiet", "--out", "res"]);
        let (ok, _, stderr) = contactline(cwd.path(), &args);
        assert!(!ok, "{args:?}");
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
        assert!(
            !stderr.contains("0000000000000000000000"),
            "{args:?}: {stderr}"
        );
    }
    assert!(entries(cwd.path()).is_empty(), "{:?}", entries(cwd.path()));
}

/// An output that is an input (the scenario, an FMU it packages), a link or a FIFO is refused
/// before anything is written, and the file stays as it was.
#[test]
fn outputs_that_are_inputs_links_or_not_regular_files_are_refused() {
    let cwd = tempfile::tempdir().unwrap();
    let dir = cwd.path();
    let catenary = dir.join("Catenary.fmu");
    std::fs::copy(packaged_fmu("fmi3", "Catenary"), &catenary).unwrap();
    let pantograph = packaged_fmu("fmi3", "PantographLumped");
    let scenario = dir.join("scenario.toml");
    let text = std::fs::read_to_string(support::workspace().join("host/src/scenario/default.toml"))
        .unwrap()
        .replace("target/fmu/fmi3/Catenary.fmu", catenary.to_str().unwrap())
        .replace(
            "target/fmu/fmi3/PantographLumped.fmu",
            pantograph.to_str().unwrap(),
        );
    std::fs::write(&scenario, &text).unwrap();
    let fmu_bytes = std::fs::read(&catenary).unwrap();
    let outside = dir.join("outside.ssp");
    std::fs::write(&outside, "keep").unwrap();
    let link = dir.join("link.ssp");
    std::os::unix::fs::symlink(&outside, &link).unwrap();
    let fifo = dir.join("fifo.ssp");
    make_fifo(&fifo);
    let limit = std::time::Duration::from_secs(60);
    for (out, expected) in [
        (&scenario, "is the input"),
        (&catenary, "is the input"),
        (&link, "is a symbolic link"),
        (&fifo, "is not a regular file"),
    ] {
        let (ok, _, stderr) = contactline_bounded(
            dir,
            &[
                "export-ssp",
                "scenario.toml",
                "--out",
                out.to_str().unwrap(),
            ],
            limit,
        );
        assert!(!ok, "export-ssp --out {} accepted", out.display());
        assert!(stderr.contains(expected), "{}: {stderr}", out.display());
    }
    assert_eq!(std::fs::read_to_string(&scenario).unwrap(), text);
    assert_eq!(std::fs::read(&catenary).unwrap(), fmu_bytes);
    assert_eq!(std::fs::read_to_string(&outside).unwrap(), "keep");
    assert!(std::fs::symlink_metadata(&link).unwrap().is_symlink());
    // cosim-study --out: the scenario or a link; validate --suite: a FIFO (checked before the
    // suite's runs); statics --out: a link to a folder.
    for (args, expected) in [
        (
            vec!["validate", "--suite", "fifo.ssp", "--skip-fmu"],
            "is not a regular file",
        ),
        (
            vec!["cosim-study", "scenario.toml", "--out", "scenario.toml"],
            "is the input",
        ),
        (
            vec!["cosim-study", "scenario.toml", "--out", "link.ssp"],
            "is a symbolic link",
        ),
    ] {
        let (ok, _, stderr) = contactline_bounded(dir, &args, limit);
        assert!(!ok, "{args:?}");
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
    }
    assert_eq!(std::fs::read_to_string(&scenario).unwrap(), text);
    let target = dir.join("elsewhere");
    std::fs::create_dir(&target).unwrap();
    std::os::unix::fs::symlink(&target, dir.join("statics-link")).unwrap();
    let line = support::write_short_line(dir, 3);
    let (ok, _, stderr) = contactline_bounded(
        dir,
        &["statics", line.to_str().unwrap(), "--out", "statics-link"],
        limit,
    );
    assert!(!ok);
    assert!(stderr.contains("is a symbolic link"), "{stderr}");
    assert!(support::entries(&target).is_empty());
}

/// A pantograph name that would split the CSV columns or the Markdown tables it goes into
/// (`a,b`, a quote, a newline, a backtick, `|`, `<`), or a title with a newline, is refused
/// before anything runs, naming the name and the reason.
#[test]
fn names_and_titles_that_cannot_be_written_are_refused_with_the_reason() {
    let cwd = tempfile::tempdir().unwrap();
    let default =
        std::fs::read_to_string(support::workspace().join("host/src/scenario/default.toml"))
            .unwrap();
    let title = "title = \"EN 50318 reference case, 320 km/h, one pantograph\"";
    assert!(default.contains(title) && default.contains("name = \"leading\""));
    for (name, reason) in [
        ("a,b", "holds ','"),
        ("say \\\"x\\\"", "holds '\"'"),
        ("two\\nlines", "holds the control character '\\n'"),
        ("tab\\there", "holds the control character '\\t'"),
        ("`code`", "holds '`'"),
        ("a|b", "holds '|'"),
        ("<b>", "holds '<'"),
    ] {
        let text = default.replace("name = \"leading\"", &format!("name = \"{name}\""));
        std::fs::write(cwd.path().join("s.toml"), text).unwrap();
        for command in ["run", "export-ssp"] {
            let mut args = vec![command, "s.toml"];
            if command == "export-ssp" {
                args.extend(["--out", "x.ssp"]);
            }
            let (ok, _, stderr) = contactline(cwd.path(), &args);
            assert!(!ok, "{command} with pantograph name {name} accepted");
            assert!(
                stderr.contains("pantograph name") && stderr.contains(reason),
                "{command} {name}: {stderr}"
            );
        }
    }
    let text = default.replace(title, "title = \"one\\n# two\"");
    std::fs::write(cwd.path().join("s.toml"), text).unwrap();
    let (ok, _, stderr) = contactline(cwd.path(), &["run", "s.toml"]);
    assert!(!ok);
    assert!(
        stderr.contains("title \"one\\n# two\" holds the control character '\\n'"),
        "{stderr}"
    );
    assert_eq!(entries(cwd.path()), [cwd.path().join("s.toml")]);
}
