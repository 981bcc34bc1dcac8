//! The rope-speed reference of a hoist during the move: the rope length changes by
//! `change` at `speed`, with half-cosine blends so that the speed is continuous, in closed
//! form like the travel axes.
//!
//! The speed ramps from 0 to `speed` around `start` and back to 0 around
//! `start + |change| / speed`, each blend lasting `blend` seconds and centred on its
//! corner. The blends are symmetric about their centres, so the rope travels exactly
//! `change`: the integral of the blended speed equals that of the sharp-cornered one.

use super::trapezoid::Sample;
use crate::math;
use crate::validation::{check, finite, non_negative, positive, RangeError};
use std::borrow::Cow;
use std::f64::consts::PI;

/// What defines a hoist. Field names follow the FMI variables `hoist_start`,
/// `hoist_change`, `hoist_speed`, `hoist_blend`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HoistParams {
    /// `hoist_start` \[s\]: the centre of the blend that starts the hoist.
    pub start: f64,
    /// `hoist_change` \[m\]: how much the rope lengthens (negative: hoisting up); 0, the
    /// default, is no hoist.
    pub change: f64,
    /// `hoist_speed` \[m/s\]: the rope speed between the blends (> 0).
    pub speed: f64,
    /// `hoist_blend` \[s\]: the duration of each half-cosine blend (>= 0; 0 is a step in
    /// speed), at most the hoist's duration `|change| / speed`.
    pub blend: f64,
}

impl Default for HoistParams {
    /// No hoist; for one that is set, the hoisting study's start at 5 s, 0.2 m/s and
    /// 0.2 s blends.
    fn default() -> Self {
        Self {
            start: 5.0,
            change: 0.0,
            speed: 0.2,
            blend: 0.2,
        }
    }
}

impl HoistParams {
    /// Check every field on its own: `hoist_start` and `hoist_change` finite,
    /// `hoist_speed` finite and > 0, `hoist_blend` finite and >= 0.
    pub fn validate_each(&self) -> Result<(), RangeError> {
        finite("hoist_start", self.start)?;
        finite("hoist_change", self.change)?;
        positive("hoist_speed", self.speed)?;
        non_negative("hoist_blend", self.blend)?;
        Ok(())
    }
}

/// A hoist: the rope speed `l_dot_ref(t)` and its rate of change.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hoist {
    /// +1 paying out, -1 hoisting up.
    sign: f64,
    speed: f64,
    /// The centres of the two blends.
    begin: f64,
    end: f64,
    blend: f64,
}

impl Hoist {
    /// The hoist of `params`: each field checked, then the blend against the hoist's
    /// duration (the two blends may not overlap).
    pub fn new(params: &HoistParams) -> Result<Self, RangeError> {
        params.validate_each()?;
        let duration = params.change.abs() / params.speed;
        if params.blend > duration && params.change != 0.0 {
            return Err(RangeError {
                name: "hoist_blend",
                value: params.blend,
                allowed: Cow::Owned(format!(
                    "[0, |hoist_change| / hoist_speed] = [0, {duration}]"
                )),
            });
        }
        check(
            "hoist_speed",
            params.speed,
            "(0, inf), with a finite end hoist_start + |hoist_change| / hoist_speed",
            |_| (params.start + duration).is_finite(),
        )?;
        Ok(Self {
            sign: if params.change < 0.0 { -1.0 } else { 1.0 },
            speed: if params.change == 0.0 {
                0.0
            } else {
                params.speed
            },
            begin: params.start,
            end: params.start + duration,
            blend: params.blend,
        })
    }

    /// Time from the first blend's centre to the second's \[s\]: `|change| / speed`.
    pub fn duration(&self) -> f64 {
        self.end - self.begin
    }

    /// The rope's reference at time `t`: `velocity` is `l_dot_ref` \[m/s\] and
    /// `acceleration` its derivative \[m/s^2\]; `position` is the rope length change
    /// so far \[m\].
    pub fn sample(&self, t: f64) -> Sample {
        let (up, up_rate, up_area) = self.blend_at(t - self.begin);
        let (down, down_rate, down_area) = self.blend_at(t - self.end);
        let v = self.sign * self.speed;
        Sample {
            position: v * (up_area - down_area),
            velocity: v * (up - down),
            acceleration: v * (up_rate - down_rate),
        }
    }

    /// The times where the rope speed's derivatives jump: the edges of both blends (the
    /// blends' centres when they are steps); none without a hoist \[s\].
    pub fn corners(&self) -> Vec<f64> {
        if self.speed == 0.0 {
            return Vec::new();
        }
        let half = 0.5 * self.blend;
        vec![
            self.begin - half,
            self.begin + half,
            self.end - half,
            self.end + half,
        ]
    }

    /// The rope speed's second and third derivatives at `t` (\[m/s^3\], \[m/s^4\]): those
    /// of the cosine blends, zero outside them.
    pub fn higher_derivatives(&self, t: f64) -> [f64; 2] {
        let v = self.sign * self.speed;
        let [up_2, up_3] = self.blend_derivatives(t - self.begin);
        let [down_2, down_3] = self.blend_derivatives(t - self.end);
        [v * (up_2 - down_2), v * (up_3 - down_3)]
    }

    /// The second and third derivatives of the blend centred at 0, at time `x` from its
    /// centre: `(pi^2 / 2 B^2) cos(pi u)` and `-(pi^3 / 2 B^3) sin(pi u)` inside the blend
    /// of length `B`, zero outside (where the blend is constant).
    fn blend_derivatives(&self, x: f64) -> [f64; 2] {
        let half = 0.5 * self.blend;
        if x >= half || x <= -half {
            return [0.0; 2];
        }
        let u = (x + half) / self.blend;
        let (s, c) = math::sin_cos(PI * u);
        let k = PI / self.blend;
        [0.5 * k * k * c, -0.5 * k * k * k * s]
    }

    /// A blend centred at 0, at time `x` from its centre: its value (0 before, 1 after),
    /// its rate and its integral from the start of the move (so `area` grows by 1 a
    /// second after the blend, and is `x` there since the blend is symmetric).
    fn blend_at(&self, x: f64) -> (f64, f64, f64) {
        let half = 0.5 * self.blend;
        // Right-continuous like the travel axes: a step (no blend) has happened at x = 0.
        if x >= half {
            (1.0, 0.0, x)
        } else if x <= -half {
            (0.0, 0.0, 0.0)
        } else {
            // u from 0 to 1 over the blend: value (1 - cos(pi u)) / 2.
            let u = (x + half) / self.blend;
            let (s, c) = math::sin_cos(PI * u);
            let area = 0.5 * (x + half) - self.blend * s / (2.0 * PI);
            (0.5 * (1.0 - c), 0.5 * PI / self.blend * s, area)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn study_hoist() -> Hoist {
        // The hoisting study: 2.5 m to 1.9 m at 0.2 m/s from 5 s, 0.2 s blends.
        Hoist::new(&HoistParams {
            change: -0.6,
            ..HoistParams::default()
        })
        .unwrap()
    }

    #[test]
    fn the_higher_derivatives_are_those_of_the_acceleration() {
        // Central differences (step 1e-6 s) of l_ddot_ref and of the jerk, inside both
        // blends (4.9-5.1 s, 7.9-8.1 s), match to 1e-5 relative; outside they are 0.
        let h = study_hoist();
        let d = 1e-6;
        for t in [4.93, 5.0, 5.07, 7.95, 8.02] {
            let [jerk, snap] = h.higher_derivatives(t);
            let fd_jerk = (h.sample(t + d).acceleration - h.sample(t - d).acceleration) / (2.0 * d);
            let fd_snap =
                (h.higher_derivatives(t + d)[0] - h.higher_derivatives(t - d)[0]) / (2.0 * d);
            assert!(
                (jerk - fd_jerk).abs() <= 1e-5 * jerk.abs().max(1.0),
                "{t}: {jerk} vs {fd_jerk}"
            );
            assert!(
                (snap - fd_snap).abs() <= 1e-5 * snap.abs().max(1.0),
                "{t}: {snap} vs {fd_snap}"
            );
        }
        for t in [4.8, 6.0, 8.2] {
            assert_eq!(h.higher_derivatives(t), [0.0, 0.0]);
        }
    }

    #[test]
    fn no_hoist_by_default() {
        let h = Hoist::new(&HoistParams::default()).unwrap();
        for t in [0.0, 5.0, 5.05, 100.0] {
            assert_eq!(h.sample(t), Sample::default());
        }
        assert_eq!(h.duration(), 0.0);
    }

    #[test]
    fn the_speed_blends_in_and_out_and_the_rope_travels_exactly_the_change() {
        // -0.2 m/s between the blends (5.1 s to 7.9 s), 0 outside 4.9 s .. 8.1 s, half of
        // it at the blends' centres 5 s and 8 s; the length change after the hoist is
        // -0.6 m to rounding, and half-way (6.5 s) -0.3 m by symmetry.
        let h = study_hoist();
        assert_eq!(h.duration(), 3.0);
        assert_eq!(h.sample(4.89).velocity, 0.0);
        assert!((h.sample(5.0).velocity + 0.1).abs() < 1e-15);
        assert_eq!(h.sample(6.0).velocity, -0.2);
        assert!((h.sample(8.0).velocity + 0.1).abs() < 1e-15);
        assert_eq!(h.sample(8.11).velocity, 0.0);
        assert!((h.sample(6.5).position + 0.3).abs() < 1e-15);
        assert!((h.sample(20.0).position + 0.6).abs() < 1e-15);
    }

    #[test]
    fn position_velocity_and_acceleration_are_derivatives_of_each_other() {
        // Central differences (step 1e-6 s) over the blends and the cruise agree to 1e-8.
        let h = study_hoist();
        let d = 1e-6;
        for k in 0..400 {
            let t = 4.8 + 0.0085 * f64::from(k);
            let (minus, plus) = (h.sample(t - d), h.sample(t + d));
            let s = h.sample(t);
            assert!(((plus.position - minus.position) / (2.0 * d) - s.velocity).abs() < 1e-8);
            assert!(((plus.velocity - minus.velocity) / (2.0 * d) - s.acceleration).abs() < 1e-6);
        }
    }

    #[test]
    fn bad_values_are_refused_with_name_value_and_range() {
        let refused = |p: HoistParams| Hoist::new(&p).unwrap_err().to_string();
        let base = HoistParams {
            change: -0.6,
            ..HoistParams::default()
        };
        assert_eq!(
            refused(HoistParams { speed: 0.0, ..base }),
            "hoist_speed = 0 is not allowed: the allowed range is (0, inf)"
        );
        assert_eq!(
            refused(HoistParams {
                blend: -0.1,
                ..base
            }),
            "hoist_blend = -0.1 is not allowed: the allowed range is [0, inf)"
        );
        assert_eq!(
            refused(HoistParams {
                change: f64::NAN,
                ..base
            }),
            "hoist_change = NaN is not allowed: the allowed range is any finite number"
        );
        // Blends of 4 s cannot fit a hoist of 0.75 m at 0.25 m/s (3 s).
        let (change, speed) = (0.75, 0.25);
        assert_eq!(
            refused(HoistParams {
                blend: 4.0,
                change,
                speed,
                ..base
            }),
            "hoist_blend = 4 is not allowed: the allowed range is [0, |hoist_change| / hoist_speed] = [0, 3]"
        );
    }

    #[test]
    fn a_zero_blend_is_a_step_in_speed() {
        let h = Hoist::new(&HoistParams {
            change: 0.5,
            blend: 0.0,
            ..HoistParams::default()
        })
        .unwrap();
        assert_eq!(h.sample(4.999).velocity, 0.0);
        assert_eq!(h.sample(5.0).velocity, 0.2);
        assert_eq!(h.sample(7.499).velocity, 0.2);
        assert_eq!(h.sample(7.5).velocity, 0.0);
        assert!((h.sample(9.0).position - 0.5).abs() < 1e-15);
    }
}
