//! The rapier world of a run: [`Twin::new`] builds it from a [`Machine`], a [`Terrain`] and an
//! initial state; its submodules step it (`stepping`: one rapier step with the kick-drift
//! corrections; `unilateral`: which tires may act) and read it back in the paper's terms (`sample`).
//!
//! # The world (frame of the paper: x forward, y left, z up)
//! - **Chassis**: one dynamic body with mass m and principal inertias J2 (roll, about x), J1 (pitch,
//!   about y) and [`yaw_inertia_kg_m2`] (about z; the paper does not need it), centre of mass at
//!   height [`RIDE_HEIGHT_M`] above the road at rest. rapier's body locks hold x, y and yaw; it
//!   heaves, pitches and rolls freely, and travels at v by its initial linear velocity x' = v, which
//!   a locked axis keeps.
//! - **Tires**: for each wheel a kinematic body on the road under the wheel and a rapier
//!   `GenericJoint` from it (body 1) to the chassis corner (body 2, at (+l1 / -l2, -+l, 0) in the
//!   chassis frame, in the plane of the centre of mass as in eq. 2), with one `ForceBased` motor
//!   along world z: the spring measures d = corner height - road height exactly (eq. 2 is its
//!   linearization). Its damping is [`motor_damping_n_s_m`](crate::motor_damping_n_s_m).
//! - **Road**: before every step each tire body is moved to the field's height under its wheel at
//!   the end of the step, by a vertical ray cast into the parry3d heightfield ([`RoadField`]).
//! - **Actuators** (optional, [`Twin::set_actuator_n`]): u_i in parallel with tire i, between the
//!   chassis corner and the road (the limit of a massless wheel), +u_i along world z at the corner
//!   where tire joint i attaches (`add_force_at_point`, reset every step), held over each step.
//! - **Gravity** is on; each motor's target RIDE_HEIGHT_M + F_i / k holds the static load F_i, so
//!   q is measured about static equilibrium like the paper's.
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
use crate::motor::motor_damping_n_s_m;

pub use sample::TwinSample;

/// The solver settings of every twin world: the step and substeps of `config`, and settings that
/// only skip work these worlds never need, the same numbers to the last bit, measured on the
/// benchmark's run (`docs/twin-numerics.md`, *Solver settings*).
pub(crate) fn solver_parameters(config: &TwinConfig) -> IntegrationParameters {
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

/// The road of a twin world: the field as a fixed collider (nothing collides with it; the tires
/// read it).
pub(crate) fn insert_road_collider(colliders: &mut ColliderSet, field: &RoadField) {
    colliders.insert(
        ColliderBuilder::new(SharedShape::new(field.shape.clone()))
            .position(field.world_pose())
            .build(),
    );
}

/// Moment of inertia about the vertical axis given to the chassis, kg m^2: (J1 + J2) / 2. Yaw is
/// locked so any positive value would do; this one makes the inertia isotropic when J1 = J2 (the
/// paper's machine). rapier locks yaw by zeroing the z row and column of the world-frame inverse
/// inertia; for an isotropic inertia that equals the exact constrained dynamics at any attitude.
pub fn yaw_inertia_kg_m2(machine: &Machine) -> f64 {
    0.5 * (machine.j1_pitch_kg_m2 + machine.j2_roll_kg_m2)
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
    field_error: FieldError,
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
    /// Actuator forces held over the coming steps, N ([`Twin::set_actuator_n`]).
    actuator_n: [f64; 4],
    /// The forces of the step before (the jump's half-substep repair of a compensated run).
    actuator_prev_n: [f64; 4],
    /// Whether the chassis carries user forces from the last step (to be reset).
    forces_on: bool,
}

impl Twin {
    /// Builds the world for a run of `duration_s` (checks every input first), with no actuator force.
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
    /// the world exists. The actuator acts in parallel with each tire, between the chassis corner
    /// and the road (the limit of a massless wheel): +u_i along world z at the corner where tire
    /// joint i attaches. Zero forces are never applied: the run is [`Twin::new`]'s to the bit.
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
        )
        .map_err(|reason| invalid("heightfield_cell_m", reason))?;
        let n_steps = ((duration_s / config.dt_s).round() as usize).max(1);

        let params = solver_parameters(config);

        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();
        let mut impulse_joints = ImpulseJointSet::new();

        insert_road_collider(&mut colliders, &field);

        // The chassis at q(0), q'(0).
        let v = machine.speed_m_s;
        let [z0, th1_0, th2_0] = initial.q;
        let pose0 = BodyPose::from_q(0.0, [z0, th1_0, th2_0 + config.roll_seed_rad]);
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
        let mut field_error = FieldError::default();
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
            actuator_n,
            actuator_prev_n: actuator_n,
            forces_on: false,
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

    /// Sets the actuator forces u_i (N, wheel order) held over the coming steps: +u_i along world z
    /// on the chassis at corner i (where tire joint i attaches), positive pushing the corner up and
    /// away from the road, in parallel with the tire (the 3-DOF machine's actuator, the limit of a
    /// massless wheel; the road's reaction -u_i goes to the ground). With unilateral tires it acts
    /// whether or not its tire touches the road (an ideal force, as the linear model has it).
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
}
