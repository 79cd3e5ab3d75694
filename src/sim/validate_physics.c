/* nutate — the physics' validation (nt_physics_validate): what nt_model_create needs to build a
 * model that can exist and can be integrated within the work bound. Messages start with the
 * scenario key at fault, "key: why"; the scenario's validation adds the file and line. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "nutate/massprops.h"
#include "nutate/physics.h"
#include "nutate/sim.h"

static bool positive(double v)
{
    return isfinite(v) && v > 0.0;
}
static bool nonnegative(double v)
{
    return isfinite(v) && v >= 0.0;
}

/* NT_ERR_INPUT with "key: why". */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static nt_result
fail(nt_error *err, const char *key, const char *fmt, ...)
{
    char why[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, sizeof why, fmt, ap);
    va_end(ap);
    return nt_error_set(err, NT_ERR_INPUT, "%s: %s", key, why);
}

static bool finite3(nt_vec3 v)
{
    return isfinite(v.x) && isfinite(v.y) && isfinite(v.z);
}
static bool in_size(double v)
{
    return positive(v) && v <= NT_MAX_SIZE;
}
static bool in_inertia(double v)
{
    return positive(v) && v <= NT_MAX_INERTIA;
}

/* A relaxation rate (1/s) that needs more than the work bound's steps over the duration: an
 * explicit method is stable only for steps below a few time constants. */
static bool too_stiff(const nt_physics_def *p, double rate)
{
    return !(rate * p->duration <= (double)NT_SIM_MAX_STEPS);
}

static nt_result validate_body(const nt_physics_def *p, nt_error *err)
{
    const nt_body_def *b = &p->body;
    if (!positive(b->mass) || b->mass > NT_MAX_MASS)
        return fail(err, "body.mass", "must be a positive mass up to %g kg (got %g)", NT_MAX_MASS, b->mass);
    switch (b->shape) {
    case NT_SHAPE_BOX:
        if (!in_size(b->size.x) || !in_size(b->size.y) || !in_size(b->size.z))
            return fail(err, "body.size", "every side must be positive, up to %g m (got %g %g %g)", NT_MAX_SIZE,
                        b->size.x, b->size.y, b->size.z);
        break;
    case NT_SHAPE_CYLINDER:
    case NT_SHAPE_SHELL:
        if (!in_size(b->length))
            return fail(err, "body.length", "must be positive, up to %g m (got %g)", NT_MAX_SIZE, b->length);
        /* fall through */
    case NT_SHAPE_SPHERE:
        if (!in_size(b->radius))
            return fail(err, "body.radius", "must be positive, up to %g m (got %g)", NT_MAX_SIZE, b->radius);
        break;
    case NT_SHAPE_AUTO:
        if (!b->has_inertia)
            return fail(err, "body.shape", "give a shape (box, cylinder, shell, sphere) or an inertia");
        break;
    }
    if (b->has_inertia) {
        char why[256];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                if (!isfinite(b->inertia.m[i][j]) || fabs(b->inertia.m[i][j]) > NT_MAX_INERTIA)
                    return fail(err, "body.inertia", "every entry must be finite, up to %g kg m^2", NT_MAX_INERTIA);
        if (!nt_inertia_check(b->inertia, why, sizeof why))
            return fail(err, "body.inertia", "a body that cannot exist: %s", why);
    }
    return NT_OK;
}

static nt_result validate_initial(const nt_physics_def *p, nt_error *err)
{
    const nt_initial_def *in = &p->initial;
    if (!finite3(in->omega) || nt_vec3_norm(in->omega) > 1.0e4)
        return fail(err, "initial.omega", "must be finite and below 1e4 rad/s");
    if (in->frame == NT_FRAME_LVLH && !p->orbit.enabled)
        return fail(err, "initial.frame", "lvlh needs an [orbit] section");
    if (in->attitude_target && p->control.law == NT_CONTROL_NONE)
        return fail(err, "initial.attitude", "target needs a controller ([control] law = lyapunov)");
    if (in->omega_steady && !in->attitude_target)
        return fail(err, "initial.omega",
                    "steady is the state the controller holds at its target: give initial.attitude = target too");
    return NT_OK;
}

static nt_result validate_wheels(const nt_physics_def *p, nt_error *err)
{
    char key[64];
    for (int i = 0; i < p->wheel_count; i++) {
        const nt_wheel_def *w = &p->wheels[i];
#define WKEY(k) (snprintf(key, sizeof key, "wheel.%d." k, i + 1), key)
        if (!finite3(w->axis) || nt_vec3_norm(w->axis) < 1e-12)
            return fail(err, WKEY("axis"), "must be a non-zero direction");
        if (!finite3(w->position) || nt_vec3_norm(w->position) > 1.0e3)
            return fail(err, WKEY("position"), "must be finite, within 1000 m of the hull CM");
        if (!nonnegative(w->mass) || w->mass > NT_MAX_MASS)
            return fail(err, WKEY("mass"), "must be >= 0 kg, up to %g (got %g)", NT_MAX_MASS, w->mass);
        if (!in_inertia(w->axial_inertia))
            return fail(err, WKEY("axial_inertia"), "must be positive, up to %g kg m^2 (got %g)", NT_MAX_INERTIA,
                        w->axial_inertia);
        if (!in_inertia(w->transverse_inertia))
            return fail(err, WKEY("transverse_inertia"), "must be positive, up to %g kg m^2 (got %g)", NT_MAX_INERTIA,
                        w->transverse_inertia);
        /* A rotor's principal moments obey the triangle inequality too: axial <= 2 transverse
         * (equality for a flat disc). */
        if (w->axial_inertia > 2.0 * w->transverse_inertia * (1.0 + 1e-9))
            return fail(err, WKEY("axial_inertia"), "a wheel that cannot exist: axial %g > 2 x transverse %g kg m^2",
                        w->axial_inertia, w->transverse_inertia);
        if (!isfinite(w->speed) || fabs(w->speed) > 1.0e5)
            return fail(err, WKEY("speed_rpm"), "must be finite, below about 1e5 rad/s (1e6 rpm)");
        if (!nonnegative(w->max_speed) || w->max_speed > 1.0e5)
            return fail(err, WKEY("max_speed_rpm"), "must be >= 0, below about 1e5 rad/s (1e6 rpm; 0: no rated speed)");
        if (w->max_speed > 0.0 && !(fabs(w->speed) < w->max_speed))
            return fail(err, WKEY("max_speed_rpm"), "%g rpm: the wheel starts at %g rpm, at or above it",
                        w->max_speed / (2.0 * NT_PI / 60.0), w->speed / (2.0 * NT_PI / 60.0));
        if (!nonnegative(w->static_imbalance))
            return fail(err, WKEY("static_imbalance"), "must be >= 0 kg m (got %g)", w->static_imbalance);
        if (w->mass > 0.0 && w->static_imbalance / w->mass > 0.1)
            return fail(err, WKEY("static_imbalance"), "CM offset %g m is larger than a wheel",
                        w->static_imbalance / w->mass);
        if (!nonnegative(w->dynamic_imbalance))
            return fail(err, WKEY("dynamic_imbalance"), "must be >= 0 kg m^2 (got %g)", w->dynamic_imbalance);
        if (w->dynamic_imbalance > 0.5 * w->axial_inertia)
            return fail(err, WKEY("dynamic_imbalance"), "%g kg m^2 is not small against the axial inertia %g",
                        w->dynamic_imbalance, w->axial_inertia);
        if (!isfinite(w->phase))
            return fail(err, WKEY("phase_deg"), "must be finite");
        if (!nonnegative(w->friction))
            return fail(err, WKEY("friction"), "must be >= 0 N m s (got %g)", w->friction);
        /* Friction relaxes the wheel's speed at the rate friction / axial_inertia; an explicit
         * integrator needs a few steps per time constant. */
        if (too_stiff(p, w->friction / w->axial_inertia))
            return fail(err, WKEY("friction"),
                        "friction / axial_inertia = %g /s: a time constant too short to integrate over %g s "
                        "(more than %.0e steps)",
                        w->friction / w->axial_inertia, p->duration, (double)NT_SIM_MAX_STEPS);
        if (!isfinite(w->motor_torque) || fabs(w->motor_torque) > 1.0e6)
            return fail(err, WKEY("motor_torque"), "must be finite, up to 1e6 N m in size");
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
static nt_result validate_wheel_imbalance(const nt_physics_def *p, nt_error *err)
{
    char key[64];
    for (int i = 0; i < p->wheel_count; i++) {
        const nt_wheel_def *w = &p->wheels[i];
        if (w->dynamic_imbalance != 0.0) {
            double it = w->transverse_inertia, ia = w->axial_inertia, d = w->dynamic_imbalance;
            nt_mat3 j = { { { it, 0.0, d }, { 0.0, it, 0.0 }, { d, 0.0, ia } } };
            char why[256];
            if (!nt_inertia_check(j, why, sizeof why)) {
                snprintf(key, sizeof key, "wheel.%d.dynamic_imbalance", i + 1);
                return fail(err, key, "makes the wheel's inertia [[%g 0 %g] [0 %g 0] [%g 0 %g]] kg m^2 impossible: %s",
                            it, d, it, d, ia, why);
            }
        }
        if (w->static_imbalance != 0.0) {
            snprintf(key, sizeof key, "wheel.%d.static_imbalance", i + 1);
            if (!(w->mass > 0.0))
                return fail(err, key, "an offset CM needs a wheel mass > 0 (wheel.%d.mass is %g)", i + 1, w->mass);
            double sigma = w->static_imbalance / w->mass, radius = sqrt(2.0 * w->axial_inertia / w->mass);
            if (sigma >= radius)
                return fail(err, key,
                            "puts the wheel's CM %g m off its axis, outside the wheel (radius about %g m, "
                            "the solid disc with its mass and axial inertia)",
                            sigma, radius);
        }
    }
    return NT_OK;
}

static nt_result validate_models(const nt_physics_def *p, nt_error *err)
{
    if (p->damper.enabled) {
        const nt_damper_def *d = &p->damper;
        if (!in_inertia(d->inertia))
            return fail(err, "damper.inertia", "must be positive, up to %g kg m^2 (got %g)", NT_MAX_INERTIA,
                        d->inertia);
        if (!nonnegative(d->damping))
            return fail(err, "damper.damping", "must be >= 0 N m s (got %g)", d->damping);
        /* The sphere's slip decays at damping / inertia (faster still with the hull's share):
         * blame the inertia when it is the one out of scale with the hull. */
        double rate = d->damping / d->inertia;
        if (too_stiff(p, rate)) {
            nt_mass_props mp;
            nt_system_mass_props(p, &mp);
            bool tiny = d->inertia < 1e-6 * mp.principal_moments.x;
            return fail(err, tiny ? "damper.inertia" : "damper.damping",
                        "damping / inertia = %g /s: a time constant too short to integrate over %g s (more than "
                        "%.0e steps): %s",
                        rate, p->duration, (double)NT_SIM_MAX_STEPS,
                        tiny ? "raise damper.inertia" : "lower damper.damping");
        }
    }
    if (p->control.law == NT_CONTROL_LYAPUNOV) {
        if (p->control.target_frame == NT_FRAME_LVLH && !p->orbit.enabled)
            return fail(err, "control.target_frame", "lvlh needs an [orbit] section");
        if (!positive(p->control.k_omega))
            return fail(err, "control.k_omega", "must be positive, N m s (got %g)", p->control.k_omega);
        if (!nonnegative(p->control.k_q))
            return fail(err, "control.k_q", "must be >= 0 N m (got %g)", p->control.k_q);
        /* The rate loop closes at about k_omega / the smallest moment. */
        nt_mass_props mp;
        nt_system_mass_props(p, &mp);
        if (too_stiff(p, p->control.k_omega / mp.principal_moments.x))
            return fail(err, "control.k_omega",
                        "%g N m s closes the rate loop in %g s: too fast to integrate over %g s (more than %.0e steps)",
                        p->control.k_omega, mp.principal_moments.x / p->control.k_omega, p->duration,
                        (double)NT_SIM_MAX_STEPS);
        if (too_stiff(p, sqrt(p->control.k_q / mp.principal_moments.x)))
            return fail(err, "control.k_q", "%g N m: an attitude loop too fast to integrate over %g s", p->control.k_q,
                        p->duration);
        /* The wheels must be able to make a torque about every axis. */
        nt_mat3 gram = nt_mat3_zero();
        for (int i = 0; i < p->wheel_count; i++) {
            nt_vec3 e = nt_vec3_normalize(p->wheels[i].axis);
            gram = nt_mat3_add(gram, nt_mat3_outer(e, e));
        }
        if (p->wheel_count < 3 || fabs(nt_mat3_det(gram)) < 1e-6)
            return fail(err, "control.law", "lyapunov needs wheels whose axes span all three directions (%d wheel%s)",
                        p->wheel_count, p->wheel_count == 1 ? "" : "s");
    }
    if (p->orbit.enabled) {
        const nt_orbit_def *o = &p->orbit;
        /* (a scenario file that gave orbit.altitude is told so: nt_scenario_validate) */
        if (!positive(o->radius) || o->radius < 1.0e3)
            return fail(err, "orbit.radius", "the orbit radius must be at least 1 km (got %g m)", o->radius);
        if (!positive(o->mu))
            return fail(err, "orbit.mu", "must be positive, m^3/s^2 (got %g)", o->mu);
        if (!(o->eccentricity >= 0.0 && o->eccentricity < 1.0))
            return fail(err, "orbit.eccentricity", "must be in [0, 1): closed orbits only (got %g)", o->eccentricity);
        if (!isfinite(o->inclination))
            return fail(err, "orbit.inclination_deg", "must be finite");
    }
    return NT_OK;
}

static nt_result validate_integrator(const nt_physics_def *p, nt_error *err)
{
    const nt_integrator_def *in = &p->integrator;
    /* 0 is the model kind's tolerance (nt_model_integrator; a file or --set that writes 0 is
     * refused by nt_scenario_validate) */
    if (in->rtol != 0.0) {
        if (!(in->rtol > 0.0 && in->rtol < 1.0))
            return fail(err, "integrator.rtol", "must be in (0, 1) (got %g)", in->rtol);
        if (in->rtol < 1e-15)
            return fail(err, "integrator.rtol", "%g is below double precision (use >= 1e-15)", in->rtol);
    }
    if (in->atol != 0.0) {
        if (!positive(in->atol))
            return fail(err, "integrator.atol", "must be positive (got %g)", in->atol);
        if (!(in->atol >= 1e-30))
            return fail(err, "integrator.atol", "%g is below any state's scale (use >= 1e-30)", in->atol);
    }
    if (in->method != NT_METHOD_RK4 && in->method != NT_METHOD_DOPRI5 && in->method != NT_METHOD_DOP853)
        return fail(err, "integrator.method", "unknown method %d", (int)in->method);
    if (!nonnegative(in->step))
        return fail(err, "integrator.step", "must be >= 0 s (got %g)", in->step);
    if (in->method == NT_METHOD_RK4 && !positive(in->step))
        return fail(err, "integrator.step", "rk4 needs a positive fixed step, s");
    /* rk4's step, or an adaptive method's largest: the run takes at least duration / step steps. */
    if (in->step > 0.0 && !(p->duration / in->step <= (double)NT_SIM_MAX_STEPS))
        return fail(err, "integrator.step", "%g s makes %.3g steps over %g s, more than the limit of %.0e", in->step,
                    p->duration / in->step, p->duration, (double)NT_SIM_MAX_STEPS);
    return NT_OK;
}

/* What the model inverts (src/sim/gyrostat.c): the system's inertia without the damper
 * sphere's and without the wheels' axial moments. It must be positive definite with a finite
 * inverse, else the model cannot be built. */
static nt_result validate_effective_inertia(const nt_physics_def *p, const nt_mass_props *mp, nt_error *err)
{
    nt_mat3 j = mp->inertia;
    if (p->damper.enabled)
        for (int i = 0; i < 3; i++)
            j.m[i][i] -= p->damper.inertia;
    const char *key = p->damper.enabled ? "damper.inertia" : NULL;
    char wkey[64];
    double biggest = 0.0;
    for (int k = 0; k < p->wheel_count; k++) {
        nt_vec3 a = nt_vec3_normalize(p->wheels[k].axis);
        j = nt_mat3_add(j, nt_mat3_scale(nt_mat3_outer(a, a), -p->wheels[k].axial_inertia));
        if (p->wheels[k].axial_inertia > biggest) {
            biggest = p->wheels[k].axial_inertia;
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
        key = p->body.has_inertia ? "body.inertia" : "body.mass";
    return fail(err, key,
                "the hull's inertia without the %s is not positive definite (smallest system moment %g kg m^2): "
                "the wheels and the damper must fit inside the hull",
                p->damper.enabled && p->wheel_count ? "damper's and the wheels' moments"
                : p->damper.enabled                 ? "damper's moment"
                                                    : "wheels' axial moments",
                mp->principal_moments.x);
}

nt_result nt_physics_validate(const nt_physics_def *p, nt_error *err)
{
    if (!p)
        return nt_error_set(err, NT_ERR_INPUT, "physics: none given (NULL)");
    if (!positive(p->duration) || p->duration > NT_MAX_DURATION)
        return fail(err, "scenario.duration", "must be in (0, %g] s (got %g)", NT_MAX_DURATION, p->duration);
    nt_result r;
    if (p->wheel_count < 0 || p->wheel_count > NT_MAX_WHEELS)
        return fail(err, "wheel", "%d wheels: 0 to %d", p->wheel_count, NT_MAX_WHEELS);
    if ((r = validate_body(p, err)) != NT_OK)
        return r;
    if ((r = validate_initial(p, err)) != NT_OK)
        return r;
    if ((r = validate_wheels(p, err)) != NT_OK)
        return r;
    if ((r = validate_wheel_imbalance(p, err)) != NT_OK)
        return r;
    if ((r = validate_models(p, err)) != NT_OK)
        return r;
    if ((r = validate_integrator(p, err)) != NT_OK)
        return r;
    /* Last, the whole system: the shape's own inertia (when no tensor was given) and the sum
     * of hull, wheels and damper must be a body that can exist. */
    char why[160];
    nt_mass_props mp;
    nt_system_mass_props(p, &mp);
    if (!nt_inertia_check(mp.inertia, why, sizeof why))
        return fail(err, p->body.has_inertia ? "body.inertia" : "body.shape",
                    "the whole system's inertia is impossible: %s", why);
    return validate_effective_inertia(p, &mp, err);
}
