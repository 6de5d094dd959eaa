//! The rapier twin against closed forms it must reproduce without the analytic model: travel at
//! speed, decoupled free vibrations (v0 / p) sin(p t) and their damped form, the coupled
//! heave-pitch modes of a machine with l1 != l2, the engine's numerical damping c + k h and its
//! compensation, the joint impulse against the motor law, the heightfield, and the refusals. The
//! compensation and the step limit are tested once over both machine files (the paper's and the
//! one with an axle suspension); rest under gravity in the root `tests/twin_vs_model.rs`.
//!
//! The paper's machine has l1 = l2, so heave, pitch and roll are decoupled modes of pulsation
//! p_z = sqrt(4 k / m) = 50, p_th1 = sqrt(4 k l1^2 / J1) = 200, p_th2 = sqrt(4 k l^2 / J2) = 100 rad/s.

use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use ridecheck_machine::{
    Axle, AxleSuspension, Coord, InitialState, Machine, RIDE_HEIGHT_M, Suspension, Terrain, TerrainSpec, Track, Wheel,
};
use ridecheck_twin::numerics::{MAX_P_H, STABLE_P_H, p_max_bound_rad_s, p_max_rad_s, stiffness_matrix};
use ridecheck_twin::world::{Twin, TwinSample};
use ridecheck_twin::{TwinConfig, TwinError, TwinRun, check_run, simulate};

use crate::machine_files::{MACHINE_FILES, machine_file};

/// The harness's accuracy target (0.1 %): largest error over largest response, per coordinate.
const ACCURACY: f64 = 1e-3;

/// K of four vertical corner springs for small motion, written out: the potential energy of eq. (4),
/// V = (k/2) sum_w delta_w^2 with delta_w = z + x_w th1 + s_w l th2 (eq. 2; x_w = +l1 front, -l2 rear,
/// s_w = +1 right, -1 left), gives K = k B^T B:
/// ```text
/// K = k [ 4           2 (l1 - l2)        0     ]
///       [ 2 (l1 - l2) 2 (l1^2 + l2^2)    0     ]
///       [ 0           0                  4 l^2 ]
/// ```
fn corner_spring_stiffness(m: &Machine) -> Matrix3<f64> {
    let (k, l1, l2, l) = (m.k_n_m, m.l1_m, m.l2_m, m.half_track_m);
    #[rustfmt::skip]
    let stiffness = Matrix3::new(
        4.0 * k,             2.0 * k * (l1 - l2),           0.0,
        2.0 * k * (l1 - l2), 2.0 * k * (l1 * l1 + l2 * l2), 0.0,
        0.0,                 0.0,                           4.0 * k * l * l,
    );
    stiffness
}

fn undamped() -> Machine {
    Machine {
        c_n_s_m: 0.0,
        ..Machine::paper_mmt45()
    }
}

/// Damped free vibration from rest position with initial velocity v0: (v0 / wd) e^(-zeta p t) sin(wd t).
fn damped_free(v0: f64, p: f64, zeta: f64, t: f64) -> f64 {
    let wd = p * (1.0 - zeta * zeta).sqrt();
    v0 / wd * (-zeta * p * t).exp() * (wd * t).sin()
}

/// The free vibration of Fig. 2 (the paper's initial velocities), 2 s at the default settings.
fn fig2(m: &Machine) -> TwinRun {
    simulate(m, &Terrain::Flat, InitialState::PAPER_FIG2, 2.0, &TwinConfig::default()).unwrap()
}

/// Largest |a - b| over largest |b|.
fn error_over_peak(a: impl Iterator<Item = f64>, b: impl Iterator<Item = f64>) -> f64 {
    let (mut err, mut peak) = (0.0f64, 0.0f64);
    for (x, y) in a.zip(b) {
        err = err.max((x - y).abs());
        peak = peak.max(y.abs());
    }
    err / peak
}

/// (p, zeta) of the three decoupled modes of a machine with l1 = l2, from eq. (6)-(8) derived
/// (K = k B^T B, C = c B^T B, M = diag(m, J1, J2)): the diagonal of K over the inertia,
/// p_z = sqrt(4 k / m), p_th1 = sqrt(2 k (l1^2 + l2^2) / J1), p_th2 = sqrt(4 k l^2 / J2), and the
/// modal dampings 4 c, 2 c (l1^2 + l2^2), 4 c l^2, so zeta = (modal damping) / (2 inertia p).
fn decoupled_modes(m: &Machine) -> [(f64, f64); 3] {
    assert_eq!(m.l1_m, m.l2_m, "heave and pitch decouple only for l1 = l2");
    let (k, c, l1, l2, l) = (m.k_n_m, m.c_n_s_m, m.l1_m, m.l2_m, m.half_track_m);
    let arm2 = [4.0, 2.0 * (l1 * l1 + l2 * l2), 4.0 * l * l];
    let inertia = [m.mass_kg, m.j1_pitch_kg_m2, m.j2_roll_kg_m2];
    [0, 1, 2].map(|i| {
        let p = (k * arm2[i] / inertia[i]).sqrt();
        (p, c * arm2[i] / (2.0 * inertia[i] * p))
    })
}

#[test]
fn linear_stiffness_about_rest_is_the_corner_springs() {
    // The crate's K (used for the step limit) against the written-out form, for l1 != l2 where
    // every entry is non-zero but the roll coupling.
    let m = Machine {
        l1_m: 1.5,
        l2_m: 2.5,
        ..Machine::paper_mmt45()
    };
    let expected = corner_spring_stiffness(&m);
    // Sums of four products of the machine values: rounding only.
    const ENTRY_REL_TOL: f64 = 1e-14;
    let err = (stiffness_matrix(&m) - expected).norm() / expected.norm();
    assert!(
        err < ENTRY_REL_TOL,
        "K relative error {err:e}\n{}",
        stiffness_matrix(&m)
    );
    // The paper's machine: the closed forms give 50, 200 and 100 rad/s.
    let p = decoupled_modes(&Machine::paper_mmt45()).map(|(p, _)| p);
    assert_eq!(p, [50.0, 200.0, 100.0]);
}

#[test]
fn chassis_travels_at_speed() {
    // A locked axis keeps the velocity it is given: x = v t, y = 0, and no yaw.
    let m = Machine::paper_mmt45();
    let run = fig2(&m);
    const POSITION_ROUNDING_M: f64 = 1e-9;
    for (t, pose) in run.trace.t_s.iter().zip(&run.scene.chassis) {
        assert!((pose.translation_m[0] - m.speed_m_s * t).abs() < POSITION_ROUNDING_M);
        assert_eq!(pose.translation_m[1], 0.0);
        let forward = pose.rotate([1.0, 0.0, 0.0]);
        // Yaw: the body's forward axis stays in the x-z plane (to second order in pitch x roll).
        const YAW_RAD: f64 = 1e-5;
        assert!(forward[1].abs() < YAW_RAD, "forward axis {forward:?}");
    }
    // The tire points follow the wheel paths.
    let last = run.scene.tire_points_m.last().unwrap();
    let t = *run.trace.t_s.last().unwrap();
    for w in Wheel::ALL {
        assert!((last[w.index()][0] - (m.wheel_x_m(w) + m.speed_m_s * t)).abs() < POSITION_ROUNDING_M);
    }
}

#[test]
fn free_vibration_matches_closed_forms() {
    for m in [undamped(), Machine::paper_mmt45()] {
        let run = fig2(&m);
        let modes = decoupled_modes(&m);
        for c in Coord::ALL {
            let i = c.index();
            let (p, zeta) = modes[i];
            let exact = run.trace.t_s.iter().map(|&t| damped_free(0.1, p, zeta, t));
            let e = error_over_peak(run.trace.q.iter().map(|q| q[i]), exact);
            assert!(e < ACCURACY, "c = {}: {} error / peak {e:.3e}", m.c_n_s_m, c.name());
            // q' too.
            let exact_rate = run.trace.t_s.iter().map(|&t| {
                let wd = p * (1.0 - zeta * zeta).sqrt();
                0.1 * (-zeta * p * t).exp() * ((wd * t).cos() - zeta * p / wd * (wd * t).sin())
            });
            let e = error_over_peak(run.trace.qd.iter().map(|q| q[i]), exact_rate);
            assert!(e < ACCURACY, "c = {}: {}' error / peak {e:.3e}", m.c_n_s_m, c.name());
        }
    }
}

#[test]
fn heave_and_pitch_couple_for_offset_centre_of_mass() {
    // l1 != l2: K[z, th1] = k sum x_w = 2 k (l1 - l2) couples heave and pitch. Undamped closed form
    // by modes: q(t) = sum_j phi_j phi_j^T M q'(0) sin(p_j t) / p_j with M-normalized phi_j.
    let m = Machine {
        l1_m: 1.5,
        l2_m: 2.5,
        ..undamped()
    };
    let mass = Vector3::new(m.mass_kg, m.j1_pitch_kg_m2, m.j2_roll_kg_m2);
    let s = Matrix3::from_diagonal(&mass.map(|x| 1.0 / x.sqrt()));
    let eig = SymmetricEigen::new(s * corner_spring_stiffness(&m) * s);
    let qd0 = Vector3::from(InitialState::PAPER_FIG2.qd);
    let exact = |t: f64| {
        let mut q = Vector3::zeros();
        for j in 0..3 {
            let phi = s * eig.eigenvectors.column(j);
            let p = eig.eigenvalues[j].sqrt();
            q += phi * (phi.dot(&mass.component_mul(&qd0))) * (p * t).sin() / p;
        }
        q
    };
    let run = fig2(&m);
    for c in Coord::ALL {
        let i = c.index();
        let e = error_over_peak(
            run.trace.q.iter().map(|q| q[i]),
            run.trace.t_s.iter().map(|&t| exact(t)[i]),
        );
        assert!(e < ACCURACY, "{} error / peak {e:.3e}", c.name());
    }
    // The coupling is really there: a heave-only start makes the chassis pitch.
    let heave_only = InitialState {
        q: [0.0; 3],
        qd: [0.1, 0.0, 0.0],
        ..InitialState::REST
    };
    let run = simulate(&m, &Terrain::Flat, heave_only, 0.5, &TwinConfig::default()).unwrap();
    let pitch = run.trace.q.iter().fold(0.0f64, |a, q| a.max(q[1].abs()));
    // 2 k (l1 - l2) z / (k sum x_w^2) with z ~ 2 mm: pitch of order 1e-4 rad.
    const VISIBLE_PITCH_RAD: f64 = 1e-5;
    assert!(pitch > VISIBLE_PITCH_RAD, "pitch {pitch}");
}

/// Amplitude of the heave free vibration (l1 = l2, heave decoupled) over its first and last 0.2 s.
fn heave_envelope(config: &TwinConfig) -> (f64, f64, Vec<f64>) {
    let m = undamped();
    let start = InitialState {
        q: [0.0; 3],
        qd: [0.1, 0.0, 0.0],
        ..InitialState::REST
    };
    let run = simulate(&m, &Terrain::Flat, start, 2.0, config).unwrap();
    let window = (0.2 / config.dt_s).round() as usize;
    let z = run.trace.q_series(0);
    let peak = |s: &[f64]| s.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    (peak(&z[..window]), peak(&z[z.len() - window..]), run.trace.t_s)
}

/// An undamped free vibration of either machine (c = 0, and c_s = 0 with a suspension) from a heave
/// of 0.1 m/s, with wheels also a hop of -0.3 m/s: no rotation, so the springs stay vertical and
/// the energy about rest is exactly the quadratic form of [`energy_j`].
fn undamped_vibration(file: &str) -> (Machine, InitialState) {
    let m = machine_file(file);
    let undamped_axle = |a: AxleSuspension| AxleSuspension { c_s_n_s_m: 0.0, ..a };
    let suspension = m.suspension.map(|s| Suspension {
        front: undamped_axle(s.front),
        rear: undamped_axle(s.rear),
    });
    let start = InitialState {
        q: [0.0; 3],
        qd: [0.1, 0.0, 0.0],
        wheel_q_m: [0.0; 4],
        wheel_qd_m_s: if suspension.is_some() { [-0.3; 4] } else { [0.0; 4] },
    };
    (
        Machine {
            c_n_s_m: 0.0,
            suspension,
            ..m
        },
        start,
    )
}

/// Kinetic energy plus the springs' energy about the static equilibrium, J (linear springs and
/// gravity: the preloads and the weights cancel in it): the body, each tire, and with a suspension
/// each wheel and its suspension spring.
fn energy_j(m: &Machine, s: &TwinSample) -> f64 {
    let mut e =
        0.5 * (m.mass_kg * s.qd[0].powi(2) + m.j1_pitch_kg_m2 * s.qd[1].powi(2) + m.j2_roll_kg_m2 * s.qd[2].powi(2));
    for w in Wheel::ALL {
        let i = w.index();
        e += 0.5 * m.k_n_m * s.deflection_m[i].powi(2);
        if let (Some(susp), Some(wheels)) = (m.suspension, s.wheels) {
            let a = susp.of(w);
            e += 0.5 * a.m_u_kg * wheels.zd_m_s[i].powi(2);
            e += 0.5 * a.k_s_n_m * wheels.travel_m[i].powi(2);
        }
    }
    e
}

/// Relative change of the energy after 1 s of the undamped vibration at the default step.
fn energy_change(m: &Machine, start: InitialState, compensate_damping: bool) -> f64 {
    let config = TwinConfig {
        compensate_damping,
        ..TwinConfig::default()
    };
    let mut twin = Twin::new(m, &Terrain::Flat, start, 1.0, &config).unwrap();
    let e0 = energy_j(m, &twin.sample());
    for _ in 0..twin.n_steps() {
        twin.step();
    }
    (energy_j(m, &twin.sample()) - e0) / e0
}

/// Largest relative energy change allowed of the compensated undamped run over 1 s, either machine:
/// no numerical damping is left (the floor MIN_IMPLICIT_DAMPING_N_S_M takes 1e-8 of it); measured
/// 5.0e-6 on the paper's machine and 2.8e-6 with wheels, the second-order error of the sampled state.
const COMPENSATED_ENERGY_DRIFT: f64 = 1e-4;

/// Smallest energy loss of the uncompensated undamped run over 1 s on the paper's machine: the tire's
/// numerical damper k h on the heave, 4 k h on m, takes 1 - exp(-4 k h t / m) = 6.1 % at h = 2.5e-5 s
/// (measured 6.06 %); the bound is half that and far above the compensated drift.
const UNCOMPENSATED_ENERGY_LOSS: f64 = 0.03;

/// Smallest energy loss of the uncompensated undamped run over 1 s with wheels: the tire's numerical
/// damper k h = 62.5 N s/m on a 250 kg wheel on 2.6e6 N/m (zeta 1.2e-3 at 102 rad/s) takes
/// 1 - exp(-2 zeta p t) = 22 % of the hop energy (measured: 16.3 % of the total, heave included); the
/// bound is well below that and far above the compensated drift.
const UNCOMPENSATED_ENERGY_LOSS_WHEELED: f64 = 0.1;

/// Pins rapier's implicit motor (`docs/twin-numerics.md`): with motor damping c - k h the spring is
/// explicit and the damper is c = 0, so nothing decays; uncompensated the engine's k h takes energy.
/// On both machine files, every joint (tire, and with wheels suspension); on the paper's machine,
/// whose heave is decoupled (l1 = l2), also the amplitude of the heave over 2 s at dt 1e-3 s.
#[test]
fn compensation_removes_the_numerical_damping_of_every_joint() {
    for file in MACHINE_FILES {
        let (m, start) = undamped_vibration(file);
        let compensated = energy_change(&m, start, true);
        let plain = energy_change(&m, start, false);
        println!("{file}: energy change over 1 s: compensated {compensated:.2e}, uncompensated {plain:.2e}");
        assert!(compensated.abs() < COMPENSATED_ENERGY_DRIFT, "{file}: {compensated:e}");
        let loss = if m.suspension.is_some() {
            UNCOMPENSATED_ENERGY_LOSS_WHEELED
        } else {
            UNCOMPENSATED_ENERGY_LOSS
        };
        assert!(plain < -loss, "{file}: {plain:e}");
        if m.suspension.is_none() {
            let config = TwinConfig {
                dt_s: 1e-3,
                ..TwinConfig::default()
            };
            let (first, last, _) = heave_envelope(&config);
            // Symplectic Euler keeps a modified energy: the amplitude wobbles by O(p h) = 1e-2,
            // sampled peaks by less; the floor damping 1e-3 N s/m takes 1e-6.
            const AMPLITUDE_KEPT: f64 = 1e-3;
            println!("{file}: compensated, c = 0: amplitude {first:.6e} -> {last:.6e} m over 2 s");
            assert!((last / first - 1.0).abs() < AMPLITUDE_KEPT, "{first} -> {last}");
        }
    }
}

#[test]
fn compensation_off_shows_the_engine_damping_c_plus_k_h() {
    // Uncompensated, the damper felt is c + k h = k h (c = 0): heave decays as
    // exp(-(4 k h) / (2 m) t) (damping 4 k h on mass m).
    let config = TwinConfig {
        dt_s: 1e-3,
        compensate_damping: false,
        ..TwinConfig::default()
    };
    let m = undamped();
    let h = config.substep_s();
    let (first, last, t) = heave_envelope(&config);
    let sigma = 4.0 * m.k_n_m * h / (2.0 * m.mass_kg);
    // The two windows' peaks are about 1.8 s apart (each window spans 1.6 periods of p_z).
    let span_s = t[t.len() - 1] - 0.2;
    let expected = (-sigma * span_s).exp();
    let measured = last / first;
    println!("uncompensated, c = 0: amplitude ratio {measured:.4}, c + k h predicts {expected:.4}");
    // The peaks sit where they fall in their windows (measured: 0.7 % from the prediction); a
    // rapier change to a damper c or c + 2 k h would move the ratio by more than 40 %.
    const DECAY_MATCH: f64 = 0.02;
    assert!(
        (measured / expected - 1.0).abs() < DECAY_MATCH,
        "amplitude ratio {measured:.4}, c + k h predicts {expected:.4}"
    );
    assert!(measured < 0.7, "the engine damping must be visible: {measured}");
}

#[test]
fn recorded_force_is_the_joint_impulse() {
    // The trace's force is the motor law at the end of the step. rapier's impulse over h is the
    // force of the last substep: the spring at the start of that substep, h earlier, with the
    // motor's target shifted by the centred-damper term e: F_impulse = F_law + k h u + k e,
    // u = d' of the joint, up to c (h/2) a (the velocity correction of the sample, 0.2 N here).
    let m = Machine::paper_mmt45();
    let config = TwinConfig::default();
    let bump = TerrainSpec::Bump {
        height_m: 0.02,
        omega_rad_s: 11.0,
        axle: Axle::Front,
        reach_time_s: 0.01,
        track: Track::Right,
    }
    .resolve(&m)
    .unwrap();
    let mut twin = Twin::new(&m, &bump, InitialState::PAPER_FIG2, 0.5, &config).unwrap();
    let h = config.substep_s();
    const MATCH_N: f64 = 1.0;
    let mut worst = 0.0f64;
    for _ in 0..twin.n_steps() {
        twin.step();
        let s = twin.sample();
        let f = twin.joint_forces_n();
        let shift = twin.centring_offsets_m();
        for i in 0..4 {
            let u = s.deflection_rate_m_s[i];
            let expected = s.tire_force_n[i] + m.k_n_m * (h * u + shift[i]);
            worst = worst.max((f[i] - expected).abs());
        }
    }
    assert!(worst < MATCH_N, "impulse vs motor law: {worst} N");
}

#[test]
fn heightfield_follows_the_terrain() {
    let m = Machine::paper_mmt45();
    let bump = TerrainSpec::paper_bump(0.2, Track::Right).resolve(&m).unwrap();
    let run = simulate(&m, &bump, InitialState::REST, 1.5, &TwinConfig::default()).unwrap();
    // Height: h'' dx^2 / 8 with h'' = A (pi / L)^2 = 0.78 m^-1 at dx = 2 mm: 4e-7 m.
    const HEIGHT_ERROR_M: f64 = 1e-6;
    // Rate: v h'' dx / 2 = 4.4e-3 m/s at the default cell (0.2 % of the peak rate 2.2 m/s).
    const RATE_ERROR_M_S: f64 = 5e-3;
    assert!(
        run.field_error.max_height_error_m < HEIGHT_ERROR_M,
        "{:?}",
        run.field_error
    );
    assert!(
        run.field_error.max_rate_error_m_s < RATE_ERROR_M_S,
        "{:?}",
        run.field_error
    );
    assert!(run.field_error.max_rate_error_m_s > 0.0);
    // The trace's road is the terrain under the wheels; the grid covers the paths.
    for (t, road) in run.trace.t_s.iter().zip(&run.trace.road_m) {
        let exact = bump.wheel_heights_m(&m, *t);
        for i in 0..4 {
            assert!((road[i] - exact[i]).abs() < HEIGHT_ERROR_M);
        }
    }
    let g = &run.heightfield;
    assert_eq!(g.heights_m.len(), g.nx * g.ny);
    assert!(g.x0_m < -m.l2_m && g.x0_m + (g.nx - 1) as f64 * g.dx_m > m.l1_m + m.speed_m_s * 1.5);
    // The deflection is the corner's rise minus the road's.
    let k = run.trace.len() / 2;
    let corner = run.scene.corners_m[k][0][2];
    let d = run.trace.deflection_m[k][0];
    assert!((d - (corner - RIDE_HEIGHT_M - run.trace.road_m[k][0])).abs() < 1e-12);
}

/// The stiffest mode's pulsation, rad/s, and the words that name it in the refusal: the body's
/// largest eigenpulsation on its tires, or with a suspension the bound of the wheel hop.
fn stiffest_mode(m: &Machine) -> (f64, &'static str) {
    match &m.suspension {
        None => (p_max_rad_s(m), "body on its tires"),
        Some(s) => (p_max_bound_rad_s(m, s), "wheel hop"),
    }
}

/// On both machine files a step just below the stiffest mode's limit (p h = MAX_P_H at the
/// default substeps) runs, one just above it is refused by `simulate` and by the planner's
/// `check_run` alike, naming `dt_s` and the mode; so is a coarse single-substep 1e-2 s step.
#[test]
fn too_large_a_step_is_refused() {
    for file in MACHINE_FILES {
        let m = machine_file(file);
        let (p, mode_words) = stiffest_mode(&m);
        match &m.suspension {
            // p_max = 200 rad/s (pitch), the closed form of `decoupled_modes`.
            None => assert!((p - 200.0).abs() < 1e-9, "{p}"),
            // sqrt((k + k_s) / m_u) = 102 rad/s is a lower bound of the largest pulsation.
            Some(s) => {
                let a = s.front;
                assert!(p >= ((m.k_n_m + a.k_s_n_m) / a.m_u_kg).sqrt(), "{p}");
            }
        }
        let substeps = TwinConfig::default().substeps;
        let dt_limit = MAX_P_H * substeps as f64 / p;
        let at = |dt_s: f64| TwinConfig {
            dt_s,
            ..TwinConfig::default()
        };
        assert!(
            simulate(&m, &Terrain::Flat, InitialState::PAPER_FIG2, 0.05, &at(0.9 * dt_limit)).is_ok(),
            "{file}"
        );
        let refused = simulate(&m, &Terrain::Flat, InitialState::PAPER_FIG2, 0.05, &at(1.1 * dt_limit));
        match &refused {
            Err(e @ TwinError::StepTooLarge { p_h, limit, mode, .. }) => {
                assert!(*p_h > *limit && *limit == MAX_P_H && *limit < STABLE_P_H, "{file}");
                assert!(mode.contains(mode_words), "{file}: {mode}");
                let text = e.to_string();
                assert!(text.contains("`dt_s`") && text.contains(mode_words), "{file}: {text}");
            }
            other => panic!("{file}: expected StepTooLarge, got {other:?}"),
        }
        // check_run, the planner's check, refuses it the same way.
        let planned = check_run(&m, &Terrain::Flat, &InitialState::PAPER_FIG2, 0.05, &at(1.1 * dt_limit));
        assert_eq!(planned.map(|_| ()).unwrap_err(), refused.unwrap_err(), "{file}");
        let coarse = TwinConfig {
            dt_s: 1e-2,
            substeps: 1,
            ..TwinConfig::default()
        };
        assert!(
            matches!(
                simulate(&m, &Terrain::Flat, InitialState::REST, 0.1, &coarse),
                Err(TwinError::StepTooLarge { .. })
            ),
            "{file}"
        );
    }
}

#[test]
fn impossible_settings_are_refused_with_their_key() {
    let m = Machine::paper_mmt45();
    let d = TwinConfig::default();
    let cases: [(&str, TwinConfig, f64); 6] = [
        ("dt_s", TwinConfig { dt_s: 0.0, ..d }, 1.0),
        ("dt_s", TwinConfig { dt_s: f64::NAN, ..d }, 1.0),
        ("substeps", TwinConfig { substeps: 0, ..d }, 1.0),
        ("sample_every", TwinConfig { sample_every: 0, ..d }, 1.0),
        (
            "heightfield_cell_m",
            TwinConfig {
                heightfield_cell_m: -1.0,
                ..d
            },
            1.0,
        ),
        ("duration_s", d, 0.0),
    ];
    for (key, config, duration) in cases {
        match simulate(&m, &Terrain::Flat, InitialState::REST, duration, &config) {
            Err(TwinError::InvalidConfig { key: k, reason }) => {
                assert_eq!(k, key, "{reason}");
                let shown = TwinError::InvalidConfig { key: k, reason }.to_string();
                assert!(shown.contains(key), "{shown}");
            }
            other => panic!("{key}: expected InvalidConfig, got {other:?}"),
        }
    }
    let bad_machine = Machine {
        mass_kg: -1.0,
        ..m.clone()
    };
    let err = simulate(&bad_machine, &Terrain::Flat, InitialState::REST, 1.0, &d).unwrap_err();
    assert!(matches!(err, TwinError::InvalidConfig { key: "mass_kg", .. }), "{err}");
    let nan_start = InitialState {
        q: [f64::NAN, 0.0, 0.0],
        qd: [0.0; 3],
        ..InitialState::REST
    };
    let err = simulate(&m, &Terrain::Flat, nan_start, 1.0, &d).unwrap_err();
    assert!(matches!(err, TwinError::InvalidConfig { key: "initial", .. }), "{err}");
}

#[test]
fn sampling_decimates_and_keeps_the_trace_consistent() {
    let m = undamped();
    let config = TwinConfig {
        sample_every: 10,
        ..TwinConfig::default()
    };
    let run = simulate(&m, &Terrain::Flat, InitialState::PAPER_FIG2, 0.1, &config).unwrap();
    // 1000 steps, every 10th sample from step 0: 101 samples 1 ms apart.
    assert_eq!(run.trace.len(), 101);
    assert!(run.trace.is_consistent());
    assert_eq!(run.scene.chassis.len(), 101);
    assert!((run.trace.t_s[1] - 1e-3).abs() < 1e-15);
    // Decimation only samples: the kept q and q' are those of every 10th step of the full run, to
    // the bit (sampling never feeds back into the stepping).
    let full = simulate(
        &m,
        &Terrain::Flat,
        InitialState::PAPER_FIG2,
        0.1,
        &TwinConfig::default(),
    )
    .unwrap();
    assert_eq!(full.trace.len(), 1001);
    for (j, (q, qd)) in run.trace.q.iter().zip(&run.trace.qd).enumerate() {
        assert_eq!((q, qd), (&full.trace.q[10 * j], &full.trace.qd[10 * j]), "sample {j}");
    }
    // q'' is the derivative of q': heave at p_z = 50 rad/s, z'' = -p^2 z.
    const QDD_RELATIVE: f64 = 1e-3;
    for (q, qdd) in run.trace.q.iter().zip(&run.trace.qdd).skip(1) {
        assert!(
            (qdd[0] + 2500.0 * q[0]).abs() < QDD_RELATIVE * 2500.0 * 0.002,
            "{} vs {}",
            qdd[0],
            q[0]
        );
    }
}

/// The seat at the centre of mass (the default): its world velocity is the centre's, differenced
/// like q', so its world vertical acceleration is q''[0] to the bit; in the body's axes it is that
/// vector turned by R^T of the sample's pose (x and y of the centre are locked: no horizontal
/// acceleration). A heave-only start of the symmetric machine tilts it only by the solver's own
/// asymmetry (~1e-9 rad): then the seat's vertical acceleration is z'' to the bit.
#[test]
fn seat_at_the_centre_of_mass_feels_the_heave_acceleration() {
    let m = Machine::paper_mmt45();
    assert_eq!(m.seat, ridecheck_machine::Seat::CENTRE_OF_MASS);
    let run = fig2(&m);
    assert!(run.trace.is_consistent());
    // Two quaternion rotations of a vector of a few m/s^2: a few ulp.
    const ROTATION_ROUNDING_M_S2: f64 = 1e-13;
    let mut tilted = 0.0f64;
    for ((a, qdd), pose) in run
        .trace
        .seat_accel_m_s2
        .iter()
        .zip(&run.trace.qdd)
        .zip(&run.scene.chassis)
    {
        let expected = pose.rotate_inverse([0.0, 0.0, qdd[0]]);
        for j in 0..3 {
            assert!(
                (a[j] - expected[j]).abs() < ROTATION_ROUNDING_M_S2,
                "{a:?} vs {expected:?}"
            );
        }
        tilted = tilted.max(a[0].abs());
    }
    // The tilt is there (th ~ 1e-3 rad times z'' ~ 5 m/s^2), so the rotation was checked.
    const VISIBLE_TILT_M_S2: f64 = 1e-4;
    assert!(tilted > VISIBLE_TILT_M_S2, "{tilted}");
    let heave_only = InitialState {
        q: [0.0; 3],
        qd: [0.1, 0.0, 0.0],
        ..InitialState::REST
    };
    let run = simulate(&m, &Terrain::Flat, heave_only, 0.5, &TwinConfig::default()).unwrap();
    for ((a, qdd), pose) in run
        .trace
        .seat_accel_m_s2
        .iter()
        .zip(&run.trace.qdd)
        .zip(&run.scene.chassis)
    {
        assert_eq!(a[2], qdd[0]);
        let expected = pose.rotate_inverse([0.0, 0.0, qdd[0]]);
        for j in 0..2 {
            assert!(
                (a[j] - expected[j]).abs() < ROTATION_ROUNDING_M_S2,
                "{a:?} vs {expected:?}"
            );
        }
    }
}

/// The twin's seat acceleration is the exact kinematics of its rigid body: the second difference of
/// the seat point's world position (from the sampled poses, `BodyPose::transform_point`) over the
/// three samples around each one, turned into the body's axes, agrees with it. An offset seat (1,
/// 0.5, 1.2 m) on the paper's 0.2 m bump (angles to 0.05 rad), where a linearised formula would be
/// off by up to 4 % of the peak (`tests/twin_vs_model.rs`). The samples around the bump's ends are
/// left out.
#[test]
fn seat_acceleration_is_the_second_difference_of_the_seat_position() {
    let m = Machine {
        seat: ridecheck_machine::Seat {
            x_m: 1.0,
            y_m: 0.5,
            z_m: 1.2,
        },
        ..Machine::paper_mmt45()
    };
    let bump = TerrainSpec::paper_bump(0.2, Track::Right).resolve(&m).unwrap();
    let config = TwinConfig::default();
    let run = simulate(&m, &bump, InitialState::REST, 1.5, &config).unwrap();
    assert!(run.trace.is_consistent());
    let dt = config.dt_s * config.sample_every as f64;
    let Terrain::Bump {
        start_x_m, length_m, ..
    } = bump
    else {
        unreachable!()
    };
    // The road's rate jumps at the bump's ends: the velocity jumps there within a step, which the
    // differences of positions and of velocities spread differently over the samples around it.
    const KINK_WINDOW_STEPS: f64 = 3.0;
    let near_kink = |t: f64| {
        Wheel::ALL.iter().any(|&w| {
            [start_x_m, start_x_m + length_m]
                .iter()
                .any(|x| ((x - m.wheel_x_m(w)) / m.speed_m_s - t).abs() < KINK_WINDOW_STEPS * dt)
        })
    };
    let seat = m.seat.position_m();
    let at = |k: usize| run.scene.chassis[k].transform_point(seat);
    let (mut err, mut peak) = (0.0f64, 0.0f64);
    for k in 1..run.trace.len() - 1 {
        let (before, now, after) = (at(k - 1), at(k), at(k + 1));
        let world = [0, 1, 2].map(|j| (after[j] - 2.0 * now[j] + before[j]) / (dt * dt));
        let body = run.scene.chassis[k].rotate_inverse(world);
        let a = run.trace.seat_accel_m_s2[k];
        for j in 0..3 {
            peak = peak.max(a[j].abs());
            if !near_kink(run.trace.t_s[k]) {
                err = err.max((a[j] - body[j]).abs());
            }
        }
    }
    println!(
        "seat acceleration against the second difference of its position: error / peak {:.2e}",
        err / peak
    );
    // Off the kinks the two differ by the step's numerics only (second order in the step: the
    // velocity the sampler brings to the sample time against positions one step apart): measured
    // 9.2e-6 of the peak, where the linearised kinematics are off by 4e-2 on this bump.
    const DIFFERENCE_TOL: f64 = 3e-5;
    assert!(err / peak < DIFFERENCE_TOL, "error / peak {:.3e}", err / peak);
}
