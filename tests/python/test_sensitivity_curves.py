"""scripts/sensitivity's two steps (the Rust example, then the plot) into a temporary
directory, checked against numpy evaluations of V independent of the Rust code."""

import csv
import math
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT
from designs_reference import reference
from shaper_closed_form import ITEMS, impulses

# The designs for one frequency, in enumeration order (SI, designed for a band, has no curve
# per design frequency).
FREQUENCY_DESIGNS = [name for name in ITEMS if name != "SI"]

DETUNED = 1.147  # the rope at 1.9 m with the shaper designed for 2.5 m (DESIGN.md)


def run(out, *options):
    """The example then the plot script, as scripts/sensitivity runs them; returns stderr."""
    done = subprocess.run(
        ["cargo", "run", "--quiet", "--release", "--locked", "--example", "sensitivity_curves", "--",
         "--out", str(out), *options],
        cwd=ROOT, capture_output=True, text=True, check=True,
    )
    assert done.stdout.strip() == str(out)
    subprocess.run([sys.executable, str(ROOT / "examples" / "sensitivity_plot.py"), str(out)], check=True,
                   capture_output=True)
    return done.stderr


def read(out):
    with open(out / "sensitivity.csv", newline="") as f:
        header = next(csv.reader(f))
    data = np.loadtxt(out / "sensitivity.csv", delimiter=",", skiprows=1)
    with open(out / "designs.csv", newline="") as f:
        designs = {row["design"]: row for row in csv.DictReader(f)}
    return header, data, designs


def v_numpy(design, ratio, zeta, v_tol=0.05):
    """DESIGN.md's V at omega/omega_n = ratio, with f_n = 1 Hz (times in periods)."""
    if design in ("MZV", "SinghoseEI", "TwoHumpEI", "ThreeHumpEI"):
        a, periods = reference(design, zeta, v_tol)
        t = periods / math.sqrt(1 - zeta * zeta)
    else:
        assert zeta == 0, "shaper_closed_form has the undamped z-domain designs only"
        a, t = impulses(design, 1.0, v_tol)
    s = 2 * math.pi * np.asarray(ratio)[:, None] * complex(zeta, math.sqrt(1 - zeta * zeta))
    return np.abs(np.exp(s * (t - t[-1])) @ a)


@pytest.fixture(scope="module")
def undamped(tmp_path_factory):
    out = tmp_path_factory.mktemp("sensitivity")
    stderr = run(out)
    return out, stderr


def test_csv_has_every_design_on_a_grid_through_one(undamped):
    out, stderr = undamped
    header, data, designs = read(out)
    assert header == ["omega/omega_n"] + FREQUENCY_DESIGNS, "every design, in enumeration order"
    assert stderr == "", "nothing is refused at zeta = 0, V_tol = 5 %"
    np.testing.assert_array_equal(data[:, 0], np.arange(len(data)) / 500)
    assert data[-1, 0] == 2.0 and list(designs) == FREQUENCY_DESIGNS


def test_curves_are_the_independent_numpy_evaluation(undamped):
    out, _ = undamped
    header, data, _ = read(out)
    for k, design in enumerate(header[1:], start=1):
        np.testing.assert_allclose(data[:, k], v_numpy(design, data[:, 0], 0.0), rtol=0, atol=1e-12,
                                   err_msg=design)


def test_reference_values_with_the_rope_at_1_9_m(undamped):
    # DESIGN.md at omega/omega_n = 1.147: ZV 22.9 %, ZVD 5.2 %, EI 0.5 % (printed to 0.1 %);
    # 1.147 lies between grid points 1.146 and 1.148, interpolation moves V by < 1e-4.
    out, _ = undamped
    header, data, _ = read(out)
    for design, expected in [("ZV", 0.229), ("ZVD", 0.052), ("EI", 0.005)]:
        v = np.interp(DETUNED, data[:, 0], data[:, header.index(design)])
        assert v == pytest.approx(expected, abs=5e-4), design


def test_zero_vibration_designs_have_their_minimum_at_the_design_frequency(undamped):
    # Within 0.9 .. 1.1 omega_n every zero-vibration design is lowest at exactly 1, where V = 0.
    out, _ = undamped
    header, data, _ = read(out)
    near = (data[:, 0] >= 0.9) & (data[:, 0] <= 1.1)
    for design in ["ZV", "ZVD", "ZVDD", "ZVDDD", "MZV", "TwoHumpEI"]:
        column = data[near, header.index(design)]
        assert data[near, 0][np.argmin(column)] == 1.0, design
        assert column.min() < 1e-12, design


def test_designs_csv_reports_what_the_numpy_curve_gives(undamped):
    # V(omega_n) from numpy, and I_5% against the width of the numpy curve's 5 % band around 1
    # on a 1e-5 grid; at zeta = 0 the durations are the designs' in periods.
    out, _ = undamped
    _, _, designs = read(out)
    ratio = np.arange(0.0, 3.0, 1e-5)
    for design, row in designs.items():
        assert float(row["V_design"]) == pytest.approx(v_numpy(design, [1.0], 0.0)[0], abs=1e-12)
        inside = v_numpy(design, ratio, 0.0) <= 0.05 * (1 + 1e-9)
        i = 100_000
        lo, hi = i, i
        while inside[i] and lo > 0 and inside[lo - 1]:
            lo -= 1
        while inside[i] and inside[hi + 1]:
            hi += 1
        width = ratio[hi] - ratio[lo] if inside[i] else 0.0
        assert float(row["I_5"]) == pytest.approx(width, abs=3e-5), design
    durations = {d: float(r["duration_periods"]) for d, r in designs.items()}
    assert durations == pytest.approx({"none": 0, "ZV": 0.5, "ZVD": 1, "ZVDD": 1.5, "ZVDDD": 2, "EI": 1,
                                       "MZV": 0.75, "SinghoseEI": 1, "TwoHumpEI": 1.5, "ThreeHumpEI": 2})


def test_png_is_written(undamped):
    out, _ = undamped
    assert (out / "sensitivity.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_designs_refused_at_the_damping_are_left_out_with_a_note(tmp_path):
    stderr = run(tmp_path, "--zeta", "0.25")
    header, data, _ = read(tmp_path)
    assert "ThreeHumpEI" not in header and "TwoHumpEI" in header
    assert "ThreeHumpEI left out: zeta = 0.25" in stderr and "[0, 0.2]" in stderr
    # The damped two-hump EI is the published fit made exact: V(omega_n) = 0 (the fit alone
    # leaves 0.009 at zeta = 0.25), and its curve stays within 0.03 of the fit's.
    curve = data[:, header.index("TwoHumpEI")]
    assert curve[np.isclose(data[:, 0], 1.0)][0] < 1e-9
    assert v_numpy("TwoHumpEI", [1.0], 0.25)[0] > 0.008
    np.testing.assert_allclose(curve, v_numpy("TwoHumpEI", data[:, 0], 0.25), rtol=0, atol=0.03)
    assert (tmp_path / "sensitivity.png").is_file()
