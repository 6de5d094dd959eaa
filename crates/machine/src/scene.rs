//! Plain data for 3-D views: body poses and the height grid of the road, in the world frame
//! (x forward, y left, z up). Shared so that the recorder needs neither model.

use crate::frame::{RIDE_HEIGHT_M, Wheel};
use crate::machine::Machine;

/// A rigid-body pose in the world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyPose {
    /// Position of the centre of mass, m.
    pub translation_m: [f64; 3],
    /// Orientation as a unit quaternion (x, y, z, w).
    pub quaternion_xyzw: [f64; 4],
}

impl BodyPose {
    /// The pose of a chassis in generalized coordinates q = (z, th1, th2) with its centre of mass at
    /// world x `x_m` and height [`RIDE_HEIGHT_M`] + z.
    ///
    /// The orientation, shared by the twin and the views, is R = Ry(-th1) Rx(-th2): Tait-Bryan angles,
    /// pitch about the lateral axis then roll about the body's longitudinal axis, with the minus signs
    /// that make th1 nose-up and th2 right-side-up positive as in eq. (2). The corner at body
    /// (x, y, 0) then rises by x sin th1 - y sin th2 cos th1 exactly; eq. (2) is its linearization.
    pub fn from_q(x_m: f64, q: [f64; 3]) -> BodyPose {
        let [z, th1, th2] = q;
        // Rx(-th2): roll, right side up; then Ry(-th1): nose up. Quaternion product qy * qx.
        let (sx, cx) = (-th2 / 2.0).sin_cos();
        let (sy, cy) = (-th1 / 2.0).sin_cos();
        // qy = (0, sy, 0, cy), qx = (sx, 0, 0, cx); qy * qx:
        let x = cy * sx;
        let y = sy * cx;
        let z_q = -sy * sx;
        let w = cy * cx;
        BodyPose {
            translation_m: [x_m, 0.0, RIDE_HEIGHT_M + z],
            quaternion_xyzw: [x, y, z_q, w],
        }
    }

    /// Rotates a body-frame vector into the world frame.
    pub fn rotate(&self, v: [f64; 3]) -> [f64; 3] {
        let [qx, qy, qz, qw] = self.quaternion_xyzw;
        // v' = v + 2 w (u x v) + 2 u x (u x v), u = (qx, qy, qz)
        let u = [qx, qy, qz];
        let cross = |a: [f64; 3], b: [f64; 3]| {
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        };
        let t = cross(u, v).map(|c| 2.0 * c);
        let ut = cross(u, t);
        [
            v[0] + qw * t[0] + ut[0],
            v[1] + qw * t[1] + ut[1],
            v[2] + qw * t[2] + ut[2],
        ]
    }

    /// Rotates a world-frame vector into the body frame (the inverse of [`BodyPose::rotate`]: R^T v).
    pub fn rotate_inverse(&self, v: [f64; 3]) -> [f64; 3] {
        let [qx, qy, qz, qw] = self.quaternion_xyzw;
        BodyPose {
            quaternion_xyzw: [-qx, -qy, -qz, qw],
            ..*self
        }
        .rotate(v)
    }

    /// Exact pitch and roll of the pose, the inverse of [`BodyPose::from_q`] (no small-angle
    /// shortcut): th1 = asin(z of the body's forward axis), th2 = atan2(z of the body's right axis,
    /// z of the body's up axis).
    pub fn pitch_roll_rad(&self) -> (f64, f64) {
        let forward = self.rotate([1.0, 0.0, 0.0]);
        let right = self.rotate([0.0, -1.0, 0.0]);
        let up = self.rotate([0.0, 0.0, 1.0]);
        (forward[2].clamp(-1.0, 1.0).asin(), right[2].atan2(up[2]))
    }

    /// World position of a point given in the body frame, m.
    pub fn transform_point(&self, p_body_m: [f64; 3]) -> [f64; 3] {
        let r = self.rotate(p_body_m);
        [
            r[0] + self.translation_m[0],
            r[1] + self.translation_m[1],
            r[2] + self.translation_m[2],
        ]
    }

    /// World positions of the four chassis corners above the wheels (in the plane of the centre
    /// of mass, as in eq. 2), in wheel order.
    pub fn corners_m(&self, machine: &Machine) -> [[f64; 3]; 4] {
        Wheel::ALL.map(|w| self.transform_point([machine.wheel_x_m(w), machine.wheel_y_m(w), 0.0]))
    }
}

/// A regular grid of road heights, as the twin's heightfield holds it.
#[derive(Debug, Clone, PartialEq)]
pub struct HeightGrid {
    /// x of the first column, m.
    pub x0_m: f64,
    /// Column spacing, m.
    pub dx_m: f64,
    /// Number of columns (along x).
    pub nx: usize,
    /// y of the first row, m.
    pub y0_m: f64,
    /// Row spacing, m.
    pub dy_m: f64,
    /// Number of rows (along y).
    pub ny: usize,
    /// Heights, m, row-major: `heights_m[iy * nx + ix]` is at (x0 + ix dx, y0 + iy dy).
    pub heights_m: Vec<f64>,
}

/// The 3-D motion of a twin run, sampled like its trace.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scene {
    /// Chassis pose per sample.
    pub chassis: Vec<BodyPose>,
    /// Chassis corner above each wheel per sample (world, m).
    pub corners_m: Vec<[[f64; 3]; 4]>,
    /// Tire contact point on the road per sample (world, m).
    pub tire_points_m: Vec<[[f64; 3]; 4]>,
    /// Centre of each wheel body per sample (world, m), on a machine with an axle suspension;
    /// empty otherwise (the tires then hang from the corners).
    pub wheels_m: Vec<[[f64; 3]; 4]>,
}

impl Scene {
    /// Bytes one sample takes on `machine`: the element of every per-sample vector, the wheel
    /// centres only with an axle suspension (destructured, as [`Trace::bytes_per_sample`](crate::Trace::bytes_per_sample)).
    pub fn bytes_per_sample(machine: &Machine) -> usize {
        fn element<T>(_: &[T]) -> usize {
            std::mem::size_of::<T>()
        }
        let Scene {
            chassis,
            corners_m,
            tire_points_m,
            wheels_m,
        } = Scene::default();
        let wheels = if machine.suspension.is_some() {
            element(&wheels_m)
        } else {
            0
        };
        element(&chassis) + element(&corners_m) + element(&tire_points_m) + wheels
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pose_round_trips_pitch_and_roll_with_eq2_signs() {
        let m = Machine::paper_mmt45();
        for (th1, th2) in [(0.1, 0.0), (0.0, 0.1), (0.2, -0.3), (-0.05, 0.07)] {
            let pose = BodyPose::from_q(3.0, [0.01, th1, th2]);
            let (a, b) = pose.pitch_roll_rad();
            assert!(
                (a - th1).abs() < 1e-12 && (b - th2).abs() < 1e-12,
                "{a} {b} vs {th1} {th2}"
            );
            let c = pose.corners_m(&m);
            // Front rises with th1, right rises with th2 (eq. 2).
            if th1 > 0.0 && th2 == 0.0 {
                assert!(c[Wheel::FrontRight.index()][2] > pose.translation_m[2]);
            }
            if th2 > 0.0 && th1 == 0.0 {
                assert!(c[Wheel::FrontRight.index()][2] > pose.translation_m[2]);
                assert!(c[Wheel::FrontLeft.index()][2] < pose.translation_m[2]);
            }
        }
    }
}
