//! Cross spectra against known linear relations: a delay, an FIR filter, independent output noise
//! of known level; H1, the coherence and their random errors.

use crate::common::{Rng, mean};
use ridecheck_signal::{Complex, CrossSpectra, SpectrumError, Welch, random_error_h1, welch_cross, welch_psd};

const DT: f64 = 1e-3;

/// A shift by m samples moves y's window against x's: y's windowed segment is that of x plus
/// sum_i (w_{i+m} - w_i) x_i e^(-i w i), a part of relative power
/// r(m) = sum (w_{i+m} - w_i)^2 / sum w^2 = (4/3) (pi m / L)^2 for a Hann window, which is not
/// coherent with x (the price of segmenting, not of the estimator).
fn misaligned_power(m: usize, len: usize) -> f64 {
    4.0 / 3.0 * (std::f64::consts::PI * m as f64 / len as f64).powi(2)
}

/// Magnitudes of complex errors of rms s over 512 bins (Rayleigh) exceed 3.5 s with probability
/// 512 exp(-3.5^2) = 2.5e-3: the bound on the worst bin, in units of the rms error.
const WORST_BIN_IN_RMS: f64 = 3.5;

/// x, and y = x delayed by `m` samples: y[n] = x[n - m].
fn delayed(m: usize, n: usize, seed: u64) -> (Vec<f64>, Vec<f64>) {
    let z = Rng::new(seed).gaussian(n + m);
    (z[m..].to_vec(), z[..n].to_vec())
}

fn spectra(x: &[f64], y: &[f64], welch: &Welch) -> CrossSpectra {
    welch_cross(x, y, DT, welch).unwrap()
}

#[test]
fn h1_of_a_delay_has_unit_gain_and_phase_minus_2_pi_f_m_dt() {
    let (m, len) = (3, 1024);
    let welch = Welch::new(len);
    let (x, y) = delayed(m, 1 << 16, 21);
    let s = spectra(&x, &y, &welch);
    let h1 = s.h1();
    // The tolerance: the worst bin of an rms error sqrt(r / n_d) from the misaligned part, plus
    // its bias (cos(2 pi m / L) - 1) / 3 on the gain.
    let rms = (misaligned_power(m, len) / s.equivalent_segments).sqrt();
    let bias = (1.0 - (2.0 * std::f64::consts::PI * m as f64 / len as f64).cos()) / 3.0;
    let tolerance = WORST_BIN_IN_RMS * rms + bias;
    let mut worst = 0.0f64;
    // From bin 2 on: bins 0 and 1 lie in the Hann main lobe of the segment means, which are
    // removed from x and y separately and differ by the m samples the segments do not share.
    for (f, h) in s.freq.iter().zip(&h1).skip(2) {
        let exact = Complex::from_polar(1.0, -2.0 * std::f64::consts::PI * f * m as f64 * DT);
        worst = worst.max((h - exact).norm());
    }
    println!("delay: worst |H1 - exp(-i w m dt)| = {worst:.2e}, tolerance {tolerance:.2e}");
    assert!(worst < tolerance);
    // The conjugate would put the phase at +2 pi f m dt: at 100 Hz the imaginary part is
    // -sin(0.6 pi) < 0.
    let bin = (100.0 / welch.resolution(DT)).round() as usize;
    assert!(h1[bin].im < -0.9, "{}", h1[bin]);
    let coherence = s.coherence();
    let worst_incoherent = coherence.iter().skip(2).map(|g| 1.0 - g).fold(0.0, f64::max);
    // The misaligned part is all the incoherence; its scatter over n_d segments stays below 3 r.
    assert!(worst_incoherent < 3.0 * misaligned_power(m, len), "{worst_incoherent}");
}

#[test]
fn h1_of_an_fir_filter_is_its_transfer_a_plus_b_exp_minus_i_w_dt() {
    let (a, b, len) = (0.7, -0.4, 1024);
    let welch = Welch::new(len);
    let x = Rng::new(23).gaussian(1 << 16);
    let y: Vec<f64> = (0..x.len())
        .map(|n| a * x[n] + if n > 0 { b * x[n - 1] } else { 0.0 })
        .collect();
    let s = spectra(&x, &y, &welch);
    let rms = b.abs() * (misaligned_power(1, len) / s.equivalent_segments).sqrt();
    let tolerance = WORST_BIN_IN_RMS * rms;
    let worst = s
        .freq
        .iter()
        .zip(s.h1())
        .skip(2) // bins 0 and 1: the segment means, as for the delay
        .map(|(f, h)| (h - (a + b * Complex::from_polar(1.0, -2.0 * std::f64::consts::PI * f * DT))).norm())
        .fold(0.0, f64::max);
    println!("FIR: worst |H1 - H| = {worst:.2e}, tolerance {tolerance:.2e}");
    assert!(worst < tolerance);
}

/// y = h * x + n with the FIR filter above and white noise n of variance `noise` independent of x
/// (variance 1): the true coherence is |H|^2 / (|H|^2 + noise).
fn noisy_fir(noise: f64, samples: usize) -> (Vec<f64>, Vec<f64>, impl Fn(f64) -> Complex<f64>) {
    let (a, b) = (0.7, -0.4);
    let mut rng = Rng::new(29);
    let x = rng.gaussian(samples);
    let n = rng.gaussian(samples);
    let y = (0..samples)
        .map(|k| a * x[k] + if k > 0 { b * x[k - 1] } else { 0.0 } + noise.sqrt() * n[k])
        .collect();
    let h = move |f: f64| a + b * Complex::from_polar(1.0, -2.0 * std::f64::consts::PI * f * DT);
    (x, y, h)
}

#[test]
fn coherence_drops_to_s_over_s_plus_n_with_independent_output_noise() {
    /// Sub-bands in which the estimate is averaged and compared.
    const SUB_BANDS: usize = 8;
    /// Standard errors allowed for a sub-band average (the error measured from the bins' own
    /// scatter, the bins taken as correlated over sum rho = 1.94 of them).
    const STANDARD_ERRORS: f64 = 5.0;
    let noise = 0.25;
    let welch = Welch::new(1024);
    let (x, y, h) = noisy_fir(noise, 1 << 18);
    let s = spectra(&x, &y, &welch);
    let estimated = s.coherence();
    let exact: Vec<f64> = s
        .freq
        .iter()
        .map(|&f| h(f).norm_sqr() / (h(f).norm_sqr() + noise))
        .collect();
    let xi: f64 = s.bin_correlation.iter().skip(1).map(|r| 2.0 * r).sum::<f64>() + 1.0;
    // The estimate is biased up by about (1 - gamma^2)^2 / n_d, less than 1 / n_d.
    let bias_bound = 1.0 / s.equivalent_segments;
    let bins = s.freq.len();
    // From bin 2 on (bins 0 and 1: the segment means).
    let width = (bins - 3) / SUB_BANDS;
    for band in 0..SUB_BANDS {
        let range = 2 + band * width..2 + (band + 1) * width;
        let dev: Vec<f64> = range.clone().map(|i| estimated[i] - exact[i]).collect();
        let m = mean(&dev);
        let sd = (dev.iter().map(|d| (d - m).powi(2)).sum::<f64>() / dev.len() as f64).sqrt();
        let standard_error = sd * (xi / dev.len() as f64).sqrt();
        let tolerance = STANDARD_ERRORS * standard_error + bias_bound;
        println!(
            "band {band}: coherence {:.4} vs {:.4}, mean deviation {m:+.5}, tolerance {tolerance:.5}",
            mean(&estimated[range.clone()]),
            mean(&exact[range])
        );
        assert!(m.abs() < tolerance);
    }
    // From 0.26 (where |H| = 0.3) to 0.83 (|H| = 1.1).
    assert!(exact.iter().cloned().fold(f64::INFINITY, f64::min) < 0.3);
    assert!(exact.iter().cloned().fold(0.0, f64::max) > 0.8);
}

#[test]
fn h1_is_unbiased_by_output_noise_and_scatters_as_bendat_and_piersol_say() {
    /// The rms of the normalised deviations over about 1050 effectively independent bins is known
    /// to 2.2 %; 8 %.
    const RMS_TOLERANCE: f64 = 0.08;
    /// Mean normalised deviation: its standard error is about 1 / sqrt(1050) = 0.03; five.
    const MEAN_TOLERANCE: f64 = 0.15;
    /// The error computed from the estimated coherence against the one from the true coherence:
    /// the estimate scatters by a few per cent here, so a bound of 50 % catches only a wrong
    /// formula or a wrong n_d.
    const ESTIMATED_ERROR_TOLERANCE: f64 = 0.5;
    let noise = 0.25;
    let welch = Welch::new(4096);
    let (x, y, h) = noisy_fir(noise, 1 << 20);
    let s = spectra(&x, &y, &welch);
    let (mut gain_z, mut phase_z) = (Vec::new(), Vec::new());
    for ((f, h1), err) in s.freq.iter().zip(s.h1()).zip(s.h1_random_error()).skip(2) {
        let exact = h(*f);
        let g2 = exact.norm_sqr() / (exact.norm_sqr() + noise);
        let predicted = random_error_h1(g2, s.equivalent_segments);
        // The error estimated from the estimated coherence is close to the one from the true.
        assert!(
            (err / predicted - 1.0).abs() < ESTIMATED_ERROR_TOLERANCE,
            "{err} vs {predicted}"
        );
        gain_z.push((h1.norm() / exact.norm() - 1.0) / predicted);
        phase_z.push((h1 / exact).arg() / predicted);
    }
    let rms = |z: &[f64]| (z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64).sqrt();
    println!(
        "H1: gain z mean {:+.3} rms {:.3}; phase z mean {:+.3} rms {:.3}",
        mean(&gain_z),
        rms(&gain_z),
        mean(&phase_z),
        rms(&phase_z)
    );
    assert!(mean(&gain_z).abs() < MEAN_TOLERANCE && mean(&phase_z).abs() < MEAN_TOLERANCE);
    assert!((rms(&gain_z) - 1.0).abs() < RMS_TOLERANCE && (rms(&phase_z) - 1.0).abs() < RMS_TOLERANCE);
}

#[test]
fn random_error_h1_closed_form_and_the_refused_mismatch() {
    // gamma^2 = 0.5, n_d = 50: sqrt(0.5 / (2 * 0.5 * 50)) = 0.1.
    assert!((random_error_h1(0.5, 50.0) - 0.1).abs() < 1e-15);
    assert_eq!(random_error_h1(1.0, 10.0), 0.0);
    assert!(random_error_h1(0.0, 10.0).is_infinite());
    let e = welch_cross(&[0.0; 64], &[0.0; 63], 1.0, &Welch::new(32)).unwrap_err();
    assert_eq!(e, SpectrumError::LengthMismatch { x: 64, y: 63 });
    let mut y = vec![0.0; 64];
    y[5] = f64::INFINITY;
    let e = welch_cross(&[0.0; 64], &y, 1.0, &Welch::new(32)).unwrap_err();
    assert_eq!(e, SpectrumError::NotFinite { series: "y", index: 5 });
}

#[test]
fn the_auto_spectra_of_the_one_pass_are_those_of_welch_psd() {
    let (x, y) = delayed(5, 5000, 31);
    let welch = Welch::new(256);
    let s = spectra(&x, &y, &welch);
    assert_eq!(s.input(), welch_psd(&x, DT, &welch).unwrap());
    assert_eq!(s.output(), welch_psd(&y, DT, &welch).unwrap());
    assert!(s.coherence().iter().all(|g| (0.0..=1.0).contains(g)));
}
