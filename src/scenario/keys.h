/* nutate — the table of scenario keys (private to the scenario module). */
#ifndef NT_SCENARIO_KEYS_H
#define NT_SCENARIO_KEYS_H

#include <stdbool.h>
#include <stddef.h>

#include "nutate/scenario.h"

#define NT_EARTH_RADIUS 6378137.0 /* m, WGS-84 equatorial, for [orbit] altitude */

typedef enum nt_key_type {
    NT_KEY_DOUBLE,  /* one number, times `scale` */
    NT_KEY_VEC3,    /* three numbers, times `scale` */
    NT_KEY_QUAT,    /* qw qx qy qz, unit */
    NT_KEY_INERTIA, /* Ixx Iyy Izz [Ixy Ixz Iyz] */
    NT_KEY_BOOL,
    NT_KEY_STRING,    /* `scale` is the buffer size */
    NT_KEY_ENUM,      /* one of `names`, stored as int */
    NT_KEY_EULER,     /* three angles, deg -> rad */
    NT_KEY_EULER_SEQ, /* 313, 123, ... */
    NT_KEY_ALTITUDE,  /* m above the Earth's equatorial radius, stored as a radius */
    NT_KEY_PANES,     /* names of other scenarios */
    NT_KEY_PLOTS      /* comma-separated panel kinds (plot_panels.h) */
} nt_key_type;

typedef struct nt_key_spec {
    const char *section; /* "wheel" for all [wheel.N] */
    const char *name;
    nt_key_type type;
    size_t offset;            /* into nt_scenario, or nt_wheel_def for wheels */
    double scale;             /* unit conversion (deg, rpm), or string capacity */
    const char *const *names; /* for NT_KEY_ENUM */
} nt_key_spec;

bool nt_key_section_known(const char *section);
bool nt_key_wheel_index(const char *section, int *index);
bool nt_key_caption_index(const char *section, int *index);    /* [caption.N], N >= 1 */
bool nt_key_camera_index(const char *section, int *index);     /* [camera.N], N >= 1 */
bool nt_key_annotation_index(const char *section, int *index); /* [annotation.N], N >= 1 */
/* Notes a [camera.N] or [annotation.N] as seen (a camera keyframe starts from its defaults). */
void nt_key_section_begin(nt_scenario *sc, const char *section);
const nt_key_spec *nt_key_find(const char *section, const char *name);
/* [wheel.01], [caption.007]: a numbered section spelled with leading zeros (refused: one
 * spelling each, so [wheel.1] and [wheel.01] cannot both be wheel 1). */
bool nt_key_leading_zero(const char *section);
/* The index in rec of "section.key" or of the other name of the same value (wheel.1.speed for
 * wheel.1.speed_rpm, orbit.altitude for orbit.radius), -1 when not set or rec is NULL. */
int nt_key_record_find(const nt_scenario_record *rec, const char *key);
/* Comma-separated names of a section's keys, for "unknown key" messages. */
void nt_key_list(const char *section, char *dest, size_t size);
/* Text keys (titles, descriptions): valid UTF-8 without control characters; false with the
 * reason in `why`. */
bool nt_key_text_ok(const char *value, char *why, size_t why_size);
/* Parses `value` and stores it; false with the reason in `why`. */
bool nt_key_apply(nt_scenario *sc, const char *section, const nt_key_spec *k, const char *value, char *why,
                  size_t why_size);

#endif
