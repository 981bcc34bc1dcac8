"""The FMI 3.0 FMUs (target/fmu/fmi3/): the archive and its three platforms, the exported
functions and imported DLLs, fmpy's validate_fmu and simulate_fmu, an FMU3Slave master
that runs the paper's cases and gets the FMI 2.0 FMUs' numbers bit for bit (one model
code), and the FMI 3.0 co-simulation state machine through fmpy's raw function pointers."""

import shutil
import zipfile
from ctypes import byref, c_bool, c_double, c_int32, c_size_t, c_uint32, c_void_p

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

import paper
from conftest import ROOT
from test_artifacts import WINDOWS_10_SYSTEM_DLLS, elf_exports, pe_tables

FMUS = ["InputShaper", "OverheadCrane", "MotionProfile"]
FMI3_DIR = ROOT / "target" / "fmu" / "fmi3"
PLATFORMS = {"x86_64-linux": "so", "x86_64-windows": "dll", "aarch64-linux": "so"}

# The 75 functions of fmi3Functions.h (FMI 3.0): all exported, those not provided answer
# fmi3Error (fmpy's FMU3Slave binds every one of them when it loads the library).
FMI3_FUNCTIONS = {
    "fmi3" + name
    for name in """
    GetVersion SetDebugLogging InstantiateModelExchange InstantiateCoSimulation
    InstantiateScheduledExecution FreeInstance EnterInitializationMode
    ExitInitializationMode EnterEventMode Terminate Reset
    GetFloat32 GetFloat64 GetInt8 GetUInt8 GetInt16 GetUInt16 GetInt32 GetUInt32 GetInt64
    GetUInt64 GetBoolean GetString GetBinary GetClock
    SetFloat32 SetFloat64 SetInt8 SetUInt8 SetInt16 SetUInt16 SetInt32 SetUInt32 SetInt64
    SetUInt64 SetBoolean SetString SetBinary SetClock
    GetNumberOfVariableDependencies GetVariableDependencies
    GetFMUState SetFMUState FreeFMUState SerializedFMUStateSize SerializeFMUState
    DeserializeFMUState GetDirectionalDerivative GetAdjointDerivative
    EnterConfigurationMode ExitConfigurationMode GetIntervalDecimal GetIntervalFraction
    GetShiftDecimal GetShiftFraction SetIntervalDecimal SetIntervalFraction
    SetShiftDecimal SetShiftFraction EvaluateDiscreteStates UpdateDiscreteStates
    EnterContinuousTimeMode CompletedIntegratorStep SetTime SetContinuousStates
    GetContinuousStateDerivatives GetEventIndicators GetContinuousStates
    GetNominalsOfContinuousStates GetNumberOfEventIndicators GetNumberOfContinuousStates
    EnterStepMode GetOutputDerivatives DoStep ActivateModelPartition
    """.split()
}
OK, DISCARD, ERROR = 0, 2, 3


def fmu3_path(name):
    path = FMI3_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: build the FMUs first with scripts/build-fmus")
    return path


def library(name, platform):
    return f"binaries/{platform}/{name}.{PLATFORMS[platform]}"


@pytest.mark.parametrize("name", FMUS)
def test_archive_holds_the_description_one_library_per_platform_and_the_documentation(name):
    with zipfile.ZipFile(fmu3_path(name)) as z:
        names = z.namelist()
        libraries = [library(name, p) for p in PLATFORMS]
        assert sorted(names) == sorted(["modelDescription.xml", *libraries, "documentation/index.html"])
        assert z.read("modelDescription.xml") == (ROOT / "modelDescription" / "fmi3" / f"{name}.xml").read_bytes()
        elf = {p: z.read(library(name, p))[:20] for p in ("x86_64-linux", "aarch64-linux")}
        documentation = z.read("documentation/index.html").decode()
    # ELF shared objects (ET_DYN) for x86-64 (e_machine 62) and AArch64 (183).
    for platform, machine in (("x86_64-linux", 62), ("aarch64-linux", 183)):
        header = elf[platform]
        assert header[:4] == b"\x7fELF" and header[4] == 2 and header[5] == 1
        assert int.from_bytes(header[16:18], "little") == 3
        assert int.from_bytes(header[18:20], "little") == machine, platform
    assert "FMI 3.0 co-simulation FMU" in documentation
    for platform in PLATFORMS:
        assert f"<li>{platform}: <code>{library(name, platform)}</code></li>" in documentation


@pytest.mark.parametrize("platform", PLATFORMS)
@pytest.mark.parametrize("name", FMUS)
def test_library_exports_exactly_the_fmi3_functions(name, platform, tmp_path):
    assert len(FMI3_FUNCTIONS) == 75
    with zipfile.ZipFile(fmu3_path(name)) as z:
        path = z.extract(library(name, platform), tmp_path)
    exports = {
        "x86_64-linux": elf_exports,
        "aarch64-linux": lambda p: elf_exports(p, "aarch64-linux-gnu-nm"),
        "x86_64-windows": lambda p: pe_tables(p)[0],
    }[platform](path)
    assert exports - FMI3_FUNCTIONS == set(), "exported beyond FMI 3.0"
    assert FMI3_FUNCTIONS - exports == set(), "FMI 3.0 functions missing"


@pytest.mark.parametrize("name", FMUS)
def test_the_dll_needs_only_dlls_that_every_windows_10_has(name, tmp_path):
    with zipfile.ZipFile(fmu3_path(name)) as z:
        path = z.extract(library(name, "x86_64-windows"), tmp_path)
    imports = pe_tables(path)[1]
    assert "kernel32.dll" in imports
    assert imports - WINDOWS_10_SYSTEM_DLLS == set()


@pytest.mark.parametrize("name", FMUS)
def test_fmpy_validates_and_simulates_the_fmi3_fmu(name):
    assert validate_fmu(str(fmu3_path(name))) == []
    result = simulate_fmu(str(fmu3_path(name)), stop_time=2.0, output_interval=0.01)
    assert len(result) == 201 and np.all(np.isfinite(result["time"]))


def test_fmpy_simulates_the_profile_to_its_closed_form():
    # The paper's 8 m move rests at the target from 20.238 s on; at 5 s the acceleration
    # phase ends at 0.5 a t^2 = 0.5 * 0.105 * 25 = 1.3125 m.
    result = simulate_fmu(str(fmu3_path("MotionProfile")), stop_time=30.0, output_interval=0.01)
    at_5 = result[np.argmin(np.abs(result["time"] - 5.0))]
    assert abs(at_5["x_ref"] - 1.3125) < 1e-12
    assert result[-1]["x_ref"] == 8.0 and result[-1]["y_ref"] == 4.0


class Slave3:
    """One FMI 3.0 instance through fmpy's FMU3Slave, set by variable name, with the face
    of examples/cosim.py's Slave that paper.record drives (`vr`, `real`, and a `slave`
    with getReal, setReal and doStep)."""

    def __init__(self, name, instance_name):
        path = fmu3_path(name)
        self.md = read_model_description(str(path))
        self.directory = extract(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.fmu = FMU3Slave(
            guid=self.md.guid,
            unzipDirectory=self.directory,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.fmu.instantiate()
        self.slave = self

    def start(self, parameters):
        self.fmu.enterInitializationMode(startTime=0.0)
        for name, value in parameters.items():
            if self.types[name] == "Enumeration":
                self.fmu.setInt64([self.vr[name]], [value])
            else:
                self.fmu.setFloat64([self.vr[name]], [value])
        self.fmu.exitInitializationMode()

    def real(self, name):
        return self.fmu.getFloat64([self.vr[name]])[0]

    def getReal(self, vrs):
        return self.fmu.getFloat64(vrs)

    def setReal(self, vrs, values):
        self.fmu.setFloat64(vrs, list(values))

    def doStep(self, t, h):
        event, terminate, early, reached = self.fmu.doStep(t, h)
        # No event mode, no early return, no request to terminate: the whole step.
        assert not (event or terminate or early) and reached == t + h

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.directory, ignore_errors=True)


def simulate3(case):
    """paper.simulate with the FMI 3.0 FMUs: paper.record's Gauss-Seidel master and step."""
    profile, shaper, crane = (Slave3(n, n.lower()) for n in ("MotionProfile", "InputShaper", "OverheadCrane"))
    try:
        profile.start({})
        shaper.start({"shaper": paper.SHAPER_ITEMS[case.shaper], "f_n": paper.F_N_DESIGN})
        crane.start({"mode": paper.DRIVES[case.drive], "l": case.l, "m": case.m})
        return paper.record(case, profile, shaper, crane, paper.STOP_TIME)
    finally:
        for s in (profile, shaper, crane):
            s.close()


@pytest.mark.parametrize(
    "case",
    [
        paper.Case("ZV", "PD"),
        paper.Case("EI", "PD", l=1.9),
        paper.Case("ZVD", "kinematic"),
        paper.Case("none", "kinematic", m=10500.0),
    ],
    ids=str,
)
def test_fmu3slave_runs_the_papers_cases_as_the_fmi2_fmus_do(case):
    fmi2, fmi3 = paper.simulate(case), simulate3(case)
    # Bit for bit: the same model code behind both APIs.
    for signal in ("time", "reference", "theta", "position"):
        assert np.array_equal(getattr(fmi3, signal), getattr(fmi2, signal)), signal
    assert fmi3.reference_end == fmi2.reference_end
    assert np.max(np.abs(fmi2.theta)) > 1e-3  # the run swung: the comparison is not of zeros


def test_fmi3_fmu_state_round_trips_through_its_serialization():
    """fmi3GetFMUState, fmi3SerializeFMUState, then 2 s of swing; fmi3DeserializeFMUState
    and fmi3SetFMUState go back, and the same 2 s come out bit for bit. A state of another
    FMU is refused: its envelope carries another instantiation token."""
    crane = Slave3("OverheadCrane", "state")
    other = Slave3("MotionProfile", "other")
    try:
        crane.start({"theta_x_0": 0.3, "mode": 3})
        other.start({})
        t, h = 0.0, 0.01
        for _ in range(100):
            crane.doStep(t, h)
            t += h
        saved = crane.fmu.serializeFMUState(crane.fmu.getFMUState())

        def swing(t):
            angles = []
            for _ in range(200):
                crane.doStep(t, h)
                t += h
                angles.append(crane.real("theta_x"))
            return angles

        first = swing(t)
        crane.fmu.setFMUState(crane.fmu.deserializeFMUState(saved))
        assert swing(t) == first and max(map(abs, first)) > 0.1
        with pytest.raises(FMICallException):
            other.fmu.deserializeFMUState(saved)
    finally:
        crane.close()
        other.fmu.freeInstance()
        shutil.rmtree(other.directory, ignore_errors=True)


# ---- the FMI 3.0 state machine -------------------------------------------------------

STATES = ["instantiated", "initialization mode", "step mode", "step failed", "terminated", "error"]
ok, Di, Er = OK, DISCARD, ERROR
H = 0.01

# function (row) x state (column): FMI 3.0 section 4.3.4 for co-simulation without event
# mode, with the choices of src/fmi3/state_machine.rs (fmi3Terminate also after an error,
# as in FMI 2.0); the functions the model description declares absent return fmi3Error.
#                                   inst init step fail term error
TABLE = {
    "fmi3SetDebugLogging":         (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi3EnterInitializationMode": (ok,  Er,  Er,  Er,  Er,  Er),
    "fmi3ExitInitializationMode":  (Er,  ok,  Er,  Er,  Er,  Er),
    "fmi3Terminate":               (Er,  Er,  ok,  ok,  Er,  ok),
    "fmi3Reset":                   (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi3GetFloat64":              (Er,  ok,  ok,  ok,  ok,  ok),
    "fmi3GetFloat32 n=0":          (Er,  ok,  ok,  ok,  ok,  ok),
    "fmi3GetFloat32 n=1":          (Er,  Er,  Er,  Er,  Er,  Er),  # no Float32 variables
    "fmi3SetFloat64":              (ok,  ok,  ok,  Er,  Er,  Er),
    "fmi3GetFMUState":             (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi3SetFMUState":             (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi3SerializedFMUStateSize":  (ok,  ok,  ok,  ok,  ok,  ok),
    "fmi3DoStep":                  (Er,  Er,  ok,  Er,  Er,  Er),
    "fmi3EnterEventMode":          (Er,  Er,  Er,  Er,  Er,  Er),  # hasEventMode="false"
    "fmi3EnterStepMode":           (Er,  Er,  Er,  Er,  Er,  Er),
    "fmi3GetDirectionalDerivative":(Er,  Er,  Er,  Er,  Er,  Er),
    "fmi3GetOutputDerivatives":    (Er,  Er,  Er,  Er,  Er,  Er),
    "fmi3EnterContinuousTimeMode": (Er,  Er,  Er,  Er,  Er,  Er),  # model exchange
}  # fmt: skip


def enter(slave, state):
    """Bring a fresh instance of `slave` (an OverheadCrane) into `state`."""
    if state == "instantiated":
        return
    if state == "error":  # an illegal call: fmi3DoStep before initialization
        with pytest.raises(FMICallException):
            slave.fmu.doStep(0.0, H)
        return
    slave.fmu.enterInitializationMode(startTime=0.0)
    if state == "initialization mode":
        return
    if state == "step failed":  # force mode with a huge force: the step overflows
        slave.fmu.setInt64([slave.vr["mode"]], [2])
        slave.fmu.setFloat64([slave.vr["f_x"]], [1e300])
    slave.fmu.exitInitializationMode()
    if state == "step failed":
        with pytest.raises(FMICallException) as e:
            slave.fmu.doStep(0.0, H)
        assert e.value.status == DISCARD
        return
    slave.fmu.doStep(0.0, H)
    if state == "terminated":
        slave.fmu.terminate()


def call(slave, function):
    """The raw status of `function` with ordinary arguments."""
    f = slave.fmu._functions
    c = slave.fmu.component
    theta, x_ref = c_uint32(slave.vr["theta_x"]), c_uint32(slave.vr["x_ref"])
    value, flag = c_double(0.0), c_bool(False)
    if function == "fmi3SetDebugLogging":
        return f[function](c, False, 0, None)
    if function == "fmi3EnterInitializationMode":
        return f[function](c, False, 0.0, 0.0, False, 0.0)
    if function in ("fmi3ExitInitializationMode", "fmi3Terminate", "fmi3Reset", "fmi3EnterEventMode",
                    "fmi3EnterStepMode", "fmi3EnterContinuousTimeMode"):
        return f[function](c)
    if function == "fmi3GetFloat64":
        return f[function](c, byref(theta), 1, byref(value), 1)
    if function.startswith("fmi3GetFloat32"):
        n = int(function[-1])
        return f["fmi3GetFloat32"](c, byref(theta), n, None, n)
    if function == "fmi3SetFloat64":
        value.value = 0.5
        return f[function](c, byref(x_ref), 1, byref(value), 1)
    if function in ("fmi3GetFMUState", "fmi3SetFMUState", "fmi3SerializedFMUStateSize"):
        state = c_void_p()
        status = f["fmi3GetFMUState"](c, byref(state))
        if function == "fmi3SetFMUState":
            status = f[function](c, state)
        elif function == "fmi3SerializedFMUStateSize":
            size = c_size_t()
            status = f[function](c, state, byref(size))
        f["fmi3FreeFMUState"](c, byref(state))
        return status
    if function == "fmi3DoStep":
        reached = c_double()
        return f[function](c, 0.01, H, True, byref(flag), byref(flag), byref(flag), byref(reached))
    if function == "fmi3GetDirectionalDerivative":
        return f[function](c, byref(theta), 1, byref(x_ref), 1, byref(value), 1, byref(value), 1)
    if function == "fmi3GetOutputDerivatives":
        order = c_int32(1)
        return f[function](c, byref(theta), 1, byref(order), byref(value), 1)
    raise AssertionError(function)


CELLS = [(function, state) for function in TABLE for state in STATES]


@pytest.mark.parametrize("function,state", CELLS, ids=[f"{f}-{s}" for f, s in CELLS])
def test_every_function_in_every_state_answers_as_the_table_says(function, state):
    slave = Slave3("OverheadCrane", "table")
    try:
        enter(slave, state)
        assert call(slave, function) == TABLE[function][STATES.index(state)]
    finally:
        slave.fmu.freeInstance()
        shutil.rmtree(slave.directory, ignore_errors=True)


# ---- other importers -----------------------------------------------------------------

from test_importers import SCENARIOS, ecos_run, fmpy_run  # noqa: E402


@pytest.mark.parametrize("run", [fmpy_run, ecos_run], ids=["fmpy", "ecos"])
@pytest.mark.parametrize("fmu", SCENARIOS)
def test_importer_runs_the_fmi3_fmu_alone_with_the_expected_results(fmu, run):
    """test_importers' scenarios (closed forms, a DOP853 reference) with the FMI 3.0 FMUs,
    in fmpy and in ecos, which loads FMI 3.0 (and sets Float64 start values). OSP
    libcosim refuses FMI 3.0 (README, importer table)."""
    start, h, stop, outputs, expected, tolerance = SCENARIOS[fmu]
    t, values = run(fmu3_path(fmu), start, h, stop, outputs)
    np.testing.assert_allclose(t, h * np.arange(1, round(stop / h) + 1), rtol=0, atol=1e-9)
    np.testing.assert_allclose(values, expected(t), rtol=0, atol=tolerance)
