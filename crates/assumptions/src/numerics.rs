//! Numerics of the twin: the engine's own damping and the stability margin of its step.
//!
//! rapier's implicit motor adds a damper k h per tire (h = dt / substeps; see the twin crate), i.e. a
//! damping ratio p h / 2 in each mode. The twin compensates it by default (motor damping c - k h), so
//! the damping that remains beyond c is what the check holds against a fraction of c: zero when
//! compensated, k h when not, and the twin's floor [`MIN_IMPLICIT_DAMPING_N_S_M`] where c - k h
//! would go below it (c = 0). `value <= threshold` is the verdict.

use ridecheck_machine::Machine;
use ridecheck_model::{
    Matrices, Variant,
    modes::{modes, wheeled_undamped_modes},
    plant::WheeledMatrices,
};
use ridecheck_twin::TwinConfig;
use ridecheck_twin::numerics::{MIN_IMPLICIT_DAMPING_N_S_M, motor_damping_n_s_m, suspension_damping_n_s_m};

use crate::{Assumption, AssumptionKind, Thresholds};

/// `engine_damping` and `stability_margin` of the twin's settings on this machine; on a machine with
/// an axle suspension also `engine_damping` of the suspension joints (their implicit motor adds
/// k_s h to c_s as the tire's adds k h to c), and the stiffest mode is then taken over the body and
/// the wheel-hop modes of the 7-DOF model.
pub(crate) fn numerics(scenario: &str, m: &Machine, config: &TwinConfig, th: &Thresholds) -> Vec<Assumption> {
    let h_s = config.substep_s();
    let engine_n_s_m = m.k_n_m * h_s;
    // The damper the body feels is the motor's c_m plus the engine's k h; what exceeds c is the
    // residual (twin crate, `motor_damping_n_s_m`).
    let motor_n_s_m = motor_damping_n_s_m(m, config);
    let residual_n_s_m = (motor_n_s_m + engine_n_s_m - m.c_n_s_m).max(0.0);
    // The file's fraction of c, plus the floor the twin keeps by construction (a damping ratio of
    // ~2e-8 for the paper's machine), so that c = 0 compensated is not judged on a zero threshold.
    let allowed_n_s_m = th.limit(AssumptionKind::EngineDamping) * m.c_n_s_m + MIN_IMPLICIT_DAMPING_N_S_M;
    let max_p_h = th.limit(AssumptionKind::StabilityMargin);
    let fraction = if m.c_n_s_m > 0.0 {
        format!("{:.1}% of c = {} N s/m", 100.0 * engine_n_s_m / m.c_n_s_m, m.c_n_s_m)
    } else {
        "c = 0".into()
    };
    let p_max = match &m.suspension {
        Some(s) => {
            let (body, hop) = wheeled_undamped_modes(&WheeledMatrices::new(m, s));
            body.iter().chain(&hop).map(|md| md.p_rad_s).fold(0.0, f64::max)
        }
        None => modes(&Matrices::new(m, Variant::Derived))
            .undamped
            .iter()
            .map(|md| md.p_rad_s)
            .fold(0.0, f64::max),
    };
    let p_h = p_max * h_s;
    let mut out = vec![
        Assumption::judge(
            scenario.to_string(),
            AssumptionKind::EngineDamping,
            residual_n_s_m,
            allowed_n_s_m,
            format!(
                "damping beyond c per tire {residual_n_s_m:.3} N s/m (allowed {allowed_n_s_m:.3}); the implicit motor adds k h = {engine_n_s_m:.3} N s/m ({fraction}; damping ratio p h / 2 = {:.2e} in the stiffest mode), {}",
                p_h / 2.0,
                if config.compensate_damping {
                    format!("compensated: motor damping c - k h = {motor_n_s_m:.3} N s/m")
                } else {
                    "NOT compensated".to_string()
                }
            ),
        ),
        Assumption::judge(
            scenario.to_string(),
            AssumptionKind::StabilityMargin,
            p_h,
            max_p_h,
            format!(
                "p_max = {p_max:.2} rad/s, h = dt / substeps = {h_s:.3e} s: p_max h = {p_h:.4} ({:.0} substeps per period)",
                2.0 * std::f64::consts::PI / p_h
            ),
        ),
    ];
    if let Some(s) = &m.suspension {
        // The suspension joints: the same measure against c_s, the larger residual of the axles.
        let (residual_n_s_m, allowed_n_s_m, c_s, kh) = [s.front, s.rear]
            .iter()
            .map(|a| {
                let kh = a.k_s_n_m * h_s;
                let motor = suspension_damping_n_s_m(a.k_s_n_m, a.c_s_n_s_m, config);
                let residual = (motor + kh - a.c_s_n_s_m).max(0.0);
                let allowed = th.limit(AssumptionKind::EngineDamping) * a.c_s_n_s_m + MIN_IMPLICIT_DAMPING_N_S_M;
                (residual, allowed, a.c_s_n_s_m, kh)
            })
            .max_by(|x, y| (x.0 - x.1).total_cmp(&(y.0 - y.1)))
            .expect("two axles");
        out.insert(
            1,
            Assumption::judge(
                scenario.to_string(),
                AssumptionKind::EngineDamping,
                residual_n_s_m,
                allowed_n_s_m,
                format!(
                    "suspension joints: damping beyond c_s {residual_n_s_m:.3} N s/m (allowed {allowed_n_s_m:.3}); the implicit motor adds k_s h = {kh:.3} N s/m ({:.2}% of c_s = {c_s} N s/m), {}",
                    100.0 * kh / c_s.max(f64::MIN_POSITIVE),
                    if config.compensate_damping {
                        "compensated: motor damping c_s - k_s h"
                    } else {
                        "NOT compensated"
                    }
                ),
            ),
        );
    }
    out
}
