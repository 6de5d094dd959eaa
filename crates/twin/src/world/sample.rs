//! The state of the world in the paper's terms ([`TwinSample`]): q, q' (velocities brought to the
//! sample time, second order), road heights and rates, tire deflections (eq. 2 sense), the motor
//! law's tire forces at the end of the step, the seat point's world velocity and, with a
//! suspension, the wheels ([`WheelState`]); and what rapier really applied
//! ([`Twin::joint_forces_n`]). The definitions in full are in `docs/twin-numerics.md`, *Output*,
//! and `docs/seven-dof.md`.

use rapier3d::math::Vector;
use rapier3d::prelude::JointAxis;
use ridecheck_machine::{BodyPose, RIDE_HEIGHT_M};

use super::Twin;
use crate::angles::pitch_roll_rates;
use crate::motor::JOINT_IMPULSE_SIGN;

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
    /// Deflection delta_i (eq. 2 sense), m: the height of the chassis corner (with a suspension:
    /// of the wheel's centre) above its static position, minus the road's.
    pub deflection_m: [f64; 4],
    /// delta_i', m/s.
    pub deflection_rate_m_s: [f64; 4],
    /// Total tire force by the motor law at this state, on the corner or on the wheel (0 for a
    /// unilateral tire off in the last step), N.
    pub tire_force_n: [f64; 4],
    /// Chassis pose.
    pub chassis: BodyPose,
    /// Chassis corners above the wheels (world), m.
    pub corners_m: [[f64; 3]; 4],
    /// Tire contact points on the road under the wheels (world), m.
    pub tire_points_m: [[f64; 3]; 4],
    /// World velocity of the operator's seat point (`Machine::seat`), m/s: exact rigid-body
    /// kinematics v_c + omega x (R r), with the velocities brought to the sample time as `qd`.
    pub seat_velocity_m_s: [f64; 3],
    /// The wheels of a machine with an axle suspension; none for the paper's machine.
    pub wheels: Option<WheelState>,
}

/// The wheels of a machine with an axle suspension at one instant (wheel order).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelState {
    /// Height of each wheel's centre above its rest height RIDE_HEIGHT_M, z_w, m.
    pub z_m: [f64; 4],
    /// z_w' (brought to the sample time in a compensated run, second order), m/s.
    pub zd_m_s: [f64; 4],
    /// Suspension travel (extension) s_w: the corner above the wheel along the chassis' z axis (the
    /// suspension joint's coordinate, negated; B_w q_body - z_w to first order), m.
    pub travel_m: [f64; 4],
    /// s_w', m/s.
    pub travel_rate_m_s: [f64; 4],
    /// Force of each suspension and actuator on its corner (along the chassis' z axis), static load
    /// included: body load - k_s s_w - c_s s_w' + u_w, N.
    pub suspension_force_n: [f64; 4],
    /// Actuator forces held from this sample on, N.
    pub actuator_n: [f64; 4],
    /// Wheel centres (world), m.
    pub centres_m: [[f64; 3]; 4],
}

impl TwinSample {
    /// q of the seven coordinates (z, th1, th2, then each wheel's z_w); without wheels the road
    /// under each tire stands for the wheel (the limit of a massless wheel, as `Sensed` has it).
    pub fn q7(&self) -> [f64; 7] {
        let w = self.wheels.map_or(self.road_m, |w| w.z_m);
        [self.q[0], self.q[1], self.q[2], w[0], w[1], w[2], w[3]]
    }

    /// q' of [`TwinSample::q7`]'s coordinates (the road's rate for a missing wheel).
    pub fn qd7(&self) -> [f64; 7] {
        let w = self.wheels.map_or(self.road_rate_m_s, |w| w.zd_m_s);
        [self.qd[0], self.qd[1], self.qd[2], w[0], w[1], w[2], w[3]]
    }
}

impl Twin {
    /// The centred-damper shift of each tire motor's target in the last step, m: c h a / (2 k) with
    /// a the relative acceleration of the tire joint over the step before, in a compensated run
    /// (zero otherwise). The spring acts as if the tire point stood this much higher; the tire body
    /// does not move. Tens of nanometres on the paper's roads.
    pub fn centring_offsets_m(&self) -> [f64; 4] {
        self.centring_offset_m
    }

    /// The force each tire joint's motor applied in the last substep of the last step, N (its
    /// impulse over h), positive when it pushes the chassis (or the wheel) up. Zero before the
    /// first step.
    pub fn joint_forces_n(&self) -> [f64; 4] {
        let h = self.config.substep_s();
        self.tire_joints.map(|j| {
            self.impulse_joints.get(j).map_or(0.0, |joint| {
                JOINT_IMPULSE_SIGN * joint.data.motors[JointAxis::LinZ as usize].impulse / h
            })
        })
    }

    /// The state now.
    pub fn sample(&self) -> TwinSample {
        let rb = &self.bodies[self.chassis];
        let (p, r) = (rb.translation(), *rb.rotation());
        // Item 3 (kick-drift): rapier's velocities lag the positions by half a substep; (h/2) times
        // the last step's acceleration brings them to the sample time (second order).
        let lag_s = if self.kick_drift {
            0.5 * self.config.substep_s()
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
        let (th1d, th2d) = pitch_roll_rates(&chassis, [omega.x, omega.y, omega.z]);
        let corners_m = chassis.corners_m(&self.machine);
        let wheels = self.wheels.as_ref().map(|wheels| {
            let axis = r * Vector::Z;
            let axis_rate = omega.cross(axis);
            let mut out = WheelState {
                z_m: [0.0; 4],
                zd_m_s: [0.0; 4],
                travel_m: [0.0; 4],
                travel_rate_m_s: [0.0; 4],
                suspension_force_n: [0.0; 4],
                actuator_n: self.actuator_n,
                centres_m: [[0.0; 3]; 4],
            };
            for (i, &[x, y]) in self.wheel_xy_m.iter().enumerate() {
                let pw = self.bodies[wheels.bodies[i]].translation();
                let vw = wheels.vel[i] + lag_s * wheels.acc[i];
                let arm = r * Vector::new(x, y, 0.0);
                let corner = p + arm;
                let corner_vel = vel + omega.cross(arm);
                out.z_m[i] = pw.z - RIDE_HEIGHT_M;
                out.zd_m_s[i] = vw.z;
                // d = axis . (p_w - corner), the joint's coordinate; s = -d.
                let travel = -axis.dot(pw - corner);
                let rate = -(axis.dot(vw - corner_vel) + axis_rate.dot(pw - corner));
                out.travel_m[i] = travel;
                out.travel_rate_m_s[i] = rate;
                out.suspension_force_n[i] =
                    wheels.body_load_n[i] - wheels.k_s_n_m[i] * travel - wheels.c_s_n_s_m[i] * rate
                        + self.actuator_n[i];
                out.centres_m[i] = [pw.x, pw.y, pw.z];
            }
            out
        });
        let mut deflection_m = [0.0; 4];
        let mut deflection_rate_m_s = [0.0; 4];
        let mut tire_force_n = [0.0; 4];
        let mut tire_points_m = [[0.0; 3]; 4];
        let (k, c) = (self.machine.k_n_m, self.machine.c_n_s_m);
        for i in 0..4 {
            // Body 2 of the tire joint: its height above rest and its vertical velocity.
            let (top_m, top_vz) = match &wheels {
                Some(w) => (w.z_m[i], w.zd_m_s[i]),
                None => {
                    let arm = [corners_m[i][0] - p.x, corners_m[i][1] - p.y, corners_m[i][2] - p.z];
                    (
                        corners_m[i][2] - RIDE_HEIGHT_M,
                        vel.z + omega.cross(Vector::from(arm)).z,
                    )
                }
            };
            deflection_m[i] = top_m - self.road_m[i];
            deflection_rate_m_s[i] = top_vz - self.road_rate_m_s[i];
            tire_force_n[i] = if self.tire_on[i] {
                self.tire_load_n[i] - k * deflection_m[i] - c * deflection_rate_m_s[i]
            } else {
                0.0
            };
            // The contact point on the road: the tire body.
            let t = self.bodies[self.tires[i]].translation();
            tire_points_m[i] = [t.x, t.y, t.z];
        }
        // The seat: v_c + omega x (R r), r its position in the body frame.
        let seat_arm = Vector::from(chassis.rotate(self.machine.seat.position_m()));
        let seat_velocity = vel + omega.cross(seat_arm);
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
            seat_velocity_m_s: [seat_velocity.x, seat_velocity.y, seat_velocity.z],
            wheels,
        }
    }
}
