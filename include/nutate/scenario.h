/* nutate — the scenario: a validated description of one satellite, its motion's start, and how
 * to show it. Parsed from an INI file (libinih) or a built-in preset, overridden by --set, then
 * validated in a pass of its own. Keys and units: docs/interface.md.
 * Owner: the scenario module.
 * Thread rule: any function from any thread at once, each call on its own nt_scenario (parsing included). */
#ifndef NUTATE_SCENARIO_H
#define NUTATE_SCENARIO_H

#include <stdbool.h>
#include <stddef.h>

#include "nutate/events.h"
#include "nutate/export.h"
#include "nutate/physics.h"
#include "nutate/result.h"
#include "nutate/vecmath.h"
#include "nutate/view.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NT_NAME_MAX 64
#define NT_TEXT_MAX 256
#define NT_PATH_MAX 1024
#define NT_SCENARIO_MAX_BYTES ((size_t)64 << 20) /* a scenario file's size limit (64 MiB) */
#define NT_SCENARIO_MAX_LINE 8190                /* bytes in one line, its end not counted */

/* A caption of the scenario's own, shown on the frame from t for a few seconds. */
#define NT_MAX_CAPTIONS 32
/* Where a caption sits in the 3-D view: low (the default), under the title band, or centred. */
typedef enum nt_caption_position { NT_CAPTION_BOTTOM, NT_CAPTION_TOP, NT_CAPTION_CENTER } nt_caption_position;
typedef struct nt_caption_def {
    double t;               /* s of simulated time */
    char text[NT_TEXT_MAX]; /* UTF-8 */
    double duration;        /* s of simulated time it holds before it fades; 0: 3 s of video */
    int position;           /* nt_caption_position */
} nt_caption_def;

/* A camera keyframe ([camera.N]): at t the inertial (or momentum) camera looks from azimuth
 * and elevation (as view.azimuth_deg, view.elevation_deg) at its target from `distance`;
 * between keyframes it eases in and out (smoothstep in time), from t = 0's view before the
 * first. A value not given holds the previous keyframe's (NaN, target -1). */
#define NT_MAX_CAMERA_KEYS 16
typedef enum nt_camera_target {
    NT_CAMERA_TARGET_ORIGIN, /* the point the view frames by default: the centre of all it draws */
    NT_CAMERA_TARGET_BODY,   /* the hull's centre */
    NT_CAMERA_TARGET_H       /* h's tip */
} nt_camera_target;
typedef struct nt_camera_key_def {
    double t;         /* s of simulated time */
    double azimuth;   /* rad; NaN: the previous keyframe's */
    double elevation; /* rad, -pi/2..pi/2; NaN: the previous keyframe's */
    double distance;  /* m from the target; 0: the view's own fit; NaN: the previous keyframe's */
    int target;       /* nt_camera_target; -1: the previous keyframe's */
} nt_camera_key_def;

/* An annotation ([annotation.N]): from t for `duration` (s simulated; 0: to the end) a text with
 * a leader line to a point that moves with the body: `at` is "h", "omega", "axis.1".."axis.3"
 * (the tip of that arrow) or three numbers, a body-frame point in m. */
#define NT_MAX_ANNOTATIONS 16
typedef struct nt_annotation_def {
    double t;               /* s of simulated time */
    double duration;        /* s of simulated time; 0: to the end of the run */
    char text[NT_TEXT_MAX]; /* UTF-8 */
    char at[NT_NAME_MAX];   /* what it points at (above) */
} nt_annotation_def;
/* What an annotation's `at` names. */
typedef enum nt_annotation_anchor {
    NT_ANCHOR_POINT,
    NT_ANCHOR_H,
    NT_ANCHOR_OMEGA,
    NT_ANCHOR_AXIS
} nt_annotation_anchor;
/* Reads `at`: the kind, the axis index 0..2 (NT_ANCHOR_AXIS) and the body-frame point (m,
 * NT_ANCHOR_POINT). false when it is none of those. */
NT_API bool nt_annotation_anchor_parse(const char *at, nt_annotation_anchor *kind, int *axis, nt_vec3 *point);

/* Where each key was set, for errors found after parsing. */
typedef struct nt_key_origin {
    char key[NT_NAME_MAX]; /* "section.key" as written, e.g. "body.mass", "wheel.1.speed"; a
                             * section's header as "[wheel.1]" */
    int line;              /* 1-based line in `file`; 0 when an option set it */
    char option[16];       /* the command-line option that set it ("--set", "--duration"), else "" */
} nt_key_origin;

/* Every key and section header of the largest scenario the limits allow (16 wheels, 32
 * captions, every key once: src/scenario/keys.c checks it at compile time), so the record
 * never runs out, whatever the file's size. */
#define NT_MAX_KEYS 512

/* The parse record: where the scenario came from and which keys and sections it set, so that
 * errors found after parsing name "file:line: key", and a file's choices can be told from
 * defaults (a composite's own duration, a figure's theme: src/study/). The physics and the view
 * never read it; a scenario built in C may leave it zero. */
typedef struct nt_scenario_record {
    char file[NT_PATH_MAX];                      /* source for messages: path, "preset:NAME" */
    bool shape_given;                            /* [body] shape was set (else inertia-only bodies are AUTO) */
    bool duration_given;                         /* [scenario] duration was set */
    bool wheel_defined[NT_MAX_WHEELS];           /* [wheel.N] sections seen */
    bool caption_defined[NT_MAX_CAPTIONS];       /* [caption.N] sections seen */
    bool camera_defined[NT_MAX_CAMERA_KEYS];     /* [camera.N] sections seen */
    bool annotation_defined[NT_MAX_ANNOTATIONS]; /* [annotation.N] sections seen */
    int key_count;
    nt_key_origin keys[NT_MAX_KEYS];
} nt_scenario_record;

#define NT_MAX_PANES 8

/* A scenario file: what to simulate (physics), how to show it (view, captions, title), or,
 * for a composite ([scenario] panes = a b ...), which other scenarios to show side by side
 * (it then has no body of its own), and the parse record. */
typedef struct nt_scenario {
    char name[NT_NAME_MAX];        /* preset name or file stem */
    char title[NT_TEXT_MAX];       /* UTF-8 */
    char description[NT_TEXT_MAX]; /* UTF-8 */
    nt_physics_def physics;
    nt_view_def view;
    int caption_count; /* highest N of the [caption.N] sections */
    nt_caption_def captions[NT_MAX_CAPTIONS];
    int pane_count; /* a composite's panes: presets or paths relative to this file */
    char panes[NT_MAX_PANES][NT_PATH_MAX];
    int camera_key_count; /* highest N of the [camera.N] sections */
    nt_camera_key_def camera_keys[NT_MAX_CAMERA_KEYS];
    int annotation_count; /* highest N of the [annotation.N] sections */
    nt_annotation_def annotations[NT_MAX_ANNOTATIONS];
    nt_scenario_record record;
} nt_scenario;

/* A caption's default, for C users building a scenario with designated initialisers (the
 * physics' parts: nutate/physics.h; the view's: nutate/view.h): at t = 0 with no text (a
 * caption without text is not shown). The parser starts from the same values. */
NT_API nt_caption_def nt_caption_def_default(void);
/* At t = 0, every value the previous keyframe's (NaN, target -1). */
NT_API nt_camera_key_def nt_camera_key_def_default(void);
/* At t = 0 to the end, no text, at h. */
NT_API nt_annotation_def nt_annotation_def_default(void);

/* Defaults for everything (a 20 s torque-free box); call before parsing. */
NT_API void nt_scenario_default(nt_scenario *sc);

/* Parses INI text (UTF-8, optional BOM, LF or CRLF) into sc, on top of its current values.
 * `file` names the source in messages. Errors: NT_ERR_INPUT with "file:line: key: why"; a key or
 * a section given twice (also under two names of one value: speed and speed_rpm) names both
 * lines. Safe from several threads at once (each on its own nt_scenario): libinih's process
 * settings are written once, before the first parse. */
NT_API nt_result nt_scenario_parse(nt_scenario *sc, const char *file, const char *text, nt_error *err);

/* Loads a scenario from a path or a preset name (a path wins when the file exists; a name with
 * no such preset and no such file is an error). Defaults, parse, no validation. */
NT_API nt_result nt_scenario_load(nt_scenario *sc, const char *path_or_preset, nt_error *err);

/* Applies one "section.key=value" override with the same parsing as the file. It overrides
 * what the file gave (that is its purpose); messages name --set ("--set: key: why"). */
NT_API nt_result nt_scenario_set(nt_scenario *sc, const char *assignment, nt_error *err);
/* nt_scenario_set for a value that a command-line option gave (`option`, e.g. "--duration",
 * at most 15 bytes): messages then name that option ("--duration: scenario.duration: why"). */
NT_API nt_result nt_scenario_set_option(nt_scenario *sc, const char *option, const char *assignment, nt_error *err);

/* Checks the physics (as nt_physics_validate), the view, the captions and the panels;
 * messages name the file and line where the offending key was set. */
NT_API nt_result nt_scenario_validate(const nt_scenario *sc, nt_error *err);

/* Merges the scenario's [caption.N] (those with a text) into the list, keeping time order (a
 * caption at the time of an event comes after it). */
NT_API nt_result nt_events_add_captions(const nt_scenario *sc, nt_event_list *list, nt_error *err);

/* Line where "section.key" was set (under either of its names: wheel.1.speed for
 * wheel.1.speed_rpm), 0 when not set or set by an option. */
NT_API int nt_scenario_key_line(const nt_scenario *sc, const char *key);
/* Whether a file or an option gave "section.key" (else it has its default). */
NT_API bool nt_scenario_key_given(const nt_scenario *sc, const char *key);

/* Built-in presets: the files of examples/ compiled in. */
typedef struct nt_preset {
    const char *name;        /* file stem */
    const char *description; /* the `description` key of [scenario] */
    const char *text;        /* the file's text */
} nt_preset;
NT_API int nt_preset_count(void);
NT_API const nt_preset *nt_preset_get(int index);
NT_API const nt_preset *nt_preset_find(const char *name);

#ifdef __cplusplus
}
#endif
#endif
