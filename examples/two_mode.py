"""Two swing modes: a hook block with the payload on rigging below it, and shapers for one
mode, for both, and for both bands at once.

The paper's move (8 m in x, 4 m in y, kinematic drives: the carts follow the shaped
acceleration exactly) on OverheadCrane with a hook (m_hook) and rigging (l_rigging): the hook
hangs on the 2.5 m hoist rope, the 7 t payload on the rigging below it, a double pendulum
with the modes f_mode1 and f_mode2 that the FMU reports. Two rigs: a hook of 10 % of the
payload on 1 m of rigging, and a hook of 30 % on 2 m. Per rig: unshaped; ZV on mode 1 only
(the single-mode shaper a user would pick); ZV on both modes (shaper = ZV at f_mode1,
shaper2 = ZV at f_mode2: convolved); and SI over both modes' bands (+-10 % around each, one
design). Each on the rig as designed and with the hoist rope 15 % longer than the design
assumed (the paper's rope-length error), the shapers kept. Reported: the residual swing of
the hoist rope (theta, the hook) and of the rigging (phi, the payload), each also as a
percentage of the unshaped run on the same plant, and the shaper's duration.

    .venv/bin/python examples/two_mode.py [--out target/paper]
"""

import math
import sys
from dataclasses import dataclass

import numpy as np

from paper import SHAPER_ITEMS, front_door, load, parallel, start, write_study

RIGS = {"hook 10 %, rigging 1 m": (700.0, 1.0), "hook 30 %, rigging 2 m": (2100.0, 2.0)}
KINEMATIC = 3  # OverheadCrane `mode` item
BAND = 0.10  # SI bands: +-10 % around each mode
V_TOL = 0.05
H = 0.005  # communication step, s
T_START = 1.0  # the move starts at 1 s, from rest
RESIDUAL_WINDOW = 30.0  # s after the shaped reference has ended
DESIGNS = ("unshaped", "ZV mode 1", "ZV both modes", "SI both bands")
L_DESIGN = 2.5  # the hoist rope the shapers are designed for, m
ROPES = {"as designed": 1.0, "rope +15 %": 1.15}


@dataclass(frozen=True)
class Case:
    rig: str
    design: str
    rope: str = "as designed"


def cases():
    return [Case(rig, design, rope) for rope in ROPES for rig in RIGS for design in DESIGNS]


def crane_parameters(rig, l):
    m_hook, l_rigging = RIGS[rig]
    return {"mode": KINEMATIC, "m_hook": m_hook, "l_rigging": l_rigging, "l": l}


def design_modes(rig):
    """f_mode1 and f_mode2 (Hz) of `rig` on the design rope, as the crane FMU reports them."""
    crane = load("OverheadCrane", "design")
    try:
        start(crane, crane_parameters(rig, L_DESIGN))
        return crane.real("f_mode1"), crane.real("f_mode2")
    finally:
        crane.close()


def shaper_parameters(design, modes):
    """InputShaper's parameters for `design` at the mode frequencies `modes` (Hz)."""
    f1, f2 = modes
    if design == "unshaped":
        return {"shaper": SHAPER_ITEMS["none"]}
    if design == "ZV mode 1":
        return {"shaper": SHAPER_ITEMS["ZV"], "f_n": f1}
    if design == "ZV both modes":
        return {"shaper": SHAPER_ITEMS["ZV"], "f_n": f1, "shaper2": SHAPER_ITEMS["ZV"], "f_n2": f2}
    return {
        "shaper": SHAPER_ITEMS["SI"], "shaper2": SHAPER_ITEMS["SI"], "V_tol": V_TOL,
        "f_low": (1 - BAND) * f1, "f_high": (1 + BAND) * f1,
        "f_low2": (1 - BAND) * f2, "f_high2": (1 + BAND) * f2,
    }


@dataclass
class Run:
    case: Case
    modes: tuple  # f_mode1, f_mode2 (Hz) of the design
    duration: float  # the shaper's, s
    time: np.ndarray
    theta: np.ndarray  # hoist rope angles (x, y)
    phi: np.ndarray  # rigging angles (x, y)
    reference_end: float

    def residual(self, angles, axis):
        after = (self.time > self.reference_end) & (self.time <= self.reference_end + RESIDUAL_WINDOW)
        return float(np.abs(angles[after, axis]).max())


def simulate(case):
    """Gauss-Seidel at step H: profile -> shaper -> crane (accelerations)."""
    profile = load("MotionProfile", "profile")
    shaper = load("InputShaper", "shaper")
    crane = load("OverheadCrane", "crane")
    try:
        modes = design_modes(case.rig)
        start(crane, crane_parameters(case.rig, L_DESIGN * ROPES[case.rope]))
        start(profile, {"t_start": T_START})
        start(shaper, shaper_parameters(case.design, modes))
        duration = shaper.real("duration")
        reference_end = T_START + profile.real("duration") + duration
        stop_time = reference_end + RESIDUAL_WINDOW + H
        p_out = [profile.vr["a_x_ref"], profile.vr["a_y_ref"]]
        s_in, s_out = [shaper.vr["u_x"], shaper.vr["u_y"]], [shaper.vr["y_x"], shaper.vr["y_y"]]
        c_in = [crane.vr["a_x"], crane.vr["a_y"]]
        c_out = [crane.vr[n] for n in ("theta_x", "theta_y", "phi_x", "phi_y")]
        n = int(math.ceil(stop_time / H))
        time = np.arange(n + 1) * H
        out = np.empty((n + 1, 4))
        for k, t in enumerate(time):
            out[k] = crane.slave.getReal(c_out)
            shaper.slave.setReal(s_in, profile.slave.getReal(p_out))
            crane.slave.setReal(c_in, shaper.slave.getReal(s_out))
            if k < n:
                for s in (profile, shaper, crane):
                    s.slave.doStep(t, H)
        return Run(case, modes, duration, time, out[:, 0:2], out[:, 2:4], reference_end)
    finally:
        for s in (profile, shaper, crane):
            s.close()


def study():
    """Every case simulated, keyed by Case, on a pool of worker processes."""
    return dict(zip(cases(), parallel(simulate, cases())))


def table(runs):
    rows = []
    for case, run in runs.items():
        unshaped = runs[Case(case.rig, "unshaped", case.rope)]
        row = {
            "rig": case.rig,
            "rope": case.rope,
            "design_modes_Hz": f"{run.modes[0]:.4f}, {run.modes[1]:.4f}",
            "shaper": case.design,
            "duration_s": round(run.duration, 3),
        }
        for name, angles, reference in [("hook", run.theta, unshaped.theta), ("payload", run.phi, unshaped.phi)]:
            for axis in (0, 1):
                residual = run.residual(angles, axis)
                row[f"{name}_{'xy'[axis]}_deg"] = round(math.degrees(residual), 4)
                row[f"{name}_{'xy'[axis]}_pct"] = round(100 * residual / unshaped.residual(reference, axis), 2)
        rows.append(row)
    return rows


def plot(runs, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rig, rope = list(RIGS)[1], "rope +15 %"
    unshaped = runs[Case(rig, "unshaped", rope)]
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for design in DESIGNS[1:]:
        run = runs[Case(rig, design, rope)]
        after = run.time > run.reference_end
        axes[0].plot(run.time[after], np.degrees(run.theta[after, 0]), label=design, lw=0.8)
        axes[1].plot(run.time[after], np.degrees(run.phi[after, 0]), label=design, lw=0.8)
    swing = math.degrees(unshaped.residual(unshaped.theta, 0))
    axes[0].set(ylabel="hook: theta_x (deg)")
    axes[0].set_title(f"After the move: {rig}, {rope} (unshaped: {swing:.2f} deg)", fontsize=10)
    axes[1].set(ylabel="payload: phi_x (deg)", xlabel="time (s)")
    axes[0].legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "two_mode.png", dpi=120)
    plt.close(fig)


def report(out):
    """Simulate every case, print and write the table, draw the figure."""
    runs = study()
    write_study(table(runs), out, "two_mode", lambda out: plot(runs, out))


def main(argv=None):
    return front_door(__doc__, argv, report)


if __name__ == "__main__":
    sys.exit(main())
