//! The analytic trace on the twin's output grid: thinning to the output step and aligning the
//! samples of both models.

use ridecheck_machine::Trace;

use crate::run::RunError;

/// Keeps the samples of `analytic` at the times of `twin` (both start at 0 on grids of the same
/// step); fails when a twin sample has no analytic sample at its time. Returns both kept traces and
/// the indices of the twin samples kept.
pub(crate) fn align(
    analytic: &Trace,
    twin: &Trace,
    dt_s: f64,
    scenario: &str,
) -> Result<(Trace, Trace, Vec<usize>), RunError> {
    // Times agree to round-off of k * dt; a thousandth of a step is far from the next sample.
    let slack_s = 1e-3 * dt_s;
    let mut a = Trace {
        static_load_n: analytic.static_load_n,
        ..Trace::default()
    };
    let mut b = Trace {
        static_load_n: twin.static_load_n,
        ..Trace::default()
    };
    let mut kept = Vec::with_capacity(twin.len());
    for (j, &t) in twin.t_s.iter().enumerate() {
        let i = (t / dt_s).round() as usize;
        if i >= analytic.len() {
            break;
        }
        if (analytic.t_s[i] - t).abs() > slack_s {
            return Err(RunError::Grid {
                scenario: scenario.to_string(),
                reason: format!(
                    "twin sample at t = {t} s has no analytic sample (nearest {})",
                    analytic.t_s[i]
                ),
            });
        }
        push(&mut a, analytic, i);
        push(&mut b, twin, j);
        kept.push(j);
    }
    if a.len() < analytic.len().min(twin.len()).saturating_sub(1) || a.is_empty() {
        return Err(RunError::Grid {
            scenario: scenario.to_string(),
            reason: format!(
                "only {} of {} twin samples match the analytic grid",
                a.len(),
                twin.len()
            ),
        });
    }
    Ok((a, b, kept))
}

/// Every `every`-th sample of `trace`, from the first (what the analytic job keeps while stepping,
/// [`ridecheck_model::response::ExactStepper::run_every`]; the tests compare the two).
#[cfg(test)]
pub(crate) fn thin(trace: &Trace, every: usize) -> Trace {
    let mut out = Trace {
        static_load_n: trace.static_load_n,
        ..Trace::default()
    };
    for i in (0..trace.len()).step_by(every.max(1)) {
        push(&mut out, trace, i);
    }
    out
}

fn push(out: &mut Trace, from: &Trace, i: usize) {
    out.t_s.push(from.t_s[i]);
    out.q.push(from.q[i]);
    out.qd.push(from.qd[i]);
    out.qdd.push(from.qdd[i]);
    out.road_m.push(from.road_m[i]);
    out.deflection_m.push(from.deflection_m[i]);
    out.tire_force_n.push(from.tire_force_n[i]);
    out.seat_accel_m_s2.push(from.seat_accel_m_s2[i]);
    if let Some(w) = from.wheels.get(i) {
        out.wheels.push(*w);
    }
}

/// Keeps the elements of `v` at the indices `kept` (those past its end are dropped).
pub(crate) fn pick<T: Clone>(v: &mut Vec<T>, kept: &[usize]) {
    let old = std::mem::take(v);
    *v = kept.iter().filter_map(|&j| old.get(j).cloned()).collect();
}

#[cfg(test)]
mod tests {
    use super::*;
    use ridecheck_machine::{InitialState, Machine, Terrain};
    use ridecheck_model::{Variant, response};

    #[test]
    fn thinning_then_aligning_keeps_the_common_samples() {
        let m = Machine::paper_mmt45();
        let fine = response(
            &m,
            Variant::Derived,
            &Terrain::Flat,
            InitialState::PAPER_FIG2,
            0.1,
            1e-4,
        );
        let coarse = thin(&fine, 10);
        assert_eq!(coarse.len(), 101);
        // Thinned while stepping: the very same samples, without holding the fine trace.
        let streamed = ridecheck_model::try_response_every(
            &m,
            Variant::Derived,
            &Terrain::Flat,
            InitialState::PAPER_FIG2,
            0.1,
            1e-4,
            10,
        )
        .unwrap();
        assert_eq!(streamed, coarse);
        assert_eq!(coarse.q[3], fine.q[30]);
        // A twin trace one sample longer than the analytic one: the extra sample is dropped.
        let mut twin = coarse.clone();
        twin.t_s.push(0.101);
        for v in [&mut twin.q, &mut twin.qd, &mut twin.qdd] {
            v.push([0.0; 3]);
        }
        twin.road_m.push([0.0; 4]);
        twin.deflection_m.push([0.0; 4]);
        twin.tire_force_n.push([0.0; 4]);
        twin.seat_accel_m_s2.push([0.0; 3]);
        let (a, b, kept) = align(&coarse, &twin, 1e-3, "test").unwrap();
        assert_eq!((a.len(), b.len(), kept.len()), (101, 101, 101));
        // A twin on another grid is refused.
        let mut shifted = coarse.clone();
        shifted.t_s.iter_mut().for_each(|t| *t += 4e-4);
        assert!(matches!(
            align(&coarse, &shifted, 1e-3, "test"),
            Err(RunError::Grid { .. })
        ));
    }
}
