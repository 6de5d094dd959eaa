//! Files on disk: a recording is written under a temporary name in the target folder and renamed
//! once finished (atomic within one folder), so an interrupted run never leaves a truncated file
//! under the final name; and the output folder is checked before any simulation runs.

use std::path::Path;
use std::time::Instant;

use ridecheck_machine::{AtomicFile, WriteError};

use crate::{RecordError, RecordOptions, RecordingContent, stream};

/// What writing a recording cost.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RecordStats {
    /// Bytes of the finished file.
    pub bytes: u64,
    /// Wall time spent writing, s.
    pub write_s: f64,
}

/// Writes `content` to `path` (under a temporary name, renamed when the file is finished).
///
/// The stream is created with `.enabled(true)`, so `RERUN=off` in the environment cannot turn it
/// into a no-op that leaves an empty file. The temporary file `.<pid>-<name>.partial` (e.g.
/// `.4242-bump.rrd.partial`, which `.gitignore` matches) lives in the same folder (so the rename is
/// atomic) and is removed if anything fails; it is renamed only after the stream was flushed and
/// dropped, which is when rerun writes the file's footer.
pub fn write_recording(
    path: &Path,
    content: &RecordingContent,
    options: &RecordOptions,
) -> Result<RecordStats, RecordError> {
    let start = Instant::now();
    content.check(options)?;
    // One scheme for every output (ridecheck_machine::atomic_file): the temporary file is removed
    // when `file` is dropped uncommitted (any error below), renamed once the stream is finished.
    let file = AtomicFile::new(path).map_err(|_| RecordError::Unwritable {
        path: path.to_path_buf(),
        reason: "not a file name".to_string(),
    })?;
    let tmp = file.temp_path();
    stream::write_stream(tmp, content, options)?;
    let bytes = match std::fs::metadata(tmp) {
        Ok(m) if m.len() > 0 => m.len(),
        Ok(_) => {
            return Err(RecordError::rerun(
                "file",
                format!("{}: the stream wrote an empty file", tmp.display()),
            ));
        }
        Err(e) => {
            return Err(RecordError::Unwritable {
                path: tmp.to_path_buf(),
                reason: e.to_string(),
            });
        }
    };
    file.commit().map_err(|e| RecordError::Unwritable {
        path: path.to_path_buf(),
        reason: match e {
            WriteError::Rename { reason, .. } => format!("cannot rename the finished temporary file: {reason}"),
            other => other.to_string(),
        },
    })?;
    Ok(RecordStats {
        bytes,
        write_s: start.elapsed().as_secs_f64(),
    })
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
    let probe = dir.join(format!(".ridecheck-write-probe-{}", std::process::id()));
    std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&probe)
        .and_then(|mut f| std::io::Write::write_all(&mut f, b"probe"))
        .map_err(|e| unwritable(format!("cannot create a file in it: {e}")))?;
    std::fs::remove_file(&probe).map_err(|e| unwritable(format!("cannot remove the probe file: {e}")))?;
    Ok(())
}
