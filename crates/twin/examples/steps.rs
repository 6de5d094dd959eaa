//! Benchmark of the twin (an example rather than a `cargo bench` target, so that it shares the
//! release build of the workspace): steps per second of `Twin::step` and the wall time of a whole
//! 10 s `simulate` run (sampling every step) at the default step, on one core.
//!
//! `cargo run --release -p ridecheck-twin --example steps`

use std::time::Instant;

use ridecheck_machine::{InitialState, Machine, TerrainSpec, Track};
use ridecheck_twin::world::Twin;
use ridecheck_twin::{TwinConfig, simulate};

/// Length of the benchmarked run, s.
const DURATION_S: f64 = 10.0;
/// Repetitions; the best is reported (least disturbed by other processes).
const REPEATS: usize = 3;

fn main() {
    let machine = Machine::paper_mmt45();
    let terrain = TerrainSpec::paper_bump(0.2, Track::Right)
        .resolve(&machine)
        .expect("the paper's machine moves");
    let config = TwinConfig::default();
    let mut best_steps_per_s = 0.0f64;
    let mut best_run_s = f64::INFINITY;
    let mut steps = 0;
    for _ in 0..REPEATS {
        let mut twin = Twin::new(&machine, &terrain, InitialState::PAPER_FIG2, DURATION_S, &config).expect("valid run");
        steps = twin.n_steps();
        let start = Instant::now();
        for _ in 0..steps {
            twin.step();
        }
        let elapsed = start.elapsed().as_secs_f64();
        best_steps_per_s = best_steps_per_s.max(steps as f64 / elapsed);
        let start = Instant::now();
        let run = simulate(&machine, &terrain, InitialState::PAPER_FIG2, DURATION_S, &config).expect("valid run");
        best_run_s = best_run_s.min(start.elapsed().as_secs_f64());
        assert_eq!(run.trace.len(), steps + 1);
    }
    println!(
        "twin, dt = {} s, {} substeps, {steps} steps: {:.0} steps/s (Twin::step), {DURATION_S} s run (simulate, every step sampled) in {:.3} s; best of {REPEATS}",
        config.dt_s, config.substeps, best_steps_per_s, best_run_s
    );
}
