//! The choice of integrator for the crane and its dispatch.

use crate::ode::{Dop853, DormandPrince, OdeError, Outcome, Rk4};
use crate::validation::RangeError;

/// Which integrator advances the crane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Solver {
    /// Classic RK4 with fixed internal step `h_int` \[s\] (> 0).
    Rk4 {
        /// The internal step \[s\].
        h_int: f64,
    },
    /// Adaptive Dormand-Prince 5(4) with relative and absolute tolerances (> 0).
    DormandPrince {
        /// Relative tolerance.
        rtol: f64,
        /// Absolute tolerance (in the state's SI units).
        atol: f64,
    },
    /// Adaptive Dormand-Prince 8(5,3) with relative and absolute tolerances (> 0). While
    /// the inputs stay the same the crane steps past the communication points with
    /// Dormand-Prince 5(4) at the same tolerances, for its dense output: there the error
    /// is 5(4)'s, within the tolerances but not below them as 8(5,3)'s often is.
    Dop853 {
        /// Relative tolerance.
        rtol: f64,
        /// Absolute tolerance (in the state's SI units).
        atol: f64,
    },
}

impl Default for Solver {
    /// Dormand-Prince 8(5,3) with `rtol = 1e-8`, `atol = 1e-10`.
    fn default() -> Self {
        Self::Dop853 {
            rtol: 1e-8,
            atol: 1e-10,
        }
    }
}

impl Solver {
    /// Check the settings (errors named `"h_int"`, `"rtol"`, `"atol"`).
    pub fn validate(&self) -> Result<(), RangeError> {
        Integrator::new(self).map(|_| ())
    }
}

/// A configured integrator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Integrator {
    Rk4(Rk4),
    DormandPrince(DormandPrince),
    /// DOP853 lands on the communication points; `past` steps past them.
    Dop853 {
        landing: Dop853,
        past: DormandPrince,
    },
}

impl Integrator {
    /// The integrator for `solver`, or the setting that is out of range.
    pub(super) fn new(solver: &Solver) -> Result<Self, RangeError> {
        Ok(match *solver {
            Solver::Rk4 { h_int } => Self::Rk4(Rk4::new(h_int)?),
            Solver::DormandPrince { rtol, atol } => {
                Self::DormandPrince(DormandPrince::new(rtol, atol)?)
            }
            Solver::Dop853 { rtol, atol } => Self::Dop853 {
                landing: Dop853::new(rtol, atol)?,
                past: DormandPrince::new(rtol, atol)?,
            },
        })
    }

    /// The integrator that steps past the communication points while the inputs stay the
    /// same, where there is one (the adaptive methods).
    pub(super) fn stepping_past(&self) -> Option<DormandPrince> {
        match *self {
            Self::Rk4(_) => None,
            Self::DormandPrince(dp) | Self::Dop853 { past: dp, .. } => Some(dp),
        }
    }

    /// Integrate `f` from `(t0, x0)` over `h`, starting with step size `step` where the
    /// method is adaptive.
    pub(super) fn integrate<const N: usize>(
        &self,
        f: impl FnMut(f64, &[f64; N]) -> [f64; N],
        t0: f64,
        x0: &[f64; N],
        h: f64,
        step: Option<f64>,
    ) -> Result<Outcome<N>, OdeError> {
        match self {
            Self::Rk4(rk) => rk.integrate(f, t0, x0, h),
            Self::DormandPrince(dp) => dp.integrate(f, t0, x0, h, step),
            Self::Dop853 { landing, .. } => landing.integrate(f, t0, x0, h, step),
        }
    }
}
