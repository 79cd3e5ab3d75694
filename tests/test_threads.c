/* nutate — the thread rules the headers state, held by four threads at once (and checked by
 * the ThreadSanitizer stage of .ci/run, which runs this program):
 *   - parses: each thread loads, overrides and validates its own scenario (a preset and a text
 *     of its own), builds its model and integrates it; each result equals the same work done
 *     on one thread, to the bit;
 *   - renders: each thread draws a still with a frame renderer of its own (its own GL
 *     context), and its pixels equal the one-thread render's;
 *   - the process-wide callbacks: one thread sets the log and cancel callbacks over and over
 *     while the others log and integrate, and every message reaches a callback whole;
 *   - nt_plot_kind_list, filled once: every thread gets the same pointer and text. */
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nt_test.h"
#include "nutate/frame.h"
#include "nutate/pane.h"
#include "nutate/scenario.h"
#include "nutate/sim.h"
#include "nutate/view.h"

enum { THREADS = 4, SAMPLES = 200, W = 96, H = 54 };

static const char *const presets[THREADS] = { "direct", "retrograde", "dzhanibekov", "explorer1" };

typedef struct job {
    int index;
    bool render;
    nt_result result;
    char message[NT_ERROR_MESSAGE_MAX];
    nt_sample last;
    const char *kinds;
    nt_image still;
} job;

static pthread_barrier_t g_start;
static atomic_int g_logged;
static atomic_bool g_stop_setting;

static void count_log(nt_log_level level, const char *message, void *user)
{
    (void)level;
    if (message && strncmp(message, "thread ", 7) == 0 && user)
        atomic_fetch_add((atomic_int *)user, 1);
}

static bool never_stop(void *user)
{
    (void)user;
    return false;
}

static void work(job *j)
{
    static nt_scenario sc[THREADS];
    nt_scenario *s = &sc[j->index];
    nt_error err = { 0 };
    char text[256];
    snprintf(text, sizeof text, "[scenario]\nduration = %d\n[view]\nshow_cones = %s\n", 4 + j->index,
             j->index % 2 ? "true" : "false");
    nt_model *model = NULL;
    nt_trajectory traj = { 0 };
    j->result = nt_scenario_load(s, presets[j->index], &err);
    if (j->result == NT_OK)
        j->result = nt_scenario_parse(s, "thread.ini", text, &err);
    if (j->result == NT_OK)
        j->result = nt_scenario_set(s, "view.trace_seconds=2", &err);
    if (j->result == NT_OK)
        j->result = nt_scenario_validate(s, &err);
    if (j->result == NT_OK)
        j->result = nt_model_create(&s->physics, &model, &err);
    if (j->result == NT_OK)
        j->result = nt_trajectory_compute(model, s->physics.duration / (SAMPLES - 1), SAMPLES, &traj, &err);
    if (j->result == NT_OK)
        j->last = traj.samples[traj.count - 1];
    nt_log(NT_LOG_INFO, "thread %d integrated %s", j->index, presets[j->index]);
    j->kinds = nt_plot_kind_list();
    if (j->result == NT_OK && j->render) {
        nt_frame_def def = nt_frame_def_default();
        def.width = W;
        def.height = H;
        def.msaa_samples = 1;
        nt_frame_renderer *fr = NULL;
        j->result = nt_frame_renderer_create(&def, &fr, &err);
        nt_pane pane = { s, model, &traj };
        if (j->result == NT_OK)
            j->result = nt_frame_render(fr, &pane, 1, 0.5 * s->physics.duration, &j->still, &err);
        nt_frame_renderer_destroy(fr);
    }
    snprintf(j->message, sizeof j->message, "%s", err.message);
    nt_trajectory_destroy(&traj);
    nt_model_destroy(model);
}

static void *run(void *arg)
{
    pthread_barrier_wait(&g_start);
    work(arg);
    return NULL;
}

static void *keep_setting(void *arg)
{
    (void)arg;
    pthread_barrier_wait(&g_start);
    while (!atomic_load(&g_stop_setting)) {
        nt_log_set_callback(count_log, &g_logged);
        nt_sim_set_cancel(never_stop, NULL);
        nt_sim_set_cancel(NULL, NULL);
    }
    return NULL;
}

static void check_same(const job *one, const job *many, bool render)
{
    for (int i = 0; i < THREADS; i++) {
        ENSURE_MSG(one[i].result == NT_OK && many[i].result == NT_OK, "%s: %s / %s", presets[i], one[i].message,
                   many[i].message);
        ENSURE_MSG(memcmp(&one[i].last, &many[i].last, sizeof one[i].last) == 0,
                   "%s: the last sample differs between one thread and four", presets[i]);
        ENSURE(many[i].kinds == one[0].kinds && strcmp(many[i].kinds, one[0].kinds) == 0);
        if (render) {
            const nt_image *a = &one[i].still, *b = &many[i].still;
            ENSURE(a->width == W && b->width == W && a->height == H && b->height == H);
            bool same = true;
            for (int y = 0; y < H && same; y++)
                same = memcmp(nt_image_row(a, y), nt_image_row(b, y), 4 * (size_t)W) == 0;
            ENSURE_MSG(same, "%s: the still drawn on four threads differs from the one-thread still", presets[i]);
        }
    }
}

static void test_parallel(bool render)
{
    job one[THREADS], many[THREADS];
    memset(one, 0, sizeof one);
    memset(many, 0, sizeof many);
    pthread_barrier_init(&g_start, NULL, 1);
    for (int i = 0; i < THREADS; i++) {
        one[i] = (job){ .index = i, .render = render };
        work(&one[i]);
    }
    pthread_barrier_destroy(&g_start);

    atomic_store(&g_logged, 0);
    atomic_store(&g_stop_setting, false);
    nt_log_set_callback(count_log, &g_logged);
    pthread_t t[THREADS + 1];
    pthread_barrier_init(&g_start, NULL, THREADS + 1);
    for (int i = 0; i < THREADS; i++) {
        many[i] = (job){ .index = i, .render = render };
        ENSURE(pthread_create(&t[i], NULL, run, &many[i]) == 0);
    }
    ENSURE(pthread_create(&t[THREADS], NULL, keep_setting, NULL) == 0);
    for (int i = 0; i < THREADS; i++)
        pthread_join(t[i], NULL);
    atomic_store(&g_stop_setting, true);
    pthread_join(t[THREADS], NULL);
    pthread_barrier_destroy(&g_start);
    nt_log_set_callback(NULL, NULL);
    ENSURE_MSG(atomic_load(&g_logged) == THREADS, "%d of %d messages reached the log callback", atomic_load(&g_logged),
               THREADS);
    check_same(one, many, render);
    for (int i = 0; i < THREADS; i++) {
        nt_image_destroy(&one[i].still);
        nt_image_destroy(&many[i].still);
    }
}

static void test_parses(void)
{
    test_parallel(false);
}
static void test_renders(void)
{
    test_parallel(true);
}

int main(void)
{
    RUN(test_parses);
    RUN(test_renders);
    return nt_test_finish();
}
