/* nutate — a study exported for viewers that turn it in 3-D: a glTF 2.0 file (.glb or .gltf)
 * or one self-contained HTML page (three.js and the glb inlined), what `nutate export` writes.
 *
 *   nt_study *s;  nt_study_create(&def, &s, &err);
 *   nt_export_def x = nt_export_def_default();  x.path = "run.html";
 *   nt_study_export(s, &x, NULL, &err);        (integrates the study itself)
 *
 * Each pane is a scene of its own; its nodes carry stable names (docs/export.md) and one
 * animation moves them as nutate draws them, view.magnify applied: the hull as quaternion
 * keyframes chosen so that glTF's slerp between them stays within def.tolerance of the
 * trajectory's samples, the wheels' marks, h and omega (direction and length), the body cone
 * riding the hull; traces are line strips of the whole run. The default camera is the one
 * `nutate still --no-overlay` frames at def.width x def.height.
 * Thread rule: one study per thread. Owner: the study module. */
#ifndef NUTATE_STUDY_EXPORT_H
#define NUTATE_STUDY_EXPORT_H

#include <stddef.h>

#include "nutate/export.h"
#include "nutate/result.h"
#include "nutate/study.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct nt_export_def {
    const char *path;  /* .glb, .gltf or .html (case-insensitive) */
    int width, height; /* px of the view the default camera frames; 0: 1280 x 720 */
    double tolerance;  /* rad for rotations, body sizes for lengths; 0: 1e-4 */
    int sample_rate;   /* trajectory samples per s of video time; 0: 120 */
} nt_export_def;

NT_API nt_export_def nt_export_def_default(void);

typedef struct nt_export_report {
    size_t bytes;                     /* of the file written */
    size_t glb_bytes;                 /* of the glb (inside the HTML page for .html) */
    int panes, nodes, channels, keys; /* keys: in all channels together */
    int samples;                      /* trajectory samples of the longest pane */
    double rotation_error;            /* rad: the largest slerp deviation from a sample, every channel */
} nt_export_report;

/* Integrates the study (def->sample_rate samples per video s) and writes def->path.
 * NT_ERR_INPUT for a bad extension or size; report may be NULL. */
NT_API nt_result nt_study_export(nt_study *s, const nt_export_def *def, nt_export_report *report, nt_error *err);

#ifdef __cplusplus
}
#endif

#endif
