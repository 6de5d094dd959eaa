//! The files a run writes, planned and checked before any run ([`OutputPlan`]): `report.md` and one
//! recording per scenario in the output folder (`--out`), and the JSON document (`--json`).
//!
//! # Checked before any run (exit 2)
//! - Every scenario has its own name (the file stem): the recordings (`<name>.rrd`), the rows of
//!   `report.md` and the checks of the JSON name scenarios by it, so two files of one name (or one
//!   file given twice) would hide one another.
//! - No output is an input of the run: every output path is resolved canonically (symbolic links,
//!   `..`) and compared with the machine, scenario (with the siblings their `over` runs),
//!   thresholds and road profile files; nor is it another output of the run (`--json
//!   OUT/report.md`).
//! - `--json` is a file whose folder exists and accepts a new file, and replaces nothing but an
//!   earlier JSON document (an existing file that is not a JSON object is kept); a symbolic link is
//!   written through (its target replaced, the link kept); a character device (`/dev/null`) or a
//!   FIFO is opened before the run and written through, never replaced, and a FIFO that nobody
//!   reads is refused at once rather than waited on; `-` is stdout ([`JsonSink`]). `--out` is a
//!   folder that exists or can be created and accepts a new file.
//!
//! # One run per output folder
//! [`OutputPlan::prepare`] takes an exclusive lock on the output folder for the whole run; a second
//! run into the same folder is refused at once (exit 2) rather than mixing its files with the
//! first's. Atomic writes alone keep every file whole, but a folder holding `report.md` of one run
//! beside recordings of another is wrong in a way nobody can see, and the run whose report was
//! replaced has already announced it; giving each run its own report names (`report-<pid>.md`)
//! would break the fixed `report.md` users and scripts read. The lock is the operating system's
//! (`flock` on the folder itself, so nothing is added to it): it is released when the process ends
//! in any way, killed included, so no stale lock can ever block a later run.
//!
//! Then the temporary files of writes that ended processes left in the output folders are removed
//! ([`ridecheck_files::remove_stale_temporaries`]); in the locked output folder, those of the
//! report and the recordings whatever their pid ([`ridecheck_files::remove_temporaries_under_lock`]).

use std::fs::{File, TryLockError};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use ridecheck_files::{
    WriteError, check_writable, final_target, remove_stale_temporaries, remove_temporaries_under_lock, special_kind,
    write_atomic,
};
use ridecheck_machine::TerrainSpec;
use ridecheck_record::{RecordError, check_output_dir};

use crate::scenario::{self, Scenario};

/// The report's file name in the output folder.
pub const REPORT_FILE: &str = "report.md";

/// The lock file of an output folder where folders cannot be locked (not on Unix).
#[cfg(not(unix))]
const LOCK_FILE: &str = ".validate.lock";

/// What an input file of a run is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputKind {
    /// A machine file (a scenario's, or `--machine`).
    Machine,
    /// A scenario file (given, or named in another's `over`).
    Scenario,
    /// The thresholds of the assumption checks.
    Thresholds,
    /// A measured road (`[terrain] kind = "profile"`, its CSV `file`).
    Profile,
}

impl InputKind {
    /// `machine file`, `scenario file` or `thresholds file`.
    pub fn name(self) -> &'static str {
        match self {
            InputKind::Machine => "machine file",
            InputKind::Scenario => "scenario file",
            InputKind::Thresholds => "thresholds file",
            InputKind::Profile => "road profile file",
        }
    }
}

/// A file a run reads.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Input {
    /// What it is.
    pub kind: InputKind,
    /// The path as given or resolved by the scenario loader.
    pub path: PathBuf,
}

/// Every file the run of `scenarios` reads: their scenario files, the siblings their `over` runs,
/// their machine files (after `--machine`), the road profiles of their cases, and the thresholds
/// file.
pub fn inputs(scenarios: &[Scenario], machine: Option<&Path>, thresholds: Option<&Path>) -> Vec<Input> {
    let input = |kind, path: &Path| Input {
        kind,
        path: path.to_path_buf(),
    };
    let mut out = Vec::new();
    for s in scenarios {
        out.push(input(InputKind::Scenario, &s.file));
        out.push(input(InputKind::Machine, &s.machine_file));
        let dir = s.file.parent().unwrap_or(Path::new("."));
        for name in s.cases.iter().filter_map(|c| c.case.as_deref()) {
            let sibling = dir.join(format!("{name}.toml"));
            // The sibling loaded fine as part of `s`; its own machine file is an input too.
            if let Ok(loaded) = scenario::load(&sibling, machine) {
                out.push(input(InputKind::Machine, &loaded.machine_file));
            }
            out.push(input(InputKind::Scenario, &sibling));
        }
        // Every case's road, the siblings' included (each case holds the road it runs on).
        for c in &s.cases {
            if let TerrainSpec::Measured { file, .. } = &c.terrain_spec {
                out.push(input(InputKind::Profile, file));
            }
        }
    }
    if let Some(m) = machine {
        out.push(input(InputKind::Machine, m));
    }
    if let Some(t) = thresholds {
        out.push(input(InputKind::Thresholds, t));
    }
    out
}

/// Why the outputs of a run cannot be written (exit 2, before any run).
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// Two scenarios of the run have one name.
    #[error(
        "two scenarios are named `{name}`: {} and {}; the recording ({name}.rrd), report.md and the JSON \
         name scenarios by their file name, so one would replace the other (rename one of the files)",
        first.display(),
        second.display()
    )]
    DuplicateName {
        /// The shared name.
        name: String,
        /// The first file of that name.
        first: PathBuf,
        /// The second.
        second: PathBuf,
    },
    /// One scenario file is given twice.
    #[error("the scenario file {} is given twice", file.display())]
    GivenTwice {
        /// The file.
        file: PathBuf,
    },
    /// An output would replace an input of the run.
    #[error(
        "{option} {}: is the {} {} of this run; an output never replaces an input (give another path)",
        path.display(),
        kind.name(),
        input.display()
    )]
    OverwritesInput {
        /// The option that names the output (`--json`, `--out`).
        option: &'static str,
        /// The output path as given.
        path: PathBuf,
        /// What the input is.
        kind: InputKind,
        /// The input's path.
        input: PathBuf,
    },
    /// An output would replace another output of the run.
    #[error("{option} {}: is also {other} of this run (give another path)", path.display())]
    OverwritesOutput {
        /// The option that names the output.
        option: &'static str,
        /// The output path as given.
        path: PathBuf,
        /// The other output, e.g. `the report (--out)`.
        other: String,
    },
    /// Another run holds the output folder.
    #[error(
        "--out {}: another validate run is writing to this folder; wait for it to finish or give \
         another --out",
        dir.display()
    )]
    Busy {
        /// The output folder.
        dir: PathBuf,
    },
    /// The output folder cannot be locked.
    #[error("--out: {}: cannot lock: {reason}", path.display())]
    Lock {
        /// The folder (or its lock file).
        path: PathBuf,
        /// The operating system's reason.
        reason: String,
    },
    /// The output folder cannot be used.
    #[error("--out: {0}")]
    Folder(RecordError),
    /// `--json` cannot be written.
    #[error("--json: {0}")]
    Json(WriteError),
}

/// The files a run will write, checked against its inputs and against each other.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputPlan {
    /// The output folder (`--out`).
    pub out_dir: PathBuf,
    /// `report.md` in it.
    pub report: PathBuf,
    /// The JSON document (`--json`).
    pub json: Option<PathBuf>,
    /// The recording of each scenario, in scenario order (empty without recordings).
    pub recordings: Vec<PathBuf>,
}

impl OutputPlan {
    /// Plans the outputs of `scenarios` and checks them (see the module documentation): distinct
    /// scenario names, no output that is an input in `inputs` or another output.
    pub fn new(
        out_dir: &Path,
        json: Option<&Path>,
        record: bool,
        scenarios: &[Scenario],
        inputs: &[Input],
    ) -> Result<OutputPlan, OutputError> {
        unique_names(scenarios)?;
        let plan = OutputPlan {
            out_dir: out_dir.to_path_buf(),
            report: out_dir.join(REPORT_FILE),
            json: json.map(Path::to_path_buf),
            recordings: if record {
                scenarios
                    .iter()
                    .map(|s| out_dir.join(format!("{}.rrd", s.name)))
                    .collect()
            } else {
                Vec::new()
            },
        };
        let resolved_inputs: Vec<(PathBuf, &Input)> = inputs.iter().map(|i| (resolve(&i.path), i)).collect();
        let is_input = |option: &'static str, path: &Path| {
            let r = resolve(path);
            match resolved_inputs.iter().find(|(p, _)| *p == r) {
                Some((_, i)) => Err(OutputError::OverwritesInput {
                    option,
                    path: path.to_path_buf(),
                    kind: i.kind,
                    input: i.path.clone(),
                }),
                None => Ok(()),
            }
        };
        is_input("--out", out_dir)?;
        for p in std::iter::once(&plan.report).chain(&plan.recordings) {
            is_input("--out", p)?;
        }
        if let Some(j) = plan.json.as_ref().filter(|j| j.as_os_str() != STDOUT) {
            is_input("--json", j)?;
            let rj = resolve(j);
            let mut others: Vec<(PathBuf, String)> = vec![
                (resolve(&plan.report), "the report (--out)".to_string()),
                #[cfg(not(unix))]
                (resolve(&out_dir.join(LOCK_FILE)), "the lock file of --out".to_string()),
            ];
            for (s, p) in scenarios.iter().zip(&plan.recordings) {
                others.push((resolve(p), format!("the recording of `{}` (--out)", s.name)));
            }
            if let Some((_, other)) = others.into_iter().find(|(p, _)| *p == rj) {
                return Err(OutputError::OverwritesOutput {
                    option: "--json",
                    path: j.clone(),
                    other,
                });
            }
        }
        Ok(plan)
    }

    /// Makes the outputs ready, still before any run: creates the output folder and checks that it
    /// takes a new file, locks it for this run, removes the temporaries ended runs left in it and
    /// in the JSON's folder, and checks that the JSON can be written ([`JsonSink`]). Returns the
    /// lock (held until dropped), the temporaries removed and where the JSON goes.
    pub fn prepare(&self) -> Result<Prepared, OutputError> {
        check_output_dir(&self.out_dir).map_err(OutputError::Folder)?;
        let lock = OutputLock::take(&self.out_dir)?;
        // Held by this run: a temporary of the report or a recording (or of the folder's write
        // probe) is no other writer's, whatever its pid.
        let locked = |name: &str| name == REPORT_FILE || name == WRITE_PROBE || name.ends_with(".rrd");
        let mut removed = remove_temporaries_under_lock(&self.out_dir, &locked);
        let json = match &self.json {
            None => None,
            Some(j) if j.as_os_str() == STDOUT => Some(JsonSink::Stdout),
            Some(j) => Some(open_json(j, &self.out_dir, &mut removed)?),
        };
        Ok(Prepared { lock, removed, json })
    }
}

/// `--json -`: the JSON document goes to standard output (and the human report to stderr).
pub const STDOUT: &str = "-";

/// The name of the write probe of the output folder (`ridecheck_record::check_output_dir`).
const WRITE_PROBE: &str = "write-probe";

/// What [`OutputPlan::prepare`] made ready.
#[derive(Debug)]
pub struct Prepared {
    /// The output folder's lock, held until dropped.
    pub lock: OutputLock,
    /// The temporaries of ended runs removed.
    pub removed: Vec<PathBuf>,
    /// Where the JSON document goes (`None` without `--json`).
    pub json: Option<JsonSink>,
}

/// Where the JSON document goes.
#[derive(Debug)]
pub enum JsonSink {
    /// Standard output (`--json -`).
    Stdout,
    /// A regular file (or a new one), written whole by the atomic writer; a symbolic link is
    /// written through (its target replaced beside it, the link kept).
    File(PathBuf),
    /// A character device (`/dev/null`) or a FIFO, opened before the run and written through: a
    /// rename would replace the device node or the FIFO by a regular file.
    Stream {
        /// The path given.
        path: PathBuf,
        /// The open file, blocking again once open.
        file: File,
    },
}

impl JsonSink {
    /// Writes the whole document `bytes`.
    pub fn write(self, bytes: &[u8]) -> Result<(), OutputError> {
        let error = |path: &Path, e: std::io::Error| OutputError::Json(WriteError::from_io(path, &e));
        match self {
            JsonSink::Stdout => match std::io::stdout().lock().write_all(bytes) {
                // A closed stdout (`--json - | head`) is not an error of the run.
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(error(Path::new(STDOUT), e)),
                _ => Ok(()),
            },
            JsonSink::File(path) => write_atomic(&path, bytes).map(drop).map_err(OutputError::Json),
            JsonSink::Stream { path, mut file } => file
                .write_all(bytes)
                .and_then(|()| file.flush())
                .map_err(|e| error(&path, e)),
        }
    }
}

/// Checks the `--json` path `j` and opens it when it is a device or a FIFO; removes the stale
/// temporaries of its folder (when it is not `out_dir`) into `removed`.
fn open_json(j: &Path, out_dir: &Path, removed: &mut Vec<PathBuf>) -> Result<JsonSink, OutputError> {
    let refuse = |reason: String| {
        OutputError::Json(WriteError::Write {
            path: j.to_path_buf(),
            reason,
        })
    };
    if j.is_dir() {
        return Err(refuse("is a folder; give a file name".to_string()));
    }
    if let Ok(meta) = std::fs::metadata(j)
        && !meta.is_file()
    {
        return open_stream(j, &meta).map_err(|StreamRefusal(reason)| refuse(reason));
    }
    // A regular file, a new one or a link: the file the atomic writer will replace.
    let target = final_target(j).map_err(OutputError::Json)?;
    let dir = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if resolve(dir) != resolve(out_dir) {
        removed.extend(remove_stale_temporaries(dir));
    }
    if !replaceable_json(&target) {
        return Err(refuse(
            "exists and is not a JSON document (not an earlier --json): remove it or give another path".to_string(),
        ));
    }
    check_writable(j).map_err(OutputError::Json)?;
    Ok(JsonSink::File(j.to_path_buf()))
}

/// Why a special file cannot take the JSON (the reason, which [`open_json`] names with the path).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
struct StreamRefusal(String);

/// Opens the character device or FIFO `j` for writing without waiting: `open(2)` of a FIFO for
/// writing blocks until some process reads it, so it is opened non-blocking (a FIFO that nobody
/// reads is refused at once, ENXIO) and set blocking once open, so the document is written whole
/// into whoever reads. Other special files (block devices, sockets) are refused.
#[cfg(unix)]
fn open_stream(j: &Path, meta: &std::fs::Metadata) -> Result<JsonSink, StreamRefusal> {
    use std::os::fd::AsRawFd;
    use std::os::unix::fs::{FileTypeExt, OpenOptionsExt};
    let t = meta.file_type();
    if !(t.is_char_device() || t.is_fifo()) {
        return Err(StreamRefusal(format!(
            "is {}: only a regular file, a character device or a FIFO takes the JSON",
            special_kind(meta)
        )));
    }
    let file = std::fs::OpenOptions::new()
        .write(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(j)
        .map_err(|e| {
            StreamRefusal(match e.raw_os_error() {
                Some(libc::ENXIO) if t.is_fifo() => {
                    "is a FIFO that no process reads (writing would wait for a reader): start the reader first, \
                 or give a file"
                        .to_string()
                }
                _ => format!("cannot open {} for writing: {e}", special_kind(meta)),
            })
        })?;
    let fd = file.as_raw_fd();
    // SAFETY: fcntl on a file descriptor this function owns (held by `file`), with integer
    // arguments only; no memory is passed.
    let cleared = unsafe {
        let flags = libc::fcntl(fd, libc::F_GETFL);
        flags >= 0 && libc::fcntl(fd, libc::F_SETFL, flags & !libc::O_NONBLOCK) >= 0
    };
    if !cleared {
        return Err(StreamRefusal(format!(
            "cannot make {} blocking: {}",
            special_kind(meta),
            std::io::Error::last_os_error()
        )));
    }
    Ok(JsonSink::Stream {
        path: j.to_path_buf(),
        file,
    })
}

/// Special files are refused where they cannot be opened without waiting (not on Unix).
#[cfg(not(unix))]
fn open_stream(_j: &Path, meta: &std::fs::Metadata) -> Result<JsonSink, StreamRefusal> {
    Err(StreamRefusal(format!(
        "is {}: only a regular file takes the JSON",
        special_kind(meta)
    )))
}

/// The exclusive lock of an output folder for one run (see the module documentation); released
/// when dropped or when the process ends.
#[derive(Debug)]
pub struct OutputLock {
    _file: File,
}

impl OutputLock {
    /// Locks `dir` (a folder that exists), or says that another run holds it.
    pub fn take(dir: &Path) -> Result<OutputLock, OutputError> {
        // A folder opens read-only on Unix, and `flock` locks it like a file.
        #[cfg(unix)]
        let (path, opened) = (dir.to_path_buf(), File::open(dir));
        #[cfg(not(unix))]
        let (path, opened) = {
            let path = dir.join(LOCK_FILE);
            let opened = std::fs::OpenOptions::new()
                .write(true)
                .create(true)
                .truncate(false)
                .open(&path);
            (path, opened)
        };
        let lock_error = |e: std::io::Error| OutputError::Lock {
            path: path.clone(),
            reason: e.to_string(),
        };
        let file = opened.map_err(lock_error)?;
        match file.try_lock() {
            Ok(()) => Ok(OutputLock { _file: file }),
            Err(TryLockError::WouldBlock) => Err(OutputError::Busy { dir: dir.to_path_buf() }),
            Err(TryLockError::Error(e)) => Err(lock_error(e)),
        }
    }
}

/// Whether the file at `path` may be replaced by the JSON document: it does not exist, is empty, or
/// is a JSON object (an earlier `--json`). Any other file (a source, a scenario of another run) is
/// kept: only its first bytes are read.
fn replaceable_json(path: &Path) -> bool {
    let Ok(file) = File::open(path) else {
        return true;
    };
    let mut head = Vec::with_capacity(JSON_SNIFF_BYTES);
    if file.take(JSON_SNIFF_BYTES as u64).read_to_end(&mut head).is_err() {
        return true;
    }
    match head.iter().find(|b| !b.is_ascii_whitespace()) {
        None => true,
        Some(b) => *b == b'{',
    }
}

/// Bytes read of an existing `--json` file to tell a JSON object (enough for leading whitespace).
const JSON_SNIFF_BYTES: usize = 4096;

/// Distinct scenario names (and no file given twice).
fn unique_names(scenarios: &[Scenario]) -> Result<(), OutputError> {
    for (i, a) in scenarios.iter().enumerate() {
        if let Some(b) = scenarios[..i].iter().find(|b| b.name == a.name) {
            if resolve(&a.file) == resolve(&b.file) {
                return Err(OutputError::GivenTwice { file: a.file.clone() });
            }
            return Err(OutputError::DuplicateName {
                name: a.name.clone(),
                first: b.file.clone(),
                second: a.file.clone(),
            });
        }
    }
    Ok(())
}

/// The canonical form of `path`, whether or not it exists yet: the longest existing ancestor made
/// canonical (symbolic links and `..` resolved), the rest appended.
fn resolve(path: &Path) -> PathBuf {
    if let Ok(c) = path.canonicalize() {
        return c;
    }
    match (path.parent(), path.file_name()) {
        (Some(parent), Some(name)) => {
            let parent = if parent.as_os_str().is_empty() {
                Path::new(".")
            } else {
                parent
            };
            resolve(parent).join(name)
        }
        _ => std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp_dir(tag: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("ridecheck-outputs-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir.canonicalize().unwrap()
    }

    #[test]
    fn paths_resolve_through_dots_links_and_missing_parts() {
        let dir = temp_dir("resolve");
        std::fs::create_dir_all(dir.join("a/b")).unwrap();
        std::fs::write(dir.join("a/m.toml"), "").unwrap();
        assert_eq!(resolve(&dir.join("a/b/../m.toml")), dir.join("a/m.toml"));
        assert_eq!(resolve(&dir.join("a/new/x/r.json")), dir.join("a/new/x/r.json"));
        #[cfg(unix)]
        {
            std::os::unix::fs::symlink(dir.join("a"), dir.join("link")).unwrap();
            assert_eq!(resolve(&dir.join("link/m.toml")), dir.join("a/m.toml"));
            assert_eq!(resolve(&dir.join("link/b/report.md")), dir.join("a/b/report.md"));
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn only_an_earlier_json_document_may_be_replaced() {
        let dir = temp_dir("sniff");
        assert!(replaceable_json(&dir.join("missing.json")));
        for (text, replaceable) in [
            ("", true),
            ("  \n{\"a\": 1}", true),
            ("k_n_m = 1.0\n", false),
            ("[1]", false),
        ] {
            std::fs::write(dir.join("f"), text).unwrap();
            assert_eq!(replaceable_json(&dir.join("f")), replaceable, "{text:?}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_second_lock_on_a_folder_is_refused_and_leaves_nothing_in_it() {
        let dir = temp_dir("lock");
        let first = OutputLock::take(&dir).unwrap();
        let e = OutputLock::take(&dir).unwrap_err();
        assert!(matches!(e, OutputError::Busy { .. }), "{e}");
        assert!(e.to_string().contains("another validate run"), "{e}");
        drop(first);
        OutputLock::take(&dir).expect("released when dropped");
        #[cfg(unix)]
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
