#!/usr/bin/env python3
"""The default nutate animation made the usual way, for the benchmark's comparison: Matplotlib
3-D axes (two panes: the prolate `direct` and the oblate `retrograde` cylinder), each with its
lit body surface, body axes, the h and omega arrows, the omega-tip trace, a title and the time,
and, as nutate draws them by default, the body, space and nutation cones (translucent surfaces
with rim circles and generator lines), the line of contact, the theta and gamma arcs with their
values and a parameter box (A, C, C/A, n, lambda, phi'); written with Matplotlib's FFMpegWriter
(H.264, yuv420p, crf 18) at 1280x720, 30 fps. --no-cones leaves the cones and the box out.

The motion is the closed-form torque-free axisymmetric solution (docs/physics.md), so the script
spends its time drawing and encoding, as nutate's render does.

    python3 bench/matplotlib_precession.py --frames 150 -o out.mp4
"""
import argparse
import contextlib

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


def unit(v):
    return v / np.linalg.norm(v)


def perp(a):
    o = np.array([1.0, 0, 0]) if abs(a[0]) < 0.9 else np.array([0, 1.0, 0])
    e1 = unit(o - a * np.dot(a, o))
    return e1, np.cross(a, e1)


def draw_cone(ax, axis, half, slant, color, n=48, gens=6):
    """A translucent cone (apex at the origin) with its rim circle and generator lines."""
    e1, e2 = perp(axis)
    th = np.linspace(0, 2 * np.pi, n)
    radial = np.cos(th)[:, None] * e1 + np.sin(th)[:, None] * e2
    rim = slant * (np.cos(half) * axis + np.sin(half) * radial)
    X = np.stack([np.zeros_like(rim), rim])
    ax.plot_surface(X[..., 0], X[..., 1], X[..., 2], color=color, alpha=0.2, linewidth=0, shade=False)
    ax.plot(rim[:, 0], rim[:, 1], rim[:, 2], color=color, linewidth=1.5)
    for g in range(gens):
        p = rim[g * (n - 1) // gens]
        ax.plot([0, p[0]], [0, p[1]], [0, p[2]], color=color, linewidth=1, alpha=0.6)


def draw_arc(ax, u, v, r, color, text):
    phi = np.arccos(np.clip(np.dot(u, v), -1, 1))
    f = np.linspace(0, 1, 24)[:, None]
    pts = r * (np.sin((1 - f) * phi) * u + np.sin(f * phi) * v) / np.sin(phi)
    ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], color=color, linewidth=1.5)
    m = pts[len(pts) // 2]
    ax.text(m[0], m[1], m[2], text, color=color)


def make_cylinder(r, l, n=48):
    th = np.linspace(0, 2 * np.pi, n)
    z = np.array([-l / 2, l / 2])
    th, z = np.meshgrid(th, z)
    return np.stack([r * np.cos(th), r * np.sin(th), z], axis=-1)


class StillWriter:
    """The writer's interface for --still: the one grabbed frame saved as a PNG."""

    def __init__(self, fig):
        self.fig = fig

    @contextlib.contextmanager
    def saving(self, fig, path, dpi):
        self.path, self.dpi = path, dpi
        yield self

    def grab_frame(self):
        self.fig.savefig(self.path, dpi=self.dpi)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=150)
    ap.add_argument("-o", default="matplotlib.mp4")
    ap.add_argument("--no-cones", action="store_true")
    ap.add_argument("--single", action="store_true", help="the retrograde pane alone (nutate render retrograde)")
    ap.add_argument("--still", type=float, default=None, metavar="T",
                    help="one PNG (-o) of the frame at T s, as `nutate still -t T`: the motion up to T, one drawing")
    args = ap.parse_args()
    fps = 30
    bodies = [
        ("Direct precession (prolate body, C < A)", 0.4, 2.0, 100.0, np.array([0.3, 0.0, 2.0])),
        ("Retrograde precession (oblate body, C > A)", 1.0, 0.6, 100.0, np.array([0.6, 0.0, 2.0])),
    ]
    if args.single:
        bodies = bodies[1:]
    fig = plt.figure(figsize=(12.8, 7.2), dpi=100)
    axes = [fig.add_subplot(1, len(bodies), i + 1, projection="3d") for i in range(len(bodies))]
    states = []
    for (title, r, l, m, w0) in bodies:
        C = m * r * r / 2
        A = m * (3 * r * r + l * l) / 12
        states.append(dict(title=title, r=r, l=l, A=A, C=C, w0=w0, q=np.array([1.0, 0, 0, 0]),
                           surf=make_cylinder(r, l), trace=[]))
    dt = 1.0 / fps
    sub = 20
    if args.still is not None:
        args.frames = int(round(args.still * fps)) + 1
        writer = StillWriter(fig)
    else:
        writer = FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p", "-crf", "18"])
    with writer.saving(fig, args.o, dpi=100):
        for k in range(args.frames):
            t = k * dt
            last = k == args.frames - 1
            for ax, s in zip(axes, states):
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
                h_b = np.array([s["A"] * omega[0], s["A"] * omega[1], s["C"] * omega[2]])
                size = max(s["r"], s["l"] / 2)
                s["trace"].append(1.5 * size * unit(quat_rotate(s["q"], omega)))
                if args.still is not None and not last:
                    continue  # a still draws only its own frame
                ax.cla()
                pts = s["surf"].reshape(-1, 3)
                rot = np.array([quat_rotate(s["q"], p) for p in pts]).reshape(s["surf"].shape)
                ax.plot_surface(rot[..., 0], rot[..., 1], rot[..., 2], color="#8899aa", shade=True,
                                linewidth=0, antialiased=True)
                h_i = quat_rotate(s["q"], h_b)
                w_i = quat_rotate(s["q"], omega)
                hv = 1.5 * size * h_i / np.linalg.norm(h_i)
                wv = 1.5 * size * w_i / np.linalg.norm(w_i)
                tr = np.array(s["trace"][-90:])
                ax.quiver(0, 0, 0, *hv, color="gold", linewidth=3)
                ax.quiver(0, 0, 0, *wv, color="magenta", linewidth=2)
                for i, c in enumerate(["red", "green", "blue"]):
                    e = np.zeros(3)
                    e[i] = size * 1.2
                    ax.quiver(0, 0, 0, *quat_rotate(s["q"], e), color=c, linewidth=1)
                ax.plot(tr[:, 0], tr[:, 1], tr[:, 2], color="magenta", alpha=0.6)
                if not args.no_cones:
                    A, C, n = s["A"], s["C"], omega[2]
                    wt = np.hypot(omega[0], omega[1])
                    gamma, theta = np.arctan2(wt, n), np.arctan2(A * wt, C * n)
                    sd = quat_rotate(s["q"], np.array([0, 0, 1.0]))
                    hd, wd = unit(h_i), unit(w_i)
                    wl = np.linalg.norm(wv)
                    draw_cone(ax, sd, gamma, wl, "#6fa8ff")
                    draw_cone(ax, hd, abs(gamma - theta), wl, "#ff9a38")
                    draw_cone(ax, hd, theta, 1.1 * size, "#f272d9", gens=3)
                    ax.plot([0, wv[0]], [0, wv[1]], [0, wv[2]], color="cyan", linewidth=2)
                    draw_arc(ax, hd, sd, 0.9 * size, "#f272d9", f"theta = {np.degrees(theta):.1f} deg")
                    draw_arc(ax, sd, wd, 0.8 * wl, "#6fa8ff", f"gamma = {np.degrees(gamma):.1f} deg")
                    lam = (C - A) / A * n
                    box = (f"A = {A:.3g} kg m^2\nC = {C:.3g} kg m^2\nC/A = {C / A:.3f}\nn = {n:.3f} rad/s\n"
                           f"lambda = (C - A)/A n = {lam:.3f} rad/s\nphi' = |h|/A = {np.linalg.norm(h_b) / A:.3f} rad/s\n"
                           + ("direct" if C < A else "retrograde") + " precession")
                    ax.text2D(0.98, 0.02, box, transform=ax.transAxes, ha="right", va="bottom", fontsize=8,
                              bbox=dict(boxstyle="round", facecolor="white", alpha=0.8))
                lim = 1.6 * size
                ax.set_xlim(-lim, lim)
                ax.set_ylim(-lim, lim)
                ax.set_zlim(-lim, lim)
                ax.set_title(f"{s['title']}\nt = {t:.2f} s")
                ax.text2D(0.02, 0.02, "h (gold)   omega (magenta)", transform=ax.transAxes)
            if args.still is None or last:
                writer.grab_frame()


if __name__ == "__main__":
    main()
