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
use super::{api2, api3, unpack_dir};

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
    /// The unpacked archive inside the private directory.
    pub(crate) root: PathBuf,
    /// Held while the FMU is loaded: marks the private directory as in use.
    pub(crate) _lock: fs::File,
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
        let file = crate::input_file::open_regular(path).map_err(|source| FmuError::Open {
            path: path.to_path_buf(),
            source,
        })?;
        let parent = options
            .temp_parent
            .clone()
            .unwrap_or_else(std::env::temp_dir);
        unpack_dir::remove_stale(&parent);
        let open_error = |source| FmuError::Open {
            path: path.to_path_buf(),
            source,
        };
        let (directory, lock) = unpack_dir::create(&parent).map_err(open_error)?;
        let root = directory.path().join(unpack_dir::CONTENT);
        fs::create_dir(&root).map_err(open_error)?;
        archive::extract(file, &root, options.max_unpacked_bytes).map_err(|source| {
            FmuError::Archive {
                path: path.to_path_buf(),
                source,
            }
        })?;
        let xml_error = |source| FmuError::ModelDescription {
            path: path.to_path_buf(),
            source,
        };
        let xml = fs::read_to_string(root.join("modelDescription.xml")).map_err(|e| {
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
        let library_path = root.join(&relative);
        if !library_path.is_file() {
            return Err(FmuError::MissingBinary {
                path: path.to_path_buf(),
                expected: relative,
                platform,
            });
        }
        // The identifier is a plain name (checked by the parser) and the archive holds no
        // links; still, load nothing that does not resolve to inside the unpacked FMU.
        let inside = match (library_path.canonicalize(), root.canonicalize()) {
            (Ok(library), Ok(root)) => library.starts_with(root),
            _ => false,
        };
        if !inside {
            return Err(FmuError::OutsideArchive {
                path: path.to_path_buf(),
                library: relative,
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
        let resources = root.join("resources");
        Ok(Self {
            inner: Arc::new(Loaded {
                functions,
                _library: library,
                description,
                path: path.to_path_buf(),
                resources,
                root,
                _lock: lock,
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
        &self.inner.root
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
