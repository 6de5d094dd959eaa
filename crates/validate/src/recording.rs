//! What a scenario's recording holds, handed to [`ridecheck_record::write_recording`]: each run with
//! its typed [`Series`] and, for a compared run, the analytic run of its case as its reference; the
//! sweep curves built from the report's typed rows.

use ridecheck_machine::{Coord, Model, Quantity, QuantityGroup, Series};
use ridecheck_record::{Bars, ModelRun, RecordingContent, Sweep};

use crate::ScenarioReport;
use crate::report::scenario_markdown;

/// The recording of one scenario: the time histories of both models (single runs and every case of
/// a multi-case scenario; a sweep records only its first twin run, beside the curves), the
/// heightfield, bars of the pulsations (analytic, twin, printed eq. 7) and the sweep curves.
pub fn content(r: &ScenarioReport) -> RecordingContent<'_> {
    let sc = &r.scenario;
    let sweep = sc.sweep.is_some();
    let picked: Vec<usize> = if sweep {
        // One pair of series is enough beside the sweep curves: the first twin run.
        r.results.iter().position(|c| c.twin.is_some()).into_iter().collect()
    } else {
        (0..r.results.len()).collect()
    };
    let mut runs = Vec::new();
    for &i in &picked {
        let c = &r.results[i];
        let case = c.case.case.as_deref();
        // The analytic run is the reference of the other runs of its case.
        let reference = runs.len();
        runs.push(ModelRun {
            series: Series::with_case(Model::Analytic, case),
            trace: &c.analytic,
            scene: None,
            reference: None,
        });
        if let Some(t) = &c.twin {
            runs.push(ModelRun {
                series: Series::with_case(Model::Twin, case),
                trace: &t.trace,
                scene: Some(&t.scene),
                reference: Some(reference),
            });
        }
        if let Some(u) = &c.unilateral {
            runs.push(ModelRun {
                series: Series::with_case(Model::Unilateral, case),
                trace: &u.trace,
                scene: Some(&u.scene),
                reference: Some(reference),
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
                Series::of(Model::Analytic),
                c.modes.damped.iter().map(|d| d.omega_n_rad_s).collect(),
            ),
            (
                Series::of(Model::PrintedEq7),
                c.printed_modes.undamped.iter().map(|u| u.p_rad_s).collect(),
            ),
        ];
        if let Some(Ok(m)) = &c.identified {
            series.insert(
                1,
                (Series::of(Model::Twin), m.iter().map(|m| m.omega_n_rad_s).collect()),
            );
        }
        bars.push(Bars {
            name: "pulsations_rad_s".to_string(),
            series,
            categories,
        });
    }
    let mut sweeps = Vec::new();
    if let Some(parameter) = sc.sweep.as_ref().map(|s| s.parameter) {
        // The swept quantities in report order; the sensitivities are derived from the sweep
        // (one value per mode, not a curve).
        let mut quantities: Vec<Quantity> = Vec::new();
        for row in r.rows.iter().filter(|row| row.parameter.is_some()) {
            let q = row.quantity;
            if q.group() != QuantityGroup::Sensitivity && !quantities.contains(&q) {
                quantities.push(q);
            }
        }
        for quantity in quantities {
            let points = |model: Model| -> Vec<(f64, f64)> {
                r.rows
                    .iter()
                    .filter(|row| row.quantity == quantity)
                    .filter_map(|row| {
                        let x = row.parameter.as_ref()?.1;
                        let y = match model {
                            Model::Twin => row.twin?,
                            _ => row.analytic,
                        };
                        Some((x, y))
                    })
                    .collect()
            };
            sweeps.push(Sweep {
                parameter,
                quantity,
                series: [Model::Analytic, Model::Twin]
                    .map(|m| (Series::of(m), points(m)))
                    .to_vec(),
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
        focus: sc.focus,
    }
}
