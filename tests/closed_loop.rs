//! The actuator channel in feedback: a controller (`ridecheck_control::Controller`) closes the loop
//! on each model's own sensed state, the plant (`try_closed_loop_response_every`) and the twin
//! (`simulate_closed_loop`), one entry point per model for both machine files: on the paper's 3-DOF
//! machine (`validation/machines/mmt45.toml`) the actuator acts in parallel with each tire, between
//! the body corner and the road (the limit of a massless wheel); on the axle-suspension machine
//! (`mmt45-axle-suspension.toml`) between the body corner and its wheel. On both the passive
//! controller is the open-loop passive run to the bit, the two closed loops agree as the open loops
//! do, the classical laws do what they are for, and an impossible control period is refused by
//! both models. The actuator's saturation, lag and power, and the sensed accelerations, are checked
//! on the axle machine; the actuator trace (held command, extension rate) on the paper's.

use ridecheck_control::{
    ActuatorChannel, ActuatorPower, ActuatorTrace, Controller, Groundhook, Passive, Sensed, Skyhook,
};
use ridecheck_machine::{InitialState, Machine, Terrain, TerrainSpec, Trace, Track, Wheel};
use ridecheck_model::{ModelError, Variant, try_closed_loop_response_every, try_response_every};
use ridecheck_twin::{TireModel, TwinConfig, TwinError, TwinRun, simulate, simulate_closed_loop};

use crate::twin_vs_model::{difference_over_peak, machine_file, q_rows, show};

/// The machine files of both kinds: the paper's machine (3-DOF) and the axle-suspension machine
/// (7-DOF).
const MACHINES: [&str; 2] = ["mmt45.toml", AXLE_MACHINE];

/// The machine file with an axle suspension, for what only wheels have.
const AXLE_MACHINE: &str = "mmt45-axle-suspension.toml";

/// The default control period: 1 kHz, a common rate of suspension controllers, ten twin steps.
const CONTROL_DT_S: f64 = 1e-3;

/// Twin against model in closed loop on a 0.02 m bump (a tenth of the paper's: the linear regime,
/// so that the agreement measures the loop, not the geometry), largest error over peak of any
/// coordinate. On the axle machine: measured 3.1e-4 (skyhook, pitch) and 3.8e-4 (groundhook,
/// heave); on the paper's 0.2 m bump the same comparison gives 3.5e-2 (skyhook, the rear-left
/// wheel, whose peak is small) and 7.7e-3 on the body: a hundred times more for ten times the bump,
/// the twin's exact geometry (second order in the amplitude), made larger beside the response
/// skyhook has shrunk. On the paper's machine: measured 6.4e-6 (skyhook, roll; heave and pitch
/// 1.3e-6): the rigid body on its four tire joints is the twin's most accurate world (no suspension
/// joint between two dynamic bodies).
const CLOSED_LOOP_TOLERANCE: f64 = 1e-3;

/// The actuator forces of the two closed loops, largest difference over the largest force: the
/// forces follow the motion, so they agree as it does (CLOSED_LOOP_TOLERANCE) but for the control
/// instants, at which a force jumps and a difference of the sensed state shows whole.
const FORCE_TOLERANCE: f64 = 1e-2;

/// A force that shows the law acts, N: a tenth of the saturated skyhook's FORCE_LIMIT_N.
const VISIBLE_FORCE_N: f64 = 100.0;

/// The bump of the closed-loop comparison, m.
const SMALL_BUMP_M: f64 = 0.02;

/// The skyhook damper, N s/m per corner: about the passive damper's 5.8e3 three times over, a usual
/// choice (the body's heave then has zeta about 0.9 on its own).
const C_SKY_N_S_M: f64 = 2e4;

/// The groundhook damper, N s/m per wheel: the passive one's.
const C_GROUND_N_S_M: f64 = 5.8e3;

fn bump(m: &Machine) -> Terrain {
    TerrainSpec::paper_bump(SMALL_BUMP_M, Track::Right).resolve(m).unwrap()
}

fn skyhook() -> Box<dyn Controller> {
    Box::new(Skyhook {
        c_sky_n_s_m: [C_SKY_N_S_M; 4],
    })
}

fn groundhook() -> Box<dyn Controller> {
    Box::new(Groundhook {
        c_ground_n_s_m: [C_GROUND_N_S_M; 4],
    })
}

/// The twin's and the model's closed loops of one case from `initial`, 1 s, at the twin's step,
/// sampled every `config.sample_every` steps, each with its actuator trace.
fn closed_loops_from(
    m: &Machine,
    terrain: &Terrain,
    initial: InitialState,
    config: &TwinConfig,
    controller: &dyn Fn() -> Box<dyn Controller>,
) -> ((TwinRun, ActuatorTrace), (Trace, ActuatorTrace)) {
    let twin = simulate_closed_loop(m, terrain, initial, 1.0, config, controller().as_mut(), CONTROL_DT_S).unwrap();
    let model = try_closed_loop_response_every(
        m,
        terrain,
        controller().as_mut(),
        CONTROL_DT_S,
        initial,
        1.0,
        config.dt_s,
        config.sample_every,
    )
    .unwrap();
    (twin, model)
}

/// The twin's and the model's traces of the closed loop from rest at the default settings.
fn closed_loops(m: &Machine, terrain: &Terrain, controller: &dyn Fn() -> Box<dyn Controller>) -> (Trace, Trace) {
    let ((twin, _), (model, _)) = closed_loops_from(m, terrain, InitialState::REST, &TwinConfig::default(), controller);
    (twin.trace, model)
}

/// Largest |twin - model| over the model's peak of any coordinate of the machine (the body's q, and
/// with wheels the wheels' z_w), each printed.
fn error_over_peak(m: &Machine, case: &str, twin: &Trace, model: &Trace) -> f64 {
    assert_eq!(twin.len(), model.len());
    let (twin, model) = (q_rows(twin), q_rows(model));
    let each = difference_over_peak(&twin, &model, &model);
    println!("  {}", show(m, case, &each));
    each.into_iter().fold(0.0, f64::max)
}

fn rms(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x * x, n + 1));
    (s / n as f64).sqrt()
}

/// The passive controller's closed loop is the open-loop passive run to the bit, in both models, on
/// both machines: with linear tires sampled every step and every 10th, and with unilateral tires;
/// its actuator trace is one zero force per sample.
#[test]
fn the_passive_controller_is_the_passive_run_to_the_bit() {
    for file in MACHINES {
        let m = machine_file(file);
        assert_eq!(m.suspension.is_some(), file == AXLE_MACHINE, "{file}");
        let terrain = bump(&m);
        for (tires, every) in [
            (TireModel::Linear, 1),
            (TireModel::Linear, 10),
            (TireModel::Unilateral, 10),
        ] {
            let case = format!("{file}, {tires:?} tires, every {every}");
            let config = TwinConfig {
                tires,
                sample_every: every,
                ..TwinConfig::default()
            };
            let ((twin, twin_u), (model, model_u)) =
                closed_loops_from(&m, &terrain, InitialState::REST, &config, &|| Box::new(Passive));
            let open_twin = simulate(&m, &terrain, InitialState::REST, 1.0, &config).unwrap();
            assert!(
                twin == open_twin,
                "{case}: the passive closed loop is not the open loop"
            );
            let open_model = try_response_every(
                &m,
                Variant::Derived,
                &terrain,
                InitialState::REST,
                1.0,
                config.dt_s,
                every,
            )
            .unwrap();
            assert_eq!(model, open_model, "{case}");
            assert_eq!(model.len(), twin.trace.len(), "{case}");
            for u in [&twin_u, &model_u] {
                assert_eq!(u.len(), twin.trace.len(), "{case}");
                assert!(u.force_n.iter().all(|f| *f == [0.0; 4]), "{case}");
            }
        }
    }
}

/// On both machines the closed loops of twin and model agree within CLOSED_LOOP_TOLERANCE, their
/// forces within FORCE_TOLERANCE, and skyhook calms the heave in both; on the paper's stiff tires the
/// unilateral twin agrees until a tire would pull, and one lifts off; with wheels, groundhook agrees
/// too and damps the wheel hop.
#[test]
fn the_closed_loops_agree_and_the_laws_do_what_they_are_for() {
    for file in MACHINES {
        let m = machine_file(file);
        let terrain = bump(&m);
        let config = TwinConfig::default();
        let ((passive_twin, _), (passive_model, _)) =
            closed_loops_from(&m, &terrain, InitialState::REST, &config, &|| Box::new(Passive));
        let sky = closed_loops_from(&m, &terrain, InitialState::REST, &config, &skyhook);
        let mut laws = vec![("skyhook", &sky)];
        let ground;
        if m.suspension.is_some() {
            ground = closed_loops_from(&m, &terrain, InitialState::REST, &config, &groundhook);
            laws.push(("groundhook", &ground));
        }
        for (name, ((twin, twin_u), (model, model_u))) in laws {
            let case = format!("{file}, {name}");
            let e = error_over_peak(&m, &case, &twin.trace, model);
            println!("{case}: twin vs model, closed loop, error over peak {e:.2e}");
            assert!(e < CLOSED_LOOP_TOLERANCE, "{case}: {e:e}");
            assert!(
                twin_u
                    .force_n
                    .iter()
                    .any(|u| u.iter().any(|&x| x.abs() > VISIBLE_FORCE_N)),
                "{case}: no force"
            );
            if m.suspension.is_some() {
                assert!(
                    twin.trace
                        .wheels
                        .iter()
                        .any(|w| w.actuator_n.iter().any(|&x| x.abs() > VISIBLE_FORCE_N)),
                    "{case}: no force in the wheels' trace"
                );
            }
            // The forces agree as the motion does (the largest difference over the largest force).
            let peak_u = model_u.force_n.iter().flatten().fold(0.0f64, |a, u| a.max(u.abs()));
            let du = twin_u
                .force_n
                .iter()
                .flatten()
                .zip(model_u.force_n.iter().flatten())
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            println!(
                "{case}: actuator force, twin vs model, {:.2e} of the peak {peak_u:.1} N",
                du / peak_u
            );
            assert!(du / peak_u < FORCE_TOLERANCE, "{case}: {:e}", du / peak_u);
        }
        // Skyhook calms the body: RMS heave velocity below the passive's.
        let ((sky_twin, _), (sky_model, _)) = &sky;
        let heave_vel = |t: &Trace| rms(t.qd.iter().map(|v| v[0]));
        let heave_acc = |t: &Trace| rms(t.qdd.iter().map(|a| a[0]));
        for (model, sky, passive) in [
            ("twin", &sky_twin.trace, &passive_twin.trace),
            ("model", sky_model, &passive_model),
        ] {
            println!(
                "{file}, {model}: RMS heave velocity passive {:.5} / skyhook {:.5} m/s ({:.1} % less), RMS z'' {:.4} / {:.4} m/s^2",
                heave_vel(passive),
                heave_vel(sky),
                100.0 * (1.0 - heave_vel(sky) / heave_vel(passive)),
                heave_acc(passive),
                heave_acc(sky)
            );
            assert!(heave_vel(sky) < 0.8 * heave_vel(passive), "{file}, {model}");
        }
        if m.suspension.is_none() {
            unilateral_tires_agree_until_the_first_pull(&m, &terrain, sky_model);
        } else {
            groundhook_damps_the_wheel_hop(&m);
        }
    }
}

/// Unilateral tires: the stiff tires of the paper's machine (k 0.02 m = 50 kN against a static
/// load of 9.8 kN) lift off even on the small bump, so the closed loop is the linear model's only
/// until the linear tire force first turns negative; after that the twin's tires carry no pull.
fn unilateral_tires_agree_until_the_first_pull(m: &Machine, terrain: &Terrain, sky_model: &Trace) {
    let unilateral = TwinConfig {
        tires: TireModel::Unilateral,
        ..TwinConfig::default()
    };
    let (uni, uni_u) = simulate_closed_loop(
        m,
        terrain,
        InitialState::REST,
        1.0,
        &unilateral,
        skyhook().as_mut(),
        CONTROL_DT_S,
    )
    .unwrap();
    assert_eq!(uni_u.len(), uni.trace.len());
    assert!(uni.trace.tire_force_n.iter().flatten().all(|&f| f >= 0.0));
    let contact = sky_model
        .tire_force_n
        .iter()
        .position(|f| f.iter().any(|&x| x < 0.0))
        .expect("the linear tire pulls on this bump");
    let window = |t: &Trace| Trace {
        q: t.q[..contact].to_vec(),
        ..Trace::default()
    };
    let e = error_over_peak(m, "unilateral tires, skyhook", &window(&uni.trace), &window(sky_model));
    println!(
        "3-DOF skyhook, unilateral tires: twin vs linear model {e:.2e} until the first pull at t = {:.4} s",
        sky_model.t_s[contact]
    );
    assert!(e < CLOSED_LOOP_TOLERANCE, "{e:e}");
    assert!(
        uni.trace.tire_force_n.iter().flatten().any(|&f| f == 0.0),
        "a tire lifts off"
    );
}

/// Groundhook damps the wheel hop: after a kick of the front-right wheel (0.3 m/s, flat road), its
/// RMS velocity over the run is below the passive's, in both models.
fn groundhook_damps_the_wheel_hop(m: &Machine) {
    let kick = InitialState {
        wheel_qd_m_s: [0.3, 0.0, 0.0, 0.0],
        ..InitialState::REST
    };
    let config = TwinConfig::default();
    let ((passive_twin, _), (passive_model, _)) =
        closed_loops_from(m, &Terrain::Flat, kick, &config, &|| Box::new(Passive));
    let ((ground_twin, _), (ground_model, _)) = closed_loops_from(m, &Terrain::Flat, kick, &config, &groundhook);
    let wheel_vel = |t: &Trace| rms(t.wheels.iter().map(|w| w.zd_m_s[0]));
    for (model, g, passive) in [
        ("twin", &ground_twin.trace, &passive_twin.trace),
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
fn power(m: &Machine, t: &Trace) -> [ActuatorPower; 4] {
    Wheel::ALL.map(|w| {
        let (i, b) = (w.index(), m.corner_row(w));
        let rate =
            t.qd.iter()
                .zip(&t.wheels)
                .map(move |(v, wh)| b[0] * v[0] + b[1] * v[1] + b[2] * v[2] - wh.zd_m_s[i]);
        ActuatorPower::of(t.wheels.iter().map(move |wh| wh.actuator_n[i]), rate)
    })
}

#[test]
fn a_saturated_lagging_actuator_holds_its_limit_in_both_models_and_its_power_agrees() {
    let m = machine_file(AXLE_MACHINE);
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
        let peak = t
            .wheels
            .iter()
            .flat_map(|w| w.actuator_n)
            .fold(0.0f64, |a, u| a.max(u.abs()));
        println!("{name}: peak actuator force {peak:.1} N (limit {FORCE_LIMIT_N} N)");
        assert!(peak <= FORCE_LIMIT_N && peak > 0.9 * FORCE_LIMIT_N, "{name}: {peak}");
    }
    let e = error_over_peak(&m, "saturated skyhook", &twin, &model);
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

/// A control period that is no whole number of steps, or shorter than one, is refused by both models
/// on both machines, naming its key.
#[test]
fn a_control_rate_above_the_step_rate_is_refused_by_both_models() {
    for file in MACHINES {
        let m = machine_file(file);
        let config = TwinConfig::default();
        let twin = simulate_closed_loop(&m, &Terrain::Flat, InitialState::REST, 0.1, &config, &mut Passive, 5e-5);
        match twin {
            Err(TwinError::InvalidConfig { key, .. }) => assert_eq!(key, "control_dt_s", "{file}"),
            other => panic!("{file}: {:?}", other.map(|_| ())),
        }
        for control_dt_s in [5e-5, 1.5e-4] {
            let model = try_closed_loop_response_every(
                &m,
                &Terrain::Flat,
                &mut Passive,
                control_dt_s,
                InitialState::REST,
                0.1,
                config.dt_s,
                1,
            );
            match model {
                Err(ModelError::Invalid { key, reason }) => {
                    assert_eq!(key, "control_dt_s", "{file}");
                    assert!(reason.contains("whole number"), "{file}: {reason}");
                }
                other => panic!("{file}: {:?}", other.map(|_| ())),
            }
        }
    }
}

/// A skyhook that records every force it commands.
struct Recording {
    law: Skyhook,
    commanded: Vec<[f64; 4]>,
}

impl Controller for Recording {
    fn name(&self) -> &str {
        "recording"
    }
    fn force_n(&mut self, s: &Sensed) -> [f64; 4] {
        let u = self.law.force_n(s);
        self.commanded.push(u);
        u
    }
}

#[test]
fn three_dof_actuator_trace_is_the_held_command_and_the_deflection_rate() {
    let m = machine_file("mmt45.toml");
    let terrain = bump(&m);
    // Control every 10 steps (1 kHz), samples every 5 (one sample in two is inside a period).
    let config = TwinConfig {
        sample_every: 5,
        ..TwinConfig::default()
    };
    let every = 5;
    let period = 10;
    let mut twin_law = Recording {
        law: Skyhook {
            c_sky_n_s_m: [C_SKY_N_S_M; 4],
        },
        commanded: Vec::new(),
    };
    let mut model_law = Recording {
        law: twin_law.law,
        commanded: Vec::new(),
    };
    let (twin, twin_u) = simulate_closed_loop(
        &m,
        &terrain,
        InitialState::REST,
        0.5,
        &config,
        &mut twin_law,
        CONTROL_DT_S,
    )
    .unwrap();
    let (model, model_u) = try_closed_loop_response_every(
        &m,
        &terrain,
        &mut model_law,
        CONTROL_DT_S,
        InitialState::REST,
        0.5,
        config.dt_s,
        every,
    )
    .unwrap();
    let steps = 5000;
    for (name, law, u, len) in [
        ("twin", &twin_law, &twin_u, twin.trace.len()),
        ("model", &model_law, &model_u, model.len()),
    ] {
        assert_eq!(law.commanded.len(), steps / period + 1, "{name}: one call per period");
        assert_eq!(u.len(), len, "{name}");
        assert_eq!(u.extension_rate_m_s.len(), len, "{name}");
        for (k, f) in u.force_n.iter().enumerate() {
            assert_eq!(*f, law.commanded[k * every / period], "{name}: sample {k}");
        }
    }
    // The extension rate is the tire deflection rate delta' = b_i . q' - z_r' (eq. 2's rows b_i):
    // on the model that of the trace's own q' and the road's rate, exactly.
    let rows = Wheel::ALL.map(|w| m.corner_row(w));
    for (k, qd) in model.qd.iter().enumerate() {
        let zd = terrain.wheel_rates_m_s(&m, model.t_s[k]);
        for i in 0..4 {
            let corner = rows[i][0] * qd[0] + rows[i][1] * qd[1] + rows[i][2] * qd[2];
            assert_eq!(
                model_u.extension_rate_m_s[k][i],
                corner - zd[i],
                "sample {k}, wheel {i}"
            );
        }
    }
    // On the twin the same with its own road rate, the secant over the step before the sample
    // (`TwinSample::road_rate_m_s`): against the model's q' less the terrain's secant, within the
    // loops' agreement (its exact corner velocity; the field's heights).
    let dt = config.dt_s;
    let secant = |t: f64| -> [f64; 4] {
        if t == 0.0 {
            return [0.0; 4];
        }
        let (a, b) = (terrain.wheel_heights_m(&m, t), terrain.wheel_heights_m(&m, t - dt));
        std::array::from_fn(|i| (a[i] - b[i]) / dt)
    };
    let (mut diff, mut peak) = (0.0f64, 0.0f64);
    for (k, qd) in model.qd.iter().enumerate() {
        let road = secant(model.t_s[k]);
        for i in 0..4 {
            let corner = rows[i][0] * qd[0] + rows[i][1] * qd[1] + rows[i][2] * qd[2];
            let expect = corner - road[i];
            diff = diff.max((twin_u.extension_rate_m_s[k][i] - expect).abs());
            peak = peak.max(expect.abs());
        }
    }
    println!(
        "3-DOF extension rate, twin vs model: {:.2e} of the peak {peak:.4} m/s",
        diff / peak
    );
    assert!(diff / peak < 1e-2, "{:e}", diff / peak);
    // Signs: the bump lifts the front-right corner's tire, compressing it (s' < 0, corner and road
    // closing), then the corner rises from the road (s' > 0). The skyhook pulls a rising corner down
    // (u < 0 draws corner and road together); the power u s' is printed.
    for (name, trace, u) in [("twin", &twin.trace, &twin_u), ("model", &model, &model_u)] {
        let (mut closing, mut opening) = (false, false);
        for (k, (f, v)) in u.force_n.iter().zip(&u.extension_rate_m_s).enumerate() {
            closing |= v[0] < -1e-3;
            opening |= v[0] > 1e-3;
            let corner = rows[0][0] * trace.qd[k][0] + rows[0][1] * trace.qd[k][1] + rows[0][2] * trace.qd[k][2];
            if corner.abs() > 1e-3 && k % (period / every) == 0 {
                // At a control instant the force is -c_sky times the corner velocity.
                assert!(f[0] * corner < 0.0, "{name}: sample {k}: u {} v {corner}", f[0]);
            }
        }
        assert!(closing && opening, "{name}");
        let p = u.power();
        println!(
            "3-DOF {name}: front-right actuator mean power {:.3} W, peak {:.1} W, regenerative share {:.3}",
            p[0].mean_w, p[0].peak_w, p[0].regenerative_share
        );
    }
}

/// A law that records what it senses (and pushes with skyhook, so that the forces jump).
struct Recorder {
    sky: Skyhook,
    seen: std::rc::Rc<std::cell::RefCell<Vec<Sensed>>>,
}

impl Controller for Recorder {
    fn name(&self) -> &str {
        "recorder"
    }
    fn force_n(&mut self, s: &Sensed) -> [f64; 4] {
        self.seen.borrow_mut().push(*s);
        self.sky.force_n(s)
    }
}

/// Sensed accelerations against each other, corner by corner: measured 5.9e-5 of the largest on
/// the 0.02 m bump with skyhook (the twin's and the model's, each the backward difference of its
/// own q' over the step before the control instant); as CLOSED_LOOP_TOLERANCE.
const SENSED_ACCEL_TOLERANCE: f64 = 1e-3;

#[test]
fn both_models_sense_the_same_accelerations() {
    let m = machine_file(AXLE_MACHINE);
    let terrain = bump(&m);
    let record = || {
        let seen = std::rc::Rc::new(std::cell::RefCell::new(Vec::new()));
        let law = Recorder {
            sky: Skyhook {
                c_sky_n_s_m: [C_SKY_N_S_M; 4],
            },
            seen: seen.clone(),
        };
        (law, seen)
    };
    let (mut twin_law, twin_seen) = record();
    let (mut model_law, model_seen) = record();
    let config = TwinConfig::default();
    simulate_closed_loop(
        &m,
        &terrain,
        InitialState::default(),
        1.0,
        &config,
        &mut twin_law,
        CONTROL_DT_S,
    )
    .unwrap();
    try_closed_loop_response_every(
        &m,
        &terrain,
        &mut model_law,
        CONTROL_DT_S,
        InitialState::default(),
        1.0,
        config.dt_s,
        1,
    )
    .unwrap();
    let (twin, model) = (twin_seen.borrow(), model_seen.borrow());
    assert_eq!(twin.len(), model.len());
    // The first instant has no step before it.
    assert_eq!(model[0].qdd, [0.0; 7]);
    let peak = model
        .iter()
        .flat_map(|s| s.corner_az_m_s2)
        .fold(0.0f64, |a, x| a.max(x.abs()));
    let err = twin
        .iter()
        .zip(model.iter())
        .flat_map(|(a, b)| (0..4).map(move |w| (a.corner_az_m_s2[w] - b.corner_az_m_s2[w]).abs()))
        .fold(0.0f64, f64::max);
    println!(
        "sensed corner accelerations: largest {peak:.4} m/s^2, twin - model {:.2e} of it",
        err / peak
    );
    assert!(peak > 0.1, "the bump accelerates the corners: {peak}");
    assert!(err / peak < SENSED_ACCEL_TOLERANCE, "{}", err / peak);
    // The wheels' accelerations are the fourth to seventh of q''.
    let k = model.len() / 2;
    assert_eq!(
        model[k].wheel_az_m_s2,
        [model[k].qdd[3], model[k].qdd[4], model[k].qdd[5], model[k].qdd[6]]
    );
}
