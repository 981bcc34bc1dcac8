"""The paper's claims, checked on the co-simulation of examples/paper.py
(MotionProfile -> InputShaper -> OverheadCrane, the shaper designed for l = 2.5 m)."""

import functools
import math
import os
import pickle

import numpy as np
import pytest

import paper


@pytest.fixture(scope="module")
def runs():
    return paper.study()


def residual(runs, shaper, drive, axis, window=paper.RESIDUAL_WINDOW, **plant):
    return runs[paper.Case(shaper, drive, **plant)].metrics(axis, window)["residual"]


def v(design, ratio):
    """V(omega/omega_n) at zeta = 0 from the closed-form impulses (DESIGN.md section 3)."""
    return paper.sensitivity(design, [ratio])[0]


@pytest.mark.parametrize("axis", [0, 1])
@pytest.mark.parametrize("drive", ["PD", "kinematic"])
def test_matched_zv_and_ei_cut_the_residual_below_10_percent(runs, drive, axis):
    unshaped = residual(runs, "none", drive, axis)
    for shaper in ("ZV", "EI"):
        assert residual(runs, shaper, drive, axis) < 0.10 * unshaped, shaper


@pytest.mark.parametrize("axis", [0, 1])
@pytest.mark.parametrize("drive", ["PD", "kinematic"])
def test_with_the_rope_at_1_9_m_ei_beats_zv_five_times(runs, drive, axis):
    # V(1.147) is 22.9 % for ZV and 0.5 % for EI: a factor of 40 in the linear theory.
    zv = residual(runs, "ZV", drive, axis, l=1.9)
    ei = residual(runs, "EI", drive, axis, l=1.9)
    assert ei * 5 <= zv


@pytest.mark.parametrize("axis", [0, 1])
@pytest.mark.parametrize("m", [3500.0, 10500.0])
def test_a_50_percent_payload_change_moves_the_ei_residual_by_less_than_15_percent(runs, m, axis):
    nominal = residual(runs, "EI", "PD", axis)
    changed = residual(runs, "EI", "PD", axis, m=m)
    assert abs(changed - nominal) < 0.15 * nominal


@pytest.mark.parametrize("axis", [0, 1])
@pytest.mark.parametrize("shaper, l", [("EI", 2.5), ("ZV", 1.9), ("ZVD", 1.9), ("EI", 1.9)])
def test_kinematic_residual_ratio_is_the_sensitivity_function(runs, shaper, l, axis):
    # With the ideal drive the pendulum is linear for these small angles, and the shaped
    # acceleration is the convolution of the unshaped one with the impulses: the residual
    # ratio is V(omega/omega_n) with omega/omega_n = sqrt(2.5 / l). The amplitude is read
    # over the first period after the move: over 70 s the spherical pendulum's slow
    # precession (an effect of the angles squared, beyond the linear theory) moves the
    # unshaped swing between the axes by a few per cent.
    period = 2 * math.pi * math.sqrt(l / paper.G)
    shaped = residual(runs, shaper, "kinematic", axis, window=period, l=l)
    ratio = shaped / residual(runs, "none", "kinematic", axis, window=period, l=l)
    assert ratio == pytest.approx(v(shaper, math.sqrt(paper.L_DESIGN / l)), rel=0.03)


@pytest.mark.parametrize("axis", [0, 1])
@pytest.mark.parametrize("shaper", ["ZV", "ZVD"])
def test_kinematic_zv_and_zvd_matched_leave_almost_nothing(runs, shaper, axis):
    # V(1) = 0 for the ZV family: only the pendulum's nonlinearity remains.
    assert residual(runs, shaper, "kinematic", axis) < 5e-4 * residual(runs, "none", "kinematic", axis)


def test_the_table_reports_every_case_and_axis(runs):
    rows = paper.table(runs)
    assert len(rows) == 2 * len(paper.cases())
    unshaped = [r for r in rows if r["shaper"] == "none"]
    assert all(r["residual_pct_of_unshaped"] == 100.0 for r in unshaped)
    # Move duration: the 8 m profile takes 5 s + 10.238 s + 5 s = 20.238 s; EI and ZVD add
    # one period 1 / f_n = 3.172 s, ZV half of it (the table rounds to 1 ms).
    durations = {r["shaper"]: r["move_duration_s"] for r in rows if r["l_m"] == 2.5 and r["m_kg"] == 7000.0}
    profile = 2 * 5.0 + (8.0 - 0.525 * 5.0) / 0.525
    assert durations["none"] == pytest.approx(profile, abs=6e-4)
    assert durations["EI"] == pytest.approx(profile + 1 / paper.F_N_DESIGN, abs=6e-4)
    assert durations["ZV"] == pytest.approx(profile + 0.5 / paper.F_N_DESIGN, abs=6e-4)


def test_missing_fmu_is_a_clear_error_not_a_traceback(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(paper, "FMU_DIR", tmp_path)
    assert paper.main(["--out", str(tmp_path / "out")]) == 1
    err = capsys.readouterr().err
    assert "MotionProfile.fmu is missing" in err and "scripts/build-fmus" in err


def test_refused_parameter_is_a_clear_error_naming_it():
    with pytest.raises(paper.StudyError, match=r"InputShaper.fmu refused its parameters: .*f_n = -1"):
        paper.simulate(paper.Case("ZV", "PD"), f_n=-1.0, stop_time=1.0)


# Cases of both drives, matched and not, in an order the pool must keep.
POOLED = [
    paper.Case("EI", "PD", l=1.9),
    paper.Case("none", "kinematic"),
    paper.Case("ZV", "PD", m=3500.0),
    paper.Case("ZVD", "kinematic", l=1.9),
]
SIGNALS = ("time", "reference", "theta", "position")


def assert_same_run(a, b):
    assert a.case == b.case and a.reference_end == b.reference_end
    for signal in SIGNALS:
        assert np.array_equal(getattr(a, signal), getattr(b, signal)), (a.case, signal)


def test_the_pool_gives_the_serial_masters_runs_in_the_cases_order():
    result = paper.run_study(POOLED, workers=2)
    assert list(result.runs) == POOLED and list(result.times) == POOLED
    # Run in worker processes, not in this one; each case timed.
    assert os.getpid() not in result.pids.values() and 1 <= result.workers <= 2
    assert all(t > 0 for t in result.times.values())
    for case, run in result.runs.items():
        assert_same_run(run, paper.simulate(case))
    assert paper.study(POOLED[:1], workers=1).keys() == {POOLED[0]}


def test_the_raw_call_loop_gives_fmpys_numbers_bit_for_bit(monkeypatch):
    # record's loop straight into the FMUs' libraries against the one through fmpy's
    # getReal, setReal and doStep (taken when the slaves are not plain FMU2Slaves).
    fast = [paper.simulate(case) for case in POOLED[:2]]
    monkeypatch.setattr(paper, "_fmi2_calls", lambda slaves: None)
    for run, case in zip(fast, POOLED[:2]):
        assert_same_run(run, paper.simulate(case))
    assert np.max(np.abs(fast[0].theta)) > 1e-3  # the run swung: not a comparison of zeros


def test_a_diverging_step_stops_the_case_with_the_fmus_message_also_from_the_pool():
    diverging = {"OverheadCrane": {"K_p_x": 1e300}}
    simulate = functools.partial(paper.simulate, stop_time=1.0, extra=diverging)
    with pytest.raises(paper.StudyError, match=r"OverheadCrane.fmu stopped: fmi2DoStep: .* NaN or infinite"):
        simulate(paper.Case("EI", "PD"))
    with pytest.raises(paper.StudyError, match=r"OverheadCrane.fmu stopped: fmi2DoStep: .* NaN or infinite"):
        paper.parallel(simulate, POOLED[:1] + [paper.Case("ZV", "PD")], workers=2)
    # fmpy's exception, should one escape a worker, reaches the parent whole.
    e = pickle.loads(pickle.dumps(paper.FMICallException("fmi2DoStep", 2)))
    assert (e.function, e.status) == ("fmi2DoStep", 2)


def test_the_timing_is_measured():
    result = paper.run_study(POOLED, workers=2)
    text = paper.timing(result)
    assert f"{len(POOLED)} cases in {result.wall:.2f} s wall on {result.workers} worker" in text
    b = paper.breakdown(POOLED[0])
    # 9416 communication points: 5 reads and writes at each, 3 steps between them.
    n = int(round(paper.STOP_TIME / paper.H))
    assert b["calls"] == 5 * (n + 1) + 3 * n
    # Fractions of a separate plain run: positive, their sum only about 1 on a busy machine.
    assert set(b["fmu"]) == {"getReal", "setReal", "doStep"} and all(f > 0 for f in b["fmu"].values())
    assert b["ctypes"] > 0 and b["loading"] > 0 and b["wall"] > 0
