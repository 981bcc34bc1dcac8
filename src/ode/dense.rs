//! One accepted Dormand-Prince step with its continuous extension, to read the solution
//! anywhere inside the step and to continue after it.

/// Shampine's (1986) dense-output weights of Dormand-Prince 5(4), for stages 1, 3..7
/// (stage 2 has weight 0): the fourth-order continuous extension `r5` term below.
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// A step from `t0` over `h` with `y(t0 + s h) = r1 + s (r2 + (1 - s) (r3 + s (r4 +
/// (1 - s) r5)))`, `s` in `[0, 1]`: the Hermite cubic through both ends and their slopes
/// plus Shampine's correction, fourth-order accurate everywhere in the step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DenseStep<const N: usize> {
    t0: f64,
    h: f64,
    /// `r1 .. r5`.
    coefficients: [[f64; N]; 5],
    /// The state at `t0 + h` and its derivative there (the next step's first stage).
    end: [f64; N],
    end_rate: [f64; N],
    /// The step size the controller proposes after this step.
    next_step: f64,
}

impl<const N: usize> DenseStep<N> {
    /// Number of values of [`to_values`](Self::to_values).
    pub const VALUES: usize = 3 + 7 * N;

    /// The step from `(t0, x0)` over `h` to `x1`, with the stages `k` of the tableau
    /// (`k[6]` the derivative at `x1`) and the proposed next step size.
    pub(super) fn new(
        t0: f64,
        h: f64,
        x0: &[f64; N],
        x1: &[f64; N],
        k: &[[f64; N]; 7],
        next_step: f64,
    ) -> Self {
        let mut r = [[0.0; N]; 5];
        for i in 0..N {
            let change = x1[i] - x0[i];
            let start_slope = h * k[0][i] - change;
            r[0][i] = x0[i];
            r[1][i] = change;
            r[2][i] = start_slope;
            r[3][i] = change - h * k[6][i] - start_slope;
            r[4][i] = h * D.iter().zip(k).map(|(d, kj)| d * kj[i]).sum::<f64>();
        }
        Self {
            t0,
            h,
            coefficients: r,
            end: *x1,
            end_rate: k[6],
            next_step,
        }
    }

    /// The time at the end of the step.
    pub fn end_time(&self) -> f64 {
        self.t0 + self.h
    }

    /// The state at the end of the step and its derivative there.
    pub fn end(&self) -> (&[f64; N], &[f64; N]) {
        (&self.end, &self.end_rate)
    }

    /// The step size to try after this step.
    pub fn next_step(&self) -> f64 {
        self.next_step
    }

    /// Whether `t` lies in the step, `[t0, t0 + h]`.
    pub fn covers(&self, t: f64) -> bool {
        self.t0 <= t && t <= self.end_time()
    }

    /// The solution at `t` (in the step; the end itself is returned exactly).
    pub fn at(&self, t: f64) -> [f64; N] {
        if t == self.end_time() {
            return self.end;
        }
        let s = (t - self.t0) / self.h;
        let s1 = 1.0 - s;
        let [r1, r2, r3, r4, r5] = &self.coefficients;
        std::array::from_fn(|i| r1[i] + s * (r2[i] + s1 * (r3[i] + s * (r4[i] + s1 * r5[i]))))
    }

    /// `[t0, h, next_step, r1 .. r5, end, end_rate]`, for [`from_values`](Self::from_values).
    pub fn to_values(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&[self.t0, self.h, self.next_step]);
        for v in self.coefficients.iter().chain([&self.end, &self.end_rate]) {
            out.extend_from_slice(v);
        }
    }

    /// The step of [`to_values`](Self::to_values); `None` unless there are
    /// [`VALUES`](Self::VALUES) finite values with `h > 0` and `next_step > 0`.
    pub fn from_values(values: &[f64]) -> Option<Self> {
        if values.len() != Self::VALUES || !values.iter().all(|v| v.is_finite()) {
            return None;
        }
        let (head, rest) = values.split_at(3);
        let [t0, h, next_step] = [head[0], head[1], head[2]];
        if !(h > 0.0 && next_step > 0.0) {
            return None;
        }
        let vector = |j: usize| -> [f64; N] { std::array::from_fn(|i| rest[j * N + i]) };
        Some(Self {
            t0,
            h,
            coefficients: std::array::from_fn(vector),
            end: vector(5),
            end_rate: vector(6),
            next_step,
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::math;
    use crate::ode::DormandPrince;

    /// The pendulum `x'' = -sin x` as a first-order system.
    fn pendulum(_: f64, x: &[f64; 2]) -> [f64; 2] {
        [x[1], -math::sin(x[0])]
    }

    /// A nonlinear, forced system without symmetries that could hide an error term.
    fn forced(t: f64, x: &[f64; 2]) -> [f64; 2] {
        [x[1] * x[0], -math::sin(x[0]) + math::exp(t)]
    }

    /// The largest error of the dense output at a quarter, half and three quarters of
    /// one step of `h`, against a tight reference run to each instant.
    fn interpolation_error(h: f64) -> f64 {
        let dp = DormandPrince::new(1.0, 1.0).unwrap();
        let tight = DormandPrince::new(1e-14, 1e-14).unwrap();
        let x0 = [1.0, 0.3];
        // Loose tolerances and h_max = h: the run takes exactly one step of h.
        let (step, _) = dp.integrate_past(forced, 0.0, &x0, h, Some(h), h).unwrap();
        [0.25, 0.5, 0.75]
            .map(|s| {
                let exact = tight
                    .integrate(forced, 0.0, &x0, s * h, None)
                    .unwrap()
                    .state;
                (step.at(s * h)[0] - exact[0]).abs()
            })
            .into_iter()
            .fold(0.0, f64::max)
    }

    #[test]
    fn the_dense_output_is_fourth_order_inside_the_step() {
        // A fourth-order continuous extension has local error O(h^5): halving h divides
        // it by 2^5 = 32. (Without Shampine's r5 term, the Hermite cubic alone, the ratio
        // is 16 to 18; with one weight 1 % off, about 2.)
        let errors = [0.2, 0.1, 0.05].map(interpolation_error);
        for pair in errors.windows(2) {
            let ratio = pair[0] / pair[1];
            assert!(
                (26.0..40.0).contains(&ratio),
                "errors {errors:?}, ratio {ratio}"
            );
        }
    }

    #[test]
    fn the_dense_output_meets_both_ends_with_their_slopes() {
        let dp = DormandPrince::new(1e-6, 1e-9).unwrap();
        let (step, _) = dp
            .integrate_past(pendulum, 0.0, &[1.0, 0.0], 0.3, None, 1.0)
            .unwrap();
        let (t0, t1) = (step.end_time() - step.h, step.end_time());
        let (end, end_rate) = step.end();
        assert_eq!(step.at(t1), *end);
        // The slope of the interpolant at its ends, by central differences (O(d^2)).
        let d = 1e-6 * step.h;
        let slope = |t: f64| {
            let (a, b) = (step.at(t - d), step.at(t + d));
            [(b[0] - a[0]) / (2.0 * d), (b[1] - a[1]) / (2.0 * d)]
        };
        let start = step.at(t0);
        for (got, want) in [(slope(t0), pendulum(t0, &start)), (slope(t1), *end_rate)] {
            for i in 0..2 {
                assert!((got[i] - want[i]).abs() < 1e-6, "{got:?} against {want:?}");
            }
        }
    }

    #[test]
    fn a_step_goes_through_its_values_and_back() {
        let dp = DormandPrince::new(1e-6, 1e-9).unwrap();
        let (step, _) = dp
            .integrate_past(pendulum, 2.0, &[0.5, 0.1], 2.3, None, 1.0)
            .unwrap();
        let mut values = Vec::new();
        step.to_values(&mut values);
        assert_eq!(values.len(), super::DenseStep::<2>::VALUES);
        assert_eq!(super::DenseStep::from_values(&values), Some(step));
        for (index, value) in [(1, 0.0), (2, -1.0), (9, f64::NAN)] {
            let mut bad = values.clone();
            bad[index] = value;
            assert_eq!(super::DenseStep::<2>::from_values(&bad), None, "{index}");
        }
        assert_eq!(super::DenseStep::<2>::from_values(&values[1..]), None);
    }
}
