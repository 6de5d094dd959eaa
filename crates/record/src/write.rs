//! Logging one [`RecordingContent`] into a rerun stream: series, 3-D scene, documents, bars, sweeps.

use rerun::{
    BarChart, Boxes3D, Color, FillMode, LineStrip3D, LineStrips3D, Mesh3D, Points3D, RecordingStream, Scalars,
    SeriesLines, SeriesPoints, TextDocument, TimeColumn, Transform3D, ViewCoordinates,
};
use ridecheck_machine::{BodyPose, HeightGrid, Machine, RIDE_HEIGHT_M, Trace, Wheel};

use crate::resample::{decimate, interpolate};
use crate::style;
use crate::{ModelRun, RecordError, RecordOptions, RecordingContent, Sweep};

/// The one timeline of time-domain data: simulated time, s.
pub const TIMELINE: &str = "sim_time";

/// Largest number of terrain vertices drawn: the twin's heightfield (1 cm cells) is shown every
/// n-th point in both directions so that the mesh stays under ~0.6 MB (28 bytes a vertex, 24 a
/// triangle pair). A 60 m x 4 m road (10 s at 20 km/h) is then drawn every ~14 cm: 11 points along
/// a 1.6 m bump.
pub const MAX_TERRAIN_VERTICES: usize = 12_000;

/// Highest rate of the 3-D scene (poses, tires, contacts), Hz: the viewer plays at most 60 frames a
/// second, and 100 Hz still gives three poses per period of the fastest mode of the paper's machine
/// (pitch, ~32 Hz); the time series keep the full [`RecordOptions::rate_hz`].
pub const MAX_SCENE_RATE_HZ: f64 = 100.0;

/// How far the chassis box reaches beyond the axles, m (a drawing choice: the paper's body is a
/// rigid body with no stated outline).
const BOX_OVERHANG_M: f64 = 0.4;
/// Half height of the chassis box, m (drawing only).
const BOX_HALF_HEIGHT_M: f64 = 0.3;
/// Opacity of the analytic model's box (0-255): see-through, so the twin's box shows inside it.
const ANALYTIC_BOX_ALPHA: u8 = 90;
/// Radius of the edges of the analytic box's outline, m (drawing only).
const OUTLINE_RADIUS_M: f32 = 0.02;
/// Radius of the tire lines, m (drawing only).
const TIRE_RADIUS_M: f32 = 0.06;
/// Radius of the contact points, m (drawing only).
const CONTACT_RADIUS_M: f32 = 0.08;
/// Radius of the marker of a tire whose total force is below zero, m (drawing only).
const PULL_MARKER_RADIUS_M: f32 = 0.2;

/// A time series quantity of a trace: entity root, view title and how to read it.
pub struct Quantity {
    /// Entity root, e.g. `heave`.
    pub path: &'static str,
    /// View title with the symbol and unit.
    pub title: &'static str,
    /// Value of sample `i`.
    pub value: fn(&Trace, usize) -> f64,
}

/// The body quantities, in the order of the views.
pub const BODY_QUANTITIES: [Quantity; 4] = [
    Quantity {
        path: "heave",
        title: "heave z (m)",
        value: |t, i| t.q[i][0],
    },
    Quantity {
        path: "pitch",
        title: "pitch th1 (rad, nose up +)",
        value: |t, i| t.q[i][1],
    },
    Quantity {
        path: "roll",
        title: "roll th2 (rad, right side up +)",
        value: |t, i| t.q[i][2],
    },
    Quantity {
        path: "accel",
        title: "vertical acceleration of the centre of mass z'' (m/s²)",
        value: |t, i| t.qdd[i][0],
    },
];

/// Per-tire quantities: (entity leaf, view title, value of sample `i` for wheel index `w`).
pub type TireQuantity = (&'static str, &'static str, fn(&Trace, usize, usize) -> f64);

/// The tire quantities, in the order of the views.
pub const TIRE_QUANTITIES: [TireQuantity; 4] = [
    ("road", "road input z_r (m)", |t, i, w| t.road_m[i][w]),
    ("deflection", "deflection delta (m, + = less compressed)", |t, i, w| {
        t.deflection_m[i][w]
    }),
    ("force", "total tire force (N, < 0 = pulls the ground)", |t, i, w| {
        t.tire_force_n[i][w]
    }),
    // Lift-off intervals (issue 6) as a series: a linear tire whose force is below zero pulls the
    // ground; a unilateral tire that carries exactly nothing has left the road.
    (
        "lift_off",
        "lift-off: 1 while the tire does not push (total force <= 0)",
        |t, i, w| if t.tire_force_n[i][w] <= 0.0 { 1.0 } else { 0.0 },
    ),
];

/// Entity path of a body quantity of a model: `heave/twin`.
pub fn series_path(quantity: &str, label: &str) -> String {
    format!("{quantity}/{label}")
}

/// Entity path of the error of a model against the reference: `error/heave/twin`.
pub fn error_path(quantity: &str, label: &str) -> String {
    format!("error/{quantity}/{label}")
}

/// Entity path of a tire quantity: `tires/front_right/force/twin`.
pub fn tire_path(wheel: Wheel, leaf: &str, label: &str) -> String {
    format!("tires/{}/{leaf}/{label}", wheel.name())
}

fn rerun_err(e: impl std::fmt::Display) -> RecordError {
    RecordError::Rerun(e.to_string())
}

fn time_column(times_s: impl IntoIterator<Item = f64>) -> TimeColumn {
    TimeColumn::new_duration_secs(TIMELINE, times_s)
}

/// Line width of the reference (analytic) series, points: wider than the others and drawn first, so
/// where the models agree it shows as a blue border around them instead of vanishing beneath.
const REFERENCE_LINE_WIDTH: f32 = 4.0;
/// Line width of the other series, points.
const LINE_WIDTH: f32 = 1.5;

/// The legend entry of a series entity (static): name, colour and width.
fn log_series_style(rec: &RecordingStream, path: &str, name: &str, color: Color) -> Result<(), RecordError> {
    let width = if name.starts_with("analytic") {
        REFERENCE_LINE_WIDTH
    } else {
        LINE_WIDTH
    };
    rec.log_static(
        path,
        &SeriesLines::new()
            .with_names([name])
            .with_colors([color])
            .with_widths([width]),
    )
    .map_err(rerun_err)
}

fn send_scalars(rec: &RecordingStream, path: &str, times: TimeColumn, values: Vec<f64>) -> Result<(), RecordError> {
    let columns = Scalars::new(values).columns_of_unit_batches().map_err(rerun_err)?;
    rec.send_columns(path, [times], columns).map_err(rerun_err)
}

/// Logs everything of `content`.
pub fn log_content(
    rec: &RecordingStream,
    content: &RecordingContent,
    options: &RecordOptions,
) -> Result<(), RecordError> {
    rec.log_static("report", &TextDocument::from_markdown(content.report_markdown.clone()))
        .map_err(rerun_err)?;
    rec.log_static(
        "machine",
        &TextDocument::from_markdown(machine_markdown(content.machine)),
    )
    .map_err(rerun_err)?;
    let decimation = content.heightfield.map(terrain_stride);
    rec.log_static(
        "legend",
        &TextDocument::from_markdown(legend_markdown(content, decimation)),
    )
    .map_err(rerun_err)?;

    let kept: Vec<Vec<usize>> = content
        .runs
        .iter()
        .map(|run| decimate(&run.trace.t_s, options.rate_hz))
        .collect();
    for (run, kept) in content.runs.iter().zip(&kept) {
        log_run_series(rec, run, kept)?;
    }
    for (i, other) in content.runs.iter().enumerate() {
        if let Some(r) = reference_of(&content.runs, i) {
            log_errors(rec, &content.runs[r], other, &kept[r])?;
        }
    }
    if !content.runs.is_empty() || content.heightfield.is_some() {
        let scene_rate_hz = options.rate_hz.min(MAX_SCENE_RATE_HZ);
        let kept: Vec<Vec<usize>> = content
            .runs
            .iter()
            .map(|run| decimate(&run.trace.t_s, scene_rate_hz))
            .collect();
        log_scene(rec, content, &kept)?;
    }
    for bars in &content.bars {
        log_bars(rec, bars)?;
    }
    for sweep in &content.sweeps {
        log_sweep(rec, sweep)?;
    }
    Ok(())
}

fn log_run_series(rec: &RecordingStream, run: &ModelRun, kept: &[usize]) -> Result<(), RecordError> {
    let trace = run.trace;
    let color = style::model_color(run.label);
    let times: Vec<f64> = kept.iter().map(|&i| trace.t_s[i]).collect();
    for q in &BODY_QUANTITIES {
        let path = series_path(q.path, run.label);
        log_series_style(rec, &path, run.label, color)?;
        let values = kept.iter().map(|&i| (q.value)(trace, i)).collect();
        send_scalars(rec, &path, time_column(times.iter().copied()), values)?;
    }
    for w in Wheel::ALL {
        for (leaf, _, value) in TIRE_QUANTITIES {
            let path = tire_path(w, leaf, run.label);
            log_series_style(rec, &path, run.label, color)?;
            let values = kept.iter().map(|&i| value(trace, i, w.index())).collect();
            send_scalars(rec, &path, time_column(times.iter().copied()), values)?;
        }
    }
    Ok(())
}

/// The run that run `i`'s error is measured against: for `<model>_<case>` the run
/// `analytic_<case>`, otherwise the first run; `None` for the first run and for analytic runs.
pub fn reference_of(runs: &[ModelRun], i: usize) -> Option<usize> {
    let label = runs[i].label;
    if i == 0 || label.starts_with("analytic") {
        return None;
    }
    let paired = label
        .split_once('_')
        .and_then(|(_, case)| runs.iter().position(|r| r.label == format!("analytic_{case}")));
    Some(paired.unwrap_or(0))
}

/// `other - reference` at the reference's kept times within `other`'s time range; the other trace
/// is interpolated linearly (exact when both share their sample times).
pub fn error_series(reference: &Trace, other: &Trace, kept: &[usize], quantity: &Quantity) -> (Vec<f64>, Vec<f64>) {
    let other_values: Vec<f64> = (0..other.len()).map(|i| (quantity.value)(other, i)).collect();
    let mut times = Vec::with_capacity(kept.len());
    let mut errors = Vec::with_capacity(kept.len());
    for &i in kept {
        let t = reference.t_s[i];
        if let Some(v) = interpolate(&other.t_s, &other_values, t) {
            times.push(t);
            errors.push(v - (quantity.value)(reference, i));
        }
    }
    (times, errors)
}

fn log_errors(
    rec: &RecordingStream,
    reference: &ModelRun,
    other: &ModelRun,
    kept: &[usize],
) -> Result<(), RecordError> {
    let color = style::model_color(other.label);
    let name = format!("{} - {}", other.label, reference.label);
    for q in &BODY_QUANTITIES {
        let path = error_path(q.path, other.label);
        log_series_style(rec, &path, &name, color)?;
        let (times, errors) = error_series(reference.trace, other.trace, kept, q);
        send_scalars(rec, &path, time_column(times), errors)?;
    }
    Ok(())
}

/// Poses of a run per kept sample: the twin's own (its scene), or the analytic pose from q with the
/// centre of mass at x = v t ([`BodyPose::from_q`]).
fn run_poses(run: &ModelRun, machine: &Machine, kept: &[usize]) -> Vec<BodyPose> {
    match run.scene {
        Some(scene) if scene.chassis.len() == run.trace.len() => kept.iter().map(|&i| scene.chassis[i]).collect(),
        _ => kept
            .iter()
            .map(|&i| BodyPose::from_q(machine.speed_m_s * run.trace.t_s[i], run.trace.q[i]))
            .collect(),
    }
}

/// Corner and road point of each tire per kept sample: the twin's scene, or for a run without one the
/// corners of its pose above the road height of its trace.
fn run_tires(run: &ModelRun, machine: &Machine, kept: &[usize], poses: &[BodyPose]) -> Vec<[[[f64; 3]; 2]; 4]> {
    match run.scene {
        Some(scene) if scene.corners_m.len() == run.trace.len() && scene.tire_points_m.len() == run.trace.len() => kept
            .iter()
            .map(|&i| [0, 1, 2, 3].map(|w| [scene.corners_m[i][w], scene.tire_points_m[i][w]]))
            .collect(),
        _ => kept
            .iter()
            .zip(poses)
            .map(|(&i, pose)| {
                let corners = pose.corners_m(machine);
                [0, 1, 2, 3].map(|w| {
                    let c = corners[w];
                    [c, [c[0], c[1], run.trace.road_m[i][w]]]
                })
            })
            .collect(),
    }
}

fn f32x3(p: [f64; 3]) -> [f32; 3] {
    p.map(|x| x as f32)
}

fn log_scene(rec: &RecordingStream, content: &RecordingContent, kept: &[Vec<usize>]) -> Result<(), RecordError> {
    rec.log_static("world", &ViewCoordinates::RIGHT_HAND_Z_UP())
        .map_err(rerun_err)?;
    if let Some(grid) = content.heightfield {
        rec.log_static("world/terrain", &terrain_mesh(grid))
            .map_err(rerun_err)?;
    }
    let machine = content.machine;
    let any_scene = content.runs.iter().any(|r| r.scene.is_some());
    for (n, (run, kept)) in content.runs.iter().zip(kept).enumerate() {
        let trace = run.trace;
        let times: Vec<f64> = kept.iter().map(|&i| trace.t_s[i]).collect();
        let poses = run_poses(run, machine, kept);
        let chassis = format!("world/{}/chassis", run.label);
        let (center_x, half) = box_geometry(machine);
        // Poses drawn from q (the analytic model) are see-through; the twins' own poses are solid.
        let color = if run.scene.is_none() {
            style::model_color_alpha(run.label, ANALYTIC_BOX_ALPHA)
        } else {
            style::model_color(run.label)
        };
        rec.log_static(
            chassis.as_str(),
            &Boxes3D::from_centers_and_half_sizes([[center_x as f32, 0.0, 0.0]], [half.map(|h| h as f32)])
                .with_colors([color])
                .with_fill_mode(FillMode::Solid)
                .with_labels([run.label]),
        )
        .map_err(rerun_err)?;
        if run.scene.is_none() {
            // An outline on the see-through box, so that it shows where it coincides with a twin's.
            rec.log_static(
                format!("{chassis}/outline"),
                &Boxes3D::from_centers_and_half_sizes([[center_x as f32, 0.0, 0.0]], [half.map(|h| h as f32)])
                    .with_colors([style::model_color(run.label)])
                    .with_fill_mode(FillMode::MajorWireframe)
                    .with_radii([OUTLINE_RADIUS_M]),
            )
            .map_err(rerun_err)?;
        }
        let transforms = Transform3D::update_fields()
            .with_many_translation(poses.iter().map(|p| f32x3(p.translation_m)))
            .with_many_quaternion(
                poses
                    .iter()
                    .map(|p| rerun::Quaternion::from_xyzw(p.quaternion_xyzw.map(|x| x as f32))),
            )
            .columns_of_unit_batches()
            .map_err(rerun_err)?;
        rec.send_columns(chassis.as_str(), [time_column(times.iter().copied())], transforms)
            .map_err(rerun_err)?;

        // Tires and contacts: for the twins (runs with a scene); for the reference only when no run
        // has a scene, so that two sets of nearly identical lines do not hide each other.
        if run.scene.is_none() && (any_scene || n > 0) {
            continue;
        }
        let tires = run_tires(run, machine, kept, &poses);
        let ratios: Vec<[f64; 4]> = kept
            .iter()
            .map(|&i| [0, 1, 2, 3].map(|w| trace.tire_force_n[i][w] / trace.static_load_n[w]))
            .collect();
        // Radii are static (one value, applied to every line and point at every time).
        rec.log_static(
            format!("world/{}/tires", run.label),
            &LineStrips3D::update_fields().with_radii([TIRE_RADIUS_M]),
        )
        .map_err(rerun_err)?;
        rec.log_static(
            format!("world/{}/contacts", run.label),
            &Points3D::update_fields().with_radii([CONTACT_RADIUS_M]),
        )
        .map_err(rerun_err)?;
        let strips = tires
            .iter()
            .flat_map(|t| t.iter().map(|[c, p]| LineStrip3D::from_iter([f32x3(*c), f32x3(*p)])));
        let colors: Vec<Color> = ratios.iter().flat_map(|r| r.map(style::tire_color)).collect();
        let columns = LineStrips3D::update_fields()
            .with_strips(strips)
            .with_colors(colors.iter().copied())
            .columns(std::iter::repeat_n(4usize, kept.len()))
            .map_err(rerun_err)?;
        rec.send_columns(
            format!("world/{}/tires", run.label),
            [time_column(times.iter().copied())],
            columns,
        )
        .map_err(rerun_err)?;
        let columns = Points3D::update_fields()
            .with_positions(tires.iter().flat_map(|t| t.iter().map(|[_, p]| f32x3(*p))))
            .with_colors(colors.iter().copied())
            .columns(std::iter::repeat_n(4usize, kept.len()))
            .map_err(rerun_err)?;
        rec.send_columns(
            format!("world/{}/contacts", run.label),
            [time_column(times.iter().copied())],
            columns,
        )
        .map_err(rerun_err)?;
        // A marker on every tire whose total force is below zero; rows without one clear it.
        if ratios.iter().any(|r| r.iter().any(|&x| x < 0.0)) {
            let mut lengths = Vec::with_capacity(kept.len());
            let mut positions = Vec::new();
            for (t, r) in tires.iter().zip(&ratios) {
                let pulling: Vec<[f32; 3]> = (0..4).filter(|&w| r[w] < 0.0).map(|w| f32x3(t[w][1])).collect();
                lengths.push(pulling.len());
                positions.extend(pulling);
            }
            let count = positions.len();
            let columns = Points3D::update_fields()
                .with_positions(positions)
                .with_colors(std::iter::repeat_n(style::tire_color(-1.0), count))
                .with_radii(std::iter::repeat_n(PULL_MARKER_RADIUS_M, count))
                .with_labels(std::iter::repeat_n("F < 0: pulls the ground", count))
                .columns(lengths)
                .map_err(rerun_err)?;
            rec.send_columns(
                format!("world/{}/pulls_ground", run.label),
                [time_column(times.iter().copied())],
                columns,
            )
            .map_err(rerun_err)?;
        }
    }
    Ok(())
}

/// Centre offset along x and half sizes of the chassis box, m: from behind the rear axle to ahead of
/// the front axle, as wide as the track, centred on the centre of mass laterally and vertically.
fn box_geometry(machine: &Machine) -> (f64, [f64; 3]) {
    let center_x = 0.5 * (machine.l1_m - machine.l2_m);
    let half = [
        0.5 * machine.wheelbase_m() + BOX_OVERHANG_M,
        machine.half_track_m,
        BOX_HALF_HEIGHT_M,
    ];
    (center_x, half)
}

/// Most rows of terrain drawn across the road: lateral rows are kept whole up to this many (the
/// twin's field has a few rows 1 m apart, and dropping one would move a one-track bump's edge).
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

/// Entity path of one model's bars: `bars/pulsations/twin`.
pub fn bars_path(name: &str, label: &str) -> String {
    format!("bars/{name}/{label}")
}

fn log_bars(rec: &RecordingStream, bars: &crate::Bars) -> Result<(), RecordError> {
    let n = bars.series.len().max(1) as f64;
    // Grouped bars: category k at x = k, the models side by side within 0.8 of a unit.
    let width = 0.8 / n;
    for (s, (label, values)) in bars.series.iter().enumerate() {
        let offset = -0.4 + width * (s as f64 + 0.5);
        let abscissa: Vec<f64> = (0..values.len()).map(|k| k as f64 + offset).collect();
        rec.log_static(
            bars_path(&bars.name, label),
            &BarChart::new(values.clone())
                .with_abscissa(abscissa)
                .with_widths(std::iter::repeat_n(width as f32, values.len()))
                .with_color(style::model_color(label)),
        )
        .map_err(rerun_err)?;
    }
    // No heading: the view's title names the table, and the rows must fit a short view.
    let mut md = format!(
        "| {} | {} |\n|---|{}\n",
        bars.name,
        bars.series
            .iter()
            .map(|(l, _)| l.as_str())
            .collect::<Vec<_>>()
            .join(" | "),
        "---|".repeat(bars.series.len())
    );
    for (k, category) in bars.categories.iter().enumerate() {
        let cells: Vec<String> = bars
            .series
            .iter()
            .map(|(_, v)| v.get(k).map_or("-".to_string(), |x| format!("{x:.4}")))
            .collect();
        md.push_str(&format!("| {category} (x = {k}) | {} |\n", cells.join(" | ")));
    }
    rec.log_static(format!("tables/{}", bars.name), &TextDocument::from_markdown(md))
        .map_err(rerun_err)
}

/// Largest power of ten used to put a sweep's parameter on an integer timeline.
const MAX_SWEEP_SCALE_EXPONENT: i32 = 6;
/// Relative closeness to an integer at which a scaled parameter value counts as an integer.
const SWEEP_INTEGER_TOLERANCE: f64 = 1e-9;

/// The timeline of a sweep: a sequence timeline named after the parameter whose ticks are the
/// parameter values times 10^e, e the smallest exponent (0..=6) that makes all of them integers
/// (the timeline is then named `<parameter>_x1e<e>`). Returns (timeline name, scale factor).
pub fn sweep_timeline(sweep: &Sweep) -> (String, f64) {
    let values: Vec<f64> = sweep
        .series
        .iter()
        .flat_map(|(_, pts)| pts.iter().map(|p| p.0))
        .collect();
    for e in 0..=MAX_SWEEP_SCALE_EXPONENT {
        let scale = 10f64.powi(e);
        let integral = values.iter().all(|&x| {
            let y = x * scale;
            (y - y.round()).abs() <= SWEEP_INTEGER_TOLERANCE * y.abs().max(1.0)
        });
        if integral {
            let name = if e == 0 {
                sweep.parameter.clone()
            } else {
                format!("{}_x1e{e}", sweep.parameter)
            };
            return (name, scale);
        }
    }
    let scale = 10f64.powi(MAX_SWEEP_SCALE_EXPONENT);
    (format!("{}_x1e{MAX_SWEEP_SCALE_EXPONENT}", sweep.parameter), scale)
}

/// Entity path of one model's sweep series: `sweeps/p_heave_vs_k/twin`.
pub fn sweep_path(name: &str, label: &str) -> String {
    format!("sweeps/{name}/{label}")
}

fn log_sweep(rec: &RecordingStream, sweep: &Sweep) -> Result<(), RecordError> {
    let (timeline, scale) = sweep_timeline(sweep);
    let timeline_name = rerun::TimelineName::try_new(&timeline)
        .map_err(|e| RecordError::Invalid(format!("sweep `{}`: timeline `{timeline}`: {e}", sweep.name)))?;
    let mut md = format!(
        "## {}: {} against {}\n\nTimeline `{timeline}` (parameter x {scale}).\n\n| model | {} | {} |\n|---|---|---|\n",
        sweep.name, sweep.quantity, sweep.parameter, sweep.parameter, sweep.quantity
    );
    for (label, points) in &sweep.series {
        let mut points = points.clone();
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        let path = sweep_path(&sweep.name, label);
        let color = style::model_color(label);
        rec.log_static(
            path.as_str(),
            &[
                &SeriesLines::new().with_names([label.as_str()]).with_colors([color]) as &dyn rerun::AsComponents,
                &SeriesPoints::new().with_colors([color]).with_marker_sizes([3.0]),
            ],
        )
        .map_err(rerun_err)?;
        let ticks = points.iter().map(|p| (p.0 * scale).round() as i64);
        let values = points.iter().map(|p| p.1).collect::<Vec<_>>();
        let columns = Scalars::new(values).columns_of_unit_batches().map_err(rerun_err)?;
        rec.send_columns(path.as_str(), [TimeColumn::new_sequence(timeline_name, ticks)], columns)
            .map_err(rerun_err)?;
        for (x, y) in &points {
            md.push_str(&format!("| {label} | {x} | {y:.6} |\n"));
        }
    }
    rec.log_static(format!("tables/{}", sweep.name), &TextDocument::from_markdown(md))
        .map_err(rerun_err)
}

/// The machine parameters as a markdown table (assumed values flagged).
pub fn machine_markdown(m: &Machine) -> String {
    let rows: [(&str, &str, f64, &str); 10] = [
        ("mass_kg", "m", m.mass_kg, "kg"),
        ("j1_pitch_kg_m2", "J1 (pitch)", m.j1_pitch_kg_m2, "kg m²"),
        ("j2_roll_kg_m2", "J2 (roll)", m.j2_roll_kg_m2, "kg m²"),
        ("k_n_m", "k (each tire)", m.k_n_m, "N/m"),
        ("c_n_s_m", "c (each tire)", m.c_n_s_m, "N s/m"),
        ("l1_m", "l1 (CoM to front axle)", m.l1_m, "m"),
        ("l2_m", "l2 (CoM to rear axle)", m.l2_m, "m"),
        ("half_track_m", "l (half track)", m.half_track_m, "m"),
        ("speed_km_h", "v", m.speed_m_s * 3.6, "km/h"),
        ("g_m_s2", "g", m.g_m_s2, "m/s²"),
    ];
    let mut md = format!("# Machine: {}\n\n", m.name);
    if let Some(src) = &m.source {
        md.push_str(&format!("From `{}`.\n\n", src.display()));
    }
    md.push_str("| key | symbol | value | unit | |\n|---|---|---|---|---|\n");
    for (key, symbol, value, unit) in rows {
        let note = m
            .assumed
            .iter()
            .find(|(k, _)| k == key)
            .map_or(String::new(), |(_, why)| format!("assumed: {why}"));
        md.push_str(&format!("| `{key}` | {symbol} | {value} | {unit} | {note} |\n"));
    }
    let loads = m.static_loads_n();
    md.push_str(&format!(
        "\nStatic load of each tire (N): front {:.1}, rear {:.1}.\n",
        loads[Wheel::FrontRight.index()],
        loads[Wheel::RearRight.index()]
    ));
    md
}

/// How to read the recording: entities, colours, conventions.
fn legend_markdown(content: &RecordingContent, stride: Option<(usize, usize)>) -> String {
    let labels: Vec<&str> = content.runs.iter().map(|r| r.label).collect();
    let mut md = format!("# How to read `{}`\n\n", content.scenario);
    if !labels.is_empty() {
        md.push_str(&format!(
            "Models: {}. Each model has one colour everywhere: analytic blue, twin orange, unilateral \
             green, printed eq. (7) red (cases of a multi-case scenario in shades of their model's colour). \
             Errors are measured against the analytic run of the same case (else the first run). The \
             analytic line is drawn wider: where the models agree it shows as a blue border around the \
             twin's line.\n\n",
            labels.iter().map(|l| format!("`{l}`")).collect::<Vec<_>>().join(", ")
        ));
        md.push_str(
            "- Time series on the timeline `sim_time` (s): `heave/<model>` z (m), `pitch/<model>` th1 (rad, nose up +), \
             `roll/<model>` th2 (rad, right side up +), `accel/<model>` z'' of the centre of mass (m/s²); \
             `error/<q>/<model>` = model - reference; `tires/<wheel>/{road,deflection,force}/<model>` per tire \
             (wheels front_right, front_left, rear_right, rear_left; force = total vertical force, N).\n",
        );
        md.push_str(&format!(
            "- 3-D scene `world/` (z up, x = direction of travel, y to the left): the chassis boxes move with each \
             model's pose, the reference's box is see-through; the centre of mass is drawn {RIDE_HEIGHT_M} m above \
             the road (the paper's model has no height). Tires are lines from the chassis corner to the road point, \
             coloured by total force over static load: yellow 0, green 1 (static), blue 2; magenta with a large \
             marker `pulls_ground` when the force is below zero (the tire would pull the ground).\n",
        ));
    }
    match (content.heightfield, stride) {
        (Some(grid), Some((sx, sy))) => md.push_str(&format!(
            "- Terrain `world/terrain`: the heightfield the (first) twin run used, {} x {} points (along x, across) \
             {:.4} m x {:.4} m apart; drawn {} so that the file stays small.\n",
            grid.nx,
            grid.ny,
            grid.dx_m,
            grid.dy_m,
            if (sx, sy) == (1, 1) {
                "whole".to_string()
            } else {
                format!("with one point in {sx} along x and one in {sy} across (and the last of each)")
            }
        )),
        _ => md.push_str("- No heightfield in this scenario.\n"),
    }
    if !content.bars.is_empty() {
        md.push_str("- Bars `bars/<name>/<model>`: categories at x = 0, 1, 2, ... (see the tables `tables/<name>`).\n");
    }
    if !content.sweeps.is_empty() {
        md.push_str(
            "- Sweeps `sweeps/<name>/<model>`: plotted on their own timeline named after the parameter, on which \
             the file opens; pick `sim_time` in the time panel for the time histories (their plots are empty \
             on the parameter timeline). Values in `tables/<name>`.\n",
        );
    }
    md
}
