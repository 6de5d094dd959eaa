//! Writes a demonstration recording of the bump under the front-right wheel (Fig. 5 a) without the
//! validate crate: `cargo run --release -p ridecheck-record --example demo -- [OUT.rrd] [RATE_HZ]`.
//!
//! The `analytic` run is the real analytic model (`ridecheck_model::response`, exact, dt = 1 ms).
//! The run labelled `twin` is NOT the rapier twin: it is the same analytic model with 3 % stiffer
//! tires, sampled at 0.1 ms like the twin, with its 3-D scene built from its q, so that the
//! recording shows two different models, a heightfield and a fine trace as the real run would.
//! It prints the file size and the time spent writing against the time spent simulating.

use std::f64::consts::PI;
use std::path::PathBuf;
use std::time::Instant;

use ridecheck_machine::{BodyPose, HeightGrid, InitialState, Machine, Scene, Terrain, Track, Wheel};
use ridecheck_model::{Variant, response};
use ridecheck_record::{ModelRun, RecordOptions, RecordingContent, write_recording};

/// Heightfield cell of the demo, m (the twin's default).
const CELL_M: f64 = 0.01;
/// Road beyond the wheels' path, m.
const MARGIN_M: f64 = 1.0;

fn main() {
    let mut args = std::env::args().skip(1);
    let out = PathBuf::from(
        args.next()
            .unwrap_or_else(|| "recordings/demo-bump-front-right.rrd".to_string()),
    );
    let rate_hz: f64 = args
        .next()
        .map(|s| s.parse().expect("RATE_HZ must be a number"))
        .unwrap_or(RecordOptions::default().rate_hz);
    let duration_s: f64 = args.next().map(|s| s.parse().expect("DURATION_S")).unwrap_or(0.8);

    let machine = Machine::paper_mmt45();
    let v = machine.speed_m_s;
    // Section 4: z_i = 0.2 sin(11 t) during the passage pi/11 s, met by the front axle at t = 0.1 s.
    let omega_rad_s = 11.0;
    let terrain = Terrain::Bump {
        height_m: 0.2,
        length_m: v * PI / omega_rad_s,
        start_x_m: machine.l1_m + v * 0.1,
        track: Track::Right,
    };
    let sim_start = Instant::now();
    let analytic = response(
        &machine,
        Variant::Derived,
        &terrain,
        InitialState::REST,
        duration_s,
        1e-3,
    );
    let stiffer = Machine {
        k_n_m: machine.k_n_m * 1.03,
        ..machine.clone()
    };
    let twin = response(
        &stiffer,
        Variant::Derived,
        &terrain,
        InitialState::REST,
        duration_s,
        1e-4,
    );
    let sim_secs = sim_start.elapsed().as_secs_f64();

    let mut scene = Scene::default();
    for (i, &t) in twin.t_s.iter().enumerate() {
        let pose = BodyPose::from_q(v * t, twin.q[i]);
        let corners = pose.corners_m(&machine);
        scene.chassis.push(pose);
        scene.corners_m.push(corners);
        scene.tire_points_m.push(Wheel::ALL.map(|w| {
            let (x, y) = Terrain::wheel_point_m(&machine, w, t);
            [x, y, terrain.height_m(x, y)]
        }));
    }
    let x0 = -machine.l2_m - MARGIN_M;
    let x1 = machine.l1_m + v * duration_s + MARGIN_M;
    let y0 = -machine.half_track_m - MARGIN_M;
    let nx = ((x1 - x0) / CELL_M).ceil() as usize + 1;
    let ny = ((2.0 * (machine.half_track_m + MARGIN_M)) / CELL_M).ceil() as usize + 1;
    let mut heights_m = Vec::with_capacity(nx * ny);
    for iy in 0..ny {
        for ix in 0..nx {
            heights_m.push(terrain.height_m(x0 + ix as f64 * CELL_M, y0 + iy as f64 * CELL_M));
        }
    }
    let grid = HeightGrid {
        x0_m: x0,
        dx_m: CELL_M,
        nx,
        y0_m: y0,
        dy_m: CELL_M,
        ny,
        heights_m,
    };
    let peak = |tr: &ridecheck_machine::Trace| tr.qdd.iter().fold(0.0_f64, |m, a| m.max(a[0].abs()));
    let report = format!(
        "# demo-bump-front-right (demonstration, not a validation)\n\n\
         Half-sine bump 0.2 m under the front-right wheel, met at t = 0.1 s (Fig. 5 a).\n\n\
         **The `twin` series here is not the rapier twin**: it is the analytic model with 3 % stiffer tires, \
         sampled at 0.1 ms. Run `cargo run --release -- bump-front-right` for the real comparison.\n\n\
         | quantity | analytic | twin (demo) |\n|---|---|---|\n| peak z'' (m/s²) | {:.3} | {:.3} |\n",
        peak(&analytic),
        peak(&twin)
    );
    let content = RecordingContent {
        scenario: "demo-bump-front-right",
        machine: &machine,
        report_markdown: report,
        runs: vec![
            ModelRun {
                label: "analytic",
                trace: &analytic,
                scene: None,
            },
            ModelRun {
                label: "twin",
                trace: &twin,
                scene: Some(&scene),
            },
        ],
        heightfield: Some(&grid),
        bars: Vec::new(),
        sweeps: Vec::new(),
        focus: "accel",
    };
    if let Some(dir) = out.parent() {
        ridecheck_record::check_output_dir(dir).unwrap_or_else(|e| panic!("{e}"));
    }
    let stats = write_recording(&out, &content, &RecordOptions { rate_hz }).unwrap_or_else(|e| panic!("{e}"));
    println!(
        "{}: {} bytes ({:.2} MB), written in {:.3} s; {:.1} s simulated at rate {rate_hz} Hz ({} + {} samples), \
         simulation took {:.3} s",
        out.display(),
        stats.bytes,
        stats.bytes as f64 / 1e6,
        stats.write_secs,
        duration_s,
        analytic.len(),
        twin.len(),
        sim_secs
    );
}
