//! What a scenario's recording holds, handed to [`ridecheck_record::write_recording`].

use ridecheck_machine::{Coord, Quantity, QuantityGroup};
use ridecheck_record::{Bars, ModelRun, RecordingContent, Sweep};

use crate::ScenarioReport;
use crate::report::scenario_markdown;

/// Series labels of the runs of case `case` (the case name is appended for multi-case scenarios).
fn label(base: &str, case: Option<&str>) -> String {
    match case {
        Some(c) => format!("{base}_{c}"),
        None => base.to_string(),
    }
}

/// Owned labels the content borrows.
pub struct Labels(Vec<(String, String)>);

/// The labels of a report's runs (call first, keep alive while the content is used).
pub fn labels(r: &ScenarioReport) -> Labels {
    Labels(
        r.results
            .iter()
            .map(|c| {
                (
                    label("analytic", c.case.case.as_deref()),
                    label("twin", c.case.case.as_deref()),
                )
            })
            .collect(),
    )
}

/// The recording of one scenario: the time histories of both models (single runs and multi-case
/// scenarios; a sweep records its first and last twin run), the heightfield, bars of the
/// pulsations (analytic, twin, printed eq. 7) and the sweep curves.
pub fn content<'a>(r: &'a ScenarioReport, labels: &'a Labels) -> RecordingContent<'a> {
    let sc = &r.scenario;
    let mut runs = Vec::new();
    let sweep = sc.sweep.is_some();
    let twin_cases: Vec<usize> = (0..r.results.len()).filter(|&i| r.results[i].twin.is_some()).collect();
    let picked: Vec<usize> = if sweep {
        let mut v: Vec<usize> = twin_cases
            .first()
            .into_iter()
            .chain(twin_cases.last())
            .copied()
            .collect();
        v.dedup();
        // One pair of series is enough beside the sweep curves: the first twin run.
        v.truncate(1);
        v
    } else {
        (0..r.results.len()).collect()
    };
    for &i in &picked {
        let c = &r.results[i];
        runs.push(ModelRun {
            label: &labels.0[i].0,
            trace: &c.analytic,
            scene: None,
        });
        if let Some(t) = &c.twin {
            runs.push(ModelRun {
                label: &labels.0[i].1,
                trace: &t.trace,
                scene: Some(&t.scene),
            });
        }
        if let Some(u) = &c.unilateral {
            runs.push(ModelRun {
                label: "unilateral",
                trace: &u.trace,
                scene: Some(&u.scene),
            });
        }
    }
    let heightfield = r.results.iter().find_map(|c| c.twin.as_ref().map(|t| &t.heightfield));
    let mut bars = Vec::new();
    if sc.wants_modes() && !sweep {
        let c = &r.results[0];
        let categories: Vec<String> = Coord::ALL.iter().map(|c| c.name().to_string()).collect();
        let mut series = vec![
            (
                "analytic".to_string(),
                c.modes.damped.iter().map(|d| d.omega_n_rad_s).collect(),
            ),
            (
                "printed_eq7".to_string(),
                c.printed_modes.undamped.iter().map(|u| u.p_rad_s).collect(),
            ),
        ];
        if let Some(Ok(m)) = &c.identified {
            series.insert(1, ("twin".to_string(), m.iter().map(|m| m.omega_n_rad_s).collect()));
        }
        bars.push(Bars {
            name: "pulsations_rad_s".to_string(),
            series,
            categories,
        });
    }
    let mut sweeps = Vec::new();
    if let Some(s) = &sc.sweep {
        let mut quantities: Vec<Quantity> = Vec::new();
        for row in &r.rows {
            if row.parameter.is_some()
                && row.quantity.group() != QuantityGroup::Sensitivity
                && !quantities.contains(&row.quantity)
            {
                quantities.push(row.quantity);
            }
        }
        for q in quantities {
            let pts = |twin: bool| -> Vec<(f64, f64)> {
                r.rows
                    .iter()
                    .filter(|row| row.quantity == q)
                    .filter_map(|row| {
                        let x = row.parameter.as_ref()?.1;
                        let y = if twin { row.twin? } else { row.analytic };
                        Some((x, y))
                    })
                    .collect()
            };
            sweeps.push(Sweep {
                name: format!("{}_vs_{}", q.name(), s.parameter.key()),
                parameter: s.parameter.key().to_string(),
                quantity: q.name().to_string(),
                series: vec![("analytic".to_string(), pts(false)), ("twin".to_string(), pts(true))],
            });
        }
    }
    RecordingContent {
        scenario: &sc.name,
        machine: &r.results[0].case.machine,
        report_markdown: scenario_markdown(r),
        runs,
        heightfield,
        bars,
        sweeps,
        focus: sc.focus.name(),
    }
}
