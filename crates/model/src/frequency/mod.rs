//! Steady state under sinusoidal road inputs, exactly: the frequency response of eq. (6).
//!
//! With z_r = Re(Z e^(i w t)) (one complex amplitude Z_w per wheel, its phase carrying any delay),
//! the steady state of M q'' + C q' + K q = Kr z_r + Cr z_r' is q = Re(Q e^(i w t)) with
//! ```text
//! Q = H(i w) Z,   H(i w) = (K - w^2 M + i w C)^-1 (Kr + i w Cr)      (3x4)
//! ```
//! and each tire's dynamic force on the machine -k delta - c delta' (eq. 2, 4-5) has the amplitude
//! F_w = -(k + i w c) (B Q - Z)_w. No time stepping is involved: these are the exact amplitudes.

use nalgebra::{Complex, SMatrix, Vector3, Vector4};
use ridecheck_machine::Machine;

use crate::plant::{LinearPlant, Matrices};

mod wheels;

pub use wheels::{WheeledFrf, wheeled_frequency_response};

/// Complex amplitudes of a steady sinusoidal response at pulsation `omega_rad_s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadyState {
    /// The pulsation w, rad/s.
    pub omega_rad_s: f64,
    /// The road amplitudes Z_w under the wheels, m (wheel order).
    pub road_m: [Complex<f64>; 4],
    /// Q = (z m, th1 rad, th2 rad).
    pub q: [Complex<f64>; 3],
    /// Q'' = -w^2 Q.
    pub qdd: [Complex<f64>; 3],
    /// Tire deflections B Q - Z (eq. 2), m.
    pub deflection_m: [Complex<f64>; 4],
    /// Dynamic tire forces on the machine -(k + i w c)(B Q - Z), N.
    pub dynamic_force_n: [Complex<f64>; 4],
}

/// H(i w) = (K - w^2 M + i w C)^-1 (Kr + i w Cr) of either plant: the complex amplitude of q per
/// unit road amplitude under each wheel (columns in wheel order).
///
/// # Panics
/// If K - w^2 M + i w C is singular (undamped and w exactly a natural pulsation).
pub fn frequency_response<const N: usize>(
    plant: &impl LinearPlant<N>,
    omega_rad_s: f64,
) -> SMatrix<Complex<f64>, N, 4> {
    try_frequency_response(plant, omega_rad_s)
        .expect("K - w^2 M + i w C is regular for w off the undamped natural pulsations")
}

/// [`frequency_response`], or `None` where K - w^2 M + i w C is singular (undamped and w exactly a
/// natural pulsation).
pub fn try_frequency_response<const N: usize, P: LinearPlant<N>>(
    plant: &P,
    omega_rad_s: f64,
) -> Option<SMatrix<Complex<f64>, N, 4>> {
    P::solve_dynamic(dynamic_stiffness(plant, omega_rad_s), road_forcing(plant, omega_rad_s))
}

/// K - w^2 M + i w C (M diagonal in both plants).
fn dynamic_stiffness<const N: usize>(plant: &impl LinearPlant<N>, w: f64) -> SMatrix<Complex<f64>, N, N> {
    let (k, md, c) = (plant.stiffness(), plant.mass_diagonal(), plant.damping());
    let m = |i: usize, j: usize| if i == j { md[i] } else { 0.0 };
    SMatrix::from_fn(|i, j| Complex::new(k[(i, j)] - m(i, j) * (w * w), c[(i, j)] * w))
}

/// Kr + i w Cr.
fn road_forcing<const N: usize>(plant: &impl LinearPlant<N>, w: f64) -> SMatrix<Complex<f64>, N, 4> {
    let (kr, cr) = (plant.road_stiffness(), plant.road_damping());
    SMatrix::from_fn(|i, j| Complex::new(kr[(i, j)], w * cr[(i, j)]))
}

/// The steady state of `matrices` (built for `machine`) at `omega_rad_s` under the road amplitudes
/// `road_m` (complex, wheel order). Tire forces use the machine's k and c per tire (eq. 4-5), for
/// either variant, as [`crate::response::ExactStepper`] does.
pub fn steady_state(
    machine: &Machine,
    matrices: &Matrices,
    omega_rad_s: f64,
    road_m: [Complex<f64>; 4],
) -> SteadyState {
    let h = frequency_response(matrices, omega_rad_s);
    let z = Vector4::from(road_m);
    let q: Vector3<Complex<f64>> = h * z;
    let b = matrices.wheel.map(|x| Complex::new(x, 0.0));
    let delta = b * q - z;
    let tire = Complex::new(machine.k_n_m, omega_rad_s * machine.c_n_s_m);
    let w2 = omega_rad_s * omega_rad_s;
    SteadyState {
        omega_rad_s,
        road_m,
        q: [q[0], q[1], q[2]],
        qdd: [q[0] * -w2, q[1] * -w2, q[2] * -w2],
        deflection_m: [delta[0], delta[1], delta[2], delta[3]],
        dynamic_force_n: [0, 1, 2, 3].map(|i| -tire * delta[i]),
    }
}
