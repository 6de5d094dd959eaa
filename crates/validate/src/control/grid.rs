//! The closed loops of a law on one grid: the linear model's thinned to the output samples with
//! the twin's estimator of q'', the runs cut to their common samples, and the error of the body's
//! motion between two of them.

use ridecheck_control::ActuatorTrace;
use ridecheck_machine::{Machine, Trace};

use super::ControlRun;

/// The linear model's closed loop thinned to every `every`-th sample with its accelerations taken
/// as the twin takes them: `full` holds every step (`dt_s` apart), and q'' (the body's, the seat's
/// by the linearised kinematics, the wheels') becomes the central difference of q' over the two
/// steps around each sample, one-sided at the ends (`docs/twin-numerics.md`, *Output*).
///
/// Why: the held forces jump at every control instant, and so does the exact q''. A sample at that
/// instant reads the model's right-hand value (the force of the coming period) and the twin's
/// average over the two steps around it. Where a law cancels much of the seat's acceleration (the
/// LQR), that half period matters: on axle-control-road-c.toml the two conventions put the LQR's
/// seat a_w 9.6 % apart at any step while the body's motion agreed within 1e-3. With one estimator
/// on both, what remains is the models' difference.
pub fn thin_as_twin(machine: &Machine, full: ControlRun, every: usize, dt_s: f64) -> ControlRun {
    let every = every.max(1);
    let tr = &full.trace;
    let n = tr.len();
    // Sized once: the run budget counts these samples beside the full run's (`run::budget`).
    let kept = n.div_ceil(every);
    let mut out = Trace {
        static_load_n: tr.static_load_n,
        ..Trace::with_capacity(machine, kept)
    };
    let mut actuator = ActuatorTrace::with_capacity(kept);
    let diff = |i: usize, f: &dyn Fn(usize) -> f64| {
        let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
        (f(b) - f(a)) / ((b - a) as f64 * dt_s)
    };
    for i in (0..n).step_by(every) {
        out.t_s.push(tr.t_s[i]);
        out.q.push(tr.q[i]);
        out.qd.push(tr.qd[i]);
        let qdd: [f64; 3] = std::array::from_fn(|c| diff(i, &|j| tr.qd[j][c]));
        out.qdd.push(qdd);
        out.seat_accel_m_s2.push(machine.seat.linear_accel_m_s2(qdd));
        out.road_m.push(tr.road_m[i]);
        out.deflection_m.push(tr.deflection_m[i]);
        out.tire_force_n.push(tr.tire_force_n[i]);
        if let Some(w) = tr.wheels.get(i) {
            let mut w = *w;
            w.zdd_m_s2 = std::array::from_fn(|k| diff(i, &|j| tr.wheels[j].zd_m_s[k]));
            out.wheels.push(w);
        }
        actuator.force_n.push(full.actuator.force_n[i]);
        actuator.extension_rate_m_s.push(full.actuator.extension_rate_m_s[i]);
    }
    ControlRun {
        trace: out,
        actuator,
        saturated_share: full.saturated_share,
        twin: None,
    }
}

/// Largest |b - a| of the four body corners' heights (B q, eq. 2) over the largest of a's: one
/// unit for heave, pitch and roll, and no division by a coordinate the input leaves at rest (the
/// roll of a symmetric road).
pub fn body_error_over_peak(machine: &Machine, a: &Trace, b: &Trace) -> f64 {
    let rows = ridecheck_machine::Wheel::ALL.map(|w| machine.corner_row(w));
    let corner = |q: &[f64; 3], w: usize| rows[w][0] * q[0] + rows[w][1] * q[1] + rows[w][2] * q[2];
    let n = a.len().min(b.len());
    let (mut peak, mut err) = (0.0f64, 0.0f64);
    for i in 0..n {
        for w in 0..4 {
            let ca = corner(&a.q[i], w);
            peak = peak.max(ca.abs());
            err = err.max((corner(&b.q[i], w) - ca).abs());
        }
    }
    if peak > 0.0 { err / peak } else { 0.0 }
}

/// Two closed loops whose samples are not on one grid: the times of a sample of each, s.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("closed-loop samples at {a_s} s and {b_s} s: not one grid")]
pub struct GridError {
    /// The first run's time, s.
    pub a_s: f64,
    /// The second run's, s.
    pub b_s: f64,
}

/// Cuts two runs to their common samples (the same grid: the analytic model samples where the twin
/// does), or says why they differ.
pub fn common_grid(a: &mut ControlRun, b: &mut ControlRun, dt_s: f64) -> Result<(), GridError> {
    let n = a.trace.len().min(b.trace.len());
    for i in [0, n.saturating_sub(1)] {
        if n > 0 && (a.trace.t_s[i] - b.trace.t_s[i]).abs() > 1e-3 * dt_s {
            return Err(GridError {
                a_s: a.trace.t_s[i],
                b_s: b.trace.t_s[i],
            });
        }
    }
    for r in [a, b] {
        truncate_run(r, n);
    }
    Ok(())
}

fn truncate_run(r: &mut ControlRun, n: usize) {
    let t = &mut r.trace;
    t.t_s.truncate(n);
    t.q.truncate(n);
    t.qd.truncate(n);
    t.qdd.truncate(n);
    t.road_m.truncate(n);
    t.deflection_m.truncate(n);
    t.tire_force_n.truncate(n);
    t.seat_accel_m_s2.truncate(n);
    t.wheels.truncate(n);
    r.actuator.force_n.truncate(n);
    r.actuator.extension_rate_m_s.truncate(n);
}
