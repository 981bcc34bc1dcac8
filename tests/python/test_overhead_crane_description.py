"""OverheadCrane.fmu as a file: fmpy's validation, the declared interface, the defaults."""

import math

import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from conftest import fmu_path
from crane_reference import MODE, SOLVER, STATE, TABLE_1, omega_n

PARAMETERS = {
    # name: (start, unit)
    "M_x": (10000.0, "kg"),
    "M_y": (2000.0, "kg"),
    "m": (7000.0, "kg"),
    "l": (2.5, "m"),
    "g": (9.81, "m/s2"),
    "K_p_x": (None, "N/m"),
    "K_d_x": (None, "N.s/m"),
    "K_p_y": (None, "N/m"),
    "K_d_y": (None, "N.s/m"),
    "f_max": (0.0, "N"),
    "x_0": (0.0, "m"),
    "y_0": (0.0, "m"),
    "theta_x_0": (0.0, "rad"),
    "theta_y_0": (0.0, "rad"),
    "h_int": (1e-3, "s"),
    "rtol": (1e-8, None),
    "atol": (1e-10, None),
    "l_min": (0.5, "m"),
    "l_max": (20.0, "m"),
    "m_hook": (0.0, "kg"),
    "l_rigging": (0.0, "m"),
}
INPUTS = {
    "x_ref": "m", "y_ref": "m", "f_x": "N", "f_y": "N", "a_x": "m/s2", "a_y": "m/s2",
    "l_dot": "m/s", "l_ddot": "m/s2",
}
OUTPUTS = {
    "x": "m", "y": "m", "v_x": "m/s", "v_y": "m/s", "theta_x": "rad", "theta_y": "rad",
    "omega_x": "rad/s", "omega_y": "rad/s", "x_p": "m", "y_p": "m", "z_p": "m",
    "F_x": "N", "F_y": "N", "E": "J", "l_rope": "m", "f_pendulum": "Hz", "T_rope": "N",
    "phi_x": "rad", "phi_y": "rad", "f_mode1": "Hz", "f_mode2": "Hz",
    "omega_phi_x": "rad/s", "omega_phi_y": "rad/s",
    "der(v_x)": "m/s2", "der(v_y)": "m/s2", "der(omega_x)": "rad/s2", "der(omega_y)": "rad/s2",
    "der(l_rope)": "m/s", "der(omega_phi_x)": "rad/s2", "der(omega_phi_y)": "rad/s2",
    "margin_l_min": "m", "margin_l_max": "m",
}
# Model Exchange: each continuous state and the output that is its derivative.
STATES = {
    "x": "v_x", "y": "v_y", "theta_x": "omega_x", "theta_y": "omega_y",
    "v_x": "der(v_x)", "v_y": "der(v_y)", "omega_x": "der(omega_x)", "omega_y": "der(omega_y)",
    "l_rope": "der(l_rope)", "phi_x": "omega_phi_x", "phi_y": "omega_phi_y",
    "omega_phi_x": "der(omega_phi_x)", "omega_phi_y": "der(omega_phi_y)",
}


@pytest.fixture(scope="module")
def md():
    return read_model_description(str(fmu_path("OverheadCrane")))


def test_fmpy_validation_finds_no_problem():
    assert validate_fmu(str(fmu_path("OverheadCrane"))) == []


def test_interface_is_the_documented_contract(md):
    variables = {v.name: v for v in md.modelVariables}
    expected = set(PARAMETERS) | set(INPUTS) | set(OUTPUTS) | {"mode", "solver", "mode_item", "solver_item"}
    assert set(variables) == expected
    for name, (start, unit) in PARAMETERS.items():
        v = variables[name]
        assert (v.causality, v.variability, v.unit) == ("parameter", "fixed", unit), name
        if start is not None:
            assert float(v.start) == start, name
    for names, causality in [(INPUTS, "input"), (OUTPUTS, "output")]:
        for name, unit in names.items():
            v = variables[name]
            assert (v.causality, v.variability, v.unit) == (causality, "continuous", unit), name
    for name in ["theta_x_0", "theta_y_0", "theta_x", "theta_y", "phi_x", "phi_y"]:
        assert variables[name].displayUnit == "deg", name
    for name in ["omega_x", "omega_y"]:
        assert variables[name].displayUnit == "deg/s", name
    assert all(v.description for v in md.modelVariables), "every variable has a description"
    assert "0 means no limit" in variables["f_max"].description


def test_the_enumerations_integer_aliases(md):
    # For engines that cannot set Enumeration variables (libcosim, ecos): Integer
    # parameters from 0 (keep the Enumeration) to the number of items.
    variables = {v.name: v for v in md.modelVariables}
    for alias, enumeration in [("mode_item", MODE), ("solver_item", SOLVER)]:
        v = variables[alias]
        assert (v.type, v.causality, v.start) == ("Integer", "parameter", "0"), alias
        assert (int(v.min), int(v.max)) == (0, len(enumeration)), alias


def test_enumerations_and_their_defaults(md):
    variables = {v.name: v for v in md.modelVariables}
    mode, solver = variables["mode"], variables["solver"]
    assert [(i.name, int(i.value)) for i in mode.declaredType.items] == list(MODE.items())
    assert [(i.name, int(i.value)) for i in solver.declaredType.items] == list(SOLVER.items())
    # The paper's set-up drives the carts by the PD position loop; an adaptive solver is the
    # default because it meets its tolerance whatever the communication step and parameters,
    # and Dormand-Prince 8(5,3) because it takes half the evaluations of 5(4) at rtol 1e-8.
    assert int(mode.start) == MODE["position"]
    assert int(solver.start) == SOLVER["Dop853"]


def test_default_gains_place_the_drive_loop_at_five_times_the_pendulum_frequency(md):
    # DESIGN.md section 2: K_p = (M + m) w_c^2, K_d = 2 0.7 (M + m) w_c, w_c = 5 sqrt(g/l);
    # K_p_x = 1.6677e6 N/m, K_d_x = 2.357e5 N s/m, K_p_y = 8.829e5 N/m, K_d_y = 1.248e5 N s/m.
    start = {v.name: float(v.start) for v in md.modelVariables if v.name.startswith("K_")}
    w_c = 5.0 * omega_n()
    for axis, mass in [("x", TABLE_1["M_x"]), ("y", TABLE_1["M_y"])]:
        total = mass + TABLE_1["m"]
        assert start[f"K_p_{axis}"] == pytest.approx(total * w_c**2, rel=1e-9)
        assert start[f"K_d_{axis}"] == pytest.approx(2.0 * 0.7 * total * w_c, rel=1e-9)


def test_only_the_forces_tension_and_energy_have_direct_feedthrough(md):
    # F_x is the PD law on x_ref (position mode), the saturated f_x (force mode) or the force
    # that realises a_x, coupled to a_y through the payload and to l_dot through the hoisting
    # terms (kinematic mode): the union over the modes. The tension follows the cart
    # accelerations and the hoisting; E includes the payload's speed l_dot along the rope.
    # Everything else is a function of the state.
    # The accelerations (the state derivatives) follow every drive input as the tension
    # does, and der(l_rope) is l_dot. l_ddot is the rope's acceleration, which enters the
    # forces and the tension.
    deps = {
        u.variable.name: sorted(d.name for d in u.dependencies if d.causality == "input")
        for u in md.outputs
    }
    assert set(deps) == set(OUTPUTS), "every output is listed"
    assert deps.pop("F_x") == ["a_x", "a_y", "f_x", "l_ddot", "l_dot", "x_ref"]
    assert deps.pop("F_y") == ["a_x", "a_y", "f_y", "l_ddot", "l_dot", "y_ref"]
    assert deps.pop("T_rope") == sorted(INPUTS)
    assert deps.pop("E") == ["l_dot"]
    assert deps.pop("der(l_rope)") == ["l_dot"]
    for name in [n for n in OUTPUTS if n.startswith("der(") and n != "der(l_rope)"]:
        assert deps.pop(name) == sorted(INPUTS), name
    # What is left, the state outputs and what follows from the states alone, has none.
    assert deps == {name: [] for name in OUTPUTS if name in deps}
    assert {u.variable.name for u in md.initialUnknowns} == set(OUTPUTS)


def test_model_exchange_declares_the_states_their_derivatives_and_the_rope_limits(md):
    # 13 states in the order of fmi2GetContinuousStates; the two event indicators are the
    # distances to l_min and l_max.
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.numberOfContinuousStates == 13 and md.numberOfEventIndicators == 2
    pairs = [(u.variable.derivative.name, u.variable.name) for u in md.derivatives]
    assert pairs == list(STATES.items())
    # An output that is a state depends on itself; any other output on all the states
    # (an over-approximation that Model Exchange importers may rely on).
    for u in md.outputs:
        states = sorted(d.name for d in u.dependencies if d.causality != "input")
        expected = [u.variable.name] if u.variable.name in STATES else sorted(STATES)
        assert states == expected, u.variable.name


def test_capabilities_and_default_experiment(md):
    cs = md.coSimulation
    assert cs.canHandleVariableCommunicationStepSize and cs.canInterpolateInputs
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    e = md.defaultExperiment
    assert (float(e.startTime), float(e.stopTime), float(e.stepSize)) == (0.0, 60.0, 0.01)


def test_initial_outputs_are_the_crane_hanging_at_rest(master):
    # At rest with the rope vertical: payload l = 2.5 m below the trolley, E = -m g l
    # = -7000 * 9.81 * 2.5 = -171675 J, no drive force (x_ref = x = 0).
    m = master("OverheadCrane").start()
    assert m.real(*STATE) == [0.0] * 8
    assert m.real("x_p", "y_p", "z_p") == [0.0, 0.0, -2.5]
    assert m.real("E") == pytest.approx(-171675.0, rel=1e-12)
    assert m.real("F_x", "F_y") == [0.0, 0.0]
    # The rope at its initial length, f_n = sqrt(9.81 / 2.5) / (2 pi) = 0.3153 Hz, and the
    # rope carrying the payload's weight m g = 68670 N.
    assert m.real("l_rope") == 2.5
    assert m.real("f_pendulum") == pytest.approx(math.sqrt(9.81 / 2.5) / (2 * math.pi), rel=1e-15)
    assert m.real("T_rope") == pytest.approx(7000.0 * 9.81, rel=1e-15)


def test_initial_payload_position_follows_the_initial_angles(master):
    # x_p = x + l sin(th_x) cos(th_y), y_p = y + l sin(th_y), z_p = -l cos(th_x) cos(th_y).
    m = master("OverheadCrane").start({"x_0": 1.0, "y_0": -2.0, "theta_x_0": 0.3, "theta_y_0": -0.2})
    l = TABLE_1["l"]
    expected = [
        1.0 + l * math.sin(0.3) * math.cos(-0.2),
        -2.0 + l * math.sin(-0.2),
        -l * math.cos(0.3) * math.cos(-0.2),
    ]
    assert m.real("x_p", "y_p", "z_p") == pytest.approx(expected, abs=1e-15)
