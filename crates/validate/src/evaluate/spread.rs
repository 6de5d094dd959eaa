//! The spread one random record may show about the analytic model's expectation, per statistical
//! check: the RMS of a band, the seat's a_w, a resonance's peak gain (Bendat & Piersol 2010, ch. 8-9).

use super::Spread;
use crate::spectral::{Channel, Frf, SpectralAnalysis};

/// The length of the record the statistics of a random road are taken over (the analysis
/// window), s.
pub(super) fn record_s(s: &SpectralAnalysis) -> f64 {
    s.window_s.1 - s.window_s.0
}

/// The spread of one record's RMS about the exact band RMS, from the statistical bandwidth of the
/// exact PSD and the record's length: 1 / (2 sqrt(B_s T)) (Bendat & Piersol 2010, ch. 8).
pub(super) fn rms_spread(bandwidth_hz: Option<f64>, record_s: f64) -> Spread {
    let sigma = bandwidth_hz.map_or(f64::INFINITY, |b| ridecheck_signal::random_error_rms(b, record_s));
    Spread {
        sigma,
        bias: 0.0,
        basis: format!(
            "B_s {} Hz x T {} s: 1/(2 sqrt(B_s T))",
            bandwidth_hz.map_or("unknown".to_string(), crate::format::num),
            crate::format::num(record_s)
        ),
    }
}

/// The spread of the twin's vibration total value at the seat (factors 1, 1, 1) about the expected
/// one: each axis's a_w errs by 1 / (2 sqrt(B_s T)) of its weighted PSD; the mean squares add, and
/// their standard deviations at most add (the axes move together: this is the bound, not the
/// independent sum), so sigma_vtv <= sum_i sigma_i a_i^2 / sum_i a_i^2.
pub(super) fn seat_aw_spread(s: &SpectralAnalysis) -> Spread {
    let t = record_s(s);
    let (mut num, mut den, mut parts) = (0.0, 0.0, Vec::new());
    for p in &s.psd {
        if let (Channel::Seat(axis), Some(a)) = (p.channel, p.weighted_psd_rms) {
            let sigma = p.weighted_rms_spread(t);
            num += sigma * a * a;
            den += a * a;
            parts.push(format!(
                "{} B_s {} Hz",
                axis.name(),
                p.weighted_statistical_bandwidth_hz
                    .map_or("unknown".to_string(), crate::format::num)
            ));
        }
    }
    let sigma = if den > 0.0 { num / den } else { f64::INFINITY };
    Spread {
        sigma,
        bias: 0.0,
        basis: format!(
            "weighted {}, T {} s: 1/(2 sqrt(B_s T)) per axis",
            parts.join(", "),
            crate::format::num(t)
        ),
    }
}

/// The spread of the twin's peak |H1| about the exact peak |H|: the random error of a gain estimate
/// sqrt(1 - gamma^2) / (|gamma| sqrt(2 n_d)) at the coherence of the resonance's bin (Bendat &
/// Piersol 2010, ch. 9), and the resolution bias of a smoothed resonance peak,
/// -(1/3) (B_e / B_r)^2 (ibid., ch. 8, bias of spectral estimates at a peak), with B_e = 1.5 / T_seg
/// the Hann window's effective resolution bandwidth and B_r the exact peak's half-power bandwidth.
pub(super) fn peak_gain_spread(f: &Frf, s: &SpectralAnalysis) -> Spread {
    let n_d = s.equivalent_segments;
    let sigma = f
        .twin_coherence_min
        .map_or(f64::INFINITY, |g| ridecheck_signal::random_error_h1(g, n_d));
    let b_e = HANN_RESOLUTION_BANDWIDTH_SEGMENTS / s.segment_s;
    let b_r = half_power_bandwidth_hz(&f.analytic, f.resonance);
    let bias = b_r.map_or(0.0, |b| -(b_e / b).powi(2) / 3.0);
    Spread {
        sigma,
        bias,
        basis: format!(
            "coherence {} over n_d {}: sqrt(1 - g^2)/(g sqrt(2 n_d)); bias -(B_e/B_r)^2/3 = {} (B_e {} Hz, B_r {} Hz)",
            f.twin_coherence_min.map_or("unknown".to_string(), crate::format::num),
            crate::format::num(n_d),
            crate::format::num(bias),
            crate::format::num(b_e),
            b_r.map_or("unknown".to_string(), crate::format::num)
        ),
    }
}

/// The effective (noise) resolution bandwidth of a Hann-windowed segment of T_seg seconds, in units
/// of 1 / T_seg: 1.5 (Harris 1978, Table 1, equivalent noise bandwidth of the Hann window).
const HANN_RESOLUTION_BANDWIDTH_SEGMENTS: f64 = 1.5;

/// The half-power bandwidth of the peak `(f, |H|)` of the curve, Hz: the width between the
/// frequencies either side where |H|^2 falls to half the peak's (linear between the curve's points);
/// `None` if the curve does not fall that far on both sides.
fn half_power_bandwidth_hz(curve: &[(f64, f64)], peak: (f64, f64)) -> Option<f64> {
    let level = peak.1 / std::f64::consts::SQRT_2;
    let i = curve.partition_point(|p| p.0 < peak.0);
    let crossing = |a: (f64, f64), b: (f64, f64)| a.0 + (level - a.1) * (b.0 - a.0) / (b.1 - a.1);
    let above = curve[i..].windows(2).find(|w| w[0].1 >= level && w[1].1 < level)?;
    let below = curve[..i.min(curve.len())]
        .windows(2)
        .rev()
        .find(|w| w[1].1 >= level && w[0].1 < level)?;
    let width = crossing(above[0], above[1]) - crossing(below[1], below[0]);
    (width.is_finite() && width > 0.0).then_some(width)
}
