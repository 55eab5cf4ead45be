//! The FMI C function tables, one per version, written once: [`fmi2`] and [`fmi3`].
//!
//! Each version has [`fmi2::Api`] / [`fmi3::Api`], the functions the host calls (every FMU it
//! loads must export them), and `FullApi`, those and the further functions the workspace tests
//! call on our own FMUs (which export every function of the standard). Both are generated from
//! one list per version by [`api!`], so a signature cannot differ between host and tests.
//! Signatures follow `fmi2FunctionTypes.h` (FMI 2.0.4) and `fmi3FunctionTypes.h` (FMI 3.0.2).
//!
//! Modules form a ladder, each using only those above it (host/tests/module_ladder.rs checks
//! it), both below the `api!` macro of this file: [`fmi2`] · [`fmi3`].
#![warn(missing_docs)]

use libloading::Library;

pub mod fmi2;
pub mod fmi3;

/// The function pointer of type `T` named `name` in `library`.
///
/// # Errors
/// `name` when the library does not export it.
///
/// # Safety
/// `T` must be the C signature of `name`.
pub unsafe fn symbol<T: Copy>(library: &Library, name: &'static str) -> Result<T, &'static str> {
    // SAFETY: the caller names the signature of the symbol.
    unsafe { library.get::<T>(name.as_bytes()) }
        .map(|symbol| *symbol)
        .map_err(|_| name)
}

/// Declares `Api` (the `host` group) and `FullApi` (both groups) with `resolve` functions,
/// from one list of `field = "symbol": signature;` entries.
macro_rules! api {
    (
        version: $version:literal;
        host { $( $field:ident = $symbol:literal : $ty:ty; )* }
        tests { $( $more:ident = $more_symbol:literal : $more_ty:ty; )* }
    ) => {
        #[doc = concat!("The FMI ", $version, " functions the host calls (each named by its C symbol).")]
        #[derive(Clone, Copy)]
        #[allow(missing_docs, clippy::type_complexity)]
        pub struct Api {
            $( #[doc = $symbol] pub $field: $ty, )*
        }

        impl Api {
            /// Resolves every function; the error names the first missing one.
            ///
            /// # Safety
            #[doc = concat!("`library` must be an FMI ", $version, " binary whose exported symbols have the standard's signatures.")]
            pub unsafe fn resolve(library: &Library) -> Result<Self, &'static str> {
                // SAFETY: the standard fixes each symbol's signature, the caller its binary.
                unsafe { Ok(Self { $( $field: $crate::symbol(library, $symbol)?, )* }) }
            }
        }

        #[doc = concat!("[`Api`] and the further FMI ", $version, " functions the workspace tests call.")]
        #[derive(Clone, Copy)]
        #[allow(missing_docs, clippy::type_complexity)]
        pub struct FullApi {
            $( #[doc = $symbol] pub $field: $ty, )*
            $( #[doc = $more_symbol] pub $more: $more_ty, )*
        }

        impl FullApi {
            /// Resolves every function; the error names the first missing one.
            ///
            /// # Safety
            /// As [`Api::resolve`].
            pub unsafe fn resolve(library: &Library) -> Result<Self, &'static str> {
                // SAFETY: as in `Api::resolve`.
                unsafe {
                    Ok(Self {
                        $( $field: $crate::symbol(library, $symbol)?, )*
                        $( $more: $crate::symbol(library, $more_symbol)?, )*
                    })
                }
            }
        }
    };
}
pub(crate) use api;
