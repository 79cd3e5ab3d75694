/* nutate — study module, private: what the glTF export (export.c) builds from: the keyframes it
 * keeps (export_keys.c) and the unit meshes as glTF arrays (export_mesh.c). */
#ifndef NUTATE_STUDY_EXPORT_INTERNAL_H
#define NUTATE_STUDY_EXPORT_INTERNAL_H

#include <stdbool.h>

#include "nutate/gltf.h"
#include "nutate/result.h"
#include "nutate/scene.h"

/* Keyframes for a sampled channel: t[count] (s, increasing), v[count * width] (width 3: a
 * vector, linear interpolation; width 4: a unit quaternion x, y, z, w, slerp on the shorter
 * arc). Writes into keys (count entries at most) the sample indices kept, first and last
 * always, such that interpolating between the kept keys is within tol of every sample (tol:
 * the vector's units, or rad for a rotation); returns how many. A channel within tol of its
 * first value everywhere keeps one key. */
int nt_export_keys(const double *t, const double *v, int count, int width, double tol, int *keys);
/* The largest deviation (as above) of the kept keys' interpolation from the samples t[count]. */
double nt_export_keys_error(const double *t, const double *v, int count, int width, const int *keys, int nkeys);
/* The rotation (x, y, z, w, unit) interpolated at t between keys (as a glTF player does). */
void nt_export_slerp(const double *a, const double *b, double f, double *dest);

/* A unit mesh (scene.h's kinds, and the arrow's head and shaft: mesh.h's NT_MESH_HEAD,
 * NT_MESH_SHAFT; the cone rim: NT_EXPORT_RIM, a unit circle at z = 1) as glTF arrays, coloured
 * per vertex by `pattern` over `base` (sRGB; colors NULL when the pattern is none). */
#define NT_EXPORT_RIM 100
typedef struct nt_export_mesh {
    float *positions, *normals, *colors;
    int vertex_count;
    nt_gltf_mode mode;
} nt_export_mesh;
nt_result nt_export_mesh_build(int kind, nt_pattern pattern, nt_color base, nt_export_mesh *dest, nt_error *err);
void nt_export_mesh_free(nt_export_mesh *m);
/* sRGB (0..1) to linear light, as the renderer's shader decodes it. */
float nt_export_linear(float c);

#endif
