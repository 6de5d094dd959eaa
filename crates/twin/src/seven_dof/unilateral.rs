//! Unilateral tires in the 7-DOF twin ([`TireModel::Unilateral`](crate::TireModel::Unilateral)):
//! the tire can only push on its wheel, and the wheel can leave the road.
//!
//! The scheme of the 3-DOF twin (`world::unilateral`, `docs/twin-numerics.md`, *Unilateral tires*),
//! with the wheel in place of the chassis corner: before each step each tire's total force on its
//! wheel is predicted at the start and at the end of the step from the state now; the tire acts in
//! the step only if both are >= 0, otherwise its motor's largest force is zero for the step. If the
//! step then shows a tire that acted pulling (by the motor law at the end of the step or by the
//! impulse rapier applied), the step is taken again from the saved state with that tire off. So the
//! recorded force is never negative and a contact change is placed within one step.

use rapier3d::math::{Pose, Vector};
use rapier3d::prelude::JointAxis;

use super::world::SevenDofTwin;
use crate::motor::JOINT_IMPULSE_SIGN;

impl SevenDofTwin {
    /// The force each tire motor applied on its wheel in the last substep of the last step, N (its
    /// impulse over h), positive upwards. Zero before the first step.
    pub fn tire_joint_forces_n(&self) -> [f64; 4] {
        let h = self.config.substep_s();
        self.tire_joints.map(|j| {
            self.impulse_joints.get(j).map_or(0.0, |joint| {
                JOINT_IMPULSE_SIGN * joint.data.motors[JointAxis::LinZ as usize].impulse / h
            })
        })
    }

    /// Unilateral tires: see the module docs.
    pub(super) fn step_unilateral(&mut self) {
        let dt = self.config.dt_s;
        let (k, c) = (self.machine.k_n_m, self.machine.c_n_s_m);
        let now = self.sample();
        let v = self.machine.speed_m_s;
        let t_next = (self.step_index + 1) as f64 * dt;
        let mut plan = [true; 4];
        for (i, on) in plan.iter_mut().enumerate() {
            let [xw, y] = self.wheel_xy_m[i];
            let (road_next, _) = self.field.height_and_slope(xw + v * t_next, y);
            let rate = now.qd[3 + i] - (road_next - self.road_m[i]) / dt;
            let f_start = self.tire_load_n[i] - k * (now.q[3 + i] - self.road_m[i]) - c * rate;
            let f_end = f_start - k * dt * rate;
            *on = f_start >= 0.0 && f_end >= 0.0;
        }
        self.set_tires_on(plan);
        let saved = self.snapshot();
        self.advance();
        loop {
            let s = self.sample();
            let f = self.tire_joint_forces_n();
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
                if let Some(joint) = self.impulse_joints.get_mut(self.tire_joints[i], true) {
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
            chassis_rapier_vel: (rb.linvel(), rb.angvel()),
            wheel_poses: self.wheels.map(|w| *self.bodies[w].position()),
            wheel_rapier_vel: self.wheels.map(|w| (self.bodies[w].linvel(), self.bodies[w].angvel())),
            tire_poses: self.tires.map(|t| *self.bodies[t].position()),
            step_index: self.step_index,
            road_m: self.road_m,
            road_rate_m_s: self.road_rate_m_s,
            chassis_acc: self.chassis_acc,
            wheel_acc: self.wheel_acc,
            actuator_prev_n: self.actuator_prev_n,
            forces_on: self.forces_on,
        }
    }

    fn restore(&mut self, s: &Snapshot) {
        let rb = &mut self.bodies[self.chassis];
        rb.set_position(s.chassis_pose, true);
        rb.set_linvel(s.chassis_rapier_vel.0, true);
        rb.set_angvel(s.chassis_rapier_vel.1, true);
        for i in 0..4 {
            let wheel = &mut self.bodies[self.wheels[i]];
            wheel.set_position(s.wheel_poses[i], true);
            wheel.set_linvel(s.wheel_rapier_vel[i].0, true);
            wheel.set_angvel(s.wheel_rapier_vel[i].1, true);
            self.bodies[self.tires[i]].set_position(s.tire_poses[i], true);
        }
        self.step_index = s.step_index;
        self.road_m = s.road_m;
        self.road_rate_m_s = s.road_rate_m_s;
        self.chassis_acc = s.chassis_acc;
        self.wheel_acc = s.wheel_acc;
        self.actuator_prev_n = s.actuator_prev_n;
        self.forces_on = s.forces_on;
        self.read_velocities();
    }
}

/// The state a unilateral step may be taken again from.
struct Snapshot {
    chassis_pose: Pose,
    chassis_rapier_vel: (Vector, Vector),
    wheel_poses: [Pose; 4],
    wheel_rapier_vel: [(Vector, Vector); 4],
    tire_poses: [Pose; 4],
    step_index: usize,
    road_m: [f64; 4],
    road_rate_m_s: [f64; 4],
    chassis_acc: (Vector, Vector),
    wheel_acc: [Vector; 4],
    actuator_prev_n: [f64; 4],
    forces_on: bool,
}
