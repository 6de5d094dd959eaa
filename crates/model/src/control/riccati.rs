//! The continuous-time algebraic Riccati equation of a linear quadratic regulator,
//!
//! ```text
//! A^T P + P A - P B R^-1 B^T P + Q = 0,     u = -K x,  K = R^-1 B^T P,
//! ```
//!
//! its stabilising solution (A - B K Hurwitz), for controllers designed on the linear model.
//!
//! Method: the matrix sign function of the Hamiltonian `H = [A, -G; -Q, -A^T]`, `G = B R^-1 B^T`,
//! by Newton's iteration `Z <- (Z / c + c Z^-1) / 2` with Byers' determinant scaling
//! `c = |det Z|^(1/2n)` (R. Byers, "Solving the algebraic Riccati equation with the matrix sign
//! function", Linear Algebra Appl. 85 (1987) 267-279; the method of Drake's
//! `ContinuousAlgebraicRiccatiEquation`). The stable invariant subspace of H is the kernel of
//! `sign(H) + I`, spanned by `[I; P]`, so P is the least-squares solution of
//! `[W12; W22 + I] P = -[W11 + I; W21]` (W = sign(H)). The iteration converges when H has no
//! eigenvalue on the imaginary axis, which holds when (A, B) is stabilisable and (A, Q) detectable
//! (Kailath, *Linear Systems*, 1980, pp. 526-527); otherwise it stalls or meets a singular Z and the
//! equation is refused as having no stabilising solution.
//!
//! The solution is checked, not trusted: its relative residual ([`MAX_RELATIVE_RESIDUAL`]) and the
//! closed-loop poles (every real part below zero) are part of the result, and a solution that fails
//! either is refused.

use nalgebra::{Complex, DMatrix};

/// Largest relative residual `|A^T P + P A - P G P + Q| / (|Q| + 2 |A| |P| + |G| |P|^2)` (Frobenius
/// norms) of an accepted solution: a thousand times the rounding of the terms' sum in f64 for the
/// sizes the harness designs (up to some 30 states), so that only a wrong solution is refused.
pub const MAX_RELATIVE_RESIDUAL: f64 = 1e-9;

/// Relative change of the sign iterate below which it has converged (quadratic convergence: the next
/// step is at the rounding level).
pub const SIGN_TOLERANCE: f64 = 1e-12;

/// Most Newton steps of the sign function: with determinant scaling a well-posed Hamiltonian
/// converges in 10 to 20; more means eigenvalues on or next to the imaginary axis.
pub const MAX_SIGN_ITERATIONS: usize = 100;

/// Smallest eigenvalue of R relative to its largest: below it R is not positive definite in f64.
pub const MIN_R_CONDITION: f64 = 1e-14;

/// The stabilising solution of the Riccati equation and what it gives.
#[derive(Debug, Clone)]
pub struct Care {
    /// P, symmetric positive semidefinite.
    pub p: DMatrix<f64>,
    /// The optimal gain K = R^-1 B^T P (u = -K x), one row per input.
    pub gain: DMatrix<f64>,
    /// Relative residual of P (see [`MAX_RELATIVE_RESIDUAL`]).
    pub relative_residual: f64,
    /// Eigenvalues of A - B K, in the order nalgebra's Schur form gives them.
    pub closed_loop_poles: Vec<Complex<f64>>,
    /// Newton steps the sign function took.
    pub iterations: usize,
}

/// Why a Riccati equation is refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RiccatiError {
    /// Matrices whose sizes do not fit together.
    #[error("{what}: {found}, expected {expected}")]
    Shape {
        /// Which matrix.
        what: &'static str,
        /// Its rows x columns.
        found: String,
        /// What A and B call for.
        expected: String,
    },
    /// A weight that is not symmetric positive (semi)definite, or not finite.
    #[error("{what}: {reason}")]
    Weight {
        /// `q` (state weights) or `r` (input weights).
        what: &'static str,
        /// Why.
        reason: String,
    },
    /// No stabilising solution exists (or none the sign function can reach).
    #[error("no stabilising solution: {reason}")]
    NoStabilisingSolution {
        /// Why, in words a designer can act on.
        reason: String,
    },
}

/// Solves `A^T P + P A - P B R^-1 B^T P + Q = 0` for its stabilising solution (module docs).
pub fn solve_care(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<Care, RiccatiError> {
    let n = a.nrows();
    let m = b.ncols();
    let shape = |what, x: &DMatrix<f64>, rows: usize, cols: usize| {
        if x.nrows() == rows && x.ncols() == cols {
            Ok(())
        } else {
            Err(RiccatiError::Shape {
                what,
                found: format!("{} x {}", x.nrows(), x.ncols()),
                expected: format!("{rows} x {cols}"),
            })
        }
    };
    shape("a", a, n, n)?;
    shape("b", b, n, m)?;
    shape("q", q, n, n)?;
    shape("r", r, m, m)?;
    if n == 0 || m == 0 {
        return Err(RiccatiError::Shape {
            what: "a, b",
            found: format!("{n} states, {m} inputs"),
            expected: "at least one state and one input".into(),
        });
    }
    for (what, x) in [("a", a), ("b", b), ("q", q), ("r", r)] {
        if x.iter().any(|v| !v.is_finite()) {
            return Err(RiccatiError::Weight {
                what,
                reason: "holds a value that is not a finite number".into(),
            });
        }
    }
    let symmetric = |what, x: &DMatrix<f64>| {
        let asym = (x - x.transpose()).norm();
        if asym > 1e-12 * x.norm().max(f64::MIN_POSITIVE) {
            Err(RiccatiError::Weight {
                what,
                reason: format!("not symmetric (|X - X^T| = {asym:e})"),
            })
        } else {
            Ok(())
        }
    };
    symmetric("q", q)?;
    symmetric("r", r)?;
    let q_eig = q.clone().symmetric_eigen().eigenvalues;
    let q_scale = q_eig.amax().max(f64::MIN_POSITIVE);
    if let Some(&low) = q_eig.iter().find(|&&e| e < -1e-12 * q_scale) {
        return Err(RiccatiError::Weight {
            what: "q",
            reason: format!("not positive semidefinite (eigenvalue {low:e}): a negative weight"),
        });
    }
    let r_eig = r.clone().symmetric_eigen().eigenvalues;
    if r_eig.min() <= MIN_R_CONDITION * r_eig.amax() || r_eig.min() <= 0.0 {
        return Err(RiccatiError::Weight {
            what: "r",
            reason: format!(
                "not positive definite (eigenvalues {:e} to {:e}): every input needs a positive weight",
                r_eig.min(),
                r_eig.max()
            ),
        });
    }
    let r_inv = r.clone().cholesky().expect("R is positive definite").inverse();
    let g = b * &r_inv * b.transpose();

    // H = [A, -G; -Q, -A^T].
    let mut h = DMatrix::<f64>::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(a);
    h.view_mut((0, n), (n, n)).copy_from(&(-&g));
    h.view_mut((n, 0), (n, n)).copy_from(&(-q));
    h.view_mut((n, n), (n, n)).copy_from(&(-a.transpose()));

    let no_solution = |why: String| RiccatiError::NoStabilisingSolution {
        reason: format!(
            "{why}: the Hamiltonian has eigenvalues on or next to the imaginary axis, as when a mode \
             the inputs cannot move (not stabilisable) or the weights do not see (not detectable) is \
             undamped or unstable"
        ),
    };
    let mut z = h;
    let mut iterations = 0;
    loop {
        if iterations == MAX_SIGN_ITERATIONS {
            return Err(no_solution(format!(
                "the sign function did not converge in {MAX_SIGN_ITERATIONS} steps"
            )));
        }
        iterations += 1;
        let lu = z.clone().lu();
        let log_det: f64 = lu.u().diagonal().iter().map(|d| d.abs().ln()).sum();
        let inverse = lu.try_inverse().filter(|_| log_det.is_finite());
        let Some(z_inv) = inverse else {
            return Err(no_solution(format!("a singular iterate at step {iterations}")));
        };
        let c = (log_det / (2 * n) as f64).exp();
        let next = (&z / c + z_inv * c) * 0.5;
        let change = (&next - &z).norm() / next.norm();
        z = next;
        if !change.is_finite() {
            return Err(no_solution(format!("the iterate overflowed at step {iterations}")));
        }
        if change < SIGN_TOLERANCE {
            break;
        }
    }

    // [W12; W22 + I] P = -[W11 + I; W21].
    let identity = DMatrix::<f64>::identity(n, n);
    let mut lhs = DMatrix::<f64>::zeros(2 * n, n);
    lhs.view_mut((0, 0), (n, n)).copy_from(&z.view((0, n), (n, n)));
    lhs.view_mut((n, 0), (n, n))
        .copy_from(&(z.view((n, n), (n, n)) + &identity));
    let mut rhs = DMatrix::<f64>::zeros(2 * n, n);
    rhs.view_mut((0, 0), (n, n))
        .copy_from(&(-(z.view((0, 0), (n, n)) + &identity)));
    rhs.view_mut((n, 0), (n, n)).copy_from(&(-z.view((n, 0), (n, n))));
    let p = lhs
        .svd(true, true)
        .solve(&rhs, 1e-13)
        .map_err(|e| no_solution(format!("the stable subspace is not a graph [I; P] ({e})")))?;
    let p = (&p + p.transpose()) * 0.5;

    let residual = a.transpose() * &p + &p * a - &p * &g * &p + q;
    let scale = q.norm() + 2.0 * a.norm() * p.norm() + g.norm() * p.norm() * p.norm();
    let relative_residual = residual.norm() / scale.max(f64::MIN_POSITIVE);
    let gain = &r_inv * b.transpose() * &p;
    let closed = a - b * &gain;
    let closed_loop_poles: Vec<Complex<f64>> = closed.complex_eigenvalues().iter().copied().collect();
    if relative_residual.is_nan() || relative_residual > MAX_RELATIVE_RESIDUAL {
        return Err(no_solution(format!(
            "the solution's relative residual is {relative_residual:e} (> {MAX_RELATIVE_RESIDUAL:e})"
        )));
    }
    if let Some(pole) = closed_loop_poles.iter().find(|s| s.re.is_nan() || s.re >= 0.0) {
        return Err(no_solution(format!(
            "the closed loop keeps the pole {:e} {:+e} i",
            pole.re, pole.im
        )));
    }
    Ok(Care {
        p,
        gain,
        relative_residual,
        closed_loop_poles,
        iterations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(rows: usize, cols: usize, v: &[f64]) -> DMatrix<f64> {
        DMatrix::from_row_slice(rows, cols, v)
    }

    #[test]
    fn scalar_unstable_plant_has_the_closed_form_solution() {
        // a = 1, b = q = r = 1: -p^2 + 2p + 1 = 0, stabilising root p = 1 + sqrt 2, pole -sqrt 2.
        let care = solve_care(&m(1, 1, &[1.0]), &m(1, 1, &[1.0]), &m(1, 1, &[1.0]), &m(1, 1, &[1.0])).unwrap();
        assert!((care.p[(0, 0)] - (1.0 + 2f64.sqrt())).abs() < 1e-12, "{}", care.p);
        assert!((care.closed_loop_poles[0].re + 2f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn double_integrator_has_the_textbook_gain() {
        // x'' = u, Q = I, R = 1: P = [sqrt 3, 1; 1, sqrt 3], K = [1, sqrt 3].
        let a = m(2, 2, &[0.0, 1.0, 0.0, 0.0]);
        let b = m(2, 1, &[0.0, 1.0]);
        let care = solve_care(&a, &b, &DMatrix::identity(2, 2), &m(1, 1, &[1.0])).unwrap();
        let s3 = 3f64.sqrt();
        assert!((&care.p - m(2, 2, &[s3, 1.0, 1.0, s3])).norm() < 1e-11, "{}", care.p);
        assert!((&care.gain - m(1, 2, &[1.0, s3])).norm() < 1e-11, "{}", care.gain);
        assert!(care.relative_residual < 1e-14, "{}", care.relative_residual);
        assert!(care.closed_loop_poles.iter().all(|s| s.re < 0.0));
    }

    #[test]
    fn an_undamped_mode_the_input_cannot_reach_has_no_stabilising_solution() {
        // Two oscillators, the input acting on the first only; the second is undamped and seen by Q.
        let a = m(
            4,
            4,
            &[
                0.0, 1.0, 0.0, 0.0, //
                -1.0, 0.0, 0.0, 0.0, //
                0.0, 0.0, 0.0, 1.0, //
                0.0, 0.0, -4.0, 0.0,
            ],
        );
        let b = m(4, 1, &[0.0, 1.0, 0.0, 0.0]);
        let e = solve_care(&a, &b, &DMatrix::identity(4, 4), &m(1, 1, &[1.0])).unwrap_err();
        assert!(matches!(e, RiccatiError::NoStabilisingSolution { .. }), "{e}");
        assert!(e.to_string().contains("imaginary axis"), "{e}");
    }

    #[test]
    fn bad_weights_and_shapes_are_refused_naming_the_matrix() {
        let a = m(2, 2, &[0.0, 1.0, -1.0, -0.1]);
        let b = m(2, 1, &[0.0, 1.0]);
        let q = DMatrix::identity(2, 2);
        let key = |e: RiccatiError| match e {
            RiccatiError::Weight { what, .. } | RiccatiError::Shape { what, .. } => what,
            other => panic!("{other}"),
        };
        assert_eq!(key(solve_care(&a, &b, &q, &m(1, 1, &[-1.0])).unwrap_err()), "r");
        assert_eq!(key(solve_care(&a, &b, &q, &m(1, 1, &[0.0])).unwrap_err()), "r");
        assert_eq!(
            key(solve_care(&a, &b, &m(2, 2, &[1.0, 0.0, 0.0, -1.0]), &m(1, 1, &[1.0])).unwrap_err()),
            "q"
        );
        assert_eq!(
            key(solve_care(&a, &b, &m(2, 2, &[1.0, 0.5, 0.0, 1.0]), &m(1, 1, &[1.0])).unwrap_err()),
            "q"
        );
        assert_eq!(
            key(solve_care(&a, &m(3, 1, &[0.0; 3]), &q, &m(1, 1, &[1.0])).unwrap_err()),
            "b"
        );
        assert_eq!(
            key(solve_care(&a, &b, &m(2, 2, &[f64::NAN, 0.0, 0.0, 1.0]), &m(1, 1, &[1.0])).unwrap_err()),
            "q"
        );
    }
}
