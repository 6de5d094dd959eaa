//! The exact response (eq. 6 discretized by [`ExactStepper`]) of the paper's machine: 10 s at a
//! 1e-4 s output step (100,001 samples), free (Fig. 2 initial velocities) and on the section-4 bump
//! z = 0.2 sin(11 t) under the front-right wheel, for both matrix variants; `response()` (the
//! discretization and a fresh trace) and `run_into` (both reused: the per-sample cost without the
//! first touch of the trace's memory). `trace_memory_only` is the floor set by the output alone.

use std::fmt;
use std::hint::black_box;

use divan::Bencher;
use divan::counter::ItemsCount;
use ridecheck_machine::{InitialState, Machine, Terrain, TerrainSpec, Trace, Track};
use ridecheck_model::{
    Matrices, Variant, response,
    response::{ExactStepper, output_steps, road_inputs},
};

use crate::DT_S;

/// Simulated duration, s.
const DURATION_S: f64 = 10.0;
/// Timed runs per bench: a response takes about 10 ms.
const SAMPLES: u32 = 21;
/// The bump's height, m (section 4).
const BUMP_M: f64 = 0.2;

/// One run: a matrix variant and a case (terrain and start).
#[derive(Clone, Copy)]
struct Run {
    variant: Variant,
    bump: bool,
}

impl fmt::Display for Run {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let case = if self.bump {
            "bump front-right (sec. 4)"
        } else {
            "free (Fig. 2)"
        };
        write!(f, "{}, {case}, {DURATION_S} s at {DT_S:e} s", self.variant.name())
    }
}

impl Run {
    fn terrain(self, machine: &Machine) -> Terrain {
        if self.bump {
            TerrainSpec::paper_bump(BUMP_M, Track::Right)
                .resolve(machine)
                .expect("the paper's machine moves")
        } else {
            Terrain::Flat
        }
    }

    fn initial(self) -> InitialState {
        if self.bump {
            InitialState::REST
        } else {
            InitialState::PAPER_FIG2
        }
    }
}

fn runs() -> Vec<Run> {
    Variant::ALL
        .into_iter()
        .flat_map(|variant| [false, true].map(|bump| Run { variant, bump }))
        .collect()
}

fn samples() -> usize {
    output_steps(DURATION_S, DT_S) + 1
}

#[divan::bench(args = runs(), sample_count = SAMPLES, sample_size = 1)]
fn response_fresh(bencher: Bencher, run: Run) {
    let machine = Machine::paper_mmt45();
    let terrain = run.terrain(&machine);
    bencher.counter(ItemsCount::new(samples())).bench_local(|| {
        // Dropped inside the timing, as every caller that keeps a trace pays for it.
        response(&machine, run.variant, &terrain, run.initial(), DURATION_S, DT_S).len()
    });
}

#[divan::bench(args = runs(), sample_count = SAMPLES, sample_size = 1)]
fn run_into_reused(bencher: Bencher, run: Run) {
    let machine = Machine::paper_mmt45();
    let terrain = run.terrain(&machine);
    let stepper = ExactStepper::new(&machine, &Matrices::new(&machine, run.variant), DT_S);
    let inputs = road_inputs(&machine, &terrain);
    let steps = output_steps(DURATION_S, DT_S);
    let mut trace = Trace::default();
    bencher.counter(ItemsCount::new(samples())).bench_local(|| {
        stepper.run_into(&mut trace, &inputs, run.initial(), steps);
        trace.len()
    });
}

/// A fresh trace of the response's length allocated, filled and dropped, with no physics.
#[divan::bench(sample_count = SAMPLES, sample_size = 1)]
fn trace_memory_only(bencher: Bencher) {
    let machine = Machine::paper_mmt45();
    let samples = samples();
    bencher
        .counter(ItemsCount::new(samples))
        .bench_local(|| fill_trace(&machine, samples));
}

/// Allocates a trace of `samples`, fills it, drops it; its length.
pub fn fill_trace(machine: &Machine, samples: usize) -> usize {
    let mut trace = Trace::with_capacity(machine, samples);
    for i in 0..samples {
        let x = i as f64;
        trace.t_s.push(x);
        trace.q.push([x; 3]);
        trace.qd.push([x; 3]);
        trace.qdd.push([x; 3]);
        trace.road_m.push([x; 4]);
        trace.deflection_m.push([x; 4]);
        trace.tire_force_n.push([x; 4]);
        trace.seat_accel_m_s2.push([x; 3]);
    }
    black_box(&trace);
    trace.len()
}
