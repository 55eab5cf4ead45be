//! FMU state get/set and serialise/deserialise reproduce a trajectory bit for bit
//! (PantographLumped, FMI 2.0 and 3.0), also when restored into another instance.

use std::ffi::c_void;
use std::sync::Arc;

use integration_tests::{LogSink, fmi2, fmi3, load, status};

const MODEL: &str = "PantographLumped";
const STEPS: u32 = 400;
const SPLIT: u32 = 150;
const H: f64 = 5e-4;

/// Contact force at step `n`: a step plus a 7 Hz oscillation, so every mode moves.
fn force(n: u32) -> f64 {
    let t = f64::from(n) * H;
    169.0 + 40.0 * (2.0 * std::f64::consts::PI * 7.0 * t).sin() + if n > 50 { 30.0 } else { 0.0 }
}

/// Bit patterns of all outputs, so comparisons are exact.
type Sample = Vec<u64>;

/// An initialised FMI 3 instance; fields drop in order, so the instance is freed before the
/// library is unloaded.
struct Fmi3Run {
    instance: fmi3::Instance,
    force: u32,
    outputs: Vec<u32>,
    _fmu: integration_tests::LoadedFmu,
}

impl Fmi3Run {
    fn new() -> Self {
        let fmu = load(MODEL, 3);
        let instance = fmi3::Instance::try_new(
            fmi3::api(&fmu),
            "state",
            &fmu.token(),
            None,
            true,
            Arc::new(LogSink::default()),
        )
        .unwrap();
        instance.initialize(None);
        let outputs = [
            "head_position",
            "head_velocity",
            "m1_position",
            "m2_position",
        ]
        .map(|n| fmu.value_reference(n))
        .to_vec();
        Fmi3Run {
            instance,
            force: fmu.value_reference("contact_force"),
            outputs,
            _fmu: fmu,
        }
    }

    fn run(&self, from: u32, to: u32) -> Vec<Sample> {
        (from..to)
            .map(|n| {
                assert_eq!(self.instance.set_float64(self.force, force(n)), status::OK);
                assert_eq!(
                    self.instance.do_step(f64::from(n) * H, H).status,
                    status::OK
                );
                let (code, values) = self.instance.get_float64s(&self.outputs);
                assert_eq!(code, status::OK);
                values.iter().map(|v| v.to_bits()).collect()
            })
            .collect()
    }
}

#[test]
fn fmi3_get_set_and_serialized_state_reproduce_the_trajectory_bit_for_bit() {
    let run = Fmi3Run::new();
    let api = run.instance.api;
    let c = run.instance.instance;
    run.run(0, SPLIT);
    let mut saved: *mut c_void = std::ptr::null_mut();
    // SAFETY: live instance, valid out-pointer.
    assert_eq!(unsafe { (api.get_fmu_state)(c, &mut saved) }, status::OK);
    assert!(!saved.is_null());
    let reference = run.run(SPLIT, STEPS);

    // Rollback with SetFMUState.
    // SAFETY: a live state of this instance.
    assert_eq!(unsafe { (api.set_fmu_state)(c, saved) }, status::OK);
    assert_eq!(run.run(SPLIT, STEPS), reference, "get/set FMU state");

    // Serialise, deserialise, restore into a second, fresh instance.
    let mut size = 0usize;
    // SAFETY: as above; buffers sized by SerializedFMUStateSize.
    let bytes = unsafe {
        assert_eq!(
            (api.serialized_fmu_state_size)(c, saved, &mut size),
            status::OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            (api.serialize_fmu_state)(c, saved, bytes.as_mut_ptr(), size),
            status::OK
        );
        assert_eq!(
            (api.serialize_fmu_state)(c, saved, bytes.as_mut_ptr(), size - 1),
            status::ERROR,
            "short buffer"
        );
        bytes
    };
    let other = Fmi3Run::new();
    let mut restored: *mut c_void = std::ptr::null_mut();
    // SAFETY: bytes from SerializeFMUState; out-pointer valid.
    unsafe {
        let oc = other.instance.instance;
        assert_eq!(
            (api.deserialize_fmu_state)(oc, bytes.as_ptr(), bytes.len(), &mut restored),
            status::OK
        );
        assert_eq!((api.set_fmu_state)(oc, restored), status::OK);
        assert_eq!((api.free_fmu_state)(oc, &mut restored), status::OK);
        assert!(restored.is_null(), "FreeFMUState clears the handle");
    }
    assert_eq!(
        other.run(SPLIT, STEPS),
        reference,
        "serialised state in another instance"
    );

    // Overwriting an existing handle, and rejecting garbage.
    // SAFETY: live handle `saved`; deliberately malformed bytes.
    unsafe {
        assert_eq!(
            (api.get_fmu_state)(c, &mut saved),
            status::OK,
            "reuse of a handle"
        );
        let garbage = b"{\"not\": \"a state\"}";
        let mut bad: *mut c_void = std::ptr::null_mut();
        assert_eq!(
            (api.deserialize_fmu_state)(c, garbage.as_ptr(), garbage.len(), &mut bad),
            status::ERROR
        );
        assert!(bad.is_null());
        let record = run.instance.log.last().unwrap();
        assert!(record.message.contains("malformed"), "{record:?}");
        assert_eq!((api.free_fmu_state)(c, &mut saved), status::OK);
    }
}

#[test]
fn fmi2_get_set_and_serialized_state_reproduce_the_trajectory_bit_for_bit() {
    let fmu = load(MODEL, 2);
    let api = fmi2::api(&fmu);
    let new_instance = || {
        let instance =
            fmi2::Instance::try_new(api, "state2", &fmu.token(), Arc::new(LogSink::default()))
                .unwrap();
        instance.initialize(None);
        instance
    };
    let force_vr = fmu.value_reference("contact_force");
    let outputs = [
        "head_position",
        "head_velocity",
        "m1_position",
        "m2_position",
    ]
    .map(|n| fmu.value_reference(n));
    let run = |instance: &fmi2::Instance, from: u32, to: u32| -> Vec<Sample> {
        (from..to)
            .map(|n| {
                assert_eq!(instance.set_real(force_vr, force(n)), status::OK);
                assert_eq!(instance.do_step(f64::from(n) * H, H), status::OK);
                let (code, values) = instance.get_reals(&outputs);
                assert_eq!(code, status::OK);
                values.iter().map(|v| v.to_bits()).collect()
            })
            .collect()
    };
    let first = new_instance();
    run(&first, 0, SPLIT);
    let mut saved: *mut c_void = std::ptr::null_mut();
    // SAFETY: live component, valid out-pointer.
    assert_eq!(
        unsafe { (api.get_fmu_state)(first.component, &mut saved) },
        status::OK
    );
    let reference = run(&first, SPLIT, STEPS);
    // SAFETY: live state.
    assert_eq!(
        unsafe { (api.set_fmu_state)(first.component, saved) },
        status::OK
    );
    assert_eq!(run(&first, SPLIT, STEPS), reference, "get/set FMU state");
    let mut last_time = 0.0;
    // SAFETY: live component.
    assert_eq!(
        unsafe { (api.get_real_status)(first.component, 2, &mut last_time) },
        status::OK
    );
    assert!(
        (last_time - f64::from(STEPS) * H).abs() < 1e-12,
        "fmi2LastSuccessfulTime {last_time}"
    );

    let second = new_instance();
    let mut restored: *mut c_void = std::ptr::null_mut();
    // SAFETY: sized buffers, valid handles.
    unsafe {
        let mut size = 0usize;
        assert_eq!(
            (api.serialized_fmu_state_size)(first.component, saved, &mut size),
            status::OK
        );
        let mut bytes = vec![0 as std::ffi::c_char; size];
        assert_eq!(
            (api.serialize_fmu_state)(first.component, saved, bytes.as_mut_ptr(), size),
            status::OK
        );
        assert_eq!(
            (api.deserialize_fmu_state)(second.component, bytes.as_ptr(), size, &mut restored),
            status::OK
        );
        assert_eq!((api.set_fmu_state)(second.component, restored), status::OK);
        assert_eq!(
            (api.free_fmu_state)(second.component, &mut restored),
            status::OK
        );
        assert_eq!(
            (api.free_fmu_state)(first.component, &mut saved),
            status::OK
        );
    }
    assert_eq!(
        run(&second, SPLIT, STEPS),
        reference,
        "serialised state in another instance"
    );
}
