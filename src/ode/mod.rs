//! Ordinary differential equation integrators: fixed-step RK4 and adaptive Dormand-Prince 5(4)
//! and 8(5,3).
//!
//! Each integrates an autonomous or time-dependent system `x' = f(t, x)` over a fixed-size
//! state `[f64; N]` across one interval `[t0, t0 + h]`, land exactly on its end and count
//! the right-hand-side evaluations. Neither knows anything about the crane or FMI.

mod combine;
mod control;
mod dense;
mod dop853;
mod dopri5;
mod error;
mod rk4;

pub use dense::DenseStep;
pub use dop853::Dop853;
pub use dopri5::DormandPrince;
pub use error::OdeError;
pub use rk4::Rk4;

/// The result of integrating over one interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome<const N: usize> {
    /// The state at the end of the interval.
    pub state: [f64; N],
    /// How many times the right-hand side was evaluated.
    pub rhs_evaluations: u64,
    /// The step size an adaptive method proposes for the next interval (`None` for a
    /// fixed-step method). Store it and pass it back to continue exactly where this left off.
    pub next_step: Option<f64>,
}

/// Refuse an interval length that is not a finite number > 0, or a non-finite start.
fn check_interval<const N: usize>(t0: f64, x0: &[f64; N], h: f64) -> Result<(), OdeError> {
    if !(h.is_finite() && h > 0.0 && t0.is_finite()) {
        return Err(OdeError::InvalidInterval { t: t0, h });
    }
    if !all_finite(x0) {
        return Err(OdeError::NonFinite { t: t0 });
    }
    Ok(())
}

/// True when every component is finite.
fn all_finite<const N: usize>(x: &[f64; N]) -> bool {
    x.iter().all(|v| v.is_finite())
}
