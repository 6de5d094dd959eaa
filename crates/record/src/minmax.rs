//! Dense series decimated for display: the one rule by which every time series of a recording is
//! thinned (body and tire quantities, suspension, errors, seat, actuators, signals).
//!
//! The run's time range is cut into [`DISPLAY_BUCKETS`] equal buckets; of the samples in each
//! bucket the recording keeps the first, the smallest, the largest and the last (each once, in time
//! order). This is the M4 aggregation of Jugel et al., "M4: A Visualization-Oriented Time Series
//! Data Aggregation" (PVLDB 7(10), 2014): with one bucket per pixel column, the line through the
//! kept samples covers the same pixels as the line through all of them, so no plot loses a peak, a
//! notch or a step. Every value written is a sample of the run at its own time (no averaging); the
//! first and the last sample of the run are always kept. A kept sample whose value equals those of
//! the kept samples on either side is dropped: the line through its neighbours is the same flat
//! segment (a tire that never lifts off, a road that is flat before its bump). A series with at
//! most [`MAX_SAMPLES_KEPT_WHOLE`] samples is already as sparse as a plot shows, and is kept whole.
//! `--record-full` ([`crate::RecordOptions::full_rate`]) keeps every sample of every series.

/// Buckets over a run, one per pixel column of the widest plot a recording's layout can give: the
/// 1600 x 900 window the layout is laid out for ([`crate::legend`]), in which no plot is wider
/// than 1600 pixels. By M4 (module docs) one bucket per column draws the same line as every sample.
pub const DISPLAY_BUCKETS: usize = 1600;

/// A series of at most this many samples is kept whole: at most one sample per bucket on average,
/// so a plot of the whole width shows each of them.
pub const MAX_SAMPLES_KEPT_WHOLE: usize = DISPLAY_BUCKETS;

/// Indices (ascending) of the samples of the series (`t_s` sorted ascending, `value(i)` the value of
/// sample `i`) that a recording writes: every sample when `full_rate` or when the series has at
/// most [`MAX_SAMPLES_KEPT_WHOLE`] samples, else the first, min, max and last of each of
/// [`DISPLAY_BUCKETS`] buckets of time, without the inner samples of flat stretches
/// ([`drop_flat`]).
pub fn kept(t_s: &[f64], value: impl Fn(usize) -> f64, full_rate: bool) -> Vec<usize> {
    if full_rate || t_s.len() <= MAX_SAMPLES_KEPT_WHOLE {
        return (0..t_s.len()).collect();
    }
    let kept = min_max(t_s, &value, DISPLAY_BUCKETS);
    drop_flat(kept, value)
}

/// The (time, value) points a plot of the series draws: those [`kept`] keeps for display. The legend
/// placement ([`crate::legend`]) goes over these, not every sample: by M4 their line covers the same
/// pixels, and it is what a decimated file holds.
pub fn drawn(t_s: &[f64], value: impl Fn(usize) -> f64) -> Vec<(f64, f64)> {
    kept(t_s, &value, false)
        .into_iter()
        .map(|i| (t_s[i], value(i)))
        .collect()
}

/// `kept` (ascending indices) without each sample whose value equals (`==`) the values of the kept
/// samples before and after it: the line through the others is the same. The first and the last
/// stay.
pub fn drop_flat(kept: Vec<usize>, value: impl Fn(usize) -> f64) -> Vec<usize> {
    let mut out: Vec<usize> = Vec::with_capacity(kept.len());
    for (k, &i) in kept.iter().enumerate() {
        let v = value(i);
        let flat_before = out.last().is_some_and(|&p| value(p) == v);
        let flat_after = kept.get(k + 1).is_some_and(|&n| value(n) == v);
        if !(flat_before && flat_after) {
            out.push(i);
        }
    }
    out
}

/// The first, min, max and last sample of each of `buckets` equal buckets of the time range of
/// `t_s` (sorted ascending), as ascending indices, each once. A NaN value is never a min or a max
/// (it may still be kept as a bucket's first or last sample). With `buckets == 0` nothing is thinned.
pub fn min_max(t_s: &[f64], value: impl Fn(usize) -> f64, buckets: usize) -> Vec<usize> {
    let n = t_s.len();
    if n == 0 || buckets == 0 {
        return (0..n).collect();
    }
    let (t0, t1) = (t_s[0], t_s[n - 1]);
    let span = t1 - t0;
    if !(span.is_finite() && span > 0.0) {
        return (0..n).collect();
    }
    let scale = buckets as f64 / span;
    let bucket_of = |t: f64| (((t - t0) * scale) as usize).min(buckets - 1);
    let mut out = Vec::with_capacity((4 * buckets).min(n));
    let mut i = 0;
    while i < n {
        let b = bucket_of(t_s[i]);
        let first = i;
        let (mut lo, mut hi) = (i, i);
        let (mut lo_v, mut hi_v) = (value(i), value(i));
        i += 1;
        while i < n && bucket_of(t_s[i]) == b {
            let v = value(i);
            // A NaN first sample is replaced by the first number of the bucket.
            if v < lo_v || lo_v.is_nan() {
                (lo, lo_v) = (i, v);
            }
            if v > hi_v || hi_v.is_nan() {
                (hi, hi_v) = (i, v);
            }
            i += 1;
        }
        let last = i - 1;
        let mut four = [first, lo, hi, last];
        four.sort_unstable();
        for k in four {
            if out.last() != Some(&k) {
                out.push(k);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A dense, rough series: a sine with a fast chirp and a few isolated spikes, 1e-4 s apart.
    fn rough(n: usize) -> (Vec<f64>, Vec<f64>) {
        let t: Vec<f64> = (0..n).map(|i| i as f64 * 1e-4).collect();
        let v = t
            .iter()
            .enumerate()
            .map(|(i, &t)| {
                let spike = if i % 7919 == 13 { 5.0 } else { 0.0 };
                (2.0 * std::f64::consts::PI * 3.0 * t).sin() + 0.3 * (900.0 * t * t).sin() + spike
            })
            .collect();
        (t, v)
    }

    fn bucket_of(t: &[f64], buckets: usize, i: usize) -> usize {
        let span = t[t.len() - 1] - t[0];
        (((t[i] - t[0]) * buckets as f64 / span) as usize).min(buckets - 1)
    }

    #[test]
    fn every_bucket_keeps_its_extremes_first_and_last() {
        let (t, v) = rough(200_001);
        let kept = kept(&t, |i| v[i], false);
        assert!(kept.len() <= 4 * DISPLAY_BUCKETS, "{}", kept.len());
        assert!(kept.len() < t.len() / 10, "{}", kept.len());
        let mut all = vec![Vec::new(); DISPLAY_BUCKETS];
        for i in 0..t.len() {
            all[bucket_of(&t, DISPLAY_BUCKETS, i)].push(i);
        }
        let mut ours = vec![Vec::new(); DISPLAY_BUCKETS];
        for &i in &kept {
            ours[bucket_of(&t, DISPLAY_BUCKETS, i)].push(i);
        }
        let max = |s: &[usize]| s.iter().map(|&i| v[i]).fold(f64::NEG_INFINITY, f64::max);
        let min = |s: &[usize]| s.iter().map(|&i| v[i]).fold(f64::INFINITY, f64::min);
        for (b, (all, ours)) in all.iter().zip(&ours).enumerate() {
            assert!(!all.is_empty(), "bucket {b}");
            assert_eq!(max(ours), max(all), "bucket {b}");
            assert_eq!(min(ours), min(all), "bucket {b}");
            assert_eq!(ours.first(), all.first(), "bucket {b}");
            assert_eq!(ours.last(), all.last(), "bucket {b}");
        }
    }

    #[test]
    fn every_local_extreme_of_the_series_survives() {
        // Each spike is a local maximum of the original; each survives with its time and value.
        let (t, v) = rough(200_001);
        let kept = kept(&t, |i| v[i], false);
        let spikes: Vec<usize> = (0..t.len()).filter(|i| i % 7919 == 13).collect();
        assert!(spikes.len() > 20);
        for s in spikes {
            assert!(kept.binary_search(&s).is_ok(), "spike at {s} lost");
        }
        // The global extremes, the first and the last sample.
        let arg = |better: fn(f64, f64) -> bool| (0..t.len()).reduce(|a, b| if better(v[b], v[a]) { b } else { a });
        for i in [arg(|a, b| a > b), arg(|a, b| a < b)].into_iter().flatten() {
            assert!(kept.binary_search(&i).is_ok(), "extreme at {i} lost");
        }
        assert_eq!(kept.first(), Some(&0));
        assert_eq!(kept.last(), Some(&(t.len() - 1)));
    }

    #[test]
    fn the_output_is_in_time_order_without_repeats() {
        let (t, v) = rough(50_000);
        let kept = min_max(&t, |i| v[i], 700);
        assert!(kept.windows(2).all(|w| w[0] < w[1]));
        assert!(kept.windows(2).all(|w| t[w[0]] < t[w[1]]));
    }

    #[test]
    fn a_short_series_and_a_full_rate_one_are_unchanged() {
        let (t, v) = rough(MAX_SAMPLES_KEPT_WHOLE);
        assert_eq!(kept(&t, |i| v[i], false), (0..t.len()).collect::<Vec<_>>());
        let (t, v) = rough(100_000);
        assert_eq!(kept(&t, |i| v[i], true).len(), 100_000);
        assert!(kept(&[], |_| 0.0, false).is_empty());
        assert_eq!(min_max(&[1.0], |_| 0.0, 10), vec![0]);
    }

    #[test]
    fn a_flat_stretch_keeps_its_ends_only() {
        // Zero, a pulse, zero again: of the flat stretches only their first and last samples stay,
        // so the plot draws the same segments.
        let t: Vec<f64> = (0..100_000).map(|i| i as f64).collect();
        let v = |i: usize| if (40_000..40_010).contains(&i) { 1.0 } else { 0.0 };
        let kept = kept(&t, v, false);
        assert_eq!(kept, vec![0, 39_999, 40_000, 40_010, 99_999]);
        assert_eq!(drop_flat(vec![0, 1, 2], |_| 3.0), vec![0, 2]);
    }

    #[test]
    fn a_monotone_stretch_keeps_two_samples_per_bucket_and_a_step_keeps_its_edge() {
        let t: Vec<f64> = (0..100_000).map(|i| i as f64).collect();
        assert_eq!(min_max(&t, |i| i as f64, 100).len(), 200);
        // A 0/1 step (a lift-off interval) rising and falling inside buckets: the first sample of
        // each level stays, so the plot shows the step where it is.
        let step = |i: usize| if (31_234..61_500).contains(&i) { 1.0 } else { 0.0 };
        let kept = min_max(&t, step, 100);
        assert!(kept.contains(&31_234) && kept.contains(&61_500), "{kept:?}");
    }

    #[test]
    fn nan_is_never_an_extreme() {
        let t: Vec<f64> = (0..10).map(|i| i as f64).collect();
        let v = [f64::NAN, 1.0, 5.0, -3.0, 2.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let kept = min_max(&t, |i| v[i], 1);
        assert_eq!(kept, vec![0, 2, 3, 9]);
    }
}
