//! Benchmark of the 7-DOF twin (an example rather than a `cargo bench` target, as `steps.rs`):
//! steps per second of `Twin::step` on the axle-suspension machine file over the paper's
//! 0.2 m bump, and the wall time of a whole 10 s `simulate` run (every step sampled), at
//! the default step, on one core.
//!
//! `cargo run --release -p ridecheck-twin --example suspension_steps [substeps] [duration_s]`
//! (default: the default configuration's substeps, a 10 s run).

use std::path::Path;
use std::time::Instant;

use ridecheck_machine::{InitialState, Machine, TerrainSpec, Track};
use ridecheck_twin::world::Twin;
use ridecheck_twin::{TwinConfig, simulate};

/// Length of the benchmarked run, s (default).
const DURATION_S: f64 = 10.0;
/// Repetitions; the best is reported (least disturbed by other processes).
const REPEATS: usize = 3;

fn main() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../validation/machines/mmt45-axle-suspension.toml");
    let machine = Machine::load(&file).expect("the machine file loads");
    let terrain = TerrainSpec::paper_bump(0.2, Track::Right)
        .resolve(&machine)
        .expect("the machine moves");
    let mut config = TwinConfig::default();
    if let Some(arg) = std::env::args().nth(1) {
        config.substeps = arg.parse().expect("substeps: a positive integer");
    }
    let duration_s: f64 = std::env::args()
        .nth(2)
        .map_or(DURATION_S, |arg| arg.parse().expect("duration_s: a number > 0"));
    let initial = InitialState::PAPER_FIG2;
    let mut best_steps_per_s = 0.0f64;
    let mut best_run_s = f64::INFINITY;
    let mut steps = 0;
    for _ in 0..REPEATS {
        let mut twin = Twin::new(&machine, &terrain, initial, duration_s, &config).expect("valid run");
        steps = twin.n_steps();
        let start = Instant::now();
        for _ in 0..steps {
            twin.step();
        }
        let elapsed = start.elapsed().as_secs_f64();
        best_steps_per_s = best_steps_per_s.max(steps as f64 / elapsed);
        let start = Instant::now();
        let run = simulate(&machine, &terrain, initial, duration_s, &config).expect("valid run");
        best_run_s = best_run_s.min(start.elapsed().as_secs_f64());
        assert_eq!(run.trace.len(), steps + 1);
    }
    println!(
        "7-DOF twin, dt = {} s, {} substeps, {steps} steps: {:.0} steps/s (Twin::step), {duration_s} s run (simulate, every step sampled) in {:.3} s; best of {REPEATS}",
        config.dt_s, config.substeps, best_steps_per_s, best_run_s
    );
}
