"""OverheadCrane hoisting: the rope speed input l_dot, the rope limits l_min/l_max, the outputs
l_rope, f_pendulum and T_rope, and the rope length in the FMU state."""

import math

import pytest
from fmpy.fmi1 import FMICallException

import numpy as np

from crane_reference import MODE, STATE, TABLE_1, cartesian_hoisting

FMI2_ERROR = 3
G, M = TABLE_1["g"], TABLE_1["m"]


def messages(m):
    return " ".join(text for _, _, text, _ in m.errors())


@pytest.mark.parametrize("name, value", [("l_min", 0.0), ("l_min", -1.0), ("l_min", math.nan),
                                         ("l_max", 0.0), ("l_max", -5.0)])
def test_a_rope_limit_that_is_not_positive_is_refused_where_set(master, name, value):
    m = master("OverheadCrane").instantiate()
    with pytest.raises(FMICallException) as e:
        m.set(name, value)
    assert e.value.status == FMI2_ERROR
    shown = "NaN" if math.isnan(value) else repr(value).removesuffix(".0")
    assert f"{name} = {shown} is not allowed: the allowed range is (0, inf)" in messages(m)


@pytest.mark.parametrize("parameters, message", [
    ({"l": 25.0}, "l = 25 is not allowed: the allowed range is [l_min, l_max] = [0.5, 20]"),
    ({"l_min": 3.0}, "l = 2.5 is not allowed: the allowed range is [l_min, l_max] = [3, 20]"),
    ({"l_max": 0.4}, "l_max = 0.4 is not allowed: the allowed range is [l_min, inf) = [0.5, inf)"),
])
def test_the_rope_limits_and_the_rope_are_checked_together_at_exit_initialization(master, parameters, message):
    # Each value alone is fine where it is set; together they are refused at
    # exitInitializationMode with the range the other parameters make.
    m = master("OverheadCrane").instantiate()
    m.slave.setupExperiment(startTime=0.0)
    m.slave.enterInitializationMode()
    for name, value in parameters.items():
        m.set(name, value)
    assert m.errors() == []
    with pytest.raises(FMICallException) as e:
        m.slave.exitInitializationMode()
    assert e.value.status == FMI2_ERROR
    assert message in messages(m)


def test_a_long_rope_can_be_set_before_its_limit(master):
    # l = 25 m is set before l_max = 30 m (fmpy sets variables in this order too): accepted,
    # and the rope hangs at 25 m with f = sqrt(9.81 / 25) / (2 pi) = 0.0997 Hz.
    m = master("OverheadCrane").start({"l": 25.0, "l_max": 30.0})
    assert m.real("l_rope") == 25.0
    assert m.real("f_pendulum") == pytest.approx(math.sqrt(G / 25.0) / (2 * math.pi), rel=1e-15)
    assert m.real("z_p") == -25.0


def test_the_rope_length_is_the_initial_length_plus_the_integral_of_l_dot(master):
    # Kinematic mode, carts held. 100 steps of 10 ms with l_dot = -0.5 + 0.2 t given with its
    # slope 0.2 m/s^2: l(1) = 2.5 - 0.5 + 0.1 = 2.1 m, exact at every step (closed form), and
    # the outputs follow it: f_pendulum = sqrt(g / l_rope) / (2 pi), z_p = -l_rope.
    m = master("OverheadCrane").start({"mode": MODE["kinematic"]})
    vr = m.vr["l_dot"]
    for k in range(100):
        t = 0.01 * k
        m.slave.setReal([vr], [-0.5 + 0.2 * t])
        m.slave.setRealInputDerivatives([vr], [1], [0.2])
        m.slave.doStep(t, 0.01)
        l = 2.5 - 0.5 * (t + 0.01) + 0.1 * (t + 0.01) ** 2
        assert m.real("l_rope") == pytest.approx(l, abs=1e-14)
    l = m.real("l_rope")
    assert l == pytest.approx(2.1, abs=1e-14)
    assert m.real("f_pendulum") == pytest.approx(math.sqrt(G / l) / (2 * math.pi), rel=1e-15)
    assert m.real("z_p") == pytest.approx(-l, abs=1e-15)


def test_hoisting_while_driven_matches_an_independent_cartesian_model(master):
    # Force mode, f = (3 kN, -2 kN) from rest, while the rope is hauled in and paid out
    # again: l_dot = -0.3 + 0.06 t (given with its slope), so l(t) = 2.5 - 0.3 t + 0.03 t^2
    # goes down to 1.75 m at 5 s and back to 2.5 m at 10 s. The reference is the crane in
    # Cartesian coordinates with the rope as a constraint of prescribed length
    # (crane_reference.cartesian_hoisting: no rope angles, no Lagrangian); both at tight
    # tolerances: measured 7e-12 in m and rad, 1.2e-12 relative in N (bounds 1e-9, 1e-10).
    m = master("OverheadCrane").start({"mode": MODE["force"], "rtol": 1e-11, "atol": 1e-13})
    force = (3000.0, -2000.0)
    m.set("f_x", force[0])
    m.set("f_y", force[1])
    times = np.arange(1, 11) * 1.0
    h = 0.05
    actual = []
    for k in range(200):
        t = h * k
        m.slave.setReal([m.vr["l_dot"]], [-0.3 + 0.06 * t])
        m.slave.setRealInputDerivatives([m.vr["l_dot"]], [1], [0.06])
        m.slave.doStep(t, h)
        if (k + 1) % 20 == 0:
            actual.append(m.real("x", "y", "theta_x", "theta_y", "T_rope"))
    expected = cartesian_hoisting(
        TABLE_1,
        lambda t: force,
        lambda t: (2.5 - 0.3 * t + 0.03 * t * t, -0.3 + 0.06 * t, 0.06),
        times,
    )
    actual = np.array(actual)
    assert np.max(np.abs(actual[:, :4] - expected[:, :4])) < 1e-9
    assert np.max(np.abs(actual[:, 4] / expected[:, 4] - 1.0)) < 1e-10
    # The hoisting terms matter at this size: the same run without them (rope fixed at
    # 2.5 m) differs by far more than the bound.
    fixed = cartesian_hoisting(TABLE_1, lambda t: force, lambda t: (2.5, 0.0, 0.0), times)
    assert np.max(np.abs(fixed[:, 2:4] - expected[:, 2:4])) > 1e-3


def test_rope_tension_is_the_weight_at_rest_and_m_g_minus_l_ddot_while_paying_out(master):
    # Rope vertical, carts held: T_rope = m g = 68670 N at rest; with l_dot rising at
    # l'' = 0.3 m/s^2 (given as the input's derivative) the payload accelerates downwards and
    # T_rope = m (g - l'') = 7000 * 9.51 = 66570 N; reeling in faster (l'' = -0.3) it is
    # m (g + 0.3) = 70770 N.
    for l_dd, expected in [(0.0, 68670.0), (0.3, 66570.0), (-0.3, 70770.0)]:
        m = master("OverheadCrane", instance_name=f"l_dd {l_dd}").start({"mode": MODE["kinematic"]})
        assert m.real("T_rope") == pytest.approx(M * G, rel=1e-14)
        vr = m.vr["l_dot"]
        for k in range(10):
            m.slave.setRealInputDerivatives([vr], [1], [l_dd])
            m.slave.doStep(0.1 * k, 0.1)
        assert m.real("l_dot") == pytest.approx(l_dd, abs=1e-15)
        assert m.real("T_rope") == pytest.approx(expected, rel=1e-12)
        assert m.real("theta_x", "theta_y") == [0.0, 0.0]


def test_a_hoist_that_would_cross_l_min_is_an_error_and_keeps_the_state(master):
    # Reeling in at 0.5 m/s from 2.5 m with l_min = 1 m: after 2 s the rope is at 1.5 m; the
    # next step of 1.5 s would end at 0.75 m: fmi2Error, a message that names the limit, the
    # length and the time (3.5 s) and says to stop hoisting, and the outputs stay those at
    # t = 2 s. A master that rolls back and stops hoisting carries on.
    m = master("OverheadCrane").start({"l_min": 1.0, "theta_x_0": 0.1})
    m.set("l_dot", -0.5)
    m.slave.doStep(0.0, 2.0)
    state = m.slave.getFMUstate()
    before = m.real(*STATE, "l_rope", "f_pendulum", "T_rope", "E")
    assert before[8] == pytest.approx(1.5, abs=1e-14)
    with pytest.raises(FMICallException) as e:
        m.slave.doStep(2.0, 1.5)
    assert e.value.status == FMI2_ERROR
    (status, category, text, _), = m.errors()
    assert category == "logStatusError"
    assert "l_rope would leave [l_min, l_max] = [1, 20] m" in text
    assert "0.75 m at t = 3.5 s" in text and "fmi2DoStep: the step from t = 2" in text
    assert "stop hoisting (l_dot = 0) before the rope reaches l_min or l_max" in text
    assert m.real(*STATE, "l_rope", "f_pendulum", "T_rope", "E") == before

    m.slave.setFMUstate(state)
    m.slave.freeFMUstate(state)
    m.set("l_dot", 0.0)
    m.slave.doStep(2.0, 1.5)
    assert m.real("l_rope") == before[8]


def test_fmu_state_rollback_restores_the_rope_length(master):
    # Taken at 2.5 m; 1 s paying out at 0.5 m/s takes the rope to 3 m; setFMUstate brings it
    # back to 2.5 m, and a serialized state carries it into another instance.
    m = master("OverheadCrane", instance_name="a").start({"mode": MODE["kinematic"], "theta_y_0": 0.2})
    state = m.slave.getFMUstate()
    m.set("l_dot", 0.5)
    m.slave.doStep(0.0, 1.0)
    assert m.real("l_rope") == pytest.approx(3.0, abs=1e-15)
    data = m.slave.serializeFMUstate(m.slave.getFMUstate())
    after = m.real(*STATE, "l_rope")
    m.slave.setFMUstate(state)
    assert m.real("l_rope") == 2.5
    b = master("OverheadCrane", instance_name="b").start()
    b.slave.setFMUstate(b.slave.deSerializeFMUstate(data))
    assert b.real(*STATE, "l_rope") == after
