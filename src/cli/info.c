/* nutate info — a scenario's mass properties and closed-form analysis: the system's mass and
 * inertia, principal moments and axes, the spin analysis (direct or retrograde, nutation, the
 * two precession rates), the torque-free elliptic period, the gravity-gradient stability of the
 * body as flown, the wheels. Readable text, or one JSON object (docs/interface.md, `info --json`). */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>


#include "cli/cli.h"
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

/* ---- JSON output: numbers at full precision, null for what is not finite ------------------ */

typedef struct json {
    FILE *f;
    int depth;
    bool first[16]; /* no comma before the next member at this depth */
} json;

static void json_sep(json *j)
{
    if (j->depth > 0 && !j->first[j->depth])
        fputc(',', j->f);
    if (j->depth > 0)
        j->first[j->depth] = false;
}

static void json_key(json *j, const char *key)
{
    json_sep(j);
    fprintf(j->f, "\n%*s\"%s\": ", 2 * j->depth, "", key);
    j->first[j->depth] = false;
}

static void json_string_raw(FILE *f, const char *s)
{
    fputc('"', f);
    /* Always valid JSON: a byte that is not UTF-8 (a file name can hold any) becomes U+FFFD;
     * scenario text is valid UTF-8 already (nt_scenario_validate). */
    const unsigned char *p = (const unsigned char *)s;
    size_t left = strlen(s);
    while (left > 0) {
        int n = nt_utf8_sequence(p, left);
        if (n == 0) {
            fputs("\\ufffd", f);
            n = 1;
        } else if (*p == '"' || *p == '\\') {
            fprintf(f, "\\%c", *p);
        } else if (*p < 0x20 || *p == 0x7f) {
            fprintf(f, "\\u%04x", *p);
        } else {
            fwrite(p, 1, (size_t)n, f);
        }
        p += n;
        left -= (size_t)n;
    }
    fputc('"', f);
}

static void json_num_raw(FILE *f, double v)
{
    if (v == 0.0)
        v = 0.0; /* -0 (e.g. a negated zero product of inertia) prints as 0 */
    if (isfinite(v))
        fprintf(f, "%.17g", v);
    else
        fputs("null", f);
}

static void json_open(json *j, const char *key, char bracket)
{
    if (key)
        json_key(j, key);
    else
        json_sep(j);
    fputc(bracket, j->f);
    j->depth++;
    j->first[j->depth] = true;
}

static void json_close(json *j, char bracket)
{
    bool empty = j->first[j->depth];
    j->depth--;
    if (bracket == '}' && !empty)
        fprintf(j->f, "\n%*s", 2 * j->depth, "");
    fputc(bracket, j->f);
}

static void json_num(json *j, const char *key, double v)
{
    json_key(j, key);
    json_num_raw(j->f, v);
}

static void json_int(json *j, const char *key, int v)
{
    json_key(j, key);
    fprintf(j->f, "%d", v);
}

static void json_bool(json *j, const char *key, bool v)
{
    json_key(j, key);
    fputs(v ? "true" : "false", j->f);
}

static void json_str(json *j, const char *key, const char *s)
{
    json_key(j, key);
    json_string_raw(j->f, s);
}

static void json_vec_raw(FILE *f, nt_vec3 v)
{
    fputc('[', f);
    json_num_raw(f, v.x);
    fputs(", ", f);
    json_num_raw(f, v.y);
    fputs(", ", f);
    json_num_raw(f, v.z);
    fputc(']', f);
}

static void json_vec(json *j, const char *key, nt_vec3 v)
{
    json_key(j, key);
    json_vec_raw(j->f, v);
}

static void json_mat(json *j, const char *key, nt_mat3 m)
{
    json_key(j, key);
    fputc('[', j->f);
    for (int i = 0; i < 3; i++) {
        if (i)
            fputs(", ", j->f);
        json_vec_raw(j->f, nt_mat3_row(m, i));
    }
    fputc(']', j->f);
}

/* ---- The analysis ------------------------------------------------------------------------- */

typedef struct analysis {
    const nt_scenario *sc;
    nt_mass_props mp;
    nt_mat3 hull_inertia;      /* kg m^2, about the hull CM, body frame */
    nt_vec3 omega;             /* rad/s, inertial rate at t = 0, body frame */
    nt_vec3 h_wheels;          /* N m s, body frame */
    nt_spin_analysis spin;
    bool rigid_torque_free;    /* no wheel momentum, damper, control or gravity gradient */
    bool has_elliptic;
    nt_elliptic_motion elliptic;
    bool has_gg;
    nt_quat body_to_lvlh;
    nt_gg_analysis gg;
    nt_jitter_estimate jitter; /* present when a wheel has an imbalance */
    nt_event_list events;      /* found in a simulated run (JSON only) */
} analysis;

/* With an orbit, omega given relative to LVLH and the attitude relative to LVLH at t = 0 both
 * come from the model's initial state (its orbit and LVLH conventions, one source of truth). */
static int initial_state_from_model(const nt_scenario *sc, nt_vec3 *omega, nt_quat *body_to_lvlh)
{
    nt_error err = { 0 };
    nt_model *model = NULL;
    nt_sim *sim = NULL;
    nt_sample s;
    if (nt_model_create(sc, &model, &err) != NT_OK || nt_sim_create(model, &sim, &err) != NT_OK ||
        nt_sim_advance(sim, 0.0, &s, &err) != NT_OK) {
        nt_sim_destroy(sim);
        nt_model_destroy(model);
        return nt_cli_fail(&err);
    }
    nt_sim_destroy(sim);
    nt_model_destroy(model);
    *omega = s.omega;
    nt_euler_seq seq;
    nt_euler_seq_parse(123, &seq);
    /* rpy: 1-2-3 from LVLH to body; nt_euler_to_quat gives body to reference (LVLH). */
    *body_to_lvlh = s.has_orbit ? nt_euler_to_quat(seq, s.rpy) : nt_quat_identity();
    return 0;
}

static int analyse(const nt_scenario *sc, analysis *a)
{
    memset(a, 0, sizeof *a);
    a->sc = sc;
    nt_system_mass_props(sc, &a->mp);
    a->hull_inertia = nt_body_inertia(&sc->body);
    a->omega = sc->initial.omega;
    a->h_wheels = nt_wheels_momentum(sc);
    a->body_to_lvlh = sc->initial.attitude;
    if (sc->orbit.enabled) {
        int rc = initial_state_from_model(sc, &a->omega, &a->body_to_lvlh);
        if (rc)
            return rc;
    }
    nt_spin_analyze(&a->mp, a->omega, a->h_wheels, &a->spin);
    a->rigid_torque_free = nt_vec3_norm(a->h_wheels) == 0.0 && !sc->damper.enabled &&
                           sc->control.law == NT_CONTROL_NONE &&
                           !(sc->orbit.enabled && sc->orbit.gravity_gradient);
    if (a->rigid_torque_free)
        a->has_elliptic = nt_elliptic_from_state(a->mp.inertia, a->omega, &a->elliptic, NULL) == NT_OK;
    if (sc->orbit.enabled) {
        a->has_gg = true;
        nt_gg_analyze(a->mp.inertia, a->body_to_lvlh, &sc->orbit, &a->gg);
    }
    nt_error err = { 0 };
    if (nt_jitter_estimate_compute(sc, &a->jitter, &err) != NT_OK)
        return nt_cli_fail(&err);
    return 0;
}

/* Which principal axis the spin is about: a rigid body's spin is stable about the major and
 * the minor axis, not about the intermediate one (with equal moments, the unique one decides). */
static const char *axis_kind(const analysis *a)
{
    const nt_spin_analysis *s = &a->spin;
    nt_vec3 m = a->mp.principal_moments;
    double c = s->axial_inertia, tol = 1e-9 * m.z;
    if (m.z - m.x <= tol)
        return "spherical";
    if (m.z - c <= tol)
        return "major";
    if (c - m.x <= tol)
        return "minor";
    return "intermediate";
}

/* ---- JSON --------------------------------------------------------------------------------- */

static void json_analysis(json *j, const analysis *a)
{
    const nt_scenario *sc = a->sc;
    json_str(j, "name", sc->name);
    json_str(j, "title", sc->title);
    json_str(j, "file", sc->file);
    json_num(j, "duration", sc->duration);
    json_num(j, "mass", a->mp.mass);
    json_vec(j, "cm", a->mp.cm);
    json_mat(j, "inertia", a->mp.inertia);
    json_vec(j, "principal_moments", a->mp.principal_moments);
    json_mat(j, "principal_axes", a->mp.principal_axes);

    json_open(j, "hull", '{');
    json_str(j, "shape", sc->body.shape == NT_SHAPE_AUTO ? "auto" : nt_shape_name(sc->body.shape));
    json_num(j, "mass", sc->body.mass);
    json_mat(j, "inertia", a->hull_inertia);
    json_bool(j, "inertia_given", sc->body.has_inertia);
    json_close(j, '}');

    const nt_spin_analysis *s = &a->spin;
    json_open(j, "spin", '{');
    json_vec(j, "axis", s->axis);
    json_num(j, "transverse_inertia", s->transverse_inertia);
    json_num(j, "axial_inertia", s->axial_inertia);
    json_num(j, "ratio", s->ratio);
    json_str(j, "precession", nt_precession_name(s->precession));
    json_num(j, "nutation_deg", s->nutation * DEG);
    json_num(j, "omega_angle_deg", s->omega_angle * DEG);
    json_num(j, "body_rate", s->body_rate);
    json_num(j, "inertial_rate", s->inertial_rate);
    /* Extras. */
    json_int(j, "axis_index", s->axis_index + 1);
    json_str(j, "axis_kind", axis_kind(a));
    json_bool(j, "transverse_equal", s->transverse_equal);
    json_vec(j, "omega", a->omega);
    json_num(j, "spin_rate", s->spin);
    json_num(j, "omega_transverse", s->omega_t);
    json_vec(j, "h", s->h);
    json_num(j, "h_norm", s->h_norm);
    json_num(j, "energy", s->energy);
    json_num(j, "nutation", s->nutation);
    json_num(j, "omega_angle", s->omega_angle);
    json_close(j, '}');

    if (a->has_elliptic) {
        const nt_elliptic_motion *e = &a->elliptic;
        json_open(j, "torque_free", '{');
        json_str(j, "polhode", nt_polhode_kind_name(e->kind));
        json_num(j, "k2", e->kind == NT_POLHODE_STEADY ? NAN : e->k2);
        /* The period of omega in the body frame (null on the separatrix and in steady spin). */
        json_num(j, "period", e->kind == NT_POLHODE_STEADY ? NAN : e->period);
        json_num(j, "h2", e->h2);
        json_num(j, "two_t", e->two_t);
        json_close(j, '}');
    }

    if (a->has_gg) {
        const nt_gg_analysis *g = &a->gg;
        json_open(j, "gravity_gradient", '{');
        json_num(j, "k1", g->k1);
        json_num(j, "k3", g->k3);
        json_bool(j, "pitch_stable", g->pitch_stable);
        json_bool(j, "roll_yaw_stable", g->roll_yaw_stable);
        json_str(j, "region", nt_gg_region_name(g->region));
        json_num(j, "pitch_period", g->pitch_period);
        json_num(j, "orbital_rate", g->orbital_rate);
        json_bool(j, "enabled", sc->orbit.gravity_gradient);
        json_bool(j, "mean_motion", g->elliptic);
        json_num(j, "orbital_period", g->orbital_rate > 0.0 ? 2.0 * NT_PI / g->orbital_rate : NAN);
        json_vec(j, "moments_lvlh", g->moments);
        json_num(j, "misalignment", g->misalignment);
        json_open(j, "conditions", '{');
        json_bool(j, "k1_gt_k3", g->cond.k1_gt_k3);
        json_bool(j, "k1k3_positive", g->cond.product_positive);
        json_bool(j, "linear_positive", g->cond.linear_positive);
        json_bool(j, "discriminant_positive", g->cond.discriminant_positive);
        json_close(j, '}');
        json_close(j, '}');
    }

    json_int(j, "wheel_count", sc->wheel_count);
    json_open(j, "wheels", '[');
    for (int k = 0; k < sc->wheel_count; k++) {
        const nt_wheel_def *w = &sc->wheels[k];
        json_open(j, NULL, '{');
        json_vec(j, "axis", nt_vec3_normalize(w->axis));
        json_vec(j, "position", w->position);
        json_num(j, "mass", w->mass);
        json_num(j, "axial_inertia", w->axial_inertia);
        json_num(j, "transverse_inertia", w->transverse_inertia);
        json_num(j, "speed", w->speed);
        json_num(j, "momentum", w->axial_inertia * w->speed);
        json_num(j, "static_imbalance", w->static_imbalance);
        json_num(j, "dynamic_imbalance", w->dynamic_imbalance);
        json_close(j, '}');
    }
    json_close(j, ']');
    json_vec(j, "wheel_momentum", a->h_wheels);
    if (a->jitter.present) {
        const nt_jitter_estimate *je = &a->jitter;
        json_open(j, "jitter", '{');
        json_vec(j, "omega_amplitude", je->omega_amplitude);
        json_vec(j, "attitude_amplitude", je->attitude_amplitude);
        json_bool(j, "controlled", je->controlled);
        json_num(j, "step", je->step);
        json_open(j, "wheels", '[');
        for (int k = 0; k < je->wheel_count; k++) {
            const nt_jitter_wheel *w = &je->wheels[k];
            json_open(j, NULL, '{');
            json_num(j, "rate", w->rate);
            json_vec(j, "omega_amplitude", w->total.omega_amplitude);
            json_vec(j, "attitude_amplitude", w->total.attitude_amplitude);
            json_vec(j, "static_omega_amplitude", w->stat.omega_amplitude);
            json_vec(j, "static_attitude_amplitude", w->stat.attitude_amplitude);
            json_vec(j, "dynamic_omega_amplitude", w->dyn.omega_amplitude);
            json_vec(j, "dynamic_attitude_amplitude", w->dyn.attitude_amplitude);
            json_close(j, '}');
        }
        json_close(j, ']');
        json_close(j, '}');
    }
    json_bool(j, "damper", sc->damper.enabled);
    json_bool(j, "rigid_torque_free", a->rigid_torque_free);
    json_open(j, "events", '[');
    for (int k = 0; k < a->events.count; k++) {
        const nt_event *e = &a->events.events[k];
        json_open(j, NULL, '{');
        json_num(j, "t", e->t);
        json_str(j, "kind", nt_event_kind_name(e->kind));
        json_str(j, "text", e->text);
        json_close(j, '}');
    }
    json_close(j, ']');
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

static void text_analysis(const analysis *a)
{
    const nt_scenario *sc = a->sc;
    printf("%s%s%s\n", sc->name, sc->title[0] ? ": " : "", sc->title);
    printf("  %-20s %s\n", "source", sc->file);
    printf("  %-20s %.6g s\n", "duration", sc->duration);

    printf("\nHull\n");
    print_hull(&sc->body);
    print_mat("inertia (hull CM)", a->hull_inertia, "kg m^2");

    printf("\nSystem (hull%s%s, about the system CM)\n", sc->wheel_count ? " + wheels" : "",
           sc->damper.enabled ? " + damper" : "");
    printf("  %-20s %.6g kg\n", "mass", a->mp.mass);
    print_vec("CM from hull CM", a->mp.cm, "m, body frame");
    print_mat("inertia", a->mp.inertia, "kg m^2, body axes");
    print_vec("principal moments", a->mp.principal_moments, "kg m^2, ascending");
    print_mat("principal axes", a->mp.principal_axes, "rows, body frame");

    const nt_spin_analysis *s = &a->spin;
    printf("\nSpin (torque-free closed forms)\n");
    print_vec("omega (t = 0)", a->omega, "rad/s, body frame, inertial rate");
    print_vec("spin axis", s->axis, "body frame");
    printf("  %-20s principal axis %d (%s), %s\n", "", s->axis_index + 1, axis_kind(a),
           nt_vec3_norm(a->omega) > 0.0 ? "the one nearest omega" : "the largest moment's (omega = 0)");
    if (strcmp(axis_kind(a), "intermediate") == 0)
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
               sc->orbit.gravity_gradient ? "" : " [torque disabled in this scenario]");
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

    if (sc->wheel_count > 0) {
        printf("\nWheels\n");
        for (int k = 0; k < sc->wheel_count; k++) {
            const nt_wheel_def *w = &sc->wheels[k];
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
    if (a->jitter.present) {
        const nt_jitter_estimate *je = &a->jitter;
        printf("\nImbalance jitter (closed form, steady state, linearised about the hull at rest%s)\n",
               je->controlled ? " at the target, under the controller" : ", no control");
        print_vec("omega amplitude", je->omega_amplitude, "rad/s, body axes (sum over wheels)");
        print_vec("attitude amplitude", je->attitude_amplitude, "rad, body axes (sum over wheels)");
        for (int k = 0; k < je->wheel_count; k++) {
            const nt_jitter_wheel *w = &je->wheels[k];
            if (sc->wheels[k].static_imbalance == 0.0 && sc->wheels[k].dynamic_imbalance == 0.0)
                continue;
            char label[32];
            snprintf(label, sizeof label, "wheel %d omega", k + 1);
            print_vec(label, w->total.omega_amplitude, "rad/s");
            if (sc->wheels[k].static_imbalance != 0.0 && sc->wheels[k].dynamic_imbalance != 0.0) {
                print_vec("  static", w->stat.omega_amplitude, "rad/s");
                print_vec("  dynamic", w->dyn.omega_amplitude, "rad/s");
            }
            snprintf(label, sizeof label, "wheel %d attitude", k + 1);
            print_vec(label, w->total.attitude_amplitude, "rad");
        }
        if (je->step > 0.0)
            printf("  %-20s about %.3g s (the wheel at %.6g rpm must be resolved: ~%.0f steps per simulated s)\n",
                   "integration step", je->step, je->fastest_rpm, 1.0 / je->step);
    }
    if (sc->damper.enabled)
        printf("\nDamper\n  %-20s %.6g kg m^2, damping %.6g N m s\n", "sphere inertia", sc->damper.inertia,
               sc->damper.damping);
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
    analysis *an = calloc((size_t)(count > 0 ? count : 1), sizeof *an);
    if (!an) {
        free(panes);
        fprintf(stderr, "nutate: out of memory\n");
        return 3;
    }
    for (int p = 0; p < count && rc == 0; p++) {
        rc = analyse(&panes[p], &an[p]);
        nt_error err = { 0 };
        if (rc == 0 && as_json && nt_events_compute(&panes[p], &an[p].events, &err) != NT_OK)
            rc = nt_cli_fail(&err);
    }
    if (rc == 0) {
        if (as_json) {
            json j = { .f = stdout };
            j.first[0] = true;
            if (count == 1) {
                json_open(&j, NULL, '{');
                json_analysis(&j, &an[0]);
                json_close(&j, '}');
            } else {
                /* A composite: its own title and each pane's analysis. */
                json_open(&j, NULL, '{');
                json_str(&j, "title", title);
                json_open(&j, "panes", '[');
                for (int p = 0; p < count; p++) {
                    json_open(&j, NULL, '{');
                    json_analysis(&j, &an[p]);
                    json_close(&j, '}');
                }
                json_close(&j, ']');
                json_close(&j, '}');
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
        if (fflush(stdout) != 0 || ferror(stdout)) {
            fprintf(stderr, "nutate: info: cannot write to standard output\n");
            rc = 3;
        }
    }
    for (int p = 0; p < count; p++)
        nt_event_list_free(&an[p].events);
    free(an);
    free(panes);
    return rc;
}
