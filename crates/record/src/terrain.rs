//! The road as the twin saw it: its heightfield as a triangle mesh (`world/terrain`), coloured by
//! height and thinned along the road so that the file stays small.

use rerun::Mesh3D;
use ridecheck_machine::HeightGrid;

use crate::style;

/// Largest number of terrain vertices drawn, so that the mesh stays under ~0.6 MB (28 bytes a
/// vertex: position, normal, colour; 24 a pair of triangles). The twin's field (columns at most
/// 2 mm apart along x; 5 rows across, half a track apart: the centre line, both wheel tracks and
/// one row beyond each) keeps every row ([`MAX_TERRAIN_ROWS`]) and is thinned along x only: a 0.8 s
/// bump run (about 5 200 columns) is drawn every third column, 6 mm apart; a 10 s run at 20 km/h
/// (forced-sine, about 31 000 columns) every 13th, 2.6 cm apart (some 120 points per wavelength).
pub const MAX_TERRAIN_VERTICES: usize = 12_000;

/// Most rows of terrain drawn across the road: lateral rows are kept whole up to this many (the
/// twin's field has 5 rows half a track apart, and dropping one would move a one-track bump's edge).
pub const MAX_TERRAIN_ROWS: usize = 64;

/// Strides (along x, along y) that keep the terrain mesh under [`MAX_TERRAIN_VERTICES`]: every row
/// across the road up to [`MAX_TERRAIN_ROWS`], then the columns along the road thinned to fit.
pub fn terrain_stride(grid: &HeightGrid) -> (usize, usize) {
    let sy = grid.ny.div_ceil(MAX_TERRAIN_ROWS).max(1);
    let rows = strided(grid.ny, sy).len();
    let mut sx = 1;
    while strided(grid.nx, sx).len() * rows > MAX_TERRAIN_VERTICES && sx < grid.nx {
        sx += 1;
    }
    (sx, sy)
}

/// Indices 0, s, 2s, ... and always the last one.
fn strided(n: usize, stride: usize) -> Vec<usize> {
    let mut v: Vec<usize> = (0..n).step_by(stride.max(1)).collect();
    if n > 0 && v.last() != Some(&(n - 1)) {
        v.push(n - 1);
    }
    v
}

/// The terrain as a triangle mesh of the twin's own heightfield (thinned by [`terrain_stride`]).
pub fn terrain_mesh(grid: &HeightGrid) -> Mesh3D {
    let (sx, sy) = terrain_stride(grid);
    let xs = strided(grid.nx, sx);
    let ys = strided(grid.ny, sy);
    let peak = grid.heights_m.iter().fold(0.0_f64, |m, h| m.max(h.abs()));
    let h = |ix: usize, iy: usize| grid.heights_m[iy * grid.nx + ix];
    let mut positions = Vec::with_capacity(xs.len() * ys.len());
    let mut normals = Vec::with_capacity(xs.len() * ys.len());
    let mut colors = Vec::with_capacity(xs.len() * ys.len());
    for (jy, &iy) in ys.iter().enumerate() {
        for (jx, &ix) in xs.iter().enumerate() {
            let z = h(ix, iy);
            positions.push([
                (grid.x0_m + ix as f64 * grid.dx_m) as f32,
                (grid.y0_m + iy as f64 * grid.dy_m) as f32,
                z as f32,
            ]);
            // Normal from central differences on the drawn grid.
            let (xa, xb) = (xs[jx.saturating_sub(1)], xs[(jx + 1).min(xs.len() - 1)]);
            let (ya, yb) = (ys[jy.saturating_sub(1)], ys[(jy + 1).min(ys.len() - 1)]);
            let dhdx = if xb > xa {
                (h(xb, iy) - h(xa, iy)) / ((xb - xa) as f64 * grid.dx_m)
            } else {
                0.0
            };
            let dhdy = if yb > ya {
                (h(ix, yb) - h(ix, ya)) / ((yb - ya) as f64 * grid.dy_m)
            } else {
                0.0
            };
            let norm = (dhdx * dhdx + dhdy * dhdy + 1.0).sqrt();
            normals.push([(-dhdx / norm) as f32, (-dhdy / norm) as f32, (1.0 / norm) as f32]);
            colors.push(style::terrain_color(z, peak));
        }
    }
    let nx = xs.len() as u32;
    let mut triangles = Vec::with_capacity(2 * xs.len() * ys.len());
    for jy in 0..ys.len().saturating_sub(1) as u32 {
        for jx in 0..nx.saturating_sub(1) {
            let a = jy * nx + jx;
            let (b, c, d) = (a + 1, a + nx, a + nx + 1);
            triangles.push([a, b, d]);
            triangles.push([a, d, c]);
        }
    }
    Mesh3D::new(positions)
        .with_vertex_normals(normals)
        .with_vertex_colors(colors)
        .with_triangle_indices(triangles)
}
