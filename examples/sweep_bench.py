"""Throughput of the sweep, measured side by side in one run: cases per second of one
worker with the fmpy master and with the native runner (sweep-runner) on the same cases,
and of whole sweeps with 1 and 2 local workers (native runner), with the scaling ratio.

    scripts/sweep-bench [--cases N]
"""

import argparse
import pathlib
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

import sweep  # noqa: E402


def grid(cases, folder):
    """A definition of `cases` cases: rope lengths over the operating range, ZV and EI."""
    path = pathlib.Path(folder) / "bench.toml"
    path.write_text(f'name = "bench"\n[axes]\nl = {{from = 1.5, to = 3.5, steps = {max(1, cases // 2)}}}\nshaper = ["ZV", "EI"]\n')
    return path


def per_worker(cases, folder):
    """Cases/s of run_batch in this process, for each runner, on the same cases."""
    _, stop_time, todo = sweep.read_definition(grid(cases, folder))
    rates = {}
    for runner in ("fmpy", "native"):
        shipped = sweep.shipment(runner)
        sweep.run_batch(todo[:1], shipped, stop_time)  # warm up: the folder, the imports
        start = time.perf_counter()
        sweep.run_batch(todo, shipped, stop_time)
        rates[runner] = len(todo) / (time.perf_counter() - start)
    return rates


def scaling(cases, folder):
    """Cases/s of whole sweeps (cluster start included) with 1 and 2 local workers."""
    rates = {}
    for workers in (1, 2):
        out = pathlib.Path(folder) / f"out-{workers}"
        start = time.perf_counter()
        sweep.sweep(grid(cases, folder), out, workers=workers, batch=4, progress=False, runner="native")
        rates[workers] = cases / (time.perf_counter() - start)
    return rates


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=16, help="cases per measurement (default 16)")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as folder:
        rates = per_worker(args.cases, folder)
        print(f"one worker, {args.cases} cases: fmpy master {rates['fmpy']:.2f} cases/s, "
              f"native runner {rates['native']:.2f} cases/s, ratio {rates['native'] / rates['fmpy']:.1f}")
        big = 8 * args.cases
        local = scaling(big, folder)
        print(f"local cluster, native runner, {big} cases: 1 worker {local[1]:.2f} cases/s, "
              f"2 workers {local[2]:.2f} cases/s, scaling {local[2] / local[1]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
