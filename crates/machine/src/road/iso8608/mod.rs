//! Random roads of ISO 8608: displacement PSD Gd(n) = Gd(n0) (n / n0)^-w, n0 = 0.1 cycles/m.
//!
//! # Sources
//! - ISO 8608:2016, *Mechanical vibration — Road surface profiles — Reporting of measured data*: the
//!   fitted PSD Gd(n) = Gd(n0) (n / n0)^-w with n0 = 0.1 cycles/m and w = 2 for the classes; the classes
//!   A to H as bands of Gd(n0), each a factor 4 wide, represented by their geometric means
//!   16, 64, 256, 1024, 4096, 16 384, 65 536 and 262 144 x 10^-6 m^3 (Table C.2); the reporting band of
//!   spatial frequencies 0.011 to 2.83 cycles/m (wavelengths 91 m to 0.35 m). The standard's text was not
//!   at hand: these values are the ones the literature on ISO 8608 road synthesis reproduces from it,
//!   and several independent reproductions agree on every digit.
//! - Shinozuka, M. and Jan, C.-M. (1972), *Digital simulation of random processes and its
//!   applications*, J. Sound Vib. 25(1), 111–128: a homogeneous process as a sum of cosines with
//!   amplitudes sqrt(2 G(n_k) dn), random phases and "almost evenly spaced" frequencies (a frequency
//!   moved at random inside its bin, so the sum does not repeat with period 1 / dn); among its
//!   applications, the random roughness of highways.
//! - Dodds, C. J. and Robson, J. D. (1973), *The description of road surface roughness*, J. Sound Vib.
//!   31: typical road surfaces may be taken as homogeneous and isotropic Gaussian random
//!   surfaces, so one track's spectrum describes the whole surface.
//! - Kamash, K. M. A. and Robson, J. D. (1978), *The application of isotropy in road surface
//!   modelling*, J. Sound Vib. 57, 89–100: the spectra of parallel tracks of an isotropic surface from
//!   the spectrum of one track ([`RandomRoad::coherence`] derives the closed form used here).
//! - NIST Digital Library of Mathematical Functions (DLMF), §10.32 (integral representations of the
//!   modified Bessel function K_nu, among them Basset's integral) and §10.39 (K_nu of half-integer
//!   order in closed form), for the coherence and its tests.
//!
//! # Synthesis
//! The band [n_min, n_max] is cut into bins of width dn <= 1 / length. Each bin carries one cosine of
//! amplitude A_k = sqrt(2 integral_bin Gd(n) dn) (Shinozuka and Jan's sqrt(2 G dn), integrated over the
//! bin so that the variances of the bins add up to the band integral exactly), a uniformly random phase
//! and a frequency drawn uniformly among the [`JITTER_REFINEMENT`] points of a grid K times finer than
//! the bins. On that grid the sum is one inverse real FFT per track, of period about K x the road's
//! length, so the road does not repeat along its length.

use std::f64::consts::PI;

use crate::key_error::KeyError;
use crate::toml_table::{LoadError, TomlTable, show};

mod coherence;
mod synthesis;
#[cfg(test)]
mod tests;

use coherence::IsotropicCoherence;

/// Reference spatial frequency n0 of ISO 8608, cycles/m.
pub const N0_CYCLES_M: f64 = 0.1;

/// The spatial band over which ISO 8608 reports road spectra, (n_min, n_max) in cycles/m: the octave
/// band centres from 0.011 (about 2^-6.5) to 2.83 (about 2^1.5) cycles/m, wavelengths 91 m to 0.35 m.
/// The default band of a random road; a road asked beyond it has its Gd extrapolated along the
/// fitted power law, which the standard does not give ([`RandomRoad::extrapolated_band`]).
///
/// Source: ISO 8608:2016, *Mechanical vibration — Road surface profiles — Reporting of measured
/// data*, second edition 2016-11-01 (the copy found, scribd.com/document/627016214, 44 pages), whose
/// classification of Annex C reports the octave bands of this range; its clause on the reported
/// range (as reproduced for BS ISO 8608:2016 at ulstandardspdf.com/bs-iso-8608-2016-pdf-free.html)
/// leaves the measured range to the user ("any spatial frequency range appropriate to his/her
/// particular road surface, problem and product"; NOTE 3: an upper limit of 10 cycles/m is
/// recommended for on-road measurements because the tyre envelops shorter waves), so a band beyond
/// 2.83 cycles/m is a measurement the class fit does not describe, not a class property.
pub const ISO_BAND_CYCLES_M: (f64, f64) = (0.011, 2.83);

/// A band of spatial frequencies (lo, hi), cycles/m.
pub type CyclesBand = (f64, f64);

/// Gd(n0) of the classes A to H, m^3: the geometric means of the class bands of ISO 8608:2016
/// (Table C.2). Class k spans from half to twice its mean (A from 0, H without an upper limit).
const CLASS_GD_N0_M3: [f64; 8] = [16e-6, 64e-6, 256e-6, 1024e-6, 4096e-6, 16384e-6, 65536e-6, 262144e-6];

/// Waviness w of the ISO 8608 classes (the default).
pub const DEFAULT_WAVINESS: f64 = 2.0;

/// Default sample spacing, m: 1 cm, 35 samples per shortest wavelength of the ISO band, where the
/// linear interpolation between samples keeps sinc^2(2.83 x 0.01) = 99.7 % of a wave's amplitude.
pub const DEFAULT_DX_M: f64 = 0.01;

/// Default length of the fade-in, m: a few wheelbases of a wheel loader, and longer than the
/// wavelengths (below about 5 m) whose amplitudes the ramp distorts noticeably.
pub const DEFAULT_FADE_IN_M: f64 = 5.0;

/// Default seed of the generator.
pub const DEFAULT_SEED: u64 = 1;

/// The fewest samples per shortest wavelength 1 / n_max. A profile is linear between samples: the
/// first-order hold passes a wave of spatial frequency n with the amplitude factor sinc^2(n dx)
/// (sinc x = sin(pi x) / (pi x)), which is 0.81 at 4 samples per wavelength and falls to 0.41 at the
/// Nyquist limit of 2 samples; below 4 the shortest waves of the band lose more than a fifth of their
/// amplitude (a third of their variance), and the road is no longer the spectrum asked for.
pub const MIN_SAMPLES_PER_WAVELENGTH: f64 = 4.0;

/// K, the refinement of the synthesis grid: each bin of width dn holds K grid frequencies, one of
/// which (uniformly drawn) carries the bin's cosine. The synthesis period is then K times the road's
/// length, so no stretch of the road repeats; the price is an inverse FFT K times longer than the road.
pub const JITTER_REFINEMENT: usize = 8;

/// A road class of ISO 8608, A (smoothest) to H.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum RoadClass {
    /// Class A.
    A,
    /// Class B.
    B,
    /// Class C.
    C,
    /// Class D.
    D,
    /// Class E.
    E,
    /// Class F.
    F,
    /// Class G.
    G,
    /// Class H.
    H,
}

impl RoadClass {
    /// Every class, A to H.
    pub const ALL: [RoadClass; 8] = [
        RoadClass::A,
        RoadClass::B,
        RoadClass::C,
        RoadClass::D,
        RoadClass::E,
        RoadClass::F,
        RoadClass::G,
        RoadClass::H,
    ];

    /// The class's letter, `A` to `H`.
    pub fn letter(self) -> &'static str {
        ["A", "B", "C", "D", "E", "F", "G", "H"][self as usize]
    }

    /// Gd(n0) representing the class (the geometric mean of its band, ISO 8608:2016 Table C.2), m^3.
    pub fn gd_n0_m3(self) -> f64 {
        CLASS_GD_N0_M3[self as usize]
    }
}

/// The power law of ISO 8608, Gd(n) = Gd(n0) (n / n0)^-w with n0 = [`N0_CYCLES_M`], m^3 (one-sided,
/// per cycles/m), zero outside `band_cycles_m` (bounds included) when one is given: the one formula
/// of Gd, for a generated road ([`RandomRoad::gd_m3`]) and for the analytic model's road spectra.
pub fn power_law_gd_m3(gd_n0_m3: f64, waviness: f64, band_cycles_m: Option<(f64, f64)>, n_cycles_m: f64) -> f64 {
    match band_cycles_m {
        Some((lo, hi)) if !(lo..=hi).contains(&n_cycles_m) => 0.0,
        _ => gd_n0_m3 * (n_cycles_m / N0_CYCLES_M).powf(-waviness),
    }
}

/// A letter that is not one of ISO 8608's classes (`A` to `H`, upper case): the one parse of a
/// class, for a road's `class` and a road sweep's `classes`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("`{0}` is not an ISO 8608 road class (one of A, B, C, D, E, F, G, H)")]
pub struct NotARoadClass(pub String);

impl std::str::FromStr for RoadClass {
    type Err = NotARoadClass;

    /// The class of a letter `A` to `H` (upper case).
    fn from_str(letter: &str) -> Result<RoadClass, NotARoadClass> {
        RoadClass::ALL
            .into_iter()
            .find(|c| c.letter() == letter)
            .ok_or_else(|| NotARoadClass(letter.to_string()))
    }
}

impl std::fmt::Display for RoadClass {
    /// The letter.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.letter())
    }
}

/// How the left track relates to the right one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TrackRelation {
    /// Both tracks are the same profile (coherence 1).
    Identical,
    /// Two independent profiles of the same PSD (coherence 0).
    Independent,
    /// The coherence of an isotropic surface at the machine's track width.
    Isotropic,
}

impl TrackRelation {
    /// Every relation, in the order of the file keys.
    pub const ALL: [TrackRelation; 3] = [
        TrackRelation::Identical,
        TrackRelation::Independent,
        TrackRelation::Isotropic,
    ];

    /// `identical`, `independent` or `isotropic` (the file's spelling).
    pub fn name(self) -> &'static str {
        match self {
            TrackRelation::Identical => "identical",
            TrackRelation::Independent => "independent",
            TrackRelation::Isotropic => "isotropic",
        }
    }
}

/// An ISO 8608 random road as written in a scenario file (`kind = "iso8608"`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RandomRoad {
    /// The class, when the file gives one (else `gd_n0_m3` was given).
    pub class: Option<RoadClass>,
    /// Gd(n0), m^3.
    pub gd_n0_m3: f64,
    /// Waviness w.
    pub waviness: f64,
    /// The spatial band (n_min, n_max), cycles/m.
    pub band_cycles_m: (f64, f64),
    /// Length of the generated road, m (None: just long enough for the run).
    pub length_m: Option<f64>,
    /// Sample spacing, m.
    pub dx_m: f64,
    /// Seed of the generator.
    pub seed: u64,
    /// Left/right relation.
    pub tracks: TrackRelation,
    /// Length of the smooth fade-in, m.
    pub fade_in_m: f64,
}

/// The keys of a `[terrain]` table of `kind = "iso8608"`.
const KEYS: [&str; 11] = [
    "kind",
    "class",
    "gd_n0_m3",
    "waviness",
    "n_min_cycles_m",
    "n_max_cycles_m",
    "length_m",
    "dx_m",
    "seed",
    "tracks",
    "fade_in_m",
];

impl RandomRoad {
    /// A road of `class` with every other value at its default: waviness 2, the ISO band, 1 cm
    /// samples, seed 1, isotropic tracks, a 5 m fade-in, as long as the run needs.
    pub fn of_class(class: RoadClass) -> RandomRoad {
        RandomRoad {
            class: Some(class),
            gd_n0_m3: class.gd_n0_m3(),
            waviness: DEFAULT_WAVINESS,
            band_cycles_m: ISO_BAND_CYCLES_M,
            length_m: None,
            dx_m: DEFAULT_DX_M,
            seed: DEFAULT_SEED,
            tracks: TrackRelation::Isotropic,
            fade_in_m: DEFAULT_FADE_IN_M,
        }
    }

    /// Checks the values: the key at fault (`gd_n0_m3`, `waviness`, `n_min_cycles_m`,
    /// `n_max_cycles_m`, `length_m`, `dx_m` or `fade_in_m`) and the reason otherwise.
    /// [`RandomRoad::generate`] expects a road that passes.
    pub fn check(&self) -> Result<(), KeyError> {
        let positive = |key: &'static str, x: f64| -> Result<(), KeyError> {
            if x.is_finite() && x > 0.0 {
                Ok(())
            } else {
                Err(KeyError::new(key, format!("must be finite and > 0, found {}", show(x))))
            }
        };
        positive("gd_n0_m3", self.gd_n0_m3)?;
        positive("waviness", self.waviness)?;
        let (n_min, n_max) = self.band_cycles_m;
        positive("n_min_cycles_m", n_min)?;
        positive("n_max_cycles_m", n_max)?;
        if n_min >= n_max {
            return Err(KeyError::new(
                "n_min_cycles_m",
                format!(
                    "the band is empty or reversed: n_min_cycles_m = {} must be below n_max_cycles_m = {}",
                    show(n_min),
                    show(n_max)
                ),
            ));
        }
        if let Some(length) = self.length_m {
            positive("length_m", length)?;
        }
        positive("dx_m", self.dx_m)?;
        let dx_max = 1.0 / (MIN_SAMPLES_PER_WAVELENGTH * n_max);
        if self.dx_m > dx_max {
            return Err(KeyError::new(
                "dx_m",
                format!(
                    "dx_m = {} m gives {:.3} samples per shortest wavelength (1 / n_max_cycles_m = {:.4} m); at least \
                     {MIN_SAMPLES_PER_WAVELENGTH} are needed (the profile is linear between samples, which keeps only \
                     sinc^2(1/4) = 81 % of the amplitude of a wave sampled 4 times per wavelength): use dx_m <= {}",
                    show(self.dx_m),
                    1.0 / (n_max * self.dx_m),
                    1.0 / n_max,
                    show(dx_max)
                ),
            ));
        }
        if !(self.fade_in_m.is_finite() && self.fade_in_m >= 0.0) {
            return Err(KeyError::new(
                "fade_in_m",
                format!("must be finite and >= 0, found {}", show(self.fade_in_m)),
            ));
        }
        Ok(())
    }

    /// Reads a `[terrain]` table of `kind = "iso8608"` (the kind already read). Keys:
    /// - `class` (`A` to `H`, Gd(n0) the class's geometric mean) or `gd_n0_m3` (> 0): exactly one;
    /// - `waviness` (w > 0, default 2);
    /// - `n_min_cycles_m`, `n_max_cycles_m`: the band (default the ISO band 0.011 to 2.83 cycles/m);
    /// - `length_m` (> 0; default just long enough for the run);
    /// - `dx_m`: sample spacing (default 0.01 m), at most 1 / (4 n_max) ([`MIN_SAMPLES_PER_WAVELENGTH`]);
    /// - `seed`: integer >= 0 (default 1); the same seed gives the same road;
    /// - `tracks`: `identical`, `independent` or `isotropic` (default). Isotropic is the default because
    ///   it is what measured road surfaces are close to (Dodds and Robson 1973): long waves reach both
    ///   tracks alike and short ones do not. Identical tracks would excite no roll at all, independent
    ///   ones too much roll at long wavelengths;
    /// - `fade_in_m`: length of the raised-cosine ramp from level to full roughness (>= 0, default 5 m).
    pub fn from_table(t: &mut TomlTable) -> Result<RandomRoad, LoadError> {
        t.declare(&KEYS);
        let class_written = t.opt_string("class")?;
        let gd_written = t.opt_f64("gd_n0_m3")?;
        let (class, gd_n0_m3) = match (class_written, gd_written) {
            (Some(_), Some(_)) => {
                return Err(t.error("gd_n0_m3", "give either `class` or `gd_n0_m3`, not both"));
            }
            (None, None) => {
                return Err(t.error(
                    "class",
                    "missing: give a road class (`class`, A to H) or its Gd(n0) (`gd_n0_m3`, m^3)",
                ));
            }
            (Some(letter), None) => {
                let class: RoadClass = letter
                    .parse()
                    .map_err(|e: NotARoadClass| t.error("class", e.to_string()))?;
                (Some(class), class.gd_n0_m3())
            }
            (None, Some(gd)) => (None, gd),
        };
        let waviness = t.opt_f64("waviness")?.unwrap_or(DEFAULT_WAVINESS);
        let n_min = t.opt_f64("n_min_cycles_m")?;
        let n_max = t.opt_f64("n_max_cycles_m")?;
        let length_m = t.opt_f64("length_m")?;
        let dx = t.opt_f64("dx_m")?;
        let seed = t.opt_usize("seed")?.map_or(DEFAULT_SEED, |s| s as u64);
        let tracks = if t.has("tracks") {
            let names: Vec<&str> = TrackRelation::ALL.iter().map(|r| r.name()).collect();
            let name = t.choice("tracks", &names)?;
            TrackRelation::ALL
                .into_iter()
                .find(|r| r.name() == name)
                .expect("a name among the choices")
        } else {
            TrackRelation::Isotropic
        };
        let fade_in_m = t.opt_f64("fade_in_m")?.unwrap_or(DEFAULT_FADE_IN_M);
        let road = RandomRoad {
            class,
            gd_n0_m3,
            waviness,
            band_cycles_m: (
                n_min.unwrap_or(ISO_BAND_CYCLES_M.0),
                n_max.unwrap_or(ISO_BAND_CYCLES_M.1),
            ),
            length_m,
            dx_m: dx.unwrap_or(DEFAULT_DX_M),
            seed,
            tracks,
            fade_in_m,
        };
        road.check().map_err(|KeyError { key, reason }| {
            // A rule between two keys blames the one the file wrote.
            let key = match key {
                "n_min_cycles_m" if n_min.is_none() && n_max.is_some() => "n_max_cycles_m",
                "dx_m" if dx.is_none() && n_max.is_some() => "n_max_cycles_m",
                other => other,
            };
            t.error(key, reason)
        })?;
        Ok(road)
    }

    /// Displacement PSD Gd(n) of the generated road, m^3 (one-sided, per cycles/m): the power law
    /// inside its band, zero outside ([`power_law_gd_m3`]).
    pub fn gd_m3(&self, n_cycles_m: f64) -> f64 {
        power_law_gd_m3(self.gd_n0_m3, self.waviness, Some(self.band_cycles_m), n_cycles_m)
    }

    /// The integral of Gd(n) from `lo_cycles_m` to `hi_cycles_m` (0 < lo <= hi), m^2: the variance of
    /// the road's content between the two frequencies,
    /// Gd(n0) n0^w (hi^(1-w) - lo^(1-w)) / (1 - w), and Gd(n0) n0 ln(hi / lo) for w = 1.
    pub fn variance_between_m2(&self, lo_cycles_m: f64, hi_cycles_m: f64) -> f64 {
        let e = 1.0 - self.waviness;
        let log_ratio = (hi_cycles_m / lo_cycles_m).ln();
        // (hi^e - lo^e) / e = lo^e expm1(e ln(hi / lo)) / e, without cancellation near w = 1.
        let integral = if e == 0.0 {
            log_ratio
        } else {
            lo_cycles_m.powf(e) * (e * log_ratio).exp_m1() / e
        };
        self.gd_n0_m3 * N0_CYCLES_M.powf(self.waviness) * integral
    }

    /// Variance of a track's height, m^2: Gd integrated over the band, for w = 2
    /// Gd(n0) n0^2 (1 / n_min - 1 / n_max). The fade-in and the lead lower a finite road's variance.
    pub fn band_variance_m2(&self) -> f64 {
        self.variance_between_m2(self.band_cycles_m.0, self.band_cycles_m.1)
    }

    /// The coherence of the left and right tracks at spatial frequency `n_cycles_m` for tracks
    /// `track_width_m` apart: the real ratio g(n) = G_LR(n) / G(n) of their cross-spectrum to the
    /// spectrum of one track (not the squared coherence |G_LR|^2 / (G_LL G_RR) of signal analysis, which
    /// is g^2 here). 1 for identical tracks, 0 for independent ones; for an isotropic surface
    ///
    /// g(n) = 2^(1 - nu) x^nu K_nu(x) / Gamma(nu), with x = 2 pi n b, nu = w / 2, b = `track_width_m`,
    ///
    /// and K_nu the modified Bessel function of the second kind; for w = 2 this is x K_1(x), for w = 1
    /// e^-x and for w = 3 (1 + x) e^-x. Derivation (the isotropy relations of Kamash and Robson 1978): on
    /// an isotropic surface of two-dimensional spectrum S(|k|), a track's spectrum is the line integral
    /// G(n) = int S(sqrt(n^2 + m^2)) dm over lateral wavenumbers m, and the cross-spectrum of two tracks
    /// b apart is its cosine transform G_LR(n) = int S(sqrt(n^2 + m^2)) cos(2 pi m b) dm (real, the
    /// surface being even in m). S = c |k|^-(w+1) gives G(n) proportional to n^-w, the ISO form, and with
    /// m = n u the ratio is int cos(x u) (1 + u^2)^-(nu + 1/2) du / int (1 + u^2)^-(nu + 1/2) du, which
    /// Basset's integral (DLMF §10.32) turns into the closed form above. It holds where the power law
    /// holds in two dimensions; the band limits of the generated road are applied to each track after.
    pub fn coherence(&self, n_cycles_m: f64, track_width_m: f64) -> f64 {
        match self.tracks {
            TrackRelation::Identical => 1.0,
            TrackRelation::Independent => 0.0,
            TrackRelation::Isotropic => {
                IsotropicCoherence::new(self.waviness).at(2.0 * PI * n_cycles_m * track_width_m.abs())
            }
        }
    }

    /// The parts of the road's band outside ISO 8608's ([`ISO_BAND_CYCLES_M`]), where Gd is the
    /// class's power law extrapolated: (below, above), each `None` when the band stays inside.
    pub fn extrapolated_band(&self) -> (Option<CyclesBand>, Option<CyclesBand>) {
        let (lo, hi) = self.band_cycles_m;
        let (iso_lo, iso_hi) = ISO_BAND_CYCLES_M;
        (
            (lo < iso_lo).then_some((lo, iso_lo.min(hi))),
            (hi > iso_hi).then_some((iso_hi.max(lo), hi)),
        )
    }

    /// A sentence naming the extrapolated parts of the band ([`RandomRoad::extrapolated_band`]), or
    /// `None` inside ISO 8608's band.
    pub fn extrapolation_note(&self) -> Option<String> {
        let (below, above) = self.extrapolated_band();
        let parts: Vec<String> = [below, above]
            .into_iter()
            .flatten()
            .map(|(a, b)| format!("{}-{} cycles/m", show(a), show(b)))
            .collect();
        (!parts.is_empty()).then(|| {
            format!(
                "Gd EXTRAPOLATED beyond ISO 8608's band ({}-{} cycles/m) over {}",
                show(ISO_BAND_CYCLES_M.0),
                show(ISO_BAND_CYCLES_M.1),
                parts.join(" and ")
            )
        })
    }

    /// Short description for reports.
    pub fn describe(&self) -> String {
        let roughness = match self.class {
            Some(class) => format!("class {} (Gd(n0) = {:e} m^3)", class.letter(), self.gd_n0_m3),
            None => format!("Gd(n0) = {:e} m^3", self.gd_n0_m3),
        };
        let length = match self.length_m {
            Some(l) => format!("{l} m"),
            None => "as long as the run".to_string(),
        };
        let extrapolated = self.extrapolation_note().map_or(String::new(), |n| format!(" ({n})"));
        format!(
            "ISO 8608 random road, {roughness}, w = {}, band {}-{} cycles/m{extrapolated} (rms height {:.2} mm), {} tracks, \
             seed {}, every {} m, {length}, {} m fade-in",
            self.waviness,
            self.band_cycles_m.0,
            self.band_cycles_m.1,
            1e3 * self.band_variance_m2().sqrt(),
            self.tracks.name(),
            self.seed,
            self.dx_m,
            self.fade_in_m
        )
    }
}
