"""Work-precision of the crane's integrators against scipy (issue 14).

Runs `cargo run --release --example work_precision` (RK4 and our Dormand-Prince 5(4) and 8(5,3) on the
Rust crane) and integrates the same two problems with scipy's DOP853 and RK45 on a numpy
RHS written from DESIGN.md section 2, independently of the Rust code:

- `paper`: position mode from rest, references held at (8, 4) m, the paper's crane with the
  drive force limited to F_MAX (the PD law f = K_p (r - x) - K_d x' clipped to
  [-f_max, f_max], as src/crane/drive.rs does);
- `swing`: force mode with zero force from theta_x_0 = 0.6, theta_y_0 = -0.4 rad.

Both over 70 s. The error of a run is the largest difference of its final positions (m)
and angles (rad) from the reference, scipy DOP853 at rtol = 1e-13 (atol = rtol 1e-2 in
every run), which must agree with our DP at rtol = 1e-13 to 1e-8 in the angles or the
script stops. Prints a table per problem, the evaluations each method needs at a few error
levels, and draws work_precision.png into the out folder.

    .venv/bin/python examples/work_precision.py [--out DIR]   (default target/perf)

Seconds compare compiled Rust with scipy's Python loop around a numpy RHS: they measure
the implementations, not the methods; RHS evaluations compare the methods.
"""

import argparse
import json
import math
import pathlib
import subprocess
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

ROOT = pathlib.Path(__file__).resolve().parents[1]

# DESIGN.md section 2: the paper's crane and the default PD gains (omega_c = 5 omega_n,
# zeta_c = 0.7 on M_axis + m).
M_X, M_Y, M, L, G = 10_000.0, 2_000.0, 7_000.0, 2.5, 9.81
OMEGA_C, ZETA_C = 5.0 * math.sqrt(G / L), 0.7
K_P_X, K_D_X = (M_X + M) * OMEGA_C**2, 2 * ZETA_C * (M_X + M) * OMEGA_C
K_P_Y, K_D_Y = (M_Y + M) * OMEGA_C**2, 2 * ZETA_C * (M_Y + M) * OMEGA_C
F_MAX = 2e4  # N, the `paper` problem's drive limit (examples/work_precision.rs)
T_END = 70.0
REFERENCE_RTOL = 1e-13
# two per decade, as examples/work_precision.rs (its last, 1e-13, is the reference)
RTOLS = [1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 3e-9, 1e-9, 3e-10, 1e-10, 3e-11, 1e-11,
         3e-12, 1e-12]
LEVELS = [1e-4, 1e-6, 1e-8]
# scipy's method -> ours of the same tableau, which the table compares it with
OURS = {"DOP853": "DP8(5,3)", "RK45": "DP5(4)"}
AGREEMENT = 1e-8  # rad: the two references must agree this well in the angles

# name -> (drive: None for zero force, else the position references; initial state)
PROBLEMS = {
    "paper": ((8.0, 4.0), np.zeros(8)),
    "swing": (None, np.array([0.0, 0.0, 0.6, -0.4, 0.0, 0.0, 0.0, 0.0])),
}


def pd_forces(drive, s, f_max=F_MAX):
    """The PD law per axis, f = K_p (r - x) - K_d x', clipped to [-f_max, f_max]."""
    fx = K_P_X * (drive[0] - s[0]) - K_D_X * s[4]
    fy = K_P_Y * (drive[1] - s[1]) - K_D_Y * s[5]
    return min(max(fx, -f_max), f_max), min(max(fy, -f_max), f_max)


def rhs(problem, f_max=F_MAX):
    """d/dt [x, y, th_x, th_y, x', y', th_x', th_y'] of `problem` (drive limit `f_max`):
    DESIGN.md's four equations as printed, solved as the 4x4 system M q'' = b."""
    drive, _ = PROBLEMS[problem]

    def f(_t, s):
        x, y, tx, ty, vx, vy, wx, wy = s
        sx, cx, sy, cy = math.sin(tx), math.cos(tx), math.sin(ty), math.cos(ty)
        if drive is None:
            fx = fy = 0.0
        else:
            fx, fy = pd_forces(drive, s, f_max)
        ml = M * L
        mass = np.array([
            [M_X + M, 0.0, ml * cx * cy, -ml * sx * sy],
            [0.0, M_Y + M, 0.0, ml * cy],
            [cx, 0.0, L * cy, 0.0],
            [-sx * sy, cy, 0.0, L],
        ])
        b = np.array([
            fx + ml * (sx * cy * (wx * wx + wy * wy) + 2 * cx * sy * wx * wy),
            fy + ml * sy * wy * wy,
            2 * L * sy * wx * wy - G * sx,
            -L * sy * cy * wx * wx - G * cx * sy,
        ])
        return np.concatenate(([vx, vy, wx, wy], np.linalg.solve(mass, b)))

    return f


def scipy_run(problem, method, rtol, t_end=T_END, f_max=F_MAX):
    """One solve_ivp over [0, t_end]: a record like the Rust example's JSON lines."""
    _, s0 = PROBLEMS[problem]
    start = time.perf_counter()
    sol = solve_ivp(rhs(problem, f_max), (0.0, t_end), s0, method=method, rtol=rtol, atol=rtol * 1e-2)
    seconds = time.perf_counter() - start
    if not sol.success:
        raise RuntimeError(f"{problem} {method} rtol={rtol:g}: {sol.message}")
    return {"problem": problem, "solver": method, "setting": f"rtol = {rtol:g}", "value": rtol,
            "reference": rtol == REFERENCE_RTOL, "rhs_evaluations": sol.nfev, "seconds": seconds,
            "state": sol.y[:, -1].tolist()}


def rust_runs(*options):
    """The Rust example's JSON lines (built and run in release mode)."""
    done = subprocess.run(
        ["cargo", "run", "--release", "--quiet", "--example", "work_precision", "--", *options],
        cwd=ROOT, capture_output=True, text=True,
    )
    if done.returncode != 0:
        sys.exit(f"cargo run --example work_precision failed:\n{done.stderr}")
    return [json.loads(line) for line in done.stdout.splitlines()]


def error(state, reference):
    """Largest difference of the positions (m) and angles (rad)."""
    return float(np.max(np.abs(np.asarray(state[:4]) - np.asarray(reference[:4]))))


def evaluations_at(level, points):
    """RHS evaluations needed for error `level`, interpolated on log-log between the last
    setting above it and the first at or below it (settings in order of cost); None when no
    setting reaches it, a negative number -n when the cheapest already does (n: its cost)."""
    points = sorted(points)
    for i, (n, e) in enumerate(points):
        if e <= level:
            if i == 0:
                return -n
            (n0, e0), (n1, e1) = points[i - 1], (n, e)
            w = math.log(e0 / level) / math.log(e0 / max(e1, 1e-300))
            return math.exp(math.log(n0) + w * math.log(n1 / n0))
    return None


def fmt_need(n):
    return "not reached" if n is None else (f"<= {-n:.0f}" if n < 0 else f"{n:.0f}")


def report(problem, runs, reference, floor):
    """The table and the evaluations at each error level; returns {method: [(n, e, s)]}."""
    print(f"\n== {problem}: error of the final positions/angles after {T_END:g} s "
          f"(reference scipy DOP853 rtol = {REFERENCE_RTOL:g}; floor {floor:.1e})")
    print("(seconds: Rust best of 3; scipy one run with a Python RHS, so they compare the implementations)")
    print(f"{'method':<8} {'setting':<18} {'RHS evals':>10} {'seconds':>10} {'error':>10}")
    curves = {}
    for r in runs:
        e = error(r["state"], reference)
        curves.setdefault(r["solver"], []).append((r["rhs_evaluations"], e, r["seconds"]))
        print(f"{r['solver']:<8} {r['setting']:<18} {r['rhs_evaluations']:>10} "
              f"{r['seconds']:>10.4f} {e:>10.2e}")
    print("\nRHS evaluations needed at equal error (log-log interpolation between the settings "
          "around it; ratio = scipy's / ours, < 1: scipy needs fewer)")
    print(f"{'method':<8}" + "".join(f"{f'error {lv:g}':>24}" for lv in LEVELS))
    need = {method: [evaluations_at(lv, [(n, e) for n, e, _ in points]) for lv in LEVELS]
            for method, points in curves.items()}
    for method, needs in need.items():
        cells = []
        # scipy's DOP853 against our DP8(5,3) (the same method), RK45 against our DP5(4)
        for n, mine in zip(needs, need[OURS.get(method, "DP5(4)")]):
            cell = fmt_need(n)
            if method in OURS and n is not None and mine is not None:
                cell += f" (ratio {abs(n) / abs(mine):.2f})"
            cells.append(f"{cell:>24}")
        print(f"{method:<8}" + "".join(cells))
    # Error against tolerance need not be monotone (on `paper`: steps straddling the kinks of
    # the saturated force law, and a final state sensitive to them);
    # a 5th-order method turns an error factor k into a cost factor of about k^(1/5).
    jumps = [(b[1] / a[1], method) for method, points in curves.items() if method != "RK4"
             for a, b in zip(sorted(points), sorted(points)[1:])]
    jump, method = max(jumps)
    if jump > 2:
        print(f"NOTE: a tighter setting can give a larger error: up to {jump:.0f}x ({method}); the "
              f"ratios above carry that scatter, about {jump ** 0.2:.1f}x in evaluations for a 5th-order method")
    for method, ours in OURS.items():
        lost = [f"{lv:g} (ratio {abs(n) / abs(mine):.2f})" for lv, n, mine in zip(LEVELS, need[method], need[ours])
                if n is not None and (mine is None or abs(n) < abs(mine))]
        if lost:
            print(f"NOTE: our {ours} does NOT beat scipy {method} in evaluations at error {', '.join(lost)}")
    return curves


def plot(all_curves, floors, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(all_curves), 2, figsize=(11, 4.2 * len(all_curves)), squeeze=False)
    for row, (problem, curves) in zip(axes, all_curves.items()):
        panels = ((row[0], 0, "RHS evaluations"), (row[1], 2, "seconds (Rust best of 3; scipy one run, Python RHS)"))
        for ax, column, label in panels:
            for method, points in curves.items():
                points = sorted(points)
                ax.loglog([p[column] for p in points], [max(p[1], 1e-16) for p in points], "o-",
                          label=method + (" (scipy)" if method in ("DOP853", "RK45") else " (ours)"))
            ax.axhline(floors[problem], color="grey", ls=":", lw=1, label="reference floor")
            ax.set_xlabel(label)
            ax.set_ylabel("max error of final positions/angles")
            ax.set_title(f"{problem}, {T_END:g} s")
            ax.grid(True, which="both", alpha=0.3)
        row[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "target" / "perf")
    out = parser.parse_args().out
    out.mkdir(parents=True, exist_ok=True)
    rust = rust_runs()
    all_curves, floors = {}, {}
    for problem in PROBLEMS:
        reference = scipy_run(problem, "DOP853", REFERENCE_RTOL)["state"]
        ours = next(r for r in rust if r["problem"] == problem and r["reference"])["state"]
        diff = np.abs(np.asarray(ours) - np.asarray(reference))
        print(f"{problem}: |our DP rtol=1e-13 - scipy DOP853 rtol=1e-13| = "
              f"{diff[:2].max():.2e} m, {diff[2:4].max():.2e} rad (all 8: {diff.max():.2e})")
        if diff[2:4].max() > AGREEMENT:
            sys.exit(f"FAILED: on `{problem}` the two references differ by {diff[2:4].max():.2e} rad "
                     f"> {AGREEMENT:g} in an angle: the Rust and numpy RHS are not the same problem")
        floors[problem] = error(ours, reference)
        runs = [r for r in rust if r["problem"] == problem and not r["reference"]]
        runs += [scipy_run(problem, method, rtol) for method in ("DOP853", "RK45") for rtol in RTOLS]
        all_curves[problem] = report(problem, runs, reference, floors[problem])
    plot(all_curves, floors, out / "work_precision.png")
    print(f"\nwrote {out / 'work_precision.png'}")


if __name__ == "__main__":
    main()
