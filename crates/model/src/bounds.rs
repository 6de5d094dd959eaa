//! Where the model's numerics hold: the checks made before any eigen decomposition or matrix
//! exponential ([`check_matrices`], [`check_exponential`]), and why a machine or a step is refused
//! ([`ModelError`]).
//!
//! Every value a machine file accepts (finite, > 0) gives matrices, but not every one gives
//! matrices that f64 can decompose: a mass of 1e-300 kg makes K / m = 1e306 s^-2, whose square (which
//! every eigen solver forms) overflows, and a tire stiffness of 1e100 N/m makes the argument of the
//! step's exponential so large that the powers that choose its scaling overflow and nalgebra's
//! `Matrix::exp` then squares u64::MAX times (a hang). Both are refused here, with the matrix and
//! the value, before they reach the solvers.

use nalgebra::{SMatrix, SVector};
use ridecheck_machine::show;

use crate::plant::LinearPlant;
#[cfg(test)]
use crate::plant::Matrices;

/// Largest magnitude of an entry of M^-1 K (s^-2), M^-1 C (s^-1), M^-1 Kr and M^-1 Cr. The eigen
/// solvers of the modes (the symmetric one of eq. 8, the Schur form of the 6x6 state matrix and the
/// complex SVD of its eigenvectors) form sums of squares and products of entries; at 1e100 these
/// stay below 1e201, far from f64::MAX = 1.8e308. The paper's machine has entries up to 4e4 s^-2
/// (pulsations of 200 rad/s): the bound is 96 orders of magnitude away from any machine.
pub const MAX_RATE_MATRIX_ENTRY: f64 = 1e100;

/// Largest 1-norm of the argument of the step's exponential, the 14x14 augmented matrix of
/// [`ExactStepper`](crate::response::ExactStepper) (A h and its hold blocks). Scaling and squaring (Al-Mohy &
/// Higham 2009) takes about log2(norm / 4.25) squarings, each of which can double the relative
/// rounding error: at 1e6, 18 squarings, 2^18 x 1.1e-16 = 3e-11 of the transition matrix, far below
/// every tolerance. Beyond about 1e30 the powers A^8 and A^10 that choose the scaling overflow and
/// nalgebra's `Matrix::exp` loops without end. The scenarios of the paper have norms below 10
/// (p_max h = 200 rad/s x 1e-4 s = 0.02).
pub const MAX_EXPONENTIAL_NORM_1: f64 = 1e6;

pub use crate::error::ModelError;

/// The largest |entry| of `m`, or the first entry that is not finite.
fn largest_entry<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> f64 {
    let mut largest = 0.0f64;
    for &x in m.iter() {
        if !x.is_finite() {
            return x;
        }
        largest = largest.max(x.abs());
    }
    largest
}

/// Checks that M of either plant is invertible with a finite inverse and that M^-1 K, M^-1 C,
/// M^-1 Kr and M^-1 Cr have finite entries of at most [`MAX_RATE_MATRIX_ENTRY`]: what the eigen
/// solvers of the modes and the step's exponential need. Costs a few NxN products.
pub fn check_matrices<const N: usize>(plant: &impl LinearPlant<N>) -> Result<(), ModelError> {
    let variant = plant.variant_name();
    let overflow = |matrix, value| ModelError::Overflow {
        matrix,
        value,
        limit: MAX_RATE_MATRIX_ENTRY,
        variant,
    };
    let md = plant.mass_diagonal();
    if let Some(&bad) = md.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
        return Err(ModelError::Modes {
            reason: format!(
                "M = diag(m, J1, J2[, m_u]) must have finite entries > 0, found {}",
                show(bad)
            ),
        });
    }
    let minv = SMatrix::<f64, N, N>::from_diagonal(&SVector::from(md.map(|x| 1.0 / x)));
    let v = largest_entry(&minv);
    if !v.is_finite() || v > MAX_RATE_MATRIX_ENTRY {
        return Err(overflow("M^-1", v));
    }
    let products: [(&'static str, f64); 4] = [
        ("M^-1 K", largest_entry(&(minv * plant.stiffness()))),
        ("M^-1 C", largest_entry(&(minv * plant.damping()))),
        ("M^-1 Kr", largest_entry(&(minv * plant.road_stiffness()))),
        ("M^-1 Cr", largest_entry(&(minv * plant.road_damping()))),
    ];
    for (matrix, value) in products {
        if !value.is_finite() || value > MAX_RATE_MATRIX_ENTRY {
            return Err(overflow(matrix, value));
        }
    }
    Ok(())
}

/// Checks the argument of a matrix exponential: finite, with a 1-norm of at most
/// [`MAX_EXPONENTIAL_NORM_1`]; `dt_s` is the step it was built for (for the message).
pub fn check_exponential<const N: usize>(argument: &SMatrix<f64, N, N>, dt_s: f64) -> Result<(), ModelError> {
    let norm_1 = if argument.iter().any(|x| x.is_nan()) {
        f64::NAN
    } else {
        (0..N)
            .map(|j| argument.column(j).iter().map(|x| x.abs()).sum::<f64>())
            .fold(0.0f64, f64::max)
    };
    if !norm_1.is_finite() || norm_1 > MAX_EXPONENTIAL_NORM_1 {
        return Err(ModelError::Exponential {
            dt_s,
            norm_1,
            limit: MAX_EXPONENTIAL_NORM_1,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::Variant;
    use ridecheck_machine::Machine;

    #[test]
    fn extreme_machines_are_refused_and_the_paper_machine_is_not() {
        for variant in Variant::ALL {
            check_matrices(&Matrices::new(&Machine::paper_mmt45(), variant)).unwrap();
            for m in [
                Machine {
                    mass_kg: 1e-300,
                    ..Machine::paper_mmt45()
                },
                Machine {
                    c_n_s_m: 1e300,
                    ..Machine::paper_mmt45()
                },
                Machine {
                    k_n_m: 1e300,
                    ..Machine::paper_mmt45()
                },
            ] {
                let err = check_matrices(&Matrices::new(&m, variant)).unwrap_err();
                assert!(err.to_string().contains("the model's matrices overflow"), "{err}");
            }
        }
    }

    #[test]
    fn the_exponential_argument_is_bounded() {
        let mut a = SMatrix::<f64, 2, 2>::identity();
        check_exponential(&a, 1e-4).unwrap();
        a[(1, 0)] = 2e6;
        assert!(matches!(
            check_exponential(&a, 1e-4),
            Err(ModelError::Exponential { .. })
        ));
        a[(1, 0)] = f64::NAN;
        assert!(matches!(
            check_exponential(&a, 1e-4),
            Err(ModelError::Exponential { .. })
        ));
    }
}
