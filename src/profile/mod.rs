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

/// A two-axis move: one [`Trapezoid`] per axis, both starting at `t_start`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Profile {
    x: Trapezoid,
    y: Trapezoid,
    t_start: f64,
}

impl Profile {
    /// The move defined by `params`, checked by [`ProfileParams::validate`].
    pub fn new(params: &ProfileParams) -> Result<Self, RangeError> {
        params.validate()?;
        let axis = |distance| Trapezoid::new(distance, params.v_max, params.a_max);
        Ok(Self {
            x: axis(params.x),
            y: axis(params.y),
            t_start: params.t_start,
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

    /// Time from `t_start` until both axes are at rest at their targets \[s\].
    pub fn duration(&self) -> f64 {
        self.x.duration().max(self.y.duration())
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
