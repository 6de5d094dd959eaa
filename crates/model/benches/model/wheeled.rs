//! The 7-DOF plant of the paper's machine on a test suspension (m_u 150 kg, k_s 1.5e5 N/m, c_s 8e3
//! N s/m per wheel): the exact response of 1e5 samples at 1e-4 s to a two-track sinusoidal road
//! (2 Hz right, 3 Hz left, 0.02 m, the rear delayed by the wheelbase), passive into a fresh and a
//! reused trace, on precomputed road inputs (the stepping alone), with actuator forces; the ordinary
//! API as `validate` calls it (the discretization and a fresh general trace, every sample and every
//! 10th); a fresh general trace's memory alone; the discretization (the 26x26 exponential) and the
//! modes.

use std::f64::consts::TAU;
use std::fmt;
use std::hint::black_box;

use divan::Bencher;
use divan::counter::ItemsCount;
use ridecheck_machine::{AxleSuspension, InitialState, Machine, Suspension, Trace, WheelSample};
use ridecheck_model::{
    Variant,
    modes::wheeled_modes,
    plant::WheeledMatrices,
    response::{RoadInputs, WheeledState, WheeledStepper, try_response_with_inputs_every},
};

use crate::DT_S;

/// Samples per response.
const SAMPLES_OUT: usize = 100_000;
/// Timed runs per bench: a response takes about 20 ms.
const SAMPLES: u32 = 11;
/// The road: amplitude (m) and the frequencies of the right and left tracks (Hz).
const ROAD_M: f64 = 0.02;
const RIGHT_HZ: f64 = 2.0;
const LEFT_HZ: f64 = 3.0;

/// One run's id: the machine and what the response covers.
#[derive(Clone, Copy)]
struct Run {
    every: usize,
}

impl fmt::Display for Run {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "mmt45 + test suspension, {SAMPLES_OUT} samples at {DT_S:e} s, sines {RIGHT_HZ}/{LEFT_HZ} Hz"
        )?;
        if self.every > 1 {
            write!(f, ", every {}th kept", self.every)?;
        }
        Ok(())
    }
}

const EVERY_SAMPLE: [Run; 1] = [Run { every: 1 }];

fn suspension() -> Suspension {
    let axle = AxleSuspension {
        m_u_kg: 150.0,
        k_s_n_m: 1.5e5,
        c_s_n_s_m: 8e3,
        travel_m: None,
    };
    Suspension {
        front: axle,
        rear: axle,
    }
}

/// The machine with its suspension (the general Trace's static loads count the wheels), its
/// matrices, its stepper.
fn plant() -> (Machine, WheeledMatrices, WheeledStepper) {
    let machine = Machine::paper_mmt45();
    let suspension = suspension();
    let matrices = WheeledMatrices::new(&machine, &suspension);
    let stepper = WheeledStepper::try_new(&machine, &matrices, DT_S).expect("the step's exponential is in range");
    let suspended = Machine {
        suspension: Some(suspension),
        ..machine
    };
    (suspended, matrices, stepper)
}

/// Two tracks of sinusoids, the rear delayed by the wheelbase.
fn road(machine: &Machine) -> impl Fn(f64) -> RoadInputs + use<> {
    let delay_s = machine.wheelbase_m() / machine.speed_m_s;
    move |t: f64| -> RoadInputs {
        let track = |f: f64, t: f64| (ROAD_M * (TAU * f * t).sin(), ROAD_M * TAU * f * (TAU * f * t).cos());
        let (r, rd) = track(RIGHT_HZ, t);
        let (l, ld) = track(LEFT_HZ, t);
        let (rr, rrd) = track(RIGHT_HZ, t - delay_s);
        let (rl, rld) = track(LEFT_HZ, t - delay_s);
        ([r, l, rr, rl], [rd, ld, rrd, rld])
    }
}

/// Actuator forces per corner, N: two sines and a constant.
fn actuator(t: f64) -> [f64; 4] {
    [500.0 * (TAU * 1.5 * t).sin(), 0.0, 0.0, -300.0]
}

#[divan::bench(args = EVERY_SAMPLE, sample_count = SAMPLES, sample_size = 1)]
fn passive_fresh(bencher: Bencher, _run: Run) {
    let (machine, _, stepper) = plant();
    let road = road(&machine);
    bencher.counter(ItemsCount::new(SAMPLES_OUT)).bench_local(|| {
        let trace = stepper.run_trace_every(&machine, &road, None, WheeledState::REST, SAMPLES_OUT - 1, 1);
        trace.q[SAMPLES_OUT - 1][0]
    });
}

#[divan::bench(args = EVERY_SAMPLE, sample_count = SAMPLES, sample_size = 1)]
fn passive_reused(bencher: Bencher, _run: Run) {
    let (machine, _, stepper) = plant();
    let road = road(&machine);
    let mut trace = Trace::default();
    bencher.counter(ItemsCount::new(SAMPLES_OUT)).bench_local(|| {
        stepper.run_trace_into(
            &mut trace,
            &machine,
            &road,
            None,
            WheeledState::REST,
            SAMPLES_OUT - 1,
            1,
        );
        trace.q[SAMPLES_OUT - 1][0]
    });
}

/// The road's 8 sines and cosines per sample precomputed: the stepping alone.
#[divan::bench(args = EVERY_SAMPLE, sample_count = SAMPLES, sample_size = 1)]
fn stepping_alone_reused(bencher: Bencher, _run: Run) {
    let (machine, _, stepper) = plant();
    let road = road(&machine);
    let table: Vec<RoadInputs> = (0..SAMPLES_OUT).map(|n| road(n as f64 * DT_S)).collect();
    let precomputed = |t: f64| table[((t / DT_S).round() as usize).min(SAMPLES_OUT - 1)];
    let mut trace = Trace::default();
    bencher.counter(ItemsCount::new(SAMPLES_OUT)).bench_local(|| {
        stepper.run_trace_into(
            &mut trace,
            &machine,
            &precomputed,
            None,
            WheeledState::REST,
            SAMPLES_OUT - 1,
            1,
        );
        trace.q[SAMPLES_OUT - 1][0]
    });
}

#[divan::bench(args = EVERY_SAMPLE, sample_count = SAMPLES, sample_size = 1)]
fn with_actuators_reused(bencher: Bencher, _run: Run) {
    let (machine, _, stepper) = plant();
    let road = road(&machine);
    let mut trace = Trace::default();
    bencher.counter(ItemsCount::new(SAMPLES_OUT)).bench_local(|| {
        stepper.run_trace_into(
            &mut trace,
            &machine,
            &road,
            Some(&actuator),
            WheeledState::REST,
            SAMPLES_OUT - 1,
            1,
        );
        trace.q[SAMPLES_OUT - 1][0]
    });
}

/// The path `validate` takes: the discretization and a fresh general `Trace` with its wheels.
#[divan::bench(args = [Run { every: 1 }, Run { every: 10 }], sample_count = SAMPLES, sample_size = 1)]
fn ordinary_api_fresh(bencher: Bencher, run: Run) {
    let (machine, _, _) = plant();
    let road = road(&machine);
    bencher.counter(ItemsCount::new(SAMPLES_OUT)).bench_local(|| {
        let trace = try_response_with_inputs_every(
            &machine,
            Variant::Derived,
            &road,
            InitialState::REST,
            SAMPLES_OUT - 1,
            DT_S,
            run.every,
        )
        .expect("in range");
        trace.q[trace.len() - 1][0]
    });
}

/// A fresh general trace (with its wheels) allocated, filled and dropped, with no physics.
#[divan::bench(args = EVERY_SAMPLE, sample_count = SAMPLES, sample_size = 1)]
fn general_trace_memory_only(bencher: Bencher, _run: Run) {
    bencher.counter(ItemsCount::new(SAMPLES_OUT)).bench_local(|| {
        let trace = Trace {
            t_s: vec![1.0; SAMPLES_OUT],
            q: vec![[1.0; 3]; SAMPLES_OUT],
            qd: vec![[1.0; 3]; SAMPLES_OUT],
            qdd: vec![[1.0; 3]; SAMPLES_OUT],
            road_m: vec![[1.0; 4]; SAMPLES_OUT],
            deflection_m: vec![[1.0; 4]; SAMPLES_OUT],
            tire_force_n: vec![[1.0; 4]; SAMPLES_OUT],
            seat_accel_m_s2: vec![[1.0; 3]; SAMPLES_OUT],
            static_load_n: [1.0; 4],
            wheels: vec![
                WheelSample {
                    z_m: [1.0; 4],
                    ..WheelSample::default()
                };
                SAMPLES_OUT
            ],
        };
        black_box(&trace);
        trace.q[SAMPLES_OUT - 1][0]
    });
}

/// The discretization: the 26x26 matrix exponential of the hold blocks.
#[divan::bench(sample_count = SAMPLES, sample_size = 1)]
fn discretization(bencher: Bencher) {
    let (machine, matrices, _) = plant();
    bencher.bench_local(|| {
        WheeledStepper::try_new(&machine, &matrices, DT_S)
            .expect("the step's exponential is in range")
            .hold
            .dt_s
    });
}

/// The undamped and damped modes.
#[divan::bench(sample_count = SAMPLES, sample_size = 1)]
fn modes(bencher: Bencher) {
    let (_, matrices, _) = plant();
    bencher.bench_local(|| wheeled_modes(&matrices).expect("oscillates").body[0].p_rad_s);
}
