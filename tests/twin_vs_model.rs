//! The rapier twin against the exact analytic model, on both machine files: the paper's 3-DOF
//! machine (`validation/machines/mmt45.toml`) and the 7-DOF machine with axle suspension
//! (`mmt45-axle-suspension.toml`), each `ridecheck_twin::simulate` against
//! `ridecheck_model::response` (Variant::Derived), which build the one world and the one plant of
//! either machine file.
//!
//! The twin is a rigid body stepped by rapier on spring-damper joints (with a suspension, on four
//! dynamic wheels sliding along the chassis); the model is the linear system of eq. (2)-(8) (and
//! `docs/seven-dof.md`) solved exactly. At the default step they must agree within [`ACCURACY`] of
//! the peak response, per coordinate, on the free vibration from the body velocities of Fig. 2
//! (both machines; the paper's also with c = 0), on a small half-sine bump under the front-right
//! wheel, and for a machine whose centre of mass is off the middle of the wheelbase (heave and
//! pitch coupled).
//!
//! On the paper's own 0.2 m bump they differ by more, and must: the twin's geometry is exact (the
//! corner rises by x sin th1 - y sin th2 cos th1, the springs act at the rotated corners, a
//! suspension slides along the tilted chassis z axis), the model is its linearization. The test
//! `paper_bump_difference_is_the_exact_geometry` shows it on both machines: the twin-model
//! difference is that of an exact-geometry reference with the model's forces
//! (`exact_geometry`), it does not move when the step shrinks, and on the paper's machine it
//! falls as the square of the bump height.
//!
//! A kink of the road (a jump of its slope: the start of the forced sine, both ends of a bump) must
//! not give a one-step spike of acceleration (`road_kinks_give_no_acceleration_spike`). The tests
//! of the suspension alone (held actuator forces) are in `twin7_vs_model.rs`; the rest of either
//! machine under gravity (`the_twin_rests_in_static_equilibrium`) and the second-order convergence
//! of the compensated joints (`compensation_makes_the_twin_second_order`) are here.

use ridecheck_machine::{Coord, InitialState, Machine, Terrain, TerrainSpec, Trace, Track};
use ridecheck_model::{Variant, response};
use ridecheck_twin::{TwinConfig, simulate};

use crate::exact_geometry::exact_geometry_response;
use crate::util::root;

/// The harness's accuracy target (0.1 %): largest error over largest response, per coordinate.
pub const ACCURACY: f64 = 1e-3;

/// Length of every comparison, s.
const DURATION_S: f64 = 2.0;

/// The machine files of both kinds: the paper's machine (3-DOF) and the axle-suspension machine
/// (7-DOF), with the length of their bump runs, s (the 7-DOF bump is measured over 1 s: the rear
/// wheels are over the bump by 0.93 s).
const MACHINES: [(&str, f64); 2] = [("mmt45.toml", DURATION_S), ("mmt45-axle-suspension.toml", 1.0)];

/// A machine file of `validation/machines`.
pub fn machine_file(name: &str) -> Machine {
    Machine::load(&root().join("validation/machines").join(name)).expect("the machine file loads")
}

/// Names of the coordinates of a machine (3 or 7), for the messages.
pub fn coordinate_names(m: &Machine) -> &'static [&'static str] {
    const NAMES: [&str; 7] = ["z", "th1", "th2", "z_fd", "z_fs", "z_sd", "z_ss"];
    if m.suspension.is_some() { &NAMES } else { &NAMES[..3] }
}

/// The coordinates of each sample of a trace: the body's q, then (with wheels) the wheels' z_w.
pub fn q_rows(t: &Trace) -> Vec<Vec<f64>> {
    if t.has_wheels() {
        t.q.iter()
            .zip(&t.wheels)
            .map(|(b, w)| b.iter().chain(&w.z_m).copied().collect())
            .collect()
    } else {
        t.q.iter().map(|q| q.to_vec()).collect()
    }
}

/// The twin's and the model's traces of either machine from body velocities `body_qd`
/// (everything else at rest), sampled every twin step.
fn runs(m: &Machine, terrain: &Terrain, body_qd: [f64; 3], duration_s: f64, config: &TwinConfig) -> (Trace, Trace) {
    let initial = InitialState {
        qd: body_qd,
        ..InitialState::REST
    };
    runs_from(m, terrain, initial, duration_s, config)
}

/// The twin's and the model's traces of either machine from `initial`, sampled every twin step.
fn runs_from(
    m: &Machine,
    terrain: &Terrain,
    initial: InitialState,
    duration_s: f64,
    config: &TwinConfig,
) -> (Trace, Trace) {
    let twin = simulate(m, terrain, initial, duration_s, config).expect("valid twin run");
    let model = response(m, Variant::Derived, terrain, initial, duration_s, config.dt_s);
    (twin.trace, model)
}

/// Largest |a - b| over the largest |reference| for each coordinate of rows of q.
pub fn difference_over_peak(a: &[Vec<f64>], b: &[Vec<f64>], reference: &[Vec<f64>]) -> Vec<f64> {
    assert!(
        a.len() == b.len() && b.len() == reference.len(),
        "the traces share their sample times"
    );
    let n = reference[0].len();
    (0..n)
        .map(|i| {
            let err = a.iter().zip(b).fold(0.0f64, |e, (x, y)| e.max((x[i] - y[i]).abs()));
            let peak = reference.iter().fold(0.0f64, |p, r| p.max(r[i].abs()));
            err / peak
        })
        .collect()
}

/// Twin against model on one case of either machine: largest error over peak per coordinate.
pub fn twin_error_over_peak(
    m: &Machine,
    terrain: &Terrain,
    body_qd: [f64; 3],
    duration_s: f64,
    config: &TwinConfig,
) -> Vec<f64> {
    let (twin, model) = runs(m, terrain, body_qd, duration_s, config);
    let (twin, model) = (q_rows(&twin), q_rows(&model));
    difference_over_peak(&twin, &model, &model)
}

/// "case: error / peak z 1.2e-4, th1 ..." for the coordinates of `m`.
pub fn show(m: &Machine, case: &str, e: &[f64]) -> String {
    let parts: Vec<String> = coordinate_names(m)
        .iter()
        .zip(e)
        .map(|(n, x)| format!("{n} {x:.2e}"))
        .collect();
    format!("{case}: error / peak {}", parts.join(", "))
}

/// Asserts every coordinate's error over peak below `tolerance`.
pub fn assert_each_below(m: &Machine, case: &str, e: &[f64], tolerance: f64) {
    println!("{}", show(m, case, e));
    for (name, &x) in coordinate_names(m).iter().zip(e) {
        assert!(x < tolerance, "{case}: {name} error / peak {x:.3e} >= {tolerance:.0e}");
    }
}

/// Twin and model of the paper's machine (or another without suspension) on the same case, from
/// the body velocities of `initial`, both sampled every twin step.
fn compare(machine: &Machine, terrain: &Terrain, initial: InitialState, config: &TwinConfig) -> Vec<f64> {
    assert_eq!(initial.q, [0.0; 3], "the cases start at the rest position");
    twin_error_over_peak(machine, terrain, initial.qd, DURATION_S, config)
}

fn front_right_bump(machine: &Machine, height_m: f64) -> Terrain {
    TerrainSpec::paper_bump(height_m, Track::Right)
        .resolve(machine)
        .expect("the machine moves")
}

fn assert_within(case: &str, e: Vec<f64>, tolerance: f64) {
    assert_each_below(&Machine::paper_mmt45(), case, &e, tolerance);
}

/// The free vibration from the body's initial velocities of Fig. 2 (0.1 m/s, 0.1 rad/s, 0.1 rad/s;
/// the wheels at rest), 2 s, on both machines, and on the paper's also undamped (c = 0): within the
/// accuracy target (measured on the 7-DOF machine 4.5e-4, roll).
#[test]
fn free_vibration_of_fig2_matches_the_model() {
    let config = TwinConfig::default();
    for (file, _) in MACHINES {
        let damped = machine_file(file);
        let mut cases = vec![damped.clone()];
        if damped.suspension.is_none() {
            cases.insert(0, Machine { c_n_s_m: 0.0, ..damped });
        }
        for m in cases {
            let e = twin_error_over_peak(&m, &Terrain::Flat, InitialState::PAPER_FIG2.qd, DURATION_S, &config);
            assert_each_below(&m, &format!("{file}: Fig. 2, c = {}", m.c_n_s_m), &e, ACCURACY);
        }
    }
}

/// Drift of the paper's machine at rest over 1 s, absolute (m, rad): static equilibrium is exact up
/// to the Gauss-Seidel sweep over four implicit dampers, which leaves motion of order g h^2 c / m_eff
/// per step: nanometres.
const REST_DRIFT: f64 = 1e-8;

/// Drift of the machine with wheels at rest over 1 s, absolute (m, rad): the sweep over the tire and
/// suspension joints between two dynamic bodies leaves a residual of order 1e-8 per step (measured
/// 1e-7 rad pitch over 0.2 s at dt 1e-4 s, falling as dt^2); 1e-6 is a thousandth of the free
/// vibration's millimetre and milliradian amplitudes.
const REST_DRIFT_WHEELED: f64 = 1e-6;

/// Static forces at rest, relative to the static load, at the end of the run (both machines) and at
/// every sample on the paper's machine: the drift above times a stiffness (measured 4.3e-7 at worst
/// on the paper's machine, 7.2e-7 at the end with wheels).
const STATIC_FORCE_RELATIVE: f64 = 1e-6;

/// The same at every sample of the machine with wheels: the tire and suspension joints between two
/// dynamic bodies settle over the first steps (measured 2.2e-6; 1e-6 is passed at 4 ms).
const STATIC_FORCE_RELATIVE_WHEELED: f64 = 1e-5;

/// At rest on flat ground the twin of either machine holds its static equilibrium for 1 s: every
/// coordinate (with wheels, the wheels' too) within its drift bound, and each tire carries its
/// corner's static load (with wheels, plus its wheel's weight) and each suspension the corner's share
/// of the body, at every sample and, settled, at the end.
#[test]
fn the_twin_rests_in_static_equilibrium() {
    for (file, _) in MACHINES {
        let m = machine_file(file);
        let run = simulate(&m, &Terrain::Flat, InitialState::REST, 1.0, &TwinConfig::default())
            .expect("valid twin run")
            .trace;
        let drift = q_rows(&run).iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
        let (drift_bound, force_bound) = match m.suspension {
            None => (REST_DRIFT, STATIC_FORCE_RELATIVE),
            Some(_) => (REST_DRIFT_WHEELED, STATIC_FORCE_RELATIVE_WHEELED),
        };
        assert!(drift < drift_bound, "{file}: drift {drift:e}");
        // Relative deviations from the static loads of each sample: tires, then suspensions.
        let body = m.static_loads_n();
        let deviations: Vec<f64> = (0..run.len())
            .map(|k| {
                let mut worst = 0.0f64;
                for (i, w) in ridecheck_machine::Wheel::ALL.iter().enumerate() {
                    let wheel_weight = m.suspension.map_or(0.0, |s| s.of(*w).m_u_kg * m.g_m_s2);
                    let tire = body[i] + wheel_weight;
                    worst = worst.max((run.tire_force_n[k][i] - tire).abs() / tire);
                    if m.suspension.is_some() {
                        worst = worst.max((run.wheels[k].suspension_force_n[i] - body[i]).abs() / body[i]);
                    }
                }
                worst
            })
            .collect();
        let every = deviations.iter().copied().fold(0.0f64, f64::max);
        let last = *deviations.last().unwrap();
        println!(
            "{file}: at rest over 1 s, largest |q| {drift:.2e}, static forces off by {every:.2e} of the load (at the end {last:.2e})"
        );
        assert!(every < force_bound, "{file}: static forces off by {every:e}");
        assert!(
            last < STATIC_FORCE_RELATIVE,
            "{file}: static forces off by {last:e} at the end"
        );
    }
}

/// Heave (and with wheels the wheel hop) vibration, compensated joints: the error over peak must
/// fall at least this much per step ratio of 10/3 (second order gives 11; first order 3.3): the
/// compensated scheme is second order. Measured 11.1 and 9.0 per step on the paper's machine, 11.0,
/// 9.0 and 11.1 with wheels; the plain twin falls as first order (3.0 to 3.4).
const SECOND_ORDER_FALL: f64 = 6.0;

/// Compensation makes the twin second order, on both machine files: the free vibration from a heave
/// of 0.1 m/s (with wheels also a hop of -0.3 m/s), which has no rotation and so no geometric part,
/// 1 s against the model at dt 1e-3 to 3e-5 s; the compensated twin (motor damping c - k h and the
/// second-order repairs) errs less than the plain one (the engine adds k h to c) at every step, and
/// its error falls by SECOND_ORDER_FALL per step ratio of 10/3. The largest error over peak of the
/// moving coordinates: z, and with wheels the four z_w.
#[test]
fn compensation_makes_the_twin_second_order() {
    for (file, _) in MACHINES {
        let m = machine_file(file);
        let wheeled = m.suspension.is_some();
        let start = InitialState {
            q: [0.0; 3],
            qd: [0.1, 0.0, 0.0],
            wheel_q_m: [0.0; 4],
            wheel_qd_m_s: if wheeled { [-0.3; 4] } else { [0.0; 4] },
        };
        println!("{file}: heave (and hop) vibration, 1 s: largest error / peak of z (and the four wheels)");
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
                let (twin, model) = runs_from(&m, &Terrain::Flat, start, 1.0, &config);
                let (twin, model) = (q_rows(&twin), q_rows(&model));
                let e = difference_over_peak(&twin, &model, &model);
                // th1 and th2 stay at rest (l1 = l2, equal sides): no peak to measure against.
                e.iter()
                    .enumerate()
                    .filter(|(i, _)| *i == Coord::Heave.index() || *i >= 3)
                    .fold(0.0f64, |a, (_, x)| a.max(*x))
            };
            let (plain, compensated) = (run(false), run(true));
            println!("| {dt:e} | {plain:.2e} | {compensated:.2e} |");
            assert!(compensated < plain, "{file}, dt {dt}: {compensated:e} >= {plain:e}");
            if let Some(before) = last {
                assert!(
                    compensated * SECOND_ORDER_FALL < before,
                    "{file}, dt {dt}: {compensated:e} is not {SECOND_ORDER_FALL} times below {before:e}"
                );
            }
            last = Some(compensated);
        }
    }
}

#[test]
fn small_bump_under_the_front_right_wheel_matches_the_model() {
    let m = Machine::paper_mmt45();
    let e = compare(
        &m,
        &front_right_bump(&m, 0.02),
        InitialState::REST,
        &TwinConfig::default(),
    );
    assert_within("0.02 m bump, front right", e, ACCURACY);
    // The tire forces too (the twin's from its motor law at the sample, the model's from eq. 2),
    // except at the two samples around each kink of the profile, where the road's rate jumps: the
    // model takes the one-sided rate at the kink, the twin the secant of the step before it (one
    // sample of c x 0.22 m/s = 176 N there).
    let terrain = front_right_bump(&m, 0.02);
    let Terrain::Bump {
        start_x_m, length_m, ..
    } = terrain
    else {
        unreachable!()
    };
    let config = TwinConfig::default();
    let (twin, model) = rest_runs(&m, &terrain, DURATION_S, &config);
    for w in ridecheck_machine::Wheel::ALL {
        let kinks_s = [start_x_m, start_x_m + length_m].map(|x| (x - m.wheel_x_m(w)) / m.speed_m_s);
        let near_kink = |t: f64| kinks_s.iter().any(|k| (t - k).abs() < 1.5 * config.dt_s);
        let (mut err, mut peak) = (0.0f64, 0.0f64);
        for k in 0..twin.trace.len() {
            let b = model.dynamic_force_n(k)[w.index()];
            peak = peak.max(b.abs());
            if !near_kink(twin.trace.t_s[k]) {
                err = err.max((twin.trace.dynamic_force_n(k)[w.index()] - b).abs());
            }
        }
        assert!(
            err / peak < ACCURACY,
            "{}: dynamic force error / peak {:.3e}",
            w.name(),
            err / peak
        );
        println!("{}: dynamic force error / peak {:.2e}", w.name(), err / peak);
    }
}

#[test]
fn heave_and_pitch_couple_as_in_the_model_when_l1_differs_from_l2() {
    let m = Machine {
        l1_m: 1.5,
        l2_m: 2.5,
        ..Machine::paper_mmt45()
    };
    let config = TwinConfig::default();
    let e = compare(&m, &Terrain::Flat, InitialState::PAPER_FIG2, &config);
    assert_within("Fig. 2 start, l1 = 1.5 m, l2 = 2.5 m", e, ACCURACY);
    let e = compare(&m, &front_right_bump(&m, 0.02), InitialState::REST, &config);
    assert_within("0.02 m bump, l1 = 1.5 m, l2 = 2.5 m", e, ACCURACY);
    // A heave-only start must make the chassis pitch (in both).
    let heave_only = InitialState {
        q: [0.0; 3],
        qd: [0.1, 0.0, 0.0],
        ..InitialState::REST
    };
    let e = compare(&m, &Terrain::Flat, heave_only, &config);
    assert_within(
        "heave-only start, l1 = 1.5 m, l2 = 2.5 m",
        vec![e[0], e[1], 0.0],
        ACCURACY,
    );
}

/// Error over peak the twin may show against the model on the paper's 0.2 m bump, either machine:
/// the exact geometry's share (measured 1.65e-3, roll, on the paper's machine; 3.1e-3, the
/// front-left wheel, on the 7-DOF machine; the same at dt 3e-5 s).
const GEOMETRY_TOLERANCE: f64 = 5e-3;

/// How much the bump's error over peak may move between dt 1e-4 s and 3e-5 s, per coordinate: a
/// tenth of the accuracy target; measured <= 3.5e-5 (7-DOF pitch), so the difference is not
/// numerics (which would shrink some tenfold at second order).
const STEP_INDEPENDENCE: f64 = 1e-4;

/// What the exact-geometry reference may leave of the twin-model difference, per coordinate, over
/// the model's peak: the twin's own numerics and its heightfield; measured <= 2.9e-6 on the paper's
/// machine (pitch) and <= 7.2e-6 on the 7-DOF machine (the rear-left wheel), where the twin-model
/// difference reaches 1.66e-3 and 3.09e-3.
const GEOMETRY_RESIDUAL: f64 = 2e-5;

/// Share of the largest twin-model difference the reference may leave unexplained: measured 0.12 %
/// (paper's machine, roll) and 0.16 % (7-DOF, the front-left wheel).
const UNEXPLAINED_SHARE: f64 = 1e-2;

/// The paper's 0.2 m bump under the front-right wheel, on both machines: the twin differs from the
/// linear model by up to [`GEOMETRY_TOLERANCE`], beyond the accuracy target, and that difference
/// is the exact geometry: an exact-geometry reference with the model's forces
/// (`exact_geometry_response`: the exact rotation, and with a suspension the strut along the
/// tilted chassis z axis) differs from the model as the twin does, leaving the twin within
/// [`GEOMETRY_RESIDUAL`] of it; the difference does not move when the step shrinks 3.3 times; and
/// on the paper's machine it falls as the square of the bump height.
#[test]
fn paper_bump_difference_is_the_exact_geometry() {
    for (file, duration_s) in MACHINES {
        let m = machine_file(file);
        let bump = front_right_bump(&m, 0.2);
        let config = TwinConfig::default();
        let (twin, model) = runs(&m, &bump, [0.0; 3], duration_s, &config);
        let (twin, model) = (q_rows(&twin), q_rows(&model));
        let exact = exact_geometry_response(&m, &bump, duration_s, config.dt_s);
        let coarse = difference_over_peak(&twin, &model, &model);
        let geometry = difference_over_peak(&exact, &model, &model);
        let residual = difference_over_peak(&twin, &exact, &model);
        let fine_config = TwinConfig {
            dt_s: 3e-5,
            ..TwinConfig::default()
        };
        let fine = twin_error_over_peak(&m, &bump, [0.0; 3], duration_s, &fine_config);
        let half = twin_error_over_peak(&m, &front_right_bump(&m, 0.1), [0.0; 3], duration_s, &config);
        for (what, e) in [
            ("twin - model, dt 1e-4", &coarse),
            ("twin - model, dt 3e-5", &fine),
            ("twin - model, 0.1 m bump", &half),
            ("exact geometry - model", &geometry),
            ("twin - exact geometry", &residual),
        ] {
            println!("{}", show(&m, &format!("{file}, {what}"), e));
        }
        assert_each_below(&m, &format!("{file}: 0.2 m bump"), &coarse, GEOMETRY_TOLERANCE);
        let names = coordinate_names(&m);
        for (i, name) in names.iter().enumerate() {
            let moved = (coarse[i] - fine[i]).abs();
            assert!(
                moved < STEP_INDEPENDENCE,
                "{file}: {name} moved {moved:.2e} with the step"
            );
            assert!(
                residual[i] < GEOMETRY_RESIDUAL,
                "{file}: {name}: the twin is {:.2e} of peak from the exact geometry (twin - model {:.2e}, \
                 exact geometry - model {:.2e})",
                residual[i],
                coarse[i],
                geometry[i]
            );
        }
        // The geometry is material: the largest difference exceeds the accuracy target, and the
        // reference accounts for all of it but UNEXPLAINED_SHARE.
        let worst = (0..names.len())
            .max_by(|&a, &b| coarse[a].total_cmp(&coarse[b]))
            .unwrap();
        assert!(
            coarse[worst] > ACCURACY,
            "{file}: {} {:.2e}",
            names[worst],
            coarse[worst]
        );
        assert!(
            residual[worst] < UNEXPLAINED_SHARE * coarse[worst],
            "{file}: {} twin - model {:.2e}, twin - exact geometry {:.2e}",
            names[worst],
            coarse[worst],
            residual[worst]
        );
        if m.suspension.is_none() {
            for c in [Coord::Pitch, Coord::Roll] {
                let i = c.index();
                // It stays put as dt shrinks 3.3 times (numerics would shrink it ~10 times at second
                // order).
                const STAYS_PUT: f64 = 0.05;
                assert!(
                    (fine[i] / coarse[i] - 1.0).abs() < STAYS_PUT,
                    "{}: {:.3e} at dt 1e-4 vs {:.3e} at 3e-5",
                    c.name(),
                    coarse[i],
                    fine[i]
                );
                // It falls as the square of the height: halving the bump divides it by about 4 (the
                // leading nonlinearity of the geometry is cubic in the angles, sin th cos th, so the
                // difference over the peak goes as the angle squared). The numerics and the field
                // add a floor of about 1e-5 of peak that does not scale, which moves the ratio by up
                // to ~20 %.
                const SQUARE_LAW: std::ops::Range<f64> = 3.3..5.0;
                let ratio = coarse[i] / half[i];
                assert!(
                    SQUARE_LAW.contains(&ratio),
                    "{}: ratio {ratio:.2} for half the height",
                    c.name()
                );
            }
        }
    }
}

/// Relative agreement of the twin's peak |z''| with the model's: the tolerance the validate scenario
/// sensitivity-damping uses for peak_accel (validation/scenarios, 2e-3 relative).
const PEAK_ACCEL_TOLERANCE: f64 = 2e-3;

/// Window around each road kink, in steps (t - t_kink in (-BEFORE, AFTER) dt), left out of the
/// trace-wide z'' and force comparisons. The model takes the one-sided (post-kink) road rate and q''
/// at the kink; the twin's road rate is the secant of the step before the sample and its q'' a
/// central difference over two steps, so the samples whose difference spans the kink differ by up
/// to half the jump; the road's centring impulse c (h/2) (jump) lies in the kink's step (or the
/// two steps of the road's second difference when the kink falls between samples), whose mean
/// acceleration the next sample's velocity correction uses: q'' two samples after an on-sample
/// kink is off by about (h / 4 dt) (jump / 8), 0.8 % of the jump (measured 0.021 m/s^2 on the
/// soft-tire sine at c = 5000).
const KINK_BEFORE_STEPS: f64 = 1.0;
/// See [`KINK_BEFORE_STEPS`].
const KINK_AFTER_STEPS: f64 = 2.5;

/// Largest |twin - model| of z'' and of each dynamic tire force over the run, relative to the
/// model's peaks, outside the windows around the kink times (`KINK_BEFORE_STEPS`); and the peaks of |z''|.
struct KinkComparison {
    peak_accel_twin: f64,
    peak_accel_model: f64,
    accel_error_over_peak: f64,
    force_error_over_peak: f64,
}

/// The twin's run and the model's response from rest, both sampled every twin step.
fn rest_runs(
    machine: &Machine,
    terrain: &Terrain,
    duration_s: f64,
    config: &TwinConfig,
) -> (ridecheck_twin::TwinRun, Trace) {
    let twin = simulate(machine, terrain, InitialState::REST, duration_s, config).expect("valid twin run");
    let model = response(
        machine,
        Variant::Derived,
        terrain,
        InitialState::REST,
        duration_s,
        config.dt_s,
    );
    (twin, model)
}

/// Whether a sample time is in the window of a kink (`KINK_BEFORE_STEPS`) under any wheel, for
/// kinks of the road at `kinks_x_m`.
fn near_kink(machine: &Machine, kinks_x_m: &[f64], dt_s: f64) -> impl Fn(f64) -> bool {
    let kink_times: Vec<f64> = ridecheck_machine::Wheel::ALL
        .iter()
        .flat_map(|&w| {
            kinks_x_m
                .iter()
                .map(move |x| (x - machine.wheel_x_m(w)) / machine.speed_m_s)
        })
        .collect();
    move |t: f64| {
        kink_times
            .iter()
            .any(|k| t - k > -KINK_BEFORE_STEPS * dt_s && t - k < KINK_AFTER_STEPS * dt_s)
    }
}

fn compare_at_kinks(machine: &Machine, terrain: &Terrain, kinks_x_m: &[f64], duration_s: f64) -> KinkComparison {
    let config = TwinConfig::default();
    let (twin, model) = rest_runs(machine, terrain, duration_s, &config);
    assert_eq!(twin.trace.len(), model.len());
    let near_kink = near_kink(machine, kinks_x_m, config.dt_s);
    let z = Coord::Heave.index();
    let (mut pa_t, mut pa_m, mut ea, mut pf, mut ef) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for k in 0..twin.trace.len() {
        let (a, b) = (twin.trace.qdd[k][z], model.qdd[k][z]);
        pa_t = pa_t.max(a.abs());
        pa_m = pa_m.max(b.abs());
        let (ft, fm) = (twin.trace.dynamic_force_n(k), model.dynamic_force_n(k));
        pf = fm.iter().fold(pf, |p, f| p.max(f.abs()));
        // The twin's q'' is one-sided (first order) at the first and last sample: left out too.
        let one_sided = k == 0 || k + 1 == twin.trace.len();
        if !near_kink(twin.trace.t_s[k]) && !one_sided {
            ea = ea.max((a - b).abs());
            ef = ft.iter().zip(&fm).fold(ef, |e, (t, m)| e.max((t - m).abs()));
        }
    }
    KinkComparison {
        peak_accel_twin: pa_t,
        peak_accel_model: pa_m,
        accel_error_over_peak: ea / pa_m,
        force_error_over_peak: ef / pf,
    }
}

/// `linear`: the road is small enough for the model's linear geometry to hold the forces within
/// ACCURACY (on the paper's stiff tires at 0.2 m the exact geometry moves them by up to 0.6 %,
/// see `paper_bump_difference_is_the_exact_geometry`), so they are compared too.
fn check_kinks(case: &str, r: &KinkComparison, linear: bool) {
    println!(
        "{case}: peak |z''| twin {:.4} model {:.4} m/s^2; z'' error / peak {:.2e}, force error / peak {:.2e} (off kinks)",
        r.peak_accel_twin, r.peak_accel_model, r.accel_error_over_peak, r.force_error_over_peak
    );
    let rel = (r.peak_accel_twin / r.peak_accel_model - 1.0).abs();
    assert!(
        rel < PEAK_ACCEL_TOLERANCE,
        "{case}: peak |z''| differs by {rel:.3e} of the model's"
    );
    assert!(
        r.accel_error_over_peak < ACCURACY,
        "{case}: z'' error / peak {:.3e}",
        r.accel_error_over_peak
    );
    assert!(
        !linear || r.force_error_over_peak < ACCURACY,
        "{case}: force error / peak {:.3e}",
        r.force_error_over_peak
    );
}

/// A kink of the road (the forced sine starting from flat: a jump of its slope) must not give the
/// chassis a one-step spike of acceleration: the bug found by validate on the soft-tire machine
/// (sensitivity-damping, c = 7000: twin peak z'' -45.3 m/s^2 at the kink, model +12 m/s^2).
#[test]
fn road_kinks_give_no_acceleration_spike() {
    let soft_path = root().join("validation/machines/mmt45-soft-tires.toml");
    let soft = Machine::load(&soft_path).expect("the soft-tire machine file loads");
    let sine = |m: &Machine| TerrainSpec::paper_sine().resolve(m).expect("the machine moves");
    let sine_start = |t: &Terrain| match *t {
        Terrain::Sinusoid { start_x_m, .. } => start_x_m,
        _ => unreachable!(),
    };
    for c in [5000.0, 7000.0] {
        let m = Machine {
            c_n_s_m: c,
            ..soft.clone()
        };
        let t = sine(&m);
        let r = compare_at_kinks(&m, &t, &[sine_start(&t)], DURATION_S);
        check_kinks(&format!("soft tires, c = {c}, 0.2 m forced sine"), &r, true);
    }
    let paper = Machine::paper_mmt45();
    for scale in [0.1, 1.0] {
        let t = sine(&paper).scaled(scale);
        let r = compare_at_kinks(&paper, &t, &[sine_start(&t)], DURATION_S);
        check_kinks(
            &format!("paper machine, {:.2} m forced sine", 0.2 * scale),
            &r,
            scale < 1.0,
        );
    }
    for h in [0.02, 0.2] {
        let t = front_right_bump(&paper, h);
        let Terrain::Bump {
            start_x_m, length_m, ..
        } = t
        else {
            unreachable!()
        };
        let r = compare_at_kinks(&paper, &t, &[start_x_m, start_x_m + length_m], DURATION_S);
        check_kinks(&format!("paper machine, {h} m bump front right"), &r, h < 0.2);
    }
}

/// A seat ahead of, left of and above the centre of mass (1, 0.5, 1.2 m): every term of the seat's
/// kinematics is at work (pitch and roll moving it fore-aft, sideways and up).
fn offset_seat() -> ridecheck_machine::Seat {
    ridecheck_machine::Seat {
        x_m: 1.0,
        y_m: 0.5,
        z_m: 1.2,
    }
}

/// Largest |twin - model| of each seat acceleration (body axes) over the model's peak of that axis,
/// outside the kink windows and the one-sided first and last samples (as [`compare_at_kinks`]);
/// the same for z''; and the model's largest |th1| or |th2|, rad.
fn seat_error_over_peak(machine: &Machine, terrain: &Terrain, kinks_x_m: &[f64]) -> ([f64; 3], f64, f64) {
    let config = TwinConfig::default();
    let (twin, model) = rest_runs(machine, terrain, DURATION_S, &config);
    assert!(twin.trace.is_consistent() && model.is_consistent());
    assert_eq!(twin.trace.len(), model.len());
    let near_kink = near_kink(machine, kinks_x_m, config.dt_s);
    let (mut err, mut peak) = ([0.0f64; 3], [0.0f64; 3]);
    let (mut err_z, mut peak_z) = (0.0f64, 0.0f64);
    for k in 0..model.len() {
        let (a, b) = (twin.trace.seat_accel_m_s2[k], model.seat_accel_m_s2[k]);
        let skip = near_kink(model.t_s[k]) || k == 0 || k + 1 == model.len();
        for j in 0..3 {
            peak[j] = peak[j].max(b[j].abs());
            if !skip {
                err[j] = err[j].max((a[j] - b[j]).abs());
            }
        }
        peak_z = peak_z.max(model.qdd[k][0].abs());
        if !skip {
            err_z = err_z.max((twin.trace.qdd[k][0] - model.qdd[k][0]).abs());
        }
    }
    let angle_rad = model.q.iter().fold(0.0f64, |a, q| a.max(q[1].abs()).max(q[2].abs()));
    ([0, 1, 2].map(|j| err[j] / peak[j]), err_z / peak_z, angle_rad)
}

/// Bound of the seat's twin-minus-model error over its peak, per radian of the largest angle. The
/// exact kinematics differ from the linearised ones by terms of second order: the tilt of the body
/// axes (th times the other axes' accelerations), the products th th'' r and the centripetal
/// omega^2 r, each an angle (or omega^2 / th'' ~ th) times the first-order terms, so the error over
/// the peak is of order th itself. Measured 0.30 to 0.77 th on the 0.02 and 0.2 m bumps (lateral the
/// largest); a wrong sign in any term would give an error of the order of the peak, whatever th.
const SEAT_ERROR_PER_RAD: f64 = 1.0;

/// The twin's seat accelerations (exact rigid-body kinematics, in the body's axes) against the
/// model's (eq. 2 linearised) with the seat offset from the centre of mass, on the paper's bump
/// under the front-right wheel at 0.02 and 0.2 m: within [`SEAT_ERROR_PER_RAD`] times the largest
/// angle, and that difference is the geometry, not the numerics: its share of the peak grows with
/// the bump height as the angles do (second order in absolute terms), while z'' of the centre of
/// mass keeps the twin's own error of ~1e-5 of its peak.
#[test]
fn seat_accelerations_of_the_twin_agree_with_the_linearised_kinematics() {
    let m = Machine {
        seat: offset_seat(),
        ..Machine::paper_mmt45()
    };
    let at = |height_m: f64| {
        let terrain = front_right_bump(&m, height_m);
        let Terrain::Bump {
            start_x_m, length_m, ..
        } = terrain
        else {
            unreachable!()
        };
        seat_error_over_peak(&m, &terrain, &[start_x_m, start_x_m + length_m])
    };
    let (small, small_z, small_angle) = at(0.02);
    let (paper, paper_z, paper_angle) = at(0.2);
    println!(
        "seat (1, 0.5, 1.2) m, error / peak (x, y, z): 0.02 m bump {small:?}, z'' {small_z:.2e}, angle \
         {small_angle:.2e} rad; 0.2 m bump {paper:?}, z'' {paper_z:.2e}, angle {paper_angle:.2e} rad"
    );
    for (case, e, angle) in [("0.02 m", small, small_angle), ("0.2 m", paper, paper_angle)] {
        for (j, axis) in ["x", "y", "z"].iter().enumerate() {
            assert!(
                e[j] < SEAT_ERROR_PER_RAD * angle,
                "{case} bump, seat a_{axis}: error / peak {:.3e} > {SEAT_ERROR_PER_RAD} x largest angle {angle:.3e}",
                e[j]
            );
        }
    }
    // Ten times the bump: the share grows with the angle (measured 9.1 to 10.3 times), where the
    // twin's own error in z'' stays put; the band leaves room for the angle's own growth (10.0).
    const GROWS_WITH_ANGLE: std::ops::Range<f64> = 7.0..13.0;
    for j in 0..3 {
        let growth = paper[j] / small[j];
        assert!(GROWS_WITH_ANGLE.contains(&growth), "axis {j}: grows {growth:.2} times");
    }
    // And it is no numerical floor: the centre's z'' (measured 1.1e-5 of its peak at both heights)
    // agrees over a hundred times better than the seat's a_z (1.7e-3 and 1.5e-2).
    const NUMERICS_SHARE: f64 = 1e-2;
    assert!(
        small_z < NUMERICS_SHARE * small[2] && paper_z < NUMERICS_SHARE * paper[2],
        "z'' error / peak {small_z:.2e} and {paper_z:.2e}"
    );
}
