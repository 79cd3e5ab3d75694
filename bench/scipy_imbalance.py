#!/usr/bin/python3
"""SciPy baseline for bench_sim section 5: the imbalanced-wheel model of src/sim/imbalanced.c
(hull + n wheels with static and dynamic imbalance, translation eliminated through the system
CM; state q (4), omega (3), wheel rates (n), wheel angles (n)), the same equations written in
NumPy, integrated by scipy.integrate.solve_ivp(method="DOP853") at the given tolerances. The
craft is bench_sim's: the paper's Table 1 cubesat (tests/sim_fixture.h nt_fixture_cubesat) with
three wheels 0.03 m out on their axes at 5000 rpm, each with static 6.7e-7 kg m and dynamic
1.8e-9 kg m^2 imbalance, no control, no orbit.
Prints one line: "scipy_imbalance <median wall s> <steps> <nfev> <rel |dh|> <rel dT>".
Usage: scipy_imbalance.py [T=1] [rtol=1e-10] [atol=1e-12] [repeats=3]"""
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

T = float(sys.argv[1]) if len(sys.argv) > 1 else 1.0
RTOL = float(sys.argv[2]) if len(sys.argv) > 2 else 1e-10
ATOL = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-12
REPEATS = int(sys.argv[4]) if len(sys.argv) > 4 else 3

RPM = 2.0 * np.pi / 60.0
J_HULL = np.diag([0.027, 0.03, 0.01])
M_HULL = 3.2
N = 3
E = [np.eye(3)[k] for k in range(N)]
RHO = [0.03 * E[k] for k in range(N)]
MW = np.full(N, 0.119)
IA = np.full(N, 1.67e-4)
IT = np.full(N, 1.0e-4)
SIG = np.full(N, 6.7e-7 / 0.119)
D = np.full(N, 1.8e-9)
M = M_HULL + MW.sum()
W0 = np.array([0.01, -0.02, 0.03])
OM0 = np.full(N, 5000.0 * RPM)


def frame(e):
    """nt_wheel_frame: a = the body axis least aligned with e (the first of equals), normal to e."""
    j = int(np.argmin(np.abs(e)))
    ref = np.eye(3)[j]
    a = ref - ref.dot(e) * e
    a /= np.linalg.norm(a)
    return a, np.cross(e, a)


A_AX, B_AX = zip(*[frame(e) for e in E])


def S(x):
    return x.dot(x) * np.eye(3) - np.outer(x, x)


J_O = J_HULL.copy()
for k in range(N):
    ik = IT[k] * np.eye(3) + (IA[k] - IT[k]) * np.outer(E[k], E[k])
    J_O += ik + MW[k] * S(RHO[k])
C0 = sum(MW[k] * RHO[k] for k in range(N)) / M


def configure(th):
    u = [np.cos(th[k]) * A_AX[k] + np.sin(th[k]) * B_AX[k] for k in range(N)]
    w = [np.cos(th[k]) * B_AX[k] - np.sin(th[k]) * A_AX[k] for k in range(N)]
    s = [SIG[k] * u[k] for k in range(N)]
    g = [SIG[k] * w[k] for k in range(N)]
    c = C0 + sum(MW[k] / M * s[k] for k in range(N))
    J = J_O.copy()
    for k in range(N):
        J += D[k] * (np.outer(u[k], E[k]) + np.outer(E[k], u[k])) + MW[k] * (S(RHO[k] + s[k]) - S(RHO[k]))
    J -= M * S(c)
    x = [RHO[k] + s[k] - c for k in range(N)]
    b = [IA[k] * E[k] + D[k] * u[k] + MW[k] * np.cross(x[k], g[k]) for k in range(N)]
    A = np.zeros((3 + N, 3 + N))
    A[:3, :3] = J
    for k in range(N):
        A[:3, 3 + k] = A[3 + k, :3] = b[k]
        for j in range(N):
            if j == k:
                s2 = SIG[k] ** 2
                A[3 + k, 3 + k] = IA[k] + MW[k] * s2 - MW[k] ** 2 * s2 / M
            else:
                A[3 + k, 3 + j] = -MW[k] * MW[j] / M * g[k].dot(g[j])
    return u, w, s, g, x, b, J, A


def rhs(t, y):
    q, om, Om, th = y[:4], y[4:7], y[7:7 + N], y[7 + N:7 + 2 * N]
    qw, qx, qy, qz = q
    wx, wy, wz = om
    dq = 0.5 * np.array([-qx * wx - qy * wy - qz * wz, qw * wx + qy * wz - qz * wy,
                         qw * wy - qx * wz + qz * wx, qw * wz + qx * wy - qy * wx])
    u, w, s, g, x, b, J, A = configure(th)
    h = J @ om + sum(b[k] * Om[k] for k in range(N))
    f = np.zeros(3 + N)
    tau = -np.cross(om, h)
    ww = om.dot(om)
    for k in range(N):
        e = E[k]
        ew, wwk = e.dot(om), w[k].dot(om)
        xg, xw, gw = x[k].dot(g[k]), x[k].dot(om), g[k].dot(om)
        djw = D[k] * (w[k] * ew + e * wwk) + MW[k] * (2 * xg * om - g[k] * xw - x[k] * gw)
        tau -= Om[k] * djw
        beta = Om[k] * (D[k] * w[k] - MW[k] * np.cross(x[k], s[k]))
        fk = D[k] * wwk * ew + MW[k] * (xg * ww - gw * xw)
        for j in range(N):
            if j == k:
                continue
            mkj = MW[k] * MW[j] / M
            gkj = np.cross(g[k], g[j])
            beta += mkj * Om[j] * gkj
            fk -= mkj * (2 * Om[j] * om.dot(gkj) + Om[j] ** 2 * g[k].dot(s[j]))
        tau -= Om[k] * beta
        f[3 + k] = fk
    f[:3] = tau
    nu = np.linalg.solve(A, f)
    return np.concatenate((dq, nu[:3], nu[3:], Om))


def invariants(y):
    q, om, Om, th = y[:4], y[4:7], y[7:7 + N], y[7 + N:7 + 2 * N]
    *_, J, A = configure(th)
    nu = np.concatenate((om, Om))
    p = A @ nu
    qw, qv = q[0], q[1:]
    hb = p[:3]
    h = hb + 2 * qw * np.cross(qv, hb) + 2 * np.cross(qv, np.cross(qv, hb))
    return h / np.linalg.norm(q) ** 2, 0.5 * nu.dot(p)


def main():
    y0 = np.concatenate(([1.0, 0, 0, 0], W0, OM0, [0.0, 2.0 * np.pi / 3, 4.0 * np.pi / 3]))
    times = []
    sol = None
    for _ in range(REPEATS):
        start = time.perf_counter()
        sol = solve_ivp(rhs, (0.0, T), y0, method="DOP853", rtol=RTOL, atol=ATOL)
        times.append(time.perf_counter() - start)
    times.sort()
    h0, t0 = invariants(y0)
    h1, t1 = invariants(sol.y[:, -1])
    print("scipy_imbalance %.6f %d %d %.3g %.3g" % (times[len(times) // 2], len(sol.t) - 1, sol.nfev,
                                                  np.linalg.norm(h1 - h0) / np.linalg.norm(h0), abs(t1 - t0) / t0))


if __name__ == "__main__":
    main()
