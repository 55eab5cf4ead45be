//! Shared helpers for the workspace integration tests: find and load a packaged FMU, typed FMI 2
//! and FMI 3 entry points over `libloading`, and a log sink that records what the FMU logs.
//!
//! The FMUs must be packaged first (`cargo xtask fmus`; `cargo xtask test` does it); a missing
//! FMU fails the test with that instruction.
#![warn(missing_docs)]
#![allow(clippy::missing_safety_doc)]

pub mod fmi2;
pub mod fmi3;

use std::ffi::{CStr, c_char, c_int, c_void};
use std::io::Read as _;
use std::path::PathBuf;
use std::sync::Mutex;

/// The FMU table of the xtask (`xtask/src/fmus.rs`), shared so tests cover every FMU.
pub mod fmus {
    include!("../xtask/src/fmus.rs");
}

/// The workspace root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ has a parent")
        .to_path_buf()
}

/// `<workspace>/target/fmu/fmi<version>/<model>.fmu`; panics with the fix if it is missing.
pub fn fmu_path(model: &str, version: u32) -> PathBuf {
    let path = root()
        .join("target")
        .join("fmu")
        .join(format!("fmi{version}"))
        .join(format!("{model}.fmu"));
    assert!(
        path.is_file(),
        "{} is missing: run `cargo xtask fmus` (or `cargo xtask test`) first",
        path.display()
    );
    path
}

/// The fmi-export self-test FMU `AllTypes` (`target/fmu-selftest`), packaged by `cargo xtask fmus`.
pub fn selftest_path(version: u32) -> PathBuf {
    let path = root()
        .join("target")
        .join("fmu-selftest")
        .join(format!("fmi{version}"))
        .join("AllTypes.fmu");
    assert!(
        path.is_file(),
        "{} is missing: run `cargo xtask fmus` first",
        path.display()
    );
    path
}

/// A packaged FMU opened like an importer opens it: binary extracted to a temporary directory.
pub struct LoadedFmu {
    _dir: tempfile::TempDir,
    /// Path of the extracted shared library.
    pub library_path: PathBuf,
    /// The loaded library.
    pub library: libloading::Library,
    /// `modelDescription.xml` of the FMU.
    pub model_description: String,
}

/// Open `<model>.fmu` for FMI `version`.
pub fn load(model: &str, version: u32) -> LoadedFmu {
    load_path(&fmu_path(model, version), model, version)
}

/// Open the FMU at `path` whose model identifier is `model`.
pub fn load_path(path: &std::path::Path, model: &str, version: u32) -> LoadedFmu {
    let file = std::fs::File::open(path).expect("open FMU");
    let mut archive = zip::ZipArchive::new(file).expect("FMU is a zip archive");
    let mut model_description = String::new();
    archive
        .by_name("modelDescription.xml")
        .expect("modelDescription.xml in the FMU")
        .read_to_string(&mut model_description)
        .expect("read modelDescription.xml");
    let platform = if version == 2 {
        "linux64"
    } else {
        "x86_64-linux"
    };
    let mut binary = Vec::new();
    archive
        .by_name(&format!("binaries/{platform}/{model}.so"))
        .unwrap_or_else(|_| panic!("binaries/{platform}/{model}.so in {}", path.display()))
        .read_to_end(&mut binary)
        .expect("read binary");
    let dir = tempfile::tempdir().expect("temporary directory");
    let library_path = dir.path().join(format!("{model}.so"));
    std::fs::write(&library_path, binary).expect("write binary");
    // SAFETY: our own FMU library; loading it runs no initialisers with preconditions.
    let library = unsafe { libloading::Library::new(&library_path) }.expect("dlopen FMU binary");
    LoadedFmu {
        _dir: dir,
        library_path,
        library,
        model_description,
    }
}

impl LoadedFmu {
    /// A function pointer of type `T` named `name`.
    pub fn symbol<T: Copy>(&self, name: &str) -> T {
        // SAFETY: the caller names the C signature `T` of `name` (checked against the headers).
        unsafe {
            *self
                .library
                .get::<T>(name)
                .unwrap_or_else(|e| panic!("{name}: {e}"))
        }
    }

    /// The `guid` (FMI 2) or `instantiationToken` (FMI 3) of the model description.
    pub fn token(&self) -> String {
        attribute(&self.model_description, "guid")
            .or_else(|| attribute(&self.model_description, "instantiationToken"))
            .expect("token attribute")
    }

    /// Value reference of the variable `name` in the model description.
    pub fn value_reference(&self, name: &str) -> u32 {
        let key = format!("name=\"{name}\" valueReference=\"");
        let start = self
            .model_description
            .find(&key)
            .unwrap_or_else(|| panic!("variable {name} not in the model description"))
            + key.len();
        let rest = &self.model_description[start..];
        rest[..rest.find('"').expect("closing quote")]
            .parse()
            .expect("integer")
    }
}

/// The first value of `name="…"` in `xml`.
pub fn attribute(xml: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let start = xml.find(&key)? + key.len();
    let rest = &xml[start..];
    Some(rest[..rest.find('"')?].to_owned())
}

/// One message an FMU logged.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    /// FMI status code.
    pub status: i32,
    /// Log category.
    pub category: String,
    /// Message text.
    pub message: String,
    /// The environment pointer came back as the one we passed.
    pub environment_ok: bool,
}

/// Collects log messages of one instance; its address is the instance environment.
#[derive(Debug, Default)]
pub struct LogSink {
    records: Mutex<Vec<LogRecord>>,
}

impl LogSink {
    /// Messages so far.
    pub fn records(&self) -> Vec<LogRecord> {
        self.records.lock().expect("log lock").clone()
    }

    /// Forget the messages so far.
    pub fn clear(&self) {
        self.records.lock().expect("log lock").clear();
    }

    /// The last message, if any.
    pub fn last(&self) -> Option<LogRecord> {
        self.records().last().cloned()
    }

    fn push(&self, status: i32, category: *const c_char, message: *const c_char) {
        // SAFETY: the FMU passes NUL-terminated strings; NULL is recorded as such.
        let text = |p: *const c_char| {
            if p.is_null() {
                "<NULL>".to_owned()
            } else {
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        self.records.lock().expect("log lock").push(LogRecord {
            status,
            category: text(category),
            message: text(message),
            environment_ok: true,
        });
    }
}

/// FMI 2 logger (declared without the C varargs, which the FMU never passes; on x86-64 the
/// calling convention of a variadic call with no extra arguments is the same).
pub unsafe extern "C" fn fmi2_logger(
    environment: *mut c_void,
    _instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: `environment` is the &LogSink the test passed in the callback struct.
    if let Some(sink) = unsafe { (environment as *const LogSink).as_ref() } {
        sink.push(status, category, message);
    }
}

/// FMI 3 logger.
pub unsafe extern "C" fn fmi3_logger(
    environment: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: as for [`fmi2_logger`].
    if let Some(sink) = unsafe { (environment as *const LogSink).as_ref() } {
        sink.push(status, category, message);
    }
}

/// FMI status codes.
pub mod status {
    /// fmiOK.
    pub const OK: i32 = 0;
    /// fmiWarning.
    pub const WARNING: i32 = 1;
    /// fmiDiscard.
    pub const DISCARD: i32 = 2;
    /// fmiError.
    pub const ERROR: i32 = 3;
    /// fmiFatal.
    pub const FATAL: i32 = 4;
}
