//! Charts beside the time series: bars of one quantity per model (`bars/<name>/<label>`, the
//! eigen scenario's pulsations) and sweep curves (`sweeps/<name>/<label>`, Fig. 3 and 4) on a
//! timeline of their parameter, each with its table (`tables/<name>`).

use rerun::{BarChart, RecordingStream, Scalars, SeriesLines, SeriesPoints, TextDocument, TimeColumn};

use crate::style::Palette;
use crate::{Bars, RecordError, Sweep};

fn rerun_err(e: impl std::fmt::Display) -> RecordError {
    RecordError::rerun("charts", e)
}

/// Entity path of one model's bars: `bars/pulsations/twin`.
pub fn bars_path(name: &str, label: &str) -> String {
    format!("bars/{name}/{label}")
}

/// Logs `bars` as grouped bars, one colour per series, and their table.
pub fn log_bars(rec: &RecordingStream, bars: &Bars, palette: &Palette) -> Result<(), RecordError> {
    let n = bars.series.len().max(1) as f64;
    // Grouped bars: category k at x = k, the models side by side within 0.8 of a unit.
    let width = 0.8 / n;
    for (s, (series, values)) in bars.series.iter().enumerate() {
        let offset = -0.4 + width * (s as f64 + 0.5);
        let abscissa: Vec<f64> = (0..values.len()).map(|k| k as f64 + offset).collect();
        rec.log_static(
            bars_path(&bars.name, &series.label()),
            &BarChart::new(values.clone())
                .with_abscissa(abscissa)
                .with_widths(std::iter::repeat_n(width as f32, values.len()))
                .with_color(palette.color(series)),
        )
        .map_err(rerun_err)?;
    }
    // No heading: the view's title names the table, and the rows must fit a short view.
    let mut md = format!(
        "| {} | {} |\n|---|{}\n",
        bars.name,
        bars.series
            .iter()
            .map(|(s, _)| s.label())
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
                sweep.parameter.key().to_string()
            } else {
                format!("{}_x1e{e}", sweep.parameter.key())
            };
            return (name, scale);
        }
    }
    let scale = 10f64.powi(MAX_SWEEP_SCALE_EXPONENT);
    (
        format!("{}_x1e{MAX_SWEEP_SCALE_EXPONENT}", sweep.parameter.key()),
        scale,
    )
}

/// Entity path of one model's sweep series: `sweeps/p_heave_rad_s_vs_k_n_m/twin`.
pub fn sweep_path(name: &str, label: &str) -> String {
    format!("sweeps/{name}/{label}")
}

/// Logs the curves of `sweep` of `scenario`, one series per model on the parameter's timeline,
/// and its table.
pub fn log_sweep(rec: &RecordingStream, scenario: &str, sweep: &Sweep, palette: &Palette) -> Result<(), RecordError> {
    let name = sweep.name();
    let (timeline, scale) = sweep_timeline(sweep);
    let timeline_name = rerun::TimelineName::try_new(&timeline).map_err(|e| RecordError::Invalid {
        scenario: scenario.to_string(),
        reason: format!("sweep `{name}`: timeline `{timeline}`: {e}"),
    })?;
    let mut md = format!(
        "## {}: {} against {}\n\nTimeline `{timeline}` (parameter x {scale}).\n\n| model | {} | {} |\n|---|---|---|\n",
        name, sweep.quantity, sweep.parameter, sweep.parameter, sweep.quantity
    );
    for (series, points) in &sweep.series {
        let label = series.label();
        let mut points = points.clone();
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        let path = sweep_path(&name, &label);
        let color = palette.color(series);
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
    rec.log_static(format!("tables/{name}"), &TextDocument::from_markdown(md))
        .map_err(rerun_err)
}
