//! Convergence of the rapier twin against the exact analytic model over the time step.
//!
//! `cargo run --release --example convergence` prints markdown tables: for each case and step, the
//! largest error over the largest response per coordinate (z, th1, th2), compensated and not, and
//! the observed order of accuracy log(e1 / e2) / log(dt1 / dt2) between successive steps; then the
//! difference on the paper's 0.2 m bump at two steps and two bump heights (the twin's exact
//! rigid-body geometry against the linearized model: it does not shrink with dt and falls as the
//! square of the height).
//!
//! The reference is `ridecheck_model::response` (Variant::Derived) sampled every
//! `REFERENCE_DT_S`, a divisor of every step studied, so that its own first-order-hold error stays
//! out of the table.

use ridecheck_machine::{InitialState, Machine, Terrain, TerrainSpec, Trace, Track};
use ridecheck_model::{Variant, response};
use ridecheck_twin::{TwinConfig, simulate};

/// Output step of the analytic reference, s: divides every step of `STEPS_S`.
const REFERENCE_DT_S: f64 = 1e-5;
/// Steps studied, s.
const STEPS_S: [f64; 4] = [1e-3, 3e-4, 1e-4, 3e-5];
/// Length of every run, s.
const DURATION_S: f64 = 2.0;

/// Largest |twin - model| over largest |model|, per coordinate; the model sampled every
/// REFERENCE_DT_S, the twin every dt.
fn error_over_peak(twin: &Trace, reference: &Trace, dt_s: f64) -> [f64; 3] {
    let stride = (dt_s / REFERENCE_DT_S).round() as usize;
    let mut err = [0.0f64; 3];
    let mut peak = [0.0f64; 3];
    for (n, q) in twin.q.iter().enumerate() {
        let Some(r) = reference.q.get(n * stride) else { break };
        for i in 0..3 {
            err[i] = err[i].max((q[i] - r[i]).abs());
            peak[i] = peak[i].max(r[i].abs());
        }
    }
    [0, 1, 2].map(|i| err[i] / peak[i])
}

struct Case {
    name: &'static str,
    machine: Machine,
    terrain: Terrain,
    initial: InitialState,
}

fn bump(machine: &Machine, height_m: f64) -> Terrain {
    TerrainSpec::paper_bump(height_m, Track::Right)
        .resolve(machine)
        .expect("the paper's machine moves")
}

fn main() {
    let paper = Machine::paper_mmt45();
    let undamped = Machine {
        c_n_s_m: 0.0,
        ..paper.clone()
    };
    let offset = Machine {
        l1_m: 1.5,
        l2_m: 2.5,
        ..paper.clone()
    };
    let cases = [
        Case {
            name: "free vibration Fig. 2, c = 0",
            machine: undamped.clone(),
            terrain: Terrain::Flat,
            initial: InitialState::PAPER_FIG2,
        },
        Case {
            name: "free vibration Fig. 2, c = 800",
            machine: paper.clone(),
            terrain: Terrain::Flat,
            initial: InitialState::PAPER_FIG2,
        },
        Case {
            name: "0.02 m bump front right, c = 800",
            machine: paper.clone(),
            terrain: bump(&paper, 0.02),
            initial: InitialState::REST,
        },
        Case {
            name: "free vibration, l1 = 1.5 m, l2 = 2.5 m",
            machine: offset.clone(),
            terrain: Terrain::Flat,
            initial: InitialState::PAPER_FIG2,
        },
    ];
    println!("## Twin against the exact model: error / peak (z, th1, th2), {DURATION_S} s\n");
    println!("| case | damping | dt (s) | z | th1 | th2 | order (worst coord.) |");
    println!("|---|---|---|---|---|---|---|");
    for case in &cases {
        let reference = response(
            &case.machine,
            Variant::Derived,
            &case.terrain,
            case.initial,
            DURATION_S,
            REFERENCE_DT_S,
        );
        for compensate in [true, false] {
            let mut last: Option<(f64, f64)> = None;
            for dt in STEPS_S {
                let config = TwinConfig {
                    dt_s: dt,
                    compensate_damping: compensate,
                    ..TwinConfig::default()
                };
                let run = simulate(&case.machine, &case.terrain, case.initial, DURATION_S, &config).expect("valid run");
                let e = error_over_peak(&run.trace, &reference, dt);
                let worst = e.iter().copied().fold(0.0, f64::max);
                let order = last.map_or(String::from("-"), |(dt0, e0)| {
                    format!("{:.2}", (e0 / worst).ln() / (dt0 / dt).ln())
                });
                println!(
                    "| {} | {} | {dt:.0e} | {:.2e} | {:.2e} | {:.2e} | {order} |",
                    case.name,
                    if compensate { "compensated" } else { "engine (c + k h)" },
                    e[0],
                    e[1],
                    e[2]
                );
                last = Some((dt, worst));
            }
        }
    }

    println!("\n## The paper's bump (front right, 11 rad/s, c = 800): geometry, not numerics\n");
    println!("| bump height (m) | dt (s) | z | th1 | th2 |");
    println!("|---|---|---|---|---|");
    for height in [0.2, 0.1] {
        let terrain = bump(&paper, height);
        let reference = response(
            &paper,
            Variant::Derived,
            &terrain,
            InitialState::REST,
            DURATION_S,
            REFERENCE_DT_S,
        );
        for dt in [1e-4, 3e-5] {
            let config = TwinConfig {
                dt_s: dt,
                ..TwinConfig::default()
            };
            let run = simulate(&paper, &terrain, InitialState::REST, DURATION_S, &config).expect("valid run");
            let e = error_over_peak(&run.trace, &reference, dt);
            println!("| {height} | {dt:.0e} | {:.2e} | {:.2e} | {:.2e} |", e[0], e[1], e[2]);
        }
    }

    println!("\n## Heightfield cell (0.02 m and 0.2 m bumps, dt = 1e-4 s): field error and its effect\n");
    println!("| cell (m) | bump (m) | field height error (m) | field rate error (m/s) | z error / peak | th1 | th2 |");
    println!("|---|---|---|---|---|---|---|");
    for cell in [0.01, 0.005, 0.002, 0.001] {
        for height in [0.02, 0.2] {
            let terrain = bump(&paper, height);
            let reference = response(
                &paper,
                Variant::Derived,
                &terrain,
                InitialState::REST,
                DURATION_S,
                REFERENCE_DT_S,
            );
            let config = TwinConfig {
                heightfield_cell_m: cell,
                ..TwinConfig::default()
            };
            let run = simulate(&paper, &terrain, InitialState::REST, DURATION_S, &config).expect("valid run");
            let e = error_over_peak(&run.trace, &reference, config.dt_s);
            println!(
                "| {cell} | {height} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {:.2e} |",
                run.field_error.max_height_error_m, run.field_error.max_rate_error_m_s, e[0], e[1], e[2]
            );
        }
    }
}
