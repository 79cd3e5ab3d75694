#!/usr/bin/env python3
"""nutate's renders and stills against VTK's and Matplotlib's of the same content: the medians of
RUNS interleaved runs (each round runs every program once, so all see the same load), wall and CPU
time (user + system of the process and its children) and the ratios, with the load average and
the CPU named. About 90 s a round on the quiet 2-core AMD EPYC machine (3 rounds: ~4.5 minutes).

    python3 bench/render_vs_peers.py [NUTATE] [RUNS] [FRAMES]     (defaults: build/nutate 3 180)

Content: `nutate render retrograde` (one pane) against bench/vtk_precession.py and
bench/matplotlib_precession.py --single; the default two-pane `nutate render` against
bench/matplotlib_precession.py; `nutate still retrograde -t 1` against both peers' --still 1, and
the two-pane `nutate still -t 1` against Matplotlib's. All at 1280x720, 30 fps, H.264 (libx264
veryfast crf 18 for the peers too). VTK runs under one Xvfb started before the rounds (not
counted); without Xvfb or python3-vtk9 it is left out. docs/benchmarks.md has the figures."""
import os
import resource
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
NUTATE = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "build", "nutate"))
RUNS = int(sys.argv[2]) if len(sys.argv) > 2 else 3
FRAMES = int(sys.argv[3]) if len(sys.argv) > 3 else 180
PY = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else "python3"  # Debian's: python3-vtk9, matplotlib
VTK = os.path.join(HERE, "vtk_precession.py")
MPL = os.path.join(HERE, "matplotlib_precession.py")


def run(argv, env=None):
    """Wall and CPU seconds of one process (and its children, e.g. the peers' ffmpeg)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    p = subprocess.run(argv, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        sys.exit(f"render_vs_peers: {' '.join(argv)}: exit {p.returncode}: {p.stderr[-2000:]}")
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def start_xvfb():
    if not shutil.which("Xvfb"):
        return None, None
    for n in range(90 + os.getpid() % 100, 400, 7):
        if os.path.exists(f"/tmp/.X11-unix/X{n}"):
            continue
        p = subprocess.Popen(["Xvfb", f":{n}", "-screen", "0", "1280x720x24", "-nolisten", "tcp"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(100):
            if os.path.exists(f"/tmp/.X11-unix/X{n}"):
                return p, f":{n}"
            time.sleep(0.1)
        p.terminate()
        p.wait()
    return None, None


def load():
    return " ".join(open("/proc/loadavg").read().split()[:3])


def main():
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    device = subprocess.run([NUTATE, "info", "--gl"], capture_output=True, text=True).stdout
    device = " / ".join(l.split(None, 1)[1].strip() for l in device.splitlines()
                        if l.split(None, 1)[:1] in (["renderer"], ["device"]))
    print(f"nutate {NUTATE}: {device}")
    print(f"CPU: {cpu}, {os.cpu_count()} processors; {RUNS} interleaved rounds, {FRAMES} frames 1280x720 30 fps")
    tmp = tempfile.mkdtemp(prefix="nutate-peers-")
    o = lambda name: os.path.join(tmp, name)
    dur = f"{FRAMES / 30:.6f}"
    xvfb, display = start_xvfb()
    venv = dict(os.environ, DISPLAY=display) if display else None
    have_vtk = bool(display) and subprocess.run([PY, "-c", "import vtk"], capture_output=True).returncode == 0
    jobs = [  # (key, argv, env)
        ("nutate 1 pane", [NUTATE, "render", "retrograde", "--duration", dur, "--quiet", "-o", o("n1.mp4")], None),
        ("VTK 1 pane", [PY, VTK, "--frames", str(FRAMES), "-o", o("v1.mp4")], venv),
        ("Matplotlib 1 pane", [PY, MPL, "--single", "--frames", str(FRAMES), "-o", o("m1.mp4")], None),
        ("nutate 2 panes", [NUTATE, "render", "--duration", dur, "--quiet", "-o", o("n2.mp4")], None),
        ("Matplotlib 2 panes", [PY, MPL, "--frames", str(FRAMES), "-o", o("m2.mp4")], None),
        ("nutate still 1 pane", [NUTATE, "still", "retrograde", "-t", "1", "--quiet", "-o", o("n1.png")], None),
        ("VTK still 1 pane", [PY, VTK, "--still", "1", "-o", o("v1.png")], venv),
        ("Matplotlib still 1 pane", [PY, MPL, "--single", "--still", "1", "-o", o("m1.png")], None),
        ("nutate still 2 panes", [NUTATE, "still", "-t", "1", "--quiet", "-o", o("n2.png")], None),
        ("Matplotlib still 2 panes", [PY, MPL, "--still", "1", "-o", o("m2.png")], None),
    ]
    if not have_vtk:
        print("VTK left out (no Xvfb or no python3-vtk9)")
        jobs = [j for j in jobs if not j[0].startswith("VTK")]
    times = {k: [] for k, _, _ in jobs}
    loads = [load()]
    try:
        for r in range(RUNS):
            for key, argv, env in jobs:
                times[key].append(run(argv, env))
            loads.append(load())
            print(f"  round {r + 1}/{RUNS} done, load average {loads[-1]}", flush=True)
    finally:
        if xvfb:
            xvfb.send_signal(signal.SIGTERM)
            xvfb.wait()
        shutil.rmtree(tmp, ignore_errors=True)
    med = {k: (statistics.median(w for w, _ in v), statistics.median(c for _, c in v)) for k, v in times.items()}
    print(f"\nload average (1, 5, 15 min) before and after each round: {' | '.join(loads)}")
    print(f"\n{'median of ' + str(RUNS):<28} {'wall s':>9} {'CPU s':>9}")
    for k, (w, c) in med.items():
        print(f"{k:<28} {w:9.3f} {c:9.3f}")
    print(f"\n{'peer / nutate':<50} {'wall':>7} {'CPU':>7}   target")
    pairs = [("VTK 1 pane", "nutate 1 pane", ">= 5x wall, >= 4x CPU"),
             ("Matplotlib 1 pane", "nutate 1 pane", ">= 5x wall, >= 4x CPU"),
             ("Matplotlib 2 panes", "nutate 2 panes", ">= 5x wall"),
             ("VTK still 1 pane", "nutate still 1 pane", ">= 5x"),
             ("Matplotlib still 1 pane", "nutate still 1 pane", ">= 5x"),
             ("Matplotlib still 2 panes", "nutate still 2 panes", ">= 5x")]
    for peer, ours, target in pairs:
        if peer in med:
            print(f"{peer + ' / ' + ours:<50} {med[peer][0] / med[ours][0]:6.2f}x {med[peer][1] / med[ours][1]:6.2f}x"
                  f"   {target}")


if __name__ == "__main__":
    main()
