"""The continuous-time designs (MZV, SinghoseEI, TwoHumpEI, ThreeHumpEI) through the FMU.

The closed forms (MZV, and the EI designs at zeta = 0) come from designs_reference.py (the
published formulas in numpy). The damped EI designs are the published fits made exact by
Newton's method: their impulses are recovered from the FMU's unit-step response (jump times
by bisection with fmi2GetFMUstate / fmi2SetFMUstate) and checked against each design's
defining equations with DESIGN.md's V, independently of the Rust code.
"""

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from designs_reference import reference
from shaper_closed_form import ITEMS

F_N = 0.3153


def residual(amplitudes, times, ratio, zeta):
    """DESIGN.md's V at omega = ratio omega_n (times in seconds, omega_n = 2 pi F_N)."""
    omega = 2 * math.pi * F_N * np.atleast_1d(ratio)[:, None]
    omega_d = omega * math.sqrt(1 - zeta * zeta)
    e = amplitudes * np.exp(zeta * omega * times)
    c, s = (e * np.cos(omega_d * times)).sum(axis=1), (e * np.sin(omega_d * times)).sum(axis=1)
    return np.exp(-zeta * omega[:, 0] * times[-1]) * np.hypot(c, s)


def band(amplitudes, times, zeta, level=0.05, step=1e-4):
    """Width of the connected band around 1 of omega/omega_n where V <= level (grid search)."""
    ratio = np.arange(0.0, 3.0 + step / 2, step)
    inside = residual(amplitudes, times, ratio, zeta) <= level * (1 + 1e-9)
    i = int(round(1.0 / step))
    lo, hi = i, i
    while lo > 0 and inside[lo - 1]:
        lo -= 1
    while hi + 1 < len(ratio) and inside[hi + 1]:
        hi += 1
    return ratio[hi] - ratio[lo]


CASES = [
    ("MZV", 0.0, 0.05),
    ("MZV", 0.1, 0.05),
    ("SinghoseEI", 0.0, 0.05),
    ("SinghoseEI", 0.1, 0.05),
    ("SinghoseEI", 0.3, 0.2),
    ("TwoHumpEI", 0.0, 0.05),
    ("TwoHumpEI", 0.0, 0.2),
    ("TwoHumpEI", 0.25, 0.05),
    ("ThreeHumpEI", 0.0, 0.05),
    ("ThreeHumpEI", 0.15, 0.05),
]


def step_response(m, times):
    """The unit-step response between the impulses at about `times` (and after the last),
    and the jump times, each bisected between its neighbours' midpoints. The FMU takes
    times within about 1e-9 s of an impulse as its instant (src/instant.rs), so a jump is
    found up to that early."""
    probes = list((times[:-1] + times[1:]) / 2) + [times[-1] + 1.0]
    m.set("u_x", 1.0)
    t, outputs, jumps = 0.0, [], [0.0]
    for k, probe in enumerate(probes):
        if k > 0:
            state, before = m.slave.getFMUState(), outputs[-1]
            lo, hi = t, probe
            while hi - lo > 1e-12:
                middle = 0.5 * (lo + hi)
                m.slave.doStep(t, middle - t)
                if abs(m.real("y_x") - before) < 1e-9:
                    lo = middle
                else:
                    hi = middle
                m.slave.setFMUState(state)
            m.slave.freeFMUState(state)
            jumps.append(0.5 * (lo + hi))
        m.slave.doStep(t, probe - t)
        t = probe
        outputs.append(m.real("y_x"))
    return np.array(outputs), np.array(jumps)


@pytest.mark.parametrize("design, zeta, v_tol", CASES)
def test_unit_step_gives_the_designs_staircase_and_figures(master, design, zeta, v_tol):
    m = master().start({"shaper": ITEMS[design], "f_n": F_N, "zeta": zeta, "V_tol": v_tol})
    amplitudes, periods = reference(design, zeta, v_tol)
    times = periods / (F_N * math.sqrt(1 - zeta * zeta))
    assert np.all(amplitudes > 0) and amplitudes.sum() == pytest.approx(1.0, abs=1e-15)
    assert m.integer("n_impulses") == len(amplitudes)
    outputs, jumps = step_response(m, times)
    if design != "MZV" and zeta > 0:
        # The exact design is near the fit (within 0.05; 0.036 at zeta = 0.3, V_tol = 0.2), and where the fit misses the design's
        # condition at omega_n (V_tol for EI and ThreeHumpEI, 0 for TwoHumpEI) by up to
        # 9 % of V_tol, the FMU meets it to 1e-10 (1e-8 as recovered here).
        found = np.diff(outputs, prepend=0.0)
        np.testing.assert_allclose(found, amplitudes, atol=0.05)
        np.testing.assert_allclose(jumps, times, atol=0.05 * times[-1])
        wanted = 0.0 if design == "TwoHumpEI" else v_tol
        # (A time error of 1e-9 s moves V by about omega_n 1e-9 = 2e-9.)
        assert residual(found, jumps, 1.0, zeta)[0] == pytest.approx(wanted, abs=1e-8)
        assert m.real("V_design") == pytest.approx(wanted, abs=1e-10)
        assert m.real("duration") == pytest.approx(jumps[-1], abs=2e-9)
        return
    assert m.real("duration") == pytest.approx(times[-1], rel=1e-12)
    np.testing.assert_allclose(jumps, times, rtol=0, atol=2e-9)
    v_design = residual(amplitudes, times, 1.0, zeta)[0]
    assert m.real("V_design") == pytest.approx(v_design, abs=1e-12)
    assert m.real("I_5") == pytest.approx(band(amplitudes, times, zeta), abs=2e-4)
    # A unit step at t = 0: between impulses i and i + 1 the output is A_1 + ... + A_i.
    np.testing.assert_allclose(outputs, np.cumsum(amplitudes), rtol=0, atol=1e-14)


def test_damped_three_hump_ei_has_its_three_humps_at_v_tol(master):
    # Beyond omega_n: the side humps of the exact damped design reach V_tol (scanned in numpy
    # on the impulses recovered from the FMU), where the fit's are 0.044, 0.048 and 0.056.
    zeta = 0.15
    m = master().start({"shaper": ITEMS["ThreeHumpEI"], "f_n": F_N, "zeta": zeta, "V_tol": 0.05})
    amplitudes, periods = reference("ThreeHumpEI", zeta, 0.05)
    outputs, jumps = step_response(m, periods / (F_N * math.sqrt(1 - zeta * zeta)))
    ratio = np.arange(0.5, 1.5, 1e-5)
    v = residual(np.diff(outputs, prepend=0.0), jumps, ratio, zeta)
    humps = v[1:-1][(v[1:-1] > v[:-2]) & (v[1:-1] > v[2:])]
    np.testing.assert_allclose(humps, 0.05, atol=1e-7)
    assert len(humps) == 3


@pytest.mark.parametrize(
    "design, zeta, v_tol, expected",
    [
        ("ThreeHumpEI", 0.25, 0.05, ["zeta = 0.25", "[0, 0.2] for ThreeHumpEI"]),
        ("TwoHumpEI", 0.31, 0.05, ["zeta = 0.31", "[0, 0.3] for TwoHumpEI"]),
        ("SinghoseEI", 0.5, 0.05, ["zeta = 0.5", "[0, 0.3] for SinghoseEI"]),
        ("TwoHumpEI", 0.1, 0.1, ["V_tol = 0.1", "0.05 only for TwoHumpEI with zeta > 0"]),
        ("ThreeHumpEI", 0.1, 0.02, ["V_tol = 0.02", "0.05 only for ThreeHumpEI with zeta > 0"]),
        ("SinghoseEI", 0.1, 0.3, ["V_tol = 0.3", "[0.001, 0.2] for SinghoseEI with zeta > 0"]),
    ],
)
def test_a_combination_outside_a_fit_is_refused_with_the_reason(master, design, zeta, v_tol, expected):
    # Each value alone is fine (the layer checks a parameter against the other start values
    # when it is set); the combination is refused when the model is built from all of them.
    m = master()
    with pytest.raises(FMICallException) as e:
        m.start({"shaper": ITEMS[design], "zeta": zeta, "V_tol": v_tol})
    assert "fmi2ExitInitializationMode" in str(e.value) and "error" in str(e.value)
    text = " ".join(t for _, _, t, _ in m.errors())
    assert all(part in text for part in expected), text
