"""Several Python threads solving at once: the results equal the serial ones bit for bit,
and the long calls release the GIL (other Python threads run meanwhile)."""

import os
import signal
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import gaitcycle as gc
from conftest import without_timing

SLOPES = [0.006, 0.007, 0.008, 0.009, 0.010, 0.011, 0.012, 0.013]


def solve(problem, gamma, solver):
    g = gc.find(problem.with_params(gamma=gamma), solver=solver)
    assert g.converged, g
    return g


def same(a, b):
    assert without_timing(a.to_dict()) == without_timing(b.to_dict())
    assert np.array_equal(a.fixed_point, b.fixed_point)
    assert np.array_equal(a.multipliers, b.multipliers)
    assert np.array_equal(a.dP_dx, b.dP_dx)


def test_threads_solving_at_once_equal_serial(simplest):
    problem = gc.load_problem(simplest)
    jobs = [(gamma, solver) for gamma in SLOPES for solver in ("newton", "ipopt")]
    serial = [solve(problem, gamma, solver) for gamma, solver in jobs]
    with ThreadPoolExecutor(max_workers=4) as pool:
        parallel = list(pool.map(lambda job: solve(problem, *job), jobs))
    for a, b in zip(serial, parallel):
        same(a, b)


def test_threads_mixing_every_solver_equal_serial(simplest):
    problem = gc.load_problem(simplest)
    calls = [
        lambda: gc.find_all(problem),
        lambda: gc.continue_(problem, "gamma", 0.009, 0.012),
        lambda: gc.simulate(problem, steps=5),
        lambda: gc.find(problem, warm_start="ivp"),
    ]
    serial = [call() for call in calls]
    with ThreadPoolExecutor(max_workers=len(calls)) as pool:
        parallel = list(pool.map(lambda call: call(), calls))
    for a, b in zip(serial, parallel):
        assert without_timing(a.to_dict()) == without_timing(b.to_dict())
    assert np.array_equal(serial[2].states, parallel[2].states)


def test_long_calls_release_the_gil(simplest):
    """A ticking Python thread keeps ticking while a long call runs: with the GIL held for
    the whole call it could not tick in between."""
    problem = gc.load_problem(simplest)
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    thread = threading.Thread(target=ticker)
    thread.start()
    try:
        for call in (lambda: gc.find_all(problem),
                     lambda: gc.basin(problem, [("theta_st", 0.15, 0.25, 80),
                                                ("theta_st_dot", -0.3, -0.1, 80)], threads=1),
                     lambda: gc.continue_(problem, "gamma", 0.009, 0.016, max_step=5e-4)):
            time.sleep(0.01)
            begin = time.perf_counter()
            call()
            end = time.perf_counter()
            inside = [t for t in ticks if begin < t < end]
            # The ticker ran during the call: at least 3 ticks, and one in every tenth of a
            # second of it (it ticks every millisecond when it gets the GIL).
            assert end - begin > 0.05, end - begin
            assert len(inside) >= max(3, int((end - begin) / 0.1)), (end - begin, len(inside))
    finally:
        stop.set()
        thread.join()


def test_basin_is_the_same_on_one_and_two_threads(simplest):
    grid = [("theta_st", 0.17, 0.23, 15), ("theta_st_dot", -0.23, -0.17, 12)]
    one = gc.basin(simplest, grid, threads=1)
    two = gc.basin(simplest, grid, threads=2)
    assert np.array_equal(one.outcome, two.outcome)
    assert np.array_equal(one.steps, two.steps)
    assert np.array_equal(one.distance, two.distance, equal_nan=True)


def interrupted_after_a_second(simplest, prepare, call):
    """Runs `call` in a fresh Python after `prepare`, sends SIGINT a second into it; returns
    what the script printed: "interrupted SECONDS" if KeyboardInterrupt ended the call."""
    script = f"""
import time, gaitcycle as gc
p = gc.load_problem({simplest!r})
{prepare}
print("start", flush=True)
begin = time.perf_counter()
try:
    {call}
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted %.3f" % (time.perf_counter() - begin), flush=True)
"""
    process = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True,
                               env=os.environ.copy())
    assert process.stdout.readline().strip() == "start"
    time.sleep(1.0)
    process.send_signal(signal.SIGINT)
    out, _ = process.communicate(timeout=60)
    assert process.returncode == 0
    return out


def test_ctrl_c_stops_a_basin(simplest):
    """SIGINT during a basin stops its workers and raises KeyboardInterrupt at once."""
    # The gait first, so that the grid is what is running when the signal comes.
    out = interrupted_after_a_second(
        simplest, "gc.find(p)",
        'gc.basin(p, [("theta_st", 0.15, 0.25, 2000), ("theta_st_dot", -0.3, -0.1, 2000)])')
    word, seconds = out.split()
    # A 2000 x 2000 grid takes minutes; stopped within a second or two of the signal.
    assert word == "interrupted" and float(seconds) < 10, out


@pytest.mark.parametrize("call", [
    # 10000 starts take minutes; the search stops between starts.
    'gc.find_all(p, search={"starts": 10000})',
    # 1e5 points of 1e-7 each take minutes; the branch stops between points.
    'gc.continue_(p.with_options(continuation={"param": "gamma", "from": 0.009, "to": 0.019, '
    '"step": 1e-7, "min_step": 1e-8, "max_step": 1e-7, "max_points": 100000}))',
])
def test_ctrl_c_stops_a_search_and_a_continuation(simplest, call):
    """SIGINT during find_all or continue_ ends the library's run early: KeyboardInterrupt."""
    out = interrupted_after_a_second(simplest, "", call)
    word, seconds = out.split()
    assert word == "interrupted" and float(seconds) < 10, out
