"""Model Exchange (FMI 2.0 and 3.0): OverheadCrane and MotionProfile inside the importer's
solver.

fmpy's simulate_fmu(fmi_type="ModelExchange") with its CVode (variable order, variable
step) and Euler (fixed step) solvers runs the crane and the profile, in both FMI
versions; the results are held against the co-simulation interface of the same FMU (its
own Dormand-Prince at rtol 1e-10 for the crane, the closed form for the profile), against
conservation laws, and against the closed-form times of the events. Then the ME state
machine, every function in every state, as for co-simulation in test_state_machine.py
(FMI 2.0.4, section 3.2.3; FMI 3.0, section 3.3).
"""

import shutil
from ctypes import POINTER, byref, c_bool, c_double, c_int, c_size_t, c_uint, c_void_p

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Model
from fmpy.fmi2 import fmi2Boolean, fmi2Byte, fmi2EventInfo, fmi2FMUstate, fmi2Integer, fmi2Real, fmi2ValueReference

from conftest import Master, fmu_path
from crane_reference import MODE, TABLE_1

OK, ERROR = 0, 3
ok, Er = OK, ERROR

CRANE, PROFILE = str(fmu_path("OverheadCrane")), str(fmu_path("MotionProfile"))
FMI3 = fmu_path("OverheadCrane").parent / "fmi3"
# Each FMU in both versions: the same model code behind both APIs.
VERSIONS = {
    "2.0": {"crane": CRANE, "profile": PROFILE},
    "3.0": {"crane": str(FMI3 / "OverheadCrane.fmu"), "profile": str(FMI3 / "MotionProfile.fmu")},
}
# A free swing in force mode (no drive force): 0.1 rad in x and 0.05 rad in y.
SWING = {"mode": MODE["force"], "theta_x_0": 0.1, "theta_y_0": 0.05}
# The CS reference: the crane's own Dormand-Prince, tighter than any ME solver below.
TIGHT = {"rtol": 1e-10, "atol": 1e-12}
# A hook on rigging: the two-mode plant (second mode 1.93 Hz at l = 2.5 m).
RIGGING = {"m_hook": 700.0, "l_rigging": 1.5}
OUTPUTS = ["x", "y", "theta_x", "theta_y", "phi_x", "phi_y", "v_x", "E", "l_rope"]


def me(fmu, solver="CVode", **kwargs):
    return simulate_fmu(fmu, fmi_type="ModelExchange", solver=solver, **kwargs)


def cs(fmu, **kwargs):
    return simulate_fmu(fmu, fmi_type="CoSimulation", **kwargs)


def final(result, names):
    return np.array([result[n][-1] for n in names])


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("rigging", [{}, RIGGING], ids=["pendulum", "two-mode"])
def test_cvode_runs_the_crane_as_its_own_integrator_does(rigging, version):
    # 10 s of free swing: CVode at rtol 1e-9 against the crane's Dormand-Prince at 1e-10.
    # Both integrate the same right-hand side, so the states agree to the solvers'
    # tolerances (1e-6 in angle over 10 s, about 30 periods of the second mode).
    start = SWING | rigging
    crane = VERSIONS[version]["crane"]
    a = me(crane, stop_time=10, relative_tolerance=1e-9, start_values=start, output=OUTPUTS)
    b = cs(crane, stop_time=10, output_interval=0.01, start_values=start | TIGHT, output=OUTPUTS)
    assert a["time"][-1] == pytest.approx(10.0)
    assert np.abs(final(a, OUTPUTS[:7]) - final(b, OUTPUTS[:7])).max() < 1e-6
    # Energy is conserved (no drive force, fixed rope): to CVode's tolerance.
    assert np.ptp(a["E"]) < 1e-7 * abs(a["E"][0])
    if rigging:
        assert np.ptp(a["phi_x"] - a["theta_x"]) > 1e-3, "the rigging swings on its own"
    else:
        # Without rigging the solver integrates the rigging's states as copies of the
        # rope's (their derivatives are the rope's): they stay equal to rounding.
        assert np.abs(a["phi_x"] - a["theta_x"]).max() < 1e-12


def test_euler_converges_to_the_crane_at_first_order():
    # Forward Euler's global error is O(h): a tenth of the step gives about a tenth of the
    # error at t = 2 s against the CS reference (ratio 10, between 7 and 13 allowed), which
    # holds only if the derivatives are the crane's right-hand side. (fmpy's Euler takes
    # one step per output interval.)
    start = SWING | {"theta_y_0": 0.0}
    reference = cs(CRANE, stop_time=2, output_interval=0.01, start_values=start | TIGHT, output=["theta_x"])
    errors = []
    for h in (1e-3, 1e-4):
        r = me(CRANE, solver="Euler", step_size=h, stop_time=2, output_interval=h, start_values=start, output=["theta_x"])
        assert r["time"][-1] == pytest.approx(2.0)
        errors.append(abs(r["theta_x"][-1] - reference["theta_x"][-1]))
    assert 7 < errors[0] / errors[1] < 13, errors
    assert errors[1] < 1e-3


def test_the_pd_drive_moves_the_crane_as_in_co_simulation():
    # Position mode, a 1 m step of x_ref at t = 0: the PD loop (w_c = 5 sqrt(g/l)) pulls the
    # girder to 1 m and excites the swing; ME and CS agree on the move to 1e-6.
    signal = np.array([(0.0, 1.0, 0.5)], dtype=[("time", float), ("x_ref", float), ("y_ref", float)])
    names = ["x", "y", "theta_x", "theta_y", "F_x"]
    a = me(CRANE, stop_time=5, relative_tolerance=1e-10, input=signal, output=names)
    b = cs(CRANE, stop_time=5, output_interval=0.01, input=signal, start_values=TIGHT, output=names)
    # The girder is near its reference, the swing (about 1 degree) still pulling it.
    assert a["x"][-1] == pytest.approx(1.0, abs=0.05) and a["y"][-1] == pytest.approx(0.5, abs=0.05)
    assert np.abs(final(a, names[:4]) - final(b, names[:4])).max() < 1e-6
    assert a["theta_x"].min() < -0.01, "the step swings the payload"


@pytest.mark.parametrize("version", VERSIONS)
def test_hoisting_integrates_the_rope_and_stops_at_its_limit(version):
    # l_dot = -0.2 m/s from l = 2.5 m reaches l_min = 2.0 m at t = 2.5 s exactly: the
    # event indicator l_rope - l_min crosses zero there, the FMU asks to terminate and
    # says why (logEvents), and fmpy ends the run at the event.
    signal = np.array([(0.0, -0.2)], dtype=[("time", float), ("l_dot", float)])
    messages = []
    # (FMI 3.0 logs nothing unless loggingOn, as its standard says.)
    r = me(VERSIONS[version]["crane"], stop_time=10, start_values={"l_min": 2.0}, input=signal,
           output=["l_rope"], logger=lambda *args: messages.append(args[-1].decode()),
           debug_logging=version == "3.0")
    assert r["time"][-1] == pytest.approx(2.5, abs=1e-6)
    assert r["l_rope"][-1] == pytest.approx(2.0, abs=1e-6)
    # Before the limit the rope length is l + the integral of l_dot.
    assert np.allclose(r["l_rope"], 2.5 - 0.2 * r["time"], atol=1e-9)
    assert any("the rope reached l_min = 2 m" in m for m in messages), messages


def test_the_rope_acceleration_input_changes_the_tension_as_newton_says():
    # Hanging at rest and paying out at l'' = 1 m/s^2: T = m (g - l''), the rope unloads.
    m = Master("OverheadCrane", model_exchange=True)
    try:
        m.instantiate()
        m.slave.setupExperiment(startTime=0.0)
        m.slave.enterInitializationMode()
        m.set("l_ddot", 1.0)
        m.slave.exitInitializationMode()
        assert m.real("T_rope") == pytest.approx(TABLE_1["m"] * (TABLE_1["g"] - 1.0), rel=1e-12)
    finally:
        m.close()


@pytest.mark.parametrize("version", VERSIONS)
def test_the_profile_corners_are_time_events_and_the_references_are_the_closed_form(version):
    # The paper's move (x 8 m, y 4 m, v_max 0.525 m/s, a_max 0.105 m/s^2, from t = 0): the
    # ramps last v_max / a_max = 5 s, and each axis cruises (d - v_max^2 / a_max) / v_max.
    # With record_events every event is a sample; the output grid (0.45 s) has none of
    # the corners, so the events put them there.
    profile = VERSIONS[version]["profile"]
    r = me(profile, stop_time=30, output_interval=0.45, record_events=True, output=["x_ref", "v_x_ref", "y_ref", "done"])
    v, a = 0.525, 0.105
    ramp = v / a
    corners = [ramp]
    for d in (8.0, 4.0):
        cruise = (d - v * v / a) / v
        corners += [ramp + cruise, 2 * ramp + cruise]
    times = r["time"]
    for c in corners:
        assert np.isclose(times, c, rtol=0, atol=1e-12).any(), f"no event at t = {c}"
    b = cs(profile, stop_time=30, output_interval=0.45, output=["x_ref", "v_x_ref", "y_ref"])
    regular = np.isin(times, b["time"])
    # Away from the events the samples are the CS samples (the same closed form).
    for name in ["x_ref", "v_x_ref", "y_ref"]:
        at = {t: v for t, v in zip(b["time"], b[name])}
        assert all(v == at[t] for t, v in zip(times[regular], r[name][regular]) if t not in corners), name
    assert r["x_ref"][-1] == 8.0 and r["done"][-1]


def test_input_shaper_is_co_simulation_only():
    m = Master("InputShaper", model_exchange=True)
    try:
        with pytest.raises(Exception):
            m.instantiate()
        assert any("co-simulation FMU only" in text for _, _, text, _ in m.messages), m.messages
    finally:
        m.slave.freeLibrary()


def test_the_profile_refuses_the_cruise_extension_in_model_exchange(model):
    m = model("MotionProfile")
    m.instantiate()
    m.slave.setupExperiment(startTime=0.0)
    m.slave.enterInitializationMode()
    m.set("extend_cruise", True)
    with pytest.raises(FMICallException):
        m.slave.exitInitializationMode()
    assert any("extend_cruise = true is not allowed in Model Exchange" in t for _, _, t, _ in m.errors())


# ---- The instance, call by call ----------------------------------------------------------

NX = {"OverheadCrane": 13, "MotionProfile": 0}
NZ = {"OverheadCrane": 2, "MotionProfile": 0}


@pytest.fixture
def model():
    """A factory of ME Masters, freed after the test."""
    made = []

    def make(name):
        m = Master(name, model_exchange=True)
        made.append(m)
        return m

    yield make
    for m in made:
        m.close()


def enter(m, state):
    """Bring a new ME instance of `m` into `state` by the ordinary calls."""
    m.instantiate()
    if state == "instantiated":
        return
    m.slave.setupExperiment(startTime=0.0)
    m.slave.enterInitializationMode()
    if state == "initialization mode":
        return
    m.slave.exitInitializationMode()
    if state == "event mode":
        return
    if state == "error":
        with pytest.raises(FMICallException):
            m.slave.setTime(float("nan"))
        return
    m.slave.newDiscreteStates()
    m.slave.enterContinuousTimeMode()
    if state == "terminated":
        m.slave.terminate()


def arrays(name):
    return (fmi2Real * max(NX[name], 1))(), (fmi2Real * max(NZ[name], 1))()


# The co-simulation functions, which fmpy's FMU2Model does not load: their C arguments.
VR_ORDER_VALUE = [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int), POINTER(c_double)]
CO_SIMULATION = {
    "fmi2DoStep": [c_void_p, c_double, c_double, c_int],
    "fmi2SetRealInputDerivatives": VR_ORDER_VALUE,
    "fmi2GetRealOutputDerivatives": VR_ORDER_VALUE,
    "fmi2GetRealStatus": [c_void_p, c_int, POINTER(c_double)],
}


def function(m, name):
    """fmi2<name> of the library: fmpy's wrapper where it has one, else the raw symbol
    with its C signature, returning the status."""
    if name in m.slave._functions:
        return m.slave._functions[name]
    f = getattr(m.slave.dll, name)
    f.argtypes, f.restype = CO_SIMULATION[name], c_uint
    return f


def invoke(m, name, label):
    call = lambda f, *args: function(m, f)(m.slave.component, *args)  # noqa: E731
    x, z = arrays(name)
    nx, nz = NX[name], NZ[name]
    flag, other = fmi2Boolean(), fmi2Boolean()
    first_input = next(v.valueReference for v in m.description.modelVariables if v.causality == "input")
    first_real = (fmi2ValueReference * 1)(first_input)
    calls = {
        "fmi2SetupExperiment": lambda: call(label, 0, 0.0, 0.0, 0, 0.0),
        "fmi2EnterInitializationMode": lambda: call(label),
        "fmi2ExitInitializationMode": lambda: call(label),
        "fmi2Terminate": lambda: call(label),
        "fmi2Reset": lambda: call(label),
        "fmi2GetReal": lambda: call(label, first_real, 1, (fmi2Real * 1)()),
        "fmi2SetReal": lambda: call(label, first_real, 1, (fmi2Real * 1)(0.0)),
        "fmi2EnterEventMode": lambda: call(label),
        "fmi2NewDiscreteStates": lambda: call(label, byref(fmi2EventInfo())),
        "fmi2EnterContinuousTimeMode": lambda: call(label),
        "fmi2CompletedIntegratorStep": lambda: call(label, 1, byref(flag), byref(other)),
        "fmi2SetTime": lambda: call(label, 0.0),
        # The states as they are (zeros where they cannot be read yet).
        "fmi2SetContinuousStates": lambda: (call("fmi2GetContinuousStates", x, nx), call(label, x, nx))[1],
        "fmi2GetContinuousStates": lambda: call(label, x, nx),
        "fmi2GetEventIndicators": lambda: call(label, z, nz),
        "fmi2GetDerivatives": lambda: call(label, x, nx),
        "fmi2GetNominalsOfContinuousStates": lambda: call(label, x, nx),
        "fmi2DoStep": lambda: call(label, 0.0, 0.1, 1),
        "fmi2SetRealInputDerivatives": lambda: call(label, first_real, 1, (fmi2Integer * 1)(1), (fmi2Real * 1)()),
        "fmi2GetRealOutputDerivatives": lambda: call(label, first_real, 1, (fmi2Integer * 1)(1), (fmi2Real * 1)()),
        "fmi2GetRealStatus": lambda: call(label, 2, byref(fmi2Real())),
    }
    if label == "fmi2GetFMUstate":
        state = fmi2FMUstate()
        status = call(label, byref(state))
        call("fmi2FreeFMUstate", byref(state))
        return status
    if label == "fmi2DeSerializeFMUstate":
        state, size = fmi2FMUstate(), c_size_t()
        assert call("fmi2GetFMUstate", byref(state)) == OK
        assert call("fmi2SerializedFMUstateSize", state, byref(size)) == OK
        data = (fmi2Byte * size.value)()
        assert call("fmi2SerializeFMUstate", state, data, size) == OK
        restored = fmi2FMUstate()
        status = call(label, data, size, byref(restored))
        for s in (state, restored):
            call("fmi2FreeFMUstate", byref(s))
        return status
    return calls[label]()


STATES = ["instantiated", "initialization mode", "event mode", "continuous-time mode", "terminated", "error"]
# FMI 2.0.4 section 3.2.3, with the project's choices: fmi2Terminate is also accepted in
# the error state, and the co-simulation functions are refused in a Model Exchange
# instance in every state.
# function (row) x state (column)            inst init event cont term error
TABLE = {
    "fmi2SetupExperiment":                   (ok,  Er,  Er,  Er,  Er,  Er),
    "fmi2EnterInitializationMode":           (ok,  Er,  Er,  Er,  Er,  Er),
    "fmi2ExitInitializationMode":            (Er,  ok,  Er,  Er,  Er,  Er),
    "fmi2Terminate":                         (Er,  Er,  ok,  ok,  Er,  ok),
    "fmi2Reset":                             (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi2GetReal":                           (Er,  ok,  ok,  ok,  ok,  ok),
    "fmi2SetReal":                           (ok,  ok,  ok,  ok,  Er,  Er),  # an input
    "fmi2GetFMUstate":                       (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi2DeSerializeFMUstate":               (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi2EnterEventMode":                    (Er,  Er,  ok,  ok,  Er,  Er),
    "fmi2NewDiscreteStates":                 (Er,  Er,  ok,  Er,  Er,  Er),
    "fmi2EnterContinuousTimeMode":           (Er,  Er,  ok,  Er,  Er,  Er),
    "fmi2CompletedIntegratorStep":           (Er,  Er,  Er,  ok,  Er,  Er),
    "fmi2SetTime":                           (Er,  Er,  ok,  ok,  Er,  Er),
    "fmi2SetContinuousStates":               (Er,  Er,  Er,  ok,  Er,  Er),
    "fmi2GetContinuousStates":               (Er,  ok,  ok,  ok,  ok,  ok),
    "fmi2GetEventIndicators":                (Er,  ok,  ok,  ok,  ok,  ok),
    "fmi2GetDerivatives":                    (Er,  Er,  ok,  ok,  ok,  ok),
    "fmi2GetNominalsOfContinuousStates":     (ok,  Er,  ok,  ok,  ok,  ok),
    "fmi2DoStep":                            (Er,  Er,  Er,  Er,  Er,  Er),
    "fmi2SetRealInputDerivatives":           (Er,  Er,  Er,  Er,  Er,  Er),
    "fmi2GetRealOutputDerivatives":          (Er,  Er,  Er,  Er,  Er,  Er),
    "fmi2GetRealStatus":                     (Er,  Er,  Er,  Er,  Er,  Er),
}  # fmt: skip


@pytest.mark.parametrize("state", STATES)
@pytest.mark.parametrize("label", TABLE)
@pytest.mark.parametrize("name", ["OverheadCrane", "MotionProfile"])
def test_every_function_in_every_state_returns_the_prescribed_status(model, name, label, state):
    m = model(name)
    enter(m, state)
    m.messages.clear()
    want = TABLE[label][STATES.index(state)]
    assert invoke(m, name, label) == want
    if want == ERROR:
        assert any(c == "logStatusError" and label in t for _, c, t, _ in m.errors()), m.messages
    else:
        assert m.errors() == []


def running(model, name="OverheadCrane", start=None):
    """An ME instance in continuous-time mode."""
    m = model(name)
    m.instantiate()
    m.slave.setupExperiment(startTime=0.0)
    m.slave.enterInitializationMode()
    for key, value in (start or {}).items():
        m.set(key, value)
    m.slave.exitInitializationMode()
    m.slave.newDiscreteStates()
    m.slave.enterContinuousTimeMode()
    return m


def test_the_derivative_outputs_are_the_derivatives_the_solver_gets(model):
    # At any state the solver sets, the der(...) outputs (and v_x, omega_x ...) read by
    # fmi2GetReal are the vector fmi2GetDerivatives returns, bit for bit.
    m = running(model, start=SWING | RIGGING)
    x = (fmi2Real * 13)()
    m.slave.getContinuousStates(x, 13)
    rng = np.random.default_rng(7)
    for _ in range(20):
        values = list(x)[:8] + [2.0 + rng.random()] + list(rng.normal(0, 0.2, 4))
        values[:8] = rng.normal(0, 0.2, 8)
        m.slave.setContinuousStates((fmi2Real * 13)(*values), 13)
        dx = (fmi2Real * 13)()
        m.slave.getDerivatives(dx, 13)
        derivatives = [u.variable.valueReference for u in m.description.derivatives]
        assert m.slave.getReal(derivatives) == list(dx)
        states = [u.variable.derivative.valueReference for u in m.description.derivatives]
        assert m.slave.getReal(states) == values


def test_bad_states_and_times_are_refused_by_name(model):
    m = running(model)
    x = (fmi2Real * 13)()
    m.slave.getContinuousStates(x, 13)
    before = list(x)
    x[8] = float("nan")
    with pytest.raises(FMICallException):
        m.slave.setContinuousStates(x, 13)
    assert any("x[8] (l_rope) = NaN is not allowed" in t for _, _, t, _ in m.errors()), m.messages
    # The refused call took none of the states (read in the error state it left).
    after = (fmi2Real * 13)()
    m.slave.getContinuousStates(after, 13)
    assert list(after) == before
    m = running(model)
    with pytest.raises(FMICallException):
        m.slave.getDerivatives((fmi2Real * 12)(), 12)
    assert any("12 derivatives asked for; OverheadCrane has 13" in t for _, _, t, _ in m.errors())
    m = running(model)
    with pytest.raises(FMICallException):
        m.slave.setTime(float("inf"))
    assert any("time = inf is not allowed" in t for _, _, t, _ in m.errors())


def test_a_co_simulation_state_is_refused_by_a_model_exchange_instance(model, master):
    cs_instance = master("OverheadCrane").start()
    data = cs_instance.slave.serializeFMUstate(cs_instance.slave.getFMUstate())
    m = running(model)
    with pytest.raises(FMICallException):
        m.slave.deSerializeFMUstate(data)
    assert any("a state of an instance for CoSimulation; this instance is for ModelExchange" in t for _, _, t, _ in m.errors()), m.messages


@pytest.mark.parametrize("label", ["fmi2GetContinuousStates", "fmi2GetEventIndicators", "fmi2GetDerivatives", "fmi2GetNominalsOfContinuousStates"])
@pytest.mark.parametrize("state", ["instantiated", "initialization mode", "step complete", "terminated"])
def test_model_exchange_functions_are_refused_in_a_co_simulation_instance(master, state, label):
    # Their ME states include terminated and error (and instantiated or initialization
    # mode), which a co-simulation instance shares; the instance type refuses them there.
    m = master("OverheadCrane").instantiate()
    if state != "instantiated":
        m.slave.setupExperiment(startTime=0.0)
        m.slave.enterInitializationMode()
    if state in ("step complete", "terminated"):
        m.slave.exitInitializationMode()
    if state == "terminated":
        m.slave.terminate()
    f = getattr(m.slave.dll, label)
    f.argtypes, f.restype = [c_void_p, POINTER(c_double), c_size_t], c_uint
    n = 2 if label == "fmi2GetEventIndicators" else 13
    assert f(m.slave.component, (c_double * n)(), n) == ERROR
    reasons = ("a Model Exchange function, not allowed in an instance for co-simulation", "illegal call sequence")
    assert any(label in t and any(r in t for r in reasons) for _, _, t, _ in m.errors()), m.messages


def test_the_co_simulation_checks_hold_for_model_exchange(model):
    # A bad parameter is refused where it is set, naming it, the value and the range; a
    # wrong GUID gives no instance.
    m = model("OverheadCrane")
    m.instantiate()
    with pytest.raises(FMICallException):
        m.set("m", -1.0)
    assert any("m = -1 is not allowed" in t for _, _, t, _ in m.errors()), m.messages
    other = model("OverheadCrane")
    other.slave.guid = "{00000000-0000-0000-0000-000000000000}"
    with pytest.raises(Exception):
        other.instantiate()
    assert any("does not match OverheadCrane's GUID" in t for _, _, t, _ in other.messages), other.messages
    other.slave.component = None


# ---- FMI 3.0 -----------------------------------------------------------------------------


class Model3:
    """One FMI 3.0 Model Exchange instance through fmpy's FMU3Model, logging on, its
    messages collected."""

    def __init__(self, name):
        path = FMI3 / f"{name}.fmu"
        self.md = read_model_description(str(path))
        self.directory = extract(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = []
        self.fmu = FMU3Model(
            guid=self.md.guid,
            unzipDirectory=self.directory,
            modelIdentifier=(self.md.modelExchange or self.md.coSimulation).modelIdentifier,
            instanceName="me3",
        )

    def instantiate(self):
        self.fmu.instantiate(loggingOn=True, logMessage=lambda env, status, category, message: self.messages.append((status, message.decode())))

    def errors(self):
        return [m for status, m in self.messages if status >= ERROR]

    def close(self):
        if self.fmu.component:
            self.fmu.freeInstance()
        else:
            self.fmu.freeLibrary()
        shutil.rmtree(self.directory, ignore_errors=True)


@pytest.fixture
def model3():
    made = []

    def make(name="OverheadCrane"):
        made.append(Model3(name))
        return made[-1]

    yield make
    for m in made:
        m.close()


def enter3(m, state):
    m.instantiate()
    if state == "instantiated":
        return
    m.fmu.enterInitializationMode(startTime=0.0)
    if state == "initialization mode":
        return
    m.fmu.exitInitializationMode()
    if state == "event mode":
        return
    if state == "error":
        with pytest.raises(FMICallException):
            m.fmu.setTime(float("nan"))
        return
    m.fmu.updateDiscreteStates()
    m.fmu.enterContinuousTimeMode()
    if state == "terminated":
        m.fmu.terminate()


# The co-simulation functions that FMU3Model does not load: their C arguments.
CO_SIMULATION_3 = {
    "fmi3DoStep": [c_void_p, c_double, c_double, c_bool, POINTER(c_bool), POINTER(c_bool), POINTER(c_bool), POINTER(c_double)],
    "fmi3GetOutputDerivatives": [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int), POINTER(c_double), c_size_t],
}


def invoke3(m, label):
    f = m.fmu._functions.get(label)
    if f is None:
        f = getattr(m.fmu.dll, label)
        f.argtypes, f.restype = CO_SIMULATION_3[label], c_uint
    c = m.fmu.component
    x, n = (c_double * 13)(), c_size_t()
    flags = [c_bool() for _ in range(5)]
    theta = (c_uint * 1)(m.vr["theta_x"])
    if label in ("fmi3ExitInitializationMode", "fmi3EnterEventMode", "fmi3EnterContinuousTimeMode", "fmi3Terminate"):
        return f(c)
    if label == "fmi3EnterInitializationMode":
        return f(c, False, 0.0, 0.0, False, 0.0)
    if label == "fmi3UpdateDiscreteStates":
        return f(c, *map(byref, flags), byref(c_double()))
    if label == "fmi3CompletedIntegratorStep":
        return f(c, True, byref(flags[0]), byref(flags[1]))
    if label == "fmi3SetTime":
        return f(c, 0.0)
    if label == "fmi3SetContinuousStates":
        m.fmu._functions["fmi3GetContinuousStates"](c, x, 13)  # the states as they are
        return f(c, x, 13)
    if label in ("fmi3GetContinuousStates", "fmi3GetContinuousStateDerivatives", "fmi3GetNominalsOfContinuousStates"):
        return f(c, x, 13)
    if label == "fmi3GetEventIndicators":
        return f(c, x, 2)
    if label.startswith("fmi3GetNumberOf"):
        status = f(c, byref(n))
        assert status != OK or n.value == (13 if "Continuous" in label else 2)
        return status
    if label == "fmi3GetFloat64":
        return f(c, theta, 1, x, 1)
    if label == "fmi3DoStep":
        return f(c, 0.0, 0.1, True, *map(byref, flags[:3]), byref(c_double()))
    if label == "fmi3GetOutputDerivatives":
        return f(c, theta, 1, (c_int * 1)(1), x, 1)
    raise KeyError(label)


STATES_3 = ["instantiated", "initialization mode", "event mode", "continuous-time mode", "terminated", "error"]
# FMI 3.0 section 3.3 with the project's choices (as in FMI 2.0: fmi3Terminate also after
# an error; the counts are answered in every state; co-simulation functions refused).
# function (row) x state (column)              inst init event cont term error
TABLE_3 = {
    "fmi3EnterInitializationMode":             (ok,  Er,  Er,  Er,  Er,  Er),
    "fmi3ExitInitializationMode":              (Er,  ok,  Er,  Er,  Er,  Er),
    "fmi3EnterEventMode":                      (Er,  Er,  Er,  ok,  Er,  Er),
    "fmi3UpdateDiscreteStates":                (Er,  Er,  ok,  Er,  Er,  Er),
    "fmi3EnterContinuousTimeMode":             (Er,  Er,  ok,  Er,  Er,  Er),
    "fmi3CompletedIntegratorStep":             (Er,  Er,  Er,  ok,  Er,  Er),
    "fmi3SetTime":                             (Er,  Er,  ok,  ok,  Er,  Er),
    "fmi3SetContinuousStates":                 (Er,  Er,  Er,  ok,  Er,  Er),
    "fmi3GetContinuousStates":                 (Er,  ok,  ok,  ok,  ok,  ok),
    "fmi3GetContinuousStateDerivatives":       (Er,  ok,  ok,  ok,  ok,  ok),
    "fmi3GetEventIndicators":                  (Er,  ok,  ok,  ok,  ok,  ok),
    "fmi3GetNominalsOfContinuousStates":       (Er,  ok,  ok,  ok,  ok,  ok),
    "fmi3GetNumberOfContinuousStates":         (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi3GetNumberOfEventIndicators":          (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi3GetFloat64":                          (Er,  ok,  ok,  ok,  ok,  ok),
    "fmi3Terminate":                           (Er,  Er,  ok,  ok,  Er,  ok),
    "fmi3DoStep":                              (Er,  Er,  Er,  Er,  Er,  Er),
    "fmi3GetOutputDerivatives":                (Er,  Er,  Er,  Er,  Er,  Er),
}  # fmt: skip


@pytest.mark.parametrize("state", STATES_3)
@pytest.mark.parametrize("label", TABLE_3)
def test_fmi3_every_function_in_every_state_returns_the_prescribed_status(model3, label, state):
    m = model3()
    enter3(m, state)
    m.messages.clear()
    want = TABLE_3[label][STATES_3.index(state)]
    assert invoke3(m, label) == want
    if want == ERROR:
        assert any(label in t for t in m.errors()), m.messages
    else:
        assert m.errors() == []


def test_fmi3_derivatives_are_the_fmi2_derivatives_bit_for_bit(model, model3):
    # The same state in both versions' instances gives the same derivatives and event
    # indicators: one right-hand side behind both APIs.
    m2, m3 = running(model, start=SWING | RIGGING), model3()
    m3.instantiate()
    m3.fmu.enterInitializationMode(startTime=0.0)
    m3.fmu.setInt64([m3.vr["mode"]], [MODE["force"]])
    m3.fmu.setFloat64([m3.vr[k] for k in ("theta_x_0", "theta_y_0", "m_hook", "l_rigging")],
                      [SWING["theta_x_0"], SWING["theta_y_0"], RIGGING["m_hook"], RIGGING["l_rigging"]])
    m3.fmu.exitInitializationMode()
    m3.fmu.updateDiscreteStates()
    m3.fmu.enterContinuousTimeMode()
    assert m3.fmu.getNumberOfContinuousStates() == 13 and m3.fmu.getNumberOfEventIndicators() == 2
    rng = np.random.default_rng(3)
    for _ in range(10):
        x = (fmi2Real * 13)(*(list(rng.normal(0, 0.2, 8)) + [2.0 + rng.random()] + list(rng.normal(0, 0.2, 4))))
        results = []
        for set_x, get_dx, get_z, instance in [
            (m2.slave.setContinuousStates, m2.slave.getDerivatives, m2.slave.getEventIndicators, m2),
            (m3.fmu.setContinuousStates, m3.fmu.getContinuousStateDerivatives, m3.fmu.getEventIndicators, m3),
        ]:
            dx, z = (fmi2Real * 13)(), (fmi2Real * 2)()
            set_x(x, 13)
            get_dx(dx, 13)
            get_z(z, 2)
            results.append((list(dx), list(z)))
        assert results[0] == results[1]


def test_fmi3_input_shaper_refuses_model_exchange(model3):
    m = model3("InputShaper")
    with pytest.raises(Exception):
        m.instantiate()
    assert any("co-simulation FMU only" in t for t in m.errors()), m.messages


@pytest.mark.parametrize("taken_in", ["instantiated", "step complete", "terminated"])
def test_an_fmu_state_of_the_other_interface_type_is_refused_by_set_fmu_state(model, master, taken_in):
    # fmi2SetFMUstate with a state of a co-simulation instance, also one taken in a state
    # both types have (instantiated, terminated): the state carries its instance's type,
    # and an ME instance refuses it.
    cs_instance = master("OverheadCrane").instantiate()
    if taken_in != "instantiated":
        cs_instance.slave.setupExperiment(startTime=0.0)
        cs_instance.slave.enterInitializationMode()
        cs_instance.slave.exitInitializationMode()
    if taken_in == "terminated":
        cs_instance.slave.terminate()
    state = cs_instance.slave.getFMUstate()
    m = running(model)
    with pytest.raises(FMICallException):
        m.slave.setFMUstate(state)
    assert any("the FMU state is of an instance for CoSimulation; this instance is for ModelExchange" in t for _, _, t, _ in m.errors())
    cs_instance.slave.freeFMUstate(state)


def test_at_an_unhandled_time_event_the_profile_keeps_the_values_before_it(model):
    # FMI: what jumps at a time event changes in event mode, by fmi2NewDiscreteStates. In
    # continuous-time mode at the end of the ramps (5 s: a_x_ref from 0.105 to 0) and at
    # the y axis's braking start (7.619 s: a_y_ref from 0 to -0.105) the profile still
    # shows the values before; after the event iteration, those after. Likewise done at
    # the end of the move (20.238 s). The continuous references are the same on both sides.
    m = model("MotionProfile")
    m.instantiate()
    m.slave.setupExperiment(startTime=0.0)
    m.slave.enterInitializationMode()
    m.slave.exitInitializationMode()
    info = m.slave.newDiscreteStates()
    m.slave.enterContinuousTimeMode()
    v, a = 0.525, 0.105
    ramp = v / a
    braking_y = ramp + (4.0 - v * v / a) / v
    end_x = 2 * ramp + (8.0 - v * v / a) / v
    jumps = {ramp: ("a_x_ref", 0.105, 0.0), braking_y: ("a_y_ref", 0.0, -0.105)}
    checked = 0
    while info[4]:
        event = info[5]
        m.slave.setTime(event)
        continuous = m.real("x_ref", "v_x_ref", "y_ref", "v_y_ref")
        jump = next((j for t, j in jumps.items() if abs(t - event) < 1e-12), None)
        if jump:
            assert m.real(jump[0]) == pytest.approx(jump[1], abs=1e-15), event
        done_before = m.boolean("done")
        m.slave.enterEventMode()
        info = m.slave.newDiscreteStates()
        if jump:
            assert m.real(jump[0]) == pytest.approx(jump[2], abs=1e-15), event
            checked += 1
        if abs(event - end_x) < 1e-12:
            assert not done_before and m.boolean("done")
            checked += 1
        assert m.real("x_ref", "v_x_ref", "y_ref", "v_y_ref") == continuous
        m.slave.enterContinuousTimeMode()
    assert checked == 3


def test_the_rope_limit_ends_the_run_also_when_only_the_acceleration_points_out(model):
    # At l = l_min with l_dot = 0 and l_ddot < 0 the rope is about to pass the limit: the
    # event iteration ends the simulation (terminateSimulation), as it does beyond a limit.
    m = running(model, start={"l_min": 2.5})
    m.slave.enterEventMode()
    m.set("l_ddot", -0.1)
    info = m.slave.newDiscreteStates()
    assert info[1], "terminateSimulation"
    assert any("the rope reached l_min = 2.5 m" in t and "l_ddot = -0.1" in t for _, _, t, _ in m.messages), m.messages
    m = running(model, start={"l_min": 2.5})
    m.slave.enterEventMode()
    m.set("l_ddot", 0.1)  # pointing back in: no end
    assert not m.slave.newDiscreteStates()[1]


def test_derivatives_at_a_state_without_rope_are_a_discard(model):
    # A solver's trial state with l_rope <= 0 has no equations of motion: fmi2Discard (the
    # solver may retry with a smaller step), the message naming l_rope; the instance goes on.
    m = running(model)
    x = (fmi2Real * 13)()
    m.slave.getContinuousStates(x, 13)
    good = list(x)
    x[8] = -1.0
    m.slave.setContinuousStates(x, 13)
    with pytest.raises(FMICallException) as e:
        m.slave.getDerivatives((fmi2Real * 13)(), 13)
    assert e.value.status == 2
    assert any("l_rope = -1 m" in t for _, _, t, _ in m.messages), m.messages
    m.slave.setContinuousStates((fmi2Real * 13)(*good), 13)
    m.slave.getDerivatives((fmi2Real * 13)(), 13)
