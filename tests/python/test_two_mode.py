"""Two swing modes (examples/two_mode.py): a hook with the payload on rigging below it.

A shaper for the first mode alone leaves the second swinging; the convolved two-mode ZV
cancels both on the plant it was designed for; SI over both modes' bands (+-10 %) holds
both within V_tol also when the hoist rope is 15 % longer than designed, where the
two-mode ZV does not.
"""

import pytest

import two_mode
from two_mode import Case


@pytest.fixture(scope="module")
def runs():
    return two_mode.study()


def percentages(runs, rig, design, rope):
    """The residual of the hook and the payload on both axes, % of the unshaped run."""
    row = next(r for r in two_mode.table(runs) if (r["rig"], r["shaper"], r["rope"]) == (rig, design, rope))
    return [row[f"{name}_{axis}_pct"] for name in ("hook", "payload") for axis in "xy"]


@pytest.mark.parametrize("rig", list(two_mode.RIGS))
def test_the_two_mode_zv_cancels_both_modes_on_the_plant_it_was_designed_for(runs, rig):
    # Measured 0.11-0.13 % (10 % hook) and 0.2 % (30 % hook): the remainder is the
    # crane's hold of the shaped acceleration over each 5 ms step.
    assert max(percentages(runs, rig, "ZV both modes", "as designed")) <= 0.5


@pytest.mark.parametrize("rig", list(two_mode.RIGS))
def test_a_shaper_for_mode_1_alone_leaves_the_second_mode(runs, rig):
    # ZV on mode 1 only leaves 0.8-2.4 % (10 % hook) and 6-10 % (30 % hook): at least five
    # times the two-mode ZV on every angle.
    one = percentages(runs, rig, "ZV mode 1", "as designed")
    both = percentages(runs, rig, "ZV both modes", "as designed")
    assert all(a >= 5 * b for a, b in zip(one, both)), (one, both)


@pytest.mark.parametrize("rig", list(two_mode.RIGS))
@pytest.mark.parametrize("rope", list(two_mode.ROPES))
def test_si_over_both_bands_holds_both_modes_within_v_tol(runs, rig, rope):
    # With the rope 15 % longer the modes move by -5.0 % and -1.8 % (10 % hook) and by
    # -4.0 % and -2.9 % (30 % hook): inside the +-10 % bands.
    assert max(percentages(runs, rig, "SI both bands", rope)) <= 100 * two_mode.V_TOL


@pytest.mark.parametrize("rig", list(two_mode.RIGS))
def test_with_the_rope_15_percent_longer_si_beats_the_two_mode_zv_three_times(runs, rig):
    # Measured 1.1-1.3 % against 6.7-7.6 % (10 % hook), 0.6 % against 5.6 % (30 % hook);
    # SI pays with time: 3.6 and 4.0 s against 2.1 and 2.6 s.
    si = percentages(runs, rig, "SI both bands", "rope +15 %")
    zv = percentages(runs, rig, "ZV both modes", "rope +15 %")
    assert all(3 * a <= b for a, b in zip(si, zv)), (si, zv)
    durations = {d: runs[Case(rig, d, "as designed")].duration for d in ("ZV both modes", "SI both bands")}
    assert durations["SI both bands"] > durations["ZV both modes"]


def test_the_shapers_are_designed_for_the_cranes_modes(runs):
    # 10 % hook on 1 m: 0.2690 and 1.9376 Hz; 30 % hook on 2 m: 0.2425 and 0.9541 Hz; the
    # two-mode ZV lasts the sum of their half periods.
    expected = {"hook 10 %, rigging 1 m": (0.2690, 1.9376), "hook 30 %, rigging 2 m": (0.2425, 0.9541)}
    for case, run in runs.items():
        assert run.modes == pytest.approx(expected[case.rig], abs=1e-4)
        if case.design == "ZV both modes":
            assert run.duration == pytest.approx(0.5 / run.modes[0] + 0.5 / run.modes[1], rel=1e-12)
