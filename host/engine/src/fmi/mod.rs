//! FMU importer for FMI 2.0 and 3.0 co-simulation, on libloading + zip + quick-xml.
//!
//! The entry point is [`Fmu::load`]: it unpacks the archive safely into a private temporary
//! directory ([`archive`]), parses `modelDescription.xml` ([`model_description`]), picks the
//! binary for this platform ([`platform`]) and resolves every function the host calls
//! ([`api2`], [`api3`]). [`Fmu::instantiate`] then gives an [`FmuInstance`], the safe wrapper
//! over both versions (get/set Float64, doStep, FMU state, terminate/free on drop).
//!
//! Why not the `fmi` crate: 0.8 cannot read FMI 3 `unit=` attributes and lacks FMI 3 state
//! get/set.

pub mod api2;
pub mod api3;
pub mod archive;
pub mod describe;
mod error;
pub(crate) mod instance;
mod loaded;
mod log;
pub mod model_description;
pub mod platform;
pub mod unpack_dir;
mod value;

pub use error::FmuError;
pub use instance::FmuInstance;
pub use loaded::{Fmu, LoadOptions};
pub use log::LogSink;
pub use value::Value;

#[cfg(test)]
pub(crate) mod tests;
