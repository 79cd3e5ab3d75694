/* nutate — running a sweep's points (see nutate/sweep.h): a task's batch, or every point not
 * yet done in N forked processes that take the next point from a shared counter. */
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS */
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "nutate/sim.h"
#include "sweep_internal.h"

static int leaf_int(const nt_json_doc *doc, const char *path, int fallback)
{
    const nt_json_leaf *l = nt_json_doc_find(doc, path, NULL);
    return l && !l->is_string ? atoi(l->value) : fallback;
}

nt_result nt_sweep_manifest_read(const char *dir, nt_sweep_info *info, nt_json_doc *doc, nt_error *err)
{
    char path[NT_PATH_MAX + 32];
    nt_sweep_path(path, sizeof path, dir, "manifest.json", -1, "");
    FILE *probe = fopen(path, "rb");
    if (!probe)
        return nt_error_set(err, NT_ERR_INPUT,
                            "%s: not a sweep directory (no manifest.json: plan it with `nutate "
                            "sweep BASE --vary ... -o %s`)",
                            dir, dir);
    fclose(probe);
    if (nt_json_doc_load(doc, path, err) != NT_OK)
        return err ? err->code : NT_ERR_INPUT;
    memset(info, 0, sizeof *info);
    info->point_count = leaf_int(doc, "point_count", -1);
    info->task_count = leaf_int(doc, "task_count", -1);
    info->points_per_task = leaf_int(doc, "points_per_task", -1);
    info->task_minutes = leaf_int(doc, "task_minutes", 0);
    const nt_json_leaf *l = nt_json_doc_find(doc, "point_cost_s", NULL);
    info->point_cost = l ? atof(l->value) : 0.0;
    l = nt_json_doc_find(doc, "render", NULL);
    if (!l || !nt_sweep_render_parse(l->value, &info->render))
        info->render = NT_SWEEP_RENDER_NONE;
    for (int a = 0; a < NT_SWEEP_MAX_AXES; a++) {
        char key[32];
        snprintf(key, sizeof key, "vary/%d/key", a);
        if (!(l = nt_json_doc_find(doc, key, NULL)))
            break;
        snprintf(info->keys[info->key_count++], sizeof info->keys[0], "%s", l->value);
    }
    if (info->point_count < 1 || info->point_count > NT_SWEEP_MAX_POINTS || info->points_per_task < 1 ||
        info->task_count != (info->point_count + info->points_per_task - 1) / info->points_per_task) {
        nt_json_doc_destroy(doc);
        return nt_error_set(err, NT_ERR_INPUT, "%s: point_count, task_count or points_per_task missing or wrong", path);
    }
    return NT_OK;
}

nt_result nt_sweep_info_read(const char *dir, nt_sweep_info *info, nt_error *err)
{
    if (!dir || !info)
        return nt_error_set(err, NT_ERR_INPUT, "nt_sweep_info_read: NULL argument");
    nt_json_doc doc;
    nt_result r = nt_sweep_manifest_read(dir, info, &doc, err);
    if (r == NT_OK)
        nt_json_doc_destroy(&doc);
    return r;
}

/* Whether point i has a good result. */
bool nt_sweep_point_done(const char *dir, int index)
{
    char path[NT_PATH_MAX + 64];
    nt_sweep_path(path, sizeof path, dir, "results", index, ".json");
    nt_json_doc doc;
    if (nt_json_doc_load(&doc, path, NULL) != NT_OK)
        return false;
    const nt_json_leaf *l = nt_json_doc_find(&doc, "status", NULL);
    bool ok = l && strcmp(l->value, "ok") == 0;
    nt_json_doc_destroy(&doc);
    return ok;
}

static void tally_add(nt_sweep_tally *t, int index, nt_result r, bool skipped)
{
    if (skipped)
        t->skipped++;
    else if (r == NT_OK)
        t->done++;
    else {
        t->failed++;
        if (t->first_bad < 0)
            t->first_bad = index;
    }
}

nt_result nt_sweep_run_task(const char *dir, int task, nt_sweep_render render, nt_sweep_tally *tally, nt_error *err)
{
    nt_sweep_tally local = { .first_bad = -1 };
    if (tally)
        *tally = local;
    if (!dir)
        return nt_error_set(err, NT_ERR_INPUT, "nt_sweep_run_task: NULL directory");
    nt_sweep_info info;
    nt_json_doc doc;
    if (nt_sweep_manifest_read(dir, &info, &doc, err) != NT_OK)
        return err ? err->code : NT_ERR_INPUT;
    if (task < 0 || task >= info.task_count) {
        nt_json_doc_destroy(&doc);
        return nt_error_set(err, NT_ERR_INPUT, "--task %d: the sweep has tasks 0 to %d", task, info.task_count - 1);
    }
    if (render == NT_SWEEP_RENDER_DEFAULT)
        render = info.render;
    nt_result first = NT_OK;
    int end = (task + 1) * info.points_per_task;
    for (int i = task * info.points_per_task; i < end && i < info.point_count; i++) {
        if (nt_sweep_point_done(dir, i)) {
            tally_add(&local, i, NT_OK, true);
            continue;
        }
        nt_error perr = { 0 };
        nt_result r = nt_sweep_point_run(dir, &doc, i, render, &perr);
        if (r == NT_ERR_INTERRUPTED) {
            first = nt_error_set(err, r, "%s", perr.message);
            break;
        }
        tally_add(&local, i, r, false);
        if (r != NT_OK && first == NT_OK)
            first = nt_error_set(err, r, "%s", perr.message);
    }
    nt_json_doc_destroy(&doc);
    if (tally)
        *tally = local;
    return first;
}

/* ---- Local processes ---------------------------------------------------------------------- */

typedef struct shared {
    int next;     /* the next point to take */
    int finished; /* points finished (skipped ones too) */
    int done, skipped, failed;
    int first_bad;
    nt_result first_code;
    char first_message[NT_ERROR_MESSAGE_MAX];
} shared;

static void child(const char *dir, const nt_json_doc *doc, const nt_sweep_info *info, nt_sweep_render render,
                  shared *sh)
{
    for (;;) {
        int i = __atomic_fetch_add(&sh->next, 1, __ATOMIC_SEQ_CST);
        if (i >= info->point_count)
            break;
        if (nt_sweep_point_done(dir, i)) {
            __atomic_fetch_add(&sh->skipped, 1, __ATOMIC_SEQ_CST);
            __atomic_fetch_add(&sh->finished, 1, __ATOMIC_SEQ_CST);
            continue;
        }
        nt_error perr = { 0 };
        nt_result r = nt_sweep_point_run(dir, doc, i, render, &perr);
        if (r == NT_ERR_INTERRUPTED)
            _exit(130);
        if (r == NT_OK)
            __atomic_fetch_add(&sh->done, 1, __ATOMIC_SEQ_CST);
        else if (__atomic_fetch_add(&sh->failed, 1, __ATOMIC_SEQ_CST) == 0) {
            sh->first_bad = i;
            sh->first_code = r;
            snprintf(sh->first_message, sizeof sh->first_message, "%s", perr.message);
        }
        __atomic_fetch_add(&sh->finished, 1, __ATOMIC_SEQ_CST);
    }
    _exit(0);
}

nt_result nt_sweep_run_local(const char *dir, int jobs, nt_sweep_render render, nt_sweep_progress_fn progress,
                             void *user, nt_sweep_tally *tally, nt_error *err)
{
    if (tally)
        *tally = (nt_sweep_tally){ .first_bad = -1 };
    if (!dir)
        return nt_error_set(err, NT_ERR_INPUT, "nt_sweep_run_local: NULL directory");
    nt_sweep_info info = { 0 };
    nt_json_doc doc = { 0 };
    if (nt_sweep_manifest_read(dir, &info, &doc, err) != NT_OK)
        return err ? err->code : NT_ERR_INPUT;
    if (render == NT_SWEEP_RENDER_DEFAULT)
        render = info.render;
    if (jobs <= 0) {
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        jobs = n > 0 ? (int)n : 1;
    }
    if (jobs > info.point_count)
        jobs = info.point_count;
    shared *sh = mmap(NULL, sizeof *sh, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (sh == MAP_FAILED) {
        nt_json_doc_destroy(&doc);
        return nt_error_set(err, NT_ERR_NOMEM, "sweep: cannot share memory with the workers: %s", strerror(errno));
    }
    memset(sh, 0, sizeof *sh);
    sh->first_bad = -1;
    pid_t pids[256];
    int started = 0;
    if (jobs > 256)
        jobs = 256;
    fflush(NULL);
    nt_result r = NT_OK;
    for (; started < jobs; started++) {
        pid_t pid = fork();
        if (pid == 0)
            child(dir, &doc, &info, render, sh);
        if (pid < 0) {
            r = nt_error_set(err, NT_ERR_IO, "sweep: cannot start a worker: %s", strerror(errno));
            break;
        }
        pids[started] = pid;
    }
    int running = started, interrupted = 0;
    long ticks = 0;
    while (running > 0) {
        int status;
        pid_t pid = waitpid(-1, &status, WNOHANG);
        if (pid > 0) {
            running--;
            for (int k = 0; k < started; k++)
                if (pids[k] == pid)
                    pids[k] = 0; /* reaped: its number may be reused, never signal it */
            if ((WIFEXITED(status) && WEXITSTATUS(status) != 0) || WIFSIGNALED(status))
                interrupted = 1;
            continue;
        }
        if (pid < 0 && errno != EINTR)
            break;
        /* Reaped within 5 ms of a worker's end (a sweep of cheap points is over in a fraction
         * of a second); progress 5 times a second. */
        bool report = ++ticks % 40 == 0;
        if (report && progress && !progress(__atomic_load_n(&sh->finished, __ATOMIC_SEQ_CST), info.point_count, user) &&
            !interrupted) {
            interrupted = 1;
            for (int k = 0; k < started; k++)
                if (pids[k] > 0)
                    kill(pids[k], SIGTERM);
        }
        struct timespec ts = { 0, 5 * 1000 * 1000 };
        nanosleep(&ts, NULL);
    }
    if (progress)
        progress(sh->finished, info.point_count, user);
    if (tally)
        *tally = (nt_sweep_tally){
            .done = sh->done, .skipped = sh->skipped, .failed = sh->failed, .first_bad = sh->first_bad
        };
    if (r == NT_OK && interrupted)
        r = nt_error_set(err, NT_ERR_INTERRUPTED, "sweep: stopped; %d of %d points finished (run again to go on)",
                         sh->finished, info.point_count);
    else if (r == NT_OK && sh->failed > 0)
        r = nt_error_set(err, sh->first_code, "%d point%s failed, the first: %s", sh->failed,
                         sh->failed == 1 ? "" : "s", sh->first_message);
    munmap(sh, sizeof *sh);
    nt_json_doc_destroy(&doc);
    return r;
}
