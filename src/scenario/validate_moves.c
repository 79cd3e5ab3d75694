/* nutate — the checks of a scenario's camera keyframes ([camera.N]) and annotations
 * ([annotation.N]), and what an annotation's `at` names. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "keys.h"
#include "validate.h"

bool nt_annotation_anchor_parse(const char *at, nt_annotation_anchor *kind, int *axis, nt_vec3 *point)
{
    if (!at || !kind || !axis || !point)
        return false;
    *axis = 0;
    *point = nt_vec3_zero();
    if (strcmp(at, "h") == 0 || strcmp(at, "omega") == 0) {
        *kind = at[0] == 'h' ? NT_ANCHOR_H : NT_ANCHOR_OMEGA;
        return true;
    }
    if (strncmp(at, "axis.", 5) == 0 && at[5] >= '1' && at[5] <= '3' && at[6] == 0) {
        *kind = NT_ANCHOR_AXIS;
        *axis = at[5] - '1';
        return true;
    }
    double v[3];
    char *end = NULL;
    const char *c = at;
    for (int i = 0; i < 3; i++) {
        v[i] = strtod(c, &end);
        if (end == c || !isfinite(v[i]))
            return false;
        c = end;
    }
    while (*c == ' ' || *c == '\t')
        c++;
    if (*c)
        return false;
    *kind = NT_ANCHOR_POINT;
    *point = (nt_vec3){ v[0], v[1], v[2] };
    return true;
}

/* Sections numbered 1, 2, ... without gaps, each with its t within the run. */
static nt_result numbered(const nt_scenario_record *rec, const bool *defined, int count, const char *name, double t,
                          int i, double duration, nt_error *err)
{
    char key[NT_NAME_MAX];
    bool parsed = nt_record_any(defined, count);
    if (parsed && !defined[i]) {
        snprintf(key, sizeof key, "%s.%d", name, i + 1);
        return nt_validate_fail(rec, err, key, "missing: [%s.N] are numbered 1, 2, ... without gaps (%s.%d exists)",
                                name, name, count);
    }
    snprintf(key, sizeof key, "%s.%d.t", name, i + 1);
    if (parsed && nt_record_key_index(rec, key) < 0)
        return nt_validate_fail(rec, err, key, "missing: each [%s.N] needs t (s)", name);
    if (!(t >= 0.0 && t <= duration))
        return nt_validate_fail(rec, err, key, "must be within the run, 0..%g s (got %g)", duration, t);
    return NT_OK;
}

nt_result nt_validate_moves(const nt_scenario *sc, nt_error *err)
{
    const nt_scenario_record *rec = &sc->record;
    char key[NT_NAME_MAX];
    if (sc->camera_key_count < 0 || sc->camera_key_count > NT_MAX_CAMERA_KEYS || sc->annotation_count < 0 ||
        sc->annotation_count > NT_MAX_ANNOTATIONS)
        return nt_validate_fail(rec, err, "camera", "0 to %d camera keyframes and 0 to %d annotations",
                                NT_MAX_CAMERA_KEYS, NT_MAX_ANNOTATIONS);
    for (int i = 0; i < sc->camera_key_count; i++) {
        const nt_camera_key_def *k = &sc->camera_keys[i];
        nt_result r = numbered(rec, rec->camera_defined, sc->camera_key_count, "camera", k->t, i, sc->physics.duration,
                               err);
        if (r != NT_OK)
            return r;
        snprintf(key, sizeof key, "camera.%d.t", i + 1);
        if (i > 0 && !(k->t > sc->camera_keys[i - 1].t))
            return nt_validate_fail(rec, err, key,
                                    "must come after camera.%d's t (%g s): keyframes in time order (got %g)", i,
                                    sc->camera_keys[i - 1].t, k->t);
        snprintf(key, sizeof key, "camera.%d.elevation_deg", i + 1);
        if (!isnan(k->elevation) && !(fabs(k->elevation) <= 0.5 * NT_PI + 1e-12))
            return nt_validate_fail(rec, err, key, "must be within -90..90 (got %g)", k->elevation * 180.0 / NT_PI);
        snprintf(key, sizeof key, "camera.%d.azimuth_deg", i + 1);
        if (!isnan(k->azimuth) && !(fabs(k->azimuth) <= 1e6))
            return nt_validate_fail(rec, err, key, "must be a finite angle within ±1e6 rad (got %g)", k->azimuth);
        snprintf(key, sizeof key, "camera.%d.distance", i + 1);
        if (!isnan(k->distance) && !(k->distance >= 0.0 && k->distance <= 1e12))
            return nt_validate_fail(rec, err, key, "must be 0 (the view's fit) to 1e12 m (got %g)", k->distance);
        snprintf(key, sizeof key, "camera.%d.target", i + 1);
        if (k->target < -1 || k->target > NT_CAMERA_TARGET_H)
            return nt_validate_fail(rec, err, key, "must be origin, body or h");
    }
    for (int i = 0; i < sc->annotation_count; i++) {
        const nt_annotation_def *a = &sc->annotations[i];
        nt_result r = numbered(rec, rec->annotation_defined, sc->annotation_count, "annotation", a->t, i,
                               sc->physics.duration, err);
        if (r != NT_OK)
            return r;
        snprintf(key, sizeof key, "annotation.%d.duration", i + 1);
        if (!(a->duration >= 0.0 && a->duration <= 1e12))
            return nt_validate_fail(rec, err, key, "must be 0 (to the end) to 1e12 s (got %g)", a->duration);
        snprintf(key, sizeof key, "annotation.%d.text", i + 1);
        char why[128];
        if (!a->text[0])
            return nt_validate_fail(rec, err, key, "must not be empty");
        if (!nt_key_text_ok(a->text, why, sizeof why))
            return nt_validate_fail(rec, err, key, "%s", why);
        snprintf(key, sizeof key, "annotation.%d.at", i + 1);
        nt_annotation_anchor kind;
        int axis;
        nt_vec3 p;
        if (!nt_annotation_anchor_parse(a->at, &kind, &axis, &p))
            return nt_validate_fail(rec, err, key,
                                    "'%s': h, omega, axis.1, axis.2, axis.3 or a body-frame point x y z (m)", a->at);
    }
    return NT_OK;
}
