//! A check's verdict on a row: the one place a check passes or fails (never beside a value that is
//! not finite), and the spread a statistical check is judged against.

use crate::scenario::{CheckSpec, ErrorKind};

/// A check applied to a row.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    /// The error as the check measures it.
    pub error: f64,
    /// Relative or absolute.
    pub error_kind: ErrorKind,
    /// Largest error that passes.
    pub tolerance: f64,
    /// Why this tolerance.
    pub why: String,
    /// Whether the check passed: every value of the row finite and error <= tolerance
    /// ([`Verdict::judge`]).
    pub pass: bool,
    /// Why the check failed whatever its error (a value of the row that is not finite, an absolute
    /// tolerance a twin of 0 passes); `None` when it passed or its error exceeds the tolerance.
    pub fails_because: Option<String>,
    /// For a statistical check, the spread expected of the record it judges.
    pub spread: Option<Spread>,
}

/// What one random record of the twin may differ from the analytic model's expectation by chance:
/// the relative standard deviation of its estimate, a known relative bias, and what they come from.
#[derive(Debug, Clone, PartialEq)]
pub struct Spread {
    /// One standard deviation of twin / analytic - 1 expected of the record, 1.
    pub sigma: f64,
    /// The expected twin / analytic - 1 of a correct twin (the estimate's own bias), 1.
    pub bias: f64,
    /// How `sigma` and `bias` follow from the record (`B_s 0.402 Hz, T 52.6 s: 1/(2 sqrt(B_s T))`).
    pub basis: String,
}

impl Verdict {
    /// The one place a check's verdict is decided: `error <= tolerance`, and never a pass beside a
    /// value that is not finite (`values`: the row's analytic, twin and metric values). An infinite
    /// or NaN value compares in ways that prove nothing (inf - inf is NaN, which every `max` skips, so
    /// two infinite peaks can show an error of 0): such a check fails, and says why.
    ///
    /// An absolute check of a quantity that is not an error already (`metric` false) whose
    /// tolerance is at least |analytic| > 0 also fails: a twin of 0 would pass it, so it cannot tell
    /// the response from none (a check that the twin stays at a zero analytic value is kept).
    pub fn judge(
        error: f64,
        check: &CheckSpec,
        values: &[f64],
        analytic: f64,
        metric: bool,
        spread: Option<Spread>,
    ) -> Verdict {
        let fails_because = if let Some(v) = values.iter().chain([&error]).find(|v| !v.is_finite()) {
            Some(format!("a value of the row is not finite ({v}): nothing is compared"))
        } else if check.error == ErrorKind::Absolute && !metric && analytic != 0.0 && check.tolerance >= analytic.abs()
        {
            Some(format!(
                "the absolute tolerance is at least the analytic value's magnitude {}: a twin of 0 would pass, \
                 so the check cannot fail for a twin that measured nothing",
                crate::format::num(analytic.abs())
            ))
        } else {
            None
        };
        Verdict {
            error,
            error_kind: check.error,
            tolerance: check.tolerance,
            why: check.why.clone(),
            pass: fails_because.is_none() && error <= check.tolerance,
            fails_because,
            spread: if check.error == ErrorKind::Statistical {
                spread
            } else {
                None
            },
        }
    }

    /// Why a failed check failed, for the failure lines: `error 0.2 > tolerance 1e-2`, or the
    /// reason a check failed without exceeding its tolerance.
    pub fn failure(&self) -> String {
        match &self.fails_because {
            Some(reason) => format!(
                "error {}, tolerance {:e}: {reason}",
                crate::format::num(self.error),
                self.tolerance
            ),
            None => format!(
                "error {} > tolerance {:e}",
                crate::format::num(self.error),
                self.tolerance
            ),
        }
    }
}
