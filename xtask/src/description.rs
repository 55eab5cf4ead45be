//! The model description a built FMU binary expects, read through its exported
//! `fmi_export_model_description`, and `cargo xtask xml`, which writes it to
//! `modelDescription/<Model>/FMI{2,3}.xml`.

use std::ffi::c_char;
use std::path::Path;

use anyhow::{Context, Result, bail};

use crate::fmus::FMUS;
use crate::package::{build_libraries, library_path};
use crate::workspace::root;

type DescriptionFn = unsafe extern "C" fn(u32, *mut c_char, usize) -> usize;

/// The FMI `version` (2 or 3) model description compiled into `library`.
///
/// # Errors
/// When the library cannot be loaded or lacks the symbol.
pub fn binary_description(library: &Path, version: u32) -> Result<String> {
    // SAFETY: loading our own FMU library runs no initialisers with preconditions.
    let library = unsafe { libloading::Library::new(library) }
        .with_context(|| format!("loading {}", library.display()))?;
    // SAFETY: the symbol has this signature (fmi_export::export_fmu!).
    let describe: libloading::Symbol<DescriptionFn> =
        unsafe { library.get("fmi_export_model_description") }
            .context("the library does not export fmi_export_model_description")?;
    // SAFETY: snprintf contract: first ask for the length, then fill a buffer of length + 1.
    let length = unsafe { describe(version, std::ptr::null_mut(), 0) };
    if length == 0 {
        bail!("no FMI {version} description in the library");
    }
    let mut buffer = vec![0u8; length + 1];
    // SAFETY: the buffer has length + 1 writable bytes.
    unsafe { describe(version, buffer.as_mut_ptr() as *mut c_char, buffer.len()) };
    buffer.truncate(length);
    String::from_utf8(buffer).context("description is not UTF-8")
}

/// The committed XML file for `model` and FMI `version`.
pub fn committed_path(model: &str, version: u32) -> std::path::PathBuf {
    root()
        .join("modelDescription")
        .join(model)
        .join(format!("FMI{version}.xml"))
}

/// `cargo xtask xml [Model …]`: build the libraries and write both XML files of the named FMUs
/// (all of them when none is named).
///
/// # Errors
/// An unknown model name; build, load or write failures.
pub fn write_all(models: &[String]) -> Result<()> {
    if let Some(unknown) = models
        .iter()
        .find(|m| !FMUS.iter().any(|spec| spec.model_identifier == m.as_str()))
    {
        bail!("unknown FMU {unknown:?} (see xtask/src/fmus.rs)");
    }
    build_libraries()?;
    for spec in FMUS
        .iter()
        .filter(|spec| models.is_empty() || models.iter().any(|m| m == spec.model_identifier))
    {
        let library = library_path(spec)?;
        for version in [2, 3] {
            let xml = binary_description(&library, version)?;
            let path = committed_path(spec.model_identifier, version);
            if let Some(dir) = path.parent() {
                std::fs::create_dir_all(dir)
                    .with_context(|| format!("creating {}", dir.display()))?;
            }
            std::fs::write(&path, xml).with_context(|| format!("writing {}", path.display()))?;
            println!("wrote {}", path.display());
        }
    }
    Ok(())
}
