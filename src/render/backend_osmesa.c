/* nutate — the OSMesa context backend (Mesa's gallium OSMesa over llvmpipe).
 *
 * OSMesa only gives GL above 3.0 as a core profile, asked for through
 * OSMesaCreateContextAttribs. OSMesaMakeCurrent wants a client buffer for the default
 * framebuffer; the renderer never draws there (it has FBOs of its own), so a small one does.
 *
 * libOSMesa is loaded at run time (dlopen, on the first context created), not linked: it pulls
 * in libLLVM, which cost every `nutate` process ~14 ms of dynamic linking before main even
 * when it renders nothing (measured with an empty program linked with -lOSMesa). The five
 * entry points go through a table, as the GL ones do (gl_api.h). NUTATE_OSMESA_LIBRARY names
 * another library file to load instead (docs/rendering.md: an OSMesa kept from an older Mesa,
 * or a path that does not exist, to prove a run needs no OSMesa).
 *
 * The header is optional at build time: without libosmesa6-dev (Mesa >= 25.1 ships none) the
 * few declarations below, OSMesa's stable ABI since Mesa 17, stand in for it. */
#include <pthread.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(__has_include) && !defined(NT_NO_OSMESA_H) /* -DNT_NO_OSMESA_H tries the fallback */
#if __has_include(<GL/osmesa.h>)
#define NT_HAVE_OSMESA_H 1
#endif
#endif
#ifdef NT_HAVE_OSMESA_H
#include <GL/osmesa.h>
#else
#include <GL/glcorearb.h>
/* From Mesa's include/GL/osmesa.h (MIT licence): the values and prototypes nutate uses. */
#define OSMESA_RGBA GL_RGBA
#define OSMESA_DEPTH_BITS 0x30
#define OSMESA_STENCIL_BITS 0x31
#define OSMESA_ACCUM_BITS 0x32
#define OSMESA_PROFILE 0x33
#define OSMESA_CORE_PROFILE 0x34
#define OSMESA_CONTEXT_MAJOR_VERSION 0x36
#define OSMESA_CONTEXT_MINOR_VERSION 0x37
#define OSMESA_FORMAT 0x22
typedef struct osmesa_context *OSMesaContext;
typedef void (*OSMESAproc)(void);
OSMesaContext OSMesaCreateContextAttribs(const int *attribList, OSMesaContext sharelist);
GLboolean OSMesaMakeCurrent(OSMesaContext ctx, void *buffer, GLenum type, GLsizei width, GLsizei height);
void OSMesaDestroyContext(OSMesaContext ctx);
OSMesaContext OSMesaGetCurrentContext(void);
OSMESAproc OSMesaGetProcAddress(const char *funcName);
#endif

#include "backend.h"

#define NT_OSMESA_FUNCTIONS(X)                                                                                         \
    X(OSMesaCreateContextAttribs)                                                                                      \
    X(OSMesaMakeCurrent)                                                                                               \
    X(OSMesaDestroyContext)                                                                                            \
    X(OSMesaGetCurrentContext)                                                                                         \
    X(OSMesaGetProcAddress)

/* Members named and typed as osmesa.h declares the functions. */
static struct {
#define NT_OSMESA_MEMBER(name) __typeof__(name) *name; /* NOLINT(bugprone-macro-parentheses): a declarator */
    NT_OSMESA_FUNCTIONS(NT_OSMESA_MEMBER)
#undef NT_OSMESA_MEMBER
} osm;

static bool osm_loaded;
static char osm_failure[NT_ERROR_MESSAGE_MAX];

static void osm_load_once(void)
{
    /* libOSMesa.so.8: Mesa's soname since 2015 (no -dev package needed); the bare name else. */
    static const char *const names[] = { "libOSMesa.so.8", "libOSMesa.so", NULL };
    void *lib = nt_backend_dlopen("NUTATE_OSMESA_LIBRARY", names, osm_failure, sizeof osm_failure);
    if (!lib)
        return;
#define NT_OSMESA_LOAD(name)                                                                                           \
    if (!nt_backend_dlsym(lib, #name, &osm.name, sizeof osm.name, osm_failure, sizeof osm_failure))                    \
        return;
    NT_OSMESA_FUNCTIONS(NT_OSMESA_LOAD)
#undef NT_OSMESA_LOAD
    osm_loaded = true;
}

/* Once per process, thread-safe; later calls give the first outcome. */
static nt_result osm_load(nt_error *err)
{
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    pthread_once(&once, osm_load_once);
    if (osm_loaded)
        return NT_OK;
    return nt_error_set(err, NT_ERR_GL, "OSMesa: cannot load libOSMesa: %s", osm_failure);
}

#define DUMMY_SIZE 4

typedef struct osmesa_ctx {
    OSMesaContext ctx;
    unsigned char buffer[DUMMY_SIZE * DUMMY_SIZE * 4];
} osmesa_ctx;

static nt_result osm_make_current(void *p, nt_error *err)
{
    osmesa_ctx *o = p;
    if (osm.OSMesaGetCurrentContext() == o->ctx)
        return NT_OK;
    if (!osm.OSMesaMakeCurrent(o->ctx, o->buffer, GL_UNSIGNED_BYTE, DUMMY_SIZE, DUMMY_SIZE))
        return nt_error_set(err, NT_ERR_GL, "OSMesa: OSMesaMakeCurrent failed");
    return NT_OK;
}

static void osm_release(void)
{
    osm.OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
}

static void osm_destroy(void *p)
{
    osmesa_ctx *o = p;
    if (!o)
        return;
    if (o->ctx) {
        if (osm.OSMesaGetCurrentContext() == o->ctx)
            osm.OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        osm.OSMesaDestroyContext(o->ctx);
    }
    free(o);
}

static nt_result osm_create(void **out, nt_error *err)
{
    *out = NULL;
    nt_result loaded = osm_load(err);
    if (loaded != NT_OK)
        return loaded;
    osmesa_ctx *o = calloc(1, sizeof *o);
    if (!o)
        return nt_error_set(err, NT_ERR_NOMEM, "OSMesa: out of memory");
    /* No depth or stencil on the default framebuffer: the FBOs have their own. */
    const int attribs[] = { OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0,
                            0 };
    o->ctx = osm.OSMesaCreateContextAttribs(attribs, NULL);
    if (!o->ctx) {
        free(o);
        return nt_error_set(err, NT_ERR_GL,
                            "OSMesa: cannot create a GL 3.3 core context "
                            "(OSMesaCreateContextAttribs failed; is libosmesa6 Mesa >= 17 with llvmpipe?)");
    }
    *out = o;
    return NT_OK;
}

static nt_gl_proc osm_get_proc(void *p, const char *name)
{
    (void)p;
    return (nt_gl_proc)osm.OSMesaGetProcAddress(name);
}

static const char *osm_device(void)
{
    return "software: OSMesa (Mesa's off-screen library, llvmpipe)";
}

const nt_gl_backend_ops nt_gl_backend_osmesa = { "osmesa",     osm_create,  osm_make_current, osm_release,
                                                 osm_get_proc, osm_destroy, osm_device };
