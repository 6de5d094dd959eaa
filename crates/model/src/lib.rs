//! `ridecheck_model`: the analytic 3-DOF model of the paper (eq. 2-8), derived correctly and solved
//! exactly. Never depends on the twin: it is the independent reference.
//!
//! API (stub, to be implemented; signatures are the contract other crates code against):
//! - [`Matrices::new`] with [`Variant::Derived`] (from eq. 2-5) or [`Variant::PrintedEq7`].
//! - [`modes`]: undamped (eq. 8) and damped modes.
//! - [`response`]: exact discretized response (free or forced) as a [`Trace`].

#![deny(missing_docs)]

use nalgebra::{Matrix3, SMatrix};
use ridecheck_machine::{Coord, InitialState, Machine, Terrain, Trace};

/// Which matrices to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variant {
    /// M, C, K and the road forcing derived from eq. (2)-(5) by Lagrange's equations.
    Derived,
    /// The matrices and forcing exactly as printed in eq. (6)-(7) (known to be wrong).
    PrintedEq7,
}

/// The linear system M q'' + C q' + K q = Kr z_r + Cr z_r'.
#[derive(Debug, Clone, PartialEq)]
pub struct Matrices {
    /// Which variant these are.
    pub variant: Variant,
    /// M = diag(m, J1, J2).
    pub mass: Matrix3<f64>,
    /// C.
    pub damping: Matrix3<f64>,
    /// K.
    pub stiffness: Matrix3<f64>,
    /// B, the 4x3 wheel matrix of eq. (2): delta = B q - z_r.
    pub wheel: SMatrix<f64, 4, 3>,
    /// Kr: road displacement forcing (3x4).
    pub road_stiffness: SMatrix<f64, 3, 4>,
    /// Cr: road rate forcing (3x4).
    pub road_damping: SMatrix<f64, 3, 4>,
}

impl Matrices {
    /// Builds the matrices of `variant` for `machine`.
    pub fn new(machine: &Machine, variant: Variant) -> Matrices {
        let _ = (machine, variant);
        todo!()
    }
}

/// An undamped mode (eq. 8).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// The dominant coordinate of the mode shape.
    pub label: Coord,
    /// Undamped eigenpulsation p, rad/s.
    pub p_rad_s: f64,
    /// Mass-normalized mode shape (phi^T M phi = 1).
    pub shape: [f64; 3],
}

/// A damped mode from the 6x6 state matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampedMode {
    /// The dominant coordinate.
    pub label: Coord,
    /// |lambda|, rad/s.
    pub omega_n_rad_s: f64,
    /// Im(lambda), rad/s.
    pub omega_d_rad_s: f64,
    /// Damping ratio -Re(lambda) / |lambda|.
    pub zeta: f64,
}

/// Modal analysis of one set of matrices.
#[derive(Debug, Clone, PartialEq)]
pub struct Modes {
    /// Undamped modes, ordered heave, pitch, roll by label.
    pub undamped: [Mode; 3],
    /// Damped modes in the same order.
    pub damped: [DampedMode; 3],
}

/// Modal analysis (eq. 8 and the damped state matrix).
pub fn modes(matrices: &Matrices) -> Modes {
    let _ = matrices;
    todo!()
}

/// Exact response of `variant` for `machine` on `terrain` from `initial`, sampled every
/// `output_dt_s` for `duration_s` (matrix exponential, first-order hold on the road inputs).
pub fn response(
    machine: &Machine,
    variant: Variant,
    terrain: &Terrain,
    initial: InitialState,
    duration_s: f64,
    output_dt_s: f64,
) -> Trace {
    let _ = (machine, variant, terrain, initial, duration_s, output_dt_s);
    todo!()
}
