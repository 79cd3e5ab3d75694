/* nutate — building a model from the physics of a scenario (nt_physics_def, checked first):
 * mass properties, the initial state (inertial or LVLH start), the spin axis, the integrator
 * settings. */
#include <stdlib.h>
#include <string.h>

#include "model.h"
#include "nutate/analytic.h"
#include "nutate/attitude.h"

static void initial_state(nt_model *m)
{
    const nt_physics_def *p = &m->physics;
    const nt_state_layout *l = &m->lay;
    double *y = m->y0;
    memset(y, 0, sizeof m->y0);
    nt_quat q = nt_quat_normalize(p->initial.attitude);
    nt_vec3 w = p->initial.omega;
    nt_vec3 r = nt_vec3_zero(), v = nt_vec3_zero();
    if (m->has_orbit)
        nt_orbit_initial(&p->orbit, &r, &v);
    if (p->initial.attitude_target && m->control) {
        /* attitude = target: the controller's reference at t = 0, rate relative to it as given */
        q = m->target;
        if (m->target_lvlh) {
            nt_quat q_il = nt_orbit_lvlh_quat(r, v);
            q = nt_quat_normalize(nt_quat_mul(q_il, q));
            w = nt_vec3_add(w, nt_quat_rotate_inv(q, nt_orbit_lvlh_rate(r, v)));
        }
    } else if (m->has_orbit && p->initial.frame == NT_FRAME_LVLH) {
        /* q and omega are given relative to LVLH: q_IB = q_IL ⊗ q_LB, and the inertial rate is
         * the relative one plus the LVLH frame's own, brought into body axes. */
        nt_quat q_il = nt_orbit_lvlh_quat(r, v);
        nt_vec3 w_l = nt_quat_rotate_inv(q_il, nt_orbit_lvlh_rate(r, v)); /* LVLH components */
        w = nt_vec3_add(w, nt_quat_rotate_inv(q, w_l));
        q = nt_quat_normalize(nt_quat_mul(q_il, q));
    }
    y[l->q] = q.w;
    y[l->q + 1] = q.x;
    y[l->q + 2] = q.y;
    y[l->q + 3] = q.z;
    y[l->omega] = w.x;
    y[l->omega + 1] = w.y;
    y[l->omega + 2] = w.z;
    for (int k = 0; k < m->nw; k++) {
        y[l->wheel_speed + k] = p->wheels[k].speed;
        y[l->wheel_angle + k] = p->wheels[k].phase;
    }
    if (l->damper >= 0) {
        /* the sphere starts turning with the hull */
        y[l->damper] = w.x;
        y[l->damper + 1] = w.y;
        y[l->damper + 2] = w.z;
    }
    if (m->has_orbit) {
        y[l->r] = r.x;
        y[l->r + 1] = r.y;
        y[l->r + 2] = r.z;
        y[l->v] = v.x;
        y[l->v + 1] = v.y;
        y[l->v + 2] = v.z;
    }
    if (p->initial.omega_steady && m->control) {
        nt_linear_response_steady(m, y);
        w = nt_get3(y, l->omega);
    }
    m->spin_axis = nt_spin_axis(&m->mp, w, NULL);
}

nt_result nt_model_create(const nt_physics_def *p, nt_model **out, nt_error *err)
{
    return nt_model_create_kind(p, nt_physics_has_imbalance(p) ? NT_MODEL_IMBALANCED : NT_MODEL_GYROSTAT, out, err);
}

nt_result nt_model_create_kind(const nt_physics_def *p, nt_model_kind kind, nt_model **out, nt_error *err)
{
    if (!out)
        return nt_error_set(err, NT_ERR_INPUT, "model: nowhere to put it (out is NULL)");
    *out = NULL;
    nt_result r = nt_physics_validate(p, err);
    if (r != NT_OK)
        return r;
    nt_model *m = calloc(1, sizeof *m);
    if (!m)
        return nt_error_set(err, NT_ERR_NOMEM, "model: out of memory");
    m->physics = *p;
    m->kind = kind;
    nt_system_mass_props(p, &m->mp);
    if (kind == NT_MODEL_IMBALANCED)
        nt_imbalanced_setup(m);
    else
        nt_gyrostat_setup(m);
    nt_mat3 check;
    if (!nt_mat3_inverse(m->j_eff_inv, &check) || !(m->mp.principal_moments.x > 0.0)) {
        free(m);
        return nt_error_set(err, NT_ERR_INPUT, "model: the system inertia is not positive definite");
    }
    initial_state(m);

    /* Default tolerances (rtol, atol 0) are the model kind's. DOP853's dense output keeps
     * samples at the tolerance. Work-precision (docs/benchmarks.md): the gyrostat at rtol 1e-13
     * keeps |h| and the energy of the torque-free asymmetric body to ~3e-13 over 1000 s
     * (1e-10: 7e-10) for 2.4x the steps, still ~1 µs each; the imbalanced model, whose step is
     * set by the wheels' revolution, keeps 1e-10: ~7e-13 over 60 s of the Table 1 cubesat at
     * 5000 rpm, where 1e-12 would cost 1.7x for nothing the conservation needs. */
    nt_integrator_def in = p->integrator;
    bool imb = kind == NT_MODEL_IMBALANCED;
    if (in.rtol == 0.0)
        in.rtol = imb ? 1e-10 : 1e-13;
    if (in.atol == 0.0)
        in.atol = imb ? 1e-12 : 1e-15;
    m->ode = (nt_ode_def){ .method = in.method, .rtol = in.rtol, .atol = in.atol, .step = in.step };
    *out = m;
    return NT_OK;
}

void nt_model_destroy(nt_model *m)
{
    free(m);
}

const nt_physics_def *nt_model_physics(const nt_model *m)
{
    return m ? &m->physics : NULL;
}

const nt_mass_props *nt_model_mass_props(const nt_model *m)
{
    return m ? &m->mp : NULL;
}

nt_vec3 nt_model_spin_axis(const nt_model *m)
{
    if (!m)
        return (nt_vec3){ 0 };
    return m->spin_axis;
}

nt_integrator_def nt_model_integrator(const nt_model *m)
{
    if (!m)
        return (nt_integrator_def){ 0 };
    return (
        nt_integrator_def){ .method = m->ode.method, .rtol = m->ode.rtol, .atol = m->ode.atol, .step = m->ode.step };
}

void nt_model_initial_sample(const nt_model *m, nt_sample *dest)
{
    if (!m || !dest)
        return;
    m->observe(m, 0.0, m->y0, dest);
}
