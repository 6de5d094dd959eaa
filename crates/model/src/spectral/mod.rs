//! Random two-track roads in the frequency domain, exactly: the transfer functions of eq. (6) from
//! each wheel and from each track (with the wheelbase delay) to q, q'' and the tire forces, the
//! output power spectral densities (PSDs) under a random road, and their RMS over a band.
//!
//! # Per-wheel transfer functions
//! For a unit road amplitude under one wheel j at pulsation w (z_r = Re(e_j e^(i w t))), the steady-state
//! amplitudes of the ten [`Output`]s are the columns of a 10x4 complex matrix ([`wheel_transfer`]),
//! exactly as [`crate::frequency::steady_state`] computes them:
//! ```text
//! Q   = H(i w),  H = (K - w^2 M + i w C)^-1 (Kr + i w Cr)     (3x4, eq. 6: frequency_response)
//! Q'' = -w^2 Q                                                (3x4)
//! F   = -(k + i w c) (B H - I)                                (4x4, eq. 2, 4-5: dynamic tire force)
//! ```
//!
//! On a machine with an axle suspension the same rows come from the 7-DOF plant's frequency
//! response (the same [`wheel_transfer`]: the body's Q and Q'', the tire forces on the wheels, the
//! seat's L Q''), and the integration grid counts its four wheel-hop poles with the body's three.
//!
//! # Track transfer functions and the wheelbase delay
//! The machine meets each point of a track with its front wheel first; wheel w, at x_w from the
//! centre of mass (+l1 front, -l2 rear), meets it tau_w = (l1 - x_w) / v later: tau = 0 at the front
//! and tau = (l1 + l2) / v at the rear. With the heights of the left and right tracks measured at the
//! front axle, h_L(t) and h_R(t), the rear wheels see h(t - tau), i.e. Z_rear = Z_front e^(-i w tau),
//! and the transfer from each track ([`TrackTransfer`]) is
//! ```text
//! H_y,L = H_y,fs + H_y,ss e^(-i w tau),     H_y,R = H_y,fd + H_y,sd e^(-i w tau)
//! ```
//! (left is y > 0: wheels fs, ss). Splitting the tracks into s = (h_L + h_R)/2 and a = (h_L - h_R)/2,
//! so that h_L = s + a and h_R = s - a, y = H_y,L h_L + H_y,R h_R = (H_y,L + H_y,R) s + (H_y,L - H_y,R) a:
//! ```text
//! H_y,s = H_y,L + H_y,R,     H_y,a = H_y,L - H_y,R
//! ```
//!
//! # The wheelbase filter
//! On one track the generalized road forces of eq. (6) are (k + i w c) times
//! ```text
//! heave: 1 + e^(-i w tau)       pitch: l1 - l2 e^(-i w tau)       roll: -+l (1 + e^(-i w tau))
//! ```
//! (roll: -l on the left track, +l on the right). 1 + e^(-i w tau) vanishes at f = (2k + 1) / (2 tau)
//! (the rear wheel meets a crest when the front one is in a trough): there neither track forces heave
//! nor roll, for any l1, l2. For l1 = l2, l (1 - e^(-i w tau)) vanishes at f = k / tau (k >= 1: both axles
//! on crests) and pitch is not forced. For l1 != l2 the pitch forcing never vanishes, and heave and
//! pitch couple (K[z, th1] = 2 k (l1 - l2)), so the heave response keeps a minimum but no zero.
//! [`wheelbase_notches`] lists these frequencies. (The paper's machine: l1 = l2 = 2 m, v = 20 km/h,
//! tau = 0.72 s, heave and roll notches at 0.694, 2.08, 3.47, ... Hz, pitch at 1.39, 2.78, ... Hz.)
//!
//! # Output PSDs on a random road
//! A road ([`RoadSpectrum`]) is described by the one-sided displacement PSD Gd(n) of each track
//! (m^3, per cycles/m: ISO 8608, Gd(n) = Gd(n0) (n / n0)^-w for its classes, [`PowerLawRoad`]) and
//! by the real ratio g(n) = G_LR(n) / Gd(n) of the cross-spectrum of the two tracks to it (1:
//! identical tracks, 0: independent, -1: opposite; for an isotropic surface, Dodds & Robson (1973),
//! "The description of road surface roughness", J. Sound Vib. 31, the cross-spectrum of
//! two parallel tracks is real and follows from Gd alone). At speed v the distance x = v t turns the
//! spatial frequency n into f = v n, and a one-sided PSD per cycles/m into one per Hz by
//! ```text
//! S(f) = Gd(f / v) / v            (m^2/Hz; the variance int S df = int Gd dn is kept)
//! ```
//! (Davis & Thompson (2001), "Power spectral density of road profiles", Vehicle System Dynamics
//! 35(6), 409-415). The inputs (h_L, h_R) then have the spectral matrix S_in = [[S, g S], [g S, S]], and
//! each output y = H_y,L h_L + H_y,R h_R the one-sided PSD
//! ```text
//! S_y(f) = H_y S_in H_y^* = S(f) (|H_y,L|^2 + |H_y,R|^2 + 2 g Re(H_y,L conj(H_y,R))),   H_y = [H_y,L, H_y,R]
//! ```
//! ([`SpectralModel::output_psd`], on any grid). The variance in a band is int S_y df over it.
//!
//! # RMS over a band: the grid and its error
//! The integrand varies on three scales, and [`SpectralModel::integration_grid`] makes every cell a
//! fixed fraction of the smallest of them:
//! - the poles of H: mode k puts one at f = f_d,k + i zeta_k f_n,k, so near its peak the PSD changes
//!   over sqrt((f - f_d,k)^2 + (zeta_k f_n,k)^2). The paper's heave mode has zeta = 0.008 at 7.96 Hz,
//!   zeta f_n = 0.064 Hz (half-power bandwidth 2 zeta f_n = 0.13 Hz): a uniform grid would need
//!   spacing below ~0.03 Hz everywhere; here cells are [`POLE_CELL_FRACTION`] of the distance to the
//!   nearest pole, so they are 0.0064 Hz wide at the heave peak and grow linearly away from it;
//! - the power law of the road, singular at f = 0: cells at most [`POLE_CELL_FRACTION`] f (a
//!   logarithmic grid at low f);
//! - the delay: e^(-i w tau) turns by one radian every 1 / (2 pi tau) Hz, and cells turn it by at
//!   most [`DELAY_CELL_PHASE_RAD`].
//!
//! Each cell [a, b] also gets its midpoint m, and the band is integrated by Simpson's rule on the
//! cells, (b - a)/6 (y_a + 4 y_m + y_b), whose error on a cell of width h at distance d from the
//! nearest singularity is of relative order (h/d)^4 / 180. The same points give the composite
//! trapezoid, of order (h/d)^2 / 12; [`BandRms`] reports both, and their difference as an error
//! estimate (it is the trapezoid's; Simpson's own error is far smaller). Nodes are placed exactly at
//! the band edges, at the damped peaks and at the edges of the road's band, so that no cell straddles
//! a jump of Gd. Measured on the closed form of the paper's heave (tests): Simpson within 5.7e-7 of the
//! mean square (the heave peak dominates: (0.1)^4 / 180 = 5.6e-7), the trapezoid within 3.4e-4. For
//! the paper's machine the delay sets the cells above ~1 Hz to 0.055 Hz, so a band of 1e-3..1e3 Hz
//! takes ~18,000 cells (36,000 PSD evaluations, ~20 ms).

mod integration;
mod model;
mod output;
mod road;
mod transfer;

pub use integration::{
    BandRms, DELAY_CELL_PHASE_RAD, IntegrationGrid, MAX_GRID_CELLS, POLE_CELL_FRACTION, trapezoid_integral,
};
pub use model::SpectralModel;
pub use output::{OUTPUT_COUNT, Output, SeatAxis, SpectralError};
pub use road::{InputSpectrum, OutputPsd, PowerLawRoad, RoadSpectrum};
pub use transfer::{OutputMatrix, TrackTransfer, WheelTransfer, WheelbaseNotches, wheel_transfer, wheelbase_notches};
