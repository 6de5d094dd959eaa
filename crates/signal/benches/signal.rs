//! The speed of the signal crate on 60 s sampled at 10 kHz (600,000 samples):
//! `welch`: the Welch cross spectra and PSD (segments of 2^15 samples, half overlapped, Hann);
//! `comfort`: the ISO 2631-1 weighting Wk and every metric of the weighted signal (`axis_comfort`:
//! a_w, running RMS and MTVV with tau = 1 s, VDV, crest factor, the method ratios) by the recursive
//! and by the exact frequency-domain weighting, and the three-axis `seat_comfort` (Wd, Wd, Wk) by both.
//!
//! Each bench's id names its input; the throughput column (`item/s`) counts input samples per second.
//!
//! `cargo bench --bench signal` (filters: `-- welch`, `-- comfort`).

use std::sync::LazyLock;

fn main() {
    divan::main();
}

/// Sampling step, s (10 kHz).
const DT_S: f64 = 1e-4;
/// Samples per series: 60 s at [`DT_S`].
const SAMPLES_IN: usize = 600_000;

mod welch {
    use divan::Bencher;
    use divan::counter::ItemsCount;
    use ridecheck_signal::{Welch, welch_cross, welch_psd};

    use super::*;

    /// Segment length, samples.
    const SEGMENT: usize = 1 << 15;
    /// Timed runs per bench: a run takes a few tens of milliseconds.
    const SAMPLES: u32 = 21;

    fn id() -> [String; 1] {
        [format!(
            "{SAMPLES_IN} samples, segments of {SEGMENT}, half overlap, Hann"
        )]
    }

    /// x: a linear congruential generator (Knuth's MMIX constants); y: a two-tap filter of x plus
    /// a little of the same stream.
    static XY: LazyLock<(Vec<f64>, Vec<f64>)> = LazyLock::new(|| {
        let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut next = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let x: Vec<f64> = (0..SAMPLES_IN).map(|_| next()).collect();
        let y: Vec<f64> = (0..SAMPLES_IN)
            .map(|n| 0.7 * x[n] - 0.4 * x[n.saturating_sub(1)] + 0.1 * next())
            .collect();
        (x, y)
    });

    #[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
    fn cross(bencher: Bencher, _input: &str) {
        let (x, y) = &*XY;
        let welch = Welch::new(SEGMENT);
        bencher
            .counter(ItemsCount::new(SAMPLES_IN))
            .bench_local(|| welch_cross(x, y, DT_S, &welch).expect("valid input"));
    }

    #[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
    fn psd(bencher: Bencher, _input: &str) {
        let (x, _) = &*XY;
        let welch = Welch::new(SEGMENT);
        bencher
            .counter(ItemsCount::new(SAMPLES_IN))
            .bench_local(|| welch_psd(x, DT_S, &welch).expect("valid input"));
    }
}

mod comfort {
    use divan::Bencher;
    use divan::counter::ItemsCount;
    use ridecheck_signal::{Weighting, WeightingMethod, axis_comfort, seat_comfort};

    use super::*;

    /// Timed runs per bench: a run takes tens of milliseconds.
    const SAMPLES: u32 = 21;
    /// The exposure duration of `seat_comfort`'s A(8), h.
    const EXPOSURE_H: f64 = 8.0;
    const METHODS: [WeightingMethod; 2] = [WeightingMethod::Iir, WeightingMethod::Fft];

    /// A broadband test signal: three sines (1, 8, 31.8 Hz) and a deterministic pseudo-random
    /// part (xorshift).
    fn signal(seed: u64) -> Vec<f64> {
        let mut state: u64 = seed;
        (0..SAMPLES_IN)
            .map(|i| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                let noise = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                let t = i as f64 * DT_S;
                (std::f64::consts::TAU * 1.0 * t).sin()
                    + 0.5 * (std::f64::consts::TAU * 8.0 * t).sin()
                    + 0.2 * (std::f64::consts::TAU * 31.8 * t).sin()
                    + noise
            })
            .collect()
    }

    /// The x, y and z accelerations.
    static XYZ: LazyLock<[Vec<f64>; 3]> = LazyLock::new(|| {
        [
            signal(0x9E37_79B9_7F4A_7C15),
            signal(0x2545_F491_4F6C_DD1D),
            signal(0xD1B5_4A32_D192_ED03),
        ]
    });

    /// Wk and the metrics of one axis, 60 s at 10 kHz, by each weighting method.
    #[divan::bench(args = METHODS, sample_count = SAMPLES, sample_size = 1)]
    fn axis_wk_60s_10khz(bencher: Bencher, method: WeightingMethod) {
        let x = &XYZ[0];
        bencher
            .counter(ItemsCount::new(SAMPLES_IN))
            .bench_local(|| axis_comfort(x, DT_S, Weighting::Wk, method).expect("valid input"));
    }

    /// The three axes (Wd, Wd, Wk), 60 s at 10 kHz each, with A(8), by each weighting method.
    #[divan::bench(args = METHODS, sample_count = SAMPLES, sample_size = 1)]
    fn seat_xyz_60s_10khz(bencher: Bencher, method: WeightingMethod) {
        let [x, y, z] = &*XYZ;
        bencher
            .counter(ItemsCount::new(3 * SAMPLES_IN))
            .bench_local(|| seat_comfort([x, y, z], DT_S, Some(EXPOSURE_H), method).expect("valid input"));
    }
}
