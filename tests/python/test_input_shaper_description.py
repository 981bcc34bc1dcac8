"""InputShaper.fmu as a file: fmpy's validation, the declared interface, the design figures."""

import math

import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from conftest import fmu_path
from shaper_closed_form import ITEMS


def test_fmpy_validation_finds_no_problem():
    assert validate_fmu(str(fmu_path("InputShaper"))) == []


def test_interface_is_the_documented_contract():
    md = read_model_description(str(fmu_path("InputShaper")))
    variables = {v.name: v for v in md.modelVariables}
    for name in ["shaper", "f_n", "zeta", "V_tol"]:
        assert variables[name].causality == "parameter"
    assert variables["f_n"].start == "0.3153" and variables["f_n"].unit == "Hz"
    assert [(i.name, int(i.value)) for i in variables["shaper"].declaredType.items] == list(ITEMS.items())
    assert {variables[n].causality for n in ["u_x", "u_y"]} == {"input"}
    assert {variables[n].causality for n in ["y_x", "y_y"]} == {"output"}
    for name in ["n_impulses", "duration", "V_design", "I_5"]:
        assert variables[name].causality == "calculatedParameter"
    assert all(v.description for v in md.modelVariables), "every variable has a description"
    cs = md.coSimulation
    assert cs.canHandleVariableCommunicationStepSize and cs.canInterpolateInputs
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert md.defaultExperiment.stepSize is not None


def test_outputs_declare_direct_feedthrough_from_their_own_axis_only():
    md = read_model_description(str(fmu_path("InputShaper")))
    deps = {u.variable.name: [d.name for d in u.dependencies] for u in md.outputs}
    assert deps == {"y_x": ["u_x"], "y_y": ["u_y"], "shortfall_x": [], "shortfall_y": []}


# Expected figures (zeta = 0, DESIGN.md section 3): ZV has 2 impulses over half a period and
# I_5% = 0.064; ZVD 3 over a period, 0.287; EI 3 over a period, 0.40 with V = V_tol = 5 % at
# the design frequency.
@pytest.mark.parametrize(
    "design, n, periods, v_design, i_5",
    [("none", 1, 0.0, 1.0, 0.0), ("ZV", 2, 0.5, 0.0, 0.064), ("ZVD", 3, 1.0, 0.0, 0.287), ("EI", 3, 1.0, 0.05, 0.40)],
)
def test_calculated_parameters_report_the_design(master, design, n, periods, v_design, i_5):
    m = master().start({"shaper": ITEMS[design], "f_n": 0.3153})
    assert m.integer("n_impulses") == n
    assert m.real("duration") == pytest.approx(periods / 0.3153, rel=1e-12)
    assert m.real("V_design") == pytest.approx(v_design, abs=1e-9)
    assert m.real("I_5") == pytest.approx(i_5, abs=0.0015)


def test_calculated_parameters_are_available_during_initialization(master):
    m = master().instantiate()
    m.slave.setupExperiment(startTime=0.0)
    m.slave.enterInitializationMode()
    m.set("shaper", ITEMS["ZVD"])
    m.set("f_n", 2.0)
    assert m.real("duration") == pytest.approx(0.5)
    m.set("f_n", 0.5)
    assert m.real("duration") == pytest.approx(2.0), "recomputed after a change"
    assert math.isclose(m.real("V_design"), 0.0, abs_tol=1e-12)
