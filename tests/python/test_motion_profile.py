"""MotionProfile.fmu: the trapezoidal reference is exact at any communication point.

The expected values come from an independent closed form: per axis the acceleration is
a_max times a sum of four unit steps at the corners 0, t_a, t_a + t_c and T = 2 t_a + t_c
(weights +1, -1, -1, +1), so the velocity is a sum of ramps and the position a sum of
half squares. Paper limits (Table 1): v_max = 0.525 m/s, a_max = 0.105 m/s^2, so a ramp
lasts t_a = v/a = 5 s and covers v^2/(2a) = 1.3125 m.
"""

import math

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import fmu_path

V_MAX, A_MAX = 0.525, 0.105
OUTPUTS = ["x_ref", "y_ref", "v_x_ref", "v_y_ref", "a_x_ref", "a_y_ref"]
# The paper's 8 m move: cruise (8 - v^2/a)/v = 5.375/0.525 s, in total 20.238 s.
T_PAPER = 5.0 + 5.375 / 0.525 + 5.0


def axis(t, distance, v_max=V_MAX, a_max=A_MAX, t_start=0.0):
    """(position, velocity, acceleration) of one axis at times t, from the corner steps."""
    length, sign = abs(distance), math.copysign(1.0, distance)
    if length >= v_max**2 / a_max:
        t_a, t_c = v_max / a_max, (length - v_max**2 / a_max) / v_max
    else:
        t_a, t_c = math.sqrt(length / a_max), 0.0  # triangular: peak sqrt(a_max length)
    tau = np.asarray(t, dtype=float) - t_start
    pos = vel = acc = 0.0
    for corner, weight in zip([0.0, t_a, t_a + t_c, 2 * t_a + t_c], [1, -1, -1, 1]):
        since = np.maximum(tau - corner, 0.0)
        acc = acc + weight * (tau >= corner)  # right-continuous at the corner
        vel = vel + weight * since
        pos = pos + weight * since**2 / 2
    return sign * a_max * pos, sign * a_max * vel, sign * a_max * acc


def closed_form(t, X=8.0, Y=4.0, v_max=V_MAX, a_max=A_MAX, t_start=0.0):
    """The six outputs at times t, in the order of OUTPUTS."""
    x, v_x, a_x = axis(t, X, v_max, a_max, t_start)
    y, v_y, a_y = axis(t, Y, v_max, a_max, t_start)
    return np.array([x, y, v_x, v_y, a_x, a_y]).T


def run(m, steps):
    """Read the outputs and `done` at the start and after each step of the given sizes.

    Returns the FMU's times (t + h, as the FMU computes them), outputs and done flags."""
    t, times, outputs, done = 0.0, [], [], []
    for h in [None, *steps]:
        if h is not None:
            m.slave.doStep(t, h)
            t += h
        times.append(t)
        outputs.append(m.real(*OUTPUTS))
        done.append(m.slave.getBoolean([m.vr["done"]])[0])
    return np.array(times), np.array(outputs), np.array(done, dtype=bool)


def random_steps(seed, stop=30.0):
    rng = np.random.default_rng(seed)
    h = rng.uniform(1e-4, 0.5, size=int(4 * stop))
    return h[np.cumsum(h) <= stop]


def test_fmpy_validation_finds_no_problem():
    assert validate_fmu(str(fmu_path("MotionProfile"))) == []


def test_interface_is_the_documented_contract():
    md = read_model_description(str(fmu_path("MotionProfile")))
    variables = {v.name: v for v in md.modelVariables}
    starts = {"X": ("8", "m"), "Y": ("4", "m"), "v_max": ("0.525", "m/s"), "a_max": ("0.105", "m/s2"), "t_start": ("0", "s"),
              "hoist_start": ("5", "s"), "hoist_change": ("0", "m"), "hoist_speed": ("0.2", "m/s"), "hoist_blend": ("0.2", "s")}  # fmt: skip
    for name, (start, unit) in starts.items():
        v = variables[name]
        assert (v.causality, v.start, v.unit) == ("parameter", start, unit), name
    for name in OUTPUTS + ["done"]:
        assert variables[name].causality == "output", name
    assert variables["done"].type == "Boolean"
    assert variables["duration"].causality == "calculatedParameter"
    inputs = {v.name: v for v in md.modelVariables if v.causality == "input"}
    assert sorted(inputs) == ["extension_x", "extension_y"]
    assert all(v.unit == "m" and float(v.start) == 0.0 for v in inputs.values())
    assert variables["extend_cruise"].type == "Boolean" and variables["extend_cruise"].start == "false"
    rope = ["l_dot_ref", "l_ddot_ref"]
    assert [variables[n].unit for n in rope] == ["m/s", "m/s2"]
    assert {u.variable.name: u.dependencies for u in md.outputs} == {n: [] for n in OUTPUTS + ["done"] + rope}
    e = md.defaultExperiment
    assert (float(e.startTime), float(e.stopTime), float(e.stepSize)) == (0.0, 30.0, 0.01)
    assert md.coSimulation.canHandleVariableCommunicationStepSize


CASES = {
    "paper": {},
    "triangular": {"X": 1.0, "Y": -0.5},  # 1 m < v^2/a = 2.625 m: no cruise
    "backwards": {"X": -8.0, "Y": -4.0},
    "late-start, y still": {"t_start": 3.7, "Y": 0.0},
    "other limits": {"X": 12.0, "Y": 0.3, "v_max": 1.2, "a_max": 0.4},
}


@pytest.mark.parametrize("parameters", CASES.values(), ids=CASES.keys())
@pytest.mark.parametrize("seed", [1, 2])
def test_outputs_are_the_closed_form_at_random_communication_points(master, parameters, seed):
    # Random steps of 0.1 ms .. 0.5 s: the outputs at each point equal the closed form
    # there to rounding (1e-12), and done is true exactly when both axes have ended.
    m = master("MotionProfile").start(parameters)
    times, outputs, done = run(m, random_steps(seed))
    np.testing.assert_allclose(outputs, closed_form(times, **parameters), rtol=0, atol=1e-12)
    end = m.real("duration") + parameters.get("t_start", 0.0)
    assert np.array_equal(done, times >= end)
    assert done[-1] and not done[0]


def test_done_goes_true_at_20_238_s_when_the_longer_axis_ends(master):
    # Defaults: x (8 m) ends at 20.238 s, y (4 m) already at 2 t_a + 1.375/0.525 = 12.619 s.
    m = master("MotionProfile").start()
    times, outputs, done = run(m, [0.01] * 3000)
    first = times[done][0]
    assert first == pytest.approx(20.24, abs=1e-9)  # the first 10 ms point after 20.238 s
    assert m.real("duration") == pytest.approx(20.238095238, abs=1e-9)
    y_rest = times[(outputs[:, 1] == 4.0) & (outputs[:, 3] == 0.0)][0]
    assert y_rest == pytest.approx(12.62, abs=1e-9) and not done[times < 20.23].any()
    assert (outputs[done][:, :2] == [8.0, 4.0]).all(), "at the targets exactly once done"


def test_done_at_the_end_instant_and_not_a_nanosecond_before(master):
    m = master("MotionProfile").start()
    m.slave.doStep(0.0, T_PAPER - 1e-9)
    assert not m.slave.getBoolean([m.vr["done"]])[0]
    assert m.real("v_x_ref") == pytest.approx(A_MAX * 1e-9, rel=1e-5)  # braking: a (T - t)
    m.slave.doStep(T_PAPER - 1e-9, 2e-9)
    at_end = master("MotionProfile").start()
    at_end.slave.doStep(0.0, T_PAPER)  # the FMU's time is T itself
    for fmu in [m, at_end]:
        assert fmu.slave.getBoolean([fmu.vr["done"]])[0]
        assert fmu.real("x_ref", "v_x_ref", "a_x_ref") == [8.0, 0.0, 0.0]


def test_the_paper_corners_and_right_continuous_acceleration(master):
    # Stepping to the corners of the 8 m move: a_x is the value of the segment that starts
    # there (0.105 from 0, 0 from 5 s, -0.105 from 15.238 s, 0 from 20.238 s), v_x reaches
    # 0.525 at 5 s with x = v^2 / (2 a) = 1.3125 m.
    m = master("MotionProfile").start()
    assert m.real("a_x_ref", "v_x_ref", "x_ref") == [A_MAX, 0.0, 0.0]
    m.slave.doStep(0.0, 5.0)
    assert m.real("a_x_ref", "v_x_ref") == [0.0, V_MAX]
    assert m.real("x_ref") == pytest.approx(1.3125, abs=1e-15)
    braking = 5.0 + 5.375 / 0.525
    m.slave.doStep(5.0, braking - 5.0)
    assert m.real("a_x_ref") == -A_MAX
    assert m.real("x_ref") == pytest.approx(8.0 - 1.3125, abs=1e-12)


def test_a_short_move_is_triangular_with_peak_velocity_sqrt_a_x(master):
    # X = 1 m < v^2/a: peak sqrt(0.105 * 1) = 0.3240 m/s at sqrt(1 / 0.105) = 3.086 s, at
    # x = 0.5 m; there braking starts at once. Done at 2 * 3.086 = 6.172 s at 1 m exactly.
    m = master("MotionProfile").start({"X": 1.0, "Y": 0.0})
    t_peak = math.sqrt(1.0 / A_MAX)
    m.slave.doStep(0.0, t_peak)
    assert m.real("v_x_ref") == pytest.approx(math.sqrt(A_MAX * 1.0), rel=1e-15)
    assert m.real("x_ref") == pytest.approx(0.5, rel=1e-15)
    assert m.real("a_x_ref") == -A_MAX
    assert m.real("duration") == pytest.approx(2 * t_peak, rel=1e-15)
    m.slave.doStep(t_peak, 10.0 - t_peak)
    assert m.real("x_ref", "v_x_ref", "y_ref") == [1.0, 0.0, 0.0]


def test_a_negative_target_is_the_exact_mirror(master):
    steps = random_steps(5)
    _, forward, _ = run(master("MotionProfile").start(), steps)
    _, backward, _ = run(master("MotionProfile").start({"X": -8.0, "Y": -4.0}), steps)
    assert np.array_equal(backward, -forward)
    assert backward[-1, :2].tolist() == [-8.0, -4.0]


@pytest.mark.parametrize(
    "name, value, shown, allowed",
    [
        ("v_max", 0.0, "0", "(0, inf)"),
        ("v_max", -1.0, "-1", "(0, inf)"),
        ("v_max", math.nan, "NaN", "(0, inf)"),
        ("a_max", math.inf, "inf", "(0, inf)"),
        ("X", math.nan, "NaN", "any finite number"),
        ("Y", -math.inf, "-inf", "any finite number"),
        ("t_start", math.nan, "NaN", "any finite number"),
    ],
)
def test_bad_parameter_is_refused_with_name_value_and_range(master, name, value, shown, allowed):
    m = master("MotionProfile").instantiate()
    with pytest.raises(FMICallException) as e:
        m.set(name, value)
    assert e.value.status == 3  # fmi2Error
    expected = f"fmi2SetReal: {name} = {shown} is not allowed: the allowed range is {allowed}"
    assert [t for _, _, t, _ in m.errors()] == [expected]


def test_state_save_and_restore_reproduce_the_continuation(master):
    # Roll back with get/setFMUstate, and continue in another instance from the serialized
    # state (which brings the parameters along): the same outputs bit for bit.
    parameters = {"X": 3.0, "Y": -6.0, "t_start": 1.0}
    steps = random_steps(3, stop=20.0)  # the move ends at 1 + 16.43 s
    a = master("MotionProfile", instance_name="a").start(parameters)
    t = run(a, steps[:20])[0][-1]
    state = a.slave.getFMUstate()
    data = a.slave.serializeFMUstate(state)

    def go_on(m):
        out, time = [], t
        for h in steps[20:]:
            m.slave.doStep(time, h)
            time += h
            out.append(m.real(*OUTPUTS) + [m.slave.getBoolean([m.vr["done"]])[0]])
        return out

    first = go_on(a)
    a.slave.setFMUstate(state)
    a.slave.freeFMUstate(state)
    assert go_on(a) == first
    b = master("MotionProfile", instance_name="b").start()
    restored = b.slave.deSerializeFMUstate(data)
    b.slave.setFMUstate(restored)
    b.slave.freeFMUstate(restored)
    assert b.real("X", "Y", "t_start") == [3.0, -6.0, 1.0]
    assert go_on(b) == first
    assert first[-1][-1], "the move ended within the run"


def test_the_hoist_gives_the_rope_speed_exactly_and_its_blend_is_checked_at_exit(master):
    # hoist_change = -0.6 m at 0.2 m/s from 5 s, 0.2 s blends: -0.1 m/s at the blend's
    # centre (5 s), -0.2 m/s between the blends, 0 from 8.1 s; the rope speed summed over
    # 1 ms steps (the midpoint rule) gives the change, -0.6 m, to 1e-7 (rounding of 1e4
    # terms and the midpoint rule's error on the blends). Blends longer than the hoist
    # are refused at fmi2ExitInitializationMode, naming hoist_blend and the limit.
    m = master("MotionProfile").start({"hoist_change": -0.6})
    h, total, seen = 0.001, 0.0, {}
    for k in range(12000):
        t = k * h
        m.slave.doStep(t, h)
        speed = m.real("l_dot_ref")
        seen[round(t + h, 6)] = speed
        total += speed * h
    assert seen[5.0] == pytest.approx(-0.1, abs=1e-12)
    assert seen[6.5] == -0.2 and seen[8.2] == 0.0
    assert total == pytest.approx(-0.6, abs=1e-4)
    bad = master("MotionProfile", "bad").instantiate()
    bad.slave.setupExperiment(startTime=0.0)
    bad.slave.enterInitializationMode()
    bad.set("hoist_change", 0.01)
    with pytest.raises(FMICallException):
        bad.slave.exitInitializationMode()
    assert any("hoist_blend = 0.2 is not allowed" in t and "|hoist_change| / hoist_speed" in t for _, _, t, _ in bad.errors())


def test_extension_lengthens_the_cruise_only_with_extend_cruise(master):
    # extension_x = 0.1 m held from the start: with extend_cruise the x axis cruises
    # 0.1 / 0.525 s longer and ends at 8.1 m (duration 20.429 s); without, the input is
    # ignored and the move ends at 8 m.
    for extend, target in [(True, 8.1), (False, 8.0)]:
        m = master("MotionProfile", f"extend {extend}").start({"extend_cruise": extend})
        m.set("extension_x", 0.1)
        for k in range(2500):
            m.slave.doStep(k * 0.01, 0.01)
        assert m.real("x_ref") == pytest.approx(target, abs=1e-12)
        assert m.real("y_ref") == pytest.approx(4.0, abs=1e-12)
    assert m.real("duration") == pytest.approx(T_PAPER, abs=1e-9)
