//! A strict reader for TOML tables: every key must be known, present when required and valid,
//! and every error names the file, the key (with its table path) and the reason.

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
}

impl LoadError {
    /// The file the error is about.
    pub fn file(&self) -> &Path {
        match self {
            LoadError::Io { file, .. } | LoadError::Syntax { file, .. } | LoadError::Key { file, .. } => file,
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

/// Reads a whole file as a TOML table.
pub fn read_file(path: &Path) -> Result<TomlTable, LoadError> {
    let text = std::fs::read_to_string(path).map_err(|e| LoadError::Io {
        file: path.to_path_buf(),
        reason: e.to_string(),
    })?;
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
}

impl TomlTable {
    fn new(file: &Path, prefix: String, table: toml::Table) -> Self {
        TomlTable {
            file: file.to_path_buf(),
            prefix,
            table,
            used: BTreeSet::new(),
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
        self.opt_f64(key)?
            .ok_or_else(|| self.error(key, "missing (a number is required)"))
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
            return Err(self.error(key, format!("must be > 0, found {x}")));
        }
        Ok(x)
    }

    /// A required number that must be >= 0.
    pub fn non_negative(&mut self, key: &str) -> Result<f64, LoadError> {
        let x = self.f64(key)?;
        if x < 0.0 {
            return Err(self.error(key, format!("must be >= 0, found {x}")));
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
        self.opt_string(key)?
            .ok_or_else(|| self.error(key, "missing (a string is required)"))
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
        self.opt_table(key)?
            .ok_or_else(|| self.error(key, "missing (a table is required)"))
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
            let mut known: Vec<&str> = self.used.iter().map(String::as_str).collect();
            known.sort_unstable();
            return Err(self.error(unknown, format!("unknown key (known keys here: {})", known.join(", "))));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
    }

    #[test]
    fn syntax_error_names_the_file() {
        let err = parse(Path::new("bad.toml"), "a = = 1").unwrap_err();
        assert!(matches!(err, LoadError::Syntax { .. }));
        assert!(err.to_string().starts_with("bad.toml: not valid TOML"), "{err}");
    }
}
