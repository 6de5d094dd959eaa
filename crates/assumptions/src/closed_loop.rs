//! The closed loop: may the linear model's verdict on a controller be trusted? A law is run on the
//! linear model, the twin and the unilateral twin (tires that only push); three assumptions are
//! judged on what those runs measured, per law other than the passive reference:
//! - `control_prediction`: the unilateral twin's improvement of the seat's a_w (ISO 2631-1) over the
//!   passive machine against the one the linear model predicts ([`prediction_error`]);
//! - `closed_loop_bounded`: the largest suspension (or tire) travel over the passive machine's, on
//!   the twin and on the unilateral twin: a loop that runs away shows here;
//! - `actuator_saturation`: the share of control periods at the actuator's force limit on the
//!   unilateral twin (a saturated actuator is no longer the linear law that was designed).
//!
//! Like every check of this crate it runs nothing: the caller hands over the figures
//! ([`ClosedLoopLaw`]).

use crate::assumption::{Assumption, AssumptionKind};
use crate::thresholds::Thresholds;

/// What the runs of one control law measured, on the linear model, the twin and the unilateral twin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosedLoopLaw<'a> {
    /// The law's name (`skyhook`, `lqr`, ...).
    pub name: &'a str,
    /// 1 - a_w(law) / a_w(passive) on the linear model, the twin and the unilateral twin.
    pub aw_improvement: [f64; 3],
    /// The largest travel over the passive machine's on the same model (same order).
    pub travel_ratio: [f64; 3],
    /// The share of control periods at the force limit on the unilateral twin.
    pub saturated_share_unilateral: f64,
}

/// Index of the unilateral twin in the per-model arrays of [`ClosedLoopLaw`].
const UNILATERAL: usize = 2;

/// The `control_prediction` value: how far the unilateral twin's a_w improvement `unilateral` lies
/// from the one the linear model predicts, `linear`, relative to the prediction,
/// |I_lin - I_uni| / |I_lin|. A law the linear model says helps and the twin says hurts (or the
/// reverse) is more than 1 whatever the sizes, since |I_lin - I_uni| = |I_lin| + |I_uni| for
/// opposite signs; a prediction of exactly no change is 0 when the twin agrees, infinite when it
/// does not.
pub fn prediction_error(linear: f64, unilateral: f64) -> f64 {
    let diff = (linear - unilateral).abs();
    if diff == 0.0 {
        0.0
    } else if linear == 0.0 {
        f64::INFINITY
    } else {
        diff / linear.abs()
    }
}

/// Whether the linear model and the unilateral twin disagree on the sign of a law's a_w
/// improvement: one says it helps, the other that it hurts.
pub fn prediction_flips_sign(linear: f64, unilateral: f64) -> bool {
    linear * unilateral < 0.0
}

/// The three closed-loop assumptions of `law` (in the order `control_prediction`,
/// `closed_loop_bounded`, `actuator_saturation`), judged against `thresholds`; `label` names the
/// scenario (and case) they belong to.
pub fn check_closed_loop(label: &str, law: &ClosedLoopLaw<'_>, thresholds: &Thresholds) -> [Assumption; 3] {
    let u = UNILATERAL;
    let (lin, uni) = (law.aw_improvement[0], law.aw_improvement[u]);
    let error = prediction_error(lin, uni);
    let prediction = format!(
        "{}: seat a_w improvement over passive {:+.1} % on the linear model, {:+.1} % on the twin, {:+.1} % on the unilateral twin; the unilateral twin's differs from the prediction by {:.3} of it{}",
        law.name,
        100.0 * lin,
        100.0 * law.aw_improvement[1],
        100.0 * uni,
        error,
        if prediction_flips_sign(lin, uni) {
            if lin > 0.0 {
                " (SIGN FLIP: the linear model says the law helps, the unilateral twin that it hurts)"
            } else {
                " (SIGN FLIP: the linear model says the law hurts, the unilateral twin that it helps)"
            }
        } else {
            ""
        }
    );
    let bounded = format!(
        "{}: largest travel x{:.2} of the passive machine's on the twin, x{:.2} on the unilateral twin",
        law.name, law.travel_ratio[1], law.travel_ratio[u]
    );
    let saturation = format!(
        "{}: {:.1} % of the control periods at the force limit on the unilateral twin",
        law.name,
        100.0 * law.saturated_share_unilateral
    );
    [
        (AssumptionKind::ControlPrediction, error, prediction),
        (
            AssumptionKind::ClosedLoopBounded,
            law.travel_ratio[1].max(law.travel_ratio[u]),
            bounded,
        ),
        (
            AssumptionKind::ActuatorSaturation,
            law.saturated_share_unilateral,
            saturation,
        ),
    ]
    .map(|(kind, value, detail)| {
        Assumption::judge(
            format!("{label} {}", law.name),
            kind,
            value,
            thresholds.limit(kind),
            detail,
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sign_flip_is_an_error_above_one_and_no_change_agreed_is_none() {
        assert_eq!(prediction_error(0.2, 0.1), 0.5);
        assert!(prediction_error(0.2, -0.1) > 1.0 && prediction_flips_sign(0.2, -0.1));
        assert_eq!(prediction_error(0.0, 0.0), 0.0);
        assert_eq!(prediction_error(0.0, 0.1), f64::INFINITY);
        assert!(!prediction_flips_sign(0.2, 0.1));
    }

    #[test]
    fn each_verdict_takes_its_own_figure_against_its_own_limit() {
        let thresholds = Thresholds::built_in();
        let law = ClosedLoopLaw {
            name: "skyhook",
            aw_improvement: [0.3, 0.25, -0.1],
            travel_ratio: [1.0, 1.5, 2.5],
            saturated_share_unilateral: 0.04,
        };
        let [prediction, bounded, saturation] = check_closed_loop("sky", &law, &thresholds);
        assert_eq!(prediction.scenario, "sky skyhook");
        assert_eq!(prediction.assumption, AssumptionKind::ControlPrediction);
        assert!((prediction.value - 0.4 / 0.3).abs() < 1e-12 && prediction.detail.contains("SIGN FLIP"));
        assert!(!prediction.holds, "a sign flip is never a trusted prediction");
        assert_eq!(
            (bounded.assumption, bounded.value),
            (AssumptionKind::ClosedLoopBounded, 2.5)
        );
        assert_eq!(
            (saturation.assumption, saturation.value),
            (AssumptionKind::ActuatorSaturation, 0.04)
        );
        for a in [&prediction, &bounded, &saturation] {
            assert_eq!(a.threshold, thresholds.limit(a.assumption));
        }
    }
}
