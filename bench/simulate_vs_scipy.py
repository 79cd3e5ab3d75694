#!/usr/bin/python3
"""The whole `nutate simulate` process against SciPy's solve_ivp alone, on the torque-free body
of bench/torque_free.ini (= bench/scipy_torque_free.py's model): 2 000 s at rtol 1e-10, atol
1e-12, nutate writing one CSV row a second (2 001 rows) and SciPy only integrating (no output,
no process start counted). Runs alternate, REPEATS of each; prints the medians, CPU time beside
wall time (nutate: user+sys of its process; SciPy: process_time of the integration), the
ratios, the CPU and the load average.
Usage: simulate_vs_scipy.py [NUTATE=build/nutate] [REPEATS=5]"""
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
NUTATE = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "build", "nutate")
REPEATS = int(sys.argv[2]) if len(sys.argv) > 2 else 5


def cpu_name():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown CPU"


def run_nutate(out):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run([NUTATE, "simulate", os.path.join(HERE, "torque_free.ini"), "--rate", "1",
                    "--quiet", "-o", out], check=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def run_scipy():
    line = subprocess.run(["/usr/bin/python3", os.path.join(HERE, "scipy_torque_free.py"), "2000",
                           "1e-10", "1e-12", "1"], check=True, capture_output=True, text=True).stdout
    fields = line.split()
    return float(fields[1]), int(fields[2]), float(fields[5])


def main():
    walls, cpus, scipy, scipy_cpu = [], [], [], []
    steps = 0
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "x.csv")
        for _ in range(REPEATS):
            w, c = run_nutate(out)
            walls.append(w)
            cpus.append(c)
            s, steps, sc = run_scipy()
            scipy.append(s)
            scipy_cpu.append(sc)
        rows = sum(1 for _ in open(out)) - 1
    nw, nc = statistics.median(walls), statistics.median(cpus)
    sw, sc = statistics.median(scipy), statistics.median(scipy_cpu)
    print("simulate vs SciPy DOP853, torque-free body, 2000 s at rtol 1e-10, atol 1e-12 (%s)" % cpu_name())
    print("  load average %s" % " ".join("%.2f" % x for x in os.getloadavg()))
    print("  nutate simulate, whole process, %d CSV rows: %.4f s wall, %.4f s CPU (median of %d)"
          % (rows, nw, nc, REPEATS))
    print("  scipy solve_ivp(DOP853) alone, %d steps:      %.4f s wall, %.4f s CPU (median of %d)"
          % (steps, sw, sc, REPEATS))
    print("  ratio: nutate %.0fx faster in wall time, %.0fx in CPU time" % (sw / nw, sc / nc))


if __name__ == "__main__":
    main()
