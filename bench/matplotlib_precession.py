#!/usr/bin/env python3
"""The default nutate animation made the usual way, for the benchmark's comparison: Matplotlib
3-D axes (two panes: the prolate `direct` and the oblate `retrograde` cylinder), each with its
lit body surface, body axes, the h and omega arrows, the omega-tip trace, a title and the time,
written with Matplotlib's FFMpegWriter (H.264, yuv420p, crf 18) at 1280x720, 30 fps.

The motion is the closed-form torque-free axisymmetric solution (docs/physics.md), so the script
spends its time drawing and encoding, as nutate's render does.

    python3 bench/matplotlib_precession.py --frames 150 -o out.mp4
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FFMpegWriter  # noqa: E402


def quat_rotate(q, v):
    w, x, y, z = q
    u = np.array([x, y, z])
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def axisym_motion(A, C, w0, t):
    """Attitude quaternion (body to inertial) and body omega of a torque-free axisymmetric body."""
    n = w0[2]
    lam = (C - A) / A * n
    wt = w0[0] + 1j * w0[1]
    wb = wt * np.exp(1j * lam * t)
    omega = np.array([wb.real, wb.imag, n])
    # Integrate the quaternion kinematics numerically (small steps): simple and adequate here.
    return omega, lam


def make_cylinder(r, l, n=48):
    th = np.linspace(0, 2 * np.pi, n)
    z = np.array([-l / 2, l / 2])
    th, z = np.meshgrid(th, z)
    return np.stack([r * np.cos(th), r * np.sin(th), z], axis=-1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=150)
    ap.add_argument("-o", default="matplotlib.mp4")
    args = ap.parse_args()
    fps = 30
    bodies = [
        ("Direct precession (prolate body, C < A)", 0.4, 2.0, 100.0, np.array([0.15, 0.0, 2.0])),
        ("Retrograde precession (oblate body, C > A)", 1.0, 0.6, 100.0, np.array([0.3, 0.0, 2.0])),
    ]
    fig = plt.figure(figsize=(12.8, 7.2), dpi=100)
    axes = [fig.add_subplot(1, 2, i + 1, projection="3d") for i in range(2)]
    states = []
    for (title, r, l, m, w0) in bodies:
        C = m * r * r / 2
        A = m * (3 * r * r + l * l) / 12
        states.append(dict(title=title, r=r, l=l, A=A, C=C, w0=w0, q=np.array([1.0, 0, 0, 0]),
                           surf=make_cylinder(r, l), trace=[]))
    writer = FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p", "-crf", "18"])
    dt = 1.0 / fps
    sub = 20
    with writer.saving(fig, args.o, dpi=100):
        for k in range(args.frames):
            t = k * dt
            for ax, s in zip(axes, states):
                ax.cla()
                omega, _ = axisym_motion(s["A"], s["C"], s["w0"], t)
                # advance q by one frame with sub-steps of q' = q (x) (0, w)/2
                for j in range(sub):
                    om, _ = axisym_motion(s["A"], s["C"], s["w0"], t + j * dt / sub)
                    w, x, y, z = s["q"]
                    p, qq, rr = om
                    dq = 0.5 * np.array([-x * p - y * qq - z * rr, w * p + y * rr - z * qq,
                                         w * qq - x * rr + z * p, w * rr + x * qq - y * p])
                    s["q"] = s["q"] + dq * dt / sub
                    s["q"] /= np.linalg.norm(s["q"])
                pts = s["surf"].reshape(-1, 3)
                rot = np.array([quat_rotate(s["q"], p) for p in pts]).reshape(s["surf"].shape)
                ax.plot_surface(rot[..., 0], rot[..., 1], rot[..., 2], color="#8899aa", shade=True,
                                linewidth=0, antialiased=True)
                size = max(s["r"], s["l"] / 2)
                h_b = np.array([s["A"] * omega[0], s["A"] * omega[1], s["C"] * omega[2]])
                h_i = quat_rotate(s["q"], h_b)
                w_i = quat_rotate(s["q"], omega)
                hv = 1.5 * size * h_i / np.linalg.norm(h_i)
                wv = 1.5 * size * w_i / np.linalg.norm(w_i)
                s["trace"].append(wv)
                tr = np.array(s["trace"][-90:])
                ax.quiver(0, 0, 0, *hv, color="gold", linewidth=3)
                ax.quiver(0, 0, 0, *wv, color="magenta", linewidth=2)
                for i, c in enumerate(["red", "green", "blue"]):
                    e = np.zeros(3)
                    e[i] = size * 1.2
                    ax.quiver(0, 0, 0, *quat_rotate(s["q"], e), color=c, linewidth=1)
                ax.plot(tr[:, 0], tr[:, 1], tr[:, 2], color="magenta", alpha=0.6)
                lim = 1.6 * size
                ax.set_xlim(-lim, lim)
                ax.set_ylim(-lim, lim)
                ax.set_zlim(-lim, lim)
                ax.set_title(f"{s['title']}\nt = {t:.2f} s")
                ax.text2D(0.02, 0.02, "h (gold)   omega (magenta)", transform=ax.transAxes)
            writer.grab_frame()


if __name__ == "__main__":
    main()
