//! Random two-track roads (ISO 8608 power law) and the input and output PSDs they give.

use ridecheck_machine::road::iso8608::power_law_gd_m3;

use super::{OUTPUT_COUNT, Output};

/// A random two-track road: the displacement PSD of each track and the coherence between them, as
/// functions of the spatial frequency n (cycles/m).
pub trait RoadSpectrum {
    /// Gd(n): one-sided displacement PSD of each track, m^3 (m^2 per cycles/m; ISO 8608).
    fn gd_m3(&self, n_cycles_m: f64) -> f64;

    /// g(n) = G_LR(n) / Gd(n): the real cross-spectrum of the left and right tracks relative to Gd, in
    /// [-1, 1] (1 identical tracks, 0 independent ones).
    fn coherence(&self, n_cycles_m: f64) -> f64;

    /// Where Gd jumps (a band-limited road): (n_min, n_max), cycles/m. The integration grids put
    /// nodes there. None: Gd is smooth for n > 0.
    fn band_cycles_m(&self) -> Option<(f64, f64)> {
        None
    }
}

/// The power law of ISO 8608, Gd(n) = Gd(n0) (n / n0)^-w with n0 = 0.1 cycles/m, optionally limited to
/// a band (zero outside), with a coherence that is the same at every n.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PowerLawRoad {
    /// Gd(n0), m^3.
    pub gd_n0_m3: f64,
    /// The waviness w (ISO 8608: 2 for its classes).
    pub waviness: f64,
    /// (n_min, n_max), cycles/m: Gd = 0 outside. None: every n > 0.
    pub band_cycles_m: Option<(f64, f64)>,
    /// g, in [-1, 1].
    pub coherence: f64,
}

impl RoadSpectrum for PowerLawRoad {
    fn gd_m3(&self, n_cycles_m: f64) -> f64 {
        power_law_gd_m3(self.gd_n0_m3, self.waviness, self.band_cycles_m, n_cycles_m)
    }

    fn coherence(&self, _n_cycles_m: f64) -> f64 {
        self.coherence
    }

    fn band_cycles_m(&self) -> Option<(f64, f64)> {
        self.band_cycles_m
    }
}

/// The temporal spectra of the two inputs at one frequency (measured at the front axle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputSpectrum {
    /// The frequency f, Hz.
    pub freq_hz: f64,
    /// S(f) = Gd(f / v) / v of each track, m^2/Hz.
    pub track_m2_hz: f64,
    /// The cross-spectrum g(f / v) S(f), m^2/Hz.
    pub cross_m2_hz: f64,
}

/// One-sided PSDs of every output on a frequency grid.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputPsd {
    /// The grid, Hz.
    pub freq_hz: Vec<f64>,
    /// Per [`Output::ALL`], the PSD at each frequency of the grid ([`Output::psd_unit`]).
    pub psd: [Vec<f64>; OUTPUT_COUNT],
}

impl OutputPsd {
    /// The PSD of `output` on the grid.
    pub fn of(&self, output: Output) -> &[f64] {
        &self.psd[output.index()]
    }
}
