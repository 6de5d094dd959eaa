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

/// The accessors of [`LinearPlant`] to the fields both plants name alike (M's diagonal, C, K, Kr,
/// Cr), for N = `$n` coordinates.
macro_rules! plant_fields {
    ($n:literal) => {
        fn mass_diagonal(&self) -> [f64; $n] {
            Self::mass_diagonal(self)
        }
        fn damping(&self) -> &SMatrix<f64, $n, $n> {
            &self.damping
        }
        fn stiffness(&self) -> &SMatrix<f64, $n, $n> {
            &self.stiffness
        }
        fn road_stiffness(&self) -> &SMatrix<f64, $n, 4> {
            &self.road_stiffness
        }
        fn road_damping(&self) -> &SMatrix<f64, $n, 4> {
            &self.road_damping
        }
    };
}

mod body;
mod wheels;

pub use body::{Departure, Matrices, SAME_ENTRY_REL_TOL, SystemMatrix, Variant, printed_eq7_departures, wheel_matrix};
pub use wheels::{Matrix7, Matrix7x4, Vector7, WHEEL_OFFSET, WHEELED_DOF, WheeledMatrices, rigid_limit};

use nalgebra::{Complex, SMatrix};
use ridecheck_machine::Machine;

use crate::error::ModelError;

/// The matrices of a plant of N coordinates as the analyses over either plant read them (modal
/// analysis, frequency response, spectral transfer): M q'' + C q' + K q = Kr z_r + Cr z_r' + F u,
/// and the tire rows D of the tire deflections d = D q - z_r. Implemented by [`Matrices`] (N = 3)
/// and [`WheeledMatrices`] (N = 7). Where the two plants have formed a product in a different
/// order of floating-point operations (M^-1 by the 3x3 inverse against 1 / m_i, the complex solve
/// by the 3x3 inverse against LU), each keeps its own, so that every figure stays what it was.
pub trait LinearPlant<const N: usize> {
    /// The variant's name in messages: `derived`, `printed_eq7`, or `wheeled` with wheels.
    fn variant_name(&self) -> &'static str;
    /// The diagonal of M.
    fn mass_diagonal(&self) -> [f64; N];
    /// C.
    fn damping(&self) -> &SMatrix<f64, N, N>;
    /// K.
    fn stiffness(&self) -> &SMatrix<f64, N, N>;
    /// Kr.
    fn road_stiffness(&self) -> &SMatrix<f64, N, 4>;
    /// Cr.
    fn road_damping(&self) -> &SMatrix<f64, N, 4>;
    /// D (4xN): the tire deflections d = D q - z_r (the corner rows B of eq. 2 without wheel
    /// coordinates; with them, the wheel coordinates).
    fn tire_rows(&self) -> SMatrix<f64, 4, N>;
    /// F (Nx4): the actuator forces' input matrix.
    fn actuator(&self) -> SMatrix<f64, N, 4>;
    /// M^-1 as the exact stepper of this plant forms it.
    fn inverse_mass(&self) -> SMatrix<f64, N, N>;
    /// (M^-1 K, M^-1 C) as the modal analysis of this plant forms them (by default M^-1 of
    /// [`LinearPlant::inverse_mass`] times K and C).
    fn rates(&self) -> (SMatrix<f64, N, N>, SMatrix<f64, N, N>) {
        let minv = self.inverse_mass();
        (minv * self.stiffness(), minv * self.damping())
    }
    /// Q of (K - w^2 M + i w C) Q = `forcing`, or `None` where the dynamic stiffness is singular.
    fn solve_dynamic<const C: usize>(
        dynamic: SMatrix<Complex<f64>, N, N>,
        forcing: SMatrix<Complex<f64>, N, C>,
    ) -> Option<SMatrix<Complex<f64>, N, C>>;
}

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
