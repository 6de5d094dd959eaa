//! The rapier world of a run: [`Twin::new`] builds it from a [`Machine`], a [`Terrain`] and an
//! initial state; its submodules step it (`stepping`: one rapier step with the kick-drift
//! corrections, the bump stops; `unilateral`: which tires may act) and read it back in the paper's
//! terms (`sample`).
//!
//! # The world (frame of the paper: x forward, y left, z up)
//! Per corner: chassis corner -> [suspension joint + wheel body] -> tire joint -> road, the bracket
//! present only for a machine with an axle suspension (`Machine::suspension`, `docs/seven-dof.md`).
//! - **Chassis**: one dynamic body with mass m and principal inertias J2 (roll, about x), J1 (pitch,
//!   about y) and [`yaw_inertia_kg_m2`] (about z; the paper does not need it), centre of mass at
//!   height [`RIDE_HEIGHT_M`] above the road at rest. rapier's body locks hold x, y and yaw; it
//!   heaves, pitches and rolls freely, and travels at v by its initial linear velocity x' = v, which
//!   a locked axis keeps.
//! - **Wheels** (with a suspension): one dynamic body of mass m_u per corner, its rotations locked
//!   (`LockedAxes`: a point mass, as in the model), on a `GenericJoint` from the chassis corner
//!   (anchor (+l1 / -l2, -+l, 0) in the chassis frame, in the plane of the centre of mass as in
//!   eq. 2) to the wheel's centre that locks the two translations across the chassis' z axis
//!   (rapier takes a joint's linear axes in body 1's frame, `JointConstraintHelper::new`): the
//!   wheel slides along the chassis' z axis and follows the corner. At rest the wheel sits at the
//!   corner. The joint's `ForceBased` motor on that axis (`LinZ`) is the suspension spring k_s and
//!   damper c_s; its target -F_i / k_s (F_i the body's static load of the corner) holds the load.
//! - **Bump stops** (`AxleSuspension::travel_m`, when given): the suspension joint's `limits`,
//!   symmetric about the static position, at travel s = -travel_m (bump) and s = +travel_m
//!   (rebound); the joint's coordinate is d = -s and rests at d = 0, so the limits are
//!   [-travel_m, travel_m] in d. rapier's limit is a velocity-level constraint row that becomes
//!   active once the joint is past the limit at the start of a substep (no speculative contact),
//!   with the joint's default softness (10^6 Hz: rigid) and a position correction capped at
//!   rapier's largest corrective velocity: a hard, inelastic stop. Measured (heave of 3 m/s on the
//!   axle-suspension machine, `tests/suspension.rs`): the corner and the wheel close at 1.6 m/s
//!   and move together in the next step (travel rate after / before: 0.08), the joint overruns the
//!   stop by 2.5e-6 m (the bound is the closing speed times one substep). A run that never reaches
//!   the stops is identical to the last bit to one without them. The stop's force is not in the
//!   sampled suspension force (spring, damper, actuator).
//! - **Tires**: for each wheel a kinematic body on the road under the wheel and a lock-free rapier
//!   `GenericJoint` from it (body 1) to the chassis corner, or to the wheel's centre with a
//!   suspension (body 2), with one `ForceBased` motor along world z: the spring measures
//!   d = (corner or wheel) height - road height exactly (eq. 2 is its linearization); its target
//!   RIDE_HEIGHT_M + F_i / k holds the tire's static load F_i (the wheel's weight included). Its
//!   damping is [`motor_damping_n_s_m`](crate::numerics::motor_damping_n_s_m). Linear, or unilateral
//!   ([`TireModel::Unilateral`](crate::TireModel::Unilateral), module `unilateral`).
//! - **Road**: before every step each tire body is moved to the field's height under its wheel at
//!   the end of the step, by a vertical ray cast into the parry3d heightfield ([`RoadField`]).
//! - **Actuators** (optional, [`Twin::set_actuator_n`]), held over each step: with a suspension,
//!   along the chassis' z axis, +u_i on corner i and -u_i on wheel i; without one, in parallel with
//!   tire i between the chassis corner and the road (the limit of a massless wheel), +u_i along
//!   world z at the corner (`add_force_at_point`, reset every step).
//! - **Gravity** is on; the motors' targets hold the static loads, so q is measured about static
//!   equilibrium like the paper's.
//!
//! Three `IntegrationParameters` differ from rapier's defaults, only to skip work this world never
//! needs (the numbers are the same to the last bit). The details (which rapier source does what, the
//! test that pins each point, the solver settings measured and not kept) are in
//! `docs/twin-numerics.md`, *The world* and *Solver settings*.

mod sample;
mod stepping;
mod unilateral;

use rapier3d::math::{Pose, Real, Rotation, Vector};
use rapier3d::prelude::{
    BroadPhaseBvh, CCDSolver, ColliderBuilder, ColliderSet, GenericJointBuilder, ImpulseJointHandle, ImpulseJointSet,
    IntegrationParameters, IslandManager, JointAxesMask, JointAxis, LockedAxes, MassProperties, MotorModel,
    MultibodyJointSet, NarrowPhase, PhysicsPipeline, RigidBodyBuilder, RigidBodyHandle, RigidBodySet, SharedShape,
    SoftBodySet,
};
use ridecheck_machine::{BodyPose, InitialState, Machine, RIDE_HEIGHT_M, Terrain, Wheel};

use crate::angles::omega_for_rates;
use crate::config::TwinConfig;
use crate::error::{TwinError, invalid};
use crate::field::{FieldError, RoadField};
use crate::inputs::check_run;
use crate::motor::{motor_damping_n_s_m, suspension_damping_n_s_m};

pub use sample::{TwinSample, WheelState};
pub use stepping::STOP_ARMING_MARGIN_M;

/// The solver settings of every twin world: the step and substeps of `config`, and settings that
/// only skip work these worlds never need, the same numbers to the last bit, measured on the
/// benchmark's run (`docs/twin-numerics.md`, *Solver settings*).
fn solver_parameters(config: &TwinConfig) -> IntegrationParameters {
    IntegrationParameters {
        dt: config.dt_s,
        num_solver_iterations: config.substeps,
        // No body carries a collider (the field's is fixed): no CCD to do.
        max_ccd_substeps: 0,
        // Scales contact impulses only; joints warm-start only with `warmstart_joints` (off).
        warmstart_coefficient: 0.0,
        // No speed cap: a velocity of 400 m/s would be a blow-up, which the cap would hide.
        normalized_max_linear_velocity: Real::MAX,
        ..IntegrationParameters::default()
    }
}

/// Moment of inertia about the vertical axis given to the chassis, kg m^2: (J1 + J2) / 2. Yaw is
/// locked so any positive value would do; this one makes the inertia isotropic when J1 = J2 (the
/// paper's machine). rapier locks yaw by zeroing the z row and column of the world-frame inverse
/// inertia; for an isotropic inertia that equals the exact constrained dynamics at any attitude.
pub fn yaw_inertia_kg_m2(machine: &Machine) -> f64 {
    0.5 * (machine.j1_pitch_kg_m2 + machine.j2_roll_kg_m2)
}

/// The wheels of a machine with an axle suspension: their bodies, the suspension joints and their
/// settings, and the wheels' velocities and accelerations that the kick-drift repairs use.
struct Wheels {
    bodies: [RigidBodyHandle; 4],
    joints: [ImpulseJointHandle; 4],
    k_s_n_m: [f64; 4],
    c_s_n_s_m: [f64; 4],
    /// The body's static load of each corner (lever rule), N.
    body_load_n: [f64; 4],
    /// Each suspension motor's target without the centred-damper shift: -F_i / k_s, m.
    rest_target_m: [f64; 4],
    /// Each suspension's clearance to its stops, if it has stops, m.
    travel_m: [Option<f64>; 4],
    /// Whether each suspension joint's limit row is in the solver for the coming step.
    stops_armed: [bool; 4],
    /// Wheel velocities now (rapier's), world frame.
    vel: [Vector; 4],
    /// Wheel accelerations over the last step.
    acc: [Vector; 4],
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
    tire_joints: [ImpulseJointHandle; 4],
    /// The wheels and suspension joints (a machine with an axle suspension), or none.
    wheels: Option<Wheels>,
    field: RoadField,
    field_error: FieldError,
    wheel_xy_m: [[f64; 2]; 4],
    /// The static load of each tire, N: the corner's share of the body, plus m_u g with a wheel.
    tire_load_n: [f64; 4],
    /// Each tire motor's target without the centred-damper shift: RIDE_HEIGHT_M + F_i / k, m.
    tire_rest_target_m: [f64; 4],
    road_m: [f64; 4],
    road_rate_m_s: [f64; 4],
    /// Whether each tire's motor acted during the last step (always true for linear tires).
    tire_on: [bool; 4],
    /// Compensated runs: the solver is kick-drift (symplectic Euler), see [`Twin::new`].
    kick_drift: bool,
    /// Without wheels: the vertical velocity of each chassis corner now (rapier's), m/s.
    corner_vz_m_s: [f64; 4],
    /// Without wheels: the estimated vertical acceleration of each corner over the last step, m/s^2.
    corner_acc_m_s2: [f64; 4],
    /// Estimated chassis accelerations over the last step: linear and angular, world frame.
    chassis_acc: (Vector, Vector),
    /// Chassis velocities now (rapier's): linear and angular.
    chassis_vel: (Vector, Vector),
    /// Centred-damper shift of each tire motor's target (the spring's rest length) in the last step, m.
    centring_offset_m: [f64; 4],
    /// Actuator forces held over the coming steps, N ([`Twin::set_actuator_n`]).
    actuator_n: [f64; 4],
    /// The forces of the step before (the jump's half-substep repair of a compensated run).
    actuator_prev_n: [f64; 4],
    /// Whether the bodies carry user forces from the last step (to be reset).
    forces_on: bool,
}

impl Twin {
    /// Builds the world for a run of `duration_s` (checks every input first), with no actuator force.
    /// A machine with an axle suspension starts from the body's and the wheels' state of `initial`
    /// (`InitialState::wheel_q_m`, `wheel_qd_m_s`: by default every wheel at rest in its static
    /// position), as the analytic model reads an [`InitialState`].
    pub fn new(
        machine: &Machine,
        terrain: &Terrain,
        initial: InitialState,
        duration_s: f64,
        config: &TwinConfig,
    ) -> Result<Twin, TwinError> {
        Self::with_actuator(machine, terrain, initial, duration_s, config, [0.0; 4])
    }

    /// As [`Twin::new`], with actuator forces `actuator_n` (N, wheel order) held over the first
    /// steps (until [`Twin::set_actuator_n`]): they drive the trial step a compensated world takes
    /// here (item 2 of `stepping`), so a closed loop computes them from the initial state before
    /// the world exists. Zero forces are never applied: the run is [`Twin::new`]'s to the bit.
    pub fn with_actuator(
        machine: &Machine,
        terrain: &Terrain,
        initial: InitialState,
        duration_s: f64,
        config: &TwinConfig,
        actuator_n: [f64; 4],
    ) -> Result<Twin, TwinError> {
        check_run(machine, terrain, &initial, duration_s, config)?;
        if actuator_n.iter().any(|u| !u.is_finite()) {
            return Err(invalid(
                "actuator",
                format!("forces must be finite, found {actuator_n:?}"),
            ));
        }
        let field = RoadField::build(
            machine,
            terrain,
            duration_s,
            config.heightfield_cell_m,
            config.max_field_samples,
        )?;
        let n_steps = ((duration_s / config.dt_s).round() as usize).max(1);
        let params = solver_parameters(config);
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
        let [z0, th1_0, th2_0] = initial.q;
        let pose0 = BodyPose::from_q(0.0, [z0, th1_0, th2_0 + config.roll_seed_rad]);
        let [qx, qy, qz, qw] = pose0.quaternion_xyzw;
        let rotation = Rotation::from_xyzw(qx, qy, qz, qw);
        let omega0 = Vector::from(omega_for_rates(&pose0, initial.qd[1], initial.qd[2]));
        let chassis_lin0 = Vector::new(v, 0.0, initial.qd[0]);
        let chassis_p0 = Vector::from(pose0.translation_m);
        let chassis = bodies.insert(
            RigidBodyBuilder::dynamic()
                .pose(Pose::from_parts(chassis_p0, rotation))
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
                .linvel(chassis_lin0)
                .angvel(omega0)
                .gyroscopic_forces_enabled(false)
                .can_sleep(false)
                .build(),
        );

        // Per corner: [suspension joint + wheel body], then the tire body and its joint.
        let tire_damping = motor_damping_n_s_m(machine, config);
        let body_load_n = machine.static_loads_n();
        let axis = rotation * Vector::Z;
        let mut wheel_xy_m = [[0.0; 2]; 4];
        let mut road_m = [0.0; 4];
        let mut road_rate_m_s = [0.0; 4];
        let mut tire_load_n = [0.0; 4];
        let mut tire_rest_target_m = [0.0; 4];
        let mut wheel_parts = [None; 4];
        let mut tires = [RigidBodyHandle::invalid(); 4];
        let mut tire_joints = [ImpulseJointHandle::invalid(); 4];
        let mut field_error = FieldError::default();
        for w in Wheel::ALL {
            let i = w.index();
            let (x, y) = (machine.wheel_x_m(w), machine.wheel_y_m(w));
            wheel_xy_m[i] = [x, y];
            // Body 2 of the tire joint: the wheel, or the chassis corner.
            let (top, top_anchor, m_u) = match &machine.suspension {
                Some(suspension) => {
                    let axle = suspension.of(w);
                    // The wheel on the corner's axis at height RIDE_HEIGHT_M + z_w(0), with vertical
                    // velocity z_w'(0).
                    let corner = chassis_p0 + rotation * Vector::new(x, y, 0.0);
                    let slide_m = (RIDE_HEIGHT_M + initial.wheel_q_m[i] - corner.z) / axis.z;
                    let p_wheel = corner + axis * slide_m;
                    let follow = chassis_lin0 + omega0.cross(p_wheel - chassis_p0);
                    let slide_rate = (initial.wheel_qd_m_s[i] - follow.z) / axis.z;
                    let wheel = bodies.insert(
                        RigidBodyBuilder::dynamic()
                            .pose(Pose::from_parts(p_wheel, rotation))
                            .additional_mass_properties(MassProperties::new(Vector::ZERO, axle.m_u_kg, Vector::ZERO))
                            .linvel(follow + axis * slide_rate)
                            .locked_axes(LockedAxes::ROTATION_LOCKED)
                            .gyroscopic_forces_enabled(false)
                            .can_sleep(false)
                            .build(),
                    );
                    // Suspension: joint coordinate d = wheel - corner along the chassis' z; the
                    // target -F_i / k_s pushes the wheel down and the corner up by the body's load.
                    let rest_target_m = -body_load_n[i] / axle.k_s_n_m;
                    let mut joint = GenericJointBuilder::new(JointAxesMask::LIN_X | JointAxesMask::LIN_Y)
                        .local_anchor1(Vector::new(x, y, 0.0))
                        .local_anchor2(Vector::ZERO)
                        .set_motor(
                            JointAxis::LinZ,
                            rest_target_m,
                            0.0,
                            axle.k_s_n_m,
                            suspension_damping_n_s_m(axle.k_s_n_m, axle.c_s_n_s_m, config),
                        )
                        .motor_model(JointAxis::LinZ, MotorModel::ForceBased);
                    if let Some(travel_m) = axle.travel_m {
                        // The bump stops: s = -d, so s = -travel (bump) is d = +travel and
                        // s = +travel (rebound) is d = -travel, about the joint's rest d = 0 (the
                        // motor's target is the spring's unloaded length, not where it rests).
                        // Armed only near the stop (`stepping`, `Twin::arm_stops`).
                        joint = joint.limits(JointAxis::LinZ, [-travel_m, travel_m]);
                        joint.0.limit_axes = JointAxesMask::empty();
                    }
                    let joint = impulse_joints.insert(chassis, wheel, joint.build(), true);
                    wheel_parts[i] = Some((wheel, joint, *axle, rest_target_m));
                    (wheel, Vector::ZERO, Some(axle.m_u_kg))
                }
                None => (chassis, Vector::new(x, y, 0.0), None),
            };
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
            tire_load_n[i] = match m_u {
                Some(m_u) => body_load_n[i] + m_u * machine.g_m_s2,
                None => body_load_n[i],
            };
            // Motor law F = k (target - d) - c_m d' along the tire frame's z (world z), d = height
            // of body 2 above the tire point; the target holds the static load.
            tire_rest_target_m[i] = RIDE_HEIGHT_M + tire_load_n[i] / machine.k_n_m;
            let joint = GenericJointBuilder::new(JointAxesMask::empty())
                .local_anchor1(Vector::ZERO)
                .local_anchor2(top_anchor)
                .set_motor(JointAxis::LinZ, tire_rest_target_m[i], 0.0, machine.k_n_m, tire_damping)
                .motor_model(JointAxis::LinZ, MotorModel::ForceBased)
                .build();
            tire_joints[i] = impulse_joints.insert(tire, top, joint, true);
            tires[i] = tire;
        }
        let wheels = machine.suspension.map(|_| {
            let part = |i: usize| wheel_parts[i].expect("a wheel at every corner of a suspended machine");
            Wheels {
                bodies: std::array::from_fn(|i| part(i).0),
                joints: std::array::from_fn(|i| part(i).1),
                k_s_n_m: std::array::from_fn(|i| part(i).2.k_s_n_m),
                c_s_n_s_m: std::array::from_fn(|i| part(i).2.c_s_n_s_m),
                body_load_n,
                rest_target_m: std::array::from_fn(|i| part(i).3),
                travel_m: std::array::from_fn(|i| part(i).2.travel_m),
                stops_armed: [false; 4],
                vel: [Vector::ZERO; 4],
                acc: [Vector::ZERO; 4],
            }
        });

        let mut twin = Twin {
            machine: machine.clone(),
            terrain: terrain.clone(),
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
            tires,
            tire_joints,
            wheels,
            field,
            field_error,
            wheel_xy_m,
            tire_load_n,
            tire_rest_target_m,
            road_m,
            road_rate_m_s,
            tire_on: [true; 4],
            kick_drift: config.compensate_damping,
            corner_vz_m_s: [0.0; 4],
            corner_acc_m_s2: [0.0; 4],
            chassis_acc: (Vector::ZERO, Vector::ZERO),
            chassis_vel: (Vector::ZERO, Vector::ZERO),
            centring_offset_m: [0.0; 4],
            actuator_n,
            actuator_prev_n: actuator_n,
            forces_on: false,
        };
        twin.read_velocities();
        if twin.kick_drift {
            twin.stagger_initial_velocity();
        }
        Ok(twin)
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

    /// Whether the world has wheels on an axle suspension.
    pub fn has_wheels(&self) -> bool {
        self.wheels.is_some()
    }

    /// Sets the actuator forces u_i (N, wheel order) held over the coming steps, positive pushing
    /// corner i up: with a suspension along the chassis' z axis, +u_i on corner i and -u_i on
    /// wheel i; without one +u_i along world z at corner i (where tire joint i attaches), in
    /// parallel with the tire (the limit of a massless wheel; the road's reaction -u_i goes to the
    /// ground). With unilateral tires it acts whether or not its tire touches the road (an ideal
    /// force, as the linear model has it).
    pub fn set_actuator_n(&mut self, actuator_n: [f64; 4]) {
        self.actuator_n = actuator_n;
    }

    /// The actuator forces held now, N.
    pub fn actuator_n(&self) -> [f64; 4] {
        self.actuator_n
    }

    /// The road field of the world.
    pub fn field(&self) -> &RoadField {
        &self.field
    }

    /// The field's error along the wheel paths at the points visited so far.
    pub fn field_error(&self) -> FieldError {
        self.field_error
    }

    /// The settings of the run.
    pub(crate) fn config(&self) -> &TwinConfig {
        &self.config
    }
}
