/* nutate — what the pane's text lines say: the time, and the line under the title (precession
 * kind, wheels, or the attitude in LVLH). Plain strings: overlay.c draws them, tests read them. */
#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

#include "nutate/analytic.h"
#include "nutate/overlay.h"

/* An integer with a space between thousands: 6981 -> "6 981", the way SI writes it. */
static void grouped(double v, char *buf, size_t n)
{
    char digits[32];
    snprintf(digits, sizeof digits, "%.0f", fabs(v));
    size_t len = strlen(digits), k = 0;
    if (v < 0.0 && round(v) != 0.0 && k + 1 < n)
        buf[k++] = '-';
    for (size_t i = 0; i < len && k + 2 < n; i++) {
        buf[k++] = digits[i];
        if ((len - i - 1) % 3 == 0 && i + 1 < len)
            buf[k++] = ' ';
    }
    buf[k < n ? k : n - 1] = '\0';
}

size_t nt_overlay_time_text(const nt_overlay_pane *p, char *buf, size_t n)
{
    if (!p || !buf)
        return 0;
    double T = p->layout ? p->layout->orbit_period : 0.0;
    int len;
    /* Orbits only when the run is a visible part of one (a 0.3 s jitter run is 6e-5 orbits);
     * a run under 10 s gets milliseconds, the wheels' time scale. */
    if (p->duration > 0.0 && p->duration < 0.01 * T)
        T = 0.0;
    if (T <= 0.0 && p->duration > 0.0 && p->duration < 10.0) {
        len = snprintf(buf, n, "t = %.3f s", p->t);
    } else if (T > 0.0) {
        char sec[32];
        grouped(p->t, sec, sizeof sec);
        len = snprintf(buf, n, "t = %.2f orbits (%s s)", p->t / T, sec);
    } else {
        len = snprintf(buf, n, "t = %.2f s", p->t);
    }
    return len > 0 ? strlen(buf) : 0;
}

/* Wheel w's speed relative to the hull (rad/s): the sample drawn, else the initial one. */
static double wheel_speed(const nt_overlay_pane *p, int w)
{
    const nt_sample *s = p->scene ? &p->scene->sample : NULL;
    return s && w < s->wheel_count ? s->wheel_speed[w] : p->scenario->physics.wheels[w].speed;
}

/* The wheels' line: one wheel on the spin axis is a dual-spin craft; anything else a gyrostat.
 * h_w is the wheels' own momentum relative to the hull, J_axial x speed (body frame), N m s. */
static size_t wheel_text(const nt_overlay_pane *p, char *buf, size_t n)
{
    const nt_scenario *sc = p->scenario;
    nt_vec3 hw = nt_vec3_zero();
    double speed0 = 0.0;
    for (int w = 0; w < sc->physics.wheel_count && w < NT_MAX_WHEELS; w++) {
        double speed = wheel_speed(p, w);
        if (w == 0)
            speed0 = speed;
        hw = nt_vec3_madd(hw, nt_vec3_normalize(sc->physics.wheels[w].axis),
                          sc->physics.wheels[w].axial_inertia * speed);
    }
    bool on_spin = false;
    if (sc->physics.wheel_count == 1 && p->layout)
        on_spin = fabs(nt_vec3_dot(nt_vec3_normalize(sc->physics.wheels[0].axis), p->layout->spin_axis)) >
                  cos(5.0 * NT_PI / 180.0);
    int len;
    if (sc->physics.wheel_count == 1) {
        char rpm[32];
        grouped(speed0 * 60.0 / (2.0 * NT_PI), rpm, sizeof rpm);
        len = snprintf(buf, n, "%s \xc2\xb7 h_w = %.1f N m s \xc2\xb7 wheel %s rpm", on_spin ? "dual spin" : "gyrostat",
                       nt_vec3_norm(hw), rpm);
    } else {
        len = snprintf(buf, n, "gyrostat \xc2\xb7 %d wheels \xc2\xb7 |h_w| = %.3g N m s", sc->physics.wheel_count,
                       nt_vec3_norm(hw));
    }
    return len > 0 ? strlen(buf) : 0;
}

size_t nt_overlay_subtitle(const nt_overlay_pane *p, char *buf, size_t n)
{
    if (!buf || n == 0)
        return 0;
    if (!p) {
        buf[0] = 0;
        return 0;
    }
    buf[0] = '\0';
    const nt_scene_layout *l = p->layout;
    int len = 0;
    if (l && l->lvlh && p->scene) {
        nt_vec3 a = nt_vec3_scale(p->scene->sample.rpy, 180.0 / NT_PI);
        len = snprintf(buf, n, "roll %+.1f\xc2\xb0  pitch %+.1f\xc2\xb0  yaw %+.1f\xc2\xb0", a.x, a.y, a.z);
    } else if (p->scenario->physics.wheel_count > 0) {
        return wheel_text(p, buf, n);
    } else if (l && p->scene && p->scenario->physics.damper.enabled) {
        /* An energy sink: the nutation (h to the spin axis) is the story, growing until the
         * body spins flat about its major axis (90 degrees from the axis it started on). */
        double th = p->scene->sample.nutation * 180.0 / NT_PI;
        if (th > 90.0)
            th = 180.0 - th;
        if (th >= 85.0)
            len = snprintf(buf, n,
                           "energy sink \xc2\xb7 nutation \xce\xb8 = %.1f\xc2\xb0: flat spin about the major axis", th);
        else
            len = snprintf(
                buf, n, "energy sink \xc2\xb7 nutation \xce\xb8 = %.1f\xc2\xb0, growing to 90\xc2\xb0 (flat spin)", th);
    } else if (l && l->axisymmetric) {
        switch (l->precession) {
        case NT_PRECESSION_DIRECT:
            len = snprintf(buf, n, "direct precession \xc2\xb7 C/A = %.2f (prolate)", l->ratio);
            break;
        case NT_PRECESSION_RETROGRADE:
            len = snprintf(buf, n, "retrograde precession \xc2\xb7 C/A = %.2f (oblate)", l->ratio);
            break;
        default: len = snprintf(buf, n, "C/A = %.2f: no precession", l->ratio); break;
        }
    }
    return len > 0 ? strlen(buf) : 0;
}

/* "10⁴", "3·10⁴", "250" for a factor: a power of ten with a superscript exponent (UTF-8), the
 * mantissa to 2 digits beside it from 10^3 up (or below 10^-2), else the number. */
static void factor_text(double f, char *buf, size_t n)
{
    static const char *const sup[10] = {
        "\xe2\x81\xb0", "\xc2\xb9",     "\xc2\xb2",     "\xc2\xb3",     "\xe2\x81\xb4",
        "\xe2\x81\xb5", "\xe2\x81\xb6", "\xe2\x81\xb7", "\xe2\x81\xb8", "\xe2\x81\xb9"
    };
    if (!(f > 0.0) || !isfinite(f)) {
        snprintf(buf, n, "%g", f);
        return;
    }
    int e = (int)floor(log10(f) + 1e-9);
    double mant = f / pow(10.0, e);
    if (e >= -2 && e < 3) {
        snprintf(buf, n, "%.3g", f);
        return;
    }
    char ex[32] = "";
    size_t k = 0;
    if (e < 0) {
        k += (size_t)snprintf(ex + k, sizeof ex - k, "\xe2\x81\xbb"); /* superscript minus */
    }
    char digits[16];
    snprintf(digits, sizeof digits, "%d", abs(e));
    for (const char *d = digits; *d && k < sizeof ex - 4; d++)
        k += (size_t)snprintf(ex + k, sizeof ex - k, "%s", sup[*d - '0']);
    if (fabs(mant - 1.0) < 1e-9)
        snprintf(buf, n, "10%s", ex);
    else
        snprintf(buf, n,
                 "%.2g\xc2\xb7"
                 "10%s",
                 mant, ex);
}

size_t nt_overlay_view_note(const nt_overlay_pane *p, char *buf, size_t n)
{
    if (!buf || n == 0)
        return 0;
    if (!p) {
        buf[0] = 0;
        return 0;
    }
    buf[0] = '\0';
    const nt_scene_layout *l = p->layout;
    if (!l)
        return 0;
    char mag[48] = "", speed[48] = "";
    if (l->magnify > 0.0 && l->magnify != 1.0) {
        char f[32];
        factor_text(l->magnify, f, sizeof f);
        snprintf(mag, sizeof mag, "motion \xc3\x97 %s", f);
    }
    double ts = l->time_scale;
    if (ts > 0.0 && fabs(ts - 1.0) > 1e-9) {
        double inv = 1.0 / ts;
        if (ts < 1.0 && fabs(inv - round(inv)) < 1e-6 * inv) {
            char g[32];
            grouped(inv, g, sizeof g);
            snprintf(speed, sizeof speed, "1/%s speed", g);
        } else if (ts >= 1.0 && fabs(ts - round(ts)) < 1e-6 * ts) {
            char g[32];
            grouped(ts, g, sizeof g);
            snprintf(speed, sizeof speed, "%s\xc3\x97 speed", g);
        } else {
            snprintf(speed, sizeof speed, "%.3g\xc3\x97 speed", ts);
        }
    }
    int len = snprintf(buf, n, "%s%s%s", mag, mag[0] && speed[0] ? " \xc2\xb7 " : "", speed);
    return len > 0 ? strlen(buf) : 0;
}

size_t nt_overlay_wheel_lines(const nt_overlay_pane *p, char *buf, size_t n)
{
    if (!buf || n == 0)
        return 0;
    if (!p) {
        buf[0] = 0;
        return 0;
    }
    buf[0] = '\0';
    const nt_scenario *sc = p->scenario;
    if (!sc || !nt_physics_has_imbalance(&sc->physics))
        return 0;
    size_t k = 0;
    int nw = sc->physics.wheel_count < NT_MAX_WHEELS ? sc->physics.wheel_count : NT_MAX_WHEELS;
    for (int w = 0; w < nw; w++) {
        double speed = wheel_speed(p, w);
        char rpm[32];
        grouped(speed * 60.0 / (2.0 * NT_PI), rpm, sizeof rpm);
        int len = snprintf(buf + k, n - k, "%swheel %d: %s rpm", k ? "\n" : "", w + 1, rpm);
        if (len < 0 || (size_t)len >= n - k)
            break;
        k += (size_t)len;
    }
    return k;
}
