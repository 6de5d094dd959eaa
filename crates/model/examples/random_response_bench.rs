//! Times the exact response (eq. 6 discretized by [`ridecheck_model::response::ExactStepper`]) of the paper's
//! machine to 60 s of a random two-track road at a 1e-4 s step (600,001 samples). The road is a
//! `RoadProfile` sampled every 1 cm from random-phase harmonics (two independent tracks, waviness 2,
//! 0.05..5 cycles/m), built before timing. Goal: under 60 ms per response.
//!
//! Also timed, to show where the time goes: the memory of a fresh full trace alone (allocate, fill,
//! drop), the road inputs alone (the `Terrain::Profile` lookups of `road_inputs`: a height and a slope
//! per wheel and step), the stepping on precomputed inputs and on the profile into a reused trace,
//! and the response kept every 10th sample (`try_response_every`), which writes a tenth of the trace.
//!
//! Run by hand: `cargo run --release -p ridecheck-model --example random_response_bench`.

use std::f64::consts::TAU;
use std::hint::black_box;
use std::sync::Arc;

use ridecheck_machine::{InitialState, Machine, RoadProfile, Terrain, Trace};
use ridecheck_model::{
    Matrices, Variant, response,
    response::{ExactStepper, RoadInputs, output_steps, road_inputs},
    try_response_every,
};

/// Timed runs per case; the median is reported.
const RUNS: usize = 11;
/// Simulated duration, s.
const DURATION_S: f64 = 60.0;
/// Step, s.
const DT_S: f64 = 1e-4;
/// Profile spacing, m.
const DX_M: f64 = 0.01;
/// Harmonics per track, log-spaced over the band.
const HARMONICS: usize = 400;
/// The band of the harmonics, cycles/m.
const BAND_CYCLES_M: (f64, f64) = (0.05, 5.0);
/// The goal per response, ms.
const GOAL_MS: f64 = 60.0;

mod timing;

/// [`timing::median_ms`] over [`RUNS`] runs.
fn median_ms<T>(f: impl FnMut() -> T) -> (f64, f64) {
    timing::median_ms(RUNS, f)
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

fn main() {
    let machine = Machine::paper_mmt45();
    let mut rng = SplitMix64(7);
    let x0 = -machine.l2_m - 1.0;
    let samples = ((machine.l1_m + machine.speed_m_s * DURATION_S + 1.0 - x0) / DX_M).ceil() as usize;
    let left = track(&mut rng, x0, samples);
    let right = track(&mut rng, x0, samples);
    let terrain = Terrain::Profile(Arc::new(
        RoadProfile::new(x0, DX_M, left, right).expect("a valid profile"),
    ));
    let steps = output_steps(DURATION_S, DT_S);
    println!(
        "exact response to {DURATION_S} s of a random two-track road ({samples} samples per track every {DX_M} m), \
         dt = {DT_S} s, {RUNS} runs: median (fastest) ms; goal < {GOAL_MS} ms"
    );
    let per_step = |ms: f64| ms * 1e6 / (steps + 1) as f64;

    let (median, fastest) = median_ms(|| {
        response(
            &machine,
            Variant::Derived,
            &terrain,
            InitialState::REST,
            DURATION_S,
            DT_S,
        )
        .len()
    });
    let verdict = if median < GOAL_MS { "ok" } else { "SLOWER THAN GOAL" };
    println!(
        "  response()                        {median:8.3} ({fastest:8.3}) ms  {:6.1} ns/step  {verdict}",
        per_step(median)
    );
    let (median, fastest) = median_ms(|| {
        try_response_every(
            &machine,
            Variant::Derived,
            &terrain,
            InitialState::REST,
            DURATION_S,
            DT_S,
            10,
        )
        .unwrap()
        .len()
    });
    let verdict = if median < GOAL_MS { "ok" } else { "SLOWER THAN GOAL" };
    println!(
        "  try_response_every(.., 10)        {median:8.3} ({fastest:8.3}) ms  {:6.1} ns/step  {verdict}",
        per_step(median)
    );

    // Where the time goes. The floor set by the output alone: allocating, filling and dropping a
    // fresh trace of this length (25 f64 per sample, ~120 MB), with no physics.
    let (median, fastest) = median_ms(|| {
        let mut trace = Trace::with_capacity(&machine, steps + 1);
        for i in 0..=steps {
            let x = i as f64;
            trace.t_s.push(x);
            trace.q.push([x; 3]);
            trace.qd.push([x; 3]);
            trace.qdd.push([x; 3]);
            trace.road_m.push([x; 4]);
            trace.deflection_m.push([x; 4]);
            trace.tire_force_n.push([x; 4]);
            trace.seat_accel_m_s2.push([x; 3]);
        }
        black_box(&trace);
        trace.len()
    });
    println!(
        "  fresh trace memory only           {median:8.3} ({fastest:8.3}) ms  {:6.1} ns/step",
        per_step(median)
    );
    let inputs = road_inputs(&machine, &terrain);
    let (median, fastest) = median_ms(|| {
        let mut acc = 0.0;
        for n in 0..=steps {
            let (z, zd) = inputs(n as f64 * DT_S);
            acc += z[0] + zd[3];
        }
        black_box(acc);
        steps
    });
    println!(
        "  road_inputs alone (4 wheels)      {median:8.3} ({fastest:8.3}) ms  {:6.1} ns/step",
        per_step(median)
    );
    let table: Vec<RoadInputs> = (0..=steps).map(|n| inputs(n as f64 * DT_S)).collect();
    let lookup = |t: f64| table[((t / DT_S).round() as usize).min(steps)];
    let stepper = ExactStepper::new(&machine, &Matrices::new(&machine, Variant::Derived), DT_S);
    let mut trace = Trace::default();
    let (median, fastest) = median_ms(|| {
        stepper.run_into(&mut trace, &lookup, InitialState::REST, steps);
        trace.len()
    });
    println!(
        "  stepping on a table (reused trace){median:8.3} ({fastest:8.3}) ms  {:6.1} ns/step",
        per_step(median)
    );
    let (median, fastest) = median_ms(|| {
        stepper.run_into(&mut trace, &inputs, InitialState::REST, steps);
        trace.len()
    });
    println!(
        "  run_into, profile (reused trace)  {median:8.3} ({fastest:8.3}) ms  {:6.1} ns/step",
        per_step(median)
    );
}
