//! A hand-written progress bar on stderr, drawn only when stderr is a terminal (quiet in CI and
//! when piped).

use std::io::{IsTerminal, Write};
use std::sync::Mutex;

/// Progress bar state.
pub struct Bar {
    enabled: bool,
    last: Mutex<usize>,
}

/// Width of the bar in characters.
const WIDTH: usize = 30;

impl Bar {
    /// A bar that draws only if stderr is a terminal.
    pub fn new() -> Bar {
        Bar {
            enabled: std::io::stderr().is_terminal(),
            last: Mutex::new(0),
        }
    }

    /// Shows `done` of `total` jobs, the last from `scenario`.
    pub fn update(&self, done: usize, total: usize, scenario: &str) {
        if !self.enabled || total == 0 {
            return;
        }
        let mut last = self.last.lock().expect("progress lock");
        if done < *last {
            return;
        }
        *last = done;
        let filled = WIDTH * done / total;
        let mut err = std::io::stderr().lock();
        let _ = write!(
            err,
            "\r[{}{}] {done}/{total} {:<28}",
            "#".repeat(filled),
            ".".repeat(WIDTH - filled),
            scenario.chars().take(28).collect::<String>()
        );
        if done == total {
            let _ = write!(err, "\r{}\r", " ".repeat(WIDTH + 40));
        }
        let _ = err.flush();
    }
}
