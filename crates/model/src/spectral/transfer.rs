//! The transfer functions from each wheel and each track to the outputs, and the wheelbase filter.

use nalgebra::{Complex, SMatrix};
use ridecheck_machine::{Machine, Wheel};

use super::{OUTPUT_COUNT, Output, SpectralError};
use crate::frequency::try_frequency_response;
use crate::plant::{LinearPlant, SAME_ENTRY_REL_TOL};

/// A 13x4 complex matrix: rows are [`Output::ALL`], columns are wheels ([`Wheel::ALL`]).
pub type OutputMatrix = SMatrix<Complex<f64>, OUTPUT_COUNT, 4>;

/// The per-wheel transfer functions at one pulsation: output amplitude per unit road amplitude under
/// each wheel (see the `spectral` module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelTransfer {
    /// The pulsation w, rad/s.
    pub omega_rad_s: f64,
    /// Rows [`Output::ALL`], columns [`Wheel::ALL`]; units: output unit per m.
    pub h: OutputMatrix,
}

impl WheelTransfer {
    /// The transfer from the road under `wheel` to `output`.
    pub fn get(&self, output: Output, wheel: Wheel) -> Complex<f64> {
        self.h[(output.index(), wheel.index())]
    }
}

/// The per-wheel transfer functions of either plant (built for `machine`, whose k and c give the
/// tire forces, for either variant as [`crate::frequency::steady_state`] does) at `omega_rad_s`:
/// q and q'' the body's (z, th1, th2), the dynamic tire forces -(k + i w c)(D Q - Z) (eq. 2, 4-5;
/// D the plant's [`LinearPlant::tire_rows`]: the tire between the body corner and the road, or
/// with wheel coordinates between the wheel and the road), and the seat's accelerations L q''_body
/// (the linearised kinematics of [`ridecheck_machine::Seat::kinematics`]). The wheels' own motions
/// are not outputs.
pub fn wheel_transfer<const N: usize>(
    machine: &Machine,
    plant: &impl LinearPlant<N>,
    omega_rad_s: f64,
) -> Result<WheelTransfer, SpectralError> {
    let w = omega_rad_s;
    let q = try_frequency_response(plant, w).ok_or(SpectralError::Singular { omega_rad_s })?;
    let d = plant.tire_rows().map(|x| Complex::new(x, 0.0));
    let deflection = d * q - SMatrix::<Complex<f64>, 4, 4>::identity();
    let tire = Complex::new(-machine.k_n_m, -w * machine.c_n_s_m);
    let qdd = (q * Complex::new(-w * w, 0.0)).fixed_view::<3, 4>(0, 0).into_owned();
    let mut h = OutputMatrix::zeros();
    h.fixed_view_mut::<3, 4>(0, 0).copy_from(&q.fixed_view::<3, 4>(0, 0));
    h.fixed_view_mut::<3, 4>(3, 0).copy_from(&qdd);
    h.fixed_view_mut::<4, 4>(6, 0).copy_from(&(deflection * tire));
    let l = SMatrix::<f64, 3, 3>::from_fn(|r, c| machine.seat.kinematics()[r][c]).map(|x| Complex::new(x, 0.0));
    h.fixed_view_mut::<3, 4>(10, 0).copy_from(&(l * qdd));
    Ok(WheelTransfer { omega_rad_s, h })
}

/// The transfer functions from the two road tracks, measured at the front axle, at one pulsation
/// (see the `spectral` module docs for the delay and the symmetric/antisymmetric parts).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackTransfer {
    /// The pulsation w, rad/s.
    pub omega_rad_s: f64,
    /// H_y,L per [`Output::ALL`]: output per m of the left track (y > 0; wheels fs and ss).
    pub left: [Complex<f64>; OUTPUT_COUNT],
    /// H_y,R per [`Output::ALL`]: output per m of the right track (y < 0; wheels fd and sd).
    pub right: [Complex<f64>; OUTPUT_COUNT],
}

impl TrackTransfer {
    /// H_y,L.
    pub fn left_of(&self, output: Output) -> Complex<f64> {
        self.left[output.index()]
    }

    /// H_y,R.
    pub fn right_of(&self, output: Output) -> Complex<f64> {
        self.right[output.index()]
    }

    /// H_y,s = H_y,L + H_y,R: per m of the symmetric input s = (h_L + h_R)/2.
    pub fn symmetric_of(&self, output: Output) -> Complex<f64> {
        self.left_of(output) + self.right_of(output)
    }

    /// H_y,a = H_y,L - H_y,R: per m of the antisymmetric input a = (h_L - h_R)/2.
    pub fn antisymmetric_of(&self, output: Output) -> Complex<f64> {
        self.left_of(output) - self.right_of(output)
    }

    /// The one-sided PSD of `output` under inputs of PSD `track_m2_hz` each and cross-PSD
    /// `cross_m2_hz`: S (|H_L|^2 + |H_R|^2) + 2 S_LR Re(H_L conj(H_R)).
    pub fn psd(&self, output: Output, track_m2_hz: f64, cross_m2_hz: f64) -> f64 {
        let (l, r) = (self.left_of(output), self.right_of(output));
        track_m2_hz * (l.norm_sqr() + r.norm_sqr()) + 2.0 * cross_m2_hz * (l * r.conj()).re
    }
}

/// The wheelbase-filter frequencies of a machine (see the `spectral` module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct WheelbaseNotches {
    /// The wheelbase delay tau = (l1 + l2) / v, s.
    pub delay_s: f64,
    /// Zeros of 1 + e^(-i w tau), f = (2k + 1) / (2 tau): no heave or roll forcing from either track
    /// (any l1, l2), Hz, ascending.
    pub heave_roll_hz: Vec<f64>,
    /// Zeros of l1 - l2 e^(-i w tau), f = k / tau for k >= 1, which exist only for l1 = l2: no pitch
    /// forcing, Hz, ascending (empty for l1 != l2).
    pub pitch_hz: Vec<f64>,
}

/// The wheelbase-filter notch frequencies of `machine` at or below `below_hz`, for the derived
/// system (the printed eq. 6 drives roll by the sum of the four inputs and pitch by +c l2 on the rear:
/// its notches differ).
///
/// On a machine with an axle suspension the road forces the wheels, not the body: these are zeros
/// of its response only when it is symmetric fore and aft (l1 = l2 and the same suspension on both
/// axles, so that a front wheel and the rear wheel behind it have equal transfers, opposite in
/// pitch); otherwise they are minima (`docs/seven-dof.md`).
pub fn wheelbase_notches(machine: &Machine, below_hz: f64) -> Result<WheelbaseNotches, SpectralError> {
    let delay_s = rear_delay_s(machine)?;
    let list = |first: f64| -> Vec<f64> {
        (0..)
            .map(|k| (first + k as f64) / delay_s)
            .take_while(|&f| f <= below_hz)
            .collect()
    };
    let same_arms = (machine.l1_m - machine.l2_m).abs() <= SAME_ENTRY_REL_TOL * machine.l1_m.max(machine.l2_m);
    Ok(WheelbaseNotches {
        delay_s,
        heave_roll_hz: list(0.5),
        pitch_hz: if same_arms { list(1.0) } else { Vec::new() },
    })
}

/// tau = (l1 + l2) / v, after checking v > 0.
pub(super) fn rear_delay_s(machine: &Machine) -> Result<f64, SpectralError> {
    let v = machine.speed_m_s;
    if !(v.is_finite() && v > 0.0) {
        return Err(SpectralError::Speed { speed_m_s: v });
    }
    Ok(machine.wheelbase_m() / v)
}
