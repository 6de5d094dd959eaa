//! The eigen solves behind the modes of either plant, N coordinates and S = 2N states: the
//! undamped modes of K phi = p^2 M phi (eq. 8) and the damped modes of the state matrix
//! [[0, I], [-M^-1 K, -M^-1 C]]. Labelling them is the plant's own ([`super::undamped_modes`]
//! by coordinate, [`super::wheeled_modes`] body or wheel hop).

use nalgebra::{Complex, Const, DimMin, DimSub, SMatrix, SVector, SymmetricEigen, U1};

use super::pairing::pair_by_shares;
use crate::bounds::ModelError;
use crate::plant::LinearPlant;

/// The undamped modes of eq. (8): K phi = p^2 M phi solved as the symmetric eigenproblem of
/// M^-1/2 K M^-1/2 (symmetrized against rounding, so that the solver sees exactly a symmetric
/// matrix), phi = M^-1/2 y. Per eigenvalue, in the solver's order: (p, phi not yet normalized,
/// phi^T M phi). `M1` is N - 1 (inferred).
pub(crate) fn undamped<const N: usize, const M1: usize>(plant: &impl LinearPlant<N>) -> [(f64, [f64; N], f64); N]
where
    Const<N>: DimSub<U1, Output = Const<M1>>,
{
    let md = plant.mass_diagonal();
    let s = md.map(|m| 1.0 / m.sqrt());
    let s_mat = SMatrix::<f64, N, N>::from_diagonal(&SVector::from(s));
    let a = s_mat * plant.stiffness() * s_mat;
    let a = (a + a.transpose()) * 0.5;
    let eig = SymmetricEigen::new(a);
    std::array::from_fn(|j| {
        let y = eig.eigenvectors.column(j);
        let shape: [f64; N] = std::array::from_fn(|i| s[i] * y[i]);
        let norm2: f64 = (0..N).map(|i| md[i] * shape[i] * shape[i]).sum();
        (eig.eigenvalues[j].max(0.0).sqrt(), shape, norm2)
    })
}

/// The index of the coordinate with the largest kinetic energy `energy(i)` = m_i |v_i|^2.
pub(crate) fn dominant<const N: usize>(energy: impl Fn(usize) -> f64) -> usize {
    (0..N)
        .max_by(|&a, &b| energy(a).total_cmp(&energy(b)))
        .expect("at least one coordinate")
}

/// The 2N x 2N state matrix of x = (q, q'): [[0, I], [-M^-1 K, -M^-1 C]], with the plant's own
/// M^-1 K and M^-1 C ([`LinearPlant::rates`]).
pub fn state_matrix<const N: usize, const S: usize>(plant: &impl LinearPlant<N>) -> SMatrix<f64, S, S> {
    assert_eq!(S, 2 * N, "the state is (q, q')");
    let (minv_k, minv_c) = plant.rates();
    let mut a = SMatrix::<f64, S, S>::zeros();
    for i in 0..N {
        a[(i, N + i)] = 1.0;
        for j in 0..N {
            a[(N + i, j)] = -minv_k[(i, j)];
            a[(N + i, N + j)] = -minv_c[(i, j)];
        }
    }
    a
}

/// A damped mode before labelling: omega_n, omega_d (0 when overdamped), zeta, the position part of
/// its eigenvector (unit kinetic-energy norm, dominant component real and positive) and its kinetic
/// energies per coordinate.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Candidate<const N: usize> {
    pub omega_n: f64,
    pub omega_d: f64,
    pub zeta: f64,
    pub shape: [Complex<f64>; N],
    pub energies: [f64; N],
}

impl<const N: usize> Candidate<N> {
    /// The kinetic-energy shares m_i |v_i|^2 / sum_j m_j |v_j|^2.
    pub fn shares(&self) -> [f64; N] {
        let total: f64 = self.energies.iter().sum();
        self.energies.map(|x| x / total)
    }

    /// The share of the first `body` coordinates.
    pub fn share_of_first(&self, body: usize) -> f64 {
        self.energies[..body].iter().sum::<f64>() / self.energies.iter().sum::<f64>()
    }
}

/// The null vector of a - lambda I: the right singular vector of the smallest singular value (the
/// complex SVD; A = U S V^H, so the conjugate of row imin of V^H).
fn eigenvector<const S: usize, const M1: usize>(a: &SMatrix<f64, S, S>, lambda: Complex<f64>) -> [Complex<f64>; S]
where
    Const<S>: DimSub<U1, Output = Const<M1>> + DimMin<Const<S>, Output = Const<S>>,
{
    let shifted = a.map(|x| Complex::new(x, 0.0)) - SMatrix::<Complex<f64>, S, S>::identity() * lambda;
    let svd = shifted.svd(false, true);
    let v_t = svd.v_t.expect("v_t was requested");
    let (imin, _) = svd
        .singular_values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .expect("at least one singular value");
    std::array::from_fn(|i| v_t[(imin, i)].conj())
}

/// The position part of the eigenvector of `lambda`, scaled to unit kinetic-energy norm with its
/// dominant component real and positive, and its kinetic energies per coordinate.
fn position_shape<const N: usize, const S: usize, const M1: usize>(
    a: &SMatrix<f64, S, S>,
    md: &[f64; N],
    lambda: Complex<f64>,
) -> ([Complex<f64>; N], [f64; N])
where
    Const<S>: DimSub<U1, Output = Const<M1>> + DimMin<Const<S>, Output = Const<S>>,
{
    let v = eigenvector(a, lambda);
    let shape: [Complex<f64>; N] = std::array::from_fn(|i| v[i]);
    let norm2: f64 = (0..N).map(|i| md[i] * shape[i].norm_sqr()).sum();
    let d = dominant::<N>(|i| md[i] * shape[i].norm_sqr());
    let phase = shape[d].conj() / shape[d].norm() / norm2.sqrt();
    let shape = shape.map(|x| x * phase);
    (shape, std::array::from_fn(|i| md[i] * shape[i].norm_sqr()))
}

/// The N damped modes from the eigenvalues lambda of the state matrix `a` (`md` the diagonal of M):
/// - an oscillating mode is a conjugate pair: omega_n = |lambda|, omega_d = Im(lambda),
///   zeta = -Re(lambda) / |lambda|, its shape the position part of the eigenvector;
/// - an overdamped mode is a pair of real eigenvalues l_a, l_b (the roots of
///   s^2 + 2 zeta omega_n s + omega_n^2): omega_n = sqrt(l_a l_b), zeta = -(l_a + l_b) / (2 omega_n),
///   omega_d = 0, the real eigenvalues paired by the largest summed dot products of their
///   kinetic-energy shares; its shape is that of the slower eigenvalue (the one that lasts), its
///   energies the pair's mean.
///
/// [`ModelError::Modes`] when the eigenvalues are not finite or do not form N modes. `M1` is
/// S - 1 (inferred).
pub(crate) fn damped<const N: usize, const S: usize, const M1: usize>(
    a: &SMatrix<f64, S, S>,
    md: &[f64; N],
) -> Result<Vec<Candidate<N>>, ModelError>
where
    Const<S>: DimSub<U1, Output = Const<M1>> + DimMin<Const<S>, Output = Const<S>>,
{
    let eigenvalues = a.complex_eigenvalues();
    let mut candidates: Vec<Candidate<N>> = Vec::with_capacity(N);
    let mut reals: Vec<(f64, [Complex<f64>; N], [f64; N])> = Vec::new();
    // The real Schur form gives real eigenvalues with Im exactly 0 and complex ones as conjugates.
    for &lambda in eigenvalues.iter() {
        if lambda.im > 0.0 {
            let (shape, energies) = position_shape(a, md, lambda);
            let omega_n = lambda.norm();
            candidates.push(Candidate {
                omega_n,
                omega_d: lambda.im,
                zeta: -lambda.re / omega_n,
                shape,
                energies,
            });
        } else if lambda.im == 0.0 {
            let (shape, energies) = position_shape(a, md, lambda);
            reals.push((lambda.re, shape, energies));
        }
    }
    if eigenvalues.iter().any(|l| !(l.re.is_finite() && l.im.is_finite()))
        || !(reals.len().is_multiple_of(2) && candidates.len() + reals.len() / 2 == N)
    {
        return Err(ModelError::Modes {
            reason: format!("the {S}x{S} state matrix's eigenvalues do not form {N} modes: {eigenvalues:?}"),
        });
    }
    let shares: Vec<[f64; N]> = reals
        .iter()
        .map(|(_, _, e)| {
            let total: f64 = e.iter().sum();
            e.map(|x| x / total)
        })
        .collect();
    for (i, j) in pair_by_shares(&shares) {
        let (la, sa, ea) = reals[i];
        let (lb, sb, eb) = reals[j];
        let omega_n = (la * lb).sqrt();
        candidates.push(Candidate {
            omega_n,
            omega_d: 0.0,
            zeta: -(la + lb) / (2.0 * omega_n),
            shape: if la.abs() <= lb.abs() { sa } else { sb },
            energies: std::array::from_fn(|k| 0.5 * (ea[k] + eb[k])),
        });
    }
    Ok(candidates)
}
