/* The parse record (nutate/scenario.h): every key of the largest file the limits allow is
 * recorded, so validation does not depend on the file's size; a section number has one spelling;
 * a key or section a file gives twice is refused naming both lines (--set still overrides);
 * messages name the key as the user wrote it, with its line, and a command-line value is blamed
 * on its option; a composite has nothing but [scenario]; and parses on several threads at once
 * give what one thread gives. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nt_test.h"
#include "nutate/scenario.h"
#include "nutate/study.h"

static nt_scenario sc;

static nt_result load(const char *text, const char *const *sets, nt_error *err)
{
    nt_scenario_default(&sc);
    nt_result r = nt_scenario_parse(&sc, "t.ini", text, err);
    for (int k = 0; r == NT_OK && sets && sets[k]; k++)
        r = nt_scenario_set(&sc, sets[k], err);
    if (r == NT_OK)
        r = nt_scenario_validate(&sc, err);
    return r;
}

static void expect(const char *text, const char *set, const char *message)
{
    const char *sets[] = { set, NULL };
    nt_error err = { 0 };
    nt_result r = load(text, sets, &err);
    ENSURE_MSG(r == NT_ERR_INPUT, "expected bad input for %.80s (got %d: %s)", text, (int)r, err.message);
    ENSURE_MSG(strncmp(err.message, message, strlen(message)) == 0, "message '%s' should start with '%s'", err.message,
               message);
}

/* The largest scenario: every key once, 16 wheels, 32 captions (414 keys and headers). */
static char *largest(const char *extra)
{
    size_t cap = 64 * 1024, n = 0;
    char *t = malloc(cap);
#define ADD(...) (n += (size_t)snprintf(t + n, cap - n, __VA_ARGS__))
    ADD("[scenario]\ntitle = big\ndescription = every key\nduration = 2\n");
    ADD("[body]\nshape = box\nradius = 1\nlength = 1\nsize = 2 2 2\nmass = 1000\ninertia = 700 700 700\n");
    ADD("[initial]\nomega = 0.01 0.02 0.03\neuler_deg = 10 20 30\neuler_sequence = 313\nframe = inertial\n");
    ADD("[damper]\ninertia = 1\ndamping = 0.1\n");
    ADD("[control]\nlaw = none\nk_omega = 0.01\nk_q = 0.001\ntarget = 1 0 0 0\n");
    ADD("[orbit]\naltitude = 500e3\neccentricity = 0.01\ninclination_deg = 51\nmu = 3.986e14\n"
        "gravity_gradient = true\n");
    ADD("[integrator]\nmethod = dop853\nrtol = 1e-9\natol = 1e-12\nstep = 0\n");
    ADD("[view]\nshow_h = true\nshow_omega = true\nshow_axes = true\nshow_cones = false\nshow_trace = true\n"
        "show_labels = true\ntrace_seconds = 1\ncamera_distance = 0\nazimuth_deg = 30\nelevation_deg = 20\n"
        "time_scale = 1\nmagnify = 1\nplots = omega\ntheme = dark\ncamera = inertial\nshow_params = false\n"
        "show_ellipsoid = false\n");
    for (int w = 1; w <= NT_MAX_WHEELS; w++)
        ADD("[wheel.%d]\naxis = 0 0 1\nposition = 0 0 0\nmass = 1\naxial_inertia = 0.01\ntransverse_inertia = 0.006\n"
            "speed_rpm = %d\nstatic_imbalance = 0\ndynamic_imbalance = 0\nphase_deg = 0\nfriction = 0\n"
            "motor_torque = 0\nmax_speed_rpm = 0\n",
            w, 100 * w);
    for (int c = 1; c <= NT_MAX_CAPTIONS; c++)
        ADD("[caption.%d]\nt = %g\ntext = caption %d\n", c, 0.05 * c, c);
    ADD("%s", extra);
#undef ADD
    return t;
}

/* Line of the first line of `text` that starts with `start`, 0 if none. */
static int line_of(const char *text, const char *start)
{
    int line = 1;
    for (const char *p = text; *p; line++) {
        if (strncmp(p, start, strlen(start)) == 0)
            return line;
        const char *nl = strchr(p, '\n');
        if (!nl)
            break;
        p = nl + 1;
    }
    return 0;
}

static void test_every_key_of_the_largest_file(void)
{
    nt_error err = { 0 };
    char *t = largest("");
    ENSURE_OK(load(t, NULL, &err), &err);
    ENSURE(sc.physics.wheel_count == NT_MAX_WHEELS && sc.caption_count == NT_MAX_CAPTIONS);
    ENSURE(sc.record.key_count > 256);
    ENSURE(nt_scenario_key_line(&sc, "caption.32.t") == line_of(t, "t = 1.6"));
    ENSURE(nt_scenario_key_line(&sc, "caption.32.text") == line_of(t, "text = caption 32"));
    free(t);
    /* What a small file refuses, the largest refuses too, with its line. */
    char msg[96];
    t = largest("[integrator]\nrtol = 1e-6\n"); /* the second [integrator] is the file's last lines */
    int last = 1;
    for (const char *p = t; *p; p++)
        last += *p == '\n';
    snprintf(msg, sizeof msg, "t.ini:%d: [integrator]: given twice (first at line %d)", last - 2,
             line_of(t, "[integrator]"));
    expect(t, NULL, msg);
    free(t);
    t = largest("");
    char *r = strstr(t, "rtol = 1e-9");
    memcpy(r, "rtol = 0   ", 11);
    snprintf(msg, sizeof msg, "t.ini:%d: integrator.rtol: must be in (0, 1)", line_of(t, "rtol = 0"));
    expect(t, NULL, msg);
    r = strstr(t, "rtol = 0   ");
    memcpy(r, "rtol = 1e-9", 11);
    r = strstr(t, "mu = 3.986e14");
    memcpy(r, "mu = -1      ", 13);
    snprintf(msg, sizeof msg, "t.ini:%d: orbit.mu:", line_of(t, "mu = -1"));
    expect(t, NULL, msg);
    free(t);
}

static void test_one_spelling_of_a_section_number(void)
{
    expect("[caption.01]\nt = 1\ntext = a\n", NULL, "t.ini:1: [caption.01]: section numbers have no leading zeros");
    expect("[wheel.1]\naxis = 0 0 1\n[wheel.01]\nmass = 2\n", NULL,
           "t.ini:3: [wheel.01]: section numbers have no leading zeros");
    expect("[body]\nmass = 1\n", "wheel.01.mass=2", "--set: [wheel.01]: section numbers have no leading zeros");
    expect("[caption.1000]\nt = 1\ntext = a\n", NULL, "t.ini:1: [caption.1000]: at most 32 captions");
    nt_error err = { 0 };
    ENSURE_OK(load("[wheel.10]\naxis = 1 0 0\n", NULL, &err) == NT_ERR_INPUT ? NT_OK : NT_ERR_INTERNAL, &err);
    ENSURE(strstr(err.message, "wheel.1: missing") != NULL); /* wheel.10 is wheel ten, not a spelling of one */
}

static void test_duplicates_name_both_lines(void)
{
    expect("[scenario]\nduration = 1\nduration = 2\n", NULL,
           "t.ini:3: scenario.duration: given twice (first at line 2)");
    expect("[body]\nmass = 1\n[initial]\n[body]\nsize = 1 1 1\n", NULL,
           "t.ini:4: [body]: given twice (first at line 1)");
    expect("[wheel.1]\naxis = 0 0 1\nspeed = 10\nspeed_rpm = 100\n", NULL,
           "t.ini:4: wheel.1.speed_rpm: given twice: line 3 gave it as wheel.1.speed");
    expect("[orbit]\nradius = 7e6\naltitude = 5e5\n", NULL,
           "t.ini:3: orbit.altitude: given twice: line 2 gave it as orbit.radius");
    /* --set overrides the file: that is its purpose; and a later --set the earlier one. */
    nt_error err = { 0 };
    const char *sets[] = { "scenario.duration=3", "scenario.duration=4", "wheel.1.speed_rpm=50", NULL };
    ENSURE_OK(load("[scenario]\nduration = 1\n[wheel.1]\naxis = 0 0 1\nspeed = 10\n", sets, &err), &err);
    ENSURE_NEAR(sc.physics.duration, 4.0, 0.0);
    ENSURE(nt_scenario_key_line(&sc, "scenario.duration") == 0);
    ENSURE(nt_scenario_key_given(&sc, "wheel.1.speed"));
    /* Two parses into one scenario (a file on top of another) are not duplicates. */
    nt_scenario_default(&sc);
    ENSURE_OK(nt_scenario_parse(&sc, "a.ini", "[body]\nmass = 2\n", &err), &err);
    ENSURE_OK(nt_scenario_parse(&sc, "b.ini", "[body]\nmass = 3\n", &err), &err);
    ENSURE_NEAR(sc.physics.body.mass, 3.0, 0.0);
}

static void test_messages_name_the_key_as_written(void)
{
    expect("[wheel.1]\naxis = 0 0 1\nspeed = 1e6\n", NULL, "t.ini:3: wheel.1.speed: ");
    expect("[wheel.1]\naxis = 0 0 1\nspeed_rpm = 100\nmax_speed = 1\n", NULL, "t.ini:4: wheel.1.max_speed: ");
    expect("[wheel.1]\naxis = 0 0 1\nphase = inf\n", NULL, "t.ini:3: wheel.1.phase: ");
    expect("[initial]\nomega_rpm = 1e6 0 0\n", NULL, "t.ini:2: initial.omega_rpm: ");
    expect("[orbit]\naltitude = -7e6\n", NULL, "t.ini:2: orbit.altitude: ");
    expect("[wheel.1]\naxis = 0 0 1\n", "wheel.1.speed=1e9", "--set: wheel.1.speed: ");
}

static void test_options_are_blamed_on_the_option(void)
{
    nt_error err = { 0 };
    nt_scenario_default(&sc);
    ENSURE_OK(nt_scenario_parse(&sc, "t.ini", "[scenario]\nduration = 1\n", &err), &err);
    ENSURE_OK(nt_scenario_set_option(&sc, "--duration", "scenario.duration=1e8", &err), &err);
    ENSURE(nt_scenario_validate(&sc, &err) == NT_ERR_INPUT);
    ENSURE_MSG(strncmp(err.message, "--duration: scenario.duration: must be in (0, 1e+07]", 52) == 0, "got '%s'",
               err.message);
    /* through a study, as `render base.ini --duration 1e8` */
    FILE *f = fopen("record_base.ini", "w");
    ENSURE(f != NULL);
    fputs("[scenario]\ntitle = t\nduration = 1\n", f);
    fclose(f);
    nt_study_def def = nt_study_def_default();
    def.duration = 1e8;
    ENSURE(nt_study_load_scenario(&def, "record_base.ini", &sc, &err) == NT_ERR_INPUT);
    ENSURE_MSG(strncmp(err.message, "--duration: ", 12) == 0, "got '%s'", err.message);
    remove("record_base.ini");
}

static void test_a_composite_has_only_scenario(void)
{
    expect("[scenario]\npanes = direct retrograde\n[body]\nmass = 2\n", NULL, "t.ini:3: [body]: a composite");
    expect("[scenario]\npanes = direct retrograde\n\n[view]\ntheme = light\n", NULL, "t.ini:4: [view]: a composite");
    nt_error err = { 0 };
    const char *sets[] = { "view.theme=light", NULL }; /* --set applies to every pane */
    ENSURE_OK(load("[scenario]\ntitle = two\nduration = 3\npanes = direct retrograde\n", sets, &err), &err);
}

/* nt_scenario_parse from 8 threads at once, each on its own scenario, gives what one gives. */
#define THREADS 8
static nt_scenario serial[THREADS], parallel[THREADS];
static void *parse_preset(void *arg)
{
    int k = (int)(size_t)arg;
    const nt_preset *p = nt_preset_get(k % nt_preset_count());
    for (int rep = 0; rep < 20; rep++) {
        nt_scenario_default(&parallel[k]);
        if (nt_scenario_parse(&parallel[k], p->name, p->text, NULL) != NT_OK)
            return (void *)1;
    }
    return NULL;
}

static void test_parallel_parses(void)
{
    for (int k = 0; k < THREADS; k++) {
        const nt_preset *p = nt_preset_get(k % nt_preset_count());
        nt_scenario_default(&serial[k]);
        ENSURE(nt_scenario_parse(&serial[k], p->name, p->text, NULL) == NT_OK);
    }
    pthread_t th[THREADS];
    for (int k = 0; k < THREADS; k++)
        ENSURE(pthread_create(&th[k], NULL, parse_preset, (void *)(size_t)k) == 0);
    for (int k = 0; k < THREADS; k++) {
        void *rc = NULL;
        pthread_join(th[k], &rc);
        ENSURE(rc == NULL);
        ENSURE_MSG(memcmp(&serial[k], &parallel[k], sizeof serial[k]) == 0, "thread %d parsed %s differently", k,
                   serial[k].record.file);
    }
}

int main(void)
{
    RUN(test_every_key_of_the_largest_file);
    RUN(test_one_spelling_of_a_section_number);
    RUN(test_duplicates_name_both_lines);
    RUN(test_messages_name_the_key_as_written);
    RUN(test_options_are_blamed_on_the_option);
    RUN(test_a_composite_has_only_scenario);
    RUN(test_parallel_parses);
    return nt_test_finish();
}
