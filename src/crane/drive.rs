//! How the carts are driven: the drive modes, the inputs, and the force law.

use super::dynamics::{Accelerations, EquationsOfMotion};
use super::params::CraneParams;

use super::state::State;
use crate::validation::{finite, RangeError};

/// How the carts are driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DriveMode {
    /// The built-in PD position loop per axis, `f = K_p (r - x) - K_d x'`, following the
    /// references `x_ref`, `y_ref`; saturated at `f_max`.
    Position,
    /// The drive forces `f_x`, `f_y` are inputs; saturated at `f_max`.
    Force,
    /// The carts follow the commanded accelerations `a_x`, `a_y` exactly; only the
    /// pendulum is integrated and the outputs report the force this takes.
    Kinematic,
}

/// The inputs at one instant: six drive inputs (each mode reads only its own two) and the
/// rope speed, which every mode reads.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InputValues {
    /// `x_ref` \[m\]: girder position reference (position mode).
    pub x_ref: f64,
    /// `y_ref` \[m\]: trolley position reference (position mode).
    pub y_ref: f64,
    /// `f_x` \[N\]: girder drive force (force mode).
    pub f_x: f64,
    /// `f_y` \[N\]: trolley drive force (force mode).
    pub f_y: f64,
    /// `a_x` \[m/s^2\]: girder acceleration (kinematic mode).
    pub a_x: f64,
    /// `a_y` \[m/s^2\]: trolley acceleration (kinematic mode).
    pub a_y: f64,
    /// `l_dot` \[m/s\]: rope speed, positive while the rope pays out (hoisting).
    pub l_dot: f64,
}

impl InputValues {
    /// Each value plus `dt` times the matching slope.
    fn extrapolate(&self, slope: &Self, dt: f64) -> Self {
        Self {
            x_ref: self.x_ref + slope.x_ref * dt,
            y_ref: self.y_ref + slope.y_ref * dt,
            f_x: self.f_x + slope.f_x * dt,
            f_y: self.f_y + slope.f_y * dt,
            a_x: self.a_x + slope.a_x * dt,
            a_y: self.a_y + slope.a_y * dt,
            l_dot: self.l_dot + slope.l_dot * dt,
        }
    }

    /// Refuse a NaN or infinite value, naming the input (the error's `name`).
    fn validate(&self) -> Result<(), RangeError> {
        finite("x_ref", self.x_ref)?;
        finite("y_ref", self.y_ref)?;
        finite("f_x", self.f_x)?;
        finite("f_y", self.f_y)?;
        finite("a_x", self.a_x)?;
        finite("a_y", self.a_y)?;
        finite("l_dot", self.l_dot)?;
        Ok(())
    }
}

/// The inputs over one step: their values at the start and their time derivatives, so
/// they can be held (zero slope) or extrapolated linearly across the step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DriveInputs {
    /// The values at the start of the step.
    pub value: InputValues,
    /// The rates of change \[unit/s\] over the step.
    pub slope: InputValues,
}

impl DriveInputs {
    /// Inputs held constant over the step.
    pub fn held(value: InputValues) -> Self {
        Self {
            value,
            slope: InputValues::default(),
        }
    }

    /// The input values `dt` seconds after the start of the step.
    pub fn at(&self, dt: f64) -> InputValues {
        self.value.extrapolate(&self.slope, dt)
    }

    /// Refuse a NaN or infinite value or slope, naming the input.
    pub fn validate(&self) -> Result<(), RangeError> {
        self.value.validate()?;
        self.slope.validate()
    }
}

/// The accelerations and drive forces of crane `p` in `mode` at state `s`, whose
/// equations of motion are `eom`, under inputs `u`; `None` where the equations are
/// singular.
pub fn accelerations(
    p: &CraneParams,
    mode: DriveMode,
    eom: &EquationsOfMotion,
    s: &State,
    u: &InputValues,
) -> Option<Accelerations> {
    match drive_forces(p, mode, [s[0], s[1]], [s[4], s[5]], u) {
        Some(f) => eom.with_forces(f),
        None => eom.with_cart_accelerations([u.a_x, u.a_y]),
    }
}

/// The drive forces of crane `p` in `mode` with the carts at `position` moving at
/// `velocity` under inputs `u`, saturated at `f_max`; `None` in kinematic mode, where the
/// carts' accelerations are given instead.
pub fn drive_forces(
    p: &CraneParams,
    mode: DriveMode,
    position: [f64; 2],
    velocity: [f64; 2],
    u: &InputValues,
) -> Option<[f64; 2]> {
    let limit = p.force_limit();
    let saturate = |f: f64| f.clamp(-limit, limit);
    match mode {
        DriveMode::Position => Some([
            saturate(p.k_p_x * (u.x_ref - position[0]) - p.k_d_x * velocity[0]),
            saturate(p.k_p_y * (u.y_ref - position[1]) - p.k_d_y * velocity[1]),
        ]),
        DriveMode::Force => Some([saturate(u.f_x), saturate(u.f_y)]),
        DriveMode::Kinematic => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::crane::Rope;

    /// [`accelerations`] of crane `p` with a fixed rope of length `p.l` at state `s`.
    fn at(p: &CraneParams, mode: DriveMode, s: &State, u: &InputValues) -> Option<Accelerations> {
        let eom = EquationsOfMotion::at(p, &Rope::fixed(p.l), s);
        accelerations(p, mode, &eom, s, u)
    }

    #[test]
    fn inputs_extrapolate_linearly() {
        // x_ref = 1 + 0.5 * 2 = 2; the other values stay at their start.
        let mut u = DriveInputs::held(InputValues {
            x_ref: 1.0,
            a_y: -3.0,
            ..Default::default()
        });
        assert_eq!(u.at(7.0), u.value);
        u.slope.x_ref = 0.5;
        assert_eq!(u.at(2.0).x_ref, 2.0);
        assert_eq!(u.at(2.0).a_y, -3.0);
    }

    #[test]
    fn non_finite_inputs_are_named() {
        let mut u = DriveInputs::default();
        u.value.f_y = f64::NAN;
        assert_eq!(u.validate().unwrap_err().name, "f_y");
        let mut u = DriveInputs::default();
        u.slope.a_x = f64::INFINITY;
        assert_eq!(u.validate().unwrap_err().name, "a_x");
        let mut u = DriveInputs::default();
        u.value.l_dot = f64::NAN;
        assert_eq!(u.validate().unwrap_err().name, "l_dot");
    }

    #[test]
    fn position_loop_is_pd_and_saturates() {
        // At rest 0.01 m short of the reference: f_x = K_p_x 0.01 = 16677 N, f_y = 0;
        // with f_max = 1e4 N the force is clipped to 1e4 N.
        let mut p = CraneParams::default();
        let u = InputValues {
            x_ref: 0.01,
            ..Default::default()
        };
        let acc = at(&p, DriveMode::Position, &[0.0; 8], &u).unwrap();
        assert!((acc.force[0] - 16_677.0).abs() < 1e-6);
        assert_eq!(acc.force[1], 0.0);
        p.f_max = Some(1e4);
        let acc = at(&p, DriveMode::Position, &[0.0; 8], &u).unwrap();
        assert_eq!(acc.force[0], 1e4);
        // The velocity term: x' = 0.01 m/s at the reference gives -K_d_x 0.01 = -2357 N,
        // within the limit.
        let s = [0.01, 0.0, 0.0, 0.0, 0.01, 0.0, 0.0, 0.0];
        let acc = at(&p, DriveMode::Position, &s, &u).unwrap();
        assert!((acc.force[0] + 0.01 * p.k_d_x).abs() < 1e-9);
    }

    #[test]
    fn force_mode_saturates_and_kinematic_mode_does_not() {
        // Force mode clips -5e4 N to -1e4 N; kinematic mode ignores f_max.
        let p = CraneParams {
            f_max: Some(1e4),
            ..Default::default()
        };
        let u = InputValues {
            f_x: -5e4,
            a_x: 1.0,
            ..Default::default()
        };
        let acc = at(&p, DriveMode::Force, &[0.0; 8], &u).unwrap();
        assert_eq!(acc.force, [-1e4, 0.0]);
        let acc = at(&p, DriveMode::Kinematic, &[0.0; 8], &u).unwrap();
        assert_eq!(acc.q_dd[0], 1.0);
        // With the rope vertical, theta_x'' = -a/l, so F = (M_x + m) a + m l theta_x''
        // = (17000 - 7000) 1 = 10000 N: the payload lags and is not yet carried along.
        assert!((acc.force[0] - 1e4).abs() < 1e-9, "F = {}", acc.force[0]);
    }
}
