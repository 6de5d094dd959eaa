//! The crests a row reports, of the continuous response rather than of the output samples: the
//! analytic model's by the exact model between samples ([`ridecheck_model::CrestFinder`]), the
//! twin's from every step of its run ([`ridecheck_twin::TwinRun::crests`]).
//!
//! On the 1 ms output grid a sampled crest misses the continuous one by up to 1 - cos(p h / 2):
//! 0.5 % for the 200 rad/s pitch mode (the free-damped pitch peak sampled at 4.7510e-4 rad is
//! 4.7595e-4 rad). The analytic crest is refined to <= 2e-8 (measured against the same search on a
//! 1e-5 s grid); the twin's, by the parabola through its step of largest value and the two around
//! it, to about (p dt)^4 / 43 = 4e-9 at dt = 1e-4 s. The parabola on the 1 ms output samples would
//! leave up to 4.0e-5 (free-damped pitch), above the 1e-5 asked of every reported peak (measured
//! by `cargo run --release --example crests`).

use ridecheck_machine::{Crest, Extremes, Side, Trace, TraceCrests};
use ridecheck_model::{
    CrestFinder, Variant,
    crest::Signal,
    response::{RoadInputs, road_inputs},
};

use crate::run::CaseResult;

/// The analytic crests of one case, computed on demand.
pub(super) struct AnalyticCrests<'a> {
    finder: CrestFinder,
    inputs: Box<dyn Fn(f64) -> RoadInputs + 'a>,
    trace: &'a Trace,
}

impl<'a> AnalyticCrests<'a> {
    /// The crests of `r`'s analytic trace (the derived model on the case's machine and road).
    pub(super) fn new(r: &'a CaseResult) -> AnalyticCrests<'a> {
        AnalyticCrests {
            finder: CrestFinder::new(&r.case.machine, Variant::Derived, r.output_dt_s),
            inputs: Box::new(road_inputs(&r.case.machine, &r.case.terrain)),
            trace: &r.analytic,
        }
    }

    /// The continuous extreme of `signal` on `side`.
    pub(super) fn on(&self, signal: Signal, side: Side) -> Crest {
        self.finder.extreme(self.trace, &*self.inputs, signal, side)
    }

    /// Both continuous extremes of `signal`.
    pub(super) fn extremes(&self, signal: Signal) -> Extremes {
        Extremes {
            max: self.on(signal, Side::Max),
            min: self.on(signal, Side::Min),
        }
    }
}

/// The twin's extremes of `signal` over every step.
pub(super) fn twin_extremes(crests: &TraceCrests, signal: Signal) -> Extremes {
    match signal {
        Signal::Coordinate(c) => crests.q[c.index()],
        Signal::Acceleration(c) => crests.qdd[c.index()],
        Signal::TireForce(w) => crests.tire_force_n[w.index()],
    }
}

/// The signed peak: the extreme of larger magnitude (the maximum on a tie) and its side, so that
/// the other model's peak is taken on the same side (a symmetric oscillation whose + and -
/// extremes are equal to round-off is not compared across signs).
pub(super) fn signed_peak(e: &Extremes) -> (Side, Crest) {
    if e.max.value.abs() >= e.min.value.abs() {
        (Side::Max, e.max)
    } else {
        (Side::Min, e.min)
    }
}
