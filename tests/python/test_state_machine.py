"""FMI 2.0 co-simulation state machine: every instance function called in every state, on
all three FMUs, through fmpy's raw function pointers so that the status itself is asserted.

TABLE is the standard's state table (FMI 2.0.4, section 4.2.4: the functions allowed per
state of a co-simulation slave) with the choices documented in src/fmi2/state_machine.rs:
fmi2Terminate is also accepted in the error state; fmi2CancelStep has no state to act in
(no step is ever pending). A call in a state the table does not allow returns fmi2Error,
logs a message naming the function (category logStatusError) and leaves the instance in
the error state. Where the call is allowed, its status is what the function itself answers:
the functions that are not provided (providesDirectionalDerivative="false",
maxOutputDerivativeOrder="0") return fmi2Error; the status functions return fmi2Discard
for a status kind that does not apply (every step completes synchronously).

Step failed is reached with the OverheadCrane only: force mode with f_x = 1e300 makes the
step overflow (fmi2Discard). After the table, the tests of what stays usable: fmi2Reset
from every state, fmi2SetFMUstate out of error and step failed, fmi2FreeInstance anywhere.
"""

from ctypes import byref, c_size_t

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    fmi2Boolean,
    fmi2Byte,
    fmi2DoStepStatus,
    fmi2False,
    fmi2FMUstate,
    fmi2Integer,
    fmi2LastSuccessfulTime,
    fmi2PendingStatus,
    fmi2Real,
    fmi2Status,
    fmi2String,
    fmi2Terminated,
    fmi2True,
    fmi2ValueReference,
)

from conftest import Master
from crane_reference import MODE

OK, DISCARD, ERROR = 0, 2, 3
ok, Di, Er = OK, DISCARD, ERROR  # short names for the table's cells

FMUS = ["InputShaper", "OverheadCrane", "MotionProfile"]
STATES = ["instantiated", "initialization mode", "step complete", "step failed", "terminated", "error"]
H = 0.01  # one step of this size is done to reach step complete

# function (row) x state (column)      inst init step fail term error
TABLE = {
    "fmi2SetDebugLogging":             (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi2SetupExperiment":             (ok,  Er,  Er,  Er,  Er,  Er),
    "fmi2EnterInitializationMode":     (ok,  Er,  Er,  Er,  Er,  Er),
    "fmi2ExitInitializationMode":      (Er,  ok,  Er,  Er,  Er,  Er),
    "fmi2Terminate":                   (Er,  Er,  ok,  ok,  Er,  ok),  # error: project choice
    "fmi2Reset":                       (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi2GetReal":                     (Er,  ok,  ok,  ok,  ok,  ok),
    "fmi2GetInteger":                  (Er,  ok,  ok,  ok,  ok,  ok),
    "fmi2GetBoolean":                  (Er,  ok,  ok,  ok,  ok,  ok),
    "fmi2GetString":                   (Er,  ok,  ok,  ok,  ok,  ok),  # nvr = 0
    "fmi2GetString nvr=1":             (Er,  Er,  Er,  Er,  Er,  Er),  # no String variables
    "fmi2SetReal":                     (ok,  ok,  ok,  Er,  Er,  Er),
    "fmi2SetInteger":                  (ok,  ok,  ok,  Er,  Er,  Er),
    "fmi2SetBoolean":                  (ok,  ok,  ok,  Er,  Er,  Er),
    "fmi2SetString":                   (ok,  ok,  ok,  Er,  Er,  Er),  # nvr = 0
    "fmi2SetString nvr=1":             (Er,  Er,  Er,  Er,  Er,  Er),  # no String variables
    "fmi2GetFMUstate":                 (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi2SetFMUstate":                 (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi2FreeFMUstate":                (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi2SerializedFMUstateSize":      (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi2SerializeFMUstate":           (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi2DeSerializeFMUstate":         (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi2GetDirectionalDerivative":    (Er,  Er,  Er,  Er,  Er,  Er),  # not provided
    "fmi2SetRealInputDerivatives":     (ok,  ok,  ok,  Er,  Er,  Er),
    "fmi2GetRealOutputDerivatives":    (Er,  Er,  ok,  ok,  ok,  ok),
    "fmi2DoStep":                      (Er,  Er,  ok,  Er,  Er,  Er),
    "fmi2CancelStep":                  (Er,  Er,  Er,  Er,  Er,  Er),  # never a pending step
    "fmi2GetStatus":                   (Er,  Er,  Di,  Di,  Di,  Er),  # fmi2DoStepStatus
    "fmi2GetRealStatus":               (Er,  Er,  ok,  ok,  ok,  Er),  # fmi2LastSuccessfulTime
    "fmi2GetIntegerStatus":            (Er,  Er,  Di,  Di,  Di,  Er),  # FMI 2.0 defines no kind
    "fmi2GetBooleanStatus":            (Er,  Er,  ok,  ok,  ok,  Er),  # fmi2Terminated
    "fmi2GetStringStatus":             (Er,  Er,  Di,  Di,  Di,  Er),  # fmi2PendingStatus
}  # fmt: skip
# MotionProfile has no inputs and declares canInterpolateInputs="false"; OverheadCrane gives
# no output derivatives (maxOutputDerivativeOrder="0").
EXCEPTIONS = {
    ("MotionProfile", "fmi2SetRealInputDerivatives"): (Er,) * 6,
    ("OverheadCrane", "fmi2GetRealOutputDerivatives"): (Er,) * 6,
}


def expected(fmu, call, state):
    return EXCEPTIONS.get((fmu, call), TABLE[call])[STATES.index(state)]


@pytest.fixture(scope="module")
def masters():
    """One Master (one loaded library) per FMU; each test instantiates its own component."""
    made = {name: Master(name) for name in FMUS}
    yield made
    for m in made.values():
        m.close()


@pytest.fixture
def instance(masters):
    """A factory: a fresh instance of an FMU, brought into a state; freed after the test."""
    used = []

    def make(fmu, state):
        m = masters[fmu]
        used.append(m)
        m.messages.clear()
        enter(m, state)
        m.messages.clear()
        return m

    yield make
    for m in used:
        m.slave._functions["fmi2FreeInstance"](m.slave.component)
        m.slave.component = None


def enter(m, state):
    """Bring a new instance of `m` into `state` by the ordinary calls."""
    m.instantiate()
    if state == "instantiated":
        return
    m.slave.setupExperiment(startTime=0.0)
    m.slave.enterInitializationMode()
    if state == "initialization mode":
        return
    if state == "step failed":  # force mode with a huge force: the step overflows
        m.set("mode", MODE["force"])
        m.slave.exitInitializationMode()
        m.set("f_x", 1e300)
        with pytest.raises(FMICallException) as e:
            m.slave.doStep(0.0, H)
        assert e.value.status == DISCARD
        return
    m.slave.exitInitializationMode()
    m.slave.doStep(0.0, H)
    if state == "terminated":
        m.slave.terminate()
    elif state == "error":
        with pytest.raises(FMICallException):
            m.slave.doStep(1.0, H)  # not the FMU's time


def raw(m):
    """call(name, *args): the status of fmi2<name>(component, *args), never raising."""
    return lambda name, *args: m.slave._functions[name](m.slave.component, *args)


def first(m, base, causality=None):
    """Array and count of the value reference of the first variable of `base` type (and
    `causality`), or an empty selection when there is none."""
    types = {"Integer": ("Integer", "Enumeration")}.get(base, (base,))
    vrs = [
        v.valueReference
        for v in m.description.modelVariables
        if v.type in types and causality in (None, v.causality)
    ][:1]
    return (fmi2ValueReference * 1)(*vrs), len(vrs)


def snapshot(call):
    """An FMU state of the instance and its serialization, taken with calls that must pass."""
    state, size = fmi2FMUstate(), c_size_t()
    assert call("fmi2GetFMUstate", byref(state)) == OK
    assert call("fmi2SerializedFMUstateSize", state, byref(size)) == OK
    data = (fmi2Byte * size.value)()
    assert call("fmi2SerializeFMUstate", state, data, size) == OK
    return state, data


def invoke(m, label):
    """Call the function of the table's row `label` on `m` and return its status."""
    call = raw(m)
    name = label.split()[0]
    kind = name[4:]
    if kind == "SetDebugLogging":
        return call(name, fmi2False, 0, None)
    if kind == "SetupExperiment":
        return call(name, fmi2False, 0.0, 0.0, fmi2False, 0.0)
    if kind in ("EnterInitializationMode", "ExitInitializationMode", "Terminate", "Reset", "CancelStep"):
        return call(name)
    base = kind[3:]
    if base in ("Real", "Integer", "Boolean"):
        # Set*: an input (value 0, its start value), settable wherever Set* is allowed.
        vr, n = first(m, base, "input" if kind.startswith("Set") else None)
        values = ({"Real": fmi2Real, "Integer": fmi2Integer, "Boolean": fmi2Boolean}[base] * 1)()
        return call(name, vr, n, values)
    if kind in ("GetString", "SetString"):
        n = 1 if label.endswith("nvr=1") else 0
        return call(name, (fmi2ValueReference * 1)(0), n, (fmi2String * 1)())
    if kind == "GetFMUstate":
        state = fmi2FMUstate()
        status = call(name, byref(state))
        call("fmi2FreeFMUstate", byref(state))
        return status
    if kind in ("SetFMUstate", "FreeFMUstate", "SerializedFMUstateSize", "SerializeFMUstate", "DeSerializeFMUstate"):
        state, data = snapshot(call)
        size, restored = c_size_t(), fmi2FMUstate()
        status = {
            "SetFMUstate": lambda: call(name, state),
            "FreeFMUstate": lambda: call(name, byref(state)),
            "SerializedFMUstateSize": lambda: call(name, state, byref(size)),
            "SerializeFMUstate": lambda: call(name, state, data, len(data)),
            "DeSerializeFMUstate": lambda: call(name, data, len(data), byref(restored)),
        }[kind]()
        call("fmi2FreeFMUstate", byref(state))
        call("fmi2FreeFMUstate", byref(restored))
        return status
    real = (fmi2Real * 1)()
    if kind == "GetDirectionalDerivative":
        vr, n = first(m, "Real")
        return call(name, vr, n, vr, n, real, real)
    if kind in ("SetRealInputDerivatives", "GetRealOutputDerivatives"):
        vr, n = first(m, "Real", "input" if kind.startswith("Set") else "output")
        return call(name, vr, n, (fmi2Integer * 1)(1), real)
    if kind == "DoStep":
        return call(name, H, H, fmi2True)
    status_kinds = {
        "GetStatus": (fmi2DoStepStatus, fmi2Status),
        "GetRealStatus": (fmi2LastSuccessfulTime, fmi2Real),
        "GetIntegerStatus": (fmi2DoStepStatus, fmi2Integer),
        "GetBooleanStatus": (fmi2Terminated, fmi2Boolean),
        "GetStringStatus": (fmi2PendingStatus, fmi2String),
    }
    status_kind, ctype = status_kinds[kind]
    return call(name, status_kind, byref(ctype()))


def in_error_state(m):
    """Whether the instance is in the error state: its refusal of a step says so."""
    m.messages.clear()
    raw(m)("fmi2DoStep", H, H, fmi2True)
    return any("in state error" in text for _, _, text, _ in m.errors())


# Only the crane's step can fail (a force that overflows its state).
REACHABLE = [(fmu, state) for fmu in FMUS for state in STATES if state != "step failed" or fmu == "OverheadCrane"]
CASES = [
    pytest.param(fmu, state, label, id=f"{fmu}-{state.replace(' ', '_')}-{label.replace(' ', '_')}")
    for fmu, state in REACHABLE
    for label in TABLE
]


@pytest.mark.parametrize("fmu, state, label", CASES)
def test_every_function_in_every_state_returns_the_prescribed_status(instance, fmu, state, label):
    m = instance(fmu, state)
    want = expected(fmu, label, state)
    assert invoke(m, label) == want
    if want == ERROR:
        name = label.split()[0]
        assert any(c == "logStatusError" and name in t for _, c, t, _ in m.errors()), m.messages
        assert in_error_state(m)
    else:
        assert m.errors() == []


@pytest.mark.parametrize("fmu, state", REACHABLE)
def test_reset_from_any_state_gives_an_instance_that_runs(instance, fmu, state):
    m = instance(fmu, state)
    m.slave.reset()
    m.slave.setupExperiment(startTime=0.0)
    m.slave.enterInitializationMode()
    m.slave.exitInitializationMode()
    m.slave.doStep(0.0, H)
    assert m.slave.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(H)
    assert m.errors() == []


@pytest.mark.parametrize("fmu", FMUS)
def test_set_fmu_state_leaves_the_error_state(instance, fmu):
    m = instance(fmu, "step complete")
    state = m.slave.getFMUstate()
    with pytest.raises(FMICallException):
        m.slave.doStep(0.0, H)  # the FMU is at t = H: error
    m.slave.setFMUstate(state)
    m.slave.freeFMUstate(state)
    m.slave.doStep(H, H)
    assert m.slave.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(2 * H)


def test_set_fmu_state_leaves_the_step_failed_state(instance):
    m = instance("OverheadCrane", "initialization mode")
    m.set("mode", MODE["force"])
    m.slave.exitInitializationMode()
    state = m.slave.getFMUstate()
    m.set("f_x", 1e300)
    with pytest.raises(FMICallException):
        m.slave.doStep(0.0, H)
    m.slave.setFMUstate(state)
    m.slave.freeFMUstate(state)
    m.slave.doStep(0.0, H)
    assert m.errors() == []


@pytest.mark.parametrize("fmu, state", REACHABLE)
def test_free_instance_in_any_state(masters, fmu, state):
    m = masters[fmu]
    enter(m, state)
    m.messages.clear()
    m.slave._functions["fmi2FreeInstance"](m.slave.component)
    m.slave.component = None
    assert m.errors() == []
