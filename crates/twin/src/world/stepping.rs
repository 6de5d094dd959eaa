//! One step of the world: the tire bodies moved to the road at the end of the step, the centred
//! damper's shift of each motor target, the actuator forces, the bump stops armed near a stop,
//! rapier's step, and the estimates of the step's accelerations that the kick-drift corrections
//! use; and the shift of the initial velocity that starts a kick-drift run half a substep early.
//!
//! Kick-drift (the compensated motor, see [`motor_damping_n_s_m`](crate::numerics::motor_damping_n_s_m))
//! keeps velocities half a substep h behind positions, which costs first order in three places; a
//! compensated run repairs each with a second-order estimate, on every motor (tire and suspension):
//! 1. the damper sees the joint rate at t_n + h/2: each motor's target is raised by c h a / (2 k),
//!    a the joint's relative acceleration, in [`Twin::step`];
//! 2. the given q'(0) is read as q'(-h/2): it is shifted by -(h/2) q''(0) when the world is built;
//! 3. samples add (h/2) times the last step's acceleration to rapier's velocities
//!    ([`Twin::sample`]).
//!
//! A held actuator force that jumps by du at t_n would, under kick-drift, act half a substep early;
//! the step in which it changes carries the impulse (u - du h / (2 dt)) dt instead.
//!
//! The derivation, the road's part of item 1 at the kinks of a profile, the measured orders and an
//! earlier scheme that failed are in `docs/twin-numerics.md` (*Numerical damping of the joints, and
//! its compensation*).

use rapier3d::math::{Rotation, Vector};
use rapier3d::prelude::{JointAxesMask, JointAxis};

use super::Twin;
use crate::config::TireModel;
use crate::field::RoadField;

/// Margin of the bump stops' arming, m ([`Twin::arm_stops`]): what the joint's coordinate may move
/// in one step beyond 2 |d'| dt, 1 mm, which would take a relative acceleration of 2e5 m/s^2 at
/// dt = 1e-4 s (the 0.2 m bump gives some 10^2).
pub const STOP_ARMING_MARGIN_M: f64 = 1e-3;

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
        let h = self.config.substep_s();
        let t_next = next as f64 * dt;
        let v = self.machine.speed_m_s;
        let (k, c) = (self.machine.k_n_m, self.machine.c_n_s_m);
        let rotation = *self.bodies[self.chassis].rotation();
        let axis = rotation * Vector::Z;
        let (acc_lin, acc_ang) = self.chassis_acc;
        let mut road_next = [0.0; 4];
        // Centred damper (item 1): the spring's rest length grows by c h a / (2 k), a the joint's
        // relative acceleration (body 2's over the last step, the road's over this one from its
        // second difference). The tire body itself stays on the road: the damper never sees the
        // shift. The two machines form the product in two orders (the gain first without wheels);
        // each keeps its own so that its figures stay the same to the last bit.
        let centre_gain_s2 = c * h / (2.0 * k);
        for (i, &[xw, y]) in self.wheel_xy_m.iter().enumerate() {
            let x = xw + v * t_next;
            let (height, slope) = self.field.height_and_slope(x, y);
            RoadField::record_error(&mut self.field_error, &self.terrain, v, x, y, height, slope);
            road_next[i] = height;
            if self.kick_drift {
                let road_acc = ((height - self.road_m[i]) / dt - self.road_rate_m_s[i]) / dt;
                let offset_m = match &self.wheels {
                    Some(wheels) => {
                        let arm = rotation * Vector::new(xw, y, 0.0);
                        let corner_acc = acc_lin + acc_ang.cross(arm);
                        let slide_acc = axis.dot(wheels.acc[i] - corner_acc);
                        let target =
                            wheels.rest_target_m[i] + wheels.c_s_n_s_m[i] * h * slide_acc / (2.0 * wheels.k_s_n_m[i]);
                        if let Some(j) = self.impulse_joints.get_mut(wheels.joints[i], false) {
                            j.data.motors[JointAxis::LinZ as usize].target_pos = target;
                        }
                        c * h * (wheels.acc[i].z - road_acc) / (2.0 * k)
                    }
                    None => centre_gain_s2 * (self.corner_acc_m_s2[i] - road_acc),
                };
                self.centring_offset_m[i] = offset_m;
                if let Some(j) = self.impulse_joints.get_mut(self.tire_joints[i], false) {
                    j.data.motors[JointAxis::LinZ as usize].target_pos = self.tire_rest_target_m[i] + offset_m;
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
        let corner_vz0 = self.corner_vz_m_s;
        let wheel_vel0 = self.wheels.as_ref().map(|w| w.vel);
        self.read_velocities();
        self.chassis_acc = ((self.chassis_vel.0 - lin0) / dt, (self.chassis_vel.1 - ang0) / dt);
        match (&mut self.wheels, wheel_vel0) {
            (Some(wheels), Some(vel0)) => wheels.acc = [0, 1, 2, 3].map(|i| (wheels.vel[i] - vel0[i]) / dt),
            _ => self.corner_acc_m_s2 = [0, 1, 2, 3].map(|i| (self.corner_vz_m_s[i] - corner_vz0[i]) / dt),
        }
    }

    /// Applies the held actuator forces (`rotation`: the chassis' now), after clearing the last
    /// step's: rapier keeps user forces until they are reset (`RigidBody::reset_forces`, "not
    /// cleared automatically"), and applies them in every substep of the step, a zero-order hold
    /// (`/work/shared/notes`, rapier-0.36). With wheels, +u_i along the chassis' z axis on corner i
    /// and -u_i on wheel i; without, +u_i along world z at corner i.
    ///
    /// Kick-drift kicks at the start of each substep, so a force that jumps by du at t_n would act
    /// from t_n - h/2: a first-order timing error. A compensated run gives the step in which the
    /// force changes the impulse (u - du h / (2 dt)) dt, h/2 of the jump short, which starts it half
    /// a substep later (as item 1 does for a kink of the road; error O(h dt) per jump).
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
        let rb = &mut self.bodies[self.chassis];
        rb.reset_forces(false);
        rb.reset_torques(false);
        let centre = rb.translation();
        for (i, &[x, y]) in self.wheel_xy_m.iter().enumerate() {
            let corner = centre + rotation * Vector::new(x, y, 0.0);
            let force = match &self.wheels {
                Some(wheels) => {
                    let force = axis * applied[i];
                    let wheel = &mut self.bodies[wheels.bodies[i]];
                    wheel.reset_forces(false);
                    wheel.add_force(-force, true);
                    force
                }
                None => Vector::new(0.0, 0.0, applied[i]),
            };
            self.bodies[self.chassis].add_force_at_point(force, corner, true);
        }
        self.forces_on = any;
    }

    /// Puts each suspension joint's limit row (the bump stops) into the solver only when the joint
    /// could reach a stop in the coming step: |d| + 2 |d'| dt + [`STOP_ARMING_MARGIN_M`] >= travel,
    /// d the joint's coordinate. rapier's limit row gives no impulse while the joint is inside its
    /// limits (`limit_linear`: both impulse bounds zero), so leaving it out far from the stops changes
    /// nothing, and saves its cost (8 % of a step on the axle-suspension machine).
    fn arm_stops(&mut self) {
        let Some(wheels) = &mut self.wheels else {
            return;
        };
        let rb = &self.bodies[self.chassis];
        let (p, r, vel, omega) = (rb.translation(), *rb.rotation(), rb.linvel(), rb.angvel());
        let axis = r * Vector::Z;
        let dt = self.config.dt_s;
        for (i, &[x, y]) in self.wheel_xy_m.iter().enumerate() {
            let Some(travel_m) = wheels.travel_m[i] else {
                continue;
            };
            let wheel = &self.bodies[wheels.bodies[i]];
            let arm = r * Vector::new(x, y, 0.0);
            let offset = wheel.translation() - (p + arm);
            let d = axis.dot(offset);
            let rate = axis.dot(wheel.linvel() - vel - omega.cross(arm)) + omega.cross(axis).dot(offset);
            let armed = d.abs() + 2.0 * rate.abs() * dt + STOP_ARMING_MARGIN_M >= travel_m;
            if armed != wheels.stops_armed[i] {
                if let Some(j) = self.impulse_joints.get_mut(wheels.joints[i], false) {
                    j.data.limit_axes = if armed {
                        JointAxesMask::LIN_Z
                    } else {
                        JointAxesMask::empty()
                    };
                }
                wheels.stops_armed[i] = armed;
            }
        }
    }

    /// Reads rapier's velocities of the chassis, and of the wheels or (without wheels) the
    /// vertical velocities of the chassis corners.
    pub(super) fn read_velocities(&mut self) {
        let rb = &self.bodies[self.chassis];
        self.chassis_vel = (rb.linvel(), rb.angvel());
        match &mut self.wheels {
            Some(wheels) => wheels.vel = wheels.bodies.map(|w| self.bodies[w].linvel()),
            None => {
                let (r, vz, omega) = (*rb.rotation(), rb.linvel().z, rb.angvel());
                self.corner_vz_m_s = self
                    .wheel_xy_m
                    .map(|[x, y]| vz + omega.cross(r * Vector::new(x, y, 0.0)).z);
            }
        }
    }

    /// Item 2, the kick-drift start: rapier's velocity after a substep's kick belongs half a substep
    /// before the positions (u_{n-1/2}), so the given q'(0) is shifted back by (h/2) q''(0), of the
    /// chassis and of the wheels. q''(0) is measured by one trial step of rapier from the initial
    /// state (its mean acceleration over the step, O(dt) from q''(0), which leaves an O(h dt)
    /// error); the world is then put back at t = 0. Without this shift the start would carry an
    /// O(h) error of (h/2) q''(0) in every velocity.
    pub(super) fn stagger_initial_velocity(&mut self) {
        let chassis_pose0 = *self.bodies[self.chassis].position();
        let (lin0, ang0) = self.chassis_vel;
        let tire_pose0 = self.tires.map(|t| *self.bodies[t].position());
        let wheel0 = self
            .wheels
            .as_ref()
            .map(|w| (w.bodies.map(|b| *self.bodies[b].position()), w.vel));
        let (road0, rate0, error0) = (self.road_m, self.road_rate_m_s, self.field_error);
        let actuator_prev0 = self.actuator_prev_n;
        self.advance();
        self.field_error = error0;
        self.actuator_prev_n = actuator_prev0;
        let half_h = 0.5 * self.config.substep_s();
        let (acc_lin, acc_ang) = self.chassis_acc;
        let rb = &mut self.bodies[self.chassis];
        rb.set_position(chassis_pose0, true);
        rb.set_linvel(lin0 - half_h * acc_lin, true);
        rb.set_angvel(ang0 - half_h * acc_ang, true);
        for (i, t) in self.tires.iter().enumerate() {
            self.bodies[*t].set_position(tire_pose0[i], true);
        }
        if let (Some(wheels), Some((poses, vel0))) = (&self.wheels, wheel0) {
            for i in 0..4 {
                let wheel = &mut self.bodies[wheels.bodies[i]];
                wheel.set_position(poses[i], true);
                wheel.set_linvel(vel0[i] - half_h * wheels.acc[i], true);
            }
        }
        self.step_index = 0;
        self.road_m = road0;
        self.road_rate_m_s = rate0;
        self.centring_offset_m = [0.0; 4];
        self.read_velocities();
    }
}
