//! Measured roads: a CSV file `x_m,left_m,right_m` (header required), one sample per line.
//!
//! The format, strictly:
//! - the first line that is not blank is the header, exactly `x_m,left_m,right_m` (spaces around a
//!   name are ignored);
//! - then one sample per line: three finite numbers, x along the road and the heights of the left
//!   (y > 0) and right (y < 0) tracks, m;
//! - blank lines are allowed anywhere; comments are not (a `#` line is an error, not skipped);
//! - x increases with a uniform spacing: every x lies within [`SPACING_TOLERANCE`] of a spacing of
//!   its place on the grid from the first x to the last (no resampling: a profile is linear between
//!   its samples, and a file that is not uniform is more likely a missing or doubled line than a
//!   different grid);
//! - at least 2 samples.
//!
//! The first sample becomes x = 0 (the caller places the profile). Errors name the file, the line and
//! the column (the field, from 1) and the reason ([`LoadError::Line`]).

use std::path::Path;

use crate::road::RoadProfile;
use crate::toml_table::{LoadError, show};

/// The header a profile file must start with.
pub const HEADER: [&str; 3] = ["x_m", "left_m", "right_m"];

/// How far an x may lie from its place on the uniform grid, as a fraction of the spacing: a millionth
/// of a spacing moves a height by at most a millionth of its change over one cell, far below any
/// measurement, while x written with 7 significant digits or more passes; a missing, doubled or
/// misplaced sample (off by a large part of a spacing) does not.
pub const SPACING_TOLERANCE: f64 = 1e-6;

/// Reads a profile file. Errors name the file, the line and the column.
/// Only a regular file of at most [`MAX_PROFILE_BYTES`](ridecheck_files::MAX_PROFILE_BYTES) is
/// read ([`ridecheck_files::read_text`]).
pub fn read_profile(path: &Path) -> Result<RoadProfile, LoadError> {
    let text = ridecheck_files::read_text(path, ridecheck_files::MAX_PROFILE_BYTES)?;
    parse_profile(path, &text)
}

/// Parses the text of a profile file that came from `path` (used in messages).
pub fn parse_profile(path: &Path, text: &str) -> Result<RoadProfile, LoadError> {
    let error = |line: usize, column: Option<usize>, reason: String| LoadError::Line {
        file: path.to_path_buf(),
        line,
        column,
        reason,
    };
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l))
        .filter(|(_, l)| !l.trim().is_empty());
    let Some((header_line, header)) = lines.next() else {
        return Err(error(
            1,
            None,
            format!("empty file: expected the header `{}`", HEADER.join(",")),
        ));
    };
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    if names != HEADER {
        let column = names
            .iter()
            .zip(HEADER)
            .position(|(n, h)| *n != h)
            .unwrap_or(names.len().min(HEADER.len()));
        return Err(error(
            header_line,
            Some(column + 1),
            format!(
                "the header must be exactly `{}`, found `{}`",
                HEADER.join(","),
                header.trim()
            ),
        ));
    }
    // (line, x, left, right) of each sample.
    let mut rows: Vec<(usize, f64, f64, f64)> = Vec::new();
    let mut last_line = header_line;
    for (line, content) in lines {
        last_line = line;
        if content.trim_start().starts_with('#') {
            return Err(error(
                line,
                Some(1),
                "comments are not allowed in a profile file (only blank lines)".to_string(),
            ));
        }
        let fields: Vec<&str> = content.split(',').map(str::trim).collect();
        if fields.len() != HEADER.len() {
            return Err(error(
                line,
                Some(fields.len().min(HEADER.len()) + 1),
                format!(
                    "expected {} fields ({}), found {}",
                    HEADER.len(),
                    HEADER.join(", "),
                    fields.len()
                ),
            ));
        }
        let mut values = [0.0; 3];
        for (column, (field, value)) in fields.iter().zip(values.iter_mut()).enumerate() {
            let x: f64 = field.parse().map_err(|_| {
                error(
                    line,
                    Some(column + 1),
                    format!("`{field}` is not a number ({})", HEADER[column]),
                )
            })?;
            if !x.is_finite() {
                return Err(error(
                    line,
                    Some(column + 1),
                    format!("{} must be finite, found `{field}`", HEADER[column]),
                ));
            }
            *value = x;
        }
        if let Some(&(_, previous, _, _)) = rows.last()
            && values[0] <= previous
        {
            return Err(error(
                line,
                Some(1),
                format!(
                    "x_m must increase from line to line: {} after {}",
                    show(values[0]),
                    show(previous)
                ),
            ));
        }
        rows.push((line, values[0], values[1], values[2]));
    }
    if rows.len() < 2 {
        return Err(error(
            last_line,
            None,
            format!("a profile needs at least 2 samples, found {}", rows.len()),
        ));
    }
    // Each gap against the first one, so that a missing or doubled line is named where it is (the
    // grid check below, on the mean spacing, would name the first sample the shift moves off it).
    // Twice the tolerance: a gap is the difference of two values, each off by up to it.
    let first_gap = rows[1].1 - rows[0].1;
    for pair in rows.windows(2) {
        let gap = pair[1].1 - pair[0].1;
        if (gap - first_gap).abs() > 2.0 * SPACING_TOLERANCE * first_gap {
            return Err(error(
                pair[1].0,
                Some(1),
                format!(
                    "the samples are not uniformly spaced: x_m = {} follows {} (a gap of {} m where the first gap is {} m: a missing, doubled or misplaced line?)",
                    show(pair[1].1),
                    show(pair[0].1),
                    show(gap),
                    show(first_gap)
                ),
            ));
        }
    }
    let (first_x, last_x) = (rows[0].1, rows[rows.len() - 1].1);
    let dx = (last_x - first_x) / (rows.len() - 1) as f64;
    for (i, &(line, x, _, _)) in rows.iter().enumerate() {
        let expected = first_x + i as f64 * dx;
        if (x - expected).abs() > SPACING_TOLERANCE * dx {
            return Err(error(
                line,
                Some(1),
                format!(
                    "the samples are not uniformly spaced: x_m = {} where the uniform spacing {} m from x_m = {} \
                     (first) to {} (last, {} samples) puts sample {} at {} (a missing, doubled or misplaced line?)",
                    show(x),
                    show(dx),
                    show(first_x),
                    show(last_x),
                    rows.len(),
                    i + 1,
                    show(expected)
                ),
            ));
        }
    }
    let left = rows.iter().map(|r| r.2).collect();
    let right = rows.iter().map(|r| r.3).collect();
    RoadProfile::new(0.0, dx, left, right).map_err(|reason| error(last_line, None, reason.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<RoadProfile, LoadError> {
        parse_profile(Path::new("road.csv"), text)
    }

    /// The (line, column) of an error, and its message.
    fn place(text: &str) -> (usize, Option<usize>, String) {
        match parse(text).unwrap_err() {
            e @ LoadError::Line { line, column, .. } => (line, column, e.to_string()),
            other => panic!("expected a line error, got {other}"),
        }
    }

    #[test]
    fn a_profile_is_read_and_starts_at_zero() {
        let p = parse("\u{feff}x_m,left_m,right_m\r\n10.0,0.1,0.2\r\n\r\n10.5, -0.1 ,0\r\n11.0,0,1e-3\n\n").unwrap();
        assert_eq!(p.x0_m, 0.0);
        assert_eq!(p.dx_m, 0.5);
        assert_eq!(p.left_m, vec![0.1, -0.1, 0.0]);
        assert_eq!(p.right_m, vec![0.2, 0.0, 1e-3]);
        // Decimal x that are not exact in binary pass the spacing check.
        let text: String = std::iter::once("x_m,left_m,right_m\n".to_string())
            .chain((0..1000).map(|i| format!("{},0,0\n", 0.01 * i as f64)))
            .collect();
        let p = parse(&text).unwrap();
        assert_eq!(p.samples(), 1000);
        const ROUNDING_M: f64 = 1e-12;
        assert!((p.dx_m - 0.01).abs() < ROUNDING_M);
    }

    #[test]
    fn every_error_names_line_and_column() {
        let (line, column, msg) = place("");
        assert_eq!((line, column), (1, None));
        assert!(msg.starts_with("road.csv: line 1: empty file"), "{msg}");
        let (line, column, msg) = place("\n\nx_m,left,right_m\n0,0,0\n");
        assert_eq!((line, column), (3, Some(2)));
        assert!(msg.contains("exactly `x_m,left_m,right_m`"), "{msg}");
        let (line, column, _) = place("x_m,left_m\n0,0\n");
        assert_eq!((line, column), (1, Some(3)));
        let (line, column, _) = place("x_m,left_m,right_m,extra\n");
        assert_eq!((line, column), (1, Some(4)));
        let (line, column, msg) = place("x_m,left_m,right_m\n0,0,0\n1,0\n");
        assert_eq!((line, column), (3, Some(3)));
        assert!(msg.contains("expected 3 fields"), "{msg}");
        let (line, column, _) = place("x_m,left_m,right_m\n0,0,0\n1,0,0,0\n");
        assert_eq!((line, column), (3, Some(4)));
        let (line, column, msg) = place("x_m,left_m,right_m\n0,0,0\n1,abc,0\n");
        assert_eq!((line, column), (3, Some(2)));
        assert!(msg.contains("`abc` is not a number (left_m)"), "{msg}");
        let (line, column, msg) = place("x_m,left_m,right_m\n0,0,0\n1,0,NaN\n");
        assert_eq!((line, column), (3, Some(3)));
        assert!(msg.contains("must be finite"), "{msg}");
        let (line, column, _) = place("x_m,left_m,right_m\n0,0,0\n1,0,inf\n");
        assert_eq!((line, column), (3, Some(3)));
        // A comment is refused, not skipped.
        let (line, column, msg) = place("x_m,left_m,right_m\n# measured 2024\n0,0,0\n1,0,0\n");
        assert_eq!((line, column), (2, Some(1)));
        assert!(msg.contains("comments are not allowed"), "{msg}");
        let (line, column, msg) = place("x_m,left_m,right_m\n0,0,0\n1,0,0\n1,0,0\n");
        assert_eq!((line, column), (4, Some(1)));
        assert!(msg.contains("must increase"), "{msg}");
        let (line, column, _) = place("x_m,left_m,right_m\n0,0,0\n-1,0,0\n");
        assert_eq!((line, column), (3, Some(1)));
        // A missing line: 0, 1, 3, 4 has a gap of 2 where the first is 1, named at the line after it.
        let (line, column, msg) = place("x_m,left_m,right_m\n0,0,0\n1,0,0\n3,0,0\n4,0,0\n");
        assert_eq!((line, column), (4, Some(1)));
        assert!(msg.contains("not uniformly spaced"), "{msg}");
        // Just beyond the tolerance: a sample 2 parts in a million of a spacing off makes the second
        // gap differ from the first by 4 parts in a million (the gap check names the line after it).
        let (line, _, _) = place("x_m,left_m,right_m\n0,0,0\n1.000002,0,0\n2,0,0\n");
        assert_eq!(line, 4);
        // Within it: half a part in a million.
        parse("x_m,left_m,right_m\n0,0,0\n1.0000005,0,0\n2,0,0\n").unwrap();
        let (line, column, msg) = place("x_m,left_m,right_m\n\n5,0.1,0.1\n\n");
        assert_eq!((line, column), (3, None));
        assert!(msg.contains("at least 2 samples, found 1"), "{msg}");
        let (line, _, msg) = place("x_m,left_m,right_m\n");
        assert_eq!(line, 1);
        assert!(msg.contains("found 0"), "{msg}");
    }

    #[test]
    fn a_missing_file_is_an_io_error() {
        let err = read_profile(Path::new("no-such-folder/road.csv")).unwrap_err();
        assert!(matches!(err, LoadError::Io { .. }), "{err}");
        assert!(
            err.to_string()
                .starts_with("no-such-folder/road.csv: cannot read the file"),
            "{err}"
        );
    }
}
