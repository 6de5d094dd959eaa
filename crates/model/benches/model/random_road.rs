//! The exact response of the paper's machine to 60 s of a random two-track road at a 1e-4 s step
//! (600,001 samples, every one kept). The road is a `RoadProfile` sampled every 1 cm from
//! random-phase harmonics (two independent tracks, waviness 2, 0.05..5 cycles/m), built once,
//! untimed. `response_every_sample` is the figure to compare (the ordinary call, a fresh trace);
//! the others show where the time goes: the response kept every 10th sample, a fresh trace's memory
//! alone, the road inputs alone (a height and a slope per wheel and step), the stepping on
//! precomputed inputs and on the profile, both into a reused trace.

use std::f64::consts::TAU;
use std::hint::black_box;
use std::sync::{Arc, LazyLock};

use divan::Bencher;
use divan::counter::ItemsCount;
use ridecheck_machine::{InitialState, Machine, RoadProfile, Terrain, Trace};
use ridecheck_model::{
    Matrices, Variant, response,
    response::{ExactStepper, RoadInputs, output_steps, road_inputs},
    try_response_every,
};

use crate::DT_S;
use crate::response::fill_trace;

/// Simulated duration, s.
const DURATION_S: f64 = 60.0;
/// Profile spacing, m.
const DX_M: f64 = 0.01;
/// Harmonics per track, log-spaced over the band.
const HARMONICS: usize = 400;
/// The band of the harmonics, cycles/m.
const BAND_CYCLES_M: (f64, f64) = (0.05, 5.0);
/// Output decimation of `response_every_10th`.
const EVERY: usize = 10;
/// Timed runs per bench: a response takes about 0.1 s.
const SAMPLES: u32 = 11;
/// The seed of the harmonics' phases.
const SEED: u64 = 7;

/// The id every bench of this module carries.
fn id() -> [String; 1] {
    [format!(
        "mmt45 derived, {DURATION_S} s random road ({HARMONICS} harmonics, {DX_M} m), at {DT_S:e} s"
    )]
}

/// SplitMix64 (Steele, Lea & Flood 2014): a portable seeded generator for the phases.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A track of `samples` heights from x0 every DX_M: random-phase harmonics with amplitudes from
/// Gd(n) = Gd(n0) (n / n0)^-2 on their log-spaced bins (a_k^2 / 2 = Gd(n_k) dn_k).
fn track(rng: &mut SplitMix64, x0: f64, samples: usize) -> Vec<f64> {
    const GD_N0_M3: f64 = 1e-5;
    const N0: f64 = 0.1;
    let ratio = (BAND_CYCLES_M.1 / BAND_CYCLES_M.0).powf(1.0 / HARMONICS as f64);
    let harmonics: Vec<(f64, f64, f64)> = (0..HARMONICS)
        .map(|k| {
            let lo = BAND_CYCLES_M.0 * ratio.powi(k as i32);
            let n = lo * ratio.sqrt();
            let a = (2.0 * GD_N0_M3 * (n / N0).powi(-2) * lo * (ratio - 1.0)).sqrt();
            (TAU * n, a, TAU * rng.next_f64())
        })
        .collect();
    (0..samples)
        .map(|i| {
            let x = x0 + i as f64 * DX_M;
            harmonics.iter().map(|&(kappa, a, p)| a * (kappa * x + p).cos()).sum()
        })
        .collect()
}

/// The machine and its road, built once for every bench of the module.
static ROAD: LazyLock<(Machine, Terrain)> = LazyLock::new(|| {
    let machine = Machine::paper_mmt45();
    let mut rng = SplitMix64(SEED);
    let x0 = -machine.l2_m - 1.0;
    let samples = ((machine.l1_m + machine.speed_m_s * DURATION_S + 1.0 - x0) / DX_M).ceil() as usize;
    let left = track(&mut rng, x0, samples);
    let right = track(&mut rng, x0, samples);
    let terrain = Terrain::Profile(Arc::new(
        RoadProfile::new(x0, DX_M, left, right).expect("a valid profile"),
    ));
    (machine, terrain)
});

fn steps() -> usize {
    output_steps(DURATION_S, DT_S)
}

#[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
fn response_every_sample(bencher: Bencher, _run: &str) {
    let (machine, terrain) = &*ROAD;
    bencher
        .counter(ItemsCount::new(steps() + 1))
        .bench_local(|| response(machine, Variant::Derived, terrain, InitialState::REST, DURATION_S, DT_S).len());
}

#[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
fn response_every_10th(bencher: Bencher, _run: &str) {
    let (machine, terrain) = &*ROAD;
    bencher.counter(ItemsCount::new(steps() + 1)).bench_local(|| {
        try_response_every(
            machine,
            Variant::Derived,
            terrain,
            InitialState::REST,
            DURATION_S,
            DT_S,
            EVERY,
        )
        .expect("in range")
        .len()
    });
}

/// A fresh trace of the response's length (25 f64 per sample) allocated, filled and dropped.
#[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
fn trace_memory_only(bencher: Bencher, _run: &str) {
    let (machine, _) = &*ROAD;
    bencher
        .counter(ItemsCount::new(steps() + 1))
        .bench_local(|| fill_trace(machine, steps() + 1));
}

/// The `Terrain::Profile` lookups of `road_inputs` alone: a height and a slope per wheel and step.
#[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
fn road_inputs_alone(bencher: Bencher, _run: &str) {
    let (machine, terrain) = &*ROAD;
    let inputs = road_inputs(machine, terrain);
    let steps = steps();
    bencher.counter(ItemsCount::new(steps + 1)).bench_local(|| {
        let mut acc = 0.0;
        for n in 0..=steps {
            let (z, zd) = inputs(n as f64 * DT_S);
            acc += z[0] + zd[3];
        }
        black_box(acc)
    });
}

/// The stepping on precomputed road inputs into a reused trace.
#[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
fn run_into_table_reused(bencher: Bencher, _run: &str) {
    let (machine, terrain) = &*ROAD;
    let inputs = road_inputs(machine, terrain);
    let steps = steps();
    let table: Vec<RoadInputs> = (0..=steps).map(|n| inputs(n as f64 * DT_S)).collect();
    let lookup = |t: f64| table[((t / DT_S).round() as usize).min(steps)];
    let stepper = ExactStepper::new(machine, &Matrices::new(machine, Variant::Derived), DT_S);
    let mut trace = Trace::default();
    bencher.counter(ItemsCount::new(steps + 1)).bench_local(|| {
        stepper.run_into(&mut trace, &lookup, InitialState::REST, steps);
        trace.len()
    });
}

/// The stepping on the profile's inputs into a reused trace.
#[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
fn run_into_profile_reused(bencher: Bencher, _run: &str) {
    let (machine, terrain) = &*ROAD;
    let inputs = road_inputs(machine, terrain);
    let steps = steps();
    let stepper = ExactStepper::new(machine, &Matrices::new(machine, Variant::Derived), DT_S);
    let mut trace = Trace::default();
    bencher.counter(ItemsCount::new(steps + 1)).bench_local(|| {
        stepper.run_into(&mut trace, &inputs, InitialState::REST, steps);
        trace.len()
    });
}
