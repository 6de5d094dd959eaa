//! One rerun stream per file: opened enabled (whatever `RERUN` says), the layout sent first, then
//! every part of the content in turn, flushed and dropped (which writes the footer).

use std::path::Path;

use rerun::RecordingStream;

use crate::style::Palette;
use crate::{RecordError, RecordOptions, RecordingContent};
use crate::{blueprint, charts, difference, documents, resample, scene, timeseries};

/// Longest a flush of the file writer may take before writing counts as failed, s.
const FLUSH_TIMEOUT_S: f64 = 60.0;

/// Writes the whole recording of `content` to the file `tmp`.
pub(crate) fn write_stream(tmp: &Path, content: &RecordingContent, options: &RecordOptions) -> Result<(), RecordError> {
    let app_id = rerun::external::re_log_types::ApplicationId::try_new(content.scenario.to_string()).map_err(|e| {
        RecordError::Invalid {
            scenario: content.scenario.to_string(),
            reason: format!("the scenario name is not an application id: {e}"),
        }
    })?;
    let rec = rerun::RecordingStreamBuilder::new(app_id)
        .enabled(true)
        .recording_name(content.scenario.to_string())
        .save(tmp)
        .map_err(|e| RecordError::Unwritable {
            path: tmp.to_path_buf(),
            reason: e.to_string(),
        })?;
    if !rec.is_enabled() {
        return Err(RecordError::rerun("stream", "the recording stream is disabled"));
    }
    blueprint::send_blueprint(&rec, content)?;
    log_content(&rec, content, options)?;
    rec.flush_with_timeout(std::time::Duration::from_secs_f64(FLUSH_TIMEOUT_S))
        .map_err(|e| RecordError::rerun("flush", format!("{}: {e}", tmp.display())))?;
    // Dropping the last handle joins the writer thread, which writes the footer.
    drop(rec);
    Ok(())
}

/// Logs everything of `content`: documents, time series, errors against the references, the 3-D
/// scene, bars and sweeps.
pub fn log_content(
    rec: &RecordingStream,
    content: &RecordingContent,
    options: &RecordOptions,
) -> Result<(), RecordError> {
    let palette = Palette::of(content);
    documents::log_documents(rec, content)?;
    let kept: Vec<Vec<usize>> = content
        .runs
        .iter()
        .map(|run| resample::decimate(&run.trace.t_s, options.rate_hz))
        .collect();
    for (run, kept) in content.runs.iter().zip(&kept) {
        timeseries::log_run_series(rec, run, kept, &palette)?;
    }
    for case in content.cases() {
        timeseries::log_static_load_lines(rec, &content.runs_of(case), case)?;
    }
    for other in &content.runs {
        if let Some(r) = other.reference {
            difference::log_errors(rec, &content.runs[r], other, &kept[r], &palette)?;
        }
    }
    if !content.runs.is_empty() || content.heightfield.is_some() {
        let scene_rate_hz = options.rate_hz.min(scene::MAX_SCENE_RATE_HZ);
        let kept: Vec<Vec<usize>> = content
            .runs
            .iter()
            .map(|run| resample::decimate(&run.trace.t_s, scene_rate_hz))
            .collect();
        scene::log_scene(rec, content, &kept, &palette)?;
    }
    for bars in &content.bars {
        charts::log_bars(rec, bars, &palette)?;
    }
    for sweep in &content.sweeps {
        charts::log_sweep(rec, sweep, &palette)?;
    }
    Ok(())
}
