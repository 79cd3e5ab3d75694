/* nutate — the scenario keys: one table says, for every [section] key, how its value parses
 * and where it goes. Parsing checks syntax only (a number, three numbers, one of a list);
 * physical ranges are validate.c's job, so both files and --set get the same checks. */
#include "keys.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "nutate/format.h"

#include "nutate/attitude.h"

#define DEG (NT_PI / 180.0)
#define RPM (2.0 * NT_PI / 60.0)

static const char *const shape_names[] = { "box", "cylinder", "shell", "sphere", NULL };
static const char *const frame_names[] = { "inertial", "lvlh", NULL };
static const char *const law_names[] = { "none", "lyapunov", NULL };
static const char *const method_names[] = { "rk4", "dopri5", "dop853", NULL };
static const char *const theme_names[] = { "dark", "light", NULL };
static const char *const camera_names[] = { "auto", "inertial", "body", "momentum", "lvlh", "orbit", NULL };
static const char *const caption_position_names[] = { "bottom", "top", "center", NULL };
static const char *const camera_target_names[] = { "origin", "body", "h", NULL };

#define SC(field) offsetof(nt_scenario, field)
#define WH(field) offsetof(nt_wheel_def, field)

/* Keys of the fixed sections; offsets into nt_scenario. */
static const nt_key_spec scenario_keys[] = {
    { "scenario", "title", NT_KEY_STRING, SC(title), sizeof(((nt_scenario *)0)->title), NULL },
    { "scenario", "description", NT_KEY_STRING, SC(description), sizeof(((nt_scenario *)0)->description), NULL },
    { "scenario", "duration", NT_KEY_DOUBLE, SC(physics.duration), 1.0, NULL },
    { "scenario", "panes", NT_KEY_PANES, 0, 0, NULL },
    { "body", "shape", NT_KEY_ENUM, SC(physics.body.shape), 0, shape_names },
    { "body", "radius", NT_KEY_DOUBLE, SC(physics.body.radius), 1.0, NULL },
    { "body", "length", NT_KEY_DOUBLE, SC(physics.body.length), 1.0, NULL },
    { "body", "size", NT_KEY_VEC3, SC(physics.body.size), 1.0, NULL },
    { "body", "mass", NT_KEY_DOUBLE, SC(physics.body.mass), 1.0, NULL },
    { "body", "inertia", NT_KEY_INERTIA, SC(physics.body.inertia), 0, NULL },
    { "initial", "omega", NT_KEY_VEC3, SC(physics.initial.omega), 1.0, NULL },
    { "initial", "omega_rpm", NT_KEY_VEC3, SC(physics.initial.omega), RPM, NULL },
    { "initial", "attitude", NT_KEY_QUAT, SC(physics.initial.attitude), 0, NULL },
    { "initial", "euler_deg", NT_KEY_EULER, SC(physics.initial.euler), DEG, NULL },
    { "initial", "euler_sequence", NT_KEY_EULER_SEQ, SC(physics.initial.euler_sequence), 0, NULL },
    { "initial", "frame", NT_KEY_ENUM, SC(physics.initial.frame), 0, frame_names },
    { "damper", "inertia", NT_KEY_DOUBLE, SC(physics.damper.inertia), 1.0, NULL },
    { "damper", "damping", NT_KEY_DOUBLE, SC(physics.damper.damping), 1.0, NULL },
    { "control", "law", NT_KEY_ENUM, SC(physics.control.law), 0, law_names },
    { "control", "k_omega", NT_KEY_DOUBLE, SC(physics.control.k_omega), 1.0, NULL },
    { "control", "k_q", NT_KEY_DOUBLE, SC(physics.control.k_q), 1.0, NULL },
    { "control", "target", NT_KEY_QUAT, SC(physics.control.target), 0, NULL },
    { "control", "target_frame", NT_KEY_ENUM, SC(physics.control.target_frame), 0, frame_names },
    { "orbit", "radius", NT_KEY_DOUBLE, SC(physics.orbit.radius), 1.0, NULL },
    { "orbit", "altitude", NT_KEY_ALTITUDE, SC(physics.orbit.radius), 1.0, NULL },
    { "orbit", "eccentricity", NT_KEY_DOUBLE, SC(physics.orbit.eccentricity), 1.0, NULL },
    { "orbit", "inclination_deg", NT_KEY_DOUBLE, SC(physics.orbit.inclination), DEG, NULL },
    { "orbit", "inclination", NT_KEY_DOUBLE, SC(physics.orbit.inclination), 1.0, NULL },
    { "orbit", "mu", NT_KEY_DOUBLE, SC(physics.orbit.mu), 1.0, NULL },
    { "orbit", "gravity_gradient", NT_KEY_BOOL, SC(physics.orbit.gravity_gradient), 0, NULL },
    { "integrator", "method", NT_KEY_ENUM, SC(physics.integrator.method), 0, method_names },
    { "integrator", "rtol", NT_KEY_DOUBLE, SC(physics.integrator.rtol), 1.0, NULL },
    { "integrator", "atol", NT_KEY_DOUBLE, SC(physics.integrator.atol), 1.0, NULL },
    { "integrator", "step", NT_KEY_DOUBLE, SC(physics.integrator.step), 1.0, NULL },
    { "view", "show_h", NT_KEY_BOOL, SC(view.show_h), 0, NULL },
    { "view", "show_omega", NT_KEY_BOOL, SC(view.show_omega), 0, NULL },
    { "view", "show_axes", NT_KEY_BOOL, SC(view.show_axes), 0, NULL },
    { "view", "show_cones", NT_KEY_BOOL, SC(view.show_cones), 0, NULL },
    { "view", "show_trace", NT_KEY_BOOL, SC(view.show_trace), 0, NULL },
    { "view", "show_labels", NT_KEY_BOOL, SC(view.show_labels), 0, NULL },
    { "view", "trace_seconds", NT_KEY_DOUBLE, SC(view.trace_seconds), 1.0, NULL },
    { "view", "camera_distance", NT_KEY_DOUBLE, SC(view.camera_distance), 1.0, NULL },
    { "view", "azimuth_deg", NT_KEY_DOUBLE, SC(view.azimuth), DEG, NULL },
    { "view", "elevation_deg", NT_KEY_DOUBLE, SC(view.elevation), DEG, NULL },
    { "view", "time_scale", NT_KEY_DOUBLE, SC(view.time_scale), 1.0, NULL },
    { "view", "magnify", NT_KEY_DOUBLE, SC(view.magnify), 1.0, NULL },
    { "view", "plots", NT_KEY_PLOTS, SC(view.plots), 0, NULL },
    { "view", "theme", NT_KEY_ENUM, SC(view.theme), 0, theme_names },
    { "view", "camera", NT_KEY_ENUM, SC(view.camera), 0, camera_names },
    { "view", "show_params", NT_KEY_BOOL, SC(view.show_params), 0, NULL },
    { "view", "show_ellipsoid", NT_KEY_BOOL, SC(view.show_ellipsoid), 0, NULL },
    { NULL, NULL, 0, 0, 0, NULL },
};

/* Keys of each [caption.N]; offsets into nt_caption_def. */
#define CP(field) offsetof(nt_caption_def, field)
static const nt_key_spec caption_keys[] = {
    { "caption", "t", NT_KEY_DOUBLE, CP(t), 1.0, NULL },
    { "caption", "text", NT_KEY_STRING, CP(text), sizeof(((nt_caption_def *)0)->text), NULL },
    { "caption", "duration", NT_KEY_DOUBLE, CP(duration), 1.0, NULL },
    { "caption", "position", NT_KEY_ENUM, CP(position), 0, caption_position_names },
    { NULL, NULL, 0, 0, 0, NULL },
};

/* Keys of each [camera.N]; offsets into nt_camera_key_def. */
#define CK(field) offsetof(nt_camera_key_def, field)
static const nt_key_spec camera_keys[] = {
    { "camera", "t", NT_KEY_DOUBLE, CK(t), 1.0, NULL },
    { "camera", "azimuth_deg", NT_KEY_DOUBLE, CK(azimuth), DEG, NULL },
    { "camera", "elevation_deg", NT_KEY_DOUBLE, CK(elevation), DEG, NULL },
    { "camera", "distance", NT_KEY_DOUBLE, CK(distance), 1.0, NULL },
    { "camera", "target", NT_KEY_ENUM, CK(target), 0, camera_target_names },
    { NULL, NULL, 0, 0, 0, NULL },
};

/* Keys of each [annotation.N]; offsets into nt_annotation_def. */
#define AN(field) offsetof(nt_annotation_def, field)
static const nt_key_spec annotation_keys[] = {
    { "annotation", "t", NT_KEY_DOUBLE, AN(t), 1.0, NULL },
    { "annotation", "duration", NT_KEY_DOUBLE, AN(duration), 1.0, NULL },
    { "annotation", "text", NT_KEY_STRING, AN(text), sizeof(((nt_annotation_def *)0)->text), NULL },
    { "annotation", "at", NT_KEY_STRING, AN(at), sizeof(((nt_annotation_def *)0)->at), NULL },
    { NULL, NULL, 0, 0, 0, NULL },
};

/* Keys of each [wheel.N]; offsets into nt_wheel_def. */
static const nt_key_spec wheel_keys[] = {
    { "wheel", "axis", NT_KEY_VEC3, WH(axis), 1.0, NULL },
    { "wheel", "position", NT_KEY_VEC3, WH(position), 1.0, NULL },
    { "wheel", "mass", NT_KEY_DOUBLE, WH(mass), 1.0, NULL },
    { "wheel", "axial_inertia", NT_KEY_DOUBLE, WH(axial_inertia), 1.0, NULL },
    { "wheel", "transverse_inertia", NT_KEY_DOUBLE, WH(transverse_inertia), 1.0, NULL },
    { "wheel", "speed_rpm", NT_KEY_DOUBLE, WH(speed), RPM, NULL },
    { "wheel", "speed", NT_KEY_DOUBLE, WH(speed), 1.0, NULL },
    { "wheel", "static_imbalance", NT_KEY_DOUBLE, WH(static_imbalance), 1.0, NULL },
    { "wheel", "dynamic_imbalance", NT_KEY_DOUBLE, WH(dynamic_imbalance), 1.0, NULL },
    { "wheel", "phase_deg", NT_KEY_DOUBLE, WH(phase), DEG, NULL },
    { "wheel", "phase", NT_KEY_DOUBLE, WH(phase), 1.0, NULL },
    { "wheel", "friction", NT_KEY_DOUBLE, WH(friction), 1.0, NULL },
    { "wheel", "motor_torque", NT_KEY_DOUBLE, WH(motor_torque), 1.0, NULL },
    { "wheel", "max_speed_rpm", NT_KEY_DOUBLE, WH(max_speed), RPM, NULL },
    { "wheel", "max_speed", NT_KEY_DOUBLE, WH(max_speed), 1.0, NULL },
    { NULL, NULL, 0, 0, 0, NULL },
};

static const char *const section_names[] = { "scenario", "body",       "initial", "damper", "control",
                                             "orbit",    "integrator", "view",    NULL };

#define COUNT(table) (sizeof(table) / sizeof((table)[0]) - 1)
/* The parse record holds every key and section header of the largest file (nt_key_record). */
_Static_assert(COUNT(scenario_keys) + COUNT(section_names) + NT_MAX_WHEELS * (COUNT(wheel_keys) + 1) +
                       NT_MAX_CAPTIONS * (COUNT(caption_keys) + 1) <=
                   NT_MAX_KEYS,
               "NT_MAX_KEYS is too small for every key of the largest scenario");

bool nt_key_section_known(const char *section)
{
    for (int i = 0; section_names[i]; i++)
        if (strcmp(section, section_names[i]) == 0)
            return true;
    int n;
    return nt_key_wheel_index(section, &n) || nt_key_caption_index(section, &n) || nt_key_camera_index(section, &n) ||
           nt_key_annotation_index(section, &n);
}

static bool numbered_section(const char *section, const char *prefix, int *index)
{
    size_t k = strlen(prefix);
    if (strncmp(section, prefix, k) != 0)
        return false;
    const char *p = section + k;
    /* any count an int holds ("at most 32 captions", not "unknown"); one spelling each (wheel.1,
     * never wheel.01: nt_key_leading_zero) */
    if (!*p || strlen(p) > 9 || *p == '0')
        return false;
    for (const char *c = p; *c; c++)
        if (!isdigit((unsigned char)*c))
            return false;
    int n = atoi(p);
    if (n < 1)
        return false;
    *index = n;
    return true;
}

bool nt_key_leading_zero(const char *section)
{
    const char *p = strncmp(section, "wheel.", 6) == 0     ? section + 6
                    : strncmp(section, "caption.", 8) == 0 ? section + 8
                                                           : NULL;
    if (!p || p[0] != '0' || !p[1])
        return false;
    for (; *p; p++)
        if (!isdigit((unsigned char)*p))
            return false;
    return true;
}

bool nt_key_wheel_index(const char *section, int *index)
{
    return numbered_section(section, "wheel.", index);
}

bool nt_key_caption_index(const char *section, int *index)
{
    return numbered_section(section, "caption.", index);
}

bool nt_key_camera_index(const char *section, int *index)
{
    return numbered_section(section, "camera.", index);
}

bool nt_key_annotation_index(const char *section, int *index)
{
    return numbered_section(section, "annotation.", index);
}

void nt_key_section_begin(nt_scenario *sc, const char *section)
{
    int n;
    if (nt_key_camera_index(section, &n) && n <= NT_MAX_CAMERA_KEYS && !sc->record.camera_defined[n - 1]) {
        sc->camera_keys[n - 1] = nt_camera_key_def_default(); /* values not given hold the previous key's */
        sc->record.camera_defined[n - 1] = true;
        if (n > sc->camera_key_count)
            sc->camera_key_count = n;
    } else if (nt_key_annotation_index(section, &n) && n <= NT_MAX_ANNOTATIONS) {
        sc->record.annotation_defined[n - 1] = true;
        if (n > sc->annotation_count)
            sc->annotation_count = n;
    }
}

/* The key table and its section name for a section ("wheel" for [wheel.N], ...). */
static const nt_key_spec *table_of(const char *section, const char **sec)
{
    int n;
    *sec = section;
    if (nt_key_wheel_index(section, &n)) {
        *sec = "wheel";
        return wheel_keys;
    }
    if (nt_key_caption_index(section, &n)) {
        *sec = "caption";
        return caption_keys;
    }
    if (nt_key_camera_index(section, &n)) {
        *sec = "camera";
        return camera_keys;
    }
    if (nt_key_annotation_index(section, &n)) {
        *sec = "annotation";
        return annotation_keys;
    }
    return scenario_keys;
}

const nt_key_spec *nt_key_find(const char *section, const char *name)
{
    const char *sec;
    const nt_key_spec *table = table_of(section, &sec);
    for (const nt_key_spec *k = table; k->section; k++)
        if (strcmp(k->section, sec) == 0 && strcmp(k->name, name) == 0)
            return k;
    return NULL;
}

int nt_key_record_find(const nt_scenario_record *rec, const char *key)
{
    if (!rec || !key)
        return -1;
    for (int i = 0; i < rec->key_count; i++)
        if (strcmp(rec->keys[i].key, key) == 0)
            return i;
    /* The other name of the same value: the same section, a key of the same field. */
    const char *dot = strrchr(key, '.');
    char section[NT_NAME_MAX];
    size_t n = dot ? (size_t)(dot - key) : 0;
    if (!dot || key[0] == '[' || n >= sizeof section)
        return -1;
    memcpy(section, key, n);
    section[n] = 0;
    const nt_key_spec *k = nt_key_find(section, dot + 1);
    for (int i = 0; k && i < rec->key_count; i++) {
        const char *r = rec->keys[i].key, *rdot = strrchr(r, '.');
        if (!rdot || (size_t)(rdot - r) != n || strncmp(r, key, n) != 0)
            continue;
        const nt_key_spec *other = nt_key_find(section, rdot + 1);
        if (other && other->offset == k->offset)
            return i;
    }
    return -1;
}

void nt_key_list(const char *section, char *dest, size_t size)
{
    const char *sec;
    const nt_key_spec *table = table_of(section, &sec);
    size_t used = 0;
    dest[0] = 0;
    for (const nt_key_spec *k = table; k->section; k++) {
        if (strcmp(k->section, sec) != 0)
            continue;
        int n = snprintf(dest + used, size - used, "%s%s", used ? ", " : "", k->name);
        if (n < 0 || (size_t)n >= size - used)
            break;
        used += (size_t)n;
    }
}

/* --- value parsing ------------------------------------------------------------------------ */

/* Parses up to `max` whitespace-separated finite numbers; returns the count or -1. */
static int parse_numbers(const char *s, double *out, int max, char *why, size_t why_size)
{
    int n = 0;
    const char *p = s;
    for (;;) {
        while (isspace((unsigned char)*p) || *p == ',')
            p++;
        if (!*p)
            break;
        if (n == max) {
            snprintf(why, why_size, "too many numbers (expected %d)", max);
            return -1;
        }
        const char *end;
        double v = 0.0;
        nt_parse_status st = nt_parse_double_at(p, ",", &end, &v);
        if (st == NT_PARSE_NOT_A_NUMBER) {
            const char *q = p;
            while (*q && !isspace((unsigned char)*q))
                q++;
            snprintf(why, why_size, "'%.*s' is not a number", (int)(q - p), p);
            return -1;
        }
        if (st == NT_PARSE_NOT_FINITE) {
            snprintf(why, why_size, "'%.*s' is not a finite number", (int)(end - p), p);
            return -1;
        }
        out[n++] = v;
        p = end;
    }
    return n;
}

static bool parse_exact(const char *s, double *out, int count, char *why, size_t why_size)
{
    int n = parse_numbers(s, out, count, why, why_size);
    if (n < 0)
        return false;
    if (n != count) {
        if (count == 1)
            snprintf(why, why_size, "expected a number");
        else
            snprintf(why, why_size, "expected %d numbers, got %d", count, n);
        return false;
    }
    return true;
}

static bool parse_bool(const char *s, bool *out)
{
    static const char *const yes[] = { "true", "yes", "on", "1", NULL };
    static const char *const no[] = { "false", "no", "off", "0", NULL };
    for (int i = 0; yes[i]; i++)
        if (strcasecmp(s, yes[i]) == 0)
            return (*out = true), true;
    for (int i = 0; no[i]; i++)
        if (strcasecmp(s, no[i]) == 0)
            return (*out = false), true;
    return false;
}

static void refresh_euler(nt_scenario *sc)
{
    nt_euler_seq seq;
    if (sc->physics.initial.has_euler && nt_euler_seq_parse(sc->physics.initial.euler_sequence, &seq))
        sc->physics.initial.attitude = nt_euler_to_quat(seq, sc->physics.initial.euler);
}

bool nt_key_text_ok(const char *value, char *why, size_t why_size)
{
    const unsigned char *p = (const unsigned char *)value;
    size_t left = strlen(value);
    while (left > 0) {
        int n = nt_utf8_sequence(p, left);
        if (n == 0) {
            snprintf(why, why_size, "not valid UTF-8 (byte 0x%02x at byte %zu)", *p,
                     (size_t)(p - (const unsigned char *)value) + 1);
            return false;
        }
        if (*p < 0x20 || *p == 0x7f) {
            snprintf(why, why_size, "control character 0x%02x at byte %zu: text is one printable line", *p,
                     (size_t)(p - (const unsigned char *)value) + 1);
            return false;
        }
        p += n;
        left -= (size_t)n;
    }
    return true;
}

/* value is the one word w, blanks around it allowed, any case */
static bool is_word(const char *value, const char *w)
{
    while (isspace((unsigned char)*value))
        value++;
    size_t n = strlen(w);
    if (strncasecmp(value, w, n) != 0)
        return false;
    for (value += n; *value; value++)
        if (!isspace((unsigned char)*value))
            return false;
    return true;
}

bool nt_key_apply(nt_scenario *sc, const char *section, const nt_key_spec *k, const char *value, char *why,
                  size_t why_size)
{
    char *base = (char *)sc;
    int wheel;
    if (nt_key_wheel_index(section, &wheel)) {
        if (wheel > NT_MAX_WHEELS) {
            snprintf(why, why_size, "at most %d wheels", NT_MAX_WHEELS);
            return false;
        }
        base = (char *)&sc->physics.wheels[wheel - 1];
    } else if (nt_key_caption_index(section, &wheel)) {
        if (wheel > NT_MAX_CAPTIONS) {
            snprintf(why, why_size, "at most %d captions", NT_MAX_CAPTIONS);
            return false;
        }
        base = (char *)&sc->captions[wheel - 1];
    } else if (nt_key_camera_index(section, &wheel)) {
        if (wheel > NT_MAX_CAMERA_KEYS) {
            snprintf(why, why_size, "at most %d camera keyframes", NT_MAX_CAMERA_KEYS);
            return false;
        }
        nt_key_section_begin(sc, section);
        base = (char *)&sc->camera_keys[wheel - 1];
    } else if (nt_key_annotation_index(section, &wheel)) {
        if (wheel > NT_MAX_ANNOTATIONS) {
            snprintf(why, why_size, "at most %d annotations", NT_MAX_ANNOTATIONS);
            return false;
        }
        base = (char *)&sc->annotations[wheel - 1];
    }
    void *field = base + k->offset;
    double v[6];
    switch (k->type) {
    case NT_KEY_DOUBLE:
        if (!parse_exact(value, v, 1, why, why_size))
            return false;
        *(double *)field = v[0] * k->scale;
        if (field == &sc->physics.duration)
            sc->record.duration_given = true;
        return true;
    case NT_KEY_ALTITUDE:
        if (!parse_exact(value, v, 1, why, why_size))
            return false;
        *(double *)field = NT_EARTH_RADIUS + v[0];
        return true;
    case NT_KEY_VEC3:
    case NT_KEY_EULER: {
        /* initial.omega = steady: the controlled craft's steady state (model.c) */
        bool omega = field == &sc->physics.initial.omega;
        if (omega && is_word(value, "steady")) {
            sc->physics.initial.omega_steady = true;
            sc->physics.initial.omega = nt_vec3_zero();
            return true;
        }
        if (!parse_exact(value, v, 3, why, why_size))
            return false;
        if (omega)
            sc->physics.initial.omega_steady = false;
        if (k->type == NT_KEY_EULER)
            sc->physics.initial.attitude_target = false;
        *(nt_vec3 *)field = (nt_vec3){ v[0] * k->scale, v[1] * k->scale, v[2] * k->scale };
        if (k->type == NT_KEY_EULER) {
            sc->physics.initial.has_euler = true;
            refresh_euler(sc);
        }
        return true;
    }
    case NT_KEY_QUAT: {
        /* initial.attitude = target: the controller's target, in its target_frame (model.c) */
        bool attitude = field == &sc->physics.initial.attitude;
        if (attitude && is_word(value, "target")) {
            sc->physics.initial.attitude_target = true;
            sc->physics.initial.has_euler = false;
            return true;
        }
        if (!parse_exact(value, v, 4, why, why_size))
            return false;
        if (attitude)
            sc->physics.initial.attitude_target = false;
        double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
        if (!(n > 1e-9)) {
            snprintf(why, why_size, "a zero quaternion is not an attitude");
            return false;
        }
        if (fabs(n - 1.0) > 1e-6) {
            snprintf(why, why_size, "quaternion norm is %.9g, must be 1 (qw qx qy qz)", n);
            return false;
        }
        *(nt_quat *)field = (nt_quat){ v[0] / n, v[1] / n, v[2] / n, v[3] / n };
        if (field == &sc->physics.initial.attitude)
            sc->physics.initial.has_euler = false;
        return true;
    }
    case NT_KEY_INERTIA: {
        int n = parse_numbers(value, v, 6, why, why_size);
        if (n < 0)
            return false;
        if (n != 3 && n != 6) {
            snprintf(why, why_size, "expected 3 numbers (Ixx Iyy Izz) or 6 (Ixx Iyy Izz Ixy Ixz Iyz), got %d", n);
            return false;
        }
        double ixy = n == 6 ? v[3] : 0.0, ixz = n == 6 ? v[4] : 0.0, iyz = n == 6 ? v[5] : 0.0;
        sc->physics.body.inertia = (nt_mat3){ { { v[0], -ixy, -ixz }, { -ixy, v[1], -iyz }, { -ixz, -iyz, v[2] } } };
        sc->physics.body.has_inertia = true;
        return true;
    }
    case NT_KEY_BOOL: {
        bool b;
        if (!parse_bool(value, &b)) {
            snprintf(why, why_size, "'%s' is not true or false", value);
            return false;
        }
        *(bool *)field = b;
        return true;
    }
    case NT_KEY_STRING: {
        size_t cap = (size_t)k->scale;
        if (!nt_key_text_ok(value, why, why_size))
            return false;
        if (strlen(value) >= cap) {
            snprintf(why, why_size, "%zu bytes long: at most %zu bytes (UTF-8)", strlen(value), cap - 1);
            return false;
        }
        memcpy(field, value, strlen(value) + 1);
        return true;
    }
    case NT_KEY_ENUM: {
        for (int i = 0; k->names[i]; i++) {
            if (strcasecmp(value, k->names[i]) == 0) {
                *(int *)field = i;
                if (field == &sc->physics.body.shape)
                    sc->record.shape_given = true;
                return true;
            }
        }
        size_t used = (size_t)snprintf(why, why_size, "'%s' is not one of:", value);
        for (int i = 0; k->names[i] && used < why_size; i++)
            used += (size_t)snprintf(why + used, why_size - used, " %s", k->names[i]);
        return false;
    }
    case NT_KEY_EULER_SEQ: {
        if (!parse_exact(value, v, 1, why, why_size))
            return false;
        /* Range first: converting a double outside int's range is undefined behaviour. */
        int digits = fabs(v[0]) < 1000.0 ? (int)v[0] : 0;
        if ((double)digits != v[0] || !nt_euler_seq_parse(digits, NULL)) {
            snprintf(why, why_size,
                     "'%s' is not an Euler sequence (one of 121 123 131 132 212 213 231 232 312 313 321 323)", value);
            return false;
        }
        sc->physics.initial.euler_sequence = digits;
        refresh_euler(sc);
        return true;
    }
    case NT_KEY_PANES: {
        sc->pane_count = 0;
        const char *p = value;
        while (*p) {
            while (isspace((unsigned char)*p))
                p++;
            const char *q = p;
            while (*q && !isspace((unsigned char)*q))
                q++;
            if (q == p)
                break;
            if (sc->pane_count == 8) {
                snprintf(why, why_size, "at most 8 panes");
                return false;
            }
            if ((size_t)(q - p) >= NT_PATH_MAX) {
                snprintf(why, why_size, "pane name too long");
                return false;
            }
            memcpy(sc->panes[sc->pane_count], p, (size_t)(q - p));
            sc->panes[sc->pane_count][q - p] = 0;
            sc->pane_count++;
            p = q;
        }
        if (sc->pane_count < 1) {
            snprintf(why, why_size, "expected one or more scenario names or paths");
            return false;
        }
        return true;
    }
    case NT_KEY_PLOTS: {
        /* "omega, nutation" (commas or spaces); "" or "none": no panels. */
        int count = 0;
        nt_plot_kind kinds[8];
        const char *p = value;
        while (*p) {
            while (isspace((unsigned char)*p) || *p == ',')
                p++;
            size_t n = 0;
            while (p[n] && p[n] != ',' && !isspace((unsigned char)p[n]))
                n++;
            if (n == 0)
                break;
            int kind = nt_plot_kind_find(p, n);
            if (kind < 0 && !(n == 4 && strncmp(p, "none", 4) == 0)) {
                snprintf(why, why_size, "'%.*s' is not a panel (one of: %s; or none)", (int)n, p, nt_plot_kind_list());
                return false;
            }
            if (kind >= 0) {
                if (count == 8) {
                    snprintf(why, why_size, "at most 8 panels");
                    return false;
                }
                kinds[count++] = (nt_plot_kind)kind;
            }
            p += n;
        }
        memcpy(sc->view.plots, kinds, sizeof kinds[0] * (size_t)count);
        sc->view.plot_count = count;
        return true;
    }
    }
    snprintf(why, why_size, "internal: unknown key type");
    return false;
}
