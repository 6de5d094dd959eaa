//! The modes of the 7-DOF plant of the paper's machine on a test suspension (m_u 150 kg, k_s 1.5e5
//! N/m, c_s 8e3 N s/m per wheel): undamped and damped frequency, damping ratio, the body's share of
//! the kinetic energy and the mass-normalized shape of each. Its speed: the `wheeled` benches of
//! `cargo bench --bench model` (docs/benchmarks.md).
//!
//! `cargo run --release --example wheeled_modes` (from the workspace root)

use ridecheck_machine::{AxleSuspension, Machine, Suspension};
use ridecheck_model::{
    modes::{ModeLabel, WheeledDampedMode, WheeledMode, wheeled_modes},
    plant::WheeledMatrices,
};

fn label(l: ModeLabel) -> String {
    match l {
        ModeLabel::Body(c) => format!("body {}", c.name()),
        ModeLabel::Hop(p) => format!("hop {}", p.name()),
    }
}

fn row(u: &WheeledMode, d: &WheeledDampedMode) {
    let shape: Vec<String> = u.shape.iter().map(|x| format!("{x:+.2e}")).collect();
    println!(
        "  {:<12} {:7.3} Hz  {:7.3} Hz  zeta {:.3}  body KE {:.3}  phi = [{}]",
        label(u.label),
        u.frequency_hz(),
        d.frequency_hz(),
        d.zeta,
        u.body_share,
        shape.join(" ")
    );
}

fn main() {
    let machine = Machine::paper_mmt45();
    let axle = AxleSuspension {
        m_u_kg: 150.0,
        k_s_n_m: 1.5e5,
        c_s_n_s_m: 8e3,
        travel_m: None,
    };
    let suspension = Suspension {
        front: axle,
        rear: axle,
    };
    let matrices = WheeledMatrices::new(&machine, &suspension);
    let modes = wheeled_modes(&matrices).expect("the test suspension oscillates");
    println!(
        "7-DOF modes of {} (m_u 150 kg, k_s 1.5e5 N/m, c_s 8e3 N s/m):",
        machine.name
    );
    println!("  mode         undamped f   damped f_n");
    for (u, d) in modes.body.iter().zip(&modes.damped_body) {
        row(u, d);
    }
    for (u, d) in modes.hop.iter().zip(&modes.damped_hop) {
        row(u, d);
    }
    println!("  (phi: z, th1, th2, z_fd, z_fs, z_sd, z_ss, mass-normalized)");
}
