//! The LQR design of `ridecheck_model::control::design_lqr` on both machines: the 7-DOF axle-suspension
//! machine with its four road states (18 states, 4 inputs) and the paper's 3-DOF machine with the
//! actuator in parallel with each tire (10 states): prints the gains, the Riccati solution's
//! residual, and the passive and closed-loop modes. The design's time: the `lqr` benches of
//! `cargo bench --bench model` (docs/benchmarks.md).
//!
//! `cargo run --release --example lqr_design` (from the workspace root)
//!
//! The sizes of the cost's terms are those of `validation/scenarios/axle-control-road-c.toml`.

use std::path::Path;

use ridecheck_machine::Machine;
use ridecheck_model::control::{DEFAULT_ROAD_CUTOFF_CYCLES_M, LqrWeights, design_lqr};

fn main() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../validation/machines");
    let weights = LqrWeights {
        seat_accel_m_s2: 0.3,
        travel_m: 0.05,
        tire_deflection_m: 0.01,
        force_n: 5e3,
        road_cutoff_cycles_m: DEFAULT_ROAD_CUTOFF_CYCLES_M,
    };
    for file in ["mmt45-axle-suspension.toml", "mmt45.toml"] {
        let machine = Machine::load(&dir.join(file)).expect("the machine file");
        let design = design_lqr(&machine, &weights).expect("a stabilising solution");
        println!("== {file}: {} states", design.gain.ncols());
        for line in design.describe() {
            println!("{line}");
        }
    }
}
