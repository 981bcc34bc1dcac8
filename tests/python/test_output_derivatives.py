"""Output derivatives (fmi2GetRealOutputDerivatives, fmi3GetOutputDerivatives): MotionProfile
gives its references' derivatives in closed form up to order 2, InputShaper the derivative
of its shaped outputs from the input derivatives it received (order 1; fixed delays, and
tracking delays in the plain form), and OverheadCrane none; maxOutputDerivativeOrder says
so in both model descriptions.

Expected values: the profile's own outputs (a position's derivative is its velocity, ...),
the cosine blend's derivatives written out here, and sum A_i u'(t - t_i) for a ramp input.
"""

import math
import zipfile
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import FMU_DIR, fmu_path
from shaper_closed_form import ITEMS

F_N = 0.3153


@pytest.mark.parametrize(
    "name, order",
    [("MotionProfile", "2"), ("InputShaper", "1"), ("OverheadCrane", "0")],
)
def test_max_output_derivative_order_is_declared_for_both_versions(name, order):
    for path in [fmu_path(name), FMU_DIR / "fmi3" / f"{name}.fmu"]:
        with zipfile.ZipFile(path) as z:
            root = ET.fromstring(z.read("modelDescription.xml"))
        assert root.find("CoSimulation").get("maxOutputDerivativeOrder") == order, path


def derivatives(m, names, order):
    return m.slave.getRealOutputDerivatives([m.vr[n] for n in names], [order] * len(names))


def test_the_profiles_derivatives_are_its_own_next_references(master):
    # At times in each segment of the x and y moves: x_ref' = v_x_ref, x_ref'' = a_x_ref,
    # v_x_ref' = a_x_ref, v_x_ref'' = 0, a_x_ref' = 0 (constant between corners).
    m = master("MotionProfile").start()
    t = 0.0
    for stop in [2.0, 7.3, 12.0, 18.5, 21.0]:
        m.slave.doStep(t, stop - t)
        t = stop
        for axis in "xy":
            x, v, a = m.real(f"{axis}_ref", f"v_{axis}_ref", f"a_{axis}_ref")
            assert derivatives(m, [f"{axis}_ref"], 1) == [v]
            assert derivatives(m, [f"{axis}_ref"], 2) == [a]
            assert derivatives(m, [f"v_{axis}_ref", f"a_{axis}_ref"], 1) == [a, 0.0]
            assert derivatives(m, [f"v_{axis}_ref", f"a_{axis}_ref"], 2) == [0.0, 0.0]


def test_the_rope_speeds_derivatives_follow_its_cosine_blends(master):
    # A hoist of -0.6 m at 0.2 m/s from 6 s with 0.2 s blends: inside the first blend
    # (u from 0 to 1 over [5.9, 6.1]) l_dot_ref = -0.2 (1 - cos(pi u)) / 2, so
    # l_dot_ref'' = -0.2 (pi / 0.2)^2 cos(pi u) / 2 and l_dot_ref''' = 0.2 (pi / 0.2)^3 sin(pi u) / 2.
    m = master("MotionProfile").start({"hoist_start": 6.0, "hoist_change": -0.6, "hoist_speed": 0.2, "hoist_blend": 0.2})
    m.slave.doStep(0.0, 5.95)
    u = (5.95 - 5.9) / 0.2
    k = math.pi / 0.2
    l_ddot = m.real("l_ddot_ref")
    jerk, snap = -0.2 * k * k * math.cos(math.pi * u) / 2, 0.2 * k**3 * math.sin(math.pi * u) / 2
    assert derivatives(m, ["l_dot_ref"], 1) == [l_ddot]
    assert derivatives(m, ["l_dot_ref"], 2) == pytest.approx([jerk], rel=1e-12)
    assert derivatives(m, ["l_ddot_ref"], 1) == pytest.approx([jerk], rel=1e-12)
    assert derivatives(m, ["l_ddot_ref"], 2) == pytest.approx([snap], rel=1e-12)


def test_the_shapers_derivative_is_the_shaped_input_rate(master):
    # ZV (1/2 at 0 and at T = 1.5858 s) on a ramp u = 2 t given with its derivative 2 at
    # every step: y' = 1 until T (only the first impulse sees the ramp), 2 after.
    m = master().start({"shaper": ITEMS["ZV"], "f_n": F_N})
    half_period = 0.5 / F_N
    h, t, seen = 0.01, 0.0, []
    for _ in range(300):
        m.set("u_x", 2 * t)
        m.slave.setRealInputDerivatives([m.vr["u_x"]], [1], [2.0])
        seen.append((t, derivatives(m, ["y_x", "y_y"], 1)))
        m.slave.doStep(t, h)
        t += h
    for when, (dy_x, dy_y) in seen:
        assert dy_x == (1.0 if when < half_period - 1e-9 else 2.0), when
        assert dy_y == 0.0


def test_the_tracking_shapers_derivative_is_the_slope_of_its_output(master):
    # ZVD tracking f_n_in as it rises from 0.3153 Hz to 0.35 Hz over 2 .. 6 s (a rope
    # hauled in), on u = sin(t) given with its derivative cos(t): in the plain form
    # y' = sum_k A_k u'(t - tau_k) (1 - tau_k'), against the slope of the output over a
    # step of 1e-6 s taken from a state saved at each communication point (O(dt) = 1e-6).
    # The shortfall's rate, 0 in the plain form, is checked in the Jacobian form: it is
    # the slope of the shortfall output.
    for jacobian in (False, True):
        m = master("InputShaper", f"tracking-{jacobian}").start(
            {"shaper": ITEMS["ZVD"], "f_n": F_N, "track_frequency": True, "f_n_min": 0.1, "jacobian_form": jacobian}
        )
        frequency = lambda t: F_N + (0.35 - F_N) * min(max((t - 2.0) / 4.0, 0.0), 1.0)  # noqa: E731
        h, t, checked = 0.05, 0.0, 0
        watched = "shortfall_x" if jacobian else "y_x"
        for _ in range(200):
            m.set("u_x", math.sin(t))
            m.slave.setRealInputDerivatives([m.vr["u_x"]], [1], [math.cos(t)])
            rate = derivatives(m, [watched], 1)[0]
            state = m.slave.getFMUstate()
            before, dt = m.real(watched), 1e-6
            m.set("f_n_in", frequency(t + dt))
            m.slave.doStep(t, dt)
            m.set("u_x", math.sin(t + dt))
            slope = (m.real(watched) - before) / dt
            assert abs(slope - rate) < 1e-5, (t, slope, rate)
            checked += abs(rate) > 1e-3
            m.slave.setFMUstate(state)
            m.slave.freeFMUstate(state)
            m.set("f_n_in", frequency(t + h))
            m.slave.doStep(t, h)
            t += h
        assert checked > 50, checked


def test_orders_beyond_the_declared_and_tracking_delays_are_refused_with_the_reason(master):
    m = master().start()
    m.slave.doStep(0.0, 0.01)
    with pytest.raises(FMICallException):
        derivatives(m, ["y_x"], 2)
    assert any("order = 2 for y_x is not provided: the allowed orders are 1 to 1" in t for _, _, t, _ in m.errors())
    tracking = master("InputShaper", "tracking").start({"track_frequency": True, "jacobian_form": True})
    tracking.slave.doStep(0.0, 0.01)
    with pytest.raises(FMICallException):
        derivatives(tracking, ["y_x"], 1)
    assert any("with jacobian_form the weights 1 - tau_k' change at the rate of f_n_in" in t for _, _, t, _ in tracking.errors())
    crane = master("OverheadCrane").start()
    crane.slave.doStep(0.0, 0.01)
    with pytest.raises(FMICallException):
        derivatives(crane, ["x"], 1)
    assert any('not provided (maxOutputDerivativeOrder="0")' in t for _, _, t, _ in crane.errors())


def test_fmi3_gives_the_same_derivatives(tmp_path):
    from fmpy import extract, read_model_description
    from fmpy.fmi3 import FMU3Slave

    path = FMU_DIR / "fmi3" / "MotionProfile.fmu"
    md = read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU3Slave(guid=md.instantiationToken, unzipDirectory=extract(str(path), str(tmp_path)),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="fmi3")
    slave.instantiate()
    try:
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        slave.doStep(0.0, 3.0)
        v, a = slave.getFloat64([vr["v_x_ref"], vr["a_x_ref"]])
        assert slave.getOutputDerivatives([vr["x_ref"], vr["x_ref"]], [1, 2]) == [v, a]
    finally:
        slave.terminate()
        slave.freeInstance()


def test_forwarded_derivatives_make_the_pd_crane_independent_of_the_step(master):
    # The paper's ZV case on the PD drive: held over each step, the shaped position
    # reference gives a residual that depends on the communication step (1.33e-2 deg at
    # 10 ms, 2.26e-2 at 20 ms, 1.90e-2 at the step that divides the tap spacing: 30 % and
    # 19 % off). With the
    # master forwarding each output's derivative (profile -> shaper -> crane), the crane
    # extrapolates the reference over the step and every step gives the continuous answer,
    # 1.90e-2 deg, within 1 %.
    import paper

    case = paper.Case("ZV", "PD", 2.5, 7000.0)
    reference = paper.simulate(case, h=paper.H, forward=True).metrics(0)["residual"]
    for h in (0.01, 0.02):
        held = paper.simulate(case, h=h).metrics(0)["residual"]
        forwarded = paper.simulate(case, h=h, forward=True).metrics(0)["residual"]
        assert forwarded == pytest.approx(reference, rel=0.01), h
        assert abs(held / reference - 1) > 0.15, h


def test_forwarded_derivatives_make_the_two_mode_crane_follow_the_continuous_input():
    # The two-mode plant (a 700 kg hook, the payload on 1 m of rigging: modes at 0.269 and
    # 1.94 Hz) on the PD drive, ZV on both modes (convolved), the paper's move. The
    # continuous-input solution is taken at 1 ms with the derivatives forwarded. At 10 and
    # 20 ms, held inputs put the hoist rope's angle 6e-5 and 1.1e-4 rad off it (of a
    # 1.1e-2 rad swing); forwarding the derivatives brings it within 2e-6 rad, at least 30
    # times closer. (The sampled residual itself is no measure here: sampling the 1.94 Hz
    # mode at 20 ms moves its peak by several per cent.)
    import paper
    import two_mode

    rig = "hook 10 %, rigging 1 m"
    f1, f2 = two_mode.design_modes(rig)
    m_hook, l_rigging = two_mode.RIGS[rig]
    extra = {
        "OverheadCrane": {"m_hook": m_hook, "l_rigging": l_rigging},
        "InputShaper": {"shaper2": paper.SHAPER_ITEMS["ZV"], "f_n2": f2},
    }
    case = paper.Case("ZV", "PD", 2.5, 7000.0)
    continuous = paper.simulate(case, f_n=f1, extra=extra, h=0.001, forward=True)

    def distance(run):
        # At the communication points both runs have (every 10 or 20 ms).
        common = np.intersect1d(np.round(run.time, 9), np.round(continuous.time, 9))
        a = np.interp(common, run.time, run.theta[:, 0])
        b = np.interp(common, continuous.time, continuous.theta[:, 0])
        return np.abs(a - b).max()

    for h in (0.01, 0.02):
        held = distance(paper.simulate(case, f_n=f1, extra=extra, h=h))
        forwarded = distance(paper.simulate(case, f_n=f1, extra=extra, h=h, forward=True))
        assert forwarded < 2e-6 and held > 30 * forwarded, (h, held, forwarded)
