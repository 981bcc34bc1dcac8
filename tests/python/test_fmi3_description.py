"""The FMI 3.0 model descriptions (modelDescription/fmi3/, generated from the same
interface tables as the FMI 2.0 ones) are valid against the FMI 3.0 schema and describe
the same variables as the FMI 2.0 descriptions, read by fmpy's own parser: names, value
references, causality, variability, initial, start values, units, ranges, enumeration
types, output dependencies and initial unknowns. FMI 3.0 adds the independent variable
`time`, which it requires."""

import pytest
from fmpy import read_model_description

from conftest import ROOT

FMUS = ["InputShaper", "OverheadCrane", "MotionProfile"]
# FMI 2.0 type -> FMI 3.0 type of the same variable.
TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "Enumeration": "Enumeration"}
SAME = ["name", "valueReference", "causality", "variability", "initial", "start", "min", "max", "description"]


def effective(v, attribute):
    """A variable's unit or display unit: its own, or its declared type's (FMI 3.0 writes
    units on Float64Type declarations)."""
    own = getattr(v, attribute)
    if own is None and v.declaredType is not None:
        own = getattr(v.declaredType, attribute, None)
    return getattr(own, "name", own)


def descriptions(name):
    fmi2 = read_model_description(str(ROOT / "modelDescription" / f"{name}.xml"), validate=True)
    fmi3 = read_model_description(str(ROOT / "modelDescription" / "fmi3" / f"{name}.xml"), validate=True)
    return fmi2, fmi3


@pytest.mark.parametrize("name", FMUS)
def test_fmi3_description_is_valid_and_names_its_capabilities(name):
    fmi2, fmi3 = descriptions(name)
    assert fmi3.fmiVersion == "3.0" and fmi2.fmiVersion == "2.0"
    cs = fmi3.coSimulation
    assert cs.modelIdentifier == name
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate  # fmpy keeps the 2.0 names
    assert cs.canHandleVariableCommunicationStepSize
    # No event mode, no intermediate update, no early return: said in the description.
    assert not cs.hasEventMode and not cs.providesIntermediateUpdate
    assert not cs.mightReturnEarlyFromDoStep and not cs.canReturnEarlyAfterIntermediateUpdate
    # The instantiation token is a hash of its own description, like the GUID of 2.0.
    assert fmi3.instantiationToken.startswith("{") and fmi3.instantiationToken != fmi2.guid


@pytest.mark.parametrize("name", FMUS)
def test_fmi3_and_fmi2_describe_the_same_variables(name):
    fmi2, fmi3 = descriptions(name)
    time = [v for v in fmi3.modelVariables if v.causality == "independent"]
    assert [(v.name, v.type) for v in time] == [("time", "Float64")]
    assert time[0].valueReference == len(fmi2.modelVariables)
    variables3 = [v for v in fmi3.modelVariables if v.causality != "independent"]
    assert len(variables3) == len(fmi2.modelVariables) > 0
    for v2, v3 in zip(fmi2.modelVariables, variables3):
        assert TYPES[v2.type] == v3.type, v2.name
        for attribute in SAME:
            assert getattr(v2, attribute) == getattr(v3, attribute), (v2.name, attribute)
        for attribute in ("unit", "displayUnit"):
            assert effective(v2, attribute) == effective(v3, attribute), (v2.name, attribute)
        if v2.type == "Enumeration":
            items2 = [(i.name, i.value, i.description) for i in v2.declaredType.items]
            items3 = [(i.name, i.value, i.description) for i in v3.declaredType.items]
            assert v2.declaredType.name == v3.declaredType.name and items2 == items3


@pytest.mark.parametrize("name", FMUS)
def test_fmi3_and_fmi2_have_the_same_model_structure(name):
    fmi2, fmi3 = descriptions(name)

    def structure(md):
        # The inputs and the continuous states each output depends on.
        outputs = {u.variable.name: sorted(d.name for d in u.dependencies) for u in md.outputs}
        return outputs, sorted(u.variable.name for u in md.initialUnknowns)

    outputs2, initial2 = structure(fmi2)
    outputs3, initial3 = structure(fmi3)
    assert outputs2 == outputs3 and len(outputs2) > 0
    assert initial2 == initial3
    units2 = {u.name: (u.baseUnit.s, u.baseUnit.m, [d.name for d in u.displayUnits]) for u in fmi2.unitDefinitions}
    units3 = {u.name: (u.baseUnit.s, u.baseUnit.m, [d.name for d in u.displayUnits]) for u in fmi3.unitDefinitions}
    assert units2 == units3


@pytest.mark.parametrize("name", FMUS)
def test_both_versions_declare_the_same_model_exchange_interface(name):
    # The crane and the profile have Model Exchange in both versions (InputShaper in
    # neither), with the same states and derivatives; FMI 3.0 names the event indicators
    # as variables, which FMI 2.0 only counts.
    fmi2, fmi3 = descriptions(name)
    assert (fmi2.modelExchange is None) == (fmi3.modelExchange is None) == (name == "InputShaper")
    pairs = [[(u.variable.derivative.name, u.variable.name) for u in md.derivatives] for md in (fmi2, fmi3)]
    assert pairs[0] == pairs[1]
    assert len(pairs[0]) == {"OverheadCrane": 13, "MotionProfile": 0, "InputShaper": 0}[name]
    indicators = [u.variable.name for u in fmi3.eventIndicators]
    assert indicators == (["margin_l_min", "margin_l_max"] if name == "OverheadCrane" else [])
    assert fmi2.numberOfEventIndicators == len(indicators)
