/* nutate — the unit meshes (scene.h's nt_mesh_kind plus the renderer's own arrow head and shaft), as
 * non-indexed triangles of interleaved float position (3) and normal (3), counter-clockwise
 * seen from outside. Built once per renderer. */
#ifndef NUTATE_RENDER_MESH_H
#define NUTATE_RENDER_MESH_H

#include "nutate/result.h"
#include "nutate/scene.h"

enum { NT_MESH_HEAD = NT_MESH_KIND_COUNT, /* arrow head, closed cone: base radius 1 at z = 0, apex at z = 1 */
       NT_MESH_SHAFT,                      /* arrow shaft: NT_MESH_CYLINDER with fewer segments */
       NT_MESH_ALL_COUNT };

typedef struct nt_mesh_data {
    float *vertices;  /* 6 floats a vertex */
    int count;        /* vertices */
    int capacity;
} nt_mesh_data;

nt_result nt_mesh_build(int kind, nt_mesh_data *dest, nt_error *err);
void nt_mesh_data_free(nt_mesh_data *m);

#endif
