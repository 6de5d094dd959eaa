//! Welch densities against closed forms: Parseval, sine lines, white noise, the statistics of
//! overlapped segments, and the refusals.

use crate::common::{Rng, mean, variance};
use ridecheck_signal::{SpectrumError, Welch, Window, integrate, peak_near, random_error_psd, welch_psd};

/// Round-off of sums over 1e5 samples and of a length-512 transform: the identities below are
/// exact in exact arithmetic.
const IDENTITY_TOLERANCE: f64 = 1e-11;

/// The windowed variance the module docs say the integral equals: the average over segments of
/// sum ((x - mean) w)^2 / sum w^2, computed here without any transform.
fn windowed_variance(x: &[f64], welch: &Welch) -> f64 {
    let w = welch.window.coefficients(welch.segment_len);
    let energy: f64 = w.iter().map(|v| v * v).sum();
    let k = welch.segments(x.len());
    let mut total = 0.0;
    for s in 0..k {
        let seg = &x[s * welch.hop()..s * welch.hop() + welch.segment_len];
        let m = mean(seg);
        total += seg.iter().zip(&w).map(|(v, w)| ((v - m) * w).powi(2)).sum::<f64>() / energy;
    }
    total / k as f64
}

#[test]
fn the_integral_of_the_density_is_the_windowed_variance_exactly_and_the_variance_statistically() {
    /// The windowed variance of N = 2^17 white samples estimates the variance with a relative
    /// standard deviation of about sqrt(2 xi / (0.95 N)) = 0.55 % (xi = 35/18 from the Hann
    /// weighting, 0.95 the worth of half-overlapped segments); four and a half of those.
    const VARIANCE_TOLERANCE: f64 = 0.025;
    let dt = 2e-3;
    let x: Vec<f64> = Rng::new(7).gaussian(1 << 17).iter().map(|v| 3.0 * v + 1.5).collect();
    for welch in [
        Welch::new(512),
        Welch {
            overlap: 0.0,
            window: Window::Rectangular,
            ..Welch::new(1024)
        },
    ] {
        let s = welch_psd(&x, dt, &welch).unwrap();
        let integral = integrate(&s.freq, &s.value, 0.0, 0.5 / dt);
        assert_eq!(*s.freq.last().unwrap(), 0.5 / dt);
        let exact = windowed_variance(&x, &welch);
        assert!(
            (integral / exact - 1.0).abs() < IDENTITY_TOLERANCE,
            "{integral} vs {exact}"
        );
        assert!(
            (integral / variance(&x) - 1.0).abs() < VARIANCE_TOLERANCE,
            "{integral} vs {}",
            variance(&x)
        );
    }
}

#[test]
fn a_sine_on_a_bin_gives_a_line_of_power_a2_over_2_within_one_bin() {
    let (dt, amp, len) = (1e-3, 1.7, 512);
    let welch = Welch::new(len);
    let df = welch.resolution(dt);
    let f0 = 37.0 * df;
    let x: Vec<f64> = (0..20_000)
        .map(|j| amp * (2.0 * std::f64::consts::PI * f0 * j as f64 * dt + 0.3).sin())
        .collect();
    let s = welch_psd(&x, dt, &welch).unwrap();
    let line = amp * amp / 2.0;
    // Integer cycles per segment: the periodic Hann window keeps all the power in bins 36..=38.
    let total = integrate(&s.freq, &s.value, 0.0, 0.5 / dt);
    let around = integrate(&s.freq, &s.value, f0 - 2.5 * df, f0 + 2.5 * df);
    assert!((total / line - 1.0).abs() < IDENTITY_TOLERANCE, "{total}");
    assert!((around / line - 1.0).abs() < IDENTITY_TOLERANCE, "{around}");
    // Hann on a bin: |X| at the neighbours is half of the centre's, so the density quarters.
    assert!((s.value[36] / s.value[37] - 0.25).abs() < IDENTITY_TOLERANCE);
    let (f, _) = peak_near(&s.freq, &s.value, f0 + 0.4 * df, 3.0 * df).unwrap();
    assert!(
        (f - f0).abs() < 1e-9 * df,
        "a symmetric line refines onto its bin: {f} vs {f0}"
    );
}

#[test]
fn a_sine_between_bins_keeps_its_power_and_its_frequency() {
    /// Hann sidelobes fall as the cube of the distance: beyond 8 bins they hold about 2e-6 of the
    /// line's power, and mean removal on segments of 37 cycles another part in 1e5 or so.
    const LEAKAGE_TOLERANCE: f64 = 1e-4;
    /// The log-parabola on the Hann main lobe of a line between bins (a lobe of width 4 bins, not
    /// a Lorentzian): a few hundredths of a bin (measured 0.014).
    const LINE_PEAK_TOLERANCE_BINS: f64 = 0.03;
    let (dt, amp, len) = (1e-3, 0.8, 512);
    let welch = Welch::new(len);
    let df = welch.resolution(dt);
    let f0 = 37.37 * df;
    let x: Vec<f64> = (0..40_000)
        .map(|j| amp * (2.0 * std::f64::consts::PI * f0 * j as f64 * dt).cos())
        .collect();
    let s = welch_psd(&x, dt, &welch).unwrap();
    let line = amp * amp / 2.0;
    let around = integrate(&s.freq, &s.value, f0 - 8.0 * df, f0 + 8.0 * df);
    assert!(
        (around / line - 1.0).abs() < LEAKAGE_TOLERANCE,
        "{}",
        around / line - 1.0
    );
    let (f, _) = peak_near(&s.freq, &s.value, f0, 3.0 * df).unwrap();
    println!("line between bins: peak off by {} bins", (f - f0) / df);
    assert!((f - f0).abs() < LINE_PEAK_TOLERANCE_BINS * df, "{f} vs {f0}");
}

#[test]
fn white_noise_has_the_flat_density_2_s2_dt_up_to_both_ends() {
    /// 4095 bins of 511 half-overlapped segments: the bin average has a relative standard
    /// deviation of about 1 / sqrt(484 * 4095 / 1.94) = 0.03 %, the sample variance of 2^21 samples
    /// 0.1 %; five of those.
    const MEAN_TOLERANCE: f64 = 0.005;
    /// One bin (Nyquist, a real transform: twice the variance) has sqrt(2/484) = 6.4 %; four of those.
    /// A density halved at the end, as a two-sided convention would give, is 50 % off.
    const END_BIN_TOLERANCE: f64 = 0.25;
    let (dt, s2) = (0.01, 2.5f64);
    let x: Vec<f64> = Rng::new(11).gaussian(1 << 21).iter().map(|v| s2.sqrt() * v).collect();
    let welch = Welch::new(8192);
    let s = welch_psd(&x, dt, &welch).unwrap();
    let level = 2.0 * s2 * dt;
    // Bins 0 and 1 are within the Hann main lobe of the removed mean.
    let inner = &s.value[2..s.value.len() - 1];
    let m = mean(inner);
    assert!((m / level - 1.0).abs() < MEAN_TOLERANCE, "{m} vs {level}");
    let nyquist = *s.value.last().unwrap();
    assert!(
        (nyquist / level - 1.0).abs() < END_BIN_TOLERANCE,
        "{nyquist} vs {level}"
    );
}

/// The measured scatter of the bins of white noise against 1/sqrt(n_d), n_d the equivalent
/// segments: the scatter of about 2000 effectively independent bins is itself known to 1.6 %;
/// 5 %. Counting the segments as independent would be 18 % off for rectangular windows at half
/// overlap and 28 % for Hann windows at three-quarter overlap (only 2.7 % for Hann at half).
const SCATTER_TOLERANCE: f64 = 0.05;

#[test]
fn the_scatter_of_white_noise_bins_is_the_random_error_of_the_equivalent_segments() {
    let x = Rng::new(13).gaussian(1 << 21);
    for welch in [
        Welch::new(8192),
        Welch {
            window: Window::Rectangular,
            ..Welch::new(4096)
        },
        Welch {
            overlap: 0.75,
            ..Welch::new(8192)
        },
    ] {
        let s = welch_psd(&x, 1.0, &welch).unwrap();
        let inner = &s.value[2..s.value.len() - 1];
        let m = mean(inner);
        let scatter = (inner.iter().map(|v| (v / m - 1.0).powi(2)).sum::<f64>() / inner.len() as f64).sqrt();
        let predicted = random_error_psd(s.equivalent_segments);
        println!(
            "{welch:?}: segments {} equivalent {:.1} scatter {scatter:.5} predicted {predicted:.5} naive {:.5}",
            s.segments,
            s.equivalent_segments,
            random_error_psd(s.segments as f64)
        );
        assert!(
            (scatter / predicted - 1.0).abs() < SCATTER_TOLERANCE,
            "{welch:?}: {scatter} vs {predicted}"
        );
    }
}

#[test]
fn equivalent_segments_follow_welch_for_hann_at_half_overlap_and_count_disjoint_ones() {
    let disjoint = Welch {
        overlap: 0.0,
        window: Window::Rectangular,
        ..Welch::new(256)
    };
    assert_eq!(disjoint.equivalent_segments(40), 40.0);
    // Hann, half overlap: rho(1) = (1/6)^2, sin^2 cos^2 summed over the shared half segment
    // (L/16) against sin^4 over a whole one (3L/8).
    let k = 40.0;
    let expected = k / (1.0 + 2.0 * (1.0 - 1.0 / k) / 36.0);
    assert!((Welch::new(256).equivalent_segments(40) / expected - 1.0).abs() < IDENTITY_TOLERANCE);
    let rho = Welch::new(256).bin_correlation();
    assert_eq!(rho.len(), 3);
    assert!((rho[1] - 4.0 / 9.0).abs() < IDENTITY_TOLERANCE && (rho[2] - 1.0 / 36.0).abs() < IDENTITY_TOLERANCE);
    assert_eq!(disjoint.bin_correlation(), vec![1.0]);
}

#[test]
fn segmenting_and_the_frequency_grid() {
    let welch = Welch::new(100);
    assert_eq!(welch.hop(), 50);
    assert_eq!(welch.segments(99), 0);
    assert_eq!(welch.segments(100), 1);
    assert_eq!(welch.segments(249), 3);
    let x = vec![0.0; 300];
    let s = welch_psd(&x, 0.5, &welch).unwrap();
    assert_eq!(s.segments, 5);
    assert_eq!(s.freq.len(), 51);
    assert!((s.resolution() - 1.0 / 50.0).abs() < 1e-15);
    assert!(s.value.iter().all(|&v| v == 0.0));
}

#[test]
fn refusals_name_the_offending_argument() {
    let x = vec![1.0; 64];
    let e = |w: Welch, step: f64, x: &[f64]| welch_psd(x, step, &w).unwrap_err();
    assert_eq!(
        e(Welch::new(31), 1.0, &x),
        SpectrumError::SegmentLength { segment_len: 31 }
    );
    assert_eq!(
        e(Welch::new(0), 1.0, &x),
        SpectrumError::SegmentLength { segment_len: 0 }
    );
    assert_eq!(
        e(
            Welch {
                overlap: 1.0,
                ..Welch::new(32)
            },
            1.0,
            &x
        ),
        SpectrumError::Overlap { overlap: 1.0 }
    );
    assert_eq!(
        e(
            Welch {
                overlap: 0.99,
                ..Welch::new(32)
            },
            1.0,
            &x
        ),
        SpectrumError::Overlap { overlap: 0.99 }
    );
    assert_eq!(e(Welch::new(32), 0.0, &x), SpectrumError::Step { step: 0.0 });
    assert_eq!(
        e(Welch::new(128), 1.0, &x),
        SpectrumError::TooShort {
            samples: 64,
            segment_len: 128
        }
    );
    let mut bad = x.clone();
    bad[40] = f64::NAN;
    assert_eq!(
        e(Welch::new(32), 1.0, &bad),
        SpectrumError::NotFinite { series: "x", index: 40 }
    );
    let msg = SpectrumError::TooShort {
        samples: 64,
        segment_len: 128,
    }
    .to_string();
    assert!(msg.contains("64") && msg.contains("128"), "{msg}");
}
