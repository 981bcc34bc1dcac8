"""Impulse sequences of the zeta = 0 shapers in closed form, independent of the FMU's code.

ZV^(n) family: binomial taps (1 + z^-1)^n / 2^n, T = half a period apart (DESIGN.md section 3).
EI: H(z) = (1 + 2 cos(Delta pi) z^-1 + z^-2) / K, K = 2 + 2 cos(Delta pi), with
V(omega_n) = tan^2(Delta pi / 2) = V_tol, so Delta = (2 / pi) atan(sqrt(V_tol)).
"""

import math

import numpy as np

ITEMS = {
    "none": 1,
    "ZV": 2,
    "ZVD": 3,
    "ZVDD": 4,
    "ZVDDD": 5,
    "EI": 6,
    "MZV": 7,
    "SinghoseEI": 8,
    "TwoHumpEI": 9,
    "ThreeHumpEI": 10,
    "SI": 11,
}


def impulses(design: str, f_n: float, v_tol: float = 0.05):
    half_period = 0.5 / f_n
    if design == "none":
        amplitudes = [1.0]
    elif design == "EI":
        c = 2.0 * math.cos(2.0 * math.atan(math.sqrt(v_tol)))
        amplitudes = [1.0 / (2.0 + c), c / (2.0 + c), 1.0 / (2.0 + c)]
    else:
        n = {"ZV": 1, "ZVD": 2, "ZVDD": 3, "ZVDDD": 4}[design]
        amplitudes = [math.comb(n, k) / 2.0**n for k in range(n + 1)]
    times = [k * half_period for k in range(len(amplitudes))]
    return np.array(amplitudes), np.array(times)


def held(points, values, s, tolerance=1e-9):
    """The sample-and-hold signal: values[j] on [points[j], points[j+1]), values[0] before.

    A time within `tolerance` (relative, as the FMU's) of a point belongs to that point.
    """
    s = np.atleast_1d(s)
    k = np.searchsorted(points, s + tolerance * np.maximum(np.abs(s), 1.0), side="right") - 1
    return np.asarray(values)[np.clip(k, 0, len(values) - 1)]


def shaped_held(points, values, t, amplitudes, times):
    """sum A_i u(t - t_i) for the held input; the undelayed impulse sees the value last set."""
    total = 0.0
    for a, delay in zip(amplitudes, times):
        total += a * held(points, values, t - delay)[0]
    return total
