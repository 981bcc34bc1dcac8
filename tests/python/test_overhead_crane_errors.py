"""Bad data gets fmi2Error with a message naming the variable, the value and the allowed
range; a step whose integration fails gets fmi2Discard, and the master rolls back."""

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from crane_reference import MODE, SOLVER, STATE

NAN, INF = math.nan, math.inf
FMI2_DISCARD, FMI2_ERROR = 2, 3
FMI2_LAST_SUCCESSFUL_TIME = 2

BAD_VALUES = [
    *[(name, value, "(0, inf)") for name in ["M_x", "M_y", "m", "l", "g"] for value in [0.0, -1.0, NAN, INF]],
    *[(name, -1.0, "[0, inf)") for name in ["K_p_x", "K_d_x", "K_p_y", "K_d_y"]],
    ("K_p_x", NAN, "[0, inf)"),
    ("K_d_y", INF, "[0, inf)"),
    *[(name, value, "(0, inf)") for name in ["h_int", "rtol", "atol"] for value in [0.0, -1e-3, NAN]],
    ("f_max", -1.0, "[0, inf), where 0 means no limit"),
    ("f_max", NAN, "[0, inf), where 0 means no limit"),
    ("f_max", INF, "[0, inf)"),  # refused by the export layer, which takes no infinite Real
    ("theta_x_0", math.pi / 2, "(-pi/2, pi/2)"),
    ("theta_x_0", -2.0, "(-pi/2, pi/2)"),
    ("theta_y_0", -math.pi / 2, "(-pi/2, pi/2)"),
    ("theta_y_0", NAN, "(-pi/2, pi/2)"),
    ("x_0", INF, "any finite number"),
    ("y_0", NAN, "any finite number"),
]


def messages(m):
    return " ".join(text for _, _, text, _ in m.errors())


def shown(value):
    """A number as the FMU writes it in messages (Rust's Display)."""
    if math.isnan(value):
        return "NaN"
    return {INF: "inf", -INF: "-inf"}.get(value) or repr(value).removesuffix(".0")


@pytest.mark.parametrize("name, value, allowed", BAD_VALUES)
def test_bad_parameter_is_refused_with_name_value_and_range(master, name, value, allowed):
    # Refused where it is set, in the instantiated state, with an fmi2Error and a message
    # "<name> = <value> is not allowed: the allowed range is <range>"; nothing is stored.
    m = master("OverheadCrane").instantiate()
    with pytest.raises(FMICallException) as e:
        m.set(name, value)
    assert e.value.status == FMI2_ERROR
    assert f"{name} = {shown(value)} is not allowed: the allowed range is {allowed}" in messages(m)
    m.slave.reset()
    m.slave.setupExperiment(startTime=0.0)
    m.slave.enterInitializationMode()
    start = m.description.modelVariables[m.vr[name]].start
    assert m.real(name) == float(start)


def test_bad_parameter_is_refused_in_initialization_mode_and_the_instance_stops(master):
    # A refused value is an fmi2Error: the instance goes to the error state, so even a good
    # exitInitializationMode is refused until a reset.
    m = master("OverheadCrane").instantiate()
    m.slave.setupExperiment(startTime=0.0)
    m.slave.enterInitializationMode()
    with pytest.raises(FMICallException):
        m.set("l", -2.5)
    assert "l = -2.5 is not allowed: the allowed range is (0, inf)" in messages(m)
    with pytest.raises(FMICallException):
        m.slave.exitInitializationMode()
    assert "illegal call sequence" in messages(m)


@pytest.mark.parametrize("name, value, allowed", [("mode", 4, "1 (position) .. 3 (kinematic)"),
                                                  ("mode", 0, "1 (position) .. 3 (kinematic)"),
                                                  ("solver", 4, "1 (RK4) .. 3 (Dop853)")])
def test_bad_enumeration_item_is_refused(master, name, value, allowed):
    m = master("OverheadCrane").instantiate()
    with pytest.raises(FMICallException):
        m.set(name, value)
    assert f"{name} = {value} is not allowed: the allowed range is {allowed}" in messages(m)


def test_good_boundary_values_are_accepted(master):
    # f_max = 0 is "no limit", zero gains switch a drive term off, angles just inside pi/2.
    m = master("OverheadCrane").start({"f_max": 0.0, "K_d_x": 0.0, "theta_y_0": 1.5, "solver": SOLVER["RK4"]})
    m.slave.doStep(0.0, 0.01)
    assert m.errors() == []


@pytest.mark.parametrize("value", [NAN, INF, -INF])
def test_non_finite_input_is_refused(master, value):
    m = master("OverheadCrane").start({"mode": MODE["force"]})
    with pytest.raises(FMICallException) as e:
        m.set("f_x", value)
    assert e.value.status == FMI2_ERROR
    assert "f_x" in messages(m) and "any finite number" in messages(m)


def test_a_failing_step_is_discarded_and_the_master_rolls_back(master):
    # Force mode; a force of 1e300 N is finite, so the FMU accepts it, but the state overflows
    # within the step: fmi2Discard with a message (category logStatusDiscard), the crane keeps
    # its state, fmi2LastSuccessfulTime stays at the step's start, and doStep is refused until
    # the master restores an FMU state taken before the step. After the rollback, the run with
    # a sane force is bit for bit the run of an instance that never saw the bad step.
    parameters = {"mode": MODE["force"], "theta_x_0": 0.2, "theta_y_0": -0.1}
    m = master("OverheadCrane").start(parameters)
    h = 0.05
    for k in range(10):
        m.slave.doStep(k * h, h)
    t = 10 * h
    before = m.real(*STATE)
    state = m.slave.getFMUstate()

    m.set("f_x", 1e300)
    with pytest.raises(FMICallException) as e:
        m.slave.doStep(t, h)
    assert e.value.status == FMI2_DISCARD
    (status, category, text, _), = m.messages
    assert (status, category) == (FMI2_DISCARD, "logStatusDiscard")
    assert f"fmi2DoStep: the step from t = {t:g} over h = {h:g}" in text and "NaN or infinite" in text
    assert m.slave.getRealStatus(FMI2_LAST_SUCCESSFUL_TIME) == pytest.approx(t, abs=1e-12)
    assert m.real(*STATE) == before
    with pytest.raises(FMICallException):
        m.slave.doStep(t, h)
    assert "illegal call sequence" in m.messages[-1][2]

    m.slave.setFMUstate(state)
    m.slave.freeFMUstate(state)
    continued = []
    for k in range(10, 30):
        m.set("f_x", 2e3)
        m.slave.doStep(k * h, h)
        continued.append(m.real(*STATE))

    fresh = master("OverheadCrane", instance_name="fresh").start(parameters)
    expected = []
    for k in range(30):
        fresh.set("f_x", 0.0 if k < 10 else 2e3)
        fresh.slave.doStep(k * h, h)
        if k >= 10:
            expected.append(fresh.real(*STATE))
    assert np.array_equal(continued, expected)


def test_mode_item_overrides_mode_and_is_range_checked(master):
    # mode_item = 3 (kinematic) with mode = position: the carts follow a_x exactly, so
    # after 1 s at a_x = 0.1 m/s^2 the girder moves at 0.1 m/s (a PD loop with x_ref = 0
    # would hold it near 0). mode_item = 4 is refused as it is set, with its range.
    m = master("OverheadCrane").start({"mode": MODE["position"], "mode_item": MODE["kinematic"]})
    m.set("a_x", 0.1)
    for k in range(100):
        m.slave.doStep(k * 0.01, 0.01)
    assert m.real("v_x") == pytest.approx(0.1, abs=1e-12)
    bad = master("OverheadCrane", "bad").instantiate()
    with pytest.raises(FMICallException):
        bad.set("mode_item", 4)
    assert any("mode_item = 4" in t and "3 (kinematic), or 0 to use mode" in t for _, _, t, _ in bad.errors())
