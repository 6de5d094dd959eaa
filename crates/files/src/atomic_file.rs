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
//! # Links are followed, devices and FIFOs never replaced
//! A final name that is a symbolic link is written through the link: the temporary is made beside
//! the link's target and renamed onto the target, so the link stays and points at the new file (a
//! rename onto the link would replace the link by a regular file and leave the target as it was).
//! A link to nothing is refused. A final name that is not a regular file (a character device such
//! as `/dev/null`, a FIFO, a socket) is refused: a rename would replace the device node by a
//! regular file. Callers that mean to stream into such a file open it themselves.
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
    /// The file renamed onto: `path`, or the target of the link `path` is.
    target: PathBuf,
    temp: PathBuf,
    file: Option<File>,
}

impl AtomicFile {
    /// Creates the temporary file of `path` (exclusively: an existing file is never reused), beside
    /// the target when `path` is a symbolic link; refuses a `path` that is a device, a FIFO or a
    /// socket (see the module documentation).
    pub fn create(path: &Path) -> Result<AtomicFile, WriteError> {
        let target = final_target(path)?;
        let temp = temp_path_for(&target)?;
        let file = OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&temp)
            .map_err(|e| WriteError::from_io(path, &e))?;
        Ok(AtomicFile {
            path: path.to_path_buf(),
            target,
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
        std::fs::rename(&self.temp, &self.target).map_err(|e| WriteError::Rename {
            path: self.path.clone(),
            reason: e.to_string(),
        })?;
        // The rename is done: nothing is left to remove when `self` drops.
        self.temp = PathBuf::new();
        // Best effort: a folder that cannot be opened or synced (some file systems refuse fsync on
        // folders) leaves the rename done but not yet durable, which is not an error of the write.
        if let Ok(dir) = File::open(parent_dir(&self.target)) {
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

/// The file a write of `path` replaces: `path` itself, or, when `path` is a symbolic link, the file
/// it points at (links of links followed). Refused: a link to nothing, and a `path` (or target)
/// that exists and is a device, a FIFO or a socket. A folder is left to the rename to refuse.
pub fn final_target(path: &Path) -> Result<PathBuf, WriteError> {
    let refuse = |reason: String| WriteError::Write {
        path: path.to_path_buf(),
        reason,
    };
    let target = match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => path.canonicalize().map_err(|e| {
            refuse(format!(
                "is a symbolic link to {}, which cannot be resolved ({e}); give the target or another path",
                std::fs::read_link(path).map_or_else(|_| "?".to_string(), |t| t.display().to_string())
            ))
        })?,
        _ => path.to_path_buf(),
    };
    if let Ok(m) = std::fs::metadata(&target)
        && !m.is_file()
        && !m.is_dir()
    {
        return Err(refuse(format!(
            "is {}, not a regular file: a write would replace it by a regular file",
            special_kind(&m)
        )));
    }
    Ok(target)
}

/// What a file that is neither a regular file nor a folder is, in words.
pub fn special_kind(meta: &std::fs::Metadata) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        let t = meta.file_type();
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    let _ = meta;
    "a special file"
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
/// lose its temporary, so give concurrent machines distinct folders. In a folder whose lock this
/// process holds, [`remove_temporaries_under_lock`] removes those of live processes too.
pub fn remove_stale_temporaries(dir: &Path) -> Vec<PathBuf> {
    remove_temporaries(dir, &|_| false)
}

/// Removes, from `dir`, a folder this process holds the exclusive lock of, the temporaries of every
/// other process whose final file is `locked` (a file only the holder of the lock writes), whether
/// or not that process still runs, and those of processes no longer running whatever their file
/// ([`remove_stale_temporaries`]); returns the files removed.
///
/// Why a live pid is no reason to keep such a file: the lock shows that no other writer holds the
/// folder, so the process of that id (a reused pid, or a run killed while its child lives on) is not
/// writing it. Temporaries of other files (a `--json` of a run that writes into this folder without
/// holding it) keep the rule of live processes.
pub fn remove_temporaries_under_lock(dir: &Path, locked: &dyn Fn(&str) -> bool) -> Vec<PathBuf> {
    remove_temporaries(dir, locked)
}

/// Removes the temporaries of other processes in `dir` that are dead, or whose final name is
/// `regardless` (a name, not a path).
fn remove_temporaries(dir: &Path, regardless: &dyn Fn(&str) -> bool) -> Vec<PathBuf> {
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
        let Some((pid, target)) = name.to_str().and_then(temp_parts) else {
            continue;
        };
        let is_file = entry.file_type().is_ok_and(|t| t.is_file());
        let gone = || !Path::new("/proc").join(pid.to_string()).exists();
        if is_file && pid != own && (regardless(target) || gone()) {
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
#[cfg(test)]
fn temp_pid(name: &str) -> Option<u32> {
    temp_parts(name).map(|(pid, _)| pid)
}

/// The process id and the final file's name of a temporary (`.<pid>-<counter>-<8 hex>-<name>.partial`,
/// or `.<pid>-<name>.partial` of earlier versions), if `name` is one.
fn temp_parts(name: &str) -> Option<(u32, &str)> {
    let rest = name.strip_prefix('.')?.strip_suffix(TEMP_SUFFIX)?;
    let (pid, tail) = rest.split_once('-')?;
    if tail.is_empty() || pid.is_empty() || !pid.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    let target = tail
        .split_once('-')
        .and_then(|(counter, t)| {
            let (random, target) = t.split_once('-')?;
            let counter_ok = !counter.is_empty() && counter.bytes().all(|b| b.is_ascii_digit());
            let random_ok = random.len() == 8 && random.bytes().all(|b| b.is_ascii_hexdigit());
            (counter_ok && random_ok && !target.is_empty()).then_some(target)
        })
        .unwrap_or(tail);
    Some((pid.parse().ok()?, target))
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
    fn temporaries_name_their_pid_and_final_file() {
        assert_eq!(temp_parts(".42-3-deadbeef-eigen.rrd.partial"), Some((42, "eigen.rrd")));
        assert_eq!(temp_parts(".42-report.md.partial"), Some((42, "report.md")));
        assert_eq!(temp_parts(".42-3-deadbeef-a-b.json.partial"), Some((42, "a-b.json")));
        assert_eq!(temp_parts(".42-x.partial"), Some((42, "x")));
        assert_eq!(temp_parts("42-x.partial"), None);
        assert_eq!(temp_parts(".x-1-report.md.partial"), None);
    }

    #[test]
    fn under_the_lock_temporaries_of_locked_files_go_whatever_their_pid() {
        let dir = fresh_dir("locked");
        let dead = 4_999_999;
        let own = std::process::id();
        let names = [
            ".1-0-00000000-report.md.partial".to_string(), // pid 1 runs, but is no writer here
            ".1-0-00000000-r.json.partial".to_string(),    // not a file the lock covers: kept
            format!(".{dead}-0-00000000-r.json.partial"),  // dead: removed
            format!(".{own}-0-00000000-report.md.partial"), // this process's own: kept
        ];
        for n in &names {
            std::fs::write(dir.join(n), "x").unwrap();
        }
        let removed = remove_temporaries_under_lock(&dir, &|n| n == "report.md");
        if Path::new("/proc/self").exists() {
            let mut want = vec![dir.join(&names[0]), dir.join(&names[2])];
            want.sort();
            assert_eq!(removed, want);
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[cfg(unix)]
    #[test]
    fn links_are_written_through_and_devices_never_replaced() {
        let dir = fresh_dir("links");
        let target = dir.join("target.json");
        std::fs::write(&target, "{}").unwrap();
        let link = dir.join("link.json");
        std::os::unix::fs::symlink(&target, &link).unwrap();
        write_atomic(&link, "{\"a\": 1}").unwrap();
        assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "{\"a\": 1}");
        assert_eq!(names(&dir), ["link.json", "target.json"]);
        let dangling = dir.join("dangling.json");
        std::os::unix::fs::symlink(dir.join("missing/x.json"), &dangling).unwrap();
        let e = write_atomic(&dangling, "x").unwrap_err();
        assert!(e.to_string().contains("symbolic link"), "{e}");
        if Path::new("/dev/null").exists() {
            // Refused before any temporary is made: /dev is never written to.
            let e = AtomicFile::create(Path::new("/dev/null")).unwrap_err();
            assert!(e.to_string().contains("character device"), "{e}");
        }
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
