//! Crests of sampled signals: an extreme and its time ([`Crest`]), which side ([`Side`]), the vertex
//! of the parabola through a sampled local extreme and its neighbours ([`parabola_vertex`]), and a
//! streaming tracker of both extremes of a uniformly sampled signal ([`CrestTracker`]), used on the
//! twin's every step ([`TraceCrests`]) where the output trace keeps only every n-th.
//!
//! A crest sampled every h misses the continuous one by up to 1 - cos(p h / 2) of it; the parabola
//! through the three samples around it leaves about (p h)^4 / 24 (3.7e-5 for p = 200 rad/s at
//! h = 1 ms, 3.7e-9 at h = 0.1 ms, measured in the tests).

/// An extreme of a signal and when it occurs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crest {
    /// The value, in the signal's unit.
    pub value: f64,
    /// When, s.
    pub t_s: f64,
}

/// Which extreme.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// The largest value.
    Max,
    /// The smallest value.
    Min,
}

impl Side {
    /// +1 for [`Side::Max`], -1 for [`Side::Min`]: the extreme of x on this side is the max of sign x.
    pub fn sign(self) -> f64 {
        match self {
            Side::Max => 1.0,
            Side::Min => -1.0,
        }
    }
}

/// The vertex of the parabola through (-h, y_prev), (0, y_mid), (h, y_next) for a local maximum at
/// the middle sample: (offset of the vertex from the middle sample in units of h, within [-1/2, 1/2];
/// its value). A triple that is not concave gives (0, y_mid).
pub fn parabola_vertex(y_prev: f64, y_mid: f64, y_next: f64) -> (f64, f64) {
    let curvature = y_prev - 2.0 * y_mid + y_next;
    if curvature >= 0.0 {
        return (0.0, y_mid);
    }
    let offset = (0.5 * (y_prev - y_next) / curvature).clamp(-0.5, 0.5);
    (offset, y_mid - 0.125 * (y_prev - y_next).powi(2) / curvature)
}

/// Both extremes of a signal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremes {
    /// The largest value.
    pub max: Crest,
    /// The smallest value.
    pub min: Crest,
}

impl Extremes {
    /// The extreme on `side`.
    pub fn on(&self, side: Side) -> Crest {
        match side {
            Side::Max => self.max,
            Side::Min => self.min,
        }
    }

    /// The largest magnitude, max(|max|, |min|).
    pub fn abs_peak(&self) -> f64 {
        self.max.value.abs().max(self.min.value.abs())
    }
}

/// Both extremes of a signal sampled at a uniform step, refined by [`parabola_vertex`] at every
/// sampled local extreme (the end samples count as they are), fed one sample at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrestTracker {
    last: [(f64, f64); 2],
    count: usize,
    max: Crest,
    min: Crest,
}

impl Default for CrestTracker {
    fn default() -> Self {
        CrestTracker {
            last: [(0.0, 0.0); 2],
            count: 0,
            max: Crest {
                value: f64::NEG_INFINITY,
                t_s: 0.0,
            },
            min: Crest {
                value: f64::INFINITY,
                t_s: 0.0,
            },
        }
    }
}

impl CrestTracker {
    /// Adds the sample y at t (times increasing by a constant step).
    pub fn push(&mut self, t_s: f64, y: f64) {
        match self.count {
            0 => self.offer_point(t_s, y),
            1 => {}
            _ => {
                let [(t0, y0), (t1, y1)] = self.last;
                let h = t1 - t0;
                for side in [Side::Max, Side::Min] {
                    let s = side.sign();
                    if s * y1 >= s * y0 && s * y1 >= s * y {
                        let (offset, v) = parabola_vertex(s * y0, s * y1, s * y);
                        self.offer(side, s * v, t1 + offset * h);
                    }
                }
            }
        }
        self.last = [self.last[1], (t_s, y)];
        self.count += 1;
    }

    /// The extremes over every sample pushed (the last sample counted as it is). An empty tracker
    /// gives 0 at t = 0.
    pub fn finish(&self) -> Extremes {
        if self.count == 0 {
            let zero = Crest { value: 0.0, t_s: 0.0 };
            return Extremes { max: zero, min: zero };
        }
        let mut done = *self;
        let (t, y) = self.last[1];
        done.offer_point(t, y);
        Extremes {
            max: done.max,
            min: done.min,
        }
    }

    fn offer_point(&mut self, t_s: f64, y: f64) {
        self.offer(Side::Max, y, t_s);
        self.offer(Side::Min, y, t_s);
    }

    fn offer(&mut self, side: Side, value: f64, t_s: f64) {
        let best = match side {
            Side::Max => &mut self.max,
            Side::Min => &mut self.min,
        };
        if side.sign() * value > side.sign() * best.value {
            *best = Crest { value, t_s };
        }
    }
}

/// The extremes of a trace's signals (q, q'' and the tire forces), taken on every step of a run
/// rather than on the output samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceCrests {
    /// q = (z, th1, th2).
    pub q: [Extremes; 3],
    /// q''.
    pub qdd: [Extremes; 3],
    /// Total tire forces, N.
    pub tire_force_n: [Extremes; 4],
}

/// Feeds [`TraceCrests`] one sample at a time.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TraceCrestTracker {
    q: [CrestTracker; 3],
    qdd: [CrestTracker; 3],
    tire_force_n: [CrestTracker; 4],
}

impl TraceCrestTracker {
    /// Adds q and the tire forces at t.
    pub fn push_state(&mut self, t_s: f64, q: [f64; 3], tire_force_n: [f64; 4]) {
        for (tr, y) in self.q.iter_mut().zip(q) {
            tr.push(t_s, y);
        }
        for (tr, y) in self.tire_force_n.iter_mut().zip(tire_force_n) {
            tr.push(t_s, y);
        }
    }

    /// Adds q'' at t (it may lag the state by a step: it is known once the next state is).
    pub fn push_qdd(&mut self, t_s: f64, qdd: [f64; 3]) {
        for (tr, y) in self.qdd.iter_mut().zip(qdd) {
            tr.push(t_s, y);
        }
    }

    /// The extremes so far.
    pub fn finish(&self) -> TraceCrests {
        TraceCrests {
            q: self.q.map(|t| t.finish()),
            qdd: self.qdd.map(|t| t.finish()),
            tire_force_n: self.tire_force_n.map(|t| t.finish()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The vertex of a parabola sampled exactly: rounding of a few operations.
    const VERTEX_TOL: f64 = 1e-12;

    #[test]
    fn parabola_vertex_of_an_exact_parabola() {
        // y = 2 - 3 (x - 0.3)^2 at x = -1, 0, 1.
        let f = |x: f64| 2.0 - 3.0 * (x - 0.3) * (x - 0.3);
        let (offset, value) = parabola_vertex(f(-1.0), f(0.0), f(1.0));
        assert!((offset - 0.3).abs() < VERTEX_TOL, "{offset}");
        assert!((value - 2.0).abs() < VERTEX_TOL, "{value}");
        assert_eq!(parabola_vertex(1.0, 1.0, 1.0), (0.0, 1.0));
    }

    /// The tracker's crests of cos(p t) against 1 at two steps: the parabola's error (p h)^4 / 24 is
    /// below these bounds (measured 3.7e-5 at p h = 0.2, 3.7e-9 at p h = 0.02); the raw samples miss
    /// by up to (p h)^2 / 8.
    #[test]
    fn tracker_refines_crests_of_a_cosine() {
        let p = 200.0;
        for (h, bound) in [(1e-3, 4e-5), (1e-4, 4e-9)] {
            let mut tr = CrestTracker::default();
            // Start off-crest so that no sample lands on a crest.
            let phase = 0.37 * p * h;
            for i in 0..2000 {
                let t = i as f64 * h;
                tr.push(t, (p * t + phase).cos() * 2.0);
            }
            let e = tr.finish();
            assert!((e.max.value / 2.0 - 1.0).abs() < bound, "h = {h}: {e:?}");
            assert!((e.min.value / 2.0 + 1.0).abs() < bound, "h = {h}: {e:?}");
            // The crest times are where cos(p t + phase) = +-1.
            let err_t = ((p * e.max.t_s + phase) / std::f64::consts::TAU).fract();
            let err_t = err_t.min(1.0 - err_t) * std::f64::consts::TAU / p;
            assert!(err_t < 0.01 * h, "h = {h}: crest time off by {err_t:e} s");
        }
    }

    #[test]
    fn end_samples_count_as_they_are() {
        let mut tr = CrestTracker::default();
        for i in 0..10 {
            tr.push(i as f64, i as f64);
        }
        let e = tr.finish();
        assert_eq!(e.max, Crest { value: 9.0, t_s: 9.0 });
        assert_eq!(e.min, Crest { value: 0.0, t_s: 0.0 });
    }
}
