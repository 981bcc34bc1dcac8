"""Throughput of the sweep, measured side by side in one run: cases per second of one
worker for each drive, with the fmpy master written on fmpy's API (FMU2Slave getReal,
setReal, doStep), with the study's fmpy master (paper.record: the same calls by address)
and with the native runner (sweep-runner), on the same cases; then whole sweeps with 1
and 2 local workers (native runner), with the scaling ratio. Each per-worker figure is
the best of three rounds, the masters taking turns.

    scripts/sweep-bench [--cases N]
"""

import argparse
import pathlib
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

import paper  # noqa: E402
import sweep  # noqa: E402

DRIVES = ("PD", "kinematic")
# Per worker: (label, runner, whether paper.record calls the FMI functions by address).
MASTERS = (("fmpy API", "fmpy", False), ("fmpy study", "fmpy", True), ("native", "native", True))
# Rounds per measurement: the machines here are noisy, and the fastest round is the one
# least disturbed.
ROUNDS = 3


def grid(cases, folder, drives=DRIVES):
    """A definition of `cases` cases per drive: rope lengths over the operating range, ZV
    and EI."""
    path = pathlib.Path(folder) / "bench.toml"
    axes = f'l = {{from = 1.5, to = 3.5, steps = {max(1, cases // 2)}}}\nshaper = ["ZV", "EI"]\n'
    drive = ", ".join(f'"{d}"' for d in drives)
    path.write_text(f'name = "bench"\n[axes]\n{axes}drive = [{drive}]\n')
    return path


def per_worker(cases, folder, drive, rounds=ROUNDS):
    """Cases/s of run_batch in this process for each master, on the same cases: the best
    of `rounds` rounds, the masters taking turns in each."""
    _, stop_time, todo = sweep.read_definition(grid(cases, folder, [drive]))
    shipped = {runner: sweep.shipment(runner) for _, runner, _ in MASTERS}
    rates = {}
    for turn in range(rounds):
        for label, runner, direct in MASTERS:
            paper.DIRECT_CALLS = direct
            try:
                if turn == 0:  # warm up: the folder, the imports
                    sweep.run_batch(todo[:1], shipped[runner], stop_time)
                start = time.perf_counter()
                sweep.run_batch(todo, shipped[runner], stop_time)
                rate = len(todo) / (time.perf_counter() - start)
                rates[label] = max(rate, rates.get(label, 0.0))
            finally:
                paper.DIRECT_CALLS = True
    return rates


def scaling(cases, folder):
    """Cases/s of whole sweeps (cluster start included) with 1 and 2 local workers."""
    rates = {}
    for workers in (1, 2):
        out = pathlib.Path(folder) / f"out-{workers}"
        start = time.perf_counter()
        sweep.sweep(grid(cases // 2, folder), out, workers=workers, batch=4, progress=False, runner="native")
        rates[workers] = cases / (time.perf_counter() - start)
    return rates


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=16, help="cases per measurement (default 16)")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as folder:
        print(f"one worker, {args.cases} cases per drive, cases/s:")
        print(f"{'drive':<10} {'fmpy API':>9} {'fmpy study':>11} {'native':>8}   native / API   native / study")
        for drive in DRIVES:
            r = per_worker(args.cases, folder, drive)
            print(f"{drive:<10} {r['fmpy API']:9.2f} {r['fmpy study']:11.2f} {r['native']:8.2f}   "
                  f"{r['native'] / r['fmpy API']:12.1f}   {r['native'] / r['fmpy study']:14.1f}")
        big = 8 * args.cases
        local = scaling(big, folder)
        print(f"local cluster, native runner, {big} cases (both drives): 1 worker {local[1]:.2f} cases/s, "
              f"2 workers {local[2]:.2f} cases/s, scaling {local[2] / local[1]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
