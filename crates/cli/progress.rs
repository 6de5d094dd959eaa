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

/// Characters of the job label shown (scenario and job, e.g. `bump-front-right: unilateral twin`).
const LABEL: usize = 40;

impl Bar {
    /// A bar that draws only if stderr is a terminal.
    pub fn new() -> Bar {
        Bar {
            enabled: std::io::stderr().is_terminal(),
            last: Mutex::new(0),
        }
    }

    /// Shows `done` of `total` jobs, `label` the one just finished.
    pub fn update(&self, done: usize, total: usize, label: &str) {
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
            "\r[{}{}] {done}/{total} {:<LABEL$}",
            "#".repeat(filled),
            ".".repeat(WIDTH - filled),
            label.chars().take(LABEL).collect::<String>()
        );
        if done == total {
            let _ = write!(err, "\r{}\r", " ".repeat(WIDTH + LABEL + 12));
        }
        let _ = err.flush();
    }
}
