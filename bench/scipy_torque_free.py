#!/usr/bin/python3
"""SciPy baseline for bench_sim: the torque-free rigid body of bench_sim.c (full inertia
tensor, state q (4) + omega (3), q' = 1/2 q (x) (0, omega), I omega' = -omega x I omega),
integrated by scipy.integrate.solve_ivp(method="DOP853") at the same tolerances over the same
time. Prints one line: "scipy_dop853 <median wall s> <steps> <nfev> <rel energy error>
<median CPU s>" (the CPU time of the integration alone, time.process_time).
Usage: scipy_torque_free.py [T=100] [rtol=1e-10] [atol=1e-12] [repeats=5]"""
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

T = float(sys.argv[1]) if len(sys.argv) > 1 else 100.0
RTOL = float(sys.argv[2]) if len(sys.argv) > 2 else 1e-10
ATOL = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-12
REPEATS = int(sys.argv[4]) if len(sys.argv) > 4 else 5

J = np.array([[2.0, -0.1, -0.2], [-0.1, 3.0, 0.15], [-0.2, 0.15, 4.0]])
J_INV = np.linalg.inv(J)
Q0 = np.array([0.9, 0.1, -0.3, 0.2])
Q0 /= np.linalg.norm(Q0)
W0 = np.array([0.3, 1.0, 0.5])


def rhs(t, y):
    qw, qx, qy, qz, wx, wy, wz = y
    w = y[4:7]
    dq = 0.5 * np.array([-qx * wx - qy * wy - qz * wz,
                         qw * wx + qy * wz - qz * wy,
                         qw * wy - qx * wz + qz * wx,
                         qw * wz + qx * wy - qy * wx])
    dw = J_INV @ (-np.cross(w, J @ w))
    return np.concatenate((dq, dw))


def energy(y):
    w = y[4:7]
    return 0.5 * w @ J @ w


def main():
    y0 = np.concatenate((Q0, W0))
    times, cpus = [], []
    sol = None
    for _ in range(REPEATS):
        start, cpu = time.perf_counter(), time.process_time()
        sol = solve_ivp(rhs, (0.0, T), y0, method="DOP853", rtol=RTOL, atol=ATOL)
        times.append(time.perf_counter() - start)
        cpus.append(time.process_time() - cpu)
    times.sort()
    cpus.sort()
    e0 = energy(y0)
    err = abs(energy(sol.y[:, -1]) - e0) / e0
    print("scipy_dop853 %.6f %d %d %.3g %.6f" % (times[len(times) // 2], len(sol.t) - 1, sol.nfev, err,
                                               cpus[len(cpus) // 2]))


if __name__ == "__main__":
    main()
