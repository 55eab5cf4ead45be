use super::*;
use crate::model::{ModelError, StepOutcome};
use crate::variable::{DefaultExperiment, Unit};

/// y = u directly (feedthrough), z without: checks how dependencies are written.
struct Feedthrough;

const U: u32 = 7;
const Y: u32 = 8;
const Z: u32 = 9;

impl Model for Feedthrough {
    const MODEL_IDENTIFIER: &'static str = "Feedthrough";
    const DESCRIPTION: &'static str = "a <test> & \"model\"";
    const VARIABLES: &'static [Variable] = &[
        Variable::float64(Y, "y", "follows u")
            .output()
            .depends_on(&[U]),
        Variable::float64(U, "u", "input")
            .input()
            .start_f64(1e-7)
            .unit("N"),
        Variable::float64(Z, "z", "state").output().start_f64(0.0),
    ];
    const UNITS: &'static [Unit] = &[Unit::si("N", 1, 1, -2)];
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
        start_time: 0.0,
        stop_time: 1.0,
        step_size: 1e-3,
    };
    type State = ();

    fn instantiate(_resources: Option<&std::path::Path>) -> Result<Self, ModelError> {
        Ok(Feedthrough)
    }
    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64) -> Result<StepOutcome, ModelError> {
        Ok(StepOutcome::Completed)
    }
    fn save_state(&self) {}
    fn restore_state(&mut self, _state: &()) -> Result<(), ModelError> {
        Ok(())
    }
}

#[test]
fn fmi2_dependencies_are_one_based_indices_and_fmi3_value_references() {
    let fmi2 = fmi2_xml::<Feedthrough>();
    // time is index 1, y 2, u 3, z 4.
    assert!(
        fmi2.contains("<Unknown index=\"2\" dependencies=\"3\"/>"),
        "{fmi2}"
    );
    assert!(
        fmi2.contains("<Unknown index=\"4\" dependencies=\"\"/>"),
        "{fmi2}"
    );
    assert!(
        fmi2.contains("<InitialUnknowns>\n      <Unknown index=\"2\"/>"),
        "{fmi2}"
    );
    let fmi3 = fmi3_xml::<Feedthrough>();
    assert!(
        fmi3.contains("<Output valueReference=\"8\" dependencies=\"7\"/>"),
        "{fmi3}"
    );
    assert!(
        fmi3.contains("<Output valueReference=\"9\" dependencies=\"\"/>"),
        "{fmi3}"
    );
    assert!(
        fmi3.contains("<InitialUnknown valueReference=\"8\"/>"),
        "{fmi3}"
    );
    for xml in [&fmi2, &fmi3] {
        assert!(xml.contains("description=\"a &lt;test&gt; &amp; &quot;model&quot;\""));
        assert!(xml.contains(&token(
            Feedthrough::MODEL_IDENTIFIER,
            Feedthrough::VARIABLES
        )));
    }
}

#[test]
fn floats_are_written_so_that_they_read_back_exactly() {
    for value in [
        0.0,
        1e-7,
        0.1,
        169.0,
        320.0 / 3.6,
        1e-300,
        6.02e23,
        -2.5e-5,
        f64::MAX,
    ] {
        let text = format_f64(value);
        assert_eq!(text.parse::<f64>().unwrap(), value, "{text}");
        assert!(!text.contains("inf") && !text.contains("NaN"));
    }
    assert_eq!(format_f64(169.0), "169");
    assert_eq!(format_f64(1e-7), "1e-7");
}

#[test]
fn snprintf_contract_of_the_exported_description() {
    let full = fmi3_xml::<Feedthrough>();
    // SAFETY: NULL with size 0 asks for the length; the buffer below is writable.
    let length = unsafe { write_c::<Feedthrough>(3, std::ptr::null_mut(), 0) };
    assert_eq!(length, full.len());
    let mut small = [0x55u8; 16];
    // SAFETY: 16 writable bytes.
    let length = unsafe { write_c::<Feedthrough>(3, small.as_mut_ptr().cast(), small.len()) };
    assert_eq!(length, full.len());
    assert_eq!(&small[..15], &full.as_bytes()[..15]);
    assert_eq!(small[15], 0, "always NUL-terminated");
    // SAFETY: as above.
    assert_eq!(
        unsafe { write_c::<Feedthrough>(4, small.as_mut_ptr().cast(), small.len()) },
        0
    );
}
