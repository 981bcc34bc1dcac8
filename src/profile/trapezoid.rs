//! One axis of a move: a rest-to-rest trapezoidal velocity profile in closed form.

/// Position, velocity and acceleration of a reference at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Displacement from the start position \[m\].
    pub position: f64,
    /// Velocity \[m/s\].
    pub velocity: f64,
    /// Acceleration \[m/s^2\]; at a corner, the value of the segment that starts there.
    pub acceleration: f64,
}

/// A move from rest at 0 to rest at `distance`: accelerate at `a_max`, cruise at `v_max`,
/// decelerate at `a_max`. A move too short to reach `v_max` has no cruise (a triangular
/// profile with peak velocity sqrt(a_max |distance|)); a negative distance is the mirror
/// image of the positive one; a zero distance does not move.
///
/// Time `tau` is measured from the start of the move. Position is piecewise quadratic,
/// velocity piecewise linear and both continuous; acceleration is piecewise constant and
/// right-continuous: `a_max` from `tau = 0`, 0 from the end of the ramp, `-a_max` from
/// the start of the deceleration, 0 from the end of the move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trapezoid {
    /// +1 for a forward move (or none), -1 for a backward one.
    sign: f64,
    /// |distance|.
    length: f64,
    /// The acceleration on the ramps, `a_max`.
    accel: f64,
    /// The cruise velocity, or the peak of a triangular profile.
    peak: f64,
    /// Duration of each ramp.
    ramp: f64,
    /// Duration of the cruise, zero for a triangular profile.
    cruise: f64,
}

impl Trapezoid {
    /// The profile over `distance` with the limits `v_max` and `a_max`. The caller has
    /// checked that `distance` is finite and the limits finite and > 0
    /// ([`ProfileParams::validate`](super::ProfileParams::validate)).
    pub(super) fn new(distance: f64, v_max: f64, a_max: f64) -> Self {
        let length = distance.abs();
        // The shortest move that reaches v_max: a ramp up and a ramp down. A move of just
        // that length is triangular with peak v_max, the same as a trapezoid with no cruise.
        let reach = v_max * v_max / a_max;
        let (peak, cruise) = if length > reach {
            (v_max, (length - reach) / v_max)
        } else {
            ((a_max * length).sqrt(), 0.0)
        };
        Self {
            sign: if distance < 0.0 { -1.0 } else { 1.0 },
            length,
            accel: a_max,
            peak,
            ramp: peak / a_max,
            cruise,
        }
    }

    /// Duration of each ramp (acceleration, and deceleration) \[s\].
    pub fn ramp_time(&self) -> f64 {
        self.ramp
    }

    /// Duration of the cruise at `v_max`, zero for a triangular profile \[s\].
    pub fn cruise_time(&self) -> f64 {
        self.cruise
    }

    /// The same move with a cruise of `cruise` seconds (>= 0) at the same peak velocity:
    /// a longer or shorter distance with the same ramps.
    pub fn with_cruise(&self, cruise: f64) -> Self {
        let cruise = cruise.max(0.0);
        if cruise == self.cruise {
            return *self; // the very same move, bit for bit
        }
        Self {
            cruise,
            length: self.peak * (self.ramp + cruise),
            ..*self
        }
    }

    /// Time from the start at which the braking begins \[s\].
    pub fn braking_start(&self) -> f64 {
        self.ramp + self.cruise
    }

    /// +1 for a forward move (or none), -1 for a backward one.
    pub fn direction(&self) -> f64 {
        self.sign
    }

    /// The largest speed reached: `v_max`, or sqrt(a_max |distance|) when triangular \[m/s\].
    pub fn peak_velocity(&self) -> f64 {
        self.peak
    }

    /// Time from the start until the axis is at rest at its target \[s\].
    pub fn duration(&self) -> f64 {
        self.ramp + self.cruise + self.ramp
    }

    /// The times from the start where the acceleration jumps: the start, the end of the
    /// ramp, the start of the braking and the end \[s\].
    pub fn corners(&self) -> [f64; 4] {
        [0.0, self.ramp, self.braking_start(), self.duration()]
    }

    /// Whether the move has ended at `tau` (then [`Trapezoid::sample`] is at rest at the
    /// target).
    pub fn is_done(&self, tau: f64) -> bool {
        tau >= self.duration()
    }

    /// The reference at time `tau` from the start: at rest at 0 before it, at rest at the
    /// target from [`Trapezoid::duration`] on.
    pub fn sample(&self, tau: f64) -> Sample {
        let (a, v_peak, ramp) = (self.accel, self.peak, self.ramp);
        let braking = ramp + self.cruise;
        let (position, velocity, acceleration) = if tau < 0.0 {
            (0.0, 0.0, 0.0)
        } else if tau < ramp {
            (0.5 * a * tau * tau, a * tau, a)
        } else if tau < braking {
            (v_peak * (tau - 0.5 * ramp), v_peak, 0.0)
        } else if !self.is_done(tau) {
            let left = self.duration() - tau;
            (self.length - 0.5 * a * left * left, a * left, -a)
        } else {
            (self.length, 0.0, 0.0)
        };
        Sample {
            position: self.sign * position,
            velocity: self.sign * velocity,
            acceleration: self.sign * acceleration,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's limits (Table 1): 0.525 m/s and 0.105 m/s^2.
    const V_MAX: f64 = 0.525;
    const A_MAX: f64 = 0.105;

    fn paper(distance: f64) -> Trapezoid {
        Trapezoid::new(distance, V_MAX, A_MAX)
    }

    /// The instants where a segment starts: 0, end of the ramp, start of the braking, end.
    fn corners(p: &Trapezoid) -> [f64; 4] {
        let braking = p.ramp_time() + p.cruise_time();
        [0.0, p.ramp_time(), braking, p.duration()]
    }

    #[test]
    fn paper_moves_have_the_papers_segments() {
        // 8 m: ramp t_a = v/a = 5 s, cruise (8 - v^2/a)/v = (8 - 2.625)/0.525 = 10.238 s,
        // total 20.238 s. 4 m: cruise (4 - 2.625)/0.525 = 2.619 s, total 12.619 s.
        for (distance, cruise, total) in
            [(8.0, 10.238_095, 20.238_095), (4.0, 2.619_048, 12.619_048)]
        {
            let p = paper(distance);
            assert!((p.ramp_time() - 5.0).abs() < 1e-12);
            assert!(
                (p.cruise_time() - cruise).abs() < 1e-6,
                "{}",
                p.cruise_time()
            );
            assert!((p.duration() - total).abs() < 1e-6, "{}", p.duration());
            assert_eq!(p.peak_velocity(), V_MAX);
            // Cruising at v_max after the ramp, from v_max^2 / (2 a_max) = 1.3125 m.
            let s = p.sample(6.0);
            assert_eq!(s.velocity, V_MAX);
            assert!((s.position - (1.3125 + V_MAX)).abs() < 1e-12);
        }
    }

    #[test]
    fn a_short_move_is_triangular_with_peak_sqrt_a_x() {
        // 1 m < v^2/a = 2.625 m: no cruise, peak sqrt(0.105 * 1) = 0.32404 m/s reached at
        // sqrt(1 / 0.105) = 3.0861 s, half way (0.5 m); then straight into braking.
        let p = paper(1.0);
        let peak = (A_MAX * 1.0f64).sqrt();
        assert_eq!(p.cruise_time(), 0.0);
        assert!((p.peak_velocity() - peak).abs() < 1e-15);
        assert!((p.ramp_time() - (1.0 / A_MAX).sqrt()).abs() < 1e-12);
        let top = p.sample(p.ramp_time());
        assert!((top.velocity - peak).abs() < 1e-15);
        assert!((top.position - 0.5).abs() < 1e-15);
        assert_eq!(top.acceleration, -A_MAX, "braking starts at the peak");
        assert!(p.sample(p.duration() * 0.999).velocity < peak);
        // Just long enough to reach v_max, 2.625 m: the two shapes coincide, peak v_max
        // after 5 s, 10 s in all.
        let p = paper(V_MAX * V_MAX / A_MAX);
        assert!((p.peak_velocity() - V_MAX).abs() < 1e-15);
        assert!((p.duration() - 10.0).abs() < 1e-12);
    }

    #[test]
    fn a_negative_target_is_the_mirror_image() {
        // Every sample of -8 m is the exact negative of the sample of +8 m.
        let (forward, backward) = (paper(8.0), paper(-8.0));
        assert_eq!(forward.duration(), backward.duration());
        for k in 0..=2500 {
            let tau = -1.0 + 0.01 * f64::from(k);
            let (f, b) = (forward.sample(tau), backward.sample(tau));
            assert_eq!(
                (b.position, b.velocity, b.acceleration),
                (-f.position, -f.velocity, -f.acceleration)
            );
        }
        assert_eq!(backward.sample(30.0).position, -8.0);
    }

    #[test]
    fn a_zero_target_does_not_move() {
        // No ramp, no cruise: at rest at 0 at every time, done at once.
        let p = paper(0.0);
        assert_eq!(p.duration(), 0.0);
        assert!(p.is_done(0.0));
        for tau in [-1.0, 0.0, 1.0, 100.0] {
            assert_eq!(p.sample(tau), Sample::default());
        }
        // Even when v_max^2 / a_max underflows to 0: no ramp of v_max / a_max = 1e-200 s.
        assert_eq!(
            Trapezoid::new(0.0, 1e-200, 1.0).sample(0.0),
            Sample::default()
        );
    }

    #[test]
    fn the_move_ends_exactly_at_the_target() {
        // From the end time on the position is the target itself, not a sum of segments.
        for distance in [8.0, 4.0, 1.0, -3.7, 1e-9, 123.456] {
            let p = paper(distance);
            for tau in [p.duration(), p.duration() + 1e-3, 1e6] {
                assert!(p.is_done(tau));
                let s = p.sample(tau);
                assert_eq!(
                    (s.position, s.velocity, s.acceleration),
                    (distance, 0.0, 0.0)
                );
            }
            assert!(!p.is_done(p.duration() - 1e-9));
        }
    }

    #[test]
    fn acceleration_is_right_continuous_at_the_corners() {
        // At each corner the acceleration is that of the segment starting there:
        // a_max from 0, 0 at the end of the ramp, -a_max at the start of braking, 0 at the end.
        let p = paper(8.0);
        let expected = [A_MAX, 0.0, -A_MAX, 0.0];
        for (corner, a) in corners(&p).into_iter().zip(expected) {
            assert_eq!(p.sample(corner).acceleration, a, "at {corner}");
        }
        assert_eq!(
            p.sample(-1e-12).acceleration,
            0.0,
            "at rest before the start"
        );
    }

    #[test]
    fn position_and_velocity_are_continuous_at_the_corners() {
        // Just before a corner the position may differ by at most v eps and the velocity
        // by a eps (plus rounding), the slopes on either side of it.
        let eps = 1e-9;
        for p in [paper(8.0), paper(1.0), paper(-4.0)] {
            for corner in corners(&p) {
                let (before, at) = (p.sample(corner - eps), p.sample(corner));
                assert!((at.position - before.position).abs() <= V_MAX * eps + 1e-14);
                assert!((at.velocity - before.velocity).abs() <= A_MAX * eps + 1e-15);
            }
        }
    }

    #[test]
    fn position_integrates_velocity_and_velocity_integrates_acceleration() {
        // On a grid that contains the corners, velocity is linear and acceleration constant
        // on every interval, so the trapezoid rule for the position and the midpoint rule
        // for the velocity are exact: they agree with the samples to rounding (1e-12).
        for p in [paper(8.0), paper(1.0), paper(-4.0)] {
            let mut grid: Vec<f64> = (0..=2300).map(|k| 0.01 * f64::from(k) - 0.5).collect();
            grid.extend(corners(&p));
            grid.sort_by(f64::total_cmp);
            let mut position = 0.0;
            for w in grid.windows(2) {
                let (s0, s1) = (p.sample(w[0]), p.sample(w[1]));
                let h = w[1] - w[0];
                position += 0.5 * (s0.velocity + s1.velocity) * h;
                assert!((position - s1.position).abs() < 1e-12, "x at {}", w[1]);
                let dv = p.sample(0.5 * (w[0] + w[1])).acceleration * h;
                assert!(
                    (s1.velocity - s0.velocity - dv).abs() < 1e-12,
                    "v at {}",
                    w[1]
                );
            }
        }
    }
}
