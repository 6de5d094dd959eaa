//! Modal analysis: the undamped eigenpulsations of eq. (8) and the damped modes of the state matrix.

use ridecheck_machine::Coord;

use crate::bounds::{ModelError, check_matrices};
use crate::plant::{Matrices, Plant, Variant};

mod eigen;
pub(crate) mod pairing;
mod wheels;

pub use eigen::state_matrix;

pub use pairing::{assign_labels, energy_shares, nearest_pulsation};
pub use wheels::{
    HopPattern, ModeLabel, WheeledDampedMode, WheeledMode, WheeledModes, wheeled_damped_modes, wheeled_modes,
    wheeled_undamped_modes,
};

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

impl Mode {
    /// p / (2 pi), Hz.
    pub fn frequency_hz(&self) -> f64 {
        self.p_rad_s / std::f64::consts::TAU
    }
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

impl Modes {
    /// The undamped mode labelled `c`.
    pub fn undamped_of(&self, c: Coord) -> &Mode {
        &self.undamped[c.index()]
    }

    /// The damped mode labelled `c`.
    pub fn damped_of(&self, c: Coord) -> &DampedMode {
        &self.damped[c.index()]
    }
}

impl Modes {
    /// The body modes of a 7-DOF machine in the 3-DOF type: for each body mode of `seven` (heave,
    /// pitch, roll by label), the undamped pulsation, the damped omega_n, omega_d and zeta, and as
    /// `shape` the body part (z, th1, th2) of the 7-DOF shape, renormalised so that
    /// phi_b^T diag(m, J1, J2) phi_b = 1 (the invariant of [`Mode::shape`]; the 7-DOF shape is
    /// normalised over all seven coordinates, its body part to the mode's body share of kinetic
    /// energy, [`crate::modes::WheeledMode::body_share`]) with its labelled component positive. The wheel
    /// parts, the hop modes and the complex damped shapes stay in `seven`.
    pub fn from_wheeled(seven: &WheeledModes) -> Modes {
        let coord = |label: ModeLabel| match label {
            ModeLabel::Body(c) => c,
            ModeLabel::Hop(p) => {
                unreachable!("a body mode is labelled by a body coordinate, found hop {}", p.name())
            }
        };
        let undamped = seven.body.map(|m| {
            let label = coord(m.label);
            let body = [m.shape[0], m.shape[1], m.shape[2]];
            // phi^T M phi = 1 over the seven coordinates, so the body part's kinetic-energy norm
            // is the body share.
            let norm = m.body_share.sqrt();
            let sign = if body[label.index()] < 0.0 { -1.0 } else { 1.0 };
            Mode {
                label,
                p_rad_s: m.p_rad_s,
                shape: body.map(|x| sign * x / norm),
            }
        });
        let damped = seven.damped_body.map(|d| DampedMode {
            label: coord(d.label),
            omega_n_rad_s: d.omega_n_rad_s,
            omega_d_rad_s: d.omega_d_rad_s,
            zeta: d.zeta,
        });
        Modes { undamped, damped }
    }
}

/// The modes of a machine's own model: the paper's 3-DOF model, or the 7-DOF one of a machine with
/// an axle suspension ([`try_machine_modes`]).
#[derive(Debug, Clone, PartialEq)]
pub struct MachineModes {
    /// The three body modes (heave, pitch, roll) in the 3-DOF type: those of the derived matrices
    /// (eq. 2-5, 8), or on a machine with an axle suspension the 7-DOF body modes
    /// ([`Modes::from_wheeled`]).
    pub body: Modes,
    /// Every mode of the 7-DOF model (body and wheel-hop, undamped and damped, with their shapes and
    /// damping ratios); `None` on the paper's machine.
    pub wheeled: Option<WheeledModes>,
}

/// The modes of `machine`'s own model, derived matrices: [`try_modes`] of the 3-DOF matrices for
/// the paper's machine, or [`wheeled_modes`] for a machine with `suspension` (its body modes also
/// in the 3-DOF type). Errors as those functions. The printed variant of eq. (7) stays a 3-DOF
/// matter: `try_modes(&Matrices::new(machine, Variant::PrintedEq7))` on any machine's body.
pub fn try_machine_modes(machine: &ridecheck_machine::Machine) -> Result<MachineModes, ModelError> {
    match Plant::new(machine, Variant::Derived)? {
        Plant::Body(matrices) => Ok(MachineModes {
            body: try_modes(&matrices)?,
            wheeled: None,
        }),
        Plant::Wheeled(matrices) => {
            let modes = wheeled_modes(&matrices)?;
            Ok(MachineModes {
                body: Modes::from_wheeled(&modes),
                wheeled: Some(modes),
            })
        }
    }
}

/// Undamped modes of eq. (8): the generalized symmetric eigenproblem K phi = p^2 M phi
/// (solved over the plant, as for the 7-DOF plant; M = diag(m, J1, J2) of eq. 3). Shapes are mass-normalized
/// (phi^T M phi = 1) with their dominant component positive; each mode is labelled by
/// [`assign_labels`] and the result ordered heave, pitch, roll.
pub fn undamped_modes(matrices: &Matrices) -> [Mode; 3] {
    let md = matrices.mass_diagonal();
    let mut modes = eigen::undamped(matrices).map(|(p, shape, norm2)| (p, shape.map(|x| x / norm2.sqrt())));
    let shares = modes.map(|(_, shape)| energy_shares(md, shape.map(|x| x * x)));
    let labels = assign_labels(&shares);
    for (m, (_, shape)) in modes.iter_mut().enumerate() {
        if shape[labels[m]] < 0.0 {
            *shape = shape.map(|x| -x);
        }
    }
    let mut out = [Mode {
        label: Coord::Heave,
        p_rad_s: 0.0,
        shape: [0.0; 3],
    }; 3];
    for (m, (p, shape)) in modes.into_iter().enumerate() {
        out[labels[m]] = Mode {
            label: Coord::ALL[labels[m]],
            p_rad_s: p,
            shape,
        };
    }
    out
}

/// Damped modes from the eigenvalues lambda of the state matrix ([`state_matrix`], solved as for the 7-DOF plant:
/// conjugate pairs, and pairs of real eigenvalues for an overdamped mode).
///
/// - Labels: the kinetic-energy shares m_i |v_i|^2 of the position part v of each eigenvector (the
///   null vector of A - lambda I), assigned by [`assign_labels`]. Pairing with the undamped modes is
///   by label: the damped mode labelled heave belongs to the undamped heave mode.
/// - C = 0 (all entries exactly zero): the damped modes are the undamped ones exactly, zeta = 0,
///   omega_d = omega_n = p (the eigenvalues are +-i p in exact arithmetic; this avoids reporting
///   rounding as damping).
///
/// # Panics
/// Where [`try_modes`] returns an error (matrices beyond [`check_matrices`], eigenvalues that do not
/// form three modes).
pub fn damped_modes(matrices: &Matrices, undamped: &[Mode; 3]) -> [DampedMode; 3] {
    try_damped_modes(matrices, undamped).unwrap_or_else(|e| panic!("{e}"))
}

/// [`damped_modes`], with an error when the eigenvalues do not form three modes.
fn try_damped_modes(matrices: &Matrices, undamped: &[Mode; 3]) -> Result<[DampedMode; 3], ModelError> {
    if matrices.damping.iter().all(|&x| x == 0.0) {
        return Ok(undamped.map(|m| DampedMode {
            label: m.label,
            omega_n_rad_s: m.p_rad_s,
            omega_d_rad_s: m.p_rad_s,
            zeta: 0.0,
        }));
    }
    let candidates = eigen::damped(&state_matrix::<3, 6>(matrices), &matrices.mass_diagonal())?;
    let labels = assign_labels(&[0, 1, 2].map(|m| candidates[m].shares()));
    let mut out = [DampedMode {
        label: Coord::Heave,
        omega_n_rad_s: 0.0,
        omega_d_rad_s: 0.0,
        zeta: 0.0,
    }; 3];
    for (m, c) in candidates.iter().enumerate() {
        out[labels[m]] = DampedMode {
            label: Coord::ALL[labels[m]],
            omega_n_rad_s: c.omega_n,
            omega_d_rad_s: c.omega_d,
            zeta: c.zeta,
        };
    }
    Ok(out)
}

/// Modal analysis (eq. 8 and the damped state matrix): [`undamped_modes`] and [`damped_modes`].
///
/// # Panics
/// Where [`try_modes`] returns an error.
pub fn modes(matrices: &Matrices) -> Modes {
    try_modes(matrices).unwrap_or_else(|e| panic!("{e}"))
}

/// [`modes`], after checking the matrices ([`check_matrices`]) and with an error when the eigen
/// decompositions do not give three finite modes: never a panic in the solvers.
pub fn try_modes(matrices: &Matrices) -> Result<Modes, ModelError> {
    check_matrices(matrices)?;
    let undamped = undamped_modes(matrices);
    if let Some(m) = undamped
        .iter()
        .find(|m| !m.p_rad_s.is_finite() || m.shape.iter().any(|x| !x.is_finite()))
    {
        return Err(ModelError::Modes {
            reason: format!("the undamped {} mode (eq. 8) is not finite: {m:?}", m.label.name()),
        });
    }
    let damped = try_damped_modes(matrices, &undamped)?;
    if let Some(d) = damped
        .iter()
        .find(|d| !(d.omega_n_rad_s.is_finite() && d.zeta.is_finite()))
    {
        return Err(ModelError::Modes {
            reason: format!("the damped {} mode is not finite: {d:?}", d.label.name()),
        });
    }
    Ok(Modes { undamped, damped })
}

/// One row of the modal table of a machine: the derived mode and the printed eq. (7) one with the
/// same label.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModalRow {
    /// The dominant coordinate.
    pub label: Coord,
    /// Undamped mode of the derived system (eq. 2-5, 8).
    pub undamped: Mode,
    /// Damped mode of the derived system.
    pub damped: DampedMode,
    /// Undamped mode of the system printed in eq. (7).
    pub printed_undamped: Mode,
    /// Damped mode of the system printed in eq. (7).
    pub printed_damped: DampedMode,
}

impl ModalRow {
    /// Printed p over derived p (2 for every mode of a machine with l1 = l2).
    pub fn printed_ratio(&self) -> f64 {
        self.printed_undamped.p_rad_s / self.undamped.p_rad_s
    }
}

/// The modal table of `machine` (data only; formatting belongs to the caller): one row per label,
/// ordered heave, pitch, roll, with the derived and the printed-eq.-7 modes side by side.
pub fn modal_table(machine: &ridecheck_machine::Machine) -> [ModalRow; 3] {
    let derived = modes(&Matrices::new(machine, Variant::Derived));
    let printed = modes(&Matrices::new(machine, Variant::PrintedEq7));
    Coord::ALL.map(|c| ModalRow {
        label: c,
        undamped: *derived.undamped_of(c),
        damped: *derived.damped_of(c),
        printed_undamped: *printed.undamped_of(c),
        printed_damped: *printed.damped_of(c),
    })
}
