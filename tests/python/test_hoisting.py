"""Hoisting during travel (examples/hoisting.py): the tracking shaper against fixed designs.

The rope is shortened from 2.5 m to 1.9 m while the carts move, so no fixed design is
right for the whole move: the one for 2.5 m misses the swing excited after the hoist, the
one for 1.9 m the swing excited before it. The tracking shaper follows the crane's
f_pendulum and keeps each impulse at its phase of the pendulum.
"""

import math

import pytest

import hoisting
from hoisting import Case


@pytest.fixture(scope="module")
def runs():
    return hoisting.study()


def metric(runs, design, variant, axis, name):
    return runs[Case(design, variant)].metrics(axis)[name]


def better_fixed(runs, design, axis):
    return min(metric(runs, design, v, axis, "residual") for v in ("fixed 2.5 m", "fixed 1.9 m"))


# The hold of the piecewise-constant shaped acceleration over a communication step moves
# each of its corners by less than a step; the four corners of each profile axis, each
# split into at most three impulses, bound the carts' final velocity error by
# 4 a_max H = 8.4e-4 m/s whatever the shaper (the unshaped run shows the same size).
HOLD_VELOCITY_ERROR = 4 * 0.105 * hoisting.H


@pytest.mark.parametrize("axis", [0, 1])
@pytest.mark.parametrize("design, factor", [("ZV", 3.0), ("ZVD", 2.0)])
def test_jacobian_tracking_beats_the_better_fixed_design(runs, design, factor, axis):
    tracked = metric(runs, design, "tracking (Jacobian)", axis, "residual")
    assert tracked * factor <= better_fixed(runs, design, axis)


@pytest.mark.parametrize("axis", [0, 1])
def test_plain_tracking_of_zvd_beats_the_better_fixed_design_three_times(runs, axis):
    tracked = metric(runs, "ZVD", "tracking (plain)", axis, "residual")
    assert tracked * 3.0 <= better_fixed(runs, "ZVD", axis)


@pytest.mark.parametrize("axis", [0, 1])
@pytest.mark.parametrize("design", ["ZV", "ZVD", "EI"])
def test_the_jacobian_form_leaves_the_carts_at_rest_and_the_plain_form_does_not(runs, design, axis):
    # The Jacobian form keeps the integral of the shaped acceleration (the velocity change
    # of the move, zero): the carts end at rest up to the hold error. The plain form keeps
    # a settled acceleration instead; the acceleration's integral is changed by the share
    # of each impulse that is stretched or squeezed while the rope moves.
    jacobian = metric(runs, design, "tracking (Jacobian)", axis, "final_velocity")
    plain = metric(runs, design, "tracking (plain)", axis, "final_velocity")
    assert abs(jacobian) <= HOLD_VELOCITY_ERROR
    assert abs(plain) > 2 * HOLD_VELOCITY_ERROR


def test_fixed_designs_and_the_unshaped_move_end_at_rest_at_the_target(runs):
    # Fixed delays preserve both integrals: velocity back to zero, the 8 m and 4 m reached,
    # up to the hold error (over the remaining 40 s it moves the carts by < 40 s * 8.4e-4).
    for case in [Case("none", "unshaped")] + [Case(d, v) for d in ("ZV", "ZVD") for v in ("fixed 2.5 m", "fixed 1.9 m")]:
        for axis in (0, 1):
            m = runs[case].metrics(axis)
            assert abs(m["final_velocity"]) <= HOLD_VELOCITY_ERROR, case
            assert abs(m["position_error"]) <= 40.0 * HOLD_VELOCITY_ERROR, case


@pytest.mark.parametrize("axis", [0, 1])
def test_the_band_si_keeps_the_swing_below_v_tol_of_the_unshaped_move(runs, axis):
    # SI for [f(2.5 m), f(1.9 m)] holds V <= 5 % at every rope length of the hoist, so the
    # swing excited before, during and after it stays below 5 % of the unshaped swing
    # (measured 1.9 % and 3.4 %), with fixed delays: the carts end at rest on target.
    si = runs[Case("SI", hoisting.BAND)].metrics(axis)
    unshaped = runs[Case("none", "unshaped")].metrics(axis)
    assert si["residual"] <= hoisting.V_TOL * unshaped["residual"]
    assert abs(si["final_velocity"]) <= HOLD_VELOCITY_ERROR
    assert abs(si["position_error"]) <= 40.0 * HOLD_VELOCITY_ERROR


def test_the_band_si_is_shorter_than_zvd(runs):
    # Its reference ends 0.73 s before ZVD's (2.44 s against one period at 2.5 m, 3.17 s).
    si = runs[Case("SI", hoisting.BAND)].window_start
    zvd = runs[Case("ZVD", "fixed 2.5 m")].window_start
    assert si < zvd - 0.5


def test_the_rope_ends_at_1_9_m(runs):
    # The rope speed, 0.2 m/s for 3 s with blends centred on the ends, moves the rope 0.6 m.
    for run in runs.values():
        assert run.rope[-1] == pytest.approx(1.9, abs=1e-6)


def test_the_table_reports_every_case_and_axis(runs):
    rows = hoisting.table(runs)
    assert len(rows) == 2 * len(hoisting.cases())
    assert {r["variant"] for r in rows} >= set(hoisting.VARIANTS)
    for r in rows:
        assert math.isfinite(r["residual_deg"]) and math.isfinite(r["position_error_mm"])
