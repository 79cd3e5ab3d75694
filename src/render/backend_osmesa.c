/* nutate — the OSMesa context backend (Mesa's gallium OSMesa over llvmpipe).
 *
 * OSMesa only gives GL above 3.0 as a core profile, asked for through
 * OSMesaCreateContextAttribs. OSMesaMakeCurrent wants a client buffer for the default
 * framebuffer; the renderer never draws there (it has FBOs of its own), so a small one does. */
#include <stdlib.h>

#include <GL/osmesa.h>

#include "backend.h"

#define DUMMY_SIZE 4

typedef struct osmesa_ctx {
    OSMesaContext ctx;
    unsigned char buffer[DUMMY_SIZE * DUMMY_SIZE * 4];
} osmesa_ctx;

static nt_result osm_make_current(void *p, nt_error *err)
{
    osmesa_ctx *o = p;
    if (OSMesaGetCurrentContext() == o->ctx)
        return NT_OK;
    if (!OSMesaMakeCurrent(o->ctx, o->buffer, GL_UNSIGNED_BYTE, DUMMY_SIZE, DUMMY_SIZE))
        return nt_error_set(err, NT_ERR_GL, "OSMesa: OSMesaMakeCurrent failed");
    return NT_OK;
}

static void osm_destroy(void *p)
{
    osmesa_ctx *o = p;
    if (!o)
        return;
    if (o->ctx) {
        if (OSMesaGetCurrentContext() == o->ctx)
            OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(o->ctx);
    }
    free(o);
}

static nt_result osm_create(void **out, nt_error *err)
{
    *out = NULL;
    osmesa_ctx *o = calloc(1, sizeof *o);
    if (!o)
        return nt_error_set(err, NT_ERR_NOMEM, "OSMesa: out of memory");
    /* No depth or stencil on the default framebuffer: the FBOs have their own. */
    const int attribs[] = {
        OSMESA_FORMAT, OSMESA_RGBA,
        OSMESA_DEPTH_BITS, 0,
        OSMESA_STENCIL_BITS, 0,
        OSMESA_ACCUM_BITS, 0,
        OSMESA_PROFILE, OSMESA_CORE_PROFILE,
        OSMESA_CONTEXT_MAJOR_VERSION, 3,
        OSMESA_CONTEXT_MINOR_VERSION, 3,
        0, 0
    };
    o->ctx = OSMesaCreateContextAttribs(attribs, NULL);
    if (!o->ctx) {
        free(o);
        return nt_error_set(err, NT_ERR_GL, "OSMesa: cannot create a GL 3.3 core context "
                            "(OSMesaCreateContextAttribs failed; is libosmesa6 Mesa >= 17 with llvmpipe?)");
    }
    nt_result r = osm_make_current(o, err);
    if (r != NT_OK) {
        osm_destroy(o);
        return r;
    }
    *out = o;
    return NT_OK;
}

static nt_gl_proc osm_get_proc(void *p, const char *name)
{
    (void)p;
    return (nt_gl_proc)OSMesaGetProcAddress(name);
}

const nt_gl_backend_ops nt_gl_backend_osmesa = {
    "osmesa", osm_create, osm_make_current, osm_get_proc, osm_destroy
};
