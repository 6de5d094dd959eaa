//! The frames of the 3-D scene, and values at common times. (The time series are decimated by
//! another rule, which keeps every extreme: [`crate::minmax`].)
//!
//! The scene keeps, for every tick of the grid `t0 + k / rate_hz` ([`crate::scene::MAX_SCENE_RATE_HZ`]),
//! the first sample at or after that tick: a decimation, never an interpolation, so every pose drawn
//! is a pose of the run at one of its own times. The last sample is always kept, so a recording ends
//! where the run ends.
//! Only the error series (one model minus another) needs values at common times; it takes the times
//! kept from the reference trace and interpolates the other one linearly (exact when both share
//! their sample times, as the validate crate's runs do).

/// Part of a grid step within which a sample counts as lying on a grid tick: absorbs the rounding
/// of `i * dt` against `k / rate` (a few ulps of a time of order 10 s is ~1e-15 s, far below this).
const GRID_SLACK_FRACTION: f64 = 1e-6;

/// Indices of the samples of `t_s` (sorted, ascending) kept at a recording rate of `rate_hz`.
///
/// A non-positive or non-finite rate keeps every sample.
pub fn decimate(t_s: &[f64], rate_hz: f64) -> Vec<usize> {
    let n = t_s.len();
    if n == 0 {
        return Vec::new();
    }
    if !(rate_hz.is_finite() && rate_hz > 0.0) {
        return (0..n).collect();
    }
    let step_s = 1.0 / rate_hz;
    let slack_s = GRID_SLACK_FRACTION * step_s;
    let t0 = t_s[0];
    let mut kept = Vec::with_capacity(((t_s[n - 1] - t0) * rate_hz) as usize + 2);
    let mut next_tick = 0.0_f64; // index k of the next grid tick, as f64
    for (i, &t) in t_s.iter().enumerate() {
        if t - t0 >= next_tick * step_s - slack_s {
            kept.push(i);
            next_tick = ((t - t0 + slack_s) / step_s).floor() + 1.0;
        }
    }
    if kept.last() != Some(&(n - 1)) {
        kept.push(n - 1);
    }
    kept
}

/// Value at `t` of the series (`t_s`, `values`) by linear interpolation; `None` outside its range.
pub fn interpolate(t_s: &[f64], values: &[f64], t: f64) -> Option<f64> {
    let n = t_s.len().min(values.len());
    if n == 0 || t < t_s[0] || t > t_s[n - 1] {
        return None;
    }
    // First index whose time is >= t.
    let j = t_s[..n].partition_point(|&ti| ti < t);
    if t_s[j] == t || j == 0 {
        return Some(values[j]);
    }
    let (ta, tb) = (t_s[j - 1], t_s[j]);
    let w = (t - ta) / (tb - ta);
    Some(values[j - 1] + w * (values[j] - values[j - 1]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_one_sample_per_tick_and_the_last() {
        // 1e-4 s samples over 1 s at 100 Hz: every 100th sample, plus the last one (already a tick).
        let t: Vec<f64> = (0..=10_000).map(|i| i as f64 * 1e-4).collect();
        let kept = decimate(&t, 100.0);
        assert_eq!(kept.len(), 101);
        assert!(kept.iter().enumerate().all(|(k, &i)| i == 100 * k), "{:?}", &kept[..5]);
    }

    #[test]
    fn decimation_of_a_coarser_trace_keeps_everything() {
        let t: Vec<f64> = (0..50).map(|i| i as f64 * 0.01).collect();
        assert_eq!(decimate(&t, 1000.0), (0..50).collect::<Vec<_>>());
        assert_eq!(decimate(&t, 0.0).len(), 50);
    }

    #[test]
    fn decimation_with_a_step_that_does_not_divide() {
        // dt = 3e-4 s, rate 1 kHz: one sample per millisecond tick (the first at or after it).
        let t: Vec<f64> = (0..=3334).map(|i| i as f64 * 3e-4).collect();
        let kept = decimate(&t, 1000.0);
        let rate = (kept.len() - 1) as f64 / t[t.len() - 1];
        assert!((rate - 1000.0).abs() < 1.0, "{rate}");
        for w in kept.windows(2) {
            let gap = t[w[1]] - t[w[0]];
            assert!(gap <= 1e-3 + 3e-4 + 1e-12, "{gap}");
        }
    }

    #[test]
    fn interpolation_is_exact_on_samples_and_linear_between() {
        let t = [0.0, 1.0, 3.0];
        let v = [0.0, 2.0, -2.0];
        assert_eq!(interpolate(&t, &v, 1.0), Some(2.0));
        assert_eq!(interpolate(&t, &v, 2.0), Some(0.0));
        assert_eq!(interpolate(&t, &v, 0.0), Some(0.0));
        assert_eq!(interpolate(&t, &v, 3.5), None);
    }
}
