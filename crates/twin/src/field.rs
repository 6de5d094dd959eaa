//! The road as a parry3d [`HeightField`]: built from the exact [`Terrain`], queried by vertical ray
//! casts, returned as a [`HeightGrid`].
//!
//! # Layout
//! - Columns (x): spacing at most `TwinConfig::heightfield_cell_m`, reduced so that the kinks of the
//!   profile (where the slope jumps: the start and end of a half-sine bump, the start of a sinusoid
//!   on each wheel track) fall on samples. A sampled road ([`Terrain::Profile`]) is linear between its
//!   own samples, so every sample is a kink: the columns are its samples whatever the cell, and along
//!   each track the field is that road exactly. Between samples the field is linear (each cell is two
//!   triangles), so a kink between two samples would be cut by a chord: an error of order
//!   (slope jump) x (spacing) / 4, far larger than the curvature error h'' dx^2 / 8 elsewhere.
//! - Rows (y): spacing `half_track_m`, so that the two wheel tracks y = -l and y = +l lie exactly on
//!   rows: along a track the field is the exact profile sampled at the columns and linear between
//!   them, whatever the terrain does across the road (the coarse y spacing costs nothing on the
//!   wheel paths). One extra row beyond each track, and one on the centre line, give 5 rows.
//! - x extent: every wheel path for the whole run plus [`FIELD_MARGIN_M`] at both ends.
//!
//! # Frames
//! parry's heightfield is Y-up: heights along local y, columns along local x, rows along local z, and
//! the field is centred on its frame. The collider is placed at the field's centre and rotated by
//! +90 degrees about x (local y -> world z, local z -> world -y), so parry row i is world row
//! `ny - 1 - i` of the [`HeightGrid`] (whose rows run along +y).

use parry3d::math::{Pose, Real, Rotation, Vector};
use parry3d::query::{Ray, RayCast};
use parry3d::shape::HeightField;
use parry3d::utils::Array2;
use ridecheck_machine::{HeightGrid, Machine, Terrain, Wheel};

use crate::error::{TwinError, invalid};

/// Length of road added before the rear wheels' start and after the front wheels' end, m: the
/// field must cover the last step's look-ahead and leave some road around the machine in 3-D views.
pub const FIELD_MARGIN_M: f64 = 1.0;

/// Rows on each side beyond a wheel track (y spacing = half track), so the tracks are inner rows.
const ROWS_BEYOND_TRACK: usize = 1;

/// Default largest number of height samples a field may hold (40 MB of f64): refuses runs that
/// would need gigabytes (a very long duration at a very fine cell) instead of exhausting memory.
/// A run may raise it (`TwinConfig::max_field_samples`) when its memory budget allows.
pub const MAX_FIELD_SAMPLES: usize = 5_000_000;

/// How far above the field's highest point a height query's ray starts, m (any positive value works;
/// 1 m keeps the time of impact of the order of the heights).
const RAY_START_ABOVE_M: f64 = 1.0;

/// A point exactly on a cell edge (a column line, the row of a wheel track, a cell diagonal) can be
/// missed by both triangles' inclusive barycentric tests through rounding; the query is then
/// repeated this far away along x, on each side (m). The height changes by at most
/// slope x 1e-9 m, far below every tolerance.
const EDGE_RETRY_OFFSET_M: f64 = 1e-9;

/// Half-width of the neighbourhood of a kink where the exact slope is taken on either side, m: at a
/// kink the slope is undefined and the field's triangle may belong to either side.
const KINK_SIDE_M: f64 = 1e-9;

/// Error of the heightfield against the exact terrain along the four wheel paths: the largest
/// height and rate errors seen at the wheel points the twin visited.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FieldError {
    /// Largest |h_field - h_exact|, m.
    pub max_height_error_m: f64,
    /// Largest |v dh/dx_field - v dh/dx_exact|, m/s.
    pub max_rate_error_m_s: f64,
}

/// The road of a run: the parry3d shape, its placement, and the same data as a [`HeightGrid`].
#[derive(Debug, Clone)]
pub struct RoadField {
    /// The parry heightfield, in its own Y-up frame.
    pub(crate) shape: HeightField,
    /// World position of the field's frame origin (the centre of the grid), m.
    pub(crate) center_m: [f64; 2],
    /// Top of the ray casts in the field's frame, m.
    ray_start_y_m: f64,
    /// The grid in the world frame.
    pub(crate) grid: HeightGrid,
}

/// Where the profile's slope jumps along the wheel track at `y_m` (x positions, m).
fn kinks_on_track(terrain: &Terrain, y_m: f64) -> Vec<f64> {
    match *terrain {
        // Every sample of a profile is a kink: `layout` puts the columns on them.
        Terrain::Flat | Terrain::Profile(_) => Vec::new(),
        Terrain::Sinusoid {
            start_x_m,
            crest_angle_rad,
            ..
        } => vec![start_x_m + y_m * crest_angle_rad.tan()],
        Terrain::Bump {
            length_m,
            start_x_m,
            track,
            ..
        } => {
            if track.covers(y_m) {
                vec![start_x_m, start_x_m + length_m]
            } else {
                Vec::new()
            }
        }
    }
}

/// The column spacing and first column: the largest spacing <= `cell_m` that puts the kinks on
/// samples (when there are two distinct kinks, their distance is made a whole number of cells),
/// and a first column at or below `x_min_m`.
fn column_layout(kinks: &[f64], cell_m: f64, x_min_m: f64) -> (f64, f64) {
    let mut kinks: Vec<f64> = kinks.to_vec();
    kinks.sort_by(f64::total_cmp);
    kinks.dedup_by(|a, b| (*a - *b).abs() < KINK_SIDE_M);
    let Some(&anchor) = kinks.first() else {
        return (cell_m, x_min_m);
    };
    let mut dx = cell_m;
    // Two kinks closer than a cell (a crest angle near zero) are not both aligned: the second then
    // lies within a cell of a sample anyway, and aligning it would shrink the cell to their distance.
    if let Some(&other) = kinks.get(1) {
        let span = other - anchor;
        if span >= cell_m {
            dx = span / (span / cell_m).ceil();
        }
    }
    let cells_before = ((anchor - x_min_m) / dx).ceil();
    (dx, anchor - cells_before * dx)
}

/// The columns and rows of a field: spacing and first sample along x and y, and their counts.
struct Layout {
    /// From the first column to the end of the last wheel path and its margin, m.
    length_m: f64,
    dx: f64,
    x0: f64,
    nx: usize,
    dy: f64,
    y0: f64,
    ny: usize,
}

/// The layout of the field of `machine` running `duration_s` over `terrain`, columns at most
/// `cell_m` apart (see the module's *Layout*); the counts saturate instead of overflowing.
fn layout(machine: &Machine, terrain: &Terrain, duration_s: f64, cell_m: f64) -> Layout {
    let xs: Vec<f64> = Wheel::ALL.iter().map(|&w| machine.wheel_x_m(w)).collect();
    let x_min = xs.iter().copied().fold(f64::INFINITY, f64::min) - FIELD_MARGIN_M;
    let x_max = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max) + machine.speed_m_s * duration_s + FIELD_MARGIN_M;
    let track_ys = [-machine.half_track_m, machine.half_track_m];
    let kinks: Vec<f64> = track_ys
        .iter()
        .flat_map(|&y| kinks_on_track(terrain, y))
        .filter(|&x| (x_min..=x_max).contains(&x))
        .collect();
    let (dx, x0) = match terrain {
        // A profile is linear between its samples: columns on them are the road exactly, and a
        // finer cell would only repeat its straight pieces (5 times the memory at the 2 mm default).
        Terrain::Profile(p) => {
            let dx = p.dx_m;
            (dx, p.x0_m - ((p.x0_m - x_min) / dx).ceil() * dx)
        }
        _ => column_layout(&kinks, cell_m, x_min),
    };
    // `as usize` saturates (a NaN gives 0, then 1 column): the count is checked before any use.
    let nx = (((x_max - x0) / dx).ceil() as usize).saturating_add(1);
    let dy = machine.half_track_m;
    let ny = 2 * (ROWS_BEYOND_TRACK + 1) + 1;
    let y0 = -((ROWS_BEYOND_TRACK + 1) as f64) * dy;
    Layout {
        length_m: x_max - x0,
        dx,
        x0,
        nx,
        dy,
        y0,
        ny,
    }
}

/// Number of height samples of the field [`RoadField::build`] makes for `machine` running
/// `duration_s` over `terrain` with columns at most `cell_m` apart (saturating at `usize::MAX`):
/// what a run's budget counts before any field is built.
pub fn field_samples(machine: &Machine, terrain: &Terrain, duration_s: f64, cell_m: f64) -> usize {
    let l = layout(machine, terrain, duration_s, cell_m);
    l.nx.saturating_mul(l.ny)
}

impl RoadField {
    /// Builds the field for `machine` running `duration_s` over `terrain`, with columns at most
    /// `cell_m` apart. Refuses a field of more than `max_samples` (by default
    /// [`MAX_FIELD_SAMPLES`], `TwinConfig::max_field_samples`), naming `heightfield_cell_m`.
    pub(crate) fn build(
        machine: &Machine,
        terrain: &Terrain,
        duration_s: f64,
        cell_m: f64,
        max_samples: usize,
    ) -> Result<RoadField, TwinError> {
        let Layout {
            length_m,
            dx,
            x0,
            nx,
            dy,
            y0,
            ny,
        } = layout(machine, terrain, duration_s, cell_m);
        if nx.saturating_mul(ny) > max_samples {
            return Err(invalid(
                "heightfield_cell_m",
                format!(
                    "the heightfield would need {nx} x {ny} samples (cell {dx} m over {length_m:.1} m), more than {max_samples}"
                ),
            ));
        }
        let mut heights_m = Vec::with_capacity(nx * ny);
        for iy in 0..ny {
            let y = y0 + iy as f64 * dy;
            for ix in 0..nx {
                heights_m.push(terrain.height_m(x0 + ix as f64 * dx, y));
            }
        }
        let grid = HeightGrid {
            x0_m: x0,
            dx_m: dx,
            nx,
            y0_m: y0,
            dy_m: dy,
            ny,
            heights_m,
        };
        Ok(Self::from_grid(grid))
    }

    /// The parry shape of a grid (rows reversed: parry's local z is world -y).
    fn from_grid(grid: HeightGrid) -> RoadField {
        let (nx, ny) = (grid.nx, grid.ny);
        // Array2 is column-major: element (i, j) at i + j * nrows; rows i along local z.
        let mut data = vec![0.0; nx * ny];
        for j in 0..nx {
            for i in 0..ny {
                data[i + j * ny] = grid.heights_m[(ny - 1 - i) * nx + j];
            }
        }
        let max_height = grid.heights_m.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let scale = Vector::new((nx - 1) as Real * grid.dx_m, 1.0, (ny - 1) as Real * grid.dy_m);
        let shape = HeightField::new(Array2::new(ny, nx, data), scale);
        let center_m = [
            grid.x0_m + 0.5 * (nx - 1) as f64 * grid.dx_m,
            grid.y0_m + 0.5 * (ny - 1) as f64 * grid.dy_m,
        ];
        RoadField {
            shape,
            center_m,
            ray_start_y_m: max_height + RAY_START_ABOVE_M,
            grid,
        }
    }

    /// The collider's pose in the world: at the grid's centre, local Y-up turned to world Z-up.
    pub(crate) fn world_pose(&self) -> Pose {
        Pose::from_parts(
            Vector::new(self.center_m[0], self.center_m[1], 0.0),
            Rotation::from_rotation_x(std::f64::consts::FRAC_PI_2),
        )
    }

    /// The grid (world frame).
    pub fn grid(&self) -> &HeightGrid {
        &self.grid
    }

    /// Casts one vertical ray at world (x, y): (height m, dh/dx), or None on a miss.
    fn cast(&self, x_m: f64, y_m: f64) -> Option<(f64, f64)> {
        // World -> field frame: local x = world x, local z = -(world y), local y = world z.
        let origin = Vector::new(x_m - self.center_m[0], self.ray_start_y_m, -(y_m - self.center_m[1]));
        let ray = Ray::new(origin, Vector::new(0.0, -1.0, 0.0));
        let hit = self.shape.cast_local_ray_and_get_normal(&ray, Real::MAX, true)?;
        let n = hit.normal;
        // The triangle's plane: n . (dx, dh, dz) = 0 along local x gives dh/dx = -n.x / n.y.
        Some((self.ray_start_y_m - hit.time_of_impact, -n.x / n.y))
    }

    /// Road height and slope dh/dx of the field at world (x, y), by a vertical ray cast into the
    /// parry shape (retried 1e-9 m, `EDGE_RETRY_OFFSET_M`, to either side if it slips between triangles).
    /// Panics if the point is outside the field (the field is built to cover every wheel path).
    pub fn height_and_slope(&self, x_m: f64, y_m: f64) -> (f64, f64) {
        self.cast(x_m, y_m)
            .or_else(|| self.cast(x_m + EDGE_RETRY_OFFSET_M, y_m))
            .or_else(|| self.cast(x_m - EDGE_RETRY_OFFSET_M, y_m))
            .unwrap_or_else(|| panic!("no heightfield under ({x_m}, {y_m}): the field does not cover the wheel path"))
    }

    /// Accumulates the field's error at a wheel point against the exact terrain.
    pub(crate) fn record_error(
        acc: &mut FieldError,
        terrain: &Terrain,
        speed_m_s: f64,
        x_m: f64,
        y_m: f64,
        field_height_m: f64,
        field_slope: f64,
    ) {
        let exact = terrain.height_m(x_m, y_m);
        acc.max_height_error_m = acc.max_height_error_m.max((field_height_m - exact).abs());
        // At a kink the slope is one-sided and the field's triangle may lie on either side.
        let rate_err = |s: f64| (speed_m_s * (field_slope - s)).abs();
        let err = rate_err(terrain.slope(x_m - KINK_SIDE_M, y_m)).min(rate_err(terrain.slope(x_m + KINK_SIDE_M, y_m)));
        acc.max_rate_error_m_s = acc.max_rate_error_m_s.max(err);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ridecheck_machine::Track;

    fn bump() -> Terrain {
        Terrain::Bump {
            height_m: 0.2,
            length_m: 1.587,
            start_x_m: 2.3,
            track: Track::Right,
        }
    }

    #[test]
    fn sinusoid_with_a_crest_angle_is_exact_on_both_tracks() {
        let m = Machine::paper_mmt45();
        for crest_deg in [5.0f64, 1e-7] {
            let terrain = Terrain::Sinusoid {
                amplitude_m: 0.05,
                wavelength_m: 2.0,
                start_x_m: 2.5,
                crest_angle_rad: crest_deg.to_radians(),
            };
            let field = RoadField::build(&m, &terrain, 1.0, 0.002, MAX_FIELD_SAMPLES).unwrap();
            let g = field.grid();
            assert!(g.dx_m <= 0.002 && g.dx_m > 0.001, "dx {}", g.dx_m);
            // Along each track: h'' dx^2 / 8 with h'' = A (2 pi / lambda)^2 = 0.49 m^-1.
            let bound_m = 0.05 * (std::f64::consts::PI).powi(2) * g.dx_m * g.dx_m / 8.0;
            // The near-zero angle leaves its second kink up to a cell from a sample: slope jump
            // A 2 pi / lambda = 0.16 times a quarter cell.
            let kink_m = 0.05 * std::f64::consts::PI * g.dx_m / 4.0;
            // Both kinks aligned at 5 deg: only the curvature bound (plus the edge retry's 1e-9 m x slope).
            const RETRY_M: f64 = 1e-9;
            let tolerance_m = if crest_deg > 1.0 {
                bound_m + RETRY_M
            } else {
                bound_m.max(kink_m)
            };
            for y in [-m.half_track_m, m.half_track_m] {
                for i in 0..4000 {
                    let x = 2.0 + i as f64 * 1e-3 + 1.3e-4;
                    let (h, _) = field.height_and_slope(x, y);
                    let err = (h - terrain.height_m(x, y)).abs();
                    assert!(err < tolerance_m, "crest {crest_deg} deg, y {y}, x {x}: {err}");
                }
            }
        }
    }

    #[test]
    fn kinks_fall_on_samples_and_field_matches_samples() {
        let m = Machine::paper_mmt45();
        let field = RoadField::build(&m, &bump(), 2.0, 0.01, MAX_FIELD_SAMPLES).unwrap();
        let g = field.grid();
        let k0 = (2.3 - g.x0_m) / g.dx_m;
        let k1 = (2.3 + 1.587 - g.x0_m) / g.dx_m;
        // Distances in cells from the first column: whole numbers up to rounding of x0 + i dx.
        const ROUNDING_CELLS: f64 = 1e-9;
        assert!((k0 - k0.round()).abs() < ROUNDING_CELLS, "{k0}");
        assert!((k1 - k1.round()).abs() < ROUNDING_CELLS, "{k1}");
        assert!(g.dx_m <= 0.01);
        // The ray cast returns the samples on the right track and zero on the left one. A ray exactly
        // on a column line may slip between triangles and be retried 1e-9 m aside: slope x 1e-9.
        const RAY_ROUNDING_M: f64 = 1e-9;
        for ix in (0..g.nx).step_by(7) {
            let x = g.x0_m + ix as f64 * g.dx_m;
            let (h, _) = field.height_and_slope(x, -m.half_track_m);
            assert!(
                (h - bump().height_m(x, -m.half_track_m)).abs() < RAY_ROUNDING_M,
                "x {x}: {h} vs {}",
                bump().height_m(x, -m.half_track_m)
            );
            let (h, _) = field.height_and_slope(x + 0.3 * g.dx_m, m.half_track_m);
            assert!(h.abs() < RAY_ROUNDING_M);
        }
        // The top of the bump, mid-cell: linear between samples.
        let x = 2.3 + 0.5 * 1.587 + 0.25 * g.dx_m;
        let (h, s) = field.height_and_slope(x, -m.half_track_m);
        let ix = ((x - g.x0_m) / g.dx_m).floor() as usize;
        let row = 1; // y = -l
        let (h0, h1) = (g.heights_m[row * g.nx + ix], g.heights_m[row * g.nx + ix + 1]);
        let fx = (x - (g.x0_m + ix as f64 * g.dx_m)) / g.dx_m;
        assert!((h - (h0 + fx * (h1 - h0))).abs() < RAY_ROUNDING_M);
        const SLOPE_ROUNDING: f64 = 1e-9;
        assert!((s - (h1 - h0) / g.dx_m).abs() < SLOPE_ROUNDING);
        assert_eq!(g.y0_m + row as f64 * g.dy_m, -m.half_track_m);
    }
}
