//! The glue's Int32, Boolean and String paths, calculated parameters, tunable parameters, the
//! resource location and termination requests, through the self-test FMU `AllTypes`
//! (`fmu/fmi/examples/all_types.rs`), FMI 2.0 and 3.0.

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::sync::Arc;

use integration_tests::{LogSink, fmi2, fmi3, load_path, selftest_path, status};

/// `fmi3SetBoolean` taking bytes: the test passes 2, which a C caller can, to see that any
/// non-zero byte reads as true (the shared table types it `*const bool`, where 2 is invalid).
type Fmi3SetBooleanBytes =
    unsafe extern "C" fn(*mut c_void, *const u32, usize, *const u8, usize) -> c_int;

fn text(p: *const c_char) -> String {
    assert!(!p.is_null());
    // SAFETY: the FMU returns NUL-terminated strings valid until its next GetString.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

#[test]
fn fmi2_integer_boolean_string_and_termination() {
    let fmu = load_path(&selftest_path(2), "AllTypes", 2);
    let api = fmi2::api(&fmu);
    let get_integer = api.get_integer;
    let set_integer = api.set_integer;
    let get_string = api.get_string;
    let set_string = api.set_string;
    let get_boolean_status = api.get_boolean_status;
    let vr = |name: &str| fmu.value_reference(name);
    let log = Arc::new(LogSink::default());
    // Instantiate with a percent-encoded file URI: the model sees the decoded directory.
    let callbacks = fmi2::CallbackFunctions {
        logger: Some(integration_tests::fmi2_logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: Arc::as_ptr(&log) as *mut c_void,
    };
    let name = CString::new("types").unwrap();
    let token = CString::new(fmu.token()).unwrap();
    let location = CString::new("file:///tmp/fmu%20dir/resources").unwrap();
    // SAFETY: valid arguments; every pointer passed below points to live data of the right size.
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
        let label = CString::new("pantograph").unwrap();
        assert_eq!(set_string(c, &vr("label"), 1, &label.as_ptr()), status::OK);
        let empty = CString::new("").unwrap();
        assert_eq!(
            set_string(c, &vr("label"), 1, &empty.as_ptr()),
            status::ERROR
        );
        assert!(
            log.last().unwrap().message.contains("label"),
            "{:?}",
            log.last()
        );
        assert_eq!(
            set_integer(c, &vr("limit"), 1, &0),
            status::ERROR,
            "below min 1"
        );
        assert!(log.last().unwrap().message.contains("below min 1"));
        assert_eq!(set_integer(c, &vr("limit"), 1, &3), status::OK);
        assert_eq!(set_integer(c, &vr("offset"), 1, &2), status::OK);
        assert_eq!((api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0), status::OK);
        assert_eq!((api.enter_initialization_mode)(c), status::OK);
        assert_eq!((api.exit_initialization_mode)(c), status::OK);

        let mut strings = [std::ptr::null(); 2];
        let refs = [vr("label"), vr("resource_directory")];
        assert_eq!(
            get_string(c, refs.as_ptr(), 2, strings.as_mut_ptr()),
            status::OK
        );
        assert_eq!(text(strings[0]), "pantograph");
        assert_eq!(text(strings[1]), "/tmp/fmu dir/resources");
        let mut length = 0;
        assert_eq!(
            get_integer(c, &vr("label_length"), 1, &mut length),
            status::OK
        );
        assert_eq!(length, 10);
        assert_eq!(
            set_integer(c, &vr("label_length"), 1, &1),
            status::ERROR,
            "calculated parameter"
        );
        assert_eq!(
            set_integer(c, &vr("limit"), 1, &9),
            status::ERROR,
            "fixed after init"
        );
        let gain = vr("gain");
        assert_eq!(
            (api.set_real)(c, &gain, 1, &2.0),
            status::OK,
            "tunable in step mode"
        );

        let u = vr("u");
        assert_eq!((api.set_real)(c, &u, 1, &1.0), status::OK);
        for n in 0..2 {
            assert_eq!((api.do_step)(c, f64::from(n) * 0.1, 0.1, 1), status::OK);
        }
        // Third step reaches the limit: Discard + fmi2Terminated = true.
        assert_eq!((api.do_step)(c, 0.2, 0.1, 1), status::DISCARD);
        let mut terminated = 0;
        assert_eq!(get_boolean_status(c, 3, &mut terminated), status::OK);
        assert_eq!(terminated, 1);
        let mut integral = 0.0;
        assert_eq!(
            (api.get_real)(c, &vr("integral"), 1, &mut integral),
            status::OK
        );
        assert!(
            (integral - 3.0 * 0.1 * (2.0 * 1.0 + 2.0)).abs() < 1e-12,
            "{integral}"
        );
        let mut steps = 0;
        assert_eq!(get_integer(c, &vr("steps"), 1, &mut steps), status::OK);
        assert_eq!(steps, 3);
        (api.free_instance)(c);
    }
}

#[test]
fn fmi3_int32_boolean_string_resources_and_termination() {
    let fmu = load_path(&selftest_path(3), "AllTypes", 3);
    let api = fmi3::api(&fmu);
    let get_int32 = api.get_int32;
    let set_int32 = api.set_int32;
    let set_boolean: Fmi3SetBooleanBytes = fmu.symbol("fmi3SetBoolean");
    let get_boolean = api.get_boolean;
    let get_string = api.get_string;
    let set_string = api.set_string;
    let vr = |name: &str| fmu.value_reference(name);
    let resource = |path: Option<&str>| -> String {
        let instance = fmi3::Instance::try_new(
            api,
            "r",
            &fmu.token(),
            path,
            true,
            Arc::new(LogSink::default()),
        )
        .unwrap();
        instance.initialize(None);
        let mut value = std::ptr::null();
        // SAFETY: one element.
        assert_eq!(
            unsafe {
                get_string(
                    instance.instance,
                    &vr("resource_directory"),
                    1,
                    &mut value,
                    1,
                )
            },
            status::OK
        );
        text(value)
    };
    assert_eq!(resource(None), "", "NULL resource path = no resources");
    assert_eq!(resource(Some("/tmp/fmu/resources/")), "/tmp/fmu/resources");
    assert_eq!(resource(Some("/tmp/fmu/resources")), "/tmp/fmu/resources");

    let instance = fmi3::Instance::try_new(
        api,
        "types",
        &fmu.token(),
        Some("/tmp/"),
        true,
        Arc::new(LogSink::default()),
    )
    .unwrap();
    let c = instance.instance;
    // SAFETY: every pointer points to live data of the stated length.
    unsafe {
        // A C bool byte other than 0/1 must still read as true, never as an invalid Rust bool.
        assert_eq!(set_boolean(c, &vr("enabled"), 1, &2u8, 1), status::OK);
        assert_eq!(set_int32(c, &vr("limit"), 1, &2, 1), status::OK);
        assert_eq!(
            set_int32(c, &vr("limit"), 1, &2, 2),
            status::ERROR,
            "nValues mismatch"
        );
        let label = CString::new("a longer label").unwrap();
        assert_eq!(
            set_string(c, &vr("label"), 1, &label.as_ptr(), 1),
            status::OK
        );
        assert_eq!(
            set_string(c, &vr("label"), 1, std::ptr::null(), 1),
            status::ERROR
        );
        let null_string: *const c_char = std::ptr::null();
        assert_eq!(
            set_string(c, &vr("label"), 1, &null_string, 1),
            status::ERROR
        );
        assert!(instance.log.last().unwrap().message.contains("NULL"));
        instance.initialize(None);
        let mut enabled = false;
        assert_eq!(
            get_boolean(c, &vr("enabled"), 1, &mut enabled, 1),
            status::OK
        );
        assert!(enabled);
        let mut length = 0;
        assert_eq!(
            get_int32(c, &vr("label_length"), 1, &mut length, 1),
            status::OK
        );
        assert_eq!(length, 14);
        let mut wrong = 0;
        assert_eq!(
            get_int32(c, &vr("enabled"), 1, &mut wrong, 1),
            status::ERROR,
            "Boolean is not Int32"
        );
        assert!(instance.log.last().unwrap().message.contains("Boolean"));
    }
    assert_eq!(instance.set_float64(vr("u"), 1.0), status::OK);
    let first = instance.do_step(0.0, 0.5);
    assert_eq!((first.status, first.terminate), (status::OK, false));
    let second = instance.do_step(0.5, 0.5);
    assert_eq!(
        (second.status, second.terminate),
        (status::OK, true),
        "limit reached"
    );
    assert_eq!(second.last_successful_time, 1.0);
    let (code, values) = instance.get_float64s(&[vr("integral")]);
    assert_eq!((code, values[0]), (status::OK, 1.0));
}

#[test]
fn a_panicking_model_gives_fatal_and_the_process_survives() {
    for version in [2u32, 3] {
        let fmu = load_path(&selftest_path(version), "AllTypes", version);
        let label = CString::new("panic").unwrap();
        let vr = fmu.value_reference("label");
        let check_log = |log: &LogSink| {
            let record = log.last().expect("a message");
            assert_eq!(record.status, status::FATAL, "{record:?}");
            assert!(
                record.message.contains("panic") && record.message.contains("deliberate"),
                "{record:?}"
            );
        };
        if version == 2 {
            let set_string = fmi2::api(&fmu).set_string;
            let instance = fmi2::Instance::try_new(
                fmi2::api(&fmu),
                "p",
                &fmu.token(),
                Arc::new(LogSink::default()),
            )
            .unwrap();
            // SAFETY: one valid string.
            assert_eq!(
                unsafe { set_string(instance.component, &vr, 1, &label.as_ptr()) },
                status::FATAL
            );
            check_log(&instance.log);
            assert_eq!(
                instance.do_step(0.0, 0.1),
                status::ERROR,
                "a Fatal instance accepts nothing"
            );
        } else {
            let set_string = fmi3::api(&fmu).set_string;
            let instance = fmi3::Instance::try_new(
                fmi3::api(&fmu),
                "p",
                &fmu.token(),
                None,
                true,
                Arc::new(LogSink::default()),
            )
            .unwrap();
            // SAFETY: one valid string.
            assert_eq!(
                unsafe { set_string(instance.instance, &vr, 1, &label.as_ptr(), 1) },
                status::FATAL
            );
            check_log(&instance.log);
            assert_eq!(instance.do_step(0.0, 0.1).status, status::ERROR);
        }
    }
}
