/* nutate — the unit meshes (nutate/mesh.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/mesh.h"

/* Segments around a round mesh. The scene's bodies can fill half a pane: 64 keep a silhouette
 * of radius r px within r (1 - cos(pi / 64)) = 0.0012 r px of the circle (0.07 px at r = 60).
 * Arrows are a few px thick, and llvmpipe's cost goes with the triangle count, not the area
 * (thin slivers and fans are binned and edge-tested over their whole bounding boxes): 24
 * segments keep a 7 px arrow head within 0.06 px of round and made the arrows ~3x cheaper. */
#define SEG 64
#define SEG_ARROW 24

typedef struct v3 {
    float x, y, z;
} v3;

static int push(nt_mesh_data *m, v3 p, v3 n)
{
    if (m->count == m->capacity) {
        int cap = m->capacity ? 2 * m->capacity : 1024;
        float *v = realloc(m->vertices, (size_t)cap * 6 * sizeof *v);
        if (!v)
            return 0;
        m->vertices = v;
        m->capacity = cap;
    }
    float *d = m->vertices + (size_t)m->count * 6;
    d[0] = p.x;
    d[1] = p.y;
    d[2] = p.z;
    d[3] = n.x;
    d[4] = n.y;
    d[5] = n.z;
    m->count++;
    return 1;
}

static int tri(nt_mesh_data *m, v3 a, v3 na, v3 b, v3 nb, v3 c, v3 nc)
{
    return push(m, a, na) && push(m, b, nb) && push(m, c, nc);
}

static v3 mk(double x, double y, double z)
{
    return (v3){ (float)x, (float)y, (float)z };
}

static int box(nt_mesh_data *m)
{
    /* Each face: normal axis a, sign s; u, v the other two axes in right-handed order. */
    for (int a = 0; a < 3; a++) {
        for (int s = -1; s <= 1; s += 2) {
            int u = (a + 1) % 3, v = (a + 2) % 3;
            double c[4][2] = { { -0.5, -0.5 }, { 0.5, -0.5 }, { 0.5, 0.5 }, { -0.5, 0.5 } };
            v3 p[4];
            for (int k = 0; k < 4; k++) {
                double q[3];
                q[a] = 0.5 * s;
                q[u] = c[k][0] * s; /* mirror for the negative face keeps the winding outward */
                q[v] = c[k][1];
                p[k] = mk(q[0], q[1], q[2]);
            }
            double nq[3] = { 0, 0, 0 };
            nq[a] = s;
            v3 n = mk(nq[0], nq[1], nq[2]);
            if (!tri(m, p[0], n, p[1], n, p[2], n) || !tri(m, p[0], n, p[2], n, p[3], n))
                return 0;
        }
    }
    return 1;
}

static int tube_side(nt_mesh_data *m, int seg)
{
    for (int k = 0; k < seg; k++) {
        double a0 = 2.0 * NT_PI * k / seg, a1 = 2.0 * NT_PI * (k + 1) / seg;
        v3 n0 = mk(cos(a0), sin(a0), 0), n1 = mk(cos(a1), sin(a1), 0);
        v3 b0 = mk(cos(a0), sin(a0), -0.5), b1 = mk(cos(a1), sin(a1), -0.5);
        v3 t0 = mk(cos(a0), sin(a0), 0.5), t1 = mk(cos(a1), sin(a1), 0.5);
        if (!tri(m, b0, n0, b1, n1, t1, n1) || !tri(m, b0, n0, t1, n1, t0, n0))
            return 0;
    }
    return 1;
}

static int disc(nt_mesh_data *m, double z, int up, int seg)
{
    v3 n = mk(0, 0, up ? 1 : -1), c = mk(0, 0, z);
    for (int k = 0; k < seg; k++) {
        double a0 = 2.0 * NT_PI * k / seg, a1 = 2.0 * NT_PI * (k + 1) / seg;
        v3 p0 = mk(cos(a0), sin(a0), z), p1 = mk(cos(a1), sin(a1), z);
        if (!(up ? tri(m, c, n, p0, n, p1, n) : tri(m, c, n, p1, n, p0, n)))
            return 0;
    }
    return 1;
}

static int sphere(nt_mesh_data *m)
{
    const int rings = 32, segs = 64;
    for (int i = 0; i < rings; i++) {
        double t0 = NT_PI * i / rings, t1 = NT_PI * (i + 1) / rings;
        for (int k = 0; k < segs; k++) {
            double a0 = 2.0 * NT_PI * k / segs, a1 = 2.0 * NT_PI * (k + 1) / segs;
            v3 p00 = mk(sin(t0) * cos(a0), sin(t0) * sin(a0), cos(t0));
            v3 p01 = mk(sin(t0) * cos(a1), sin(t0) * sin(a1), cos(t0));
            v3 p10 = mk(sin(t1) * cos(a0), sin(t1) * sin(a0), cos(t1));
            v3 p11 = mk(sin(t1) * cos(a1), sin(t1) * sin(a1), cos(t1));
            if (i > 0 && !tri(m, p00, p00, p10, p10, p01, p01))
                return 0;
            if (i < rings - 1 && !tri(m, p01, p01, p10, p10, p11, p11))
                return 0;
        }
    }
    return 1;
}

/* Cone side between apex z = za and base circle (radius 1) at z = zb. */
static int cone_side(nt_mesh_data *m, double za, double zb, int seg)
{
    double h = za - zb; /* signed height, base to apex */
    for (int k = 0; k < seg; k++) {
        double a0 = 2.0 * NT_PI * k / seg, a1 = 2.0 * NT_PI * (k + 1) / seg, am = 0.5 * (a0 + a1);
        /* Outward normal of a cone with slope 1/h: (h cos a, h sin a, 1) normalised (sign of h). */
        double s = 1.0 / sqrt(h * h + 1.0);
        v3 n0 = mk(h * cos(a0) * s, h * sin(a0) * s, s), n1 = mk(h * cos(a1) * s, h * sin(a1) * s, s);
        v3 nm = mk(h * cos(am) * s, h * sin(am) * s, s);
        if (h < 0) {
            n0 = mk(-n0.x, -n0.y, -n0.z);
            n1 = mk(-n1.x, -n1.y, -n1.z);
            nm = mk(-nm.x, -nm.y, -nm.z);
        }
        v3 apex = mk(0, 0, za), p0 = mk(cos(a0), sin(a0), zb), p1 = mk(cos(a1), sin(a1), zb);
        int ok = h > 0 ? tri(m, p0, n0, p1, n1, apex, nm) : tri(m, p1, n1, p0, n0, apex, nm);
        if (!ok)
            return 0;
    }
    return 1;
}

nt_result nt_mesh_build(int kind, nt_mesh_data *dest, nt_error *err)
{
    if (!dest)
        return nt_error_set(err, NT_ERR_INPUT, "mesh: no place for the mesh");
    memset(dest, 0, sizeof *dest);
    int ok = 0;
    switch (kind) {
    case NT_MESH_BOX: ok = box(dest); break;
    case NT_MESH_CYLINDER: ok = tube_side(dest, SEG) && disc(dest, 0.5, 1, SEG) && disc(dest, -0.5, 0, SEG); break;
    case NT_MESH_TUBE: ok = tube_side(dest, SEG); break;
    case NT_MESH_DISC: ok = disc(dest, 0.0, 1, SEG); break;
    case NT_MESH_SPHERE: ok = sphere(dest); break;
    case NT_MESH_CONE: ok = cone_side(dest, 0.0, 1.0, SEG); break;
    case NT_MESH_HEAD: ok = cone_side(dest, 1.0, 0.0, SEG_ARROW) && disc(dest, 0.0, 0, SEG_ARROW); break;
    case NT_MESH_SHAFT:
        ok = tube_side(dest, SEG_ARROW) && disc(dest, 0.5, 1, SEG_ARROW) && disc(dest, -0.5, 0, SEG_ARROW);
        break;
    default: return nt_error_set(err, NT_ERR_INPUT, "mesh: unknown kind %d", kind);
    }
    if (!ok) {
        nt_mesh_data_free(dest);
        return nt_error_set(err, NT_ERR_NOMEM, "mesh: out of memory");
    }
    return NT_OK;
}

void nt_mesh_data_free(nt_mesh_data *m)
{
    if (!m)
        return;
    free(m->vertices);
    memset(m, 0, sizeof *m);
}
