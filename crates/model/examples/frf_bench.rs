//! Times the frequency-domain model of the paper's machine: the per-wheel transfer functions of all
//! ten outputs (q, q'', tire forces; 10x4 complex) at 2,000 frequencies, the same with the track sums
//! (wheelbase delay), and the output PSDs of a random road on them. Goal: the 2,000 per-wheel
//! transfer matrices in under 5 ms.
//!
//! Run by hand: `cargo run --release -p ridecheck-model --example frf_bench`.

use std::f64::consts::TAU;

use ridecheck_machine::Machine;
use ridecheck_model::{
    Matrices, SpectralModel, Variant,
    spectral::{PowerLawRoad, wheel_transfer},
};

/// Timed runs per case; the median is reported.
const RUNS: usize = 21;
/// Frequencies per run, log-spaced over 0.1..100 Hz.
const FREQUENCIES: usize = 2000;
/// The goal for the per-wheel transfer matrices at all frequencies, ms.
const GOAL_MS: f64 = 5.0;

mod timing;

/// [`timing::median_ms`] over [`RUNS`] runs.
fn median_ms<T>(f: impl FnMut() -> T) -> (f64, f64) {
    timing::median_ms(RUNS, f)
}

fn main() {
    let machine = Machine::paper_mmt45();
    let matrices = Matrices::new(&machine, Variant::Derived);
    let model = SpectralModel::new(&machine, Variant::Derived).expect("the paper's machine moves");
    let freq_hz: Vec<f64> = (0..FREQUENCIES)
        .map(|i| 0.1 * 1000f64.powf(i as f64 / (FREQUENCIES - 1) as f64))
        .collect();
    let road = PowerLawRoad {
        // Any level: the timing does not depend on it.
        gd_n0_m3: 1e-5,
        waviness: 2.0,
        band_cycles_m: None,
        coherence: 0.0,
    };
    println!("frequency domain, {FREQUENCIES} frequencies, {RUNS} runs: median (fastest) ms; goal < {GOAL_MS} ms");
    let (median, fastest) = median_ms(|| {
        freq_hz
            .iter()
            .map(|f| wheel_transfer(&machine, &matrices, TAU * f).unwrap().h[(0, 0)].re)
            .sum::<f64>()
    });
    let verdict = if median < GOAL_MS { "ok" } else { "SLOWER THAN GOAL" };
    println!(
        "  per-wheel H (10x4)          {median:7.3} ({fastest:7.3}) ms  {:6.1} ns/frequency  {verdict}",
        median * 1e6 / FREQUENCIES as f64
    );
    let (median, fastest) = median_ms(|| {
        freq_hz
            .iter()
            .map(|f| model.track_transfer(TAU * f).unwrap().left[0].re)
            .sum::<f64>()
    });
    println!(
        "  + track sums with delay     {median:7.3} ({fastest:7.3}) ms  {:6.1} ns/frequency",
        median * 1e6 / FREQUENCIES as f64
    );
    let (median, fastest) = median_ms(|| model.output_psd(&road, &freq_hz).unwrap().psd[0][0]);
    println!(
        "  + output PSDs (all 10)      {median:7.3} ({fastest:7.3}) ms  {:6.1} ns/frequency",
        median * 1e6 / FREQUENCIES as f64
    );
    let (median, fastest) = median_ms(|| model.band_rms(&road, 0.1, 100.0).unwrap().mean_square[0]);
    let nodes = model.band_rms(&road, 0.1, 100.0).unwrap().nodes;
    println!("  band RMS 0.1..100 Hz        {median:7.3} ({fastest:7.3}) ms  ({nodes} nodes)");
}
