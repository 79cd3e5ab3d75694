/* The physics as a C user builds it (include/nutate/scenario.h): nt_physics_def_default() and
 * the parts' _def_default() values with designated initialisers give the same model as the
 * same satellite read from a file; nt_model_create checks the physics itself and names the key
 * at fault without a file; tolerances left 0 are the model kind's; the model keeps the physics
 * (nt_model_physics), not the scenario. */
#include <string.h>

#include "nt_test.h"
#include "nutate/nutate.h"

/* The satellite of the file below, built in code. */
static nt_physics_def cubesat(void)
{
    nt_physics_def p = nt_physics_def_default();
    p.duration = 5.0;
    p.body = (nt_body_def){ .shape = NT_SHAPE_BOX, .size = { 0.1, 0.1, 0.3 }, .mass = 3.2 };
    p.initial.omega = nt_vec3_make(0.01, -0.02, 0.03);
    for (int k = 0; k < 3; k++) {
        nt_wheel_def w = nt_wheel_def_default();
        w.axis = nt_vec3_make(k == 0, k == 1, k == 2);
        w.position = nt_vec3_scale(w.axis, 0.03);
        w.speed = 5000.0 * 2.0 * NT_PI / 60.0;
        p.wheels[p.wheel_count++] = w;
    }
    return p;
}

static const char *cubesat_ini = "[scenario]\nduration = 5\n"
                                 "[body]\nshape = box\nsize = 0.1 0.1 0.3\nmass = 3.2\n"
                                 "[initial]\nomega = 0.01 -0.02 0.03\n"
                                 "[wheel.1]\naxis = 1 0 0\nposition = 0.03 0 0\nspeed_rpm = 5000\n"
                                 "[wheel.2]\naxis = 0 1 0\nposition = 0 0.03 0\nspeed_rpm = 5000\n"
                                 "[wheel.3]\naxis = 0 0 1\nposition = 0 0 0.03\nspeed_rpm = 5000\n";

/* Built in code or parsed, the model is the same: the same mass properties to the last bit and
 * the same state after 5 s (the same equations, integrator and tolerances: identical doubles). */
static void test_built_equals_parsed(void)
{
    nt_error err = { 0 };
    static nt_scenario sc;
    nt_scenario_default(&sc);
    ENSURE_OK(nt_scenario_parse(&sc, "t.ini", cubesat_ini, &err), &err);
    ENSURE_OK(nt_scenario_validate(&sc, &err), &err);
    nt_physics_def p = cubesat();
    nt_model *a = NULL, *b = NULL;
    ENSURE_OK(nt_model_create(&p, &a, &err), &err);
    ENSURE_OK(nt_model_create(&sc.physics, &b, &err), &err);
    if (!a || !b)
        return;
    ENSURE(memcmp(nt_model_mass_props(a), nt_model_mass_props(b), sizeof(nt_mass_props)) == 0);
    nt_sim *sa = NULL, *sb = NULL;
    nt_sample x, y;
    ENSURE_OK(nt_sim_create(a, &sa, &err), &err);
    ENSURE_OK(nt_sim_create(b, &sb, &err), &err);
    ENSURE_OK(nt_sim_advance(sa, 5.0, &x, &err), &err);
    ENSURE_OK(nt_sim_advance(sb, 5.0, &y, &err), &err);
    ENSURE(x.omega.x == y.omega.x && x.omega.y == y.omega.y && x.omega.z == y.omega.z);
    ENSURE(x.q.w == y.q.w && x.q.x == y.q.x && x.q.y == y.q.y && x.q.z == y.q.z);
    /* the model keeps its own copy of the physics */
    const nt_physics_def *kept = nt_model_physics(a);
    ENSURE(kept != &p && kept->wheel_count == 3 && kept->wheels[2].speed == p.wheels[2].speed);
    nt_sim_destroy(sa);
    nt_sim_destroy(sb);
    nt_model_destroy(a);
    nt_model_destroy(b);
}

/* Without a file, the message names the key alone; the parser's messages for the same fault
 * name file and line too (test_scenario.c). */
static void expect_refused(nt_physics_def p, const char *start)
{
    nt_error err = { 0 };
    nt_model *m = (nt_model *)&err; /* must be set to NULL */
    nt_result r = nt_model_create(&p, &m, &err);
    ENSURE_MSG(r == NT_ERR_INPUT && m == NULL, "result %d for %s", (int)r, start);
    ENSURE_MSG(strncmp(err.message, start, strlen(start)) == 0, "'%s' does not start with '%s'", err.message, start);
}

static void test_model_create_checks_the_physics(void)
{
    nt_physics_def p = cubesat();
    p.wheels[0].axial_inertia = 0.01; /* > 2 x the default transverse 1e-4: no such rotor */
    expect_refused(p, "wheel.1.axial_inertia: a wheel that cannot exist");
    p = cubesat();
    p.body.mass = -1.0;
    expect_refused(p, "body.mass: must be a positive mass");
    p = cubesat();
    p.wheel_count = NT_MAX_WHEELS + 1;
    expect_refused(p, "wheel: 17 wheels");
    p = cubesat();
    p.initial.frame = NT_FRAME_LVLH;
    expect_refused(p, "initial.frame: lvlh needs an [orbit]");
    p = cubesat();
    p.integrator = (nt_integrator_def){ .method = NT_METHOD_RK4 };
    expect_refused(p, "integrator.step: rk4 needs a positive fixed step");
    p = cubesat();
    p.integrator.rtol = 2.0;
    expect_refused(p, "integrator.rtol: must be in (0, 1)");
    p = cubesat();
    p.duration = 0.0;
    expect_refused(p, "scenario.duration: must be in (0, 1e+07]");
    nt_error err = { 0 };
    nt_model *none = NULL;
    ENSURE(nt_model_create(NULL, &none, &err) == NT_ERR_INPUT && none == NULL);
    ENSURE(nt_physics_validate(NULL, &err) == NT_ERR_INPUT);
    nt_physics_def d = nt_physics_def_default();
    ENSURE(nt_model_create(&d, NULL, &err) == NT_ERR_INPUT);
    ENSURE_OK(nt_physics_validate(&d, &err), &err);
}

/* rtol and atol 0 are the model kind's, whatever the method: 1e-13 / 1e-15 for balanced wheels,
 * 1e-10 / 1e-12 with an imbalance; a value given is kept. */
static void test_tolerances_default_by_model_kind(void)
{
    nt_error err = { 0 };
    nt_physics_def p = cubesat();
    p.integrator.method = NT_METHOD_DOPRI5;
    nt_model *m = NULL;
    ENSURE_OK(nt_model_create(&p, &m, &err), &err);
    if (m) {
        nt_integrator_def in = nt_model_integrator(m);
        ENSURE(in.method == NT_METHOD_DOPRI5 && in.rtol == 1e-13 && in.atol == 1e-15);
        nt_model_destroy(m);
    }
    p.wheels[1].static_imbalance = 6.7e-7;
    p.integrator.atol = 1e-11;
    ENSURE_OK(nt_model_create(&p, &m, &err), &err);
    if (m) {
        nt_integrator_def in = nt_model_integrator(m);
        ENSURE(in.rtol == 1e-10 && in.atol == 1e-11);
        nt_model_destroy(m);
    }
}

/* A scenario's captions built in C need no parse record: events take those with a text. */
static void test_captions_without_record(void)
{
    static nt_scenario sc;
    nt_scenario_default(&sc);
    sc.caption_count = 2;
    sc.captions[0] = (nt_caption_def){ .t = 1.5, .text = "spin-up" };
    sc.captions[1] = (nt_caption_def){ .t = 0.5, .text = "start" };
    nt_error err = { 0 };
    ENSURE_OK(nt_scenario_validate(&sc, &err), &err); /* no [caption.N] sections seen: none refused */
    nt_event_list l = { 0 };
    ENSURE_OK(nt_events_add_captions(&sc, &l, &err), &err);
    ENSURE(l.count == 2);
    if (l.count == 2)
        ENSURE(l.events[0].t == 0.5 && strcmp(l.events[1].text, "spin-up") == 0);
    nt_event_list_destroy(&l);
}

int main(void)
{
    RUN(test_built_equals_parsed);
    RUN(test_model_create_checks_the_physics);
    RUN(test_tolerances_default_by_model_kind);
    RUN(test_captions_without_record);
    return nt_test_finish();
}
