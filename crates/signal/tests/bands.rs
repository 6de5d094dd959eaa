//! Band integrals, fractional-octave bands and logarithmic grids, and band powers of an estimate
//! against the exact integral of the model density with their statistical tolerance.

use crate::common::Rng;
use ridecheck_signal::{Welch, fractional_octave_bands, integrate, integration_weights, log_spaced, welch_psd};

/// Round-off of a handful of products and sums of numbers of order 10.
const ROUND_OFF: f64 = 1e-13;

#[test]
fn integrate_is_exact_on_piecewise_linear_data_with_partial_end_bins() {
    let freq = [0.0, 0.5, 1.3, 2.0, 3.1, 4.0];
    let line = |f: f64| 2.0 + 3.0 * f;
    let value: Vec<f64> = freq.iter().map(|&f| line(f)).collect();
    let exact = |a: f64, b: f64| 2.0 * (b - a) + 1.5 * (b * b - a * a);
    for (a, b) in [(0.7, 3.5), (0.0, 4.0), (1.3, 2.0), (0.6, 0.9), (2.5, 2.5)] {
        let got = integrate(&freq, &value, a, b);
        assert!(
            (got - exact(a, b)).abs() < ROUND_OFF,
            "[{a}, {b}]: {got} vs {}",
            exact(a, b)
        );
    }
    // Clipped to the grid; empty, reversed and NaN bands hold nothing.
    assert!((integrate(&freq, &value, -5.0, 9.0) - exact(0.0, 4.0)).abs() < ROUND_OFF);
    assert_eq!(integrate(&freq, &value, 3.0, 1.0), 0.0);
    assert_eq!(integrate(&freq, &value, f64::NAN, 1.0), 0.0);
    assert_eq!(integrate(&freq, &value, 5.0, 6.0), 0.0);
    // Additive on arbitrary data: the interpolant's integral splits at any point.
    let wild = [1.0, -2.0, 5.0, 0.5, 3.0, 7.0];
    let whole = integrate(&freq, &wild, 0.2, 3.9);
    let parts = integrate(&freq, &wild, 0.2, 1.7) + integrate(&freq, &wild, 1.7, 3.9);
    assert!((whole - parts).abs() < ROUND_OFF);
    // Whole intervals get the trapezoid weights h/2 at each end.
    let (start, w) = integration_weights(&freq, 0.5, 2.0);
    assert_eq!(start, 1);
    assert!((w[0] - 0.4).abs() < ROUND_OFF && (w[1] - 0.75).abs() < ROUND_OFF && (w[2] - 0.35).abs() < ROUND_OFF);
}

#[test]
fn third_octave_bands_are_contiguous_and_geometric() {
    let bands = fractional_octave_bands(1.0, 8.0, 3);
    assert_eq!(bands.len(), 9);
    assert!((bands[8].hi - 8.0).abs() < ROUND_OFF);
    for (i, b) in bands.iter().enumerate() {
        assert!((b.hi / b.lo - 2f64.powf(1.0 / 3.0)).abs() < ROUND_OFF);
        assert!((b.centre - (b.lo * b.hi).sqrt()).abs() < ROUND_OFF);
        if i > 0 {
            assert_eq!(b.lo, bands[i - 1].hi);
        }
    }
    assert_eq!(fractional_octave_bands(1.0, 7.9, 3).len(), 8);
    assert!(fractional_octave_bands(0.0, 8.0, 3).is_empty());
    assert!(fractional_octave_bands(1.0, 8.0, 0).is_empty());
}

#[test]
fn log_spaced_is_geometric_with_exact_ends() {
    let f = log_spaced(1.0, 16.0, 5);
    for (got, want) in f.iter().zip([1.0, 2.0, 4.0, 8.0, 16.0]) {
        assert!((got - want).abs() < ROUND_OFF * want, "{f:?}");
    }
    assert_eq!(log_spaced(0.3, 7.0, 1), vec![0.3]);
    assert!(log_spaced(0.3, 7.0, 0).is_empty());
    assert_eq!(*log_spaced(0.3, 7.0, 33).last().unwrap(), 7.0);
}

/// The one-sided density of the AR(1) series x_n = a x_{n-1} + e_n (e white, variance s2) sampled
/// every dx: G(f) = 2 dx s2 / (1 + a^2 - 2 a cos(2 pi f dx)); its integral over [f1, f2] in closed
/// form from the antiderivative of 1 / (1 + a^2 - 2 a cos t), (2 / (1 - a^2)) atan((1 + a) / (1 - a)
/// tan(t / 2)) for t in [0, pi).
fn ar1_band_power(a: f64, s2: f64, dx: f64, f1: f64, f2: f64) -> f64 {
    let antiderivative =
        |f: f64| 2.0 / (1.0 - a * a) * ((1.0 + a) / (1.0 - a) * (std::f64::consts::PI * f * dx).tan()).atan();
    2.0 * dx * s2 / (2.0 * std::f64::consts::PI * dx) * (antiderivative(f2) - antiderivative(f1))
}

#[test]
fn band_powers_of_a_coloured_estimate_match_the_model_within_their_random_error() {
    /// Realisations: 8 of 14 bands give 112 normalised deviations.
    const REALISATIONS: u64 = 8;
    /// The rms of 112 unit normal deviations is known to 1 / sqrt(224) = 6.7 %; 20 % is three of
    /// those. An error formula that ignored the Hann correlation of neighbouring bins would give
    /// an rms up to sqrt(1.94) = 1.39 (wide bands), one that ignored the overlap 1.03 (too small
    /// to tell).
    const RMS_TOLERANCE: f64 = 0.2;
    /// No single deviation beyond 4 of its standard deviations (probability 6e-5 each).
    const WORST_Z: f64 = 4.0;
    let (a, s2, dx) = (0.95f64, 1e-4, 0.05);
    let welch = Welch::new(1024);
    let df = welch.resolution(dx);
    // Third octaves from 16 bins up to 0.9 of the Nyquist frequency: 3.7 to about 100 bins each.
    let bands = fractional_octave_bands(16.0 * df, 0.45 / dx, 3);
    assert_eq!(bands.len(), 14);
    let mut z = Vec::new();
    for seed in 0..REALISATIONS {
        let e = Rng::new(100 + seed).gaussian(1 << 17);
        let mut x = Vec::with_capacity(e.len());
        // Started from the stationary variance s2 / (1 - a^2): no transient.
        let mut prev = e[0] * (s2 / (1.0 - a * a)).sqrt();
        x.push(prev);
        for v in &e[1..] {
            prev = a * prev + s2.sqrt() * v;
            x.push(prev);
        }
        let s = welch_psd(&x, dx, &welch).unwrap();
        for bp in s.band_powers(&bands) {
            let model = ar1_band_power(a, s2, dx, bp.band.lo, bp.band.hi);
            z.push((bp.power / model - 1.0) / bp.relative_error);
        }
    }
    let rms = (z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64).sqrt();
    let worst = z.iter().map(|v| v.abs()).fold(0.0, f64::max);
    println!(
        "band powers: {} deviations, rms z {rms:.3}, worst |z| {worst:.2}",
        z.len()
    );
    assert!((rms - 1.0).abs() < RMS_TOLERANCE, "{rms}");
    assert!(worst < WORST_Z, "{worst}");
}
