//! The actuator of the paper's 3-DOF machine in the exact stepper: its zero-order-hold input
//! matrix and the closed loop (the actuator in parallel with each tire, the massless-wheel limit).

use nalgebra::{SMatrix, Vector3, Vector4};
use ridecheck_control::{ActuatorTrace, Sensed};
use ridecheck_machine::{InitialState, Trace};

use super::hold::Feedback;
use super::{ExactStepper, Matrix3x4, Matrix6x4, RoadInputs};

impl ExactStepper {
    /// The closed loop of [`super::Stepper::run_closed_loop_every`] on the paper's 3-DOF machine,
    /// into `trace` and `actuators`: the actuator forces u_i in parallel with each tire (between
    /// body corner i and the road: the limit of a massless wheel, generalized force F3 u = B^T u,
    /// [`Hold::gamma_u`](super::Hold::gamma_u) of [`ExactStepper::hold`]), sensed by [`Sensed::from_body_state`] of q, q' and the road
    /// heights and rates. The trace is the one [`ExactStepper::run_every`] writes, its q'' with the
    /// actuator's share M^-1 B^T u; `tire_force_n` stays the tire's alone; the actuator's
    /// extension rate is the tire deflection rate delta' = B q' - z_r'. A force that is zero adds
    /// nothing, so the passive controller gives `run_every`'s trace to the bit.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn closed_loop_into(
        &self,
        trace: &mut Trace,
        actuators: &mut ActuatorTrace,
        inputs: &dyn Fn(f64) -> RoadInputs,
        feedback: Feedback<'_>,
        initial: InitialState,
        n_steps: usize,
        every: usize,
    ) {
        let rows = feedback.corner_rows;
        let rates = |qd: &Vector3<f64>, zd: &Vector4<f64>| [qd[0], qd[1], qd[2], zd[0], zd[1], zd[2], zd[3]];
        let sensed = move |t: f64, q: &Vector3<f64>, qd: &Vector3<f64>, z: &Vector4<f64>, zd: &Vector4<f64>| {
            Sensed::from_body_state(t, &(*q).into(), &(*qd).into(), &(*z).into(), &(*zd).into(), rows)
        };
        let mut law = feedback.law(self.hold.dt_s, rates, sensed);
        self.drive(trace, Some(actuators), inputs, Some(&mut law), initial, n_steps, every);
    }
}

/// The actuator's exact zero-order-hold input matrix Gu from M^-1 F3 (F3 = B^T: +u_i on corner i,
/// eq. 2's rows): the top right 6x4 block of exp([[A h, Bu h], [0, 0]]) with Bu = [0; M^-1 B^T]
/// (Van Loan 1978), A h the top left block of `aug` (whose norm [`check_exponential`] has bounded).
/// Its own 10x10 exponential, so that Phi, Gamma1 and Gamma2 are those of the open loop to the bit.
/// The block is linear in Bu: Bu h is scaled by a power of two to a 1-norm <= 1 (exact), so the
/// argument's norm stays within the one checked, and the block scaled back.
pub(super) fn actuator_input(minv_f: &Matrix3x4, aug: &SMatrix<f64, 14, 14>, dt_s: f64) -> Matrix6x4 {
    let bu = minv_f * dt_s;
    let norm_1 = (0..4)
        .map(|j| bu.column(j).iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0f64, f64::max);
    let scale = if norm_1 > 1.0 {
        2f64.powi(-(norm_1.log2().ceil() as i32))
    } else {
        1.0
    };
    let mut held = SMatrix::<f64, 10, 10>::zeros();
    held.fixed_view_mut::<6, 6>(0, 0)
        .copy_from(&aug.fixed_view::<6, 6>(0, 0));
    held.fixed_view_mut::<3, 4>(3, 6).copy_from(&(bu * scale));
    held.exp().fixed_view::<6, 4>(0, 6).into_owned() / scale
}
