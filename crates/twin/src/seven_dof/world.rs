//! The rapier world of a 7-DOF run ([`SevenDofTwin`]): built from a machine with a suspension, stepped
//! one step at a time with the kick-drift corrections of a compensated run (see the module docs of
//! `seven_dof`).

use rapier3d::math::{Pose, Rotation, Vector};
use rapier3d::prelude::{
    BroadPhaseBvh, CCDSolver, ColliderSet, GenericJointBuilder, ImpulseJointHandle, ImpulseJointSet,
    IntegrationParameters, IslandManager, JointAxesMask, JointAxis, LockedAxes, MassProperties, MotorModel,
    MultibodyJointSet, NarrowPhase, PhysicsPipeline, RigidBodyBuilder, RigidBodyHandle, RigidBodySet, SoftBodySet,
};
use ridecheck_machine::{BodyPose, Machine, RIDE_HEIGHT_M, Terrain, Wheel};

use super::SevenDofInitial;
use super::check::check_seven_dof_run;
use crate::angles::omega_for_rates;
use crate::config::TireModel;
use crate::config::TwinConfig;
use crate::error::{TwinError, invalid};
use crate::field::{FieldError, RoadField};
use crate::motor::{MIN_IMPLICIT_DAMPING_N_S_M, motor_damping_n_s_m};
use crate::world::{insert_road_collider, solver_parameters, yaw_inertia_kg_m2};

/// Margin of the bump stops' arming, m ([`SevenDofTwin::arm_stops`]): what the joint's coordinate
/// may move in one step beyond 2 |d'| dt, 1 mm, which would take a relative acceleration of
/// 2e5 m/s^2 at dt = 1e-4 s (the 0.2 m bump gives some 10^2).
pub const STOP_ARMING_MARGIN_M: f64 = 1e-3;

/// The rapier world of a 7-DOF run, stepped by [`SevenDofTwin::step`].
pub struct SevenDofTwin {
    pub(super) machine: Machine,
    terrain: Terrain,
    pub(super) config: TwinConfig,
    n_steps: usize,
    pub(super) step_index: usize,
    gravity: Vector,
    params: IntegrationParameters,
    pipeline: PhysicsPipeline,
    islands: IslandManager,
    broad_phase: BroadPhaseBvh,
    narrow_phase: NarrowPhase,
    pub(super) bodies: RigidBodySet,
    colliders: ColliderSet,
    pub(super) impulse_joints: ImpulseJointSet,
    multibody_joints: MultibodyJointSet,
    soft_bodies: SoftBodySet,
    ccd_solver: CCDSolver,
    pub(super) chassis: RigidBodyHandle,
    pub(super) wheels: [RigidBodyHandle; 4],
    pub(super) tires: [RigidBodyHandle; 4],
    pub(super) tire_joints: [ImpulseJointHandle; 4],
    suspension_joints: [ImpulseJointHandle; 4],
    /// Each suspension's clearance to its stops, if it has stops, m.
    travel_m: [Option<f64>; 4],
    /// Whether each suspension joint's limit row is in the solver for the coming step.
    stops_armed: [bool; 4],
    pub(super) field: RoadField,
    field_error: FieldError,
    /// Whether each tire's motor acted during the last step (always true for linear tires).
    pub(super) tire_on: [bool; 4],
    pub(super) wheel_xy_m: [[f64; 2]; 4],
    pub(super) k_s_n_m: [f64; 4],
    pub(super) c_s_n_s_m: [f64; 4],
    /// The body's static load of each corner (lever rule), N.
    pub(super) body_load_n: [f64; 4],
    /// The static load of each tire: body load + m_u g, N.
    pub(super) tire_load_n: [f64; 4],
    tire_rest_target_m: [f64; 4],
    suspension_rest_target_m: [f64; 4],
    pub(super) road_m: [f64; 4],
    pub(super) road_rate_m_s: [f64; 4],
    pub(super) kick_drift: bool,
    /// Chassis velocities now (rapier's): linear and angular, world frame.
    pub(super) chassis_vel: (Vector, Vector),
    /// Chassis accelerations over the last step: linear and angular.
    pub(super) chassis_acc: (Vector, Vector),
    /// Wheel velocities now (rapier's), world frame.
    pub(super) wheel_vel: [Vector; 4],
    /// Wheel accelerations over the last step.
    pub(super) wheel_acc: [Vector; 4],
    /// Actuator forces applied in the coming steps, N.
    pub(super) actuator_n: [f64; 4],
    /// Actuator forces of the last step (nominal), N.
    pub(super) actuator_prev_n: [f64; 4],
    /// Whether user forces were added to the bodies (and must be reset).
    pub(super) forces_on: bool,
}

/// The first four entries of `v` as an array.
fn four<T: Copy>(v: Vec<T>) -> [T; 4] {
    [v[0], v[1], v[2], v[3]]
}

/// The suspension motor's damping, N s/m: c_s - k_s h when compensating, c_s otherwise, with the
/// implicit damping kept at or above [`MIN_IMPLICIT_DAMPING_N_S_M`] (as the tire's,
/// [`motor_damping_n_s_m`]).
pub fn suspension_damping_n_s_m(k_s: f64, c_s: f64, config: &TwinConfig) -> f64 {
    let kh = k_s * config.substep_s();
    let c = if config.compensate_damping { c_s - kh } else { c_s };
    c.max(MIN_IMPLICIT_DAMPING_N_S_M - kh)
}

impl SevenDofTwin {
    /// Builds the world for a run of `duration_s` from `initial` (checks every input first);
    /// `actuator_n` are the forces of the first step (they drive the trial step of a compensated
    /// run, see the module docs).
    pub fn new(
        machine: &Machine,
        terrain: &Terrain,
        initial: SevenDofInitial,
        duration_s: f64,
        config: &TwinConfig,
        actuator_n: [f64; 4],
    ) -> Result<SevenDofTwin, TwinError> {
        let suspension = check_seven_dof_run(machine, terrain, &initial, duration_s, config)?;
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

        let m_u = Wheel::ALL.map(|w| suspension.of(w).m_u_kg);
        let v = machine.speed_m_s;
        let pose0 = BodyPose::from_q(0.0, [initial.q[0], initial.q[1], initial.q[2] + config.roll_seed_rad]);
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

        let tire_damping = motor_damping_n_s_m(machine, config);
        let body_load_n = machine.static_loads_n();
        let axis = rotation * Vector::Z;
        let mut wheel_xy_m = [[0.0; 2]; 4];
        let mut road_m = [0.0; 4];
        let mut road_rate_m_s = [0.0; 4];
        let mut tire_load_n = [0.0; 4];
        let mut tire_rest_target_m = [0.0; 4];
        let mut suspension_rest_target_m = [0.0; 4];
        let mut travel_m = [None; 4];
        let (mut k_s_n_m, mut c_s_n_s_m) = ([0.0; 4], [0.0; 4]);
        let (mut wheels, mut tires, mut tire_joints, mut suspension_joints) = (vec![], vec![], vec![], vec![]);
        let mut field_error = FieldError::default();
        for w in Wheel::ALL {
            let i = w.index();
            let axle = suspension.of(w);
            let (x, y) = (machine.wheel_x_m(w), machine.wheel_y_m(w));
            wheel_xy_m[i] = [x, y];
            k_s_n_m[i] = axle.k_s_n_m;
            c_s_n_s_m[i] = axle.c_s_n_s_m;
            // The wheel on the corner's axis at height RIDE_HEIGHT_M + z_w(0), with vertical velocity z_w'(0).
            let corner = chassis_p0 + rotation * Vector::new(x, y, 0.0);
            let slide_m = (RIDE_HEIGHT_M + initial.q[3 + i] - corner.z) / axis.z;
            let p_wheel = corner + axis * slide_m;
            let follow = chassis_lin0 + omega0.cross(p_wheel - chassis_p0);
            let slide_rate = (initial.qd[3 + i] - follow.z) / axis.z;
            let wheel = bodies.insert(
                RigidBodyBuilder::dynamic()
                    .pose(Pose::from_parts(p_wheel, rotation))
                    .additional_mass_properties(MassProperties::new(Vector::ZERO, m_u[i], Vector::ZERO))
                    .linvel(follow + axis * slide_rate)
                    .locked_axes(LockedAxes::ROTATION_LOCKED)
                    .gyroscopic_forces_enabled(false)
                    .can_sleep(false)
                    .build(),
            );
            // Suspension: joint coordinate d = wheel - corner along the chassis' z; the target
            // -F_i / k_s pushes the wheel down and the corner up by the body's static load.
            suspension_rest_target_m[i] = -body_load_n[i] / axle.k_s_n_m;
            let mut joint = GenericJointBuilder::new(JointAxesMask::LIN_X | JointAxesMask::LIN_Y)
                .local_anchor1(Vector::new(x, y, 0.0))
                .local_anchor2(Vector::ZERO)
                .set_motor(
                    JointAxis::LinZ,
                    suspension_rest_target_m[i],
                    0.0,
                    axle.k_s_n_m,
                    suspension_damping_n_s_m(axle.k_s_n_m, axle.c_s_n_s_m, config),
                )
                .motor_model(JointAxis::LinZ, MotorModel::ForceBased);
            if let Some(travel_m) = axle.travel_m {
                // The bump stops: s = -d, so s = -travel (bump) is d = +travel and s = +travel
                // (rebound) is d = -travel, about the joint's position at rest, d = 0 (the wheel at
                // the corner; the motor's target -F_i / k_s is the spring's unloaded length, not
                // where the joint rests).
                // Armed only near the stop ([`SevenDofTwin::arm_stops`]).
                joint = joint.limits(JointAxis::LinZ, [-travel_m, travel_m]);
                joint.0.limit_axes = JointAxesMask::empty();
            }
            travel_m[i] = axle.travel_m;
            let joint = joint.build();
            suspension_joints.push(impulse_joints.insert(chassis, wheel, joint, true));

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
            tire_load_n[i] = body_load_n[i] + m_u[i] * machine.g_m_s2;
            tire_rest_target_m[i] = RIDE_HEIGHT_M + tire_load_n[i] / machine.k_n_m;
            let joint = GenericJointBuilder::new(JointAxesMask::empty())
                .local_anchor1(Vector::ZERO)
                .local_anchor2(Vector::ZERO)
                .set_motor(JointAxis::LinZ, tire_rest_target_m[i], 0.0, machine.k_n_m, tire_damping)
                .motor_model(JointAxis::LinZ, MotorModel::ForceBased)
                .build();
            tire_joints.push(impulse_joints.insert(tire, wheel, joint, true));
            wheels.push(wheel);
            tires.push(tire);
        }
        let mut twin = SevenDofTwin {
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
            wheels: four(wheels),
            tires: four(tires),
            tire_joints: four(tire_joints),
            suspension_joints: four(suspension_joints),
            travel_m,
            stops_armed: [false; 4],
            field,
            field_error,
            tire_on: [true; 4],
            wheel_xy_m,
            k_s_n_m,
            c_s_n_s_m,
            body_load_n,
            tire_load_n,
            tire_rest_target_m,
            suspension_rest_target_m,
            road_m,
            road_rate_m_s,
            kick_drift: config.compensate_damping,
            chassis_vel: (Vector::ZERO, Vector::ZERO),
            chassis_acc: (Vector::ZERO, Vector::ZERO),
            wheel_vel: [Vector::ZERO; 4],
            wheel_acc: [Vector::ZERO; 4],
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
        self.field_error
    }

    /// Sets the actuator forces u_i (N, wheel order) held over the coming steps: +u_i along the
    /// chassis' z axis on corner i, -u_i on wheel i.
    pub fn set_actuator_n(&mut self, actuator_n: [f64; 4]) {
        self.actuator_n = actuator_n;
    }

    /// Advances the world by one step: the tire bodies to the road at the end of the step, the
    /// centred dampers' target shifts (compensated runs), the actuator forces, rapier's step. With
    /// unilateral tires, decides first which tires may act (as the 3-DOF twin, see `unilateral`).
    pub fn step(&mut self) {
        if self.config.tires == TireModel::Unilateral {
            self.step_unilateral();
        } else {
            self.advance();
        }
    }

    /// One rapier step with the tires as they are.
    pub(super) fn advance(&mut self) {
        let next = self.step_index + 1;
        let dt = self.config.dt_s;
        let h = self.config.substep_s();
        let t_next = next as f64 * dt;
        let v = self.machine.speed_m_s;
        let (k, c) = (self.machine.k_n_m, self.machine.c_n_s_m);
        let rotation = *self.bodies[self.chassis].rotation();
        let axis = rotation * Vector::Z;
        let (acc_lin, acc_ang) = self.chassis_acc;
        let mut road_next = [0.0; 4];
        for (i, &[xw, y]) in self.wheel_xy_m.iter().enumerate() {
            let x = xw + v * t_next;
            let (height, slope) = self.field.height_and_slope(x, y);
            RoadField::record_error(&mut self.field_error, &self.terrain, v, x, y, height, slope);
            road_next[i] = height;
            if self.kick_drift {
                // Item 1 (centred damper): target + c h a / (2 k), a the joint coordinate's
                // acceleration (body 2 relative to body 1 along the motor's axis) over the last step.
                let road_acc = ((height - self.road_m[i]) / dt - self.road_rate_m_s[i]) / dt;
                let tire_target = self.tire_rest_target_m[i] + c * h * (self.wheel_acc[i].z - road_acc) / (2.0 * k);
                let arm = rotation * Vector::new(xw, y, 0.0);
                let corner_acc = acc_lin + acc_ang.cross(arm);
                let slide_acc = axis.dot(self.wheel_acc[i] - corner_acc);
                let suspension_target =
                    self.suspension_rest_target_m[i] + self.c_s_n_s_m[i] * h * slide_acc / (2.0 * self.k_s_n_m[i]);
                if let Some(j) = self.impulse_joints.get_mut(self.tire_joints[i], false) {
                    j.data.motors[JointAxis::LinZ as usize].target_pos = tire_target;
                }
                if let Some(j) = self.impulse_joints.get_mut(self.suspension_joints[i], false) {
                    j.data.motors[JointAxis::LinZ as usize].target_pos = suspension_target;
                }
            }
            if let Some(tire) = self.bodies.get_mut(self.tires[i]) {
                tire.set_next_kinematic_translation(Vector::new(x, y, height));
            }
        }
        self.apply_actuator(rotation);
        self.arm_stops();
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
        let (lin0, ang0) = self.chassis_vel;
        let wheel0 = self.wheel_vel;
        self.read_velocities();
        self.chassis_acc = ((self.chassis_vel.0 - lin0) / dt, (self.chassis_vel.1 - ang0) / dt);
        self.wheel_acc = [0, 1, 2, 3].map(|i| (self.wheel_vel[i] - wheel0[i]) / dt);
    }

    /// Applies the held actuator forces along the chassis' z axis (`rotation`: the chassis' now),
    /// after clearing the last step's (rapier keeps user forces until they are reset).
    ///
    /// Kick-drift kicks at the start of each substep, so a force that jumps by du at t_n would act
    /// from t_n - h/2: a first-order timing error. A compensated run gives the step in which the
    /// force changes the impulse (u - du h / (2 dt)) dt, h/2 of the jump short, which starts it half a
    /// substep later (as item 1 does for a kink of the road; error O(h dt) per jump).
    fn apply_actuator(&mut self, rotation: Rotation) {
        let lag = if self.kick_drift {
            self.config.substep_s() / (2.0 * self.config.dt_s)
        } else {
            0.0
        };
        let applied: [f64; 4] =
            std::array::from_fn(|i| self.actuator_n[i] - lag * (self.actuator_n[i] - self.actuator_prev_n[i]));
        self.actuator_prev_n = self.actuator_n;
        let any = applied.iter().any(|&u| u != 0.0);
        if !any && !self.forces_on {
            return;
        }
        let axis = rotation * Vector::Z;
        let centre = self.bodies[self.chassis].translation();
        for (i, &[x, y]) in self.wheel_xy_m.iter().enumerate() {
            let force = axis * applied[i];
            let corner = centre + rotation * Vector::new(x, y, 0.0);
            if i == 0 {
                let rb = &mut self.bodies[self.chassis];
                rb.reset_forces(false);
                rb.reset_torques(false);
            }
            self.bodies[self.chassis].add_force_at_point(force, corner, true);
            let wheel = &mut self.bodies[self.wheels[i]];
            wheel.reset_forces(false);
            wheel.add_force(-force, true);
        }
        self.forces_on = any;
    }

    /// Puts each suspension joint's limit row (the bump stops) into the solver only when the joint
    /// could reach a stop in the coming step: |d| + 2 |d'| dt + [`STOP_ARMING_MARGIN_M`] >= travel,
    /// d the joint's coordinate. rapier's limit row gives no impulse while the joint is inside its
    /// limits (`limit_linear`: both impulse bounds zero), so leaving it out far from the stops changes
    /// nothing, and saves its cost (8 % of a step on the axle-suspension machine).
    fn arm_stops(&mut self) {
        let rb = &self.bodies[self.chassis];
        let (p, r, vel, omega) = (rb.translation(), *rb.rotation(), rb.linvel(), rb.angvel());
        let axis = r * Vector::Z;
        let dt = self.config.dt_s;
        for (i, &[x, y]) in self.wheel_xy_m.iter().enumerate() {
            let Some(travel_m) = self.travel_m[i] else {
                continue;
            };
            let wheel = &self.bodies[self.wheels[i]];
            let arm = r * Vector::new(x, y, 0.0);
            let offset = wheel.translation() - (p + arm);
            let d = axis.dot(offset);
            let rate = axis.dot(wheel.linvel() - vel - omega.cross(arm)) + omega.cross(axis).dot(offset);
            let armed = d.abs() + 2.0 * rate.abs() * dt + STOP_ARMING_MARGIN_M >= travel_m;
            if armed != self.stops_armed[i] {
                if let Some(j) = self.impulse_joints.get_mut(self.suspension_joints[i], false) {
                    j.data.limit_axes = if armed {
                        JointAxesMask::LIN_Z
                    } else {
                        JointAxesMask::empty()
                    };
                }
                self.stops_armed[i] = armed;
            }
        }
    }

    /// Reads rapier's velocities of the chassis and the wheels.
    pub(super) fn read_velocities(&mut self) {
        let rb = &self.bodies[self.chassis];
        self.chassis_vel = (rb.linvel(), rb.angvel());
        self.wheel_vel = self.wheels.map(|w| self.bodies[w].linvel());
    }

    /// Item 2: rapier's velocity after a kick belongs half a substep before the positions, so the
    /// given q'(0) is shifted back by (h/2) q''(0), q''(0) measured by one trial step from the
    /// initial state; the world is then put back at t = 0 (as the 3-DOF twin does).
    fn stagger_initial_velocity(&mut self) {
        let chassis_pose0 = *self.bodies[self.chassis].position();
        let wheel_pose0 = self.wheels.map(|w| *self.bodies[w].position());
        let tire_pose0 = self.tires.map(|t| *self.bodies[t].position());
        let (lin0, ang0) = self.chassis_vel;
        let wheel_vel0 = self.wheel_vel;
        let (road0, rate0) = (self.road_m, self.road_rate_m_s);
        let (actuator_prev, error0) = (self.actuator_prev_n, self.field_error);
        self.advance();
        self.field_error = error0;
        self.actuator_prev_n = actuator_prev;
        let half_h = 0.5 * self.config.substep_s();
        let (acc_lin, acc_ang) = self.chassis_acc;
        let rb = &mut self.bodies[self.chassis];
        rb.set_position(chassis_pose0, true);
        rb.set_linvel(lin0 - half_h * acc_lin, true);
        rb.set_angvel(ang0 - half_h * acc_ang, true);
        for i in 0..4 {
            let wheel = &mut self.bodies[self.wheels[i]];
            wheel.set_position(wheel_pose0[i], true);
            wheel.set_linvel(wheel_vel0[i] - half_h * self.wheel_acc[i], true);
            self.bodies[self.tires[i]].set_position(tire_pose0[i], true);
        }
        self.step_index = 0;
        self.road_m = road0;
        self.road_rate_m_s = rate0;
        self.read_velocities();
    }
}
