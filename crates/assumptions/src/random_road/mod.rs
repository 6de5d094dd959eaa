//! Sampled roads ([`ridecheck_machine::Terrain::Profile`]: ISO 8608 random roads, measured
//! profiles): does the linear model's permanent contact hold, and do its RMS figures match those of
//! the twin whose tires push only ([`crate::CheckRun::Unilateral`])?
//!
//! A random road is judged by statistics over the run, not by peaks (the peak of a random record
//! is an extreme value that changes with seed and length): `road_contact` is the largest share of
//! the run any unilateral tire spends off the road; `random_road_rms` the largest difference of the
//! RMS of z'', th1 and th2 (relative to the unilateral twin's) and of each tire's RMS dynamic load
//! coefficient (eq. 9 of the paper, DLC = F_d / G, taken as RMS over the run). Per tire the figures
//! are kept as [`ContactReport`]s; for sweeps over road classes and speeds [`contact_point`] makes
//! one [`ContactPoint`] per run and [`holds_up_to`] says up to where the linear model holds.
//!
//! Every statistic is taken over one window, [t0, T], the window of the frequency domain (after the
//! road's level lead, its fade-in and the settling of the slowest mode: `validate`'s
//! `spectral::window_start_s`), so that a share of time off the road and an RMS describe the
//! stationary ride the spectra describe, not the level start the machine stands on; the verdicts
//! name the window. Every statistic weights each sample by the time it stands for, half the interval to each
//! neighbour (the trapezoidal rule), so a share of time and an RMS do not depend on the sampling
//! being uniform. The RMS dynamic load coefficient is the RMS of F - G over G: the standard
//! deviation of the wheel load as a fraction of the static load, as measured dynamic wheel loads
//! are reported (Gyenes, Mitchell and Phillips, TRL, "Dynamic pavement loads and tests of
//! road-friendliness for heavy vehicle suspensions": typically 10-30% of the static load), the
//! mean of F - G being zero over a run about equilibrium.
//!
//! The `road_contact` limit of the thresholds file rests on dynamic loads being close to Gaussian
//! (Rys and Jaskula 2018, "Effect of pavement roughness and vehicle dynamic loads on decrease of
//! fatigue life of flexible pavements", TRA 2018: described by the static load and the DLC): a
//! Gaussian F - G of RMS s G falls below -G (a linear tire pulling) a share Phi(-1 / s) of the
//! time, 0.1% at s = 1 / 3.09 = 0.32 (standard normal distribution).

use ridecheck_machine::{Coord, Machine, RoadClass, Trace, Wheel};

use crate::peaks::{NEGLIGIBLE_EXCURSION_FRACTION, excursion_levers_m, relative};
use crate::{Assumption, AssumptionKind, Thresholds};

/// Contact and dynamic load of one tire: the linear model against the unilateral twin.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactReport {
    /// The wheel.
    pub wheel: Wheel,
    /// Share of the window the unilateral twin's tire is off the road (total force <= 0), 1: the
    /// samples weighted by the time each stands for (half the interval to each neighbour).
    pub off_road_share: f64,
    /// The linear model's RMS dynamic load coefficient, RMS(F - G) / G (eq. 9 over the run), 1.
    pub rms_dlc_linear: f64,
    /// The unilateral twin's RMS dynamic load coefficient, RMS(F - G) / G, 1.
    pub rms_dlc_unilateral: f64,
    /// The linear model's largest total tire force (static + dynamic), N.
    pub peak_force_linear_n: f64,
    /// The unilateral twin's largest total tire force, N.
    pub peak_force_unilateral_n: f64,
}

/// One run of a sweep over road classes and speeds, for [`holds_up_to`].
#[derive(Debug, Clone, PartialEq)]
pub struct ContactPoint {
    /// The road class of ISO 8608.
    pub class: RoadClass,
    /// The machine's speed, km/h.
    pub speed_km_h: f64,
    /// The `road_contact` value: the largest share of the window a unilateral tire is off the road, 1.
    pub off_road_share: f64,
    /// The `random_road_rms` value: the largest RMS difference, 1.
    pub rms_difference: f64,
    /// Whether both `road_contact` and `random_road_rms` hold.
    pub holds: bool,
}

/// The time each sample stands for, s: half the interval to each neighbour. Samples all at one
/// time (or a single sample) stand for 1 each, so that shares become shares of samples.
pub(crate) fn sample_weights_s(t_s: &[f64]) -> Vec<f64> {
    let n = t_s.len();
    let w: Vec<f64> = (0..n)
        .map(|k| {
            let before = if k > 0 { t_s[k] - t_s[k - 1] } else { 0.0 };
            let after = if k + 1 < n { t_s[k + 1] - t_s[k] } else { 0.0 };
            0.5 * (before + after)
        })
        .collect();
    if sum(w.iter().copied()) > 0.0 { w } else { vec![1.0; n] }
}

/// The sum of `values`, +0 for none (the standard sum of no floats is -0, which prints as "-0.00%").
fn sum(values: impl Iterator<Item = f64>) -> f64 {
    values.fold(0.0, |a, x| a + x)
}

/// The weighted share of the samples where `pred` holds (0 for no samples).
pub(crate) fn share(weights: &[f64], pred: impl Fn(usize) -> bool) -> f64 {
    let total = sum(weights.iter().copied());
    if total <= 0.0 {
        return 0.0;
    }
    sum(weights.iter().enumerate().filter(|&(k, _)| pred(k)).map(|(_, &w)| w)) / total
}

/// The weighted RMS of `values` (0 for no samples).
fn rms(weights: &[f64], values: impl Iterator<Item = f64>) -> f64 {
    let total = sum(weights.iter().copied());
    if total <= 0.0 {
        return 0.0;
    }
    (sum(weights.iter().zip(values).map(|(w, x)| w * x * x)) / total).sqrt()
}

/// `a / b` for a positive `b`; 0 for `a = 0` and infinite otherwise when `b` is not positive.
fn ratio(a: f64, b: f64) -> f64 {
    if b > 0.0 {
        a / b
    } else if a == 0.0 {
        0.0
    } else {
        f64::INFINITY
    }
}

/// The first sample of `t_s` at or after `from_s` (up to half a sample step early, the rounding of
/// a grid time).
pub(crate) fn window_index(t_s: &[f64], from_s: f64) -> usize {
    let half_step_s = if t_s.len() > 1 { 0.5 * (t_s[1] - t_s[0]) } else { 0.0 };
    t_s.partition_point(|&t| t < from_s - half_step_s)
        .min(t_s.len().saturating_sub(1))
}

/// Per tire of `trace` from sample `i0` on: (share of the window with total force <= `floor_n`
/// (`<` when `strict`), RMS dynamic load coefficient, largest total force N).
fn tire_figures(trace: &Trace, i0: usize, floor_n: f64, strict: bool) -> [(f64, f64, f64); 4] {
    let w = sample_weights_s(&trace.t_s[i0..]);
    let forces = &trace.tire_force_n[i0..];
    Wheel::ALL.map(|wheel| {
        let i = wheel.index();
        let f = |k: usize| forces[k][i];
        let off = share(&w, |k| if strict { f(k) < floor_n } else { f(k) <= floor_n });
        let g = trace.static_load_n[i];
        let dlc = ratio(rms(&w, forces.iter().map(|f| f[i] - g)), g);
        let peak = forces
            .iter()
            .map(|f| f[i])
            .fold(None, |m: Option<f64>, x| Some(m.map_or(x, |m| m.max(x))));
        (off, dlc, peak.unwrap_or(0.0))
    })
}

/// Names of the compared RMS figures of the motion, in the order of [`Comparison::motion`].
const MOTION_NAMES: [&str; 3] = ["z''", "th1", "th2"];

/// Everything the two checks and [`contact_point`] read: figures of the linear model (the
/// analytic trace) and of the unilateral twin.
struct Comparison {
    /// The window [t0, T] of every figure, s.
    window_s: (f64, f64),
    /// Per tire.
    contact: [ContactReport; 4],
    /// Share of the run each linear tire pulls the ground (total force < 0).
    pull_share_linear: [f64; 4],
    /// RMS of z'' (m/s^2), th1, th2 (rad): (linear, unilateral, compared: excited).
    motion: [(f64, f64, bool); 3],
}

impl Comparison {
    /// The figures of both traces over [`from_s`, end].
    fn new(machine: &Machine, analytic: &Trace, unilateral: &Trace, from_s: f64) -> Comparison {
        let i_lin = window_index(&analytic.t_s, from_s);
        let i_uni = window_index(&unilateral.t_s, from_s);
        // A tire of the unilateral twin is off the road when its force is not positive (the twin
        // records exactly 0 for a tire off the road); the linear one pulls when below 0.
        let uni = tire_figures(unilateral, i_uni, 0.0, false);
        let lin = tire_figures(analytic, i_lin, 0.0, true);
        let contact = Wheel::ALL.map(|w| {
            let i = w.index();
            ContactReport {
                wheel: w,
                off_road_share: uni[i].0,
                rms_dlc_linear: lin[i].1,
                rms_dlc_unilateral: uni[i].1,
                peak_force_linear_n: lin[i].2,
                peak_force_unilateral_n: uni[i].2,
            }
        });
        let rms_q = |t: &Trace, i0: usize| {
            let w = sample_weights_s(&t.t_s[i0..]);
            let q = |c: usize| rms(&w, t.q[i0..].iter().map(|q| q[c]));
            (
                [q(Coord::Heave.index()), q(Coord::Pitch.index()), q(Coord::Roll.index())],
                rms(&w, t.qdd[i0..].iter().map(|a| a[Coord::Heave.index()])),
            )
        };
        let (q_lin, a_lin) = rms_q(analytic, i_lin);
        let (q_uni, a_uni) = rms_q(unilateral, i_uni);
        // As in `unilateral_twin`: th1 and th2 as corner excursions, left out where neither model
        // excites them (roll on a symmetric road: round-off); z'' always counts.
        let lever_m = excursion_levers_m(machine);
        let excursion_m = |i: usize| q_lin[i].max(q_uni[i]) * lever_m[i];
        let largest_m = (0..3).map(excursion_m).fold(0.0, f64::max);
        let excited = |i: usize| excursion_m(i) > 0.0 && excursion_m(i) >= NEGLIGIBLE_EXCURSION_FRACTION * largest_m;
        Comparison {
            window_s: (
                analytic.t_s.get(i_lin).copied().unwrap_or(0.0),
                analytic.t_s.last().copied().unwrap_or(0.0),
            ),
            contact,
            pull_share_linear: lin.map(|t| t.0),
            motion: [
                (a_lin, a_uni, true),
                (q_lin[1], q_uni[1], excited(1)),
                (q_lin[2], q_uni[2], excited(2)),
            ],
        }
    }

    /// The largest share of the run a unilateral tire is off the road, and its tire.
    fn worst_off_road(&self) -> (f64, Wheel) {
        self.contact.iter().fold((0.0, Wheel::ALL[0]), |b, r| {
            if r.off_road_share > b.0 {
                (r.off_road_share, r.wheel)
            } else {
                b
            }
        })
    }

    /// The differences `random_road_rms` compares, with their names: z'', th1, th2 relative to the
    /// unilateral twin's RMS (0 when not excited), then each tire's |DLC_lin - DLC_uni|.
    fn differences(&self) -> Vec<(&'static str, f64)> {
        let motion = self
            .motion
            .iter()
            .zip(MOTION_NAMES)
            .map(|(&(lin, uni, on), name)| (name, if on { relative(lin, uni) } else { 0.0 }));
        let tires = self
            .contact
            .iter()
            .map(|r| (r.wheel.name(), (r.rms_dlc_linear - r.rms_dlc_unilateral).abs()));
        motion.chain(tires).collect()
    }

    /// The largest of [`Comparison::differences`] and its name.
    fn worst_difference(&self) -> (f64, &'static str) {
        self.differences().into_iter().fold(
            (0.0, MOTION_NAMES[0]),
            |b, (name, d)| if d > b.0 { (d, name) } else { b },
        )
    }
}

/// A share as a percentage: one decimal from 1% up, two below.
fn percent(share: f64) -> String {
    let p = 100.0 * share;
    if p.abs() >= 1.0 {
        format!("{p:.1}%")
    } else {
        format!("{p:.2}%")
    }
}

/// `road_contact` and `random_road_rms` on a random road over the window [`from_s`, end], and the
/// per-tire figures.
pub(crate) fn random_road_checks(
    scenario: &str,
    machine: &Machine,
    analytic: &Trace,
    unilateral: &Trace,
    from_s: f64,
    th: &Thresholds,
) -> (Assumption, Assumption, [ContactReport; 4]) {
    let cmp = Comparison::new(machine, analytic, unilateral, from_s);
    let window = format!("window {:.2}-{:.2} s", cmp.window_s.0, cmp.window_s.1);
    let (share_off, wheel) = cmp.worst_off_road();
    let limit = th.limit(AssumptionKind::RoadContact);
    let tires: Vec<String> = cmp
        .contact
        .iter()
        .map(|r| {
            let i = r.wheel.index();
            format!(
                "{} off the road {} of the window (linear model pulls {}), RMS DLC linear {:.4} vs unilateral {:.4} ({:+.4}), peak force linear {:.0} N vs unilateral {:.0} N ({:+.1}%)",
                r.wheel.name(),
                percent(r.off_road_share),
                percent(cmp.pull_share_linear[i]),
                r.rms_dlc_linear,
                r.rms_dlc_unilateral,
                r.rms_dlc_linear - r.rms_dlc_unilateral,
                r.peak_force_linear_n,
                r.peak_force_unilateral_n,
                100.0 * ratio(r.peak_force_linear_n - r.peak_force_unilateral_n, r.peak_force_unilateral_n)
            )
        })
        .collect();
    let contact = Assumption::judge(
        scenario.to_string(),
        AssumptionKind::RoadContact,
        share_off,
        limit,
        format!(
            "largest: {}; {window}; unilateral twin, shares of the window weighted by the time each sample stands for: {}",
            wheel.name(),
            tires.join("; ")
        ),
    );
    let (worst, worst_name) = cmp.worst_difference();
    let limit = th.limit(AssumptionKind::RandomRoadRms);
    let mut parts: Vec<String> = cmp
        .motion
        .iter()
        .zip(MOTION_NAMES)
        .map(|(&(lin, uni, on), name)| {
            if on {
                format!(
                    "RMS {name} linear {lin:.4e} vs unilateral {uni:.4e} ({:+.1}%)",
                    100.0 * ratio(lin - uni, uni)
                )
            } else {
                format!("{name} not excited ({lin:.1e} vs {uni:.1e})")
            }
        })
        .collect();
    parts.extend(cmp.contact.iter().map(|r| {
        format!(
            "{} RMS DLC {:.4} vs {:.4} ({:+.4} of the static load)",
            r.wheel.name(),
            r.rms_dlc_linear,
            r.rms_dlc_unilateral,
            r.rms_dlc_linear - r.rms_dlc_unilateral
        )
    }));
    let rms_verdict = Assumption::judge(
        scenario.to_string(),
        AssumptionKind::RandomRoadRms,
        worst,
        limit,
        format!(
            "largest: {worst_name}; {window}; {} (motion relative to the unilateral twin's RMS, tires as the difference of the RMS dynamic load coefficients)",
            parts.join(", ")
        ),
    );
    (contact, rms_verdict, cmp.contact)
}

/// One point of a sweep over road classes and speeds: the `road_contact` and `random_road_rms`
/// values of a run on a random road over the window [`from_s`, end], from the linear model's
/// (analytic) trace and the unilateral twin's, and whether both hold under `th`. The speed is the
/// machine's.
pub fn contact_point(
    class: RoadClass,
    machine: &Machine,
    analytic: &Trace,
    unilateral: &Trace,
    from_s: f64,
    th: &Thresholds,
) -> ContactPoint {
    let cmp = Comparison::new(machine, analytic, unilateral, from_s);
    let off_road_share = cmp.worst_off_road().0;
    let rms_difference = cmp.worst_difference().0;
    ContactPoint {
        class,
        speed_km_h: machine.speed_m_s * KM_H_PER_M_S,
        off_road_share,
        rms_difference,
        holds: AssumptionKind::RoadContact
            .holds_if()
            .admits(off_road_share, th.limit(AssumptionKind::RoadContact))
            && AssumptionKind::RandomRoadRms
                .holds_if()
                .admits(rms_difference, th.limit(AssumptionKind::RandomRoadRms)),
    }
}

/// km/h in one m/s (3600 s/h over 1000 m/km).
const KM_H_PER_M_S: f64 = 3.6;

/// Speeds closer than this are one speed of a sweep, km/h: speeds converted from m/s differ by
/// round-off only (1e-6 km/h is far below any step a sweep takes).
const SAME_SPEED_KM_H: f64 = 1e-6;

/// A speed for the sentence: whole km/h without decimals, else one decimal.
fn km_h(v: f64) -> String {
    if (v - v.round()).abs() < SAME_SPEED_KM_H {
        format!("{:.0} km/h", v.round())
    } else {
        format!("{v:.1} km/h")
    }
}

/// Why a point fails, in words.
fn why(p: &ContactPoint) -> String {
    format!(
        "{} of the time off the road, RMS difference {}",
        percent(p.off_road_share),
        percent(p.rms_difference)
    )
}

/// Up to where the linear model holds over a sweep of road classes and speeds, as one sentence:
/// for each speed the highest class (in A..H order) up to which every class swept holds, with the
/// first class that fails; for each class the highest speed up to which every speed swept holds,
/// with the first speed that fails. A class and speed swept more than once (several seeds) holds
/// only if every run of it holds; the failing run named is the one longest off the road. The part
/// by speed is left out when one class was swept at several speeds, the part by class when one
/// speed was swept.
///
/// For example: "the linear model holds up to class B at 20 km/h (class C: 3.2% of the time off
/// the road, RMS difference 1.1%), at no class at 40 km/h (class A: ...); at class A up to 20 km/h
/// (40 km/h: ...), ...".
pub fn holds_up_to(points: &[ContactPoint]) -> String {
    if points.is_empty() {
        return "no road class and speed was swept".to_string();
    }
    // A to H: the order of the enum.
    let mut classes: Vec<RoadClass> = points.iter().map(|p| p.class).collect();
    classes.sort();
    classes.dedup();
    let mut speeds: Vec<f64> = points.iter().map(|p| p.speed_km_h).collect();
    speeds.sort_by(f64::total_cmp);
    speeds.dedup_by(|b, a| (*b - *a).abs() < SAME_SPEED_KM_H);
    // The run that decides a class and speed: a failing one first, then the longest off the road.
    let cell = |class: RoadClass, v: f64| {
        points
            .iter()
            .filter(|p| p.class == class && (p.speed_km_h - v).abs() < SAME_SPEED_KM_H)
            .min_by(|a, b| {
                a.holds
                    .cmp(&b.holds)
                    .then(b.off_road_share.total_cmp(&a.off_road_share))
            })
    };
    // Along one line of the sweep (in order): the last label before the first failure, and that failure.
    fn line<'p, L: Copy>(cells: &[(L, &'p ContactPoint)]) -> (Option<L>, Option<(L, &'p ContactPoint)>) {
        match cells.iter().position(|(_, p)| !p.holds) {
            None => (cells.last().map(|c| c.0), None),
            Some(i) => (i.checked_sub(1).map(|j| cells[j].0), Some(cells[i])),
        }
    }
    let mut parts = Vec::new();
    if classes.len() > 1 || speeds.len() == 1 {
        let by_speed: Vec<String> = speeds
            .iter()
            .map(|&v| {
                let cells: Vec<(RoadClass, &ContactPoint)> =
                    classes.iter().filter_map(|&c| cell(c, v).map(|p| (c, p))).collect();
                let (up_to, fail) = line(&cells);
                let held = match up_to {
                    Some(c) => format!("up to class {c} at {}", km_h(v)),
                    None => format!("at no class at {}", km_h(v)),
                };
                match fail {
                    None => format!("{held} (every class swept)"),
                    Some((c, p)) => format!("{held} (class {c}: {})", why(p)),
                }
            })
            .collect();
        parts.push(by_speed.join(", "));
    }
    if speeds.len() > 1 {
        let by_class: Vec<String> = classes
            .iter()
            .map(|&c| {
                let cells: Vec<(f64, &ContactPoint)> =
                    speeds.iter().filter_map(|&v| cell(c, v).map(|p| (v, p))).collect();
                let (up_to, fail) = line(&cells);
                let held = match up_to {
                    Some(v) => format!("at class {c} up to {}", km_h(v)),
                    None => format!("at class {c} at no speed"),
                };
                match fail {
                    None => format!("{held} (every speed swept)"),
                    Some((v, p)) => format!("{held} ({}: {})", km_h(v), why(p)),
                }
            })
            .collect();
        parts.push(by_class.join(", "));
    }
    format!("the linear model holds {}", parts.join("; "))
}

#[cfg(test)]
mod tests;
