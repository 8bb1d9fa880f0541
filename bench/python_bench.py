#!/usr/bin/env python3
"""The Python package's costs beside the library's benchmarks (bench_f,
bench_trim, bench_lin): ac.f over 1e6 states (time per evaluation), one
point's call (its overhead over one evaluation in C), trim_level of 31
points, linearise of one point.  Best of several runs.
Usage: PYTHONPATH=BUILD/python python_bench.py"""
import time

import numpy as np

import jetpack


def best(fn, reps):
    b = float("inf")
    for _ in range(reps):
        t = time.perf_counter()
        fn()
        b = min(b, time.perf_counter() - t)
    return b


ac = jetpack.load()
rng = np.random.default_rng(1)
n = 1_000_000
x0, u0 = ac.hover_point()
x = np.tile(x0, (n, 1))
x[:, 0] = rng.uniform(-30, 30, n)
x[:, 2] = rng.uniform(-10, 10, n)
x[:, 7] = rng.uniform(-0.5, 0.5, n)
u = np.tile(u0, (n, 1))
u[:, 1] = rng.uniform(-0.3, 0.3, n)
tf = best(lambda: ac.f(x, u), 5) / n
print("python ac.f over 1e6 states: %.1f ns per evaluation" % (tf * 1e9))
k = 20000
tc = best(lambda: [ac.f(x0, u0) for _ in range(k)], 5) / k
print("python ac.f of one point: %.2f us per call (%.2f us over the evaluation)"
      % (tc * 1e6, (tc - tf) * 1e6))
pd = np.arange(31.0)
tt = best(lambda: ac.trim_level(pd), 30)
print("python trim_level of 31 points: %.2f us per point (%.1f us the curve)"
      % (tt / 31 * 1e6, tt * 1e6))
tl = best(lambda: ac.linearise(10.0, track_step=0.0), 30)
print("python linearise of one point (trim, linearisation, modes, derivatives): %.1f us" % (tl * 1e6))
