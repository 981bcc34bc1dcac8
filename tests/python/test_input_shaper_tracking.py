"""The frequency-tracking shaper: delays from the integrated phase of f_n_in.

The reference here is independent of the FMU's code: the shaper's frequency is the
piecewise-linear curve through (t_0, f_init), (t_1, F_0), (t_2, F_1), ... (over each step
it moves to the value F_k set for that step), its phase is integrated on a fine grid, and
each impulse's input time s_k is where the phase was p_k = f_n t_k cycles less than now;
y = sum A_k w_k u(s_k) with w_k = 1 (plain) or f(t)/f(s_k) (Jacobian form).
"""

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from shaper_closed_form import ITEMS, held, impulses

F_N = 0.3153  # designed for the paper's 2.5 m rope
H = 0.01


def rope_frequency(t):
    """The rope shortened from 2.5 m to 1.9 m at 0.2 m/s between t = 5 s and 8 s."""
    length = 2.5 - 0.2 * np.clip(np.asarray(t) - 5.0, 0.0, 3.0)
    return np.sqrt(9.81 / length) / (2.0 * math.pi)


def command(t):
    """A velocity-like command: a step to 1 at 1 s, a ramp down to 0.3 from 6 s to 7 s."""
    t = np.asarray(t)
    return np.where(t >= 1.0, 1.0, 0.0) - 0.7 * np.clip(t - 6.0, 0.0, 1.0)


def run(m, points, frequency):
    """Set u_x, f_n_in at each point, read y_x there, then step to the next point."""
    out = []
    for k, t in enumerate(points):
        m.set("u_x", command(t))
        m.set("f_n_in", frequency(t))
        out.append(m.real("y_x"))
        if k + 1 < len(points):
            m.slave.doStep(t, points[k + 1] - t)
    return np.array(out)


def reference(points, frequency, design, jacobian):
    """The independent evaluation described in the module docstring."""
    amplitudes, times = impulses(design, F_N)
    phases = times * F_N
    f_set = frequency(points)
    # The shaper's frequency: f_init (= f_set[0], set before initialization ends) at t_0,
    # then F_k reached at t_{k+1}; before t_0 constant.
    nodes_f = np.concatenate([[f_set[0]], f_set[:-1]])
    grid = np.unique(np.concatenate([points, np.linspace(points[0], points[-1], 200_001)]))
    f_grid = np.interp(grid, points, nodes_f)
    phase = np.concatenate([[0.0], np.cumsum(0.5 * np.diff(grid) * (f_grid[1:] + f_grid[:-1]))])
    u_set = command(points)
    out = []
    for k, t in enumerate(points):
        now = np.interp(t, grid, phase)
        total = amplitudes[0] * u_set[k]
        for a, p in zip(amplitudes[1:], phases[1:]):
            target = now - p
            if target >= 0.0:
                s = np.interp(target, phase, grid)
                f_then = np.interp(s, points, nodes_f)
            else:
                s = points[0] + target / nodes_f[0]
                f_then = nodes_f[0]
            weight = np.interp(t, points, nodes_f) / f_then if jacobian else 1.0
            total += a * weight * held(points, u_set, s)[0]
        out.append(total)
    return np.array(out)


@pytest.mark.parametrize("jacobian", [False, True], ids=["plain", "Jacobian"])
def test_a_constant_f_n_in_equal_to_f_n_gives_the_fixed_shaper(master, jacobian):
    points = np.arange(0, 1201) * H
    fixed = run(master(instance_name="fixed").start({"shaper": ITEMS["ZVD"]}), points, lambda t: F_N)
    tracked = master(instance_name="tracked").start(
        {"shaper": ITEMS["ZVD"], "track_frequency": True, "jacobian_form": jacobian}
    )
    assert np.max(np.abs(run(tracked, points, lambda t: F_N) - fixed)) < 1e-12


@pytest.mark.parametrize("design", ["ZV", "ZVD", "EI"])
@pytest.mark.parametrize("jacobian", [False, True], ids=["plain", "Jacobian"])
@pytest.mark.parametrize("grid", ["fixed", "random"])
def test_delays_follow_the_integrated_phase_of_f_n_in(master, design, jacobian, grid):
    if grid == "fixed":
        points = np.arange(0, 1401) * H
    else:
        rng = np.random.default_rng(7)
        points = np.concatenate([[0.0], np.cumsum(rng.uniform(0.002, 0.2, size=160))])
    m = master().start(
        {
            "shaper": ITEMS[design],
            "track_frequency": True,
            "jacobian_form": jacobian,
            "f_n_in": rope_frequency(0.0),
        }
    )
    actual = run(m, points, rope_frequency)
    expected = reference(points, rope_frequency, design, jacobian)
    assert np.max(np.abs(actual - expected)) < 1e-6
    # The tracking matters: the shorter rope's shorter delays change the output by far
    # more than the tolerance while the delayed impulses see the ramp.
    fixed = reference(points, lambda t: np.full_like(np.asarray(t, float), F_N), design, False)
    assert np.max(np.abs(actual - fixed)) > 1e-3


def test_f_n_in_below_f_n_min_is_refused_with_a_message(master):
    m = master().start({"shaper": ITEMS["ZV"], "track_frequency": True, "f_n_min": 0.1})
    m.set("f_n_in", 0.2)
    m.slave.doStep(0.0, H)
    m.set("f_n_in", 0.05)
    with pytest.raises(FMICallException):
        m.slave.doStep(H, H)
    text = " ".join(t for _, _, t, _ in m.errors())
    assert "f_n_in = 0.05" in text and "f_n_min" in text and "[0.1, inf)" in text


def test_f_n_in_of_zero_keeps_the_current_frequency(master):
    # fmpy's SSP master starts every connected input at 0 before the first exchange: a
    # step with f_n_in = 0 keeps the frequency the shaper has, bit for bit the same as
    # giving it that frequency again (here 0.25 Hz, then 0 for three steps, then 0.3 Hz).
    outputs = []
    for zero in (0.0, 0.25):
        m = master(instance_name=f"with {zero}").start({"shaper": ITEMS["ZVD"], "track_frequency": True, "f_n_in": 0.25})
        ys = []
        for k, f in enumerate([0.25, zero, zero, zero, 0.3] + [0.3] * 400):
            m.set("u_x", math.sin(0.7 * k * H))
            m.set("f_n_in", f)
            m.slave.doStep(k * H, H)
            ys.append(m.real("y_x"))
        outputs.append(ys)
    assert outputs[0] == outputs[1]
    # A negative frequency is still refused.
    m = master().start({"shaper": ITEMS["ZVD"], "track_frequency": True})
    m.set("f_n_in", -0.1)
    with pytest.raises(FMICallException):
        m.slave.doStep(0.0, H)


def test_f_n_in_below_f_n_min_at_initialization_is_refused(master):
    m = master().instantiate()
    m.slave.setupExperiment(startTime=0.0)
    m.slave.enterInitializationMode()
    m.set("track_frequency", True)
    m.set("f_n_in", 0.01)
    with pytest.raises(FMICallException):
        m.slave.exitInitializationMode()
    assert any("f_n_in = 0.01" in t for _, _, t, _ in m.errors())


@pytest.mark.parametrize("value", [0.0, -0.1, math.nan, math.inf])
def test_bad_f_n_min_is_refused(master, value):
    m = master().instantiate()
    with pytest.raises(FMICallException):
        m.set("f_n_min", value)
    assert any("f_n_min" in t for _, _, t, _ in m.errors())


def test_fmu_state_while_tracking_continues_exactly(master):
    parameters = {"shaper": ITEMS["ZVD"], "track_frequency": True, "jacobian_form": True}
    a = master(instance_name="a").start(parameters)
    first = np.arange(0, 600) * H
    run(a, first, rope_frequency)
    a.slave.doStep(first[-1], H)
    state = a.slave.getFMUstate()
    data = a.slave.serializeFMUstate(state)
    rest = first[-1] + H + np.arange(0, 500) * H
    expected = run(a, rest, rope_frequency)
    a.slave.setFMUstate(state)
    a.slave.freeFMUstate(state)
    assert np.array_equal(run(a, rest, rope_frequency), expected)
    b = master(instance_name="b").start(parameters)
    restored = b.slave.deSerializeFMUstate(data)
    b.slave.setFMUstate(restored)
    b.slave.freeFMUstate(restored)
    assert np.array_equal(run(b, rest, rope_frequency), expected)
