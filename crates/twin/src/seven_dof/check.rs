//! Refuses a 7-DOF run before any world is built: the checks of the 3-DOF twin ([`check_run`]),
//! a machine without a suspension and a step too large for the wheel-hop modes (part of
//! [`check_run`] for any machine with a suspension).

use ridecheck_machine::{InitialState, Machine, Suspension, Terrain, Wheel};

use super::SevenDofInitial;
use crate::config::TwinConfig;
use crate::error::{TwinError, invalid};
use crate::inputs::check_run;
use crate::stability::MAX_P_H;

/// An upper bound of the largest undamped eigenpulsation of the 7-DOF machine about rest, rad/s:
/// Gershgorin's circle theorem on M^-1/2 K M^-1/2 (the largest eigenvalue of a symmetric matrix is
/// at most the largest absolute row sum), with K the linear stiffness of the suspension and the
/// tires (B^T Ks B, -B^T Ks, Ks + k I in blocks; `docs/seven-dof.md`).
pub fn seven_dof_p_max_bound_rad_s(machine: &Machine, suspension: &Suspension) -> f64 {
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

/// Checks every input of a 7-DOF run ([`check_run`], which holds the checks of the suspension,
/// [`check_suspension`]); returns the suspension.
pub(crate) fn check_seven_dof_run(
    machine: &Machine,
    terrain: &Terrain,
    initial: &SevenDofInitial,
    duration_s: f64,
    config: &TwinConfig,
) -> Result<Suspension, TwinError> {
    let Some(suspension) = machine.suspension else {
        return Err(invalid(
            "suspension",
            "the 7-DOF twin needs a machine with a [suspension] table",
        ));
    };
    let body = InitialState {
        q: [initial.q[0], initial.q[1], initial.q[2]],
        qd: [initial.qd[0], initial.qd[1], initial.qd[2]],
        ..InitialState::REST
    };
    check_run(machine, terrain, &body, duration_s, config)?;
    if initial.q.iter().chain(initial.qd.iter()).any(|x| !x.is_finite()) {
        return Err(invalid(
            "initial",
            format!("q and q' must be finite, found {initial:?}"),
        ));
    }
    Ok(suspension)
}

/// The check of a machine with an axle suspension that [`check_run`] makes in place of the 3-DOF
/// step limit: a substep too large for the stiffest mode of the 7-DOF machine (the wheel hop:
/// [`seven_dof_p_max_bound_rad_s`] h > [`MAX_P_H`], [`TwinError::StepTooLarge`]).
pub(crate) fn check_suspension(
    machine: &Machine,
    suspension: &Suspension,
    config: &TwinConfig,
) -> Result<(), TwinError> {
    let p_max = seven_dof_p_max_bound_rad_s(machine, suspension);
    let p_h = p_max * config.substep_s();
    if !p_h.is_finite() || p_h > MAX_P_H {
        return Err(TwinError::StepTooLarge {
            dt_s: config.dt_s,
            mode: "the wheel hop (the 7-DOF machine's stiffest mode, bounded by Gershgorin's theorem)",
            substeps: config.substeps,
            p_max_rad_s: p_max,
            p_h,
            limit: MAX_P_H,
        });
    }
    Ok(())
}
