//! Bounds of one `do_step` of the Catenary FMU: a communication step needing more internal
//! steps than the documented limit, a step that would take a pantograph off the line, a
//! non-finite step and an internal time step outside the supported range are errors naming
//! the limit, at once and with the state unchanged.

use catenary_fmu::{CatenaryFmu, MAX_INTERNAL_STEPS_PER_DO_STEP, vr};
use fmi_export::{Model, ModelError};
use std::time::{Duration, Instant};

const P1: u32 = vr::PANTOGRAPH;

/// The 60 m oracle wire (supports at 0 and 60 m), one pantograph at `offset`.
fn wire_fmu(speed: f64, offset: f64) -> CatenaryFmu {
    let mut fmu = CatenaryFmu::instantiate(None).unwrap();
    fmu.set_string(vr::LINE, "single-wire").unwrap();
    fmu.set_f64(vr::SPEED, speed).unwrap();
    fmu.set_f64(P1 + vr::OFFSET, offset).unwrap();
    fmu.set_f64(P1 + vr::STATIC_FORCE, 120.0).unwrap();
    fmu
}

fn initialised(mut fmu: CatenaryFmu) -> CatenaryFmu {
    fmu.enter_initialization(0.0).unwrap();
    fmu.exit_initialization().unwrap();
    fmu
}

fn message(e: ModelError) -> String {
    match e {
        ModelError::InvalidValue { name, reason } => format!("{name}: {reason}"),
        other => panic!("expected InvalidValue (fmiError), got {other:?}"),
    }
}

/// Runs `f` on its own thread and fails if it takes longer than `limit` (the defect was a
/// `do_step` that ran for hours and could not be interrupted).
fn within<T: Send + 'static>(limit: Duration, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (send, receive) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = send.send(f());
    });
    receive
        .recv_timeout(limit)
        .unwrap_or_else(|_| panic!("did not return within {limit:?}"))
}

#[test]
fn a_step_beyond_the_internal_step_limit_is_refused_at_once() {
    let (e, x, started) = within(Duration::from_secs(60), || {
        let mut fmu = initialised(wire_fmu(50.0, 10.0));
        let started = Instant::now();
        let e = fmu.do_step(0.0, 1e6).unwrap_err();
        let took = started.elapsed();
        // The state is unchanged: a normal step still runs from t = 0.
        fmu.do_step(0.0, 5e-4).unwrap();
        (message(e), fmu.get_f64(P1 + vr::X).unwrap(), took)
    });
    assert!(started < Duration::from_secs(1), "{started:?}");
    let limit = MAX_INTERNAL_STEPS_PER_DO_STEP.to_string();
    for needle in [
        "communication step",
        "1000000 s",
        "2000000000 internal steps",
        &limit,
    ] {
        assert!(e.contains(needle), "`{e}` lacks `{needle}`");
    }
    assert!((x - (10.0 + 50.0 * 5e-4)).abs() < 1e-9, "x = {x}");
}

#[test]
fn a_step_of_exactly_the_internal_step_limit_runs() {
    // 1 m/s, so that the pantograph stays on the 60 m wire for the whole step.
    let mut fmu = initialised(wire_fmu(1.0, 10.0));
    let step = MAX_INTERNAL_STEPS_PER_DO_STEP as f64 * 5e-4;
    fmu.do_step(0.0, step).unwrap();
    assert!((fmu.get_f64(P1 + vr::X).unwrap() - (10.0 + step)).abs() < 1e-6);
}

#[test]
fn non_finite_or_negative_steps_are_refused() {
    let mut fmu = initialised(wire_fmu(50.0, 10.0));
    for step in [f64::NAN, f64::INFINITY, -5e-4, 0.0] {
        let e = message(fmu.do_step(0.0, step).unwrap_err());
        assert!(e.starts_with("communication step"), "{step}: {e}");
    }
    assert_eq!(fmu.get_f64(P1 + vr::X).unwrap(), 10.0);
}

/// A pantograph driven past the last support used to get a contact force of 0 and OK.
#[test]
fn leaving_the_line_is_an_error_with_the_position_and_the_extent() {
    // 55 m at 50 m/s: the last support (60 m) is passed after 0.1 s.
    let mut fmu = initialised(wire_fmu(50.0, 55.0));
    let mut t = 0.0;
    let error = loop {
        match fmu.do_step(t, 1e-2) {
            Ok(_) => t += 1e-2,
            Err(e) => break message(e),
        }
        assert!(
            t < 0.2,
            "still OK at t = {t} s, x = {}",
            fmu.get_f64(P1 + vr::X).unwrap()
        );
    };
    // Steps up to and including x = 60 m are fine (the host's scenario may end there).
    assert!((t - 0.1).abs() < 1e-9, "failed at t = {t}");
    for needle in [
        "pantograph[1]",
        "t = 0.110000 s",
        "x = 60.500 m",
        "0 m to 60 m",
    ] {
        assert!(error.contains(needle), "`{error}` lacks `{needle}`");
    }
    // The failed step changed nothing, and at the support the contact point is on the wire
    // (its height there is the pinned end's, 0 m).
    assert!((fmu.get_f64(P1 + vr::X).unwrap() - 60.0).abs() < 1e-9);
    assert!(fmu.get_f64(P1 + vr::WIRE_HEIGHT).unwrap().abs() < 1e-9);
}

/// The internal time step is bounded above: a 0.05 s step once ended in "iteration matrix is
/// not positive definite" in the middle of a run.
#[test]
fn a_time_step_above_the_supported_range_is_refused_at_set_up() {
    let mut fmu = wire_fmu(50.0, 10.0);
    fmu.set_f64(vr::TIME_STEP, 0.05).unwrap();
    fmu.enter_initialization(0.0).unwrap();
    let e = message(fmu.exit_initialization().unwrap_err());
    assert!(e.starts_with("time_step:"), "{e}");
    assert!(e.contains("0.05") && e.contains("at most"), "{e}");
}
