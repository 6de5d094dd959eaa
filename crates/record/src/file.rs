//! Files on disk: a recording is encoded in memory, then written through ridecheck's one atomic
//! writer ([`ridecheck_files::atomic_file`]: a unique temporary name in the target folder, synced,
//! renamed; removed on any error), so an interrupted run never leaves a truncated file under the
//! final name and a full disk is reported as such, naming the file; and the output folder is
//! checked before any simulation runs.

use std::path::Path;
use std::time::Instant;

use ridecheck_files::{AtomicFile, WriteError, write_atomic};

use crate::{RecordError, RecordOptions, RecordingContent, stream};

/// What writing a recording cost.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RecordStats {
    /// Bytes of the finished file.
    pub bytes: u64,
    /// Wall time spent encoding and writing, s.
    pub write_s: f64,
}

/// Writes `content` to `path`: encoded whole in memory, then written under a temporary name and
/// renamed when the file is finished and synced.
///
/// The stream is created with `.enabled(true)`, so `RERUN=off` in the environment cannot turn it
/// into a no-op that leaves an empty file. The temporary file (`.<pid>-<n>-<random>-<name>.partial`,
/// e.g. `.4242-0-9f3c2a1b-bump.rrd.partial`, which `.gitignore` matches) lives in the same folder
/// (so the rename is atomic) and is removed if anything fails.
pub fn write_recording(
    path: &Path,
    content: &RecordingContent,
    options: &RecordOptions,
) -> Result<RecordStats, RecordError> {
    let start = Instant::now();
    content.check(options)?;
    let encoded = stream::encode_stream(content, options)?;
    if encoded.is_empty() {
        return Err(RecordError::rerun(
            "file",
            format!("{}: the stream encoded nothing", path.display()),
        ));
    }
    let bytes = write_atomic(path, &encoded).map_err(unwritable)?;
    Ok(RecordStats {
        bytes,
        write_s: start.elapsed().as_secs_f64(),
    })
}

/// A write error as the recorder reports it: the final file and the reason (e.g. `no space left on
/// device`).
fn unwritable(e: WriteError) -> RecordError {
    RecordError::Unwritable {
        path: e.path().to_path_buf(),
        reason: reason(&e),
    }
}

/// The reason of a write error, without the path.
fn reason(e: &WriteError) -> String {
    match e {
        WriteError::NoSpace { reason, .. } => reason.to_string(),
        WriteError::Write { reason, .. } => reason.clone(),
        WriteError::Rename { reason, .. } => format!("cannot rename the finished temporary file: {reason}"),
        WriteError::NotAFile { .. } => "not a file name".to_string(),
    }
}

/// Checks that `dir` exists (or can be created) and accepts a new file, before any simulation runs.
///
/// Creates the folder if needed, then creates and removes a probe file in it.
pub fn check_output_dir(dir: &Path) -> Result<(), RecordError> {
    let unwritable = |reason: String| RecordError::Unwritable {
        path: dir.to_path_buf(),
        reason,
    };
    if dir.exists() && !dir.is_dir() {
        return Err(unwritable("exists and is not a folder".to_string()));
    }
    std::fs::create_dir_all(dir).map_err(|e| unwritable(format!("cannot create the folder: {e}")))?;
    // The probe is a temporary file of the atomic writer: removed at once, and by the next run's
    // clean-up if this process is killed in between.
    AtomicFile::create(&dir.join("write-probe"))
        .map(drop)
        .map_err(|e| unwritable(format!("cannot create a file in it: {}", reason(&e))))?;
    Ok(())
}
