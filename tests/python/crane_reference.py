"""An independent model of the overhead crane for the OverheadCrane tests.

The four equations of DESIGN.md section 2 are written here again, as printed there (not the
FMU's symmetric mass-matrix form), solved for the accelerations with numpy and integrated with
scipy's DOP853; plus the closed forms of the linear model and the FMU's enumeration items.
"""

import math

import numpy as np
from scipy.integrate import solve_ivp

MODE = {"position": 1, "force": 2, "kinematic": 3}
SOLVER = {"RK4": 1, "DormandPrince": 2, "Dop853": 3}

# The paper's Table 1, the FMU's defaults.
TABLE_1 = {"M_x": 10000.0, "M_y": 2000.0, "m": 7000.0, "l": 2.5, "g": 9.81}

# The FMU outputs that make up the state, in the order of `State` below.
STATE = ["x", "y", "theta_x", "theta_y", "v_x", "v_y", "omega_x", "omega_y"]


def omega_n(p=TABLE_1):
    """Pendulum frequency with the carts held, sqrt(g / l) [rad/s]."""
    return math.sqrt(p["g"] / p["l"])


def accelerations(p, z, f):
    """[x'', y'', theta_x'', theta_y''] at state z = [x, y, th_x, th_y, x', y', th_x', th_y']
    under drive forces f = [f_x, f_y], from the four equations of DESIGN.md section 2."""
    M_x, M_y, m, l, g = (p[k] for k in ("M_x", "M_y", "m", "l", "g"))
    sx, cx = math.sin(z[2]), math.cos(z[2])
    sy, cy = math.sin(z[3]), math.cos(z[3])
    wx, wy = z[6], z[7]
    A = np.array(
        [
            [M_x + m, 0.0, m * l * cx * cy, -m * l * sx * sy],
            [0.0, M_y + m, 0.0, m * l * cy],
            [cx, 0.0, l * cy, 0.0],
            [-sx * sy, cy, 0.0, l],
        ]
    )
    b = np.array(
        [
            f[0] + m * l * (sx * cy * (wx * wx + wy * wy) + 2.0 * cx * sy * wx * wy),
            f[1] + m * l * sy * wy * wy,
            2.0 * l * sy * wx * wy - g * sx,
            -l * sy * cy * wx * wx - g * cx * sy,
        ]
    )
    return np.linalg.solve(A, b)


def force_mode(p, z0, force, breakpoints, rtol=1e-11):
    """The force-mode state at each breakpoint after the first, from z0 at breakpoints[0].

    `force(t)` gives [f_x, f_y]; it may have kinks at the breakpoints, so each interval is
    integrated on its own with DOP853 (atol = rtol 1e-2 in SI units)."""
    states = []
    z = np.asarray(z0, dtype=float)
    for t0, t1 in zip(breakpoints[:-1], breakpoints[1:]):

        def rhs(t, s):
            return np.concatenate([s[4:], accelerations(p, s, force(t))])

        sol = solve_ivp(rhs, (t0, t1), z, method="DOP853", rtol=rtol, atol=rtol * 1e-2)
        assert sol.success, sol.message
        z = sol.y[:, -1]
        states.append(z)
    return np.array(states)


def payload_velocity(p, z):
    """[x_p', y_p', z_p'] from the payload position of DESIGN.md section 2, differentiated."""
    l = p["l"]
    sx, cx = math.sin(z[2]), math.cos(z[2])
    sy, cy = math.sin(z[3]), math.cos(z[3])
    wx, wy = z[6], z[7]
    return np.array(
        [
            z[4] + l * (cx * cy * wx - sx * sy * wy),
            z[5] + l * cy * wy,
            l * (sx * cy * wx + cx * sy * wy),
        ]
    )


def energy(p, z):
    """T + V: 1/2 M_x x'^2 + 1/2 M_y y'^2 + 1/2 m |r_p'|^2 + m g z_p [J]."""
    vp = payload_velocity(p, z)
    z_p = -p["l"] * math.cos(z[2]) * math.cos(z[3])
    kinetic = 0.5 * (p["M_x"] * z[4] ** 2 + p["M_y"] * z[5] ** 2 + p["m"] * vp @ vp)
    return kinetic + p["m"] * p["g"] * z_p


def momentum(p, z):
    """The momenta conjugate to the cyclic coordinates x and y, [M_x x' + m x_p',
    M_y y' + m y_p'] [kg m/s]: conserved with zero drive force."""
    vp = payload_velocity(p, z)
    return np.array([p["M_x"] * z[4] + p["m"] * vp[0], p["M_y"] * z[5] + p["m"] * vp[1]])


def trapezoid_residual(a, g, omega, t_a, t_c):
    """Residual swing amplitude [rad] of the linear pendulum after the cart accelerates at a for
    t_a, cruises for t_c and decelerates at a for t_a: (a/g) |2 sin(w t_a/2)| |2 sin(w (t_a+t_c)/2)|."""
    return (a / g) * abs(2.0 * math.sin(omega * t_a / 2.0)) * abs(2.0 * math.sin(omega * (t_a + t_c) / 2.0))


def cartesian_hoisting(p, force, rope, times, rtol=1e-11):
    """A second, independent model of the hoisting crane in Cartesian coordinates: the carts
    (x, y) and the payload's position r_p, held at the distance l(t) from the suspension point
    r_s = (x, y, 0) by the rope tension T along d = r_p - r_s:

        M_x x'' = f_x + T d_x / l,   M_y y'' = f_y + T d_y / l,   m r_p'' = -T d / l + m g_vec,

    with T from the constraint's second derivative, d . d'' + |d'|^2 = l l'' + l'^2. Starts
    with the carts at rest and the rope vertical; `force(t)` = [f_x, f_y], `rope(t)` = (l, l', l'').
    Returns per time in `times` (after 0): x, y, theta_x, theta_y, T (the rope angles from
    d = l (sin th_x cos th_y, sin th_y, -cos th_x cos th_y))."""
    M_x, M_y, m, g = (p[k] for k in ("M_x", "M_y", "m", "g"))

    def tension(t, s):
        l, l_d, l_dd = rope(t)
        f = force(t)
        d = s[4:7] - np.array([s[0], s[1], 0.0])
        d_rate = s[7:10] - np.array([s[2], s[3], 0.0])
        free = d_rate @ d_rate - g * d[2] - d[0] * f[0] / M_x - d[1] * f[1] / M_y - l * l_dd - l_d**2
        return free / (l / m + (d[0] ** 2 / M_x + d[1] ** 2 / M_y) / l), d, l, f

    def rhs(t, s):
        T, d, l, f = tension(t, s)
        carts = [(f[0] + T * d[0] / l) / M_x, (f[1] + T * d[1] / l) / M_y]
        payload = -T * d / (m * l) + np.array([0.0, 0.0, -g])
        return np.concatenate([s[2:4], carts, s[7:10], payload])

    # The payload moves with the rope from the start: r_p' = l'(0) (0, 0, -1).
    l0, l_rate0, _ = rope(0.0)
    s0 = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -l0, 0.0, 0.0, -l_rate0])
    sol = solve_ivp(rhs, (0.0, times[-1]), s0, method="DOP853", t_eval=times, rtol=rtol, atol=rtol * 1e-2)
    assert sol.success, sol.message
    out = []
    for t, s in zip(sol.t, sol.y.T):
        T, d, l, _ = tension(t, s)
        out.append([s[0], s[1], math.atan2(d[0], -d[2]), math.asin(d[1] / l), T])
    return np.array(out)
