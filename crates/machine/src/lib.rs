//! `ridecheck_machine`: what both models share and nothing that does physics.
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
//! - [`Quantity`], [`Focus`], [`SweepParameter`], [`Model`] and [`Series`]: the typed vocabulary the
//!   crates exchange (names and units once, here); [`NUMERIC_KEYS`]: the one table of machine keys.
//! - [`Crest`], [`CrestTracker`], [`TraceCrests`]: extremes of sampled signals, refined between
//!   samples by a parabola (the twin tracks them on every step, where its trace keeps every n-th).
//! - [`toml_table`]: a strict TOML table reader whose errors name the file, the key and the reason.
//! - [`input_file`]: the one reader of input files: a regular file only (a FIFO or `/dev/zero` is
//!   refused before it is opened), up to a stated size.
//! - [`atomic_file`]: files written under a unique temporary name, synced and renamed whole
//!   ([`write_atomic`]); stale temporaries of dead processes removed ([`remove_stale_temporaries`]).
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

pub mod atomic_file;
pub mod control;
mod crest;
pub mod input_file;
mod key_error;
mod keys;
mod machine;
mod quantity;
pub mod road;
mod scene;
mod seat;
mod series;
mod suspension;
mod terrain;
pub mod toml_table;
mod trace;
mod trace7;

pub use atomic_file::{
    AtomicFile, WriteError, check_writable, final_target, remove_stale_temporaries, remove_temporaries_under_lock,
    special_kind, write_atomic,
};
pub use control::{
    AccelerationSensor, ActuatorChannel, ActuatorPower, ActuatorSettings, ActuatorTrace, ControlPeriodError,
    Controller, Groundhook, Passive, Sensed, Skyhook, control_every,
};
pub use crest::{Crest, CrestTracker, Extremes, Side, TraceCrestTracker, TraceCrests, parabola_vertex};
pub use key_error::KeyError;
pub use keys::{C_N_S_M, K_N_M, KeyRule, MachineKey, NUMERIC_KEYS, SiForm, is_machine_key};
pub use machine::{Coord, Machine, PAPER_MMT45_TOML, SetKeyError, Wheel};
pub use quantity::{Focus, Quantity, QuantityGroup, SweepParameter};
pub use road::{NotARoadClass, ProfileError, RandomRoad, RoadClass, RoadProfile, TrackRelation};
pub use scene::{BodyPose, HeightGrid, RIDE_HEIGHT_M, Scene};
pub use seat::{SEAT_KEYS, Seat};
pub use series::{Model, Series};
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
pub use trace7::SevenDofTrace;
