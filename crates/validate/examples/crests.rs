//! How far a crest read off samples is from the crest of the continuous response, for the analytic
//! model and the twin, on three scenarios: the measurement behind the way the reports take peaks
//! (`docs/paper-fidelity.md`, *Peaks of the continuous response*).
//!
//! - analytic: against its crest found on a 1e-5 s grid (the [`CrestFinder`] on the 1e-4 s run):
//!   the largest 1 ms sample, the parabola through the 1 ms samples, and the crest the reports use
//!   (the [`CrestFinder`] on the 1 ms samples: the exact model re-run on a 1e-4 s grid around each
//!   candidate, then the parabola);
//! - twin: the parabola on every step (1e-4 s, what [`ridecheck_twin::TwinRun::crests`] keeps)
//!   against the largest 1 ms sample and the parabola through the 1 ms samples. The twin is stepped
//!   at dt, so the parabola on its steps is the reference: it leaves about (p dt)^4 / 43 = 4e-9.
//!
//! `cargo run --release --example crests` (from the repository root).

use std::path::Path;

use ridecheck_machine::{Coord, CrestTracker, Side, Trace, Wheel};
use ridecheck_model::{CrestFinder, Variant, crest::Signal, response, response::road_inputs, try_response_every};
use ridecheck_twin::{TwinConfig, simulate};
use ridecheck_validate::run::{RunOptions, twin_config};
use ridecheck_validate::scenario::load;

/// The largest sample of `side` and the parabola through it, of every `every`-th sample.
fn sampled(trace: &Trace, signal: Signal, side: Side, every: usize) -> (f64, f64) {
    let s = side.sign();
    let mut tracker = CrestTracker::default();
    let mut raw = f64::NEG_INFINITY;
    for i in (0..trace.len()).step_by(every) {
        let y = signal.at(trace, i);
        raw = raw.max(s * y);
        tracker.push(trace.t_s[i], y);
    }
    (s * raw, tracker.finish().on(side).value)
}

fn main() {
    let dir = Path::new("validation/scenarios");
    let signals = [
        ("heave", Signal::Coordinate(Coord::Heave)),
        ("pitch", Signal::Coordinate(Coord::Pitch)),
        ("roll", Signal::Coordinate(Coord::Roll)),
        ("accel", Signal::Acceleration(Coord::Heave)),
        ("F front_right", Signal::TireForce(Wheel::FrontRight)),
    ];
    println!("relative error of each way of taking a crest (sign of the larger extreme):");
    println!(
        "{:<18} {:<14} | analytic: 1 ms max  1 ms parabola  crest finder | twin: 1 ms max  1 ms parabola",
        "scenario", "signal"
    );
    let mut worst = [0.0_f64; 5];
    for name in ["free-damped", "bump-front-right", "forced-sine"] {
        let sc = load(&dir.join(format!("{name}.toml")), None).expect("scenario loads");
        let case = &sc.cases[0];
        let m = &case.machine;
        let base = twin_config(&sc, &RunOptions::default());
        let every = base.sample_every;
        let config = TwinConfig {
            sample_every: 1,
            ..base
        };
        let fine = response(
            m,
            Variant::Derived,
            &case.terrain,
            case.initial,
            case.duration_s,
            config.dt_s,
        );
        // The samples of the output grid, thinned while stepping exactly as the analytic job does.
        let thinned = try_response_every(
            m,
            Variant::Derived,
            &case.terrain,
            case.initial,
            case.duration_s,
            config.dt_s,
            every,
        )
        .expect("the scenario's model is in range");
        let finder = CrestFinder::new(m, Variant::Derived, config.dt_s * every as f64);
        let reference = CrestFinder::new(m, Variant::Derived, config.dt_s);
        let inputs = road_inputs(m, &case.terrain);
        let twin = simulate(m, &case.terrain, case.initial, case.duration_s, &config).expect("twin runs");
        for (label, signal) in signals {
            let hi = reference.extreme(&fine, &inputs, signal, Side::Max);
            let lo = reference.extreme(&fine, &inputs, signal, Side::Min);
            let (side, exact) = if hi.value.abs() >= lo.value.abs() {
                (Side::Max, hi.value)
            } else {
                (Side::Min, lo.value)
            };
            if exact == 0.0 {
                println!("{name:<18} {label:<14} | not excited");
                continue;
            }
            let rel = |x: f64, reference: f64| (x / reference - 1.0).abs();
            let (a_raw, a_par) = sampled(&fine, signal, side, every);
            let a_found = finder.extreme(&thinned, &inputs, signal, side).value;
            let (t_raw, t_par) = sampled(&twin.trace, signal, side, every);
            let (_, t_fine) = sampled(&twin.trace, signal, side, 1);
            let errs = [
                rel(a_raw, exact),
                rel(a_par, exact),
                rel(a_found, exact),
                rel(t_raw, t_fine),
                rel(t_par, t_fine),
            ];
            for (w, e) in worst.iter_mut().zip(errs) {
                *w = w.max(e);
            }
            println!(
                "{name:<18} {label:<14} | {:>17.2e} {:>14.2e} {:>13.2e} | {:>13.2e} {:>14.2e}",
                errs[0], errs[1], errs[2], errs[3], errs[4]
            );
        }
    }
    println!(
        "{:<33} | {:>17.2e} {:>14.2e} {:>13.2e} | {:>13.2e} {:>14.2e}",
        "worst", worst[0], worst[1], worst[2], worst[3], worst[4]
    );
}
