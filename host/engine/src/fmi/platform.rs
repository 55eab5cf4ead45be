//! Platform binary folders of FMI 2 (`linux64`, …) and FMI 3 (`x86_64-linux`, …).

use super::model_description::FmiVersion;

/// The binary folder for this host and FMI version, or None when FMI has no name for it.
pub fn binary_folder(version: FmiVersion) -> Option<&'static str> {
    let (arch, os) = (std::env::consts::ARCH, std::env::consts::OS);
    match version {
        FmiVersion::V2 => match (arch, os) {
            ("x86_64", "linux") => Some("linux64"),
            ("x86", "linux") => Some("linux32"),
            ("x86_64", "windows") => Some("win64"),
            ("x86", "windows") => Some("win32"),
            ("x86_64" | "aarch64", "macos") => Some("darwin64"),
            // no FMI 2 name for aarch64-linux; rust-fmi and others use linux64 by convention
            ("aarch64", "linux") => Some("linux64"),
            _ => None,
        },
        FmiVersion::V3 => match (arch, os) {
            ("x86_64", "linux") => Some("x86_64-linux"),
            ("aarch64", "linux") => Some("aarch64-linux"),
            ("x86_64", "windows") => Some("x86_64-windows"),
            ("x86_64", "macos") => Some("x86_64-darwin"),
            ("aarch64", "macos") => Some("aarch64-darwin"),
            _ => None,
        },
    }
}

/// Shared-library file extension of this host.
pub fn library_extension() -> &'static str {
    match std::env::consts::OS {
        "windows" => "dll",
        "macos" => "dylib",
        _ => "so",
    }
}
