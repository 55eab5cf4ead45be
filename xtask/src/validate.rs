//! `cargo xtask validate`: the EN 50318 validation suite, written into docs/validation.md.
//!
//! Packages the FMUs (the suite runs the default scenario through them), builds the host
//! binary, then runs `contactline validate --suite docs/validation.md` (host/src/validate_cmd),
//! which runs every variant two at a time as `nice -n 10` children of the same binary and
//! replaces the generated block of the file. Extra arguments go to the suite (e.g. `--skip-fmu`, `--work DIR --reuse`).

use anyhow::{Context, Result};

use crate::package::build_and_package_all;
use crate::workspace::{cargo, root, run, target_dir};

/// Build what the suite needs and run it.
///
/// # Errors
/// When a build fails or the suite reports a failed run.
pub fn run_validation(extra: &[String]) -> Result<()> {
    let skip_fmu = extra.iter().any(|a| a == "--skip-fmu");
    if !skip_fmu {
        build_and_package_all()?;
    }
    run(cargo().args([
        "build",
        "--release",
        "-p",
        "contactline",
        "--bin",
        "contactline",
    ]))?;
    let host = target_dir()?.join("release").join("contactline");
    let mut suite = std::process::Command::new(&host);
    suite
        .current_dir(root())
        .args(["validate", "--suite", "docs/validation.md"]);
    run(suite.args(extra)).context("the validation suite failed (its own message is above)")
}
