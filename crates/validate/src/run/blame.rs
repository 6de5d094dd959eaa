//! Which input a refusal of the model names. The model's checks test derived quantities (the largest
//! entry of M^-1 K, the 1-norm of the step's exponential A h, the eigen decomposition), which every
//! key they are built from moves; the key named is the one that brings the check back in range
//! when set back to an ordinary value: the paper's MMT 45 for the body ([`Machine::paper_mmt45`]),
//! the assumed axle of `validation/machines/mmt45-axle-suspension.toml` for a suspension
//! ([`REFERENCE_AXLE`]), the twin's default step for the step. Of several such keys (or, when no
//! single one suffices, of all) the one furthest from its reference in orders of magnitude.

use ridecheck_machine::{
    AXLE_MATRIX_VALUES, Machine, NUMERIC_KEYS, REFERENCE_AXLE, SUSPENSION_AXLES, SUSPENSION_KEY_PATHS,
};
use ridecheck_twin::TwinConfig;

/// The input a refusal names.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Culprit {
    /// A machine key (`k_n_m`) or a suspension key with its tables (`suspension.front.k_s_n_m`),
    /// and its value.
    Machine(&'static str, f64),
    /// The time step of the run, s.
    Step(f64),
}

/// One input that may be blamed: the culprit it names, its distance from its reference (|ln| of the
/// ratio; infinite for a value that is not finite and > 0, 0 for a zero damping), and the inputs
/// with it set back to the reference.
struct Candidate {
    culprit: Culprit,
    distance: f64,
    restored: (Machine, f64),
}

/// |ln(value / reference)|: how many e-folds a value is from its reference.
fn distance(value: f64, reference: f64) -> f64 {
    if value == reference {
        0.0
    } else if value == 0.0 {
        // A zero damping is the undamped limit of the paper (Fig. 2), not an extreme value.
        0.0
    } else if value.is_finite() && value > 0.0 {
        (value / reference).ln().abs()
    } else {
        f64::INFINITY
    }
}

/// Every input of `machine` at step `dt_s` that differs from its reference, in the order of the
/// files (body keys, then the suspension's axle by axle, then the step).
fn candidates(machine: &Machine, dt_s: f64) -> Vec<Candidate> {
    let paper = Machine::paper_mmt45();
    let mut out = Vec::new();
    for key in NUMERIC_KEYS.iter().filter(|k| k.in_matrices) {
        let (value, reference) = ((key.get)(machine), (key.get)(&paper));
        if value != reference {
            let mut m = machine.clone();
            (key.set)(&mut m, reference);
            out.push(Candidate {
                culprit: Culprit::Machine(key.name, value),
                distance: distance(value, reference),
                restored: (m, dt_s),
            });
        }
    }
    if let Some(suspension) = &machine.suspension {
        for axle in SUSPENSION_AXLES {
            for (name, get, set) in AXLE_MATRIX_VALUES {
                let mut s = *suspension;
                let a = s.axle_mut(axle).expect("an axle of SUSPENSION_AXLES");
                let (value, reference) = (get(a), get(&REFERENCE_AXLE));
                if value == reference {
                    continue;
                }
                set(a, reference);
                let path = SUSPENSION_KEY_PATHS
                    .iter()
                    .find(|p| **p == format!("suspension.{axle}.{name}"))
                    .expect("every axle's key has a path");
                out.push(Candidate {
                    culprit: Culprit::Machine(path, value),
                    distance: distance(value, reference),
                    restored: (
                        Machine {
                            suspension: Some(s),
                            ..machine.clone()
                        },
                        dt_s,
                    ),
                });
            }
        }
    }
    let default_dt_s = TwinConfig::default().dt_s;
    if dt_s != default_dt_s {
        out.push(Candidate {
            culprit: Culprit::Step(dt_s),
            distance: distance(dt_s, default_dt_s),
            restored: (machine.clone(), default_dt_s),
        });
    }
    out
}

/// The input to name when `passes(machine, dt_s)` is false (module docs): of the inputs whose
/// reference value alone makes it pass, the furthest from its reference; when none does, the
/// furthest of all; when every input is at its reference, the first matrix key.
pub fn culprit(machine: &Machine, dt_s: f64, passes: &dyn Fn(&Machine, f64) -> bool) -> Culprit {
    let all = candidates(machine, dt_s);
    let furthest = |c: &[&Candidate]| {
        c.iter()
            .enumerate()
            // The first of equally distant ones (max_by keeps the last).
            .max_by(|(i, a), (j, b)| a.distance.total_cmp(&b.distance).then(j.cmp(i)))
            .map(|(_, c)| c.culprit)
    };
    let fixing: Vec<&Candidate> = all.iter().filter(|c| passes(&c.restored.0, c.restored.1)).collect();
    furthest(&fixing)
        .or_else(|| furthest(&all.iter().collect::<Vec<_>>()))
        .unwrap_or(Culprit::Machine(NUMERIC_KEYS[0].name, machine.mass_kg))
}

#[cfg(test)]
mod tests {
    use ridecheck_model::{Matrices, Variant, bounds::check_matrices, response::check_machine_step};

    use super::*;

    fn model_passes(m: &Machine, dt_s: f64) -> bool {
        check_matrices(&Matrices::new(m, Variant::Derived)).is_ok()
            && check_machine_step(m, Variant::Derived, dt_s).is_ok()
    }

    fn axle_machine() -> Machine {
        Machine {
            suspension: Some(ridecheck_machine::Suspension {
                front: REFERENCE_AXLE,
                rear: REFERENCE_AXLE,
            }),
            ..Machine::paper_mmt45()
        }
    }

    #[test]
    fn the_culprit_is_the_key_that_brings_the_check_back() {
        let dt = TwinConfig::default().dt_s;
        let m = Machine {
            mass_kg: 1e-300,
            k_n_m: 3e6,
            ..Machine::paper_mmt45()
        };
        assert_eq!(culprit(&m, dt, &model_passes), Culprit::Machine("mass_kg", 1e-300));
        let m = Machine {
            c_n_s_m: 1e300,
            ..Machine::paper_mmt45()
        };
        assert_eq!(culprit(&m, dt, &model_passes), Culprit::Machine("c_n_s_m", 1e300));
        // The suspension's keys, which the body's keys (all at the paper's values) cannot explain.
        for (axle, name, value) in [
            ("front", "k_s_n_m", 1e12),
            ("front", "m_u_kg", 1e-3),
            ("rear", "c_s_n_s_m", 1e300),
        ] {
            let mut m = axle_machine();
            let s = m.suspension.as_mut().unwrap();
            let a = s.axle_mut(axle).unwrap();
            let (_, _, set) = AXLE_MATRIX_VALUES.iter().find(|(n, ..)| *n == name).unwrap();
            set(a, value);
            assert!(!model_passes(&m, dt), "{axle}.{name} = {value:e} is refused");
            let path = format!("suspension.{axle}.{name}");
            match culprit(&m, dt, &model_passes) {
                Culprit::Machine(key, v) => assert_eq!((key, v), (path.as_str(), value)),
                other => panic!("{path}: {other:?}"),
            }
        }
        // A step far beyond the stiffest mode, on the paper's machine: the step.
        assert_eq!(
            culprit(&Machine::paper_mmt45(), 100.0, &model_passes),
            Culprit::Step(100.0)
        );
    }
}
