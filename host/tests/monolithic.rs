//! The monolithic reference run (catenary + lumped pantograph in-process, no FMI).

use contactline::monolithic;
use contactline::scenario::Scenario;
use contactline_engine::fmi::Value;

fn short_default(steps: usize) -> Scenario {
    let mut s = Scenario::builtin_default().unwrap();
    s.simulation.stop_time_s = steps as f64 * s.simulation.step_s;
    s
}

#[test]
fn starts_in_static_equilibrium_and_records_every_step() {
    let s = short_default(40);
    let outcome = monolithic::run(&s, &mut |_: usize, _: usize, _: f64| {}).unwrap();
    assert_eq!(outcome.failure, None);
    assert_eq!(outcome.completed_steps, 40);
    assert_eq!(outcome.series.len(), 41);
    let p = &outcome.pantographs[0];
    let force = &outcome.series.columns[p.contact_force];
    assert!(
        (force[0] - 169.0).abs() < 1e-6,
        "initial force {}",
        force[0]
    );
    let time = &outcome.series.columns[0];
    for (n, t) in time.iter().enumerate() {
        assert_eq!(*t, n as f64 * 5e-4);
    }
    let x = &outcome.series.columns[p.position];
    assert!((x[40] - 320.0 / 3.6 * 0.02).abs() < 1e-9, "x {}", x[40]);
    assert!(!outcome.supports.is_empty());
}

#[test]
fn parameters_without_an_in_process_equivalent_are_rejected() {
    // The catenary accepts the Catenary FMU's names (catenary::parameters), with its checks.
    let mut s = short_default(1);
    s.catenary
        .parameters
        .insert("wire_colour".into(), Value::Real(1.0));
    let err = monolithic::run(&s, &mut |_: usize, _: usize, _: f64| {}).unwrap_err();
    assert!(
        err.to_string()
            .contains("unknown catenary parameter 'wire_colour'"),
        "{err}"
    );
    let mut s = short_default(1);
    s.catenary
        .parameters
        .insert("contact_stiffness".into(), Value::Real(-5.0));
    let err = monolithic::run(&s, &mut |_: usize, _: usize, _: f64| {}).unwrap_err();
    assert!(
        err.to_string().contains("'contact_stiffness' = -5"),
        "{err}"
    );
    let mut s = short_default(1);
    s.catenary
        .parameters
        .insert("time_step".into(), Value::Real(1e-4));
    let err = monolithic::run(&s, &mut |_: usize, _: usize, _: f64| {}).unwrap_err();
    assert!(
        err.to_string().contains("time_step = 0.0001 s differs"),
        "{err}"
    );
    let mut s = short_default(1);
    s.pantographs[0]
        .parameters
        .insert("k9".into(), Value::Real(1.0));
    let err = monolithic::run(&s, &mut |_: usize, _: usize, _: f64| {}).unwrap_err();
    assert!(err.to_string().contains("leading parameter 'k9'"), "{err}");
}
