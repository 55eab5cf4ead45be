//! A loaded FMU: the unpacked directory, the parsed model description and the resolved binary.

use std::fs;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use libloading::Library;
use tempfile::TempDir;

use super::archive::{self, DEFAULT_MAX_UNPACKED_BYTES};
use super::error::FmuError;
use super::instance::FmuInstance;
use super::model_description::{FmiVersion, ModelDescription};
use super::platform::{binary_folder, library_extension};
use super::{api2, api3};

/// Options for [`Fmu::load`].
#[derive(Debug, Clone)]
pub struct LoadOptions {
    /// Cap on the unpacked size, bytes.
    pub max_unpacked_bytes: u64,
    /// Parent of the private temporary directory (None = the system temp dir).
    pub temp_parent: Option<PathBuf>,
}

impl Default for LoadOptions {
    fn default() -> Self {
        Self {
            max_unpacked_bytes: DEFAULT_MAX_UNPACKED_BYTES,
            temp_parent: None,
        }
    }
}

/// The version-specific function table.
pub(crate) enum Functions {
    V2(api2::Api),
    V3(api3::Api),
}

/// Shared by the FMU and its instances; field order makes the library unload before the
/// directory holding it is removed.
pub(crate) struct Loaded {
    pub(crate) functions: Functions,
    pub(crate) _library: Library,
    pub(crate) description: ModelDescription,
    pub(crate) path: PathBuf,
    pub(crate) resources: PathBuf,
    pub(crate) _directory: TempDir,
}

/// An FMU ready to be instantiated (any number of times unless it says otherwise).
#[derive(Clone)]
pub struct Fmu {
    pub(crate) inner: Arc<Loaded>,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu")
            .field("path", &self.inner.path)
            .field("model", &self.inner.description.model_name)
            .finish()
    }
}

impl Fmu {
    /// Unpacks `path` into a private temporary directory, parses its model description and
    /// loads the binary for this platform.
    ///
    /// # Errors
    /// [`FmuError`] naming the file and what is wrong (not a zip, unsafe entry, invalid model
    /// description, no binary for this platform, missing function, …).
    pub fn load(path: &Path, options: &LoadOptions) -> Result<Self, FmuError> {
        let file = fs::File::open(path).map_err(|source| FmuError::Open {
            path: path.to_path_buf(),
            source,
        })?;
        let mut builder = tempfile::Builder::new();
        builder.prefix("contactline-fmu-");
        let directory = match &options.temp_parent {
            Some(parent) => builder.tempdir_in(parent),
            None => builder.tempdir(),
        }
        .map_err(|source| FmuError::Open {
            path: path.to_path_buf(),
            source,
        })?;
        archive::extract(file, directory.path(), options.max_unpacked_bytes).map_err(|source| {
            FmuError::Archive {
                path: path.to_path_buf(),
                source,
            }
        })?;
        let xml_error = |source| FmuError::ModelDescription {
            path: path.to_path_buf(),
            source,
        };
        let xml =
            fs::read_to_string(directory.path().join("modelDescription.xml")).map_err(|e| {
                xml_error(super::model_description::ModelDescriptionError::Xml(
                    format!("cannot read: {e}"),
                ))
            })?;
        let description = ModelDescription::parse(&xml).map_err(xml_error)?;
        let version_text = description.version.as_str();
        let platform = binary_folder(description.version).ok_or(FmuError::UnsupportedPlatform {
            path: path.to_path_buf(),
            version: version_text,
        })?;
        let relative = format!(
            "binaries/{platform}/{}.{}",
            description.co_simulation.model_identifier,
            library_extension()
        );
        let library_path = directory.path().join(&relative);
        if !library_path.is_file() {
            return Err(FmuError::MissingBinary {
                path: path.to_path_buf(),
                expected: relative,
                platform,
            });
        }
        // SAFETY: loading a shared library runs its initialisers; an FMU binary is trusted code
        // by the nature of FMI (it is what the user asked to simulate).
        let library =
            unsafe { Library::new(&library_path) }.map_err(|source| FmuError::Library {
                path: path.to_path_buf(),
                library: relative.clone(),
                source,
            })?;
        let missing = |function| FmuError::MissingFunction {
            path: path.to_path_buf(),
            function,
        };
        // SAFETY: the binary sits in the folder of its FMI version, so it claims that ABI.
        let functions = match description.version {
            FmiVersion::V2 => {
                Functions::V2(unsafe { api2::Api::resolve(&library) }.map_err(missing)?)
            }
            FmiVersion::V3 => {
                Functions::V3(unsafe { api3::Api::resolve(&library) }.map_err(missing)?)
            }
        };
        let resources = directory.path().join("resources");
        Ok(Self {
            inner: Arc::new(Loaded {
                functions,
                _library: library,
                description,
                path: path.to_path_buf(),
                resources,
                _directory: directory,
            }),
        })
    }

    /// The parsed model description.
    pub fn description(&self) -> &ModelDescription {
        &self.inner.description
    }

    /// The FMU file.
    pub fn path(&self) -> &Path {
        &self.inner.path
    }

    /// The directory the FMU was unpacked into (removed when the FMU and its instances drop).
    pub fn unpacked_directory(&self) -> &Path {
        self.inner._directory.path()
    }

    /// Instantiates the FMU for co-simulation under `instance_name`; `echo_log` prints its log
    /// messages to stderr as they arrive.
    ///
    /// # Errors
    /// [`FmuError::Instantiate`] when the FMU returns NULL (with its log).
    pub fn instantiate(
        &self,
        instance_name: &str,
        echo_log: bool,
    ) -> Result<FmuInstance, FmuError> {
        FmuInstance::new(self.inner.clone(), instance_name, echo_log)
    }
}
