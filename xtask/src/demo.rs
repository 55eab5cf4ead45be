//! `cargo xtask demo`: package the FMUs, then run the host's default scenario.

use anyhow::{Context, Result};

use crate::package::build_and_package_all;
use crate::workspace::{cargo, run};

/// Build the FMUs and run `contactline run` with any extra arguments.
///
/// # Errors
/// When packaging fails or the host does not run (e.g. it has no `run` command yet).
pub fn run_demo(extra: &[String]) -> Result<()> {
    build_and_package_all()?;
    run(cargo()
        .args(["run", "--release", "-p", "contactline", "--", "run"])
        .args(extra))
    .context("the host `contactline run` failed (its own message is above)")
}
