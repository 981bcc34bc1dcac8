"""Bad parameters, bad inputs and illegal call sequences: fmi2Error with a clear message."""

import math

import pytest
from fmpy.fmi1 import FMICallException

from shaper_closed_form import ITEMS

NAN, INF = math.nan, math.inf


@pytest.mark.parametrize(
    "name, value, allowed",
    [
        ("f_n", 0.0, "(0, inf)"),
        ("f_n", -1.0, "(0, inf)"),
        ("f_n", NAN, "(0, inf)"),
        ("f_n", INF, "(0, inf)"),
        ("zeta", -0.1, "[0"),
        ("zeta", 1.0, "[0, 1)"),
        ("zeta", NAN, "[0"),
        ("V_tol", 0.0, "V_tol"),
        ("V_tol", 1.5, "V_tol"),
        ("V_tol", -INF, "V_tol"),
    ],
)
def test_bad_parameter_is_refused_with_name_value_and_range(master, name, value, allowed):
    m = master().instantiate()
    before = m.description.modelVariables[m.vr[name]].start
    with pytest.raises(FMICallException) as e:
        m.set(name, value)
    assert "error" in str(e.value)
    text = " ".join(t for _, _, t, _ in m.errors())
    assert name in text and allowed in text and f"= {value:g}" in text.lower()
    # Nothing stored: after a reset the instance reads back the start value.
    m.slave.reset()
    m.slave.setupExperiment(startTime=0.0)
    m.slave.enterInitializationMode()
    assert m.real(name) == float(before)


def test_bad_enumeration_item_is_refused(master):
    m = master().instantiate()
    with pytest.raises(FMICallException):
        m.set("shaper", 12)
    assert any("shaper = 12" in t and "1 (none) .. 11 (SI)" in t for _, _, t, _ in m.errors())


@pytest.mark.parametrize("value", [NAN, INF, -INF])
def test_non_finite_input_is_refused_and_the_stored_value_kept(master, value):
    m = master().start()
    m.set("u_x", 0.75)
    m.slave.doStep(0.0, 0.1)
    with pytest.raises(FMICallException):
        m.set("u_x", value)
    assert any("u_x" in t for _, _, t, _ in m.errors())
    assert m.real("u_x") == 0.75  # values stay readable in the error state


def test_a_refused_value_in_a_batch_stores_none_of_the_batch(master):
    m = master().start()
    with pytest.raises(FMICallException):
        m.slave.setReal([m.vr["u_x"], m.vr["u_y"]], [1.0, NAN])
    assert m.real("u_x", "u_y") == [0.0, 0.0]


def test_parameters_are_fixed_after_initialization(master):
    m = master().start()
    with pytest.raises(FMICallException):
        m.set("f_n", 1.0)
    assert any("f_n" in t and "cannot be set" in t for _, _, t, _ in m.errors())


def test_outputs_and_calculated_parameters_cannot_be_set(master):
    m = master().instantiate()
    for name in ["y_x", "duration"]:
        with pytest.raises(FMICallException):
            m.set(name, 1.0)
        m.slave.reset()


def test_unknown_value_reference_is_refused(master):
    m = master().start()
    with pytest.raises(FMICallException):
        m.slave.getReal([999])
    assert any("value reference 999" in t for _, _, t, _ in m.errors())


def test_wrong_type_value_reference_is_refused(master):
    m = master().start()
    with pytest.raises(FMICallException):
        m.slave.getReal([m.vr["shaper"]])


@pytest.mark.parametrize(
    "sequence, function",
    [
        (lambda s: s.doStep(0.0, 0.1), "fmi2DoStep"),
        (lambda s: s.exitInitializationMode(), "fmi2ExitInitializationMode"),
        (lambda s: s.terminate(), "fmi2Terminate"),
        (lambda s: s.getReal([0]), "fmi2GetReal"),
    ],
)
def test_illegal_call_before_initialization(master, sequence, function):
    m = master().instantiate()
    with pytest.raises(FMICallException):
        sequence(m.slave)
    assert any(function in t and "illegal call sequence" in t for _, _, t, _ in m.errors())


def test_error_state_allows_reset_and_the_instance_runs_again(master):
    m = master().start()
    with pytest.raises(FMICallException):
        m.slave.doStep(5.0, 0.1)  # wrong communication point
    assert any("currentCommunicationPoint = 5" in t for _, _, t, _ in m.errors())
    with pytest.raises(FMICallException):
        m.slave.doStep(0.0, 0.1)  # still in the error state
    m.slave.reset()
    m.slave.setupExperiment(startTime=0.0)
    m.slave.enterInitializationMode()
    m.slave.exitInitializationMode()
    m.set("u_x", 1.0)
    m.slave.doStep(0.0, 0.1)
    assert m.real("y_x") == pytest.approx(0.5)  # ZV: first impulse only


@pytest.mark.parametrize("h", [0.0, -0.1, NAN, INF])
def test_bad_step_size_is_refused(master, h):
    m = master().start()
    with pytest.raises(FMICallException):
        m.slave.doStep(0.0, h)
    assert any("communicationStepSize" in t for _, _, t, _ in m.errors())


def test_step_past_the_stop_time_is_refused(master):
    m = master().start(stop_time=1.0)
    m.slave.doStep(0.0, 1.0)
    with pytest.raises(FMICallException):
        m.slave.doStep(1.0, 0.1)


def test_wrong_guid_is_refused_at_instantiation(master):
    m = master()
    m.slave.guid = "{00000000-0000-0000-0000-000000000000}"
    with pytest.raises(Exception, match="Failed to instantiate"):
        m.instantiate()
    assert any("fmuGUID" in t for _, _, t, _ in m.messages)
    m.slave.guid = m.description.guid
    m.instantiate()  # so that the fixture can free it


def test_log_messages_carry_the_instance_name_and_category(master):
    m = master(instance_name="shaper-under-test").instantiate()
    with pytest.raises(FMICallException):
        m.set("f_n", -3.0)
    status, category, _, name = m.errors()[0]
    assert (status, category, name) == (3, "logStatusError", "shaper-under-test")


def test_debug_logging_traces_calls_and_refuses_unknown_categories(master):
    m = master().instantiate()
    m.slave.setDebugLogging(True, ["logCalls"])
    m.slave.setupExperiment(startTime=0.0)
    assert any(c == "logCalls" and "fmi2SetupExperiment" in t for _, c, t, _ in m.messages)
    with pytest.raises(FMICallException):
        m.slave.setDebugLogging(True, ["noSuchCategory"])
    assert any("noSuchCategory" in t for _, _, t, _ in m.errors())


@pytest.mark.parametrize(
    "parameters, names",
    [
        # ZV at 1e-6 Hz lasts 0.5 / 1e-6 = 5e5 s: at 1 ms steps 5e8 input pieces per axis.
        ({"shaper": ITEMS["ZV"], "f_n": 1e-6}, "f_n = 0.000001 Hz"),
        # Tracked ZVD reaches phase 1 / f_n_min = 1e4 s at f_n_min = 1e-4 Hz.
        ({"shaper": ITEMS["ZVD"], "track_frequency": True, "f_n_min": 1e-4}, "f_n_min = 0.0001 Hz"),
    ],
)
def test_a_shaper_longer_than_duration_max_is_refused_at_exit(master, parameters, names):
    # Each value is accepted as it is set (duration_max may still be raised); the design
    # is refused at fmi2ExitInitializationMode, naming what made it long and the limit.
    m = master().instantiate()
    m.slave.setupExperiment(startTime=0.0)
    m.slave.enterInitializationMode()
    for name, value in parameters.items():
        m.set(name, value)
    with pytest.raises(FMICallException):
        m.slave.exitInitializationMode()
    text = " ".join(t for _, _, t, _ in m.errors())
    assert names in text and "duration_max = 60 s" in text, text


def test_raising_duration_max_admits_a_long_design(master):
    # ZV at 0.01 Hz lasts 50 s (under the default 60 s); at 0.005 Hz 100 s, admitted with
    # duration_max = 120 s, and its duration reads 0.5 / 0.005 = 100 s.
    m = master().start({"shaper": ITEMS["ZV"], "f_n": 0.005, "duration_max": 120.0})
    assert m.real("duration") == pytest.approx(100.0, rel=1e-12)


def test_duration_max_must_be_positive(master):
    m = master().instantiate()
    with pytest.raises(FMICallException):
        m.set("duration_max", 0.0)
    assert any("duration_max" in t for _, _, t, _ in m.errors())
