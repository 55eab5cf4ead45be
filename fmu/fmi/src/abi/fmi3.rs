//! Generic bodies of the FMI 3.0 functions this FMU implements (names as in `fmi3Functions.h`).
//! The remaining functions (model exchange, scheduled execution, clocks, event mode,
//! derivatives, other integer/float types) are emitted by [`crate::export_fmu!`] as stubs that
//! return `fmi3Error` with a log line.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use std::ffi::{c_char, c_int, c_void};

use super::{Typed, entry, guard_pointer, text};
use crate::instance::{FmiVersion, Instance};
use crate::logger::{Callback, Fmi3Logger, Logger};
use crate::model::Model;
use crate::resource::parse_resource_location;
use crate::state_machine::Call;
use crate::status::Status;
use crate::variable::ValueReference;

/// `fmi3GetVersion`.
pub fn fmi3GetVersion<M: Model>() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3SetDebugLogging`.
pub unsafe fn fmi3SetDebugLogging<M: Model>(
    c: *mut c_void,
    logging_on: bool,
    n_categories: usize,
    categories: *const *const c_char,
) -> c_int {
    unsafe {
        super::fmi2::set_debug_logging::<M>(
            c,
            "fmi3SetDebugLogging",
            logging_on,
            n_categories,
            categories,
        )
    }
}

/// `fmi3InstantiateCoSimulation`: NULL (after logging) on a token mismatch or when event mode
/// is requested (`hasEventMode="false"`). Early return is never used, so `earlyReturnAllowed`
/// and intermediate variables are ignored.
pub unsafe fn fmi3InstantiateCoSimulation<M: Model>(
    instance_name: *const c_char,
    instantiation_token: *const c_char,
    resource_path: *const c_char,
    _visible: bool,
    logging_on: bool,
    event_mode_used: bool,
    _early_return_allowed: bool,
    _required_intermediate_variables: *const ValueReference,
    _n_required_intermediate_variables: usize,
    instance_environment: *mut c_void,
    log_message: Option<Fmi3Logger>,
    _intermediate_update: *const c_void,
) -> *mut c_void {
    const FUNCTION: &str = "fmi3InstantiateCoSimulation";
    guard_pointer(|| unsafe {
        let name = text(instance_name).unwrap_or_default();
        let callback = Callback::Fmi3 {
            logger: log_message,
            environment: instance_environment,
        };
        let logger = Logger::new(callback, &name, logging_on);
        if event_mode_used {
            logger.log(
                Status::Error,
                &format!(
                    "{FUNCTION}: eventModeUsed = true but {} has no event mode",
                    M::MODEL_IDENTIFIER
                ),
            );
            return std::ptr::null_mut();
        }
        let resources = parse_resource_location(text(resource_path).as_deref());
        let token = text(instantiation_token).unwrap_or_default();
        match Instance::<M>::new(FmiVersion::Fmi3, logger, &token, resources, FUNCTION) {
            Ok(instance) => Box::into_raw(Box::new(instance)) as *mut c_void,
            Err(_) => std::ptr::null_mut(),
        }
    })
}

/// Instantiate for an interface this FMU does not provide: log through the given callback, NULL.
pub unsafe fn instantiate_unsupported<M: Model>(
    function: &str,
    instance_name: *const c_char,
    logging_on: bool,
    instance_environment: *mut c_void,
    log_message: Option<Fmi3Logger>,
) -> *mut c_void {
    guard_pointer(|| unsafe {
        let name = text(instance_name).unwrap_or_default();
        let callback = Callback::Fmi3 {
            logger: log_message,
            environment: instance_environment,
        };
        Logger::new(callback, &name, logging_on).log(
            Status::Error,
            &format!(
                "{function}: {} is a co-simulation FMU only",
                M::MODEL_IDENTIFIER
            ),
        );
        std::ptr::null_mut()
    })
}

/// `fmi3FreeInstance`.
pub unsafe fn fmi3FreeInstance<M: Model>(c: *mut c_void) {
    unsafe { super::free_instance::<M>(c) }
}

/// `fmi3EnterInitializationMode`.
pub unsafe fn fmi3EnterInitializationMode<M: Model>(
    c: *mut c_void,
    _tolerance_defined: bool,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: bool,
    stop_time: f64,
) -> c_int {
    const FUNCTION: &str = "fmi3EnterInitializationMode";
    unsafe {
        entry::<M>(c, FUNCTION, Some(Call::EnterInitializationMode), |this| {
            this.enter_initialization_mode(
                FUNCTION,
                Some(start_time),
                Some(stop_time_defined.then_some(stop_time)),
            )
        })
    }
}

/// `fmi3ExitInitializationMode` (no event mode: straight to Step Mode).
pub unsafe fn fmi3ExitInitializationMode<M: Model>(c: *mut c_void) -> c_int {
    const FUNCTION: &str = "fmi3ExitInitializationMode";
    unsafe {
        entry::<M>(c, FUNCTION, Some(Call::ExitInitializationMode), |this| {
            this.exit_initialization_mode(FUNCTION)
        })
    }
}

/// `fmi3Terminate`.
pub unsafe fn fmi3Terminate<M: Model>(c: *mut c_void) -> c_int {
    unsafe {
        entry::<M>(c, "fmi3Terminate", Some(Call::Terminate), |this| {
            this.terminate()
        })
    }
}

/// `fmi3Reset`.
pub unsafe fn fmi3Reset<M: Model>(c: *mut c_void) -> c_int {
    unsafe {
        entry::<M>(c, "fmi3Reset", Some(Call::Reset), |this| {
            this.reset("fmi3Reset")
        })
    }
}

/// FMI 3 arrays: for scalar variables `nValues` must equal `nValueReferences`.
unsafe fn check_counts<M: Model>(
    c: *mut c_void,
    function: &'static str,
    n_value_references: usize,
    n_values: usize,
) -> Result<(), c_int> {
    if n_value_references == n_values {
        return Ok(());
    }
    Err(unsafe {
        entry::<M>(c, function, None, |this| {
            this.fail(
                Status::Error,
                function,
                format!(
                    "nValues = {n_values} but nValueReferences = {n_value_references} \
                     (all variables are scalars)"
                ),
            )
        })
    })
}

macro_rules! get_set_pair {
    ($get:ident, $set:ident, $c_type:ty, $get_body:expr, $set_body:expr) => {
        #[doc = concat!("`", stringify!($get), "`.")]
        pub unsafe fn $get<M: Model>(
            c: *mut c_void,
            vrs: *const ValueReference,
            n_value_references: usize,
            values: *mut $c_type,
            n_values: usize,
        ) -> c_int {
            unsafe {
                if let Err(code) =
                    check_counts::<M>(c, stringify!($get), n_value_references, n_values)
                {
                    return code;
                }
                let body: unsafe fn(
                    *mut c_void,
                    &'static str,
                    *const ValueReference,
                    usize,
                    *mut $c_type,
                ) -> c_int = $get_body;
                body(c, stringify!($get), vrs, n_value_references, values)
            }
        }

        #[doc = concat!("`", stringify!($set), "`.")]
        pub unsafe fn $set<M: Model>(
            c: *mut c_void,
            vrs: *const ValueReference,
            n_value_references: usize,
            values: *const $c_type,
            n_values: usize,
        ) -> c_int {
            unsafe {
                if let Err(code) =
                    check_counts::<M>(c, stringify!($set), n_value_references, n_values)
                {
                    return code;
                }
                let body: unsafe fn(
                    *mut c_void,
                    &'static str,
                    *const ValueReference,
                    usize,
                    *const $c_type,
                ) -> c_int = $set_body;
                body(c, stringify!($set), vrs, n_value_references, values)
            }
        }
    };
}

get_set_pair!(
    fmi3GetFloat64,
    fmi3SetFloat64,
    f64,
    |c, f, vrs, n, values| super::get_values(c, f, vrs, n, values, &Typed::<M, _>::FLOAT64),
    |c, f, vrs, n, values| super::set_values(c, f, vrs, n, values, &Typed::<M, _>::FLOAT64)
);
get_set_pair!(
    fmi3GetInt32,
    fmi3SetInt32,
    i32,
    |c, f, vrs, n, values| super::get_values(c, f, vrs, n, values, &Typed::<M, _>::INT32),
    |c, f, vrs, n, values| super::set_values(c, f, vrs, n, values, &Typed::<M, _>::INT32)
);
get_set_pair!(
    fmi3GetBoolean,
    fmi3SetBoolean,
    bool,
    // C `bool` arrays are read as bytes: any non-zero byte is true, never an invalid Rust bool.
    |c, f, vrs, n, values| {
        super::get_values(
            c,
            f,
            vrs,
            n,
            values as *mut u8,
            &Typed::<M, _>::FMI3_BOOLEAN,
        )
    },
    |c, f, vrs, n, values| {
        super::set_values(
            c,
            f,
            vrs,
            n,
            values as *const u8,
            &Typed::<M, _>::FMI3_BOOLEAN,
        )
    }
);
get_set_pair!(
    fmi3GetString,
    fmi3SetString,
    *const c_char,
    super::get_string::<M>,
    super::set_string::<M>
);

/// Get/Set of a type this FMU has no variables of: OK for zero references, else Error.
pub unsafe fn no_variables_of_type<M: Model>(
    c: *mut c_void,
    function: &'static str,
    type_name: &str,
    set: bool,
    vrs: *const ValueReference,
    n_value_references: usize,
) -> c_int {
    let call = if set {
        Call::SetValues
    } else {
        Call::GetValues
    };
    unsafe {
        entry::<M>(c, function, Some(call), |this| {
            if n_value_references == 0 {
                return Status::Ok;
            }
            let first = super::slice(vrs, n_value_references)
                .and_then(|v| v.first().copied())
                .map_or("NULL".to_owned(), |vr| vr.to_string());
            this.fail(
                Status::Error,
                function,
                format!(
                    "value reference {first} is not a {type_name} variable (this FMU has none)"
                ),
            )
        })
    }
}

/// `fmi3GetFMUState`.
pub unsafe fn fmi3GetFMUState<M: Model>(c: *mut c_void, state: *mut *mut c_void) -> c_int {
    unsafe { super::get_fmu_state::<M>(c, "fmi3GetFMUState", state) }
}

/// `fmi3SetFMUState`.
pub unsafe fn fmi3SetFMUState<M: Model>(c: *mut c_void, state: *mut c_void) -> c_int {
    unsafe { super::set_fmu_state::<M>(c, "fmi3SetFMUState", state) }
}

/// `fmi3FreeFMUState`.
pub unsafe fn fmi3FreeFMUState<M: Model>(c: *mut c_void, state: *mut *mut c_void) -> c_int {
    unsafe { super::free_fmu_state::<M>(c, "fmi3FreeFMUState", state) }
}

/// `fmi3SerializedFMUStateSize`.
pub unsafe fn fmi3SerializedFMUStateSize<M: Model>(
    c: *mut c_void,
    state: *mut c_void,
    size: *mut usize,
) -> c_int {
    unsafe { super::serialized_fmu_state_size::<M>(c, "fmi3SerializedFMUStateSize", state, size) }
}

/// `fmi3SerializeFMUState`.
pub unsafe fn fmi3SerializeFMUState<M: Model>(
    c: *mut c_void,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> c_int {
    unsafe { super::serialize_fmu_state::<M>(c, "fmi3SerializeFMUState", state, bytes, size) }
}

/// `fmi3DeserializeFMUState`.
pub unsafe fn fmi3DeserializeFMUState<M: Model>(
    c: *mut c_void,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> c_int {
    unsafe { super::deserialize_fmu_state::<M>(c, "fmi3DeserializeFMUState", bytes, size, state) }
}

/// `fmi3DoStep`: never returns early, never needs event handling.
pub unsafe fn fmi3DoStep<M: Model>(
    c: *mut c_void,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: bool,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> c_int {
    const FUNCTION: &str = "fmi3DoStep";
    unsafe {
        entry::<M>(c, FUNCTION, Some(Call::DoStep), |this| {
            if event_handling_needed.is_null()
                || terminate_simulation.is_null()
                || early_return.is_null()
                || last_successful_time.is_null()
            {
                return this.fail(Status::Error, FUNCTION, "an output argument is NULL");
            }
            let status = this.do_step(
                FUNCTION,
                current_communication_point,
                communication_step_size,
            );
            *event_handling_needed = false;
            *terminate_simulation = this.terminate_requested;
            *early_return = false;
            *last_successful_time = this.last_successful_time;
            status
        })
    }
}
