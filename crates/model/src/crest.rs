//! Crests of the continuous response: the extreme of a signal between output samples, found with
//! the exact model itself rather than read off the samples.
//!
//! A crest sampled every h misses the continuous one by up to 1 - cos(p h / 2) of it: 0.5 % for the
//! 200 rad/s pitch mode of the paper's machine on the 1 ms output grid. The exact response is exact
//! at any t, so [`CrestFinder`] re-runs it from the state at the sample before each candidate crest,
//! over the two output steps around it, on a grid [`DENSE_SUBDIVISIONS`] times finer, and takes the
//! vertex of the parabola through the dense extreme and its neighbours.

use ridecheck_machine::{Coord, Crest, InitialState, Machine, Side, Trace, Wheel, parabola_vertex};

use crate::bounds::ModelError;
use crate::plant::{Plant, Variant};
use crate::response::{RoadInputs, Stepper};

/// Dense steps per output step around a candidate crest. On the dense grid h' = h / 10 (0.1 ms for
/// the 1 ms output) the parabola through the three samples around the extreme is off the crest by
/// about (p h')^4 / 24 = 7e-9 of it for p = 200 rad/s (tested against closed forms).
pub const DENSE_SUBDIVISIONS: usize = 10;

/// A sampled local extreme is re-run when its value plus this many times |second difference| / 8
/// reaches the best sample: a crest between samples rises above the nearer sample by at most
/// |x''| h^2 / 8 ~ |second difference| / 8; a factor 4 covers the higher-order terms and a crest
/// next to a kink (a bump edge), where the second difference underrates the curvature.
const CANDIDATE_CURVATURE_FACTOR: f64 = 4.0;

/// A signal of a [`Trace`] whose crest is wanted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Signal {
    /// The coordinate q_i: heave z (m), pitch th1, roll th2 (rad).
    Coordinate(Coord),
    /// Its second derivative q_i''; `Acceleration(Coord::Heave)` is the vertical acceleration of the
    /// centre of mass (m/s^2).
    Acceleration(Coord),
    /// The total force of one tire on the machine, N (eq. 4-5: static load - k delta - c delta').
    TireForce(Wheel),
}

impl Signal {
    /// The value of the signal at sample `i` of `trace`.
    pub fn at(self, trace: &Trace, i: usize) -> f64 {
        match self {
            Signal::Coordinate(c) => trace.q[i][c.index()],
            Signal::Acceleration(c) => trace.qdd[i][c.index()],
            Signal::TireForce(w) => trace.tire_force_n[i][w.index()],
        }
    }

    /// The whole series of the signal in `trace`.
    pub fn series(self, trace: &Trace) -> Vec<f64> {
        (0..trace.len()).map(|i| self.at(trace, i)).collect()
    }
}

/// Finds crests of the exact response of one machine and variant sampled every `sample_dt_s`.
#[derive(Debug, Clone)]
pub struct CrestFinder {
    machine: Machine,
    /// The dense stepper of the machine's own plant (as [`crate::try_response_every`] chooses it);
    /// with wheel coordinates restarted from a sample's body state and its wheels ([`Trace::wheels`]).
    dense: Stepper,
}

impl CrestFinder {
    /// A finder for traces of `variant` for `machine` sampled every `sample_dt_s` (which sets the
    /// dense step, `sample_dt_s / DENSE_SUBDIVISIONS`). On a machine with an axle suspension the
    /// traces are the 7-DOF model's ([`crate::try_response_every`]) and so is the dense re-run.
    ///
    /// # Panics
    /// Where [`CrestFinder::try_new`] returns an error.
    pub fn new(machine: &Machine, variant: Variant, sample_dt_s: f64) -> CrestFinder {
        Self::try_new(machine, variant, sample_dt_s).unwrap_or_else(|e| panic!("{e}"))
    }

    /// [`CrestFinder::new`], with an error where the dense stepper cannot be built (the checks of
    /// [`ExactStepper::try_new`] or [`WheeledStepper::try_new`]; [`ModelError::PrintedWheeled`]
    /// for the printed variant on a machine with an axle suspension).
    pub fn try_new(machine: &Machine, variant: Variant, sample_dt_s: f64) -> Result<CrestFinder, ModelError> {
        let dense_dt_s = sample_dt_s / DENSE_SUBDIVISIONS as f64;
        let dense = Stepper::try_new(machine, &Plant::new(machine, variant)?, dense_dt_s)?;
        Ok(CrestFinder {
            machine: machine.clone(),
            dense,
        })
    }

    /// The continuous extreme on `side` of `signal` of `trace`, an exact response of this finder's
    /// machine and variant to `inputs` (the same road inputs, absolute time). Every sampled local extreme that could hide the crest (see
    /// `CANDIDATE_CURVATURE_FACTOR`) is re-run densely from the state at the sample before it;
    /// the largest dense vertex wins. An empty trace gives 0 at t = 0.
    pub fn extreme(&self, trace: &Trace, inputs: &dyn Fn(f64) -> RoadInputs, signal: Signal, side: Side) -> Crest {
        self.extreme_by(trace, inputs, &|tr: &Trace, i: usize| signal.at(tr, i), side)
    }

    /// As [`CrestFinder::extreme`], for any signal computed from a sample of a trace:
    /// `signal(trace, i)` (a linear combination of the trace's channels, so that it is smooth
    /// between samples wherever the response is).
    pub fn extreme_by(
        &self,
        trace: &Trace,
        inputs: &dyn Fn(f64) -> RoadInputs,
        signal: &dyn Fn(&Trace, usize) -> f64,
        side: Side,
    ) -> Crest {
        let n = trace.len();
        if n < 2 {
            return match n {
                0 => Crest { value: 0.0, t_s: 0.0 },
                _ => Crest {
                    value: signal(trace, 0),
                    t_s: trace.t_s[0],
                },
            };
        }
        let s = side.sign();
        let y = |i: usize| s * signal(trace, i);
        let best = (0..n).map(y).fold(f64::NEG_INFINITY, f64::max);
        let mut top = Crest {
            value: f64::NEG_INFINITY,
            t_s: 0.0,
        };
        for i in 0..n {
            let yi = y(i);
            let prev = if i > 0 { y(i - 1) } else { f64::NEG_INFINITY };
            let next = if i + 1 < n { y(i + 1) } else { f64::NEG_INFINITY };
            if yi < prev || yi < next {
                continue;
            }
            let curvature = if i > 0 && i + 1 < n {
                (prev - 2.0 * yi + next).abs()
            } else {
                // An end sample: one-sided; the first difference bounds the rise to the end.
                (if i > 0 { yi - prev } else { yi - next }).abs()
            };
            if yi + CANDIDATE_CURVATURE_FACTOR * curvature / 8.0 < best {
                continue;
            }
            let c = self.dense_extreme(trace, inputs, signal, s, i);
            if c.value > top.value {
                top = c;
            }
        }
        Crest {
            value: s * top.value,
            t_s: top.t_s,
        }
    }

    /// The dense extreme of s * signal over [t_i-1, t_i+1] (clipped to the trace), from the state
    /// of sample i - 1.
    fn dense_extreme(
        &self,
        trace: &Trace,
        inputs: &dyn Fn(f64) -> RoadInputs,
        signal: &dyn Fn(&Trace, usize) -> f64,
        s: f64,
        i: usize,
    ) -> Crest {
        let first = i.saturating_sub(1);
        let last = (i + 1).min(trace.len() - 1);
        let t0 = trace.t_s[first];
        let mut start = InitialState {
            q: trace.q[first],
            qd: trace.qd[first],
            ..InitialState::REST
        };
        if let Stepper::Wheeled(_) = &self.dense {
            let wheel = trace
                .wheels
                .get(first)
                .expect("a trace of a machine with an axle suspension has its wheels");
            start.wheel_q_m = wheel.z_m;
            start.wheel_qd_m_s = wheel.zd_m_s;
        }
        let h = self.dense.dt_s();
        let steps = (((trace.t_s[last] - t0) / h).round() as usize).max(1);
        let shifted = |t: f64| inputs(t0 + t);
        let dense = self.dense.run_every(&self.machine, &shifted, start, steps, 1);
        let y = |j: usize| s * signal(&dense, j);
        let (mut j_best, mut y_best) = (0, y(0));
        for j in 1..=steps {
            if y(j) > y_best {
                (j_best, y_best) = (j, y(j));
            }
        }
        if j_best == 0 || j_best == steps {
            return Crest {
                value: y_best,
                t_s: t0 + j_best as f64 * h,
            };
        }
        let (offset, value) = parabola_vertex(y(j_best - 1), y_best, y(j_best + 1));
        Crest {
            value,
            t_s: t0 + (j_best as f64 + offset) * h,
        }
    }
}
