//! How numbers and plain-text tables look: six significant digits, `-` for a missing value, columns
//! padded to their widest cell.

use std::fmt::Write as _;

/// Formats a number for tables: 6 significant digits, exponent form for very small or large values.
pub fn num(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".to_string();
    }
    let a = x.abs();
    if (1e-3..1e6).contains(&a) {
        let digits = 5 - a.log10().floor() as i32;
        format!("{:.*}", digits.max(0) as usize, x)
    } else {
        format!("{x:.4e}")
    }
}

/// `n` and the noun in its number: `1 check`, `0 checks`, `2 scenarios` (nouns whose plural adds
/// an `s`).
pub fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

/// [`num`], or `-` for no value.
pub(super) fn opt(x: Option<f64>) -> String {
    x.map_or_else(|| "-".to_string(), num)
}

/// `printed / derived`, or `-` when the derived value is zero.
pub(super) fn ratio(printed: f64, derived: f64) -> String {
    if derived != 0.0 {
        num(printed / derived)
    } else {
        "-".to_string()
    }
}

/// A plain-text table: each line indented by one space, columns left-aligned to their widest cell,
/// trailing blanks trimmed.
pub(super) fn pad_table(header: &[&str], rows: &[Vec<String>]) -> String {
    let n = header.len();
    let mut width: Vec<usize> = header.iter().map(|h| h.chars().count()).collect();
    for r in rows {
        for (i, c) in r.iter().enumerate().take(n) {
            width[i] = width[i].max(c.chars().count());
        }
    }
    let mut s = String::new();
    let line = |cells: &[String]| -> String {
        let mut l = String::from(" ");
        for (i, c) in cells.iter().enumerate() {
            let _ = write!(l, " {:<w$}", c, w = width[i]);
        }
        l.trim_end().to_string()
    };
    s.push_str(&line(&header.iter().map(|h| h.to_string()).collect::<Vec<_>>()));
    s.push('\n');
    for r in rows {
        s.push_str(&line(r));
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_six_digits() {
        assert_eq!(num(50.0), "50.0000");
        assert_eq!(num(0.016), "0.0160000");
        assert_eq!(num(2.5e6), "2.5000e6");
        assert_eq!(num(0.0), "0");
        assert_eq!(num(1.234567e-5), "1.2346e-5");
        assert_eq!(opt(None), "-");
        assert_eq!(ratio(1.0, 0.0), "-");
    }

    /// One of a thing is counted in the singular, any other number (none too) in the plural; the
    /// noun may be several words (the summaries count checks, scenarios, workers, temporary files).
    #[test]
    fn one_of_a_thing_is_counted_in_the_singular() {
        assert_eq!(count(1, "scenario"), "1 scenario");
        assert_eq!(count(1, "worker"), "1 worker");
        assert_eq!(count(0, "check"), "0 checks");
        assert_eq!(count(2, "scenario"), "2 scenarios");
        assert_eq!(count(21, "worker"), "21 workers");
        assert_eq!(count(1, "temporary file"), "1 temporary file");
        assert_eq!(count(3, "temporary file"), "3 temporary files");
    }

    #[test]
    fn tables_pad_columns_to_the_widest_cell() {
        let rows = vec![vec!["long cell".to_string(), "x".to_string()]];
        assert_eq!(pad_table(&["a", "b"], &rows), "  a         b\n  long cell x\n");
    }
}
