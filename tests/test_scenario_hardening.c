/* Hostile input to the scenario module and the simulation, pinned (docs/scenario.md "Limits"):
 * long lines up to the stated limit, text keys that are not UTF-8, values outside the physical
 * ranges rejected as bad input with their key (what validates builds a model), messages that
 * stay printable, and runs that stop: on the cancel flag within one step, and by the work
 * bound long before a stiff scenario would finish. */
#include <stdlib.h>
#include <string.h>

#include "nt_test.h"
#include "nutate/scenario.h"
#include "nutate/sim.h"

static nt_scenario sc;

static nt_result parse_sets(const char *text, const char *const *sets, nt_error *err)
{
    nt_scenario_default(&sc);
    nt_result r = nt_scenario_parse(&sc, "t.ini", text, err);
    for (int k = 0; r == NT_OK && sets && sets[k]; k++)
        r = nt_scenario_set(&sc, sets[k], err);
    if (r == NT_OK)
        r = nt_scenario_validate(&sc, err);
    return r;
}

static void expect_error(const char *text, const char *set, const char *prefix, const char *word)
{
    const char *sets[] = { set, NULL };
    nt_error err = { 0 };
    nt_result r = parse_sets(text, sets, &err);
    ENSURE_MSG(r == NT_ERR_INPUT, "expected bad input for %.60s / %s (got %d: %s)", text, set ? set : "-", (int)r,
               err.message);
    ENSURE_MSG(strncmp(err.message, prefix, strlen(prefix)) == 0, "message '%s' should start with '%s'", err.message,
               prefix);
    ENSURE_MSG(strstr(err.message, word) != NULL, "message '%s' should mention '%s'", err.message, word);
}

/* A file whose line `line` is `prefix` then `fill` up to `length` bytes. */
static char *line_of(const char *head, const char *prefix, size_t length, const char *tail)
{
    size_t hl = strlen(head), pl = strlen(prefix), tl = strlen(tail);
    char *t = malloc(hl + length + tl + 2);
    memcpy(t, head, hl);
    memcpy(t + hl, prefix, pl);
    memset(t + hl + pl, 'x', length - pl);
    t[hl + length] = '\n';
    memcpy(t + hl + length + 1, tail, tl + 1);
    return t;
}

/* Debian's libinih has a 200-byte line buffer: lines up to the stated 8190 bytes must parse,
 * titles up to their 255 bytes, comments of any length up to the line limit. */
static void test_long_lines_up_to_the_limit(void)
{
    nt_error err = { 0 };
    size_t lengths[] = { 199, 1000, 8000, NT_SCENARIO_MAX_LINE };
    for (int i = 0; i < 4; i++) {
        char *t = line_of("[scenario]\n", "# ", lengths[i], "duration = 7\n");
        ENSURE_OK(parse_sets(t, NULL, &err), &err);
        ENSURE_NEAR(sc.physics.duration, 7.0, 0.0);
        ENSURE(nt_scenario_key_line(&sc, "scenario.duration") == 3); /* the line count is right after it */
        free(t);
        t = line_of("[scenario]\n", "description = ", lengths[i] < 255 ? lengths[i] : 250, "");
        ENSURE_OK(parse_sets(t, NULL, &err), &err);
        free(t);
    }
    char *t = line_of("[scenario]\n", "title = ", 199, "");
    ENSURE_OK(parse_sets(t, NULL, &err), &err);
    ENSURE(strlen(sc.title) == 199 - 8);
    free(t);
    t = line_of("[scenario]\n", "title = ", 1000, "");
    expect_error(t, NULL, "t.ini:2: scenario.title:", "at most 255 bytes");
    free(t);
    t = line_of("[scenario]\n", "# ", NT_SCENARIO_MAX_LINE + 1, "");
    expect_error(t, NULL, "t.ini:2:", "line longer than 8190");
    free(t);
}

static void test_text_keys_are_utf8(void)
{
    expect_error("[scenario]\ntitle = a\xff"
                 "b\n",
                 NULL, "t.ini:2: scenario.title:", "not valid UTF-8");
    expect_error("[scenario]\ndescription = \xc0\xaf\n", NULL, "t.ini:2: scenario.description:", "not valid UTF-8");
    expect_error("[scenario]\ntitle = \xed\xa0\x80\n", NULL, "t.ini:2: scenario.title:", "not valid UTF-8");
    expect_error("[scenario]\ntitle = cut \xe2\x80\n", NULL, "t.ini:2: scenario.title:", "not valid UTF-8");
    expect_error("[scenario]\ntitle = a\x1b[2Jb\n", NULL, "t.ini:2: scenario.title:", "control character 0x1b");
    expect_error("", "scenario.title=a\xfe", "--set: scenario.title:", "not valid UTF-8");
    nt_error err = { 0 };
    ENSURE_OK(parse_sets("[scenario]\ntitle = Précession \xe2\x9c\x93 \xf0\x9f\x9b\xb0\n", NULL, &err), &err);
    /* set directly through the C API, the validation pass catches it */
    nt_scenario_default(&sc);
    memcpy(sc.title, "x\xff", 3);
    ENSURE(nt_scenario_validate(&sc, &err) == NT_ERR_INPUT && strstr(err.message, "scenario.title"));
}

/* Every rejection names its key; what validates, the model accepts (the fuzzer's invariant,
 * fuzz/fuzz_scenario.c, over the inputs it found: fuzz/regressions/scenario). */
static void test_ranges_name_their_key(void)
{
    expect_error("", "body.mass=1e308", "--set: body.mass:", "up to 1e+09 kg");
    expect_error("[body]\nsize = 1 2e6 1\n", NULL, "t.ini:2: body.size:", "up to 10000 m");
    expect_error("[body]\ninertia = 1e300 1e300 1e300\n", NULL, "t.ini:2: body.inertia:", "up to 1e+15");
    expect_error("", "damper.damping=1e308", "--set: damper.damping:", "time constant");
    expect_error("", "damper.inertia=1e-300", "--set: damper.inertia:", "raise damper.inertia");
    expect_error("", "integrator.step=1e-300", "--set: integrator.step:", "more than the limit of 1e+08");
    expect_error("[integrator]\nmethod = rk4\nstep = 2e-8\n", NULL, "t.ini:3: integrator.step:", "1e+09 steps");
    /* the hull's 1e-15 is lost against the wheel's 1e3 in double: the model's matrix is singular */
    expect_error("[body]\ninertia = 1e-15 1e-15 1e-15\n[wheel.1]\naxial_inertia = 1e3\ntransverse_inertia = 1e3\n",
                 NULL, "t.ini:4: wheel.1.axial_inertia:", "fit inside the hull");
    expect_error("[wheel.1]\nfriction = 1e10\n", NULL, "t.ini:2: wheel.1.friction:", "time constant");
    expect_error("[integrator]\natol = 1e-300\n", NULL, "t.ini:2: integrator.atol:", "1e-30");
    /* what validates builds a model and starts its integrator */
    const char *sets[] = { "body.mass=1e9", "damper.inertia=0.01", "damper.damping=1e3", "integrator.step=2e-7", NULL };
    nt_error err = { 0 };
    ENSURE_OK(parse_sets("", sets, &err), &err);
    nt_model *m = NULL;
    nt_sim *s = NULL;
    ENSURE_OK(nt_model_create(&sc.physics, &m, &err), &err);
    ENSURE_OK(nt_sim_create(m, &s, &err), &err);
    nt_sim_destroy(s);
    nt_model_destroy(m);
}

/* Messages quote the input: control characters come out as \xNN, a long message is cut with
 * "…" and still says why. */
static void test_messages_stay_printable(void)
{
    expect_error("[bo\x1b]dy]\n", NULL, "t.ini:1: [bo\\x1b]:", "unknown section");
    expect_error("[body]\nmass = 1\x07\n", NULL, "t.ini:2: body.mass:", "'1\\x07' is not a number");
    static char big[5000];
    memset(big, 'x', sizeof big - 1);
    memcpy(big, "scenario.title=", 15);
    expect_error("", big, "--set: scenario.title:", "4984 bytes long: at most 255");
    memcpy(big, "scenario.tixx", 13);
    big[20] = '=';
    nt_error err = { 0 };
    nt_scenario_default(&sc);
    ENSURE(nt_scenario_set(&sc, big + 21, &err) == NT_ERR_INPUT);
    ENSURE_MSG(strncmp(err.message, "--set: expected SECTION.KEY=VALUE", 33) == 0, "%s", err.message);
    size_t n = strlen(err.message);
    ENSURE_MSG(n >= 3 && strcmp(err.message + n - 3, "\xe2\x80\xa6") == 0, "cut visibly: ...%s", err.message + n - 10);
    char out[16];
    ENSURE(nt_text_escape(out, sizeof out, "a\nb\xff") == 10 && strcmp(out, "a\\x0ab\\xff") == 0);
    ENSURE(nt_text_escape(out, sizeof out, "0123456789abcdefgh") == 15 && strcmp(out, "0123456789ab\xe2\x80\xa6") == 0);
}

static bool read_flag(void *user)
{
    return *(const bool *)user;
}

static void test_cancel_flag_stops_within_a_step(void)
{
    nt_error err = { 0 };
    ENSURE_OK(nt_scenario_load(&sc, "dzhanibekov", &err), &err);
    nt_model *m = NULL;
    nt_sim *s = NULL;
    ENSURE_OK(nt_model_create(&sc.physics, &m, &err), &err);
    ENSURE_OK(nt_sim_create(m, &s, &err), &err);
    static bool flag;
    nt_sim_set_cancel(read_flag, &flag);
    nt_sample out;
    ENSURE_OK(nt_sim_advance(s, 1.0, &out, &err), &err);
    long before = nt_sim_get_stats(s).steps;
    flag = true;
    ENSURE(nt_sim_advance(s, sc.physics.duration, &out, &err) == NT_ERR_INTERRUPTED);
    ENSURE(nt_sim_get_stats(s).steps == before); /* not one step more */
    flag = false;
    ENSURE_OK(nt_sim_advance(s, 2.0, &out, &err), &err); /* cleared, it goes on */
    nt_sim_set_cancel(NULL, NULL);
    nt_sim_destroy(s);
    nt_model_destroy(m);
}

/* body.inertia = 1e-12 1e6 1e6 is a valid needle, but its spin about the thin axis makes the
 * step ~1e-9 s: 20 s would take ~1e10 steps (days). The run stops after one work window (16384
 * steps) with the step, the time and the keys to change, instead. */
static void test_work_bound_stops_a_stiff_run_early(void)
{
    const char *sets[] = { "body.inertia=1e-12 1e6 1e6", NULL };
    nt_error err = { 0 };
    ENSURE_OK(parse_sets("[initial]\nomega = 0.3 0 2\n", sets, &err), &err);
    nt_model *m = NULL;
    nt_sim *s = NULL;
    ENSURE_OK(nt_model_create(&sc.physics, &m, &err), &err);
    ENSURE_OK(nt_sim_create(m, &s, &err), &err);
    nt_sample out;
    nt_result r = nt_sim_advance(s, 1.0, &out, &err);
    ENSURE_MSG(r == NT_ERR_NUMERIC, "got %d: %s", (int)r, err.message);
    ENSURE_MSG(strstr(err.message, "the step fell to") && strstr(err.message, "body.inertia") &&
                   strstr(err.message, "limit of 1e+08"),
               "%s", err.message);
    ENSURE_MSG(nt_sim_get_stats(s).steps <= 2 * 16384, "stopped after %ld steps", nt_sim_get_stats(s).steps);
    nt_sim_destroy(s);
    nt_model_destroy(m);
}

int main(void)
{
    RUN(test_long_lines_up_to_the_limit);
    RUN(test_text_keys_are_utf8);
    RUN(test_ranges_name_their_key);
    RUN(test_messages_stay_printable);
    RUN(test_cancel_flag_stops_within_a_step);
    RUN(test_work_bound_stops_a_stiff_run_early);
    return nt_test_finish();
}
