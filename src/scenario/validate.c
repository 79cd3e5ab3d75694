/* nutate — the validation pass: a parsed scenario is checked for sense before anything runs:
 * its physics (nt_physics_validate, src/sim/validate_physics.c, with what only a file can get
 * wrong), then the view, the captions and the panels. Every message names where the offending
 * key was set: "file:line: key: why". */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "keys.h"
#include "nutate/scenario.h"
#include "validate.h"

nt_result nt_validate_fail(const nt_scenario_record *rec, nt_error *err, const char *key, const char *fmt, ...)
{
    char why[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, sizeof why, fmt, ap);
    va_end(ap);
    if (!rec)
        return nt_error_set(err, NT_ERR_INPUT, "%s: %s", key, why);
    /* the key as the user wrote it (wheel.1.speed, not wheel.1.speed_rpm), where it was written */
    int i = nt_record_key_index(rec, key);
    const nt_key_origin *o = i >= 0 ? &rec->keys[i] : NULL;
    if (o && o->line > 0)
        return nt_error_set(err, NT_ERR_INPUT, "%s:%d: %s: %s", rec->file, o->line, o->key, why);
    if (o)
        return nt_error_set(err, NT_ERR_INPUT, "%s: %s: %s", o->option[0] ? o->option : "--set", o->key, why);
    return nt_error_set(err, NT_ERR_INPUT, "%s: %s: %s", rec->file, key, why);
}

int nt_record_key_index(const nt_scenario_record *rec, const char *key)
{
    return nt_key_record_find(rec, key);
}

/* The physics, as nt_physics_validate checks it, and what only a file can get wrong: [wheel.N]
 * sections with a gap, a tolerance written as 0 (in C, 0 is the model kind's). Its message,
 * "key: why", gets the line where the key was set, and the key as the file wrote it (a file
 * that gave the orbit's altitude is told about the altitude: nt_key_record_find). */
static nt_result validate_physics(const nt_scenario_record *rec, const nt_physics_def *p, nt_error *err)
{
    char key[NT_NAME_MAX];
    if (p->wheel_count > 0 && p->wheel_count <= NT_MAX_WHEELS && nt_record_any(rec->wheel_defined, p->wheel_count))
        for (int i = 0; i < p->wheel_count; i++)
            if (!rec->wheel_defined[i]) {
                snprintf(key, sizeof key, "wheel.%d", i + 1);
                return nt_validate_fail(rec, err, key,
                                        "missing: wheels are numbered 1, 2, ... without gaps (wheel.%d exists)",
                                        p->wheel_count);
            }
    if (p->integrator.rtol == 0.0 && nt_record_key_index(rec, "integrator.rtol") >= 0)
        return nt_validate_fail(rec, err, "integrator.rtol", "must be in (0, 1) (got 0)");
    if (p->integrator.atol == 0.0 && nt_record_key_index(rec, "integrator.atol") >= 0)
        return nt_validate_fail(rec, err, "integrator.atol", "must be positive (got 0)");
    nt_error e = { 0 };
    if (nt_physics_validate(p, &e) == NT_OK)
        return NT_OK;
    const char *colon = strstr(e.message, ": ");
    if (!colon || (size_t)(colon - e.message) >= sizeof key)
        return nt_validate_fail(rec, err, "physics", "%s", e.message);
    snprintf(key, sizeof key, "%.*s", (int)(colon - e.message), e.message);
    return nt_validate_fail(rec, err, key, "%s", colon + 2);
}

static nt_result validate_captions(const nt_scenario *sc, nt_error *err)
{
    char key[NT_NAME_MAX];
    /* A file's [caption.N] sections must run 1, 2, ... without gaps, each with its t; captions
     * built in C (no section in the record) need only their text. */
    if (sc->caption_count < 0 || sc->caption_count > NT_MAX_CAPTIONS)
        return nt_validate_fail(&sc->record, err, "caption", "%d captions: 0 to %d", sc->caption_count,
                                NT_MAX_CAPTIONS);
    bool parsed = nt_record_any(sc->record.caption_defined, sc->caption_count);
    for (int i = 0; i < sc->caption_count; i++) {
        const nt_caption_def *c = &sc->captions[i];
        if (parsed && !sc->record.caption_defined[i]) {
            snprintf(key, sizeof key, "caption.%d", i + 1);
            return nt_validate_fail(&sc->record, err, key,
                                    "missing: captions are numbered 1, 2, ... without gaps (caption.%d exists)",
                                    sc->caption_count);
        }
        snprintf(key, sizeof key, "caption.%d.t", i + 1);
        if (parsed && nt_record_key_index(&sc->record, key) < 0)
            return nt_validate_fail(&sc->record, err, key, "missing: each caption needs t (s) and text");
        if (!(c->t >= 0.0 && c->t <= sc->physics.duration))
            return nt_validate_fail(&sc->record, err, key, "must be within the run, 0..%g s (got %g)",
                                    sc->physics.duration, c->t);
        snprintf(key, sizeof key, "caption.%d.duration", i + 1);
        if (!(c->duration >= 0.0 && c->duration <= 1e9))
            return nt_validate_fail(&sc->record, err, key, "must be 0 (the default hold) to 1e9 s (got %g)",
                                    c->duration);
        snprintf(key, sizeof key, "caption.%d.position", i + 1);
        if (c->position < NT_CAPTION_BOTTOM || c->position > NT_CAPTION_CENTER)
            return nt_validate_fail(&sc->record, err, key, "must be bottom, top or center");
        snprintf(key, sizeof key, "caption.%d.text", i + 1);
        if (!c->text[0])
            return nt_validate_fail(&sc->record, err, key, "must not be empty");
        char why[128];
        if (!nt_key_text_ok(c->text, why, sizeof why))
            return nt_validate_fail(&sc->record, err, key, "%s", why);
    }
    return NT_OK;
}

static nt_result validate_view(const nt_scenario *sc, nt_error *err)
{
    const nt_view_def *v = &sc->view;
    if (!nonnegative(v->trace_seconds))
        return nt_validate_fail(&sc->record, err, "view.trace_seconds", "must be a finite number of s >= 0 (got %g)",
                                v->trace_seconds);
    if (!nonnegative(v->camera_distance))
        return nt_validate_fail(&sc->record, err, "view.camera_distance",
                                "must be a finite number of m >= 0 (0: automatic; got %g)", v->camera_distance);
    if (!isfinite(v->azimuth))
        return nt_validate_fail(&sc->record, err, "view.azimuth_deg", "must be finite");
    if (!(fabs(v->elevation) <= NT_PI / 2.0))
        return nt_validate_fail(&sc->record, err, "view.elevation_deg", "must be within -90..90 (got %g)",
                                v->elevation * 180.0 / NT_PI);
    if (!nonnegative(v->time_scale) || v->time_scale > 1.0e7)
        return nt_validate_fail(&sc->record, err, "view.time_scale",
                                "must be in [0, 1e7] simulated s per video s (0: automatic; got %g)", v->time_scale);
    if (!(v->magnify > 0.0) || v->magnify > 1.0e9)
        return nt_validate_fail(&sc->record, err, "view.magnify",
                                "must be a factor in (0, 1e9] (1: the motion as it is)");
    /* The deviation is measured from the controller's target: without one there is no nominal
     * attitude to magnify about (a free body's turn is the motion itself). */
    if (v->magnify != 1.0 && sc->physics.control.law == NT_CONTROL_NONE)
        return nt_validate_fail(&sc->record, err, "view.magnify",
                                "needs [control] (the deviation drawn magnified is from its target attitude)");
    if ((v->camera == NT_VIEW_CAMERA_LVLH || v->camera == NT_VIEW_CAMERA_ORBIT) && !sc->physics.orbit.enabled)
        return nt_validate_fail(&sc->record, err, "view.camera", "lvlh and orbit need an [orbit] section");
    return NT_OK;
}

nt_result nt_scenario_validate(const nt_scenario *sc, nt_error *err)
{
    if (!sc)
        return nt_error_set(err, NT_ERR_INPUT, "nt_scenario_validate: %s is NULL", "sc");
    const nt_scenario_record *rec = &sc->record;
    char why[160];
    if (!nt_key_text_ok(sc->title, why, sizeof why))
        return nt_validate_fail(rec, err, "scenario.title", "%s", why);
    if (!nt_key_text_ok(sc->description, why, sizeof why))
        return nt_validate_fail(rec, err, "scenario.description", "%s", why);
    if (sc->pane_count < 0 || sc->pane_count > NT_MAX_PANES)
        return nt_validate_fail(rec, err, "scenario.panes", "%d panes: 0 to %d", sc->pane_count, NT_MAX_PANES);
    nt_result r;
    if (sc->pane_count > 0) { /* a composite: its panes are validated when they are loaded */
        /* and it has nothing else of its own: a [body] or [view] beside the panes would be ignored */
        for (int i = 0; i < rec->key_count; i++) {
            const nt_key_origin *o = &rec->keys[i];
            if (o->line > 0 && strcmp(o->key, "[scenario]") != 0 && strncmp(o->key, "scenario.", 9) != 0)
                return nt_error_set(err, NT_ERR_INPUT,
                                    "%s:%d: %s: a composite (scenario.panes) has only [scenario] (title, description, "
                                    "duration, panes): put it in the panes' files, or --set it for every pane",
                                    rec->file, o->line, o->key);
        }
        nt_physics_def own = nt_physics_def_default(); /* its duration alone is its own */
        own.duration = sc->physics.duration;
        return validate_physics(rec, &own, err);
    }
    if ((r = validate_physics(rec, &sc->physics, err)) != NT_OK)
        return r;
    if ((r = validate_view(sc, err)) != NT_OK)
        return r;
    if ((r = validate_captions(sc, err)) != NT_OK)
        return r;
    if ((r = nt_validate_moves(sc, err)) != NT_OK)
        return r;
    for (int i = 0; i < sc->view.plot_count; i++) {
        nt_plot_kind k = sc->view.plots[i];
        if (!nt_plot_kind_applies(k, &sc->physics))
            return nt_validate_fail(rec, err, "view.plots", "%s needs %s", nt_plot_kind_name(k),
                                    k == NT_PLOT_WHEELS || k == NT_PLOT_JITTER ? "wheels"
                                    : k == NT_PLOT_ATTITUDE_JITTER             ? "an imbalanced wheel"
                                                                               : "an [orbit]");
    }
    return NT_OK;
}
