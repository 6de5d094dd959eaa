//! The rapier twin of a machine with an axle suspension (`ridecheck_twin::simulate_driven`: a
//! chassis on four dynamic wheels on suspension joints sliding along the chassis, tires to the road)
//! against the exact 7-DOF model (`ridecheck_model::response::WheeledStepper`) on the
//! axle-suspension machine file: what only a machine with a suspension has. The behaviours both
//! machines share (the free vibration, the paper's bump and its exact geometry) are tested once over
//! both machine files in `twin_vs_model.rs`.
//!
//! Held actuator forces between body and wheel match the model's (the rest of both machines is
//! tested once in `twin_vs_model.rs`); the suspension joint's own convergence is measured on a heave and wheel-hop
//! vibration, which has no rotation and so no geometric part
//! (`suspension_joint_converges_with_compensation`).

use ridecheck_machine::{InitialState, Machine, Terrain, Trace};
use ridecheck_model::{
    plant::WheeledMatrices,
    response::{WheeledState, WheeledStepper, output_steps, road_inputs},
};
use ridecheck_twin::{TwinConfig, simulate_driven};

use crate::twin_vs_model::{assert_each_below, difference_over_peak, machine_file, q_rows};

fn machine() -> Machine {
    machine_file("mmt45-axle-suspension.toml")
}

/// Held actuator forces: the harness's accuracy target (0.1 %); measured 6.4e-4 (roll).
const FREE_TOLERANCE: f64 = 1e-3;

/// Heave and hop vibration, compensated joints: the error over peak must fall at least this much
/// per step ratio of 10/3 (second order gives 11; first order 3.3): the compensated scheme is
/// second order.
const SECOND_ORDER_FALL: f64 = 6.0;

/// A wheel channel of every sample of a trace.
fn per_wheel(t: &Trace, channel: impl Fn(&ridecheck_machine::WheelSample) -> [f64; 4]) -> Vec<[f64; 4]> {
    t.wheels.iter().map(channel).collect()
}

/// Twin against model from `initial`, sampled at the twin's step: largest error over peak per
/// coordinate.
fn compare(m: &Machine, terrain: &Terrain, initial: InitialState, duration_s: f64, config: &TwinConfig) -> Vec<f64> {
    let (twin, model) = runs(m, terrain, initial, duration_s, config, None);
    q_error_over_peak(&twin, &model)
}

/// Largest |twin - model| over the largest |model| of each of the seven coordinates.
fn q_error_over_peak(twin: &Trace, model: &Trace) -> Vec<f64> {
    let (twin, model) = (q_rows(twin), q_rows(model));
    difference_over_peak(&twin, &model, &model)
}

/// The twin's and the model's traces of one case, sampled at the twin's step.
fn runs(
    m: &Machine,
    terrain: &Terrain,
    initial: InitialState,
    duration_s: f64,
    config: &TwinConfig,
    actuator: Option<&dyn Fn(f64) -> [f64; 4]>,
) -> (Trace, Trace) {
    let twin = simulate_driven(m, terrain, initial, duration_s, config, actuator)
        .expect("valid twin run")
        .trace;
    let matrices = WheeledMatrices::new(m, m.suspension.as_ref().expect("a suspension"));
    let stepper = WheeledStepper::try_new(m, &matrices, config.dt_s).expect("valid model run");
    let seven = |b: [f64; 3], w: [f64; 4]| [b[0], b[1], b[2], w[0], w[1], w[2], w[3]];
    let state = WheeledState {
        q: seven(initial.q, initial.wheel_q_m),
        qd: seven(initial.qd, initial.wheel_qd_m_s),
    };
    let steps = output_steps(duration_s, config.dt_s);
    let model = stepper.run_trace_every(m, &road_inputs(m, terrain), actuator, state, steps, 1);
    (twin, model)
}

/// Largest |twin - model| over the largest |model - model(0)| of a per-wheel series (the dynamic
/// part of a force that carries a static load), worst wheel.
fn series_error(twin: &[[f64; 4]], model: &[[f64; 4]]) -> f64 {
    let mut err = 0.0f64;
    let mut peak = 0.0f64;
    for (a, b) in twin.iter().zip(model) {
        for i in 0..4 {
            err = err.max((a[i] - b[i]).abs());
            peak = peak.max((b[i] - model[0][i]).abs());
        }
    }
    err / peak
}

/// Largest entry.
fn worst(e: &[f64]) -> f64 {
    e.iter().copied().fold(0.0, f64::max)
}

/// The free vibration of the body and wheels from q' = (0.1 m/s, ...), no rotation: heave and the
/// four wheel-hop modes only.
const HEAVE_HOP: InitialState = InitialState {
    q: [0.0; 3],
    qd: [0.1, 0.0, 0.0],
    wheel_q_m: [0.0; 4],
    wheel_qd_m_s: [-0.3; 4],
};

#[test]
fn twin7_held_actuator_forces_match_the_model() {
    let m = machine();
    // 2 kN pushing the front-right corner up and its wheel down from t = 0.05 s, released at 0.3 s:
    // the body rolls and pitches, so the geometry shows (measured 6.4e-4, roll, the same at 3e-5 s,
    // and ten times smaller for 200 N); with the same force on all four corners (no rotation) the
    // error is 8e-6 at 1e-4 s and 8e-7 at 3e-5 s.
    let u = |t: f64| {
        if (0.05..0.3).contains(&t) {
            [2000.0, 0.0, 0.0, 0.0]
        } else {
            [0.0; 4]
        }
    };
    let (twin, model) = runs(
        &m,
        &Terrain::Flat,
        InitialState::REST,
        1.0,
        &TwinConfig::default(),
        Some(&u),
    );
    let e = q_error_over_peak(&twin, &model);
    assert_each_below(&m, "held actuator force, front right", &e, FREE_TOLERANCE);
    // The outputs per wheel, actuator included in the suspension force, the same way as the model
    // (measured 3.5e-4 travel, 4.3e-4 suspension force, 2.8e-4 tire force).
    assert_eq!(per_wheel(&twin, |w| w.actuator_n), per_wheel(&model, |w| w.actuator_n));
    for (name, t, md) in [
        (
            "suspension travel",
            &per_wheel(&twin, |w| w.travel_m),
            &per_wheel(&model, |w| w.travel_m),
        ),
        (
            "suspension force",
            &per_wheel(&twin, |w| w.suspension_force_n),
            &per_wheel(&model, |w| w.suspension_force_n),
        ),
        ("tire force", &twin.tire_force_n, &model.tire_force_n),
    ] {
        let e = series_error(t, md);
        println!("held actuator force: {name} error / peak {e:.2e}");
        assert!(e < FREE_TOLERANCE, "{name}: {e:e}");
    }
}

#[test]
fn twin7_suspension_joint_converges_with_compensation() {
    let m = machine();
    println!("heave and hop vibration, 1 s: largest error / peak of z and the four wheels");
    println!("| dt s | motor damping c (engine adds k h) | c - k h + second-order repairs |");
    println!("|---|---|---|");
    let mut last: Option<f64> = None;
    for dt in [1e-3, 3e-4, 1e-4, 3e-5] {
        let run = |compensate_damping| {
            let config = TwinConfig {
                dt_s: dt,
                compensate_damping,
                ..TwinConfig::default()
            };
            let e = compare(&m, &Terrain::Flat, HEAVE_HOP, 1.0, &config);
            worst(&[e[0], e[3], e[4], e[5], e[6]])
        };
        let (plain, compensated) = (run(false), run(true));
        println!("| {dt:e} | {plain:.2e} | {compensated:.2e} |");
        assert!(compensated < plain, "dt {dt}: {compensated:e} >= {plain:e}");
        if let Some(before) = last {
            assert!(
                compensated * SECOND_ORDER_FALL < before,
                "dt {dt}: {compensated:e} is not {SECOND_ORDER_FALL} times below {before:e}"
            );
        }
        last = Some(compensated);
    }
}
