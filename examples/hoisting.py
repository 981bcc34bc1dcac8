"""Hoisting during travel: a shaper that follows the rope against shapers for a fixed rope.

The paper's move (8 m in x, 4 m in y, kinematic drives: the carts follow the shaped
acceleration reference exactly) while the rope is shortened from 2.5 m to 1.9 m at
0.2 m/s between t = 6 s and t = 9 s, the move starting at 1 s (0.2 s cosine blends centred on both ends of the
rope-speed ramp, so the rope travels exactly 0.6 m): MotionProfile's hoist, whose
l_dot_ref and l_ddot_ref drive the crane's l_dot and its derivative. Per design (ZV, ZVD, EI) three
shapers: designed for 2.5 m, designed for 1.9 m, and tracking the crane's pendulum
frequency f_pendulum = sqrt(g / l_rope) / (2 pi) (input f_n_in), the latter in the plain
and in the Jacobian-weighted form; and SI designed once for the band of the hoist's rope
lengths, [f(2.5 m), f(1.9 m)] = [0.315, 0.362] Hz, with V_tol = 5 %. Reported per axis: the
residual swing, the carts' final velocity and their final position error.

    .venv/bin/python examples/hoisting.py [--out target/paper]
"""

import math
import sys
from dataclasses import dataclass

import numpy as np

from paper import SHAPER_ITEMS, G, front_door, load, parallel, start, write_study

L_START, L_END = 2.5, 1.9
HOIST_SPEED = 0.2  # m/s, rope shortening
# The move starts at 1 s, from rest: a master that hands the profile's outputs to the
# shaper during initialization (OSP libcosim, ecos) would otherwise give the shaper a_max
# as the acceleration it "has rested at" before t = 0 (the profile's acceleration at a
# corner is that of the segment starting there).
T_START = 1.0  # s
HOIST_START = 6.0  # s, the centre of the first blend (the hoist ends at 9 s)
BLEND = 0.2  # s, cosine blend centred on each end of the rope-speed ramp
# MotionProfile's hoist parameters for this move.
HOIST = {"t_start": T_START, "hoist_start": HOIST_START, "hoist_change": L_END - L_START, "hoist_speed": HOIST_SPEED, "hoist_blend": BLEND}
TARGET = (8.0, 4.0)  # the profile's move, m
KINEMATIC = 3  # OverheadCrane `mode` item
# The communication step. The crane holds the shaped acceleration over a step, so each
# of its corners moves by up to a step: the carts' final velocity carries an error of a
# few a_max H (here below 1e-3 m/s) whatever the shaper. 2 ms keeps that small.
H = 0.002
RESIDUAL_WINDOW = 30.0  # s after the longest shaped reference has ended
STOP_TIME = 60.0


def frequency(l):
    """Small-swing pendulum frequency of a rope of length l, Hz."""
    return math.sqrt(G / l) / (2.0 * math.pi)


@dataclass(frozen=True)
class Case:
    """A shaper design and how its frequency is chosen: 'fixed 2.5 m', 'fixed 1.9 m',
    'tracking (plain)' or 'tracking (Jacobian)'."""

    design: str
    variant: str


VARIANTS = ("fixed 2.5 m", "fixed 1.9 m", "tracking (plain)", "tracking (Jacobian)")


BAND = "band 1.9-2.5 m"  # the SI case's variant
V_TOL = 0.05


def cases():
    tracked = [Case(d, v) for d in ("ZV", "ZVD", "EI") for v in VARIANTS]
    return [Case("none", "unshaped")] + tracked + [Case("SI", BAND)]


def shaper_parameters(case):
    p = {"shaper": SHAPER_ITEMS[case.design], "f_n": frequency(L_START)}
    if case.variant == BAND:
        p.update(f_low=frequency(L_START), f_high=frequency(L_END), V_tol=V_TOL)
    elif case.variant == "fixed 1.9 m":
        p["f_n"] = frequency(L_END)
    elif case.variant.startswith("tracking"):
        p.update(
            track_frequency=True,
            jacobian_form=case.variant == "tracking (Jacobian)",
            f_n_in=frequency(L_START),
        )
    return p


@dataclass
class Run:
    case: Case
    time: np.ndarray
    theta: np.ndarray  # rope angles (x, y)
    velocity: np.ndarray  # cart velocities (x, y)
    position: np.ndarray  # cart positions (x, y)
    rope: np.ndarray  # rope length
    window_start: float

    def metrics(self, axis):
        after = (self.time > self.window_start) & (self.time <= self.window_start + RESIDUAL_WINDOW)
        return {
            "residual": float(np.abs(self.theta[after, axis]).max()),
            "final_velocity": float(self.velocity[-1, axis]),
            "position_error": float(self.position[-1, axis] - TARGET[axis]),
        }


def simulate(case, stop_time=STOP_TIME):
    """Gauss-Seidel at step H: crane outputs -> shaper (f_n_in), profile -> shaper -> crane."""
    profile = load("MotionProfile", "profile")
    shaper = load("InputShaper", "shaper")
    crane = load("OverheadCrane", "crane")
    try:
        start(profile, HOIST)
        start(shaper, shaper_parameters(case))
        start(crane, {"mode": KINEMATIC, "l": L_START})
        return record(case, profile, shaper, crane, stop_time)
    finally:
        for s in (profile, shaper, crane):
            s.close()


def record(case, profile, shaper, crane, stop_time):
    tracking = case.variant.startswith("tracking")
    p_out = [profile.vr["a_x_ref"], profile.vr["a_y_ref"]]
    rope_ref = [profile.vr["l_dot_ref"], profile.vr["l_ddot_ref"]]
    s_in, s_out = [shaper.vr["u_x"], shaper.vr["u_y"]], [shaper.vr["y_x"], shaper.vr["y_y"]]
    f_in = [shaper.vr["f_n_in"]]
    c_in = [crane.vr["a_x"], crane.vr["a_y"]]
    l_dot = [crane.vr["l_dot"]]
    names = ("theta_x", "theta_y", "v_x", "v_y", "x", "y", "l_rope", "f_pendulum")
    c_out = [crane.vr[n] for n in names]
    # Every variant is judged from the end of the longest shaped reference: the profile
    # plus the shaper designed for the longer rope (the slower mode, the longer delays);
    # SI from the end of its own, designed for the band.
    if case.design == "SI":
        span = shaper.real("duration")
    else:
        span = 0.5 * shaper_span(case) / frequency(L_START)
    window_start = T_START + profile.real("duration") + span
    n = int(round(stop_time / H))
    time = np.arange(n + 1) * H
    out = np.empty((n + 1, len(names)))
    for k, t in enumerate(time):
        out[k] = crane.slave.getReal(c_out)
        if tracking:
            shaper.slave.setReal(f_in, [out[k, 7]])
        shaper.slave.setReal(s_in, profile.slave.getReal(p_out))
        crane.slave.setReal(c_in, shaper.slave.getReal(s_out))
        speed, rate = profile.slave.getReal(rope_ref)
        crane.slave.setReal(l_dot, [speed])
        crane.slave.setRealInputDerivatives(l_dot, [1], [rate])
        if k < n:
            for s in (profile, shaper, crane):
                s.slave.doStep(t, H)
    return Run(case, time, out[:, 0:2], out[:, 2:4], out[:, 4:6], out[:, 6], window_start)


def shaper_span(case):
    """The design's duration in half periods (ZV 1, ZVD and EI 2, none 0); not for SI."""
    return {"none": 0, "ZV": 1, "ZVD": 2, "EI": 2}[case.design]


def study():
    """Every case simulated, keyed by Case, on a pool of worker processes (one per core)."""
    return dict(zip(cases(), parallel(simulate, cases())))


def table(runs):
    rows = []
    for case, run in runs.items():
        for axis, name in enumerate("xy"):
            m = run.metrics(axis)
            rows.append(
                {
                    "shaper": case.design,
                    "variant": case.variant,
                    "axis": name,
                    "residual_deg": round(math.degrees(m["residual"]), 5),
                    "final_velocity_mm_s": round(1e3 * m["final_velocity"], 4),
                    "position_error_mm": round(1e3 * m["position_error"], 2),
                }
            )
    return rows


def plot(runs, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for variant in VARIANTS:
        run = runs[Case("ZVD", variant)]
        for axis in (0, 1):
            axes[axis].plot(run.time, np.degrees(run.theta[:, axis]), label=f"ZVD, {variant}", lw=0.9)
    axes[2].plot(run.time, run.rope, color="k")
    for axis in (0, 1):
        axes[axis].set_ylabel(f"theta_{'xy'[axis]} (deg)")
        axes[axis].legend(loc="upper right", fontsize=8)
    axes[2].set(ylabel="rope length (m)", xlabel="time (s)")
    axes[0].set_title("Hoisting 2.5 m -> 1.9 m during travel, kinematic drives")
    fig.tight_layout()
    fig.savefig(out / "hoisting.png", dpi=120)
    plt.close(fig)


def report(out):
    """Simulate every case, print and write the table, draw the figure."""
    runs = study()
    write_study(table(runs), out, "hoisting", lambda out: plot(runs, out))


def main(argv=None):
    return front_door(__doc__, argv, report)


if __name__ == "__main__":
    sys.exit(main())
