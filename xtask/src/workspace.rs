//! Where things are: workspace root, the cargo binary, the real target directory.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, Result, bail};

/// The workspace root (parent of `xtask/`).
///
/// Taken from `CARGO_MANIFEST_DIR` as `cargo run` sets it at run time, so a binary built from
/// another checkout into a shared target directory still works on the checkout that runs it;
/// the compile-time value is the fallback.
pub fn root() -> PathBuf {
    let manifest_dir = std::env::var_os("CARGO_MANIFEST_DIR")
        .map_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")), PathBuf::from);
    manifest_dir
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

/// The cargo that runs us.
pub fn cargo() -> Command {
    let mut command = Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()));
    command.current_dir(root());
    command
}

/// The target directory cargo builds into (honours `CARGO_TARGET_DIR`).
///
/// # Errors
/// When `cargo metadata` fails or prints something unexpected.
pub fn target_dir() -> Result<PathBuf> {
    let output = cargo()
        .args(["metadata", "--format-version", "1", "--no-deps"])
        .output()
        .context("running cargo metadata")?;
    if !output.status.success() {
        bail!(
            "cargo metadata failed: {}",
            String::from_utf8_lossy(&output.stderr)
        );
    }
    let metadata: serde_json::Value =
        serde_json::from_slice(&output.stdout).context("parsing cargo metadata")?;
    let dir = metadata["target_directory"]
        .as_str()
        .context("cargo metadata has no target_directory")?;
    Ok(PathBuf::from(dir))
}

/// Where packaged FMUs go: always `<workspace>/target/fmu`, whatever the target directory.
pub fn fmu_dir() -> PathBuf {
    root().join("target").join("fmu")
}

/// Run `command`, failing with its description if it does not exit 0.
///
/// # Errors
/// When the command cannot start or exits non-zero.
pub fn run(command: &mut Command) -> Result<()> {
    let description = format!("{command:?}");
    let status = command
        .status()
        .with_context(|| format!("starting {description}"))?;
    if !status.success() {
        bail!("{description} failed with {status}");
    }
    Ok(())
}
