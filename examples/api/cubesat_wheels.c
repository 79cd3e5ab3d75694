/* nutate C API example: a scenario built in code, not read from a file — a 3U-class cubesat
 * (the IAC-21-C1.9.12 paper's Table 1) with three balanced reaction wheels at 5000 rpm — then
 * integrated for 60 s with dense output, checking that the total angular momentum and kinetic
 * energy stay put (no external or motor torque acts).
 *
 *   example_cubesat_wheels        prints a few samples and the drifts; exit 1 if |dh|/|h| > 1e-9 */
#include <stdio.h>

#include "nutate/nutate.h"

int main(void)
{
    static nt_scenario sc;
    nt_scenario_default(&sc);
    snprintf(sc.title, sizeof sc.title, "3U cubesat, three wheels at 5000 rpm");
    sc.duration = 60.0;                                     /* s */
    sc.body.shape = NT_SHAPE_BOX;
    sc.body.size = nt_vec3_make(0.1, 0.1, 0.3);            /* m, drawn size */
    sc.body.mass = 3.2;                                     /* kg */
    sc.body.has_inertia = true;
    sc.body.inertia = nt_mat3_diag(0.027, 0.03, 0.01);     /* kg m^2, the paper's hull */
    sc.initial.omega = nt_vec3_make(0.01, -0.02, 0.03);    /* rad/s */
    sc.wheel_count = 3;
    for (int k = 0; k < 3; k++) {
        nt_wheel_def *w = &sc.wheels[k];
        sc.wheel_defined[k] = true;
        w->axis = nt_vec3_make(k == 0, k == 1, k == 2);    /* along the principal axes */
        w->position = nt_vec3_scale(w->axis, 0.03);         /* m */
        w->mass = 0.119;                                    /* kg */
        w->axial_inertia = 1.67e-4;                         /* kg m^2 */
        w->transverse_inertia = 1.0e-4;                     /* kg m^2 */
        w->speed = 5000.0 * 2.0 * NT_PI / 60.0;             /* rad/s */
    }
    nt_error err = { 0 };
    nt_model *model = NULL;
    nt_sim *sim = NULL;
    if (nt_scenario_validate(&sc, &err) != NT_OK || nt_model_create(&sc, &model, &err) != NT_OK ||
        nt_sim_create(model, &sim, &err) != NT_OK) {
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
