"""Robustness sweeps of the crane system on Dask: every case of a grid (rope length,
payload, shaper design, drive, design-frequency error, move distance, ...) run through
the FMUs by examples/paper.py's master, on a local cluster or on a cluster by address.

    scripts/sweep examples/sweeps/paper_dense.toml [--out DIR] [--scheduler tcp://HOST:PORT]
                  [--workers N] [--batch N] [--max-cases N] [--runner native|fmpy]

The sweep definition (TOML) names the axes and their values, a list (`l = [1.9, 2.5]`) or
a range (`l = {from = 1.5, to = 3.5, steps = 9}`); every combination is one case. Axes:
`l`, `m` (the crane's rope length and payload), `shaper` (InputShaper's design names),
`drive` (`PD` or `kinematic`), `f_n_error` (the shaper designed for f_n (1 + error) of the
2.5 m rope), `zeta`, `V_tol`, `X`, `Y` (the move), `hoist` (the rope length change of
MotionProfile's hoist during the move, from 5 s at 0.2 m/s; 0, the default, is none), plus
fixed `stop_time`.

Results: one Parquet dataset (a folder of part files, pyarrow) with one row per case and
axis: every input, the residual swing (largest |theta| over the 70 s after the shaped
reference has ended), the largest swing until then, the move time, and the FMU's message
for a case that failed. A sweep started again skips the cases already in the dataset.
"""

import argparse
import atexit
import hashlib
import itertools
import json
import os
import pathlib
import shutil
import sys
import tempfile
import threading
import tomllib

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

import paper  # noqa: E402
from cosim import FMICallException  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
# What a worker needs to import to run a case, dependencies first.
MASTER_MODULES = ("cosim.py", "shaper_closed_form.py", "paper.py", "sweep.py")
FMUS = ("MotionProfile", "InputShaper", "OverheadCrane")
RUNNER = "sweep-runner"  # the native runner's binary (cargo build --release -p sweep-runner)
DIGEST = "digest"  # the archives' hash, computed once by the client, keys the worker's folder
RUNNER_TIMEOUT = 120  # s a case at most: a case takes well under 1 s
AXES = ("l", "m", "shaper", "drive", "f_n_error", "zeta", "V_tol", "X", "Y", "hoist")
DEFAULTS = {
    "l": paper.L_DESIGN,
    "m": paper.M_NOMINAL,
    "shaper": "ZV",
    "drive": "PD",
    "f_n_error": 0.0,
    "zeta": 0.0,
    "V_tol": 0.05,
    "X": 8.0,
    "Y": 4.0,
    "hoist": 0.0,
}
COLUMNS = (
    "case_id", "axis", *AXES, "residual_deg", "max_swing_deg", "move_time_s", "error",
)  # fmt: skip


class SweepError(Exception):
    """A problem with the sweep definition or the set-up, said so that a user can act."""


def axis_values(name, spec):
    """The values of one axis: a list, a single value, or {from, to, steps}."""
    if name not in AXES:
        raise SweepError(f"unknown axis '{name}': the axes are {', '.join(AXES)}")
    if isinstance(spec, dict):
        missing = {"from", "to", "steps"} - spec.keys()
        if missing or spec["steps"] < 1:
            raise SweepError(f"axis '{name}': a range needs from, to and steps >= 1 (got {spec})")
        return [float(v) for v in np.linspace(spec["from"], spec["to"], int(spec["steps"]))]
    values = list(spec) if isinstance(spec, list) else [spec]
    if name in ("shaper", "drive"):
        return values
    try:  # 8 and 8.0 are one case
        return [float(v) for v in values]
    except (TypeError, ValueError):
        raise SweepError(f"axis '{name}': the values must be numbers (got {values})") from None


def read_definition(path):
    """The sweep's name, its stop time and its cases (dicts of every axis)."""
    try:
        definition = tomllib.loads(pathlib.Path(path).read_text())
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise SweepError(f"cannot read the sweep definition {path}: {e}") from None
    axes = definition.get("axes", {})
    if not axes:
        raise SweepError(f"{path} has no [axes] table: name at least one axis")
    names = list(axes)
    values = [axis_values(n, axes[n]) for n in names]
    for name, allowed in (("shaper", paper.SHAPER_ITEMS), ("drive", paper.DRIVES)):
        for value in axis_values(name, axes.get(name, DEFAULTS[name])):
            if value not in allowed:
                raise SweepError(f"axis '{name}': '{value}' is not one of {', '.join(allowed)}")
    stop_time = float(definition.get("stop_time", paper.STOP_TIME))
    cases = {}
    for combination in itertools.product(*values):
        case = {**DEFAULTS, **dict(zip(names, combination))}
        case["case_id"] = case_id(case, stop_time)
        cases.setdefault(case["case_id"], case)  # a value given twice is one case
    return definition.get("name", pathlib.Path(path).stem), stop_time, list(cases.values())


def case_id(case, stop_time):
    """A stable id of the case's inputs and stop time: the same case always gets the same
    id, and a changed stop time makes the rows of the old one not count."""
    # An axis at its default that older sweeps did not have (the hoist) is left out, so
    # that their datasets keep their ids.
    given = {a: case[a] for a in AXES if not (a == "hoist" and case[a] == DEFAULTS[a])}
    text = json.dumps({"stop_time": stop_time, **given}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


# ---- on a worker -------------------------------------------------------------------------

_EXTRACTED = {}


def fmu_folder(archives):
    """A folder with the .fmu files (and the native runner, if it travels with them),
    written once per worker process and reused: in the dask worker's local directory,
    which dask removes with the worker, or a temporary folder removed at exit."""
    key = archives[DIGEST]
    if key not in _EXTRACTED:
        try:
            from distributed import get_worker

            base = get_worker().local_directory
        except (ImportError, ValueError):  # not on a dask worker
            base = None
        folder = pathlib.Path(tempfile.mkdtemp(prefix="antisway-sweep-", dir=base))
        atexit.register(shutil.rmtree, folder, ignore_errors=True)
        for name in FMUS:
            (folder / f"{name}.fmu").write_bytes(archives[name])
        if RUNNER in archives:
            (folder / RUNNER).write_bytes(archives[RUNNER])
            (folder / RUNNER).chmod(0o755)
        _EXTRACTED[key] = folder
    return _EXTRACTED[key]


def row(case, axis, result=None, error=None):
    """One row of the dataset: the case's inputs, and the axis's result (residual_deg,
    max_swing_deg, move_time_s) or NaN with the error that stopped the case."""
    missing = {"residual_deg": np.nan, "max_swing_deg": np.nan, "move_time_s": np.nan}
    return {"case_id": case["case_id"], "axis": axis, **{a: case[a] for a in AXES},
            **(result or missing), "error": error}  # fmt: skip


def run_case(case, fmu_dir, stop_time):
    """The rows (one per axis) of one case, or rows carrying the failure's message."""
    plant = paper.Case(case["shaper"], case["drive"], l=case["l"], m=case["m"])
    extra = {
        "MotionProfile": {"X": case["X"], "Y": case["Y"], "hoist_change": case["hoist"]},
        "InputShaper": {"zeta": case["zeta"], "V_tol": case["V_tol"]},
    }
    f_n = paper.F_N_DESIGN * (1.0 + case["f_n_error"])
    try:
        run = paper.simulate(plant, f_n=f_n, stop_time=stop_time, extra=extra, fmu_dir=fmu_dir)
    except (paper.StudyError, FMICallException) as e:  # a failed case is a row, not the end
        return [row(case, axis, error=str(e) or type(e).__name__) for axis in ("x", "y")]
    rows = []
    for k, axis in enumerate(("x", "y")):
        m = run.metrics(k)
        result = {
            "residual_deg": float(np.degrees(m["residual"])),
            "max_swing_deg": float(np.degrees(m["max_swing"])),
            "move_time_s": float(run.reference_end),
        }
        rows.append(row(case, axis, result))
    return rows


def run_batch(cases, archives, stop_time):
    """A task: the rows of every case of the batch, by the native runner where it came
    with the archives, else by the fmpy master."""
    folder = fmu_folder(archives)
    if RUNNER in archives:
        return run_native(cases, folder, stop_time)
    return [row for case in cases for row in run_case(case, folder, stop_time)]


def native_case(case, stop_time):
    """A case as the native runner reads it (sweep-runner/src/main.rs, `Case`)."""
    return {
        "case_id": case["case_id"], "l": case["l"], "m": case["m"],
        "shaper": paper.SHAPER_ITEMS[case["shaper"]], "f_n": paper.F_N_DESIGN * (1.0 + case["f_n_error"]),
        "zeta": case["zeta"], "V_tol": case["V_tol"], "drive": paper.DRIVES[case["drive"]],
        "X": case["X"], "Y": case["Y"], "hoist": case["hoist"], "h": paper.H, "stop_time": stop_time, "window": paper.RESIDUAL_WINDOW,
    }  # fmt: skip


# The native runner of each FMU folder and thread, started once per worker thread and fed
# one case at a time, so that no task pays for its start (about 30 ms: the FMUs' libraries
# loaded); a dask worker with several threads runs one runner per thread.
_RUNNERS = {}


def _stop_runner(runner):
    """End a native runner: its input closed, it finishes the case it is on and exits."""
    try:
        runner.stdin.close()
        runner.wait(timeout=RUNNER_TIMEOUT)
    except (OSError, ValueError):
        pass
    except Exception:  # noqa: BLE001 - a runner that does not stop is killed
        runner.kill()


def native_runner(folder):
    """This thread's native runner for the FMUs in `folder`, started on first use (again
    if it died) and stopped at exit."""
    import subprocess

    key = (folder, threading.get_ident())
    runner = _RUNNERS.get(key)
    if runner is None or runner.poll() is not None:
        log = tempfile.TemporaryFile()  # what it says before it dies
        runner = subprocess.Popen(
            [str(folder / RUNNER), str(folder)], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
            stderr=log, text=True, bufsize=1,
        )  # fmt: skip
        runner.log = log
        _RUNNERS[key] = runner
        atexit.register(_stop_runner, runner)
    return runner


def ask_runner(runner, case, stop_time):
    """The native runner's answer to one case (a JSON line each way), or `None` where it
    died or took over RUNNER_TIMEOUT s."""
    import selectors

    try:
        runner.stdin.write(json.dumps(native_case(case, stop_time)) + "\n")
        runner.stdin.flush()
    except OSError:
        return None
    # One answer per question, written whole: nothing is buffered ahead of the line awaited.
    with selectors.DefaultSelector() as selector:
        selector.register(runner.stdout, selectors.EVENT_READ)
        line = runner.stdout.readline() if selector.select(RUNNER_TIMEOUT) else ""
    try:
        return json.loads(line) if line else None
    except json.JSONDecodeError:
        return None


def run_native(cases, folder, stop_time):
    """The rows of `cases` from the worker's native runner, one case after the other."""
    import subprocess

    by_id = {c["case_id"]: c for c in cases}
    outcomes = []
    for case in cases:
        runner = native_runner(folder)
        outcome = ask_runner(runner, case, stop_time)
        if outcome is None:
            _RUNNERS.pop((folder, threading.get_ident()), None)
            try:  # a runner that closed its output is exiting: its status
                runner.wait(timeout=5)
            except subprocess.TimeoutExpired:
                pass
            why = f"took over {RUNNER_TIMEOUT} s" if runner.poll() is None else f"exited ({runner.returncode})"
            runner.kill()
            runner.wait()
            runner.log.seek(0)
            said = runner.log.read().decode(errors="replace").strip() or "no message"
            raise SweepError(f"the native runner {why} on case {case['case_id']}: {said}")
        outcomes.append(outcome)
    if [o["case_id"] for o in outcomes] != [c["case_id"] for c in cases]:
        said = "; ".join(o["error"] or "" for o in outcomes if o["case_id"] not in by_id)
        raise SweepError(f"the native runner answered other cases than it was asked: {said}")
    rows = []
    for outcome in outcomes:
        case = by_id[outcome["case_id"]]
        for k, axis in enumerate(("x", "y")):
            result = outcome["axes"][k] if outcome["axes"] else None
            rows.append(row(case, axis, result, outcome["error"]))
    return rows


# ---- the dataset ---------------------------------------------------------------------------


def done_ids(out):
    """The case ids already in the dataset at `out` (none if there is no dataset)."""
    import pyarrow.parquet as pq

    parts = sorted(pathlib.Path(out).glob("part-*.parquet"))
    if not parts:
        return set()
    return set(pq.read_table([str(p) for p in parts], columns=["case_id"]).column("case_id").to_pylist())


def write_part(out, rows):
    """Append `rows` as one part file, written whole under a temporary name and renamed,
    so that an interrupted sweep leaves no half-written part behind."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    table = pa.Table.from_pylist(rows, schema=schema())
    name = f"part-{rows[0]['case_id']}-{len(rows)}.parquet"
    temporary = out / f".{name}.partial"
    pq.write_table(table, temporary)
    os.replace(temporary, out / name)


def schema():
    import pyarrow as pa

    numbers = {"l", "m", "f_n_error", "zeta", "V_tol", "X", "Y", "hoist", "residual_deg", "max_swing_deg", "move_time_s"}
    return pa.schema([(c, pa.float64() if c in numbers else pa.string()) for c in COLUMNS])


def read_dataset(out):
    """Every row of the dataset at `out`, as dicts."""
    import pyarrow.parquet as pq

    parts = sorted(pathlib.Path(out).glob("part-*.parquet"))
    return pq.read_table([str(p) for p in parts], schema=schema()).to_pylist() if parts else []


# ---- the pictures and the summary ---------------------------------------------------------


def frequency_ratio(row):
    """omega / omega_n of a row: the pendulum's small-swing frequency for its rope over the
    frequency the shaper was designed for."""
    return float(np.sqrt(paper.L_DESIGN / row["l"]) / (1.0 + row["f_n_error"]))


def percent_of_unshaped(rows):
    """(row, residual in % of the unshaped case of the same plant and move) for every shaped
    row whose unshaped case is in the dataset; the worse axis of each case."""
    def plant(r):
        return (r["drive"], r["l"], r["m"], r["X"], r["Y"], r["hoist"], r["axis"])

    unshaped = {plant(r): r["residual_deg"] for r in rows if r["shaper"] == "none" and not r["error"]}
    worst = {}
    for r in rows:
        base = unshaped.get(plant(r))
        if r["shaper"] == "none" or r["error"] or not base:
            continue
        key = r["case_id"]
        value = 100.0 * r["residual_deg"] / base
        if key not in worst or value > worst[key][1]:
            worst[key] = (r, value)
    return list(worst.values())


def band_width(points, level=5.0):
    """The total width, in omega / omega_n, where the residual stays at or below `level` %:
    over the sampled (ratio, residual) points, linear between neighbours. For EI this is
    both lobes of its band (its residual at omega_n is its V_tol, 5 %)."""
    worst = {}
    for ratio, value in points:  # several cases at one ratio: the worst of them
        worst[ratio] = max(value, worst.get(ratio, value))
    points = sorted(worst.items())
    width = 0.0
    for (r0, v0), (r1, v1) in zip(points, points[1:]):
        if v0 <= level and v1 <= level:
            width += r1 - r0
        elif (v0 <= level) != (v1 <= level):
            crossing = r0 + (level - v0) / (v1 - v0) * (r1 - r0)
            width += crossing - r0 if v0 <= level else r1 - crossing
    return float(width)


def report(out, rows):
    """Heat maps of the residual (% of unshaped) over rope length x payload per design and
    drive, the measured sensitivity curves over the linear V of eq. 4, and summary.csv
    (measured I_5% against the linear one), into `out`."""
    import csv

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = pathlib.Path(out)
    shaped = percent_of_unshaped(rows)
    designs = sorted({r["shaper"] for r, _ in shaped}, key=list(paper.SHAPER_ITEMS).index)
    drives = sorted({r["drive"] for r, _ in shaped})
    written = []
    def nominal(r):
        # The maps show l x m with every other axis at its default (or its one value).
        return all(r[a] == DEFAULTS[a] or len({q[a] for q, _ in shaped}) == 1
                   for a in ("f_n_error", "zeta", "V_tol", "X", "Y", "hoist"))  # fmt: skip

    for drive in drives:
        cells = [(r, v) for r, v in shaped if r["drive"] == drive and nominal(r)]
        ls = sorted({r["l"] for r, _ in cells})
        ms = sorted({r["m"] for r, _ in cells})
        if len(ls) < 2 or len(ms) < 2 or not designs:
            continue
        fig, axes = plt.subplots(
            1, len(designs), figsize=(3.4 * len(designs) + 1.0, 3.4), squeeze=False, constrained_layout=True
        )
        for ax, design in zip(axes[0], designs):
            grid = np.full((len(ms), len(ls)), np.nan)
            for r, v in cells:
                if r["shaper"] == design:
                    grid[ms.index(r["m"]), ls.index(r["l"])] = v
            image = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis", vmin=0, vmax=25,
                              extent=(ls[0], ls[-1], ms[0], ms[-1]))  # fmt: skip
            ax.set_title(f"{design}, {drive} drive")
            ax.set_xlabel("rope length l (m)")
        axes[0][0].set_ylabel("payload m (kg)")
        fig.colorbar(image, ax=axes[0].tolist(), label="residual, % of unshaped")
        path = out / f"map_{drive}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    summary = []
    if designs:
        fig, axes = plt.subplots(
            1, len(designs), figsize=(3.4 * len(designs), 3.2), squeeze=False, sharey=True, constrained_layout=True
        )
        ratio = np.linspace(0.5, 1.6, 400)
        for ax, design in zip(axes[0], designs):
            linear = None
            if design in ("ZV", "ZVD", "ZVDD", "ZVDDD", "EI"):
                v = 100.0 * paper.sensitivity(design, ratio)
                ax.plot(ratio, v, "k-", lw=1, label="linear V (eq. 4)")
                linear = band_width(list(zip(ratio, v)))
            for drive, marker in zip(drives, "o^"):
                # A hoisting case has no one frequency: it is left out of the curve.
                pts = [(frequency_ratio(r), v) for r, v in shaped
                       if r["shaper"] == design and r["drive"] == drive and r["hoist"] == 0.0]  # fmt: skip
                if pts:
                    ax.plot(*zip(*sorted(pts)), marker, ms=3, label=drive)
                    summary.append({"design": design, "drive": drive, "measured_I5": round(band_width(pts), 4),
                                    "linear_I5": None if linear is None else round(linear, 4), "cases": len(pts)})  # fmt: skip
            ax.axhline(5.0, color="r", lw=0.8, ls="--")
            ax.set_title(design)
            ax.set_xlabel("omega / omega_n")
            ax.set_ylim(0, 60)
        axes[0][0].set_ylabel("residual, % of unshaped")
        axes[0][0].legend(fontsize=7)
        path = out / "sensitivity_measured.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    with open(out / "summary.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=["design", "drive", "measured_I5", "linear_I5", "cases"])
        writer.writeheader()
        writer.writerows(summary)
    written.append(out / "summary.csv")
    return written


# ---- the engine ----------------------------------------------------------------------------


def shipment(runner):
    """What travels to the workers for `runner`: the .fmu files, the native runner's
    binary where it runs the cases, and their hash (computed here, once)."""
    archives = {}
    for fmu in FMUS:
        path = paper.FMU_DIR / f"{fmu}.fmu"
        if not path.is_file():
            raise SweepError(f"{path} is missing: build the FMUs first with scripts/build-fmus")
        archives[fmu] = path.read_bytes()
    if runner == "native":
        binary = ROOT / "target" / "release" / RUNNER
        if not binary.is_file():
            raise SweepError(f"{binary} is missing: build it with cargo build --release -p sweep-runner")
        archives[RUNNER] = binary.read_bytes()
    elif runner != "fmpy":
        raise SweepError(f"unknown runner '{runner}': the runners are fmpy and native")
    archives[DIGEST] = hashlib.sha256(b"".join(archives[n] for n in sorted(archives))).hexdigest()
    return archives


def sweep(definition, out, scheduler=None, workers=None, batch=4, max_cases=None, progress=True, runner="native"):
    """Run every case of `definition` not yet in the dataset at `out` with `runner`
    (`fmpy`: the paper's master on fmpy; `native`: sweep-runner, the same master in Rust
    on the fmi crate); returns the number of cases run. `max_cases` stops after that many
    new cases (a partial sweep)."""
    from dask.distributed import Client, LocalCluster, as_completed

    name, stop_time, cases = read_definition(definition)
    done = done_ids(out)
    todo = [c for c in cases if c["case_id"] not in done]
    if max_cases is not None:
        todo = todo[:max_cases]
    archives = shipment(runner)
    if not todo:
        print(f"{name}: all {len(cases)} cases are in {out} already")
        return 0
    cluster = None
    if scheduler:
        client = Client(scheduler)
        # The workers of a cluster started elsewhere import the master from these files.
        for module in MASTER_MODULES:
            client.upload_file(str(EXAMPLES / module))
    else:
        n = workers or os.cpu_count() or 1
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        # One object (a hashed key), not a dict, whose keys would name global dask keys.
        [shared] = client.scatter([archives], broadcast=True)
        batches = [todo[i : i + batch] for i in range(0, len(todo), batch)]
        futures = [client.submit(run_batch, b, shared, stop_time, pure=False) for b in batches]
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=len(todo), unit="case", desc=name, file=sys.stderr)
        for future in as_completed(futures):
            rows = future.result()
            write_part(out, rows)
            if bar is not None:
                bar.update(len(rows) // 2)
        if bar is not None:
            bar.close()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return len(todo)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("definition", help="the sweep definition (TOML), e.g. examples/sweeps/paper_dense.toml")
    parser.add_argument("--out", help="the dataset folder (default target/sweep/<name>)")
    parser.add_argument("--scheduler", help="a running dask scheduler, tcp://HOST:PORT (default: a local cluster)")
    parser.add_argument("--workers", type=int, help="local worker processes (default: one per core)")
    parser.add_argument("--batch", type=int, default=4, help="cases per task (default 4)")
    parser.add_argument("--max-cases", type=int, help="stop after this many new cases")
    parser.add_argument("--runner", choices=["fmpy", "native"], default="native",
                        help="native: the Rust runner on the fmi crate (default); fmpy: the paper's master on fmpy")
    args = parser.parse_args(argv)
    try:
        name, _, cases = read_definition(args.definition)
        out = pathlib.Path(args.out or ROOT / "target" / "sweep" / name)
        ran = sweep(args.definition, out, args.scheduler, args.workers, args.batch, args.max_cases, runner=args.runner)
    except SweepError as e:
        print(f"sweep: {e}", file=sys.stderr)
        return 2
    rows = read_dataset(out)
    failed = {r["case_id"] for r in rows if r["error"]}
    print(f"{name}: ran {ran} cases; the dataset {out} holds {len(rows) // 2} of {len(cases)} ({len(failed)} failed)")
    for path in report(out, rows):
        print(f"  wrote {path}")
    return 0


if __name__ == "__main__":
    # Run as the module `sweep`, not `__main__`: the tasks then reach the workers as
    # references to this module (which they import, or get by Client.upload_file), and
    # its per-worker folder cache is the workers' own.
    import sweep as module

    sys.exit(module.main())
