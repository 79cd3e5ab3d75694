/* nutate — the validation pass: a parsed scenario is checked for physical sense before anything
 * runs. Every message names where the offending key was set: "file:line: key: why". */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "keys.h"
#include "nutate/massprops.h"
#include "nutate/plot_panels.h"
#include "nutate/scenario.h"
#include "nutate/sim.h"

/* Physical ranges (docs/scenario.md, "Limits"): far beyond any spacecraft, yet small enough
 * that products like mass x size^2 and the inertia's determinant stay finite in double. */
#define MAX_DURATION 1.0e7 /* s: about four months of simulated time; beyond that, a typo */
#define MAX_MASS 1.0e9     /* kg: the ISS is 4.2e5 kg */
#define MAX_SIZE 1.0e4     /* m: sides, radii, lengths, offsets */
#define MAX_INERTIA 1.0e15 /* kg m^2: any entry of a tensor, any wheel's or damper's moment */

static nt_result fail(const nt_scenario *sc, nt_error *err, const char *key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

static nt_result fail(const nt_scenario *sc, nt_error *err, const char *key, const char *fmt, ...)
{
    char why[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, sizeof why, fmt, ap);
    va_end(ap);
    bool set = false;
    int line = 0;
    for (int i = 0; i < sc->key_count; i++) {
        if (strcmp(sc->keys[i].key, key) == 0) {
            set = true;
            line = sc->keys[i].line;
        }
    }
    if (set && line > 0)
        return nt_error_set(err, NT_ERR_INPUT, "%s:%d: %s: %s", sc->file, line, key, why);
    if (set)
        return nt_error_set(err, NT_ERR_INPUT, "--set: %s: %s", key, why);
    return nt_error_set(err, NT_ERR_INPUT, "%s: %s: %s", sc->file, key, why);
}

static bool positive(double v) { return isfinite(v) && v > 0.0; }
static bool nonnegative(double v) { return isfinite(v) && v >= 0.0; }
static bool finite3(nt_vec3 v) { return isfinite(v.x) && isfinite(v.y) && isfinite(v.z); }
static bool in_size(double v) { return positive(v) && v <= MAX_SIZE; }
static bool in_inertia(double v) { return positive(v) && v <= MAX_INERTIA; }

/* A relaxation rate (1/s) that needs more than the work bound's steps over the duration: an
 * explicit method is stable only for steps below a few time constants. */
static bool too_stiff(const nt_scenario *sc, double rate)
{
    return !(rate * sc->duration <= (double)NT_SIM_MAX_STEPS);
}

static nt_result validate_captions(const nt_scenario *sc, nt_error *err)
{
    char key[NT_NAME_MAX];
    for (int i = 0; i < sc->caption_count; i++) {
        const nt_caption_def *c = &sc->captions[i];
        if (!sc->caption_defined[i]) {
            snprintf(key, sizeof key, "caption.%d", i + 1);
            return fail(sc, err, key, "missing: captions are numbered 1, 2, ... without gaps (caption.%d exists)",
                        sc->caption_count);
        }
        snprintf(key, sizeof key, "caption.%d.t", i + 1);
        bool has_t = false;
        for (int k = 0; k < sc->key_count; k++)
            has_t = has_t || strcmp(sc->keys[k].key, key) == 0;
        if (!has_t)
            return fail(sc, err, key, "missing: each caption needs t (s) and text");
        if (!(c->t >= 0.0 && c->t <= sc->duration))
            return fail(sc, err, key, "must be within the run, 0..%g s (got %g)", sc->duration, c->t);
        snprintf(key, sizeof key, "caption.%d.text", i + 1);
        if (!c->text[0])
            return fail(sc, err, key, "must not be empty");
        char why[128];
        if (!nt_key_text_ok(c->text, why, sizeof why))
            return fail(sc, err, key, "%s", why);
    }
    return NT_OK;
}

static nt_result validate_body(const nt_scenario *sc, nt_error *err)
{
    const nt_body_def *b = &sc->body;
    if (!positive(b->mass) || b->mass > MAX_MASS)
        return fail(sc, err, "body.mass", "must be a positive mass up to %g kg (got %g)", MAX_MASS, b->mass);
    switch (b->shape) {
    case NT_SHAPE_BOX:
        if (!in_size(b->size.x) || !in_size(b->size.y) || !in_size(b->size.z))
            return fail(sc, err, "body.size", "every side must be positive, up to %g m (got %g %g %g)", MAX_SIZE,
                        b->size.x, b->size.y, b->size.z);
        break;
    case NT_SHAPE_CYLINDER:
    case NT_SHAPE_SHELL:
        if (!in_size(b->length))
            return fail(sc, err, "body.length", "must be positive, up to %g m (got %g)", MAX_SIZE, b->length);
        /* fall through */
    case NT_SHAPE_SPHERE:
        if (!in_size(b->radius))
            return fail(sc, err, "body.radius", "must be positive, up to %g m (got %g)", MAX_SIZE, b->radius);
        break;
    case NT_SHAPE_AUTO:
        if (!b->has_inertia)
            return fail(sc, err, "body.shape", "give a shape (box, cylinder, shell, sphere) or an inertia");
        break;
    }
    if (b->has_inertia) {
        char why[256];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                if (!isfinite(b->inertia.m[i][j]) || fabs(b->inertia.m[i][j]) > MAX_INERTIA)
                    return fail(sc, err, "body.inertia", "every entry must be finite, up to %g kg m^2", MAX_INERTIA);
        if (!nt_inertia_check(b->inertia, why, sizeof why))
            return fail(sc, err, "body.inertia", "a body that cannot exist: %s", why);
    }
    return NT_OK;
}

static nt_result validate_initial(const nt_scenario *sc, nt_error *err)
{
    const nt_initial_def *in = &sc->initial;
    if (!finite3(in->omega) || nt_vec3_norm(in->omega) > 1.0e4)
        return fail(sc, err, "initial.omega", "must be finite and below 1e4 rad/s");
    if (in->frame == NT_FRAME_LVLH && !sc->orbit.enabled)
        return fail(sc, err, "initial.frame", "lvlh needs an [orbit] section");
    return NT_OK;
}

static nt_result validate_wheels(const nt_scenario *sc, nt_error *err)
{
    char key[NT_NAME_MAX];
    for (int i = 0; i < sc->wheel_count; i++) {
        const nt_wheel_def *w = &sc->wheels[i];
        if (!sc->wheel_defined[i]) {
            snprintf(key, sizeof key, "wheel.%d", i + 1);
            return fail(sc, err, key, "missing: wheels are numbered 1, 2, ... without gaps (wheel.%d exists)",
                        sc->wheel_count);
        }
#define WKEY(k) (snprintf(key, sizeof key, "wheel.%d." k, i + 1), key)
        if (!finite3(w->axis) || nt_vec3_norm(w->axis) < 1e-12)
            return fail(sc, err, WKEY("axis"), "must be a non-zero direction");
        if (!finite3(w->position) || nt_vec3_norm(w->position) > 1.0e3)
            return fail(sc, err, WKEY("position"), "must be finite, within 1000 m of the hull CM");
        if (!nonnegative(w->mass) || w->mass > MAX_MASS)
            return fail(sc, err, WKEY("mass"), "must be >= 0 kg, up to %g (got %g)", MAX_MASS, w->mass);
        if (!in_inertia(w->axial_inertia))
            return fail(sc, err, WKEY("axial_inertia"), "must be positive, up to %g kg m^2 (got %g)", MAX_INERTIA,
                        w->axial_inertia);
        if (!in_inertia(w->transverse_inertia))
            return fail(sc, err, WKEY("transverse_inertia"), "must be positive, up to %g kg m^2 (got %g)",
                        MAX_INERTIA, w->transverse_inertia);
        /* A rotor's principal moments obey the triangle inequality too: axial <= 2 transverse
         * (equality for a flat disc). */
        if (w->axial_inertia > 2.0 * w->transverse_inertia * (1.0 + 1e-9))
            return fail(sc, err, WKEY("axial_inertia"),
                        "a wheel that cannot exist: axial %g > 2 x transverse %g kg m^2", w->axial_inertia,
                        w->transverse_inertia);
        if (!isfinite(w->speed) || fabs(w->speed) > 1.0e5)
            return fail(sc, err, WKEY("speed_rpm"), "must be finite and below about 1e6 rpm");
        if (!nonnegative(w->max_speed) || w->max_speed > 1.0e5)
            return fail(sc, err, WKEY("max_speed_rpm"), "must be >= 0 and below about 1e6 rpm (0: no rated speed)");
        if (w->max_speed > 0.0 && !(fabs(w->speed) < w->max_speed))
            return fail(sc, err, WKEY("max_speed_rpm"), "%g rpm: the wheel starts at %g rpm, at or above it",
                        w->max_speed / (2.0 * NT_PI / 60.0), w->speed / (2.0 * NT_PI / 60.0));
        if (!nonnegative(w->static_imbalance))
            return fail(sc, err, WKEY("static_imbalance"), "must be >= 0 kg m (got %g)", w->static_imbalance);
        if (w->mass > 0.0 && w->static_imbalance / w->mass > 0.1)
            return fail(sc, err, WKEY("static_imbalance"), "CM offset %g m is larger than a wheel",
                        w->static_imbalance / w->mass);
        if (!nonnegative(w->dynamic_imbalance))
            return fail(sc, err, WKEY("dynamic_imbalance"), "must be >= 0 kg m^2 (got %g)", w->dynamic_imbalance);
        if (w->dynamic_imbalance > 0.5 * w->axial_inertia)
            return fail(sc, err, WKEY("dynamic_imbalance"), "%g kg m^2 is not small against the axial inertia %g",
                        w->dynamic_imbalance, w->axial_inertia);
        if (!isfinite(w->phase))
            return fail(sc, err, WKEY("phase_deg"), "must be finite");
        if (!nonnegative(w->friction))
            return fail(sc, err, WKEY("friction"), "must be >= 0 N m s (got %g)", w->friction);
        /* Friction relaxes the wheel's speed at the rate friction / axial_inertia; an explicit
         * integrator needs a few steps per time constant. */
        if (too_stiff(sc, w->friction / w->axial_inertia))
            return fail(sc, err, WKEY("friction"),
                        "friction / axial_inertia = %g /s: a time constant too short to integrate over %g s "
                        "(more than %.0e steps)",
                        w->friction / w->axial_inertia, sc->duration, (double)NT_SIM_MAX_STEPS);
        if (!isfinite(w->motor_torque) || fabs(w->motor_torque) > 1.0e6)
            return fail(sc, err, WKEY("motor_torque"), "must be finite, up to 1e6 N m in size");
#undef WKEY
    }
    return NT_OK;
}

/* The imbalances must leave a wheel that can exist (src/sim/imbalanced.c uses them as such).
 * Dynamic: the wheel-frame tensor [[It 0 d] [0 It 0] [d 0 Ia]] must be positive definite
 * (d² < It Ia) and obey the triangle inequality, as any body's. Static: the CM offset sigma =
 * static_imbalance / mass must lie inside the wheel; the wheel's radius is taken as that of the
 * solid disc with its mass and axial moment, sqrt(2 Ia / m), the largest a disc of that
 * inertia needs (a ring's is sqrt(Ia / m)); an offset mass needs a mass. */
static nt_result validate_wheel_imbalance(const nt_scenario *sc, nt_error *err)
{
    char key[64];
    for (int i = 0; i < sc->wheel_count; i++) {
        const nt_wheel_def *w = &sc->wheels[i];
        if (w->dynamic_imbalance != 0.0) {
            double it = w->transverse_inertia, ia = w->axial_inertia, d = w->dynamic_imbalance;
            nt_mat3 j = { { { it, 0.0, d }, { 0.0, it, 0.0 }, { d, 0.0, ia } } };
            char why[256];
            if (!nt_inertia_check(j, why, sizeof why)) {
                snprintf(key, sizeof key, "wheel.%d.dynamic_imbalance", i + 1);
                return fail(sc, err, key, "makes the wheel's inertia [[%g 0 %g] [0 %g 0] [%g 0 %g]] kg m^2 impossible: %s",
                            it, d, it, d, ia, why);
            }
        }
        if (w->static_imbalance != 0.0) {
            snprintf(key, sizeof key, "wheel.%d.static_imbalance", i + 1);
            if (!(w->mass > 0.0))
                return fail(sc, err, key, "an offset CM needs a wheel mass > 0 (wheel.%d.mass is %g)", i + 1, w->mass);
            double sigma = w->static_imbalance / w->mass, radius = sqrt(2.0 * w->axial_inertia / w->mass);
            if (sigma >= radius)
                return fail(sc, err, key,
                            "puts the wheel's CM %g m off its axis, outside the wheel (radius about %g m, "
                            "the solid disc with its mass and axial inertia)", sigma, radius);
        }
    }
    return NT_OK;
}

static nt_result validate_models(const nt_scenario *sc, nt_error *err)
{
    if (sc->damper.enabled) {
        const nt_damper_def *d = &sc->damper;
        if (!in_inertia(d->inertia))
            return fail(sc, err, "damper.inertia", "must be positive, up to %g kg m^2 (got %g)", MAX_INERTIA,
                        d->inertia);
        if (!nonnegative(d->damping))
            return fail(sc, err, "damper.damping", "must be >= 0 N m s (got %g)", d->damping);
        /* The sphere's slip decays at damping / inertia (faster still with the hull's share):
         * blame the inertia when it is the one out of scale with the hull. */
        double rate = d->damping / d->inertia;
        if (too_stiff(sc, rate)) {
            nt_mass_props mp;
            nt_system_mass_props(sc, &mp);
            bool tiny = d->inertia < 1e-6 * mp.principal_moments.x;
            return fail(sc, err, tiny ? "damper.inertia" : "damper.damping",
                        "damping / inertia = %g /s: a time constant too short to integrate over %g s (more than "
                        "%.0e steps): %s",
                        rate, sc->duration, (double)NT_SIM_MAX_STEPS,
                        tiny ? "raise damper.inertia" : "lower damper.damping");
        }
    }
    if (sc->control.law == NT_CONTROL_LYAPUNOV) {
        if (!positive(sc->control.k_omega))
            return fail(sc, err, "control.k_omega", "must be positive, N m s (got %g)", sc->control.k_omega);
        if (!nonnegative(sc->control.k_q))
            return fail(sc, err, "control.k_q", "must be >= 0 N m (got %g)", sc->control.k_q);
        /* The rate loop closes at about k_omega / the smallest moment. */
        nt_mass_props mp;
        nt_system_mass_props(sc, &mp);
        if (too_stiff(sc, sc->control.k_omega / mp.principal_moments.x))
            return fail(sc, err, "control.k_omega",
                        "%g N m s closes the rate loop in %g s: too fast to integrate over %g s (more than %.0e steps)",
                        sc->control.k_omega, mp.principal_moments.x / sc->control.k_omega, sc->duration,
                        (double)NT_SIM_MAX_STEPS);
        if (too_stiff(sc, sqrt(sc->control.k_q / mp.principal_moments.x)))
            return fail(sc, err, "control.k_q", "%g N m: an attitude loop too fast to integrate over %g s",
                        sc->control.k_q, sc->duration);
        /* The wheels must be able to make a torque about every axis. */
        nt_mat3 gram = nt_mat3_zero();
        for (int i = 0; i < sc->wheel_count; i++) {
            nt_vec3 e = nt_vec3_normalize(sc->wheels[i].axis);
            gram = nt_mat3_add(gram, nt_mat3_outer(e, e));
        }
        if (sc->wheel_count < 3 || fabs(nt_mat3_det(gram)) < 1e-6)
            return fail(sc, err, "control.law", "lyapunov needs wheels whose axes span all three directions (%d wheel%s)",
                        sc->wheel_count, sc->wheel_count == 1 ? "" : "s");
    }
    if (sc->orbit.enabled) {
        const nt_orbit_def *o = &sc->orbit;
        bool by_altitude = false;
        for (int i = 0; i < sc->key_count; i++) {
            if (strcmp(sc->keys[i].key, "orbit.altitude") == 0)
                by_altitude = true;
            if (strcmp(sc->keys[i].key, "orbit.radius") == 0)
                by_altitude = false;
        }
        const char *rkey = by_altitude ? "orbit.altitude" : "orbit.radius";
        if (!positive(o->radius) || o->radius < 1.0e3)
            return fail(sc, err, rkey, "the orbit radius must be at least 1 km (got %g m)", o->radius);
        if (!positive(o->mu))
            return fail(sc, err, "orbit.mu", "must be positive, m^3/s^2 (got %g)", o->mu);
        if (!(o->eccentricity >= 0.0 && o->eccentricity < 1.0))
            return fail(sc, err, "orbit.eccentricity", "must be in [0, 1): closed orbits only (got %g)", o->eccentricity);
        if (!isfinite(o->inclination))
            return fail(sc, err, "orbit.inclination_deg", "must be finite");
    }
    return NT_OK;
}

static nt_result validate_integrator(const nt_scenario *sc, nt_error *err)
{
    const nt_integrator_def *in = &sc->integrator;
    if (!(in->rtol > 0.0 && in->rtol < 1.0))
        return fail(sc, err, "integrator.rtol", "must be in (0, 1) (got %g)", in->rtol);
    if (in->rtol < 1e-15)
        return fail(sc, err, "integrator.rtol", "%g is below double precision (use >= 1e-15)", in->rtol);
    if (!positive(in->atol))
        return fail(sc, err, "integrator.atol", "must be positive (got %g)", in->atol);
    if (!(in->atol >= 1e-30))
        return fail(sc, err, "integrator.atol", "%g is below any state's scale (use >= 1e-30)", in->atol);
    if (!nonnegative(in->step))
        return fail(sc, err, "integrator.step", "must be >= 0 s (got %g)", in->step);
    if (in->method == NT_METHOD_RK4 && !positive(in->step))
        return fail(sc, err, "integrator.step", "rk4 needs a positive fixed step, s");
    /* rk4's step, or an adaptive method's largest: the run takes at least duration / step steps. */
    if (in->step > 0.0 && !(sc->duration / in->step <= (double)NT_SIM_MAX_STEPS))
        return fail(sc, err, "integrator.step", "%g s makes %.3g steps over %g s, more than the limit of %.0e",
                    in->step, sc->duration / in->step, sc->duration, (double)NT_SIM_MAX_STEPS);
    return NT_OK;
}

static nt_result validate_view(const nt_scenario *sc, nt_error *err)
{
    const nt_view_def *v = &sc->view;
    if (!nonnegative(v->trace_seconds))
        return fail(sc, err, "view.trace_seconds", "must be >= 0 s");
    if (!nonnegative(v->camera_distance))
        return fail(sc, err, "view.camera_distance", "must be >= 0 m (0: automatic)");
    if (!isfinite(v->azimuth))
        return fail(sc, err, "view.azimuth_deg", "must be finite");
    if (!(fabs(v->elevation) <= NT_PI / 2.0))
        return fail(sc, err, "view.elevation_deg", "must be within -90..90");
    if (!nonnegative(v->time_scale) || v->time_scale > 1.0e7)
        return fail(sc, err, "view.time_scale", "must be >= 0 simulated s per video s (0: automatic)");
    if (!(v->magnify > 0.0) || v->magnify > 1.0e9)
        return fail(sc, err, "view.magnify", "must be a factor in (0, 1e9] (1: the motion as it is)");
    /* The deviation is measured from the controller's target: without one there is no nominal
     * attitude to magnify about (a free body's turn is the motion itself). */
    if (v->magnify != 1.0 && sc->control.law == NT_CONTROL_NONE)
        return fail(sc, err, "view.magnify", "needs [control] (the deviation drawn magnified is from its target attitude)");
    if ((v->camera == NT_VIEW_CAMERA_LVLH || v->camera == NT_VIEW_CAMERA_ORBIT) && !sc->orbit.enabled)
        return fail(sc, err, "view.camera", "lvlh and orbit need an [orbit] section");
    return NT_OK;
}

/* What the model inverts (src/sim/gyrostat.c): the system's inertia without the damper
 * sphere's and without the wheels' axial moments. It must be positive definite with a finite
 * inverse, else the model cannot be built. */
static nt_result validate_effective_inertia(const nt_scenario *sc, const nt_mass_props *mp, nt_error *err)
{
    nt_mat3 j = mp->inertia;
    if (sc->damper.enabled)
        for (int i = 0; i < 3; i++)
            j.m[i][i] -= sc->damper.inertia;
    const char *key = sc->damper.enabled ? "damper.inertia" : NULL;
    char wkey[NT_NAME_MAX];
    double biggest = 0.0;
    for (int k = 0; k < sc->wheel_count; k++) {
        nt_vec3 a = nt_vec3_normalize(sc->wheels[k].axis);
        j = nt_mat3_add(j, nt_mat3_scale(nt_mat3_outer(a, a), -sc->wheels[k].axial_inertia));
        if (sc->wheels[k].axial_inertia > biggest) {
            biggest = sc->wheels[k].axial_inertia;
            snprintf(wkey, sizeof wkey, "wheel.%d.axial_inertia", k + 1);
            key = wkey;
        }
    }
    nt_vec3 mom;
    nt_mat3 inv;
    bool ok = true;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            ok = ok && isfinite(j.m[r][c]);
    if (ok) {
        nt_inertia_principal(j, &mom, NULL);
        ok = mom.x > 0.0 && nt_mat3_inverse(j, &inv);
        for (int r = 0; ok && r < 3; r++)
            for (int c = 0; c < 3; c++)
                ok = ok && isfinite(inv.m[r][c]);
        nt_mat3 back; /* nt_model_create inverts the inverse too, as its own check */
        ok = ok && nt_mat3_inverse(inv, &back);
    }
    if (ok)
        return NT_OK;
    if (!key)
        key = sc->body.has_inertia ? "body.inertia" : "body.mass";
    return fail(sc, err, key,
                "the hull's inertia without the %s is not positive definite (smallest system moment %g kg m^2): "
                "the wheels and the damper must fit inside the hull",
                sc->damper.enabled && sc->wheel_count ? "damper's and the wheels' moments"
                : sc->damper.enabled                  ? "damper's moment"
                                                      : "wheels' axial moments",
                mp->principal_moments.x);
}

nt_result nt_scenario_validate(const nt_scenario *sc, nt_error *err)
{
    char why[160];
    if (!nt_key_text_ok(sc->title, why, sizeof why))
        return fail(sc, err, "scenario.title", "%s", why);
    if (!nt_key_text_ok(sc->description, why, sizeof why))
        return fail(sc, err, "scenario.description", "%s", why);
    if (!positive(sc->duration) || sc->duration > MAX_DURATION)
        return fail(sc, err, "scenario.duration", "must be in (0, %g] s (got %g)", MAX_DURATION, sc->duration);
    if (sc->pane_count > 0)
        return NT_OK; /* a composite: its panes are validated when they are loaded */
    nt_result r;
    if ((r = validate_body(sc, err)) != NT_OK)
        return r;
    if ((r = validate_initial(sc, err)) != NT_OK)
        return r;
    if ((r = validate_wheels(sc, err)) != NT_OK)
        return r;
    if ((r = validate_wheel_imbalance(sc, err)) != NT_OK)
        return r;
    if ((r = validate_models(sc, err)) != NT_OK)
        return r;
    if ((r = validate_integrator(sc, err)) != NT_OK)
        return r;
    if ((r = validate_view(sc, err)) != NT_OK)
        return r;
    if ((r = validate_captions(sc, err)) != NT_OK)
        return r;
    for (int i = 0; i < sc->view.plot_count; i++)
        if (!nt_plot_kind_applies((nt_plot_kind)sc->view.plots[i], sc))
            return fail(sc, err, "view.plots", "%s needs %s", nt_plot_kind_name((nt_plot_kind)sc->view.plots[i]),
                        sc->view.plots[i] == NT_PLOT_WHEELS || sc->view.plots[i] == NT_PLOT_JITTER ? "wheels"
                        : sc->view.plots[i] == NT_PLOT_ATTITUDE_JITTER ? "an imbalanced wheel" : "an [orbit]");
    /* Last, the whole system: the shape's own inertia (when no tensor was given) and the sum
     * of hull, wheels and damper must be a body that can exist. */
    nt_mass_props mp;
    nt_system_mass_props(sc, &mp);
    if (!nt_inertia_check(mp.inertia, why, sizeof why))
        return fail(sc, err, sc->body.has_inertia ? "body.inertia" : "body.shape",
                    "the whole system's inertia is impossible: %s", why);
    return validate_effective_inertia(sc, &mp, err);
}

const char *nt_shape_name(nt_shape s)
{
    switch (s) {
    case NT_SHAPE_BOX: return "box";
    case NT_SHAPE_CYLINDER: return "cylinder";
    case NT_SHAPE_SHELL: return "shell";
    case NT_SHAPE_SPHERE: return "sphere";
    case NT_SHAPE_AUTO: return "auto";
    }
    return "unknown";
}

const char *nt_method_name(nt_method m)
{
    switch (m) {
    case NT_METHOD_RK4: return "rk4";
    case NT_METHOD_DOPRI5: return "dopri5";
    case NT_METHOD_DOP853: return "dop853";
    }
    return "unknown";
}
