/* nutate — glTF 2.0 out (nutate/gltf.h): the JSON built in memory, one binary buffer of float
 * arrays (each accessor its own 4-byte aligned buffer view), then a .glb container or a .gltf
 * with the buffer as a base64 data: URI. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "nutate/atomic_file.h"
#include "nutate/gltf.h"
#include "nutate/json.h"
#include "output_internal.h"

typedef struct bin_buf {
    unsigned char *data;
    size_t size, capacity;
    bool failed;
} bin_buf;

/* Appends bytes (padded to 4): their offset. */
static size_t bin_add(bin_buf *b, const void *src, size_t bytes)
{
    size_t at = b->size, need = at + ((bytes + 3) & ~(size_t)3);
    if (need > b->capacity) {
        size_t cap = b->capacity ? b->capacity : 4096;
        while (cap < need)
            cap *= 2;
        unsigned char *p = realloc(b->data, cap);
        if (!p) {
            b->failed = true;
            return 0;
        }
        b->data = p;
        b->capacity = cap;
    }
    memcpy(b->data + at, src, bytes);
    memset(b->data + at + bytes, 0, need - at - bytes);
    b->size = need;
    return at;
}

typedef struct writer {
    FILE *views;     /* the bufferViews array's members */
    FILE *accessors; /* the accessors array's members */
    int view_count, accessor_count;
    bin_buf bin;
} writer;

static void num(FILE *f, double v)
{
    nt_json_write_number(f, v, 9);
}

/* An accessor of `count` float vectors of `width` (1, 3 or 4) components; min/max when asked. */
static int add_accessor(writer *w, const float *v, int count, int width, bool bounds, bool vertex)
{
    size_t bytes = (size_t)count * (size_t)width * sizeof(float);
    size_t at = bin_add(&w->bin, v, bytes);
    fprintf(w->views, "%s{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu%s}", w->view_count ? "," : "", at, bytes,
            vertex ? ",\"target\":34962" : "");
    static const char *const types[] = { "", "SCALAR", "VEC2", "VEC3", "VEC4" };
    fprintf(w->accessors, "%s{\"bufferView\":%d,\"componentType\":5126,\"count\":%d,\"type\":\"%s\"",
            w->accessor_count ? "," : "", w->view_count, count, types[width]);
    if (bounds) {
        double lo[4], hi[4];
        for (int c = 0; c < width; c++) {
            lo[c] = INFINITY;
            hi[c] = -INFINITY;
        }
        for (int i = 0; i < count; i++)
            for (int c = 0; c < width; c++) {
                double x = v[(size_t)i * width + c];
                lo[c] = fmin(lo[c], x);
                hi[c] = fmax(hi[c], x);
            }
        for (int pass = 0; pass < 2; pass++) {
            fputs(pass ? ",\"max\":[" : ",\"min\":[", w->accessors);
            for (int c = 0; c < width; c++) {
                fputs(c ? "," : "", w->accessors);
                num(w->accessors, pass ? hi[c] : lo[c]); /* floats: %.9g reads back exactly */
            }
            fputc(']', w->accessors);
        }
    }
    fputc('}', w->accessors);
    w->view_count++;
    return w->accessor_count++;
}

static void name_member(FILE *f, const char *name)
{
    fputs("\"name\":", f);
    nt_json_write_string(f, name);
}

static bool extras_ok(const char *x)
{
    return !x || x[0] == '{';
}

static nt_result check_doc(const nt_gltf_doc *d, nt_error *err)
{
    if (d->scene_count < 1 || !d->scenes)
        return nt_error_set(err, NT_ERR_INPUT, "gltf: a document needs a scene");
    if (d->node_count < 0 || (d->node_count && !d->nodes) || d->mesh_count < 0 || (d->mesh_count && !d->meshes) ||
        d->material_count < 0 || (d->material_count && !d->materials) || d->camera_count < 0 ||
        (d->camera_count && !d->cameras) || d->channel_count < 0 || (d->channel_count && !d->channels))
        return nt_error_set(err, NT_ERR_INPUT, "gltf: a count without its array");
    if (!extras_ok(d->extras))
        return nt_error_set(err, NT_ERR_INPUT, "gltf: asset extras must be a JSON object");
    for (int i = 0; i < d->scene_count; i++)
        if (!extras_ok(d->scenes[i].extras))
            return nt_error_set(err, NT_ERR_INPUT, "gltf: scene %d: extras must be a JSON object", i);
    for (int i = 0; i < d->mesh_count; i++) {
        const nt_gltf_mesh *m = &d->meshes[i];
        int min_count = m->mode == NT_GLTF_TRIANGLES ? 3 : 2;
        if (m->vertex_count < min_count || !m->positions || m->material >= d->material_count ||
            (m->mode != NT_GLTF_LINES && m->mode != NT_GLTF_LINE_LOOP && m->mode != NT_GLTF_LINE_STRIP &&
             m->mode != NT_GLTF_TRIANGLES))
            return nt_error_set(err, NT_ERR_INPUT, "gltf: mesh %d (%s): bad vertices, mode or material", i, m->name);
    }
    for (int i = 0; i < d->node_count; i++) {
        const nt_gltf_node *n = &d->nodes[i];
        if (n->parent >= i || (n->parent < 0 && (n->scene < 0 || n->scene >= d->scene_count)) ||
            n->mesh >= d->mesh_count || n->camera >= d->camera_count || !extras_ok(n->extras))
            return nt_error_set(err, NT_ERR_INPUT, "gltf: node %d (%s): bad parent, scene, mesh, camera or extras", i,
                                n->name);
    }
    for (int i = 0; i < d->camera_count; i++) {
        const nt_gltf_camera *c = &d->cameras[i];
        if (!(c->yfov > 0.0) || !(c->znear > 0.0) || !(c->zfar > c->znear) || c->aspect < 0.0)
            return nt_error_set(err, NT_ERR_INPUT, "gltf: camera %d: needs yfov > 0, 0 < znear < zfar", i);
    }
    for (int i = 0; i < d->channel_count; i++) {
        const nt_gltf_channel *c = &d->channels[i];
        if (c->node < 0 || c->node >= d->node_count || c->count < 1 || !c->times || !c->values ||
            (c->path != NT_GLTF_TRANSLATION && c->path != NT_GLTF_ROTATION && c->path != NT_GLTF_SCALE))
            return nt_error_set(err, NT_ERR_INPUT, "gltf: channel %d: bad node, path or keys", i);
        for (int k = 1; k < c->count; k++)
            if (!(c->times[k] > c->times[k - 1]))
                return nt_error_set(err, NT_ERR_INPUT, "gltf: channel %d: times must increase (key %d)", i, k);
    }
    return NT_OK;
}

static void vec_member(FILE *f, const char *key, const double *v, int n)
{
    fprintf(f, ",\"%s\":[", key);
    for (int i = 0; i < n; i++) {
        fputs(i ? "," : "", f);
        num(f, v[i]);
    }
    fputc(']', f);
}

static void write_nodes(FILE *j, const nt_gltf_doc *d)
{
    fputs(",\"nodes\":[", j);
    for (int i = 0; i < d->node_count; i++) {
        const nt_gltf_node *n = &d->nodes[i];
        fputs(i ? ",{" : "{", j);
        name_member(j, n->name);
        bool first = true;
        for (int c = i + 1; c < d->node_count; c++)
            if (d->nodes[c].parent == i) {
                fprintf(j, "%s%d", first ? ",\"children\":[" : ",", c);
                first = false;
            }
        if (!first)
            fputc(']', j);
        if (n->mesh >= 0)
            fprintf(j, ",\"mesh\":%d", n->mesh);
        if (n->camera >= 0)
            fprintf(j, ",\"camera\":%d", n->camera);
        const double *t = n->translation, *r = n->rotation, *s = n->scale;
        if (t[0] != 0.0 || t[1] != 0.0 || t[2] != 0.0)
            vec_member(j, "translation", t, 3);
        double rn = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
        if (rn > 0.0 && (r[0] != 0.0 || r[1] != 0.0 || r[2] != 0.0 || r[3] != 1.0)) {
            double q[4] = { r[0] / rn, r[1] / rn, r[2] / rn, r[3] / rn };
            vec_member(j, "rotation", q, 4);
        }
        if (s[0] != 1.0 || s[1] != 1.0 || s[2] != 1.0)
            vec_member(j, "scale", s, 3);
        if (n->extras)
            fprintf(j, ",\"extras\":%s", n->extras);
        fputc('}', j);
    }
    fputc(']', j);
}

static void write_meshes(FILE *j, writer *w, const nt_gltf_doc *d)
{
    if (d->mesh_count == 0)
        return;
    fputs(",\"meshes\":[", j);
    for (int i = 0; i < d->mesh_count; i++) {
        const nt_gltf_mesh *m = &d->meshes[i];
        fputs(i ? ",{" : "{", j);
        name_member(j, m->name);
        int pos = add_accessor(w, m->positions, m->vertex_count, 3, true, true);
        fprintf(j, ",\"primitives\":[{\"attributes\":{\"POSITION\":%d", pos);
        if (m->normals)
            fprintf(j, ",\"NORMAL\":%d", add_accessor(w, m->normals, m->vertex_count, 3, false, true));
        if (m->colors)
            fprintf(j, ",\"COLOR_0\":%d", add_accessor(w, m->colors, m->vertex_count, 4, false, true));
        fprintf(j, "},\"mode\":%d", (int)m->mode);
        if (m->material >= 0)
            fprintf(j, ",\"material\":%d", m->material);
        fputs("}]}", j);
    }
    fputc(']', j);
}

static void write_materials(FILE *j, const nt_gltf_doc *d)
{
    if (d->material_count == 0)
        return;
    fputs(",\"materials\":[", j);
    for (int i = 0; i < d->material_count; i++) {
        const nt_gltf_material *m = &d->materials[i];
        fputs(i ? ",{" : "{", j);
        name_member(j, m->name);
        double c[4];
        for (int k = 0; k < 4; k++)
            c[k] = fmin(1.0, fmax(0.0, m->color[k]));
        fputs(",\"pbrMetallicRoughness\":{\"baseColorFactor\":[", j);
        for (int k = 0; k < 4; k++) {
            fputs(k ? "," : "", j);
            num(j, c[k]);
        }
        fputs("],\"metallicFactor\":", j);
        num(j, fmin(1.0, fmax(0.0, m->metallic)));
        fputs(",\"roughnessFactor\":", j);
        num(j, fmin(1.0, fmax(0.0, m->roughness)));
        fputc('}', j);
        if (m->blend)
            fputs(",\"alphaMode\":\"BLEND\"", j);
        if (m->double_sided)
            fputs(",\"doubleSided\":true", j);
        fputc('}', j);
    }
    fputc(']', j);
}

static void write_cameras(FILE *j, const nt_gltf_doc *d)
{
    if (d->camera_count == 0)
        return;
    fputs(",\"cameras\":[", j);
    for (int i = 0; i < d->camera_count; i++) {
        const nt_gltf_camera *c = &d->cameras[i];
        fputs(i ? ",{" : "{", j);
        name_member(j, c->name);
        fputs(",\"type\":\"perspective\",\"perspective\":{\"yfov\":", j);
        num(j, c->yfov);
        fputs(",\"znear\":", j);
        num(j, c->znear);
        fputs(",\"zfar\":", j);
        num(j, c->zfar);
        if (c->aspect > 0.0) {
            fputs(",\"aspectRatio\":", j);
            num(j, c->aspect);
        }
        fputs("}}", j);
    }
    fputc(']', j);
}

static void write_animation(FILE *j, writer *w, const nt_gltf_doc *d)
{
    if (d->channel_count == 0)
        return;
    static const char *const paths[] = { "translation", "rotation", "scale" };
    fputs(",\"animations\":[{", j);
    name_member(j, d->animation_name ? d->animation_name : "run");
    fputs(",\"samplers\":[", j);
    for (int i = 0; i < d->channel_count; i++) {
        const nt_gltf_channel *c = &d->channels[i];
        int in = add_accessor(w, c->times, c->count, 1, true, false);
        int out = add_accessor(w, c->values, c->count, c->path == NT_GLTF_ROTATION ? 4 : 3, false, false);
        fprintf(j, "%s{\"input\":%d,\"output\":%d,\"interpolation\":\"LINEAR\"}", i ? "," : "", in, out);
    }
    fputs("],\"channels\":[", j);
    for (int i = 0; i < d->channel_count; i++)
        fprintf(j, "%s{\"sampler\":%d,\"target\":{\"node\":%d,\"path\":\"%s\"}}", i ? "," : "", i, d->channels[i].node,
                paths[d->channels[i].path]);
    fputs("]}]", j);
}

static const char b64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

void nt_output_base64(FILE *f, const unsigned char *p, size_t n)
{
    for (size_t i = 0; i < n; i += 3) {
        uint32_t v = (uint32_t)p[i] << 16;
        if (i + 1 < n)
            v |= (uint32_t)p[i + 1] << 8;
        if (i + 2 < n)
            v |= p[i + 2];
        char o[4] = { b64[(v >> 18) & 63], b64[(v >> 12) & 63], i + 1 < n ? b64[(v >> 6) & 63] : '=',
                      i + 2 < n ? b64[v & 63] : '=' };
        fwrite(o, 1, 4, f);
    }
}

/* The whole JSON text (malloc'd) and the binary buffer. */
static nt_result build(const nt_gltf_doc *d, bool binary, char **json, size_t *json_size, bin_buf *bin, nt_error *err)
{
    writer w = { 0 };
    char *vt = NULL, *at = NULL, *body = NULL;
    size_t vn = 0, an = 0, bn = 0;
    w.views = open_memstream(&vt, &vn);
    w.accessors = open_memstream(&at, &an);
    FILE *j = open_memstream(&body, &bn);
    if (!w.views || !w.accessors || !j) {
        if (w.views)
            fclose(w.views);
        if (w.accessors)
            fclose(w.accessors);
        if (j)
            fclose(j);
        free(vt);
        free(at);
        free(body);
        return nt_error_set(err, NT_ERR_NOMEM, "gltf: out of memory");
    }
    write_nodes(j, d);
    write_meshes(j, &w, d);
    write_materials(j, d);
    write_cameras(j, d);
    write_animation(j, &w, d);
    fclose(w.views);
    fclose(w.accessors);
    fclose(j);

    FILE *out = open_memstream(json, json_size);
    nt_result r = NT_OK;
    if (!out || w.bin.failed) {
        r = nt_error_set(err, NT_ERR_NOMEM, "gltf: out of memory");
    } else {
        fputs("{\"asset\":{\"version\":\"2.0\",\"generator\":\"nutate\"", out);
        if (d->extras)
            fprintf(out, ",\"extras\":%s", d->extras);
        fprintf(out, "},\"scene\":0,\"scenes\":[");
        for (int s = 0; s < d->scene_count; s++) {
            fputs(s ? ",{" : "{", out);
            name_member(out, d->scenes[s].name);
            bool first = true;
            for (int i = 0; i < d->node_count; i++)
                if (d->nodes[i].parent < 0 && d->nodes[i].scene == s) {
                    fprintf(out, "%s%d", first ? ",\"nodes\":[" : ",", i);
                    first = false;
                }
            if (!first)
                fputc(']', out);
            if (d->scenes[s].extras)
                fprintf(out, ",\"extras\":%s", d->scenes[s].extras);
            fputc('}', out);
        }
        fputc(']', out);
        fwrite(body, 1, bn, out);
        if (w.bin.size > 0) {
            fprintf(out, ",\"buffers\":[{\"byteLength\":%zu", w.bin.size);
            if (!binary) {
                fputs(",\"uri\":\"data:application/octet-stream;base64,", out);
                nt_output_base64(out, w.bin.data, w.bin.size);
                fputc('"', out);
            }
            fprintf(out, "}],\"bufferViews\":[%s],\"accessors\":[%s]", vt, at);
        }
        fputs("}", out);
        fclose(out);
    }
    free(vt);
    free(at);
    free(body);
    if (r != NT_OK) {
        free(w.bin.data);
        return r;
    }
    *bin = w.bin;
    return NT_OK;
}

static void put_u32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
    p[2] = (unsigned char)(v >> 16);
    p[3] = (unsigned char)(v >> 24);
}

nt_result nt_gltf_encode(const nt_gltf_doc *doc, bool binary, unsigned char **out, size_t *size, nt_error *err)
{
    if (!doc || !out || !size)
        return nt_error_set(err, NT_ERR_INPUT, "gltf: no document or no place for the bytes");
    *out = NULL;
    *size = 0;
    nt_result r = check_doc(doc, err);
    if (r != NT_OK)
        return r;
    char *json = NULL;
    size_t jn = 0;
    bin_buf bin = { 0 };
    r = build(doc, binary, &json, &jn, &bin, err);
    if (r != NT_OK)
        return r;
    if (!binary) {
        *out = (unsigned char *)json;
        *size = jn;
        free(bin.data);
        return NT_OK;
    }
    size_t jpad = (jn + 3) & ~(size_t)3, bpad = (bin.size + 3) & ~(size_t)3;
    size_t total = 12 + 8 + jpad + (bin.size ? 8 + bpad : 0);
    if (total > UINT32_MAX) {
        free(json);
        free(bin.data);
        return nt_error_set(err, NT_ERR_INPUT, "gltf: %zu bytes: more than a .glb holds (4 GiB)", total);
    }
    unsigned char *g = malloc(total);
    if (!g) {
        free(json);
        free(bin.data);
        return nt_error_set(err, NT_ERR_NOMEM, "gltf: out of memory");
    }
    put_u32(g, 0x46546C67u); /* "glTF" */
    put_u32(g + 4, 2);
    put_u32(g + 8, (uint32_t)total);
    put_u32(g + 12, (uint32_t)jpad);
    put_u32(g + 16, 0x4E4F534Au); /* "JSON" */
    memcpy(g + 20, json, jn);
    memset(g + 20 + jn, ' ', jpad - jn);
    if (bin.size) {
        unsigned char *b = g + 20 + jpad;
        put_u32(b, (uint32_t)bpad);
        put_u32(b + 4, 0x004E4942u); /* "BIN\0" */
        memcpy(b + 8, bin.data, bin.size);
        memset(b + 8 + bin.size, 0, bpad - bin.size);
    }
    free(json);
    free(bin.data);
    *out = g;
    *size = total;
    return NT_OK;
}

static bool ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), m = strlen(tail);
    return n >= m && strcasecmp(s + n - m, tail) == 0;
}

nt_result nt_output_write_bytes(const char *path, const void *bytes, size_t size, nt_error *err)
{
    nt_atomic_file f = { 0 };
    nt_result r = nt_atomic_file_open(&f, path, err);
    if (r != NT_OK)
        return r;
    if (fwrite(bytes, 1, size, f.fp) != size) {
        nt_atomic_file_abort(&f);
        return nt_error_set(err, NT_ERR_IO, "%s: write failed", path);
    }
    return nt_atomic_file_commit(&f, err);
}

nt_result nt_gltf_write(const nt_gltf_doc *doc, const char *path, nt_error *err)
{
    if (!doc || !path)
        return nt_error_set(err, NT_ERR_INPUT, "gltf: no document or no path");
    bool binary = ends_with(path, ".glb");
    if (!binary && !ends_with(path, ".gltf"))
        return nt_error_set(err, NT_ERR_INPUT, "%s: a glTF file ends in .glb or .gltf", path);
    unsigned char *bytes = NULL;
    size_t size = 0;
    nt_result r = nt_gltf_encode(doc, binary, &bytes, &size, err);
    if (r == NT_OK)
        r = nt_output_write_bytes(path, bytes, size, err);
    free(bytes);
    return r;
}
