"""examples/work_precision.py compares the Rust crane with scipy on a numpy RHS written
from DESIGN.md: check that the two are the same ODE. Both problems, integrated tightly over
a few seconds (our DP and scipy DOP853 at rtol = 1e-13), must agree in all 8 states."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import work_precision as wp

T = 5.0  # s: long enough for the `paper` drive to leave saturation on both axes
TOLERANCE = 1e-9  # agreement of every state (m, rad, m/s, rad/s)


@pytest.fixture(scope="module")
def rust():
    """The Rust example's reference lines over T (built by cargo run --release)."""
    return {r["problem"]: r for r in wp.rust_runs("--t-end", str(T), "--reference-only")}


@pytest.mark.parametrize("problem", list(wp.PROBLEMS))
def test_numpy_rhs_is_the_rust_crane(rust, problem):
    ours = rust[problem]
    assert ours["t_end"] == T and ours["rhs_evaluations"] > 1000
    theirs = wp.scipy_run(problem, "DOP853", wp.REFERENCE_RTOL, t_end=T)
    diff = np.abs(np.asarray(ours["state"]) - np.asarray(theirs["state"]))
    assert diff.max() < TOLERANCE, f"{problem}: states differ by {diff}"
    # Not a trivial agreement: the crane has moved and swung far from its start.
    assert np.abs(np.asarray(ours["state"]) - wp.PROBLEMS[problem][1]).max() > 0.1


def test_saturation_is_exercised_and_resolved(rust):
    """The `paper` run switches between the saturated and the linear PD law on both axes,
    and the agreement would not survive a 0.1 % different force limit."""
    drive, s0 = wp.PROBLEMS["paper"]
    sol = solve_ivp(wp.rhs("paper"), (0.0, T), s0, method="DOP853", rtol=1e-10, atol=1e-12,
                    t_eval=np.linspace(0.0, T, 1001))
    forces = np.array([wp.pd_forces(drive, s, np.inf) for s in sol.y.T])
    saturated = np.abs(forces) > wp.F_MAX
    assert saturated.any(axis=0).all() and (~saturated).any(axis=0).all()
    other = wp.scipy_run("paper", "DOP853", wp.REFERENCE_RTOL, t_end=T, f_max=wp.F_MAX * 1.001)
    diff = np.abs(np.asarray(rust["paper"]["state"]) - np.asarray(other["state"]))
    assert diff.max() > 1e3 * TOLERANCE
