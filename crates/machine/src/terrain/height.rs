//! The largest road a machine may be run over: every road's peak height, and a random road's band
//! RMS, held to a fraction of the machine's size, the key of the road's height named when it is not.

use super::{Terrain, TerrainSpec};
use crate::key_error::KeyError;
use crate::machine::Machine;
use crate::road::RandomRoad;
use crate::toml_table::show;

/// The largest road height a machine may be run over, as a fraction of its size (the smaller of
/// its half track l and half its wheelbase): a height of l under one track (or of half the
/// wheelbase under one axle) tilts the body by atan(1/2) = 27 deg, where eq. (2)'s cos th = 1 is
/// already 11 % off; beyond it the road is an obstacle as high as the machine is wide, not a ride,
/// and its numbers (2.2e150 m of heave for Gd(n0) = 1e300 m^3) compare nothing. The paper's
/// inputs (0.2 m) are a fifth of it on the MMT 45 (l = 1 m). Checked for the peak height of every
/// road, and for a random road's band RMS before it is synthesised.
pub const MAX_ROAD_HEIGHT_OVER_MACHINE_SIZE: f64 = 1.0;

/// The machine's size a road height is held to ([`MAX_ROAD_HEIGHT_OVER_MACHINE_SIZE`]), m: the
/// smaller of its half track and half its wheelbase.
pub fn machine_size_m(machine: &Machine) -> f64 {
    machine.half_track_m.min(0.5 * machine.wheelbase_m())
}

impl TerrainSpec {
    /// The key of the road's height in its table: `height_m`, `amplitude_m`, `file`, or for a
    /// random road the key that sets its roughness.
    fn height_key(&self) -> &'static str {
        match self {
            TerrainSpec::Flat => "kind",
            TerrainSpec::Sinusoid { .. } => "amplitude_m",
            TerrainSpec::Bump { .. } => "height_m",
            TerrainSpec::Random(road) => random_road_key(road),
            TerrainSpec::Measured { .. } => "file",
        }
    }

    /// Refuses a placed road higher than [`MAX_ROAD_HEIGHT_OVER_MACHINE_SIZE`] times the machine's
    /// size, or with a height that is not finite, naming the key of its height.
    pub(super) fn check_height(&self, machine: &Machine, terrain: &Terrain) -> Result<(), KeyError> {
        let finite = match terrain {
            Terrain::Profile(p) => p.left_m.iter().chain(&p.right_m).all(|h| h.is_finite()),
            other => other.peak_height_m().is_finite(),
        };
        let peak_m = terrain.peak_height_m();
        let size_m = machine_size_m(machine);
        let bound_m = MAX_ROAD_HEIGHT_OVER_MACHINE_SIZE * size_m;
        if finite && peak_m <= bound_m {
            return Ok(());
        }
        Err(KeyError::new(
            self.height_key(),
            format!(
                "the road's largest height is {} m, more than the largest road height for machine {}: \
                 {MAX_ROAD_HEIGHT_OVER_MACHINE_SIZE} x its size {} m (the smaller of its half track and half its \
                 wheelbase; a road that high tilts the body 27 deg or more): no ride of this machine",
                if finite { show(peak_m) } else { "not finite".to_string() },
                machine.name,
                show(size_m)
            ),
        ))
    }
}

/// The key that sets a random road's roughness: `gd_n0_m3` when the file gives it, else `waviness`
/// when it departs from ISO 8608's 2, else `class`.
pub(super) fn random_road_key(road: &RandomRoad) -> &'static str {
    if road.class.is_none() {
        "gd_n0_m3"
    } else if road.waviness != crate::road::iso8608::DEFAULT_WAVINESS {
        "waviness"
    } else {
        "class"
    }
}
