/* nutate — the export's unit meshes (export_internal.h): the renderer's own triangles
 * (src/render/mesh.c, plain arrays) split into glTF's position and normal arrays, and the
 * surface patterns of shaders/mesh_fs.glsl baked into per-vertex colours, one colour a
 * triangle (taken at its centroid), so a player without nutate's shader shows the spin. */
#include <math.h>
#include <stdlib.h>

#include "nutate/mesh.h"
#include "export_internal.h"

float nt_export_linear(float c)
{
    return powf(fminf(1.0f, fmaxf(0.0f, c)), 2.2f); /* the shader's to_linear */
}

/* shaders/mesh_fs.glsl's pattern_color, sRGB, at the unit-mesh point (x, y, z). */
static void pattern_color(nt_pattern p, nt_color base, double x, double y, double z, float *rgb)
{
    double r = base.r, g = base.g, b = base.b;
    double a = atan2(y, x);
    if (p == NT_PATTERN_HULL) {
        double sector = floor((a + 3.14159265) / (3.14159265 / 4.0));
        if (fmod(sector, 2.0) >= 0.5) {
            r *= 0.78;
            g *= 0.80;
            b *= 0.86;
        }
        if (fabs(a) < 0.16) {
            r = 1.0;
            g = 0.50;
            b = 0.16;
        }
        if (fabs(z) < 0.025) {
            r *= 0.45;
            g *= 0.45;
            b *= 0.45;
        }
    } else if (p == NT_PATTERN_WHEEL) {
        double rr = sqrt(x * x + y * y);
        if (fabs(a) < 0.35 && rr > 0.25) {
            r = 0.98;
            g = 0.96;
            b = 0.90;
        }
        if (rr > 0.88) {
            r *= 0.6;
            g *= 0.6;
            b *= 0.6;
        }
    } else if (p == NT_PATTERN_PANELS) {
        bool odd = ((x > 0.0) != (y > 0.0)) != (z > 0.0);
        if (odd) {
            r *= 0.80;
            g *= 0.82;
            b *= 0.88;
        }
        double ax = fabs(x), ay = fabs(y), az = fabs(z), seam = 0.012;
        if (ax < seam || ay < seam || az < seam) {
            r *= 0.55;
            g *= 0.55;
            b *= 0.55;
        }
        if (x > 0.0 && az < 0.07) {
            r = 1.0;
            g = 0.50;
            b = 0.16;
        }
    }
    rgb[0] = (float)r;
    rgb[1] = (float)g;
    rgb[2] = (float)b;
}

static nt_result rim(nt_export_mesh *m, nt_error *err)
{
    enum { N = 96 };
    m->positions = malloc(sizeof(float) * 3 * N);
    if (!m->positions)
        return nt_error_set(err, NT_ERR_NOMEM, "export: out of memory");
    for (int i = 0; i < N; i++) {
        double phi = 2.0 * 3.14159265358979323846 * i / N;
        m->positions[3 * i] = (float)cos(phi);
        m->positions[3 * i + 1] = (float)sin(phi);
        m->positions[3 * i + 2] = 1.0f;
    }
    m->vertex_count = N;
    m->mode = NT_GLTF_LINE_LOOP;
    return NT_OK;
}

nt_result nt_export_mesh_build(int kind, nt_pattern pattern, nt_color base, nt_export_mesh *dest, nt_error *err)
{
    *dest = (nt_export_mesh){ 0 };
    if (kind == NT_EXPORT_RIM)
        return rim(dest, err);
    nt_mesh_data d = { 0 };
    nt_result r = nt_mesh_build(kind, &d, err);
    if (r != NT_OK)
        return r;
    int n = d.count;
    dest->positions = malloc(sizeof(float) * 3 * (size_t)n);
    dest->normals = malloc(sizeof(float) * 3 * (size_t)n);
    dest->colors = pattern != NT_PATTERN_NONE ? malloc(sizeof(float) * 4 * (size_t)n) : NULL;
    if (!dest->positions || !dest->normals || (pattern != NT_PATTERN_NONE && !dest->colors)) {
        nt_mesh_data_free(&d);
        nt_export_mesh_free(dest);
        return nt_error_set(err, NT_ERR_NOMEM, "export: out of memory");
    }
    for (int i = 0; i < n; i++) {
        const float *v = d.vertices + 6 * (size_t)i;
        double nx = v[3], ny = v[4], nz = v[5], nn = sqrt(nx * nx + ny * ny + nz * nz);
        if (!(nn > 0.0)) {
            nx = 0.0;
            ny = 0.0;
            nz = 1.0;
            nn = 1.0;
        }
        for (int c = 0; c < 3; c++)
            dest->positions[3 * i + c] = v[c];
        dest->normals[3 * i] = (float)(nx / nn);
        dest->normals[3 * i + 1] = (float)(ny / nn);
        dest->normals[3 * i + 2] = (float)(nz / nn);
    }
    for (int tri = 0; dest->colors && tri + 2 < n; tri += 3) {
        double c[3] = { 0, 0, 0 };
        for (int k = 0; k < 3; k++)
            for (int j = 0; j < 3; j++)
                c[j] += d.vertices[6 * (size_t)(tri + k) + j] / 3.0;
        float rgb[3];
        pattern_color(pattern, base, c[0], c[1], c[2], rgb);
        for (int k = 0; k < 3; k++) {
            float *o = dest->colors + 4 * (size_t)(tri + k);
            o[0] = nt_export_linear(rgb[0]);
            o[1] = nt_export_linear(rgb[1]);
            o[2] = nt_export_linear(rgb[2]);
            o[3] = 1.0f;
        }
    }
    dest->vertex_count = n;
    dest->mode = NT_GLTF_TRIANGLES;
    nt_mesh_data_free(&d);
    return NT_OK;
}

void nt_export_mesh_free(nt_export_mesh *m)
{
    if (!m)
        return;
    free(m->positions);
    free(m->normals);
    free(m->colors);
    *m = (nt_export_mesh){ 0 };
}
