//! The frequency-domain model of the paper's machine at 2,000 log-spaced frequencies over
//! 0.1..100 Hz: the per-wheel transfer functions of all ten outputs (q, q'', tire forces; 10x4
//! complex), the same with the track sums (the wheelbase delay), the output PSDs of a random road
//! on them, and the band RMS over 0.1..100 Hz (its own adaptive nodes).

use std::f64::consts::TAU;

use divan::Bencher;
use divan::counter::ItemsCount;
use ridecheck_machine::Machine;
use ridecheck_model::{
    Matrices, SpectralModel, Variant,
    spectral::{PowerLawRoad, wheel_transfer},
};

/// Frequencies per run, log-spaced over [`BAND_HZ`].
const FREQUENCIES: usize = 2000;
/// The band of the frequencies and of the band RMS, Hz.
const BAND_HZ: (f64, f64) = (0.1, 100.0);
/// Timed runs per bench: a run takes about a millisecond.
const SAMPLES: u32 = 21;

/// The id every bench of this module carries.
fn id() -> [String; 1] {
    [format!(
        "mmt45 derived, {FREQUENCIES} frequencies {}..{} Hz",
        BAND_HZ.0, BAND_HZ.1
    )]
}

fn frequencies_hz() -> Vec<f64> {
    let ratio = BAND_HZ.1 / BAND_HZ.0;
    (0..FREQUENCIES)
        .map(|i| BAND_HZ.0 * ratio.powf(i as f64 / (FREQUENCIES - 1) as f64))
        .collect()
}

/// A road of any level: the timing does not depend on it.
const ROAD: PowerLawRoad = PowerLawRoad {
    gd_n0_m3: 1e-5,
    waviness: 2.0,
    band_cycles_m: None,
    coherence: 0.0,
};

fn model() -> SpectralModel {
    SpectralModel::new(&Machine::paper_mmt45(), Variant::Derived).expect("the paper's machine moves")
}

#[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
fn per_wheel_transfer(bencher: Bencher, _run: &str) {
    let machine = Machine::paper_mmt45();
    let matrices = Matrices::new(&machine, Variant::Derived);
    let freq_hz = frequencies_hz();
    bencher.counter(ItemsCount::new(FREQUENCIES)).bench_local(|| {
        freq_hz
            .iter()
            .map(|f| wheel_transfer(&machine, &matrices, TAU * f).expect("finite").h[(0, 0)].re)
            .sum::<f64>()
    });
}

#[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
fn track_transfer(bencher: Bencher, _run: &str) {
    let model = model();
    let freq_hz = frequencies_hz();
    bencher.counter(ItemsCount::new(FREQUENCIES)).bench_local(|| {
        freq_hz
            .iter()
            .map(|f| model.track_transfer(TAU * f).expect("finite").left[0].re)
            .sum::<f64>()
    });
}

#[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
fn output_psd(bencher: Bencher, _run: &str) {
    let model = model();
    let freq_hz = frequencies_hz();
    bencher
        .counter(ItemsCount::new(FREQUENCIES))
        .bench_local(|| model.output_psd(&ROAD, &freq_hz).expect("finite").psd[0][0]);
}

#[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
fn band_rms(bencher: Bencher, _run: &str) {
    let model = model();
    bencher.bench_local(|| model.band_rms(&ROAD, BAND_HZ.0, BAND_HZ.1).expect("finite").mean_square[0]);
}
