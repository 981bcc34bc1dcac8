//! The reference command of a crane move (the paper's Fig. 5): per axis a trapezoidal
//! velocity profile from rest to rest, both axes starting together, in closed form so that
//! it is exact at any instant.

pub mod hoist;
pub mod trapezoid;

pub use hoist::{Hoist, HoistParams};
pub use trapezoid::{Sample, Trapezoid};

use crate::validation::{finite, positive, RangeError};

/// What defines a two-axis move. Field names follow the FMI variables: `x` is `X`, `y` is
/// `Y`; the rest are spelt alike.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProfileParams {
    /// `X` \[m\]: target displacement of the girder (x axis); negative moves backwards.
    pub x: f64,
    /// `Y` \[m\]: target displacement of the trolley (y axis); negative moves backwards.
    pub y: f64,
    /// `v_max` \[m/s\]: cruise velocity of both axes.
    pub v_max: f64,
    /// `a_max` \[m/s^2\]: acceleration and deceleration of both axes.
    pub a_max: f64,
    /// `t_start` \[s\]: when both axes start moving.
    pub t_start: f64,
}

impl Default for ProfileParams {
    /// The paper's move: 8 m in x and 4 m in y at 0.525 m/s and 0.105 m/s^2 (Table 1),
    /// starting at 0 s.
    fn default() -> Self {
        Self {
            x: 8.0,
            y: 4.0,
            v_max: 0.525,
            a_max: 0.105,
            t_start: 0.0,
        }
    }
}

impl ProfileParams {
    /// Check every field on its own: `X`, `Y` and `t_start` finite, `v_max` and `a_max`
    /// finite and > 0.
    pub fn validate(&self) -> Result<(), RangeError> {
        finite("X", self.x)?;
        finite("Y", self.y)?;
        positive("v_max", self.v_max)?;
        positive("a_max", self.a_max)?;
        finite("t_start", self.t_start)?;
        Ok(())
    }
}

/// A two-axis move: one [`Trapezoid`] per axis, both starting at `t_start`, each
/// cruise lengthened by [`Profile::extend`] until that axis brakes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Profile {
    x: Trapezoid,
    y: Trapezoid,
    t_start: f64,
    /// The moves as defined, before any extension.
    nominal: [Trapezoid; 2],
    /// Whether each axis has begun braking (its extension is then fixed).
    braking: [bool; 2],
}

impl Profile {
    /// The move defined by `params`, checked by [`ProfileParams::validate`].
    pub fn new(params: &ProfileParams) -> Result<Self, RangeError> {
        params.validate()?;
        let axis = |distance| Trapezoid::new(distance, params.v_max, params.a_max);
        let (x, y) = (axis(params.x), axis(params.y));
        Ok(Self {
            x,
            y,
            t_start: params.t_start,
            nominal: [x, y],
            braking: [false; 2],
        })
    }

    /// The x axis.
    pub fn x(&self) -> &Trapezoid {
        &self.x
    }

    /// The y axis.
    pub fn y(&self) -> &Trapezoid {
        &self.y
    }

    /// The x and y references at time `t`.
    pub fn sample(&self, t: f64) -> [Sample; 2] {
        let tau = t - self.t_start;
        [self.x.sample(tau), self.y.sample(tau)]
    }

    /// The times where an axis's acceleration jumps (its [`Trapezoid::corners`]) \[s\].
    pub fn corners(&self) -> impl Iterator<Item = f64> + '_ {
        let (x, y) = (self.x.corners(), self.y.corners());
        x.into_iter().chain(y).map(|tau| self.t_start + tau)
    }

    /// Time from `t_start` until both axes are at rest at their targets \[s\].
    pub fn duration(&self) -> f64 {
        self.x.duration().max(self.y.duration())
    }

    /// Over the step from `t` to `t_end`, lengthen the cruise of each axis that has not
    /// begun braking by `extension` (m, signed like its move; negative shortens it), at
    /// its peak velocity, so that it travels that much further with the same ramps. An
    /// axis whose braking start, so extended, is reached by `t_end` brakes with that
    /// extension, fixed from then on; the braking never starts before `t` (an extension
    /// that shrinks does not move it into the past). Causal: only the inputs up to `t`
    /// are used.
    pub fn extend(&mut self, t: f64, t_end: f64, extension: [f64; 2]) {
        let (now, end) = (t - self.t_start, t_end - self.t_start);
        for (k, axis) in [&mut self.x, &mut self.y].into_iter().enumerate() {
            if self.braking[k] {
                continue;
            }
            let nominal = self.nominal[k];
            let peak = nominal.peak_velocity();
            if peak == 0.0 || !extension[k].is_finite() {
                continue;
            }
            let mut cruise = nominal.cruise_time() + nominal.direction() * extension[k] / peak;
            if nominal.ramp_time() + cruise < now {
                cruise = now - nominal.ramp_time();
            }
            *axis = nominal.with_cruise(cruise);
            self.braking[k] = end >= axis.braking_start();
        }
    }

    /// The state [`extend`](Self::extend) changes: per axis its cruise and whether it
    /// brakes, for saving.
    pub fn extension_state(&self) -> [f64; 4] {
        [
            self.x.cruise_time(),
            self.y.cruise_time(),
            f64::from(u8::from(self.braking[0])),
            f64::from(u8::from(self.braking[1])),
        ]
    }

    /// Restore [`extension_state`](Self::extension_state); `None` if it is not one.
    pub fn restore_extension(&mut self, state: [f64; 4]) -> Option<()> {
        let [cruise_x, cruise_y, braking_x, braking_y] = state;
        let flag = |v: f64| (v == 0.0 || v == 1.0).then_some(v == 1.0);
        let ok = |c: f64| c.is_finite() && c >= 0.0;
        if !(ok(cruise_x) && ok(cruise_y)) {
            return None;
        }
        self.braking = [flag(braking_x)?, flag(braking_y)?];
        self.x = self.nominal[0].with_cruise(cruise_x);
        self.y = self.nominal[1].with_cruise(cruise_y);
        Some(())
    }

    /// Whether both axes have finished at time `t`.
    pub fn is_done(&self, t: f64) -> bool {
        let tau = t - self.t_start;
        self.x.is_done(tau) && self.y.is_done(tau)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_papers_move_is_done_when_the_longer_axis_ends() {
        // x: 8 m takes 20.238 s, y: 4 m takes 12.619 s; started at 2 s, both are done
        // at 22.238 s and not before, though y is already at rest at 4 m from 14.619 s.
        let p = Profile::new(&ProfileParams {
            t_start: 2.0,
            ..ProfileParams::default()
        })
        .unwrap();
        assert!((p.duration() - 20.238_095).abs() < 1e-6);
        assert_eq!(p.duration(), p.x().duration());
        assert!(!p.is_done(2.0 + p.duration() - 1e-9) && p.is_done(2.0 + p.duration() + 1e-9));
        let [x, y] = p.sample(15.0);
        assert_eq!((y.position, y.velocity), (4.0, 0.0));
        assert!(x.velocity == 0.525 && !p.is_done(15.0));
        assert_eq!(
            p.sample(2.0 - 1e-9),
            [Sample::default(); 2],
            "at rest before t_start"
        );
        assert_eq!(
            p.sample(2.0)[1].acceleration,
            0.105,
            "and accelerating from it"
        );
    }

    #[test]
    fn an_extension_lengthens_the_cruise_until_the_axis_brakes() {
        // The paper's move, x brakes at 15.238 s. An extension of 0.1 m (0.19 s more
        // cruise at 0.525 m/s: braking from 15.429 s) given until 15.5 s ends x at 8.1 m;
        // the 5 m given after its braking began is ignored. y (braking at 7.619 s) takes -0.2 m given from 2 s: it ends at
        // 3.8 m. Every step is 0.01 s.
        let mut p = Profile::new(&ProfileParams::default()).unwrap();
        let mut t = 0.0;
        for k in 0..3000 {
            let e_x = if t < 15.5 { 0.1 } else { 5.0 };
            let e_y = if t < 2.0 { 0.0 } else { -0.2 };
            p.extend(t, t + 0.01, [e_x, e_y]);
            t = f64::from(k + 1) * 0.01;
        }
        let [x, y] = p.sample(t);
        assert!((x.position - 8.1).abs() < 1e-12, "{}", x.position);
        assert!((y.position - 3.8).abs() < 1e-12, "{}", y.position);
        assert!((p.duration() - (20.238_095 + 0.1 / 0.525)).abs() < 1e-6);
        // Saved and restored, the extended move is the same.
        let mut q = Profile::new(&ProfileParams::default()).unwrap();
        q.restore_extension(p.extension_state()).unwrap();
        assert_eq!(q, p);
        assert!(q.restore_extension([1.0, -1.0, 0.0, 0.0]).is_none());
    }

    #[test]
    fn bad_values_are_refused_with_name_value_and_range() {
        // One case per check: limits must be finite and > 0, displacements and the start
        // time finite.
        type Spoil = fn(&mut ProfileParams);
        let cases: [(Spoil, &str); 8] = [
            (
                |p| p.v_max = 0.0,
                "v_max = 0 is not allowed: the allowed range is (0, inf)",
            ),
            (
                |p| p.v_max = -1.0,
                "v_max = -1 is not allowed: the allowed range is (0, inf)",
            ),
            (
                |p| p.v_max = f64::NAN,
                "v_max = NaN is not allowed: the allowed range is (0, inf)",
            ),
            (
                |p| p.a_max = f64::INFINITY,
                "a_max = inf is not allowed: the allowed range is (0, inf)",
            ),
            (
                |p| p.a_max = -0.1,
                "a_max = -0.1 is not allowed: the allowed range is (0, inf)",
            ),
            (
                |p| p.x = f64::NAN,
                "X = NaN is not allowed: the allowed range is any finite number",
            ),
            (
                |p| p.y = f64::NEG_INFINITY,
                "Y = -inf is not allowed: the allowed range is any finite number",
            ),
            (
                |p| p.t_start = f64::INFINITY,
                "t_start = inf is not allowed: the allowed range is any finite number",
            ),
        ];
        for (spoil, message) in cases {
            let mut p = ProfileParams::default();
            spoil(&mut p);
            assert_eq!(Profile::new(&p).unwrap_err().to_string(), message);
        }
        // Negative and zero targets and a negative start time are moves like any other.
        let p = ProfileParams {
            x: -8.0,
            y: 0.0,
            t_start: -3.0,
            ..ProfileParams::default()
        };
        assert!(Profile::new(&p).is_ok());
    }
}
