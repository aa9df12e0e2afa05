"""batch_fitness of the radial study on 2 threads against 1 (issue 22's target: at least
1.8x), as a ratio measured in one run; never a test's assertion. Run from the repository
root after building: PYTHONPATH=build/python /usr/bin/python3 bench/python_batch.py"""
import time

import numpy as np

import truckopt

STUDY = "results/radial-truck/study.yaml"
designs = np.random.default_rng(1).random((64, 4))
times = {}
for threads in (1, 2):
    problem = truckopt.Problem(STUDY, threads=threads)
    problem.batch_fitness(designs[:4])  # warm: tables and caches built
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        problem.batch_fitness(designs)
        best = min(best, time.perf_counter() - start)
    times[threads] = best
    print(f"{threads} thread(s): {len(designs)} designs in {best:.3f} s ({len(designs) / best:.1f} designs/s)")
print(f"2 threads against 1: {times[1] / times[2]:.2f}x")
