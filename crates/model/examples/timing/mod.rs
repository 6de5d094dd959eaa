//! The timing of the model's examples, once (a folder without `main.rs`: not an example itself).

use std::hint::black_box;
use std::time::Instant;

/// (median, fastest) of `runs` timed runs of `f` after one untimed run (which faults in memory), ms.
/// The fastest run is the one least disturbed by other processes on a shared machine.
pub fn median_ms<T>(runs: usize, mut f: impl FnMut() -> T) -> (f64, f64) {
    black_box(f());
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            black_box(f());
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    times.sort_by(f64::total_cmp);
    (times[runs / 2], times[0])
}
