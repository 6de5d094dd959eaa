//! The frequency response of the 7-DOF model: with h_r = Re(Z e^(i w t)) and u = Re(U e^(i w t)),
//! the steady state is q = Re(Q e^(i w t)) with
//! ```text
//! Q = (K - w^2 M + i w C)^-1 [(Kr + i w Cr) Z + F U]
//! ```
//! (as [`crate::frequency::frequency_response`] for the 3-DOF model). No time stepping: exact amplitudes.

use nalgebra::{Complex, SMatrix};

use crate::plant::{LinearPlant, WHEEL_OFFSET, WheeledMatrices};

/// Complex 7x8 transfer matrix: rows q, columns the 4 road inputs then the 4 actuators.
type Transfer7 = SMatrix<Complex<f64>, 7, 8>;
/// Complex 4x8 transfer matrix: rows per wheel, columns as [`Transfer7`].
type Transfer4 = SMatrix<Complex<f64>, 4, 8>;

/// H(i w) of the 7-DOF model at one pulsation. Columns 0..4: a unit road height (m) under wheel
/// fd, fs, sd, ss; columns 4..8: a unit actuator force (N) at wheel fd, fs, sd, ss.
#[derive(Debug, Clone, PartialEq)]
pub struct WheeledFrf {
    /// w, rad/s.
    pub omega_rad_s: f64,
    /// Q per unit input (7x8).
    pub q: Transfer7,
    /// Q'' = -w^2 Q.
    pub qdd: Transfer7,
    /// Dynamic force of each tire on its wheel, -(k + i w c)(Q_w - Z_w), N.
    pub tire_force_n: Transfer4,
    /// Suspension travel S_w = B_w Q_body - Q_w, m.
    pub suspension_travel_m: Transfer4,
    /// Dynamic force of each suspension and actuator on its body corner,
    /// -(k_s + i w c_s) S_w + U_w, N.
    pub suspension_force_n: Transfer4,
}

/// H(i w) of the 7-DOF model ([`WheeledFrf`]), or `None` where K - w^2 M + i w C is singular
/// (undamped at a natural pulsation).
pub fn wheeled_frequency_response(matrices: &WheeledMatrices, omega_rad_s: f64) -> Option<WheeledFrf> {
    let w = omega_rad_s;
    let road = super::road_forcing(matrices, w);
    let forcing = Transfer7::from_fn(|i, j| {
        if j < 4 {
            road[(i, j)]
        } else {
            Complex::new(matrices.actuator[(i, j - 4)], 0.0)
        }
    });
    let q = WheeledMatrices::solve_dynamic(super::dynamic_stiffness(matrices, w), forcing)?;
    let qdd = q * Complex::new(-w * w, 0.0);
    let b = matrices.wheel;
    let travel = Transfer4::from_fn(|i, j| {
        (0..3).map(|c| q[(c, j)] * b[(i, c)]).sum::<Complex<f64>>() - q[(WHEEL_OFFSET + i, j)]
    });
    let tire = Complex::new(matrices.k_n_m, w * matrices.c_n_s_m);
    let tire_force_n = Transfer4::from_fn(|i, j| {
        let road = if j == i { 1.0 } else { 0.0 };
        -tire * (q[(WHEEL_OFFSET + i, j)] - road)
    });
    let suspension_force_n = Transfer4::from_fn(|i, j| {
        let spring = Complex::new(matrices.k_s_n_m[i], w * matrices.c_s_n_s_m[i]);
        let actuator = if j == 4 + i { 1.0 } else { 0.0 };
        -spring * travel[(i, j)] + actuator
    });
    Some(WheeledFrf {
        omega_rad_s,
        q,
        qdd,
        tire_force_n,
        suspension_travel_m: travel,
        suspension_force_n,
    })
}
