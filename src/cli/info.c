/* nutate info — a scenario's mass properties and closed-form analysis: the system's mass and
 * inertia, principal moments and axes, the spin analysis (direct or retrograde, nutation, the
 * two precession rates), the torque-free elliptic period, the gravity-gradient stability of the
 * body as flown, the wheels. Readable text, or one JSON object (docs/interface.md, `info --json`). */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>


#include "cli/cli.h"
#include "nutate/analysis.h"
#include "nutate/analytic.h"
#include "nutate/attitude.h"
#include "nutate/events.h"
#include "nutate/massprops.h"
#include "nutate/sim.h"

#define DEG (180.0 / NT_PI)

static void help(void)
{
    printf("usage: nutate info [SCENARIO] [--json] [options]\n"
           "\n"
           "Prints SCENARIO's mass properties and closed-form analysis (default: the preset\n"
           "`retrograde`): the whole system's mass, inertia about its centre of mass, principal\n"
           "moments and axes; the spin analysis (spin axis, axial and transverse moments,\n"
           "direct or retrograde precession, nutation angle, body and inertial precession\n"
           "rates); the torque-free period of a rigid body; the gravity-gradient stability of\n"
           "the body as flown in LVLH when there is an orbit; the wheels. A composite scenario\n"
           "(panes = ...) is analysed pane by pane.\n"
           "\n"
           "  --json   one JSON object (SI units, radians except the *_deg fields; numbers\n"
           "           %%.17g, null where a value does not exist, e.g. an infinite period)\n"
           "\n"
           "options: --set SECTION.KEY=VALUE  --duration S\n"
           "\n"
           "nutate info --gl [auto|osmesa|egl] [--json]\n"
           "  the GL backend, GL_RENDERER and GL_VERSION a render would use (default: $NUTATE_GL,\n"
           "  else auto: EGL, then OSMesa); exit 3, naming why, when it gives no context\n");
}

/* ---- Text --------------------------------------------------------------------------------- */

static void print_vec(const char *label, nt_vec3 v, const char *unit)
{
    printf("  %-20s %12.6g %12.6g %12.6g  %s\n", label, v.x, v.y, v.z, unit);
}

static void print_mat(const char *label, nt_mat3 m, const char *unit)
{
    for (int i = 0; i < 3; i++)
        printf("  %-20s %12.6g %12.6g %12.6g  %s\n", i == 0 ? label : "", m.m[i][0], m.m[i][1], m.m[i][2],
               i == 0 ? unit : "");
}

static void print_period(const char *label, double rate)
{
    if (fabs(rate) > 0.0 && isfinite(rate))
        printf("  %-20s %.6g rad/s (period %.6g s)\n", label, rate, 2.0 * NT_PI / fabs(rate));
    else
        printf("  %-20s %.6g rad/s\n", label, rate);
}

static void print_hull(const nt_body_def *b)
{
    switch (b->shape) {
    case NT_SHAPE_BOX:
        printf("  %-20s box %.6g x %.6g x %.6g m\n", "shape", b->size.x, b->size.y, b->size.z);
        break;
    case NT_SHAPE_CYLINDER:
    case NT_SHAPE_SHELL:
        printf("  %-20s %s, radius %.6g m, length %.6g m (l/r = %.6g; %s below %.6g)\n", "shape",
               b->shape == NT_SHAPE_SHELL ? "thin shell" : "solid cylinder", b->radius, b->length,
               b->length / b->radius, "retrograde", nt_shape_critical_aspect(b->shape));
        break;
    case NT_SHAPE_SPHERE: printf("  %-20s sphere, radius %.6g m\n", "shape", b->radius); break;
    case NT_SHAPE_AUTO: printf("  %-20s none given (drawn as its equivalent box or cylinder)\n", "shape"); break;
    }
    printf("  %-20s %.6g kg\n", "mass", b->mass);
    if (b->has_inertia)
        printf("  %-20s given explicitly (overrides the shape's)\n", "inertia");
}

static void text_analysis(const nt_analysis *a)
{
    const nt_scenario *sc = a->sc;
    printf("%s%s%s\n", sc->name, sc->title[0] ? ": " : "", sc->title);
    printf("  %-20s %s\n", "source", sc->record.file);
    printf("  %-20s %.6g s\n", "duration", sc->physics.duration);

    printf("\nHull\n");
    print_hull(&sc->physics.body);
    print_mat("inertia (hull CM)", a->hull_inertia, "kg m^2");

    printf("\nSystem (hull%s%s, about the system CM)\n", sc->physics.wheel_count ? " + wheels" : "",
           sc->physics.damper.enabled ? " + damper" : "");
    printf("  %-20s %.6g kg\n", "mass", a->mp.mass);
    print_vec("CM from hull CM", a->mp.cm, "m, body frame");
    print_mat("inertia", a->mp.inertia, "kg m^2, body axes");
    print_vec("principal moments", a->mp.principal_moments, "kg m^2, ascending");
    print_mat("principal axes", a->mp.principal_axes, "rows, body frame");

    const nt_spin_analysis *s = &a->spin;
    if (a->controlled) {
        printf("\nSpin\n  %-20s the controller acts: the torque-free closed forms do not apply\n", "");
        print_vec("omega (t = 0)", a->omega, "rad/s, body frame, inertial rate");
    } else {
    printf("\nSpin (torque-free closed forms)\n");
    print_vec("omega (t = 0)", a->omega, "rad/s, body frame, inertial rate");
    print_vec("spin axis", s->axis, "body frame");
    printf("  %-20s principal axis %d (%s), %s\n", "", s->axis_index + 1, nt_analysis_axis_kind(a),
           nt_vec3_norm(a->omega) > 0.0 ? "the one nearest omega" : "the largest moment's (omega = 0)");
    if (strcmp(nt_analysis_axis_kind(a), "intermediate") == 0)
        printf("  %-20s spin about the intermediate axis is unstable (tennis-racket flip)\n", "");
    printf("  %-20s C = %.6g kg m^2\n", "axial moment", s->axial_inertia);
    printf("  %-20s A = %.6g kg m^2%s\n", "transverse moment", s->transverse_inertia,
           s->transverse_equal ? "" : " (mean of two unequal moments: the rates are estimates)");
    printf("  %-20s C/A = %.6g\n", "ratio", s->ratio);
    printf("  %-20s %s%s\n", "precession", nt_precession_name(s->precession),
           s->precession == NT_PRECESSION_RETROGRADE ? " (C > A, oblate)"
           : s->precession == NT_PRECESSION_DIRECT   ? " (C < A, prolate)"
                                                     : " (C = A)");
    printf("  %-20s %.6g deg (between h and the spin axis)\n", "nutation", s->nutation * DEG);
    printf("  %-20s %.6g deg (between omega and the spin axis)\n", "omega angle", s->omega_angle * DEG);
    print_period("body rate", s->body_rate);
    printf("  %-20s (omega about the spin axis, body frame: ((C - A) n + h_w)/A)\n", "");
    print_period("inertial rate", s->inertial_rate);
    printf("  %-20s (the spin axis about h: |h|/A)\n", "");
    printf("  %-20s %.6g N m s; energy %.6g J\n", "|h|", s->h_norm, s->energy);
    }

    if (a->has_elliptic && !s->transverse_equal) {
        const nt_elliptic_motion *e = &a->elliptic;
        printf("\nTorque-free asymmetric motion (Jacobi elliptic)\n");
        switch (e->kind) {
        case NT_POLHODE_MAJOR:
        case NT_POLHODE_MINOR:
            printf("  %-20s circles the %s axis (principal axis %d), k^2 = %.6g\n", "polhode",
                   e->kind == NT_POLHODE_MAJOR ? "major" : "minor", e->kind == NT_POLHODE_MAJOR ? 3 : 1, e->k2);
            printf("  %-20s %.6g s (omega in the body frame)\n", "period", e->period);
            if (e->k2 > 0.99)
                printf("  %-20s near the separatrix: the body flips over once every half period\n", "");
            break;
        case NT_POLHODE_SEPARATRIX:
            printf("  %-20s on the separatrix (h^2 = 2T I2): no period, a flip about the middle axis\n", "polhode");
            break;
        case NT_POLHODE_STEADY: printf("  %-20s steady spin\n", "polhode"); break;
        }
    }

    if (a->has_gg) {
        const nt_gg_analysis *g = &a->gg;
        printf("\nGravity gradient (linear theory about LVLH, body as flown at t = 0)%s\n",
               sc->physics.orbit.gravity_gradient ? "" : " [torque disabled in this scenario]");
        print_vec("moments in LVLH", g->moments, "kg m^2 (1 along-track, 2 -normal, 3 nadir)");
        if (g->misalignment > 1e-9)
            printf("  %-20s products of inertia %.3g of the largest moment: principal axes off LVLH\n", "",
                   g->misalignment);
        printf("  %-20s k1 = %.6g, k3 = %.6g\n", "k1, k3", g->k1, g->k3);
        printf("  %-20s %s (I1 %s I3)\n", "pitch", g->pitch_stable ? "stable" : "unstable",
               g->pitch_stable ? ">" : "<=");
        printf("  %-20s %s (k1 > k3 %s, k1 k3 > 0 %s, 1 + 3k1 + k1k3 > 0 %s, discriminant > 0 %s)\n",
               "roll-yaw", g->roll_yaw_stable ? "stable" : "unstable", g->cond.k1_gt_k3 ? "yes" : "no",
               g->cond.product_positive ? "yes" : "no", g->cond.linear_positive ? "yes" : "no",
               g->cond.discriminant_positive ? "yes" : "no");
        printf("  %-20s %s\n", "region", nt_gg_region_name(g->region));
        printf("  %-20s %.6g rad/s (period %.6g s)%s\n", "orbital rate", g->orbital_rate,
               2.0 * NT_PI / g->orbital_rate, g->elliptic ? ", the mean motion of the elliptic orbit" : "");
        if (g->pitch_stable)
            printf("  %-20s %.6g s (small amplitude)\n", "pitch libration", g->pitch_period);
    }

    if (sc->physics.wheel_count > 0) {
        printf("\nWheels\n");
        for (int k = 0; k < sc->physics.wheel_count; k++) {
            const nt_wheel_def *w = &sc->physics.wheels[k];
            nt_vec3 ax = nt_vec3_normalize(w->axis);
            printf("  wheel %-14d axis (%.4g %.4g %.4g) at (%.4g %.4g %.4g) m, %.6g kg, J %.6g / %.6g kg m^2\n", k + 1,
                   ax.x, ax.y, ax.z, w->position.x, w->position.y, w->position.z, w->mass, w->axial_inertia,
                   w->transverse_inertia);
            printf("  %-20s %.6g rpm (%.6g rad/s), momentum %.6g N m s", "", w->speed * 60.0 / (2.0 * NT_PI),
                   w->speed, w->axial_inertia * w->speed);
            if (w->static_imbalance != 0.0 || w->dynamic_imbalance != 0.0)
                printf(", imbalance %.3g kg m static, %.3g kg m^2 dynamic", w->static_imbalance, w->dynamic_imbalance);
            printf("\n");
        }
        print_vec("wheel momentum", a->h_wheels, "N m s, body frame");
    }
    nt_analysis_write_jitter_text(stdout, a);
    if (sc->physics.damper.enabled)
        printf("\nDamper\n  %-20s %.6g kg m^2, damping %.6g N m s\n", "sphere inertia", sc->physics.damper.inertia,
               sc->physics.damper.damping);
}

int nt_cli_info(int argc, char **argv)
{
    nt_cli_common c = { 0 };
    bool as_json = false, gl_report = false;
    const char *gl_value = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--json") == 0) {
            as_json = true;
            continue;
        }
        /* --gl [auto|osmesa|egl] (a following word that names no backend is left alone, so
         * `info --gl retrograde` is the usage error below, not a backend named retrograde),
         * or --gl=NAME. */
        if (strcmp(argv[i], "--gl") == 0 || strncmp(argv[i], "--gl=", 5) == 0) {
            nt_gl_backend ignored;
            gl_report = true;
            if (argv[i][4] == '=')
                gl_value = argv[i] + 5;
            else if (i + 1 < argc && nt_gl_backend_parse(argv[i + 1], &ignored))
                gl_value = argv[++i];
            continue;
        }
        int used = nt_cli_common_arg(&c, argc, argv, &i);
        if (used < 0)
            return 2;
        if (used > 0)
            continue;
        return nt_cli_usage_error("info", "unknown option '%s'", argv[i]);
    }
    if (c.help) {
        help();
        return 0;
    }
    if (c.scenario_count > 1)
        return nt_cli_usage_error("info", "one scenario at a time (got %d)", c.scenario_count);
    if (c.output)
        return nt_cli_usage_error("info", "info writes to standard output; -o is not used");
    if (gl_report) {
        if (c.scenario_count || c.set_count)
            return nt_cli_usage_error("info", "--gl reports the GL backend only: no scenario or --set with it");
        nt_gl_backend want;
        int gl_rc = nt_cli_gl_backend(gl_value, "info", &want);
        return gl_rc ? gl_rc : nt_cli_gl_report(want, as_json);
    }

    const char *name = c.scenario_count ? c.scenarios[0] : "retrograde";
    nt_scenario *panes = NULL;
    int count = 0;
    char title[NT_TEXT_MAX];
    int rc = nt_cli_load_panes(&c, &name, 1, &panes, &count, title, sizeof title);
    if (rc)
        return rc;
    nt_analysis *an = calloc((size_t)(count > 0 ? count : 1), sizeof *an);
    if (!an) {
        free(panes);
        fprintf(stderr, "nutate: out of memory\n");
        return 3;
    }
    for (int p = 0; p < count && rc == 0; p++) {
        nt_error err = { 0 };
        if (nt_analysis_compute(&panes[p], as_json, &an[p], &err) != NT_OK)
            rc = nt_cli_fail(&err);
    }
    if (rc == 0) {
        if (as_json) {
            nt_json j = nt_json_def_default(stdout);
            if (count == 1) {
                nt_json_open(&j, NULL, '{');
                nt_analysis_write_json(&j, &an[0]);
                nt_json_close(&j, '}');
            } else {
                /* A composite: its own title and each pane's analysis. */
                nt_json_open(&j, NULL, '{');
                nt_json_str(&j, "title", title);
                nt_json_open(&j, "panes", '[');
                for (int p = 0; p < count; p++) {
                    nt_json_open(&j, NULL, '{');
                    nt_analysis_write_json(&j, &an[p]);
                    nt_json_close(&j, '}');
                }
                nt_json_close(&j, ']');
                nt_json_close(&j, '}');
            }
            fputc('\n', stdout);
        } else {
            if (count > 1 && title[0])
                printf("%s (%d panes)\n\n", title, count);
            for (int p = 0; p < count; p++) {
                if (p)
                    printf("\n----------------------------------------------------------------\n\n");
                text_analysis(&an[p]);
            }
        }
    }
    for (int p = 0; p < count; p++)
        nt_analysis_destroy(&an[p]);
    free(an);
    free(panes);
    return rc;
}
