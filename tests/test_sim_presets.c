/* Every built-in preset builds a model and runs its whole duration at 30 Hz (at most 20000 samples) without a numeric
 * failure, conserving |h| to 1e-9 relative when nothing external acts (no orbit, no control,
 * no motor, no friction: wheels and damper are internal), and keeping the quaternion unit. */
#include <string.h>

#include "nt_test.h"
#include "nutate/scenario.h"
#include "nutate/sim.h"

static nt_error err_storage;
static nt_error *err = &err_storage;

static void test_presets_run(void)
{
    ENSURE(nt_preset_count() > 0);
    for (int i = 0; i < nt_preset_count(); i++) {
        const nt_preset *p = nt_preset_get(i);
        nt_scenario sc;
        ENSURE_OK(nt_scenario_load(&sc, p->name, err), err);
        ENSURE_OK(nt_scenario_validate(&sc, err), err);
        nt_model *m;
        ENSURE_OK(nt_model_create(&sc.physics, &m, err), err);
        if (!m)
            continue;
        double dt = fmax(1.0 / 30.0, sc.physics.duration / 20000.0); /* long orbits: at most 20000 samples */
        int count = (int)(sc.physics.duration / dt) + 1;
        nt_trajectory tr;
        ENSURE_OK(nt_trajectory_compute(m, dt, count, &tr, err), err);
        bool internal = !sc.physics.orbit.enabled && sc.physics.control.law == NT_CONTROL_NONE;
        for (int k = 0; k < sc.physics.wheel_count; k++)
            internal = internal && sc.physics.wheels[k].motor_torque == 0.0 && sc.physics.wheels[k].friction == 0.0;
        double dh = 0.0, dq = 0.0;
        for (int k = 0; k < tr.count; k++) {
            dh = fmax(dh, fabs(nt_vec3_norm(tr.samples[k].h) - nt_vec3_norm(tr.samples[0].h)));
            dq = fmax(dq, fabs(nt_quat_norm(tr.samples[k].q) - 1.0));
        }
        double h0 = nt_vec3_norm(tr.samples[0].h);
        printf("  %-24s %5d samples, d|h|/|h| %.2e%s\n", p->name, tr.count, h0 > 0 ? dh / h0 : dh,
               internal ? "" : " (external torques: not checked)");
        if (internal)
            ENSURE_MSG(dh <= 1e-9 * h0, "%s: |h| drifted by %g", p->name, dh / h0);
        ENSURE(dq < 1e-14);
        nt_trajectory_destroy(&tr);
        nt_model_destroy(m);
    }
}

int main(void)
{
    RUN(test_presets_run);
    return nt_test_finish();
}
