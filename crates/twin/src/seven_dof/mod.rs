//! The 7-DOF twin: the paper's chassis on an axle suspension (`Machine::suspension`), four dynamic
//! wheel bodies between the chassis corners and the road, stepped by rapier.
//!
//! # The world (frame of the paper: x forward, y left, z up)
//! - **Chassis**: the 3-DOF twin's body (x, y and yaw locked by `LockedAxes`, travelling at v), with
//!   the machine's inertias J1, J2.
//! - **Wheels**: one dynamic body of mass m_u per corner, its rotations locked (`LockedAxes`: a point
//!   mass, as in the model), on a `GenericJoint` from the chassis corner (anchor (+l1 / -l2, -+l, 0)
//!   in the chassis frame, in the plane of the centre of mass as in eq. 2) to the wheel's centre
//!   that locks the two translations across the chassis' z axis (rapier takes a joint's linear axes
//!   in body 1's frame, `JointConstraintHelper::new`): the wheel slides along the chassis' z axis and
//!   follows the chassis' corner. At rest the wheel sits at the corner. The joint's `ForceBased`
//!   motor on that axis (`LinZ`) is
//!   the suspension spring k_s and damper c_s; its target -F_i / k_s (F_i the body's static load of
//!   the corner) holds the static load.
//! - **Tires**: as in the 3-DOF twin, a kinematic body on the road under each wheel and a lock-free
//!   joint with one `ForceBased` motor along world z, now to the wheel's centre; its target
//!   RIDE_HEIGHT_M + (F_i + m_u g) / k holds the wheel's static load. Linear, or unilateral
//!   (`TireModel::Unilateral`: the tire only pushes on its wheel and the wheel can leave the road;
//!   the 3-DOF twin's scheme, module `unilateral`).
//! - **Bump stops** (`AxleSuspension::travel_m`, when given): the suspension joint's `limits`,
//!   symmetric about the static position, at travel s = -travel_m (bump) and s = +travel_m
//!   (rebound); the joint's coordinate is d = -s and rests at d = 0 (the motor's target -F_i / k_s
//!   is the spring's unloaded length, not where the joint rests), so the limits are
//!   [-travel_m, travel_m] in d. rapier's limit is a velocity-level constraint row that becomes
//!   active once the joint is past the limit at the start of a substep (no speculative contact),
//!   with the joint's default softness (10^6 Hz: rigid) and a position correction capped at
//!   rapier's largest corrective velocity: a hard, inelastic stop. Measured (heave of 3 m/s on the
//!   axle-suspension machine, `tests/seven_dof_run.rs`): the corner and the wheel close at 1.6 m/s
//!   and move together in the next step (travel rate after / before: 0.08, the spring parting
//!   them), the joint overruns the stop by 2.5e-6 m (the bound is the closing speed times one
//!   substep). A run that never reaches the stops is identical to the last bit to one without
//!   them. The stop's force is not in the sampled suspension force (spring, damper, actuator).
//! - **Actuators** (optional): u_i, held over each step at its value at the step's start, applied
//!   along the chassis' z axis, +u_i on the corner and -u_i on the wheel (`add_force_at_point`,
//!   `add_force`; the forces are reset every step).
//!
//! Both motors are solved implicitly by rapier in each substep h (the damper seen is c + k h). A
//! compensated run (`TwinConfig::compensate_damping`) gives every motor the damping c - k h and
//! repairs the half-substep lag of kick-drift as the 3-DOF twin does (`docs/twin-numerics.md`,
//! *Numerical damping of the joints, and its compensation*): each motor's target is raised by
//! c h a / (2 k) with a the joint's relative acceleration over the last step (item 1), the initial
//! velocities of the chassis and the wheels are shifted by -(h/2) q''(0) from a trial step (item 2),
//! and samples add (h/2) times the last step's acceleration to every velocity (item 3).
//!
//! A held actuator force that jumps by du at t_n would, under kick-drift, act half a substep early;
//! the step in which it changes carries the impulse (u - du h / (2 dt)) dt instead (the same repair
//! as a kink of the road gets in the 3-DOF twin).
//!
//! # Measured (against the exact 7-DOF model, `tests/twin7_vs_model.rs` at the repository root)
//! On the axle-suspension machine file, error over peak per coordinate, 4 substeps:
//!
//! | case | dt 1e-3 | 3e-4 | 1e-4 | 3e-5 |
//! |---|---|---|---|---|
//! | heave and hop vibration, motor damping c (the engine adds k h) | 4.5e-2 | 1.4e-2 | 4.7e-3 | 1.4e-3 |
//! | the same, compensated (c - k h and the three repairs) | 9.7e-4 | 8.8e-5 | 9.8e-6 | 8.9e-7 |
//!
//! (worst of z and the four wheels): first order without compensation, second order with it. The
//! suspension's centred damper (item 1 on the suspension motor) is what makes it second order:
//! without it (c - k h and the other repairs) the error is 6.3e-3 at 1e-3 s and 1.8e-3 at 3e-4 s,
//! first order (measured once by switching it off). With
//! rotation the twin's exact geometry shows and does not move with the step: free vibration from the
//! velocities of Fig. 2, 4.5e-4 (roll); the paper's 0.2 m bump under the front-right wheel,
//! 3.1e-3 (front-left wheel), 2.3e-3 (heave); these differences grow with the amplitude (0.02 m bump:
//! 3.1e-4 heave). A likely part (an estimate, not separated by a test): the suspension's static
//! preload, whose sag (0.107 m) is 27 times the tire's, acts along the chassis' tilted z axis, and
//! its terms of second order in the angles are of relative size (sag / l) th beside the linear
//! model's. At rest the Gauss-Seidel sweep over the joints leaves a drift of 1e-7 rad in pitch
//! (falling as h^2).
//!
//! Cost (`examples/seven_dof_steps.rs`, one core): 5.6e4 to 5.9e4 steps/s at the default step
//! (1e-4 s, 4 substeps), 9.3e4 with 2 substeps (heave and hop error 2.2e-5, free vibration 4.6e-4)
//! and 1.3e5 with 1 (1.0e-4 and 1.7e-3, the rest drift in pitch grown to 1.6e-6 rad); rapier's joint
//! rows take most of it. Since the wheels became point masses (rotations locked) on joints that lock
//! only the two translations across the strut, with the stop rows armed only near a stop
//! ([`STOP_ARMING_MARGIN_M`]), 6.1e4 steps/s at 4 substeps and 1.0e5 at 2 (the same errors to three
//! digits on every scenario of the axle-suspension machine). Turning off rapier's
//! stabilization sweep (`num_internal_stabilization_iterations = 0`) saves 5 % and makes the errors
//! 10^3 times larger.
//!
//! [`simulate`](crate::simulate) runs this twin for any machine with a suspension, from the body's
//! initial state and the wheels' (`InitialState::wheel_q_m`, `wheel_qd_m_s`; by default at rest in
//! their static position, [`SevenDofInitial::with_wheels_at_rest`]), and returns the general trace; the seat is read
//! from the chassis as in the 3-DOF twin.
//!
//! Modules: `check` refuses impossible runs (the 3-DOF twin's checks, a machine without a
//! suspension, the step limit from [`seven_dof_p_max_bound_rad_s`], which `check_run` makes for
//! every machine with a suspension), `world` builds and steps the world ([`SevenDofTwin`]),
//! `unilateral` decides which tires act, `sample` reads it back ([`SevenDofSample`]), `simulate`
//! collects a run by the one loop of `simulate` into a `TwinRun` or a
//! [`SevenDofTrace`](ridecheck_machine::SevenDofTrace) ([`simulate_seven_dof`]).

pub(crate) mod check;
mod sample;
mod simulate;
mod unilateral;
mod world;

pub use check::seven_dof_p_max_bound_rad_s;
use ridecheck_machine::InitialState;
pub use sample::SevenDofSample;
pub(crate) use simulate::{run_seven_dof, run_seven_dof_closed_loop};
pub use simulate::{simulate_seven_dof, simulate_seven_dof_closed_loop};
pub use world::{STOP_ARMING_MARGIN_M, SevenDofTwin, suspension_damping_n_s_m};

/// Actuator forces u_i (N, wheel order) as a function of time: each is held over a step at its
/// value at the step's start.
pub type Actuator<'a> = &'a dyn Fn(f64) -> [f64; 4];

/// The initial state of a 7-DOF run about the static equilibrium on a flat road:
/// q = (z, th1, th2, z_fd, z_fs, z_sd, z_ss) (m, rad, then the wheels' heights in m) and q'.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SevenDofInitial {
    /// q(0).
    pub q: [f64; 7],
    /// q'(0).
    pub qd: [f64; 7],
}

impl SevenDofInitial {
    /// At rest in the static equilibrium.
    pub const REST: SevenDofInitial = SevenDofInitial {
        q: [0.0; 7],
        qd: [0.0; 7],
    };

    /// The body's and the wheels' state of `initial` (`InitialState::wheel_q_m`, `wheel_qd_m_s`;
    /// zero: every wheel at rest in its static position): how [`simulate`](crate::simulate) (and
    /// the analytic 7-DOF model) read an [`InitialState`] for a machine with an axle suspension.
    pub fn with_wheels_at_rest(initial: InitialState) -> SevenDofInitial {
        let [z, th1, th2] = initial.q;
        let [zd, th1d, th2d] = initial.qd;
        let [a, b, c, d] = initial.wheel_q_m;
        let [ad, bd, cd, dd] = initial.wheel_qd_m_s;
        SevenDofInitial {
            q: [z, th1, th2, a, b, c, d],
            qd: [zd, th1d, th2d, ad, bd, cd, dd],
        }
    }
}
