//! Output-directory checks on scratch directories.

use std::fs;

use super::{INCOMPLETE, MARKER, OutputDir, OutputError, TIMESERIES};

fn names(dir: &std::path::Path) -> Vec<String> {
    let mut found: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    found.sort();
    found
}

#[test]
fn a_missing_directory_is_created_locked_and_removed_again_when_abandoned() {
    let scratch = tempfile::tempdir().unwrap();
    let dir = scratch.path().join("a/b/res");
    let out = OutputDir::prepare(&dir).unwrap();
    assert_eq!(names(&dir), [MARKER]);
    let second = OutputDir::prepare(&dir).unwrap_err();
    assert!(matches!(second, OutputError::Locked { .. }), "{second}");
    assert!(
        second
            .to_string()
            .contains("in use by another contactline run (pid"),
        "{second}"
    );
    out.abandon();
    assert!(
        !scratch.path().join("a").exists(),
        "created parents removed too"
    );
}

#[test]
fn symlinks_files_and_foreign_directories_are_refused() {
    let scratch = tempfile::tempdir().unwrap();
    let real = scratch.path().join("real");
    fs::create_dir(&real).unwrap();
    let link = scratch.path().join("link");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    assert!(matches!(
        OutputDir::prepare(&link),
        Err(OutputError::Symlink(_))
    ));
    let file = scratch.path().join("file");
    fs::write(&file, "x").unwrap();
    assert!(matches!(
        OutputDir::prepare(&file),
        Err(OutputError::NotDirectory(_))
    ));
    fs::write(real.join("thesis.tex"), "x").unwrap();
    let err = OutputDir::prepare(&real).unwrap_err();
    assert!(
        err.to_string()
            .contains("1 entry that are not a contactline run's results (e.g. 'thesis.tex')"),
        "{err}"
    );
    assert_eq!(names(&real), ["thesis.tex"], "no marker left behind");
}

#[test]
fn a_read_only_directory_is_refused_before_anything_runs() {
    use std::os::unix::fs::PermissionsExt;
    let scratch = tempfile::tempdir().unwrap();
    let dir = scratch.path().join("ro");
    fs::create_dir(&dir).unwrap();
    fs::set_permissions(&dir, fs::Permissions::from_mode(0o555)).unwrap();
    let result = OutputDir::prepare(&dir);
    fs::set_permissions(&dir, fs::Permissions::from_mode(0o755)).unwrap();
    // root may write anyway; then the directory is simply usable
    if let Err(err) = result {
        assert!(err.to_string().contains("cannot write into it"), "{err}");
    }
}

#[test]
fn a_new_run_removes_the_previous_runs_files_and_streams_its_series() {
    let scratch = tempfile::tempdir().unwrap();
    let dir = scratch.path().join("res");
    let mut out = OutputDir::prepare(&dir).unwrap();
    let mut csv = out.begin(&["time_s".into(), "f_N".into()]).unwrap();
    csv.row(&[0.0, 1.5]).unwrap();
    csv.finish().unwrap();
    fs::write(dir.join("stats.json"), "{}").unwrap();
    fs::write(dir.join("extra_plot.svg"), "<svg/>").unwrap();
    out.record_files(&[
        dir.join(TIMESERIES),
        dir.join("stats.json"),
        dir.join("extra_plot.svg"),
    ])
    .unwrap();
    fs::remove_file(dir.join(INCOMPLETE)).unwrap();
    drop(out);

    // The next run accepts the directory (it lists its own files) and clears them on begin.
    let mut out = OutputDir::prepare(&dir).unwrap();
    assert!(
        dir.join("stats.json").exists(),
        "nothing removed before stepping"
    );
    let csv = out.begin(&["time_s".into()]).unwrap();
    csv.finish().unwrap();
    assert_eq!(names(&dir), [MARKER, INCOMPLETE, TIMESERIES]);
    assert_eq!(
        fs::read_to_string(dir.join(TIMESERIES)).unwrap(),
        "time_s\n"
    );
}

#[test]
fn a_link_planted_as_a_result_file_is_replaced_not_followed() {
    let scratch = tempfile::tempdir().unwrap();
    let dir = scratch.path().join("res");
    fs::create_dir(&dir).unwrap();
    let victim = scratch.path().join("victim.txt");
    fs::write(&victim, "keep me").unwrap();
    std::os::unix::fs::symlink(&victim, dir.join(TIMESERIES)).unwrap();
    let mut out = OutputDir::prepare(&dir).unwrap();
    out.begin(&["time_s".into()]).unwrap().finish().unwrap();
    assert_eq!(fs::read_to_string(&victim).unwrap(), "keep me");
    assert!(
        !fs::symlink_metadata(dir.join(TIMESERIES))
            .unwrap()
            .file_type()
            .is_symlink()
    );
}
