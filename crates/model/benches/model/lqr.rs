//! The LQR design (`ridecheck_model::control::design_lqr`) of both machines: the 7-DOF
//! axle-suspension machine with its four road states (18 states, 4 inputs) and the paper's 3-DOF
//! machine with the actuator in parallel with each tire (10 states). The cost's terms are those of
//! `validation/scenarios/axle-control-road-c.toml`.

use std::path::Path;

use divan::Bencher;
use ridecheck_machine::Machine;
use ridecheck_model::control::{DEFAULT_ROAD_CUTOFF_CYCLES_M, LqrWeights, design_lqr};

/// Timed runs per bench: a design takes a few milliseconds.
const SAMPLES: u32 = 21;

/// The machine files designed for.
const FILES: [&str; 2] = ["mmt45-axle-suspension.toml", "mmt45.toml"];

#[divan::bench(args = FILES, sample_count = SAMPLES, sample_size = 1)]
fn design(bencher: Bencher, file: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../validation/machines")
        .join(file);
    let machine = Machine::load(&path).expect("the machine file");
    let weights = LqrWeights {
        seat_accel_m_s2: 0.3,
        travel_m: 0.05,
        tire_deflection_m: 0.01,
        force_n: 5e3,
        road_cutoff_cycles_m: DEFAULT_ROAD_CUTOFF_CYCLES_M,
    };
    bencher.bench_local(|| design_lqr(&machine, &weights).expect("a stabilising solution"));
}
