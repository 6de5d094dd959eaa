//! The Riccati solver on the axle-suspension machine: an LQR gain for the four actuator forces
//! u_i (between each body corner and its wheel, equal and opposite) of the 7-DOF model, x = (q, q'),
//! weighted on the body's accelerations' states, the suspension travel and the tire deflection;
//! prints the gains' size, the residual, the closed-loop modes beside the passive ones, and the
//! design time (median of 21).
//!
//! `cargo run --release -p ridecheck-model --example lqr_design`
//!
//! A first piece of the active-suspension design: the weights here are illustrative (each term of
//! the cost about 1 at a typical class C response: 0.01 m travel, 0.005 m tire deflection, 1 kN).

use std::path::Path;
use std::time::Instant;

use nalgebra::DMatrix;
use ridecheck_machine::Machine;
use ridecheck_model::{SEVEN_DOF, SevenDofMatrices, seven_dof_state_matrix, solve_care};

fn main() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../validation/machines/mmt45-axle-suspension.toml");
    let machine = Machine::load(&path).expect("the axle-suspension machine file");
    let suspension = machine.suspension.expect("a [suspension] table");
    let matrices = SevenDofMatrices::new(&machine, &suspension);
    let n = 2 * SEVEN_DOF;
    let a = DMatrix::from_iterator(n, n, seven_dof_state_matrix(&matrices).iter().copied());
    // B: the actuator forces enter the velocity rows through M^-1 (actuator input matrix).
    let md = matrices.mass_diagonal();
    let mut b = DMatrix::<f64>::zeros(n, 4);
    for i in 0..SEVEN_DOF {
        for j in 0..4 {
            b[(SEVEN_DOF + i, j)] = matrices.actuator[(i, j)] / md[i];
        }
    }
    // Q = sum of w^2 c^T c over: body velocities (skyhook-like), suspension travel of each wheel
    // (wheel height minus its corner's, B q_b - z_w), tire deflection z_w (road at rest).
    let mut q = DMatrix::<f64>::zeros(n, n);
    let mut add = |c: DMatrix<f64>, scale: f64| {
        let w = 1.0 / scale;
        q += c.transpose() * c * (w * w);
    };
    for k in 0..3 {
        let mut c = DMatrix::<f64>::zeros(1, n);
        c[(0, SEVEN_DOF + k)] = 1.0;
        add(c, 0.05);
    }
    for w in 0..4 {
        let mut travel = DMatrix::<f64>::zeros(1, n);
        for k in 0..3 {
            travel[(0, k)] = matrices.wheel[(w, k)];
        }
        travel[(0, 3 + w)] = -1.0;
        add(travel, 0.01);
        let mut tire = DMatrix::<f64>::zeros(1, n);
        tire[(0, 3 + w)] = 1.0;
        add(tire, 0.005);
    }
    let r = DMatrix::<f64>::identity(4, 4) * (1.0 / 1e3f64).powi(2);

    let mut times = vec![];
    let mut care = None;
    for _ in 0..21 {
        let start = Instant::now();
        care = Some(solve_care(&a, &b, &q, &r).expect("a stabilising solution"));
        times.push(start.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    let care = care.unwrap();
    println!(
        "LQR, 14 states, 4 inputs: relative residual {:.2e}, {} sign steps, |K| = {:.3e} N per unit state, design {:.3} ms (median of 21; goal < 50 ms)",
        care.relative_residual,
        care.iterations,
        care.gain.norm(),
        times[10]
    );
    let mut passive: Vec<_> = a
        .complex_eigenvalues()
        .iter()
        .copied()
        .filter(|s| s.im >= 0.0)
        .collect();
    let mut closed: Vec<_> = care.closed_loop_poles.iter().copied().filter(|s| s.im >= 0.0).collect();
    passive.sort_by(|x, y| x.norm().total_cmp(&y.norm()));
    closed.sort_by(|x, y| x.norm().total_cmp(&y.norm()));
    println!("poles (upper half plane), |s| rad/s and zeta: passive | closed loop");
    for i in 0..passive.len().max(closed.len()) {
        let show = |v: &Vec<nalgebra::Complex<f64>>| {
            v.get(i)
                .map_or(String::new(), |s| format!("{:9.3} {:6.3}", s.norm(), -s.re / s.norm()))
        };
        println!("  {:18} | {}", show(&passive), show(&closed));
    }
}
