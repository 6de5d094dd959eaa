//! `error/<q>/<label>`: a run minus the run it is measured against (its [`ModelRun::reference`]),
//! at the reference's sample times, then decimated for display as every series is ([`crate::minmax`]).

use rerun::RecordingStream;
use ridecheck_machine::Trace;

use crate::resample::interpolate;
use crate::style::Palette;
use crate::timeseries::{BODY_QUANTITIES, BodyQuantity, LINE_WIDTH, log_series_style, send_series};
use crate::{ModelRun, RecordError};

/// Entity path of the error of a run against its reference: `error/heave/twin`.
pub fn error_path(quantity: &str, label: &str) -> String {
    format!("error/{quantity}/{label}")
}

/// `other - reference` at each sample time of the reference within `other`'s time range; the other
/// trace is interpolated linearly (exact when both share their sample times).
pub fn error_series(reference: &Trace, other: &Trace, quantity: &BodyQuantity) -> (Vec<f64>, Vec<f64>) {
    let other_values: Vec<f64> = (0..other.len()).map(|i| (quantity.value)(other, i)).collect();
    let mut times = Vec::with_capacity(reference.len());
    let mut errors = Vec::with_capacity(reference.len());
    for i in 0..reference.len() {
        let t = reference.t_s[i];
        if let Some(v) = interpolate(&other.t_s, &other_values, t) {
            times.push(t);
            errors.push(v - (quantity.value)(reference, i));
        }
    }
    (times, errors)
}

/// Logs the error series of `other` against `reference` ([`error_series`]), decimated for display
/// unless `full_rate` ([`send_series`]).
pub fn log_errors(
    rec: &RecordingStream,
    reference: &ModelRun,
    other: &ModelRun,
    full_rate: bool,
    palette: &Palette,
) -> Result<(), RecordError> {
    let color = palette.color(&other.series);
    let label = other.series.label();
    // The legend names the models: a view shows the runs of one case.
    let name = format!("{} - {}", other.series.model.name(), reference.series.model.name());
    for q in &BODY_QUANTITIES {
        let path = error_path(q.path, &label);
        log_series_style(rec, &path, &name, color, LINE_WIDTH)?;
        let (times, errors) = error_series(reference.trace, other.trace, q);
        send_series(rec, &path, &times, |i| errors[i], full_rate)?;
    }
    Ok(())
}
