//! The run budget's memory estimate against the memory the jobs take: one job of each kind (the
//! analytic model and the twin in open loop, the closed loop on the linear model and on the twin,
//! on the paper's 3-DOF machine and the 7-DOF machine with axle suspension, over ISO 8608 random
//! roads) run under a counting global allocator, whose peak of live heap bytes during the job is
//! held against `JobCost::peak_bytes` (`ridecheck_validate::run::budget`).
//!
//! A test binary of its own: the allocator counts every allocation of the process, so the jobs run
//! one after the other in the one test.

use std::alloc::{GlobalAlloc, Layout, System};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

use ridecheck_validate::run::RunOptions;
use ridecheck_validate::run::budget::{job_cost, run_job_and_drop};
use ridecheck_validate::run::plan::{JobKind, Model};
use ridecheck_validate::run::twin_config;

/// Largest relative distance of an estimate from the measured peak: the budget counts the samples
/// and heightfield a job holds, not the few hundred kB of the rapier world, the modes, the road's
/// synthesis spectrum and the allocator's rounding.
const ESTIMATE_TOLERANCE: f64 = 0.25;

/// The system allocator, counting the bytes live now and the most live since the last reset.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

fn grew(size: usize) {
    let live = LIVE.fetch_add(size, Ordering::Relaxed) + size;
    PEAK.fetch_max(live, Ordering::Relaxed);
}

// SAFETY: every call is forwarded to `System` unchanged; the counters only observe the sizes.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract is `System`'s.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            grew(layout.size());
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract is `System`'s.
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            grew(layout.size());
        }
        p
    }

    unsafe fn dealloc(&self, p: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract is `System`'s.
        unsafe { System.dealloc(p, layout) };
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
    }

    unsafe fn realloc(&self, p: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: the caller's contract is `System`'s.
        let q = unsafe { System.realloc(p, layout, new_size) };
        if !q.is_null() {
            LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
            grew(new_size);
        }
        q
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

fn scenario_file(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../validation/scenarios")
        .join(format!("{name}.toml"))
}

#[test]
fn the_memory_estimate_of_each_kind_of_job_is_within_a_quarter_of_its_measured_peak() {
    // (scenario file, jobs): open loops on random roads, then closed loops (law 0 is passive,
    // whose twin run keeps its heightfield; law 1 a controller, whose twin run drops it).
    let jobs: [(&str, &[JobKind]); 4] = [
        ("road-class-c", &[JobKind::Analytic, JobKind::Twin]),
        ("axle-road-class-c", &[JobKind::Analytic, JobKind::Twin]),
        (
            "control-road-c",
            &[
                JobKind::Control(1, Model::Analytic),
                JobKind::Control(0, Model::Twin),
                JobKind::Control(1, Model::Unilateral),
            ],
        ),
        (
            "axle-control-road-c",
            &[
                JobKind::Control(1, Model::Analytic),
                JobKind::Control(0, Model::Twin),
                JobKind::Control(1, Model::Unilateral),
            ],
        ),
    ];
    let options = RunOptions {
        workers: 1,
        ..RunOptions::default()
    };
    let mut failures = Vec::new();
    for (name, kinds) in jobs {
        let scenarios = ridecheck_validate::load_all(&[scenario_file(name)], None).expect("a shipped scenario loads");
        let scenario = &scenarios[0];
        let case = &scenario.cases[0];
        let config = twin_config(scenario, &options);
        for &kind in kinds {
            let estimate = job_cost(case, kind, &config).peak_bytes as f64;
            let before = LIVE.load(Ordering::Relaxed);
            PEAK.store(before, Ordering::Relaxed);
            run_job_and_drop(scenario, case, kind, &options).expect("the job runs");
            let measured = (PEAK.load(Ordering::Relaxed) - before) as f64;
            let off = estimate / measured - 1.0;
            println!(
                "{name} {kind:?}: estimated {:.2} MB, measured {:.2} MB ({:+.1} %)",
                estimate / 1e6,
                measured / 1e6,
                100.0 * off
            );
            if off.abs() > ESTIMATE_TOLERANCE {
                failures.push(format!("{name} {kind:?}: {:+.1} %", 100.0 * off));
            }
        }
    }
    assert!(failures.is_empty(), "estimates off by more than 25 %: {failures:?}");
}
