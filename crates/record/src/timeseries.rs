//! The time series of each run on the timeline `sim_time`: body quantities (`heave/<label>`, ...)
//! and per-tire quantities (`tires/<wheel>/<leaf>/<label>`), sent as whole columns, with their
//! legend entry (name, colour, width).

use rerun::{Color, RecordingStream, Scalars, SeriesLines, TimeColumn};
use ridecheck_machine::{Focus, Trace, Wheel};

use crate::style::Palette;
use crate::{ModelRun, RecordError};

/// The one timeline of time-domain data: simulated time, s.
pub const TIMELINE: &str = "sim_time";

/// A body quantity of a trace: entity root, view title and how to read it.
pub struct BodyQuantity {
    /// Entity root, e.g. `heave`.
    pub path: &'static str,
    /// View title with the symbol and unit.
    pub title: &'static str,
    /// Value of sample `i`.
    pub value: fn(&Trace, usize) -> f64,
}

/// The body quantities, in the order of the views: the coordinates in the order of [`ridecheck_machine::Coord`], then
/// the acceleration.
pub const BODY_QUANTITIES: [BodyQuantity; 4] = [
    BodyQuantity {
        path: "heave",
        title: "heave z (m)",
        value: |t, i| t.q[i][0],
    },
    BodyQuantity {
        path: "pitch",
        title: "pitch th1 (rad, nose up +)",
        value: |t, i| t.q[i][1],
    },
    BodyQuantity {
        path: "roll",
        title: "roll th2 (rad, right side up +)",
        value: |t, i| t.q[i][2],
    },
    BodyQuantity {
        path: "accel",
        title: "vertical acceleration of the centre of mass z'' (m/s²)",
        value: |t, i| t.qdd[i][0],
    },
];

impl BodyQuantity {
    /// The body quantity a recording focused on `focus` opens on.
    pub fn of(focus: Focus) -> &'static BodyQuantity {
        match focus {
            Focus::Coord(c) => &BODY_QUANTITIES[c.index()],
            Focus::Accel => &BODY_QUANTITIES[3],
        }
    }
}

/// A per-tire quantity of a trace: entity leaf, view title and the value of sample `i` for the
/// wheel index `w`.
pub struct TireQuantity {
    /// Entity leaf, e.g. `force`.
    pub leaf: &'static str,
    /// View title with the symbol and unit.
    pub title: &'static str,
    /// Value of sample `i` of wheel index `w`.
    pub value: fn(&Trace, usize, usize) -> f64,
}

/// The tire quantities, in the order of the views.
pub const TIRE_QUANTITIES: [TireQuantity; 4] = [
    TireQuantity {
        leaf: "road",
        title: "road input z_r (m)",
        value: |t, i, w| t.road_m[i][w],
    },
    TireQuantity {
        leaf: "deflection",
        title: "deflection delta (m, + = less compressed)",
        value: |t, i, w| t.deflection_m[i][w],
    },
    TireQuantity {
        leaf: "force",
        title: "total tire force (N, < 0 = pulls the ground)",
        value: |t, i, w| t.tire_force_n[i][w],
    },
    // Lift-off intervals as a series: a linear tire whose force is below zero pulls the ground; a
    // unilateral tire that carries exactly nothing has left the road.
    TireQuantity {
        leaf: "lift_off",
        title: "lift-off: 1 while the tire does not push (total force <= 0)",
        value: |t, i, w| if t.tire_force_n[i][w] <= 0.0 { 1.0 } else { 0.0 },
    },
];

/// Entity path of a body quantity of a run: `heave/twin`.
pub fn series_path(quantity: &str, label: &str) -> String {
    format!("{quantity}/{label}")
}

/// Entity path of a tire quantity: `tires/front_right/force/twin`.
pub fn tire_path(wheel: Wheel, leaf: &str, label: &str) -> String {
    format!("tires/{}/{leaf}/{label}", wheel.name())
}

/// Line width of the reference (analytic) series, points: wider than the others and drawn first, so
/// where the models agree it shows as a blue border around them instead of vanishing beneath.
pub const REFERENCE_LINE_WIDTH: f32 = 4.0;
/// Line width of the other series, points.
pub const LINE_WIDTH: f32 = 1.5;

fn rerun_err(e: impl std::fmt::Display) -> RecordError {
    RecordError::rerun("series", e)
}

/// A column of `sim_time` stamps, s.
pub fn time_column(times_s: impl IntoIterator<Item = f64>) -> TimeColumn {
    TimeColumn::new_duration_secs(TIMELINE, times_s)
}

/// The legend entry of a series entity (static): name, colour and line width.
pub fn log_series_style(
    rec: &RecordingStream,
    path: &str,
    name: &str,
    color: Color,
    width: f32,
) -> Result<(), RecordError> {
    rec.log_static(
        path,
        &SeriesLines::new()
            .with_names([name])
            .with_colors([color])
            .with_widths([width]),
    )
    .map_err(rerun_err)
}

/// Sends `values` at `times` as one column of scalars.
pub fn send_scalars(rec: &RecordingStream, path: &str, times: TimeColumn, values: Vec<f64>) -> Result<(), RecordError> {
    let columns = Scalars::new(values).columns_of_unit_batches().map_err(rerun_err)?;
    rec.send_columns(path, [times], columns).map_err(rerun_err)
}

/// Logs the body and tire series of `run` at its `kept` samples.
pub fn log_run_series(
    rec: &RecordingStream,
    run: &ModelRun,
    kept: &[usize],
    palette: &Palette,
) -> Result<(), RecordError> {
    let trace = run.trace;
    let label = run.series.label();
    let color = palette.color(&run.series);
    let width = if run.series.model.is_reference() {
        REFERENCE_LINE_WIDTH
    } else {
        LINE_WIDTH
    };
    let times: Vec<f64> = kept.iter().map(|&i| trace.t_s[i]).collect();
    for q in &BODY_QUANTITIES {
        let path = series_path(q.path, &label);
        log_series_style(rec, &path, &label, color, width)?;
        let values = kept.iter().map(|&i| (q.value)(trace, i)).collect();
        send_scalars(rec, &path, time_column(times.iter().copied()), values)?;
    }
    for w in Wheel::ALL {
        for q in &TIRE_QUANTITIES {
            let path = tire_path(w, q.leaf, &label);
            log_series_style(rec, &path, &label, color, width)?;
            let values = kept.iter().map(|&i| (q.value)(trace, i, w.index())).collect();
            send_scalars(rec, &path, time_column(times.iter().copied()), values)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_focus_opens_on_its_own_body_quantity() {
        // The entity roots are the focus names of the scenario files, one apiece.
        let paths: Vec<&str> = Focus::ALL.iter().map(|&f| BodyQuantity::of(f).path).collect();
        assert_eq!(paths, ["heave", "pitch", "roll", "accel"]);
        assert_eq!(paths, Focus::ALL.map(Focus::name));
    }
}
