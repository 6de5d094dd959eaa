//! `ridecheck_machine`: the machine and the road, what both models share; nothing that does physics,
//! no report vocabulary (in `ridecheck-record`), no control law (in `ridecheck-control`), no output
//! file (in `ridecheck-files`).
//!
//! - [`Machine`]: the paper's rigid body on four tires (section 3 of the paper), loaded from a TOML
//!   file whose keys carry their SI unit ([`Machine::load`]).
//! - [`Wheel`] and [`Coord`]: the wheel order and the generalized coordinates, fixed once here with
//!   the sign convention of eq. (2).
//! - [`Terrain`]: the road height h(x, y) and its slope, shared by the analytic model and the twin
//!   ([`TerrainSpec`] is its file form, resolved against a machine).
//! - [`Seat`]: the operator's seat point (the optional `[seat]` table; the centre of mass by
//!   default) and its linearised accelerations.
//! - [`Suspension`]: the optional axle suspension (the `[suspension]` table: per axle the unsprung
//!   mass, stiffness, damping and bump-stop travel), the data of the 7-DOF machine; none is the
//!   paper's 3-DOF machine.
//! - [`Trace`]: the sampled response both models produce; [`Scene`], [`BodyPose`] and [`HeightGrid`]:
//!   plain data for 3-D views.
//! - [`NUMERIC_KEYS`]: the one table of machine keys (unit, rule, meaning).
//! - [`Crest`], [`CrestTracker`], [`TraceCrests`]: extremes of sampled signals, refined between
//!   samples by a parabola (the twin tracks them on every step, where its trace keeps every n-th).
//!   They stay here beside [`Trace`], the samples they are taken of, because both models fill them
//!   and neither may depend on the other.
//! - [`RandomRoad`]: an ISO 8608 road synthesised by inverse FFT. The synthesis is a road fact, not
//!   signal processing the models do: the road a run drives must be the same profile for the model,
//!   the twin and the recording, so it is made where the terrain is resolved. Its FFT length is
//!   `ridecheck_signal::fft_length` (the smallest even 5-smooth length, which the spectra use too),
//!   the one function taken from `ridecheck-signal`, a leaf crate with no workspace dependency:
//!   one rule for every FFT length rather than a copy of it here.
//! - [`toml_table`]: a strict TOML table reader whose errors name the file, the key and the reason.
//!   Input files are read by `ridecheck_files::read_text` (regular files only, up to a cap).
//!
//! # Frame and signs
//! World frame: x forward (direction of travel), y to the left, z up; right-handed. The centre of
//! mass starts at the origin and moves along +x at the machine's speed. The generalized coordinates
//! are those of the paper, q = (z, th1, th2): heave (up positive), pitch th1 (nose up positive) and
//! roll th2 (right side up positive). With these signs the corner above wheel `w` rises by
//! `z + x_w th1 + s_w l th2` (eq. 2), with x_w = +l1 at the front, -l2 at the rear, and s_w = +1 on
//! the right, -1 on the left: see [`Machine::corner_row`]. Note that th1 and th2 are the *negatives*
//! of right-handed rotations about +y and +x; the twin converts accordingly.

#![deny(missing_docs)]

mod crest;
mod frame;
mod key_error;
mod keys;
mod machine;
mod machine_file;
pub mod road;
mod scene;
mod seat;
mod suspension;
mod terrain;
pub mod toml_table;
mod trace;

pub use crest::{Crest, CrestTracker, Extremes, Side, TraceCrestTracker, TraceCrests, parabola_vertex};
pub use frame::{Coord, RIDE_HEIGHT_M, Wheel};
pub use key_error::KeyError;
pub use keys::{C_N_S_M, K_N_M, KeyRule, MachineKey, NUMERIC_KEYS, SiForm, is_machine_key};
pub use machine::{Machine, PAPER_MMT45_TOML};
pub use machine_file::SetKeyError;
pub use road::{NotARoadClass, ProfileError, RandomRoad, RoadClass, RoadProfile, TrackRelation};
pub use scene::{BodyPose, HeightGrid, Scene};
pub use seat::{SEAT_KEYS, Seat};
pub use suspension::{
    AXLE_MATRIX_VALUES, AxleSuspension, HopPattern, REFERENCE_AXLE, SUSPENSION_AXLES, SUSPENSION_KEY_PATHS,
    SUSPENSION_KEYS, Suspension, is_suspension_key,
};
pub use terrain::{
    Axle, MAX_RANDOM_ROAD_SAMPLES, MAX_ROAD_HEIGHT_OVER_MACHINE_SIZE, PAPER_BUMP_OMEGA_RAD_S, PAPER_SINE_AMPLITUDE_M,
    PAPER_SINE_OMEGA_RAD_S, Terrain, TerrainSpec, Track, machine_size_m,
};
pub use toml_table::{LoadError, show};
pub use trace::{InitialState, Trace, WheelSample};
