//! Wall time of every default scenario (the files of `validation/scenarios/`, as `validate --all`
//! runs them, loading included, without recordings or output files) on 1 worker and on the available parallelism:
//! the work queue's speed-up is the ratio of the two. One run each (the suite takes tens of
//! seconds), ignored by default: `cargo bench --bench suite -- --include-ignored`
//! (or `cargo bench -- --include-ignored` for every bench with it). The throughput column (`item/s`)
//! counts scenarios per second.

use std::fmt;
use std::path::Path;

use divan::Bencher;
use divan::counter::ItemsCount;
use ridecheck_validate::run::RunOptions;
use ridecheck_validate::scenario::list_dir;

fn main() {
    divan::main();
}

/// The worker threads of a run, named in the bench's id.
#[derive(Clone, Copy)]
struct Workers(usize);

impl fmt::Display for Workers {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = if self.0 == 1 { "" } else { "s" };
        write!(f, "{} worker{s}", self.0)
    }
}

/// 1 worker and the available parallelism (the default of `--jobs`).
fn workers() -> Vec<Workers> {
    let mut workers = vec![1, RunOptions::default().workers];
    workers.dedup();
    workers.into_iter().map(Workers).collect()
}

#[divan::bench(ignore, args = workers(), sample_count = 1, sample_size = 1)]
fn all_scenarios_no_record(bencher: Bencher, Workers(workers): Workers) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../validation/scenarios");
    let files = list_dir(&dir).expect("the scenario folder");
    let options = RunOptions {
        workers,
        ..RunOptions::default()
    };
    bencher.counter(ItemsCount::new(files.len())).bench_local(|| {
        let scenarios = ridecheck_validate::load_all(&files, None).expect("the scenarios load");
        ridecheck_validate::run_scenarios(scenarios, &options, &|_, _, _| {}).expect("scenarios run")
    });
}
