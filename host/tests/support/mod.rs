//! What the host's integration tests share: where the workspace and the packaged FMUs are,
//! the short test line with more spans, and running the `contactline` binary.
// Each test binary uses only some of these.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// The workspace root.
pub fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// A packaged FMU of `cargo xtask fmus` (`version` "fmi2" or "fmi3"), asserted to exist.
pub fn packaged_fmu(version: &str, model: &str) -> PathBuf {
    let path = workspace().join(format!("target/fmu/{version}/{model}.fmu"));
    assert!(
        path.is_file(),
        "{} missing: run `cargo xtask fmus`",
        path.display()
    );
    path
}

/// `examples/lines/short-3span.toml` with `spans` spans (same catenary, more central spans),
/// written into `dir`.
pub fn write_short_line(dir: &Path, spans: usize) -> PathBuf {
    let three_spans =
        std::fs::read_to_string(workspace().join("examples/lines/short-3span.toml")).unwrap();
    let longer = three_spans
        .replacen("count = 3", &format!("count = {spans}"), 1)
        .replacen("last_support = 3", &format!("last_support = {spans}"), 1);
    if spans != 3 {
        assert_ne!(three_spans, longer, "short-3span.toml changed its layout");
    }
    let path = dir.join(format!("line-{spans}.toml"));
    std::fs::write(&path, longer).unwrap();
    path
}

/// Runs the `contactline` binary in `cwd`: (exit status 0, stdout, stderr).
pub fn contactline(cwd: &Path, args: &[&str]) -> (bool, String, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_contactline"))
        .current_dir(cwd)
        .args(args)
        .output()
        .unwrap();
    (
        output.status.success(),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// Sends `signal` ("INT", "TERM", "HUP") to process `pid` with kill(1).
pub fn send_signal(pid: u32, signal: &str) {
    let status = Command::new("kill")
        .arg(format!("-{signal}"))
        .arg(pid.to_string())
        .status()
        .unwrap();
    assert!(status.success(), "kill -{signal} {pid}");
}

/// The names in `dir`, sorted (none when it does not exist).
pub fn entries(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map(|d| {
            d.map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

/// Waits (at most 5 min) until `dir` holds an unpacked FMU (`contactline-fmu-*`): a
/// co-simulation has started; panics if `child` ends first.
pub fn wait_for_unpacked_fmu(dir: &Path, child: &mut std::process::Child) {
    let started = std::time::Instant::now();
    while !entries(dir)
        .iter()
        .any(|n| n.starts_with("contactline-fmu-"))
    {
        if let Some(status) = child.try_wait().unwrap() {
            panic!("the process ended ({status}) before unpacking an FMU");
        }
        assert!(
            started.elapsed() < std::time::Duration::from_secs(300),
            "no FMU unpacked in {} after 5 min",
            dir.display()
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}

/// Runs the `contactline` binary in `cwd` as [`contactline`] does, but with its address space
/// capped at 4 GiB and killed after `limit`: a test of an input that would block or fill the
/// memory fails (panics) instead of hanging the test run or the machine.
pub fn contactline_bounded(
    cwd: &Path,
    args: &[&str],
    limit: std::time::Duration,
) -> (bool, String, String) {
    let mut child = Command::new("sh")
        .current_dir(cwd)
        .arg("-c")
        .arg("ulimit -v 4194304 && exec \"$0\" \"$@\"")
        .arg(env!("CARGO_BIN_EXE_contactline"))
        .args(args)
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    while child.try_wait().unwrap().is_none() {
        if started.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("contactline {args:?}: still running after {limit:?}");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let output = child.wait_with_output().unwrap();
    (
        output.status.success(),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// Makes a FIFO at `path` (mkfifo(1)).
pub fn make_fifo(path: &Path) {
    let status = Command::new("mkfifo").arg(path).status().unwrap();
    assert!(status.success(), "mkfifo {}", path.display());
}
