//! The twin's speed at the default step ([`TwinConfig::default`]), on one core: steps per second of
//! `Twin::step` (the world built outside the timing) and of a whole `simulate` run (every step
//! sampled into a trace), for the paper's 3-DOF machine and the 7-DOF axle-suspension machine file,
//! and the 7-DOF twin in closed loop (skyhook through a saturated, lagging actuator) against the
//! same run open loop. Every run is 10 s over the paper's 0.2 m bump under the front-right wheel.
//!
//! Each bench's id names its run (machine, start, duration, step x substeps, as the config has them);
//! the throughput column (`item/s`) is in twin steps per second.
//!
//! `cargo bench --bench twin` (filters: `-- three_dof`, `-- seven_dof`, `-- closed_loop`).

use std::path::{Path, PathBuf};

use divan::Bencher;
use divan::counter::ItemsCount;
use ridecheck_control::{ActuatorChannel, Skyhook};
use ridecheck_machine::{InitialState, Machine, Terrain, TerrainSpec, Track};
use ridecheck_twin::world::Twin;
use ridecheck_twin::{TwinConfig, simulate, simulate_closed_loop};

/// Simulated duration of every run, s (as the hand-written loops these benches replace).
const DURATION_S: f64 = 10.0;
/// Timed runs per bench: a twin run takes about a second, so a few give a median and a fastest.
const SAMPLES: u32 = 5;
/// The height of the paper's section-4 bump, m.
const BUMP_M: f64 = 0.2;

fn main() {
    divan::main();
}

/// The axle-suspension machine file (the 7-DOF twin).
fn axle_file() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../validation/machines/mmt45-axle-suspension.toml")
}

/// The 3-DOF machine, the 7-DOF machine.
fn machine(seven_dof: bool) -> Machine {
    if seven_dof {
        Machine::load(&axle_file()).expect("the axle-suspension machine file loads")
    } else {
        Machine::paper_mmt45()
    }
}

fn bump(machine: &Machine) -> Terrain {
    TerrainSpec::paper_bump(BUMP_M, Track::Right)
        .resolve(machine)
        .expect("the machine moves")
}

/// The id of a run: what it simulates and at which step, from the config it runs with.
fn run_id(machine: &str, initial: &str, config: &TwinConfig) -> String {
    format!(
        "{machine}, {BUMP_M} m bump front-right, {initial}, {DURATION_S} s at {:e} s x {} substeps",
        config.dt_s, config.substeps
    )
}

/// Steps of a run of [`DURATION_S`] at the default step.
fn steps(machine: &Machine, terrain: &Terrain, initial: InitialState) -> usize {
    Twin::new(machine, terrain, initial, DURATION_S, &TwinConfig::default())
        .expect("valid run")
        .n_steps()
}

/// `Twin::step` over the whole run; the world (heightfield, bodies, joints) is built untimed.
fn bench_step(bencher: Bencher, seven_dof: bool) {
    let machine = machine(seven_dof);
    let terrain = bump(&machine);
    let initial = InitialState::PAPER_FIG2;
    let config = TwinConfig::default();
    let steps = steps(&machine, &terrain, initial);
    bencher
        .counter(ItemsCount::new(steps))
        .with_inputs(|| Twin::new(&machine, &terrain, initial, DURATION_S, &config).expect("valid run"))
        .bench_local_refs(|twin| {
            for _ in 0..steps {
                twin.step();
            }
        });
}

/// A whole `simulate` run: the world built, every step sampled into the trace.
fn bench_simulate(bencher: Bencher, seven_dof: bool) {
    let machine = machine(seven_dof);
    let terrain = bump(&machine);
    let initial = InitialState::PAPER_FIG2;
    let config = TwinConfig::default();
    let steps = steps(&machine, &terrain, initial);
    bencher.counter(ItemsCount::new(steps)).bench_local(|| {
        let run = simulate(&machine, &terrain, initial, DURATION_S, &config).expect("valid run");
        assert_eq!(run.trace.len(), steps + 1, "every step sampled");
        run
    });
}

/// The paper's machine (3-DOF body on four tire joints), from the Fig. 2 initial velocities.
mod three_dof {
    use super::*;

    fn id() -> [String; 1] {
        [run_id("mmt45", "Fig. 2 start", &TwinConfig::default())]
    }

    #[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
    fn step(bencher: Bencher, _run: &str) {
        bench_step(bencher, false);
    }

    #[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
    fn simulate(bencher: Bencher, _run: &str) {
        bench_simulate(bencher, false);
    }
}

/// The axle-suspension machine file (7-DOF: the body, four wheels on suspension joints), from the
/// Fig. 2 initial velocities.
mod seven_dof {
    use super::*;

    fn id() -> [String; 1] {
        [run_id("mmt45-axle-suspension", "Fig. 2 start", &TwinConfig::default())]
    }

    #[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
    fn step(bencher: Bencher, _run: &str) {
        bench_step(bencher, true);
    }

    #[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
    fn simulate(bencher: Bencher, _run: &str) {
        bench_simulate(bencher, true);
    }
}

/// The 7-DOF twin from rest, every step sampled: open loop (passive `simulate`) and closed loop
/// (`simulate_closed_loop`: skyhook 2e4 N s/m per corner through a 5 kN, 10 ms actuator sampled at
/// 1 kHz), at the default substeps and at the control scenarios' 2.
mod closed_loop {
    use super::*;

    /// Skyhook gain per corner, N s/m.
    const C_SKY_N_S_M: f64 = 2e4;
    /// Actuator force limit, N.
    const LIMIT_N: f64 = 5e3;
    /// Actuator lag, s.
    const LAG_S: f64 = 1e-2;
    /// Control period, s (1 kHz).
    const CONTROL_DT_S: f64 = 1e-3;
    /// The substeps of `validation/scenarios/axle-control-*.toml`.
    const CONTROL_SUBSTEPS: usize = 2;

    /// One run: its config and its id.
    struct Run {
        config: TwinConfig,
        id: String,
    }

    impl std::fmt::Display for Run {
        fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str(&self.id)
        }
    }

    fn runs() -> Vec<Run> {
        let mut substeps = vec![TwinConfig::default().substeps, CONTROL_SUBSTEPS];
        substeps.dedup();
        substeps
            .into_iter()
            .map(|substeps| {
                let config = TwinConfig {
                    substeps,
                    ..TwinConfig::default()
                };
                let id = run_id("mmt45-axle-suspension", "from rest", &config);
                Run { config, id }
            })
            .collect()
    }

    fn steps(run: &Run) -> usize {
        let machine = machine(true);
        let terrain = bump(&machine);
        Twin::new(&machine, &terrain, InitialState::REST, DURATION_S, &run.config)
            .expect("valid run")
            .n_steps()
    }

    #[divan::bench(args = runs(), sample_count = SAMPLES, sample_size = 1)]
    fn open_loop(bencher: Bencher, run: &Run) {
        let machine = machine(true);
        let terrain = bump(&machine);
        bencher.counter(ItemsCount::new(steps(run))).bench_local(|| {
            simulate(&machine, &terrain, InitialState::REST, DURATION_S, &run.config).expect("valid run")
        });
    }

    #[divan::bench(args = runs(), sample_count = SAMPLES, sample_size = 1)]
    fn skyhook(bencher: Bencher, run: &Run) {
        let machine = machine(true);
        let terrain = bump(&machine);
        bencher
            .counter(ItemsCount::new(steps(run)))
            .with_inputs(|| {
                ActuatorChannel::new(
                    Skyhook {
                        c_sky_n_s_m: [C_SKY_N_S_M; 4],
                    },
                    LIMIT_N,
                    LAG_S,
                    CONTROL_DT_S,
                )
                .expect("a valid channel")
            })
            .bench_local_refs(|controller| {
                simulate_closed_loop(
                    &machine,
                    &terrain,
                    InitialState::REST,
                    DURATION_S,
                    &run.config,
                    controller,
                    CONTROL_DT_S,
                )
                .expect("valid run")
            });
    }
}
