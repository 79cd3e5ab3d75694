/* nutate — a study as glTF 2.0 and as the HTML viewer (nutate/study_export.h).
 *
 * Each pane's scene (nutate/scene.h) is built at every trajectory sample; each named part of
 * it becomes a node whose pose relative to its parent is recorded at every sample: the parts
 * that ride the hull (its shape, wheels and their marks, the body axes, the body cone, the
 * energy ellipsoid) are children of the node `hull`, whose rotation is the attitude drawn.
 * Parts that are round about their z axis (cones, arrows, plain cylinders) take the smallest
 * turn from one sample's axis to the next, so that their keyframes follow the axis, not a
 * twist nobody sees. The keyframes kept are nt_export_keys'. A part a frame does not draw is
 * scaled to 0 there. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "nutate/mesh.h"
#include "export_internal.h"
#include "nutate/attitude.h"
#include "nutate/json.h"
#include "nutate/plot_panels.h"
#include "nutate/plot_video.h"
#include "nutate/render.h"
#include "nutate/sim.h"
#include "nutate/study_export.h"

#define TRS 10 /* doubles a sample: translation 3, rotation 4 (x y z w), scale 3 */

nt_export_def nt_export_def_default(void)
{
    return (nt_export_def){ .path = NULL, .width = 0, .height = 0, .tolerance = 1e-4, .sample_rate = 120 };
}

typedef struct elem {
    char name[48];
    int parent;  /* element index; -1: the pane's root */
    int mesh;    /* doc mesh; -1: none */
    bool round;  /* round about its z axis: rotations follow the axis (see the top) */
    double *trs; /* samples * TRS, local to the parent */
    bool *present;
} elem;

typedef struct mesh_key {
    int kind;
    nt_pattern pattern;
    nt_color color;
    bool translucent;
} mesh_key;

typedef struct builder {
    nt_gltf_material *materials;
    nt_gltf_mesh *meshes;
    mesh_key *mesh_keys;
    nt_export_mesh *mesh_data;
    int mesh_count, mesh_cap;
    nt_gltf_node *nodes;
    int node_count, node_cap;
    nt_gltf_channel *channels;
    int channel_count, channel_cap;
    nt_gltf_camera cameras[NT_STUDY_MAX_PANES];
    nt_gltf_scene scenes[NT_STUDY_MAX_PANES];
    char *strings[4 * NT_STUDY_MAX_PANES + 4]; /* extras texts */
    int string_count;
    float *lines[2 * NT_STUDY_MAX_PANES + NT_STUDY_MAX_PANES]; /* trace and grid positions */
    int line_count;
    nt_export_report report;
    double tol;
} builder;

static bool grow(void **p, int *cap, int need, size_t each)
{
    if (need <= *cap)
        return true;
    int c = *cap ? *cap * 2 : 64;
    while (c < need)
        c *= 2;
    void *q = realloc(*p, (size_t)c * each);
    if (!q)
        return false;
    *p = q;
    *cap = c;
    return true;
}

static nt_result oom(nt_error *err)
{
    return nt_error_set(err, NT_ERR_NOMEM, "export: out of memory");
}

static bool same_color(nt_color a, nt_color b)
{
    return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

/* The doc mesh for a unit mesh in a colour (shared by every node that draws it so). */
static int mesh_for(builder *b, int kind, nt_pattern pattern, nt_color color, bool translucent, const char *name,
                    nt_error *err)
{
    for (int i = 0; i < b->mesh_count; i++) {
        const mesh_key *k = &b->mesh_keys[i];
        if (k->kind == kind && k->pattern == pattern && k->translucent == translucent && same_color(k->color, color))
            return i;
    }
    int need = b->mesh_count + 1, cap = b->mesh_cap;
    if (!grow((void **)&b->materials, &cap, need, sizeof *b->materials))
        return -1;
    cap = b->mesh_cap;
    if (!grow((void **)&b->meshes, &cap, need, sizeof *b->meshes))
        return -1;
    cap = b->mesh_cap;
    if (!grow((void **)&b->mesh_keys, &cap, need, sizeof *b->mesh_keys))
        return -1;
    cap = b->mesh_cap;
    if (!grow((void **)&b->mesh_data, &cap, need, sizeof *b->mesh_data))
        return -1;
    b->mesh_cap = cap;
    int i = b->mesh_count;
    if (nt_export_mesh_build(kind, pattern, color, &b->mesh_data[i], err) != NT_OK)
        return -1;
    b->mesh_count++;
    b->mesh_keys[i] = (mesh_key){ kind, pattern, color, translucent };
    const nt_export_mesh *d = &b->mesh_data[i];
    bool patterned = d->colors != NULL;
    nt_gltf_material *m = &b->materials[i];
    *m = (nt_gltf_material){ .roughness = 0.55f, .metallic = 0.0f };
    snprintf(m->name, sizeof m->name, "%s", name);
    m->color[0] = patterned ? 1.0f : nt_export_linear(color.r);
    m->color[1] = patterned ? 1.0f : nt_export_linear(color.g);
    m->color[2] = patterned ? 1.0f : nt_export_linear(color.b);
    m->color[3] = color.a;
    m->blend = translucent || color.a < 1.0f;
    m->double_sided = translucent || kind == NT_MESH_TUBE || kind == NT_MESH_DISC || kind == NT_MESH_CONE;
    nt_gltf_mesh *g = &b->meshes[i];
    *g = (nt_gltf_mesh){ .mode = d->mode,
                         .vertex_count = d->vertex_count,
                         .positions = d->positions,
                         .normals = d->normals,
                         .colors = d->colors,
                         .material = i };
    snprintf(g->name, sizeof g->name, "mesh.%s", name); /* not a node's name: players share one pool */
    return i;
}

/* A mesh of lines with its own positions (owned by the builder). */
static int line_mesh(builder *b, const char *name, nt_gltf_mode mode, float *positions, int count, nt_color color)
{
    int need = b->mesh_count + 1, cap = b->mesh_cap;
    bool ok = grow((void **)&b->materials, &cap, need, sizeof *b->materials);
    cap = b->mesh_cap;
    ok = ok && grow((void **)&b->meshes, &cap, need, sizeof *b->meshes);
    cap = b->mesh_cap;
    ok = ok && grow((void **)&b->mesh_keys, &cap, need, sizeof *b->mesh_keys);
    cap = b->mesh_cap;
    ok = ok && grow((void **)&b->mesh_data, &cap, need, sizeof *b->mesh_data);
    b->mesh_cap = cap;
    if (!ok || b->line_count >= (int)(sizeof b->lines / sizeof b->lines[0])) {
        free(positions);
        return -1;
    }
    b->lines[b->line_count++] = positions;
    int i = b->mesh_count++;
    b->mesh_keys[i] = (mesh_key){ -1, NT_PATTERN_NONE, color, true }; /* never shared */
    b->mesh_data[i] = (nt_export_mesh){ 0 };
    b->materials[i] = (nt_gltf_material){ .roughness = 1.0f, .blend = color.a < 1.0f, .double_sided = true };
    snprintf(b->materials[i].name, sizeof b->materials[i].name, "%s", name);
    b->materials[i].color[0] = nt_export_linear(color.r);
    b->materials[i].color[1] = nt_export_linear(color.g);
    b->materials[i].color[2] = nt_export_linear(color.b);
    b->materials[i].color[3] = color.a;
    b->meshes[i] = (nt_gltf_mesh){ .mode = mode, .vertex_count = count, .positions = positions, .material = i };
    snprintf(b->meshes[i].name, sizeof b->meshes[i].name, "mesh.%s", name);
    return i;
}

typedef struct pane_build {
    elem *elems;
    int count, cap;
    int samples;
} pane_build;

static int elem_find(const pane_build *p, const char *name)
{
    for (int i = 0; i < p->count; i++)
        if (strcmp(p->elems[i].name, name) == 0)
            return i;
    return -1;
}

static int elem_add(pane_build *p, const char *name, int parent, int mesh, bool round)
{
    int i = elem_find(p, name);
    if (i >= 0)
        return i;
    if (!grow((void **)&p->elems, &p->cap, p->count + 1, sizeof *p->elems))
        return -1;
    elem *e = &p->elems[p->count];
    *e = (elem){ .parent = parent, .mesh = mesh, .round = round };
    snprintf(e->name, sizeof e->name, "%s", name);
    e->trs = calloc((size_t)p->samples * TRS, sizeof(double));
    e->present = calloc((size_t)p->samples, sizeof(bool));
    if (!e->trs || !e->present) {
        free(e->trs);
        free(e->present);
        return -1;
    }
    return p->count++;
}

static void pane_free(pane_build *p)
{
    for (int i = 0; i < p->count; i++) {
        free(p->elems[i].trs);
        free(p->elems[i].present);
    }
    free(p->elems);
    *p = (pane_build){ 0 };
}

/* The smallest rotation taking unit a to unit b. */
static nt_quat turn_between(nt_vec3 a, nt_vec3 b)
{
    double d = nt_vec3_dot(a, b);
    if (d < -1.0 + 1e-12) {
        nt_vec3 p = fabs(a.x) < 0.9 ? (nt_vec3){ 1, 0, 0 } : (nt_vec3){ 0, 1, 0 };
        return nt_quat_from_axis_angle(nt_vec3_normalize(nt_vec3_cross(a, p)), 3.14159265358979323846);
    }
    nt_vec3 c = nt_vec3_cross(a, b);
    return nt_quat_normalize((nt_quat){ 1.0 + d, c.x, c.y, c.z });
}

/* Records element e's local pose at sample k; a round part's rotation turns from its pose at
 * the sample before (or from nt_quat_z_to at its first) by the smallest turn of its z axis. */
static void elem_set(pane_build *p, int e, int k, nt_vec3 t, nt_quat r, nt_vec3 s)
{
    elem *el = &p->elems[e];
    double *v = el->trs + (size_t)k * TRS;
    if (el->round) {
        nt_vec3 z = nt_quat_rotate(r, (nt_vec3){ 0, 0, 1 });
        int prev = -1;
        for (int j = k - 1; j >= 0 && prev < 0; j--)
            if (el->present[j])
                prev = j;
        if (prev >= 0) {
            const double *pv = el->trs + (size_t)prev * TRS;
            nt_quat q0 = { pv[6], pv[3], pv[4], pv[5] };
            nt_vec3 z0 = nt_quat_rotate(q0, (nt_vec3){ 0, 0, 1 });
            r = nt_quat_normalize(nt_quat_mul(turn_between(z0, z), q0));
        } else {
            r = nt_quat_z_to(z);
        }
    }
    /* One hemisphere from sample to sample: the keys then never take the long way round. */
    for (int j = k - 1; j >= 0; j--)
        if (el->present[j]) {
            const double *pv = el->trs + (size_t)j * TRS;
            if (pv[3] * r.x + pv[4] * r.y + pv[5] * r.z + pv[6] * r.w < 0.0)
                r = (nt_quat){ -r.w, -r.x, -r.y, -r.z };
            break;
        }
    double vals[TRS] = { t.x, t.y, t.z, r.x, r.y, r.z, r.w, s.x, s.y, s.z };
    memcpy(v, vals, sizeof vals);
    el->present[k] = true;
}

static bool rides_hull(const char *name)
{
    return strncmp(name, "hull", 4) == 0 || strncmp(name, "wheel", 5) == 0 || strncmp(name, "axis.", 5) == 0 ||
           strcmp(name, "ellipsoid") == 0 || strcmp(name, "cone.body") == 0;
}

static bool round_mesh(const nt_scene_mesh *m)
{
    return m->pattern == NT_PATTERN_NONE && m->kind != NT_MESH_BOX &&
           fabs(m->scale.x - m->scale.y) <= 1e-12 * fabs(m->scale.x);
}

typedef struct pane_ctx {
    const nt_scenario *sc;
    const nt_trajectory *traj;
    nt_scene_layout layout;
    builder *b;
    pane_build pb;
    float *trace[2]; /* omega's tip, the spin axis's tip: 3 floats a sample */
    int trace_n[2];
    nt_color trace_color[2];
    int stride; /* samples a row of the page's table and a trace point stand for */
} pane_ctx;

static nt_result record_arrow(pane_ctx *c, const nt_scene_arrow *a, nt_quat pose, int k, nt_error *err)
{
    builder *b = c->b;
    pane_build *p = &c->pb;
    bool body = rides_hull(a->name);
    nt_vec3 d = nt_vec3_sub(a->tip, a->origin), o = a->origin;
    if (body) {
        d = nt_quat_rotate_inv(pose, d);
        o = nt_quat_rotate_inv(pose, o);
    }
    double len = nt_vec3_norm(d);
    if (!(len > 0.0))
        return NT_OK;
    int g = elem_add(p, a->name, body ? 0 : -1, -1, true);
    char nm[48];
    snprintf(nm, sizeof nm, "%s.shaft", a->name);
    int shaft_mesh = mesh_for(b, NT_MESH_SHAFT, NT_PATTERN_NONE, a->color, false, nm, err);
    snprintf(nm, sizeof nm, "%s.head", a->name);
    int head_mesh = mesh_for(b, NT_MESH_HEAD, NT_PATTERN_NONE, a->color, false, nm, err);
    if (g < 0 || shaft_mesh < 0 || head_mesh < 0)
        return err && err->code != NT_OK ? err->code : oom(err);
    snprintf(nm, sizeof nm, "%s.shaft", a->name);
    int sh = elem_add(p, nm, g, shaft_mesh, false);
    snprintf(nm, sizeof nm, "%s.head", a->name);
    int hd = elem_add(p, nm, g, head_mesh, false);
    if (sh < 0 || hd < 0)
        return oom(err);
    double hl = nt_scene_arrow_head_length(len, a->radius), shaft = len - hl, r = a->radius,
           hr = NT_SCENE_ARROW_HEAD_WIDTH * a->radius;
    elem_set(p, g, k, o, nt_quat_z_to(nt_vec3_scale(d, 1.0 / len)), (nt_vec3){ 1, 1, 1 });
    nt_quat id = nt_quat_identity();
    elem_set(p, sh, k, (nt_vec3){ 0, 0, 0.5 * fmax(shaft, 0.0) }, id,
             shaft > 0.0 ? (nt_vec3){ r, r, shaft } : (nt_vec3){ 0, 0, 0 });
    elem_set(p, hd, k, (nt_vec3){ 0, 0, fmax(shaft, 0.0) }, id, (nt_vec3){ hr, hr, hl });
    return NT_OK;
}

static nt_result record_sample(pane_ctx *c, const nt_scene *s, int k, nt_error *err)
{
    pane_build *p = &c->pb;
    builder *b = c->b;
    nt_quat pose = nt_quat_normalize(
        nt_quat_mul(nt_quat_conj(s->display_q), nt_scene_drawn_attitude(&c->layout, s->sample.q)));
    elem_set(p, 0, k, nt_vec3_zero(), pose, (nt_vec3){ 1, 1, 1 });
    for (int i = 0; i < s->mesh_count; i++) {
        const nt_scene_mesh *m = &s->meshes[i];
        if (!m->name[0])
            continue;
        bool body = rides_hull(m->name);
        const char *name = strcmp(m->name, "hull") == 0 ? "hull.shape" : m->name;
        int mesh = mesh_for(b, m->kind, m->pattern, m->color, m->translucent, name, err);
        if (mesh < 0)
            return err && err->code != NT_OK ? err->code : oom(err);
        int e = elem_add(p, name, body ? 0 : -1, mesh, round_mesh(m));
        if (e < 0)
            return oom(err);
        nt_vec3 t = m->position;
        nt_quat r = m->rotation;
        if (body) {
            t = nt_quat_rotate_inv(pose, t);
            r = nt_quat_normalize(nt_quat_mul(nt_quat_conj(pose), r));
        }
        elem_set(p, e, k, t, r, m->scale);
        if (m->kind == NT_MESH_CONE) { /* its rim: the unit circle at z = 1, in the cone's scale */
            char nm[48];
            snprintf(nm, sizeof nm, "%s.rim", name);
            nt_color rc = m->color;
            rc.a = 0.95f;
            int rm = mesh_for(b, NT_EXPORT_RIM, NT_PATTERN_NONE, rc, true, nm, err);
            int re = rm >= 0 ? elem_add(p, nm, e, rm, false) : -1;
            if (re < 0)
                return err && err->code != NT_OK ? err->code : oom(err);
            elem_set(p, re, k, nt_vec3_zero(), nt_quat_identity(), (nt_vec3){ 1, 1, 1 });
        }
    }
    for (int i = 0; i < s->arrow_count; i++)
        if (s->arrows[i].name[0]) {
            nt_result r = record_arrow(c, &s->arrows[i], pose, k, err);
            if (r != NT_OK)
                return r;
        }
    bool row = k % c->stride == 0 || k == p->samples - 1; /* a row of the page's table */
    for (int j = 0; j < 2 && j < s->trace_count && row; j++)
        if (s->traces[j].count > 0 && c->trace[j]) {
            nt_vec3 v = s->traces[j].points[s->traces[j].count - 1];
            float *o = c->trace[j] + 3 * (size_t)c->trace_n[j]++;
            o[0] = (float)v.x;
            o[1] = (float)v.y;
            o[2] = (float)v.z;
            c->trace_color[j] = s->traces[j].color;
        }
    return NT_OK;
}

/* Fills the samples where a part is not drawn: its neighbours' pose, scale 0. */
static void fill_absent(pane_build *p)
{
    for (int e = 0; e < p->count; e++) {
        elem *el = &p->elems[e];
        int first = -1;
        for (int k = 0; k < p->samples && first < 0; k++)
            if (el->present[k])
                first = k;
        if (first < 0)
            continue;
        for (int k = 0; k < p->samples; k++) {
            if (el->present[k])
                continue;
            const double *src = el->trs + (size_t)(k < first ? first : k - 1) * TRS;
            double *v = el->trs + (size_t)k * TRS;
            memcpy(v, src, 7 * sizeof(double));
            v[7] = v[8] = v[9] = 0.0;
        }
    }
}

static nt_result add_node(builder *b, const nt_gltf_node *n, int *index)
{
    int cap = b->node_cap;
    if (!grow((void **)&b->nodes, &cap, b->node_count + 1, sizeof *b->nodes))
        return NT_ERR_NOMEM;
    b->node_cap = cap;
    *index = b->node_count;
    b->nodes[b->node_count++] = *n;
    return NT_OK;
}

/* Keyframes of one path of an element (or its static value in the node). */
static nt_result add_channel(builder *b, const pane_build *p, const elem *el, int node, nt_gltf_path path,
                             const double *times, double tol, double *values, int *keys, nt_error *err)
{
    int off = path == NT_GLTF_TRANSLATION ? 0 : path == NT_GLTF_ROTATION ? 3 : 7;
    int width = path == NT_GLTF_ROTATION ? 4 : 3, n = p->samples;
    for (int k = 0; k < n; k++)
        memcpy(values + (size_t)k * width, el->trs + (size_t)k * TRS + off, (size_t)width * sizeof(double));
    int nk = nt_export_keys(times, values, n, width, tol, keys);
    double e = nt_export_keys_error(times, values, n, width, keys, nk);
    if (path == NT_GLTF_ROTATION && e > b->report.rotation_error)
        b->report.rotation_error = e;
    nt_gltf_node *nd = &b->nodes[node];
    double *dst = path == NT_GLTF_TRANSLATION ? nd->translation : path == NT_GLTF_ROTATION ? nd->rotation : nd->scale;
    memcpy(dst, values, (size_t)width * sizeof(double));
    if (nk < 2)
        return NT_OK;
    int cap = b->channel_cap;
    if (!grow((void **)&b->channels, &cap, b->channel_count + 1, sizeof *b->channels))
        return oom(err);
    b->channel_cap = cap;
    float *ft = malloc(sizeof(float) * (size_t)nk), *fv = malloc(sizeof(float) * (size_t)nk * (size_t)width);
    if (!ft || !fv) {
        free(ft);
        free(fv);
        return oom(err);
    }
    for (int i = 0; i < nk; i++) {
        ft[i] = (float)times[keys[i]];
        const double *v = values + (size_t)keys[i] * width;
        double norm = 1.0;
        if (width == 4)
            norm = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
        for (int c = 0; c < width; c++)
            fv[(size_t)i * width + c] = (float)(v[c] / norm);
    }
    b->channels[b->channel_count++] = (nt_gltf_channel){ node, path, nk, ft, fv };
    b->report.keys += nk;
    return NT_OK;
}

static char *keep_string(builder *b, char *s)
{
    if (!s || b->string_count >= (int)(sizeof b->strings / sizeof b->strings[0])) {
        free(s);
        return NULL;
    }
    b->strings[b->string_count++] = s;
    return s;
}

/* The pane's title and key numbers, as a JSON object (malloc'd). */
static char *pane_extras(const pane_ctx *c, const char *name)
{
    char *text = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&text, &n);
    if (!f)
        return NULL;
    const nt_scene_layout *l = &c->layout;
    nt_json j = nt_json_def_default(f);
    nt_json_open(&j, NULL, '{');
    nt_json_str(&j, "scenario", name);
    nt_json_str(&j, "title", c->sc->title);
    nt_json_num(&j, "duration_s", c->sc->physics.duration);
    nt_json_num(&j, "time_scale", l->time_scale);
    nt_json_num(&j, "body_size_m", l->body_size);
    nt_json_num(&j, "omega_max_rad_s", l->omega_max);
    nt_json_num(&j, "magnify", l->magnify);
    nt_json_str(&j, "theme", l->theme == NT_THEME_LIGHT ? "light" : "dark");
    if (l->has_motion) {
        nt_json_num(&j, "moment_transverse_kg_m2", l->moment_transverse);
        nt_json_num(&j, "moment_axial_kg_m2", l->moment_axial);
        nt_json_num(&j, "ratio_C_over_A", l->ratio);
        nt_json_num(&j, "theta0_rad", l->motion.nutation);
        nt_json_num(&j, "gamma0_rad", l->motion.gamma);
        nt_json_num(&j, "precession_rate_rad_s", l->motion.precession_rate);
        nt_json_num(&j, "h_N_m_s", l->motion.h);
    }
    nt_json_close(&j, '}');
    fclose(f);
    return text;
}

/* The nodes, channels, camera and scene of one pane. */
static nt_result emit_pane(pane_ctx *c, int pane, const char *name, const double *times, nt_error *err)
{
    builder *b = c->b;
    pane_build *p = &c->pb;
    fill_absent(p);
    char *extras = keep_string(b, pane_extras(c, name));
    nt_gltf_scene *scene = &b->scenes[pane];
    snprintf(scene->name, sizeof scene->name, "%s", name);
    scene->extras = extras;
    nt_gltf_node root = { .parent = -1,
                          .scene = pane,
                          .mesh = -1,
                          .camera = -1,
                          .rotation = { 0, 0, 0, 1 },
                          .scale = { 1, 1, 1 },
                          .extras = extras };
    if (c->b->report.panes > 1)
        snprintf(root.name, sizeof root.name, "pane.%d", pane + 1);
    else
        snprintf(root.name, sizeof root.name, "pane");
    int root_index, ix;
    if (add_node(b, &root, &root_index) != NT_OK)
        return oom(err);
    /* The default camera: the still's, looking down its -z with +y up. */
    const nt_camera *cam = &c->layout.camera;
    nt_vec3 zc = nt_vec3_normalize(nt_vec3_sub(cam->eye, cam->target));
    nt_vec3 xc = nt_vec3_normalize(nt_vec3_cross(cam->up, zc)), yc = nt_vec3_cross(zc, xc);
    nt_mat3 m = { { { xc.x, yc.x, zc.x }, { xc.y, yc.y, zc.y }, { xc.z, yc.z, zc.z } } };
    nt_quat cq = nt_quat_normalize(nt_quat_from_mat3(m));
    nt_gltf_node cn = { .parent = root_index,
                        .mesh = -1,
                        .camera = pane,
                        .translation = { cam->eye.x, cam->eye.y, cam->eye.z },
                        .rotation = { cq.x, cq.y, cq.z, cq.w },
                        .scale = { 1, 1, 1 } };
    snprintf(cn.name, sizeof cn.name, "camera");
    char *cx = NULL;
    size_t cxn = 0;
    FILE *cf = open_memstream(&cx, &cxn);
    if (cf) {
        nt_json j = nt_json_def_default(cf);
        nt_json_open(&j, NULL, '{');
        nt_json_vec(&j, "target", cam->target);
        nt_json_vec(&j, "up", cam->up);
        nt_json_close(&j, '}');
        fclose(cf);
    }
    cn.extras = keep_string(b, cx);
    if (add_node(b, &cn, &ix) != NT_OK)
        return oom(err);
    /* Static lines: the ground grid (first sample's), the traces of the whole run. */
    nt_scene s0 = { 0 };
    nt_result r = nt_scene_build(&c->layout, c->sc, c->traj, 0.0, &s0, err);
    if (r == NT_OK && s0.grid.count >= 2) {
        float *gp = malloc(sizeof(float) * 3 * (size_t)s0.grid.count);
        int gm = gp ? 0 : -1;
        for (int i = 0; gp && i < s0.grid.count; i++) {
            gp[3 * i] = (float)s0.grid.points[i].x;
            gp[3 * i + 1] = (float)s0.grid.points[i].y;
            gp[3 * i + 2] = (float)s0.grid.points[i].z;
        }
        if (gp)
            gm = line_mesh(b, "grid", NT_GLTF_LINES, gp, s0.grid.count & ~1, s0.grid.color);
        nt_gltf_node gn = {
            .parent = root_index, .mesh = gm, .camera = -1, .rotation = { 0, 0, 0, 1 }, .scale = { 1, 1, 1 }
        };
        snprintf(gn.name, sizeof gn.name, "grid");
        if (gm < 0 || add_node(b, &gn, &ix) != NT_OK)
            r = oom(err);
    }
    nt_scene_destroy(&s0);
    if (r != NT_OK)
        return r;
    static const char *const trace_names[2] = { "trace.omega", "trace.spin" };
    for (int j = 0; j < 2; j++) {
        if (c->trace_n[j] < 2)
            continue;
        int tm = line_mesh(b, trace_names[j], NT_GLTF_LINE_STRIP, c->trace[j], c->trace_n[j], c->trace_color[j]);
        c->trace[j] = NULL; /* the builder owns it now */
        nt_gltf_node tn = {
            .parent = root_index, .mesh = tm, .camera = -1, .rotation = { 0, 0, 0, 1 }, .scale = { 1, 1, 1 }
        };
        snprintf(tn.name, sizeof tn.name, "%s", trace_names[j]);
        char *tx = NULL;
        size_t tl = 0;
        FILE *f = open_memstream(&tx, &tl);
        if (f) {
            fprintf(f, "{\"trace_seconds\":");
            nt_json_write_number(f, c->layout.trace_seconds, 9);
            fprintf(f, ",\"points_are_samples\":true}");
            fclose(f);
        }
        tn.extras = keep_string(b, tx);
        if (tm < 0 || add_node(b, &tn, &ix) != NT_OK)
            return oom(err);
    }
    /* The parts, parents before children (the order they were first met). */
    int *node_of = malloc(sizeof(int) * (size_t)p->count);
    int *keys = malloc(sizeof(int) * (size_t)p->samples);
    double *values = malloc(sizeof(double) * 4 * (size_t)p->samples);
    if (!node_of || !keys || !values) {
        free(node_of);
        free(keys);
        free(values);
        return oom(err);
    }
    /* Keys are chosen at 0.9 of the tolerance: between two samples the motion bulges from the
     * chord a little more than at them, and floats round (tests/test_export_validator.sh checks
     * the hull against the run at 8x the samples). */
    double rot_tol = 0.9 * b->tol, len_tol = 0.9 * b->tol * c->layout.body_size;
    for (int e = 0; e < p->count && r == NT_OK; e++) {
        const elem *el = &p->elems[e];
        nt_gltf_node nd = { .parent = el->parent < 0 ? root_index : node_of[el->parent],
                            .mesh = el->mesh,
                            .camera = -1 };
        snprintf(nd.name, sizeof nd.name, "%s", el->name);
        if (add_node(b, &nd, &node_of[e]) != NT_OK) {
            r = oom(err);
            break;
        }
        r = add_channel(b, p, el, node_of[e], NT_GLTF_TRANSLATION, times, len_tol, values, keys, err);
        if (r == NT_OK)
            r = add_channel(b, p, el, node_of[e], NT_GLTF_ROTATION, times, rot_tol, values, keys, err);
        if (r == NT_OK)
            r = add_channel(b, p, el, node_of[e], NT_GLTF_SCALE, times, len_tol, values, keys, err);
    }
    free(node_of);
    free(keys);
    free(values);
    nt_gltf_camera *gc = &b->cameras[pane];
    *gc = (nt_gltf_camera){ .yfov = cam->fov_y, .znear = cam->near_plane, .zfar = cam->far_plane };
    snprintf(gc->name, sizeof gc->name, "camera.%d", pane + 1);
    return r;
}

static double angle_between(nt_vec3 a, nt_vec3 b)
{
    double na = nt_vec3_norm(a), nb = nt_vec3_norm(b);
    if (!(na > 0.0) || !(nb > 0.0))
        return 0.0;
    return atan2(nt_vec3_norm(nt_vec3_cross(a, b)), nt_vec3_dot(a, b));
}

static void hex_color(FILE *f, nt_color c)
{
    int r = (int)lround(fmin(1.0, fmax(0.0, c.r)) * 255.0), g = (int)lround(fmin(1.0, fmax(0.0, c.g)) * 255.0),
        bl = (int)lround(fmin(1.0, fmax(0.0, c.b)) * 255.0);
    fprintf(f, "\"#%02x%02x%02x\"", r, g, bl);
}

/* Markup out of a plot label ("<i>ω</i><sub>x</sub>" -> "ωx"). */
static void plain_label(char *dst, size_t n, const char *src)
{
    size_t o = 0;
    bool tag = false;
    for (; src && *src && o + 1 < n; src++) {
        if (*src == '<')
            tag = true;
        else if (*src == '>')
            tag = false;
        else if (!tag)
            dst[o++] = *src;
    }
    dst[o] = 0;
}

/* The scenario's [view] plots, as the chart under the page's readouts: each panel's series,
 * at most 400 points each. */
static void write_plots(FILE *f, const nt_scenario *sc, const nt_trajectory *traj)
{
    fputs(",\"plots\":[", f);
    if (sc->view.plot_count <= 0) {
        fputc(']', f);
        return;
    }
    nt_plot_data data = { 0 };
    nt_plot_panel_set *set = calloc(1, sizeof *set);
    if (!set || nt_plot_data_compute(sc, traj, &data, NULL) != NT_OK) {
        free(set);
        nt_plot_data_destroy(&data);
        fputc(']', f);
        return;
    }
    nt_plot_kind kinds[8];
    for (int i = 0; i < sc->view.plot_count && i < 8; i++)
        kinds[i] = (nt_plot_kind)sc->view.plots[i];
    nt_plot_panel_set_build(set, kinds, sc->view.plot_count < 8 ? sc->view.plot_count : 8, &data, 1);
    for (int i = 0; i < set->panel_count; i++) {
        const nt_plot_panel *pn = &set->panels[i];
        char label[96];
        plain_label(label, sizeof label, pn->ylabel);
        fprintf(f, "%s{\"label\":", i ? "," : "");
        nt_json_write_string(f, label);
        fputs(",\"series\":[", f);
        for (int s = 0; s < pn->series_count; s++) {
            const nt_plot_series *se = &pn->series[s];
            plain_label(label, sizeof label, se->label);
            fprintf(f, "%s{\"label\":", s ? "," : "");
            nt_json_write_string(f, label);
            fprintf(f, ",\"color\":\"#%02x%02x%02x\",\"t\":[", (int)lround(se->color.r * 255.0),
                    (int)lround(se->color.g * 255.0), (int)lround(se->color.b * 255.0));
            int stride = se->count > 400 ? (se->count + 399) / 400 : 1;
            for (int k = 0; k < se->count; k += stride) {
                fputs(k ? "," : "", f);
                nt_json_write_number(f, se->x[k], 6);
            }
            fputs("],\"y\":[", f);
            for (int k = 0; k < se->count; k += stride) {
                fputs(k ? "," : "", f);
                nt_json_write_number(f, se->y[k], 6);
            }
            fputs("]}", f);
        }
        fputs("]}", f);
    }
    fputc(']', f);
    free(set);
    nt_plot_data_destroy(&data);
}

/* The page's rows: every stride-th sample and the last. */
static int next_row(int k, int stride, int count)
{
    if (k >= count - 1)
        return count;
    return k + stride < count ? k + stride : count - 1;
}

/* What the page reads beside the glb (docs/export.md): per pane, its samples (t, q body to
 * inertial w x y z as `simulate` writes it, omega body frame, theta and gamma), legend, key
 * numbers and plots. */
static void write_pane_data(FILE *f, const pane_ctx *c, const char *name)
{
    const nt_scene_layout *l = &c->layout;
    const nt_palette *pal = nt_palette_of(l->theme);
    fputs("{\"name\":", f);
    nt_json_write_string(f, name);
    fputs(",\"title\":", f);
    nt_json_write_string(f, c->sc->title);
    fprintf(f, ",\"theme\":\"%s\",\"background\":[", l->theme == NT_THEME_LIGHT ? "light" : "dark");
    hex_color(f, pal->background_top);
    fputc(',', f);
    hex_color(f, pal->background_bottom);
    fputs("],\"text\":", f);
    hex_color(f, pal->text);
    fputs(",\"panel\":", f);
    hex_color(f, pal->panel);
    fputs(",\"legend\":[", f);
    /* What the pane's nodes hold (pane_ctx's parts are still there). */
    const pane_build *pb = &c->pb;
    const struct {
        const char *label;
        nt_color color;
        bool on;
    } legend[] = {
        { "h  angular momentum", pal->h, elem_find(pb, "h") >= 0 },
        { "\xcf\x89  angular velocity", pal->omega, elem_find(pb, "omega") >= 0 },
        { "body cone", pal->cone[NT_CONE_BODY], elem_find(pb, "cone.body") >= 0 },
        { "space cone", pal->cone[NT_CONE_SPACE], elem_find(pb, "cone.space") >= 0 },
        { "nutation cone", pal->cone[NT_CONE_NUTATION], elem_find(pb, "cone.nutation") >= 0 },
        { "x, y, z body axes", pal->axis[0], elem_find(pb, "axis.x") >= 0 },
    };
    bool first = true;
    for (size_t i = 0; i < sizeof legend / sizeof legend[0]; i++) {
        if (!legend[i].on)
            continue;
        fprintf(f, "%s{\"label\":", first ? "" : ",");
        nt_json_write_string(f, legend[i].label);
        fputs(",\"color\":", f);
        hex_color(f, legend[i].color);
        fputc('}', f);
        first = false;
    }
    fputs("],\"params\":[", f);
    char buf[128];
    first = true;
#define PARAM(label, fmt, value)                                                                                       \
    do {                                                                                                               \
        snprintf(buf, sizeof buf, fmt, value);                                                                         \
        fprintf(f, "%s[", first ? "" : ",");                                                                           \
        nt_json_write_string(f, label);                                                                                \
        fputc(',', f);                                                                                                 \
        nt_json_write_string(f, buf);                                                                                  \
        fputc(']', f);                                                                                                 \
        first = false;                                                                                                 \
    } while (0)
    PARAM("duration", "%.4g s", c->sc->physics.duration);
    if (l->has_motion) {
        PARAM("C/A", "%.4g", l->ratio);
        PARAM("\xce\xb8(0)", "%.4g\xc2\xb0", l->motion.nutation * 180.0 / 3.14159265358979323846);
        PARAM("\xce\xb3(0)", "%.4g\xc2\xb0", l->motion.gamma * 180.0 / 3.14159265358979323846);
        PARAM("precession", "%.4g rad/s", l->motion.precession_rate);
        PARAM("|h|", "%.4g N m s", l->motion.h);
    }
    PARAM("|\xcf\x89| max", "%.4g rad/s", l->omega_max);
    if (l->magnify != 1.0)
        PARAM("magnify", "%g\xc3\x97", l->magnify);
#undef PARAM
    fprintf(f, "],\"trace_seconds\":");
    nt_json_write_number(f, l->trace_seconds, 9);
    const nt_trajectory *tr = c->traj;
    const char *cols[] = { "t", "qw", "qx", "qy", "qz", "wx", "wy", "wz", "theta", "gamma" };
    fputs(",\"samples\":{", f);
    for (int col = 0; col < 10; col++) {
        fprintf(f, "%s\"%s\":[", col ? "," : "", cols[col]);
        for (int k = 0; k < tr->count; k = next_row(k, c->stride, tr->count)) {
            const nt_sample *s = &tr->samples[k];
            nt_vec3 hb = nt_quat_rotate_inv(s->q, s->h);
            double v[10] = { s->t,
                             s->q.w,
                             s->q.x,
                             s->q.y,
                             s->q.z,
                             s->omega.x,
                             s->omega.y,
                             s->omega.z,
                             angle_between(hb, l->spin_axis),
                             angle_between(s->omega, l->spin_axis) };
            fputs(k ? "," : "", f);
            nt_json_write_number(f, v[col], col == 0 ? 12 : 10);
        }
        fputc(']', f);
    }
    fputc('}', f);
    write_plots(f, c->sc, c->traj);
    fputc('}', f);
}

static void builder_free(builder *b)
{
    for (int i = 0; i < b->mesh_count; i++)
        nt_export_mesh_free(&b->mesh_data[i]);
    for (int i = 0; i < b->channel_count; i++) {
        free((void *)b->channels[i].times);
        free((void *)b->channels[i].values);
    }
    for (int i = 0; i < b->string_count; i++)
        free(b->strings[i]);
    for (int i = 0; i < b->line_count; i++)
        free(b->lines[i]);
    free(b->materials);
    free(b->meshes);
    free(b->mesh_keys);
    free(b->mesh_data);
    free(b->nodes);
    free(b->channels);
}

static bool ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), m = strlen(tail);
    return n >= m && strcasecmp(s + n - m, tail) == 0;
}

/* One pane: its layout, then its scene at every sample. */
static nt_result build_pane(pane_ctx *c, const nt_pane *pane, double aspect, double time_scale, double *times,
                            nt_error *err)
{
    nt_result r = nt_scene_layout_compute_safe(pane->scenario, pane->model, pane->trajectory, aspect, NULL, time_scale,
                                               &c->layout, err);
    if (r != NT_OK)
        return r;
    int n = pane->trajectory->count;
    c->pb.samples = n;
    for (int j = 0; j < 2; j++)
        if (!(c->trace[j] = malloc(sizeof(float) * 3 * (size_t)n)))
            return oom(err);
    if (elem_add(&c->pb, "hull", -1, -1, false) != 0)
        return oom(err);
    nt_scene s = { 0 };
    for (int k = 0; k < n && r == NT_OK; k++) {
        if (nt_sim_cancel_requested()) {
            r = nt_error_set(err, NT_ERR_INTERRUPTED, "export: interrupted");
            break;
        }
        times[k] = pane->trajectory->samples[k].t;
        r = nt_scene_build(&c->layout, pane->scenario, pane->trajectory, times[k], &s, err);
        if (r == NT_OK)
            r = record_sample(c, &s, k, err);
    }
    nt_scene_destroy(&s);
    return r;
}

nt_result nt_study_export(nt_study *s, const nt_export_def *def, nt_export_report *report, nt_error *err)
{
    if (!s || !def || !def->path)
        return nt_error_set(err, NT_ERR_INPUT, "export: no study, definition or path");
    bool html = ends_with(def->path, ".html") || ends_with(def->path, ".htm");
    if (!html && !ends_with(def->path, ".glb") && !ends_with(def->path, ".gltf"))
        return nt_error_set(err, NT_ERR_INPUT, "%s: the output must end in .glb, .gltf or .html", def->path);
    if (html && !nt_html_viewer_available())
        return nt_error_set(err, NT_ERR_INPUT,
                            "%s: this build has no three.js for the HTML viewer (run `npm ci` "
                            "in the source tree, then reconfigure and rebuild)",
                            def->path);
    int width = def->width, height = def->height;
    nt_result r = nt_frame_size_resolve(&width, &height, err);
    if (r != NT_OK)
        return r;
    double tol = def->tolerance > 0.0 ? def->tolerance : 1e-4;
    int rate = def->sample_rate > 0 ? def->sample_rate : 120;
    if (!(tol < 0.1) || rate > 2000)
        return nt_error_set(err, NT_ERR_INPUT, "export: tolerance %g (< 0.1) or sample rate %d (<= 2000) out of range",
                            tol, rate);
    /* Samples: `rate` per video second, refined m times where the hull (or a wheel's mark)
     * would turn more than MAX_STEP between two (the keys' check between samples is then
     * below the tolerance's tenth); the page's table and the traces keep every m-th. */
    double ts = nt_study_time_scale(s), dt = ts / rate;
    r = nt_study_integrate(s, -1.0, dt, err);
    if (r != NT_OK)
        return r;
    int np = nt_study_pane_count(s);
    const nt_pane *panes = nt_study_panes(s);
    double wmax = 0.0; /* rad/s: the fastest turn drawn, the hull's (magnified) or a wheel mark's */
    for (int p = 0; p < np; p++) {
        const nt_trajectory *tr = panes[p].trajectory;
        double w = 0.0;
        for (int k = 0; k < tr->count; k++)
            w = fmax(w, nt_vec3_norm(tr->samples[k].omega));
        w *= fmax(1.0, panes[p].scenario->view.magnify);
        if (panes[p].scenario->physics.wheel_count > 0) /* a mark turns 1.5 turns a video s at most */
            w += 1.5 * 2.0 * 3.14159265358979323846 / ts;
        wmax = fmax(wmax, w);
    }
    const double MAX_STEP = 0.02; /* rad */
    int m = (int)fmin(ceil(dt * wmax / MAX_STEP),
                      floor((NT_STUDY_MAX_SAMPLES - 2) / (nt_study_duration(s) / dt + 2.0)));
    if (m > 1) {
        r = nt_study_integrate(s, -1.0, dt / m, err);
        if (r != NT_OK)
            return r;
        panes = nt_study_panes(s);
    } else {
        m = 1;
    }
    nt_video_clock clock = nt_video_clock_of(panes, np);
    builder b = { .tol = tol };
    b.report.panes = np;
    char *data = NULL;
    size_t data_n = 0;
    FILE *df = html ? open_memstream(&data, &data_n) : NULL;
    if (html && !df)
        return oom(err);
    if (df) {
        fputs("{\"generator\":\"nutate\",\"duration\":", df);
        nt_json_write_number(df, clock.duration, 12);
        fprintf(df, ",\"time_scale\":");
        nt_json_write_number(df, clock.time_scale, 12);
        fprintf(df, ",\"width\":%d,\"height\":%d,\"panes\":[", width, height);
    }
    for (int p = 0; p < np && r == NT_OK; p++) {
        pane_ctx c = { .sc = panes[p].scenario, .traj = panes[p].trajectory, .b = &b, .stride = m };
        double *times = malloc(sizeof(double) *
                               (size_t)(panes[p].trajectory->count > 0 ? panes[p].trajectory->count : 1));
        if (!times)
            r = oom(err);
        int pw = width / np;
        if (r == NT_OK)
            r = build_pane(&c, &panes[p], (double)(pw > 0 ? pw : 1) / height, clock.time_scale, times, err);
        char name[64];
        if (np == 1)
            snprintf(name, sizeof name, "%s", nt_study_name(s));
        else
            snprintf(name, sizeof name, "pane.%d", p + 1);
        if (r == NT_OK)
            r = emit_pane(&c, p, name, times, err);
        if (r == NT_OK && df) {
            fputs(p ? "," : "", df);
            write_pane_data(df, &c, name);
        }
        if (panes[p].trajectory->count > b.report.samples)
            b.report.samples = panes[p].trajectory->count;
        free(times);
        free(c.trace[0]);
        free(c.trace[1]);
        pane_free(&c.pb);
    }
    if (df) {
        fputs("]}", df);
        fclose(df);
    }
    char *asset = NULL;
    size_t asset_n = 0;
    FILE *af = r == NT_OK ? open_memstream(&asset, &asset_n) : NULL;
    if (af) {
        fputs("{\"title\":", af);
        nt_json_write_string(af, nt_study_scenario(s, 0)->title);
        fprintf(af, ",\"panes\":%d,\"duration_s\":", np);
        nt_json_write_number(af, clock.duration, 12);
        fputs(",\"time_scale\":", af);
        nt_json_write_number(af, clock.time_scale, 12);
        fprintf(af, ",\"width\":%d,\"height\":%d,\"tolerance\":", width, height);
        nt_json_write_number(af, tol, 6);
        fputs("}", af);
        fclose(af);
    }
    if (r == NT_OK) {
        nt_gltf_doc doc = { .materials = b.materials,
                            .material_count = b.mesh_count,
                            .meshes = b.meshes,
                            .mesh_count = b.mesh_count,
                            .cameras = b.cameras,
                            .camera_count = np,
                            .nodes = b.nodes,
                            .node_count = b.node_count,
                            .scenes = b.scenes,
                            .scene_count = np,
                            .channels = b.channels,
                            .channel_count = b.channel_count,
                            .animation_name = "run",
                            .extras = asset };
        int pane_width = width / np; /* px, whole: each pane's viewport */
        for (int i = 0; i < np; i++)
            b.cameras[i].aspect = (double)pane_width / height;
        b.report.nodes = b.node_count;
        b.report.channels = b.channel_count;
        unsigned char *bytes = NULL;
        size_t size = 0;
        if (nt_sim_cancel_requested()) {
            r = nt_error_set(err, NT_ERR_INTERRUPTED, "export: interrupted");
        } else if (html) {
            r = nt_gltf_encode(&doc, true, &bytes, &size, err);
            if (r == NT_OK)
                r = nt_html_viewer_write(def->path, bytes, size, data, err);
        } else {
            r = nt_gltf_write(&doc, def->path, err);
            if (r == NT_OK)
                r = nt_gltf_encode(&doc, true, &bytes, &size, err);
        }
        b.report.glb_bytes = size;
        free(bytes);
        if (r == NT_OK) {
            FILE *f = fopen(def->path, "rb");
            if (f && fseek(f, 0, SEEK_END) == 0) {
                long at = ftell(f);
                b.report.bytes = at > 0 ? (size_t)at : 0;
            }
            if (f)
                fclose(f);
        }
    }
    free(asset);
    free(data);
    if (report)
        *report = b.report;
    builder_free(&b);
    return r;
}
