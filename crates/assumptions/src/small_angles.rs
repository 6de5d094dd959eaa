//! Small angles: eq. (2) has `x th1 + s l th2` where the rigid body has
//! `x sin th1 + s l sin th2 cos th1` (see [`ridecheck_machine::BodyPose::from_q`]), evaluated on the twin's
//! (exact) angles.

use ridecheck_machine::{Machine, Trace, Wheel};

use crate::{Assumption, AssumptionKind, Thresholds};

/// The largest corner-height linearization error over the largest corner excursion of the twin.
pub(crate) fn small_angles(scenario: &str, m: &Machine, twin: &Trace, th: &Thresholds) -> Assumption {
    let limit = th.limit(AssumptionKind::SmallAngles);
    let mut max_err_m: f64 = 0.0;
    let mut max_rise_m: f64 = 0.0;
    let (mut max_pitch, mut max_roll): (f64, f64) = (0.0, 0.0);
    for q in &twin.q {
        let (th1, th2) = (q[1], q[2]);
        max_pitch = max_pitch.max(th1.abs());
        max_roll = max_roll.max(th2.abs());
        for w in Wheel::ALL {
            let [_, x, sl] = m.corner_row(w);
            let linear = x * th1 + sl * th2;
            let exact = x * th1.sin() + sl * th2.sin() * th1.cos();
            max_err_m = max_err_m.max((linear - exact).abs());
            max_rise_m = max_rise_m.max((q[0] + linear).abs());
        }
    }
    let small = if max_rise_m > 0.0 { max_err_m / max_rise_m } else { 0.0 };
    Assumption {
        scenario: scenario.to_string(),
        assumption: AssumptionKind::SmallAngles,
        value: small,
        threshold: limit,
        holds: small <= limit,
        detail: format!(
            "largest pitch {max_pitch:.4e} rad ({:.3} deg), roll {max_roll:.4e} rad ({:.3} deg); corner height l th vs exact: {max_err_m:.3e} m of {max_rise_m:.3e} m",
            max_pitch.to_degrees(),
            max_roll.to_degrees()
        ),
    }
}
