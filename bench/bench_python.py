#!/usr/bin/env python3
"""Throughput of the Python package's vectorised tptdg.barrier, one thread against two, on the
workload of bench_solver's barrier_quartic (the paper's quartic, pursuer (1, -0.5), evaders
uniform in [2, 4] x [0, 2], gamma 0.7), for comparison with that benchmark's B per core.

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [STATES]
"""
import sys
import time

import numpy as np

import tptdg


def best_seconds(f, repeats=5):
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
    target = tptdg.Target("x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4")
    evaders = np.random.default_rng(1).uniform((2.0, 0.0), (4.0, 2.0), (n, 2))
    pursuer = np.array([1.0, -0.5])
    seconds = {}
    for threads in (1, 2):
        wall, cpu = best_seconds(lambda: tptdg.barrier(target, pursuer, evaders, 1.0, 0.7, threads=threads))
        seconds[threads] = wall
        print(f"barrier, {n} states, threads={threads}: wall {wall * 1e3:.1f} ms ({wall / n * 1e9:.0f} ns/state, "
              f"{n / wall / 1e6:.2f} M states/s), CPU {cpu / n * 1e9:.0f} ns/state")
    print(f"wall-clock speed-up of two threads over one: {seconds[1] / seconds[2]:.2f}")


if __name__ == "__main__":
    main()
