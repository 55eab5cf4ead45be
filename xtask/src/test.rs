//! `cargo xtask test`: everything CI runs, in order — package the FMUs, make the Python venv,
//! `cargo test --workspace --release`, then pytest on `tests/python`.

use std::path::Path;
use std::process::Command;

use anyhow::{Context, Result, bail};

use crate::package::build_and_package_all;
use crate::workspace::{cargo, root, run};

/// Create `<workspace>/.venv` and install `tests/python/requirements.txt` when it changed.
///
/// # Errors
/// When python3 or pip fail.
pub fn ensure_venv() -> Result<std::path::PathBuf> {
    let root = root();
    let venv = root.join(".venv");
    let python = venv.join("bin").join("python");
    let requirements = root.join("tests").join("python").join("requirements.txt");
    let wanted = std::fs::read_to_string(&requirements)
        .with_context(|| format!("reading {}", requirements.display()))?;
    let stamp = venv.join("requirements.installed");
    if !python.is_file() {
        run(Command::new("python3").args(["-m", "venv"]).arg(&venv))
            .context("creating the Python venv (is python3-venv installed?)")?;
    }
    if std::fs::read_to_string(&stamp).ok().as_deref() != Some(wanted.as_str()) {
        run(Command::new(&python).args(["-m", "pip", "install", "--quiet", "--upgrade", "pip"]))?;
        run(Command::new(&python)
            .args(["-m", "pip", "install", "--quiet", "-r"])
            .arg(&requirements))?;
        std::fs::write(&stamp, wanted)?;
    }
    Ok(python)
}

fn pytest(python: &Path) -> Result<()> {
    let status = Command::new(python)
        .current_dir(root())
        .args([
            "-m",
            "pytest",
            "-p",
            "no:cacheprovider",
            "tests/python",
            "-ra",
            "-v",
        ])
        .status()
        .context("starting pytest")?;
    match status.code() {
        Some(0) => Ok(()),
        Some(5) => bail!("pytest collected no tests (exit 5): tests/python must not be empty"),
        _ => bail!("pytest failed with {status}"),
    }
}

/// Run every test.
///
/// # Errors
/// The first failing stage.
pub fn run_all() -> Result<()> {
    build_and_package_all()?;
    let python = ensure_venv()?;
    run(cargo().args(["test", "--workspace", "--release"]))?;
    pytest(&python)?;
    println!("cargo xtask test: all stages passed");
    Ok(())
}
