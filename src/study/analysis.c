/* nutate — a scenario's analysis for `info` (see nutate/analysis.h). */
#include "nutate/analysis.h"

#include <math.h>
#include <string.h>

#include "nutate/attitude.h"
#include "nutate/sim.h"

#define DEG (180.0 / NT_PI)

nt_result nt_analysis_flown_state(const nt_scenario *sc, nt_vec3 *omega, nt_quat *body_to_lvlh, nt_error *err)
{
    nt_error scratch = { 0 }; /* err may be NULL: a message for this function to read back */
    if (!err)
        err = &scratch;
    if (!sc || !omega || !body_to_lvlh)
        return nt_error_set(err, NT_ERR_INPUT, "nt_analysis_flown_state: %s is NULL",
                            !sc      ? "sc"
                            : !omega ? "omega"
                                     : "body_to_lvlh");
    *omega = sc->physics.initial.omega;
    *body_to_lvlh = nt_quat_identity();
    if (!sc->physics.orbit.enabled && !sc->physics.initial.omega_steady && !sc->physics.initial.attitude_target)
        return NT_OK;
    nt_model *model = NULL;
    nt_sim *sim = NULL;
    nt_sample s;
    if (nt_model_create(&sc->physics, &model, err) != NT_OK || nt_sim_create(model, &sim, err) != NT_OK ||
        nt_sim_advance(sim, 0.0, &s, err) != NT_OK) {
        nt_sim_destroy(sim);
        nt_model_destroy(model);
        return err->code;
    }
    nt_sim_destroy(sim);
    nt_model_destroy(model);
    *omega = s.omega;
    nt_euler_seq seq;
    nt_euler_seq_parse(123, &seq);
    /* rpy: 1-2-3 from LVLH to body; nt_euler_to_quat gives body to reference (LVLH). */
    *body_to_lvlh = s.has_orbit ? nt_euler_to_quat(seq, s.rpy) : nt_quat_identity();
    return NT_OK;
}

nt_result nt_analysis_compute(const nt_scenario *sc, bool with_events, nt_analysis *a, nt_error *err)
{
    nt_error scratch = { 0 }; /* err may be NULL: a message for this function to read back */
    if (!err)
        err = &scratch;
    if (!sc || !a)
        return nt_error_set(err, NT_ERR_INPUT, "nt_analysis_compute: %s is NULL", !sc ? "sc" : "a");
    memset(a, 0, sizeof *a);
    a->sc = sc;
    nt_system_mass_props(&sc->physics, &a->mp);
    a->hull_inertia = nt_body_inertia(&sc->physics.body);
    a->omega = sc->physics.initial.omega;
    a->h_wheels = nt_wheels_momentum(&sc->physics);
    a->body_to_lvlh = sc->physics.initial.attitude;
    if (nt_analysis_flown_state(sc, &a->omega, &a->body_to_lvlh, err) != NT_OK)
        return err->code;
    if (!sc->physics.orbit.enabled)
        a->body_to_lvlh = sc->physics.initial.attitude;
    a->controlled = sc->physics.control.law != NT_CONTROL_NONE;
    nt_spin_analyze(&a->mp, a->omega, a->h_wheels, &a->spin);
    a->rigid_torque_free = nt_vec3_norm(a->h_wheels) == 0.0 && !sc->physics.damper.enabled &&
                           sc->physics.control.law == NT_CONTROL_NONE &&
                           !(sc->physics.orbit.enabled && sc->physics.orbit.gravity_gradient);
    if (a->rigid_torque_free)
        a->has_elliptic = nt_elliptic_from_state(a->mp.inertia, a->omega, &a->elliptic, NULL) == NT_OK;
    if (sc->physics.orbit.enabled) {
        a->has_gg = true;
        nt_gg_analyze(a->mp.inertia, a->body_to_lvlh, &sc->physics.orbit, &a->gg);
    }
    if (nt_jitter_estimate_compute(&sc->physics, &a->jitter, err) != NT_OK ||
        nt_jitter_linear_response(&sc->physics, &a->jitter_lr, err) != NT_OK)
        return err->code;
    if (with_events && nt_events_compute(&sc->physics, &a->events, err) != NT_OK)
        return err->code;
    return NT_OK;
}

void nt_analysis_destroy(nt_analysis *a)
{
    if (!a)
        return;
    nt_event_list_destroy(&a->events);
}

/* A rigid body's spin is stable about the major and the minor axis, not about the intermediate
 * one (with equal moments, the unique one decides). */
const char *nt_analysis_axis_kind(const nt_analysis *a)
{
    if (!a)
        return "";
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

static void write_jitter_json(nt_json *j, const nt_jitter_estimate *je)
{
    nt_json_str(j, "method", nt_jitter_method_name(je->method));
    nt_json_vec(j, "omega_amplitude", je->omega_amplitude);
    nt_json_vec(j, "attitude_amplitude", je->attitude_amplitude);
    nt_json_vec(j, "omega_phasor", je->omega_phasor);
    nt_json_vec(j, "attitude_phasor", je->attitude_phasor);
    nt_json_bool(j, "controlled", je->controlled);
    nt_json_str(j, "target_frame", je->lvlh ? "lvlh" : "inertial");
    nt_json_num(j, "step", je->step);
    if (je->method == NT_JITTER_LINEAR_RESPONSE) {
        nt_json_vec(j, "mean_acceleration", je->mean_acceleration);
        nt_json_vec(j, "mean_offset", je->mean_offset);
    }
    nt_json_open(j, "wheels", '[');
    for (int k = 0; k < je->wheel_count; k++) {
        const nt_jitter_wheel *w = &je->wheels[k];
        nt_json_open(j, NULL, '{');
        nt_json_num(j, "rate", w->rate);
        nt_json_vec(j, "omega_amplitude", w->total.omega_amplitude);
        nt_json_vec(j, "attitude_amplitude", w->total.attitude_amplitude);
        nt_json_vec(j, "static_omega_amplitude", w->stat.omega_amplitude);
        nt_json_vec(j, "static_attitude_amplitude", w->stat.attitude_amplitude);
        nt_json_vec(j, "dynamic_omega_amplitude", w->dyn.omega_amplitude);
        nt_json_vec(j, "dynamic_attitude_amplitude", w->dyn.attitude_amplitude);
        if (je->method == NT_JITTER_LINEAR_RESPONSE) {
            nt_json_vec(j, "second_omega_amplitude", w->second.omega_amplitude);
            nt_json_vec(j, "second_attitude_amplitude", w->second.attitude_amplitude);
        }
        nt_json_close(j, '}');
    }
    nt_json_close(j, ']');
}

static void text_vec(FILE *out, const char *label, nt_vec3 v, const char *unit)
{
    fprintf(out, "  %-20s %12.6g %12.6g %12.6g  %s\n", label, v.x, v.y, v.z, unit);
}

/* The second-order mean of the linear response (linear_response.c), where it exists. */
static void mean_text(FILE *out, const nt_jitter_estimate *je)
{
    if (!(nt_vec3_norm(je->mean_acceleration) > 0.0))
        return;
    text_vec(out, "mean acceleration", je->mean_acceleration,
             "rad/s^2: second order, the wheels at one rate with their phases locked");
    if (je->controlled)
        text_vec(out, "  held offset", je->mean_offset, "rad: where the controller holds it while they stay locked");
}

static void jitter_text(FILE *out, const nt_physics_def *p, const nt_jitter_estimate *je)
{
    if (je->method == NT_JITTER_CLOSED_FORM)
        fprintf(out, "\nImbalance jitter (closed form, steady state, linearised about the hull at rest%s)\n",
                je->controlled ? " at the target, under the controller" : ", no control");
    else
        fprintf(out,
                "\nImbalance jitter (linear response: the model's closed loop linearised about the hull %s, "
                "forced at each wheel's rate)\n",
                je->lvlh         ? "held at the target in LVLH"
                : je->controlled ? "held at the target"
                                 : "at rest, no control");
    const char *rate_unit = je->lvlh ? "rad/s, body axes, relative to LVLH (sum over wheels: the bound)"
                                     : "rad/s, body axes (sum over wheels: the bound)";
    text_vec(out, "omega amplitude", je->omega_amplitude, rate_unit);
    text_vec(out, "attitude amplitude", je->attitude_amplitude, "rad, body axes (sum over wheels: the bound)");
    int n = 0;
    for (int k = 0; k < je->wheel_count; k++)
        n += p->wheels[k].static_imbalance != 0.0 || p->wheels[k].dynamic_imbalance != 0.0;
    if (n > 1) {
        text_vec(out, "omega phasor total", je->omega_phasor,
                 "rad/s: the largest over the run at the wheels' speeds and phases");
        text_vec(out, "attitude phasor tot.", je->attitude_phasor, "rad, likewise");
    }
    mean_text(out, je);
    for (int k = 0; k < je->wheel_count; k++) {
        const nt_jitter_wheel *w = &je->wheels[k];
        bool st = p->wheels[k].static_imbalance != 0.0, dy = p->wheels[k].dynamic_imbalance != 0.0;
        if (!st && !dy)
            continue;
        char label[32];
        snprintf(label, sizeof label, "wheel %d omega", k + 1);
        text_vec(out, label, w->total.omega_amplitude, "rad/s");
        if (st && dy) {
            text_vec(out, "  static", w->stat.omega_amplitude, "rad/s");
            text_vec(out, "  dynamic", w->dyn.omega_amplitude, "rad/s");
        }
        snprintf(label, sizeof label, "wheel %d attitude", k + 1);
        text_vec(out, label, w->total.attitude_amplitude, "rad");
    }
    if (je->step > 0.0)
        fprintf(out, "  %-20s about %.3g s (the wheel at %.6g rpm must be resolved: ~%.0f steps per simulated s)\n",
                "integration step", je->step, je->fastest_rpm, 1.0 / je->step);
}

void nt_analysis_write_jitter_text(FILE *out, const nt_analysis *a)
{
    if (!out || !a)
        return;
    const nt_physics_def *p = &a->sc->physics;
    if (a->jitter.present)
        jitter_text(out, p, &a->jitter);
    if (a->jitter_lr.present) {
        if (!a->jitter.present) {
            jitter_text(out, p, &a->jitter_lr);
            return;
        }
        /* both: the linear response beside the closed form, as the largest relative difference */
        double worst = 0.0;
        for (int i = 0; i < 3; i++) {
            double c = nt_vec3_get(a->jitter.omega_amplitude, i), l = nt_vec3_get(a->jitter_lr.omega_amplitude, i);
            if (c > 0.0)
                worst = fmax(worst, fabs(l - c) / c);
        }
        text_vec(out, "linear response", a->jitter_lr.omega_amplitude, "rad/s, the general method's bound");
        fprintf(out, "  %-20s differs from the closed form by %.2g at most (relative)\n", "", worst);
        mean_text(out, &a->jitter_lr);
    }
}

void nt_analysis_write_json(nt_json *j, const nt_analysis *a)
{
    if (!j || !a)
        return;
    const nt_scenario *sc = a->sc;
    nt_json_str(j, "name", sc->name);
    nt_json_str(j, "title", sc->title);
    nt_json_str(j, "file", sc->record.file);
    nt_json_num(j, "duration", sc->physics.duration);
    nt_json_num(j, "mass", a->mp.mass);
    nt_json_vec(j, "cm", a->mp.cm);
    nt_json_mat(j, "inertia", a->mp.inertia);
    nt_json_vec(j, "principal_moments", a->mp.principal_moments);
    nt_json_mat(j, "principal_axes", a->mp.principal_axes);

    nt_json_open(j, "hull", '{');
    nt_json_str(j, "shape", sc->physics.body.shape == NT_SHAPE_AUTO ? "auto" : nt_shape_name(sc->physics.body.shape));
    nt_json_num(j, "mass", sc->physics.body.mass);
    nt_json_mat(j, "inertia", a->hull_inertia);
    nt_json_bool(j, "inertia_given", sc->physics.body.has_inertia);
    nt_json_close(j, '}');

    const nt_spin_analysis *s = &a->spin;
    nt_json_open(j, "spin", '{');
    nt_json_bool(j, "applies", !a->controlled); /* the torque-free closed forms: no control acts */
    nt_json_vec(j, "axis", s->axis);
    nt_json_num(j, "transverse_inertia", s->transverse_inertia);
    nt_json_num(j, "axial_inertia", s->axial_inertia);
    nt_json_num(j, "ratio", s->ratio);
    nt_json_str(j, "precession", nt_precession_name(s->precession));
    nt_json_num(j, "nutation_deg", s->nutation * DEG);
    nt_json_num(j, "omega_angle_deg", s->omega_angle * DEG);
    nt_json_num(j, "body_rate", s->body_rate);
    nt_json_num(j, "inertial_rate", s->inertial_rate);
    /* Extras. */
    nt_json_int(j, "axis_index", s->axis_index + 1);
    nt_json_str(j, "axis_kind", nt_analysis_axis_kind(a));
    nt_json_bool(j, "transverse_equal", s->transverse_equal);
    nt_json_vec(j, "omega", a->omega);
    nt_json_num(j, "spin_rate", s->spin);
    nt_json_num(j, "omega_transverse", s->omega_t);
    nt_json_vec(j, "h", s->h);
    nt_json_num(j, "h_norm", s->h_norm);
    nt_json_num(j, "energy", s->energy);
    nt_json_num(j, "nutation", s->nutation);
    nt_json_num(j, "omega_angle", s->omega_angle);
    nt_json_close(j, '}');

    if (a->has_elliptic) {
        const nt_elliptic_motion *e = &a->elliptic;
        nt_json_open(j, "torque_free", '{');
        nt_json_str(j, "polhode", nt_polhode_kind_name(e->kind));
        nt_json_num(j, "k2", e->kind == NT_POLHODE_STEADY ? NAN : e->k2);
        /* The period of omega in the body frame (null on the separatrix and in steady spin). */
        nt_json_num(j, "period", e->kind == NT_POLHODE_STEADY ? NAN : e->period);
        nt_json_num(j, "h2", e->h2);
        nt_json_num(j, "two_t", e->two_t);
        nt_json_close(j, '}');
    }

    if (a->has_gg) {
        const nt_gg_analysis *g = &a->gg;
        nt_json_open(j, "gravity_gradient", '{');
        nt_json_num(j, "k1", g->k1);
        nt_json_num(j, "k3", g->k3);
        nt_json_bool(j, "pitch_stable", g->pitch_stable);
        nt_json_bool(j, "roll_yaw_stable", g->roll_yaw_stable);
        nt_json_str(j, "region", nt_gg_region_name(g->region));
        nt_json_num(j, "pitch_period", g->pitch_period);
        nt_json_num(j, "orbital_rate", g->orbital_rate);
        nt_json_bool(j, "enabled", sc->physics.orbit.gravity_gradient);
        nt_json_bool(j, "mean_motion", g->elliptic);
        nt_json_num(j, "orbital_period", g->orbital_rate > 0.0 ? 2.0 * NT_PI / g->orbital_rate : NAN);
        nt_json_vec(j, "moments_lvlh", g->moments);
        nt_json_num(j, "misalignment", g->misalignment);
        nt_json_open(j, "conditions", '{');
        nt_json_bool(j, "k1_gt_k3", g->cond.k1_gt_k3);
        nt_json_bool(j, "k1k3_positive", g->cond.product_positive);
        nt_json_bool(j, "linear_positive", g->cond.linear_positive);
        nt_json_bool(j, "discriminant_positive", g->cond.discriminant_positive);
        nt_json_close(j, '}');
        nt_json_close(j, '}');
    }

    nt_json_int(j, "wheel_count", sc->physics.wheel_count);
    nt_json_open(j, "wheels", '[');
    for (int k = 0; k < sc->physics.wheel_count; k++) {
        const nt_wheel_def *w = &sc->physics.wheels[k];
        nt_json_open(j, NULL, '{');
        nt_json_vec(j, "axis", nt_vec3_normalize(w->axis));
        nt_json_vec(j, "position", w->position);
        nt_json_num(j, "mass", w->mass);
        nt_json_num(j, "axial_inertia", w->axial_inertia);
        nt_json_num(j, "transverse_inertia", w->transverse_inertia);
        nt_json_num(j, "speed", w->speed);
        nt_json_num(j, "momentum", w->axial_inertia * w->speed);
        nt_json_num(j, "static_imbalance", w->static_imbalance);
        nt_json_num(j, "dynamic_imbalance", w->dynamic_imbalance);
        nt_json_close(j, '}');
    }
    nt_json_close(j, ']');
    nt_json_vec(j, "wheel_momentum", a->h_wheels);
    if (a->jitter.present || a->jitter_lr.present) {
        /* the closed form where it exists (the fields as before), else the linear response;
         * with both, the linear response also as jitter.linear_response */
        bool both = a->jitter.present && a->jitter_lr.present;
        nt_json_open(j, "jitter", '{');
        write_jitter_json(j, a->jitter.present ? &a->jitter : &a->jitter_lr);
        if (both) {
            nt_json_open(j, "linear_response", '{');
            write_jitter_json(j, &a->jitter_lr);
            nt_json_close(j, '}');
        }
        nt_json_close(j, '}');
    }
    nt_json_bool(j, "damper", sc->physics.damper.enabled);
    nt_json_bool(j, "rigid_torque_free", a->rigid_torque_free);
    nt_json_open(j, "events", '[');
    for (int k = 0; k < a->events.count; k++) {
        const nt_event *e = &a->events.events[k];
        nt_json_open(j, NULL, '{');
        nt_json_num(j, "t", e->t);
        nt_json_str(j, "kind", nt_event_kind_name(e->kind));
        nt_json_str(j, "text", e->text);
        nt_json_close(j, '}');
    }
    nt_json_close(j, ']');
}
