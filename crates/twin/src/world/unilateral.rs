//! Unilateral tires ([`TireModel::Unilateral`](crate::TireModel::Unilateral)): a tire pushes only,
//! on the chassis corner or (with a suspension) on its wheel, which can then leave the road.
//!
//! Before each step the twin predicts each tire's total force at the start and at the end of the
//! step from the state now; a tire acts in the step only if both are >= 0, otherwise its motor's
//! largest force is zero for the step. If the step then shows a tire that acted pulling (by the
//! motor law at the end of the step or by the impulse rapier applied), the step is taken again from
//! the saved state with that tire off. So the recorded force is never negative and a contact change
//! is placed within one step, an impulse error of order |F'| dt^2 / 2 per event
//! (`docs/twin-numerics.md`, *Unilateral tires*).

use rapier3d::math::{Pose, Vector};
use rapier3d::prelude::{JointAxis, RigidBodyHandle};

use super::Twin;

impl Twin {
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
            // The vertical velocity of body 2 of the tire joint: the wheel's, or the corner's (formed
            // back from the deflection rate, as it always was for the paper's machine).
            let top_vz = match &now.wheels {
                Some(w) => w.zd_m_s[i],
                None => now.deflection_rate_m_s[i] + now.road_rate_m_s[i],
            };
            let rate = top_vz - (road_next - self.road_m[i]) / dt;
            let f_start = self.tire_load_n[i] - k * now.deflection_m[i] - c * rate;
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
        let rapier_vel = |b: RigidBodyHandle| (self.bodies[b].linvel(), self.bodies[b].angvel());
        Snapshot {
            chassis_pose: *rb.position(),
            chassis_vel: (rb.linvel(), rb.angvel()),
            tire_poses: self.tires.map(|t| *self.bodies[t].position()),
            wheels: self.wheels.as_ref().map(|w| {
                (
                    w.bodies.map(|b| *self.bodies[b].position()),
                    w.bodies.map(rapier_vel),
                    w.acc,
                )
            }),
            step_index: self.step_index,
            road_m: self.road_m,
            road_rate_m_s: self.road_rate_m_s,
            corner_vz_m_s: self.corner_vz_m_s,
            corner_acc_m_s2: self.corner_acc_m_s2,
            chassis_acc: self.chassis_acc,
            centring_offset_m: self.centring_offset_m,
            actuator_prev_n: self.actuator_prev_n,
            forces_on: self.forces_on,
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
        if let (Some(wheels), Some((poses, vel, acc))) = (&mut self.wheels, &s.wheels) {
            for i in 0..4 {
                let wheel = &mut self.bodies[wheels.bodies[i]];
                wheel.set_position(poses[i], true);
                wheel.set_linvel(vel[i].0, true);
                wheel.set_angvel(vel[i].1, true);
            }
            wheels.acc = *acc;
        }
        self.step_index = s.step_index;
        self.road_m = s.road_m;
        self.road_rate_m_s = s.road_rate_m_s;
        self.corner_vz_m_s = s.corner_vz_m_s;
        self.corner_acc_m_s2 = s.corner_acc_m_s2;
        self.chassis_acc = s.chassis_acc;
        self.centring_offset_m = s.centring_offset_m;
        self.actuator_prev_n = s.actuator_prev_n;
        self.forces_on = s.forces_on;
        self.read_velocities();
    }
}

/// The wheels' poses, rapier velocities (linear, angular) and accelerations.
type WheelSnapshot = ([Pose; 4], [(Vector, Vector); 4], [Vector; 4]);

/// The state a unilateral step may be taken again from.
struct Snapshot {
    chassis_pose: Pose,
    chassis_vel: (Vector, Vector),
    tire_poses: [Pose; 4],
    /// The wheels' poses, rapier velocities (linear, angular) and accelerations, if any.
    wheels: Option<WheelSnapshot>,
    step_index: usize,
    road_m: [f64; 4],
    road_rate_m_s: [f64; 4],
    corner_vz_m_s: [f64; 4],
    corner_acc_m_s2: [f64; 4],
    chassis_acc: (Vector, Vector),
    centring_offset_m: [f64; 4],
    actuator_prev_n: [f64; 4],
    forces_on: bool,
}
