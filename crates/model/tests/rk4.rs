//! The exact response of the model against an independent integration, on the machine without
//! wheel coordinates and on the machine with an axle suspension. For l1 != l2 heave and pitch couple
//! and no closed form is at hand; the reference is a classical RK4 integration, at a step ten times
//! smaller than the model's output step, of the equations of motion written out here by hand per
//! corner, so that a wrong matrix of the model (B, M, C, K, Kr, Cr, and with wheels the wheel rows)
//! would show as well as a wrong stepper. Nothing of the model but its response is used.
//!
//! Eq. (2): the corner of wheel w rises by r_w = z + x_w th1 + s_w l th2, with x_w = +l1 front, -l2
//! rear and s_w = +1 right, -1 left, in the wheel order fd, fs, sd, ss. P_w is the force upwards on
//! the corner, u_w an actuator force (upwards on the corner).
//! - Without wheel coordinates (eq. 3-5: T = (m z'^2 + J1 th1'^2 + J2 th2'^2) / 2,
//!   V = (k/2) sum_w delta_w^2, D = (c/2) sum_w delta_w'^2), the tire deflects by
//!   delta_w = r_w - z_w (z_w the road under the wheel) and P_w = -(k delta_w + c delta_w') + u_w,
//!   the actuator in parallel with the tire.
//! - With an axle suspension (`docs/seven-dof.md`), the wheel at height z_u,w, its suspension
//!   extended by e_w = r_w - z_u,w: P_w = -k_s e_w - c_s e_w' + u_w (downwards on the wheel), the tire
//!   T_w = -k (z_u,w - z_w) - c (z_u,w' - z_w') upwards on the wheel: m_u z_u,w'' = T_w - P_w.
//!
//! Lagrange's equations for the body then read
//! ```text
//! m  z''   = sum_w P_w
//! J1 th1'' = sum_w x_w P_w
//! J2 th2'' = sum_w s_w l P_w
//! ```

use ridecheck_machine::{Axle, InitialState, Machine, Terrain, TerrainSpec, Trace, Track, Wheel};
use ridecheck_model::{
    Variant,
    plant::WheeledMatrices,
    response,
    response::{RoadInputs, WheeledState, WheeledStepper, road_inputs},
};

/// Exact model (FOH, dt = 1e-4 s) vs RK4 at 1e-5 s on a terrain, as a fraction of the peak: on a
/// bump the FOH interpolates z_r linearly, an O(dt^2) input error (h^2/8 max|z_r''| ~ 3e-8 m on
/// 0.2 m); measured 1.0e-7 at dt = 1e-4 s and 2.6e-8 at 5e-5 s without wheels; over q and q',
/// 1.25e-7 on the coupled machine without wheels, 1.06e-7 on the machine files and 1.05e-7 with
/// wheels (RK4's own error is ~1e-12 here: the free vibrations agree to 3.9e-12 or better).
const RK4_REL_TOL: f64 = 1e-6;

/// The exact response with wheels (FOH on the road, ZOH on the actuators, h = 5e-4 s) against RK4 at
/// h / 10, as a fraction of each coordinate's peak: the FOH errs on the road by at most
/// h^2/8 max|h''| = 7.7e-7 m on a 0.05 m bump (1.5e-5 of it; measured 1.4e-5 of q, 7.2e-5 of q
/// and q'); the actuator steps
/// fall on the RK4 grid (no error); RK4's own error is (p h)^4 ~ 1e-9 at the wheel-hop pulsations.
const HELD_RK4_REL_TOL: f64 = 1e-4;

/// A coordinate the input does not excite, with wheels, relative to the largest peak of the others:
/// the reference keeps it exactly zero (its left and right sums cancel to the bit); the model's
/// exponential of the wheeled plant mixes the sides at rounding: measured 6.1e-14 rad of roll on the
/// axle bump on unequal axles (2.0e-16 on the machine file), beside peaks of 0.2 m. Without wheels the model holds it exactly zero.
const UNEXCITED_WHEELED_REL: f64 = 1e-12;

/// Fraction of an RK4 step by which the end stages move inside it (the road is evaluated at the
/// one-sided limits); moves the input by ~1e-9 h |z_r'|, far below the tolerance.
const INSIDE_STEP: f64 = 1e-9;

/// The machine of section 3 with its centre of mass moved back: heave and pitch couple.
fn coupled() -> Machine {
    Machine {
        l1_m: 1.5,
        l2_m: 2.5,
        ..Machine::paper_mmt45()
    }
}

/// (x_w, s_w) of eq. (2) for the wheels fd, fs, sd, ss: front / rear arm and right / left sign.
fn wheel_arms(m: &Machine) -> [(f64, f64); 4] {
    [(m.l1_m, 1.0), (m.l1_m, -1.0), (-m.l2_m, 1.0), (-m.l2_m, -1.0)]
}

/// The right-hand side of the equations of motion of the module docs in the plain state
/// x = (q, q'), q = (z, th1, th2) and with wheels (z_u,fd, .., z_u,ss), for the road `road` and
/// actuator forces `u`.
fn equations_of_motion(m: &Machine, x: &[f64], (z, zd): RoadInputs, u: [f64; 4]) -> Vec<f64> {
    let n = x.len() / 2;
    let (q, qd) = x.split_at(n);
    let (k, c, l) = (m.k_n_m, m.c_n_s_m, m.half_track_m);
    let mut acc = vec![0.0; n];
    for (i, &(x_w, s_w)) in wheel_arms(m).iter().enumerate() {
        let rise = q[0] + x_w * q[1] + s_w * l * q[2];
        let rise_rate = qd[0] + x_w * qd[1] + s_w * l * qd[2];
        let p = match m.suspension {
            None => -(k * (rise - z[i]) + c * (rise_rate - zd[i])) + u[i],
            Some(s) => {
                let a = s.of(Wheel::ALL[i]);
                let p = -a.k_s_n_m * (rise - q[3 + i]) - a.c_s_n_s_m * (rise_rate - qd[3 + i]) + u[i];
                let tire = -k * (q[3 + i] - z[i]) - c * (qd[3 + i] - zd[i]);
                acc[3 + i] = (tire - p) / a.m_u_kg;
                p
            }
        };
        acc[0] += p / m.mass_kg;
        acc[1] += x_w * p / m.j1_pitch_kg_m2;
        acc[2] += s_w * l * p / m.j2_roll_kg_m2;
    }
    qd.iter().copied().chain(acc).collect()
}

/// RK4 on the equations of motion from `x0` for `steps` output steps of `dt`, `substeps` RK4 steps
/// each, the actuator force held over each output step (zero-order hold, as the model's); the state
/// at every output step. Its step must put every kink of the road (where z_r' jumps) on a step
/// boundary.
fn rk4(
    m: &Machine,
    road: &dyn Fn(f64) -> RoadInputs,
    actuator: &dyn Fn(f64) -> [f64; 4],
    x0: Vec<f64>,
    (dt, substeps, steps): (f64, usize, usize),
) -> Vec<Vec<f64>> {
    // The road inputs come in the machine crate's wheel order; the arms above are in the paper's.
    let labels = Wheel::ALL.map(|w| w.paper_label());
    assert_eq!(labels, ["fd", "fs", "sd", "ss"], "wheel order of the road inputs");
    let h = dt / substeps as f64;
    let f = |t: f64, x: &[f64], u: [f64; 4]| equations_of_motion(m, x, road(t), u);
    let add = |x: &[f64], k: &[f64], s: f64| -> Vec<f64> { x.iter().zip(k).map(|(a, b)| a + s * b).collect() };
    let mut x = x0;
    let mut out = vec![x.clone()];
    for n in 0..steps {
        let u = actuator(n as f64 * dt);
        for j in 0..substeps {
            let t = (n * substeps + j) as f64 * h;
            // The end stages see the road from inside the step, so a kink of the road on a step
            // boundary does not cost RK4 its order.
            let k1 = f(t + INSIDE_STEP * h, &x, u);
            let k2 = f(t + h / 2.0, &add(&x, &k1, h / 2.0), u);
            let k3 = f(t + h / 2.0, &add(&x, &k2, h / 2.0), u);
            let k4 = f(t + (1.0 - INSIDE_STEP) * h, &add(&x, &k3, h), u);
            x = (0..x.len())
                .map(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
                .collect();
        }
        out.push(x.clone());
    }
    out
}

/// The plain state (q, q') of every sample of a trace: the body's, then with wheels the wheels'.
fn states(t: &Trace) -> Vec<Vec<f64>> {
    (0..t.len())
        .map(|n| {
            let (mut q, mut qd) = (t.q[n].to_vec(), t.qd[n].to_vec());
            if t.has_wheels() {
                q.extend(t.wheels[n].z_m);
                qd.extend(t.wheels[n].zd_m_s);
            }
            q.into_iter().chain(qd).collect()
        })
        .collect()
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// The model's states against the reference's, q and q' of every coordinate as a fraction of the
/// reference's peak, below `tolerance`. A coordinate the input does not excite (the reference
/// identically zero) must be exactly zero in the model too. Returns the reference's peak of each q.
fn compare(model: &[Vec<f64>], reference: &[Vec<f64>], tolerance: f64, what: &str) -> Vec<f64> {
    assert_eq!(reference.len(), model.len());
    let n = reference[0].len() / 2;
    let series = |s: &[Vec<f64>], i: usize| -> Vec<f64> { s.iter().map(|x| x[i]).collect() };
    let peak_of = |x: &[f64]| x.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let peaks: Vec<f64> = (0..n).map(|i| peak_of(&series(reference, i))).collect();
    // With wheels the exponential of the 14-state plant mixes the sides in its rounding.
    let unexcited = if n > 3 {
        UNEXCITED_WHEELED_REL * peak_of(&peaks)
    } else {
        0.0
    };
    let mut worst = 0.0f64;
    for (i, &peak) in peaks.iter().enumerate() {
        let (exact, rk) = (series(model, i), series(reference, i));
        if peak == 0.0 {
            let moved = peak_of(&exact);
            println!("{what}, coord {i}: not excited, the model moves {moved:.2e}");
            assert!(
                moved <= unexcited,
                "{what}, coord {i}: not excited, yet the model moves {moved:e}"
            );
            continue;
        }
        let err = max_abs_diff(&exact, &rk) / peak;
        assert!(
            err < tolerance,
            "{what}, coord {i}: max |exact - rk4| / peak = {err:e} (peak {peak:e})"
        );
        let (exact_v, rk_v) = (series(model, n + i), series(reference, n + i));
        let peak_v = rk_v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let err_v = max_abs_diff(&exact_v, &rk_v) / peak_v;
        assert!(
            err_v < tolerance,
            "{what}, coord {i}: velocity error / peak = {err_v:e}"
        );
        worst = worst.max(err).max(err_v);
    }
    println!("{what}: worst |exact - rk4| / peak of q and q' {worst:.2e}");
    peaks
}

/// The model's exact response (dt = 1e-4 s) on `terrain` against RK4 at dt / 10 ([`compare`]).
fn compare_with_rk4(m: &Machine, terrain: &Terrain, initial: InitialState, what: &str) -> Vec<f64> {
    let (duration, dt, substeps) = (2.0, 1e-4, 10);
    let trace = response(m, Variant::Derived, terrain, initial, duration, dt);
    let wheels = if m.suspension.is_some() { 4 } else { 0 };
    let x0: Vec<f64> = initial
        .q
        .iter()
        .chain(&[0.0; 4][..wheels])
        .chain(&initial.qd)
        .chain(&[0.0; 4][..wheels])
        .copied()
        .collect();
    let steps = trace.len() - 1;
    let reference = rk4(m, &road_inputs(m, terrain), &|_| [0.0; 4], x0, (dt, substeps, steps));
    compare(&states(&trace), &reference, RK4_REL_TOL, what)
}

/// The machines, each without and with wheel coordinates: the machine files (the paper's machine and
/// the axle-suspension machine, l1 = l2) and the coupled machine on its tires and on unequal axles.
fn machines() -> [(String, Machine); 4] {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../validation/machines");
    let file = |name: &str| {
        (
            name.to_string(),
            Machine::load(&dir.join(name)).expect("the machine file loads"),
        )
    };
    [
        file("mmt45.toml"),
        file("mmt45-axle-suspension.toml"),
        ("coupled, body on its tires".to_string(), coupled()),
        (
            "coupled, on unequal axles".to_string(),
            crate::common::on_unequal_axles(coupled()),
        ),
    ]
}

#[test]
fn free_response_matches_rk4() {
    for (name, m) in machines() {
        let what = format!("{name}, free (Fig. 2 start)");
        let peaks = compare_with_rk4(&m, &Terrain::Flat, InitialState::PAPER_FIG2, &what);
        assert!(
            peaks.iter().all(|&p| p > 0.0),
            "{what}: every coordinate starts moving: {peaks:?}"
        );
    }
}

#[test]
fn bump_response_matches_rk4() {
    for (name, m) in machines() {
        // Section 4: z = 0.2 sin(w t) under the front-right wheel with w ~ 11 rad/s, the passage made
        // exactly 0.28 s (w = 11.22 rad/s) so that the four kinks of the road (front at 0.1 s and
        // 0.38 s, rear at 0.82 s and 1.10 s: l1 + l2 = 4 m at 20 km/h takes 0.72 s) fall on RK4 steps.
        let terrain = Terrain::Bump {
            height_m: 0.2,
            length_m: m.speed_m_s * 0.28,
            start_x_m: m.l1_m + m.speed_m_s * 0.1,
            track: Track::Right,
        };
        let what = format!("{name}, one-track bump");
        let peaks = compare_with_rk4(&m, &terrain, InitialState::REST, &what);
        assert!(
            peaks.iter().all(|&p| p > 0.0),
            "{what}: a one-track bump excites every coordinate: {peaks:?}"
        );
    }
}

#[test]
fn axle_bump_response_matches_rk4_and_does_not_roll() {
    for (name, m) in machines() {
        // A bump across both tracks met by the front axle at 0.1 s, lasting 0.28 s (w = pi / 0.28),
        // the kinks on RK4 steps as above: heave and pitch are excited and coupled, roll is not.
        let terrain = TerrainSpec::Bump {
            height_m: 0.2,
            omega_rad_s: std::f64::consts::PI / 0.28,
            axle: Axle::Front,
            reach_time_s: 0.1,
            track: Track::Both,
        }
        .resolve(&m)
        .unwrap();
        // Roll: the reference stays exactly zero, so `compare` holds the model to exactly zero.
        let what = format!("{name}, axle bump");
        let peaks = compare_with_rk4(&m, &terrain, InitialState::REST, &what);
        assert!(
            peaks[0] > 0.0 && peaks[1] > 0.0,
            "{what}: heave and pitch excited: {peaks:?}"
        );
        assert_eq!(peaks[2], 0.0, "{what}: a symmetric bump must not roll the machine");
    }
}

/// A smooth (1 - cos) bump of height `a` m and duration `d` s starting at `t0`: (height, rate).
fn smooth_bump(a: f64, d: f64, t0: f64, t: f64) -> (f64, f64) {
    if t <= t0 || t >= t0 + d {
        return (0.0, 0.0);
    }
    let w = std::f64::consts::TAU / d;
    (
        0.5 * a * (1.0 - (w * (t - t0)).cos()),
        0.5 * a * w * (w * (t - t0)).sin(),
    )
}

/// With wheels, held actuator forces between corner and wheel as well: four smooth bumps of their
/// own under the four wheels, a square wave and a sinusoid of force, the exact response at
/// h = 5e-4 s against RK4 at h / 10 within [`HELD_RK4_REL_TOL`]; every coordinate moves.
#[test]
fn held_actuator_forces_with_wheels_match_rk4() {
    let m = crate::common::on_unequal_axles(coupled());
    let road = |t: f64| -> RoadInputs {
        let parts = [
            smooth_bump(0.05, 0.2, 0.1, t),
            smooth_bump(0.03, 0.3, 0.15, t),
            smooth_bump(0.05, 0.2, 0.8, t),
            smooth_bump(0.03, 0.3, 0.85, t),
        ];
        (parts.map(|p| p.0), parts.map(|p| p.1))
    };
    let (dt, substeps, steps) = (5e-4, 10, 3000);
    // Actuator forces: a square wave and a sinusoid, held per exact step.
    let actuator = |t: f64| {
        [
            if (t * 3.0).fract() < 0.5 { 800.0 } else { -800.0 },
            0.0,
            600.0 * (std::f64::consts::TAU * 1.7 * t).sin(),
            -300.0,
        ]
    };
    let matrices = WheeledMatrices::new(&m, m.suspension.as_ref().unwrap());
    let stepper = WheeledStepper::try_new(&m, &matrices, dt).unwrap();
    let trace = stepper.run_trace_every(&m, &road, Some(&actuator), WheeledState::REST, steps, 1);
    let reference = rk4(&m, &road, &actuator, vec![0.0; 14], (dt, substeps, steps));
    let peaks = compare(&states(&trace), &reference, HELD_RK4_REL_TOL, "held actuator forces");
    assert!(peaks.iter().all(|&p| p > 0.0), "every coordinate moves: {peaks:?}");
}
