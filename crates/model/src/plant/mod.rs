//! The one linear plant of a machine file: M q'' + C q' + K q = Kr z_r + Cr z_r' + F u, with its
//! output rows (tire deflections and forces, suspension travel, the seat's accelerations).
//!
//! - Without `[suspension]` (the paper's machine, N = 3): q = (z, th1, th2), the tires between the
//!   body corners and the road ([`Matrices`], eq. 2-7, in the derived and the printed variant).
//! - With `[suspension]` (N = 7): q = (z, th1, th2, z_fd, z_fs, z_sd, z_ss), the same body on four
//!   wheel coordinates, each on its axle's spring and damper, the tire between wheel and road
//!   ([`WheeledMatrices`], `docs/seven-dof.md`).
//!
//! The 3-DOF plant is the plant without wheel coordinates, built from eq. (2)-(5) directly; that the
//! 7-DOF plant tends to it as k_s -> infinity and m_u -> 0 is a check ([`rigid_limit`]), not how it
//! is built. [`Plant::new`] reads which one a machine file describes, once for every analysis
//! (response, modes, frequency response, spectra, closed loop).

mod body;
mod wheels;

pub use body::{Departure, Matrices, SAME_ENTRY_REL_TOL, SystemMatrix, Variant, printed_eq7_departures, wheel_matrix};
pub use wheels::{Matrix7, Matrix7x4, Vector7, WHEEL_OFFSET, WHEELED_DOF, WheeledMatrices, rigid_limit};

use ridecheck_machine::Machine;

use crate::error::ModelError;

/// The linear plant of one machine file, of N = 3 or N = 7 coordinates.
#[derive(Debug, Clone, PartialEq)]
// Built once per analysis and read in place: boxing the larger variant would buy nothing.
#[allow(clippy::large_enum_variant)]
pub enum Plant {
    /// The paper's machine: the body on four tires, no wheel coordinates (eq. 2-7).
    Body(Matrices),
    /// A machine with `[suspension]`: the body on four wheels on their axles' suspension.
    Wheeled(WheeledMatrices),
}

impl Plant {
    /// The plant of `machine` in `variant`: [`Plant::Body`] without `suspension`, [`Plant::Wheeled`]
    /// with one. The paper prints only its 3-DOF system, so a machine with an axle suspension has
    /// only the derived variant ([`ModelError::PrintedWheeled`] for [`Variant::PrintedEq7`]: reading
    /// the printed coefficients into the tire rows of the 7-DOF plant would be a model the paper
    /// never wrote).
    pub fn new(machine: &Machine, variant: Variant) -> Result<Plant, ModelError> {
        match &machine.suspension {
            None => Ok(Plant::Body(Matrices::new(machine, variant))),
            Some(suspension) if variant == Variant::Derived => {
                Ok(Plant::Wheeled(WheeledMatrices::new(machine, suspension)))
            }
            Some(_) => Err(ModelError::PrintedWheeled),
        }
    }

    /// The number of coordinates N: 3, or 7 with wheel coordinates.
    pub fn coordinates(&self) -> usize {
        match self {
            Plant::Body(_) => 3,
            Plant::Wheeled(_) => WHEELED_DOF,
        }
    }

    /// The wheels' plant, if this one has wheel coordinates.
    pub fn wheeled(&self) -> Option<&WheeledMatrices> {
        match self {
            Plant::Body(_) => None,
            Plant::Wheeled(m) => Some(m),
        }
    }
}
