//! The symmetric motion on a symmetric road is unstable in roll once wheels leave it. On the
//! section-4 sine road z_i = 0.2 sin(5.5 t) (left and right in phase) the tires lift off from
//! 0.17 s on; a roll perturbation th2(0) then grows as e^(lambda t) with the same lambda whatever
//! its size (1e-12 to 1e-6 rad), whatever the step, and in an independent integration of the same
//! rigid body on unilateral tires (eq. 2 geometry, RK4): a physical instability, not an artefact of
//! the solver or of round-off. The start of the growth is what round-off set before; a seed
//! ([`TwinConfig::roll_seed_rad`]) far above the solver's own asymmetry makes it a known value.

use ridecheck_machine::{InitialState, Machine};
use ridecheck_twin::{SYMMETRIC_ROLL_SEED_RAD, TireModel, TwinConfig, simulate};

use crate::roll::{envelope, envelope_at, growth_rate, rk4_unilateral_roll, road};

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

/// ln(envelope) slope over [`FIT_S`], 1/s, and the envelope at 0.75 s.
fn growth(t_s: &[f64], th2: &[f64]) -> (f64, f64) {
    let env = envelope(t_s, th2, WINDOW_S);
    (growth_rate(&env, FIT_S.0, FIT_S.1), envelope_at(&env, 0.75, WINDOW_S))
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
    let (t, th2) = rk4_unilateral_roll(&m, 1e-6, 1e-5, duration_s);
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
            ..InitialState::REST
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
