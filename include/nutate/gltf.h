/* nutate — glTF 2.0 documents as plain data, and their writers: .glb (binary, one buffer in
 * the file), .gltf (JSON, the buffer inline as a base64 data: URI) and the self-contained HTML
 * viewer (three.js and the .glb inlined, nutate/study_export.h fills it). Nothing is fetched to
 * read any of them. Files are whole or absent (nutate/atomic_file.h). What nutate puts in them
 * is in docs/export.md.
 *
 * The document only points at its arrays (the caller owns them). Nodes name their parent; the
 * writers build the children lists, put every root in the scene it names, and give each mesh
 * one primitive with a min/max on POSITION, each animation channel a LINEAR sampler whose
 * times (s) must increase strictly. Rotations are unit quaternions (x, y, z, w).
 * Thread rule: the functions keep no state; documents may be written from several threads.
 * Owner: the output module. */
#ifndef NUTATE_GLTF_H
#define NUTATE_GLTF_H

#include <stdbool.h>
#include <stddef.h>

#include "nutate/export.h"
#include "nutate/result.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum nt_gltf_mode { /* the primitive's topology (glTF's own mode numbers) */
                            NT_GLTF_LINES = 1,
                            NT_GLTF_LINE_LOOP = 2,
                            NT_GLTF_LINE_STRIP = 3,
                            NT_GLTF_TRIANGLES = 4
} nt_gltf_mode;

typedef struct nt_gltf_material {
    char name[32];
    float color[4]; /* baseColorFactor: linear RGB, alpha straight */
    bool blend;     /* alphaMode BLEND (else OPAQUE) */
    bool double_sided;
    float roughness, metallic; /* 0..1 */
} nt_gltf_material;

typedef struct nt_gltf_mesh {
    char name[32];
    nt_gltf_mode mode;
    int vertex_count;       /* >= 1 (a line strip: >= 2) */
    const float *positions; /* 3 a vertex, m */
    const float *normals;   /* 3 a vertex, unit; NULL for none */
    const float *colors;    /* 4 a vertex (COLOR_0, linear RGBA 0..1); NULL for none */
    int material;           /* index into materials; -1: none */
} nt_gltf_mesh;

typedef struct nt_gltf_camera {
    char name[32];
    double yfov;        /* rad */
    double znear, zfar; /* m, 0 < znear < zfar */
    double aspect;      /* width / height; 0: none given (the viewport's) */
} nt_gltf_camera;

typedef struct nt_gltf_node {
    char name[48];
    int parent;            /* index of an earlier node; -1: a root of scene `scene` */
    int scene;             /* roots only: index into scenes */
    int mesh;              /* -1: none */
    int camera;            /* -1: none (a camera looks down its node's -z, +y up) */
    double translation[3]; /* m */
    double rotation[4];    /* x, y, z, w: unit */
    double scale[3];
    const char *extras; /* a JSON object's text, or NULL */
} nt_gltf_node;

typedef enum nt_gltf_path { NT_GLTF_TRANSLATION, NT_GLTF_ROTATION, NT_GLTF_SCALE } nt_gltf_path;

typedef struct nt_gltf_channel {
    int node;
    nt_gltf_path path;
    int count;           /* keyframes, >= 1 */
    const float *times;  /* s, strictly increasing */
    const float *values; /* 3 a key (translation m, scale) or 4 (rotation x, y, z, w) */
} nt_gltf_channel;

typedef struct nt_gltf_scene {
    char name[64];
    const char *extras; /* a JSON object's text, or NULL */
} nt_gltf_scene;

typedef struct nt_gltf_doc {
    const nt_gltf_material *materials;
    int material_count;
    const nt_gltf_mesh *meshes;
    int mesh_count;
    const nt_gltf_camera *cameras;
    int camera_count;
    const nt_gltf_node *nodes;
    int node_count;
    const nt_gltf_scene *scenes; /* >= 1; scene 0 is the default */
    int scene_count;
    const nt_gltf_channel *channels; /* one animation holds them all (none when 0) */
    int channel_count;
    const char *animation_name; /* NULL: "run" */
    const char *extras;         /* asset.extras: a JSON object's text, or NULL */
} nt_gltf_doc;

/* The document as a .glb (binary true) or a .gltf (JSON with a data: URI) in memory: *out is
 * malloc'd (free() it), *size its bytes. NT_ERR_INPUT for a document that breaks the rules
 * above (a bad index, a parent after its child, times not increasing, no scene). */
NT_API nt_result nt_gltf_encode(const nt_gltf_doc *doc, bool binary, unsigned char **out, size_t *size, nt_error *err);
/* Writes the document to path, .glb or .gltf by its extension (case-insensitive; anything else
 * NT_ERR_INPUT), atomically. */
NT_API nt_result nt_gltf_write(const nt_gltf_doc *doc, const char *path, nt_error *err);

/* The HTML viewer: one file holding three.js (from the build), the viewer's script, the glb
 * and `data_json`, a JSON object the viewer reads (docs/export.md: its title, its samples for
 * the readouts and state(), its plots and theme). NT_ERR_INPUT when this build has no three.js
 * (node_modules/ was missing when it was configured). */
NT_API nt_result nt_html_viewer_write(const char *path, const unsigned char *glb, size_t glb_size,
                                      const char *data_json, nt_error *err);
/* Whether this build can write the HTML viewer (three.js was found at configure time). */
NT_API bool nt_html_viewer_available(void);

#ifdef __cplusplus
}
#endif

#endif
