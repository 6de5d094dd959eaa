//! `[sweep]`: one run per value of a machine parameter (Fig. 3: tire stiffness, Fig. 4: tire
//! damping), with the twin at every value or at the listed ones.

use ridecheck_machine::toml_table::TomlTable;
use ridecheck_machine::{LoadError, MachineKey};
use ridecheck_record::SweepParameter;

use super::Sweep;

/// Sweep values are built as `from + i step`: a value of `twin_at` matches one of them within this
/// relative slack, a part per billion, far below any step of a sweep.
const SWEEP_VALUE_RELATIVE_SLACK: f64 = 1e-9;

/// `(to - from) / step` is a whole number up to round-off: a billionth of a step keeps `to` itself
/// among the values.
const STEP_COUNT_SLACK: f64 = 1e-9;

/// Most values a sweep may have: each is a run of the analytic model (and of the twin, at the
/// values of `twin_at`), held until the report. Fig. 3 and Fig. 4 have 11 and 5; the bound refuses a
/// mistyped step (1e-6 for 1e4 would ask for 1e11 runs) before any value is made.
pub const MAX_SWEEP_POINTS: usize = 10_000;

/// `[sweep]`, if any.
pub(super) fn read_sweep(t: &mut TomlTable) -> Result<Option<Sweep>, LoadError> {
    let Some(mut s) = t.opt_table("sweep")? else {
        return Ok(None);
    };
    s.declare(&["parameter", "values", "from", "to", "step", "twin_at"]);
    let parameter = read_parameter(&mut s)?;
    let (values, values_key) = read_values(&mut s)?;
    // The rule of the machine key (k > 0, c >= 0) bounds its sweep values.
    let rule = MachineKey::find(parameter.key()).expect("every sweep parameter is a numeric machine key");
    for &v in &values {
        if rule.check(v).is_err() {
            return Err(s.error("values", format!("impossible {parameter} = {v}")));
        }
    }
    let twin = read_twin_at(&mut s, &values)?;
    s.finish()?;
    Ok(Some(Sweep {
        parameter,
        values,
        values_key,
        twin,
    }))
}

/// `parameter`: the machine key of a [`SweepParameter`].
fn read_parameter(s: &mut TomlTable) -> Result<SweepParameter, LoadError> {
    let key = s.string("parameter")?;
    SweepParameter::from_key(&key).ok_or_else(|| {
        let known: Vec<&str> = SweepParameter::ALL.iter().map(|p| p.key()).collect();
        s.error("parameter", format!("`{key}` is not one of {}", known.join(", ")))
    })
}

/// `values`, or `from` / `to` / `step` (both ends included): at least one value, at most
/// [`MAX_SWEEP_POINTS`]. Returns the values and the key that gave them.
fn read_values(s: &mut TomlTable) -> Result<(Vec<f64>, &'static str), LoadError> {
    let (values, key) = match s.opt_f64_list("values")? {
        Some(v) => {
            if s.has("from") || s.has("to") || s.has("step") {
                return Err(s.error("values", "give either `values` or from / to / step, not both"));
            }
            if v.len() > MAX_SWEEP_POINTS {
                return Err(s.error(
                    "values",
                    format!(
                        "{} values, more than the limit {MAX_SWEEP_POINTS} (each is a run)",
                        v.len()
                    ),
                ));
            }
            (v, "values")
        }
        None => {
            let from = s.positive("from")?;
            let to = s.positive("to")?;
            let step = s.positive("step")?;
            if to < from {
                return Err(s.error("to", format!("must be >= from = {from}, found {to}")));
            }
            // Counted in f64 before any value is made: a tiny step must not allocate first.
            let count = ((to - from) / step + STEP_COUNT_SLACK).floor() + 1.0;
            if count.partial_cmp(&(MAX_SWEEP_POINTS as f64)).is_none_or(|o| o.is_gt()) {
                return Err(s.error(
                    "step",
                    format!(
                        "{step} from {from} to {to} gives {count:e} values, more than the limit {MAX_SWEEP_POINTS} (each is a run): \
                         use a step of at least {:.4e}",
                        (to - from) / (MAX_SWEEP_POINTS - 1) as f64
                    ),
                ));
            }
            let n = count as usize - 1;
            ((0..=n).map(|i| from + i as f64 * step).collect(), "step")
        }
    };
    if values.is_empty() {
        return Err(s.error("values", "must hold at least one value"));
    }
    // Two values within the slack that matches `twin_at` to a value are one point run twice.
    let same = |a: f64, b: f64| (a - b).abs() <= SWEEP_VALUE_RELATIVE_SLACK * a.abs().max(1.0);
    if let Some((i, v)) = values
        .iter()
        .enumerate()
        .find(|(i, v)| values[..*i].iter().any(|w| same(**v, *w)))
    {
        return Err(s.error(
            key,
            format!(
                "the value {v} is listed twice (entry {}): its point would run and count twice",
                i + 1
            ),
        ));
    }
    Ok((values, key))
}

/// `twin_at` (default every value): whether the twin runs at each value.
fn read_twin_at(s: &mut TomlTable, values: &[f64]) -> Result<Vec<bool>, LoadError> {
    let Some(at) = s.opt_f64_list("twin_at")? else {
        return Ok(vec![true; values.len()]);
    };
    let mut flags = vec![false; values.len()];
    for a in at {
        let near = |v: &f64| (v - a).abs() <= SWEEP_VALUE_RELATIVE_SLACK * v.abs().max(1.0);
        match values.iter().position(near) {
            Some(i) => flags[i] = true,
            None => return Err(s.error("twin_at", format!("{a} is not one of the sweep values"))),
        }
    }
    Ok(flags)
}
