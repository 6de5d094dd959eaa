//! The chassis' pitch and roll rates: the exact time derivatives of `BodyPose::pitch_roll_rad`
//! (R = Ry(-th1) Rx(-th2), the signs of eq. 2) for an angular velocity, and their inverse.

use rapier3d::math::Vector;
use ridecheck_machine::BodyPose;

/// (th1', th2') of a chassis at `pose` turning at world angular velocity `omega_rad_s`: the exact
/// time derivatives of `BodyPose::pitch_roll_rad` (th1 = asin f_z, th2 = atan2(r_z, u_z) with f, r,
/// u the body's forward, right and up axes, whose rates are omega x axis).
pub fn pitch_roll_rates(pose: &BodyPose, omega_rad_s: [f64; 3]) -> (f64, f64) {
    let f = pose.rotate([1.0, 0.0, 0.0]);
    let r = pose.rotate([0.0, -1.0, 0.0]);
    let u = pose.rotate([0.0, 0.0, 1.0]);
    let omega = Vector::from(omega_rad_s);
    let fd = omega.cross(Vector::from(f));
    let rd = omega.cross(Vector::from(r));
    let ud = omega.cross(Vector::from(u));
    let th1d = fd.z / (1.0 - f[2] * f[2]).sqrt();
    let th2d = (u[2] * rd.z - r[2] * ud.z) / (r[2] * r[2] + u[2] * u[2]);
    (th1d, th2d)
}

/// The world angular velocity with no yaw component (yaw is locked) that gives the pose the angle
/// rates (th1', th2'): solves the 2x2 linear system of [`pitch_roll_rates`].
pub(crate) fn omega_for_rates(pose: &BodyPose, th1d: f64, th2d: f64) -> [f64; 3] {
    let (a11, a21) = pitch_roll_rates(pose, [1.0, 0.0, 0.0]);
    let (a12, a22) = pitch_roll_rates(pose, [0.0, 1.0, 0.0]);
    let det = a11 * a22 - a12 * a21;
    [(th1d * a22 - a12 * th2d) / det, (a11 * th2d - a21 * th1d) / det, 0.0]
}
