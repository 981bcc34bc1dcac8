"""OverheadCrane FMU state: get/set and serialize/deserialize reproduce the continuation bit
for bit, for both solvers (Dormand-Prince carries its step size across steps)."""

import numpy as np
import pytest

from crane_reference import MODE, SOLVER, STATE

H = 0.037
PARAMETERS = {"theta_x_0": 0.3, "theta_y_0": -0.2, "f_max": 2e5}
SOLVERS = [{"solver": SOLVER["Dop853"]}, {"solver": SOLVER["DormandPrince"]}, {"solver": SOLVER["RK4"], "h_int": 4e-3}]
IDS = ["Dop853", "DormandPrince", "RK4"]


def drive(m, t, n):
    """n steps of references that depend on time only, from t; the states after each step."""
    refs = [m.vr["x_ref"], m.vr["y_ref"]]
    out = []
    for _ in range(n):
        m.slave.setReal(refs, [2.0 * np.sin(0.4 * t), 1.0 - np.cos(0.3 * t)])
        m.slave.setRealInputDerivatives(refs, [1, 1], [0.8 * np.cos(0.4 * t), 0.3 * np.sin(0.3 * t)])
        m.slave.doStep(t, H)
        t += H
        out.append(m.real(*STATE, "F_x", "F_y", "E"))
    return np.array(out), t


@pytest.mark.parametrize("solver", SOLVERS, ids=IDS)
def test_set_fmu_state_rolls_back_exactly(master, solver):
    m = master("OverheadCrane").start({**PARAMETERS, **solver})
    _, t = drive(m, 0.0, 100)
    state = m.slave.getFMUstate()
    first, _ = drive(m, t, 150)
    m.slave.setFMUstate(state)
    again, _ = drive(m, t, 150)
    m.slave.freeFMUstate(state)
    assert np.array_equal(first, again)


@pytest.mark.parametrize("solver", SOLVERS, ids=IDS)
def test_serialized_state_continues_exactly_in_another_instance(master, solver):
    parameters = {**PARAMETERS, **solver, "mode": MODE["position"]}
    a = master("OverheadCrane", instance_name="a").start(parameters)
    _, t = drive(a, 0.0, 80)
    state = a.slave.getFMUstate()
    data = a.slave.serializeFMUstate(state)
    a.slave.freeFMUstate(state)
    expected, _ = drive(a, t, 120)

    # The second instance starts from the defaults: the state brings the parameters along.
    b = master("OverheadCrane", instance_name="b").start()
    restored = b.slave.deSerializeFMUstate(data)
    b.slave.setFMUstate(restored)
    b.slave.freeFMUstate(restored)
    assert b.real("theta_x_0", "f_max") == [0.3, 2e5]
    actual, _ = drive(b, t, 120)
    assert np.array_equal(expected, actual)
