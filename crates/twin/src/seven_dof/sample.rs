//! The state of the 7-DOF world in the terms of `SevenDofTrace` ([`SevenDofSample`]).

use rapier3d::math::Vector;
use ridecheck_machine::{BodyPose, Machine, RIDE_HEIGHT_M};

use super::world::SevenDofTwin;
use crate::angles::pitch_roll_rates;
use crate::simulate::WheelRead;
use crate::world::TwinSample;

/// The state of the 7-DOF twin at one instant, with the signs of `SevenDofTrace`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SevenDofSample {
    /// Time, s.
    pub t_s: f64,
    /// q = (z, th1, th2, z_fd, z_fs, z_sd, z_ss): the chassis as the 3-DOF twin reads it, the wheels'
    /// centres' heights above their rest height RIDE_HEIGHT_M, m.
    pub q: [f64; 7],
    /// q' (velocities brought to the sample time in a compensated run, second order).
    pub qd: [f64; 7],
    /// Road height under each wheel (field), m.
    pub road_m: [f64; 4],
    /// Rate of the road under each wheel (secant over the last step), m/s.
    pub road_rate_m_s: [f64; 4],
    /// Actuator forces held from this sample on, N.
    pub actuator_n: [f64; 4],
    /// Tire force on each wheel (upwards), static load included: body load + m_u g
    /// - k (z_w - h) - c (z_w' - h'), N; 0 for a unilateral tire off in the last step.
    pub tire_force_n: [f64; 4],
    /// Suspension travel (extension) s_w: the corner above the wheel along the chassis' z axis (the
    /// suspension joint's coordinate, negated; B_w q_body - z_w to first order), m.
    pub suspension_travel_m: [f64; 4],
    /// s_w', m/s.
    pub suspension_rate_m_s: [f64; 4],
    /// Force of each suspension and actuator on its corner (along the chassis' z axis), static load
    /// included: body load - k_s s_w - c_s s_w' + u_w, N.
    pub suspension_force_n: [f64; 4],
    /// Chassis pose.
    pub chassis: BodyPose,
    /// Wheel centres (world), m.
    pub wheels_m: [[f64; 3]; 4],
    /// Tire contact points on the road under the wheels (the tire bodies, world), m.
    pub tire_points_m: [[f64; 3]; 4],
    /// World velocity of the operator's seat point (`Machine::seat`), m/s: v_c + omega x (R r), the
    /// velocities brought to the sample time as `qd`.
    pub seat_velocity_m_s: [f64; 3],
}

impl SevenDofTwin {
    /// The state now.
    pub fn sample(&self) -> SevenDofSample {
        let rb = &self.bodies[self.chassis];
        let (p, r) = (rb.translation(), *rb.rotation());
        // Item 3: rapier's velocities lag the positions by half a substep in a compensated run.
        let lag_s = if self.kick_drift {
            0.5 * self.config.substep_s()
        } else {
            0.0
        };
        let vel = self.chassis_vel.0 + lag_s * self.chassis_acc.0;
        let omega = self.chassis_vel.1 + lag_s * self.chassis_acc.1;
        let chassis = BodyPose {
            translation_m: [p.x, p.y, p.z],
            quaternion_xyzw: [r.x, r.y, r.z, r.w],
        };
        let (th1, th2) = chassis.pitch_roll_rad();
        let (th1d, th2d) = pitch_roll_rates(&chassis, [omega.x, omega.y, omega.z]);
        let mut q = [p.z - RIDE_HEIGHT_M, th1, th2, 0.0, 0.0, 0.0, 0.0];
        let mut qd = [vel.z, th1d, th2d, 0.0, 0.0, 0.0, 0.0];
        let axis = r * Vector::Z;
        let axis_rate = omega.cross(axis);
        let (k, c) = (self.machine.k_n_m, self.machine.c_n_s_m);
        let mut out = SevenDofSample {
            t_s: self.time_s(),
            q,
            qd,
            road_m: self.road_m,
            road_rate_m_s: self.road_rate_m_s,
            actuator_n: self.actuator_n,
            tire_force_n: [0.0; 4],
            suspension_travel_m: [0.0; 4],
            suspension_rate_m_s: [0.0; 4],
            suspension_force_n: [0.0; 4],
            chassis,
            wheels_m: [[0.0; 3]; 4],
            tire_points_m: [[0.0; 3]; 4],
            seat_velocity_m_s: [0.0; 3],
        };
        for (i, &[x, y]) in self.wheel_xy_m.iter().enumerate() {
            let pw = self.bodies[self.wheels[i]].translation();
            let vw = self.wheel_vel[i] + lag_s * self.wheel_acc[i];
            let arm = r * Vector::new(x, y, 0.0);
            let corner = p + arm;
            let corner_vel = vel + omega.cross(arm);
            q[3 + i] = pw.z - RIDE_HEIGHT_M;
            qd[3 + i] = vw.z;
            // d = axis . (p_w - corner), the joint's coordinate; s = -d.
            let travel = -axis.dot(pw - corner);
            let rate = -(axis.dot(vw - corner_vel) + axis_rate.dot(pw - corner));
            out.suspension_travel_m[i] = travel;
            out.suspension_rate_m_s[i] = rate;
            out.suspension_force_n[i] =
                self.body_load_n[i] - self.k_s_n_m[i] * travel - self.c_s_n_s_m[i] * rate + self.actuator_n[i];
            out.tire_force_n[i] = if self.tire_on[i] {
                self.tire_load_n[i] - k * (q[3 + i] - self.road_m[i]) - c * (qd[3 + i] - self.road_rate_m_s[i])
            } else {
                0.0
            };
            out.wheels_m[i] = [pw.x, pw.y, pw.z];
            let t = self.bodies[self.tires[i]].translation();
            out.tire_points_m[i] = [t.x, t.y, t.z];
        }
        let seat = vel + omega.cross(Vector::from(chassis.rotate(self.machine.seat.position_m())));
        out.seat_velocity_m_s = [seat.x, seat.y, seat.z];
        out.q = q;
        out.qd = qd;
        out
    }
}

impl SevenDofSample {
    /// The sample in the terms of the 3-DOF twin's [`TwinSample`] (the body's q, q'; each tire's
    /// road, deflection z_w - h, its rate and its force on the wheel; the chassis' corners) and the
    /// wheels for the general trace.
    pub(crate) fn split(&self, machine: &Machine) -> (TwinSample, WheelRead) {
        let deflection_m = std::array::from_fn(|i| self.q[3 + i] - self.road_m[i]);
        let deflection_rate_m_s = std::array::from_fn(|i| self.qd[3 + i] - self.road_rate_m_s[i]);
        let body = TwinSample {
            t_s: self.t_s,
            q: [self.q[0], self.q[1], self.q[2]],
            qd: [self.qd[0], self.qd[1], self.qd[2]],
            road_m: self.road_m,
            road_rate_m_s: self.road_rate_m_s,
            deflection_m,
            deflection_rate_m_s,
            tire_force_n: self.tire_force_n,
            chassis: self.chassis,
            corners_m: self.chassis.corners_m(machine),
            tire_points_m: self.tire_points_m,
            seat_velocity_m_s: self.seat_velocity_m_s,
        };
        let wheels = WheelRead {
            z_m: [self.q[3], self.q[4], self.q[5], self.q[6]],
            zd_m_s: [self.qd[3], self.qd[4], self.qd[5], self.qd[6]],
            travel_m: self.suspension_travel_m,
            suspension_force_n: self.suspension_force_n,
            actuator_n: self.actuator_n,
            wheels_m: self.wheels_m,
        };
        (body, wheels)
    }
}
