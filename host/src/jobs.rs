//! The one job runner of the library: `count` jobs, `workers` at a time on scoped threads,
//! started in index order, none started once the stop check says so. A parameter sweep's
//! cases ([`crate::sweep::run`]) and the co-simulation error study's runs ([`crate::study`])
//! run on it.

use std::sync::atomic::{AtomicUsize, Ordering};

/// What the runner does after a job.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum After {
    /// Go on with the next job.
    Continue,
    /// Start no further job (the running ones finish).
    StopStarting,
}

/// Runs `job(0)`, …, `job(count - 1)`, at most `workers` (at least one) at a time, each job
/// started in index order by the first free worker; returns when every started job has
/// finished. No job starts once `stop` returns true or a job returned
/// [`After::StopStarting`].
pub fn run_jobs(
    count: usize,
    workers: usize,
    stop: &(dyn Fn() -> bool + Sync),
    job: &(dyn Fn(usize) -> After + Sync),
) {
    let next = AtomicUsize::new(0);
    std::thread::scope(|scope| {
        for _ in 0..workers.max(1).min(count.max(1)) {
            scope.spawn(|| {
                loop {
                    if stop() {
                        break;
                    }
                    let index = next.fetch_add(1, Ordering::SeqCst);
                    if index >= count {
                        break;
                    }
                    if job(index) == After::StopStarting {
                        next.store(count, Ordering::SeqCst);
                    }
                }
            });
        }
    });
}

#[cfg(test)]
mod tests {
    use std::sync::Mutex;

    use super::{After, run_jobs};

    #[test]
    fn every_job_runs_once_and_none_starts_after_a_stop() {
        let ran = Mutex::new(Vec::new());
        run_jobs(10, 3, &|| false, &|i| {
            ran.lock().unwrap().push(i);
            After::Continue
        });
        let mut ran = ran.into_inner().unwrap();
        ran.sort_unstable();
        assert_eq!(ran, (0..10).collect::<Vec<_>>());

        // One worker: jobs in index order; job 2 asks to stop starting, so 3.. never run.
        let ran = Mutex::new(Vec::new());
        run_jobs(10, 1, &|| false, &|i| {
            ran.lock().unwrap().push(i);
            if i == 2 {
                After::StopStarting
            } else {
                After::Continue
            }
        });
        assert_eq!(ran.into_inner().unwrap(), [0, 1, 2]);

        // A stop check that is already true starts nothing.
        let ran = Mutex::new(Vec::new());
        run_jobs(4, 2, &|| true, &|i| {
            ran.lock().unwrap().push(i);
            After::Continue
        });
        assert!(ran.into_inner().unwrap().is_empty());
    }
}
