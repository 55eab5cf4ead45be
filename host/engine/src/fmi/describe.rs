//! An FMU's model description read straight from its archive: no unpacking, no binary loaded
//! (what the monolithic run needs to know which model a scenario names).

use std::io::Read;
use std::path::Path;

use super::FmuError;
use super::archive::ArchiveError;
use super::model_description::{ModelDescription, ModelDescriptionError};

/// Largest `modelDescription.xml` read, bytes (16 MiB; ours are a few kB).
pub const MAX_MODEL_DESCRIPTION_BYTES: u64 = 16 << 20;

/// Reads and parses `modelDescription.xml` of the FMU at `path`.
///
/// # Errors
/// [`FmuError`] naming the file: unreadable, not a zip, no or an oversized or invalid model
/// description.
pub fn read_model_description(path: &Path) -> Result<ModelDescription, FmuError> {
    let file = std::fs::File::open(path).map_err(|source| FmuError::Open {
        path: path.to_path_buf(),
        source,
    })?;
    let archive_error = |source| FmuError::Archive {
        path: path.to_path_buf(),
        source,
    };
    let xml_error = |problem: String| FmuError::ModelDescription {
        path: path.to_path_buf(),
        source: ModelDescriptionError::Xml(problem),
    };
    let mut archive =
        zip::ZipArchive::new(file).map_err(|e| archive_error(ArchiveError::NotZip(e)))?;
    let entry = archive
        .by_name("modelDescription.xml")
        .map_err(|e| xml_error(format!("cannot read: {e}")))?;
    if entry.size() > MAX_MODEL_DESCRIPTION_BYTES {
        return Err(xml_error(format!(
            "{} bytes, more than the limit of {MAX_MODEL_DESCRIPTION_BYTES}",
            entry.size()
        )));
    }
    let mut xml = String::new();
    entry
        .take(MAX_MODEL_DESCRIPTION_BYTES)
        .read_to_string(&mut xml)
        .map_err(|e| xml_error(format!("cannot read: {e}")))?;
    ModelDescription::parse(&xml).map_err(|source| FmuError::ModelDescription {
        path: path.to_path_buf(),
        source,
    })
}
