#!/usr/bin/env python3
"""Throughput of the Python package's vectorised tptdg.barrier, one thread against two, on the
workload of bench_solver's barrier_quartic (the paper's quartic, pursuer (1, -0.5), evaders
uniform in [2, 4] x [0, 2], gamma 0.7), for comparison with that benchmark's B per core; and the
4-D winner grid of bench_grid's winner_grid_49_4_circle (tptdg.grid, the code of `tptdg-figure
grid`) on one thread against two.

One thread and two alternate, ROUNDS times, in one process, so both see the same load; each
round prints the load average (os.getloadavg) and the ratio of that round, wall clock.

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [STATES] [ROUNDS]
"""
import os
import pathlib
import statistics
import sys
import time

import numpy as np

import tptdg

CIRCLE = pathlib.Path(__file__).resolve().parent.parent / "examples" / "circle.yaml"


def best_seconds(f, repeats=3):
    """The best wall-clock and process CPU times of `repeats` calls (the CPU time is comparable
    with Google Benchmark's CPU column on a loaded machine)."""
    wall = cpu = float("inf")
    for _ in range(repeats):
        start, start_cpu = time.perf_counter(), time.process_time()
        f()
        wall = min(wall, time.perf_counter() - start)
        cpu = min(cpu, time.process_time() - start_cpu)
    return wall, cpu


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 200_000
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    target = tptdg.Target("x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4")
    evaders = np.random.default_rng(1).uniform((2.0, 0.0), (4.0, 2.0), (n, 2))
    pursuer = np.array([1.0, -0.5])
    circle = tptdg.load_scenario(CIRCLE)
    work = {
        "barrier": (n, lambda threads: tptdg.barrier(target, pursuer, evaders, 1.0, 0.7, threads=threads)),
        "grid 49^4": (49**4, lambda threads: tptdg.grid(circle, over="state", box=(-3, -3, 3, 3), shape=(49,) * 4,
                                                      quantity="winner", threads=threads)),
    }
    ratios = {name: [] for name in work}
    for r in range(rounds):
        for name, (states, f) in work.items():
            seconds = {}
            for threads in (1, 2):
                wall, cpu = best_seconds(lambda: f(threads))
                seconds[threads] = wall
                print(f"round {r + 1}, {name}, {states} states, threads={threads}: wall {wall * 1e3:.1f} ms "
                      f"({wall / states * 1e9:.0f} ns/state), CPU {cpu / states * 1e9:.0f} ns/state")
            ratios[name].append(seconds[1] / seconds[2])
            print(f"round {r + 1}, {name}: two threads over one (wall) {ratios[name][-1]:.2f}, "
                  f"load average {os.getloadavg()[0]:.1f}")
    for name, rs in ratios.items():
        print(f"{name}: two threads over one, median of {rounds}: {statistics.median(rs):.2f} "
              f"(rounds: {', '.join(f'{x:.2f}' for x in rs)})")


if __name__ == "__main__":
    main()
