//! Is the symmetric motion of the unilateral twin on the symmetric sine road unstable in roll?
//!
//! On `forced-sine` (z_i = 0.2 sin(5.5 t), left and right in phase) the linear model's roll is
//! zero, yet the unilateral twin's peak roll came out between 5.6e-3 and 9.4e-3 rad, changing with
//! round-off between builds. This example seeds the roll, th2(0) = 1e-12, 1e-9, 1e-6 rad, and fits
//! the growth rate lambda of ln(max |th2| per 0.1 s window) over the first lift-off cycles; a rate
//! independent of the seed (and of the step, and of the integrator) is a physical instability of
//! the symmetric motion, not a numerical artefact. It prints:
//! - per seed: the rate, the roll per seed at 0.8 s (linear growth: the same for every seed that
//!   dominates the solver's own asymmetry) and the peak roll over the run;
//! - the same with the twin at dt / 2, and with an independent integrator of the same 3-DOF rigid
//!   body on unilateral tires (eq. 2 geometry, RK4 at 1e-5 s; no rapier);
//! - the lift-off rhythm (mean interval between lift-offs of each tire, as a pulsation) against
//!   2 p_roll / n (parametric resonance, Mathieu-like: the roll stiffness 4 k l^2 drops when an axle
//!   lifts);
//! - the rate against the roll inertia J2 (p_roll = 2 l sqrt(k / J2)), which moves p_roll off 2 p_z.
//!
//! `cargo run --release -p ridecheck-validate --example roll_instability` (from the repository root).

use ridecheck_machine::{Axle, InitialState, Machine, Terrain, TerrainSpec, Wheel};
use ridecheck_twin::{TireModel, TwinConfig, simulate};

/// The road of `forced-sine`: A = 0.2 m, w = 5.5 rad/s, front axle at its start at t = 0.1 s.
fn road(m: &Machine) -> Terrain {
    TerrainSpec::Sinusoid {
        amplitude_m: 0.2,
        omega_rad_s: 5.5,
        axle: Axle::Front,
        reach_time_s: 0.1,
        crest_angle_rad: 0.0,
    }
    .resolve(m)
    .expect("the paper's machine moves")
}

/// Length of the runs, s (as forced-sine).
const RUN_S: f64 = 10.0;
/// Windows of the envelope, s: longer than a roll period on the ground (2 pi / 100 = 63 ms).
const WINDOW_S: f64 = 0.1;
/// The fit: from the front axle's arrival (0.1 s) over the first lift-off cycles, before the
/// largest seed (1e-6 rad) leaves the linear range (its roll stays below 2e-4 rad until 0.8 s).
const FIT_FROM_S: f64 = 0.1;
const FIT_TO_S: f64 = 0.8;

/// (window centres, max |th2| per window) of a roll series sampled at `t_s`.
fn envelope(t_s: &[f64], th2: &[f64]) -> Vec<(f64, f64)> {
    let n = (t_s.last().copied().unwrap_or(0.0) / WINDOW_S).floor() as usize;
    (0..n)
        .map(|w| {
            let (a, b) = (w as f64 * WINDOW_S, (w + 1) as f64 * WINDOW_S);
            let e = t_s
                .iter()
                .zip(th2)
                .filter(|(t, _)| **t >= a && **t < b)
                .fold(0.0_f64, |m, (_, x)| m.max(x.abs()));
            (0.5 * (a + b), e)
        })
        .collect()
}

/// Least-squares slope of ln(envelope) over the fit interval, 1/s.
fn growth_rate(env: &[(f64, f64)]) -> f64 {
    let pts: Vec<(f64, f64)> = env
        .iter()
        .filter(|(t, e)| *t > FIT_FROM_S && *t < FIT_TO_S && *e > 0.0)
        .map(|(t, e)| (*t, e.ln()))
        .collect();
    let n = pts.len() as f64;
    let (st, sy) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    let (mt, my) = (st / n, sy / n);
    let (num, den) = pts.iter().fold((0.0, 0.0), |a, p| {
        (a.0 + (p.0 - mt) * (p.1 - my), a.1 + (p.0 - mt).powi(2))
    });
    num / den
}

/// The roll envelope at the window containing `t`.
fn at(env: &[(f64, f64)], t: f64) -> f64 {
    env.iter()
        .find(|(c, _)| (c - t).abs() <= 0.5 * WINDOW_S)
        .map_or(0.0, |e| e.1)
}

/// The unilateral twin from th2(0) = seed: (t, th2, tire forces).
fn twin_roll(m: &Machine, seed: f64, dt_s: f64) -> (Vec<f64>, Vec<f64>, Vec<[f64; 4]>) {
    let config = TwinConfig {
        tires: TireModel::Unilateral,
        dt_s,
        sample_every: ((1e-3 / dt_s).round() as usize).max(1),
        roll_seed_rad: seed,
        ..TwinConfig::default()
    };
    let run = simulate(m, &road(m), InitialState::REST, RUN_S, &config).expect("twin runs");
    let th2 = run.trace.q.iter().map(|q| q[2]).collect();
    (run.trace.t_s, th2, run.trace.tire_force_n)
}

/// An independent integrator of the same body: q = (z, th1, th2) about equilibrium, M q'' =
/// sum_w B_w^T (F_w - G_w) with the eq. (2) corner rows B_w and unilateral tires
/// F_w = max(0, G_w - k delta_w - c delta_w'), delta = B q - z_r; classical RK4 at `h_s`.
fn rk4_roll(m: &Machine, seed: f64, h_s: f64) -> (Vec<f64>, Vec<f64>) {
    let terrain = road(m);
    let g = m.static_loads_n();
    let rows = Wheel::ALL.map(|w| m.corner_row(w));
    let inertia = [m.mass_kg, m.j1_pitch_kg_m2, m.j2_roll_kg_m2];
    let accel = |t: f64, q: [f64; 3], qd: [f64; 3]| -> [f64; 3] {
        let zr = terrain.wheel_heights_m(m, t);
        let zrd = terrain.wheel_rates_m_s(m, t);
        let mut generalized = [0.0; 3];
        for (i, row) in rows.iter().enumerate() {
            let d = row[0] * q[0] + row[1] * q[1] + row[2] * q[2] - zr[i];
            let dd = row[0] * qd[0] + row[1] * qd[1] + row[2] * qd[2] - zrd[i];
            let f = (g[i] - m.k_n_m * d - m.c_n_s_m * dd).max(0.0);
            for j in 0..3 {
                generalized[j] += row[j] * (f - g[i]);
            }
        }
        [0, 1, 2].map(|j| generalized[j] / inertia[j])
    };
    let n = (RUN_S / h_s).round() as usize;
    let every = ((1e-3 / h_s).round() as usize).max(1);
    let (mut q, mut qd) = ([0.0, 0.0, seed], [0.0; 3]);
    let (mut ts, mut th2) = (Vec::new(), Vec::new());
    let add = |a: [f64; 3], b: [f64; 3], s: f64| [0, 1, 2].map(|j| a[j] + s * b[j]);
    for k in 0..=n {
        let t = k as f64 * h_s;
        if k % every == 0 {
            ts.push(t);
            th2.push(q[2]);
        }
        let k1v = accel(t, q, qd);
        let k1x = qd;
        let k2v = accel(t + h_s / 2.0, add(q, k1x, h_s / 2.0), add(qd, k1v, h_s / 2.0));
        let k2x = add(qd, k1v, h_s / 2.0);
        let k3v = accel(t + h_s / 2.0, add(q, k2x, h_s / 2.0), add(qd, k2v, h_s / 2.0));
        let k3x = add(qd, k2v, h_s / 2.0);
        let k4v = accel(t + h_s, add(q, k3x, h_s), add(qd, k3v, h_s));
        let k4x = add(qd, k3v, h_s);
        q = [0, 1, 2].map(|j| q[j] + h_s / 6.0 * (k1x[j] + 2.0 * k2x[j] + 2.0 * k3x[j] + k4x[j]));
        qd = [0, 1, 2].map(|j| qd[j] + h_s / 6.0 * (k1v[j] + 2.0 * k2v[j] + 2.0 * k3v[j] + k4v[j]));
    }
    (ts, th2)
}

/// Mean interval between the starts of lift-off of each tire (force becoming 0), s, over the run.
fn lift_off_interval_s(t_s: &[f64], forces: &[[f64; 4]]) -> f64 {
    let mut sum = 0.0;
    let mut count = 0;
    for wheel in Wheel::ALL {
        let w = wheel.index();
        let starts: Vec<f64> = (1..t_s.len())
            .filter(|&i| forces[i][w] <= 0.0 && forces[i - 1][w] > 0.0)
            .map(|i| t_s[i])
            .collect();
        if starts.len() >= 2 {
            sum += starts[starts.len() - 1] - starts[0];
            count += starts.len() - 1;
        }
    }
    sum / count as f64
}

fn main() {
    let m = Machine::paper_mmt45();
    let p_roll = 2.0 * m.half_track_m * (m.k_n_m / m.j2_roll_kg_m2).sqrt();
    let p_z = 2.0 * (m.k_n_m / m.mass_kg).sqrt();
    println!(
        "forced-sine, unilateral tires; p_z = {p_z:.1} rad/s, p_roll = {p_roll:.1} rad/s; fit of ln max|th2| per {WINDOW_S} s over {FIT_FROM_S}-{FIT_TO_S} s"
    );
    println!(
        "{:<30} {:>9} {:>18} {:>16}",
        "run", "lambda/s", "th2(0.75 s)/seed", "peak th2 (rad)"
    );
    let mut interval = 0.0;
    for seed in [0.0, 1e-12, 1e-9, 1e-6] {
        let (t, th2, f) = twin_roll(&m, seed, 1e-4);
        let env = envelope(&t, &th2);
        let peak = th2.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        let per_seed = if seed > 0.0 { at(&env, 0.75) / seed } else { f64::NAN };
        println!(
            "{:<30} {:>9.3} {:>18.4e} {:>16.6e}",
            format!("twin dt 1e-4, seed {seed:e}"),
            growth_rate(&env),
            per_seed,
            peak
        );
        if seed == 1e-9 {
            interval = lift_off_interval_s(&t, &f);
        }
    }
    let (_, th2, _) = twin_roll(&m, 1e-6 * (1.0 + 3e-4), 1e-4);
    let peak = th2.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    println!(
        "{:<30} {:>9} {:>18} {:>16.6e}",
        "twin dt 1e-4, seed 1e-6 + 3e-10", "", "", peak
    );
    for seed in [1e-9, 1e-6] {
        let (t, th2, _) = twin_roll(&m, seed, 5e-5);
        let env = envelope(&t, &th2);
        println!(
            "{:<30} {:>9.3} {:>18.4e}",
            format!("twin dt 5e-5, seed {seed:e}"),
            growth_rate(&env),
            at(&env, 0.75) / seed
        );
        let (t, th2) = rk4_roll(&m, seed, 1e-5);
        let env = envelope(&t, &th2);
        let peak = th2.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        println!(
            "{:<30} {:>9.3} {:>18.4e} {:>16.6e}",
            format!("3-DOF RK4 1e-5, seed {seed:e}"),
            growth_rate(&env),
            at(&env, 0.75) / seed,
            peak
        );
    }
    let omega_lift = std::f64::consts::TAU / interval;
    println!(
        "lift-off rhythm: mean interval {interval:.4} s, {omega_lift:.1} rad/s (p_z = {p_z:.1}); 2 p_roll / rhythm = {:.2}",
        2.0 * p_roll / omega_lift
    );
    println!("{:<30} {:>9} {:>10}", "J2 (kg m^2)", "lambda/s", "p_roll/p_z");
    for j2 in [640.0, 810.0, 1000.0, 1210.0, 1440.0, 2250.0, 4000.0] {
        let mj = Machine {
            j2_roll_kg_m2: j2,
            ..m.clone()
        };
        let (t, th2, _) = twin_roll(&mj, 1e-9, 1e-4);
        let pr = 2.0 * mj.half_track_m * (mj.k_n_m / j2).sqrt();
        println!(
            "{:<30} {:>9.3} {:>10.3}",
            j2,
            growth_rate(&envelope(&t, &th2)),
            pr / p_z
        );
    }
}
