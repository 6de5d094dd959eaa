//! Comparison metrics between two sampled signals on the same time grid, and the per-tire dynamic
//! load coefficient (eq. 9).

/// A signed extreme of a signal: the sample of largest |x| and its time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// The value (with its sign), in the signal's unit.
    pub value: f64,
    /// When it occurs, s.
    pub t_s: f64,
}

/// The sample of largest magnitude (the first one on ties); zero at t = 0 for an empty signal.
pub fn peak(t_s: &[f64], x: &[f64]) -> Peak {
    let mut best = Peak { value: 0.0, t_s: 0.0 };
    for (&t, &v) in t_s.iter().zip(x) {
        if v.abs() > best.value.abs() {
            best = Peak { value: v, t_s: t };
        }
    }
    best
}

/// Largest value (signed maximum, not magnitude) and its time.
pub fn max(t_s: &[f64], x: &[f64]) -> Peak {
    let mut best = Peak {
        value: f64::NEG_INFINITY,
        t_s: 0.0,
    };
    for (&t, &v) in t_s.iter().zip(x) {
        if v > best.value {
            best = Peak { value: v, t_s: t };
        }
    }
    best
}

/// Root mean square.
pub fn rms(x: &[f64]) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// How far one time history is from a reference on the same samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HistoryError {
    /// Largest |reference|.
    pub reference_peak: f64,
    /// Largest |other|.
    pub other_peak: f64,
    /// Largest |other - reference|.
    pub max_abs_error: f64,
    /// When it occurs, s.
    pub t_max_error_s: f64,
    /// max |other - reference| / max |reference| (0 when both are zero).
    pub max_error_over_peak: f64,
    /// rms(other - reference) / rms(reference) (0 when both are zero).
    pub nrms_error: f64,
}

/// Compares `other` with `reference` sample by sample (same length and times).
pub fn history_error(t_s: &[f64], reference: &[f64], other: &[f64]) -> HistoryError {
    let n = reference.len().min(other.len()).min(t_s.len());
    let diff: Vec<f64> = (0..n).map(|i| other[i] - reference[i]).collect();
    let worst = peak(&t_s[..n], &diff);
    let reference_peak = reference[..n].iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    let other_peak = other[..n].iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    let ratio = over_peak;
    HistoryError {
        reference_peak,
        other_peak,
        max_abs_error: worst.value.abs(),
        t_max_error_s: worst.t_s,
        max_error_over_peak: ratio(worst.value.abs(), reference_peak),
        nrms_error: ratio(rms(&diff), rms(&reference[..n])),
    }
}

/// An error over a peak: `error / peak`, 0 when both are zero, infinite for an error over a zero peak.
pub fn over_peak(error: f64, peak: f64) -> f64 {
    if peak > 0.0 {
        error / peak
    } else if error == 0.0 {
        0.0
    } else {
        f64::INFINITY
    }
}

/// Relative error |x - reference| / |reference|; the absolute error when the reference is zero.
pub fn relative_error(reference: f64, x: f64) -> f64 {
    if reference != 0.0 {
        (x - reference).abs() / reference.abs()
    } else {
        (x - reference).abs()
    }
}

/// The dynamic load coefficient of one tire over a run (eq. 9, DLC = F_d / G), in the two forms the
/// report gives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dlc {
    /// Peak total tire force over the static load, max_t F(t) / G.
    pub peak: f64,
    /// When the peak occurs, s.
    pub t_peak_s: f64,
    /// rms(F(t) - G) / G: the RMS dynamic force over the static load.
    pub rms_dynamic: f64,
}

/// DLC of a tire from its total force history `force_n` and static load `static_n` (eq. 9).
pub fn dlc(t_s: &[f64], force_n: &[f64], static_n: f64) -> Dlc {
    let top = max(t_s, force_n);
    let dynamic: Vec<f64> = force_n.iter().map(|f| f - static_n).collect();
    Dlc {
        peak: top.value / static_n,
        t_peak_s: top.t_s,
        rms_dynamic: rms(&dynamic) / static_n,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn history_error_of_a_scaled_sine() {
        let t: Vec<f64> = (0..1000).map(|i| i as f64 * 1e-3).collect();
        let a: Vec<f64> = t.iter().map(|t| (10.0 * t).sin()).collect();
        let b: Vec<f64> = a.iter().map(|x| 1.01 * x).collect();
        let e = history_error(&t, &a, &b);
        // b - a = 0.01 a: both ratios are exactly 1%.
        assert!((e.max_error_over_peak - 0.01).abs() < 1e-12, "{e:?}");
        assert!((e.nrms_error - 0.01).abs() < 1e-12, "{e:?}");
        assert!((e.other_peak - 1.01 * e.reference_peak).abs() < 1e-12);
    }

    #[test]
    fn peak_keeps_sign_and_time() {
        let p = peak(&[0.0, 1.0, 2.0], &[0.5, -2.0, 1.0]);
        assert_eq!(p, Peak { value: -2.0, t_s: 1.0 });
    }

    #[test]
    fn dlc_of_a_tire_force() {
        // F = G (1 + 0.6 sin): peak 1.6 G, rms dynamic 0.6 / sqrt 2 over whole periods.
        let g = 9810.0;
        let t: Vec<f64> = (0..1000).map(|i| i as f64 * 1e-3).collect();
        let f: Vec<f64> = t
            .iter()
            .map(|t| g * (1.0 + 0.6 * (2.0 * std::f64::consts::PI * t).sin()))
            .collect();
        let d = dlc(&t, &f, g);
        assert!((d.peak - 1.6).abs() < 1e-9, "{d:?}");
        assert!((d.rms_dynamic - 0.6 / 2f64.sqrt()).abs() < 1e-9, "{d:?}");
        assert!((d.t_peak_s - 0.25).abs() < 1e-12);
    }
}
