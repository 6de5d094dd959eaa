//! The rapier twin of a machine with an axle suspension (`ridecheck_twin::simulate_driven`: a
//! chassis on four dynamic wheels on suspension joints sliding along the chassis, tires to the road)
//! against the exact 7-DOF model (`ridecheck_model::response::WheeledStepper`) on the
//! axle-suspension machine file: what only a machine with a suspension has, held actuator forces
//! between body and wheel against the model's. The behaviours both machines share (the free
//! vibration, the paper's bump and its exact geometry, rest, the second-order convergence with
//! compensation) are tested once over both machine files in `twin_vs_model.rs`.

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

/// A wheel channel of every sample of a trace.
fn per_wheel(t: &Trace, channel: impl Fn(&ridecheck_machine::WheelSample) -> [f64; 4]) -> Vec<[f64; 4]> {
    t.wheels.iter().map(channel).collect()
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
