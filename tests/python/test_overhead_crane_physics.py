"""OverheadCrane.fmu against physics: the pendulum period, the linear model's residual swing,
an independent nonlinear solution, conservation laws, independence of the communication step,
RK4's order and the position loop."""

import math

import numpy as np
import pytest

from crane_reference import (
    MODE,
    SOLVER,
    STATE,
    TABLE_1,
    energy,
    force_mode,
    momentum,
    omega_n,
    trapezoid_residual,
)

G, L, M = TABLE_1["g"], TABLE_1["l"], TABLE_1["m"]


def set_inputs(m, values, slopes=None):
    """Set inputs {name: value} and, if given, their time derivatives {name: slope}."""
    names = list(values)
    m.slave.setReal([m.vr[n] for n in names], [float(values[n]) for n in names])
    if slopes:
        names = list(slopes)
        m.slave.setRealInputDerivatives([m.vr[n] for n in names], [1] * len(names), [float(slopes[n]) for n in names])


def free_run(m, t_end, h, names=STATE):
    """Step m from 0 to t_end in steps of h with the inputs left alone; the values of `names`
    after each step, one row per step, with the time in column 0."""
    vrs = [m.vr[n] for n in names]
    rows = []
    for k in range(round(t_end / h)):
        m.slave.doStep(k * h, h)
        rows.append([(k + 1) * h, *m.slave.getReal(vrs)])
    return np.array(rows)


def test_small_angle_free_swing_has_the_period_2_pi_sqrt_l_over_g(master):
    # Kinematic mode with a = 0 holds the cart, so theta_x is a simple pendulum: period
    # 2 pi sqrt(2.5 / 9.81) = 3.171870 s. At 0.01 rad the amplitude correction theta_0^2 / 16
    # is 6e-6, well inside 1e-4. Zero crossings are interpolated linearly between the 10 ms
    # samples (error ~ (w h)^2 h / 6 ~ 1e-6 s per crossing); measured relative error 6.2e-6.
    m = master("OverheadCrane").start({"mode": MODE["kinematic"], "theta_x_0": 0.01})
    t, theta = free_run(m, 32.0, 0.01, ["theta_x"]).T
    k = np.nonzero(np.sign(theta[:-1]) != np.sign(theta[1:]))[0]
    crossings = t[k] - theta[k] * (t[k + 1] - t[k]) / (theta[k + 1] - theta[k])
    period = 2.0 * (crossings[-1] - crossings[0]) / (len(crossings) - 1)
    expected = 2.0 * math.pi * math.sqrt(L / G)
    assert len(crossings) >= 19
    assert period == pytest.approx(expected, rel=1e-4)


@pytest.mark.parametrize("t_a, t_c", [(2.0, 3.0), (1.5, 0.7), (4.0, 6.3)])
def test_residual_swing_after_a_trapezoidal_move_matches_the_linear_closed_form(master, t_a, t_c):
    # Kinematic mode, x axis only: a_x = +a for t_a, 0 for t_c, -a for t_a. The linear
    # pendulum is left swinging with amplitude (a/g) |2 sin(w t_a/2)| |2 sin(w (t_a+t_c)/2)|;
    # a = 0.02 m/s^2 keeps it below 0.01 rad, where the nonlinear terms are ~1e-5 relative.
    # The amplitude is measured as sqrt(theta^2 + (omega/w)^2) over 5 s after the move;
    # measured agreement within 3e-6 for all three moves, well inside the 0.5 % asked.
    a, h = 0.02, 0.01
    m = master("OverheadCrane").start({"mode": MODE["kinematic"]})
    n_a, n_c = round(t_a / h), round(t_c / h)
    profile = [a] * n_a + [0.0] * n_c + [-a] * n_a
    for k, acc in enumerate(profile):
        set_inputs(m, {"a_x": acc})
        m.slave.doStep(k * h, h)
    set_inputs(m, {"a_x": 0.0})
    t0 = len(profile) * h
    amplitudes = []
    for k in range(500):
        m.slave.doStep(t0 + k * h, h)
        theta, rate = m.real("theta_x", "omega_x")
        amplitudes.append(math.hypot(theta, rate / omega_n()))
    expected = trapezoid_residual(a, G, omega_n(), t_a, t_c)
    assert m.real("v_x") == pytest.approx(0.0, abs=1e-12), "the cart is at rest after the move"
    assert m.real("x") == pytest.approx(a * t_a * (t_a + t_c), rel=1e-9)
    assert np.mean(amplitudes) == pytest.approx(expected, rel=5e-3)
    assert max(amplitudes) - min(amplitudes) < 1e-3 * expected, "a free linear swing keeps its amplitude"
    assert m.real("theta_y", "omega_y") == [0.0, 0.0], "the y axis stays at rest"


# A varying force input shared by the FMU and the reference: piecewise linear between knots
# one second apart, given to the FMU as values and slopes (fmi2SetRealInputDerivatives).
T_END = 30
KNOTS = np.arange(T_END + 1.0)
FORCE = np.array([[6e3 * math.sin(0.9 * j), 2.5e3 * math.cos(1.7 * j)] for j in KNOTS])
Z0 = [0.0, 0.0, 0.3, -0.2, 0.0, 0.0, 0.0, 0.0]


def force_at(t):
    j = min(int(t), T_END - 1)
    return FORCE[j] + (FORCE[j + 1] - FORCE[j]) * (t - j)


@pytest.fixture(scope="module")
def reference_trajectory():
    # The four equations of DESIGN.md, solved with numpy and integrated by DOP853 at rtol
    # 1e-11 from knot to knot: the state at every knot after t = 0.
    return force_mode(TABLE_1, Z0, force_at, KNOTS)


@pytest.mark.parametrize(
    "solver",
    [
        {},  # the default, Dormand-Prince 8(5,3) at rtol 1e-8: measured 9.2e-9 rad
        {"solver": SOLVER["DormandPrince"]},  # rtol 1e-8: measured 1.6e-7 rad
        {"solver": SOLVER["DormandPrince"], "rtol": 1e-10, "atol": 1e-12},  # measured 1.5e-9 rad
        {"solver": SOLVER["RK4"]},  # h_int = 1 ms: measured 5.6e-11 rad
    ],
    ids=["Dop853-1e-8", "DormandPrince-1e-8", "DormandPrince-1e-10", "RK4-1ms"],
)
def test_nonlinear_trajectory_agrees_with_an_independent_solution(master, reference_trajectory, solver):
    # Force mode from 0.3 / -0.2 rad under the varying force (swings up to 0.35 rad) for 30 s,
    # communication step 0.1 s: the angles agree with the reference to 1e-6 rad at every knot.
    h, per_knot = 0.1, 10
    m = master("OverheadCrane").start({"mode": MODE["force"], "theta_x_0": Z0[2], "theta_y_0": Z0[3], **solver})
    states = []
    for k in range(T_END * per_knot):
        t, j = k * h, k // per_knot
        value, slope = force_at(t), FORCE[j + 1] - FORCE[j]
        set_inputs(m, {"f_x": value[0], "f_y": value[1]}, {"f_x": slope[0], "f_y": slope[1]})
        m.slave.doStep(t, h)
        if (k + 1) % per_knot == 0:
            states.append(m.real(*STATE))
    error = np.abs(np.array(states) - reference_trajectory)
    assert np.abs(reference_trajectory[:, 2:4]).max() > 0.3, "large angles are exercised"
    assert error[:, 2:4].max() < 1e-6
    assert error[:, 0:2].max() < 1e-5, "cart positions (m) agree as well"


@pytest.mark.parametrize("rtol", [1e-6, 1e-8, 1e-10])
def test_energy_and_momenta_are_conserved_with_zero_force(master, rtol):
    # Force mode with f = 0 from 0.6 / -0.4 rad: E = T + V and the momenta of the cyclic
    # coordinates x, y are invariants. Over 30 s the drift of E relative to the swing energy
    # E0 - (-m g l) = 41170 J, and of the momenta relative to m l sqrt(g/l), stays below
    # 100 rtol (measured 6 to 13 rtol for E and 0.2 to 0.6 rtol for the momenta).
    m = master("OverheadCrane").start({"mode": MODE["force"], "theta_x_0": 0.6, "theta_y_0": -0.4,
                                       "rtol": rtol, "atol": rtol * 1e-2})
    z0 = np.array(m.real(*STATE))
    e0, p0 = m.real("E"), momentum(TABLE_1, z0)
    swing, momentum_scale = e0 + M * G * L, M * L * omega_n()
    rows = free_run(m, 30.0, 0.1, [*STATE, "E"])
    # The output E is T + V as DESIGN.md defines it, here with the payload in motion.
    assert rows[-1, -1] == pytest.approx(energy(TABLE_1, rows[-1, 1:9]), rel=1e-12)
    drift_e = np.abs(rows[:, -1] - e0).max() / swing
    drift_p = max(np.abs(momentum(TABLE_1, z) - p0).max() for z in rows[:, 1:9]) / momentum_scale
    assert drift_e < 100 * rtol
    assert drift_p < 100 * rtol


def test_energy_is_conserved_by_rk4(master):
    # RK4 at h_int = 1 ms, same swing: the global error is ~ w t (w h_int)^4 / 120 with
    # w = sqrt(g/l) and w t ~ 60, so below (w h_int)^4 = 1.5e-11 (measured 3e-12).
    m = master("OverheadCrane").start({"mode": MODE["force"], "theta_x_0": 0.6, "theta_y_0": -0.4,
                                       "solver": SOLVER["RK4"]})
    e0 = m.real("E")
    energies = free_run(m, 30.0, 0.1, ["E"])[:, 1]
    assert np.abs(energies - e0).max() / (e0 + M * G * L) < (omega_n() * 1e-3) ** 4


def ramp_run(m, steps):
    """Position mode following the ramps x_ref = 0.5 t, y_ref = -0.25 t (values and slopes, so
    the same signal at any step size) over the steps `steps`; the final state."""
    t = 0.0
    for h in steps:
        set_inputs(m, {"x_ref": 0.5 * t, "y_ref": -0.25 * t}, {"x_ref": 0.5, "y_ref": -0.25})
        m.slave.doStep(t, h)
        t += h
    return np.array(m.real(*STATE))


def step_grids(t_end=5.0):
    """Communication steps of 1 ms, 10 ms, 0.1 s and random ones in [0.5, 50) ms over t_end."""
    rng = np.random.default_rng(7)
    random = rng.uniform(5e-4, 5e-2, 1000)
    random = random[np.cumsum(random) < t_end]
    random = [*random, t_end - random.sum()]
    return {"1ms": [1e-3] * 5000, "10ms": [1e-2] * 500, "0.1s": [0.1] * 50, "random": random}


@pytest.mark.parametrize("solver", ["Dop853", "DormandPrince", "RK4"])
def test_results_do_not_depend_on_the_communication_step(master, solver):
    # 5 s of ramp following from 0.1 / -0.05 rad. Dormand-Prince 8(5,3) and 5(4) (rtol 1e-8) build their own
    # step grid inside each communication step, so the runs differ by its error: below
    # rtol times the largest state value (2.4 m) (measured 1.3e-9 at 0.1 s steps). RK4
    # (h_int = 1 ms) takes the same sub-steps on the three uniform grids and agrees to
    # rounding; random steps cut short sub-steps, which changes the result by RK4's own error
    # (3e-13 against a tight reference): bound 1e-12 (measured 2e-14).
    params = {"theta_x_0": 0.1, "theta_y_0": -0.05, "solver": SOLVER[solver]}
    finals = {}
    for name, steps in step_grids().items():
        m = master("OverheadCrane").start(params)
        finals[name] = ramp_run(m, steps)
    base = finals.pop("1ms")
    worst = max(np.abs(z - base).max() for z in finals.values())
    bound = 1e-12 if solver == "RK4" else 1e-8 * np.abs(base).max()
    assert worst < bound


def test_rk4_error_shrinks_as_the_fourth_power_of_h_int(master):
    # Free swing from 0.6 / -0.4 rad in force mode for 5 s against Dormand-Prince at rtol
    # 1e-12: halving h_int divides the error by 2^4 = 16 (measured 15.3 and 15.7).
    def final(params):
        m = master("OverheadCrane").start({"mode": MODE["force"], "theta_x_0": 0.6, "theta_y_0": -0.4, **params})
        free_run(m, 5.0, 0.1, [])
        return np.array(m.real(*STATE))

    reference = final({"rtol": 1e-12, "atol": 1e-14})
    errors = [np.abs(final({"solver": SOLVER["RK4"], "h_int": h}) - reference).max() for h in (0.02, 0.01, 0.005)]
    ratios = [errors[0] / errors[1], errors[1] / errors[2]]
    assert all(12.0 < r < 20.0 for r in ratios), (errors, ratios)


def trapezoid(t, distance, v_max, a_max):
    """Position and velocity of a trapezoidal velocity profile at time t."""
    t_a = v_max / a_max
    t_c = distance / v_max - t_a
    t_end = 2.0 * t_a + t_c
    if t < t_a:
        return a_max * t * t / 2.0, a_max * t
    if t < t_a + t_c:
        return a_max * t_a * t_a / 2.0 + v_max * (t - t_a), v_max
    if t < t_end:
        left = t_end - t
        return distance - a_max * left * left / 2.0, a_max * left
    return distance, 0.0


def test_position_mode_reaches_the_reference_and_settles(master):
    # The paper's move: 8 m in x and 4 m in y with v_max = 0.525 m/s and a_max = 0.105 m/s^2
    # as references to the PD loops (default gains), unshaped; the moves end at 20.2 s and
    # 12.6 s. The payload keeps a residual swing (no damping but the drive's), and its rope
    # force m g theta pulls each cart from the reference by m g theta / K_p (1.0 mm in x and
    # 2.2 mm in y at 0.025 and 0.030 rad). Over the last swing period before 40 s: the mean
    # cart position is the reference to 1e-4 m (measured 2e-6 and 1.5e-5 m) - the PD loop on
    # a frictionless cart has no steady-state error - and the deviation stays within 1.1 times
    # the rope-force deflection.
    m = master("OverheadCrane").start()
    h = 0.01
    rows = []
    for k in range(4000):
        t = k * h
        (x, v_x), (y, v_y) = trapezoid(t, 8.0, 0.525, 0.105), trapezoid(t, 4.0, 0.525, 0.105)
        set_inputs(m, {"x_ref": x, "y_ref": y}, {"x_ref": v_x, "y_ref": v_y})
        m.slave.doStep(t, h)
        rows.append([t + h, *m.real("x", "y", "theta_x", "theta_y")])
    rows = np.array(rows)
    last_period = rows[rows[:, 0] > 40.0 - 2.0 * math.pi / omega_n()]
    for axis, target, k_p in [(1, 8.0, "K_p_x"), (2, 4.0, "K_p_y")]:
        position, theta = last_period[:, axis], last_period[:, axis + 2]
        deflection = M * G * np.abs(theta).max() / m.real(k_p)
        assert np.mean(position) == pytest.approx(target, abs=1e-4)
        assert np.abs(position - target).max() < 1.1 * deflection
        assert deflection < 3e-3
