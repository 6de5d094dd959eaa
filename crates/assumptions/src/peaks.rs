//! Peaks of traces and corner excursions: what the unilateral and linearity checks compare.

use ridecheck_machine::{Machine, Trace};

/// A coordinate whose peak corner excursion is below this fraction of the largest coordinate's is
/// "not excited" for the unilateral and linearity checks: its relative error would divide round-off
/// by round-off.
pub(crate) const NEGLIGIBLE_EXCURSION_FRACTION: f64 = 1e-3;

/// Names of the entries of [`peaks`].
pub(crate) const PEAK_NAMES: [&str; 4] = ["heave", "pitch", "roll", "accel"];

/// Largest |x| (0 for no values).
pub(crate) fn peak_abs(values: impl Iterator<Item = f64>) -> f64 {
    values.fold(0.0, |m, x| m.max(x.abs()))
}

/// Largest |q_i| and |z''| of a trace: (heave m, pitch rad, roll rad, accel m/s^2).
pub(crate) fn peaks(trace: &Trace) -> [f64; 4] {
    [
        peak_abs(trace.q.iter().map(|q| q[0])),
        peak_abs(trace.q.iter().map(|q| q[1])),
        peak_abs(trace.q.iter().map(|q| q[2])),
        peak_abs(trace.qdd.iter().map(|a| a[0])),
    ]
}

/// Lever arms that turn (z, th1, th2) into corner excursions, m: 1, max(l1, l2), l.
pub(crate) fn excursion_levers_m(m: &Machine) -> [f64; 3] {
    [1.0, m.l1_m.max(m.l2_m), m.half_track_m]
}

/// |a - b| / |b| (0 when both are 0).
pub(crate) fn relative(a: f64, b: f64) -> f64 {
    if b == 0.0 {
        if a == 0.0 { 0.0 } else { f64::INFINITY }
    } else {
        (a - b).abs() / b.abs()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_difference_handles_zero() {
        assert_eq!(relative(0.0, 0.0), 0.0);
        assert_eq!(relative(1.0, 0.0), f64::INFINITY);
        assert_eq!(relative(1.5, -1.0), 2.5);
        assert_eq!(peak_abs([1.0, -3.0, 2.0].into_iter()), 3.0);
    }
}
