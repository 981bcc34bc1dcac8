//! Newton refinement of the curve-fitted EI designs: from the published fit, solve the
//! design's own equations (unit gain, the zeros and the humps of `V`) to full precision.
//!
//! Times are in damped periods and frequencies in `r = omega/omega_n`, so the residual
//! vector of DESIGN.md at `r` is `R(r) = sum_k A_k exp(zeta r c (t_k - t_N)) exp(j 2 pi r t_k)`
//! with `c = 2 pi/sqrt(1 - zeta^2)`. A zero asks `Re R = Im R = 0`, a hump
//! `|R|^2 = V_tol^2` with `d|R|^2/dr = 0`. With `A_1 = 1 - sum` of the others and `t_1 = 0`,
//! each free frequency (a zero or hump whose place follows from the design) is one more
//! unknown; the designs here have as many equations as unknowns.

use super::ImpulseSequence;
use crate::math;
use std::f64::consts::PI;

/// Where a feature of `V` sits: at the design frequency, or near `r` where the fit puts it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Place {
    /// At `omega_n` (r = 1).
    Design,
    /// Free, starting from this ratio.
    Near(f64),
}

/// A condition on `V` that defines the design.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Feature {
    /// `V = 0` there.
    Zero(Place),
    /// `V = V_tol` there, a maximum.
    Hump(Place),
}

/// The design of `fit` (the published fit as a function of `zeta`) refined at `zeta`:
/// `at_design` at `omega_n`, and on each side of it the first `per_side` extrema of the
/// fit's `V` (scanning outwards, alternating), each a zero (a minimum) or a hump (a
/// maximum), solved by Newton's method from the fit. Where that does not converge, the
/// damping is raised to `zeta` in `CONTINUATION` steps, each started from the last
/// solution. `None` where no proper sequence is found.
pub(super) fn refine_fit(
    fit: impl Fn(f64) -> ImpulseSequence,
    zeta: f64,
    v_tol: f64,
    at_design: Feature,
    per_side: usize,
) -> Option<ImpulseSequence> {
    let direct = |z: f64| {
        let start = fit(z);
        refine(
            &start,
            z,
            v_tol,
            &extrema(&start, z, v_tol, at_design, per_side)?,
        )
    };
    if let Some((shaper, _)) = direct(zeta) {
        return Some(shaper);
    }
    let (mut shaper, mut features) = direct(zeta / CONTINUATION as f64)?;
    for k in 2..=CONTINUATION {
        let z = zeta * k as f64 / CONTINUATION as f64;
        (shaper, features) = refine(&shaper, z, v_tol, &features)?;
    }
    Some(shaper)
}

/// Steps of damping when the refinement goes up from a small damping to the one asked.
const CONTINUATION: usize = 16;

/// `at_design` and the first `per_side` extrema on each side of `omega_n` of the `V` of
/// `shaper`, as features; `None` where fewer are found.
fn extrema(
    shaper: &ImpulseSequence,
    zeta: f64,
    v_tol: f64,
    at_design: Feature,
    per_side: usize,
) -> Option<Vec<Feature>> {
    let problem = Problem {
        n: shaper.len(),
        zeta,
        v_tol,
        features: &[],
    };
    let v = |r: f64| problem.power(&shaper.amplitudes, &shaper.times, r);
    let mut features = vec![at_design];
    for direction in [-1.0, 1.0] {
        // Outwards the extrema alternate, starting with the other kind than at omega_n;
        // one of the same kind close by is the design's own feature, moved by damping.
        let mut want_max = matches!(at_design, Feature::Zero(_));
        let mut found = 0;
        let mut r = 1.0 + direction * SCAN_START;
        while found < per_side && (SCAN_LOW..=SCAN_HIGH).contains(&r) {
            let (before, here, after) = (v(r - SCAN_STEP), v(r), v(r + SCAN_STEP));
            let is_max = here > before && here > after;
            let is_min = here < before && here < after;
            if (want_max && is_max) || (!want_max && is_min) {
                features.push(if is_max {
                    Feature::Hump(Place::Near(r))
                } else {
                    Feature::Zero(Place::Near(r))
                });
                found += 1;
                want_max = !want_max;
            }
            r += direction * SCAN_STEP;
        }
        if found < per_side {
            return None;
        }
    }
    Some(features)
}

/// The scan for the fit's extrema: from this far off `omega_n`, in these steps, within
/// these ratios.
const SCAN_START: f64 = 0.01;
const SCAN_STEP: f64 = 1e-3;
const SCAN_LOW: f64 = 0.05;
const SCAN_HIGH: f64 = 3.0;

/// Newton steps at most.
const ITERATIONS: usize = 50;
/// Converged when every equation holds to this: above the noise of the hump's slope by
/// central differences (about 1e-12), and `V_tol^2` to this puts `V` within 1e-10 of it.
const TOLERANCE: f64 = 5e-12;
/// Relative step of the finite-difference Jacobian.
const DIFFERENCE: f64 = 1e-7;

/// The impulses (times in damped periods) that satisfy `features` exactly, from `start`,
/// with the features at the places found; `None` where Newton's method does not converge
/// or the result has a non-positive impulse or unordered times.
fn refine(
    start: &ImpulseSequence,
    zeta: f64,
    v_tol: f64,
    features: &[Feature],
) -> Option<(ImpulseSequence, Vec<Feature>)> {
    let n = start.len();
    let free: Vec<f64> = features
        .iter()
        .filter_map(|f| match f {
            Feature::Zero(Place::Near(r)) | Feature::Hump(Place::Near(r)) => Some(*r),
            _ => None,
        })
        .collect();
    // Unknowns: A_2..A_n, t_2..t_n, the free frequencies.
    let mut x: Vec<f64> = start.amplitudes[1..]
        .iter()
        .chain(&start.times[1..])
        .chain(&free)
        .copied()
        .collect();
    let problem = Problem {
        n,
        zeta,
        v_tol,
        features,
    };
    for _ in 0..ITERATIONS {
        let f = problem.equations(&x);
        if f.iter().all(|e| e.abs() <= TOLERANCE) {
            let mut places = x[2 * (n - 1)..].iter();
            let found = features
                .iter()
                .map(|f| match f {
                    Feature::Zero(Place::Near(_)) => {
                        Some(Feature::Zero(Place::Near(*places.next()?)))
                    }
                    Feature::Hump(Place::Near(_)) => {
                        Some(Feature::Hump(Place::Near(*places.next()?)))
                    }
                    other => Some(*other),
                })
                .collect::<Option<Vec<_>>>()?;
            return Some((problem.sequence(&x)?, found));
        }
        let jacobian = problem.jacobian(&x, &f);
        let step = solve(jacobian, f.clone())?;
        // Backtracking: the largest of 1, 1/2, 1/4, ... of the step that lowers the
        // largest residual.
        let size = |f: &[f64]| f.iter().fold(0.0f64, |m, e| m.max(e.abs()));
        let now = size(&f);
        let mut fraction = 1.0;
        let next = loop {
            let trial: Vec<f64> = x
                .iter()
                .zip(&step)
                .map(|(xi, di)| xi - fraction * di)
                .collect();
            if size(&problem.equations(&trial)) < now || fraction < 1e-3 {
                break trial;
            }
            fraction *= 0.5;
        };
        x = next;
    }
    None
}

/// The equations of one design.
struct Problem<'a> {
    n: usize,
    zeta: f64,
    v_tol: f64,
    features: &'a [Feature],
}

impl Problem<'_> {
    /// The amplitudes, times and free frequencies in `x`.
    fn parts<'x>(&self, x: &'x [f64]) -> (Vec<f64>, Vec<f64>, &'x [f64]) {
        let m = self.n - 1;
        let rest = &x[..m];
        let amplitudes = std::iter::once(1.0 - rest.iter().sum::<f64>())
            .chain(rest.iter().copied())
            .collect();
        let times = std::iter::once(0.0)
            .chain(x[m..2 * m].iter().copied())
            .collect();
        (amplitudes, times, &x[2 * m..])
    }

    /// The residual vector `R(r)` (real, imaginary).
    fn residual(&self, amplitudes: &[f64], times: &[f64], r: f64) -> (f64, f64) {
        let c = 2.0 * PI / ((1.0 - self.zeta) * (1.0 + self.zeta)).sqrt();
        let t_n = times[times.len() - 1];
        amplitudes
            .iter()
            .zip(times)
            .fold((0.0, 0.0), |(re, im), (a, t)| {
                let decay = a * math::exp(self.zeta * r * c * (t - t_n));
                let (sin, cos) = math::sin_cos(2.0 * PI * r * t);
                (re + decay * cos, im + decay * sin)
            })
    }

    /// `|R(r)|^2`.
    fn power(&self, amplitudes: &[f64], times: &[f64], r: f64) -> f64 {
        let (re, im) = self.residual(amplitudes, times, r);
        re * re + im * im
    }

    /// Every equation's residual at `x`.
    fn equations(&self, x: &[f64]) -> Vec<f64> {
        let (amplitudes, times, free) = self.parts(x);
        let mut free = free.iter();
        let mut out = Vec::with_capacity(x.len());
        for feature in self.features {
            let (place, hump) = match feature {
                Feature::Zero(p) => (p, false),
                Feature::Hump(p) => (p, true),
            };
            let r = match place {
                Place::Design => 1.0,
                Place::Near(_) => *free.next().expect("one unknown per free place"),
            };
            if hump {
                // The slope by a central difference of a smooth function: its error (about
                // 1e-10 relative) moves only the hump's place; V there is V_tol exactly.
                let h = 1e-5;
                let slope = (self.power(&amplitudes, &times, r + h)
                    - self.power(&amplitudes, &times, r - h))
                    / (2.0 * h);
                out.push(self.power(&amplitudes, &times, r) - self.v_tol * self.v_tol);
                out.push(slope);
            } else {
                let (re, im) = self.residual(&amplitudes, &times, r);
                out.push(re);
                out.push(im);
            }
        }
        out
    }

    /// The Jacobian of [`equations`](Self::equations) by forward differences.
    fn jacobian(&self, x: &[f64], f: &[f64]) -> Vec<Vec<f64>> {
        let mut columns = Vec::with_capacity(x.len());
        for i in 0..x.len() {
            let mut moved = x.to_vec();
            let h = DIFFERENCE * x[i].abs().max(1e-3);
            moved[i] += h;
            let g = self.equations(&moved);
            columns.push(
                g.iter()
                    .zip(f)
                    .map(|(g, f)| (g - f) / h)
                    .collect::<Vec<f64>>(),
            );
        }
        // Rows of the matrix from its columns.
        (0..f.len())
            .map(|row| columns.iter().map(|c| c[row]).collect())
            .collect()
    }

    /// The design in `x`, if its impulses are positive and its times ascending.
    fn sequence(&self, x: &[f64]) -> Option<ImpulseSequence> {
        let (amplitudes, times, _) = self.parts(x);
        let proper = amplitudes.iter().all(|a| *a > 0.0) && times.windows(2).all(|w| w[0] < w[1]);
        proper.then_some(ImpulseSequence { amplitudes, times })
    }
}

/// `J^-1 f` by Gaussian elimination with partial pivoting; `None` for a singular or
/// non-square system.
fn solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    if a.len() != n || a.iter().any(|row| row.len() != n) {
        return None;
    }
    for col in 0..n {
        let pivot = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[pivot][col] == 0.0 || !a[pivot][col].is_finite() {
            return None;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        let (upper, lower) = a.split_at_mut(col + 1);
        let pivot_row = &upper[col];
        for (offset, row) in lower.iter_mut().enumerate() {
            let factor = row[col] / pivot_row[col];
            for (entry, above) in row[col..].iter_mut().zip(&pivot_row[col..]) {
                *entry -= factor * above;
            }
            b[col + 1 + offset] -= factor * b[col];
        }
    }
    let mut x = vec![0.0; n];
    for row in (0..n).rev() {
        let sum: f64 = (row + 1..n).map(|k| a[row][k] * x[k]).sum();
        x[row] = (b[row] - sum) / a[row][row];
    }
    Some(x)
}
