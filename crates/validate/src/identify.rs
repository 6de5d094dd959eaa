//! Black-box identification of damped modes from a free response: the matrix pencil method on the
//! stacked coordinates.
//!
//! A free response of a linear system with n underdamped modes is, on every coordinate c,
//! `y_c[k] = sum_i R_ci z_i^k` with z_i = exp(lambda_i dt) (2n complex exponentials in conjugate pairs).
//! The matrix pencil method (Hua and Sarkar, "Matrix pencil method for estimating parameters of
//! exponentially damped/undamped sinusoids in noise", IEEE Trans. ASSP 38(5), 1990; the multi-channel
//! form stacks the Hankel matrices of all channels) finds the z_i as the eigenvalues of
//! V1^+ V2, where V1 and V2 are the dominant right singular vectors of the stacked Hankel matrix with
//! its last and first row removed. It uses the signal only (no matrices of the system), separates
//! modes that are close in frequency as long as the data are clean, and is exact for exact data.
//! From lambda_i: omega_n = |lambda|, zeta = -Re(lambda) / |lambda|, omega_d = Im(lambda).

use nalgebra::{Complex, DMatrix, SVD};
use ridecheck_machine::Trace;

/// Sample step of the signals the matrix pencil sees, s. Decimating the 1 ms traces to 2 ms keeps
/// 15 samples per period of the stiffest (200 rad/s) mode and a small SVD.
pub const IDENTIFY_DT_S: f64 = 2e-3;

/// Largest pencil parameter L (columns of the Hankel matrix - 1). Exact data need only L >= model
/// order; a cap keeps the SVD small (rows ~ channels x samples, columns L + 1) and fast.
pub const MAX_PENCIL: usize = 120;

/// An offset term is fitted only when its singular value stands above this fraction of the largest:
/// below it the data hold no offset, and a direction of round-off in the signal subspace would
/// bias the modes (measured: 5e-4 on the heave pulsation of exact data).
const OFFSET_RELATIVE_SV: f64 = 1e-9;

/// One identified mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IdentifiedMode {
    /// |lambda|, rad/s (the undamped pulsation for a classically damped mode).
    pub omega_n_rad_s: f64,
    /// Im(lambda), rad/s.
    pub omega_d_rad_s: f64,
    /// -Re(lambda) / |lambda|.
    pub zeta: f64,
}

/// Why identification failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IdentifyError {
    /// Too few samples for the requested model order.
    #[error("{samples} samples per channel, the matrix pencil needs at least {needed}")]
    TooShort {
        /// Samples per channel.
        samples: usize,
        /// Samples needed.
        needed: usize,
    },
    /// Fewer oscillating modes were found than asked for.
    #[error("found {found} oscillating modes in the free response, expected {wanted}")]
    ModesMissing {
        /// Asked for.
        wanted: usize,
        /// Found.
        found: usize,
    },
}

/// Identifies `n_modes` underdamped modes from the channels `channels` (each sampled every `dt_s`,
/// all of the same length), using every `decimate`-th sample. With `with_offset`, one extra real
/// exponential (a constant offset, z = 1) is allowed for, when the data hold one, and discarded.
/// Modes are returned sorted by increasing omega_n.
pub fn matrix_pencil(
    channels: &[Vec<f64>],
    dt_s: f64,
    decimate: usize,
    n_modes: usize,
    with_offset: bool,
) -> Result<Vec<IdentifiedMode>, IdentifyError> {
    let lambdas = pencil_eigenvalues(channels, dt_s, decimate, n_modes, with_offset)?;
    let mut modes: Vec<IdentifiedMode> = lambdas
        .iter()
        .filter(|lambda| lambda.im > 0.0)
        .map(|lambda| {
            let omega_n = lambda.norm();
            IdentifiedMode {
                omega_n_rad_s: omega_n,
                omega_d_rad_s: lambda.im,
                zeta: -lambda.re / omega_n,
            }
        })
        .collect();
    if modes.len() < n_modes {
        return Err(IdentifyError::ModesMissing {
            wanted: n_modes,
            found: modes.len(),
        });
    }
    modes.sort_by(|a, b| a.omega_n_rad_s.total_cmp(&b.omega_n_rad_s));
    Ok(modes)
}

/// The continuous-time eigenvalues lambda = ln(z) / dt of the matrix pencil of `channels`, for a
/// model of `n_modes` modes (2 n_modes exponentials, each oscillating mode a conjugate pair and each
/// overdamped one two real exponentials) and an offset when `with_offset` (see [`matrix_pencil`]).
/// A real z gives a real lambda (Im exactly 0 from the real Schur form, or pi / dt for a negative
/// z, which no sampled decay gives).
pub fn pencil_eigenvalues(
    channels: &[Vec<f64>],
    dt_s: f64,
    decimate: usize,
    n_modes: usize,
    with_offset: bool,
) -> Result<Vec<Complex<f64>>, IdentifyError> {
    let decimate = decimate.max(1);
    let data: Vec<Vec<f64>> = channels
        .iter()
        .map(|c| c.iter().step_by(decimate).copied().collect())
        .collect();
    let dt = dt_s * decimate as f64;
    let n = data.iter().map(Vec::len).min().unwrap_or(0);
    let order = 2 * n_modes + usize::from(with_offset);
    let needed = 3 * order + 2;
    if n < needed {
        return Err(IdentifyError::TooShort { samples: n, needed });
    }
    let pencil = (n / 3).clamp(order + 1, MAX_PENCIL.max(order + 1));
    let rows_per_channel = n - pencil;
    // Stacked Hankel matrix: Y[(c, i), j] = y_c[i + j], i < n - L, j <= L.
    let mut y = DMatrix::<f64>::zeros(rows_per_channel * data.len(), pencil + 1);
    for (c, signal) in data.iter().enumerate() {
        // Scale each channel to unit peak so that a coordinate with small units (rad vs m) still
        // weighs in the subspace.
        let scale = signal.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        let scale = if scale > 0.0 { 1.0 / scale } else { 0.0 };
        for i in 0..rows_per_channel {
            for j in 0..=pencil {
                y[(c * rows_per_channel + i, j)] = signal[i + j] * scale;
            }
        }
    }
    // The right singular vectors of Y are those of R in Y = Q R (R is (L + 1) x (L + 1)): a small
    // square SVD instead of a tall one.
    let svd = SVD::new_unordered(y.qr().r(), false, true);
    let v_t = svd.v_t.expect("SVD computed with V");
    let sv = &svd.singular_values;
    let mut rank: Vec<usize> = (0..sv.len()).collect();
    rank.sort_by(|&a, &b| sv[b].total_cmp(&sv[a]));
    let order = if with_offset && sv[rank[order - 1]] < OFFSET_RELATIVE_SV * sv[rank[0]] {
        order - 1
    } else {
        order
    };
    // Dominant right singular vectors as columns: (L + 1) x order.
    let mut v = DMatrix::<f64>::zeros(pencil + 1, order);
    for (col, &r) in rank.iter().take(order).enumerate() {
        v.set_column(col, &v_t.row(r).transpose());
    }
    let v1 = v.rows(0, pencil).into_owned();
    let v2 = v.rows(1, pencil).into_owned();
    // Least squares V1 A = V2 through the QR of V1 (full column rank: its columns are orthonormal
    // vectors of length L + 1 with one entry removed). Measured: nalgebra's SVD pseudo-inverse of
    // this tall, thin V1 was wrong for some lengths (0.5% error on the heave pulsation of an exact
    // response of 2001 samples); the QR solve is exact to round-off for every length tried.
    let qr = v1.qr();
    let qt_v2 = qr.q().transpose() * v2;
    let a = qr.r().solve_upper_triangular(&qt_v2).expect("V1 has full column rank");
    let eig = a.complex_eigenvalues();
    Ok(eig
        .iter()
        .map(|z: &Complex<f64>| Complex::new(z.norm().ln(), z.arg()) / dt)
        .collect())
}

/// How far a pulsation is from a reference, on a log scale: |ln(omega / reference)|. Both pairings
/// below use it, so that 10% above and 10% below count alike whatever the mode's pulsation.
fn log_distance(omega_rad_s: f64, reference_rad_s: f64) -> f64 {
    (omega_rad_s / reference_rad_s).ln().abs()
}

/// The omega_n of the identified mode nearest to `reference_rad_s` ([`log_distance`]), `None` when
/// there is none. Each reference picks on its own (two may pick the same mode): used to set the
/// undamped p of eq. (8) beside the twin's |lambda|, whose labels may differ from the damped modes'
/// when l1 != l2 mixes heave and pitch.
pub fn nearest_pulsation(modes: &[IdentifiedMode], reference_rad_s: f64) -> Option<f64> {
    ridecheck_model::modes::nearest_pulsation(reference_rad_s, modes.iter().map(|m| m.omega_n_rad_s))
}

/// Pairs identified modes with reference pulsations: returns, for each reference, the index of the
/// identified mode, choosing the one-to-one assignment that minimizes the sum of [`log_distance`].
/// Used to label black-box modes (heave, pitch, roll) by the nearest analytic pulsation.
pub fn match_to_reference(modes: &[IdentifiedMode], reference_rad_s: &[f64]) -> Vec<usize> {
    fn permute(
        k: usize,
        used: &mut Vec<bool>,
        cur: &mut Vec<usize>,
        best: &mut (f64, Vec<usize>),
        cost: &dyn Fn(&[usize]) -> f64,
        n: usize,
    ) {
        if cur.len() == k {
            let c = cost(cur);
            if c < best.0 {
                *best = (c, cur.clone());
            }
            return;
        }
        for i in 0..n {
            if !used[i] {
                used[i] = true;
                cur.push(i);
                permute(k, used, cur, best, cost, n);
                cur.pop();
                used[i] = false;
            }
        }
    }
    let cost = |assign: &[usize]| -> f64 {
        assign
            .iter()
            .zip(reference_rad_s)
            .map(|(&i, &r)| log_distance(modes[i].omega_n_rad_s, r))
            .sum()
    };
    let mut best = (f64::INFINITY, Vec::new());
    permute(
        reference_rad_s.len().min(modes.len()),
        &mut vec![false; modes.len()],
        &mut Vec::new(),
        &mut best,
        &cost,
        modes.len(),
    );
    best.1
}

/// The signals the matrix pencil sees of a machine with an axle suspension: z, th1, th2 and the
/// wheels as their four hop patterns (sum_w sign_w z_w). The same signal space as the four
/// heights, but each channel led by one hop mode, so that the pencil (every channel scaled to unit
/// peak) separates hop modes 1% apart; on the four heights the twin's 1e-4 errors moved the
/// identified hop pulsations by up to 4e-3 (measured on axle-eigen).
pub fn wheeled_channels(trace: &Trace) -> Vec<Vec<f64>> {
    let mut channels: Vec<Vec<f64>> = (0..3).map(|i| trace.q_series(i)).collect();
    channels.extend(ridecheck_machine::HopPattern::ALL.map(|h| {
        let signs = h.signs();
        trace
            .wheels
            .iter()
            .map(|s| (0..4).map(|w| signs[w] * s.z_m[w]).sum::<f64>())
            .collect::<Vec<f64>>()
    }));
    channels
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Exact data identify to round-off; this bound leaves room for the conditioning of close modes.
    const EXACT_DATA_RELATIVE_TOL: f64 = 1e-6;

    fn damped(omega_n: f64, zeta: f64, phase: f64, t: f64) -> f64 {
        let wd = omega_n * (1.0 - zeta * zeta).sqrt();
        (-zeta * omega_n * t).exp() * (wd * t + phase).sin()
    }

    fn check(found: &IdentifiedMode, omega_n: f64, zeta: f64) {
        let ew = (found.omega_n_rad_s - omega_n).abs() / omega_n;
        let ez = (found.zeta - zeta).abs() / zeta;
        assert!(
            ew < EXACT_DATA_RELATIVE_TOL,
            "omega {} vs {omega_n}: {ew:e}",
            found.omega_n_rad_s
        );
        assert!(ez < EXACT_DATA_RELATIVE_TOL, "zeta {} vs {zeta}: {ez:e}", found.zeta);
    }

    #[test]
    fn recovers_three_modes_of_the_paper_machine() {
        // Heave 50, roll 100, pitch 200 rad/s with the damping ratios of c = 800 Ns/m (eq. 7).
        let dt = 1e-3;
        let modes = [(50.0, 0.016), (100.0, 0.016), (200.0, 0.032)];
        let ch: Vec<Vec<f64>> = (0..3)
            .map(|c| {
                (0..2000)
                    .map(|k| {
                        let t = k as f64 * dt;
                        let (w, z) = modes[c];
                        0.002 * damped(w, z, 0.0, t)
                    })
                    .collect()
            })
            .collect();
        // With and without room for an offset the data do not have.
        for with_offset in [false, true] {
            let found = matrix_pencil(&ch, dt, 2, 3, with_offset).unwrap();
            for (f, &(w, z)) in found.iter().zip(&modes) {
                check(f, w, z);
            }
        }
    }

    #[test]
    fn separates_two_close_coupled_modes_on_shared_channels() {
        // Two modes 2% apart, both present on both channels (as heave and pitch of a machine with
        // l1 != l2), plus a third on its own channel; and a constant offset allowed for.
        let dt = 2e-3;
        let (w1, z1, w2, z2, w3, z3) = (40.0, 0.02, 40.8, 0.03, 90.0, 0.01);
        let n = 1500;
        let heave: Vec<f64> = (0..n)
            .map(|k| {
                let t = k as f64 * dt;
                0.7 * damped(w1, z1, 0.3, t) + 0.3 * damped(w2, z2, 1.0, t) + 1e-3
            })
            .collect();
        let pitch: Vec<f64> = (0..n)
            .map(|k| {
                let t = k as f64 * dt;
                -0.4 * damped(w1, z1, 0.3, t) + 0.9 * damped(w2, z2, 1.0, t)
            })
            .collect();
        let roll: Vec<f64> = (0..n).map(|k| damped(w3, z3, 0.0, k as f64 * dt)).collect();
        let found = matrix_pencil(&[heave, pitch, roll], dt, 1, 3, true).unwrap();
        check(&found[0], w1, z1);
        check(&found[1], w2, z2);
        check(&found[2], w3, z3);
        let idx = match_to_reference(&found, &[w2 * 1.001, w3 * 0.99, w1]);
        assert_eq!(idx, vec![1, 2, 0]);
        // Nearest on its own: both references near w1 pick it, one-to-one or not.
        assert_eq!(nearest_pulsation(&found, w1 * 1.005), Some(found[0].omega_n_rad_s));
        assert_eq!(nearest_pulsation(&found, w1 * 0.9), Some(found[0].omega_n_rad_s));
        assert_eq!(nearest_pulsation(&found, w3 * 3.0), Some(found[2].omega_n_rad_s));
        assert_eq!(nearest_pulsation(&[], w1), None);
    }

    #[test]
    fn too_short_is_an_error() {
        let err = matrix_pencil(&[vec![0.0; 5]], 1e-3, 1, 3, false).unwrap_err();
        assert!(matches!(err, IdentifyError::TooShort { .. }));
    }
}
