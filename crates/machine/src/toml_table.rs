//! A strict reader for TOML tables: every key must be known, present when required and valid,
//! and every error names the file, the key (with its table path) and the reason. A key that is
//! unknown but one typo away from a known one is named with it ("did you mean"), also when it
//! stands in for a missing required key ([`did_you_mean`]).

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// An input file that cannot be used. The message names the file, the key and the reason.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LoadError {
    /// The file cannot be read.
    #[error("{}: cannot read the file: {reason}", .file.display())]
    Io {
        /// The file.
        file: PathBuf,
        /// The operating system's reason.
        reason: String,
    },
    /// The file is not valid TOML.
    #[error("{}: not valid TOML: {}", .file.display(), .reason.trim_end())]
    Syntax {
        /// The file.
        file: PathBuf,
        /// The parser's message (with line and column).
        reason: String,
    },
    /// A key is unknown, missing, of the wrong type or has an impossible value.
    #[error("{}: key `{key}`: {reason}", .file.display())]
    Key {
        /// The file.
        file: PathBuf,
        /// The key, with its table path (`terrain.height_m`).
        key: String,
        /// Why it cannot be used.
        reason: String,
    },
    /// A line of a data file (a CSV road profile) cannot be used.
    #[error("{}: line {line}{}: {reason}", .file.display(), .column.map(|c| format!(", column {c}")).unwrap_or_default())]
    Line {
        /// The file.
        file: PathBuf,
        /// The line, from 1.
        line: usize,
        /// The field of the line, from 1 (None: the line as a whole).
        column: Option<usize>,
        /// Why it cannot be used.
        reason: String,
    },
}

impl From<ridecheck_files::ReadError> for LoadError {
    /// An input file refused by [`ridecheck_files::read_text`]: the same file and reason.
    fn from(e: ridecheck_files::ReadError) -> LoadError {
        LoadError::Io {
            file: e.file,
            reason: e.reason,
        }
    }
}

impl LoadError {
    /// The file the error is about.
    pub fn file(&self) -> &Path {
        match self {
            LoadError::Io { file, .. }
            | LoadError::Syntax { file, .. }
            | LoadError::Key { file, .. }
            | LoadError::Line { file, .. } => file,
        }
    }

    /// The key the error is about, if any.
    pub fn key(&self) -> Option<&str> {
        match self {
            LoadError::Key { key, .. } => Some(key),
            _ => None,
        }
    }
}

/// Edit distance of two names (optimal string alignment: an insertion, a deletion, a substitution
/// or a swap of two neighbours counts 1), ignoring case.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.to_lowercase().chars().collect();
    let b: Vec<char> = b.to_lowercase().chars().collect();
    // d[i][j]: distance of a[..i] and b[..j].
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut best = (d[i - 1][j] + 1).min(d[i][j - 1] + 1).min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = best;
        }
    }
    d[a.len()][b.len()]
}

/// Largest edit distance taken for a typo of a name of `len` characters: one edit for names of up
/// to 4 characters (`q` and `qd` are both keys), two beyond (`mass_kgs`, `duraton_s`, `k_nm`).
fn typo_distance(len: usize) -> usize {
    if len <= 4 { 1 } else { 2 }
}

/// The name of `known` nearest to `name` ([`edit_distance`]) if it is a typo away (the nearest and,
/// of equally near ones, the first in order), else `None`. `name` itself is never suggested.
pub fn did_you_mean<'a>(name: &str, known: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    known
        .into_iter()
        .filter(|k| *k != name)
        .map(|k| (edit_distance(name, k), k))
        .filter(|(d, k)| *d <= typo_distance(name.chars().count().min(k.chars().count())))
        .min_by_key(|(d, _)| *d)
        .map(|(_, k)| k)
}

/// ` (did you mean `x`?)` for a suggestion, nothing without one.
pub fn suggestion(nearest: Option<&str>) -> String {
    nearest.map(|k| format!(" (did you mean `{k}`?)")).unwrap_or_default()
}

/// Significant digits of a number in a message ([`show`]): enough to tell apart the values a file
/// writes by hand, few enough to stay readable.
pub const MESSAGE_DIGITS: usize = 6;

/// A number for messages, the one formatter of the workspace's input errors: rounded to
/// [`MESSAGE_DIGITS`] significant digits, then as written for ordinary magnitudes (`-1`, `0.002`,
/// `0.3` for 0.1 + 0.2), in exponent form beyond (`-6.19e236` and `1e-300`, not 237 or 300 digits).
pub fn show(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    // The shortest form of the value rounded to MESSAGE_DIGITS digits: `{:.5e}` rounds, the parse
    // gives the nearest f64, whose `{}` / `{:e}` drops the trailing zeros.
    let rounded: f64 = format!("{x:.*e}", MESSAGE_DIGITS - 1).parse().unwrap_or(x);
    if (1e-4..1e9).contains(&rounded.abs()) {
        format!("{rounded}")
    } else {
        format!("{rounded:e}")
    }
}

/// Reads a whole file as a TOML table (a regular file of at most
/// [`MAX_TOML_BYTES`](ridecheck_files::MAX_TOML_BYTES), [`ridecheck_files::read_text`]).
pub fn read_file(path: &Path) -> Result<TomlTable, LoadError> {
    let text = ridecheck_files::read_text(path, ridecheck_files::MAX_TOML_BYTES)?;
    parse(path, &text)
}

/// Parses TOML text that came from `path` (used in messages).
pub fn parse(path: &Path, text: &str) -> Result<TomlTable, LoadError> {
    let table: toml::Table = text.parse().map_err(|e: toml::de::Error| LoadError::Syntax {
        file: path.to_path_buf(),
        reason: e.to_string(),
    })?;
    Ok(TomlTable::new(path, String::new(), table))
}

/// One TOML table being read. Take keys with the typed getters, then call [`TomlTable::finish`],
/// which rejects the keys nobody asked for.
#[derive(Debug)]
pub struct TomlTable {
    file: PathBuf,
    prefix: String,
    table: toml::Table,
    used: BTreeSet<String>,
    /// Every key the reader of this table knows, when it says so ([`TomlTable::declare`]): such keys
    /// are never taken for a typo of a missing one.
    declared: BTreeSet<String>,
}

impl TomlTable {
    fn new(file: &Path, prefix: String, table: toml::Table) -> Self {
        TomlTable {
            file: file.to_path_buf(),
            prefix,
            table,
            used: BTreeSet::new(),
            declared: BTreeSet::new(),
        }
    }

    /// Declares every key the reader of this table knows (read or not): a missing required key is
    /// then never said to be misspelled as one of them.
    pub fn declare(&mut self, keys: &[&str]) {
        self.declared.extend(keys.iter().map(|k| k.to_string()));
    }

    /// The error of a missing required key, naming an unknown key of the table a typo away from it:
    /// "missing (a number is required); found unknown key `mass_kgs`: did you mean `mass_kg`?".
    fn missing(&self, key: &str, what: &str) -> LoadError {
        let stray = self
            .table
            .keys()
            .filter(|k| !self.used.contains(*k) && !self.declared.contains(*k))
            .filter(|k| did_you_mean(k, [key]).is_some())
            .min_by_key(|k| edit_distance(k, key));
        match stray {
            Some(k) => self.error(
                key,
                format!(
                    "missing ({what} is required); found unknown key `{}`: did you mean `{key}`?",
                    self.key_path(k)
                ),
            ),
            None => self.error(key, format!("missing ({what} is required)")),
        }
    }

    /// The file this table came from.
    pub fn file(&self) -> &Path {
        &self.file
    }

    /// The full name of `key` in this table (`terrain.height_m`).
    pub fn key_path(&self, key: &str) -> String {
        if self.prefix.is_empty() {
            key.to_string()
        } else {
            format!("{}.{key}", self.prefix)
        }
    }

    /// An error about `key` of this table.
    pub fn error(&self, key: &str, reason: impl Into<String>) -> LoadError {
        LoadError::Key {
            file: self.file.clone(),
            key: self.key_path(key),
            reason: reason.into(),
        }
    }

    /// Whether the table has `key` (does not mark it as read).
    pub fn has(&self, key: &str) -> bool {
        self.table.contains_key(key)
    }

    fn take(&mut self, key: &str) -> Option<toml::Value> {
        self.used.insert(key.to_string());
        self.table.get(key).cloned()
    }

    /// A required finite number (integers are accepted).
    pub fn f64(&mut self, key: &str) -> Result<f64, LoadError> {
        self.opt_f64(key)?.ok_or_else(|| self.missing(key, "a number"))
    }

    /// An optional finite number.
    pub fn opt_f64(&mut self, key: &str) -> Result<Option<f64>, LoadError> {
        let value = match self.take(key) {
            None => return Ok(None),
            Some(toml::Value::Float(x)) => x,
            Some(toml::Value::Integer(i)) => i as f64,
            Some(other) => {
                return Err(self.error(key, format!("expected a number, found {}", other.type_str())));
            }
        };
        if !value.is_finite() {
            return Err(self.error(key, format!("must be a finite number, found {value}")));
        }
        Ok(Some(value))
    }

    /// A required number that must be > 0.
    pub fn positive(&mut self, key: &str) -> Result<f64, LoadError> {
        let x = self.f64(key)?;
        if x <= 0.0 {
            return Err(self.error(key, format!("must be > 0, found {}", show(x))));
        }
        Ok(x)
    }

    /// A required number that must be >= 0.
    pub fn non_negative(&mut self, key: &str) -> Result<f64, LoadError> {
        let x = self.f64(key)?;
        if x < 0.0 {
            return Err(self.error(key, format!("must be >= 0, found {}", show(x))));
        }
        Ok(x)
    }

    /// An optional integer.
    pub fn opt_usize(&mut self, key: &str) -> Result<Option<usize>, LoadError> {
        match self.take(key) {
            None => Ok(None),
            Some(toml::Value::Integer(i)) if i >= 0 => Ok(Some(i as usize)),
            Some(toml::Value::Integer(i)) => Err(self.error(key, format!("must be >= 0, found {i}"))),
            Some(other) => Err(self.error(key, format!("expected an integer, found {}", other.type_str()))),
        }
    }

    /// An optional boolean.
    pub fn opt_bool(&mut self, key: &str) -> Result<Option<bool>, LoadError> {
        match self.take(key) {
            None => Ok(None),
            Some(toml::Value::Boolean(b)) => Ok(Some(b)),
            Some(other) => Err(self.error(key, format!("expected true or false, found {}", other.type_str()))),
        }
    }

    /// A required string.
    pub fn string(&mut self, key: &str) -> Result<String, LoadError> {
        self.opt_string(key)?.ok_or_else(|| self.missing(key, "a string"))
    }

    /// An optional string.
    pub fn opt_string(&mut self, key: &str) -> Result<Option<String>, LoadError> {
        match self.take(key) {
            None => Ok(None),
            Some(toml::Value::String(s)) => Ok(Some(s)),
            Some(other) => Err(self.error(key, format!("expected a string, found {}", other.type_str()))),
        }
    }

    /// A required string that must be one of `choices`.
    pub fn choice(&mut self, key: &str, choices: &[&str]) -> Result<String, LoadError> {
        let s = self.string(key)?;
        if choices.contains(&s.as_str()) {
            Ok(s)
        } else {
            Err(self.error(key, format!("`{s}` is not one of {}", choices.join(", "))))
        }
    }

    /// An optional list of numbers.
    pub fn opt_f64_list(&mut self, key: &str) -> Result<Option<Vec<f64>>, LoadError> {
        let items = match self.take(key) {
            None => return Ok(None),
            Some(toml::Value::Array(items)) => items,
            Some(other) => {
                return Err(self.error(key, format!("expected a list of numbers, found {}", other.type_str())));
            }
        };
        let mut out = Vec::with_capacity(items.len());
        for (i, item) in items.iter().enumerate() {
            let x = match item {
                toml::Value::Float(x) => *x,
                toml::Value::Integer(n) => *n as f64,
                other => {
                    return Err(self.error(key, format!("item {i}: expected a number, found {}", other.type_str())));
                }
            };
            if !x.is_finite() {
                return Err(self.error(key, format!("item {i}: must be finite, found {x}")));
            }
            out.push(x);
        }
        Ok(Some(out))
    }

    /// An optional list of strings.
    pub fn opt_string_list(&mut self, key: &str) -> Result<Option<Vec<String>>, LoadError> {
        let items = match self.take(key) {
            None => return Ok(None),
            Some(toml::Value::Array(items)) => items,
            Some(other) => {
                return Err(self.error(key, format!("expected a list of strings, found {}", other.type_str())));
            }
        };
        items
            .iter()
            .enumerate()
            .map(|(i, item)| match item {
                toml::Value::String(s) => Ok(s.clone()),
                other => Err(self.error(key, format!("item {i}: expected a string, found {}", other.type_str()))),
            })
            .collect::<Result<Vec<_>, _>>()
            .map(Some)
    }

    /// A required sub-table.
    pub fn table(&mut self, key: &str) -> Result<TomlTable, LoadError> {
        self.opt_table(key)?.ok_or_else(|| self.missing(key, "a table"))
    }

    /// An optional sub-table.
    pub fn opt_table(&mut self, key: &str) -> Result<Option<TomlTable>, LoadError> {
        match self.take(key) {
            None => Ok(None),
            Some(toml::Value::Table(t)) => Ok(Some(TomlTable::new(&self.file, self.key_path(key), t))),
            Some(other) => Err(self.error(key, format!("expected a table, found {}", other.type_str()))),
        }
    }

    /// An optional array of tables (`[[check]]`).
    pub fn opt_table_list(&mut self, key: &str) -> Result<Vec<TomlTable>, LoadError> {
        match self.take(key) {
            None => Ok(Vec::new()),
            Some(toml::Value::Array(items)) => items
                .into_iter()
                .enumerate()
                .map(|(i, item)| match item {
                    toml::Value::Table(t) => Ok(TomlTable::new(&self.file, format!("{}[{i}]", self.key_path(key)), t)),
                    other => Err(self.error(key, format!("item {i}: expected a table, found {}", other.type_str()))),
                })
                .collect(),
            Some(other) => Err(self.error(key, format!("expected an array of tables, found {}", other.type_str()))),
        }
    }

    /// The keys of this table, for tables whose keys are data (e.g. `[assumed]`). Marks all as read.
    pub fn keys(&mut self) -> Vec<String> {
        let keys: Vec<String> = self.table.keys().cloned().collect();
        self.used.extend(keys.iter().cloned());
        keys
    }

    /// Rejects every key that no getter asked for.
    pub fn finish(self) -> Result<(), LoadError> {
        if let Some(unknown) = self.table.keys().find(|k| !self.used.contains(*k)) {
            let mut known: Vec<&str> = self.used.union(&self.declared).map(String::as_str).collect();
            known.sort_unstable();
            known.dedup();
            let nearest = did_you_mean(unknown, known.iter().copied());
            return Err(self.error(
                unknown,
                format!(
                    "unknown key{} (known keys here: {})",
                    suggestion(nearest.map(|k| self.key_path(k)).as_deref()),
                    known.join(", ")
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn message_numbers_keep_six_significant_digits() {
        for (x, shown) in [
            (1e300, "1e300"),
            (1e-300, "1e-300"),
            (-6.1912345678e236, "-6.19123e236"),
            (0.1 + 0.2, "0.3"),
            (1234.56789, "1234.57"),
            (2.5e6, "2500000"),
            (-1.0, "-1"),
            (0.002, "0.002"),
            (0.0, "0"),
            (f64::INFINITY, "inf"),
            (999_999_999.7, "1e9"),
        ] {
            assert_eq!(show(x), shown, "{x:e}");
        }
    }

    #[test]
    fn unknown_missing_and_bad_keys_are_named() {
        let path = Path::new("x.toml");
        let mut t = parse(path, "a = 1\nb = \"s\"\n[sub]\nc = -1.0\nd = 2").unwrap();
        assert_eq!(t.f64("a").unwrap(), 1.0);
        let err = t.f64("b").unwrap_err();
        assert_eq!(err.key(), Some("b"));
        let err = t.f64("zz").unwrap_err();
        assert!(err.to_string().contains("`zz`: missing"), "{err}");
        let mut sub = t.table("sub").unwrap();
        let err = sub.positive("c").unwrap_err();
        assert_eq!(err.to_string(), "x.toml: key `sub.c`: must be > 0, found -1");
        let err = sub.finish().unwrap_err();
        assert_eq!(err.key(), Some("sub.d"));
        t.finish().unwrap();
    }

    #[test]
    fn messages_name_file_key_and_reason() {
        let file = PathBuf::from("dir/m.toml");
        let io = LoadError::Io {
            file: file.clone(),
            reason: "no such file".into(),
        };
        assert_eq!(io.to_string(), "dir/m.toml: cannot read the file: no such file");
        let syntax = LoadError::Syntax {
            file: file.clone(),
            reason: "expected a value\n".into(),
        };
        assert_eq!(syntax.to_string(), "dir/m.toml: not valid TOML: expected a value");
        let key = LoadError::Key {
            file,
            key: "terrain.height_m".into(),
            reason: "must be > 0".into(),
        };
        assert_eq!(key.to_string(), "dir/m.toml: key `terrain.height_m`: must be > 0");
        assert_eq!((key.key(), io.key()), (Some("terrain.height_m"), None));
        let line = LoadError::Line {
            file: PathBuf::from("road.csv"),
            line: 3,
            column: Some(2),
            reason: "`x` is not a number".into(),
        };
        assert_eq!(line.to_string(), "road.csv: line 3, column 2: `x` is not a number");
        assert_eq!(line.key(), None);
        let whole = LoadError::Line {
            file: PathBuf::from("road.csv"),
            line: 1,
            column: None,
            reason: "empty".into(),
        };
        assert_eq!(whole.to_string(), "road.csv: line 1: empty");
    }

    #[test]
    fn a_key_one_typo_away_is_suggested() {
        assert_eq!(edit_distance("mass_kgs", "mass_kg"), 1);
        assert_eq!(edit_distance("duraiton_s", "duration_s"), 1);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(did_you_mean("mass_kgs", ["k_n_m", "mass_kg"]), Some("mass_kg"));
        assert_eq!(did_you_mean("zzz", ["mass_kg"]), None);
        // Unknown key: named with the nearest known one.
        let mut t = parse(Path::new("x.toml"), "mass_kg = 1\nmas_kg2 = 2").unwrap();
        t.f64("mass_kg").unwrap();
        let err = t.finish().unwrap_err();
        assert!(
            err.to_string()
                .contains("key `mas_kg2`: unknown key (did you mean `mass_kg`?)"),
            "{err}"
        );
        // A missing required key with a near unknown one: both named.
        let mut t = parse(Path::new("x.toml"), "mass_kgs = 1\n[sub]\nc = 1").unwrap();
        let err = t.f64("mass_kg").unwrap_err();
        assert_eq!(
            err.to_string(),
            "x.toml: key `mass_kg`: missing (a number is required); found unknown key `mass_kgs`: did you mean `mass_kg`?"
        );
        // A declared key is never taken for a typo of a missing one.
        let mut t = parse(Path::new("x.toml"), "l2_m = 1").unwrap();
        t.declare(&["l1_m", "l2_m"]);
        let err = t.f64("l1_m").unwrap_err();
        assert!(!err.to_string().contains("did you mean"), "{err}");
    }

    #[test]
    fn syntax_error_names_the_file() {
        let err = parse(Path::new("bad.toml"), "a = = 1").unwrap_err();
        assert!(matches!(err, LoadError::Syntax { .. }));
        assert!(err.to_string().starts_with("bad.toml: not valid TOML"), "{err}");
    }
}
