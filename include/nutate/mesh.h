/* nutate — the unit meshes (scene.h's nt_mesh_kind plus the arrow's head and shaft) as
 * non-indexed triangles of interleaved float position (3) and normal (3), counter-clockwise
 * seen from outside: what the renderer uploads once and the glTF export writes.
 * Thread rule: no state; build from any thread. Owner: the scene module. */
#ifndef NUTATE_MESH_H
#define NUTATE_MESH_H

#include "nutate/export.h"
#include "nutate/result.h"
#include "nutate/scene.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
    NT_MESH_HEAD = NT_MESH_KIND_COUNT, /* arrow head, closed cone: base radius 1 at z = 0, apex at z = 1 */
    NT_MESH_SHAFT,                     /* arrow shaft: NT_MESH_CYLINDER with fewer segments */
    NT_MESH_ALL_COUNT
};

typedef struct nt_mesh_data {
    float *vertices; /* 6 floats a vertex: position (m, unit mesh) and unit normal */
    int count;       /* vertices */
    int capacity;
} nt_mesh_data;

/* kind: an nt_mesh_kind, NT_MESH_HEAD or NT_MESH_SHAFT (else NT_ERR_INPUT); dest is
 * overwritten (free it with nt_mesh_data_free). */
NT_API nt_result nt_mesh_build(int kind, nt_mesh_data *dest, nt_error *err);
/* Frees the vertices; NULL does nothing. */
NT_API void nt_mesh_data_free(nt_mesh_data *m);

#ifdef __cplusplus
}
#endif

#endif
