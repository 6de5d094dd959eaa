//! How large is the twin's heightfield of a long random road, and how long does the world take to
//! build? The paper's machine at its 20 km/h on a 1 km two-track ISO 8608 class C road sampled every
//! 1 cm (the generator's default spacing), with the field's columns at most the twin's default cell
//! (2 mm) and at 1 cm (the road's own samples).
//!
//! Prints, for the road: its samples and the heap its synthesis peaks at; per cell: the heights of
//! the field (`field_samples`, what the run budget counts), what they take as one `HeightGrid` and
//! as one parry `HeightField` (its heights and its per-cell status bytes, measured on a parry field
//! of the same dimensions), the heap the built world holds and the heap `Twin::new` peaks at (both
//! counted by this example's global allocator, so exact and independent of the system's allocator),
//! and the wall time of `Twin::new` (best of a few).
//!
//! `cargo run --release --example field_memory`

use std::alloc::{GlobalAlloc, Layout, System};
use std::mem::{size_of, size_of_val};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use parry3d::math::Vector;
use parry3d::shape::HeightField;
use parry3d::utils::Array2;
use ridecheck_machine::{InitialState, Machine, RandomRoad, RoadClass, Terrain, TerrainSpec};
use ridecheck_twin::field::field_samples;
use ridecheck_twin::world::Twin;
use ridecheck_twin::{DEFAULT_HEIGHTFIELD_CELL_M, TwinConfig};

/// Length of the road, m: from the rear axle at t = 0 to the front axle at the end of the run.
const ROAD_LENGTH_M: f64 = 1000.0;
/// The twin's step of the shipped random-road scenarios, s (it sets the step count only; no step is
/// taken).
const DT_S: f64 = 5e-4;
/// Repetitions of each timing; the best is reported (least disturbed by other processes).
const REPEATS: usize = 3;

/// The system allocator, counting the bytes live now and the most live since the last reset.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is forwarded to `System` unchanged; the counters only observe the sizes.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract is `System`'s.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let live = LIVE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(live, Ordering::Relaxed);
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract is `System`'s.
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            let live = LIVE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(live, Ordering::Relaxed);
        }
        p
    }

    unsafe fn dealloc(&self, p: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract is `System`'s.
        unsafe { System.dealloc(p, layout) };
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
    }

    unsafe fn realloc(&self, p: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: the caller's contract is `System`'s.
        let q = unsafe { System.realloc(p, layout, new_size) };
        if !q.is_null() {
            LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
            let live = LIVE.fetch_add(new_size, Ordering::Relaxed) + new_size;
            PEAK.fetch_max(live, Ordering::Relaxed);
        }
        q
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Starts a measurement: the peak is reset to the live bytes; returns them.
fn start_counting() -> usize {
    let live = LIVE.load(Ordering::Relaxed);
    PEAK.store(live, Ordering::Relaxed);
    live
}

/// Megabytes (1e6 bytes).
fn mb(bytes: usize) -> f64 {
    bytes as f64 / 1e6
}

fn main() {
    let machine = Machine::paper_mmt45();
    // The run that drives exactly the road: wheelbase + v T = the road's length.
    let duration_s = (ROAD_LENGTH_M - machine.wheelbase_m()) / machine.speed_m_s;
    let spec = TerrainSpec::Random(RandomRoad {
        length_m: Some(ROAD_LENGTH_M),
        ..RandomRoad::of_class(RoadClass::C)
    });
    let mut best_road_s = f64::INFINITY;
    let mut road_peak = 0;
    let mut terrain = Terrain::Flat;
    for _ in 0..REPEATS {
        drop(std::mem::replace(&mut terrain, Terrain::Flat));
        let before = start_counting();
        let start = Instant::now();
        terrain = spec
            .resolve_run(&machine, duration_s)
            .expect("the road is as long as the run");
        best_road_s = best_road_s.min(start.elapsed().as_secs_f64());
        road_peak = road_peak.max(PEAK.load(Ordering::Relaxed) - before);
    }
    let Terrain::Profile(profile) = &terrain else {
        unreachable!("a random road is placed as a profile")
    };
    println!(
        "road: ISO 8608 class C, {} m, {} samples per track every {} m ({:.1} MB for both tracks); synthesised \
         and placed in {:.3} s (best of {REPEATS}), heap peak of the synthesis {:.1} MB ({:.0} bytes per road sample)",
        profile.length_m(),
        profile.samples(),
        profile.dx_m,
        mb(2 * profile.samples() * size_of::<f64>()),
        best_road_s,
        mb(road_peak),
        road_peak as f64 / profile.samples() as f64
    );
    println!(
        "run: {} at {:.3} m/s for {duration_s:.2} s, twin dt {DT_S} s",
        machine.name, machine.speed_m_s
    );
    for cell_m in [DEFAULT_HEIGHTFIELD_CELL_M, 0.01] {
        let config = TwinConfig {
            dt_s: DT_S,
            heightfield_cell_m: cell_m,
            ..TwinConfig::default()
        };
        let samples = field_samples(&machine, &terrain, duration_s, cell_m);
        let mut best_build_s = f64::INFINITY;
        let (mut held, mut peak) = (0, 0);
        let mut dims = (0, 0);
        for _ in 0..REPEATS {
            let before = start_counting();
            let start = Instant::now();
            let twin = Twin::new(&machine, &terrain, InitialState::REST, duration_s, &config)
                .expect("the field fits the default limit");
            best_build_s = best_build_s.min(start.elapsed().as_secs_f64());
            held = LIVE.load(Ordering::Relaxed) - before;
            peak = PEAK.load(Ordering::Relaxed) - before;
            let grid = twin.field().grid();
            assert_eq!(
                grid.nx * grid.ny,
                samples,
                "field_samples counts the field that is built"
            );
            dims = (grid.nx, grid.ny);
        }
        let (nx, ny) = dims;
        // One parry field of the same rows and columns, as the twin builds it (rows along parry's
        // local z, columns along x).
        let parry = HeightField::new(
            Array2::new(ny, nx, vec![0.0; nx * ny]),
            Vector::new((nx - 1) as f64 * cell_m, 1.0, (ny - 1) as f64),
        );
        let parry_heights = size_of_val(parry.heights().data());
        let parry_status = size_of_val(parry.cells_statuses().data());
        let parry_bytes = parry_heights + parry_status + size_of::<HeightField>();
        let grid_bytes = samples * size_of::<f64>();
        println!(
            "cell <= {cell_m} m: field {nx} x {ny} = {samples} heights ({:.1} per metre of road); one HeightGrid {:.1} MB, \
             one parry HeightField {:.1} MB (heights {:.1} MB + cell statuses {:.1} MB); the built world holds {:.1} MB \
             ({:.1} bytes per height: one HeightGrid and {:.2} parry fields, if all of it is field), \
             Twin::new peaks at {:.1} MB and takes {:.3} s (best of {REPEATS})",
            samples as f64 / ROAD_LENGTH_M,
            mb(grid_bytes),
            mb(parry_bytes),
            mb(parry_heights),
            mb(parry_status),
            mb(held),
            held as f64 / samples as f64,
            (held as f64 - grid_bytes as f64) / parry_bytes as f64,
            mb(peak),
            best_build_s
        );
    }
}
