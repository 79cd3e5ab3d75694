/* nutate — `nutate info`'s report of an analysis (nutate/analysis.h): the readable text (mass
 * properties, spin, the elliptic period, gravity gradient, wheels, jitter, damper) and the JSON
 * object, one pane or a composite's panes, with the video a render would make of them. */
#include <math.h>
#include <string.h>

#include "nutate/analysis.h"
#include "nutate/attitude.h"
#include "nutate/pane.h"
#include "nutate/study.h"

#define DEG (180.0 / NT_PI)

static void print_vec(FILE *out, const char *label, nt_vec3 v, const char *unit)
{
    fprintf(out, "  %-20s %12.6g %12.6g %12.6g  %s\n", label, v.x, v.y, v.z, unit);
}

static void print_mat(FILE *out, const char *label, nt_mat3 m, const char *unit)
{
    for (int i = 0; i < 3; i++)
        fprintf(out, "  %-20s %12.6g %12.6g %12.6g  %s\n", i == 0 ? label : "", m.m[i][0], m.m[i][1], m.m[i][2],
                i == 0 ? unit : "");
}

static void print_period(FILE *out, const char *label, double rate)
{
    if (fabs(rate) > 0.0 && isfinite(rate))
        fprintf(out, "  %-20s %.6g rad/s (period %.6g s)\n", label, rate, 2.0 * NT_PI / fabs(rate));
    else
        fprintf(out, "  %-20s %.6g rad/s\n", label, rate);
}

static void print_hull(FILE *out, const nt_body_def *b)
{
    switch (b->shape) {
    case NT_SHAPE_BOX:
        fprintf(out, "  %-20s box %.6g x %.6g x %.6g m\n", "shape", b->size.x, b->size.y, b->size.z);
        break;
    case NT_SHAPE_CYLINDER:
    case NT_SHAPE_SHELL:
        fprintf(out, "  %-20s %s, radius %.6g m, length %.6g m (l/r = %.6g; %s below %.6g)\n", "shape",
                b->shape == NT_SHAPE_SHELL ? "thin shell" : "solid cylinder", b->radius, b->length,
                b->length / b->radius, "retrograde", nt_shape_critical_aspect(b->shape));
        break;
    case NT_SHAPE_SPHERE: fprintf(out, "  %-20s sphere, radius %.6g m\n", "shape", b->radius); break;
    case NT_SHAPE_AUTO: fprintf(out, "  %-20s none given (drawn as its equivalent box or cylinder)\n", "shape"); break;
    }
    fprintf(out, "  %-20s %.6g kg\n", "mass", b->mass);
    if (b->has_inertia)
        fprintf(out, "  %-20s given explicitly (overrides the shape's)\n", "inertia");
}

static void text_analysis(FILE *out, const nt_analysis *a)
{
    const nt_scenario *sc = a->sc;
    fprintf(out, "%s%s%s\n", sc->name, sc->title[0] ? ": " : "", sc->title);
    fprintf(out, "  %-20s %s\n", "source", sc->record.file);
    fprintf(out, "  %-20s %.6g s\n", "duration", sc->physics.duration);

    fprintf(out, "\nHull\n");
    print_hull(out, &sc->physics.body);
    print_mat(out, "inertia (hull CM)", a->hull_inertia, "kg m^2");

    fprintf(out, "\nSystem (hull%s%s, about the system CM)\n", sc->physics.wheel_count ? " + wheels" : "",
            sc->physics.damper.enabled ? " + damper" : "");
    fprintf(out, "  %-20s %.6g kg\n", "mass", a->mp.mass);
    print_vec(out, "CM from hull CM", a->mp.cm, "m, body frame");
    print_mat(out, "inertia", a->mp.inertia, "kg m^2, body axes");
    print_vec(out, "principal moments", a->mp.principal_moments, "kg m^2, ascending");
    print_mat(out, "principal axes", a->mp.principal_axes, "rows, body frame");

    const nt_spin_analysis *s = &a->spin;
    if (a->controlled) {
        fprintf(out, "\nSpin\n  %-20s the controller acts: the torque-free closed forms do not apply\n", "");
        print_vec(out, "omega (t = 0)", a->omega, "rad/s, body frame, inertial rate");
    } else {
        fprintf(out, "\nSpin (torque-free closed forms)\n");
        print_vec(out, "omega (t = 0)", a->omega, "rad/s, body frame, inertial rate");
        print_vec(out, "spin axis", s->axis, "body frame");
        fprintf(out, "  %-20s principal axis %d (%s), %s\n", "", s->axis_index + 1, nt_analysis_axis_kind(a),
                nt_vec3_norm(a->omega) > 0.0 ? "the one nearest omega" : "the largest moment's (omega = 0)");
        if (strcmp(nt_analysis_axis_kind(a), "intermediate") == 0)
            fprintf(out, "  %-20s spin about the intermediate axis is unstable (tennis-racket flip)\n", "");
        fprintf(out, "  %-20s C = %.6g kg m^2\n", "axial moment", s->axial_inertia);
        fprintf(out, "  %-20s A = %.6g kg m^2%s\n", "transverse moment", s->transverse_inertia,
                s->transverse_equal ? "" : " (mean of two unequal moments: the rates are estimates)");
        fprintf(out, "  %-20s C/A = %.6g\n", "ratio", s->ratio);
        fprintf(out, "  %-20s %s%s\n", "precession", nt_precession_name(s->precession),
                s->precession == NT_PRECESSION_RETROGRADE ? " (C > A, oblate)"
                : s->precession == NT_PRECESSION_DIRECT   ? " (C < A, prolate)"
                                                          : " (C = A)");
        fprintf(out, "  %-20s %.6g deg (between h and the spin axis)\n", "nutation", s->nutation * DEG);
        fprintf(out, "  %-20s %.6g deg (between omega and the spin axis)\n", "omega angle", s->omega_angle * DEG);
        print_period(out, "body rate", s->body_rate);
        fprintf(out, "  %-20s (omega about the spin axis, body frame: ((C - A) n + h_w)/A)\n", "");
        print_period(out, "inertial rate", s->inertial_rate);
        fprintf(out, "  %-20s (the spin axis about h: |h|/A)\n", "");
        fprintf(out, "  %-20s %.6g N m s; energy %.6g J\n", "|h|", s->h_norm, s->energy);
    }

    if (a->has_elliptic && !s->transverse_equal) {
        const nt_elliptic_motion *e = &a->elliptic;
        fprintf(out, "\nTorque-free asymmetric motion (Jacobi elliptic)\n");
        switch (e->kind) {
        case NT_POLHODE_MAJOR:
        case NT_POLHODE_MINOR:
            fprintf(out, "  %-20s circles the %s axis (principal axis %d), k^2 = %.6g\n", "polhode",
                    e->kind == NT_POLHODE_MAJOR ? "major" : "minor", e->kind == NT_POLHODE_MAJOR ? 3 : 1, e->k2);
            fprintf(out, "  %-20s %.6g s (omega in the body frame)\n", "period", e->period);
            if (e->k2 > 0.99)
                fprintf(out, "  %-20s near the separatrix: the body flips over once every half period\n", "");
            break;
        case NT_POLHODE_SEPARATRIX:
            fprintf(out, "  %-20s on the separatrix (h^2 = 2T I2): no period, a flip about the middle axis\n",
                    "polhode");
            break;
        case NT_POLHODE_STEADY: fprintf(out, "  %-20s steady spin\n", "polhode"); break;
        }
    }

    if (a->has_gg) {
        const nt_gg_analysis *g = &a->gg;
        fprintf(out, "\nGravity gradient (linear theory about LVLH, body as flown at t = 0)%s\n",
                sc->physics.orbit.gravity_gradient ? "" : " [torque disabled in this scenario]");
        print_vec(out, "moments in LVLH", g->moments, "kg m^2 (1 along-track, 2 -normal, 3 nadir)");
        if (g->misalignment > 1e-9)
            fprintf(out, "  %-20s products of inertia %.3g of the largest moment: principal axes off LVLH\n", "",
                    g->misalignment);
        fprintf(out, "  %-20s k1 = %.6g, k3 = %.6g\n", "k1, k3", g->k1, g->k3);
        fprintf(out, "  %-20s %s (I1 %s I3)\n", "pitch", g->pitch_stable ? "stable" : "unstable",
                g->pitch_stable ? ">" : "<=");
        fprintf(out, "  %-20s %s (k1 > k3 %s, k1 k3 > 0 %s, 1 + 3k1 + k1k3 > 0 %s, discriminant > 0 %s)\n", "roll-yaw",
                g->roll_yaw_stable ? "stable" : "unstable", g->cond.k1_gt_k3 ? "yes" : "no",
                g->cond.product_positive ? "yes" : "no", g->cond.linear_positive ? "yes" : "no",
                g->cond.discriminant_positive ? "yes" : "no");
        fprintf(out, "  %-20s %s\n", "region", nt_gg_region_name(g->region));
        fprintf(out, "  %-20s %.6g rad/s (period %.6g s)%s\n", "orbital rate", g->orbital_rate,
                2.0 * NT_PI / g->orbital_rate, g->elliptic ? ", the mean motion of the elliptic orbit" : "");
        if (g->pitch_stable)
            fprintf(out, "  %-20s %.6g s (small amplitude)\n", "pitch libration", g->pitch_period);
    }

    if (sc->physics.wheel_count > 0) {
        fprintf(out, "\nWheels\n");
        for (int k = 0; k < sc->physics.wheel_count; k++) {
            const nt_wheel_def *w = &sc->physics.wheels[k];
            nt_vec3 ax = nt_vec3_normalize(w->axis);
            fprintf(out, "  wheel %-14d axis (%.4g %.4g %.4g) at (%.4g %.4g %.4g) m, %.6g kg, J %.6g / %.6g kg m^2\n",
                    k + 1, ax.x, ax.y, ax.z, w->position.x, w->position.y, w->position.z, w->mass, w->axial_inertia,
                    w->transverse_inertia);
            fprintf(out, "  %-20s %.6g rpm (%.6g rad/s), momentum %.6g N m s", "", w->speed * 60.0 / (2.0 * NT_PI),
                    w->speed, w->axial_inertia * w->speed);
            if (w->static_imbalance != 0.0 || w->dynamic_imbalance != 0.0)
                fprintf(out, ", imbalance %.3g kg m static, %.3g kg m^2 dynamic", w->static_imbalance,
                        w->dynamic_imbalance);
            fprintf(out, "\n");
        }
        print_vec(out, "wheel momentum", a->h_wheels, "N m s, body frame");
    }
    nt_analysis_write_jitter_text(out, a);
    if (sc->physics.damper.enabled)
        fprintf(out, "\nDamper\n  %-20s %.6g kg m^2, damping %.6g N m s\n", "sphere inertia",
                sc->physics.damper.inertia, sc->physics.damper.damping);
}

/* The video of the panes on their one clock (nutate/pane.h), as `render --plan` gives it. */
static void json_video(nt_json *j, const nt_analysis *an, int count, int fps, bool with_duration)
{
    nt_pane panes[NT_STUDY_MAX_SCENARIOS];
    int n = count < NT_STUDY_MAX_SCENARIOS ? count : NT_STUDY_MAX_SCENARIOS;
    for (int p = 0; p < n; p++)
        panes[p] = (nt_pane){ .scenario = an[p].sc };
    nt_video_clock clock = nt_video_clock_of(panes, n);
    double frames = nt_video_clock_frames(clock, fps);
    if (with_duration)
        nt_json_num(j, "duration", clock.duration);
    nt_json_num(j, "frames", frames);
    nt_json_int(j, "fps", fps);
    nt_json_num(j, "video_duration", frames / fps);
}

nt_result nt_analysis_write_report(FILE *out, const nt_analysis *an, int count, const char *title, int fps,
                                   bool as_json, nt_error *err)
{
    if (!out || !an)
        return nt_error_set(err, NT_ERR_INPUT, "nt_analysis_write_report: %s is NULL", !out ? "out" : "an");
    if (count < 1)
        return nt_error_set(err, NT_ERR_INPUT, "nt_analysis_write_report: count %d: needs at least one analysis",
                            count);
    for (int p = 0; p < count; p++)
        if (!an[p].sc)
            return nt_error_set(err, NT_ERR_INPUT, "nt_analysis_write_report: analysis %d was not computed", p);
    if (fps <= 0)
        fps = NT_ANALYSIS_DEFAULT_FPS;
    if (!as_json) {
        if (count > 1 && title && title[0])
            fprintf(out, "%s (%d panes)\n\n", title, count);
        for (int p = 0; p < count; p++) {
            if (p)
                fprintf(out, "\n----------------------------------------------------------------\n\n");
            text_analysis(out, &an[p]);
        }
        return NT_OK;
    }
    nt_json j = nt_json_def_default(out);
    nt_json_open(&j, NULL, '{');
    if (count == 1) {
        nt_analysis_write_json(&j, &an[0]);
    } else {
        /* A composite: its own title and each pane's analysis. */
        nt_json_str(&j, "title", title ? title : "");
        nt_json_open(&j, "panes", '[');
        for (int p = 0; p < count; p++) {
            nt_json_open(&j, NULL, '{');
            nt_analysis_write_json(&j, &an[p]);
            nt_json_close(&j, '}');
        }
        nt_json_close(&j, ']');
    }
    json_video(&j, an, count, fps, count > 1);
    nt_json_close(&j, '}');
    fputc('\n', out);
    return NT_OK;
}
