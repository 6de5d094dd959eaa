//! The symmetric motion on a symmetric road is unstable in roll once wheels leave it. On the
//! section-4 sine road z_i = 0.2 sin(5.5 t) (left and right in phase) the tires lift off from
//! 0.17 s on; a roll perturbation th2(0) then grows as e^(lambda t) with the same lambda whatever
//! its size (1e-12 to 1e-6 rad), whatever the step, and in an independent integration of the same
//! rigid body on unilateral tires (eq. 2 geometry, RK4): a physical instability, not an artefact of
//! the solver or of round-off. The start of the growth is what round-off set before; a seed
//! ([`TwinConfig::roll_seed_rad`]) far above the solver's own asymmetry makes it a known value.

use ridecheck_machine::{Axle, InitialState, Machine, Terrain, TerrainSpec, Wheel};
use ridecheck_twin::{SYMMETRIC_ROLL_SEED_RAD, TireModel, TwinConfig, simulate};

/// Windows of the envelope max |th2|, s: longer than a roll period on the ground (63 ms).
const WINDOW_S: f64 = 0.1;
/// The fit of ln(envelope): from the road's arrival at the front axle over the first lift-off
/// cycles, while the largest seed (1e-6 rad) stays linear (below 2e-4 rad until 0.8 s).
const FIT_S: (f64, f64) = (0.1, 0.8);
/// The rates of the seeds and of the independent integrator agree within this fraction: measured
/// 6.51-6.87 /s (5 % apart; 1e-9 rad is the seed nearest the solver's own asymmetry of 1.2e-10 rad,
/// which adds to it). A numerical artefact would change with the seed or the step by far more.
const RATE_AGREEMENT: f64 = 0.1;
/// Growth over the fit interval of the seeds that dominate the solver's asymmetry, th2(0.75 s) /
/// seed: the twin's and the independent integrator's agree within this (measured 1.9 %).
const GROWTH_AGREEMENT: f64 = 0.05;

fn road(m: &Machine) -> Terrain {
    TerrainSpec::Sinusoid {
        amplitude_m: 0.2,
        omega_rad_s: 5.5,
        axle: Axle::Front,
        reach_time_s: 0.1,
        crest_angle_rad: 0.0,
    }
    .resolve(m)
    .unwrap()
}

/// (window centre, max |th2|) of a roll series.
fn envelope(t_s: &[f64], th2: &[f64]) -> Vec<(f64, f64)> {
    let n = (t_s[t_s.len() - 1] / WINDOW_S).floor() as usize;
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

/// Least-squares slope of ln(envelope) over [`FIT_S`], 1/s, and the envelope at 0.75 s.
fn growth(t_s: &[f64], th2: &[f64]) -> (f64, f64) {
    let env = envelope(t_s, th2);
    let pts: Vec<(f64, f64)> = env
        .iter()
        .filter(|(t, e)| *t > FIT_S.0 && *t < FIT_S.1 && *e > 0.0)
        .map(|(t, e)| (*t, e.ln()))
        .collect();
    let n = pts.len() as f64;
    let mt = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let num: f64 = pts.iter().map(|p| (p.0 - mt) * (p.1 - my)).sum();
    let den: f64 = pts.iter().map(|p| (p.0 - mt).powi(2)).sum();
    let at = env.iter().find(|(c, _)| (c - 0.75).abs() < 1e-9).map(|e| e.1).unwrap();
    (num / den, at)
}

fn twin(m: &Machine, seed: f64, duration_s: f64) -> (Vec<f64>, Vec<f64>) {
    let config = TwinConfig {
        tires: TireModel::Unilateral,
        sample_every: 10,
        roll_seed_rad: seed,
        ..TwinConfig::default()
    };
    let run = simulate(m, &road(m), InitialState::REST, duration_s, &config).unwrap();
    (run.trace.t_s, run.trace.q.iter().map(|q| q[2]).collect())
}

/// The same body without rapier: M q'' = sum_w B_w^T (F_w - G_w), B_w the corner rows of eq. (2),
/// F_w = max(0, G_w - k delta_w - c delta_w') with delta = B q - z_r; classical RK4 at 1e-5 s.
fn independent(m: &Machine, seed: f64, duration_s: f64) -> (Vec<f64>, Vec<f64>) {
    let terrain = road(m);
    let g = m.static_loads_n();
    let rows = Wheel::ALL.map(|w| m.corner_row(w));
    let inertia = [m.mass_kg, m.j1_pitch_kg_m2, m.j2_roll_kg_m2];
    let f = |t: f64, x: [f64; 6]| -> [f64; 6] {
        let zr = terrain.wheel_heights_m(m, t);
        let zrd = terrain.wheel_rates_m_s(m, t);
        let mut acc = [0.0; 3];
        for (i, b) in rows.iter().enumerate() {
            let d = b[0] * x[0] + b[1] * x[1] + b[2] * x[2] - zr[i];
            let dd = b[0] * x[3] + b[1] * x[4] + b[2] * x[5] - zrd[i];
            let force = (g[i] - m.k_n_m * d - m.c_n_s_m * dd).max(0.0);
            for j in 0..3 {
                acc[j] += b[j] * (force - g[i]) / inertia[j];
            }
        }
        [x[3], x[4], x[5], acc[0], acc[1], acc[2]]
    };
    let h = 1e-5;
    let n = (duration_s / h).round() as usize;
    let mut x = [0.0, 0.0, seed, 0.0, 0.0, 0.0];
    let (mut ts, mut th2) = (Vec::new(), Vec::new());
    let axpy = |a: [f64; 6], b: [f64; 6], s: f64| std::array::from_fn::<f64, 6, _>(|j| a[j] + s * b[j]);
    for k in 0..=n {
        let t = k as f64 * h;
        if k % 100 == 0 {
            ts.push(t);
            th2.push(x[2]);
        }
        let k1 = f(t, x);
        let k2 = f(t + h / 2.0, axpy(x, k1, h / 2.0));
        let k3 = f(t + h / 2.0, axpy(x, k2, h / 2.0));
        let k4 = f(t + h, axpy(x, k3, h));
        x = std::array::from_fn(|j| x[j] + h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]));
    }
    (ts, th2)
}

#[test]
fn roll_grows_at_a_rate_independent_of_the_seed_and_of_the_integrator() {
    let m = Machine::paper_mmt45();
    let duration_s = 0.9;
    let mut rates = Vec::new();
    for seed in [1e-12, 1e-9, 1e-6] {
        let (t, th2) = twin(&m, seed, duration_s);
        let (rate, at) = growth(&t, &th2);
        println!(
            "twin, th2(0) = {seed:e} rad: lambda = {rate:.3} /s, th2(0.75 s) / seed = {:.4e}",
            at / seed
        );
        rates.push(rate);
    }
    let (t, th2) = independent(&m, 1e-6, duration_s);
    let (rate_rk4, at_rk4) = growth(&t, &th2);
    println!(
        "independent RK4, th2(0) = 1e-6 rad: lambda = {rate_rk4:.3} /s, th2(0.75 s) / seed = {:.4e}",
        at_rk4 / 1e-6
    );
    for r in &rates {
        assert!(
            (r / rate_rk4 - 1.0).abs() < RATE_AGREEMENT,
            "rates {rates:?} vs independent {rate_rk4}"
        );
    }
    // Growth, not decay: e^(lambda 0.7 s) of at least 50.
    assert!(rate_rk4 * 0.7 > 50f64.ln(), "{rate_rk4}");
    let (t, th2) = twin(&m, 1e-6, duration_s);
    let (_, at) = growth(&t, &th2);
    assert!(
        (at / at_rk4 - 1.0).abs() < GROWTH_AGREEMENT,
        "twin {at} vs independent {at_rk4}"
    );
}

/// With the seed, the recorded peak roll of the run does not depend on round-off: a symmetric
/// heave perturbation of 1e-13 m (a few ulps of the 1 m ride height's rounding, 1000 times them)
/// moves it by < 1e-6 (measured 2e-8), and a change of the seed by 3e-10 rad (the solver's own
/// asymmetry) by < 1e-2 (measured 4.3e-3; unseeded, a 1e-9 m heave change moves it by 37 %).
#[test]
fn the_seeded_peak_roll_is_reproducible() {
    /// The peak of the seeded run is reached before this (measured at 1.85 s; the lift-off phase
    /// ends at 3.8 s and the roll then decays).
    const RUN_S: f64 = 3.0;
    let m = Machine::paper_mmt45();
    let peak = |seed: f64, z0: f64| {
        let config = TwinConfig {
            tires: TireModel::Unilateral,
            sample_every: 10,
            roll_seed_rad: seed,
            ..TwinConfig::default()
        };
        let initial = InitialState {
            q: [z0, 0.0, 0.0],
            qd: [0.0; 3],
        };
        let run = simulate(&m, &road(&m), initial, RUN_S, &config).unwrap();
        run.trace.q.iter().fold(0.0_f64, |a, q| a.max(q[2].abs()))
    };
    let seed = SYMMETRIC_ROLL_SEED_RAD;
    let p0 = peak(seed, 0.0);
    let p_round = peak(seed, 1e-13);
    let p_solver = peak(seed + 3e-10, 0.0);
    println!("seeded peak roll {p0:.6e} rad; heave + 1e-13 m: {p_round:.6e}; seed + 3e-10 rad: {p_solver:.6e}");
    assert!((p_round / p0 - 1.0).abs() < 1e-6, "{p_round} vs {p0}");
    assert!((p_solver / p0 - 1.0).abs() < 1e-2, "{p_solver} vs {p0}");
    assert!((1.0e-2..1.1e-2).contains(&p0), "{p0}");
}
