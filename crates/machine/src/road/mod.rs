//! A sampled two-track road: the heights under the left and the right wheels on a uniform grid
//! along x, linear between samples. Random roads (ISO 8608) and measured profiles (CSV) both become
//! one, and both models run over it: the analytic model reads the heights at each wheel point (its
//! first-order hold then sees the same straight pieces), the twin builds its heightfield columns on
//! the samples, so the two roads are the same surface along the wheel tracks.
//!
//! - [`iso8608`]: random roads of ISO 8608 ([`RandomRoad`]), synthesised by FFT from a seed, level
//!   under the machine at the start and faded in smoothly after it.
//! - [`csv`]: measured roads read from a CSV file (`x_m,left_m,right_m`, uniformly spaced x), whose
//!   errors name the file, the line and the column.

pub mod csv;
pub mod iso8608;

pub use iso8608::{NotARoadClass, RandomRoad, RoadClass, TrackRelation};

/// Two wheel tracks sampled every `dx_m` from `x0_m` (world frame, m), linear between samples.
///
/// Across the road the height is the left track's for y > 0, the right track's for y < 0 and their
/// mean on the centre line (the wheels only ever run on the tracks; a heightfield interpolates
/// linearly between its rows). Before the first sample and after the last the road continues level
/// at the end heights (slope 0), so it has no step anywhere.
#[derive(Clone, PartialEq)]
pub struct RoadProfile {
    /// World x of the first sample, m.
    pub x0_m: f64,
    /// Sample spacing, m (> 0).
    pub dx_m: f64,
    /// Heights of the left track (y > 0), m.
    pub left_m: Vec<f64>,
    /// Heights of the right track (y < 0), m.
    pub right_m: Vec<f64>,
}

impl std::fmt::Debug for RoadProfile {
    /// A summary: a profile holds up to millions of samples.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RoadProfile")
            .field("x0_m", &self.x0_m)
            .field("dx_m", &self.dx_m)
            .field("samples", &self.samples())
            .field("peak_height_m", &self.peak_height_m())
            .finish()
    }
}

/// Why two tracks are not a road profile ([`RoadProfile::new`]).
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum ProfileError {
    /// The sample spacing, m, is not finite and > 0.
    #[error("the sample spacing must be finite and > 0, found {}", crate::toml_table::show(*.0))]
    Spacing(f64),
    /// The tracks' sample counts (left, right) differ.
    #[error("the tracks differ in length: {0} left and {1} right samples")]
    Lengths(usize, usize),
    /// Fewer than two samples.
    #[error("a profile needs at least 2 samples, found {0}")]
    TooShort(usize),
    /// A height, m, that is not finite.
    #[error("every height must be finite, found {}", crate::toml_table::show(*.0))]
    Height(f64),
}

impl RoadProfile {
    /// A profile of two tracks of equal length (at least two samples each), spacing `dx_m` > 0.
    pub fn new(x0_m: f64, dx_m: f64, left_m: Vec<f64>, right_m: Vec<f64>) -> Result<RoadProfile, ProfileError> {
        if !(dx_m.is_finite() && dx_m > 0.0) {
            return Err(ProfileError::Spacing(dx_m));
        }
        if left_m.len() != right_m.len() {
            return Err(ProfileError::Lengths(left_m.len(), right_m.len()));
        }
        if left_m.len() < 2 {
            return Err(ProfileError::TooShort(left_m.len()));
        }
        if let Some(h) = left_m.iter().chain(&right_m).find(|h| !h.is_finite()) {
            return Err(ProfileError::Height(*h));
        }
        Ok(RoadProfile {
            x0_m,
            dx_m,
            left_m,
            right_m,
        })
    }

    /// Number of samples per track.
    pub fn samples(&self) -> usize {
        self.left_m.len()
    }

    /// Length from the first to the last sample, m.
    pub fn length_m(&self) -> f64 {
        (self.samples() - 1) as f64 * self.dx_m
    }

    /// World x of the last sample, m.
    pub fn end_x_m(&self) -> f64 {
        self.x0_m + self.length_m()
    }

    /// The same profile moved along x by `shift_m`.
    pub fn shifted(&self, shift_m: f64) -> RoadProfile {
        RoadProfile {
            x0_m: self.x0_m + shift_m,
            ..self.clone()
        }
    }

    /// The same profile with every height multiplied by `factor`.
    pub fn scaled(&self, factor: f64) -> RoadProfile {
        RoadProfile {
            left_m: self.left_m.iter().map(|h| h * factor).collect(),
            right_m: self.right_m.iter().map(|h| h * factor).collect(),
            ..*self
        }
    }

    /// The samples of the track under lateral position `y_m`: the left one for y > 0, the right one for
    /// y < 0, none on the centre line (where [`RoadProfile::height_m`] takes their mean).
    pub fn track_at(&self, y_m: f64) -> Option<&[f64]> {
        if y_m > 0.0 {
            Some(&self.left_m)
        } else if y_m < 0.0 {
            Some(&self.right_m)
        } else {
            None
        }
    }

    /// (height m, slope dh/dx) of one `track` of this profile at `x_m`: linear between samples (the
    /// slope of the cell to the right of a sample), level beyond the ends. The one home of the
    /// arithmetic: [`RoadProfile::height_m`], [`RoadProfile::slope`] and the analytic model's road
    /// inputs all use it, so every reader sees the same values bit for bit.
    #[inline]
    pub fn track_height_and_slope(&self, track: &[f64], x_m: f64) -> (f64, f64) {
        let s = (x_m - self.x0_m) / self.dx_m;
        let last = track.len() - 1;
        if s >= 0.0 && s < last as f64 {
            let i = (s.floor() as usize).min(last - 1);
            let f = s - i as f64;
            let (a, b) = (track[i], track[i + 1]);
            (a + f * (b - a), (b - a) / self.dx_m)
        } else if x_m < self.x0_m {
            (track[0], 0.0)
        } else {
            (track[last], 0.0)
        }
    }

    /// `value` of the track under `y_m`, or the mean of both tracks' on the centre line.
    fn across(&self, y_m: f64, value: impl Fn(&[f64]) -> f64) -> f64 {
        match self.track_at(y_m) {
            Some(track) => value(track),
            None => 0.5 * (value(&self.left_m) + value(&self.right_m)),
        }
    }

    /// Road height at (x, y), m: left track for y > 0, right for y < 0, their mean at y = 0.
    pub fn height_m(&self, x_m: f64, y_m: f64) -> f64 {
        self.across(y_m, |t| self.track_height_and_slope(t, x_m).0)
    }

    /// Road slope dh/dx at (x, y), with the tracks of [`RoadProfile::height_m`].
    pub fn slope(&self, x_m: f64, y_m: f64) -> f64 {
        self.across(y_m, |t| self.track_height_and_slope(t, x_m).1)
    }

    /// Largest |h| of either track, m.
    pub fn peak_height_m(&self) -> f64 {
        self.left_m.iter().chain(&self.right_m).fold(0.0, |a, h| a.max(h.abs()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_between_samples_and_level_beyond() {
        let p = RoadProfile::new(1.0, 0.5, vec![0.0, 0.1, -0.1], vec![0.2, 0.2, 0.0]).unwrap();
        assert_eq!(p.length_m(), 1.0);
        const ROUNDING_M: f64 = 1e-15;
        assert!((p.height_m(1.25, 1.0) - 0.05).abs() < ROUNDING_M);
        assert!((p.slope(1.25, 1.0) - 0.2).abs() < ROUNDING_M);
        assert!((p.height_m(1.75, -1.0) - 0.1).abs() < ROUNDING_M);
        assert!((p.height_m(1.25, 0.0) - 0.5 * (0.05 + 0.2)).abs() < ROUNDING_M);
        assert_eq!(p.height_m(0.0, 1.0), 0.0);
        assert_eq!(p.height_m(5.0, 1.0), -0.1);
        assert_eq!(p.slope(5.0, 1.0), 0.0);
        // At a sample the slope is that of the cell to its right.
        assert!((p.slope(1.5, 1.0) - (-0.4)).abs() < ROUNDING_M);
        assert_eq!(p.peak_height_m(), 0.2);
        assert!(RoadProfile::new(0.0, 0.0, vec![0.0; 2], vec![0.0; 2]).is_err());
        assert!(RoadProfile::new(0.0, 1.0, vec![0.0; 3], vec![0.0; 2]).is_err());
        assert!(RoadProfile::new(0.0, 1.0, vec![0.0, f64::NAN], vec![0.0; 2]).is_err());
    }
}
