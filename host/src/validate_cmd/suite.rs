//! The suite: every variant of docs/validation.md as `nice -n 10` child processes of this
//! binary (`contactline validate … --result-json`, and `contactline run` for the run through
//! both FMUs), a few at a time; the calibration steps are queued when the run they start from is done.

use std::collections::{BTreeMap, VecDeque};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use contactline::report::json::StatsJson;
use contactline::stats::en50367::mean_force_band;

use super::options::SuiteOptions;
use super::report::{self, FmuResult, SuiteResults};
use super::run::{RunResult, Stats};
use contactline::reference::validation::{self, target_mean};

use super::table::error;

/// Baseline static uplift F0 (N), the default of a run: the reference pantograph's.
pub const BASELINE_F0: f64 = pantograph_lumped::PantographParameters::REFERENCE.static_force;
/// Fm tolerance the calibration iterates to (fraction; issue 4 allows 1 %).
const CALIBRATION_TOLERANCE: f64 = 0.001;
/// Calibration steps at most (each a full run).
const CALIBRATION_STEPS: usize = 2;
/// Speed of the calibrated model's second check (km/h).
pub const CHECK_SPEED_KMH: f64 = 250.0;

/// Which table a run belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Group {
    /// The baseline.
    Baseline,
    /// A calibration step or the calibrated model elsewhere.
    Calibration,
    /// An assumed parameter varied.
    Sensitivity,
    /// Mesh or time step varied.
    Numerics,
    /// Through both FMUs.
    Fmu,
}

/// One run of the suite.
#[derive(Debug, Clone)]
pub struct Job {
    /// Unique key (file names, follow-ups).
    pub key: String,
    /// Row label.
    pub label: String,
    /// Options of the monolithic run (empty for the FMU run).
    pub args: Vec<String>,
    /// Table.
    pub group: Group,
}

impl Job {
    fn run(key: &str, label: &str, args: &[&str], group: Group) -> Self {
        Self {
            key: key.into(),
            label: label.into(),
            args: args.iter().map(|a| a.to_string()).collect(),
            group,
        }
    }

    /// A setting of the reference model ([`validation::SourceSetting`]) as a job.
    fn source(setting: validation::SourceSetting, group: Group) -> Self {
        Self::run(setting.key, setting.label, setting.args, group)
    }

    /// The options as they would be typed (`–` for none).
    pub fn option_text(&self) -> String {
        if self.args.is_empty() {
            "–".into()
        } else {
            format!("`{}`", self.args.join(" "))
        }
    }
}

/// The fixed jobs, in start order (long runs first so the tail is short; the calibration
/// steps are put at the front when they can start).
fn fixed_jobs(with_fmu: bool) -> Vec<Job> {
    use Group::*;
    let mut jobs = vec![Job::run("baseline", "baseline", &[], Baseline)];
    if with_fmu {
        jobs.push(Job {
            key: "fmu".into(),
            label: "through both FMUs (`contactline run`, default scenario)".into(),
            args: vec![],
            group: Fmu,
        });
    }
    jobs.extend([
        Job::run(
            "dt-0.25ms",
            "time step 0.25 ms (default 0.5 ms)",
            &["--step", "0.00025"],
            Numerics,
        ),
        Job::run(
            "newton-1e-5",
            "Newton relative tolerance 1e-5 (default 1e-3)",
            &["--newton-relative-tolerance", "1e-5"],
            Numerics,
        ),
        Job::run(
            "beta-0-newton-1e-5",
            "Rayleigh β = 0 with Newton relative tolerance 1e-5 (is the β = 0 row converged?)",
            &["--beta", "0", "--newton-relative-tolerance", "1e-5"],
            Numerics,
        ),
        Job::source(validation::SOURCE_CONTACT_MESH, Numerics),
        Job::run(
            "mesh-messenger-1.0",
            "messenger elements 1.0 m (default 0.5 m)",
            &["--messenger-element", "1.0"],
            Numerics,
        ),
        Job::source(validation::SOURCE_CONTACT_STIFFNESS, Sensitivity),
        Job::run(
            "beta-0",
            "Rayleigh β = 0 (α only)",
            &["--beta", "0"],
            Sensitivity,
        ),
        Job::run(
            "c3-30",
            "head damping c3 = 30 N s/m",
            &["--c3", "30"],
            Sensitivity,
        ),
        Job::run(
            "c1-50",
            "frame damping c1 = 50 N s/m",
            &["--c1", "50"],
            Sensitivity,
        ),
        Job::run(
            "c1-200",
            "frame damping c1 = 200 N s/m",
            &["--c1", "200"],
            Sensitivity,
        ),
        Job::run(
            "f0-plus-10",
            "static force F0 = 179 N (+10 N)",
            &["--static-force", "179"],
            Sensitivity,
        ),
        Job::run(
            "f0-minus-10",
            "static force F0 = 159 N (−10 N)",
            &["--static-force", "159"],
            Sensitivity,
        ),
        Job::run(
            "arm-1.0",
            "steady arm 1.0 m (320 N/m; default 1.5 m, 213 N/m)",
            &["--steady-arm-length", "1.0"],
            Sensitivity,
        ),
        Job::run(
            "arm-2.0",
            "steady arm 2.0 m (160 N/m)",
            &["--steady-arm-length", "2.0"],
            Sensitivity,
        ),
    ]);
    jobs
}

/// Position of `key` in the fixed queue (the order of the tables' rows).
pub fn queue_position(key: &str) -> usize {
    fixed_jobs(true)
        .iter()
        .position(|j| j.key == key)
        .unwrap_or(usize::MAX)
}

/// A finished job's result.
#[derive(Debug, Clone)]
pub enum Outcome {
    /// A monolithic run.
    Run(RunResult),
    /// The run through both FMUs.
    Fmu(FmuResult),
    /// The child failed: its message.
    Failed(String),
}

struct Running {
    job: Job,
    child: Child,
    started: Instant,
}

/// Workspace root: the FMU scenario's paths are relative to it.
fn workspace_root() -> PathBuf {
    let manifest = std::env::var_os("CARGO_MANIFEST_DIR")
        .map_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")), PathBuf::from);
    manifest
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

fn spawn(job: &Job, work: &Path, o: &SuiteOptions) -> Result<Child> {
    let log = std::fs::File::create(work.join(format!("{}.log", job.key)))?;
    let mut command = Command::new("nice");
    command
        .arg("-n")
        .arg("10")
        .arg(std::env::current_exe().context("the path of this binary")?);
    if job.group == Group::Fmu {
        command
            .args(["run", "--quiet", "--out"])
            .arg(work.join("fmu"))
            .current_dir(workspace_root());
    } else {
        command
            .arg("validate")
            .args(&o.base_args)
            .args(&job.args)
            .arg("--result-json")
            .arg(work.join(format!("{}.json", job.key)));
    }
    command
        .stdin(Stdio::null())
        .stdout(log.try_clone()?)
        .stderr(log);
    command
        .spawn()
        .with_context(|| format!("starting {command:?}"))
}

fn read_fmu_result(work: &Path) -> Result<FmuResult> {
    let json = StatsJson::read(&work.join("fmu").join("stats.json"))?;
    let p = json
        .pantographs
        .first()
        .context("stats.json has no pantograph")?;
    Ok(FmuResult {
        stats: Stats {
            mean: p.mean_n,
            std: p.std_n,
            std_0_2: p.std_0_2_n,
            std_0_5: p.std_0_5_n,
            std_5_20: p.std_5_20_n,
            max: p.max_n,
            min: p.min_n,
            loss_of_contact: p.loss_of_contact_pct / 100.0,
        },
        simulated_s: json.simulated_time_s,
        wall_s: json.wall_time_s,
        master: json.master,
        step_s: json.step_s,
    })
}

fn collect_failure(job: &Job, status: std::process::ExitStatus, work: &Path) -> Outcome {
    let log = std::fs::read_to_string(work.join(format!("{}.log", job.key))).unwrap_or_default();
    let mut tail: Vec<&str> = log.lines().rev().take(3).collect();
    tail.reverse();
    Outcome::Failed(format!("{status}: {}", tail.join(" / ")))
}

fn collect(job: &Job, work: &Path) -> Outcome {
    let parsed = if job.group == Group::Fmu {
        read_fmu_result(work).map(Outcome::Fmu)
    } else {
        let path = result_path(job, work);
        std::fs::read_to_string(&path)
            .with_context(|| format!("reading {}", path.display()))
            .and_then(|t| Ok(serde_json::from_str::<RunResult>(&t)?))
            .map(Outcome::Run)
    };
    parsed.unwrap_or_else(|e| Outcome::Failed(format!("{e:#}")))
}

/// Static force option of a job (the baseline's if it has none).
pub fn static_force_of(job: &Job) -> f64 {
    job.args
        .iter()
        .position(|a| a == "--static-force")
        .and_then(|i| job.args.get(i + 1)?.parse().ok())
        .unwrap_or(BASELINE_F0)
}

/// The calibration chain: (F0, Fm) of the baseline and every calibration step so far.
fn calibration_points(results: &SuiteResults) -> Vec<(f64, f64)> {
    let mut keys = vec!["baseline".to_string()];
    keys.extend((1..=CALIBRATION_STEPS).map(|k| format!("calibration-{k}")));
    keys.iter()
        .filter_map(|k| {
            let (job, outcome) = results.get(k)?;
            match outcome {
                Outcome::Run(r) => Some((static_force_of(job), r.butterworth.mean)),
                _ => None,
            }
        })
        .collect()
}

/// What to queue when `key` has finished: the next calibration step (secant on F0 → Fm,
/// the first from the slope 1 of an unstrained roof spring) or the calibrated model at
/// 250 km/h.
fn follow_up(key: &str, results: &SuiteResults) -> Option<Job> {
    if key != "baseline" && !key.starts_with("calibration-") {
        return None;
    }
    if !matches!(results.get(key), Some((_, Outcome::Run(_)))) {
        return None;
    }
    let points = calibration_points(results);
    let &(f0, fm) = points.last()?;
    let step = points.len(); // the next calibration step's number
    if key == "baseline"
        || (error(fm, target_mean()).abs() > CALIBRATION_TOLERANCE && step <= CALIBRATION_STEPS)
    {
        let slope = if points.len() >= 2 {
            let (f0_prev, fm_prev) = points[points.len() - 2];
            (fm - fm_prev) / (f0 - f0_prev)
        } else {
            1.0
        };
        let next = f0 + (target_mean() - fm) / slope;
        let value = format!("{next:.2}");
        return Some(Job {
            key: format!("calibration-{step}"),
            label: format!("calibration step {step}"),
            args: vec!["--static-force".into(), value],
            group: Group::Calibration,
        });
    }
    // Calibrated: the same roof-spring share F0 − Fm on the EN 50367 upper curve at 250 km/h.
    let (_, upper) = mean_force_band(CHECK_SPEED_KMH)?;
    let f0_check = upper + (f0 - fm);
    Some(Job {
        key: "calibrated-250".into(),
        label: format!("calibrated model at {CHECK_SPEED_KMH} km/h"),
        args: vec![
            "--speed".into(),
            format!("{CHECK_SPEED_KMH}"),
            "--static-force".into(),
            format!("{f0_check:.2}"),
        ],
        group: Group::Calibration,
    })
}

/// Where a job's result lands.
fn result_path(job: &Job, work: &Path) -> PathBuf {
    if job.group == Group::Fmu {
        work.join("fmu").join("stats.json")
    } else {
        work.join(format!("{}.json", job.key))
    }
}

/// Collects a finished (or reused: `status` None) job, logs it and queues its follow-up.
/// Returns the failure message if it failed.
fn finish(
    job: Job,
    status: Option<(std::process::ExitStatus, f64)>,
    work: &Path,
    results: &mut SuiteResults,
    queue: &mut VecDeque<Job>,
    follow: bool,
    start: Instant,
) -> Option<String> {
    let outcome = match status {
        Some((status, _)) if !status.success() => collect_failure(&job, status, work),
        _ => collect(&job, work),
    };
    let wall = status.map_or(String::from("reused"), |(_, w)| format!("{w:.0} s"));
    let failure = match &outcome {
        Outcome::Failed(message) => {
            log(start, &format!("FAILED {} ({wall}): {message}", job.key));
            Some(message.clone())
        }
        Outcome::Run(RunResult {
            butterworth: stats, ..
        })
        | Outcome::Fmu(FmuResult { stats, .. }) => {
            log(
                start,
                &format!(
                    "done {} ({wall}): Fm {:.2} N, σ {:.2} N",
                    job.key, stats.mean, stats.std
                ),
            );
            None
        }
    };
    let key = job.key.clone();
    results.insert(key.clone(), (job, outcome));
    if follow && let Some(next) = follow_up(&key, results) {
        queue.push_front(next);
    }
    failure
}

fn log(start: Instant, message: &str) {
    let s = start.elapsed().as_secs();
    eprintln!(
        "[{:02}:{:02}:{:02}] {message}",
        s / 3600,
        s / 60 % 60,
        s % 60
    );
}

/// Runs the suite and writes the generated block of `o.out`.
///
/// # Errors
/// Missing FMUs, a child that cannot start, the output file; a failed run is
/// reported in the file and makes the suite fail after writing it.
pub fn run(o: &SuiteOptions) -> Result<()> {
    let start = Instant::now();
    // The file the results are spliced into: checked before the suite's hour of runs.
    contactline::output_file::check_output_file(Path::new(&o.out), &[])
        .map_err(anyhow::Error::msg)?;
    if o.with_fmu {
        for model in ["Catenary", "PantographLumped"] {
            let fmu = workspace_root().join(format!("target/fmu/fmi3/{model}.fmu"));
            anyhow::ensure!(
                fmu.is_file(),
                "{} not found: run `cargo xtask fmus` (or `cargo xtask validate`), or pass --skip-fmu",
                fmu.display()
            );
        }
    }
    let work = match &o.work {
        Some(dir) => {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {dir}"))?;
            PathBuf::from(dir)
        }
        None => tempfile::Builder::new()
            .prefix("contactline-validate-")
            .tempdir()?
            .keep(),
    };
    log(
        start,
        &format!("suite: logs and results in {}", work.display()),
    );
    let mut queue: VecDeque<Job> = fixed_jobs(o.with_fmu).into();
    if let Some(limit) = o.limit {
        queue.truncate(limit);
    }
    let mut results: SuiteResults = BTreeMap::new();
    let mut running: Vec<Running> = Vec::new();
    let mut statics = None;
    let mut failed = 0;
    let mut reused = 0;
    loop {
        while running.len() < o.jobs {
            let Some(job) = queue.pop_front() else { break };
            if o.reuse && result_path(&job, &work).is_file() {
                log(start, &format!("reuse {} from {}", job.key, work.display()));
                reused += 1;
                let follow = o.limit.is_none();
                if finish(job, None, &work, &mut results, &mut queue, follow, start).is_some() {
                    failed += 1;
                }
                continue;
            }
            log(start, &format!("start {} {}", job.key, job.args.join(" ")));
            let child = spawn(&job, &work, o)?;
            running.push(Running {
                job,
                child,
                started: Instant::now(),
            });
        }
        if statics.is_none() {
            // In this process while the first runs go: a few seconds of static solves.
            statics = Some(report::statics_rows());
        }
        if running.is_empty() {
            break;
        }
        std::thread::sleep(Duration::from_millis(500));
        let mut k = 0;
        while k < running.len() {
            let Some(status) = running[k].child.try_wait()? else {
                k += 1;
                continue;
            };
            let done = running.swap_remove(k);
            let wall = done.started.elapsed().as_secs_f64();
            let follow = o.limit.is_none();
            let status = Some((status, wall));
            if finish(
                done.job,
                status,
                &work,
                &mut results,
                &mut queue,
                follow,
                start,
            )
            .is_some()
            {
                failed += 1;
            }
        }
    }
    let suite_wall = start.elapsed().as_secs_f64();
    let wall_file = work.join("suite_wall_s");
    let timing = report::Timing {
        wall_s: suite_wall,
        reused,
        earlier_wall_s: std::fs::read_to_string(&wall_file)
            .ok()
            .and_then(|t| t.trim().parse().ok()),
    };
    if reused == 0 {
        std::fs::write(&wall_file, format!("{suite_wall}"))?;
    }
    let statics = statics.unwrap_or_else(|| Err("not run".into()));
    let text = report::generate(&results, statics, &timing, o);
    report::splice_into(Path::new(&o.out), &text)?;
    log(
        start,
        &format!("wrote the generated block of {} ({suite_wall:.0} s)", o.out),
    );
    if failed > 0 {
        bail!(
            "{failed} run(s) failed; see {} and {}",
            o.out,
            work.display()
        );
    }
    Ok(())
}
