//! The memory `line::estimate_size` predicts against the peak resident memory of a real run
//! (static analysis with form-finding, then dynamics with one pantograph). Alone in its test
//! binary so the process peak is this run's.

use catenary::line::{estimate_size, parse_line};
use catenary::simulation::{CatenarySimulation, HeadInput, PantographPlacement, SimulationConfig};

/// Peak resident memory of this process (bytes), `VmHWM` of /proc/self/status.
fn peak_bytes() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    Some(line.split_whitespace().nth(1)?.parse::<f64>().ok()? * 1024.0)
}

/// Tolerance of the estimate against the measured peak, stated in
/// `catenary::line::BYTES_PER_UNKNOWN`.
const TOLERANCE: f64 = 0.25;

#[test]
fn size_estimate_matches_measured_memory() {
    let Some(before) = peak_bytes() else {
        eprintln!("no /proc/self/status: nothing to measure on this system");
        return;
    };
    let text = include_str!("../../../examples/lines/en50318.toml")
        .replace("count = 10", "count = 20")
        .replace("last_support = 10", "last_support = 20");
    let line = parse_line(&text, "EN 50318 line data, 20 spans").unwrap();
    let estimate = estimate_size(&line);
    let config = SimulationConfig::new(
        line,
        320.0 / 3.6,
        vec![PantographPlacement {
            x0: 0.0,
            static_force: 169.0,
        }],
    );
    let mut sim = CatenarySimulation::try_new(&config).unwrap();
    assert_eq!(sim.dof_count() as u64, estimate.unknowns);
    let head = HeadInput::default();
    for _ in 0..40 {
        sim.step_extrapolated(&[head]).unwrap();
    }
    let peak = peak_bytes().unwrap();
    let ratio = estimate.bytes as f64 / peak;
    eprintln!(
        "20 spans, {} unknowns: estimated {:.1} MiB, measured peak {:.1} MiB (test process before the run {:.1} MiB), ratio {ratio:.3}",
        estimate.unknowns,
        estimate.bytes as f64 / 1048576.0,
        peak / 1048576.0,
        before / 1048576.0
    );
    assert!(
        (ratio - 1.0).abs() < TOLERANCE,
        "estimate {} B vs measured peak {peak} B",
        estimate.bytes
    );
}
