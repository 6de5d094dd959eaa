//! Benchmark of the closed-loop 7-DOF twin (`simulate_closed_loop`): steps per second of
//! a 10 s run over the paper's 0.2 m bump under the front-right wheel, with skyhook through a
//! saturated, lagging actuator at 1 kHz, against the same run open loop (passive), at the default
//! step, on one core; the best of three.
//!
//! `cargo run --release -p ridecheck-twin --example closed_loop_steps [substeps]`: the substeps of
//! the twin (default the twin's 4; the control scenarios run at 2).

use std::path::Path;
use std::time::Instant;

use ridecheck_control::{ActuatorChannel, Skyhook};
use ridecheck_machine::{InitialState, Machine, TerrainSpec, Track};
use ridecheck_twin::{TwinConfig, simulate, simulate_closed_loop};

/// Length of the benchmarked run, s.
const DURATION_S: f64 = 10.0;
/// Repetitions; the best is reported (least disturbed by other processes).
const REPEATS: usize = 3;

fn main() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../validation/machines/mmt45-axle-suspension.toml");
    let machine = Machine::load(&path).expect("the axle-suspension machine file");
    let terrain = TerrainSpec::paper_bump(0.2, Track::Right)
        .resolve(&machine)
        .expect("the bump");
    let substeps = std::env::args().nth(1).map_or(TwinConfig::default().substeps, |a| {
        a.parse().expect("substeps: a whole number")
    });
    let config = TwinConfig {
        substeps,
        ..TwinConfig::default()
    };
    let steps = (DURATION_S / config.dt_s).round();
    let (mut open_s, mut closed_s) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..REPEATS {
        let start = Instant::now();
        simulate(&machine, &terrain, InitialState::REST, DURATION_S, &config).expect("valid run");
        open_s = open_s.min(start.elapsed().as_secs_f64());
        let mut controller =
            ActuatorChannel::new(Skyhook { c_sky_n_s_m: [2e4; 4] }, 5e3, 1e-2, 1e-3).expect("a valid channel");
        let start = Instant::now();
        simulate_closed_loop(
            &machine,
            &terrain,
            InitialState::REST,
            DURATION_S,
            &config,
            &mut controller,
            1e-3,
        )
        .expect("valid run");
        closed_s = closed_s.min(start.elapsed().as_secs_f64());
    }
    println!(
        "7-DOF twin, dt = {} s, {} substeps, {steps} steps, every step sampled: open loop {:.0} steps/s, closed loop (skyhook through a 5 kN, 10 ms actuator at 1 kHz) {:.0} steps/s; best of {REPEATS}",
        config.dt_s,
        config.substeps,
        steps / open_s,
        steps / closed_s
    );
}
