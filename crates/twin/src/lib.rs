//! `ridecheck_twin`: the machine as a rapier3d (f64) rigid body on four spring-damper joints over a
//! parry3d heightfield. Never depends on the analytic model.
//!
//! [`simulate`] builds the world from a [`Machine`] and a [`Terrain`], lets rapier step it and returns
//! the response as the same [`Trace`] the analytic model produces, plus a [`Scene`] and the
//! [`HeightGrid`] for 3-D views. [`Twin`] is the world itself, stepped one step at a time (for the
//! benchmark and for tests that look inside).
//!
//! ```
//! use ridecheck_machine::{Coord, InitialState, Machine, Terrain};
//! use ridecheck_twin::{TwinConfig, simulate};
//!
//! // The free vibration of Fig. 2, 0.1 s at the default step (1e-4 s), every 10th step kept.
//! let config = TwinConfig { sample_every: 10, ..TwinConfig::default() };
//! let run = simulate(&Machine::paper_mmt45(), &Terrain::Flat, InitialState::PAPER_FIG2, 0.1, &config).unwrap();
//! assert_eq!(run.trace.len(), 101);
//! // Heave starts at 0.1 m/s: z = (0.1 / p_z) sin(p_z t) e^(-zeta p_z t), p_z = 50 rad/s, zeta 0.008
//! // (to 1e-6 m: 0.05 % of the 2 mm amplitude).
//! let z = run.trace.q[10][Coord::Heave.index()];
//! assert!((z - 0.1 / 50.0 * (50.0f64 * 0.01).sin() * (-0.008f64 * 50.0 * 0.01).exp()).abs() < 1e-6);
//! ```
//!
//! # The world (frame of the paper: x forward, y left, z up)
//! - **Chassis**: one dynamic body with mass m and principal inertias J2 (roll, about x), J1 (pitch,
//!   about y) and [`yaw_inertia_kg_m2`] (about z; the paper does not need it), centre of mass at
//!   height [`RIDE_HEIGHT_M`] above the road at rest. rapier's body locks (`LockedAxes`) hold x, y and
//!   yaw; it heaves, pitches and rolls freely. It travels at v by its initial linear velocity
//!   x' = v: a locked axis is removed from the body's effective inverse mass
//!   (`rigid_body_components.rs::update_world_mass_properties`), so no force or impulse changes that
//!   velocity, but positions are still integrated with it (`translation += linvel * dt`). The test
//!   `chassis_travels_at_speed` checks that x = v t to rounding.
//! - **Tires**: for each wheel a kinematic body on the road under the wheel and a rapier
//!   `GenericJoint` from it (body 1) to the chassis corner (body 2, at (+l1 / -l2, -+l, 0) in the
//!   chassis frame: `Machine::wheel_x_m`, `Machine::wheel_y_m`, in the plane of the centre of mass as
//!   in eq. 2). The joint locks nothing and has one `ForceBased` motor on its z axis: the axis of
//!   the tire body's frame, which never rotates, so the spring acts along world z and measures
//!   d = corner height - road height exactly (the chassis' rigid-body geometry is exact; the
//!   paper's eq. 2 is its linearization).
//! - **Road**: before every step each tire body is moved (`set_next_kinematic_translation`) to the
//!   field's height under its wheel at the end of the step, found by a vertical ray cast into the
//!   parry3d heightfield ([`RoadField`]); the field is also inserted in the world as a collider.
//!   rapier gives the tire body the secant velocity of that move, which the damper sees.
//! - **Gravity** is on (g of the machine). Each motor's target is RIDE_HEIGHT_M + F_i / k, with F_i
//!   the static load of its tire (`Machine::static_load_n`), so the chassis rests at q = 0 under
//!   gravity and the twin's q is measured about static equilibrium like the paper's.
//!
//! # Numerical damping of the joints, and its compensation
//! rapier solves a motor implicitly in each substep h = dt / substeps (`joint/motor_model.rs`,
//! `combine_coefficients`; `joint_velocity_constraint.rs`): with stiffness k_m and damping c_m it
//! uses erp / dt = k_m / (h k_m + c_m) and a force-based regularization 1 / (h (h k_m + c_m)), which
//! at convergence makes the row's impulse lambda (force F = lambda / h) satisfy
//!
//! ```text
//! F = -[k_m (d_n - d_t) + (c_m + h k_m) u_{n+1}],   d_{n+1} = d_n + h u_{n+1}
//!   = -[k_m (d_{n+1} - d_t) + c_m u_{n+1}]          (backward Euler)
//! ```
//!
//! with d the joint coordinate, d_t the target and u = d' the joint rate. So the damper the body
//! feels is c_m + k h: backward Euler's numerical damping. With the motor damping set to
//! **c_m = c - k h** (the compensated default, [`motor_damping_n_s_m`]) the bracket becomes
//! k (d_n - d_t) + c u_{n+1}: an explicit spring at the start of the substep and an implicit damper
//! of exactly c, i.e. symplectic Euler (kick-drift) with an implicit damper: no numerical damping,
//! stable for p h < [`STABLE_P_H`]. Since the regularization divides by h k_m + c_m = c, c = 0 would
//! turn the motor into a rigid lock (`utils::inv(0) = 0`); the implicit damping is therefore never
//! below [`MIN_IMPLICIT_DAMPING_N_S_M`]. `TwinConfig::compensate_damping = false` keeps c_m = c and
//! shows the engine's own damping c + k h. The tests `compensation_*` fail if a rapier upgrade
//! changes this: free decay with c = 0 keeps its amplitude when compensated and loses it at the rate
//! c + k h predicts when not.
//!
//! Kick-drift keeps velocities half a substep behind positions (u_{n+1} = (d_{n+1} - d_n) / h is the
//! rate at t_n + h/2), which costs first order in three places; a compensated run repairs each with
//! second-order estimates. Measured on Fig. 2 with c = 800: pitch error over peak 9.5e-4 at
//! dt = 1e-4 s and 2.9e-4 at 3e-5 s before (first order), 2.9e-5 and 2.4e-6 after (second order;
//! `examples/convergence.rs` prints the current table):
//! 1. *Damper at the wrong time.* The damper sees u(t_n + h/2) = u(t_n) + (h/2) u', which acts like a
//!    mass (h/2) C added to M (relative error zeta p h / 2). For each step the motor's target (the
//!    spring's rest length) is raised by c h a / (2 k), a = the joint's relative acceleration (the
//!    corner's over the last step minus the road's over this one, from its second difference), so
//!    the spring adds the missing + c (h/2) a. The road's part: the tire body's secant over the step
//!    gives the damper the exact integral c (h_{n+1} - h_n) of the road's rate over the step, while
//!    each substep's kick should integrate it over a window h/2 earlier; the shift takes off
//!    c (h/2) (r_{n+1} - r_n), r the secant rates. At a kink of the profile (a jump dr of the road's
//!    rate: the start of the forced sine, the ends of a bump, faintly every heightfield cell) the
//!    second difference is dr / dt for one step (two when the kink falls between samples), and the
//!    shift is the finite impulse -c (h/2) dr that puts the kink's onset half a substep earlier, as
//!    the window does: a spring force c dr / (2 substeps) for one step (960 N on the soft tires at
//!    c = 7000 N s/m for the 1.1 m/s kink of the 0.2 m forced sine). The shift moves no body, so the
//!    damper, which sees only velocities, never sees it. An earlier version lifted the tire body
//!    instead; rapier then gave the kinematic body the secant velocity of the lift, and the damper
//!    added c (lift) / dt for one step and took it back in the next: c / (k dt) times the intended
//!    correction (175 on those soft tires, 3.2 on the paper's), which at the sine's kink gave a
//!    one-step z'' of -45 m/s^2 against the model's peak of +12 m/s^2, and on smooth roads an
//!    error c^2 h a' / (2 k) that held the pitch error of Fig. 2 at 1.5e-5 at dt = 3e-5 s.
//!    The tests `road_kinks_give_no_acceleration_spike` (tests/twin_vs_model.rs) and
//!    `recorded_force_is_the_joint_impulse` check the scheme.
//! 2. *Initial velocity.* The given q'(0) is read by the scheme as q'(-h/2); it is shifted by
//!    -(h/2) q''(0), with q''(0) measured by one trial step of rapier that is then undone.
//! 3. *Velocity output.* Samples report rapier's velocities plus (h/2) times the last step's
//!    acceleration. The step's mean stands for the acceleration at its end; after a kink the step
//!    that carries the onset impulse has a mean 1 / (2 substeps) of the jump short, so q'' (a central
//!    difference) two samples after a kink is off by (h / 4 dt) / 8 of the jump of q'' there (0.8 %;
//!    0.021 m/s^2 on the soft-tire sine at c = 5000 N s/m).
//!
//! # Output
//! - q = (z, th1, th2): z = chassis height - RIDE_HEIGHT_M; th1, th2 from the chassis orientation
//!   by `BodyPose::pitch_roll_rad` (exact, R = Ry(-th1) Rx(-th2), the signs of eq. 2).
//! - q': z' = vertical velocity of the centre of mass; th1', th2' = exact time derivatives of the
//!   angles of `pitch_roll_rad` for the body's angular velocity (no small-angle shortcut).
//! - q'': central difference of q' over the two steps around the sample, (q'_{n+1} - q'_{n-1}) / 2dt,
//!   second-order accurate at the sample time; one-sided at the first and last step.
//! - Tire i: road height under the wheel (the field's, by ray cast); deflection
//!   delta_i = corner height - RIDE_HEIGHT_M - road height (eq. 2 sense: positive when the tire is
//!   less compressed than at rest); total force F_i = static load - k delta_i - c delta_i' from the
//!   motor law with the state at the end of the step (delta_i' = corner vertical velocity - road
//!   rate over the step), so that it belongs to the sample time like q. rapier also exposes the
//!   impulse the joint really applied in the last substep ([`Twin::joint_forces_n`]); the test
//!   `recorded_force_is_the_joint_impulse` checks that the two agree once the impulse's spring is
//!   taken where the solver took it (start of the last substep, h earlier).
//!
//! # Unilateral tires (`TireModel::Unilateral`)
//! Before each step the twin predicts each tire's total force at the start and at the end of the
//! step from the state now (F = F_static - k delta - c delta', delta' over the step from the
//! corner's velocity and the road's rate for the step, delta at the end extrapolated by dt delta').
//! A tire acts in the step only if both are >= 0; otherwise its motor's largest force is set to
//! zero for the step (rapier clamps the row's impulse to [-0, 0]; a motor of zero stiffness and
//! damping would instead become a rigid velocity lock, `utils::inv(0) = 0`). If the step then shows
//! a tire that acted pulling (its motor law at the end of the step, or its impulse, below zero: the
//! prediction is linear and the force curved within the step), the step is taken again from the
//! saved state with that tire off. So the recorded force is never negative, and a contact change is
//! placed within one step: the step in which the force crosses zero carries none, an impulse error
//! of order |F'| dt^2 / 2 per event (k |delta'| dt^2 / 2 = 0.06 N s for a touchdown at 5 m/s with
//! dt = 1e-4 s, rates seen on the paper's bump). The motors are
//! touched (`ImpulseJointSet::get_mut`) only when a tire changes state.
//!
//! # Solver settings
//! Three of rapier's `IntegrationParameters` are changed from their defaults, each only to skip work
//! that this world (no contacts: the only collider is the fixed field, the chassis and tires carry
//! none) never needs; the step's numbers are unchanged to the last bit (the benchmark's run compared
//! after 20 000 steps) and rapier does about 2 % fewer instructions per step:
//! - `max_ccd_substeps = 0` turns CCD off world-wide (`integration_parameters.rs`); rapier then skips
//!   the fast-body test and CCD velocity of each dynamic body after every step
//!   (`solver/staged_island_solver/worker.rs`, velocity writeback; `pipeline/physics_pipeline/substep.rs`).
//!   CCD sweeps colliders, and no moving body has one.
//! - `warmstart_coefficient = 0` scales only contact impulses carried to the next step
//!   (`worker.rs`: the warm-start stage is skipped when it is 0; `contact_constraint/`); joint rows
//!   use it only when `warmstart_joints` is on, which it is not (default false), so the motors start
//!   every substep from a zero impulse as before.
//! - `normalized_max_linear_velocity = Real::MAX` removes the cap on a body's speed after each substep
//!   (default 400 m/s, `worker.rs`, position integration stage; `max_linear_velocity` returns
//!   `Real::MAX` unscaled). The chassis moves at a few m/s; a run reaching 400 m/s has blown up, and
//!   the cap would only hide it.
//!
//! Measured and not kept: `num_internal_stabilization_iterations = 0` (or
//! `num_internal_pgs_iterations = 0`) saves 5 % of the instructions but changes the numbers (z after
//! 2 s of the benchmark's run moves by 1e-5 m, 0.1 %): a motor row's rhs has no bias part
//! (`joint_constraint/joint_constraint_helper.rs`, `motor_linear`: rhs = rhs_wo_bias), so the
//! stabilization pass is one more Gauss-Seidel sweep of the four motor rows, which share the
//! chassis. Both fail the accuracy tests: with the stabilization pass off, 3 of the 11 tests of
//! `tests/twin.rs`, 4 of the 5 `twin_vs_model` tests and the scenario checks (heave error over peak
//! 1.3e-4 against a tolerance of 2e-5) fail; with no PGS pass, 6 of 11 and 5 of 5. Leaving the
//! field's collider out of the world saves 0.1 % and is not worth it. What is left is rapier's
//! per-substep rebuild of each joint's rows (`JointConstraintBuilder::update`, about a third of a
//! step), its solver stages and, outside rapier, the four ray casts (about 5 %).
//! `examples/steps.rs` measures the rate.
//!
//! # Time step limit
//! The explicit spring of the compensated scheme is stable for p h < 2 ([`STABLE_P_H`]), p the
//! pulsation of a mode; [`p_max_rad_s`] is the largest eigenpulsation of the twin's own linear
//! stiffness about rest. A run with p_max h > [`MAX_P_H`] is refused with
//! [`TwinError::StepTooLarge`].

#![deny(missing_docs)]

mod field;

use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use rapier3d::math::{Pose, Real, Rotation, Vector};
use rapier3d::prelude::{
    BroadPhaseBvh, CCDSolver, ColliderBuilder, ColliderSet, GenericJointBuilder, ImpulseJointHandle, ImpulseJointSet,
    IntegrationParameters, IslandManager, JointAxesMask, JointAxis, LockedAxes, MassProperties, MotorModel,
    MultibodyJointSet, NarrowPhase, PhysicsPipeline, RigidBodyBuilder, RigidBodyHandle, RigidBodySet, SharedShape,
    SoftBodySet,
};
use ridecheck_machine::{BodyPose, HeightGrid, InitialState, Machine, RIDE_HEIGHT_M, Scene, Terrain, Trace, Wheel};

pub use field::{FIELD_MARGIN_M, MAX_FIELD_SAMPLES, RoadField};

/// How the tires act.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TireModel {
    /// Linear spring-damper that can pull as well as push (the paper's model).
    #[default]
    Linear,
    /// Pushes only: a tire whose total force would be negative carries none (the wheel lifts off);
    /// see the crate docs for the scheme and its error.
    Unilateral,
}

/// Settings of a twin run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwinConfig {
    /// Step of the physics pipeline, s.
    pub dt_s: f64,
    /// rapier solver substeps (`num_solver_iterations`) per step.
    pub substeps: usize,
    /// Compensate the implicit motor's extra damping k h (motor damping c - k h).
    pub compensate_damping: bool,
    /// Heightfield cell size along x, m: an upper bound, reduced so that the kinks of the profile
    /// fall on samples. Along y the rows lie on the two wheel tracks (spacing: the half track), so
    /// the wheel paths see the exact profile sampled along x (see [`RoadField`]).
    pub heightfield_cell_m: f64,
    /// Linear or unilateral tires.
    pub tires: TireModel,
    /// Keep every n-th step in the output trace (1: every step).
    pub sample_every: usize,
}

/// Default heightfield cell along x, m, chosen from the measurement in `examples/convergence.rs`
/// (half-sine bumps of length 1.587 m, dt = 1e-4 s). The field's height error along a wheel path is
/// h'' dx^2 / 8 and its rate error v h'' dx / 2; on the 0.2 m bump they are 9.8e-6 m and 2.2e-2 m/s
/// at 10 mm, 3.9e-7 m and 4.3e-3 m/s (0.2 % of the peak rate) at 2 mm. The heave error over peak
/// they cause (the other coordinates are dominated by other effects) is 3.3e-5 at 10 mm, 8.2e-6 at
/// 5 mm, 1.6e-6 at 2 mm and 9e-7 at 1 mm, where the numerics take over. 2 mm keeps the field's
/// share 600 times under the 0.1 % target at 500 columns per metre of road (a 10 s run at
/// 20 km/h: 31 000 columns x 5 rows).
pub const DEFAULT_HEIGHTFIELD_CELL_M: f64 = 0.002;

impl Default for TwinConfig {
    fn default() -> Self {
        TwinConfig {
            dt_s: 1e-4,
            substeps: 4,
            compensate_damping: true,
            heightfield_cell_m: DEFAULT_HEIGHTFIELD_CELL_M,
            tires: TireModel::Linear,
            sample_every: 1,
        }
    }
}

/// Error of the heightfield against the exact terrain along the four wheel paths.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FieldError {
    /// Largest |h_field - h_exact|, m.
    pub max_height_error_m: f64,
    /// Largest |v dh/dx_field - v dh/dx_exact|, m/s.
    pub max_rate_error_m_s: f64,
}

/// The result of a twin run.
#[derive(Debug, Clone, PartialEq)]
pub struct TwinRun {
    /// The response, in the same form as the analytic model's.
    pub trace: Trace,
    /// Poses for 3-D views, sampled like `trace`.
    pub scene: Scene,
    /// The heightfield the world held.
    pub heightfield: HeightGrid,
    /// Field error along the wheel paths.
    pub field_error: FieldError,
}

/// Why a twin run was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum TwinError {
    /// The time step is too large for the stiffest mode.
    StepTooLarge {
        /// Requested step, s.
        dt_s: f64,
        /// Substeps.
        substeps: usize,
        /// Stiffest undamped pulsation, rad/s.
        p_max_rad_s: f64,
        /// p_max h with h = dt / substeps.
        p_h: f64,
        /// The largest p_max h allowed.
        limit: f64,
    },
    /// A setting is impossible.
    InvalidConfig {
        /// The setting.
        key: &'static str,
        /// Why.
        reason: String,
    },
}

impl std::fmt::Display for TwinError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TwinError::StepTooLarge {
                dt_s,
                substeps,
                p_max_rad_s,
                p_h,
                limit,
            } => write!(
                f,
                "time step dt = {dt_s} s ({substeps} substeps) is too large: p_max h = {p_h:.3} for p_max = {p_max_rad_s:.1} rad/s, the stable limit used is {limit}"
            ),
            TwinError::InvalidConfig { key, reason } => write!(f, "twin setting `{key}`: {reason}"),
        }
    }
}

impl std::error::Error for TwinError {}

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

/// Smallest implicit damping c_m + k h a motor is given, N s/m. rapier divides by it (see the crate
/// docs); 1e-3 N s/m is a damping ratio of about 2e-8 for the paper's machine, so a free vibration
/// with c = 0 loses 1e-5 of its amplitude in 2 s, 100 times below the 0.1 % target.
pub const MIN_IMPLICIT_DAMPING_N_S_M: f64 = 1e-3;

/// Moment of inertia about the vertical axis given to the chassis, kg m^2: (J1 + J2) / 2. Yaw is
/// locked so any positive value would do; this one makes the inertia isotropic when J1 = J2 (the
/// paper's machine). rapier locks yaw by zeroing the z row and column of the world-frame inverse
/// inertia; for an isotropic inertia that equals the exact constrained dynamics at any attitude.
pub fn yaw_inertia_kg_m2(machine: &Machine) -> f64 {
    0.5 * (machine.j1_pitch_kg_m2 + machine.j2_roll_kg_m2)
}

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

/// rapier substep h = dt / substeps, s (computed as rapier does, `base_dt / num_substeps`).
pub fn substep_s(config: &TwinConfig) -> f64 {
    config.dt_s / config.substeps as f64
}

/// Damping given to each tire motor, N s/m: c - k h when compensating (so that the implicit damper
/// c_m + k h equals c), c otherwise; in both cases the implicit damping c_m + k h is kept at or
/// above [`MIN_IMPLICIT_DAMPING_N_S_M`].
pub fn motor_damping_n_s_m(machine: &Machine, config: &TwinConfig) -> f64 {
    let kh = machine.k_n_m * substep_s(config);
    let c = if config.compensate_damping {
        machine.c_n_s_m - kh
    } else {
        machine.c_n_s_m
    };
    c.max(MIN_IMPLICIT_DAMPING_N_S_M - kh)
}

fn invalid(key: &'static str, reason: impl Into<String>) -> TwinError {
    TwinError::InvalidConfig {
        key,
        reason: reason.into(),
    }
}

fn check_inputs(
    machine: &Machine,
    terrain: &Terrain,
    initial: &InitialState,
    duration_s: f64,
    config: &TwinConfig,
) -> Result<(), TwinError> {
    if let Err((key, reason)) = machine.check() {
        return Err(invalid(key, reason));
    }
    let positive = |key: &'static str, x: f64| {
        if !x.is_finite() || x <= 0.0 {
            Err(invalid(key, format!("must be a finite number > 0, found {x}")))
        } else {
            Ok(())
        }
    };
    positive("dt_s", config.dt_s)?;
    positive("duration_s", duration_s)?;
    positive("heightfield_cell_m", config.heightfield_cell_m)?;
    if config.substeps == 0 {
        return Err(invalid("substeps", "must be >= 1, found 0"));
    }
    if config.sample_every == 0 {
        return Err(invalid("sample_every", "must be >= 1, found 0"));
    }
    if initial.q.iter().chain(initial.qd.iter()).any(|x| !x.is_finite()) {
        return Err(invalid(
            "initial",
            format!("q and q' must be finite, found {initial:?}"),
        ));
    }
    let terrain_ok = match *terrain {
        Terrain::Flat => true,
        Terrain::Sinusoid {
            amplitude_m,
            wavelength_m,
            start_x_m,
            crest_angle_rad,
        } => {
            [amplitude_m, start_x_m, crest_angle_rad].iter().all(|x| x.is_finite())
                && wavelength_m.is_finite()
                && wavelength_m > 0.0
                && crest_angle_rad.abs() < std::f64::consts::FRAC_PI_2
        }
        Terrain::Bump {
            height_m,
            length_m,
            start_x_m,
            ..
        } => height_m.is_finite() && start_x_m.is_finite() && length_m.is_finite() && length_m > 0.0,
    };
    if !terrain_ok {
        return Err(invalid(
            "terrain",
            format!("values must be finite and lengths > 0, found {terrain:?}"),
        ));
    }
    let p_max = p_max_rad_s(machine);
    let p_h = p_max * substep_s(config);
    if p_h > MAX_P_H {
        return Err(TwinError::StepTooLarge {
            dt_s: config.dt_s,
            substeps: config.substeps,
            p_max_rad_s: p_max,
            p_h,
            limit: MAX_P_H,
        });
    }
    Ok(())
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// (th1', th2') of a chassis at `pose` turning at world angular velocity `omega_rad_s`: the exact
/// time derivatives of `BodyPose::pitch_roll_rad` (th1 = asin f_z, th2 = atan2(r_z, u_z) with f, r,
/// u the body's forward, right and up axes, whose rates are omega x axis).
pub fn pitch_roll_rates(pose: &BodyPose, omega_rad_s: [f64; 3]) -> (f64, f64) {
    let f = pose.rotate([1.0, 0.0, 0.0]);
    let r = pose.rotate([0.0, -1.0, 0.0]);
    let u = pose.rotate([0.0, 0.0, 1.0]);
    let fd = cross(omega_rad_s, f);
    let rd = cross(omega_rad_s, r);
    let ud = cross(omega_rad_s, u);
    let th1d = fd[2] / (1.0 - f[2] * f[2]).sqrt();
    let th2d = (u[2] * rd[2] - r[2] * ud[2]) / (r[2] * r[2] + u[2] * u[2]);
    (th1d, th2d)
}

/// The world angular velocity with no yaw component (yaw is locked) that gives the pose the angle
/// rates (th1', th2'): solves the 2x2 linear system of [`pitch_roll_rates`].
fn omega_for_rates(pose: &BodyPose, th1d: f64, th2d: f64) -> [f64; 3] {
    let (a11, a21) = pitch_roll_rates(pose, [1.0, 0.0, 0.0]);
    let (a12, a22) = pitch_roll_rates(pose, [0.0, 1.0, 0.0]);
    let det = a11 * a22 - a12 * a21;
    [(th1d * a22 - a12 * th2d) / det, (a11 * th2d - a21 * th1d) / det, 0.0]
}

/// The state of the twin at one instant, in the terms of the paper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwinSample {
    /// Time, s.
    pub t_s: f64,
    /// q = (z, th1, th2).
    pub q: [f64; 3],
    /// q'.
    pub qd: [f64; 3],
    /// Road height under each wheel (field), m.
    pub road_m: [f64; 4],
    /// Rate of the road under each wheel as the tire body moved (secant over the last step), m/s.
    pub road_rate_m_s: [f64; 4],
    /// Deflection delta_i (eq. 2 sense), m.
    pub deflection_m: [f64; 4],
    /// delta_i', m/s.
    pub deflection_rate_m_s: [f64; 4],
    /// Total tire force by the motor law at this state (0 for a unilateral tire off in the last step), N.
    pub tire_force_n: [f64; 4],
    /// Chassis pose.
    pub chassis: BodyPose,
    /// Chassis corners above the wheels (world), m.
    pub corners_m: [[f64; 3]; 4],
    /// Tire contact points on the road under the wheels (world), m.
    pub tire_points_m: [[f64; 3]; 4],
}

/// The rapier world of a run, stepped by [`Twin::step`].
pub struct Twin {
    machine: Machine,
    terrain: Terrain,
    config: TwinConfig,
    n_steps: usize,
    step_index: usize,
    gravity: Vector,
    params: IntegrationParameters,
    pipeline: PhysicsPipeline,
    islands: IslandManager,
    broad_phase: BroadPhaseBvh,
    narrow_phase: NarrowPhase,
    bodies: RigidBodySet,
    colliders: ColliderSet,
    impulse_joints: ImpulseJointSet,
    multibody_joints: MultibodyJointSet,
    soft_bodies: SoftBodySet,
    ccd_solver: CCDSolver,
    chassis: RigidBodyHandle,
    tires: [RigidBodyHandle; 4],
    joints: [ImpulseJointHandle; 4],
    field: RoadField,
    field_error: field::FieldErrorAcc,
    wheel_xy_m: [[f64; 2]; 4],
    static_load_n: [f64; 4],
    /// Each motor's target without the centred-damper shift: RIDE_HEIGHT_M + F_i / k, m.
    rest_target_m: [f64; 4],
    road_m: [f64; 4],
    road_rate_m_s: [f64; 4],
    /// Whether each tire's motor acted during the last step (always true for linear tires).
    tire_on: [bool; 4],
    /// Compensated runs: the solver is kick-drift (symplectic Euler), see [`Twin::new`].
    kick_drift: bool,
    /// Vertical velocity of each chassis corner now (rapier's, not corrected), m/s.
    corner_vz_m_s: [f64; 4],
    /// Estimated vertical acceleration of each corner over the last step, m/s^2.
    corner_acc_m_s2: [f64; 4],
    /// Estimated chassis accelerations over the last step: linear and angular, world frame.
    chassis_acc: (Vector, Vector),
    /// Chassis velocities now (rapier's): linear and angular.
    chassis_vel: (Vector, Vector),
    /// Centred-damper shift of each motor's target (the spring's rest length) in the last step, m.
    centring_offset_m: [f64; 4],
}

impl Twin {
    /// Builds the world for a run of `duration_s` (checks every input first).
    pub fn new(
        machine: &Machine,
        terrain: &Terrain,
        initial: InitialState,
        duration_s: f64,
        config: &TwinConfig,
    ) -> Result<Twin, TwinError> {
        check_inputs(machine, terrain, &initial, duration_s, config)?;
        let field = RoadField::build(machine, terrain, duration_s, config.heightfield_cell_m)
            .map_err(|reason| invalid("heightfield_cell_m", reason))?;
        let n_steps = ((duration_s / config.dt_s).round() as usize).max(1);

        // Solver settings that only skip work this world never needs (crate docs, *Solver settings*):
        // the same numbers to the last bit, measured on the benchmark's run.
        let params = IntegrationParameters {
            dt: config.dt_s,
            num_solver_iterations: config.substeps,
            // No body carries a collider (the field's is fixed): no CCD to do.
            max_ccd_substeps: 0,
            // Scales contact impulses only; joints warm-start only with `warmstart_joints` (off).
            warmstart_coefficient: 0.0,
            // No speed cap: a velocity of 400 m/s would be a blow-up, which the cap would hide.
            normalized_max_linear_velocity: Real::MAX,
            ..IntegrationParameters::default()
        };

        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();
        let mut impulse_joints = ImpulseJointSet::new();

        // The road: the field as a fixed collider (nothing collides with it; the tires read it).
        colliders.insert(
            ColliderBuilder::new(SharedShape::new(field.shape.clone()))
                .position(field.world_pose())
                .build(),
        );

        // The chassis at q(0), q'(0).
        let v = machine.speed_m_s;
        let pose0 = BodyPose::from_q(0.0, initial.q);
        let [qx, qy, qz, qw] = pose0.quaternion_xyzw;
        let omega0 = omega_for_rates(&pose0, initial.qd[1], initial.qd[2]);
        let chassis = bodies.insert(
            RigidBodyBuilder::dynamic()
                .pose(Pose::from_parts(
                    Vector::from(pose0.translation_m),
                    Rotation::from_xyzw(qx, qy, qz, qw),
                ))
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    machine.mass_kg,
                    Vector::new(
                        machine.j2_roll_kg_m2,
                        machine.j1_pitch_kg_m2,
                        yaw_inertia_kg_m2(machine),
                    ),
                ))
                .locked_axes(
                    LockedAxes::TRANSLATION_LOCKED_X | LockedAxes::TRANSLATION_LOCKED_Y | LockedAxes::ROTATION_LOCKED_Z,
                )
                .linvel(Vector::new(v, 0.0, initial.qd[0]))
                .angvel(Vector::from(omega0))
                .gyroscopic_forces_enabled(false)
                .can_sleep(false)
                .build(),
        );

        // Tires: kinematic bodies on the road, motors towards the corners.
        let motor_damping = motor_damping_n_s_m(machine, config);
        let static_load_n = machine.static_loads_n();
        let mut wheel_xy_m = [[0.0; 2]; 4];
        let mut road_m = [0.0; 4];
        let mut road_rate_m_s = [0.0; 4];
        let mut field_error = field::FieldErrorAcc::default();
        let mut tires = Vec::with_capacity(4);
        let mut joints = Vec::with_capacity(4);
        for w in Wheel::ALL {
            let i = w.index();
            let (x, y) = (machine.wheel_x_m(w), machine.wheel_y_m(w));
            wheel_xy_m[i] = [x, y];
            let (h, slope) = field.height_and_slope(x, y);
            RoadField::record_error(&mut field_error, terrain, v, x, y, h, slope);
            road_m[i] = h;
            road_rate_m_s[i] = v * slope;
            let tire = bodies.insert(
                RigidBodyBuilder::kinematic_position_based()
                    .translation(Vector::new(x, y, h))
                    .can_sleep(false)
                    .build(),
            );
            // Motor law F = k (target - d) - c_m d' along the tire frame's z (world z), d = corner
            // height above the tire point; target RIDE_HEIGHT_M + F_i / k holds the static load.
            let target_m = RIDE_HEIGHT_M + static_load_n[i] / machine.k_n_m;
            let joint = GenericJointBuilder::new(JointAxesMask::empty())
                .local_anchor1(Vector::ZERO)
                .local_anchor2(Vector::new(x, y, 0.0))
                .set_motor(JointAxis::LinZ, target_m, 0.0, machine.k_n_m, motor_damping)
                .motor_model(JointAxis::LinZ, MotorModel::ForceBased)
                .build();
            joints.push(impulse_joints.insert(tire, chassis, joint, true));
            tires.push(tire);
        }

        Ok(Twin {
            machine: machine.clone(),
            terrain: *terrain,
            config: *config,
            n_steps,
            step_index: 0,
            gravity: Vector::new(0.0, 0.0, -machine.g_m_s2),
            params,
            pipeline: PhysicsPipeline::new(),
            islands: IslandManager::new(),
            broad_phase: BroadPhaseBvh::new(),
            narrow_phase: NarrowPhase::new(),
            bodies,
            colliders,
            impulse_joints,
            multibody_joints: MultibodyJointSet::new(),
            soft_bodies: SoftBodySet::new(),
            ccd_solver: CCDSolver::new(),
            chassis,
            tires: [tires[0], tires[1], tires[2], tires[3]],
            joints: [joints[0], joints[1], joints[2], joints[3]],
            field,
            field_error,
            wheel_xy_m,
            static_load_n,
            rest_target_m: static_load_n.map(|f| RIDE_HEIGHT_M + f / machine.k_n_m),
            road_m,
            road_rate_m_s,
            tire_on: [true; 4],
            kick_drift: config.compensate_damping,
            corner_vz_m_s: [0.0; 4],
            corner_acc_m_s2: [0.0; 4],
            chassis_acc: (Vector::ZERO, Vector::ZERO),
            chassis_vel: (Vector::ZERO, Vector::ZERO),
            centring_offset_m: [0.0; 4],
        })
        .map(|mut twin| {
            twin.corner_vz_m_s = twin.corner_vertical_velocities_m_s();
            twin.chassis_vel = twin.chassis_velocities();
            if twin.kick_drift {
                twin.stagger_initial_velocity();
            }
            twin
        })
    }

    /// Number of steps of the run (round(duration / dt), at least 1).
    pub fn n_steps(&self) -> usize {
        self.n_steps
    }

    /// Steps taken so far.
    pub fn step_index(&self) -> usize {
        self.step_index
    }

    /// Current time, s.
    pub fn time_s(&self) -> f64 {
        self.step_index as f64 * self.config.dt_s
    }

    /// The road field of the world.
    pub fn field(&self) -> &RoadField {
        &self.field
    }

    /// The field's error along the wheel paths at the points visited so far.
    pub fn field_error(&self) -> FieldError {
        FieldError {
            max_height_error_m: self.field_error.height_m,
            max_rate_error_m_s: self.field_error.rate_m_s,
        }
    }

    /// Advances the world by one step: moves the tire bodies to the road at the end of the step,
    /// then lets rapier step. With unilateral tires, decides first which tires may act (crate docs,
    /// *Unilateral tires*).
    pub fn step(&mut self) {
        if self.config.tires == TireModel::Unilateral {
            self.step_unilateral();
        } else {
            self.advance();
        }
    }

    /// Unilateral tires: see the crate docs.
    fn step_unilateral(&mut self) {
        let dt = self.config.dt_s;
        let (k, c) = (self.machine.k_n_m, self.machine.c_n_s_m);
        let now = self.sample();
        let v = self.machine.speed_m_s;
        let t_next = (self.step_index + 1) as f64 * dt;
        let mut plan = [true; 4];
        for (i, on) in plan.iter_mut().enumerate() {
            let [xw, y] = self.wheel_xy_m[i];
            let (road_next, _) = self.field.height_and_slope(xw + v * t_next, y);
            let corner_vz = now.deflection_rate_m_s[i] + now.road_rate_m_s[i];
            let rate = corner_vz - (road_next - self.road_m[i]) / dt;
            let delta = now.deflection_m[i];
            let f_start = self.static_load_n[i] - k * delta - c * rate;
            let f_end = f_start - k * dt * rate;
            *on = f_start >= 0.0 && f_end >= 0.0;
        }
        self.set_tires_on(plan);
        let saved = self.snapshot();
        self.advance();
        loop {
            let s = self.sample();
            let f = self.joint_forces_n();
            let pulling: Vec<usize> = (0..4)
                .filter(|&i| self.tire_on[i] && (s.tire_force_n[i] < 0.0 || f[i] < 0.0))
                .collect();
            if pulling.is_empty() {
                break;
            }
            self.restore(&saved);
            let mut plan = self.tire_on;
            for i in pulling {
                plan[i] = false;
            }
            self.set_tires_on(plan);
            self.advance();
        }
    }

    /// Switches tire motors on (unbounded force) or off (zero force) where they change.
    fn set_tires_on(&mut self, on: [bool; 4]) {
        for (i, &want) in on.iter().enumerate() {
            if want != self.tire_on[i] {
                if let Some(joint) = self.impulse_joints.get_mut(self.joints[i], true) {
                    joint
                        .data
                        .set_motor_max_force(JointAxis::LinZ, if want { f64::MAX } else { 0.0 });
                }
                self.tire_on[i] = want;
            }
        }
    }

    fn snapshot(&self) -> Snapshot {
        let rb = &self.bodies[self.chassis];
        Snapshot {
            chassis_pose: *rb.position(),
            chassis_vel: (rb.linvel(), rb.angvel()),
            tire_poses: self.tires.map(|t| *self.bodies[t].position()),
            step_index: self.step_index,
            road_m: self.road_m,
            road_rate_m_s: self.road_rate_m_s,
            corner_vz_m_s: self.corner_vz_m_s,
            corner_acc_m_s2: self.corner_acc_m_s2,
            chassis_acc: self.chassis_acc,
            centring_offset_m: self.centring_offset_m,
        }
    }

    fn restore(&mut self, s: &Snapshot) {
        let rb = &mut self.bodies[self.chassis];
        rb.set_position(s.chassis_pose, true);
        rb.set_linvel(s.chassis_vel.0, true);
        rb.set_angvel(s.chassis_vel.1, true);
        for (t, pose) in self.tires.iter().zip(&s.tire_poses) {
            self.bodies[*t].set_position(*pose, true);
        }
        self.step_index = s.step_index;
        self.road_m = s.road_m;
        self.road_rate_m_s = s.road_rate_m_s;
        self.corner_vz_m_s = s.corner_vz_m_s;
        self.corner_acc_m_s2 = s.corner_acc_m_s2;
        self.chassis_vel = s.chassis_vel;
        self.chassis_acc = s.chassis_acc;
        self.centring_offset_m = s.centring_offset_m;
    }

    /// One rapier step with the tires as they are.
    fn advance(&mut self) {
        let next = self.step_index + 1;
        let dt = self.config.dt_s;
        let t_next = next as f64 * dt;
        let v = self.machine.speed_m_s;
        let mut road_next = [0.0; 4];
        // Centred damper (crate docs, *Kick-drift* 1): the spring's rest length grows by c h a / (2 k),
        // a the joint's relative acceleration (the corner's over the last step, the road's over this
        // one from its second difference). The tire body itself stays on the road: the damper never
        // sees the shift.
        let centre_gain_s2 = self.machine.c_n_s_m * substep_s(&self.config) / (2.0 * self.machine.k_n_m);
        for (i, &[xw, y]) in self.wheel_xy_m.iter().enumerate() {
            let x = xw + v * t_next;
            let (h, slope) = self.field.height_and_slope(x, y);
            RoadField::record_error(&mut self.field_error, &self.terrain, v, x, y, h, slope);
            road_next[i] = h;
            if self.kick_drift {
                let road_acc_m_s2 = ((h - self.road_m[i]) / dt - self.road_rate_m_s[i]) / dt;
                let offset_m = centre_gain_s2 * (self.corner_acc_m_s2[i] - road_acc_m_s2);
                self.centring_offset_m[i] = offset_m;
                if let Some(joint) = self.impulse_joints.get_mut(self.joints[i], false) {
                    joint.data.motors[JointAxis::LinZ as usize].target_pos = self.rest_target_m[i] + offset_m;
                }
            }
            if let Some(tire) = self.bodies.get_mut(self.tires[i]) {
                tire.set_next_kinematic_translation(Vector::new(x, y, h));
            }
        }
        self.pipeline.step(
            self.gravity,
            &self.params,
            &mut self.islands,
            &mut self.broad_phase,
            &mut self.narrow_phase,
            &mut self.bodies,
            &mut self.colliders,
            &mut self.impulse_joints,
            &mut self.multibody_joints,
            &mut self.soft_bodies,
            &mut self.ccd_solver,
            &(),
            &(),
        );
        self.road_rate_m_s = [0, 1, 2, 3].map(|i| (road_next[i] - self.road_m[i]) / dt);
        self.road_m = road_next;
        self.step_index = next;
        let corner_vz = self.corner_vertical_velocities_m_s();
        self.corner_acc_m_s2 = [0, 1, 2, 3].map(|i| (corner_vz[i] - self.corner_vz_m_s[i]) / dt);
        self.corner_vz_m_s = corner_vz;
        let (lin, ang) = self.chassis_velocities();
        self.chassis_acc = ((lin - self.chassis_vel.0) / dt, (ang - self.chassis_vel.1) / dt);
        self.chassis_vel = (lin, ang);
    }

    fn chassis_velocities(&self) -> (Vector, Vector) {
        let rb = &self.bodies[self.chassis];
        (rb.linvel(), rb.angvel())
    }

    /// Kick-drift start: rapier's velocity after a substep's kick belongs half a substep before the
    /// positions (u_{n-1/2}), so the given q'(0) is shifted back by (h/2) q''(0). q''(0) is measured
    /// by one trial step of rapier from the initial state (its mean acceleration over the step,
    /// O(dt) from q''(0), which leaves an O(h dt) error); the world is then put back at t = 0. Without
    /// this shift the start would carry an O(h) error of (h/2) q''(0) in every velocity.
    fn stagger_initial_velocity(&mut self) {
        let pose0 = *self.bodies[self.chassis].position();
        let (lin0, ang0) = self.chassis_vel;
        let tire_pose0 = self.tires.map(|t| *self.bodies[t].position());
        let (road0, rate0, error0) = (self.road_m, self.road_rate_m_s, self.field_error);
        self.advance();
        let half_h = 0.5 * substep_s(&self.config);
        let (acc_lin, acc_ang) = self.chassis_acc;
        let corner_acc = self.corner_acc_m_s2;
        let rb = &mut self.bodies[self.chassis];
        rb.set_position(pose0, true);
        rb.set_linvel(lin0 - half_h * acc_lin, true);
        rb.set_angvel(ang0 - half_h * acc_ang, true);
        for (i, t) in self.tires.iter().enumerate() {
            self.bodies[*t].set_position(tire_pose0[i], true);
        }
        self.step_index = 0;
        self.road_m = road0;
        self.road_rate_m_s = rate0;
        self.centring_offset_m = [0.0; 4];
        self.field_error = error0;
        self.corner_vz_m_s = self.corner_vertical_velocities_m_s();
        self.corner_acc_m_s2 = corner_acc;
        self.chassis_vel = self.chassis_velocities();
        self.chassis_acc = (acc_lin, acc_ang);
    }

    /// Vertical velocity of each chassis corner, m/s.
    fn corner_vertical_velocities_m_s(&self) -> [f64; 4] {
        let rb = &self.bodies[self.chassis];
        let (r, vz, omega) = (*rb.rotation(), rb.linvel().z, rb.angvel());
        self.wheel_xy_m
            .map(|[x, y]| vz + omega.cross(r * Vector::new(x, y, 0.0)).z)
    }

    /// The centred-damper shift of each motor's target in the last step, m: c h a / (2 k) with a the
    /// corner's vertical acceleration over the step before, in a compensated run (zero otherwise).
    /// The spring acts as if the tire point stood this much higher; the tire body does not move.
    /// Tens of nanometres on the paper's roads.
    pub fn centring_offsets_m(&self) -> [f64; 4] {
        self.centring_offset_m
    }

    /// The force each joint's motor applied in the last substep of the last step, N (its impulse
    /// over h), positive when it pushes the chassis up. Zero before the first step.
    pub fn joint_forces_n(&self) -> [f64; 4] {
        let h = substep_s(&self.config);
        self.joints.map(|j| {
            self.impulse_joints.get(j).map_or(0.0, |joint| {
                JOINT_IMPULSE_SIGN * joint.data.motors[JointAxis::LinZ as usize].impulse / h
            })
        })
    }

    /// The state now.
    pub fn sample(&self) -> TwinSample {
        let rb = &self.bodies[self.chassis];
        let p = rb.translation();
        let r = rb.rotation();
        // Kick-drift: rapier's velocities lag the positions by half a substep; (h/2) times the last
        // step's acceleration brings them to the sample time (second order).
        let lag_s = if self.kick_drift {
            0.5 * substep_s(&self.config)
        } else {
            0.0
        };
        let vel = rb.linvel() + lag_s * self.chassis_acc.0;
        let omega = rb.angvel() + lag_s * self.chassis_acc.1;
        let chassis = BodyPose {
            translation_m: [p.x, p.y, p.z],
            quaternion_xyzw: [r.x, r.y, r.z, r.w],
        };
        let (th1, th2) = chassis.pitch_roll_rad();
        let omega = [omega.x, omega.y, omega.z];
        let (th1d, th2d) = pitch_roll_rates(&chassis, omega);
        let corners_m = chassis.corners_m(&self.machine);
        let mut deflection_m = [0.0; 4];
        let mut deflection_rate_m_s = [0.0; 4];
        let mut tire_force_n = [0.0; 4];
        let mut tire_points_m = [[0.0; 3]; 4];
        let (k, c) = (self.machine.k_n_m, self.machine.c_n_s_m);
        for i in 0..4 {
            let arm = [corners_m[i][0] - p.x, corners_m[i][1] - p.y, corners_m[i][2] - p.z];
            let corner_vz = vel.z + cross(omega, arm)[2];
            deflection_m[i] = corners_m[i][2] - RIDE_HEIGHT_M - self.road_m[i];
            deflection_rate_m_s[i] = corner_vz - self.road_rate_m_s[i];
            tire_force_n[i] = if self.tire_on[i] {
                self.static_load_n[i] - k * deflection_m[i] - c * deflection_rate_m_s[i]
            } else {
                0.0
            };
            // The contact point on the road: the tire body.
            let t = self.bodies[self.tires[i]].translation();
            tire_points_m[i] = [t.x, t.y, t.z];
        }
        TwinSample {
            t_s: self.time_s(),
            q: [p.z - RIDE_HEIGHT_M, th1, th2],
            qd: [vel.z, th1d, th2d],
            road_m: self.road_m,
            road_rate_m_s: self.road_rate_m_s,
            deflection_m,
            deflection_rate_m_s,
            tire_force_n,
            chassis,
            corners_m,
            tire_points_m,
        }
    }
}

/// The state a unilateral step may be taken again from.
struct Snapshot {
    chassis_pose: Pose,
    chassis_vel: (Vector, Vector),
    tire_poses: [Pose; 4],
    step_index: usize,
    road_m: [f64; 4],
    road_rate_m_s: [f64; 4],
    corner_vz_m_s: [f64; 4],
    corner_acc_m_s2: [f64; 4],
    chassis_acc: (Vector, Vector),
    centring_offset_m: [f64; 4],
}

/// Sign that turns the motor's impulse into the force on the chassis, up positive: rapier applies
/// a row's impulse +J to body 1 and -J to body 2 (`joint_velocity_constraint.rs`, `solve`).
const JOINT_IMPULSE_SIGN: f64 = -1.0;

/// Runs the twin for `duration_s` from `initial` (about static equilibrium).
pub fn simulate(
    machine: &Machine,
    terrain: &Terrain,
    initial: InitialState,
    duration_s: f64,
    config: &TwinConfig,
) -> Result<TwinRun, TwinError> {
    let mut twin = Twin::new(machine, terrain, initial, duration_s, config)?;
    let n_steps = twin.n_steps();
    let every = config.sample_every;
    let dt = config.dt_s;
    let capacity = n_steps / every + 1;
    let mut trace = Trace::with_capacity(machine, capacity);
    let mut scene = Scene {
        chassis: Vec::with_capacity(capacity),
        corners_m: Vec::with_capacity(capacity),
        tire_points_m: Vec::with_capacity(capacity),
    };
    // q'' by central differences needs q' one step before and after each sample.
    let mut qd_prev: Option<[f64; 3]> = None;
    let mut pending: Option<(usize, Option<[f64; 3]>, [f64; 3])> = None;
    let diff = |a: [f64; 3], b: [f64; 3], span_s: f64| [0, 1, 2].map(|j| (a[j] - b[j]) / span_s);
    for n in 0..=n_steps {
        if n > 0 {
            twin.step();
        }
        let s = twin.sample();
        if let Some((idx, before, at)) = pending.take() {
            trace.qdd[idx] = match before {
                Some(b) => diff(s.qd, b, 2.0 * dt),
                None => diff(s.qd, at, dt),
            };
        }
        if n % every == 0 {
            let idx = trace.t_s.len();
            trace.t_s.push(s.t_s);
            trace.q.push(s.q);
            trace.qd.push(s.qd);
            trace.qdd.push(match qd_prev {
                Some(b) => diff(s.qd, b, dt),
                None => [0.0; 3],
            });
            trace.road_m.push(s.road_m);
            trace.deflection_m.push(s.deflection_m);
            trace.tire_force_n.push(s.tire_force_n);
            scene.chassis.push(s.chassis);
            scene.corners_m.push(s.corners_m);
            scene.tire_points_m.push(s.tire_points_m);
            if n < n_steps {
                pending = Some((idx, qd_prev, s.qd));
            }
        }
        qd_prev = Some(s.qd);
    }
    Ok(TwinRun {
        trace,
        scene,
        heightfield: twin.field.grid.clone(),
        field_error: twin.field_error(),
    })
}
