//! The one reader of input files (machine, scenario and thresholds TOML files, CSV road profiles):
//! only a regular file is read, and only up to a stated size.
//!
//! # Why a regular file
//! Inputs are read whole before any run. A FIFO blocks `open(2)` for reading until some process
//! opens it for writing (possibly never), and a character device such as `/dev/zero` or
//! `/dev/urandom` never ends: read whole, it fills the memory. So the kind of the file is asked
//! first (`stat(2)`, which never blocks) and anything but a regular file is refused before it is
//! opened; once open, the kind is asked again of the open file (`fstat(2)`), so a file replaced in
//! between is refused too.
//!
//! # Why a cap
//! A regular file can still be far larger than any input (a recording or a disk image given by
//! mistake). Its size is compared with the cap before reading, and the read itself goes through
//! `take(cap + 1)`, so a file that grows while it is read is refused rather than read on.

use std::io::Read;
use std::path::{Path, PathBuf};

/// An input file that is not read: it names the file and says why (the machine crate turns it into
/// its `LoadError::Io`, with the same message).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}: cannot read the file: {reason}", .file.display())]
pub struct ReadError {
    /// The file.
    pub file: PathBuf,
    /// The operating system's reason, or why the file is refused.
    pub reason: String,
}

/// Largest TOML input (machine, scenario, thresholds), bytes: 16 MB. The largest file of
/// `validation/` is under 7 kB; a sweep's `values` list of a million points stays below 16 MB.
pub const MAX_TOML_BYTES: u64 = 16_000_000;

/// Largest CSV road profile, bytes: 256 MB, over three million samples at full precision (three
/// numbers of up to 24 characters a line), while the twin's default heightfield holds 5e6 heights
/// over at least four rows (`ridecheck_twin::field::MAX_FIELD_SAMPLES`): a larger file could not be run
/// at the default limits, and reading it whole keeps it below the default memory budget of 2 GB.
pub const MAX_PROFILE_BYTES: u64 = 256_000_000;

/// What a path names, in words, when it is not a regular file.
fn kind_of(meta: &std::fs::Metadata) -> &'static str {
    if meta.is_dir() {
        "a folder"
    } else {
        crate::atomic_file::special_kind(meta)
    }
}

/// The refusal of `path` for `reason`.
fn refuse(path: &Path, reason: String) -> ReadError {
    ReadError {
        file: path.to_path_buf(),
        reason,
    }
}

/// Reads the regular file `path` (symbolic links followed) as UTF-8 text of at most `cap` bytes.
/// Anything else is refused without blocking or reading on (see the module documentation); the
/// error names the file and says why.
pub fn read_text(path: &Path, cap: u64) -> Result<String, ReadError> {
    let io = |e: std::io::Error| refuse(path, e.to_string());
    let not_regular = |meta: &std::fs::Metadata| {
        refuse(
            path,
            format!(
                "is {}, not a regular file: an input is read whole, and this one would block or never end",
                kind_of(meta)
            ),
        )
    };
    let too_large = |bytes: u64| {
        refuse(
            path,
            format!(
                "is {} bytes, more than the limit of {} bytes for this kind of input (is it the right file?)",
                bytes, cap
            ),
        )
    };
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        return Err(not_regular(&meta));
    }
    if meta.len() > cap {
        return Err(too_large(meta.len()));
    }
    let file = std::fs::File::open(path).map_err(io)?;
    let meta = file.metadata().map_err(io)?;
    if !meta.is_file() {
        return Err(not_regular(&meta));
    }
    let mut bytes = Vec::with_capacity(meta.len().min(cap) as usize);
    file.take(cap.saturating_add(1)).read_to_end(&mut bytes).map_err(io)?;
    if bytes.len() as u64 > cap {
        return Err(too_large(bytes.len() as u64));
    }
    String::from_utf8(bytes).map_err(|e| refuse(path, format!("not UTF-8 text: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regular_files_are_read_and_others_refused_without_blocking() {
        let dir = std::env::temp_dir().join(format!("ridecheck-input-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("m.toml");
        std::fs::write(&file, "a = 1\n").unwrap();
        assert_eq!(read_text(&file, 100).unwrap(), "a = 1\n");
        let e = read_text(&file, 3).unwrap_err().to_string();
        assert!(
            e.contains("m.toml") && e.contains("6 bytes") && e.contains("limit of 3"),
            "{e}"
        );
        let e = read_text(&dir, 100).unwrap_err().to_string();
        assert!(e.contains("a folder"), "{e}");
        #[cfg(unix)]
        {
            // /dev/zero never ends: refused by its kind, before any byte is read.
            if Path::new("/dev/zero").exists() {
                let e = read_text(Path::new("/dev/zero"), MAX_TOML_BYTES)
                    .unwrap_err()
                    .to_string();
                assert!(e.contains("/dev/zero") && e.contains("character device"), "{e}");
            }
            // A FIFO nobody writes to: open(2) would block forever; refused at once.
            let fifo = dir.join("pipe.toml");
            let made = std::process::Command::new("mkfifo").arg(&fifo).status();
            if made.is_ok_and(|s| s.success()) {
                let e = read_text(&fifo, MAX_TOML_BYTES).unwrap_err().to_string();
                assert!(e.contains("pipe.toml") && e.contains("FIFO"), "{e}");
            }
        }
        std::fs::write(&file, [0xff, 0xfe]).unwrap();
        assert!(read_text(&file, 100).unwrap_err().to_string().contains("UTF-8"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
