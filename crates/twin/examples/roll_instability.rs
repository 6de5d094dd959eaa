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
//! `cargo run --release --example roll_instability` (from the repository root).

#[path = "../tests/support/roll.rs"]
mod roll;

use ridecheck_machine::{InitialState, Machine, Wheel};
use ridecheck_twin::{TireModel, TwinConfig, simulate};

use roll::{envelope_at, rk4_unilateral_roll, road};

/// [`roll::envelope`] in windows of [`WINDOW_S`].
fn envelope(t_s: &[f64], th2: &[f64]) -> Vec<(f64, f64)> {
    roll::envelope(t_s, th2, WINDOW_S)
}

/// [`roll::growth_rate`] over the fit interval.
fn growth_rate(env: &[(f64, f64)]) -> f64 {
    roll::growth_rate(env, FIT_FROM_S, FIT_TO_S)
}

/// The envelope at `t`.
fn at(env: &[(f64, f64)], t: f64) -> f64 {
    envelope_at(env, t, WINDOW_S)
}

/// Length of the runs, s (as forced-sine).
const RUN_S: f64 = 10.0;
/// Windows of the envelope, s: longer than a roll period on the ground (2 pi / 100 = 63 ms).
const WINDOW_S: f64 = 0.1;
/// The fit: from the front axle's arrival (0.1 s) over the first lift-off cycles, before the
/// largest seed (1e-6 rad) leaves the linear range (its roll stays below 2e-4 rad until 0.8 s).
const FIT_FROM_S: f64 = 0.1;
const FIT_TO_S: f64 = 0.8;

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
        let (t, th2) = rk4_unilateral_roll(&m, seed, 1e-5, RUN_S);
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
