/* nutate — gathering a sweep (see nutate/sweep.h): every point's result into one table (CSV),
 * or a figure of one column against another, one line per value of a third. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/atomic_file.h"
#include "nutate/format.h"
#include "nutate/plot.h"
#include "sweep_internal.h"

/* The table's fixed columns after the index and the varied keys: name and the result's path
 * (NULL: computed from the events). Estimates are est_, figures measured from the run sim_. */
static const struct {
    const char *name, *path;
} fixed[] = {
    { "status", "status" },
    { "exit_status", "exit_status" },
    { "est_omega_amp_x", "estimate/jitter/omega_amplitude/0" },
    { "est_omega_amp_y", "estimate/jitter/omega_amplitude/1" },
    { "est_omega_amp_z", "estimate/jitter/omega_amplitude/2" },
    { "est_attitude_amp_x", "estimate/jitter/attitude_amplitude/0" },
    { "est_attitude_amp_y", "estimate/jitter/attitude_amplitude/1" },
    { "est_attitude_amp_z", "estimate/jitter/attitude_amplitude/2" },
    { "est_step", "estimate/jitter/step" },
    { "precession", "estimate/spin/precession" },
    { "axis_kind", "estimate/spin/axis_kind" },
    { "nutation_deg", "estimate/spin/nutation_deg" },
    { "gg_region", "estimate/gravity_gradient/region" },
    { "sim_omega_amp_x", "measured/omega_amplitude/0" },
    { "sim_omega_amp_y", "measured/omega_amplitude/1" },
    { "sim_omega_amp_z", "measured/omega_amplitude/2" },
    { "sim_attitude_amp_x", "measured/attitude_amplitude/0" },
    { "sim_attitude_amp_y", "measured/attitude_amplitude/1" },
    { "sim_attitude_amp_z", "measured/attitude_amplitude/2" },
    { "sim_omega_range_x", "measured/omega_range/0" },
    { "sim_omega_range_y", "measured/omega_range/1" },
    { "sim_omega_range_z", "measured/omega_range/2" },
    { "sim_attitude_range_x", "measured/attitude_range/0" },
    { "sim_attitude_range_y", "measured/attitude_range/1" },
    { "sim_attitude_range_z", "measured/attitude_range/2" },
    { "h_drift", "measured/h_drift" },
    { "energy_drift", "measured/energy_drift" },
    { "events", NULL },
    { "first_event", "measured/events/0/kind" },
    { "first_event_t", "measured/events/0/t" },
    { "wall_s", "wall_s" },
    { "message", "message" },
    /* after the first set, so positional readers keep their columns: the estimate's method and
     * the phasor total at the wheels' actual speeds and phases (what a run shows for wheels at
     * one rate; the est_*_amp columns are the bound, the sum over the wheels) */
    { "est_method", "estimate/jitter/method" },
    { "est_omega_phasor_x", "estimate/jitter/omega_phasor/0" },
    { "est_omega_phasor_y", "estimate/jitter/omega_phasor/1" },
    { "est_omega_phasor_z", "estimate/jitter/omega_phasor/2" },
    { "est_attitude_phasor_x", "estimate/jitter/attitude_phasor/0" },
    { "est_attitude_phasor_y", "estimate/jitter/attitude_phasor/1" },
    { "est_attitude_phasor_z", "estimate/jitter/attitude_phasor/2" },
    /* after those: the jitter as the linear estimate predicts it (the first harmonic at the
     * wheel rates, fitted beside a slow part: drift, settling), the slow part's excursion, and
     * the linear response evaluated at the run's wheel angles and fitted alike, and the worst
     * relative difference of the two harmonics */
    { "sim_omega_harm_x", "measured/omega_harmonic/0" },
    { "sim_omega_harm_y", "measured/omega_harmonic/1" },
    { "sim_omega_harm_z", "measured/omega_harmonic/2" },
    { "sim_attitude_harm_x", "measured/attitude_harmonic/0" },
    { "sim_attitude_harm_y", "measured/attitude_harmonic/1" },
    { "sim_attitude_harm_z", "measured/attitude_harmonic/2" },
    { "sim_omega_slow_x", "measured/omega_slow/0" },
    { "sim_omega_slow_y", "measured/omega_slow/1" },
    { "sim_omega_slow_z", "measured/omega_slow/2" },
    { "sim_attitude_slow_x", "measured/attitude_slow/0" },
    { "sim_attitude_slow_y", "measured/attitude_slow/1" },
    { "sim_attitude_slow_z", "measured/attitude_slow/2" },
    { "est_omega_harm_x", "measured/est_omega_harmonic/0" },
    { "est_omega_harm_y", "measured/est_omega_harmonic/1" },
    { "est_omega_harm_z", "measured/est_omega_harmonic/2" },
    { "est_attitude_harm_x", "measured/est_attitude_harmonic/0" },
    { "est_attitude_harm_y", "measured/est_attitude_harmonic/1" },
    { "est_attitude_harm_z", "measured/est_attitude_harmonic/2" },
    { "omega_error", "measured/omega_harmonic_error" },
    { "attitude_error", "measured/attitude_harmonic_error" },
    /* the slow part's mean angular acceleration, and the linear response's second-order mean */
    { "sim_attitude_accel_x", "measured/attitude_acceleration/0" },
    { "sim_attitude_accel_y", "measured/attitude_acceleration/1" },
    { "sim_attitude_accel_z", "measured/attitude_acceleration/2" },
    { "est_attitude_accel_x", "measured/est_mean_acceleration/0" },
    { "est_attitude_accel_y", "measured/est_mean_acceleration/1" },
    { "est_attitude_accel_z", "measured/est_mean_acceleration/2" },
};
#define FIXED_COUNT ((int)(sizeof fixed / sizeof fixed[0]))

typedef struct table {
    int cols, rows;
    char names[1 + NT_SWEEP_MAX_AXES + FIXED_COUNT][NT_NAME_MAX];
    char **cells; /* rows x cols, each malloc'd */
} table;

static void table_destroy(table *t)
{
    for (long i = 0; t->cells && i < (long)t->rows * t->cols; i++)
        free(t->cells[i]);
    free(t->cells);
    t->cells = NULL;
}

/* A cell's text: numbers in their shortest exact form, strings as they are. */
static char *cell(const nt_json_leaf *l)
{
    if (!l)
        return strdup("");
    double x;
    char buf[NT_FORMAT_DOUBLE_MAX];
    if (!l->is_string && strcmp(l->value, "null") != 0 && nt_parse_double(l->value, &x)) {
        nt_format_double(buf, sizeof buf, x);
        return strdup(buf);
    }
    return strdup(strcmp(l->value, "null") == 0 ? "" : l->value);
}

static nt_result build(const char *dir, bool partial, table *t, nt_sweep_tally *tally, nt_error *err)
{
    nt_sweep_info info;
    nt_json_doc manifest;
    memset(t, 0, sizeof *t);
    *tally = (nt_sweep_tally){ .first_bad = -1 };
    if (nt_sweep_manifest_read(dir, &info, &manifest, err) != NT_OK)
        return err ? err->code : NT_ERR_INPUT;
    snprintf(t->names[t->cols++], sizeof t->names[0], "index");
    for (int a = 0; a < info.key_count; a++)
        snprintf(t->names[t->cols++], sizeof t->names[0], "%s", info.keys[a]);
    for (int c = 0; c < FIXED_COUNT; c++)
        snprintf(t->names[t->cols++], sizeof t->names[0], "%s", fixed[c].name);
    t->cells = calloc((size_t)info.point_count * (size_t)t->cols, sizeof *t->cells);
    if (!t->cells) {
        nt_json_doc_destroy(&manifest);
        return nt_error_set(err, NT_ERR_NOMEM, "gather: out of memory");
    }
    nt_result r = NT_OK;
    char path[NT_PATH_MAX + 64], key[NT_NAME_MAX + 32];
    int hint = 0;
    for (int i = 0; i < info.point_count && r == NT_OK; i++) {
        char **row = t->cells + (long)i * t->cols;
        nt_json_doc doc = { 0 };
        nt_sweep_path(path, sizeof path, dir, "results", i, ".json");
        bool have = nt_json_doc_load(&doc, path, NULL) == NT_OK;
        const nt_json_leaf *status = have ? nt_json_doc_find(&doc, "status", NULL) : NULL;
        bool ok = status && strcmp(status->value, "ok") == 0;
        if (!have)
            tally->missing++;
        else if (!ok)
            tally->failed++;
        else
            tally->done++;
        if (!ok && tally->first_bad < 0)
            tally->first_bad = i;
        char index[16];
        snprintf(index, sizeof index, "%d", i);
        row[0] = strdup(index);
        for (int a = 0; a < info.key_count; a++) {
            snprintf(key, sizeof key, "points/%d/values/%s", i, info.keys[a]);
            row[1 + a] = cell(nt_json_doc_find(&manifest, key, &hint));
        }
        int from = 0, events = 0;
        for (int c = 0; c < FIXED_COUNT; c++) {
            char **dest = &row[1 + info.key_count + c];
            if (!have) {
                *dest = strdup(c == 0 ? "missing" : "");
            } else if (fixed[c].path) {
                *dest = cell(nt_json_doc_find(&doc, fixed[c].path, &from));
            } else {
                for (int e = 0; e < doc.count; e++)
                    events += strncmp(doc.leaves[e].path, "measured/events/", 16) == 0 &&
                              strcmp(strrchr(doc.leaves[e].path, '/'), "/t") == 0;
                snprintf(index, sizeof index, "%d", events);
                *dest = strdup(ok ? index : "");
            }
            if (!*dest)
                r = nt_error_set(err, NT_ERR_NOMEM, "gather: out of memory");
        }
        t->rows++;
        nt_json_doc_destroy(&doc);
    }
    nt_json_doc_destroy(&manifest);
    if (r == NT_OK && !partial && tally->first_bad >= 0)
        r = nt_error_set(err, NT_ERR_IO,
                         "%s: %d point%s missing and %d failed (the first: point %d, results/%05d.json); run them "
                         "(`nutate sweep %s --jobs N`, or resubmit the array) or gather with --partial",
                         dir, tally->missing, tally->missing == 1 ? "" : "s", tally->failed, tally->first_bad,
                         tally->first_bad, dir);
    if (r != NT_OK)
        table_destroy(t);
    return r;
}

static void csv_field(FILE *f, const char *s)
{
    if (strpbrk(s, ",\"\n\r") == NULL) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"')
            fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

nt_result nt_sweep_gather(const char *dir, bool partial, const char *out, nt_sweep_tally *tally, nt_error *err)
{
    nt_sweep_tally local;
    if (!dir || !out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_sweep_gather: NULL argument");
    table t;
    nt_result r = build(dir, partial, &t, tally ? tally : &local, err);
    if (r != NT_OK)
        return r;
    nt_atomic_file af = { 0 };
    r = nt_atomic_file_open(&af, out, err);
    if (r == NT_OK) {
        for (int c = 0; c < t.cols; c++) {
            csv_field(af.fp, t.names[c]);
            fputc(c + 1 < t.cols ? ',' : '\n', af.fp);
        }
        for (int i = 0; i < t.rows; i++)
            for (int c = 0; c < t.cols; c++) {
                csv_field(af.fp, t.cells[(long)i * t.cols + c]);
                fputc(c + 1 < t.cols ? ',' : '\n', af.fp);
            }
        r = nt_atomic_file_commit(&af, err);
    }
    table_destroy(&t);
    return r;
}

/* ---- The figure --------------------------------------------------------------------------- */

static int column_of(const table *t, const char *name)
{
    for (int c = 0; c < t->cols; c++)
        if (strcmp(t->names[c], name) == 0)
            return c;
    return -1;
}

typedef struct xy {
    double x, y;
} xy;

static int by_x(const void *a, const void *b)
{
    double d = ((const xy *)a)->x - ((const xy *)b)->x;
    return d < 0 ? -1 : d > 0 ? 1 : 0;
}

#define MAX_GROUPS 10

/* Plain text as plot markup: '_' and '^' (in key names) are literal. */
static void markup(char *dest, size_t size, const char *src)
{
    size_t n = 0;
    for (; *src && n + 3 < size; src++) {
        if (*src == '_' || *src == '^' || *src == '\\')
            dest[n++] = '\\';
        dest[n++] = *src;
    }
    dest[n] = 0;
}

nt_result nt_sweep_gather_plot(const char *dir, bool partial, const char *spec, const char *out, nt_sweep_tally *tally,
                               nt_error *err)
{
    nt_sweep_tally local;
    if (!dir || !spec || !out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_sweep_gather_plot: NULL argument");
    char names[3][NT_NAME_MAX] = { "", "", "" };
    int nn = 0;
    for (const char *p = spec; nn < 3; nn++) {
        const char *e = strchr(p, ',');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        snprintf(names[nn], sizeof names[nn], "%.*s", (int)(len < NT_NAME_MAX ? len : NT_NAME_MAX - 1), p);
        if (!e) {
            nn++;
            break;
        }
        p = e + 1;
    }
    nt_plot_format fmt;
    if (nn < 2 || !names[0][0] || !names[1][0] || strchr(names[nn - 1], ','))
        return nt_error_set(err, NT_ERR_INPUT, "--plot %s: give X,Y or X,Y,GROUP (columns of the table)", spec);
    if (nt_plot_format_from_path(out, &fmt, err) != NT_OK)
        return err ? err->code : NT_ERR_INPUT;
    table t;
    nt_result r = build(dir, partial, &t, tally ? tally : &local, err);
    if (r != NT_OK)
        return r;
    char est_name[NT_NAME_MAX + 8], sim_name[NT_NAME_MAX + 8];
    snprintf(est_name, sizeof est_name, "est_%s", names[1]);
    snprintf(sim_name, sizeof sim_name, "sim_%s", names[1]);
    int cx = column_of(&t, names[0]), cg = nn == 3 ? column_of(&t, names[2]) : -2;
    int cy[2] = { column_of(&t, sim_name), column_of(&t, est_name) };
    if (cy[0] < 0 || cy[1] < 0)
        cy[0] = column_of(&t, names[1]), cy[1] = -1;
    const char *missing = cx < 0 ? names[0] : cy[0] < 0 ? names[1] : cg == -1 ? names[2] : NULL;
    if (missing) {
        table_destroy(&t);
        return nt_error_set(err, NT_ERR_INPUT,
                            "--plot: '%s' is not a column of the gathered table (index, the "
                            "varied keys, est_/sim_ figures: docs/interface.md)",
                            missing);
    }
    /* Groups in order of first appearance. */
    const char *groups[MAX_GROUPS];
    int group_count = 0;
    for (int i = 0; i < t.rows && cg >= 0; i++) {
        const char *g = t.cells[(long)i * t.cols + cg];
        int k = 0;
        while (k < group_count && strcmp(groups[k], g) != 0)
            k++;
        if (k == group_count && group_count < MAX_GROUPS)
            groups[group_count++] = g;
    }
    if (cg < 0)
        groups[group_count++] = "";
    nt_plot_series series[2 * MAX_GROUPS];
    char labels[MAX_GROUPS][NT_NAME_MAX * 2];
    xy *data = calloc((size_t)t.rows * 2 * MAX_GROUPS + 1, sizeof *data);
    double *xs = calloc((size_t)t.rows * 4 * MAX_GROUPS + 1, sizeof *xs);
    int series_count = 0;
    for (int g = 0; g < group_count && data && xs; g++)
        for (int w = 0; w < 2 && cy[w] >= 0; w++) {
            xy *d = data + (long)series_count * t.rows;
            int n = 0;
            for (int i = 0; i < t.rows; i++) {
                const char *const *row = (const char *const *)t.cells + (long)i * t.cols;
                double x, y;
                if ((cg < 0 || strcmp(row[cg], groups[g]) == 0) && nt_parse_double(row[cx], &x) &&
                    nt_parse_double(row[cy[w]], &y))
                    d[n++] = (xy){ x, y };
            }
            qsort(d, (size_t)n, sizeof *d, by_x);
            double *sx = xs + (long)series_count * 2 * t.rows, *sy = sx + t.rows;
            for (int i = 0; i < n; i++)
                sx[i] = d[i].x, sy[i] = d[i].y;
            if (w == 0) {
                char plain[sizeof labels[0]];
                snprintf(plain, sizeof plain, "%s%s%s", cg >= 0 ? names[2] : names[1], cg >= 0 ? " = " : "",
                         cg >= 0 ? groups[g] : "");
                markup(labels[g], sizeof labels[g], plain);
            }
            series[series_count++] = (nt_plot_series){
                w == 0 ? labels[g] : NULL, sx, sy, n, nt_plot_palette(g), w == 0 ? NT_PLOT_SOLID : NT_PLOT_DASHED
            };
        }
    if (!data || !xs) {
        free(data);
        free(xs);
        table_destroy(&t);
        return nt_error_set(err, NT_ERR_NOMEM, "gather: out of memory");
    }
    /* The dashed series is whichever estimate the points carry (est_method): the paper's closed
     * form, or the linear response where no closed form applies (orbital stabilisation). */
    int cm = column_of(&t, "est_method"), closed = 0, linear = 0;
    for (int i = 0; cm >= 0 && i < t.rows; i++) {
        const char *m = t.cells[(long)i * t.cols + cm];
        closed += strcmp(m, "closed_form") == 0;
        linear += strcmp(m, "linear_response") == 0;
    }
    const char *est_label = linear == 0   ? "closed form"
                            : closed == 0 ? "linear response"
                                          : "estimate (closed form or linear response)";
    nt_plot_legend_entry legend[2] = { { "simulation (last half of the run)", NT_PLOT_INK, NT_PLOT_SOLID },
                                       { est_label, NT_PLOT_INK, NT_PLOT_DASHED } };
    char plain[NT_PATH_MAX + 3 * NT_NAME_MAX], title[2 * sizeof plain], xlabel[2 * NT_NAME_MAX],
        ylabel[2 * NT_NAME_MAX];
    snprintf(plain, sizeof plain, "%s against %s: %d points of %s", names[1], names[0], t.rows, dir);
    markup(title, sizeof title, plain);
    markup(xlabel, sizeof xlabel, names[0]);
    markup(ylabel, sizeof ylabel, names[1]);
    nt_plot_panel panel = {
        .ylabel = ylabel, .series = series, .series_count = series_count, .include_zero = true, .legend = true
    };
    nt_plot_figure_def fig = nt_plot_figure_def_default();
    fig.title = title;
    fig.xlabel = xlabel;
    fig.panels = &panel;
    fig.panel_count = 1;
    fig.legend = legend;
    fig.legend_count = cy[1] >= 0 ? 2 : 0;
    r = nt_plot_figure_write(&fig, out, err);
    free(data);
    free(xs);
    table_destroy(&t);
    return r;
}
