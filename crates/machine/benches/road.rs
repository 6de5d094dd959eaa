//! The ISO 8608 road synthesis (`RandomRoad::generate`): a two-track (isotropic) class C road 1 km
//! long at the road's 1 cm samples, tracks 2 m apart, 4 m of lead: `first_run` plans the inverse FFT
//! (the one plan kept is replaced by a short road's before each run, untimed), `planned` reuses the
//! plan kept from the previous road of the same length. The goal was below 50 ms, first run included.
//! The throughput column (`item/s`) counts samples per track per second.
//!
//! `cargo bench --bench road`

use divan::Bencher;
use divan::counter::ItemsCount;
use ridecheck_machine::{RandomRoad, RoadClass};

/// The road: length, half track and lead, m.
const LENGTH_M: f64 = 1000.0;
const HALF_TRACK_M: f64 = 1.0;
const LEAD_M: f64 = 4.0;
/// A road short enough to need another FFT length: generating it replaces the kept plan.
const SHORT_M: f64 = 10.0;
/// Timed runs per bench: a road takes tens of milliseconds.
const SAMPLES: u32 = 21;

fn main() {
    divan::main();
}

fn id() -> [String; 1] {
    [format!(
        "class C, {LENGTH_M} m x 2 tracks {} m apart, lead {LEAD_M} m",
        2.0 * HALF_TRACK_M
    )]
}

fn samples(road: &RandomRoad) -> usize {
    road.generate(LENGTH_M, HALF_TRACK_M, LEAD_M).samples()
}

#[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
fn first_run(bencher: Bencher, _road: &str) {
    let road = RandomRoad::of_class(RoadClass::C);
    bencher
        .counter(ItemsCount::new(samples(&road)))
        .with_inputs(|| road.generate(SHORT_M, HALF_TRACK_M, LEAD_M))
        .bench_local_values(|short| {
            let profile = road.generate(LENGTH_M, HALF_TRACK_M, LEAD_M);
            (short, profile)
        });
}

#[divan::bench(args = id(), sample_count = SAMPLES, sample_size = 1)]
fn planned(bencher: Bencher, _road: &str) {
    let road = RandomRoad::of_class(RoadClass::C);
    // This first road plans the FFT that the timed runs reuse.
    let samples = samples(&road);
    bencher
        .counter(ItemsCount::new(samples))
        .bench_local(|| road.generate(LENGTH_M, HALF_TRACK_M, LEAD_M));
}
