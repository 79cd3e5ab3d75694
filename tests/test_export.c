/* nutate — the glTF writer and the export's keyframes: the keys kept stay within the tolerance
 * of the samples (and of samples 8x denser than those they were chosen from); a constant
 * channel keeps one key; bad documents and NULLs are refused; a glb has the container's
 * header and lengths; an export of a preset through the library writes a whole file. */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nt_test.h"
#include "nutate/gltf.h"
#include "nutate/study_export.h"
#include "study/export_internal.h"

/* A body turning at rate w about an axis that itself turns (a wobble): x y z w. */
static void wobble(double t, double *q)
{
    double a = 2.0 * t, tilt = 0.6 * sin(0.5 * t);
    double ax[3] = { sin(tilt), 0.0, cos(tilt) };
    q[0] = ax[0] * sin(0.5 * a);
    q[1] = ax[1] * sin(0.5 * a);
    q[2] = ax[2] * sin(0.5 * a);
    q[3] = cos(0.5 * a);
}

static void test_keys_within_tolerance(void)
{
    enum { N = 2401, D = 8 * 2400 + 1 };
    double *t = malloc(sizeof(double) * D), *v = malloc(sizeof(double) * 4 * D), *dt = malloc(sizeof(double) * D);
    int *keys = malloc(sizeof(int) * D);
    for (int k = 0; k < N; k++) {
        t[k] = k / 120.0;
        wobble(t[k], v + 4 * k);
    }
    int n = nt_export_keys(t, v, N, 4, 1e-4, keys);
    ENSURE_MSG(n > 10 && n < N / 2, "%d keys of %d samples", n, N);
    ENSURE(keys[0] == 0 && keys[n - 1] == N - 1);
    ENSURE(nt_export_keys_error(t, v, N, 4, keys, n) <= 1e-4);
    /* Between the samples: slerp between the keys against the motion itself, 8x denser. */
    double worst = 0.0;
    for (int i = 0; i + 1 < n; i++) {
        double ta = t[keys[i]], tb = t[keys[i + 1]];
        for (int s = 0; s <= 8 * (keys[i + 1] - keys[i]); s++) {
            double tt = ta + (tb - ta) * s / (8.0 * (keys[i + 1] - keys[i])), q[4], r[4];
            nt_export_slerp(v + 4 * keys[i], v + 4 * keys[i + 1], (tt - ta) / (tb - ta), q);
            wobble(tt, r);
            double d = fabs(q[0] * r[0] + q[1] * r[1] + q[2] * r[2] + q[3] * r[3]);
            worst = fmax(worst, 2.0 * acos(fmin(1.0, d)));
        }
    }
    ENSURE_MSG(worst <= 1.05e-4, "worst %.3g rad between samples", worst);
    /* A tighter tolerance keeps more keys. */
    ENSURE(nt_export_keys(t, v, N, 4, 1e-5, keys) > n);
    /* A constant vector: one key. */
    for (int k = 0; k < N; k++) {
        v[3 * k] = 1.0;
        v[3 * k + 1] = 2.0 + 1e-6 * sin(k);
        v[3 * k + 2] = 3.0;
    }
    ENSURE(nt_export_keys(t, v, N, 3, 1e-4, keys) == 1);
    /* A ramp is linear: only the longest segment grown (512 samples) splits it. */
    for (int k = 0; k < N; k++)
        v[3 * k] = 0.5 * t[k];
    ENSURE(nt_export_keys(t, v, N, 3, 1e-4, keys) == 1 + (N - 1 + 511) / 512);
    free(t);
    free(v);
    free(dt);
    free(keys);
}

static const float tri[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
static const float times[3] = { 0.0f, 0.5f, 1.0f };
static const float rots[12] = { 0, 0, 0, 1, 0, 0, 0.7071068f, 0.7071068f, 0, 0, 1, 0 };

static nt_gltf_doc small_doc(nt_gltf_node *nodes, nt_gltf_channel *ch, nt_gltf_mesh *mesh, nt_gltf_scene *scene)
{
    *mesh = (nt_gltf_mesh){
        .name = "m", .mode = NT_GLTF_TRIANGLES, .vertex_count = 3, .positions = tri, .material = -1
    };
    nodes[0] = (nt_gltf_node){ .name = "root",
                               .parent = -1,
                               .scene = 0,
                               .mesh = -1,
                               .camera = -1,
                               .rotation = { 0, 0, 0, 1 },
                               .scale = { 1, 1, 1 } };
    nodes[1] = (nt_gltf_node){ .name = "hull",
                               .parent = 0,
                               .mesh = 0,
                               .camera = -1,
                               .rotation = { 0, 0, 0, 1 },
                               .scale = { 1, 1, 1 },
                               .extras = "{\"title\":\"t\"}" };
    *ch = (nt_gltf_channel){ .node = 1, .path = NT_GLTF_ROTATION, .count = 3, .times = times, .values = rots };
    *scene = (nt_gltf_scene){ .name = "s" };
    return (nt_gltf_doc){ .meshes = mesh,
                          .mesh_count = 1,
                          .nodes = nodes,
                          .node_count = 2,
                          .scenes = scene,
                          .scene_count = 1,
                          .channels = ch,
                          .channel_count = 1 };
}

/* Whether the n bytes at p hold the string s. */
static bool holds(const unsigned char *p, size_t n, const char *s)
{
    size_t m = strlen(s);
    for (size_t i = 0; i + m <= n; i++)
        if (memcmp(p + i, s, m) == 0)
            return true;
    return false;
}

static uint32_t u32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static void test_encode(void)
{
    nt_gltf_node nodes[2];
    nt_gltf_channel ch;
    nt_gltf_mesh mesh;
    nt_gltf_scene scene;
    nt_gltf_doc d = small_doc(nodes, &ch, &mesh, &scene);
    unsigned char *b = NULL;
    size_t n = 0;
    nt_error err = { 0 };
    ENSURE(nt_gltf_encode(&d, true, &b, &n, &err) == NT_OK);
    ENSURE(n > 20 && u32(b) == 0x46546C67u && u32(b + 4) == 2 && u32(b + 8) == n && n % 4 == 0);
    uint32_t jn = u32(b + 12);
    ENSURE(u32(b + 16) == 0x4E4F534Au && 20 + jn + 8 <= n && u32(b + 20 + jn + 4) == 0x004E4942u);
    ENSURE(holds(b + 20, jn, "\"name\":\"hull\""));
    ENSURE(holds(b + 20, jn, "\"extras\":{\"title\":\"t\"}"));
    free(b);
    ENSURE(nt_gltf_encode(&d, false, &b, &n, &err) == NT_OK);
    ENSURE(b && holds(b, n, "data:application/octet-stream;base64,"));
    free(b);
    /* Refused: times not increasing, a parent after its child, no scene, a bad extension. */
    static const float bad_times[3] = { 0.0f, 0.5f, 0.5f };
    ch.times = bad_times;
    ENSURE(nt_gltf_encode(&d, true, &b, &n, &err) == NT_ERR_INPUT && b == NULL);
    ch.times = times;
    nodes[1].parent = 1;
    ENSURE(nt_gltf_encode(&d, true, &b, &n, &err) == NT_ERR_INPUT);
    nodes[1].parent = 0;
    d.scene_count = 0;
    ENSURE(nt_gltf_encode(&d, true, &b, &n, &err) == NT_ERR_INPUT);
    d.scene_count = 1;
    ENSURE(nt_gltf_write(&d, "x.obj", &err) == NT_ERR_INPUT);
}

static void test_nulls(void)
{
    nt_gltf_doc d = { 0 };
    unsigned char *b = NULL;
    size_t n = 0;
    ENSURE(nt_gltf_encode(NULL, true, &b, &n, NULL) == NT_ERR_INPUT);
    ENSURE(nt_gltf_encode(&d, true, NULL, &n, NULL) == NT_ERR_INPUT);
    ENSURE(nt_gltf_encode(&d, true, &b, NULL, NULL) == NT_ERR_INPUT);
    ENSURE(nt_gltf_write(NULL, "a.glb", NULL) == NT_ERR_INPUT);
    ENSURE(nt_gltf_write(&d, NULL, NULL) == NT_ERR_INPUT);
    ENSURE(nt_html_viewer_write(NULL, (const unsigned char *)"x", 1, "{}", NULL) == NT_ERR_INPUT);
    ENSURE(nt_html_viewer_write("a.html", NULL, 1, "{}", NULL) == NT_ERR_INPUT);
    ENSURE(nt_html_viewer_write("a.html", (const unsigned char *)"x", 1, NULL, NULL) == NT_ERR_INPUT);
    nt_export_def def = nt_export_def_default();
    ENSURE(def.tolerance == 1e-4 && def.sample_rate == 120 && def.path == NULL);
    ENSURE(nt_study_export(NULL, &def, NULL, NULL) == NT_ERR_INPUT);
}

static void test_export_preset(void)
{
    char dir[] = "/tmp/nt-export-XXXXXX";
    ENSURE(mkdtemp(dir) != NULL);
    char path[64];
    snprintf(path, sizeof path, "%s/run.glb", dir);
    nt_study_def sdef = nt_study_def_default();
    sdef.scenarios = (const char *[]){ "direct" };
    sdef.scenario_count = 1;
    nt_study *s = NULL;
    nt_error err = { 0 };
    ENSURE(nt_study_create(&sdef, &s, &err) == NT_OK);
    nt_export_def def = nt_export_def_default();
    def.path = "run.obj";
    ENSURE(nt_study_export(s, &def, NULL, &err) == NT_ERR_INPUT);
    def.path = path;
    nt_export_report rep = { 0 };
    ENSURE_MSG(nt_study_export(s, &def, &rep, &err) == NT_OK, "%s", err.message);
    ENSURE(rep.panes == 1 && rep.nodes > 20 && rep.samples == 20 * 120 + 2 && rep.keys > 100);
    ENSURE(rep.rotation_error <= 1e-4 && rep.bytes == rep.glb_bytes && rep.bytes < 2u * 1024 * 1024);
    ENSURE(access(path, R_OK) == 0);
    /* A tolerance 10x tighter: more keys, within it. */
    nt_export_report tight = { 0 };
    def.tolerance = 1e-5;
    ENSURE(nt_study_export(s, &def, &tight, &err) == NT_OK);
    ENSURE(tight.keys > rep.keys && tight.rotation_error <= 1e-5);
    nt_study_destroy(s);
    unlink(path);
    rmdir(dir);
}

int main(void)
{
    RUN(test_keys_within_tolerance);
    RUN(test_encode);
    RUN(test_nulls);
    RUN(test_export_preset);
    return nt_test_finish();
}
