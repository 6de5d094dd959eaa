//! The rapier twin of a machine with an axle suspension (`ridecheck_twin::simulate`: a chassis on
//! four dynamic wheels on suspension joints sliding along the chassis, tires to the road) against
//! the exact 7-DOF model
//! (`ridecheck_model::response::WheeledStepper`) on the axle-suspension machine file.
//!
//! At the default step (1e-4 s, 4 substeps) the twin's numerics are far below the differences its
//! exact geometry makes: the chassis turns (a corner rises by x sin th1 - y sin th2 cos th1), the
//! suspension acts along the chassis' tilted z axis, where the model is linear. Those differences
//! do not move when the step shrinks (`paper_bump_difference_is_geometry_not_numerics`). The
//! suspension joint's own convergence is measured on a heave and wheel-hop vibration, which has no
//! rotation and so no geometric part (`suspension_joint_converges_with_compensation`).

use ridecheck_machine::{InitialState, Machine, Terrain, TerrainSpec, Trace, Track};
use ridecheck_model::{
    plant::WheeledMatrices,
    response::{WheeledState, WheeledStepper, output_steps, road_inputs},
};
use ridecheck_twin::{TwinConfig, simulate, simulate_driven};

use crate::util::root;

/// Names of the seven coordinates, for the messages.
const NAMES: [&str; 7] = ["z", "th1", "th2", "z_fd", "z_fs", "z_sd", "z_ss"];

fn machine() -> Machine {
    Machine::load(&root().join("validation/machines/mmt45-axle-suspension.toml")).expect("the machine file loads")
}

/// Free vibration from the body's initial velocities of Fig. 2 and the paper's 0.2 m bump: largest
/// error over peak of any coordinate. The twin's exact geometry against the linear model: measured
/// 4.5e-4 (roll, free vibration) and 3.1e-3 (the front-left wheel, bump) at dt 1e-4 s, the same at
/// 3e-5 s; the 3-DOF twin's checks allow 5e-3 on the same bump for the same reason.
const GEOMETRY_TOLERANCE: f64 = 5e-3;

/// Free vibration and held actuator forces: the harness's accuracy target (0.1 %); measured 4.5e-4
/// (roll, free vibration) and 6.4e-4 (roll, the actuator case).
const FREE_TOLERANCE: f64 = 1e-3;

/// How much the bump's error over peak may move between dt 1e-4 s and 3e-5 s, per coordinate: a
/// tenth of the 0.1 % target; measured <= 3.5e-5 (pitch), so the difference is not numerics.
const STEP_INDEPENDENCE: f64 = 1e-4;

/// Drift of the machine at rest over 0.5 s, absolute (m, rad): the Gauss-Seidel sweep over the
/// joints leaves a residual of order 1e-8 (measured 1e-7 rad pitch over 0.2 s at dt 1e-4 s,
/// falling as dt^2); 1e-6 is a thousandth of the free vibration's millimetre and milliradian
/// amplitudes.
const REST_DRIFT: f64 = 1e-6;

/// Heave and hop vibration, compensated joints: the error over peak must fall at least this much
/// per step ratio of 10/3 (second order gives 11; first order 3.3): the compensated scheme is
/// second order.
const SECOND_ORDER_FALL: f64 = 6.0;

/// The body's initial velocities of Fig. 2 (0.1 m/s, 0.1 rad/s, 0.1 rad/s), wheels at rest.
const FREE: InitialState = InitialState::PAPER_FIG2;

/// The seven coordinates of each sample of a trace: the body's q, then the wheels' z_w.
fn q7(t: &Trace) -> Vec<[f64; 7]> {
    t.q.iter()
        .zip(&t.wheels)
        .map(|(b, w)| [b[0], b[1], b[2], w.z_m[0], w.z_m[1], w.z_m[2], w.z_m[3]])
        .collect()
}

/// A wheel channel of every sample of a trace.
fn per_wheel(t: &Trace, channel: impl Fn(&ridecheck_machine::WheelSample) -> [f64; 4]) -> Vec<[f64; 4]> {
    t.wheels.iter().map(channel).collect()
}

/// Largest |twin - model| over the largest |model| for each coordinate of q.
fn error_over_peak(twin: &Trace, model: &Trace) -> [f64; 7] {
    assert_eq!(twin.len(), model.len(), "the two traces share their sample times");
    let mut err = [0.0f64; 7];
    let mut peak = [0.0f64; 7];
    for (a, b) in q7(twin).iter().zip(&q7(model)) {
        for i in 0..7 {
            err[i] = err[i].max((a[i] - b[i]).abs());
            peak[i] = peak[i].max(b[i].abs());
        }
    }
    std::array::from_fn(|i| err[i] / peak[i])
}

/// Twin and model on the same case, sampled at the twin's step.
fn compare(m: &Machine, terrain: &Terrain, initial: InitialState, duration_s: f64, config: &TwinConfig) -> [f64; 7] {
    compare_driven(m, terrain, initial, duration_s, config, None)
}

/// As [`compare`], with actuator forces.
fn compare_driven(
    m: &Machine,
    terrain: &Terrain,
    initial: InitialState,
    duration_s: f64,
    config: &TwinConfig,
    actuator: Option<&dyn Fn(f64) -> [f64; 4]>,
) -> [f64; 7] {
    let (twin, model) = runs(m, terrain, initial, duration_s, config, actuator);
    error_over_peak(&twin, &model)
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

fn show(case: &str, e: &[f64; 7]) -> String {
    let parts: Vec<String> = NAMES.iter().zip(e).map(|(n, x)| format!("{n} {x:.2e}")).collect();
    format!("{case}: error / peak {}", parts.join(", "))
}

/// Largest entry.
fn worst(e: &[f64]) -> f64 {
    e.iter().copied().fold(0.0, f64::max)
}

fn assert_within(case: &str, e: &[f64; 7], tolerance: f64) {
    println!("{}", show(case, e));
    for (name, &x) in NAMES.iter().zip(e) {
        assert!(x < tolerance, "{case}: {name} error / peak {x:.3e} >= {tolerance:.0e}");
    }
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
fn twin7_rests_in_static_equilibrium() {
    let m = machine();
    let run = simulate(&m, &Terrain::Flat, InitialState::REST, 0.5, &TwinConfig::default())
        .unwrap()
        .trace;
    let drift = q7(&run).iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
    println!("rest: largest |q| over 0.5 s {drift:.2e}");
    assert!(drift < REST_DRIFT, "drift {drift:e}");
    // The static loads: each tire carries its corner's share of the body and its wheel.
    let last = run.tire_force_n.last().unwrap();
    let body = m.static_loads_n();
    let s = m.suspension.unwrap();
    for (i, w) in ridecheck_machine::Wheel::ALL.iter().enumerate() {
        let expected = body[i] + s.of(*w).m_u_kg * m.g_m_s2;
        assert!((last[i] - expected).abs() < 1e-6 * expected, "{} {expected}", last[i]);
        assert!((run.wheels.last().unwrap().suspension_force_n[i] - body[i]).abs() < 1e-6 * body[i]);
    }
}

#[test]
fn twin7_free_vibration_matches_the_model() {
    let m = machine();
    let e = compare(&m, &Terrain::Flat, FREE, 2.0, &TwinConfig::default());
    assert_within("free vibration (Fig. 2 velocities)", &e, FREE_TOLERANCE);
}

#[test]
fn twin7_paper_bump_matches_the_model() {
    let m = machine();
    let bump = TerrainSpec::paper_bump(0.2, Track::Right).resolve(&m).unwrap();
    let e = compare(&m, &bump, InitialState::REST, 1.0, &TwinConfig::default());
    assert_within("paper bump 0.2 m front right", &e, GEOMETRY_TOLERANCE);
}

#[test]
fn twin7_paper_bump_difference_is_geometry_not_numerics() {
    let m = machine();
    let bump = TerrainSpec::paper_bump(0.2, Track::Right).resolve(&m).unwrap();
    let coarse = compare(&m, &bump, InitialState::REST, 1.0, &TwinConfig::default());
    let fine = compare(
        &m,
        &bump,
        InitialState::REST,
        1.0,
        &TwinConfig {
            dt_s: 3e-5,
            ..TwinConfig::default()
        },
    );
    println!("{}", show("bump dt 1e-4", &coarse));
    println!("{}", show("bump dt 3e-5", &fine));
    for i in 0..7 {
        let moved = (coarse[i] - fine[i]).abs();
        assert!(moved < STEP_INDEPENDENCE, "{}: {moved:e}", NAMES[i]);
    }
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
    let e = compare_driven(
        &m,
        &Terrain::Flat,
        InitialState::REST,
        1.0,
        &TwinConfig::default(),
        Some(&u),
    );
    assert_within("held actuator force, front right", &e, FREE_TOLERANCE);
    // The outputs per wheel, actuator included in the suspension force, the same way as the model
    // (measured 3.5e-4 travel, 4.3e-4 suspension force, 2.8e-4 tire force).
    let (twin, model) = runs(
        &m,
        &Terrain::Flat,
        InitialState::REST,
        1.0,
        &TwinConfig::default(),
        Some(&u),
    );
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
