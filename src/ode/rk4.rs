//! Classic fourth-order Runge-Kutta with a fixed internal step.

use super::combine::combine;
use super::{all_finite, check_interval, OdeError, Outcome};
use crate::validation::{positive, RangeError};

/// A remainder shorter than this fraction of `h_int` is merged into the previous sub-step
/// instead of being taken as a sliver of its own.
const SLIVER: f64 = 1e-9;

/// Classic RK4 with internal step `h_int`: an interval of length `h` is cut into sub-steps
/// of `h_int`, the last one shortened (or lengthened by less than `1e-9 h_int`) so that it
/// lands exactly on the end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rk4 {
    h_int: f64,
    max_steps: u64,
}

impl Rk4 {
    /// Default limit on sub-steps per interval.
    pub const DEFAULT_MAX_STEPS: u64 = 10_000_000;

    /// An RK4 integrator with internal step `h_int` (finite, > 0; error named `"h_int"`).
    pub fn new(h_int: f64) -> Result<Self, RangeError> {
        Ok(Self {
            h_int: positive("h_int", h_int)?,
            max_steps: Self::DEFAULT_MAX_STEPS,
        })
    }

    /// The same integrator with another limit on sub-steps per interval.
    pub fn with_max_steps(self, max_steps: u64) -> Self {
        Self { max_steps, ..self }
    }

    /// The internal step.
    pub fn h_int(&self) -> f64 {
        self.h_int
    }

    /// How many sub-steps an interval of length `h` takes.
    pub fn substeps(&self, h: f64) -> u64 {
        // Up to 1e-9 h_int beyond a whole number of steps is merged into the last one.
        ((h / self.h_int) - SLIVER).ceil().max(1.0) as u64
    }

    /// Integrate `x' = f(t, x)` from `(t0, x0)` over `h`.
    pub fn integrate<const N: usize>(
        &self,
        mut f: impl FnMut(f64, &[f64; N]) -> [f64; N],
        t0: f64,
        x0: &[f64; N],
        h: f64,
    ) -> Result<Outcome<N>, OdeError> {
        check_interval(t0, x0, h)?;
        let n = self.substeps(h);
        if n > self.max_steps {
            return Err(OdeError::TooManySteps {
                t: t0,
                max_steps: self.max_steps,
            });
        }
        let mut x = *x0;
        for i in 0..n {
            // Times from t0 by multiplication, so no rounding accumulates along the grid.
            let ta = t0 + i as f64 * self.h_int;
            let tb = if i + 1 == n {
                t0 + h
            } else {
                t0 + (i + 1) as f64 * self.h_int
            };
            x = step(&mut f, ta, &x, tb - ta);
            if !all_finite(&x) {
                return Err(OdeError::NonFinite { t: ta });
            }
        }
        Ok(Outcome {
            state: x,
            rhs_evaluations: 4 * n,
            next_step: None,
        })
    }
}

/// One classic RK4 step of length `h` from `(t, x)`.
fn step<const N: usize>(
    f: &mut impl FnMut(f64, &[f64; N]) -> [f64; N],
    t: f64,
    x: &[f64; N],
    h: f64,
) -> [f64; N] {
    let mut k = [[0.0; N]; 4];
    k[0] = f(t, x);
    k[1] = f(t + 0.5 * h, &combine(x, h, &[0.5], &k[..1]));
    k[2] = f(t + 0.5 * h, &combine(x, h, &[0.0, 0.5], &k[..2]));
    k[3] = f(t + h, &combine(x, h, &[0.0, 0.0, 1.0], &k[..3]));
    combine(x, h, &[1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0], &k)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math;

    #[test]
    fn substeps_land_on_the_end_without_slivers() {
        let rk = Rk4::new(1e-3).unwrap();
        // 0.1 / 1e-3 is 100 up to rounding: exactly 100 sub-steps, never 101.
        assert_eq!(rk.substeps(0.1), 100);
        // 2.5 sub-steps: two full ones and a half one.
        assert_eq!(rk.substeps(2.5e-3), 3);
        // A remainder of 1e-12 h_int is merged rather than taken as a sliver.
        assert_eq!(rk.substeps(2e-3 * (1.0 + 1e-12)), 2);
        // An interval much shorter than h_int is one short step.
        assert_eq!(rk.substeps(1e-7), 1);
    }

    #[test]
    fn integrates_a_cubic_exactly() {
        // RK4 is exact for x' = 3 t^2 (quadrature by Simpson's rule): x(1.25) = 1.25^3.
        let rk = Rk4::new(0.1).unwrap();
        let out = rk
            .integrate(|t, _| [3.0 * t * t], 0.0, &[0.0], 1.25)
            .unwrap();
        assert!((out.state[0] - 1.953125).abs() < 1e-14);
        // 13 sub-steps (12 of 0.1 and one of 0.05), 4 evaluations each.
        assert_eq!(out.rhs_evaluations, 52);
        assert_eq!(out.next_step, None);
    }

    #[test]
    fn exponential_decay_error_is_fourth_order() {
        // x' = -x over 1 s: RK4's global error is ~ h^4 / 120 * e^-1 ~ 3e-11 at h = 0.01.
        let rk = Rk4::new(0.01).unwrap();
        let out = rk.integrate(|_, x| [-x[0]], 0.0, &[1.0], 1.0).unwrap();
        let err = (out.state[0] - math::exp(-1.0f64)).abs();
        assert!(err < 1e-10 && err > 1e-12, "err = {err:e}");
    }

    #[test]
    fn refuses_bad_arguments() {
        assert_eq!(Rk4::new(0.0).unwrap_err().name, "h_int");
        assert_eq!(Rk4::new(f64::NAN).unwrap_err().name, "h_int");
        let rk = Rk4::new(0.1).unwrap();
        for h in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let err = rk.integrate(|_, x| *x, 0.0, &[1.0], h).unwrap_err();
            assert!(matches!(err, OdeError::InvalidInterval { .. }));
        }
        let err = rk.with_max_steps(5).integrate(|_, x| *x, 0.0, &[1.0], 1.0);
        assert!(matches!(
            err,
            Err(OdeError::TooManySteps { max_steps: 5, .. })
        ));
    }

    #[test]
    fn divergence_is_reported_at_the_failing_step() {
        // x' = x^2 from x = 1 blows up at t = 1; RK4 overflows shortly after.
        let rk = Rk4::new(0.01).unwrap();
        let err = rk
            .integrate(|_, x| [x[0] * x[0]], 0.0, &[1.0], 2.0)
            .unwrap_err();
        match err {
            OdeError::NonFinite { t } => assert!(t > 0.9 && t < 2.0, "t = {t}"),
            other => panic!("unexpected {other:?}"),
        }
    }
}
