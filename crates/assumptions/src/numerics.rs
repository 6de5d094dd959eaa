//! Numerics of the twin: the engine's own damping and the stability margin of its step.
//!
//! rapier's implicit motor adds a damper k h per tire (h = dt / substeps; see the twin crate), i.e. a
//! damping ratio p h / 2 in each mode. The twin compensates it by default (then it holds whatever its
//! size); uncompensated, it must stay a small fraction of the tire's c.

use ridecheck_machine::Machine;
use ridecheck_model::{Matrices, Variant, modes};
use ridecheck_twin::TwinConfig;

use crate::{Assumption, AssumptionKind, Thresholds};

/// `engine_damping` and `stability_margin` of the twin's settings on this machine.
pub(crate) fn numerics(scenario: &str, m: &Machine, config: &TwinConfig, th: &Thresholds) -> [Assumption; 2] {
    let h_s = config.dt_s / config.substeps.max(1) as f64;
    let engine_n_s_m = m.k_n_m * h_s;
    let allowed_n_s_m = th.limit(AssumptionKind::EngineDamping) * m.c_n_s_m;
    let max_p_h = th.limit(AssumptionKind::StabilityMargin);
    let fraction = if m.c_n_s_m > 0.0 {
        format!("{:.1}% of c = {} N s/m", 100.0 * engine_n_s_m / m.c_n_s_m, m.c_n_s_m)
    } else {
        "c = 0".into()
    };
    let p_max = modes(&Matrices::new(m, Variant::Derived))
        .undamped
        .iter()
        .map(|md| md.p_rad_s)
        .fold(0.0, f64::max);
    let p_h = p_max * h_s;
    [
        Assumption {
            scenario: scenario.to_string(),
            assumption: AssumptionKind::EngineDamping,
            value: engine_n_s_m,
            threshold: allowed_n_s_m,
            holds: config.compensate_damping || engine_n_s_m <= allowed_n_s_m,
            detail: format!(
                "implicit motor adds k h = {engine_n_s_m:.3} N s/m per tire ({fraction}; damping ratio p h / 2 = {:.2e} in the stiffest mode), {}",
                p_h / 2.0,
                if config.compensate_damping {
                    "compensated (motor damping c - k h)"
                } else {
                    "NOT compensated"
                }
            ),
        },
        Assumption {
            scenario: scenario.to_string(),
            assumption: AssumptionKind::StabilityMargin,
            value: p_h,
            threshold: max_p_h,
            holds: p_h <= max_p_h,
            detail: format!(
                "p_max = {p_max:.2} rad/s, h = dt / substeps = {h_s:.3e} s: p_max h = {p_h:.4} ({:.0} substeps per period)",
                2.0 * std::f64::consts::PI / p_h
            ),
        },
    ]
}
