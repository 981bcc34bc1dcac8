"""CraneSystem.ssp: a schema-valid SSP 1.0 file, ready for OMSimulator, and the same run in
three masters.

Which form each tool reads: fmpy (`fmpy.ssp.simulation.simulate_ssp`), libcosim
(`CosimExecution.from_ssp_file`) and ecos (`EcosSimulation(ssp_path=...)`) all read the
.ssp archive itself. fmpy's master does not apply the SSD's ParameterBindings, so the test
hands them over as its `parameter_set` (read from the SSD, names prefixed with the
component); libcosim and ecos apply them themselves (ecos by the parameter set's name,
given to `init`).

The system is the paper's scenario: an 8 m by 4 m move (v_max 0.525 m/s, a_max 0.105 m/s^2),
a ZV shaper designed for f_n = 0.3153 Hz (l = 2.5 m), the crane (Table 1) in position mode,
communication step 0.01 s, 95 s. The shaper design and the drive mode are bound through the
FMUs' Integer aliases `shaper_item` and `mode_item` (libcosim and ecos cannot set FMI 2.0
Enumeration variables, see fmu-build/src/ssp.rs); the unshaped and EI variants are run in
fmpy, through its parameter set.
"""

import math
import pathlib
import zipfile

import numpy as np
import pytest
from lxml import etree

from conftest import FMU_DIR

SSP = FMU_DIR / "CraneSystem.ssp"

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}

# The shaper designs of InputShaper's enumeration ShaperDesign.
NONE, ZV, EI = 1, 2, 6


@pytest.fixture(scope="module")
def ssp():
    if not SSP.is_file():
        pytest.fail(f"{SSP} is missing: build the FMUs first with scripts/build-fmus")
    return SSP


@pytest.fixture(scope="module")
def ssd_bytes(ssp):
    with zipfile.ZipFile(ssp) as z:
        return z.read("SystemStructure.ssd")


@pytest.fixture(scope="module")
def ssd(ssd_bytes):
    return etree.fromstring(ssd_bytes)


def step_size(ssd):
    """The communication step of OMSimulator's FixedStepMaster annotation."""
    (master,) = ssd.findall(
        "ssd:System/ssd:Annotations/ssc:Annotation[@type='org.openmodelica']"
        "/oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster",
        NS,
    )
    return float(master.get("stepSize"))


def stop_time(ssd):
    return float(ssd.find("ssd:DefaultExperiment", NS).get("stopTime"))


def bound(ssd):
    """The ParameterBindings of the components: {(component, name): (type, value)}."""
    values = {}
    for c in ssd.findall("ssd:System/ssd:Elements/ssd:Component", NS):
        for p in c.findall(
            "ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues"
            "/ssv:ParameterSet/ssv:Parameters/ssv:Parameter",
            NS,
        ):
            (value,) = p
            values[(c.get("name"), p.get("name"))] = (etree.QName(value).localname, value.get("value"))
    return values


def write_variant(ssp, document, path):
    """A copy of the archive `ssp` at `path` with `document` as its SystemStructure.ssd."""
    with zipfile.ZipFile(ssp) as source, zipfile.ZipFile(path, "w") as target:
        for name in source.namelist():
            data = source.read(name)
            if name == "SystemStructure.ssd":
                data = etree.tostring(document, xml_declaration=True, encoding="UTF-8")
            target.writestr(name, data)
    return path


def parameter_set_name(ssd):
    names = {s.get("name") for s in ssd.iterfind(".//ssv:ParameterSet", NS)}
    assert len(names) == 1, names
    return names.pop()


# ---------------------------------------------------------------------------------------
# The file


def assert_valid_ssd(ssd_bytes, tmp_path):
    """The SSD against the SSP 1.0 schemas, each inline ParameterSet (one per component)
    against SSV 1.0, and pyssp-standard's compliance check."""
    import pyssp_standard
    from pyssp_standard.ssd import SSD

    resources = pathlib.Path(pyssp_standard.__file__).parent / "resources"
    # The normative XML Schema 1.0 of SSD 1.0 (inline ParameterSets are lax there) ...
    schema = etree.XMLSchema(etree.parse(str(resources / "SystemStructureDescription.xsd")))
    document = etree.fromstring(ssd_bytes)
    assert schema.validate(document), schema.error_log
    # ... each inline ParameterSet against the SSV 1.0 schema ...
    ssv = etree.XMLSchema(etree.parse(str(resources / "SystemStructureParameterValues.xsd")))
    sets = document.findall(".//ssv:ParameterSet", NS)
    assert len(sets) == 3  # one per component
    for s in sets:
        assert ssv.validate(etree.ElementTree(s)), ssv.error_log
    # ... and pyssp-standard's own compliance check (the XML Schema 1.1 variant of SSD 1.0,
    # which also checks the embedded ssv:ParameterSet elements); it raises when invalid.
    path = tmp_path / "SystemStructure.ssd"
    path.write_bytes(ssd_bytes)
    with SSD(path) as file:
        assert file.version == "1.0"
        file.__check_compliance__()


def test_ssd_validates_against_the_ssp_1_0_schema(ssd_bytes, tmp_path):
    assert_valid_ssd(ssd_bytes, tmp_path)


def test_system_has_the_openmodelica_solver_annotation_and_typed_components(ssd, ssp):
    system = ssd.find("ssd:System", NS)
    masters = system.findall(
        "ssd:Annotations/ssc:Annotation[@type='org.openmodelica']"
        "/oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster",
        NS,
    )
    assert len(masters) == 1
    assert masters[0].get("description") == "oms-ma"
    assert step_size(ssd) == 0.01
    assert float(masters[0].get("absoluteTolerance")) > 0
    assert float(masters[0].get("relativeTolerance")) > 0
    # libcosim takes its step from the OSP annotation of the DefaultExperiment: the same.
    osp = ssd.find(
        "ssd:DefaultExperiment/ssd:Annotations/ssc:Annotation[@type='com.opensimulationplatform']"
        "/osp:Algorithm/osp:FixedStepAlgorithm",
        NS,
    )
    assert float(osp.get("baseStepSize")) == step_size(ssd)
    experiment = ssd.find("ssd:DefaultExperiment", NS)
    assert float(experiment.get("startTime")) == 0.0
    assert stop_time(ssd) == 95.0

    components = system.findall("ssd:Elements/ssd:Component", NS)
    assert [c.get("name") for c in components] == ["Profile", "Shaper", "Crane"]
    with zipfile.ZipFile(ssp) as z:
        names = set(z.namelist())
    for c in components:
        # Stated in the file, not left to the schema's default (lxml adds no defaults here).
        assert c.attrib.get("type") == "application/x-fmu-sharedlibrary", c.get("name")
        assert c.get("source") in names
        assert c.get("source").startswith("resources/")


def test_connectors_and_connections_match_the_fmus(ssd, ssp, tmp_path):
    """Every connector is a variable of its FMU with the matching causality and type, and
    every connection joins an output to an input."""
    from fmpy import read_model_description

    connectors = {}
    with zipfile.ZipFile(ssp) as z:
        for c in ssd.findall("ssd:System/ssd:Elements/ssd:Component", NS):
            fmu = tmp_path / c.get("source").split("/")[-1]
            fmu.write_bytes(z.read(c.get("source")))
            variables = {v.name: v for v in read_model_description(str(fmu)).modelVariables}
            for k in c.findall("ssd:Connectors/ssd:Connector", NS):
                v = variables[k.get("name")]
                # SSP 1.0: for FMI 2.0 the kind is the variable's causality, the type its type.
                assert k.get("kind") == v.causality, k.get("name")
                (type_element,) = [e for e in k if etree.QName(e).namespace == NS["ssc"]]
                assert etree.QName(type_element).localname == v.type, k.get("name")
                assert v.type in ("Real", "Integer", "Boolean")  # no Enumeration connectors
                if type_element.get("unit") is not None:
                    assert type_element.get("unit") == v.unit
                connectors[(c.get("name"), k.get("name"))] = k.get("kind")
            # Every bound parameter is a parameter of the FMU.
            for (component, name), _ in bound(ssd).items():
                if component == c.get("name"):
                    assert variables[name].causality == "parameter"
    connections = [
        ((e.get("startElement"), e.get("startConnector")), (e.get("endElement"), e.get("endConnector")))
        for e in ssd.findall("ssd:System/ssd:Connections/ssd:Connection", NS)
    ]
    assert connections == [
        (("Profile", "x_ref"), ("Shaper", "u_x")),
        (("Profile", "y_ref"), ("Shaper", "u_y")),
        (("Shaper", "y_x"), ("Crane", "x_ref")),
        (("Shaper", "y_y"), ("Crane", "y_ref")),
    ]
    for start, end in connections:
        assert connectors[start] == "output" and connectors[end] == "input"
    # Only connected inputs are connectors (fmpy's master mis-wires unconnected ones).
    inputs = [key for key, kind in connectors.items() if kind == "input"]
    assert sorted(inputs) == sorted(end for _, end in connections)


def test_the_papers_parameters_are_bound(ssd):
    values = bound(ssd)
    assert values[("Profile", "X")] == ("Real", "8")
    assert values[("Profile", "Y")] == ("Real", "4")
    assert values[("Profile", "v_max")] == ("Real", "0.525")
    assert values[("Profile", "a_max")] == ("Real", "0.105")
    assert values[("Shaper", "f_n")] == ("Real", "0.3153")
    assert values[("Crane", "l")] == ("Real", "2.5")
    assert values[("Crane", "m")] == ("Real", "7000")
    # Enumerations are bound through their Integer aliases (libcosim and ecos cannot set
    # Enumeration variables): ZV and position mode.
    assert ("Shaper", "shaper") not in values and ("Crane", "mode") not in values
    assert values[("Shaper", "shaper_item")] == ("Integer", str(ZV))
    assert values[("Crane", "mode_item")] == ("Integer", "1")


# ---------------------------------------------------------------------------------------
# The runs


def swing(t, x, y, theta_x, theta_y, t_end):
    """Final position and residual swing amplitude: max |theta| once the shaped
    reference has ended (t >= t_end)."""
    after = t >= t_end - 1e-9
    return {
        "x": x[-1],
        "y": y[-1],
        "theta_x": np.abs(theta_x[after]).max(),
        "theta_y": np.abs(theta_y[after]).max(),
    }


def profile_end(ssd):
    """End of the trapezoidal profile, from the bound parameters: the longer axis, x, takes
    X / v_max + v_max / a_max = 15.24 + 5 = 20.24 s."""
    values = {name: float(v) for (c, name), (_, v) in bound(ssd).items() if c == "Profile"}
    return values["t_start"] + max(
        abs(d) / values["v_max"] + values["v_max"] / values["a_max"] for d in (values["X"], values["Y"])
    )


def shaped_end(ssd, design):
    """End of the shaped reference: profile plus shaper duration (zeta = 0: ZV half a period,
    EI one period of f_n)."""
    f_n = float(bound(ssd)[("Shaper", "f_n")][1])
    return profile_end(ssd) + {NONE: 0.0, ZV: 0.5 / f_n, EI: 1.0 / f_n}[design]


def fmpy_run(ssp, ssd, shaper=None):
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet

    parameters = ParameterSet(name=parameter_set_name(ssd))
    parameters.parameters = []
    for (component, name), (kind, value) in bound(ssd).items():
        parameters.parameters.append(Parameter(name=f"{component}.{name}", type=kind, value=value))
    if shaper is not None:
        parameters.parameters = [p for p in parameters.parameters if p.name != "Shaper.shaper_item"]
        parameters.parameters.append(Parameter(name="Shaper.shaper_item", type="Integer", value=str(shaper)))
    h = step_size(ssd)
    r = simulate_ssp(str(ssp), stop_time=stop_time(ssd), step_size=h, parameter_set=parameters)
    # fmpy records the values after the step from `time` to `time + h` in the row of `time`.
    t = r["time"] + h
    done = t[np.argmax(r["Profile.done"])]
    return t, r, done


@pytest.fixture(scope="module")
def fmpy_zv(ssp, ssd):
    t, r, done = fmpy_run(ssp, ssd)
    return done, swing(t, r["Crane.x"], r["Crane.y"], r["Crane.theta_x"], r["Crane.theta_y"], shaped_end(ssd, ZV))


@pytest.fixture(scope="module")
def fmpy_unshaped(ssp, ssd):
    t, r, _ = fmpy_run(ssp, ssd, shaper=NONE)
    return swing(t, r["Crane.x"], r["Crane.y"], r["Crane.theta_x"], r["Crane.theta_y"], shaped_end(ssd, NONE))


def test_fmpy_runs_the_ssp_and_the_crane_arrives_with_little_swing(ssd, fmpy_zv, fmpy_unshaped):
    done, zv = fmpy_zv
    # The profile's own `done` output agrees with the closed form (20.24 s) to a step.
    assert abs(done - profile_end(ssd)) <= step_size(ssd) + 1e-9
    # The PD position loop settles on the target: 8 m, 4 m (measured: within 0.02 mm).
    assert zv["x"] == pytest.approx(8.0, abs=1e-3)
    assert zv["y"] == pytest.approx(4.0, abs=1e-3)
    # Unshaped: the trapezoid leaves about 1.5 deg (x) and 1.9 deg (y) of swing
    # (measured 0.0264 rad and 0.0336 rad).
    assert 0.01 < fmpy_unshaped["theta_x"] < 0.05
    assert 0.01 < fmpy_unshaped["theta_y"] < 0.05
    # ZV matched to the rope cuts it to below 10 % of that (measured 1.8 % and 2.9 %:
    # not zero, since the PD-driven carts follow the shaped reference with some lag).
    assert zv["theta_x"] < 0.10 * fmpy_unshaped["theta_x"]
    assert zv["theta_y"] < 0.10 * fmpy_unshaped["theta_y"]


def test_fmpy_ei_variant_leaves_the_designed_five_percent(ssp, ssd, fmpy_unshaped):
    t, r, _ = fmpy_run(ssp, ssd, shaper=EI)
    ei = swing(t, r["Crane.x"], r["Crane.y"], r["Crane.theta_x"], r["Crane.theta_y"], shaped_end(ssd, EI))
    # EI is designed to leave V_tol = 5 % at the design frequency (measured 4.96 % and
    # 4.91 %): well below 10 % of the unshaped swing, and close to 5 %.
    for axis in ("theta_x", "theta_y"):
        ratio = ei[axis] / fmpy_unshaped[axis]
        assert 0.035 < ratio < 0.065, (axis, ratio)
    assert ei["x"] == pytest.approx(8.0, abs=1e-3)


@pytest.fixture(scope="module")
def libcosim_zv(ssp, ssd):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    # No step size given: libcosim takes it from the SSD's OSP algorithm annotation.
    execution = CosimExecution.from_ssp_file(str(ssp))
    assert sorted(s.name.decode() for s in execution.slave_infos()) == ["Crane", "Profile", "Shaper"]
    crane = execution.slave_index_from_instance_name("Crane")
    vr = {v.name.decode(): v.reference for v in execution.slave_variables(crane)}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    h = step_size(ssd)
    n = round(stop_time(ssd) / h)
    rows = []
    for _ in range(n):
        assert execution.step()
        rows.append(observer.last_real_values(crane, [vr[v] for v in ("x", "y", "theta_x", "theta_y")]))
    # The run took n steps of the SSD's step size (libcosim counts nanoseconds).
    assert execution.status().current_time == round(stop_time(ssd) * 1e9)
    rows = np.array(rows)
    t = np.arange(1, n + 1) * h
    return swing(t, *rows.T, shaped_end(ssd, ZV))


@pytest.fixture(scope="module")
def ecos_zv(ssp, ssd):
    from ecospy.EcosSimulation import EcosSimulation

    h = step_size(ssd)
    simulation = EcosSimulation(ssp_path=str(ssp), step_size=h)
    try:
        simulation.init(parameter_set=parameter_set_name(ssd))
        n = round(stop_time(ssd) / h)
        rows = []
        for _ in range(n):
            simulation.step()
            rows.append([simulation.get_real(f"Crane::{v}") for v in ("x", "y", "theta_x", "theta_y")])
        assert simulation.get_time() == pytest.approx(stop_time(ssd))
        simulation.terminate()
    finally:
        simulation.free()
    rows = np.array(rows)
    t = np.arange(1, n + 1) * h
    return swing(t, *rows.T, shaped_end(ssd, ZV))


@pytest.mark.parametrize("master", ["libcosim_zv", "ecos_zv"])
def test_the_three_masters_agree(master, request, ssd, fmpy_zv):
    other = request.getfixturevalue(master)
    _, fmpy = fmpy_zv
    h = step_size(ssd)
    # Final position: the crane is at rest, a step of lag changes nothing visible.
    assert other["x"] == pytest.approx(fmpy["x"], abs=1e-4)
    assert other["y"] == pytest.approx(fmpy["y"], abs=1e-4)
    assert other["x"] == pytest.approx(8.0, abs=1e-3)
    # Residual swing: one communication step of lag shifts the swing (at omega_n = 1.98
    # rad/s) by omega_n h = 0.02 rad of phase, so its amplitude by about 2 % plus the
    # change over one step at the window's start; allow 5 %. (Measured: the three masters
    # exchange values at the communication points alike and agree to 1e-13 rad:
    # 4.81e-4 rad on x, 9.70e-4 rad on y; final position 8.000006 m, 4.000014 m.)
    omega_n = 2 * math.pi * float(bound(ssd)[("Shaper", "f_n")][1])
    assert omega_n * h < 0.025
    for axis in ("theta_x", "theta_y"):
        assert other[axis] == pytest.approx(fmpy[axis], rel=0.05), axis


def test_libcosim_and_ecos_apply_the_ssd_parameter_bindings(ssp, ssd_bytes, tmp_path):
    """A copy of the SSP with Profile.X bound to 6 m: both masters read 6 m back."""
    from ecospy.EcosSimulation import EcosSimulation
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    document = etree.fromstring(ssd_bytes)
    (x,) = document.xpath(
        "//ssd:Component[@name='Profile']//ssv:Parameter[@name='X']/ssv:Real", namespaces=NS
    )
    x.set("value", "6")
    variant = write_variant(ssp, document, tmp_path / "Variant.ssp")

    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_ssp_file(str(variant))
    profile = execution.slave_index_from_instance_name("Profile")
    vr = {v.name.decode(): v.reference for v in execution.slave_variables(profile)}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    assert execution.step()
    assert observer.last_real_values(profile, [vr["X"]]) == [6.0]

    simulation = EcosSimulation(ssp_path=str(variant), step_size=step_size(document))
    try:
        simulation.init(parameter_set=parameter_set_name(document))
        simulation.step()
        assert simulation.get_real("Profile::X") == 6.0
        simulation.terminate()
    finally:
        simulation.free()
