"""The paper's study as a co-simulation: MotionProfile -> InputShaper -> OverheadCrane.

For every case (rope length, payload mass, shaper, drive) a fixed-step Gauss-Seidel master
runs the three FMUs and measures per axis: the move duration (profile plus shaper), the
largest swing angle until the shaped reference has ended, the residual swing (largest
|theta| over the 70 s after it has ended) and that residual as a percentage of the
unshaped case. Writes the table as CSV and Markdown and the figures as PNG, then runs
the hoisting study of examples/hoisting.py (beyond the paper) into the same folder.

The cases run on a pool of worker processes, one per core, each case with its own FMU
instances; at the end the run prints its wall times and where a case's time goes (inside
the FMUs or in the Python master), measured by an instrumented pass of one case.

    .venv/bin/python examples/paper.py [--out target/paper]
"""

import argparse
import copyreg
import ctypes
import csv
import math
import multiprocessing
import os
import pathlib
import sys
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from functools import partial
from time import perf_counter

import numpy as np
from fmpy.fmi2 import FMU2Slave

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
    "MZV": 7, "SinghoseEI": 8, "TwoHumpEI": 9, "ThreeHumpEI": 10, "SI": 11,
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
    begin = perf_counter()
    slave = Slave(path, instance_name)
    if _PROBE is not None:
        _PROBE.loading += perf_counter() - begin
    return slave


def start(slave, parameters):
    """Initialize `slave` with `parameters`, turning a refusal into a StudyError with the
    FMU's own message."""
    try:
        return slave.start(parameters)
    except FMICallException as e:
        said = "; ".join(text for _, _, text, _ in slave.errors()) or str(e)
        raise StudyError(f"{slave.path.name} refused its parameters: {said}") from None


def simulate(case, f_n=F_N_DESIGN, stop_time=STOP_TIME, extra=None, fmu_dir=None, h=H, forward=False):
    """Run `case` with a fixed-step Gauss-Seidel master: profile, then shaper, then crane.

    `extra` adds parameters per FMU ({"MotionProfile": {...}, "InputShaper": {...},
    "OverheadCrane": {...}}, name -> value); `fmu_dir` holds the .fmu files (default
    target/fmu); `h` is the communication step; with `forward` the master also passes each
    output's first derivative on (fmi2GetRealOutputDerivatives to
    fmi2SetRealInputDerivatives), so the shaper and the crane extrapolate their inputs
    over the step instead of holding them."""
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
            return record(case, profile, shaper, crane, stop_time, h, forward)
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


def record(case, profile, shaper, crane, stop_time, h=H, forward=False):
    kinematic = case.drive == "kinematic"
    # Position mode shapes the position reference, kinematic mode the acceleration.
    source = ["a_x_ref", "a_y_ref"] if kinematic else ["x_ref", "y_ref"]
    sink = ["a_x", "a_y"] if kinematic else ["x_ref", "y_ref"]
    p_out = [profile.vr[n] for n in source]
    s_in, s_out = [shaper.vr["u_x"], shaper.vr["u_y"]], [shaper.vr["y_x"], shaper.vr["y_y"]]
    c_in = [crane.vr[n] for n in sink]
    c_out = [crane.vr[n] for n in ("theta_x", "theta_y", "x", "y")]
    # With a hoist (MotionProfile's hoist_change), the profile's rope speed drives the
    # crane's l_dot, set after the carts' inputs; without one no call is made.
    rope = ([profile.vr["l_dot_ref"]], [crane.vr["l_dot"]]) if profile.real("hoist_change") != 0.0 else None
    # The profile starts at t = 0; the shaper lengthens it by its duration.
    reference_end = profile.real("duration") + shaper.real("duration")
    n = int(round(stop_time / h))
    time = np.arange(n + 1) * h
    reference = np.empty((n + 1, 2))
    out = np.empty((n + 1, 4))
    fmi2 = None if forward else _fmi2_calls((profile, shaper, crane))
    if fmi2 is not None:
        _record_fmi2(fmi2, (p_out, s_in, s_out, c_in, c_out), rope, time.tolist(), reference, out, h)
    else:
        first = [1, 1]
        for k, t in enumerate(time):
            u = profile.slave.getReal(p_out)
            shaper.slave.setReal(s_in, u)
            if forward:
                shaper.slave.setRealInputDerivatives(s_in, first, profile.slave.getRealOutputDerivatives(p_out, first))
            y = shaper.slave.getReal(s_out)
            crane.slave.setReal(c_in, y)
            if forward:
                crane.slave.setRealInputDerivatives(c_in, first, shaper.slave.getRealOutputDerivatives(s_out, first))
            if rope:
                crane.slave.setReal(rope[1], profile.slave.getReal(rope[0]))
            reference[k] = y
            out[k] = crane.slave.getReal(c_out)
            if k < n:
                for s in (profile, shaper, crane):
                    s.slave.doStep(t, h)
    return Run(case, time, reference, out[:, :2], out[:, 2:], reference_end)


# The step loop's FMI calls straight into the FMUs' libraries, by address: fmpy's getReal
# and setReal build two ctypes arrays a call and its _call looks the function up by name,
# which is most of the master's time. PYFUNCTYPE keeps the GIL over the call (the master
# has one thread; the FMUs' logger callbacks take it again as they would anyway).
_REAL_IO = ctypes.PYFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p)
_DO_STEP = ctypes.PYFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int)
_FMI2_CALLS = (("fmi2GetReal", _REAL_IO), ("fmi2SetReal", _REAL_IO), ("fmi2DoStep", _DO_STEP))


# Whether record's loop calls the FMI functions by address (`_record_fmi2`); False takes it
# through fmpy's FMU2Slave methods, as a master written on fmpy's API does (the same calls
# and numbers, slower; examples/sweep_bench.py measures both).
DIRECT_CALLS = True


def _fmi2_calls(slaves):
    """Per slave (its component, getReal, setReal, doStep) as raw C functions, or None
    where the slaves are not all fmpy FMU2Slaves without a call logger (the FMI 3.0
    adapter of the tests, an fmiCallLogger), or DIRECT_CALLS is off: those take the loop
    through their methods."""
    if not DIRECT_CALLS or not all(isinstance(s.slave, FMU2Slave) and s.slave.fmiCallLogger is None for s in slaves):
        return None
    calls = []
    for s in slaves:
        functions = []
        for name, prototype in _FMI2_CALLS:
            function = prototype(ctypes.cast(getattr(s.slave.dll, name), ctypes.c_void_p).value)
            functions.append(function if _PROBE is None else _PROBE.timed(name, function))
        calls.append((s.slave.component, *functions))
    return calls


def _record_fmi2(calls, vrs, rope, times, reference, out, h):
    """record's loop through the raw calls: the same FMI calls in the same order with the
    same values, the outputs read straight into `reference` and `out`; a call returning
    fmi2Discard or worse raises FMICallException as fmpy does, the next call not made.
    `rope`, if not None, is (profile's l_dot_ref, crane's l_dot) passed on each step."""
    (cp, get_p, _, step_p), (cs, get_s, set_s, step_s), (cc, get_c, set_c, step_c) = calls
    arrays = [(ctypes.c_uint32 * len(v))(*v) for v in vrs]
    p_out, s_in, s_out, c_in, c_out = (ctypes.addressof(a) for a in arrays)
    n_p, n_si, n_so, n_ci, n_co = (len(v) for v in vrs)
    assert n_p == n_si and n_so == n_ci == reference.shape[1] and n_co == out.shape[1]
    assert reference.flags.c_contiguous and out.flags.c_contiguous
    u = (ctypes.c_double * n_p)()
    u_at = ctypes.addressof(u)
    ref_at, out_at = reference.ctypes.data, out.ctypes.data
    ref_row, out_row = reference.strides[0], out.strides[0]
    last = len(times) - 1
    l_dot = (ctypes.c_double * 1)()
    l_dot_at = ctypes.addressof(l_dot)
    rope_vrs = [(ctypes.c_uint32 * 1)(*v) for v in rope] if rope else []  # kept alive here
    rope_in, rope_out = (ctypes.addressof(a) for a in rope_vrs) if rope else (None, None)

    # A status above fmi2Warning (Discard, Error, Fatal, Pending) stops the loop.
    for k, t in enumerate(times):
        y_at = ref_at + k * ref_row
        if (status := get_p(cp, p_out, n_p, u_at)) > 1:
            raise FMICallException("fmi2GetReal", status)
        if (status := set_s(cs, s_in, n_si, u_at)) > 1:
            raise FMICallException("fmi2SetReal", status)
        if (status := get_s(cs, s_out, n_so, y_at)) > 1:
            raise FMICallException("fmi2GetReal", status)
        if (status := set_c(cc, c_in, n_ci, y_at)) > 1:
            raise FMICallException("fmi2SetReal", status)
        if rope:
            if (status := get_p(cp, rope_in, 1, l_dot_at)) > 1:
                raise FMICallException("fmi2GetReal", status)
            if (status := set_c(cc, rope_out, 1, l_dot_at)) > 1:
                raise FMICallException("fmi2SetReal", status)
        if (status := get_c(cc, c_out, n_co, out_at + k * out_row)) > 1:
            raise FMICallException("fmi2GetReal", status)
        if k < last:
            if (status := step_p(cp, t, h, 1)) > 1:
                raise FMICallException("fmi2DoStep", status)
            if (status := step_s(cs, t, h, 1)) > 1:
                raise FMICallException("fmi2DoStep", status)
            if (status := step_c(cc, t, h, 1)) > 1:
                raise FMICallException("fmi2DoStep", status)


def cores():
    """The number of cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def _timed(function, item):
    begin = perf_counter()
    result = function(item)
    return result, perf_counter() - begin, os.getpid()


def parallel(function, items, workers=None, timed=False):
    """[function(item) for item in items] on a pool of `workers` processes (default one per
    core, at most one per item; 1 runs them in this process), in the order of `items`.
    With `timed` each result comes as (result, its wall time in s, the worker's pid)."""
    items = list(items)
    workers = max(1, min(workers or cores(), len(items)))
    task = partial(_timed, function)
    if workers == 1:
        results = [task(item) for item in items]
    else:
        # fork on Linux: a worker starts in milliseconds with the master imported and the
        # parent's settings (a test's FMU_DIR); spawn where fork is not safe.
        context = multiprocessing.get_context("fork" if sys.platform.startswith("linux") else "spawn")
        with ProcessPoolExecutor(workers, mp_context=context) as pool:
            results = list(pool.map(task, items))
    return results if timed else [r for r, _, _ in results]


# fmpy's FMICallException does not unpickle from its args (its message): a worker's
# exception reaches the parent by its function and status instead.
copyreg.pickle(FMICallException, lambda e: (FMICallException, (e.function, e.status)))


@dataclass
class Study:
    """Simulated cases, keyed by Case in the order given, and how long they took."""

    runs: dict
    wall: float  # s, the whole study
    times: dict  # Case -> s, each case's own wall time in its worker
    pids: dict  # Case -> the process id of the worker that ran it

    @property
    def workers(self):
        """The number of worker processes that ran cases."""
        return len(set(self.pids.values()))


def run_study(selection=None, workers=None):
    """Simulate `selection` (the paper's cases by default) on a pool of `workers`
    processes (default one per core), each case in a worker with its own FMU instances."""
    selection = list(cases() if selection is None else selection)
    begin = perf_counter()
    results = parallel(partial(simulate, fmu_dir=FMU_DIR), selection, workers, timed=True)
    wall = perf_counter() - begin
    return Study(
        runs={c: run for c, (run, _, _) in zip(selection, results)},
        wall=wall,
        times={c: seconds for c, (_, seconds, _) in zip(selection, results)},
        pids={c: pid for c, (_, _, pid) in zip(selection, results)},
    )


def study(selection=None, workers=None):
    """Every case (the paper's by default) simulated, keyed by Case; see run_study."""
    return run_study(selection, workers).runs


class _Probe:
    """An instrumented pass: each FMI function of record's step loop with its calls and
    their time, and the time spent loading the FMUs (load)."""

    def __init__(self):
        self.loading = 0.0
        self.calls = {}  # name -> [calls, s]
        self.bias = 0.0
        # What timing a call adds to it, taken off every call: the bracket around `int()`.
        nothing = self.timed("nothing", int)
        for _ in range(20000):
            nothing()
        self.bias = self.seconds("nothing") / self.calls.pop("nothing")[0]

    def timed(self, name, function):
        slot = self.calls.setdefault(name, [0, 0.0])
        pc = perf_counter

        def call(*args):
            begin = pc()
            status = function(*args)
            slot[1] += pc() - begin
            slot[0] += 1
            return status

        return call

    def seconds(self, name):
        calls, total = self.calls.get(name, (0, 0.0))
        return max(0.0, total - calls * self.bias)


_PROBE = None  # the _Probe of an instrumented pass, None otherwise


def breakdown(case):
    """Where the time of `case` goes, as fractions of its wall time (the faster of two
    plain runs in this process): an instrumented pass times every FMI call of the step
    loop (inside the FMUs, the ctypes call included) and the loading of the FMUs; an
    empty FMI call (fmi2GetReal of no variable, the fastest of 20 batches of 1000) gives
    what the ctypes call itself costs."""
    global _PROBE
    walls = []
    for _ in range(2):
        begin = perf_counter()
        simulate(case, fmu_dir=FMU_DIR)
        walls.append(perf_counter() - begin)
    wall = min(walls)
    _PROBE = probe = _Probe()
    try:
        simulate(case, fmu_dir=FMU_DIR)
    finally:
        _PROBE = None
    crane = start(load("OverheadCrane", "empty", FMU_DIR), {})
    try:
        empty = _REAL_IO(ctypes.cast(crane.slave.dll.fmi2GetReal, ctypes.c_void_p).value)
        component, value = crane.slave.component, ctypes.addressof((ctypes.c_double * 1)())
        batches = []
        for _ in range(20):
            begin = perf_counter()
            for _ in range(1000):
                empty(component, None, 0, value)
            batches.append((perf_counter() - begin) / 1000)
    finally:
        crane.close()
    names = [n for n, _ in _FMI2_CALLS]
    calls = sum(probe.calls[n][0] for n in names)
    return {
        "case": case,
        "wall": wall,  # s
        "calls": calls,
        "fmu": {n[4].lower() + n[5:]: probe.seconds(n) / wall for n in names},  # doStep, ...
        "empty_call": min(batches),  # s
        "ctypes": calls * min(batches) / wall,
        "loading": probe.loading / wall,
    }


def timing(result):
    """The study's wall time and workers, and where a case's time goes (the breakdown of
    the case of median time in the study), as text."""
    order = sorted(result.times, key=result.times.get)
    b = breakdown(order[len(order) // 2])
    fmu = sum(b["fmu"].values())
    serial = sum(result.times.values())
    c = b["case"]
    per_function = ", ".join(f"{n} {100 * f:.1f} %" for n, f in sorted(b["fmu"].items(), key=lambda i: -i[1]))
    rest = 1 - fmu - b["loading"]
    return "\n".join(
        [
            f"paper study: {len(result.runs)} cases in {result.wall:.2f} s wall on {result.workers} worker "
            f"process{'es' * (result.workers != 1)} ({cores()} cores); the cases' own wall times add up to "
            f"{serial:.2f} s ({serial / result.wall:.2f} cases at a time on average)",
            f"where a case's time goes: {c.shaper}, {c.drive}, l = {c.l:g} m, m = {c.m:g} kg (the median case; "
            f"{1e3 * b['wall']:.0f} ms here), an instrumented pass timing its {b['calls']} FMI calls:",
            f"  inside the FMUs (FMI calls)  {100 * fmu:5.1f} %  {per_function}",
            f"    of which the ctypes call  ~{100 * b['ctypes']:4.1f} %  ({1e6 * b['empty_call']:.2f} us a call, "
            "timed on an empty fmi2GetReal)",
            f"  master (Python)              {100 * (1 - fmu):5.1f} %  loading the FMUs {100 * b['loading']:.1f} % "
            f"(unzip, XML, dlopen), the step loop and the rest {100 * rest:.1f} %",
        ]
    )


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


def write_rows(rows, out, stem):
    """The rows (dicts with the same keys) as `out/stem.csv` and as a Markdown table in
    `out/stem.md`; returns the Markdown."""
    with open(out / f"{stem}.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    lines = ["| " + " | ".join(rows[0]) + " |", "|" + "---|" * len(rows[0])]
    lines += ["| " + " | ".join(str(v) for v in r.values()) + " |" for r in rows]
    text = "\n".join(lines) + "\n"
    (out / f"{stem}.md").write_text(text)
    return text


def write_study(rows, out, stem, draw):
    """A side study's files: its table (`write_rows`, also printed) and its figure
    `out/stem.png` (drawn by `draw(out)`)."""
    print(write_rows(rows, out, stem))
    draw(out)
    print(f"wrote {out / f'{stem}.csv'}, {out / f'{stem}.md'} and {out / f'{stem}.png'}")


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
    """Simulate the paper's cases, print and write the table, draw the figures. Returns
    the study's timing (see `timing`) as text."""
    result = run_study()
    print(write_rows(table(result.runs), out, "results"))
    plot(result.runs, out)
    print(f"\nwrote {out / 'results.csv'}, {out / 'results.md'} and the plots in {out}\n")
    return timing(result)


def main(argv=None):
    import hoisting  # beyond the paper: the same move while the rope is hoisted
    import two_mode  # beyond the paper: a hook and rigging, two swing modes

    def produce(out):
        begin = perf_counter()
        summary = report(out)
        paper_done = perf_counter()
        hoisting.report(out)
        hoisting_done = perf_counter()
        two_mode.report(out)
        end = perf_counter()
        print(f"\n{summary}")
        print(
            f"paper.py: {end - begin:.2f} s: the paper's study, tables, plots and timing {paper_done - begin:.2f} s, "
            f"the hoisting study ({len(hoisting.cases())} cases, the same pool) {hoisting_done - paper_done:.2f} s, "
            f"the two-mode study ({len(two_mode.cases())} cases) {end - hoisting_done:.2f} s"
        )

    return front_door(__doc__, argv, produce)


if __name__ == "__main__":
    sys.exit(main())
