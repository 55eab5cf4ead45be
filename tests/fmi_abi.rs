//! Misuse of the C ABI (PantographLumped, FMI 2.0 and 3.0): each call gives an error status and
//! a log line naming the function and the reason, and the process and the instance survive.

use std::ffi::{CString, c_char};
use std::sync::Arc;

use integration_tests::{LoadedFmu, LogSink, fmi2, fmi3, load, status};

const MODEL: &str = "PantographLumped";

fn fmi2_instance(fmu: &LoadedFmu) -> fmi2::Instance {
    fmi2::Instance::try_new(
        fmi2::api(fmu),
        "abi",
        &fmu.token(),
        Arc::new(LogSink::default()),
    )
    .expect("instantiate")
}

fn fmi3_instance(fmu: &LoadedFmu, logging_on: bool) -> fmi3::Instance {
    fmi3::Instance::try_new(
        fmi3::api(fmu),
        "abi",
        &fmu.token(),
        None,
        logging_on,
        Arc::new(LogSink::default()),
    )
    .expect("instantiate with a NULL resource path")
}

/// The last log line is an error from `function` that mentions every word of `words`.
fn assert_logged(log: &LogSink, function: &str, words: &[&str]) {
    let record = log.last().expect("a log message");
    assert_eq!(record.status, status::ERROR, "{record:?}");
    assert_eq!(record.category, "logStatusError", "{record:?}");
    assert!(record.environment_ok);
    assert!(
        record.message.starts_with(&format!("{function}: ")),
        "{record:?}"
    );
    for word in words {
        assert!(
            record.message.contains(word),
            "{word:?} not in {:?}",
            record.message
        );
    }
}

#[test]
fn fmi2_do_step_before_initialization_is_an_error_and_the_instance_recovers() {
    let fmu = load(MODEL, 2);
    let instance = fmi2_instance(&fmu);
    assert_eq!(instance.do_step(0.0, 1e-3), status::ERROR);
    assert_logged(
        &instance.log,
        "fmi2DoStep",
        &["illegal call sequence", "Instantiated"],
    );
    instance.initialize(None);
    assert_eq!(instance.do_step(0.0, 1e-3), status::OK);
}

#[test]
fn fmi2_fixed_parameter_after_initialization_is_rejected() {
    let fmu = load(MODEL, 2);
    let instance = fmi2_instance(&fmu);
    let m1 = fmu.value_reference("m1");
    assert_eq!(
        instance.set_real(m1, 8.0),
        status::OK,
        "allowed before initialisation"
    );
    instance.initialize(None);
    assert_eq!(instance.set_real(m1, 9.0), status::ERROR);
    assert_logged(
        &instance.log,
        "fmi2SetReal",
        &["m1", "fixed", "ExitInitializationMode"],
    );
    assert_eq!(
        instance.get_reals(&[m1]),
        (status::OK, vec![8.0]),
        "value unchanged"
    );
    let head = fmu.value_reference("head_position");
    assert_eq!(instance.set_real(head, 1.0), status::ERROR);
    assert_logged(&instance.log, "fmi2SetReal", &["head_position", "output"]);
}

#[test]
fn fmi2_unknown_value_reference_nan_and_wrong_type() {
    let fmu = load(MODEL, 2);
    let instance = fmi2_instance(&fmu);
    instance.initialize(None);
    assert_eq!(instance.set_real(999, 1.0), status::ERROR);
    assert_logged(
        &instance.log,
        "fmi2SetReal",
        &["unknown value reference 999"],
    );
    assert_eq!(instance.get_reals(&[999]).0, status::ERROR);
    assert_logged(
        &instance.log,
        "fmi2GetReal",
        &["unknown value reference 999"],
    );
    let force = fmu.value_reference("contact_force");
    assert_eq!(instance.set_real(force, f64::NAN), status::ERROR);
    assert_logged(
        &instance.log,
        "fmi2SetReal",
        &["contact_force", "not finite"],
    );
    let m1 = fmu.value_reference("m1");
    let mut integer = 0;
    // SAFETY: live component, one element.
    let code = unsafe { (instance.api.get_integer)(instance.component, &m1, 1, &mut integer) };
    assert_eq!(code, status::ERROR);
    assert_logged(&instance.log, "fmi2GetInteger", &["m1", "Float64", "Int32"]);
    assert_eq!(
        instance.do_step(0.0, 1e-3),
        status::OK,
        "instance still usable"
    );
}

#[test]
fn fmi2_null_pointers_are_errors_not_crashes() {
    let fmu = load(MODEL, 2);
    let api = fmi2::api(&fmu);
    let instance = fmi2_instance(&fmu);
    instance.initialize(None);
    // SAFETY: deliberately NULL arguments; the FMU must check them.
    unsafe {
        let mut value = 0.0;
        assert_eq!(
            (api.get_real)(instance.component, std::ptr::null(), 1, &mut value),
            status::ERROR
        );
        assert_logged(&instance.log, "fmi2GetReal", &["NULL"]);
        assert_eq!(
            (api.do_step)(std::ptr::null_mut(), 0.0, 1e-3, 1),
            status::ERROR
        );
        assert_eq!(
            (api.get_fmu_state)(instance.component, std::ptr::null_mut()),
            status::ERROR
        );
        assert_logged(&instance.log, "fmi2GetFMUstate", &["NULL"]);
        assert_eq!(
            (api.set_fmu_state)(instance.component, std::ptr::null_mut()),
            status::ERROR
        );
        assert_eq!(
            (api.free_fmu_state)(instance.component, std::ptr::null_mut()),
            status::OK
        );
        (api.free_instance)(std::ptr::null_mut());
        let name = CString::new("x").unwrap();
        let token = CString::new(fmu.token()).unwrap();
        let none = (api.instantiate)(
            name.as_ptr(),
            1,
            token.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            1,
        );
        assert!(none.is_null(), "no callbacks: NULL");
    }
    assert_eq!(instance.do_step(0.0, 1e-3), status::OK);
}

#[test]
fn fmi2_wrong_token_and_wrong_type_give_null_and_a_message() {
    let fmu = load(MODEL, 2);
    let api = fmi2::api(&fmu);
    let log = Arc::new(LogSink::default());
    assert!(
        fmi2::Instance::try_new(
            api,
            "bad",
            "{00000000-0000-0000-0000-000000000000}",
            log.clone()
        )
        .is_none()
    );
    let record = log.last().expect("message");
    assert_eq!(record.status, status::ERROR);
    assert!(
        record.message.contains("token") && record.message.contains("does not match"),
        "{record:?}"
    );
}

#[test]
fn model_exchange_is_refused_with_a_message() {
    let fmu = load(MODEL, 2);
    let api = fmi2::api(&fmu);
    let log = Arc::new(LogSink::default());
    let callbacks = fmi2::CallbackFunctions {
        logger: Some(integration_tests::fmi2_logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: Arc::as_ptr(&log) as *mut _,
    };
    let name = CString::new("me").unwrap();
    let token = CString::new(fmu.token()).unwrap();
    // SAFETY: valid arguments; fmi2ModelExchange = 0.
    let c = unsafe {
        (api.instantiate)(
            name.as_ptr(),
            0,
            token.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            1,
        )
    };
    assert!(c.is_null());
    assert!(
        log.last()
            .unwrap()
            .message
            .contains("fmi2CoSimulation only"),
        "{:?}",
        log.last()
    );

    let fmu3 = load(MODEL, 3);
    let instantiate_me = fmi3::api(&fmu3).instantiate_model_exchange;
    let log3 = Arc::new(LogSink::default());
    let token3 = CString::new(fmu3.token()).unwrap();
    // SAFETY: valid arguments.
    let i = unsafe {
        instantiate_me(
            name.as_ptr(),
            token3.as_ptr(),
            std::ptr::null(),
            false,
            true,
            Arc::as_ptr(&log3) as *mut _,
            Some(integration_tests::fmi3_logger),
        )
    };
    assert!(i.is_null());
    assert!(
        log3.last()
            .unwrap()
            .message
            .contains("co-simulation FMU only"),
        "{:?}",
        log3.last()
    );
}

#[test]
fn fmi2_percent_in_messages_is_escaped_for_printf() {
    let fmu = load(MODEL, 2);
    let api = fmi2::api(&fmu);
    let log = Arc::new(LogSink::default());
    let callbacks = fmi2::CallbackFunctions {
        logger: Some(integration_tests::fmi2_logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: Arc::as_ptr(&log) as *mut _,
    };
    let name = CString::new("percent").unwrap();
    let token = CString::new(fmu.token()).unwrap();
    let location = CString::new("file:///tmp/100%25/resources").unwrap();
    // SAFETY: valid arguments; the component is freed below.
    unsafe {
        let c = (api.instantiate)(
            name.as_ptr(),
            1,
            token.as_ptr(),
            location.as_ptr(),
            &callbacks,
            0,
            1,
        );
        assert!(!c.is_null());
        (api.free_instance)(c);
    }
    let record = log.last().expect("instantiation message");
    assert_eq!(record.status, status::OK);
    assert!(
        record.message.contains("/tmp/100%%/resources"),
        "{record:?}"
    );
}

#[test]
fn fmi2_step_checks_communication_point_and_stop_time() {
    let fmu = load(MODEL, 2);
    let instance = fmi2_instance(&fmu);
    instance.initialize(Some(0.01));
    assert_eq!(instance.do_step(0.005, 1e-3), status::ERROR);
    assert_logged(&instance.log, "fmi2DoStep", &["currentCommunicationPoint"]);
    assert_eq!(instance.do_step(0.0, 0.02), status::ERROR);
    assert_logged(&instance.log, "fmi2DoStep", &["stopTime"]);
    assert_eq!(instance.do_step(0.0, 0.0), status::ERROR);
    assert_logged(&instance.log, "fmi2DoStep", &["> 0"]);
    // A step ending on the stop time within rounding is fine.
    assert_eq!(instance.do_step(0.0, 0.01 + 1e-15), status::OK);
}

#[test]
fn fmi2_unsupported_function_is_an_error_with_a_reason() {
    let fmu = load(MODEL, 2);
    let instance = fmi2_instance(&fmu);
    instance.initialize(None);
    let vr = fmu.value_reference("head_position");
    let (seed, mut out) = (1.0, 0.0);
    // SAFETY: valid arrays of one element.
    let code = unsafe {
        (instance.api.get_directional_derivative)(
            instance.component,
            &vr,
            1,
            &vr,
            1,
            &seed,
            &mut out,
        )
    };
    assert_eq!(code, status::ERROR);
    assert_logged(
        &instance.log,
        "fmi2GetDirectionalDerivative",
        &["not supported"],
    );
}

#[test]
fn fmi3_do_step_before_initialization_and_fixed_parameter_after() {
    let fmu = load(MODEL, 3);
    let instance = fmi3_instance(&fmu, true);
    assert_eq!(instance.do_step(0.0, 1e-3).status, status::ERROR);
    assert_logged(&instance.log, "fmi3DoStep", &["illegal call sequence"]);
    let (status_code, _) = instance.get_float64s(&[fmu.value_reference("head_position")]);
    assert_eq!(status_code, status::ERROR, "no get in Instantiated");
    instance.initialize(None);
    let k2 = fmu.value_reference("k2");
    assert_eq!(instance.set_float64(k2, 1.0), status::ERROR);
    assert_logged(&instance.log, "fmi3SetFloat64", &["k2", "fixed"]);
    let step = instance.do_step(0.0, 1e-3);
    assert_eq!(step.status, status::OK);
    assert!(!step.terminate);
    assert_eq!(step.last_successful_time, 1e-3);
}

#[test]
fn fmi3_unknown_value_reference_nan_counts_and_types() {
    let fmu = load(MODEL, 3);
    let instance = fmi3_instance(&fmu, true);
    instance.initialize(None);
    assert_eq!(instance.set_float64(4242, 1.0), status::ERROR);
    assert_logged(
        &instance.log,
        "fmi3SetFloat64",
        &["unknown value reference 4242"],
    );
    let force = fmu.value_reference("contact_force");
    assert_eq!(instance.set_float64(force, f64::NAN), status::ERROR);
    assert_logged(
        &instance.log,
        "fmi3SetFloat64",
        &["contact_force", "not finite"],
    );
    assert_eq!(instance.set_float64(force, f64::INFINITY), status::ERROR);
    let m3 = fmu.value_reference("m3");
    assert_eq!(instance.get_float64s(&[m3]), (status::OK, vec![7.5]));
    // SAFETY: arrays sized as claimed except for the deliberate nValues mismatch.
    unsafe {
        let mut values = [0.0; 2];
        let code = (instance.api.get_float64)(instance.instance, &m3, 1, values.as_mut_ptr(), 2);
        assert_eq!(code, status::ERROR);
        assert_logged(
            &instance.log,
            "fmi3GetFloat64",
            &["nValues = 2", "nValueReferences = 1"],
        );
        let mut small = 0i8;
        assert_eq!(
            (instance.api.get_int8)(instance.instance, &m3, 1, &mut small, 1),
            status::ERROR
        );
        assert_logged(&instance.log, "fmi3GetInt8", &["Int8"]);
        assert_eq!(
            (instance.api.get_int8)(instance.instance, std::ptr::null(), 0, &mut small, 0),
            status::OK
        );
        assert_eq!(
            (instance.api.enter_event_mode)(instance.instance),
            status::ERROR
        );
        assert_logged(
            &instance.log,
            "fmi3EnterEventMode",
            &["not supported", "hasEventMode"],
        );
        let mut value = 0.0;
        assert_eq!(
            (instance.api.get_float64)(instance.instance, &m3, 1, std::ptr::null_mut(), 1),
            status::ERROR
        );
        assert_logged(&instance.log, "fmi3GetFloat64", &["NULL"]);
        assert_eq!(
            (instance.api.get_float64)(std::ptr::null_mut(), &m3, 1, &mut value, 1),
            status::ERROR
        );
        let code = (instance.api.do_step)(
            instance.instance,
            0.0,
            1e-3,
            true,
            std::ptr::null_mut(),
            std::ptr::null_mut(),
            std::ptr::null_mut(),
            std::ptr::null_mut(),
        );
        assert_eq!(code, status::ERROR);
        assert_logged(&instance.log, "fmi3DoStep", &["NULL"]);
    }
    assert_eq!(
        instance.do_step(0.0, 1e-3).status,
        status::OK,
        "instance still usable"
    );
}

#[test]
fn fmi3_wrong_token_gives_null_and_a_message() {
    let fmu = load(MODEL, 3);
    let log = Arc::new(LogSink::default());
    let bad = fmi3::Instance::try_new(
        fmi3::api(&fmu),
        "bad",
        "{not-the-token}",
        Some("/tmp/"),
        true,
        log.clone(),
    );
    assert!(bad.is_none());
    let record = log.last().expect("message");
    assert_eq!(record.status, status::ERROR);
    assert!(
        record
            .message
            .starts_with("fmi3InstantiateCoSimulation: token"),
        "{record:?}"
    );
}

#[test]
fn fmi3_logging_off_means_no_callback_calls() {
    let fmu = load(MODEL, 3);
    let instance = fmi3_instance(&fmu, false);
    assert_eq!(instance.do_step(0.0, 1e-3).status, status::ERROR);
    assert_eq!(instance.set_float64(999, 0.0), status::ERROR);
    assert!(
        instance.log.records().is_empty(),
        "{:?}",
        instance.log.records()
    );
    // Switching it on with one category enables exactly that category.
    let category = CString::new("logStatusError").unwrap();
    let categories: [*const c_char; 1] = [category.as_ptr()];
    // SAFETY: one valid category string.
    let code = unsafe {
        (instance.api.set_debug_logging)(instance.instance, true, 1, categories.as_ptr())
    };
    assert_eq!(code, status::OK);
    assert_eq!(instance.set_float64(999, 0.0), status::ERROR);
    assert_logged(&instance.log, "fmi3SetFloat64", &["999"]);
    let unknown = CString::new("logNoSuchThing").unwrap();
    let categories: [*const c_char; 1] = [unknown.as_ptr()];
    // SAFETY: as above.
    let code = unsafe {
        (instance.api.set_debug_logging)(instance.instance, true, 1, categories.as_ptr())
    };
    assert_eq!(code, status::ERROR);
    assert_logged(&instance.log, "fmi3SetDebugLogging", &["logNoSuchThing"]);
}

#[test]
fn fmi3_reset_returns_to_start_values() {
    let fmu = load(MODEL, 3);
    let instance = fmi3_instance(&fmu, true);
    let force = fmu.value_reference("contact_force");
    let head = fmu.value_reference("head_position");
    instance.initialize(None);
    assert_eq!(instance.set_float64(force, 300.0), status::OK);
    assert_eq!(instance.do_step(0.0, 0.01).status, status::OK);
    assert!(instance.get_float64s(&[head]).1[0] < 0.0);
    // SAFETY: live instance.
    unsafe {
        assert_eq!((instance.api.terminate)(instance.instance), status::OK);
        assert_eq!((instance.api.reset)(instance.instance), status::OK);
    }
    instance.initialize(None);
    assert_eq!(
        instance.get_float64s(&[head, force]),
        (status::OK, vec![0.0, 169.0])
    );
}

#[test]
fn fmi3_null_log_callback_is_allowed() {
    let fmu = load(MODEL, 3);
    let api = fmi3::api(&fmu);
    let name = CString::new("silent").unwrap();
    let token = CString::new(fmu.token()).unwrap();
    // SAFETY: valid strings; logMessage and instanceEnvironment NULL as FMI 3 allows.
    unsafe {
        let instance = (api.instantiate_co_simulation)(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            true,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            std::ptr::null(),
        );
        assert!(!instance.is_null());
        assert_eq!(
            (api.do_step)(
                instance,
                0.0,
                1e-3,
                true,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            status::ERROR,
            "an error with nobody to tell"
        );
        let wrong = CString::new("{wrong}").unwrap();
        let none = (api.instantiate_co_simulation)(
            name.as_ptr(),
            wrong.as_ptr(),
            std::ptr::null(),
            false,
            true,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            std::ptr::null(),
        );
        assert!(none.is_null());
        (api.free_instance)(instance);
    }
}
