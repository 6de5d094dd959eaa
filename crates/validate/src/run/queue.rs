//! The work queue: every job of the plan on a few threads, each case put together by the worker
//! that finishes its last job.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use crate::run::case::{CaseOutputs, assemble, run_job};
use crate::run::plan::{Job, JobKind, schedule};
use crate::run::preflight::check_plan;
use crate::run::{CaseResult, Progress, RunError, RunOptions};
use crate::scenario::Scenario;

/// A case while its jobs run.
#[derive(Default)]
struct Slot {
    /// Jobs of the case not finished yet.
    remaining: AtomicUsize,
    /// Their outputs so far.
    outputs: Mutex<CaseOutputs>,
    /// The case once put together.
    result: Mutex<Option<CaseResult>>,
}

/// Where an error came from, to report the first in scenario, case and job order whatever the
/// scheduling (`None`: putting the case together, which follows all its jobs).
type ErrorAt = (usize, usize, Option<JobKind>);

/// Checks the plan first ([`check_plan`]: every case, then the budget), then runs every job of every
/// scenario ([`schedule`]: longest first) on `options.workers` threads.
/// Results come back in scenario and case order whatever the scheduling, so reports are
/// deterministic. The first error (in scenario, case and job order) stops the handing out of jobs
/// and is returned.
pub fn run_all(
    scenarios: &[Scenario],
    options: &RunOptions,
    progress: Progress,
) -> Result<Vec<Vec<CaseResult>>, RunError> {
    check_plan(scenarios, options)?;
    let jobs = schedule(scenarios, options);
    let slots: Vec<Vec<Slot>> = scenarios
        .iter()
        .map(|s| (0..s.cases.len()).map(|_| Slot::default()).collect())
        .collect();
    for j in &jobs {
        slots[j.scenario][j.case].remaining.fetch_add(1, Ordering::SeqCst);
    }
    let total = jobs.len();
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let errors: Mutex<Vec<(ErrorAt, RunError)>> = Mutex::new(Vec::new());
    let workers = options.workers.clamp(1, total.max(1));
    // Boxed: a RunError names file, key and reason, too large to move through every Result.
    let work = |job: &Job| -> Result<(), Box<(ErrorAt, RunError)>> {
        let (scenario, case) = (&scenarios[job.scenario], &scenarios[job.scenario].cases[job.case]);
        let start = Instant::now();
        let output = run_job(scenario, case, job.kind, options)
            .map_err(|e| Box::new(((job.scenario, job.case, Some(job.kind)), e)))?;
        let slot = &slots[job.scenario][job.case];
        slot.outputs.lock().expect("no worker panics holding the lock").put(
            job.kind,
            output,
            start.elapsed().as_secs_f64(),
        );
        if slot.remaining.fetch_sub(1, Ordering::SeqCst) == 1 {
            let outputs = std::mem::take(&mut *slot.outputs.lock().expect("no worker panics holding the lock"));
            let result = assemble(scenario, case, outputs, options)
                .map_err(|e| Box::new(((job.scenario, job.case, None), e)))?;
            *slot.result.lock().expect("no worker panics holding the lock") = Some(result);
        }
        Ok(())
    };
    std::thread::scope(|scope| {
        for _ in 0..workers {
            scope.spawn(|| {
                loop {
                    let k = next.fetch_add(1, Ordering::SeqCst);
                    if k >= total {
                        break;
                    }
                    let job = &jobs[k];
                    let failed =
                        work(job).map_err(|e| errors.lock().expect("no worker panics holding the lock").push(*e));
                    let n = done.fetch_add(1, Ordering::SeqCst) + 1;
                    progress(
                        n,
                        total,
                        &format!("{}: {}", scenarios[job.scenario].name, job.kind.name()),
                    );
                    if failed.is_err() {
                        // Stop handing out work; the error is reported below.
                        next.store(total, Ordering::SeqCst);
                    }
                }
            });
        }
    });
    let errors = errors.into_inner().expect("workers finished");
    if let Some((_, e)) = errors.into_iter().min_by_key(|(at, _)| *at) {
        return Err(e);
    }
    Ok(slots
        .into_iter()
        .map(|cases| {
            cases
                .into_iter()
                .map(|slot| {
                    slot.result
                        .into_inner()
                        .expect("workers finished")
                        .expect("every case was put together")
                })
                .collect()
        })
        .collect())
}
