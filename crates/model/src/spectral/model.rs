//! The frequency-domain model of a travelling machine: transfers, PSDs, grids and band RMS.

use std::f64::consts::TAU;

use nalgebra::Complex;
use ridecheck_machine::{Machine, Wheel};

use super::transfer::rear_delay_s;
use super::{
    BandRms, DELAY_CELL_PHASE_RAD, InputSpectrum, IntegrationGrid, MAX_GRID_CELLS, OUTPUT_COUNT, Output, OutputPsd,
    POLE_CELL_FRACTION, RoadSpectrum, SpectralError, TrackTransfer, WheelTransfer, wheel_transfer,
};
use crate::modes::{DampedMode, ModeLabel, WheeledDampedMode, try_machine_modes, try_modes};
use crate::plant::{Matrices, Plant, Variant, WheeledMatrices};

/// The frequency-domain model of a travelling machine: its matrices, tire k and c, speed, the delay
/// of each wheel behind the front axle and the damped modes (for the integration grids).
///
/// On a machine with an axle suspension (`machine.suspension`) the transfers are the 7-DOF model's
/// ([`wheel_transfer`] of the 7-DOF plant: the body's q and q'', the tire forces on the wheels, the
/// seat's accelerations) and the grids resolve the wheel-hop modes' poles as well as the body's.
#[derive(Debug, Clone, PartialEq)]
pub struct SpectralModel {
    /// The 3-DOF matrices of eq. (6) of the machine's body (the model itself on the paper's machine).
    pub matrices: Matrices,
    /// The 7-DOF matrices of a machine with an axle suspension, which then give every transfer;
    /// `None` on the paper's machine.
    pub wheeled: Option<WheeledMatrices>,
    /// The machine.
    pub machine: Machine,
    /// Delay of each wheel behind the front axle, (l1 - x_w) / v, s (wheel order).
    pub delay_s: [f64; 4],
    /// The damped body modes (heave, pitch, roll) of the model.
    pub damped: [DampedMode; 3],
    /// The damped wheel-hop modes of the 7-DOF model (empty on the paper's machine).
    pub damped_hop: Vec<WheeledDampedMode>,
}

/// A pole of the PSD near the real frequency axis: (real part, distance from the axis), Hz.
type Pole = (f64, f64);

impl SpectralModel {
    /// The model of `machine` with the matrices of `variant`, after checking v > 0 and the matrices
    /// and modes ([`try_modes`]). A machine with an axle suspension gets its 7-DOF model
    /// ([`try_machine_modes`]), which has no printed variant: `variant` must then be
    /// [`Variant::Derived`] ([`ModelError::PrintedWheeled`]).
    pub fn new(machine: &Machine, variant: Variant) -> Result<SpectralModel, SpectralError> {
        rear_delay_s(machine)?;
        let matrices = Matrices::new(machine, variant);
        let l1 = machine.l1_m;
        let delay_s = Wheel::ALL.map(|w| (l1 - machine.wheel_x_m(w)) / machine.speed_m_s);
        let (wheeled, damped, damped_hop) = match Plant::new(machine, variant)? {
            Plant::Body(body) => (None, try_modes(&body)?.damped, Vec::new()),
            Plant::Wheeled(wheeled) => {
                let modes = try_machine_modes(machine)?;
                let hop = modes.wheeled.map_or_else(Vec::new, |m| m.damped_hop.to_vec());
                (Some(wheeled), modes.body.damped, hop)
            }
        };
        Ok(SpectralModel {
            matrices,
            wheeled,
            machine: machine.clone(),
            delay_s,
            damped,
            damped_hop,
        })
    }

    /// The wheelbase delay tau = (l1 + l2) / v, s.
    pub fn rear_delay_s(&self) -> f64 {
        self.machine.wheelbase_m() / self.machine.speed_m_s
    }

    /// The per-wheel transfer functions at `omega_rad_s` ([`wheel_transfer`] of the model's plant).
    pub fn wheel_transfer(&self, omega_rad_s: f64) -> Result<WheelTransfer, SpectralError> {
        match &self.wheeled {
            None => wheel_transfer(&self.machine, &self.matrices, omega_rad_s),
            Some(seven) => wheel_transfer(&self.machine, seven, omega_rad_s),
        }
    }

    /// The track transfer functions at `omega_rad_s`, with the wheelbase delay.
    pub fn track_transfer(&self, omega_rad_s: f64) -> Result<TrackTransfer, SpectralError> {
        let h = self.wheel_transfer(omega_rad_s)?;
        Ok(self.tracks_of(&h))
    }

    fn tracks_of(&self, h: &WheelTransfer) -> TrackTransfer {
        let w = h.omega_rad_s;
        let phase = self.delay_s.map(|tau| Complex::from_polar(1.0, -w * tau));
        let mut left = [Complex::new(0.0, 0.0); OUTPUT_COUNT];
        let mut right = left;
        for (y, (l, r)) in left.iter_mut().zip(right.iter_mut()).enumerate() {
            for wheel in Wheel::ALL {
                let term = h.h[(y, wheel.index())] * phase[wheel.index()];
                if wheel.is_right() {
                    *r += term;
                } else {
                    *l += term;
                }
            }
        }
        TrackTransfer {
            omega_rad_s: w,
            left,
            right,
        }
    }

    /// The input spectra of `road` at `freq_hz` (> = 0): S = Gd(f / v) / v and g S.
    pub fn input_spectrum<R: RoadSpectrum + ?Sized>(
        &self,
        road: &R,
        freq_hz: f64,
    ) -> Result<InputSpectrum, SpectralError> {
        if !(freq_hz.is_finite() && freq_hz >= 0.0) {
            return Err(SpectralError::Frequency { freq_hz });
        }
        let v = self.machine.speed_m_s;
        let n = freq_hz / v;
        let gd = road.gd_m3(n);
        if !(gd.is_finite() && gd >= 0.0) {
            return Err(SpectralError::RoadPsd {
                n_cycles_m: n,
                gd_m3: gd,
            });
        }
        let g = road.coherence(n);
        if !(-1.0..=1.0).contains(&g) {
            return Err(SpectralError::Coherence {
                n_cycles_m: n,
                coherence: g,
            });
        }
        let s = gd / v;
        Ok(InputSpectrum {
            freq_hz,
            track_m2_hz: s,
            cross_m2_hz: g * s,
        })
    }

    /// The one-sided PSDs of every output under `road` at the frequencies `freq_hz` (any order,
    /// each finite and >= 0; at f = 0 a power-law road has an infinite PSD and is refused).
    pub fn output_psd<R: RoadSpectrum + ?Sized>(&self, road: &R, freq_hz: &[f64]) -> Result<OutputPsd, SpectralError> {
        let mut psd: [Vec<f64>; OUTPUT_COUNT] = std::array::from_fn(|_| Vec::with_capacity(freq_hz.len()));
        for &f in freq_hz {
            let input = self.input_spectrum(road, f)?;
            let tracks = self.track_transfer(TAU * f)?;
            for y in Output::ALL {
                psd[y.index()].push(tracks.psd(y, input.track_m2_hz, input.cross_m2_hz));
            }
        }
        Ok(OutputPsd {
            freq_hz: freq_hz.to_vec(),
            psd,
        })
    }

    /// The poles of H nearest the real frequency axis, one per mode (the body's, then the wheel
    /// hop's; see the `spectral` module docs), after refusing an undamped mode inside [lo, hi].
    fn poles(&self, lo_hz: f64, hi_hz: f64) -> Result<Vec<Pole>, SpectralError> {
        let body = self
            .damped
            .iter()
            .map(|m| (m.label.name(), m.omega_n_rad_s, m.omega_d_rad_s, m.zeta));
        let hop = self.damped_hop.iter().map(|m| {
            let name = match m.label {
                ModeLabel::Body(c) => c.name(),
                ModeLabel::Hop(p) => p.name(),
            };
            (name, m.omega_n_rad_s, m.omega_d_rad_s, m.zeta)
        });
        let mut poles = Vec::with_capacity(self.damped.len() + self.damped_hop.len());
        for (name, omega_n, omega_d, zeta) in body.chain(hop) {
            let f_n = omega_n / TAU;
            let pole = if omega_d > 0.0 {
                // lambda = -zeta w_n + i w_d: H(i w) is singular at w = w_d + i zeta w_n.
                (omega_d / TAU, zeta * f_n)
            } else {
                // Overdamped: the real eigenvalue nearest 0, -w_n (zeta - sqrt(zeta^2 - 1)).
                (0.0, f_n * (zeta - (zeta * zeta - 1.0).max(0.0).sqrt()))
            };
            if pole.1 <= 0.0 && (lo_hz..=hi_hz).contains(&pole.0) {
                return Err(SpectralError::Undamped {
                    mode: name,
                    freq_hz: pole.0,
                });
            }
            poles.push(pole);
        }
        Ok(poles)
    }

    /// The integration grid of the band [lo_hz, hi_hz] for `road` (see the `spectral` module docs): cells no
    /// wider than [`POLE_CELL_FRACTION`] of the distance to the nearest pole of H or to f = 0, nor
    /// than a turn of [`DELAY_CELL_PHASE_RAD`] of the wheelbase delay; nodes at the band edges, the
    /// damped peaks and the edges of the road's band.
    pub fn integration_grid<R: RoadSpectrum + ?Sized>(
        &self,
        road: &R,
        lo_hz: f64,
        hi_hz: f64,
    ) -> Result<IntegrationGrid, SpectralError> {
        if !(lo_hz.is_finite() && hi_hz.is_finite() && lo_hz > 0.0 && lo_hz < hi_hz) {
            return Err(SpectralError::Band { lo_hz, hi_hz });
        }
        let poles = self.poles(lo_hz, hi_hz)?;
        let v = self.machine.speed_m_s;
        let mut breaks = vec![lo_hz, hi_hz];
        breaks.extend(poles.iter().map(|p| p.0));
        if let Some((a, b)) = road.band_cycles_m() {
            breaks.extend([a * v, b * v]);
        }
        breaks.retain(|&f| (lo_hz..=hi_hz).contains(&f));
        breaks.sort_by(f64::total_cmp);
        breaks.dedup();
        let delay_cell_hz = DELAY_CELL_PHASE_RAD / (TAU * self.rear_delay_s());
        let width = |f: f64| -> f64 {
            let nearest = poles.iter().map(|&(fd, gamma)| (f - fd).hypot(gamma)).fold(f, f64::min);
            (POLE_CELL_FRACTION * nearest).min(delay_cell_hz)
        };
        let mut nodes = vec![lo_hz];
        for pair in breaks.windows(2) {
            let (mut a, end) = (pair[0], pair[1]);
            while a < end {
                let h = width(a);
                // No sliver: a remainder under half a cell joins this one.
                let b = if a + 1.5 * h >= end { end } else { a + h };
                nodes.push(0.5 * (a + b));
                nodes.push(b);
                a = b;
                if nodes.len() > 2 * MAX_GRID_CELLS {
                    return Err(SpectralError::Grid {
                        lo_hz,
                        hi_hz,
                        limit: MAX_GRID_CELLS,
                    });
                }
            }
        }
        Ok(IntegrationGrid { freq_hz: nodes })
    }

    /// The mean square and RMS of every output under `road` over the band [lo_hz, hi_hz], by
    /// Simpson's rule on [`SpectralModel::integration_grid`] (see the `spectral` module docs for its error).
    pub fn band_rms<R: RoadSpectrum + ?Sized>(
        &self,
        road: &R,
        lo_hz: f64,
        hi_hz: f64,
    ) -> Result<BandRms, SpectralError> {
        let grid = self.integration_grid(road, lo_hz, hi_hz)?;
        let psd = self.output_psd(road, &grid.freq_hz)?;
        Ok(BandRms {
            band_hz: (lo_hz, hi_hz),
            mean_square: Output::ALL.map(|y| grid.simpson(psd.of(y))),
            trapezoid_mean_square: Output::ALL.map(|y| grid.trapezoid(psd.of(y))),
            nodes: grid.freq_hz.len(),
        })
    }

    /// The RMS of `output` under `road` over [lo_hz, hi_hz] after a frequency weighting whose
    /// squared magnitude is `weight_sq(f)`: sqrt(integral of |W(f)|^2 S_y(f) df), by Simpson's rule
    /// on [`SpectralModel::integration_grid`] (for ISO 2631-1's a_w of the seat: the weightings'
    /// corners are at least a decade of cells wide on that grid, the resonances of H are what it
    /// resolves).
    pub fn weighted_band_rms<R: RoadSpectrum + ?Sized>(
        &self,
        road: &R,
        lo_hz: f64,
        hi_hz: f64,
        output: Output,
        weight_sq: &dyn Fn(f64) -> f64,
    ) -> Result<f64, SpectralError> {
        let grid = self.integration_grid(road, lo_hz, hi_hz)?;
        let psd = self.output_psd(road, &grid.freq_hz)?;
        let weighted: Vec<f64> = grid
            .freq_hz
            .iter()
            .zip(psd.of(output))
            .map(|(&f, s)| s * weight_sq(f))
            .collect();
        Ok(grid.simpson(&weighted).max(0.0).sqrt())
    }
}
