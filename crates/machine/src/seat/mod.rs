//! The operator's seat point ([`Seat`]): where comfort (ISO 2631-1) is evaluated, given relative to
//! the centre of mass in the body frame, and the linearised kinematics of eq. (2) that carry the
//! generalized accelerations q'' to it.

/// The keys of the optional `[seat]` table of a machine file, in file order.
pub const SEAT_KEYS: [&str; 3] = ["x_m", "y_m", "z_m"];

/// The operator's seat point relative to the centre of mass, in the body frame (x forward, y left,
/// z up), m.
///
/// The default ([`Seat::CENTRE_OF_MASS`], when a machine file has no `[seat]` table) is the centre
/// of mass itself: the paper reports the accelerations at the centre of mass (eq. 2, Fig. 4-5) and
/// gives no seat position, so this default keeps the comfort figures on the paper's own output and
/// invents no geometry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Seat {
    /// Forward of the centre of mass, m.
    pub x_m: f64,
    /// Left of the centre of mass, m.
    pub y_m: f64,
    /// Above the centre of mass, m.
    pub z_m: f64,
}

impl Default for Seat {
    fn default() -> Seat {
        Seat::CENTRE_OF_MASS
    }
}

impl Seat {
    /// The centre of mass, (0, 0, 0): the default (see [`Seat`] for why).
    pub const CENTRE_OF_MASS: Seat = Seat {
        x_m: 0.0,
        y_m: 0.0,
        z_m: 0.0,
    };

    /// The point in the body frame, (x, y, z) m.
    pub fn position_m(&self) -> [f64; 3] {
        [self.x_m, self.y_m, self.z_m]
    }

    /// The seat's acceleration in the body's axes (x fore-aft, y lateral, z vertical), m/s^2, for the
    /// generalized accelerations `qdd` = (z'', th1'', th2''), by the linearised rigid-body kinematics
    /// with the signs of eq. (2):
    ///
    /// a_x = -h th1'', a_y = +h th2'', a_z = z'' + x th1'' - y th2''
    ///
    /// with (x, y, h) the seat's position. The first order of the pose of
    /// [`BodyPose::from_q`](crate::BodyPose::from_q) (R = Ry(-th1) Rx(-th2)): a body point p moves by
    /// R p - p = (-h th1, h th2, x th1 - y th2) + O(th^2), whose vertical part is the corner rise of
    /// eq. (2) ([`Machine::corner_row`]: z + x_w th1 + s_w l th2 with y_w = -s_w l). This is the
    /// linearisation: the centripetal terms (omega^2 r) and the products of angles and angular
    /// accelerations are dropped, as the paper's model drops them, and the body axes are taken
    /// parallel to the world's. Kinematic acceleration only: the component of gravity a tilted
    /// accelerometer would also sense (g sin th) is not included.
    pub fn linear_accel_m_s2(&self, qdd: [f64; 3]) -> [f64; 3] {
        self.kinematics()
            .map(|row| row[0] * qdd[0] + row[1] * qdd[1] + row[2] * qdd[2])
    }

    /// The matrix L of [`Seat::linear_accel_m_s2`], a = L q'': rows the seat axes (x, y, z), columns
    /// the coordinates (z, th1, th2). A frequency response to the seat is L times that to q''.
    pub fn kinematics(&self) -> [[f64; 3]; 3] {
        [[0.0, -self.z_m, 0.0], [0.0, 0.0, self.z_m], [1.0, self.x_m, -self.y_m]]
    }
}

#[cfg(test)]
mod tests;
