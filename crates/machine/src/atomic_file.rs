//! Files that appear whole or not at all: written under a temporary name in the same folder, synced
//! to disk, then renamed (a rename within one file system is atomic, so a reader, a concurrent run
//! or an interrupted one never sees half a file under the final name).
//!
//! # The temporary name
//! `.<pid>-<counter>-<random>-<file name>.partial` (e.g. `.4242-0-9f3c2a1b-report.md.partial`):
//! hidden, created exclusively (`O_EXCL`), unique per process (pid), per file of the process
//! (counter) and across a reused pid (a random 32-bit tag), and matched by `.gitignore`. One scheme
//! for every output of ridecheck (reports, JSON, recordings) and for the write probe of a folder.
//!
//! # Every error path removes the temporary
//! [`AtomicFile`] removes its temporary when dropped uncommitted: a failed write, a full disk, a
//! failed rename. Only a killed process (SIGKILL, power loss) can leave one behind; the next run
//! removes those of dead processes ([`remove_stale_temporaries`]).
//!
//! # Durability
//! [`AtomicFile::commit`] syncs the file (`fsync`) before the rename, so the final name never points
//! at data still in the page cache, and syncs the folder after it, so the rename itself survives a
//! crash (POSIX leaves a rename durable only once its folder is synced).

use std::collections::hash_map::RandomState;
use std::fs::{File, OpenOptions};
use std::hash::{BuildHasher, Hasher};
use std::io::{ErrorKind, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Suffix of every temporary file.
pub const TEMP_SUFFIX: &str = ".partial";

/// A file that cannot be written. Each variant names the final file (the temporary is gone).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum WriteError {
    /// The path names no file (it ends in `..` or is empty).
    #[error("{}: not a file name", path.display())]
    NotAFile {
        /// The path asked for.
        path: PathBuf,
    },
    /// The file system is full (ENOSPC) or the user's quota is used up (EDQUOT).
    #[error("{}: {reason}", path.display())]
    NoSpace {
        /// The file being written.
        path: PathBuf,
        /// `no space left on device` or `disk quota exceeded`.
        reason: &'static str,
    },
    /// The temporary file cannot be created, written or synced.
    #[error("{}: cannot write: {reason}", path.display())]
    Write {
        /// The file being written.
        path: PathBuf,
        /// The operating system's reason.
        reason: String,
    },
    /// The finished temporary file cannot be renamed to its name.
    #[error("{}: cannot rename the finished temporary file to it: {reason}", path.display())]
    Rename {
        /// The file's name.
        path: PathBuf,
        /// The operating system's reason.
        reason: String,
    },
}

impl WriteError {
    /// The error of writing `path` that the operating system reported as `e`: a full disk is said
    /// in words, whatever the platform's message.
    pub fn from_io(path: &Path, e: &std::io::Error) -> WriteError {
        let path = path.to_path_buf();
        match e.kind() {
            ErrorKind::StorageFull => WriteError::NoSpace {
                path,
                reason: "no space left on device",
            },
            ErrorKind::QuotaExceeded => WriteError::NoSpace {
                path,
                reason: "disk quota exceeded",
            },
            _ => WriteError::Write {
                path,
                reason: e.to_string(),
            },
        }
    }

    /// The final file the error is about.
    pub fn path(&self) -> &Path {
        match self {
            WriteError::NotAFile { path }
            | WriteError::NoSpace { path, .. }
            | WriteError::Write { path, .. }
            | WriteError::Rename { path, .. } => path,
        }
    }
}

/// A file being written: created at once under its temporary name, filled with
/// [`AtomicFile::write_all`], then [`AtomicFile::commit`]ted to its name. Dropped uncommitted (an
/// error on the way), it removes the temporary file.
#[derive(Debug)]
pub struct AtomicFile {
    path: PathBuf,
    temp: PathBuf,
    file: Option<File>,
}

impl AtomicFile {
    /// Creates the temporary file of `path` (exclusively: an existing file is never reused).
    pub fn create(path: &Path) -> Result<AtomicFile, WriteError> {
        let temp = temp_path_for(path)?;
        let file = OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&temp)
            .map_err(|e| WriteError::from_io(path, &e))?;
        Ok(AtomicFile {
            path: path.to_path_buf(),
            temp,
            file: Some(file),
        })
    }

    /// The temporary file beside the final one.
    pub fn temp_path(&self) -> &Path {
        &self.temp
    }

    /// The final name.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Appends `bytes` to the temporary file.
    pub fn write_all(&mut self, bytes: &[u8]) -> Result<(), WriteError> {
        let file = self.file.as_mut().expect("an uncommitted AtomicFile holds its file");
        file.write_all(bytes).map_err(|e| WriteError::from_io(&self.path, &e))
    }

    /// Syncs the temporary file, renames it to its name and syncs the folder. Returns the bytes of
    /// the finished file.
    pub fn commit(mut self) -> Result<u64, WriteError> {
        let file = self.file.take().expect("an uncommitted AtomicFile holds its file");
        // A full disk may only show here, when delayed allocation meets the disk.
        file.sync_all().map_err(|e| WriteError::from_io(&self.path, &e))?;
        let bytes = file.metadata().map_err(|e| WriteError::from_io(&self.path, &e))?.len();
        drop(file);
        std::fs::rename(&self.temp, &self.path).map_err(|e| WriteError::Rename {
            path: self.path.clone(),
            reason: e.to_string(),
        })?;
        // The rename is done: nothing is left to remove when `self` drops.
        self.temp = PathBuf::new();
        // Best effort: a folder that cannot be opened or synced (some file systems refuse fsync on
        // folders) leaves the rename done but not yet durable, which is not an error of the write.
        if let Ok(dir) = File::open(parent_dir(&self.path)) {
            let _ = dir.sync_all();
        }
        Ok(bytes)
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if !self.temp.as_os_str().is_empty() {
            self.file.take();
            let _ = std::fs::remove_file(&self.temp);
        }
    }
}

/// Writes `contents` to `path` through an [`AtomicFile`]; returns the bytes written.
pub fn write_atomic(path: &Path, contents: impl AsRef<[u8]>) -> Result<u64, WriteError> {
    let mut file = AtomicFile::create(path)?;
    file.write_all(contents.as_ref())?;
    file.commit()
}

/// Checks, before any work, that `path` can be written as a whole file: it is not a folder, its
/// folder exists, and a temporary file can be created there (created and removed at once).
pub fn check_writable(path: &Path) -> Result<(), WriteError> {
    if path.is_dir() {
        return Err(WriteError::Write {
            path: path.to_path_buf(),
            reason: "is a folder, not a file".to_string(),
        });
    }
    let dir = parent_dir(path);
    if !dir.is_dir() {
        return Err(WriteError::Write {
            path: path.to_path_buf(),
            reason: format!("the folder {} does not exist", dir.display()),
        });
    }
    AtomicFile::create(path).map(drop)
}

/// Removes the temporary files that processes no longer running left in `dir` (killed before they
/// could remove them); returns the files removed.
///
/// The rule: a file is removed when its name is `.<pid>-<anything>.partial` (this module's scheme,
/// and the `.<pid>-<name>.partial` of earlier versions), `<pid>` is not this process, and no process
/// of that id is running. Whether a process runs is read from `/proc/<pid>` (Linux); where `/proc`
/// is missing nothing is removed. A pid reused by a new process keeps the file (it is left, never
/// wrongly removed); a process on another machine writing to a shared folder is not seen and would
/// lose its temporary, so give concurrent machines distinct folders.
pub fn remove_stale_temporaries(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    if !Path::new("/proc/self").exists() {
        return Vec::new();
    }
    let own = std::process::id();
    let mut removed = Vec::new();
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(pid) = name.to_str().and_then(temp_pid) else {
            continue;
        };
        let is_file = entry.file_type().is_ok_and(|t| t.is_file());
        if is_file && pid != own && !Path::new("/proc").join(pid.to_string()).exists() {
            let path = entry.path();
            if std::fs::remove_file(&path).is_ok() {
                removed.push(path);
            }
        }
    }
    removed.sort();
    removed
}

/// The process id in a temporary file's name (`.<pid>-<anything>.partial`), if it is one.
fn temp_pid(name: &str) -> Option<u32> {
    let rest = name.strip_prefix('.')?.strip_suffix(TEMP_SUFFIX)?;
    let (pid, tail) = rest.split_once('-')?;
    if tail.is_empty() || pid.is_empty() || !pid.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    pid.parse().ok()
}

/// The folder of `path` (`.` for a bare file name).
fn parent_dir(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// A new temporary name beside `path` (see the module documentation).
fn temp_path_for(path: &Path) -> Result<PathBuf, WriteError> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let name = path.file_name().ok_or_else(|| WriteError::NotAFile {
        path: path.to_path_buf(),
    })?;
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    // RandomState is seeded from the operating system's random source once per process.
    let random = RandomState::new().build_hasher().finish() as u32;
    Ok(parent_dir(path).join(format!(
        ".{}-{n}-{random:08x}-{}{TEMP_SUFFIX}",
        std::process::id(),
        name.to_string_lossy()
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fresh_dir(tag: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("ridecheck-atomic-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn writes_whole_files_and_leaves_no_temporary_behind() {
        let dir = fresh_dir("whole");
        let path = dir.join("report.md");
        assert_eq!(write_atomic(&path, "one").unwrap(), 3);
        write_atomic(&path, "two").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "two");
        assert_eq!(names(&dir), ["report.md"]);

        // A failed write leaves neither the file nor its temporary, and names the final file.
        let missing = dir.join("no-such-folder/report.md");
        let e = write_atomic(&missing, "x").unwrap_err();
        assert!(matches!(e, WriteError::Write { .. }), "{e}");
        assert_eq!(e.path(), missing);
        // Dropped uncommitted: the temporary is removed.
        let mut file = AtomicFile::create(&dir.join("other.json")).unwrap();
        file.write_all(b"partial").unwrap();
        let temp = file.temp_path().to_path_buf();
        assert!(temp.exists());
        drop(file);
        assert!(!temp.exists() && !dir.join("other.json").exists());
        assert!(matches!(
            AtomicFile::create(Path::new("..")),
            Err(WriteError::NotAFile { .. })
        ));
        // A folder under the final name: the rename fails, the temporary is removed.
        std::fs::create_dir(dir.join("a-folder")).unwrap();
        let e = write_atomic(&dir.join("a-folder"), "x").unwrap_err();
        assert!(matches!(e, WriteError::Rename { .. }), "{e}");
        assert_eq!(names(&dir), ["a-folder", "report.md"]);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn temporary_names_are_unique_within_a_process() {
        let path = Path::new("out/report.md");
        let a = temp_path_for(path).unwrap();
        let b = temp_path_for(path).unwrap();
        assert_ne!(a, b);
        let name = a.file_name().unwrap().to_str().unwrap();
        assert!(name.starts_with(&format!(".{}-", std::process::id())), "{name}");
        assert!(name.ends_with("-report.md.partial"), "{name}");
        assert_eq!(temp_pid(name), Some(std::process::id()));
        assert_eq!(a.parent(), Some(Path::new("out")));
    }

    #[test]
    fn a_full_disk_is_said_in_words_and_names_the_file() {
        let path = Path::new("out/r.json");
        let e = WriteError::from_io(path, &std::io::Error::from(ErrorKind::StorageFull));
        assert_eq!(e.to_string(), "out/r.json: no space left on device");
        let e = WriteError::from_io(path, &std::io::Error::from_raw_os_error(28));
        assert!(matches!(e, WriteError::NoSpace { .. }), "ENOSPC: {e}");
        let e = WriteError::from_io(path, &std::io::Error::from(ErrorKind::PermissionDenied));
        assert!(matches!(e, WriteError::Write { .. }), "{e}");
        // /dev/full answers every write with ENOSPC: the error path of a real write.
        if Path::new("/dev/full").exists() {
            let mut f = OpenOptions::new().write(true).open("/dev/full").unwrap();
            let io = f.write_all(&[0; 4096]).and_then(|_| f.flush()).unwrap_err();
            assert!(
                WriteError::from_io(path, &io)
                    .to_string()
                    .contains("no space left on device")
            );
        }
    }

    #[test]
    fn writability_is_checked_without_leaving_anything() {
        let dir = fresh_dir("check");
        check_writable(&dir.join("r.json")).unwrap();
        assert!(names(&dir).is_empty(), "{:?}", names(&dir));
        let e = check_writable(&dir).unwrap_err();
        assert!(e.to_string().contains("is a folder"), "{e}");
        let e = check_writable(&dir.join("missing/r.json")).unwrap_err();
        assert!(e.to_string().contains("does not exist"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn stale_temporaries_of_dead_processes_are_removed_and_no_others() {
        let dir = fresh_dir("stale");
        // No process has a pid above the kernel's pid_max (at most 2^22 on Linux).
        let dead = 4_999_999;
        let own = std::process::id();
        let keep = [
            format!(".{own}-0-00000000-report.md.partial"), // this process's own
            ".1-0-00000000-init.partial".to_string(),       // pid 1 runs
            "eigen.rrd".to_string(),                        // a finished file
            format!(".{dead}-eigen.rrd"),                   // not a temporary (no suffix)
            format!("{dead}-x.partial"),                    // not hidden: not ours
            ".x-1-report.md.partial".to_string(),           // no pid
        ];
        let stale = [
            format!(".{dead}-3-deadbeef-eigen.rrd.partial"),
            format!(".{dead}-report.md.partial"), // the earlier `.<pid>-<name>.partial`
        ];
        for n in keep.iter().chain(&stale) {
            std::fs::write(dir.join(n), "x").unwrap();
        }
        let removed = remove_stale_temporaries(&dir);
        if Path::new("/proc/self").exists() {
            let mut expected: Vec<PathBuf> = stale.iter().map(|n| dir.join(n)).collect();
            expected.sort();
            assert_eq!(removed, expected);
            let mut kept = keep.to_vec();
            kept.sort();
            assert_eq!(names(&dir), kept);
        } else {
            assert!(removed.is_empty());
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
