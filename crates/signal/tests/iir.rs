//! The recursive weightings against the exact analogue ones: discretisation error per sampling
//! rate, the effect of prewarping, and the time-domain output against the exact frequency-domain
//! application.

use crate::common::Rng;
use ridecheck_signal::{Complex, Discretisation, SectionKind, Weighting, WeightingError, WeightingFilter};
use std::f64::consts::{FRAC_1_SQRT_2, PI};

/// Edges of the ISO 2631-1 band of the seated health and comfort evaluation, Hz.
const BAND_HZ: (f64, f64) = (0.5, 80.0);
/// Logarithmically spaced points over [`BAND_HZ`] at which the error is measured.
const BAND_POINTS: usize = 2000;

/// max over the band of |H_digital(f) / W(i 2 pi f) - 1|.
fn band_error(filter: &WeightingFilter) -> f64 {
    let (lo, hi) = BAND_HZ;
    (0..BAND_POINTS)
        .map(|i| lo * (hi / lo).powf(i as f64 / (BAND_POINTS - 1) as f64))
        .map(|f| (filter.response(f) / filter.weighting().response(f) - 1.0).norm())
        .fold(0.0, f64::max)
}

/// Leading-order warping of the bilinear transform at the top of the band: a section prewarped at
/// f_c sees f (1 + (pi dt)^2 (f^2 - f_c^2) / 3); the transition section falls as 1/f there, so its
/// relative error is that shift, (pi 80 Hz dt)^2 / 3 = 2.1e-4 at 10 kHz, 5.3e-3 at 2 kHz, 2.1e-2
/// at 1 kHz. Measured (all three weightings): at most 2.25e-4, 5.64e-3, 2.28e-2. Each bound is
/// twice the leading-order figure: room for the other sections' smaller shares, while a wrong
/// coefficient or a missing prewarp would exceed it.
const BAND_ERR_10_KHZ: f64 = 4.2e-4;
/// See [`BAND_ERR_10_KHZ`]: twice (pi 80 Hz / 2 kHz)^2 / 3.
const BAND_ERR_2_KHZ: f64 = 1.05e-2;
/// See [`BAND_ERR_10_KHZ`]: twice (pi 80 Hz / 1 kHz)^2 / 3.
const BAND_ERR_1_KHZ: f64 = 4.2e-2;

#[test]
fn discretisation_error_over_the_band() {
    for (rate_hz, bound) in [(1e4, BAND_ERR_10_KHZ), (2e3, BAND_ERR_2_KHZ), (1e3, BAND_ERR_1_KHZ)] {
        for w in Weighting::ALL {
            let filter = WeightingFilter::new(w, 1.0 / rate_hz).unwrap();
            let err = band_error(&filter);
            println!(
                "{} at {rate_hz} Hz: max |H_d / W - 1| over 0.5-80 Hz = {err:.2e}",
                w.name()
            );
            assert!(err < bound, "{} at {rate_hz} Hz: {err:e} (bound {bound})", w.name());
        }
    }
}

/// Round-off of the bilinear coefficients and of a complex evaluation at a frequency far below
/// the sampling rate: near z = 1 the polynomials in z^-1 cancel to ~(2 pi f dt)^2 of their terms
/// (6e-8 for f1 = 0.4 Hz at 10 kHz), so ulps of 1e-16 become ~1e-9 (measured 1.5e-9); without
/// prewarping the low pass at f2 is a factor 4 off at 250 Hz (the test below).
const SECTION_EXACT: f64 = 1e-7;

/// With prewarping each section has its analogue value at its own corner: the Butterworth high
/// pass i Q1 at f1 and low pass -i Q2 at f2 (magnitude 1/sqrt 2, phase +-90 deg), the transition (1 + i) / (i / Q4) at f3 = f4.
#[test]
fn prewarped_sections_are_exact_at_their_corners() {
    let mut worst = 0.0_f64;
    for rate_hz in [250.0, 1e3, 1e4] {
        let dt = 1.0 / rate_hz;
        for w in Weighting::ALL {
            let c = w.constants();
            let filter = WeightingFilter::new(w, dt).unwrap();
            for s in filter.sections() {
                let (f, want) = match s.kind {
                    SectionKind::HighPass => (c.f1_hz, -c.gain / (Complex::i() / c.q1)),
                    SectionKind::LowPass => (c.f2_hz, 1.0 / (Complex::i() / c.q2)),
                    SectionKind::Transition => {
                        assert_eq!(c.f3_hz, c.f4_hz);
                        (c.f4_hz, (1.0 + Complex::i()) / (Complex::i() / c.q4))
                    }
                    SectionKind::UpwardStep => continue,
                };
                let got = s.response(f, dt);
                worst = worst.max((got - want).norm() / want.norm());
                assert!(
                    (got - want).norm() < SECTION_EXACT * want.norm(),
                    "{} {:?} at {rate_hz} Hz: {got} vs {want}",
                    w.name(),
                    s.kind
                );
            }
        }
    }
    println!("sections at their corners: max relative error {worst:.1e}");
}

/// A low sampling rate, above the 200 Hz minimum, at which the warping is large.
const LOW_RATE_HZ: f64 = 250.0;
/// At [`LOW_RATE_HZ`] plain Tustin puts the low pass's corner (|H| = 1/sqrt 2) at
/// (1 / (pi dt)) atan(pi f2 dt) = 71.5 Hz instead of 100 Hz, so at 100 Hz the section is far down
/// its slope: |H| = 0.16 instead of 0.71. A shift of the corner by more than 10 % is "visible".
const CORNER_SHIFT: f64 = 0.1;

#[test]
fn tustin_without_prewarping_shifts_the_corners_at_a_low_rate() {
    let dt = 1.0 / LOW_RATE_HZ;
    for w in Weighting::ALL {
        let plain = WeightingFilter::with_discretisation(w, dt, Discretisation::PlainTustin).unwrap();
        let warped = WeightingFilter::new(w, dt).unwrap();
        let low = |f: &WeightingFilter| *f.sections().iter().find(|s| s.kind == SectionKind::LowPass).unwrap();
        // The frequency at which the low pass is 1/sqrt 2 down: bisection on the decreasing |H|.
        let corner_hz = |f: &WeightingFilter| {
            let s = low(f);
            let (mut a, mut b) = (1.0, 0.5 * LOW_RATE_HZ - 1e-9);
            for _ in 0..100 {
                let m = 0.5 * (a + b);
                if s.response(m, dt).norm() > FRAC_1_SQRT_2 {
                    a = m
                } else {
                    b = m
                }
            }
            0.5 * (a + b)
        };
        let f2 = w.constants().f2_hz;
        let plain_corner = corner_hz(&plain);
        let warped_corner = corner_hz(&warped);
        let predicted = (PI * f2 * dt).atan() / (PI * dt);
        println!(
            "{} at {LOW_RATE_HZ} Hz: low-pass corner plain Tustin {plain_corner:.2} Hz (predicted {predicted:.2}), \
             prewarped {warped_corner:.4} Hz",
            w.name()
        );
        assert!((plain_corner - f2).abs() > CORNER_SHIFT * f2, "{plain_corner}");
        assert!(
            (plain_corner - predicted).abs() < 1e-6 * f2,
            "{plain_corner} vs {predicted}"
        );
        assert!((warped_corner - f2).abs() < 1e-6 * f2, "{warped_corner}");
        // And the whole cascade: the prewarped one is closer to W over the band.
        let (e_plain, e_warped) = (band_error(&plain), band_error(&warped));
        println!("  max |H_d / W - 1| over 0.5-80 Hz: plain {e_plain:.3}, prewarped {e_warped:.3}");
        assert!(e_plain > e_warped, "{e_plain} vs {e_warped}");
    }
}

#[test]
fn rates_at_or_below_the_minimum_and_bad_steps_are_refused() {
    for w in Weighting::ALL {
        assert_eq!(w.min_sample_rate_hz(), 2.0 * w.constants().f2_hz);
        let min = w.min_sample_rate_hz();
        assert_eq!(
            WeightingFilter::new(w, 1.0 / min),
            Err(WeightingError::SampleRate {
                weighting: w,
                rate_hz: min,
                min_hz: min
            })
        );
        assert!(WeightingFilter::new(w, 1.0 / (0.9 * min)).is_err());
        assert!(WeightingFilter::new(w, 1.0 / (1.01 * min)).is_ok());
        for dt_s in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                WeightingFilter::new(w, dt_s),
                Err(WeightingError::Step { .. })
            ));
        }
        assert!(w.apply_iir(&[1.0], 0.0).is_err());
    }
}

/// Sampling step of the broadband comparison, s (10 kHz).
const DT_S: f64 = 1e-4;
/// Length of the broadband record, s.
const RECORD_S: f64 = 30.0;
/// Time discarded at the start, s: both outputs start from rest, the FFT one with the ringing of
/// the padded end wrapped round; the 0.4 Hz high pass decays as exp(-1.78 t), 2e-8 after 10 s.
const EDGE_S: f64 = 10.0;
/// NRMS of the IIR output against the exact FFT one: the response error is below 2.3e-4 up to
/// 80 Hz at 10 kHz and grows as f^2 above, where the white input still has a share of the weighted
/// power (Wk keeps the most there); measured 2.1e-4 (Wk), 8e-5 (Wd), 6e-5 (We). A wrong section
/// or a factor 2 pi gives O(1).
const NRMS_TOL: f64 = 1e-3;

#[test]
fn iir_output_matches_the_exact_frequency_domain_weighting() {
    let n = (RECORD_S / DT_S).round() as usize;
    let edge = (EDGE_S / DT_S).round() as usize;
    let x = Rng::new(7).gaussian(n);
    for w in Weighting::ALL {
        let exact = w.apply_fft(&x, DT_S);
        let iir = w.apply_iir(&x, DT_S).unwrap();
        assert_eq!(iir.len(), n);
        // Stop before the end too: the FFT output's last samples see the wrapped padding.
        let (e, d): (f64, f64) = (edge..n - edge)
            .map(|j| (exact[j] * exact[j], (iir[j] - exact[j]).powi(2)))
            .fold((0.0, 0.0), |(a, b), (p, q)| (a + p, b + q));
        let nrms = (d / e).sqrt();
        println!("{}: NRMS(IIR - FFT) at 10 kHz = {nrms:.2e}", w.name());
        assert!(nrms < NRMS_TOL, "{}: {nrms:e}", w.name());
    }
}
