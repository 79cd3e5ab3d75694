#!/usr/bin/python3
"""`nutate render retrograde` made with VTK, the tool a scientist reaches for to render 3-D off
screen, for the benchmark's comparison (bench_render runs it; docs/benchmarks.md). The same
content at 1280x720, 30 fps, 4x MSAA: the oblate cylinder (lit, a marker on its rim), its body
axes, the h and omega arrows, the body, space and nutation cones (translucent, with rim circles
and generator lines), the theta and gamma arcs with their values, the polar grid below the body,
the omega-tip and spin-axis traces, the title and time, the legend and the parameter box
(A, C, C/A, n, lambda, phi'). Frames are read back (vtkWindowToImageFilter) and piped raw into
ffmpeg's libx264 at nutate's settings (yuv420p, crf 18, preset veryfast).

The motion is the closed-form torque-free axisymmetric solution (docs/physics.md), as in
bench/matplotlib_precession.py, so the script spends its time drawing and encoding.

Debian's VTK draws through X11: run it under Xvfb (bench_render starts one; by hand:
`xvfb-run -a -s "-screen 0 1280x720x24" python3 bench/vtk_precession.py`).

    vtk_precession.py [--frames 180] [-o out.mp4]
    vtk_precession.py --still T -o out.png      the frame at T s, as `nutate still -t T`
"""
import argparse
import subprocess

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy

W, H, FPS = 1280, 720, 30


def unit(v):
    return v / np.linalg.norm(v)


def quat_rotate(q, v):
    w, x, y, z = q
    u = np.array([x, y, z])
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def perp(a):
    o = np.array([1.0, 0, 0]) if abs(a[0]) < 0.9 else np.array([0, 1.0, 0])
    e1 = unit(o - a * np.dot(a, o))
    return e1, np.cross(a, e1)


def points(arr):
    p = vtk.vtkPoints()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(arr, dtype=np.float64), deep=True))
    return p


def actor_for(poly, color, opacity=1.0, width=1.0, lit=False):
    m = vtk.vtkPolyDataMapper()
    m.SetInputData(poly)
    a = vtk.vtkActor()
    a.SetMapper(m)
    pr = a.GetProperty()
    pr.SetColor(*color)
    pr.SetOpacity(opacity)
    pr.SetLineWidth(width)
    if not lit:
        pr.LightingOff()
    return a


class Lines:
    """Polylines whose points change every frame."""

    def __init__(self, ren, color, width=1.5, opacity=1.0):
        self.poly = vtk.vtkPolyData()
        ren.AddActor(actor_for(self.poly, color, opacity, width))

    def set(self, polylines):
        pts = np.concatenate(polylines)
        offsets = np.concatenate([[0], np.cumsum([len(pl) for pl in polylines])])
        cells = vtk.vtkCellArray()
        cells.SetData(numpy_to_vtkIdTypeArray(offsets.astype(np.int64), deep=True),
                      numpy_to_vtkIdTypeArray(np.arange(len(pts), dtype=np.int64), deep=True))
        self.poly.SetPoints(points(pts))
        self.poly.SetLines(cells)
        self.poly.Modified()


class Cone:
    """A translucent cone, apex at the origin, with its rim circle and generator lines."""

    def __init__(self, ren, color, gens=6, n=48):
        self.n, self.gens = n, gens
        self.surf = vtk.vtkPolyData()
        tris = vtk.vtkCellArray()
        for i in range(n):
            tris.InsertNextCell(3)
            tris.InsertCellPoint(0)
            tris.InsertCellPoint(1 + i)
            tris.InsertCellPoint(1 + (i + 1) % n)
        self.surf.SetPolys(tris)
        a = actor_for(self.surf, color, 0.22)
        a.GetProperty().BackfaceCullingOff()
        ren.AddActor(a)
        self.lines = Lines(ren, color, 1.5, 0.9)

    def set(self, axis, half, slant):
        e1, e2 = perp(axis)
        th = np.linspace(0, 2 * np.pi, self.n, endpoint=False)
        radial = np.cos(th)[:, None] * e1 + np.sin(th)[:, None] * e2
        rim = slant * (np.cos(half) * axis + np.sin(half) * radial)
        self.surf.SetPoints(points(np.vstack([np.zeros(3), rim])))
        self.surf.Modified()
        gens = [np.array([np.zeros(3), rim[g * self.n // self.gens]]) for g in range(self.gens)]
        self.lines.set([np.vstack([rim, rim[:1]])] + gens)


class Arrow:
    def __init__(self, ren, color, shaft=0.02):
        src = vtk.vtkArrowSource()
        src.SetShaftResolution(16)
        src.SetTipResolution(24)
        src.SetShaftRadius(shaft)
        src.SetTipRadius(shaft * 3)
        src.SetTipLength(0.12)
        m = vtk.vtkPolyDataMapper()
        m.SetInputConnection(src.GetOutputPort())
        self.actor = vtk.vtkActor()
        self.actor.SetMapper(m)
        self.actor.GetProperty().SetColor(*color)
        ren.AddActor(self.actor)

    def set(self, v):
        length = np.linalg.norm(v)
        x = v / length
        e1, e2 = perp(x)
        mat = vtk.vtkMatrix4x4()
        for r in range(3):
            mat.SetElement(r, 0, x[r] * length)
            mat.SetElement(r, 1, e1[r] * length)
            mat.SetElement(r, 2, e2[r] * length)
        self.actor.SetUserMatrix(mat)


def label(ren, color, size=18):
    t = vtk.vtkBillboardTextActor3D()
    t.GetTextProperty().SetColor(*color)
    t.GetTextProperty().SetFontSize(size)
    ren.AddActor(t)
    return t


def text2d(ren, x, y, size, color, bold=False, box=False, justify_right=False):
    t = vtk.vtkTextActor()
    p = t.GetTextProperty()
    p.SetFontSize(size)
    p.SetColor(*color)
    p.SetBold(bold)
    if justify_right:
        p.SetJustificationToRight()
    if box:
        p.SetBackgroundColor(0.05, 0.07, 0.1)
        p.SetBackgroundOpacity(0.85)
        p.FrameOn()
        p.SetFrameColor(0.3, 0.33, 0.4)
    t.SetDisplayPosition(x, y)
    ren.AddViewProp(t)
    return t


def arc(u, v, r, n=24):
    phi = np.arccos(np.clip(np.dot(u, v), -1, 1))
    f = np.linspace(0, 1, n)[:, None]
    if phi < 1e-9:
        return np.repeat((r * u)[None, :], n, axis=0)
    return r * (np.sin((1 - f) * phi) * u + np.sin(f * phi) * v) / np.sin(phi)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=180)
    ap.add_argument("-o", default="vtk.mp4")
    ap.add_argument("--still", type=float, default=None, metavar="T")
    args = ap.parse_args()

    # The retrograde preset: an oblate cylinder r = 1 m, l = 0.6 m, 100 kg, omega0 = (0.6, 0, 2).
    r_cyl, l_cyl, mass = 1.0, 0.6, 100.0
    w0 = np.array([0.6, 0.0, 2.0])
    C = mass * r_cyl ** 2 / 2
    A = mass * (3 * r_cyl ** 2 + l_cyl ** 2) / 12
    n = w0[2]
    lam = (C - A) / A * n
    size = max(r_cyl, l_cyl / 2)

    def omega_at(t):
        wb = (w0[0] + 1j * w0[1]) * np.exp(1j * lam * t)
        return np.array([wb.real, wb.imag, n])

    # The body starts unrotated; the camera has h(0) up, as nutate's inertial camera.
    h0 = np.array([A * w0[0], A * w0[1], C * w0[2]])
    q = np.array([1.0, 0, 0, 0])
    up = unit(h0)
    side = unit(np.cross(up, [1.0, 0, 0]))

    ren = vtk.vtkRenderer()
    ren.GradientBackgroundOn()
    ren.SetBackground(0.03, 0.05, 0.08)
    ren.SetBackground2(0.12, 0.15, 0.2)
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetMultiSamples(4)
    win.SetSize(W, H)
    win.AddRenderer(ren)

    cyl = vtk.vtkCylinderSource()
    cyl.SetRadius(r_cyl)
    cyl.SetHeight(l_cyl)
    cyl.SetResolution(48)
    cm = vtk.vtkPolyDataMapper()
    cm.SetInputConnection(cyl.GetOutputPort())
    hull = vtk.vtkActor()
    hull.SetMapper(cm)
    hull.GetProperty().SetColor(0.72, 0.76, 0.82)
    hull.GetProperty().SetSpecular(0.3)
    ren.AddActor(hull)
    marker_src = vtk.vtkCubeSource()
    marker_src.SetBounds(0.55, 1.0, -0.04, 0.04, -0.31, 0.31)
    mm = vtk.vtkPolyDataMapper()
    mm.SetInputConnection(marker_src.GetOutputPort())
    marker = vtk.vtkActor()
    marker.SetMapper(mm)
    marker.GetProperty().SetColor(1.0, 0.5, 0.2)
    ren.AddActor(marker)

    axes = [Arrow(ren, c, 0.008) for c in [(0.9, 0.25, 0.25), (0.3, 0.8, 0.35), (0.3, 0.45, 0.95)]]
    h_arrow, w_arrow = Arrow(ren, (0.98, 0.8, 0.2), 0.012), Arrow(ren, (0.2, 0.9, 0.85), 0.01)
    body_cone, space_cone = Cone(ren, (0.3, 0.45, 0.95)), Cone(ren, (0.95, 0.8, 0.25))
    nut_cone = Cone(ren, (0.95, 0.45, 0.85), gens=3)
    arcs = [Lines(ren, (0.95, 0.45, 0.85), 2.0), Lines(ren, (0.3, 0.45, 0.95), 2.0)]
    arc_labels = [label(ren, (0.95, 0.45, 0.85)), label(ren, (0.3, 0.45, 0.95))]
    h_label, w_label = label(ren, (0.98, 0.8, 0.2), 24), label(ren, (0.2, 0.9, 0.85), 24)
    w_trace, s_trace = Lines(ren, (0.2, 0.9, 0.85), 1.5, 0.7), Lines(ren, (0.3, 0.45, 0.95), 1.5, 0.7)

    grid = Lines(ren, (0.35, 0.38, 0.45), 1.0, 0.6)
    g1, g2 = perp(up)
    g0 = -1.2 * size * up
    th = np.linspace(0, 2 * np.pi, 97)[:, None]
    circles = [g0 + rr * (np.cos(th) * g1 + np.sin(th) * g2) for rr in (0.5, 1.0, 1.5)]
    spokes = [np.array([g0, g0 + 1.5 * (np.cos(a) * g1 + np.sin(a) * g2)]) for a in np.arange(12) * np.pi / 6]
    grid.set(circles + spokes)

    title = text2d(ren, 18, H - 44, 26, (1, 1, 1), bold=True)
    title.SetInput("Retrograde precession (oblate body, C > A)")
    sub = text2d(ren, 18, H - 70, 16, (0.7, 0.72, 0.78))
    sub.SetInput("retrograde precession - C/A = %.2f (oblate)" % (C / A))
    clock = text2d(ren, W - 18, H - 40, 20, (1, 1, 1), justify_right=True)
    legend = text2d(ren, 18, 22, 16, (0.92, 0.93, 0.95))
    legend.SetInput("h  angular momentum\nw  angular velocity (line of contact)\nx y z  body axes\n"
                    "body cone (half-angle gamma)\nspace cone (|gamma - theta|)\nnutation cone (theta)")
    params = text2d(ren, W - 250, 22, 15, (0.92, 0.93, 0.95), box=True)
    hb0 = np.linalg.norm(h0)
    params.SetInput("A                 %8.0f kg m^2\nC                 %8.0f kg m^2\nC/A               %8.3f\n"
                    "n                 %8.3f rad/s\nlambda = (C-A)/A n %7.3f rad/s\nphi' = |h|/A      %8.3f rad/s\n"
                    "retrograde precession" % (A, C, C / A, n, lam, hb0 / A))

    cam = ren.GetActiveCamera()
    focal = 0.45 * size * up
    el = np.radians(22)
    cam.SetFocalPoint(*focal)
    cam.SetPosition(*(focal + 9.0 * size * (np.cos(el) * side + np.sin(el) * up)))
    cam.SetViewUp(*up)
    cam.SetViewAngle(30)
    ren.AddLight(vtk.vtkLight())

    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()

    frames = args.frames if args.still is None else int(round(args.still * FPS)) + 1
    enc = None
    if args.still is None:
        enc = subprocess.Popen(["ffmpeg", "-v", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s",
                                "%dx%d" % (W, H), "-r", str(FPS), "-i", "-", "-c:v", "libx264", "-preset",
                                "veryfast", "-crf", "18", "-pix_fmt", "yuv420p", args.o], stdin=subprocess.PIPE)
    wtr, strc = [], []
    dt, substeps = 1.0 / FPS, 20
    for k in range(frames):
        t = k * dt
        if k > 0:  # q over the last frame, sub-steps of q' = q (x) (0, w) / 2
            for j in range(substeps):
                p_, q_, r_ = omega_at(t - dt + j * dt / substeps)
                w, x_, y_, z_ = q
                dq = 0.5 * np.array([-x_ * p_ - y_ * q_ - z_ * r_, w * p_ + y_ * r_ - z_ * q_,
                                     w * q_ - x_ * r_ + z_ * p_, w * r_ + x_ * q_ - y_ * p_])
                q = unit(q + dq * dt / substeps)
        om = omega_at(t)
        hb = np.array([A * om[0], A * om[1], C * om[2]])
        h_i, w_i, sd = quat_rotate(q, hb), quat_rotate(q, om), quat_rotate(q, np.array([0, 0, 1.0]))
        hd, wd = unit(h_i), unit(w_i)
        wl = 1.5 * size
        wtr.append(wl * wd)
        strc.append(1.3 * size * sd)
        if args.still is not None and k != frames - 1:
            continue
        # the body: the cylinder's axis is VTK's y; ours is z
        m = vtk.vtkMatrix4x4()
        ex, ey, ez = (quat_rotate(q, e) for e in np.eye(3))
        for rr in range(3):
            m.SetElement(rr, 0, ex[rr])
            m.SetElement(rr, 1, ez[rr])
            m.SetElement(rr, 2, -ey[rr])
        hull.SetUserMatrix(m)
        marker.SetUserMatrix(m)
        for a, e in zip(axes, (ex, ey, ez)):
            a.set(1.25 * size * e)
        h_arrow.set(1.7 * size * hd)
        w_arrow.set(wl * wd)
        h_label.SetPosition(*(1.8 * size * hd))
        h_label.SetInput("h")
        w_label.SetPosition(*(1.55 * size * wd + 0.08))
        w_label.SetInput("w")
        wt = np.hypot(om[0], om[1])
        gamma, theta = np.arctan2(wt, n), np.arctan2(A * wt, C * n)
        body_cone.set(sd, gamma, wl)
        space_cone.set(hd, abs(gamma - theta), wl)
        nut_cone.set(hd, theta, 1.1 * size)
        for ln, lb, (u, v, rad, txt) in zip(arcs, arc_labels, [(hd, sd, 0.9 * size, "theta = %.1f deg" % np.degrees(theta)),
                                                               (sd, wd, 1.2 * size, "gamma = %.1f deg" % np.degrees(gamma))]):
            pts = arc(u, v, rad)
            ln.set([pts])
            lb.SetPosition(*(pts[len(pts) // 2] + np.array([0.1, 0, 0])))
            lb.SetInput(txt)
        w_trace.set([np.array(wtr[-90:])] if len(wtr) > 1 else [np.array([wtr[0], wtr[0]])])
        s_trace.set([np.array(strc[-90:])] if len(strc) > 1 else [np.array([strc[0], strc[0]])])
        clock.SetInput("t = %.2f s" % t)
        win.Render()
        grab.Modified()
        grab.Update()
        img = grab.GetOutput()
        if enc is not None:
            rgb = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(H, W, 3)[::-1]
            enc.stdin.write(rgb.tobytes())
    if enc is not None:
        enc.stdin.close()
        if enc.wait() != 0:
            raise SystemExit("ffmpeg failed")
    else:
        wr = vtk.vtkPNGWriter()
        wr.SetFileName(args.o)
        wr.SetInputConnection(grab.GetOutputPort())
        wr.Write()


if __name__ == "__main__":
    main()
