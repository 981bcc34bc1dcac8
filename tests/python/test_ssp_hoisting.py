"""CraneHoistingSystem.ssp: hoisting while travelling as a closed loop that any SSP engine
runs, checked in fmpy (`simulate_ssp`), OSP libcosim and ecos against
examples/hoisting.py's own master.

The system (fmu-build/src/systems.rs): the profile's accelerations from t = 1 s, shaped by
a ZVD shaper that tracks the crane's pendulum frequency in the Jacobian form, drive the
crane kinematically while the profile's hoist shortens the rope from 2.5 m to 1.9 m at
0.2 m/s between 6 s and 9 s; Crane.f_pendulum -> Shaper.f_n_in closes the loop. The
parameters the engines could not set before, the drive mode and the shaper design
(Enumerations), are bound through the Integer aliases `mode_item` and `shaper_item`; the
tracking switches are Boolean bindings. Step 2 ms, 60 s.

The tolerance against examples/hoisting.py. Its master is Gauss-Seidel: at each
communication point it sets the shaper's input and reads the shaper's output at once. The
three engines are Jacobi masters: they read the outputs after the step, when a direct
feedthrough output still shows the input of the step's start. So the shaped acceleration's
undelayed impulse (A_1 = 1/4 of ZVD) reaches the crane one step later than the delayed
ones: that impulse moves by h = 2 ms, which changes the residual swing by at most
A_1 omega h theta_unshaped (the swing that impulse alone leaves, times its phase error;
omega at the shortest rope, 1.9 m). The other differences between the masters (every value
one step later, the tracked frequency one step later) were measured in hoisting.py's loop
at 0.1 % of the residual; 1 % is added for them.
"""

import math

import numpy as np
import pytest
from lxml import etree

from conftest import FMU_DIR
# The SSD fixtures read the archive of this module's `ssp` fixture.
from test_ssp import (  # noqa: F401 (fixtures)
    NS,
    assert_valid_ssd,
    bound,
    parameter_set_name,
    ssd,
    ssd_bytes,
    step_size,
    stop_time,
    write_variant,
)


import hoisting

SSP = FMU_DIR / "CraneHoistingSystem.ssp"
CASE = hoisting.Case("ZVD", "tracking (Jacobian)")
# ZVD's undelayed impulse.
A_1 = 0.25
# The crane's outputs read per step, and the shaper's tracked frequency.
CRANE = ("theta_x", "theta_y", "v_x", "v_y", "l_rope", "f_pendulum")


@pytest.fixture(scope="module")
def ssp():
    if not SSP.is_file():
        pytest.fail(f"{SSP} is missing: build the FMUs first with scripts/build-fmus")
    return SSP


def test_ssd_validates_and_carries_the_openmodelica_annotation(ssd_bytes, ssd, tmp_path):
    assert_valid_ssd(ssd_bytes, tmp_path)
    (master,) = ssd.findall(".//oms:FixedStepMaster", NS)
    assert float(master.get("stepSize")) == step_size(ssd) == hoisting.H


def test_the_system_binds_the_studys_case(ssd):
    values = bound(ssd)
    assert values[("Shaper", "shaper_item")] == ("Integer", str(hoisting.SHAPER_ITEMS["ZVD"]))
    assert values[("Shaper", "track_frequency")] == ("Boolean", "true")
    assert values[("Shaper", "jacobian_form")] == ("Boolean", "true")
    assert values[("Crane", "mode_item")] == ("Integer", str(hoisting.KINEMATIC))
    assert float(values[("Shaper", "f_n")][1]) == hoisting.frequency(hoisting.L_START)
    for name, value in hoisting.HOIST.items():
        assert float(values[("Profile", name)][1]) == pytest.approx(value, rel=1e-15), name
    assert float(values[("Crane", "l")][1]) == hoisting.L_START


def summary(t, rows, f_n_in, window_start):
    """Residual per axis (over the study's window: the 30 s after the longest shaped
    reference), final velocities and rope, and the loop's two signals."""
    after = (t > window_start) & (t <= window_start + hoisting.RESIDUAL_WINDOW)
    return {
        "residual": np.abs(rows[after][:, :2]).max(axis=0),
        "velocity": rows[-1, 2:4],
        "rope": rows[-1, 4],
        "f_pendulum": rows[:, 5],
        "f_n_in": f_n_in,
        "t": t,
    }


def fmpy_run(ssp, ssd, window_start):
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet

    # fmpy's master does not apply the SSD's bindings: they are handed over as its set.
    # It sets a Boolean to `value != 0.0` (its literals are not converted), so a Boolean
    # goes as a Python bool.
    parameters = ParameterSet(name=parameter_set_name(ssd))
    literal = {"true": True, "false": False}
    parameters.parameters = [
        Parameter(name=f"{c}.{n}", type=kind, value=literal[value] if kind == "Boolean" else value)
        for (c, n), (kind, value) in bound(ssd).items()
    ]
    h = step_size(ssd)
    r = simulate_ssp(str(ssp), stop_time=stop_time(ssd), step_size=h, parameter_set=parameters)
    t = r["time"] + h  # the row of `time` holds the values after the step to time + h
    rows = np.column_stack([r[f"Crane.{v}"] for v in CRANE])
    return summary(t, rows, r["Shaper.f_n_in"], window_start)


def libcosim_run(ssp, ssd, window_start):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_ssp_file(str(ssp))
    crane = execution.slave_index_from_instance_name("Crane")
    shaper = execution.slave_index_from_instance_name("Shaper")
    vr = {v.name.decode(): v.reference for v in execution.slave_variables(crane)}
    f_in = {v.name.decode(): v.reference for v in execution.slave_variables(shaper)}["f_n_in"]
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    n = round(stop_time(ssd) / step_size(ssd))
    rows, f_n_in = [], []
    for _ in range(n):
        assert execution.step()
        rows.append(observer.last_real_values(crane, [vr[v] for v in CRANE]))
        f_n_in.append(observer.last_real_values(shaper, [f_in])[0])
    t = np.arange(1, n + 1) * step_size(ssd)
    return summary(t, np.array(rows), np.array(f_n_in), window_start)


def ecos_run(ssp, ssd, window_start):
    from ecospy.EcosSimulation import EcosSimulation

    h = step_size(ssd)
    simulation = EcosSimulation(ssp_path=str(ssp), step_size=h)
    try:
        simulation.init(parameter_set=parameter_set_name(ssd))
        n = round(stop_time(ssd) / h)
        rows, f_n_in = [], []
        for _ in range(n):
            simulation.step()
            rows.append([simulation.get_real(f"Crane::{v}") for v in CRANE])
            f_n_in.append(simulation.get_real("Shaper::f_n_in"))
        simulation.terminate()
    finally:
        simulation.free()
    t = np.arange(1, n + 1) * h
    return summary(t, np.array(rows), np.array(f_n_in), window_start)


ENGINES = {"fmpy": fmpy_run, "libcosim": libcosim_run, "ecos": ecos_run}


@pytest.fixture(scope="module")
def runs(ssp, ssd, study):
    start = study["tracking"].window_start
    return {name: run(ssp, ssd, start) for name, run in ENGINES.items()}


@pytest.fixture(scope="module")
def study():
    """examples/hoisting.py's runs of the same case, unshaped, and ZVD fixed for 2.5 m."""
    cases = [CASE, hoisting.Case("none", "unshaped"), hoisting.Case("ZVD", "fixed 2.5 m")]
    return dict(zip(("tracking", "unshaped", "fixed"), hoisting.parallel(hoisting.simulate, cases)))


def tolerance(study, axis):
    """A_1 omega h theta_unshaped, plus 1 % of the residual (see the module notes)."""
    omega = 2 * math.pi * hoisting.frequency(hoisting.L_END)
    unshaped = study["unshaped"].metrics(axis)["residual"]
    return A_1 * omega * hoisting.H * unshaped + 0.01 * study["tracking"].metrics(axis)["residual"]


@pytest.mark.parametrize("engine", ENGINES)
def test_each_engine_gives_the_studys_residual_and_the_carts_end_at_rest(engine, runs, study):
    run = runs[engine]
    for axis in (0, 1):
        expected = study["tracking"].metrics(axis)
        # Measured: 2.365e-4 rad (x) and 2.797e-4 rad (y) in all three engines against
        # hoisting.py's 2.648e-4 and 3.183e-4; the bound is 3.7e-5 and 4.6e-5 rad.
        assert abs(run["residual"][axis] - expected["residual"]) <= tolerance(study, axis), axis
        # At rest: within the hold error of the kinematic drive, 4 a_max h = 0.84 mm/s
        # (measured 0.03 mm/s in libcosim, 0.25 mm/s in fmpy and ecos).
        assert abs(run["velocity"][axis]) <= 4 * 0.105 * hoisting.H, axis
    assert run["rope"] == pytest.approx(hoisting.L_END, abs=1e-12)


@pytest.mark.parametrize("engine", ENGINES)
def test_the_loop_is_live(engine, runs):
    # During the hoist the shaper's f_n_in is the crane's f_pendulum of the same or the
    # previous communication point (where the engine samples it), to rounding, and it
    # rises from the 2.5 m rope's 0.3153 Hz to the 1.9 m rope's 0.3616 Hz.
    run = runs[engine]
    f_in, f_p = run["f_n_in"], run["f_pendulum"]
    hoist = (run["t"] > hoisting.HOIST_START - 0.2) & (run["t"] < hoisting.HOIST_START + 3.2)
    k = np.flatnonzero(hoist)
    lag = np.minimum(np.abs(f_in[k] - f_p[k]), np.abs(f_in[k] - f_p[k - 1]))
    assert lag.max() < 1e-12
    assert f_in[k[0]] == pytest.approx(hoisting.frequency(hoisting.L_START), abs=1e-6)
    assert f_in[-1] == pytest.approx(hoisting.frequency(hoisting.L_END), rel=1e-12)
    assert np.ptp(f_in[k]) > 0.04


def test_without_the_loop_the_shaper_stays_fixed(ssp, ssd_bytes, tmp_path, runs, study):
    # The same system without Crane.f_pendulum -> Shaper.f_n_in (and the f_n_in
    # connector): f_n_in keeps its start value, the 2.5 m rope's frequency, so the shaper
    # is ZVD fixed for 2.5 m. libcosim then gives hoisting.py's fixed-2.5 m residual
    # (0.070 deg, 0.043 deg) within the same bound, 3 to 5 times the looped system's.
    document = etree.fromstring(ssd_bytes)
    (connection,) = document.xpath("//ssd:Connection[@endConnector='f_n_in']", namespaces=NS)
    connection.getparent().remove(connection)
    (connector,) = document.xpath("//ssd:Component[@name='Shaper']//ssd:Connector[@name='f_n_in']", namespaces=NS)
    connector.getparent().remove(connector)
    variant = write_variant(ssp, document, tmp_path / "Unlooped.ssp")
    unlooped = libcosim_run(variant, document, study["tracking"].window_start)
    assert np.all(unlooped["f_n_in"] == unlooped["f_n_in"][0])
    for axis in (0, 1):
        fixed = study["fixed"].metrics(axis)["residual"]
        assert abs(unlooped["residual"][axis] - fixed) <= tolerance(study, axis) + 0.01 * fixed, axis
        assert unlooped["residual"][axis] > 2.5 * runs["libcosim"]["residual"][axis], axis


def variant(ssp, ssd_bytes, tmp_path, name, value):
    """A copy of the system with the Profile's Boolean binding `name` set to `value`."""
    document = etree.fromstring(ssd_bytes)
    (binding,) = document.xpath(
        f"//ssd:Component[@name='Profile']//ssv:Parameter[@name='{name}']/ssv:Boolean", namespaces=NS
    )
    binding.set("value", value)
    return write_variant(ssp, document, tmp_path / f"{name}-{value}.ssp"), document


def final_positions(path, document):
    """The carts' final positions in libcosim."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    execution = CosimExecution.from_ssp_file(str(path))
    crane = execution.slave_index_from_instance_name("Crane")
    vr = {v.name.decode(): v.reference for v in execution.slave_variables(crane)}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    assert execution.simulate_until(round(stop_time(document) * 1e9))
    return observer.last_real_values(crane, [vr["x"], vr["y"]])


def test_the_cruise_correction_ends_x_on_target_with_the_same_swing(ssp, ssd_bytes, tmp_path, runs, study):
    # Profile.extend_cruise = true: the shaper's shortfall (the travel its shrinking delays
    # lose, measured as they change) lengthens the profile's cruise until each axis brakes.
    # x brakes at 16.2 s, after the hoist: it ends on target, within 3 mm (the kinematic
    # drive's own hold error is 1 mm, see the fixed designs), against 97 mm short without;
    # its residual swing is unchanged (1 %). y brakes at 8.6 s, during the hoist: only the
    # shortfall lost by then is made up (it ends about 49 mm short instead of 97 mm).
    off = final_positions(*variant(ssp, ssd_bytes, tmp_path, "extend_cruise", "false"))
    path, document = variant(ssp, ssd_bytes, tmp_path, "extend_cruise", "true")
    on = final_positions(path, document)
    assert 8.0 - off[0] > 0.09 and 4.0 - off[1] > 0.09
    assert abs(on[0] - 8.0) < 0.003
    assert 0.0 < 4.0 - on[1] < 0.6 * (4.0 - off[1])
    corrected = libcosim_run(path, document, study["tracking"].window_start + 0.2)
    for axis in (0, 1):
        assert corrected["residual"][axis] <= 1.01 * runs["libcosim"]["residual"][axis], axis
