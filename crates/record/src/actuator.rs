//! A control scenario's own series ([`crate::ControlContent`]), on the timeline
//! [`crate::timeseries::TIMELINE`], decimated for display ([`crate::minmax`]): per active run and corner
//! the actuator's force `actuator/<wheel>/force_n/<label>` and power
//! `actuator/<wheel>/power_w/<label>` (force times extension rate, > 0: it does work on the
//! machine), the force limit as two grey lines `actuator/<wheel>/force_n/{limit_push,limit_pull}`
//! (at +- the limit, when it is finite), and each closed loop's seat vertical acceleration
//! `seat/accel_z/<label>`, whose passive and active runs the law's tab overlays.

use rerun::{Color, RecordingStream};
use ridecheck_machine::Wheel;

use crate::style::{self, Palette};
use crate::timeseries::{
    LINE_WIDTH, REFERENCE_LINE_WIDTH, STATIC_LOAD_LINE_WIDTH, log_series_style, send_scalars, send_series, time_column,
};
use crate::{ControlContent, RecordError, RecordingContent};

/// Entity leaf of the actuator force.
pub const FORCE_LEAF: &str = "force_n";
/// Entity leaf of the actuator power.
pub const POWER_LEAF: &str = "power_w";
/// Labels of the force-limit lines, + and - the limit.
pub const LIMIT_LABELS: [&str; 2] = ["limit_push", "limit_pull"];
/// Legend name of the force-limit lines.
pub const LIMIT_NAME: &str = "force limit";
/// Entity root of the seat's vertical acceleration of each closed loop.
pub const SEAT_ACCEL_ROOT: &str = "seat/accel_z";
/// Title of the seat's vertical acceleration view.
pub const SEAT_ACCEL_TITLE: &str = "seat vertical acceleration a_z (m/s²)";

/// Entity path of an actuator quantity: `actuator/front_right/force_n/unilateral_lqr`.
pub fn actuator_path(wheel: Wheel, leaf: &str, label: &str) -> String {
    format!("actuator/{}/{leaf}/{label}", wheel.name())
}

/// Entity path of a run's seat vertical acceleration: `seat/accel_z/unilateral_lqr`.
pub fn seat_accel_path(label: &str) -> String {
    format!("{SEAT_ACCEL_ROOT}/{label}")
}

fn width(series: &crate::Series) -> f32 {
    if series.model.is_reference() {
        REFERENCE_LINE_WIDTH
    } else {
        LINE_WIDTH
    }
}

/// Logs the control series of `content` (none without [`RecordingContent::control`]): each run's
/// seat vertical acceleration, each active run's actuator force and power per corner, and the
/// force limit over the runs' time range.
pub fn log_control(
    rec: &RecordingStream,
    content: &RecordingContent,
    full_rate: bool,
    palette: &Palette,
) -> Result<(), RecordError> {
    let Some(control) = &content.control else {
        return Ok(());
    };
    for run in &content.runs {
        let trace = run.trace;
        if trace.seat_accel_m_s2.len() != trace.len() {
            continue;
        }
        let path = seat_accel_path(&run.series.label());
        let name = ControlContent::legend_name(&run.series);
        log_series_style(rec, &path, &name, palette.color(&run.series), width(&run.series))?;
        send_series(rec, &path, &trace.t_s, |i| trace.seat_accel_m_s2[i][2], full_rate)?;
    }
    for a in &control.actuators {
        let label = a.series.label();
        let name = ControlContent::legend_name(&a.series);
        let color = palette.color(&a.series);
        for w in Wheel::ALL {
            let k = w.index();
            let force = |i: usize| a.actuator.force_n[i][k];
            let power = |i: usize| a.actuator.force_n[i][k] * a.actuator.extension_rate_m_s[i][k];
            let path = actuator_path(w, FORCE_LEAF, &label);
            log_series_style(rec, &path, &name, color, width(&a.series))?;
            send_series(rec, &path, a.t_s, force, full_rate)?;
            let path = actuator_path(w, POWER_LEAF, &label);
            log_series_style(rec, &path, &name, color, width(&a.series))?;
            send_series(rec, &path, a.t_s, power, full_rate)?;
        }
    }
    if let Some((t0, t1)) = limit_range(control) {
        let [r, g, b] = style::REFERENCE_LINE_RGB;
        for w in Wheel::ALL {
            for (label, sign) in LIMIT_LABELS.iter().zip([1.0, -1.0]) {
                let path = actuator_path(w, FORCE_LEAF, label);
                let f = sign * control.force_limit_n;
                log_series_style(rec, &path, LIMIT_NAME, Color::from_rgb(r, g, b), STATIC_LOAD_LINE_WIDTH)?;
                send_scalars(rec, &path, time_column([t0, t1]), vec![f, f])?;
            }
        }
    }
    Ok(())
}

/// The time range the force-limit lines span (the actuators' first to last sample), when the limit
/// is finite and some actuator has samples.
pub fn limit_range(control: &ControlContent) -> Option<(f64, f64)> {
    if !control.force_limit_n.is_finite() {
        return None;
    }
    let t0 = control
        .actuators
        .iter()
        .filter_map(|a| a.t_s.first())
        .fold(f64::INFINITY, |m, &t| m.min(t));
    let t1 = control
        .actuators
        .iter()
        .filter_map(|a| a.t_s.last())
        .fold(f64::NEG_INFINITY, |m, &t| m.max(t));
    (t0 < t1).then_some((t0, t1))
}
