//! The time step limit: the explicit spring of the compensated motor is stable for p h < 2
//! ([`STABLE_P_H`]), p the pulsation of a mode; [`p_max_rad_s`] is the largest eigenpulsation of the
//! twin's own linear stiffness about rest, and a run with p_max h > [`MAX_P_H`] is refused
//! (`docs/twin-numerics.md`, *Time step limit*). With an axle suspension the stiffest mode is the
//! wheel hop, bounded by [`p_max_bound_rad_s`] ([`check_step`] takes the one that applies).

use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use ridecheck_machine::{Machine, Suspension, Wheel};

use crate::config::TwinConfig;
use crate::error::TwinError;

/// Stability limit of p h for the explicit spring of the compensated motor: symplectic Euler on
/// x'' = -p^2 x is stable for p h < 2 (its amplification matrix has |eigenvalues| = 1 below it).
pub const STABLE_P_H: f64 = 2.0;

/// Largest p_max h a run may use: a safety factor of 4 under [`STABLE_P_H`]. The scalar bound
/// ignores the Gauss-Seidel sweep over the four joint rows, the negative motor damping c - k h and
/// the kick-drift corrections (whose estimates span a whole step, p dt = substeps x p h), so the
/// margin is wide. Measured once on the free vibration of Fig. 2 (c = 0, 4 substeps, limit lifted):
/// stable up to p h = 2 (blow-up at 2.05; pitch peak 4.6 times too large at 1.9), pitch peak 25 %
/// high at p h = 1, 19 % at 0.5, 5 % at 0.25; the default step has p h = 0.005. Runs near the
/// limit are stable but coarse; the accuracy of a step is shown by `examples/convergence.rs`.
pub const MAX_P_H: f64 = 0.5;

/// The twin's linear stiffness about rest, K = k sum_i b_i^T b_i with b_i the row of eq. (2)
/// (`Machine::corner_row`): the four vertical springs at the corners, for small motion.
pub fn stiffness_matrix(machine: &Machine) -> Matrix3<f64> {
    let mut k = Matrix3::zeros();
    for w in Wheel::ALL {
        let b = Vector3::from(machine.corner_row(w));
        k += machine.k_n_m * b * b.transpose();
    }
    k
}

/// Largest undamped eigenpulsation of the twin about rest, rad/s: sqrt of the largest eigenvalue of
/// M^-1/2 K M^-1/2, M = diag(m, J1, J2), K from [`stiffness_matrix`].
pub fn p_max_rad_s(machine: &Machine) -> f64 {
    let inv_sqrt = Vector3::new(machine.mass_kg, machine.j1_pitch_kg_m2, machine.j2_roll_kg_m2).map(|x| 1.0 / x.sqrt());
    let s = Matrix3::from_diagonal(&inv_sqrt);
    let a = s * stiffness_matrix(machine) * s;
    let eig = SymmetricEigen::new(a);
    eig.eigenvalues.max().max(0.0).sqrt()
}

/// An upper bound of the largest undamped eigenpulsation of the machine with an axle suspension
/// about rest, rad/s: Gershgorin's circle theorem on M^-1/2 K M^-1/2 (the largest eigenvalue of a
/// symmetric matrix is at most the largest absolute row sum), with K the linear stiffness of the
/// suspension and the tires (B^T Ks B, -B^T Ks, Ks + k I in blocks; `docs/seven-dof.md`).
pub fn p_max_bound_rad_s(machine: &Machine, suspension: &Suspension) -> f64 {
    let md = [machine.mass_kg, machine.j1_pitch_kg_m2, machine.j2_roll_kg_m2];
    let mut row_sum = [0.0f64; 7];
    for w in Wheel::ALL {
        let i = w.index();
        let a = suspension.of(w);
        let b = machine.corner_row(w);
        let m_u = a.m_u_kg;
        // Body block k_s b b^T, body-wheel block -k_s b.
        for r in 0..3 {
            for c in 0..3 {
                row_sum[r] += (a.k_s_n_m * b[r] * b[c]).abs() / (md[r] * md[c]).sqrt();
            }
            let coupling = (a.k_s_n_m * b[r]).abs() / (md[r] * m_u).sqrt();
            row_sum[r] += coupling;
            row_sum[3 + i] += coupling;
        }
        row_sum[3 + i] += (a.k_s_n_m + machine.k_n_m) / m_u;
    }
    row_sum
        .iter()
        .fold(0.0f64, |a, &x| if x.is_finite() { a.max(x) } else { f64::INFINITY })
        .sqrt()
}

/// Refuses a substep too large for the stiffest mode ([`TwinError::StepTooLarge`], p_max h >
/// [`MAX_P_H`]): of the body on its tires ([`p_max_rad_s`]), or with an axle suspension the wheel
/// hop ([`p_max_bound_rad_s`]).
pub(crate) fn check_step(machine: &Machine, config: &TwinConfig) -> Result<(), TwinError> {
    let (p_max, mode) = match &machine.suspension {
        Some(suspension) => (
            p_max_bound_rad_s(machine, suspension),
            "the wheel hop (the 7-DOF machine's stiffest mode, bounded by Gershgorin's theorem)",
        ),
        None => (p_max_rad_s(machine), "the stiffest mode of the body on its tires"),
    };
    let p_h = p_max * config.substep_s();
    if !p_h.is_finite() || p_h > MAX_P_H {
        return Err(TwinError::StepTooLarge {
            dt_s: config.dt_s,
            mode,
            substeps: config.substeps,
            p_max_rad_s: p_max,
            p_h,
            limit: MAX_P_H,
        });
    }
    Ok(())
}
