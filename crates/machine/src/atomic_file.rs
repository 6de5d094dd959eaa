//! Files that appear whole or not at all: written under a temporary name in the same folder, then
//! renamed (a rename within one file system is atomic, so a reader or an interrupted run never sees
//! half a file).
//!
//! The temporary name is `.<pid>-<file name>.partial` (e.g. `.4242-report.md.partial`): hidden,
//! distinct per process, and matched by `.gitignore`. One scheme for every output of ridecheck
//! (reports, JSON, recordings).

use std::path::{Path, PathBuf};

/// A file that cannot be written.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum WriteError {
    /// The path names no file (it ends in `..` or is empty).
    #[error("{}: not a file name", path.display())]
    NotAFile {
        /// The path asked for.
        path: PathBuf,
    },
    /// The temporary file cannot be written.
    #[error("{}: cannot write: {reason}", path.display())]
    Write {
        /// The temporary file.
        path: PathBuf,
        /// The operating system's reason.
        reason: String,
    },
    /// The finished temporary file cannot be renamed to its name.
    #[error("{}: cannot rename to {}: {reason}", temp.display(), path.display())]
    Rename {
        /// The temporary file.
        temp: PathBuf,
        /// The file's name.
        path: PathBuf,
        /// The operating system's reason.
        reason: String,
    },
}

/// A file being written: the caller writes [`AtomicFile::temp_path`], then [`AtomicFile::commit`]s
/// it to its name. Dropped uncommitted (an error on the way), it removes the temporary file.
#[derive(Debug)]
pub struct AtomicFile {
    path: PathBuf,
    temp: PathBuf,
    committed: bool,
}

impl AtomicFile {
    /// Starts a file at `path` (nothing is written yet).
    pub fn new(path: &Path) -> Result<AtomicFile, WriteError> {
        let name = path.file_name().ok_or_else(|| WriteError::NotAFile {
            path: path.to_path_buf(),
        })?;
        let dir = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let temp = dir.join(format!(".{}-{}.partial", std::process::id(), name.to_string_lossy()));
        Ok(AtomicFile {
            path: path.to_path_buf(),
            temp,
            committed: false,
        })
    }

    /// Where to write: the temporary file beside the final one.
    pub fn temp_path(&self) -> &Path {
        &self.temp
    }

    /// The final name.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Renames the finished temporary file to its name.
    pub fn commit(mut self) -> Result<(), WriteError> {
        std::fs::rename(&self.temp, &self.path).map_err(|e| WriteError::Rename {
            temp: self.temp.clone(),
            path: self.path.clone(),
            reason: e.to_string(),
        })?;
        self.committed = true;
        Ok(())
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if !self.committed {
            // Nothing to remove if nothing was written yet.
            let _ = std::fs::remove_file(&self.temp);
        }
    }
}

/// Writes `contents` to `path` through an [`AtomicFile`].
pub fn write_atomic(path: &Path, contents: impl AsRef<[u8]>) -> Result<(), WriteError> {
    let file = AtomicFile::new(path)?;
    std::fs::write(file.temp_path(), contents).map_err(|e| WriteError::Write {
        path: file.temp_path().to_path_buf(),
        reason: e.to_string(),
    })?;
    file.commit()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_whole_files_and_leaves_no_temporary_behind() {
        let dir = std::env::temp_dir().join(format!("ridecheck-atomic-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("report.md");
        write_atomic(&path, "one").unwrap();
        write_atomic(&path, "two").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "two");
        let names: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names, ["report.md"]);

        // A failed write leaves neither the file nor its temporary.
        let missing = dir.join("no-such-folder/report.md");
        let e = write_atomic(&missing, "x").unwrap_err();
        assert!(matches!(e, WriteError::Write { .. }), "{e}");
        assert!(!missing.exists());
        // Dropped uncommitted: the temporary is removed.
        let file = AtomicFile::new(&dir.join("other.json")).unwrap();
        std::fs::write(file.temp_path(), "partial").unwrap();
        let temp = file.temp_path().to_path_buf();
        drop(file);
        assert!(!temp.exists() && !dir.join("other.json").exists());
        assert!(matches!(
            AtomicFile::new(Path::new("..")),
            Err(WriteError::NotAFile { .. })
        ));
    }
}
