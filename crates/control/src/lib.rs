//! Feedback of the actuator forces: what a controller senses ([`Sensed`]), the [`Controller`] trait
//! both models call, the classical laws ([`Passive`], [`Skyhook`], [`Groundhook`]), the actuator
//! between them and the machine ([`ActuatorChannel`]: saturation and a first-order lag) and its
//! power ([`ActuatorPower`]).
//!
//! The actuator force u_i acts between body corner i and wheel i, equal and opposite, positive
//! pushing them apart (`docs/seven-dof.md`, the actuator input matrix E_u = [B^T; -I4]). A
//! controller sees only what sensors on a real machine give: the body's rates, the vertical
//! velocity of each corner and each wheel, and the suspension travel and its rate, sampled at the
//! start of a control period; its forces are then held over the period (zero-order hold), so a
//! controller never sees the effect of the force it is computing (no algebraic loop).
//!
//! - [`Skyhook`] (Karnopp, Crosby & Harwood, "Vibration control using semi-active force
//!   generators", J. Eng. Ind. 96(2), 1974, 619-626): a damper from each body corner to a fixed
//!   "sky", `u_i = -c_sky v_corner,i`.
//! - [`Groundhook`] (Valasek, Novak, Sika & Vaculin, "Extended ground-hook - new concept of
//!   semi-active control of truck's suspension", Vehicle System Dynamics 27, 1997, 289-303): a
//!   damper from each wheel to the ground's reference, acting on the wheel, `u_i = +c_ground v_wheel,i`
//!   (the wheel feels -u_i).
//!
//! This crate sits above `ridecheck-machine` (it needs only its number formatter and its wheel
//! order) and below both models, which call the same [`Controller`] in closed loop.

#![deny(missing_docs)]

use ridecheck_machine::{KeyError, show};

/// What a controller senses at the start of a control period (wheel order of [`ridecheck_machine::Wheel`]).
///
/// The classical laws use only what a real machine's sensors give directly: the body's rates, the
/// corner and wheel velocities, the suspension travel and its rate. A full-state law (LQR) also
/// reads `q`, `qd` and the road under each wheel (`road_m`): on a machine these come from an
/// observer over the accelerometers and ride-height sensors; both models hand over their own
/// state, the twin its sampled rigid bodies, never the analytic model's.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sensed {
    /// Time, s.
    pub t_s: f64,
    /// The state q = (z, th1, th2, z_fd, z_fs, z_sd, z_ss) about static equilibrium, m and rad; on
    /// a machine without a suspension (actuator in parallel with the tire, the limit of a massless
    /// wheel) the wheel heights are the road's under each corner.
    pub q: [f64; 7],
    /// Its rates q'.
    pub qd: [f64; 7],
    /// Its accelerations over the last step, (q'(t) - q'(t - dt)) / dt: what an accelerometer
    /// averaged over the step reads, the same estimator in both models ([`AccelerationSensor`]);
    /// zero at the first control instant, which has no step before it.
    pub qdd: [f64; 7],
    /// The vertical acceleration of each body corner, b_i . q_b'' (eq. 2's rows), m/s^2.
    pub corner_az_m_s2: [f64; 4],
    /// The vertical acceleration of each wheel (on the paper's machine, the road's), m/s^2.
    pub wheel_az_m_s2: [f64; 4],
    /// Road height under each wheel, m.
    pub road_m: [f64; 4],
    /// The body's rates (z', th1', th2'), m/s and rad/s.
    pub body_qd: [f64; 3],
    /// Vertical velocity of each body corner, b_i . q_b' (eq. 2's corner rows), m/s.
    pub corner_vz_m_s: [f64; 4],
    /// Vertical velocity of each wheel, m/s.
    pub wheel_vz_m_s: [f64; 4],
    /// Suspension travel (extension, corner above wheel) from the static position, m.
    pub travel_m: [f64; 4],
    /// Its rate, m/s.
    pub travel_rate_m_s: [f64; 4],
}

impl Sensed {
    /// The sensed quantities of a 7-DOF state: the body's q_b, q_b', the wheels' z_w, z_w'
    /// (`q = (z, th1, th2, z_fd, z_fs, z_sd, z_ss)`) and the road under the wheels, with
    /// `corner_rows` the rows b_i of eq. (2) ([`ridecheck_machine::Machine::corner_row`]).
    pub fn from_state(t_s: f64, q: &[f64; 7], qd: &[f64; 7], road_m: &[f64; 4], corner_rows: &[[f64; 3]; 4]) -> Sensed {
        let dot = |b: &[f64; 3], v: &[f64; 7]| b[0] * v[0] + b[1] * v[1] + b[2] * v[2];
        Sensed {
            t_s,
            q: *q,
            qd: *qd,
            qdd: [0.0; 7],
            corner_az_m_s2: [0.0; 4],
            wheel_az_m_s2: [0.0; 4],
            road_m: *road_m,
            body_qd: [qd[0], qd[1], qd[2]],
            corner_vz_m_s: corner_rows.map(|b| dot(&b, qd)),
            wheel_vz_m_s: [qd[3], qd[4], qd[5], qd[6]],
            travel_m: std::array::from_fn(|i| dot(&corner_rows[i], q) - q[3 + i]),
            travel_rate_m_s: std::array::from_fn(|i| dot(&corner_rows[i], qd) - qd[3 + i]),
        }
    }

    /// These quantities with the accelerations `qdd` (of q = (z, th1, th2, wheels)), the corners'
    /// formed with `corner_rows` as the velocities are.
    pub fn with_accelerations(mut self, qdd: [f64; 7], corner_rows: &[[f64; 3]; 4]) -> Sensed {
        self.qdd = qdd;
        self.corner_az_m_s2 = corner_rows.map(|b| b[0] * qdd[0] + b[1] * qdd[1] + b[2] * qdd[2]);
        self.wheel_az_m_s2 = [qdd[3], qdd[4], qdd[5], qdd[6]];
        self
    }

    /// The sensed quantities of the paper's 3-DOF machine, whose actuator acts in parallel with each
    /// tire between the body corner and the road (the limit of a massless wheel): the "wheel" is
    /// the tire's contact point, so its height and velocity are the road's and the travel is the
    /// tire's deflection delta_i of eq. (2).
    pub fn from_body_state(
        t_s: f64,
        q: &[f64; 3],
        qd: &[f64; 3],
        road_m: &[f64; 4],
        road_rate_m_s: &[f64; 4],
        corner_rows: &[[f64; 3]; 4],
    ) -> Sensed {
        let seven = |b: &[f64; 3], w: &[f64; 4]| [b[0], b[1], b[2], w[0], w[1], w[2], w[3]];
        Sensed::from_state(t_s, &seven(q, road_m), &seven(qd, road_rate_m_s), road_m, corner_rows)
    }
}

/// Per sample of a closed-loop run (the same samples as its Trace).
///
/// Written by both models' closed-loop entry points (`ridecheck_model::try_closed_loop_response_every`,
/// `ridecheck_twin::simulate_closed_loop`) for both machines. On the 7-DOF machine the actuator
/// acts between body corner i and wheel i; on the paper's 3-DOF machine (no `[suspension]`) it acts
/// in parallel with tire i, between the body corner and the road (the limit of a massless wheel),
/// so its extension is the tire's deflection delta_i = b_i . q - z_r,i of eq. (2) (`b_i` the corner
/// rows, [`ridecheck_machine::Machine::corner_row`]). Power: [`ActuatorPower::of`] on `force_n` and
/// `extension_rate_m_s` of one corner.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ActuatorTrace {
    /// Actuator force held from this sample on, N (u>0 pushes corner and wheel/road apart).
    pub force_n: Vec<[f64; 4]>,
    /// The actuator's extension rate s' (7-DOF: suspension travel rate; 3-DOF: tire deflection rate), m/s.
    pub extension_rate_m_s: Vec<[f64; 4]>,
}

impl ActuatorTrace {
    /// An empty trace with room for `samples` samples.
    pub fn with_capacity(samples: usize) -> ActuatorTrace {
        ActuatorTrace {
            force_n: Vec::with_capacity(samples),
            extension_rate_m_s: Vec::with_capacity(samples),
        }
    }

    /// Bytes one sample takes (destructured, as [`Trace::bytes_per_sample`](ridecheck_machine::Trace::bytes_per_sample)).
    pub fn bytes_per_sample() -> usize {
        fn element<T>(_: &[T]) -> usize {
            std::mem::size_of::<T>()
        }
        let ActuatorTrace {
            force_n,
            extension_rate_m_s,
        } = ActuatorTrace::default();
        element(&force_n) + element(&extension_rate_m_s)
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.force_n.len()
    }

    /// Whether it holds no sample.
    pub fn is_empty(&self) -> bool {
        self.force_n.is_empty()
    }

    /// Appends one sample.
    pub fn push(&mut self, force_n: [f64; 4], extension_rate_m_s: [f64; 4]) {
        self.force_n.push(force_n);
        self.extension_rate_m_s.push(extension_rate_m_s);
    }

    /// The power of each actuator over the run ([`ActuatorPower::of`], wheel order).
    pub fn power(&self) -> [ActuatorPower; 4] {
        std::array::from_fn(|i| {
            ActuatorPower::of(
                self.force_n.iter().map(|u| u[i]),
                self.extension_rate_m_s.iter().map(|v| v[i]),
            )
        })
    }
}

/// The accelerations a closed loop senses: the backward difference of q' over the step before each
/// control instant, in both models the same (the twin has no acceleration of its own; the model's
/// exact q'' jumps with the held forces at the instant itself). A loop calls [`Self::wants`] at
/// every step and [`Self::observe`] where it says yes.
#[derive(Debug, Clone)]
pub struct AccelerationSensor {
    every: usize,
    dt_s: f64,
    before: Option<(usize, [f64; 7])>,
}

impl AccelerationSensor {
    /// A sensor for a control period of `every` steps of `dt_s`.
    pub fn new(every: usize, dt_s: f64) -> AccelerationSensor {
        AccelerationSensor {
            every: every.max(1),
            dt_s,
            before: None,
        }
    }

    /// Whether the state at step `n` is needed: a control instant or the step before one.
    pub fn wants(&self, n: usize) -> bool {
        n.is_multiple_of(self.every) || (n + 1).is_multiple_of(self.every)
    }

    /// Records q' at step `n`; at a control instant returns the accelerations over the last step
    /// (zero when the step before was not recorded: the first instant).
    pub fn observe(&mut self, n: usize, qd: &[f64; 7]) -> [f64; 7] {
        let qdd = match self.before {
            Some((m, before)) if m + 1 == n => std::array::from_fn(|i| (qd[i] - before[i]) / self.dt_s),
            _ => [0.0; 7],
        };
        self.before = Some((n, *qd));
        qdd
    }
}

/// A feedback law for the four actuator forces: called once per control period, in time order, by
/// both models; it may keep state (filters, integrators) between calls.
pub trait Controller {
    /// A short name for reports (`skyhook`).
    fn name(&self) -> &str;
    /// The forces u_i, N (positive pushing corner and wheel apart), to hold over the coming period.
    fn force_n(&mut self, sensed: &Sensed) -> [f64; 4];
}

impl<C: Controller + ?Sized> Controller for Box<C> {
    fn name(&self) -> &str {
        (**self).name()
    }
    fn force_n(&mut self, sensed: &Sensed) -> [f64; 4] {
        (**self).force_n(sensed)
    }
}

/// No actuator force: the passive machine.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Passive;

impl Controller for Passive {
    fn name(&self) -> &str {
        "passive"
    }
    fn force_n(&mut self, _: &Sensed) -> [f64; 4] {
        [0.0; 4]
    }
}

/// Skyhook damping of the body corners: `u_i = -c_sky,i v_corner,i`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Skyhook {
    /// The sky damper of each corner, N s/m (>= 0).
    pub c_sky_n_s_m: [f64; 4],
}

impl Controller for Skyhook {
    fn name(&self) -> &str {
        "skyhook"
    }
    fn force_n(&mut self, s: &Sensed) -> [f64; 4] {
        std::array::from_fn(|i| -self.c_sky_n_s_m[i] * s.corner_vz_m_s[i])
    }
}

/// Groundhook damping of the wheels: `u_i = +c_ground,i v_wheel,i` (the wheel feels -u_i).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Groundhook {
    /// The ground damper of each wheel, N s/m (>= 0).
    pub c_ground_n_s_m: [f64; 4],
}

impl Controller for Groundhook {
    fn name(&self) -> &str {
        "groundhook"
    }
    fn force_n(&mut self, s: &Sensed) -> [f64; 4] {
        std::array::from_fn(|i| self.c_ground_n_s_m[i] * s.wheel_vz_m_s[i])
    }
}

/// The settings of an actuator channel ([`ActuatorChannel`]), checked once where they are read
/// ([`ActuatorSettings::new`]): a scenario's `[controller]` keys `force_limit_n`, `lag_s` and
/// `control_dt_s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActuatorSettings {
    /// Largest force magnitude, N (> 0; infinite: no limit).
    pub force_limit_n: f64,
    /// First-order lag, s (>= 0; 0: none).
    pub lag_s: f64,
    /// The control period T, s (> 0).
    pub period_s: f64,
}

impl ActuatorSettings {
    /// The settings, or why not (a limit <= 0, a negative lag, a period <= 0: each named by its
    /// scenario key).
    pub fn new(force_limit_n: f64, lag_s: f64, period_s: f64) -> Result<ActuatorSettings, KeyError> {
        if force_limit_n.is_nan() || force_limit_n <= 0.0 {
            return Err(KeyError::new(
                "force_limit_n",
                format!("must be > 0 N, found {}", show(force_limit_n)),
            ));
        }
        if !(lag_s.is_finite() && lag_s >= 0.0) {
            return Err(KeyError::new(
                "lag_s",
                format!("must be a number >= 0 s, found {}", show(lag_s)),
            ));
        }
        // The period's own rule is control_every's, with its message; its step is checked there.
        if !(period_s.is_finite() && period_s > 0.0) {
            let why = ControlPeriodError::NotPositive { control_dt_s: period_s };
            return Err(KeyError::new("control_dt_s", why.to_string()));
        }
        Ok(ActuatorSettings {
            force_limit_n,
            lag_s,
            period_s,
        })
    }
}

/// The actuator between a controller and the machine: the commanded forces limited to
/// +-`force_limit_n` (saturation), then through a first-order lag of time constant `lag_s`
/// (`tau u' = u_cmd - u`), sampled at the control period `period_s`: over each period the lag is
/// solved exactly for the command held, `u_k+1 = u_cmd + (u_k - u_cmd) exp(-T / tau)`, and the force
/// of the period is u_k+1 (the actuator's state at its end, held; a discrete lag, the same in both
/// models). `lag_s` = 0 is no lag; `force_limit_n` infinite is no limit.
#[derive(Debug, Clone)]
pub struct ActuatorChannel<C> {
    /// The controller whose commands the actuator follows.
    pub controller: C,
    /// Its limit, lag and period.
    pub settings: ActuatorSettings,
    /// The actuator's forces now.
    state_n: [f64; 4],
    /// Periods in which a command exceeded the limit, and periods in all.
    saturated: (usize, usize),
}

impl<C: Controller> ActuatorChannel<C> {
    /// A channel on `controller`, or why not (a limit <= 0, a negative lag, a period <= 0: each
    /// named by its scenario key).
    pub fn new(controller: C, force_limit_n: f64, lag_s: f64, period_s: f64) -> Result<Self, KeyError> {
        Ok(ActuatorChannel::with_settings(
            controller,
            ActuatorSettings::new(force_limit_n, lag_s, period_s)?,
        ))
    }

    /// A channel on `controller` with settings already checked.
    pub fn with_settings(controller: C, settings: ActuatorSettings) -> Self {
        ActuatorChannel {
            controller,
            settings,
            state_n: [0.0; 4],
            saturated: (0, 0),
        }
    }

    /// The share of control periods in which some command exceeded the force limit.
    pub fn saturated_share(&self) -> f64 {
        if self.saturated.1 == 0 {
            0.0
        } else {
            self.saturated.0 as f64 / self.saturated.1 as f64
        }
    }
}

impl<C: Controller> Controller for ActuatorChannel<C> {
    fn name(&self) -> &str {
        self.controller.name()
    }
    fn force_n(&mut self, sensed: &Sensed) -> [f64; 4] {
        let command = self.controller.force_n(sensed);
        let ActuatorSettings {
            force_limit_n: limit,
            lag_s,
            period_s,
        } = self.settings;
        self.saturated.1 += 1;
        if command.iter().any(|u| u.abs() > limit) {
            self.saturated.0 += 1;
        }
        let keep = if lag_s > 0.0 { (-period_s / lag_s).exp() } else { 0.0 };
        for (u, cmd) in self.state_n.iter_mut().zip(command) {
            let target = cmd.clamp(-limit, limit);
            *u = target + (*u - target) * keep;
        }
        self.state_n
    }
}

/// Power of an actuator over a run: P = u s', u the force (positive pushing corner and wheel apart)
/// and s' the suspension's extension rate, positive when the actuator does work on the machine.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActuatorPower {
    /// Mean of P over the run, W.
    pub mean_w: f64,
    /// Largest |P|, W.
    pub peak_w: f64,
    /// The share of the energy the actuator takes back (P < 0) of all it handles:
    /// integral of max(-P, 0) over the integral of |P|; 0 when no power flows.
    pub regenerative_share: f64,
}

impl ActuatorPower {
    /// The power of one actuator from its force and the extension rate at the same samples (the
    /// samples equally spaced: each stands for the same time).
    pub fn of(force_n: impl Iterator<Item = f64>, extension_rate_m_s: impl Iterator<Item = f64>) -> ActuatorPower {
        let (mut sum, mut peak, mut back, mut all, mut n) = (0.0, 0.0f64, 0.0, 0.0, 0usize);
        for (u, v) in force_n.zip(extension_rate_m_s) {
            let p = u * v;
            sum += p;
            peak = peak.max(p.abs());
            all += p.abs();
            back += (-p).max(0.0);
            n += 1;
        }
        ActuatorPower {
            mean_w: if n == 0 { 0.0 } else { sum / n as f64 },
            peak_w: peak,
            regenerative_share: if all > 0.0 { back / all } else { 0.0 },
        }
    }
}

/// Steps of `dt_s` per control period `control_dt_s` (its zero-order hold), or why not: the period
/// must be a positive whole number of steps (a control rate above the step rate cannot be held).
pub fn control_every(control_dt_s: f64, dt_s: f64) -> Result<usize, ControlPeriodError> {
    let ratio = control_dt_s / dt_s;
    let every = ratio.round();
    if !(control_dt_s.is_finite() && control_dt_s > 0.0) {
        return Err(ControlPeriodError::NotPositive { control_dt_s });
    }
    if every < 1.0 || (ratio - every).abs() > 1e-6 * ratio {
        return Err(ControlPeriodError::NotWholeSteps { control_dt_s, dt_s });
    }
    Ok(every as usize)
}

/// Why a control period cannot be held by a stepper ([`control_every`]).
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum ControlPeriodError {
    /// Not a number > 0.
    #[error("the control period must be a number > 0 s, found {}", show(*control_dt_s))]
    NotPositive {
        /// The period, s.
        control_dt_s: f64,
    },
    /// Not a whole number (>= 1) of steps.
    #[error(
        "the control period {} s must be a whole number (>= 1) of time steps dt = {} s: \
         a control rate above the step rate, or between two steps, cannot be held",
        show(*control_dt_s),
        show(*dt_s)
    )]
    NotWholeSteps {
        /// The period, s.
        control_dt_s: f64,
        /// The step, s.
        dt_s: f64,
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_laws_oppose_the_motion_they_damp() {
        let rows = [[1.0, 2.0, -1.0], [1.0, 2.0, 1.0], [1.0, -2.0, -1.0], [1.0, -2.0, 1.0]];
        let s = Sensed::from_state(0.5, &[0.0; 7], &[0.1, 0.0, 0.0, 0.2, 0.0, 0.0, 0.0], &[0.0; 4], &rows);
        assert_eq!(s.corner_vz_m_s, [0.1; 4]);
        assert_eq!(s.travel_rate_m_s, [-0.1, 0.1, 0.1, 0.1]);
        let sky = Skyhook { c_sky_n_s_m: [1e3; 4] }.force_n(&s);
        // The body rises: the corners are pulled down (u < 0 draws corner and wheel together).
        assert!(sky.iter().all(|&u| u < 0.0), "{sky:?}");
        let ground = Groundhook {
            c_ground_n_s_m: [1e3; 4],
        }
        .force_n(&s);
        // The front-right wheel rises: it is pushed down (u > 0 pushes it away from the corner).
        assert!(ground[0] > 0.0 && ground[1] == 0.0, "{ground:?}");
        assert_eq!(Passive.force_n(&s), [0.0; 4]);
    }

    #[test]
    fn the_channel_limits_and_lags_the_commands() {
        struct Constant(f64);
        impl Controller for Constant {
            fn name(&self) -> &str {
                "constant"
            }
            fn force_n(&mut self, _: &Sensed) -> [f64; 4] {
                [self.0, -self.0, 0.5 * self.0, 0.0]
            }
        }
        let s = Sensed::default();
        let mut limited = ActuatorChannel::new(Constant(5e3), 2e3, 0.0, 1e-3).unwrap();
        assert_eq!(limited.force_n(&s), [2e3, -2e3, 2e3, 0.0]);
        assert_eq!(limited.saturated_share(), 1.0);
        // tau = 10 ms, T = 1 ms: after k periods 1 - exp(-k T / tau) of the step.
        let mut lagged = ActuatorChannel::new(Constant(1e3), f64::INFINITY, 1e-2, 1e-3).unwrap();
        let mut u = [0.0; 4];
        for _ in 0..10 {
            u = lagged.force_n(&s);
        }
        assert!((u[0] - 1e3 * (1.0 - (-1.0f64).exp())).abs() < 1e-9, "{u:?}");
        assert_eq!(lagged.saturated_share(), 0.0);
        assert_eq!(
            ActuatorChannel::new(Passive, 0.0, 0.0, 1e-3).unwrap_err().key,
            "force_limit_n"
        );
        assert_eq!(ActuatorChannel::new(Passive, 1e3, -1.0, 1e-3).unwrap_err().key, "lag_s");
        assert_eq!(
            ActuatorChannel::new(Passive, 1e3, 0.0, 0.0).unwrap_err().key,
            "control_dt_s"
        );
    }

    #[test]
    fn power_is_force_times_extension_rate_and_its_regenerative_share() {
        // A damper-like force (u = -c s') only takes energy back; a force with the motion only gives.
        let rate = [0.1, -0.2, 0.3, -0.1];
        let damper = ActuatorPower::of(rate.iter().map(|v| -1e3 * v), rate.iter().copied());
        assert!(damper.mean_w < 0.0 && damper.regenerative_share == 1.0, "{damper:?}");
        assert_eq!(damper.peak_w, 1e3 * 0.3 * 0.3);
        let pushing = ActuatorPower::of(rate.iter().map(|v| 1e3 * v), rate.iter().copied());
        assert_eq!(pushing.regenerative_share, 0.0);
        assert_eq!(
            ActuatorPower::of([0.0; 3].into_iter(), rate.into_iter()).regenerative_share,
            0.0
        );
    }

    #[test]
    fn the_sensed_acceleration_is_the_backward_difference_over_the_step_before_an_instant() {
        let mut s = AccelerationSensor::new(3, 0.5);
        let wanted: Vec<usize> = (0..7).filter(|&n| s.wants(n)).collect();
        assert_eq!(wanted, [0, 2, 3, 5, 6]);
        let qd = |n: usize| [n as f64 * n as f64; 7];
        assert_eq!(s.observe(0, &qd(0)), [0.0; 7]);
        s.observe(2, &qd(2));
        // (9 - 4) / 0.5
        assert_eq!(s.observe(3, &qd(3))[0], 10.0);
    }

    #[test]
    fn the_control_period_is_a_whole_number_of_steps() {
        assert_eq!(control_every(1e-3, 1e-4), Ok(10));
        assert_eq!(control_every(1e-4, 1e-4), Ok(1));
        assert!(
            control_every(5e-5, 1e-4)
                .unwrap_err()
                .to_string()
                .contains("above the step rate")
        );
        assert!(control_every(1.5e-4, 1e-4).is_err());
        assert!(control_every(0.0, 1e-4).is_err());
        assert!(control_every(f64::NAN, 1e-4).is_err());
    }
}
