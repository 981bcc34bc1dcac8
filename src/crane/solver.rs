//! The choice of integrator for the crane and its dispatch.

use crate::ode::{DormandPrince, OdeError, Outcome, Rk4};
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
}

impl Default for Solver {
    /// Dormand-Prince with `rtol = 1e-8`, `atol = 1e-10`.
    fn default() -> Self {
        Self::DormandPrince {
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
}

impl Integrator {
    /// The integrator for `solver`, or the setting that is out of range.
    pub(super) fn new(solver: &Solver) -> Result<Self, RangeError> {
        Ok(match *solver {
            Solver::Rk4 { h_int } => Self::Rk4(Rk4::new(h_int)?),
            Solver::DormandPrince { rtol, atol } => {
                Self::DormandPrince(DormandPrince::new(rtol, atol)?)
            }
        })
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
        }
    }
}
