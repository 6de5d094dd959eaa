//! The exact response of the model against an independent integration. For l1 != l2 heave and
//! pitch couple and no closed form is at hand; the reference is a classical RK4 integration, at a
//! step ten times smaller than the model's output step, of the equations of motion written out here
//! by hand from eq. (2)-(5), so that a wrong matrix of the model (B, M, C, K, Kr, Cr) would show as
//! well as a wrong stepper. Nothing of the model but its response is used.
//!
//! Eq. (2): the tire under wheel w deflects by delta_w = z + x_w th1 + s_w l th2 - z_w, with
//! x_w = +l1 front, -l2 rear and s_w = +1 right, -1 left, in the wheel order fd, fs, sd, ss.
//! Eq. (3)-(5): T = (m z'^2 + J1 th1'^2 + J2 th2'^2) / 2, V = (k/2) sum_w delta_w^2,
//! D = (c/2) sum_w delta_w'^2. Lagrange's equations, with the tire force F_w = k delta_w + c delta_w'
//! (the dynamic part, pushing the chassis down when positive):
//! ```text
//! m  z''   = - sum_w F_w
//! J1 th1'' = - sum_w x_w F_w
//! J2 th2'' = - sum_w s_w l F_w
//! ```

use ridecheck_machine::{Axle, InitialState, Machine, Terrain, TerrainSpec, Track, Wheel};
use ridecheck_model::{Variant, response};

/// Exact model (FOH, dt = 1e-4 s) vs RK4 at 1e-5 s, as a fraction of the peak: on a bump the FOH
/// interpolates z_r linearly, an O(dt^2) input error (h^2/8 max|z_r''| ~ 3e-8 m on 0.2 m); measured
/// 1.0e-7 at dt = 1e-4 s and 2.6e-8 at 5e-5 s (RK4's own error is ~1e-12 here).
const RK4_REL_TOL: f64 = 1e-6;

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

/// RK4 on the equations of motion of the module docs in the plain state (q, q'). Its step must
/// put every kink of the road (where z_r' jumps) on a step boundary.
fn rk4(m: &Machine, terrain: &Terrain, initial: InitialState, duration_s: f64, h: f64, every: usize) -> Vec<[f64; 6]> {
    // The road inputs come in the machine crate's wheel order; the arms above are in the paper's.
    let labels = Wheel::ALL.map(|w| w.paper_label());
    assert_eq!(labels, ["fd", "fs", "sd", "ss"], "wheel order of the road inputs");
    let arms = wheel_arms(m);
    let (k, c, l) = (m.k_n_m, m.c_n_s_m, m.half_track_m);
    let inertia = [m.mass_kg, m.j1_pitch_kg_m2, m.j2_roll_kg_m2];
    let f = |t: f64, x: &[f64; 6]| -> [f64; 6] {
        let z = terrain.wheel_heights_m(m, t);
        let zd = terrain.wheel_rates_m_s(m, t);
        let mut generalized = [0.0; 3];
        for (w, &(x_w, s_w)) in arms.iter().enumerate() {
            let delta = x[0] + x_w * x[1] + s_w * l * x[2] - z[w];
            let delta_rate = x[3] + x_w * x[4] + s_w * l * x[5] - zd[w];
            let force = k * delta + c * delta_rate;
            generalized[0] -= force;
            generalized[1] -= x_w * force;
            generalized[2] -= s_w * l * force;
        }
        [
            x[3],
            x[4],
            x[5],
            generalized[0] / inertia[0],
            generalized[1] / inertia[1],
            generalized[2] / inertia[2],
        ]
    };
    let add = |x: &[f64; 6], k: &[f64; 6], s: f64| -> [f64; 6] { std::array::from_fn(|i| x[i] + s * k[i]) };
    let mut x = [
        initial.q[0],
        initial.q[1],
        initial.q[2],
        initial.qd[0],
        initial.qd[1],
        initial.qd[2],
    ];
    let steps = (duration_s / h).round() as usize;
    let mut out = vec![x];
    for n in 0..steps {
        let t = n as f64 * h;
        // The end stages see the road from inside the step, so a kink of the road on a step
        // boundary does not cost RK4 its order.
        let k1 = f(t + INSIDE_STEP * h, &x);
        let k2 = f(t + h / 2.0, &add(&x, &k1, h / 2.0));
        let k3 = f(t + h / 2.0, &add(&x, &k2, h / 2.0));
        let k4 = f(t + (1.0 - INSIDE_STEP) * h, &add(&x, &k3, h));
        x = std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        if (n + 1) % every == 0 {
            out.push(x);
        }
    }
    out
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// The model's exact response (dt = 1e-4 s) against RK4 at dt / 10, q and q' of every coordinate
/// as a fraction of the reference's peak. A coordinate the input does not excite (the reference
/// identically zero) must be exactly zero in the model too. Returns the reference's peak of q.
fn compare_with_rk4(m: &Machine, terrain: &Terrain, initial: InitialState, what: &str) -> [f64; 3] {
    let (duration, dt, substeps) = (2.0, 1e-4, 10);
    let trace = response(m, Variant::Derived, terrain, initial, duration, dt);
    let reference = rk4(m, terrain, initial, duration, dt / substeps as f64, substeps);
    assert_eq!(reference.len(), trace.len());
    let mut peaks = [0.0; 3];
    for i in 0..3 {
        let exact = trace.q_series(i);
        let rk: Vec<f64> = reference.iter().map(|x| x[i]).collect();
        let peak = rk.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        peaks[i] = peak;
        if peak == 0.0 {
            assert!(
                exact.iter().all(|&x| x == 0.0),
                "{what}, coord {i}: not excited, yet the model moves"
            );
            continue;
        }
        let err = max_abs_diff(&exact, &rk) / peak;
        assert!(
            err < RK4_REL_TOL,
            "{what}, coord {i}: max |exact - rk4| / peak = {err:e} (peak {peak:e})"
        );
        let exact_v: Vec<f64> = trace.qd.iter().map(|q| q[i]).collect();
        let rk_v: Vec<f64> = reference.iter().map(|x| x[3 + i]).collect();
        let peak_v = rk_v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let err_v = max_abs_diff(&exact_v, &rk_v) / peak_v;
        eprintln!("{what}, coord {i}: |exact - rk4| / peak: q {err:e}, q' {err_v:e}");
        assert!(
            err_v < RK4_REL_TOL,
            "{what}, coord {i}: velocity error / peak = {err_v:e}"
        );
    }
    peaks
}

#[test]
fn coupled_free_response_matches_rk4() {
    let peaks = compare_with_rk4(&coupled(), &Terrain::Flat, InitialState::PAPER_FIG2, "coupled free");
    assert!(
        peaks.iter().all(|&p| p > 0.0),
        "every coordinate starts moving: {peaks:?}"
    );
}

#[test]
fn coupled_bump_response_matches_rk4() {
    let m = coupled();
    // Section 4: z = 0.2 sin(w t) under the front-right wheel with w ~ 11 rad/s, the passage made
    // exactly 0.28 s (w = 11.22 rad/s) so that the four kinks of the road (front at 0.1 s and
    // 0.38 s, rear at 0.82 s and 1.10 s: l1 + l2 = 4 m at 20 km/h takes 0.72 s) fall on RK4 steps.
    let terrain = Terrain::Bump {
        height_m: 0.2,
        length_m: m.speed_m_s * 0.28,
        start_x_m: m.l1_m + m.speed_m_s * 0.1,
        track: Track::Right,
    };
    let peaks = compare_with_rk4(&m, &terrain, InitialState::REST, "coupled bump");
    assert!(
        peaks.iter().all(|&p| p > 0.0),
        "a one-track bump excites every coordinate: {peaks:?}"
    );
}

#[test]
fn coupled_axle_bump_response_matches_rk4_and_does_not_roll() {
    let m = coupled();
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
    // Roll: the reference stays exactly zero, so compare_with_rk4 holds the model to exactly zero.
    let peaks = compare_with_rk4(&m, &terrain, InitialState::REST, "coupled axle bump");
    assert!(peaks[0] > 0.0 && peaks[1] > 0.0, "heave and pitch excited: {peaks:?}");
    assert_eq!(peaks[2], 0.0, "a symmetric bump must not roll the machine");
}
