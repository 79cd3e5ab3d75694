/* nutate C API example: a scenario built in code, not read from a file — a 3U-class cubesat
 * (the IAC-21-C1.9.12 paper's Table 1) with three balanced reaction wheels at 5000 rpm, built
 * with designated initialisers from the library's defaults — then
 * integrated for 60 s with dense output, checking that the total angular momentum and kinetic
 * energy stay put (no external or motor torque acts).
 *
 *   example_cubesat_wheels        prints a few samples and the drifts; exit 1 if |dh|/|h| > 1e-9 */
#include <stdio.h>

#include "nutate/nutate.h"

int main(void)
{
    /* The physics alone: no file, no parse record, no view. Each part starts from its
     * _def_default() value; designated initialisers name what differs. */
    nt_physics_def p = nt_physics_def_default();
    p.duration = 60.0; /* s */
    p.body = (nt_body_def){
        .shape = NT_SHAPE_BOX,
        .size = { 0.1, 0.1, 0.3 }, /* m, drawn size */
        .mass = 3.2,               /* kg */
        .has_inertia = true,
        .inertia = nt_mat3_diag(0.027, 0.03, 0.01), /* kg m^2, the paper's hull */
    };
    p.initial.omega = nt_vec3_make(0.01, -0.02, 0.03); /* rad/s */
    for (int k = 0; k < 3; k++) {
        nt_wheel_def w = nt_wheel_def_default();       /* 0.119 kg, axial 1.67e-4, transverse 1e-4 kg m^2 */
        w.axis = nt_vec3_make(k == 0, k == 1, k == 2); /* along the principal axes */
        w.position = nt_vec3_scale(w.axis, 0.03);      /* m */
        w.speed = 5000.0 * 2.0 * NT_PI / 60.0;         /* rad/s */
        p.wheels[p.wheel_count++] = w;
    }
    nt_error err = { 0 };
    nt_model *model = NULL;
    nt_sim *sim = NULL;
    /* nt_model_create checks the physics first (nt_physics_validate): a wheel that cannot
     * exist or a loop too stiff to integrate is NT_ERR_INPUT naming the key, e.g.
     * "wheel.1.axial_inertia: a wheel that cannot exist: ..." */
    if (nt_model_create(&p, &model, &err) != NT_OK || nt_sim_create(model, &sim, &err) != NT_OK) {
        fprintf(stderr, "example: %s\n", err.message);
        return 1;
    }
    nt_sample s0, s;
    double worst_h = 0.0, worst_e = 0.0;
    for (int k = 0; k <= 600; k++) {
        double t = 0.1 * k; /* s: dense output lands exactly here */
        if (nt_sim_advance(sim, t, &s, &err) != NT_OK) {
            fprintf(stderr, "example: %s\n", err.message);
            return 3;
        }
        if (k == 0)
            s0 = s;
        worst_h = fmax(worst_h, nt_vec3_norm(nt_vec3_sub(s.h, s0.h)) / nt_vec3_norm(s0.h));
        worst_e = fmax(worst_e, fabs(s.energy - s0.energy) / s0.energy);
        if (k % 150 == 0)
            printf("t = %4.1f s  omega = (%+.6f, %+.6f, %+.6f) rad/s  nutation %.3f deg\n", t, s.omega.x, s.omega.y,
                   s.omega.z, s.nutation * 180.0 / NT_PI);
    }
    nt_sim_stats st = nt_sim_get_stats(sim);
    printf("%ld steps, %ld rhs evaluations; max |dh|/|h| = %.2e, max dE/E = %.2e\n", st.steps, st.rhs_evals, worst_h,
           worst_e);
    nt_sim_destroy(sim);
    nt_model_destroy(model);
    return worst_h <= 1e-9 && worst_e <= 1e-9 ? 0 : 1;
}
