//! The road under the machine, shared by both models: height h(x, y) and slope dh/dx.
//!
//! Each wheel's input is z_i(t) = h(x_i + v t, y_i) and its rate v dh/dx (eq. 1 and section 4 of the
//! paper), where (x_i, y_i) is the wheel's position relative to the centre of mass at t = 0.

use std::f64::consts::PI;
use std::path::PathBuf;
use std::sync::Arc;

use crate::frame::Wheel;
use crate::key_error::KeyError;
use crate::machine::Machine;
use crate::road::iso8608::DEFAULT_DX_M;
use crate::road::{RandomRoad, RoadProfile};
use crate::toml_table::{LoadError, TomlTable, show};

mod height;

use self::height::random_road_key;
pub use self::height::{MAX_ROAD_HEIGHT_OVER_MACHINE_SIZE, machine_size_m};

/// The lateral extent of a bump.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Track {
    /// Under the right wheels only (y < 0).
    Right,
    /// Under the left wheels only (y > 0).
    Left,
    /// Across the whole road.
    Both,
}

impl Track {
    /// Whether the point at lateral position `y_m` is on this track.
    pub fn covers(self, y_m: f64) -> bool {
        match self {
            Track::Right => y_m < 0.0,
            Track::Left => y_m > 0.0,
            Track::Both => true,
        }
    }

    /// `right`, `left` or `both`.
    pub fn name(self) -> &'static str {
        match self {
            Track::Right => "right",
            Track::Left => "left",
            Track::Both => "both",
        }
    }
}

/// Which axle a road feature is placed relative to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axle {
    /// The front axle (x = +l1 at t = 0).
    Front,
    /// The rear axle (x = -l2 at t = 0).
    Rear,
}

/// A road in world coordinates (x forward, y left, metres; the centre of mass is at x = 0 at t = 0).
#[derive(Debug, Clone, PartialEq)]
pub enum Terrain {
    /// h = 0 everywhere.
    Flat,
    /// Eq. (1) as a road: h = A sin(2 pi s / lambda) for s >= 0 and 0 before, with
    /// s = x - start_x - y tan(crest_angle). At speed v a wheel feels the pulsation w = 2 pi v / lambda;
    /// a crest angle gives the left and right wheels different phases (eq. 1 gives each wheel its own).
    Sinusoid {
        /// A, m.
        amplitude_m: f64,
        /// lambda, m.
        wavelength_m: f64,
        /// Where the profile starts (zero height, rising) on the centre line, m.
        start_x_m: f64,
        /// Angle of the crest lines to the lateral axis, rad (0: left and right in phase).
        crest_angle_rad: f64,
    },
    /// One half-sine bump h = A sin(pi (x - start_x) / L) for 0 <= x - start_x <= L, on one track or
    /// both. At speed v its passage lasts L / v = pi / w (section 4: z_i = 0.2 sin(11 t)).
    Bump {
        /// A, m.
        height_m: f64,
        /// L, m.
        length_m: f64,
        /// Where the bump starts, m.
        start_x_m: f64,
        /// Which track(s) it lies across.
        track: Track,
    },
    /// A sampled two-track road (an ISO 8608 random road or a measured profile), linear between
    /// samples, placed in the world frame ([`RoadProfile`]).
    Profile(Arc<RoadProfile>),
}

impl Terrain {
    /// Road height h(x, y), m.
    pub fn height_m(&self, x_m: f64, y_m: f64) -> f64 {
        match *self {
            Terrain::Flat => 0.0,
            Terrain::Sinusoid {
                amplitude_m,
                wavelength_m,
                start_x_m,
                crest_angle_rad,
            } => {
                let s = x_m - start_x_m - y_m * crest_angle_rad.tan();
                if s < 0.0 {
                    0.0
                } else {
                    amplitude_m * (2.0 * PI * s / wavelength_m).sin()
                }
            }
            Terrain::Bump {
                height_m,
                length_m,
                start_x_m,
                track,
            } => {
                let s = x_m - start_x_m;
                if !track.covers(y_m) || !(0.0..=length_m).contains(&s) {
                    0.0
                } else {
                    height_m * (PI * s / length_m).sin()
                }
            }
            Terrain::Profile(ref p) => p.height_m(x_m, y_m),
        }
    }

    /// Road slope dh/dx at (x, y) (one-sided from the right at the kinks of the profile).
    pub fn slope(&self, x_m: f64, y_m: f64) -> f64 {
        match *self {
            Terrain::Flat => 0.0,
            Terrain::Sinusoid {
                amplitude_m,
                wavelength_m,
                start_x_m,
                crest_angle_rad,
            } => {
                let s = x_m - start_x_m - y_m * crest_angle_rad.tan();
                if s < 0.0 {
                    0.0
                } else {
                    let kappa = 2.0 * PI / wavelength_m;
                    amplitude_m * kappa * (kappa * s).cos()
                }
            }
            Terrain::Bump {
                height_m,
                length_m,
                start_x_m,
                track,
            } => {
                let s = x_m - start_x_m;
                if !track.covers(y_m) || !(0.0..length_m).contains(&s) {
                    0.0
                } else {
                    let kappa = PI / length_m;
                    height_m * kappa * (kappa * s).cos()
                }
            }
            Terrain::Profile(ref p) => p.slope(x_m, y_m),
        }
    }

    /// Largest |h| anywhere, m.
    pub fn peak_height_m(&self) -> f64 {
        match *self {
            Terrain::Flat => 0.0,
            Terrain::Sinusoid { amplitude_m, .. } => amplitude_m.abs(),
            Terrain::Bump { height_m, .. } => height_m.abs(),
            Terrain::Profile(ref p) => p.peak_height_m(),
        }
    }

    /// The same road with every height multiplied by `factor` (for linearity checks).
    pub fn scaled(&self, factor: f64) -> Terrain {
        match *self {
            Terrain::Flat => Terrain::Flat,
            Terrain::Sinusoid {
                amplitude_m,
                wavelength_m,
                start_x_m,
                crest_angle_rad,
            } => Terrain::Sinusoid {
                amplitude_m: amplitude_m * factor,
                wavelength_m,
                start_x_m,
                crest_angle_rad,
            },
            Terrain::Bump {
                height_m,
                length_m,
                start_x_m,
                track,
            } => Terrain::Bump {
                height_m: height_m * factor,
                length_m,
                start_x_m,
                track,
            },
            Terrain::Profile(ref p) => Terrain::Profile(Arc::new(p.scaled(factor))),
        }
    }

    /// Where wheel `w` is on the road at time `t_s`: (x, y), m.
    pub fn wheel_point_m(machine: &Machine, w: Wheel, t_s: f64) -> (f64, f64) {
        (machine.wheel_x_m(w) + machine.speed_m_s * t_s, machine.wheel_y_m(w))
    }

    /// Road inputs of the four wheels at time `t_s`, in wheel order: heights z_i = h(x_i + v t, y_i), m.
    pub fn wheel_heights_m(&self, machine: &Machine, t_s: f64) -> [f64; 4] {
        Wheel::ALL.map(|w| {
            let (x, y) = Self::wheel_point_m(machine, w, t_s);
            self.height_m(x, y)
        })
    }

    /// Rates of the road inputs at time `t_s`, in wheel order: z_i' = v dh/dx, m/s.
    pub fn wheel_rates_m_s(&self, machine: &Machine, t_s: f64) -> [f64; 4] {
        Wheel::ALL.map(|w| {
            let (x, y) = Self::wheel_point_m(machine, w, t_s);
            machine.speed_m_s * self.slope(x, y)
        })
    }

    /// Short description for reports.
    pub fn describe(&self) -> String {
        match *self {
            Terrain::Flat => "flat road".to_string(),
            Terrain::Sinusoid {
                amplitude_m,
                wavelength_m,
                start_x_m,
                crest_angle_rad,
            } => format!(
                "sinusoid A = {amplitude_m} m, wavelength {wavelength_m:.4} m from x = {start_x_m:.4} m, crest angle {:.2} deg",
                crest_angle_rad.to_degrees()
            ),
            Terrain::Bump {
                height_m,
                length_m,
                start_x_m,
                track,
            } => format!(
                "half-sine bump A = {height_m} m, length {length_m:.4} m from x = {start_x_m:.4} m, {} track",
                track.name()
            ),
            Terrain::Profile(ref p) => format!(
                "two-track profile, {} samples every {} m from x = {:.4} m to {:.4} m",
                p.samples(),
                p.dx_m,
                p.x0_m,
                p.end_x_m()
            ),
        }
    }
}

/// Pulsation of the paper's bumps, rad/s: section 4, z_i = 0.2 sin(11 t) (Fig. 5).
pub const PAPER_BUMP_OMEGA_RAD_S: f64 = 11.0;

/// Most samples per track of a random road: its synthesis peaks at about
/// `SYNTHESIS_BYTES_PER_SAMPLE` of heap per sample (an FFT grid 8 times finer than the road's
/// bins, for the jittered frequencies), so 4e6 samples (40 km at 1 cm) is about 1 GB. Checked before
/// the road is synthesised.
pub const MAX_RANDOM_ROAD_SAMPLES: usize = 4_000_000;

/// Heap used by the synthesis of a random road per sample of a track, bytes (measured: 243).
pub const SYNTHESIS_BYTES_PER_SAMPLE: f64 = 243.0;

/// Amplitude of the paper's sinusoidal road, m: section 4, z_i = 0.2 sin(5,5 t).
pub const PAPER_SINE_AMPLITUDE_M: f64 = 0.2;
/// Pulsation of the paper's sinusoidal road, rad/s: section 4, z_i = 0.2 sin(5,5 t).
pub const PAPER_SINE_OMEGA_RAD_S: f64 = 5.5;

/// A road as written in a scenario file, before it is placed for a machine (its speed and axle
/// positions). Table keys:
/// - `kind = "flat"`;
/// - `kind = "sinusoid"`: `amplitude_m`, `omega_rad_s` (felt at the machine's speed),
///   `reach_time_s` (when the `axle` meets the start, default 0), `axle` (`front` default or `rear`),
///   `crest_angle_deg` (default 0);
/// - `kind = "bump"`: `height_m`, `omega_rad_s` (passage lasts pi / omega), `reach_time_s`, `axle`,
///   `track` (`right`, `left` or `both`);
/// - `kind = "iso8608"`: a random two-track road ([`RandomRoad::from_table`] lists its keys);
/// - `kind = "profile"`: `file`, a measured road (`x_m,left_m,right_m`, relative to the scenario file);
///   `random_road` (optional, default false): true for a measured stretch of random road, judged
///   like an ISO 8608 road by its statistics over a window (else the profile is judged as the road
///   it is, by its peaks, as a bump).
///
/// Sampled roads (the last two) are placed with their first sample under the rear axle at t = 0, so
/// they must be at least the wheelbase plus the run (`speed x duration`) long.
#[derive(Debug, Clone, PartialEq)]
pub enum TerrainSpec {
    /// A flat road.
    Flat,
    /// A sinusoidal road (eq. 1).
    Sinusoid {
        /// A, m.
        amplitude_m: f64,
        /// w, rad/s at the machine's speed.
        omega_rad_s: f64,
        /// The axle that meets the start.
        axle: Axle,
        /// When it meets it, s.
        reach_time_s: f64,
        /// Crest angle, rad.
        crest_angle_rad: f64,
    },
    /// A half-sine bump (section 4, Fig. 5).
    Bump {
        /// A, m.
        height_m: f64,
        /// w, rad/s: the passage lasts pi / w.
        omega_rad_s: f64,
        /// The axle that meets it first.
        axle: Axle,
        /// When that axle meets it, s.
        reach_time_s: f64,
        /// Which track(s).
        track: Track,
    },
    /// An ISO 8608 random road, generated when it is placed.
    Random(RandomRoad),
    /// A measured road read from a CSV file.
    Measured {
        /// The file, as resolved against the scenario file.
        file: PathBuf,
        /// Its samples, x from the file's first sample (x = 0).
        profile: Arc<RoadProfile>,
        /// `random_road = true`: a stretch of random road, judged by its statistics.
        random: bool,
    },
}

impl TerrainSpec {
    /// The half-sine bump of section 4 and Fig. 5 (z_i = A sin(11 t) while a wheel crosses it), of
    /// height `height_m` on `track`, met by the front axle at t = 0.1 s as in the scenario files.
    pub fn paper_bump(height_m: f64, track: Track) -> TerrainSpec {
        TerrainSpec::Bump {
            height_m,
            omega_rad_s: PAPER_BUMP_OMEGA_RAD_S,
            axle: Axle::Front,
            reach_time_s: 0.1,
            track,
        }
    }

    /// The sinusoidal road of section 4 (z_i = 0.2 sin(5,5 t), left and right in phase), met by the
    /// front axle at t = 0.1 s as in `forced-sine`.
    pub fn paper_sine() -> TerrainSpec {
        TerrainSpec::Sinusoid {
            amplitude_m: PAPER_SINE_AMPLITUDE_M,
            omega_rad_s: PAPER_SINE_OMEGA_RAD_S,
            axle: Axle::Front,
            reach_time_s: 0.1,
            crest_angle_rad: 0.0,
        }
    }

    /// Reads a `[terrain]` table (see the type's docs for the keys) and checks its values.
    pub fn from_table(t: &mut TomlTable) -> Result<TerrainSpec, LoadError> {
        let kind = t.choice("kind", &["flat", "sinusoid", "bump", "iso8608", "profile"])?;
        let axle = |t: &mut TomlTable| -> Result<Axle, LoadError> {
            if !t.has("axle") {
                return Ok(Axle::Front);
            }
            Ok(match t.choice("axle", &["front", "rear"])?.as_str() {
                "front" => Axle::Front,
                _ => Axle::Rear,
            })
        };
        let reach = |t: &mut TomlTable| -> Result<f64, LoadError> {
            let x = t.opt_f64("reach_time_s")?.unwrap_or(0.0);
            if x < 0.0 {
                return Err(t.error("reach_time_s", format!("must be >= 0, found {}", show(x))));
            }
            Ok(x)
        };
        let spec = match kind.as_str() {
            "flat" => TerrainSpec::Flat,
            "iso8608" => TerrainSpec::Random(RandomRoad::from_table(t)?),
            "profile" => {
                let written = t.string("file")?;
                let base = t.file().parent().unwrap_or(std::path::Path::new("."));
                let file = base.join(&written);
                let profile = crate::road::csv::read_profile(&file).map_err(|e| match e {
                    LoadError::Io { file, reason } => {
                        t.error("file", format!("cannot read the profile {}: {reason}", file.display()))
                    }
                    e => e,
                })?;
                TerrainSpec::Measured {
                    file,
                    profile: Arc::new(profile),
                    random: t.opt_bool("random_road")?.unwrap_or(false),
                }
            }
            "sinusoid" => {
                let crest_deg = t.opt_f64("crest_angle_deg")?.unwrap_or(0.0);
                if crest_deg.abs() >= 90.0 {
                    return Err(t.error(
                        "crest_angle_deg",
                        format!("must lie in (-90, 90), found {}", show(crest_deg)),
                    ));
                }
                TerrainSpec::Sinusoid {
                    amplitude_m: t.non_negative("amplitude_m")?,
                    omega_rad_s: t.positive("omega_rad_s")?,
                    axle: axle(t)?,
                    reach_time_s: reach(t)?,
                    crest_angle_rad: crest_deg.to_radians(),
                }
            }
            _ => {
                let track = match t.choice("track", &["right", "left", "both"])?.as_str() {
                    "right" => Track::Right,
                    "left" => Track::Left,
                    _ => Track::Both,
                };
                TerrainSpec::Bump {
                    height_m: t.f64("height_m")?,
                    omega_rad_s: t.positive("omega_rad_s")?,
                    axle: axle(t)?,
                    reach_time_s: reach(t)?,
                    track,
                }
            }
        };
        Ok(spec)
    }

    /// Whether the road is judged by the statistics of a random road: an ISO 8608 road, or a
    /// measured profile written with `random_road = true`.
    pub fn is_random(&self) -> bool {
        matches!(
            self,
            TerrainSpec::Random(_) | TerrainSpec::Measured { random: true, .. }
        )
    }

    /// Whether the road is a sampled one (random or measured).
    pub fn is_sampled(&self) -> bool {
        matches!(self, TerrainSpec::Random(_) | TerrainSpec::Measured { .. })
    }

    /// [`TerrainSpec::resolve`] for a run of `duration_s`: a sampled road must reach from the rear
    /// axle at t = 0 to the front axle at the end, the wheelbase plus `speed x duration`. Fails with
    /// the key at fault (`length_m`, `dx_m` or `file` of the road, `duration_s` of the run, or a
    /// machine key) and the reason otherwise.
    pub fn resolve_run(&self, machine: &Machine, duration_s: f64) -> Result<Terrain, KeyError> {
        let needed_m = machine.wheelbase_m() + machine.speed_m_s * duration_s;
        let (key, length_m) = match self {
            TerrainSpec::Random(road) => ("length_m", road.length_m.unwrap_or(needed_m)),
            TerrainSpec::Measured { profile, .. } => ("file", profile.length_m()),
            _ => return self.resolve(machine),
        };
        if machine.speed_m_s <= 0.0 {
            return Err(KeyError::new(
                "speed_km_h",
                "must be > 0 for a road that is not flat".to_string(),
            ));
        }
        if let TerrainSpec::Random(road) = self {
            // The band RMS, before any synthesis (an absurd Gd(n0) or waviness would overflow it).
            let rms_m = road.band_variance_m2().sqrt();
            let bound_m = MAX_ROAD_HEIGHT_OVER_MACHINE_SIZE * machine_size_m(machine);
            if !rms_m.is_finite() || rms_m > bound_m {
                return Err(KeyError::new(
                    random_road_key(road),
                    format!(
                        "the road's RMS height over its band is {} m (Gd(n0) = {} m^3, waviness {}), more than the \
                         largest road height for machine {}: {MAX_ROAD_HEIGHT_OVER_MACHINE_SIZE} x its size {} m (the \
                         smaller of its half track and half its wheelbase): no ride of this machine",
                        show(rms_m),
                        show(road.gd_n0_m3),
                        show(road.waviness),
                        machine.name,
                        show(machine_size_m(machine))
                    ),
                ));
            }
            let samples = length_m / road.dx_m;
            if samples > MAX_RANDOM_ROAD_SAMPLES as f64 {
                // The count is length / dx: the key named is the one further, in orders of
                // magnitude, from what an ordinary road has (the run's own length, the default
                // spacing); a road as long as the run at a spacing no finer than the default is too
                // long a run.
                let too_long = (length_m / needed_m).ln();
                let too_fine = (DEFAULT_DX_M / road.dx_m).ln();
                let key = if road.length_m.is_some() && too_long > too_fine.max(0.0) {
                    "length_m"
                } else if too_fine > 0.0 {
                    "dx_m"
                } else {
                    "duration_s"
                };
                return Err(KeyError::new(
                    key,
                    format!(
                        "{} m of road at dx_m = {} m is {samples:.3e} samples per track, more than {MAX_RANDOM_ROAD_SAMPLES:.0e}: synthesising it would take ~{} GB (the run needs {} m of road; coarsen dx_m or shorten length_m)",
                        show(length_m),
                        show(road.dx_m),
                        show(samples * SYNTHESIS_BYTES_PER_SAMPLE / 1e9),
                        show(needed_m),
                    ),
                ));
            }
        }
        // A road exactly as long as needed is enough: allow the rounding of the sum above.
        const LENGTH_ROUNDING_M: f64 = 1e-9;
        if length_m + LENGTH_ROUNDING_M < needed_m {
            return Err(KeyError::new(
                key,
                format!(
                    "the road is {} m long, shorter than the wheelbase {} m plus the run {} m/s x {} s = {} m",
                    show(length_m),
                    show(machine.wheelbase_m()),
                    show(machine.speed_m_s),
                    show(duration_s),
                    show(needed_m)
                ),
            ));
        }
        // The first sample under the rear axle at t = 0.
        let profile = match self {
            TerrainSpec::Random(road) => road.generate(length_m, machine.half_track_m, machine.wheelbase_m()),
            TerrainSpec::Measured { profile, .. } => (**profile).clone(),
            _ => unreachable!("only sampled roads reach here"),
        };
        let terrain = Terrain::Profile(Arc::new(profile.shifted(-machine.l2_m)));
        self.check_height(machine, &terrain)?;
        Ok(terrain)
    }

    /// Places the road for `machine`: lengths from its speed, start from its axle positions.
    /// Fails (key `speed_km_h`, reason) when a road feature is asked of a machine that does not move.
    /// A sampled road is placed as for a run of zero duration: use [`TerrainSpec::resolve_run`] for a run.
    pub fn resolve(&self, machine: &Machine) -> Result<Terrain, KeyError> {
        let v = machine.speed_m_s;
        let axle_x = |axle: Axle| match axle {
            Axle::Front => machine.l1_m,
            Axle::Rear => -machine.l2_m,
        };
        if self.is_sampled() {
            return self.resolve_run(machine, 0.0);
        }
        if !matches!(self, TerrainSpec::Flat) && v <= 0.0 {
            return Err(KeyError::new(
                "speed_km_h",
                "must be > 0 for a road that is not flat".to_string(),
            ));
        }
        let terrain = match *self {
            TerrainSpec::Flat => Terrain::Flat,
            TerrainSpec::Random(_) | TerrainSpec::Measured { .. } => unreachable!("placed by resolve_run above"),
            TerrainSpec::Sinusoid {
                amplitude_m,
                omega_rad_s,
                axle,
                reach_time_s,
                crest_angle_rad,
            } => Terrain::Sinusoid {
                amplitude_m,
                wavelength_m: 2.0 * PI * v / omega_rad_s,
                start_x_m: axle_x(axle) + v * reach_time_s,
                crest_angle_rad,
            },
            TerrainSpec::Bump {
                height_m,
                omega_rad_s,
                axle,
                reach_time_s,
                track,
            } => Terrain::Bump {
                height_m,
                length_m: v * PI / omega_rad_s,
                start_x_m: axle_x(axle) + v * reach_time_s,
                track,
            },
        };
        self.check_height(machine, &terrain)?;
        Ok(terrain)
    }
}

#[cfg(test)]
mod tests;
