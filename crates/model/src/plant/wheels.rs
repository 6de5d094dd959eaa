//! The matrices of the 7-DOF full-vehicle model: M, C, K, the road input matrices Kr, Cr and the
//! actuator input matrix F.

use nalgebra::{Complex, SMatrix, SVector};
use ridecheck_machine::{Machine, Suspension, Wheel};

use crate::plant::{LinearPlant, wheel_matrix};

/// 7x7 matrices of the 7-DOF model.
pub type Matrix7 = SMatrix<f64, 7, 7>;
/// 7x4 input matrices (columns in wheel order fd, fs, sd, ss).
pub type Matrix7x4 = SMatrix<f64, 7, 4>;
/// A vector of the 7 coordinates q = (z, th1, th2, z_fd, z_fs, z_sd, z_ss).
pub type Vector7 = SVector<f64, 7>;

/// Number of coordinates of the 7-DOF model.
pub const WHEELED_DOF: usize = 7;

/// Index of the first wheel coordinate in q (z_fd); wheel w is at `WHEEL_OFFSET + w.index()`.
pub const WHEEL_OFFSET: usize = 3;

/// The linear 7-DOF system M q'' + C q' + K q = Kr h + Cr h' + F u, with q = (z, th1, th2, z_fd,
/// z_fs, z_sd, z_ss) (body heave, pitch, roll, then the four wheel displacements in wheel order), h
/// the road heights under the wheels and u the actuator forces, all measured from the static
/// equilibrium on a flat road.
///
/// # Model
/// The body is the paper's rigid body (eq. 3: T_body = (m z'^2 + J1 th1'^2 + J2 th2'^2) / 2) whose
/// corner w rises by B_w q_body = z + x_w th1 + s_w l th2 (eq. 2, the row `Machine::corner_row(w)`;
/// x_w = +l1 front, -l2 rear, s_w = +1 right, -1 left). Between corner w and wheel w (unsprung mass
/// m_u, its own coordinate z_w) sit the suspension spring k_s and damper c_s of its axle; between
/// the wheel and the road sit the machine's tire k, c (eq. 4-5 with the wheel in place of the body
/// corner). The suspension travel (extension) of corner w is s_w = B_w q_body - z_w, the tire
/// deflection d_w = z_w - h_w. The energies
/// ```text
/// T = T_body + (1/2) sum_w m_u,w z_w'^2
/// V = (1/2) sum_w k_s,w s_w^2 + (1/2) sum_w k d_w^2
/// D = (1/2) sum_w c_s,w s_w'^2 + (1/2) sum_w c d_w'^2
/// ```
/// give by Lagrange's equations, with Ks = diag(k_s,w), Cs = diag(c_s,w) and B the 4x3 wheel matrix
/// of eq. (2):
/// ```text
/// M = diag(m, J1, J2, m_u,fd, m_u,fs, m_u,sd, m_u,ss)
/// K = [ B^T Ks B   -B^T Ks  ]     C = [ B^T Cs B   -B^T Cs  ]
///     [ -Ks B      Ks + k I ]         [ -Cs B      Cs + c I ]
/// Kr = [ 0 ; k I ]   Cr = [ 0 ; c I ]   F = [ B^T ; -I ]      (7x4 each)
/// ```
/// The actuator force u_w acts between body corner w and wheel w, equal and opposite, positive
/// pushing them apart: +u_w upwards on the corner (generalized force B_w^T u_w on the body) and -u_w
/// on the wheel. This is the full-car ride model of the vertical-dynamics literature: a sprung body
/// with heave, pitch and roll on four unsprung masses, each on a suspension spring and damper and a
/// tire spring (and damper), the seven coordinates in the order front right, front left, rear right,
/// rear left (as here); see the "Vertical Car Model" (full-car model) of the pymycar documentation,
/// <https://pymycar.readthedocs.io/en/stable/theory/vertical_models/full_car_model.html>, and for
/// the actuator placed between the body and the wheel assembly the quarter-car model of MathWorks'
/// "Robust Control of Active Suspension" example. No textbook chapter was found to cite here.
///
/// With k_s -> infinity and m_u -> 0 the wheels follow the corners and the body part reduces to the
/// paper's derived 3-DOF system (K = k B^T B, C = c B^T B, Kr = k B^T, Cr = c B^T).
///
/// m here is the sprung mass (the machine's `mass_kg`); the total mass is m + sum m_u.
#[derive(Debug, Clone, PartialEq)]
pub struct WheeledMatrices {
    /// M (7x7, diagonal).
    pub mass: Matrix7,
    /// C (7x7, symmetric).
    pub damping: Matrix7,
    /// K (7x7, symmetric).
    pub stiffness: Matrix7,
    /// Kr (7x4): road height forcing.
    pub road_stiffness: Matrix7x4,
    /// Cr (7x4): road rate forcing.
    pub road_damping: Matrix7x4,
    /// F (7x4): actuator force forcing.
    pub actuator: Matrix7x4,
    /// B (4x3): the wheel matrix of eq. (2), corner rise = B q_body.
    pub wheel: SMatrix<f64, 4, 3>,
    /// k_s per wheel, N/m (wheel order).
    pub k_s_n_m: [f64; 4],
    /// c_s per wheel, N s/m.
    pub c_s_n_s_m: [f64; 4],
    /// Tire k, N/m (the machine's).
    pub k_n_m: f64,
    /// Tire c, N s/m.
    pub c_n_s_m: f64,
}

impl WheeledMatrices {
    /// Builds the 7-DOF matrices of `machine` (body m, J1, J2, l1, l2, l; tire k, c) on
    /// `suspension` (per axle m_u, k_s, c_s); see [`WheeledMatrices`] for the model.
    pub fn new(machine: &Machine, suspension: &Suspension) -> WheeledMatrices {
        let wheel = wheel_matrix(machine);
        let per_wheel = |f: fn(&ridecheck_machine::AxleSuspension) -> f64| Wheel::ALL.map(|w| f(suspension.of(w)));
        let m_u = per_wheel(|a| a.m_u_kg);
        let k_s = per_wheel(|a| a.k_s_n_m);
        let c_s = per_wheel(|a| a.c_s_n_s_m);
        let (k, c) = (machine.k_n_m, machine.c_n_s_m);
        let mut mass = Matrix7::zeros();
        mass[(0, 0)] = machine.mass_kg;
        mass[(1, 1)] = machine.j1_pitch_kg_m2;
        mass[(2, 2)] = machine.j2_roll_kg_m2;
        for i in 0..4 {
            mass[(WHEEL_OFFSET + i, WHEEL_OFFSET + i)] = m_u[i];
        }
        let coupled = |spring: [f64; 4], tire: f64| {
            let s = SMatrix::<f64, 4, 4>::from_diagonal(&nalgebra::Vector4::from(spring));
            let mut out = Matrix7::zeros();
            out.fixed_view_mut::<3, 3>(0, 0)
                .copy_from(&(wheel.transpose() * s * wheel));
            let body_wheel = -(wheel.transpose() * s);
            out.fixed_view_mut::<3, 4>(0, WHEEL_OFFSET).copy_from(&body_wheel);
            out.fixed_view_mut::<4, 3>(WHEEL_OFFSET, 0)
                .copy_from(&body_wheel.transpose());
            for i in 0..4 {
                out[(WHEEL_OFFSET + i, WHEEL_OFFSET + i)] = spring[i] + tire;
            }
            out
        };
        let road = |tire: f64| {
            let mut out = Matrix7x4::zeros();
            for i in 0..4 {
                out[(WHEEL_OFFSET + i, i)] = tire;
            }
            out
        };
        let mut actuator = Matrix7x4::zeros();
        actuator.fixed_view_mut::<3, 4>(0, 0).copy_from(&wheel.transpose());
        for i in 0..4 {
            actuator[(WHEEL_OFFSET + i, i)] = -1.0;
        }
        WheeledMatrices {
            mass,
            damping: coupled(c_s, c),
            stiffness: coupled(k_s, k),
            road_stiffness: road(k),
            road_damping: road(c),
            actuator,
            wheel,
            k_s_n_m: k_s,
            c_s_n_s_m: c_s,
            k_n_m: k,
            c_n_s_m: c,
        }
    }

    /// Diagonal of M: (m, J1, J2, m_u per wheel).
    pub fn mass_diagonal(&self) -> [f64; 7] {
        std::array::from_fn(|i| self.mass[(i, i)])
    }

    /// Suspension travel (extension) per corner, s_w = B_w q_body - z_w, m.
    pub fn suspension_travel(&self, q: &Vector7) -> [f64; 4] {
        let corners = self.wheel * q.fixed_rows::<3>(0);
        std::array::from_fn(|i| corners[i] - q[WHEEL_OFFSET + i])
    }

    /// The static response q = K^-1 (Kr h + F u) to road heights `road_m` and actuator forces
    /// `actuator_n` held constant.
    pub fn static_response(&self, road_m: [f64; 4], actuator_n: [f64; 4]) -> [f64; 7] {
        let rhs =
            self.road_stiffness * nalgebra::Vector4::from(road_m) + self.actuator * nalgebra::Vector4::from(actuator_n);
        let q = self
            .stiffness
            .cholesky()
            .expect("K is positive definite for positive k, k_s, l1, l2, l")
            .solve(&rhs);
        q.into()
    }
}

impl LinearPlant<7> for WheeledMatrices {
    plant_fields!(7);
    fn variant_name(&self) -> &'static str {
        "wheeled"
    }
    /// The wheel coordinates: the tire sits between the wheel and the road, d_w = z_w - h_w.
    fn tire_rows(&self) -> SMatrix<f64, 4, 7> {
        SMatrix::from_fn(|i, j| if j == WHEEL_OFFSET + i { 1.0 } else { 0.0 })
    }
    fn actuator(&self) -> Matrix7x4 {
        self.actuator
    }
    /// diag(1 / m_i).
    fn inverse_mass(&self) -> Matrix7 {
        Matrix7::from_diagonal(&Vector7::from(self.mass_diagonal().map(|m| 1.0 / m)))
    }
    /// Row i divided by m_i.
    fn rates(&self) -> (Matrix7, Matrix7) {
        let md = self.mass_diagonal();
        (
            Matrix7::from_fn(|i, j| self.stiffness[(i, j)] / md[i]),
            Matrix7::from_fn(|i, j| self.damping[(i, j)] / md[i]),
        )
    }
    /// By LU, `None` also where the solution is not finite.
    fn solve_dynamic<const C: usize>(
        dynamic: SMatrix<Complex<f64>, 7, 7>,
        forcing: SMatrix<Complex<f64>, 7, C>,
    ) -> Option<SMatrix<Complex<f64>, 7, C>> {
        dynamic
            .lu()
            .solve(&forcing)
            .filter(|q| q.iter().all(|x| x.re.is_finite() && x.im.is_finite()))
    }
}

/// The 3-DOF matrices that the 7-DOF model tends to as k_s -> infinity and m_u -> 0: the paper's
/// derived system ([`crate::Matrices::new`] with [`crate::Variant::Derived`]).
pub fn rigid_limit(machine: &Machine) -> crate::Matrices {
    crate::Matrices::new(machine, crate::Variant::Derived)
}

#[cfg(test)]
mod tests {
    use super::*;
    use ridecheck_machine::AxleSuspension;

    /// Sums of a few products of entries of order 1e6: rounding only.
    const ENTRY_REL_TOL: f64 = 1e-14;

    fn suspension() -> Suspension {
        Suspension {
            front: AxleSuspension {
                m_u_kg: 150.0,
                k_s_n_m: 1.5e5,
                c_s_n_s_m: 8e3,
                travel_m: None,
            },
            rear: AxleSuspension {
                m_u_kg: 120.0,
                k_s_n_m: 2.0e5,
                c_s_n_s_m: 6e3,
                travel_m: None,
            },
        }
    }

    #[test]
    fn rigid_motions_of_the_road_strain_nothing() {
        // A road raised by 1 (or tilted by a pitch or roll angle) with the body and wheels following
        // rigidly: every spring force vanishes, K q = Kr h.
        let machine = Machine {
            l1_m: 1.5,
            l2_m: 2.5,
            ..Machine::paper_mmt45()
        };
        let m = WheeledMatrices::new(&machine, &suspension());
        for body in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
            let corners = m.wheel * nalgebra::Vector3::from(body);
            let q = Vector7::from_fn(|i, _| if i < 3 { body[i] } else { corners[i - 3] });
            let h = nalgebra::Vector4::from_fn(|i, _| corners[i]);
            let err = (m.stiffness * q - m.road_stiffness * h).norm() / m.stiffness.norm();
            assert!(err < ENTRY_REL_TOL, "{body:?}: {err:e}");
            let err = (m.damping * q - m.road_damping * h).norm() / m.damping.norm();
            assert!(err < ENTRY_REL_TOL, "{body:?}: {err:e}");
        }
        assert_eq!(m.stiffness, m.stiffness.transpose());
        assert_eq!(m.damping, m.damping.transpose());
        assert!(m.stiffness.cholesky().is_some());
    }

    #[test]
    fn actuator_forces_are_internal() {
        // Equal and opposite forces: no net vertical force (heave row + wheel rows sum to 0).
        let m = WheeledMatrices::new(&Machine::paper_mmt45(), &suspension());
        for j in 0..4 {
            let net = m.actuator[(0, j)] + (0..4).map(|i| m.actuator[(WHEEL_OFFSET + i, j)]).sum::<f64>();
            assert_eq!(net, 0.0);
        }
        assert_eq!(m.mass_diagonal()[3..], [150.0, 150.0, 120.0, 120.0]);
    }
}
