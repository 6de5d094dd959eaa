//! One step of the world: the tire bodies moved to the road at the end of the step, the centred
//! damper's shift of each motor target, rapier's step, and the estimates of the step's accelerations
//! that the kick-drift corrections use; and the shift of the initial velocity that starts a
//! kick-drift run half a substep early.
//!
//! Kick-drift (the compensated motor, see [`motor_damping_n_s_m`](crate::motor_damping_n_s_m))
//! keeps velocities half a substep h behind positions, which costs first order in three places; a
//! compensated run repairs each with a second-order estimate:
//! 1. the damper sees the joint rate at t_n + h/2: each motor's target is raised by c h a / (2 k),
//!    a the joint's relative acceleration, in [`Twin::step`];
//! 2. the given q'(0) is read as q'(-h/2): it is shifted by -(h/2) q''(0) when the world is built;
//! 3. samples add (h/2) times the last step's acceleration to rapier's velocities
//!    ([`Twin::sample`]).
//!
//! The derivation, the road's part of item 1 at the kinks of a profile, the measured orders and an
//! earlier scheme that failed are in `docs/twin-numerics.md` (*Numerical damping of the joints, and
//! its compensation*).

use rapier3d::math::Vector;
use rapier3d::prelude::JointAxis;

use super::Twin;
use crate::config::TireModel;
use crate::field::RoadField;

impl Twin {
    /// Advances the world by one step: moves the tire bodies to the road at the end of the step,
    /// then lets rapier step. With unilateral tires, decides first which tires may act
    /// (`docs/twin-numerics.md`, *Unilateral tires*).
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
        let t_next = next as f64 * dt;
        let v = self.machine.speed_m_s;
        let mut road_next = [0.0; 4];
        // Centred damper (item 1 of the module docs): the spring's rest length grows by c h a / (2 k),
        // a the joint's relative acceleration (the corner's over the last step, the road's over this
        // one from its second difference). The tire body itself stays on the road: the damper never
        // sees the shift.
        let centre_gain_s2 = self.machine.c_n_s_m * self.config.substep_s() / (2.0 * self.machine.k_n_m);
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
        self.apply_actuator();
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

    /// Applies the held actuator forces along world z at the chassis corners (where the tire joints
    /// attach), after clearing the last step's: rapier keeps user forces until they are reset
    /// (`RigidBody::reset_forces`, "not cleared automatically"), and applies them in every substep
    /// of the step, a zero-order hold (`/work/shared/notes`, rapier-0.36).
    ///
    /// Kick-drift kicks at the start of each substep, so a force that jumps by du at t_n would act
    /// from t_n - h/2; a compensated run gives the step in which the force changes the impulse
    /// (u - du h / (2 dt)) dt, which starts it half a substep later (the 7-DOF twin's repair).
    fn apply_actuator(&mut self) {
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
        let rb = &mut self.bodies[self.chassis];
        rb.reset_forces(false);
        rb.reset_torques(false);
        let (centre, rotation) = (rb.translation(), *rb.rotation());
        for (i, &[x, y]) in self.wheel_xy_m.iter().enumerate() {
            let corner = centre + rotation * Vector::new(x, y, 0.0);
            rb.add_force_at_point(Vector::new(0.0, 0.0, applied[i]), corner, true);
        }
        self.forces_on = any;
    }

    pub(super) fn chassis_velocities(&self) -> (Vector, Vector) {
        let rb = &self.bodies[self.chassis];
        (rb.linvel(), rb.angvel())
    }

    /// Kick-drift start: rapier's velocity after a substep's kick belongs half a substep before the
    /// positions (u_{n-1/2}), so the given q'(0) is shifted back by (h/2) q''(0). q''(0) is measured
    /// by one trial step of rapier from the initial state (its mean acceleration over the step,
    /// O(dt) from q''(0), which leaves an O(h dt) error); the world is then put back at t = 0. Without
    /// this shift the start would carry an O(h) error of (h/2) q''(0) in every velocity.
    pub(super) fn stagger_initial_velocity(&mut self) {
        let pose0 = *self.bodies[self.chassis].position();
        let (lin0, ang0) = self.chassis_vel;
        let tire_pose0 = self.tires.map(|t| *self.bodies[t].position());
        let (road0, rate0, error0) = (self.road_m, self.road_rate_m_s, self.field_error);
        let actuator_prev0 = self.actuator_prev_n;
        self.advance();
        self.actuator_prev_n = actuator_prev0;
        let half_h = 0.5 * self.config.substep_s();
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
    pub(super) fn corner_vertical_velocities_m_s(&self) -> [f64; 4] {
        let rb = &self.bodies[self.chassis];
        let (r, vz, omega) = (*rb.rotation(), rb.linvel().z, rb.angvel());
        self.wheel_xy_m
            .map(|[x, y]| vz + omega.cross(r * Vector::new(x, y, 0.0)).z)
    }
}
