"""The shaped output is exactly sum A_i u(t - t_i), whatever the communication steps.

Expected values come from the closed-form impulses (shaper_closed_form.py) convolved with
the input the FMU actually received: held constant between communication points, or the
exact piecewise-linear signal when the master also gives input derivatives.
"""

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import fmu_path
from shaper_closed_form import ITEMS, held, impulses, shaped_held

F_N = 0.3153  # the paper's crane: half period 1.5858 s, not a multiple of any step below


def trapezoid(t):
    """The paper's velocity reference: 0.105 m/s^2 up to 0.525 m/s, cruise, down (Fig. 5)."""
    a, v, t_a, t_c = 0.105, 0.525, 5.0, 10.238
    return np.interp(t, [0.0, t_a, t_a + t_c, 2 * t_a + t_c], [0.0, v, v, 0.0])


def step(t):
    return np.where(np.asarray(t) >= 1.0, 1.0, 0.0)


def steps(kind, stop=20.0, seed=1):
    if kind == "fixed":
        h = [0.01] * int(round(stop / 0.01))
    elif kind == "non-divisor":
        h = [0.37] * int(stop / 0.37)
    else:
        rng = np.random.default_rng(seed)
        h = list(rng.uniform(0.001, 0.4, size=200))
    return np.concatenate([[0.0], np.cumsum(h)])


def run_master(m, points, u):
    """Set the input at each point, read the output there, then step to the next point."""
    outputs = []
    for k, t in enumerate(points):
        m.set("u_x", u(t))
        m.set("u_y", -2.0 * u(t))
        outputs.append(m.real("y_x", "y_y"))
        if k + 1 < len(points):
            m.slave.doStep(t, points[k + 1] - t)
    return np.array(outputs)


@pytest.mark.parametrize("design", ["ZV", "ZVD", "ZVDDD", "EI"])
@pytest.mark.parametrize("kind", ["fixed", "non-divisor", "random"])
@pytest.mark.parametrize("signal", [step, trapezoid], ids=["step", "trapezoid"])
def test_output_is_the_exact_convolution_of_the_held_input(master, design, kind, signal):
    points = steps(kind)
    m = master().start({"shaper": ITEMS[design], "f_n": F_N})
    out = run_master(m, points, signal)
    a, t = impulses(design, F_N)
    samples = signal(points)
    expected = np.array([shaped_held(points, samples, tk, a, t) for tk in points])
    np.testing.assert_allclose(out[:, 0], expected, rtol=0, atol=1e-13)
    np.testing.assert_allclose(out[:, 1], -2.0 * expected, rtol=0, atol=1e-13)


def test_input_derivatives_give_the_exact_convolution_of_a_piecewise_linear_input(master):
    # Random steps that include the trapezoid's corners: with the slope given at every
    # point the FMU knows the input exactly, so y(t) = sum A_i v(t - t_i) with v exact.
    corners = [0.0, 5.0, 15.238, 20.238]
    rng = np.random.default_rng(7)
    points = np.unique(np.concatenate([corners, rng.uniform(0.0, 30.0, 150)]))
    m = master().start({"shaper": ITEMS["ZVD"], "f_n": F_N})
    vr = m.vr["u_x"]
    outputs = []
    for k, t in enumerate(points):
        m.set("u_x", trapezoid(t))
        if k + 1 < len(points):
            t_next = points[k + 1]
            d = (trapezoid(t_next) - trapezoid(t)) / (t_next - t)
            m.slave.setRealInputDerivatives([vr], [1], [d])
        outputs.append(m.real("y_x"))
        if k + 1 < len(points):
            m.slave.doStep(t, points[k + 1] - t)
    a, times = impulses("ZVD", F_N)
    expected = [sum(ai * trapezoid(t - ti) for ai, ti in zip(a, times)) for t in points]
    np.testing.assert_allclose(outputs, expected, rtol=0, atol=1e-12)


def test_simulate_fmu_with_a_step_and_a_trapezoid_input():
    # fmpy's own master: inputs are applied at each communication point and held over the
    # step; outputs are recorded after each doStep (so the undelayed impulse still sees
    # the value set at the start of that step).
    grid = np.linspace(0.0, 40.0, 4001)
    signal = np.array(list(zip(grid, step(grid - 0.005), trapezoid(grid))), dtype=[("time", float), ("u_x", float), ("u_y", float)])
    result = simulate_fmu(
        str(fmu_path("InputShaper")),
        fmi_type="CoSimulation",
        start_values={"shaper": ITEMS["EI"]},
        input=signal,
        output_interval=0.03,
        stop_time=40.0,
        output=["y_x", "y_y"],
    )
    time = result["time"]
    a, t = impulses("EI", F_N)
    for name in ["u_x", "u_y"]:
        # The value fmpy set at each communication point (linear interpolation of the table).
        u_set = np.interp(time, grid, signal[name])
        expected = []
        for k, tk in enumerate(time):
            now = u_set[max(k - 1, 0)]  # recorded after the step: the input is still the one set before it
            delayed = sum(ai * held(time, u_set, tk - ti)[0] for ai, ti in zip(a[1:], t[1:]))
            expected.append(a[0] * now + delayed)
        np.testing.assert_allclose(result["y" + name[1:]], expected, rtol=0, atol=1e-12)
    # The shaped step ends at 1 with the EI's last impulse one period after the step.
    assert result["y_x"][-1] == pytest.approx(1.0, abs=1e-15)


def test_memory_of_the_filter_does_not_grow_with_the_run(master):
    # 15 000 steps of 1 ms: the serialized state holds the input history, which must stay
    # one shaper duration long (1 / f_n = 3.17 s: at most 3 175 pieces of 32 bytes per axis:
    # start, value, slope and the integral so far) however long the run.
    m = master().start({"shaper": ITEMS["ZVD"], "f_n": F_N})
    sizes = []
    t = 0.0
    for k in range(3):
        for _ in range(5000):
            m.set("u_x", np.sin(t))
            m.slave.doStep(t, 0.001)
            t += 0.001
        state = m.slave.getFMUstate()
        sizes.append(len(m.slave.serializeFMUstate(state)))
        m.slave.freeFMUstate(state)
    bound = 2 * (1.0 / F_N / 0.001 + 3) * 32 + 2048
    assert max(sizes) <= bound, sizes
    assert max(sizes) - min(sizes) <= 2 * 2 * 32, sizes
