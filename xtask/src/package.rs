//! `cargo xtask fmus`: build the release cdylibs and zip `target/fmu/fmi2/<Model>.fmu`
//! (binary in `binaries/linux64/`) and `target/fmu/fmi3/<Model>.fmu` (`binaries/x86_64-linux/`).

use std::fs::File;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use zip::CompressionMethod;
use zip::write::SimpleFileOptions;

use crate::description::{binary_description, committed_path};
use crate::fmus::{FMUS, FmuSpec};
use crate::workspace::{cargo, fmu_dir, root, run, target_dir};

/// `cargo build --release --lib` of every FMU crate.
///
/// # Errors
/// When the build fails.
pub fn build_libraries() -> Result<()> {
    let mut command = cargo();
    command.args(["build", "--release", "--lib"]);
    for spec in FMUS {
        command.args(["-p", spec.crate_name]);
    }
    run(&mut command)
}

/// The built cdylib of `spec`.
///
/// # Errors
/// When the target directory is unknown or the library is missing.
pub fn library_path(spec: &FmuSpec) -> Result<PathBuf> {
    let name = format!("lib{}.so", spec.crate_name.replace('-', "_"));
    let path = target_dir()?.join("release").join(name);
    if !path.is_file() {
        bail!(
            "{} not found (was the crate built with crate-type cdylib?)",
            path.display()
        );
    }
    Ok(path)
}

fn add_tree(zip: &mut zip::ZipWriter<File>, source: &Path, prefix: &str) -> Result<()> {
    let mut entries: Vec<_> = std::fs::read_dir(source)
        .with_context(|| format!("reading {}", source.display()))?
        .collect::<Result<_, _>>()?;
    entries.sort_by_key(|e| e.file_name());
    for entry in entries {
        let name = format!("{prefix}/{}", entry.file_name().to_string_lossy());
        if entry.file_type()?.is_dir() {
            add_tree(zip, &entry.path(), &name)?;
        } else {
            add_file(zip, &name, &std::fs::read(entry.path())?)?;
        }
    }
    Ok(())
}

fn add_file(zip: &mut zip::ZipWriter<File>, name: &str, bytes: &[u8]) -> Result<()> {
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .unix_permissions(0o644);
    zip.start_file(name, options)
        .with_context(|| format!("adding {name}"))?;
    zip.write_all(bytes)?;
    Ok(())
}

/// An HTML entry page wrapping the readme (FMI 2 `_main.html`, FMI 3 `index.html`).
fn documentation_index(spec: &FmuSpec) -> Result<Vec<u8>> {
    let readme = root().join(spec.documentation).join("readme.md");
    let text = std::fs::read_to_string(&readme)
        .with_context(|| format!("reading {}", readme.display()))?;
    let escaped = text
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;");
    Ok(format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{}</title></head>\n\
         <body><pre>{escaped}</pre></body></html>\n",
        spec.model_identifier
    )
    .into_bytes())
}

/// What goes into one `.fmu` besides the XML and the binary.
struct Contents<'a> {
    documentation: Option<(&'a Path, Vec<u8>)>,
    resources: Option<PathBuf>,
    extra_resources: &'a [(&'a str, &'a [u8])],
}

fn write_fmu(
    id: &str,
    version: u32,
    xml: &str,
    library: &Path,
    contents: &Contents<'_>,
    out_dir: &Path,
) -> Result<PathBuf> {
    let (platform, entry) = match version {
        2 => ("linux64", "_main.html"),
        _ => ("x86_64-linux", "index.html"),
    };
    let dir = out_dir.join(format!("fmi{version}"));
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    let path = dir.join(format!("{id}.fmu"));
    let file = File::create(&path).with_context(|| format!("creating {}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    add_file(&mut zip, "modelDescription.xml", xml.as_bytes())?;
    add_file(
        &mut zip,
        &format!("binaries/{platform}/{id}.so"),
        &std::fs::read(library).with_context(|| format!("reading {}", library.display()))?,
    )?;
    if let Some((documentation, index)) = &contents.documentation {
        add_tree(&mut zip, documentation, "documentation")?;
        add_file(&mut zip, &format!("documentation/{entry}"), index)?;
    }
    if let Some(resources) = &contents.resources {
        add_tree(&mut zip, resources, "resources")?;
    }
    for (name, bytes) in contents.extra_resources {
        add_file(&mut zip, &format!("resources/{name}"), bytes)?;
    }
    zip.finish()
        .with_context(|| format!("finishing {}", path.display()))?;
    Ok(path)
}

/// Zip one FMU for FMI `version`; returns its path.
///
/// # Errors
/// Missing XML, library or documentation; I/O errors.
pub fn package(spec: &FmuSpec, version: u32) -> Result<PathBuf> {
    let id = spec.model_identifier;
    let library = library_path(spec)?;
    let xml_path = committed_path(id, version);
    let xml = std::fs::read_to_string(&xml_path).with_context(|| {
        format!(
            "reading {} (run `cargo xtask xml` to write it)",
            xml_path.display()
        )
    })?;
    if binary_description(&library, version)? != xml {
        eprintln!(
            "warning: {} differs from what the binary expects; run `cargo xtask xml` \
             (the integration tests fail until it matches)",
            xml_path.display()
        );
    }
    let documentation = root().join(spec.documentation);
    let contents = Contents {
        documentation: Some((&documentation, documentation_index(spec)?)),
        resources: spec.resources.map(|r| root().join(r)),
        extra_resources: &[],
    };
    write_fmu(id, version, &xml, &library, &contents, &fmu_dir())
}

/// The fmi-export self-test FMU (`fmu/fmi/examples/all_types.rs`): a test object with variables
/// of every supported type, packaged into `target/fmu-selftest/fmi{2,3}/AllTypes.fmu` with the
/// XML taken from its binary.
///
/// # Errors
/// Build or packaging failures.
pub fn package_selftest() -> Result<Vec<PathBuf>> {
    run(cargo().args([
        "build",
        "--release",
        "-p",
        "fmi-export",
        "--example",
        "all_types",
    ]))?;
    let library = target_dir()?
        .join("release")
        .join("examples")
        .join("liball_types.so");
    let contents = Contents {
        documentation: None,
        resources: None,
        extra_resources: &[(
            "selftest.txt",
            b"resource file of the fmi-export self-test FMU\n",
        )],
    };
    let out_dir = root().join("target").join("fmu-selftest");
    [2, 3]
        .into_iter()
        .map(|version| {
            let xml = binary_description(&library, version)?;
            write_fmu("AllTypes", version, &xml, &library, &contents, &out_dir)
        })
        .collect()
}

/// `cargo xtask fmus`.
///
/// # Errors
/// Build or packaging failures.
pub fn build_and_package_all() -> Result<Vec<PathBuf>> {
    build_libraries()?;
    let mut written = Vec::new();
    for spec in FMUS {
        for version in [2, 3] {
            let path = package(spec, version)?;
            println!("packaged {}", path.display());
            written.push(path);
        }
    }
    for path in package_selftest()? {
        println!("packaged {} (self-test object)", path.display());
        written.push(path);
    }
    Ok(written)
}
