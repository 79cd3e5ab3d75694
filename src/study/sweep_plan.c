/* nutate — planning a sweep (see nutate/sweep.h): the axes' values, the grid or the Latin
 * hypercube, each point's resolved scenario (the base's text with the varied keys rewritten in
 * place), every point validated before anything is written, then the manifest, the points, the
 * GNU parallel job list and the Slurm array script. */
#define _XOPEN_SOURCE 700 /* realpath */
#include "nutate/sweep.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "nutate/analytic.h"
#include "nutate/atomic_file.h"
#include "nutate/format.h"
#include "nutate/json.h"
#include "sweep_internal.h"

#define DEFAULT_MAX_TASKS 1000
/* CPU s a point costs beyond its steps, and one step of the fully coupled model (DOP853, a
 * 2-core EPYC guest: docs/benchmarks.md); the gyrostat's steps are cheaper, so this bounds it. */
#define POINT_OVERHEAD_S 0.02
#define STEP_COST_S 3e-5

typedef struct axis_values {
    int count;
    char (*text)[NT_FORMAT_DOUBLE_MAX + NT_NAME_MAX]; /* each value as the point files write it */
    bool numeric;                                     /* every value is a number */
    double lo, hi;                                    /* a range (under a hypercube) */
    bool range;
} axis_values;

nt_sweep_def nt_sweep_def_default(void)
{
    return (nt_sweep_def){ .max_tasks = DEFAULT_MAX_TASKS, .render = NT_SWEEP_RENDER_NONE };
}

const char *nt_sweep_render_name(nt_sweep_render r)
{
    return r == NT_SWEEP_RENDER_STILL ? "still" : r == NT_SWEEP_RENDER_VIDEO ? "video" : "none";
}

bool nt_sweep_render_parse(const char *name, nt_sweep_render *dest)
{
    static const char *const names[] = { "none", "still", "video" };
    for (int k = 0; name && dest && k < 3; k++)
        if (strcmp(name, names[k]) == 0) {
            *dest = (nt_sweep_render)k;
            return true;
        }
    return false;
}

void nt_sweep_path(char *dest, size_t size, const char *dir, const char *sub, int index, const char *ext)
{
    int n = index >= 0 ? snprintf(dest, size, "%s/%s/%05d%s", dir, sub, index, ext)
                       : snprintf(dest, size, "%s/%s", dir, sub);
    if (n < 0 || (size_t)n >= size)
        dest[0] = 0; /* too long: no such file */
}

/* ---- Axes --------------------------------------------------------------------------------- */

static nt_result parse_axis(const nt_sweep_axis *a, bool lhs, axis_values *v, nt_error *err)
{
    memset(v, 0, sizeof *v);
    const char *spec = a->spec ? a->spec : "";
    const char *key = a->key ? a->key : "";
    size_t key_len = strlen(key);
    if (key_len < 3 || !strchr(key, '.') || key[0] == '.' || key[key_len - 1] == '.')
        return nt_error_set(err, NT_ERR_INPUT, "--vary %s: the key must be SECTION.KEY", key);
    int n = 1;
    for (const char *p = spec; *p; p++)
        n += *p == ',';
    bool colon = strchr(spec, ':') != NULL;
    if (colon && n == 1) {
        double lo, hi;
        int count = 0;
        char tail[64] = "";
        char *end;
        lo = strtod(spec, &end);
        bool ok = end != spec && *end == ':';
        if (ok) {
            const char *p = end + 1;
            hi = strtod(p, &end);
            ok = end != p && (*end == 0 || *end == ':');
            if (ok && *end == ':') {
                snprintf(tail, sizeof tail, "%s", end + 1);
                ok = nt_parse_int(tail, &count) && count >= 1 && count <= NT_SWEEP_MAX_VALUES;
            } else if (ok)
                ok = lhs; /* LO:HI without N: a hypercube's range */
        }
        if (!ok || !isfinite(lo) || !isfinite(hi))
            return nt_error_set(err, NT_ERR_INPUT,
                                "--vary %s=%s: a range is LO:HI:N (N from 1 to %d; LO:HI under --lhs)", key, spec,
                                NT_SWEEP_MAX_VALUES);
        if (a->log && (lo <= 0.0 || hi <= 0.0))
            return nt_error_set(err, NT_ERR_INPUT, "--vary %s=%s --log: LO and HI must be > 0", key, spec);
        v->range = true;
        v->numeric = true;
        v->lo = lo;
        v->hi = hi;
        if (lhs)
            return NT_OK; /* values come with the points */
        v->count = count;
        v->text = calloc((size_t)count, sizeof *v->text);
        if (!v->text)
            return nt_error_set(err, NT_ERR_NOMEM, "--vary %s: out of memory", key);
        for (int i = 0; i < count; i++) {
            double f = count == 1 ? 0.0 : (double)i / (double)(count - 1);
            double x = a->log ? lo * pow(hi / lo, f)
                              : (lo * (double)(count - 1 - i) + hi * (double)i) / (count - 1 ? count - 1 : 1);
            if (i == 0)
                x = lo;
            if (i == count - 1 && count > 1)
                x = hi;
            nt_format_double(v->text[i], sizeof v->text[i], x);
        }
        return NT_OK;
    }
    if (n > NT_SWEEP_MAX_VALUES)
        return nt_error_set(err, NT_ERR_INPUT, "--vary %s: more than %d values", key, NT_SWEEP_MAX_VALUES);
    v->count = n;
    v->numeric = true;
    v->text = calloc((size_t)n, sizeof *v->text);
    if (!v->text)
        return nt_error_set(err, NT_ERR_NOMEM, "--vary %s: out of memory", key);
    const char *p = spec;
    for (int i = 0; i < n; i++) {
        const char *e = strchr(p, ',');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        while (len && (*p == ' ' || *p == '\t'))
            p++, len--;
        while (len && (p[len - 1] == ' ' || p[len - 1] == '\t'))
            len--;
        if (len == 0 || len >= sizeof v->text[i] || memchr(p, '\n', len) || memchr(p, '#', len))
            return nt_error_set(err, NT_ERR_INPUT, "--vary %s=%s: value %d is %s", key, spec, i + 1,
                                len == 0 ? "empty" : "not one short value");
        char word[sizeof v->text[0]];
        memcpy(word, p, len);
        word[len] = 0;
        double x;
        if (nt_parse_double(word, &x) && isfinite(x))
            nt_format_double(v->text[i], sizeof v->text[i], x);
        else {
            v->numeric = false;
            memcpy(v->text[i], word, len + 1);
        }
        p = e ? e + 1 : p + len;
    }
    return NT_OK;
}

/* splitmix64: the hypercube's generator, the same on every machine. */
static unsigned long long next_random(unsigned long long *state)
{
    unsigned long long z = (*state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static double uniform(unsigned long long *state)
{
    return (double)(next_random(state) >> 11) * (1.0 / 9007199254740992.0);
}

/* A hypercube's values of one axis: stratum perm[i] of n, a uniform place inside it. */
static nt_result lhs_values(const nt_sweep_axis *a, axis_values *v, int n, unsigned long long *state, nt_error *err)
{
    int *perm = malloc((size_t)n * sizeof *perm);
    char(*text)[sizeof v->text[0]] = calloc((size_t)n, sizeof *text);
    if (!perm || !text) {
        free(perm);
        free(text);
        return nt_error_set(err, NT_ERR_NOMEM, "--lhs: out of memory");
    }
    for (int i = 0; i < n; i++)
        perm[i] = i;
    for (int i = n - 1; i > 0; i--) {
        int j = (int)(next_random(state) % (unsigned long long)(i + 1));
        int t = perm[i];
        perm[i] = perm[j];
        perm[j] = t;
    }
    for (int i = 0; i < n; i++) {
        double f = ((double)perm[i] + uniform(state)) / (double)n;
        if (v->range) {
            double x = a->log ? v->lo * pow(v->hi / v->lo, f) : v->lo + f * (v->hi - v->lo);
            nt_format_double(text[i], sizeof text[i], x);
        } else
            memcpy(text[i], v->text[(int)(f * v->count) < v->count ? (int)(f * v->count) : v->count - 1],
                   sizeof text[i]);
    }
    free(perm);
    free(v->text);
    v->text = text;
    v->count = n;
    return NT_OK;
}

/* ---- A point's scenario text -------------------------------------------------------------- */

static const char *trim(const char *p, const char *end, size_t *len)
{
    while (p < end && (*p == ' ' || *p == '\t'))
        p++;
    while (end > p && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r'))
        end--;
    *len = (size_t)(end - p);
    return p;
}

/* Whether section name s (len n) is what pattern names: exactly, or "wheel.*" for any
 * "wheel.N". */
static bool section_matches(const char *s, size_t n, const char *pattern, size_t pn)
{
    if (pn >= 2 && pattern[pn - 1] == '*' && pattern[pn - 2] == '.') {
        if (n <= pn - 1 || strncmp(s, pattern, pn - 1) != 0)
            return false;
        for (size_t k = pn - 1; k < n; k++)
            if (s[k] < '0' || s[k] > '9')
                return false;
        return true;
    }
    return n == pn && strncmp(s, pattern, n) == 0;
}

/* The base text with "key = value" set in every section the key names: the key's line replaced
 * where the section has one, else added under the section's header; a section the base lacks is
 * added at the end (not for a "wheel.*" key: it needs wheels to set). Returns the new text
 * (malloc'd) or NULL with err set. */
static char *set_key(const char *text, const char *full_key, const char *value, nt_error *err)
{
    const char *dot = strrchr(full_key, '.');
    size_t sn = (size_t)(dot - full_key), kn = strlen(dot + 1), nn = 0;
    nt_sweep_text out = { 0 };
    bool in_section = false, set_here = false, any = false;
    const char *p = text;
    char line[NT_NAME_MAX * 2 + NT_FORMAT_DOUBLE_MAX + 8];
    int ln = snprintf(line, sizeof line, "%.*s = %s\n", (int)kn, dot + 1, value);
    while (*p) {
        const char *e = strchr(p, '\n');
        const char *next = e ? e + 1 : p + strlen(p);
        size_t n;
        const char *t = trim(p, e ? e : next, &n);
        if (n > 0 && t[0] == '[') {
            const char *close = memchr(t, ']', n);
            const char *name = close ? trim(t + 1, close, &nn) : t;
            if (in_section && !set_here && !nt_sweep_text_add(&out, line, (size_t)ln))
                goto nomem;
            in_section = close && section_matches(name, nn, full_key, sn);
            set_here = false;
            if (!nt_sweep_text_add(&out, p, (size_t)(next - p)) ||
                (next == p + strlen(p) && !nt_sweep_text_add(&out, "\n", 1)))
                goto nomem;
            if (in_section) {
                any = true;
                if (!nt_sweep_text_add(&out, line, (size_t)ln)) /* right under the header: before any key */
                    goto nomem;
                set_here = true;
            }
            p = next;
            continue;
        }
        if (in_section && n > 0 && t[0] != '#' && t[0] != ';') {
            const char *eq = memchr(t, '=', n);
            size_t kk;
            const char *k = eq ? trim(t, eq, &kk) : t;
            if (eq && kk == kn && memcmp(k, dot + 1, kn) == 0) {
                p = next; /* the old line goes: the new one stands under the header */
                continue;
            }
        }
        if (!nt_sweep_text_add(&out, p, (size_t)(next - p)))
            goto nomem;
        p = next;
    }
    if (!any) {
        if (sn >= 2 && full_key[sn - 1] == '*') {
            free(out.s);
            nt_error_set(err, NT_ERR_INPUT, "--vary %s: the base has no [%.*s] section", full_key, (int)sn, full_key);
            return NULL;
        }
        char header[NT_NAME_MAX + 8];
        int hn = snprintf(header, sizeof header, "\n[%.*s]\n", (int)sn, full_key);
        if ((out.len && out.s[out.len - 1] != '\n' && !nt_sweep_text_add(&out, "\n", 1)) ||
            !nt_sweep_text_add(&out, header, (size_t)hn) || !nt_sweep_text_add(&out, line, (size_t)ln))
            goto nomem;
    }
    return out.s;
nomem:
    free(out.s);
    nt_error_set(err, NT_ERR_NOMEM, "sweep: out of memory");
    return NULL;
}

/* ---- Planning ----------------------------------------------------------------------------- */

typedef struct plan {
    const nt_sweep_def *def;
    axis_values axes[NT_SWEEP_MAX_AXES];
    int points;
    char *base_text;
    char base_label[NT_PATH_MAX];
} plan;

/* Point i's value on axis a. */
static const char *point_value(const plan *pl, int i, int a)
{
    if (pl->def->lhs > 0)
        return pl->axes[a].text[i];
    int stride = 1;
    for (int b = pl->def->axis_count - 1; b > a; b--)
        stride *= pl->axes[b].count;
    return pl->axes[a].text[(i / stride) % pl->axes[a].count];
}

static char *point_text(const plan *pl, int i, nt_error *err)
{
    char head[2048];
    int hn = snprintf(head, sizeof head, "# nutate sweep: point %d of %d, the base %s with", i, pl->points,
                      pl->base_label);
    for (int a = 0; a < pl->def->axis_count && hn < (int)sizeof head; a++)
        hn += snprintf(head + hn, sizeof head - (size_t)hn, "%s %s = %s", a ? "," : "", pl->def->axes[a].key,
                       point_value(pl, i, a));
    if (hn >= (int)sizeof head - 2)
        hn = (int)sizeof head - 2;
    head[hn++] = '\n';
    head[hn] = 0;
    char *text = malloc(strlen(pl->base_text) + (size_t)hn + 1);
    if (!text) {
        nt_error_set(err, NT_ERR_NOMEM, "sweep: out of memory");
        return NULL;
    }
    memcpy(text, head, (size_t)hn);
    strcpy(text + hn, pl->base_text);
    for (int a = 0; a < pl->def->axis_count; a++) {
        char *next = set_key(text, pl->def->axes[a].key, point_value(pl, i, a), err);
        free(text);
        if (!next)
            return NULL;
        text = next;
    }
    return text;
}

/* The dearest CPU estimate of a point: its steps (the jitter estimate's step where wheels are
 * imbalanced, else about 1000 a simulated s) at STEP_COST_S each. */
static double point_cost(const nt_scenario *sc)
{
    nt_jitter_estimate je;
    double steps = 1000.0 * sc->physics.duration + 100.0;
    if (nt_jitter_estimate_compute(&sc->physics, &je, NULL) == NT_OK && je.present && je.step > 0.0)
        steps = fmax(steps, sc->physics.duration / je.step);
    return POINT_OVERHEAD_S + steps * STEP_COST_S;
}

static nt_result validate_point(const plan *pl, int i, double *cost, nt_error *err)
{
    char *text = point_text(pl, i, err);
    if (!text)
        return err ? err->code : NT_ERR_NOMEM;
    char label[64];
    snprintf(label, sizeof label, "points/%05d.ini", i);
    nt_scenario *sc = malloc(sizeof *sc);
    nt_result r = sc ? NT_OK : nt_error_set(err, NT_ERR_NOMEM, "sweep: out of memory");
    if (r == NT_OK) {
        nt_scenario_default(sc);
        r = nt_scenario_parse(sc, label, text, err);
    }
    if (r == NT_OK)
        r = nt_scenario_validate(sc, err);
    if (r == NT_OK && sc->pane_count > 0)
        r = nt_error_set(err, NT_ERR_INPUT, "%s: a composite (panes = ...): a sweep's base is one scenario",
                         pl->base_label);
    if (r == NT_OK)
        *cost = fmax(*cost, point_cost(sc));
    free(sc);
    free(text);
    if (r != NT_OK) {
        char values[512];
        int n = 0;
        for (int a = 0; a < pl->def->axis_count && n < (int)sizeof values; a++)
            n += snprintf(values + n, sizeof values - (size_t)n, "%s%s=%s", a ? " " : "", pl->def->axes[a].key,
                          point_value(pl, i, a));
        nt_error_prefix(err, "point %d (%s)", i, values);
    }
    return r;
}

static nt_result make_dir(const char *path, nt_error *err)
{
    if (mkdir(path, 0777) != 0 && errno != EEXIST)
        return nt_error_set(err, NT_ERR_INPUT, "%s: cannot create the directory: %s", path, strerror(errno));
    return NT_OK;
}

static void write_manifest(FILE *f, const plan *pl, const nt_sweep_info *info)
{
    nt_json j = nt_json_def_default(f);
    nt_json_open(&j, NULL, '{');
    nt_json_str(&j, "format", "nutate-sweep-1");
    nt_json_str(&j, "base", pl->base_label);
    nt_json_str(&j, "design", pl->def->lhs > 0 ? "lhs" : "grid");
    if (pl->def->lhs > 0)
        nt_json_num(&j, "seed", (double)pl->def->seed);
    nt_json_open(&j, "vary", '[');
    for (int a = 0; a < pl->def->axis_count; a++) {
        nt_json_open(&j, NULL, '{');
        nt_json_str(&j, "key", pl->def->axes[a].key);
        nt_json_str(&j, "spec", pl->def->axes[a].spec);
        nt_json_bool(&j, "log", pl->def->axes[a].log);
        nt_json_close(&j, '}');
    }
    nt_json_close(&j, ']');
    nt_json_int(&j, "point_count", info->point_count);
    nt_json_int(&j, "task_count", info->task_count);
    nt_json_int(&j, "points_per_task", info->points_per_task);
    nt_json_str(&j, "render", nt_sweep_render_name(info->render));
    nt_json_num(&j, "point_cost_s", info->point_cost);
    nt_json_int(&j, "task_minutes", info->task_minutes);
    nt_json_open(&j, "points", '[');
    for (int i = 0; i < pl->points; i++) {
        nt_json_open(&j, NULL, '{');
        nt_json_int(&j, "index", i);
        nt_json_open(&j, "values", '{');
        for (int a = 0; a < pl->def->axis_count; a++) {
            const char *v = point_value(pl, i, a);
            double x;
            if (pl->axes[a].numeric && nt_parse_double(v, &x))
                nt_json_num(&j, pl->def->axes[a].key, x);
            else
                nt_json_str(&j, pl->def->axes[a].key, v);
        }
        nt_json_close(&j, '}');
        nt_json_close(&j, '}');
    }
    nt_json_close(&j, ']');
    nt_json_close(&j, '}');
    fputc('\n', f);
}

/* A path as a shell word: single-quoted unless it is plain. */
static void shell_word(FILE *f, const char *s)
{
    if (s[0] && strspn(s, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789/._-+=:,") == strlen(s)) {
        fputs(s, f);
        return;
    }
    fputc('\'', f);
    for (; *s; s++)
        fputs(*s == '\'' ? "'\\''" : (char[]){ *s, 0 }, f);
    fputc('\'', f);
}

static nt_result write_file(const char *path, const plan *pl, const nt_sweep_info *info, int which, nt_error *err)
{
    nt_atomic_file af = { 0 };
    if (nt_atomic_file_open(&af, path, err) != NT_OK)
        return err ? err->code : NT_ERR_INPUT;
    const char *program = pl->def->program ? pl->def->program : "nutate";
    char dir[NT_PATH_MAX];
    snprintf(dir, sizeof dir, "%.*s", (int)(strrchr(path, '/') - path), path);
    if (which == 0)
        write_manifest(af.fp, pl, info);
    else if (which == 1)
        for (int t = 0; t < info->task_count; t++) {
            shell_word(af.fp, program);
            fputs(" sweep ", af.fp);
            shell_word(af.fp, dir);
            fprintf(af.fp, " --task %d --quiet\n", t);
        }
    else {
        fprintf(af.fp,
                "#!/bin/bash\n"
                "# nutate sweep: %d points of %s in %d array tasks of %d point%s each (docs/scale-out.md).\n"
                "# Submit from any directory of the shared file system: sbatch %s/sweep.sbatch\n"
                "# Resubmitting runs only the points without a good result.\n"
                "#SBATCH --job-name=nutate-sweep\n"
                "#SBATCH --array=0-%d\n"
                "#SBATCH --ntasks=1\n"
                "#SBATCH --cpus-per-task=1\n"
                "#SBATCH --time=%d\n"
                "#SBATCH --output=%s/logs/%%A_%%a.log\n"
                "exec ",
                info->point_count, pl->base_label, info->task_count, info->points_per_task,
                info->points_per_task == 1 ? "" : "s", dir, info->task_count - 1, info->task_minutes, dir);
        shell_word(af.fp, program);
        fputs(" sweep ", af.fp);
        shell_word(af.fp, dir);
        fputs(" --task \"$SLURM_ARRAY_TASK_ID\" --quiet\n", af.fp);
    }
    return nt_atomic_file_commit(&af, err);
}

static nt_result write_plan(const plan *pl, const char *dir, const nt_sweep_info *info, nt_error *err)
{
    char path[NT_PATH_MAX + 64], abs[PATH_MAX];
    const char *subs[] = { "points", "results", "logs" };
    if (make_dir(dir, err) != NT_OK)
        return err ? err->code : NT_ERR_INPUT;
    /* The jobs name the directory absolutely: they may start anywhere on the shared file system. */
    if (!realpath(dir, abs))
        return nt_error_set(err, NT_ERR_INPUT, "%s: %s", dir, strerror(errno));
    dir = abs;
    for (int k = 0; k < 3; k++) {
        nt_sweep_path(path, sizeof path, dir, subs[k], -1, "");
        if (make_dir(path, err) != NT_OK)
            return err ? err->code : NT_ERR_INPUT;
    }
    for (int i = 0; i < pl->points; i++) {
        char *text = point_text(pl, i, err);
        if (!text)
            return err ? err->code : NT_ERR_NOMEM;
        nt_sweep_path(path, sizeof path, dir, "points", i, ".ini");
        nt_atomic_file af = { 0 };
        nt_result r = nt_atomic_file_open(&af, path, err);
        if (r == NT_OK) {
            fputs(text, af.fp);
            r = nt_atomic_file_commit(&af, err);
        }
        free(text);
        if (r != NT_OK)
            return r;
    }
    const char *files[] = { "jobs.txt", "sweep.sbatch",
                            "manifest.json" }; /* the manifest last: it marks the plan whole */
    for (int k = 0; k < 3; k++) {
        nt_sweep_path(path, sizeof path, dir, files[k], -1, "");
        if (write_file(path, pl, info, k == 2 ? 0 : k + 1, err) != NT_OK)
            return err ? err->code : NT_ERR_IO;
    }
    return NT_OK;
}

static nt_result plan_points(plan *pl, nt_error *err)
{
    const nt_sweep_def *def = pl->def;
    unsigned long long state = def->seed;
    double points = 1.0;
    for (int a = 0; a < def->axis_count; a++) {
        if (parse_axis(&def->axes[a], def->lhs > 0, &pl->axes[a], err) != NT_OK)
            return err ? err->code : NT_ERR_INPUT;
        if (def->lhs > 0 && lhs_values(&def->axes[a], &pl->axes[a], def->lhs, &state, err) != NT_OK)
            return err ? err->code : NT_ERR_NOMEM;
        points *= pl->axes[a].count;
        for (int b = 0; b < a; b++)
            if (strcmp(def->axes[a].key, def->axes[b].key) == 0)
                return nt_error_set(err, NT_ERR_INPUT, "--vary %s: given twice", def->axes[a].key);
    }
    if (def->lhs <= 0 && points > NT_SWEEP_MAX_POINTS)
        return nt_error_set(err, NT_ERR_INPUT, "%.0f points: more than %d (fewer values, or --lhs N)", points,
                            NT_SWEEP_MAX_POINTS);
    pl->points = def->lhs > 0 ? def->lhs : (int)points;
    return NT_OK;
}

static nt_result read_base(plan *pl, nt_error *err)
{
    const char *base = pl->def->base;
    FILE *probe = fopen(base, "rb");
    if (probe) {
        fclose(probe);
        snprintf(pl->base_label, sizeof pl->base_label, "%s", base);
        return nt_sweep_read_file(base, 16u << 20, &pl->base_text, err);
    }
    const nt_preset *p = nt_preset_find(base);
    if (!p)
        return nt_error_set(err, NT_ERR_INPUT, "%s: no such scenario file or preset (`nutate presets` lists them)",
                            base);
    snprintf(pl->base_label, sizeof pl->base_label, "%s", base);
    pl->base_text = strdup(p->text);
    return pl->base_text ? NT_OK : nt_error_set(err, NT_ERR_NOMEM, "sweep: out of memory");
}

nt_result nt_sweep_plan(const nt_sweep_def *def, const char *dir, nt_sweep_info *info, nt_error *err)
{
    if (!def || !dir || !def->base || (def->axis_count > 0 && !def->axes))
        return nt_error_set(err, NT_ERR_INPUT, "nt_sweep_plan: NULL argument");
    if (def->axis_count < 1 || def->axis_count > NT_SWEEP_MAX_AXES)
        return nt_error_set(err, NT_ERR_INPUT, "a sweep varies 1 to %d keys (--vary KEY=...), not %d",
                            NT_SWEEP_MAX_AXES, def->axis_count);
    if (def->lhs < 0 || def->lhs > NT_SWEEP_MAX_POINTS || def->max_tasks < 0)
        return nt_error_set(err, NT_ERR_INPUT, "--lhs must be 1..%d and --max-tasks > 0", NT_SWEEP_MAX_POINTS);
    char manifest[NT_PATH_MAX + 32];
    nt_sweep_path(manifest, sizeof manifest, dir, "manifest.json", -1, "");
    FILE *old = fopen(manifest, "rb");
    if (old) {
        fclose(old);
        return nt_error_set(err, NT_ERR_INPUT, "%s: already holds a sweep (plan into a new directory)", dir);
    }
    plan pl = { .def = def };
    nt_sweep_info in = { .render = def->render == NT_SWEEP_RENDER_DEFAULT ? NT_SWEEP_RENDER_NONE : def->render };
    nt_result r = read_base(&pl, err);
    if (r == NT_OK)
        r = plan_points(&pl, err);
    for (int i = 0; r == NT_OK && i < pl.points; i++)
        r = validate_point(&pl, i, &in.point_cost, err);
    if (r == NT_OK) {
        int max_tasks = def->max_tasks > 0 ? def->max_tasks : DEFAULT_MAX_TASKS;
        in.point_count = pl.points;
        in.points_per_task = (pl.points + max_tasks - 1) / max_tasks;
        in.task_count = (pl.points + in.points_per_task - 1) / in.points_per_task;
        in.key_count = def->axis_count;
        for (int a = 0; a < def->axis_count; a++)
            snprintf(in.keys[a], sizeof in.keys[a], "%s", def->axes[a].key);
        /* Three times the estimate, a minute more for starting, whole minutes; a render adds
         * its frames (about 0.1 s of CPU each at the default size). */
        double task_s = 3.0 * in.point_cost * in.points_per_task + 60.0;
        if (in.render == NT_SWEEP_RENDER_VIDEO)
            task_s += 600.0 * in.points_per_task;
        in.task_minutes = (int)ceil(task_s / 60.0);
        r = write_plan(&pl, dir, &in, err);
    }
    for (int a = 0; a < NT_SWEEP_MAX_AXES; a++)
        free(pl.axes[a].text);
    free(pl.base_text);
    if (r == NT_OK && info)
        *info = in;
    return r;
}
