//! `ridecheck_model`: the analytic 3-DOF model of the paper (eq. 2-8), derived correctly and solved
//! exactly. Never depends on the twin: it is the independent reference.
//!
//! # Guide
//! The machine is a rigid body with coordinates q = (z, th1, th2) (heave, pitch, roll) on four
//! identical linear tires (k, c). Each tire deflects by delta = B q - z_r (eq. 2), where row w of
//! the 4x3 wheel matrix B is (1, x_w, s_w l) from [`Machine::corner_row`] (x_w = +l1 front, -l2 rear;
//! s_w = +1 right, -1 left). With the energies of eq. (3)-(5), Lagrange's equations give
//! ```text
//! M q'' + C q' + K q = Kr z_r + Cr z_r'
//! M = diag(m, J1, J2),  K = k B^T B,  C = c B^T B,  Kr = k B^T,  Cr = c B^T
//! ```
//! That is [`Variant::Derived`]. The paper prints a different system in eq. (6)-(7); it is kept as
//! [`Variant::PrintedEq7`] so that its consequences can be shown, and [`printed_eq7_departures`]
//! lists, entry by entry, where it differs: every K and C entry 4x too large (every eigenpulsation
//! 2x too high), the heave-pitch coupling of opposite sign, the roll row driven by the sum of the
//! four road inputs instead of right minus left, and +4 c l2 instead of -c l2 in the rear damping
//! forcing of the pitch row.
//!
//! - [`Matrices::new`] builds B, M, C, K, Kr, Cr of either variant.
//! - [`modal_table`]: both variants' modes of a machine side by side, as data.
//! - [`modes`]: the undamped modes of eq. (8) (K phi = p^2 M phi, mass-normalized shapes labelled by
//!   their dominant kinetic-energy share) and the damped modes of the 6x6 state matrix
//!   (omega_n, omega_d, zeta).
//! - [`check_matrices`], [`check_exponential`], [`check_step`], [`try_modes`], [`ExactStepper::try_new`],
//!   [`try_response_every`]: the bounds within which the eigen solvers and the matrix exponential
//!   hold, checked before they run ([`ModelError`] instead of a hang or a panic).
//! - [`energy_shares`], [`assign_labels`]: how a mode is labelled by its dominant coordinate;
//!   [`nearest_pulsation`]: how a mode of another model is paired with one of this model.
//! - [`response`] (on a [`Terrain`]) and [`response_with_inputs`] (on any road inputs): the exact
//!   response, discretized once per output step with the matrix exponential and a first-order hold
//!   on the road heights ([`ExactStepper`]), as a [`Trace`] with q, q', q'', road heights, tire
//!   deflections and tire forces. The initial state is q(0), q'(0) with the road already at its
//!   t = 0 height; tire force = static load (lever rule) - k delta - c delta', for both variants
//!   (the paper defines no other per-tire force).
//! - [`CrestFinder`]: the crest of a signal of an exact response between its samples, by the exact
//!   model re-run around each candidate (the reports' peaks are the continuous response's).
//! - [`steady_state`] and [`frequency_response`]: the exact steady state under sinusoidal road
//!   inputs, H(i w) = (K - w^2 M + i w C)^-1 (Kr + i w Cr).
//! - [`SpectralModel`]: random two-track roads in the frequency domain. [`wheel_transfer`] (10x4: q,
//!   q'' and the four tire forces per unit road under each wheel), [`TrackTransfer`] (per track at
//!   the front axle, the rear wheels delayed by the wheelbase; symmetric and antisymmetric parts),
//!   [`wheelbase_notches`], the output PSDs S_y = H S_in H^* of a [`RoadSpectrum`] (Gd(n) and the
//!   coherence of the tracks, S(f) = Gd(f/v)/v) and their RMS over a band on a grid clustered at the
//!   damped peaks ([`SpectralModel::band_rms`]).
//! - The full-vehicle 7-DOF model of a machine with an axle suspension: [`WheeledMatrices`] (the
//!   body of eq. 2-5 on four unsprung masses, each on a suspension spring and damper, the tire
//!   between wheel and road; road and actuator input matrices), [`wheeled_modes`] (three body and
//!   four wheel-hop modes, undamped and damped), [`WheeledStepper`] (exact response to
//!   piecewise-linear roads and held actuator forces, as a [`SevenDofTrace`]) and
//!   [`wheeled_frequency_response`]. It reduces to the derived 3-DOF model as k_s -> infinity and
//!   m_u -> 0 ([`rigid_limit`]). The ordinary API gives it whenever `machine.suspension` is set:
//!   [`try_response_every`] and [`response`] (the exact 7-DOF response as a [`Trace`] with its
//!   `wheels`; the wheels start from `InitialState::wheel_q_m`, `wheel_qd_m_s`; no printed variant,
//!   [`ModelError::PrintedWheeled`]), [`try_machine_modes`] (the body modes as [`Modes`],
//!   [`Modes::from_wheeled`], and every 7-DOF mode) and [`SpectralModel::new`]
//!   ([`wheeled_transfer`], the wheel-hop poles in the grids); [`CrestFinder`] re-runs the
//!   7-DOF model between samples, and [`check_machine_step`] checks the step the response will take.
//! - [`try_closed_loop_response_every`]: the closed loop on either machine, a
//!   [`ridecheck_machine::Controller`] on the model's own state every control period, its forces
//!   held (the 7-DOF actuator between corner and wheel; on the paper's 3-DOF machine in parallel
//!   with each tire, the limit of a massless wheel: generalized force B^T u with eq. 2's corner
//!   rows, [`ExactStepper::run_closed_loop_every`]), with the [`ridecheck_machine::ActuatorTrace`].
//! - [`section4_readings`] and [`damping_readings`]: the figures of section 4 (DLC = 1.6 of eq. 9,
//!   "decreases by only 128 %") under every reading of its text ([`RoadReading`], [`Regime`]).
//!
//! Nothing assumes l1 = l2: for l1 != l2 heave and pitch couple through K[z, th1] = 2 k (l1 - l2).
//!
//! ```
//! use ridecheck_machine::{Coord, InitialState, Machine, Terrain};
//! use ridecheck_model::{Matrices, Variant, modes, response};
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
//! - eq. (2): tire deflections (written with l2 for the rear axle, as eq. 6 does) -> [`wheel_matrix`];
//! - eq. (3): kinetic energy -> M; eq. (4): potential energy -> K, Kr; eq. (5): dissipation
//!   function -> C, Cr ([`Matrices::new`]);
//! - eq. (6): the equations of motion with road forcing (printed forcing kept in
//!   [`Variant::PrintedEq7`]);
//! - eq. (7): M, C, K as printed ([`Variant::PrintedEq7`], [`printed_eq7_departures`]);
//! - eq. (8): the eigenproblem for p ([`undamped_modes`]);
//! - section 3: the MMT 45 machine and the free vibration of Fig. 2.
//!
//! Methods: the matrix exponential by scaling and squaring, Al-Mohy & Higham (2009), SIAM J. Matrix
//! Anal. Appl. 31(3), 970-989 (nalgebra's `Matrix::exp`); the hold integrals by the block exponential
//! of Van Loan (1978), IEEE Trans. Automat. Control 23(3), 395-404 (see [`ExactStepper`]). Random
//! roads: the displacement PSD Gd(n) of ISO 8608, its temporal form Gd(f/v)/v of Davis & Thompson
//! (2001), Vehicle System Dynamics 35(6), 409-415, and the two-track cross-spectrum of Dodds & Robson
//! (1973), J. Sound Vib. 31 (see [`SpectralModel`]).

#![deny(missing_docs)]

mod bounds;
pub mod control;
mod crest;
pub mod frequency;
mod load_coefficient;
pub mod modes;
pub mod plant;
pub mod response;
pub mod spectral;

pub use bounds::{MAX_EXPONENTIAL_NORM_1, MAX_RATE_MATRIX_ENTRY, ModelError, check_exponential, check_matrices};
pub use control::{
    DEFAULT_ROAD_CUTOFF_CYCLES_M, LoopMode, Lqr, LqrDesign, LqrError, LqrWeights, REFERENCE_WEIGHTS, design_lqr,
};
pub use control::{
    Care, MAX_RELATIVE_RESIDUAL, MAX_SIGN_ITERATIONS, MIN_R_CONDITION, RiccatiError, SIGN_TOLERANCE, solve_care,
};
pub use crest::{CrestFinder, DENSE_SUBDIVISIONS, Signal};
pub use frequency::{SteadyState, WheeledFrf, frequency_response, steady_state, try_frequency_response, wheeled_frequency_response};
pub use load_coefficient::{
    Amplitude, DampingReading, FIG3_CENTRE_K_N_M, PAPER_DAMPING_DECREASE, PAPER_DLC, PAPER_DLC_ROUNDING, Regime,
    RoadReading, SECTION4_AMPLITUDE_M, SECTION4_OMEGA_RAD_S, START_RUN_DT_S, START_RUN_S, START_RUN_SAMPLE_S,
    Section4Response, damping_readings, section4_readings, section4_response,
};
pub use modes::{
    DampedMode, HopPattern, MachineModes, Matrix14, ModalRow, Mode, ModeLabel, Modes, WheeledDampedMode, WheeledMode,
    WheeledModes, assign_labels, damped_modes, energy_shares, modal_table, modes, nearest_pulsation, state_matrix,
    try_machine_modes, try_modes, undamped_modes, wheeled_damped_modes, wheeled_modes, wheeled_state_matrix,
    wheeled_undamped_modes,
};
pub use plant::{
    Departure, Matrices, Matrix7, Matrix7x4, Plant, SAME_ENTRY_REL_TOL, SystemMatrix, Variant, Vector7, WHEEL_OFFSET,
    WHEELED_DOF, WheeledMatrices, printed_eq7_departures, rigid_limit, wheel_matrix,
};
pub use response::{
    ActuatorInputs, ExactStepper, RoadInputs, Stepper, WheeledState, WheeledStepper, check_machine_step, check_step,
    output_steps, response, response_with_inputs, road_inputs, try_closed_loop_response_every, try_response_every,
    try_response_with_inputs_every,
};
pub use spectral::{
    BandRms, DELAY_CELL_PHASE_RAD, InputSpectrum, IntegrationGrid, MAX_GRID_CELLS, OUTPUT_COUNT, Output, OutputMatrix,
    OutputPsd, POLE_CELL_FRACTION, PowerLawRoad, RoadSpectrum, SeatAxis, SpectralError, SpectralModel, TrackTransfer,
    WheelTransfer, WheelbaseNotches, trapezoid_integral, wheel_transfer, wheelbase_notches, wheeled_transfer,
};

#[doc(no_inline)]
pub use ridecheck_machine::{Coord, Crest, InitialState, Machine, Side, Terrain, Trace};
