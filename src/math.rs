//! The transcendental functions of the models, from the pure-Rust `libm` crate (a port of
//! musl's libm), so that every platform computes the same bits.
//!
//! `f64::sin` and its kind call the platform's C library (glibc on Linux, msvcrt on
//! Windows, Apple's libm on macOS), whose results differ in the last bit; an FMU built for
//! each platform would then give slightly different numbers for the same inputs. With
//! these functions the linux64 and win64 binaries are bit-identical (checked under Wine by
//! `tests/platform_parity.rs`); `benches/crane_step.rs` measures what they cost against
//! the platform's. `sqrt` stays `f64::sqrt`: IEEE 754 rounds it correctly everywhere.
//! `clippy.toml` refuses the `f64` methods in this crate so that none comes back.

use num_complex::Complex64;

/// Sine of `x` (radians).
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// Cosine of `x` (radians).
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// `(sin x, cos x)`, computed together.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// Tangent of `x` (radians).
#[inline]
pub fn tan(x: f64) -> f64 {
    libm::tan(x)
}

/// Arc tangent of `x`, in (-pi/2, pi/2).
#[inline]
pub fn atan(x: f64) -> f64 {
    libm::atan(x)
}

/// Arc sine of `x`, in [-pi/2, pi/2].
#[inline]
pub fn asin(x: f64) -> f64 {
    libm::asin(x)
}

/// Arc cosine of `x`, in [0, pi].
#[inline]
pub fn acos(x: f64) -> f64 {
    libm::acos(x)
}

/// `e^x`.
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// `x^y`.
#[inline]
pub fn pow(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// Cube root of `x`.
#[inline]
pub fn cbrt(x: f64) -> f64 {
    libm::cbrt(x)
}

/// `sqrt(x^2 + y^2)` without overflow.
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// `r e^(j theta)`.
#[inline]
pub fn from_polar(r: f64, theta: f64) -> Complex64 {
    let (s, c) = sin_cos(theta);
    Complex64::new(r * c, r * s)
}

/// `e^z` for a complex `z`.
#[inline]
pub fn complex_exp(z: Complex64) -> Complex64 {
    from_polar(exp(z.re), z.im)
}

/// `|z|`.
#[inline]
pub fn norm(z: Complex64) -> f64 {
    hypot(z.re, z.im)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn complex_helpers_agree_with_num_complex() {
        // num-complex computes the same quantities with the platform's libm: the two agree
        // to the last bit or two, so a swapped re/im or sign would show at once.
        #[allow(clippy::disallowed_methods)]
        for (re, im) in [(0.3, -1.2), (-2.0, 0.7), (0.0, 3.0), (1.5, 0.0)] {
            let z = Complex64::new(re, im);
            let (ours, theirs) = (complex_exp(z), z.exp());
            assert!(
                (ours - theirs).norm() <= 1e-15 * theirs.norm(),
                "{ours} vs {theirs}"
            );
            assert!((norm(z) - z.norm()).abs() <= 1e-15 * z.norm());
            let p = from_polar(2.0, im);
            assert!((p - Complex64::from_polar(2.0, im)).norm() <= 1e-15);
        }
    }

    #[test]
    fn real_functions_are_correct_to_the_last_bits() {
        // Known values: sin(pi/6) = 1/2, cos(pi/3) = 1/2, tan(pi/4) = 1, atan(1) = pi/4,
        // asin(1/2) = pi/6, e^1 = e, 2^10 = 1024, cbrt(27) = 3, hypot(3, 4) = 5.
        use std::f64::consts::{E, FRAC_PI_4, FRAC_PI_6, PI};
        let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * b.abs();
        assert!(close(sin(FRAC_PI_6), 0.5));
        assert!(close(cos(PI / 3.0), 0.5));
        assert!(close(tan(FRAC_PI_4), 1.0));
        assert!(close(atan(1.0), FRAC_PI_4));
        assert!(close(asin(0.5), FRAC_PI_6));
        assert!(close(exp(1.0), E));
        assert_eq!(pow(2.0, 10.0), 1024.0);
        assert_eq!(cbrt(27.0), 3.0);
        assert_eq!(hypot(3.0, 4.0), 5.0);
        let (s, c) = sin_cos(0.7);
        assert_eq!((s, c), (sin(0.7), cos(0.7)));
    }
}
