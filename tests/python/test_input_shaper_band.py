"""Band and two-mode designs through the FMU: SI (specified insensitivity) over [f_low, f_high],
a second mode (shaper2, f_n2, zeta2) convolved with the first, and two SI modes in one design.

The expected numbers are closed forms computed here: two equal impulses 2 acos(V_tol)/omega
apart for one frequency, the undamped EI and two-hump EI for their own bands (Singhose's
formulas in designs_reference.py), the ZV half periods for two ZV modes; V over a band is
DESIGN.md's formula in numpy.
"""

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from designs_reference import reference
from shaper_closed_form import ITEMS

F_N = 0.3153
V_TOL = 0.05


def residual(amplitudes, times, omega, zeta):
    """DESIGN.md's V at angular frequencies `omega`."""
    omega = np.atleast_1d(omega)[:, None]
    omega_d = omega * math.sqrt(1 - zeta * zeta)
    e = amplitudes * np.exp(zeta * omega * (times - times[-1]))
    return np.hypot((e * np.cos(omega_d * times)).sum(axis=1), (e * np.sin(omega_d * times)).sum(axis=1))


def own_band(amplitudes, times, level=V_TOL, step=1e-5):
    """The edges in Hz of the band around F_N where V <= level (grid search in numpy)."""
    ratio = np.arange(0.3, 2.0, step)
    inside = residual(amplitudes, times, 2 * math.pi * F_N * ratio, 0.0) <= level * (1 + 1e-9)
    i = int(round((1.0 - 0.3) / step))
    lo, hi = i, i
    while inside[lo - 1]:
        lo -= 1
    while inside[hi + 1]:
        hi += 1
    return ratio[lo] * F_N, ratio[hi] * F_N


def staircase(m, times):
    """The FMU's response to a unit step at t = 0 between its impulses and after the last."""
    probes = list((np.asarray(times[:-1]) + np.asarray(times[1:])) / 2) + [times[-1] + 1.0]
    m.set("u_x", 1.0)
    t, outputs = 0.0, []
    for probe in probes:
        m.slave.doStep(t, probe - t)
        t = probe
        outputs.append(m.real("y_x"))
    return np.array(outputs)


def test_si_for_one_frequency_is_two_halves_2_acos_v_over_omega_apart(master):
    # |cos(omega T / 2)| = V_tol: T = 2 acos(0.05) / omega = 1.5353 s, 0.968 of ZV's 1.5858 s.
    m = master().start({"shaper": ITEMS["SI"], "f_low": F_N, "f_high": F_N})
    expected = 2 * math.acos(V_TOL) / (2 * math.pi * F_N)
    assert m.integer("n_impulses") == 2
    assert m.real("duration") == pytest.approx(expected, rel=1e-7)
    assert m.real("V_band") == pytest.approx(V_TOL, rel=1e-6)
    np.testing.assert_allclose(staircase(m, [0.0, expected]), [0.5, 1.0], atol=1e-9)


@pytest.mark.parametrize("design", ["SinghoseEI", "TwoHumpEI"])
def test_si_over_an_ei_band_is_that_ei(master, design):
    amplitudes, periods = reference(design, 0.0, V_TOL)
    times = periods / F_N
    f_low, f_high = own_band(amplitudes, times)
    m = master().start({"shaper": ITEMS["SI"], "f_low": f_low, "f_high": f_high})
    assert m.integer("n_impulses") == len(amplitudes)
    # The band edges are found to 1e-5 of f_n here, so the duration agrees to about that.
    assert m.real("duration") == pytest.approx(times[-1], rel=1e-4)
    np.testing.assert_allclose(staircase(m, times), np.cumsum(amplitudes), atol=1e-4)
    assert m.real("V_band") <= V_TOL * (1 + 1e-8)


def test_si_keeps_the_whole_band_below_v_tol_and_is_shorter_than_a_wider_ei(master):
    # Rope lengths 1.6-4 m: 0.25-0.40 Hz. The two-hump EI for the centre covers it too
    # (0.64-1.36 of 0.325 Hz) but lasts 1.5 periods; SI is shorter.
    m = master().start({"shaper": ITEMS["SI"], "f_low": 0.25, "f_high": 0.40})
    assert m.real("V_band") <= V_TOL * (1 + 1e-8)
    two_hump = master("InputShaper", "wide").start({"shaper": ITEMS["TwoHumpEI"], "f_n": 0.325})
    assert m.real("duration") < two_hump.real("duration")
    # Over the default band 0.25-0.40 Hz as well: its humps touch V_tol (to rounding).
    assert two_hump.real("V_band") <= V_TOL * (1 + 1e-12)


def test_two_zv_modes_convolve(master):
    # ZV at 0.3 Hz and ZV at 1.2 Hz: impulses 1/4 each at 0, 0.4167, 1.6667, 2.0833 s.
    m = master().start({"shaper": ITEMS["ZV"], "f_n": 0.3, "shaper2": ITEMS["ZV"], "f_n2": 1.2})
    times = [0.0, 0.5 / 1.2, 0.5 / 0.3, 0.5 / 0.3 + 0.5 / 1.2]
    assert m.integer("n_impulses") == 4
    assert m.real("duration") == pytest.approx(times[-1], rel=1e-12)
    np.testing.assert_allclose(staircase(m, times), [0.25, 0.5, 0.75, 1.0], atol=1e-14)


def test_two_si_modes_are_one_design_no_longer_than_the_convolution(master):
    bands = {"f_low": 0.28, "f_high": 0.35, "f_low2": 0.9, "f_high2": 1.1}
    joint = master("InputShaper", "joint").start({"shaper": ITEMS["SI"], "shaper2": ITEMS["SI"], **bands})
    first = master("InputShaper", "first").start({"shaper": ITEMS["SI"], "f_low": 0.28, "f_high": 0.35})
    second = master("InputShaper", "second").start({"shaper": ITEMS["SI"], "f_low": 0.9, "f_high": 1.1})
    assert joint.real("V_band") <= V_TOL * (1 + 1e-8)
    assert joint.real("duration") <= first.real("duration") + second.real("duration")


def test_the_integer_alias_sets_the_second_design(master):
    m = master().start({"shaper": ITEMS["ZV"], "shaper2_item": ITEMS["ZV"], "f_n2": 1.2})
    assert m.integer("n_impulses") == 4


def test_a_band_too_wide_is_refused_at_exit_with_the_reason(master):
    m = master()
    with pytest.raises(FMICallException) as e:
        m.start({"shaper": ITEMS["SI"], "f_low": 0.05, "f_high": 2.0, "duration_max": 20.0})
    assert "fmi2ExitInitializationMode" in str(e.value)
    text = " ".join(t for _, _, t, _ in m.errors())
    for part in ["duration_max = 20 s", "f_high/f_low = 40.000", "narrow the band", "the best of that duration leaves"]:
        assert part in text, text


def test_band_edges_are_set_in_any_order_and_an_upside_down_band_is_refused_at_exit(master):
    # f_low = 0.9 while f_high is still its default 0.40 is fine until the model is built.
    m = master().start({"shaper": ITEMS["SI"], "f_low": 0.9, "f_high": 1.1})
    assert m.real("V_band") <= V_TOL * (1 + 1e-8)
    m = master("InputShaper", "upside_down")
    with pytest.raises(FMICallException) as e:
        m.start({"f_high": 0.2})  # below the default f_low = 0.25
    assert "fmi2ExitInitializationMode" in str(e.value)
    text = " ".join(t for _, _, t, _ in m.errors())
    assert "f_high = 0.2" in text and "[f_low, inf) = [0.25, inf)" in text, text


@pytest.mark.parametrize(
    "parameters, named",
    [
        ({"shaper": ITEMS["SI"]}, "not shaper = SI over [f_low, f_high] = [0.25, 0.4] Hz"),
        ({"shaper2": ITEMS["ZV"]}, "not shaper = ZV at f_n = 0.3153 Hz, shaper2 = ZV at f_n2 = 1 Hz"),
    ],
)
def test_tracking_refuses_band_and_two_mode_designs_naming_them(master, parameters, named):
    m = master()
    with pytest.raises(FMICallException):
        m.start({"track_frequency": True, **parameters})
    text = " ".join(t for _, _, t, _ in m.errors())
    assert "track_frequency follows the frequency of one closed-form design" in text and named in text, text


def test_si_refuses_heavy_damping_when_set(master):
    # Beyond zeta = 0.8 the cone program could meet V with a vanishing last impulse.
    m = master()
    with pytest.raises(FMICallException):
        m.start({"shaper": ITEMS["SI"], "zeta": 0.9})
    assert any("zeta = 0.9 is not allowed: the allowed range is [0, 0.8] for SI" in t for _, _, t, _ in m.errors())
