"""OverheadCrane.fmu with a hook block and rigging (m_hook, l_rigging): the two-mode plant,
checked from fmpy against the closed-form double pendulum, conservation laws and the
single pendulum it must stay without rigging."""

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from crane_reference import MODE, TABLE_1

G, L, M = TABLE_1["g"], TABLE_1["l"], TABLE_1["m"]
HOOK = {"m_hook": 700.0, "l_rigging": 1.0}  # 10 % of the payload on 1 m of rigging


def double_pendulum_frequencies(m1, m2, l1, l2, g=G):
    """The planar double pendulum's small-swing frequencies in Hz (carts held): the roots of
    det(K - w^2 M) with M = [[(m1 + m2) l1^2, m2 l1 l2], [m2 l1 l2, m2 l2^2]] and
    K = diag((m1 + m2) g l1, m2 g l2), by numpy's eigenvalue solver."""
    mass = np.array([[(m1 + m2) * l1**2, m2 * l1 * l2], [m2 * l1 * l2, m2 * l2**2]])
    stiffness = np.diag([(m1 + m2) * g * l1, m2 * g * l2])
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(mass, stiffness)).real)
    return np.sqrt(w2) / (2 * math.pi)


def run(m, t_end, h, names):
    vrs = [m.vr[n] for n in names]
    rows = []
    for k in range(round(t_end / h)):
        m.slave.doStep(k * h, h)
        rows.append(m.slave.getReal(vrs))
    return np.array(rows)


def test_the_mode_frequencies_are_the_double_pendulums(master):
    m = master("OverheadCrane").start(HOOK)
    expected = double_pendulum_frequencies(700.0, M, L, 1.0)
    assert [m.real("f_mode1"), m.real("f_mode2")] == pytest.approx(expected, rel=1e-12)
    # 0.269 Hz (near a 3.5 m pendulum's 0.2665 Hz) and 1.938 Hz.
    assert expected == pytest.approx([0.2690, 1.9376], abs=1e-4)


def test_the_first_mode_swings_at_f_mode1(master):
    # Started with the rigging in line with the rope at 0.01 rad, carts held (kinematic,
    # a = 0): that is close to the first mode's shape (the eigenvector's phi / theta is near
    # 1 for a light hook), so theta_x, smoothed over the second mode's period, crosses zero
    # every half period of f_mode1.
    m1, m2, l1, l2 = 700.0, M, L, 1.0
    mass = np.array([[(m1 + m2) * l1**2, m2 * l1 * l2], [m2 * l1 * l2, m2 * l2**2]])
    stiffness = np.diag([(m1 + m2) * G * l1, m2 * G * l2])
    w2, vectors = np.linalg.eig(np.linalg.solve(mass, stiffness))
    first = vectors[:, np.argmin(w2)]
    assert first[1] / first[0] == pytest.approx(1.0, abs=0.1)
    m = master("OverheadCrane").start({**HOOK, "mode": MODE["kinematic"], "theta_x_0": 0.01})
    h = 0.005
    theta, = run(m, 40.0, h, ["theta_x"]).T
    # Low-pass by a moving average over one period of the second mode (0.516 s), which
    # removes it; then zero crossings.
    window = int(round(1 / (1.9376 * h)))
    smooth = np.convolve(theta, np.ones(window) / window, mode="valid")
    t = (np.arange(len(smooth)) + (window + 1) / 2) * h
    k = np.nonzero(np.sign(smooth[:-1]) != np.sign(smooth[1:]))[0]
    crossings = t[k] - smooth[k] * h / (smooth[k + 1] - smooth[k])
    period = 2 * (crossings[-1] - crossings[0]) / (len(crossings) - 1)
    assert 1 / period == pytest.approx(m.real("f_mode1"), rel=2e-3)


def test_free_swing_conserves_energy_with_the_hook(master):
    # Force mode without force: E (carts, hook and payload) constant while both modes swing.
    m = master("OverheadCrane").start({**HOOK, "mode": MODE["force"], "theta_x_0": 0.2, "theta_y_0": -0.1})
    e0 = m.real("E")
    energies, = run(m, 20.0, 0.01, ["E"]).T
    scale = (700.0 + M) * G * (L + 1.0) * (1 - math.cos(0.2))  # the swing's energy
    assert np.max(np.abs(energies - e0)) < 1e-6 * scale


def test_at_rest_the_payload_hangs_below_the_hook_and_the_rope_holds_both(master):
    m = master("OverheadCrane").start(HOOK)
    assert m.real("z_p") == pytest.approx(-(L + 1.0), abs=1e-15)
    assert m.real("T_rope") == pytest.approx((700.0 + M) * G, rel=1e-14)
    assert m.real("phi_x") == 0.0 and m.real("f_mode2") > m.real("f_mode1")


def test_without_rigging_the_crane_is_the_single_pendulum(master):
    # Defaults (m_hook = 0, l_rigging = 0): phi follows theta, f_mode1 is f_pendulum, no
    # second mode; a hook without rigging adds its mass to the payload.
    m = master("OverheadCrane").start({"theta_x_0": 0.1})
    rows = run(m, 2.0, 0.01, ["theta_x", "phi_x", "f_mode1", "f_pendulum", "f_mode2"])
    np.testing.assert_array_equal(rows[:, 0], rows[:, 1])
    np.testing.assert_array_equal(rows[:, 2], rows[:, 3])
    assert np.all(rows[:, 4] == 0.0)
    with_hook = master("OverheadCrane", "hook").start({"theta_x_0": 0.1, "m_hook": 700.0})
    heavier = master("OverheadCrane", "heavier").start({"theta_x_0": 0.1, "m": M + 700.0})
    a = run(with_hook, 2.0, 0.01, ["x", "theta_x", "E"])
    b = run(heavier, 2.0, 0.01, ["x", "theta_x", "E"])
    np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize(
    "parameters, expected",
    [
        ({"l_rigging": 1.0}, "m_hook = 0 is not allowed: the allowed range is (0, inf) with rigging"),
        ({"m_hook": 700.0, "l_rigging": 25.0}, "l_rigging = 25 is not allowed: the allowed range is [0, l_max] = [0, 20]"),
    ],
)
def test_bad_rigging_is_refused_at_exit_with_the_reason(master, parameters, expected):
    m = master("OverheadCrane")
    with pytest.raises(FMICallException) as e:
        m.start(parameters)
    assert "fmi2ExitInitializationMode" in str(e.value)
    assert any(expected in text for _, _, text, _ in m.errors()), m.errors()


def test_a_negative_hook_mass_is_refused_when_set(master):
    m = master("OverheadCrane")
    with pytest.raises(FMICallException) as e:
        m.start({"m_hook": -1.0})
    assert "fmi2SetReal" in str(e.value)
    assert any("m_hook = -1 is not allowed" in text for _, _, text, _ in m.errors())
