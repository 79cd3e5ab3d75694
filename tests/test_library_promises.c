/* nutate — the library keeps its promises whoever calls it, with no help from the command:
 *   - GSL reports, never aborts: this program never touches GSL's error handler, yet a GSL
 *     domain error inside the library (the Jacobi functions with parameter m = 2 > 1, from a
 *     hand-made nt_elliptic_motion) comes back as NaN from four threads at once, and the process
 *     lives (src/core/gsl_quiet.c; GSL's default handler would abort() here);
 *   - the preset table is filled once, safely, when eight threads ask for it at the same time:
 *     every thread sees the whole table (the embedded count, each with its description), the
 *     same pointers as every other (src/scenario/presets.c). */
#include <pthread.h>
#include <string.h>

#include "core/embedded.h"
#include "nt_test.h"
#include "nutate/analytic.h"
#include "nutate/scenario.h"

enum { THREADS = 8, MAX_PRESETS = 64 };

static pthread_barrier_t g_start;

typedef struct seen {
    int count;
    const nt_preset *presets[MAX_PRESETS];
    nt_vec3 omega;
} seen;

static void *ask_gsl(void *arg)
{
    seen *s = arg;
    nt_elliptic_motion m;
    memset(&m, 0, sizeof m);
    m.kind = NT_POLHODE_MINOR;
    m.k2 = 2.0; /* outside [0, 1]: gsl_sf_elljac_e reports GSL_EDOM through the handler */
    m.quarter = 1.0;
    m.rate = 1.0;
    m.cn_axis = 0;
    m.dn_axis = 2;
    for (int i = 0; i < 3; i++)
        m.amp[i] = m.sign[i] = 1.0;
    pthread_barrier_wait(&g_start);
    s->omega = nt_elliptic_omega(&m, 0.5);
    return NULL;
}

static void *ask_presets(void *arg)
{
    seen *s = arg;
    pthread_barrier_wait(&g_start);
    s->count = nt_preset_count();
    for (int i = 0; i < s->count && i < MAX_PRESETS; i++)
        s->presets[i] = nt_preset_get(i);
    return NULL;
}

static void race(void *(*fn)(void *), int threads, seen *out)
{
    pthread_t t[THREADS];
    pthread_barrier_init(&g_start, NULL, (unsigned)threads);
    for (int i = 0; i < threads; i++)
        ENSURE(pthread_create(&t[i], NULL, fn, &out[i]) == 0);
    for (int i = 0; i < threads; i++)
        pthread_join(t[i], NULL);
    pthread_barrier_destroy(&g_start);
}

static void test_gsl_domain_error_is_nan(void)
{
    seen s[4];
    memset(s, 0, sizeof s);
    race(ask_gsl, 4, s);
    for (int i = 0; i < 4; i++)
        ENSURE_MSG(isnan(s[i].omega.x) && isnan(s[i].omega.y) && isnan(s[i].omega.z),
                   "thread %d: omega (%g, %g, %g), want NaN", i, s[i].omega.x, s[i].omega.y, s[i].omega.z);
}

static void test_presets_from_threads(void)
{
    static seen s[THREADS];
    race(ask_presets, THREADS, s);
    int want = nt_embedded_presets_count < MAX_PRESETS ? nt_embedded_presets_count : MAX_PRESETS;
    ENSURE(want >= 7); /* the .ini files of examples/ */
    for (int i = 0; i < THREADS; i++) {
        ENSURE_MSG(s[i].count == want, "thread %d saw %d presets, want %d", i, s[i].count, want);
        for (int k = 0; k < want && k < s[i].count; k++) {
            ENSURE_MSG(s[i].presets[k] == s[0].presets[k], "thread %d preset %d differs", i, k);
            ENSURE_MSG(s[i].presets[k] && s[i].presets[k]->description[0] != 0, "thread %d preset %d: no description",
                       i, k);
        }
    }
    ENSURE(nt_preset_find("retrograde") != NULL);
}

int main(void)
{
    RUN(test_gsl_domain_error_is_nan);
    RUN(test_presets_from_threads);
    return nt_test_finish();
}
