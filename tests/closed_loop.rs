//! The actuator channel in feedback: a controller (`ridecheck_machine::Controller`) closes the loop
//! on each model's own sensed state, the 7-DOF model (`seven_dof_closed_loop_response`) and its
//! twin (`simulate_seven_dof_closed_loop`), on the axle-suspension machine: the passive controller
//! is the open-loop passive run to the bit, the two closed loops agree as the open loops do, the
//! classical laws do what they are for, and an impossible control period is refused in both.

use ridecheck_machine::{
    ActuatorChannel, ActuatorPower, Controller, Groundhook, Machine, Passive, SevenDofTrace, Skyhook, Terrain,
    TerrainSpec, Track, Wheel,
};
use ridecheck_model::{ModelError, SevenDofState, seven_dof_closed_loop_response, seven_dof_response};
use ridecheck_twin::{SevenDofInitial, TwinConfig, TwinError, simulate_seven_dof, simulate_seven_dof_closed_loop};

use crate::util::root;

/// The default control period: 1 kHz, a common rate of suspension controllers, ten twin steps.
const CONTROL_DT_S: f64 = 1e-3;

/// Twin against model in closed loop on a 0.02 m bump (a tenth of the paper's: the linear regime,
/// so that the agreement measures the loop, not the geometry), largest error over peak of any
/// coordinate: measured 3.1e-4 (skyhook, pitch) and 3.8e-4 (groundhook, heave). On the paper's
/// 0.2 m bump the same comparison gives 3.5e-2 (skyhook, the rear-left wheel, whose peak is small)
/// and 7.7e-3 on the body: a hundred times more for ten times the bump, the twin's exact geometry
/// (second order in the amplitude), made larger beside the response skyhook has shrunk.
const CLOSED_LOOP_TOLERANCE: f64 = 1e-3;

/// The bump of the closed-loop comparison, m.
const SMALL_BUMP_M: f64 = 0.02;

/// The skyhook damper, N s/m per corner: about the passive damper's 5.8e3 three times over, a usual
/// choice (the body's heave then has zeta about 0.9 on its own).
const C_SKY_N_S_M: f64 = 2e4;

/// The groundhook damper, N s/m per wheel: the passive one's.
const C_GROUND_N_S_M: f64 = 5.8e3;

fn machine() -> Machine {
    Machine::load(&root().join("validation/machines/mmt45-axle-suspension.toml")).unwrap()
}

fn bump(m: &Machine) -> Terrain {
    TerrainSpec::paper_bump(SMALL_BUMP_M, Track::Right).resolve(m).unwrap()
}

fn closed_loops(
    m: &Machine,
    terrain: &Terrain,
    controller: &dyn Fn() -> Box<dyn Controller>,
) -> (SevenDofTrace, SevenDofTrace) {
    closed_loops_from(m, terrain, SevenDofInitial::REST, controller)
}

/// The twin's and the model's closed loops of one case, 1 s, sampled at the twin's step.
fn closed_loops_from(
    m: &Machine,
    terrain: &Terrain,
    initial: SevenDofInitial,
    controller: &dyn Fn() -> Box<dyn Controller>,
) -> (SevenDofTrace, SevenDofTrace) {
    let config = TwinConfig::default();
    let twin =
        simulate_seven_dof_closed_loop(m, terrain, initial, 1.0, &config, controller().as_mut(), CONTROL_DT_S).unwrap();
    let model = seven_dof_closed_loop_response(
        m,
        m.suspension.as_ref().unwrap(),
        terrain,
        controller().as_mut(),
        CONTROL_DT_S,
        SevenDofState {
            q: initial.q,
            qd: initial.qd,
        },
        1.0,
        config.dt_s,
    )
    .unwrap();
    (twin, model)
}

fn error_over_peak(twin: &SevenDofTrace, model: &SevenDofTrace) -> f64 {
    assert_eq!(twin.len(), model.len());
    let each: Vec<f64> = (0..7)
        .map(|i| {
            let err = twin
                .q
                .iter()
                .zip(&model.q)
                .map(|(a, b)| (a[i] - b[i]).abs())
                .fold(0.0, f64::max);
            let peak = model.q.iter().map(|b| b[i].abs()).fold(0.0, f64::max);
            err / peak
        })
        .collect();
    println!(
        "  per coordinate (z, th1, th2, wheels): {:?}",
        each.iter().map(|e| format!("{e:.2e}")).collect::<Vec<_>>()
    );
    each.into_iter().fold(0.0, f64::max)
}

fn rms(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x * x, n + 1));
    (s / n as f64).sqrt()
}

#[test]
fn the_passive_controller_is_the_passive_run_to_the_bit() {
    let m = machine();
    let terrain = bump(&m);
    let (twin, model) = closed_loops(&m, &terrain, &|| Box::new(Passive));
    let config = TwinConfig::default();
    let open_twin = simulate_seven_dof(&m, &terrain, SevenDofInitial::REST, 1.0, &config, None).unwrap();
    let open_model = seven_dof_response(
        &m,
        m.suspension.as_ref().unwrap(),
        &terrain,
        None,
        SevenDofState {
            q: [0.0; 7],
            qd: [0.0; 7],
        },
        1.0,
        config.dt_s,
    )
    .unwrap();
    assert_eq!(twin.q, open_twin.q);
    assert_eq!(model.q, open_model.q);
}

#[test]
fn the_closed_loops_agree_and_the_laws_do_what_they_are_for() {
    let m = machine();
    let terrain = bump(&m);
    let (passive_twin, passive_model) = closed_loops(&m, &terrain, &|| Box::new(Passive));
    let sky = || -> Box<dyn Controller> {
        Box::new(Skyhook {
            c_sky_n_s_m: [C_SKY_N_S_M; 4],
        })
    };
    let ground = || -> Box<dyn Controller> {
        Box::new(Groundhook {
            c_ground_n_s_m: [C_GROUND_N_S_M; 4],
        })
    };
    let (sky_twin, sky_model) = closed_loops(&m, &terrain, &sky);
    let (ground_twin, ground_model) = closed_loops(&m, &terrain, &ground);
    for (name, twin, model) in [
        ("skyhook", &sky_twin, &sky_model),
        ("groundhook", &ground_twin, &ground_model),
    ] {
        let e = error_over_peak(twin, model);
        println!("{name}: twin vs model, closed loop, error over peak {e:.2e}");
        assert!(e < CLOSED_LOOP_TOLERANCE, "{name}: {e:e}");
        assert!(
            twin.actuator_n.iter().any(|u| u.iter().any(|&x| x.abs() > 100.0)),
            "{name}: no force"
        );
    }
    // Skyhook calms the body: RMS heave acceleration and heave velocity below the passive's.
    let heave_acc = |t: &SevenDofTrace| rms(t.qdd.iter().map(|a| a[0]));
    let heave_vel = |t: &SevenDofTrace| rms(t.qd.iter().map(|v| v[0]));
    for (model, sky, passive) in [
        ("twin", &sky_twin, &passive_twin),
        ("model", &sky_model, &passive_model),
    ] {
        println!(
            "{model}: RMS heave velocity passive {:.4} / skyhook {:.4} m/s, RMS z'' {:.3} / {:.3} m/s^2",
            heave_vel(passive),
            heave_vel(sky),
            heave_acc(passive),
            heave_acc(sky)
        );
        assert!(heave_vel(sky) < 0.8 * heave_vel(passive), "{model}");
    }
    // Groundhook damps the wheel hop: after a kick of the front-right wheel (0.3 m/s, flat road),
    // its RMS velocity over the run is below the passive's.
    let kick = SevenDofInitial {
        q: [0.0; 7],
        qd: [0.0, 0.0, 0.0, 0.3, 0.0, 0.0, 0.0],
    };
    let (passive_twin, passive_model) = closed_loops_from(&m, &Terrain::Flat, kick, &|| Box::new(Passive));
    let (ground_twin, ground_model) = closed_loops_from(&m, &Terrain::Flat, kick, &ground);
    let wheel_vel = |t: &SevenDofTrace| rms(t.qd.iter().map(|v| v[3]));
    for (model, g, passive) in [
        ("twin", &ground_twin, &passive_twin),
        ("model", &ground_model, &passive_model),
    ] {
        println!(
            "{model}: RMS front-right wheel velocity after a kick, passive {:.4} / groundhook {:.4} m/s",
            wheel_vel(passive),
            wheel_vel(g)
        );
        assert!(wheel_vel(g) < 0.9 * wheel_vel(passive), "{model}");
    }
}

/// Force limit of the saturated skyhook, N: a quarter of its unlimited peak on the small bump.
const FORCE_LIMIT_N: f64 = 500.0;

/// Lag of the actuator, s: a hydraulic actuator of some 16 Hz bandwidth (1 / (2 pi 10 ms)).
const LAG_S: f64 = 1e-2;

/// Mean actuator power, twin against model, relative: the closed loops' agreement (see
/// CLOSED_LOOP_TOLERANCE) on a product of two of their outputs; measured below 1e-3 (5.555 W in
/// both, the front-right corner).
const POWER_TOLERANCE: f64 = 1e-2;

/// The power of each actuator of a 7-DOF trace: u times the extension rate b_i . q_b' - z_w'.
fn power(m: &Machine, t: &SevenDofTrace) -> [ActuatorPower; 4] {
    Wheel::ALL.map(|w| {
        let (i, b) = (w.index(), m.corner_row(w));
        let rate =
            t.qd.iter()
                .map(move |v| b[0] * v[0] + b[1] * v[1] + b[2] * v[2] - v[3 + i]);
        ActuatorPower::of(t.actuator_n.iter().map(move |u| u[i]), rate)
    })
}

#[test]
fn a_saturated_lagging_actuator_holds_its_limit_in_both_models_and_its_power_agrees() {
    let m = machine();
    let terrain = bump(&m);
    let channel = || -> Box<dyn Controller> {
        Box::new(
            ActuatorChannel::new(
                Skyhook {
                    c_sky_n_s_m: [C_SKY_N_S_M; 4],
                },
                FORCE_LIMIT_N,
                LAG_S,
                CONTROL_DT_S,
            )
            .unwrap(),
        )
    };
    let (twin, model) = closed_loops(&m, &terrain, &channel);
    for (name, t) in [("twin", &twin), ("model", &model)] {
        let peak = t.actuator_n.iter().flatten().fold(0.0f64, |a, u| a.max(u.abs()));
        println!("{name}: peak actuator force {peak:.1} N (limit {FORCE_LIMIT_N} N)");
        assert!(peak <= FORCE_LIMIT_N && peak > 0.9 * FORCE_LIMIT_N, "{name}: {peak}");
    }
    let e = error_over_peak(&twin, &model);
    assert!(e < CLOSED_LOOP_TOLERANCE, "saturated skyhook: {e:e}");
    let (pt, pm) = (power(&m, &twin), power(&m, &model));
    for w in 0..4 {
        println!(
            "wheel {w}: mean power twin {:.3} / model {:.3} W, peak {:.1} / {:.1} W, regenerative share {:.3} / {:.3}",
            pt[w].mean_w, pm[w].mean_w, pt[w].peak_w, pm[w].peak_w, pt[w].regenerative_share, pm[w].regenerative_share
        );
        assert!((0.0..=1.0).contains(&pm[w].regenerative_share));
    }
    // The bumped corner: the actuator works hardest there.
    let rel = (pt[0].mean_w - pm[0].mean_w).abs() / pm[0].mean_w.abs();
    assert!(rel < POWER_TOLERANCE, "mean power, front right: {rel:e}");
}

#[test]
fn a_control_rate_above_the_step_rate_is_refused_by_both_models() {
    let m = machine();
    let config = TwinConfig::default();
    let twin = simulate_seven_dof_closed_loop(
        &m,
        &Terrain::Flat,
        SevenDofInitial::REST,
        0.1,
        &config,
        &mut Passive,
        5e-5,
    );
    match twin {
        Err(TwinError::InvalidConfig { key, .. }) => assert_eq!(key, "control_dt_s"),
        other => panic!("{:?}", other.map(|_| ())),
    }
    let model = seven_dof_closed_loop_response(
        &m,
        m.suspension.as_ref().unwrap(),
        &Terrain::Flat,
        &mut Passive,
        1.5e-4,
        SevenDofState {
            q: [0.0; 7],
            qd: [0.0; 7],
        },
        0.1,
        config.dt_s,
    );
    match model {
        Err(ModelError::Invalid { key, reason }) => {
            assert_eq!(key, "control_dt_s");
            assert!(reason.contains("whole number"), "{reason}");
        }
        other => panic!("{:?}", other.map(|_| ())),
    }
}
