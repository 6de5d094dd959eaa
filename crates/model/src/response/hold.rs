//! The one stepping loop of the exact discrete-time plant, for N coordinates (S = 2N states):
//! x_n+1 = Phi x_n + Gamma1 z_n + Gamma2 (z_n+1 - z_n) + Gu u_n (first-order hold on the road
//! heights, zero-order hold on the actuator forces; derived in [`super::ExactStepper`]'s docs).
//! [`super::ExactStepper`] (N = 3) and [`super::WheeledStepper`] (N = 7) discretize their plant and
//! write their outputs; both step here.

use nalgebra::{SMatrix, SVector, Vector4};
use ridecheck_control::{AccelerationSensor, Controller, Sensed};

use super::RoadInputs;
use crate::plant::LinearPlant;

/// M^-1 K, M^-1 C, M^-1 Kr, G = M^-1 Cr and M^-1 F of a plant, with its own M^-1
/// ([`LinearPlant::inverse_mass`]).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Rates<const N: usize> {
    pub minv_k: SMatrix<f64, N, N>,
    pub minv_c: SMatrix<f64, N, N>,
    pub minv_kr: SMatrix<f64, N, 4>,
    pub g: SMatrix<f64, N, 4>,
    pub minv_f: SMatrix<f64, N, 4>,
}

impl<const N: usize> Rates<N> {
    /// The products of `plant`.
    pub fn of(plant: &impl LinearPlant<N>) -> Rates<N> {
        let minv = plant.inverse_mass();
        Rates {
            minv_k: minv * plant.stiffness(),
            minv_c: minv * plant.damping(),
            minv_kr: minv * plant.road_stiffness(),
            g: minv * plant.road_damping(),
            minv_f: minv * plant.actuator(),
        }
    }

    /// The argument of the step's exponential without the actuator (derived in
    /// [`super::ExactStepper`]'s docs, Van Loan 1978): A h in the top left 2N x 2N block, Bz h in
    /// the road columns 2N..2N+4 and the ramp's identity at (2N, `ramp`).
    pub fn augmented<const A: usize>(&self, dt_s: f64, ramp: usize) -> SMatrix<f64, A, A> {
        let mut aug = SMatrix::<f64, A, A>::zeros();
        aug.fixed_view_mut::<N, N>(0, N)
            .copy_from(&(SMatrix::<f64, N, N>::identity() * dt_s));
        aug.fixed_view_mut::<N, N>(N, 0).copy_from(&(-self.minv_k * dt_s));
        aug.fixed_view_mut::<N, N>(N, N).copy_from(&(-self.minv_c * dt_s));
        aug.fixed_view_mut::<N, 4>(0, 2 * N).copy_from(&(self.g * dt_s));
        aug.fixed_view_mut::<N, 4>(N, 2 * N)
            .copy_from(&((self.minv_kr - self.minv_c * self.g) * dt_s));
        // d(z)/d(tau) = z_n+1 - z_n
        aug.fixed_view_mut::<4, 4>(2 * N, ramp)
            .copy_from(&SMatrix::<f64, 4, 4>::identity());
        aug
    }
}

/// The forces of a step from the state at its start: `law(n, t, q, q', z_r, z_r')`.
pub(crate) type Law<'a, const N: usize> =
    dyn FnMut(usize, f64, &SVector<f64, N>, &SVector<f64, N>, &Vector4<f64>, &Vector4<f64>) -> [f64; 4] + 'a;

/// The exact discrete-time plant at one step h, N coordinates and S = 2N states x = (q, w),
/// w = q' - G z_r (derived in [`super::ExactStepper`]'s docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Hold<const N: usize, const S: usize> {
    /// The output step h, s.
    pub dt_s: f64,
    /// Phi = exp(A h).
    pub phi: SMatrix<f64, S, S>,
    /// Gamma1: the response at t_n+1 to a unit road height held from t_n.
    pub gamma1: SMatrix<f64, S, 4>,
    /// Gamma2: the response at t_n+1 to a unit road height ramping from 0 at t_n to 1 at t_n+1.
    pub gamma2: SMatrix<f64, S, 4>,
    /// Gu: the response at t_n+1 to a unit actuator force held from t_n (zero-order hold).
    pub gamma_u: SMatrix<f64, S, 4>,
    /// G = M^-1 Cr: q' = w + G z_r.
    pub g: SMatrix<f64, N, 4>,
}

impl<const N: usize, const S: usize> Hold<N, S> {
    /// Steps `n_steps` from (q0, q0') at t = 0 with the road at `road(0)`, the forces of each step
    /// `law` at its start (none: passive, no actuator term), and hands every `every`-th sample (from
    /// the first) to `sink`. A force of exactly zero adds nothing to the state, so the passive
    /// controller steps as the open loop does, to the bit.
    #[allow(clippy::too_many_arguments)]
    pub fn run(
        &self,
        road: &dyn Fn(f64) -> RoadInputs,
        q0: &[f64; N],
        qd0: &[f64; N],
        mut law: Option<&mut Law<'_, N>>,
        n_steps: usize,
        every: usize,
        // A kept sample: `(t, q, q', z_r, z_r', u)`, u the forces held from it (none: passive);
        // generic, so that each plant's output rows are inlined into the loop.
        mut sink: impl FnMut(f64, &SVector<f64, N>, &SVector<f64, N>, &Vector4<f64>, &Vector4<f64>, Option<&Vector4<f64>>),
    ) {
        debug_assert_eq!(S, 2 * N, "the state is (q, w)");
        let gamma_now = self.gamma1 - self.gamma2;
        let (z0, mut zd) = road(0.0);
        let mut z = Vector4::from(z0);
        let w0 = SVector::<f64, N>::from(*qd0) - self.g * z;
        let mut x = SVector::<f64, S>::from_fn(|i, _| if i < N { q0[i] } else { w0[i - N] });
        for n in 0..=n_steps {
            let t = n as f64 * self.dt_s;
            let kept = n % every == 0;
            let mut u = None;
            if kept || law.is_some() {
                let q: SVector<f64, N> = x.fixed_rows::<N>(0).into_owned();
                let qd: SVector<f64, N> = x.fixed_rows::<N>(N) + self.g * z;
                let zd = Vector4::from(zd);
                u = law.as_mut().map(|f| Vector4::from(f(n, t, &q, &qd, &z, &zd)));
                if kept {
                    sink(t, &q, &qd, &z, &zd, u.as_ref());
                }
            }
            if n == n_steps {
                break;
            }
            let (z_next, zd_next) = road((n + 1) as f64 * self.dt_s);
            let z_next = Vector4::from(z_next);
            x = self.phi * x + gamma_now * z + self.gamma2 * z_next;
            if let Some(u) = u.filter(|u| *u != Vector4::zeros()) {
                x += self.gamma_u * u;
            }
            z = z_next;
            zd = zd_next;
        }
    }
}

/// The controller of a closed loop: `controller` on the state sensed at the start of every
/// `control_every`-th step, its forces held until the next (zero-order hold); `corner_rows` are
/// the rows b_i of eq. (2).
pub(crate) struct Feedback<'a> {
    pub controller: &'a mut dyn Controller,
    pub control_every: usize,
    pub corner_rows: &'a [[f64; 3]; 4],
}

impl<'a> Feedback<'a> {
    /// The law of either plant: `rates(q', z_r')` are the seven rates the acceleration sensor
    /// differentiates (the body's q' and the wheels' or, without wheel coordinates, the road's
    /// rates under them), `sensed(t, q, q', z_r, z_r')` the state the controller is given, to
    /// which the sensed accelerations are added ([`Sensed::with_accelerations`]).
    #[allow(clippy::type_complexity)]
    pub fn law<const N: usize>(
        self,
        dt_s: f64,
        rates: impl Fn(&SVector<f64, N>, &Vector4<f64>) -> [f64; 7] + 'a,
        sensed: impl Fn(f64, &SVector<f64, N>, &SVector<f64, N>, &Vector4<f64>, &Vector4<f64>) -> Sensed + 'a,
    ) -> impl FnMut(usize, f64, &SVector<f64, N>, &SVector<f64, N>, &Vector4<f64>, &Vector4<f64>) -> [f64; 4] + 'a {
        let Feedback {
            controller,
            control_every,
            corner_rows,
        } = self;
        let mut held = [0.0; 4];
        let mut sensor = AccelerationSensor::new(control_every, dt_s);
        move |n, t, q, qd, z, zd| {
            if sensor.wants(n) {
                let qdd = sensor.observe(n, &rates(qd, zd));
                if n.is_multiple_of(control_every) {
                    let state = sensed(t, q, qd, z, zd).with_accelerations(qdd, corner_rows);
                    held = controller.force_n(&state);
                }
            }
            held
        }
    }
}
