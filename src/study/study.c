/* nutate — studies: scenarios, composite expansion, models, trajectories and the frame clock
 * (see nutate/study.h). */
#include "nutate/study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/plot_video.h"
#include "nutate/sim.h"

struct nt_study {
    nt_scenario *scenarios; /* pane_count of them (malloc'd) */
    int pane_count;
    nt_model *models[NT_STUDY_MAX_PANES];
    nt_trajectory trajectories[NT_STUDY_MAX_PANES];
    nt_pane panes[NT_STUDY_MAX_PANES];
    double duration;        /* s of simulated time: the longest pane's */
    double time_scale;      /* simulated s per video s */
    char name[NT_NAME_MAX]; /* the first scenario argument's stem */
};

nt_study_def nt_study_def_default(void)
{
    return (nt_study_def){ .default_scenario = "direct-vs-retrograde" };
}

void nt_study_name_of(const char *arg, char *dest, size_t size)
{
    if (!arg || !dest)
        return;
    const char *base = strrchr(arg, '/');
    base = base ? base + 1 : arg;
    size_t n = strlen(base);
    const char *dot = strrchr(base, '.');
    if (dot && dot != base)
        n = (size_t)(dot - base);
    if (n >= size)
        n = size - 1;
    memcpy(dest, base, n);
    dest[n] = 0;
}

/* A --duration shorter than the file's run drops the captions, camera keyframes and annotations
 * after its end, with one warning for the file, so a quick look needs no edited copy. */
static void drop_late_captions(nt_scenario *sc)
{
    double end = sc->physics.duration, first = INFINITY;
    int kept = 0, captions = 0, others = 0;
    for (int i = 0; i < sc->caption_count; i++) {
        if (sc->captions[i].t > end) {
            captions++;
            first = fmin(first, sc->captions[i].t);
            continue;
        }
        sc->captions[kept] = sc->captions[i];
        sc->record.caption_defined[kept++] = sc->record.caption_defined[i];
    }
    for (int i = kept; i < sc->caption_count; i++)
        sc->record.caption_defined[i] = false;
    sc->caption_count = kept;
    /* Camera keyframes are in time order: those past the end go from the top. */
    while (sc->camera_key_count > 0 && sc->camera_keys[sc->camera_key_count - 1].t > end) {
        first = fmin(first, sc->camera_keys[sc->camera_key_count - 1].t);
        sc->record.camera_defined[--sc->camera_key_count] = false;
        others++;
    }
    kept = 0;
    for (int i = 0; i < sc->annotation_count; i++) {
        if (sc->annotations[i].t > end) {
            others++;
            first = fmin(first, sc->annotations[i].t);
            continue;
        }
        sc->annotations[kept] = sc->annotations[i];
        sc->record.annotation_defined[kept++] = sc->record.annotation_defined[i];
    }
    for (int i = kept; i < sc->annotation_count; i++)
        sc->record.annotation_defined[i] = false;
    sc->annotation_count = kept;
    int n = captions + others;
    if (n == 0)
        return;
    nt_log(NT_LOG_WARN, "%s: --duration %g s drops %d %s after it (the first at %g s)",
           sc->record.file[0] ? sc->record.file : sc->name, end, n,
           others == 0 ? (n == 1 ? "caption" : "captions") : "captions, camera keyframes or annotations", first);
}

static nt_result apply_overrides(const nt_study_def *def, nt_scenario *sc, nt_error *err)
{
    nt_error scratch = { 0 }; /* err may be NULL: a message for this function to read back */
    if (!err)
        err = &scratch;
    for (int k = 0; k < def->set_count; k++)
        if (nt_scenario_set(sc, def->sets[k], err) != NT_OK)
            return err->code;
    if (def->duration > 0.0) { /* blamed on --duration, not on the file's duration line */
        char set[64];
        snprintf(set, sizeof set, "scenario.duration=%.17g", def->duration);
        if (nt_scenario_set_option(sc, "--duration", set, err) != NT_OK)
            return err->code;
        drop_late_captions(sc);
    }
    nt_result r = nt_scenario_validate(sc, err);
    /* A controlled craft started off its steady state spends the transient getting there. */
    double tr = nt_control_transient(&sc->physics);
    if (r == NT_OK && tr > sc->physics.duration && !sc->physics.initial.omega_steady)
        nt_log(
            NT_LOG_WARN,
            "%s: the controller's transient (time constant %.3g s) is longer than the duration (%.3g s): the run "
            "shows mostly the settling; initial.omega = steady with initial.attitude = target starts on the steady state",
            sc->record.file[0] ? sc->record.file : sc->name, tr, sc->physics.duration);
    return r;
}

nt_result nt_study_load_scenario(const nt_study_def *def, const char *name_or_path, nt_scenario *dest, nt_error *err)
{
    nt_error scratch = { 0 }; /* err may be NULL: a message for this function to read back */
    if (!err)
        err = &scratch;
    if (!def || !name_or_path || !dest)
        return nt_error_set(err, NT_ERR_INPUT, "nt_study_load_scenario: %s is NULL",
                            !def            ? "def"
                            : !name_or_path ? "name_or_path"
                                            : "dest");
    if (nt_scenario_load(dest, name_or_path, err) != NT_OK)
        return err->code;
    return apply_overrides(def, dest, err);
}

/* A composite's pane names are paths relative to the composite's own file when such a file
 * exists there, else presets (or paths relative to the working directory). */
static void resolve_pane(const nt_scenario *composite, const char *pane, char *dest, size_t size)
{
    const char *slash = strrchr(composite->record.file, '/');
    if (pane[0] != '/' && slash) {
        snprintf(dest, size, "%.*s/%s", (int)(slash - composite->record.file), composite->record.file, pane);
        FILE *f = fopen(dest, "rb");
        if (f) {
            fclose(f);
            return;
        }
    }
    snprintf(dest, size, "%s", pane);
}

nt_result nt_study_load_panes(const nt_study_def *def, nt_scenario **panes, int *pane_count, char *title,
                              size_t title_size, nt_error *err)
{
    if (!def || !panes || !pane_count)
        return nt_error_set(err, NT_ERR_INPUT, "nt_study_load_panes: %s is NULL",
                            !def     ? "def"
                            : !panes ? "panes"
                                     : "pane_count");
    *pane_count = 0;
    *panes = NULL;
    if (title && title_size)
        title[0] = 0;
    const char *fallback = def->default_scenario ? def->default_scenario : "direct-vs-retrograde";
    const char *const *names = def->scenario_count > 0 ? def->scenarios : &fallback;
    int count = def->scenario_count > 0 ? def->scenario_count : 1;
    nt_scenario *list = calloc(NT_STUDY_MAX_SCENARIOS, sizeof *list);
    nt_scenario *top = malloc(sizeof *top);
    if (!list || !top) {
        free(list);
        free(top);
        return nt_error_set(err, NT_ERR_NOMEM, "out of memory");
    }
    int n = 0;
    nt_result r = NT_OK;
    for (int s = 0; s < count && r == NT_OK; s++) {
        if ((r = nt_study_load_scenario(def, names[s], top, err)) != NT_OK)
            break;
        if (top->pane_count == 0) {
            if (n < NT_STUDY_MAX_SCENARIOS)
                list[n++] = *top;
            continue;
        }
        if (title && title_size && count == 1)
            snprintf(title, title_size, "%s", top->title);
        for (int p = 0; p < top->pane_count && n < NT_STUDY_MAX_SCENARIOS; p++) {
            char path[NT_PATH_MAX + 16];
            resolve_pane(top, top->panes[p], path, sizeof path);
            /* the place of the panes line: "file:line: scenario.panes" */
            char where[NT_PATH_MAX + 48];
            int line = nt_scenario_key_line(top, "scenario.panes");
            if (line > 0)
                snprintf(where, sizeof where, "%s:%d: scenario.panes", top->record.file, line);
            else
                snprintf(where, sizeof where, "%s: scenario.panes", top->record.file);
            if ((r = nt_scenario_load(&list[n], path, err)) != NT_OK) {
                nt_error_prefix(err, "%s", where);
                break;
            }
            if (list[n].pane_count > 0) {
                r = nt_error_set(err, NT_ERR_INPUT, "%s: %s is itself a composite", where, path);
                break;
            }
            if (top->record.duration_given)
                list[n].physics.duration = top->physics.duration;
            if ((r = apply_overrides(def, &list[n], err)) != NT_OK)
                break;
            n++;
        }
    }
    free(top);
    if (r != NT_OK) {
        free(list);
        return r;
    }
    *panes = list;
    *pane_count = n;
    return NT_OK;
}

nt_result nt_study_create(const nt_study_def *def, nt_study **out, nt_error *err)
{
    if (!def || !out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_study_create: %s is NULL", !def ? "def" : "out");
    *out = NULL;
    nt_study *s = calloc(1, sizeof *s);
    if (!s)
        return nt_error_set(err, NT_ERR_NOMEM, "out of memory");
    const char *first = def->scenario_count > 0 ? def->scenarios[0]
                        : def->default_scenario ? def->default_scenario
                                                : "direct-vs-retrograde";
    nt_study_name_of(first, s->name, sizeof s->name);
    nt_result r = nt_study_load_panes(def, &s->scenarios, &s->pane_count, NULL, 0, err);
    if (r == NT_OK && s->pane_count > NT_STUDY_MAX_PANES)
        r = nt_error_set(err, NT_ERR_INPUT, "%d panes: at most %d side by side", s->pane_count, NT_STUDY_MAX_PANES);
    if (r != NT_OK) {
        nt_study_destroy(s);
        return r;
    }
    /* One clock for all panes, the one nt_frame_render draws them on. */
    for (int i = 0; i < s->pane_count; i++)
        s->panes[i] = (nt_pane){ .scenario = &s->scenarios[i] };
    nt_video_clock clock = nt_video_clock_of(s->panes, s->pane_count);
    s->duration = clock.duration;
    s->time_scale = clock.time_scale;
    *out = s;
    return NT_OK;
}

nt_result nt_study_integrate(nt_study *s, double t_end, double dt, nt_error *err)
{
    nt_error scratch = { 0 }; /* err may be NULL: a message for this function to read back */
    if (!err)
        err = &scratch;
    if (!s)
        return nt_error_set(err, NT_ERR_INPUT, "nt_study_integrate: %s is NULL", "s");
    /* Panels show the whole run's ranges, and captions may come from events found later: a
     * still of such a scenario integrates it all, so it is the video's frame at t. */
    for (int i = 0; i < s->pane_count; i++)
        if (nt_plot_video_whole_run(&s->scenarios[i]))
            t_end = -1.0;
    if (t_end < 0.0)
        t_end = s->duration;
    /* Samples every 1/60 s of video time keep traces smooth; but never more than
     * NT_STUDY_MAX_SAMPLES for the run, so memory does not grow with the render's length: past
     * that (a video longer than about 9 minutes, or a slow-motion time scale) the samples
     * thin out and frames between them interpolate (src/scene/scene.c), traces keep their
     * 1200 points a window. */
    if (dt <= 0.0)
        dt = fmax(s->time_scale / 60.0, t_end / (double)(NT_STUDY_MAX_SAMPLES - 2));
    double count_d = ceil(t_end / dt) + 2;
    if (!(count_d <= 20000000.0))
        return nt_error_set(err, NT_ERR_INPUT,
                            "%.3g trajectory samples: too many (lower the duration or raise view.time_scale)", count_d);
    int count = (int)count_d;
    for (int i = 0; i < s->pane_count; i++) {
        /* A second call (export refines its samples) replaces the first call's run. */
        nt_trajectory_destroy(&s->trajectories[i]);
        nt_model_destroy(s->models[i]);
        s->models[i] = NULL;
        if (nt_model_create(&s->scenarios[i].physics, &s->models[i], err) != NT_OK ||
            nt_trajectory_compute(s->models[i], dt, count, &s->trajectories[i], err) != NT_OK) {
            nt_error_prefix(err, "%s", s->scenarios[i].record.file);
            return err->code;
        }
        s->panes[i] = (nt_pane){ .scenario = &s->scenarios[i],
                                 .model = s->models[i],
                                 .trajectory = &s->trajectories[i] };
    }
    return NT_OK;
}

void nt_study_destroy(nt_study *s)
{
    if (!s)
        return;
    for (int i = 0; i < NT_STUDY_MAX_PANES; i++) {
        nt_trajectory_destroy(&s->trajectories[i]);
        nt_model_destroy(s->models[i]);
    }
    free(s->scenarios);
    free(s);
}

int nt_study_pane_count(const nt_study *s)
{
    return s ? s->pane_count : 0;
}
const nt_pane *nt_study_panes(const nt_study *s)
{
    return s ? s->panes : NULL;
}
const nt_scenario *nt_study_scenario(const nt_study *s, int pane)
{
    return s && pane >= 0 && pane < s->pane_count ? &s->scenarios[pane] : NULL;
}
double nt_study_duration(const nt_study *s)
{
    return s ? s->duration : 0.0;
}
double nt_study_time_scale(const nt_study *s)
{
    return s ? s->time_scale : 0.0;
}
const char *nt_study_name(const nt_study *s)
{
    return s ? s->name : "";
}

double nt_study_frame_count(const nt_study *s, int fps)
{
    if (!s)
        return NAN;
    return nt_video_clock_frames((nt_video_clock){ s->duration, s->time_scale }, fps);
}

double nt_study_frame_time(const nt_study *s, long k, int fps)
{
    if (!s)
        return NAN;
    return fmin((double)k * s->time_scale / fps, s->duration);
}
