//! `ridecheck_model`: the analytic model of a machine file, derived correctly and solved exactly:
//! the paper's 3-DOF machine (eq. 2-8) and, with `[suspension]`, the same body on four wheels
//! (7-DOF, `docs/seven-dof.md`). Never depends on the twin: it is the independent reference.
//!
//! # One plant
//! Every machine file gives one linear plant ([`Plant::new`]),
//! ```text
//! M q'' + C q' + K q = Kr z_r + Cr z_r' + F u
//! ```
//! with its output rows (tire deflections and forces, suspension travel, the seat). Without
//! `[suspension]` q = (z, th1, th2) (heave, pitch, roll) and the four identical linear tires (k, c)
//! sit between the body corners and the road: each deflects by delta = B q - z_r (eq. 2), row w of
//! the 4x3 wheel matrix B being (1, x_w, s_w l) from [`Machine::corner_row`] (x_w = +l1 front, -l2
//! rear; s_w = +1 right, -1 left), and Lagrange's equations on the energies of eq. (3)-(5) give
//! M = diag(m, J1, J2), K = k B^T B, C = c B^T B, Kr = k B^T, Cr = c B^T, F = B^T
//! ([`Variant::Derived`]). The paper prints a different system in eq. (6)-(7); it is kept as
//! [`Variant::PrintedEq7`] so that its consequences can be shown, and
//! [`plant::printed_eq7_departures`] lists, entry by entry, where it differs: every K and C entry
//! 4x too large (every eigenpulsation 2x too high), the heave-pitch coupling of opposite sign, the
//! roll row driven by the sum of the four road inputs instead of right minus left, and +4 c l2
//! instead of -c l2 in the rear damping forcing of the pitch row. With `[suspension]` q adds the four
//! wheel coordinates ([`plant::WheeledMatrices`]); the 3-DOF plant is the plant without them, not a
//! limit of the 7-DOF one (that the 7-DOF plant tends to it as k_s -> infinity, m_u -> 0 is a check,
//! [`plant::rigid_limit`]). Nothing assumes l1 = l2: for l1 != l2 heave and pitch couple through
//! K[z, th1] = 2 k (l1 - l2).
//!
//! # Which module answers which question
//! - [`plant`]: the matrices of a machine ([`Plant`], [`Matrices`], [`plant::WheeledMatrices`]) and
//!   the printed eq. (6)-(7) against the derived system; [`plant::LinearPlant`] is what the modal
//!   analysis, the frequency response, the spectral transfers, the stepper's products and the
//!   LQR read of either plant, each written once, generic in N.
//! - [`response`]: the exact response in time ([`Stepper`]: the matrix exponential with a
//!   first-order hold on the road heights and a zero-order hold on the actuator forces), open loop
//!   ([`response()`], [`try_response_every`]) and closed loop ([`try_closed_loop_response_every`]: a
//!   [`ridecheck_control::Controller`] on the model's own state every control period), as a
//!   [`Trace`] (with its `wheels` on the 7-DOF plant) and an [`ridecheck_control::ActuatorTrace`].
//! - [`modes`]: the undamped modes of eq. (8) and the damped modes of the state matrix, labelled by
//!   their dominant coordinate, on either plant ([`try_machine_modes`]); [`modes::modal_table`] sets
//!   the derived and the printed modes side by side.
//! - [`frequency`]: the exact steady state under sinusoidal road inputs and actuator forces,
//!   H(i w) = (K - w^2 M + i w C)^-1 (Kr + i w Cr).
//! - [`spectral`]: random two-track roads in the frequency domain ([`SpectralModel`]: per-wheel and
//!   per-track transfers with the wheelbase delay, output PSDs S_y = H S_in H^* of an ISO 8608 road,
//!   band RMS on a grid clustered at the damped peaks).
//! - [`control`]: the LQR of either plant with its road states, on the Riccati solver.
//! - [`crest`]: the crest of a signal of an exact response between its samples ([`CrestFinder`]).
//! - [`load_coefficient`]: the dynamic load coefficient of eq. (9) (DLC = 1.6) and the damping
//!   figures of section 4 ("decreases by only 128 %") under every reading of the text.
//! - [`bounds`]: the bounds within which the eigen solvers and the matrix exponential hold,
//!   checked before they run ([`ModelError`] instead of a hang or a panic).
//!
//! ```
//! use ridecheck_machine::{Coord, InitialState, Machine, Terrain};
//! use ridecheck_model::{Matrices, Variant, modes::modes, response};
//!
//! /// Rounding of a 3x3 symmetric eigen solve, rad/s.
//! const P_TOL_RAD_S: f64 = 1e-9;
//! let machine = Machine::paper_mmt45();
//! let derived = modes(&Matrices::new(&machine, Variant::Derived));
//! // l1 = l2: heave decouples, p_z = sqrt(4 k / m) = 50 rad/s.
//! assert!((derived.undamped_of(Coord::Heave).p_rad_s - 50.0).abs() < P_TOL_RAD_S);
//! let printed = modes(&Matrices::new(&machine, Variant::PrintedEq7));
//! assert!((printed.undamped_of(Coord::Heave).p_rad_s - 100.0).abs() < P_TOL_RAD_S);
//!
//! // Fig. 2: free vibration from the paper's initial velocities, 1 s sampled every 1 ms.
//! let trace = response(&machine, Variant::Derived, &Terrain::Flat, InitialState::PAPER_FIG2, 1.0, 1e-3);
//! assert_eq!(trace.len(), 1001);
//! ```
//!
//! # References
//! The paper: *Sensitivity analysis on the vertical motion of heavy machine due to changing tires
//! characteristics* (the case study of the MMT 45 wheel loader; its text is not part of this
//! repository):
//! - eq. (2): tire deflections (written with l2 for the rear axle, as eq. 6 does) ->
//!   [`plant::wheel_matrix`];
//! - eq. (3): kinetic energy -> M; eq. (4): potential energy -> K, Kr; eq. (5): dissipation
//!   function -> C, Cr ([`Matrices::new`]);
//! - eq. (6): the equations of motion with road forcing (printed forcing kept in
//!   [`Variant::PrintedEq7`]);
//! - eq. (7): M, C, K as printed ([`Variant::PrintedEq7`], [`plant::printed_eq7_departures`]);
//! - eq. (8): the eigenproblem for p ([`modes::undamped_modes`]);
//! - eq. (9) and section 4: the dynamic load coefficient ([`load_coefficient`]);
//! - section 3: the MMT 45 machine and the free vibration of Fig. 2.
//!
//! Methods: the matrix exponential by scaling and squaring, Al-Mohy & Higham (2009), SIAM J. Matrix
//! Anal. Appl. 31(3), 970-989 (nalgebra's `Matrix::exp`); the hold integrals by the block exponential
//! of Van Loan (1978), IEEE Trans. Automat. Control 23(3), 395-404 (see [`response::ExactStepper`]).
//! Random roads: the displacement PSD Gd(n) of ISO 8608, its temporal form Gd(f/v)/v of Davis &
//! Thompson (2001), Vehicle System Dynamics 35(6), 409-415, and the two-track cross-spectrum of Dodds
//! & Robson (1973), J. Sound Vib. 31 (see [`SpectralModel`]).

#![deny(missing_docs)]

pub mod bounds;
pub mod control;
pub mod crest;
mod error;
pub mod frequency;
pub mod load_coefficient;
pub mod modes;
pub mod plant;
pub mod response;
pub mod spectral;

pub use bounds::ModelError;
pub use crest::CrestFinder;
pub use modes::{Modes, try_machine_modes};
pub use plant::{Matrices, Plant, Variant};
pub use response::{Stepper, response, try_closed_loop_response_every, try_response_every};
pub use spectral::SpectralModel;

#[doc(no_inline)]
pub use ridecheck_machine::{Coord, Crest, InitialState, Machine, Side, Terrain, Trace};
