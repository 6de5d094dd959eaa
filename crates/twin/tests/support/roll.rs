//! What the roll-instability test (`tests/roll_instability.rs`) and study
//! (`examples/roll_instability.rs`) share: the section-4 sine road, the envelope of a roll series,
//! the fit of its growth rate, and an integration of the same rigid body on unilateral tires that
//! does not use rapier.

// Each including target uses a part of it.
#![allow(dead_code)]

use ridecheck_machine::{Machine, Terrain, TerrainSpec, Wheel};

/// The road of `forced-sine` (section 4, z_i = 0.2 sin(5,5 t)) placed for `m`.
pub fn road(m: &Machine) -> Terrain {
    TerrainSpec::paper_sine().resolve(m).expect("the paper's machine moves")
}

/// (window centre, max |th2| in the window) for consecutive windows of `window_s`.
pub fn envelope(t_s: &[f64], th2: &[f64], window_s: f64) -> Vec<(f64, f64)> {
    let n = (t_s.last().copied().unwrap_or(0.0) / window_s).floor() as usize;
    (0..n)
        .map(|w| {
            let (a, b) = (w as f64 * window_s, (w + 1) as f64 * window_s);
            let e = t_s
                .iter()
                .zip(th2)
                .filter(|(t, _)| **t >= a && **t < b)
                .fold(0.0_f64, |m, (_, x)| m.max(x.abs()));
            (0.5 * (a + b), e)
        })
        .collect()
}

/// Least-squares slope of ln(envelope) over the window centres inside (from_s, to_s), 1/s.
pub fn growth_rate(env: &[(f64, f64)], from_s: f64, to_s: f64) -> f64 {
    let pts: Vec<(f64, f64)> = env
        .iter()
        .filter(|(t, e)| *t > from_s && *t < to_s && *e > 0.0)
        .map(|(t, e)| (*t, e.ln()))
        .collect();
    let n = pts.len() as f64;
    let mt = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let num: f64 = pts.iter().map(|p| (p.0 - mt) * (p.1 - my)).sum();
    let den: f64 = pts.iter().map(|p| (p.0 - mt).powi(2)).sum();
    num / den
}

/// The envelope of the window whose centre is within half a window of `t_s` (0 if none).
pub fn envelope_at(env: &[(f64, f64)], t_s: f64, window_s: f64) -> f64 {
    env.iter()
        .find(|(c, _)| (c - t_s).abs() <= 0.5 * window_s)
        .map_or(0.0, |e| e.1)
}

/// The same body without rapier, from th2(0) = `seed_rad` on the section-4 road: q = (z, th1, th2)
/// about equilibrium, M q'' = sum_w B_w^T (F_w - G_w) with the corner rows B_w of eq. (2) and
/// unilateral tires F_w = max(0, G_w - k delta_w - c delta_w'), delta = B q - z_r; classical RK4
/// at `h_s`, sampled every 1 ms. Returns (t, th2).
pub fn rk4_unilateral_roll(m: &Machine, seed_rad: f64, h_s: f64, duration_s: f64) -> (Vec<f64>, Vec<f64>) {
    let terrain = road(m);
    let g = m.static_loads_n();
    let rows = Wheel::ALL.map(|w| m.corner_row(w));
    let inertia = [m.mass_kg, m.j1_pitch_kg_m2, m.j2_roll_kg_m2];
    let f = |t: f64, x: [f64; 6]| -> [f64; 6] {
        let zr = terrain.wheel_heights_m(m, t);
        let zrd = terrain.wheel_rates_m_s(m, t);
        let mut acc = [0.0; 3];
        for (i, b) in rows.iter().enumerate() {
            let d = b[0] * x[0] + b[1] * x[1] + b[2] * x[2] - zr[i];
            let dd = b[0] * x[3] + b[1] * x[4] + b[2] * x[5] - zrd[i];
            let force = (g[i] - m.k_n_m * d - m.c_n_s_m * dd).max(0.0);
            for j in 0..3 {
                acc[j] += b[j] * (force - g[i]) / inertia[j];
            }
        }
        [x[3], x[4], x[5], acc[0], acc[1], acc[2]]
    };
    let n = (duration_s / h_s).round() as usize;
    let every = ((1e-3 / h_s).round() as usize).max(1);
    let mut x = [0.0, 0.0, seed_rad, 0.0, 0.0, 0.0];
    let (mut ts, mut th2) = (Vec::new(), Vec::new());
    let axpy = |a: [f64; 6], b: [f64; 6], s: f64| std::array::from_fn::<f64, 6, _>(|j| a[j] + s * b[j]);
    for k in 0..=n {
        let t = k as f64 * h_s;
        if k % every == 0 {
            ts.push(t);
            th2.push(x[2]);
        }
        let k1 = f(t, x);
        let k2 = f(t + h_s / 2.0, axpy(x, k1, h_s / 2.0));
        let k3 = f(t + h_s / 2.0, axpy(x, k2, h_s / 2.0));
        let k4 = f(t + h_s, axpy(x, k3, h_s));
        x = std::array::from_fn(|j| x[j] + h_s / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]));
    }
    (ts, th2)
}
