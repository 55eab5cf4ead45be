//! `cargo xtask <command>`: build automation for contactline.
//!
//! - `fmus`: build the FMU cdylibs and write `target/fmu/fmi{2,3}/<Model>.fmu`;
//! - `xml [Model …]`: write `modelDescription/<Model>/FMI{2,3}.xml` from the built binaries;
//! - `test`: everything CI runs (FMUs, venv, `cargo test --workspace --release`, pytest);
//! - `demo`: FMUs, then the host's default scenario;
//! - `validate [suite args]`: FMUs, host, then the EN 50318 validation suite into docs/validation.md.

mod demo;
mod description;
mod fmus;
mod package;
mod test;
mod validate;
mod workspace;

use anyhow::Result;

const USAGE: &str =
    "usage: cargo xtask <fmus | xml [Model …] | test | demo [host args] | validate [suite args]>";

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("fmus") => package::build_and_package_all().map(|_| ()),
        Some("xml") => description::write_all(&args[1..]),
        Some("test") => test::run_all(),
        Some("demo") => demo::run_demo(&args[1..]),
        Some("validate") => validate::run_validation(&args[1..]),
        _ => {
            eprintln!("{USAGE}");
            std::process::exit(2);
        }
    }
}
