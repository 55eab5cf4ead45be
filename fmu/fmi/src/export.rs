//! [`export_fmu!`]: the one macro call that turns a [`Model`](crate::Model) into an FMU library.

/// Emit a `#[no_mangle] extern "C"` function that forwards to a generic body.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi_forward {
    ($model:ty; $($module:ident :: $name:ident ( $($arg:ident : $t:ty),* ) -> $ret:ty;)*) => {$(
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        #[doc = concat!("`", stringify!($name), "` (FMI C API).")]
        pub unsafe extern "C" fn $name($($arg: $t),*) -> $ret {
            #[allow(unused_unsafe)]
            unsafe { $crate::abi::$module::$name::<$model>($($arg),*) }
        }
    )*};
}

/// Emit `#[no_mangle] extern "C"` stubs that return Error with a log line naming the reason.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi_unsupported {
    ($model:ty; $($name:ident ( $instance:ident $(, $arg:ident : $t:ty)* ) => $why:expr;)*) => {$(
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        #[doc = concat!("`", stringify!($name), "` (FMI C API): not supported by this FMU.")]
        pub unsafe extern "C" fn $name(
            $instance: *mut ::std::ffi::c_void $(, $arg: $t)*
        ) -> ::std::ffi::c_int {
            $(let _ = $arg;)*
            unsafe { $crate::abi::unsupported::<$model>($instance, stringify!($name), $why) }
        }
    )*};
}

/// Emit FMI 3 get/set stubs for value types the FMU has no variables of.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_no_type {
    ($model:ty; $($get:ident $set:ident $t:ty, $type_name:literal;)*) => {$(
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        #[doc = concat!("`", stringify!($get), "` (FMI C API): this FMU has no ", $type_name, " variables.")]
        pub unsafe extern "C" fn $get(
            instance: *mut ::std::ffi::c_void,
            value_references: *const u32,
            n_value_references: usize,
            _values: *mut $t,
            _n_values: usize,
        ) -> ::std::ffi::c_int {
            unsafe {
                $crate::abi::fmi3::no_variables_of_type::<$model>(
                    instance, stringify!($get), $type_name, false, value_references, n_value_references,
                )
            }
        }
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        #[doc = concat!("`", stringify!($set), "` (FMI C API): this FMU has no ", $type_name, " variables.")]
        pub unsafe extern "C" fn $set(
            instance: *mut ::std::ffi::c_void,
            value_references: *const u32,
            n_value_references: usize,
            _values: *const $t,
            _n_values: usize,
        ) -> ::std::ffi::c_int {
            unsafe {
                $crate::abi::fmi3::no_variables_of_type::<$model>(
                    instance, stringify!($set), $type_name, true, value_references, n_value_references,
                )
            }
        }
    )*};
}

/// Export `$model` (a [`Model`](crate::Model)) as an FMI 2.0 + FMI 3.0 co-simulation library.
///
/// Put it once, at the end of the FMU adapter crate's `src/lib.rs`, in a crate with
/// `crate-type = ["rlib", "cdylib"]`. It emits all 34 `fmi2*` functions (common + co-simulation)
/// and all 75 `fmi3*` functions, plus `fmi_export_model_description`, which writes the XML the
/// binary expects (the packaging and the XML-vs-table test use it).
///
/// ```text
/// fmi_export::export_fmu!(crate::fmu::PantographLumpedFmu);
/// ```
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        const _: () = {
            use ::std::ffi::{c_char, c_int, c_void};

            $crate::__fmi_forward! { $model;
                fmi2::fmi2GetTypesPlatform() -> *const c_char;
                fmi2::fmi2GetVersion() -> *const c_char;
                fmi2::fmi2SetDebugLogging(c: *mut c_void, logging_on: c_int, n: usize, categories: *const *const c_char) -> c_int;
                fmi2::fmi2Instantiate(name: *const c_char, fmu_type: c_int, guid: *const c_char, resource_location: *const c_char,
                    functions: *const $crate::abi::fmi2::CallbackFunctions, visible: c_int, logging_on: c_int) -> *mut c_void;
                fmi2::fmi2FreeInstance(c: *mut c_void) -> ();
                fmi2::fmi2SetupExperiment(c: *mut c_void, tolerance_defined: c_int, tolerance: f64, start_time: f64,
                    stop_time_defined: c_int, stop_time: f64) -> c_int;
                fmi2::fmi2EnterInitializationMode(c: *mut c_void) -> c_int;
                fmi2::fmi2ExitInitializationMode(c: *mut c_void) -> c_int;
                fmi2::fmi2Terminate(c: *mut c_void) -> c_int;
                fmi2::fmi2Reset(c: *mut c_void) -> c_int;
                fmi2::fmi2GetReal(c: *mut c_void, vr: *const u32, n: usize, value: *mut f64) -> c_int;
                fmi2::fmi2GetInteger(c: *mut c_void, vr: *const u32, n: usize, value: *mut c_int) -> c_int;
                fmi2::fmi2GetBoolean(c: *mut c_void, vr: *const u32, n: usize, value: *mut c_int) -> c_int;
                fmi2::fmi2GetString(c: *mut c_void, vr: *const u32, n: usize, value: *mut *const c_char) -> c_int;
                fmi2::fmi2SetReal(c: *mut c_void, vr: *const u32, n: usize, value: *const f64) -> c_int;
                fmi2::fmi2SetInteger(c: *mut c_void, vr: *const u32, n: usize, value: *const c_int) -> c_int;
                fmi2::fmi2SetBoolean(c: *mut c_void, vr: *const u32, n: usize, value: *const c_int) -> c_int;
                fmi2::fmi2SetString(c: *mut c_void, vr: *const u32, n: usize, value: *const *const c_char) -> c_int;
                fmi2::fmi2GetFMUstate(c: *mut c_void, state: *mut *mut c_void) -> c_int;
                fmi2::fmi2SetFMUstate(c: *mut c_void, state: *mut c_void) -> c_int;
                fmi2::fmi2FreeFMUstate(c: *mut c_void, state: *mut *mut c_void) -> c_int;
                fmi2::fmi2SerializedFMUstateSize(c: *mut c_void, state: *mut c_void, size: *mut usize) -> c_int;
                fmi2::fmi2SerializeFMUstate(c: *mut c_void, state: *mut c_void, bytes: *mut c_char, size: usize) -> c_int;
                fmi2::fmi2DeSerializeFMUstate(c: *mut c_void, bytes: *const c_char, size: usize, state: *mut *mut c_void) -> c_int;
                fmi2::fmi2DoStep(c: *mut c_void, t: f64, h: f64, no_set_prior: c_int) -> c_int;
                fmi2::fmi2GetStatus(c: *mut c_void, kind: c_int, value: *mut c_int) -> c_int;
                fmi2::fmi2GetRealStatus(c: *mut c_void, kind: c_int, value: *mut f64) -> c_int;
                fmi2::fmi2GetIntegerStatus(c: *mut c_void, kind: c_int, value: *mut c_int) -> c_int;
                fmi2::fmi2GetBooleanStatus(c: *mut c_void, kind: c_int, value: *mut c_int) -> c_int;
                fmi2::fmi2GetStringStatus(c: *mut c_void, kind: c_int, value: *mut *const c_char) -> c_int;

                fmi3::fmi3GetVersion() -> *const c_char;
                fmi3::fmi3SetDebugLogging(c: *mut c_void, logging_on: bool, n: usize, categories: *const *const c_char) -> c_int;
                fmi3::fmi3InstantiateCoSimulation(name: *const c_char, token: *const c_char, resource_path: *const c_char,
                    visible: bool, logging_on: bool, event_mode_used: bool, early_return_allowed: bool,
                    required_intermediate_variables: *const u32, n_required: usize, environment: *mut c_void,
                    log_message: Option<$crate::Fmi3Logger>, intermediate_update: *const c_void) -> *mut c_void;
                fmi3::fmi3FreeInstance(c: *mut c_void) -> ();
                fmi3::fmi3EnterInitializationMode(c: *mut c_void, tolerance_defined: bool, tolerance: f64, start_time: f64,
                    stop_time_defined: bool, stop_time: f64) -> c_int;
                fmi3::fmi3ExitInitializationMode(c: *mut c_void) -> c_int;
                fmi3::fmi3Terminate(c: *mut c_void) -> c_int;
                fmi3::fmi3Reset(c: *mut c_void) -> c_int;
                fmi3::fmi3GetFloat64(c: *mut c_void, vr: *const u32, n: usize, values: *mut f64, n_values: usize) -> c_int;
                fmi3::fmi3SetFloat64(c: *mut c_void, vr: *const u32, n: usize, values: *const f64, n_values: usize) -> c_int;
                fmi3::fmi3GetInt32(c: *mut c_void, vr: *const u32, n: usize, values: *mut i32, n_values: usize) -> c_int;
                fmi3::fmi3SetInt32(c: *mut c_void, vr: *const u32, n: usize, values: *const i32, n_values: usize) -> c_int;
                fmi3::fmi3GetBoolean(c: *mut c_void, vr: *const u32, n: usize, values: *mut bool, n_values: usize) -> c_int;
                fmi3::fmi3SetBoolean(c: *mut c_void, vr: *const u32, n: usize, values: *const bool, n_values: usize) -> c_int;
                fmi3::fmi3GetString(c: *mut c_void, vr: *const u32, n: usize, values: *mut *const c_char, n_values: usize) -> c_int;
                fmi3::fmi3SetString(c: *mut c_void, vr: *const u32, n: usize, values: *const *const c_char, n_values: usize) -> c_int;
                fmi3::fmi3GetFMUState(c: *mut c_void, state: *mut *mut c_void) -> c_int;
                fmi3::fmi3SetFMUState(c: *mut c_void, state: *mut c_void) -> c_int;
                fmi3::fmi3FreeFMUState(c: *mut c_void, state: *mut *mut c_void) -> c_int;
                fmi3::fmi3SerializedFMUStateSize(c: *mut c_void, state: *mut c_void, size: *mut usize) -> c_int;
                fmi3::fmi3SerializeFMUState(c: *mut c_void, state: *mut c_void, bytes: *mut u8, size: usize) -> c_int;
                fmi3::fmi3DeserializeFMUState(c: *mut c_void, bytes: *const u8, size: usize, state: *mut *mut c_void) -> c_int;
                fmi3::fmi3DoStep(c: *mut c_void, t: f64, h: f64, no_set_prior: bool, event_handling_needed: *mut bool,
                    terminate_simulation: *mut bool, early_return: *mut bool, last_successful_time: *mut f64) -> c_int;
            }

            $crate::__fmi_unsupported! { $model;
                fmi2GetDirectionalDerivative(c, unknowns: *const u32, n_unknowns: usize, knowns: *const u32, n_knowns: usize,
                    dv_known: *const f64, dv_unknown: *mut f64) => "providesDirectionalDerivative=\"false\"";
                fmi2SetRealInputDerivatives(c, vr: *const u32, n: usize, order: *const c_int, value: *const f64)
                    => "canInterpolateInputs=\"false\"";
                fmi2GetRealOutputDerivatives(c, vr: *const u32, n: usize, order: *const c_int, value: *mut f64)
                    => "maxOutputDerivativeOrder=\"0\"";
                fmi2CancelStep(c) => "steps are never asynchronous (canRunAsynchronuously=\"false\")";

                fmi3EnterEventMode(c) => "hasEventMode=\"false\"";
                fmi3GetBinary(c, vr: *const u32, n: usize, sizes: *mut usize, values: *mut *const u8, n_values: usize)
                    => "this FMU has no Binary variables";
                fmi3SetBinary(c, vr: *const u32, n: usize, sizes: *const usize, values: *const *const u8, n_values: usize)
                    => "this FMU has no Binary variables";
                fmi3GetClock(c, vr: *const u32, n: usize, values: *mut bool) => "this FMU has no clocks";
                fmi3SetClock(c, vr: *const u32, n: usize, values: *const bool) => "this FMU has no clocks";
                fmi3GetNumberOfVariableDependencies(c, vr: u32, n: *mut usize) => "providesPerElementDependencies=\"false\"";
                fmi3GetVariableDependencies(c, dependent: u32, element_indices_of_dependent: *mut usize, independents: *mut u32,
                    element_indices_of_independents: *mut usize, dependency_kinds: *mut c_int, n_dependencies: usize)
                    => "providesPerElementDependencies=\"false\"";
                fmi3GetDirectionalDerivative(c, unknowns: *const u32, n_unknowns: usize, knowns: *const u32, n_knowns: usize,
                    seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize)
                    => "providesDirectionalDerivatives=\"false\"";
                fmi3GetAdjointDerivative(c, unknowns: *const u32, n_unknowns: usize, knowns: *const u32, n_knowns: usize,
                    seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize)
                    => "providesAdjointDerivatives=\"false\"";
                fmi3EnterConfigurationMode(c) => "this FMU has no structural parameters";
                fmi3ExitConfigurationMode(c) => "this FMU has no structural parameters";
                fmi3GetIntervalDecimal(c, vr: *const u32, n: usize, intervals: *mut f64, qualifiers: *mut c_int)
                    => "this FMU has no clocks";
                fmi3GetIntervalFraction(c, vr: *const u32, n: usize, counters: *mut u64, resolutions: *mut u64, qualifiers: *mut c_int)
                    => "this FMU has no clocks";
                fmi3GetShiftDecimal(c, vr: *const u32, n: usize, shifts: *mut f64) => "this FMU has no clocks";
                fmi3GetShiftFraction(c, vr: *const u32, n: usize, counters: *mut u64, resolutions: *mut u64)
                    => "this FMU has no clocks";
                fmi3SetIntervalDecimal(c, vr: *const u32, n: usize, intervals: *const f64) => "this FMU has no clocks";
                fmi3SetIntervalFraction(c, vr: *const u32, n: usize, counters: *const u64, resolutions: *const u64)
                    => "this FMU has no clocks";
                fmi3SetShiftDecimal(c, vr: *const u32, n: usize, shifts: *const f64) => "this FMU has no clocks";
                fmi3SetShiftFraction(c, vr: *const u32, n: usize, counters: *const u64, resolutions: *const u64)
                    => "this FMU has no clocks";
                fmi3EvaluateDiscreteStates(c) => "providesEvaluateDiscreteStates=\"false\"";
                fmi3UpdateDiscreteStates(c, discrete_states_need_update: *mut bool, terminate_simulation: *mut bool,
                    nominals_changed: *mut bool, values_changed: *mut bool, next_event_time_defined: *mut bool,
                    next_event_time: *mut f64) => "hasEventMode=\"false\"";
                fmi3EnterContinuousTimeMode(c) => "co-simulation only (no model exchange)";
                fmi3CompletedIntegratorStep(c, no_set_prior: bool, enter_event_mode: *mut bool, terminate_simulation: *mut bool)
                    => "co-simulation only (no model exchange)";
                fmi3SetTime(c, time: f64) => "co-simulation only (no model exchange)";
                fmi3SetContinuousStates(c, x: *const f64, nx: usize) => "co-simulation only (no model exchange)";
                fmi3GetContinuousStateDerivatives(c, derivatives: *mut f64, nx: usize) => "co-simulation only (no model exchange)";
                fmi3GetEventIndicators(c, indicators: *mut f64, ni: usize) => "co-simulation only (no model exchange)";
                fmi3GetContinuousStates(c, x: *mut f64, nx: usize) => "co-simulation only (no model exchange)";
                fmi3GetNominalsOfContinuousStates(c, nominals: *mut f64, nx: usize) => "co-simulation only (no model exchange)";
                fmi3GetNumberOfEventIndicators(c, n: *mut usize) => "co-simulation only (no model exchange)";
                fmi3GetNumberOfContinuousStates(c, n: *mut usize) => "co-simulation only (no model exchange)";
                fmi3EnterStepMode(c) => "hasEventMode=\"false\": ExitInitializationMode enters Step Mode directly";
                fmi3GetOutputDerivatives(c, vr: *const u32, n: usize, orders: *const i32, values: *mut f64, n_values: usize)
                    => "maxOutputDerivativeOrder=\"0\"";
                fmi3ActivateModelPartition(c, clock_reference: u32, activation_time: f64)
                    => "co-simulation only (no scheduled execution)";
            }

            $crate::__fmi3_no_type! { $model;
                fmi3GetFloat32 fmi3SetFloat32 f32, "Float32";
                fmi3GetInt8 fmi3SetInt8 i8, "Int8";
                fmi3GetUInt8 fmi3SetUInt8 u8, "UInt8";
                fmi3GetInt16 fmi3SetInt16 i16, "Int16";
                fmi3GetUInt16 fmi3SetUInt16 u16, "UInt16";
                fmi3GetUInt32 fmi3SetUInt32 u32, "UInt32";
                fmi3GetInt64 fmi3SetInt64 i64, "Int64";
                fmi3GetUInt64 fmi3SetUInt64 u64, "UInt64";
            }

            #[unsafe(no_mangle)]
            #[allow(non_snake_case, clippy::missing_safety_doc)]
            /// `fmi3InstantiateModelExchange` (FMI C API): not supported, logs and returns NULL.
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: *const c_char, _token: *const c_char, _resource_path: *const c_char, _visible: bool,
                logging_on: bool, environment: *mut c_void, log_message: Option<$crate::Fmi3Logger>,
            ) -> *mut c_void {
                unsafe {
                    $crate::abi::fmi3::instantiate_unsupported::<$model>(
                        "fmi3InstantiateModelExchange", name, logging_on, environment, log_message)
                }
            }

            #[unsafe(no_mangle)]
            #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            /// `fmi3InstantiateScheduledExecution` (FMI C API): not supported, logs and returns NULL.
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: *const c_char, _token: *const c_char, _resource_path: *const c_char, _visible: bool,
                logging_on: bool, environment: *mut c_void, log_message: Option<$crate::Fmi3Logger>,
                _clock_update: *const c_void, _lock_preemption: *const c_void, _unlock_preemption: *const c_void,
            ) -> *mut c_void {
                unsafe {
                    $crate::abi::fmi3::instantiate_unsupported::<$model>(
                        "fmi3InstantiateScheduledExecution", name, logging_on, environment, log_message)
                }
            }

            #[unsafe(no_mangle)]
            #[allow(clippy::missing_safety_doc)]
            /// The modelDescription.xml this binary expects (`fmi_version` 2 or 3), snprintf-style:
            /// writes at most `size` bytes including the NUL into `buffer` (may be NULL when
            /// `size` is 0) and returns the full length without the NUL, or 0 for another version.
            pub unsafe extern "C" fn fmi_export_model_description(
                fmi_version: u32, buffer: *mut c_char, size: usize,
            ) -> usize {
                unsafe { $crate::description::write_c::<$model>(fmi_version, buffer, size) }
            }
        };
    };
}
