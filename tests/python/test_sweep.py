"""The robustness sweep on Dask (examples/sweep.py): a small grid on a LocalCluster gives
the paper master's numbers, a resumed sweep the full dataset with no duplicate, a failing
case a row with the FMU's message; bad definitions are refused by name; and a sweep on a
real `dask scheduler` with two `dask worker` processes on 127.0.0.1 survives one worker
killed mid-sweep with every case present exactly once."""

import pathlib
import signal
import socket
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import paper
import sweep

GRID = """
name = "test"
[axes]
l = [2.5, 1.9]
shaper = ["ZV", "EI"]
"""


def definition(tmp_path, text=GRID):
    path = tmp_path / "grid.toml"
    path.write_text(text)
    return path


def rows_by_case(out):
    rows = sweep.read_dataset(out)
    return {(r["case_id"], r["axis"]): r for r in rows}


def test_a_small_grid_gives_the_paper_masters_numbers(tmp_path):
    out = tmp_path / "out"
    assert sweep.sweep(definition(tmp_path), out, workers=2, batch=1, progress=False) == 4
    rows = sweep.read_dataset(out)
    assert len(rows) == 8 and not any(r["error"] for r in rows)
    for l, shaper in [(2.5, "ZV"), (1.9, "EI")]:
        run = paper.simulate(paper.Case(shaper, "PD", l=l))
        for k, axis in enumerate(("x", "y")):
            (row,) = [r for r in rows if r["l"] == l and r["shaper"] == shaper and r["axis"] == axis]
            metrics = run.metrics(k)
            # The same master, the same FMUs: the same bits.
            assert row["residual_deg"] == float(np.degrees(metrics["residual"]))
            assert row["max_swing_deg"] == float(np.degrees(metrics["max_swing"]))
            assert row["move_time_s"] == run.reference_end


def test_a_resumed_sweep_gives_the_full_dataset_with_no_duplicate(tmp_path):
    grid = definition(tmp_path)
    partial, full = tmp_path / "partial", tmp_path / "full"
    assert sweep.sweep(grid, partial, workers=2, batch=1, max_cases=1, progress=False) == 1
    assert len(sweep.done_ids(partial)) == 1
    # Started again: only the three missing cases run.
    assert sweep.sweep(grid, partial, workers=2, batch=1, progress=False) == 3
    assert sweep.sweep(grid, partial, workers=2, progress=False) == 0
    sweep.sweep(grid, full, workers=2, batch=2, progress=False)
    resumed, whole = rows_by_case(partial), rows_by_case(full)
    assert len(sweep.read_dataset(partial)) == len(resumed) == 8
    assert resumed == whole


def test_a_failing_case_is_recorded_with_the_fmus_message(tmp_path):
    grid = definition(tmp_path, 'name = "bad"\n[axes]\nm = [7000.0, -5.0]\n')
    out = tmp_path / "out"
    sweep.sweep(grid, out, workers=1, batch=2, progress=False)
    rows = sweep.read_dataset(out)
    failed = [r for r in rows if r["error"]]
    assert {r["m"] for r in failed} == {-5.0} and len(failed) == 2
    assert "OverheadCrane.fmu refused its parameters" in failed[0]["error"] and "m = -5" in failed[0]["error"]
    assert all(np.isnan(r["residual_deg"]) for r in failed)
    assert all(r["error"] is None and r["residual_deg"] > 0 for r in rows if r["m"] == 7000.0)


@pytest.mark.parametrize(
    "text, said",
    [
        ("[axes]\nrope = [2.5]\n", "unknown axis 'rope'"),
        ('[axes]\nshaper = ["ZW"]\n', "'ZW' is not one of none, ZV"),
        ("[axes]\nl = {from = 1.0, to = 2.0}\n", "a range needs from, to and steps"),
        ("name = 'x'\n", "has no [axes] table"),
    ],
)
def test_a_bad_definition_is_refused_by_name(tmp_path, text, said):
    with pytest.raises(sweep.SweepError, match=None) as e:
        sweep.read_definition(definition(tmp_path, text))
    assert said in str(e.value)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_a_real_cluster_survives_a_killed_worker(tmp_path):
    dask = pathlib.Path(sys.executable).parent / "dask"
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    scheduler = subprocess.Popen(
        [dask, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"], **quiet
    )
    workers = [
        subprocess.Popen(
            [dask, "worker", address, "--nworkers", "1", "--nthreads", "1", "--no-dashboard",
             "--host", "127.0.0.1", "--no-nanny"],
            **quiet,
        )  # fmt: skip
        for _ in range(2)
    ]
    grid = definition(tmp_path, 'name = "cluster"\n[axes]\nl = [1.9, 2.2, 2.5, 2.8]\nshaper = ["ZV", "EI"]\n')
    out = tmp_path / "out"
    killed = threading.Event()
    parts_at_kill = []

    def kill_one_worker_mid_sweep():
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and not list(out.glob("part-*.parquet")):
            time.sleep(0.01)
        workers[0].send_signal(signal.SIGKILL)
        parts_at_kill.append(len(list(out.glob("part-*.parquet"))))
        killed.set()

    try:
        from distributed import Client

        with Client(address, timeout=30) as client:
            client.wait_for_workers(2, timeout=60)
        watcher = threading.Thread(target=kill_one_worker_mid_sweep, daemon=True)
        watcher.start()
        assert sweep.sweep(grid, out, scheduler=address, batch=1, progress=False) == 8
        watcher.join(timeout=130)
        # The worker died mid-sweep: with one of eight cases done, at most a few more.
        assert killed.is_set() and workers[0].poll() is not None
        assert parts_at_kill[0] < 8
        ids = [r["case_id"] for r in sweep.read_dataset(out) if r["axis"] == "x"]
        _, _, cases = sweep.read_definition(grid)
        assert sorted(ids) == sorted(c["case_id"] for c in cases)  # each case exactly once
    finally:
        for p in [*workers, scheduler]:
            p.kill()
            p.wait(timeout=30)


def test_band_width_interpolates_the_crossings():
    # Linear between samples: 10 % at 0.9 and 1.1, 0 at 1.0 cross 5 % at 0.95 and 1.05.
    assert sweep.band_width([(0.9, 10.0), (1.0, 0.0), (1.1, 10.0)]) == pytest.approx(0.1)
    # Two lobes (EI-like): both counted; nothing below the level, nothing counted.
    assert sweep.band_width([(0.8, 9.0), (0.9, 1.0), (1.0, 9.0), (1.1, 1.0), (1.2, 9.0)]) == pytest.approx(0.2)
    assert sweep.band_width([(0.9, 6.0), (1.1, 7.0)]) == 0.0


def test_the_report_maps_the_grid_and_measures_i5_like_the_linear_theory(tmp_path):
    # The ideal drive: the residual ratio is V(omega / omega_n) within 3 % (README), so the
    # measured I_5% of ZV from three rope lengths around 2.5 m is the linear 0.0637 to
    # within the interpolation between samples.
    grid = definition(
        tmp_path,
        'name = "report"\n[axes]\nl = [2.3, 2.5, 2.7]\nm = [3500.0, 7000.0]\nshaper = ["none", "ZV"]\ndrive = ["kinematic"]\n',
    )
    out = tmp_path / "out"
    sweep.sweep(grid, out, workers=2, batch=2, progress=False)
    written = sweep.report(out, sweep.read_dataset(out))
    assert {p.name for p in written} == {"map_kinematic.png", "sensitivity_measured.png", "summary.csv"}
    assert all(p.stat().st_size > 1000 for p in written if p.suffix == ".png")
    import csv

    (zv,) = list(csv.DictReader(open(out / "summary.csv")))
    assert zv["design"] == "ZV" and int(zv["cases"]) == 6
    assert float(zv["linear_I5"]) == pytest.approx(0.0637, abs=5e-4)
    assert abs(float(zv["measured_I5"]) - float(zv["linear_I5"])) < 5e-3


def test_the_native_runner_gives_the_fmpy_masters_rows(tmp_path):
    """sweep-runner (Rust, the fmi crate) and the fmpy master: the same rows, bit for bit,
    also the FMU's message of a refused case and of a rope beyond l_max."""
    grid = definition(tmp_path, 'name = "runners"\n[axes]\nl = [1.9, 2.5, 30.0]\nshaper = ["none", "EI"]\ndrive = ["PD", "kinematic"]\nm = [7000.0, -5.0]\n')
    native, fmpy = tmp_path / "native", tmp_path / "fmpy"
    sweep.sweep(grid, native, workers=2, batch=6, progress=False, runner="native")
    sweep.sweep(grid, fmpy, workers=2, batch=6, progress=False, runner="fmpy")
    a, b = rows_by_case(native), rows_by_case(fmpy)
    assert len(a) == 2 * 24 and a.keys() == b.keys()
    for key in a:
        for column, value in a[key].items():
            other = b[key][column]
            same = (value == other) or (isinstance(value, float) and np.isnan(value) and np.isnan(other))
            assert same, (key, column, value, other)
    assert sum(1 for r in a.values() if r["error"]) == 2 * 16  # m = -5 (12) and l = 30 (4 more)


def test_a_worker_keeps_its_native_runner_and_restarts_it_when_it_died(tmp_path):
    """One native runner process per worker thread answers batch after batch; one that
    died (killed between two tasks) is started again and the batch gives the same rows;
    one that dies on a case is a SweepError that names the case; and two threads of one
    worker each have their own (answers never cross)."""
    _, stop_time, todo = sweep.read_definition(definition(tmp_path))
    shipped = sweep.shipment("native")
    first = sweep.run_batch(todo[:2], shipped, stop_time)
    folder = sweep.fmu_folder(shipped)
    key = (folder, threading.get_ident())
    runner = sweep._RUNNERS[key]
    assert sweep.run_batch(todo[:2], shipped, stop_time) == first
    assert sweep._RUNNERS[key] is runner  # the same process
    runner.kill()
    runner.wait()
    assert sweep.run_batch(todo[:2], shipped, stop_time) == first
    assert sweep._RUNNERS[key] is not runner
    # Two threads at once, each its own batch, each its own runner.
    answers = {}

    def batch(i):
        answers[i] = sweep.run_batch(todo[i::2], shipped, stop_time)

    threads = [threading.Thread(target=batch, args=(i,)) for i in (0, 1)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [r["case_id"] for r in answers[0]] == [c["case_id"] for c in todo[0::2] for _ in "xy"]
    assert [r["case_id"] for r in answers[1]] == [c["case_id"] for c in todo[1::2] for _ in "xy"]
    # A runner that dies on a case, without an answer (here a stand-in that reads the
    # case and exits with status 3), stops the batch.
    sweep._stop_runner(sweep._RUNNERS[key])
    dying = subprocess.Popen(
        [sys.executable, "-c", "import sys; sys.stdin.readline(); sys.exit(3)"],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, bufsize=1,
    )  # fmt: skip
    dying.log = (tmp_path / "log").open("w+b")
    sweep._RUNNERS[key] = dying
    with pytest.raises(sweep.SweepError, match=f"native runner exited \\(3\\) on case {todo[0]['case_id']}"):
        sweep.run_batch(todo[:1], shipped, stop_time)
    assert key not in sweep._RUNNERS


def test_an_unknown_runner_is_refused(tmp_path):
    with pytest.raises(sweep.SweepError, match="unknown runner 'c'"):
        sweep.sweep(definition(tmp_path), tmp_path / "out", runner="c")


def test_the_hoist_axis_drives_the_rope_in_both_runners(tmp_path):
    """The hoist axis: MotionProfile's hoist drives the crane's l_dot. Both runners give the
    same rows bit for bit, a hoist that would pull the rope past l_min = 0.5 m is a row with
    the crane's message, and a hoist changes the residual of a fixed shaper designed for
    the starting rope (the rope leaves the design frequency during the move)."""
    grid = definition(tmp_path, 'name = "hoist"\n[axes]\nl = [1.0, 2.5]\nshaper = ["ZVD"]\nhoist = [0.0, -0.6]\n')
    native, fmpy = tmp_path / "native", tmp_path / "fmpy"
    sweep.sweep(grid, native, workers=2, batch=4, progress=False, runner="native")
    sweep.sweep(grid, fmpy, workers=2, batch=4, progress=False, runner="fmpy")
    a, b = rows_by_case(native), rows_by_case(fmpy)
    assert a.keys() == b.keys() and len(a) == 8
    for key in a:
        for column, value in a[key].items():
            other = b[key][column]
            same = (value == other) or (isinstance(value, float) and np.isnan(value) and np.isnan(other))
            assert same, (key, column, value, other)
    rows = list(a.values())
    (failed,) = {r["error"] for r in rows if r["error"]}
    assert "OverheadCrane.fmu stopped" in failed and "l_min" in failed
    assert all(r["l"] == 1.0 and r["hoist"] == -0.6 for r in rows if r["error"])
    still = {r["axis"]: r["residual_deg"] for r in rows if r["l"] == 2.5 and r["hoist"] == 0.0}
    hoisted = {r["axis"]: r["residual_deg"] for r in rows if r["l"] == 2.5 and r["hoist"] == -0.6}
    for axis in ("x", "y"):
        assert abs(hoisted[axis] - still[axis]) > 0.1 * still[axis], axis
