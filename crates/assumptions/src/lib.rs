//! `ridecheck_assumptions`: may the linear 3-DOF model of the paper be trusted for a given scenario?
//!
//! The twin is the instrument: its geometry is exact, its tires can be made to push only, and it can
//! be run again at a tenth of the input. Each check returns an [`Assumption`] (value, threshold,
//! holds) with the numbers behind the verdict. Thresholds come from `validation/assumptions.toml`
//! ([`Thresholds::load`]), each with its reason.
//!
//! The checks:
//! - [`lift_off`]: tires never pull the ground (lowest total force, intervals below zero);
//! - the unilateral twin ([`ridecheck_twin::TireModel::Unilateral`]) against the linear model;
//! - small angles: eq. (2) uses `l th` where the rigid body has `l sin th`;
//! - linearity: the twin at the scenario's amplitude against ten times its response at a tenth;
//! - decoupling: roll stays zero for left/right-symmetric inputs (paper, conclusion); heave-pitch
//!   coupling of the modes when l1 != l2;
//! - numerics: the engine's own damping k h (implicit joint motors) and the step's p_max h;
//! - the paper's coefficients: printed eq. (7) against the derivation from eq. (2)-(5).
//!
//! Scenario-level checks are in [`check_scenario`], machine-level ones in [`check_machine`].

#![deny(missing_docs)]

use std::path::Path;

use ridecheck_machine::toml_table::{self, LoadError, TomlTable};
use ridecheck_machine::{Coord, InitialState, Machine, Terrain, Trace, Track, Wheel};
use ridecheck_model::{Matrices, Variant, modes};
use ridecheck_twin::{TireModel, TwinConfig, TwinError, TwinRun};

/// What counts as "holds" for each check, with the reasons, from `validation/assumptions.toml`.
#[derive(Debug, Clone, PartialEq)]
pub struct Thresholds {
    /// Lowest allowed total tire force, N.
    pub min_total_force_n: f64,
    /// Largest relative difference of the linear model's peaks from the unilateral twin's.
    pub unilateral_max_relative_difference: f64,
    /// Largest corner-height linearization error over the largest corner excursion.
    pub small_angle_max_corner_error_over_peak: f64,
    /// Largest relative difference between the response and ten times the response to a tenth.
    pub linearity_max_relative_difference: f64,
    /// Largest roll allowed with symmetric inputs, rad.
    pub decoupling_max_roll_rad: f64,
    /// Largest kinetic-energy share of the other coordinate in the heave or pitch mode.
    pub decoupling_max_heave_pitch_share: f64,
    /// Largest engine damping k h as a fraction of c (uncompensated joints).
    pub numerics_max_engine_damping_fraction: f64,
    /// Largest p_max h.
    pub numerics_max_p_h: f64,
    /// Largest deviation of printed-eq.-7 pulsations from the derived ones (ratio - 1).
    pub paper_max_ratio_deviation: f64,
    /// (check, reason) for every threshold, as written in the file.
    pub reasons: Vec<(String, String)>,
}

impl Thresholds {
    /// Loads the thresholds file; every table and key is required, unknown keys are rejected.
    pub fn load(path: &Path) -> Result<Thresholds, LoadError> {
        let mut t = toml_table::read_file(path)?;
        let mut reasons = Vec::new();
        let mut why = |s: &mut TomlTable, key: &str, name: &str| -> Result<(), LoadError> {
            let reason = s.string(key)?;
            reasons.push((name.to_string(), reason));
            Ok(())
        };

        let mut s = t.table("tires_push_only")?;
        let min_total_force_n = s.f64("min_total_force_n")?;
        why(&mut s, "why", "tires_push_only")?;
        s.finish()?;

        let mut s = t.table("unilateral_twin")?;
        let unilateral_max_relative_difference = s.positive("max_relative_difference")?;
        why(&mut s, "why", "unilateral_twin")?;
        s.finish()?;

        let mut s = t.table("small_angles")?;
        let small_angle_max_corner_error_over_peak = s.positive("max_corner_error_over_peak")?;
        why(&mut s, "why", "small_angles")?;
        s.finish()?;

        let mut s = t.table("linearity")?;
        let linearity_max_relative_difference = s.positive("max_relative_difference")?;
        why(&mut s, "why", "linearity")?;
        s.finish()?;

        let mut s = t.table("decoupling")?;
        let decoupling_max_roll_rad = s.positive("max_roll_rad")?;
        why(&mut s, "why", "roll_decoupled")?;
        let decoupling_max_heave_pitch_share = s.positive("max_heave_pitch_share")?;
        why(&mut s, "why_share", "heave_pitch_coupling")?;
        s.finish()?;

        let mut s = t.table("numerics")?;
        let numerics_max_engine_damping_fraction = s.positive("max_engine_damping_fraction")?;
        why(&mut s, "why", "engine_damping")?;
        let numerics_max_p_h = s.positive("max_p_h")?;
        why(&mut s, "why_p_h", "stability_margin")?;
        s.finish()?;

        let mut s = t.table("paper_coefficients")?;
        let paper_max_ratio_deviation = s.positive("max_ratio_deviation")?;
        why(&mut s, "why", "paper_coefficients")?;
        s.finish()?;
        t.finish()?;

        Ok(Thresholds {
            min_total_force_n,
            unilateral_max_relative_difference,
            small_angle_max_corner_error_over_peak,
            linearity_max_relative_difference,
            decoupling_max_roll_rad,
            decoupling_max_heave_pitch_share,
            numerics_max_engine_damping_fraction,
            numerics_max_p_h,
            paper_max_ratio_deviation,
            reasons,
        })
    }

    /// The reason given for `check` in the file.
    pub fn reason(&self, check: &str) -> &str {
        self.reasons
            .iter()
            .find(|(c, _)| c == check)
            .map(|(_, r)| r.as_str())
            .unwrap_or("")
    }
}

/// One assumption's verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct Assumption {
    /// Scenario it was checked on (or `machine` for machine-level checks).
    pub scenario: String,
    /// Short name: `tires_push_only`, `unilateral_twin`, `small_angles`, `linearity`,
    /// `roll_decoupled`, `heave_pitch_coupling`, `engine_damping`, `stability_margin`,
    /// `paper_coefficients`.
    pub assumption: &'static str,
    /// The measured value.
    pub value: f64,
    /// The threshold it is held against (`holds` says in which direction).
    pub threshold: f64,
    /// Unit of value and threshold (`N`, `rad`, `1`, `N s/m`).
    pub unit: &'static str,
    /// Whether the assumption holds.
    pub holds: bool,
    /// The numbers behind the verdict, in words.
    pub detail: String,
}

/// Lift-off of one tire in a trace: where the linear tire would pull the ground.
#[derive(Debug, Clone, PartialEq)]
pub struct LiftOff {
    /// The wheel.
    pub wheel: Wheel,
    /// Lowest total force (static + dynamic), N.
    pub min_force_n: f64,
    /// When it occurs, s.
    pub t_min_s: f64,
    /// Intervals [start, end] in s where the total force is below `threshold_n`.
    pub intervals_s: Vec<(f64, f64)>,
}

/// Per tire: lowest total force and the intervals where it is below `threshold_n` (0 N: pulling).
pub fn lift_off(trace: &Trace, threshold_n: f64) -> [LiftOff; 4] {
    Wheel::ALL.map(|w| {
        let i = w.index();
        let mut min_force_n = f64::INFINITY;
        let mut t_min_s = 0.0;
        let mut intervals_s = Vec::new();
        let mut open: Option<f64> = None;
        for (k, f) in trace.tire_force_n.iter().enumerate() {
            let t = trace.t_s[k];
            if f[i] < min_force_n {
                min_force_n = f[i];
                t_min_s = t;
            }
            match (f[i] < threshold_n, open) {
                (true, None) => open = Some(t),
                (false, Some(start)) => {
                    intervals_s.push((start, trace.t_s[k - 1]));
                    open = None;
                }
                _ => {}
            }
        }
        if let (Some(start), Some(&end)) = (open, trace.t_s.last()) {
            intervals_s.push((start, end));
        }
        LiftOff {
            wheel: w,
            min_force_n,
            t_min_s,
            intervals_s,
        }
    })
}

/// What a scenario check needs: the scenario as run, and both models' traces of it.
#[derive(Debug, Clone, Copy)]
pub struct ScenarioRun<'a> {
    /// Scenario name.
    pub scenario: &'a str,
    /// The machine as run (overrides applied).
    pub machine: &'a Machine,
    /// The road.
    pub terrain: &'a Terrain,
    /// Initial state.
    pub initial: InitialState,
    /// Duration, s.
    pub duration_s: f64,
    /// The twin's settings as run.
    pub twin_config: &'a TwinConfig,
    /// The analytic (linear) model's trace.
    pub analytic: &'a Trace,
    /// The (linear) twin's trace.
    pub twin: &'a Trace,
}

/// Result of the scenario checks.
#[derive(Debug, Clone)]
pub struct ScenarioAssumptions {
    /// The verdicts.
    pub assumptions: Vec<Assumption>,
    /// Lift-off of the linear model's tires.
    pub lift_off: [LiftOff; 4],
    /// The unilateral twin's run, for scenarios with a road (for recordings).
    pub unilateral: Option<TwinRun>,
}

fn peak_abs(values: impl Iterator<Item = f64>) -> f64 {
    values.fold(0.0, |m, x| m.max(x.abs()))
}

/// Largest |q_i| and |z''| of a trace: (heave m, pitch rad, roll rad, accel m/s^2).
fn peaks(trace: &Trace) -> [f64; 4] {
    [
        peak_abs(trace.q.iter().map(|q| q[0])),
        peak_abs(trace.q.iter().map(|q| q[1])),
        peak_abs(trace.q.iter().map(|q| q[2])),
        peak_abs(trace.qdd.iter().map(|a| a[0])),
    ]
}

const PEAK_NAMES: [&str; 4] = ["heave", "pitch", "roll", "accel"];

/// A coordinate whose peak corner excursion is below this fraction of the largest coordinate's is
/// "not excited" for the linearity check: its relative error would divide round-off by round-off.
const NEGLIGIBLE_EXCURSION_FRACTION: f64 = 1e-3;

/// Lever arms that turn (z, th1, th2) into corner excursions, m: 1, max(l1, l2), l.
fn excursion_levers_m(m: &Machine) -> [f64; 3] {
    [1.0, m.l1_m.max(m.l2_m), m.half_track_m]
}

/// Whether the road and the initial state are left/right symmetric, so that roll must stay zero.
fn is_symmetric(terrain: &Terrain, initial: &InitialState) -> bool {
    let road = match terrain {
        Terrain::Flat => true,
        Terrain::Sinusoid { crest_angle_rad, .. } => *crest_angle_rad == 0.0,
        Terrain::Bump { track, .. } => *track == Track::Both,
    };
    road && initial.q[Coord::Roll.index()] == 0.0 && initial.qd[Coord::Roll.index()] == 0.0
}

/// The scenario-level checks: lift-off, unilateral twin, small angles, linearity, roll decoupling,
/// engine damping and stability margin of the step. Runs the twin again (unilateral; at a tenth of
/// the input) where the scenario has an input.
pub fn check_scenario(run: &ScenarioRun, th: &Thresholds) -> Result<ScenarioAssumptions, TwinError> {
    let name = run.scenario.to_string();
    let mut out = Vec::new();
    let has_road = !matches!(run.terrain, Terrain::Flat);

    // Tires never pull the ground: the linear model's lowest total force per tire.
    let lift = lift_off(run.analytic, th.min_total_force_n);
    let worst = lift
        .iter()
        .min_by(|a, b| a.min_force_n.total_cmp(&b.min_force_n))
        .expect("four tires");
    let lifted: Vec<String> = lift
        .iter()
        .filter(|l| !l.intervals_s.is_empty())
        .map(|l| {
            let spans: Vec<String> = l.intervals_s.iter().map(|(a, b)| format!("{a:.4}-{b:.4} s")).collect();
            format!(
                "{} (min {:.0} N at {:.4} s; {})",
                l.wheel.name(),
                l.min_force_n,
                l.t_min_s,
                spans.join(", ")
            )
        })
        .collect();
    out.push(Assumption {
        scenario: name.clone(),
        assumption: "tires_push_only",
        value: worst.min_force_n,
        threshold: th.min_total_force_n,
        unit: "N",
        holds: worst.min_force_n >= th.min_total_force_n,
        detail: if lifted.is_empty() {
            format!(
                "lowest total tire force {:.0} N ({}, {:.4} s); static loads {:.0} N",
                worst.min_force_n,
                worst.wheel.name(),
                worst.t_min_s,
                run.analytic.static_load_n[worst.wheel.index()]
            )
        } else {
            format!("linear tires pull the ground: {}", lifted.join("; "))
        },
    });

    // The unilateral twin against the linear model.
    let mut unilateral = None;
    if has_road {
        let config = TwinConfig {
            tires: TireModel::Unilateral,
            ..*run.twin_config
        };
        let uni = ridecheck_twin::simulate(run.machine, run.terrain, run.initial, run.duration_s, &config)?;
        let lin = peaks(run.analytic);
        let one = peaks(&uni.trace);
        // Coordinates compared as corner excursions; one that neither model excites (roll on a
        // symmetric road: round-off) is left out, as in the linearity check. Acceleration always counts.
        let lever_m = excursion_levers_m(run.machine);
        let largest_m = (0..3).map(|i| lin[i].max(one[i]) * lever_m[i]).fold(0.0, f64::max);
        let excited = |i: usize| i == 3 || lin[i].max(one[i]) * lever_m[i] >= NEGLIGIBLE_EXCURSION_FRACTION * largest_m;
        let rel: Vec<f64> = (0..4)
            .map(|i| if excited(i) { relative(lin[i], one[i]) } else { 0.0 })
            .collect();
        let (worst_i, worst_rel) = rel
            .iter()
            .copied()
            .enumerate()
            .fold((0, 0.0), |b, (i, r)| if r > b.1 { (i, r) } else { b });
        let min_uni_force = uni
            .trace
            .tire_force_n
            .iter()
            .flat_map(|f| f.iter().copied())
            .fold(f64::INFINITY, f64::min);
        let parts: Vec<String> = (0..4)
            .map(|i| {
                if excited(i) {
                    format!(
                        "{} linear {:.4e} vs unilateral {:.4e} ({:+.1}%)",
                        PEAK_NAMES[i],
                        lin[i],
                        one[i],
                        100.0 * rel[i]
                    )
                } else {
                    format!("{} not excited ({:.1e} vs {:.1e})", PEAK_NAMES[i], lin[i], one[i])
                }
            })
            .collect();
        out.push(Assumption {
            scenario: name.clone(),
            assumption: "unilateral_twin",
            value: worst_rel,
            threshold: th.unilateral_max_relative_difference,
            unit: "1",
            holds: worst_rel <= th.unilateral_max_relative_difference,
            detail: format!(
                "largest: {}; {}; unilateral twin's lowest tire force {:.0} N",
                PEAK_NAMES[worst_i],
                parts.join(", "),
                min_uni_force
            ),
        });
        unilateral = Some(uni);
    }

    // Small angles: eq. (2) has x th1 + s l th2 where the rigid body has x sin th1 + s l sin th2 cos th1
    // (see ridecheck_machine::BodyPose::from_q), evaluated on the twin's (exact) angles.
    let m = run.machine;
    let mut max_err_m: f64 = 0.0;
    let mut max_rise_m: f64 = 0.0;
    let (mut max_pitch, mut max_roll): (f64, f64) = (0.0, 0.0);
    for q in &run.twin.q {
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
    out.push(Assumption {
        scenario: name.clone(),
        assumption: "small_angles",
        value: small,
        threshold: th.small_angle_max_corner_error_over_peak,
        unit: "1",
        holds: small <= th.small_angle_max_corner_error_over_peak,
        detail: format!(
            "largest pitch {max_pitch:.4e} rad ({:.3} deg), roll {max_roll:.4e} rad ({:.3} deg); corner height l th vs exact: {max_err_m:.3e} m of {max_rise_m:.3e} m",
            max_pitch.to_degrees(),
            max_roll.to_degrees()
        ),
    });

    // Linearity: twin at the scenario's input against 10 x its response at a tenth of it.
    let has_initial = run.initial.q.iter().chain(run.initial.qd.iter()).any(|&x| x != 0.0);
    if has_road || has_initial {
        const SCALE: f64 = 0.1;
        let small_initial = InitialState {
            q: run.initial.q.map(|x| x * SCALE),
            qd: run.initial.qd.map(|x| x * SCALE),
        };
        let small_terrain = run.terrain.scaled(SCALE);
        let small_run = ridecheck_twin::simulate(m, &small_terrain, small_initial, run.duration_s, run.twin_config)?;
        let mut worst: (f64, &str) = (0.0, "heave");
        let n = run.twin.len().min(small_run.trace.len());
        // Each coordinate's peak as a corner excursion (z; max(l1, l2) th1; l th2), so coordinates
        // can be compared; one whose excursion is negligible against the largest (roll on a
        // symmetric road: round-off) has no meaningful relative error and is left out.
        let lever_m = excursion_levers_m(m);
        let peaks: Vec<f64> = Coord::ALL
            .iter()
            .map(|c| peak_abs(run.twin.q[..n].iter().map(|q| q[c.index()])))
            .collect();
        let largest_m = (0..3).map(|i| peaks[i] * lever_m[i]).fold(0.0, f64::max);
        let mut parts = Vec::new();
        for c in Coord::ALL {
            let i = c.index();
            if peaks[i] * lever_m[i] < NEGLIGIBLE_EXCURSION_FRACTION * largest_m || peaks[i] == 0.0 {
                parts.push(format!("{} not excited", c.name()));
                continue;
            }
            let err = peak_abs((0..n).map(|k| run.twin.q[k][i] - small_run.trace.q[k][i] / SCALE));
            let rel = err / peaks[i];
            parts.push(format!("{} {:.3e}", c.name(), rel));
            if rel > worst.0 {
                worst = (rel, c.name());
            }
        }
        out.push(Assumption {
            scenario: name.clone(),
            assumption: "linearity",
            value: worst.0,
            threshold: th.linearity_max_relative_difference,
            unit: "1",
            holds: worst.0 <= th.linearity_max_relative_difference,
            detail: format!(
                "max |q(A) - 10 q(A/10)| / max |q(A)| per coordinate: {} (largest: {})",
                parts.join(", "),
                worst.1
            ),
        });
    }

    // Roll decoupled (paper, conclusion): with symmetric inputs the twin's roll stays zero.
    if is_symmetric(run.terrain, &run.initial) {
        let roll = peak_abs(run.twin.q.iter().map(|q| q[Coord::Roll.index()]));
        out.push(Assumption {
            scenario: name.clone(),
            assumption: "roll_decoupled",
            value: roll,
            threshold: th.decoupling_max_roll_rad,
            unit: "rad",
            holds: roll <= th.decoupling_max_roll_rad,
            detail: format!("left/right-symmetric input: largest twin roll {roll:.3e} rad"),
        });
    }

    out.extend(numerics(&name, m, run.twin_config, th));
    Ok(ScenarioAssumptions {
        assumptions: out,
        lift_off: lift,
        unilateral,
    })
}

/// |a - b| / |b| (0 when both are 0).
fn relative(a: f64, b: f64) -> f64 {
    if b == 0.0 {
        if a == 0.0 { 0.0 } else { f64::INFINITY }
    } else {
        (a - b).abs() / b.abs()
    }
}

/// The engine's own damping and the stability margin of the twin's step.
///
/// rapier's implicit motor adds a damper k h per tire (h = dt / substeps; see the twin crate), i.e. a
/// damping ratio p h / 2 in each mode. The twin compensates it by default (then it holds whatever its
/// size); uncompensated, it must stay a small fraction of the tire's c.
fn numerics(scenario: &str, m: &Machine, config: &TwinConfig, th: &Thresholds) -> Vec<Assumption> {
    let h_s = config.dt_s / config.substeps.max(1) as f64;
    let engine_n_s_m = m.k_n_m * h_s;
    let allowed_n_s_m = th.numerics_max_engine_damping_fraction * m.c_n_s_m;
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
    vec![
        Assumption {
            scenario: scenario.to_string(),
            assumption: "engine_damping",
            value: engine_n_s_m,
            threshold: allowed_n_s_m,
            unit: "N s/m",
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
            assumption: "stability_margin",
            value: p_h,
            threshold: th.numerics_max_p_h,
            unit: "1",
            holds: p_h <= th.numerics_max_p_h,
            detail: format!(
                "p_max = {p_max:.2} rad/s, h = dt / substeps = {h_s:.3e} s: p_max h = {p_h:.4} ({:.0} substeps per period)",
                2.0 * std::f64::consts::PI / p_h
            ),
        },
    ]
}

/// Kinetic-energy share m_i phi_i^2 of each coordinate in a mass-normalized mode shape.
fn energy_shares(machine: &Machine, shape: [f64; 3]) -> [f64; 3] {
    let mass = [machine.mass_kg, machine.j1_pitch_kg_m2, machine.j2_roll_kg_m2];
    let e = [0, 1, 2].map(|i| mass[i] * shape[i] * shape[i]);
    let total: f64 = e.iter().sum();
    e.map(|x| if total > 0.0 { x / total } else { 0.0 })
}

/// The machine-level checks: heave-pitch coupling of the modes and the paper's printed coefficients.
pub fn check_machine(scenario: &str, machine: &Machine, th: &Thresholds) -> Vec<Assumption> {
    let derived = modes(&Matrices::new(machine, Variant::Derived));
    let printed = modes(&Matrices::new(machine, Variant::PrintedEq7));
    let mut out = Vec::new();

    let mut share: f64 = 0.0;
    let mut parts = Vec::new();
    for md in &derived.undamped {
        let s = energy_shares(machine, md.shape);
        let other = match md.label {
            Coord::Heave => s[Coord::Pitch.index()],
            Coord::Pitch => s[Coord::Heave.index()],
            Coord::Roll => continue,
        };
        share = share.max(other);
        parts.push(format!(
            "{} mode {:.3} rad/s: shape (z, th1, th2) = ({:.4}, {:.4}, {:.4}), energy share of the other coordinate {:.2e}",
            md.label.name(),
            md.p_rad_s,
            md.shape[0],
            md.shape[1],
            md.shape[2],
            other
        ));
    }
    out.push(Assumption {
        scenario: scenario.to_string(),
        assumption: "heave_pitch_coupling",
        value: share,
        threshold: th.decoupling_max_heave_pitch_share,
        unit: "1",
        holds: share <= th.decoupling_max_heave_pitch_share,
        detail: format!("l1 = {} m, l2 = {} m; {}", machine.l1_m, machine.l2_m, parts.join("; ")),
    });

    let mut worst: f64 = 0.0;
    let mut parts = Vec::new();
    for (d, p) in derived.undamped.iter().zip(printed.undamped.iter()) {
        let ratio = p.p_rad_s / d.p_rad_s;
        worst = worst.max((ratio - 1.0).abs());
        parts.push(format!(
            "{}: printed {:.3} / derived {:.3} = {:.4}",
            d.label.name(),
            p.p_rad_s,
            d.p_rad_s,
            ratio
        ));
    }
    out.push(Assumption {
        scenario: scenario.to_string(),
        assumption: "paper_coefficients",
        value: worst,
        threshold: th.paper_max_ratio_deviation,
        unit: "1",
        holds: worst <= th.paper_max_ratio_deviation,
        detail: format!(
            "eigenpulsations of the printed eq. (7) against eq. (2)-(5): {}",
            parts.join(", ")
        ),
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn trace_with_forces(forces: &[[f64; 4]]) -> Trace {
        let m = Machine::paper_mmt45();
        let mut t = Trace::with_capacity(&m, forces.len());
        for (i, f) in forces.iter().enumerate() {
            t.t_s.push(i as f64 * 0.1);
            t.q.push([0.0; 3]);
            t.qd.push([0.0; 3]);
            t.qdd.push([0.0; 3]);
            t.road_m.push([0.0; 4]);
            t.deflection_m.push([0.0; 4]);
            t.tire_force_n.push(*f);
        }
        t
    }

    #[test]
    fn lift_off_finds_intervals_and_minimum() {
        let t = trace_with_forces(&[
            [1.0; 4],
            [-1.0, 1.0, 1.0, 1.0],
            [-3.0, 1.0, 1.0, 1.0],
            [2.0; 4],
            [-0.5, 1.0, 1.0, 1.0],
        ]);
        let l = lift_off(&t, 0.0);
        assert_eq!(l[0].min_force_n, -3.0);
        assert!((l[0].t_min_s - 0.2).abs() < 1e-12);
        assert_eq!(l[0].intervals_s.len(), 2, "{:?}", l[0].intervals_s);
        assert!((l[0].intervals_s[0].0 - 0.1).abs() < 1e-12 && (l[0].intervals_s[0].1 - 0.2).abs() < 1e-12);
        assert!(l[1].intervals_s.is_empty());
        assert_eq!(l[1].min_force_n, 1.0);
    }

    #[test]
    fn symmetry_of_inputs() {
        let bump = |track| Terrain::Bump {
            height_m: 0.1,
            length_m: 1.0,
            start_x_m: 3.0,
            track,
        };
        assert!(is_symmetric(&bump(Track::Both), &InitialState::REST));
        assert!(!is_symmetric(&bump(Track::Right), &InitialState::REST));
        assert!(!is_symmetric(&Terrain::Flat, &InitialState::PAPER_FIG2));
    }
}
