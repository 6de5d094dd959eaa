//! Wall time of every default scenario (what `validate --all` runs, without recordings) on 1 worker
//! and on the available parallelism, to measure the work queue's speed-up. The goal:
//! `validate --all` under 30 s in release.
//!
//! `cargo run --release -p ridecheck-validate --example timing` (from the repository root).

use std::path::Path;
use std::time::Instant;

use ridecheck_validate::run::RunOptions;
use ridecheck_validate::scenario::list_dir;

fn main() {
    let files = list_dir(Path::new("validation/scenarios")).expect("run from the repository root");
    let all = RunOptions::default().workers;
    let mut workers = vec![1, all];
    workers.dedup();
    for w in workers {
        let options = RunOptions {
            workers: w,
            ..RunOptions::default()
        };
        let start = Instant::now();
        let reports = ridecheck_validate::run_scenarios(
            ridecheck_validate::load_all(&files, None).unwrap(),
            &options,
            &|_, _, _| {},
        )
        .expect("scenarios run");
        let wall_s = start.elapsed().as_secs_f64();
        let cpu_s: f64 = reports.iter().map(|r| r.wall_s()).sum();
        let failed: usize = reports.iter().map(|r| r.failed_count()).sum();
        println!(
            "{w} worker(s): {} scenarios, wall {wall_s:.2} s, summed case time {cpu_s:.2} s, speed-up {:.2}, {failed} failed checks",
            reports.len(),
            cpu_s / wall_s
        );
        let mut slowest: Vec<(f64, &str)> = reports.iter().map(|r| (r.wall_s(), r.scenario.name.as_str())).collect();
        slowest.sort_by(|a, b| b.0.total_cmp(&a.0));
        for (t, name) in slowest.iter().take(3) {
            println!("    {name}: {t:.2} s");
        }
    }
}
