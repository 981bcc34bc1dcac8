"""The paper's study as a co-simulation: MotionProfile -> InputShaper -> OverheadCrane.

For every case (rope length, payload mass, shaper, drive) a fixed-step Gauss-Seidel master
runs the three FMUs and measures per axis: the move duration (profile plus shaper), the
largest swing angle until the shaped reference has ended, the residual swing (largest
|theta| over the 70 s after it has ended) and that residual as a percentage of the
unshaped case. Writes the table as CSV and Markdown and the figures as PNG, then runs
the hoisting study of examples/hoisting.py (beyond the paper) into the same folder.

    .venv/bin/python examples/paper.py [--out target/paper]
"""

import argparse
import csv
import math
import pathlib
import sys
from dataclasses import dataclass

import numpy as np

from cosim import FMICallException, Slave
from shaper_closed_form import impulses

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU_DIR = ROOT / "target" / "fmu"

G = 9.81
L_DESIGN = 2.5  # the shaper is always designed for the nominal rope (Table 1)
M_NOMINAL = 7000.0
F_N_DESIGN = math.sqrt(G / L_DESIGN) / (2 * math.pi)
# InputShaper's `shaper` items (the paper's study uses none, ZV, ZVD and EI).
SHAPER_ITEMS = {
    "none": 1, "ZV": 2, "ZVD": 3, "ZVDD": 4, "ZVDDD": 5, "EI": 6,
    "MZV": 7, "SinghoseEI": 8, "TwoHumpEI": 9, "ThreeHumpEI": 10,
}
DRIVES = {"PD": 1, "kinematic": 3}  # OverheadCrane's `mode` items: position, kinematic
# The communication step: about 10 ms, chosen to divide the shaper's tap spacing (half a
# period of the design mode). The shaper's output is exact at any step, but the crane
# samples its input at the communication points and holds it over the step: with a step
# that divides the tap spacing every corner of the shaped command stays where it is, with
# any other step the hold moves it by up to one step (about 0.3 % of the spacing at 10 ms,
# which leaves ZV a 0.4 % residual at the design frequency).
TAP_SPACING = 0.5 / F_N_DESIGN
H = TAP_SPACING / round(TAP_SPACING / 0.01)
RESIDUAL_WINDOW = 70.0  # s after the shaped reference has ended
STOP_TIME = 20.238 + 1.0 / F_N_DESIGN + RESIDUAL_WINDOW + 0.5


class StudyError(Exception):
    """A problem a user can act on: a missing FMU or a refused parameter."""


@dataclass(frozen=True)
class Case:
    """One run: the crane's rope and payload, the shaper and the drive."""

    shaper: str
    drive: str
    l: float = L_DESIGN
    m: float = M_NOMINAL

    @property
    def plant(self):
        """The crane configuration, which also names the unshaped reference run."""
        return (self.drive, self.l, self.m)


def cases():
    """The paper's cases, each with the PD drive and with the ideal (kinematic) drive."""
    out = []
    for drive in DRIVES:
        for l in (L_DESIGN, 1.9):
            out += [Case(s, drive, l=l) for s in ("none", "ZV", "ZVD", "EI")]
        for m in (3500.0, 10500.0):
            out += [Case(s, drive, m=m) for s in ("none", "EI")]
    return out


@dataclass
class Run:
    """The recorded signals of one case."""

    case: Case
    time: np.ndarray
    reference: np.ndarray  # shaped command per axis (x, y)
    theta: np.ndarray  # rope angles per axis (x, y)
    position: np.ndarray  # cart positions per axis (x, y)
    reference_end: float  # when the shaped reference has ended: profile end + shaper duration

    def metrics(self, axis, window=RESIDUAL_WINDOW):
        """Largest |theta| until the shaped reference has ended, and over `window` s after."""
        during = self.time <= self.reference_end + 1e-9
        after = (self.time > self.reference_end) & (self.time <= self.reference_end + window + 1e-9)
        theta = np.abs(self.theta[:, axis])
        return {"max_swing": theta[during].max(), "residual": theta[after].max()}


def load(name, instance_name, fmu_dir=None):
    path = pathlib.Path(fmu_dir or FMU_DIR) / f"{name}.fmu"
    if not path.is_file():
        raise StudyError(f"{path} is missing: build the FMUs first with scripts/build-fmus")
    return Slave(path, instance_name)


def start(slave, parameters):
    """Initialize `slave` with `parameters`, turning a refusal into a StudyError with the
    FMU's own message."""
    try:
        return slave.start(parameters)
    except FMICallException as e:
        said = "; ".join(text for _, _, text, _ in slave.errors()) or str(e)
        raise StudyError(f"{slave.path.name} refused its parameters: {said}") from None


def simulate(case, f_n=F_N_DESIGN, stop_time=STOP_TIME, extra=None, fmu_dir=None):
    """Run `case` with a fixed-step Gauss-Seidel master: profile, then shaper, then crane.

    `extra` adds parameters per FMU ({"MotionProfile": {...}, "InputShaper": {...},
    "OverheadCrane": {...}}, name -> value); `fmu_dir` holds the .fmu files (default
    target/fmu)."""
    extra = extra or {}
    profile = load("MotionProfile", "profile", fmu_dir)
    shaper = load("InputShaper", "shaper", fmu_dir)
    crane = load("OverheadCrane", "crane", fmu_dir)
    slaves = (profile, shaper, crane)
    try:
        start(profile, dict(extra.get("MotionProfile", {})))
        start(shaper, {"shaper": SHAPER_ITEMS[case.shaper], "f_n": f_n, **extra.get("InputShaper", {})})
        start(crane, {"mode": DRIVES[case.drive], "l": case.l, "m": case.m, **extra.get("OverheadCrane", {})})
        try:
            return record(case, profile, shaper, crane, stop_time)
        except FMICallException:
            # A step refused (fmi2Discard or fmi2Error): the FMU's own words.
            for s in slaves:
                said = "; ".join(text for status, _, text, _ in s.messages if status >= 2)
                if said:
                    raise StudyError(f"{s.path.name} stopped: {said}") from None
            raise
    finally:
        for s in slaves:
            s.close()


def record(case, profile, shaper, crane, stop_time):
    kinematic = case.drive == "kinematic"
    # Position mode shapes the position reference, kinematic mode the acceleration.
    source = ["a_x_ref", "a_y_ref"] if kinematic else ["x_ref", "y_ref"]
    sink = ["a_x", "a_y"] if kinematic else ["x_ref", "y_ref"]
    p_out = [profile.vr[n] for n in source]
    s_in, s_out = [shaper.vr["u_x"], shaper.vr["u_y"]], [shaper.vr["y_x"], shaper.vr["y_y"]]
    c_in = [crane.vr[n] for n in sink]
    c_out = [crane.vr[n] for n in ("theta_x", "theta_y", "x", "y")]
    # The profile starts at t = 0; the shaper lengthens it by its duration.
    reference_end = profile.real("duration") + shaper.real("duration")
    n = int(round(stop_time / H))
    time = np.arange(n + 1) * H
    reference = np.empty((n + 1, 2))
    out = np.empty((n + 1, 4))
    for k, t in enumerate(time):
        u = profile.slave.getReal(p_out)
        shaper.slave.setReal(s_in, u)
        y = shaper.slave.getReal(s_out)
        crane.slave.setReal(c_in, y)
        reference[k] = y
        out[k] = crane.slave.getReal(c_out)
        if k < n:
            for s in (profile, shaper, crane):
                s.slave.doStep(t, H)
    return Run(case, time, reference, out[:, :2], out[:, 2:], reference_end)


def study():
    """Every case simulated, keyed by Case."""
    return {case: simulate(case) for case in cases()}


def table(runs):
    """One row per case and axis, with the residual relative to the unshaped case."""
    rows = []
    unshaped = {c.plant: r for c, r in runs.items() if c.shaper == "none"}
    for case, run in runs.items():
        for axis, name in enumerate("xy"):
            m = run.metrics(axis)
            base = unshaped[case.plant].metrics(axis)["residual"]
            rows.append(
                {
                    "drive": case.drive,
                    "l_m": case.l,
                    "m_kg": case.m,
                    "shaper": case.shaper,
                    "axis": name,
                    "move_duration_s": round(run.reference_end, 3),
                    "max_swing_deg": round(math.degrees(m["max_swing"]), 4),
                    "residual_deg": round(math.degrees(m["residual"]), 5),
                    "residual_pct_of_unshaped": round(100.0 * m["residual"] / base, 3),
                }
            )
    return rows


def write_tables(rows, out):
    with open(out / "results.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    header = "| " + " | ".join(rows[0]) + " |"
    lines = [header, "|" + "---|" * len(rows[0])]
    lines += ["| " + " | ".join(str(v) for v in r.values()) + " |" for r in rows]
    (out / "results.md").write_text("\n".join(lines) + "\n")
    return "\n".join(lines)


def sensitivity(shaper, ratio):
    """V(omega / omega_n) for zeta = 0 from the shaper's closed-form impulses."""
    a, t = impulses(shaper, 1.0)  # f_n = 1 Hz: the times in periods
    return np.abs(np.exp(2j * np.pi * np.outer(ratio, t)) @ a)


def plot(runs, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ratio = np.linspace(0.0, 2.0, 801)
    fig, ax = plt.subplots(figsize=(7, 4))
    for s in ("ZV", "ZVD", "EI"):
        ax.plot(ratio, 100 * sensitivity(s, ratio), label=s)
    ax.axhline(5.0, color="k", ls="--", lw=0.8, label="5 %")
    ax.axvline(math.sqrt(L_DESIGN / 1.9), color="gray", ls=":", lw=0.8, label="rope at 1.9 m")
    ax.set(xlabel="omega / omega_n", ylabel="residual vibration V (%)", ylim=(0, 100), title="Sensitivity curves (Fig. 1)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "sensitivity.png", dpi=120)
    plt.close(fig)

    figures = {
        "swing_matched.png": (
            "PD drive, rope matched (l = 2.5 m): swing (Figs. 8-11)",
            {s: Case(s, "PD") for s in ("none", "ZV", "EI")},
        ),
        "swing_rope_1_9.png": (
            "PD drive, rope at 1.9 m, shapers for 2.5 m (Figs. 12-13)",
            {s: Case(s, "PD", l=1.9) for s in ("ZV", "EI")},
        ),
        "swing_mass.png": (
            "PD drive, EI shaper, payload mass changed (Figs. 14-15)",
            {f"EI, m = {m:g} kg": Case("EI", "PD", m=m) for m in (3500.0, M_NOMINAL, 10500.0)},
        ),
    }
    for file, (title, curves) in figures.items():
        fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
        for label, case in curves.items():
            run = runs[case]
            for axis, a in enumerate(axes):
                a.plot(run.time, np.degrees(run.theta[:, axis]), label=label, lw=0.9)
        for axis, a in enumerate(axes):
            a.set_ylabel(f"theta_{'xy'[axis]} (deg)")
            a.legend(loc="upper right")
        axes[0].set_title(title)
        axes[1].set_xlabel("time (s)")
        fig.tight_layout()
        fig.savefig(out / file, dpi=120)
        plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 3.5))
    for s in ("none", "ZV", "EI"):
        run = runs[Case(s, "PD")]
        ax.plot(run.time, run.reference[:, 0], label=f"{s}: x reference")
    ax.set(xlabel="time (s)", ylabel="x_ref (m)", xlim=(0, 30), title="Shaped commands (Figs. 6-7)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "shaped_commands.png", dpi=120)
    plt.close(fig)


def front_door(doc, argv, produce):
    """The study scripts' command line: `--out DIR`, then `produce(out)`; a StudyError is
    printed as a message (no traceback) and gives exit status 1."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "target" / "paper"), help="folder for the tables and plots")
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    try:
        produce(out)
    except StudyError as e:
        print(f"{pathlib.Path(sys.argv[0]).name}: {e}", file=sys.stderr)
        return 1
    return 0


def report(out):
    """Simulate the paper's cases, print and write the table, draw the figures."""
    runs = study()
    print(write_tables(table(runs), out))
    plot(runs, out)
    print(f"\nwrote {out / 'results.csv'}, {out / 'results.md'} and the plots in {out}\n")


def main(argv=None):
    import hoisting  # beyond the paper: the same move while the rope is hoisted

    return front_door(__doc__, argv, lambda out: (report(out), hoisting.report(out)))


if __name__ == "__main__":
    sys.exit(main())
