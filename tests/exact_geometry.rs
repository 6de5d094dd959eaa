//! The exact-geometry reference of the twin, for either machine: the forces of the linear model
//! (eq. 2 for the paper's machine; with `[suspension]` the strut and tire laws of the 7-DOF model,
//! `docs/seven-dof.md`) acting in the twin's exact geometry, integrated by RK4 at a tenth of the
//! twin's step.
//!
//! The geometry is that of the twin's world (`ridecheck_twin::world::Twin`, `docs/twin-numerics.md`, *The
//! world*): a rigid chassis whose centre of mass moves only vertically, turned by an exact rotation
//! about the world x and y axes (yaw held: rapier's lock, which for the isotropic inertia of both
//! machine files, J1 = J2, is the constrained dynamics), each tire spring along world z between the
//! road under its wheel and the rotated point above it, so that a corner at body (x, y, 0) rises by
//! x sin th1 - y sin th2 cos th1 where eq. (2) has x th1 - y th2. With a suspension each wheel is a
//! point mass sliding along the chassis' tilted z axis through its corner (the model's strut is
//! vertical), its spring and damper along that axis. The equations of motion are Kane's in the
//! seven speeds (z', the world x and y rates of turn, the four slides'), so the wheels' constraint
//! forces drop out.
//!
//! Against the linear model this reference differs by the geometry alone; against the twin, by the
//! twin's numerics alone (`twin_vs_model::paper_bump_difference_is_the_exact_geometry`).

use ridecheck_machine::{BodyPose, Machine, RIDE_HEIGHT_M, Terrain, Wheel};

/// RK4 steps per sample: the reference's own error, O(h^4) away from the road's kinks and O(h^2) in
/// the step of each kink, stays far below the twin's (its step is ten times as long, first order in
/// its motors' response to a kink).
const STEPS_PER_SAMPLE: usize = 10;

type V3 = [f64; 3];

fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn add(a: V3, b: V3, s: f64) -> V3 {
    [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]
}

const Z: V3 = [0.0, 0.0, 1.0];

/// The state: heave z about rest and z', the chassis quaternion (x, y, z, w) and world angular
/// velocity (its z component held at 0), and each wheel's slide d along the chassis z axis from its
/// rest position and d' (zero and unused without a suspension).
#[derive(Clone, Copy)]
struct State {
    z: f64,
    vz: f64,
    quat: [f64; 4],
    omega: V3,
    d: [f64; 4],
    dd: [f64; 4],
}

impl State {
    const REST: State = State {
        z: 0.0,
        vz: 0.0,
        quat: [0.0, 0.0, 0.0, 1.0],
        omega: [0.0; 3],
        d: [0.0; 4],
        dd: [0.0; 4],
    };

    fn pose(&self) -> BodyPose {
        BodyPose {
            translation_m: [0.0, 0.0, RIDE_HEIGHT_M + self.z],
            quaternion_xyzw: self.quat,
        }
    }

    /// self + s * rate.
    fn plus(&self, rate: &State, s: f64) -> State {
        State {
            z: self.z + s * rate.z,
            vz: self.vz + s * rate.vz,
            quat: std::array::from_fn(|i| self.quat[i] + s * rate.quat[i]),
            omega: add(self.omega, rate.omega, s),
            d: std::array::from_fn(|i| self.d[i] + s * rate.d[i]),
            dd: std::array::from_fn(|i| self.dd[i] + s * rate.dd[i]),
        }
    }

    /// The sampled coordinates: z, th1, th2 (the twin's exact angles, `BodyPose::pitch_roll_rad`)
    /// and, with a suspension, each wheel's height about rest.
    fn q(&self, machine: &Machine) -> Vec<f64> {
        let pose = self.pose();
        let (th1, th2) = pose.pitch_roll_rad();
        let mut q = vec![self.z, th1, th2];
        if machine.suspension.is_some() {
            q.extend(Wheel::ALL.map(|w| self.z + self.wheel_offset(&pose, machine, w)[2]));
        }
        q
    }

    /// Where the tire of `w` acts, from the centre of mass, world frame: the corner, slid by d
    /// along the chassis z axis when there is a wheel.
    fn wheel_offset(&self, pose: &BodyPose, machine: &Machine, w: Wheel) -> V3 {
        let corner = pose.rotate([machine.wheel_x_m(w), machine.wheel_y_m(w), 0.0]);
        add(corner, pose.rotate(Z), self.d[w.index()])
    }
}

/// Solves a x = b (a square, non-singular) by Gaussian elimination with partial pivoting.
fn solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Vec<f64> {
    let n = b.len();
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs())).unwrap();
        a.swap(c, p);
        b.swap(c, p);
        let (pivot, pivot_b) = (a[c].clone(), b[c]);
        for (row, b_r) in a.iter_mut().zip(b.iter_mut()).skip(c + 1) {
            let f = row[c] / pivot[c];
            for (x, p) in row.iter_mut().zip(&pivot).skip(c) {
                *x -= f * p;
            }
            *b_r -= f * pivot_b;
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    x
}

/// The rate of `s` at time `t_s` on `terrain`.
fn rate(machine: &Machine, terrain: &Terrain, t_s: f64, s: &State) -> State {
    let pose = s.pose();
    let axis = pose.rotate(Z);
    let road = terrain.wheel_heights_m(machine, t_s);
    let road_rate = terrain.wheel_rates_m_s(machine, t_s);
    let body_load = machine.static_loads_n();
    let g = machine.g_m_s2;
    let j = machine.j1_pitch_kg_m2;
    // Unknowns: z'', the world x and y angular accelerations, and (with wheels) the four d''.
    let n = if machine.suspension.is_some() { 7 } else { 3 };
    let mut a = vec![vec![0.0; n]; n];
    let mut b = vec![0.0; n];
    a[0][0] = machine.mass_kg;
    a[1][1] = j;
    a[2][2] = j;
    b[0] = -machine.mass_kg * g;
    for w in Wheel::ALL {
        let i = w.index();
        let rho = s.wheel_offset(&pose, machine, w);
        let unsprung = machine.suspension.as_ref().map(|susp| susp.of(w));
        // The partial velocities of the tire's point in the seven speeds.
        let mut partial = vec![[0.0; 3]; n];
        partial[0] = Z;
        partial[1] = cross([1.0, 0.0, 0.0], rho);
        partial[2] = cross([0.0, 1.0, 0.0], rho);
        let mut velocity = add(add([0.0; 3], Z, s.vz), cross(s.omega, rho), 1.0);
        if unsprung.is_some() {
            partial[3 + i] = axis;
            velocity = add(velocity, axis, s.dd[i]);
        }
        // The tire (eq. 2 on the wheel's or the corner's height): static load, spring and damper.
        let m_u = unsprung.map_or(0.0, |u| u.m_u_kg);
        let deflection = s.z + rho[2] - road[i];
        let tire_n =
            body_load[i] + m_u * g - machine.k_n_m * deflection - machine.c_n_s_m * (velocity[2] - road_rate[i]);
        let external = [0.0, 0.0, tire_n - m_u * g];
        for (b_r, p) in b.iter_mut().zip(&partial) {
            *b_r += dot(*p, external);
        }
        if let Some(u) = unsprung {
            // The strut along the chassis axis, on the wheel: it holds the body's static load at d = 0.
            b[3 + i] += -body_load[i] - u.k_s_n_m * s.d[i] - u.c_s_n_s_m * s.dd[i];
            // The wheel's inertia: its acceleration is the partials times the unknowns, plus the
            // centripetal and Coriolis terms.
            let bias = add(cross(s.omega, cross(s.omega, rho)), cross(s.omega, axis), 2.0 * s.dd[i]);
            for ((row, b_r), p_r) in a.iter_mut().zip(b.iter_mut()).zip(&partial) {
                for (a_rc, p_c) in row.iter_mut().zip(&partial) {
                    *a_rc += m_u * dot(*p_r, *p_c);
                }
                *b_r -= m_u * dot(*p_r, bias);
            }
        }
    }
    let acc = solve(a, b);
    let [qx, qy, qz, qw] = s.quat;
    let w = s.omega;
    // q' = (1/2) (omega, 0) q for a world-frame angular velocity.
    let v = add(cross(w, [qx, qy, qz]), w, qw);
    let mut out = State {
        z: s.vz,
        vz: acc[0],
        quat: [0.5 * v[0], 0.5 * v[1], 0.5 * v[2], -0.5 * dot(w, [qx, qy, qz])],
        omega: [acc[1], acc[2], 0.0],
        d: [0.0; 4],
        dd: [0.0; 4],
    };
    if machine.suspension.is_some() {
        out.d = s.dd;
        out.dd = std::array::from_fn(|i| acc[3 + i]);
    }
    out
}

/// The reference response from rest over `duration_s`, sampled every `dt_s` from t = 0 (the
/// twin's and the model's sample times): one row of q per sample (3 or 7 coordinates).
pub fn exact_geometry_response(machine: &Machine, terrain: &Terrain, duration_s: f64, dt_s: f64) -> Vec<Vec<f64>> {
    assert_eq!(
        machine.j1_pitch_kg_m2, machine.j2_roll_kg_m2,
        "the reference's yaw lock is the constrained dynamics for an isotropic inertia only"
    );
    let samples = (duration_s / dt_s).round() as usize + 1;
    let h = dt_s / STEPS_PER_SAMPLE as f64;
    let mut s = State::REST;
    let mut rows = Vec::with_capacity(samples);
    for k in 0..samples {
        rows.push(s.q(machine));
        for j in 0..STEPS_PER_SAMPLE {
            let t = k as f64 * dt_s + j as f64 * h;
            let k1 = rate(machine, terrain, t, &s);
            let k2 = rate(machine, terrain, t + h / 2.0, &s.plus(&k1, h / 2.0));
            let k3 = rate(machine, terrain, t + h / 2.0, &s.plus(&k2, h / 2.0));
            let k4 = rate(machine, terrain, t + h, &s.plus(&k3, h));
            s = s
                .plus(&k1, h / 6.0)
                .plus(&k2, h / 3.0)
                .plus(&k3, h / 3.0)
                .plus(&k4, h / 6.0);
            let norm = s.quat.iter().map(|x| x * x).sum::<f64>().sqrt();
            s.quat = s.quat.map(|x| x / norm);
        }
    }
    rows
}
