/* nutate — the analysis behind `info` (src/study/analysis.c) and the JSON writer
 * (src/output/json.c) called from C: closed forms against hand-computed values, the JSON's
 * bytes, and UTF-8 validity whatever bytes a title holds. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nt_test.h"
#include "nt_test_study.h"
#include "nutate/analysis.h"
#include "nutate/json.h"
#include "nutate/study.h"

typedef struct membuf {
    char *buf;
    size_t len;
    FILE *f;
} membuf;

static void mb_open(membuf *m)
{
    m->f = open_memstream(&m->buf, &m->len);
}
static const char *mb_close(membuf *m)
{
    fclose(m->f);
    return m->buf;
}

static const char *string_json(const char *s, membuf *m)
{
    mb_open(m);
    nt_json_write_string(m->f, s);
    return mb_close(m);
}

static void test_strings(void)
{
    membuf m;
    /* Escapes, and well-formed UTF-8 (2, 3 and 4 bytes) passed through as it is. */
    ENSURE(strcmp(string_json("a\"b\\c\n\x01", &m), "\"a\\\"b\\\\c\\u000a\\u0001\"") == 0);
    free(m.buf);
    ENSURE(strcmp(string_json("\xc3\xa9\xe2\x82\xac\xf0\x9f\x9b\xb0", &m),
                  "\"\xc3\xa9\xe2\x82\xac\xf0\x9f\x9b\xb0\"") == 0);
    free(m.buf);
    /* Latin-1 e-acute, a truncated sequence, an overlong '/', a surrogate, past U+10FFFF, a
     * stray continuation byte: each offending byte becomes one escaped U+FFFD. */
    ENSURE_MSG(strcmp(string_json("caf\xe9", &m), "\"caf\\ufffd\"") == 0, "%s", m.buf);
    free(m.buf);
    ENSURE_MSG(strcmp(string_json("\xe2\x82", &m), "\"\\ufffd\\ufffd\"") == 0, "%s", m.buf);
    free(m.buf);
    ENSURE_MSG(strcmp(string_json("\xc0\xaf", &m), "\"\\ufffd\\ufffd\"") == 0, "%s", m.buf);
    free(m.buf);
    ENSURE_MSG(strcmp(string_json("\xed\xa0\x80", &m), "\"\\ufffd\\ufffd\\ufffd\"") == 0, "%s", m.buf);
    free(m.buf);
    ENSURE_MSG(strcmp(string_json("\xf4\x90\x80\x80", &m), "\"\\ufffd\\ufffd\\ufffd\\ufffd\"") == 0, "%s", m.buf);
    free(m.buf);
    ENSURE_MSG(strcmp(string_json("\x80x", &m), "\"\\ufffdx\"") == 0, "%s", m.buf);
    free(m.buf);
}

static void test_numbers_and_structure(void)
{
    membuf m;
    mb_open(&m);
    nt_json j = nt_json_def_default(m.f);
    nt_json_open(&j, NULL, '{');
    nt_json_num(&j, "a", 0.1);
    nt_json_num(&j, "nan", NAN);
    nt_json_num(&j, "negzero", -0.0);
    nt_json_int(&j, "n", -3);
    nt_json_bool(&j, "b", true);
    nt_json_vec(&j, "v", (nt_vec3){ 1, 2, INFINITY });
    nt_json_open(&j, "list", '[');
    nt_json_open(&j, NULL, '{');
    nt_json_str(&j, "s", "x");
    nt_json_close(&j, '}');
    nt_json_close(&j, ']');
    nt_json_open(&j, "empty", '{');
    nt_json_close(&j, '}');
    nt_json_close(&j, '}');
    /* Members of an array's objects are indented one level deeper than the array's key (as
     * `info --json` has always written its wheels). */
    const char *want = "{\n  \"a\": 0.10000000000000001,\n  \"nan\": null,\n  \"negzero\": 0,\n  \"n\": -3,\n"
                       "  \"b\": true,\n  \"v\": [1, 2, null],\n  \"list\": [{\n      \"s\": \"x\"\n    }],\n"
                       "  \"empty\": {}\n}";
    const char *got = mb_close(&m);
    ENSURE_MSG(strcmp(got, want) == 0, "got\n%s", got);
    free(m.buf);
    /* compare --json's numbers: 10 significant digits. */
    mb_open(&m);
    nt_json_write_number(m.f, 1.0 / 3.0, 10);
    ENSURE(strcmp(mb_close(&m), "0.3333333333") == 0);
    free(m.buf);
}

/* retrograde: an oblate cylinder (C > A): retrograde precession, inertial rate |h| / A (the
 * closed form of docs/physics.md) to rounding; a rigid torque-free body, so an elliptic record. */
static void test_retrograde(void)
{
    nt_analysis a;
    nt_error err = { 0 };
    ENSURE_OK(nt_analysis_compute(load("retrograde"), false, &a, &err), &err);
    ENSURE(a.spin.precession == NT_PRECESSION_RETROGRADE);
    ENSURE(a.spin.axial_inertia > a.spin.transverse_inertia);
    ENSURE_REL(a.spin.inertial_rate, a.spin.h_norm / a.spin.transverse_inertia, 1e-12);
    ENSURE(a.rigid_torque_free && a.has_elliptic && !a.has_gg);
    ENSURE(strcmp(nt_analysis_axis_kind(&a), "major") == 0);
    ENSURE(a.events.count == 0);
    nt_analysis_destroy(&a);
}

/* dzhanibekov spins near the intermediate axis, and its run has the flip as an event. */
static void test_dzhanibekov_events(void)
{
    nt_analysis a;
    nt_error err = { 0 };
    ENSURE_OK(nt_analysis_compute(load("dzhanibekov"), true, &a, &err), &err);
    ENSURE(strcmp(nt_analysis_axis_kind(&a), "intermediate") == 0);
    ENSURE(a.events.count > 0);
    membuf m;
    mb_open(&m);
    nt_json j = nt_json_def_default(m.f);
    nt_json_open(&j, NULL, '{');
    nt_analysis_write_json(&j, &a);
    nt_json_close(&j, '}');
    const char *got = mb_close(&m);
    ENSURE(strstr(got, "\"axis_kind\": \"intermediate\"") != NULL);
    ENSURE(strstr(got, "\"events\": [{") != NULL);
    ENSURE(got[strlen(got) - 1] == '}');
    free(m.buf);
    nt_analysis_destroy(&a);
}

/* gravity-gradient has an orbit: the stability analysis is present, at a positive orbital rate. */
static void test_gravity_gradient(void)
{
    nt_analysis a;
    nt_error err = { 0 };
    const nt_scenario *sc = load("gravity-gradient");
    ENSURE_OK(nt_analysis_compute(sc, false, &a, &err), &err);
    ENSURE(a.has_gg);
    ENSURE(a.gg.orbital_rate > 0.0);
    nt_analysis_destroy(&a);
}

int main(void)
{
    RUN(test_strings);
    RUN(test_numbers_and_structure);
    RUN(test_retrograde);
    RUN(test_dzhanibekov_events);
    RUN(test_gravity_gradient);
    return nt_test_finish();
}
