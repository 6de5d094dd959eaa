//! Where the scenarios and the thresholds of a [`Request`](super::Request) come from: the scenario
//! files of a folder or named one by one (kept to the kind of machine `--machine` gives), and the
//! thresholds file found beside them.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use ridecheck_assumptions::{BUILT_IN_THRESHOLDS, Thresholds};
use ridecheck_machine::Machine;

use super::{Assumptions, EntryError, Scenarios};
use crate::scenario;

/// The scenarios folder of the repository, relative to its root (the command line's default).
pub const DEFAULT_SCENARIOS_DIR: &str = "validation/scenarios";

/// The name of the thresholds file looked up beside a scenarios folder (`<folder>/../assumptions.toml`).
pub const THRESHOLDS_FILE: &str = "assumptions.toml";

/// The scenario files of `source` (none for scenarios built in Rust): every file of the folder, or
/// each name looked up in the folder, else taken as a path. With `machine`, the files of a folder
/// written for the other kind of machine are left out (`note` names them) and a file named one by
/// one for the other kind is refused.
pub(super) fn scenario_files(
    source: &Scenarios,
    machine: Option<&Path>,
    note: &dyn Fn(&str),
) -> Result<Vec<PathBuf>, EntryError> {
    match source {
        Scenarios::Built(_) => Ok(Vec::new()),
        Scenarios::Folder(dir) => {
            if !dir.is_dir() {
                return Err(EntryError::MissingFolder(MissingFolder::of(dir)));
            }
            let files = scenario::list_dir(dir)?;
            if files.is_empty() {
                return Err(EntryError::NoScenarioFiles { dir: dir.clone() });
            }
            match machine {
                Some(path) => same_kind(files, path, note),
                None => Ok(files),
            }
        }
        Scenarios::Named { dir, names } => {
            let files = names
                .iter()
                .map(|s| named_file(dir, s))
                .collect::<Result<Vec<_>, _>>()?;
            // A machine file that cannot be read is left to the scenario loader, which names its key.
            if let Some(path) = machine
                && let Ok(given) = Machine::load(path)
            {
                let (_, other) = scenario::split_by_machine_kind(&files, &given)?;
                if let Some(f) = other.first() {
                    return Err(EntryError::OtherMachineKind {
                        machine: path.to_path_buf(),
                        suspended: given.suspension.is_some(),
                        scenario: f.clone(),
                    });
                }
            }
            Ok(files)
        }
    }
}

/// Every file of the folder on one machine: only the scenarios written for its kind of machine,
/// the others named in a note.
fn same_kind(files: Vec<PathBuf>, path: &Path, note: &dyn Fn(&str)) -> Result<Vec<PathBuf>, EntryError> {
    let machine = Machine::load(path)?;
    let (same, other) = scenario::split_by_machine_kind(&files, &machine)?;
    if !other.is_empty() {
        let names: Vec<String> = other
            .iter()
            .filter_map(|f| f.file_stem().map(|s| s.to_string_lossy().into_owned()))
            .collect();
        note(&format!(
            "--machine {}: skipping {} scenarios written for a machine {} an axle suspension: {}",
            path.display(),
            other.len(),
            if machine.suspension.is_some() {
                "without"
            } else {
                "with"
            },
            names.join(", ")
        ));
    }
    Ok(same)
}

/// The file of scenario `s`: `<dir>/<s>.toml`, else the path `s`.
fn named_file(dir: &Path, s: &str) -> Result<PathBuf, EntryError> {
    let by_name = dir.join(format!("{s}.toml"));
    let as_path = PathBuf::from(s);
    if by_name.is_file() {
        Ok(by_name)
    } else if as_path.is_file() {
        Ok(as_path)
    } else if !dir.is_dir() {
        Err(EntryError::NoScenario {
            name: s.to_string(),
            by_name: None,
            folder: Some(MissingFolder::of(dir)),
        })
    } else {
        Err(EntryError::NoScenario {
            name: s.to_string(),
            by_name: Some(by_name),
            folder: None,
        })
    }
}

/// A scenarios folder that is not there, with the working directory a relative path is read from
/// and what to do.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MissingFolder {
    /// The folder as given.
    pub dir: PathBuf,
    /// The working directory, for a relative folder (`?` when it cannot be read).
    pub working_dir: Option<String>,
}

impl MissingFolder {
    fn of(dir: &Path) -> MissingFolder {
        let cwd = std::env::current_dir().map_or_else(|_| "?".to_string(), |d| d.display().to_string());
        MissingFolder {
            dir: dir.to_path_buf(),
            working_dir: dir.is_relative().then_some(cwd),
        }
    }
}

impl std::fmt::Display for MissingFolder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let hint = if self.dir == Path::new(DEFAULT_SCENARIOS_DIR) {
            "run from the repository root or give --scenarios DIR"
        } else {
            "give --scenarios DIR of an existing folder"
        };
        write!(f, "the scenarios folder {} does not exist", self.dir.display())?;
        if let Some(cwd) = &self.working_dir {
            write!(f, " in the working directory {cwd}")?;
        }
        write!(f, " ({hint})")
    }
}

/// The thresholds of a run, with where they came from.
#[derive(Debug, Clone)]
pub struct FoundThresholds {
    /// The thresholds.
    pub thresholds: Arc<Thresholds>,
    /// The file read (an input of the run), `None` for thresholds given in Rust or built in.
    pub file: Option<PathBuf>,
    /// Where they came from, in words (for the report).
    pub said: String,
}

/// Thresholds of the assumption checks ([`Assumptions`]), with where they came from in words: the
/// file given (`--assumptions`); else `assumptions.toml` beside the folder of the scenario files
/// (`<folder>/../assumptions.toml`, as `validation/` holds `scenarios/` and the thresholds), so a
/// scenario given by path finds its own wherever the run starts; else the one beside the scenarios
/// folder `dir`; else the built-in thresholds (the repository's file as built), said so, unless
/// `strict`. Scenario files whose folders have different thresholds files are refused.
pub(super) fn thresholds(
    assumptions: &Assumptions,
    strict: bool,
    files: &[PathBuf],
    dir: Option<&Path>,
) -> Result<Option<FoundThresholds>, EntryError> {
    let found = |thresholds: Thresholds, file, said| {
        Ok(Some(FoundThresholds {
            thresholds: Arc::new(thresholds),
            file,
            said,
        }))
    };
    match assumptions {
        Assumptions::Skip => return Ok(None),
        Assumptions::Given(t) => {
            return Ok(Some(FoundThresholds {
                thresholds: Arc::clone(t),
                file: None,
                said: "given by the caller".to_string(),
            }));
        }
        Assumptions::File(p) => {
            return found(
                Thresholds::load(p)?,
                Some(p.clone()),
                format!("{} (--assumptions)", p.display()),
            );
        }
        Assumptions::Beside => {}
    }
    let beside = |dir: &Path| dir.join("..").join(THRESHOLDS_FILE);
    let mut seen: Vec<(PathBuf, PathBuf)> = Vec::new();
    for f in files {
        let candidate = beside(f.parent().unwrap_or(Path::new(".")));
        if candidate.is_file() {
            let resolved = candidate.canonicalize().unwrap_or_else(|_| candidate.clone());
            if !seen.iter().any(|(r, _)| *r == resolved) {
                seen.push((resolved, candidate));
            }
        }
    }
    if let [(_, a), (_, b), ..] = seen.as_slice() {
        return Err(EntryError::ThresholdsDiffer {
            first: a.clone(),
            second: b.clone(),
        });
    }
    if let Some((_, file)) = seen.pop() {
        let said = format!("{} (beside the scenario files' folder)", file.display());
        return found(Thresholds::load(&file)?, Some(file), said);
    }
    let default = dir.map(beside);
    if let (Some(default), Some(dir)) = (&default, dir)
        && default.is_file()
    {
        let said = format!("{} (beside --scenarios {})", default.display(), dir.display());
        return found(Thresholds::load(default)?, Some(default.clone()), said);
    }
    if strict {
        return Err(EntryError::NoThresholdsFile { default });
    }
    found(
        Thresholds::built_in(),
        None,
        format!(
            "built-in defaults, {BUILT_IN_THRESHOLDS} (no {THRESHOLDS_FILE} beside the scenario files' folder or --scenarios)"
        ),
    )
}
