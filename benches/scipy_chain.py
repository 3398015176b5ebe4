"""The 100-ball chain of the paper's Sec. III with SciPy's DOP853, for comparison with
`cargo bench --bench simulate`. Not part of the test suite (needs numpy and scipy).

    pip install numpy scipy && python3 benches/scipy_chain.py

Vectorised right-hand side, rtol = atol = tolerance, integrated to t = 130 (past the time
`solitary simulate` needs for every contact to open). Prints median wall time over repeats
and the relative energy error at the end.
"""
import statistics
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

N, n = 100, 1.5


def rhs(t, y):
    u, v = y[:N], y[N:]
    x = np.maximum(u[:-1] - u[1:], 0.0) ** n  # contact forces
    a = np.zeros(N)
    a[:-1] -= x
    a[1:] += x
    return np.concatenate([v, a])


def energy(y):
    u, v = y[:N], y[N:]
    x = np.maximum(u[:-1] - u[1:], 0.0)
    return 0.5 * np.dot(v, v) + np.sum(x ** (n + 1)) / (n + 1)


def run(tol):
    y0 = np.zeros(2 * N)
    y0[N] = 1.0
    start = time.perf_counter()
    sol = solve_ivp(rhs, (0.0, 130.0), y0, method="DOP853", rtol=tol, atol=tol)
    elapsed = time.perf_counter() - start
    return elapsed, (energy(sol.y[:, -1]) - 0.5) / 0.5, sol.nfev, sol.y[N:, -1]


for tol in [float(a) for a in sys.argv[1:]] or [1e-10, 1e-11, 1e-12, 1e-13]:
    runs = [run(tol) for _ in range(5)]
    times = [r[0] for r in runs]
    _, err, nfev, v = runs[0]
    print(f"tol {tol:.0e}: median {statistics.median(times)*1e3:.1f} ms, min {min(times)*1e3:.1f} ms, "
          f"{nfev} rhs evaluations, energy error {err:.2e}, v1 = {v[0]:.6f}, v100 = {v[-1]:.6f}")
